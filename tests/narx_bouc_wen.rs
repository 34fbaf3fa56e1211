//! The trainer on a system with known equations: the Bouc–Wen hysteretic
//! oscillator of the nonlinear system-identification benchmark (m = 2,
//! c = 10, k = 5e4, alpha = 5e4, beta = 1e3, gamma = 0.8, delta = -1.1,
//! nu = 1), random-phase multisine 5–150 Hz, RK4 at 15 kHz sampled at
//! 750 Hz. A closed-loop NARX trained on one realisation must free-run on
//! an unseen one (other phases).

use wishbone::narx::gram::Precision;
use wishbone::narx::metrics::Metrics;
use wishbone::narx::network::Activation;
use wishbone::narx::procedure::{run, ProcedureOptions, TrainingData};
use wishbone::narx::synthetic::{multisine, BoucWen};
use wishbone::narx::train::Algorithm;

const FS: f64 = 750.0;
const RMS: f64 = 40.0;

fn realisation(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let u = multisine(n, FS, 5.0, 150.0, usize::MAX, RMS, seed);
    let y = BoucWen::default().simulate(&u, FS, 20);
    (u, y)
}

#[test]
fn closed_loop_narx_free_runs_bouc_wen_hysteresis_on_unseen_multisine() {
    let (u, y) = realisation(6000, 1);
    let data = TrainingData::one_recording(vec!["u".into()], vec!["y".into()], u, y);
    let opts = ProcedureOptions {
        hidden: 8,
        n_u: 3,
        n_y: 3,
        activation: Activation::Tansig,
        algorithm: Algorithm::Trainbr,
        restarts: 4,
        epochs_ol: 100,
        epochs_cl: 60,
        seed: 1,
        time_limit: None,
        cl_candidates: None,
        gram: Precision::default(),
    };
    let trained = run(&data, &opts, &|_| {}).expect("training");
    let r = &trained.report;
    eprintln!(
        "training: OL test MSE {:.3e}, CL test MSE {:.3e}, nMAE {:.4}, R2 {:.5}, gamma {:?}",
        r.mse_test_ol, r.mse_test_cl, r.nmae_overall, r.r2_overall, r.effective_parameters
    );

    // Unseen realisation: different phases, free run. Delay states from
    // the first samples (thesis practice) and from the equilibrium.
    let (u2, y2) = realisation(3000, 2);
    let sim = trained.model.simulate_from_targets(&u2, &y2, 3);
    let m = Metrics::of(&sim[3..], &y2[3..], 1);
    let eq = trained
        .model
        .simulate_from_equilibrium(&u2)
        .expect("equilibrium");
    let m_eq = Metrics::of(&eq, &y2, 1);
    eprintln!(
        "free run: nMAE {:.4} R2 {:.4}; from equilibrium nMAE {:.4}",
        m.nmae[0], m.r2[0], m_eq.nmae[0]
    );
    // Measured (seed 1): free-run nMAE 0.0080, R2 0.9961; from equilibrium
    // 0.0088. Bounds with a 2.5x margin.
    assert!(m.nmae[0] < 0.02, "free-run nMAE {}", m.nmae[0]);
    assert!(m.r2[0] > 0.98, "free-run R2 {}", m.r2[0]);
    assert!(
        m_eq.nmae[0] < 0.02,
        "free-run nMAE from equilibrium {}",
        m_eq.nmae[0]
    );
}
