//! Equation of motion of the suspension by Kane's method (Jourdain's
//! principle of virtual power) in the one generalized speed `phi_dot`.
//!
//! With `v_p`, `w_p` the partial velocities of each body for `phi_dot`
//! (the kinematics' velocity pass with speeds (1, 0)), the equation is
//!
//! `sum_b [ m_b v_p.a_b + w_p.(I_b alpha_b + w_b x I_b w_b) ] = Q_phi`,
//!
//! summed over carrier, UCA, LCA and tie rod (the rack has no partial
//! velocity for `phi`: it is driven). The accelerations split into
//! `v_p phi_ddot` plus the velocity-product and rack-driven part (the
//! acceleration pass with `phi_ddot = 0`), which makes the equation linear
//! in `phi_ddot` with the generalized mass
//! `M = sum_b m_b |v_p|^2 + w_p.I_b w_p`. `Q_phi` collects gravity on every
//! body, the hub loads (given in frame C, rotated with the carrier) at the
//! wheel centre, and the spring, damper and stops acting along the strut.
//!
//! On a moving car (`Inputs::chassis`) every body feels the chassis
//! frame's motion (`physics::frame`): `Q_phi` takes the bodies' weights
//! from the specific force `f_ch` instead of `gravity`, and the transport,
//! Euler, centripetal and Coriolis terms join the inertia side. They are
//! summed apart from the relative motion's and are exact zeros on a
//! chassis at rest, so a resting chassis gives the chassis-fixed bits.
//!
//! The rack travel `s` follows the command `s_rack` through a critically
//! damped 30 Hz lag (states `s`, `s_dot`), so `s`, `s_dot`, `s_ddot` enter
//! the LCA equation as known inputs, inertial coupling included.

use nalgebra::{Matrix3, Vector3};

use super::error::PhysicsError;
use super::frame::ChassisMotion;
use super::kinematics::{Motion, Pose};
use super::params::Suspension;

type V3 = Vector3<f64>;
type M3 = Matrix3<f64>;

/// The state: LCA angle and rate, rack travel and rate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// [rad] LCA rotation from design, positive in bump.
    pub phi: f64,
    /// [rad/s]
    pub phi_dot: f64,
    /// [m] rack travel, + = rack to +y.
    pub s: f64,
    /// [m/s]
    pub s_dot: f64,
}

impl State {
    pub fn to_array(self) -> [f64; 4] {
        [self.phi, self.phi_dot, self.s, self.s_dot]
    }
    pub fn from_array(x: [f64; 4]) -> Self {
        State {
            phi: x[0],
            phi_dot: x[1],
            s: x[2],
            s_dot: x[3],
        }
    }
}

/// The frame the hub loads are given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LoadFrame {
    /// Wheel-carrier frame C (the FMU inputs): the loads turn with the carrier.
    #[default]
    Carrier,
    /// Chassis frame: loads fixed in space (conservative forces, for tests).
    Chassis,
}

/// Inputs held over a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// [N] force of the tyre on the carrier at the wheel centre.
    pub force: V3,
    /// [N m] torque of the tyre on the carrier about the wheel centre.
    pub moment: V3,
    pub frame: LoadFrame,
    /// [m] commanded rack travel.
    pub s_rack: f64,
    /// The chassis frame's motion; `None`: fixed, gravity from the
    /// suspension file.
    pub chassis: Option<ChassisMotion>,
}

impl Inputs {
    /// The chassis motion these inputs give `susp`'s bodies.
    pub fn chassis_motion(&self, susp: &Suspension) -> ChassisMotion {
        self.chassis
            .unwrap_or_else(|| ChassisMotion::at_rest(susp.gravity))
    }
}

/// The FMU-tunable strut parameters (start values from the JSON file).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringDamper {
    /// [N/m] spring stiffness.
    pub k_s: f64,
    /// [N s/m] damping coefficient.
    pub c_d: f64,
    /// [m] spring free length.
    pub l_0: f64,
}

impl SpringDamper {
    pub fn of(susp: &Suspension) -> Self {
        SpringDamper {
            k_s: susp.params.spring.k_s,
            c_d: susp.params.damper.c_d,
            l_0: susp.params.spring.l_0,
        }
    }
}

