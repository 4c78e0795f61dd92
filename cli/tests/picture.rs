//! End-to-end tests of `evd picture`: the SVG is well-formed enough, holds one `<polyline>`
//! per run of edge polyline points inside the bound sphere (or one `<polygon>` per triangle of a region's mesh), and
//! usage errors exit 2.

use std::path::PathBuf;
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

use evd::geometry::edge_polyline;
use evd::{Ball, Bound, Diagram, Options, Resolution};

fn evd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_evd"))
        .args(args)
        .output()
        .expect("run evd")
}

fn ok(o: &Output) {
    assert_eq!(
        o.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn temp(name: &str) -> PathBuf {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("picture-{}-{n}-{name}", std::process::id()))
}

const CRAMBIN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/1crn.xyzr");

fn crambin() -> Vec<Ball> {
    std::fs::read_to_string(CRAMBIN)
        .unwrap()
        .lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            Ball::new([v[0], v[1], v[2]], v[3])
        })
        .collect()
}

/// The resolution `--max-edge-length 0.5 --bound 30` gives: the bound is centred at the
/// centre of the balls' bounding box.
fn resolution(balls: &[Ball]) -> Resolution {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for b in balls {
        for k in 0..3 {
            lo[k] = lo[k].min(b.center[k]);
            hi[k] = hi[k].max(b.center[k]);
        }
    }
    Resolution {
        max_edge_length: 0.5,
        bound: Bound {
            center: [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k])),
            radius: 30.0,
        },
    }
}

/// Runs `evd picture` on crambin with the resolution above; returns the SVG text.
fn picture(extra: &[&str]) -> String {
    let out = temp("p.svg");
    let mut args = vec![
        "picture",
        CRAMBIN,
        "--max-edge-length",
        "0.5",
        "--bound",
        "30",
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    ok(&evd(&args));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.starts_with("<svg "), "{}", &svg[..80.min(svg.len())]);
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<svg").count(), 1);
    assert_eq!(svg.matches("</svg>").count(), 1);
    assert_eq!(svg.matches('<').count(), svg.matches('>').count());
    assert!(svg.contains("viewBox=\"0 0 800 800\""));
    svg
}

/// Every coordinate pair in the `points` attributes lies inside the viewBox.
fn points_in_view(svg: &str) -> usize {
    let mut n = 0;
    for chunk in svg.split("points=\"").skip(1) {
        let list = chunk.split('"').next().unwrap();
        for pair in list.split_whitespace() {
            let (x, y) = pair.split_once(',').unwrap();
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!((0.0..=800.0).contains(&x) && (0.0..=800.0).contains(&y), "{pair}");
            n += 1;
        }
    }
    n
}

#[test]
fn edges_one_polyline_per_run_inside_the_bound() {
    let balls = crambin();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let res = resolution(&balls);
    let polylines: Vec<Vec<[f64; 3]>> = (0..d.edges().len())
        .map(|e| edge_polyline(&d, e, &res))
        .collect();
    // Only the runs of two or more consecutive points inside the bound sphere are drawn.
    let inside = |p: &[f64; 3]| {
        let d: f64 = (0..3).map(|k| (p[k] - res.bound.center[k]).powi(2)).sum();
        d <= res.bound.radius * res.bound.radius
    };
    let runs: Vec<&[[f64; 3]]> =
        polylines.iter().flat_map(|p| p.split(|q| !inside(q))).filter(|r| r.len() >= 2).collect();
    let kept = runs.len();
    let points: usize = runs.iter().map(|r| r.len()).sum();
    assert!(kept > 1000);
    for view in ["iso", "x", "y", "z"] {
        let svg = picture(&["--view", view]);
        assert_eq!(svg.matches("<polyline").count(), kept, "view {view}");
        assert_eq!(svg.matches("<polygon").count(), 0);
        assert_eq!(points_in_view(&svg), points);
        assert!(svg.contains(&format!("<!-- view {view} -->")));
    }
    // The default view is iso.
    assert!(picture(&[]).contains("<!-- view iso -->"));
}

#[test]
fn ball_one_polygon_per_triangle() {
    let balls = crambin();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let res = resolution(&balls);
    for ball in [0usize, 10, 100] {
        let triangles: usize = d
            .ball_faces(ball)
            .iter()
            .map(|&f| d.face_mesh(f as usize, &res).triangles.len())
            .sum();
        assert!(triangles > 0);
        let svg = picture(&["--ball", &ball.to_string(), "--view=z"]);
        assert_eq!(svg.matches("<polygon").count(), triangles, "ball {ball}");
        assert_eq!(svg.matches("<polyline").count(), 0);
        assert_eq!(points_in_view(&svg), 3 * triangles);
    }
}

#[test]
fn usage_errors_exit_2() {
    let out = temp("u.svg");
    let out = out.to_str().unwrap();
    for bad in [
        &["picture"][..],
        &["picture", CRAMBIN],
        &["picture", "-o"],
        &["picture", "-o", "a.png"],
        &["picture", "-o", out, "--view"],
        &["picture", "-o", out, "--view", "w"],
        &["picture", "-o", out, "--view=xy"],
        &["picture", "-o", out, "--ball", "-1"],
        &["picture", "-o", out, "--ball", "x"],
        &["picture", "-o", out, "--edges"],
        &["picture", "-o", out, "--measure"],
        &["picture", "-o", out, "--bound", "0"],
        &["picture", "-o", out, "--bogus"],
        &["stats", "--view", "x"],
    ] {
        let o = evd(bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
    }
    // A ball index past the end is bad input, also exit 2, and writes nothing.
    let o = evd(&["picture", "-o", out, "--ball", "327"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!std::path::Path::new(out).exists());
}
