//! `WishboneNarx`: the trained closed-loop NARX networks as an FMU model
//! (the generic FMI layer in `fmi/` wraps it into Co-Simulation and Model
//! Exchange as a sampled system).
//!
//! Two networks run side by side: `a_wc.json` (the wheel-centre
//! acceleration) and `q_lca.json` (the LCA angle, the generalized
//! coordinate), both loaded from `resources/` and validated at
//! instantiation. Each weights file names the inputs it uses. Every other
//! output WishbonePhysics reports follows from q_lca through the exact
//! kinematics and strut law of `resources/suspension.json` (`narx::pose`):
//! r_wc, l_sd, toe and camber from the angle and the rack travel, v_wc from
//! its rate, F_lcas from the spring/damper/stop law on the strut's length
//! and rate; the a_wc network's vector is projected onto the accelerations
//! the one-degree-of-freedom mechanism can have at that state. So the two FMUs have the same outputs and one replaces the
//! other with no rewiring; and the outputs that come through the kinematics
//! generalize where networks of their own did not (weights/REPORT.md: the
//! F_lcas and v_wc networks, kept there for the comparison).
//!
//! One [`Model::step`] is one sample: the inputs set before `fmi2DoStep` are
//! the network's u(k), and the outputs after it are y(k), the physics
//! model's state at the end of that 1 ms step (the networks are trained on
//! exactly this pairing, see `narx::dataset`).
//!
//! - Delay states start at the closed loop's own equilibrium for the inputs
//!   at `fmi2ExitInitializationMode`, so the outputs are right from t = 0.
//! - a_wc is the network's output less the network's own fixed
//!   point for the current input. A chassis-fixed suspension under constant
//!   loads comes to rest, so the true a_wc is zero at every
//!   equilibrium; a network's small steady-state error, which a maneuver
//!   with little wheel motion (straight-line acceleration, braking) turns
//!   into a large nMAE, is removed while its dynamics stay. The fixed point
//!   is followed by two warm-started Newton steps per sample.
//! - `in_envelope` is false while any input lies outside the range the
//!   networks saw in training or the inputs together fall into a cell of
//!   the 7-D input grid the training data never visited (`narx::novelty`);
//!   each excursion logs one advisory.
//! - A right corner (`"side": "right"` in `resources/suspension.json`) runs
//!   the left corner's networks on the mirror image of its inputs and
//!   reports the mirror image of their outputs (`interface::MIRROR_INPUTS`,
//!   `MIRROR_OUTPUTS`): everything inside the instance, the networks, the
//!   kinematics of the left geometry, the rack and the envelope, is the
//!   left corner's, so a right instance on mirrored inputs is the left one
//!   mirrored to the bit. A corner with `"steered": false` sees `s_rack` = 0
//!   whatever it is given.

use std::path::Path;
use std::sync::Arc;

use nalgebra::Vector3;

use super::closed_loop::ClosedLoop;
use super::novelty::InputCells;
use super::pose::{Drive, PoseMap};
use super::weights::load_model;
use crate::fmi::model::{
    concat, Causality, Initial, Kind, Model, ModelError, Resource, Unit, VarType, Variability,
    Variable, Warning,
};
use crate::interface::{
    chassis_outputs, input_slot, Side, CHASSIS_INPUTS, CHASSIS_OUTPUT_NAMES, HUB_INPUTS,
    HUB_INPUT_NAMES, INPUT_NAMES, SHARED_UNITS, VR_CHASSIS_OUTPUT0,
};
use crate::physics::fmu::{chassis_load_values, check_gravity, INPUT_STARTS};
use crate::physics::frame::ChassisMotion;
use crate::physics::Suspension;

/// The networks, in the order of [`NarxFmu::nets`].
const NETWORKS: [Network; 2] = [
    Network {
        file: "a_wc.json",
        // The 7-input network (hub loads + s_rack): it sees the steering that
        // moves the wheel centre, the thesis' step-steer failure
        // (weights/REPORT.md compares it with the 6-input thesis network).
        source: "weights/a_wc_s_rack.json",
        outputs: &["a_wc_x", "a_wc_y", "a_wc_z"],
        vr0: VR_A_WC,
        zero_at_rest: true,
    },
    Network {
        file: "q_lca.json",
        source: "weights/q_lca.json",
        outputs: &["q_lca"],
        vr0: VR_Q_LCA,
        zero_at_rest: false,
    },
];

