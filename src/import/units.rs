//! The units a mapping file may name, each with the SI unit of its
//! quantity and the factor to it. A fixed table, not a unit parser: an
//! export's unit either is one of these spellings or the import refuses
//! it, so a typo (`kn`, `Nmm`) cannot silently scale a signal by 1000.

use serde::{Deserialize, Deserializer};

use crate::fmi::model::{Causality, Model};
use crate::physics::fmu::PhysicsFmu;

/// Pound-force [N] (0.45359237 kg x 9.80665 m/s2, exact by definition).
const LBF: f64 = 4.448_221_615_260_5;
/// Inch [m], exact by definition.
const INCH: f64 = 0.0254;
/// Standard gravity [m/s2], exact by definition.
const G: f64 = 9.806_65;

/// (spelling, SI unit of its quantity, factor to that SI unit). The SI
/// names are the FMUs' unit names (`crate::interface::SHARED_UNITS`).
pub const UNITS: [(&str, &str, f64); 25] = [
    ("s", "s", 1.0),
    ("ms", "s", 1e-3),
    ("N", "N", 1.0),
    ("kN", "N", 1e3),
    ("lbf", "N", LBF),
    ("N.m", "N.m", 1.0),
    ("N.mm", "N.m", 1e-3),
    ("kN.m", "N.m", 1e3),
    ("lbf.in", "N.m", LBF * INCH),
    ("lbf.ft", "N.m", LBF * 12.0 * INCH),
    ("m", "m", 1.0),
    ("cm", "m", 1e-2),
    ("mm", "m", 1e-3),
    ("in", "m", INCH),
    ("m/s", "m/s", 1.0),
    ("mm/s", "m/s", 1e-3),
    ("km/h", "m/s", 1.0 / 3.6),
    ("in/s", "m/s", INCH),
    ("m/s2", "m/s2", 1.0),
    ("mm/s2", "m/s2", 1e-3),
    ("in/s2", "m/s2", INCH),
    ("g", "m/s2", G),
    ("rad", "rad", 1.0),
    ("mrad", "rad", 1e-3),
    ("deg", "rad", std::f64::consts::PI / 180.0),
];

/// A known unit. Deserialized from its spelling, so an unknown unit in a
/// mapping file is refused by the JSON reader with its line and column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    /// The SI unit of the quantity, e.g. `N` for `kN`.
    pub si: &'static str,
    /// Multiply a value in this unit by `factor` to get it in `si`.
    pub factor: f64,
}

impl TryFrom<String> for Unit {
    type Error = String;

    fn try_from(name: String) -> Result<Self, String> {
        UNITS
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|&(name, si, factor)| Unit { name, si, factor })
            .ok_or_else(|| {
                let known: Vec<&str> = UNITS.iter().map(|u| u.0).collect();
                format!("unknown unit `{name}` (known: {})", known.join(", "))
            })
    }
}

impl<'de> Deserialize<'de> for Unit {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Unit::try_from(String::deserialize(d)?).map_err(serde::de::Error::custom)
    }
}

/// The units of one quantity, for an error message: `kN, lbf, N`.
pub fn units_of(si: &str) -> String {
    let names: Vec<&str> = UNITS.iter().filter(|u| u.1 == si).map(|u| u.0).collect();
    names.join(", ")
}

/// The SI unit of one of our columns: `s` for `time`, else the unit the
/// physics FMU declares for that input or output, so the map and the FMUs
/// cannot disagree. `None` for a name that is neither.
pub fn si_unit_of(column: &str) -> Option<&'static str> {
    if column == "time" {
        return Some("s");
    }
    PhysicsFmu::VARIABLES
        .iter()
        .find(|v| v.name == column && matches!(v.causality, Causality::Input | Causality::Output))
        .and_then(|v| v.unit)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interface::HUB_INPUT_NAMES;
    use crate::physics::outputs::OUTPUT_NAMES;

    #[test]
    fn every_column_of_ours_has_an_si_unit_in_the_table() {
        for name in HUB_INPUT_NAMES.iter().chain(&OUTPUT_NAMES) {
            let si = si_unit_of(name).unwrap_or_else(|| panic!("{name}"));
            assert!(
                UNITS.iter().any(|u| u.1 == si && u.2 == 1.0),
                "{name}: {si}"
            );
        }
        assert_eq!(si_unit_of("k_S"), None);
        assert_eq!(si_unit_of("phi"), None);
    }

    #[test]
    fn spellings_are_unique_and_factors_exact() {
        for (i, u) in UNITS.iter().enumerate() {
            assert!(UNITS[..i].iter().all(|v| v.0 != u.0), "{}", u.0);
        }
        let u = |n: &str| Unit::try_from(n.to_string()).unwrap().factor;
        assert_eq!(u("lbf"), 4.4482216152605);
        assert!((u("lbf.ft") - 1.3558179483314004).abs() < 1e-15);
        assert!((u("deg") * 180.0 - std::f64::consts::PI).abs() < 1e-15);
        let e = Unit::try_from("kip".to_string()).unwrap_err();
        assert!(e.contains("unknown unit `kip`") && e.contains("kN"), "{e}");
    }
}
