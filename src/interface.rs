//! The interface both Wishbone FMUs share (ARCHITECTURE.md): the seven hub
//! inputs and the nine chassis-motion inputs with their start values, the
//! wrench and joint reactions on the chassis as outputs, their mirror
//! rules, and the units of every shared variable.
//! Written once here, so `WishbonePhysics` and `WishboneNarx` cannot drift
//! apart and a vehicle model can swap one for the other.

use crate::fmi::model::{Unit, Variability, Variable};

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

/// [m/s2] The specific force of a chassis at rest (+g up): the start value
/// of `f_ch_z`, and the `gravity` the FMUs accept in their suspension file
/// (gravity reaches them through `f_ch_z`; a vehicle model with another
/// gravity gives it there).
pub const REST_F_CH_Z: f64 = 9.81;

/// First value reference of the chassis-motion inputs (after the physics
/// model's states and derivatives, so no earlier reference moves).
pub const VR_CHASSIS_INPUT0: u32 = 34;
/// First value reference of the chassis-load outputs.
pub const VR_CHASSIS_OUTPUT0: u32 = VR_CHASSIS_INPUT0 + 9;

/// The motion of the chassis frame (PHYSICS.md: origin at the front-axle
/// centre on the ground, chassis axes) as a vehicle model or an IMU at the
/// origin gives it. Value references 34..=42 in both FMUs. Start values:
/// a car at rest, so an FMU with these unconnected gives the
/// chassis-fixed results bit for bit.
pub const CHASSIS_INPUTS: [Variable; 9] = [
    Variable::input(
        "f_ch_x",
        34,
        "m/s2",
        0.0,
        "Specific force (acceleration minus gravity) of the chassis origin, chassis x",
    ),
    Variable::input(
        "f_ch_y",
        35,
        "m/s2",
        0.0,
        "Specific force (acceleration minus gravity) of the chassis origin, chassis y",
    ),
    Variable::input(
        "f_ch_z",
        36,
        "m/s2",
        REST_F_CH_Z,
        "Specific force (acceleration minus gravity) of the chassis origin, chassis z (+g at rest)",
    ),
    Variable::input(
        "w_ch_x",
        37,
        "rad/s",
        0.0,
        "Angular velocity of the chassis, chassis x (roll rate)",
    ),
    Variable::input(
        "w_ch_y",
        38,
        "rad/s",
        0.0,
        "Angular velocity of the chassis, chassis y (pitch rate)",
    ),
    Variable::input(
        "w_ch_z",
        39,
        "rad/s",
        0.0,
        "Angular velocity of the chassis, chassis z (yaw rate)",
    ),
    Variable::input(
        "dw_ch_x",
        40,
        "rad/s2",
        0.0,
        "Angular acceleration of the chassis, chassis x",
    ),
    Variable::input(
        "dw_ch_y",
        41,
        "rad/s2",
        0.0,
        "Angular acceleration of the chassis, chassis y",
    ),
    Variable::input(
        "dw_ch_z",
        42,
        "rad/s2",
        0.0,
        "Angular acceleration of the chassis, chassis z",
    ),
];

/// Names of [`CHASSIS_INPUTS`], in value-reference order.
pub const CHASSIS_INPUT_NAMES: [&str; 9] = [
    "f_ch_x", "f_ch_y", "f_ch_z", "w_ch_x", "w_ch_y", "w_ch_z", "dw_ch_x", "dw_ch_y", "dw_ch_z",
];

/// Every input of both FMUs in the order the models keep them: the hub
/// inputs, then the chassis motion.
pub const INPUT_NAMES: [&str; 16] = crate::fmi::model::concat(HUB_INPUT_NAMES, CHASSIS_INPUT_NAMES);

/// The slot of input value reference `vr` in [`INPUT_NAMES`] order.
pub const fn input_slot(vr: u32) -> Option<usize> {
    match vr {
        0..=6 => Some(vr as usize),
        34..=42 => Some((vr - VR_CHASSIS_INPUT0) as usize + 7),
        _ => None,
    }
}

