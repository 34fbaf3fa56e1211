//! Closed-loop kinematics of the double wishbone in one minimal coordinate.
//!
//! `phi` is the rotation of the lower control arm (LCA) about its pivot axis
//! (positive = bump, on either side of the car); the rack travel `s` is a
//! known (rheonomic) input. Everything else follows in closed form:
//!
//! 1. LBJ and the strut mount rotate with the LCA about its axis.
//! 2. The UCA angle `psi` solves |UBJ(psi) - LBJ| = const, a `P cos + Q sin
//!    = K` equation solved by `atan2`/`acos` on the branch that passes through
//!    the design position, then polished by one Newton step.
//! 3. The tie-rod outer point is the intersection of three spheres (about
//!    LBJ, UBJ and the rack end moved by `s` along y), on the design side,
//!    polished by one Newton step.
//! 4. The carrier frame follows from (LBJ, UBJ, tie-rod outer point).
//!
//! Velocities and accelerations come from differentiating the same
//! constraints once and twice (implicit differentiation): each is a small
//! linear solve, exact to rounding. The velocity pass with (phi_dot, s_dot)
//! = (1, 0) gives the partial velocities of Kane's equations; the
//! acceleration pass with phi_ddot = 0 gives the velocity-product terms.

use nalgebra::{Matrix3, Vector3};

use super::error::PhysicsError;
use super::params::Hardpoints;

type V3 = Vector3<f64>;
type M3 = Matrix3<f64>;

/// Relative size below which a constraint Jacobian counts as singular.
const SINGULAR: f64 = 1e-6;

/// Design centres of mass the kinematics carries along [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coms {
    pub carrier: V3,
    pub uca: V3,
    pub lca: V3,
    pub tie_rod: V3,
}

/// Everything about the linkage that does not change with the motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// +1 for a left corner (wheel centre at +y), -1 for a right one.
    pub side: f64,
    /// LCA rear pivot (the axis' origin) and front pivot.
    lca_origin: V3,
    lca_front: V3,
    /// Unit LCA axis; positive rotation about it lifts the ball joint.
    lca_axis: V3,
    /// UCA rear pivot (the axis' origin) and front pivot.
    uca_origin: V3,
    uca_front: V3,
    uca_axis: V3,
    lbj0: V3,
    ubj0: V3,
    tr_in0: V3,
    tr_out0: V3,
    wc0: V3,
    strut_lca0: V3,
    strut_chassis: V3,
    coms0: Coms,
    /// Centre, radius vectors a and b (b = axis x a) of the UBJ circle.
    ubj_circle: (V3, V3, V3),
    /// [m] |UBJ - LBJ|.
    d_ul: f64,
    /// Which `acos` branch of the UCA closure passes through design.
    uca_branch: f64,
    /// [m] radii of the tie-rod-outer spheres about LBJ, UBJ, rack end.
    r_tie: [f64; 3],
    /// Which side of the (LBJ, UBJ, rack end) plane the tie-rod point lies.
    tie_branch: f64,
    /// Carrier frame (columns) built from the three joints at design.
    carrier_frame0: M3,
    /// Tie-rod CoM as a fraction of the way from the rack end to the outer
    /// point (projection of the Table B CoM on the rod axis).
    tie_com_fraction: f64,
}

/// The chassis-side joints that do not move [m], chassis frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisJoints {
    pub uca_front: V3,
    pub uca_rear: V3,
    pub lca_front: V3,
    pub lca_rear: V3,
    /// The strut's chassis (top) mount.
    pub strut_top: V3,
}

/// Positions and orientations at one (phi, s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// [rad] LCA rotation from design.
    pub phi: f64,
    /// [m] rack travel.
    pub s: f64,
    /// [rad] UCA rotation from design.
    pub psi: f64,
    pub lbj: V3,
    pub ubj: V3,
    pub tr_in: V3,
    pub tr_out: V3,
    pub strut_lca: V3,
    pub wheel_centre: V3,
    pub com_lca: V3,
    pub com_uca: V3,
    pub com_carrier: V3,
    pub com_tie_rod: V3,
    /// Rotations from design of the LCA, UCA and carrier (frame C -> chassis).
    pub rot_lca: M3,
    pub rot_uca: M3,
    pub rot_carrier: M3,
    /// [m] strut length (chassis mount to LCA mount).
    pub strut_length: f64,
    /// Unit vector from the strut chassis mount to its LCA mount.
    pub strut_dir: V3,
    /// Inverse of the tie-rod constraint Jacobian (rows T - LBJ, T - UBJ,
    /// T - rack end), shared by the velocity and acceleration solves.
    tie_inverse: M3,
}

