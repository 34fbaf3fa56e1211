//! `wishbone generalization`: generate the hub-load CSVs (and plots) of the
//! generalization suite — the events the trainer never sees — in parallel.

use anyhow::Context;
use rayon::prelude::*;
use std::path::PathBuf;
use wishbone::generalization::{self, EVENTS};

#[derive(clap::Args)]
pub struct Args {
    /// Output directory for `<name>.csv` and `<name>.png`
    #[arg(long, default_value = "target/data/generalization")]
    pub out: PathBuf,
    /// Seed of the random roads and driver programs
    #[arg(long, default_value_t = generalization::DEFAULT_SEED)]
    pub seed: u64,
    /// Skip the PNG plots
    #[arg(long)]
    pub no_plots: bool,
    /// Append the chassis motion (f_ch, w_ch, dw_ch in chassis axes, the
    /// corner FMUs' inputs) after `s_rack`; without it the files are the
    /// hub-load files of record
    #[arg(long)]
    pub chassis_motion: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let font = wishbone::maneuvers::plots::find_font();
    if !args.no_plots {
        if let Err(e) = &font {
            eprintln!("plots skipped: {e}");
        }
    }
    let results: Vec<anyhow::Result<String>> = EVENTS
        .par_iter()
        .map(|name| {
            let e = generalization::generate(name, args.seed)
                .with_context(|| format!("generating {name}"))?;
            let csv = if args.chassis_motion {
                e.write_csv_with_chassis_motion(&args.out)
            } else {
                e.write_csv(&args.out)
            }
            .with_context(|| format!("writing {name}"))?;
            if !args.no_plots && font.is_ok() {
                let png = args.out.join(format!("{name}.png"));
                generalization::plots::plot(&e, &png)
                    .with_context(|| format!("plotting {}", png.display()))?;
            }
            Ok(format!(
                "{}: {} rows, {:.3} s, {} samples clipped to the envelope",
                csv.display(),
                e.time.len(),
                e.time.last().copied().unwrap_or(0.0),
                e.clipped
            ))
        })
        .collect();
    for r in results {
        println!("{}", r?);
    }
    Ok(())
}
