//! `wishbone pipeline`: from a suspension geometry JSON to a directory with
//! both FMUs, the training report and the comparison, in one command.
//!
//! The stages are the other commands run in process (their progress bars
//! included), in this order: maneuvers -> excitation -> targets ->
//! train_a_wc -> train_q_lca -> envelope -> training_report -> package ->
//! compare. Each is skipped when its manifest (`<out>/.stages/<stage>.json`,
//! [`wishbone::pipeline::manifest`]) records the same inputs and its outputs
//! are unchanged; so a new geometry re-runs the targets and everything
//! downstream, while the hub loads, which a chassis-fixed corner's geometry
//! does not change (the maneuver generator's suspension is a wheel-rate
//! spring per corner), stay.

mod compare;
mod package;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use wishbone::excitation::Kind;
use wishbone::import::ColumnMap;
use wishbone::maneuvers::{self, Axle, EVENTS};
use wishbone::narx::network::Activation;
use wishbone::narx::train::Algorithm;
use wishbone::physics::params::DEFAULT_JSON;
use wishbone::physics::Suspension;
use wishbone::pipeline::budget::{Budget, Training};
use wishbone::pipeline::manifest::{self, Inputs, Status};

use wishbone::interface::Side;

#[derive(clap::Args)]
pub struct Args {
    /// Suspension geometry JSON (schema: README, "Your own suspension")
    /// [default: the built-in front-left suspension, src/physics/suspension.json].
    #[arg(long)]
    pub geometry: Option<PathBuf>,
    /// Run directory: data/, weights/, fmu/, report/, and .stages/ with the
    /// stage manifests.
    #[arg(long)]
    pub out: PathBuf,
    /// Training budget: quick (1 restart of 20 + 20 epochs per network, a
    /// few minutes in all) or thesis (50 restarts of 100 + 100, hours).
    #[arg(long, default_value = "quick")]
    pub budget: Budget,
    /// Open-loop epochs per restart, instead of the budget's.
    #[arg(long = "epochs-ol")]
    pub epochs_ol: Option<usize>,
    /// Closed-loop epochs per restart, instead of the budget's.
    #[arg(long = "epochs-cl")]
    pub epochs_cl: Option<usize>,
    /// Restarts per network, instead of the budget's.
    #[arg(long)]
    pub restarts: Option<usize>,
    /// Seed of the networks' initial weights.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Seed of the road profiles and the excitation signal.
    #[arg(long = "data-seed", default_value_t = maneuvers::DEFAULT_SEED)]
    pub data_seed: u64,
    /// Which corner the FMUs model.
    #[arg(long, value_enum, default_value_t = Side::Left)]
    pub side: Side,
    /// Prefix of the FMUs' model identifiers: `<PREFIX>Narx`, `<PREFIX>Physics`.
    #[arg(long, default_value = package::DEFAULT_IDENTIFIER)]
    pub identifier: String,
    /// Binaries in the FMUs, as `fmu-build --platforms` (win64 and aarch64
    /// need the cross toolchains of README "Platforms").
    #[arg(long, default_value = "linux64")]
    pub platforms: String,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Python with fmpy, numpy and matplotlib for the comparison [default:
    /// the source tree's .venv/bin/python if there, else python3].
    #[arg(long)]
    pub python: Option<PathBuf>,
    /// Your own data instead of the generator's (README "Your own data"):
    /// the mapping file for `--inputs` and `--targets`. The networks train
    /// on every pair but the last, which the comparison scores against its
    /// own targets (a single pair trains and is scored).
    #[arg(long, requires_all = ["inputs", "targets"])]
    pub map: Option<PathBuf>,
    /// With `--map`: the input CSVs, comma separated.
    #[arg(long, requires = "map", value_delimiter = ',')]
    pub inputs: Vec<PathBuf>,
    /// With `--map`: the target CSVs, in the order of `--inputs`.
    #[arg(long, requires = "map", value_delimiter = ',')]
    pub targets: Vec<PathBuf>,
}

/// Which maneuvers train and which are compared, and against what. The
/// thesis' split: the racetrack trains (q_lca also on the combined
/// excitation), the 11 other events test against the physics FMU. With
/// `--map`, the user's pairs ([`import`]) train and are scored against their
/// own targets.
struct Split {
    training: Vec<String>,
    /// What q_lca trains on.
    q_lca: Vec<String>,
    comparison: Vec<String>,
    /// `compare.py --reference`: `physics` or `targets`.
    reference: &'static str,
}

impl Split {
    fn thesis() -> Self {
        Split {
            training: vec!["racetrack".into()],
            q_lca: vec!["racetrack".into(), EXCITATION.into()],
            comparison: EVENTS
                .iter()
                .filter(|e| **e != "racetrack")
                .map(|e| e.to_string())
                .collect(),
            reference: "physics",
        }
    }

