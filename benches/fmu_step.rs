//! One 1 ms HIL cycle of each FMU as an importer runs it, through the FMI
//! 2.0 C entry points (`wishbone::fmi::api`, which the exported `fmi2*`
//! symbols call one to one): `fmi2SetReal` (all 16 inputs: hub loads, rack
//! command and the chassis motion of a car that moves) + `fmi2DoStep(1 ms)` +
//! `fmi2GetReal` (all 40 Real outputs both FMUs share: the suspension's
//! 16, the wrench on the chassis and the six joints' reactions) +
//! `fmi2GetBoolean` (in_envelope, WishboneNarx), for WishboneNarx and
//! WishbonePhysics in one run, their ratio, and the test fixture `Lag` (six
//! first-order lags, a few multiply-adds), whose cycle is the FMI layer's
//! own cost.
//!
//! Figures (`cargo bench --bench fmu_step`, quiet 2-vCPU AMD EPYC Zen 4,
//! session 8): WishboneNarx 2.34 us, WishbonePhysics 4.83 us, Lag 95 ns.
//! Targets 1 us and 5 us: the physics meets its own, the NARX misses its.
//! Where the NARX's cycle goes (`perf record` of this bench, shares of
//! the cycle): the two networks in closed loop with the a_wc network's
//! fixed point followed by two Newton steps a sample (each a Jacobian and
//! a 3 x 3 solve) 27 %, of which `exp` of the logsig nodes 7 %: the
//! networks are a few hundred multiply-adds, the fixed point's tracking as
//! much again; the exact kinematics of the q_lca angle (one loop closure
//! with its `acos`/`atan2` and Newton polish, the velocity, partial
//! velocity and acceleration passes) 20 %; the loads on the chassis
//! (d'Alembert loads, the 4 x 4 solve, the pivots) 17 %; the chassis
//! motion's load on the networks (its generalized force) 5 %; copies of
//! the pose structs 5 %; the FMI layer (argument checks, state machine,
//! clock) 10 %, the `Lag` cycle's 95 ns; the envelope's cell lookup 2 %.
//! The physics' cycle is four RK4 stages and the outputs' evaluation, each
//! a loop closure (a quarter of the cycle), velocity and acceleration
//! passes and Kane's projections, plus the loads on the chassis (7 %).

use std::ffi::{c_void, CString};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::ptr::null_mut;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, Criterion};
use wishbone::fmi::api;
use wishbone::fmi::ffi::{
    Fmi2CallbackFunctions, Fmi2Component, Status, FMI2_CO_SIMULATION, FMI2_FALSE, FMI2_TRUE,
};
use wishbone::fmi::identity::{self, Identity};
use wishbone::fmi::model::Model;
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::fmu::PhysicsFmu;
use wishbone_fixture_fmu::Lag;

/// The identity the bench's `resources/identity.json` gives `M`.
fn identity<M: Model>() -> Identity {
    Identity {
        model_identifier: M::MODEL_IDENTIFIER.into(),
        guid: "{bench}".into(),
    }
}

/// `resources/` as the packager lays it out.
fn resources<M: Model>() -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "wishbone-bench-{}-{}",
        M::MODEL_IDENTIFIER,
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    for r in M::RESOURCES {
        std::fs::copy(
            Path::new(env!("CARGO_MANIFEST_DIR")).join(r.source),
            dir.join(r.name),
        )
        .unwrap();
    }
    std::fs::write(dir.join(identity::FILE), identity::<M>().to_json()).unwrap();
    dir
}

