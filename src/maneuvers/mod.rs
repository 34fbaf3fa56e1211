//! Maneuver generator: a full vehicle of A40-02 size with Magic Formula
//! tyres, a driver and roads, producing the front-left wheel-hub loads of the
//! thesis' 12 events (PHYSICS.md "Maneuver generator").
//!
//! Not for: the suspension itself (see [`crate::physics`]); here the
//! suspension is a wheel-rate spring and damper per corner.
//!
//! Entry point: [`generate`] runs one event; [`Maneuver::write_csv`] writes
//! `<dir>/<name>.csv` with [`crate::data::MANEUVER_HEADER`], and
//! [`Maneuver::write_csv_with_chassis_motion`] adds the chassis motion
//! ([`crate::data::CHASSIS_MOTION_HEADER`], see [`chassis`]).

pub mod chassis;
pub mod driver;
pub mod events;
pub mod filter;
pub mod hub;
#[cfg(feature = "cli")]
pub mod plots;
pub mod road;
pub mod sim;
pub mod steering;
pub mod track;
pub mod tyre;
pub mod vehicle;

pub use events::EVENTS;
pub use sim::Record;

use crate::data::{first_non_finite, first_non_finite_chassis, write_maneuver, DataError};
use std::path::{Path, PathBuf};

/// [-] default seed of the road profile
pub const DEFAULT_SEED: u64 = 2024;

/// A generator failure.
#[derive(Debug, thiserror::Error)]
pub enum ManeuverError {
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

/// One generated event.
#[derive(Debug, Clone, PartialEq)]
pub struct Maneuver {
    pub name: String,
    pub seed: u64,
    pub record: Record,
}

/// Generate event `name` (one of [`EVENTS`]) with the road seed `seed`.
pub fn generate(name: &str, seed: u64) -> Result<Maneuver, ManeuverError> {
    generate_scaled(name, seed, 1.0)
}

/// As [`generate`], with time-limited events shortened by `duration_scale`
/// (tests use this to stay fast; 1.0 gives the files of record).
pub fn generate_scaled(
    name: &str,
    seed: u64,
    duration_scale: f64,
) -> Result<Maneuver, ManeuverError> {
    let plan = events::plan(name, seed, duration_scale)
        .ok_or_else(|| ManeuverError::UnknownEvent(name.to_string()))?;
    let vehicle = vehicle::Vehicle::new(vehicle::VehicleParams::default());
    let record = sim::run(plan, &vehicle);
    check_finite(name, &record)?;
    Ok(Maneuver {
        name: name.to_string(),
        seed,
        record,
    })
}

/// Refuse a record with a non-finite load, rack or chassis-motion value,
/// naming where.
fn check_finite(name: &str, r: &Record) -> Result<(), ManeuverError> {
    let first = first_non_finite(&r.hub_fl, &r.s_rack)
        .or_else(|| first_non_finite(&r.hub_rl, &r.s_rack))
        .or_else(|| first_non_finite_chassis(&r.chassis));
    match first {
        Some((i, channel)) => Err(ManeuverError::Diverged {
            name: name.to_string(),
            time: r.time[i],
            channel,
        }),
        None => Ok(()),
    }
}

/// Whose hub loads a maneuver file holds: the left corner of the front or
/// the rear axle (a right corner's FMU mirrors a left corner's loads
/// itself, `interface::Side`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum Axle {
    /// Front left, steered: `s_rack` is the driver's rack command.
    #[default]
    Front,
    /// Rear left, not steered: `s_rack` is 0 throughout.
    Rear,
}

impl Maneuver {
    /// Write `<dir>/<name>.csv` with the hub loads of `axle`'s left corner
    /// and return its path.
    pub fn write_csv(&self, dir: &Path, axle: Axle) -> Result<PathBuf, ManeuverError> {
        self.write(dir, axle, None)
    }

    /// [`Self::write_csv`] with the chassis motion appended after `s_rack`
    /// (the same for either axle: both corners' geometries sit in the one
    /// chassis frame).
    pub fn write_csv_with_chassis_motion(
        &self,
        dir: &Path,
        axle: Axle,
    ) -> Result<PathBuf, ManeuverError> {
        self.write(dir, axle, Some(&self.record.chassis))
    }

    fn write(
        &self,
        dir: &Path,
        axle: Axle,
        chassis: Option<&[Vec<f64>; 9]>,
    ) -> Result<PathBuf, ManeuverError> {
        let path = dir.join(format!("{}.csv", self.name));
        let r = &self.record;
        match axle {
            Axle::Front => write_maneuver(&path, &r.time, &r.hub_fl, &r.s_rack, chassis)?,
            Axle::Rear => {
                let s_rack = vec![0.0; r.time.len()];
                write_maneuver(&path, &r.time, &r.hub_rl, &s_rack, chassis)?
            }
        }
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diverged_record_is_refused_naming_channel_and_time() {
        let mut r = Record {
            time: vec![0.0, 0.001, 0.002],
            s_rack: vec![0.0; 3],
            ..Record::default()
        };
        for c in 0..6 {
            r.hub_fl[c] = vec![1.0; 3];
        }
        assert!(check_finite("x", &r).is_ok());
        r.hub_fl[2][2] = f64::NAN;
        let msg = check_finite("dlc_30", &r).unwrap_err().to_string();
        assert!(
            msg.contains("dlc_30") && msg.contains("0.002") && msg.contains("F_wc_z"),
            "{msg}"
        );
    }
}
