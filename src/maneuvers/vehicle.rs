//! Full-vehicle model of A40-02 size: 14 mechanical DOF (chassis 6, four
//! wheel verticals, four wheel spins) plus 8 tyre relaxation states and the
//! 2 rack-actuator states.
//!
//! Model choices (documented here because they shape the loads):
//! - Planar motion (X, Y, yaw) of the whole car; heave, roll and pitch of the
//!   sprung mass with small angles. Roll and pitch centres at ground level:
//!   the whole load transfer `h * sum(F_tyre)` goes through the springs
//!   (no anti-dive, no anti-roll bar), using the total CG height so the
//!   steady load transfer equals the textbook `m a h / track`. Roll and
//!   pitch inertias are taken about the ground-level axes (parallel axis).
//! - Wheel masses move vertically against a linear wheel-rate spring and
//!   damper; the tyre is a vertical spring Cz and damper that can lift off.
//!   Front damping 1633 N s/m is the strut's c_D = 3300 N s/m times the
//!   motion ratio squared (0.7035^2); rear 1900 N s/m gives the same sprung
//!   damping ratio (about 0.5).
//! - Aero drag at CG height, downforce 50/50 at the axles.
//! - Rear-wheel drive through an open differential: torque
//!   `throttle * min(T_max, P_max / omega_rear)`; brakes 60 % front.
//! - Tyre slips with first-order relaxation in Pacejka's form
//!   `sigma dkappa'/dt = -V_sx - |V_x| kappa'`, which stays finite at
//!   standstill; below 0.5 m/s the |V_x| term is held at 0.5 m/s so the
//!   wheel-spin/tyre oscillator stays damped.
//!
//! Integration: classical RK4 at 0.5 ms (two sub-steps per 1 ms sample).
//! The stiffest modes are the wheel-spin/relaxation oscillator
//! (sqrt(K_x R^2 / (sigma I_w)) <= 350 rad/s), the slip relaxation at top
//! speed (tau = sigma/V >= 3.3 ms) and the smoothed brake friction
//! (T_b / (omega_eps I_w) = 2000 1/s); their lambda*h is <= 1, well inside
//! RK4's stability limit of 2.78 and accurate to 1e-4 per sample. A test
//! checks that halving h changes the hub loads by well under 1 %.

use super::road::{Road, Side};
use super::steering::{delta_left, delta_right};
use super::tyre::{Tyre, TyreForces, SIGMA_X, SIGMA_Y};

/// [m/s2] gravity
pub const G: f64 = 9.81;

/// Vehicle parameters (PHYSICS.md "Maneuver generator"; A = assumption).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleParams {
    /// [kg] total mass including the wheels
    pub m: f64,
    /// [m] wheelbase
    pub wheelbase: f64,
    /// [m] front and rear track
    pub track_f: f64,
    pub track_r: f64,
    /// [-] share of the weight on the front axle
    pub front_share: f64,
    /// [m] CG height (whole car)
    pub h_cg: f64,
    /// [kg m2] sprung-mass inertias about its CG
    pub i_xx: f64,
    pub i_yy: f64,
    pub i_zz: f64,
    /// [kg] unsprung mass per wheel, front and rear
    pub m_uf: f64,
    pub m_ur: f64,
    /// [N/m] wheel rates
    pub k_f: f64,
    pub k_r: f64,
    /// [N s/m] wheel dampers
    pub c_f: f64,
    pub c_r: f64,
    /// [N/m] tyre vertical stiffness
    pub c_z: f64,
    /// [N s/m] tyre vertical damping
    pub d_z: f64,
    /// [m2] drag and lift areas
    pub cd_a: f64,
    pub cl_a: f64,
    /// [-] share of the downforce on the front axle
    pub aero_front: f64,
    /// [kg/m3] air density
    pub rho: f64,
    /// [W] power at the wheels
    pub p_max: f64,
    /// [N m] drive torque limit at the rear axle (both wheels)
    pub t_drive_max: f64,
    /// [N m] brake torque per front wheel at full pedal
    pub t_brake_front: f64,
    /// [-] share of the brake torque on the front axle
    pub brake_front_share: f64,
    /// [kg m2] spin inertia of a front wheel and a rear wheel (with driveline)
    pub i_wf: f64,
    pub i_wr: f64,
    /// [Hz] natural frequency of the critically damped rack actuator
    pub rack_hz: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            m: 300.0,
            wheelbase: 1.575,
            track_f: 1.20,
            track_r: 1.18,
            front_share: 0.47,
            h_cg: 0.28,
            i_xx: 40.0,
            i_yy: 110.0,
            i_zz: 130.0,
            m_uf: 8.5,
            m_ur: 9.0,
            k_f: 43_400.0,
            k_r: 50_000.0,
            c_f: 1633.0,
            c_r: 1900.0,
            c_z: 98_900.0,
            d_z: 150.0,
            cd_a: 1.3,
            cl_a: 3.0,
            aero_front: 0.5,
            rho: 1.2,
            p_max: 26_000.0,
            t_drive_max: 600.0,
            t_brake_front: 500.0,
            brake_front_share: 0.6,
            i_wf: 0.25,
            i_wr: 0.40,
            rack_hz: 30.0,
        }
    }
}

