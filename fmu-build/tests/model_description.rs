//! The checked-in `modelDescription/*.xml` and README tables are what the
//! variable tables generate, byte for byte; packaging refuses bad input.

use fmu_build::archive;
use fmu_build::fmus::{Fmu, FIXTURE, SHIPPED};
use fmu_build::platform::Platform;
use fmu_build::{check_checked_in, describe, entries, workspace_root, Inputs, PackError};
use wishbone::fmi::model::Resource;

fn defaults() -> Inputs {
    Inputs::defaults(&workspace_root())
}

#[test]
fn regenerating_gives_the_checked_in_bytes_for_every_shipped_model() {
    let problems = check_checked_in(&workspace_root(), SHIPPED);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn every_model_in_the_lists_passes_check_model() {
    for fmu in SHIPPED.iter().chain(FIXTURE) {
        assert_eq!(
            wishbone::fmi::xml::check(&fmu.table),
            Ok(()),
            "{}",
            fmu.table.identifier
        );
    }
}

#[test]
fn fixture_archive_is_byte_reproducible() {
    let root = workspace_root();
    for fmu in FIXTURE {
        let library = b"\x7fELF stand-in for the cdylib".repeat(64);
        let zip = |_| {
            let described = describe(&root, fmu, &defaults()).expect("fixture resources present");
            let binaries = vec![(Platform::Linux64, library.clone())];
            archive::zip(&entries(fmu, &described, binaries)).expect("zip")
        };
        assert_eq!(zip(1), zip(2), "{}", fmu.table.identifier);
    }
}

#[test]
fn missing_resource_is_refused_naming_the_file() {
    let Some(fixture) = FIXTURE.first() else {
        return;
    };
    const MISSING: &[Resource] = &[Resource {
        name: "weights.json",
        source: "weights/does-not-exist.json",
    }];
    let fmu = Fmu {
        resources: MISSING,
        ..*fixture
    };
    match describe(&workspace_root(), &fmu, &defaults()) {
        Err(e @ PackError::MissingResource { .. }) => {
            let message = e.to_string();
            assert!(
                message.contains("weights.json") && message.contains("does-not-exist.json"),
                "{message}"
            );
        }
        other => panic!("expected a missing-resource refusal, got {other:?}"),
    }
}

#[test]
fn resource_name_with_a_path_is_refused() {
    let Some(fixture) = FIXTURE.first() else {
        return;
    };
    const NESTED: &[Resource] = &[Resource {
        name: "../escape.json",
        source: "Cargo.toml",
    }];
    let fmu = Fmu {
        resources: NESTED,
        ..*fixture
    };
    assert!(matches!(
        describe(&workspace_root(), &fmu, &defaults()),
        Err(PackError::ResourceName { .. })
    ));
    const IDENTITY: &[Resource] = &[Resource {
        name: "identity.json",
        source: "Cargo.toml",
    }];
    let fmu = Fmu {
        resources: IDENTITY,
        ..*fixture
    };
    assert!(matches!(
        describe(&workspace_root(), &fmu, &defaults()),
        Err(PackError::ResourceName { .. })
    ));
}

#[test]
fn refused_table_stops_packaging_with_the_variable_named() {
    let Some(fixture) = FIXTURE.first() else {
        return;
    };
    let mut variables = fixture.table.variables.to_vec();
    let victim = variables
        .iter()
        .position(|v| v.causality == wishbone::fmi::model::Causality::Output)
        .expect("an output");
    variables[victim].dependencies = None;
    let name = variables[victim].name;
    let table = wishbone::fmi::xml::Table {
        variables: Box::leak(variables.into_boxed_slice()),
        ..fixture.table
    };
    let fmu = Fmu { table, ..*fixture };
    match describe(&workspace_root(), &fmu, &defaults()) {
        Err(e @ PackError::Check { .. }) => {
            assert!(e.to_string().contains(&format!("`{name}`")), "{e}")
        }
        other => panic!("expected a table refusal, got {other:?}"),
    }
}
