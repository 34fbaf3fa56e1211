//! The fixed point of a closed-loop NARX with its inputs held:
//! `y* = f(u0 .. u0, y* .. y*)`.
//!
//! Two uses: the delay states start there (so a model is right from t = 0
//! instead of from guessed states), and the FMU follows it sample by sample
//! to remove the network's steady-state error from a_wc (see `narx::fmu`).
//!
//! With every input tap at `u0` and every feedback tap at `y`, hidden node
//! `i` sees `b1_i + sum_c U_ic u0_c + sum_c Y_ic y_c`, where `U`
//! (`N x N_u`) and `Y` (`N x N_y`) are the first-layer weights summed over
//! the delays. A residual then costs `N (N_u + N_y)` products instead of
//! `N R`, the input part once per held input, and the Jacobian
//! `dg/dy = W2 diag(sigma') Y - I = sum_i sigma'_i K_i - I` is a sum of
//! constant `N_y x N_y` matrices `K_i = W2[:, i] Y[i, :]`. All of it is
//! allocated in [`Equilibrium::new`]; [`Equilibrium::track`] allocates
//! nothing.

use super::mapminmax::MapMinMax;
use super::model::NarxModel;
use super::network::{dot, Activation, Narx};

/// Why the equilibrium of the closed loop could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EquilibriumError {
    #[error("closed-loop equilibrium not found: residual {residual:e} after Newton and {iterations} fixed-point iterations")]
    NotConverged { residual: f64, iterations: usize },
    #[error("input {index} is not finite")]
    NonFiniteInput { index: usize },
}

/// Converged when `max |f(y) - y|` (normalised) is below this.
const TOL: f64 = 1e-12;

/// The equilibrium map of one network and its current fixed point.
#[derive(Debug, Clone)]
pub struct Equilibrium {
    net: Narx,
    activation: Activation,
    input_norm: MapMinMax,
    output_norm: MapMinMax,
    u_gain: Vec<f64>,
    /// `U`, `N x N_u` row-major; `Y`, `N x N_y`; `b1`.
    u_sum: Vec<f64>,
    y_sum: Vec<f64>,
    b1: Vec<f64>,
    /// `K_i`, `N` blocks of `N_y x N_y` row-major.
    k: Vec<f64>,
    /// The held input, normalised, and `b1 + U u0` for it.
    u_held: Vec<f64>,
    held: Vec<f64>,
    /// The current iterate: the fixed point once converged (normalised).
    y: Vec<f64>,
    // Scratch: hidden outputs, f(y), residual, Newton step, line-search
    // base, Jacobian (N_y x N_y row-major).
    h: Vec<f64>,
    f: Vec<f64>,
    g: Vec<f64>,
    dy: Vec<f64>,
    y_base: Vec<f64>,
    jac: Vec<f64>,
}

impl Equilibrium {
    pub fn new(model: &NarxModel) -> Self {
        let a = model.net.arch;
        let (nu, ny, n, r) = (a.n_inputs, a.n_outputs, a.hidden, a.regressor_len());
        let it = a.input_taps();
        let mut u_sum = vec![0.0; n * nu];
        let mut y_sum = vec![0.0; n * ny];
        let mut k = vec![0.0; n * ny * ny];
        for i in 0..n {
            let row = model.net.hidden_row(i);
            for c in 0..nu {
                u_sum[i * nu + c] = (0..=a.n_u).map(|d| row[d * nu + c]).sum();
            }
            for c in 0..ny {
                y_sum[i * ny + c] = (0..a.n_y).map(|l| row[it + l * ny + c]).sum();
            }
            for m in 0..ny {
                let w2 = model.net.output_row(m)[i];
                for c in 0..ny {
                    k[(i * ny + m) * ny + c] = w2 * y_sum[i * ny + c];
                }
            }
        }
        Self {
            net: model.net.clone(),
            activation: a.activation,
            input_norm: model.input_norm.clone(),
            output_norm: model.output_norm.clone(),
            u_gain: (0..nu).map(|c| model.input_norm.gain(c)).collect(),
            u_sum,
            y_sum,
            b1: (0..n).map(|i| model.net.hidden_row(i)[r]).collect(),
            k,
            u_held: vec![0.0; nu],
            held: vec![0.0; n],
            y: vec![0.0; ny],
            h: vec![0.0; n],
            f: vec![0.0; ny],
            g: vec![0.0; ny],
            dy: vec![0.0; ny],
            y_base: vec![0.0; ny],
            jac: vec![0.0; ny * ny],
        }
    }

