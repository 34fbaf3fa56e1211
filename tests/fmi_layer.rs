//! The generic FMI 2.0 layer through its C signatures, with the fixture
//! models: state machine, instantiation checks, input validation, tick
//! counting, Model Exchange events and states, FMU state, threads.

mod fmi_support;

use std::ffi::{c_char, CStr};
use std::path::Path;
use std::ptr::null_mut;

use fmi_support::*;
use wishbone::fmi::api;
use wishbone::fmi::ffi::{
    Fmi2FmuState, Status, FMI2_DO_STEP_STATUS, FMI2_FALSE, FMI2_LAST_SUCCESSFUL_TIME,
    FMI2_PENDING_STATUS, FMI2_TERMINATED, FMI2_TRUE,
};
use wishbone::fmi::instance::Instance;
use wishbone::fmi::model::{Kind as ModelKind, Model, ModelError, Resource, Unit, Variable};
use wishbone::fmi::state::State;
use wishbone_fixture_fmu::{Lag, Oscillator};

const U: [u32; 6] = [0, 1, 2, 3, 4, 5];
const Y: [u32; 6] = [6, 7, 8, 9, 10, 11];
const Y_START: u32 = 12;
const FREEZE: u32 = 0;
/// [1] lag coefficient in the fixture's lag.json
const A: f64 = 0.1;

const F: u32 = 0;
const X: u32 = 1;
const V: u32 = 2;
const ACC: u32 = 3;

fn cs_lag() -> Fmu<Lag> {
    let f = instantiate::<Lag>(Kind::CoSimulation);
    f.initialize();
    f
}

