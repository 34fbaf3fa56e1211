//! PHYSICS.md T3 (static equilibrium at the design load), T4 (gravity
//! only) and T10 (joint reactions balance loads and weights).

use nalgebra::Vector3;
use wishbone::physics::dynamics::{evaluate, rack_force, Inputs, LoadFrame, SpringDamper, State};
use wishbone::physics::{statics, Suspension};

/// [N] the static front-left wheel load of PHYSICS.md.
const F_STATIC: f64 = 691.6;

fn vertical(fz: f64) -> Inputs {
    Inputs {
        force: Vector3::new(0.0, 0.0, fz),
        ..Default::default()
    }
}

fn rest(phi: f64) -> State {
    State {
        phi,
        ..Default::default()
    }
}

#[test]
fn static_equilibrium_holds_design_height_under_design_load() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let u = vertical(F_STATIC);
    let phi = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let ev = evaluate(&susp, &sd, &rest(phi), &u).unwrap();
    let dz = ev.pose.wheel_centre.z - susp.geometry.design_wheel_centre().z;
    assert!(dz.abs() < 0.2e-3, "wheel centre {dz} m from design height");
    assert!(
        (ev.strut.spring - 864.3).abs() < 5.0,
        "spring force {} N",
        ev.strut.spring
    );
    assert!(
        ev.phi_ddot.abs() < 1e-9,
        "not at rest: {} rad/s2",
        ev.phi_ddot
    );
    // F_lcas at design points from the chassis mount to the LCA mount.
    let dir = ev.strut.on_lca.normalize();
    assert!(
        (dir - Vector3::new(0.0, 0.5637, -0.8260)).norm() < 2e-4,
        "{dir}"
    );
}

#[test]
fn effective_vertical_mass_and_motion_ratio_at_design() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let ev = evaluate(&susp, &sd, &rest(0.0), &vertical(F_STATIC)).unwrap();
    let p = susp.geometry.velocities(&ev.pose, 1.0, 0.0);
    let m_eff = ev.generalized_mass / p.wheel_centre.z.powi(2);
    assert!((m_eff - 8.548).abs() < 0.005, "effective mass {m_eff} kg");
    let mr = -ev.pose.strut_dir.dot(&p.strut_lca) / p.wheel_centre.z;
    assert!((mr - 0.7035).abs() < 0.0005, "motion ratio {mr}");
}

#[test]
fn gravity_alone_droops_the_wheel_and_puts_the_spring_in_tension() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let u = vertical(0.0);
    let phi = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let ev = evaluate(&susp, &sd, &rest(phi), &u).unwrap();
    let dz = ev.pose.wheel_centre.z - susp.geometry.design_wheel_centre().z;
    // "about -16 mm" and "about -121 N": +-0.5 mm, +-3 N.
    assert!((dz + 16e-3).abs() < 0.5e-3, "droop {dz} m");
    assert!(
        (ev.strut.spring + 121.0).abs() < 3.0,
        "spring {} N",
        ev.strut.spring
    );
    // Cross-check with a linear estimate: droop = F / wheel rate, wheel rate
    // = k_S MR^2, about the design point (differs by the geometric terms).
    let mr: f64 = 0.7035;
    let linear = -F_STATIC / (sd.k_s * mr * mr);
    assert!(
        (dz - linear).abs() < 1.0e-3,
        "droop {dz} vs linear {linear}"
    );
}

