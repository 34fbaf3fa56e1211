//! Issue 20: a corner on a moving car. The chassis motion against closed
//! forms (a heave acceleration is a scaled gravity, a yaw rate's
//! centripetal load on each body, a pitch acceleration's generalized
//! force), the Jacobi integral of the relative motion in a steadily
//! rotating frame, and the loads on the chassis against the whole corner's
//! Newton–Euler balance and the static T10 reactions.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};
use wishbone::maneuvers::{generate_scaled, DEFAULT_SEED, EVENTS};
use wishbone::physics::dynamics::{
    energy, evaluate, rack_force, state_derivative, Inputs, LoadFrame, SpringDamper, State,
};
use wishbone::physics::frame::ChassisMotion;
use wishbone::physics::integrator;
use wishbone::physics::reactions::{chassis_loads, corner_balance};
use wishbone::physics::{statics, Suspension};

type V3 = Vector3<f64>;

const G: f64 = 9.81;
const F_STATIC: f64 = 691.6;

fn loads(force: V3, moment: V3, s_rack: f64, chassis: Option<ChassisMotion>) -> Inputs {
    Inputs {
        force,
        moment,
        frame: LoadFrame::Carrier,
        s_rack,
        chassis,
    }
}

fn resting(susp: &Suspension, s: f64, u: &Inputs) -> State {
    State {
        phi: statics::equilibrium(susp, &SpringDamper::of(susp), s, u).unwrap(),
        s,
        ..Default::default()
    }
}

/// A lively body motion at time `t`: braking and cornering, heave, roll,
/// pitch and yaw with their accelerations.
fn body_motion(t: f64) -> ChassisMotion {
    let w = |f: f64| (2.0 * PI * f * t).sin();
    ChassisMotion {
        f: V3::new(-6.0 * w(0.7), 8.0 * w(0.3), G + 3.0 * w(1.9)),
        w: V3::new(0.4 * w(1.1), -0.3 * w(0.8), 0.9 * w(0.3)),
        dw: V3::new(4.0 * w(2.3), -3.0 * w(1.7), 2.0 * w(0.6)),
    }
}

/// A steady heave acceleration is a heavier gravity: the statics and the
/// whole motion move exactly as under g' (the same bits).
#[test]
fn a_steady_heave_acceleration_is_a_scaled_gravity() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let factor = 1.3;
    let mut params = susp.params.clone();
    params.gravity = factor * G;
    let heavy = Suspension::from_params(params, "heavier gravity").unwrap();
    let heave = ChassisMotion {
        f: V3::new(0.0, 0.0, factor * G),
        w: V3::zeros(),
        dw: V3::zeros(),
    };
    let hub = V3::new(-200.0, 400.0, F_STATIC);
    let on_car = loads(hub, V3::zeros(), 0.004, Some(heave));
    let under_g = loads(hub, V3::zeros(), 0.004, None);
    let (x0, y0) = (
        resting(&susp, 0.004, &on_car),
        resting(&heavy, 0.004, &under_g),
    );
    assert_eq!(x0.phi.to_bits(), y0.phi.to_bits(), "statics");
    let rest = resting(&susp, 0.004, &loads(hub, V3::zeros(), 0.004, None));
    assert!(
        x0.phi < rest.phi - 1e-3,
        "the wheel sinks under 1.3 g: {} vs {}",
        x0.phi,
        rest.phi
    );
    let (mut x, mut y) = (x0, y0);
    for k in 0..2000 {
        let fz = F_STATIC + 300.0 * (k as f64 * 0.02).sin();
        let u = Inputs {
            force: V3::new(0.0, 0.0, fz),
            ..on_car
        };
        let v = Inputs {
            force: V3::new(0.0, 0.0, fz),
            ..under_g
        };
        x = integrator::step(&susp, &sd, &x, &u).unwrap();
        y = integrator::step(&heavy, &sd, &y, &v).unwrap();
        assert_eq!(x, y, "at {k} ms");
    }
}

