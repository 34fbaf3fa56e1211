//! An envelope that knows combinations: which cells of a 7-D grid over the
//! training inputs the training data visited.
//!
//! Every input of a brake-in-turn or a slalom can lie inside its own
//! training range while the combination is one the networks never saw, and
//! that is where they extrapolate (issue: F_lcas 25 N off on 600 N, a_wc_z
//! three times the physics, and a channel-by-channel envelope silent). A
//! grid of 8 bins per channel over the training box, with the cells the
//! training inputs fell into, tells such combinations apart: with the
//! racetrack's cells it flags at most 0.5 % of the samples of ten of the
//! eleven test maneuvers (braking_2: 22 %), and 37 % of the generalization
//! suite's slalom and 22 % of its random combined excitation, which the
//! channel ranges never flag (`weights/REPORT.md`). The check is a bit
//! lookup, allocation-free, so the FMU runs it at every sample.
//!
//! Written by `wishbone envelope` into `weights/envelope.json` with the
//! command line and the hashes of the data it was made from, read by the
//! NARX FMU from `resources/envelope.json`.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::weights::DataFile;
use crate::excitation::coverage::Grid;
use crate::excitation::envelope::{Row, CHANNELS};
use crate::interface::HUB_INPUT_NAMES;

/// Bins per channel: 8^7 = 2 097 152 cells.
pub const BINS: usize = 8;

/// The visited cells of the training inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct InputCells {
    grid: Grid,
    /// One bit per cell.
    visited: Vec<u64>,
}

/// `envelope.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeFile {
    /// The FMU inputs in grid order (all seven).
    pub channels: Vec<String>,
    pub bins: usize,
    /// Training box per channel, physical units.
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    /// Indices of the visited cells, ascending.
    pub cells: Vec<u32>,
    pub command_line: String,
    pub data_files: Vec<DataFile>,
}

impl InputCells {
    /// The cells `rows` visit, on the box they span.
    pub fn of(rows: &[Row]) -> InputCells {
        let mut lo = [f64::INFINITY; CHANNELS];
        let mut hi = [f64::NEG_INFINITY; CHANNELS];
        for row in rows {
            for c in 0..CHANNELS {
                lo[c] = lo[c].min(row[c]);
                hi[c] = hi[c].max(row[c]);
            }
        }
        // A channel the data hold constant (s_rack of a rear corner) spans
        // one bin of unit width from its value, so the grid stays valid.
        for c in 0..CHANNELS {
            if hi[c] <= lo[c] {
                hi[c] = lo[c] + 1.0;
            }
        }
        let mut cells = InputCells {
            grid: Grid { lo, hi },
            visited: vec![0; BINS.pow(CHANNELS as u32).div_ceil(64)],
        };
        for row in rows {
            let i = cells.grid.cell(row, BINS);
            cells.visited[i / 64] |= 1 << (i % 64);
        }
        cells
    }

    /// Whether `row` falls into a visited cell (a row outside the box
    /// counts in its edge cell: the channel ranges are checked apart).
    #[inline]
    pub fn contains(&self, row: &Row) -> bool {
        let i = self.grid.cell(row, BINS);
        self.visited[i / 64] & (1 << (i % 64)) != 0
    }

    /// Share of the grid's cells visited.
    pub fn share(&self) -> f64 {
        let n: u32 = self.visited.iter().map(|w| w.count_ones()).sum();
        f64::from(n) / BINS.pow(CHANNELS as u32) as f64
    }

    pub fn to_file(&self, command_line: String, data_files: Vec<DataFile>) -> EnvelopeFile {
        let cells = (0..BINS.pow(CHANNELS as u32))
            .filter(|&i| self.visited[i / 64] & (1 << (i % 64)) != 0)
            .map(|i| i as u32)
            .collect();
        EnvelopeFile {
            channels: HUB_INPUT_NAMES.iter().map(|s| s.to_string()).collect(),
            bins: BINS,
            lo: self.grid.lo.to_vec(),
            hi: self.grid.hi.to_vec(),
            cells,
            command_line,
            data_files,
        }
    }