/// Forces along the strut; compression positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrutForce {
    /// [m] strut length.
    pub length: f64,
    /// [m/s] rate of change of the length.
    pub rate: f64,
    /// [N] k_S (l_0 - l).
    pub spring: f64,
    /// [N] -c_D l_dot.
    pub damper: f64,
    /// [N] bump stop (>= 0) plus rebound stop (<= 0).
    pub stops: f64,
    /// [N] force on the LCA mount, chassis frame (= total * strut direction).
    pub on_lca: V3,
}

impl StrutForce {
    /// [N] total compressive force.
    pub fn total(&self) -> f64 {
        self.spring + self.damper + self.stops
    }
}

/// Everything known about the system at one instant.
#[derive(Debug, Clone, Copy)]
pub struct Evaluation {
    pub pose: Pose,
    pub vel: Motion,
    /// Full accelerations (with `phi_ddot` and `s_ddot`).
    pub acc: Motion,
    /// [rad/s2]
    pub phi_ddot: f64,
    /// [m/s2]
    pub s_ddot: f64,
    /// [kg m2] generalized mass of the LCA coordinate.
    pub generalized_mass: f64,
    pub strut: StrutForce,
    /// [N], [N m] hub loads in the chassis frame.
    pub hub_force: V3,
    pub hub_moment: V3,
    /// The chassis motion the bodies felt.
    pub chassis: ChassisMotion,
}

impl Evaluation {
    /// [W] power of the hub loads.
    pub fn power_loads(&self) -> f64 {
        self.hub_force.dot(&self.vel.wheel_centre) + self.hub_moment.dot(&self.vel.w_carrier)
    }
    /// [W] power of the steering actuator on the rack.
    pub fn power_rack(&self, susp: &Suspension) -> f64 {
        rack_force(susp, self) * self.vel.tr_in.y
    }
    /// [W] power dissipated in the damper (>= 0).
    pub fn power_damper(&self) -> f64 {
        -self.strut.damper * self.strut.rate
    }
}

/// Mechanical energy [J]; gravity potential zero at z = 0 (the rack's
/// height never changes and is left out).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    pub kinetic: f64,
    pub gravity: f64,
    pub spring: f64,
    pub stops: f64,
}

impl Energy {
    pub fn total(&self) -> f64 {
        self.kinetic + self.gravity + self.spring + self.stops
    }
}

/// `m v_p.a + w_p.(I alpha + w x I w)`: one body's generalized inertia.
#[allow(clippy::too_many_arguments)]
fn inertial(m: f64, i: &M3, v_p: &V3, w_p: &V3, a: &V3, alpha: &V3, w: &V3) -> f64 {
    m * v_p.dot(a) + w_p.dot(&(i * alpha + w.cross(&(i * w))))
}

/// The bodies' current inertia tensors (chassis axes).
struct Inertias {
    carrier: M3,
    uca: M3,
    lca: M3,
}

impl Inertias {
    fn new(susp: &Suspension, pose: &Pose) -> Self {
        let turn = |r: &M3, i: &M3| r * i * r.transpose();
        Inertias {
            carrier: turn(&pose.rot_carrier, &susp.carrier.inertia),
            uca: turn(&pose.rot_uca, &susp.uca.inertia),
            lca: turn(&pose.rot_lca, &susp.lca.inertia),
        }
    }

    /// Generalized inertia along partial velocities `p` for motion (`vel`,
    /// `acc`); the rack term `m_rack p.tr_in . acc.tr_in` included.
    fn project(&self, susp: &Suspension, p: &Motion, vel: &Motion, acc: &Motion) -> f64 {
        let it = susp.tie_rod_transverse_inertia;
        inertial(
            susp.carrier.mass,
            &self.carrier,
            &p.com_carrier,
            &p.w_carrier,
            &acc.com_carrier,
            &acc.w_carrier,
            &vel.w_carrier,
        ) + inertial(
            susp.uca.mass,
            &self.uca,
            &p.com_uca,
            &p.w_uca,
            &acc.com_uca,
            &acc.w_uca,
            &vel.w_uca,
        ) + inertial(
            susp.lca.mass,
            &self.lca,
            &p.com_lca,
            &p.w_lca,
            &acc.com_lca,
            &acc.w_lca,
            &vel.w_lca,
        ) + susp.tie_rod.mass * p.com_tie_rod.dot(&acc.com_tie_rod)
            + it * p.w_tie_rod.dot(&acc.w_tie_rod)
            + susp.rack_mass * p.tr_in.dot(&acc.tr_in)
    }

