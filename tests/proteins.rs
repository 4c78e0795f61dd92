//! Real molecules: every `.xyzr` file of the shared data set and the repository's 1crn are
//! built and run through the invariant checker; counts and times are printed.
//!
//! The shared directory is `../shared/data/balls` beside the crate. If it is missing the tests
//! fail, unless `EVD_SKIP_SHARED=1`. Files of more than [`LARGE`] balls (1aon, 58,870) run in
//! release builds (also with debug assertions on, as in CI), or in debug builds with `EVD_FULL=1`.

mod common;

use common::*;
use evd::{Ball, Diagram, Options};
use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::Instant;

const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/balls");
const REPO_1CRN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/1crn.xyzr");
const LARGE: usize = 20_000;

fn env_is(name: &str, value: &str) -> bool {
    std::env::var(name).map(|v| v == value).unwrap_or(false)
}

/// Whether this test binary is optimized. `cfg!(debug_assertions)` alone is not enough: CI runs
/// `cargo test --release` with `CARGO_PROFILE_RELEASE_DEBUG_ASSERTIONS=true`, so the release
/// profile is also recognised by the binary's place, `target/[triple/]release/deps/`.
fn optimized_build() -> bool {
    if !cfg!(debug_assertions) {
        return true;
    }
    std::env::current_exe()
        .ok()
        .and_then(|p| {
            p.parent()
                .and_then(|deps| deps.parent())
                .map(|prof| prof.file_name().map(|n| n == "release").unwrap_or(false))
        })
        .unwrap_or(false)
}

fn load(path: &Path) -> Vec<Ball> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let balls = parse_xyzr(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(!balls.is_empty(), "{}: no balls", path.display());
    balls
}

/// Builds and checks one file; returns a one-line report.
fn run_file(path: &Path) -> String {
    let balls = load(path);
    let name = path.file_name().unwrap().to_string_lossy().to_string();
    let t0 = Instant::now();
    let d = Diagram::build(&balls, &Options::default())
        .unwrap_or_else(|e| panic!("{name}: build failed: {e}"));
    let t_build = t0.elapsed();
    let t1 = Instant::now();
    let s = match evd::check::check(&d) {
        Ok(s) => s,
        Err(msgs) => panic!(
            "{name}: checker found {} violation(s):\n  {}",
            msgs.len(),
            msgs.join("\n  ")
        ),
    };
    let t_check = t1.elapsed();
    // Molecular input is well conditioned: every vertex's emptiness is proven.
    assert_eq!(d.unproven_vertices(), &[] as &[u32], "{name}: vertices whose emptiness is not proven");
    // Protein sanity: every visible atom has a face; Euler-like count 4V = 2S + R is checked.
    let line = format!(
        "{name}: {} balls, build {:.3} s, check {:.3} s: {s}",
        balls.len(),
        t_build.as_secs_f64(),
        t_check.as_secs_f64()
    );
    println!("{line}");
    line
}

fn shared_files() -> Option<Vec<PathBuf>> {
    let dir = Path::new(SHARED);
    if !dir.is_dir() {
        if env_is("EVD_SKIP_SHARED", "1") {
            println!("{SHARED} missing; skipped (EVD_SKIP_SHARED=1)");
            return None;
        }
        panic!(
            "shared data directory {SHARED} is missing: the protein tests need ../shared/data/balls/*.xyzr \
             beside the crate (set EVD_SKIP_SHARED=1 to skip them)"
        );
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{SHARED}: {e}"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().map(|x| x == "xyzr").unwrap_or(false))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{SHARED} holds no .xyzr file");
    Some(files)
}

fn line_count(path: &Path) -> usize {
    std::fs::read_to_string(path)
        .map(|t| t.lines().filter(|l| !l.trim().is_empty()).count())
        .unwrap_or(0)
}

fn run_all(files: &[PathBuf]) {
    let mut failures = Vec::new();
    for f in files {
        if let Err(e) = catch_unwind(AssertUnwindSafe(|| run_file(f))) {
            let msg = e
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "panic".into());
            println!("{}: FAILED: {msg}", f.display());
            failures.push(format!("{}: {msg}", f.display()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} file(s) failed:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

#[test]
fn repo_1crn() {
    run_file(Path::new(REPO_1CRN));
}

#[test]
fn shared_sets() {
    let Some(files) = shared_files() else { return };
    let small: Vec<PathBuf> = files
        .into_iter()
        .filter(|f| line_count(f) <= LARGE)
        .collect();
    run_all(&small);
}

#[test]
fn shared_large_sets() {
    let Some(files) = shared_files() else { return };
    let large: Vec<PathBuf> = files
        .into_iter()
        .filter(|f| line_count(f) > LARGE)
        .collect();
    if !optimized_build() && !env_is("EVD_FULL", "1") {
        for f in &large {
            println!(
                "{}: skipped in a debug build (run with --release or EVD_FULL=1)",
                f.display()
            );
        }
        return;
    }
    run_all(&large);
}

/// Reversing the input order must give the same diagram up to renaming, except for
/// quadruples whose emptiness is a near-tie (decided by the oracle, not assumed).
#[test]
fn reversed_input_order_1crn() {
    let balls = load(Path::new(REPO_1CRN));
    let n = balls.len() as u32;
    let rev: Vec<Ball> = balls.iter().rev().copied().collect();
    let (d, _) = build_checked(&balls);
    let (r, _) = build_checked(&rev);
    let mut count: BTreeMap<[u32; 4], i64> = BTreeMap::new();
    for v in d.vertices() {
        *count.entry(v.balls).or_default() += 1;
    }
    for v in r.vertices() {
        let mut q = v.balls.map(|i| n - 1 - i);
        q.sort_unstable();
        *count.entry(q).or_default() -= 1;
    }
    let differ: Vec<[u32; 4]> = count
        .iter()
        .filter(|(_, &c)| c != 0)
        .map(|(q, _)| *q)
        .collect();
    let l = scene_scale(&balls);
    let (hidden, _, _) = hidden_balls(&balls);
    let mut real = Vec::new();
    for q in &differ {
        // The oracle's spheres and their emptiness margins.
        let tg = tangent_spheres(q.map(|i| &balls[i as usize]));
        let mut margins = Vec::new();
        for s in &tg.spheres {
            let m = (0..balls.len())
                .filter(|&j| !hidden[j] && !q.contains(&(j as u32)))
                .map(|j| dist(s.center, balls[j].center) - balls[j].radius - s.radius)
                .fold(f64::INFINITY, f64::min);
            margins.push(m / (l + s.radius.abs()));
        }
        if !(tg.degenerate || margins.iter().any(|m| m.abs() <= TIE_TOL)) {
            real.push((q, margins));
        }
    }
    println!(
        "1crn reversed: {} differing quadruple(s), {} not explained by near-ties",
        differ.len(),
        real.len()
    );
    assert!(
        real.is_empty(),
        "reversed input order changed vertices: {real:?}"
    );
}
