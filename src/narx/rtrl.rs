//! Output sensitivities `S(k) = dy(k)/dw` step by step, open loop
//! (`S = J_k`, the feed-forward Jacobian) or closed loop by real-time
//! recurrent learning (MATLAB `fpderiv`):
//! `S(k) = J_k + sum_{l=1..n_y} A_k W1_fb,l S(k-l)`, `S = 0` before the
//! loop starts (delay states are targets there).
//!
//! The recurrent sum is one small product `C_k H_k` of the `N_y x n_y N_y`
//! coefficients `C_k = [A_k W1_fb,n_y .. A_k W1_fb,1]` and the stacked
//! history `H_k = [S(k-n_y); ..; S(k-1)]`. The history is a ring stored
//! twice over (slot `i` and `i + n_y`), so `H_k` is always one contiguous
//! `n_y N_y x P` matrix (slots `i..i + n_y`, `i = k mod n_y`) and the
//! product runs over contiguous rows, with FMA where the CPU has it.
//! `S(k)` is built in slot `i + n_y` (the spare copy of `S(k - n_y)`),
//! then copied to slot `i`.

use std::ops::Range;

use super::network::{Narx, Series};

/// One step's sensitivities, target and output.
pub struct Step<'s> {
    /// `S(k)`, `N_y x P` row-major.
    pub s: &'s [f64],
    pub t: &'s [f64],
    pub y: &'s [f64],
}

/// Runs the network from `start` to `range.end` and yields the steps in
/// `range`.
pub struct Sensitivities<'a> {
    net: &'a Narx,
    series: &'a Series,
    range: Range<usize>,
    recurrent: bool,
    k: usize,
    /// `2 n_y` slots of `N_y x P`: `S(j)` at `j % n_y` and `j % n_y + n_y`.
    ring: Vec<f64>,
    fb: Vec<f64>,
    x: Vec<f64>,
    h: Vec<f64>,
    y: Vec<f64>,
    /// `A_k = W2 diag(sigma')`, `N_y x N`.
    am: Vec<f64>,
    /// `W1_fb` in the history's order, `N x n_y N_y`: row `i` is
    /// `[W1_fb,n_y(i, ..), .., W1_fb,1(i, ..)]`.
    w_fb: Vec<f64>,
    /// `C_k = A_k w_fb`, `N_y x n_y N_y`.
    coef: Vec<f64>,
}

impl<'a> Sensitivities<'a> {
    /// `recurrent = false` is the open loop: targets fed back, `S = J_k`.
    pub fn new(
        net: &'a Narx,
        series: &'a Series,
        start: usize,
        range: Range<usize>,
        recurrent: bool,
    ) -> Self {
        let a = net.arch;
        let (n, ny, p) = (a.hidden, a.n_outputs, a.n_params());
        assert!(start >= a.max_delay() && range.start >= start && range.end <= series.len());
        Self {
            net,
            series,
            recurrent,
            k: start,
            ring: vec![0.0; 2 * a.n_y * ny * p],
            fb: series.y[..range.end * ny].to_vec(),
            x: vec![0.0; a.regressor_len()],
            h: vec![0.0; n],
            y: vec![0.0; ny],
            am: vec![0.0; ny * n],
            w_fb: (0..n)
                .flat_map(|i| {
                    let taps = &net.hidden_row(i)[a.input_taps()..a.regressor_len()];
                    taps.chunks_exact(ny).rev().flatten().copied()
                })
                .collect(),
            coef: vec![0.0; ny * a.n_y * ny],
            range,
        }
    }