/// A shipped network: its resource file and the outputs it must produce.
struct Network {
    file: &'static str,
    source: &'static str,
    outputs: &'static [&'static str],
    vr0: u32,
    /// The physics output is zero at every equilibrium (a rate of the
    /// chassis-fixed suspension), so the network's own fixed point for the
    /// current input is subtracted.
    zero_at_rest: bool,
}

/// The suspension whose kinematics map q_lca to the pose outputs.
const SUSPENSION_FILE: &str = "suspension.json";
/// The input-grid cells the training data visited (`narx::novelty`).
const ENVELOPE_FILE: &str = "envelope.json";

/// Every FMU input: the hub loads and rack command, then the chassis motion.
const N_INPUTS: usize = INPUT_NAMES.len();
/// The hub inputs the networks and the envelope grid are trained on.
const N_HUB: usize = HUB_INPUTS.len();
const SLOT_F_WC_Z: usize = 2;
const SLOT_S_RACK: usize = 6;
const N_CHASSIS_OUTPUTS: usize = CHASSIS_OUTPUT_NAMES.len();
const VR_A_WC: u32 = 7;
const VR_F_LCAS: u32 = 10;
const VR_V_WC: u32 = 13;
const VR_R_WC: u32 = 16;
const VR_Q_LCA: u32 = 19;
/// Real outputs a_wc .. camber, value references 7..=22 as in WishbonePhysics.
const N_OUTPUTS: usize = 16;
/// Boolean value reference of `in_envelope`.
const VR_IN_ENVELOPE: u32 = 0;

/// The discrete outputs depend on the inputs at the sample instant: the
/// networks have a delay-0 input tap, and the chassis motion reaches them
/// as a hub load.
const INPUTS: &[&str] = &INPUT_NAMES;

const fn discrete(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable::output(name, vr, unit, Variability::Discrete, description, INPUTS)
}

/// The chassis-fixed table's Reals (value references 0..=22), the chassis
/// motion and the loads on the chassis (34..=66, as in WishbonePhysics),
/// then the Boolean `in_envelope`: the Real outputs in value-reference
/// order, as importers list them, before the Boolean.
const VARIABLES: [Variable; 57] = concat(
    concat::<Variable, 23, 9, 32>(SUSPENSION_VARIABLES, CHASSIS_INPUTS),
    concat::<Variable, 24, 1, 25>(
        chassis_outputs(Variability::Discrete, INPUTS, INPUTS),
        [IN_ENVELOPE],
    ),
);

const SUSPENSION_VARIABLES: [Variable; 23] = concat(
    HUB_INPUTS,
    [
        discrete("a_wc_x", VR_A_WC, "m/s2", "Acceleration of the wheel centre, chassis frame x (a_wc network projected onto the mechanism's motion)"),
        discrete("a_wc_y", VR_A_WC + 1, "m/s2", "Acceleration of the wheel centre, chassis frame y (a_wc network projected onto the mechanism's motion)"),
        discrete("a_wc_z", VR_A_WC + 2, "m/s2", "Acceleration of the wheel centre, chassis frame z (a_wc network projected onto the mechanism's motion)"),
        discrete("F_lcas_x", VR_F_LCAS, "N", "Force of the spring/damper on the lower control arm, chassis frame x (strut law on the q_lca network's strut motion)"),
        discrete("F_lcas_y", VR_F_LCAS + 1, "N", "Force of the spring/damper on the lower control arm, chassis frame y (strut law on the q_lca network's strut motion)"),
        discrete("F_lcas_z", VR_F_LCAS + 2, "N", "Force of the spring/damper on the lower control arm, chassis frame z (strut law on the q_lca network's strut motion)"),
        discrete("v_wc_x", VR_V_WC, "m/s", "Velocity of the wheel centre, chassis frame x (q_lca network's rate through the exact kinematics)"),
        discrete("v_wc_y", VR_V_WC + 1, "m/s", "Velocity of the wheel centre, chassis frame y (q_lca network's rate through the exact kinematics)"),
        discrete("v_wc_z", VR_V_WC + 2, "m/s", "Velocity of the wheel centre, chassis frame z (q_lca network's rate through the exact kinematics)"),
        discrete("r_wc_x", VR_R_WC, "m", "Wheel-centre position, chassis frame x (design 0; q_lca network through the exact kinematics)"),
        discrete("r_wc_y", VR_R_WC + 1, "m", "Wheel-centre position, chassis frame y (design 0.6061; q_lca network through the exact kinematics)"),
        discrete("r_wc_z", VR_R_WC + 2, "m", "Wheel-centre position, chassis frame z (design 0.1999; q_lca network through the exact kinematics)"),
        discrete("q_lca", VR_Q_LCA, "rad", "Lower-control-arm rotation from design, positive in bump (NARX q_lca network)"),
        discrete("l_sd", VR_Q_LCA + 1, "m", "Spring/damper length (q_lca network through the exact kinematics)"),
        discrete("toe", VR_Q_LCA + 2, "rad", "Toe-in, positive when the front of the wheel points inboard (q_lca network through the exact kinematics)"),
        discrete("camber", VR_Q_LCA + 3, "rad", "Camber, negative when the top of the wheel leans inboard (q_lca network through the exact kinematics)"),
    ],
);