/// First or second time derivatives of the pose: linear [m/s, m/s2] and
/// angular [rad/s, rad/s2] of every point and body the equations use.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    pub psi: f64,
    pub lbj: V3,
    pub ubj: V3,
    pub tr_in: V3,
    pub tr_out: V3,
    pub strut_lca: V3,
    pub wheel_centre: V3,
    pub com_lca: V3,
    pub com_uca: V3,
    pub com_carrier: V3,
    pub com_tie_rod: V3,
    pub w_lca: V3,
    pub w_uca: V3,
    pub w_carrier: V3,
    pub w_tie_rod: V3,
}

impl Motion {
    /// `self + c * other`, field by field: accelerations are affine in
    /// `phi_ddot`, so full = convective + partial * phi_ddot.
    pub fn plus_scaled(&self, other: &Motion, c: f64) -> Motion {
        Motion {
            psi: self.psi + c * other.psi,
            lbj: self.lbj + other.lbj * c,
            ubj: self.ubj + other.ubj * c,
            tr_in: self.tr_in + other.tr_in * c,
            tr_out: self.tr_out + other.tr_out * c,
            strut_lca: self.strut_lca + other.strut_lca * c,
            wheel_centre: self.wheel_centre + other.wheel_centre * c,
            com_lca: self.com_lca + other.com_lca * c,
            com_uca: self.com_uca + other.com_uca * c,
            com_carrier: self.com_carrier + other.com_carrier * c,
            com_tie_rod: self.com_tie_rod + other.com_tie_rod * c,
            w_lca: self.w_lca + other.w_lca * c,
            w_uca: self.w_uca + other.w_uca * c,
            w_carrier: self.w_carrier + other.w_carrier * c,
            w_tie_rod: self.w_tie_rod + other.w_tie_rod * c,
        }
    }
}

/// Rotation by `angle` about the unit `axis` (Rodrigues).
fn rotation(axis: &V3, angle: f64) -> M3 {
    let k = axis.cross_matrix();
    let (s, c) = angle.sin_cos();
    M3::identity() + k * s + k * k * (1.0 - c)
}

/// Orthonormal frame (columns) fixed to a body through three of its points.
fn frame(l: &V3, u: &V3, t: &V3) -> M3 {
    let e1 = (u - l).normalize();
    let e2 = e1.cross(&(t - l)).normalize();
    let e3 = e1.cross(&e2);
    M3::from_columns(&[e1, e2, e3])
}

fn wrap(angle: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let a = angle.rem_euclid(two_pi);
    if a > std::f64::consts::PI {
        a - two_pi
    } else {
        a
    }
}

/// Angular velocity (or, with `b` = relative accelerations minus the
/// centripetal part, angular acceleration) of a rigid body from the relative
/// motions `b1`, `b2` of two points at `r1`, `r2` from a third:
/// `b_j = w x r_j`. The part of `w` normal to `r1` follows from `b1`, the
/// part along `r1` from `b2`.
fn rigid_rate(r1: &V3, b1: &V3, r2: &V3, b2: &V3) -> V3 {
    let w_perp = r1.cross(b1) / r1.norm_squared();
    let e1 = r1.normalize();
    let n = e1.cross(r2);
    let along = (b2 - w_perp.cross(r2)).dot(&n) / n.norm_squared();
    w_perp + e1 * along
}

