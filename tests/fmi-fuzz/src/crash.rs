//! What the fuzzer says when an FMU takes the process down: a signal
//! handler (and an alarm as a watchdog against a hanging call) that prints
//! which sequence was running and how to replay it, then dies with the
//! signal. Everything the handler touches is set up before and written
//! with `write(2)`, which is async-signal-safe.

use std::sync::atomic::{AtomicU64, Ordering::Relaxed};
use std::sync::OnceLock;

static SEQUENCE: AtomicU64 = AtomicU64::new(u64::MAX);
static SEED: AtomicU64 = AtomicU64::new(0);
/// The replay command without the seed and sequence numbers.
static REPLAY: OnceLock<(Vec<u8>, Vec<u8>)> = OnceLock::new();

const SIGNALS: [libc::c_int; 6] = [
    libc::SIGSEGV,
    libc::SIGBUS,
    libc::SIGILL,
    libc::SIGFPE,
    libc::SIGABRT,
    libc::SIGALRM,
];

/// Install the handlers; `fmus` are the archive arguments of the run.
pub fn install(seed: u64, fmus: &[String]) {
    SEED.store(seed, Relaxed);
    let _ = REPLAY.set((
        b"\nfmi-fuzz: replay it with: fmi-fuzz fuzz --trace --sequences 1 --seed ".to_vec(),
        format!(" {}\n", fmus.join(" ")).into_bytes(),
    ));
    for sig in SIGNALS {
        // SAFETY: a plain sigaction with a handler that only uses
        // async-signal-safe calls; SA_RESETHAND restores the default so
        // the re-raised signal ends the process.
        unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = handler as extern "C" fn(libc::c_int) as usize;
            action.sa_flags = libc::SA_RESETHAND | libc::SA_NODEFER;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(sig, &action, std::ptr::null_mut());
        }
    }
}

/// Mark the start of sequence `i` and give it `timeout_s` seconds.
pub fn enter(i: u64, timeout_s: u32) {
    SEQUENCE.store(i, Relaxed);
    // SAFETY: alarm only arms a timer.
    unsafe { libc::alarm(timeout_s) };
}

/// No sequence is running (between FMUs and at the end).
pub fn leave() {
    SEQUENCE.store(u64::MAX, Relaxed);
    // SAFETY: alarm(0) disarms the timer.
    unsafe { libc::alarm(0) };
}

fn write_all(bytes: &[u8]) {
    // SAFETY: write(2) on stderr from a buffer we own.
    unsafe { libc::write(2, bytes.as_ptr().cast(), bytes.len()) };
}

fn write_number(mut n: u64) {
    let mut buf = [0u8; 20];
    let mut i = buf.len();
    loop {
        i -= 1;
        buf[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    write_all(&buf[i..]);
}

extern "C" fn handler(sig: libc::c_int) {
    let i = SEQUENCE.load(Relaxed);
    write_all(if sig == libc::SIGALRM {
        b"\nfmi-fuzz: FAILED: a call hung (watchdog alarm) in sequence "
    } else {
        b"\nfmi-fuzz: FAILED: crashed with signal "
    });
    if sig != libc::SIGALRM {
        write_number(sig as u64);
        write_all(b" in sequence ");
    }
    write_number(i);
    if let Some((head, tail)) = REPLAY.get() {
        write_all(head);
        write_number(SEED.load(Relaxed));
        write_all(b" --first ");
        write_number(i);
        write_all(tail);
    }
    // SAFETY: re-raise with the default action (SA_RESETHAND) to die of it.
    unsafe { libc::raise(sig) };
}
