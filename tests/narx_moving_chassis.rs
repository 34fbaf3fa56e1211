//! Issue 20 item 3: the NARX on a moving car, on both suites. The maneuver
//! generator's 14-DOF car gives each test maneuver its body motion at the
//! chassis origin, and the generalization suite's car (another model, the
//! networks never saw its loads) its events'; WishbonePhysics on the hub
//! loads and that motion is the reference. WishboneNarx is run three ways, by which chassis-motion
//! channels reach its networks (`ChassisChannels`): none (as trained, on a
//! resting chassis), heave only, all nine. The table it prints is the
//! ablation of weights/REPORT.md:
//!
//! `cargo test --release --test narx_moving_chassis -- --nocapture`

use std::path::{Path, PathBuf};

use wishbone::fmi::model::Model;
use wishbone::generalization;
use wishbone::interface::{CHASSIS_INPUTS, HUB_INPUTS};
use wishbone::maneuvers::{generate_scaled, DEFAULT_SEED, EVENTS};
use wishbone::narx::fmu::{ChassisChannels, NarxFmu};
use wishbone::physics::fmu::PhysicsFmu;

/// Output groups scored: value references of their components.
const GROUPS: [(&str, [u32; 3]); 6] = [
    ("a_wc", [7, 8, 9]),
    ("F_lcas", [10, 11, 12]),
    ("v_wc", [13, 14, 15]),
    ("r_wc", [16, 17, 18]),
    ("F_ch", [43, 44, 45]),
    ("M_ch", [46, 47, 48]),
];
const Q_LCA: u32 = 19;

fn resources<M: Model>(tag: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("wishbone-moving-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for r in M::RESOURCES {
        std::fs::copy(root.join(r.source), dir.join(r.name)).unwrap();
    }
    dir
}

/// Every scored output series of `fmu` over the maneuver's rows
/// (hub inputs then chassis motion), after each step.
fn run<M: Model>(fmu: &mut M, rows: &[[f64; 16]]) -> Vec<Vec<f64>> {
    let vrs: Vec<u32> = HUB_INPUTS
        .iter()
        .chain(&CHASSIS_INPUTS)
        .map(|v| v.vr)
        .collect();
    let outs: Vec<u32> = GROUPS.iter().flat_map(|(_, v)| *v).chain([Q_LCA]).collect();
    let set = |fmu: &mut M, u: &[f64; 16]| {
        for (vr, x) in vrs.iter().zip(u) {
            fmu.set_real(*vr, *x).unwrap();
        }
    };
    set(fmu, &rows[0]);
    fmu.initialize().unwrap();
    let mut y = vec![Vec::with_capacity(rows.len()); outs.len()];
    for u in rows {
        set(fmu, u);
        fmu.step(1e-3).unwrap();
        for (series, vr) in y.iter_mut().zip(&outs) {
            series.push(fmu.get_real(*vr).unwrap());
        }
    }
    y
}

/// Thesis eq. 4-6: MAE over the reference's range (NaN for a constant).
fn nmae(reference: &[f64], estimate: &[f64]) -> f64 {
    let (lo, hi) = reference
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let mae = reference
        .iter()
        .zip(estimate)
        .map(|(r, e)| (r - e).abs())
        .sum::<f64>()
        / reference.len() as f64;
    if hi > lo {
        mae / (hi - lo)
    } else {
        f64::NAN
    }
}

/// Mean nMAE over a group's components (constant components skipped).
fn group_nmae(reference: &[Vec<f64>], estimate: &[Vec<f64>], g: usize) -> f64 {
    let per: Vec<f64> = (3 * g..3 * g + 3)
        .map(|i| nmae(&reference[i], &estimate[i]))
        .filter(|v| v.is_finite())
        .collect();
    per.iter().sum::<f64>() / per.len() as f64
}

/// One row per sample: hub loads, rack command, chassis motion.
fn rows(hub: &[Vec<f64>; 6], s_rack: &[f64], chassis: &[Vec<f64>; 9]) -> Vec<[f64; 16]> {
    (0..s_rack.len())
        .map(|k| {
            std::array::from_fn(|c| match c {
                0..=5 => hub[c][k],
                6 => s_rack[k],
                _ => chassis[c - 7][k],
            })
        })
        .collect()
}

