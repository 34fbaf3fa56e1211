//! One FMU instance: the model, its FMI state, its clock and its logger,
//! and the time-stepping rules that are the same for every model
//! (Co-Simulation steps, Model Exchange sample events).

use std::fmt;

use super::clock::{Clock, ClockError};
use super::ffi::{Fmi2EventInfo, Status, FMI2_FALSE, FMI2_TRUE};
use super::fmustate::{Saved, StateError};
use super::identity::{Identity, IdentityError};
use super::log::{Logger, UnknownCategory};
use super::model::{Kind, Model, ModelError, VarType};
use super::state::{Interface, State};
use super::uri::{ResourceError, UriError};
use super::values::{self, ValueError};

/// Why a call failed; logged as "fmi2Xxx: <fault>" and answered fmi2Error.
#[derive(Debug, Clone, PartialEq)]
pub struct Fault(pub String);

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

macro_rules! fault_from {
    ($($t:ty),*) => {$(
        impl From<$t> for Fault {
            fn from(e: $t) -> Self {
                Fault(e.to_string())
            }
        }
    )*};
}
fault_from!(
    ModelError,
    ClockError,
    ValueError,
    StateError,
    UriError,
    ResourceError,
    IdentityError
);

impl From<UnknownCategory> for Fault {
    fn from(e: UnknownCategory) -> Self {
        Fault(format!(
            "unknown log category {:?} (this FMU logs logEvents, logStatusWarning, logStatusDiscard, logStatusError, logStatusFatal, logAll)",
            e.0
        ))
    }
}

/// The inputs of a sampled model as they were at the last sample instant.
///
/// A sampled system reads its inputs at t_k and shows the result at
/// t_(k+1). In Co-Simulation that is what `fmi2DoStep(t_k, Ts)` does with
/// the inputs set before it. In Model Exchange the host sets u(t_(k+1))
/// before the event at t_(k+1), so the layer samples the inputs when the
/// host leaves the event mode of t_k (`fmi2EnterContinuousTimeMode`) and
/// steps with those at t_(k+1), whatever the order of `fmi2SetTime` and
/// `fmi2SetReal` in between: Model Exchange and Co-Simulation then give
/// identical outputs at every tick.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldInputs {
    pub real: Vec<f64>,
    pub boolean: Vec<bool>,
    /// Whether `real`/`boolean` hold the inputs of the current tick.
    pub latched: bool,
}

impl HeldInputs {
    fn new<M: Model>() -> Self {
        Self {
            real: vec![0.0; values::inputs(M::VARIABLES, VarType::Real).count()],
            boolean: vec![false; values::inputs(M::VARIABLES, VarType::Boolean).count()],
            latched: false,
        }
    }
}

/// Everything an FMU state saves and restores.
#[derive(Clone)]
pub struct Core<M> {
    pub model: M,
    pub state: State,
    pub clock: Clock,
    /// [s] Model Exchange time set by `fmi2SetTime`.
    pub time: f64,
    pub held: HeldInputs,
}

pub struct Instance<M: Model> {
    pub core: Core<M>,
    pub interface: Interface,
    pub log: Logger,
    /// FMU states handed to the host, freed with the instance.
    pub states: Saved<M>,
    /// Who this FMU is (from `resources/identity.json`), written into and
    /// checked against its serialized FMU states.
    pub identity: Identity,
}

impl<M: Model> Instance<M> {
    pub fn new(model: M, interface: Interface, log: Logger, identity: Identity) -> Self {
        Self {
            core: Core {
                model,
                state: State::Instantiated,
                clock: Clock::new(M::SAMPLE_TIME),
                time: 0.0,
                held: HeldInputs::new::<M>(),
            },
            interface,
            log,
            states: Saved::default(),
            identity,
        }
    }

