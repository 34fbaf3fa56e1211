//! The interface both Wishbone FMUs share (ARCHITECTURE.md): the seven
//! inputs with their start values, and the units of every shared variable.
//! Written once here, so `WishbonePhysics` and `WishboneNarx` cannot drift
//! apart and a vehicle model can swap one for the other.

use crate::fmi::model::{Unit, Variable};

/// [N] The static front-left wheel load the suspension is designed for
/// (PHYSICS.md T3: the wheel centre at design height, gravity on). It is
/// the start value of `F_wc_z`, so an importer that runs an FMU unconnected
/// (fmusim, OMSimulator, the Compliance Checker) sees a car at rest at
/// design height, inside the surrogate's envelope, not a wheel hanging on
/// its rebound stop.
pub const DESIGN_F_WC_Z: f64 = 691.6;

/// Value references 0..=6, the same in both FMUs. Start values: the car at
/// rest, straight ahead ([`DESIGN_F_WC_Z`], everything else 0).
pub const HUB_INPUTS: [Variable; 7] = [
    Variable::input(
        "F_wc_x",
        0,
        "N",
        0.0,
        "Force of the tyre on the wheel carrier at the wheel centre, x of wheel-carrier frame C",
    ),
    Variable::input(
        "F_wc_y",
        1,
        "N",
        0.0,
        "Force of the tyre on the wheel carrier at the wheel centre, y of frame C",
    ),
    Variable::input(
        "F_wc_z",
        2,
        "N",
        DESIGN_F_WC_Z,
        "Force of the tyre on the wheel carrier at the wheel centre, z of frame C",
    ),
    Variable::input(
        "M_wc_x",
        3,
        "N.m",
        0.0,
        "Torque of the tyre on the wheel carrier about the wheel centre, x of frame C",
    ),
    Variable::input(
        "M_wc_y",
        4,
        "N.m",
        0.0,
        "Torque of the tyre on the wheel carrier about the wheel centre, y of frame C",
    ),
    Variable::input(
        "M_wc_z",
        5,
        "N.m",
        0.0,
        "Torque of the tyre on the wheel carrier about the wheel centre, z of frame C",
    ),
    Variable::input(
        "s_rack",
        6,
        "m",
        0.0,
        "Commanded steering-rack displacement, + = rack moves to +y (toe-out of this wheel)",
    ),
];

/// Start values of [`HUB_INPUTS`], in value-reference order: what the
/// models take back at `fmi2Reset`.
pub const HUB_INPUT_STARTS: [f64; 7] = {
    let mut out = [0.0; 7];
    let mut i = 0;
    while i < 7 {
        out[i] = match HUB_INPUTS[i].start {
            Some(x) => x,
            None => panic!("every input has a start value"),
        };
        i += 1;
    }
    out
};

/// Names of [`HUB_INPUTS`], in value-reference order.
pub const HUB_INPUT_NAMES: [&str; 7] = [
    "F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z", "s_rack",
];

/// Which side of the car a corner is on. A suspension file always describes
/// a left corner (wheel centre at +y); `"side": "right"` makes the model the
/// mirror image of it in the chassis x-z plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Side {
    #[default]
    Left,
    Right,
}

impl Side {
    /// The name of the JSON field's value and of `--side`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// `--side left|right`.
    pub fn parse(s: &str) -> Result<Side, String> {
        match s {
            "left" => Ok(Side::Left),
            "right" => Ok(Side::Right),
            _ => Err(format!(
                "unknown side `{s}` in --side (choose left or right)"
            )),
        }
    }
}

/// How each input changes between a left corner and its mirror image, in
/// [`HUB_INPUT_NAMES`] order: the single source of truth for both FMUs and
/// their tests. A reflection y -> -y keeps the x and z components of a polar
/// vector (force) and flips y; an axial vector (torque) keeps y and flips x
/// and z. Frame C of a right corner is the chassis axes at design (x
/// forward, y left, z up) like the left one's, and it turns with the mirrored
/// carrier (R_right = S R_left S, S = diag(1, -1, 1)), so the rules apply to
/// the frame-C components unchanged. `s_rack` is a displacement along y:
/// the rack of a right corner moving to +y (inboard) mirrors the left rack
/// moving to -y (inboard), so it flips.
pub const MIRROR_INPUTS: [(&str, f64); 7] = [
    ("F_wc_x", 1.0),
    ("F_wc_y", -1.0),
    ("F_wc_z", 1.0),
    ("M_wc_x", -1.0),
    ("M_wc_y", 1.0),
    ("M_wc_z", -1.0),
    ("s_rack", -1.0),
];

