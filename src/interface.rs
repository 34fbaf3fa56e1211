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
pub const SHARED_UNITS: [Unit; 5] = [
    unit("N", 1, 1, -2, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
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
}
