//! End-to-end tests of the `evd` binary.
//!
//! The parsing and usage tests need no diagram. Those marked "needs the tracer" check the
//! output of `Diagram::build` and fail while the build reports an internal error.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

fn evd(args: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_evd"));
    cmd.args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
    cmd.stdin(if stdin.is_some() {
        Stdio::piped()
    } else {
        Stdio::null()
    });
    let mut child = cmd.spawn().expect("spawn evd");
    if let Some(bytes) = stdin {
        // A child that fails early may close stdin first; that is not a test failure.
        let _ = child.stdin.take().unwrap().write_all(bytes);
    }
    child.wait_with_output().expect("wait for evd")
}

/// Writes `text` to a fresh file under the target's temporary directory.
fn temp_file(text: &[u8]) -> PathBuf {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("cli-{}-{n}.xyzr", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}
fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn sample_text() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../data/1crn.xyzr")).unwrap()
}

/// A small input with a few vertices (the library's doc example), with comments and blanks.
const FIVE_BALLS: &str = "# five balls\n\
    \n\
    0 0 0 1.0   # first\n\
    4 0 0 1.2\r\n\
    \t0 4 0 0.8\n\
    # a comment between\n\
    0 0 4 1.0#no space\n\
    3 3 3 1.1\n\
    \n";

// ---------------------------------------------------------------- bad input (no tracer needed)

/// Asserts exit 2, nothing on stdout, and `evd: NAME:LINE: ...` (containing `needle`) on stderr.
fn assert_bad_line(o: &Output, name: &str, line: usize, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "stderr: {}", stderr(o));
    assert!(
        o.stdout.is_empty(),
        "stdout must be empty, got {:?}",
        stdout(o)
    );
    let err = stderr(o);
    let prefix = format!("evd: {name}:{line}: ");
    assert!(err.starts_with(&prefix), "expected {prefix:?}, got {err:?}");
    assert!(err.contains(needle), "expected {needle:?} in {err:?}");
}

#[test]
fn bad_lines_exit_2_with_file_and_line() {
    let cases: [(&str, usize, &str); 8] = [
        ("1 2 3 1\n1 2 3\n", 2, "found 3"),
        ("# c\n\n1 2 3 1 7\n", 3, "found 5"),
        ("1 2 3 1\n\n\n1 2 zz 1\n", 4, "zz"),
        ("1 2 3 nan\n", 1, "not finite"),
        ("inf 2 3 1\n", 1, "not finite"),
        ("1 1e999 3 1\n", 1, "not finite"),
        ("1 2 3 1\n1 2 3 -0.5\n", 2, "negative"),
        ("0 0 0 1\n1 2 3 1,5\n", 2, "1,5"),
    ];
    for (text, line, needle) in cases {
        let path = temp_file(text.as_bytes());
        let name = path.display().to_string();
        for command in ["stats", "vertices"] {
            assert_bad_line(&evd(&[command, &name], None), &name, line, needle);
        }
    }
}

#[test]
fn bad_line_on_stdin() {
    let o = evd(&["vertices", "-"], Some(b"# ok\n1 2 3 1\n1 2 3\n"));
    assert_bad_line(&o, "<stdin>", 3, "found 3");
}

#[test]
fn invalid_utf8_is_a_bad_line() {
    let o = evd(&["stats", "-"], Some(b"1 2 3 1\n\xff\xfe 1 1 1\n"));
    assert_bad_line(&o, "<stdin>", 2, "UTF-8");
}

