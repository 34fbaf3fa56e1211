//! The motion of the chassis frame (PHYSICS.md "Frames and signs": body
//! fixed, ISO 8855 axes, origin O on the ground below the front-axle centre
//! at design ride height) as the corner FMUs take it: the specific force
//! `f_ch` of O, the body's angular velocity `w_ch` and angular acceleration
//! `dw_ch`, all in chassis axes — for the suite's car, whose body has no
//! roll or pitch degree of freedom of its own.
//!
//! What [`super::vehicle`] integrates:
//! - a planar yaw frame: X, Y (the CG's ground point), psi, with u, v, r in
//!   its axes; the CG's acceleration is `(du/dt - v r, dv/dt + u r)`, the
//!   single track's `a_x`, `a_y`, and roll and pitch do not act on it;
//! - four quarter cars whose sprung corner masses move only vertically in
//!   that frame, by `z_FL .. z_RR` from the static equilibrium at rest (the
//!   design ride height). The load transfer (algebraic in the lagged
//!   accelerations) pushes on them; roll and pitch are nowhere a state,
//!   only implied by these heights.
//!
//! So the body is taken as the rigid body those heights define, turning
//! about ground-level axes through O:
//! - heave of O `z_O = (z_FL + z_FR) / 2`, the front axle's mean height;
//! - roll `phi = (z_FL - z_FR) / t_f` (+ left side up);
//! - pitch `theta = (z_R - z_F) / l`, the axles' mean heights over the
//!   wheelbase (+ nose down);
//! - O at its station `a` ahead of the CG in the yaw frame, moving
//!   vertically in it by `z_O` only.
//!
//! Why ground-level axes: a body turned by (phi, theta) about them lifts
//! its ground points by `z_O + y phi - x theta` and, to first order, moves
//! them only vertically — as the quarter cars move. A pivot at height h
//! would swing those points horizontally by `h phi`, a motion the planar
//! model never integrates; the roll-centre heights enter only its load
//! split, not its kinematics.
//!
//! Why the roll of the front pair: four heights are one more than a rigid
//! body has (the warp of the four springs). Taking the roll where the
//! front-left corner is puts that corner on the body's plane, so the
//! chassis' vertical motion over it — what the front-left FMU's spring and
//! damper work against — is that of the quarter car behind the hub loads;
//! the warp shows only at the rear, whose pair rolls by `phi` plus it.
//!
//! The rates and accelerations of heave, roll and pitch are the same
//! linear combinations of the corners' rates (states) and of their
//! accelerations (the quarter cars' equations of motion), never a
//! difference of samples. The kinematics are exact for that pose with the
//! attitude `Rz(psi) Ry(theta) Rx(phi)` (ZYX, ISO 8855), so the nine
//! channels describe one rigid-body motion exactly; its corners sit off
//! the quarter cars' heights by third-order terms (`|y| phi (phi^2 / 6 +
//! theta^2 / 2)`, below 1e-6 m) and, at the rear, by the warp.

use super::vehicle::{State, Vehicle, FL, FR, G, R, RL, RR, U, V, WS, ZS};
use crate::maneuvers::chassis::body_rates;
use nalgebra::{Rotation3, Vector3};

/// Heave of O, roll and pitch `[z_O, phi, theta]` from the four corners'
/// heights [m]; linear, so the same map turns their rates and
/// accelerations into those of heave, roll and pitch.
fn heave_roll_pitch(car: &Vehicle, corner: [f64; 4]) -> [f64; 3] {
    let front = 0.5 * (corner[FL] + corner[FR]);
    let rear = 0.5 * (corner[RL] + corner[RR]);
    [
        front,
        (corner[FL] - corner[FR]) / car.p.track_f,
        (rear - front) / car.p.wheelbase,
    ]
}

/// The four corner values of `x` from index `at` on (heights or rates).
fn corners(x: &State, at: usize) -> [f64; 4] {
    std::array::from_fn(|i| x[at + i])
}

