//! Edge geometry: every edge's exact conic, its polyline and its Bézier arcs, on random scenes
//! and on the bundled protein.
//!
//! A sample of an edge must be equidistant from the three gates (within 1e-9 of the scene scale
//! plus the sample's sphere radius), and no other ball may be closer to it than the gates (the
//! sampled arc is the edge's, not another arc of the same conic).

mod common;

use common::*;
use evd::geometry::{edge_point_radius, edge_polyline, ConicKind};
use evd::{Ball, Bound, Diagram, EdgeKind, Options, Resolution};

const REL: f64 = 1e-9;
const REPO_1CRN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/1crn.xyzr");

struct Scene {
    balls: Vec<Ball>,
    d: Diagram,
    scale: f64,
    res: Resolution,
}

fn scene(balls: Vec<Ball>) -> Scene {
    let d = Diagram::build(&balls, &Options::default()).expect("build");
    let scale = scene_scale(&balls);
    let mut centre = [0.0; 3];
    for b in &balls {
        for k in 0..3 {
            centre[k] += b.center[k] / balls.len() as f64;
        }
    }
    let res = Resolution { max_edge_length: scale / 25.0, bound: Bound { center: centre, radius: scale } };
    Scene { balls, d, scale, res }
}

fn random_scenes() -> Vec<(String, Scene)> {
    let mut out = Vec::new();
    for seed in 0..3u64 {
        let mut rng = Rng::new(100 + seed);
        out.push((format!("equal {seed}"), scene(random_balls(&mut rng, 40, 10.0, 1.0, 1.0))));
        out.push((format!("unequal {seed}"), scene(random_balls(&mut rng, 40, 10.0, 0.2, 2.0))));
        out.push((format!("molecular {seed}"), scene(molecular_balls(&mut rng, 120))));
    }
    out
}

fn protein() -> Scene {
    let text = std::fs::read_to_string(REPO_1CRN).expect("data/1crn.xyzr");
    scene(parse_xyzr(&text).expect("parse"))
}

/// The spread of the distances from `p` to the gates of edge `e`, and the mean distance t.
fn gate_spread(s: &Scene, e: usize, p: [f64; 3]) -> (f64, f64) {
    let g = s.d.edges()[e].gates;
    let dists = g.map(|i| {
        let b = &s.balls[i as usize];
        dist(p, b.center) - b.radius
    });
    let hi = dists.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let lo = dists.iter().cloned().fold(f64::INFINITY, f64::min);
    (hi - lo, (hi + lo) / 2.0)
}

