//! Identification signals for the front-left hub: seven inputs driven
//! through the whole physical envelope, not just the slice a lap visits.
//!
//! The racetrack couples its inputs the way one car on one lap does
//! (F_z follows speed and F_y, M_x is `r F_y`, the rack follows the path),
//! so a network trained on it has never seen, say, full braking in a
//! corner on a bump. Here every input gets its own signal in a normalised
//! cube [-1, 1]^7 — an APRBS ([`aprbs`]), a random-phase multisine
//! ([`multisine`]) or their sum — and [`envelope::Envelope::map`] turns each
//! sample into loads a tyre can produce (load cone, friction ellipse,
//! moments from the contact-patch transfer, rack range). [`coverage`]
//! measures what a data set visits.
//!
//! Not for: vehicle maneuvers (see [`crate::maneuvers`]).
//!
//! Entry point: [`generate`]; [`Excitation::write_csv`] writes
//! `<dir>/excitation_<kind>.csv` with [`crate::data::MANEUVER_HEADER`].

pub mod aprbs;
pub mod coverage;
pub mod envelope;
pub mod multisine;

use std::path::{Path, PathBuf};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::data::{write_csv, DataError, MANEUVER_HEADER, SAMPLE_TIME};
use crate::maneuvers::filter::{ramp_in, LowPass};
use envelope::{Envelope, Row, CHANNELS};

/// The signal shape of every normalised channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// APRBS, low-passed at [`Spec::f_smooth`]
    Aprbs,
    /// random-phase multisine over [`Spec::band`]
    Multisine,
    /// 0.65 APRBS (operating points) + 0.35 multisine (broadband around them)
    Combined,
}

/// Weight of the APRBS in [`Kind::Combined`] (the multisine gets the rest,
/// so the sum stays in [-1, 1]).
const COMBINED_APRBS: f64 = 0.65;

impl Kind {
    /// All kinds, in file order.
    pub const ALL: [Kind; 3] = [Kind::Aprbs, Kind::Multisine, Kind::Combined];

    /// Name in the file name and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Aprbs => "aprbs",
            Kind::Multisine => "multisine",
            Kind::Combined => "combined",
        }
    }
}

impl std::str::FromStr for Kind {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Kind::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                format!("unknown excitation kind `{s}`; known: aprbs, multisine, combined")
            })
    }
}

/// What to generate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    pub kind: Kind,
    /// [s] length
    pub seconds: f64,
    /// [-] seed; channel c draws from ChaCha8 stream c of it
    pub seed: u64,
    /// [s] shortest and longest APRBS hold
    pub hold: (f64, f64),
    /// [Hz] multisine band
    pub band: (f64, f64),
    /// [s] longest APRBS hold of a vertical load above
    /// [`Envelope::f_z_sustained`]: such loads are peaks (a bump, a ramp)
    /// that would otherwise park the strut on its bump stop
    pub peak_hold: f64,
    /// [Hz] corner of the first-order low pass on the APRBS: a tyre load
    /// cannot jump (relaxation length 0.1 m is 3.6 ms at 100 km/h)
    pub f_smooth: f64,
}

impl Spec {
    /// The defaults of record: 90 s, holds 5 ms – 1 s (wheel hop 11.4 Hz,
    /// rack 30 Hz, settling), band 0.1–30 Hz, 50 Hz smoothing.
    pub fn new(kind: Kind, seed: u64) -> Self {
        Spec {
            kind,
            seconds: 90.0,
            seed,
            hold: (0.005, 1.0),
            peak_hold: 0.1,
            band: (0.1, 30.0),
            f_smooth: 50.0,
        }
    }
}

/// A generated signal: time and the seven inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    pub spec: Spec,
    /// [s] sample times, 1 ms apart
    pub time: Vec<f64>,
    /// one row per sample, maneuver-file order
    pub rows: Vec<Row>,
}

