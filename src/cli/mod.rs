//! One module per `wishbone` subcommand.

pub mod cluster;
pub mod coverage;
pub mod envelope;
pub mod excitation;
pub mod generalization;
pub mod host;
pub mod import;
pub mod maneuvers;
pub mod pipeline;
pub mod reference;
pub mod search;
pub mod train;

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use serde::{Deserialize, Serialize};
use wishbone::import::{import, ColumnMap};
use wishbone::narx::dataset::{self, Pair};
use wishbone::narx::procedure::{ProcedureError, TrainingData};

/// The arguments `train` and `search` share: which training signals (our
/// files, or the user's through a mapping file), and the worker-thread
/// count (results do not depend on it).
#[derive(Args, Debug, Clone, Serialize, Deserialize)]
pub struct DataArgs {
    /// Directory with `<name>.csv` and `<name>.targets.csv`.
    #[arg(long, default_value = "target/data")]
    pub data: PathBuf,
    /// Output: a vector `a_wc`, `F_lcas`, `v_wc`, `r_wc` (its `_x`, `_y`, `_z`
    /// columns) or a scalar target such as `q_lca`.
    #[arg(long)]
    pub output: String,
    /// Maneuver names to train on, comma separated; each is divided
    /// 70/15/15 on its own and runs its own closed loop.
    #[arg(long, default_value = "racetrack", value_delimiter = ',')]
    pub files: Vec<String>,
    /// Mapping file (README, "Your own data"): train on `--inputs` and
    /// `--targets` read through it instead of `--data` and `--files`.
    #[arg(long, requires_all = ["inputs", "targets"], conflicts_with_all = ["data", "files"])]
    pub map: Option<PathBuf>,
    /// With `--map`: the user's input CSVs, comma separated.
    #[arg(long, requires = "map", value_delimiter = ',')]
    pub inputs: Vec<PathBuf>,
    /// With `--map`: the user's target CSVs, in the order of `--inputs`.
    #[arg(long, requires = "map", value_delimiter = ',')]
    pub targets: Vec<PathBuf>,
    /// Add the steering-rack travel as a seventh input.
    #[arg(long = "with-s-rack")]
    pub with_s_rack: bool,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
}

impl DataArgs {
    /// The inputs file of recording `index` of what [`DataArgs::load`]
    /// stacks, for error messages.
    fn recording_file(&self, index: usize) -> PathBuf {
        match &self.map {
            Some(_) => self.inputs.get(index).cloned().unwrap_or_default(),
            None => self.data.join(format!(
                "{}.csv",
                self.files.get(index).map_or("", String::as_str)
            )),
        }
    }

    /// A procedure error of the data loaded, naming the file of the
    /// recording it is about.
    pub fn training_error(&self, e: ProcedureError) -> anyhow::Error {
        let e = match e {
            ProcedureError::TooShort { index, .. } => {
                anyhow::anyhow!("{}: {e}", self.recording_file(index).display())
            }
            e => anyhow::Error::new(e),
        };
        e.context("training")
    }

    /// Set up the thread pool and load the training signals. Returns the
    /// data and the files read (with `--map`: the map, then each pair).
    pub fn load(&self) -> anyhow::Result<(TrainingData, Vec<PathBuf>)> {
        if let Some(n) = self.threads {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build_global()
                .context("setting up the thread pool")?;
        }
        let inputs = dataset::input_columns(self.with_s_rack);
        let outputs = dataset::output_columns(&self.output);
        let Some(map_path) = &self.map else {
            return dataset::load(&self.data, &self.files, &inputs, &outputs)
                .with_context(|| format!("loading training data from {}", self.data.display()));
        };
        let map = ColumnMap::load(map_path)?;
        if self.with_s_rack && !map.inputs.columns.contains_key("s_rack") {
            anyhow::bail!(
                "--with-s-rack: {} maps no `s_rack` column",
                map_path.display()
            );
        }
        if self.inputs.len() != self.targets.len() {
            anyhow::bail!(
                "{} --inputs but {} --targets: give one targets file per inputs file",
                self.inputs.len(),
                self.targets.len()
            );
        }
        let mut pairs = Vec::new();
        let mut files = vec![map_path.clone()];
        for (up, tp) in self.inputs.iter().zip(&self.targets) {
            let (ut, tt) = import(&map, up, tp)?;
            pairs.push(Pair {
                inputs: (up.clone(), ut),
                targets: (tp.clone(), tt),
            });
            files.extend([up.clone(), tp.clone()]);
        }
        let data = dataset::stack(&pairs, &inputs, &outputs).context("loading training data")?;
        Ok((data, files))
    }
}