#[test]
fn missing_file_exits_2() {
    let o = evd(&["stats", "/nonexistent/evd-no-such-file.xyzr"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    assert!(
        stderr(&o).contains("/nonexistent/evd-no-such-file.xyzr"),
        "{}",
        stderr(&o)
    );
}

/// Comments, blank lines, CRLF and tabs are not parse errors. Without the tracer the build
/// then fails with exit 1; with it the run succeeds. Either way the status is not 2.
#[test]
fn comments_and_blank_lines_are_not_parse_errors() {
    let path = temp_file(FIVE_BALLS.as_bytes());
    let o = evd(&["stats", path.to_str().unwrap()], None);
    assert_ne!(o.status.code(), Some(2), "stderr: {}", stderr(&o));
    let o = evd(&["stats", "-"], Some(FIVE_BALLS.as_bytes()));
    assert_ne!(o.status.code(), Some(2), "stderr: {}", stderr(&o));
}

// ---------------------------------------------------------------- usage (no tracer needed)

#[test]
fn usage_errors_exit_2() {
    for args in [
        &[][..],
        &["frobnicate"],
        &["stats", "a.xyzr", "b.xyzr"],
        &["vertices", "--no-such-option"],
        &["stats", "--grid-cell"],
        &["stats", "--grid-cell", "-1"],
        &["bench", "--max", "zero"],
        &["bench", "--seed"],
    ] {
        let o = evd(args, None);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{args:?}");
        assert!(stderr(&o).starts_with("evd: "), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn help_and_version() {
    for flag in ["--help", "-h", "help"] {
        let o = evd(&[flag], None);
        assert!(o.status.success());
        let text = stdout(&o);
        for word in ["Usage", "vertices", "stats", "bench", "FILE"] {
            assert!(text.contains(word), "{flag}: {word} missing");
        }
    }
    let o = evd(&["stats", "--help"], None);
    assert!(o.status.success() && stdout(&o).contains("Usage"));
    for flag in ["--version", "-V"] {
        let o = evd(&[flag], None);
        assert!(o.status.success());
        assert_eq!(stdout(&o), format!("evd {}\n", env!("CARGO_PKG_VERSION")));
    }
}

// ---------------------------------------------------------------- output (needs the tracer)

struct VertexLine {
    balls: [u32; 4],
    center: [f64; 3],
    radius: f64,
    fields: Vec<String>,
}

fn parse_vertices(text: &str) -> Vec<VertexLine> {
    text.lines()
        .map(|line| {
            let fields: Vec<String> = line.split(' ').map(str::to_owned).collect();
            assert_eq!(fields.len(), 8, "line {line:?}");
            let balls = [0, 1, 2, 3].map(|k| fields[k].parse::<u32>().unwrap());
            let f = |k: usize| {
                fields[k]
                    .parse::<f64>()
                    .unwrap_or_else(|_| panic!("line {line:?}"))
            };
            VertexLine {
                balls,
                center: [f(4), f(5), f(6)],
                radius: f(7),
                fields,
            }
        })
        .collect()
}

/// Significant digits written in a decimal or scientific number.
fn significant_digits(field: &str) -> usize {
    let mantissa = field.split(['e', 'E']).next().unwrap();
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let trimmed = digits.trim_start_matches('0');
    if trimmed.is_empty() {
        digits.len() // zero: count the digits written
    } else {
        trimmed.len()
    }
}

fn parse_balls(text: &str) -> Vec<[f64; 4]> {
    text.lines()
        .map(|l| l.split('#').next().unwrap())
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect()
}

fn check_vertices(text: &str, balls: &[[f64; 4]]) -> usize {
    let vertices = parse_vertices(text);
    for v in &vertices {
        assert!(
            v.balls.windows(2).all(|w| w[0] < w[1]),
            "indices not ascending: {:?}",
            v.balls
        );
        assert!(
            (v.balls[3] as usize) < balls.len(),
            "index out of range: {:?}",
            v.balls
        );
        for field in &v.fields[4..] {
            assert!(
                significant_digits(field) >= 9,
                "too few digits in {field:?}"
            );
        }
        // The printed numbers describe a sphere tangent to the four balls.
        for &b in &v.balls {
            let [x, y, z, r] = balls[b as usize];
            let d =
                ((v.center[0] - x).powi(2) + (v.center[1] - y).powi(2) + (v.center[2] - z).powi(2))
                    .sqrt();
            let err = (d - r - v.radius).abs();
            assert!(
                err <= 1e-6 * (1.0 + d),
                "vertex {:?}: ball {b} off by {err}",
                v.balls
            );
        }
    }
    for w in vertices.windows(2) {
        assert!(
            w[0].balls <= w[1].balls,
            "lines not sorted: {:?} before {:?}",
            w[0].balls,
            w[1].balls
        );
    }
    vertices.len()
}

/// Parses the flat `{"key":number,...}` object of `evd stats`.
fn parse_stats(text: &str) -> Vec<(String, f64)> {
    assert_eq!(text.matches('\n').count(), 1, "one line: {text:?}");
    let body = text
        .trim_end()
        .strip_prefix('{')
        .and_then(|t| t.strip_suffix('}'))
        .expect("a JSON object");
    body.split(',')
        .map(|pair| {
            let (k, v) = pair.split_once(':').expect("key:value");
            let key = k
                .strip_prefix('"')
                .and_then(|k| k.strip_suffix('"'))
                .expect("quoted key");
            (
                key.to_owned(),
                v.parse::<f64>()
                    .unwrap_or_else(|_| panic!("number for {key}: {v}")),
            )
        })
        .collect()
}

fn stat(stats: &[(String, f64)], key: &str) -> f64 {
    stats
        .iter()
        .find(|(k, _)| k == key)
        .unwrap_or_else(|| panic!("missing key {key}"))
        .1
}

const STATS_KEYS: [&str; 12] = [
    "balls",
    "hidden",
    "vertices",
    "edges",
    "faces",
    "components",
    "seconds",
    "edges_segment",
    "edges_ray",
    "edges_line",
    "edges_closed",
    "bounded_regions",
];

#[test]
fn default_sample_stats_has_all_keys() {
    let o = evd(&["stats"], None);
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    let stats = parse_stats(&stdout(&o));
    for key in STATS_KEYS {
        let v = stat(&stats, key);
        assert!(v >= 0.0 && v.is_finite(), "{key} = {v}");
    }
    assert_eq!(stat(&stats, "balls"), 327.0);
    assert!(stat(&stats, "vertices") > 0.0);
    let by_kind: f64 = ["edges_segment", "edges_ray", "edges_line", "edges_closed"]
        .iter()
        .map(|k| stat(&stats, k))
        .sum();
    assert_eq!(by_kind, stat(&stats, "edges"));
    assert!(stat(&stats, "hidden") + stat(&stats, "bounded_regions") <= 327.0);
}

#[test]
fn default_sample_vertices_sorted_and_precise() {
    let o = evd(&["vertices"], None);
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    let n = check_vertices(&stdout(&o), &parse_balls(&sample_text()));
    let stats = parse_stats(&stdout(&evd(&["stats"], None)));
    assert_eq!(n as f64, stat(&stats, "vertices"));
}

#[test]
fn stdin_dash_matches_file_and_default() {
    let from_default = evd(&["vertices"], None);
    assert!(
        from_default.status.success(),
        "stderr: {}",
        stderr(&from_default)
    );
    let from_stdin = evd(&["vertices", "-"], Some(sample_text().as_bytes()));
    assert!(
        from_stdin.status.success(),
        "stderr: {}",
        stderr(&from_stdin)
    );
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/1crn.xyzr");
    let from_file = evd(&["vertices", path], None);
    assert_eq!(from_stdin.stdout, from_default.stdout);
    assert_eq!(from_file.stdout, from_default.stdout);
}

#[test]
fn comments_and_blank_lines_accepted() {
    let o = evd(&["stats", "-"], Some(FIVE_BALLS.as_bytes()));
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    let stats = parse_stats(&stdout(&o));
    assert_eq!(stat(&stats, "balls"), 5.0);
    assert_eq!(stat(&stats, "hidden"), 0.0);
    assert!(stat(&stats, "vertices") >= 2.0);
    let o = evd(&["vertices", "-"], Some(FIVE_BALLS.as_bytes()));
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    assert_eq!(
        check_vertices(&stdout(&o), &parse_balls(FIVE_BALLS)) as f64,
        stat(&stats, "vertices")
    );
}

#[test]
fn empty_input_gives_empty_diagram() {
    let o = evd(&["vertices", "-"], Some(b"# nothing\n\n"));
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    assert!(o.stdout.is_empty());
    let o = evd(&["stats", "-"], Some(b""));
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    let stats = parse_stats(&stdout(&o));
    for key in STATS_KEYS.iter().filter(|k| **k != "seconds") {
        assert_eq!(stat(&stats, key), 0.0, "{key}");
    }
}

#[test]
fn bench_one_reports_a_measurement() {
    let o = evd(&["bench-one", "random", "300", "1"], None);
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    let line = stdout(&o);
    for key in [
        "n=300 ",
        "seconds=",
        "vertices=",
        "edges=",
        "peak_kib=",
        "before_kib=",
    ] {
        assert!(line.contains(key), "{key} missing in {line:?}");
    }
}