#[test]
fn chassis_reactions_balance_loads_and_weights_at_equilibrium() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let masses =
        susp.carrier.mass + susp.uca.mass + susp.lca.mass + susp.tie_rod.mass + susp.rack_mass;
    for (force, moment, s) in [
        (Vector3::new(0.0, 0.0, F_STATIC), Vector3::zeros(), 0.0),
        (
            Vector3::new(-800.0, 1500.0, 1400.0),
            Vector3::new(60.0, -250.0, 40.0),
            0.006,
        ),
        (
            Vector3::new(400.0, -900.0, 300.0),
            Vector3::new(-30.0, 120.0, -20.0),
            -0.012,
        ),
    ] {
        let u = Inputs {
            force,
            moment,
            frame: LoadFrame::Carrier,
            s_rack: s,
            chassis: None,
        };
        let phi = statics::equilibrium(&susp, &sd, s, &u).unwrap();
        let x = State {
            phi,
            s,
            ..Default::default()
        };
        let r = statics::joint_reactions(&susp, &sd, &x, &u).unwrap();
        // Newton–Euler of every body agrees with the Kane equilibrium.
        assert!(r.residual < 1e-9, "body equations residual {}", r.residual);
        let ev = evaluate(&susp, &sd, &x, &u).unwrap();
        let sum = r.uca_pivot.0
            + r.lca_pivot.0
            + r.strut_mount
            + r.rack
            + ev.hub_force
            + susp.gravity * masses;
        assert!(sum.norm() < 1e-6, "net force {sum} N");
        // Revolute joints transmit no moment about their axes.
        let (_, e_u) = susp.geometry.uca_pivot();
        let (_, e_l) = susp.geometry.lca_pivot();
        assert!(r.uca_pivot.1.dot(&e_u).abs() < 1e-9);
        assert!(r.lca_pivot.1.dot(&e_l).abs() < 1e-9);
        // The steering actuator force from the rack's balance equals the one
        // from Kane's equation along s.
        let actuator = rack_force(&susp, &ev);
        assert!(
            (r.rack.y - actuator).abs() < 1e-6 * (1.0 + actuator.abs()),
            "{} vs {actuator}",
            r.rack.y,
        );
        // Teeth: off equilibrium the body equations cannot all hold.
        let off = statics::joint_reactions(
            &susp,
            &sd,
            &State {
                phi: phi + 1e-3,
                ..x
            },
            &u,
        )
        .unwrap();
        println!(
            "T10: residual {:e} at equilibrium, {:e} off it; net force {:e} N",
            r.residual,
            off.residual,
            sum.norm()
        );
        assert!(
            off.residual > 1e-3,
            "residual {} off equilibrium",
            off.residual
        );
    }
}

#[test]
fn without_a_spring_the_wheel_hangs_on_the_rebound_stop() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper {
        k_s: 0.0,
        ..SpringDamper::of(&susp)
    };
    let u = vertical(0.0);
    let phi = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let ev = evaluate(&susp, &sd, &rest(phi), &u).unwrap();
    let rebound = susp.params.stops.rebound_length;
    assert!(ev.strut.length > rebound, "strut {} m", ev.strut.length);
    // The stop alone carries the weight: F = c pen^2 in tension.
    let pen = ev.strut.length - rebound;
    assert!((ev.strut.stops + susp.params.stops.coefficient * pen * pen).abs() < 1e-9);
    assert!(ev.strut.stops < -50.0 && ev.phi_ddot.abs() < 1e-9);
}

#[test]
fn bump_stop_engages_under_a_3_kn_wheel_load_and_carries_the_excess() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let u = vertical(3000.0);
    let phi = statics::equilibrium(&susp, &sd, 0.0, &u).unwrap();
    let ev = evaluate(&susp, &sd, &rest(phi), &u).unwrap();
    let bump = susp.params.stops.bump_length;
    assert!(ev.strut.length < bump, "strut {} m", ev.strut.length);
    let pen = bump - ev.strut.length;
    assert!((ev.strut.stops - susp.params.stops.coefficient * pen * pen).abs() < 1e-9);
    // Without the stop the spring alone lets the wheel rise further.
    let mut params = susp.params.clone();
    params.stops.coefficient = 0.0;
    let soft = Suspension::from_params(params, "no stops").unwrap();
    let phi_soft = statics::equilibrium(&soft, &sd, 0.0, &u).unwrap();
    let z = |s: &Suspension, phi: f64| s.geometry.pose(phi, 0.0).unwrap().wheel_centre.z;
    assert!(
        z(&soft, phi_soft) > z(&susp, phi) + 5e-3,
        "the stop must hold the wheel back"
    );
    let r = statics::joint_reactions(&susp, &sd, &rest(phi), &u).unwrap();
    assert!(r.residual < 1e-9, "{}", r.residual);
}
