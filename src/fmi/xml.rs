//! `modelDescription.xml` (FMI 2.0) written from a model's variable table,
//! and the checks that refuse a table the standard or an importer would
//! reject.
//!
//! The XML is never written by hand: [`write`] derives every element from
//! the [`Model`] consts, the packager's [`Identity`] and the layer's
//! capability flags, with no date and no environment in it, so the same
//! table and identity give the same bytes (the packager checks the files in
//! `modelDescription/` against it).
//!
//! Dependencies: a variable's [`Variable::dependencies`] names what it
//! depends on directly, parameters included. The writer turns that list into
//! the knowns of each context of FMI 2.0 section 2.2.8: in `<Outputs>` and
//! `<Derivatives>` the knowns are inputs, continuous-time states and the
//! independent variable (parameters are constant there and dropped); in
//! `<InitialUnknowns>` they are inputs and variables with `initial="exact"`
//! (parameters and exact states included). A dependency on an intermediate
//! variable (a local, another output) is replaced by that variable's own
//! dependencies.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use super::identity::Identity;
use super::model::{Causality, Initial, Kind, Model, Unit, VarType, Variability, Variable};
use super::{capabilities, log};

/// `stopTime` of `<DefaultExperiment>` [s]: long enough for a step steer
/// or a double lane change at 1 ms, short enough for a quick look.
pub const DEFAULT_STOP_TIME: f64 = 10.0;

/// The parts of a [`Model`] the XML is made of. A plain value, so tests can
/// describe a model without implementing its equations. The identity
/// (model identifier and GUID) is not part of it: the packager chooses the
/// identifier and derives the GUID from the archive's content.
#[derive(Debug, Clone, Copy)]
pub struct Table {
    /// The model's default identifier ([`Model::MODEL_IDENTIFIER`]), which
    /// names it in the checks' messages and the README.
    pub identifier: &'static str,
    pub description: &'static str,
    /// [s] internal step, `DefaultExperiment stepSize`
    pub sample_time: f64,
    pub kind: Kind,
    pub variables: &'static [Variable],
    pub units: &'static [Unit],
}

impl Table {
    pub const fn of<M: Model>() -> Table {
        Table {
            identifier: M::MODEL_IDENTIFIER,
            description: M::DESCRIPTION,
            sample_time: M::SAMPLE_TIME,
            kind: M::KIND,
            variables: M::VARIABLES,
            units: M::UNITS,
        }
    }
}

/// Every reason `M`'s table would give a wrong or rejected
/// `modelDescription.xml`, each naming the variable.
pub fn check_model<M: Model>() -> Result<(), Vec<String>> {
    check(&Table::of::<M>())
}

// ---------------------------------------------------------------------------
// Writer
// ---------------------------------------------------------------------------

