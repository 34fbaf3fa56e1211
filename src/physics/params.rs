//! The suspension description: hardpoints, bodies, spring, damper, stops and
//! rack actuator, read from JSON and validated before anything is simulated.
//!
//! The file is the user's way to model their own suspension: the default
//! (`suspension.json`, PHYSICS.md Tables A–C) is compiled in and shipped in
//! the FMU's `resources/`. Parsing rejects missing, unknown and mistyped
//! fields (naming the field's path, the line and the column); [`Suspension::from_params`]
//! rejects unphysical values and geometry whose loop cannot close at design,
//! naming the field.
//!
//! A file always describes a LEFT corner (wheel centre at +y), steered by a
//! rack or, with `"steered": false`, a rear corner whose toe link is fixed
//! to the chassis. `"side": "right"` turns it into the mirror-image corner:
//! the model is then built on really mirrored hardpoints, centres of mass
//! and inertia tensors (`Suspension::from_params`), so a right physics model
//! is the same code on another geometry, not a sign flip of the left one's
//! outputs. `REAR_LEFT_JSON` is the rear corner of PHYSICS.md Table A2.

use std::path::Path;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use serde::{Deserialize, Serialize};

use super::error::PhysicsError;
use super::kinematics::{Coms, Geometry};
pub use crate::interface::Side;

/// The default parameter file (PHYSICS.md Tables A, B, C).
pub const DEFAULT_JSON: &str = include_str!("suspension.json");

/// The rear-left corner (PHYSICS.md Table A2, not steered; strut, bodies and
/// spring chosen by the front's rules, see its `description`).
pub const REAR_LEFT_JSON: &str = include_str!("rear_left.json");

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
    /// Rack end; the rack axis is parallel to the chassis y axis. On a
    /// corner that is not steered: the toe link's inner point, fixed to the
    /// chassis (`tie_rod_*` then name the toe link).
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
    /// Present exactly when the corner is steered.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rack: Option<Rack>,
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
    /// The corner this model is: the file's (left) corner or its mirror
    /// image. Optional, default left.
    #[serde(default)]
    pub side: Side,
    /// Whether a rack steers the corner. Optional, default true; false (a
    /// rear corner): the tie rod is a toe link with its inner point fixed to
    /// the chassis, there is no `bodies.rack` and no `rack_actuator`, and
    /// the `s_rack` input is ignored (the rack travel stays 0).
    #[serde(default = "steered_by_default")]
    pub steered: bool,
    /// [m/s2] along -z on every body.
    pub gravity: f64,
    pub hardpoints: Hardpoints,
    pub bodies: Bodies,
    pub spring: Spring,
    pub damper: Damper,
    pub stops: Stops,
    /// Present exactly when the corner is steered.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rack_actuator: Option<RackActuator>,
}

fn steered_by_default() -> bool {
    true
}

const LEFT_ONLY: &str =
    "the file describes a left corner (set \"side\": \"right\" for its mirror image)";
const NO_RACK: &str = "given for a corner with \"steered\": false, which has no rack \
    (its toe link is fixed to the chassis): remove it";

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
/// once (kinematic constants, body data). `params` is the file as written
/// (a left corner); `geometry` and the bodies are this corner's, mirrored
/// when `side` is right.
#[derive(Debug, Clone, PartialEq)]
pub struct Suspension {
    pub params: Params,
    pub side: Side,
    /// Whether the rack moves (false: toe link fixed, `s_rack` ignored).
    pub steered: bool,
    pub geometry: Geometry,
    pub carrier: RigidBody,
    pub uca: RigidBody,
    pub lca: RigidBody,
    /// Tie rod: `inertia` unused; see `tie_rod_transverse_inertia`.
    pub tie_rod: RigidBody,
    /// [kg m2] tie-rod inertia about an axis through its CoM perpendicular
    /// to the rod (mean of the two transverse moments of the tensor).
    pub tie_rod_transverse_inertia: f64,
    /// [kg] 0 when not steered.
    pub rack_mass: f64,
    /// [m/s2] gravity vector (0, 0, -g).
    pub gravity: Vector3<f64>,
    /// [rad/s] rack actuator natural frequency; 0 when not steered, so the
    /// rack's acceleration is 0 whatever the command and it stays at rest.
    pub rack_omega: f64,
}

