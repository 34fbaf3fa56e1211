//! `wishbone train` and `wishbone search` end to end on synthetic data
//! files in the layout of `target/data/` (maneuver inputs + physics
//! targets picked by column name).

use std::path::{Path, PathBuf};
use std::process::Command;

use wishbone::data::{write_csv, MANEUVER_HEADER};
use wishbone::narx::dataset;
use wishbone::narx::procedure::ProcedureOptions;
use wishbone::narx::search::{self, Grid};
use wishbone::narx::synthetic::hub_like;
use wishbone::narx::weights::{load_model, WeightsFile};

/// `<dir>/racetrack.csv` and `.targets.csv`, 4 s at 1 kHz; the targets
/// carry more columns than the network uses, in another order.
fn write_data(dir: &Path) {
    let (u, y) = hub_like(4.0, 9);
    let n = u.len() / 6;
    let time: Vec<f64> = (0..n).map(|k| k as f64 * 1e-3).collect();
    let col =
        |v: &[f64], w: usize, c: usize| -> Vec<f64> { (0..n).map(|k| v[k * w + c]).collect() };
    let mut cols: Vec<Vec<f64>> = vec![time.clone()];
    cols.extend((0..6).map(|c| col(&u, 6, c)));
    cols.push((0..n).map(|k| 0.01 * (k as f64 * 1e-3).sin()).collect());
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    write_csv(&dir.join("racetrack.csv"), &MANEUVER_HEADER, &refs).unwrap();
    let t_cols = [
        time.clone(),
        vec![0.0; n],
        col(&y, 3, 2),
        col(&y, 3, 0),
        col(&y, 3, 1),
    ];
    let t_refs: Vec<&[f64]> = t_cols.iter().map(Vec::as_slice).collect();
    write_csv(
        &dir.join("racetrack.targets.csv"),
        &["time", "F_lcas_x", "a_wc_z", "a_wc_x", "a_wc_y"],
        &t_refs,
    )
    .unwrap();
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wishbone-narx-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn train_command_writes_a_loadable_weights_file_and_table_row() {
    let dir = tmp("train");
    write_data(&dir);
    let out = dir.join("a_wc.json");
    let status = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .args([
            "train",
            "--output",
            "a_wc",
            "--hidden",
            "3",
            "--n-u",
            "2",
            "--n-y",
            "2",
            "--restarts",
            "2",
        ])
        .args([
            "--epochs-ol",
            "4",
            "--epochs-cl",
            "2",
            "--with-s-rack",
            "--threads",
            "2",
            "--data",
        ])
        .arg(&dir)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let model = load_model(&out).unwrap();
    assert_eq!(model.input_names.len(), 7);
    assert_eq!(model.input_names[6], "s_rack");
    assert_eq!(model.output_names, ["a_wc_x", "a_wc_y", "a_wc_z"]);
    let file = WeightsFile::load(&out).unwrap();
    assert_eq!(file.training.data_files.len(), 2);
    assert_eq!(file.training.data_files[0].sha256.len(), 64);
    assert_eq!(
        file.training.report.total_parameters,
        (7 * 3 + 3 * 2) * 3 + 3 * 3 + 3 + 3
    );
    let md = std::fs::read_to_string(out.with_extension("md")).unwrap();
    assert!(
        md.contains("| a_wc | 3 | 2 | 2 | logsig | trainbr | 2 |"),
        "{md}"
    );
}

#[test]
fn missing_target_column_is_reported_with_file_and_name() {
    let dir = tmp("missing");
    write_data(&dir);
    let err = dataset::load(
        &dir,
        &["racetrack".into()],
        &dataset::input_columns(false),
        &dataset::output_columns("v_wc"),
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("racetrack.targets.csv") && err.contains("`v_wc_x`"),
        "{err}"
    );
}

/// A recording too short for the delays and the division is named by its
/// file, whichever of the `--files` it is.
#[test]
fn a_recording_too_short_to_train_is_named_by_its_file() {
    let dir = tmp("short");
    write_data(&dir);
    // The racetrack's header and first 11 rows: 10 samples once the
    // targets are shifted by one step.
    for (from, to) in [
        ("racetrack.csv", "short.csv"),
        ("racetrack.targets.csv", "short.targets.csv"),
    ] {
        let text = std::fs::read_to_string(dir.join(from)).unwrap();
        let head: Vec<&str> = text.lines().take(12).collect();
        std::fs::write(dir.join(to), head.join("\n") + "\n").unwrap();
    }
    let output = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .args(["train", "--output", "a_wc", "--files", "racetrack,short"])
        .arg("--data")
        .arg(&dir)
        .arg("--out")
        .arg(dir.join("a_wc.json"))
        .output()
        .unwrap();
    assert!(!output.status.success());
    let err = String::from_utf8_lossy(&output.stderr);
    let want = format!(
        "{}: recording 1 has 10 samples, too few",
        dir.join("short.csv").display()
    );
    assert!(err.contains(&want), "{err}");
    assert!(!dir.join("a_wc.json").exists(), "nothing written");
}

#[test]
fn search_resumes_from_its_cache_without_retraining() {
    let dir = tmp("search");
    write_data(&dir);
    let (data, _) = dataset::load(
        &dir,
        &["racetrack".into()],
        &dataset::input_columns(false),
        &dataset::output_columns("a_wc"),
    )
    .unwrap();
    let grid = Grid {
        hidden: vec![2],
        n_u: vec![0, 1],
        n_y: vec![1, 2],
        activation: vec![wishbone::narx::network::Activation::Logsig],
        algorithm: vec![wishbone::narx::train::Algorithm::Trainbr],
    };
    let base = ProcedureOptions {
        restarts: 2,
        epochs_ol: 3,
        epochs_cl: 1,
        ..ProcedureOptions::thesis()
    };
    let cache = dir.join("s.jsonl");
    let _ = std::fs::remove_file(&cache);
    let first = search::run(&data, &grid, &base, &cache, &|_, _| {}).unwrap();
    assert_eq!(first.len(), 4);
    let trained = std::sync::atomic::AtomicUsize::new(0);
    let again = search::run(&data, &grid, &base, &cache, &|_, _| {
        trained.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(trained.into_inner(), 0, "cached points were retrained");
    assert_eq!(again, first);
    let md = search::markdown(&again);
    assert!(md.contains("| n_u = 1 |") && md.contains("n_y = 2"), "{md}");
}

/// The weights file without the lines that hold wall times and the command
/// line, which differ from run to run.
fn stable_lines(path: &Path) -> String {
    let volatile = [
        "\"seconds\":",
        "\"time_ol_s\":",
        "\"time_cl_s\":",
        "\"time_total_s\":",
        "\"command_line\":",
        "\"ran_on\":",
    ];
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !volatile.iter().any(|v| l.trim_start().starts_with(v)))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The `--cluster` protocol without Ray: what `ray/wishbone_ray.py` does
/// (plan, run each task as `wishbone task` in its own directory, store its
/// result), here in one process after another. Gives the in-process
/// weights to the bit; returns how many tasks ran.
fn drive_without_ray(args: &[&str], results: &Path, data: &Path) -> usize {
    let bin = env!("CARGO_BIN_EXE_wishbone");
    let mut ran = 0;
    loop {
        let plan = Command::new(bin)
            .args(args)
            .arg("--plan")
            .arg(results)
            .output()
            .unwrap();
        assert!(
            plan.status.success(),
            "{}",
            String::from_utf8_lossy(&plan.stderr)
        );
        let plan: serde_json::Value = serde_json::from_slice(&plan.stdout).unwrap();
        if plan["done"].as_bool().unwrap() {
            return ran;
        }
        for task in plan["tasks"].as_array().unwrap() {
            let name = task["name"].as_str().unwrap();
            let work = results.join(format!("work-{name}"));
            std::fs::create_dir_all(&work).unwrap();
            std::fs::write(work.join("spec.json"), task["spec"].to_string()).unwrap();
            for input in task["inputs"].as_array().unwrap() {
                let input = input.as_str().unwrap();
                std::fs::copy(results.join(input), work.join(input)).unwrap();
            }
            let status = Command::new(bin)
                .args(["task", "--threads", "1", "--spec"])
                .arg(work.join("spec.json"))
                .arg("--data")
                .arg(data)
                .arg("--out")
                .arg(work.join(name))
                .status()
                .unwrap();
            assert!(status.success(), "task {name}");
            std::fs::rename(work.join(name), results.join(name)).unwrap();
            ran += 1;
        }
    }
}

#[test]
fn train_as_tasks_gives_the_in_process_weights_and_resumes() {
    let dir = tmp("tasks");
    write_data(&dir);
    let data = dir.to_str().unwrap();
    let (ours, theirs) = (dir.join("in-process.json"), dir.join("tasks.json"));
    let common = [
        "train",
        "--output",
        "a_wc",
        "--hidden",
        "3",
        "--n-u",
        "2",
        "--n-y",
        "2",
        "--restarts",
        "3",
        "--epochs-ol",
        "3",
        "--epochs-cl",
        "2",
        "--cl-candidates",
        "2",
        "--data",
        data,
        "--out",
    ];
    let status = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .args(common)
        .arg(&ours)
        .args(["--threads", "2"])
        .status()
        .unwrap();
    assert!(status.success());
    let results = dir.join("results");
    let _ = std::fs::remove_dir_all(&results);
    let args: Vec<&str> = common
        .iter()
        .copied()
        .chain([theirs.to_str().unwrap()])
        .collect();
    // Data shipped to the task's node: a copy elsewhere.
    let shipped = dir.join("shipped");
    std::fs::create_dir_all(&shipped).unwrap();
    for f in ["racetrack.csv", "racetrack.targets.csv"] {
        std::fs::copy(dir.join(f), shipped.join(f)).unwrap();
    }
    assert_eq!(drive_without_ray(&args, &results, &shipped), 6);
    assert_eq!(stable_lines(&theirs), stable_lines(&ours));
    // Resume: only what the results directory lacks runs again.
    std::fs::remove_file(results.join("ol-0002.cbor")).unwrap();
    std::fs::remove_file(results.join("cl-0000.cbor")).unwrap();
    assert_eq!(drive_without_ray(&args, &results, &shipped), 2);
    assert_eq!(stable_lines(&theirs), stable_lines(&ours));
    // Other arguments must not reuse these results.
    let mut other = args.clone();
    other[10] = "4";
    let plan = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .args(&other)
        .arg("--plan")
        .arg(&results)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&plan.stderr);
    assert!(
        !plan.status.success() && err.contains("holds results of other arguments"),
        "{err}"
    );
}
