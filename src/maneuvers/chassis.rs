//! The motion of the chassis frame (PHYSICS.md "Frames and signs": body
//! fixed, ISO 8855 axes, origin O on the ground below the front-axle centre
//! at design ride height) as the corner FMUs take it: the specific force
//! `f_ch` of O, the body's angular velocity `w_ch` and angular acceleration
//! `dw_ch`, all in chassis axes. Front and rear corners share this frame.
//!
//! What the generator integrates, and so what the body's pose is:
//! - a planar yaw frame (X, Y, psi, with u, v, r in its axes) whose
//!   acceleration is `(du/dt - v r, dv/dt + u r)`, the model's `a_x`, `a_y`;
//! - the sprung body heaving by z and rolling (phi) and pitching (theta)
//!   about the pivot K, the body point on the ground below the sprung CG,
//!   which stays fixed in the yaw frame: the roll and pitch equations take
//!   moments about those ground-level axes (parallel-axis inertias, the
//!   yaw frame's d'Alembert force at CG height). So the body's reference
//!   point is K, not the CG: the sprung CG swings about K by `h_s theta`,
//!   and carrying the yaw frame's `a_x` up to CG height and back down to O
//!   with the rigid-body formula would add `h theta''` terms that the
//!   generator never integrates.
//!
//! The generator's dynamics are linear in the small roll and pitch angles
//! (corner heights `z + y phi - x theta`, no gyroscopic coupling of roll and
//! pitch with yaw, planar motion unaffected by them). The kinematics here
//! are exact for the pose it integrates, with the attitude
//! `Rz(psi) Ry(theta) Rx(phi)` (ZYX, ISO 8855), so `f_ch`, `w_ch` and
//! `dw_ch` describe one rigid-body motion exactly: a model that integrates
//! them finds the generator's attitude and origin path. What this adds to
//! the linear model is of second order in the angles, or a product of the
//! yaw rate and an angle (`w_ch_x = p - r sin(theta)`).

use super::vehicle::{State, Vehicle, G, P, PHI, Q, R, THETA, U, V, WB};
use nalgebra::{Rotation3, Vector3};

/// The chassis motion at state `st` with derivative `d` (the vehicle's own
/// equations of motion, not a difference of samples), in the order of
/// [`crate::data::CHASSIS_MOTION_HEADER`]: `f_ch` [m/s2] (acceleration of
/// O minus gravity, (0, 0, g) at rest), `w_ch` [rad/s], `dw_ch` [rad/s2],
/// chassis axes.
pub fn chassis_motion(vehicle: &Vehicle, st: &State, d: &State) -> [f64; 9] {
    let (x_pivot, x_origin) = vehicle.chassis_origin();
    // The states p, q, r are the Euler rates phi', theta', psi'.
    let (r, dr) = (st[R], d[R]);
    let (w, dw) = body_rates(st[PHI], st[THETA], [st[P], st[Q], r], [d[P], d[Q], dr]);

    // Acceleration of the pivot K in yaw-frame axes: the yaw frame's own,
    // carried from the total CG to K (x_pivot ahead of it), plus heave.
    let a_pivot = Vector3::new(
        d[U] - st[V] * r - r * r * x_pivot,
        d[V] + st[U] * r + dr * x_pivot,
        d[WB],
    );
    let to_body = Rotation3::from_euler_angles(st[PHI], st[THETA], 0.0).inverse();
    // O is the body point x_origin ahead of K at K's height (both on the
    // ground at design).
    let k_to_o = Vector3::new(x_origin, 0.0, 0.0);
    let f = to_body * (a_pivot + Vector3::new(0.0, 0.0, G))
        + dw.cross(&k_to_o)
        + w.cross(&w.cross(&k_to_o));
    [f.x, f.y, f.z, w.x, w.y, w.z, dw.x, dw.y, dw.z]
}

