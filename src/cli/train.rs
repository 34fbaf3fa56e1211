//! `wishbone train`: the thesis procedure on the maneuver data, writing the
//! weights file and a Table 5-1 row.

use std::path::PathBuf;
use std::time::Duration;

use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use wishbone::narx::gram::Precision;
use wishbone::narx::network::Activation;
use wishbone::narx::procedure::{self, Event, Phase, ProcedureOptions, Report};
use wishbone::narx::train::Algorithm;
use wishbone::narx::weights::{DataFile, TrainingRecord, WeightsFile};

#[derive(Args, Debug, Clone)]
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
}

pub fn run(args: TrainArgs) -> anyhow::Result<()> {
    let (data, files) = args.data.load()?;
    let output = &args.data.output;
    let opts = ProcedureOptions {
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
    };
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
    let trained = procedure::run(&data, &opts, &on_event).context("training")?;
    bar.finish_and_clear();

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
        command_line: std::env::args().collect::<Vec<_>>().join(" "),
        data_files,
        epochs_ol_max: opts.epochs_ol,
        epochs_cl_max: opts.epochs_cl,
        report: trained.report.clone(),
        restarts: trained.restarts.clone(),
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
    println!("{table}");
    println!("weights: {}  summary: {}", out.display(), summary.display());
    Ok(())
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