impl Geometry {
    /// Derive the constants from design hardpoints; an error names the
    /// hardpoint field whose position makes the loop degenerate.
    pub fn new(h: &Hardpoints, coms: &Coms) -> Result<Self, (&'static str, String)> {
        let p = |a: [f64; 3]| V3::from(a);
        let (uf, ur, ubj0) = (p(h.uca_front_pivot), p(h.uca_rear_pivot), p(h.ubj));
        let (lf, lr, lbj0) = (p(h.lca_front_pivot), p(h.lca_rear_pivot), p(h.lbj));
        let (tr_in0, tr_out0, wc0) = (p(h.tie_rod_inner), p(h.tie_rod_outer), p(h.wheel_centre));
        let (strut_lca0, strut_chassis) = (p(h.strut_lca_mount), p(h.strut_chassis_mount));
        let all = [
            uf,
            ur,
            ubj0,
            lf,
            lr,
            lbj0,
            tr_in0,
            tr_out0,
            wc0,
            strut_lca0,
            strut_chassis,
        ];
        if all.iter().any(|v| !v.iter().all(|c| c.is_finite())) {
            return Err(("hardpoints", "non-finite coordinate".into()));
        }
        if wc0.y == 0.0 {
            return Err((
                "hardpoints.wheel_centre",
                "y = 0: cannot tell a left corner (y > 0) from a right one".into(),
            ));
        }
        let side = wc0.y.signum();
        let axis = |front: V3, rear: V3, field| {
            let d = front - rear;
            if d.norm() < 1e-6 {
                Err((
                    field,
                    "front and rear pivots coincide: no pivot axis".to_string(),
                ))
            } else {
                Ok(d.normalize() * side)
            }
        };
        let lca_axis = axis(lf, lr, "hardpoints.lca_front_pivot")?;
        let uca_axis = axis(uf, ur, "hardpoints.uca_front_pivot")?;
        let off_axis = |pt: V3, origin: V3, ax: V3| (pt - origin).cross(&ax).norm();
        if off_axis(lbj0, lr, lca_axis) < 1e-6 {
            return Err(("hardpoints.lbj", "lies on the LCA pivot axis".into()));
        }
        if off_axis(ubj0, ur, uca_axis) < 1e-6 {
            return Err(("hardpoints.ubj", "lies on the UCA pivot axis".into()));
        }
        if off_axis(strut_lca0, lr, lca_axis) < 1e-6 {
            return Err((
                "hardpoints.strut_lca_mount",
                "lies on the LCA pivot axis: the strut could not act".into(),
            ));
        }
        if (strut_lca0 - strut_chassis).norm() < 1e-6 {
            return Err((
                "hardpoints.strut_chassis_mount",
                "strut has zero length".into(),
            ));
        }
        let d_ul = (ubj0 - lbj0).norm();
        if d_ul < 1e-6 {
            return Err(("hardpoints.ubj", "coincides with the LBJ".into()));
        }
        let t_rel = tr_out0 - lbj0;
        if (ubj0 - lbj0).normalize().cross(&t_rel).norm() < SINGULAR * t_rel.norm().max(1e-12) {
            return Err((
                "hardpoints.tie_rod_outer",
                "on the line LBJ-UBJ: the carrier orientation is undefined".into(),
            ));
        }
        let tie = tr_out0 - tr_in0;
        if tie.norm() < 1e-6 {
            return Err((
                "hardpoints.tie_rod_outer",
                "coincides with the tie-rod inner point".into(),
            ));
        }
        let u = ubj0 - ur;
        let u_par = uca_axis * u.dot(&uca_axis);
        let a = u - u_par;
        let b = uca_axis.cross(&a);
        let mut g = Geometry {
            side,
            lca_origin: lr,
            lca_front: lf,
            lca_axis,
            uca_origin: ur,
            uca_front: uf,
            uca_axis,
            lbj0,
            ubj0,
            tr_in0,
            tr_out0,
            wc0,
            strut_lca0,
            strut_chassis,
            coms0: *coms,
            ubj_circle: (ur + u_par, a, b),
            d_ul,
            uca_branch: 1.0,
            r_tie: [(tr_out0 - lbj0).norm(), (tr_out0 - ubj0).norm(), tie.norm()],
            tie_branch: 1.0,
            carrier_frame0: frame(&lbj0, &ubj0, &tr_out0),
            tie_com_fraction: (coms.tie_rod - tr_in0).dot(&tie) / tie.norm_squared(),
        };
        // Pick the UCA branch through design, and refuse a dead point there.
        let (pc, qc, kc) = g.uca_coefficients(&lbj0);
        // Not `f64::hypot`: it links `hypot@GLIBC_2.35`, and the FMU must load on
        // older hosts (glibc 2.34, RHEL 9). The magnitudes here cannot overflow.
        let r = (pc * pc + qc * qc).sqrt();
        if (kc / r).abs() > 1.0 - SINGULAR {
            return Err((
                "hardpoints.ubj",
                "the UCA-upright loop is at a dead point at design (cannot close nearby)".into(),
            ));
        }
        let base = qc.atan2(pc);
        let half = (kc / r).acos();
        g.uca_branch = if wrap(base + half).abs() <= wrap(base - half).abs() {
            1.0
        } else {
            -1.0
        };
        // Pick the tie-rod side of the plane through LBJ, UBJ, rack end.
        let ex = (ubj0 - lbj0).normalize();
        let t = tr_in0 - lbj0;
        let ey_raw = t - ex * ex.dot(&t);
        if ey_raw.norm() < 1e-6 {
            return Err((
                "hardpoints.tie_rod_inner",
                "on the line LBJ-UBJ: the tie-rod point is undefined".into(),
            ));
        }
        let ez = ex.cross(&ey_raw.normalize());
        let height = (tr_out0 - lbj0).dot(&ez);
        if height.abs() < SINGULAR * g.r_tie[0] {
            return Err((
                "hardpoints.tie_rod_outer",
                "in the plane of LBJ, UBJ and the rack end: the steering loop is singular at design".into(),
            ));
        }
        g.tie_branch = height.signum();
        let pose = g
            .pose(0.0, 0.0)
            .map_err(|e| ("hardpoints", format!("loop does not close at design: {e}")))?;
        let miss = (pose.ubj - ubj0).norm() + (pose.tr_out - tr_out0).norm();
        if miss > 1e-9 {
            return Err((
                "hardpoints",
                format!("loop does not close at design (misses by {miss:.3e} m)"),
            ));
        }
        Ok(g)
    }