    /// Solve for the fixed point at the physical input `u0` from scratch:
    /// Newton with backtracking from the middle of the output range,
    /// fixed-point iteration as the fallback.
    pub fn solve(&mut self, u0: &[f64]) -> Result<(), EquilibriumError> {
        let ny = self.y.len();
        if let Some(index) = u0[..self.u_held.len()].iter().position(|v| !v.is_finite()) {
            return Err(EquilibriumError::NonFiniteInput { index });
        }
        self.hold(u0);
        self.y.fill(0.0);
        let mut res = self.residual();
        for _ in 0..50 {
            if res < TOL || !self.newton_direction() {
                break;
            }
            self.y_base.copy_from_slice(&self.y);
            let mut t = 1.0;
            let mut improved = false;
            for _ in 0..30 {
                for m in 0..ny {
                    self.y[m] = self.y_base[m] + t * self.dy[m];
                }
                let trial = self.residual();
                if trial < res {
                    res = trial;
                    improved = true;
                    break;
                }
                t *= 0.5;
            }
            if !improved {
                self.y.copy_from_slice(&self.y_base);
                res = self.residual();
                break;
            }
        }
        let mut iterations = 0;
        if res >= TOL {
            self.y.fill(0.0);
            while iterations < 100_000 {
                res = self.residual();
                if res < TOL {
                    break;
                }
                for m in 0..ny {
                    self.y[m] += self.g[m];
                }
                iterations += 1;
            }
        }
        if res >= TOL {
            return Err(EquilibriumError::NotConverged {
                residual: res,
                iterations,
            });
        }
        Ok(())
    }

    /// Follow the fixed point as the input moves: `newton_steps` full
    /// Newton steps from the last fixed point (bounded time on the 1 ms
    /// path, no allocation). Start it with [`Equilibrium::solve`].
    pub fn track(&mut self, u0: &[f64], newton_steps: usize) {
        self.hold(u0);
        for _ in 0..newton_steps {
            self.residual();
            if !self.newton_direction() {
                break;
            }
            for (y, dy) in self.y.iter_mut().zip(&self.dy) {
                *y += dy;
            }
        }
    }

    /// The fixed point, normalised.
    pub fn fixed_point(&self) -> &[f64] {
        &self.y
    }

    /// The fixed point in physical units.
    pub fn physical(&self, y: &mut [f64]) {
        for (c, (yc, &v)) in y.iter_mut().zip(&self.y).enumerate() {
            *yc = self.output_norm.reverse(c, v);
        }
    }

    /// Continue from a fixed point of [`Equilibrium::fixed_point`] (FMU
    /// state restore).
    pub fn set_fixed_point(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
    }

    /// `held = b1 + U u0` for the physical input `u0`.
    fn hold(&mut self, u0: &[f64]) {
        let nu = self.u_held.len();
        let norm = self.input_norm.min.iter().zip(&self.u_gain);
        for (un, (&uc, (min, gain))) in self.u_held.iter_mut().zip(u0.iter().zip(norm)) {
            *un = (uc - min) * gain - 1.0;
        }
        for (i, held) in self.held.iter_mut().enumerate() {
            *held = self.b1[i] + dot(&self.u_sum[i * nu..][..nu], &self.u_held);
        }
    }

    /// `g = f(y) - y` at the held input; sets `h` for the Jacobian and
    /// returns `max |g|` (infinite if not finite).
    fn residual(&mut self) -> f64 {
        let ny = self.y.len();
        for (i, h) in self.h.iter_mut().enumerate() {
            *h = self
                .activation
                .apply(self.held[i] + dot(&self.y_sum[i * ny..][..ny], &self.y));
        }
        self.net.output_layer(&self.h, &mut self.f);
        let mut r: f64 = 0.0;
        for ((g, f), y) in self.g.iter_mut().zip(&self.f).zip(&self.y) {
            *g = f - y;
            r = r.max(g.abs());
        }
        if r.is_finite() {
            r
        } else {
            f64::INFINITY
        }
    }

