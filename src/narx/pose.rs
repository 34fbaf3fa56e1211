//! The surrogate's outputs from the generalized coordinate, as the thesis'
//! outlook (chapter 6) proposes: a network learns the LCA angle `q_lca`,
//! and the physics' own closed-form kinematics map it, with the rack
//! travel, to the wheel-centre position `r_wc`, the strut length `l_sd`,
//! toe and camber; its rate (BDF2 over the last three samples) through the
//! same kinematics gives the wheel-centre velocity `v_wc` and the strut's
//! rate, and the physics' own spring/damper/stop law the strut force
//! `F_lcas`. The kinematics and the law are exact and cheap, so the network
//! only has to get one smooth scalar right, and every output keeps the
//! mechanism's constraints and its statics: on the generalization suite
//! F_lcas nMAE 0.0008 on the brake in a turn against 0.0447 from a network
//! of its own, v_wc at most 0.0018 against 0.040 (`weights/REPORT.md`; a
//! direct r_wc network: thesis nMAE 0.0816).
//!
//! The wheel-centre acceleration keeps its own network, but the network's
//! 3-vector is projected onto the accelerations the mechanism can have:
//! with the rack's motion given, the suspension has one degree of freedom,
//! so `a_wc = J q_ddot + a_rest`, with `J` the wheel centre's partial
//! velocity for `q_lca` and `a_rest` the exact rack-driven and
//! velocity-product part (the kinematics' acceleration pass at
//! `q_ddot = 0`). The projection takes the `q_ddot` whose acceleration is
//! nearest the network's (least squares): the error across the line is
//! removed, and the part the rack drives through the steering kinematics,
//! which the network misses on a quantized steering command, is exact.
//! Worst a_wc nMAE on the generalization suite 0.0573 -> 0.0288,
//! acceleration_2 from t = 1 s 0.0173 -> 0.0073 (`weights/REPORT.md`).
//! The acceleration from the equation of motion at the network's state
//! instead fails on quasi-static maneuvers (acceleration_1 nMAE 2.3): it is
//! the small difference of the large spring and hub forces, and an angle
//! error of 1e-5 rad is 0.03 m/s2.
//!
//! The loads on the chassis (the wrench and every chassis-side joint's
//! reaction) need no network either: the bodies' Newton–Euler balance
//! (`physics::reactions`) at the network's angle, rate and acceleration,
//! the exact rack state, the hub loads and the chassis motion.
//!
//! The chassis motion reaches the networks as a load they know: its
//! generalized force on the bodies beyond a resting chassis' (Kane's
//! transport, Euler, centripetal and Coriolis terms and the change in
//! specific force), at the last sample's state, is added to the hub's
//! vertical force in frame C as the vertical force with the same
//! generalized force. A heave acceleration is then exactly a heavier wheel
//! load, as it is for the mechanism's one degree of freedom; a chassis at
//! rest adds an exact zero.
//!
//! The rack travel itself needs no network: the rack actuator is a linear
//! 30 Hz lag of `s_rack`, independent of the suspension, so it is
//! integrated here exactly as WishbonePhysics integrates it (the same RK4
//! at 1 ms on the same right-hand side, so the same bits).

use std::sync::Arc;

use nalgebra::Vector3;

use crate::physics::dynamics::{
    chassis_generalized_force, rack_acceleration, strut_force, SpringDamper,
};
use crate::physics::frame::ChassisMotion;
use crate::physics::integrator::{rk4, STEP};
use crate::physics::kinematics::{Motion, Pose};
use crate::physics::reactions::{chassis_loads, ChassisLoads, Kinetic};
use crate::physics::Suspension;

/// The outputs of the generalized coordinate, chassis frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseOutputs {
    /// [m/s2] wheel-centre acceleration (the network's, projected).
    pub a_wc: [f64; 3],
    /// [N] force of spring, damper and stops on the LCA.
    pub f_lcas: [f64; 3],
    /// [m/s] wheel-centre velocity.
    pub v_wc: [f64; 3],
    /// In value-reference order: r_wc (x, y, z) [m], q_lca [rad], l_sd [m],
    /// toe and camber [rad].
    pub pose: [f64; 7],
    /// The corner's loads on the chassis.
    pub chassis: ChassisLoads,
    /// [rad/s] the LCA rate used.
    pub q_dot: f64,
    /// The kinematics at this sample.
    pub kinematics: Kinematics,
}

