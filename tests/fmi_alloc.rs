//! The 1 ms co-simulation path allocates nothing: after instantiation and
//! initialization, `fmi2SetReal` + `fmi2DoStep` + `fmi2GetReal` (logging
//! off) make no heap allocation. Own test binary, because it installs a
//! counting global allocator.

mod fmi_support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fmi_support::*;
use wishbone::fmi::ffi::Status;
use wishbone::narx::fmu::NarxFmu;
use wishbone::physics::fmu::PhysicsFmu;
use wishbone_fixture_fmu::{Lag, Oscillator};

/// Counts allocations per thread, while that thread measures (tests run
/// in parallel threads).
struct Counting;

thread_local! {
    static MEASURED: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    if MEASURED.with(Cell::get) {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
    }
}

// SAFETY: defers to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_in(f: impl FnOnce()) -> usize {
    ALLOCATIONS.with(|n| n.set(0));
    MEASURED.with(|m| m.set(true));
    f();
    MEASURED.with(|m| m.set(false));
    ALLOCATIONS.with(Cell::get)
}

#[test]
fn set_real_do_step_get_real_allocate_nothing_after_instantiation() {
    let lag = instantiate::<Lag>(Kind::CoSimulation);
    lag.initialize();
    let osc = instantiate::<Oscillator>(Kind::CoSimulation);
    osc.initialize();
    let u_vr = [0u32, 1, 2, 3, 4, 5];
    let y_vr = [6u32, 7, 8, 9, 10, 11];
    let (mut u, mut y) = ([0.0; 6], [0.0; 6]);
    let mut xv = [0.0; 2];
    let n = allocations_in(|| {
        for k in 0..10_000u32 {
            let t = f64::from(k) * TS;
            u[0] = t.sin() * 2000.0; // leaves the envelope: an advisory, logging off
            assert_eq!(lag.set_real(&u_vr, &u), Status::Ok);
            assert_eq!(lag.do_step(t, TS), Status::Ok);
            // SAFETY: our live instance and arrays of six elements.
            let g = unsafe {
                wishbone::fmi::api::get_real::<Lag>(lag.c, y_vr.as_ptr(), 6, y.as_mut_ptr())
            };
            assert_eq!(g, Status::Ok);
            assert_eq!(osc.set_real(&[0], &[t.cos()]), Status::Ok);
            assert_eq!(osc.do_step(t, TS), Status::Ok);
            // SAFETY: our live instance and arrays of two elements.
            let g = unsafe {
                wishbone::fmi::api::get_real::<Oscillator>(
                    osc.c,
                    [1u32, 2].as_ptr(),
                    2,
                    xv.as_mut_ptr(),
                )
            };
            assert_eq!(g, Status::Ok);
        }
    });
    assert_eq!(n, 0, "{n} heap allocations on the 1 ms path");
    assert!(y[0] != 0.0 && xv[0] != 0.0);
}

#[test]
fn model_exchange_event_and_derivative_calls_allocate_nothing() {
    let me = instantiate::<Lag>(Kind::ModelExchange);
    me.initialize();
    assert_eq!(me.new_discrete_states().0, Status::Ok);
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let osc = instantiate::<Oscillator>(Kind::ModelExchange);
    osc.initialize();
    assert_eq!(osc.new_discrete_states().0, Status::Ok);
    assert_eq!(osc.enter_continuous_time_mode(), Status::Ok);
    let mut dx = [0.0; 2];
    let n = allocations_in(|| {
        for k in 1..2000u32 {
            let t = f64::from(k) * TS;
            assert_eq!(me.set_time(t), Status::Ok);
            assert_eq!(me.set_real(&[0], &[t]), Status::Ok);
            assert_eq!(me.enter_event_mode(), Status::Ok);
            // SAFETY: our live instance, a writable event info.
            let mut info = wishbone::fmi::ffi::Fmi2EventInfo {
                new_discrete_states_needed: 0,
                terminate_simulation: 0,
                nominals_of_continuous_states_changed: 0,
                values_of_continuous_states_changed: 0,
                next_event_time_defined: 0,
                next_event_time: 0.0,
            };
            // SAFETY: as above.
            assert_eq!(
                unsafe { wishbone::fmi::api::new_discrete_states::<Lag>(me.c, &mut info) },
                Status::Ok
            );
            assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
            assert_eq!(osc.set_time(t), Status::Ok);
            assert_eq!(osc.set_states(&[0.01, t]), Status::Ok);
            // SAFETY: room for two derivatives.
            assert_eq!(
                unsafe {
                    wishbone::fmi::api::get_derivatives::<Oscillator>(osc.c, dx.as_mut_ptr(), 2)
                },
                Status::Ok
            );
        }
    });
    assert_eq!(n, 0, "{n} heap allocations in Model Exchange calls");
}

