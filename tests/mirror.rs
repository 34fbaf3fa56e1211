//! Issue 13 item 4: a right corner from a left-side model. The right
//! physics model (`"side": "right"`: the same code on really mirrored
//! hardpoints and bodies) on the mirror image of a real maneuver's loads
//! equals the left one mirrored to round-off; the right NARX (the left
//! networks on mirrored inputs, outputs mirrored) equals the left one
//! mirrored to the bit. Both through the FMU structs the cdylib exports,
//! instantiated from a resources directory as an importer would, on a car
//! that moves (the chassis motion's angular velocity and acceleration are
//! axial vectors), with the loads on the chassis among the outputs.

use std::path::{Path, PathBuf};

use wishbone::fmi::model::Model;
use wishbone::interface::{
    input_slot, Side, CHASSIS_INPUTS, CHASSIS_OUTPUT_NAMES, HUB_INPUTS, MIRROR_INPUTS,
    MIRROR_OUTPUTS, VR_CHASSIS_OUTPUT0,
};
use wishbone::maneuvers::{generate, DEFAULT_SEED};
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::fmu::PhysicsFmu;
use wishbone::physics::params::{DEFAULT_JSON, REAR_LEFT_JSON};

/// Inputs and outputs of both FMUs.
const N_IN: usize = 16;
const N_OUT: usize = 40;

/// The hub loads and rack command of dlc_50 (the double lane change at
/// 50 km/h, steering both ways), row by row in FMU input order, on a body
/// that heaves, rolls, pitches and yaws (a lively synthetic motion).
fn dlc_50() -> Vec<[f64; N_IN]> {
    let r = generate("dlc_50", DEFAULT_SEED).unwrap().record;
    (0..r.s_rack.len())
        .map(|k| {
            let w = |f: f64| (2.0 * std::f64::consts::PI * f * k as f64 * 1e-3).sin();
            let chassis = [
                -3.0 * w(0.4),
                5.0 * w(0.25),
                9.81 + 2.0 * w(1.7),
                0.3 * w(0.9),
                -0.2 * w(0.6),
                0.5 * w(0.25),
                2.0 * w(1.3),
                -1.5 * w(0.7),
                1.0 * w(0.5),
            ];
            std::array::from_fn(|c| match c {
                0..=5 => r.hub_fl[c][k],
                6 => r.s_rack[k],
                _ => chassis[c - 7],
            })
        })
        .collect()
}

/// Value references of the inputs in [`N_IN`] order, and of the outputs:
/// a_wc .. camber, then the loads on the chassis.
fn input_vrs() -> [u32; N_IN] {
    let vrs: Vec<u32> = HUB_INPUTS
        .iter()
        .chain(&CHASSIS_INPUTS)
        .map(|v| v.vr)
        .collect();
    vrs.try_into().unwrap()
}
fn output_vr(i: usize) -> u32 {
    if i < 16 {
        7 + i as u32
    } else {
        VR_CHASSIS_OUTPUT0 + (i - 16) as u32
    }
}

/// Output `i` of the left corner as the right corner reports it.
fn mirror_output(i: usize, y: f64) -> f64 {
    if i < 16 {
        Side::Right.from_left_output(i, y)
    } else {
        Side::Right.from_left_chassis_load(i - 16, y)
    }
}

fn output_name(i: usize) -> &'static str {
    if i < 16 {
        MIRROR_OUTPUTS[i].0
    } else {
        CHASSIS_OUTPUT_NAMES[i - 16]
    }
}

/// A suspension file with `"side"` set.
fn with_side(json: &str, side: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
    v["side"] = side.into();
    v.to_string()
}

/// A fresh resources directory holding `files`.
fn resources(tag: &str, files: &[(&str, String)]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wishbone-mirror-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir
}

/// Run an instance through `loads` from its equilibrium at the first row;
/// the 16 outputs after initialization and after every step.
fn run<M: Model>(fmu: &mut M, loads: &[[f64; N_IN]]) -> Vec<[f64; N_OUT]> {
    let set = |fmu: &mut M, u: &[f64; N_IN]| {
        for (vr, &x) in input_vrs().iter().zip(u) {
            fmu.set_real(*vr, x).unwrap();
        }
    };
    let get =
        |fmu: &M| -> [f64; N_OUT] { std::array::from_fn(|i| fmu.get_real(output_vr(i)).unwrap()) };
    set(fmu, &loads[0]);
    fmu.initialize().unwrap();
    let mut out = vec![get(fmu)];
    for u in loads {
        set(fmu, u);
        fmu.step(1e-3).unwrap();
        out.push(get(fmu));
    }
    out
}

fn mirrored(loads: &[[f64; N_IN]]) -> Vec<[f64; N_IN]> {
    loads
        .iter()
        .map(|u| Side::Right.to_left_inputs(u))
        .collect()
}

#[test]
fn the_sign_tables_name_the_variables_of_both_fmus() {
    for (vr, (name, _)) in input_vrs().iter().zip(MIRROR_INPUTS) {
        let of = |table: &[wishbone::fmi::model::Variable]| {
            table.iter().find(|v| v.vr == *vr).unwrap().name
        };
        assert_eq!(of(PhysicsFmu::VARIABLES), name);
        assert_eq!(of(NarxFmu::VARIABLES), name);
        assert!(input_slot(*vr).is_some());
    }
    for (i, (name, _)) in MIRROR_OUTPUTS.iter().enumerate() {
        assert_eq!(PhysicsFmu::VARIABLES[7 + i].name, *name);
        assert_eq!(NarxFmu::VARIABLES[7 + i].name, *name);
    }
}

