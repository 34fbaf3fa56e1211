//! `WishbonePhysics`: the physics reference model as an FMU model (the
//! generic FMI layer in `fmi/` wraps it into Co-Simulation and Model
//! Exchange).
//!
//! Co-Simulation: [`Model::step`] is one 1 ms RK4 step with the inputs held.
//! Model Exchange: the importer integrates the four continuous states
//! `phi, phi_dot, s, s_dot` with [`Model::derivatives`], the same right-hand
//! side RK4 uses, so both interfaces agree to the importer's integration
//! error. Both start from the static equilibrium for the inputs and
//! parameters set before `fmi2ExitInitializationMode` (rack at `s_rack`,
//! at rest): a vehicle model that connects it sees no start-up transient.
//!
//! The corner is the one `resources/suspension.json` describes: with
//! `"side": "right"` the mirror image of its left corner (the same code on
//! mirrored hardpoints and bodies; the inputs and outputs then relate to the
//! left corner's as `interface::MIRROR_INPUTS` and `MIRROR_OUTPUTS` say),
//! with `"steered": false` a corner whose toe link is fixed to the chassis:
//! `s_rack` is ignored and the rack states stay 0.

use std::cell::OnceCell;
use std::path::Path;
use std::sync::Arc;

use nalgebra::Vector3;

use super::dynamics::{evaluate, state_derivative, Inputs, LoadFrame, SpringDamper, State};
use super::frame::ChassisMotion;
use super::integrator;
use super::outputs::Outputs;
use super::params::Suspension;
use super::reactions::{chassis_loads, ChassisLoads};
use super::statics;
use crate::fmi::model::{
    concat, Causality, Initial, Kind, Model, ModelError, Resource, Unit, VarType, Variability,
    Variable,
};
use crate::interface::{
    chassis_outputs, input_slot, CHASSIS_INPUTS, CHASSIS_OUTPUT_NAMES, HUB_INPUTS,
    HUB_INPUT_STARTS, INPUT_NAMES, REST_F_CH_Z, SHARED_UNITS, VR_CHASSIS_OUTPUT0,
};

/// Name of the parameter file in the FMU's `resources/`.
pub const RESOURCE_FILE: &str = "suspension.json";

// Value references (all Real).
// F_wc_x .. M_wc_z, s_rack: 0..=6; f_ch_x .. dw_ch_z: 34..=42 (interface).
const VR_OUTPUT0: u32 = 7; // a_wc_x .. camber: 7..=22
const VR_K_S: u32 = 23;
const VR_C_D: u32 = 24;
const VR_L_0: u32 = 25;
const VR_STATE0: u32 = 26; // phi, phi_dot, s, s_dot: 26..=29
const VR_DER0: u32 = 30; // der(phi) .. der(s_dot): 30..=33

const N_INPUTS: usize = INPUT_NAMES.len();
const N_OUTPUTS: usize = 16;
const N_CHASSIS_OUTPUTS: usize = CHASSIS_OUTPUT_NAMES.len();

/// A continuous output of the physics model.
const fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    dependencies: &'static [&'static str],
) -> Variable {
    Variable::output(
        name,
        vr,
        unit,
        Variability::Continuous,
        description,
        dependencies,
    )
}

const fn parameter(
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
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        start: Some(start),
        unit: Some(unit),
        description,
        dependencies: None,
        derivative_of: None,
    }
}

const fn state(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Local,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        start: None,
        unit: Some(unit),
        description,
        dependencies: Some(INIT_DEPS),
        derivative_of: None,
    }
}

const fn derivative(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    of: &'static str,
    description: &'static str,
    dependencies: &'static [&'static str],
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Local,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        start: None,
        unit: Some(unit),
        description,
        dependencies: Some(dependencies),
        derivative_of: Some(of),
    }
}

/// The hub inputs both FMUs share, then the physics outputs, parameters,
/// states and derivatives, then the chassis motion and the chassis loads.
const VARIABLES: [Variable; 67] = concat(
    concat::<Variable, 34, 9, 43>(SUSPENSION_VARIABLES, CHASSIS_INPUTS),
    chassis_outputs(Variability::Continuous, ALL, STRUT),
);

