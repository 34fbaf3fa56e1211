//! Issue 13 item 5: the rear corner of PHYSICS.md Table A2
//! (`src/physics/rear_left.json`), not steered: its toe link is fixed to the
//! chassis and `s_rack` is ignored. Static height under the maneuver
//! generator's rear wheel load, wheel rate, no effect of `s_rack`, loop
//! closure over the travel, energy conservation and energy budget (T3, T6,
//! T7, T8 of the front, for the rear).

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::Vector3;
use wishbone::fmi::model::Model;
use wishbone::maneuvers::vehicle::{Vehicle, VehicleParams, RL};
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::dynamics::{energy, evaluate, Inputs, LoadFrame, SpringDamper, State};
use wishbone::physics::fmu::PhysicsFmu;
use wishbone::physics::integrator::{self, rk4, STEP};
use wishbone::physics::params::REAR_LEFT_JSON;
use wishbone::physics::{statics, Suspension};

/// [N] the static rear wheel load of the maneuver generator's vehicle.
fn rear_static_load() -> f64 {
    Vehicle::new(VehicleParams::default()).static_loads()[RL]
}

fn vertical(fz: f64, frame: LoadFrame) -> Inputs {
    Inputs {
        force: Vector3::new(0.0, 0.0, fz),
        frame,
        ..Default::default()
    }
}

/// Wheel-centre height [m] at the static equilibrium under `fz` [N].
fn static_height(susp: &Suspension, fz: f64) -> f64 {
    let sd = SpringDamper::of(susp);
    let phi = statics::equilibrium(susp, &sd, 0.0, &vertical(fz, LoadFrame::Carrier)).unwrap();
    susp.geometry.pose(phi, 0.0).unwrap().wheel_centre.z
}

/// Lively rear hub loads at time `t` (braking/traction, cornering, heave,
/// road content) with a rack command that must do nothing.
fn maneuver(t: f64) -> Inputs {
    let w = |f: f64| (2.0 * PI * f * t).sin();
    Inputs {
        force: Vector3::new(
            -400.0 * w(0.7),
            900.0 * w(0.3),
            780.0 + 450.0 * w(1.9) + 150.0 * w(13.0),
        ),
        moment: Vector3::new(40.0 * w(0.5), -120.0 * w(0.9), 25.0 * w(0.3)),
        frame: LoadFrame::Carrier,
        s_rack: 0.015 * w(0.4),
        chassis: None,
    }
}

#[test]
fn the_rear_file_is_table_a2_not_steered() {
    let susp = Suspension::default_rear_left();
    assert!(!susp.steered);
    assert_eq!(susp.rack_mass, 0.0);
    assert_eq!(susp.rack_command(0.01), 0.0);
    let wc = susp.geometry.design_wheel_centre();
    assert_eq!([wc.x, wc.y, wc.z], [-1.5494, 0.6061, 0.1999]);
    assert_eq!(
        susp.params.hardpoints.tie_rod_inner,
        [-1.3763, 0.2897, 0.1700]
    );
    // 9.0 kg effective vertical mass at the wheel centre, as the vehicle's
    // rear unsprung mass.
    let g = &susp.geometry;
    let ev = evaluate(
        &susp,
        &SpringDamper::of(&susp),
        &State::default(),
        &vertical(0.0, LoadFrame::Carrier),
    )
    .unwrap();
    let dz = g
        .velocities(&g.pose(0.0, 0.0).unwrap(), 1.0, 0.0)
        .wheel_centre
        .z;
    let m_eff = ev.generalized_mass / (dz * dz);
    println!("rear: effective vertical mass {m_eff:.4} kg");
    assert!((m_eff - 9.0).abs() < 0.01, "{m_eff} kg");
}

#[test]
fn the_rear_static_load_puts_the_wheel_centre_at_design_height() {
    let fz = rear_static_load();
    assert!((fz - 300.0 * 0.53 / 2.0 * 9.81).abs() < 1e-9, "{fz} N");
    let susp = Suspension::default_rear_left();
    let mut fmu = PhysicsFmu::new(susp.clone());
    fmu.set_real(2, fz).unwrap();
    fmu.set_real(6, 0.01).unwrap();
    fmu.initialize().unwrap();
    let dz = fmu.get_real(18).unwrap() - 0.1999;
    println!(
        "rear: static wheel centre {:.4} mm from design under {fz:.2} N",
        dz * 1e3
    );
    assert!(dz.abs() < 0.2e-3, "{dz} m");
    assert_eq!(fmu.get_real(28).unwrap(), 0.0, "rack travel stays 0");
    assert!((static_height(&susp, fz) - 0.1999 - dz).abs() < 1e-12);
}

