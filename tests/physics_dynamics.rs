//! PHYSICS.md T5 (free vibration), T6 (energy conservation), T7 (energy
//! budget with damper), T8 (loop closure over a long run), T11 (step load
//! without overshoot), T12 (mirror symmetry).

use std::f64::consts::PI;

use nalgebra::Vector3;
use wishbone::interface::Side;
use wishbone::physics::dynamics::{energy, evaluate, Inputs, LoadFrame, SpringDamper, State};
use wishbone::physics::fmu::chassis_load_values;
use wishbone::physics::frame::ChassisMotion;
use wishbone::physics::integrator::{self, rk4, STEP};
use wishbone::physics::outputs::Outputs;
use wishbone::physics::reactions::chassis_loads;
use wishbone::physics::{statics, Suspension};

const F_STATIC: f64 = 691.6;

fn vertical(fz: f64, frame: LoadFrame) -> Inputs {
    Inputs {
        force: Vector3::new(0.0, 0.0, fz),
        frame,
        ..Default::default()
    }
}

/// Hub loads and rack command of a lively synthetic maneuver at time `t`:
/// cornering, braking, heave and road-like 13 Hz content, steering.
fn maneuver(t: f64) -> Inputs {
    let w = |f: f64| (2.0 * PI * f * t).sin();
    Inputs {
        force: Vector3::new(
            -400.0 * w(0.7),
            900.0 * w(0.3),
            750.0 + 450.0 * w(1.9) + 150.0 * w(13.0),
        ),
        moment: Vector3::new(40.0 * w(0.5), -120.0 * w(0.9), 25.0 * w(0.3)),
        frame: LoadFrame::Carrier,
        s_rack: 0.015 * w(0.4),
        chassis: None,
    }
}

/// [`maneuver`] on a car that brakes, corners, heaves, rolls and pitches.
fn on_a_moving_car(t: f64) -> Inputs {
    let w = |f: f64| (2.0 * PI * f * t).sin();
    Inputs {
        chassis: Some(ChassisMotion {
            f: Vector3::new(-6.0 * w(0.7), 8.0 * w(0.3), 9.81 + 3.0 * w(1.9)),
            w: Vector3::new(0.4 * w(1.1), -0.3 * w(0.8), 0.9 * w(0.3)),
            dw: Vector3::new(4.0 * w(2.3), -3.0 * w(1.7), 2.0 * w(0.6)),
        }),
        ..maneuver(t)
    }
}

fn no_damper(susp: &Suspension) -> SpringDamper {
    SpringDamper {
        c_d: 0.0,
        ..SpringDamper::of(susp)
    }
}

/// Wheel-centre height [m] of a state.
fn height(susp: &Suspension, x: &State) -> f64 {
    susp.geometry.pose(x.phi, x.s).unwrap().wheel_centre.z
}

/// Frequency [Hz] from the upward zero crossings of `z - mean`, linearly
/// interpolated.
fn frequency(z: &[f64], dt: f64) -> f64 {
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let crossings: Vec<f64> = z
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] - mean < 0.0 && w[1] - mean >= 0.0)
        .map(|(i, w)| (i as f64 + (mean - w[0]) / (w[1] - w[0])) * dt)
        .collect();
    let n = crossings.len() - 1;
    n as f64 / (crossings[n] - crossings[0])
}

#[test]
fn free_vibration_about_static_equilibrium_is_at_11_44_hz() {
    let susp = Suspension::default_front_left();
    let sd = no_damper(&susp);
    let u = vertical(F_STATIC, LoadFrame::Carrier);
    let phi_eq = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let z_eq = height(
        &susp,
        &State {
            phi: phi_eq,
            ..Default::default()
        },
    );
    let phi0 = susp.geometry.phi_at_wheel_height(z_eq + 1e-3, 0.0).unwrap();
    let mut x = State {
        phi: phi0,
        ..Default::default()
    };
    let mut z = Vec::new();
    for _ in 0..3000 {
        z.push(height(&susp, &x));
        x = integrator::step(&susp, &sd, &x, &u).unwrap();
    }
    let f = frequency(&z, STEP);
    println!("T5: free vibration {f:.4} Hz");
    assert!((f - 11.44).abs() < 0.01 * 11.44, "{f} Hz");
    // Independent check: sqrt(K/M) of the linearized equation at equilibrium.
    let acc = |phi: f64| {
        evaluate(
            &susp,
            &sd,
            &State {
                phi,
                ..Default::default()
            },
            &u,
        )
        .unwrap()
        .phi_ddot
    };
    let h = 1e-6;
    let k_over_m = -(acc(phi_eq + h) - acc(phi_eq - h)) / (2.0 * h);
    let f_lin = k_over_m.sqrt() / (2.0 * PI);
    println!("T5: linearized {f_lin:.4} Hz");
    assert!(
        (f - f_lin).abs() < 2e-3 * f_lin,
        "simulated {f} Hz, linearized {f_lin} Hz"
    );
}

