//! Physics reference model of the front-left double wishbone (PHYSICS.md,
//! formulation A): a rigid multibody model with the LCA angle as its one
//! generalized coordinate and the rack as a driven input, real-time capable.
//!
//! - [`params`]: the JSON suspension description and its validation.
//! - [`kinematics`]: loop closure, velocities and accelerations.
//! - [`dynamics`]: Kane's equation of motion, spring, damper, stops, rack.
//! - [`frame`]: the moving chassis frame and the transport of motions.
//! - [`integrator`]: the fixed 1 ms RK4 step.
//! - [`statics`]: static equilibrium.
//! - [`outputs`]: the FMU outputs from a state and inputs.
//! - [`fmu`]: `WishbonePhysics`, the [`crate::fmi::model::Model`] impl.
//! - [`reactions`]: the joint reactions and the wrench on the chassis.
//! - [`reference`](mod@reference): a maneuver table in, a targets table out.

pub mod dynamics;
pub mod error;
pub mod fmu;
pub mod frame;
pub mod integrator;
pub mod kinematics;
pub mod outputs;
pub mod params;
pub mod reactions;
pub mod reference;
pub mod statics;

pub use error::PhysicsError;
pub use params::Suspension;
