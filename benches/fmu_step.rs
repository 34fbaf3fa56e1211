//! One 1 ms HIL cycle of each shipped FMU through the FMI 2.0 C entry
//! points (`wishbone::fmi::api`, which the exported `fmi2*` symbols call
//! one to one): `fmi2SetReal` (7 hub inputs) + `fmi2DoStep(1 ms)` +
//! `fmi2GetReal` (a_wc, F_lcas, v_wc), WishboneNarx and WishbonePhysics in
//! one run, and their ratio.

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
use wishbone::fmi::model::Model;
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::fmu::PhysicsFmu;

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
    let guid = CString::new(M::GUID).unwrap();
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

/// Hub loads of a moderate corner at tick k, inside the training envelope.
fn hub_loads(k: u64) -> [f64; 7] {
    let t = k as f64 * 1e-3;
    [
        -50.0 * (3.0 * t).sin(),
        150.0 * (2.0 * t).sin(),
        691.6 + 150.0 * (7.0 * t).sin(),
        -10.0 * (2.0 * t).sin(),
        3.0 * t.sin(),
        (2.0 * t).cos(),
        0.002 * (2.0 * t).sin(),
    ]
}

/// Samples of [`hub_loads`] the cycles go round, computed before timing
/// (the sines would otherwise be a quarter of the NARX cycle).
const TABLE: usize = 6283;

/// One cycle at tick `k`; panics if the FMU refused it.
fn cycle<M: Model>(c: Fmi2Component, table: &[[f64; 7]], k: u64, y: &mut [f64; 9]) {
    const U_VR: [u32; 7] = [0, 1, 2, 3, 4, 5, 6];
    const Y_VR: [u32; 9] = [7, 8, 9, 10, 11, 12, 13, 14, 15];
    let u = &table[k as usize % TABLE];
    // SAFETY: our live instance and arrays of the stated lengths.
    unsafe {
        let s1 = api::set_real::<M>(c, U_VR.as_ptr(), 7, black_box(u.as_ptr()));
        let s2 = api::do_step::<M>(c, k as f64 * 1e-3, 1e-3, FMI2_TRUE);
        let s3 = api::get_real::<M>(c, Y_VR.as_ptr(), 9, y.as_mut_ptr());
        assert!(s1 == Status::Ok && s2 == Status::Ok && s3 == Status::Ok);
    }
    black_box(y);
}

fn per_step<M: Model>(c: Fmi2Component, table: &[[f64; 7]], k: &mut u64, steps: u64) -> f64 {
    let mut y = [0.0; 9];
    let t = Instant::now();
    for _ in 0..steps {
        cycle::<M>(c, table, *k, &mut y);
        *k += 1;
    }
    t.elapsed().as_secs_f64() / steps as f64
}

fn steps(c: &mut Criterion) {
    let table: Vec<[f64; 7]> = (0..TABLE as u64).map(hub_loads).collect();
    let narx = started::<NarxFmu>();
    let physics = started::<PhysicsFmu>();
    let (mut kn, mut kp) = (0u64, 0u64);
    let mut y = [0.0; 9];
    c.bench_function(
        "WishboneNarx: fmi2SetReal(7) + fmi2DoStep(1 ms) + fmi2GetReal(9)",
        |b| {
            b.iter(|| {
                cycle::<NarxFmu>(narx, &table, kn, &mut y);
                kn += 1;
            })
        },
    );
    c.bench_function(
        "WishbonePhysics: fmi2SetReal(7) + fmi2DoStep(1 ms) + fmi2GetReal(9)",
        |b| {
            b.iter(|| {
                cycle::<PhysicsFmu>(physics, &table, kp, &mut y);
                kp += 1;
            })
        },
    );
    // The ratio from interleaved runs of equal length, so both see the same machine load.
    let (mut tn, mut tp) = (0.0, 0.0);
    for _ in 0..5 {
        tn += per_step::<NarxFmu>(narx, &table, &mut kn, 20_000);
        tp += per_step::<PhysicsFmu>(physics, &table, &mut kp, 2_000);
    }
    println!(
        "one 1 ms cycle: WishboneNarx {:.0} ns, WishbonePhysics {:.0} ns, physics / NARX = {:.1}",
        tn / 5.0 * 1e9,
        tp / 5.0 * 1e9,
        tp / tn
    );
    // SAFETY: our live instances, freed once.
    unsafe {
        api::free_instance::<NarxFmu>(narx);
        api::free_instance::<PhysicsFmu>(physics);
    }
}

criterion_group!(benches, steps);
criterion_main!(benches);
