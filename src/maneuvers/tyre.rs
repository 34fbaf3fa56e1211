//! Magic Formula 5.2 tyre (16x7.5-10, PHYSICS.md coefficients): pure and
//! combined longitudinal/lateral force, aligning torque from the pneumatic
//! trail, rolling resistance, and first-order relaxation of the slips.
//!
//! Sign convention: forces in the tyre frame (x along the wheel heading,
//! y left, z up, ISO). The slip angle is defined so that a positive
//! `alpha` gives a positive `F_y` (`tan(alpha) = -V_sy / |V_x|`), which is
//! the convention the positive PKY1 of the coefficient set implies.
//! Coefficients that PHYSICS.md does not list (PEX1, PEY1, PKX2, the
//! camber and shift terms, ...) are zero; camber is neglected.

/// MF 5.2 coefficients used by the generator (all dimensionless unless noted).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MfCoefficients {
    /// [N] nominal load
    pub fnomin: f64,
    /// [m] unloaded radius
    pub r0: f64,
    pub pcx1: f64,
    pub pdx1: f64,
    pub pdx2: f64,
    pub pex2: f64,
    pub pex3: f64,
    pub pkx1: f64,
    pub pkx3: f64,
    pub pcy1: f64,
    pub pdy1: f64,
    pub pdy2: f64,
    pub pey2: f64,
    pub pky1: f64,
    pub pky2: f64,
    pub rbx1: f64,
    pub rbx2: f64,
    pub rcx1: f64,
    pub rby1: f64,
    pub rby2: f64,
    pub rcy1: f64,
    pub qdz1: f64,
    pub qcz1: f64,
    pub qbz1: f64,
    /// friction scaling, longitudinal (road)
    pub lmux: f64,
    /// friction scaling, lateral (road)
    pub lmuy: f64,
    /// rolling-resistance coefficient (QSY1): M_y = -QSY1 F_z R0
    pub qsy1: f64,
}

impl MfCoefficients {
    /// The coefficient set of PHYSICS.md (Hoosier-like 16x7.5-10, LMUX = LMUY = 0.65).
    pub const A40_02: MfCoefficients = MfCoefficients {
        fnomin: 654.0,
        r0: 0.2045,
        pcx1: 1.530,
        pdx1: 2.598,
        pdx2: -0.619,
        pex2: 0.142,
        pex3: -1.935,
        pkx1: 55.08,
        pkx3: -0.162,
        pcy1: 1.530,
        pdy1: 2.403,
        pdy2: -0.344,
        pey2: -0.281,
        pky1: 53.24,
        pky2: 2.382,
        rbx1: 8.15,
        rbx2: 5.39,
        rcx1: 1.12,
        rby1: 14.63,
        rby2: 10.4,
        rcy1: 1.044,
        qdz1: 0.1525,
        qcz1: 1.414,
        qbz1: 8.23,
        lmux: 0.65,
        lmuy: 0.65,
        qsy1: 0.02,
    };
}

/// Tyre response at one operating point, tyre frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TyreForces {
    /// [N] longitudinal force on the wheel
    pub f_x: f64,
    /// [N] lateral force on the wheel
    pub f_y: f64,
    /// [N m] rolling-resistance moment about the spin axis (sign opposes rolling)
    pub m_y: f64,
    /// [N m] aligning torque about z
    pub m_z: f64,
}

/// Relaxation lengths of the slips.
pub const SIGMA_X: f64 = 0.10;
/// [m] lateral relaxation length
pub const SIGMA_Y: f64 = 0.15;

/// The Magic Formula tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tyre {
    pub c: MfCoefficients,
}

impl Default for Tyre {
    fn default() -> Self {
        Tyre {
            c: MfCoefficients::A40_02,
        }
    }
}

/// One Magic Formula curve evaluation: `D sin(C atan(B x - E (B x - atan(B x))))`.
fn magic(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    d * (c * (bx - e * (bx - bx.atan())).atan()).sin()
}

impl Tyre {
    /// [-] normalised load change dfz = (F_z - F_z0) / F_z0
    fn dfz(&self, f_z: f64) -> f64 {
        (f_z - self.c.fnomin) / self.c.fnomin
    }

    /// [-] longitudinal friction coefficient mu_x at load `f_z` [N].
    pub fn mu_x(&self, f_z: f64) -> f64 {
        (self.c.pdx1 + self.c.pdx2 * self.dfz(f_z)) * self.c.lmux
    }

    /// [-] lateral friction coefficient mu_y at load `f_z` [N].
    pub fn mu_y(&self, f_z: f64) -> f64 {
        (self.c.pdy1 + self.c.pdy2 * self.dfz(f_z)) * self.c.lmuy
    }

