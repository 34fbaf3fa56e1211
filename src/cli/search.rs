//! `wishbone search`: hyperparameter grid (thesis Table 4-1), resumable.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use anyhow::Context;
use clap::Args;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use wishbone::narx::network::Activation;
use wishbone::narx::procedure::{Event, ProcedureOptions};
use wishbone::narx::search::{self, Grid, SearchRow};
use wishbone::narx::train::Algorithm;

use super::cluster::{self, ClusterArgs, Plan, Task, TaskSpec};

#[derive(Args, Debug, Clone, Serialize, Deserialize)]
pub struct SearchArgs {
    #[command(flatten)]
    pub data: super::DataArgs,
    /// Hidden sizes N, comma separated.
    #[arg(long, default_value = "5", value_delimiter = ',')]
    pub hidden: Vec<usize>,
    /// Input delays n_u, comma separated.
    #[arg(long = "n-u", default_value = "0,1,2,3,4", value_delimiter = ',')]
    pub n_u: Vec<usize>,
    /// Feedback delays n_y, comma separated.
    #[arg(long = "n-y", default_value = "1,2,3,4,5,6", value_delimiter = ',')]
    pub n_y: Vec<usize>,
    #[arg(long, default_value = "logsig", value_delimiter = ',')]
    pub activation: Vec<Activation>,
    #[arg(long, default_value = "trainbr", value_delimiter = ',')]
    pub algorithm: Vec<Algorithm>,
    /// Restarts per grid point (thesis: 10).
    #[arg(long, default_value_t = 10)]
    pub restarts: usize,
    #[arg(long = "epochs-ol", default_value_t = 20)]
    pub epochs_ol: usize,
    #[arg(long = "epochs-cl", default_value_t = 20)]
    pub epochs_cl: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Time limit per training phase and restart [s].
    #[arg(long = "time-limit")]
    pub time_limit: Option<f64>,
    /// Markdown table to write; the resume cache is the same path with
    /// `.jsonl`, the plot with `.png`.
    #[arg(long, default_value = "target/search/search.md")]
    pub out: PathBuf,
    #[command(flatten)]
    pub cluster: ClusterArgs,
}

fn grid(args: &SearchArgs) -> Grid {
    Grid {
        hidden: args.hidden.clone(),
        n_u: args.n_u.clone(),
        n_y: args.n_y.clone(),
        activation: args.activation.clone(),
        algorithm: args.algorithm.clone(),
    }
}

fn base(args: &SearchArgs) -> ProcedureOptions {
    ProcedureOptions {
        restarts: args.restarts,
        epochs_ol: args.epochs_ol,
        epochs_cl: args.epochs_cl,
        seed: args.seed,
        time_limit: args.time_limit.map(Duration::from_secs_f64),
        ..ProcedureOptions::thesis()
    }
}

pub fn run(args: SearchArgs) -> anyhow::Result<()> {
    if let Some(dir) = &args.cluster.plan {
        return plan(&args, dir);
    }
    if let Some(address) = &args.cluster.cluster {
        let default = args.out.with_extension("ray");
        return cluster::run_on_cluster(&args.cluster, address, &default);
    }
    let (data, _) = args.data.load()?;
    let (grid, base) = (grid(&args), base(&args));
    let points = grid.points(&base);
    let per_point = (base.restarts * (base.epochs_ol + base.epochs_cl)) as u64;
    let bar = super::train::progress_bar(per_point * points.len() as u64);
    let current = Mutex::new(String::new());
    let on_event = |p: &ProcedureOptions, e: &Event| {
        let label = format!(
            "N={} n_u={} n_y={} {} {}",
            p.hidden,
            p.n_u,
            p.n_y,
            p.activation.name(),
            p.algorithm.name()
        );
        match *e {
            Event::Epoch { .. } => bar.inc(1),
            Event::PhaseDone {
                epochs, max_epochs, ..
            } => bar.inc(max_epochs.saturating_sub(epochs) as u64),
        }
        let mut c = current.lock().unwrap_or_else(|p| p.into_inner());
        if *c != label {
            bar.set_message(label.clone());
            *c = label;
        }
    };
    let cache = args.out.with_extension("jsonl");
    let cached = search::read_cache(&cache)?;
    let skipped = points
        .iter()
        .filter(|p| cached.iter().any(|r| r.matches(p)))
        .count();
    bar.inc(per_point * skipped as u64);
    eprintln!(
        "{} grid points, {} already in {}",
        points.len(),
        skipped,
        cache.display()
    );
    let rows = search::run(&data, &grid, &base, &cache, &on_event).context("grid search")?;
    bar.finish_and_clear();
    let (md, paths) = write_outputs(&args, &rows)?;
    println!("{md}");
    println!("{paths}");
    Ok(())
}