    /// `fmi2Reset`: start values, time 0, state Instantiated; loaded
    /// resources and logging settings stay.
    pub fn reset(&mut self) {
        self.core.model.reset();
        self.core.state = State::Instantiated;
        self.core.clock = Clock::new(M::SAMPLE_TIME);
        self.core.time = 0.0;
        self.core.held = HeldInputs::new::<M>();
    }

    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), Fault> {
        self.core.clock.set_start(start_time)?;
        self.core.time = start_time;
        Ok(())
    }

    pub fn enter_initialization(&mut self) {
        self.core.state = State::InitializationMode;
    }

    /// `fmi2ExitInitializationMode`: the model computes its initial outputs
    /// and states from parameters and inputs.
    pub fn exit_initialization(&mut self) -> Result<(), Fault> {
        self.core.model.initialize()?;
        self.core.held.latched = false;
        self.core.state = match self.interface {
            Interface::ModelExchange => State::EventMode,
            Interface::CoSimulation => State::StepComplete,
        };
        Ok(())
    }

    /// `fmi2DoStep` from the instance's own time `t` by any `h > 0`. A
    /// sampled model fires a sample at each tick the step reaches and holds
    /// its outputs between ticks; a continuous model integrates exactly to
    /// `t + h`, in whole sample steps on the tick grid and shorter substeps
    /// to and from a point between ticks. Whole multiples of the sample time
    /// are whole sample steps, bit for bit as ever; a step below round-off
    /// changes nothing.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, Fault> {
        let advance = self.core.clock.plan(t, h)?;
        for _ in 0..advance.ticks {
            self.step_once()?;
        }
        let done = self.core.clock.offset();
        if M::KIND != Kind::Sampled && advance.offset > done {
            self.substep(advance.offset - done)?;
        }
        self.core.clock.set_offset(advance.offset);
        Ok(Status::Ok)
    }

    /// Up to the next sample tick: a sampled model's whole sample, a
    /// continuous model's remainder of the tick from where the last
    /// communication step ended.
    fn step_once(&mut self) -> Result<(), Fault> {
        let t = self.core.clock.time();
        let dt = match M::KIND {
            Kind::Sampled => M::SAMPLE_TIME,
            Kind::Continuous { .. } => M::SAMPLE_TIME - self.core.clock.offset(),
        };
        self.substep(dt)?;
        self.core.clock.advance();
        self.report_advisory(t);
        Ok(())
    }

    /// Advance the model by `dt` from the instance's time (the clock is
    /// the caller's to move).
    fn substep(&mut self, dt: f64) -> Result<(), Fault> {
        let clock = self.core.clock;
        self.core.model.step(dt).map_err(|e| {
            Fault(format!(
                "model step from t = {} s (tick {}) by {dt} s failed: {e}",
                clock.time(),
                clock.ticks()
            ))
        })
    }

    /// Log the model's pending advisory (formatted only if its category is
    /// on), stamped with `t`, the start of the sample whose inputs raised
    /// it. An advisory never changes the status: fmusim and OMSimulator
    /// abort on any non-OK status, and nothing here needs the importer to
    /// act.
    fn report_advisory(&mut self, t: f64) {
        if let Some(w) = self.core.model.take_warning() {
            self.log.warning(format_args!("t = {t} s: {w}"));
        }
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Result<(), Fault> {
        self.core.clock.check_time(t)?;
        self.core.time = t;
        Ok(())
    }

    /// `fmi2EnterContinuousTimeMode`. After a sample instant's event, a
    /// sampled model keeps the inputs the next sample step will use (an
    /// event between sample instants does not change them).
    pub fn enter_continuous_time(&mut self) -> Result<(), Fault> {
        if M::KIND == Kind::Sampled && !self.core.held.latched {
            self.latch_inputs()?;
        }
        self.core.state = State::ContinuousTimeMode;
        Ok(())
    }

    fn latch_inputs(&mut self) -> Result<(), ModelError> {
        let core = &mut self.core;
        for (held, vr) in core
            .held
            .real
            .iter_mut()
            .zip(values::inputs(M::VARIABLES, VarType::Real))
        {
            *held = core.model.get_real(vr)?;
        }
        for (held, vr) in core
            .held
            .boolean
            .iter_mut()
            .zip(values::inputs(M::VARIABLES, VarType::Boolean))
        {
            *held = core.model.get_boolean(vr)?;
        }
        core.held.latched = true;
        Ok(())
    }

    /// Exchange the model's inputs with the held ones (twice = no change).
    fn swap_inputs(&mut self) -> Result<(), ModelError> {
        let core = &mut self.core;
        for (held, vr) in core
            .held
            .real
            .iter_mut()
            .zip(values::inputs(M::VARIABLES, VarType::Real))
        {
            let now = core.model.get_real(vr)?;
            core.model.set_real(vr, *held)?;
            *held = now;
        }
        for (held, vr) in core
            .held
            .boolean
            .iter_mut()
            .zip(values::inputs(M::VARIABLES, VarType::Boolean))
        {
            let now = core.model.get_boolean(vr)?;
            core.model.set_boolean(vr, *held)?;
            *held = now;
        }
        Ok(())
    }

    /// `fmi2NewDiscreteStates`. A sampled model steps once per sample
    /// instant that time has reached (with the inputs held from the previous
    /// instant) and announces the next instant; a continuous model has no
    /// discrete states and no time events.
    pub fn new_discrete_states(&mut self, info: &mut Fmi2EventInfo) -> Result<Status, Fault> {
        info.new_discrete_states_needed = FMI2_FALSE;
        info.terminate_simulation = FMI2_FALSE;
        info.nominals_of_continuous_states_changed = FMI2_FALSE;
        info.values_of_continuous_states_changed = FMI2_FALSE;
        info.next_event_time_defined = FMI2_FALSE;
        info.next_event_time = 0.0;
        if M::KIND != Kind::Sampled {
            return Ok(Status::Ok);
        }
        let due = |s: &Self| s.core.clock.reached(s.core.time, s.core.clock.ticks() + 1);
        if due(self) {
            if !self.core.held.latched {
                self.latch_inputs()?;
            }
            self.swap_inputs()?;
            while due(self) {
                if let Err(e) = self.step_once() {
                    // Inputs back as the host set them, then report.
                    self.swap_inputs()?;
                    return Err(e);
                }
                let (t, k) = (self.core.clock.time(), self.core.clock.ticks());
                self.log
                    .event(format_args!("time event: sample tick {k} at t = {t} s"));
            }
            self.swap_inputs()?;
            self.core.held.latched = false;
        }
        info.next_event_time_defined = FMI2_TRUE;
        info.next_event_time = self.core.clock.time_of(self.core.clock.ticks() + 1);
        Ok(Status::Ok)
    }
}
