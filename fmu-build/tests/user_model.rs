//! Packaging a user's model: its geometry, weights, identifier and side
//! give the resources, the names and a GUID derived from the content.
//! The binaries are stand-ins here (the cdylib is the same bytes under any
//! identifier); `tests/fmpy/test_user_model.py` runs a real one.

use std::path::{Path, PathBuf};

use fmu_build::fmus::{Fmu, SHIPPED};
use fmu_build::platform::Platform;
use fmu_build::{
    archive, checked_in_xml, describe, entries, workspace_root, Inputs, PackError, Side,
};
use sha2::{Digest, Sha256};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fmu-build-user-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn defaults() -> Inputs {
    Inputs::defaults(&workspace_root())
}

/// The shipped geometry with the spring's free length `l_0` [m], as `dir/name`.
fn geometry(dir: &Path, name: &str, l_0: f64) -> PathBuf {
    let text =
        std::fs::read_to_string(workspace_root().join("src/physics/suspension.json")).unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["spring"]["l_0"] = l_0.into();
    let path = dir.join(name);
    std::fs::write(&path, serde_json::to_string_pretty(&json).unwrap()).unwrap();
    path
}

fn guids(inputs: &Inputs) -> Vec<String> {
    SHIPPED
        .iter()
        .map(|f| match describe(&workspace_root(), f, inputs) {
            Ok(d) => d.identity.guid,
            Err(e) => panic!("{e}"),
        })
        .collect()
}

/// The archive of `fmu` from `inputs` with stand-in linux64 and win64 binaries.
fn zipped(fmu: &Fmu, inputs: &Inputs) -> Vec<u8> {
    let described = describe(&workspace_root(), fmu, inputs).expect("packages");
    let binaries = vec![
        (Platform::Linux64, b"\x7fELF stand-in".repeat(64)),
        (Platform::Win64, b"MZ stand-in".repeat(64)),
    ];
    archive::zip(&entries(fmu, &described, binaries)).expect("zip")
}

fn attribute(xml: &str, name: &str) -> Option<String> {
    let at = xml.find(&format!(" {name}=\""))? + name.len() + 3;
    Some(xml[at..at + xml[at..].find('"')?].to_owned())
}

#[test]
fn a_geometry_changed_by_one_millimetre_changes_both_guids() {
    let dir = scratch("l0");
    let a = geometry(&dir, "a.json", 0.400177);
    let b = geometry(&dir, "b.json", 0.401177);
    let moved = scratch("l0-moved").join("elsewhere.json");
    std::fs::copy(&a, &moved).unwrap();
    let with = |g: &PathBuf| {
        guids(&Inputs {
            geometry: g.clone(),
            ..defaults()
        })
    };
    let (ga, gb) = (with(&a), with(&b));
    for i in 0..SHIPPED.len() {
        assert_ne!(ga[i], gb[i], "{}", SHIPPED[i].table.identifier);
    }
    assert_ne!(ga[0], ga[1], "two models never share a GUID");
    // The file's bytes count, not where it lies.
    assert_eq!(with(&moved), ga);
}

#[test]
fn the_same_inputs_give_byte_identical_archives() {
    let dir = scratch("twice");
    let inputs = Inputs {
        geometry: geometry(&dir, "g.json", 0.401177),
        prefix: "Acme".into(),
        ..defaults()
    };
    for fmu in SHIPPED {
        let (one, two) = (zipped(fmu, &inputs), zipped(fmu, &inputs.clone()));
        assert_eq!(Sha256::digest(&one), Sha256::digest(&two), "{}", fmu.suffix);
    }
}

#[test]
fn the_default_builds_guid_is_the_checked_in_xmls() {
    let root = workspace_root();
    for (fmu, guid) in SHIPPED.iter().zip(guids(&defaults())) {
        let xml = std::fs::read_to_string(checked_in_xml(&root, fmu)).unwrap();
        assert_eq!(
            attribute(&xml, "guid"),
            Some(guid),
            "{}",
            fmu.table.identifier
        );
    }
    // --side left of a geometry without a side keeps its bytes and GUID.
    let left = Inputs {
        side: Some(Side::Left),
        ..defaults()
    };
    assert_eq!(guids(&left), guids(&defaults()));
}

#[test]
fn a_custom_identifier_names_the_binaries_the_xml_and_the_identity() {
    let inputs = Inputs {
        prefix: "Acme".into(),
        ..defaults()
    };
    let default_guids = guids(&defaults());
    for (fmu, default_guid) in SHIPPED.iter().zip(default_guids) {
        let id = format!("Acme{}", fmu.suffix);
        let described = describe(&workspace_root(), fmu, &inputs).expect("packages");
        assert_eq!(described.identity.model_identifier, id);
        assert_ne!(described.identity.guid, default_guid);
        let xml = &described.xml;
        assert_eq!(attribute(xml, "modelName").as_ref(), Some(&id));
        assert_eq!(attribute(xml, "modelIdentifier").as_ref(), Some(&id));
        assert_eq!(
            attribute(xml, "guid"),
            Some(described.identity.guid.clone())
        );
        let paths: Vec<String> = entries(
            fmu,
            &described,
            vec![(Platform::Linux64, vec![1]), (Platform::Win64, vec![2])],
        )
        .into_iter()
        .map(|e| e.path)
        .collect();
        for want in [
            format!("binaries/linux64/{id}.so"),
            format!("binaries/win64/{id}.dll"),
            "resources/identity.json".to_owned(),
        ] {
            assert!(paths.contains(&want), "{want} not in {paths:?}");
        }
        let identity = entries(fmu, &described, Vec::new())
            .into_iter()
            .find(|e| e.path == "resources/identity.json")
            .map(|e| String::from_utf8(e.bytes).unwrap());
        assert_eq!(identity, Some(described.identity.to_json()));
    }
    for bad in ["9", "Ac-me", "Ac me"] {
        let inputs = Inputs {
            prefix: bad.into(),
            ..defaults()
        };
        match describe(&workspace_root(), &SHIPPED[0], &inputs) {
            Err(e @ PackError::Identifier { .. }) => {
                assert!(
                    e.to_string().contains(&format!("--identifier {bad}")),
                    "{e}"
                )
            }
            other => panic!("{bad}: expected an identifier refusal, got {other:?}"),
        }
    }
}

