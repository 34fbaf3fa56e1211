//! The small interface every FMU model implements, and its variable table.
//!
//! A model is its equations plus one [`Variable`] table. The table is the
//! single source of truth: the value references the C ABI dispatches on and
//! the `modelDescription.xml` the packager writes both come from it. The
//! generic FMI 2.0 layer (`fmi::api`) owns everything else: the state machine,
//! logging, time keeping, Co-Simulation stepping, Model Exchange events and
//! FMU state. Adding a third FMU needs a new `Model` impl and nothing in
//! `fmi/`.

use std::path::Path;

/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// FMI 2.0 `causality`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` (None = attribute omitted, as inputs require).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// One row of a model's variable table.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    /// Flat name, e.g. `a_wc_x`.
    pub name: &'static str,
    /// Value reference, unique per [`VarType`].
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// Start value (Booleans: 0 = false, 1 = true). Required for inputs,
    /// parameters and `initial = exact/approx`.
    pub start: Option<f64>,
    /// Unit name; must appear in [`Model::UNITS`].
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// For outputs, derivatives and initial unknowns: the names of the
    /// variables this one depends on directly (`Some(&[])` = none).
    /// `None` means "depends on everything" and is refused by the packager
    /// for outputs, because it gives Simulink false algebraic loops.
    pub dependencies: Option<&'static [&'static str]>,
    /// For a state derivative: the name of the state it is the derivative of.
    pub derivative_of: Option<&'static str>,
}

impl Variable {
    /// A Real input (continuous, with a start value and no `initial`, as
    /// FMI 2.0 requires).
    pub const fn input(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        start: f64,
        description: &'static str,
    ) -> Variable {
        Variable {
            name,
            vr,
            ty: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            start: Some(start),
            unit: Some(unit),
            description,
            dependencies: None,
            derivative_of: None,
        }
    }

    /// A calculated Real output that depends directly on `dependencies`.
    pub const fn output(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        variability: Variability,
        description: &'static str,
        dependencies: &'static [&'static str],
    ) -> Variable {
        Variable {
            name,
            vr,
            ty: VarType::Real,
            causality: Causality::Output,
            variability,
            initial: Some(Initial::Calculated),
            start: None,
            unit: Some(unit),
            description,
            dependencies: Some(dependencies),
            derivative_of: None,
        }
    }
}

/// Two variable (or unit) tables as one, at compile time, so that rows two
/// models share are written once: `const T: [Variable; 30] = concat(A, B);`.
/// A length that is not `A + B` fails to compile.
pub const fn concat<T: Copy, const A: usize, const B: usize, const C: usize>(
    a: [T; A],
    b: [T; B],
) -> [T; C] {
    assert!(A + B == C && C > 0, "concat: C must be A + B");
    let mut out = if A > 0 { [a[0]; C] } else { [b[0]; C] };
    let mut i = 0;
    while i < A {
        out[i] = a[i];
        i += 1;
    }
    let mut j = 0;
    while j < B {
        out[A + j] = b[j];
        j += 1;
    }
    out
}

/// Real value references up to this one are found by [`Model::REAL_INDEX`].
pub const REAL_INDEX_LEN: usize = 128;

/// Marks a Real value reference with no row in [`real_index`].
pub const NO_ROW: u16 = u16::MAX;

/// The row of `table` holding each Real value reference below
/// [`REAL_INDEX_LEN`] ([`NO_ROW`] where none does).
pub const fn real_index(table: &[Variable]) -> [u16; REAL_INDEX_LEN] {
    let mut index = [NO_ROW; REAL_INDEX_LEN];
    let mut i = 0;
    while i < table.len() {
        let v = &table[i];
        if matches!(v.ty, VarType::Real) && (v.vr as usize) < REAL_INDEX_LEN {
            index[v.vr as usize] = i as u16;
        }
        i += 1;
    }
    index
}

/// A unit used by a model's variables, with its SI base-unit exponents for
/// `<UnitDefinitions>` (kg, m, s, A, K, mol, cd, rad).
#[derive(Debug, Clone, Copy)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

/// A file shipped in the FMU's `resources/`.
#[derive(Debug, Clone, Copy)]
pub struct Resource {
    /// File name inside `resources/`, e.g. `suspension.json`.
    pub name: &'static str,
    /// Source path of the default build, relative to the workspace root,
    /// e.g. `weights/a_wc.json`. The packager reads a user's model from its
    /// own files by this path: the shipped geometry stands for
    /// `--geometry`, a file under `weights/` for that file of `--weights`.
    pub source: &'static str,
}

/// How the model advances in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A discrete-time system sampled every `SAMPLE_TIME`: Model Exchange
    /// sees it through time events, outputs are discrete.
    Sampled,
    /// A continuous system with `n` states: Model Exchange integrates
    /// [`Model::derivatives`]; Co-Simulation uses the model's own fixed step.
    Continuous { n_states: usize },
}

