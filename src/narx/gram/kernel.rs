//! The register-blocked microkernel of the Gram update: a `4M x 4` tile of
//! `G` plus the products of `n` packed rows, `C += A B^T` with `A` the
//! `4M` entries and `B` the 4 entries of each row.
//!
//! `M = 2`: per input row, two vector loads of `A`, four broadcasts of `B`
//! and eight FMAs into eight accumulator registers, which stay in
//! registers for the whole depth `n`. Measured on the 2-vCPU EPYC (one
//! 256-bit FMA per cycle) this runs at the FMA peak; a 12 x 4 tile needs 17
//! registers with `A` loaded (it spills) or twelve broadcasts per row with
//! `B` loaded, and both were 10-25 % slower. Every entry is summed in row
//! order whatever the caller's thread count: results stay deterministic.

/// Four consecutive entries of one row, aligned for 256-bit loads.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct Quad(pub [f64; 4]);

/// `c[j][p] += sum_r a[p ld + r] b[r][j]` for `p < M`, `j < 4`: `a` holds
/// `M` panels of `n` quads `ld` apart, `b` one panel, `c` column `j` of
/// the tile at quads `j * ldc + p`.
pub fn update<const M: usize>(
    a: &[Quad],
    ld: usize,
    b: &[Quad],
    n: usize,
    c: &mut [Quad],
    ldc: usize,
) {
    assert!(n <= ld && a.len() >= (M - 1) * ld + n && b.len() >= n);
    assert!(ldc >= M && c.len() >= 3 * ldc + M);
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA; the bounds were checked above.
        unsafe { update_fma::<M>(a, ld, b, n, c, ldc) };
        return;
    }
    update_portable::<M>(a, ld, b, n, c, ldc);
}

fn update_portable<const M: usize>(
    a: &[Quad],
    ld: usize,
    b: &[Quad],
    n: usize,
    c: &mut [Quad],
    ldc: usize,
) {
    for p in 0..M {
        let mut acc = [[0.0; 4]; 4];
        for (aq, bq) in a[p * ld..p * ld + n].iter().zip(b) {
            for (col, bj) in acc.iter_mut().zip(bq.0) {
                for (s, ai) in col.iter_mut().zip(aq.0) {
                    *s += ai * bj;
                }
            }
        }
        for (j, col) in acc.iter().enumerate() {
            for (s, v) in c[j * ldc + p].0.iter_mut().zip(col) {
                *s += v;
            }
        }
    }
}

/// # Safety
/// AVX2 and FMA must be available and the bounds of [`update`] hold.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn update_fma<const M: usize>(
    a: &[Quad],
    ld: usize,
    b: &[Quad],
    n: usize,
    c: &mut [Quad],
    ldc: usize,
) {
    use std::arch::x86_64::*;
    let (ap, bp) = (a.as_ptr() as *const f64, b.as_ptr() as *const f64);
    let mut acc = [[_mm256_setzero_pd(); 4]; M];
    for r in 0..n {
        let mut av = [_mm256_setzero_pd(); M];
        for (p, v) in av.iter_mut().enumerate() {
            // SAFETY: quad `p ld + r < (M - 1) ld + n <= a.len()`, aligned.
            *v = unsafe { _mm256_load_pd(ap.add(4 * (p * ld + r))) };
        }
        for j in 0..4 {
            // SAFETY: entry `j` of quad `r < n <= b.len()`.
            let bj = unsafe { _mm256_broadcast_sd(&*bp.add(4 * r + j)) };
            for (s, v) in acc.iter_mut().zip(&av) {
                s[j] = _mm256_fmadd_pd(*v, bj, s[j]);
            }
        }
    }
    for (p, cols) in acc.iter().enumerate() {
        for (j, s) in cols.iter().enumerate() {
            let q = c[j * ldc + p].0.as_mut_ptr();
            // SAFETY: `q` is one aligned quad of `c`.
            unsafe { _mm256_store_pd(q, _mm256_add_pd(_mm256_load_pd(q), *s)) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quads(n: usize, seed: usize) -> Vec<Quad> {
        (0..n)
            .map(|i| {
                Quad(std::array::from_fn(|l| {
                    ((i * 4 + l + seed) * 7919 % 1013) as f64 - 500.0
                }))
            })
            .collect()
    }

    /// The dispatched kernel (FMA here) and the portable one agree exactly
    /// on exactly representable sums (integers).
    #[test]
    fn fma_and_portable_kernels_agree() {
        let (n, ld, ldc) = (37, 40, 3);
        let (a, b) = (quads(2 * ld, 1), quads(n, 2));
        let mut c1 = quads(4 * ldc, 3);
        let mut c2 = c1.clone();
        update::<2>(&a, ld, &b, n, &mut c1, ldc);
        update_portable::<2>(&a, ld, &b, n, &mut c2, ldc);
        assert_eq!(c1, c2);
        let mut c3 = quads(4 * ldc, 3);
        update::<1>(&a, ld, &b, n, &mut c3, ldc);
        for j in 0..4 {
            assert_eq!(c3[j * ldc], c1[j * ldc]);
        }
    }
}
