//! Time as an integer count of sample ticks plus, between ticks, an offset.
//!
//! Sample instants are whole ticks of `SAMPLE_TIME` after the start time, so
//! no rounding accumulates however long a simulation runs and whole
//! multiples of 1 ms give the same bits as ever. Importers also step on
//! floating-point grids (OMSimulator ends a run with a remainder step of
//! about 1e-13 s, Simulink may run at a base rate that is not 1 ms), so a
//! communication step of any positive size is planned here: the ticks it
//! reaches (a tick within round-off of the target counts as reached) and
//! the offset past the last of them where it ends. Floating-point time from
//! the host is only compared against the instance's time, with a tolerance
//! that is a small fraction of one tick.

use thiserror::Error;

/// [tick] Round-off tolerance of a time: a tick this close to a target
/// counts as reached, and an offset this small is zero (1 ns at 1 ms).
/// Masters that compute `h` as a difference of two accumulated times are
/// off by about one ulp of the time (1e-7 tick after 11 days at 1 ms), far
/// below this.
pub const ROUND_OFF: f64 = 1e-6;

/// [tick] Largest tolerance on a communication point: whatever the
/// rounding, a time is never matched to a tick it is a quarter tick from.
const MAX_POINT_TOLERANCE: f64 = 0.25;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum ClockError {
    #[error("communication step size {h} s must be > 0")]
    NonPositiveStep { h: f64 },
    #[error("currentCommunicationPoint {t} s does not match the instance time {expected} s")]
    PointMismatch { t: f64, expected: f64 },
    #[error("time {0} s is not finite")]
    NotFinite(f64),
    #[error("communication step size {h} s would take the time beyond what a tick count holds")]
    TooLong { h: f64 },
}

/// What one communication step does: the sample ticks it reaches, and
/// where it ends past the last of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Advance {
    /// Whole sample ticks reached (0 for a step that ends before the next).
    pub ticks: u64,
    /// [s] offset of the end of the step past its last tick, in
    /// `[0, SAMPLE_TIME)`; 0 when it ends on a tick (within round-off).
    pub offset: f64,
}

/// The instance's time: start time, a tick count and an offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    /// [s] sample time (one tick)
    ts: f64,
    /// [s] `startTime` of `fmi2SetupExperiment`
    start: f64,
    /// Ticks done since `start` (sample steps, or Model Exchange sample
    /// events processed).
    ticks: u64,
    /// [s] time past tick `ticks` where the last communication step ended,
    /// in `[0, ts)`; always 0 for steps that are whole multiples of `ts`.
    offset: f64,
}

impl Clock {
    pub fn new(ts: f64) -> Self {
        Self {
            ts,
            start: 0.0,
            ticks: 0,
            offset: 0.0,
        }
    }

    pub fn set_start(&mut self, start: f64) -> Result<(), ClockError> {
        if !start.is_finite() {
            return Err(ClockError::NotFinite(start));
        }
        *self = Self {
            start,
            ..Self::new(self.ts)
        };
        Ok(())
    }

    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    pub fn start(&self) -> f64 {
        self.start
    }

    /// [s] time past the last tick.
    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// [s] sample time.
    pub fn sample_time(&self) -> f64 {
        self.ts
    }

    /// [s] time of tick `k`.
    pub fn time_of(&self, k: u64) -> f64 {
        self.start + k as f64 * self.ts
    }

    /// [s] the instance's time.
    pub fn time(&self) -> f64 {
        self.time_of(self.ticks) + self.offset
    }

    /// One sample tick done (the offset is consumed by reaching it).
    pub fn advance(&mut self) {
        self.ticks += 1;
        self.offset = 0.0;
    }

    /// End a communication step `offset` past the current tick.
    pub fn set_offset(&mut self, offset: f64) {
        self.offset = offset;
    }

    /// [tick] tolerance on a host time at tick `k`: the round-off of one
    /// time plus the rounding a master accumulates by adding `h` to its
    /// time at every step (at most about `k^2 eps` ticks after `k` steps),
    /// capped at a quarter tick.
    fn tolerance(k: u64) -> f64 {
        let k = k as f64;
        (ROUND_OFF + k * k * f64::EPSILON).min(MAX_POINT_TOLERANCE)
    }

    /// [tick] position of host time `t` relative to the start.
    fn position(&self, t: f64) -> f64 {
        (t - self.start) / self.ts
    }

    /// Check that the host's `currentCommunicationPoint` is the instance's
    /// own time.
    pub fn check_point(&self, t: f64) -> Result<(), ClockError> {
        if !t.is_finite() {
            return Err(ClockError::NotFinite(t));
        }
        let own = self.ticks as f64 + self.offset / self.ts;
        if (self.position(t) - own).abs() > Self::tolerance(self.ticks) {
            return Err(ClockError::PointMismatch {
                t,
                expected: self.time(),
            });
        }
        Ok(())
    }

    /// Plan the communication step from host time `t` (checked against the
    /// instance's time) by `h > 0`: the ticks up to `t + h` (one within
    /// round-off of it counts as reached) and the offset where it ends.
    pub fn plan(&self, t: f64, h: f64) -> Result<Advance, ClockError> {
        if !h.is_finite() {
            return Err(ClockError::NotFinite(h));
        }
        if h <= 0.0 {
            return Err(ClockError::NonPositiveStep { h });
        }
        self.check_point(t)?;
        let end = self.position(t + h);
        if !end.is_finite() || end >= u64::MAX as f64 {
            return Err(ClockError::TooLong { h });
        }
        let mut last = end.floor() as u64;
        if self.reached(t + h, last + 1) {
            last += 1;
        }
        let last = last.max(self.ticks);
        let past = end - last as f64;
        Ok(Advance {
            ticks: last - self.ticks,
            offset: if past > ROUND_OFF {
                past * self.ts
            } else {
                0.0
            },
        })
    }

