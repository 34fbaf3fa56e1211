//! The suite's tyre: a brush (Fiala) lateral law combined with the
//! longitudinal force on a friction ellipse — deliberately not the Magic
//! Formula of [`crate::maneuvers::tyre`], so a surrogate that learnt the MF's
//! curve shapes meets other ones here.
//!
//! - Lateral, pure slip: the isotropic brush with a parabolic pressure
//!   distribution, `sigma = C_alpha tan(alpha) / (3 mu_y F_z)`,
//!   `F_y0 = mu_y F_z (1 - (1 - |sigma|)^3) sign(sigma)` up to full sliding
//!   at `|sigma| = 1`; its aligning torque `M_z = -t F_y0` with the brush's
//!   pneumatic trail `t = a/3 (1 - |sigma|)^3 / (1 - |sigma| + sigma^2/3)`,
//!   `a` the contact half-length of a rigid circle pressed into the road.
//! - Longitudinal: the force the brakes or the drive ask for, plus rolling
//!   resistance, transmitted up to `mu_x F_z` (a locked or spinning wheel
//!   slides at that force). No wheel-spin state: the slip that carries the
//!   force settles within a few ms, far faster than the loads change here.
//! - Combined: the lateral force uses what the longitudinal force leaves,
//!   `F_y = F_y0 sqrt(1 - (F_x / (mu_x F_z))^2)`, so
//!   `(F_x / mu_x F_z)^2 + (F_y / mu_y F_z)^2 <= 1` holds exactly: the
//!   friction ellipse is never exceeded.
//! - Load sensitivity: friction falls and cornering stiffness grows
//!   degressively with load, as every real tyre's.

/// Tyre parameters (a 13-inch road tyre on a light car; our assumptions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreParams {
    /// [N] nominal load
    pub f_z0: f64,
    /// [-] friction coefficients at the nominal load, longitudinal and lateral
    pub mu_x0: f64,
    pub mu_y0: f64,
    /// [-] relative friction loss per relative load increase
    pub mu_load: f64,
    /// [N/rad] cornering stiffness at the nominal load
    pub c_alpha0: f64,
    /// [-] exponent of the cornering stiffness' growth with load
    pub c_alpha_exp: f64,
    /// [m] unloaded radius
    pub r0: f64,
    /// [N/m] vertical stiffness
    pub k_t: f64,
    /// [-] rolling-resistance coefficient
    pub f_r: f64,
}

impl Default for TyreParams {
    fn default() -> Self {
        TyreParams {
            f_z0: 700.0,
            mu_x0: 1.45,
            mu_y0: 1.35,
            mu_load: 0.12,
            c_alpha0: 16_000.0,
            c_alpha_exp: 0.7,
            r0: 0.207,
            k_t: 105_000.0,
            f_r: 0.015,
        }
    }
}

/// Forces of the road on the tyre at the contact patch, tyre frame (x along
/// the wheel heading, y left), and the friction used.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TyreForces {
    /// [N] longitudinal and lateral force
    pub f_x: f64,
    pub f_y: f64,
    /// [N m] aligning torque about the vertical
    pub m_z: f64,
    /// [-] friction-ellipse use, `hypot(F_x / mu_x F_z, F_y / mu_y F_z)` (<= 1)
    pub ellipse: f64,
}

impl TyreParams {
    /// [-] friction coefficients (x, y) at load `f_z` [N]; never below
    /// half their nominal value.
    pub fn mu(&self, f_z: f64) -> (f64, f64) {
        let scale = (1.0 - self.mu_load * (f_z - self.f_z0) / self.f_z0).max(0.5);
        (self.mu_x0 * scale, self.mu_y0 * scale)
    }

    /// [N/rad] cornering stiffness at load `f_z` [N].
    pub fn c_alpha(&self, f_z: f64) -> f64 {
        self.c_alpha0 * (f_z.max(0.0) / self.f_z0).powf(self.c_alpha_exp)
    }

    /// [m] loaded radius (wheel centre above the road) at load `f_z` [N].
    pub fn loaded_radius(&self, f_z: f64) -> f64 {
        self.r0 - f_z.max(0.0) / self.k_t
    }

