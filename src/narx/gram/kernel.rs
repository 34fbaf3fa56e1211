//! The register-blocked microkernels of the Gram update: one tile of `G`
//! plus the products of `n` packed rows, `C += A B^T`, with `A` the
//! entries of `m` panels and `B` those of one panel of each row.
//!
//! A panel is one 64-byte [`Line`] per row: 8 entries in f64, 16 in f32
//! (the products in f32, each tile's sums over a block in f32, added into
//! the f64 `G` once per block; see [`super::Precision`]). The tile is `m`
//! panels high and one panel wide, kept in registers over the whole depth
//! `n`:
//!
//! - AVX-512: `m <= 2` zmm of `A` x 8 broadcast columns of `B` per pass
//!   (16 accumulators), one pass (f64) or two (f32). Per row: `m` loads,
//!   8 broadcasts, `8 m` FMAs.
//! - AVX2: one panel (2 ymm) x 4 broadcast columns per pass (8
//!   accumulators), the microkernel measured fastest on the 2-vCPU EPYC
//!   (a 12 x 4 tile spills or needs 12 broadcasts a row: 10-25 % slower).
//! - portable: the same sums with `mul_add` (aarch64 `fmla`).
//!
//! Every entry is one chain of fused multiply-adds over the rows in order,
//! started from zero, then added to `G`: the kernels of one precision give
//! bit-identical results on every instruction set (and the f64 ones the
//! same bits as the AVX2 kernel before the AVX-512 path existed), whatever
//! the caller's thread count.

/// One row's entries of one panel, aligned to a cache line.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(64))]
pub struct Line<T>(pub T);

/// 8 f64 entries.
pub type L64 = Line<[f64; 8]>;
/// 16 f32 entries.
pub type L32 = Line<[f32; 16]>;

/// Microkernel instruction set, chosen at run time ([`Isa::detect`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Isa {
    /// AVX-512F (`zmm`, 32 registers).
    Avx512,
    /// AVX2 with FMA.
    Avx2,
    /// Plain Rust, any target.
    Portable,
}

impl Isa {
    /// The widest instruction set this CPU has.
    pub fn detect() -> Self {
        [Isa::Avx512, Isa::Avx2]
            .into_iter()
            .find(|i| i.available())
            .unwrap_or(Isa::Portable)
    }

    /// Whether this CPU can run the kernels of `self`.
    pub fn available(self) -> bool {
        match self {
            Isa::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Isa::Avx512 => std::arch::is_x86_feature_detected!("avx512f"),
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => {
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
            }
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// Panels of `A` per tile.
    pub fn tile_panels(self) -> usize {
        match self {
            Isa::Avx512 => 2,
            Isa::Avx2 | Isa::Portable => 1,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Isa::Avx512 => "avx512",
            Isa::Avx2 => "avx2",
            Isa::Portable => "portable",
        }
    }
}

/// The rows of one kernel call: `a` holds the tile's panels of `n` lines,
/// `ld` apart, `b` the panel of its columns.
#[derive(Clone, Copy)]
pub struct Rows<'a, L> {
    pub a: &'a [L],
    pub ld: usize,
    pub b: &'a [L],
    pub n: usize,
}

/// Bounds every kernel relies on: `m` panels of `n` lines `ld` apart in
/// `a`, `n` lines in `b`, and `c` holding column `j < w` of the tile at
/// `j ldc .. j ldc + m w`.
fn check<L>(m: usize, w: usize, r: &Rows<L>, c: &[f64], ldc: usize) {
    assert!((1..=2).contains(&m) && r.n <= r.ld && r.b.len() >= r.n);
    assert!(r.a.len() >= (m - 1) * r.ld + r.n);
    assert!(ldc >= m * w && c.len() >= (w - 1) * ldc + m * w);
}

/// `c[j ldc + i] += sum_r a_r[i] b_r[j]` over `m` panels of `a` (entries
/// `i < 8 m`), f64.
pub fn update_f64(isa: Isa, m: usize, r: Rows<L64>, c: &mut [f64], ldc: usize) {
    check(m, 8, &r, c, ldc);
    assert!(isa.available(), "{} kernel on this CPU", isa.name());
    match isa {
        // SAFETY: the CPU has the features (asserted) and the bounds hold.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe {
            match m {
                1 => x86::avx512_f64::<1>(r, c, ldc),
                _ => x86::avx512_f64::<2>(r, c, ldc),
            }
        },
        // SAFETY: as above.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::avx2_f64(m, r, c, ldc) },
        _ => portable::<8, f64, _>(m, r, c, ldc),
    }
}

