//! A corner on a chassis at rest is today's chassis-fixed corner to the
//! bit (issue 20 item 1): both FMUs, with the chassis-motion inputs left
//! at their start values, give outputs whose SHA-256 over every output's
//! bits on the eleven test maneuvers (shortened to a quarter) equals the
//! digest recorded from the chassis-fixed FMUs (commit f2d1ce0, the last
//! before the chassis motion), with this same file.
//!
//! Recording: `WISHBONE_RECORD_DIGESTS=1 cargo test --release --test
//! at_rest_bits -- --nocapture` prints the lines of
//! `tests/data/at_rest_digests.txt`.

use std::path::Path;

use sha2::{Digest, Sha256};
use wishbone::fmi::model::Model;
use wishbone::maneuvers::{generate_scaled, DEFAULT_SEED, EVENTS};
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::fmu::PhysicsFmu;

/// The shortened test maneuvers' hub inputs (value references 0..=6).
fn maneuver(name: &str) -> Vec<[f64; 7]> {
    let r = generate_scaled(name, DEFAULT_SEED, 0.25).unwrap().record;
    (0..r.s_rack.len())
        .map(|k| std::array::from_fn(|c| if c < 6 { r.hub_fl[c][k] } else { r.s_rack[k] }))
        .collect()
}

/// SHA-256 of outputs 7..=22 (and NARX's in_envelope) after
/// initialization and every step, hub inputs set, nothing else.
fn digest<M: Model>(fmu: &mut M, loads: &[[f64; 7]], boolean: bool) -> String {
    let mut h = Sha256::new();
    let mut take = |fmu: &M| {
        for vr in 7..=22 {
            h.update(fmu.get_real(vr).unwrap().to_le_bytes());
        }
        if boolean {
            h.update([fmu.get_boolean(0).unwrap() as u8]);
        }
    };
    for (vr, &x) in loads[0].iter().enumerate() {
        fmu.set_real(vr as u32, x).unwrap();
    }
    fmu.initialize().unwrap();
    take(fmu);
    for u in loads {
        for (vr, &x) in u.iter().enumerate() {
            fmu.set_real(vr as u32, x).unwrap();
        }
        fmu.step(1e-3).unwrap();
        take(fmu);
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

fn resources(model: &str) -> std::path::PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("wishbone-at-rest-{}-{model}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let list = if model == "narx" {
        NarxFmu::RESOURCES
    } else {
        PhysicsFmu::RESOURCES
    };
    for r in list {
        std::fs::copy(root.join(r.source), dir.join(r.name)).unwrap();
    }
    dir
}

#[test]
fn a_resting_chassis_gives_the_chassis_fixed_bits_on_the_test_maneuvers() {
    let recorded = include_str!("data/at_rest_digests.txt");
    let (physics_dir, narx_dir) = (resources("physics"), resources("narx"));
    let mut lines = Vec::new();
    for name in EVENTS.iter().filter(|&&n| n != "racetrack") {
        let loads = maneuver(name);
        let mut physics = PhysicsFmu::instantiate(&physics_dir).unwrap();
        let mut narx = NarxFmu::instantiate(&narx_dir).unwrap();
        let line = format!(
            "{name} physics {} narx {}",
            digest(&mut physics, &loads, false),
            digest(&mut narx, &loads, true)
        );
        println!("{line}");
        lines.push(line);
    }
    if std::env::var_os("WISHBONE_RECORD_DIGESTS").is_some() {
        return;
    }
    let want: Vec<&str> = recorded.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(
        lines, want,
        "outputs on a resting chassis differ from the chassis-fixed FMUs'"
    );
}