const IN_ENVELOPE: Variable = Variable {
            name: "in_envelope",
            vr: VR_IN_ENVELOPE,
            ty: VarType::Boolean,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(Initial::Calculated),
            start: None,
            unit: None,
            description: "False while any input the networks see (the hub inputs, the chassis motion's load included) lies outside the range seen in training, or their combination is unlike the training data (a 7-D grid of visited cells): the outputs are extrapolated",
            dependencies: Some(INPUTS),
            derivative_of: None,
        };

/// Which chassis-motion inputs reach the networks (as the load they put on
/// the mechanism, `PoseMap::chassis_load`). The FMU passes them all; the
/// others are the ablation's rows (weights/REPORT.md). The loads on the
/// chassis always see the whole motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ChassisChannels {
    /// None: the networks see the hub inputs alone, as on a resting chassis.
    None,
    /// `f_ch_z` alone (heave), the rest at rest.
    Heave,
    /// All nine.
    #[default]
    All,
}

impl ChassisChannels {
    /// The part of the chassis motion `cm` these channels pass; the rest
    /// as on a chassis at rest under `gravity`.
    fn pass(self, cm: ChassisMotion, gravity: Vector3<f64>) -> ChassisMotion {
        let rest = ChassisMotion::at_rest(gravity);
        match self {
            ChassisChannels::None => rest,
            ChassisChannels::Heave => ChassisMotion {
                f: Vector3::new(rest.f.x, rest.f.y, cm.f.z),
                ..rest
            },
            ChassisChannels::All => cm,
        }
    }
}

/// The chassis motion among the FMU inputs (`INPUT_NAMES` order).
fn chassis_motion(u: &[f64; N_INPUTS]) -> ChassisMotion {
    ChassisMotion::from_array(u[N_HUB..].try_into().expect("nine chassis inputs"))
}

/// One network in closed loop with the FMU inputs it reads.
#[derive(Debug, Clone)]
struct Net {
    closed_loop: ClosedLoop,
    /// FMU input index of each network input, in the network's order.
    input_index: [usize; N_INPUTS],
    n_inputs: usize,
    /// Training range of each network input, physical units.
    min: [f64; N_INPUTS],
    max: [f64; N_INPUTS],
    /// Scratch for the network's input vector (no allocation per step).
    u: [f64; N_INPUTS],
    /// Where its outputs sit in [`NarxFmu::outputs`].
    offset: usize,
    n_outputs: usize,
    zero_at_rest: bool,
}