/// A point of the file's left corner on this side.
fn on_side(side: Side, p: [f64; 3]) -> [f64; 3] {
    match side {
        Side::Left => p,
        Side::Right => [p[0], -p[1], p[2]],
    }
}

/// A body of the file's left corner on this side: CoM mirrored, and the
/// inertia products with one y index (xy, yz) flip (S I S, S = diag(1,-1,1)).
fn body_on_side(side: Side, b: &Body) -> Body {
    match side {
        Side::Left => b.clone(),
        Side::Right => Body {
            mass: b.mass,
            com: on_side(side, b.com),
            inertia: Inertia {
                xy: -b.inertia.xy,
                yz: -b.inertia.yz,
                ..b.inertia.clone()
            },
        },
    }
}

impl Hardpoints {
    /// The file's left-corner hardpoints on this side.
    fn on_side(&self, side: Side) -> Hardpoints {
        let m = |p: [f64; 3]| on_side(side, p);
        Hardpoints {
            uca_front_pivot: m(self.uca_front_pivot),
            uca_rear_pivot: m(self.uca_rear_pivot),
            ubj: m(self.ubj),
            lca_front_pivot: m(self.lca_front_pivot),
            lca_rear_pivot: m(self.lca_rear_pivot),
            lbj: m(self.lbj),
            tie_rod_inner: m(self.tie_rod_inner),
            tie_rod_outer: m(self.tie_rod_outer),
            wheel_centre: m(self.wheel_centre),
            strut_lca_mount: m(self.strut_lca_mount),
            strut_chassis_mount: m(self.strut_chassis_mount),
        }
    }
}

impl Suspension {
    /// The default suspension of PHYSICS.md.
    pub fn default_front_left() -> Self {
        Self::from_json(DEFAULT_JSON, "suspension.json (built in)")
            .expect("the built-in suspension.json is valid (tested)")
    }

    /// The rear-left corner of PHYSICS.md Table A2 (not steered).
    pub fn default_rear_left() -> Self {
        Self::from_json(REAR_LEFT_JSON, "rear_left.json (built in)")
            .expect("the built-in rear_left.json is valid (tested)")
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
        let y_wheel = params.hardpoints.wheel_centre[1];
        if y_wheel <= 0.0 {
            return Err(invalid(
                "hardpoints.wheel_centre",
                format!("y = {y_wheel} must be > 0: {LEFT_ONLY}"),
            ));
        }
        let (rack_mass, rack_omega) =
            match (params.steered, &params.bodies.rack, &params.rack_actuator) {
                (true, Some(rack), Some(actuator)) => {
                    finite_in(
                        "rack_actuator.natural_frequency",
                        actuator.natural_frequency,
                        0.0,
                        true,
                    )?;
                    finite_in("bodies.rack.mass", rack.mass, 0.0, true)?;
                    (
                        rack.mass,
                        2.0 * std::f64::consts::PI * actuator.natural_frequency,
                    )
                }
                (true, None, _) => {
                    return Err(invalid(
                        "bodies.rack",
                        "missing: a steered corner needs its rack's mass".into(),
                    ))
                }
                (true, _, None) => {
                    return Err(invalid(
                        "rack_actuator",
                        "missing: a steered corner needs its rack actuator".into(),
                    ))
                }
                (false, None, None) => (0.0, 0.0),
                (false, rack, _) => {
                    let field = if rack.is_some() {
                        "bodies.rack"
                    } else {
                        "rack_actuator"
                    };
                    return Err(invalid(field, NO_RACK.into()));
                }
            };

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
        let side = params.side;
        let b = &params.bodies;
        let carrier = body("carrier", &body_on_side(side, &b.carrier))?;
        let uca = body("uca", &body_on_side(side, &b.uca))?;
        let lca = body("lca", &body_on_side(side, &b.lca))?;
        let tie_rod = body("tie_rod", &body_on_side(side, &b.tie_rod))?;

        let coms = Coms {
            carrier: carrier.com,
            uca: uca.com,
            lca: lca.com,
            tie_rod: tie_rod.com,
        };
        let geometry = Geometry::new(&params.hardpoints.on_side(side), &coms)
            .map_err(|(field, reason)| invalid(field, reason))?;
        let axis = geometry.tie_rod_axis_design();
        let tie_rod_transverse_inertia =
            0.5 * (tie_rod.inertia.trace() - axis.dot(&(tie_rod.inertia * axis)));

        Ok(Suspension {
            gravity: Vector3::new(0.0, 0.0, -params.gravity),
            rack_omega,
            rack_mass,
            side,
            steered: params.steered,
            params,
            geometry,
            carrier,
            uca,
            lca,
            tie_rod,
            tie_rod_transverse_inertia,
        })
    }

