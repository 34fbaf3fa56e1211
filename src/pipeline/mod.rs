//! What `wishbone pipeline` needs beyond the other commands: the record that
//! lets a stage be skipped when nothing it reads has changed
//! ([`manifest`]), and the training budgets ([`budget`]).
//!
//! The stages themselves are the other commands (`src/cli/`), run in
//! process; this module knows nothing of them, so it is tested alone.

pub mod budget;
pub mod manifest;