/// The table and the plot of `rows`; returns the table and the line
/// naming the files.
fn write_outputs(args: &SearchArgs, rows: &[SearchRow]) -> anyhow::Result<(String, String)> {
    let md = search::markdown(rows);
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(&args.out, &md).with_context(|| format!("writing {}", args.out.display()))?;
    let png = args.out.with_extension("png");
    let plotted = match plot(rows, &png) {
        Ok(()) => format!("  plot: {}", png.display()),
        Err(e) => {
            eprintln!("no plot: {e}");
            String::new()
        }
    };
    let cache = args.out.with_extension("jsonl");
    let paths = format!(
        "table: {}  cache: {}{plotted}",
        args.out.display(),
        cache.display()
    );
    Ok((md, paths))
}

/// One grid point, as a cluster task.
pub fn point_task(args: &SearchArgs, point: usize) -> anyhow::Result<SearchRow> {
    let (data, _) = args.data.load()?;
    let points = grid(args).points(&base(args));
    let p = points.get(point).with_context(|| {
        format!(
            "grid point {point} does not exist: the grid has {}",
            points.len()
        )
    })?;
    search::run_point(&data, p, &|_| {}).context("grid search")
}

/// `--plan DIR` (the Ray driver's step): move the rows the tasks wrote
/// into `dir` into the resume cache, then name the grid points still
/// missing from it; with none missing, write the table and plot from the
/// cache as the in-process run does.
fn plan(args: &SearchArgs, dir: &Path) -> anyhow::Result<()> {
    let (data, files) = args.data.load()?;
    let (grid, base) = (grid(args), base(args));
    let cache = args.out.with_extension("jsonl");
    if let Some(parent) = cache.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("creating {}", parent.display()))?;
    }
    let mut cached = search::read_cache(&cache)?;
    let new: Vec<SearchRow> = cluster::point_rows(dir)?
        .into_iter()
        .filter(|r| !cached.contains(r))
        .collect();
    if !new.is_empty() {
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&cache)
            .with_context(|| format!("opening {}", cache.display()))?;
        for r in new {
            let line = serde_json::to_string(&r).expect("a row serialises");
            writeln!(f, "{line}").with_context(|| format!("writing {}", cache.display()))?;
            cached.push(r);
        }
    }
    let task_args = SearchArgs {
        cluster: ClusterArgs::default(),
        ..args.clone()
    };
    let tasks: Vec<Task> = grid
        .points(&base)
        .iter()
        .enumerate()
        .filter(|(_, p)| !cached.iter().any(|r| r.matches(p)))
        .map(|(point, p)| Task {
            name: cluster::point_name(p),
            spec: TaskSpec::SearchPoint {
                search: task_args.clone(),
                point,
            },
            inputs: Vec::new(),
        })
        .collect();
    let done = tasks.is_empty();
    if done {
        // Every point is cached: this trains nothing.
        let rows = search::run(&data, &grid, &base, &cache, &|_, _| {}).context("grid search")?;
        let (md, paths) = write_outputs(args, &rows)?;
        eprintln!("{md}\n{paths}");
    }
    cluster::emit(&Plan {
        done,
        data_files: files,
        tasks,
    });
    Ok(())
}

/// Median closed-loop test nMAE of every grid point over its parameter
/// count, one colour per activation and algorithm: where the thesis grid's
/// good points lie at a glance (the table has the figures).
fn plot(rows: &[SearchRow], png: &Path) -> anyhow::Result<()> {
    wishbone::maneuvers::plots::find_font()?;
    let finite: Vec<&SearchRow> = rows
        .iter()
        .filter(|r| r.median_nmae_cl.is_finite() && r.median_nmae_cl > 0.0)
        .collect();
    let (lo, hi) = finite.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), r| {
        (lo.min(r.median_nmae_cl), hi.max(r.median_nmae_cl))
    });
    let (lo, hi) = if finite.is_empty() {
        (1e-3, 1.0)
    } else {
        (lo / 1.5, hi * 1.5)
    };
    let p_max = finite.iter().map(|r| r.parameters).max().unwrap_or(1) as f64;
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        let root = BitMapBackend::new(png, (1000, 650)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "Grid search: median closed-loop test nMAE per grid point",
                ("sans-serif", 22),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..p_max * 1.05, (lo..hi).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("parameters P")
            .y_desc("median nMAE (closed loop, test block)")
            .x_label_formatter(&|p| format!("{p:.0}"))
            .y_label_formatter(&|v| format!("{v}"))
            .label_style(("sans-serif", 14))
            .draw()?;
        let mut groups: Vec<(Activation, Algorithm)> = Vec::new();
        for r in &finite {
            if !groups.contains(&(r.activation, r.algorithm)) {
                groups.push((r.activation, r.algorithm));
            }
        }
        for (i, &(act, alg)) in groups.iter().enumerate() {
            let colour = Palette99::pick(i).to_rgba();
            let points = finite
                .iter()
                .filter(|r| (r.activation, r.algorithm) == (act, alg))
                .map(|r| Circle::new((r.parameters as f64, r.median_nmae_cl), 4, colour.filled()));
            chart
                .draw_series(points)?
                .label(format!("{} {}", act.name(), alg.name()))
                .legend(move |(x, y)| Circle::new((x, y), 4, colour.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))
}
