//! The suite's events: what the 12 thesis events do not contain. Every one
//! starts driving straight in equilibrium and runs at 1 kHz.
//!
//! | name | definition |
//! |---|---|
//! | `slalom_60` | 60 km/h, steering-wheel sine 0.5 Hz, 35 deg, from t = 2 s to 14 s (faded in and out over 1 s), 16 s |
//! | `brake_in_turn` | 65 km/h, yaw-rate tracker onto a 50 m right-hand circle (FL outer, about 0.65 g), wheel held from t = 7 s, 0.5 g braking (0.15 s rise) from 7 s until 20 km/h, 13 s |
//! | `cleats_30` | 30 km/h, 20 mm x 50 mm cleats every 6 m from 15 m: both tracks, left only, right only, in turn, 8 s |
//! | `potholes_40` | 40 km/h, potholes 30/40/50 mm deep and 0.4/0.6/0.8 m long on the left track, one 0.5 m both tracks, 8 s |
//! | `kerb_strike` | 30 km/h straight onto a 40 mm kerb (45 deg chamfer) whose edge meets the tracks at 20 deg: FL climbs it first, the rest follow; 3 m of top, then off the far side, 8 s |
//! | `iso_c_30/50/80` | ISO 8608 class C road, independent tracks, 30/50/80 km/h, 12 s |
//! | `iso_d_15/20/30` | ISO 8608 class D road, likewise; slower, as a driver would go on it (already at 40 km/h this car's front-left wheel is off the ground 8 % of the time, at 30 km/h 6 %) |
//! | `random_combined` | class C road, random steering (0.1–1.2 Hz, 15 deg RMS at 40 km/h) and random acceleration/braking (0.05–0.6 Hz, 2.5 m/s2 RMS, -0.6 g .. +0.25 g) around 55 km/h, 20 s |

use super::driver::{BandNoise, Driver, Speed, Steer};
use super::road::{Iso8608, Obstacle, Road};
use super::vehicle::G;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The event names.
pub const EVENTS: [&str; 12] = [
    "slalom_60",
    "brake_in_turn",
    "cleats_30",
    "potholes_40",
    "kerb_strike",
    "iso_c_30",
    "iso_c_50",
    "iso_c_80",
    "iso_d_15",
    "iso_d_20",
    "iso_d_30",
    "random_combined",
];

const KMH: f64 = 1.0 / 3.6;

/// An event, fully specified.
#[derive(Debug, Clone)]
pub struct Plan {
    /// [m/s] initial speed
    pub v0: f64,
    pub road: Road,
    pub driver: Driver,
    /// [s]
    pub duration: f64,
}

/// A seed per event and purpose, so events are independent of each other
/// and of their order (FNV-1a of the name, mixed with the seed).
fn stream(seed: u64, name: &str, purpose: u64) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in name.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
    }
    h ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ purpose.wrapping_mul(0xbf58_476d_1ce4_e5b9)
}

