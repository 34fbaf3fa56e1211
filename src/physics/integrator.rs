//! The fixed 1 ms step.
//!
//! Classical RK4, chosen over implicit midpoint because:
//! - the system is not stiff at h = 1 ms: the fastest eigenvalues are the
//!   damped heave mode (|lambda| about 160 1/s with c_D = 3300 N s/m), the
//!   30 Hz rack lag (|lambda| = 188 1/s) and a bump stop at 30 mm
//!   penetration (about 1300 rad/s), so |lambda h| <= 1.4, well inside RK4's
//!   stability region (2.78 on the real axis, 2.83 on the imaginary);
//! - it is explicit: four right-hand sides and no Newton iteration through
//!   the closed-loop kinematics, so the cost per step is fixed and small
//!   (real time, deterministic, nothing allocated);
//! - its error is O(h^4): over 10 s of free heave at 11.4 Hz it keeps the
//!   energy to far better than the 1e-4 PHYSICS.md T6 asks (the symplectic
//!   midpoint rule would bound the drift too, but needs the iteration).
//!
//! Inputs are held over the step (zero-order hold), as FMI Co-Simulation
//! and the 1 kHz maneuver files define them.

use super::dynamics::{state_derivative, Inputs, SpringDamper, State};
use super::error::PhysicsError;
use super::params::Suspension;

/// [s] the internal step.
pub const STEP: f64 = 1e-3;

/// One RK4 step of length `h` [s] of the autonomous system `f`.
pub fn rk4<const N: usize, E>(
    x: [f64; N],
    h: f64,
    mut f: impl FnMut(&[f64; N]) -> Result<[f64; N], E>,
) -> Result<[f64; N], E> {
    let add = |a: &[f64; N], k: &[f64; N], c: f64| std::array::from_fn(|i| a[i] + c * k[i]);
    let k1 = f(&x)?;
    let k2 = f(&add(&x, &k1, 0.5 * h))?;
    let k3 = f(&add(&x, &k2, 0.5 * h))?;
    let k4 = f(&add(&x, &k3, h))?;
    Ok(std::array::from_fn(|i| {
        x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    }))
}

/// Advance the suspension by one [`STEP`] with inputs `u` held.
pub fn step(
    susp: &Suspension,
    sd: &SpringDamper,
    x: &State,
    u: &Inputs,
) -> Result<State, PhysicsError> {
    step_by(susp, sd, x, u, STEP)
}

/// Advance the suspension by `h <= STEP` [s] with inputs `u` held: the
/// shorter substep that ends a Co-Simulation step between ticks.
pub fn step_by(
    susp: &Suspension,
    sd: &SpringDamper,
    x: &State,
    u: &Inputs,
    h: f64,
) -> Result<State, PhysicsError> {
    rk4(x.to_array(), h, |y| {
        state_derivative(susp, sd, &State::from_array(*y), u)
    })
    .map(State::from_array)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rk4_is_fourth_order_on_a_harmonic_oscillator() {
        let f = |y: &[f64; 4]| Ok::<_, ()>([y[1], -y[0], y[3], -4.0 * y[2]]);
        let err = |h: f64| {
            let mut x = [1.0, 0.0, 0.0, 2.0];
            let n = (1.0 / h).round() as usize;
            for _ in 0..n {
                x = rk4(x, h, f).unwrap();
            }
            (x[0] - 1f64.cos()).abs()
        };
        let ratio = err(0.01) / err(0.005);
        assert!((ratio - 16.0).abs() < 0.5, "{ratio}");
    }
}