    /// [m] strut length at design.
    pub fn design_strut_length(&self) -> f64 {
        (self.strut_lca0 - self.strut_chassis).norm()
    }

    /// Wheel centre at design [m].
    pub fn design_wheel_centre(&self) -> V3 {
        self.wc0
    }

    /// Unit tie-rod axis at design (rack end to outer point).
    pub fn tie_rod_axis_design(&self) -> V3 {
        (self.tr_out0 - self.tr_in0).normalize()
    }

    /// LCA and UCA rear pivots (points on the axes) and unit axes.
    pub fn lca_pivot(&self) -> (V3, V3) {
        (self.lca_origin, self.lca_axis)
    }
    pub fn uca_pivot(&self) -> (V3, V3) {
        (self.uca_origin, self.uca_axis)
    }

    /// The joints fixed in the chassis: where the corner's reactions act
    /// on the body (the tie rod's inner joint moves with the rack and is
    /// in the pose).
    pub fn chassis_joints(&self) -> ChassisJoints {
        ChassisJoints {
            uca_front: self.uca_front,
            uca_rear: self.uca_origin,
            lca_front: self.lca_front,
            lca_rear: self.lca_origin,
            strut_top: self.strut_chassis,
        }
    }

    /// `P cos(psi) + Q sin(psi) = K` for a given LBJ.
    fn uca_coefficients(&self, lbj: &V3) -> (f64, f64, f64) {
        let (c, a, b) = &self.ubj_circle;
        let p = c - lbj;
        (
            2.0 * p.dot(a),
            2.0 * p.dot(b),
            self.d_ul * self.d_ul - p.norm_squared() - a.norm_squared(),
        )
    }

    /// Solve the loop at LCA angle `phi` [rad] and rack travel `s` [m].
    pub fn pose(&self, phi: f64, s: f64) -> Result<Pose, PhysicsError> {
        let fail = |reason: &str| PhysicsError::LoopClosure {
            phi,
            s,
            reason: reason.to_string(),
        };
        let rot_lca = rotation(&self.lca_axis, phi);
        let about_lca = |x: &V3| self.lca_origin + rot_lca * (x - self.lca_origin);
        let lbj = about_lca(&self.lbj0);

        let (pc, qc, kc) = self.uca_coefficients(&lbj);
        // Not `f64::hypot`: it links `hypot@GLIBC_2.35`, and the FMU must load on
        // older hosts (glibc 2.34, RHEL 9). The magnitudes here cannot overflow.
        let r = (pc * pc + qc * qc).sqrt();
        if kc.abs() >= r {
            return Err(fail(
                "the upper control arm cannot reach the lower ball joint",
            ));
        }
        let mut psi = wrap(qc.atan2(pc) + self.uca_branch * (kc / r).acos());
        let slope = -pc * psi.sin() + qc * psi.cos();
        if slope.abs() < SINGULAR * r {
            return Err(fail("the UCA-upright loop is at a dead point"));
        }
        psi -= (pc * psi.cos() + qc * psi.sin() - kc) / slope;
        let rot_uca = rotation(&self.uca_axis, psi);
        let about_uca = |x: &V3| self.uca_origin + rot_uca * (x - self.uca_origin);
        let ubj = about_uca(&self.ubj0);

        let tr_in = self.tr_in0 + V3::y() * s;
        let tr_out = self.trilaterate(&lbj, &ubj, &tr_in).ok_or_else(|| {
            fail("the tie rod cannot reach the steering arm (or the steering loop is singular)")
        })?;

        let tie_inverse = M3::from_rows(&[
            (tr_out - lbj).transpose(),
            (tr_out - ubj).transpose(),
            (tr_out - tr_in).transpose(),
        ])
        .try_inverse()
        .ok_or_else(|| fail("the steering loop is singular"))?;
        let rot_carrier = frame(&lbj, &ubj, &tr_out) * self.carrier_frame0.transpose();
        let on_carrier = |x: &V3| lbj + rot_carrier * (x - self.lbj0);
        let strut_lca = about_lca(&self.strut_lca0);
        let strut = strut_lca - self.strut_chassis;
        let strut_length = strut.norm();
        Ok(Pose {
            phi,
            s,
            psi,
            lbj,
            ubj,
            tr_in,
            tr_out,
            strut_lca,
            wheel_centre: on_carrier(&self.wc0),
            com_lca: about_lca(&self.coms0.lca),
            com_uca: about_uca(&self.coms0.uca),
            com_carrier: on_carrier(&self.coms0.carrier),
            com_tie_rod: tr_in + (tr_out - tr_in) * self.tie_com_fraction,
            rot_lca,
            rot_uca,
            rot_carrier,
            strut_length,
            strut_dir: strut / strut_length,
            tie_inverse,
        })
    }