fn version_strings(p: *const c_char) -> String {
    // SAFETY: the FMU returns a static C string.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

#[test]
fn version_is_2_0_and_types_platform_is_default() {
    assert_eq!(version_strings(api::get_version()), "2.0");
    assert_eq!(version_strings(api::get_types_platform()), "default");
}

#[test]
fn instances_are_send() {
    fn send<T: Send>() {}
    send::<Instance<Lag>>();
    send::<Instance<Oscillator>>();
}

// ---------------------------------------------------------------------------
// State machine
// ---------------------------------------------------------------------------

/// An illegal call: answered fmi2Error, logged with the function name and
/// the state, and nothing changes (the instance is still in `state`).
fn assert_refused<M: Model>(f: &Fmu<M>, status: Status, call: &str, state: &str) {
    assert_eq!(status, Status::Error, "{call} in {state} was accepted");
    let m = f.last_message();
    assert!(
        m.contains(call) && m.contains(state),
        "{call} in {state}: message {m:?}"
    );
    let now = format!("{:?}", f.instance().core.state);
    let expected = if state.contains("Simulation") || state.contains("Exchange") {
        now.clone()
    } else {
        state.to_string()
    };
    assert_eq!(now, expected, "{call}: a refused call changed the state");
}

#[test]
fn every_illegal_call_is_refused_naming_function_and_state_and_changes_nothing() {
    // Co-Simulation, Instantiated
    let f = instantiate::<Lag>(Kind::CoSimulation);
    let mut y = [0.0];
    let s = f.do_step(0.0, TS);
    assert_refused(&f, s, "fmi2DoStep", "Instantiated");
    let s = f.exit_init();
    assert_refused(&f, s, "fmi2ExitInitializationMode", "Instantiated");
    let s = f.terminate();
    assert_refused(&f, s, "fmi2Terminate", "Instantiated");
    // SAFETY: valid arrays of one element.
    let s = unsafe { api::get_real::<Lag>(f.c, Y.as_ptr(), 1, y.as_mut_ptr()) };
    assert_refused(&f, s, "fmi2GetReal", "Instantiated");
    let (s, _) = f.new_discrete_states();
    assert_refused(&f, s, "fmi2NewDiscreteStates", "Co-Simulation");
    let s = f.set_time(0.0);
    assert_refused(&f, s, "fmi2SetTime", "Co-Simulation");

    // InitializationMode
    assert_eq!(f.setup(0.0), Status::Ok);
    assert_eq!(f.enter_init(), Status::Ok);
    let s = f.do_step(0.0, TS);
    assert_refused(&f, s, "fmi2DoStep", "InitializationMode");
    let s = f.enter_init();
    assert_refused(&f, s, "fmi2EnterInitializationMode", "InitializationMode");
    let s = f.setup(0.0);
    assert_refused(&f, s, "fmi2SetupExperiment", "InitializationMode");

    // StepComplete
    assert_eq!(f.exit_init(), Status::Ok);
    let s = f.enter_init();
    assert_refused(&f, s, "fmi2EnterInitializationMode", "StepComplete");
    let s = f.exit_init();
    assert_refused(&f, s, "fmi2ExitInitializationMode", "StepComplete");
    // SAFETY: our live instance.
    let s = unsafe { api::cancel_step::<Lag>(f.c) };
    assert_refused(&f, s, "fmi2CancelStep", "StepComplete");
    assert_eq!(f.do_step(0.0, TS), Status::Ok, "legal calls still work");

    // Terminated
    assert_eq!(f.terminate(), Status::Ok);
    let s = f.do_step(TS, TS);
    assert_refused(&f, s, "fmi2DoStep", "Terminated");
    let s = f.set_real(&[U[0]], &[1.0]);
    assert_refused(&f, s, "fmi2SetReal", "Terminated");
    let s = f.terminate();
    assert_refused(&f, s, "fmi2Terminate", "Terminated");
    assert_eq!(f.real(Y[0]), 0.0, "outputs readable after terminate");

    // Model Exchange: EventMode, ContinuousTimeMode
    let m = instantiate::<Oscillator>(Kind::ModelExchange);
    m.initialize();
    assert_eq!(format!("{:?}", m.instance().core.state), "EventMode");
    let s = m.set_states(&[0.0, 0.0]);
    assert_refused(&m, s, "fmi2SetContinuousStates", "EventMode");
    let s = m.do_step(0.0, TS);
    assert_refused(&m, s, "fmi2DoStep", "Model Exchange");
    let (mut e, mut t) = (FMI2_TRUE, FMI2_TRUE);
    // SAFETY: our live instance, writable out-pointers.
    let s = unsafe { api::completed_integrator_step::<Oscillator>(m.c, FMI2_TRUE, &mut e, &mut t) };
    assert_refused(&m, s, "fmi2CompletedIntegratorStep", "EventMode");
    assert_eq!(m.enter_continuous_time_mode(), Status::Ok);
    let (s, _) = m.new_discrete_states();
    assert_refused(&m, s, "fmi2NewDiscreteStates", "ContinuousTimeMode");
    let s = m.enter_continuous_time_mode();
    assert_refused(&m, s, "fmi2EnterContinuousTimeMode", "ContinuousTimeMode");
    let s = m.enter_init();
    assert_refused(&m, s, "fmi2EnterInitializationMode", "ContinuousTimeMode");

    // Error
    assert_eq!(m.set_real(&[F], &[f64::NAN]), Status::Error);
    assert_eq!(m.instance().core.state, State::Error);
    let s = m.set_real(&[F], &[1.0]);
    assert_refused(&m, s, "fmi2SetReal", "Error");
    let s = m.enter_event_mode();
    assert_refused(&m, s, "fmi2EnterEventMode", "Error");
    // Importers terminate whatever happened: that works after an error,
    // and then only reading, reset and free remain.
    assert_eq!(m.terminate(), Status::Ok);
    assert_eq!(m.instance().core.state, State::Terminated);
    let s = m.terminate();
    assert_refused(&m, s, "fmi2Terminate", "Terminated");
}

#[test]
fn a_panicking_model_gives_fmi2_error_with_message_and_can_be_reset() {
    let f = instantiate::<Panicky>(Kind::CoSimulation);
    f.initialize();
    assert_eq!(f.do_step(0.0, TS), Status::Error);
    assert!(
        f.last_message()
            .contains("fmi2DoStep: internal error (panic): step 0 refused"),
        "{}",
        f.last_message()
    );
    assert_eq!(f.instance().core.state, State::Error);
    assert_eq!(f.reset(), Status::Ok);
    assert_eq!(f.instance().core.state, State::Instantiated);
}

/// A model whose step panics.
#[derive(Clone)]
struct Panicky;

impl Model for Panicky {
    const MODEL_IDENTIFIER: &'static str = "Panicky";
    const DESCRIPTION: &'static str = "panics in step";
    const KIND: ModelKind = ModelKind::Sampled;
    const VARIABLES: &'static [Variable] = &[];
    const UNITS: &'static [Unit] = &[];
    const RESOURCES: &'static [Resource] = &[];
    const STATE_VERSION: u32 = 1;
    fn instantiate(_: &Path) -> Result<Self, ModelError> {
        Ok(Panicky)
    }
    fn reset(&mut self) {}
    fn set_real(&mut self, vr: u32, _: f64) -> Result<(), ModelError> {
        Err(ModelError::UnknownVr(vr))
    }
    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        Err(ModelError::UnknownVr(vr))
    }
    fn initialize(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn step(&mut self, _dt: f64) -> Result<(), ModelError> {
        panic!("step {} refused", 0)
    }
    fn serialize(&self, _: &mut Vec<u8>) {}
    fn deserialize(&mut self, _: &[u8]) -> Result<(), ModelError> {
        Ok(())
    }
}

// ---------------------------------------------------------------------------
// Instantiation
// ---------------------------------------------------------------------------

fn failure<M: Model>(kind: Kind, guid: &str, uri: Option<&str>) -> String {
    match instantiate_with::<M>(kind, guid, uri, false) {
        Ok(_) => panic!("instantiation with {guid} {uri:?} succeeded"),
        Err(e) => {
            let m = e.messages();
            assert_eq!(m.len(), 1, "{m:?}");
            assert_eq!(m[0].status, Status::Error as i32);
            assert_eq!(m[0].category, "logStatusError");
            m[0].text.clone()
        }
    }
}

#[test]
fn a_wrong_guid_gives_null_and_names_both_guids() {
    let uri = file_uri(&resources::<Lag>());
    let m = failure::<Lag>(
        Kind::CoSimulation,
        "{00000000-0000-0000-0000-000000000000}",
        Some(&uri),
    );
    assert!(m.starts_with("fmi2Instantiate: fmuGUID"), "{m}");
    assert!(
        m.contains("{00000000-0000-0000-0000-000000000000}") && m.contains(&guid::<Lag>()),
        "{m}"
    );
    // A '%' in host input reaches the host's printf as text.
    let m = failure::<Lag>(Kind::ModelExchange, "50%s", Some(&uri));
    assert!(m.contains("\"50%s\""), "{m}");
}

#[test]
fn file_uri_forms_and_percent_encoded_spaces_all_find_the_resources() {
    let dir = temp_dir("uri forms");
    std::fs::copy(resources::<Lag>().join("lag.json"), dir.join("lag.json")).unwrap();
    write_identity::<Lag>(&dir);
    let path = dir.display().to_string();
    let encoded = path.replace(' ', "%20");
    for uri in [
        format!("file://{encoded}"),
        format!("file://{encoded}/"),
        format!("file:{encoded}"),
        format!("file://localhost{encoded}"),
        format!("file://{path}"), // unencoded spaces are accepted as they are
    ] {
        let r = instantiate_with::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some(&uri), false);
        assert!(r.is_ok(), "{uri}: {:?}", r.err().map(|e| e.messages()));
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn bad_resource_locations_give_null_and_name_the_fault() {
    let m = failure::<Lag>(
        Kind::CoSimulation,
        &guid::<Lag>(),
        Some("http://example.com/resources"),
    );
    assert!(m.contains("not a file URI"), "{m}");
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some("file:resources"));
    assert!(m.contains("not an absolute path"), "{m}");
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), None);
    assert!(m.contains("fmuResourceLocation is NULL"), "{m}");
    let m = failure::<Lag>(
        Kind::CoSimulation,
        &guid::<Lag>(),
        Some("file:///nonexistent/wishbone/resources"),
    );
    assert!(
        m.contains("/nonexistent/wishbone/resources does not exist"),
        "{m}"
    );

    let dir = temp_dir("bad resources");
    let uri = file_uri(&dir);
    write_identity::<Lag>(&dir);
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some(&uri));
    assert!(m.contains("lag.json is missing"), "{m}");
    std::fs::write(dir.join("lag.json"), "{\"a\": 0.1, \"u_max\": ").unwrap();
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some(&uri));
    assert!(
        m.contains("lag.json") && m.contains("EOF while parsing"),
        "{m}"
    );
    std::fs::write(dir.join("lag.json"), "{\"a\": 1.5, \"u_max\": 10}").unwrap();
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some(&uri));
    assert!(
        m.contains("lag.json: field a = 1.5 is outside (0, 1]"),
        "{m}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_missing_or_corrupt_identity_gives_null_and_names_the_file() {
    let dir = temp_dir("bad identity");
    std::fs::copy(resources::<Lag>().join("lag.json"), dir.join("lag.json")).unwrap();
    let uri = file_uri(&dir);
    let file = dir.join("identity.json").display().to_string();
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some(&uri));
    assert!(m.contains(&file) && m.contains("cannot read"), "{m}");
    std::fs::write(dir.join("identity.json"), "{\"modelIdentifier\": ").unwrap();
    let m = failure::<Lag>(Kind::CoSimulation, &guid::<Lag>(), Some(&uri));
    assert!(m.contains(&file) && m.contains("EOF while parsing"), "{m}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn an_invalid_fmu_type_gives_null() {
    let log = Box::new(Recorder::default());
    let callbacks = wishbone::fmi::ffi::Fmi2CallbackFunctions {
        logger: Some(host_logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: &*log as *const Recorder as *mut std::ffi::c_void,
    };
    let uri = std::ffi::CString::new(file_uri(&resources::<Lag>())).unwrap();
    let guid = std::ffi::CString::new(guid::<Lag>()).unwrap();
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        api::instantiate::<Lag>(
            c"i".as_ptr(),
            2,
            guid.as_ptr(),
            uri.as_ptr(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(log.0.lock().unwrap()[0].text.contains("fmuType 2"));
}

// ---------------------------------------------------------------------------
// Values
// ---------------------------------------------------------------------------

#[test]
fn nan_and_inf_inputs_are_refused_naming_the_variable_and_no_value_changes() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let f = cs_lag();
        assert_eq!(f.set_real(&U, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), Status::Ok);
        assert_eq!(f.do_step(0.0, TS), Status::Ok);
        let (_, y_before) = f.get_real(&Y);
        let (saved_status, saved) = f.get_state();
        assert_eq!(saved_status, Status::Ok);

        assert_eq!(
            f.set_real(&[U[0], U[1], U[2]], &[7.0, bad, 9.0]),
            Status::Error
        );
        let m = f.last_message();
        assert!(
            m.starts_with("fmi2SetReal: u_2 (value reference 1)")
                && m.contains("not a finite number"),
            "{m}"
        );
        let (s, u) = f.get_real(&U);
        assert_eq!(s, Status::Ok, "values readable in Error state");
        assert_eq!(
            u,
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            "u_1 and u_3 were not applied"
        );
        assert_eq!(f.get_real(&Y).1, y_before);
        // The state before the refused call is still there to resume from.
        assert_eq!(f.set_state(saved), Status::Ok);
        assert_eq!(f.instance().core.state, State::StepComplete);
        assert_eq!(f.do_step(TS, TS), Status::Ok);
    }
}

#[test]
fn outputs_fixed_parameters_and_unknown_references_cannot_be_set() {
    let f = cs_lag();
    assert_eq!(f.set_real(&[Y[0]], &[1.0]), Status::Error);
    assert!(
        f.last_message()
            .contains("y_1 (value reference 6) cannot be set in state StepComplete"),
        "{}",
        f.last_message()
    );
    let f = cs_lag();
    assert_eq!(f.set_real(&[Y_START], &[1.0]), Status::Error);
    assert!(f
        .last_message()
        .contains("only inputs and tunable parameters"));
    let f = cs_lag();
    assert_eq!(f.set_real(&[99], &[1.0]), Status::Error);
    assert!(f
        .last_message()
        .contains("value reference 99 is not a Real variable"));
    let f = cs_lag();
    let (s, _) = f.get_real(&[99]);
    assert_eq!(s, Status::Error);
    assert!(f
        .last_message()
        .contains("fmi2GetReal: unknown value reference 99"));
}

#[test]
fn integer_and_string_have_no_variables_and_booleans_reach_the_model() {
    let f = cs_lag();
    let mut i = [0];
    // SAFETY: zero-length and one-element arrays.
    unsafe {
        assert_eq!(
            api::get_integer::<Lag>(f.c, null_mut(), 0, null_mut()),
            Status::Ok
        );
        assert_eq!(
            api::get_integer::<Lag>(f.c, [0u32].as_ptr(), 1, i.as_mut_ptr()),
            Status::Error
        );
    }
    assert!(f
        .last_message()
        .contains("value reference 0 is not a Integer variable"));
    let f = cs_lag();
    let mut s = [std::ptr::null::<c_char>()];
    // SAFETY: one-element arrays.
    assert_eq!(
        unsafe { api::get_string::<Lag>(f.c, [0u32].as_ptr(), 1, s.as_mut_ptr()) },
        Status::Error
    );

    let f = cs_lag();
    assert_eq!(f.get_boolean(&[FREEZE]), (Status::Ok, vec![false]));
    assert_eq!(f.set_real(&[U[0]], &[1.0]), Status::Ok);
    assert_eq!(f.set_boolean(&[FREEZE], &[true]), Status::Ok);
    assert_eq!(f.do_step(0.0, TS), Status::Ok);
    assert_eq!(f.real(Y[0]), 0.0, "frozen lag holds its output");
    assert_eq!(f.set_boolean(&[FREEZE], &[false]), Status::Ok);
    assert_eq!(f.do_step(TS, TS), Status::Ok);
    assert_eq!(f.real(Y[0]), A);
}

#[test]
fn start_values_set_before_initialization_are_used_by_initialize() {
    let f = instantiate::<Lag>(Kind::CoSimulation);
    assert_eq!(f.set_real(&[Y_START], &[5.0]), Status::Ok);
    f.initialize();
    assert_eq!(f.get_real(&Y).1, [5.0; 6]);
    let o = instantiate::<Oscillator>(Kind::CoSimulation);
    assert_eq!(o.set_real(&[X, V], &[0.02, -1.0]), Status::Ok);
    o.initialize();
    assert_eq!((o.real(X), o.real(V)), (0.02, -1.0));
    assert_eq!(o.real(ACC), -400.0 * 0.02 + 4.0);
}

// ---------------------------------------------------------------------------
// Co-Simulation time
// ---------------------------------------------------------------------------

#[test]
fn a_step_between_ticks_holds_a_sampled_model_and_fires_each_tick_it_reaches() {
    // Lag: y(k+1) = y(k) + (u - y(k)) / 2 per tick; a whole-tick reference.
    let (whole, part) = (cs_lag(), cs_lag());
    for f in [&whole, &part] {
        assert_eq!(f.set_real(&[U[0]], &[1.0]), Status::Ok);
    }
    let mut reference = Vec::new();
    for k in 0..6 {
        assert_eq!(whole.do_step(k as f64 * TS, TS), Status::Ok);
        reference.push(whole.real(Y[0]));
    }
    // 0.7 ms steps on a t += h grid: after each, the output of the last
    // tick reached, held in between.
    let (mut t, h) = (0.0, 0.7e-3);
    for _ in 0..8 {
        assert_eq!(part.do_step(t, h), Status::Ok, "{}", part.last_message());
        t += h;
        let ticks = ((t / TS) + 1e-9).floor() as usize;
        let held = if ticks == 0 {
            0.0
        } else {
            reference[ticks - 1]
        };
        assert_eq!(part.real(Y[0]), held, "t = {t}");
        assert_eq!(part.instance().core.clock.ticks() as usize, ticks);
    }
    for h in [0.0, -1e-3, f64::NAN] {
        let f = cs_lag();
        assert_eq!(f.do_step(0.0, h), Status::Error);
        assert!(
            f.last_message().starts_with("fmi2DoStep: "),
            "{}",
            f.last_message()
        );
    }
}

#[test]
fn a_continuous_model_integrates_exactly_to_each_communication_point() {
    // The oscillator's RK4 over any split of [0, 3 ms] into substeps that
    // meet the tick grid agrees with the whole-tick run to RK4's error.
    let whole = instantiate::<Oscillator>(Kind::CoSimulation);
    whole.initialize();
    for k in 0..3 {
        assert_eq!(whole.do_step(k as f64 * TS, TS), Status::Ok);
    }
    for h in [0.25e-3_f64, 0.7e-3, 1.3e-3, 1.5e-3] {
        let f = instantiate::<Oscillator>(Kind::CoSimulation);
        f.initialize();
        let mut t: f64 = 0.0;
        while t < 3e-3 - 1e-12 {
            let step = h.min(3e-3 - t);
            assert_eq!(f.do_step(t, step), Status::Ok, "{}", f.last_message());
            t += step;
        }
        let time = f.instance().core.clock.time();
        assert!((time - 3e-3).abs() < 1e-15, "h = {h}: at {time}");
        assert!((f.real(X) - whole.real(X)).abs() < 1e-12, "h = {h}");
        assert!((f.real(V) - whole.real(V)).abs() < 1e-9, "h = {h}");
    }
}

#[test]
fn a_step_below_round_off_changes_nothing_and_answers_ok() {
    fn check<M: Model>(f: Fmu<M>, output: u32) {
        assert_eq!(f.do_step(0.0, 10.0 * TS), Status::Ok);
        let before = f.instance().core.clock;
        let y = f.real(output);
        assert_eq!(
            f.do_step(0.01, 1.03e-13),
            Status::Ok,
            "OMSimulator's remainder"
        );
        assert_eq!(f.instance().core.clock, before);
        assert_eq!(f.real(output), y);
        assert_eq!(
            f.do_step(0.01 + 1.03e-13, TS),
            Status::Ok,
            "the grid goes on"
        );
        assert_eq!(f.terminate(), Status::Ok);
    }
    check(cs_lag(), Y[0]);
    let o = instantiate::<Oscillator>(Kind::CoSimulation);
    o.initialize();
    check(o, X);
}

#[test]
fn a_communication_point_other_than_the_instance_time_is_refused() {
    let f = cs_lag();
    assert_eq!(f.do_step(0.0, TS), Status::Ok);
    assert_eq!(f.do_step(0.0, TS), Status::Error, "repeats t = 0");
    let m = f.last_message();
    assert!(
        m.contains("currentCommunicationPoint 0 s does not match the instance time 0.001 s"),
        "{m}"
    );
    let f = cs_lag();
    assert_eq!(f.do_step(0.0015, TS), Status::Error);
}

#[test]
fn a_thousand_1ms_steps_reach_exactly_tick_1000_and_time_1s() {
    let f = cs_lag();
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(f.do_step(t, TS), Status::Ok);
        t += TS; // a master that accumulates its time
    }
    assert_eq!(f.instance().core.clock.ticks(), 1000);
    let mut time = 0.0;
    // SAFETY: our live instance, writable out-pointer.
    assert_eq!(
        unsafe { api::get_real_status::<Lag>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) },
        Status::Ok
    );
    assert_eq!(time, 1.0);
}