    /// The Newton step `dy = -(dg/dy)^-1 g` at the last residual; false if
    /// the Jacobian is singular.
    fn newton_direction(&mut self) -> bool {
        let ny = self.y.len();
        let nn = ny * ny;
        self.jac.fill(0.0);
        for (i, &h) in self.h.iter().enumerate() {
            let s = self.activation.slope_from_output(h);
            for (j, k) in self.jac.iter_mut().zip(&self.k[i * nn..][..nn]) {
                *j += s * k;
            }
        }
        for m in 0..ny {
            self.jac[m * ny + m] -= 1.0;
            self.dy[m] = -self.g[m];
        }
        // Both FMU networks have three outputs: their size is a constant
        // there, and the elimination unrolls (half the instructions).
        match ny {
            3 => solve_in_place(&mut self.jac, &mut self.dy, Fixed::<3>),
            _ => solve_in_place(&mut self.jac, &mut self.dy, ny),
        }
    }
}

/// A matrix size, known at run time (`usize`) or at compile time
/// ([`Fixed`]): one elimination routine, compiled for both.
trait Size: Copy {
    fn get(self) -> usize;
}

impl Size for usize {
    #[inline]
    fn get(self) -> usize {
        self
    }
}

/// A size known at compile time.
#[derive(Clone, Copy)]
struct Fixed<const N: usize>;

impl<const N: usize> Size for Fixed<N> {
    #[inline]
    fn get(self) -> usize {
        N
    }
}

/// Gaussian elimination with partial pivoting of the `n x n` row-major `a`;
/// `b` becomes the solution. False if singular (or not finite).
#[inline]
fn solve_in_place(a: &mut [f64], b: &mut [f64], n: impl Size) -> bool {
    let n = n.get();
    let (a, b) = (&mut a[..n * n], &mut b[..n]);
    for col in 0..n {
        let mut piv = col;
        for i in col + 1..n {
            if a[i * n + col].abs() > a[piv * n + col].abs() {
                piv = i;
            }
        }
        let p = a[piv * n + col];
        if p.abs().partial_cmp(&1e-300) != Some(std::cmp::Ordering::Greater) {
            return false;
        }
        // Entries left of `col` are eliminated and never read again.
        if piv != col {
            for j in col..n {
                a.swap(col * n + j, piv * n + j);
            }
            b.swap(col, piv);
        }
        for i in col + 1..n {
            let f = a[i * n + col] / p;
            for j in col + 1..n {
                a[i * n + j] -= f * a[col * n + j];
            }
            b[i] -= f * b[col];
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col];
        for j in col + 1..n {
            s -= a[col * n + j] * b[j];
        }
        b[col] = s / a[col * n + col];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_in_place_matches_a_known_solution_with_pivoting_at_both_sizes() {
        // First pivot is zero: needs the row swap.
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let x = [1.0, -2.0, 0.5];
        let b: Vec<f64> = (0..3)
            .map(|r| (0..3).map(|c| a[r * 3 + c] * x[c]).sum())
            .collect();
        let (mut a1, mut b1) = (a.to_vec(), b.clone());
        let (mut a2, mut b2) = (a.to_vec(), b.clone());
        assert!(solve_in_place(&mut a1, &mut b1, 3));
        assert!(solve_in_place(&mut a2, &mut b2, Fixed::<3>));
        assert_eq!(b1, b2, "fixed and run-time size compute the same");
        for (got, want) in b1.iter().zip(x) {
            assert!((got - want).abs() < 1e-14, "{b1:?}");
        }
        let mut singular = vec![1.0, 2.0, 2.0, 4.0];
        assert!(!solve_in_place(&mut singular, &mut [1.0, 1.0], 2));
    }
}
