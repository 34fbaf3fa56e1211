//! The NARX network of thesis eq. 4-2 to 4-4 in normalised units:
//!
//! `y(k) = b2 + W2 sigma(W1 [u(k) .. u(k-n_u), y(k-1) .. y(k-n_y)] + b1)`
//!
//! One hidden layer of `N` nodes, linear output, input delays `0..=n_u`,
//! feedback delays `1..=n_y`. Everything here works on [-1, 1]-normalised
//! signals (see [`super::mapminmax`]); the physical wrapper is
//! [`super::model::NarxModel`].
//!
//! # Parameter layout
//!
//! All `P` weights and biases live in one flat vector `w`, in the order the
//! Jacobians use:
//!
//! - for each hidden node `i = 0..N` one row of length `R + 1`:
//!   `[W1_in(i, d = 0, c = 0..N_u), .., W1_in(i, d = n_u, ..),
//!     W1_fb(i, l = 1, c = 0..N_y), .., W1_fb(i, l = n_y, ..), b1(i)]`
//!   with `R = N_u (n_u + 1) + N_y n_y` regressor taps;
//! - then for each output `m = 0..N_y` one row `[W2(m, 0..N), b2(m)]`.
//!
//! `P = N (R + 1) + N_y (N + 1)`, thesis eq. 5-1.

use std::ops::Range;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Hidden-layer transfer function.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Activation {
    /// `1 / (1 + e^-x)`, the thesis choice (section 4.4.3).
    Logsig,
    /// `tanh(x)`, MATLAB's `narxnet` default.
    Tansig,
}

impl Activation {
    #[inline]
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Activation::Logsig => 1.0 / (1.0 + (-x).exp()),
            Activation::Tansig => x.tanh(),
        }
    }

    /// Derivative expressed through the output `h = apply(x)`.
    #[inline]
    pub fn slope_from_output(self, h: f64) -> f64 {
        match self {
            Activation::Logsig => h * (1.0 - h),
            Activation::Tansig => 1.0 - h * h,
        }
    }

    /// Net-input range MATLAB's `initnw` spreads the nodes over.
    pub fn active_range(self) -> f64 {
        match self {
            Activation::Logsig => 4.0,
            Activation::Tansig => 2.0,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Activation::Logsig => "logsig",
            Activation::Tansig => "tansig",
        }
    }
}

impl std::str::FromStr for Activation {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "logsig" => Ok(Activation::Logsig),
            "tansig" => Ok(Activation::Tansig),
            other => Err(format!("unknown activation `{other}` (logsig or tansig)")),
        }
    }
}

/// Shape of a NARX network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Architecture {
    /// `N_u`: number of exogenous input channels.
    pub n_inputs: usize,
    /// `N_y`: number of output channels (fed back).
    pub n_outputs: usize,
    /// `N`: hidden nodes.
    pub hidden: usize,
    /// `n_u`: largest input delay (taps `0..=n_u`).
    pub n_u: usize,
    /// `n_y`: largest feedback delay (taps `1..=n_y`, at least 1).
    pub n_y: usize,
    pub activation: Activation,
}

impl Architecture {
    /// `R`: regressor length.
    pub fn regressor_len(&self) -> usize {
        self.input_taps() + self.n_outputs * self.n_y
    }

    /// Number of input-tap entries in the regressor, `N_u (n_u + 1)`.
    pub fn input_taps(&self) -> usize {
        self.n_inputs * (self.n_u + 1)
    }

    /// Length of one hidden row in `w` (`R` weights and the bias).
    pub fn hidden_stride(&self) -> usize {
        self.regressor_len() + 1
    }

    /// Offset of the output rows in `w`.
    pub fn output_offset(&self) -> usize {
        self.hidden * self.hidden_stride()
    }

    /// `P`, thesis eq. 5-1.
    pub fn n_params(&self) -> usize {
        self.output_offset() + self.n_outputs * (self.hidden + 1)
    }

    /// Samples consumed by initial delay states (MATLAB `preparets` shift).
    pub fn max_delay(&self) -> usize {
        self.n_u.max(self.n_y)
    }

    /// Why this shape cannot be built, if it cannot.
    pub fn check(&self) -> Result<(), String> {
        if self.n_inputs == 0 {
            return Err("no input channels".into());
        }
        if self.n_outputs == 0 {
            return Err("no output channels".into());
        }
        if self.hidden == 0 {
            return Err("hidden layer size N must be at least 1".into());
        }
        if self.n_y == 0 {
            return Err("feedback delay n_y must be at least 1 (a NARX feeds back)".into());
        }
        Ok(())
    }
}

/// Dot product with four independent partial sums `s_j = sum a_4k+j b_4k+j`,
/// added as `(s_0 + s_1) + (s_2 + s_3) + tail`: a single accumulator would
/// make the hidden layer a chain of `R` dependent additions (latency bound,
/// 2x slower for R = 36). Every caller, trainer and FMU, gets the same bits.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let body = n - n % 4;
    let (s01, s23) = lanes(&a[..body], &b[..body]);
    let mut tail = 0.0;
    for (x, y) in a[body..].iter().zip(&b[body..]) {
        tail += x * y;
    }
    s01 + s23 + tail
}

