//! Training signals from the data files: maneuver inputs `<dir>/<name>.csv`
//! and physics targets `<dir>/<name>.targets.csv`, columns picked by name.

use std::path::{Path, PathBuf};

use crate::data::{read_csv, read_csv_any, DataError, Table, MANEUVER_HEADER};
use crate::physics::outputs::OUTPUT_NAMES;

use super::procedure::TrainingData;

/// The six hub loads, the network inputs of the thesis.
pub const HUB_LOADS: [&str; 6] = ["F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z"];

#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    #[error(transparent)]
    Data(#[from] DataError),
    #[error("{path}: no column `{column}` (has: {available})")]
    MissingColumn {
        path: PathBuf,
        column: String,
        available: String,
    },
    #[error("{inputs} has {n_inputs} rows but {targets} has {n_targets}")]
    Length {
        inputs: PathBuf,
        n_inputs: usize,
        targets: PathBuf,
        n_targets: usize,
    },
    #[error("no data files given")]
    NoFiles,
}

/// The output channels of an output name: a vector (`a_wc` means `a_wc_x`,
/// `a_wc_y`, `a_wc_z`) or a scalar target column (`q_lca`, the generalized
/// coordinate the thesis' outlook proposes to learn).
pub fn output_columns(name: &str) -> Vec<String> {
    if OUTPUT_NAMES.contains(&name) {
        return vec![name.to_string()];
    }
    ["x", "y", "z"]
        .iter()
        .map(|c| format!("{name}_{c}"))
        .collect()
}

/// Input names: the hub loads, plus `s_rack` if asked.
pub fn input_columns(with_s_rack: bool) -> Vec<String> {
    let mut v: Vec<String> = HUB_LOADS.iter().map(|s| s.to_string()).collect();
    if with_s_rack {
        v.push("s_rack".into());
    }
    v
}

/// Read the named maneuvers from `dir` and stack them in time, one
/// recording each: the procedure divides each on its own and never runs
/// the loop across a joint ([`super::division::divide_files`]). Returns the
/// data and the files read.
pub fn load(
    dir: &Path,
    files: &[String],
    inputs: &[String],
    outputs: &[String],
) -> Result<(TrainingData, Vec<PathBuf>), DatasetError> {
    let mut pairs = Vec::new();
    for name in files {
        let up = dir.join(format!("{name}.csv"));
        let tp = dir.join(format!("{name}.targets.csv"));
        let ut = read_csv(&up, &MANEUVER_HEADER)?;
        let tt = read_csv_any(&tp)?;
        pairs.push(Pair {
            inputs: (up, ut),
            targets: (tp, tt),
        });
    }
    let data = stack(&pairs, inputs, outputs)?;
    let read = pairs
        .into_iter()
        .flat_map(|p| [p.inputs.0, p.targets.0])
        .collect();
    Ok((data, read))
}

/// One maneuver's inputs and targets tables, each with the file it came
/// from (for error messages).
pub struct Pair {
    pub inputs: (PathBuf, Table),
    pub targets: (PathBuf, Table),
}

/// The training signals of `pairs`, stacked in time as [`load`] does: for
/// tables read from our files or imported (`crate::import`).
pub fn stack(
    pairs: &[Pair],
    inputs: &[String],
    outputs: &[String],
) -> Result<TrainingData, DatasetError> {
    if pairs.is_empty() {
        return Err(DatasetError::NoFiles);
    }
    let mut data = TrainingData {
        input_names: inputs.to_vec(),
        output_names: outputs.to_vec(),
        u: Vec::new(),
        y: Vec::new(),
        recordings: Vec::new(),
    };
    for Pair {
        inputs: (up, ut),
        targets: (tp, tt),
    } in pairs
    {
        if ut.len() != tt.len() {
            return Err(DatasetError::Length {
                inputs: up.clone(),
                n_inputs: ut.len(),
                targets: tp.clone(),
                n_targets: tt.len(),
            });
        }
        let pick =
            |table: &Table, path: &Path, names: &[String]| -> Result<Vec<Vec<f64>>, DatasetError> {
                names
                    .iter()
                    .map(|n| {
                        table.column(n).map(<[f64]>::to_vec).ok_or_else(|| {
                            DatasetError::MissingColumn {
                                path: path.to_path_buf(),
                                column: n.clone(),
                                available: table.header.join(","),
                            }
                        })
                    })
                    .collect()
            };
        let uc = pick(ut, up, inputs)?;
        let yc = pick(tt, tp, outputs)?;
        // Targets row k is the physics FMU's output at t_k after k
        // Co-Simulation steps (`physics::reference`), so the inputs of row k
        // drive the step whose result is targets row k + 1: the network maps
        // u(k) .. u(k - n_u), y(k - 1) .. -> y(k) = targets row k + 1, which
        // is exactly what one fmi2DoStep of WishboneNarx computes.
        for k in 0..ut.len().saturating_sub(1) {
            data.u.extend(uc.iter().map(|c| c[k]));
            data.y.extend(yc.iter().map(|c| c[k + 1]));
        }
        data.recordings.push(ut.len().saturating_sub(1));
    }
    Ok(data)
}