    /// The user's pairs, in order: all but the last train (a single pair
    /// trains), the last is compared.
    fn user(names: Vec<String>) -> Self {
        let training = match names.len() {
            1 => names.clone(),
            n => names[..n - 1].to_vec(),
        };
        Split {
            q_lca: training.clone(),
            training,
            comparison: names[names.len() - 1..].to_vec(),
            reference: "targets",
        }
    }
}

/// The user's data of `--map`, checked: the map names the columns the
/// shipped networks learn.
struct UserData {
    map_path: PathBuf,
    map: ColumnMap,
    /// (name, inputs CSV, targets CSV); the name is the inputs file's stem.
    pairs: Vec<(String, PathBuf, PathBuf)>,
    /// The map has `s_rack` and the corner is steered.
    with_s_rack: bool,
}

impl UserData {
    fn load(
        map_path: &Path,
        inputs: &[PathBuf],
        targets: &[PathBuf],
        axle: Axle,
    ) -> anyhow::Result<Self> {
        let map = ColumnMap::load(map_path)?;
        let needed = ["a_wc_x", "a_wc_y", "a_wc_z", "q_lca"];
        if let Some(missing) = needed
            .iter()
            .find(|c| !map.targets.columns.contains_key(**c))
        {
            anyhow::bail!(
                "{}: `targets.columns` has no `{missing}`: the pipeline trains the FMU's a_wc and \
                 q_lca networks, so the targets must map {}",
                map_path.display(),
                needed.join(", ")
            );
        }
        anyhow::ensure!(
            inputs.len() == targets.len(),
            "{} --inputs but {} --targets: give one targets file per inputs file",
            inputs.len(),
            targets.len()
        );
        let mut pairs: Vec<(String, PathBuf, PathBuf)> = Vec::new();
        for (u, y) in inputs.iter().zip(targets) {
            let name = u
                .file_stem()
                .and_then(|s| s.to_str())
                .with_context(|| format!("{}: no file name", u.display()))?
                .to_string();
            if let Some((_, other, _)) = pairs.iter().find(|(n, _, _)| *n == name) {
                anyhow::bail!(
                    "{} and {} have the same name `{name}`: the run's data/ holds one file per name",
                    other.display(),
                    u.display()
                );
            }
            pairs.push((name, u.clone(), y.clone()));
        }
        Ok(UserData {
            map_path: map_path.to_owned(),
            with_s_rack: axle == Axle::Front && map.inputs.columns.contains_key("s_rack"),
            map,
            pairs,
        })
    }
}

/// The user's pairs through the map into the run's data/, in our layout
/// (`data/<name>.csv`, `data/<name>.targets.csv`); returns the names.
fn import(run: &Run, user: &UserData) -> anyhow::Result<Vec<String>> {
    let mut inputs = Inputs::new()
        .file("map", &user.map_path)?
        .option("wishbone", env!("CARGO_PKG_VERSION"));
    let mut outputs = Vec::new();
    for (name, u, y) in &user.pairs {
        inputs = inputs
            .file(&format!("{name} inputs"), u)?
            .file(&format!("{name} targets"), y)?;
        outputs.push(rel("data", &format!("{name}.csv")));
        outputs.push(rel("data", &format!("{name}.targets.csv")));
    }
    run.stage("import", inputs, &outputs, || {
        for (name, u, y) in &user.pairs {
            let (ut, yt) = wishbone::import::import(&user.map, u, y)?;
            wishbone::data::write_table(&run.data(&format!("{name}.csv")), &ut)?;
            wishbone::data::write_table(&run.data(&format!("{name}.targets.csv")), &yt)?;
        }
        Ok(())
    })?;
    Ok(user.pairs.iter().map(|(n, _, _)| n.clone()).collect())
}

/// The excitation signal q_lca trains on beside the training maneuvers.
const EXCITATION: &str = "excitation_combined";
/// [s] its length, as the shipped network's.
const EXCITATION_SECONDS: f64 = 90.0;

pub fn run(args: Args) -> anyhow::Result<()> {
    let training = args
        .budget
        .training()
        .overridden(args.restarts, args.epochs_ol, args.epochs_cl);
    let (geometry, axle) = Run::geometry(args.geometry.as_deref())?;
    if let Some(n) = args.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("setting up the thread pool")?;
    }
    // Checked before any stage runs, as the geometry.
    let user = match &args.map {
        Some(path) => Some(UserData::load(path, &args.inputs, &args.targets, axle)?),
        None => None,
    };
    let run = Run::new(&args.out, &geometry)?;
    let started = Instant::now();
    let (split, with_s_rack) = match &user {
        None => {
            let split = Split::thesis();
            hub_loads(&run, &split, args.data_seed, axle)?;
            excitation(&run, args.data_seed)?;
            targets(&run, &split.q_lca)?;
            (split, axle == Axle::Front)
        }
        Some(user) => (Split::user(import(&run, user)?), user.with_s_rack),
    };
    let a_wc = package::weights_stem("a_wc")?;
    let q_lca = package::weights_stem("q_lca")?;
    train(
        &run,
        "a_wc",
        a_wc,
        &split.training,
        training,
        args.seed,
        with_s_rack,
    )?;
    train(
        &run,
        "q_lca",
        q_lca,
        &split.q_lca,
        training,
        args.seed,
        with_s_rack,
    )?;
    envelope(&run, &split.training)?;
    training_report(&run, &[a_wc, q_lca])?;
    let request = package::Request {
        geometry: &run.geometry,
        weights: &run.dir.join("weights"),
        identifier: &args.identifier,
        side: args.side,
        platforms: &args.platforms,
        out: &run.dir.join("fmu"),
    };
    let fmus = package::fmu_files(Path::new("fmu"), &args.identifier);
    run.stage(
        "package",
        Inputs::new()
            .file("geometry", &run.geometry)?
            .file("a_wc", &run.weights(&format!("{a_wc}.json")))?
            .file("q_lca", &run.weights(&format!("{q_lca}.json")))?
            .file("envelope", &run.weights("envelope.json"))?
            .option("identifier", &args.identifier)
            .option("side", args.side.name())
            .option("platforms", &args.platforms)
            .option("wishbone", env!("CARGO_PKG_VERSION")),
        &fmus,
        || package::run(&request),
    )?;
    compare_stage(&run, &split, &fmus, &args)?;
    println!(
        "pipeline: {} ready in {:.1} s: fmu/, weights/, report/training.md, report/table.md",
        run.dir.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The run directory and the geometry file the stages read.
struct Run {
    dir: PathBuf,
    /// `<dir>/geometry.json`: the user's file copied in, so that the
    /// directory says what its FMUs model.
    geometry: PathBuf,
}

impl Run {
    /// The geometry's text, validated: a fault names the file, the field
    /// and the fault before any stage runs.
    /// The geometry file's text, validated, and whose hub loads it takes:
    /// a steered corner the front axle's, a corner with a fixed toe link
    /// the rear axle's.
    fn geometry(path: Option<&Path>) -> anyhow::Result<(String, Axle)> {
        let (text, susp) = match path {
            None => (DEFAULT_JSON.to_string(), Suspension::default_front_left()),
            Some(path) => {
                let susp = Suspension::from_file(path)?;
                let text = std::fs::read_to_string(path)
                    .with_context(|| format!("reading {}", path.display()))?;
                (text, susp)
            }
        };
        Ok((
            text,
            if susp.steered {
                Axle::Front
            } else {
                Axle::Rear
            },
        ))
    }

    fn new(dir: &Path, geometry: &str) -> anyhow::Result<Self> {
        for sub in ["data", "weights", "fmu", "report"] {
            let d = dir.join(sub);
            std::fs::create_dir_all(&d).with_context(|| format!("creating {}", d.display()))?;
        }
        let path = dir.join("geometry.json");
        // Rewritten only when it differs, so an unchanged run leaves every
        // byte and time stamp in the directory as it was.
        if std::fs::read_to_string(&path).ok().as_deref() != Some(geometry) {
            std::fs::write(&path, geometry)
                .with_context(|| format!("writing {}", path.display()))?;
        }
        Ok(Run {
            dir: dir.to_owned(),
            geometry: path,
        })
    }

    fn data(&self, file: &str) -> PathBuf {
        self.dir.join("data").join(file)
    }

    fn weights(&self, file: &str) -> PathBuf {
        self.dir.join("weights").join(file)
    }

    /// Run `body` unless stage `name` is up to date for `inputs` and its
    /// `outputs` (relative to the run directory); then record it. Prints
    /// one line either way.
    fn stage(
        &self,
        name: &str,
        inputs: Inputs,
        outputs: &[PathBuf],
        body: impl FnOnce() -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        match manifest::status(&self.dir, name, &inputs, outputs)? {
            Status::UpToDate => {
                println!("pipeline: {name}: up to date");
                return Ok(());
            }
            Status::Stale(why) => println!("pipeline: {name}: running ({why})"),
        }
        let started = Instant::now();
        manifest::forget(&self.dir, name)?;
        body().with_context(|| format!("stage {name}"))?;
        manifest::record(&self.dir, name, &inputs, outputs)?;
        println!(
            "pipeline: {name}: done in {:.1} s",
            started.elapsed().as_secs_f64()
        );
        Ok(())
    }
}

fn rel(sub: &str, file: &str) -> PathBuf {
    Path::new(sub).join(file)
}

/// The hub loads of every event. Its inputs are the seed and the generator
/// (the package version), never the geometry.
fn hub_loads(run: &Run, split: &Split, seed: u64, axle: Axle) -> anyhow::Result<()> {
    let mut names = split.training.clone();
    names.extend(split.comparison.iter().cloned());
    let outputs: Vec<PathBuf> = names
        .iter()
        .map(|n| rel("data", &format!("{n}.csv")))
        .collect();
    run.stage(
        "maneuvers",
        Inputs::new()
            .option("seed", seed)
            .option("events", names.join(","))
            .option("axle", format!("{axle:?}"))
            .option("wishbone", env!("CARGO_PKG_VERSION")),
        &outputs,
        || {
            super::maneuvers::run(super::maneuvers::Args {
                out: run.dir.join("data"),
                seed,
                only: None,
                no_plots: true,
                axle,
                // the training data: the hub-load files of record
                chassis_motion: false,
            })
        },
    )
}

fn excitation(run: &Run, seed: u64) -> anyhow::Result<()> {
    run.stage(
        "excitation",
        Inputs::new()
            .option("seed", seed)
            .option("kind", "combined")
            .option("seconds", EXCITATION_SECONDS)
            .option("wishbone", env!("CARGO_PKG_VERSION")),
        &[rel("data", &format!("{EXCITATION}.csv"))],
        || {
            super::excitation::run(super::excitation::Args {
                out: run.dir.join("data"),
                kind: vec![Kind::Combined],
                seconds: EXCITATION_SECONDS,
                seed,
            })
        },
    )
}

/// The physics targets of the files the networks train on, for this
/// geometry. (The comparison runs the physics FMU itself.)
fn targets(run: &Run, files: &[String]) -> anyhow::Result<()> {
    let mut inputs = Inputs::new()
        .file("geometry", &run.geometry)?
        .option("wishbone", env!("CARGO_PKG_VERSION"));
    for f in files {
        inputs = inputs.file(f, &run.data(&format!("{f}.csv")))?;
    }
    let outputs: Vec<PathBuf> = files
        .iter()
        .map(|f| rel("data", &format!("{f}.targets.csv")))
        .collect();
    run.stage("targets", inputs, &outputs, || {
        super::reference::run(super::reference::ReferenceArgs {
            maneuvers: files
                .iter()
                .map(|f| run.data(&format!("{f}.csv")))
                .collect(),
            out: None,
            suspension: Some(run.geometry.clone()),
        })
    })
}

/// One network the NARX FMU ships, the thesis configuration (N = 5, n_u = 3, n_y = 4, logsig, trainbr), into
/// `weights/<stem>.json` and its Table 5-1 row `weights/<stem>.md` (the
/// name the packager reads it by).
fn train(
    run: &Run,
    output: &str,
    stem: &str,
    files: &[String],
    budget: Training,
    seed: u64,
    // A steered corner's networks see the rack travel as a seventh input;
    // a rear corner has none (its s_rack is 0 throughout).
    with_s_rack: bool,
) -> anyhow::Result<()> {
    let mut inputs = Inputs::new()
        .option("files", files.join(","))
        .option("with_s_rack", with_s_rack)
        .option("restarts", budget.restarts)
        .option("epochs_ol", budget.epochs_ol)
        .option("epochs_cl", budget.epochs_cl)
        .option(
            "cl_candidates",
            budget
                .cl_candidates
                .map_or_else(|| "all".to_string(), |k| k.to_string()),
        )
        .option("seed", seed)
        .option("wishbone", env!("CARGO_PKG_VERSION"));
    for f in files {
        inputs = inputs.file(f, &run.data(&format!("{f}.csv")))?.file(
            &format!("{f} targets"),
            &run.data(&format!("{f}.targets.csv")),
        )?;
    }
    let json = rel("weights", &format!("{stem}.json"));
    let md = rel("weights", &format!("{stem}.md"));
    run.stage(
        &format!("train_{output}"),
        inputs,
        &[json.clone(), md.clone()],
        || {
            super::train::run(super::train::TrainArgs {
                data: super::DataArgs {
                    data: run.dir.join("data"),
                    output: output.into(),
                    files: files.to_vec(),
                    map: None,
                    inputs: Vec::new(),
                    targets: Vec::new(),
                    with_s_rack,
                    threads: None,
                },
                hidden: 5,
                n_u: 3,
                n_y: 4,
                activation: Activation::Logsig,
                algorithm: Algorithm::Trainbr,
                restarts: budget.restarts,
                epochs_ol: budget.epochs_ol,
                epochs_cl: budget.epochs_cl,
                seed,
                time_limit: None,
                cl_candidates: budget.cl_candidates,
                gram: wishbone::narx::gram::Precision::F64,
                out: Some(run.dir.join(&json)),
                summary: Some(run.dir.join(&md)),
                cluster: super::cluster::ClusterArgs {
                    cluster: None,
                    results: None,
                    task_cpus: 1,
                    python: None,
                    plan: None,
                },
            })
        },
    )
}

/// The input cells the training maneuvers visit, for `in_envelope`.
fn envelope(run: &Run, files: &[String]) -> anyhow::Result<()> {
    let mut inputs = Inputs::new().option("wishbone", env!("CARGO_PKG_VERSION"));
    for f in files {
        inputs = inputs.file(f, &run.data(&format!("{f}.csv")))?;
    }
    run.stage(
        "envelope",
        inputs,
        &[rel("weights", "envelope.json")],
        || {
            super::envelope::run(super::envelope::Args {
                data: run.dir.join("data"),
                files: files.to_vec(),
                out: run.weights("envelope.json"),
            })
        },
    )
}

/// `report/training.md`: both networks' Table 5-1 rows under one header.
fn training_report(run: &Run, stems: &[&str; 2]) -> anyhow::Result<()> {
    let summaries = stems.map(|stem| run.weights(&format!("{stem}.md")));
    let out = rel("report", "training.md");
    run.stage(
        "training_report",
        Inputs::new()
            .file("a_wc", &summaries[0])?
            .file("q_lca", &summaries[1])?,
        std::slice::from_ref(&out),
        || {
            let mut table = String::from(
                "# Training report (thesis Table 5-1 columns)\n\n\
                 Closed loop, test block of the training data; each row is the \
                 summary beside its weights file in weights/.\n\n",
            );
            for (i, path) in summaries.iter().enumerate() {
                let text = std::fs::read_to_string(path)
                    .with_context(|| format!("reading {}", path.display()))?;
                // Each summary is a header, its rule and one row.
                let lines: Vec<&str> = text.lines().filter(|l| !l.is_empty()).collect();
                let keep = if i == 0 { &lines[..] } else { &lines[2..] };
                for line in keep {
                    table.push_str(line);
                    table.push('\n');
                }
            }
            let path = run.dir.join(&out);
            std::fs::write(&path, table).with_context(|| format!("writing {}", path.display()))
        },
    )
}

/// Both FMUs through fmpy on the comparison maneuvers, as `compare.py`
/// scores the shipped FMUs: `report/table.md`, `results.json`, one PNG each.
fn compare_stage(run: &Run, split: &Split, fmus: &[PathBuf], args: &Args) -> anyhow::Result<()> {
    let script = compare::script()?;
    let mut inputs = Inputs::new().file("compare.py", &script)?;
    for fmu in fmus {
        inputs = inputs.file(&fmu.display().to_string(), &run.dir.join(fmu))?;
    }
    inputs = inputs.option("reference", split.reference);
    for m in &split.comparison {
        inputs = inputs.file(m, &run.data(&format!("{m}.csv")))?;
        if split.reference == "targets" {
            inputs = inputs.file(m, &run.data(&format!("{m}.targets.csv")))?;
        }
    }
    let mut outputs = vec![rel("report", "table.md"), rel("report", "results.json")];
    outputs.extend(
        split
            .comparison
            .iter()
            .map(|m| rel("report", &format!("{m}.png"))),
    );
    run.stage("compare", inputs, &outputs, || {
        compare::run(&compare::Request {
            python: args.python.as_deref(),
            script: &script,
            data: &run.dir.join("data"),
            fmu: &run.dir.join("fmu"),
            identifier: &args.identifier,
            out: &run.dir.join("report"),
            maneuvers: &split.comparison,
            reference: split.reference,
        })
    })
}