impl Net {
    fn load(resources: &Path, spec: &Network) -> Result<Net, ModelError> {
        let path = resources.join(spec.file);
        let model = load_model(&path).map_err(|e| ModelError::Resource(e.to_string()))?;
        let fault = |what: String| ModelError::Resource(format!("{}: {what}", path.display()));
        if model.output_names != spec.outputs {
            return Err(fault(format!(
                "outputs are [{}], this FMU needs [{}]",
                model.output_names.join(", "),
                spec.outputs.join(", ")
            )));
        }
        let mut input_index = [0; N_INPUTS];
        for (slot, name) in input_index.iter_mut().zip(&model.input_names) {
            *slot = INPUT_NAMES
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| fault(format!("input `{name}` is not an FMU input")))?;
        }
        let n_inputs = model.input_names.len();
        let mut min = [0.0; N_INPUTS];
        let mut max = [0.0; N_INPUTS];
        min[..n_inputs].copy_from_slice(&model.input_envelope.min);
        max[..n_inputs].copy_from_slice(&model.input_envelope.max);
        Ok(Net {
            closed_loop: model.closed_loop(),
            input_index,
            n_inputs,
            min,
            max,
            u: [0.0; N_INPUTS],
            offset: (spec.vr0 - VR_A_WC) as usize,
            n_outputs: spec.outputs.len(),
            zero_at_rest: spec.zero_at_rest,
        })
    }

    /// Gather this network's inputs from the FMU inputs.
    fn gather(&mut self, inputs: &[f64; N_INPUTS]) {
        for (u, &i) in self.u.iter_mut().zip(&self.input_index[..self.n_inputs]) {
            *u = inputs[i];
        }
    }

    /// The FMU input index of the first input outside the training range.
    fn excursion(&self, inputs: &[f64; N_INPUTS]) -> Option<usize> {
        (0..self.n_inputs)
            .map(|j| (self.input_index[j], j))
            .find(|&(i, j)| !(self.min[j]..=self.max[j]).contains(&inputs[i]))
            .map(|(i, _)| i)
    }
}

/// The NARX FMU instance.
#[derive(Debug, Clone)]
pub struct NarxFmu {
    nets: [Net; 2],
    /// The rack actuator and the kinematics that turn q_lca into r_wc,
    /// l_sd, toe and camber.
    pose: PoseMap,
    /// Which combinations of inputs the training data visited (shared:
    /// FMU states clone the instance, and the grid is 256 KiB).
    cells: Arc<InputCells>,
    /// The corner the instance reports; inside it is the left one.
    side: Side,
    /// The chassis motion the networks see.
    channels: ChassisChannels,
    /// False: `s_rack` is ignored (a toe link fixed to the chassis).
    steered: bool,
    /// F_wc [N], M_wc [N m] in frame C, s_rack [m], f_ch [m/s2], w_ch
    /// [rad/s], dw_ch [rad/s2], as set (this side's; `INPUT_NAMES`).
    inputs: [f64; N_INPUTS],
    /// a_wc [m/s2], F_lcas [N], v_wc [m/s], r_wc [m], q_lca [rad], l_sd
    /// [m], toe and camber [rad], in value-reference order, of the left
    /// corner (`get_real` mirrors them for a right one).
    outputs: [f64; N_OUTPUTS],
    /// The loads on the chassis (`CHASSIS_OUTPUT_NAMES`), the left
    /// corner's.
    chassis: [f64; N_CHASSIS_OUTPUTS],
    in_envelope: bool,
    /// An excursion began at the last step and is not yet logged.
    pending_warning: Option<Warning>,
}

/// Newton steps per sample that follow the fixed point of the a_wc
/// network. From the last sample's fixed point Newton converges
/// quadratically, so one step leaves an error second order in 1 ms of
/// input change and a second squares it again: on the load sweep of
/// `tests/narx_fmu.rs` one step left 1.35e-5 m/s2 with the best-of-50
/// a_wc network (1.2e-6 with the earlier best-of-3), two leave 2.0e-10
/// (the figure that test prints); the error does not accumulate.
const REST_NEWTON_STEPS: usize = 2;

impl NarxFmu {
    /// Load and validate the networks and the suspension from a
    /// `resources/` directory.
    pub fn load(resources: &Path) -> Result<NarxFmu, ModelError> {
        let nets = [
            Net::load(resources, &NETWORKS[0])?,
            Net::load(resources, &NETWORKS[1])?,
        ];
        let path = resources.join(SUSPENSION_FILE);
        let file = Suspension::from_file(&path).map_err(|e| ModelError::Resource(e.to_string()))?;
        check_gravity(&file, &path)?;
        let side = file.side;
        // The kinematics of the file's own (left) corner: the outputs are
        // mirrored afterwards, exactly.
        let susp = file
            .on_side(Side::Left)
            .map_err(|e| ModelError::Resource(e.to_string()))?;
        let cells = InputCells::load(&resources.join(ENVELOPE_FILE))
            .map(Arc::new)
            .map_err(ModelError::Resource)?;
        Ok(NarxFmu {
            nets,
            side,
            channels: ChassisChannels::All,
            steered: susp.steered,
            pose: PoseMap::new(susp),
            cells,
            inputs: INPUT_STARTS,
            outputs: [0.0; N_OUTPUTS],
            chassis: [0.0; N_CHASSIS_OUTPUTS],
            in_envelope: true,
            pending_warning: None,
        })
    }