    /// Forces at vertical load `f_z` [N], slip angle `alpha` [rad] (+ gives
    /// +F_y) and the longitudinal force asked for `f_x_demand` [N]; `rolling`
    /// is the rolling speed (rolling resistance opposes it; none at 0).
    pub fn forces(&self, f_z: f64, alpha: f64, f_x_demand: f64, rolling: f64) -> TyreForces {
        if f_z <= 0.0 {
            return TyreForces::default();
        }
        let (mu_x, mu_y) = self.mu(f_z);
        let x_max = mu_x * f_z;
        let y_max = mu_y * f_z;
        let direction = if rolling == 0.0 {
            0.0
        } else {
            rolling.signum()
        };
        let f_x = (f_x_demand - self.f_r * f_z * direction).clamp(-x_max, x_max);
        let sigma = self.c_alpha(f_z) * alpha.tan() / (3.0 * y_max);
        let s = sigma.abs().min(1.0);
        let f_y0 = y_max * (1.0 - (1.0 - s).powi(3)) * sigma.signum();
        let trail =
            self.contact_half_length(f_z) / 3.0 * (1.0 - s).powi(3) / (1.0 - s + s * s / 3.0);
        let f_y = f_y0 * (1.0 - (f_x / x_max).powi(2)).max(0.0).sqrt();
        TyreForces {
            f_x,
            f_y,
            m_z: -trail * f_y,
            ellipse: (f_x / x_max).hypot(f_y / y_max),
        }
    }

    /// [m] half the chord of a circle of radius r0 pressed `f_z / k_t` into
    /// the road.
    pub fn contact_half_length(&self, f_z: f64) -> f64 {
        let d = (f_z / self.k_t).clamp(0.0, self.r0);
        (2.0 * self.r0 * d - d * d).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_slip_gives_cornering_stiffness_and_brush_trail() {
        let t = TyreParams::default();
        let f = t.forces(700.0, 1e-4, 0.0, 0.0);
        assert!((f.f_y / 1e-4 - 16_000.0).abs() < 16.0, "{}", f.f_y / 1e-4);
        let trail = -f.m_z / f.f_y;
        let a = t.contact_half_length(700.0);
        assert!(
            (trail / (a / 3.0) - 1.0).abs() < 2e-3,
            "{trail} vs {}",
            a / 3.0
        );
        // A 13-inch tyre under 700 N: a contact patch about 10 cm long.
        assert!((0.045..0.06).contains(&a), "{a}");
    }

    #[test]
    fn friction_ellipse_is_never_exceeded() {
        let t = TyreParams::default();
        for i in 0..40 {
            for j in -30..=30 {
                for k in -20..=20 {
                    let f_z = 50.0 * i as f64 + 1.0;
                    let alpha = 0.02 * j as f64;
                    let demand = 150.0 * k as f64;
                    let f = t.forces(f_z, alpha, demand, 1.0);
                    let (mu_x, mu_y) = t.mu(f_z);
                    let e = (f.f_x / (mu_x * f_z)).powi(2) + (f.f_y / (mu_y * f_z)).powi(2);
                    assert!(e <= 1.0 + 1e-12, "{f_z} {alpha} {demand}: {e}");
                    assert!((f.ellipse - e.sqrt()).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn full_sliding_reaches_the_lateral_limit_and_braking_takes_grip_away() {
        let t = TyreParams::default();
        let (_, mu_y) = t.mu(900.0);
        let slide = t.forces(900.0, 0.5, 0.0, 0.0);
        assert!((slide.f_y - mu_y * 900.0).abs() < 1e-9 && slide.m_z == 0.0);
        let free = t.forces(900.0, 0.05, 0.0, 0.0);
        let braked = t.forces(900.0, 0.05, -900.0, 1.0);
        assert!(braked.f_y < 0.8 * free.f_y && braked.f_y > 0.0);
        let locked = t.forces(900.0, 0.05, -5000.0, 1.0);
        assert_eq!(locked.f_y, 0.0);
        assert!((locked.f_x + t.mu(900.0).0 * 900.0).abs() < 1e-9);
    }
}
