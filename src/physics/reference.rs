//! The physics targets of a maneuver: hub loads in, every model output out,
//! at the 1 ms grid of the maneuver file.
//!
//! Row k of the result holds the outputs at `t_k` from the state at `t_k`
//! and the inputs of row k (the accelerations feel those inputs directly);
//! the state then advances over `[t_k, t_k+1)` with row k's inputs held.
//! The run starts at the static equilibrium for row 0's inputs, as the FMU.
//! A maneuver with the chassis motion (`data::read_maneuver`) moves the
//! chassis as the FMU's `f_ch`, `w_ch`, `dw_ch` inputs do; without it the
//! chassis is at rest.

use super::dynamics::{evaluate, Inputs, LoadFrame, SpringDamper, State};
use super::error::PhysicsError;
use super::frame::ChassisMotion;
use super::integrator;
use super::outputs::{Outputs, OUTPUT_NAMES};
use super::params::Suspension;
use super::statics;
use crate::data::{Table, MANEUVER_HEADER};

/// Header of a targets file: `time` then [`OUTPUT_NAMES`].
pub fn targets_header() -> Vec<&'static str> {
    std::iter::once("time").chain(OUTPUT_NAMES).collect()
}

/// Simulate the default suspension through a maneuver table.
pub fn simulate(maneuver: &Table) -> Result<Table, PhysicsError> {
    simulate_with(&Suspension::default_front_left(), maneuver, None, |_| {})
}

/// Simulate `susp` through `maneuver` (header [`MANEUVER_HEADER`]) on a
/// chassis moving as `chassis` says (`f_ch`, `w_ch`, `dw_ch` columns, the
/// maneuver's length; `None`: at rest), calling `progress(rows_done)` every
/// 1000 rows.
pub fn simulate_with(
    susp: &Suspension,
    maneuver: &Table,
    chassis: Option<&[Vec<f64>; 9]>,
    mut progress: impl FnMut(usize),
) -> Result<Table, PhysicsError> {
    let cols: Vec<&[f64]> = MANEUVER_HEADER
        .iter()
        .map(|name| {
            maneuver
                .column(name)
                .ok_or_else(|| PhysicsError::Maneuver(format!("no column `{name}`")))
        })
        .collect::<Result<_, _>>()?;
    let n = maneuver.len();
    if n == 0 {
        return Err(PhysicsError::Maneuver("no rows".into()));
    }
    if let Some(c) = chassis.filter(|c| c.iter().any(|col| col.len() != n)) {
        return Err(PhysicsError::Maneuver(format!(
            "{} chassis-motion rows for {n} maneuver rows",
            c[0].len()
        )));
    }
    let inputs = |k: usize| Inputs {
        chassis: chassis.map(|c| ChassisMotion::from_array(&std::array::from_fn(|i| c[i][k]))),
        force: [cols[1][k], cols[2][k], cols[3][k]].into(),
        moment: [cols[4][k], cols[5][k], cols[6][k]].into(),
        frame: LoadFrame::Carrier,
        s_rack: susp.rack_command(cols[7][k]),
    };
    let sd = SpringDamper::of(susp);
    let u0 = inputs(0);
    let mut x = State {
        phi: statics::equilibrium(susp, &sd, u0.s_rack, &u0)?,
        phi_dot: 0.0,
        s: u0.s_rack,
        s_dot: 0.0,
    };
    let mut out: Vec<Vec<f64>> = vec![Vec::with_capacity(n); 1 + OUTPUT_NAMES.len()];
    let at = |k: usize, e: PhysicsError| {
        PhysicsError::Maneuver(format!("row {} (time {} s): {e}", k + 1, cols[0][k]))
    };
    // Row k is what the Co-Simulation FMU reports at t_k: the state after
    // k steps, each with its row's inputs held, and the outputs evaluated with
    // the inputs that drove the last step (row 0: the start state and inputs).
    // A NARX trained on (maneuver row k -> targets row k + 1) then computes in
    // one fmi2DoStep exactly what the physics FMU does.
    let mut u = u0;
    for (k, &time) in cols[0].iter().enumerate() {
        if k > 0 {
            x = integrator::step(susp, &sd, &x, &u).map_err(|e| at(k, e))?;
        }
        let ev = evaluate(susp, &sd, &x, &u).map_err(|e| at(k, e))?;
        out[0].push(time);
        for (col, v) in out[1..].iter_mut().zip(Outputs::new(susp, &ev).values()) {
            col.push(v);
        }
        u = inputs(k);
        if (k + 1) % 1000 == 0 {
            progress(k + 1);
        }
    }
    Ok(Table {
        header: targets_header().into_iter().map(String::from).collect(),
        columns: out,
    })
}
