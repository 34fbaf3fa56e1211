//! Blocked accumulation of a Gram matrix `G = sum_r v_r v_r^T` without
//! storing all rows `v_r` (the Jacobian of 500 000 error terms would be
//! 800 MB).
//!
//! A producer fills blocks of [`BLOCK`] rows, written straight into
//! panels of one 64-byte line per row (see [`kernel`]); each block is
//! folded into the upper triangle of `G`, one rayon task per panel-wide
//! column strip. Producing the next [`BATCH`] blocks overlaps with
//! folding the current ones (`rayon::join` on two buffers), so the
//! sequential producer and the parallel fold share both cores.
//!
//! Two precisions ([`Precision`]): exact f64 products (the default), or
//! f32 products summed in f32 over one block (at most [`BLOCK`] rows) and
//! in f64 across blocks — twice the SIMD width. The gradient `J^T e` is
//! always summed in f64 by the callers; only the curvature `J^T J` is
//! rounded. Measured on the 2-vCPU Xeon (AVX-512, one thread, CPU time):
//! f64 AVX2 33, f64 AVX-512 53, f32 AVX-512 95 G elements/s; an a_wc
//! closed-loop epoch 590 ms (f64) against 419 ms (f32). The f32 Gram is
//! within `3e-8` of the largest entry on the a_wc closed-loop Jacobian,
//! yet that noise floor lies above trainbr's `alpha / beta`: the effective
//! parameters come out about 30 lower and the closed-loop test error
//! worse on most seeds (`weights/TRAINER.md`), so f32 is opt-in.
//!
//! Determinism: block boundaries depend only on the producer, every entry
//! of `G` belongs to one strip and is summed in the same order whichever
//! thread runs it, and the kernels of one precision give the same bits on
//! every instruction set, so the result is bit-identical on 1 or 2
//! threads and on any CPU.

mod kernel;

pub use kernel::Isa;
use kernel::{update_f32, update_f64, Rows, L32, L64};
use nalgebra::DMatrix;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Rows per block: the packed block of the a_wc network (`P = 223` with
/// the rack input: 28 f64 panels, 460 KB) stays in L2 while all its strips
/// are folded.
pub const BLOCK: usize = 256;
/// Lines between panels: one more than [`BLOCK`], so the 16 KB stride of
/// a row's lines does not map them all to one L1 cache set.
const LD: usize = BLOCK + 1;
/// Blocks per hand-over between the producer and the fold: at one block
/// (about 0.2 ms of work each side for the a_wc closed loop) 14 % of a
/// training run's profile was futex wake-ups and sleeps; with 8, one
/// a_wc restart went from 80 to 59 s (`weights/TRAINER.md`).
const BATCH: usize = 8;

/// Arithmetic of the Gram products.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    /// f64 products and sums: the exact trainer.
    #[default]
    F64,
    /// f32 products, f32 sums within a block, f64 across blocks.
    F32,
}

impl Precision {
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }

    /// Entries per panel (one 64-byte line).
    fn width(self) -> usize {
        match self {
            Precision::F64 => 8,
            Precision::F32 => 16,
        }
    }
}

impl std::str::FromStr for Precision {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "f64" => Ok(Precision::F64),
            "f32" => Ok(Precision::F32),
            other => Err(format!("unknown Gram precision `{other}` (f64 or f32)")),
        }
    }
}

/// Packed panels: entries `w q..w q + w` of row `r` at line `q LD + r`,
/// zero-padded.
enum Packed {
    F64(Vec<L64>),
    F32(Vec<L32>),
}

/// Rows being collected for one fold.
pub struct Block {
    dim: usize,
    len: usize,
    packed: Packed,
}