#[test]
fn a_1ms_step_after_100s_is_exactly_one_lag_update() {
    // 100 s with u = 0 leave y = 0; then one 1 ms step with u = 1 must give
    // y = a exactly (two internal steps would give a + a (1 - a)).
    for accumulate in [false, true] {
        let f = cs_lag();
        let mut t = 0.0;
        for k in 0..100_000u32 {
            assert_eq!(f.do_step(t, TS), Status::Ok);
            t = if accumulate {
                t + TS
            } else {
                f64::from(k + 1) * TS
            };
        }
        assert_eq!(f.set_real(&[U[0]], &[1.0]), Status::Ok);
        assert_eq!(f.do_step(t, TS), Status::Ok, "t = {t:.17}");
        assert_eq!(f.real(Y[0]), A);
        assert_eq!(f.instance().core.clock.ticks(), 100_001);
    }
}

#[test]
fn outputs_after_a_step_reflect_the_inputs_set_before_it() {
    let f = cs_lag();
    assert_eq!(
        f.set_real(&U, &[1.0, -2.0, 0.5, 0.0, 10.0, -10.0]),
        Status::Ok
    );
    assert_eq!(f.get_real(&Y).1, [0.0; 6], "no feedthrough before the step");
    assert_eq!(f.do_step(0.0, 3.0 * TS), Status::Ok);
    let gain = 1.0 - (1.0 - A) * (1.0 - A) * (1.0 - A);
    let expected = [1.0, -2.0, 0.5, 0.0, 10.0, -10.0].map(|u: f64| u * gain);
    for (y, e) in f.get_real(&Y).1.iter().zip(expected) {
        assert!((y - e).abs() < 1e-15, "{y} vs {e}");
    }
}

