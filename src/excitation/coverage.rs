//! How much of the input space a data set visits: the share of occupied
//! cells of a coarse grid over the envelope's bounding box, in all seven
//! dimensions at once and in the 21 pairwise 2-D projections.
//!
//! A network only learns the system where its training data went; the
//! 7-D share counts combinations of all inputs (most cells of the box are
//! physically unreachable, so even perfect data stay well below 1), the
//! pairwise share is the readable one: how much of each scatter plot the
//! data fill. Samples outside the box count in its edge cells.

use std::collections::HashSet;

use super::envelope::{Row, CHANNELS};
use crate::data::{Table, MANEUVER_HEADER};

/// Bins per channel of the 7-D grid (4^7 = 16 384 cells).
pub const BINS_FULL: usize = 4;
/// Bins per channel of each 2-D projection (10 x 10 cells).
pub const BINS_PAIR: usize = 10;

/// Occupied shares, each in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coverage {
    /// [-] occupied share of the 7-D grid
    pub full: f64,
    /// [-] mean occupied share over the 21 2-D projections
    pub pairs: f64,
}

/// A coarse grid over the box `lo..hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub lo: Row,
    pub hi: Row,
}

impl Grid {
    /// Bin of `x` on channel `c` with `bins` bins, clamped into the box.
    fn bin(&self, c: usize, x: f64, bins: usize) -> usize {
        let u = (x - self.lo[c]) / (self.hi[c] - self.lo[c]);
        ((u * bins as f64).floor().max(0.0) as usize).min(bins - 1)
    }

    /// Coverage of `rows` on this grid.
    pub fn coverage<'a>(&self, rows: impl IntoIterator<Item = &'a Row>) -> Coverage {
        let pairs: Vec<(usize, usize)> = (0..CHANNELS)
            .flat_map(|a| (a + 1..CHANNELS).map(move |b| (a, b)))
            .collect();
        let mut full = HashSet::new();
        let mut planes = vec![vec![false; BINS_PAIR * BINS_PAIR]; pairs.len()];
        for row in rows {
            let cell =
                (0..CHANNELS).fold(0, |acc, c| acc * BINS_FULL + self.bin(c, row[c], BINS_FULL));
            full.insert(cell);
            let fine: Vec<usize> = (0..CHANNELS)
                .map(|c| self.bin(c, row[c], BINS_PAIR))
                .collect();
            for (plane, &(a, b)) in planes.iter_mut().zip(&pairs) {
                plane[fine[a] * BINS_PAIR + fine[b]] = true;
            }
        }
        let occupied: usize = planes.iter().flatten().filter(|&&o| o).count();
        Coverage {
            full: full.len() as f64 / BINS_FULL.pow(CHANNELS as u32) as f64,
            pairs: occupied as f64 / (pairs.len() * BINS_PAIR * BINS_PAIR) as f64,
        }
    }
}

/// The input rows of a maneuver table (header [`MANEUVER_HEADER`]).
pub fn rows_of(table: &Table) -> Vec<Row> {
    let cols: Vec<&[f64]> = MANEUVER_HEADER[1..]
        .iter()
        .filter_map(|name| table.column(name))
        .collect();
    assert_eq!(
        cols.len(),
        CHANNELS,
        "a maneuver table has the seven input columns"
    );
    (0..table.len())
        .map(|k| std::array::from_fn(|c| cols[c][k]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_grid() -> Grid {
        Grid {
            lo: [0.0; CHANNELS],
            hi: [1.0; CHANNELS],
        }
    }

    #[test]
    fn one_point_fills_one_cell_and_the_lattice_fills_all() {
        let g = unit_grid();
        let one = g.coverage(&[[0.5; CHANNELS]]);
        assert_eq!(one.full, 1.0 / 16_384.0);
        assert_eq!(one.pairs, 0.01);
        // every cell centre of the 7-D grid: the full grid, and every
        // projected cell of the coarser 4-bin lattice (16 of 100 per plane)
        let lattice: Vec<Row> = (0..16_384usize)
            .map(|i| std::array::from_fn(|c| ((i / 4usize.pow(c as u32)) % 4) as f64 / 4.0 + 0.125))
            .collect();
        let all = g.coverage(&lattice);
        assert_eq!(all.full, 1.0);
        assert_eq!(all.pairs, 0.16);
    }

    #[test]
    fn samples_outside_the_box_count_in_the_edge_cells() {
        let g = unit_grid();
        let c = g.coverage(&[
            [-5.0; CHANNELS],
            [0.01; CHANNELS],
            [7.0; CHANNELS],
            [0.99; CHANNELS],
        ]);
        assert_eq!(c.full, 2.0 / 16_384.0);
        assert_eq!(c.pairs, 0.02);
    }
}