    /// This instance with only `channels` of the chassis motion reaching
    /// the networks (the ablation of weights/REPORT.md).
    pub fn with_chassis_channels(mut self, channels: ChassisChannels) -> Self {
        self.channels = channels;
        self
    }

    /// The inputs as the left corner inside sees them: mirrored for a right
    /// corner, `s_rack` zeroed for one that is not steered.
    fn left_inputs(&self) -> [f64; N_INPUTS] {
        let mut u = self.side.to_left_inputs(&self.inputs);
        if !self.steered {
            u[SLOT_S_RACK] = 0.0;
        }
        u
    }

    /// The left corner's inputs as the networks see them: the chassis
    /// motion's generalized force added to `F_wc_z` (`PoseMap::chassis_load`).
    fn network_inputs(&self, u: &[f64; N_INPUTS]) -> [f64; N_INPUTS] {
        let mut seen = *u;
        let cm = self.channels.pass(chassis_motion(u), self.pose.gravity());
        seen[SLOT_F_WC_Z] += self.pose.chassis_load(&cm);
        seen
    }

    /// F_lcas, v_wc, r_wc, l_sd, toe and camber from the q_lca network's
    /// output, its rate and the rack state, and a_wc from the a_wc
    /// network's output projected onto the mechanism's accelerations; the
    /// angle then joins the history for the next sample's rate.
    fn update_pose(&mut self, u: &[f64; N_INPUTS]) -> Result<(), ModelError> {
        let slot = |vr: u32| (vr - VR_A_WC) as usize;
        let q = self.outputs[slot(VR_Q_LCA)];
        let a_net = [self.outputs[0], self.outputs[1], self.outputs[2]];
        let drive = Drive {
            force: Vector3::new(u[0], u[1], u[2]),
            moment: Vector3::new(u[3], u[4], u[5]),
            chassis: chassis_motion(u),
        };
        let y = self
            .pose
            .outputs(q, a_net, u[SLOT_S_RACK], &drive)
            .map_err(|e| ModelError::Step(format!("pose from q_lca = {q} rad: {}", e.0)))?;
        self.chassis = chassis_load_values(&y.chassis);
        self.outputs[slot(VR_A_WC)..slot(VR_A_WC) + 3].copy_from_slice(&y.a_wc);
        self.outputs[slot(VR_F_LCAS)..slot(VR_F_LCAS) + 3].copy_from_slice(&y.f_lcas);
        self.outputs[slot(VR_V_WC)..slot(VR_V_WC) + 3].copy_from_slice(&y.v_wc);
        self.outputs[slot(VR_R_WC)..slot(VR_R_WC) + 3].copy_from_slice(&y.pose[..3]);
        self.outputs[slot(VR_Q_LCA)..slot(VR_Q_LCA) + 4].copy_from_slice(&y.pose[3..]);
        self.pose.advance(&y);
        Ok(())
    }

    /// `in_envelope`: every input `u` the networks see (the left corner's,
    /// with the chassis motion's load) within its training range and the
    /// combination in a grid cell the training data visited; one advisory
    /// per excursion, with the values the networks see in this corner's
    /// signs (the mirror is its own inverse).
    fn update_envelope(&mut self, u: &[f64; N_INPUTS]) {
        let excursion = self.nets.iter().find_map(|n| n.excursion(u));
        let hub: [f64; N_HUB] = u[..N_HUB].try_into().expect("hub inputs");
        let shown = |u: &[f64; N_INPUTS]| self.side.to_left_inputs(u);
        let warning = match excursion {
            Some(i) => Some(Warning::OutsideEnvelope {
                name: INPUT_NAMES[i],
                value: shown(u)[i],
            }),
            None if !self.cells.contains(&hub) => Some(Warning::NovelCombination {
                names: &HUB_INPUT_NAMES,
                values: shown(u)[..N_HUB].try_into().expect("hub inputs"),
            }),
            None => None,
        };
        if self.in_envelope {
            self.pending_warning = warning;
        }
        self.in_envelope = warning.is_none();
    }
}

