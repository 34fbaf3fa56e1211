//! The physical envelope of front-left hub loads — what the car's tyre can
//! put on the wheel carrier — and the map from seven normalised signals in
//! [-1, 1] onto it, so any signal shape (APRBS, multisine, their mix) gives
//! loads a tyre can produce.
//!
//! The map follows the maneuver generator ([`crate::maneuvers::hub`]): a
//! contact-patch force `F` and aligning torque `M_z,tyre = -t F_y` moved to
//! the wheel centre, `M = M_tyre + r_cp x F`. Where the generator puts the
//! contact point exactly `r_loaded(F_z)` below the centre, the excitation
//! lets it wander by a few millimetres (camber, rolling resistance, tyre
//! deflection), which is the "random deviation" that keeps the moments from
//! being an exact function of the forces:
//!
//! - `F_z` uniform over the load cone `[0.2, 3] x` the static 691.6 N;
//! - `(F_x, F_y)` inside the friction ellipse of the Magic Formula tyre,
//!   `(F_x / mu_x)^2 + (F_y / mu_y)^2 <= F_z^2` with its load-dependent
//!   peaks (mu_x about 1.7 and mu_y 1.56 at 654 N; the test events reach
//!   1.5 F_z, so a flat mu = 1.1 would not cover them);
//! - the trail `t` that the tyre has at the slip giving that utilisation;
//! - `r_cp = (dx, dy, -(r_loaded + dr))`; `s_rack` within the T2 sweep.

use crate::maneuvers::tyre::Tyre;

/// [N] static front-left hub load (PHYSICS.md T3).
pub const F_Z_STATIC: f64 = 691.6;

/// Number of normalised channels (and of physical inputs).
pub const CHANNELS: usize = 7;

/// Normalised channel: vertical load over the load cone.
pub const LOAD: usize = 0;
/// Normalised channel: longitudinal grip (square coordinate of the ellipse).
pub const GRIP_X: usize = 1;
/// Normalised channel: lateral grip (square coordinate of the ellipse).
pub const GRIP_Y: usize = 2;
/// Normalised channel: rack travel.
pub const RACK: usize = 3;
/// Normalised channel: longitudinal contact-point offset.
pub const PATCH_X: usize = 4;
/// Normalised channel: lateral contact-point offset.
pub const PATCH_Y: usize = 5;
/// Normalised channel: loaded-radius deviation.
pub const RADIUS: usize = 6;

/// One input sample in maneuver-file order: `F_wc_x, F_wc_y, F_wc_z` [N],
/// `M_wc_x, M_wc_y, M_wc_z` [N m], `s_rack` [m].
pub type Row = [f64; CHANNELS];

/// Relative tolerance of [`Envelope::check`] (round-off of the map).
const TOL: f64 = 1e-9;

/// The bounds a hub load must respect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    /// [N] lowest vertical load (no lift-off: the physics model has no tyre)
    pub f_z_min: f64,
    /// [N] highest vertical load
    pub f_z_max: f64,
    /// [N] highest vertical load held for long: above it the strut would
    /// sit on its bump stop (about 1.9 kN on the shipped suspension; the
    /// racetrack's ramps peak at 1.91 kN only briefly)
    pub f_z_sustained: f64,
    /// [m] rack travel limit, both ways
    pub s_rack_max: f64,
    /// [m] longitudinal contact-point offset limit
    pub patch_x_max: f64,
    /// [m] lateral contact-point offset limit
    pub patch_y_max: f64,
    /// [m] deviation of the lever from the loaded radius
    pub radius_dev: f64,
    /// [N/m] vertical tyre stiffness (the generator's `c_z`)
    pub c_z: f64,
    /// the generator's Magic Formula tyre: friction peaks and trail
    pub tyre: Tyre,
}

impl Default for Envelope {
    /// The shipped car: load cone 0.2–3 x static (held up to 2.5 x), rack +-20 mm (the T2
    /// sweep; the racetrack reaches +-15 mm), contact point +-8 mm along x
    /// (twice the rolling-resistance lever 0.02 R0), +-10 mm along y
    /// (2.5 deg camber on R0), lever +-3 mm.
    fn default() -> Self {
        Envelope {
            f_z_min: 0.2 * F_Z_STATIC,
            f_z_max: 3.0 * F_Z_STATIC,
            f_z_sustained: 2.5 * F_Z_STATIC,
            s_rack_max: 0.020,
            patch_x_max: 0.008,
            patch_y_max: 0.010,
            radius_dev: 0.003,
            c_z: 98_900.0,
            tyre: Tyre::default(),
        }
    }
}

/// How a sample leaves the envelope.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Violation {
    #[error("F_wc_z = {f_z} N outside the load cone [{min}, {max}] N")]
    Load { f_z: f64, min: f64, max: f64 },
    #[error("friction ellipse exceeded: utilisation {0} > 1")]
    Friction(f64),
    #[error("s_rack = {s} m outside +-{max} m")]
    Rack { s: f64, max: f64 },
    #[error("`{name}` = {value} N m is {excess} N m beyond what the forces can produce")]
    Moment {
        name: &'static str,
        value: f64,
        excess: f64,
    },
}

