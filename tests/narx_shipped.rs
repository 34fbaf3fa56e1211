//! The weights in `weights/` cannot go stale: the training data are regenerated
//! from scratch (maneuver generator + physics reference, the seed the weights
//! record), must hash to the files the networks were trained on, and the
//! recorded closed-loop test metrics must come out again. The networks the
//! FMU ships must pass the step-settling check.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use wishbone::excitation::{self, envelope::Envelope, Kind, Spec};
use wishbone::fmi::model::Model;
use wishbone::maneuvers::{self, DEFAULT_SEED};
use wishbone::narx::dataset;
use wishbone::narx::division::{divide_files, Division};
use wishbone::narx::fmu::NarxFmu;
use wishbone::narx::metrics::Metrics;
use wishbone::narx::model::NarxModel;
use wishbone::narx::procedure::{train_inputs, TrainingData};
use wishbone::narx::settling;
use wishbone::narx::weights::{DataFile, WeightsFile};
use wishbone::physics::reference;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The training data of record, regenerated into a fresh directory once
/// per test process (the tests run in parallel threads and share it): the
/// racetrack from the maneuver generator and every identification signal
/// from `excitation`, each with its physics targets.
fn regenerated_data() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("wishbone-shipped-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut paths = vec![maneuvers::generate("racetrack", DEFAULT_SEED)
            .unwrap()
            .write_csv(&dir, maneuvers::Axle::Front)
            .unwrap()];
        let envelope = Envelope::default();
        for kind in Kind::ALL {
            let x = excitation::generate(&Spec::new(kind, DEFAULT_SEED), &envelope);
            paths.push(x.write_csv(&dir).unwrap());
        }
        for path in paths {
            let table = wishbone::data::read_csv(&path, &wishbone::data::MANEUVER_HEADER).unwrap();
            let targets = reference::simulate(&table).unwrap();
            let header: Vec<&str> = targets.header.iter().map(String::as_str).collect();
            let columns: Vec<&[f64]> = targets.columns.iter().map(Vec::as_slice).collect();
            let out = path.with_extension("targets.csv");
            wishbone::data::write_csv(&out, &header, &columns).unwrap();
        }
        dir
    })
}

/// The maneuvers a weights file records as its training data, in order.
fn trained_on(file: &WeightsFile) -> Vec<String> {
    file.training
        .data_files
        .iter()
        .map(|f| file_name(&f.path))
        .filter_map(|n| n.strip_suffix(".csv").map(str::to_string))
        .filter(|n| !n.ends_with(".targets"))
        .collect()
}

/// The regenerated training signals of `file`'s network, and the thesis'
/// 70/15/15 block division of each recording.
fn training_data(file: &WeightsFile, model: &NarxModel) -> (TrainingData, Vec<Division>) {
    let (data, _) = dataset::load(
        regenerated_data(),
        &trained_on(file),
        &model.input_names,
        &model.output_names,
    )
    .unwrap();
    let d = divide_files(
        &data.recordings,
        model.net.arch.max_delay(),
        (0.7, 0.15, 0.15),
    );
    (data, d)
}

/// The weights files in `weights/` (not `envelope.json`, the input cells).
fn weights_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("weights"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .filter(|p| !p.ends_with("envelope.json"))
        .collect();
    files.sort();
    files
}

fn file_name(path: &str) -> String {
    Path::new(path)
        .file_name()
        .unwrap()
        .to_string_lossy()
        .into_owned()
}

