//! `evd bench`: build time and peak memory on random balls at protein density.
//!
//! Each measurement runs in a child process (`evd bench-one ...`) so that its peak resident
//! set size belongs to that input alone.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use evd::{Ball, Diagram, Options};

use crate::args::{BenchInput, Source};
use crate::Failure;

/// Volume per ball (Å^3), about that of atoms in a protein.
const VOLUME_PER_BALL: f64 = 18.0;
const RADIUS_MIN: f64 = 1.2;
const RADIUS_MAX: f64 = 1.9;
const SIZES: [usize; 4] = [1_000, 10_000, 100_000, 1_000_000];

/// splitmix64 (Steele, Lea & Flood 2014): tiny, deterministic, good enough for test inputs.
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// `n` balls uniform in a cube of side (18 n)^(1/3) with radii uniform in [1.2, 1.9].
pub fn random_balls(n: usize, seed: u64) -> Vec<Ball> {
    let side = (VOLUME_PER_BALL * n as f64).cbrt();
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let c = [
                rng.next_f64() * side,
                rng.next_f64() * side,
                rng.next_f64() * side,
            ];
            Ball::new(c, RADIUS_MIN + (RADIUS_MAX - RADIUS_MIN) * rng.next_f64())
        })
        .collect()
}

/// Peak resident set size of this process so far, KiB (`getrusage(RUSAGE_SELF).ru_maxrss`).
fn peak_rss_kib() -> u64 {
    // SAFETY: getrusage only writes the struct we pass; an all-zero rusage is a valid value.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut usage) } != 0 {
        return 0;
    }
    let maxrss = usage.ru_maxrss.max(0) as u64;
    if cfg!(target_os = "macos") {
        maxrss / 1024 // bytes there, KiB on Linux and the BSDs
    } else {
        maxrss
    }
}

/// Current resident set size, KiB (VmRSS in /proc/self/status), where available.
fn current_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// The hidden `bench-one` command: prints one line of `key=value` pairs for the parent.
pub fn run_one(what: &BenchInput) -> Result<(), Failure> {
    let balls = match what {
        BenchInput::Random { n, seed } => random_balls(*n, *seed),
        BenchInput::File(path) => {
            let source = Source::File(path.clone());
            crate::input::read(&source, &Default::default())?.balls
        }
    };
    let before_kib = current_rss_kib().unwrap_or_else(peak_rss_kib);
    let start = Instant::now();
    let d = Diagram::build(&balls, &Options::default())
        .map_err(|e| Failure::Build(format!("build of {} balls failed: {e}", balls.len())))?;
    let seconds = start.elapsed().as_secs_f64();
    let peak_kib = peak_rss_kib();
    println!(
        "n={} seconds={seconds} vertices={} edges={} peak_kib={peak_kib} before_kib={before_kib}",
        balls.len(),
        d.vertices().len(),
        d.edges().len()
    );
    drop(d);
    Ok(())
}

struct Measurement {
    n: u64,
    seconds: f64,
    vertices: u64,
    edges: u64,
    peak_kib: u64,
    before_kib: u64,
}

fn parse_measurement(line: &str) -> Option<Measurement> {
    let mut m = Measurement {
        n: 0,
        seconds: 0.0,
        vertices: 0,
        edges: 0,
        peak_kib: 0,
        before_kib: 0,
    };
    let mut seen = 0;
    for pair in line.split_whitespace() {
        let (k, v) = pair.split_once('=')?;
        match k {
            "n" => m.n = v.parse().ok()?,
            "seconds" => m.seconds = v.parse().ok()?,
            "vertices" => m.vertices = v.parse().ok()?,
            "edges" => m.edges = v.parse().ok()?,
            "peak_kib" => m.peak_kib = v.parse().ok()?,
            "before_kib" => m.before_kib = v.parse().ok()?,
            _ => continue,
        }
        seen += 1;
    }
    (seen == 6).then_some(m)
}

/// The large protein of the shared data set beside the repository (GroEL–GroES, 58 870
/// balls), if present. This crate lives in `<repo>/cli`, so the data is at `../../shared`.
fn large_protein() -> PathBuf {
    let cli = Path::new(env!("CARGO_MANIFEST_DIR"));
    let repo = cli.parent().unwrap_or(cli);
    repo.parent()
        .unwrap_or(repo)
        .join("shared/data/balls/1aon.xyzr")
}

