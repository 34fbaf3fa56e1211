//! The seeded call-sequence fuzzer. Each sequence instantiates an FMU
//! (with good or bad arguments) and makes 5 to 40 calls among all 44
//! `fmi2*` functions: half of them the next step of a normal
//! Co-Simulation or Model Exchange run with sane arguments (so sequences
//! get deep into the state machine), half any function with hostile
//! arguments (see [`pick`]). FMU states come from the instance itself,
//! from another instance, from the other FMU, or are stale; serialized
//! states are intact or damaged. At the end every instance still alive is
//! freed, often with FMU states left unfreed.
//!
//! Checked after every call: the process is alive, the status is an
//! `fmi2Status` (0..=4), an instantiation with bad arguments gave NULL and
//! one with good ones an instance, every non-OK status of a call with an
//! instance came with at least one message through that instance's logger
//! (a call with a NULL instance has no logger to use; an fmi2Warning while
//! the host has `logStatusWarning` switched off may stay silent, as FMI 2.0
//! allows, and is counted apart), and every message is a well-formed printf
//! format. Which status a call gets is not checked.
//!
//! Not fuzzed, because no FMU can detect them without global state: a
//! freed or foreign `fmi2Component`, arrays shorter than their length
//! argument, and strings without a NUL.

mod instances;
mod ops;
mod pick;
mod states;
mod values;

use std::ffi::{c_int, CString};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::abi::{self, CallbackFunctions, Component, FmuState, Status};
use crate::crash;
use crate::fmu::Fmu;
use crate::host::Host;
pub use ops::{Op, ALL};

pub struct Config {
    pub seed: u64,
    pub first: u64,
    pub sequences: u64,
    /// Print every call of every sequence.
    pub trace: bool,
    /// [s] watchdog for one sequence.
    pub timeout_s: u32,
}

/// What a run did, per FMU.
#[derive(Debug, Clone)]
pub struct Totals {
    pub sequences: u64,
    /// Calls of `fmi2*` functions (instantiations included).
    pub calls: u64,
    /// Non-OK statuses of calls with an instance, each with a message.
    pub refused_logged: u64,
    /// Non-OK statuses of calls with a NULL instance (nothing to log with).
    pub refused_null_instance: u64,
    /// fmi2Warning while the instance's `logStatusWarning` was switched off
    /// (FMI 2.0 lets an FMU stay silent in a category the host switched off).
    pub warnings_unlogged: u64,
    pub instances: u64,
    /// Instantiations answered NULL (bad arguments), each with a message.
    pub instantiations_refused: u64,
    /// Calls per function, in [`ALL`] order.
    pub per_function: [u64; 44],
}

impl Default for Totals {
    fn default() -> Self {
        Totals {
            sequences: 0,
            calls: 0,
            refused_logged: 0,
            refused_null_instance: 0,
            warnings_unlogged: 0,
            instances: 0,
            instantiations_refused: 0,
            per_function: [0; 44],
        }
    }
}

/// An instance of the other FMU, whose FMU state and serialized state
/// the fuzzed FMU is handed as foreign objects.
pub struct Foreign {
    api: abi::Api,
    c: Component,
    state: FmuState,
    blob: Vec<u8>,
    _host: Box<Host>,
    _callbacks: Box<CallbackFunctions>,
}

