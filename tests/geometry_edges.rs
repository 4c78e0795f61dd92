//! Edge geometry: every edge's exact conic, its polyline and its Bézier arcs, on random scenes
//! and on the bundled protein.
//!
//! A sample of an edge must be equidistant from the three gates (within 1e-9 of the scene scale
//! plus the sample's sphere radius), and no other ball may be closer to it than the gates (the
//! sampled arc is the edge's, not another arc of the same conic).

mod common;

use common::*;
use evd::geometry::{edge_point_radius, edge_polyline, equal_angle_tangent, ConicKind, RationalBezier, EDGE_ARC_MAX_TURN};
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
    let n = balls.len() as f64;
    let centre: [f64; 3] = std::array::from_fn(|k| balls.iter().map(|b| b.center[k]).sum::<f64>() / n);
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
        // Radii over two orders of magnitude: many elliptic segments and closed edges.
        out.push((format!("wide {seed}"), scene(random_balls(&mut rng, 60, 10.0, 0.05, 3.0))));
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
        .filter(|&i| !info[i].hidden() && !g.contains(&(i as u32)))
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
    assert!(closer <= tol, "{what} edge {e} ({:?}): another ball is {closer:e} closer at {p:?}", s.d.edge_kind(e));
    spread / (s.scale + t.abs())
}