/// The pose, the velocities and the partial velocities for `q_lca` at one
/// sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    pub pose: Pose,
    pub vel: Motion,
    pub partial: Motion,
}

/// What drives the corner at a sample: the hub loads in frame C and the
/// chassis motion (the left corner's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// [N] F_wc, [N m] M_wc, frame C.
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
    pub chassis: ChassisMotion,
}

/// The rack actuator's state and the kinematics that map `q_lca` to the
/// pose outputs.
#[derive(Debug, Clone)]
pub struct PoseMap {
    susp: Arc<Suspension>,
    /// The strut's spring, damper and free length (the suspension file's).
    sd: SpringDamper,
    /// [rad] q_lca at the last two samples, k-1 and k-2, for its rate.
    q_past: [f64; 2],
    /// [rad/s] the rate the last sample's outputs used.
    q_dot_past: f64,
    /// The last sample's pose, velocities and partial velocities for
    /// `q_lca` (a function of `q_past[0]`, `q_dot_past` and the rack state,
    /// kept so the chassis load does not solve the loops again; `None`
    /// after a reset or a state restore).
    past: Option<Kinematics>,
    /// [rad] range of `q_lca` in which the loops close at zero rack travel
    /// (the network's output is held inside it).
    q_range: (f64, f64),
    /// [m], [m/s] rack travel and rate.
    s: f64,
    s_dot: f64,
}

/// Why a pose could not be computed.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseError(pub String);

impl PoseMap {
    pub fn new(susp: Suspension) -> PoseMap {
        PoseMap {
            q_range: susp.geometry.phi_range(0.0),
            sd: SpringDamper::of(&susp),
            q_past: [0.0; 2],
            q_dot_past: 0.0,
            past: None,
            susp: Arc::new(susp),
            s: 0.0,
            s_dot: 0.0,
        }
    }

    /// At rest at LCA angle `q` with the rack at `s_rack` (as
    /// WishbonePhysics initializes).
    pub fn reset(&mut self, q: f64, s_rack: f64) {
        self.q_past = [q; 2];
        self.q_dot_past = 0.0;
        self.past = None;
        self.s = s_rack;
        self.s_dot = 0.0;
    }

    /// Take `q` as the current sample's angle: the history for the next
    /// sample's rate.
    pub fn advance(&mut self, y: &PoseOutputs) {
        self.q_past = [y.pose[3], self.q_past[0]];
        self.q_dot_past = y.q_dot;
        self.past = Some(y.kinematics);
    }

    /// One 1 ms step of the rack actuator with `s_rack` held.
    pub fn step_rack(&mut self, s_rack: f64) {
        let susp = &*self.susp;
        let [s, s_dot] = rk4([self.s, self.s_dot], STEP, |x| {
            Ok::<_, ()>([x[1], rack_acceleration(susp, x[0], x[1], s_rack)])
        })
        .unwrap_or([self.s, self.s_dot]);
        self.s = s;
        self.s_dot = s_dot;
    }

    /// The state between samples: rack travel and rate, q_lca at k-1 and
    /// k-2 and the rate at k-1 (for FMU states).
    pub fn state(&self) -> [f64; 5] {
        [
            self.s,
            self.s_dot,
            self.q_past[0],
            self.q_past[1],
            self.q_dot_past,
        ]
    }

    pub fn set_state(&mut self, x: [f64; 5]) {
        (self.s, self.s_dot, self.q_past) = (x[0], x[1], [x[2], x[3]]);
        self.q_dot_past = x[4];
        self.past = None;
    }

    /// [m/s2] The suspension file's gravity vector.
    pub fn gravity(&self) -> Vector3<f64> {
        self.susp.gravity
    }

    /// Whether `q` lies in the range where the loops close.
    pub fn in_range(&self, q: f64) -> bool {
        (self.q_range.0..=self.q_range.1).contains(&q)
    }

