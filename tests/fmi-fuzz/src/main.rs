//! `fmi-fuzz`: the built FMUs through their real C ABI, as a hostile or
//! busy importer uses them. Test-only (tests/run.sh runs it after
//! `fmu-build`); not a general FMU checker.
//!
//! ```text
//! fmi-fuzz fuzz [--seed S] [--sequences N] [--first I] [--trace] [--timeout SECS] FMU...
//! fmi-fuzz cycles [--count N] FMU...
//! fmi-fuzz threads [--threads N] [--ticks N] FMU...
//! ```
//!
//! Each `.fmu` is unzipped into a temporary directory and its
//! `binaries/linux64/*.so` loaded with `dlopen`, so the calls go through
//! exactly the symbols an importer resolves. Written in Rust rather than C
//! for the project's seeded ChaCha RNG (a sequence replays from its seed on
//! any machine), one workspace with `cargo clippy` over it, and types
//! transcribed once from the FMI header (`abi`); the one thing C would do
//! better, a variadic logger, is handled as in `tests/fmi_support`.
//!
//! - `fuzz`: random call sequences ([`fuzz`]); `N` sequences per FMU.
//! - `cycles`: `N` instantiate/free cycles per FMU with steps and an FMU
//!   state round trip, for valgrind's leak check ([`cycles`]).
//! - `threads`: `N` instances on `N` threads against one alone ([`threads`]).

mod abi;
mod crash;
mod cycles;
mod fmu;
mod fuzz;
mod host;
mod run;
mod threads;

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use fmu::Fmu;

const USAGE: &str =
    "usage: fmi-fuzz fuzz [--seed S] [--sequences N] [--first I] [--trace] [--timeout SECS] FMU...
       fmi-fuzz cycles [--count N] FMU...
       fmi-fuzz threads [--threads N] [--ticks N] FMU...";

/// Command-line options: `--name value` pairs and flags, then the FMUs.
struct Args {
    options: Vec<(String, String)>,
    trace: bool,
    fmus: Vec<String>,
}

impl Args {
    fn parse(args: &[String]) -> Result<Args, String> {
        let mut parsed = Args {
            options: Vec::new(),
            trace: false,
            fmus: Vec::new(),
        };
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if a == "--trace" {
                parsed.trace = true;
            } else if let Some(name) = a.strip_prefix("--") {
                let value = it.next().ok_or_else(|| format!("--{name} needs a value"))?;
                parsed.options.push((name.to_owned(), value.clone()));
            } else {
                parsed.fmus.push(a.clone());
            }
        }
        if parsed.fmus.is_empty() {
            return Err("no FMU given".into());
        }
        Ok(parsed)
    }

    /// Option `name` as a number (decimal, or hex with `0x`), else `default`.
    fn number(&self, name: &str, default: u64) -> Result<u64, String> {
        let Some((_, v)) = self.options.iter().find(|(n, _)| n == name) else {
            return Ok(default);
        };
        let parsed = match v.strip_prefix("0x") {
            Some(hex) => u64::from_str_radix(hex, 16),
            None => v.parse(),
        };
        parsed.map_err(|_| format!("--{name} {v}: not a number"))
    }

    fn check_known(&self, known: &[&str]) -> Result<(), String> {
        match self
            .options
            .iter()
            .find(|(n, _)| !known.contains(&n.as_str()))
        {
            Some((n, _)) => Err(format!("unknown option --{n}")),
            None => Ok(()),
        }
    }
}

/// Unzips every FMU into one temporary directory, removed on drop. The
/// name has a fixed length: paths end up in log messages, whose lengths
/// steer the heap's reuse of freed FMU state addresses, which a sequence
/// may pass again; so a seed replays identically whatever the process id.
struct Unpacked {
    dir: PathBuf,
    fmus: Vec<Fmu>,
}

