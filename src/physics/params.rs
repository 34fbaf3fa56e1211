//! The suspension description: hardpoints, bodies, spring, damper, stops and
//! rack actuator, read from JSON and validated before anything is simulated.
//!
//! The file is the user's way to model their own suspension: the default
//! (`suspension.json`, PHYSICS.md Tables A–C) is compiled in and shipped in
//! the FMU's `resources/`. Parsing rejects missing, unknown and mistyped
//! fields (naming the field's path, the line and the column); [`Suspension::from_params`]
//! rejects unphysical values and geometry whose loop cannot close at design,
//! naming the field.

use std::path::Path;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use serde::{Deserialize, Serialize};

use super::error::PhysicsError;
use super::kinematics::{Coms, Geometry};

/// The default parameter file (PHYSICS.md Tables A, B, C).
pub const DEFAULT_JSON: &str = include_str!("suspension.json");

/// Hardpoints at design position, chassis frame (ISO 8855) [m].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Hardpoints {
    pub uca_front_pivot: [f64; 3],
    pub uca_rear_pivot: [f64; 3],
    /// Upper ball joint.
    pub ubj: [f64; 3],
    pub lca_front_pivot: [f64; 3],
    pub lca_rear_pivot: [f64; 3],
    /// Lower ball joint.
    pub lbj: [f64; 3],
    /// Rack end; the rack axis is parallel to the chassis y axis.
    pub tie_rod_inner: [f64; 3],
    pub tie_rod_outer: [f64; 3],
    pub wheel_centre: [f64; 3],
    pub strut_lca_mount: [f64; 3],
    pub strut_chassis_mount: [f64; 3],
}

/// Inertia tensor about the centre of mass, chassis axes [kg m2]. The
/// off-diagonal entries are the tensor elements themselves (`xy` = I[0][1]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertia {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    pub xy: f64,
    pub xz: f64,
    pub yz: f64,
}

impl Inertia {
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.xx, self.xy, self.xz, self.xy, self.yy, self.yz, self.xz, self.yz, self.zz,
        )
    }
}

/// A rigid body at design position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    /// [kg]
    pub mass: f64,
    /// Centre of mass, chassis frame [m].
    pub com: [f64; 3],
    pub inertia: Inertia,
}

/// The rack translates along y only: its mass is all that matters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rack {
    /// [kg] the half of the rack that this corner drives.
    pub mass: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bodies {
    /// Upright, hub, brake, wheel and tyre lumped (wheel not spinning).
    pub carrier: Body,
    pub uca: Body,
    pub lca: Body,
    /// Slender rod between its ball joints: only the inertia transverse to
    /// its axis enters (the spin about its own axis is not a coordinate).
    pub tie_rod: Body,
    pub rack: Rack,
}

/// Linear coil spring along the strut.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spring {
    /// [N/m] stiffness.
    #[serde(rename = "k_S")]
    pub k_s: f64,
    /// [m] free length.
    pub l_0: f64,
}

/// Linear damper along the strut.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Damper {
    /// [N s/m]
    #[serde(rename = "c_D")]
    pub c_d: f64,
}

/// Bump and rebound stops: F = coefficient * penetration^2 (C1 at contact).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stops {
    /// [m] strut length below which the bump stop pushes.
    pub bump_length: f64,
    /// [m] strut length above which the rebound stop pulls.
    pub rebound_length: f64,
    /// [N/m2]
    pub coefficient: f64,
}

/// The rack follows `s_rack` through a critically damped second-order lag.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RackActuator {
    /// [Hz]
    pub natural_frequency: f64,
}

/// The whole parameter file, as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    #[serde(default)]
    pub description: String,
    /// [m/s2] along -z on every body.
    pub gravity: f64,
    pub hardpoints: Hardpoints,
    pub bodies: Bodies,
    pub spring: Spring,
    pub damper: Damper,
    pub stops: Stops,
    pub rack_actuator: RackActuator,
}

/// A body ready for the equations: design CoM and inertia as nalgebra types.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// [kg]
    pub mass: f64,
    /// [m] design centre of mass.
    pub com: Vector3<f64>,
    /// [kg m2] about the CoM, chassis axes at design.
    pub inertia: Matrix3<f64>,
}

/// A validated suspension: the parameters plus everything derived from them
/// once (kinematic constants, body data).
#[derive(Debug, Clone, PartialEq)]
pub struct Suspension {
    pub params: Params,
    pub geometry: Geometry,
    pub carrier: RigidBody,
    pub uca: RigidBody,
    pub lca: RigidBody,
    /// Tie rod: `inertia` unused; see `tie_rod_transverse_inertia`.
    pub tie_rod: RigidBody,
    /// [kg m2] tie-rod inertia about an axis through its CoM perpendicular
    /// to the rod (mean of the two transverse moments of the tensor).
    pub tie_rod_transverse_inertia: f64,
    /// [kg]
    pub rack_mass: f64,
    /// [m/s2] gravity vector (0, 0, -g).
    pub gravity: Vector3<f64>,
    /// [rad/s] rack actuator natural frequency.
    pub rack_omega: f64,
}

