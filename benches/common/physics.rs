//! The physics workload both physics benches time (wall clock in
//! `physics_step`, on-CPU time in `physics_cpu`), written once.

use std::f64::consts::PI;
use std::hint::black_box;

use wishbone::data::{Table, MANEUVER_HEADER};
use wishbone::fmi::model::Model;
use wishbone::physics::fmu::PhysicsFmu;
use wishbone::physics::Suspension;

/// A synthetic maneuver of `seconds` with racetrack-like load levels,
/// ramped in over 0.5 s.
pub fn maneuver(seconds: usize) -> Table {
    let rows = seconds * 1000;
    let t: Vec<f64> = (0..rows).map(|k| k as f64 * 1e-3).collect();
    let w = |a: f64, f: f64| -> Vec<f64> {
        t.iter()
            .map(|t| a * (2.0 * PI * f * t).sin() * (t / 0.5).min(1.0))
            .collect()
    };
    let fz: Vec<f64> = w(400.0, 1.3)
        .iter()
        .zip(&t)
        .map(|(x, t)| x + 692.0 * (t / 0.5).min(1.0))
        .collect();
    Table {
        header: MANEUVER_HEADER.iter().map(|s| s.to_string()).collect(),
        columns: vec![
            t.clone(),
            w(-600.0, 0.2),
            w(900.0, 0.1),
            fz,
            w(30.0, 0.3),
            w(-150.0, 0.2),
            w(25.0, 0.1),
            w(0.01, 0.1),
        ],
    }
}

/// The model at static equilibrium under the design wheel load.
pub fn model_at_rest() -> PhysicsFmu {
    let mut fmu = PhysicsFmu::new(Suspension::default_front_left());
    fmu.set_real(2, 691.6).unwrap();
    fmu.initialize().unwrap();
    fmu
}

/// One 1 ms step at tick `k`: set F_wc_z and s_rack, step, read a_wc.
pub fn step(fmu: &mut PhysicsFmu, k: u64) {
    let phase = (k % 1000) as f64 * 1e-3 * 2.0 * PI;
    fmu.set_real(2, 691.6 + 300.0 * phase.sin()).unwrap();
    fmu.set_real(6, 0.005 * phase.cos()).unwrap();
    fmu.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    black_box((
        fmu.get_real(7).unwrap(),
        fmu.get_real(8).unwrap(),
        fmu.get_real(9).unwrap(),
    ));
}
