//! Errors of the physics model: bad parameter files, geometry that cannot
//! close, and maneuver tables that cannot be simulated.

use std::path::PathBuf;

/// Everything that can go wrong in `physics`; each message names the file,
/// the field, the row or the configuration that failed.
#[derive(Debug, thiserror::Error)]
pub enum PhysicsError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The JSON does not parse or a field is missing, unknown or mistyped.
    /// `field` is the dotted path to the value that failed (`spring.k_S`;
    /// for a missing or unknown field, the object that should or should not
    /// hold it), empty for a syntax error outside any field; serde's message
    /// names the line and the column.
    #[error("{origin}: {}{source}", field_prefix(field))]
    Parse {
        origin: String,
        field: String,
        source: serde_json::Error,
    },
    /// A field parses but its value is not physical.
    #[error("{origin}: `{field}`: {reason}")]
    Invalid {
        origin: String,
        field: String,
        reason: String,
    },
    /// The kinematic loop has no solution (or sits at a dead point) for the
    /// requested configuration.
    #[error("loop closure failed at phi = {phi} rad, s = {s} m: {reason}")]
    LoopClosure { phi: f64, s: f64, reason: String },
    /// No static equilibrium found for the given loads.
    #[error("no static equilibrium: {0}")]
    Equilibrium(String),
    /// A maneuver table that cannot be simulated.
    #[error("maneuver: {0}")]
    Maneuver(String),
}

/// "`a.b`: " for a field path, nothing for the document itself.
fn field_prefix(field: &str) -> String {
    if field.is_empty() {
        String::new()
    } else {
        format!("`{field}`: ")
    }
}
