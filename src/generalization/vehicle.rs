//! The suite's vehicle: a planar single-track (bicycle) model with
//! load transfer and a quarter car per corner — built unlike the 14-DOF
//! full vehicle of [`crate::maneuvers::vehicle`], and a different car
//! (heavier, longer, wider, higher CG, rear-heavy, more power, 65 % front
//! brakes).
//!
//! - Planar: X, Y, yaw, forward and lateral speed, yaw rate. One slip angle
//!   per axle (the single track's), lagged by the tyre's relaxation length;
//!   each of the four tyres gets its own load, so load transfer costs axle
//!   grip through the tyre's load sensitivity, and left/right brake forces
//!   give a yaw moment.
//! - Load transfer from the accelerations (lagged by 10 ms, which also
//!   breaks the algebraic loop load -> force -> acceleration -> load): the
//!   share through the roll centre and the anti-dive/anti-squat geometry
//!   reaches the tyre at once; the rest pushes on the corner's sprung mass
//!   and reaches the tyre through the spring and damper, so roll and pitch
//!   respond with the body modes. They are no states: the body attitude
//!   the four corner heights imply, and the chassis frame's motion, are
//!   [`super::chassis`]'s.
//! - Quarter car per corner: sprung corner mass, wheel rate and damper,
//!   unsprung mass, tyre spring and damper that lifts off (no pull).
//! - Undriven front: rear-wheel drive, so the front hub sees no drive shaft
//!   torque (our suspension has none), only brake and rolling forces.
//!
//! Integration: RK4 at 0.5 ms; the stiffest modes (wheel hop near 17 Hz,
//! slip relaxation u/sigma <= 90 1/s) have lambda h < 0.1.

use super::road::{Contact, Road};
use super::tyre::{TyreForces, TyreParams};

/// [m/s2] gravity
pub const G: f64 = 9.81;
/// [deg/mm] road-wheel steer per rack travel: the mean of both wheels in
/// the rack sweep of PHYSICS.md T2 at +-10 mm, taken as linear
pub const STEER_PER_RACK_MM: f64 = 0.9927;

/// Wheel order in every per-wheel array.
pub const FL: usize = 0;
pub const FR: usize = 1;
pub const RL: usize = 2;
pub const RR: usize = 3;

/// Vehicle parameters (our assumptions: a light road-going sports car).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleParams {
    /// [kg] total mass including the wheels
    pub m: f64,
    /// [m] wheelbase; front and rear track
    pub wheelbase: f64,
    pub track_f: f64,
    pub track_r: f64,
    /// [-] share of the weight on the front axle
    pub front_share: f64,
    /// [m] CG height
    pub h_cg: f64,
    /// [kg m2] yaw inertia
    pub i_zz: f64,
    /// [kg] unsprung mass per wheel, front and rear
    pub m_uf: f64,
    pub m_ur: f64,
    /// [N/m] wheel rates; [N s/m] wheel dampers
    pub k_f: f64,
    pub k_r: f64,
    pub c_f: f64,
    pub c_r: f64,
    /// [N s/m] tyre vertical damping
    pub c_t: f64,
    /// [-] front share of the roll stiffness (springs plus anti-roll bars)
    pub roll_front: f64,
    /// [m] roll-centre heights front and rear
    pub h_rc_f: f64,
    pub h_rc_r: f64,
    /// [-] anti-dive (front) and anti-squat (rear) fractions
    pub anti_dive: f64,
    pub anti_squat: f64,
    /// [m2] drag and lift areas; [-] front share of the downforce
    pub cd_a: f64,
    pub cl_a: f64,
    pub aero_front: f64,
    /// [kg/m3] air density
    pub rho: f64,
    /// [W] drive power at the rear wheels
    pub p_max: f64,
    /// [-] front share of the brake force
    pub brake_front: f64,
    /// [m] tyre relaxation length (lateral)
    pub sigma_y: f64,
    /// [s] lag of the accelerations that drive the load transfer
    pub tau_transfer: f64,
    pub tyre: TyreParams,
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            m: 355.0,
            wheelbase: 1.68,
            track_f: 1.26,
            track_r: 1.22,
            front_share: 0.41,
            h_cg: 0.32,
            i_zz: 190.0,
            m_uf: 10.0,
            m_ur: 11.0,
            k_f: 38_000.0,
            k_r: 46_000.0,
            c_f: 1500.0,
            c_r: 1800.0,
            c_t: 100.0,
            roll_front: 0.55,
            h_rc_f: 0.05,
            h_rc_r: 0.08,
            anti_dive: 0.2,
            anti_squat: 0.3,
            cd_a: 1.1,
            cl_a: 2.2,
            aero_front: 0.40,
            rho: 1.2,
            p_max: 40_000.0,
            brake_front: 0.65,
            sigma_y: 0.25,
            tau_transfer: 0.01,
            tyre: TyreParams::default(),
        }
    }
}

