//! The trained model as the FMU sees it: weights file round trip and
//! validation, the closed-loop stepper against the batch simulation, the
//! equilibrium start, and determinism of the parallel procedure.

use std::path::Path;

use wishbone::narx::gram::Precision;
use wishbone::narx::network::Activation;
use wishbone::narx::procedure::{run, ProcedureOptions, Trained, TrainingData};
use wishbone::narx::synthetic::hub_like;
use wishbone::narx::train::Algorithm;
use wishbone::narx::weights::{load_model, TrainingRecord, WeightsFile};

fn small_training() -> (TrainingData, ProcedureOptions) {
    let (u, y) = hub_like(4.0, 3);
    let data = TrainingData::one_recording(
        ["F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z"]
            .map(String::from)
            .to_vec(),
        ["a_wc_x", "a_wc_y", "a_wc_z"].map(String::from).to_vec(),
        u,
        y,
    );
    let opts = ProcedureOptions {
        hidden: 3,
        n_u: 2,
        n_y: 3,
        activation: Activation::Logsig,
        algorithm: Algorithm::Trainbr,
        restarts: 3,
        epochs_ol: 8,
        epochs_cl: 4,
        seed: 5,
        time_limit: None,
        cl_candidates: None,
        gram: Precision::default(),
    };
    (data, opts)
}

fn record(t: &Trained) -> TrainingRecord {
    TrainingRecord {
        seed: 5,
        command_line: "test".into(),
        data_files: vec![],
        epochs_ol_max: 8,
        epochs_cl_max: 4,
        report: t.report.clone(),
        restarts: t.restarts.clone(),
        ran_on: None,
    }
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("wishbone-narx-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn parallel_restarts_give_identical_networks_on_one_and_two_threads() {
    let (data, opts) = small_training();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let a = one.install(|| run(&data, &opts, &|_| {}).unwrap());
    let b = two.install(|| run(&data, &opts, &|_| {}).unwrap());
    assert_eq!(a.model.net.w, b.model.net.w);
    assert_eq!(a.report.best_restart, b.report.best_restart);
    assert_eq!(a.report.mse_test_cl, b.report.mse_test_cl);
}

#[test]
fn weights_file_round_trip_and_stepper_reproduce_the_batch_closed_loop() {
    let (data, opts) = small_training();
    let t = run(&data, &opts, &|_| {}).unwrap();
    let path = tmp("round_trip.json");
    WeightsFile::from_model(&t.model, record(&t))
        .save(&path)
        .unwrap();
    let model = load_model(&path).unwrap();
    assert_eq!(model, t.model);

    // Stepper seeded with the first n_y samples == batch closed loop.
    let (nu, ny) = (6, 3);
    let start = model.net.arch.max_delay();
    let batch = model.simulate_from_targets(&data.u, &data.y, start);
    let mut cl = model.closed_loop();
    cl.reset_with_history(&data.u[..start * nu], &data.y[..start * ny]);
    let mut y = [0.0; 3];
    let mut worst: f64 = 0.0;
    for k in start..data.len() {
        cl.step(&data.u[k * nu..(k + 1) * nu], &mut y);
        for c in 0..ny {
            worst = worst.max((y[c] - batch[k * ny + c]).abs());
        }
    }
    let range = model.output_norm.max[0] - model.output_norm.min[0];
    assert!(
        worst < 1e-12 * range,
        "stepper differs from batch by {worst}"
    );
}

#[test]
fn equilibrium_start_is_a_fixed_point_of_the_closed_loop() {
    let (data, opts) = small_training();
    let t = run(&data, &opts, &|_| {}).unwrap();
    let mut cl = t.model.closed_loop();
    let u0 = [120.0, -300.0, 2500.0, 10.0, -5.0, 3.0];
    cl.reset_at_equilibrium(&u0).unwrap();
    let mut y_eq = [0.0; 3];
    cl.last_output(&mut y_eq);
    let mut y = [0.0; 3];
    for _ in 0..200 {
        cl.step(&u0, &mut y);
        for c in 0..3 {
            assert!(
                (y[c] - y_eq[c]).abs() < 1e-9 * (1.0 + y_eq[c].abs()),
                "{y:?} vs {y_eq:?}"
            );
        }
    }
}

fn expect_error(edit: impl Fn(&mut serde_json::Value), want: &[&str]) {
    let (data, opts) = small_training();
    let opts = ProcedureOptions {
        restarts: 1,
        epochs_ol: 1,
        epochs_cl: 0,
        ..opts
    };
    let t = run(&data, &opts, &|_| {}).unwrap();
    let mut v = serde_json::to_value(WeightsFile::from_model(&t.model, record(&t))).unwrap();
    edit(&mut v);
    let path = Path::new("weights/bad.json");
    let err = WeightsFile::parse(&v.to_string(), path)
        .and_then(|f| f.to_model(path))
        .expect_err("corrupt file accepted");
    let msg = err.to_string();
    for w in want {
        assert!(msg.contains(w), "`{msg}` does not mention `{w}`");
    }
}

#[test]
fn corrupt_weights_files_are_refused_with_the_field_named() {
    expect_error(
        |v| v["format_version"] = 2.into(),
        &["weights/bad.json", "format_version", "is 2"],
    );
    expect_error(
        |v| v["inputs"][1] = "F_wc_x".into(),
        &["inputs", "[1] `F_wc_x` appears twice"],
    );
    expect_error(
        |v| v["outputs"][0] = "a_wheel".into(),
        &["outputs", "`a_wheel` is not one of"],
    );
    expect_error(
        |v| {
            v["weights"]["w1_input"][2].as_array_mut().unwrap().pop();
        },
        &["weights.w1_input[2]", "has 17 values, expected 18"],
    );
    expect_error(
        |v| v["weights"]["b2"] = serde_json::json!([0.0, 1.0]),
        &["weights.b2", "has 2 values, expected 3"],
    );
    expect_error(
        |v| {
            v["normalisation"]["outputs"]["max"][1] =
                v["normalisation"]["outputs"]["min"][1].clone()
        },
        &["normalisation.outputs", "channel 1", "is not below max"],
    );
    expect_error(
        |v| v["architecture"]["n_y"] = 0.into(),
        &["architecture", "n_y"],
    );
    expect_error(
        |v| v["weights"]["w2"][0][1] = serde_json::Value::Null,
        &["not a weights file"],
    );
}
