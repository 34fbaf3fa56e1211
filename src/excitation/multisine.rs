//! Random-phase multisines: equal-amplitude sines on every DFT line of the
//! signal's own length inside a band, each with a random phase, scaled to
//! a peak of 1.
//!
//! On the DFT grid of the whole signal the amplitude spectrum is exactly
//! flat over the band and zero outside it (one period, no leakage), the
//! classic input for frequency-response identification; random phases give
//! each channel and seed its own, uncorrelated signal (Schroeder phases
//! would give every channel the same one).

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// DFT lines `k` (frequency k / (n h)) inside `[f_lo, f_hi]` [Hz] for `n`
/// samples `h` [s] apart; line 0 (the mean) is never included.
pub fn lines(n: usize, h: f64, f_lo: f64, f_hi: f64) -> std::ops::RangeInclusive<usize> {
    let period = n as f64 * h;
    let first = ((f_lo * period).ceil() as usize).max(1);
    let last = ((f_hi * period).floor() as usize).min((n - 1) / 2);
    first..=last
}

/// `n` samples of a random-phase multisine over `[f_lo, f_hi]` [Hz],
/// peak |x| = 1.
pub fn multisine(n: usize, h: f64, f_lo: f64, f_hi: f64, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let mut x = vec![0.0; n];
    for k in lines(n, h, f_lo, f_hi) {
        let phase = rng.random_range(0.0..TAU);
        // Rotate a phasor rather than call sin per sample: the recurrence
        // loses about 1e-16 per step, far below the signal's resolution.
        let (ws, wc) = (TAU * k as f64 / n as f64).sin_cos();
        let (mut s, mut c) = phase.sin_cos();
        for xi in &mut x {
            *xi += s;
            (s, c) = (s * wc + c * ws, c * wc - s * ws);
        }
    }
    let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if peak > 0.0 {
        x.iter_mut().for_each(|v| *v /= peak);
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// |X_k| of the DFT of `x` at line `k`.
    fn dft_amplitude(x: &[f64], k: usize) -> f64 {
        let n = x.len() as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for (j, v) in x.iter().enumerate() {
            let (s, c) = (TAU * (k * j) as f64 / n).sin_cos();
            re += v * c;
            im -= v * s;
        }
        re.hypot(im)
    }

    #[test]
    fn spectrum_is_flat_within_0_01_db_over_the_band_and_empty_outside() {
        let (n, h) = (10_000, 1e-3);
        let x = multisine(n, h, 0.1, 30.0, &mut ChaCha8Rng::seed_from_u64(3));
        assert_eq!(lines(n, h, 0.1, 30.0), 1..=300);
        let band: Vec<f64> = (1..=300).map(|k| dft_amplitude(&x, k)).collect();
        let (lo, hi) = band
            .iter()
            .fold((f64::MAX, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
        let ripple_db = 20.0 * (hi / lo).log10();
        assert!(ripple_db < 0.01, "ripple {ripple_db} dB");
        for k in [0, 301, 400, 1000, 4999] {
            let out_db = 20.0 * (dft_amplitude(&x, k) / lo).log10();
            assert!(out_db < -100.0, "line {k}: {out_db} dB");
        }
        let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((peak - 1.0).abs() < 1e-12);
    }
}
