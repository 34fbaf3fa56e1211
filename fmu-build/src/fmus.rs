//! The one list of FMUs the packager ships, and the test-only fixture.

use std::path::Path;

use wishbone::fmi::model::{Model, Resource};
use wishbone::fmi::xml::Table;

/// The prefix of the default build's identifiers (`WishboneNarx`,
/// `WishbonePhysics`); `--identifier` replaces it.
pub const DEFAULT_PREFIX: &str = "Wishbone";

/// One FMU: the cdylib crate that exports a model, and the model's table.
#[derive(Debug, Clone, Copy)]
pub struct Fmu {
    /// Cargo package whose `cdylib` exports the model's `fmi2*` functions.
    pub package: &'static str,
    /// What follows the prefix in the model identifier (`Narx` of
    /// `WishboneNarx`), so that one `--identifier` names every FMU of a
    /// user's model.
    pub suffix: &'static str,
    pub table: Table,
    pub resources: &'static [Resource],
    /// The model's own loading of a `resources/` directory
    /// ([`Model::instantiate`]): the packager runs it on the files it is
    /// about to zip, so a file the FMU would refuse at `fmi2Instantiate`
    /// is refused at packaging time, by the same code.
    pub load: fn(&Path) -> Result<(), String>,
}

fn load<M: Model>(resources: &Path) -> Result<(), String> {
    M::instantiate(resources)
        .map(drop)
        .map_err(|e| e.to_string())
}

/// `DEFAULT_PREFIX + suffix == identifier`, at compile time.
const fn is_default_identifier(identifier: &str, suffix: &str) -> bool {
    let (id, p, s) = (
        identifier.as_bytes(),
        DEFAULT_PREFIX.as_bytes(),
        suffix.as_bytes(),
    );
    if id.len() != p.len() + s.len() {
        return false;
    }
    let mut i = 0;
    while i < id.len() {
        let want = if i < p.len() { p[i] } else { s[i - p.len()] };
        if id[i] != want {
            return false;
        }
        i += 1;
    }
    true
}

impl Fmu {
    /// The FMU of model `M`, whose default identifier must be
    /// [`DEFAULT_PREFIX`] followed by `suffix` (checked at compile time, so
    /// the default build keeps `M::MODEL_IDENTIFIER`).
    pub const fn of<M: Model>(package: &'static str, suffix: &'static str) -> Fmu {
        assert!(
            is_default_identifier(M::MODEL_IDENTIFIER, suffix),
            "the model identifier must be DEFAULT_PREFIX + suffix"
        );
        Fmu {
            package,
            suffix,
            table: Table::of::<M>(),
            resources: M::RESOURCES,
            load: load::<M>,
        }
    }

    /// The model identifier of this FMU in a build with `prefix`.
    pub fn identifier(&self, prefix: &str) -> String {
        format!("{prefix}{}", self.suffix)
    }
}

/// The FMUs written to `target/fmu/` and whose XML is checked into
/// `modelDescription/`. Adding one is one line here,
/// `Fmu::of::<ModelType>("cargo-package-of-its-cdylib", "Suffix")`, plus
/// the crate in the workspace members.
pub const SHIPPED: &[Fmu] = &[
    Fmu::of::<wishbone::narx::fmu::NarxFmu>("wishbone-narx-fmu", "Narx"),
    Fmu::of::<wishbone::physics::fmu::PhysicsFmu>("wishbone-physics-fmu", "Physics"),
];

/// The test-only fixture (`tests/fixture-fmu`): packaged into
/// `target/fmu-fixture/` for the fmpy harness, never shipped.
pub const FIXTURE: &[Fmu] = &[Fmu::of::<wishbone_fixture_fmu::Lag>(
    "wishbone-fixture-fmu",
    "FixtureLag",
)];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_prefix_gives_the_models_own_identifiers() {
        for fmu in SHIPPED.iter().chain(FIXTURE) {
            assert_eq!(fmu.identifier(DEFAULT_PREFIX), fmu.table.identifier);
        }
        assert_eq!(SHIPPED[0].identifier("Acme"), "AcmeNarx");
        assert!(!is_default_identifier("WishboneNarx", "Nar"));
        assert!(!is_default_identifier("WishboneNarx", "Narz"));
    }
}
