//! The generic FMI 2.0 layer (Model Exchange and Co-Simulation) that every
//! Wishbone FMU stands on. A model implements [`model::Model`] and its
//! crate calls [`export_fmi2!`](crate::export_fmi2); nothing here knows
//! about suspensions.
//!
//! - [`ffi`]: C types of `fmi2TypesPlatform.h`/`fmi2FunctionTypes.h` and raw-pointer helpers.
//! - [`state`]: the state machine, one allowed-mask per function.
//! - [`log`]: the host logger and the log categories.
//! - [`uri`]: the resource location URI and the resource check.
//! - [`identity`]: the model identifier and GUID the packager wrote into `resources/`.
//! - [`clock`]: time as integer ticks of the sample time.
//! - [`values`]: value-reference dispatch and settability.
//! - [`instance`]: one instance and the stepping rules.
//! - [`fmustate`]: saved FMU states and their byte format.
//! - [`api`]: the 44 `fmi2*` functions, generic over the model.
//! - [`export`]: the macro that exports them from a cdylib.
//! - [`capabilities`]: the capability flags for `modelDescription.xml`.
//! - [`xml`]: `modelDescription.xml` from a model's variable table, and its checks.
//!
//! The packager writes the XML from [`model::Model`]'s consts,
//! [`capabilities::MODEL_EXCHANGE_ATTRIBUTES`],
//! [`capabilities::CO_SIMULATION_ATTRIBUTES`] and [`log::CATEGORIES`]; the
//! binary's behaviour and the XML therefore share one source. The
//! identity (modelIdentifier, GUID) is the packager's: written into both
//! the XML and `resources/identity.json`, which the binary reads.

pub mod api;
pub mod capabilities;
pub mod clock;
pub mod export;
pub mod ffi;
pub mod fmustate;
pub mod identity;
pub mod instance;
pub mod log;
pub mod model;
pub mod state;
pub mod uri;
pub mod values;
pub mod xml;
