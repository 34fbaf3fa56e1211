//! `wishbone train`: the thesis procedure on the maneuver data, writing the
//! weights file and a Table 5-1 row.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde::{Deserialize, Serialize};
use wishbone::narx::gram::Precision;
use wishbone::narx::network::Activation;
use wishbone::narx::procedure::{
    self, cl_selection, Event, Finished, Opened, Phase, ProcedureOptions, Report, Setup, Trained,
};
use wishbone::narx::train::Algorithm;
use wishbone::narx::weights::{DataFile, TrainingRecord, WeightsFile};

use super::cluster::{self, ClusterArgs, Plan, Task, TaskSpec};
use super::host;

#[derive(Args, Debug, Clone, Serialize, Deserialize)]
pub struct TrainArgs {
    #[command(flatten)]
    pub data: super::DataArgs,
    /// Hidden nodes N.
    #[arg(long, default_value_t = 5)]
    pub hidden: usize,
    /// Largest input delay n_u (taps 0..=n_u).
    #[arg(long = "n-u", default_value_t = 3)]
    pub n_u: usize,
    /// Largest feedback delay n_y (taps 1..=n_y).
    #[arg(long = "n-y", default_value_t = 4)]
    pub n_y: usize,
    /// Hidden-layer transfer function: logsig or tansig.
    #[arg(long, default_value = "logsig")]
    pub activation: Activation,
    /// trainbr (Bayesian regularisation) or trainlm (validation stop).
    #[arg(long, default_value = "trainbr")]
    pub algorithm: Algorithm,
    /// Restarts from new Nguyen-Widrow weights (thesis: 50); the best
    /// closed-loop test performance is kept.
    #[arg(long, default_value_t = 50)]
    pub restarts: usize,
    /// Open-loop epochs per restart.
    #[arg(long = "epochs-ol", default_value_t = 100)]
    pub epochs_ol: usize,
    /// Closed-loop epochs per restart.
    #[arg(long = "epochs-cl", default_value_t = 100)]
    pub epochs_cl: usize,
    /// Seed of the initial weights; the same seed gives the same weights.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Time limit per training phase and restart [s].
    #[arg(long = "time-limit")]
    pub time_limit: Option<f64>,
    /// Closed-loop-train only the K restarts with the best closed-loop
    /// validation error after open-loop training (default: all, as the
    /// thesis).
    #[arg(long = "cl-candidates")]
    pub cl_candidates: Option<usize>,
    /// Arithmetic of the Gram J^T J: f64 (exact) or f32 (products and
    /// sums over blocks of 256 rows in f32, in f64 across blocks: 30 %
    /// less CPU per closed-loop epoch, but worse networks on most seeds,
    /// weights/TRAINER.md). The gradient J^T e is f64 either way.
    #[arg(long, default_value = "f64")]
    pub gram: Precision,
    /// Weights file to write (default `weights/<output>.json`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Markdown summary to write (default: the weights path with `.md`).
    #[arg(long)]
    pub summary: Option<PathBuf>,
    #[command(flatten)]
    pub cluster: ClusterArgs,
}

fn options(args: &TrainArgs) -> ProcedureOptions {
    ProcedureOptions {
        hidden: args.hidden,
        n_u: args.n_u,
        n_y: args.n_y,
        activation: args.activation,
        algorithm: args.algorithm,
        restarts: args.restarts,
        epochs_ol: args.epochs_ol,
        epochs_cl: args.epochs_cl,
        seed: args.seed,
        time_limit: args.time_limit.map(Duration::from_secs_f64),
        cl_candidates: args.cl_candidates,
        gram: args.gram,
    }
}