/// Wheel order in every per-wheel array.
pub const FL: usize = 0;
pub const FR: usize = 1;
pub const RL: usize = 2;
pub const RR: usize = 3;

/// Number of states.
pub const N_STATES: usize = 35;

/// The state vector, named by index.
///
/// 0 X, 1 Y [m] CG position; 2 psi [rad] yaw; 3 u, 4 v [m/s] CG velocity in
/// the vehicle frame; 5 r [rad/s] yaw rate; 6 z [m] heave of the sprung
/// mass from static; 7 w [m/s]; 8 phi [rad] roll (+ = left side up);
/// 9 p; 10 theta [rad] pitch (+ = nose down); 11 q; 12..16 z_u [m]
/// wheel-centre heights from static; 16..20 w_u; 20..24 omega [rad/s] wheel
/// spins; 24..28 kappa' [-] lagged slip ratios; 28..32 alpha' [rad] lagged
/// slip angles; 32 s_rack [m], 33 its rate; 34 travelled distance [m].
pub type State = [f64; N_STATES];

// The body's states are visible to `chassis`, which turns them into the
// chassis-frame motion.
pub(super) const PSI: usize = 2;
pub(super) const U: usize = 3;
pub(super) const V: usize = 4;
pub(super) const R: usize = 5;
pub(super) const ZB: usize = 6;
pub(super) const WB: usize = 7;
pub(super) const PHI: usize = 8;
pub(super) const P: usize = 9;
pub(super) const THETA: usize = 10;
pub(super) const Q: usize = 11;
const ZU: usize = 12;
const WU: usize = 16;
const OMEGA: usize = 20;
const KAPPA: usize = 24;
const ALPHA: usize = 28;
const RACK: usize = 32;
const RACK_DOT: usize = 33;
const DIST: usize = 34;

/// Driver inputs, held over one 1 ms sample.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Inputs {
    /// [-] 0..1
    pub throttle: f64,
    /// [-] 0..1 brake pedal (1 = 500 N m per front wheel)
    pub brake: f64,
    /// [m] commanded rack travel (+ = rack to +y, steers left)
    pub s_rack: f64,
}

/// Where the wheels meet the road: the path point nearest to the CG at the
/// start of the sample and the path tangent there. Wheel i's road
/// coordinate is `s0 + (X_i - x0, Y_i - y0) . (tx, ty)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadFrame {
    /// [m] arc length of the reference point
    pub s0: f64,
    pub x0: f64,
    pub y0: f64,
    pub tx: f64,
    pub ty: f64,
}

