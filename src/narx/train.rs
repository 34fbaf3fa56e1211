//! Levenberg–Marquardt training as MATLAB `trainbr` (Bayesian
//! regularisation) and `trainlm` (with validation stop), open or closed
//! loop.
//!
//! Each epoch computes the normal equations once ([`super::jacobian`]) and
//! one symmetric eigendecomposition `J^T J = V diag(lambda) V^T`; every mu
//! trial is then `dw = V diag(1 / (beta lambda + mu + alpha)) V^T g`
//! (`O(P^2)`) and the trace `tr((beta J^T J + alpha I)^-1) =
//! sum 1 / (beta lambda + alpha)` is free.

use std::ops::Range;
use std::time::{Duration, Instant};

use nalgebra::{DVector, SymmetricEigen};
use serde::{Deserialize, Serialize};

use super::division::Division;
use super::gram::Precision;
use super::jacobian::{closed_loop_normal, open_loop_normal, Normal};
use super::network::{Narx, Series};

/// Training function.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algorithm {
    /// Bayesian regularisation, `F = beta E_D + alpha E_W`, no validation stop.
    Trainbr,
    /// Plain Levenberg–Marquardt on `E_D`, validation stop.
    Trainlm,
}

impl Algorithm {
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Trainbr => "trainbr",
            Algorithm::Trainlm => "trainlm",
        }
    }
}

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "trainbr" => Ok(Algorithm::Trainbr),
            "trainlm" => Ok(Algorithm::Trainlm),
            other => Err(format!("unknown algorithm `{other}` (trainbr or trainlm)")),
        }
    }
}

/// Open loop (series-parallel, teacher forcing) or closed loop (parallel).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Loop {
    Open,
    Closed,
}

/// Stopping parameters (MATLAB defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainOptions {
    pub algorithm: Algorithm,
    pub epochs: usize,
    /// Stop when `2 |J^T e| / n <= min_grad`.
    pub min_grad: f64,
    /// Stop when `mu` exceeds this.
    pub mu_max: f64,
    /// Validation failures in a row before `trainlm` stops.
    pub max_fail: usize,
    pub time_limit: Option<Duration>,
    /// Arithmetic of `J^T J` (the gradient `J^T e` is always f64).
    pub gram: Precision,
}

impl TrainOptions {
    pub fn new(algorithm: Algorithm, epochs: usize) -> Self {
        Self {
            algorithm,
            epochs,
            min_grad: 1e-7,
            mu_max: 1e10,
            max_fail: 6,
            time_limit: None,
            gram: Precision::default(),
        }
    }
}

/// Where the error terms come from: the training blocks (and the
/// validation blocks, used by `trainlm`) of every recording in `series`,
/// each with its own closed loop from its own `start`.
#[derive(Debug, Clone)]
pub struct Window<'a> {
    pub series: &'a Series,
    pub blocks: &'a [Division],
}

impl Window<'_> {
    fn train_len(&self) -> usize {
        self.blocks.iter().map(|d| d.train.len()).sum()
    }
}

/// Why training stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    MaxEpochs,
    MinGradient,
    MaxMu,
    TimeLimit,
    ValidationStop,
    NonFinite,
}

/// One epoch as the progress bar shows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Epoch {
    pub epoch: usize,
    /// Training MSE (normalised units).
    pub mse: f64,
    pub mu: f64,
    /// Effective parameters (`trainbr` only).
    pub gamma: Option<f64>,
    pub gradient: f64,
}

/// Result of one training run; the network is updated in place.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    pub epochs: usize,
    pub stop: Stop,
    /// Final training MSE (normalised units).
    pub mse_train: f64,
    /// Effective number of parameters gamma (`trainbr`).
    pub gamma: Option<f64>,
    pub seconds: f64,
}

/// The normal equations of all training blocks: those of each recording,
/// summed (the error terms of different recordings are independent rows
/// of one `J`).
fn normal(net: &Narx, win: &Window, mode: Loop, gram: Precision) -> Normal {
    let of = |d: &Division| match mode {
        Loop::Open => open_loop_normal(net, win.series, d.train.clone(), gram),
        Loop::Closed => closed_loop_normal(net, win.series, d.start, d.train.clone(), gram),
    };
    let mut blocks = win.blocks.iter();
    let mut sum = of(blocks.next().expect("a window has a recording"));
    for d in blocks {
        let more = of(d);
        sum.jtj += more.jtj;
        sum.jte += more.jte;
        sum.sse += more.sse;
        sum.n_errors += more.n_errors;
    }
    sum
}

/// [`sse`] over one block of every recording (`block` picks it).
pub fn sse_over(
    net: &Narx,
    series: &Series,
    blocks: &[Division],
    block: impl Fn(&Division) -> Range<usize>,
    mode: Loop,
) -> f64 {
    blocks
        .iter()
        .map(|d| sse(net, series, d.start, block(d), mode))
        .sum()
}

