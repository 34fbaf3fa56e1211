//! Training data from elsewhere: a CSV pair (an ADAMS export, rig
//! measurements) read through a mapping file into our layout, the tables
//! of `<name>.csv` and `<name>.targets.csv` (`crate::data`).
//!
//! - [`units`]: the units a map may name and their SI factors.
//! - [`map`]: the mapping file.
//! - [`read`]: one user CSV through its map, in SI.
//! - [`resample`]: the regularity check and the resampling to 1 ms.
//!
//! A file is refused, never repaired: irregular time, a missing column, a
//! unit of the wrong quantity, an empty, unparsable or non-finite value,
//! or inputs and targets over different spans each give an error with the
//! file, the 1-based line and the column.

pub mod map;
pub mod read;
pub mod resample;
pub mod units;

use std::path::{Path, PathBuf};

pub use map::{ColumnMap, MapError};

use crate::data::{Table, MANEUVER_HEADER, SAMPLE_TIME};
use crate::interface::HUB_INPUT_NAMES;
use crate::physics::outputs::OUTPUT_NAMES;
use read::Samples;

/// Why a file pair cannot be imported.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error(transparent)]
    Map(#[from] MapError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(
        "{path}:{line}: no column `{column}` (mapped to `{ours}`); the header has: {available}"
    )]
    MissingColumn {
        path: PathBuf,
        line: usize,
        column: String,
        ours: String,
        available: String,
    },
    #[error("{path}:{line}: column `{column}`: {fault}")]
    Cell {
        path: PathBuf,
        line: usize,
        column: String,
        fault: String,
    },
    #[error("{path}:{line}: {fault}")]
    Structure {
        path: PathBuf,
        line: usize,
        fault: String,
    },
    #[error("{inputs} spans {inputs_span} but {targets} spans {targets_span}: export both over the same time span")]
    Span {
        inputs: PathBuf,
        inputs_span: String,
        targets: PathBuf,
        targets_span: String,
    },
}

/// Read the user's `inputs` and `targets` files through `map` and return
/// them as our tables at 1 ms from t = 0: the inputs with
/// [`MANEUVER_HEADER`] (`s_rack` 0 where the map has none), the targets
/// with `time` and the mapped outputs in `OUTPUT_NAMES` order. Row k of
/// both is the same instant, as in our own files.
pub fn import(
    map: &ColumnMap,
    inputs: &Path,
    targets: &Path,
) -> Result<(Table, Table), ImportError> {
    let input_names: Vec<&str> = mapped(&HUB_INPUT_NAMES, &map.inputs);
    let output_names: Vec<&str> = mapped(&OUTPUT_NAMES, &map.targets);
    let u = Timed::new(
        read::read(inputs, &map.inputs, &input_names)?,
        map.inputs.time.step_tolerance,
    )?;
    let y = Timed::new(
        read::read(targets, &map.targets, &output_names)?,
        map.targets.time.step_tolerance,
    )?;

    // Both spans must agree to the looser file's tolerance.
    let slack = (u.tol * u.step).max(y.tol * y.step);
    if (u.start() - y.start()).abs() > slack || (u.end() - y.end()).abs() > slack {
        return Err(ImportError::Span {
            inputs: inputs.to_path_buf(),
            inputs_span: u.span(),
            targets: targets.to_path_buf(),
            targets_span: y.span(),
        });
    }
    let start = u.start().max(y.start());
    let end = u.end().min(y.end());
    // The last grid point may lie past `end` by the stamps' rounding (the
    // slack, at most half a step); the resampling holds the last value.
    let rounding = slack.min(0.5 * SAMPLE_TIME);
    let mut rows = ((end - start + rounding) / SAMPLE_TIME).floor() as usize + 1;
    for f in [&u, &y].into_iter().filter(|f| f.passthrough) {
        let first = resample::first_on_grid(&f.samples.time, start);
        rows = rows.min(f.samples.time.len() - first);
    }
    let time: Vec<f64> = (0..rows).map(|j| j as f64 * SAMPLE_TIME).collect();

    let mut u_columns = vec![time.clone()];
    for name in &MANEUVER_HEADER[1..] {
        u_columns.push(match u.samples.names.iter().position(|n| n == name) {
            Some(c) => u.resampled(c, start, rows),
            None => vec![0.0; rows],
        });
    }
    let mut y_columns = vec![time];
    y_columns.extend((0..output_names.len()).map(|c| y.resampled(c, start, rows)));
    let table = |names: &[&str], columns| Table {
        header: names.iter().map(|s| s.to_string()).collect(),
        columns,
    };
    let y_header: Vec<&str> = std::iter::once("time").chain(output_names).collect();
    Ok((
        table(&MANEUVER_HEADER, u_columns),
        table(&y_header, y_columns),
    ))
}

/// Our names of `all` that the file map has, in the order of `all`.
fn mapped<'a>(all: &[&'a str], map: &map::FileMap) -> Vec<&'a str> {
    all.iter()
        .copied()
        .filter(|n| map.columns.contains_key(*n))
        .collect()
}

/// A file read and its time base checked.
struct Timed {
    samples: Samples,
    step: f64,
    tol: f64,
    passthrough: bool,
}

impl Timed {
    fn new(samples: Samples, tol: f64) -> Result<Self, ImportError> {
        let step = resample::regular_step(&samples.time, tol).map_err(|e| ImportError::Cell {
            path: samples.path.clone(),
            line: samples.lines[e.row],
            column: samples.time_name.clone(),
            fault: e.fault,
        })?;
        let passthrough = resample::on_grid(&samples.time, tol);
        Ok(Self {
            samples,
            step,
            tol,
            passthrough,
        })
    }

    fn start(&self) -> f64 {
        self.samples.time[0]
    }

    fn end(&self) -> f64 {
        self.samples.time[self.samples.time.len() - 1]
    }

    fn span(&self) -> String {
        format!(
            "{} s .. {} s (step {:e} s)",
            self.start(),
            self.end(),
            self.step
        )
    }

    fn resampled(&self, column: usize, start: f64, rows: usize) -> Vec<f64> {
        resample::resample(
            &self.samples.time,
            &self.samples.columns[column],
            self.step,
            self.passthrough,
            start,
            rows,
        )
    }
}