/// The XML of `table` packaged as `identity` (its `modelName`,
/// `modelIdentifier` and `guid`), with the capability flags of the generic
/// layer ([`capabilities`]) and its log categories ([`log::CATEGORIES`]).
pub fn write(table: &Table, identity: &Identity) -> String {
    let mut x = String::with_capacity(8192);
    let id = esc(&identity.model_identifier);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<fmiModelDescription\n  fmiVersion=\"2.0\"\n");
    let _ = writeln!(x, "  modelName=\"{id}\"");
    let _ = writeln!(x, "  guid=\"{}\"", esc(&identity.guid));
    let _ = writeln!(x, "  description=\"{}\"", esc(table.description));
    let _ = writeln!(
        x,
        "  generationTool=\"Wishbone {}\"",
        env!("CARGO_PKG_VERSION")
    );
    x.push_str("  variableNamingConvention=\"flat\"\n  numberOfEventIndicators=\"0\">\n");
    for (element, attributes) in [
        (
            "ModelExchange",
            &capabilities::MODEL_EXCHANGE_ATTRIBUTES[..],
        ),
        ("CoSimulation", &capabilities::CO_SIMULATION_ATTRIBUTES[..]),
    ] {
        let _ = write!(x, "  <{element}\n    modelIdentifier=\"{id}\"");
        for (name, value) in attributes {
            let _ = write!(x, "\n    {name}=\"{value}\"");
        }
        x.push_str("/>\n");
    }

    if !table.units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in table.units {
            let _ = writeln!(x, "    <Unit name=\"{}\">", esc(u.name));
            x.push_str("      <BaseUnit");
            for (attr, exp) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
                if exp != 0 {
                    let _ = write!(x, " {attr}=\"{exp}\"");
                }
            }
            x.push_str("/>\n    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for c in log::CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{}\" description=\"{}\"/>",
            esc(c.name),
            esc(c.description)
        );
    }
    x.push_str("  </LogCategories>\n");
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"0\" stopTime=\"{}\" stepSize=\"{}\"/>",
        real(DEFAULT_STOP_TIME),
        real(table.sample_time)
    );

    x.push_str("  <ModelVariables>\n");
    for (i, v) in table.variables.iter().enumerate() {
        write_variable(&mut x, table, i, v);
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<usize> = (0..table.variables.len())
        .filter(|&i| table.variables[i].causality == Causality::Output)
        .collect();
    write_unknowns(&mut x, table, "Outputs", &outputs, Context::Run);
    write_unknowns(
        &mut x,
        table,
        "Derivatives",
        &derivatives(table),
        Context::Run,
    );
    write_unknowns(
        &mut x,
        table,
        "InitialUnknowns",
        &initial_unknowns(table),
        Context::Init,
    );
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

fn write_variable(x: &mut String, table: &Table, i: usize, v: &Variable) {
    let _ = writeln!(x, "    <!-- {} -->", i + 1);
    let _ = write!(
        x,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"",
        esc(v.name),
        v.vr,
        causality_str(v.causality),
        variability_str(v.variability)
    );
    if !matches!(v.causality, Causality::Input | Causality::Independent) {
        if let Some(initial) = effective_initial(v) {
            let _ = write!(x, " initial=\"{}\"", initial_str(initial));
        }
    }
    let _ = writeln!(x, " description=\"{}\">", esc(v.description));
    match v.ty {
        VarType::Real => {
            x.push_str("      <Real");
            if let Some(unit) = v.unit {
                let _ = write!(x, " unit=\"{}\"", esc(unit));
            }
            if let Some(state) = v.derivative_of.and_then(|s| index_of(table, s)) {
                let _ = write!(x, " derivative=\"{}\"", state + 1);
            }
            if let Some(start) = v.start {
                let _ = write!(x, " start=\"{}\"", real(start));
            }
        }
        VarType::Integer => {
            x.push_str("      <Integer");
            if let Some(start) = v.start {
                let _ = write!(x, " start=\"{}\"", start as i64);
            }
        }
        VarType::Boolean => {
            x.push_str("      <Boolean");
            if let Some(start) = v.start {
                let _ = write!(x, " start=\"{}\"", start != 0.0);
            }
        }
    }
    x.push_str("/>\n    </ScalarVariable>\n");
}

fn write_unknowns(x: &mut String, table: &Table, element: &str, list: &[usize], ctx: Context) {
    if list.is_empty() {
        return;
    }
    let _ = writeln!(x, "    <{element}>");
    for &i in list {
        let _ = write!(x, "      <Unknown index=\"{}\"", i + 1);
        // An unresolvable list (refused by `check`) is left out, which the
        // standard reads as "depends on every known": conservative, never wrong.
        if let Ok(deps) = resolve(table, i, ctx) {
            let indices: Vec<String> = deps.iter().map(|d| (d + 1).to_string()).collect();
            let _ = write!(x, " dependencies=\"{}\"", indices.join(" "));
            if !deps.is_empty() {
                // Nothing is known about linearity: every known enters as f(v).
                let kinds = vec!["dependent"; deps.len()];
                let _ = write!(x, " dependenciesKind=\"{}\"", kinds.join(" "));
            }
        }
        x.push_str("/>\n");
    }
    let _ = writeln!(x, "    </{element}>");
}

/// XML attribute text: the five predefined entities, and character
/// references for whitespace that attribute normalisation would eat.
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// Shortest text that reads back as the same `f64` (`xs:double` syntax):
/// plain decimals in the everyday range, exponent form outside it.
pub fn real(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

pub fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

// ---------------------------------------------------------------------------
// Model structure
// ---------------------------------------------------------------------------

/// `initial` as the standard reads the variable: the table's value, or the
/// default of FMI 2.0 Table 2.2.7 for its causality and variability
/// (`None` for inputs and the independent variable, which have none).
fn effective_initial(v: &Variable) -> Option<Initial> {
    if v.initial.is_some() {
        return v.initial;
    }
    use Causality as C;
    use Variability as V;
    match (v.causality, v.variability) {
        (C::Input | C::Independent, _) => None,
        (_, V::Constant) | (C::Parameter, _) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

fn index_of(table: &Table, name: &str) -> Option<usize> {
    table.variables.iter().position(|v| v.name == name)
}

/// Indices of the state derivatives in table order, which is the order of
/// the Model Exchange state vector.
fn derivatives(table: &Table) -> Vec<usize> {
    (0..table.variables.len())
        .filter(|&i| table.variables[i].derivative_of.is_some())
        .collect()
}

fn is_state(table: &Table, i: usize) -> bool {
    let name = table.variables[i].name;
    table
        .variables
        .iter()
        .any(|v| v.derivative_of == Some(name))
}

/// FMI 2.0 section 2.2.8: outputs with initial approx/calculated, calculated
/// parameters, and continuous-time states and their derivatives with initial
/// approx/calculated; index order, no duplicates.
fn initial_unknowns(table: &Table) -> Vec<usize> {
    let mut set = BTreeSet::new();
    for (i, v) in table.variables.iter().enumerate() {
        let not_exact = matches!(
            effective_initial(v),
            Some(Initial::Approx | Initial::Calculated)
        );
        if v.causality == Causality::CalculatedParameter
            || (v.causality == Causality::Output && not_exact)
        {
            set.insert(i);
        }
    }
    for d in derivatives(table) {
        let state = table.variables[d]
            .derivative_of
            .and_then(|s| index_of(table, s));
        for i in std::iter::once(d).chain(state) {
            if matches!(
                effective_initial(&table.variables[i]),
                Some(Initial::Approx | Initial::Calculated)
            ) {
                set.insert(i);
            }
        }
    }
    set.into_iter().collect()
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Context {
    /// Continuous-time and event mode (ME), communication points (CS).
    Run,
    /// Initialization mode.
    Init,
}

enum Role {
    Known,
    /// Constant in this context: not a dependency in the standard's sense.
    Dropped,
    /// An unknown itself: replaced by its own dependencies.
    Expanded,
}

fn role(table: &Table, i: usize, ctx: Context) -> Role {
    let v = &table.variables[i];
    if matches!(v.causality, Causality::Input | Causality::Independent) {
        return Role::Known;
    }
    if v.variability == Variability::Constant {
        return Role::Dropped;
    }
    match ctx {
        Context::Run if is_state(table, i) => Role::Known,
        Context::Run
            if matches!(
                v.causality,
                Causality::Parameter | Causality::CalculatedParameter
            ) =>
        {
            Role::Dropped
        }
        Context::Init if effective_initial(v) == Some(Initial::Exact) => Role::Known,
        _ => Role::Expanded,
    }
}

/// The knowns (0-based indices, ascending) variable `i` depends on in `ctx`.
fn resolve(table: &Table, i: usize, ctx: Context) -> Result<BTreeSet<usize>, String> {
    let root = &table.variables[i];
    if ctx == Context::Run && is_state(table, i) {
        // A state is itself a known: as an output it depends on nothing else.
        return Ok(BTreeSet::new());
    }
    let mut pending: Vec<(&str, &str)> = match root.dependencies {
        Some(deps) => deps.iter().map(|d| (root.name, *d)).collect(),
        None => return Err(format!("`{}` has no dependency list", root.name)),
    };
    let mut seen = BTreeSet::from([i]);
    let mut knowns = BTreeSet::new();
    while let Some((by, name)) = pending.pop() {
        let Some(d) = index_of(table, name) else {
            return Err(format!(
                "`{by}` depends on `{name}`, which is not a variable of the model"
            ));
        };
        if d == i && by == root.name {
            return Err(format!("`{name}` depends on itself"));
        }
        if !seen.insert(d) {
            continue;
        }
        match role(table, d, ctx) {
            Role::Known => {
                knowns.insert(d);
            }
            Role::Dropped => {}
            Role::Expanded => match table.variables[d].dependencies {
                Some(deps) => pending.extend(deps.iter().map(|dd| (name, *dd))),
                None => {
                    return Err(format!(
                        "`{by}` depends on `{name}`, which has no dependency list \
                         (give it one; `Some(&[])` for an internal state)"
                    ))
                }
            },
        }
    }
    Ok(knowns)
}

// ---------------------------------------------------------------------------
// Checks
// ---------------------------------------------------------------------------

/// Every reason `table` would give a wrong or rejected XML, each naming the
/// variable (or the unit) at fault.
pub fn check(table: &Table) -> Result<(), Vec<String>> {
    let mut errors = Vec::new();
    let mut err = |m: String| errors.push(format!("{}: {m}", table.identifier));

    if !super::identity::is_c_identifier(table.identifier) {
        err(format!(
            "model identifier `{}` is not a C identifier",
            table.identifier
        ));
    }
    if table.description.trim().is_empty() {
        err("empty model description".into());
    }
    if !(table.sample_time.is_finite() && table.sample_time > 0.0) {
        err(format!(
            "sample time {} s is not positive",
            table.sample_time
        ));
    }
    for (k, u) in table.units.iter().enumerate() {
        if u.name.is_empty() {
            err(format!("unit {} has an empty name", k + 1));
        }
        if table.units[..k].iter().any(|p| p.name == u.name) {
            err(format!("unit `{}` is defined twice", u.name));
        }
    }

    for (i, v) in table.variables.iter().enumerate() {
        for m in check_variable(table, i) {
            err(format!("variable `{}` (vr {}): {m}", v.name, v.vr));
        }
    }

    let n_derivatives = derivatives(table).len();
    match table.kind {
        Kind::Continuous { n_states } if n_states != n_derivatives => err(format!(
            "continuous model with {n_states} states but {n_derivatives} state derivatives in the table"
        )),
        Kind::Sampled if n_derivatives != 0 => {
            err(format!("sampled model with {n_derivatives} state derivatives (it has no continuous states)"))
        }
        _ => {}
    }

    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors)
    }
}

/// FMI 2.0 Table 2.2.7: is `initial` legal for this causality and variability?
fn combination_is_legal(c: Causality, v: Variability, initial: Option<Initial>) -> bool {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (c, v) {
        (C::Output | C::Local, V::Constant) => initial == Some(I::Exact),
        (C::Parameter, V::Fixed | V::Tunable) => initial == Some(I::Exact),
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => {
            matches!(initial, Some(I::Approx | I::Calculated))
        }
        (C::Input, V::Discrete | V::Continuous) => initial.is_none(),
        (C::Output | C::Local, V::Discrete | V::Continuous) => initial.is_some(),
        (C::Independent, V::Continuous) => initial.is_none(),
        _ => false,
    }
}

fn check_variable(table: &Table, i: usize) -> Vec<String> {
    let v = &table.variables[i];
    let mut e = Vec::new();
    let initial = effective_initial(v);

    if v.name.is_empty() || v.name.chars().any(char::is_control) {
        e.push("the name is empty or holds control characters".into());
    }
    if table.variables[..i].iter().any(|p| p.name == v.name) {
        e.push("the name is used twice".into());
    }
    if v.description.trim().is_empty() {
        e.push("no description".into());
    }
    if let Some(p) = table.variables[..i]
        .iter()
        .find(|p| p.ty == v.ty && p.vr == v.vr)
    {
        e.push(format!(
            "value reference {} is already used by `{}` ({:?})",
            v.vr, p.name, v.ty
        ));
    }

    match (v.unit, v.ty) {
        (Some(unit), VarType::Real) if !table.units.iter().any(|u| u.name == unit) => {
            e.push(format!("unit `{unit}` is not in the model's UNITS"))
        }
        (Some(unit), VarType::Integer | VarType::Boolean) => e.push(format!(
            "unit `{unit}` on a {:?} variable (FMI 2.0 gives units to Reals only)",
            v.ty
        )),
        _ => {}
    }
    if v.ty != VarType::Real && v.variability == Variability::Continuous {
        e.push(format!("a {:?} variable cannot be continuous", v.ty));
    }

    if v.causality == Causality::Input {
        if let Some(given) = v.initial {
            e.push(format!(
                "an input must not have `initial` (has {})",
                initial_str(given)
            ));
        }
        if v.start.is_none() {
            e.push("an input needs a start value".into());
        }
    }
    // An input's `initial` is reported above; the combination check would repeat it.
    let input_initial = v.causality == Causality::Input && v.initial.is_some();
    if !(input_initial || combination_is_legal(v.causality, v.variability, initial)) {
        e.push(format!(
            "causality {}, variability {}, initial {} is not a legal combination (FMI 2.0 Table 2.2.7)",
            causality_str(v.causality),
            variability_str(v.variability),
            initial.map_or("(none)", initial_str)
        ));
    }
    match (initial, v.start) {
        (Some(Initial::Exact | Initial::Approx), None) => e.push(format!(
            "initial {} needs a start value",
            initial.map_or("", initial_str)
        )),
        (Some(Initial::Calculated), Some(_)) => {
            e.push("initial calculated must not have a start value".into())
        }
        _ => {}
    }
    if v.causality == Causality::Independent && v.start.is_some() {
        e.push("the independent variable must not have a start value".into());
    }
    if let Some(start) = v.start {
        match v.ty {
            _ if !start.is_finite() => e.push(format!("start value {start} is not finite")),
            VarType::Boolean if start != 0.0 && start != 1.0 => {
                e.push(format!("Boolean start value {start} is neither 0 nor 1"))
            }
            VarType::Integer if start.fract() != 0.0 || start.abs() > i32::MAX as f64 => e.push(
                format!("Integer start value {start} is not a 32-bit integer"),
            ),
            _ => {}
        }
    }

    if let Some(state) = v.derivative_of {
        match index_of(table, state) {
            None => e.push(format!(
                "derivative of `{state}`, which is not a variable of the model"
            )),
            Some(s) if s == i => e.push("derivative of itself".into()),
            Some(s) => {
                let sv = &table.variables[s];
                if sv.ty != VarType::Real || sv.variability != Variability::Continuous {
                    e.push(format!(
                        "derivative of `{state}`, which is not a continuous Real"
                    ));
                }
                if matches!(
                    sv.causality,
                    Causality::Input
                        | Causality::Parameter
                        | Causality::CalculatedParameter
                        | Causality::Independent
                ) {
                    e.push(format!(
                        "derivative of `{state}`, whose causality {} cannot be a state",
                        causality_str(sv.causality)
                    ));
                }
                if table.variables[..i]
                    .iter()
                    .any(|p| p.derivative_of == Some(state))
                {
                    e.push(format!("a second derivative of `{state}`"));
                }
            }
        }
        if v.ty != VarType::Real || v.variability != Variability::Continuous {
            e.push("a state derivative must be a continuous Real".into());
        }
    }

    if table.kind == Kind::Sampled
        && v.variability == Variability::Continuous
        && matches!(v.causality, Causality::Output | Causality::Local)
    {
        e.push("a sampled model's outputs and locals change only at its time events: variability must be discrete".into());
    }

    let structural = v.causality == Causality::Output || v.derivative_of.is_some();
    match v.dependencies {
        None if structural => e.push(
            "no dependencies (a missing list means \"depends on everything\" and gives \
             Simulink false algebraic loops)"
                .into(),
        ),
        Some(deps) => {
            for d in deps {
                if index_of(table, d).is_none() {
                    e.push(format!(
                        "depends on `{d}`, which is not a variable of the model"
                    ));
                }
            }
        }
        None => {}
    }
    if structural && e.is_empty() {
        if let Err(m) = resolve(table, i, Context::Run) {
            e.push(m);
        }
    }
    if e.is_empty() && initial_unknowns(table).contains(&i) {
        if let Err(m) = resolve(table, i, Context::Init) {
            e.push(format!("as an initial unknown: {m}"));
        }
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::Unit;

    #[allow(clippy::too_many_arguments)] // one column of the table each
    const fn var(
        name: &'static str,
        vr: u32,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        start: Option<f64>,
        unit: Option<&'static str>,
        dependencies: Option<&'static [&'static str]>,
    ) -> Variable {
        Variable {
            name,
            vr,
            ty: VarType::Real,
            causality,
            variability,
            initial,
            start,
            unit,
            description: "a variable",
            dependencies,
            derivative_of: None,
        }
    }

    const fn derivative(
        name: &'static str,
        vr: u32,
        of: &'static str,
        unit: &'static str,
        deps: &'static [&'static str],
    ) -> Variable {
        let mut v = var(
            name,
            vr,
            Causality::Local,
            Variability::Continuous,
            None,
            None,
            Some(unit),
            Some(deps),
        );
        v.derivative_of = Some(of);
        v
    }

    use Causality as C;
    use Variability as V;

    /// Mass-spring oscillator m x'' = F - k x - c v, outputs x, v (states),
    /// a (through der_v) and the spring force k x.
    const OSC: &[Variable] = &[
        var(
            "F",
            0,
            C::Input,
            V::Continuous,
            None,
            Some(0.0),
            Some("N"),
            None,
        ),
        var(
            "k",
            1,
            C::Parameter,
            V::Fixed,
            Some(Initial::Exact),
            Some(100.0),
            Some("N/m"),
            None,
        ),
        var(
            "x",
            2,
            C::Output,
            V::Continuous,
            Some(Initial::Exact),
            Some(0.1),
            Some("m"),
            Some(&[]),
        ),
        var(
            "v",
            3,
            C::Output,
            V::Continuous,
            Some(Initial::Exact),
            Some(0.0),
            Some("m/s"),
            Some(&[]),
        ),
        derivative("der_x", 4, "x", "m/s", &["v"]),
        derivative("der_v", 5, "v", "m/s2", &["F", "k", "x", "v"]),
        var(
            "a",
            6,
            C::Output,
            V::Continuous,
            None,
            None,
            Some("m/s2"),
            Some(&["der_v"]),
        ),
        var(
            "F_spring",
            7,
            C::Output,
            V::Continuous,
            Some(Initial::Calculated),
            None,
            Some("N"),
            Some(&["k", "x"]),
        ),
    ];

    const UNITS: &[Unit] = &[
        Unit {
            name: "N",
            kg: 1,
            m: 1,
            s: -2,
            rad: 0,
        },
        Unit {
            name: "N/m",
            kg: 1,
            m: 0,
            s: -2,
            rad: 0,
        },
        Unit {
            name: "m",
            kg: 0,
            m: 1,
            s: 0,
            rad: 0,
        },
        Unit {
            name: "m/s",
            kg: 0,
            m: 1,
            s: -1,
            rad: 0,
        },
        Unit {
            name: "m/s2",
            kg: 0,
            m: 1,
            s: -2,
            rad: 0,
        },
    ];

    fn identity() -> Identity {
        Identity {
            model_identifier: "Oscillator".into(),
            guid: "{5b1c4b7e-0a34-4a8f-9d0e-6b1f3c9a2d11}".into(),
        }
    }

    const OSCILLATOR: Table = Table {
        identifier: "Oscillator",
        description: "Mass-spring oscillator for the XML tests",
        sample_time: 1e-3,
        kind: Kind::Continuous { n_states: 2 },
        variables: OSC,
        units: UNITS,
    };

    /// The oscillator with its variable table changed by `edit`.
    fn edited(edit: impl FnOnce(&mut Vec<Variable>)) -> Table {
        let mut vars = OSC.to_vec();
        edit(&mut vars);
        Table {
            variables: Box::leak(vars.into_boxed_slice()),
            ..OSCILLATOR
        }
    }

    fn refusals(table: &Table) -> Vec<String> {
        check(table).expect_err("the table should be refused")
    }

    fn refused_for(table: &Table, name: &str, fragment: &str) {
        let errors = refusals(table);
        assert!(
            errors
                .iter()
                .any(|e| e.contains(&format!("`{name}`")) && e.contains(fragment)),
            "no refusal of `{name}` mentioning {fragment:?} in {errors:#?}"
        );
    }

    fn section<'a>(xml: &'a str, element: &str) -> &'a str {
        let start = xml.find(&format!("<{element}>")).expect("element present");
        let end = xml.find(&format!("</{element}>")).expect("element closed");
        &xml[start..end]
    }

    #[test]
    fn consistent_oscillator_table_passes_every_check() {
        assert_eq!(check(&OSCILLATOR), Ok(()));
    }

    #[test]
    fn outputs_list_every_output_in_index_order_with_their_run_time_knowns() {
        let xml = write(&OSCILLATOR, &identity());
        let outputs = section(&xml, "Outputs");
        let expected = [
            "<Unknown index=\"3\" dependencies=\"\"/>",
            "<Unknown index=\"4\" dependencies=\"\"/>",
            // a = der_v: F, x, v (the parameter k is constant while running)
            "<Unknown index=\"7\" dependencies=\"1 3 4\" dependenciesKind=\"dependent dependent dependent\"/>",
            "<Unknown index=\"8\" dependencies=\"3\" dependenciesKind=\"dependent\"/>",
        ];
        let mut at = 0;
        for e in expected {
            let found = outputs[at..]
                .find(e)
                .unwrap_or_else(|| panic!("{e} missing or out of order in {outputs}"));
            at += found + e.len();
        }
        assert_eq!(outputs.matches("<Unknown").count(), 4);
    }

    #[test]
    fn derivatives_follow_state_order_and_point_at_their_states() {
        let xml = write(&OSCILLATOR, &identity());
        let derivatives = section(&xml, "Derivatives");
        assert!(derivatives
            .contains("<Unknown index=\"5\" dependencies=\"4\" dependenciesKind=\"dependent\"/>"));
        assert!(derivatives.contains("<Unknown index=\"6\" dependencies=\"1 3 4\""));
        assert!(derivatives.find("index=\"5\"") < derivatives.find("index=\"6\""));
        assert!(xml.contains("<Real unit=\"m/s\" derivative=\"3\"/>"));
        assert!(xml.contains("<Real unit=\"m/s2\" derivative=\"4\"/>"));
    }

    #[test]
    fn initial_unknowns_are_the_fmi2_set_with_parameters_as_knowns() {
        let xml = write(&OSCILLATOR, &identity());
        let init = section(&xml, "InitialUnknowns");
        // Exact states/outputs x, v are knowns; derivatives and calculated
        // outputs are unknowns, and the exact parameter k (2) is a known.
        let indices: Vec<&str> = init
            .split("index=\"")
            .skip(1)
            .map(|s| &s[..s.find('"').unwrap_or(0)])
            .collect();
        assert_eq!(indices, ["5", "6", "7", "8"]);
        assert!(init.contains("<Unknown index=\"6\" dependencies=\"1 2 3 4\""));
        assert!(init.contains("<Unknown index=\"7\" dependencies=\"1 2 3 4\""));
        assert!(init.contains("<Unknown index=\"8\" dependencies=\"2 3\""));
    }

    #[test]
    fn calculated_parameter_is_an_initial_unknown() {
        let t = edited(|v| {
            v.push(var(
                "omega",
                8,
                C::CalculatedParameter,
                V::Fixed,
                None,
                None,
                None,
                Some(&["k"]),
            ));
        });
        assert_eq!(check(&t), Ok(()));
        let xml = write(&t, &identity());
        assert!(
            section(&xml, "InitialUnknowns").contains("<Unknown index=\"9\" dependencies=\"2\"")
        );
        assert!(xml.contains(
            "causality=\"calculatedParameter\" variability=\"fixed\" initial=\"calculated\""
        ));
    }

    #[test]
    fn inputs_carry_start_and_no_initial_and_defaults_are_written_out() {
        let xml = write(&OSCILLATOR, &identity());
        assert!(xml.contains(
            "<ScalarVariable name=\"F\" valueReference=\"0\" causality=\"input\" variability=\"continuous\" description=\"a variable\">\n      <Real unit=\"N\" start=\"0\"/>"
        ));
        // `a` has no initial in the table: the standard's default is written.
        assert!(xml.contains("name=\"a\" valueReference=\"6\" causality=\"output\" variability=\"continuous\" initial=\"calculated\""));
    }

    #[test]
    fn unit_definitions_carry_si_exponents() {
        let xml = write(&OSCILLATOR, &identity());
        assert!(xml.contains(
            "<Unit name=\"N\">\n      <BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/>\n    </Unit>"
        ));
        assert!(xml.contains("<Unit name=\"N/m\">\n      <BaseUnit kg=\"1\" s=\"-2\"/>"));
    }

    #[test]
    fn header_flags_and_experiment_state_the_layer_truthfully() {
        let xml = write(&OSCILLATOR, &identity());
        for attr in [
            "fmiVersion=\"2.0\"",
            "modelName=\"Oscillator\"",
            "guid=\"{5b1c4b7e-0a34-4a8f-9d0e-6b1f3c9a2d11}\"",
            "variableNamingConvention=\"flat\"",
            "numberOfEventIndicators=\"0\"",
            "canHandleVariableCommunicationStepSize=\"true\"",
            "canGetAndSetFMUstate=\"true\"",
            "canSerializeFMUstate=\"true\"",
            "providesDirectionalDerivative=\"false\"",
            "canBeInstantiatedOnlyOncePerProcess=\"false\"",
            "canNotUseMemoryManagementFunctions=\"true\"",
            "needsExecutionTool=\"false\"",
            "<DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.001\"/>",
        ] {
            assert!(xml.contains(attr), "{attr} missing");
        }
        assert_eq!(xml.matches("modelIdentifier=\"Oscillator\"").count(), 2);
        assert!(xml.find("<ModelExchange") < xml.find("<CoSimulation"));
        for c in log::CATEGORIES {
            assert!(xml.contains(&format!("<Category name=\"{}\" description=\"", c.name)));
        }
        assert!(!xml.contains("generationDateAndTime"));
    }

    #[test]
    fn same_table_gives_same_bytes() {
        assert_eq!(
            write(&OSCILLATOR, &identity()),
            write(&OSCILLATOR, &identity())
        );
    }

    #[test]
    fn markup_in_descriptions_is_escaped() {
        let t = Table {
            description: "x < 1 & y > \"2\" 'ok'\nnext",
            ..OSCILLATOR
        };
        let xml = write(&t, &identity());
        assert!(xml.contains(
            "description=\"x &lt; 1 &amp; y &gt; &quot;2&quot; &apos;ok&apos;&#10;next\""
        ));
    }

    #[test]
    fn numbers_are_written_in_shortest_round_trip_form() {
        for (v, text) in [
            (0.0, "0"),
            (1e-3, "0.001"),
            (100.0, "100"),
            (-2.5, "-2.5"),
            (0.1 + 0.2, "0.30000000000000004"),
            (1.5e-9, "1.5e-9"),
            (2e20, "2e20"),
            (1.0 / 3.0, "0.3333333333333333"),
        ] {
            assert_eq!(real(v), text);
            assert_eq!(real(v).parse::<f64>().map(f64::to_bits), Ok(v.to_bits()));
        }
    }

    #[test]
    fn boolean_output_is_written_with_a_boolean_start() {
        let t = edited(|v| {
            v.push(Variable {
                ty: VarType::Boolean,
                unit: None,
                ..var(
                    "in_envelope",
                    0,
                    C::Output,
                    V::Discrete,
                    Some(Initial::Exact),
                    Some(1.0),
                    None,
                    Some(&["F"]),
                )
            });
        });
        assert_eq!(check(&t), Ok(()));
        assert!(write(&t, &identity()).contains("<Boolean start=\"true\"/>"));
    }

    // ----- refusals ---------------------------------------------------------

    #[test]
    fn repeated_value_reference_of_one_type_is_refused() {
        refused_for(
            &edited(|v| v[3].vr = 2),
            "v",
            "value reference 2 is already used by `x`",
        );
    }

    #[test]
    fn same_value_reference_in_another_type_is_accepted() {
        let t = edited(|v| {
            v.push(Variable {
                ty: VarType::Boolean,
                unit: None,
                ..var(
                    "flag",
                    2,
                    C::Output,
                    V::Discrete,
                    None,
                    None,
                    None,
                    Some(&[]),
                )
            });
        });
        assert_eq!(check(&t), Ok(()));
    }

    #[test]
    fn unit_missing_from_units_is_refused() {
        refused_for(
            &edited(|v| v[2].unit = Some("mm")),
            "x",
            "unit `mm` is not in the model's UNITS",
        );
    }

    #[test]
    fn unit_on_a_boolean_is_refused() {
        let t = edited(|v| {
            v.push(Variable {
                ty: VarType::Boolean,
                ..var(
                    "flag",
                    9,
                    C::Output,
                    V::Discrete,
                    None,
                    None,
                    Some("m"),
                    Some(&[]),
                )
            });
        });
        refused_for(&t, "flag", "Reals only");
    }

    #[test]
    fn output_without_dependencies_is_refused() {
        refused_for(
            &edited(|v| v[6].dependencies = None),
            "a",
            "no dependencies",
        );
    }

    #[test]
    fn derivative_without_dependencies_is_refused() {
        refused_for(
            &edited(|v| v[5].dependencies = None),
            "der_v",
            "no dependencies",
        );
    }

    #[test]
    fn output_depending_on_an_unknown_name_is_refused() {
        refused_for(
            &edited(|v| v[7].dependencies = Some(&["k", "x_typo"])),
            "F_spring",
            "`x_typo`, which is not a variable",
        );
    }

    #[test]
    fn output_depending_on_itself_is_refused() {
        refused_for(
            &edited(|v| v[7].dependencies = Some(&["F_spring"])),
            "F_spring",
            "depends on itself",
        );
    }

    #[test]
    fn output_through_a_local_without_dependencies_is_refused() {
        let t = edited(|v| {
            v.push(var(
                "tmp",
                9,
                C::Local,
                V::Continuous,
                None,
                None,
                None,
                None,
            ));
            v[7].dependencies = Some(&["tmp"]);
        });
        refused_for(&t, "F_spring", "`tmp`, which has no dependency list");
    }

    #[test]
    fn input_without_start_is_refused() {
        refused_for(
            &edited(|v| v[0].start = None),
            "F",
            "an input needs a start value",
        );
    }

    #[test]
    fn input_with_initial_is_refused() {
        refused_for(
            &edited(|v| v[0].initial = Some(Initial::Exact)),
            "F",
            "an input must not have `initial`",
        );
    }

    #[test]
    fn continuous_parameter_is_an_illegal_combination() {
        refused_for(
            &edited(|v| v[1].variability = V::Continuous),
            "k",
            "not a legal combination",
        );
    }

    #[test]
    fn calculated_parameter_with_exact_initial_is_an_illegal_combination() {
        let t = edited(|v| {
            v.push(var(
                "omega",
                8,
                C::CalculatedParameter,
                V::Fixed,
                Some(Initial::Exact),
                Some(1.0),
                None,
                Some(&["k"]),
            ));
        });
        refused_for(&t, "omega", "not a legal combination");
    }

    #[test]
    fn parameter_without_start_is_refused() {
        refused_for(
            &edited(|v| v[1].start = None),
            "k",
            "initial exact needs a start value",
        );
    }

    #[test]
    fn calculated_output_with_start_is_refused() {
        refused_for(
            &edited(|v| v[7].start = Some(1.0)),
            "F_spring",
            "must not have a start value",
        );
    }

    #[test]
    fn missing_description_is_refused() {
        refused_for(
            &edited(|v| v[4].description = " "),
            "der_x",
            "no description",
        );
    }

    #[test]
    fn non_finite_start_is_refused() {
        refused_for(&edited(|v| v[1].start = Some(f64::NAN)), "k", "not finite");
    }

    #[test]
    fn derivative_of_unknown_state_is_refused() {
        refused_for(
            &edited(|v| v[4].derivative_of = Some("y")),
            "der_x",
            "derivative of `y`",
        );
    }

    #[test]
    fn state_count_must_match_the_model_kind() {
        let t = Table {
            kind: Kind::Continuous { n_states: 3 },
            ..OSCILLATOR
        };
        assert!(refusals(&t)
            .iter()
            .any(|e| e.contains("3 states but 2 state derivatives")));
    }

    #[test]
    fn sampled_model_with_continuous_output_is_refused() {
        const LAG: &[Variable] = &[
            var("u", 0, C::Input, V::Continuous, None, Some(0.0), None, None),
            var(
                "y",
                1,
                C::Output,
                V::Continuous,
                None,
                None,
                None,
                Some(&["u"]),
            ),
        ];
        let t = Table {
            kind: Kind::Sampled,
            variables: LAG,
            ..OSCILLATOR
        };
        refused_for(&t, "y", "variability must be discrete");
        let fixed: &'static [Variable] = Box::leak(Box::new([
            LAG[0],
            Variable {
                variability: V::Discrete,
                ..LAG[1]
            },
        ]));
        assert_eq!(
            check(&Table {
                kind: Kind::Sampled,
                variables: fixed,
                ..OSCILLATOR
            }),
            Ok(())
        );
    }
}
