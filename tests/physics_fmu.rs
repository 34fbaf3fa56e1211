//! The `Model` impl of WishbonePhysics, called directly (no FMI layer):
//! variable table, set/get, initialization at equilibrium, Co-Simulation
//! step == RK4 of the Model Exchange derivatives, FMU state round trip,
//! errors instead of garbage (no allocation on the 1 ms path: `fmi_alloc.rs`,
//! through the C ABI).

use std::collections::HashSet;
use std::path::Path;

use wishbone::fmi::model::{Causality, Kind, Model, ModelError, Variable};
use wishbone::interface::{CHASSIS_OUTPUT_NAMES, INPUT_NAMES};
use wishbone::physics::fmu::PhysicsFmu;
use wishbone::physics::integrator::{rk4, STEP};
use wishbone::physics::outputs::OUTPUT_NAMES;
use wishbone::physics::Suspension;

fn var(name: &str) -> &'static Variable {
    PhysicsFmu::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn vr(name: &str) -> u32 {
    var(name).vr
}

fn instance() -> PhysicsFmu {
    PhysicsFmu::instantiate(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("src/physics")
            .as_path(),
    )
    .unwrap()
}

fn get(m: &PhysicsFmu, name: &str) -> f64 {
    m.get_real(vr(name)).unwrap()
}

fn set_inputs(m: &mut PhysicsFmu, t: f64) {
    let w = |f: f64| (2.0 * std::f64::consts::PI * f * t).sin();
    let values = [
        ("F_wc_x", -300.0 * w(0.7)),
        ("F_wc_y", 800.0 * w(0.3)),
        ("F_wc_z", 700.0 + 400.0 * w(1.9)),
        ("M_wc_x", 30.0 * w(0.5)),
        ("M_wc_y", -100.0 * w(0.9)),
        ("M_wc_z", 20.0 * w(0.3)),
        ("s_rack", 0.012 * w(0.4)),
    ];
    for (name, v) in values {
        m.set_real(vr(name), v).unwrap();
    }
}

#[test]
fn variable_table_is_consistent_and_follows_architecture() {
    let vars = PhysicsFmu::VARIABLES;
    let vrs: HashSet<u32> = vars.iter().map(|v| v.vr).collect();
    assert_eq!(vrs.len(), vars.len(), "value references unique");
    let names: HashSet<&str> = vars.iter().map(|v| v.name).collect();
    assert_eq!(names.len(), vars.len(), "names unique");
    let inputs: Vec<&str> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name)
        .collect();
    assert_eq!(inputs, INPUT_NAMES);
    let outputs: Vec<&str> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect();
    let want: Vec<&str> = OUTPUT_NAMES
        .iter()
        .chain(&CHASSIS_OUTPUT_NAMES)
        .copied()
        .collect();
    assert_eq!(outputs, want);
    for v in vars {
        if let Some(u) = v.unit {
            assert!(
                PhysicsFmu::UNITS.iter().any(|x| x.name == u),
                "{}: unit {u} not defined",
                v.name
            );
        }
        for d in v.dependencies.unwrap_or(&[]) {
            assert!(names.contains(d), "{}: dependency {d} unknown", v.name);
        }
        if v.causality == Causality::Output {
            assert!(
                v.dependencies.is_some(),
                "{} must list its dependencies",
                v.name
            );
        }
    }
    let ders: Vec<&str> = vars.iter().filter_map(|v| v.derivative_of).collect();
    assert_eq!(ders, ["phi", "phi_dot", "s", "s_dot"]);
    assert_eq!(PhysicsFmu::KIND, Kind::Continuous { n_states: 4 });
    // Positions do not feel the inputs directly; accelerations do.
    assert!(!var("r_wc_z").dependencies.unwrap().contains(&"F_wc_z"));
    assert!(var("a_wc_z").dependencies.unwrap().contains(&"F_wc_z"));
    // Parameter start values are the shipped file's.
    let s = Suspension::default_front_left();
    assert_eq!(var("k_S").start, Some(s.params.spring.k_s));
    assert_eq!(var("c_D").start, Some(s.params.damper.c_d));
    assert_eq!(var("l_0").start, Some(s.params.spring.l_0));
    let m = instance();
    for v in vars.iter().filter(|v| v.start.is_some()) {
        assert_eq!(m.get_real(v.vr).unwrap(), v.start.unwrap(), "{}", v.name);
    }
}

