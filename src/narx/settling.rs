//! Step-settling check of a closed-loop network over its own training
//! inputs.
//!
//! A closed-loop NARX can score well on the test block and still hold a
//! spurious attractor: held inputs it has seen, reached by a step, and the
//! loop falls into a limit cycle instead of settling (a v_wc network trained
//! for 100 + 100 epochs oscillated at 1 Hz with 1 m/s amplitude after the
//! step-steer rack step, while its equilibria were all linearly stable).
//! The test block cannot show it, so each candidate is stepped between
//! pairs of training input samples, held, and must come to rest: the
//! procedure keeps, of the networks that settle, the one with the best
//! closed-loop test error. Only training inputs are used, never the test
//! maneuvers.

use serde::{Deserialize, Serialize};

use super::model::NarxModel;

/// Input steps tried.
pub const STEPS: usize = 200;
/// Samples each step is held (3 s at 1 kHz); the last [`TAIL`] are judged.
const HOLD: usize = 3000;
const TAIL: usize = 1000;
/// Largest swing over the tail, as a fraction of each output's training
/// range, that still counts as settled.
const SWING: f64 = 1e-3;

/// What the check found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Settling {
    pub steps: usize,
    /// Steps after which the output still moved by more than [`SWING`] of
    /// its range (or no equilibrium was found to start from).
    pub unsettled: usize,
    /// Largest tail swing seen, fraction of the output range.
    pub worst_swing: f64,
}

impl Settling {
    pub fn settled(&self) -> bool {
        self.unsettled == 0
    }
}

/// Step `model` from the equilibrium of one training input sample to
/// another, [`STEPS`] times, with the sample pairs spread evenly over the
/// record `u` (physical, time-major): deterministic for the data.
pub fn check(model: &NarxModel, u: &[f64]) -> Settling {
    let nu = model.input_names.len();
    let ny = model.output_names.len();
    let len = u.len() / nu;
    let range: Vec<f64> = (0..ny)
        .map(|c| model.output_norm.max[c] - model.output_norm.min[c])
        .collect();
    let sample = |k: usize| &u[k * nu..(k + 1) * nu];
    let mut cl = model.closed_loop();
    let mut y = vec![0.0; ny];
    let (mut lo, mut hi) = (vec![0.0; ny], vec![0.0; ny]);
    let mut unsettled = 0;
    let mut worst_swing: f64 = 0.0;
    for p in 0..STEPS {
        let from = p * len / STEPS;
        let to = (from + len / 2 + p * 977) % len;
        if cl.reset_at_equilibrium(sample(from)).is_err() {
            unsettled += 1;
            continue;
        }
        lo.fill(f64::INFINITY);
        hi.fill(f64::NEG_INFINITY);
        for k in 0..HOLD {
            cl.step(sample(to), &mut y);
            if k >= HOLD - TAIL {
                for c in 0..ny {
                    lo[c] = lo[c].min(y[c]);
                    hi[c] = hi[c].max(y[c]);
                }
            }
        }
        let swing = (0..ny)
            .map(|c| (hi[c] - lo[c]) / range[c])
            .fold(
                0.0,
                |m: f64, s| if s.is_nan() { f64::INFINITY } else { m.max(s) },
            );
        worst_swing = worst_swing.max(swing);
        if swing > SWING {
            unsettled += 1;
        }
    }
    Settling {
        steps: STEPS,
        unsettled,
        worst_swing,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::narx::mapminmax::MapMinMax;
    use crate::narx::model::Envelope;
    use crate::narx::network::{Activation, Architecture, Narx};

    /// `y(k) = tanh(u(k) + w y(k-1))` on identity normalisation: stable
    /// for |w| < 1; for w = -3 every equilibrium is unstable and a step ends
    /// in the period-2 cycle `y = ±0.99...`.
    fn model(w: f64) -> NarxModel {
        let arch = Architecture {
            n_inputs: 1,
            n_outputs: 1,
            hidden: 1,
            n_u: 0,
            n_y: 1,
            activation: Activation::Tansig,
        };
        let unit = MapMinMax {
            min: vec![-1.0],
            max: vec![1.0],
        };
        NarxModel {
            // Hidden row [u(k), y(k-1), b1], output row [W2, b2].
            net: Narx::new(arch, vec![1.0, w, 0.0, 1.0, 0.0]),
            input_names: vec!["u".into()],
            output_names: vec!["y".into()],
            input_norm: unit.clone(),
            output_norm: unit,
            input_envelope: Envelope::of(&[-1.0, 1.0], 1),
        }
    }

    #[test]
    fn a_limit_cycle_is_caught_and_a_stable_loop_passes() {
        let u: Vec<f64> = (0..5000).map(|k| 0.8 * (k as f64 * 1e-3).sin()).collect();
        let stable = check(&model(0.5), &u);
        assert!(stable.settled(), "{stable:?}");
        assert!(stable.worst_swing < 1e-12, "{stable:?}");
        let cycling = check(&model(-3.0), &u);
        assert_eq!(cycling.steps, STEPS);
        // Every step but those whose two samples coincide ends cycling.
        assert!(cycling.unsettled > STEPS * 9 / 10, "{cycling:?}");
        assert!(cycling.worst_swing > 0.9, "{cycling:?}");
    }
}