    /// What the chassis motion adds to [`Inertias::project`] (its
    /// specific force aside, which [`gravity_force`] takes): the transport
    /// terms of every body's CoM and the Euler and gyroscopic terms of its
    /// rotation. An exact zero on a chassis at rest.
    fn project_transport(
        &self,
        susp: &Suspension,
        cm: &ChassisMotion,
        p: &Motion,
        pose: &Pose,
        vel: &Motion,
    ) -> f64 {
        let body = |m: f64, i: &M3, p_v: &V3, p_w: &V3, r: &V3, v: &V3, w: &V3| {
            m * p_v.dot(&cm.transport(r, v)) + p_w.dot(&cm.euler_moment(i, w))
        };
        let rod = pose.tr_out - pose.tr_in;
        let rod_rate = vel.tr_out - vel.tr_in;
        body(
            susp.carrier.mass,
            &self.carrier,
            &p.com_carrier,
            &p.w_carrier,
            &pose.com_carrier,
            &vel.com_carrier,
            &vel.w_carrier,
        ) + body(
            susp.uca.mass,
            &self.uca,
            &p.com_uca,
            &p.w_uca,
            &pose.com_uca,
            &vel.com_uca,
            &vel.w_uca,
        ) + body(
            susp.lca.mass,
            &self.lca,
            &p.com_lca,
            &p.w_lca,
            &pose.com_lca,
            &vel.com_lca,
            &vel.w_lca,
        ) + susp.tie_rod.mass
            * p.com_tie_rod
                .dot(&cm.transport(&pose.com_tie_rod, &vel.com_tie_rod))
            + susp.tie_rod_transverse_inertia
                * p.w_tie_rod.dot(&cm.rod_moment_rate(&rod, &rod_rate))
            + susp.rack_mass * p.tr_in.dot(&cm.transport(&pose.tr_in, &vel.tr_in))
    }
}

/// Generalized force of the bodies' weights along partial velocities `p`
/// in the chassis motion `cm`: gravity as the bodies feel it is `-f_ch`.
/// (The rack's partial velocity for `phi` is zero; for `s` it moves along
/// its axis, which a lateral `f_ch` loads.)
fn gravity_force(susp: &Suspension, cm: &ChassisMotion, p: &Motion) -> f64 {
    (-cm.f).dot(
        &(p.com_carrier * susp.carrier.mass
            + p.com_uca * susp.uca.mass
            + p.com_lca * susp.lca.mass
            + p.com_tie_rod * susp.tie_rod.mass
            + p.tr_in * susp.rack_mass),
    )
}

/// Spring, damper and stops at `pose` moving with `vel`.
pub fn strut_force(susp: &Suspension, sd: &SpringDamper, pose: &Pose, vel: &Motion) -> StrutForce {
    let l = pose.strut_length;
    let rate = pose.strut_dir.dot(&vel.strut_lca);
    let st = &susp.params.stops;
    let bump = (st.bump_length - l).max(0.0);
    let rebound = (l - st.rebound_length).max(0.0);
    let spring = sd.k_s * (sd.l_0 - l);
    let damper = -sd.c_d * rate;
    let stops = st.coefficient * (bump * bump - rebound * rebound);
    StrutForce {
        length: l,
        rate,
        spring,
        damper,
        stops,
        on_lca: pose.strut_dir * (spring + damper + stops),
    }
}

/// [m/s2] rack acceleration of the critically damped actuator.
pub fn rack_acceleration(susp: &Suspension, s: f64, s_dot: f64, s_rack: f64) -> f64 {
    let w = susp.rack_omega;
    w * w * (s_rack - s) - 2.0 * w * s_dot
}

/// Hub loads in the chassis frame.
fn hub_loads(pose: &Pose, u: &Inputs) -> (V3, V3) {
    match u.frame {
        LoadFrame::Carrier => (pose.rot_carrier * u.force, pose.rot_carrier * u.moment),
        LoadFrame::Chassis => (u.force, u.moment),
    }
}

