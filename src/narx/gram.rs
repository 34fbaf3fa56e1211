//! Blocked accumulation of a Gram matrix `G = sum_r v_r v_r^T` without
//! storing all rows `v_r` (the Jacobian of 500 000 error terms would be
//! 800 MB).
//!
//! A producer fills blocks of [`BLOCK`] rows, written straight into
//! panels of 4 entries (see [`kernel`]); each block is folded into the
//! upper triangle of `G`, one rayon task per 4-column strip. Producing the
//! next block overlaps with folding the current one (`rayon::join` on two
//! buffers), so the sequential producer and the parallel fold share both
//! cores.
//!
//! Determinism: block boundaries depend only on the producer, every entry
//! of `G` belongs to one strip and is summed in the same order whichever
//! thread runs it, so the result is bit-identical on 1 or 2 threads.

mod kernel;

use kernel::{update, Quad};
use nalgebra::DMatrix;
use rayon::prelude::*;

/// Rows per block: the packed block of the a_wc network (`P = 203`,
/// 416 KB) stays in L2 while all its strips are folded.
pub const BLOCK: usize = 256;
/// Quads between panels: one more than [`BLOCK`], so the 4 KB-aligned
/// stride of a row's quads does not map them all to one L1 cache set.
const LD: usize = BLOCK + 1;
/// Panels of `A` per microkernel call (tile height `4 MR`), see [`kernel`].
const MR: usize = 2;

/// Rows being collected for one fold.
pub struct Block {
    dim: usize,
    len: usize,
    /// Entries `4q..4q+4` of row `r` at quad `q LD + r`, zero-padded.
    packed: Vec<Quad>,
}

impl Block {
    fn new(dim: usize) -> Self {
        Self {
            dim,
            len: 0,
            packed: vec![Quad::default(); LD * dim.div_ceil(4)],
        }
    }

    /// Rows that still fit.
    pub fn room(&self) -> usize {
        BLOCK - self.len
    }

    /// Append a row of `dim` entries (`room() > 0`).
    #[inline]
    pub fn push(&mut self, row: &[f64]) {
        assert!(self.len < BLOCK && row.len() == self.dim, "Gram block row");
        let r = self.len;
        self.len += 1;
        let mut quads = row.chunks_exact(4);
        for (q, v) in (&mut quads).enumerate() {
            self.packed[q * LD + r] = Quad(v.try_into().expect("4 entries"));
        }
        let rest = quads.remainder();
        if !rest.is_empty() {
            let mut last = [0.0; 4];
            last[..rest.len()].copy_from_slice(rest);
            self.packed[(self.dim / 4) * LD + r] = Quad(last);
        }
    }
}

/// The upper triangle of `G` as column strips: strip `t` holds columns
/// `4t..4t+4`, column-major in quads (rows `0..4 (t + 1)` used).
struct Strips {
    dim: usize,
    panels: usize,
    c: Vec<Quad>,
}

impl Strips {
    fn new(dim: usize) -> Self {
        let panels = dim.div_ceil(4);
        Self {
            dim,
            panels,
            c: vec![Quad::default(); 4 * panels * panels],
        }
    }

    fn fold(&mut self, b: &Block) {
        let (q, n) = (self.panels, b.len);
        if n == 0 {
            return;
        }
        let a = &b.packed;
        self.c
            .par_chunks_mut(4 * q)
            .enumerate()
            .for_each(|(t, strip)| {
                let right = &a[t * LD..];
                for g in (0..=t).step_by(MR) {
                    let (left, c) = (&a[g * LD..], &mut strip[g..]);
                    match (t + 1 - g).min(MR) {
                        1 => update::<1>(left, LD, right, n, c, q),
                        _ => update::<MR>(left, LD, right, n, c, q),
                    }
                }
            });
    }

    /// The full symmetric `dim x dim` matrix.
    fn finish(self) -> DMatrix<f64> {
        let q = self.panels;
        let mut g = DMatrix::zeros(self.dim, self.dim);
        for c in 0..self.dim {
            let col = &self.c[(c / 4) * 4 * q + (c % 4) * q..];
            for r in 0..=c {
                let v = col[r / 4].0[r % 4];
                g[(r, c)] = v;
                g[(c, r)] = v;
            }
        }
        g
    }
}

/// `sum_r v_r v_r^T` (`dim x dim`) over the rows `fill` pushes: each call
/// pushes rows into an empty [`Block`] while it has rows and room, and a
/// call that pushes none ends the sum. `fill` runs on one thread at a
/// time, in order, concurrently with folding the previous block.
pub fn gram(dim: usize, mut fill: impl FnMut(&mut Block) + Send) -> DMatrix<f64> {
    let mut strips = Strips::new(dim);
    let (mut cur, mut next) = (Block::new(dim), Block::new(dim));
    fill(&mut cur);
    while cur.len > 0 && dim > 0 {
        rayon::join(
            || {
                next.len = 0;
                fill(&mut next)
            },
            || strips.fold(&cur),
        );
        std::mem::swap(&mut cur, &mut next);
    }
    strips.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(dim: usize, rows: usize) {
        let v: Vec<f64> = (0..rows * dim)
            .map(|i| ((i * 7919 % 1013) as f64 / 1013.0) - 0.5)
            .collect();
        let mut r = 0;
        let got = gram(dim, |b| {
            while r < rows && b.room() > 0 {
                b.push(&v[r * dim..(r + 1) * dim]);
                r += 1;
            }
        });
        let m = DMatrix::from_row_slice(rows, dim, &v);
        let want = m.transpose() * &m;
        let err = (&got - &want).abs().max();
        assert!(err <= 1e-9 * want.abs().max(), "dim {dim}: max error {err}");
    }

    #[test]
    fn blocked_gram_equals_dense_product() {
        for dim in [1, 4, 5, 12, 37, 203] {
            check(dim, 2 * BLOCK + 123);
        }
        check(7, 0);
    }

    #[test]
    fn gram_is_identical_on_one_and_two_threads() {
        let (dim, rows) = (203, 3 * BLOCK + 5);
        let v: Vec<f64> = (0..rows * dim).map(|i| (i as f64 * 0.37).sin()).collect();
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut r = 0;
            pool.install(|| {
                gram(dim, |b| {
                    while r < rows && b.room() > 0 {
                        b.push(&v[r * dim..(r + 1) * dim]);
                        r += 1;
                    }
                })
            })
        };
        assert_eq!(run(1), run(2));
    }
}