#[test]
fn energy_is_conserved_without_damper_under_loads_fixed_in_space() {
    let susp = Suspension::default_front_left();
    let sd = no_damper(&susp);
    let load = Vector3::new(0.0, 0.0, F_STATIC);
    let u = vertical(F_STATIC, LoadFrame::Chassis);
    // A constant force fixed in space has the potential -F . r_wc.
    let total = |x: &State| {
        energy(&susp, &sd, x).unwrap().total()
            - load.dot(&susp.geometry.pose(x.phi, x.s).unwrap().wheel_centre)
    };
    let phi_eq = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let z_eq = height(
        &susp,
        &State {
            phi: phi_eq,
            ..Default::default()
        },
    );
    let phi0 = susp
        .geometry
        .phi_at_wheel_height(z_eq + 20e-3, 0.0)
        .unwrap();
    let mut x = State {
        phi: phi0,
        ..Default::default()
    };
    let e0 = total(&x);
    let swing = e0
        - total(&State {
            phi: phi_eq,
            ..Default::default()
        });
    assert!(swing > 5.0, "oscillation energy {swing} J");
    let mut drift: f64 = 0.0;
    for _ in 0..10_000 {
        x = integrator::step(&susp, &sd, &x, &u).unwrap();
        drift = drift.max((total(&x) - e0).abs());
    }
    println!("T6: relative energy drift {:e} over 10 s", drift / swing);
    assert!(drift / swing < 1e-4, "relative drift {:e}", drift / swing);
}

#[test]
fn energy_budget_closes_with_damper_loads_and_steering() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let u0 = maneuver(0.0);
    let phi = statics::equilibrium(&susp, &sd, u0.s_rack, &u0).unwrap();
    // Augmented state: the four states, net work in, damper loss, |power| in.
    let mut y = [phi, 0.0, u0.s_rack, 0.0, 0.0, 0.0, 0.0];
    let e0 = energy(&susp, &sd, &State::from_array([y[0], y[1], y[2], y[3]]))
        .unwrap()
        .total();
    for k in 0..5000 {
        let u = maneuver(k as f64 * STEP);
        y = rk4(y, STEP, |z| {
            let x = State::from_array([z[0], z[1], z[2], z[3]]);
            let ev = evaluate(&susp, &sd, &x, &u)?;
            let p_in = ev.power_loads() + ev.power_rack(&susp);
            Ok::<_, wishbone::physics::PhysicsError>([
                z[1],
                ev.phi_ddot,
                z[3],
                ev.s_ddot,
                p_in,
                ev.power_damper(),
                p_in.abs(),
            ])
        })
        .unwrap();
    }
    let e1 = energy(&susp, &sd, &State::from_array([y[0], y[1], y[2], y[3]]))
        .unwrap()
        .total();
    let (work_in, loss, gross) = (y[4], y[5], y[6]);
    assert!(loss > 10.0, "damper loss {loss} J");
    let imbalance = work_in - (e1 - e0) - loss;
    println!(
        "T7: work {work_in} J, dE {} J, loss {loss} J, relative imbalance {:e}",
        e1 - e0,
        imbalance / gross
    );
    assert!(
        imbalance.abs() < 1e-4 * gross,
        "work {work_in} J, dE {} J, loss {loss} J, imbalance {imbalance} J (gross {gross} J)",
        e1 - e0
    );
}

#[test]
fn loop_closure_holds_to_1e12_m_over_a_60_s_run() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let u0 = maneuver(0.0);
    let mut x = State {
        phi: statics::equilibrium(&susp, &sd, u0.s_rack, &u0).unwrap(),
        s: u0.s_rack,
        ..Default::default()
    };
    let mut worst: f64 = 0.0;
    let (mut z_min, mut z_max) = (f64::MAX, f64::MIN);
    for k in 0..60_000 {
        x = integrator::step(&susp, &sd, &x, &maneuver(k as f64 * STEP)).unwrap();
        let pose = susp.geometry.pose(x.phi, x.s).unwrap();
        worst = worst.max(susp.geometry.closure_residual(&pose));
        z_min = z_min.min(pose.wheel_centre.z);
        z_max = z_max.max(pose.wheel_centre.z);
    }
    println!(
        "T8: closure residual {worst:e} m, travel {} m",
        z_max - z_min
    );
    assert!(worst < 1e-12, "closure residual {worst:e} m");
    assert!(
        z_max - z_min > 0.02,
        "the run must exercise the travel: {} m",
        z_max - z_min
    );
}

