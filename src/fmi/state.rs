//! The FMI 2.0 state machine of one instance (Model Exchange: FMI 2.0.4
//! section 3.2.3, Co-Simulation: section 4.2.4) as a bitmask of states and
//! one allowed-mask per entry point, checked in one line at the top of
//! every function.
//!
//! States of the standard that this FMU can never be in are left out:
//! `fmi2DoStep` is synchronous (no `StepInProgress`/`StepCanceled`), no
//! call answers `fmi2Discard` (no `StepFailed`) or `fmi2Fatal` (an error in
//! one instance never corrupts another, so `Error` suffices), and an
//! instance only exists between instantiate and free (`StartAndEnd`).

use std::fmt;

/// The state an instance is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    /// Model Exchange only.
    EventMode = 1 << 2,
    /// Model Exchange only.
    ContinuousTimeMode = 1 << 3,
    /// Co-Simulation only.
    StepComplete = 1 << 4,
    Terminated = 1 << 5,
    /// After any fmi2Error: only reading values, fmi2Terminate, fmi2Reset,
    /// fmi2SetFMUstate and fmi2FreeInstance remain (FMI 2.0.4 section
    /// 2.1.3).
    Error = 1 << 6,
}

impl State {
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::StepComplete,
        State::Terminated,
        State::Error,
    ];

    /// The byte stored for this state in a serialized FMU state.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<State> {
        State::ALL.into_iter().find(|s| s.code() == code)
    }

    /// Whether an instance of this interface type can be in this state.
    pub fn belongs_to(self, interface: Interface) -> bool {
        match self {
            State::EventMode | State::ContinuousTimeMode => interface == Interface::ModelExchange,
            State::StepComplete => interface == Interface::CoSimulation,
            _ => true,
        }
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// A set of states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mask(u8);

impl Mask {
    pub const fn of(states: &[State]) -> Mask {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i] as u8;
            i += 1;
        }
        Mask(bits)
    }

    pub fn contains(self, state: State) -> bool {
        self.0 & state as u8 != 0
    }
}

impl fmt::Display for Mask {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for s in State::ALL.into_iter().filter(|s| self.contains(*s)) {
            if !first {
                f.write_str(", ")?;
            }
            write!(f, "{s}")?;
            first = false;
        }
        if first {
            f.write_str("none")?;
        }
        Ok(())
    }
}

/// The interface an instance was created for (`fmi2Type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl fmt::Display for Interface {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Interface::ModelExchange => "Model Exchange",
            Interface::CoSimulation => "Co-Simulation",
        })
    }
}

/// One entry point: its C name, the states it may be called in, and the
/// interface it belongs to (`None` = both).
#[derive(Debug, Clone, Copy)]
pub struct Call {
    pub name: &'static str,
    pub allowed: Mask,
    pub only: Option<Interface>,
}

use Interface::{CoSimulation as CS, ModelExchange as ME};
use State::*;

const fn call(name: &'static str, allowed: &[State], only: Option<Interface>) -> Call {
    Call {
        name,
        allowed: Mask::of(allowed),
        only,
    }
}

const ANY: &[State] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    Terminated,
    Error,
];
/// Reading values: from initialization mode on, also after an error.
const READ: &[State] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    Terminated,
    Error,
];

pub const SET_DEBUG_LOGGING: Call = call("fmi2SetDebugLogging", ANY, None);
pub const FREE_INSTANCE: Call = call("fmi2FreeInstance", ANY, None);
pub const SETUP_EXPERIMENT: Call = call("fmi2SetupExperiment", &[Instantiated], None);
pub const ENTER_INITIALIZATION_MODE: Call =
    call("fmi2EnterInitializationMode", &[Instantiated], None);
pub const EXIT_INITIALIZATION_MODE: Call =
    call("fmi2ExitInitializationMode", &[InitializationMode], None);
/// Also after an error: OMSimulator, fmusim and most masters call
/// fmi2Terminate before fmi2FreeInstance whatever happened, and refusing it
/// turns one reported error into a second one the user has to puzzle over.
pub const TERMINATE: Call = call(
    "fmi2Terminate",
    &[EventMode, ContinuousTimeMode, StepComplete, Error],
    None,
);
pub const RESET: Call = call("fmi2Reset", ANY, None);

pub const GET_REAL: Call = call("fmi2GetReal", READ, None);
pub const GET_INTEGER: Call = call("fmi2GetInteger", READ, None);
pub const GET_BOOLEAN: Call = call("fmi2GetBoolean", READ, None);
pub const GET_STRING: Call = call("fmi2GetString", READ, None);
/// Reals (inputs) may also be set in continuous-time mode.
pub const SET_REAL: Call = call(
    "fmi2SetReal",
    &[
        Instantiated,
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        StepComplete,
    ],
    None,
);
const SET_DISCRETE: &[State] = &[Instantiated, InitializationMode, EventMode, StepComplete];
pub const SET_INTEGER: Call = call("fmi2SetInteger", SET_DISCRETE, None);
pub const SET_BOOLEAN: Call = call("fmi2SetBoolean", SET_DISCRETE, None);
pub const SET_STRING: Call = call("fmi2SetString", SET_DISCRETE, None);

