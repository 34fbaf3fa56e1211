//! Time as an integer count of sample ticks. Co-Simulation steps and Model
//! Exchange sample instants are both whole ticks of `SAMPLE_TIME` after the
//! start time, so no rounding accumulates however long a simulation runs.
//! Floating-point time from the host is only compared against ticks, with
//! a tolerance that is a small fraction of one tick.

use thiserror::Error;

/// [tick] A communication step `h` must be within this fraction of a
/// whole number of ticks (1 ns at 1 ms). Masters that compute `h` as a
/// difference of two accumulated times are off by about one ulp of the
/// time (1e-7 tick after 11 days at 1 ms), far below this.
pub const STEP_TOLERANCE: f64 = 1e-6;

/// [tick] Most ticks a clock counts, 2^53: beyond it the tick position
/// that host times are compared with is no longer an exact `f64` (and a
/// step to there would run for hundreds of millennia at 1 ms).
pub const MAX_TICKS: u64 = 1 << 53;

/// [tick] Largest tolerance on a communication point: whatever the
/// rounding, a time is never matched to a tick it is a quarter tick from.
const MAX_POINT_TOLERANCE: f64 = 0.25;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum ClockError {
    #[error("communication step size {h} s must be > 0")]
    NonPositiveStep { h: f64 },
    #[error("communication step size {h} s is not a whole multiple of the sample time {ts} s ({ticks} ticks); use a multiple of {ts} s")]
    NotMultiple { h: f64, ts: f64, ticks: f64 },
    #[error("currentCommunicationPoint {t} s does not match the instance time {expected} s (tick {ticks})")]
    PointMismatch { t: f64, expected: f64, ticks: u64 },
    #[error("time {0} s is not finite")]
    NotFinite(f64),
    #[error("time {t} s is too late: more than 2^53 ticks after the start time {start} s")]
    TooLate { t: f64, start: f64 },
    #[error("communication step size {h} s is too large: {ticks} ticks from tick {from}, the clock counts at most 2^53")]
    TooLarge { h: f64, ticks: f64, from: u64 },
}

/// The instance's time: start time plus a tick count.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// [s] sample time (one tick)
    ts: f64,
    /// [s] `startTime` of `fmi2SetupExperiment`
    start: f64,
    /// Ticks done since `start` (Co-Simulation steps, or Model Exchange
    /// sample events processed).
    ticks: u64,
}

impl Clock {
    pub fn new(ts: f64) -> Self {
        Self {
            ts,
            start: 0.0,
            ticks: 0,
        }
    }

    pub fn set_start(&mut self, start: f64) -> Result<(), ClockError> {
        if !start.is_finite() {
            return Err(ClockError::NotFinite(start));
        }
        self.start = start;
        self.ticks = 0;
        Ok(())
    }

    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    pub fn start(&self) -> f64 {
        self.start
    }

    /// [s] time of tick `k`.
    pub fn time_of(&self, k: u64) -> f64 {
        self.start + k as f64 * self.ts
    }

    /// [s] the instance's time.
    pub fn time(&self) -> f64 {
        self.time_of(self.ticks)
    }

    pub fn advance(&mut self) {
        self.ticks += 1;
    }

    /// Number of ticks in a communication step, refusing `h <= 0` and any
    /// `h` that is not a whole multiple of the sample time.
    pub fn ticks_in(&self, h: f64) -> Result<u64, ClockError> {
        if !h.is_finite() {
            return Err(ClockError::NotFinite(h));
        }
        if h <= 0.0 {
            return Err(ClockError::NonPositiveStep { h });
        }
        let ticks = h / self.ts;
        let n = ticks.round();
        if n < 1.0 || (ticks - n).abs() > STEP_TOLERANCE {
            return Err(ClockError::NotMultiple {
                h,
                ts: self.ts,
                ticks,
            });
        }
        if n > MAX_TICKS.saturating_sub(self.ticks) as f64 {
            return Err(ClockError::TooLarge {
                h,
                ticks: n,
                from: self.ticks,
            });
        }
        Ok(n as u64)
    }

    /// [tick] tolerance on a host time at tick `k`: one millionth of a tick
    /// plus the rounding a master accumulates by adding `h` to its time at
    /// every step (at most about `k^2 eps` ticks after `k` steps), capped
    /// at a quarter tick.
    fn tolerance(k: u64) -> f64 {
        let k = k as f64;
        (STEP_TOLERANCE + k * k * f64::EPSILON).min(MAX_POINT_TOLERANCE)
    }

    /// [tick] position of host time `t` relative to the start.
    fn position(&self, t: f64) -> f64 {
        (t - self.start) / self.ts
    }