/// Everything an output sample needs, evaluated at one state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Snapshot {
    /// tyre forces and moments per wheel, tyre frame
    pub tyre: [TyreForces; 4],
    /// [N] vertical tyre loads
    pub f_z: [f64; 4],
    /// [m] loaded radius (wheel centre above the road)
    pub r_loaded: [f64; 4],
    /// [rad] road-wheel steer angles
    pub delta: [f64; 4],
    /// [m/s2] longitudinal and lateral acceleration of the CG (vehicle frame)
    pub a_x: f64,
    pub a_y: f64,
}

/// The vehicle: parameters plus derived constants.
#[derive(Debug, Clone)]
pub struct Vehicle {
    pub p: VehicleParams,
    pub tyre: Tyre,
    /// [m] corner positions relative to the total CG
    x: [f64; 4],
    y: [f64; 4],
    /// [m] x of the sprung-mass CG relative to the total CG
    x_s: f64,
    m_s: f64,
    m_u: [f64; 4],
    k: [f64; 4],
    c: [f64; 4],
    i_w: [f64; 4],
    /// [N] static tyre loads and spring forces
    f_z0: [f64; 4],
    f_s0: [f64; 4],
    /// [kg m2] roll and pitch inertia about the ground-level axes, yaw of all
    i_roll: f64,
    i_pitch: f64,
    i_yaw: f64,
    h_s: f64,
}

impl Vehicle {
    pub fn new(p: VehicleParams) -> Self {
        let a = p.wheelbase * (1.0 - p.front_share);
        let b = p.wheelbase - a;
        let x = [a, a, -b, -b];
        let y = [
            p.track_f / 2.0,
            -p.track_f / 2.0,
            p.track_r / 2.0,
            -p.track_r / 2.0,
        ];
        let m_u = [p.m_uf, p.m_uf, p.m_ur, p.m_ur];
        let m_s = p.m - m_u.iter().sum::<f64>();
        let x_s = -(0..4).map(|i| m_u[i] * x[i]).sum::<f64>() / m_s;
        let f_axle = [
            p.front_share,
            p.front_share,
            1.0 - p.front_share,
            1.0 - p.front_share,
        ];
        let f_z0: [f64; 4] = std::array::from_fn(|i| f_axle[i] * p.m * G / 2.0);
        let f_s0: [f64; 4] = std::array::from_fn(|i| f_z0[i] - m_u[i] * G);
        let r_static = p.r0_loaded(f_z0[FL]);
        let h_s = (p.m * p.h_cg - m_u.iter().sum::<f64>() * r_static) / m_s;
        let i_yaw = p.i_zz
            + (0..4)
                .map(|i| m_u[i] * (x[i] * x[i] + y[i] * y[i]))
                .sum::<f64>();
        Vehicle {
            p,
            tyre: Tyre::default(),
            x,
            y,
            x_s,
            m_s,
            m_u,
            k: [p.k_f, p.k_f, p.k_r, p.k_r],
            c: [p.c_f, p.c_f, p.c_r, p.c_r],
            i_w: [p.i_wf, p.i_wf, p.i_wr, p.i_wr],
            f_z0,
            f_s0,
            i_roll: p.i_xx + m_s * h_s * h_s,
            i_pitch: p.i_yy + m_s * h_s * h_s,
            i_yaw,
            h_s,
        }
    }

    /// Where the chassis origin sits on the sprung body, as
    /// `(x_pivot, x_origin)` [m]: the roll/pitch pivot (on the ground below
    /// the sprung CG, the point the roll and pitch equations take moments
    /// about) from the total CG, and the origin (front-axle centre on the
    /// ground) from that pivot, both along the vehicle's x at design.
    pub(super) fn chassis_origin(&self) -> (f64, f64) {
        (self.x_s, self.x[FL] - self.x_s)
    }

    /// [N] static vertical tyre loads (FL, FR, RL, RR).
    pub fn static_loads(&self) -> [f64; 4] {
        self.f_z0
    }