/// As [`update_f64`] with f32 products summed in f32 over the `n` rows.
pub fn update_f32(isa: Isa, m: usize, r: Rows<L32>, c: &mut [f64], ldc: usize) {
    check(m, 16, &r, c, ldc);
    assert!(isa.available(), "{} kernel on this CPU", isa.name());
    match isa {
        // SAFETY: the CPU has the features (asserted) and the bounds hold.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx512 => unsafe {
            match m {
                1 => x86::avx512_f32::<1>(r, c, ldc),
                _ => x86::avx512_f32::<2>(r, c, ldc),
            }
        },
        // SAFETY: as above.
        #[cfg(target_arch = "x86_64")]
        Isa::Avx2 => unsafe { x86::avx2_f32(m, r, c, ldc) },
        _ => portable::<16, f32, _>(m, r, c, ldc),
    }
}

/// Scalar entries of the kernels.
trait Entry: Copy + Default {
    fn fma(self, b: Self, acc: Self) -> Self;
    fn wide(self) -> f64;
}

impl Entry for f64 {
    fn fma(self, b: f64, acc: f64) -> f64 {
        self.mul_add(b, acc)
    }
    fn wide(self) -> f64 {
        self
    }
}

impl Entry for f32 {
    fn fma(self, b: f32, acc: f32) -> f32 {
        self.mul_add(b, acc)
    }
    fn wide(self) -> f64 {
        f64::from(self)
    }
}

/// The reference sums. `mul_add` is one instruction on aarch64 and on x86
/// with FMA; on an x86 without FMA (pre-2013) it is a libm call, slow but
/// bit-identical to the SIMD kernels.
fn portable<const W: usize, T: Entry, L: AsRef<[T]>>(
    m: usize,
    r: Rows<L>,
    c: &mut [f64],
    ldc: usize,
) {
    let Rows { a, ld, b, n } = r;
    for p in 0..m {
        let mut acc = [[T::default(); W]; W];
        for (al, bl) in a[p * ld..p * ld + n].iter().zip(b) {
            let (al, bl) = (al.as_ref(), bl.as_ref());
            for (col, &bj) in acc.iter_mut().zip(bl) {
                for (s, &ai) in col.iter_mut().zip(al) {
                    *s = ai.fma(bj, *s);
                }
            }
        }
        for (j, col) in acc.iter().enumerate() {
            let dst = &mut c[j * ldc + p * W..j * ldc + (p + 1) * W];
            for (d, s) in dst.iter_mut().zip(col) {
                *d += s.wide();
            }
        }
    }
}

