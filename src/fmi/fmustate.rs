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
//! | model identifier | u32 length + UTF-8 |
//! | GUID | u32 length + UTF-8 |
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
//! model, build or version, a truncated record and trailing bytes.

use thiserror::Error;

use super::clock::Clock;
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
    OtherModel {
        found: String,
        expected: &'static str,
    },
    #[error(
        "serialized FMU state comes from a build with GUID {found}, this FMU has GUID {expected}"
    )]
    OtherGuid {
        found: String,
        expected: &'static str,
    },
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
}

/// Serialize a saved state.
pub fn serialize<M: Model>(saved: &FmuState<M>) -> Vec<u8> {
    let c = &saved.core;
    let mut out = Vec::with_capacity(128);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_str(&mut out, M::MODEL_IDENTIFIER);
    put_str(&mut out, M::GUID);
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

/// Read a serialized state for an instance of `interface` whose current
/// model is `template` (cloned, then overwritten by the model's bytes).
pub fn deserialize<M: Model>(
    bytes: &[u8],
    template: &M,
    interface: Interface,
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
    if found != M::MODEL_IDENTIFIER {
        return Err(StateError::OtherModel {
            found,
            expected: M::MODEL_IDENTIFIER,
        });
    }
    let found = r.str("GUID")?;
    if found != M::GUID {
        return Err(StateError::OtherGuid {
            found,
            expected: M::GUID,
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
            clock: Clock::from_parts(M::SAMPLE_TIME, start, ticks, offset),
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