/// The `bench` command.
pub fn run(max: usize, seed: u64) -> Result<(), Failure> {
    let exe = std::env::current_exe()
        .map_err(|e| Failure::Io(format!("cannot find own executable: {e}")))?;
    let mut sizes: Vec<usize> = SIZES.iter().copied().filter(|&n| n <= max).collect();
    if !SIZES.contains(&max) && max < *SIZES.last().unwrap() {
        sizes.push(max);
    }
    let mut jobs: Vec<(String, Vec<String>)> = sizes
        .iter()
        .map(|n| {
            (
                format!("random n={n}"),
                vec!["random".into(), n.to_string(), seed.to_string()],
            )
        })
        .collect();
    let protein = large_protein();
    let protein_note = if protein.is_file() {
        jobs.push((
            "1aon.xyzr".into(),
            vec!["file".into(), protein.display().to_string()],
        ));
        None
    } else {
        Some(format!("note: {} not found; skipped", protein.display()))
    };

    println!(
        "evd {} bench: random balls, one per {VOLUME_PER_BALL} A^3 in a cube, radii uniform in [{RADIUS_MIN}, {RADIUS_MAX}], seed {seed}",
        evd::VERSION
    );
    if cfg!(debug_assertions) {
        println!("warning: this binary has debug assertions on; timings are not representative");
    }
    println!(
        "{:<16} {:>9} {:>10} {:>10} {:>10} {:>11} {:>11} {:>8}",
        "input", "n", "build_s", "vertices", "edges", "peak_kib", "build_kib", "B/ball"
    );
    let mut failures = 0;
    for (label, args) in &jobs {
        let out = Command::new(&exe)
            .arg("bench-one")
            .args(args)
            .output()
            .map_err(|e| Failure::Io(format!("cannot run {}: {e}", exe.display())))?;
        let stdout = String::from_utf8_lossy(&out.stdout);
        match parse_measurement(stdout.trim()).filter(|_| out.status.success()) {
            Some(m) => {
                let build_kib = m.peak_kib.saturating_sub(m.before_kib);
                let per_ball = if m.n > 0 {
                    build_kib as f64 * 1024.0 / m.n as f64
                } else {
                    0.0
                };
                println!(
                    "{label:<16} {:>9} {:>10.4} {:>10} {:>10} {:>11} {:>11} {per_ball:>8.0}",
                    m.n, m.seconds, m.vertices, m.edges, m.peak_kib, build_kib
                );
            }
            None => {
                failures += 1;
                let stderr = String::from_utf8_lossy(&out.stderr);
                let why = stderr
                    .lines()
                    .next()
                    .unwrap_or("no output")
                    .trim_start_matches("evd: ");
                println!("{label:<16} failed ({}): {why}", out.status);
            }
        }
    }
    if let Some(note) = protein_note {
        println!("{note}");
    }
    println!("peak_kib:  peak RSS of the child process that made the input and built the diagram (ru_maxrss)");
    println!("build_kib: peak_kib minus the RSS just before Diagram::build: the build's working memory and");
    println!("           the finished diagram, without the input array");
    println!("B/ball:    build_kib * 1024 / n");
    if failures > 0 {
        return Err(Failure::Build(format!(
            "bench: {failures} of {} runs failed",
            jobs.len()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_reference_values() {
        // First outputs for seed 0 (from the reference implementation).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn random_balls_in_range() {
        let balls = random_balls(1000, 5);
        let side = (18.0f64 * 1000.0).cbrt();
        assert!(balls
            .iter()
            .all(|b| b.center.iter().all(|&c| (0.0..side).contains(&c))
                && (RADIUS_MIN..=RADIUS_MAX).contains(&b.radius)));
        assert_eq!(balls, random_balls(1000, 5));
        assert_ne!(balls, random_balls(1000, 6));
    }

    #[test]
    fn measurement_line() {
        let m = parse_measurement("n=5 seconds=0.5 vertices=3 edges=4 peak_kib=100 before_kib=60")
            .unwrap();
        assert_eq!(
            (m.n, m.vertices, m.edges, m.peak_kib, m.before_kib),
            (5, 3, 4, 100, 60)
        );
        assert!(parse_measurement("n=5").is_none());
    }
}