#[test]
fn shipped_weights_reproduce_their_recorded_metrics_on_regenerated_data() {
    let dir = regenerated_data();
    let files = weights_files();
    assert!(files.len() >= 4, "weights/ holds the shipped networks");
    for path in files {
        let name = path.display();
        let file = WeightsFile::load(&path).unwrap();
        let model = file.to_model(&path).unwrap();
        let training = &file.training;
        assert!(
            training.command_line.contains("wishbone train"),
            "{name}: trained by `{}`",
            training.command_line
        );
        for recorded in &training.data_files {
            let again = DataFile::hash(&dir.join(file_name(&recorded.path))).unwrap();
            assert_eq!(
                again.sha256, recorded.sha256,
                "{name}: {} regenerated differs",
                recorded.path
            );
        }

        let (data, blocks) = training_data(&file, &model);
        let (nu, ny) = (model.input_names.len(), model.output_names.len());
        // Each recording on its own, cut out of the stack: its loop starts
        // from its own first samples and ends with its test block.
        let delay = model.net.arch.max_delay();
        let (mut sim, mut target) = (Vec::new(), Vec::new());
        for d in &blocks {
            let (from, to) = (d.start - delay, d.test.end);
            let out = model.simulate_from_targets(
                &data.u[from * nu..to * nu],
                &data.y[from * ny..to * ny],
                delay,
            );
            sim.extend_from_slice(&out[(d.test.start - from) * ny..]);
            target.extend_from_slice(&data.y[d.test.start * ny..to * ny]);
        }
        let m = Metrics::of(&sim, &target, ny);
        let report = &training.report;
        let close = |a: f64, b: f64| {
            (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-9 * b.abs().max(1e-12)
        };
        assert!(
            close(m.nmae_overall(), report.nmae_overall),
            "{name}: nMAE {} vs recorded {}",
            m.nmae_overall(),
            report.nmae_overall
        );
        assert!(
            close(m.r2_overall(), report.r2_overall),
            "{name}: R2 {} vs recorded {}",
            m.r2_overall(),
            report.r2_overall
        );
        for (a, b) in m.nmae.iter().zip(&report.nmae) {
            assert!(close(*a, *b), "{name}: component nMAE {a} vs recorded {b}");
        }
        // The step-settling check on the training block, as the procedure
        // ran it (files from before the check record none).
        if let Some(recorded) = report.settling {
            let again = settling::check(&model, &train_inputs(&data, &blocks));
            assert_eq!(again.unsettled, recorded.unsettled, "{name}: settling");
            assert!(
                close(again.worst_swing, recorded.worst_swing),
                "{name}: swing"
            );
        }
    }
}

/// Every network the FMU ships comes to rest after steps between its
/// training inputs: no spurious limit cycle where the test block cannot
/// show one (`narx::settling`).
#[test]
fn shipped_networks_settle_after_input_steps() {
    let networks = NarxFmu::RESOURCES
        .iter()
        .filter(|r| r.source.starts_with("weights/") && r.name != "envelope.json");
    for resource in networks {
        let path = root().join(resource.source);
        let file = WeightsFile::load(&path).unwrap();
        let model = file.to_model(&path).unwrap();
        let (data, blocks) = training_data(&file, &model);
        let check = settling::check(&model, &train_inputs(&data, &blocks));
        assert!(check.settled(), "{}: {check:?}", resource.source);
    }
}

/// Every network the FMU ships is the thesis procedure's (chapter 4.3):
/// the best of 50 open-loop restarts of up to 100 + 100 epochs, of which
/// at least 5 were trained in closed loop, and its file says where it ran.
#[test]
fn shipped_networks_are_the_best_of_50_restarts() {
    let networks = NarxFmu::RESOURCES
        .iter()
        .filter(|r| r.source.starts_with("weights/") && r.name != "envelope.json");
    assert_eq!(networks.clone().count(), 2, "a_wc and q_lca");
    for resource in networks {
        let file = WeightsFile::load(&root().join(resource.source)).unwrap();
        let t = &file.training;
        assert_eq!(t.report.restarts, 50, "{}", resource.source);
        assert_eq!(t.restarts.len(), 50, "{}", resource.source);
        assert_eq!((t.epochs_ol_max, t.epochs_cl_max), (100, 100));
        let closed = t
            .restarts
            .iter()
            .filter(|r| r.closed_loop.is_some())
            .count();
        assert!(
            closed >= 5,
            "{}: {closed} closed-loop candidates",
            resource.source
        );
        let best = &t.restarts[t.report.best_restart];
        assert_eq!(
            best.mse_test_cl, t.report.mse_test_cl,
            "{}",
            resource.source
        );
        // The kept one tests best among those that settle.
        for r in &t.restarts {
            if r.settling.as_ref().is_some_and(|s| s.settled()) {
                assert!(
                    r.mse_test_cl >= best.mse_test_cl,
                    "{}: restart {}",
                    resource.source,
                    r.restart
                );
            }
        }
        assert!(t.ran_on.is_some(), "{}: where it ran", resource.source);
    }
}