/// Checks the polyline of every edge; returns the worst relative equidistance error.
fn check_polylines(name: &str, s: &Scene) -> f64 {
    let mut worst: f64 = 0.0;
    for (e, edge) in s.d.edges().iter().enumerate() {
        let line = edge_polyline(&s.d, e, &s.res);
        let vertex = |i: u32| s.d.vertices()[i as usize].center;
        match s.d.edge_kind(e) {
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
    if s.d.edge_kind(e) == EdgeKind::Ray && dist(s.d.vertices()[edge.start as usize].center, b.center) < b.radius {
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

/// Samples of a Bézier curve, u = 0, 1/16, ..., 1.
fn bezier_samples(b: &RationalBezier) -> Vec<[f64; 3]> {
    (0..=16).map(|i| b.point(i as f64 / 16.0)).collect()
}

/// Every sample is on the edge, and on the part of the conic the edge covers.
fn check_bezier_points(name: &str, s: &Scene, e: usize, curves: &[RationalBezier], what: &str) -> f64 {
    let curve = s.d.edge_curve(e).unwrap();
    let line = edge_polyline(&s.d, e, &s.res);
    let mut worst: f64 = 0.0;
    for b in curves {
        for p in bezier_samples(b) {
            worst = worst.max(check_sample(s, e, p, &format!("{name} {what}")));
            let theta = curve.conic().param_of_point(p);
            assert!(curve.contains_param(theta, 1e-9), "{name} {what} edge {e}: θ {theta} outside {:?}", curve.range());
            let near = line.iter().map(|&q| dist(p, q)).fold(f64::INFINITY, f64::min);
            assert!(near <= s.res.max_edge_length, "{name} {what} edge {e}: {near} from the polyline");
        }
    }
    worst
}

fn turning(b: &RationalBezier) -> f64 {
    let (t0, t2) = (sub(b.p[1], b.p[0]), sub(b.p[2], b.p[1]));
    (dot(t0, t2) / (norm(t0) * norm(t2))).clamp(-1.0, 1.0).acos()
}

/// Arcs of every edge: positive weights, bounded turning, joined end to end from the polyline's
/// first point to its last, on the edge.
fn check_arcs(name: &str, s: &Scene) -> f64 {
    let mut worst: f64 = 0.0;
    for e in 0..s.d.edges().len() {
        let arcs = s.d.edge_curve(e).unwrap().arcs(&s.res);
        let line = edge_polyline(&s.d, e, &s.res);
        assert_eq!(arcs.is_empty(), line.is_empty(), "{name} edge {e}");
        let (Some(first), Some(last)) = (arcs.first(), arcs.last()) else { continue };
        assert_eq!(first.p[0], line[0], "{name} edge {e}: arcs start");
        assert_eq!(last.p[2], *line.last().unwrap(), "{name} edge {e}: arcs end");
        for pair in arcs.windows(2) {
            assert_eq!(pair[0].p[2], pair[1].p[0], "{name} edge {e}: arcs not joined");
        }
        for a in &arcs {
            assert!(a.w1 > 0.0, "{name} edge {e}: weight {}", a.w1);
            assert!(turning(a) <= EDGE_ARC_MAX_TURN + 1e-9, "{name} edge {e}: turns {}", turning(a));
        }
        worst = worst.max(check_bezier_points(name, s, e, &arcs, "arc"));
    }
    worst
}

/// The paper's curve of every Segment: from vertex to vertex, on the segment.
fn check_paper_beziers(name: &str, s: &Scene) -> (f64, usize, usize) {
    let (mut worst, mut negative, mut split) = (0.0f64, 0, 0);
    for (e, edge) in s.d.edges().iter().enumerate() {
        let Some(curves) = s.d.edge_bezier(e) else {
            assert_ne!(s.d.edge_kind(e), EdgeKind::Segment, "{name} edge {e}: no Bézier for a segment");
            continue;
        };
        let vertex = |i: u32| s.d.vertices()[i as usize].center;
        assert_eq!(curves[0].p[0], vertex(edge.start), "{name} edge {e}");
        assert_eq!(curves.last().unwrap().p[2], vertex(edge.end), "{name} edge {e}");
        negative += curves.iter().filter(|c| c.w1 < 0.0).count();
        split += usize::from(curves.len() > 1);
        worst = worst.max(check_bezier_points(name, s, e, &curves, "paper"));
    }
    (worst, negative, split)
}

#[test]
fn bezier_arcs_and_paper_curves_lie_on_their_edges() {
    for (name, s) in random_scenes() {
        let arcs = check_arcs(&name, &s);
        let (paper, negative, split) = check_paper_beziers(&name, &s);
        println!("{name}: worst relative error arcs {arcs:e}, paper {paper:e}; {negative} negative weights, {split} split");
    }
}

#[test]
fn protein_bezier_arcs_and_paper_curves_lie_on_their_edges() {
    let s = protein();
    let arcs = check_arcs("1crn", &s);
    let (paper, negative, split) = check_paper_beziers("1crn", &s);
    println!("1crn: worst relative error arcs {arcs:e}, paper {paper:e}; {negative} negative weights, {split} split");
}

/// The paper's Theorem 1: the tangent at a vertex makes equal angles with the unit vectors from
/// the vertex to the three gate centres; and it is the tangent of the computed conic.
#[test]
fn tangents_make_equal_angles_with_the_gate_centres() {
    let mut checked = 0;
    for (name, s) in random_scenes() {
        for (e, edge) in s.d.edges().iter().enumerate() {
            let curve = s.d.edge_curve(e).unwrap();
            for v in [edge.start, edge.end].into_iter().filter(|&v| v != evd::NONE) {
                let p = s.d.vertices()[v as usize].center;
                let t = curve.tangent_at(p);
                let t = [t[0] / norm(t), t[1] / norm(t), t[2] / norm(t)];
                let cosines = edge.gates.map(|g| {
                    let u = sub(s.balls[g as usize].center, p);
                    dot(t, u) / norm(u)
                });
                for c in &cosines[1..] {
                    assert!((c - cosines[0]).abs() <= 1e-9, "{name} edge {e}: cosines {cosines:?}");
                }
                let gates = edge.gates.map(|g| s.balls[g as usize]);
                let tri = equal_angle_tangent(&gates, p).unwrap();
                assert!(norm(cross(tri, t)) <= 1e-7, "{name} edge {e}: {tri:?} vs {t:?}");
                checked += 1;
            }
        }
    }
    println!("{checked} vertex tangents");
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// Three balls on a line and three not on a line, each alone: one Closed edge, a circle around
/// the axis and an ellipse, sampled as a loop on the trisector.
#[test]
fn closed_edges_form_loops() {
    let big_brothers = |y: f64| vec![
        Ball::new([-3.0, 0.0, 0.0], 2.5),
        Ball::new([3.0, y, 0.0], 2.5),
        Ball::new([0.0, 0.0, 0.0], 0.3),
    ];
    for (y, kind) in [(0.0, ConicKind::Circle), (0.5, ConicKind::Ellipse)] {
        let s = scene(big_brothers(y));
        assert_eq!(s.d.edges().len(), 1);
        assert_eq!(s.d.edge_kind(0), EdgeKind::Closed);
        assert_eq!(s.d.edge_curve(0).unwrap().kind(), kind);
        check_polylines(&format!("{kind:?}"), &s);
        check_arcs(&format!("{kind:?}"), &s);
        let line = edge_polyline(&s.d, 0, &s.res);
        let length: f64 = line.windows(2).map(|w| dist(w[0], w[1])).sum();
        if kind == ConicKind::Circle {
            let axis_dist = |p: [f64; 3]| (p[1] * p[1] + p[2] * p[2]).sqrt();
            let rho = axis_dist(line[0]);
            for &p in &line {
                assert!((axis_dist(p) - rho).abs() <= REL * s.scale && (p[0] - line[0][0]).abs() <= REL * s.scale);
            }
            assert!(length <= 2.0 * std::f64::consts::PI * rho && length >= 0.99 * 2.0 * std::f64::consts::PI * rho);
        }
    }
}

/// A bound far from every vertex: unbounded edges give no points and no arcs, bounded ones are
/// unaffected.
#[test]
fn unbounded_edges_outside_the_bound_vanish() {
    let mut rng = Rng::new(11);
    let s = scene(random_balls(&mut rng, 40, 10.0, 0.2, 2.0));
    let far = Resolution { max_edge_length: s.res.max_edge_length, bound: Bound { center: [1e3, -2e3, 5e2], radius: 1.0 } };
    let mut unbounded = 0;
    for e in 0..s.d.edges().len() {
        let line = edge_polyline(&s.d, e, &far);
        let arcs = s.d.edge_curve(e).unwrap().arcs(&far);
        if matches!(s.d.edge_kind(e), EdgeKind::Ray | EdgeKind::Line) {
            assert!(line.is_empty() && arcs.is_empty(), "edge {e} ({:?}) reaches the far bound", s.d.edge_kind(e));
            unbounded += 1;
        } else {
            assert_eq!(line, edge_polyline(&s.d, e, &s.res), "edge {e}: a bounded edge depends on the bound");
        }
    }
    assert!(unbounded > 0);
}
