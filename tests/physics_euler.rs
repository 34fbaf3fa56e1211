//! WishbonePhysics in Model Exchange under an importer's fixed-step
//! explicit Euler solver (the FMU Compliance Checker's, OMSimulator's
//! `euler`): the step at which it is stable, the step at which it is
//! accurate, and what a user sees beyond both.
//!
//! The reference is Co-Simulation (RK4 at 1 ms) on the same hub loads; the
//! Euler run holds each input sample for its step, as an importer does.

use wishbone::fmi::model::{Model, ModelError};
use wishbone::maneuvers;
use wishbone::physics::fmu::{PhysicsFmu, EULER_ACCURATE_STEP, EULER_STABLE_STEP};
use wishbone::physics::Suspension;

/// Value references of a_wc_z, F_lcas_z, q_lca.
const OUTPUTS: [u32; 3] = [9, 12, 19];

/// Test events with wheel motion, steering and braking (the stability
/// limit shows first on the step steer's rack step).
const EVENTS: [&str; 4] = ["road_profile", "dlc_100", "step_steer_1", "braking_2"];

/// Hub loads and s_rack of an event, sample by sample.
fn inputs(name: &str) -> Vec<[f64; 7]> {
    let r = maneuvers::generate(name, maneuvers::DEFAULT_SEED)
        .unwrap()
        .record;
    (0..r.time.len())
        .map(|k| std::array::from_fn(|i| if i < 6 { r.hub_fl[i][k] } else { r.s_rack[k] }))
        .collect()
}

fn set(m: &mut PhysicsFmu, u: &[f64; 7]) {
    for (vr, &v) in u.iter().enumerate() {
        m.set_real(vr as u32, v).unwrap();
    }
}

fn outputs(m: &PhysicsFmu) -> Result<[f64; 3], ModelError> {
    let mut y = [0.0; 3];
    for (y, &vr) in y.iter_mut().zip(&OUTPUTS) {
        *y = m.get_real(vr)?;
    }
    Ok(y)
}

/// An instance at rest for the first sample.
fn started(u: &[[f64; 7]]) -> PhysicsFmu {
    let mut m = PhysicsFmu::new(Suspension::default_front_left());
    set(&mut m, &u[0]);
    m.initialize().unwrap();
    m
}

/// The outputs after every 1 ms sample, Co-Simulation.
fn reference(u: &[[f64; 7]]) -> Vec<[f64; 3]> {
    let mut m = started(u);
    u.iter()
        .map(|uk| {
            set(&mut m, uk);
            m.step(PhysicsFmu::SAMPLE_TIME).unwrap();
            outputs(&m).unwrap()
        })
        .collect()
}

/// Explicit Euler at `ticks` ms through the ME interface; nMAE of
/// (a_wc_z, F_lcas_z, q_lca) against the reference, or the error that
/// ended the run.
fn euler(u: &[[f64; 7]], reference: &[[f64; 3]], ticks: usize) -> Result<[f64; 3], ModelError> {
    let h = ticks as f64 * PhysicsFmu::SAMPLE_TIME;
    let mut m = started(u);
    let mut x = [0.0; 4];
    m.get_states(&mut x);
    let (mut err, mut lo, mut hi, mut n) = ([0.0; 3], [f64::MAX; 3], [f64::MIN; 3], 0.0);
    for k in (ticks..=u.len()).step_by(ticks) {
        set(&mut m, &u[k - ticks]);
        let mut dx = [0.0; 4];
        m.derivatives(&mut dx)?;
        for (x, d) in x.iter_mut().zip(dx) {
            *x += h * d;
        }
        m.set_states(&x)?;
        let (y, r) = (outputs(&m)?, reference[k - 1]);
        for i in 0..3 {
            err[i] += (y[i] - r[i]).abs();
            lo[i] = lo[i].min(r[i]);
            hi[i] = hi[i].max(r[i]);
        }
        n += 1.0;
    }
    Ok(std::array::from_fn(|i| err[i] / n / (hi[i] - lo[i])))
}

#[test]
fn explicit_euler_is_accurate_at_the_default_step_and_stable_up_to_the_documented_one() {
    let accurate = (EULER_ACCURATE_STEP / PhysicsFmu::SAMPLE_TIME).round() as usize;
    let stable = (EULER_STABLE_STEP / PhysicsFmu::SAMPLE_TIME).round() as usize;
    for name in EVENTS {
        let u = inputs(name);
        let r = reference(&u);
        let [a, f, q] = euler(&u, &r, accurate).unwrap();
        // Measured: a_wc_z 0.0022-0.0229, F_lcas_z 0.0001-0.0025, q_lca
        // 0.0001-0.0010 over these events.
        assert!(
            a < 0.03 && f < 0.004 && q < 0.002,
            "{name} at 1 ms: {a} {f} {q}"
        );
        let [a, ..] = euler(&u, &r, stable).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(a.is_finite(), "{name} at the stability limit");
        // One tick beyond, the steering and lane-change events leave the
        // mechanism (the road and braking ones diverge from 15 ms).
        if ["dlc_100", "step_steer_1"].contains(&name) {
            assert!(
                euler(&u, &r, stable + 1).is_err(),
                "{name} beyond the limit"
            );
        }
    }
}

#[test]
fn the_compliance_checkers_default_step_fails_naming_the_state_the_range_and_the_step() {
    // The FMU Compliance Checker's default: explicit Euler at stopTime/500,
    // 20 ms for a 10 s run.
    let u = inputs("road_profile");
    let r = reference(&u);
    let Err(ModelError::Step(msg)) = euler(&u, &r, 20) else {
        panic!("Euler at 20 ms should leave the mechanism");
    };
    for part in [
        "is outside the range of the mechanism",
        "where its kinematic loops close",
        "solver step is too large",
        "stable up to 0.01 s",
        "accurate at 0.001 s",
    ] {
        assert!(msg.contains(part), "{msg}");
    }
    assert!(
        msg.starts_with("state phi = ") || msg.starts_with("state s = "),
        "{msg}"
    );
}

#[test]
fn the_xml_description_states_the_euler_limits() {
    let d = PhysicsFmu::DESCRIPTION;
    assert!(
        d.contains(&format!("stable up to a {EULER_STABLE_STEP} s step"))
            && d.contains(&format!("accurate at {EULER_ACCURATE_STEP} s")),
        "{d}"
    );
}