#[test]
fn set_and_get_by_value_reference_with_checks() {
    let mut m = instance();
    m.set_real(vr("F_wc_y"), 1234.5).unwrap();
    assert_eq!(get(&m, "F_wc_y"), 1234.5);
    m.set_real(vr("c_D"), 0.0).unwrap();
    assert_eq!(get(&m, "c_D"), 0.0);
    assert!(matches!(
        m.set_real(vr("k_S"), -1.0),
        Err(ModelError::Invalid { name: "k_S", .. })
    ));
    assert!(matches!(
        m.set_real(vr("l_0"), 0.0),
        Err(ModelError::Invalid { name: "l_0", .. })
    ));
    assert!(matches!(
        m.set_real(vr("F_wc_z"), f64::NAN),
        Err(ModelError::Invalid { name: "F_wc_z", .. })
    ));
    assert!(matches!(
        m.set_real(vr("a_wc_z"), 1.0),
        Err(ModelError::Invalid { name: "a_wc_z", .. })
    ));
    assert!(matches!(
        m.set_real(999, 1.0),
        Err(ModelError::UnknownVr(999))
    ));
    assert!(matches!(m.get_real(999), Err(ModelError::UnknownVr(999))));
    m.reset();
    assert_eq!(get(&m, "F_wc_y"), 0.0);
    assert_eq!(get(&m, "c_D"), 3300.0);
}

