//! Roads of the suite: ISO 8608 random profiles made by shaping white noise
//! in space (not the sum of cosines of [`crate::maneuvers::road`]), plus
//! discrete obstacles — cleats, potholes and an angled kerb — all seen
//! through the tyre's footprint.
//!
//! - Random profile: a first-order autoregression on a 1 cm grid,
//!   `z[k+1] = phi z[k] + e[k]`, whose spectrum is `G_d(n0) (n0 / n)^2`
//!   (ISO 8608, waviness w = 2) above a corner at 0.01 cycles/m; left and
//!   right tracks are independent draws. It fades in over the first 10 m so
//!   an event starts on level ground and in equilibrium.
//! - Footprint: a tyre does not follow a profile shorter than its contact
//!   patch, it spans it. The heights a wheel sees are the profile averaged
//!   over [`FOOTPRINT`] (the contact length under the static load), which
//!   turns a sharp-edged cleat into the ramp a tyre actually rides.
//! - Slopes: the road's normal leans with its slope, so the contact force
//!   gets a component `-F_z dz/dx` along the wheel's heading; an angled kerb
//!   also has a cross slope `dz/dy`, which gives the side load of a kerb
//!   strike.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// [m] grid spacing of a track
pub const GRID: f64 = 0.01;
/// [m] footprint length over which the tyre averages the profile
pub const FOOTPRINT: f64 = 0.11;
/// [cycles/m] reference spatial frequency n0 of ISO 8608
pub const N0: f64 = 0.1;
/// [cycles/m] corner below which the random profile's spectrum flattens
pub const N_CORNER: f64 = 0.01;
/// [m] length over which a random profile fades in
const FADE_IN: f64 = 10.0;

/// ISO 8608 road classes by the displacement PSD at n0 (geometric mean of
/// the class).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Iso8608 {
    C,
    D,
}

impl Iso8608 {
    /// [m^3] G_d(n0): class C 256e-6, class D 1024e-6.
    pub fn g_d0(self) -> f64 {
        match self {
            Iso8608::C => 256e-6,
            Iso8608::D => 1024e-6,
        }
    }

    /// [m^3] target displacement PSD at `n` [cycles/m] (w = 2).
    pub fn psd(self, n: f64) -> f64 {
        self.g_d0() * (N0 / n).powi(2)
    }
}

/// A discrete obstacle on one track, heights added to the profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Obstacle {
    /// a bar across the track: `height` [m] over `width` [m] from `at` [m]
    Cleat { at: f64, height: f64, width: f64 },
    /// a hole of `depth` [m] and `length` [m] from `at` [m], sharp edges
    Pothole { at: f64, depth: f64, length: f64 },
    /// a raised kerb met at `angle` [rad] to the track, face from `at` [m]:
    /// `height` [m] reached over a chamfer `chamfer` [m] wide (measured
    /// across the kerb), `top` [m] of flat top along the track, then down
    /// the same way
    Kerb {
        at: f64,
        height: f64,
        chamfer: f64,
        top: f64,
        angle: f64,
    },
}

impl Obstacle {
    /// [m] height added at arc length `s` [m].
    fn height(&self, s: f64) -> f64 {
        match *self {
            Obstacle::Cleat { at, height, width } => {
                if (at..at + width).contains(&s) {
                    height
                } else {
                    0.0
                }
            }
            Obstacle::Pothole { at, depth, length } => {
                if (at..at + length).contains(&s) {
                    -depth
                } else {
                    0.0
                }
            }
            Obstacle::Kerb {
                at,
                height,
                chamfer,
                top,
                angle,
            } => {
                // Along the track the chamfer takes chamfer / sin(angle).
                let face = chamfer / angle.sin();
                let up = ((s - at) / face).clamp(0.0, 1.0);
                let down = ((s - at - face - top) / face).clamp(0.0, 1.0);
                height * (up - down)
            }
        }
    }

    /// [-] cross slope per along-track slope: the kerb's edge meets the
    /// track at `angle`, so its gradient across the track is cot(angle)
    /// times the gradient along it; cleats and potholes lie square.
    fn cross_ratio(&self) -> f64 {
        match *self {
            Obstacle::Kerb { angle, .. } => 1.0 / angle.tan(),
            _ => 0.0,
        }
    }
}

