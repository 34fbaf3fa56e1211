//! `physics::reference::simulate` and `wishbone reference`: a maneuver file
//! in, the targets file out, agreeing with the FMU model step by step.

use std::path::{Path, PathBuf};
use std::process::Command;

use wishbone::data::{self, Table, MANEUVER_HEADER};
use wishbone::fmi::model::Model;
use wishbone::physics::fmu::PhysicsFmu;
use wishbone::physics::outputs::OUTPUT_NAMES;
use wishbone::physics::reference::{self, targets_header};
use wishbone::physics::Suspension;

fn maneuver(rows: usize) -> Table {
    let t: Vec<f64> = (0..rows).map(|k| k as f64 * 1e-3).collect();
    let w = |f: f64| {
        t.iter()
            .map(|t| (2.0 * std::f64::consts::PI * f * t).sin())
            .collect::<Vec<f64>>()
    };
    let ramp: Vec<f64> = t.iter().map(|t| (t / 0.5).min(1.0)).collect();
    let scale = |a: f64, v: Vec<f64>| {
        v.iter()
            .zip(&ramp)
            .map(|(x, r)| a * x * r)
            .collect::<Vec<f64>>()
    };
    let fz: Vec<f64> = w(1.7)
        .iter()
        .zip(&ramp)
        .map(|(x, r)| r * (692.0 + 300.0 * x))
        .collect();
    Table {
        header: MANEUVER_HEADER.iter().map(|s| s.to_string()).collect(),
        columns: vec![
            t.clone(),
            scale(-250.0, w(0.5)),
            scale(700.0, w(0.8)),
            fz,
            scale(20.0, w(0.6)),
            scale(-60.0, w(1.1)),
            scale(15.0, w(0.4)),
            scale(0.01, w(0.7)),
        ],
    }
}

fn tmp_dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("wishbone-physics-ref-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn targets_follow_the_fmu_model_row_by_row() {
    let man = maneuver(1500);
    let targets = reference::simulate(&man).unwrap();
    assert_eq!(targets.header, targets_header());
    assert_eq!(targets.len(), man.len());
    assert_eq!(targets.column("time").unwrap(), man.column("time").unwrap());

    let mut fmu = PhysicsFmu::new(Suspension::default_front_left());
    let set = |fmu: &mut PhysicsFmu, k: usize| {
        for (i, col) in man.columns[1..].iter().enumerate() {
            fmu.set_real(i as u32, col[k]).unwrap();
        }
    };
    set(&mut fmu, 0);
    fmu.initialize().unwrap();
    // Co-Simulation order: outputs read after each step, before the next
    // row's inputs are set.
    for k in 0..man.len() {
        for (j, name) in OUTPUT_NAMES.iter().enumerate() {
            let v = fmu.get_real(7 + j as u32).unwrap();
            assert_eq!(targets.column(name).unwrap()[k], v, "{name} at row {k}");
        }
        set(&mut fmu, k);
        fmu.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    }
    // Starts at rest: the loads are zero at t = 0, the wheel hangs at droop.
    assert!(targets.column("v_wc_z").unwrap()[0].abs() < 1e-12);
    assert!(targets.column("a_wc_z").unwrap()[0].abs() < 1e-6);
}

/// On a moving chassis the targets are the FMU's with the chassis inputs
/// set row by row; a chassis at rest gives the chassis-fixed targets' bits.
#[test]
fn targets_on_a_moving_chassis_follow_the_fmu_model() {
    let man = maneuver(800);
    let n = man.len();
    let at_rest: [Vec<f64>; 9] = std::array::from_fn(|c| vec![if c == 2 { 9.81 } else { 0.0 }; n]);
    assert_eq!(
        reference::simulate_with(
            &Suspension::default_front_left(),
            &man,
            Some(&at_rest),
            |_| {}
        )
        .unwrap(),
        reference::simulate(&man).unwrap()
    );
    let moving: [Vec<f64>; 9] = std::array::from_fn(|c| {
        (0..n)
            .map(|k| {
                let s = (k as f64 * 1e-3 * (1.0 + c as f64)).sin();
                if c == 2 {
                    9.81 + 2.0 * s
                } else {
                    0.5 * s
                }
            })
            .collect()
    });
    let susp = Suspension::default_front_left();
    let targets = reference::simulate_with(&susp, &man, Some(&moving), |_| {}).unwrap();
    let mut fmu = PhysicsFmu::new(susp);
    let set = |fmu: &mut PhysicsFmu, k: usize| {
        for (i, col) in man.columns[1..].iter().enumerate() {
            fmu.set_real(i as u32, col[k]).unwrap();
        }
        for (c, col) in moving.iter().enumerate() {
            fmu.set_real(34 + c as u32, col[k]).unwrap();
        }
    };
    set(&mut fmu, 0);
    fmu.initialize().unwrap();
    for k in 0..n {
        for (j, name) in OUTPUT_NAMES.iter().enumerate() {
            let v = fmu.get_real(7 + j as u32).unwrap();
            assert_eq!(targets.column(name).unwrap()[k], v, "{name} at row {k}");
        }
        set(&mut fmu, k);
        fmu.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    }
    let short: [Vec<f64>; 9] = std::array::from_fn(|_| vec![0.0; 3]);
    let e = reference::simulate_with(
        &Suspension::default_front_left(),
        &man,
        Some(&short),
        |_| {},
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("3 chassis-motion rows for 800"), "{e}");
}

#[test]
fn a_table_without_an_input_column_is_refused_by_name() {
    let mut man = maneuver(10);
    man.header[7] = "steer".into();
    let e = reference::simulate(&man).unwrap_err().to_string();
    assert!(e.contains("`s_rack`"), "{e}");
}

fn wishbone() -> Command {
    Command::new(env!("CARGO_BIN_EXE_wishbone"))
}

fn write(path: &Path, t: &Table) {
    let header: Vec<&str> = t.header.iter().map(String::as_str).collect();
    let cols: Vec<&[f64]> = t.columns.iter().map(Vec::as_slice).collect();
    data::write_csv(path, &header, &cols).unwrap();
}

#[test]
fn cli_writes_targets_next_to_the_maneuver() {
    let dir = tmp_dir();
    let input = dir.join("wiggle.csv");
    write(&input, &maneuver(300));
    let status = wishbone().arg("reference").arg(&input).status().unwrap();
    assert!(status.success());
    let header = targets_header();
    let back = data::read_csv(&dir.join("wiggle.targets.csv"), &header).unwrap();
    assert_eq!(back, reference::simulate(&maneuver(300)).unwrap());
}

#[test]
fn cli_errors_name_file_line_and_column() {
    let dir = tmp_dir();
    let input = dir.join("broken.csv");
    std::fs::write(
        &input,
        format!(
            "{}\n0,0,0,0,0,0,0,0\n0.001,0,0,abc,0,0,0,0\n",
            MANEUVER_HEADER.join(",")
        ),
    )
    .unwrap();
    let out = wishbone()
        .arg("reference")
        .arg(&input)
        .arg("--out")
        .arg(dir.join("x.csv"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("broken.csv:3: column 4 (`F_wc_z`)"), "{err}");
    let bad_json = dir.join("bad.json");
    std::fs::write(&bad_json, "{\"gravity\": 9.81}").unwrap();
    let out = wishbone()
        .arg("reference")
        .arg(&input)
        .arg("--suspension")
        .arg(&bad_json)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.json") && err.contains("missing field"),
        "{err}"
    );
}
