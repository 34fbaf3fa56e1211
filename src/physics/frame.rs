//! The moving chassis frame a corner is mounted on (PHYSICS.md "Frames and
//! signs"): its motion as a vehicle model or an IMU at the chassis origin
//! gives it, and the transport of the bodies' motions relative to the
//! chassis into the absolute ones the equations of motion need.
//!
//! Gravity enters through the specific force alone: the bodies feel
//! `a_abs - g`, and `a_O - g = f`, so a point at `r` moving with `v`, `a`
//! relative to the chassis has the specific acceleration
//! `f + dw x r + w x (w x r) + 2 w x v + a` (transport, Euler, centripetal,
//! Coriolis and relative terms). On a chassis at rest `f = -g`, and every
//! transport term is an exact zero, so a model on a resting chassis gives
//! the bits of the chassis-fixed one.

use nalgebra::{Matrix3, Vector3};

type V3 = Vector3<f64>;
type M3 = Matrix3<f64>;

/// The chassis frame's motion, chassis axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisMotion {
    /// [m/s2] specific force of the chassis origin: its acceleration minus
    /// gravity. (0, 0, +g) at rest.
    pub f: V3,
    /// [rad/s] angular velocity of the chassis.
    pub w: V3,
    /// [rad/s2] angular acceleration of the chassis.
    pub dw: V3,
}

impl ChassisMotion {
    /// A chassis at rest under `gravity` (the vector, (0, 0, -g)).
    pub fn at_rest(gravity: V3) -> Self {
        ChassisMotion {
            f: -gravity,
            w: V3::zeros(),
            dw: V3::zeros(),
        }
    }

    /// From the nine FMU inputs `f_ch`, `w_ch`, `dw_ch` in that order.
    pub fn from_array(u: &[f64; 9]) -> Self {
        ChassisMotion {
            f: V3::new(u[0], u[1], u[2]),
            w: V3::new(u[3], u[4], u[5]),
            dw: V3::new(u[6], u[7], u[8]),
        }
    }

    /// [m/s2] the acceleration gravity would need to give a point at `r`
    /// moving with `v` relative to the chassis the transport terms:
    /// `dw x r + w x (w x r) + 2 w x v`. Exactly zero at rest.
    pub fn transport(&self, r: &V3, v: &V3) -> V3 {
        self.dw.cross(r) + self.w.cross(&self.w.cross(r)) + (self.w * 2.0).cross(v)
    }

    /// [m/s2] specific acceleration `a_abs - g` of a point at `r` with
    /// relative velocity `v` and acceleration `a`.
    pub fn specific(&self, r: &V3, v: &V3, a: &V3) -> V3 {
        a + self.f + self.transport(r, v)
    }

    /// [rad/s] absolute angular velocity of a body turning with `w_rel`
    /// relative to the chassis.
    pub fn angular_velocity(&self, w_rel: &V3) -> V3 {
        self.w + w_rel
    }

    /// [rad/s2] absolute angular acceleration of a body with relative
    /// angular velocity `w_rel` and acceleration `dw_rel` (both chassis
    /// axes, `dw_rel` the derivative seen in the chassis).
    pub fn angular_acceleration(&self, w_rel: &V3, dw_rel: &V3) -> V3 {
        dw_rel + self.dw + self.w.cross(w_rel)
    }

    /// [N m] the part of a rigid body's `I alpha + Omega x I Omega` (about
    /// its CoM, inertia `i` in chassis axes) that the chassis motion adds
    /// to the one of its relative motion (`w_rel`): exactly zero at rest.
    pub fn euler_moment(&self, i: &M3, w_rel: &V3) -> V3 {
        let big = self.angular_velocity(w_rel);
        i * (self.dw + self.w.cross(w_rel)) + big.cross(&(i * big)) - w_rel.cross(&(i * w_rel))
    }