    /// A state on a flat road at `(x, y)`, heading `psi`, moving straight
    /// ahead at `speed` [m/s] with free-rolling wheels, the suspension and
    /// tyres already compressed by the downforce at that speed (so events
    /// starting at speed begin in equilibrium).
    pub fn initial_state(&self, x: f64, y: f64, psi: f64, speed: f64) -> State {
        let p = &self.p;
        let mut s = [0.0; N_STATES];
        s[0] = x;
        s[1] = y;
        s[PSI] = psi;
        s[U] = speed;
        let lift = 0.5 * p.rho * p.cl_a * speed * speed;
        let per_wheel = [
            0.5 * lift * p.aero_front,
            0.5 * lift * p.aero_front,
            0.5 * lift * (1.0 - p.aero_front),
            0.5 * lift * (1.0 - p.aero_front),
        ];
        // Corner body heights: tyre deflection plus spring compression.
        let zc: [f64; 4] = std::array::from_fn(|i| {
            s[ZU + i] = -per_wheel[i] / p.c_z;
            s[ZU + i] - per_wheel[i] / self.k[i]
        });
        // Heave and pitch through the front and rear corner heights.
        let (xf, xr) = (self.x[FL] - self.x_s, self.x[RL] - self.x_s);
        s[THETA] = -(zc[FL] - zc[RL]) / (xf - xr);
        s[ZB] = zc[FL] + xf * s[THETA];
        for i in 0..4 {
            let f_z = self.f_z0[i] + per_wheel[i];
            s[OMEGA + i] = speed / p.r_effective(f_z);
        }
        s
    }

