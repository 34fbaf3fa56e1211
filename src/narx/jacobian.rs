//! Jacobians of the network outputs with respect to the weights, reduced to
//! the Levenberg–Marquardt normal equations `J^T J`, `J^T e` block by block
//! (the full `J` is never stored).
//!
//! Sign convention: `J = dy/dw` (output sensitivities) and `e = t - y`, so
//! the gradient of `E_D = sum e^2` is `-2 J^T e`.
//!
//! - Open loop (series-parallel): the feedback taps are targets, `J` is the
//!   plain feed-forward Jacobian. Its row block at time `k` is
//!   `J_k = [A_k (x) x~_k^T | I (x) h~_k^T]` with `A_k = W2 diag(sigma')`,
//!   `x~ = [x; 1]`, `h~ = [h; 1]`. Because `W2` does not change with `k`,
//!   `sum_k J_k^T J_k` follows from the Gram matrix of the single vector
//!   `v_k = [sigma'_i x~_k (i = 1..N); h~_k]` and `W2^T W2` — one rank-1
//!   update per time step instead of `N_y` rank-1 updates, 3.7 times fewer
//!   flops for the a_wc network.
//! - Closed loop (parallel): real-time recurrent learning
//!   ([`super::rtrl`]), one Gram row per output and time step.

use std::ops::Range;

use nalgebra::{DMatrix, DVector};

use super::gram::{gram, Precision, BLOCK};
use super::network::{Narx, Series};
use super::rtrl::Sensitivities;

/// Normal equations of one training window.
#[derive(Debug, Clone)]
pub struct Normal {
    /// `J^T J`, `P x P`.
    pub jtj: DMatrix<f64>,
    /// `J^T e` with `J = dy/dw`, `e = t - y`.
    pub jte: DVector<f64>,
    /// `E_D = sum e^2` over the window.
    pub sse: f64,
    /// Number of error terms (time steps x outputs).
    pub n_errors: usize,
}

/// Open-loop normal equations over the time steps `range`
/// (`range.start >= max_delay`), `J^T J` in `precision`.
pub fn open_loop_normal(
    net: &Narx,
    series: &Series,
    range: Range<usize>,
    precision: Precision,
) -> Normal {
    let a = net.arch;
    let (n, ny, r) = (a.hidden, a.n_outputs, a.regressor_len());
    let rs = r + 1;
    let hid = n * rs;
    let q = hid + n + 1;
    let p = a.n_params();
    let mut x = vec![0.0; r];
    let mut h = vec![0.0; n];
    let mut y = vec![0.0; ny];
    let mut jte = vec![0.0; p];
    let mut w2te = vec![0.0; n];
    let mut v = vec![0.0; q];
    let mut sse = 0.0;
    let mut steps = range.clone();
    let m = gram(q, precision, |block| {
        while block.room() > 0 {
            let Some(k) = steps.next() else { return };
            net.regressor(series, &series.y, k, &mut x);
            net.eval(&x, &mut h, &mut y);
            let t = series.y_at(k);
            w2te.iter_mut().for_each(|v| *v = 0.0);
            for m in 0..ny {
                let e = t[m] - y[m];
                sse += e * e;
                let row = net.output_row(m);
                for i in 0..n {
                    w2te[i] += row[i] * e;
                }
                let o = a.output_offset() + m * (n + 1);
                for j in 0..n {
                    jte[o + j] += e * h[j];
                }
                jte[o + n] += e;
            }
            for i in 0..n {
                let s = a.activation.slope_from_output(h[i]);
                let vi = &mut v[i * rs..(i + 1) * rs];
                for (vr, xr) in vi[..r].iter_mut().zip(&x) {
                    *vr = s * xr;
                }
                vi[r] = s;
                let g = s * w2te[i];
                let ji = &mut jte[i * rs..(i + 1) * rs];
                for (jr, xr) in ji[..r].iter_mut().zip(&x) {
                    *jr += g * xr;
                }
                ji[r] += g;
            }
            v[hid..hid + n].copy_from_slice(&h);
            v[hid + n] = 1.0;
            block.push(&v);
        }
    });
    // Expand the reduced Gram matrix with G = W2^T W2.
    let w2 = |m: usize, i: usize| net.output_row(m)[i];
    let mut g = DMatrix::zeros(n, n);
    for i in 0..n {
        for i2 in 0..n {
            g[(i, i2)] = (0..ny).map(|m| w2(m, i) * w2(m, i2)).sum::<f64>();
        }
    }
    let off = a.output_offset();
    let mut jtj = DMatrix::zeros(p, p);
    for c in 0..hid {
        let ic = c / rs;
        for rr in 0..hid {
            jtj[(rr, c)] = g[(rr / rs, ic)] * m[(rr, c)];
        }
        for mo in 0..ny {
            for j in 0..=n {
                let v = w2(mo, ic) * m[(c, hid + j)];
                let pc = off + mo * (n + 1) + j;
                jtj[(c, pc)] = v;
                jtj[(pc, c)] = v;
            }
        }
    }
    for mo in 0..ny {
        let o = off + mo * (n + 1);
        for j in 0..=n {
            for j2 in 0..=n {
                jtj[(o + j, o + j2)] = m[(hid + j, hid + j2)];
            }
        }
    }
    Normal {
        jtj,
        jte: DVector::from_vec(jte),
        sse,
        n_errors: range.len() * ny,
    }
}

/// Closed-loop normal equations: the loop runs freely from `start`
/// (delay states before it are targets) and the error terms of the time
/// steps `range` (`range.start >= start`) enter; `J^T J` in `precision`.
pub fn closed_loop_normal(
    net: &Narx,
    series: &Series,
    start: usize,
    range: Range<usize>,
    precision: Precision,
) -> Normal {
    let p = net.arch.n_params();
    let ny = net.arch.n_outputs;
    let mut jte = vec![0.0; p];
    let mut sse = 0.0;
    // A step's rows go into one block.
    assert!(ny <= BLOCK, "more outputs than Gram block rows");
    let mut steps = Sensitivities::new(net, series, start, range.clone(), true);
    let jtj = gram(p, precision, |block| {
        while block.room() >= ny {
            let Some(step) = steps.next_step() else {
                return;
            };
            for m in 0..ny {
                let e = step.t[m] - step.y[m];
                sse += e * e;
                let row = &step.s[m * p..(m + 1) * p];
                for (j, sj) in jte.iter_mut().zip(row) {
                    *j += e * sj;
                }
                block.push(row);
            }
        }
    });
    Normal {
        jtj,
        jte: DVector::from_vec(jte),
        sse,
        n_errors: range.len() * ny,
    }
}

/// The dense Jacobian `dy/dw` (rows time-major then output), open loop
/// (`recurrent = false`, feedback = targets) or closed loop. For tests and
/// small problems only: it stores `J`.
pub fn dense_jacobian(
    net: &Narx,
    series: &Series,
    start: usize,
    range: Range<usize>,
    recurrent: bool,
) -> DMatrix<f64> {
    let p = net.arch.n_params();
    let ny = net.arch.n_outputs;
    let mut rows = Vec::with_capacity(range.len() * ny * p);
    let mut steps = Sensitivities::new(net, series, start, range.clone(), recurrent);
    while let Some(step) = steps.next_step() {
        rows.extend_from_slice(step.s);
    }
    DMatrix::from_row_slice(range.len() * ny, p, &rows)
}