#[test]
fn continuous_model_in_co_simulation_follows_the_damped_oscillation() {
    // m = 1 kg, k = 400 N/m, c = 4 N.s/m: omega = 20 rad/s, zeta = 0.1.
    let f = instantiate::<Oscillator>(Kind::CoSimulation);
    f.initialize();
    let (w, z, x0) = (20.0f64, 0.1f64, 0.01);
    let wd = w * (1.0 - z * z).sqrt();
    let mut worst = 0.0f64;
    for k in 0..1000 {
        assert_eq!(f.do_step(k as f64 * TS, TS), Status::Ok);
        let t = (k + 1) as f64 * TS;
        let exact =
            x0 * (-z * w * t).exp() * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin());
        worst = worst.max((f.real(X) - exact).abs());
    }
    assert!(
        worst < 1e-10,
        "RK4 at 1 ms: worst |x - x_exact| = {worst:e} m"
    );
}

// ---------------------------------------------------------------------------
// Model Exchange
// ---------------------------------------------------------------------------

/// [N] a test input that changes every sample
fn u_of(t: f64) -> [f64; 6] {
    [0, 1, 2, 3, 4, 5].map(|i| (7.0 * t + i as f64).sin() * 100.0)
}

fn cs_outputs(n: usize) -> Vec<Vec<f64>> {
    let cs = cs_lag();
    (0..n)
        .map(|k| {
            let t = k as f64 * TS;
            assert_eq!(cs.set_real(&U, &u_of(t)), Status::Ok);
            assert_eq!(cs.do_step(t, TS), Status::Ok);
            cs.get_real(&Y).1
        })
        .collect()
}

