//! Independent brute force: the diagram's vertices must be exactly the empty tangent spheres of
//! all quadruples of visible balls (solved by the tests' own solver in `common`).

mod common;

use common::*;
use evd::Ball;
use std::panic::{catch_unwind, AssertUnwindSafe};

// ------------------------------------------------------------------------------------------
// The oracle's own solver, checked without the crate
// ------------------------------------------------------------------------------------------

/// The alternative formulation from the textbook: with `c_0` subtracted the centre is linear in
/// t, `x = u + t w`, when the 3x3 matrix of centre differences is invertible; substituting into
/// `|x − c_0|² = (t + r_0)²` gives a quadratic in t.
fn tangent_by_linear_t(b: [&Ball; 4]) -> Option<Vec<([f64; 3], f64)>> {
    let c0 = b[0].center;
    let r0 = b[0].radius;
    let d: Vec<[f64; 3]> = (1..4).map(|i| sub(b[i].center, c0)).collect();
    // d_i · x' = (|d_i|² − r_i² + r_0²)/2 − t (r_i − r_0)
    let rhs0: Vec<f64> = (0..3)
        .map(|i| 0.5 * (dot(d[i], d[i]) - b[i + 1].radius.powi(2) + r0 * r0))
        .collect();
    let rhs1: Vec<f64> = (0..3).map(|i| -(b[i + 1].radius - r0)).collect();
    let det = |a: [f64; 3], bb: [f64; 3], c: [f64; 3]| {
        a[0] * (bb[1] * c[2] - bb[2] * c[1]) - a[1] * (bb[0] * c[2] - bb[2] * c[0])
            + a[2] * (bb[0] * c[1] - bb[1] * c[0])
    };
    let dm = det(d[0], d[1], d[2]);
    let scale = d.iter().map(|v| norm(*v)).fold(0.0, f64::max);
    if dm.abs() < 1e-6 * scale.powi(3) {
        return None;
    }
    let solve = |rhs: &[f64]| -> [f64; 3] {
        let mut x = [0.0; 3];
        for j in 0..3 {
            let mut m = [d[0], d[1], d[2]];
            for i in 0..3 {
                m[i][j] = rhs[i];
            }
            x[j] = det(m[0], m[1], m[2]) / dm;
        }
        x
    };
    let u = solve(&rhs0);
    let w = solve(&rhs1);
    let a = dot(w, w) - 1.0;
    let bq = 2.0 * (dot(u, w) - r0);
    let c = dot(u, u) - r0 * r0;
    let mut ts = Vec::new();
    if a.abs() < 1e-14 {
        ts.push(-c / bq);
    } else {
        let disc = bq * bq - 4.0 * a * c;
        if disc >= 0.0 {
            ts.push((-bq + disc.sqrt()) / (2.0 * a));
            ts.push((-bq - disc.sqrt()) / (2.0 * a));
        }
    }
    Some(
        ts.into_iter()
            .filter(|t| b.iter().all(|bi| t + bi.radius >= 0.0))
            .map(|t| {
                (
                    [
                        c0[0] + u[0] + t * w[0],
                        c0[1] + u[1] + t * w[1],
                        c0[2] + u[2] + t * w[2],
                    ],
                    t,
                )
            })
            .collect(),
    )
}

