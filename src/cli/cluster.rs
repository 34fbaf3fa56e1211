//! Restarts (`train`) and grid points (`search`) as tasks on a Ray
//! cluster.
//!
//! The Rust binary stays the only implementation of the procedure; Ray
//! only places processes. `--cluster` hands the command to the Python
//! driver `ray/wishbone_ray.py`, which loops:
//!
//! 1. it runs this binary with the user's arguments plus `--plan DIR`:
//!    [`Plan`] on stdout, the tasks still missing from the results
//!    directory `DIR` (train: open-loop restarts, then, once all are in,
//!    the closed-loop phase of each; search: the grid points not yet in
//!    the cache), or, when nothing is missing, the combined result written
//!    exactly as the in-process run writes it;
//! 2. it runs each task as `wishbone task` (this binary, shipped to the
//!    node with the data files) in a Ray task and writes the result file
//!    into `DIR` atomically; a killed task is retried by Ray, a killed
//!    driver resumes from what `DIR` holds.
//!
//! A task is the in-process code of one restart phase or one grid point
//! ([`procedure::Setup`], [`search::run_point`]) on the same data and
//! options, and its result crosses processes as CBOR, which keeps every
//! `f64` bit for bit (JSON has no infinity, and a diverged restart's
//! closed-loop error is +inf): the result is the in-process one to the
//! bit, on nodes with the same CPU features.
//!
//! Why processes and not Python bindings (PyO3): the Rust build needs no
//! Python, the task runs the very binary the user built (same code on
//! every node), and a crash or kill in a task takes down a process that
//! Ray restarts, not a Ray worker with Rust state inside.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context};
use clap::Args;
use serde::{de::DeserializeOwned, Deserialize, Serialize};
use wishbone::narx::search as narx_search;
use wishbone::narx::weights::DataFile;

use super::search::SearchArgs;
use super::train::TrainArgs;

/// `--cluster` and its settings, shared by `train` and `search`.
#[derive(Args, Debug, Clone, Default, Serialize, Deserialize)]
pub struct ClusterArgs {
    /// Run the restarts (train) or grid points (search) as Ray tasks:
    /// `ray` starts a local cluster, `ray://HOST:PORT` (Ray Client) or
    /// `HOST:PORT` (a cluster's GCS address) joins one. Without it,
    /// everything runs in this process.
    #[arg(long)]
    pub cluster: Option<String>,
    /// Directory of the task results, the state a restarted run resumes
    /// from (default `target/ray/<command>-<output>`).
    #[arg(long)]
    pub results: Option<PathBuf>,
    /// CPUs each task asks Ray for, and its worker threads.
    #[arg(long = "task-cpus", default_value_t = 1)]
    pub task_cpus: usize,
    /// Python with Ray installed (`ray/requirements.txt`; default: the
    /// checkout's `.venv/bin/python` if it exists, else `python3`).
    #[arg(long)]
    pub python: Option<PathBuf>,
    /// For the driver: print the tasks missing from this results
    /// directory, or combine them when none are.
    #[arg(long, hide = true)]
    pub plan: Option<PathBuf>,
}

/// What the driver reads from `--plan`.
#[derive(Debug, Serialize)]
pub struct Plan {
    /// True once the result is written; `tasks` is then empty.
    pub done: bool,
    /// The files `--data` is read from, to ship to the nodes.
    pub data_files: Vec<PathBuf>,
    pub tasks: Vec<Task>,
}

/// One task: run `wishbone task` on `spec` with the `inputs` (file names in
/// the results directory) beside it; it writes `name`, which the driver
/// stores in the results directory.
#[derive(Debug, Serialize)]
pub struct Task {
    pub name: String,
    pub spec: TaskSpec,
    pub inputs: Vec<String>,
}