/// Model Exchange as fmpy drives it (`time_first`: fmi2SetTime before
/// fmi2SetReal) or the other way round; `mid_event`: an extra event with
/// other inputs half-way between sample instants. Returns y at every tick.
fn me_outputs(n: usize, time_first: bool, mid_event: bool) -> Vec<Vec<f64>> {
    let me = instantiate::<Lag>(Kind::ModelExchange);
    assert_eq!(me.setup(0.0), Status::Ok);
    assert_eq!(me.enter_init(), Status::Ok);
    assert_eq!(me.set_real(&U, &u_of(0.0)), Status::Ok);
    assert_eq!(me.exit_init(), Status::Ok);
    let (s, info) = me.new_discrete_states();
    assert_eq!(s, Status::Ok);
    assert_eq!(me.get_real(&Y).1, [0.0; 6], "no step at the initial event");
    assert_eq!(
        (info.next_event_time_defined, info.next_event_time),
        (FMI2_TRUE, TS)
    );
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let mut next = info.next_event_time;
    let mut ys = Vec::new();
    for k in 0..n {
        let before = me.get_real(&Y).1;
        if mid_event {
            let t = next - 0.5 * TS;
            assert_eq!(me.set_time(t), Status::Ok);
            assert_eq!(me.set_real(&U, &[1e3; 6]), Status::Ok);
            assert_eq!(me.enter_event_mode(), Status::Ok);
            let (s, info) = me.new_discrete_states();
            assert_eq!((s, info.next_event_time), (Status::Ok, next));
            assert_eq!(me.get_real(&Y).1, before, "no step between sample instants");
            assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
        }
        let t = next;
        if time_first {
            assert_eq!(me.set_time(t), Status::Ok);
            assert_eq!(me.set_real(&U, &u_of(t)), Status::Ok);
        } else {
            assert_eq!(me.set_real(&U, &u_of(t)), Status::Ok);
            assert_eq!(me.set_time(t), Status::Ok);
        }
        assert_eq!(me.get_real(&Y).1, before, "outputs are discrete");
        assert_eq!(me.enter_event_mode(), Status::Ok);
        let (s, info) = me.new_discrete_states();
        assert_eq!(s, Status::Ok);
        assert_eq!(info.new_discrete_states_needed, FMI2_FALSE);
        assert_eq!(info.next_event_time_defined, FMI2_TRUE);
        assert_eq!(info.next_event_time, (k + 2) as f64 * TS);
        ys.push(me.get_real(&Y).1);
        assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
        next = info.next_event_time;
    }
    assert_eq!(me.instance().core.clock.ticks(), n as u64);
    ys
}

#[test]
fn model_exchange_sampled_events_match_co_simulation_tick_for_tick() {
    let cs = cs_outputs(500);
    assert_eq!(
        me_outputs(500, true, false),
        cs,
        "fmi2SetTime then fmi2SetReal"
    );
    assert_eq!(
        me_outputs(500, false, false),
        cs,
        "fmi2SetReal then fmi2SetTime"
    );
    assert_eq!(
        me_outputs(500, true, true),
        cs,
        "with events between samples"
    );
}

#[test]
fn model_exchange_events_are_logged_only_with_log_events_on() {
    let me = instantiate::<Lag>(Kind::ModelExchange);
    me.initialize();
    assert_eq!(me.new_discrete_states().0, Status::Ok);
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    assert_eq!(me.set_time(TS), Status::Ok);
    assert_eq!(me.enter_event_mode(), Status::Ok);
    assert_eq!(me.new_discrete_states().0, Status::Ok);
    assert!(me.messages().is_empty());
    assert_eq!(me.set_debug_logging(true, &["logEvents"]), Status::Ok);
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    assert_eq!(me.set_time(2.0 * TS), Status::Ok);
    assert_eq!(me.enter_event_mode(), Status::Ok);
    assert_eq!(me.new_discrete_states().0, Status::Ok);
    let m = me.messages();
    assert_eq!(m.len(), 1);
    assert_eq!(
        (m[0].category.as_str(), m[0].text.as_str()),
        ("logEvents", "time event: sample tick 2 at t = 0.002 s")
    );
}

