//! The versioned JSON weights file: everything the FMU needs to run a
//! trained network, and the record of how it was trained.
//!
//! ```text
//! format          "wishbone-narx-weights"
//! format_version  1
//! architecture    { hidden: N, n_u, n_y, activation: "logsig" | "tansig" }
//! inputs          input names in regressor order, e.g. ["F_wc_x", ..]
//! outputs         output names, e.g. ["a_wc_x", "a_wc_y", "a_wc_z"]
//! normalisation   { inputs: {min, max}, outputs: {min, max} }  mapminmax
//!                 to [-1, 1] per channel, physical units
//! input_envelope  { min, max } per input seen in the training block
//! weights
//!   w1_input      N rows; w1_input[i][d * N_u + c]: hidden node i, input c
//!                 delayed d samples (d = 0..=n_u)
//!   w1_feedback   N rows; w1_feedback[i][(l - 1) * N_y + c]: output c
//!                 delayed l samples (l = 1..=n_y), normalised
//!   b1            N hidden biases
//!   w2            N_y rows of N: w2[m][i]
//!   b2            N_y output biases
//! training        seed, command line, data files + SHA-256, report
//!                 (thesis Table 5-1 figures), per-restart summaries
//! ```
//!
//! Loading checks the format and version, shapes, finiteness, that names
//! are unique and known, and `min < max`; every fault names the file and
//! the field path.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use super::mapminmax::MapMinMax;
use super::model::{Envelope, NarxModel};
use super::network::{Activation, Architecture, Narx};
use super::procedure::{Report, RestartSummary};

pub const FORMAT: &str = "wishbone-narx-weights";
pub const FORMAT_VERSION: u32 = 1;

/// Input names a network may use (the FMU inputs).
pub const KNOWN_INPUTS: &[&str] = &[
    "F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z", "s_rack",
];
/// Output names a network may produce (the physics outputs).
pub const KNOWN_OUTPUTS: &[&str] = &[
    "a_wc_x", "a_wc_y", "a_wc_z", "F_lcas_x", "F_lcas_y", "F_lcas_z", "v_wc_x", "v_wc_y", "v_wc_z",
    "r_wc_x", "r_wc_y", "r_wc_z", "q_lca", "l_sd", "toe", "camber",
];