    /// Derivative of the state and the snapshot at that state.
    pub fn derivatives(
        &self,
        st: &State,
        inp: &Inputs,
        road: &Road,
        frame: &RoadFrame,
    ) -> (State, Snapshot) {
        let p = &self.p;
        let mut d = [0.0; N_STATES];
        let (u, v, r) = (st[U], st[V], st[R]);
        let (cpsi, spsi) = (st[PSI].cos(), st[PSI].sin());

        // Steering: rack actuator, road-wheel angles from the T2 map.
        let wn = 2.0 * std::f64::consts::PI * p.rack_hz;
        d[RACK] = st[RACK_DOT];
        d[RACK_DOT] = wn * wn * (inp.s_rack - st[RACK]) - 2.0 * wn * st[RACK_DOT];
        let delta = [delta_left(st[RACK]), delta_right(st[RACK]), 0.0, 0.0];

        // Powertrain and brakes.
        let omega_rear = 0.5 * (st[OMEGA + RL] + st[OMEGA + RR]);
        let t_avail = p.t_drive_max.min(p.p_max / omega_rear.abs().max(1e-3));
        let t_drive = inp.throttle.clamp(0.0, 1.0) * t_avail;
        let t_brake_f = inp.brake.clamp(0.0, 1.0) * p.t_brake_front;
        let t_brake_r = t_brake_f * (1.0 - p.brake_front_share) / p.brake_front_share;
        let drive = [0.0, 0.0, 0.5 * t_drive, 0.5 * t_drive];
        let brake = [t_brake_f, t_brake_f, t_brake_r, t_brake_r];

        let mut snap = Snapshot {
            delta,
            ..Snapshot::default()
        };
        let (mut fx_sum, mut fy_sum, mut mz_sum) = (0.0, 0.0, 0.0);
        let mut f_s = [0.0; 4];
        let mut slope_sum = 0.0;
        for i in 0..4 {
            // Corner body height (small angles) and rate.
            let xr = self.x[i] - self.x_s;
            let zc = st[ZB] + self.y[i] * st[PHI] - xr * st[THETA];
            let wc = st[WB] + self.y[i] * st[P] - xr * st[Q];
            f_s[i] = self.f_s0[i] + self.k[i] * (st[ZU + i] - zc) + self.c[i] * (st[WU + i] - wc);

            // Road under the wheel.
            let wx = st[0] + self.x[i] * cpsi - self.y[i] * spsi;
            let wy = st[1] + self.x[i] * spsi + self.y[i] * cpsi;
            let s_i = frame.s0 + (wx - frame.x0) * frame.tx + (wy - frame.y0) * frame.ty;
            let side = if i % 2 == 0 { Side::Left } else { Side::Right };
            let (z_road, slope) = road.height(side, s_i);
            slope_sum += slope;

            // Wheel velocities in the tyre frame.
            let vx = u - r * self.y[i];
            let vy = v + r * self.x[i];
            let (sd, cd) = delta[i].sin_cos();
            let vcx = vx * cd + vy * sd;
            let vcy = -vx * sd + vy * cd;

            // Vertical tyre force (deflection from the static one).
            let defl0 = self.f_z0[i] / p.c_z;
            let defl = defl0 + z_road - st[ZU + i];
            let defl_rate = slope * vcx - st[WU + i];
            let f_z = (p.c_z * defl + p.d_z * defl_rate).max(0.0);
            let r_l = p.tyre_r0() - defl.max(0.0);
            // Effective rolling radius: a third of the deflection (Pacejka),
            // so rolling over bumps does not fake large slip.
            let r_e = p.tyre_r0() - defl.max(0.0) / 3.0;

            // Slip relaxation.
            let v_sx = vcx - st[OMEGA + i] * r_e;
            let v_damp = vcx.abs().max(0.5);
            d[KAPPA + i] = (-v_sx - v_damp * st[KAPPA + i]) / SIGMA_X;
            d[ALPHA + i] = (-vcy - v_damp * st[ALPHA + i]) / SIGMA_Y;
            let tf = self
                .tyre
                .forces(st[KAPPA + i], st[ALPHA + i], f_z, st[OMEGA + i]);

            // Wheel spin.
            let t_b = brake[i] * (st[OMEGA + i] / 1.0).tanh();
            d[OMEGA + i] = (drive[i] - t_b - tf.f_x * r_l + tf.m_y) / self.i_w[i];

            // Wheel vertical.
            d[ZU + i] = st[WU + i];
            d[WU + i] = (f_z - f_s[i] - self.m_u[i] * G) / self.m_u[i];

            // Tyre forces into the vehicle frame.
            let fxv = tf.f_x * cd - tf.f_y * sd;
            let fyv = tf.f_x * sd + tf.f_y * cd;
            fx_sum += fxv;
            fy_sum += fyv;
            mz_sum += self.x[i] * fyv - self.y[i] * fxv + tf.m_z;

            snap.tyre[i] = tf;
            snap.f_z[i] = f_z;
            snap.r_loaded[i] = r_l;
        }

        // Aero and grade.
        let q_dyn = 0.5 * p.rho * u * u;
        let drag = q_dyn * p.cd_a * u.signum();
        let lift = q_dyn * p.cl_a;
        let grade = p.m * G * 0.25 * slope_sum;

        // Planar motion.
        let a_x = (fx_sum - drag - grade) / p.m;
        let a_y = fy_sum / p.m;
        d[0] = u * cpsi - v * spsi;
        d[1] = u * spsi + v * cpsi;
        d[2] = r;
        d[U] = a_x + v * r;
        d[V] = a_y - u * r;
        d[R] = mz_sum / self.i_yaw;
        d[DIST] = u;

        // Sprung heave, roll, pitch.
        let h = p.h_cg;
        let fs_total: f64 = f_s.iter().sum();
        let roll_springs: f64 = (0..4).map(|i| self.y[i] * f_s[i]).sum();
        let pitch_springs: f64 = (0..4).map(|i| (self.x[i] - self.x_s) * f_s[i]).sum();
        let (xf, xr) = (self.x[FL] - self.x_s, self.x[RL] - self.x_s);
        let lift_f = lift * p.aero_front;
        let lift_r = lift - lift_f;
        let msg = self.m_s * G * self.h_s;
        d[ZB] = st[WB];
        d[WB] = (fs_total - lift - self.m_s * G) / self.m_s;
        d[PHI] = st[P];
        d[P] = (roll_springs + h * fy_sum + msg * st[PHI]) / self.i_roll;
        d[THETA] = st[Q];
        d[Q] = (-pitch_springs - h * fx_sum + xf * lift_f + xr * lift_r + msg * st[THETA])
            / self.i_pitch;

        snap.a_x = a_x;
        snap.a_y = a_y;
        (d, snap)
    }