/// [rad] roll and pitch of the body at state `st` (see the module doc).
fn attitude(car: &Vehicle, st: &State) -> (f64, f64) {
    let [_, phi, theta] = heave_roll_pitch(car, corners(st, ZS));
    (phi, theta)
}

/// The chassis motion at state `st` with derivative `d` (the vehicle's own
/// equations of motion, not a difference of samples), in the order of
/// [`crate::data::CHASSIS_MOTION_HEADER`]: `f_ch` [m/s2] (acceleration of
/// O minus gravity, (0, 0, g) at rest), `w_ch` [rad/s], `dw_ch` [rad/s2],
/// chassis axes.
pub fn chassis_motion(car: &Vehicle, st: &State, d: &State) -> [f64; 9] {
    let (phi, theta) = attitude(car, st);
    let [_, p, q] = heave_roll_pitch(car, corners(st, WS));
    let [heave_acc, dp, dq] = heave_roll_pitch(car, corners(d, WS));
    let (r, dr) = (st[R], d[R]);
    let (w, dw) = body_rates(phi, theta, [p, q, r], [dp, dq, dr]);

    // O's acceleration in yaw-frame axes: the CG's, carried a ahead of it
    // in the turning frame, plus heave. O is the pivot, so the attitude
    // only turns it into body axes.
    let a = car.p.a();
    let a_origin = Vector3::new(
        d[U] - st[V] * r - r * r * a,
        d[V] + st[U] * r + dr * a,
        heave_acc,
    );
    let to_body = Rotation3::from_euler_angles(phi, theta, 0.0).inverse();
    let f = to_body * (a_origin + Vector3::new(0.0, 0.0, G));
    [f.x, f.y, f.z, w.x, w.y, w.z, dw.x, dw.y, dw.z]
}

#[cfg(test)]
mod tests {
    use super::super::road::Road;
    use super::super::vehicle::{pose, Inputs, VehicleParams};
    use super::*;
    use crate::generalization::driver::smoothstep;
    use crate::maneuvers::chassis::worst_rate_error;

    /// Body to inertial axes, the attitude the chassis motion assumes.
    fn rotation(car: &Vehicle, st: &State) -> Rotation3<f64> {
        let (phi, theta) = attitude(car, st);
        Rotation3::from_euler_angles(phi, theta, pose(st).2)
    }

    /// [m] inertial position of O from the pose alone (no rates): the yaw
    /// frame at the CG's ground point, O the distance a ahead at height z_O.
    fn origin_position(car: &Vehicle, st: &State) -> Vector3<f64> {
        let (x, y, psi) = pose(st);
        let [z_o, _, _] = heave_roll_pitch(car, corners(st, ZS));
        let yaw = Rotation3::from_euler_angles(0.0, 0.0, psi);
        Vector3::new(x, y, 0.0) + yaw * Vector3::new(car.p.a(), 0.0, z_o)
    }

    #[test]
    fn the_body_plane_holds_the_front_corners_and_the_rear_axle_mean() {
        let car = Vehicle {
            p: VehicleParams::default(),
        };
        let p = car.p;
        let mut st = [0.0; super::super::vehicle::N_STATES];
        let z = [-0.012, 0.004, 0.009, -0.002];
        st[ZS..ZS + 4].copy_from_slice(&z);
        let r = rotation(&car, &st);
        let [z_o, _, _] = heave_roll_pitch(&car, z);
        let height = |x: f64, y: f64| z_o + (r * Vector3::new(x, y, 0.0)).z;
        let (l, tf, tr) = (p.wheelbase, p.track_f / 2.0, p.track_r / 2.0);
        // Third-order remainder: 0.63 * 0.0127 * (0.0127^2 / 6 + 0.0048^2 / 2)
        // = 3e-7 m.
        assert!((height(0.0, tf) - z[FL]).abs() < 4e-7);
        assert!((height(0.0, -tf) - z[FR]).abs() < 4e-7);
        let rear = 0.5 * (height(-l, tr) + height(-l, -tr));
        assert!((rear - 0.5 * (z[RL] + z[RR])).abs() < 4e-7);
        // The warp is left at the rear: the plane rolls there by the front
        // pair's roll, not the rear pair's.
        let rear_roll = (height(-l, tr) - height(-l, -tr)) / p.track_r;
        assert!((rear_roll - (z[FL] - z[FR]) / p.track_f).abs() < 1e-6);
    }

