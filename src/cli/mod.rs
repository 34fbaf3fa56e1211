//! One module per `wishbone` subcommand.

pub mod coverage;
pub mod envelope;
pub mod excitation;
pub mod generalization;
pub mod maneuvers;
pub mod pipeline;
pub mod reference;
pub mod search;
pub mod train;

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use wishbone::narx::{dataset, procedure::TrainingData};

/// The arguments `train` and `search` share: which training signals, and
/// the worker-thread count (results do not depend on it).
#[derive(Args, Debug, Clone)]
pub struct DataArgs {
    /// Directory with `<name>.csv` and `<name>.targets.csv`.
    #[arg(long, default_value = "target/data")]
    pub data: PathBuf,
    /// Output: a vector `a_wc`, `F_lcas`, `v_wc`, `r_wc` (its `_x`, `_y`, `_z`
    /// columns) or a scalar target such as `q_lca`.
    #[arg(long)]
    pub output: String,
    /// Maneuver names to train on, comma separated.
    #[arg(long, default_value = "racetrack", value_delimiter = ',')]
    pub files: Vec<String>,
    /// Add the steering-rack travel as a seventh input.
    #[arg(long = "with-s-rack")]
    pub with_s_rack: bool,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
}

impl DataArgs {
    /// Set up the thread pool and load the training signals. Returns the
    /// data and the files read.
    pub fn load(&self) -> anyhow::Result<(TrainingData, Vec<PathBuf>)> {
        if let Some(n) = self.threads {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build_global()
                .context("setting up the thread pool")?;
        }
        let inputs = dataset::input_columns(self.with_s_rack);
        let outputs = dataset::output_columns(&self.output);
        dataset::load(&self.data, &self.files, &inputs, &outputs)
            .with_context(|| format!("loading training data from {}", self.data.display()))
    }
}
