//! Speed of the physics model (PHYSICS.md T13): one 1 ms step of the FMU
//! model, and a 240 s maneuver (the racetrack's length) through the
//! reference simulation, with and without the CSV files.

#[path = "common/physics.rs"]
mod physics;

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use physics::{maneuver, model_at_rest};
use wishbone::data::{self, MANEUVER_HEADER};
use wishbone::physics::reference::{self, targets_header};

fn step(c: &mut Criterion) {
    let mut fmu = model_at_rest();
    let mut k = 0u64;
    c.bench_function(
        "physics step 1 ms (PhysicsFmu::step, inputs set, 3 outputs read)",
        |b| {
            b.iter(|| {
                k += 1;
                physics::step(&mut fmu, k);
            })
        },
    );
}

fn maneuver_240s(c: &mut Criterion) {
    let man = maneuver(240);
    let mut group = c.benchmark_group("reference 240 s maneuver");
    group.sample_size(10);
    group.bench_function("simulate (library)", |b| {
        b.iter(|| black_box(reference::simulate(&man).unwrap()))
    });
    let dir = std::env::temp_dir().join(format!("wishbone-bench-{}", std::process::id()));
    let input = dir.join("m240.csv");
    let header: Vec<&str> = man.header.iter().map(String::as_str).collect();
    let cols: Vec<&[f64]> = man.columns.iter().map(Vec::as_slice).collect();
    data::write_csv(&input, &header, &cols).unwrap();
    let out = dir.join("m240.targets.csv");
    group.bench_function(
        "read CSV + simulate + write CSV (what `wishbone reference` does)",
        |b| {
            b.iter(|| {
                let table = data::read_csv(&input, &MANEUVER_HEADER).unwrap();
                let targets = reference::simulate(&table).unwrap();
                let cols: Vec<&[f64]> = targets.columns.iter().map(Vec::as_slice).collect();
                data::write_csv(&out, &targets_header(), &cols).unwrap();
            })
        },
    );
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, step, maneuver_240s);
criterion_main!(benches);
