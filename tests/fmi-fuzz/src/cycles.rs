//! The leak loop for valgrind: many instantiate/free cycles, each with a
//! few steps and an FMU state saved, serialized, freed, restored and set,
//! alternating Co-Simulation and Model Exchange. Every call must succeed;
//! memcheck then reports whether anything leaked.

use crate::abi;
use crate::fmu::Fmu;
use crate::run::{Instance, TS};

/// Steps per cycle.
const STEPS: u64 = 5;

/// `count` cycles on `fmu`; the number of FMI calls made.
pub fn run(fmu: &Fmu, count: u64) -> Result<u64, String> {
    let mut calls = 0;
    for i in 0..count {
        calls += if i % 2 == 0 {
            co_simulation(fmu)?
        } else {
            model_exchange(fmu)?
        };
    }
    Ok(calls)
}

fn co_simulation(fmu: &Fmu) -> Result<u64, String> {
    let inst = Instance::new(fmu, "cycle", abi::CO_SIMULATION)?;
    inst.initialize()?;
    inst.run_cs(0, STEPS)?;
    inst.state_round_trip()?;
    // SAFETY: a live instance.
    inst.ok("fmi2Terminate", unsafe { (fmu.api.terminate)(inst.c) })?;
    Ok(inst.calls())
}

fn model_exchange(fmu: &Fmu) -> Result<u64, String> {
    let inst = Instance::new(fmu, "cycle", abi::MODEL_EXCHANGE)?;
    let api = fmu.api;
    let (c, nx) = (inst.c, fmu.nx);
    let mut info = abi::EventInfo::default();
    let mut x = vec![0.0; nx];
    let mut dx = vec![0.0; nx];
    let (mut enter, mut stop) = (0, 0);
    inst.initialize()?;
    // SAFETY: a live instance, out-structs and arrays of nx values.
    unsafe {
        inst.ok(
            "fmi2NewDiscreteStates",
            (api.new_discrete_states)(c, &mut info),
        )?;
        inst.ok(
            "fmi2EnterContinuousTimeMode",
            (api.enter_continuous_time_mode)(c),
        )?;
        for k in 1..=STEPS {
            inst.ok("fmi2SetTime", (api.set_time)(c, k as f64 * TS))?;
            inst.set_inputs(k)?;
            inst.ok(
                "fmi2GetContinuousStates",
                (api.get_continuous_states)(c, x.as_mut_ptr(), nx),
            )?;
            inst.ok(
                "fmi2SetContinuousStates",
                (api.set_continuous_states)(c, x.as_ptr(), nx),
            )?;
            inst.ok(
                "fmi2GetDerivatives",
                (api.get_derivatives)(c, dx.as_mut_ptr(), nx),
            )?;
            inst.ok(
                "fmi2CompletedIntegratorStep",
                (api.completed_integrator_step)(c, 1, &mut enter, &mut stop),
            )?;
            inst.ok("fmi2EnterEventMode", (api.enter_event_mode)(c))?;
            inst.ok(
                "fmi2NewDiscreteStates",
                (api.new_discrete_states)(c, &mut info),
            )?;
            inst.ok(
                "fmi2EnterContinuousTimeMode",
                (api.enter_continuous_time_mode)(c),
            )?;
            inst.outputs()?;
        }
        inst.state_round_trip()?;
        inst.ok("fmi2Terminate", (api.terminate)(c))?;
    }
    Ok(inst.calls())
}