/// A steady yaw rate: with the corner at rest relative to the chassis,
/// every body feels its centripetal load -m (f + w x (w x r)), so the
/// wrench on the chassis is the hub wrench less those, body by body, from
/// the CoM positions alone; and the outward load pulls the wheel into
/// rebound with no steering.
#[test]
fn a_steady_yaw_rate_gives_the_centripetal_load_on_each_body() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let (omega, v) = (1.2, 15.0);
    let turn = ChassisMotion {
        f: V3::new(0.0, v * omega, G),
        w: V3::new(0.0, 0.0, omega),
        dw: V3::zeros(),
    };
    let hub = V3::new(0.0, 900.0, F_STATIC);
    let u = loads(hub, V3::zeros(), 0.0, Some(turn));
    let x = resting(&susp, 0.0, &u);
    let ev = evaluate(&susp, &sd, &x, &u).unwrap();
    assert!(ev.phi_ddot.abs() < 1e-9, "at rest relative to the chassis");
    let c = chassis_loads(&susp, &ev.kinetic());
    let p = &ev.pose;
    let bodies = [
        (susp.carrier.mass, p.com_carrier),
        (susp.uca.mass, p.com_uca),
        (susp.lca.mass, p.com_lca),
        (susp.tie_rod.mass, p.com_tie_rod),
        (susp.rack_mass, p.tr_in),
    ];
    // w x (w x r) = -omega^2 (r_x, r_y, 0) for w along z.
    let centripetal = |r: &V3| V3::new(-r.x, -r.y, 0.0) * omega * omega;
    let mut force = ev.hub_force;
    let mut moment = p.wheel_centre.cross(&ev.hub_force) + ev.hub_moment;
    for (m, r) in bodies {
        let d = -(turn.f + centripetal(&r)) * m;
        force += d;
        moment += r.cross(&d);
    }
    // The bodies turn with the chassis at w: w x I w on each rigid body.
    for (i0, rot) in [
        (&susp.carrier.inertia, &p.rot_carrier),
        (&susp.uca.inertia, &p.rot_uca),
        (&susp.lca.inertia, &p.rot_lca),
    ] {
        let i: Matrix3<f64> = rot * i0 * rot.transpose();
        moment -= turn.w.cross(&(i * turn.w));
    }
    let rod = (p.tr_out - p.tr_in).normalize();
    let it = susp.tie_rod_transverse_inertia;
    // Slender rod: H = I_t (w - (w.e) e), so w x H = -I_t (w.e) w x e.
    moment += turn.w.cross(&rod) * (it * turn.w.dot(&rod));
    println!(
        "yaw {omega} rad/s: F_ch {:?} vs {:?}, M_ch {:?} vs {:?}",
        c.force, force, c.moment, moment
    );
    assert!((c.force - force).norm() < 1e-8, "{} vs {force}", c.force);
    assert!(
        (c.moment - moment).norm() < 1e-8,
        "{} vs {moment}",
        c.moment
    );
    let still = resting(&susp, 0.0, &loads(hub, V3::zeros(), 0.0, None));
    assert!(x.phi != still.phi, "the centripetal load moves the wheel");
}

/// A pitch acceleration on a corner at rest relative to the chassis: the
/// generalized force of every body's transport load -m dw x r and moment
/// -I dw, from the partial velocities, over the generalized mass.
#[test]
fn a_pitch_acceleration_drives_the_lca_by_its_generalized_force() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let hub = V3::new(0.0, 0.0, F_STATIC);
    let x = resting(&susp, 0.0, &loads(hub, V3::zeros(), 0.0, None));
    let alpha = V3::new(0.0, 6.0, 0.0);
    let pitch = ChassisMotion {
        dw: alpha,
        ..ChassisMotion::at_rest(susp.gravity)
    };
    let ev = evaluate(&susp, &sd, &x, &loads(hub, V3::zeros(), 0.0, Some(pitch))).unwrap();
    let g = &susp.geometry;
    let pose = g.pose(x.phi, 0.0).unwrap();
    let p = g.velocities(&pose, 1.0, 0.0);
    let turn = |i0: &Matrix3<f64>, r: &Matrix3<f64>| r * i0 * r.transpose();
    let rod = pose.tr_out - pose.tr_in;
    let q = -(susp.carrier.mass * p.com_carrier.dot(&alpha.cross(&pose.com_carrier))
        + susp.uca.mass * p.com_uca.dot(&alpha.cross(&pose.com_uca))
        + susp.lca.mass * p.com_lca.dot(&alpha.cross(&pose.com_lca))
        + susp.tie_rod.mass * p.com_tie_rod.dot(&alpha.cross(&pose.com_tie_rod))
        + p.w_carrier
            .dot(&(turn(&susp.carrier.inertia, &pose.rot_carrier) * alpha))
        + p.w_uca
            .dot(&(turn(&susp.uca.inertia, &pose.rot_uca) * alpha))
        + p.w_lca
            .dot(&(turn(&susp.lca.inertia, &pose.rot_lca) * alpha))
        + susp.tie_rod_transverse_inertia
            * p.w_tie_rod
                .dot(&(alpha - rod * (alpha.dot(&rod) / rod.norm_squared()))));
    let want = q / ev.generalized_mass;
    println!(
        "pitch 6 rad/s2: phi_ddot {} rad/s2, closed form {want}",
        ev.phi_ddot
    );
    assert!(want.abs() > 0.05, "a real effect: {want}");
    assert!(
        (ev.phi_ddot - want).abs() < 1e-9 * (1.0 + want.abs()),
        "{} vs {want}",
        ev.phi_ddot
    );
}

