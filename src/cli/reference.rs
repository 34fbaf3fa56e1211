//! `wishbone reference`: physics targets for a maneuver file.

use std::path::{Path, PathBuf};

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use wishbone::data;
use wishbone::physics::{reference, Suspension};

#[derive(clap::Args)]
pub struct ReferenceArgs {
    /// Maneuver CSVs (`time,F_wc_x,F_wc_y,F_wc_z,M_wc_x,M_wc_y,M_wc_z,s_rack`, 1 ms rows).
    #[arg(required = true)]
    pub maneuvers: Vec<PathBuf>,
    /// Targets CSV to write, for a single maneuver [default: `<name>.targets.csv`
    /// next to each maneuver].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Suspension parameter file [default: the built-in PHYSICS.md suspension]
    /// (`--geometry`, as `wishbone pipeline` names it, is the same flag).
    #[arg(long, visible_alias = "geometry")]
    pub suspension: Option<PathBuf>,
}

/// `<dir>/<name>.targets.csv` for `<dir>/<name>.csv`.
fn default_out(maneuver: &Path) -> PathBuf {
    let stem = maneuver
        .file_stem()
        .map_or_else(|| "maneuver".into(), |s| s.to_string_lossy().into_owned());
    maneuver.with_file_name(format!("{stem}.targets.csv"))
}

pub fn run(args: ReferenceArgs) -> anyhow::Result<()> {
    let susp = match &args.suspension {
        Some(path) => Suspension::from_file(path)?,
        None => Suspension::default_front_left(),
    };
    if args.out.is_some() && args.maneuvers.len() > 1 {
        anyhow::bail!(
            "--out names one targets file, but {} maneuvers were given",
            args.maneuvers.len()
        );
    }
    for maneuver in &args.maneuvers {
        let out = args.out.clone().unwrap_or_else(|| default_out(maneuver));
        one(&susp, maneuver, &out)?;
    }
    Ok(())
}

/// Simulate one maneuver file and write its targets file.
fn one(susp: &Suspension, maneuver: &Path, out: &Path) -> anyhow::Result<()> {
    let file = data::read_maneuver(maneuver)?;
    let table = file.table;
    let bar = ProgressBar::new(table.len() as u64).with_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ms ({eta})")
            .context("progress bar template")?
            .progress_chars("=> "),
    );
    bar.set_message(format!("reference {}", maneuver.display()));
    let chassis = file.chassis.as_ref();
    let targets =
        reference::simulate_with(susp, &table, chassis, |done| bar.set_position(done as u64))
            .with_context(|| format!("simulating {}", maneuver.display()))?;
    bar.finish_and_clear();
    let header: Vec<&str> = targets.header.iter().map(String::as_str).collect();
    let columns: Vec<&[f64]> = targets.columns.iter().map(Vec::as_slice).collect();
    data::write_csv(out, &header, &columns)?;
    eprintln!("wrote {} ({} rows)", out.display(), targets.len());
    Ok(())
}