    #[test]
    fn chassis_motion_is_one_rigid_body_motion_of_the_integrated_pose() {
        // Braking (0.15 s rise) in a 1 Hz sinusoidal steer from 72 km/h:
        // roll, pitch, yaw and heave all move. Samples every 1 ms, two RK4
        // steps each, as the event loop takes them.
        let car = Vehicle {
            p: VehicleParams::default(),
        };
        let road = Road::new(100.0, None, 0, &[], &[]);
        let h = 1e-3;
        let mut st = car.initial_state(20.0);
        let (mut pos, mut att, mut motion) = (Vec::new(), Vec::new(), Vec::new());
        // The motion at the end of each sample under that sample's inputs:
        // the left limit at the next sample, where the held inputs change.
        let mut motion_end = Vec::new();
        for k in 0..1500 {
            let t = k as f64 * h;
            let inputs = Inputs {
                s_rack: 0.006 * (2.0 * std::f64::consts::PI * t).sin(),
                f_long: -0.4 * G * car.p.m * smoothstep((t - 0.3) / 0.15),
            };
            let d = car.derivatives(&st, &inputs, &road).0;
            pos.push(origin_position(&car, &st));
            att.push(rotation(&car, &st));
            motion.push(chassis_motion(&car, &st, &d));
            for _ in 0..2 {
                car.rk4(&mut st, &inputs, &road, 0.5 * h);
            }
            let d = car.derivatives(&st, &inputs, &road).0;
            motion_end.push(chassis_motion(&car, &st, &d));
        }
        let vec3 = |m: &[f64; 9], i: usize| Vector3::new(m[i], m[i + 1], m[i + 2]);
        let peak = |i: usize| motion.iter().map(|m| m[i].abs()).fold(0.0, f64::max);
        // Sanity: the manoeuvre does move the body in every rotation.
        assert!(peak(3) > 0.01 && peak(4) > 0.01 && peak(5) > 0.1);

        // w is the body rate of the attitude, dR/dt = R [w]x: central
        // differences over +-n samples agree to their truncation, which
        // grows by 4 from n = 1 to 2 (an error in the rate map would not
        // shrink with h).
        let worst_w = |n: usize| worst_rate_error(&att, &motion, h, n);
        let (e1, e2) = (worst_w(1), worst_w(2));
        assert!(
            e1 < 3e-5 && (3.5..4.5).contains(&(e2 / e1)),
            "w vs attitude rate: {e1:e}, {e2:e} rad/s"
        );

        // The specific force with gravity re-added, integrated over 0.2 s
        // windows (trapezoid in each sample, from its start to its end
        // under its inputs), gives the change of O's velocity (central
        // differences of its position): to 1e-4 of that change (1.7 .. 3
        // m/s). What is left is the two rules' truncation, largest in the
        // first window, where the steering sets off at full rate (7.7e-5;
        // 1.9e-5 with samples of 0.5 ms).
        let g = Vector3::new(0.0, 0.0, -G);
        let a_inertial = |m: &[f64; 9], k: usize| att[k] * vec3(m, 0) + g;
        let vel = |k: usize| (pos[k + 1] - pos[k - 1]) / (2.0 * h);
        let window = 200;
        let mut worst: f64 = 0.0;
        for k0 in (1..motion.len() - window - 1).step_by(100) {
            let k1 = k0 + window;
            let integral: Vector3<f64> = (k0..k1)
                .map(|k| 0.5 * h * (a_inertial(&motion[k], k) + a_inertial(&motion_end[k], k + 1)))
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