/// The message of the first shipped FMU that refuses `inputs`.
fn refusal(inputs: &Inputs) -> String {
    SHIPPED
        .iter()
        .find_map(|f| describe(&workspace_root(), f, inputs).err())
        .map(|e| e.to_string())
        .unwrap_or_else(|| panic!("no FMU refused {inputs:?}"))
}

#[test]
fn a_missing_or_corrupt_geometry_is_refused_naming_the_file_and_the_fault() {
    let dir = scratch("bad-geometry");
    let missing = dir.join("nope.json");
    let m = refusal(&Inputs {
        geometry: missing.clone(),
        ..defaults()
    });
    assert!(
        m.contains(&missing.display().to_string()) && m.contains("is not a file"),
        "{m}"
    );

    let corrupt = dir.join("corrupt.json");
    std::fs::write(&corrupt, "{\"gravity\": 9.81, ").unwrap();
    let m = refusal(&Inputs {
        geometry: corrupt.clone(),
        ..defaults()
    });
    assert!(
        m.contains(&corrupt.display().to_string()) && m.contains("EOF while parsing"),
        "{m}"
    );

    let invalid = geometry(&dir, "negative.json", -0.4);
    for fmu in SHIPPED {
        let inputs = Inputs {
            geometry: invalid.clone(),
            ..defaults()
        };
        let m = describe(&workspace_root(), fmu, &inputs)
            .unwrap_err()
            .to_string();
        assert!(
            m.contains(&invalid.display().to_string()) && m.contains("l_0"),
            "{m}"
        );
    }
}

#[test]
fn missing_corrupt_or_wrong_weights_are_refused_naming_the_file() {
    let dir = scratch("bad-weights");
    let root = workspace_root();
    for f in ["a_wc_s_rack.json", "q_lca.json"] {
        std::fs::copy(root.join("weights").join(f), dir.join(f)).unwrap();
    }
    let narx = &SHIPPED[0];
    let inputs = Inputs {
        weights: dir.clone(),
        ..defaults()
    };
    let m = describe(&root, narx, &inputs).unwrap_err().to_string();
    let envelope = dir.join("envelope.json").display().to_string();
    assert!(m.contains(&envelope) && m.contains("is not a file"), "{m}");
    std::fs::copy(
        root.join("weights/envelope.json"),
        dir.join("envelope.json"),
    )
    .unwrap();
    assert_eq!(
        describe(&root, narx, &inputs).map(|d| d.identity.guid).ok(),
        Some(guids(&defaults())[0].clone()),
        "the same files from another directory are the same model"
    );

    let a_wc = dir.join("a_wc_s_rack.json");
    std::fs::write(&a_wc, "{\"format\": ").unwrap();
    let m = describe(&root, narx, &inputs).unwrap_err().to_string();
    assert!(
        m.contains(&a_wc.display().to_string()) && m.contains("EOF while parsing"),
        "{m}"
    );

    // A network of the wrong output, as a_wc.json.
    std::fs::copy(root.join("weights/q_lca.json"), &a_wc).unwrap();
    let m = describe(&root, narx, &inputs).unwrap_err().to_string();
    assert!(
        m.contains(&a_wc.display().to_string()) && m.contains("outputs are [q_lca]"),
        "{m}"
    );
}

#[test]
fn side_right_is_written_into_the_packaged_geometry() {
    let inputs = Inputs {
        side: Some(Side::Right),
        ..defaults()
    };
    for (fmu, default_guid) in SHIPPED.iter().zip(guids(&defaults())) {
        match describe(&workspace_root(), fmu, &inputs) {
            Ok(d) => {
                let geometry = d
                    .resources
                    .iter()
                    .find(|e| e.path == "resources/suspension.json")
                    .expect("geometry packaged");
                let json: serde_json::Value = serde_json::from_slice(&geometry.bytes).unwrap();
                assert_eq!(json["side"], "right");
                assert_ne!(d.identity.guid, default_guid);
            }
            // Until the model reads the optional `side` field, the packager
            // refuses a right-hand geometry rather than ship one the FMU rejects.
            Err(e @ PackError::Refused { .. }) => {
                assert!(e.to_string().contains("side"), "{e}")
            }
            Err(e) => panic!("{e}"),
        }
    }
}