/// The four partial sums of [`dot`] over a multiple of four, reduced to
/// `(s_0 + s_1, s_2 + s_3)`. On x86_64, two SSE2 registers hold the lanes
/// (SSE2 is part of the x86_64 baseline; no FMA, so the rounding is that of
/// the scalar code): LLVM's own vectorisation of the scalar loop shuffles
/// lanes and takes twice the instructions.
#[cfg(target_arch = "x86_64")]
#[inline]
fn lanes(a: &[f64], b: &[f64]) -> (f64, f64) {
    use std::arch::x86_64::{
        _mm_add_pd, _mm_cvtsd_f64, _mm_loadu_pd, _mm_mul_pd, _mm_setzero_pd, _mm_unpackhi_pd,
    };
    // SAFETY: SSE2 is part of the x86_64 baseline, so the intrinsics are
    // available on every x86_64 host; every load reads four elements of a
    // four-element chunk (unaligned loads).
    unsafe {
        let mut s01 = _mm_setzero_pd();
        let mut s23 = _mm_setzero_pd();
        for (x, y) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
            let (x, y) = (x.as_ptr(), y.as_ptr());
            s01 = _mm_add_pd(s01, _mm_mul_pd(_mm_loadu_pd(x), _mm_loadu_pd(y)));
            s23 = _mm_add_pd(
                s23,
                _mm_mul_pd(_mm_loadu_pd(x.add(2)), _mm_loadu_pd(y.add(2))),
            );
        }
        let sum = |v| _mm_cvtsd_f64(v) + _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
        (sum(s01), sum(s23))
    }
}

/// Portable [`lanes`].
#[cfg(not(target_arch = "x86_64"))]
#[inline]
fn lanes(a: &[f64], b: &[f64]) -> (f64, f64) {
    let mut s = [0.0; 4];
    for (x, y) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        for j in 0..4 {
            s[j] += x[j] * y[j];
        }
    }
    (s[0] + s[1], s[2] + s[3])
}

/// Signals in normalised units, time-major: `u[k * N_u + c]`, `y[k * N_y + c]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub u: Vec<f64>,
    pub y: Vec<f64>,
    pub n_inputs: usize,
    pub n_outputs: usize,
}

impl Series {
    pub fn len(&self) -> usize {
        self.u.len() / self.n_inputs
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    #[inline]
    pub fn u_at(&self, k: usize) -> &[f64] {
        &self.u[k * self.n_inputs..(k + 1) * self.n_inputs]
    }

    #[inline]
    pub fn y_at(&self, k: usize) -> &[f64] {
        &self.y[k * self.n_outputs..(k + 1) * self.n_outputs]
    }
}

/// A network: its shape and its flat parameter vector (layout in the module
/// documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Narx {
    pub arch: Architecture,
    pub w: Vec<f64>,
}

impl Narx {
    pub fn new(arch: Architecture, w: Vec<f64>) -> Self {
        assert_eq!(w.len(), arch.n_params(), "parameter vector length");
        Self { arch, w }
    }

    /// Hidden row `i`: `R` regressor weights then the bias `b1(i)`.
    #[inline]
    pub fn hidden_row(&self, i: usize) -> &[f64] {
        let s = self.arch.hidden_stride();
        &self.w[i * s..(i + 1) * s]
    }

    /// Output row `m`: `N` weights then the bias `b2(m)`.
    #[inline]
    pub fn output_row(&self, m: usize) -> &[f64] {
        let s = self.arch.hidden + 1;
        let o = self.arch.output_offset() + m * s;
        &self.w[o..o + s]
    }

    /// Evaluate for one regressor `x` (length `R`): hidden outputs into `h`
    /// (length `N`), network outputs into `y` (length `N_y`).
    #[inline]
    pub fn eval(&self, x: &[f64], h: &mut [f64], y: &mut [f64]) {
        let r = self.arch.regressor_len();
        let act = self.arch.activation;
        for (i, hi) in h.iter_mut().enumerate() {
            let row = self.hidden_row(i);
            *hi = act.apply(row[r] + dot(&row[..r], &x[..r]));
        }
        self.output_layer(h, y);
    }

    /// The linear output layer `y = W2 h + b2`.
    #[inline]
    pub fn output_layer(&self, h: &[f64], y: &mut [f64]) {
        let n = self.arch.hidden;
        for (m, ym) in y.iter_mut().enumerate() {
            let row = self.output_row(m);
            let mut s = row[n];
            for (wj, hj) in row[..n].iter().zip(h.iter()) {
                s += wj * hj;
            }
            *ym = s;
        }
    }

    /// Fill the regressor for time `k` from the inputs of `series` and the
    /// feedback signal `fb` (time-major, same indexing as `series.y`).
    #[inline]
    pub fn regressor(&self, series: &Series, fb: &[f64], k: usize, x: &mut [f64]) {
        let (nu, ny) = (self.arch.n_inputs, self.arch.n_outputs);
        let mut o = 0;
        for d in 0..=self.arch.n_u {
            x[o..o + nu].copy_from_slice(series.u_at(k - d));
            o += nu;
        }
        for l in 1..=self.arch.n_y {
            x[o..o + ny].copy_from_slice(&fb[(k - l) * ny..(k - l + 1) * ny]);
            o += ny;
        }
    }