#[test]
fn the_rear_wheel_rate_is_50_kn_per_m() {
    let susp = Suspension::default_rear_left();
    let (fz, df) = (rear_static_load(), 10.0);
    let rate = 2.0 * df / (static_height(&susp, fz + df) - static_height(&susp, fz - df));
    println!(
        "rear: wheel rate {:.0} N/m (finite difference, +-{df} N)",
        rate
    );
    assert!((rate - 50e3).abs() < 0.1 * 50e3, "{rate} N/m");
}

/// Run the FMU through `loads` from its equilibrium at the first; outputs
/// and states (bits) after initialization and every step.
fn run(fmu: &mut PhysicsFmu, loads: &[[f64; 7]]) -> Vec<Vec<u64>> {
    let set = |fmu: &mut PhysicsFmu, u: &[f64; 7]| {
        for (vr, &x) in u.iter().enumerate() {
            fmu.set_real(vr as u32, x).unwrap();
        }
    };
    let get = |fmu: &PhysicsFmu| -> Vec<u64> {
        (7..23)
            .chain(26..34)
            .map(|vr| fmu.get_real(vr).unwrap().to_bits())
            .collect()
    };
    set(fmu, &loads[0]);
    fmu.initialize().unwrap();
    let mut out = vec![get(fmu)];
    for u in loads {
        set(fmu, u);
        fmu.step(STEP).unwrap();
        let g = &fmu.suspension().geometry;
        let (phi, s) = (fmu.get_real(26).unwrap(), fmu.get_real(28).unwrap());
        assert!(g.closure_residual(&g.pose(phi, s).unwrap()) < 1e-12);
        out.push(get(fmu));
    }
    out
}

fn loads(s_rack: impl Fn(f64) -> f64) -> Vec<[f64; 7]> {
    (0..5000)
        .map(|k| {
            let t = k as f64 * STEP;
            let u = maneuver(t);
            [
                u.force.x,
                u.force.y,
                u.force.z,
                u.moment.x,
                u.moment.y,
                u.moment.z,
                s_rack(t),
            ]
        })
        .collect()
}

#[test]
fn s_rack_has_no_effect_on_the_rear_physics() {
    let susp = Suspension::default_rear_left();
    let a = run(&mut PhysicsFmu::new(susp.clone()), &loads(|_| 0.0));
    let b = run(
        &mut PhysicsFmu::new(susp.clone()),
        &loads(|t| 0.02 * (2.0 * PI * 0.4 * t).sin() + 0.005),
    );
    assert_eq!(a, b, "bitwise identical outputs, states and derivatives");
    // The rack states s, s_dot are 0 throughout, and so are their derivatives.
    for y in &a {
        assert_eq!([y[18], y[19], y[22], y[23]], [0.0f64.to_bits(); 4]);
    }
    // An importer cannot move the rack of a corner without one: a solver's
    // rack states (a finite-difference Jacobian perturbs them) are held at
    // 0, and their derivatives stay 0.
    let mut fmu = PhysicsFmu::new(susp);
    fmu.initialize().unwrap();
    fmu.set_states(&[0.0, 0.0, 1e-3, -2e-3]).unwrap();
    let mut x = [1.0; 4];
    fmu.get_states(&mut x);
    assert_eq!([x[2], x[3]], [0.0, 0.0]);
    let mut dx = [1.0; 4];
    fmu.derivatives(&mut dx).unwrap();
    assert_eq!([dx[2], dx[3]], [0.0, 0.0]);
    println!(
        "rear: {} steps bit-identical for s_rack = 0 and a 20 mm sine",
        a.len() - 1
    );
}