    /// [N] longitudinal slip stiffness K_x = dF_x/dkappa at kappa = 0.
    pub fn slip_stiffness(&self, f_z: f64) -> f64 {
        f_z * self.c.pkx1 * (self.c.pkx3 * self.dfz(f_z)).exp()
    }

    /// [N/rad] cornering stiffness K_y = PKY1 F_z0 sin(2 atan(F_z / (PKY2 F_z0))).
    /// LMUY does not scale it in MF 5.2 (only lambda_Ky and lambda_Fz0 would).
    pub fn cornering_stiffness(&self, f_z: f64) -> f64 {
        let fz0 = self.c.fnomin;
        self.c.pky1 * fz0 * (2.0 * (f_z / (self.c.pky2 * fz0)).atan()).sin()
    }

    /// The load-dependent Magic Formula factors at `f_z` [N], computed once
    /// per evaluation.
    fn factors(&self, f_z: f64) -> Factors {
        let dfz = self.dfz(f_z);
        let c = &self.c;
        let d_x = self.mu_x(f_z) * f_z;
        let d_y = self.mu_y(f_z) * f_z;
        let k_x = self.slip_stiffness(f_z);
        let k_y = self.cornering_stiffness(f_z);
        Factors {
            b_x: k_x / (c.pcx1 * d_x + 1e-9),
            d_x,
            e_x: (c.pex2 * dfz + c.pex3 * dfz * dfz).min(1.0),
            b_y: k_y / (c.pcy1 * d_y + 1e-9),
            d_y,
            e_y: (c.pey2 * dfz).min(1.0),
            k_x,
            k_y,
        }
    }

    /// [N] pure longitudinal force at slip ratio `kappa` and load `f_z`.
    pub fn fx_pure(&self, kappa: f64, f_z: f64) -> f64 {
        let f = self.factors(f_z);
        magic(f.b_x, self.c.pcx1, f.d_x, f.e_x, kappa)
    }

    /// [N] pure lateral force at slip angle `alpha` [rad] and load `f_z`.
    pub fn fy_pure(&self, alpha: f64, f_z: f64) -> f64 {
        let f = self.factors(f_z);
        magic(f.b_y, self.c.pcy1, f.d_y, f.e_y, alpha)
    }

    /// [m] pneumatic trail at the equivalent slip angle `alpha_eq` and the
    /// slip angle `alpha` [rad], load `f_z` [N]: positive behind the contact
    /// centre at small slip, turning negative near saturation (M_z = -t F_y).
    pub fn pneumatic_trail(&self, alpha_eq: f64, alpha: f64, f_z: f64) -> f64 {
        let c = &self.c;
        let b_t = c.qbz1 / c.lmuy;
        let d_t = f_z * (c.r0 / c.fnomin) * c.qdz1;
        d_t * (c.qcz1 * (b_t * alpha_eq).atan()).cos() * alpha.cos()
    }