/// In a frame turning steadily (constant w, constant specific force in
/// chassis axes) the relative motion without damping keeps its Jacobi
/// integral: relative kinetic energy + sum m f.r - 1/2 m |w x r|^2 -
/// 1/2 w.I w + strut energy - F.r_wc (loads fixed in the chassis).
/// Coriolis forces do no work.
#[test]
fn the_jacobi_integral_holds_in_a_steadily_rotating_frame() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper {
        c_d: 0.0,
        ..SpringDamper::of(&susp)
    };
    let turn = ChassisMotion {
        f: V3::new(1.5, 10.0, G),
        w: V3::new(0.2, -0.3, 1.5),
        dw: V3::zeros(),
    };
    let load = V3::new(0.0, 600.0, F_STATIC);
    let u = Inputs {
        force: load,
        frame: LoadFrame::Chassis,
        chassis: Some(turn),
        ..Default::default()
    };
    let g = &susp.geometry;
    let jacobi = |x: &State| {
        let pose = g.pose(x.phi, x.s).unwrap();
        let e = energy(&susp, &sd, x).unwrap();
        let mut v = -load.dot(&pose.wheel_centre);
        for (m, r) in [
            (susp.carrier.mass, pose.com_carrier),
            (susp.uca.mass, pose.com_uca),
            (susp.lca.mass, pose.com_lca),
            (susp.tie_rod.mass, pose.com_tie_rod),
        ] {
            v += m * turn.f.dot(&r) - 0.5 * m * turn.w.cross(&r).norm_squared();
        }
        for (i0, rot) in [
            (&susp.carrier.inertia, &pose.rot_carrier),
            (&susp.uca.inertia, &pose.rot_uca),
            (&susp.lca.inertia, &pose.rot_lca),
        ] {
            v -= 0.5 * turn.w.dot(&(rot * i0 * rot.transpose() * turn.w));
        }
        let rod = (pose.tr_out - pose.tr_in).normalize();
        v -= 0.5 * susp.tie_rod_transverse_inertia * turn.w.cross(&rod).norm_squared();
        e.kinetic + e.spring + e.stops + v
    };
    let eq = resting(&susp, 0.0, &u);
    let mut x = State {
        phi: eq.phi + 0.06,
        ..eq
    };
    let j0 = jacobi(&x);
    let swing = j0 - jacobi(&eq);
    assert!(swing > 5.0, "oscillation energy {swing} J");
    let mut drift: f64 = 0.0;
    for _ in 0..5000 {
        x = integrator::step(&susp, &sd, &x, &u).unwrap();
        drift = drift.max((jacobi(&x) - j0).abs());
    }
    println!(
        "Jacobi integral: relative drift {:e} over 5 s",
        drift / swing
    );
    assert!(drift / swing < 1e-4, "relative drift {:e}", drift / swing);
}

/// The loads on the chassis from the joints equal the whole corner's
/// Newton–Euler balance (hub wrench plus every body's d'Alembert load) to
/// round-off, and the LCA axis equation the solve leaves out holds, on
/// every test maneuver (shortened to a fifth) on a moving body, and on the
/// rear corner. The rack's reaction along its axis is the steering
/// actuator's force from Kane's equation along the rack travel.
#[test]
fn the_wrench_on_the_chassis_is_the_newton_euler_balance_of_the_corner() {
    let mut worst = (0.0_f64, 0.0_f64, 0.0_f64);
    for (susp, events) in [
        (Suspension::default_front_left(), &EVENTS[1..]),
        (Suspension::default_rear_left(), &EVENTS[1..4]),
    ] {
        let sd = SpringDamper::of(&susp);
        for name in events {
            let r = generate_scaled(name, DEFAULT_SEED, 0.2).unwrap().record;
            let hub = if susp.steered { &r.hub_fl } else { &r.hub_rl };
            let at = |k: usize| {
                loads(
                    V3::new(hub[0][k], hub[1][k], hub[2][k]),
                    V3::new(hub[3][k], hub[4][k], hub[5][k]),
                    r.s_rack[k],
                    Some(body_motion(k as f64 * 1e-3)),
                )
            };
            let mut x = resting(&susp, susp.rack_command(r.s_rack[0]), &at(0));
            for k in 0..r.time.len() {
                let u = at(k);
                let ev = evaluate(&susp, &sd, &x, &u).unwrap();
                let c = chassis_loads(&susp, &ev.kinetic());
                let (force, moment) = corner_balance(&susp, &ev.kinetic());
                let scale = 1.0 + force.norm();
                let (df, dm) = ((c.force - force).norm(), (c.moment - moment).norm());
                assert!(df < 1e-9 * scale, "{name} {k}: F_ch {} vs {force}", c.force);
                assert!(
                    dm < 1e-9 * scale,
                    "{name} {k}: M_ch {} vs {moment}",
                    c.moment
                );
                assert!(
                    c.residual.abs() < 1e-9 * scale,
                    "{name} {k}: LCA axis {}",
                    c.residual
                );
                let actuator = rack_force(&susp, &ev);
                assert!(
                    (c.tie_rod_inner.y + actuator).abs() < 1e-9 * scale,
                    "{name} {k}: rack {} vs actuator {actuator}",
                    c.tie_rod_inner.y
                );
                worst = (
                    worst.0.max(df / scale),
                    worst.1.max(dm / scale),
                    worst.2.max(c.residual.abs() / scale),
                );
                x = integrator::step(&susp, &sd, &x, &u).unwrap();
            }
        }
    }
    println!(
        "Newton-Euler: worst relative force {:e}, moment {:e}, LCA axis residual {:e}",
        worst.0, worst.1, worst.2
    );
}