    /// Open loop (series-parallel, teacher forcing): predictions for the
    /// time steps `range` with the targets as feedback, time-major.
    /// `range.start >= max_delay`. The steps are independent, so chunks of
    /// them run on the rayon pool: each prediction is the same
    /// computation wherever it runs, and so are the results.
    pub fn simulate_open_loop_range(&self, series: &Series, range: Range<usize>) -> Vec<f64> {
        /// Steps per task: a few milliseconds of work.
        const CHUNK: usize = 8192;
        let ny = self.arch.n_outputs;
        let mut out = vec![0.0; range.len() * ny];
        out.par_chunks_mut(CHUNK * ny.max(1))
            .enumerate()
            .for_each(|(c, chunk)| {
                let mut x = vec![0.0; self.arch.regressor_len()];
                let mut h = vec![0.0; self.arch.hidden];
                let first = range.start + c * CHUNK;
                for (i, y) in chunk.chunks_exact_mut(ny).enumerate() {
                    self.regressor(series, &series.y, first + i, &mut x);
                    self.eval(&x, &mut h, y);
                }
            });
        out
    }

    /// Closed loop (parallel): the network runs on its own output from
    /// `start` on; delay states before `start` are the targets (thesis
    /// 4.2.3). Returns the whole signal, targets before `start` and
    /// predictions from `start`, time-major.
    pub fn simulate_closed_loop(&self, series: &Series, start: usize) -> Vec<f64> {
        self.simulate_closed_loop_until(series, start, series.len())
    }

    /// [`Narx::simulate_closed_loop`] stopped at `end` (exclusive).
    pub fn simulate_closed_loop_until(
        &self,
        series: &Series,
        start: usize,
        end: usize,
    ) -> Vec<f64> {
        let mut x = vec![0.0; self.arch.regressor_len()];
        let mut h = vec![0.0; self.arch.hidden];
        let ny = self.arch.n_outputs;
        let mut fb = series.y[..end * ny].to_vec();
        let mut y = vec![0.0; ny];
        for k in start..end {
            self.regressor(series, &fb, k, &mut x);
            self.eval(&x, &mut h, &mut y);
            fb[k * ny..(k + 1) * ny].copy_from_slice(&y);
        }
        fb
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_has_the_four_lane_rounding_on_every_target() {
        for n in [0, 1, 3, 4, 7, 36, 41] {
            let a: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() * 1e3).collect();
            let b: Vec<f64> = (0..n).map(|i| (i as f64 * 1.3).cos() / 7.0).collect();
            let mut s = [0.0; 4];
            let body = n - n % 4;
            for i in 0..body {
                s[i % 4] += a[i] * b[i];
            }
            let tail: f64 = (body..n).fold(0.0, |t, i| t + a[i] * b[i]);
            let want = (s[0] + s[1]) + (s[2] + s[3]) + tail;
            assert_eq!(dot(&a, &b).to_bits(), want.to_bits(), "n = {n}");
        }
    }

    #[test]
    fn parameter_count_matches_thesis_eq_5_1() {
        let a_wc = Architecture {
            n_inputs: 6,
            n_outputs: 3,
            hidden: 5,
            n_u: 3,
            n_y: 4,
            activation: Activation::Logsig,
        };
        assert_eq!(a_wc.n_params(), 203);
        let f_lcas = Architecture {
            n_u: 2,
            n_y: 5,
            ..a_wc
        };
        assert_eq!(f_lcas.n_params(), 188);
        let r_wc = Architecture {
            n_u: 4,
            n_y: 4,
            ..a_wc
        };
        assert_eq!(r_wc.n_params(), 233);
    }

    #[test]
    fn open_and_closed_loop_agree_when_the_network_reproduces_its_targets() {
        // A network whose outputs do not depend on the feedback taps: the
        // closed loop must then equal the open loop exactly.
        let arch = Architecture {
            n_inputs: 1,
            n_outputs: 1,
            hidden: 2,
            n_u: 1,
            n_y: 2,
            activation: Activation::Tansig,
        };
        // rows: [u(k), u(k-1), y(k-1), y(k-2), b1]
        let w = vec![
            0.5, -0.2, 0.0, 0.0, 0.1, 1.0, 0.3, 0.0, 0.0, -0.2, 0.7, -0.4, 0.05,
        ];
        let net = Narx::new(arch, w);
        let u: Vec<f64> = (0..50).map(|k| (k as f64 * 0.3).sin()).collect();
        let s = Series {
            u,
            y: vec![0.25; 50],
            n_inputs: 1,
            n_outputs: 1,
        };
        let ol = net.simulate_open_loop_range(&s, 2..50);
        let cl = net.simulate_closed_loop(&s, 2);
        assert_eq!(&cl[2..], ol.as_slice());
    }
}
