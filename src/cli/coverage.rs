//! `wishbone coverage`: how much of the hub-load envelope maneuver files
//! visit — the first file alone, with each other file, and all together.

use std::path::PathBuf;

use wishbone::data::{self, MANEUVER_HEADER};
use wishbone::excitation::coverage::{self, Grid, BINS_FULL, BINS_PAIR};
use wishbone::excitation::envelope::{Envelope, Row};

#[derive(clap::Args)]
pub struct Args {
    /// Maneuver CSVs; the first is the base (e.g. the racetrack).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let (lo, hi) = Envelope::default().bounds();
    let grid = Grid { lo, hi };
    let sets: Vec<(String, Vec<Row>)> = args
        .files
        .iter()
        .map(|path| {
            let table = data::read_csv(path, &MANEUVER_HEADER)?;
            let name = path.file_stem().map_or_else(
                || path.display().to_string(),
                |s| s.to_string_lossy().into_owned(),
            );
            Ok((name, coverage::rows_of(&table)))
        })
        .collect::<anyhow::Result<_>>()?;
    println!(
        "| data | 7-D cells ({BINS_FULL}^7) | pairwise cells ({BINS_PAIR}x{BINS_PAIR}, mean of 21) |"
    );
    println!("|---|---|---|");
    let line = |name: &str, rows: Vec<&Row>| {
        let c = grid.coverage(rows);
        println!("| {name} | {:.4} | {:.4} |", c.full, c.pairs);
    };
    let (base_name, base) = &sets[0];
    line(base_name, base.iter().collect());
    for (name, rows) in &sets[1..] {
        line(
            &format!("{base_name} + {name}"),
            base.iter().chain(rows).collect(),
        );
    }
    if sets.len() > 2 {
        line("all", sets.iter().flat_map(|(_, r)| r).collect());
    }
    Ok(())
}