    /// The next step of `range`, `None` after the last.
    pub fn next_step(&mut self) -> Option<Step<'_>> {
        loop {
            let k = self.k;
            if k >= self.range.end {
                return None;
            }
            self.advance(k);
            self.k += 1;
            if self.range.contains(&k) {
                break;
            }
        }
        let (k, a) = (self.k - 1, self.net.arch);
        let slot = a.n_outputs * a.n_params();
        let o = (k % a.n_y + a.n_y) * slot;
        Some(Step {
            s: &self.ring[o..o + slot],
            t: self.series.y_at(k),
            y: &self.y,
        })
    }

    fn advance(&mut self, k: usize) {
        let net = self.net;
        let a = net.arch;
        let (n, ny, r, p) = (a.hidden, a.n_outputs, a.regressor_len(), a.n_params());
        let rs = r + 1;
        let fb = if self.recurrent {
            &self.fb
        } else {
            &self.series.y
        };
        net.regressor(self.series, fb, k, &mut self.x);
        net.eval(&self.x, &mut self.h, &mut self.y);
        for (m, am) in self.am.chunks_exact_mut(n).enumerate() {
            for ((v, w), h) in am.iter_mut().zip(net.output_row(m)).zip(&self.h) {
                *v = w * a.activation.slope_from_output(*h);
            }
        }
        let slot = ny * p;
        let i = k % a.n_y;
        let (history, spare) = self.ring.split_at_mut((i + a.n_y) * slot);
        let cur = &mut spare[..slot];
        // Explicit part J_k.
        cur.iter_mut().for_each(|v| *v = 0.0);
        for (m, sm) in cur.chunks_exact_mut(p).enumerate() {
            for i in 0..n {
                let ami = self.am[m * n + i];
                let si = &mut sm[i * rs..(i + 1) * rs];
                for (sr, xr) in si[..r].iter_mut().zip(&self.x) {
                    *sr = ami * xr;
                }
                si[r] = ami;
            }
            let o = a.output_offset() + m * (n + 1);
            sm[o..o + n].copy_from_slice(&self.h);
            sm[o + n] = 1.0;
        }
        if !self.recurrent {
            return;
        }
        self.fb[k * ny..(k + 1) * ny].copy_from_slice(&self.y);
        // Recurrent part C_k H_k; history slots before `start` are zero.
        let hist = a.n_y * ny;
        for (cm, am) in self
            .coef
            .chunks_exact_mut(hist)
            .zip(self.am.chunks_exact(n))
        {
            cm.iter_mut().for_each(|v| *v = 0.0);
            for (ami, w) in am.iter().zip(self.w_fb.chunks_exact(hist)) {
                for (c, wt) in cm.iter_mut().zip(w) {
                    *c += ami * wt;
                }
            }
        }
        small_product(cur, &self.coef, &history[i * slot..], p);
        history[i * slot..(i + 1) * slot].copy_from_slice(cur);
    }
}

/// `out += coef * window`: `out` is `m x p`, `coef` `m x t`, `window`
/// `t x p`, all row-major (`t = coef.len() / m`).
fn small_product(out: &mut [f64], coef: &[f64], window: &[f64], p: usize) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        // SAFETY: the CPU has AVX-512F.
        unsafe { small_product_avx512(out, coef, window, p) };
        return;
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA.
        unsafe { small_product_fma(out, coef, window, p) };
        return;
    }
    small_product_body::<32>(out, coef, window, p, |a, b, c| a * b + c);
}

/// [`small_product_body`] compiled for AVX2 with fused multiply-adds.
///
/// # Safety
/// AVX2 and FMA must be available.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn small_product_fma(out: &mut [f64], coef: &[f64], window: &[f64], p: usize) {
    small_product_body::<32>(out, coef, window, p, f64::mul_add);
}

/// [`small_product_body`] for AVX-512: 64 columns are 8 `zmm`
/// accumulators. Each entry is the same chain of fused multiply-adds as
/// on AVX2, so both give the same bits.
///
/// # Safety
/// AVX-512F must be available.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,fma")]
unsafe fn small_product_avx512(out: &mut [f64], coef: &[f64], window: &[f64], p: usize) {
    small_product_body::<64>(out, coef, window, p, f64::mul_add);
}

/// The columns of each output row in groups of `WIDE`, then 16, 8, 4, 1.
#[inline(always)]
fn small_product_body<const WIDE: usize>(
    out: &mut [f64],
    coef: &[f64],
    window: &[f64],
    p: usize,
    fma: impl Fn(f64, f64, f64) -> f64 + Copy,
) {
    let t = window.len() / p;
    for (row, cm) in out.chunks_exact_mut(p).zip(coef.chunks_exact(t)) {
        let mut j = 0;
        while j + WIDE <= p {
            columns::<WIDE>(row, j, cm, window, p, fma);
            j += WIDE;
        }
        if WIDE > 32 && j + 32 <= p {
            columns::<32>(row, j, cm, window, p, fma);
            j += 32;
        }
        if j + 16 <= p {
            columns::<16>(row, j, cm, window, p, fma);
            j += 16;
        }
        if j + 8 <= p {
            columns::<8>(row, j, cm, window, p, fma);
            j += 8;
        }
        if j + 4 <= p {
            columns::<4>(row, j, cm, window, p, fma);
            j += 4;
        }
        for j in j..p {
            columns::<1>(row, j, cm, window, p, fma);
        }
    }
}

/// Columns `j..j + W` of one output row, in `W` accumulators: 32 columns
/// are 8 AVX2 registers, enough independent FMA chains to cover the FMA
/// latency (with 16, 4 chains, the whole RTRL pass took 15 % longer); on
/// AVX-512, 64 columns.
#[inline(always)]
fn columns<const W: usize>(
    row: &mut [f64],
    j: usize,
    cm: &[f64],
    window: &[f64],
    p: usize,
    fma: impl Fn(f64, f64, f64) -> f64,
) {
    let mut acc: [f64; W] = row[j..j + W].try_into().expect("W columns");
    for (w, &c) in window.chunks_exact(p).zip(cm) {
        for (s, &v) in acc.iter_mut().zip(&w[j..j + W]) {
            *s = fma(c, v, *s);
        }
    }
    row[j..j + W].copy_from_slice(&acc);
}