#[test]
fn oracle_solver_agrees_with_linear_in_t_formulation() {
    let mut rng = Rng::new(7);
    let mut compared = 0;
    let mut two = 0;
    for _ in 0..20000 {
        let balls = random_balls(&mut rng, 4, 10.0, 0.0, 3.0);
        let q = [&balls[0], &balls[1], &balls[2], &balls[3]];
        let (hidden, _, _) = hidden_balls(&balls);
        if hidden.iter().any(|&h| h) {
            continue;
        }
        let tg = tangent_spheres(q);
        assert!(!tg.degenerate);
        let Some(alt) = tangent_by_linear_t(q) else {
            continue;
        };
        if tg.spheres.iter().any(|s| s.shaky) {
            continue;
        }
        let l = scene_scale(&balls);
        for s in &tg.spheres {
            for bi in &q {
                let e = (dist(s.center, bi.center) - bi.radius - s.radius).abs();
                assert!(
                    e <= 1e-12 * (l + s.radius.abs()),
                    "residual {e} for {:?}",
                    balls
                );
            }
        }
        // The linear-in-t formulation is less accurate; compare loosely.
        if tg.spheres.len() != alt.len() {
            // Accept disagreement only where the alternative is ill-conditioned (huge t).
            assert!(
                alt.iter()
                    .chain(
                        tg.spheres
                            .iter()
                            .map(|s| (s.center, s.radius))
                            .collect::<Vec<_>>()
                            .iter()
                    )
                    .any(|(_, t)| t.abs() > 1e4 * l),
                "count mismatch {} vs {}: {:?} vs {:?} for {}",
                tg.spheres.len(),
                alt.len(),
                tg.spheres,
                alt,
                format_balls(&balls)
            );
            continue;
        }
        let mut mine: Vec<f64> = tg.spheres.iter().map(|s| s.radius).collect();
        let mut other: Vec<f64> = alt.iter().map(|a| a.1).collect();
        mine.sort_by(f64::total_cmp);
        other.sort_by(f64::total_cmp);
        for (a, b) in mine.iter().zip(&other) {
            assert!(
                (a - b).abs() <= 1e-6 * (l + a.abs()),
                "{a} vs {b} for {}",
                format_balls(&balls)
            );
        }
        compared += 1;
        if mine.len() == 2 {
            two += 1;
        }
    }
    assert!(compared > 10000, "compared only {compared}");
    assert!(two > 100, "only {two} quadruples with two spheres");
    println!("oracle solver: {compared} quadruples compared, {two} with two tangent spheres");
}

#[test]
fn oracle_solver_known_cases() {
    // Regular tetrahedron, equal radii: one sphere at the centroid (the linear case).
    let b = [
        Ball::new([1.0, 1.0, 1.0], 0.5),
        Ball::new([1.0, -1.0, -1.0], 0.5),
        Ball::new([-1.0, 1.0, -1.0], 0.5),
        Ball::new([-1.0, -1.0, 1.0], 0.5),
    ];
    let tg = tangent_spheres([&b[0], &b[1], &b[2], &b[3]]);
    assert_eq!(tg.spheres.len(), 1, "{:?}", tg);
    assert!(norm(tg.spheres[0].center) < 1e-14);
    assert!((tg.spheres[0].radius - (3f64.sqrt() - 0.5)).abs() < 1e-14);

    // Coplanar centres, unequal radii: a mirror pair.
    let b = [
        Ball::new([0.0, 0.0, 0.0], 1.0),
        Ball::new([4.0, 0.0, 0.0], 1.5),
        Ball::new([0.0, 5.0, 0.0], 0.7),
        Ball::new([4.5, 4.0, 0.0], 1.2),
    ];
    let tg = tangent_spheres([&b[0], &b[1], &b[2], &b[3]]);
    assert_eq!(tg.spheres.len(), 2, "{:?}", tg);
    let (s0, s1) = (tg.spheres[0], tg.spheres[1]);
    assert!((s0.center[2] + s1.center[2]).abs() < 1e-12 && s0.center[2].abs() > 0.1);
    assert!((s0.center[0] - s1.center[0]).abs() < 1e-12 && (s0.radius - s1.radius).abs() < 1e-12);

    // Collinear centres: rank deficient.
    let b = [
        Ball::new([0.0, 0.0, 0.0], 1.0),
        Ball::new([3.0, 0.0, 0.0], 1.1),
        Ball::new([7.0, 0.0, 0.0], 1.2),
        Ball::new([12.0, 0.0, 0.0], 1.3),
    ];
    assert!(tangent_spheres([&b[0], &b[1], &b[2], &b[3]]).degenerate);

    // Four balls: every tangent sphere is empty, so brute force = all of them.
    let mut rng = Rng::new(3);
    for _ in 0..200 {
        let balls = random_balls(&mut rng, 4, 6.0, 0.2, 1.5);
        let bf = brute_force(&balls);
        let (hidden, _, _) = hidden_balls(&balls);
        if hidden.iter().any(|&h| h) {
            continue;
        }
        let tg = tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]]);
        assert_eq!(
            bf.vertices.len() + bf.ties.len() * tg.spheres.len(),
            tg.spheres.len()
        );
    }
}

