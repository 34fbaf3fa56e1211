//! Wishbone: a double-wishbone front suspension as a physics reference model
//! and as a closed-loop NARX surrogate, both exported as FMI 2.0 FMUs.
//!
//! - [`physics`]: the multibody reference model (ground truth).
//! - [`maneuvers`]: full-vehicle maneuver generator producing wheel-hub loads.
//! - [`excitation`]: identification signals over the whole hub-load envelope.
//! - [`generalization`]: an independent second hub-load source, never trained on.
//! - [`narx`]: the NARX network and its trainer (narxnet / trainbr / trainlm).
//! - [`fmi`]: the generic FMI 2.0 layer both FMUs stand on.
//! - [`data`]: the 1 kHz CSV files that connect the stages.
//! - [`import`]: training data from elsewhere (an ADAMS export, a rig)
//!   through a mapping file into that layout.
//! - [`pipeline`]: stage manifests and training budgets of `wishbone pipeline`.

pub mod data;
pub mod excitation;
pub mod fmi;
pub mod generalization;
pub mod import;
pub mod interface;
pub mod maneuvers;
pub mod narx;
pub mod physics;
pub mod pipeline;