/// How each output changes under the mirror, in output value-reference
/// order (a_wc_x .. camber, the same in both FMUs). a_wc, F_lcas, v_wc and
/// r_wc are polar vectors in the chassis frame: y flips. q_lca is measured
/// bump-positive on either side (the LCA axis points forward on the left and
/// rearward on the right), l_sd is a length: both stay. Toe-in (front of the
/// wheel inboard) and camber (top of the wheel inboard negative) are defined
/// against the corner's own outboard direction, so they are the same
/// physical quantity on both sides and stay: the right spin axis is S times
/// the left one, and toe = atan2(a_x, side a_y), camber = -asin(a_z) do not
/// change (`physics::kinematics`).
pub const MIRROR_OUTPUTS: [(&str, f64); 16] = [
    ("a_wc_x", 1.0),
    ("a_wc_y", -1.0),
    ("a_wc_z", 1.0),
    ("F_lcas_x", 1.0),
    ("F_lcas_y", -1.0),
    ("F_lcas_z", 1.0),
    ("v_wc_x", 1.0),
    ("v_wc_y", -1.0),
    ("v_wc_z", 1.0),
    ("r_wc_x", 1.0),
    ("r_wc_y", -1.0),
    ("r_wc_z", 1.0),
    ("q_lca", 1.0),
    ("l_sd", 1.0),
    ("toe", 1.0),
    ("camber", 1.0),
];

impl Side {
    /// The inputs of this corner as the left corner sees them (and back:
    /// the mirror is its own inverse). Exact: a sign change.
    pub fn to_left_inputs(self, inputs: &[f64; 7]) -> [f64; 7] {
        std::array::from_fn(|i| self.sign(MIRROR_INPUTS[i].1) * inputs[i])
    }

    /// Output `i` (in [`MIRROR_OUTPUTS`] order) of the left corner as this
    /// corner reports it. Exact: a sign change.
    pub fn from_left_output(self, i: usize, value: f64) -> f64 {
        self.sign(MIRROR_OUTPUTS[i].1) * value
    }

    fn sign(self, mirrored: f64) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => mirrored,
        }
    }
}

const fn unit(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
    Unit {
        name,
        kg,
        m,
        s,
        rad,
    }
}

/// Units of the inputs and of the outputs both FMUs have.
pub const SHARED_UNITS: [Unit; 6] = [
    unit("N", 1, 1, -2, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("rad", 0, 0, 0, 1),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn input_names_follow_the_table_and_the_csv_header() {
        for (v, name) in HUB_INPUTS.iter().zip(HUB_INPUT_NAMES) {
            assert_eq!(v.name, name);
        }
        assert_eq!(&crate::data::MANEUVER_HEADER[1..], &HUB_INPUT_NAMES);
    }

    #[test]
    fn mirror_tables_follow_the_variable_order() {
        for ((name, _), input) in MIRROR_INPUTS.iter().zip(HUB_INPUT_NAMES) {
            assert_eq!(*name, input);
        }
        for ((name, _), output) in MIRROR_OUTPUTS
            .iter()
            .zip(crate::physics::outputs::OUTPUT_NAMES)
        {
            assert_eq!(*name, output);
        }
        let u = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        assert_eq!(Side::Left.to_left_inputs(&u), u);
        assert_eq!(
            Side::Right.to_left_inputs(&u),
            [1.0, -2.0, 3.0, -4.0, 5.0, -6.0, -7.0]
        );
        assert_eq!(Side::Right.from_left_output(10, 0.6061), -0.6061);
        assert_eq!(Side::Right.from_left_output(14, 0.01), 0.01);
    }
}