impl Foreign {
    pub fn new(fmu: &Fmu) -> Result<Foreign, String> {
        let host = Box::<Host>::default();
        let callbacks = Box::new(host.callbacks(false));
        let api = fmu.api;
        let name = c"foreign";
        let guid = CString::new(fmu.guid.clone()).map_err(|e| e.to_string())?;
        let uri = CString::new(fmu.resource_uri.clone()).map_err(|e| e.to_string())?;
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                abi::CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(format!(
                "{}: instantiate failed: {}",
                fmu.identifier,
                host.last_message()
            ));
        }
        let mut state: FmuState = std::ptr::null_mut();
        let mut size = 0usize;
        // SAFETY: a live instance and valid out-pointers; `blob` has `size` bytes.
        let blob = unsafe {
            (api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0);
            (api.enter_initialization_mode)(c);
            (api.exit_initialization_mode)(c);
            (api.get_fmu_state)(c, &mut state);
            (api.serialized_fmu_state_size)(c, state, &mut size);
            let mut blob = vec![0u8; size];
            (api.serialize_fmu_state)(c, state, blob.as_mut_ptr().cast(), size);
            blob
        };
        if state.is_null() || blob.is_empty() {
            return Err(format!(
                "{}: no FMU state: {}",
                fmu.identifier,
                host.last_message()
            ));
        }
        Ok(Foreign {
            api,
            c,
            state,
            blob,
            _host: host,
            _callbacks: callbacks,
        })
    }
}

impl Drop for Foreign {
    fn drop(&mut self) {
        // SAFETY: our live instance and its state.
        unsafe {
            (self.api.free_fmu_state)(self.c, &mut self.state);
            (self.api.free_instance)(self.c);
        }
    }
}

/// The seed of sequence `i`: every sequence can be replayed alone.
fn sequence_seed(seed: u64, i: u64) -> u64 {
    seed ^ i.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15)
}

/// Fuzz `fmu`; `foreign` (the other FMU's objects) may be absent.
pub fn run(fmu: &Fmu, foreign: Option<&Foreign>, cfg: &Config) -> Result<Totals, String> {
    let mut totals = Totals::default();
    for i in cfg.first..cfg.first + cfg.sequences {
        crash::enter(i, cfg.timeout_s);
        let rng = ChaCha8Rng::seed_from_u64(sequence_seed(cfg.seed, i));
        if let Err(why) = World::new(fmu, foreign, rng, cfg.trace, &mut totals).run() {
            crash::leave();
            if !cfg.trace {
                eprintln!("fmi-fuzz: the failing sequence, call by call:");
                let rng = ChaCha8Rng::seed_from_u64(sequence_seed(cfg.seed, i));
                let _ = World::new(fmu, foreign, rng, true, &mut Totals::default()).run();
            }
            return Err(format!(
                "{}: sequence {i} of seed {}: {why}\nreplay it with: fmi-fuzz fuzz --trace --seed {} --first {i} --sequences 1 <FMUs>",
                fmu.identifier, cfg.seed, cfg.seed
            ));
        }
        totals.sequences += 1;
    }
    crash::leave();
    Ok(totals)
}

/// One live instance as the host sees it.
struct Slot {
    c: Component,
    interface: c_int,
    /// [s] the host's time for this instance.
    t: f64,
    /// Position in the normal run ([`ops::script`]).
    script: usize,
    /// Whether the instance has a logger (a non-OK status must be logged).
    logs: bool,
    /// Whether its `logStatusWarning` category is on.
    warnings_on: bool,
    /// Its last call answered fmi2Error: the normal run resets it next.
    errored: bool,
    /// It answered fmi2Fatal: only fmi2FreeInstance is left.
    fatal: bool,
    /// Continuous states last read, for a plausible fmi2SetContinuousStates.
    x: Vec<f64>,
    _callbacks: Box<CallbackFunctions>,
    _name: CString,
}

/// An FMU state pointer the host holds.
#[derive(Clone, Copy)]
struct Saved {
    p: FmuState,
    owner: Component,
    /// Not yet freed (by fmi2FreeFMUstate or with its instance).
    live: bool,
    size: Option<usize>,
}

struct World<'a> {
    fmu: &'a Fmu,
    foreign: Option<&'a Foreign>,
    rng: ChaCha8Rng,
    host: Box<Host>,
    slots: Vec<Slot>,
    states: Vec<Saved>,
    /// Serialized states of this FMU seen so far.
    blobs: Vec<Vec<u8>>,
    /// Host memory that is not an FMU state, to pass as one.
    junk: Box<[u64; 32]>,
    trace: bool,
    totals: &'a mut Totals,
    instantiated: usize,
}