/// [N m] The generalized force along `phi` that the chassis motion `cm`
/// puts on the bodies at `pose` moving with `vel` (`p`: the partial
/// velocities for `phi`), beyond what a chassis at rest under the file's
/// gravity does: the part of Kane's equation a chassis-fixed model lacks.
/// Exactly zero on a chassis at rest.
pub fn chassis_generalized_force(
    susp: &Suspension,
    cm: &ChassisMotion,
    pose: &Pose,
    vel: &Motion,
    p: &Motion,
) -> f64 {
    let inertias = Inertias::new(susp, pose);
    let rest = ChassisMotion::at_rest(susp.gravity);
    gravity_force(susp, cm, p)
        - gravity_force(susp, &rest, p)
        - inertias.project_transport(susp, cm, p, pose, vel)
}

/// The state derivative `(phi_dot, phi_ddot, s_dot, s_ddot)`: the integrator's
/// right-hand side, with no more work than it needs.
pub fn state_derivative(
    susp: &Suspension,
    sd: &SpringDamper,
    x: &State,
    u: &Inputs,
) -> Result<[f64; 4], PhysicsError> {
    let core = Core::new(susp, sd, x, u)?;
    Ok([x.phi_dot, core.phi_ddot, x.s_dot, core.s_ddot])
}

/// Full evaluation: accelerations, forces, powers.
pub fn evaluate(
    susp: &Suspension,
    sd: &SpringDamper,
    x: &State,
    u: &Inputs,
) -> Result<Evaluation, PhysicsError> {
    let c = Core::new(susp, sd, x, u)?;
    let acc = c.rest.plus_scaled(&c.partial, c.phi_ddot);
    Ok(Evaluation {
        pose: c.pose,
        vel: c.vel,
        acc,
        phi_ddot: c.phi_ddot,
        s_ddot: c.s_ddot,
        generalized_mass: c.mass,
        strut: c.strut,
        hub_force: c.hub_force,
        hub_moment: c.hub_moment,
        chassis: c.chassis,
    })
}

/// [N] The force the steering actuator puts on the rack along +y at `ev`:
/// Kane's equation along the rack travel `s`, which the driven rack
/// satisfies through this force (not needed for the motion, so only
/// computed when asked for).
pub fn rack_force(susp: &Suspension, ev: &Evaluation) -> f64 {
    let p_s = susp.geometry.velocities(&ev.pose, 0.0, 1.0);
    let inertias = Inertias::new(susp, &ev.pose);
    let q_s = gravity_force(susp, &ev.chassis, &p_s)
        + ev.hub_force.dot(&p_s.wheel_centre)
        + ev.hub_moment.dot(&p_s.w_carrier);
    inertias.project(susp, &p_s, &ev.vel, &ev.acc)
        + inertias.project_transport(susp, &ev.chassis, &p_s, &ev.pose, &ev.vel)
        - q_s
}

/// The shared part of [`state_derivative`] and [`evaluate`].
struct Core {
    pose: Pose,
    /// Partial velocities for phi_dot.
    partial: Motion,
    vel: Motion,
    /// Accelerations with phi_ddot = 0.
    rest: Motion,
    strut: StrutForce,
    hub_force: V3,
    hub_moment: V3,
    chassis: ChassisMotion,
    mass: f64,
    phi_ddot: f64,
    s_ddot: f64,
}