impl Suspension {
    /// The default suspension of PHYSICS.md.
    pub fn default_front_left() -> Self {
        Self::from_json(DEFAULT_JSON, "suspension.json (built in)")
            .expect("the built-in suspension.json is valid (tested)")
    }

    /// Parse and validate; `origin` names the source in messages.
    pub fn from_json(text: &str, origin: &str) -> Result<Self, PhysicsError> {
        let parse = |field: String, source| PhysicsError::Parse {
            origin: origin.to_string(),
            field,
            source,
        };
        // serde alone names a mistyped value's line and column but not its
        // field; the path tracker names the field.
        let mut de = serde_json::Deserializer::from_str(text);
        let params: Params = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let field = match e.path().to_string().as_str() {
                "." => String::new(),
                path => path.to_string(),
            };
            parse(field, e.into_inner())
        })?;
        de.end().map_err(|e| parse(String::new(), e))?;
        Self::from_params(params, origin)
    }

    pub fn from_file(path: &Path) -> Result<Self, PhysicsError> {
        let text = std::fs::read_to_string(path).map_err(|source| PhysicsError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json(&text, &path.display().to_string())
    }

    /// Validate values and derive the kinematic constants.
    pub fn from_params(params: Params, origin: &str) -> Result<Self, PhysicsError> {
        let invalid = |field: &str, reason: String| PhysicsError::Invalid {
            origin: origin.to_string(),
            field: field.to_string(),
            reason,
        };
        let finite_in = |field: &str, v: f64, lo: f64, strict: bool| {
            let ok = v.is_finite() && if strict { v > lo } else { v >= lo };
            if ok {
                Ok(())
            } else {
                let rel = if strict { ">" } else { ">=" };
                Err(invalid(field, format!("{v} must be finite and {rel} {lo}")))
            }
        };
        finite_in("gravity", params.gravity, 0.0, false)?;
        finite_in("spring.k_S", params.spring.k_s, 0.0, false)?;
        finite_in("spring.l_0", params.spring.l_0, 0.0, true)?;
        finite_in("damper.c_D", params.damper.c_d, 0.0, false)?;
        finite_in("stops.bump_length", params.stops.bump_length, 0.0, true)?;
        finite_in("stops.coefficient", params.stops.coefficient, 0.0, false)?;
        finite_in(
            "stops.rebound_length",
            params.stops.rebound_length,
            params.stops.bump_length,
            true,
        )?;
        finite_in(
            "rack_actuator.natural_frequency",
            params.rack_actuator.natural_frequency,
            0.0,
            true,
        )?;
        finite_in("bodies.rack.mass", params.bodies.rack.mass, 0.0, true)?;

        let body = |name: &str, b: &Body| -> Result<RigidBody, PhysicsError> {
            finite_in(&format!("bodies.{name}.mass"), b.mass, 0.0, true)?;
            let field = format!("bodies.{name}.inertia");
            let inertia = b.inertia.matrix();
            if !inertia.iter().all(|v| v.is_finite()) || !b.com.iter().all(|v| v.is_finite()) {
                return Err(invalid(&field, "non-finite entry".into()));
            }
            let eig = SymmetricEigen::new(inertia).eigenvalues;
            let (i1, i2, i3) = (eig[0], eig[1], eig[2]);
            if eig.min() <= 0.0 {
                return Err(invalid(
                    &field,
                    format!("not positive definite (principal moments {i1:.3e}, {i2:.3e}, {i3:.3e} kg m2)"),
                ));
            }
            // A rigid body's principal moments obey the triangle inequality.
            let slack = 1e-9 * eig.max();
            if i1 + i2 < i3 - slack || i2 + i3 < i1 - slack || i1 + i3 < i2 - slack {
                return Err(invalid(
                    &field,
                    format!("principal moments {i1:.3e}, {i2:.3e}, {i3:.3e} kg m2 violate the triangle inequality (no rigid body has them)"),
                ));
            }
            Ok(RigidBody {
                mass: b.mass,
                com: Vector3::from(b.com),
                inertia,
            })
        };
        let carrier = body("carrier", &params.bodies.carrier)?;
        let uca = body("uca", &params.bodies.uca)?;
        let lca = body("lca", &params.bodies.lca)?;
        let tie_rod = body("tie_rod", &params.bodies.tie_rod)?;

        let coms = Coms {
            carrier: carrier.com,
            uca: uca.com,
            lca: lca.com,
            tie_rod: tie_rod.com,
        };
        let geometry = Geometry::new(&params.hardpoints, &coms)
            .map_err(|(field, reason)| invalid(field, reason))?;
        let axis = geometry.tie_rod_axis_design();
        let tie_rod_transverse_inertia =
            0.5 * (tie_rod.inertia.trace() - axis.dot(&(tie_rod.inertia * axis)));

        Ok(Suspension {
            gravity: Vector3::new(0.0, 0.0, -params.gravity),
            rack_omega: 2.0 * std::f64::consts::PI * params.rack_actuator.natural_frequency,
            rack_mass: params.bodies.rack.mass,
            params,
            geometry,
            carrier,
            uca,
            lca,
            tie_rod,
            tie_rod_transverse_inertia,
        })
    }

    /// The same suspension mirrored in y (a front-right corner): every point
    /// and CoM gets y -> -y, the inertia products with one y index flip sign.
    pub fn mirrored_in_y(&self) -> Result<Self, PhysicsError> {
        let mut p = self.params.clone();
        let h = &mut p.hardpoints;
        for pt in [
            &mut h.uca_front_pivot,
            &mut h.uca_rear_pivot,
            &mut h.ubj,
            &mut h.lca_front_pivot,
            &mut h.lca_rear_pivot,
            &mut h.lbj,
            &mut h.tie_rod_inner,
            &mut h.tie_rod_outer,
            &mut h.wheel_centre,
            &mut h.strut_lca_mount,
            &mut h.strut_chassis_mount,
        ] {
            pt[1] = -pt[1];
        }
        let b = &mut p.bodies;
        for body in [&mut b.carrier, &mut b.uca, &mut b.lca, &mut b.tie_rod] {
            body.com[1] = -body.com[1];
            body.inertia.xy = -body.inertia.xy;
            body.inertia.yz = -body.inertia.yz;
        }
        p.description = format!("{} (mirrored in y)", p.description);
        Suspension::from_params(p, "mirrored suspension")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edit(f: impl FnOnce(&mut serde_json::Value)) -> String {
        let mut v: serde_json::Value = serde_json::from_str(DEFAULT_JSON).unwrap();
        f(&mut v);
        v.to_string()
    }

    fn error_of(text: &str) -> String {
        Suspension::from_json(text, "test.json")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn default_file_is_valid_and_matches_table_c() {
        let s = Suspension::default_front_left();
        assert_eq!(s.params.spring.k_s, 87_600.0);
        assert!((s.geometry.design_strut_length() - 0.390310).abs() < 5e-7);
    }

    #[test]
    fn missing_hardpoint_is_named() {
        let text = edit(|v| {
            v["hardpoints"].as_object_mut().unwrap().remove("ubj");
        });
        let e = error_of(&text);
        assert!(
            e.contains("test.json") && e.contains("missing field `ubj`"),
            "{e}"
        );
    }

    #[test]
    fn mistyped_value_is_named_with_its_path() {
        let text = edit(|v| v["spring"]["k_S"] = "soft".into());
        let e = error_of(&text);
        assert!(
            e.starts_with("test.json: `spring.k_S`: invalid type: string \"soft\""),
            "{e}"
        );
        let e = error_of(&format!("{} x", edit(|_| ())));
        assert!(
            e.starts_with("test.json: trailing characters at line 1"),
            "{e}"
        );
    }

    #[test]
    fn unknown_field_is_named() {
        let text = edit(|v| v["spring"]["k_s_typo"] = 1.0.into());
        let e = error_of(&text);
        assert!(e.contains("k_s_typo"), "{e}");
    }

    #[test]
    fn non_positive_mass_is_named() {
        let text = edit(|v| v["bodies"]["uca"]["mass"] = (-0.5).into());
        let e = error_of(&text);
        assert!(e.contains("`bodies.uca.mass`"), "{e}");
        let text = edit(|v| v["bodies"]["rack"]["mass"] = 0.0.into());
        assert!(error_of(&text).contains("`bodies.rack.mass`"));
    }

    #[test]
    fn non_positive_definite_inertia_is_named() {
        let text = edit(|v| v["bodies"]["carrier"]["inertia"]["xy"] = 0.5.into());
        let e = error_of(&text);
        assert!(
            e.contains("`bodies.carrier.inertia`") && e.contains("positive definite"),
            "{e}"
        );
        let text = edit(|v| v["bodies"]["lca"]["inertia"]["zz"] = 0.1.into());
        let e = error_of(&text);
        assert!(e.contains("triangle inequality"), "{e}");
    }

    #[test]
    fn loop_that_cannot_close_is_named() {
        // Tie-rod outer point on the line LBJ-UBJ: the carrier frame is undefined.
        let text = edit(|v| {
            let l = v["hardpoints"]["lbj"].clone();
            let u = v["hardpoints"]["ubj"].clone();
            let mid: Vec<f64> = (0..3)
                .map(|i| 0.5 * (l[i].as_f64().unwrap() + u[i].as_f64().unwrap()))
                .collect();
            v["hardpoints"]["tie_rod_outer"] = serde_json::json!(mid);
        });
        let e = error_of(&text);
        assert!(e.contains("`hardpoints.tie_rod_outer`"), "{e}");
        // LCA pivots coincide: no axis.
        let text = edit(|v| {
            v["hardpoints"]["lca_front_pivot"] = v["hardpoints"]["lca_rear_pivot"].clone()
        });
        let e = error_of(&text);
        assert!(e.contains("`hardpoints.lca_front_pivot`"), "{e}");
    }

    #[test]
    fn stops_must_be_ordered() {
        let text = edit(|v| v["stops"]["rebound_length"] = 0.3.into());
        assert!(error_of(&text).contains("`stops.rebound_length`"));
    }
}
