//! One `.fmu` archive, unzipped as an importer does, with the facts the
//! fuzzer needs from its `modelDescription.xml`: GUID, identifier, value
//! references by type, settable inputs and the number of continuous states.
//!
//! The XML is the packager's own output (one attribute layout), so a few
//! string scans read it; this is not a general XML reader.

use std::fs;
use std::path::{Path, PathBuf};

use crate::abi::{self, Api};

/// The FMI base types, as the XML names a variable's type element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone)]
pub struct Variable {
    pub vr: u32,
    pub ty: Type,
    pub causality: String,
}

pub struct Fmu {
    pub identifier: String,
    pub guid: String,
    pub variables: Vec<Variable>,
    /// Number of continuous states (`<Derivatives>` entries).
    pub nx: usize,
    /// `file://` URI of the unzipped `resources/`.
    pub resource_uri: String,
    pub api: Api,
}

impl Fmu {
    /// Unzip `archive` into `dir/<file stem>` and load its linux64 binary.
    pub fn open(archive: &Path, dir: &Path) -> Result<Fmu, String> {
        let stem = archive
            .file_stem()
            .ok_or_else(|| format!("{}: not a file", archive.display()))?;
        let root = dir.join(stem);
        let file = fs::File::open(archive).map_err(|e| format!("{}: {e}", archive.display()))?;
        zip::ZipArchive::new(file)
            .and_then(|mut z| z.extract(&root))
            .map_err(|e| format!("{}: {e}", archive.display()))?;
        let root = root
            .canonicalize()
            .map_err(|e| format!("{}: {e}", root.display()))?;
        let xml_path = root.join("modelDescription.xml");
        let xml =
            fs::read_to_string(&xml_path).map_err(|e| format!("{}: {e}", xml_path.display()))?;
        let identifier = attribute(&xml, "modelIdentifier")
            .ok_or_else(|| format!("{}: no modelIdentifier", xml_path.display()))?;
        let guid =
            attribute(&xml, "guid").ok_or_else(|| format!("{}: no guid", xml_path.display()))?;
        let so: PathBuf = root
            .join("binaries/linux64")
            .join(format!("{identifier}.so"));
        Ok(Fmu {
            variables: variables(&xml),
            nx: continuous_states(&xml),
            resource_uri: file_uri(&root.join("resources")),
            api: abi::load(&so)?,
            identifier,
            guid,
        })
    }

    pub fn vrs(&self, ty: Type) -> impl Iterator<Item = u32> + '_ {
        self.variables
            .iter()
            .filter(move |v| v.ty == ty)
            .map(|v| v.vr)
    }

    /// Real inputs, the variables a maneuver drives.
    pub fn real_inputs(&self) -> Vec<u32> {
        self.variables
            .iter()
            .filter(|v| v.ty == Type::Real && v.causality == "input")
            .map(|v| v.vr)
            .collect()
    }

    pub fn real_outputs(&self) -> Vec<u32> {
        self.variables
            .iter()
            .filter(|v| v.ty == Type::Real && v.causality == "output")
            .map(|v| v.vr)
            .collect()
    }
}

/// The value of the first `name="..."` in `text`.
fn attribute(text: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = text.find(&key)? + key.len();
    let len = text[start..].find('"')?;
    Some(text[start..start + len].to_owned())
}

fn variables(xml: &str) -> Vec<Variable> {
    xml.split("<ScalarVariable")
        .skip(1)
        .filter_map(|block| {
            let block = &block[..block.find("</ScalarVariable>")?];
            let ty = [
                ("<Real", Type::Real),
                ("<Integer", Type::Integer),
                ("<Boolean", Type::Boolean),
                ("<String", Type::String),
            ]
            .into_iter()
            .find(|(tag, _)| block.contains(tag))?
            .1;
            Some(Variable {
                vr: attribute(block, "valueReference")?.parse().ok()?,
                ty,
                causality: attribute(block, "causality").unwrap_or_else(|| "local".into()),
            })
        })
        .collect()
}

fn continuous_states(xml: &str) -> usize {
    xml.split_once("<Derivatives>")
        .and_then(|(_, rest)| rest.split_once("</Derivatives>"))
        .map_or(0, |(list, _)| list.matches("<Unknown").count())
}

/// `file:///...` with every byte outside RFC 3986's unreserved set and `/`
/// percent-encoded (a path with spaces stays a valid URI).
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<fmiModelDescription guid="{g}" x="1">
  <ModelExchange modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="0" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure><Derivatives><Unknown index="1"/><Unknown index="2"/></Derivatives></ModelStructure>"#;

    #[test]
    fn the_packagers_xml_gives_guid_variables_and_state_count() {
        assert_eq!(attribute(XML, "guid").as_deref(), Some("{g}"));
        assert_eq!(attribute(XML, "modelIdentifier").as_deref(), Some("M"));
        let v = variables(XML);
        assert_eq!(
            (v[0].vr, v[0].ty, v[0].causality.as_str()),
            (3, Type::Real, "input")
        );
        assert_eq!((v[1].vr, v[1].ty), (0, Type::Boolean));
        assert_eq!(continuous_states(XML), 2);
    }

    #[test]
    fn a_path_with_spaces_becomes_a_percent_encoded_uri() {
        assert_eq!(file_uri(Path::new("/a b/r")), "file:///a%20b/r");
    }
}