pub fn run(args: TrainArgs) -> anyhow::Result<()> {
    if let Some(dir) = &args.cluster.plan {
        return plan(&args, dir);
    }
    if let Some(address) = &args.cluster.cluster {
        let default = PathBuf::from(format!("target/ray/train-{}", args.data.output));
        return cluster::run_on_cluster(&args.cluster, address, &default);
    }
    let (data, files) = args.data.load()?;
    let output = &args.data.output;
    let opts = options(&args);
    eprintln!(
        "training {} ({} samples, {} inputs -> {} outputs), N = {}, n_u = {}, n_y = {}, {} restarts",
        output,
        data.len(),
        data.input_names.len(),
        data.output_names.len(),
        opts.hidden,
        opts.n_u,
        opts.n_y,
        opts.restarts
    );
    let bar = progress_bar((opts.restarts * (opts.epochs_ol + opts.epochs_cl)) as u64);
    let on_event = |e: &Event| match *e {
        Event::Epoch {
            restart,
            phase,
            epoch,
        } => {
            bar.inc(1);
            let gamma = epoch
                .gamma
                .map_or(String::new(), |g| format!(" gamma {g:.1}"));
            bar.set_message(format!(
                "restart {restart} {} epoch {} mse {:.3e} mu {:.0e}{gamma}",
                phase_name(phase),
                epoch.epoch,
                epoch.mse,
                epoch.mu
            ));
        }
        Event::PhaseDone {
            epochs, max_epochs, ..
        } => bar.inc(max_epochs.saturating_sub(epochs) as u64),
    };
    let trained =
        procedure::run(&data, &opts, &on_event).map_err(|e| args.data.training_error(e))?;
    bar.finish_and_clear();
    let (table, paths) = write_outputs(
        &args,
        &trained,
        &files,
        std::env::args().collect::<Vec<_>>().join(" "),
        host::in_process(rayon::current_num_threads()),
    )?;
    println!("{table}");
    println!("{paths}");
    Ok(())
}

/// Write the weights file and the summary row as the in-process run does;
/// returns the table and the line naming both files.
fn write_outputs(
    args: &TrainArgs,
    trained: &Trained,
    files: &[PathBuf],
    command_line: String,
    ran_on: String,
) -> anyhow::Result<(String, String)> {
    let output = &args.data.output;
    let opts = options(args);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("weights/{output}.json")));
    let data_files = files
        .iter()
        .map(|p| DataFile::hash(p))
        .collect::<Result<Vec<_>, _>>()
        .context("hashing the data files")?;
    let record = TrainingRecord {
        seed: args.seed,
        command_line,
        data_files,
        epochs_ol_max: opts.epochs_ol,
        epochs_cl_max: opts.epochs_cl,
        report: trained.report.clone(),
        restarts: trained.restarts.clone(),
        ran_on: Some(ran_on),
    };
    WeightsFile::from_model(&trained.model, record)
        .save(&out)
        .context("writing the weights")?;
    let summary = args
        .summary
        .clone()
        .unwrap_or_else(|| out.with_extension("md"));
    let table = format!(
        "{}\n{}\n",
        Report::markdown_header(),
        trained.report.markdown_row()
    );
    std::fs::write(&summary, &table).with_context(|| format!("writing {}", summary.display()))?;
    let paths = format!("weights: {}  summary: {}", out.display(), summary.display());
    Ok((table, paths))
}

/// Phase 1 of one restart, as a cluster task.
pub fn open_loop_task(args: &TrainArgs, restart: usize) -> anyhow::Result<Opened> {
    let (data, _) = args.data.load()?;
    let setup = Setup::new(&data, &options(args)).map_err(|e| args.data.training_error(e))?;
    Ok(setup.open_loop(restart, &|_| {}))
}

/// Phase 2 of one restart, as a cluster task.
pub fn closed_loop_task(
    args: &TrainArgs,
    opened: Opened,
    selected: bool,
) -> anyhow::Result<Finished> {
    let (data, _) = args.data.load()?;
    let setup = Setup::new(&data, &options(args)).map_err(|e| args.data.training_error(e))?;
    Ok(setup.closed_loop(opened, selected, &|_| {}))
}

fn ol_name(restart: usize) -> String {
    format!("ol-{restart:04}.cbor")
}

fn cl_name(restart: usize) -> String {
    format!("cl-{restart:04}.cbor")
}

