//! The mapping file: which of the user's CSV columns is which of ours, in
//! which unit, for the inputs file and for the targets file.
//!
//! JSON, because the project already reads JSON (weights, envelope) and a
//! map is a small nested record. Unknown fields are refused, so a
//! misspelt option is an error, not a silent default.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::units::{si_unit_of, units_of, Unit};
use crate::interface::HUB_INPUT_NAMES;
use crate::narx::dataset::HUB_LOADS;
use crate::physics::outputs::OUTPUT_NAMES;

/// Default [`TimeColumn::step_tolerance`]: 0.1 % of the step. It finds a
/// dropped or repeated sample and a rate change, and admits the rounding
/// of a time column printed to 8 significant digits up to about 100 s at
/// 2 ms.
pub const STEP_TOLERANCE: f64 = 1e-3;

/// A whole mapping file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColumnMap {
    /// The file with the hub loads (and the rack travel).
    pub inputs: FileMap,
    /// The file with the responses to learn.
    pub targets: FileMap,
}

/// How to read one of the two files.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileMap {
    /// Field separator: `,`, `;` or a tab. Default: whichever of the three
    /// the header line contains most often.
    #[serde(default)]
    pub delimiter: Option<char>,
    /// Decimal separator: `.` (default) or `,` (with `;` or tab fields).
    #[serde(default = "decimal_point")]
    pub decimal: char,
    /// 1-based line of the column names (default 1): lines above it, such
    /// as an export's banner, are skipped.
    #[serde(default = "first_line")]
    pub header_line: usize,
    /// 1-based line of the first data row (default: the line after the
    /// header), to skip e.g. a units row.
    #[serde(default)]
    pub data_line: Option<usize>,
    pub time: TimeColumn,
    /// Ours -> theirs. Inputs: the six hub loads, and `s_rack` if the data
    /// have it (without it the rack is held at 0 m). Targets: any of
    /// `OUTPUT_NAMES`.
    pub columns: BTreeMap<String, Column>,
}

/// The user's time column.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeColumn {
    pub column: String,
    pub unit: Unit,
    /// Largest deviation of a step from the file's step, as a fraction of
    /// it, for the time base to count as regular.
    #[serde(default = "step_tolerance")]
    pub step_tolerance: f64,
}

/// One of the user's signal columns.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Column {
    pub column: String,
    pub unit: Unit,
    /// Factor after the unit conversion, for a sign convention or an axis
    /// that differs from ours: `-1` flips the sign. Default 1.
    #[serde(default = "unity")]
    pub scale: f64,
}

fn decimal_point() -> char {
    '.'
}
fn first_line() -> usize {
    1
}
fn step_tolerance() -> f64 {
    STEP_TOLERANCE
}
fn unity() -> f64 {
    1.0
}

/// A mapping file that cannot be used, with where.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// serde_json's message carries the line and column, also for an
    /// unknown unit.
    #[error("{path}: {source}")]
    Json {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("{path}: {field}: {fault}")]
    Field {
        path: PathBuf,
        field: String,
        fault: String,
    },
}

impl ColumnMap {
    /// Read and check a mapping file.
    pub fn load(path: &Path) -> Result<Self, MapError> {
        let text = std::fs::read_to_string(path).map_err(|source| MapError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let map: ColumnMap = serde_json::from_str(&text).map_err(|source| MapError::Json {
            path: path.to_path_buf(),
            source,
        })?;
        map.check().map_err(|(field, fault)| MapError::Field {
            path: path.to_path_buf(),
            field,
            fault,
        })?;
        Ok(map)
    }

    /// Every field consistent: our names known, units of the right
    /// quantity, the required inputs present. Returns (field path, fault).
    fn check(&self) -> Result<(), (String, String)> {
        self.inputs.check("inputs", &HUB_INPUT_NAMES)?;
        self.targets.check("targets", &OUTPUT_NAMES)?;
        if let Some(missing) = HUB_LOADS
            .iter()
            .find(|n| !self.inputs.columns.contains_key(**n))
        {
            return Err((
                "inputs.columns".into(),
                format!("no entry for `{missing}`: the six hub loads are required"),
            ));
        }
        if self.targets.columns.is_empty() {
            return Err(("targets.columns".into(), "no entry".into()));
        }
        Ok(())
    }
}

impl FileMap {
    /// The separator between fields, given the header line's text.
    pub fn delimiter_for(&self, header: &str) -> Option<u8> {
        if let Some(d) = self.delimiter {
            return Some(d as u8);
        }
        [b',', b';', b'\t']
            .into_iter()
            .map(|d| (header.bytes().filter(|&b| b == d).count(), d))
            .filter(|&(n, _)| n > 0)
            .max()
            .map(|(_, d)| d)
    }

    /// 1-based line of the first data row.
    pub fn first_data_line(&self) -> usize {
        self.data_line.unwrap_or(self.header_line + 1)
    }

    fn check(&self, section: &str, ours: &[&str]) -> Result<(), (String, String)> {
        let field = |f: &str| format!("{section}.{f}");
        if let Some(d) = self.delimiter.filter(|d| ![',', ';', '\t'].contains(d)) {
            return Err((
                field("delimiter"),
                format!("{d:?}: use \",\", \";\" or \"\\t\""),
            ));
        }
        if !['.', ','].contains(&self.decimal) || Some(self.decimal) == self.delimiter {
            return Err((
                field("decimal"),
                format!(
                    "{:?}: use \".\", or \",\" with another delimiter",
                    self.decimal
                ),
            ));
        }
        if self.header_line == 0 || self.first_data_line() <= self.header_line {
            return Err((
                field("header_line"),
                "lines count from 1 and data come after the header".into(),
            ));
        }
        check_unit(&field("time.unit"), "time", &self.time.unit)?;
        let tol = self.time.step_tolerance;
        if !(tol > 0.0 && tol < 0.5) {
            return Err((
                field("time.step_tolerance"),
                format!("{tol}: must be in (0, 0.5)"),
            ));
        }
        for (name, column) in &self.columns {
            let at = field(&format!("columns.{name}"));
            if !ours.contains(&name.as_str()) {
                return Err((at, format!("not one of ours ({})", ours.join(", "))));
            }
            check_unit(&format!("{at}.unit"), name, &column.unit)?;
            if !(column.scale.is_finite() && column.scale != 0.0) {
                return Err((
                    format!("{at}.scale"),
                    format!("{}: must be finite and not 0", column.scale),
                ));
            }
        }
        Ok(())
    }
}

/// `unit` measures the quantity of our column `ours`.
fn check_unit(field: &str, ours: &str, unit: &Unit) -> Result<(), (String, String)> {
    let si = si_unit_of(ours).expect("our column names have units");
    if unit.si == si {
        return Ok(());
    }
    Err((
        field.to_string(),
        format!(
            "`{}` is a unit of {}, `{ours}` is in {si} (use one of: {})",
            unit.name,
            unit.si,
            units_of(si)
        ),
    ))
}