/// What a wheel sees at one point: footprint-averaged height and slopes.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Contact {
    /// [m] height
    pub z: f64,
    /// [-] slope along the track, dz/dx
    pub slope_x: f64,
    /// [-] cross slope, dz/dy (+ = rising to the left)
    pub slope_y: f64,
}

/// One wheel track: footprint-averaged heights and cross slopes on the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    z: Vec<f64>,
    /// [-] cross slope per along-track slope, per grid point
    cross: Vec<f64>,
}

impl Track {
    /// A track of `length` [m] from a raw profile (`None`: level) with
    /// `obstacles` on it.
    fn new(length: f64, raw: Option<Vec<f64>>, obstacles: &[Obstacle]) -> Self {
        let n = (length / GRID).ceil() as usize + 2;
        let mut z = raw.unwrap_or_else(|| vec![0.0; n]);
        z.resize(n, 0.0);
        let mut cross = vec![0.0; n];
        for o in obstacles {
            for (i, (zi, ci)) in z.iter_mut().zip(cross.iter_mut()).enumerate() {
                let h = o.height(i as f64 * GRID);
                if h != 0.0 || o.height((i as f64 - 1.0) * GRID) != 0.0 {
                    *ci = o.cross_ratio();
                }
                *zi += h;
            }
        }
        Track {
            z: footprint_average(&z),
            cross: footprint_average(&cross),
        }
    }

    /// The contact at arc length `s` [m] (level beyond either end).
    pub fn contact(&self, s: f64) -> Contact {
        let u = s / GRID;
        if u < 0.0 || u >= (self.z.len() - 1) as f64 {
            return Contact::default();
        }
        let i = u.floor() as usize;
        let f = u - i as f64;
        let slope_x = (self.z[i + 1] - self.z[i]) / GRID;
        let cross = self.cross[i] + f * (self.cross[i + 1] - self.cross[i]);
        Contact {
            z: self.z[i] + f * (self.z[i + 1] - self.z[i]),
            slope_x,
            slope_y: slope_x * cross,
        }
    }
}

/// Centred moving average over [`FOOTPRINT`] (an odd number of samples).
fn footprint_average(z: &[f64]) -> Vec<f64> {
    let half = (FOOTPRINT / GRID / 2.0).floor() as usize;
    let mut prefix = Vec::with_capacity(z.len() + 1);
    prefix.push(0.0);
    for v in z {
        prefix.push(prefix.last().copied().unwrap_or(0.0) + v);
    }
    (0..z.len())
        .map(|i| {
            let lo = i.saturating_sub(half);
            let hi = (i + half + 1).min(z.len());
            (prefix[hi] - prefix[lo]) / (hi - lo) as f64
        })
        .collect()
}

/// A random ISO 8608 profile of `length` [m] on the grid, faded in over the
/// first FADE_IN metres, before any footprint averaging.
pub fn random_profile(class: Iso8608, length: f64, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let n = (length / GRID).ceil() as usize + 2;
    // Continuous AR(1): G(n) = q / (a^2 + (2 pi n)^2) with q = G_d(n0) (2 pi n0)^2;
    // sampled at GRID, the innovation variance is q GRID / 2 (one-sided G).
    let a = 2.0 * PI * N_CORNER;
    let phi = (-a * GRID).exp();
    let q = class.g_d0() * (2.0 * PI * N0).powi(2);
    let sd = (q * GRID / 2.0).sqrt();
    // Start from the stationary distribution, variance q / (2 a) / 2.
    let mut z = gaussian(rng) * (q / (4.0 * a)).sqrt();
    (0..n)
        .map(|i| {
            let s = i as f64 * GRID;
            let u = (s / FADE_IN).min(1.0);
            let w = u * u * (3.0 - 2.0 * u);
            let out = w * z;
            z = phi * z + sd * gaussian(rng);
            out
        })
        .collect()
}

/// A standard normal sample (Box–Muller).
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u1 = 1.0 - rng.random::<f64>();
    let u2 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

/// The road under the car: left and right track.
#[derive(Debug, Clone, PartialEq)]
pub struct Road {
    pub left: Track,
    pub right: Track,
}