    /// The outputs at LCA angle `q` (held inside the mechanism's range),
    /// the a_wc network's output `a_net` and the current rack state under
    /// the command `s_rack`; the LCA rate is the second-order
    /// backward difference over `q` and the last two samples (first order
    /// would lag half a sample: 0.0029 instead of 0.0006 F_lcas nMAE on the
    /// road profile).
    pub fn outputs(
        &self,
        q: f64,
        a_net: [f64; 3],
        s_rack: f64,
        drive: &Drive,
    ) -> Result<PoseOutputs, PoseError> {
        let q = q.clamp(self.q_range.0, self.q_range.1);
        let [q1, q2] = self.q_past;
        let q_dot = (3.0 * q - 4.0 * q1 + q2) / (2.0 * STEP);
        let g = &self.susp.geometry;
        let pose = g.pose(q, self.s).map_err(|e| PoseError(e.to_string()))?;
        let vel = g.velocities(&pose, q_dot, self.s_dot);
        let strut = strut_force(&self.susp, &self.sd, &pose, &vel);
        let s_ddot = rack_acceleration(&self.susp, self.s, self.s_dot, s_rack);
        let rest = g.accelerations(&pose, &vel, 0.0, s_ddot);
        let partial = g.velocities(&pose, 1.0, 0.0);
        let (a_rest, j) = (rest.wheel_centre, partial.wheel_centre);
        let q_ddot = j.dot(&(Vector3::from(a_net) - a_rest)) / j.norm_squared();
        let a = a_rest + j * q_ddot;
        let acc = rest.plus_scaled(&partial, q_ddot);
        let chassis = chassis_loads(
            &self.susp,
            &Kinetic {
                pose: &pose,
                vel: &vel,
                acc: &acc,
                strut_on_lca: strut.on_lca,
                hub_force: pose.rot_carrier * drive.force,
                hub_moment: pose.rot_carrier * drive.moment,
                chassis: drive.chassis,
            },
        );
        let (r, v, f) = (pose.wheel_centre, vel.wheel_centre, strut.on_lca);
        Ok(PoseOutputs {
            a_wc: [a.x, a.y, a.z],
            f_lcas: [f.x, f.y, f.z],
            v_wc: [v.x, v.y, v.z],
            pose: [
                r.x,
                r.y,
                r.z,
                q,
                pose.strut_length,
                g.toe(&pose),
                g.camber(&pose),
            ],
            chassis,
            q_dot,
            kinematics: Kinematics { pose, vel, partial },
        })
    }

