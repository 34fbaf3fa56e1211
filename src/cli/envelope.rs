//! `wishbone envelope`: the cells of the 7-D input grid the training data
//! visit (`narx::novelty`), written for the NARX FMU's `in_envelope`.

use std::path::PathBuf;

use anyhow::Context;
use wishbone::data::{self, MANEUVER_HEADER};
use wishbone::excitation::coverage;
use wishbone::narx::novelty::InputCells;
use wishbone::narx::weights::DataFile;

#[derive(clap::Args)]
pub struct Args {
    /// Directory with the maneuver CSVs.
    #[arg(long, default_value = "target/data")]
    pub data: PathBuf,
    /// The maneuvers the shipped networks were trained on, comma separated.
    #[arg(long, default_value = "racetrack", value_delimiter = ',')]
    pub files: Vec<String>,
    /// File to write.
    #[arg(long, default_value = "weights/envelope.json")]
    pub out: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let mut rows = Vec::new();
    let mut data_files = Vec::new();
    for name in &args.files {
        let path = args.data.join(format!("{name}.csv"));
        let table = data::read_csv(&path, &MANEUVER_HEADER)?;
        rows.extend(coverage::rows_of(&table));
        data_files.push(DataFile::hash(&path)?);
    }
    let cells = InputCells::of(&rows);
    let command_line = std::env::args().collect::<Vec<_>>().join(" ");
    let file = cells.to_file(command_line, data_files);
    let text = serde_json::to_string_pretty(&file)?;
    std::fs::write(&args.out, text + "\n")
        .with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "{}: {} of {} rows' cells visited ({:.5} of the grid)",
        args.out.display(),
        file.cells.len(),
        rows.len(),
        cells.share()
    );
    Ok(())
}