/// The chassis-fixed model's table: value references 0..=33.
const SUSPENSION_VARIABLES: [Variable; 34] = concat(HUB_INPUTS, [
        output("a_wc_x", 7, "m/s2", "Acceleration of the wheel centre, chassis frame x", ALL),
        output("a_wc_y", 8, "m/s2", "Acceleration of the wheel centre, chassis frame y", ALL),
        output("a_wc_z", 9, "m/s2", "Acceleration of the wheel centre, chassis frame z", ALL),
        output("F_lcas_x", 10, "N", "Force of spring, damper and stops on the lower control arm, chassis frame x", STRUT),
        output("F_lcas_y", 11, "N", "Force of spring, damper and stops on the lower control arm, chassis frame y", STRUT),
        output("F_lcas_z", 12, "N", "Force of spring, damper and stops on the lower control arm, chassis frame z", STRUT),
        output("v_wc_x", 13, "m/s", "Velocity of the wheel centre, chassis frame x", STATES),
        output("v_wc_y", 14, "m/s", "Velocity of the wheel centre, chassis frame y", STATES),
        output("v_wc_z", 15, "m/s", "Velocity of the wheel centre, chassis frame z", STATES),
        output("r_wc_x", 16, "m", "Wheel-centre position, chassis frame x (design 0)", POSE),
        output("r_wc_y", 17, "m", "Wheel-centre position, chassis frame y (design 0.6061)", POSE),
        output("r_wc_z", 18, "m", "Wheel-centre position, chassis frame z (design 0.1999)", POSE),
        output("q_lca", 19, "rad", "Lower-control-arm rotation from design, positive in bump", LCA),
        output("l_sd", 20, "m", "Spring/damper length", LCA),
        output("toe", 21, "rad", "Toe-in, positive when the front of the wheel points inboard", POSE),
        output("camber", 22, "rad", "Camber, negative when the top of the wheel leans inboard", POSE),
        parameter("k_S", VR_K_S, "N/m", 87_600.0, "Spring stiffness"),
        parameter("c_D", VR_C_D, "N.s/m", 3_300.0, "Damping coefficient"),
        parameter("l_0", VR_L_0, "m", 0.400177, "Spring free length"),
        state("phi", 26, "rad", "State: LCA angle from design; calculated at initialization as the static equilibrium for the initial inputs"),
        state("phi_dot", 27, "rad/s", "State: LCA angular rate; 0 at initialization"),
        state("s", 28, "m", "State: rack travel; equal to s_rack at initialization"),
        state("s_dot", 29, "m/s", "State: rack velocity; 0 at initialization"),
        derivative("der(phi)", 30, "rad/s", "phi", "Derivative of phi", &["phi_dot"]),
        derivative("der(phi_dot)", 31, "rad/s2", "phi_dot", "Derivative of phi_dot (Kane's equation)", ALL),
        derivative("der(s)", 32, "m/s", "s", "Derivative of s", &["s_dot"]),
        derivative("der(s_dot)", 33, "m/s2", "s_dot", "Derivative of s_dot (30 Hz critically damped rack actuator)", &["s", "s_dot", "s_rack"]),
]);

/// The shared units, then the physics model's own.
const UNITS: [Unit; 10] = concat(
    SHARED_UNITS,
    [
        Unit {
            name: "N/m",
            kg: 1,
            m: 0,
            s: -2,
            rad: 0,
        },
        Unit {
            name: "N.s/m",
            kg: 1,
            m: 0,
            s: -1,
            rad: 0,
        },
    ],
);