    /// [1/s2] the transport part of a slender rod's `e x e_ddot`
    /// (`rod` the vector along it, `rod_rate` its relative rate): the rod's
    /// angular momentum about its CoM is `I_t e x e_dot` (no spin inertia),
    /// so its rate is `I_t e x e_ddot` with the absolute `e_ddot`.
    pub fn rod_moment_rate(&self, rod: &V3, rod_rate: &V3) -> V3 {
        rod.cross(&self.transport(rod, rod_rate)) / rod.norm_squared()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The transport formulas against an independent one: absolute
    /// positions of a point and of a body frame on a chassis that moves
    /// with constant angular acceleration, differentiated numerically.
    #[test]
    fn transport_terms_equal_the_second_difference_of_absolute_positions() {
        let w0 = V3::new(0.3, -0.5, 0.8);
        let dw = V3::new(-1.2, 0.7, 0.4);
        let a_o = V3::new(2.0, -3.0, 1.5);
        let g = V3::new(0.0, 0.0, -9.81);
        // The chassis attitude R(t) from w(t) = w0 + dw t in chassis axes:
        // R_dot = R [w]x, integrated finely with the exponential map.
        let attitude = |t: f64| {
            let n = 4000;
            let h = t / n as f64;
            let mut r = M3::identity();
            for k in 0..n {
                let w = w0 + dw * ((k as f64 + 0.5) * h);
                let angle = w.norm() * h;
                let axis = w / w.norm();
                r *= nalgebra::Rotation3::from_axis_angle(
                    &nalgebra::Unit::new_normalize(axis),
                    angle,
                )
                .into_inner();
            }
            r
        };
        // A point moving in the chassis, and a body turning in it.
        let rel = |t: f64| V3::new(0.1 + 0.2 * t, 0.6 - 0.1 * t * t, 0.2 + 0.05 * t);
        let body = |t: f64| {
            nalgebra::Rotation3::from_axis_angle(&V3::x_axis(), 0.4 * t + 0.3 * t * t).into_inner()
        };
        let origin = |t: f64| a_o * (0.5 * t * t);
        let at = |t: f64| origin(t) + attitude(t) * rel(t);
        let (t, h) = (0.2, 1e-3);
        let a_abs = (at(t + h) - at(t) * 2.0 + at(t - h)) / (h * h);
        let r_t = attitude(t);
        let motion = ChassisMotion {
            f: r_t.transpose() * (a_o - g),
            w: w0 + dw * t,
            dw,
        };
        let v = (rel(t + h) - rel(t - h)) / (2.0 * h);
        let a = (rel(t + h) - rel(t) * 2.0 + rel(t - h)) / (h * h);
        let ours = r_t * motion.specific(&rel(t), &v, &a) + g;
        assert!(
            (ours - a_abs).norm() < 1e-4,
            "point: {ours} vs {a_abs} (second difference)"
        );
        // Angular velocity and acceleration of the body, absolute, from
        // the rotation matrices: Omega = vee(R_abs^T R_abs_dot) in body
        // axes, brought to chassis axes.
        let abs = |t: f64| attitude(t) * body(t);
        let omega_at = |t: f64| {
            let d = (abs(t + h) - abs(t - h)) / (2.0 * h);
            let s = abs(t).transpose() * d;
            abs(t) * V3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
        };
        let w_rel_at = |t: f64| {
            let d = (body(t + h) - body(t - h)) / (2.0 * h);
            let s = body(t).transpose() * d;
            body(t) * V3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
        };
        let w_rel = w_rel_at(t);
        let ours = r_t * motion.angular_velocity(&w_rel);
        assert!(
            (ours - omega_at(t)).norm() < 1e-5,
            "{ours} vs {}",
            omega_at(t)
        );
        let h2 = 1e-2;
        let alpha_abs = (omega_at(t + h2) - omega_at(t - h2)) / (2.0 * h2);
        let dw_rel = (w_rel_at(t + h2) - w_rel_at(t - h2)) / (2.0 * h2);
        let ours = r_t * motion.angular_acceleration(&w_rel, &dw_rel);
        assert!((ours - alpha_abs).norm() < 1e-3, "{ours} vs {alpha_abs}");
    }

    #[test]
    fn at_rest_every_transport_term_is_an_exact_zero() {
        let m = ChassisMotion::at_rest(V3::new(0.0, 0.0, -9.81));
        let (r, v, a) = (
            V3::new(0.1, 0.5, 0.2),
            V3::new(-0.3, 0.2, 1.1),
            V3::new(3.0, -1.0, 8.0),
        );
        assert_eq!(m.transport(&r, &v), V3::zeros());
        assert_eq!(m.specific(&r, &v, &a), a + V3::new(0.0, 0.0, 9.81));
        let i = M3::new(0.1, 3e-4, 5e-4, 3e-4, 0.16, -7e-4, 5e-4, -7e-4, 0.11);
        assert_eq!(m.euler_moment(&i, &v), V3::zeros());
        assert_eq!(m.rod_moment_rate(&r, &v), V3::zeros());
    }
}