/// The plan of event `name`, `None` for an unknown name.
pub fn plan(name: &str, seed: u64) -> Option<Plan> {
    // Road long enough for the fastest speed an event reaches, plus the
    // wheelbase behind the start.
    let road_for = |v_max: f64, t: f64| v_max * t + 20.0;
    let level = |length: f64| Road::new(length, None, 0, &[], &[]);
    let straight = |v: f64| Driver::new(Steer::Straight, Speed::Hold(v));
    Some(match name {
        "slalom_60" => {
            let v = 60.0 * KMH;
            Plan {
                v0: v,
                road: level(road_for(v, 16.0)),
                driver: Driver::new(
                    Steer::Sine {
                        t0: 2.0,
                        t1: 14.0,
                        amp: 35.0,
                        hz: 0.5,
                    },
                    Speed::Hold(v),
                ),
                duration: 16.0,
            }
        }
        "brake_in_turn" => {
            let v = 65.0 * KMH;
            Plan {
                v0: v,
                road: level(road_for(v, 13.0)),
                driver: Driver::new(
                    Steer::Circle {
                        t0: 1.0,
                        ramp: 2.0,
                        radius: -50.0,
                        hold: 7.0,
                    },
                    Speed::Brake {
                        v,
                        t0: 7.0,
                        rise: 0.15,
                        decel: 0.5 * G,
                        v_end: 20.0 * KMH,
                    },
                ),
                duration: 13.0,
            }
        }
        "cleats_30" => {
            let v = 30.0 * KMH;
            let cleat = |at: f64| Obstacle::Cleat {
                at,
                height: 0.02,
                width: 0.05,
            };
            let (mut left, mut right) = (Vec::new(), Vec::new());
            for k in 0..8 {
                let at = 15.0 + 6.0 * k as f64;
                match k % 3 {
                    0 => {
                        left.push(cleat(at));
                        right.push(cleat(at));
                    }
                    1 => left.push(cleat(at)),
                    _ => right.push(cleat(at)),
                }
            }
            Plan {
                v0: v,
                road: Road::new(road_for(v, 8.0), None, 0, &left, &right),
                driver: straight(v),
                duration: 8.0,
            }
        }
        "potholes_40" => {
            let v = 40.0 * KMH;
            let hole = |at: f64, depth: f64, length: f64| Obstacle::Pothole { at, depth, length };
            let left = [
                hole(25.0, 0.03, 0.4),
                hole(37.0, 0.04, 0.6),
                hole(49.0, 0.05, 0.8),
                hole(61.0, 0.04, 0.5),
            ];
            let right = [hole(61.0, 0.04, 0.5)];
            Plan {
                v0: v,
                road: Road::new(road_for(v, 8.0), None, 0, &left, &right),
                driver: straight(v),
                duration: 8.0,
            }
        }
        "kerb_strike" => {
            let v = 30.0 * KMH;
            let angle = 20f64.to_radians();
            let kerb = |at: f64| Obstacle::Kerb {
                at,
                height: 0.04,
                chamfer: 0.05,
                top: 3.0,
                angle,
            };
            // The edge reaches the right track a track width / tan(angle) later.
            let at = 20.0;
            let later = 1.26 / angle.tan();
            Plan {
                v0: v,
                road: Road::new(road_for(v, 8.0), None, 0, &[kerb(at)], &[kerb(at + later)]),
                driver: straight(v),
                duration: 8.0,
            }
        }
        "iso_c_30" | "iso_c_50" | "iso_c_80" | "iso_d_15" | "iso_d_20" | "iso_d_30" => {
            let class = if name.starts_with("iso_c") {
                Iso8608::C
            } else {
                Iso8608::D
            };
            let v = name[6..].parse::<f64>().ok()? * KMH;
            Plan {
                v0: v,
                road: Road::new(
                    road_for(v, 12.0),
                    Some(class),
                    stream(seed, name, 0),
                    &[],
                    &[],
                ),
                driver: straight(v),
                duration: 12.0,
            }
        }
        "random_combined" => {
            let v = 55.0 * KMH;
            let mut rng = ChaCha8Rng::seed_from_u64(stream(seed, name, 1));
            let steer = BandNoise::new(&mut rng, 24, 0.1, 1.2, 15.0);
            let accel = BandNoise::new(&mut rng, 16, 0.05, 0.6, 2.5);
            Plan {
                v0: v,
                road: Road::new(
                    road_for(90.0 * KMH, 20.0),
                    Some(Iso8608::C),
                    stream(seed, name, 0),
                    &[],
                    &[],
                ),
                driver: Driver::new(
                    Steer::Random {
                        noise: steer,
                        v_ref: 40.0 * KMH,
                    },
                    Speed::Random {
                        v,
                        noise: accel,
                        lo: -0.6 * G,
                        hi: 0.25 * G,
                    },
                ),
                duration: 20.0,
            }
        }
        _ => return None,
    })
}
