//! Value-reference dispatch over a model's variable table: which variable
//! a value reference names, and whether the host may set it in the current
//! state (FMI 2.0.4 section 2.2.7, "initial" and the state tables).

use thiserror::Error;

use super::model::{Causality, Initial, VarType, Variability, Variable, NO_ROW, REAL_INDEX_LEN};
use super::state::State;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum ValueError {
    #[error("value reference {vr} is not a {ty:?} variable of this model")]
    Unknown { vr: u32, ty: VarType },
    #[error("{name} (value reference {vr}) cannot be set in state {state}: {why}")]
    NotSettable {
        name: &'static str,
        vr: u32,
        state: State,
        why: &'static str,
    },
    #[error("{name} (value reference {vr}) = {value} refused: not a finite number")]
    NotFinite {
        name: &'static str,
        vr: u32,
        value: f64,
    },
}

/// The variable of type `ty` with value reference `vr`.
///
/// Our tables list the Reals in value-reference order from 0, so entry
/// `vr` is tried first (one comparison on the 1 ms path); the scan finds
/// every other variable.
#[inline]
pub fn find(
    table: &'static [Variable],
    ty: VarType,
    vr: u32,
) -> Result<&'static Variable, ValueError> {
    let is = |v: &&Variable| v.vr == vr && v.ty == ty;
    table
        .get(vr as usize)
        .filter(is)
        .or_else(|| table.iter().find(is))
        .ok_or(ValueError::Unknown { vr, ty })
}

/// Whether `v` may be set in `state`.
pub fn check_settable(v: &Variable, state: State) -> Result<(), ValueError> {
    use Causality::*;
    let exact = v.initial == Some(Initial::Exact) || v.causality == Parameter;
    let has_start = exact || v.initial == Some(Initial::Approx);
    let (ok, why) = match state {
        _ if v.variability == Variability::Constant => (false, "it is a constant"),
        State::Instantiated => (
            v.causality == Input || has_start,
            "only inputs and variables with a start value (initial exact or approx)",
        ),
        State::InitializationMode => (
            v.causality == Input || exact,
            "only inputs and variables with initial = exact",
        ),
        State::EventMode | State::StepComplete => (
            v.causality == Input
                || (v.causality == Parameter && v.variability == Variability::Tunable),
            "only inputs and tunable parameters",
        ),
        State::ContinuousTimeMode => (
            v.causality == Input && v.variability == Variability::Continuous,
            "only continuous inputs",
        ),
        State::Terminated | State::Error => (false, "no variable can be set"),
    };
    if ok {
        Ok(())
    } else {
        Err(ValueError::NotSettable {
            name: v.name,
            vr: v.vr,
            state,
            why,
        })
    }
}

/// Check one Real before anything is applied: known, settable, finite.
/// `index` is the table's [`crate::fmi::model::Model::REAL_INDEX`].
pub fn check_real(
    table: &'static [Variable],
    index: &[u16; REAL_INDEX_LEN],
    state: State,
    vr: u32,
    value: f64,
) -> Result<(), ValueError> {
    let row = index.get(vr as usize).copied().unwrap_or(NO_ROW);
    let v = match table.get(row as usize) {
        Some(v) => v,
        None => find(table, VarType::Real, vr)?,
    };
    check_settable(v, state)?;
    if !value.is_finite() {
        return Err(ValueError::NotFinite {
            name: v.name,
            vr,
            value,
        });
    }
    Ok(())
}

/// The value references of the model's inputs of type `ty`, in table order.
pub fn inputs(table: &'static [Variable], ty: VarType) -> impl Iterator<Item = u32> {
    table
        .iter()
        .filter(move |v| v.ty == ty && v.causality == Causality::Input)
        .map(|v| v.vr)
}