/// One HIL cycle of a shipped FMU through the C ABI: set all 16 inputs
/// (the hub loads and the motion of a chassis that brakes, corners, heaves,
/// rolls and pitches), one 1 ms step, read all 40 Real outputs (the loads
/// on the chassis among them).
fn shipped_cycle_allocates_nothing<M: wishbone::fmi::model::Model>() {
    let fmu = instantiate::<M>(Kind::CoSimulation);
    assert_eq!(fmu.set_real(&[2], &[691.6]), Status::Ok);
    fmu.initialize();
    let u_vr = [0u32, 1, 2, 3, 4, 5, 6, 34, 35, 36, 37, 38, 39, 40, 41, 42];
    let y_vr: Vec<u32> = (7..23).chain(43..67).collect();
    let mut y = [0.0; 40];
    let n = allocations_in(|| {
        for k in 0..5_000u32 {
            let t = f64::from(k) * TS;
            let u = [
                -100.0 * (3.0 * t).sin(),
                300.0 * (2.0 * t).sin(),
                691.6 + 200.0 * (7.0 * t).sin(),
                -20.0 * (2.0 * t).sin(),
                5.0 * t.sin(),
                2.0 * (2.0 * t).cos(),
                0.003 * (2.0 * t).sin(),
                -2.0 * (3.0 * t).sin(),
                3.0 * (2.0 * t).sin(),
                9.81 + 1.5 * (7.0 * t).sin(),
                0.1 * (5.0 * t).sin(),
                -0.05 * (4.0 * t).sin(),
                0.3 * (2.0 * t).sin(),
                0.5 * (5.0 * t).cos(),
                -0.2 * (4.0 * t).cos(),
                0.6 * (2.0 * t).cos(),
            ];
            assert_eq!(fmu.set_real(&u_vr, &u), Status::Ok);
            assert_eq!(fmu.do_step(t, TS), Status::Ok);
            // SAFETY: our live instance and arrays of forty elements.
            let g = unsafe {
                wishbone::fmi::api::get_real::<M>(fmu.c, y_vr.as_ptr(), 40, y.as_mut_ptr())
            };
            assert_eq!(g, Status::Ok);
        }
        // Steps between ticks (a 0.7 ms master grid) take the same path
        // plus the substeps: still nothing allocated.
        let mut t = 5.0;
        for _ in 0..1_000 {
            assert_eq!(fmu.do_step(t, 0.7e-3), Status::Ok);
            t += 0.7e-3;
        }
    });
    assert_eq!(
        n,
        0,
        "{}: {n} heap allocations on the 1 ms path",
        M::MODEL_IDENTIFIER
    );
    assert!(y.iter().all(|v| v.is_finite()) && y[5] != 0.0);
}

#[test]
fn wishbone_physics_cycle_allocates_nothing() {
    shipped_cycle_allocates_nothing::<PhysicsFmu>();
}

#[test]
fn wishbone_physics_model_exchange_calls_allocate_nothing() {
    let me = instantiate::<PhysicsFmu>(Kind::ModelExchange);
    assert_eq!(me.set_real(&[2], &[691.6]), Status::Ok);
    me.initialize();
    assert_eq!(me.new_discrete_states().0, Status::Ok);
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let y_vr: Vec<u32> = (7..23).collect();
    let (mut dx, mut y) = ([0.0; 4], [0.0; 16]);
    let n = allocations_in(|| {
        for k in 1..2000u32 {
            let t = f64::from(k) * TS;
            assert_eq!(me.set_time(t), Status::Ok);
            assert_eq!(me.set_real(&[2], &[691.6 + 100.0 * t.sin()]), Status::Ok);
            assert_eq!(me.set_states(&[0.01 * t.sin(), 0.1, 0.0, 0.0]), Status::Ok);
            // SAFETY: room for four derivatives.
            let d = unsafe {
                wishbone::fmi::api::get_derivatives::<PhysicsFmu>(me.c, dx.as_mut_ptr(), 4)
            };
            assert_eq!(d, Status::Ok);
            // SAFETY: our live instance and arrays of sixteen elements.
            let g = unsafe {
                wishbone::fmi::api::get_real::<PhysicsFmu>(me.c, y_vr.as_ptr(), 16, y.as_mut_ptr())
            };
            assert_eq!(g, Status::Ok);
        }
    });
    assert_eq!(
        n, 0,
        "{n} heap allocations in WishbonePhysics Model Exchange calls"
    );
    assert!(dx[1] != 0.0 && y[2].is_finite());
}

#[test]
fn wishbone_narx_cycle_allocates_nothing() {
    shipped_cycle_allocates_nothing::<NarxFmu>();
}

#[test]
fn the_counter_sees_an_allocation_and_a_logged_error() {
    assert_eq!(
        allocations_in(|| drop(std::hint::black_box(vec![1u8; 16]))),
        1
    );
    // An error path (message formatted for the host) does allocate: the
    // counter is not blind to the FMI layer.
    let lag = instantiate::<Lag>(Kind::CoSimulation);
    lag.initialize();
    assert!(allocations_in(|| assert_eq!(lag.do_step(0.0, -TS), Status::Error)) > 0);
}
