//! Output conditioning of the hub loads: a first-order low pass (the
//! thesis' 30 Hz filter, tau = 5.305 ms) and a smooth ramp-in over the first
//! 0.5 s. The thesis zeroed the loads for 0.5 s, which drops the wheel and
//! then hits it with a 692 N step; a C1 smoothstep from 0 does not.

/// [s] filter time constant (corner frequency 30 Hz)
pub const TAU: f64 = 5.305e-3;
/// [s] duration of the ramp-in
pub const RAMP_IN: f64 = 0.5;

/// First-order low pass `y += alpha (x - y)`, `alpha = 1 - exp(-h/tau)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LowPass {
    alpha: f64,
    y: Option<f64>,
}

impl LowPass {
    /// A filter for samples `h` [s] apart.
    pub fn new(h: f64) -> Self {
        Self::with_tau(h, TAU)
    }

    /// A filter for samples `h` [s] apart with time constant `tau` [s].
    pub fn with_tau(h: f64, tau: f64) -> Self {
        LowPass {
            alpha: 1.0 - (-h / tau).exp(),
            y: None,
        }
    }

    /// [-] smoothing factor alpha
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// Filter one sample; the first sample initialises the state.
    pub fn step(&mut self, x: f64) -> f64 {
        let y = match self.y {
            Some(y) => y + self.alpha * (x - y),
            None => x,
        };
        self.y = Some(y);
        y
    }
}

/// [-] ramp-in weight at time `t` [s]: C1 smoothstep from 0 to 1 over RAMP_IN.
pub fn ramp_in(t: f64) -> f64 {
    let u = (t / RAMP_IN).clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alpha_at_1_ms_is_0_1718() {
        assert!((LowPass::new(1e-3).alpha() - 0.1718).abs() < 1e-4);
    }

    #[test]
    fn low_pass_attenuates_30_hz_by_3_db() {
        let h = 1e-4;
        let mut f = LowPass::new(h);
        let w = 1.0 / TAU;
        let mut peak: f64 = 0.0;
        for i in 0..200_000 {
            let t = i as f64 * h;
            let y = f.step(if i == 0 { 0.0 } else { (w * t).sin() });
            if t > 10.0 {
                peak = peak.max(y.abs());
            }
        }
        assert!((peak - 0.5_f64.sqrt()).abs() < 0.01, "gain {peak}");
    }

    #[test]
    fn ramp_is_c1_from_zero_to_one() {
        assert_eq!(ramp_in(0.0), 0.0);
        assert_eq!(ramp_in(RAMP_IN), 1.0);
        assert_eq!(ramp_in(2.0), 1.0);
        let e = 1e-6;
        assert!((ramp_in(e) - ramp_in(0.0)) / e < 1e-3);
        assert!((ramp_in(RAMP_IN) - ramp_in(RAMP_IN - e)) / e < 1e-3);
    }
}
