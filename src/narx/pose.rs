//! The surrogate's positions and angles from the generalized coordinate, as
//! the thesis' outlook (chapter 6) proposes: a network learns the LCA angle
//! `q_lca`, and the physics' own closed-form kinematics map it, with the
//! rack travel, to the wheel-centre position `r_wc`, the strut length
//! `l_sd`, toe and camber. The kinematics are exact and cheap, so the
//! network only has to get one smooth scalar right, and every output keeps
//! the mechanism's constraints (a direct r_wc network does not: thesis
//! nMAE 0.0816).
//!
//! The rack travel itself needs no network: the rack actuator is a linear
//! 30 Hz lag of `s_rack`, independent of the suspension, so it is
//! integrated here exactly as WishbonePhysics integrates it (the same RK4
//! at 1 ms on the same right-hand side, so the same bits).

use std::sync::Arc;

use crate::physics::dynamics::rack_acceleration;
use crate::physics::integrator::{rk4, STEP};
use crate::physics::Suspension;

/// The pose outputs in value-reference order: r_wc (x, y, z), q_lca, l_sd,
/// toe, camber.
pub type PoseOutputs = [f64; 7];

/// The rack actuator's state and the kinematics that map `q_lca` to the
/// pose outputs.
#[derive(Debug, Clone)]
pub struct PoseMap {
    susp: Arc<Suspension>,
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
        let g = &susp.geometry;
        let edge = |step: f64| {
            let mut q = 0.0;
            while (q + step).abs() <= 4.0 && g.pose(q + step, 0.0).is_ok() {
                q += step;
            }
            q
        };
        PoseMap {
            q_range: (edge(-1e-3), edge(1e-3)),
            susp: Arc::new(susp),
            s: 0.0,
            s_dot: 0.0,
        }
    }

    /// At rest with the rack at `s_rack` (as WishbonePhysics initializes).
    pub fn reset(&mut self, s_rack: f64) {
        self.s = s_rack;
        self.s_dot = 0.0;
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

    /// [m] rack travel.
    pub fn rack(&self) -> (f64, f64) {
        (self.s, self.s_dot)
    }

    pub fn set_rack(&mut self, s: f64, s_dot: f64) {
        self.s = s;
        self.s_dot = s_dot;
    }

    /// Whether `q` lies in the range where the loops close.
    pub fn in_range(&self, q: f64) -> bool {
        (self.q_range.0..=self.q_range.1).contains(&q)
    }

    /// The pose outputs at LCA angle `q` (held inside the mechanism's range)
    /// and the current rack travel.
    pub fn outputs(&self, q: f64) -> Result<PoseOutputs, PoseError> {
        let q = q.clamp(self.q_range.0, self.q_range.1);
        let g = &self.susp.geometry;
        let pose = g.pose(q, self.s).map_err(|e| PoseError(e.to_string()))?;
        let r = pose.wheel_centre;
        Ok([
            r.x,
            r.y,
            r.z,
            q,
            pose.strut_length,
            g.toe(&pose),
            g.camber(&pose),
        ])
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
        map.reset(0.0);
        for k in 0..400 {
            let s_rack = 0.01 * (k as f64 * 0.02).sin();
            physics.set_real(6, s_rack).unwrap();
            physics
                .set_real(2, 700.0 + 300.0 * (k as f64 * 0.05).sin())
                .unwrap();
            physics.step(STEP).unwrap();
            map.step_rack(s_rack);
            assert_eq!(map.rack().0, physics.get_real(28).unwrap(), "rack at {k}");
            let y = map.outputs(physics.get_real(vr("q_lca")).unwrap()).unwrap();
            for (i, name) in [
                "r_wc_x", "r_wc_y", "r_wc_z", "q_lca", "l_sd", "toe", "camber",
            ]
            .iter()
            .enumerate()
            {
                assert_eq!(y[i], physics.get_real(vr(name)).unwrap(), "{name} at {k}");
            }
        }
    }

    #[test]
    fn an_angle_beyond_the_mechanism_is_held_at_its_edge() {
        let map = PoseMap::new(Suspension::default_front_left());
        assert!(map.in_range(0.0) && !map.in_range(5.0));
        let edge = map.outputs(map.q_range.1).unwrap();
        assert_eq!(map.outputs(5.0).unwrap(), edge);
    }
}
