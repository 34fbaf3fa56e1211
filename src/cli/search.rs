//! `wishbone search`: hyperparameter grid (thesis Table 4-1), resumable.

use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Duration;

use anyhow::Context;
use clap::Args;
use wishbone::narx::network::Activation;
use wishbone::narx::procedure::{Event, ProcedureOptions};
use wishbone::narx::search::{self, Grid};
use wishbone::narx::train::Algorithm;

#[derive(Args, Debug, Clone)]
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
    /// `.jsonl`.
    #[arg(long, default_value = "target/search/search.md")]
    pub out: PathBuf,
}

pub fn run(args: SearchArgs) -> anyhow::Result<()> {
    let (data, _) = args.data.load()?;
    let grid = Grid {
        hidden: args.hidden.clone(),
        n_u: args.n_u.clone(),
        n_y: args.n_y.clone(),
        activation: args.activation.clone(),
        algorithm: args.algorithm.clone(),
    };
    let base = ProcedureOptions {
        restarts: args.restarts,
        epochs_ol: args.epochs_ol,
        epochs_cl: args.epochs_cl,
        seed: args.seed,
        time_limit: args.time_limit.map(Duration::from_secs_f64),
        ..ProcedureOptions::thesis()
    };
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
    let md = search::markdown(&rows);
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(&args.out, &md).with_context(|| format!("writing {}", args.out.display()))?;
    println!("{md}");
    println!("table: {}  cache: {}", args.out.display(), cache.display());
    Ok(())
}