impl Road {
    /// A road of `length` [m]: level or random of `class` (tracks drawn from
    /// `seed`, left first), with obstacles per track.
    pub fn new(
        length: f64,
        class: Option<Iso8608>,
        seed: u64,
        left: &[Obstacle],
        right: &[Obstacle],
    ) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut raw = || class.map(|c| random_profile(c, length, &mut rng));
        let (raw_l, raw_r) = (raw(), raw());
        Road {
            left: Track::new(length, raw_l, left),
            right: Track::new(length, raw_r, right),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One-sided periodogram of `z` (spacing GRID), averaged over the bins
    /// in [lo, hi) cycles/m.
    fn band_psd(z: &[f64], lo: f64, hi: f64) -> f64 {
        let n = z.len();
        let mean = z.iter().sum::<f64>() / n as f64;
        let length = n as f64 * GRID;
        let (k0, k1) = ((lo * length).ceil() as usize, (hi * length).ceil() as usize);
        let sum: f64 = (k0..k1)
            .map(|k| {
                let w = 2.0 * PI * k as f64 / n as f64;
                let (mut re, mut im) = (0.0, 0.0);
                for (i, v) in z.iter().enumerate() {
                    let (s, c) = (w * i as f64).sin_cos();
                    re += (v - mean) * c;
                    im -= (v - mean) * s;
                }
                2.0 * GRID / n as f64 * (re * re + im * im)
            })
            .sum();
        sum / (k1 - k0) as f64
    }

    #[test]
    fn iso8608_class_c_and_d_psd_within_30_percent_over_octaves() {
        for (class, seed) in [(Iso8608::C, 3), (Iso8608::D, 4)] {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let z = random_profile(class, 800.0, &mut rng);
            let z = &z[(FADE_IN / GRID) as usize..];
            // Octave bands 1/16 .. 2 cycles/m (wavelengths 0.5 .. 16 m).
            let mut lo = 1.0 / 16.0;
            while lo < 2.0 {
                let hi = 2.0 * lo;
                let got = band_psd(z, lo, hi);
                // Band mean of the target (n^-2 over an octave: 1/(lo hi)).
                let want = class.g_d0() * N0 * N0 / (lo * hi);
                let ratio = got / want;
                assert!(
                    (0.7..1.3).contains(&ratio),
                    "{class:?} [{lo}, {hi}): {ratio}"
                );
                lo = hi;
            }
        }
    }

    #[test]
    fn random_road_is_seeded_and_starts_level() {
        let a = Road::new(100.0, Some(Iso8608::C), 9, &[], &[]);
        assert_eq!(a, Road::new(100.0, Some(Iso8608::C), 9, &[], &[]));
        assert_ne!(a, Road::new(100.0, Some(Iso8608::C), 10, &[], &[]));
        assert_ne!(a.left, a.right);
        assert!(a.left.contact(0.0).z.abs() < 1e-6);
    }

    #[test]
    fn footprint_turns_a_cleat_into_a_ramp_and_a_kerb_leans_sideways() {
        let cleat = Obstacle::Cleat {
            at: 5.0,
            height: 0.02,
            width: 0.05,
        };
        let road = Road::new(10.0, None, 0, &[cleat], &[]);
        // A 5 cm bar under an 11 cm footprint: peak about 0.02 * 5/11.
        let peak = (0..1000)
            .map(|i| road.left.contact(i as f64 * GRID).z)
            .fold(0.0, f64::max);
        assert!((peak - 0.02 * 5.0 / 11.0).abs() < 0.001, "{peak}");
        assert_eq!(road.right.contact(5.02).z, 0.0);
        let kerb = Obstacle::Kerb {
            at: 2.0,
            height: 0.05,
            chamfer: 0.05,
            top: 3.0,
            angle: 20f64.to_radians(),
        };
        let road = Road::new(10.0, None, 0, &[kerb], &[]);
        let c = road.left.contact(2.07);
        assert!(
            c.slope_x > 0.0
                && (c.slope_y / c.slope_x - 1.0 / 20f64.to_radians().tan()).abs() < 1e-6
        );
        assert!((road.left.contact(4.0).z - 0.05).abs() < 1e-12);
    }
}
