//! Helpers shared by the CLI's end-to-end tests: running the binary, fresh temporary paths,
//! and the bundled crambin balls.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

use evd::Ball;

/// Runs `evd` with `args` and no standard input.
pub fn evd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_evd")).args(args).output().expect("run evd")
}

/// Asserts exit status 0, showing stderr otherwise.
pub fn ok(o: &Output) {
    assert_eq!(o.status.code(), Some(0), "stderr: {}", String::from_utf8_lossy(&o.stderr));
}

/// A fresh path under the target's temporary directory, named after the test binary.
pub fn temp(name: &str) -> PathBuf {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("{}-{}-{n}-{name}", env!("CARGO_CRATE_NAME"), std::process::id()))
}

/// The sample the repository ships.
pub const CRAMBIN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/1crn.xyzr");

/// Balls of an `x y z r` text (`#` comments and blank lines skipped).
pub fn parse_balls(text: &str) -> Vec<Ball> {
    text.lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            Ball::new([v[0], v[1], v[2]], v[3])
        })
        .collect()
}

/// The balls of [`CRAMBIN`].
pub fn crambin_balls() -> Vec<Ball> {
    parse_balls(&std::fs::read_to_string(CRAMBIN).unwrap())
}