impl VehicleParams {
    /// [m] CG to front axle and CG to rear axle
    pub fn a(&self) -> f64 {
        (1.0 - self.front_share) * self.wheelbase
    }
    pub fn b(&self) -> f64 {
        self.front_share * self.wheelbase
    }

    /// [N] static tyre loads at standstill on level ground, per wheel.
    pub fn static_loads(&self) -> [f64; 4] {
        let f = self.m * self.front_share * G / 2.0;
        let r = self.m * (1.0 - self.front_share) * G / 2.0;
        [f, f, r, r]
    }

    /// [kg] sprung mass over each corner
    fn sprung_corner(&self, i: usize) -> f64 {
        self.static_loads()[i] / G - self.unsprung(i)
    }
    fn unsprung(&self, i: usize) -> f64 {
        if i < RL {
            self.m_uf
        } else {
            self.m_ur
        }
    }
    fn rate(&self, i: usize) -> (f64, f64) {
        if i < RL {
            (self.k_f, self.c_f)
        } else {
            (self.k_r, self.c_r)
        }
    }
}

/// Number of states.
pub const N_STATES: usize = 27;

/// 0 X, 1 Y [m]; 2 psi [rad]; 3 u, 4 v [m/s] in the vehicle frame; 5 r
/// [rad/s]; 6, 7 lagged slip angles front, rear [rad]; 8, 9 lagged a_x, a_y
/// [m/s2]; 10 distance travelled [m]; 11..15 sprung corner heights,
/// 15..19 their rates; 19..23 wheel-centre heights, 23..27 their rates
/// (all from static, [m], [m/s]).
pub type State = [f64; N_STATES];

const X: usize = 0;
const Y: usize = 1;
const PSI: usize = 2;
pub(super) const U: usize = 3;
pub(super) const V: usize = 4;
pub(super) const R: usize = 5;
const ALPHA_F: usize = 6;
const ALPHA_R: usize = 7;
const AX: usize = 8;
const AY: usize = 9;
const DIST: usize = 10;
pub(super) const ZS: usize = 11;
pub(super) const WS: usize = 15;
const ZU: usize = 19;
const WU: usize = 23;

/// What the driver sets, held over one sample.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Inputs {
    /// [m] rack travel (+ steers left)
    pub s_rack: f64,
    /// [N] total longitudinal force asked of the tyres (+ drive, - brake)
    pub f_long: f64,
}

/// Everything an output sample needs, at one state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Snapshot {
    /// friction forces per tyre, tyre frame
    pub tyre: [TyreForces; 4],
    /// [N] vertical tyre loads
    pub f_z: [f64; 4],
    /// road contact per wheel
    pub road: [Contact; 4],
    /// [m/s2] accelerations in the vehicle frame
    pub a_x: f64,
    pub a_y: f64,
}

impl Snapshot {
    /// [N] contact-patch force on the tyre, tyre frame: friction plus the
    /// lean of the road's normal.
    pub fn contact_force(&self, i: usize) -> [f64; 3] {
        let f_z = self.f_z[i];
        [
            self.tyre[i].f_x - f_z * self.road[i].slope_x,
            self.tyre[i].f_y - f_z * self.road[i].slope_y,
            f_z,
        ]
    }
}

