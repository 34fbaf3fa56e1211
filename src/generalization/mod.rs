//! Generalization suite: a second, independent source of front-left hub
//! loads that the trainer never sees, to tell how far a surrogate trained on
//! [`crate::maneuvers`] carries beyond it.
//!
//! Built differently on purpose: another car ([`vehicle`]: single track with
//! load transfer and quarter cars, heavier, longer, higher CG, rear-heavy),
//! another tyre law ([`tyre`]: brush with a friction ellipse, not the Magic
//! Formula), another driver ([`driver`]: open-loop programs and a yaw-rate
//! tracker, not pure pursuit), other roads ([`road`]: ISO 8608 class C and
//! D by shaped noise, cleats, potholes, a kerb) and other events
//! ([`events`]). Shared with the generator only what is generic: the CSV
//! layout ([`crate::data::MANEUVER_HEADER`]), the thesis' 30 Hz output
//! filter ([`crate::maneuvers::filter::LowPass`]) and the Euler-angle
//! kinematics of the chassis motion ([`chassis`]), which
//! [`Event::write_csv_with_chassis_motion`] appends as the corner FMUs'
//! body-motion inputs ([`crate::data::CHASSIS_MOTION_HEADER`]).
//!
//! The loads stay in the physical envelope the 12 events exercise (each
//! channel within 1.3 times their range, [`ENVELOPE`]) but in combinations
//! they do not contain. Deterministic for a seed.
//!
//! Not for training: nothing here is tuned to what a network finds easy.

pub mod chassis;
pub mod driver;
pub mod events;
#[cfg(feature = "cli")]
pub mod plots;
pub mod road;
pub mod tyre;
pub mod vehicle;

pub use events::EVENTS;

use crate::data::{
    first_non_finite, first_non_finite_chassis, write_maneuver, DataError, SAMPLE_TIME,
};
use crate::maneuvers::filter::LowPass;
use std::path::{Path, PathBuf};
use vehicle::{Vehicle, VehicleParams, FL};

/// [-] default seed of the suite's random roads and programs
pub const DEFAULT_SEED: u64 = 8608;
/// [-] RK4 sub-steps per 1 ms sample
pub const SUBSTEPS: usize = 2;

/// Per channel (F_wc_x, F_wc_y, F_wc_z [N], M_wc_x, M_wc_y, M_wc_z [N m],
/// s_rack [m]) the lowest and highest value a hub load may take: the range
/// of the 12 events (`wishbone maneuvers`, seed 2024: F_x -1556..150,
/// F_y -1795..955, F_z 0..1911, M_x -342..189, M_y -33..295, M_z -32..74,
/// s_rack +-15.1 mm) widened by 30 %. Loads beyond it are clipped — the
/// suspension and the surrogate are specified for this envelope.
pub const ENVELOPE: [(f64, f64); 7] = [
    (-2023.0, 196.0),
    (-2334.0, 1241.0),
    (0.0, 2484.0),
    (-444.0, 245.0),
    (-42.5, 384.0),
    (-42.2, 96.2),
    (-19.58e-3, 19.58e-3),
];

/// A generator failure.
#[derive(Debug, thiserror::Error)]
pub enum SuiteError {
    #[error("unknown event `{0}`; known events: {known}", known = EVENTS.join(", "))]
    UnknownEvent(String),
    #[error("event `{name}`: the simulation diverged at t = {time} s (`{channel}` is not finite)")]
    Diverged {
        name: String,
        time: f64,
        channel: &'static str,
    },
    #[error(transparent)]
    Data(#[from] DataError),
}

/// One generated event: the CSV columns and a trace for plots and checks.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Event {
    pub name: String,
    pub seed: u64,
    /// [s]
    pub time: Vec<f64>,
    /// front-left hub loads in frame C, clipped to the envelope, filtered
    pub hub: [Vec<f64>; 6],
    /// [m] rack travel
    pub s_rack: Vec<f64>,
    /// chassis-frame motion `f_ch`, `w_ch`, `dw_ch` (the order of
    /// [`crate::data::CHASSIS_MOTION_HEADER`]) from the state and its
    /// derivative under the sample's inputs ([`chassis::chassis_motion`]).
    /// Not filtered: it is the body's exact motion, which a model
    /// integrating it must find again. `dw_ch` is the derivative at the
    /// sample instant, so it steps where the car's forces do: at every
    /// sample with the held driver inputs (about 2e-3 rad/s2 in yaw in the
    /// slalom), and on the road events where the slope of the profile
    /// under a tyre steps (it is linear between grid points and enters the
    /// contact force as -F_z dz/dx): a difference of `w_ch` samples across
    /// a step misses about half of it (yaw in potholes_40: 3.8 of the
    /// 7.5 rad/s2 peak).
    pub chassis: [Vec<f64>; 9],
    /// [m] CG path; [rad] yaw; [m/s] speed; [m/s2] accelerations
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub psi: Vec<f64>,
    pub speed: Vec<f64>,
    pub a_x: Vec<f64>,
    pub a_y: Vec<f64>,
    /// [deg] steering-wheel angle
    pub wheel: Vec<f64>,
    /// [N] front-left tyre load before clipping and filtering
    pub f_z_fl: Vec<f64>,
    /// [-] front-left friction-ellipse use (<= 1)
    pub ellipse_fl: Vec<f64>,
    /// samples in which some front-left load hit the envelope
    pub clipped: usize,
}

