//! The suite's driver: open-loop steering programs (a sine, band-limited
//! noise) and a yaw-rate tracker, behind a neuromuscular lag — no path and
//! no pure pursuit as in [`crate::maneuvers::driver`] — and a speed keeper
//! that asks the tyres for a total longitudinal force.
//!
//! Steering wheel to rack: 0.22 mm per degree (a quicker-geared column than
//! the maneuver car's 0.25), the rack held within +-19.5 mm (1.3 times the
//! largest travel of the 12 events).

use super::vehicle::{self, State, Vehicle};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// [m/deg] rack travel per degree of steering-wheel angle
pub const RACK_PER_DEG: f64 = 0.22e-3;
/// [m] rack travel limit
pub const RACK_MAX: f64 = 19.5e-3;
/// [s] neuromuscular lag of the driver's arms
pub const TAU_ARMS: f64 = 0.1;
/// [1/s] gain of the speed keeper on the speed error
const K_SPEED: f64 = 1.0;
/// [m/s2] the speed keeper's acceleration limits
const A_KEEP: (f64, f64) = (-3.0, 2.5);

/// Band-limited noise as a sum of sines with seeded frequencies and phases,
/// faded in over its first second.
#[derive(Debug, Clone, PartialEq)]
pub struct BandNoise {
    /// (amplitude, [rad/s] frequency, [rad] phase)
    sines: Vec<(f64, f64, f64)>,
}

impl BandNoise {
    /// `n` sines in [f_lo, f_hi] [Hz] with total RMS `rms`.
    pub fn new(rng: &mut ChaCha8Rng, n: usize, f_lo: f64, f_hi: f64, rms: f64) -> Self {
        let amp = rms * (2.0 / n as f64).sqrt();
        let sines = (0..n)
            .map(|_| {
                let f = f_lo + (f_hi - f_lo) * rng.random::<f64>();
                (amp, 2.0 * PI * f, 2.0 * PI * rng.random::<f64>())
            })
            .collect();
        BandNoise { sines }
    }

    /// The value at `t` [s].
    pub fn at(&self, t: f64) -> f64 {
        let fade = smoothstep(t);
        fade * self
            .sines
            .iter()
            .map(|(a, w, p)| a * (w * t + p).sin())
            .sum::<f64>()
    }
}

/// C1 step from 0 at x <= 0 to 1 at x >= 1.
pub fn smoothstep(x: f64) -> f64 {
    let u = x.clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

/// How the steering wheel is turned.
#[derive(Debug, Clone, PartialEq)]
pub enum Steer {
    /// held at zero
    Straight,
    /// `amp` [deg] sine of `hz` [Hz] from `t0` to `t1` [s], faded in and out
    /// over one second
    Sine { t0: f64, t1: f64, amp: f64, hz: f64 },
    /// track the yaw rate of a circle of radius `radius` [m] (+ = left) at
    /// the current speed, reference ramped in over `ramp` [s] from `t0`;
    /// from `hold` [s] on the wheel is held where it is
    Circle {
        t0: f64,
        ramp: f64,
        radius: f64,
        hold: f64,
    },
    /// band-limited noise [deg], scaled down above `v_ref` [m/s] as 1/v^2
    /// so the lateral acceleration it asks for does not grow with speed
    Random { noise: BandNoise, v_ref: f64 },
}

/// How the speed is kept.
#[derive(Debug, Clone, PartialEq)]
pub enum Speed {
    /// hold `v` [m/s]
    Hold(f64),
    /// hold `v` until `t0` [s], then decelerate at `decel` [m/s2] (reached
    /// in `rise` [s]) until `v_end` [m/s], then roll
    Brake {
        v: f64,
        t0: f64,
        rise: f64,
        decel: f64,
        v_end: f64,
    },
    /// noise [m/s2] on top of holding `v`, within [lo, hi] [m/s2]
    Random {
        v: f64,
        noise: BandNoise,
        lo: f64,
        hi: f64,
    },
}

/// The driver and its memory.
#[derive(Debug, Clone, PartialEq)]
pub struct Driver {
    pub steer: Steer,
    pub speed: Speed,
    /// [deg] steering-wheel angle after the arms' lag
    wheel: f64,
    /// [deg] integral part of the yaw-rate tracker
    integral: f64,
    /// whether braking has ended (Speed::Brake)
    rolled_out: bool,
}

/// What the driver does in one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Action {
    pub inputs: vehicle::Inputs,
    /// [deg] steering-wheel angle
    pub wheel: f64,
}

impl Driver {
    pub fn new(steer: Steer, speed: Speed) -> Self {
        Driver {
            steer,
            speed,
            wheel: 0.0,
            integral: 0.0,
            rolled_out: false,
        }
    }

    /// Decide the inputs for the sample at `t` [s], `h` [s] long.
    pub fn act(&mut self, t: f64, h: f64, st: &State, car: &Vehicle) -> Action {
        let u = vehicle::speed(st);
        let target = match &self.steer {
            Steer::Straight => 0.0,
            Steer::Sine { t0, t1, amp, hz } => {
                let fade = smoothstep(t - t0) * smoothstep(t1 - t);
                fade * amp * (2.0 * PI * hz * (t - t0)).sin()
            }
            Steer::Circle {
                t0,
                ramp,
                radius,
                hold,
            } => {
                if t >= *hold {
                    self.wheel
                } else {
                    // PI on the yaw-rate error, steering-wheel degrees per rad/s.
                    let r_ref = smoothstep((t - t0) / ramp) * u / radius;
                    let e = r_ref - vehicle::yaw_rate(st);
                    self.integral += 60.0 * e * h;
                    self.integral + 15.0 * e
                }
            }
            Steer::Random { noise, v_ref } => noise.at(t) * (v_ref / u.max(*v_ref)).powi(2),
        };
        self.wheel += (1.0 - (-h / TAU_ARMS).exp()) * (target - self.wheel);
        let s_rack = (self.wheel * RACK_PER_DEG).clamp(-RACK_MAX, RACK_MAX);

        let keep = |v: f64| (K_SPEED * (v - u)).clamp(A_KEEP.0, A_KEEP.1);
        let a_cmd = match &self.speed {
            Speed::Hold(v) => keep(*v),
            Speed::Brake {
                v,
                t0,
                rise,
                decel,
                v_end,
            } => {
                if t < *t0 {
                    keep(*v)
                } else {
                    self.rolled_out |= u < *v_end;
                    if self.rolled_out {
                        0.0
                    } else {
                        -decel * smoothstep((t - t0) / rise)
                    }
                }
            }
            Speed::Random { v, noise, lo, hi } => (noise.at(t) + 0.3 * (v - u)).clamp(*lo, *hi),
        };
        // The driver knows the car's drag and rolling resistance.
        let f_long = car.p.m * a_cmd + car.resistance(u);
        Action {
            inputs: vehicle::Inputs { s_rack, f_long },
            wheel: self.wheel,
        }
    }
}