/// Round-off bound: the right model does the same operations as the left
/// one on numbers of the same magnitude with some signs flipped, so each
/// evaluation differs by a few ulps; the chassis-fixed suspension is
/// damped (no error growth), and 8000 RK4 steps leave the difference many
/// orders below 1e-9 of each output's range over the run. (On x86_64 it is
/// 0: IEEE arithmetic is symmetric in sign, and the mirrored model meets
/// the same magnitudes in the same order.)
const PHYSICS_TOLERANCE: f64 = 1e-9;

#[test]
fn right_physics_on_mirrored_loads_is_the_left_mirrored_to_round_off() {
    let loads = dlc_50();
    let right_loads = mirrored(&loads);
    assert!(
        loads.iter().any(|u| u[6] > 1e-3) && loads.iter().any(|u| u[6] < -1e-3),
        "the maneuver steers both ways"
    );
    for (corner, json) in [("front", DEFAULT_JSON), ("rear", REAR_LEFT_JSON)] {
        let dir = resources(
            &format!("physics-{corner}"),
            &[("suspension.json", with_side(json, "right"))],
        );
        let mut right = PhysicsFmu::instantiate(&dir).unwrap();
        assert_eq!(right.suspension().side, Side::Right);
        let dir = resources(
            &format!("physics-{corner}-left"),
            &[("suspension.json", json.to_string())],
        );
        let mut left = PhysicsFmu::instantiate(&dir).unwrap();
        let yl = run(&mut left, &loads);
        let yr = run(&mut right, &right_loads);
        let mut worst = (0.0_f64, "");
        for i in 0..N_OUT {
            let name = output_name(i);
            let range = yl.iter().map(|y| y[i].abs()).fold(0.0, f64::max);
            let dev = yl
                .iter()
                .zip(&yr)
                .map(|(l, r)| (mirror_output(i, l[i]) - r[i]).abs())
                .fold(0.0, f64::max);
            assert!(
                dev <= PHYSICS_TOLERANCE * range,
                "{corner} {name}: {dev:e} on {range:e}"
            );
            if dev / range > worst.0 {
                worst = (dev / range, name);
            }
        }
        // Not a sign flip of the same numbers: the geometry really is mirrored.
        assert!(yr[0][10] < -0.6, "r_wc_y {}", yr[0][10]);
        match worst {
            (0.0, _) => println!(
                "{corner}: bit-identical to the mirrored left corner over {} steps",
                loads.len()
            ),
            (dev, name) => println!(
                "{corner}: worst relative deviation {dev:e} ({name}) over {} steps",
                loads.len()
            ),
        }
    }
}

/// The shipped NARX resources with the given suspension file.
fn narx_resources(tag: &str, suspension: String) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files: Vec<(&str, String)> = NarxFmu::RESOURCES
        .iter()
        .map(|r| {
            let text = if r.name == "suspension.json" {
                suspension.clone()
            } else {
                std::fs::read_to_string(root.join(r.source)).unwrap()
            };
            (r.name, text)
        })
        .collect();
    resources(tag, &files)
}

#[test]
fn right_narx_on_mirrored_loads_is_the_left_mirrored_to_the_bit() {
    let loads = dlc_50();
    let right_loads = mirrored(&loads);
    let mut left = NarxFmu::instantiate(&narx_resources("narx-left", DEFAULT_JSON.into())).unwrap();
    let mut right = NarxFmu::instantiate(&narx_resources(
        "narx-right",
        with_side(DEFAULT_JSON, "right"),
    ))
    .unwrap();
    // Initialization and one step at the first row, then the whole run.
    let yl = run(&mut left, &loads[..1]);
    let yr = run(&mut right, &right_loads[..1]);
    let bits = |y: &[f64; N_OUT]| y.map(f64::to_bits);
    let mirror =
        |y: &[f64; N_OUT]| -> [f64; N_OUT] { std::array::from_fn(|i| mirror_output(i, y[i])) };
    for (r, l) in yr.iter().zip(&yl) {
        assert_eq!(bits(r), bits(&mirror(l)), "at initialization");
    }
    let mut outside = 0;
    for (k, (ul, ur)) in loads.iter().zip(&right_loads).enumerate() {
        for (j, vr) in input_vrs().iter().enumerate() {
            left.set_real(*vr, ul[j]).unwrap();
            right.set_real(*vr, ur[j]).unwrap();
        }
        left.step(1e-3).unwrap();
        right.step(1e-3).unwrap();
        let l: [f64; N_OUT] = std::array::from_fn(|i| left.get_real(output_vr(i)).unwrap());
        let r: [f64; N_OUT] = std::array::from_fn(|i| right.get_real(output_vr(i)).unwrap());
        assert_eq!(bits(&r), bits(&mirror(&l)), "step {k}: {r:?} vs {l:?}");
        let env = left.get_boolean(0).unwrap();
        assert_eq!(right.get_boolean(0).unwrap(), env, "in_envelope at {k}");
        // An excursion logs its advisory on both at the same sample.
        assert_eq!(
            left.take_warning().is_some(),
            right.take_warning().is_some(),
            "warning at {k}"
        );
        if !env {
            outside += 1;
        }
    }
    assert!(
        right.get_real(17).unwrap() < -0.5,
        "r_wc_y of a right corner"
    );
    println!(
        "NARX: {} steps bit-identical to the mirrored left corner ({outside} samples outside the envelope on both)",
        loads.len()
    );
}
