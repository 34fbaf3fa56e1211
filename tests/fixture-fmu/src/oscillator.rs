//! A continuous spring-mass-damper (Kind::Continuous, states x and v).

use std::path::Path;

use serde::Deserialize;
use wishbone::fmi::model::{
    Causality, Initial, Kind, Model, ModelError, Resource, Unit, VarType, Variability, Variable,
};

use crate::params::{self, Bytes};

const FILE: &str = "oscillator.json";

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct OscillatorParams {
    /// [kg] mass
    m: f64,
    /// [N/m] spring rate
    k: f64,
    /// [N.s/m] damping
    c: f64,
}

/// `m x'' + c x' + k x = F`; Co-Simulation integrates it with one
/// classical Runge-Kutta step per sample, Model Exchange hands the
/// derivatives to the host's integrator.
#[derive(Debug, Clone)]
pub struct Oscillator {
    p: OscillatorParams,
    /// [N] force on the mass
    f: f64,
    /// [m] position
    x: f64,
    /// [m/s] velocity
    v: f64,
}

const VR_F: u32 = 0;
const VR_X: u32 = 1;
const VR_V: u32 = 2;
const VR_A: u32 = 3;
const VR_DER_X: u32 = 4;
const VR_DER_V: u32 = 5;
/// [m] start position (the table's start value of `x`)
const X0: f64 = 0.01;

/// A continuous Real with no start value; rows override what differs.
const fn real(
    name: &'static str,
    vr: u32,
    causality: Causality,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        start: None,
        unit: Some(unit),
        description,
        dependencies: None,
        derivative_of: None,
    }
}

impl Oscillator {
    /// [m/s2] acceleration at the current state and force.
    fn acceleration(&self, x: f64, v: f64) -> f64 {
        (self.f - self.p.k * x - self.p.c * v) / self.p.m
    }

    fn start_values(p: OscillatorParams) -> Self {
        Self {
            p,
            f: 0.0,
            x: X0,
            v: 0.0,
        }
    }
}

impl Model for Oscillator {
    const MODEL_IDENTIFIER: &'static str = "WishboneFixtureOscillator";
    const DESCRIPTION: &'static str = "Test fixture: spring-mass-damper m x'' + c x' + k x = F.";
    const KIND: Kind = Kind::Continuous { n_states: 2 };
    const VARIABLES: &'static [Variable] = &[
        Variable {
            initial: None,
            start: Some(0.0),
            ..real("F", VR_F, Causality::Input, "N", "force on the mass")
        },
        Variable {
            initial: Some(Initial::Exact),
            start: Some(X0),
            dependencies: Some(&["x"]),
            ..real("x", VR_X, Causality::Output, "m", "position")
        },
        Variable {
            initial: Some(Initial::Exact),
            start: Some(0.0),
            dependencies: Some(&["v"]),
            ..real("v", VR_V, Causality::Output, "m/s", "velocity")
        },
        Variable {
            dependencies: Some(&["F", "x", "v"]),
            ..real("a", VR_A, Causality::Output, "m/s2", "acceleration")
        },
        Variable {
            dependencies: Some(&["v"]),
            derivative_of: Some("x"),
            ..real(
                "der_x",
                VR_DER_X,
                Causality::Local,
                "m/s",
                "derivative of x",
            )
        },
        Variable {
            dependencies: Some(&["F", "x", "v"]),
            derivative_of: Some("v"),
            ..real(
                "der_v",
                VR_DER_V,
                Causality::Local,
                "m/s2",
                "derivative of v",
            )
        },
    ];
    const UNITS: &'static [Unit] = &[
        Unit {
            name: "N",
            kg: 1,
            m: 1,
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
    const RESOURCES: &'static [Resource] = &[Resource {
        name: FILE,
        source: "tests/fixture-fmu/resources/oscillator.json",
    }];
    const STATE_VERSION: u32 = 1;

    fn instantiate(resources: &Path) -> Result<Self, ModelError> {
        let p: OscillatorParams = params::read(resources, FILE)?;
        params::check(FILE, "m", p.m, 0.0, false, f64::MAX)?;
        params::check(FILE, "k", p.k, 0.0, false, f64::MAX)?;
        params::check(FILE, "c", p.c, 0.0, true, f64::MAX)?;
        Ok(Self::start_values(p))
    }

    fn reset(&mut self) {
        *self = Self::start_values(self.p);
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        match vr {
            VR_F => self.f = value,
            VR_X => self.x = value,
            VR_V => self.v = value,
            _ => return Err(ModelError::UnknownVr(vr)),
        }
        Ok(())
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        match vr {
            VR_F => Ok(self.f),
            VR_X => Ok(self.x),
            VR_V | VR_DER_X => Ok(self.v),
            VR_A | VR_DER_V => Ok(self.acceleration(self.x, self.v)),
            _ => Err(ModelError::UnknownVr(vr)),
        }
    }

    fn initialize(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn step(&mut self, h: f64) -> Result<(), ModelError> {
        let (x, v) = (self.x, self.v);
        let (k1x, k1v) = (v, self.acceleration(x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            self.acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            self.acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, self.acceleration(x + h * k3x, v + h * k3v));
        self.x = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        self.v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if self.x.is_finite() && self.v.is_finite() {
            Ok(())
        } else {
            Err(ModelError::Step(format!(
                "state diverged to x = {}, v = {}",
                self.x, self.v
            )))
        }
    }

    fn get_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.x, self.v]);
    }

    fn set_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        [self.x, self.v] = [x[0], x[1]];
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), ModelError> {
        dx.copy_from_slice(&[self.v, self.acceleration(self.x, self.v)]);
        Ok(())
    }

    fn serialize(&self, out: &mut Vec<u8>) {
        for v in [self.f, self.x, self.v] {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = Bytes(bytes);
        let (f, x, v) = (r.f64()?, r.f64()?, r.f64()?);
        r.finish()?;
        (self.f, self.x, self.v) = (f, x, v);
        Ok(())
    }
}
