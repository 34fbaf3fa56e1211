//! The event loop: vehicle, driver and road stepped together at 1 ms (RK4
//! sub-steps inside), recording the hub loads of both front wheels, the
//! chassis motion and the trace for plots.

use super::chassis::chassis_motion;
use super::driver::{Driver, Sensed};
use super::filter::{ramp_in, LowPass};
use super::hub::{hub_loads, HubLoads};
use super::road::Road;
use super::track::{Path, PATH_STEP};
use super::vehicle::{states, Inputs, RoadFrame, Snapshot, Vehicle, FL, FR, RL, RR};
use crate::data::SAMPLE_TIME;

/// [-] RK4 sub-steps per 1 ms sample (h = 0.5 ms)
pub const SUBSTEPS: usize = 2;

/// When an event ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop {
    /// after this time [s]
    Time(f64),
    /// when the speed falls below `v` [m/s] after `t_min` [s], or at `t_max`
    SpeedBelow { v: f64, t_min: f64, t_max: f64 },
    /// when the nearest path sample is within `margin` [m] of the path's
    /// end, or at `t_max`
    PathEnd { margin: f64, t_max: f64 },
}

/// An event, fully specified.
#[derive(Debug, Clone)]
pub struct Plan {
    pub path: Path,
    /// [m/s] speed profile along `path` (used by `Longitudinal::Profile`)
    pub profile: Vec<f64>,
    pub road: Road,
    /// [m/s] initial speed
    pub v0: f64,
    pub driver: Driver,
    pub stop: Stop,
    /// [s] RK4 step (SAMPLE_TIME / SUBSTEPS unless a test asks otherwise)
    pub h: f64,
}

/// What an event produced, one entry per 1 ms sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Record {
    /// [s]
    pub time: Vec<f64>,
    /// front-left hub loads in frame C, low-pass filtered and ramped in
    pub hub_fl: [Vec<f64>; 6],
    /// front-right hub loads, same treatment (for the mirror check)
    pub hub_fr: [Vec<f64>; 6],
    /// rear-left hub loads, same treatment (for a rear axle's model)
    pub hub_rl: [Vec<f64>; 6],
    /// [m] rack command
    pub s_rack: Vec<f64>,
    /// chassis-frame motion `f_ch`, `w_ch`, `dw_ch` (the order of
    /// [`crate::data::CHASSIS_MOTION_HEADER`]) from the state and its
    /// derivative at the sample ([`chassis_motion`]). Neither filtered nor
    /// ramped in: it is the body's exact motion, and a ramped specific
    /// force would be a car in partial free fall.
    pub chassis: [Vec<f64>; 9],
    /// [m] CG path
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// [rad] yaw
    pub psi: Vec<f64>,
    /// [m/s] forward speed
    pub speed: Vec<f64>,
    /// [m/s2] longitudinal and lateral acceleration
    pub a_x: Vec<f64>,
    pub a_y: Vec<f64>,
    /// [deg] steering-wheel angle (rack command / 0.25 mm)
    pub steering_wheel: Vec<f64>,
    /// [-] throttle and brake pedal
    pub throttle: Vec<f64>,
    pub brake: Vec<f64>,
    /// [m] arc length of the nearest path sample
    pub path_s: Vec<f64>,
    /// [N] vertical loads of all four tyres (unfiltered)
    pub f_z: [Vec<f64>; 4],
    /// [rad/s] wheel spins
    pub omega: [Vec<f64>; 4],
}