const STATES: &[&str] = &["phi", "phi_dot", "s", "s_dot"];
/// The accelerations depend on the states and every input: the chassis'
/// motion loads every body.
const ALL: &[&str] = &[
    "phi", "phi_dot", "s", "s_dot", "F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z",
    "s_rack", "f_ch_x", "f_ch_y", "f_ch_z", "w_ch_x", "w_ch_y", "w_ch_z", "dw_ch_x", "dw_ch_y",
    "dw_ch_z",
];
/// What the initial states are computed from (inputs and parameters): the
/// static equilibrium on the chassis as it moves at the start (a steady
/// turn's centripetal load or a braking car's pitch included).
const INIT_DEPS: &[&str] = &[
    "F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z", "s_rack", "f_ch_x", "f_ch_y",
    "f_ch_z", "w_ch_x", "w_ch_y", "w_ch_z", "dw_ch_x", "dw_ch_y", "dw_ch_z", "k_S", "l_0",
];
const POSE: &[&str] = &["phi", "s"];
const STRUT: &[&str] = &["phi", "phi_dot"];
const LCA: &[&str] = &["phi"];

/// [s] Largest explicit Euler step at which Model Exchange stays stable:
/// the rack actuator's double pole at 188 1/s and the heave mode's damping
/// put the limit at 2 / 188 1/s = 10.6 ms; from 11 ms the test maneuvers
/// diverge (`tests/physics_euler.rs`).
pub const EULER_STABLE_STEP: f64 = 10e-3;

/// [s] The explicit Euler step at which Model Exchange is also accurate
/// (a_wc nMAE <= 0.025 against the 1 ms RK4 of Co-Simulation on the test
/// maneuvers, three times that at 2 ms; `tests/physics_euler.rs`): the
/// `DefaultExperiment` step size.
pub const EULER_ACCURATE_STEP: f64 = 1e-3;

/// The range of the mechanism: where its kinematic loops close, along each
/// generalized coordinate with the other at design. A state beyond it is
/// no suspension at all, and the usual way there is an importer's
/// fixed-step solver taking too large a step, which the error then says.
#[derive(Debug, Clone, Copy, PartialEq)]
struct MechanismRange {
    /// [rad] LCA angle at zero rack travel.
    phi: (f64, f64),
    /// [m] rack travel at design LCA angle.
    s: (f64, f64),
}

impl MechanismRange {
    fn of(susp: &Suspension) -> MechanismRange {
        let g = &susp.geometry;
        MechanismRange {
            phi: g.phi_range(0.0),
            s: g.s_range(0.0),
        }
    }

    /// The first state outside the range, as a message naming it, its
    /// value, the range and the likely cause.
    fn fault(&self, x: &State) -> Option<String> {
        let outside = |v: f64, (lo, hi): (f64, f64)| !(lo..=hi).contains(&v);
        let (name, value, unit, (lo, hi)) = if outside(x.phi, self.phi) {
            ("phi", x.phi, "rad", self.phi)
        } else if outside(x.s, self.s) {
            ("s", x.s, "m", self.s)
        } else {
            return None;
        };
        Some(format!(
            "state {name} = {value} {unit} is outside the range of the mechanism, \
            [{lo:.4}, {hi:.4}] {unit}, where its kinematic loops close; most likely the \
            importer's solver step is too large for this model (explicit Euler is stable up to \
            {stable} s and accurate at {accurate} s, the DefaultExperiment stepSize): use a step \
            of at most {accurate} s or a variable-step solver",
            stable = EULER_STABLE_STEP,
            accurate = EULER_ACCURATE_STEP,
        ))
    }
}

/// Outputs and state derivative at the current state and inputs.
#[derive(Debug, Clone, Copy)]
struct Snapshot {
    outputs: [f64; N_OUTPUTS],
    chassis: [f64; N_CHASSIS_OUTPUTS],
    derivative: [f64; 4],
}

/// The chassis-load outputs in [`CHASSIS_OUTPUT_NAMES`] order.
pub fn chassis_load_values(c: &ChassisLoads) -> [f64; N_CHASSIS_OUTPUTS] {
    let v = [
        c.force,
        c.moment,
        c.uca_front,
        c.uca_rear,
        c.lca_front,
        c.lca_rear,
        c.strut_top,
        c.tie_rod_inner,
    ];
    std::array::from_fn(|i| v[i / 3][i % 3])
}