impl Block {
    fn new(dim: usize, precision: Precision) -> Self {
        let lines = LD * dim.div_ceil(precision.width());
        let packed = match precision {
            Precision::F64 => Packed::F64(vec![L64::default(); lines]),
            Precision::F32 => Packed::F32(vec![L32::default(); lines]),
        };
        Self {
            dim,
            len: 0,
            packed,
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
        match &mut self.packed {
            Packed::F64(p) => {
                for (q, v) in row.chunks(8).enumerate() {
                    let line = &mut p[q * LD + r].0;
                    line[..v.len()].copy_from_slice(v);
                    line[v.len()..].fill(0.0);
                }
            }
            Packed::F32(p) => {
                for (q, v) in row.chunks(16).enumerate() {
                    let line = &mut p[q * LD + r].0;
                    for (d, s) in line.iter_mut().zip(v) {
                        *d = *s as f32;
                    }
                    line[v.len()..].fill(0.0);
                }
            }
        }
    }
}

/// [`BATCH`] blocks, filled in one go and folded in order: the unit of
/// overlap between producer and fold. Folding block by block keeps every
/// sum as it is; only the threads meet [`BATCH`] times less often.
struct Batch {
    blocks: Vec<Block>,
    /// Blocks holding rows, from the first.
    used: usize,
}

impl Batch {
    fn new(dim: usize, precision: Precision) -> Self {
        Self {
            blocks: (0..BATCH).map(|_| Block::new(dim, precision)).collect(),
            used: 0,
        }
    }

    /// Fill blocks in order until `fill` pushes none (returns `false`: the
    /// rows are exhausted) or every block is used (returns `true`).
    fn fill(&mut self, fill: &mut impl FnMut(&mut Block)) -> bool {
        self.used = 0;
        for b in &mut self.blocks {
            b.len = 0;
            fill(b);
            if b.len == 0 {
                return false;
            }
            self.used += 1;
        }
        true
    }
}

/// Panels `g..` against panel `t` of the first `n` rows.
fn rows<L>(p: &[L], g: usize, t: usize, n: usize) -> Rows<'_, L> {
    Rows {
        a: &p[g * LD..],
        ld: LD,
        b: &p[t * LD..],
        n,
    }
}

/// The upper triangle of `G` as column strips: strip `t` holds columns
/// `w t..w t + w`, column `j` at `j ld..j ld + ld` (`ld = w panels`, rows
/// `0..w (t + 1)` used).
struct Strips {
    dim: usize,
    width: usize,
    panels: usize,
    isa: Isa,
    c: Vec<f64>,
}

impl Strips {
    fn new(dim: usize, precision: Precision, isa: Isa) -> Self {
        let width = precision.width();
        let panels = dim.div_ceil(width);
        Self {
            dim,
            width,
            panels,
            isa,
            c: vec![0.0; width * width * panels * panels],
        }
    }

    fn ldc(&self) -> usize {
        self.width * self.panels
    }

    fn fold(&mut self, b: &Block) {
        let n = b.len;
        if n == 0 {
            return;
        }
        let (w, ldc, isa) = (self.width, self.ldc(), self.isa);
        let mr = isa.tile_panels();
        self.c
            .par_chunks_mut(w * ldc)
            .enumerate()
            .for_each(|(t, strip)| {
                for g in (0..=t).step_by(mr) {
                    let (m, c) = ((t + 1 - g).min(mr), &mut strip[g * w..]);
                    match &b.packed {
                        Packed::F64(p) => update_f64(isa, m, rows(p, g, t, n), c, ldc),
                        Packed::F32(p) => update_f32(isa, m, rows(p, g, t, n), c, ldc),
                    }
                }
            });
    }

    /// The full symmetric `dim x dim` matrix.
    fn finish(self) -> DMatrix<f64> {
        let (w, ldc) = (self.width, self.ldc());
        let mut g = DMatrix::zeros(self.dim, self.dim);
        for c in 0..self.dim {
            let col = &self.c[(c / w) * w * ldc + (c % w) * ldc..];
            for r in 0..=c {
                g[(r, c)] = col[r];
                g[(c, r)] = col[r];
            }
        }
        g
    }
}

/// `sum_r v_r v_r^T` (`dim x dim`) over the rows `fill` pushes, in
/// `precision` on the widest kernels of this CPU ([`Isa::detect`]): each
/// call pushes rows into an empty [`Block`] while it has rows and room,
/// and a call that pushes none ends the sum. `fill` runs on one thread at
/// a time, in order, concurrently with folding the previous blocks.
pub fn gram(dim: usize, precision: Precision, fill: impl FnMut(&mut Block) + Send) -> DMatrix<f64> {
    gram_on(Isa::detect(), dim, precision, fill)
}