/// The body-axes angular velocity `w` and acceleration `dw` of the
/// attitude `Rz(psi) Ry(theta) Rx(phi)` (ZYX, ISO 8855) at roll `phi` and
/// pitch `theta` [rad], from the Euler rates `[phi', theta', psi']`
/// [rad/s] and their rates `[phi'', theta'', psi'']` [rad/s2]: the rate
/// map and its time derivative (body components of an angular velocity
/// change at its inertial rate, as w x w = 0). Generic kinematics, also
/// what the generalization suite's body is given
/// ([`crate::generalization::chassis`]).
pub fn body_rates(
    phi: f64,
    theta: f64,
    [p, q, r]: [f64; 3],
    [dp, dq, dr]: [f64; 3],
) -> (Vector3<f64>, Vector3<f64>) {
    let (s_phi, c_phi) = phi.sin_cos();
    let (s_th, c_th) = theta.sin_cos();
    let w = Vector3::new(
        p - r * s_th,
        q * c_phi + r * s_phi * c_th,
        -q * s_phi + r * c_phi * c_th,
    );
    let dw = Vector3::new(
        dp - dr * s_th - r * q * c_th,
        dq * c_phi - q * p * s_phi + dr * s_phi * c_th + r * p * c_phi * c_th
            - r * q * s_phi * s_th,
        -dq * s_phi - q * p * c_phi + dr * c_phi * c_th
            - r * p * s_phi * c_th
            - r * q * c_phi * s_th,
    );
    (w, dw)
}

