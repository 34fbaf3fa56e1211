//! `wishbone excitation`: identification signals over the hub-load
//! envelope -> `<out>/excitation_<kind>.csv`, with their coverage.

use anyhow::Context;
use std::path::PathBuf;
use wishbone::excitation::{self, coverage, envelope::Envelope, Kind, Spec};
use wishbone::maneuvers;

#[derive(clap::Args)]
pub struct Args {
    /// Output directory for `excitation_<kind>.csv`
    #[arg(long, default_value = "target/data")]
    pub out: PathBuf,
    /// Signal kinds, comma separated: aprbs, multisine, combined
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "aprbs,multisine,combined"
    )]
    pub kind: Vec<Kind>,
    /// Length of each signal [s]
    #[arg(long, default_value_t = 90.0)]
    pub seconds: f64,
    /// Seed of the random levels, holds and phases
    #[arg(long, default_value_t = maneuvers::DEFAULT_SEED)]
    pub seed: u64,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.seconds.is_finite() && args.seconds >= 1.0,
        "--seconds {}: give at least 1 s",
        args.seconds
    );
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let envelope = Envelope::default();
    let (lo, hi) = envelope.bounds();
    let grid = coverage::Grid { lo, hi };
    for kind in args.kind {
        let spec = Spec {
            seconds: args.seconds,
            ..Spec::new(kind, args.seed)
        };
        let x = excitation::generate(&spec, &envelope);
        let path = x
            .write_csv(&args.out)
            .with_context(|| format!("writing {}", x.name()))?;
        let c = grid.coverage(&x.rows);
        println!(
            "{}: {} rows, {:.3} s, coverage 7-D {:.4}, pairwise {:.4}",
            path.display(),
            x.rows.len(),
            x.time.last().copied().unwrap_or(0.0),
            c.full,
            c.pairs
        );
    }
    Ok(())
}