#[test]
fn oracle_trisector_probe() {
    // Equal radii: the trisector is the line through the circumcentre along the normal.
    let b = [
        Ball::new([0.0, 0.0, 0.0], 1.0),
        Ball::new([4.0, 0.0, 0.0], 1.0),
        Ball::new([0.0, 6.0, 0.0], 1.0),
    ];
    let t = trisector([&b[0], &b[1], &b[2]]);
    assert_eq!(t.closed, Some(false));
    assert_eq!(t.points.len(), 1, "{t:?}");
    assert!(dist(t.points[0].center, [2.0, 3.0, 0.0]) < 1e-12);
    assert!((t.points[0].radius - (13f64.sqrt() - 1.0)).abs() < 1e-12);
    // A small ball between two big ones, slightly off their axis: an ellipse crossing the
    // centre plane twice.
    let b = [
        Ball::new([-10.5, 0.0, 0.0], 10.0),
        Ball::new([10.5, 0.0, 0.0], 10.0),
        Ball::new([0.0, 0.2, 0.0], 1.0),
    ];
    let t = trisector([&b[0], &b[1], &b[2]]);
    assert_eq!(t.closed, Some(true));
    assert_eq!(t.points.len(), 2, "{t:?}");
    // Collinear: degenerate.
    let b = [
        Ball::new([-10.5, 0.0, 0.0], 10.0),
        Ball::new([10.5, 0.0, 0.0], 10.0),
        Ball::new([0.0, 0.0, 0.0], 1.0),
    ];
    assert!(trisector([&b[0], &b[1], &b[2]]).degenerate);
    // Random: the probe points are equidistant and in the centre plane.
    let mut rng = Rng::new(12);
    for _ in 0..2000 {
        let b = random_balls(&mut rng, 3, 8.0, 0.0, 2.5);
        let (hidden, _, _) = hidden_balls(&b);
        if hidden.iter().any(|&h| h) {
            continue;
        }
        let t = trisector([&b[0], &b[1], &b[2]]);
        let n = {
            let (u, v) = (sub(b[1].center, b[0].center), sub(b[2].center, b[0].center));
            [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ]
        };
        for p in &t.points {
            for bi in &b {
                assert!(
                    (dist(p.center, bi.center) - bi.radius - p.radius).abs()
                        < 1e-9 * (1.0 + p.radius.abs()),
                    "{t:?} {b:?}"
                );
            }
            assert!(
                dot(sub(p.center, b[0].center), n).abs() < 1e-9 * norm(n) * (1.0 + p.radius.abs())
            );
        }
        if t.closed == Some(true) && !t.points.is_empty() {
            // (An ellipse may also be empty or lie on the invalid nappe s < 0.)
            assert_eq!(
                t.points.len(),
                2,
                "an ellipse crosses its symmetry plane twice: {t:?} {b:?}"
            );
        }
    }
}

// ------------------------------------------------------------------------------------------
// The diagram against the brute force
// ------------------------------------------------------------------------------------------

#[derive(Default)]
struct Tally {
    scenes: usize,
    vertices: usize,
    skipped: usize,
    degenerate_quads: usize,
    max_center_err: f64,
    max_radius_err: f64,
    unproven: usize,
    failures: Vec<String>,
}

impl Tally {
    fn run(&mut self, label: &str, balls: &[Ball]) {
        self.scenes += 1;
        let res = catch_unwind(AssertUnwindSafe(|| build_and_compare(balls)));
        match res {
            Ok((d, summary, bf, cmp)) => {
                self.vertices += cmp.matched;
                self.unproven += d.unproven_vertices().len();
                self.skipped += cmp.skipped_quads;
                self.degenerate_quads += bf.degenerate_quads;
                self.max_center_err = self.max_center_err.max(cmp.max_center_err);
                self.max_radius_err = self.max_radius_err.max(cmp.max_radius_err);
                if cmp.skipped_quads > 0 {
                    println!(
                        "{label}: {} tie quadruple(s) skipped: {:?}",
                        cmp.skipped_quads, bf.ties
                    );
                }
                println!("{label}: ok: {summary}");
            }
            Err(e) => {
                let msg = e
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_else(|| "panic".into());
                println!("{label}: FAILED: {msg}");
                self.failures.push(format!("{label}: {msg}"));
            }
        }
    }