/// [rad/s] The largest difference between the body rate `w_ch` (columns 3..6
/// of each `motion` row) and the rate of the attitudes `att`, sampled every
/// `h`, by central differences over +-n samples: dR/dt = R [w]x. The
/// generators' tests hold their chassis motion to it (truncation only: it
/// grows by 4 when n doubles).
#[cfg(test)]
pub(crate) fn worst_rate_error(
    att: &[Rotation3<f64>],
    motion: &[[f64; 9]],
    h: f64,
    n: usize,
) -> f64 {
    (n..att.len() - n)
        .map(|k| {
            let dr = (att[k + n].matrix() - att[k - n].matrix()) / (2.0 * n as f64 * h);
            let w_cross: nalgebra::Matrix3<f64> = att[k].matrix().transpose() * dr;
            let w_fd = Vector3::new(w_cross[(2, 1)], w_cross[(0, 2)], w_cross[(1, 0)]);
            let m = &motion[k];
            (w_fd - Vector3::new(m[3], m[4], m[5])).norm()
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::super::road::Road;
    use super::super::vehicle::{Inputs, RoadFrame, VehicleParams, PSI, ZB};
    use super::*;

    /// Body to inertial axes, the attitude the chassis motion assumes.
    fn attitude(st: &State) -> Rotation3<f64> {
        Rotation3::from_euler_angles(st[PHI], st[THETA], st[PSI])
    }

    /// [m] inertial position of O from the pose alone (no rates): the yaw
    /// frame at (X, Y) on the ground, K at x_pivot in it, heave, rotation.
    fn origin_position(v: &Vehicle, st: &State) -> Vector3<f64> {
        let (x_pivot, x_origin) = v.chassis_origin();
        let yaw = Rotation3::from_euler_angles(0.0, 0.0, st[PSI]);
        Vector3::new(st[0], st[1], 0.0)
            + yaw * Vector3::new(x_pivot, 0.0, st[ZB])
            + attitude(st) * Vector3::new(x_origin, 0.0, 0.0)
    }

    #[test]
    fn attitude_lifts_the_corners_as_the_generator_small_angle_heights_do() {
        // The generator's corner height z + y phi - x theta (x from K) is
        // the first-order part of the attitude's: the roll and pitch signs
        // (+phi left side up, +theta nose down) agree with Rx, Ry.
        let (phi, theta): (f64, f64) = (0.01, -0.02);
        let r = Rotation3::from_euler_angles(phi, theta, 0.3);
        for (x, y) in [
            (0.83_f64, 0.6_f64),
            (0.83, -0.6),
            (-0.74, 0.59),
            (-0.74, -0.59),
        ] {
            let z = (r * Vector3::new(x, y, 0.0)).z;
            let linear = y * phi - x * theta;
            // A ground point has no second-order height: the remainder is
            // |x| theta^3 / 6 + |y| |phi| (theta^2 / 2 + phi^2 / 6) < 2.5e-6 m.
            assert!((z - linear).abs() < 2.5e-6, "({x}, {y}): {z} vs {linear}");
        }
    }

    #[test]
    fn chassis_motion_is_one_rigid_body_motion_of_the_integrated_pose() {
        // Braking in a sinusoidal steer from 72 km/h: roll, pitch, yaw and
        // heave all move. Samples every 1 ms as the event loop takes them.
        let v = Vehicle::new(VehicleParams::default());
        let road = Road::flat();
        let frame = RoadFrame {
            s0: 0.0,
            x0: 0.0,
            y0: 0.0,
            tx: 1.0,
            ty: 0.0,
        };
        let h = 1e-3;
        let mut st = v.initial_state(0.0, 0.0, 0.0, 20.0);
        let (mut pos, mut att, mut motion) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..1500 {
            let t = k as f64 * h;
            let inputs = Inputs {
                throttle: 0.0,
                brake: if t > 0.3 { 0.5 } else { 0.0 },
                s_rack: 0.006 * (2.0 * std::f64::consts::PI * 1.0 * t).sin(),
            };
            let (d, _) = v.derivatives(&st, &inputs, &road, &frame);
            pos.push(origin_position(&v, &st));
            att.push(attitude(&st));
            motion.push(chassis_motion(&v, &st, &d));
            for _ in 0..2 {
                v.rk4(&mut st, &inputs, &road, &frame, 0.5 * h);
            }
        }
        let vec3 = |m: &[f64; 9], i: usize| Vector3::new(m[i], m[i + 1], m[i + 2]);
        // Sanity: the manoeuvre does move the body in every rotation.
        let peak = |i: usize| motion.iter().map(|m| m[i].abs()).fold(0.0, f64::max);
        assert!(peak(3) > 0.02 && peak(4) > 0.01 && peak(5) > 0.1);

        // w is the body rate of the attitude, dR/dt = R [w]x: central
        // differences over +-n samples agree to their truncation
        // (n h)^2 / 6 |R'''|, largest at the brake step (pitch jerk). Its
        // factor 4 from n = 1 to 2 shows that nothing but truncation is
        // left: an error in the rate formulas would not shrink with h.
        let worst_w = |n: usize| worst_rate_error(&att, &motion, h, n);
        let (e1, e2) = (worst_w(1), worst_w(2));
        assert!(
            e1 < 3e-4 && (3.5..4.5).contains(&(e2 / e1)),
            "w vs attitude rate: {e1:e}, {e2:e} rad/s"
        );

        // The specific force with gravity re-added, integrated over 0.2 s
        // windows (trapezoid), gives the change of O's velocity (central
        // differences of its position): to 1e-4 of that change (2 .. 3 m/s
        // here; the two truncations leave about 1e-5).
        let g = Vector3::new(0.0, 0.0, -G);
        let a_inertial: Vec<Vector3<f64>> = (0..motion.len())
            .map(|k| att[k] * vec3(&motion[k], 0) + g)
            .collect();
        let vel = |k: usize| (pos[k + 1] - pos[k - 1]) / (2.0 * h);
        let window = 200;
        let mut worst: f64 = 0.0;
        for k0 in (1..motion.len() - window - 1).step_by(100) {
            let k1 = k0 + window;
            let integral: Vector3<f64> = (k0..k1)
                .map(|k| 0.5 * h * (a_inertial[k] + a_inertial[k + 1]))
                .sum();
            let change = vel(k1) - vel(k0);
            let rel = (integral - change).norm() / change.norm();
            assert!(
                rel < 1e-4,
                "window at {k0} ms: integral {integral:?} vs change {change:?}"
            );
            worst = worst.max(rel);
        }
        eprintln!(
            "w vs attitude rate {e1:e} rad/s (x{:.2} at 2 h); velocity change to {worst:e}",
            e2 / e1
        );
    }
}