/// The loads of the corner on the chassis: name, unit, description, in
/// value-reference order from [`VR_CHASSIS_OUTPUT0`]. The joints' forces
/// are `physics::reactions::ChassisLoads`' fields.
const CHASSIS_OUTPUT_ROWS: [(&str, &str, &str); 24] = [
    ("F_ch_x", "N", "Total force of the corner on the chassis through every chassis-side joint, chassis x"),
    ("F_ch_y", "N", "Total force of the corner on the chassis through every chassis-side joint, chassis y"),
    ("F_ch_z", "N", "Total force of the corner on the chassis through every chassis-side joint, chassis z"),
    ("M_ch_x", "N.m", "Moment of the corner's forces on the chassis about the chassis origin, chassis x"),
    ("M_ch_y", "N.m", "Moment of the corner's forces on the chassis about the chassis origin, chassis y"),
    ("M_ch_z", "N.m", "Moment of the corner's forces on the chassis about the chassis origin, chassis z"),
    ("F_uca_f_x", "N", "Force of the upper control arm on the chassis at its front pivot, chassis x (axial force split half and half)"),
    ("F_uca_f_y", "N", "Force of the upper control arm on the chassis at its front pivot, chassis y"),
    ("F_uca_f_z", "N", "Force of the upper control arm on the chassis at its front pivot, chassis z"),
    ("F_uca_r_x", "N", "Force of the upper control arm on the chassis at its rear pivot, chassis x (axial force split half and half)"),
    ("F_uca_r_y", "N", "Force of the upper control arm on the chassis at its rear pivot, chassis y"),
    ("F_uca_r_z", "N", "Force of the upper control arm on the chassis at its rear pivot, chassis z"),
    ("F_lca_f_x", "N", "Force of the lower control arm on the chassis at its front pivot, chassis x (axial force split half and half)"),
    ("F_lca_f_y", "N", "Force of the lower control arm on the chassis at its front pivot, chassis y"),
    ("F_lca_f_z", "N", "Force of the lower control arm on the chassis at its front pivot, chassis z"),
    ("F_lca_r_x", "N", "Force of the lower control arm on the chassis at its rear pivot, chassis x (axial force split half and half)"),
    ("F_lca_r_y", "N", "Force of the lower control arm on the chassis at its rear pivot, chassis y"),
    ("F_lca_r_z", "N", "Force of the lower control arm on the chassis at its rear pivot, chassis z"),
    ("F_sd_top_x", "N", "Force of the spring/damper on the chassis at its top mount, chassis x"),
    ("F_sd_top_y", "N", "Force of the spring/damper on the chassis at its top mount, chassis y"),
    ("F_sd_top_z", "N", "Force of the spring/damper on the chassis at its top mount, chassis z"),
    ("F_tr_in_x", "N", "Force on the chassis at the tie rod's inner joint (through the rack with its inertia and actuator, or the toe link's chassis joint), chassis x"),
    ("F_tr_in_y", "N", "Force on the chassis at the tie rod's inner joint, chassis y"),
    ("F_tr_in_z", "N", "Force on the chassis at the tie rod's inner joint, chassis z"),
];

/// Names of the chassis-load outputs, in value-reference order.
pub const CHASSIS_OUTPUT_NAMES: [&str; 24] = {
    let mut out = [""; 24];
    let mut i = 0;
    while i < 24 {
        out[i] = CHASSIS_OUTPUT_ROWS[i].0;
        i += 1;
    }
    out
};