    fn finish(self, what: &str) {
        println!(
            "{what}: {} scenes, {} vertices matched, {} tie quadruples skipped, {} degenerate quadruples, \
             max centre error {:.2e}, max radius error {:.2e} (relative to L + |t|), {} unproven vertices",
            self.scenes, self.vertices, self.skipped, self.degenerate_quads, self.max_center_err, self.max_radius_err, self.unproven
        );
        assert_eq!(
            self.degenerate_quads, 0,
            "random input produced rank-deficient quadruples"
        );
        assert_eq!(self.unproven, 0, "{what}: vertices of random balls whose emptiness is not proven");
        if !self.failures.is_empty() {
            panic!(
                "{what}: {} of {} scenes failed; first ones:\n{}",
                self.failures.len(),
                self.scenes,
                self.failures
                    .iter()
                    .take(3)
                    .cloned()
                    .collect::<Vec<_>>()
                    .join("\n\n")
            );
        }
    }
}

const SIZES: [usize; 5] = [8, 12, 20, 30, 40];
const SEEDS: u64 = 5;

#[test]
fn random_equal_radii_match_brute_force() {
    let mut t = Tally::default();
    for &n in &SIZES {
        for seed in 0..SEEDS {
            let mut rng = Rng::new(1000 + seed * 101 + n as u64);
            let side = 2.5 * (n as f64).cbrt();
            let balls = random_balls(&mut rng, n, side, 1.0, 1.0);
            t.run(&format!("equal n={n} seed={seed}"), &balls);
        }
    }
    t.finish("equal radii");
}

#[test]
fn random_unequal_radii_match_brute_force() {
    let mut t = Tally::default();
    for &n in &SIZES {
        for seed in 0..SEEDS {
            let mut rng = Rng::new(2000 + seed * 101 + n as u64);
            let side = 3.0 * (n as f64).cbrt();
            let balls = random_balls(&mut rng, n, side, 0.5, 2.0);
            t.run(&format!("unequal n={n} seed={seed}"), &balls);
        }
    }
    t.finish("unequal radii");
}

#[test]
fn random_molecular_match_brute_force() {
    let mut t = Tally::default();
    for &n in &SIZES {
        for seed in 0..SEEDS {
            let mut rng = Rng::new(3000 + seed * 101 + n as u64);
            let balls = molecular_balls(&mut rng, n);
            t.run(&format!("molecular n={n} seed={seed}"), &balls);
        }
    }
    t.finish("molecular");
}

#[test]
fn random_sparse_and_tiny_radii_match_brute_force() {
    // Sparse scenes (few overlaps, many unbounded regions) and radii down to 0 (points).
    let mut t = Tally::default();
    for &n in &SIZES {
        for seed in 0..SEEDS {
            let mut rng = Rng::new(4000 + seed * 101 + n as u64);
            let balls = random_balls(&mut rng, n, 10.0 * (n as f64).cbrt(), 0.0, 1.0);
            t.run(&format!("sparse n={n} seed={seed}"), &balls);
        }
    }
    t.finish("sparse");
}

#[test]
fn protein_fragments_match_brute_force() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/1crn.xyzr"))
        .expect("data/1crn.xyzr");
    let all = parse_xyzr(&text).unwrap();
    let mut t = Tally::default();
    let len = if cfg!(debug_assertions) { 30 } else { 45 };
    for start in [0usize, 60, 150, 280] {
        let end = (start + len).min(all.len());
        t.run(&format!("1crn[{start}..{end}]"), &all[start..end]);
    }
    t.finish("1crn fragments");
}