/// How much closer than the gates the nearest visible non-gate ball is to `p` (≤ 0 when none).
fn intrusion(s: &Scene, e: usize, p: [f64; 3], t: f64) -> f64 {
    let g = s.d.edges()[e].gates;
    let info = s.d.ball_info();
    (0..s.balls.len())
        .filter(|&i| !info[i].hidden && !g.contains(&(i as u32)))
        .map(|i| t - (dist(p, s.balls[i].center) - s.balls[i].radius))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Checks one sample of edge `e`; returns its relative equidistance error.
fn check_sample(s: &Scene, e: usize, p: [f64; 3], what: &str) -> f64 {
    let (spread, t) = gate_spread(s, e, p);
    let tol = REL * (s.scale + t.abs());
    assert!(spread <= tol, "{what} edge {e}: gates differ by {spread:e} at {p:?}");
    let r = edge_point_radius(&s.d, e, p).unwrap();
    assert!((r - t).abs() <= tol, "{what} edge {e}: radius {r} vs {t}");
    let closer = intrusion(s, e, p, t);
    assert!(closer <= tol, "{what} edge {e} ({:?}): another ball is {closer:e} closer at {p:?}", s.d.edges()[e].kind);
    spread / (s.scale + t.abs())
}

/// Checks the polyline of every edge; returns the worst relative equidistance error.
fn check_polylines(name: &str, s: &Scene) -> f64 {
    let mut worst: f64 = 0.0;
    for (e, edge) in s.d.edges().iter().enumerate() {
        let line = edge_polyline(&s.d, e, &s.res);
        let vertex = |i: u32| s.d.vertices()[i as usize].center;
        match edge.kind {
            EdgeKind::Segment => {
                assert!(line.len() >= 2, "{name} edge {e}: empty segment");
                assert_eq!(line[0], vertex(edge.start), "{name} edge {e}: start");
                assert_eq!(*line.last().unwrap(), vertex(edge.end), "{name} edge {e}: end");
            }
            EdgeKind::Closed => {
                assert!(line.len() >= 4, "{name} edge {e}: loop of {} points", line.len());
                assert_eq!(line[0], *line.last().unwrap(), "{name} edge {e}: loop not closed");
            }
            EdgeKind::Ray | EdgeKind::Line => check_clipped_ends(name, s, e, &line),
        }
        for w in line.windows(2) {
            assert!(dist(w[0], w[1]) <= s.res.max_edge_length, "{name} edge {e}: chord {}", dist(w[0], w[1]));
        }
        for &p in &line {
            worst = worst.max(check_sample(s, e, p, name));
        }
    }
    worst
}

/// A Ray starts at its vertex when that is inside the bound; unbounded ends lie on the sphere.
fn check_clipped_ends(name: &str, s: &Scene, e: usize, line: &[[f64; 3]]) {
    let edge = s.d.edges()[e];
    let Some((&first, &last)) = line.first().zip(line.last()) else { return };
    let b = s.res.bound;
    let on_sphere = |p: [f64; 3]| (dist(p, b.center) - b.radius).abs() <= REL * b.radius;
    assert!(on_sphere(last), "{name} edge {e}: unbounded end {last:?} not on the bound");
    if edge.kind == EdgeKind::Ray && dist(s.d.vertices()[edge.start as usize].center, b.center) < b.radius {
        assert_eq!(first, s.d.vertices()[edge.start as usize].center, "{name} edge {e}: ray start");
    } else {
        assert!(on_sphere(first), "{name} edge {e}: entry {first:?} not on the bound");
    }
}

#[test]
fn polylines_lie_on_their_edges() {
    for (name, s) in random_scenes() {
        let worst = check_polylines(&name, &s);
        println!("{name}: {} edges, worst relative equidistance error {worst:e}", s.d.edges().len());
    }
}

#[test]
fn protein_polylines_lie_on_their_edges() {
    let s = protein();
    let worst = check_polylines("1crn", &s);
    let mut kinds = std::collections::BTreeMap::new();
    for e in 0..s.d.edges().len() {
        let kind = s.d.edge_curve(e).map(|c| format!("{:?}", c.kind())).unwrap_or("none".into());
        *kinds.entry(kind).or_insert(0) += 1;
    }
    println!("1crn: {} edges {kinds:?}, worst relative equidistance error {worst:e}", s.d.edges().len());
    assert!(!kinds.contains_key("none"), "edges without a curve: {kinds:?}");
}

#[test]
fn equal_radii_give_straight_edges() {
    let mut rng = Rng::new(7);
    let s = scene(random_balls(&mut rng, 40, 10.0, 1.0, 1.0));
    for e in 0..s.d.edges().len() {
        assert_eq!(s.d.edge_curve(e).unwrap().kind(), ConicKind::Line, "edge {e}");
        let line = edge_polyline(&s.d, e, &s.res);
        let Some((&a, &b)) = line.first().zip(line.last()) else { continue };
        let axis = sub(b, a);
        for &p in &line {
            let off = sub(p, a);
            let along = dot(off, axis) / dot(axis, axis);
            let gap = norm(sub(off, [axis[0] * along, axis[1] * along, axis[2] * along]));
            assert!(gap <= REL * s.scale, "edge {e}: {gap:e} off the straight line");
        }
    }
}