    /// Intersection of the spheres about LBJ, UBJ and the rack end on the
    /// design side, polished by one Newton step; `None` if they do not meet
    /// or meet tangentially.
    fn trilaterate(&self, p1: &V3, p2: &V3, p3: &V3) -> Option<V3> {
        let [r1, r2, r3] = self.r_tie;
        let d12 = (p2 - p1).norm();
        let ex = (p2 - p1) / d12;
        let t = p3 - p1;
        let i = ex.dot(&t);
        let ey_raw = t - ex * i;
        let j = ey_raw.norm();
        if j < SINGULAR * r1 {
            return None;
        }
        let ey = ey_raw / j;
        let ez = ex.cross(&ey);
        let x = (r1 * r1 - r2 * r2 + d12 * d12) / (2.0 * d12);
        let y = (r1 * r1 - r3 * r3 + i * i + j * j) / (2.0 * j) - i * x / j;
        let z2 = r1 * r1 - x * x - y * y;
        if z2 < (SINGULAR * r1).powi(2) {
            return None;
        }
        let mut q = p1 + ex * x + ey * y + ez * (self.tie_branch * z2.sqrt());
        let rows = [q - p1, q - p2, q - p3];
        let jac = M3::from_rows(&[
            rows[0].transpose(),
            rows[1].transpose(),
            rows[2].transpose(),
        ]);
        let res = V3::new(
            0.5 * (rows[0].norm_squared() - r1 * r1),
            0.5 * (rows[1].norm_squared() - r2 * r2),
            0.5 * (rows[2].norm_squared() - r3 * r3),
        );
        q -= jac.lu().solve(&res)?;
        Some(q)
    }

    /// Velocities at `pose` for generalized speeds `phi_dot` [rad/s] and
    /// `s_dot` [m/s]. Linear in both: (1, 0) gives the partial velocities.
    pub fn velocities(&self, pose: &Pose, phi_dot: f64, s_dot: f64) -> Motion {
        let w_lca = self.lca_axis * phi_dot;
        let lca_v = |x: &V3| w_lca.cross(&(x - self.lca_origin));
        let lbj = lca_v(&pose.lbj);

        // d/dt |UBJ - LBJ|^2 = 0 with UBJ moving on its circle.
        let d = pose.ubj - pose.lbj;
        let tangent = self.uca_axis.cross(&(pose.ubj - self.uca_origin));
        let psi = d.dot(&lbj) / d.dot(&tangent);
        let w_uca = self.uca_axis * psi;
        let ubj = tangent * psi;

        let tr_in = V3::y() * s_dot;
        let tr_out = self.tie_solve(
            pose,
            [
                lbj.dot(&(pose.tr_out - pose.lbj)),
                ubj.dot(&(pose.tr_out - pose.ubj)),
                tr_in.dot(&(pose.tr_out - pose.tr_in)),
            ],
        );

        let r1 = pose.ubj - pose.lbj;
        let r2 = pose.tr_out - pose.lbj;
        let w_carrier = rigid_rate(&r1, &(ubj - lbj), &r2, &(tr_out - lbj));
        let carrier_v = |x: &V3| lbj + w_carrier.cross(&(x - pose.lbj));

        let rod = pose.tr_out - pose.tr_in;
        let rod_rate = tr_out - tr_in;
        Motion {
            psi,
            lbj,
            ubj,
            tr_in,
            tr_out,
            strut_lca: lca_v(&pose.strut_lca),
            wheel_centre: carrier_v(&pose.wheel_centre),
            com_lca: lca_v(&pose.com_lca),
            com_uca: w_uca.cross(&(pose.com_uca - self.uca_origin)),
            com_carrier: carrier_v(&pose.com_carrier),
            com_tie_rod: tr_in + rod_rate * self.tie_com_fraction,
            w_lca,
            w_uca,
            w_carrier,
            w_tie_rod: rod.cross(&rod_rate) / rod.norm_squared(),
        }
    }

