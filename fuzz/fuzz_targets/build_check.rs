//! Fuzz target: decoded ball sets through the C entry point `evd_build` (see `src/lib.rs` for
//! the input layout and the checks). A panic, a wrong status, a C view that differs from the
//! Rust build, or an invariant-checker failure is a crash (with `EVD_FUZZ_CHECKER=count` checker
//! failures are counted per kind instead, and the first three printed). `EVD_FUZZ_KINDS` restricts the input
//! kinds (see `evd_fuzz::kinds_from_env`). `EVD_ERR_DEGENERATE` is allowed and
//! counted; the counts per input kind are printed to stderr when the fuzzer exits.
#![no_main]

use evd_fuzz::{
    count_checker_failures_from_env, decode_among, kinds_from_env, run_with, Kind, Outcome, Stats,
};
use libfuzzer_sys::fuzz_target;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Once, OnceLock};

static STATS: Stats = Stats::new();
static AT_EXIT: Once = Once::new();
static KINDS: OnceLock<Vec<Kind>> = OnceLock::new();
static COUNT_CHECKER: OnceLock<bool> = OnceLock::new();
static SHOWN: AtomicUsize = AtomicUsize::new(0);

extern "C" {
    fn atexit(f: extern "C" fn()) -> std::os::raw::c_int;
}

extern "C" fn print_stats() {
    eprint!("{}", STATS.report());
}

fuzz_target!(|data: &[u8]| {
    AT_EXIT.call_once(|| {
        // SAFETY: registers a plain function; libFuzzer leaves through exit() at the end of a run.
        unsafe { atexit(print_stats) };
    });
    let kinds = KINDS.get_or_init(kinds_from_env);
    let input = decode_among(data, kinds);
    match run_with(
        &input,
        *COUNT_CHECKER.get_or_init(count_checker_failures_from_env),
    ) {
        Ok(outcome) => {
            if let Outcome::CheckerFailure(m) = &outcome {
                // Counted, not a crash; the first few are shown for the log.
                if SHOWN.fetch_add(1, Ordering::Relaxed) < 3 {
                    eprintln!("evd-fuzz: checker failure (counted):\n{m}");
                }
            }
            STATS.record(input.kind, &outcome);
        }
        Err(finding) => panic!("{finding}"),
    }
});