/// Sum of squared errors of `w` over `range` (validation or training).
pub fn sse(net: &Narx, series: &Series, start: usize, range: Range<usize>, mode: Loop) -> f64 {
    let ny = net.arch.n_outputs;
    let pred = match mode {
        Loop::Open => {
            let p = net.simulate_open_loop_range(series, range.clone());
            return p
                .iter()
                .zip(&series.y[range.start * ny..range.end * ny])
                .map(|(y, t)| (t - y) * (t - y))
                .sum();
        }
        Loop::Closed => net.simulate_closed_loop_until(series, start, range.end),
    };
    pred[range.start * ny..]
        .iter()
        .zip(&series.y[range.start * ny..range.end * ny])
        .map(|(y, t)| (t - y) * (t - y))
        .sum()
}

/// Train `net` in place; `progress` sees every epoch.
pub fn train(
    net: &mut Narx,
    win: &Window,
    mode: Loop,
    opts: &TrainOptions,
    progress: &mut dyn FnMut(&Epoch),
) -> Outcome {
    let clock = Instant::now();
    let p = net.arch.n_params();
    let trial_sse = |w: &[f64]| {
        let trial = Narx {
            arch: net.arch,
            w: w.to_vec(),
        };
        sse_over(&trial, win.series, win.blocks, |d| d.train.clone(), mode)
    };
    let val_sse = |w: &[f64]| {
        let trial = Narx {
            arch: net.arch,
            w: w.to_vec(),
        };
        sse_over(&trial, win.series, win.blocks, |d| d.val.clone(), mode)
    };
    let br = opts.algorithm == Algorithm::Trainbr;
    let mut mu = if br { 0.005 } else { 0.001 };
    let n = (win.train_len() * net.arch.n_outputs) as f64;
    let mut sse_w = trial_sse(&net.w);
    let mut ssw: f64 = net.w.iter().map(|v| v * v).sum();
    // trainbr hyperparameters (trainlm: alpha = 0, beta = 1).
    let mut gamma = p as f64;
    let (mut alpha, mut beta) = if br {
        let beta = if sse_w > 0.0 {
            (n - gamma) / (2.0 * sse_w)
        } else {
            1.0
        };
        let beta = if beta <= 0.0 { 1.0 } else { beta };
        let alpha = if ssw > 0.0 { gamma / (2.0 * ssw) } else { 1.0 };
        (alpha, beta)
    } else {
        (0.0, 1.0)
    };
    let mut best = (net.w.clone(), if br { 0.0 } else { val_sse(&net.w) });
    let mut fails = 0;
    let mut epoch = 0;
    let stop = loop {
        if epoch >= opts.epochs {
            break Stop::MaxEpochs;
        }
        if opts.time_limit.is_some_and(|t| clock.elapsed() >= t) {
            break Stop::TimeLimit;
        }
        if mu > opts.mu_max {
            break Stop::MaxMu;
        }
        let nrm = normal(net, win, mode, opts.gram);
        sse_w = nrm.sse;
        let gradient = 2.0 * nrm.jte.norm() / n;
        if !(gradient.is_finite() && nrm.jtj.iter().all(|v| v.is_finite())) {
            break Stop::NonFinite;
        }
        if gradient <= opts.min_grad {
            break Stop::MinGradient;
        }
        let eig = SymmetricEigen::new(nrm.jtj);
        let lambda: Vec<f64> = eig.eigenvalues.iter().map(|l| l.max(0.0)).collect();
        let w = DVector::from_column_slice(&net.w);
        let g = &nrm.jte * beta - &w * alpha;
        let c = eig.eigenvectors.tr_mul(&g);
        let perf = beta * sse_w + alpha * ssw;
        let mut scaled = c.clone();
        while mu <= opts.mu_max {
            for ((s, ci), li) in scaled.iter_mut().zip(c.iter()).zip(&lambda) {
                *s = ci / (beta * li + mu + alpha);
            }
            let dw = &eig.eigenvectors * &scaled;
            let trial: Vec<f64> = net.w.iter().zip(dw.iter()).map(|(a, b)| a + b).collect();
            let trial_ssw: f64 = trial.iter().map(|v| v * v).sum();
            let trial_sse = trial_sse(&trial);
            let trial_perf = beta * trial_sse + alpha * trial_ssw;
            if trial_perf.is_finite() && trial_perf < perf {
                net.w = trial;
                sse_w = trial_sse;
                ssw = trial_ssw;
                mu = (mu * 0.1).max(1e-20);
                break;
            }
            mu *= 10.0;
        }
        epoch += 1;
        if br {
            gamma = p as f64 - alpha * lambda.iter().map(|l| 1.0 / (beta * l + alpha)).sum::<f64>();
            alpha = if ssw > 0.0 { gamma / (2.0 * ssw) } else { 1.0 };
            beta = if sse_w > 0.0 {
                (n - gamma) / (2.0 * sse_w)
            } else {
                1.0
            };
        }
        progress(&Epoch {
            epoch,
            mse: sse_w / n,
            mu,
            gamma: br.then_some(gamma),
            gradient,
        });
        if !br {
            let v = val_sse(&net.w);
            if v < best.1 {
                best = (net.w.clone(), v);
                fails = 0;
            } else {
                fails += 1;
                if fails >= opts.max_fail {
                    break Stop::ValidationStop;
                }
            }
        }
    };
    if !br {
        net.w = best.0;
        sse_w = trial_sse(&net.w);
    }
    Outcome {
        epochs: epoch,
        stop,
        mse_train: sse_w / n,
        gamma: br.then_some(gamma),
        seconds: clock.elapsed().as_secs_f64(),
    }
}