    /// Accelerations at `pose` with velocities `vel` (from
    /// [`Geometry::velocities`] with the same speeds) for `phi_ddot`
    /// [rad/s2] and `s_ddot` [m/s2]. With both zero: the velocity-product
    /// (convective) accelerations.
    pub fn accelerations(&self, pose: &Pose, vel: &Motion, phi_ddot: f64, s_ddot: f64) -> Motion {
        let alpha_lca = self.lca_axis * phi_ddot;
        let lca_a = |x: &V3| {
            let r = x - self.lca_origin;
            alpha_lca.cross(&r) + vel.w_lca.cross(&vel.w_lca.cross(&r))
        };
        let lbj = lca_a(&pose.lbj);

        // Second derivative of |UBJ - LBJ|^2 = const.
        let d = pose.ubj - pose.lbj;
        let r_u = pose.ubj - self.uca_origin;
        let tangent = self.uca_axis.cross(&r_u);
        let centripetal = vel.w_uca.cross(&vel.w_uca.cross(&r_u));
        let dv = vel.ubj - vel.lbj;
        let psi = (d.dot(&lbj) - dv.norm_squared() - d.dot(&centripetal)) / d.dot(&tangent);
        let alpha_uca = self.uca_axis * psi;
        let ubj = tangent * psi + centripetal;

        let tr_in = V3::y() * s_ddot;
        let rhs = |a_p: &V3, v_p: &V3, p: &V3| {
            a_p.dot(&(pose.tr_out - p)) - (vel.tr_out - v_p).norm_squared()
        };
        let tr_out = self.tie_solve(
            pose,
            [
                rhs(&lbj, &vel.lbj, &pose.lbj),
                rhs(&ubj, &vel.ubj, &pose.ubj),
                rhs(&tr_in, &vel.tr_in, &pose.tr_in),
            ],
        );

        let w = vel.w_carrier;
        let r1 = pose.ubj - pose.lbj;
        let r2 = pose.tr_out - pose.lbj;
        let b1 = ubj - lbj - w.cross(&w.cross(&r1));
        let b2 = tr_out - lbj - w.cross(&w.cross(&r2));
        let alpha_carrier = rigid_rate(&r1, &b1, &r2, &b2);
        let carrier_a = |x: &V3| {
            let r = x - pose.lbj;
            lbj + alpha_carrier.cross(&r) + w.cross(&w.cross(&r))
        };

        let rod = pose.tr_out - pose.tr_in;
        let rod_acc = tr_out - tr_in;
        let r_cu = pose.com_uca - self.uca_origin;
        Motion {
            psi,
            lbj,
            ubj,
            tr_in,
            tr_out,
            strut_lca: lca_a(&pose.strut_lca),
            wheel_centre: carrier_a(&pose.wheel_centre),
            com_lca: lca_a(&pose.com_lca),
            com_uca: alpha_uca.cross(&r_cu) + vel.w_uca.cross(&vel.w_uca.cross(&r_cu)),
            com_carrier: carrier_a(&pose.com_carrier),
            com_tie_rod: tr_in + rod_acc * self.tie_com_fraction,
            w_lca: alpha_lca,
            w_uca: alpha_uca,
            w_carrier: alpha_carrier,
            w_tie_rod: rod.cross(&rod_acc) / rod.norm_squared(),
        }
    }

    /// Solve `(T - P_i) . x = rhs_i` for the tie-rod outer point's velocity
    /// or acceleration (rows: LBJ, UBJ, rack end).
    fn tie_solve(&self, pose: &Pose, rhs: [f64; 3]) -> V3 {
        pose.tie_inverse * V3::from(rhs)
    }