/// One normalised channel of `spec` with `n` samples from `rng`; APRBS
/// levels above `cap` (if any) are held at most `spec.peak_hold`.
fn channel(spec: &Spec, n: usize, cap: Option<f64>, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let h = SAMPLE_TIME;
    let steps = |t: f64| ((t / h).round() as usize).max(1);
    let cap = cap.map(|above| aprbs::PeakCap {
        above,
        max_len: steps(spec.peak_hold),
    });
    let mut smoothed = || {
        let mut lp = LowPass::with_tau(h, 1.0 / (std::f64::consts::TAU * spec.f_smooth));
        let holds = aprbs::holds(n, steps(spec.hold.0), steps(spec.hold.1), cap, rng);
        aprbs::render(&holds)
            .into_iter()
            .map(|x| lp.step(x))
            .collect::<Vec<_>>()
    };
    match spec.kind {
        Kind::Aprbs => smoothed(),
        Kind::Multisine => multisine::multisine(n, h, spec.band.0, spec.band.1, rng),
        Kind::Combined => {
            let a = smoothed();
            let m = multisine::multisine(n, h, spec.band.0, spec.band.1, rng);
            a.iter()
                .zip(&m)
                .map(|(a, m)| COMBINED_APRBS * a + (1.0 - COMBINED_APRBS) * m)
                .collect()
        }
    }
}

/// Generate `spec` inside `envelope`. The signals fade in from the static
/// design load over the first 0.5 s (the maneuvers' ramp-in), so a file
/// starts where the physics model and the NARX start: at rest.
pub fn generate(spec: &Spec, envelope: &Envelope) -> Excitation {
    let n = (spec.seconds / SAMPLE_TIME).round() as usize + 1;
    let channels: Vec<Vec<f64>> = (0..CHANNELS)
        .map(|c| {
            let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
            rng.set_stream(c as u64);
            let cap = (c == envelope::LOAD).then(|| envelope.sustained_level());
            channel(spec, n, cap, &mut rng)
        })
        .collect();
    let design = envelope.design_point();
    // k / 1000 is the double nearest to the sample time, as in the maneuvers.
    let time: Vec<f64> = (0..n).map(|k| k as f64 / 1000.0).collect();
    let rows = time
        .iter()
        .enumerate()
        .map(|(k, &t)| {
            let w = ramp_in(t);
            let v = std::array::from_fn(|c| design[c] + w * (channels[c][k] - design[c]));
            envelope.map(&v)
        })
        .collect();
    Excitation {
        spec: *spec,
        time,
        rows,
    }
}

impl Excitation {
    /// File stem: `excitation_<kind>`.
    pub fn name(&self) -> String {
        format!("excitation_{}", self.spec.kind.name())
    }

    /// Write `<dir>/excitation_<kind>.csv` and return its path.
    pub fn write_csv(&self, dir: &Path) -> Result<PathBuf, DataError> {
        let path = dir.join(format!("{}.csv", self.name()));
        let inputs: Vec<Vec<f64>> = (0..CHANNELS)
            .map(|c| self.rows.iter().map(|r| r[c]).collect())
            .collect();
        let columns: Vec<&[f64]> = std::iter::once(self.time.as_slice())
            .chain(inputs.iter().map(Vec::as_slice))
            .collect();
        write_csv(&path, &MANEUVER_HEADER, &columns)?;
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_stays_in_the_envelope_and_starts_at_the_static_load() {
        let e = Envelope::default();
        for kind in Kind::ALL {
            let x = generate(&Spec::new(kind, 5), &e);
            assert_eq!(x.rows.len(), 90_001);
            for (k, row) in x.rows.iter().enumerate() {
                if let Err(v) = e.check(row) {
                    panic!("{} row {k}: {v}", kind.name());
                }
            }
            assert!((x.rows[0][2] - envelope::F_Z_STATIC).abs() < 1e-9);
        }
    }

    #[test]
    fn same_seed_same_signal_other_seed_other_signal() {
        let e = Envelope::default();
        let mut spec = Spec::new(Kind::Combined, 11);
        spec.seconds = 5.0;
        let a = generate(&spec, &e);
        assert_eq!(a, generate(&spec, &e));
        spec.seed = 12;
        let b = generate(&spec, &e);
        assert!(a.rows[1000..]
            .iter()
            .zip(&b.rows[1000..])
            .all(|(x, y)| x != y));
    }

    #[test]
    fn kind_names_round_trip() {
        for kind in Kind::ALL {
            assert_eq!(kind.name().parse::<Kind>(), Ok(kind));
        }
        assert!("prbs".parse::<Kind>().unwrap_err().contains("aprbs"));
    }
}