/// Square to disc, smooth and one-to-one (the elliptical grid map): each
/// square coordinate keeps its own signal shape, the pair never leaves the
/// unit disc.
fn square_to_disc(u: f64, v: f64) -> (f64, f64) {
    (
        u * (1.0 - 0.5 * v * v).sqrt(),
        v * (1.0 - 0.5 * u * u).sqrt(),
    )
}

impl Envelope {
    /// [m] loaded radius at `f_z` [N], as the generator's `r0_loaded`.
    pub fn r_loaded(&self, f_z: f64) -> f64 {
        self.tyre.c.r0 - f_z / self.c_z
    }

    /// Normalised channels of the design point: the static load, no
    /// horizontal force, centred contact point, straight ahead.
    pub fn design_point(&self) -> [f64; CHANNELS] {
        let mut v = [0.0; CHANNELS];
        v[LOAD] = self.level_of(F_Z_STATIC);
        v
    }

    /// The normalised [`LOAD`] level of [`Self::f_z_sustained`].
    pub fn sustained_level(&self) -> f64 {
        self.level_of(self.f_z_sustained)
    }

    /// The normalised [`LOAD`] level of the vertical load `f_z` [N].
    fn level_of(&self, f_z: f64) -> f64 {
        2.0 * (f_z - self.f_z_min) / (self.f_z_max - self.f_z_min) - 1.0
    }

    /// [m] trail the tyre has at friction utilisation `rho` and load `f_z`.
    fn trail(&self, rho: f64, f_z: f64) -> f64 {
        let alpha = self.tyre.slip_angle_at_utilisation(rho, f_z);
        self.tyre.pneumatic_trail(alpha, alpha, f_z)
    }

    /// [-] friction utilisation of `(f_x, f_y)` at load `f_z`: 1 on the ellipse.
    pub fn utilisation(&self, f_x: f64, f_y: f64, f_z: f64) -> f64 {
        let (mx, my) = (self.tyre.mu_x(f_z) * f_z, self.tyre.mu_y(f_z) * f_z);
        (f_x / mx).hypot(f_y / my)
    }

    /// The hub loads for normalised channels `v` (each clamped to [-1, 1]).
    pub fn map(&self, v: &[f64; CHANNELS]) -> Row {
        let n = v.map(|x| x.clamp(-1.0, 1.0));
        let f_z = self.f_z_min + 0.5 * (n[LOAD] + 1.0) * (self.f_z_max - self.f_z_min);
        let (a, b) = square_to_disc(n[GRIP_X], n[GRIP_Y]);
        let f_x = a * self.tyre.mu_x(f_z) * f_z;
        let f_y = b * self.tyre.mu_y(f_z) * f_z;
        let m_z_tyre = -self.trail(a.hypot(b), f_z) * f_y;
        let r = [
            n[PATCH_X] * self.patch_x_max,
            n[PATCH_Y] * self.patch_y_max,
            -(self.r_loaded(f_z) + n[RADIUS] * self.radius_dev),
        ];
        // M = M_tyre + r_cp x F
        [
            f_x,
            f_y,
            f_z,
            r[1] * f_z - r[2] * f_y,
            r[2] * f_x - r[0] * f_z,
            m_z_tyre + r[0] * f_y - r[1] * f_x,
            n[RACK] * self.s_rack_max,
        ]
    }

    /// Whether `row` lies in the envelope: load cone, friction ellipse,
    /// rack range, and moments within what the contact-point offsets allow
    /// about the generator's transfer.
    pub fn check(&self, row: &Row) -> Result<(), Violation> {
        let [f_x, f_y, f_z, m_x, m_y, m_z, s] = *row;
        if !(f_z >= self.f_z_min * (1.0 - TOL) && f_z <= self.f_z_max * (1.0 + TOL)) {
            return Err(Violation::Load {
                f_z,
                min: self.f_z_min,
                max: self.f_z_max,
            });
        }
        let rho = self.utilisation(f_x, f_y, f_z);
        if rho > 1.0 + TOL {
            return Err(Violation::Friction(rho));
        }
        if s.abs() > self.s_rack_max * (1.0 + TOL) {
            return Err(Violation::Rack {
                s,
                max: self.s_rack_max,
            });
        }
        let r = self.r_loaded(f_z);
        let (px, py, dr) = (self.patch_x_max, self.patch_y_max, self.radius_dev);
        let moments = [
            ("M_wc_x", m_x, r * f_y, dr * f_y.abs() + py * f_z),
            ("M_wc_y", m_y, -r * f_x, dr * f_x.abs() + px * f_z),
            (
                "M_wc_z",
                m_z,
                -self.trail(rho, f_z) * f_y,
                px * f_y.abs() + py * f_x.abs(),
            ),
        ];
        for (name, value, nominal, slack) in moments {
            let excess = (value - nominal).abs() - slack;
            if excess > TOL * (1.0 + f_z) {
                return Err(Violation::Moment {
                    name,
                    value,
                    excess,
                });
            }
        }
        Ok(())
    }