/// Why a model call failed; the FMI layer logs it and returns fmi2Error.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// Value reference not in the table (or wrong type / not settable).
    UnknownVr(u32),
    /// A value outside the variable's legal range, with the reason.
    Invalid { name: &'static str, reason: String },
    /// A step that cannot be completed (e.g. loop closure failed).
    Step(String),
    /// Resources missing or corrupt at instantiation.
    Resource(String),
    /// A serialized FMU state that does not belong to this model/version.
    State(String),
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::UnknownVr(vr) => write!(f, "unknown value reference {vr}"),
            ModelError::Invalid { name, reason } => write!(f, "{name}: {reason}"),
            ModelError::Step(m) | ModelError::Resource(m) | ModelError::State(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ModelError {}

/// An advisory the model wants logged (category `logStatusWarning`; the call
/// still answers fmi2OK, as nothing needs the importer to act). The model
/// records it without formatting; the layer formats only when logging is on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Warning {
    /// Input `name` left the training envelope with `value`.
    OutsideEnvelope { name: &'static str, value: f64 },
    /// Every input within its own range, but together (named, in order)
    /// unlike anything in training.
    NovelCombination {
        names: &'static [&'static str],
        values: [f64; 7],
    },
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::OutsideEnvelope { name, value } => write!(
                f,
                "input {name} = {value} is outside the envelope the model was validated for"
            ),
            Warning::NovelCombination { names, values } => {
                f.write_str("the inputs")?;
                for (i, (name, value)) in names.iter().zip(values).enumerate() {
                    let sep = if i == 0 { " " } else { ", " };
                    write!(f, "{sep}{name} = {value}")?;
                }
                f.write_str(
                    " are each within their training range but together unlike the training data: \
                    the outputs are extrapolated",
                )
            }
        }
    }
}

/// The equations of one FMU. All methods on the 1 ms path (`set_real`,
/// `get_real`, `step`, `derivatives`, state get/set) must not allocate.
pub trait Model: Sized + Send + Clone + 'static {
    /// The model identifier of the default packaging (`fmu-build` with no
    /// `--identifier`), which also names the model in the checks and the
    /// README. A packaged FMU's own identifier and GUID are in its
    /// `resources/identity.json` ([`crate::fmi::identity`]): the binary is
    /// the same for every packaging.
    const MODEL_IDENTIFIER: &'static str;
    /// One-paragraph description for the XML and the documentation.
    const DESCRIPTION: &'static str;
    /// Sample time / internal step [s]. Co-Simulation takes any step; whole
    /// multiples of this one are whole model steps.
    const SAMPLE_TIME: f64 = 1e-3;
    const KIND: Kind;
    const VARIABLES: &'static [Variable];
    /// The table row of each Real value reference below
    /// [`REAL_INDEX_LEN`], built at compile time from [`Model::VARIABLES`]:
    /// `fmi2SetReal` finds every input in one lookup whatever the table's
    /// order (a scan per chassis input of WishboneNarx was a twentieth of
    /// its cycle).
    const REAL_INDEX: [u16; REAL_INDEX_LEN] = real_index(Self::VARIABLES);
    const UNITS: &'static [Unit];
    /// Files the model reads from `resources/` (the packager copies them,
    /// and refuses to build when one is missing or [`Model::instantiate`]
    /// refuses them). `identity.json` is the layer's, never a model's.
    const RESOURCES: &'static [Resource];
    /// Version of [`Model::serialize`]'s byte format.
    const STATE_VERSION: u32;

    /// Build an instance from the FMU's `resources/` directory, all
    /// variables at their start values.
    fn instantiate(resources: &Path) -> Result<Self, ModelError>;
    /// Back to start values (as just instantiated), keeping loaded resources.
    fn reset(&mut self);

    /// Called only for variables the layer has checked: in the table,
    /// settable in the current FMI state, finite. Only stores the value:
    /// the layer may set an input more than once per step.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;
    /// Must answer every Real of the table, inputs included: for a sampled
    /// model in Model Exchange the layer reads the inputs at a sample
    /// instant and sets them back around the next `step`.
    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), ModelError> {
        Err(ModelError::UnknownVr(vr))
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        Err(ModelError::UnknownVr(vr))
    }

    /// Compute initial outputs/states from parameters and inputs
    /// (`fmi2ExitInitializationMode`).
    fn initialize(&mut self) -> Result<(), ModelError>;

    /// Advance by `dt` with the inputs held. A sampled model is only ever
    /// asked for one whole sample, `dt = SAMPLE_TIME` (Co-Simulation, and
    /// its time event in Model Exchange). A continuous model gets
    /// `0 < dt <= SAMPLE_TIME`: whole sample steps on the tick grid, and
    /// the shorter substeps that take a Co-Simulation step exactly to a
    /// communication point between ticks.
    fn step(&mut self, dt: f64) -> Result<(), ModelError>;

    /// Continuous models only: state vector, its setter, and derivatives.
    fn get_states(&self, _x: &mut [f64]) {}
    fn set_states(&mut self, _x: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }
    fn derivatives(&mut self, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    /// Take the next pending warning, if any (called by the layer after
    /// each step; logged once per excursion).
    fn take_warning(&mut self) -> Option<Warning> {
        None
    }

    /// Append the model's state to `out` in an explicit, versioned format
    /// (the layer adds the packaged identity and `STATE_VERSION`).
    fn serialize(&self, out: &mut Vec<u8>);
    /// Restore from bytes written by [`Model::serialize`] with the same
    /// `STATE_VERSION`; on error `self` is unchanged.
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}
