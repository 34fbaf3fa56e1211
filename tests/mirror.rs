//! Issue 13 item 4: a right corner from a left-side model. The right
//! physics model (`"side": "right"`: the same code on really mirrored
//! hardpoints and bodies) on the mirror image of a real maneuver's loads
//! equals the left one mirrored to round-off; the right NARX (the left
//! networks on mirrored inputs, outputs mirrored) equals the left one
//! mirrored to the bit. Both through the FMU structs the cdylib exports,
//! instantiated from a resources directory as an importer would.

use std::path::{Path, PathBuf};

use wishbone::fmi::model::Model;
use wishbone::interface::{Side, MIRROR_INPUTS, MIRROR_OUTPUTS};
use wishbone::maneuvers::{generate, DEFAULT_SEED};
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::fmu::PhysicsFmu;
use wishbone::physics::params::{DEFAULT_JSON, REAR_LEFT_JSON};

/// The hub loads and rack command of dlc_50 (the double lane change at
/// 50 km/h, steering both ways), row by row in FMU input order.
fn dlc_50() -> Vec<[f64; 7]> {
    let r = generate("dlc_50", DEFAULT_SEED).unwrap().record;
    (0..r.s_rack.len())
        .map(|k| std::array::from_fn(|c| if c < 6 { r.hub_fl[c][k] } else { r.s_rack[k] }))
        .collect()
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
fn run<M: Model>(fmu: &mut M, loads: &[[f64; 7]]) -> Vec<[f64; 16]> {
    let set = |fmu: &mut M, u: &[f64; 7]| {
        for (vr, &x) in u.iter().enumerate() {
            fmu.set_real(vr as u32, x).unwrap();
        }
    };
    let get =
        |fmu: &M| -> [f64; 16] { std::array::from_fn(|i| fmu.get_real(7 + i as u32).unwrap()) };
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

fn mirrored(loads: &[[f64; 7]]) -> Vec<[f64; 7]> {
    loads
        .iter()
        .map(|u| Side::Right.to_left_inputs(u))
        .collect()
}

#[test]
fn the_sign_tables_name_the_variables_of_both_fmus() {
    for (i, (name, _)) in MIRROR_INPUTS.iter().enumerate() {
        assert_eq!(PhysicsFmu::VARIABLES[i].name, *name);
        assert_eq!(NarxFmu::VARIABLES[i].name, *name);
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
        for (i, (name, _)) in MIRROR_OUTPUTS.iter().enumerate() {
            let range = yl.iter().map(|y| y[i].abs()).fold(0.0, f64::max);
            let dev = yl
                .iter()
                .zip(&yr)
                .map(|(l, r)| (Side::Right.from_left_output(i, l[i]) - r[i]).abs())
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
    let bits = |y: &[f64; 16]| y.map(f64::to_bits);
    let mirror = |y: &[f64; 16]| -> [f64; 16] {
        std::array::from_fn(|i| Side::Right.from_left_output(i, y[i]))
    };
    for (r, l) in yr.iter().zip(&yl) {
        assert_eq!(bits(r), bits(&mirror(l)), "at initialization");
    }
    let mut outside = 0;
    for (k, (ul, ur)) in loads.iter().zip(&right_loads).enumerate() {
        for vr in 0..7 {
            left.set_real(vr, ul[vr as usize]).unwrap();
            right.set_real(vr, ur[vr as usize]).unwrap();
        }
        left.step(1e-3).unwrap();
        right.step(1e-3).unwrap();
        let l: [f64; 16] = std::array::from_fn(|i| left.get_real(7 + i as u32).unwrap());
        let r: [f64; 16] = std::array::from_fn(|i| right.get_real(7 + i as u32).unwrap());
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
