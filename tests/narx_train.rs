//! trainbr / trainlm against independent formulations of their formulas
//! (NARX.md): the first Bayesian-regularised LM step by a direct LU solve,
//! and trainlm's validation stop returning the best-validation network.

use nalgebra::{DMatrix, DVector};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use wishbone::narx::division::divideblock;
use wishbone::narx::gram::Precision;
use wishbone::narx::init::initnw;
use wishbone::narx::jacobian::open_loop_normal;
use wishbone::narx::mapminmax::MapMinMax;
use wishbone::narx::network::{Activation, Architecture, Narx, Series};
use wishbone::narx::procedure::{run, ProcedureOptions, TrainingData};
use wishbone::narx::synthetic::hub_like;
use wishbone::narx::train::{sse, train, Algorithm, Loop, TrainOptions, Window};

fn setup() -> (Series, Narx) {
    let (u, y) = hub_like(3.0, 4);
    let s = Series {
        u: MapMinMax::fit(&u, 6).apply_all(&u),
        y: MapMinMax::fit(&y, 3).apply_all(&y),
        n_inputs: 6,
        n_outputs: 3,
    };
    let arch = Architecture {
        n_inputs: 6,
        n_outputs: 3,
        hidden: 3,
        n_u: 2,
        n_y: 2,
        activation: Activation::Logsig,
    };
    (s, initnw(arch, &mut ChaCha8Rng::seed_from_u64(2)))
}

#[test]
fn first_trainbr_step_equals_direct_solve_of_regularised_normal_equations() {
    let (s, net0) = setup();
    let d = divideblock(s.len(), 2, (0.7, 0.15, 0.15));
    let win = Window {
        series: &s,
        blocks: std::slice::from_ref(&d),
    };
    let mut net = net0.clone();
    let out = train(
        &mut net,
        &win,
        Loop::Open,
        &TrainOptions::new(Algorithm::Trainbr, 1),
        &mut |_| {},
    );
    assert_eq!(out.epochs, 1);

    // Independent: initial hyperparameters, normal equations, LU solve.
    let p = net0.arch.n_params() as f64;
    let n = (d.train.len() * 3) as f64;
    let w0 = DVector::from_column_slice(&net0.w);
    let e_d = sse(&net0, &s, d.start, d.train.clone(), Loop::Open);
    let e_w = w0.norm_squared();
    let (gamma, beta, alpha, mu) = (p, (n - p) / (2.0 * e_d), p / (2.0 * e_w), 0.005);
    let nrm = open_loop_normal(&net0, &s, d.train.clone(), Precision::default());
    let np = net0.arch.n_params();
    let a = &nrm.jtj * beta + DMatrix::identity(np, np) * (mu + alpha);
    let dw = a.lu().solve(&(&nrm.jte * beta - &w0 * alpha)).unwrap();
    let w1 = &w0 + &dw;
    let moved = (DVector::from_column_slice(&net.w) - &w1).abs().max();
    assert!(moved < 1e-9 * w1.abs().max(), "step differs by {moved:e}");

    // gamma = P - alpha tr((beta JtJ + alpha I)^-1) with the old alpha, beta.
    let inv = (&nrm.jtj * beta + DMatrix::identity(np, np) * alpha)
        .try_inverse()
        .unwrap();
    let want_gamma = gamma - alpha * inv.trace();
    let got = out.gamma.unwrap();
    assert!(
        (got - want_gamma).abs() < 1e-8 * p,
        "gamma {got} vs {want_gamma}"
    );
    assert!(got > 0.0 && got < p);
}

#[test]
fn trainlm_returns_the_best_validation_network() {
    // The trajectory is deterministic, so a run of k epochs is a prefix of
    // the 40-epoch run; if every run returns its best-validation network,
    // the long run validates at least as well as every prefix.
    let (s, net0) = setup();
    let d = divideblock(s.len(), 2, (0.7, 0.15, 0.15));
    let win = Window {
        series: &s,
        blocks: std::slice::from_ref(&d),
    };
    let val = |n: &Narx| sse(n, &s, d.start, d.val.clone(), Loop::Open);
    let trained = |epochs: usize| {
        let mut net = net0.clone();
        let out = train(
            &mut net,
            &win,
            Loop::Open,
            &TrainOptions::new(Algorithm::Trainlm, epochs),
            &mut |_| {},
        );
        (net, out)
    };
    let (long, out) = trained(40);
    assert!(out.gamma.is_none());
    let best = val(&long);
    assert!(best <= val(&net0));
    for k in [1, 2, 4, 8, 16] {
        let (short, _) = trained(k);
        assert!(
            best <= val(&short),
            "{k} epochs validate better: {} < {best}",
            val(&short)
        );
    }
}

