//! `wishbone`: the command line over the library — maneuvers, physics
//! reference, training, evaluation. A thin layer: every command is a library
//! call that tests reach without the CLI.

use clap::{Parser, Subcommand};

mod cli;

#[derive(Parser)]
#[command(
    name = "wishbone",
    version,
    about = "Neural and multibody double-wishbone suspension models"
)]
struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Physics targets of a maneuver: `<name>.csv` -> `<name>.targets.csv`.
    Reference(cli::reference::ReferenceArgs),
    /// Train a NARX network (thesis procedure) and write its weights file.
    Train(cli::train::TrainArgs),
    /// Generate the hub-load CSVs and plots of the 12 events
    Maneuvers(cli::maneuvers::Args),
    /// Identification signals over the hub-load envelope: `excitation_<kind>.csv`.
    Excitation(cli::excitation::Args),
    /// Share of the hub-load envelope that maneuver files cover.
    Coverage(cli::coverage::Args),
    /// The input-grid cells the training data visit, for the NARX FMU's `in_envelope`.
    Envelope(cli::envelope::Args),
    /// Generate the generalization suite: independent hub loads the trainer never sees
    Generalization(cli::generalization::Args),
    /// The user's CSV pair through a mapping file -> `<out>.csv` and `<out>.targets.csv`.
    Import(cli::import::Args),
    /// Hyperparameter grid search over N, n_u, n_y, activation, algorithm.
    Search(cli::search::SearchArgs),
    /// One task of a `--cluster` run (started by ray/wishbone_ray.py).
    #[command(hide = true)]
    Task(cli::cluster::TaskArgs),
    /// From a suspension geometry to both FMUs, the training report and the
    /// comparison: every stage, each skipped when up to date.
    Pipeline(cli::pipeline::Args),
}

fn main() -> anyhow::Result<()> {
    match Args::parse().command {
        Command::Reference(args) => cli::reference::run(args),
        Command::Train(args) => cli::train::run(args),
        Command::Maneuvers(args) => cli::maneuvers::run(args),
        Command::Generalization(args) => cli::generalization::run(args),
        Command::Search(args) => cli::search::run(args),
        Command::Import(args) => cli::import::run(args),
        Command::Excitation(args) => cli::excitation::run(args),
        Command::Coverage(args) => cli::coverage::run(args),
        Command::Envelope(args) => cli::envelope::run(args),
        Command::Task(args) => cli::cluster::run_task(args),
        Command::Pipeline(args) => cli::pipeline::run(args),
    }
}