    /// Whether host time `t` has reached sample tick `k` (within tolerance).
    pub fn reached(&self, t: f64, k: u64) -> bool {
        self.position(t) >= k as f64 - Self::tolerance(k)
    }

    pub(crate) fn from_parts(ts: f64, start: f64, ticks: u64, offset: f64) -> Self {
        Self {
            ts,
            start,
            ticks,
            offset,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn whole(ticks: u64) -> Advance {
        Advance { ticks, offset: 0.0 }
    }

    #[test]
    fn whole_multiples_of_one_millisecond_are_counted_exactly() {
        let c = Clock::new(1e-3);
        assert_eq!(c.plan(0.0, 1e-3), Ok(whole(1)));
        assert_eq!(c.plan(0.0, 0.01), Ok(whole(10)));
        assert_eq!(c.plan(0.0, 0.1 + 0.2), Ok(whole(300)));
        assert_eq!(c.plan(0.0, 2.5), Ok(whole(2500)));
        assert_eq!(c.plan(0.0, 1000.0), Ok(whole(1_000_000)));
        let late = Clock::from_parts(1e-3, 0.0, 1_000_000_000, 0.0);
        let h = (1e6 + 1e-3) - 1e6; // a step computed as a difference at t = 11.6 days
        assert_eq!(late.plan(1e6, h), Ok(whole(1)));
    }

    #[test]
    fn a_fractional_step_reaches_the_ticks_it_covers_and_keeps_the_rest() {
        let mut c = Clock::new(1e-3);
        let a = c.plan(0.0, 1.5e-3).unwrap();
        assert_eq!(a.ticks, 1);
        assert!((a.offset - 0.5e-3).abs() < 1e-15);
        c.advance();
        c.set_offset(a.offset);
        assert!((c.time() - 1.5e-3).abs() < 1e-18);
        // From 1.5 ms by 1.5 ms: ticks 2 and 3 reached, ending on tick 3.
        assert_eq!(c.plan(1.5e-3, 1.5e-3), Ok(whole(2)));
        // Quarter steps: no tick until the fourth.
        let q = Clock::new(1e-3);
        let a = q.plan(0.0, 2.5e-4).unwrap();
        assert_eq!(a.ticks, 0);
        assert!((a.offset - 2.5e-4).abs() < 1e-18);
        let at = Clock::from_parts(1e-3, 0.0, 0, 7.5e-4);
        assert_eq!(at.plan(7.5e-4, 2.5e-4), Ok(whole(1)));
    }

    #[test]
    fn a_step_below_round_off_reaches_nothing() {
        let c = Clock::from_parts(1e-3, 0.0, 10_000, 0.0);
        assert_eq!(c.plan(10.0, 1.03e-13), Ok(whole(0)));
        // A master's t += h grid ends a hair short of a tick: it is reached.
        let mut t = 0.0;
        for _ in 0..7 {
            t += 0.7e-3;
        }
        let c = Clock::from_parts(1e-3, 0.0, 4, t - 4e-3);
        assert_eq!(c.plan(t, 0.1e-3), Ok(whole(1)));
    }

    #[test]
    fn non_positive_and_non_finite_steps_are_refused() {
        let c = Clock::new(1e-3);
        assert!(matches!(
            c.plan(0.0, 0.0),
            Err(ClockError::NonPositiveStep { .. })
        ));
        assert!(matches!(
            c.plan(0.0, -1e-3),
            Err(ClockError::NonPositiveStep { .. })
        ));
        assert!(matches!(
            c.plan(0.0, f64::NAN),
            Err(ClockError::NotFinite(_))
        ));
        assert!(matches!(
            c.plan(0.0, f64::INFINITY),
            Err(ClockError::NotFinite(_))
        ));
        assert!(matches!(
            c.plan(0.0, 1e300),
            Err(ClockError::TooLong { .. })
        ));
    }

    #[test]
    fn a_master_accumulating_t_plus_h_stays_in_step_for_a_million_steps() {
        for h in [1e-3, 2.5e-4, 0.7e-3, 1.3e-3] {
            let mut c = Clock::new(1e-3);
            let mut t = 0.0;
            let steps = (1000.0 / h) as u64 / 4;
            for _ in 0..steps {
                let a = c.plan(t, h).unwrap();
                for _ in 0..a.ticks {
                    c.advance();
                }
                c.set_offset(a.offset);
                t += h;
            }
            let expected = (steps as f64 * h / 1e-3).floor() as u64;
            assert!(
                c.ticks().abs_diff(expected) <= 1,
                "h = {h}: {} ticks",
                c.ticks()
            );
            // The master's own rounding (4e-9 s after 1e6 quarter steps)
            // stays inside the tolerance the clock grants it.
            let slack = Clock::tolerance(c.ticks()) * 1e-3;
            assert!(
                (c.time() - t).abs() <= slack,
                "h = {h}: {} vs {t}",
                c.time()
            );
        }
    }

    #[test]
    fn a_point_half_a_tick_off_is_refused_even_late() {
        let c = Clock::from_parts(1e-3, 0.0, 100_000, 0.0);
        c.check_point(100.0).unwrap();
        assert!(c.check_point(100.0005).is_err());
        assert!(c.check_point(99.999).is_err());
        let late = Clock::from_parts(1e-3, 0.0, 1_000_000_000, 0.0);
        assert!(late.check_point(1e6 + 5e-4).is_err());
        let between = Clock::from_parts(1e-3, 0.0, 5, 3e-4);
        between.check_point(5.3e-3).unwrap();
        assert!(between.check_point(5e-3).is_err());
    }
}