/// The chassis-load outputs of a model whose outputs have `variability`
/// and depend directly on `dependencies`, but for the strut's top-mount
/// force, which is its law on the strut's motion (`strut_dependencies`,
/// as `F_lcas`'): honest dependencies keep Simulink from false loops.
pub const fn chassis_outputs(
    variability: Variability,
    dependencies: &'static [&'static str],
    strut_dependencies: &'static [&'static str],
) -> [Variable; 24] {
    let mut out = [Variable::output("", 0, "", Variability::Continuous, "", &[]); 24];
    let mut i = 0;
    while i < 24 {
        let (name, unit, description) = CHASSIS_OUTPUT_ROWS[i];
        let strut = i >= 18 && i < 21;
        out[i] = Variable::output(
            name,
            VR_CHASSIS_OUTPUT0 + i as u32,
            unit,
            variability,
            description,
            if strut {
                strut_dependencies
            } else {
                dependencies
            },
        );
        i += 1;
    }
    out
}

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
/// [`INPUT_NAMES`] order: the single source of truth for both FMUs and
/// their tests. A reflection y -> -y keeps the x and z components of a polar
/// vector (force) and flips y; an axial vector (torque) keeps y and flips x
/// and z. Frame C of a right corner is the chassis axes at design (x
/// forward, y left, z up) like the left one's, and it turns with the mirrored
/// carrier (R_right = S R_left S, S = diag(1, -1, 1)), so the rules apply to
/// the frame-C components unchanged. `s_rack` is a displacement along y:
/// the rack of a right corner moving to +y (inboard) mirrors the left rack
/// moving to -y (inboard), so it flips. The chassis' specific force is a
/// polar vector (y flips); its angular velocity and acceleration are axial
/// (x and z flip: a right corner's roll and yaw are the mirror's opposite).
pub const MIRROR_INPUTS: [(&str, f64); 16] = [
    ("F_wc_x", 1.0),
    ("F_wc_y", -1.0),
    ("F_wc_z", 1.0),
    ("M_wc_x", -1.0),
    ("M_wc_y", 1.0),
    ("M_wc_z", -1.0),
    ("s_rack", -1.0),
    ("f_ch_x", 1.0),
    ("f_ch_y", -1.0),
    ("f_ch_z", 1.0),
    ("w_ch_x", -1.0),
    ("w_ch_y", 1.0),
    ("w_ch_z", -1.0),
    ("dw_ch_x", -1.0),
    ("dw_ch_y", 1.0),
    ("dw_ch_z", -1.0),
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

/// How each chassis-load output changes under the mirror, in
/// [`CHASSIS_OUTPUT_NAMES`] order: forces are polar (y flips), the moment
/// axial (x and z flip). The pivots keep their names: x is not mirrored.
pub const MIRROR_CHASSIS_OUTPUTS: [f64; 24] = {
    let mut out = [1.0; 24];
    let mut i = 0;
    while i < 24 {
        let axial = i >= 3 && i < 6;
        let component = i % 3;
        out[i] = match (axial, component) {
            (false, 1) | (true, 0) | (true, 2) => -1.0,
            _ => 1.0,
        };
        i += 1;
    }
    out
};

impl Side {
    /// The inputs of this corner as the left corner sees them (and back:
    /// the mirror is its own inverse). Exact: a sign change.
    pub fn to_left_inputs(self, inputs: &[f64; 16]) -> [f64; 16] {
        std::array::from_fn(|i| self.sign(MIRROR_INPUTS[i].1) * inputs[i])
    }

    /// Output `i` (in [`MIRROR_OUTPUTS`] order) of the left corner as this
    /// corner reports it. Exact: a sign change.
    pub fn from_left_output(self, i: usize, value: f64) -> f64 {
        self.sign(MIRROR_OUTPUTS[i].1) * value
    }

    /// Chassis-load output `i` (in [`CHASSIS_OUTPUT_NAMES`] order) of the
    /// left corner as this corner reports it.
    pub fn from_left_chassis_load(self, i: usize, value: f64) -> f64 {
        self.sign(MIRROR_CHASSIS_OUTPUTS[i]) * value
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
pub const SHARED_UNITS: [Unit; 8] = [
    unit("N", 1, 1, -2, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("rad", 0, 0, 0, 1),
    unit("rad/s", 0, 0, -1, 1),
    unit("rad/s2", 0, 0, -2, 1),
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
        assert_eq!(MIRROR_INPUTS.len(), INPUT_NAMES.len());
        for ((name, _), input) in MIRROR_INPUTS.iter().zip(INPUT_NAMES) {
            assert_eq!(*name, input);
        }
        for (i, v) in CHASSIS_INPUTS.iter().enumerate() {
            assert_eq!(v.name, CHASSIS_INPUT_NAMES[i]);
            assert_eq!(input_slot(v.vr), Some(7 + i));
        }
        for (i, v) in HUB_INPUTS.iter().enumerate() {
            assert_eq!(input_slot(v.vr), Some(i));
        }
        // Polar forces flip y; the axial moment keeps y.
        assert_eq!(
            MIRROR_CHASSIS_OUTPUTS[..6],
            [1.0, -1.0, 1.0, -1.0, 1.0, -1.0]
        );
        assert_eq!(MIRROR_CHASSIS_OUTPUTS[21..], [1.0, -1.0, 1.0]);
        for ((name, _), output) in MIRROR_OUTPUTS
            .iter()
            .zip(crate::physics::outputs::OUTPUT_NAMES)
        {
            assert_eq!(*name, output);
        }
        let u: [f64; 16] = std::array::from_fn(|i| i as f64 + 1.0);
        assert_eq!(Side::Left.to_left_inputs(&u), u);
        assert_eq!(
            Side::Right.to_left_inputs(&u),
            [
                1.0, -2.0, 3.0, -4.0, 5.0, -6.0, -7.0, 8.0, -9.0, 10.0, -11.0, 12.0, -13.0, -14.0,
                15.0, -16.0
            ]
        );
        assert_eq!(Side::Right.from_left_output(10, 0.6061), -0.6061);
        assert_eq!(Side::Right.from_left_output(14, 0.01), 0.01);
    }
}