#[derive(Debug, thiserror::Error)]
pub enum WeightsError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not a weights file: {source}")]
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("{path}: `{field}`: {fault}")]
    Invalid {
        path: PathBuf,
        field: String,
        fault: String,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArchitectureFile {
    pub hidden: usize,
    pub n_u: usize,
    pub n_y: usize,
    pub activation: Activation,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Normalisation {
    pub inputs: MapMinMax,
    pub outputs: MapMinMax,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Layers {
    pub w1_input: Vec<Vec<f64>>,
    pub w1_feedback: Vec<Vec<f64>>,
    pub b1: Vec<f64>,
    pub w2: Vec<Vec<f64>>,
    pub b2: Vec<f64>,
}

/// A data file the network was trained on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DataFile {
    pub path: String,
    pub sha256: String,
}

impl DataFile {
    pub fn hash(path: &Path) -> Result<Self, WeightsError> {
        let bytes = std::fs::read(path).map_err(|source| WeightsError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let digest = Sha256::digest(&bytes);
        let sha256 = digest.iter().map(|b| format!("{b:02x}")).collect();
        Ok(Self {
            path: path.display().to_string(),
            sha256,
        })
    }
}

/// How the network was trained.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainingRecord {
    pub seed: u64,
    pub command_line: String,
    pub data_files: Vec<DataFile>,
    pub epochs_ol_max: usize,
    pub epochs_cl_max: usize,
    pub report: Report,
    pub restarts: Vec<RestartSummary>,
    /// Where it ran (machine, threads, or the cluster): what its wall
    /// times were measured on. Absent in files written before it existed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ran_on: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeightsFile {
    pub format: String,
    pub format_version: u32,
    pub architecture: ArchitectureFile,
    pub inputs: Vec<String>,
    pub outputs: Vec<String>,
    pub normalisation: Normalisation,
    pub input_envelope: Envelope,
    pub weights: Layers,
    pub training: TrainingRecord,
}

impl WeightsFile {
    pub fn from_model(model: &NarxModel, training: TrainingRecord) -> Self {
        let a = model.net.arch;
        let it = a.input_taps();
        let r = a.regressor_len();
        let rows = |f: &dyn Fn(&[f64]) -> Vec<f64>| {
            (0..a.hidden).map(|i| f(model.net.hidden_row(i))).collect()
        };
        Self {
            format: FORMAT.into(),
            format_version: FORMAT_VERSION,
            architecture: ArchitectureFile {
                hidden: a.hidden,
                n_u: a.n_u,
                n_y: a.n_y,
                activation: a.activation,
            },
            inputs: model.input_names.clone(),
            outputs: model.output_names.clone(),
            normalisation: Normalisation {
                inputs: model.input_norm.clone(),
                outputs: model.output_norm.clone(),
            },
            input_envelope: model.input_envelope.clone(),
            weights: Layers {
                w1_input: rows(&|row| row[..it].to_vec()),
                w1_feedback: rows(&|row| row[it..r].to_vec()),
                b1: (0..a.hidden).map(|i| model.net.hidden_row(i)[r]).collect(),
                w2: (0..a.n_outputs)
                    .map(|m| model.net.output_row(m)[..a.hidden].to_vec())
                    .collect(),
                b2: (0..a.n_outputs)
                    .map(|m| model.net.output_row(m)[a.hidden])
                    .collect(),
            },
            training,
        }
    }

    /// Check everything and build the model; `path` only names the file in
    /// messages.
    pub fn to_model(&self, path: &Path) -> Result<NarxModel, WeightsError> {
        let bad = |field: &str, fault: String| WeightsError::Invalid {
            path: path.to_path_buf(),
            field: field.to_string(),
            fault,
        };
        if self.format != FORMAT {
            return Err(bad(
                "format",
                format!("is `{}`, expected `{FORMAT}`", self.format),
            ));
        }
        if self.format_version != FORMAT_VERSION {
            return Err(bad(
                "format_version",
                format!(
                    "is {}, this build reads version {FORMAT_VERSION}",
                    self.format_version
                ),
            ));
        }
        check_names(&self.inputs, KNOWN_INPUTS).map_err(|f| bad("inputs", f))?;
        check_names(&self.outputs, KNOWN_OUTPUTS).map_err(|f| bad("outputs", f))?;
        let arch = Architecture {
            n_inputs: self.inputs.len(),
            n_outputs: self.outputs.len(),
            hidden: self.architecture.hidden,
            n_u: self.architecture.n_u,
            n_y: self.architecture.n_y,
            activation: self.architecture.activation,
        };
        arch.check().map_err(|f| bad("architecture", f))?;
        let (nu, ny, n) = (arch.n_inputs, arch.n_outputs, arch.hidden);
        check_range(
            &self.normalisation.inputs.min,
            &self.normalisation.inputs.max,
            nu,
            "normalisation.inputs",
            &bad,
        )?;
        check_range(
            &self.normalisation.outputs.min,
            &self.normalisation.outputs.max,
            ny,
            "normalisation.outputs",
            &bad,
        )?;
        check_range(
            &self.input_envelope.min,
            &self.input_envelope.max,
            nu,
            "input_envelope",
            &bad,
        )?;
        let l = &self.weights;
        check_matrix(&l.w1_input, n, arch.input_taps(), "weights.w1_input", &bad)?;
        check_matrix(
            &l.w1_feedback,
            n,
            ny * arch.n_y,
            "weights.w1_feedback",
            &bad,
        )?;
        check_matrix(std::slice::from_ref(&l.b1), 1, n, "weights.b1", &bad)?;
        check_matrix(&l.w2, ny, n, "weights.w2", &bad)?;
        check_matrix(std::slice::from_ref(&l.b2), 1, ny, "weights.b2", &bad)?;
        let mut w = Vec::with_capacity(arch.n_params());
        for i in 0..n {
            w.extend_from_slice(&l.w1_input[i]);
            w.extend_from_slice(&l.w1_feedback[i]);
            w.push(l.b1[i]);
        }
        for m in 0..ny {
            w.extend_from_slice(&l.w2[m]);
            w.push(l.b2[m]);
        }
        Ok(NarxModel {
            net: Narx::new(arch, w),
            input_names: self.inputs.clone(),
            output_names: self.outputs.clone(),
            input_norm: self.normalisation.inputs.clone(),
            output_norm: self.normalisation.outputs.clone(),
            input_envelope: self.input_envelope.clone(),
        })
    }

    pub fn save(&self, path: &Path) -> Result<(), WeightsError> {
        let io = |source| WeightsError::Io {
            path: path.to_path_buf(),
            source,
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        let text = serde_json::to_string_pretty(self).map_err(|source| WeightsError::Json {
            path: path.to_path_buf(),
            source,
        })?;
        std::fs::write(path, text + "\n").map_err(io)
    }

    pub fn load(path: &Path) -> Result<Self, WeightsError> {
        let text = std::fs::read_to_string(path).map_err(|source| WeightsError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    pub fn parse(text: &str, path: &Path) -> Result<Self, WeightsError> {
        serde_json::from_str(text).map_err(|source| WeightsError::Json {
            path: path.to_path_buf(),
            source,
        })
    }
}

/// Load and validate a weights file into a runnable model.
pub fn load_model(path: &Path) -> Result<NarxModel, WeightsError> {
    WeightsFile::load(path)?.to_model(path)
}

fn check_names(names: &[String], known: &[&str]) -> Result<(), String> {
    if names.is_empty() {
        return Err("is empty".into());
    }
    let mut seen = HashSet::new();
    for (i, n) in names.iter().enumerate() {
        if !known.contains(&n.as_str()) {
            return Err(format!("[{i}] `{n}` is not one of {}", known.join(", ")));
        }
        if !seen.insert(n) {
            return Err(format!("[{i}] `{n}` appears twice"));
        }
    }
    Ok(())
}

fn check_range(
    min: &[f64],
    max: &[f64],
    channels: usize,
    field: &str,
    bad: &dyn Fn(&str, String) -> WeightsError,
) -> Result<(), WeightsError> {
    for (name, v) in [("min", min), ("max", max)] {
        if v.len() != channels {
            return Err(bad(
                &format!("{field}.{name}"),
                format!("has {} values, expected {channels}", v.len()),
            ));
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(bad(&format!("{field}.{name}[{i}]"), "is not finite".into()));
        }
    }
    if let Some(i) = (0..channels).find(|&i| min[i] >= max[i]) {
        return Err(bad(
            field,
            format!("channel {i}: min {} is not below max {}", min[i], max[i]),
        ));
    }
    Ok(())
}

fn check_matrix(
    m: &[Vec<f64>],
    rows: usize,
    cols: usize,
    field: &str,
    bad: &dyn Fn(&str, String) -> WeightsError,
) -> Result<(), WeightsError> {
    if m.len() != rows {
        return Err(bad(field, format!("has {} rows, expected {rows}", m.len())));
    }
    for (r, row) in m.iter().enumerate() {
        let at = if rows == 1 {
            field.to_string()
        } else {
            format!("{field}[{r}]")
        };
        if row.len() != cols {
            return Err(bad(
                &at,
                format!("has {} values, expected {cols}", row.len()),
            ));
        }
        if let Some(c) = row.iter().position(|x| !x.is_finite()) {
            return Err(bad(&format!("{at}[{c}]"), "is not finite".into()));
        }
    }
    Ok(())
}