#[test]
fn missing_resource_is_a_resource_error_naming_the_file() {
    match PhysicsFmu::instantiate(Path::new("/nonexistent/resources")) {
        Err(ModelError::Resource(msg)) => assert!(msg.contains("suspension.json"), "{msg}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn initialization_starts_at_static_equilibrium_of_the_initial_inputs() {
    let mut m = instance();
    m.set_real(vr("F_wc_z"), 691.6).unwrap();
    m.set_real(vr("s_rack"), 0.004).unwrap();
    m.initialize().unwrap();
    assert!(get(&m, "der(phi_dot)").abs() < 1e-9);
    assert_eq!(get(&m, "s"), 0.004);
    assert_eq!(get(&m, "phi_dot"), 0.0);
    assert_eq!(get(&m, "q_lca"), get(&m, "phi"));
    let z0 = get(&m, "r_wc_z");
    for _ in 0..500 {
        m.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    }
    assert!((get(&m, "r_wc_z") - z0).abs() < 1e-9, "drifted from rest");
    assert!(get(&m, "a_wc_z").abs() < 1e-6);
    // Spring force on the LCA at the design load: 864.3 N along the strut.
    let f =
        (get(&m, "F_lcas_x").powi(2) + get(&m, "F_lcas_y").powi(2) + get(&m, "F_lcas_z").powi(2))
            .sqrt();
    assert!((f - 864.3).abs() < 5.0, "{f}");
}

#[test]
fn co_simulation_step_is_rk4_of_the_model_exchange_derivatives() {
    let mut cs = instance();
    set_inputs(&mut cs, 0.0);
    cs.initialize().unwrap();
    let mut me = cs.clone();
    for k in 0..300 {
        set_inputs(&mut cs, k as f64 * STEP);
        set_inputs(&mut me, k as f64 * STEP);
        cs.step(PhysicsFmu::SAMPLE_TIME).unwrap();
        let mut x = [0.0; 4];
        me.get_states(&mut x);
        let next = rk4(x, STEP, |y| {
            me.set_states(y)?;
            let mut dx = [0.0; 4];
            me.derivatives(&mut dx)?;
            Ok::<_, ModelError>(dx)
        })
        .unwrap();
        me.set_states(&next).unwrap();
        let mut xc = [0.0; 4];
        cs.get_states(&mut xc);
        assert_eq!(xc, next, "step {k}");
    }
    for name in OUTPUT_NAMES {
        assert_eq!(get(&cs, name), get(&me, name), "{name}");
    }
}

#[test]
fn model_exchange_with_a_finer_integrator_agrees_with_co_simulation() {
    let mut cs = instance();
    set_inputs(&mut cs, 0.0);
    cs.initialize().unwrap();
    let mut me = cs.clone();
    let sub = 8;
    for k in 0..1000 {
        set_inputs(&mut cs, k as f64 * STEP);
        set_inputs(&mut me, k as f64 * STEP);
        cs.step(PhysicsFmu::SAMPLE_TIME).unwrap();
        for _ in 0..sub {
            let mut x = [0.0; 4];
            me.get_states(&mut x);
            let next = rk4(x, STEP / sub as f64, |y| {
                me.set_states(y)?;
                let mut dx = [0.0; 4];
                me.derivatives(&mut dx)?;
                Ok::<_, ModelError>(dx)
            })
            .unwrap();
            me.set_states(&next).unwrap();
        }
    }
    let dz = (get(&cs, "r_wc_z") - get(&me, "r_wc_z")).abs();
    let dv = (get(&cs, "v_wc_z") - get(&me, "v_wc_z")).abs();
    assert!(
        dz < 1e-8 && dv < 1e-6,
        "CS and ME differ by {dz} m, {dv} m/s"
    );
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let mut m = instance();
    set_inputs(&mut m, 0.0);
    m.initialize().unwrap();
    for k in 0..200 {
        set_inputs(&mut m, k as f64 * STEP);
        m.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    }
    let mut bytes = Vec::new();
    m.serialize(&mut bytes);
    let run = |m: &mut PhysicsFmu| -> Vec<u64> {
        for k in 200..400 {
            set_inputs(m, k as f64 * STEP);
            m.step(PhysicsFmu::SAMPLE_TIME).unwrap();
        }
        OUTPUT_NAMES.iter().map(|n| get(m, n).to_bits()).collect()
    };
    let first = run(&mut m);
    let mut other = instance();
    other.deserialize(&bytes).unwrap();
    assert_eq!(run(&mut other), first);

    // Wrong length or another suspension: refused, instance unchanged.
    let before: Vec<u64> = OUTPUT_NAMES
        .iter()
        .map(|n| get(&other, n).to_bits())
        .collect();
    assert!(matches!(
        other.deserialize(&bytes[..20]),
        Err(ModelError::State(_))
    ));
    let mut mirrored = PhysicsFmu::new(Suspension::default_front_left().mirrored_in_y().unwrap());
    match mirrored.deserialize(&bytes) {
        Err(ModelError::State(msg)) => assert!(msg.contains("suspension.json"), "{msg}"),
        other => panic!("{other:?}"),
    }
    let after: Vec<u64> = OUTPUT_NAMES
        .iter()
        .map(|n| get(&other, n).to_bits())
        .collect();
    assert_eq!(before, after);
}

#[test]
fn unreachable_configuration_fails_the_step_and_keeps_the_state() {
    let mut m = instance();
    m.initialize().unwrap();
    let g = &m.suspension().geometry;
    let limit = (0..4000)
        .map(|i| i as f64 * 1e-3)
        .find(|&phi| g.pose(phi, 0.0).is_err())
        .unwrap();
    // Just inside the reachable range, moving fast towards its edge.
    let x = [limit - 2e-3, 80.0, 0.0, 0.0];
    m.set_states(&x).unwrap();
    match m.step(PhysicsFmu::SAMPLE_TIME) {
        Err(ModelError::Step(msg)) => assert!(msg.contains("loop closure failed"), "{msg}"),
        other => panic!("{other:?}"),
    }
    let mut after = [0.0; 4];
    m.get_states(&mut after);
    assert_eq!(after, x);
    m.set_states(&[limit + 1e-3, 0.0, 0.0, 0.0]).unwrap();
    let mut dx = [0.0; 4];
    assert!(matches!(m.derivatives(&mut dx), Err(ModelError::Step(_))));
    assert!(matches!(m.get_real(vr("a_wc_z")), Err(ModelError::Step(_))));
}

#[test]
fn corrupt_resource_is_a_resource_error_naming_the_field() {
    let dir = std::env::temp_dir().join(format!("wishbone-physics-res-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = Suspension::default_front_left();
    let mut params = serde_json::to_value(&text.params).unwrap();
    params["bodies"]["lca"]["mass"] = (-1.0).into();
    std::fs::write(dir.join("suspension.json"), params.to_string()).unwrap();
    match PhysicsFmu::instantiate(&dir) {
        Err(ModelError::Resource(msg)) => {
            assert!(
                msg.contains("suspension.json") && msg.contains("bodies.lca.mass"),
                "{msg}"
            )
        }
        other => panic!("{other:?}"),
    }
}

/// Gravity reaches the FMUs through `f_ch_z` alone: a suspension file with
/// another `gravity` than that input's start value is refused by both,
/// naming the file and what to do, rather than silently ignored.
#[test]
fn a_suspension_file_with_another_gravity_is_refused_by_both_fmus() {
    let dir = std::env::temp_dir().join(format!("wishbone-gravity-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for r in wishbone::narx::fmu::NarxFmu::RESOURCES {
        std::fs::copy(root.join(r.source), dir.join(r.name)).unwrap();
    }
    let mut params = serde_json::to_value(&Suspension::default_front_left().params).unwrap();
    params["gravity"] = 9.80665.into();
    std::fs::write(dir.join("suspension.json"), params.to_string()).unwrap();
    let check = |r: Result<(), ModelError>| match r {
        Err(ModelError::Resource(msg)) => assert!(
            msg.contains("suspension.json: gravity = 9.80665") && msg.contains("f_ch_z"),
            "{msg}"
        ),
        other => panic!("{other:?}"),
    };
    check(PhysicsFmu::instantiate(&dir).map(|_| ()));
    check(wishbone::narx::fmu::NarxFmu::instantiate(&dir).map(|_| ()));
}

/// The declared `dependencies` are honest at a communication point: an
/// output that does not list an input keeps its value when only that input
/// changes (what Simulink's algebraic-loop analysis relies on), and a_wc,
/// which lists the loads, follows them at once. FMI 2.0 lets a
/// Co-Simulation output have direct feedthrough (ModelStructure applies to
/// both interfaces; Reference-FMUs' Feedthrough does the same), so a_wc read
/// between fmi2SetReal and fmi2DoStep is the acceleration under the loads
/// just set.
#[test]
fn outputs_change_with_an_input_only_where_their_dependencies_say() {
    let mut m = instance();
    set_inputs(&mut m, 0.0);
    m.initialize().unwrap();
    for k in 1..=50 {
        set_inputs(&mut m, k as f64 * STEP);
        m.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    }
    let outputs: Vec<&Variable> = PhysicsFmu::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let inputs: Vec<&Variable> = PhysicsFmu::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    for input in &inputs {
        let mut moved = m.clone();
        let before = get(&moved, input.name);
        moved
            .set_real(input.vr, before + 50.0 * (1e-3 + before.abs()))
            .unwrap();
        for out in &outputs {
            let deps = out.dependencies.expect("outputs list dependencies");
            let (a, b) = (get(&m, out.name), get(&moved, out.name));
            if !deps.contains(&input.name) {
                assert_eq!(a, b, "{} changed with {}", out.name, input.name);
            }
        }
    }
    let mut pushed = m.clone();
    let fz = get(&pushed, "F_wc_z");
    pushed.set_real(vr("F_wc_z"), fz + 200.0).unwrap();
    let da = get(&pushed, "a_wc_z") - get(&m, "a_wc_z");
    assert!(
        da > 1.0,
        "200 N more upward load: a_wc_z rises by {da} m/s2"
    );
}

#[test]
fn unconnected_from_its_start_values_the_wheel_sits_at_design_height() {
    // The start values are the static design load (PHYSICS.md T3): an
    // importer running the FMU unconnected sees a car at rest.
    let mut m = instance();
    for v in PhysicsFmu::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input)
    {
        assert_eq!(get(&m, v.name), v.start.unwrap(), "{}", v.name);
    }
    assert_eq!(get(&m, "F_wc_z"), 691.6);
    m.initialize().unwrap();
    let design_z = m.suspension().geometry.design_wheel_centre().z;
    assert!((get(&m, "r_wc_z") - design_z).abs() < 0.2e-3);
    assert!(get(&m, "q_lca").abs() < 1e-3);
    for _ in 0..1000 {
        m.step(PhysicsFmu::SAMPLE_TIME).unwrap();
    }
    assert!(
        (get(&m, "r_wc_z") - design_z).abs() < 0.2e-3,
        "stays at rest"
    );
    m.set_real(vr("F_wc_z"), 0.0).unwrap();
    m.reset();
    assert_eq!(get(&m, "F_wc_z"), 691.6, "reset restores the start values");
}