/// At rest the joints' reactions are the static T10 ones
/// (`statics::joint_reactions`, a separate least-squares solve), the axial
/// force of each arm is split half and half, and the sum balances loads
/// and weights.
#[test]
fn at_rest_the_reactions_are_the_static_t10_ones() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    for (force, moment, s) in [
        (V3::new(0.0, 0.0, F_STATIC), V3::zeros(), 0.0),
        (
            V3::new(-800.0, 1500.0, 1400.0),
            V3::new(60.0, -250.0, 40.0),
            0.006,
        ),
    ] {
        let u = loads(force, moment, s, None);
        let x = resting(&susp, s, &u);
        let ev = evaluate(&susp, &sd, &x, &u).unwrap();
        let c = chassis_loads(&susp, &ev.kinetic());
        let t10 = statics::joint_reactions(&susp, &sd, &x, &u).unwrap();
        let close = |a: V3, b: V3, what: &str| {
            assert!((a - b).norm() < 1e-6, "{what}: {a} vs {b}");
        };
        close(c.uca_front + c.uca_rear, -t10.uca_pivot.0, "UCA pivots");
        close(c.lca_front + c.lca_rear, -t10.lca_pivot.0, "LCA pivots");
        close(c.strut_top, -t10.strut_mount, "strut top mount");
        close(c.tie_rod_inner, -t10.rack, "rack");
        let masses =
            susp.carrier.mass + susp.uca.mass + susp.lca.mass + susp.tie_rod.mass + susp.rack_mass;
        close(c.force, ev.hub_force + susp.gravity * masses, "total");
        for (front, rear, (_, e)) in [
            (c.uca_front, c.uca_rear, susp.geometry.uca_pivot()),
            (c.lca_front, c.lca_rear, susp.geometry.lca_pivot()),
        ] {
            assert!((front.dot(&e) - rear.dot(&e)).abs() < 1e-9, "axial split");
        }
        println!(
            "T10 at {force}: F_ch {:.3?} N, strut top {:.3?} N",
            c.force, c.strut_top
        );
    }
}

/// The chassis motion changes only what it should: a yaw rate with the
/// corner at rest relative to the chassis leaves the state derivative's
/// position part alone, and the Coriolis force vanishes when nothing moves
/// relative to the chassis.
#[test]
fn the_rotating_frame_terms_are_affine_in_the_relative_rate() {
    let susp = Suspension::default_front_left();
    let sd = SpringDamper::of(&susp);
    let spin = ChassisMotion {
        w: V3::new(0.0, 0.0, 2.0),
        ..ChassisMotion::at_rest(susp.gravity)
    };
    let hub = V3::new(0.0, 0.0, F_STATIC);
    let still = State {
        phi: 0.01,
        ..Default::default()
    };
    let moving = State {
        phi_dot: 1.5,
        ..still
    };
    let d = |x: &State, c: Option<ChassisMotion>| {
        state_derivative(&susp, &sd, x, &loads(hub, V3::zeros(), 0.0, c)).unwrap()[1]
    };
    // With relative motion the Coriolis and gyroscopic terms add to the
    // centripetal one; their sum is linear in phi_dot at fixed w.
    let base = d(&still, Some(spin)) - d(&still, None);
    let with_rate = d(&moving, Some(spin)) - d(&moving, None);
    let with_double = d(
        &State {
            phi_dot: 3.0,
            ..still
        },
        Some(spin),
    ) - d(
        &State {
            phi_dot: 3.0,
            ..still
        },
        None,
    );
    let lin = (with_double - base) - 2.0 * (with_rate - base);
    assert!(base.abs() > 1e-3, "centripetal effect {base}");
    assert!(lin.abs() < 1e-9, "Coriolis linear in the rate: {lin}");
}