impl<T, const W: usize> AsRef<[T]> for Line<[T; W]> {
    fn as_ref(&self) -> &[T] {
        &self.0
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    //! The SIMD kernels. Callers check the CPU features and the bounds of
    //! [`super::check`]; every pointer offset below stays inside them.
    use super::{Rows, L32, L64};
    use std::arch::x86_64::*;

    /// # Safety
    /// AVX-512F, bounds of [`super::check`] with `m = M`, `w = 8`.
    #[target_feature(enable = "avx512f")]
    pub unsafe fn avx512_f64<const M: usize>(r: Rows<L64>, c: &mut [f64], ldc: usize) {
        let Rows { a, ld, b, n } = r;
        let (ap, bp) = (a.as_ptr() as *const f64, b.as_ptr() as *const f64);
        let mut acc = [[_mm512_setzero_pd(); 8]; M];
        for r in 0..n {
            let mut av = [_mm512_setzero_pd(); M];
            for (p, v) in av.iter_mut().enumerate() {
                // SAFETY: line `p ld + r < (M - 1) ld + n <= a.len()`, aligned.
                *v = unsafe { _mm512_load_pd(ap.add(8 * (p * ld + r))) };
            }
            for j in 0..8 {
                // SAFETY: entry `j` of line `r < n <= b.len()`.
                let bj = _mm512_set1_pd(unsafe { *bp.add(8 * r + j) });
                for (s, v) in acc.iter_mut().zip(&av) {
                    s[j] = _mm512_fmadd_pd(*v, bj, s[j]);
                }
            }
        }
        for (p, cols) in acc.iter().enumerate() {
            for (j, s) in cols.iter().enumerate() {
                let q = c[j * ldc + 8 * p..j * ldc + 8 * p + 8].as_mut_ptr();
                // SAFETY: `q` starts 8 entries of `c`.
                unsafe { _mm512_storeu_pd(q, _mm512_add_pd(_mm512_loadu_pd(q), *s)) };
            }
        }
    }

    /// # Safety
    /// AVX-512F, bounds of [`super::check`] with `m = M`, `w = 16`.
    #[target_feature(enable = "avx512f")]
    pub unsafe fn avx512_f32<const M: usize>(r: Rows<L32>, c: &mut [f64], ldc: usize) {
        let Rows { a, ld, b, n } = r;
        let (ap, bp) = (a.as_ptr() as *const f32, b.as_ptr() as *const f32);
        for half in 0..2 {
            let mut acc = [[_mm512_setzero_ps(); 8]; M];
            for r in 0..n {
                let mut av = [_mm512_setzero_ps(); M];
                for (p, v) in av.iter_mut().enumerate() {
                    // SAFETY: line `p ld + r < (M - 1) ld + n <= a.len()`, aligned.
                    *v = unsafe { _mm512_load_ps(ap.add(16 * (p * ld + r))) };
                }
                for j in 0..8 {
                    // SAFETY: entry `8 half + j < 16` of line `r < n <= b.len()`.
                    let bj = _mm512_set1_ps(unsafe { *bp.add(16 * r + 8 * half + j) });
                    for (s, v) in acc.iter_mut().zip(&av) {
                        s[j] = _mm512_fmadd_ps(*v, bj, s[j]);
                    }
                }
            }
            for (p, cols) in acc.iter().enumerate() {
                for (j, s) in cols.iter().enumerate() {
                    let o = (8 * half + j) * ldc + 16 * p;
                    let q = c[o..o + 16].as_mut_ptr();
                    let lo = _mm512_cvtps_pd(_mm512_castps512_ps256(*s));
                    let hi = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(
                        _mm512_castps_pd(*s),
                    )));
                    // SAFETY: `q` starts 16 entries of `c`.
                    unsafe {
                        _mm512_storeu_pd(q, _mm512_add_pd(_mm512_loadu_pd(q), lo));
                        _mm512_storeu_pd(q.add(8), _mm512_add_pd(_mm512_loadu_pd(q.add(8)), hi));
                    }
                }
            }
        }
    }

    /// # Safety
    /// AVX2 and FMA, bounds of [`super::check`] with `w = 8`.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn avx2_f64(m: usize, r: Rows<L64>, c: &mut [f64], ldc: usize) {
        let Rows { a, ld, b, n } = r;
        let (ap, bp) = (a.as_ptr() as *const f64, b.as_ptr() as *const f64);
        for p in 0..m {
            for quarter in 0..2 {
                let mut acc = [[_mm256_setzero_pd(); 4]; 2];
                for r in 0..n {
                    let l = ap.wrapping_add(8 * (p * ld + r));
                    // SAFETY: line `p ld + r < a.len()`, aligned.
                    let av = unsafe { [_mm256_load_pd(l), _mm256_load_pd(l.add(4))] };
                    for j in 0..4 {
                        // SAFETY: entry `4 quarter + j < 8` of line `r < b.len()`.
                        let bj = unsafe { _mm256_broadcast_sd(&*bp.add(8 * r + 4 * quarter + j)) };
                        for (s, v) in acc.iter_mut().zip(&av) {
                            s[j] = _mm256_fmadd_pd(*v, bj, s[j]);
                        }
                    }
                }
                for (h, cols) in acc.iter().enumerate() {
                    for (j, s) in cols.iter().enumerate() {
                        let o = (4 * quarter + j) * ldc + 8 * p + 4 * h;
                        let q = c[o..o + 4].as_mut_ptr();
                        // SAFETY: `q` starts 4 entries of `c`.
                        unsafe { _mm256_storeu_pd(q, _mm256_add_pd(_mm256_loadu_pd(q), *s)) };
                    }
                }
            }
        }
    }

    /// # Safety
    /// AVX2 and FMA, bounds of [`super::check`] with `w = 16`.
    #[target_feature(enable = "avx2,fma")]
    pub unsafe fn avx2_f32(m: usize, r: Rows<L32>, c: &mut [f64], ldc: usize) {
        let Rows { a, ld, b, n } = r;
        let (ap, bp) = (a.as_ptr() as *const f32, b.as_ptr() as *const f32);
        for p in 0..m {
            for quarter in 0..4 {
                let mut acc = [[_mm256_setzero_ps(); 4]; 2];
                for r in 0..n {
                    let l = ap.wrapping_add(16 * (p * ld + r));
                    // SAFETY: line `p ld + r < a.len()`, aligned.
                    let av = unsafe { [_mm256_load_ps(l), _mm256_load_ps(l.add(8))] };
                    for j in 0..4 {
                        // SAFETY: entry `4 quarter + j < 16` of line `r < b.len()`.
                        let bj = unsafe { _mm256_broadcast_ss(&*bp.add(16 * r + 4 * quarter + j)) };
                        for (s, v) in acc.iter_mut().zip(&av) {
                            s[j] = _mm256_fmadd_ps(*v, bj, s[j]);
                        }
                    }
                }
                for (h, cols) in acc.iter().enumerate() {
                    for (j, s) in cols.iter().enumerate() {
                        let o = (4 * quarter + j) * ldc + 16 * p + 8 * h;
                        let q = c[o..o + 8].as_mut_ptr();
                        let lo = _mm256_cvtps_pd(_mm256_castps256_ps128(*s));
                        let hi = _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(*s));
                        // SAFETY: `q` starts 8 entries of `c`.
                        unsafe {
                            _mm256_storeu_pd(q, _mm256_add_pd(_mm256_loadu_pd(q), lo));
                            _mm256_storeu_pd(
                                q.add(4),
                                _mm256_add_pd(_mm256_loadu_pd(q.add(4)), hi),
                            );
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines<T: Copy, const W: usize>(
        n: usize,
        seed: u64,
        f: impl Fn(f64) -> T,
    ) -> Vec<Line<[T; W]>> {
        let mut s = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        (0..n)
            .map(|_| {
                Line(std::array::from_fn(|_| {
                    s ^= s << 13;
                    s ^= s >> 7;
                    s ^= s << 17;
                    f((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
                }))
            })
            .collect()
    }

    /// Every instruction set this CPU has gives the portable kernel's bits,
    /// on random data, for both tile heights.
    #[test]
    fn every_available_kernel_matches_the_portable_one() {
        let (n, ld) = (37, 40);
        for m in 1..=2 {
            let (a, b) = (
                lines::<f64, 8>(2 * ld, 1, |v| v),
                lines::<f64, 8>(n, 2, |v| v),
            );
            let (a32, b32) = (
                lines::<f32, 16>(2 * ld, 3, |v| v as f32),
                lines::<f32, 16>(n, 4, |v| v as f32),
            );
            let c0: Vec<f64> = lines::<f64, 8>(64, 5, |v| v)
                .iter()
                .flat_map(|l| l.0)
                .collect();
            let run64 = |isa| {
                let mut c = c0.clone();
                update_f64(
                    isa,
                    m,
                    Rows {
                        a: &a,
                        ld,
                        b: &b,
                        n,
                    },
                    &mut c,
                    2 * 16,
                );
                c
            };
            let run32 = |isa| {
                let mut c = c0.clone();
                update_f32(
                    isa,
                    m,
                    Rows {
                        a: &a32,
                        ld,
                        b: &b32,
                        n,
                    },
                    &mut c,
                    2 * 16,
                );
                c
            };
            let (want64, want32) = (run64(Isa::Portable), run32(Isa::Portable));
            for isa in [Isa::Avx512, Isa::Avx2]
                .into_iter()
                .filter(|i| i.available())
            {
                assert_eq!(run64(isa), want64, "{} f64, m = {m}", isa.name());
                assert_eq!(run32(isa), want32, "{} f32, m = {m}", isa.name());
            }
        }
    }

    #[test]
    fn detected_isa_is_available() {
        assert!(Isa::detect().available());
        assert!(Isa::Portable.available());
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx512f") {
            assert_eq!(Isa::detect(), Isa::Avx512);
        }
    }
}
