//! Saved FMU states (`fmi2GetFMUstate` & co.) and their byte format.
//!
//! A saved state is a clone of the instance's [`Core`]: the model, the FMI
//! state, the clock and the held inputs. Serialized it is an explicit,
//! versioned, little-endian record, never a memory dump:
//!
//! | field | bytes |
//! |---|---|
//! | magic `WBFMUST\0` | 8 |
//! | format version ([`FORMAT_VERSION`]) | u32 |
//! | model identifier (the packaged [`Identity`]) | u32 length + UTF-8 |
//! | GUID (the packaged [`Identity`]) | u32 length + UTF-8 |
//! | `Model::STATE_VERSION` | u32 |
//! | interface (0 = Model Exchange, 1 = Co-Simulation) | u8 |
//! | FMI state ([`State::code`]) | u8 |
//! | start time [s] | f64 |
//! | tick count | u64 |
//! | offset past the last tick [s] | f64 |
//! | Model Exchange time [s] | f64 |
//! | held inputs latched | u8 |
//! | held Real inputs | u32 count + f64 each |
//! | held Boolean inputs | u32 count + u8 each |
//! | model state (`Model::serialize`) | u64 length + bytes |
//!
//! Reading checks every field in order and refuses a state from another
//! model, packaging or version, a truncated record and trailing bytes.
//! The identity is the one of the instance's `resources/identity.json`: the
//! same binary packaged as two models gives states that do not mix.

use std::ffi::c_void;

use thiserror::Error;

use super::clock::{Clock, MAX_TICKS};
use super::identity::Identity;
use super::instance::{Core, HeldInputs};
use super::model::{Model, ModelError};
use super::state::{Interface, State};

pub const MAGIC: [u8; 8] = *b"WBFMUST\0";
/// Version of the record layout above (not of the model's own bytes).
pub const FORMAT_VERSION: u32 = 2;

/// A saved state, handed to the host as an opaque `fmi2FMUstate`.
#[derive(Clone)]
pub struct FmuState<M> {
    pub core: Core<M>,
    pub interface: Interface,
}

/// The FMU states an instance handed out and that are not freed yet.
///
/// The host's `fmi2FMUstate` is looked up here by address and never
/// dereferenced: a pointer from another instance or another FMU, a freed
/// state or any other pointer is refused with a message instead of being
/// read as a state (FMI 2.0 only passes an instance its own states; they
/// move between instances serialized). `fmi2FreeInstance` frees the
/// states the host left.
pub struct Saved<M> {
    live: Vec<Box<FmuState<M>>>,
}

impl<M> Default for Saved<M> {
    fn default() -> Self {
        Self { live: Vec::new() }
    }
}

impl<M> Saved<M> {
    /// Keep `state`; the returned address is its host handle.
    pub fn insert(&mut self, state: FmuState<M>) -> *mut c_void {
        let state = Box::new(state);
        let handle = std::ptr::from_ref::<FmuState<M>>(&*state).cast_mut().cast();
        self.live.push(state);
        handle
    }

    fn position(&self, handle: *mut c_void) -> Option<usize> {
        self.live
            .iter()
            .position(|s| std::ptr::eq(&**s, handle.cast::<FmuState<M>>()))
    }

    pub fn get(&self, handle: *mut c_void) -> Option<&FmuState<M>> {
        self.position(handle).map(|i| &*self.live[i])
    }

    pub fn get_mut(&mut self, handle: *mut c_void) -> Option<&mut FmuState<M>> {
        self.position(handle).map(|i| &mut *self.live[i])
    }

    /// Free the state behind `handle`; `false` if it is not one of ours.
    pub fn remove(&mut self, handle: *mut c_void) -> bool {
        self.position(handle)
            .map(|i| self.live.swap_remove(i))
            .is_some()
    }
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum StateError {
    #[error(
        "serialized FMU state is truncated: {field} needs {need} bytes at offset {at}, {left} left"
    )]
    Truncated {
        field: &'static str,
        need: usize,
        at: usize,
        left: usize,
    },
    #[error("not a serialized Wishbone FMU state (magic bytes {0:02x?})")]
    Magic(Vec<u8>),
    #[error("serialized FMU state has format version {found}, this FMU reads version {expected}")]
    FormatVersion { found: u32, expected: u32 },
    #[error("serialized FMU state belongs to model {found:?}, this FMU is {expected:?}")]
    OtherModel { found: String, expected: String },
    #[error(
        "serialized FMU state comes from a build with GUID {found}, this FMU has GUID {expected}"
    )]
    OtherGuid { found: String, expected: String },
    #[error(
        "serialized FMU state has model state version {found}, this FMU reads version {expected}"
    )]
    StateVersion { found: u32, expected: u32 },
    #[error("serialized FMU state was saved by a {saved} instance, this instance is {this}")]
    OtherInterface { saved: Interface, this: Interface },
    #[error("serialized FMU state has invalid {field} {value}")]
    Invalid { field: &'static str, value: String },
    #[error("serialized FMU state has {0} trailing bytes")]
    Trailing(usize),
    #[error("serialized FMU state: model state rejected: {0}")]
    Model(ModelError),
    #[error("buffer of {given} bytes for a serialized FMU state of {needed} bytes")]
    BufferSize { given: usize, needed: usize },
    #[error("FMUstate {0} is not a state of this instance (freed, or from another instance or FMU; states move between instances serialized)")]
    NotOurs(String),
}