    /// Per-channel lower and upper bounds of [`Self::map`] over its
    /// normalised cube, sampled on a grid (5 levels, 9 for the load): the
    /// box the coverage grid divides.
    pub fn bounds(&self) -> (Row, Row) {
        const LEVELS: [f64; 5] = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let mut lo = [f64::INFINITY; CHANNELS];
        let mut hi = [f64::NEG_INFINITY; CHANNELS];
        let mut v = [0.0; CHANNELS];
        for i in 0..9 * 5usize.pow(6) {
            v[LOAD] = -1.0 + 0.25 * (i % 9) as f64;
            let mut rest = i / 9;
            for x in &mut v[1..] {
                *x = LEVELS[rest % 5];
                rest /= 5;
            }
            for (c, y) in self.map(&v).into_iter().enumerate() {
                lo[c] = lo[c].min(y);
                hi[c] = hi[c].max(y);
            }
        }
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maneuvers::hub::hub_loads;
    use crate::maneuvers::tyre::TyreForces;

    #[test]
    fn centred_contact_point_reproduces_the_generator_transfer() {
        let e = Envelope::default();
        let mut v = [0.3, -0.4, 0.6, 0.0, 0.0, 0.0, 0.0];
        let row = e.map(&v);
        let (f_x, f_y, f_z) = (row[0], row[1], row[2]);
        let m_z = -e.trail(e.utilisation(f_x, f_y, f_z), f_z) * f_y;
        let tyre = TyreForces {
            f_x,
            f_y,
            m_y: 0.0,
            m_z,
        };
        let h = hub_loads(&tyre, f_z, e.r_loaded(f_z));
        for c in 0..6 {
            assert!(
                (row[c] - h[c]).abs() < 1e-9,
                "channel {c}: {row:?} vs {h:?}"
            );
        }
        // A forward contact offset of 0.02 R0 is the generator's rolling
        // resistance M_y = -0.02 F_z R0.
        v[PATCH_X] = 0.02 * e.tyre.c.r0 / e.patch_x_max;
        let rolled = e.map(&v);
        assert!((rolled[4] - (h[4] - 0.02 * f_z * e.tyre.c.r0)).abs() < 1e-9);
    }

    #[test]
    fn design_point_is_the_static_load_with_no_moments() {
        let e = Envelope::default();
        let row = e.map(&e.design_point());
        assert!((row[2] - F_Z_STATIC).abs() < 1e-9);
        assert!(row
            .iter()
            .enumerate()
            .all(|(c, x)| c == 2 || x.abs() < 1e-12));
    }

    #[test]
    fn cube_corners_stay_on_the_envelope_and_beyond_is_refused() {
        let e = Envelope::default();
        let mut v = [1.0, 1.0, 1.0, 1.0, 1.0, -1.0, 1.0];
        assert_eq!(e.check(&e.map(&v)), Ok(()));
        // the pure-x axis reaches the ellipse
        v[GRIP_Y] = 0.0;
        let row = e.map(&v);
        assert!((e.utilisation(row[0], row[1], row[2]) - 1.0).abs() < 1e-12);
        let mut beyond = row;
        beyond[0] *= 1.01;
        assert!(matches!(e.check(&beyond), Err(Violation::Friction(_))));
        let mut lifted = row;
        lifted[2] = 0.0;
        assert!(matches!(e.check(&lifted), Err(Violation::Load { .. })));
        let mut twisted = row;
        twisted[3] += 50.0; // the offsets allow 0.01 m x F_z = 20.7 N m about the lever
        assert!(matches!(
            e.check(&twisted),
            Err(Violation::Moment { name: "M_wc_x", .. })
        ));
        let mut steered = row;
        steered[6] = 0.021;
        assert!(matches!(e.check(&steered), Err(Violation::Rack { .. })));
    }

    #[test]
    fn bounds_cover_the_racetrack_ranges() {
        // Racetrack (seed 2024) ranges after the ramp-in, rounded outwards:
        // F_x -1532..151, F_y -1795..891, F_z ..1911 N, M_x -342..176,
        // M_y -33..290, M_z -33..74 N m, s_rack +-15.1 mm.
        let (lo, hi) = Envelope::default().bounds();
        let track_lo = [-1532.0, -1795.0, 139.0, -342.0, -33.0, -33.0, -0.0151];
        let track_hi = [151.0, 891.0, 1911.0, 176.0, 290.0, 74.0, 0.0151];
        for c in 0..CHANNELS {
            assert!(
                lo[c] <= track_lo[c] && hi[c] >= track_hi[c],
                "channel {c}: {lo:?} {hi:?}"
            );
        }
    }
}