/// Run a plan to its stop condition.
pub fn run(plan: Plan, vehicle: &Vehicle) -> Record {
    let Plan {
        path,
        profile,
        road,
        v0,
        mut driver,
        stop,
        h,
    } = plan;
    let heading0 = (path.y[1] - path.y[0]).atan2(path.x[1] - path.x[0]);
    let mut st = vehicle.initial_state(path.x[0], path.y[0], heading0, v0);
    let substeps = (SAMPLE_TIME / h).round() as usize;
    let mut rec = Record::default();
    let mut lp_fl = [LowPass::new(SAMPLE_TIME); 6];
    let mut lp_fr = [LowPass::new(SAMPLE_TIME); 6];
    let mut lp_rl = [LowPass::new(SAMPLE_TIME); 6];
    let mut frame = road_frame(&path, 0);
    let (mut deriv, mut snap) = vehicle.derivatives(&st, &Inputs::default(), &road, &frame);
    let mut k: u64 = 0;
    loop {
        // k / 1000 is the double nearest to the sample time, so the CSV
        // shows 0.001, 0.002, ... exactly.
        let t = k as f64 / 1000.0;
        let (x, y) = states::position(&st);
        driver.track(&path, x, y);
        frame = road_frame(&path, driver.index);
        let spin = states::wheel_spin(&st);
        let sensed = Sensed {
            t,
            x,
            y,
            psi: states::yaw(&st),
            u: states::speed(&st),
            a_x: snap.a_x,
            a_y: snap.a_y,
            omega_rear: [spin[RL], spin[RR]],
        };
        let inputs = driver.act(&sensed, &path, &profile);
        record(
            &mut rec,
            t,
            &st,
            &snap,
            &chassis_motion(vehicle, &st, &deriv),
            &inputs,
            &mut [&mut lp_fl, &mut lp_fr, &mut lp_rl],
            driver.index,
        );

        let done = match stop {
            Stop::Time(t_end) => t >= t_end - 0.5 * SAMPLE_TIME,
            Stop::SpeedBelow { v, t_min, t_max } => {
                (t > t_min && sensed.u < v) || t >= t_max - 0.5 * SAMPLE_TIME
            }
            Stop::PathEnd { margin, t_max } => {
                path.length() - driver.index as f64 * PATH_STEP < margin
                    || t >= t_max - 0.5 * SAMPLE_TIME
            }
        };
        if done {
            break;
        }
        for _ in 0..substeps {
            vehicle.rk4(&mut st, &inputs, &road, &frame, h);
        }
        (deriv, snap) = vehicle.derivatives(&st, &inputs, &road, &frame);
        k += 1;
    }
    rec
}

/// The road frame at path sample `i`.
fn road_frame(path: &Path, i: usize) -> RoadFrame {
    let n = path.x.len();
    let (a, b) = if i + 1 < n { (i, i + 1) } else { (i - 1, i) };
    let (dx, dy) = (path.x[b] - path.x[a], path.y[b] - path.y[a]);
    let len = (dx * dx + dy * dy).sqrt();
    RoadFrame {
        s0: i as f64 * PATH_STEP,
        x0: path.x[i],
        y0: path.y[i],
        tx: dx / len,
        ty: dy / len,
    }
}

#[allow(clippy::too_many_arguments)]
fn record(
    rec: &mut Record,
    t: f64,
    st: &super::vehicle::State,
    snap: &Snapshot,
    chassis: &[f64; 9],
    inputs: &Inputs,
    [lp_fl, lp_fr, lp_rl]: &mut [&mut [LowPass; 6]; 3],
    index: usize,
) {
    let w = ramp_in(t);
    let fl: HubLoads = hub_loads(&snap.tyre[FL], snap.f_z[FL], snap.r_loaded[FL]);
    let fr: HubLoads = hub_loads(&snap.tyre[FR], snap.f_z[FR], snap.r_loaded[FR]);
    let rl: HubLoads = hub_loads(&snap.tyre[RL], snap.f_z[RL], snap.r_loaded[RL]);
    for c in 0..6 {
        rec.hub_fl[c].push(w * lp_fl[c].step(fl[c]));
        rec.hub_fr[c].push(w * lp_fr[c].step(fr[c]));
        rec.hub_rl[c].push(w * lp_rl[c].step(rl[c]));
    }
    let (x, y) = states::position(st);
    rec.time.push(t);
    rec.s_rack.push(inputs.s_rack);
    for (column, value) in rec.chassis.iter_mut().zip(chassis) {
        column.push(*value);
    }
    rec.x.push(x);
    rec.y.push(y);
    rec.psi.push(states::yaw(st));
    rec.speed.push(states::speed(st));
    rec.a_x.push(snap.a_x);
    rec.a_y.push(snap.a_y);
    rec.steering_wheel
        .push(inputs.s_rack / super::steering::RACK_PER_DEG);
    rec.throttle.push(inputs.throttle);
    rec.brake.push(inputs.brake);
    rec.path_s.push(index as f64 * PATH_STEP);
    let spin = states::wheel_spin(st);
    for (i, w) in spin.iter().enumerate() {
        rec.f_z[i].push(snap.f_z[i]);
        rec.omega[i].push(*w);
    }
}