/// Serialize a saved state of the FMU packaged as `identity`.
pub fn serialize<M: Model>(saved: &FmuState<M>, identity: &Identity) -> Vec<u8> {
    let c = &saved.core;
    let mut out = Vec::with_capacity(128);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_str(&mut out, &identity.model_identifier);
    put_str(&mut out, &identity.guid);
    out.extend_from_slice(&M::STATE_VERSION.to_le_bytes());
    out.push(match saved.interface {
        Interface::ModelExchange => 0,
        Interface::CoSimulation => 1,
    });
    out.push(c.state.code());
    out.extend_from_slice(&c.clock.start().to_le_bytes());
    out.extend_from_slice(&c.clock.ticks().to_le_bytes());
    out.extend_from_slice(&c.clock.offset().to_le_bytes());
    out.extend_from_slice(&c.time.to_le_bytes());
    out.push(u8::from(c.held.latched));
    put_len(&mut out, c.held.real.len());
    for v in &c.held.real {
        out.extend_from_slice(&v.to_le_bytes());
    }
    put_len(&mut out, c.held.boolean.len());
    out.extend(c.held.boolean.iter().map(|&b| u8::from(b)));
    let mut model = Vec::new();
    c.model.serialize(&mut model);
    out.extend_from_slice(&(model.len() as u64).to_le_bytes());
    out.extend_from_slice(&model);
    out
}

fn put_len(out: &mut Vec<u8>, n: usize) {
    out.extend_from_slice(&(n as u32).to_le_bytes());
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    put_len(out, s.len());
    out.extend_from_slice(s.as_bytes());
}

/// Reads fields in order, naming the field when bytes run out.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, field: &'static str, need: usize) -> Result<&'a [u8], StateError> {
        let left = self.bytes.len() - self.at;
        if need > left {
            return Err(StateError::Truncated {
                field,
                need,
                at: self.at,
                left,
            });
        }
        let s = &self.bytes[self.at..self.at + need];
        self.at += need;
        Ok(s)
    }

    fn array<const N: usize>(&mut self, field: &'static str) -> Result<[u8; N], StateError> {
        let mut a = [0; N];
        a.copy_from_slice(self.take(field, N)?);
        Ok(a)
    }

    fn u8(&mut self, field: &'static str) -> Result<u8, StateError> {
        Ok(self.array::<1>(field)?[0])
    }

    fn u32(&mut self, field: &'static str) -> Result<u32, StateError> {
        self.array(field).map(u32::from_le_bytes)
    }

    fn u64(&mut self, field: &'static str) -> Result<u64, StateError> {
        self.array(field).map(u64::from_le_bytes)
    }

    fn f64(&mut self, field: &'static str) -> Result<f64, StateError> {
        self.array(field).map(f64::from_le_bytes)
    }

    fn str(&mut self, field: &'static str) -> Result<String, StateError> {
        let n = self.u32(field)? as usize;
        Ok(String::from_utf8_lossy(self.take(field, n)?).into_owned())
    }

    fn count(&mut self, field: &'static str, expected: usize) -> Result<usize, StateError> {
        let n = self.u32(field)? as usize;
        if n != expected {
            return Err(StateError::Invalid {
                field,
                value: format!("count {n} (this model has {expected})"),
            });
        }
        Ok(n)
    }
}

fn flag(field: &'static str, b: u8) -> Result<bool, StateError> {
    match b {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(StateError::Invalid {
            field,
            value: b.to_string(),
        }),
    }
}

