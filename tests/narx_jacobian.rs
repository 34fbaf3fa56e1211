//! The two Jacobians of the trainer against central finite differences, and
//! the blocked normal equations against the dense `J^T J`, `J^T e`.

use nalgebra::DVector;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use wishbone::narx::gram::Precision;
use wishbone::narx::init::initnw;
use wishbone::narx::jacobian::{closed_loop_normal, dense_jacobian, open_loop_normal};
use wishbone::narx::mapminmax::MapMinMax;
use wishbone::narx::network::{Activation, Architecture, Narx, Series};
use wishbone::narx::synthetic::hub_like;

fn problem(activation: Activation, len: usize) -> (Narx, Series) {
    let arch = Architecture {
        n_inputs: 2,
        n_outputs: 2,
        hidden: 3,
        n_u: 2,
        n_y: 3,
        activation,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut net = initnw(arch, &mut rng);
    // Keep the feedback moderate so the closed loop is well inside its
    // stable region and the sensitivities stay O(1).
    for i in 0..arch.hidden {
        let o = i * arch.hidden_stride() + arch.input_taps();
        for v in &mut net.w[o..o + arch.n_outputs * arch.n_y] {
            *v *= 0.3;
        }
    }
    let u: Vec<f64> = (0..len * 2).map(|_| rng.random_range(-1.0..1.0)).collect();
    let y: Vec<f64> = (0..len * 2)
        .map(|i| (i as f64 * 0.05).sin() * 0.8)
        .collect();
    (
        net,
        Series {
            u,
            y,
            n_inputs: 2,
            n_outputs: 2,
        },
    )
}

/// Outputs over `range` for parameters `w`.
fn outputs(
    net: &Narx,
    s: &Series,
    start: usize,
    range: std::ops::Range<usize>,
    recurrent: bool,
) -> Vec<f64> {
    if recurrent {
        net.simulate_closed_loop_until(s, start, range.end)[range.start * 2..].to_vec()
    } else {
        net.simulate_open_loop_range(s, range)
    }
}

fn check_against_finite_differences(activation: Activation, recurrent: bool) {
    let (net, s) = problem(activation, 80);
    let (start, range) = (3, 3..80);
    let j = dense_jacobian(&net, &s, start, range.clone(), recurrent);
    let p = net.arch.n_params();
    let step = 1e-6;
    let mut worst: f64 = 0.0;
    for q in 0..p {
        let mut plus = net.clone();
        plus.w[q] += step;
        let mut minus = net.clone();
        minus.w[q] -= step;
        let yp = outputs(&plus, &s, start, range.clone(), recurrent);
        let ym = outputs(&minus, &s, start, range.clone(), recurrent);
        let col_fd: Vec<f64> = yp
            .iter()
            .zip(&ym)
            .map(|(a, b)| (a - b) / (2.0 * step))
            .collect();
        let scale = col_fd.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-3);
        for (r, fd) in col_fd.iter().enumerate() {
            worst = worst.max((j[(r, q)] - fd).abs() / scale);
        }
    }
    assert!(
        worst < 1e-6,
        "relative Jacobian error {worst:e} (recurrent = {recurrent})"
    );
}

#[test]
fn open_loop_jacobian_matches_central_differences_logsig() {
    check_against_finite_differences(Activation::Logsig, false);
}

#[test]
fn open_loop_jacobian_matches_central_differences_tansig() {
    check_against_finite_differences(Activation::Tansig, false);
}

#[test]
fn closed_loop_rtrl_jacobian_matches_central_differences_logsig() {
    check_against_finite_differences(Activation::Logsig, true);
}

#[test]
fn closed_loop_rtrl_jacobian_matches_central_differences_tansig() {
    check_against_finite_differences(Activation::Tansig, true);
}

fn check_normal_equations(recurrent: bool) {
    // Long enough to fill several Gram blocks.
    let (net, s) = problem(Activation::Logsig, 2600);
    let (start, range) = (3, 3..2600);
    let j = dense_jacobian(&net, &s, start, range.clone(), recurrent);
    let y = outputs(&net, &s, start, range.clone(), recurrent);
    let e = DVector::from_iterator(
        y.len(),
        s.y[range.start * 2..range.end * 2]
            .iter()
            .zip(&y)
            .map(|(t, y)| t - y),
    );
    let want_jtj = j.transpose() * &j;
    let want_jte = j.transpose() * &e;
    // f32 Gram: products rounded to 6e-8, block sums of 256 in f32; the
    // gradient and the error stay f64.
    for (precision, tol) in [(Precision::F64, 1e-12), (Precision::F32, 2e-6)] {
        let got = if recurrent {
            closed_loop_normal(&net, &s, start, range.clone(), precision)
        } else {
            open_loop_normal(&net, &s, range.clone(), precision)
        };
        let rel_jtj = (&got.jtj - &want_jtj).abs().max() / want_jtj.abs().max();
        let rel_jte = (&got.jte - &want_jte).abs().max() / want_jte.abs().max();
        assert!(
            rel_jtj < tol,
            "{precision:?} JtJ relative error {rel_jtj:e}"
        );
        assert!(
            rel_jte < 1e-12,
            "{precision:?} Jte relative error {rel_jte:e}"
        );
        assert!((got.sse - e.norm_squared()).abs() < 1e-10 * e.norm_squared());
        assert_eq!(got.n_errors, e.len());
    }
}

/// The f32 Gram on the closed-loop Jacobian of the a_wc network (`P = 203`,
/// 60 s of the racetrack-shaped synthetic series, 180 000 rows): every
/// entry within `2e-7` of its exact value relative to its row's diagonal
/// scale `sqrt(G_ii G_jj)`, and the largest error below `1e-7` of the
/// largest entry.
#[test]
fn f32_gram_is_close_on_the_a_wc_closed_loop_jacobian() {
    let arch = Architecture {
        n_inputs: 6,
        n_outputs: 3,
        hidden: 5,
        n_u: 3,
        n_y: 4,
        activation: Activation::Logsig,
    };
    let (u, y) = hub_like(60.0, 1);
    let s = Series {
        u: MapMinMax::fit(&u, 6).apply_all(&u),
        y: MapMinMax::fit(&y, 3).apply_all(&y),
        n_inputs: 6,
        n_outputs: 3,
    };
    let net = initnw(arch, &mut ChaCha8Rng::seed_from_u64(1));
    let range = arch.max_delay()..s.len();
    let exact = closed_loop_normal(&net, &s, range.start, range.clone(), Precision::F64);
    let fast = closed_loop_normal(&net, &s, range.start, range.clone(), Precision::F32);
    assert_eq!(exact.jte, fast.jte);
    let (g, f) = (&exact.jtj, &fast.jtj);
    let p = arch.n_params();
    let mut worst_scaled: f64 = 0.0;
    for i in 0..p {
        for j in 0..p {
            let scale = (g[(i, i)] * g[(j, j)]).sqrt();
            worst_scaled = worst_scaled.max((f[(i, j)] - g[(i, j)]).abs() / scale);
        }
    }
    let rel = (f - g).abs().max() / g.abs().max();
    eprintln!("f32 Gram, a_wc closed loop: {rel:.1e} of the largest entry, {worst_scaled:.1e} of sqrt(G_ii G_jj)");
    assert!(worst_scaled < 2e-7, "scaled error {worst_scaled:e}");
    assert!(rel < 1e-7, "relative error {rel:e}");
}

#[test]
fn open_loop_reduced_normal_equations_equal_dense_jtj() {
    check_normal_equations(false);
}

#[test]
fn closed_loop_blocked_normal_equations_equal_dense_jtj() {
    check_normal_equations(true);
}
