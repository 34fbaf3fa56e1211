//! Random arguments: mostly plausible, often hostile (NaN, Inf, huge,
//! NULL, unknown value references, lengths beyond the model's variables).

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::fmu::{Fmu, Type};

/// [s] the FMUs' sample time; plausible steps and times are multiples.
pub const TS: f64 = 1e-3;

/// A Real value for an input, a state or a parameter.
pub fn real(rng: &mut ChaCha8Rng) -> f64 {
    match rng.random_range(0..20) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -f64::MAX,
        5 => 5e-324,
        6 => -0.0,
        7 => 0.0,
        _ => {
            let scale = [1e-2, 1.0, 1e2, 1e3, 3e3, 1e5][rng.random_range(0..6)];
            rng.random_range(-1.0..1.0) * scale
        }
    }
}

/// A plausible input: a moderate hub load or rack travel.
pub fn input(rng: &mut ChaCha8Rng) -> f64 {
    rng.random_range(-1.0..1.0) * [0.01, 50.0, 1500.0][rng.random_range(0..3)]
}

/// A communication step size: mostly whole milliseconds, else hostile.
pub fn step(rng: &mut ChaCha8Rng) -> f64 {
    match rng.random_range(0..24) {
        0 => 0.0,
        1 => -TS,
        2 => f64::NAN,
        3 => f64::INFINITY,
        4 => f64::NEG_INFINITY,
        5 => 1e300,
        6 => f64::MAX,
        7 => 1e-13,
        8 => 1.5 * TS,
        9 => 0.5 * TS,
        10 => 5e-324,
        11 => -1e300,
        12..=15 => rng.random_range(2..=20) as f64 * TS,
        _ => TS,
    }
}

/// A time near the host's own `t`: mostly `t`, else off or hostile.
pub fn time_near(rng: &mut ChaCha8Rng, t: f64) -> f64 {
    match rng.random_range(0..20) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -1.0,
        5 => t + TS,
        6 => t - TS,
        7 => t + 1e-12,
        8 => t + 0.4 * TS,
        9 => 0.0,
        _ => t,
    }
}

/// An array length: 0, small, all, or beyond the model's variables.
pub fn length(rng: &mut ChaCha8Rng, all: usize) -> usize {
    match rng.random_range(0..10) {
        0 => 0,
        1..=4 => rng.random_range(1..=3),
        5 | 6 => all,
        7 | 8 => all + rng.random_range(1..=10),
        _ => rng.random_range(1..=64),
    }
}

/// Value references of type `ty`: known ones mostly, else of another type,
/// unknown, or repeated.
pub fn vrs(rng: &mut ChaCha8Rng, fmu: &Fmu, ty: Type, n: usize) -> Vec<u32> {
    let own: Vec<u32> = fmu.vrs(ty).collect();
    let all: Vec<u32> = fmu.variables.iter().map(|v| v.vr).collect();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let vr = match rng.random_range(0..10) {
            0 => all[rng.random_range(0..all.len())],
            1 => [9999, u32::MAX, all.len() as u32, 1 << 31][rng.random_range(0..4)],
            2 if i > 0 => out[rng.random_range(0..i)],
            _ if !own.is_empty() => own[rng.random_range(0..own.len())],
            _ => rng.random_range(0..64),
        };
        out.push(vr);
    }
    out
}

/// `n` bytes of noise.
pub fn bytes(rng: &mut ChaCha8Rng, n: usize) -> Vec<u8> {
    (0..n).map(|_| rng.random()).collect()
}

/// A serialized state damaged the ways a broken importer or file does.
pub fn damage(rng: &mut ChaCha8Rng, blob: &[u8]) -> Vec<u8> {
    let mut b = blob.to_vec();
    match rng.random_range(0..6) {
        0 => b.truncate(rng.random_range(0..blob.len().max(1))),
        1 | 2 => {
            if !b.is_empty() {
                let i = rng.random_range(0..b.len());
                b[i] ^= 1 << rng.random_range(0..8);
            }
        }
        3 => {
            let n = rng.random_range(1..16);
            b.extend(bytes(rng, n));
        }
        4 => {
            // A plausible length field made huge or a count made wrong.
            if b.len() >= 8 {
                let i = rng.random_range(0..b.len() - 4);
                b[i..i + 4].copy_from_slice(&u32::MAX.to_le_bytes());
            }
        }
        _ => {
            let n = rng.random_range(0..blob.len().max(1) * 2);
            b = bytes(rng, n);
        }
    }
    b
}