/// [`gram`] on the kernels of `isa` (which must be available: benchmarks
/// and tests compare the instruction sets).
pub fn gram_on(
    isa: Isa,
    dim: usize,
    precision: Precision,
    mut fill: impl FnMut(&mut Block) + Send,
) -> DMatrix<f64> {
    assert!(isa.available(), "{} kernels on this CPU", isa.name());
    let mut strips = Strips::new(dim, precision, isa);
    let (mut cur, mut next) = (Batch::new(dim, precision), Batch::new(dim, precision));
    let mut more = cur.fill(&mut fill);
    while cur.used > 0 && dim > 0 {
        rayon::join(
            || {
                next.used = 0;
                if more {
                    more = next.fill(&mut fill);
                }
            },
            || cur.blocks[..cur.used].iter().for_each(|b| strips.fold(b)),
        );
        std::mem::swap(&mut cur, &mut next);
    }
    strips.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(dim: usize, rows: usize) -> Vec<f64> {
        (0..rows * dim)
            .map(|i| ((i * 7919 % 1013) as f64 / 1013.0) - 0.5)
            .collect()
    }

    fn run(isa: Isa, precision: Precision, dim: usize, v: &[f64]) -> DMatrix<f64> {
        let mut r = 0;
        let n = v.len() / dim.max(1);
        gram_on(isa, dim, precision, |b| {
            while r < n && b.room() > 0 {
                b.push(&v[r * dim..(r + 1) * dim]);
                r += 1;
            }
        })
    }

    fn isas() -> impl Iterator<Item = Isa> {
        [Isa::Avx512, Isa::Avx2, Isa::Portable]
            .into_iter()
            .filter(|i| i.available())
    }

    /// f64 to rounding; f32 to its stated tolerance, `4e-6` of the largest
    /// entry (f32 rounds each product to `6e-8`; a block sums 256).
    #[test]
    fn blocked_gram_equals_dense_product() {
        for dim in [1, 4, 5, 12, 17, 37, 203] {
            let v = rows(dim, 2 * BLOCK + 123);
            let m = DMatrix::from_row_slice(2 * BLOCK + 123, dim, &v);
            let want = m.transpose() * &m;
            for isa in isas() {
                for (precision, tol) in [(Precision::F64, 1e-13), (Precision::F32, 4e-6)] {
                    let got = run(isa, precision, dim, &v);
                    let err = (&got - &want).abs().max() / want.abs().max();
                    assert!(
                        err <= tol,
                        "dim {dim} {} {}: relative error {err:e}",
                        isa.name(),
                        precision.name()
                    );
                }
            }
        }
        assert_eq!(
            run(Isa::detect(), Precision::F32, 7, &[]),
            DMatrix::zeros(7, 7)
        );
    }

    /// More rows than two batches, the last one partial: blocks are handed
    /// over and folded in order across batches, and a batch that ends
    /// early ends the sum.
    #[test]
    fn rows_over_several_batches_give_the_dense_product() {
        let (dim, n) = (37, 2 * BATCH * BLOCK + 3 * BLOCK + 7);
        let v = rows(dim, n);
        let m = DMatrix::from_row_slice(n, dim, &v);
        let want = m.transpose() * &m;
        let got = run(Isa::detect(), Precision::F64, dim, &v);
        let err = (&got - &want).abs().max() / want.abs().max();
        assert!(err <= 1e-13, "relative error {err:e}");
    }

    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let (dim, n) = (203, 3 * BLOCK + 5);
        let v: Vec<f64> = (0..n * dim).map(|i| (i as f64 * 0.37).sin()).collect();
        for precision in [Precision::F64, Precision::F32] {
            let want = run(Isa::Portable, precision, dim, &v);
            for isa in isas() {
                assert_eq!(
                    run(isa, precision, dim, &v),
                    want,
                    "{} {}",
                    isa.name(),
                    precision.name()
                );
            }
        }
    }

    #[test]
    fn gram_is_identical_on_one_and_two_threads() {
        let (dim, n) = (203, 3 * BLOCK + 5);
        let v: Vec<f64> = (0..n * dim).map(|i| (i as f64 * 0.37).sin()).collect();
        for precision in [Precision::F64, Precision::F32] {
            let on = |threads| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                pool.install(|| run(Isa::detect(), precision, dim, &v))
            };
            assert_eq!(on(1), on(2), "{}", precision.name());
        }
    }
}