impl Core {
    #[inline(always)]
    fn new(
        susp: &Suspension,
        sd: &SpringDamper,
        x: &State,
        u: &Inputs,
    ) -> Result<Self, PhysicsError> {
        let g = &susp.geometry;
        let pose = g.pose(x.phi, x.s)?;
        let p = g.velocities(&pose, 1.0, 0.0);
        let vel = g.velocities(&pose, x.phi_dot, x.s_dot);
        let s_ddot = rack_acceleration(susp, x.s, x.s_dot, u.s_rack);
        let rest = g.accelerations(&pose, &vel, 0.0, s_ddot);
        let inertias = Inertias::new(susp, &pose);
        let still = Motion::default();
        let mass = inertias.project(susp, &p, &still, &p);
        let bias = inertias.project(susp, &p, &vel, &rest);
        let chassis = u.chassis_motion(susp);
        let transport = inertias.project_transport(susp, &chassis, &p, &pose, &vel);
        let strut = strut_force(susp, sd, &pose, &vel);
        let (hub_force, hub_moment) = hub_loads(&pose, u);
        let q = gravity_force(susp, &chassis, &p)
            + hub_force.dot(&p.wheel_centre)
            + hub_moment.dot(&p.w_carrier)
            + strut.on_lca.dot(&p.strut_lca);
        let phi_ddot = (q - bias - transport) / mass;
        if !phi_ddot.is_finite() {
            return Err(PhysicsError::LoopClosure {
                phi: x.phi,
                s: x.s,
                reason: "singular configuration (non-finite acceleration)".into(),
            });
        }
        Ok(Core {
            pose,
            partial: p,
            vel,
            rest,
            strut,
            hub_force,
            hub_moment,
            chassis,
            mass,
            phi_ddot,
            s_ddot,
        })
    }
}

/// Mechanical energy at state `x`.
pub fn energy(susp: &Suspension, sd: &SpringDamper, x: &State) -> Result<Energy, PhysicsError> {
    let g = &susp.geometry;
    let pose = g.pose(x.phi, x.s)?;
    let v = g.velocities(&pose, x.phi_dot, x.s_dot);
    let i = Inertias::new(susp, &pose);
    let kinetic = 0.5
        * (susp.carrier.mass * v.com_carrier.norm_squared()
            + v.w_carrier.dot(&(i.carrier * v.w_carrier))
            + susp.uca.mass * v.com_uca.norm_squared()
            + v.w_uca.dot(&(i.uca * v.w_uca))
            + susp.lca.mass * v.com_lca.norm_squared()
            + v.w_lca.dot(&(i.lca * v.w_lca))
            + susp.tie_rod.mass * v.com_tie_rod.norm_squared()
            + susp.tie_rod_transverse_inertia * v.w_tie_rod.norm_squared()
            + susp.rack_mass * v.tr_in.norm_squared());
    let gravity = -susp.gravity.dot(
        &(pose.com_carrier * susp.carrier.mass
            + pose.com_uca * susp.uca.mass
            + pose.com_lca * susp.lca.mass
            + pose.com_tie_rod * susp.tie_rod.mass),
    );
    let l = pose.strut_length;
    let st = &susp.params.stops;
    let bump = (st.bump_length - l).max(0.0);
    let rebound = (l - st.rebound_length).max(0.0);
    Ok(Energy {
        kinetic,
        gravity,
        spring: 0.5 * sd.k_s * (l - sd.l_0).powi(2),
        stops: st.coefficient / 3.0 * (bump.powi(3) + rebound.powi(3)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kane's equation must be the Lagrange equation of the energy: the rate
    /// of the mechanical energy equals the power of the non-conservative
    /// forces (hub loads in frame C, rack actuator, damper).
    #[test]
    fn energy_rate_equals_power_of_loads_rack_and_damper() {
        let susp = Suspension::default_front_left();
        let sd = SpringDamper::of(&susp);
        let x = State {
            phi: 0.03,
            phi_dot: -1.1,
            s: 0.004,
            s_dot: 0.05,
        };
        let u = Inputs {
            force: V3::new(-300.0, 900.0, 1200.0),
            moment: V3::new(40.0, -20.0, 15.0),
            frame: LoadFrame::Carrier,
            s_rack: 0.01,
            chassis: None,
        };
        let ev = evaluate(&susp, &sd, &x, &u).unwrap();
        let h = 1e-6;
        let at = |t: f64| {
            let y = State {
                phi: x.phi + x.phi_dot * t + 0.5 * ev.phi_ddot * t * t,
                phi_dot: x.phi_dot + ev.phi_ddot * t,
                s: x.s + x.s_dot * t + 0.5 * ev.s_ddot * t * t,
                s_dot: x.s_dot + ev.s_ddot * t,
            };
            energy(&susp, &sd, &y).unwrap().total()
        };
        let rate = (at(h) - at(-h)) / (2.0 * h);
        let power = ev.power_loads() + ev.power_rack(&susp) - ev.power_damper();
        assert!(
            (rate - power).abs() < 1e-5 * power.abs().max(1.0),
            "{rate} vs {power}"
        );
    }
}
