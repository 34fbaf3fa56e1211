//! `wishbone import`: the user's CSV pair through a mapping file into our
//! layout, so `train --files`, `reference`, `coverage` and the comparison
//! take it unchanged.

use std::path::PathBuf;

use anyhow::Context;
use wishbone::data::write_table;
use wishbone::import::{import, ColumnMap};

#[derive(clap::Args)]
pub struct Args {
    /// Mapping file (README, "Your own data").
    #[arg(long)]
    pub map: PathBuf,
    /// The user's inputs CSV (hub loads, optionally the rack travel).
    #[arg(long)]
    pub inputs: PathBuf,
    /// The user's targets CSV.
    #[arg(long)]
    pub targets: PathBuf,
    /// Output stem: writes `<out>.csv` and `<out>.targets.csv`
    /// (e.g. `target/data/rig_run1`, then `train --files rig_run1`).
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let map = ColumnMap::load(&args.map)?;
    let (inputs, targets) = import(&map, &args.inputs, &args.targets)?;
    let stem = args.out.display();
    let up = PathBuf::from(format!("{stem}.csv"));
    let tp = PathBuf::from(format!("{stem}.targets.csv"));
    for (path, table) in [(&up, &inputs), (&tp, &targets)] {
        write_table(path, table).with_context(|| format!("writing {}", path.display()))?;
    }
    println!(
        "{} rows at 1 ms ({} s): {} and {} ({})",
        inputs.len(),
        (inputs.len() - 1) as f64 * wishbone::data::SAMPLE_TIME,
        up.display(),
        tp.display(),
        targets.header[1..].join(", ")
    );
    Ok(())
}