    /// The same corner on `side` (the file's parameters with `side` set).
    pub fn on_side(&self, side: Side) -> Result<Self, PhysicsError> {
        let params = Params {
            side,
            ..self.params.clone()
        };
        Suspension::from_params(params, "suspension on the other side")
    }

    /// The mirror image of this corner in the chassis x-z plane (a left
    /// corner becomes the right one and back).
    pub fn mirrored_in_y(&self) -> Result<Self, PhysicsError> {
        self.on_side(match self.side {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        })
    }

    /// [m] The rack travel this corner is commanded: `s_rack`, or 0 when it
    /// is not steered (the input is ignored).
    pub fn rack_command(&self, s_rack: f64) -> f64 {
        if self.steered {
            s_rack
        } else {
            0.0
        }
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
    fn a_right_corner_is_built_on_the_mirrored_left_file() {
        let left = Suspension::default_front_left();
        let text = edit(|v| v["side"] = "right".into());
        let right = Suspension::from_json(&text, "right.json").unwrap();
        assert_eq!(right.side, Side::Right);
        assert_eq!(right.params.hardpoints, left.params.hardpoints);
        let (l, r) = (
            left.geometry.design_wheel_centre(),
            right.geometry.design_wheel_centre(),
        );
        assert_eq!([r.x, r.y, r.z], [l.x, -l.y, l.z]);
        assert_eq!(right.carrier.com.y, -left.carrier.com.y);
        let (il, ir) = (left.carrier.inertia, right.carrier.inertia);
        assert_eq!(
            [ir[(0, 1)], ir[(1, 2)], ir[(0, 2)]],
            [-il[(0, 1)], -il[(1, 2)], il[(0, 2)]]
        );
        assert_eq!(right.mirrored_in_y().unwrap(), left);
        let e = error_of(&edit(|v| v["side"] = "middle".into()));
        assert!(e.contains("unknown variant `middle`"), "{e}");
    }

    #[test]
    fn the_file_describes_a_left_corner() {
        let text = edit(|v| v["hardpoints"]["wheel_centre"][1] = (-0.6061).into());
        let e = error_of(&text);
        assert!(
            e.contains("`hardpoints.wheel_centre`") && e.contains("\"side\": \"right\""),
            "{e}"
        );
    }

    #[test]
    fn a_rack_exactly_when_steered() {
        let rear = Suspension::default_rear_left();
        assert!(!rear.steered && rear.rack_omega == 0.0 && rear.rack_mass == 0.0);
        assert!(Suspension::default_front_left().steered);
        let text = edit(|v| v["steered"] = false.into());
        let e = error_of(&text);
        assert!(
            e.contains("`bodies.rack`") && e.contains("remove it"),
            "{e}"
        );
        let text = edit(|v| {
            v["bodies"].as_object_mut().unwrap().remove("rack");
        });
        assert!(error_of(&text).contains("`bodies.rack`"));
        let text = edit(|v| {
            v.as_object_mut().unwrap().remove("rack_actuator");
        });
        assert!(error_of(&text).contains("`rack_actuator`"));
        let mut v: serde_json::Value = serde_json::from_str(REAR_LEFT_JSON).unwrap();
        v["rack_actuator"] = serde_json::json!({ "natural_frequency": 30.0 });
        let e = error_of(&v.to_string());
        assert!(
            e.contains("`rack_actuator`") && e.contains("steered"),
            "{e}"
        );
    }

    #[test]
    fn stops_must_be_ordered() {
        let text = edit(|v| v["stops"]["rebound_length"] = 0.3.into());
        assert!(error_of(&text).contains("`stops.rebound_length`"));
    }
}