impl Model for NarxFmu {
    const MODEL_IDENTIFIER: &'static str = "WishboneNarx";
    const DESCRIPTION: &'static str =
        "Closed-loop NARX surrogate of the front-left double-wishbone \
        suspension on a moving chassis, with the inputs and outputs of WishbonePhysics: one network for the \
        wheel-centre acceleration a_wc and one for the LCA angle q_lca, trained with \
        Bayesian-regularised Levenberg-Marquardt on the physics model (WishbonePhysics); r_wc, \
        l_sd, toe and camber from q_lca and the rack travel through the exact kinematics, v_wc from \
        its rate, the strut force on the lower control arm F_lcas from the spring/damper/stop law, \
        the wrench on the chassis and the joint reactions from the bodies' Newton-Euler equations at \
        that state; the chassis motion reaches the networks as the hub load with its generalized \
        force. Sampled at 1 ms; delay states start at the network equilibrium for the initial inputs. \
        Weights from resources/a_wc.json and resources/q_lca.json, geometry from \
        resources/suspension.json.";
    const KIND: Kind = Kind::Sampled;
    const VARIABLES: &'static [Variable] = &VARIABLES;
    const UNITS: &'static [Unit] = &SHARED_UNITS;
    const RESOURCES: &'static [Resource] = &[
        Resource {
            name: NETWORKS[0].file,
            source: NETWORKS[0].source,
        },
        Resource {
            name: NETWORKS[1].file,
            source: NETWORKS[1].source,
        },
        Resource {
            name: SUSPENSION_FILE,
            source: "src/physics/suspension.json",
        },
        Resource {
            name: ENVELOPE_FILE,
            source: "weights/envelope.json",
        },
    ];
    /// 4: the chassis-motion inputs and the loads on the chassis; the a_wc
    /// and q_lca networks, each with its tracked fixed point, the rack and
    /// the last two LCA angles.
    const STATE_VERSION: u32 = 4;

    fn instantiate(resources: &Path) -> Result<Self, ModelError> {
        NarxFmu::load(resources)
    }

    fn reset(&mut self) {
        self.inputs = INPUT_STARTS;
        self.outputs = [0.0; N_OUTPUTS];
        self.chassis = [0.0; N_CHASSIS_OUTPUTS];
        self.in_envelope = true;
        self.pending_warning = None;
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        let slot = input_slot(vr).ok_or(ModelError::UnknownVr(vr))?;
        self.inputs[slot] = value;
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        if let Some(slot) = input_slot(vr) {
            return Ok(self.inputs[slot]);
        }
        let output = (vr as usize).wrapping_sub(VR_A_WC as usize);
        if let Some(&y) = self.outputs.get(output) {
            return Ok(self.side.from_left_output(output, y));
        }
        let load = (vr as usize).wrapping_sub(VR_CHASSIS_OUTPUT0 as usize);
        self.chassis
            .get(load)
            .map(|&y| self.side.from_left_chassis_load(load, y))
            .ok_or(ModelError::UnknownVr(vr))
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        match vr {
            VR_IN_ENVELOPE => Ok(self.in_envelope),
            _ => Err(ModelError::UnknownVr(vr)),
        }
    }

    fn initialize(&mut self) -> Result<(), ModelError> {
        let inputs = self.left_inputs();
        // The networks' equilibrium for the hub inputs, then again with
        // the chassis motion's load at that pose (an exact zero at rest).
        let mut seen = inputs;
        for _ in 0..2 {
            for net in &mut self.nets {
                net.gather(&seen);
                net.closed_loop
                    .reset_at_equilibrium(&net.u[..net.n_inputs])
                    .map_err(|e| ModelError::Step(format!("initialization: {e}")))?;
                let out = &mut self.outputs[net.offset..net.offset + net.n_outputs];
                if net.zero_at_rest {
                    out.fill(0.0);
                } else {
                    net.closed_loop.last_output(out);
                }
            }
            self.pose.reset(
                self.outputs[(VR_Q_LCA - VR_A_WC) as usize],
                inputs[SLOT_S_RACK],
            );
            seen = self.network_inputs(&inputs);
        }
        self.update_pose(&inputs)?;
        self.update_envelope(&seen);
        Ok(())
    }

    fn step(&mut self, _dt: f64) -> Result<(), ModelError> {
        let raw = self.left_inputs();
        let inputs = self.network_inputs(&raw);
        for net in &mut self.nets {
            net.gather(&inputs);
            let u = &net.u[..net.n_inputs];
            let out = &mut self.outputs[net.offset..net.offset + net.n_outputs];
            net.closed_loop.step(u, out);
            if net.zero_at_rest {
                let mut rest = [0.0; 3];
                net.closed_loop
                    .track_equilibrium(u, REST_NEWTON_STEPS, &mut rest);
                for (y, r) in out.iter_mut().zip(rest) {
                    *y -= r;
                }
            }
        }
        if let Some(i) = self.outputs.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::Step(format!(
                "network output {} is not finite",
                VARIABLES[N_HUB + i].name
            )));
        }
        self.pose.step_rack(raw[SLOT_S_RACK]);
        self.update_pose(&raw)?;
        self.update_envelope(&inputs);
        Ok(())
    }

    fn take_warning(&mut self) -> Option<Warning> {
        self.pending_warning.take()
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        let mut put = |x: f64| out.extend_from_slice(&x.to_le_bytes());
        self.inputs.iter().for_each(|&x| put(x));
        self.outputs.iter().for_each(|&x| put(x));
        self.chassis.iter().for_each(|&x| put(x));
        put(if self.in_envelope { 1.0 } else { 0.0 });
        self.pose.state().iter().for_each(|&x| put(x));
        for net in &self.nets {
            let state = net.closed_loop.state();
            put(state.len() as f64);
            state.iter().for_each(|&x| put(x));
            net.closed_loop
                .equilibrium_guess()
                .iter()
                .for_each(|&x| put(x));
        }
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let bad = |what: &str| ModelError::State(format!("WishboneNarx state: {what}"));
        if !bytes.len().is_multiple_of(8) {
            return Err(bad("length is not a whole number of f64 fields"));
        }
        let values: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|b| f64::from_le_bytes(b.try_into().expect("8-byte chunk")))
            .collect();
        let mut at = 0;
        let mut take = |n: usize| -> Result<&[f64], ModelError> {
            let s = values.get(at..at + n).ok_or_else(|| bad("truncated"))?;
            at += n;
            Ok(s)
        };
        let inputs: [f64; N_INPUTS] = take(N_INPUTS)?.try_into().expect("length checked");
        let outputs: [f64; N_OUTPUTS] = take(N_OUTPUTS)?.try_into().expect("length checked");
        let chassis: [f64; N_CHASSIS_OUTPUTS] =
            take(N_CHASSIS_OUTPUTS)?.try_into().expect("length checked");
        let in_envelope = take(1)?[0] != 0.0;
        let pose: [f64; 5] = take(5)?.try_into().expect("length checked");
        let mut next = self.nets.clone();
        for net in &mut next {
            let len = take(1)?[0];
            if len != net.closed_loop.state().len() as f64 {
                return Err(bad("delay-state length does not match these networks"));
            }
            net.closed_loop
                .set_state(take(len as usize)?)
                .map_err(|e| bad(&e))?;
            let rest = take(net.closed_loop.equilibrium_guess().len())?;
            if rest.iter().any(|v| !v.is_finite()) {
                return Err(bad("non-finite value"));
            }
            net.closed_loop.set_equilibrium_guess(rest);
        }
        if at != values.len() {
            return Err(bad("trailing bytes"));
        }
        if inputs
            .iter()
            .chain(&outputs)
            .chain(&chassis)
            .chain(&pose)
            .any(|v| !v.is_finite())
        {
            return Err(bad("non-finite value"));
        }
        self.pose.set_state(pose);
        self.inputs = inputs;
        self.outputs = outputs;
        self.chassis = chassis;
        self.in_envelope = in_envelope;
        self.nets = next;
        self.pending_warning = None;
        Ok(())
    }
}