/// The vehicle: parameters plus the equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    pub p: VehicleParams,
}

/// [m/s] forward speed
pub fn speed(st: &State) -> f64 {
    st[U]
}
/// [m] CG position and [rad] yaw
pub fn pose(st: &State) -> (f64, f64, f64) {
    (st[X], st[Y], st[PSI])
}
/// [rad/s] yaw rate
pub fn yaw_rate(st: &State) -> f64 {
    st[R]
}

impl Vehicle {
    /// [rad] road-wheel steer of both front wheels at rack travel `s` [m].
    pub fn steer(s_rack: f64) -> f64 {
        (s_rack * 1e3 * STEER_PER_RACK_MM).to_radians()
    }

    /// Driving straight at `u0` [m/s] on level ground, every corner settled
    /// under its share of the downforce.
    pub fn initial_state(&self, u0: f64) -> State {
        let p = &self.p;
        let mut st = [0.0; N_STATES];
        st[U] = u0;
        let down = 0.5 * p.rho * p.cl_a * u0 * u0;
        for i in 0..4 {
            let f = self.downforce_share(i) * down;
            let (k, _) = p.rate(i);
            st[ZU + i] = -f / p.tyre.k_t;
            st[ZS + i] = st[ZU + i] - f / k;
        }
        st
    }

    fn downforce_share(&self, i: usize) -> f64 {
        if i < RL {
            self.p.aero_front / 2.0
        } else {
            (1.0 - self.p.aero_front) / 2.0
        }
    }

    /// [N] drag and rolling resistance at speed `u` [m/s] on level ground:
    /// what a driver's throttle must make up to hold the speed.
    pub fn resistance(&self, u: f64) -> f64 {
        let p = &self.p;
        let down = 0.5 * p.rho * p.cl_a * u * u;
        0.5 * p.rho * p.cd_a * u * u + p.tyre.f_r * (p.m * G + down)
    }