#[test]
fn model_exchange_continuous_model_gives_the_oscillator_derivatives() {
    let me = instantiate::<Oscillator>(Kind::ModelExchange);
    me.initialize();
    let (s, info) = me.new_discrete_states();
    assert_eq!(
        (s, info.next_event_time_defined),
        (Status::Ok, FMI2_FALSE),
        "no time events"
    );
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    assert_eq!(me.states(2), (Status::Ok, vec![0.01, 0.0]));
    assert_eq!(me.set_time(0.5), Status::Ok);
    assert_eq!(me.set_real(&[F], &[3.0]), Status::Ok);
    assert_eq!(me.set_states(&[0.02, -0.5]), Status::Ok);
    let (s, dx) = me.derivatives(2);
    assert_eq!(s, Status::Ok);
    assert_eq!(dx, [-0.5, (3.0 - 400.0 * 0.02 - 4.0 * -0.5) / 1.0]);
    assert_eq!(me.real(ACC), dx[1]);
    let mut nominal = [0.0; 2];
    // SAFETY: room for two values.
    assert_eq!(
        unsafe {
            api::get_nominals_of_continuous_states::<Oscillator>(me.c, nominal.as_mut_ptr(), 2)
        },
        Status::Ok
    );
    assert_eq!(nominal, [1.0, 1.0]);
    let (mut enter, mut stop) = (FMI2_TRUE, FMI2_TRUE);
    // SAFETY: writable out-pointers.
    assert_eq!(
        unsafe {
            api::completed_integrator_step::<Oscillator>(me.c, FMI2_TRUE, &mut enter, &mut stop)
        },
        Status::Ok
    );
    assert_eq!((enter, stop), (FMI2_FALSE, FMI2_FALSE));
    // SAFETY: zero event indicators.
    assert_eq!(
        unsafe { api::get_event_indicators::<Oscillator>(me.c, null_mut(), 0) },
        Status::Ok
    );
    assert_eq!(me.derivatives(3).0, Status::Error);
    assert!(me
        .last_message()
        .contains("nx = 3, but the model has 2 continuous states"));
}

#[test]
fn model_exchange_rk4_on_the_derivatives_matches_the_co_simulation_step() {
    let me = instantiate::<Oscillator>(Kind::ModelExchange);
    me.initialize();
    assert_eq!(me.new_discrete_states().0, Status::Ok);
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let cs = instantiate::<Oscillator>(Kind::CoSimulation);
    cs.initialize();
    let deriv = |x: [f64; 2]| {
        assert_eq!(me.set_states(&x), Status::Ok);
        let d = me.derivatives(2).1;
        [d[0], d[1]]
    };
    let mut x = [0.01, 0.0];
    for k in 0..200 {
        let h = TS;
        let k1 = deriv(x);
        let k2 = deriv([x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1]]);
        let k3 = deriv([x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1]]);
        let k4 = deriv([x[0] + h * k3[0], x[1] + h * k3[1]]);
        for i in 0..2 {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        assert_eq!(cs.do_step(k as f64 * TS, TS), Status::Ok);
        assert!(
            (cs.real(X) - x[0]).abs() < 1e-15 && (cs.real(V) - x[1]).abs() < 1e-13,
            "step {k}"
        );
    }
}

// ---------------------------------------------------------------------------
// Reset
// ---------------------------------------------------------------------------

#[test]
fn reset_after_an_error_restores_start_values_and_time_zero() {
    let f = cs_lag();
    assert_eq!(f.set_real(&U, &[1.0; 6]), Status::Ok);
    assert_eq!(f.do_step(0.0, 5.0 * TS), Status::Ok);
    assert_eq!(
        f.do_step(0.0, TS),
        Status::Error,
        "wrong communication point"
    );
    assert_eq!(f.instance().core.state, State::Error);
    assert_eq!(f.reset(), Status::Ok);
    assert_eq!(f.instance().core.state, State::Instantiated);
    assert_eq!(f.instance().core.clock.ticks(), 0);
    f.initialize();
    assert_eq!(f.get_real(&U).1, [0.0; 6]);
    assert_eq!(f.get_real(&Y).1, [0.0; 6]);
    assert_eq!(f.do_step(0.0, TS), Status::Ok, "time starts again at 0");
}

// ---------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------

fn run_cs(f: &Fmu<Lag>, from_tick: u64, n: u64) -> Vec<Vec<f64>> {
    (from_tick..from_tick + n)
        .map(|k| {
            let t = k as f64 * TS;
            assert_eq!(f.set_real(&U, &u_of(t)), Status::Ok);
            assert_eq!(f.do_step(t, TS), Status::Ok);
            f.get_real(&Y).1
        })
        .collect()
}

#[test]
fn fmu_state_get_and_set_resumes_bit_identically() {
    let f = cs_lag();
    run_cs(&f, 0, 100);
    let (s, mut saved) = f.get_state();
    assert_eq!(s, Status::Ok);
    let first = run_cs(&f, 100, 200);
    assert_eq!(f.set_state(saved), Status::Ok);
    assert_eq!(f.instance().core.clock.ticks(), 100);
    assert_eq!(run_cs(&f, 100, 200), first);
    // Getting again into the same object overwrites it in place.
    let before = saved;
    // SAFETY: a state of this instance, writable out-pointer.
    assert_eq!(
        unsafe { api::get_fmu_state::<Lag>(f.c, &mut saved) },
        Status::Ok
    );
    assert_eq!(saved, before);
    assert_eq!(f.free_state(&mut saved), Status::Ok);
    assert!(saved.is_null());
}