    /// Check a host time (`fmi2SetTime`): finite, and within the ticks the
    /// clock counts (a sampled model steps to every tick up to it).
    pub fn check_time(&self, t: f64) -> Result<(), ClockError> {
        if !t.is_finite() {
            return Err(ClockError::NotFinite(t));
        }
        if self.position(t) > MAX_TICKS as f64 {
            return Err(ClockError::TooLate {
                t,
                start: self.start,
            });
        }
        Ok(())
    }

    /// Check that the host's `currentCommunicationPoint` is the instance's
    /// own time.
    pub fn check_point(&self, t: f64) -> Result<(), ClockError> {
        if !t.is_finite() {
            return Err(ClockError::NotFinite(t));
        }
        if (self.position(t) - self.ticks as f64).abs() > Self::tolerance(self.ticks) {
            return Err(ClockError::PointMismatch {
                t,
                expected: self.time(),
                ticks: self.ticks,
            });
        }
        Ok(())
    }

    /// Whether host time `t` has reached sample tick `k` (within tolerance).
    pub fn reached(&self, t: f64, k: u64) -> bool {
        self.position(t) >= k as f64 - Self::tolerance(k)
    }

    pub(crate) fn from_parts(ts: f64, start: f64, ticks: u64) -> Self {
        Self { ts, start, ticks }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_multiples_of_one_millisecond_are_counted_exactly() {
        let c = Clock::new(1e-3);
        assert_eq!(c.ticks_in(1e-3), Ok(1));
        assert_eq!(c.ticks_in(0.01), Ok(10));
        assert_eq!(c.ticks_in(0.1 + 0.2), Ok(300));
        assert_eq!(c.ticks_in(2.5), Ok(2500));
        assert_eq!(c.ticks_in(1000.0), Ok(1_000_000));
        let late = 1e6 + 1e-3; // a step computed as a difference at t = 11.6 days
        assert_eq!(c.ticks_in(late - 1e6), Ok(1));
    }

    #[test]
    fn fractional_and_non_positive_steps_are_refused() {
        let c = Clock::new(1e-3);
        for h in [1.5e-3, 1e-4, 0.999e-3, 1.0000011e-3, 1000.0009] {
            assert!(
                matches!(c.ticks_in(h), Err(ClockError::NotMultiple { .. })),
                "{h}"
            );
        }
        assert!(matches!(
            c.ticks_in(0.0),
            Err(ClockError::NonPositiveStep { .. })
        ));
        assert!(matches!(
            c.ticks_in(-1e-3),
            Err(ClockError::NonPositiveStep { .. })
        ));
        assert!(matches!(
            c.ticks_in(f64::NAN),
            Err(ClockError::NotFinite(_))
        ));
    }

    #[test]
    fn a_step_beyond_two_to_the_53_ticks_is_refused_not_run_forever() {
        let c = Clock::new(1e-3);
        for h in [1e300, f64::MAX, 1e14] {
            assert!(
                matches!(c.ticks_in(h), Err(ClockError::TooLarge { .. })),
                "{h}"
            );
        }
        let late = Clock::from_parts(1e-3, 0.0, MAX_TICKS - 1);
        assert_eq!(late.ticks_in(1e-3), Ok(1));
        assert!(late.ticks_in(2e-3).is_err());
        assert!(Clock::from_parts(1e-3, 0.0, u64::MAX)
            .ticks_in(1e-3)
            .is_err());
    }

    #[test]
    fn a_time_beyond_two_to_the_53_ticks_is_refused() {
        let c = Clock::new(1e-3);
        assert_eq!(c.check_time(1e6), Ok(()));
        assert!(matches!(
            c.check_time(1e300),
            Err(ClockError::TooLate { .. })
        ));
        assert!(matches!(
            c.check_time(f64::NAN),
            Err(ClockError::NotFinite(_))
        ));
    }

    #[test]
    fn a_master_accumulating_t_plus_h_stays_in_step_for_a_million_steps() {
        let mut c = Clock::new(1e-3);
        let mut t = 0.0;
        for _ in 0..1_000_000 {
            c.check_point(t).unwrap();
            c.advance();
            t += 1e-3;
        }
        assert_eq!(c.ticks(), 1_000_000);
    }

    #[test]
    fn a_point_half_a_tick_off_is_refused_even_late() {
        let c = Clock::from_parts(1e-3, 0.0, 100_000);
        c.check_point(100.0).unwrap();
        assert!(c.check_point(100.0005).is_err());
        assert!(c.check_point(99.999).is_err());
        let late = Clock::from_parts(1e-3, 0.0, 1_000_000_000);
        assert!(late.check_point(1e6 + 5e-4).is_err());
    }
}