    /// Read and validate `envelope.json`; every fault names the file and
    /// the field.
    pub fn load(path: &Path) -> Result<InputCells, String> {
        let fault = |what: String| format!("{}: {what}", path.display());
        let text = std::fs::read_to_string(path).map_err(|e| fault(e.to_string()))?;
        let file: EnvelopeFile = serde_json::from_str(&text).map_err(|e| fault(e.to_string()))?;
        if file.channels != HUB_INPUT_NAMES {
            return Err(fault(format!(
                "`channels` are [{}], this FMU's inputs are [{}]",
                file.channels.join(", "),
                HUB_INPUT_NAMES.join(", ")
            )));
        }
        if file.bins != BINS {
            return Err(fault(format!(
                "`bins` is {}, this FMU reads {BINS}",
                file.bins
            )));
        }
        let row = |name: &str, v: &[f64]| -> Result<Row, String> {
            let r: Row = v.try_into().map_err(|_| {
                fault(format!(
                    "`{name}` has {} values, expected {CHANNELS}",
                    v.len()
                ))
            })?;
            match r.iter().position(|x| !x.is_finite()) {
                Some(c) => Err(fault(format!("`{name}[{c}]` is not finite"))),
                None => Ok(r),
            }
        };
        let (lo, hi) = (row("lo", &file.lo)?, row("hi", &file.hi)?);
        if let Some(c) = (0..CHANNELS).find(|&c| hi[c] <= lo[c]) {
            return Err(fault(format!("`hi[{c}]` must exceed `lo[{c}]`")));
        }
        let n = BINS.pow(CHANNELS as u32);
        let mut visited = vec![0u64; n.div_ceil(64)];
        for &i in &file.cells {
            let i = i as usize;
            if i >= n {
                return Err(fault(format!("`cells` holds {i}, beyond the {n} cells")));
            }
            visited[i / 64] |= 1 << (i % 64);
        }
        Ok(InputCells {
            grid: Grid { lo, hi },
            visited,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(a: f64, b: f64) -> Row {
        [a, b, 0.0, 0.0, 0.0, 0.0, 0.0]
    }

    #[test]
    fn a_combination_never_visited_is_not_contained_though_each_value_was() {
        // Along the diagonal only: (0, 0) .. (1, 1).
        let rows: Vec<Row> = (0..=100)
            .map(|i| row(i as f64 / 100.0, i as f64 / 100.0))
            .collect();
        let cells = InputCells::of(&rows);
        assert!(cells.contains(&row(0.5, 0.5)));
        assert!(cells.contains(&row(0.02, 0.03)));
        assert!(
            !cells.contains(&row(0.0, 1.0)),
            "each channel in range, the pair never seen"
        );
        assert!(!cells.contains(&row(0.9, 0.1)));
        // 8 of the 64 cells of the one plane the data span.
        assert_eq!(cells.share(), 8.0 / BINS.pow(7) as f64);
        // Channels 2..7 are constant (as s_rack of a rear corner): the file
        // of such data loads, and the same combinations are inside.
        let dir = std::env::temp_dir().join(format!("wishbone-flat-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("envelope.json");
        let file = cells.to_file(String::new(), Vec::new());
        std::fs::write(&path, serde_json::to_string(&file).unwrap()).unwrap();
        let loaded = InputCells::load(&path).unwrap();
        assert!(loaded.contains(&row(0.5, 0.5)) && !loaded.contains(&row(0.0, 1.0)));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_file_round_trips_and_refuses_damage_naming_the_field() {
        let rows: Vec<Row> = (0..50)
            .map(|i| std::array::from_fn(|c| ((i * (c + 3)) % 17) as f64))
            .collect();
        let cells = InputCells::of(&rows);
        let dir = std::env::temp_dir().join(format!("wishbone-novelty-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("envelope.json");
        let write =
            |f: &EnvelopeFile| std::fs::write(&path, serde_json::to_string(f).unwrap()).unwrap();
        let file = cells.to_file("wishbone envelope".into(), vec![]);
        write(&file);
        assert_eq!(InputCells::load(&path).unwrap(), cells);
        let mut bad = file.clone();
        bad.cells.push(u32::MAX);
        write(&bad);
        assert!(InputCells::load(&path).unwrap_err().contains("`cells`"));
        let mut bad = file.clone();
        bad.hi = vec![0.0; 6];
        write(&bad);
        assert!(InputCells::load(&path)
            .unwrap_err()
            .contains("`hi` has 6 values"));
        let mut bad = file;
        bad.bins = 4;
        write(&bad);
        assert!(InputCells::load(&path).unwrap_err().contains("`bins`"));
    }
}
