//! The loads the corner puts into the chassis: the reaction at every
//! chassis-side joint and their wrench about the chassis origin, from the
//! bodies' Newton–Euler equations at the accelerations the equation of
//! motion gives (d'Alembert), at every evaluation, not from finite
//! differences. This is what a vehicle model needs to close the loop with a
//! corner, and the load-time data durability work asks of a multibody run
//! (thesis chapters 6 and 7.1).
//!
//! Every body `b` is loaded by its d'Alembert force `D_b = -m_b (a_b - g)`
//! at its CoM and moment `-(I_b alpha_b + Omega_b x I_b Omega_b)`, with the
//! absolute motions of the moving chassis frame (`physics::frame`). The
//! unknowns are the forces of the LCA, UCA and tie rod on the carrier at
//! the ball joints (9). The equations solved: the carrier's force and
//! moment (6), the UCA's moment about its pivot axis (a revolute joint
//! carries none; 1), the tie rod's moment about its inner joint normal to
//! the rod (its spin is free; 2). The rod's equations give its force normal
//! to it in closed form, the carrier's force balance the LBJ's, which
//! leaves a 4 x 4 solve for the UBJ force and the rod's axial force. The
//! LCA's moment about its axis is the
//! tenth, consistent with the others exactly when `phi_ddot` satisfies
//! Kane's equation: its residual is reported, and the tests hold it to
//! round-off, which checks Kane against Newton–Euler at every state.
//!
//! Each arm then gives its pivots' reactions. The two pivots on one axis
//! share the arm's axial force indeterminately for rigid bodies; the
//! convention here (PHYSICS.md) is half on each, as two equal bushings
//! would share it, and the pair's sum is exact. The rack is a point mass
//! at the tie rod's inner joint, so its reaction (guides and steering
//! actuator) acts there; a corner that is not steered has its toe link's
//! inner joint on the chassis instead, with no rack mass.

use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};

use super::dynamics::Evaluation;
use super::frame::ChassisMotion;
use super::kinematics::{Motion, Pose};
use super::params::Suspension;

type V3 = Vector3<f64>;
type M3 = Matrix3<f64>;

/// The forces of the corner on the chassis [N], chassis axes, at each
/// chassis-side joint, and their total wrench.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisLoads {
    /// At the UCA's front and rear pivots.
    pub uca_front: V3,
    pub uca_rear: V3,
    /// At the LCA's front and rear pivots.
    pub lca_front: V3,
    pub lca_rear: V3,
    /// At the strut's chassis (top) mount: the strut force.
    pub strut_top: V3,
    /// At the tie rod's inner joint: through the rack (front) or the toe
    /// link's chassis joint (rear).
    pub tie_rod_inner: V3,
    /// [N] the sum of the joint forces.
    pub force: V3,
    /// [N m] their moment about the chassis origin.
    pub moment: V3,
    /// [N m] residual of the LCA axis equation, which the solve does not
    /// use: zero to round-off when the motion obeys Kane's equation.
    pub residual: f64,
}

/// What the reactions need of one instant: the motion relative to the
/// chassis, the known forces and the chassis motion. From an
/// [`Evaluation`] of the physics, or from a surrogate's kinematic state.
#[derive(Debug, Clone, Copy)]
pub struct Kinetic<'a> {
    pub pose: &'a Pose,
    pub vel: &'a Motion,
    /// Full accelerations relative to the chassis.
    pub acc: &'a Motion,
    /// [N] force of the strut on the LCA.
    pub strut_on_lca: V3,
    /// [N], [N m] hub loads at the wheel centre, chassis axes.
    pub hub_force: V3,
    pub hub_moment: V3,
    pub chassis: ChassisMotion,
}

impl Evaluation {
    /// The physics' own instant for [`chassis_loads`].
    pub fn kinetic(&self) -> Kinetic<'_> {
        Kinetic {
            pose: &self.pose,
            vel: &self.vel,
            acc: &self.acc,
            strut_on_lca: self.strut.on_lca,
            hub_force: self.hub_force,
            hub_moment: self.hub_moment,
            chassis: self.chassis,
        }
    }
}

/// A body's d'Alembert load: force at its CoM and moment about it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dalembert {
    pub com: V3,
    pub force: V3,
    pub moment: V3,
}