    /// [rad] slip angle (>= 0) on the rising branch of the pure lateral
    /// curve at which F_y reaches the share `rho` (clamped to [0, 1]) of its
    /// peak mu_y F_z at load `f_z` [N]. The excitation signals use it to give
    /// a commanded force the aligning torque a tyre would add to it.
    pub fn slip_angle_at_utilisation(&self, rho: f64, f_z: f64) -> f64 {
        let f = self.factors(f_z);
        let c = self.c.pcy1;
        // D sin(C atan(phi)) = rho D on the rising branch (C atan(phi) <= pi/2),
        // and phi(x) = B x - E (B x - atan(B x)) increases in x for E < 1.
        let target = (rho.clamp(0.0, 1.0).asin() / c).tan();
        let phi = |x: f64| {
            let bx = f.b_y * x;
            bx - f.e_y * (bx - bx.atan())
        };
        let (mut lo, mut hi) = (0.0, target / (f.b_y * (1.0 - f.e_y.max(0.0))));
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if phi(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// Combined-slip forces and moments at slip ratio `kappa`, slip angle
    /// `alpha` [rad], load `f_z` [N] and wheel spin rate `omega` [rad/s]
    /// (only its sign matters, for the rolling resistance).
    pub fn forces(&self, kappa: f64, alpha: f64, f_z: f64, omega: f64) -> TyreForces {
        if f_z <= 0.0 {
            return TyreForces::default();
        }
        let c = &self.c;
        let f = self.factors(f_z);
        // Combined-slip weighting functions (MF 5.2, shifts zero);
        // cos(atan(x)) = 1 / sqrt(1 + x^2).
        let b_xa = c.rbx1 / (1.0 + (c.rbx2 * kappa).powi(2)).sqrt();
        let g_xa = (c.rcx1 * (b_xa * alpha).atan()).cos();
        let b_yk = c.rby1 / (1.0 + (c.rby2 * alpha).powi(2)).sqrt();
        let g_yk = (c.rcy1 * (b_yk * kappa).atan()).cos();
        let f_x = g_xa * magic(f.b_x, c.pcx1, f.d_x, f.e_x, kappa);
        let f_y = g_yk * magic(f.b_y, c.pcy1, f.d_y, f.e_y, alpha);

        // Aligning torque: pneumatic trail at the equivalent slip angle
        // alpha_eq = sqrt(alpha^2 + (K_x/K_y)^2 kappa^2), M_z = -t F_y.
        let ratio = f.k_x / f.k_y.max(1.0);
        let alpha_eq = (alpha * alpha + ratio * ratio * kappa * kappa)
            .sqrt()
            .copysign(alpha);
        let m_z = -self.pneumatic_trail(alpha_eq, alpha, f_z) * f_y;

        // Rolling resistance opposes the rolling direction, smoothed
        // through zero spin so the wheel ODE stays Lipschitz.
        let m_y = -c.qsy1 * f_z * c.r0 * (omega / 0.5).tanh();
        TyreForces { f_x, f_y, m_y, m_z }
    }
}

/// Load-dependent factors of the pure-slip curves.
struct Factors {
    b_x: f64,
    d_x: f64,
    e_x: f64,
    b_y: f64,
    d_y: f64,
    e_y: f64,
    /// [N] slip stiffness, [N/rad] cornering stiffness
    k_x: f64,
    k_y: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cornering_stiffness_at_fnomin_is_about_25_kn_per_rad() {
        let t = Tyre::default();
        let k = t.cornering_stiffness(654.0);
        // 53.24 * 654 * sin(2 atan(1 / 2.382)) = 24.85 kN/rad
        assert!((k - 24_850.0).abs() < 50.0, "K_y = {k}");
        // Slope of the curve itself at alpha = 0 agrees with K_y.
        let h = 1e-6;
        let slope = (t.fy_pure(h, 654.0) - t.fy_pure(-h, 654.0)) / (2.0 * h);
        assert!((slope - k).abs() / k < 1e-6, "slope {slope} vs {k}");
    }

    #[test]
    fn peak_lateral_force_equals_mu_y_times_load() {
        let t = Tyre::default();
        for f_z in [300.0, 654.0, 1200.0] {
            let peak = (0..2000)
                .map(|i| t.fy_pure(i as f64 * 0.3e-3, f_z))
                .fold(f64::MIN, f64::max);
            let d = t.mu_y(f_z) * f_z;
            assert!((peak - d).abs() / d < 1e-4, "Fz {f_z}: peak {peak}, D {d}");
        }
        // mu_y at FNOMIN = PDY1 * LMUY = 2.403 * 0.65
        assert!((t.mu_y(654.0) - 1.56195).abs() < 1e-9);
    }

    #[test]
    fn peak_longitudinal_force_equals_mu_x_times_load() {
        let t = Tyre::default();
        let f_z = 654.0;
        let peak = (0..4000)
            .map(|i| t.fx_pure(i as f64 * 0.25e-3, f_z))
            .fold(f64::MIN, f64::max);
        let d = 2.598 * 0.65 * f_z;
        assert!((peak - d).abs() / d < 1e-4, "peak {peak}, D {d}");
        let k = t.slip_stiffness(f_z);
        assert!((k - 55.08 * 654.0).abs() < 1e-9);
    }

    #[test]
    fn slip_angle_at_utilisation_inverts_the_lateral_curve() {
        let t = Tyre::default();
        for f_z in [150.0, 654.0, 2000.0] {
            let d = t.mu_y(f_z) * f_z;
            for rho in [0.0, 0.1, 0.5, 0.9, 1.0] {
                let alpha = t.slip_angle_at_utilisation(rho, f_z);
                let f_y = t.fy_pure(alpha, f_z);
                assert!(
                    (f_y - rho * d).abs() < 1e-6 * d,
                    "Fz {f_z} rho {rho}: {f_y}"
                );
            }
        }
    }

    #[test]
    fn combined_slip_reduces_both_forces() {
        let t = Tyre::default();
        let pure = t.forces(0.0, 0.05, 654.0, 1.0);
        let comb = t.forces(-0.08, 0.05, 654.0, 1.0);
        assert!(
            comb.f_y.abs() < 0.8 * pure.f_y.abs(),
            "{comb:?} vs {pure:?}"
        );
        let pure_x = t.forces(-0.08, 0.0, 654.0, 1.0);
        assert!(comb.f_x.abs() < pure_x.f_x.abs());
        // Aligning torque opposes the lateral force (trail behind the centre).
        assert!(pure.m_z * pure.f_y < 0.0);
        // Trail at small slip: D_t = F_z R0/F_z0 QDZ1 = 31.2 mm.
        let small = t.forces(0.0, 1e-4, 654.0, 1.0);
        let trail = -small.m_z / small.f_y;
        assert!((trail - 0.2045 * 0.1525).abs() < 1e-4, "trail {trail}");
    }
}