    /// Time derivative of the state, and the snapshot at it.
    pub fn derivatives(&self, st: &State, inp: &Inputs, road: &Road) -> (State, Snapshot) {
        let p = &self.p;
        let (a, b) = (p.a(), p.b());
        let u = st[U];
        let u_eff = u.max(1.0);
        let delta = Self::steer(inp.s_rack);

        // Road under each wheel (road coordinate = distance travelled).
        let s = st[DIST];
        let road_at = [
            road.left.contact(s + a),
            road.right.contact(s + a),
            road.left.contact(s - b),
            road.right.contact(s - b),
        ];

        // Loads: aero, load transfer (geometric share direct, the rest on
        // the sprung corner), quarter cars.
        let down = 0.5 * p.rho * p.cl_a * u * u;
        let lat_f = p.roll_front * p.m * st[AY] * p.h_cg / p.track_f;
        let lat_r = (1.0 - p.roll_front) * p.m * st[AY] * p.h_cg / p.track_r;
        let lon = p.m * st[AX] * p.h_cg / (2.0 * p.wheelbase);
        let mut f_z = [0.0; 4];
        let mut d = [0.0; N_STATES];
        let statics = p.static_loads();
        for i in 0..4 {
            let left = i == FL || i == RL;
            let front = i < RL;
            let (lat, geo_lat) = if front {
                (lat_f, p.h_rc_f / p.h_cg)
            } else {
                (lat_r, p.h_rc_r / p.h_cg)
            };
            let lat = if left { -lat } else { lat };
            let (lon, geo_lon) = if front {
                (-lon, p.anti_dive)
            } else {
                (lon, p.anti_squat)
            };
            let geo = lat * geo_lat + lon * geo_lon;
            let elastic =
                lat * (1.0 - geo_lat) + lon * (1.0 - geo_lon) + self.downforce_share(i) * down;
            let (k, c) = p.rate(i);
            let (m_s, m_u) = (p.sprung_corner(i), p.unsprung(i));
            let spring = -k * (st[ZS + i] - st[ZU + i]) - c * (st[WS + i] - st[WU + i]);
            let z_r_dot = road_at[i].slope_x * u;
            let tyre = (statics[i]
                + p.tyre.k_t * (road_at[i].z - st[ZU + i])
                + p.c_t * (z_r_dot - st[WU + i])
                + geo)
                .max(0.0);
            f_z[i] = tyre;
            d[ZS + i] = st[WS + i];
            d[WS + i] = (spring - elastic) / m_s;
            d[ZU + i] = st[WU + i];
            d[WU + i] = (tyre - statics[i] - spring - geo) / m_u;
        }

        // Tyres: brake split front/rear, drive on the rear within the power.
        let f_long = if inp.f_long >= 0.0 {
            inp.f_long.min(p.p_max / u_eff)
        } else {
            inp.f_long
        };
        let demand = |i: usize| {
            if f_long >= 0.0 {
                if i < RL {
                    0.0
                } else {
                    f_long / 2.0
                }
            } else if i < RL {
                f_long * p.brake_front / 2.0
            } else {
                f_long * (1.0 - p.brake_front) / 2.0
            }
        };
        let mut snap = Snapshot {
            f_z,
            road: road_at,
            ..Snapshot::default()
        };
        let (mut f_x, mut f_y, mut m_z) = (0.0, 0.0, 0.0);
        for i in 0..4 {
            let front = i < RL;
            let alpha = if front { st[ALPHA_F] } else { st[ALPHA_R] };
            snap.tyre[i] = p.tyre.forces(snap.f_z[i], alpha, demand(i), u);
            let [fx, fy, _] = snap.contact_force(i);
            let (sd, cd) = if front { delta.sin_cos() } else { (0.0, 1.0) };
            let (vx, vy) = (fx * cd - fy * sd, fx * sd + fy * cd);
            let x_arm = if front { a } else { -b };
            let half = if front { p.track_f } else { p.track_r } / 2.0;
            let y_arm = if i == FL || i == RL { half } else { -half };
            f_x += vx;
            f_y += vy;
            m_z += x_arm * vy - y_arm * vx;
        }
        f_x -= 0.5 * p.rho * p.cd_a * u * u.abs();
        snap.a_x = f_x / p.m;
        snap.a_y = f_y / p.m;

        let (sp, cp) = st[PSI].sin_cos();
        d[X] = u * cp - st[V] * sp;
        d[Y] = u * sp + st[V] * cp;
        d[PSI] = st[R];
        d[U] = snap.a_x + st[V] * st[R];
        d[V] = snap.a_y - u * st[R];
        d[R] = m_z / p.i_zz;
        let alpha_f = delta - (st[V] + a * st[R]).atan2(u_eff);
        let alpha_r = -(st[V] - b * st[R]).atan2(u_eff);
        d[ALPHA_F] = u_eff / p.sigma_y * (alpha_f - st[ALPHA_F]);
        d[ALPHA_R] = u_eff / p.sigma_y * (alpha_r - st[ALPHA_R]);
        d[AX] = (snap.a_x - st[AX]) / p.tau_transfer;
        d[AY] = (snap.a_y - st[AY]) / p.tau_transfer;
        d[DIST] = u;
        (d, snap)
    }

    /// One classical RK4 step of `h` [s] with the inputs held.
    pub fn rk4(&self, st: &mut State, inp: &Inputs, road: &Road, h: f64) {
        let add =
            |x: &State, k: &State, f: f64| -> State { std::array::from_fn(|i| x[i] + f * k[i]) };
        let k1 = self.derivatives(st, inp, road).0;
        let k2 = self.derivatives(&add(st, &k1, h / 2.0), inp, road).0;
        let k3 = self.derivatives(&add(st, &k2, h / 2.0), inp, road).0;
        let k4 = self.derivatives(&add(st, &k3, h), inp, road).0;
        for i in 0..N_STATES {
            st[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}