    /// One RK4 step of length `h` [s].
    pub fn rk4(&self, st: &mut State, inp: &Inputs, road: &Road, frame: &RoadFrame, h: f64) {
        let add =
            |a: &State, k: &State, f: f64| -> State { std::array::from_fn(|j| a[j] + f * k[j]) };
        let (k1, _) = self.derivatives(st, inp, road, frame);
        let (k2, _) = self.derivatives(&add(st, &k1, 0.5 * h), inp, road, frame);
        let (k3, _) = self.derivatives(&add(st, &k2, 0.5 * h), inp, road, frame);
        let (k4, _) = self.derivatives(&add(st, &k3, h), inp, road, frame);
        for j in 0..N_STATES {
            st[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
}

impl VehicleParams {
    /// [m] unloaded tyre radius
    pub fn tyre_r0(&self) -> f64 {
        super::tyre::MfCoefficients::A40_02.r0
    }

    /// [m] loaded radius at vertical load `f_z` [N]
    pub fn r0_loaded(&self, f_z: f64) -> f64 {
        self.tyre_r0() - f_z / self.c_z
    }

    /// [m] effective rolling radius at vertical load `f_z` [N]
    pub fn r_effective(&self, f_z: f64) -> f64 {
        self.tyre_r0() - f_z / self.c_z / 3.0
    }
}

/// Read the named states (for drivers, plots and tests).
pub mod states {
    use super::*;
    /// [m] CG position
    pub fn position(s: &State) -> (f64, f64) {
        (s[0], s[1])
    }
    /// [rad] yaw angle
    pub fn yaw(s: &State) -> f64 {
        s[PSI]
    }
    /// [m/s] forward speed
    pub fn speed(s: &State) -> f64 {
        s[U]
    }
    /// [m/s] lateral velocity
    pub fn lateral_speed(s: &State) -> f64 {
        s[V]
    }
    /// [rad/s] yaw rate
    pub fn yaw_rate(s: &State) -> f64 {
        s[R]
    }
    /// [rad/s] wheel spin rates
    pub fn wheel_spin(s: &State) -> [f64; 4] {
        [s[OMEGA], s[OMEGA + 1], s[OMEGA + 2], s[OMEGA + 3]]
    }
    /// [m] travelled distance
    pub fn distance(s: &State) -> f64 {
        s[DIST]
    }
    /// [m] actual rack travel
    pub fn rack(s: &State) -> f64 {
        s[RACK]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_state_at_speed_is_in_vertical_equilibrium_with_the_downforce() {
        let v = Vehicle::new(VehicleParams::default());
        let st = v.initial_state(0.0, 0.0, 0.0, 100.0 / 3.6);
        let (d, snap) = v.derivatives(
            &st,
            &Inputs::default(),
            &Road::flat(),
            &RoadFrame {
                s0: 0.0,
                x0: 0.0,
                y0: 0.0,
                tx: 1.0,
                ty: 0.0,
            },
        );
        // Residual accelerations [m/s2, rad/s2]: only the tiny gravity
        // moment of the static pitch angle (m_s g h_s theta) is left out.
        for j in [WB, P, Q, WU, WU + 1, WU + 2, WU + 3] {
            assert!(d[j].abs() < 1e-2, "state {j}: {}", d[j]);
        }
        // Downforce 0.5 rho ClA v^2 = 1389 N, a quarter on each front wheel.
        let lift = 0.5 * 1.2 * 3.0 * (100.0_f64 / 3.6).powi(2);
        assert!(
            (snap.f_z[FL] - (691.6 + 0.25 * lift)).abs() < 0.1,
            "{}",
            snap.f_z[FL]
        );
    }
}