#[test]
fn cl_candidates_limits_closed_loop_training_to_the_best_validating_restarts() {
    let (u, y) = hub_like(3.0, 6);
    let data = TrainingData::one_recording(
        (0..6).map(|i| format!("u{i}")).collect(),
        (0..3).map(|i| format!("y{i}")).collect(),
        u,
        y,
    );
    let opts = ProcedureOptions {
        hidden: 2,
        n_u: 1,
        n_y: 2,
        restarts: 4,
        epochs_ol: 4,
        epochs_cl: 2,
        cl_candidates: Some(2),
        ..ProcedureOptions::thesis()
    };
    let t = run(&data, &opts, &|_| {}).unwrap();
    let trained: Vec<usize> = t
        .restarts
        .iter()
        .filter(|r| r.closed_loop.is_some())
        .map(|r| r.restart)
        .collect();
    assert_eq!(trained.len(), 2, "{trained:?}");
    for r in &t.restarts {
        if r.closed_loop.is_none() {
            assert_eq!(r.mse_test_cl, r.mse_test_cl_after_ol);
        }
    }
}

/// Two recordings stacked in time are divided one by one and each runs its
/// own closed loop: the recorded test figures come out again when each
/// recording is simulated as a series of its own, from its own first
/// samples (dividing the stack as one series would put every test sample
/// in the second recording and run the loop across the joint).
#[test]
fn each_recording_is_divided_and_closed_loop_tested_on_its_own() {
    let (ua, ya) = hub_like(3.0, 6);
    let (ub, yb) = hub_like(2.0, 9);
    let (len_a, len_b) = (ua.len() / 6, ub.len() / 6);
    let data = TrainingData {
        input_names: (0..6).map(|i| format!("u{i}")).collect(),
        output_names: (0..3).map(|i| format!("y{i}")).collect(),
        u: [ua.clone(), ub.clone()].concat(),
        y: [ya.clone(), yb.clone()].concat(),
        recordings: vec![len_a, len_b],
    };
    let opts = ProcedureOptions {
        hidden: 2,
        n_u: 1,
        n_y: 2,
        restarts: 1,
        epochs_ol: 4,
        epochs_cl: 2,
        ..ProcedureOptions::thesis()
    };
    let t = run(&data, &opts, &|_| {}).unwrap();
    let delay = 2;
    let (da, db) = (
        divideblock(len_a, delay, (0.7, 0.15, 0.15)),
        divideblock(len_b, delay, (0.7, 0.15, 0.15)),
    );
    assert_eq!(t.report.train_samples, da.train.len() + db.train.len());

    let model = &t.model;
    let (mut sse, mut n) = (0.0, 0);
    for ((u, y), d) in [(&ua, &ya), (&ub, &yb)].into_iter().zip([&da, &db]) {
        let sim = model.simulate_from_targets(u, y, delay);
        let norm = &model.output_norm;
        let (sim, y) = (norm.apply_all(&sim), norm.apply_all(y));
        for (a, b) in sim[d.test.start * 3..].iter().zip(&y[d.test.start * 3..]) {
            sse += (a - b) * (a - b);
        }
        n += d.test.len() * 3;
    }
    let mse = sse / n as f64;
    let recorded = t.report.mse_test_cl;
    assert!(
        (mse - recorded).abs() <= 1e-9 * recorded,
        "test MSE {mse} against the recorded {recorded}"
    );
}

#[test]
fn a_recording_too_short_to_divide_is_named() {
    let (u, y) = hub_like(1.0, 6);
    let len = u.len() / 6;
    let data = TrainingData {
        input_names: (0..6).map(|i| format!("u{i}")).collect(),
        output_names: (0..3).map(|i| format!("y{i}")).collect(),
        u: [u.clone(), u[..60].to_vec()].concat(),
        y: [y.clone(), y[..30].to_vec()].concat(),
        recordings: vec![len, 10],
    };
    let err = run(&data, &ProcedureOptions::thesis(), &|_| {}).unwrap_err();
    assert_eq!(
        err.to_string(),
        "recording 1 has 10 samples, too few: need more than 24 for the delays and a 70/15/15 division"
    );
}
