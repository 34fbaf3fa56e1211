//! On-CPU cost of the physics model, robust to a loaded machine: criterion
//! (`physics_step`) measures wall time, which on a shared 2-core box
//! includes time spent waiting for a core. This binary reads the thread's
//! own on-CPU and run-queue times from `/proc/thread-self/schedstat`
//! (Linux, nanoseconds) around the same work and prints both.
//!
//! `cargo bench --bench physics_cpu`

#[path = "common/physics.rs"]
mod physics;

use std::hint::black_box;
use std::time::Instant;

use physics::{maneuver, model_at_rest};
use wishbone::physics::reference;

/// (on-CPU, waiting) [ns] of this thread so far.
fn schedstat() -> (u64, u64) {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").unwrap_or_default();
    let mut f = text
        .split_whitespace()
        .map(|v| v.parse::<u64>().unwrap_or(0));
    (f.next().unwrap_or(0), f.next().unwrap_or(0))
}

fn measure(label: &str, per: f64, unit: &str, work: impl FnOnce()) {
    let (cpu0, wait0) = schedstat();
    let t0 = Instant::now();
    work();
    let wall = t0.elapsed().as_nanos() as f64;
    let (cpu1, wait1) = schedstat();
    let scale = if unit == "us" { 1e3 } else { 1e9 };
    println!(
        "{label}: on-CPU {:.3} {unit}, wall {:.3} {unit}, waiting for a core {:.3} {unit}",
        (cpu1 - cpu0) as f64 / per / scale,
        wall / per / scale,
        (wait1 - wait0) as f64 / per / scale,
    );
}

fn main() {
    let steps = 200_000;
    let mut fmu = model_at_rest();
    measure(
        "one 1 ms step (set 2 inputs, step, read a_wc)",
        steps as f64,
        "us",
        || (0..steps).for_each(|k| physics::step(&mut fmu, k)),
    );
    let man = maneuver(240);
    measure(
        "240 s maneuver through reference::simulate",
        1.0,
        "s",
        || {
            black_box(reference::simulate(&man).unwrap());
        },
    );
}