#[test]
fn s_rack_has_no_effect_on_a_rear_narx_either() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("wishbone-rear-narx-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for r in NarxFmu::RESOURCES {
        let text = if r.name == "suspension.json" {
            REAR_LEFT_JSON.to_string()
        } else {
            std::fs::read_to_string(root.join(r.source)).unwrap()
        };
        std::fs::write(dir.join(r.name), text).unwrap();
    }
    let outputs = |s_rack: f64| -> Vec<u64> {
        let mut fmu = NarxFmu::instantiate(&dir).unwrap();
        fmu.set_real(2, rear_static_load()).unwrap();
        fmu.set_real(6, s_rack).unwrap();
        fmu.initialize().unwrap();
        let mut out = Vec::new();
        for k in 0..500 {
            fmu.set_real(6, s_rack * (k as f64 * 0.01).sin()).unwrap();
            fmu.step(STEP).unwrap();
            out.extend((7..23).map(|vr| fmu.get_real(vr).unwrap().to_bits()));
        }
        out
    };
    assert_eq!(outputs(0.0), outputs(0.01));
}

#[test]
fn the_rear_loop_closes_over_the_travel_range() {
    let g = Suspension::default_rear_left().geometry;
    let (lo, hi) = g.phi_range(0.0);
    assert!(lo < -0.3 && hi > 0.3, "range [{lo}, {hi}] rad");
    let mut worst: f64 = 0.0;
    let mut z = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=400 {
        let phi = lo + (hi - lo) * i as f64 / 400.0;
        let p = g.pose(phi, 0.0).unwrap();
        worst = worst.max(g.closure_residual(&p));
        z = (z.0.min(p.wheel_centre.z), z.1.max(p.wheel_centre.z));
    }
    println!(
        "rear: loop closure residual {worst:e} m over q_lca [{lo:.3}, {hi:.3}] rad (wheel centre z {:.3} .. {:.3} m)",
        z.0, z.1
    );
    assert!(worst < 1e-12, "{worst:e} m");
}

#[test]
fn rear_energy_is_conserved_without_damper_under_loads_fixed_in_space() {
    let susp = Suspension::default_rear_left();
    let sd = SpringDamper {
        c_d: 0.0,
        ..SpringDamper::of(&susp)
    };
    let fz = rear_static_load();
    let load = Vector3::new(0.0, 0.0, fz);
    let u = vertical(fz, LoadFrame::Chassis);
    let total = |x: &State| {
        energy(&susp, &sd, x).unwrap().total()
            - load.dot(&susp.geometry.pose(x.phi, x.s).unwrap().wheel_centre)
    };
    let phi_eq = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let z_eq = susp.geometry.pose(phi_eq, 0.0).unwrap().wheel_centre.z;
    let mut x = State {
        phi: susp
            .geometry
            .phi_at_wheel_height(z_eq + 20e-3, 0.0)
            .unwrap(),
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
    println!(
        "rear T6: relative energy drift {:e} over 10 s",
        drift / swing
    );
    assert!(drift / swing < 1e-4, "relative drift {:e}", drift / swing);
}

#[test]
fn rear_energy_budget_closes_with_damper_and_loads() {
    let susp = Suspension::default_rear_left();
    let sd = SpringDamper::of(&susp);
    let u0 = Inputs {
        s_rack: susp.rack_command(maneuver(0.0).s_rack),
        ..maneuver(0.0)
    };
    let phi = statics::equilibrium(&susp, &sd, 0.0, &u0).unwrap();
    // Augmented state: the four states, net work in, damper loss, |power| in.
    let mut y = [phi, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let e = |y: &[f64; 7]| {
        energy(&susp, &sd, &State::from_array([y[0], y[1], y[2], y[3]]))
            .unwrap()
            .total()
    };
    let e0 = e(&y);
    for k in 0..5000 {
        let m = maneuver(k as f64 * STEP);
        let u = Inputs {
            s_rack: susp.rack_command(m.s_rack),
            ..m
        };
        y = rk4(y, STEP, |z| {
            let x = State::from_array([z[0], z[1], z[2], z[3]]);
            let ev = evaluate(&susp, &sd, &x, &u)?;
            assert_eq!(ev.power_rack(&susp), 0.0, "no rack, no rack power");
            let p_in = ev.power_loads();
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
    let (work_in, loss, gross) = (y[4], y[5], y[6]);
    assert!(loss > 10.0, "damper loss {loss} J");
    let imbalance = work_in - (e(&y) - e0) - loss;
    println!(
        "rear T7: work {work_in:.3} J, dE {:.3} J, loss {loss:.3} J, relative imbalance {:e}",
        e(&y) - e0,
        imbalance / gross
    );
    assert!(
        imbalance.abs() < 1e-4 * gross,
        "imbalance {imbalance} J of {gross} J"
    );
}