#[test]
fn serialized_state_freed_deserialized_and_set_resumes_bit_identically() {
    let f = cs_lag();
    run_cs(&f, 0, 100);
    let (_, mut saved) = f.get_state();
    let bytes = f.serialize(saved);
    assert_eq!(f.free_state(&mut saved), Status::Ok);
    let first = run_cs(&f, 100, 200);

    // Into a fresh instance of the same FMU.
    let g = cs_lag();
    let (s, mut restored) = g.deserialize(&bytes);
    assert_eq!(s, Status::Ok, "{}", g.last_message());
    assert_eq!(g.set_state(restored), Status::Ok);
    assert_eq!(run_cs(&g, 100, 200), first);
    assert_eq!(g.free_state(&mut restored), Status::Ok);

    // A buffer of the wrong size is refused.
    let (_, s) = g.get_state();
    let mut small = vec![0u8; bytes.len() - 1];
    // SAFETY: buffer of small.len() bytes.
    assert_eq!(
        unsafe { api::serialize_fmu_state::<Lag>(g.c, s, small.as_mut_ptr().cast(), small.len()) },
        Status::Error
    );
}

#[test]
fn model_exchange_state_round_trip_keeps_held_inputs_and_time() {
    let me = instantiate::<Lag>(Kind::ModelExchange);
    me.initialize();
    me.new_discrete_states();
    me.set_real(&U, &[1.0; 6]);
    me.enter_continuous_time_mode();
    me.set_time(0.5 * TS);
    let (_, saved) = me.get_state();
    let bytes = me.serialize(saved);
    let events = |f: &Fmu<Lag>| {
        f.set_real(&U, &[2.0; 6]);
        f.set_time(TS);
        f.enter_event_mode();
        f.new_discrete_states();
        f.get_real(&Y).1
    };
    let first = events(&me);
    assert_eq!(first, [A; 6], "stepped with the held u = 1, not u = 2");
    let (_, restored) = me.deserialize(&bytes);
    assert_eq!(me.set_state(restored), Status::Ok);
    assert_eq!(me.instance().core.state, State::ContinuousTimeMode);
    assert_eq!(events(&me), first);
}

fn rejected(f: &Fmu<Lag>, bytes: &[u8]) -> String {
    let (s, p) = f.deserialize(bytes);
    assert_eq!(s, Status::Error, "accepted");
    assert!(p.is_null());
    let m = f.last_message();
    assert_eq!(f.reset(), Status::Ok);
    m
}

#[test]
fn serialized_states_of_other_models_builds_versions_or_truncated_are_rejected() {
    let f = cs_lag();
    run_cs(&f, 0, 10);
    let (_, saved) = f.get_state();
    let good = f.serialize(saved);
    let f = instantiate::<Lag>(Kind::CoSimulation);

    let o = instantiate::<Oscillator>(Kind::CoSimulation);
    let (_, os) = o.get_state();
    let m = rejected(&f, &o.serialize(os));
    assert!(
        m.contains(
            "belongs to model \"WishboneFixtureOscillator\", this FMU is \"WishboneFixtureLag\""
        ),
        "{m}"
    );

    let at = |needle: &[u8]| {
        good.windows(needle.len())
            .position(|w| w == needle)
            .unwrap()
    };
    let mut b = good.clone();
    let lag_guid = guid::<Lag>();
    let g = at(lag_guid.as_bytes());
    b[g + 1] = b'0';
    let m = rejected(&f, &b);
    assert!(
        m.contains("comes from a build with GUID {0est-guid-of") && m.contains(&guid::<Lag>()),
        "{m}"
    );

    let mut b = good.clone();
    let v = g + lag_guid.len();
    b[v..v + 4].copy_from_slice(&2u32.to_le_bytes());
    let m = rejected(&f, &b);
    assert!(
        m.contains("model state version 2, this FMU reads version 1"),
        "{m}"
    );

    let mut b = good.clone();
    b[8..12].copy_from_slice(&9u32.to_le_bytes());
    assert!(rejected(&f, &b).contains("format version 9"));

    let mut b = good.clone();
    b[0] = b'X';
    assert!(rejected(&f, &b).contains("not a serialized Wishbone FMU state"));

    let mut b = good.clone();
    b.push(0);
    assert!(rejected(&f, &b).contains("1 trailing bytes"));

    for n in 0..good.len() {
        let m = rejected(&f, &good[..n]);
        assert!(
            m.contains("truncated") || m.contains("not a serialized"),
            "{n}: {m}"
        );
    }

    let me = instantiate::<Lag>(Kind::ModelExchange);
    let (s, _) = me.deserialize(&good);
    assert_eq!(s, Status::Error);
    assert!(me
        .last_message()
        .contains("saved by a Co-Simulation instance, this instance is Model Exchange"));
}

// ---------------------------------------------------------------------------
// Logging
// ---------------------------------------------------------------------------

#[test]
fn advisories_answer_ok_and_are_logged_only_when_their_category_is_on() {
    let f = cs_lag();
    assert_eq!(f.set_real(&[U[1]], &[2000.0]), Status::Ok);
    assert_eq!(
        f.do_step(0.0, TS),
        Status::Ok,
        "an advisory: nothing for the importer to act on"
    );
    assert!(f.messages().is_empty());
    assert_eq!(f.set_real(&[U[1]], &[0.0]), Status::Ok);
    assert_eq!(f.do_step(TS, TS), Status::Ok);
    assert_eq!(f.set_debug_logging(true, &["logStatusWarning"]), Status::Ok);
    assert_eq!(f.set_real(&[U[1]], &[-3000.0]), Status::Ok);
    assert_eq!(f.do_step(2.0 * TS, 2.0 * TS), Status::Ok);
    let m = f.messages();
    assert_eq!(m.len(), 1, "once per excursion: {m:?}");
    assert_eq!(m[0].category, "logStatusWarning");
    assert_eq!(m[0].status, Status::Warning as i32);
    // Stamped with the sample whose input it is: the first of the two, at
    // t = 2 ms, not the end of the step.
    assert_eq!(
        m[0].text,
        "t = 0.002 s: input u_2 = -3000 is outside the envelope the model was validated for"
    );
    assert_eq!(
        f.set_debug_logging(true, &["logNoSuchThing"]),
        Status::Error
    );
    assert!(f
        .last_message()
        .contains("unknown log category \"logNoSuchThing\""));
}

// ---------------------------------------------------------------------------
// Unsupported functions and status queries
// ---------------------------------------------------------------------------