impl<'a> World<'a> {
    fn new(
        fmu: &'a Fmu,
        foreign: Option<&'a Foreign>,
        mut rng: ChaCha8Rng,
        trace: bool,
        totals: &'a mut Totals,
    ) -> Self {
        let junk = Box::new(std::array::from_fn(|_| rand::RngExt::random(&mut rng)));
        World {
            fmu,
            foreign,
            rng,
            host: Box::default(),
            slots: Vec::new(),
            states: Vec::new(),
            blobs: Vec::new(),
            junk,
            trace,
            totals,
            instantiated: 0,
        }
    }

    fn run(mut self) -> Result<(), String> {
        use rand::RngExt;
        let sane = self.rng.random_bool(0.9);
        self.op(Op::Instantiate, sane)?;
        let n = self.rng.random_range(5..=40);
        for _ in 0..n {
            let sane = self.rng.random_bool(0.5);
            let op = if sane {
                self.next_sane_op()
            } else {
                ALL[self.rng.random_range(0..ALL.len())]
            };
            self.op(op, sane)?;
        }
        // Often leave FMU states for fmi2FreeInstance to free.
        if self.rng.random_bool(0.5) {
            for _ in 0..self.states.len() {
                self.op(Op::FreeFmuState, true)?;
            }
        }
        while !self.slots.is_empty() {
            self.op(Op::FreeInstance, true)?;
        }
        Ok(())
    }

    /// The next call of a normal run of the first instance.
    fn next_sane_op(&mut self) -> Op {
        use rand::RngExt;
        let Some(slot) = self.slots.iter().find(|s| !s.fatal) else {
            return Op::Instantiate;
        };
        if slot.errored {
            return Op::Reset;
        }
        if self.rng.random_bool(0.15) {
            return ops::STATE_OPS[self.rng.random_range(0..ops::STATE_OPS.len())];
        }
        let (interface, k) = (slot.interface, slot.script);
        self.slots.iter_mut().find(|s| !s.fatal).unwrap().script += 1;
        ops::script(interface, self.fmu.nx > 0, k)
    }

    /// Print `what` when tracing.
    fn note(&self, what: impl FnOnce() -> String) {
        if self.trace {
            eprintln!("  {}", what());
        }
    }

    /// Run `call` on `c` and check what it returned and logged.
    fn checked(
        &mut self,
        op: Op,
        c: Component,
        call: impl FnOnce() -> Status,
    ) -> Result<Status, String> {
        let slot = self.slots.iter().position(|s| s.c == c && !c.is_null());
        let logs = slot.is_some_and(|i| self.slots[i].logs);
        let warnings_on = slot.is_some_and(|i| self.slots[i].warnings_on);
        let (before, malformed) = (self.host.messages(), self.host.malformed());
        let status = call();
        self.count(op);
        let logged = self.host.messages() - before;
        self.note(|| format!("    -> status {status}, {logged} message(s)"));
        if !(abi::OK..=abi::FATAL).contains(&status) {
            return Err(format!(
                "{op:?} returned {status}, which is not an fmi2Status"
            ));
        }
        if self.host.malformed() != malformed {
            return Err(format!(
                "{op:?} logged a malformed message: {:?}",
                self.host.last_message()
            ));
        }
        if status != abi::OK {
            if c.is_null() {
                self.totals.refused_null_instance += 1;
            } else if status == abi::WARNING && logged == 0 && !warnings_on {
                self.totals.warnings_unlogged += 1;
            } else if logs {
                if logged == 0 {
                    return Err(format!(
                        "{op:?} returned status {status} without a log message"
                    ));
                }
                self.totals.refused_logged += 1;
            }
        }
        if let Some(i) = slot {
            self.slots[i].errored = status == 3;
            self.slots[i].fatal |= status == abi::FATAL;
        }
        Ok(status)
    }

    fn count(&mut self, op: Op) {
        self.totals.calls += 1;
        self.totals.per_function[op as usize] += 1;
    }
}
