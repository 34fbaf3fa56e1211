//! A trained NARX network with its channel names and normalisation: the
//! physical-units model the weights file stores and the FMU runs.

use super::closed_loop::ClosedLoop;
use super::mapminmax::MapMinMax;
use super::network::{Narx, Series};

/// Range of one input channel seen in training (for the envelope monitor).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Envelope {
    pub min: Vec<f64>,
    pub max: Vec<f64>,
}

impl Envelope {
    /// Per-channel range of time-major data.
    pub fn of(data: &[f64], channels: usize) -> Self {
        let (min, max) = super::mapminmax::channel_range(data, channels);
        Self { min, max }
    }
}

/// Network + names + normalisation.
#[derive(Debug, Clone, PartialEq)]
pub struct NarxModel {
    pub net: Narx,
    /// Input channel names in regressor order, e.g. `F_wc_x`.
    pub input_names: Vec<String>,
    /// Output channel names, e.g. `a_wc_x`.
    pub output_names: Vec<String>,
    pub input_norm: MapMinMax,
    pub output_norm: MapMinMax,
    /// Input range of the training block, physical units.
    pub input_envelope: Envelope,
}

impl NarxModel {
    /// Physical, time-major inputs and targets to a normalised series.
    pub fn normalise(&self, u: &[f64], y: &[f64]) -> Series {
        Series {
            u: self.input_norm.apply_all(u),
            y: self.output_norm.apply_all(y),
            n_inputs: self.net.arch.n_inputs,
            n_outputs: self.net.arch.n_outputs,
        }
    }

    /// Closed-loop simulation in physical units. Delay states before `start`
    /// come from the targets `y` (thesis practice); from `start` on the
    /// network runs on its own output. Returns the whole output signal.
    pub fn simulate_from_targets(&self, u: &[f64], y: &[f64], start: usize) -> Vec<f64> {
        let s = self.normalise(u, y);
        let out = self.net.simulate_closed_loop(&s, start);
        self.output_norm.reverse_all(&out)
    }

    /// Closed-loop simulation from t = 0 with every delay state at the
    /// equilibrium of the first input (no targets needed). Returns the
    /// outputs for every sample, physical units.
    pub fn simulate_from_equilibrium(
        &self,
        u: &[f64],
    ) -> Result<Vec<f64>, super::equilibrium::EquilibriumError> {
        let (nu, ny) = (self.net.arch.n_inputs, self.net.arch.n_outputs);
        let mut cl = self.closed_loop();
        cl.reset_at_equilibrium(&u[..nu])?;
        let mut out = vec![0.0; u.len() / nu * ny];
        for (uk, yk) in u.chunks_exact(nu).zip(out.chunks_exact_mut(ny)) {
            cl.step(uk, yk);
        }
        Ok(out)
    }

    /// The allocation-free stepper for this model.
    pub fn closed_loop(&self) -> ClosedLoop {
        ClosedLoop::new(self)
    }
}
