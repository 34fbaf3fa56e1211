//! Instances share nothing: the same Co-Simulation maneuver on many
//! instances, each instantiated and run on its own thread at the same
//! time, gives the same bits as one instance run alone.

use std::sync::Barrier;

use crate::abi;
use crate::fmu::Fmu;
use crate::run::Instance;

/// Run `ticks` 1 ms steps alone, then on `threads` threads at once;
/// an error names every thread whose bits differ.
pub fn run(fmu: &Fmu, threads: usize, ticks: u64) -> Result<(), String> {
    let alone = maneuver(fmu, "alone", ticks)?;
    let barrier = Barrier::new(threads);
    let results: Vec<Result<Vec<u64>, String>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|i| {
                let barrier = &barrier;
                s.spawn(move || {
                    barrier.wait();
                    maneuver(fmu, &format!("thread{i}"), ticks)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| Err("thread panicked".into())))
            .collect()
    });
    let mut differ = Vec::new();
    for (i, r) in results.into_iter().enumerate() {
        if r? != alone {
            differ.push(i);
        }
    }
    if differ.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{}: threads {differ:?} differ from the instance run alone",
            fmu.identifier
        ))
    }
}

fn maneuver(fmu: &Fmu, name: &str, ticks: u64) -> Result<Vec<u64>, String> {
    let inst = Instance::new(fmu, name, abi::CO_SIMULATION)?;
    inst.initialize()?;
    inst.run_cs(0, ticks)
}