/// The inputs an instance starts with, the variable table's start values
/// in [`INPUT_NAMES`] order: the design load, a chassis at rest.
pub const INPUT_STARTS: [f64; N_INPUTS] = {
    let mut u = [0.0; N_INPUTS];
    let mut i = 0;
    while i < 7 {
        u[i] = HUB_INPUT_STARTS[i];
        i += 1;
    }
    u[9] = REST_F_CH_Z;
    u
};

/// Refuse a suspension file whose `gravity` is not the start value of
/// `f_ch_z`: in the FMUs gravity enters through that input alone, and its
/// start value (in the XML, the same for every packaging) is what an
/// importer that leaves it unconnected runs with, so a file's other value
/// would be silently ignored.
pub fn check_gravity(susp: &Suspension, file: &Path) -> Result<(), ModelError> {
    let g = susp.params.gravity;
    if g == REST_F_CH_Z {
        return Ok(());
    }
    Err(ModelError::Resource(format!(
        "{}: gravity = {g} m/s2, but the FMU takes gravity through its input f_ch_z, whose start \
         value (a chassis at rest) is {REST_F_CH_Z}: write {REST_F_CH_Z} in the file and give \
         another gravity through f_ch_z",
        file.display()
    )))
}

/// The physics FMU instance.
#[derive(Debug, Clone)]
pub struct PhysicsFmu {
    susp: Arc<Suspension>,
    /// FNV-1a of the parameter file as parsed, so a saved FMU state is not
    /// restored into an instance with another suspension.
    fingerprint: u64,
    sd: SpringDamper,
    range: MechanismRange,
    /// F_wc [N], M_wc [N m] in frame C, s_rack [m], then the chassis
    /// motion f_ch [m/s2], w_ch [rad/s], dw_ch [rad/s2] (`INPUT_NAMES`).
    inputs: [f64; N_INPUTS],
    state: State,
    /// Lazily computed outputs (cleared whenever state, inputs or
    /// parameters change), so reading 40 outputs costs one evaluation and
    /// each read borrows them (a copy per read was a fifth of a cycle).
    cache: OnceCell<Snapshot>,
}

impl PhysicsFmu {
    /// An instance of the given suspension (the FMU loads it from
    /// `resources/`; tests and tools pass it directly).
    pub fn new(susp: Suspension) -> Self {
        let text = serde_json::to_string(&susp.params).unwrap_or_default();
        let fingerprint = text.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        });
        PhysicsFmu {
            sd: SpringDamper::of(&susp),
            range: MechanismRange::of(&susp),
            inputs: INPUT_STARTS,
            susp: Arc::new(susp),
            fingerprint,
            state: State::default(),
            cache: OnceCell::new(),
        }
    }

    pub fn suspension(&self) -> &Suspension {
        &self.susp
    }

    fn loads(&self) -> Inputs {
        let u = &self.inputs;
        Inputs {
            force: Vector3::new(u[0], u[1], u[2]),
            moment: Vector3::new(u[3], u[4], u[5]),
            frame: LoadFrame::Carrier,
            s_rack: self.susp.rack_command(u[6]),
            chassis: Some(ChassisMotion::from_array(
                u[7..].try_into().expect("nine chassis inputs"),
            )),
        }
    }

    fn snapshot(&self) -> Result<&Snapshot, ModelError> {
        if let Some(s) = self.cache.get() {
            return Ok(s);
        }
        let ev = evaluate(&self.susp, &self.sd, &self.state, &self.loads())
            .map_err(|e| self.physics_fault(e))?;
        let snap = Snapshot {
            outputs: Outputs::new(&self.susp, &ev).values(),
            chassis: chassis_load_values(&chassis_loads(&self.susp, &ev.kinetic())),
            derivative: [self.state.phi_dot, ev.phi_ddot, self.state.s_dot, ev.s_ddot],
        };
        Ok(self.cache.get_or_init(|| snap))
    }

    /// A physics failure at the current state: the range message when the
    /// state has left the mechanism's range, the physics' own otherwise.
    fn physics_fault(&self, e: super::PhysicsError) -> ModelError {
        ModelError::Step(
            self.range
                .fault(&self.state)
                .unwrap_or_else(|| e.to_string()),
        )
    }

    fn read_f64(bytes: &[u8], i: usize) -> f64 {
        let mut b = [0u8; 8];
        b.copy_from_slice(&bytes[8 + 8 * i..16 + 8 * i]);
        f64::from_le_bytes(b)
    }
}