pub const GET_FMU_STATE: Call = call("fmi2GetFMUstate", ANY, None);
pub const SET_FMU_STATE: Call = call("fmi2SetFMUstate", ANY, None);
pub const FREE_FMU_STATE: Call = call("fmi2FreeFMUstate", ANY, None);
pub const SERIALIZED_FMU_STATE_SIZE: Call = call("fmi2SerializedFMUstateSize", ANY, None);
pub const SERIALIZE_FMU_STATE: Call = call("fmi2SerializeFMUstate", ANY, None);
pub const DESERIALIZE_FMU_STATE: Call = call("fmi2DeSerializeFMUstate", ANY, None);
pub const GET_DIRECTIONAL_DERIVATIVE: Call = call("fmi2GetDirectionalDerivative", READ, None);

pub const ENTER_EVENT_MODE: Call = call(
    "fmi2EnterEventMode",
    &[EventMode, ContinuousTimeMode],
    Some(ME),
);
pub const NEW_DISCRETE_STATES: Call = call("fmi2NewDiscreteStates", &[EventMode], Some(ME));
pub const ENTER_CONTINUOUS_TIME_MODE: Call =
    call("fmi2EnterContinuousTimeMode", &[EventMode], Some(ME));
pub const COMPLETED_INTEGRATOR_STEP: Call = call(
    "fmi2CompletedIntegratorStep",
    &[ContinuousTimeMode],
    Some(ME),
);
pub const SET_TIME: Call = call("fmi2SetTime", &[EventMode, ContinuousTimeMode], Some(ME));
pub const SET_CONTINUOUS_STATES: Call =
    call("fmi2SetContinuousStates", &[ContinuousTimeMode], Some(ME));
const ME_READ: &[State] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
pub const GET_DERIVATIVES: Call = call("fmi2GetDerivatives", ME_READ, Some(ME));
pub const GET_EVENT_INDICATORS: Call = call("fmi2GetEventIndicators", ME_READ, Some(ME));
pub const GET_CONTINUOUS_STATES: Call = call("fmi2GetContinuousStates", ME_READ, Some(ME));
pub const GET_NOMINALS_OF_CONTINUOUS_STATES: Call = call(
    "fmi2GetNominalsOfContinuousStates",
    &[
        Instantiated,
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ],
    Some(ME),
);

pub const SET_REAL_INPUT_DERIVATIVES: Call = call(
    "fmi2SetRealInputDerivatives",
    &[Instantiated, InitializationMode, StepComplete],
    Some(CS),
);
pub const GET_REAL_OUTPUT_DERIVATIVES: Call = call(
    "fmi2GetRealOutputDerivatives",
    &[StepComplete, Terminated, Error],
    Some(CS),
);
pub const DO_STEP: Call = call("fmi2DoStep", &[StepComplete], Some(CS));
/// Only legal while an asynchronous step is pending, which never happens.
pub const CANCEL_STEP: Call = call("fmi2CancelStep", &[], Some(CS));
const STATUS: &[State] = &[StepComplete, Terminated];
pub const GET_STATUS: Call = call("fmi2GetStatus", STATUS, Some(CS));
pub const GET_REAL_STATUS: Call = call("fmi2GetRealStatus", STATUS, Some(CS));
pub const GET_INTEGER_STATUS: Call = call("fmi2GetIntegerStatus", STATUS, Some(CS));
pub const GET_BOOLEAN_STATUS: Call = call("fmi2GetBooleanStatus", STATUS, Some(CS));
pub const GET_STRING_STATUS: Call = call("fmi2GetStringStatus", STATUS, Some(CS));

/// Why a call is refused before it does anything.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    WrongInterface {
        call: &'static str,
        interface: Interface,
    },
    IllegalState {
        call: &'static str,
        state: State,
        allowed: Mask,
    },
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refusal::WrongInterface { call, interface } => write!(
                f,
                "{call}: not available, the instance was instantiated for {interface}"
            ),
            Refusal::IllegalState {
                call,
                state,
                allowed,
            } => write!(
                f,
                "{call}: illegal call in state {state} (allowed in: {allowed})"
            ),
        }
    }
}

impl Call {
    /// The one-line check at the top of every entry point.
    pub fn check(&self, state: State, interface: Interface) -> Result<(), Refusal> {
        if self.only.is_some_and(|only| only != interface) {
            Err(Refusal::WrongInterface {
                call: self.name,
                interface,
            })
        } else if !self.allowed.contains(state) {
            Err(Refusal::IllegalState {
                call: self.name,
                state,
                allowed: self.allowed,
            })
        } else {
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_codes_round_trip_and_are_distinct_bits() {
        for s in State::ALL {
            assert_eq!(State::from_code(s.code()), Some(s));
            assert_eq!(s.code().count_ones(), 1);
        }
        assert_eq!(State::from_code(0), None);
        assert_eq!(State::from_code(3), None);
    }

    #[test]
    fn do_step_is_refused_outside_step_complete_and_for_model_exchange() {
        assert!(DO_STEP.check(State::StepComplete, CS).is_ok());
        let e = DO_STEP.check(State::Instantiated, CS).unwrap_err();
        assert_eq!(
            e.to_string(),
            "fmi2DoStep: illegal call in state Instantiated (allowed in: StepComplete)"
        );
        assert!(matches!(
            DO_STEP.check(State::StepComplete, ME),
            Err(Refusal::WrongInterface { .. })
        ));
    }

    #[test]
    fn cancel_step_is_never_legal_because_do_step_is_synchronous() {
        for s in State::ALL {
            assert!(CANCEL_STEP.check(s, CS).is_err());
        }
    }
}
