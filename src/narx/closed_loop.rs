//! The closed-loop NARX as a 1 ms stepper for the FMU.
//!
//! The delay lines are one contiguous regressor
//! `x = [u(k) .. u(k-n_u), y(k-1) .. y(k-n_y)]` (normalised) that is shifted
//! by one sample per step: for the a_wc network that is 36 numbers, as cheap
//! as ring-buffer indexing and it keeps the dot products contiguous.
//! Everything is allocated in [`ClosedLoop::new`]; [`ClosedLoop::step`] and
//! the resets allocate nothing. The loops are hand-written: for `N = 5` they
//! beat nalgebra's dynamic `gemv` (see `benches/narx.rs`).

use super::equilibrium::{Equilibrium, EquilibriumError};
use super::mapminmax::MapMinMax;
use super::model::NarxModel;
use super::network::Narx;

/// Closed-loop state and scratch of one NARX network.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    net: Narx,
    input_norm: MapMinMax,
    output_norm: MapMinMax,
    /// `mapminmax` gains `2 / (max - min)`, cached so a step divides nothing.
    u_gain: Vec<f64>,
    y_gain: Vec<f64>,
    /// Regressor / delay state, normalised.
    x: Vec<f64>,
    h: Vec<f64>,
    y: Vec<f64>,
    /// The fixed point with the inputs held: where the delay states start,
    /// and what the FMU tracks.
    equilibrium: Equilibrium,
}

impl ClosedLoop {
    pub fn new(model: &NarxModel) -> Self {
        let a = model.net.arch;
        let ny = a.n_outputs;
        Self {
            net: model.net.clone(),
            input_norm: model.input_norm.clone(),
            output_norm: model.output_norm.clone(),
            u_gain: (0..a.n_inputs).map(|c| model.input_norm.gain(c)).collect(),
            y_gain: (0..ny).map(|c| model.output_norm.gain(c)).collect(),
            x: vec![0.0; a.regressor_len()],
            h: vec![0.0; a.hidden],
            y: vec![0.0; ny],
            equilibrium: Equilibrium::new(model),
        }
    }

    /// The delay state as left by the last step (normalised
    /// `[u(k) .. u(k-n_u), y(k) .. y(k-n_y+1)]`), for FMU state get/set
    /// and serialisation.
    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// Restore a state from [`ClosedLoop::state`].
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), String> {
        if state.len() != self.x.len() {
            return Err(format!(
                "state has {} values, expected {}",
                state.len(),
                self.x.len()
            ));
        }
        if let Some(i) = state.iter().position(|v| !v.is_finite()) {
            return Err(format!("state value {i} is not finite"));
        }
        self.x.copy_from_slice(state);
        Ok(())
    }

    /// One sample: physical inputs `u(k)` in, physical outputs `y(k)` out.
    #[inline]
    pub fn step(&mut self, u: &[f64], y: &mut [f64]) {
        let a = self.net.arch;
        let (nu, ny) = (a.n_inputs, a.n_outputs);
        let it = a.input_taps();
        self.x.copy_within(0..it - nu, nu);
        // Same arithmetic as MapMinMax::apply / reverse, gains cached.
        for (c, (xc, uc)) in self.x[..nu].iter_mut().zip(u).enumerate() {
            *xc = (uc - self.input_norm.min[c]) * self.u_gain[c] - 1.0;
        }
        self.net.eval(&self.x, &mut self.h, &mut self.y);
        let r = a.regressor_len();
        self.x.copy_within(it..r - ny, it + ny);
        self.x[it..it + ny].copy_from_slice(&self.y);
        for (c, yc) in y.iter_mut().enumerate().take(ny) {
            *yc = (self.y[c] + 1.0) / self.y_gain[c] + self.output_norm.min[c];
        }
    }

    /// Delay states from recorded history: `u_hist` and `y_hist` hold the
    /// last samples before the next step, oldest first, physical units
    /// (`n_u` input and `n_y` output rows at least).
    pub fn reset_with_history(&mut self, u_hist: &[f64], y_hist: &[f64]) {
        let a = self.net.arch;
        let (nu, ny) = (a.n_inputs, a.n_outputs);
        let (ku, ky) = (u_hist.len() / nu, y_hist.len() / ny);
        assert!(
            ku >= a.n_u && ky >= a.n_y,
            "history shorter than the delays"
        );
        // Input slot d (d = 1..=n_u after the next shift) = u(k - d).
        for d in 0..a.n_u {
            for c in 0..nu {
                self.x[d * nu + c] = self.input_norm.apply(c, u_hist[(ku - 1 - d) * nu + c]);
            }
        }
        let it = a.input_taps();
        for l in 0..a.n_y {
            for c in 0..ny {
                self.x[it + l * ny + c] = self.output_norm.apply(c, y_hist[(ky - 1 - l) * ny + c]);
            }
        }
    }

    /// Put every delay state at the fixed point `y* = f(u0 .. u0, y* .. y*)`
    /// of the closed loop with the inputs held at `u0` (physical), so the
    /// model starts in equilibrium instead of from guessed states.
    /// [`ClosedLoop::last_output`] then gives the equilibrium outputs.
    pub fn reset_at_equilibrium(&mut self, u0: &[f64]) -> Result<(), EquilibriumError> {
        let a = self.net.arch;
        let (nu, ny) = (a.n_inputs, a.n_outputs);
        self.equilibrium.solve(u0)?;
        for d in 0..=a.n_u {
            for (c, &uc) in u0.iter().enumerate().take(nu) {
                self.x[d * nu + c] = self.input_norm.apply(c, uc);
            }
        }
        let it = a.input_taps();
        for l in 0..a.n_y {
            self.x[it + l * ny..it + (l + 1) * ny].copy_from_slice(self.equilibrium.fixed_point());
        }
        Ok(())
    }

    /// The equilibrium / current feedback outputs, physical units.
    pub fn last_output(&self, y: &mut [f64]) {
        let it = self.net.arch.input_taps();
        for (c, yc) in y.iter_mut().enumerate().take(self.net.arch.n_outputs) {
            *yc = self.output_norm.reverse(c, self.x[it + c]);
        }
    }

    /// Follow the closed-loop fixed point `y*(u0)` as the input moves with
    /// `newton_steps` warm-started Newton steps (see
    /// [`Equilibrium::track`]); writes `y*` in physical units. It works on
    /// the equilibrium map alone: the delay state is untouched, so one
    /// instance steps and tracks. Start it with
    /// [`ClosedLoop::reset_at_equilibrium`].
    pub fn track_equilibrium(&mut self, u0: &[f64], newton_steps: usize, y: &mut [f64]) {
        self.equilibrium.track(u0, newton_steps);
        self.equilibrium.physical(y);
    }

    /// The tracked fixed point (normalised), for FMU state get/set.
    pub fn equilibrium_guess(&self) -> &[f64] {
        self.equilibrium.fixed_point()
    }

    /// Restore a tracked fixed point from [`ClosedLoop::equilibrium_guess`].
    pub fn set_equilibrium_guess(&mut self, y: &[f64]) {
        self.equilibrium.set_fixed_point(y);
    }
}
