//! `wishbone maneuvers`: generate the hub-load CSVs (and plots) of the 12
//! events in parallel.

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::path::PathBuf;
use wishbone::maneuvers::{self, Axle, EVENTS};

#[derive(clap::Args)]
pub struct Args {
    /// Output directory for `<name>.csv` and `<name>.png`
    #[arg(long, default_value = "target/data")]
    pub out: PathBuf,
    /// Seed of the random road profile
    #[arg(long, default_value_t = maneuvers::DEFAULT_SEED)]
    pub seed: u64,
    /// Generate only this event
    #[arg(long)]
    pub only: Option<String>,
    /// Skip the PNG plots
    #[arg(long)]
    pub no_plots: bool,
    /// Whose hub loads: the front-left corner (steered) or the rear-left
    /// (not steered, `s_rack` 0)
    #[arg(long, value_enum, default_value_t = Axle::Front)]
    pub axle: Axle,
    /// Append the chassis motion (f_ch, w_ch, dw_ch in chassis axes, the
    /// corner FMUs' inputs) after `s_rack`; without it the files are the
    /// hub-load files of record
    #[arg(long)]
    pub chassis_motion: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let names: Vec<&str> = match &args.only {
        Some(name) => {
            let known = EVENTS
                .iter()
                .find(|e| **e == name.as_str())
                .with_context(|| {
                    format!("--only {name}: unknown event; known: {}", EVENTS.join(", "))
                })?;
            vec![*known]
        }
        None => EVENTS.to_vec(),
    };
    let bar = ProgressBar::new(names.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .context("progress bar template")?
            .progress_chars("=> "),
    );
    let font = maneuvers::plots::find_font();
    if !args.no_plots {
        if let Err(e) = &font {
            bar.println(format!("plots skipped: {e}"));
        }
    }
    let results: Vec<anyhow::Result<String>> = names
        .par_iter()
        .map(|name| {
            let m = maneuvers::generate(name, args.seed)
                .with_context(|| format!("generating {name}"))?;
            let csv = if args.chassis_motion {
                m.write_csv_with_chassis_motion(&args.out, args.axle)
            } else {
                m.write_csv(&args.out, args.axle)
            }
            .with_context(|| format!("writing {name}"))?;
            if !args.no_plots && font.is_ok() {
                let png = args.out.join(format!("{name}.png"));
                maneuvers::plots::plot(&m, &png)
                    .with_context(|| format!("plotting {}", png.display()))?;
            }
            let r = &m.record;
            bar.inc(1);
            bar.set_message(name.to_string());
            Ok(format!(
                "{}: {} rows, {:.3} s",
                csv.display(),
                r.time.len(),
                r.time.last().copied().unwrap_or(0.0)
            ))
        })
        .collect();
    bar.finish_and_clear();
    for r in results {
        println!("{}", r?);
    }
    Ok(())
}