    /// [N] The vertical hub force in frame C with the generalized force the
    /// chassis motion `cm` adds at the last sample's state (angle `q_k-1`,
    /// the rate its outputs used, the rack's state): what the networks,
    /// trained on a chassis at rest, are given on top of `F_wc_z`. An
    /// exact zero on a chassis at rest.
    pub fn chassis_load(&self, cm: &ChassisMotion) -> f64 {
        if *cm == ChassisMotion::at_rest(self.susp.gravity) {
            return 0.0;
        }
        let g = &self.susp.geometry;
        let k = match self.past {
            Some(past) => past,
            None => {
                let q = self.q_past[0].clamp(self.q_range.0, self.q_range.1);
                let Ok(pose) = g.pose(q, self.s) else {
                    return 0.0;
                };
                Kinematics {
                    pose,
                    vel: g.velocities(&pose, self.q_dot_past, self.s_dot),
                    partial: g.velocities(&pose, 1.0, 0.0),
                }
            }
        };
        let q = chassis_generalized_force(&self.susp, cm, &k.pose, &k.vel, &k.partial);
        q / (k.pose.rot_carrier * Vector3::z()).dot(&k.partial.wheel_centre)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::Model;
    use crate::physics::fmu::PhysicsFmu;
    use crate::physics::outputs::OUTPUT_NAMES;

    #[test]
    fn the_pose_of_the_physics_angle_is_the_physics_pose_and_the_rack_the_same_bits() {
        let susp = Suspension::default_front_left();
        let mut physics = PhysicsFmu::new(susp.clone());
        let mut map = PoseMap::new(susp);
        let vr = |n: &str| OUTPUT_NAMES.iter().position(|&m| m == n).unwrap() as u32 + 7;
        physics.set_real(2, 900.0).unwrap();
        physics.initialize().unwrap();
        map.reset(physics.get_real(vr("q_lca")).unwrap(), 0.0);
        for k in 0..400 {
            let s_rack = 0.01 * (k as f64 * 0.02).sin();
            physics.set_real(6, s_rack).unwrap();
            physics
                .set_real(2, 700.0 + 300.0 * (k as f64 * 0.05).sin())
                .unwrap();
            physics.step(STEP).unwrap();
            map.step_rack(s_rack);
            assert_eq!(map.state()[0], physics.get_real(28).unwrap(), "rack at {k}");
            let q = physics.get_real(vr("q_lca")).unwrap();
            let a = physics.get_real(vr("a_wc_x")).unwrap();
            let a = [
                a,
                physics.get_real(vr("a_wc_y")).unwrap(),
                physics.get_real(vr("a_wc_z")).unwrap(),
            ];
            let drive = Drive {
                force: Vector3::new(0.0, 0.0, physics.get_real(2).unwrap()),
                moment: Vector3::zeros(),
                chassis: ChassisMotion::at_rest(map.susp.gravity),
            };
            let y = map.outputs(q, a, s_rack, &drive).unwrap();
            for (i, name) in [
                "r_wc_x", "r_wc_y", "r_wc_z", "q_lca", "l_sd", "toe", "camber",
            ]
            .iter()
            .enumerate()
            {
                assert_eq!(
                    y.pose[i],
                    physics.get_real(vr(name)).unwrap(),
                    "{name} at {k}"
                );
            }
            // An error across the mechanism's line of accelerations is
            // removed: the physics' a_wc plus a vector normal to the wheel
            // centre's partial velocity gives the same a_wc.
            let g = &map.susp.geometry;
            let j = g
                .velocities(&g.pose(q, map.state()[0]).unwrap(), 1.0, 0.0)
                .wheel_centre;
            let across = j.cross(&Vector3::z()).normalize() * 0.5;
            let off = map
                .outputs(
                    q,
                    [a[0] + across.x, a[1] + across.y, a[2] + across.z],
                    s_rack,
                    &drive,
                )
                .unwrap();
            for i in 0..3 {
                assert!(
                    (off.a_wc[i] - y.a_wc[i]).abs() < 1e-9,
                    "a_wc across the line at {k}: {:?} vs {:?}",
                    off.a_wc,
                    y.a_wc
                );
            }
            map.advance(&y);
            // The rate is a difference quotient of the exact angle: v_wc,
            // the velocity products of a_wc and the damper's share of
            // F_lcas agree to its O(h^2) error; the physics' a_wc is on the
            // line, so it comes back.
            if k > 2 {
                for (i, c) in ["x", "y", "z"].iter().enumerate() {
                    assert!(
                        (y.a_wc[i] - a[i]).abs() < 1e-3 * (1.0 + a[i].abs()),
                        "a_wc_{c} at {k}: {} vs {}",
                        y.a_wc[i],
                        a[i]
                    );
                    let v = physics.get_real(vr(&format!("v_wc_{c}"))).unwrap();
                    assert!(
                        (y.v_wc[i] - v).abs() < 2e-3,
                        "v_wc_{c} at {k}: {} vs {v}",
                        y.v_wc[i]
                    );
                    let f = physics.get_real(vr(&format!("F_lcas_{c}"))).unwrap();
                    assert!(
                        (y.f_lcas[i] - f).abs() < 5.0,
                        "F_lcas_{c} at {k}: {} vs {f}",
                        y.f_lcas[i]
                    );
                }
            }
        }
    }

    #[test]
    fn an_angle_beyond_the_mechanism_is_held_at_its_edge() {
        let map = PoseMap::new(Suspension::default_front_left());
        assert!(map.in_range(0.0) && !map.in_range(5.0));
        let drive = Drive {
            force: Vector3::new(0.0, 0.0, 700.0),
            moment: Vector3::zeros(),
            chassis: ChassisMotion::at_rest(map.susp.gravity),
        };
        let edge = map.outputs(map.q_range.1, [0.0; 3], 0.0, &drive).unwrap();
        assert_eq!(map.outputs(5.0, [0.0; 3], 0.0, &drive).unwrap(), edge);
    }
}