/// The 11 test maneuvers of the thesis suite with their body motion.
fn thesis_suite() -> Vec<(String, Vec<[f64; 16]>)> {
    EVENTS
        .iter()
        .filter(|&&n| n != "racetrack")
        .map(|name| {
            let r = generate_scaled(name, DEFAULT_SEED, 1.0).unwrap().record;
            (name.to_string(), rows(&r.hub_fl, &r.s_rack, &r.chassis))
        })
        .collect()
}

/// The 12 events of the generalization suite with their body motion.
fn generalization_suite() -> Vec<(String, Vec<[f64; 16]>)> {
    generalization::EVENTS
        .iter()
        .map(|name| {
            let e = generalization::generate(name, generalization::DEFAULT_SEED).unwrap();
            (name.to_string(), rows(&e.hub, &e.s_rack, &e.chassis))
        })
        .collect()
}

#[test]
fn the_networks_see_the_chassis_motion_as_the_load_it_puts_on_the_mechanism() {
    for (suite, events, a_wc_limit) in [
        ("thesis", thesis_suite(), 0.02),
        ("generalization", generalization_suite(), 0.02),
    ] {
        ablation(suite, &events, a_wc_limit);
    }
}

/// The three variants on `events`, the table, and the targets for all nine.
fn ablation(suite: &str, events: &[(String, Vec<[f64; 16]>)], a_wc_limit: f64) {
    let physics_dir = resources::<PhysicsFmu>("physics");
    let narx_dir = resources::<NarxFmu>("narx");
    let variants = [
        ("none", ChassisChannels::None),
        ("heave only", ChassisChannels::Heave),
        ("all nine", ChassisChannels::All),
    ];
    // Worst nMAE over the maneuvers, per variant and group (+ q_lca).
    let mut worst = [[0.0_f64; GROUPS.len() + 1]; 3];
    let mut worst_at = [[""; GROUPS.len() + 1]; 3];
    for (name, rows) in events {
        let reference = run(&mut PhysicsFmu::instantiate(&physics_dir).unwrap(), rows);
        for (v, (_, channels)) in variants.iter().enumerate() {
            let mut narx = NarxFmu::instantiate(&narx_dir)
                .unwrap()
                .with_chassis_channels(*channels);
            let y = run(&mut narx, rows);
            let mut scores: Vec<f64> = (0..GROUPS.len())
                .map(|g| group_nmae(&reference, &y, g))
                .collect();
            let q = 3 * GROUPS.len();
            scores.push(nmae(&reference[q], &y[q]));
            for (i, s) in scores.iter().enumerate() {
                if *s > worst[v][i] {
                    worst[v][i] = *s;
                    worst_at[v][i] = name.as_str();
                }
            }
        }
    }
    println!(
        "{suite} suite, worst nMAE from t = 0 over {} events on their car's moving body:",
        events.len()
    );
    let names: Vec<&str> = GROUPS.iter().map(|(n, _)| *n).chain(["q_lca"]).collect();
    println!("| networks see | {} |", names.join(" | "));
    println!("|---|{}", "---|".repeat(names.len()));
    for (v, (label, _)) in variants.iter().enumerate() {
        let cells: Vec<String> = (0..names.len())
            .map(|i| format!("{:.4} ({})", worst[v][i], worst_at[v][i]))
            .collect();
        println!("| {label} | {} |", cells.join(" | "));
    }
    // The chosen route (all nine) is the FMU's, and beats seeing nothing
    // on the generalized coordinate and everything on it.
    let (none, all) = (worst[0], worst[2]);
    let q = GROUPS.len();
    assert!(
        all[q] < none[q],
        "q_lca: all {} vs none {}",
        all[q],
        none[q]
    );
    assert!(
        all[1] < none[1],
        "F_lcas: all {} vs none {}",
        all[1],
        none[1]
    );
    // The targets on a moving chassis, from t = 0: a_wc 0.02,
    // F_lcas 0.005, v_wc 0.02, r_wc 0.01, F_ch and M_ch 0.005.
    for (g, limit) in [a_wc_limit, 0.005, 0.02, 0.01, 0.005, 0.005]
        .iter()
        .enumerate()
    {
        assert!(
            all[g] <= *limit,
            "{suite}: {} {} > {limit}",
            GROUPS[g].0,
            all[g]
        );
    }
}
