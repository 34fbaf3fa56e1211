//! `wishbone pipeline` end to end, as a user runs it: a run into an empty
//! directory gives both FMUs and the reports; a second run skips every
//! stage and leaves every byte; a changed geometry re-runs the physics
//! targets and the training but not the hub loads; a bad geometry is
//! refused naming the file, the field and the fault; a user's CSV pairs
//! through a mapping file train the networks and are scored against their
//! own targets.
//!
//! The training budget is the smallest that trains (1 restart of 2 + 2
//! epochs): the networks are not the point here, and the comparison
//! through fmpy already takes a minute per run.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::SystemTime;

use wishbone::data::{read_csv, read_csv_any, write_csv, Table, MANEUVER_HEADER};
use wishbone::maneuvers::{generate_scaled, Axle};
use wishbone::physics::params::DEFAULT_JSON;
use wishbone::physics::reference::simulate;

const STAGES: [&str; 9] = [
    "maneuvers",
    "excitation",
    "targets",
    "train_a_wc",
    "train_q_lca",
    "envelope",
    "training_report",
    "package",
    "compare",
];

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wishbone-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn pipeline(out: &Path, extra: &[&str]) -> Output {
    let output = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .arg("pipeline")
        .arg("--out")
        .arg(out)
        .args(["--epochs-ol", "2", "--epochs-cl", "2", "--restarts", "1"])
        .args(["--threads", "2"])
        .args(extra)
        .output()
        .expect("running wishbone pipeline");
    eprintln!("{}", String::from_utf8_lossy(&output.stderr));
    println!("{}", String::from_utf8_lossy(&output.stdout));
    output
}

/// Every file under `dir` with its bytes and modification time.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, (Vec<u8>, SystemTime)> {
    let mut files = BTreeMap::new();
    let mut todo = vec![dir.to_owned()];
    while let Some(d) = todo.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                todo.push(path);
            } else {
                let modified = path.metadata().unwrap().modified().unwrap();
                files.insert(path.clone(), (std::fs::read(&path).unwrap(), modified));
            }
        }
    }
    files
}

fn ran(stdout: &str, stage: &str) -> bool {
    stdout.contains(&format!("pipeline: {stage}: running"))
}

fn up_to_date(stdout: &str, stage: &str) -> bool {
    stdout.contains(&format!("pipeline: {stage}: up to date"))
}