/// Number of f64 fields in the serialized state after the fingerprint.
const STATE_FIELDS: usize = 4 + N_INPUTS + 3;

impl Model for PhysicsFmu {
    const MODEL_IDENTIFIER: &'static str = "WishbonePhysics";
    const DESCRIPTION: &'static str = "Rigid multibody model of a front-left double-wishbone suspension \
        on a moving chassis: LCA angle as the generalized coordinate, closed-form loop closure, \
        Kane's equation with the mass and inertia of carrier, UCA, LCA, tie rod and rack in the \
        chassis frame's motion (inputs f_ch, w_ch, dw_ch; at their start values a chassis at rest \
        under gravity), linear spring/damper with bump and rebound stops, 30 Hz rack actuator, RK4 at \
        1 ms. Hub loads in the wheel-carrier frame; outputs in the chassis frame (ISO 8855), relative \
        to the chassis: the wheel's pose and motion, and the corner's wrench on the chassis with every \
        chassis-side joint's reaction from the bodies' Newton-Euler equations. Starts at static \
        equilibrium for the initial inputs. Geometry from resources/suspension.json. Model Exchange under a \
        fixed-step explicit Euler solver: stable up to a 0.01 s step, accurate at 0.001 s (the \
        DefaultExperiment stepSize).";
    const KIND: Kind = Kind::Continuous { n_states: 4 };
    /// 2: the chassis-motion inputs.
    const STATE_VERSION: u32 = 2;
    const RESOURCES: &'static [Resource] = &[Resource {
        name: RESOURCE_FILE,
        source: "src/physics/suspension.json",
    }];
    const UNITS: &'static [Unit] = &UNITS;
    const VARIABLES: &'static [Variable] = &VARIABLES;

    fn instantiate(resources: &Path) -> Result<Self, ModelError> {
        let path = resources.join(RESOURCE_FILE);
        let susp = Suspension::from_file(&path).map_err(|e| ModelError::Resource(e.to_string()))?;
        check_gravity(&susp, &path)?;
        Ok(PhysicsFmu::new(susp))
    }

    fn reset(&mut self) {
        self.sd = SpringDamper::of(&self.susp);
        self.inputs = INPUT_STARTS;
        self.state = State::default();
        self.cache = OnceCell::new();
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        let var = Self::VARIABLES
            .iter()
            .find(|v| v.vr == vr)
            .ok_or(ModelError::UnknownVr(vr))?;
        if !value.is_finite() {
            return Err(ModelError::Invalid {
                name: var.name,
                reason: format!("{value} is not finite"),
            });
        }
        let at_least = |lo: f64, strict: bool| {
            if value > lo || (!strict && value == lo) {
                Ok(())
            } else {
                Err(ModelError::Invalid {
                    name: var.name,
                    reason: format!("{value} must be {} {lo}", if strict { ">" } else { ">=" }),
                })
            }
        };
        match vr {
            v if input_slot(v).is_some() => {
                self.inputs[input_slot(v).expect("an input")] = value;
            }
            VR_K_S => {
                at_least(0.0, false)?;
                self.sd.k_s = value;
            }
            VR_C_D => {
                at_least(0.0, false)?;
                self.sd.c_d = value;
            }
            VR_L_0 => {
                at_least(0.0, true)?;
                self.sd.l_0 = value;
            }
            _ => {
                return Err(ModelError::Invalid {
                    name: var.name,
                    reason: "is computed by the model and cannot be set".into(),
                })
            }
        }
        self.cache = OnceCell::new();
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        let x = self.state;
        Ok(match vr {
            v if input_slot(v).is_some() => self.inputs[input_slot(v).expect("an input")],
            v if (VR_OUTPUT0..VR_OUTPUT0 + N_OUTPUTS as u32).contains(&v) => {
                self.snapshot()?.outputs[(v - VR_OUTPUT0) as usize]
            }
            v if (VR_CHASSIS_OUTPUT0..VR_CHASSIS_OUTPUT0 + N_CHASSIS_OUTPUTS as u32)
                .contains(&v) =>
            {
                self.snapshot()?.chassis[(v - VR_CHASSIS_OUTPUT0) as usize]
            }
            VR_K_S => self.sd.k_s,
            VR_C_D => self.sd.c_d,
            VR_L_0 => self.sd.l_0,
            v if (VR_STATE0..VR_STATE0 + 4).contains(&v) => x.to_array()[(v - VR_STATE0) as usize],
            v if (VR_DER0..VR_DER0 + 4).contains(&v) => {
                self.snapshot()?.derivative[(v - VR_DER0) as usize]
            }
            _ => return Err(ModelError::UnknownVr(vr)),
        })
    }

    fn initialize(&mut self) -> Result<(), ModelError> {
        let u = self.loads();
        let phi = statics::equilibrium(&self.susp, &self.sd, u.s_rack, &u)
            .map_err(|e| ModelError::Step(format!("initialization: {e}")))?;
        self.state = State {
            phi,
            phi_dot: 0.0,
            s: u.s_rack,
            s_dot: 0.0,
        };
        self.cache = OnceCell::new();
        Ok(())
    }

    fn step(&mut self, dt: f64) -> Result<(), ModelError> {
        self.state = integrator::step_by(&self.susp, &self.sd, &self.state, &self.loads(), dt)
            .map_err(|e| self.physics_fault(e))?;
        self.cache = OnceCell::new();
        Ok(())
    }

    fn get_states(&self, x: &mut [f64]) {
        for (dst, src) in x.iter_mut().zip(self.state.to_array()) {
            *dst = src;
        }
    }

    fn set_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        if x.len() != 4 {
            return Err(ModelError::Invalid {
                name: "phi",
                reason: format!("{} states given, the model has 4", x.len()),
            });
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::Invalid {
                name: STATES[i],
                reason: format!("{} is not finite", x[i]),
            });
        }
        // A corner that is not steered has no rack: its rack states are
        // held at 0 whatever a solver sets (a finite-difference Jacobian
        // perturbs every state; their derivatives are 0 and stay 0).
        let (s, s_dot) = if self.susp.steered {
            (x[2], x[3])
        } else {
            (0.0, 0.0)
        };
        self.state = State::from_array([x[0], x[1], s, s_dot]);
        self.cache = OnceCell::new();
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), ModelError> {
        let d = state_derivative(&self.susp, &self.sd, &self.state, &self.loads())
            .map_err(|e| self.physics_fault(e))?;
        for (dst, src) in dx.iter_mut().zip(d) {
            *dst = src;
        }
        Ok(())
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.fingerprint.to_le_bytes());
        let sd = [self.sd.k_s, self.sd.c_d, self.sd.l_0];
        for v in self.state.to_array().iter().chain(&self.inputs).chain(&sd) {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let want = 8 + 8 * STATE_FIELDS;
        if bytes.len() != want {
            return Err(ModelError::State(format!(
                "WishbonePhysics state has {} bytes, expected {want}",
                bytes.len()
            )));
        }
        let mut fp = [0u8; 8];
        fp.copy_from_slice(&bytes[..8]);
        if u64::from_le_bytes(fp) != self.fingerprint {
            return Err(ModelError::State(
                "the FMU state was saved by an instance with a different suspension.json".into(),
            ));
        }
        let v: [f64; STATE_FIELDS] = std::array::from_fn(|i| Self::read_f64(bytes, i));
        if v.iter().any(|x| !x.is_finite()) {
            return Err(ModelError::State(
                "FMU state holds a non-finite value".into(),
            ));
        }
        self.state = State::from_array([v[0], v[1], v[2], v[3]]);
        self.inputs.copy_from_slice(&v[4..4 + N_INPUTS]);
        let sd = &v[4 + N_INPUTS..];
        self.sd = SpringDamper {
            k_s: sd[0],
            c_d: sd[1],
            l_0: sd[2],
        };
        self.cache = OnceCell::new();
        Ok(())
    }
}