impl Unpacked {
    fn new(paths: &[String]) -> Result<Unpacked, String> {
        let dir = std::env::temp_dir().join(format!("fmi-fuzz-{:010}", std::process::id()));
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let mut unpacked = Unpacked {
            dir,
            fmus: Vec::new(),
        };
        for p in paths {
            unpacked.fmus.push(Fmu::open(p.as_ref(), &unpacked.dir)?);
        }
        Ok(unpacked)
    }
}

impl Drop for Unpacked {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

fn fuzz(args: &Args) -> Result<(), String> {
    args.check_known(&["seed", "sequences", "first", "timeout"])?;
    let cfg = fuzz::Config {
        seed: args.number("seed", 1)?,
        first: args.number("first", 0)?,
        sequences: args.number("sequences", 100_000)?,
        trace: args.trace,
        timeout_s: u32::try_from(args.number("timeout", 60)?).map_err(|e| e.to_string())?,
    };
    crash::install(cfg.seed, &args.fmus);
    let unpacked = Unpacked::new(&args.fmus)?;
    let fmus = &unpacked.fmus;
    println!(
        "fmi-fuzz: seed {}, sequences {}..{} per FMU",
        cfg.seed,
        cfg.first,
        cfg.first + cfg.sequences
    );
    for (k, fmu) in fmus.iter().enumerate() {
        let other = &fmus[(k + 1) % fmus.len()];
        let foreign = if fmus.len() > 1 {
            Some(fuzz::Foreign::new(other)?)
        } else {
            None
        };
        let start = Instant::now();
        let t = fuzz::run(fmu, foreign.as_ref(), &cfg)?;
        let fewest = t
            .per_function
            .iter()
            .zip(fuzz::ALL)
            .min_by_key(|(n, _)| **n)
            .map(|(n, op)| format!("{n} ({op:?})"))
            .unwrap_or_default();
        println!(
            "fmi-fuzz: {}: {} sequences, {} calls ({} instances, {} instantiations refused), {} non-OK statuses each with a log message, {} on a NULL instance, {} fmi2Warning with logStatusWarning off; fewest calls of one function: {fewest}; {:.1} s",
            fmu.identifier,
            t.sequences,
            t.calls,
            t.instances,
            t.instantiations_refused,
            t.refused_logged,
            t.refused_null_instance,
            t.warnings_unlogged,
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

fn cycles(args: &Args) -> Result<(), String> {
    args.check_known(&["count"])?;
    let count = args.number("count", 1000)?;
    let unpacked = Unpacked::new(&args.fmus)?;
    for fmu in &unpacked.fmus {
        let start = Instant::now();
        let calls = cycles::run(fmu, count)?;
        println!(
            "fmi-fuzz: {}: {count} instantiate/free cycles, {calls} calls, all OK; {:.1} s",
            fmu.identifier,
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

fn threads(args: &Args) -> Result<(), String> {
    args.check_known(&["threads", "ticks"])?;
    let n = usize::try_from(args.number("threads", 64)?).map_err(|e| e.to_string())?;
    let ticks = args.number("ticks", 3000)?;
    let unpacked = Unpacked::new(&args.fmus)?;
    for fmu in &unpacked.fmus {
        let start = Instant::now();
        threads::run(fmu, n, ticks)?;
        println!(
            "fmi-fuzz: {}: {n} instances on {n} threads, {ticks} steps of 1 ms each, bit-identical to one alone; {:.1} s",
            fmu.identifier,
            start.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let result = match argv.split_first() {
        Some((cmd, rest)) if ["fuzz", "cycles", "threads"].contains(&cmd.as_str()) => {
            Args::parse(rest).and_then(|args| match cmd.as_str() {
                "fuzz" => fuzz(&args),
                "cycles" => cycles(&args),
                _ => threads(&args),
            })
        }
        Some((h, _)) if h == "-h" || h == "--help" => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(format!("unknown command {argv:?}\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("fmi-fuzz: FAILED: {message}");
            ExitCode::FAILURE
        }
    }
}