/// Generate event `name` (one of [`EVENTS`]) with `seed`.
pub fn generate(name: &str, seed: u64) -> Result<Event, SuiteError> {
    let plan =
        events::plan(name, seed).ok_or_else(|| SuiteError::UnknownEvent(name.to_string()))?;
    let event = run(
        name,
        seed,
        plan,
        &Vehicle {
            p: VehicleParams::default(),
        },
    );
    check_finite(&event)?;
    Ok(event)
}

/// Run a plan for its duration.
fn run(name: &str, seed: u64, plan: events::Plan, car: &Vehicle) -> Event {
    let events::Plan {
        v0,
        road,
        mut driver,
        duration,
    } = plan;
    let h = SAMPLE_TIME / SUBSTEPS as f64;
    let mut st = car.initial_state(v0);
    let mut filters = [LowPass::new(SAMPLE_TIME); 6];
    let mut ev = Event {
        name: name.to_string(),
        seed,
        ..Event::default()
    };
    let samples = (duration / SAMPLE_TIME).round() as u64;
    for k in 0..=samples {
        // k / 1000 is the double nearest to the sample time.
        let t = k as f64 / 1000.0;
        let action = driver.act(t, SAMPLE_TIME, &st, car);
        let (deriv, snap) = car.derivatives(&st, &action.inputs, &road);
        let (loads, clipped) = hub_loads(&snap, car);
        for (c, f) in filters.iter_mut().enumerate() {
            ev.hub[c].push(f.step(loads[c]));
        }
        ev.clipped += usize::from(clipped);
        let (x, y, psi) = vehicle::pose(&st);
        ev.time.push(t);
        ev.s_rack.push(action.inputs.s_rack);
        let motion = chassis::chassis_motion(car, &st, &deriv);
        for (column, value) in ev.chassis.iter_mut().zip(motion) {
            column.push(value);
        }
        ev.x.push(x);
        ev.y.push(y);
        ev.psi.push(psi);
        ev.speed.push(vehicle::speed(&st));
        ev.a_x.push(snap.a_x);
        ev.a_y.push(snap.a_y);
        ev.wheel.push(action.wheel);
        ev.f_z_fl.push(snap.f_z[FL]);
        ev.ellipse_fl.push(snap.tyre[FL].ellipse);
        if k < samples {
            for _ in 0..SUBSTEPS {
                car.rk4(&mut st, &action.inputs, &road, h);
            }
        }
    }
    ev
}

/// The front-left hub loads in frame C, and whether the envelope clipped
/// one. Frame C turns with the steer, so the tyre-frame forces are its
/// components; the contact point lies the loaded radius below the wheel
/// centre, so `M = M_tyre + r_cp x F`: `M_x = r F_y`, `M_y = -r F_x`,
/// `M_z` the aligning torque. The brake torque is internal to the
/// carrier (wheel and carrier are one body) and is not added. Forces are
/// clipped before the moments are taken, so the moments stay consistent.
fn hub_loads(snap: &vehicle::Snapshot, car: &Vehicle) -> ([f64; 6], bool) {
    let mut clipped = false;
    let mut clip = |c: usize, v: f64| {
        let (lo, hi) = ENVELOPE[c];
        let w = v.clamp(lo, hi);
        clipped |= w != v;
        w
    };
    let [fx, fy, fz] = snap.contact_force(FL);
    let (fx, fy, fz) = (clip(0, fx), clip(1, fy), clip(2, fz));
    let r = car.p.tyre.loaded_radius(fz);
    let m = [
        clip(3, r * fy),
        clip(4, -r * fx),
        clip(5, snap.tyre[FL].m_z),
    ];
    ([fx, fy, fz, m[0], m[1], m[2]], clipped)
}

/// Refuse an event with a non-finite load, rack or chassis-motion value,
/// naming where.
fn check_finite(ev: &Event) -> Result<(), SuiteError> {
    match first_non_finite(&ev.hub, &ev.s_rack).or_else(|| first_non_finite_chassis(&ev.chassis)) {
        Some((i, channel)) => Err(SuiteError::Diverged {
            name: ev.name.clone(),
            time: ev.time[i],
            channel,
        }),
        None => Ok(()),
    }
}

impl Event {
    /// Write `<dir>/<name>.csv` (the maneuver layout) and return its path.
    pub fn write_csv(&self, dir: &Path) -> Result<PathBuf, SuiteError> {
        self.write(dir, None)
    }

    /// [`Self::write_csv`] with the chassis motion appended after `s_rack`.
    pub fn write_csv_with_chassis_motion(&self, dir: &Path) -> Result<PathBuf, SuiteError> {
        self.write(dir, Some(&self.chassis))
    }

    fn write(&self, dir: &Path, chassis: Option<&[Vec<f64>; 9]>) -> Result<PathBuf, SuiteError> {
        let path = dir.join(format!("{}.csv", self.name));
        write_maneuver(&path, &self.time, &self.hub, &self.s_rack, chassis)?;
        Ok(path)
    }
}
