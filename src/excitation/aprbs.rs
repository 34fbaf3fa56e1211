//! Amplitude-modulated pseudo-random binary sequences (APRBS): a level
//! drawn uniformly in [-1, 1], held for a time drawn log-uniformly between
//! a shortest and a longest hold, then the next level.
//!
//! Log-uniform holds spread the signal's energy evenly over the decades
//! between 1 / hold_max and 1 / hold_min, so short holds excite the wheel
//! hop (11.4 Hz) and the rack actuator (30 Hz) while long holds let the
//! suspension settle at each level (its slowest mode is the overdamped
//! strut, some 0.1 s); the uniform levels visit the whole amplitude range,
//! which a binary sequence would not (it sees only the two extremes).

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

/// One held level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hold {
    /// [samples] hold length
    pub len: usize,
    /// [-] level in [-1, 1]
    pub level: f64,
}

/// A level above which holds are kept short: loads a tyre only sees as
/// peaks (a bump, a ramp), not sustained.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakCap {
    /// [-] levels above this are peaks
    pub above: f64,
    /// [samples] longest hold of a peak level
    pub max_len: usize,
}

/// Holds filling `n` samples, each `hold_min..=hold_max` samples long
/// (log-uniform; at most `cap.max_len` above `cap.above`) except the last,
/// which is cut to fit.
pub fn holds(
    n: usize,
    hold_min: usize,
    hold_max: usize,
    cap: Option<PeakCap>,
    rng: &mut ChaCha8Rng,
) -> Vec<Hold> {
    assert!(
        1 <= hold_min && hold_min <= hold_max,
        "hold range {hold_min}..={hold_max}"
    );
    let (lo, hi) = ((hold_min as f64).ln(), (hold_max as f64).ln());
    let mut out = Vec::new();
    let mut filled = 0;
    while filled < n {
        let len = if lo < hi {
            (rng.random_range(lo..hi).exp().round() as usize).clamp(hold_min, hold_max)
        } else {
            hold_min
        };
        let level = rng.random_range(-1.0..=1.0);
        let len = match cap {
            Some(c) if level > c.above => len.min(c.max_len),
            _ => len,
        };
        let len = len.min(n - filled);
        out.push(Hold { len, level });
        filled += len;
    }
    out
}

/// The sample sequence of `holds`.
pub fn render(holds: &[Hold]) -> Vec<f64> {
    holds
        .iter()
        .flat_map(|h| std::iter::repeat_n(h.level, h.len))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn holds_are_log_uniform_within_bounds_and_levels_fill_the_range() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let h = holds(600_000, 5, 1000, None, &mut rng);
        assert_eq!(h.iter().map(|h| h.len).sum::<usize>(), 600_000);
        let whole = &h[..h.len() - 1];
        assert!(whole.iter().all(|h| (5..=1000).contains(&h.len)));
        // log-uniform: half of the holds below the geometric mean 70.7 ms,
        // a quarter below 18.8 ms (5 * 200^0.25).
        let share = |limit: f64| {
            whole.iter().filter(|h| (h.len as f64) < limit).count() as f64 / whole.len() as f64
        };
        assert!(
            (share(1000f64.sqrt() * 5f64.sqrt()) - 0.5).abs() < 0.04,
            "{}",
            share(70.7)
        );
        assert!((share(5.0 * 200f64.powf(0.25)) - 0.25).abs() < 0.04);
        // levels uniform in [-1, 1]: every tenth of the range holds 10 +- 3 %
        for d in 0..10 {
            let lo = -1.0 + 0.2 * d as f64;
            let n = whole
                .iter()
                .filter(|h| (lo..lo + 0.2).contains(&h.level))
                .count();
            let share = n as f64 / whole.len() as f64;
            assert!((share - 0.1).abs() < 0.03, "decile {d}: {share}");
        }
        assert_eq!(render(&h).len(), 600_000);
    }

    #[test]
    fn peak_levels_are_held_at_most_the_cap() {
        let cap = PeakCap {
            above: 0.8,
            max_len: 100,
        };
        let h = holds(
            600_000,
            5,
            1000,
            Some(cap),
            &mut ChaCha8Rng::seed_from_u64(2),
        );
        assert!(h.iter().filter(|h| h.level > 0.8).all(|h| h.len <= 100));
        assert!(h.iter().filter(|h| h.level > 0.8).count() > 100);
        assert!(h.iter().any(|h| h.level <= 0.8 && h.len > 100));
    }
}