/// What a task computes; the arguments are the user's, so the task loads
/// the same data with the same options as the in-process run.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum TaskSpec {
    /// Phase 1 of restart `restart`: writes its
    /// [`wishbone::narx::procedure::Opened`].
    OpenLoop { train: TrainArgs, restart: usize },
    /// Phase 2 of the restart whose phase-1 result is the input `opened`:
    /// writes its [`wishbone::narx::procedure::Finished`].
    ClosedLoop {
        train: TrainArgs,
        opened: String,
        selected: bool,
    },
    /// Grid point `point` (index into the grid of `search`): writes its
    /// [`narx_search::SearchRow`] as one JSON line, the cache's format.
    SearchPoint { search: SearchArgs, point: usize },
}

/// `wishbone task`: one task of a cluster run (started by the driver).
#[derive(Args, Debug)]
pub struct TaskArgs {
    /// The task, JSON ([`TaskSpec`]); its inputs are beside it.
    #[arg(long)]
    pub spec: PathBuf,
    /// Directory holding the shipped data files (replaces the spec's
    /// `--data`).
    #[arg(long)]
    pub data: PathBuf,
    #[arg(long)]
    pub threads: usize,
    /// Result file to write.
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run_task(args: TaskArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&args.spec)
        .with_context(|| format!("reading {}", args.spec.display()))?;
    let spec: TaskSpec = serde_json::from_str(&text)
        .with_context(|| format!("{}: not a task spec", args.spec.display()))?;
    // The driver ships every data file (with `--map`: the map and the
    // user's CSVs too) into one directory, by file name.
    let shipped = |p: &PathBuf| args.data.join(p.file_name().unwrap_or(p.as_os_str()));
    let local = |d: &super::DataArgs| super::DataArgs {
        data: args.data.clone(),
        threads: Some(args.threads),
        map: d.map.as_ref().map(shipped),
        inputs: d.inputs.iter().map(shipped).collect(),
        targets: d.targets.iter().map(shipped).collect(),
        ..d.clone()
    };
    match spec {
        TaskSpec::OpenLoop { mut train, restart } => {
            train.data = local(&train.data);
            let opened = super::train::open_loop_task(&train, restart)?;
            write_cbor(&args.out, &opened)
        }
        TaskSpec::ClosedLoop {
            mut train,
            opened,
            selected,
        } => {
            train.data = local(&train.data);
            let dir = args.spec.parent().unwrap_or(Path::new("."));
            let opened = read_cbor(&dir.join(opened))?;
            let finished = super::train::closed_loop_task(&train, opened, selected)?;
            write_cbor(&args.out, &finished)
        }
        TaskSpec::SearchPoint { mut search, point } => {
            search.data = local(&search.data);
            let row = super::search::point_task(&search, point)?;
            let line = serde_json::to_string(&row).expect("a row serialises");
            write_atomic(&args.out, format!("{line}\n").as_bytes())
        }
    }
}

/// Hand the command to the Ray driver at `address` and wait for it.
/// `default_results` is the results directory unless `--results` names
/// one.
pub fn run_on_cluster(
    c: &ClusterArgs,
    address: &str,
    default_results: &Path,
) -> anyhow::Result<()> {
    let checkout = Path::new(env!("CARGO_MANIFEST_DIR"));
    let driver = checkout.join("ray/wishbone_ray.py");
    let python = c.python.clone().unwrap_or_else(|| {
        let venv = checkout.join(".venv/bin/python");
        if venv.exists() {
            venv
        } else {
            PathBuf::from("python3")
        }
    });
    let results = c.results.as_deref().unwrap_or(default_results);
    let exe = std::env::current_exe().context("locating the wishbone binary")?;
    let status = Command::new(&python)
        .arg(&driver)
        .arg("--address")
        .arg(address)
        .arg("--results")
        .arg(results)
        .arg("--task-cpus")
        .arg(c.task_cpus.to_string())
        .arg("--")
        .arg(&exe)
        .args(std::env::args_os().skip(1))
        .status()
        .with_context(|| format!("starting {} {}", python.display(), driver.display()))?;
    if !status.success() {
        bail!(
            "the Ray driver ({} {}) failed: {status}",
            python.display(),
            driver.display()
        );
    }
    Ok(())
}