/// The d'Alembert loads of carrier, UCA, LCA, tie rod and rack, in that
/// order (the rack's is zero on a corner that is not steered).
pub fn dalembert(susp: &Suspension, k: &Kinetic) -> [Dalembert; 5] {
    let (p, v, a, cm) = (k.pose, k.vel, k.acc, &k.chassis);
    let rigid = |m: f64, i0: &M3, rot: &M3, com: V3, vc: &V3, ac: &V3, w: &V3, dw: &V3| {
        let i = rot * i0 * rot.transpose();
        let big = cm.angular_velocity(w);
        let alpha = cm.angular_acceleration(w, dw);
        Dalembert {
            com,
            force: -cm.specific(&com, vc, ac) * m,
            moment: -(i * alpha + big.cross(&(i * big))),
        }
    };
    let rod = p.tr_out - p.tr_in;
    let rod_rate = v.tr_out - v.tr_in;
    let rod_acc = a.tr_out - a.tr_in;
    let rod_moment = (rod.cross(&rod_acc) / rod.norm_squared()
        + cm.rod_moment_rate(&rod, &rod_rate))
        * -susp.tie_rod_transverse_inertia;
    [
        rigid(
            susp.carrier.mass,
            &susp.carrier.inertia,
            &p.rot_carrier,
            p.com_carrier,
            &v.com_carrier,
            &a.com_carrier,
            &v.w_carrier,
            &a.w_carrier,
        ),
        rigid(
            susp.uca.mass,
            &susp.uca.inertia,
            &p.rot_uca,
            p.com_uca,
            &v.com_uca,
            &a.com_uca,
            &v.w_uca,
            &a.w_uca,
        ),
        rigid(
            susp.lca.mass,
            &susp.lca.inertia,
            &p.rot_lca,
            p.com_lca,
            &v.com_lca,
            &a.com_lca,
            &v.w_lca,
            &a.w_lca,
        ),
        Dalembert {
            com: p.com_tie_rod,
            force: -cm.specific(&p.com_tie_rod, &v.com_tie_rod, &a.com_tie_rod) * susp.tie_rod.mass,
            moment: rod_moment,
        },
        Dalembert {
            com: p.tr_in,
            force: -cm.specific(&p.tr_in, &v.tr_in, &a.tr_in) * susp.rack_mass,
            moment: V3::zeros(),
        },
    ]
}

