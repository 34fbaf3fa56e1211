//! Where a training run ran, recorded in its weights file beside the wall
//! times: a time means little without the machine, its thread count and
//! whether the restarts were spread over a cluster.

use wishbone::narx::gram::Isa;

/// This machine: CPU model (Linux `/proc/cpuinfo`, else the architecture),
/// logical CPUs, the Gram kernels chosen for it, OS and architecture.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!(
        "{cpu}, {cpus} logical CPUs, {} Gram kernels, {} {}",
        Isa::detect().name(),
        std::env::consts::OS,
        std::env::consts::ARCH
    )
}

/// An in-process run on `threads` worker threads.
pub fn in_process(threads: usize) -> String {
    format!("in process, {threads} threads, on {}", machine())
}

/// A run whose tasks went to the Ray cluster `address` (`None`: a driver
/// that gave `--plan` without `--cluster`), `task_cpus` CPUs each; the
/// driver's machine is named, the nodes' are the cluster's.
pub fn on_cluster(address: Option<&str>, task_cpus: usize) -> String {
    let cluster = address.map_or_else(
        || "tasks of a `--plan` driver".to_string(),
        |a| format!("Ray cluster `{a}`, tasks"),
    );
    format!("{cluster} of {task_cpus} CPUs; driver on {}", machine())
}