/// The command line that started this run, without the driver's `--plan
/// DIR`: what the weights file records.
pub fn user_command_line() -> String {
    let mut args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--plan") {
        args.drain(i..(i + 2).min(args.len()));
    }
    args.join(" ")
}

/// Print `plan` for the driver (stdout carries nothing else in plan mode).
pub fn emit(plan: &Plan) {
    println!(
        "{}",
        serde_json::to_string(plan).expect("a plan serialises")
    );
}

/// The results directory's record of what its results were computed from
/// (`run.json`): a run with other arguments or other data must not reuse
/// them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct RunRecord {
    config: serde_json::Value,
    data_files: Vec<DataFile>,
    /// When the first plan of this directory was made (Unix time [s]), for
    /// the wall time of the whole run.
    started_unix_s: f64,
}

/// Open (or start) the results directory `dir` for a run of `config` on
/// `files`; returns the seconds since the run started. Fails if `dir`
/// holds results of another configuration or other data.
pub fn open_results(
    dir: &Path,
    config: serde_json::Value,
    files: &[PathBuf],
) -> anyhow::Result<f64> {
    let data_files = files
        .iter()
        .map(|p| DataFile::hash(p))
        .collect::<Result<Vec<_>, _>>()
        .context("hashing the data files")?;
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64());
    let path = dir.join("run.json");
    match std::fs::read_to_string(&path) {
        Ok(text) => {
            let old: RunRecord = serde_json::from_str(&text)
                .with_context(|| format!("{}: not a run record", path.display()))?;
            if old.config != config || old.data_files != data_files {
                bail!(
                    "{} holds results of other arguments or data ({}); remove it or choose another --results",
                    dir.display(),
                    path.display()
                );
            }
            Ok(now - old.started_unix_s)
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
            let record = RunRecord {
                config,
                data_files,
                started_unix_s: now,
            };
            let text = serde_json::to_string_pretty(&record).expect("a record serialises");
            write_atomic(&path, text.as_bytes())?;
            Ok(0.0)
        }
        Err(e) => Err(e).with_context(|| format!("reading {}", path.display())),
    }
}

/// Write through a temporary file and rename, so that a reader (or a
/// resumed run) never sees half a result.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    std::fs::write(&tmp, bytes).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, path)
        .with_context(|| format!("renaming {} to {}", tmp.display(), path.display()))
}

pub fn write_cbor<T: Serialize>(path: &Path, value: &T) -> anyhow::Result<()> {
    let mut bytes = Vec::new();
    ciborium::into_writer(value, &mut bytes).context("encoding a task result")?;
    write_atomic(path, &bytes)
}

pub fn read_cbor<T: DeserializeOwned>(path: &Path) -> anyhow::Result<T> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    ciborium::from_reader(bytes.as_slice())
        .with_context(|| format!("{}: not a task result of this build", path.display()))
}

/// The file name of a grid point's result: its resume key, so that a
/// result is found again whatever grid it was part of.
pub fn point_name(p: &wishbone::narx::procedure::ProcedureOptions) -> String {
    format!(
        "point-N{}-nu{}-ny{}-{}-{}-r{}-e{}+{}-s{}.json",
        p.hidden,
        p.n_u,
        p.n_y,
        p.activation.name(),
        p.algorithm.name(),
        p.restarts,
        p.epochs_ol,
        p.epochs_cl,
        p.seed
    )
}

/// Rows in the search results directory `dir` (`point-*.json`).
pub fn point_rows(dir: &Path) -> anyhow::Result<Vec<narx_search::SearchRow>> {
    let mut rows = Vec::new();
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(rows),
        Err(e) => return Err(e).with_context(|| format!("reading {}", dir.display())),
    };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.extension().is_some_and(|x| x == "json")
                && p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("point-"))
        })
        .collect();
    paths.sort();
    for p in paths {
        rows.extend(narx_search::read_cache(&p)?);
    }
    Ok(rows)
}