/// The chassis-side joint reactions and the wrench at instant `k`.
pub fn chassis_loads(susp: &Suspension, k: &Kinetic) -> ChassisLoads {
    let p = k.pose;
    let [carrier, uca, lca, rod, rack] = dalembert(susp, k);
    let joints = susp.geometry.chassis_joints();
    let (_, e_u) = susp.geometry.uca_pivot();
    let (_, e_l) = susp.geometry.lca_pivot();

    // Unknowns: f_l, f_u, f_t (forces on the carrier at LBJ, UBJ, TR_out).
    // The tie rod's moment about its inner joint fixes f_t normal to the
    // rod: rod x f_t = K's normal part, so f_t = (K x rod) / |rod|^2 + t e
    // with the axial force t unknown.
    let rod_axis = p.tr_out - p.tr_in;
    let k_rod = (rod.com - p.tr_in).cross(&rod.force) + rod.moment;
    let f_t_normal = k_rod.cross(&rod_axis) / rod_axis.norm_squared();
    let e_rod = rod_axis.normalize();
    // The carrier's moment about the LBJ (f_l drops out) and the UCA's
    // about its axis (loaded by -f_u at the UBJ) in f_u and t: 4 x 4.
    let (r_u, r_t) = (p.ubj - p.lbj, p.tr_out - p.lbj);
    let moment_rhs = -((p.wheel_centre - p.lbj).cross(&k.hub_force)
        + k.hub_moment
        + (carrier.com - p.lbj).cross(&carrier.force)
        + carrier.moment)
        - r_t.cross(&f_t_normal);
    let a_u = joints.uca_rear;
    let uca_row = -e_u.cross(&(p.ubj - a_u));
    let uca_rhs = -e_u.dot(&((uca.com - a_u).cross(&uca.force) + uca.moment));
    let mut a = Matrix4::zeros();
    a.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&r_u.cross_matrix());
    a.fixed_view_mut::<3, 1>(0, 3).copy_from(&r_t.cross(&e_rod));
    a.fixed_view_mut::<1, 3>(3, 0)
        .copy_from(&uca_row.transpose());
    let b = Vector4::new(moment_rhs.x, moment_rhs.y, moment_rhs.z, uca_rhs);
    let sol = a
        .lu()
        .solve(&b)
        .unwrap_or_else(|| Vector4::repeat(f64::NAN));
    let f_u = V3::new(sol[0], sol[1], sol[2]);
    let f_t = f_t_normal + e_rod * sol[3];
    // The carrier's force balance gives the LBJ's.
    let f_l = -(k.hub_force + carrier.force) - f_u - f_t;

    // The equation left out: the LCA about its axis.
    let a_l = joints.lca_rear;
    let residual = e_l.dot(
        &((p.lbj - a_l).cross(&-f_l)
            + (p.strut_lca - a_l).cross(&k.strut_on_lca)
            + (lca.com - a_l).cross(&lca.force)
            + lca.moment),
    );

    // Each arm: the chassis' forces at its pivots from its balance.
    let (uca_front, uca_rear) = pivots(
        joints.uca_front,
        joints.uca_rear,
        &[(p.ubj, -f_u), (uca.com, uca.force)],
        uca.moment,
    );
    let (lca_front, lca_rear) = pivots(
        joints.lca_front,
        joints.lca_rear,
        &[
            (p.lbj, -f_l),
            (p.strut_lca, k.strut_on_lca),
            (lca.com, lca.force),
        ],
        lca.moment,
    );
    let strut_top = -k.strut_on_lca;
    // The tie rod pushes its inner joint with D_t - f_t; the rack adds
    // its own d'Alembert force there.
    let tie_rod_inner = rod.force - f_t + rack.force;
    let at = [
        (joints.uca_front, uca_front),
        (joints.uca_rear, uca_rear),
        (joints.lca_front, lca_front),
        (joints.lca_rear, lca_rear),
        (joints.strut_top, strut_top),
        (p.tr_in, tie_rod_inner),
    ];
    let force = at.iter().fold(V3::zeros(), |s, (_, f)| s + f);
    let moment = at.iter().fold(V3::zeros(), |s, (r, f)| s + r.cross(f));
    ChassisLoads {
        uca_front,
        uca_rear,
        lca_front,
        lca_rear,
        strut_top,
        tie_rod_inner,
        force,
        moment,
        residual,
    }
}

/// The forces of an arm on the chassis at its `front` and `rear` pivots,
/// given the other loads on the arm (`(point, force)`) and a pure moment:
/// the arm's balance with the chassis' forces `R_f`, `R_r` at the pivots.
/// Normal to the axis, the moment about the front pivot fixes `R_r`; the
/// axial force is split half and half.
fn pivots(front: V3, rear: V3, loads: &[(V3, V3)], moment: V3) -> (V3, V3) {
    let sum = loads.iter().fold(V3::zeros(), |s, (_, f)| s + f);
    let about_front = loads
        .iter()
        .fold(moment, |s, (r, f)| s + (r - front).cross(f));
    let d = rear - front;
    let e = d.normalize();
    // d x R_r = -about_front (normal part) -> R_r normal = d x K / |d|^2.
    let rear_normal = d.cross(&about_front) / d.norm_squared();
    let total = -sum;
    let rear_on_arm = rear_normal + e * (0.5 * total.dot(&e));
    let front_on_arm = total - rear_on_arm;
    (-front_on_arm, -rear_on_arm)
}

/// The whole corner's Newton–Euler balance, independent of the joints:
/// the wrench on the chassis is the hub wrench plus every body's
/// d'Alembert load, about the chassis origin. The tests hold
/// [`chassis_loads`] to it.
pub fn corner_balance(susp: &Suspension, k: &Kinetic) -> (V3, V3) {
    let bodies = dalembert(susp, k);
    let force = bodies.iter().fold(k.hub_force, |s, b| s + b.force);
    let moment = bodies.iter().fold(
        k.pose.wheel_centre.cross(&k.hub_force) + k.hub_moment,
        |s, b| s + b.com.cross(&b.force) + b.moment,
    );
    (force, moment)
}