#[test]
fn unsupported_functions_answer_fmi2_error_naming_the_capability() {
    let f = cs_lag();
    let mut out = [0.0];
    // SAFETY: our live instance; the arguments are not read.
    let s = unsafe {
        api::get_directional_derivative::<Lag>(
            f.c,
            Y.as_ptr(),
            1,
            U.as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    assert_eq!(s, Status::Error);
    assert!(f
        .last_message()
        .contains("providesDirectionalDerivative = false"));
    let f = cs_lag();
    // SAFETY: as above.
    let s = unsafe {
        api::set_real_input_derivatives::<Lag>(f.c, U.as_ptr(), 1, [1].as_ptr(), [1.0].as_ptr())
    };
    assert_eq!(s, Status::Error);
    assert!(f.last_message().contains("canInterpolateInputs = false"));
    let f = cs_lag();
    // SAFETY: as above.
    let s = unsafe {
        api::get_real_output_derivatives::<Lag>(f.c, Y.as_ptr(), 1, [1].as_ptr(), out.as_mut_ptr())
    };
    assert_eq!(s, Status::Error);
    assert!(f.last_message().contains("maxOutputDerivativeOrder = 0"));
}

#[test]
fn status_queries_answer_what_a_synchronous_slave_knows() {
    let f = cs_lag();
    assert_eq!(f.do_step(0.0, 4.0 * TS), Status::Ok);
    let mut status = Status::Fatal;
    let (mut b, mut t) = (7, 0.0);
    // SAFETY: our live instance, writable out-pointers.
    unsafe {
        assert_eq!(
            api::get_status::<Lag>(f.c, FMI2_DO_STEP_STATUS, &mut status),
            Status::Discard
        );
        assert_eq!(
            api::get_boolean_status::<Lag>(f.c, FMI2_TERMINATED, &mut b),
            Status::Ok
        );
        assert_eq!(
            api::get_real_status::<Lag>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
            Status::Ok
        );
    }
    assert_eq!((b, t), (FMI2_FALSE, 0.004));
    let mut text = std::ptr::null::<c_char>();
    // SAFETY: as above.
    assert_eq!(
        unsafe { api::get_string_status::<Lag>(f.c, FMI2_PENDING_STATUS, &mut text) },
        Status::Discard
    );
    assert_eq!(
        f.instance().core.state,
        State::StepComplete,
        "fmi2Discard is not an error"
    );
}

#[test]
fn a_discarded_status_query_logs_why() {
    let f = cs_lag();
    let mut status = Status::Ok;
    // SAFETY: our live instance, writable out-pointer.
    let s = unsafe { api::get_status::<Lag>(f.c, FMI2_DO_STEP_STATUS, &mut status) };
    assert_eq!(s, Status::Discard);
    let m = f.messages().pop().expect("a message");
    assert_eq!((m.status, m.category.as_str()), (2, "logStatusDiscard"));
    assert!(m.text.contains("fmi2GetStatus"), "{}", m.text);
}

#[test]
fn an_fmu_state_not_of_this_instance_is_refused_unread() {
    let (f, g) = (cs_lag(), cs_lag());
    let (_, theirs) = g.get_state();
    let mut junk = [u64::MAX; 16];
    for p in [theirs, junk.as_mut_ptr().cast()] {
        assert_eq!(f.set_state(p), Status::Error);
        assert!(
            f.last_message().contains("not a state of this instance"),
            "{}",
            f.last_message()
        );
        let mut q = p;
        assert_eq!(f.free_state(&mut q), Status::Error);
        assert_eq!(q, p, "left to its owner");
    }
    // A freed state is no longer this instance's either.
    let (_, mut mine) = f.get_state();
    let stale = mine;
    assert_eq!(f.free_state(&mut mine), Status::Ok);
    assert_eq!(f.set_state(stale), Status::Error);
    // `theirs` is freed with `g` (tests/run.sh checks this under valgrind).
}

#[test]
fn a_step_or_time_beyond_the_clock_is_refused_instead_of_run() {
    let f = cs_lag();
    assert_eq!(f.do_step(0.0, 1e300), Status::Error);
    assert!(
        f.last_message().contains("too large"),
        "{}",
        f.last_message()
    );
    let me = instantiate::<Lag>(Kind::ModelExchange);
    me.initialize();
    assert_eq!(me.set_time(1e300), Status::Error);
    assert!(
        me.last_message().contains("too late"),
        "{}",
        me.last_message()
    );
}

// ---------------------------------------------------------------------------
// Threads
// ---------------------------------------------------------------------------

fn lag_run() -> Vec<u64> {
    let f = cs_lag();
    run_cs(&f, 0, 2000)
        .into_iter()
        .flatten()
        .map(f64::to_bits)
        .collect()
}

fn oscillator_run() -> Vec<u64> {
    let f = instantiate::<Oscillator>(Kind::CoSimulation);
    f.initialize();
    (0..2000)
        .flat_map(|k| {
            let t = k as f64 * TS;
            assert_eq!(f.set_real(&[F], &[(3.0 * t).sin()]), Status::Ok);
            assert_eq!(f.do_step(t, TS), Status::Ok);
            [f.real(X).to_bits(), f.real(V).to_bits()]
        })
        .collect()
}

#[test]
fn sixteen_instances_on_sixteen_threads_match_one_bit_for_bit() {
    let (lag, osc) = (lag_run(), oscillator_run());
    let results: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..16)
            .map(|i| {
                s.spawn(move || {
                    if i % 2 == 0 {
                        (0, lag_run())
                    } else {
                        (1, oscillator_run())
                    }
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (which, r) in results {
        assert_eq!(r, if which == 0 { lag.clone() } else { osc.clone() });
    }
}

#[test]
fn a_null_instance_is_refused_without_a_crash() {
    let null = null_mut();
    // SAFETY: NULL is allowed by the layer's contract.
    unsafe {
        assert_eq!(api::do_step::<Lag>(null, 0.0, TS, FMI2_TRUE), Status::Error);
        assert_eq!(api::reset::<Lag>(null), Status::Error);
        api::free_instance::<Lag>(null);
        let mut s: Fmi2FmuState = null_mut();
        assert_eq!(api::free_fmu_state::<Lag>(null, &mut s), Status::Error);
    }
}