fn started<M: Model>() -> Fmi2Component {
    let callbacks = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut::<c_void>(),
    };
    let uri = CString::new(format!("file://{}", resources::<M>().display())).unwrap();
    let guid = CString::new(identity::<M>().guid).unwrap();
    // SAFETY: valid strings and callbacks; the instance is used on this thread only.
    unsafe {
        let c = api::instantiate::<M>(
            c"bench".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        assert!(!c.is_null());
        assert_eq!(
            api::set_real::<M>(c, [2u32].as_ptr(), 1, [691.6].as_ptr()),
            Status::Ok
        );
        assert_eq!(
            api::setup_experiment::<M>(c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
            Status::Ok
        );
        assert_eq!(api::enter_initialization_mode::<M>(c), Status::Ok);
        assert_eq!(api::exit_initialization_mode::<M>(c), Status::Ok);
        c
    }
}

/// Inputs per cycle: hub loads, rack command, chassis motion.
const N_U: usize = 16;

/// Hub loads of a moderate corner at tick k, inside the training envelope,
/// on a body that brakes, corners, heaves, rolls and pitches.
fn hub_loads(k: u64) -> [f64; N_U] {
    let t = k as f64 * 1e-3;
    [
        -50.0 * (3.0 * t).sin(),
        150.0 * (2.0 * t).sin(),
        691.6 + 150.0 * (7.0 * t).sin(),
        -10.0 * (2.0 * t).sin(),
        3.0 * t.sin(),
        (2.0 * t).cos(),
        0.002 * (2.0 * t).sin(),
        -2.0 * (3.0 * t).sin(),
        3.0 * (2.0 * t).sin(),
        9.81 + 1.5 * (7.0 * t).sin(),
        0.1 * (5.0 * t).sin(),
        -0.05 * (4.0 * t).sin(),
        0.3 * (2.0 * t).sin(),
        0.5 * (5.0 * t).cos(),
        -0.2 * (4.0 * t).cos(),
        0.6 * (2.0 * t).cos(),
    ]
}

/// Samples of [`hub_loads`] the cycles go round, computed before timing
/// (the sines would otherwise be a quarter of the NARX cycle).
const TABLE: usize = 6283;

/// Real outputs read per cycle: a_wc .. camber (value references 7..=22)
/// and the loads on the chassis (43..=66).
const N_Y: usize = 40;

/// A started instance and the value references one cycle sets and reads.
struct Rig<M: Model> {
    c: Fmi2Component,
    u_vr: &'static [u32],
    y_vr: &'static [u32],
    /// Boolean output read each cycle (in_envelope), if the model has one.
    flag_vr: Option<u32>,
    k: u64,
    model: std::marker::PhantomData<M>,
}

impl<M: Model> Rig<M> {
    fn new(u_vr: &'static [u32], y_vr: &'static [u32], flag_vr: Option<u32>) -> Self {
        Rig {
            c: started::<M>(),
            u_vr,
            y_vr,
            flag_vr,
            k: 0,
            model: std::marker::PhantomData,
        }
    }

    /// One cycle on the next table row; panics if the FMU refused it.
    fn cycle(&mut self, table: &[[f64; N_U]], y: &mut [f64; N_Y]) {
        let u = &table[self.k as usize % TABLE];
        let (nu, ny) = (self.u_vr.len(), self.y_vr.len());
        // SAFETY: our live instance and arrays of the stated lengths.
        unsafe {
            let s1 = api::set_real::<M>(self.c, self.u_vr.as_ptr(), nu, black_box(u.as_ptr()));
            let s2 = api::do_step::<M>(self.c, self.k as f64 * 1e-3, 1e-3, FMI2_TRUE);
            let s3 = api::get_real::<M>(self.c, self.y_vr.as_ptr(), ny, y.as_mut_ptr());
            let mut flag = FMI2_FALSE;
            let s4 = match self.flag_vr {
                Some(vr) => api::get_boolean::<M>(self.c, &vr, 1, &mut flag),
                None => Status::Ok,
            };
            assert!(s1 == Status::Ok && s2 == Status::Ok && s3 == Status::Ok && s4 == Status::Ok);
            black_box(flag);
        }
        self.k += 1;
        black_box(y);
    }

    /// Mean wall time of `steps` cycles [s].
    fn per_step(&mut self, table: &[[f64; N_U]], steps: u64) -> f64 {
        let mut y = [0.0; N_Y];
        let t = Instant::now();
        for _ in 0..steps {
            self.cycle(table, &mut y);
        }
        t.elapsed().as_secs_f64() / steps as f64
    }

    fn bench(&mut self, c: &mut Criterion, table: &[[f64; N_U]]) {
        let name = format!(
            "{}: fmi2SetReal({}) + fmi2DoStep(1 ms) + fmi2GetReal({})",
            M::MODEL_IDENTIFIER,
            self.u_vr.len(),
            self.y_vr.len()
        );
        let mut y = [0.0; N_Y];
        c.bench_function(&name, |b| b.iter(|| self.cycle(table, &mut y)));
    }
}

impl<M: Model> Drop for Rig<M> {
    fn drop(&mut self) {
        // SAFETY: our live instance, freed once.
        unsafe { api::free_instance::<M>(self.c) };
    }
}

fn steps(c: &mut Criterion) {
    const U: [u32; N_U] = [0, 1, 2, 3, 4, 5, 6, 34, 35, 36, 37, 38, 39, 40, 41, 42];
    const Y: [u32; N_Y] = {
        let mut y = [0; N_Y];
        let mut i = 0;
        while i < N_Y {
            y[i] = if i < 16 {
                7 + i as u32
            } else {
                43 + (i - 16) as u32
            };
            i += 1;
        }
        y
    };
    let table: Vec<[f64; N_U]> = (0..TABLE as u64).map(hub_loads).collect();
    let mut narx = Rig::<NarxFmu>::new(&U, &Y, Some(0));
    let mut physics = Rig::<PhysicsFmu>::new(&U, &Y, None);
    let mut layer = Rig::<Lag>::new(&[0, 1, 2, 3, 4, 5], &[6, 7, 8, 9, 10, 11], None);
    narx.bench(c, &table);
    physics.bench(c, &table);
    layer.bench(c, &table);
    // The ratio from interleaved runs of equal length, so both see the same machine load.
    let (mut tn, mut tp) = (0.0, 0.0);
    for _ in 0..5 {
        tn += narx.per_step(&table, 20_000);
        tp += physics.per_step(&table, 2_000);
    }
    println!(
        "one 1 ms cycle: WishboneNarx {:.0} ns, WishbonePhysics {:.0} ns, physics / NARX = {:.1}",
        tn / 5.0 * 1e9,
        tp / 5.0 * 1e9,
        tp / tn
    );
}

criterion_group!(benches, steps);
criterion_main!(benches);