    /// Largest violation of the loop-closure constraints at `pose` [m]
    /// (the carrier is rigid by construction).
    pub fn closure_residual(&self, pose: &Pose) -> f64 {
        let [r1, r2, r3] = self.r_tie;
        [
            ((pose.ubj - pose.lbj).norm() - self.d_ul).abs(),
            ((pose.tr_out - pose.lbj).norm() - r1).abs(),
            ((pose.tr_out - pose.ubj).norm() - r2).abs(),
            ((pose.tr_out - pose.tr_in).norm() - r3).abs(),
            ((pose.lbj - self.lca_origin).norm() - (self.lbj0 - self.lca_origin).norm()).abs(),
            ((pose.ubj - self.uca_origin).norm() - (self.ubj0 - self.uca_origin).norm()).abs(),
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }

    /// Toe-in [rad]: positive when the front of the wheel points inboard.
    pub fn toe(&self, pose: &Pose) -> f64 {
        let a = self.spin_axis(pose);
        a.x.atan2(self.side * a.y)
    }

    /// Camber [rad]: negative when the top of the wheel leans inboard.
    pub fn camber(&self, pose: &Pose) -> f64 {
        -self.spin_axis(pose).z.clamp(-1.0, 1.0).asin()
    }

    /// Outboard wheel spin axis (frame C y axis, outboard) in the chassis frame.
    fn spin_axis(&self, pose: &Pose) -> V3 {
        pose.rot_carrier * V3::new(0.0, self.side, 0.0)
    }

    /// [rad] The range of LCA angles at rack travel `s` in which the loops
    /// close, from design outward (to within 1e-9 rad, at most +-4 rad).
    pub fn phi_range(&self, s: f64) -> (f64, f64) {
        let closes = |phi: f64| self.pose(phi, s).is_ok();
        (
            closing_edge(&closes, -0.02, 4.0),
            closing_edge(&closes, 0.02, 4.0),
        )
    }

    /// [m] The range of rack travel at LCA angle `phi` in which the loops
    /// close, from design outward (to within 1e-9 m, at most +-0.5 m).
    pub fn s_range(&self, phi: f64) -> (f64, f64) {
        let closes = |s: f64| self.pose(phi, s).is_ok();
        (
            closing_edge(&closes, -0.002, 0.5),
            closing_edge(&closes, 0.002, 0.5),
        )
    }

    /// The LCA angle [rad] that puts the wheel centre at height `z` [m]
    /// with rack travel `s` [m] (Newton on the exact dz/dphi).
    pub fn phi_at_wheel_height(&self, z: f64, s: f64) -> Result<f64, PhysicsError> {
        let mut phi = 0.0;
        for _ in 0..50 {
            let pose = self.pose(phi, s)?;
            let dz = self.velocities(&pose, 1.0, 0.0).wheel_centre.z;
            let step = (pose.wheel_centre.z - z) / dz;
            phi -= step.clamp(-0.1, 0.1);
            if step.abs() < 1e-15 {
                return Ok(phi);
            }
        }
        let pose = self.pose(phi, s)?;
        if (pose.wheel_centre.z - z).abs() < 1e-12 {
            Ok(phi)
        } else {
            Err(PhysicsError::LoopClosure {
                phi,
                s,
                reason: format!("no LCA angle puts the wheel centre at z = {z} m"),
            })
        }
    }
}

/// The last coordinate from 0 in the direction of `step` at which
/// `closes` holds: coarse steps to the first failure, then bisection (a few
/// dozen loop closures, so an FMU can afford it at instantiation).
fn closing_edge(closes: &dyn Fn(f64) -> bool, step: f64, limit: f64) -> f64 {
    let mut inside = 0.0;
    let mut outside = loop {
        let next = inside + step;
        if next.abs() > limit {
            return inside;
        }
        if !closes(next) {
            break next;
        }
        inside = next;
    };
    while (outside - inside).abs() > 1e-9 {
        let mid = 0.5 * (inside + outside);
        if closes(mid) {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::super::params::Suspension;
    use super::*;

    fn geometry() -> Geometry {
        Suspension::default_front_left().geometry
    }

    #[test]
    fn design_pose_reproduces_table_a() {
        let g = geometry();
        let p = g.pose(0.0, 0.0).unwrap();
        assert!((p.wheel_centre - V3::new(0.0, 0.6061, 0.1999)).norm() < 1e-12);
        assert!(p.psi.abs() < 1e-12);
        assert!((p.rot_carrier - M3::identity()).norm() < 1e-12);
        assert!(g.toe(&p).abs() < 1e-15);
        assert!(g.camber(&p).abs() < 1e-15);
    }

    #[test]
    fn loop_closes_to_machine_precision_over_the_travel() {
        let g = geometry();
        for i in -20..=20 {
            for j in -4..=4 {
                let p = g.pose(i as f64 * 0.01, j as f64 * 0.005).unwrap();
                assert!(g.closure_residual(&p) < 1e-15, "{}", g.closure_residual(&p));
            }
        }
    }

    #[test]
    fn velocities_match_finite_differences_of_positions() {
        let g = geometry();
        let (phi, s, phi_dot, s_dot) = (0.07, 0.004, 1.3, -0.2);
        let h = 1e-6;
        let p = g.pose(phi, s).unwrap();
        let plus = g.pose(phi + h * phi_dot, s + h * s_dot).unwrap();
        let minus = g.pose(phi - h * phi_dot, s - h * s_dot).unwrap();
        let v = g.velocities(&p, phi_dot, s_dot);
        let fd = |a: V3, b: V3| (a - b) / (2.0 * h);
        for (name, exact, approx) in [
            (
                "wheel centre",
                v.wheel_centre,
                fd(plus.wheel_centre, minus.wheel_centre),
            ),
            ("UBJ", v.ubj, fd(plus.ubj, minus.ubj)),
            ("tie rod outer", v.tr_out, fd(plus.tr_out, minus.tr_out)),
            (
                "carrier CoM",
                v.com_carrier,
                fd(plus.com_carrier, minus.com_carrier),
            ),
            (
                "tie-rod CoM",
                v.com_tie_rod,
                fd(plus.com_tie_rod, minus.com_tie_rod),
            ),
        ] {
            assert!(
                (exact - approx).norm() < 1e-8,
                "{name}: {exact} vs {approx}"
            );
        }
        // Carrier angular velocity: R_dot R^T = [w]x.
        let r_dot = (plus.rot_carrier - minus.rot_carrier) / (2.0 * h);
        let w = r_dot * p.rot_carrier.transpose();
        let w_fd = V3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        assert!(
            (v.w_carrier - w_fd).norm() < 1e-8,
            "{} vs {w_fd}",
            v.w_carrier
        );
    }

    #[test]
    fn accelerations_match_finite_differences_of_velocities() {
        let g = geometry();
        let (phi, s, phi_dot, s_dot, phi_ddot, s_ddot) = (-0.05, -0.006, 2.0, 0.3, -40.0, 5.0);
        let h = 1e-5;
        let at = |t: f64| {
            let pose = g
                .pose(
                    phi + phi_dot * t + 0.5 * phi_ddot * t * t,
                    s + s_dot * t + 0.5 * s_ddot * t * t,
                )
                .unwrap();
            g.velocities(&pose, phi_dot + phi_ddot * t, s_dot + s_ddot * t)
        };
        let p = g.pose(phi, s).unwrap();
        let v = g.velocities(&p, phi_dot, s_dot);
        let a = g.accelerations(&p, &v, phi_ddot, s_ddot);
        let (vp, vm) = (at(h), at(-h));
        for (name, exact, approx) in [
            (
                "wheel centre",
                a.wheel_centre,
                (vp.wheel_centre - vm.wheel_centre) / (2.0 * h),
            ),
            (
                "tie rod outer",
                a.tr_out,
                (vp.tr_out - vm.tr_out) / (2.0 * h),
            ),
            (
                "carrier w",
                a.w_carrier,
                (vp.w_carrier - vm.w_carrier) / (2.0 * h),
            ),
            (
                "tie rod w",
                a.w_tie_rod,
                (vp.w_tie_rod - vm.w_tie_rod) / (2.0 * h),
            ),
            ("UCA CoM", a.com_uca, (vp.com_uca - vm.com_uca) / (2.0 * h)),
        ] {
            assert!(
                (exact - approx).norm() < 1e-6 * (1.0 + exact.norm()),
                "{name}: {exact} vs {approx}"
            );
        }
    }

    #[test]
    fn unreachable_configuration_is_an_error_not_garbage() {
        let g = geometry();
        let first_failure = |f: &dyn Fn(f64) -> Result<Pose, PhysicsError>| {
            (0..400)
                .map(|i| i as f64 * 0.01)
                .find_map(|x| f(x).err().map(|e| (x, e)))
        };
        let (phi, e) =
            first_failure(&|phi| g.pose(phi, 0.0)).expect("the LCA cannot turn a full half turn");
        assert!(e.to_string().contains("loop closure failed"), "{e}");
        assert!(g.closure_residual(&g.pose(phi - 0.01, 0.0).unwrap()) < 1e-14);
        let (_, e) = first_failure(&|s| g.pose(0.0, s)).expect("the rack cannot travel 4 m");
        assert!(e.to_string().contains("tie rod"), "{e}");
    }
}
