//! The NARX surrogate: network, normalisation, training and evaluation, as
//! MATLAB `narxnet` + `trainbr` / `trainlm` (thesis chapters 4–5,
//! `design/NARX.md`), and the allocation-free closed-loop stepper the FMU
//! runs.
//!
//! Not here: reading maneuver files (`crate::data`), the FMI layer.
//!
//! - [`network`]: architecture, parameter layout, open/closed-loop simulation.
//! - [`mapminmax`]: normalisation to [-1, 1].
//! - [`jacobian`], [`gram`], [`rtrl`]: normal equations, feed-forward and
//!   RTRL sensitivities.
//! - [`train`]: trainbr / trainlm.
//! - [`init`], [`division`], [`procedure`]: the thesis training procedure.
//! - [`metrics`]: MSE, nMAE, R2.
//! - [`dataset`]: training signals from the maneuver and target files.
//! - [`fmu`]: `WishboneNarx`, both networks as an FMU model.
//! - [`model`], [`closed_loop`], [`weights`]: the trained model, its
//!   stepper and its JSON file; [`equilibrium`]: the closed loop's fixed
//!   point with the inputs held.
//! - [`search`]: hyperparameter grid search.
//! - [`settling`]: the step-settling check that screens closed-loop
//!   networks for spurious limit cycles.
//! - [`synthetic`]: systems with known equations for validation and benches.

pub mod closed_loop;
pub mod dataset;
pub mod division;
pub mod equilibrium;
pub mod fmu;
pub mod gram;
pub mod init;
pub mod jacobian;
pub mod mapminmax;
pub mod metrics;
pub mod model;
pub mod network;
pub mod novelty;
pub mod pose;
pub mod procedure;
pub mod rtrl;
pub mod search;
pub mod settling;
pub mod synthetic;

pub mod train;
pub mod weights;