/// Read a serialized state for an instance of `interface`, packaged as
/// `identity`, whose current model is `template` (cloned, then overwritten
/// by the model's bytes).
pub fn deserialize<M: Model>(
    bytes: &[u8],
    template: &M,
    interface: Interface,
    identity: &Identity,
) -> Result<FmuState<M>, StateError> {
    let mut r = Reader { bytes, at: 0 };
    let magic = r.take("magic", MAGIC.len())?;
    if magic != MAGIC {
        return Err(StateError::Magic(magic.to_vec()));
    }
    let found = r.u32("format version")?;
    if found != FORMAT_VERSION {
        return Err(StateError::FormatVersion {
            found,
            expected: FORMAT_VERSION,
        });
    }
    let found = r.str("model identifier")?;
    if found != identity.model_identifier {
        return Err(StateError::OtherModel {
            found,
            expected: identity.model_identifier.clone(),
        });
    }
    let found = r.str("GUID")?;
    if found != identity.guid {
        return Err(StateError::OtherGuid {
            found,
            expected: identity.guid.clone(),
        });
    }
    let found = r.u32("model state version")?;
    if found != M::STATE_VERSION {
        return Err(StateError::StateVersion {
            found,
            expected: M::STATE_VERSION,
        });
    }
    let saved = match r.u8("interface")? {
        0 => Interface::ModelExchange,
        1 => Interface::CoSimulation,
        b => {
            return Err(StateError::Invalid {
                field: "interface",
                value: b.to_string(),
            })
        }
    };
    if saved != interface {
        return Err(StateError::OtherInterface {
            saved,
            this: interface,
        });
    }
    let code = r.u8("FMI state")?;
    let state = State::from_code(code)
        .filter(|s| s.belongs_to(interface))
        .ok_or(StateError::Invalid {
            field: "FMI state",
            value: code.to_string(),
        })?;
    let start = r.f64("start time")?;
    let ticks = r.u64("tick count")?;
    let offset = r.f64("offset")?;
    let time = r.f64("time")?;
    if !start.is_finite() || !time.is_finite() {
        return Err(StateError::Invalid {
            field: "time",
            value: format!("start {start}, time {time}"),
        });
    }
    if !(0.0..M::SAMPLE_TIME).contains(&offset) {
        return Err(StateError::Invalid {
            field: "offset",
            value: offset.to_string(),
        });
    }
    let clock = Clock::from_parts(M::SAMPLE_TIME, start, ticks, offset);
    if ticks > MAX_TICKS || clock.check_time(time).is_err() {
        return Err(StateError::Invalid {
            field: "time",
            value: format!("tick {ticks}, time {time} (more than 2^53 ticks)"),
        });
    }
    let latched = flag("held inputs latched", r.u8("held inputs latched")?)?;
    let template_held = HeldInputsShape::of::<M>();
    let n = r.count("held Real inputs", template_held.real)?;
    let mut real = Vec::with_capacity(n);
    for _ in 0..n {
        real.push(r.f64("held Real input")?);
    }
    let n = r.count("held Boolean inputs", template_held.boolean)?;
    let mut boolean = Vec::with_capacity(n);
    for _ in 0..n {
        boolean.push(flag("held Boolean input", r.u8("held Boolean input")?)?);
    }
    let n = r.u64("model state length")?;
    let n = usize::try_from(n).map_err(|_| StateError::Invalid {
        field: "model state length",
        value: n.to_string(),
    })?;
    let model_bytes = r.take("model state", n)?;
    let trailing = bytes.len() - r.at;
    if trailing != 0 {
        return Err(StateError::Trailing(trailing));
    }
    let mut model = template.clone();
    model.deserialize(model_bytes).map_err(StateError::Model)?;
    Ok(FmuState {
        core: Core {
            model,
            state,
            clock,
            time,
            held: HeldInputs {
                real,
                boolean,
                latched,
            },
        },
        interface,
    })
}

/// How many held inputs of each type a model has.
struct HeldInputsShape {
    real: usize,
    boolean: usize,
}

impl HeldInputsShape {
    fn of<M: Model>() -> Self {
        use super::model::VarType;
        use super::values::inputs;
        Self {
            real: inputs(M::VARIABLES, VarType::Real).count(),
            boolean: inputs(M::VARIABLES, VarType::Boolean).count(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(time: f64) -> FmuState<()> {
        FmuState {
            core: Core {
                model: (),
                state: State::Instantiated,
                clock: Clock::new(1e-3),
                time,
                held: HeldInputs {
                    real: Vec::new(),
                    boolean: Vec::new(),
                    latched: false,
                },
            },
            interface: Interface::CoSimulation,
        }
    }

    #[test]
    fn only_live_states_of_this_instance_are_found_and_freed() {
        let (mut mine, mut other) = (Saved::default(), Saved::default());
        let a = mine.insert(state(1.0));
        let b = other.insert(state(2.0));
        assert_eq!(mine.get(a).map(|s| s.core.time), Some(1.0));
        assert!(mine.get(b).is_none(), "another instance's state");
        let mut junk = 0u64;
        assert!(mine.get(std::ptr::from_mut(&mut junk).cast()).is_none());
        assert!(!mine.remove(b));
        assert!(mine.remove(a));
        assert!(mine.get(a).is_none() && !mine.remove(a), "freed");
    }
}
