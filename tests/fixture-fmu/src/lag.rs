//! A sampled first-order lag on six channels (Kind::Sampled).

use std::path::Path;

use serde::Deserialize;
use wishbone::fmi::model::{
    Causality, Initial, Kind, Model, ModelError, Resource, Unit, VarType, Variability, Variable,
    Warning,
};

use crate::params::{self, Bytes};

/// Number of channels.
const N: usize = 6;
const FILE: &str = "lag.json";

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct LagParams {
    /// [1] lag coefficient per sample, 0 < a <= 1 (stable, no overshoot)
    a: f64,
    /// [N] inputs beyond +-u_max are reported as outside the envelope
    u_max: f64,
}

/// `y_i(k+1) = y_i(k) + a (u_i(k) - y_i(k))` per channel, frozen while
/// `freeze` is true.
#[derive(Debug, Clone)]
pub struct Lag {
    p: LagParams,
    /// [N] inputs
    u: [f64; N],
    /// [N] outputs
    y: [f64; N],
    /// [N] initial output
    y_start: f64,
    freeze: bool,
    /// Which inputs were outside the envelope at the last step.
    outside: [bool; N],
    warning: Option<Warning>,
}

const U: [&str; N] = ["u_1", "u_2", "u_3", "u_4", "u_5", "u_6"];
const Y: [&str; N] = ["y_1", "y_2", "y_3", "y_4", "y_5", "y_6"];
const VR_Y: u32 = N as u32;
const VR_Y_START: u32 = 2 * N as u32;
const VR_FREEZE: u32 = 0;

const fn input(name: &'static str, vr: u32, description: &'static str) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        start: Some(0.0),
        unit: Some("N"),
        description,
        dependencies: None,
        derivative_of: None,
    }
}

const fn output(name: &'static str, vr: u32, description: &'static str) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        start: None,
        unit: Some("N"),
        description,
        // A sample-delayed output: no direct feedthrough from any input.
        dependencies: Some(&[]),
        derivative_of: None,
    }
}

impl Lag {
    fn start_values(p: LagParams) -> Self {
        Self {
            p,
            u: [0.0; N],
            y: [0.0; N],
            y_start: 0.0,
            freeze: false,
            outside: [false; N],
            warning: None,
        }
    }
}

impl Model for Lag {
    const MODEL_IDENTIFIER: &'static str = "WishboneFixtureLag";
    const DESCRIPTION: &'static str =
        "Test fixture: six-channel sampled first-order lag, y(k+1) = y(k) + a (u(k) - y(k)).";
    const KIND: Kind = Kind::Sampled;
    const VARIABLES: &'static [Variable] = &[
        input(U[0], 0, "input of channel 1"),
        input(U[1], 1, "input of channel 2"),
        input(U[2], 2, "input of channel 3"),
        input(U[3], 3, "input of channel 4"),
        input(U[4], 4, "input of channel 5"),
        input(U[5], 5, "input of channel 6"),
        output(Y[0], 6, "lagged channel 1"),
        output(Y[1], 7, "lagged channel 2"),
        output(Y[2], 8, "lagged channel 3"),
        output(Y[3], 9, "lagged channel 4"),
        output(Y[4], 10, "lagged channel 5"),
        output(Y[5], 11, "lagged channel 6"),
        Variable {
            name: "y_start",
            vr: VR_Y_START,
            ty: VarType::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start: Some(0.0),
            unit: Some("N"),
            description: "initial value of every output",
            dependencies: None,
            derivative_of: None,
        },
        Variable {
            name: "freeze",
            vr: VR_FREEZE,
            ty: VarType::Boolean,
            causality: Causality::Input,
            variability: Variability::Discrete,
            initial: None,
            start: Some(0.0),
            unit: None,
            description: "while true the outputs hold their values",
            dependencies: None,
            derivative_of: None,
        },
    ];
    const UNITS: &'static [Unit] = &[Unit {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
    }];
    const RESOURCES: &'static [Resource] = &[Resource {
        name: FILE,
        source: "tests/fixture-fmu/resources/lag.json",
    }];
    const STATE_VERSION: u32 = 1;

    fn instantiate(resources: &Path) -> Result<Self, ModelError> {
        let p: LagParams = params::read(resources, FILE)?;
        params::check(FILE, "a", p.a, 0.0, false, 1.0)?;
        params::check(FILE, "u_max", p.u_max, 0.0, false, f64::MAX)?;
        Ok(Self::start_values(p))
    }

    fn reset(&mut self) {
        *self = Self::start_values(self.p);
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        match vr {
            0..VR_Y => self.u[vr as usize] = value,
            VR_Y_START => self.y_start = value,
            _ => return Err(ModelError::UnknownVr(vr)),
        }
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match vr {
            0..VR_Y => Ok(self.u[vr as usize]),
            VR_Y..VR_Y_START => Ok(self.y[(vr - VR_Y) as usize]),
            VR_Y_START => Ok(self.y_start),
            _ => Err(ModelError::UnknownVr(vr)),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        match vr {
            VR_FREEZE => self.freeze = value,
            _ => return Err(ModelError::UnknownVr(vr)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        match vr {
            VR_FREEZE => Ok(self.freeze),
            _ => Err(ModelError::UnknownVr(vr)),
        }
    }

    fn initialize(&mut self) -> Result<(), ModelError> {
        self.y = [self.y_start; N];
        Ok(())
    }

    fn step(&mut self, _dt: f64) -> Result<(), ModelError> {
        let channels = self.u.iter().zip(self.y.iter_mut()).zip(&mut self.outside);
        for (((&u, y), was_outside), name) in channels.zip(U) {
            let outside = u.abs() > self.p.u_max;
            if outside && !*was_outside && self.warning.is_none() {
                self.warning = Some(Warning::OutsideEnvelope { name, value: u });
            }
            *was_outside = outside;
            if !self.freeze {
                *y += self.p.a * (u - *y);
            }
        }
        Ok(())
    }

    fn take_warning(&mut self) -> Option<Warning> {
        self.warning.take()
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        for v in self.u.iter().chain(&self.y).chain([&self.y_start]) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.push(u8::from(self.freeze));
        out.extend(self.outside.iter().map(|&b| u8::from(b)));
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = Bytes(bytes);
        let mut next = self.clone();
        for v in next.u.iter_mut().chain(next.y.iter_mut()) {
            *v = r.f64()?;
        }
        next.y_start = r.f64()?;
        next.freeze = r.bool()?;
        for o in &mut next.outside {
            *o = r.bool()?;
        }
        r.finish()?;
        next.warning = None;
        *self = next;
        Ok(())
    }
}