#[test]
fn pipeline_builds_skips_and_follows_the_geometry() {
    let dir = temp_dir("pipeline");
    let out = dir.join("run");

    let first = pipeline(&out, &[]);
    assert!(first.status.success(), "first run failed");
    let stdout = String::from_utf8_lossy(&first.stdout);
    for stage in STAGES {
        assert!(ran(&stdout, stage), "first run: {stage} did not run");
    }
    for file in [
        "fmu/WishboneNarx.fmu",
        "fmu/WishbonePhysics.fmu",
        "weights/a_wc_s_rack.json",
        "weights/q_lca.json",
        "weights/envelope.json",
        "report/training.md",
        "report/table.md",
        "report/dlc_30.png",
        "data/racetrack.targets.csv",
    ] {
        assert!(out.join(file).is_file(), "{file} missing");
    }
    let training = std::fs::read_to_string(out.join("report/training.md")).unwrap();
    assert!(training.contains("| a_wc |") && training.contains("| q_lca |"));

    let before = snapshot(&out);
    let second = pipeline(&out, &[]);
    assert!(second.status.success(), "second run failed");
    let stdout = String::from_utf8_lossy(&second.stdout);
    for stage in STAGES {
        assert!(
            up_to_date(&stdout, stage),
            "second run: {stage} not skipped"
        );
    }
    assert!(
        snapshot(&out) == before,
        "the second run changed bytes or time stamps"
    );

    // l_0 + 1 mm: another spring preload, so other targets and networks.
    let mut geometry: serde_json::Value = serde_json::from_str(DEFAULT_JSON).unwrap();
    let l_0 = geometry["spring"]["l_0"].as_f64().unwrap();
    geometry["spring"]["l_0"] = (l_0 + 0.001).into();
    let edited = dir.join("longer_spring.json");
    std::fs::write(&edited, geometry.to_string()).unwrap();
    let third = pipeline(&out, &["--geometry", edited.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&third.stdout);
    for stage in ["maneuvers", "excitation", "envelope"] {
        assert!(up_to_date(&stdout, stage), "new geometry: {stage} re-ran");
    }
    for stage in ["targets", "train_a_wc", "train_q_lca", "package"] {
        assert!(ran(&stdout, stage), "new geometry: {stage} did not run");
    }
    let targets = |files: &BTreeMap<_, (Vec<u8>, _)>| {
        files[&out.join("data/racetrack.targets.csv")].0.clone()
    };
    assert!(targets(&snapshot(&out)) != targets(&before));
    assert!(third.status.success(), "third run failed");
    assert!(ran(&stdout, "compare"));
    // The packaged physics FMU carries the new geometry.
    let physics_fmu = |files: &BTreeMap<PathBuf, (Vec<u8>, SystemTime)>| {
        files[&out.join("fmu/WishbonePhysics.fmu")].0.clone()
    };
    assert!(
        physics_fmu(&snapshot(&out)) != physics_fmu(&before),
        "the physics FMU did not change"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_geometry_names_the_file_the_field_and_the_fault() {
    let dir = temp_dir("pipeline-bad");
    let cases = [
        (
            "mistyped.json",
            ("spring", "k_S"),
            serde_json::json!("soft"),
            "invalid type: string \"soft\", expected f64",
        ),
        (
            "negative.json",
            ("bodies", "rack"),
            serde_json::json!({"mass": -1.0}),
            "must be finite and > 0",
        ),
    ];
    for (file, (group, field), value, fault) in cases {
        let mut geometry: serde_json::Value = serde_json::from_str(DEFAULT_JSON).unwrap();
        geometry[group][field] = value;
        let path = dir.join(file);
        std::fs::write(&path, serde_json::to_string_pretty(&geometry).unwrap()).unwrap();
        let out = dir.join("run");
        let output = pipeline(&out, &["--geometry", path.to_str().unwrap()]);
        assert!(!output.status.success());
        let stderr = String::from_utf8_lossy(&output.stderr);
        let name = if group == "bodies" {
            "`bodies.rack.mass`".to_string()
        } else {
            format!("`{group}.{field}`")
        };
        assert!(
            stderr.contains(&path.display().to_string())
                && stderr.contains(&name)
                && stderr.contains(fault),
            "{stderr}"
        );
        assert!(!out.exists(), "a refused geometry started the stages");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A rig's files of one event: other column names, kN, mm and deg, every
/// 2 ms; made from our generator and physics so the answer is known.
fn rig_files(dir: &Path, name: &str) -> (PathBuf, PathBuf) {
    let m = generate_scaled(name, 1, 0.5).unwrap();
    let u = read_csv(&m.write_csv(dir, Axle::Front).unwrap(), &MANEUVER_HEADER).unwrap();
    let y = simulate(&u).unwrap();
    let every_2_ms =
        |c: &[f64], scale: f64| -> Vec<f64> { c.iter().step_by(2).map(|v| v * scale).collect() };
    let col = |t: &Table, n: &str| t.column(n).unwrap().to_vec();
    let (ui, yi) = (
        dir.join(format!("rig_{name}.csv")),
        dir.join(format!("rig_{name}_out.csv")),
    );
    let u_cols: Vec<Vec<f64>> = [
        ("time", 1.0),
        ("F_wc_x", 1e-3),
        ("F_wc_y", 1e-3),
        ("F_wc_z", 1e-3),
        ("M_wc_x", 1.0),
        ("M_wc_y", 1.0),
        ("M_wc_z", 1.0),
        ("s_rack", 1e3),
    ]
    .iter()
    .map(|&(n, s)| every_2_ms(&col(&u, n), s))
    .collect();
    let u_refs: Vec<&[f64]> = u_cols.iter().map(Vec::as_slice).collect();
    write_csv(
        &ui,
        &["t", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "rack"],
        &u_refs,
    )
    .unwrap();
    let y_cols: Vec<Vec<f64>> = [
        ("time", 1.0),
        ("a_wc_x", 1.0),
        ("a_wc_y", 1.0),
        ("a_wc_z", 1.0),
        ("q_lca", 180.0 / std::f64::consts::PI),
    ]
    .iter()
    .map(|&(n, s)| every_2_ms(&col(&y, n), s))
    .collect();
    let y_refs: Vec<&[f64]> = y_cols.iter().map(Vec::as_slice).collect();
    write_csv(&yi, &["t", "ax", "ay", "az", "arm"], &y_refs).unwrap();
    (ui, yi)
}

const RIG_MAP: &str = r#"{
  "inputs": { "time": { "column": "t", "unit": "s" }, "columns": {
    "F_wc_x": { "column": "Fx", "unit": "kN" }, "F_wc_y": { "column": "Fy", "unit": "kN" },
    "F_wc_z": { "column": "Fz", "unit": "kN" }, "M_wc_x": { "column": "Mx", "unit": "N.m" },
    "M_wc_y": { "column": "My", "unit": "N.m" }, "M_wc_z": { "column": "Mz", "unit": "N.m" },
    "s_rack": { "column": "rack", "unit": "mm" } } },
  "targets": { "time": { "column": "t", "unit": "s" }, "columns": {
    "a_wc_x": { "column": "ax", "unit": "m/s2" }, "a_wc_y": { "column": "ay", "unit": "m/s2" },
    "a_wc_z": { "column": "az", "unit": "m/s2" }, "q_lca": { "column": "arm", "unit": "deg" } } }
}"#;

#[test]
fn pipeline_trains_on_a_users_data_and_scores_it_against_its_targets() {
    let dir = temp_dir("pipeline-user");
    // The step steer trains (every channel moves), the braking is scored.
    let (u1, y1) = rig_files(&dir, "step_steer_1");
    let (u2, y2) = rig_files(&dir, "braking_2");
    let map = dir.join("rig_map.json");
    std::fs::write(&map, RIG_MAP).unwrap();
    let list = |a: &Path, b: &Path| format!("{},{}", a.display(), b.display());
    let out = dir.join("run");
    let user = [
        "--map",
        map.to_str().unwrap(),
        "--inputs",
        &list(&u1, &u2),
        "--targets",
        &list(&y1, &y2),
    ];
    let run = pipeline(&out, &user);
    assert!(run.status.success(), "the user-data run failed");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(ran(&stdout, "import"));
    for stage in ["maneuvers", "excitation", "targets"] {
        assert!(
            !stdout.contains(&format!("pipeline: {stage}:")),
            "{stage} ran on user data"
        );
    }
    // Resampled to 1 ms in our layout; the last pair is the one compared,
    // against its own targets: the groups the map has.
    let imported = read_csv_any(&out.join("data/rig_step_steer_1.targets.csv")).unwrap();
    assert_eq!(
        imported.header,
        ["time", "a_wc_x", "a_wc_y", "a_wc_z", "q_lca"]
    );
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report/results.json")).unwrap())
            .unwrap();
    let r = &results[0];
    assert_eq!(r["maneuver"], "rig_braking_2");
    assert_eq!(r["groups"], serde_json::json!(["a_wc", "q_lca"]));
    let q = r["from_0s"]["q_lca"]["nmae_overall"].as_f64().unwrap();
    assert!(q.is_finite() && q < 1.0, "q_lca nMAE {q}");
    assert!(out.join("fmu/WishboneNarx.fmu").is_file());

    // A map without the angle the FMU's q_lca network learns is refused
    // before any stage, naming the map and the column.
    let bad = dir.join("no_angle.json");
    std::fs::write(&bad, RIG_MAP.replace("\"q_lca\"", "\"camber\"")).unwrap();
    let other = dir.join("other");
    let refused = pipeline(
        &other,
        &[&user[..1], &[bad.to_str().unwrap()], &user[2..]].concat(),
    );
    assert!(!refused.status.success());
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("no_angle.json") && stderr.contains("`q_lca`"),
        "{stderr}"
    );
    assert!(!other.exists(), "a refused map started the stages");
    std::fs::remove_dir_all(&dir).unwrap();
}