/// `--plan DIR` (the Ray driver's step): the open-loop restarts missing
/// from `dir`; once all are there, the closed-loop phase of each restart
/// missing (which restarts are closed-loop trained is decided here, from
/// all open-loop results, as [`procedure::run`] decides it); once those
/// are there too, the best restart kept and written as in-process.
fn plan(args: &TrainArgs, dir: &Path) -> anyhow::Result<()> {
    let (data, files) = args.data.load()?;
    let opts = options(args);
    let setup = Setup::new(&data, &opts).map_err(|e| args.data.training_error(e))?;
    // What the results depend on: not where they are written, nor how
    // they are run.
    let mut config = args.clone();
    config.out = None;
    config.summary = None;
    config.cluster = ClusterArgs::default();
    config.data.threads = None;
    let config = serde_json::to_value(&config).expect("arguments serialise");
    let elapsed = cluster::open_results(dir, config, &files)?;
    let tasks_for = |kind: &dyn Fn(usize) -> Option<Task>| -> Vec<Task> {
        (0..opts.restarts).filter_map(kind).collect()
    };
    let pending = |tasks: Vec<Task>| {
        cluster::emit(&Plan {
            done: false,
            data_files: files.clone(),
            tasks,
        })
    };
    let task_args = TrainArgs {
        cluster: ClusterArgs::default(),
        ..args.clone()
    };

    let open = tasks_for(&|restart| {
        (!dir.join(ol_name(restart)).exists()).then(|| Task {
            name: ol_name(restart),
            spec: TaskSpec::OpenLoop {
                train: task_args.clone(),
                restart,
            },
            inputs: Vec::new(),
        })
    });
    if !open.is_empty() {
        pending(open);
        return Ok(());
    }
    let opened = (0..opts.restarts)
        .map(|r| read_result::<Opened>(dir, &ol_name(r), r, |o| o.restart))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let vals: Vec<f64> = opened.iter().map(|o| o.val_sse_cl).collect();
    let selected = cl_selection(&vals, opts.cl_candidates);
    let closed = tasks_for(&|restart| {
        (!dir.join(cl_name(restart)).exists()).then(|| Task {
            name: cl_name(restart),
            spec: TaskSpec::ClosedLoop {
                train: task_args.clone(),
                opened: ol_name(restart),
                selected: selected[restart],
            },
            inputs: vec![ol_name(restart)],
        })
    });
    if !closed.is_empty() {
        pending(closed);
        return Ok(());
    }
    let finished = (0..opts.restarts)
        .map(|r| read_result::<Finished>(dir, &cl_name(r), r, |f| f.summary.restart))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let trained = setup.finish(finished, elapsed).context("training")?;
    let ran_on = host::on_cluster(args.cluster.cluster.as_deref(), args.cluster.task_cpus);
    let (table, paths) =
        write_outputs(args, &trained, &files, cluster::user_command_line(), ran_on)?;
    eprintln!("{table}\n{paths}");
    cluster::emit(&Plan {
        done: true,
        data_files: files,
        tasks: Vec::new(),
    });
    Ok(())
}

/// A task result of restart `restart` from the results directory.
fn read_result<T: serde::de::DeserializeOwned>(
    dir: &Path,
    name: &str,
    restart: usize,
    restart_of: impl Fn(&T) -> usize,
) -> anyhow::Result<T> {
    let path = dir.join(name);
    let value: T = cluster::read_cbor(&path)?;
    if restart_of(&value) != restart {
        anyhow::bail!(
            "{}: holds restart {}, expected {restart}",
            path.display(),
            restart_of(&value)
        );
    }
    Ok(value)
}

fn phase_name(p: Phase) -> &'static str {
    match p {
        Phase::OpenLoop => "OL",
        Phase::ClosedLoop => "CL",
    }
}

pub(crate) fn progress_bar(len: u64) -> ProgressBar {
    let bar = ProgressBar::new(len);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {percent}% eta {eta} {msg}")
            .expect("static template")
            .progress_chars("=> "),
    );
    bar
}