#[test]
fn step_load_with_damper_settles_without_overshoot() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    for (before, after) in [(F_STATIC, 1400.0), (F_STATIC, 100.0)] {
        let u0 = vertical(before, LoadFrame::Carrier);
        let u1 = vertical(after, LoadFrame::Carrier);
        let mut x = State {
            phi: statics::equilibrium(&susp, &sd, 0.0, &u0).unwrap(),
            ..Default::default()
        };
        let z_start = height(&susp, &x);
        let z_end = height(
            &susp,
            &State {
                phi: statics::equilibrium(&susp, &sd, 0.0, &u1).unwrap(),
                ..Default::default()
            },
        );
        let dir = (z_end - z_start).signum();
        let mut z_prev = z_start;
        for k in 0..1000 {
            x = integrator::step(&susp, &sd, &x, &u1).unwrap();
            let z = height(&susp, &x);
            assert!(
                dir * (z - z_end) <= 1e-9,
                "overshoot {} m at {} ms",
                z - z_end,
                k + 1
            );
            assert!(dir * (z - z_prev) >= -1e-12, "reversal at {} ms", k + 1);
            z_prev = z;
        }
        assert!(
            (z_prev - z_end).abs() < 1e-4 * (z_end - z_start).abs(),
            "not settled after 1 s"
        );
    }
}

/// T12 on a moving car: the chassis motion mirrored by the sign table
/// (the angular velocity and acceleration are axial vectors) gives the
/// mirrored outputs and loads on the chassis.
#[test]
fn mirrored_suspension_gives_mirrored_outputs() {
    let left = Suspension::default_front_left();
    let right = left.mirrored_in_y().unwrap();
    let sd = SpringDamper::of(&left);
    // The sign table both FMUs use (`interface::MIRROR_INPUTS`).
    let mirror = |u: &Inputs| {
        let c = u.chassis_motion(&left);
        let (f, w, dw) = (c.f, c.w, c.dw);
        let m = Side::Right.to_left_inputs(&[
            u.force.x, u.force.y, u.force.z, u.moment.x, u.moment.y, u.moment.z, u.s_rack, f.x,
            f.y, f.z, w.x, w.y, w.z, dw.x, dw.y, dw.z,
        ]);
        Inputs {
            force: Vector3::new(m[0], m[1], m[2]),
            moment: Vector3::new(m[3], m[4], m[5]),
            frame: u.frame,
            s_rack: m[6],
            chassis: Some(ChassisMotion::from_array(&m[7..].try_into().unwrap())),
        }
    };
    let u0 = on_a_moving_car(0.0);
    let start = |susp: &Suspension, u: &Inputs| State {
        phi: statics::equilibrium(susp, &sd, u.s_rack, u).unwrap(),
        s: u.s_rack,
        ..Default::default()
    };
    let (mut xl, mut xr) = (start(&left, &u0), start(&right, &mirror(&u0)));
    for k in 0..2000 {
        let u = on_a_moving_car(k as f64 * STEP);
        let um = mirror(&u);
        let (el, er) = (
            evaluate(&left, &sd, &xl, &u).unwrap(),
            evaluate(&right, &sd, &xr, &um).unwrap(),
        );
        let ol = Outputs::new(&left, &el).values();
        let or = Outputs::new(&right, &er).values();
        let cl = chassis_load_values(&chassis_loads(&left, &el.kinetic()));
        let cr = chassis_load_values(&chassis_loads(&right, &er.kinetic()));
        for i in 0..24 {
            let scale = 1.0 + cl[i].abs();
            assert!(
                (Side::Right.from_left_chassis_load(i, cl[i]) - cr[i]).abs() < 1e-8 * scale,
                "chassis load {i} at {k} ms: {} vs {}",
                cl[i],
                cr[i]
            );
        }
        for i in 0..16 {
            let scale = 1.0 + ol[i].abs();
            assert!(
                (Side::Right.from_left_output(i, ol[i]) - or[i]).abs() < 1e-9 * scale,
                "output {i} at {k} ms: {} vs {}",
                ol[i],
                or[i]
            );
        }
        xl = integrator::step(&left, &sd, &xl, &u).unwrap();
        xr = integrator::step(&right, &sd, &xr, &um).unwrap();
    }
}
