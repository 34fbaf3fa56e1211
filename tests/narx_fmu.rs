//! The `Model` impl of WishboneNarx with the shipped weights, called
//! directly: equilibrium start, the same outputs as the library's
//! closed-loop simulation (a_wc and v_wc less their fixed point), the
//! envelope monitor, FMU state round trip, and bad weights files refused by
//! name.

use std::path::{Path, PathBuf};

use wishbone::fmi::model::{Model, ModelError, Warning};
use wishbone::narx::fmu::NarxFmu;
use wishbone::narx::pose::{Drive, PoseMap};
use wishbone::narx::weights::load_model;
use wishbone::physics::frame::ChassisMotion;
use wishbone::physics::Suspension;

const STATIC_F_WC_Z: f64 = 691.6;

/// The shipped weights file that the FMU's `resources/<name>` comes from.
fn weights(name: &str) -> PathBuf {
    let r = NarxFmu::RESOURCES.iter().find(|r| r.name == name).unwrap();
    Path::new(env!("CARGO_MANIFEST_DIR")).join(r.source)
}

/// A resources directory holding the given (name, contents) files.
fn resources(tag: &str, files: &[(&str, String)]) -> PathBuf {
    // One directory per caller: tests run in parallel threads.
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!(
        "wishbone-narx-fmu {} {tag} {n}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir
}

/// A resources directory with every file the FMU ships.
fn shipped() -> PathBuf {
    let files: Vec<(&str, String)> = NarxFmu::RESOURCES
        .iter()
        .map(|r| (r.name, std::fs::read_to_string(weights(r.name)).unwrap()))
        .collect();
    resources("shipped", &files)
}

fn vr(name: &str) -> u32 {
    NarxFmu::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap()
        .vr
}

/// A started instance with the static wheel load as its initial input.
fn started() -> NarxFmu {
    let mut fmu = NarxFmu::instantiate(&shipped()).unwrap();
    fmu.set_real(vr("F_wc_z"), STATIC_F_WC_Z).unwrap();
    fmu.initialize().unwrap();
    fmu
}

fn outputs(fmu: &NarxFmu) -> Vec<f64> {
    (7..23).map(|vr| fmu.get_real(vr).unwrap()).collect()
}

/// A varying load inside the training envelope.
fn load(k: usize) -> [f64; 7] {
    let t = k as f64 * 1e-3;
    [
        -50.0 * (3.0 * t).sin(),
        150.0 * (2.0 * t).sin(),
        STATIC_F_WC_Z + 150.0 * (7.0 * t).sin(),
        -10.0 * (2.0 * t).sin(),
        3.0 * t.sin(),
        1.0 * (2.0 * t).cos(),
        0.002 * (2.0 * t).sin(),
    ]
}

fn set_inputs(fmu: &mut NarxFmu, u: &[f64; 7]) {
    for (i, &x) in u.iter().enumerate() {
        fmu.set_real(i as u32, x).unwrap();
    }
}

#[test]
fn held_static_load_is_an_equilibrium_from_t0() {
    let mut fmu = started();
    let y0 = outputs(&fmu);
    for _ in 0..2000 {
        fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    }
    let y = outputs(&fmu);
    for (a, b) in y0.iter().zip(&y) {
        assert!((a - b).abs() < 1e-9 * (1.0 + a.abs()), "{a} drifted to {b}");
    }
    // The static strut force of PHYSICS.md T3 (864.3 +- 5 N): the strut law
    // on the q_lca network's angle (a network of its own for F_lcas gave
    // 848.7 N, 1.8 % off). At rest a_wc and v_wc are zero by construction,
    // to rounding: the tracker sums the weights over the delays, the
    // network adds tap by tap (2e-12 m/s2 seen); v_wc is the angle's rate.
    assert!(
        y[..3].iter().chain(&y[6..9]).all(|a| a.abs() < 1e-10),
        "at rest: a_wc = v_wc = 0: {y:?}"
    );
    let f = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt();
    assert!((f - 864.3).abs() < 5.0, "|F_lcas| = {f} N at static load");
}

#[test]
fn outputs_equal_the_library_closed_loop_less_its_rest_and_a_wc_projected() {
    let steps = 3000;
    // (resource, first output index, outputs, zero at rest): a_wc, q_lca.
    let nets = [("a_wc.json", 0, 3, true), ("q_lca.json", 12, 1, false)];
    let want: Vec<Vec<f64>> = nets
        .iter()
        .map(|&(file, _, _, zero_at_rest)| {
            let model = load_model(&weights(file)).unwrap();
            let u: Vec<f64> = (0..steps)
                .flat_map(|k| {
                    model.input_names.iter().map(move |n| {
                        load(k)[wishbone::interface::HUB_INPUT_NAMES
                            .iter()
                            .position(|h| h == n)
                            .unwrap()]
                    })
                })
                .collect();
            let mut y = model.simulate_from_equilibrium(&u).unwrap();
            if zero_at_rest {
                // The network's own fixed point for each sample's input,
                // solved fully.
                let mut solver = model.closed_loop();
                for (u, y) in u
                    .chunks_exact(model.input_names.len())
                    .zip(y.chunks_exact_mut(3))
                {
                    solver.reset_at_equilibrium(u).unwrap();
                    let mut rest = [0.0; 3];
                    solver.last_output(&mut rest);
                    y.iter_mut().zip(rest).for_each(|(y, r)| *y -= r);
                }
            }
            y
        })
        .collect();

    let mut fmu = NarxFmu::instantiate(&shipped()).unwrap();
    set_inputs(&mut fmu, &load(0));
    fmu.initialize().unwrap();
    // a_wc is projected onto the mechanism's accelerations at the q_lca
    // network's state: the same map on the library's outputs.
    let mut map = PoseMap::new(Suspension::from_file(&shipped().join("suspension.json")).unwrap());
    map.reset(outputs(&fmu)[12], load(0)[6]);
    let mut worst: f64 = 0.0;
    for k in 0..steps {
        set_inputs(&mut fmu, &load(k));
        fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
        let y = outputs(&fmu);
        let q = want[1][k];
        map.step_rack(load(k)[6]);
        let a = &want[0][3 * k..3 * k + 3];
        let u = load(k);
        let drive = Drive {
            force: nalgebra::Vector3::new(u[0], u[1], u[2]),
            moment: nalgebra::Vector3::new(u[3], u[4], u[5]),
            chassis: ChassisMotion::at_rest(nalgebra::Vector3::new(0.0, 0.0, -9.81)),
        };
        let mapped = map.outputs(q, [a[0], a[1], a[2]], u[6], &drive).unwrap();
        let projected = mapped.a_wc;
        map.advance(&mapped);
        for (&(file, o, n, zero_at_rest), want) in nets.iter().zip(&want) {
            let (got, want) = (&y[o..o + n], &want[n * k..n * k + n]);
            let want = if zero_at_rest { &projected[..] } else { want };
            if zero_at_rest {
                // Two Newton steps per sample follow the fixed point with a
                // fourth-order error: 2.0e-10 m/s2 at most for a_wc here.
                for c in 0..3 {
                    let err = (got[c] - want[c]).abs();
                    worst = worst.max(err);
                    assert!(
                        err < 1e-8,
                        "{file} output {c} at step {k}: {} vs {}",
                        got[c],
                        want[c]
                    );
                }
            } else {
                assert_eq!(got, want, "{file} at step {k}");
            }
        }
    }
    eprintln!("a_wc: worst deviation from the fully solved rest {worst:e} m/s2");
}

#[test]
fn envelope_flag_drops_outside_training_range_and_warns_once() {
    let mut fmu = started();
    assert!(fmu.get_boolean(0).unwrap());
    assert_eq!(fmu.take_warning(), None);
    // 20 kN vertical: far beyond any racetrack load.
    fmu.set_real(vr("F_wc_z"), 20_000.0).unwrap();
    fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    assert!(!fmu.get_boolean(0).unwrap());
    assert_eq!(
        fmu.take_warning(),
        Some(Warning::OutsideEnvelope {
            name: "F_wc_z",
            value: 20_000.0
        })
    );
    fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    assert_eq!(fmu.take_warning(), None, "one warning per excursion");
    fmu.set_real(vr("F_wc_z"), STATIC_F_WC_Z).unwrap();
    fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    assert!(fmu.get_boolean(0).unwrap());
    fmu.set_real(vr("F_wc_z"), -5_000.0).unwrap();
    fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    assert!(matches!(
        fmu.take_warning(),
        Some(Warning::OutsideEnvelope { name: "F_wc_z", .. })
    ));
}

#[test]
fn fmu_state_round_trip_resumes_bit_identically() {
    let mut fmu = started();
    for k in 0..500 {
        set_inputs(&mut fmu, &load(k));
        fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    }
    let mut bytes = Vec::new();
    fmu.serialize(&mut bytes);
    let run = |fmu: &mut NarxFmu| -> Vec<f64> {
        (500..1000)
            .flat_map(|k| {
                set_inputs(fmu, &load(k));
                fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
                outputs(fmu)
            })
            .collect()
    };
    let first = run(&mut fmu);
    let mut other = NarxFmu::instantiate(&shipped()).unwrap();
    other.deserialize(&bytes).unwrap();
    assert_eq!(run(&mut other), first);
    assert!(matches!(
        other.deserialize(&bytes[..bytes.len() - 8]),
        Err(ModelError::State(_))
    ));
}

fn refused(files: &[(&str, String)], tag: &str) -> String {
    match NarxFmu::instantiate(&resources(tag, files)) {
        Err(ModelError::Resource(m)) => m,
        Err(e) => panic!("wrong error kind: {e}"),
        Ok(_) => panic!("{tag}: accepted"),
    }
}

#[test]
fn missing_corrupt_or_mismatched_weights_are_refused_by_file_and_fault() {
    let a = std::fs::read_to_string(weights("a_wc.json")).unwrap();
    let q = std::fs::read_to_string(weights("q_lca.json")).unwrap();

    let m = refused(&[("a_wc.json", a.clone())], "missing");
    assert!(m.contains("q_lca.json"), "{m}");

    let m = refused(
        &[
            ("a_wc.json", a[..a.len() / 2].to_string()),
            ("q_lca.json", q.clone()),
        ],
        "truncated",
    );
    assert!(m.contains("a_wc.json"), "{m}");

    let m = refused(
        &[("a_wc.json", q.clone()), ("q_lca.json", q.clone())],
        "swapped",
    );
    assert!(m.contains("a_wc.json") && m.contains("q_lca"), "{m}");

    let nan = a.replacen("\"b2\": [", "\"b2\": [NaN, ", 1);
    let m = refused(&[("a_wc.json", nan), ("q_lca.json", q.clone())], "nan");
    assert!(m.contains("a_wc.json"), "{m}");
}

#[test]
fn unconnected_from_its_start_values_it_is_a_car_at_rest_inside_the_envelope() {
    // fmusim, OMSimulator and the Compliance Checker run an FMU unconnected
    // from its start values: that must be a state the networks know.
    let mut fmu = NarxFmu::instantiate(&shipped()).unwrap();
    assert_eq!(fmu.get_real(vr("F_wc_z")).unwrap(), STATIC_F_WC_Z);
    fmu.initialize().unwrap();
    for _ in 0..2000 {
        fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
        assert!(fmu.get_boolean(0).unwrap());
        assert_eq!(fmu.take_warning(), None);
    }
    for name in ["a_wc_z", "v_wc_z"] {
        let y = fmu.get_real(vr(name)).unwrap();
        assert!(y.abs() < 1e-9, "{name} at rest: {y}");
    }
    // The strut carries the design spring force (864.3 +- 5 N, PHYSICS.md
    // T3): the strut law on the q_lca network's angle.
    let f: f64 = ["F_lcas_x", "F_lcas_y", "F_lcas_z"]
        .iter()
        .map(|n| fmu.get_real(vr(n)).unwrap().powi(2))
        .sum::<f64>()
        .sqrt();
    assert!((f - 864.3).abs() < 5.0, "{f}");
    fmu.set_real(vr("F_wc_z"), 1000.0).unwrap();
    fmu.reset();
    assert_eq!(fmu.get_real(vr("F_wc_z")).unwrap(), STATIC_F_WC_Z, "reset");
}

#[test]
fn a_combination_of_in_range_inputs_never_trained_on_drops_in_envelope() {
    let file: wishbone::narx::novelty::EnvelopeFile =
        serde_json::from_str(&std::fs::read_to_string(weights("envelope.json")).unwrap()).unwrap();
    let mut fmu = started();
    assert!(fmu.get_boolean(0).unwrap());
    // Full braking and full cornering on the least vertical load, rack at
    // its end: each value inside its own training range (95 % of the way
    // to its limit), together nowhere in the training data.
    let at = |c: usize, w: f64| file.lo[c] + w * (file.hi[c] - file.lo[c]);
    let u = [
        at(0, 0.05),
        at(1, 0.95),
        at(2, 0.05),
        0.0,
        0.0,
        0.0,
        at(6, 0.95),
    ];
    for (vr, &v) in u.iter().enumerate() {
        fmu.set_real(vr as u32, v).unwrap();
    }
    fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    assert!(!fmu.get_boolean(0).unwrap());
    let w = fmu.take_warning().expect("one advisory");
    assert!(matches!(w, Warning::NovelCombination { .. }), "{w:?}");
    assert!(
        w.to_string().contains("together unlike the training data"),
        "{w}"
    );
}

#[test]
fn positions_and_angles_are_the_q_lca_network_through_the_exact_kinematics() {
    let mut fmu = started();
    let map = PoseMap::new(Suspension::default_front_left());
    for k in 0..500 {
        let t = k as f64 * 1e-3;
        fmu.set_real(vr("F_wc_z"), STATIC_F_WC_Z + 200.0 * (9.0 * t).sin())
            .unwrap();
        fmu.step(NarxFmu::SAMPLE_TIME).unwrap();
    }
    // s_rack stayed 0, so the rack is at 0 and the pose is the map's.
    let q = fmu.get_real(vr("q_lca")).unwrap();
    let drive = Drive {
        force: nalgebra::Vector3::new(0.0, 0.0, fmu.get_real(vr("F_wc_z")).unwrap()),
        moment: nalgebra::Vector3::zeros(),
        chassis: ChassisMotion::at_rest(nalgebra::Vector3::new(0.0, 0.0, -9.81)),
    };
    let want = map.outputs(q, [0.0; 3], 0.0, &drive).unwrap();
    for (i, name) in [
        "r_wc_x", "r_wc_y", "r_wc_z", "q_lca", "l_sd", "toe", "camber",
    ]
    .iter()
    .enumerate()
    {
        assert_eq!(fmu.get_real(vr(name)).unwrap(), want.pose[i], "{name}");
    }
}
