//! Face meshes, face areas and region volumes (evd::geometry), checked against exact values
//! (equal radii: planar polygons and polyhedra), against the definition of the sheet and the
//! face (distances to the balls), and against Monte Carlo estimates.

mod common;

use common::*;
use evd::{Ball, Bound, Diagram, EdgeKind, Options, Resolution};

/// Balls of radius 1 on a jittered `k × k × k` grid of spacing 3.
fn equal_grid(k: usize, seed: u64) -> Vec<Ball> {
    let mut rng = Rng::new(seed);
    let mut balls = Vec::new();
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                let c = [i, j, l].map(|v| 3.0 * v as f64 + rng.range(-0.4, 0.4));
                balls.push(Ball::new(c, 1.0));
            }
        }
    }
    balls
}

/// A bound around all balls and vertices, twice their extent.
fn bound_for(d: &Diagram) -> Bound {
    let points: Vec<[f64; 3]> = d
        .balls()
        .iter()
        .map(|b| b.center)
        .chain(d.vertices().iter().map(|v| v.center))
        .collect();
    let n = points.len() as f64;
    let c = points.iter().fold([0.0; 3], |m, p| [0, 1, 2].map(|k| m[k] + p[k] / n));
    let r = points.iter().map(|p| dist(*p, c)).fold(0.0, f64::max);
    Bound {
        center: c,
        radius: 2.0 * r + 1.0,
    }
}

fn resolution(d: &Diagram, h: f64) -> Resolution {
    Resolution {
        max_edge_length: h,
        bound: bound_for(d),
    }
}

fn ball_dist(b: &Ball, p: [f64; 3]) -> f64 {
    dist(p, b.center) - b.radius
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// Faces of bounded regions (their edges are all segments). Other faces with only segments can
/// reach vertices far out (nearly cospherical hull balls), too large to mesh finely in a test.
fn segment_faces(d: &Diagram) -> Vec<usize> {
    (0..d.faces().len())
        .filter(|&f| {
            let edges = d.face_edges(f);
            let balls = d.faces()[f].balls;
            balls.iter().any(|&b| d.ball_info()[b as usize].bounded)
                && edges.iter().all(|&e| d.edges()[e as usize].kind == EdgeKind::Segment)
        })
        .collect()
}

/// The vertex cycle of a face whose edges are segments forming one loop.
fn vertex_cycle(d: &Diagram, f: usize) -> Vec<[f64; 3]> {
    let mut edges: Vec<[u32; 2]> = d
        .face_edges(f)
        .iter()
        .map(|&e| [d.edges()[e as usize].start, d.edges()[e as usize].end])
        .collect();
    let first = edges.pop().unwrap();
    let mut cycle = vec![first[0], first[1]];
    while let Some(k) = edges.iter().position(|e| e.contains(cycle.last().unwrap())) {
        let e = edges.swap_remove(k);
        let next = if e[0] == *cycle.last().unwrap() { e[1] } else { e[0] };
        cycle.push(next);
    }
    assert!(edges.is_empty(), "face {f}: boundary is not one loop");
    assert_eq!(cycle.first(), cycle.last(), "face {f}: loop does not close");
    cycle.pop();
    cycle.iter().map(|&v| d.vertices()[v as usize].center).collect()
}

/// The area of a planar polygon: half the length of its vector area.
fn polygon_area(points: &[[f64; 3]]) -> f64 {
    let mut s = [0.0; 3];
    // Relative to the first point, to keep the cross products free of cancellation.
    for k in 1..points.len() {
        let c = cross(sub(points[k], points[0]), sub(points[(k + 1) % points.len()], points[0]));
        s = [0, 1, 2].map(|i| s[i] + c[i]);
    }
    0.5 * norm(s)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn equal_radii_faces_have_the_exact_polygon_area() {
    let d = Diagram::build(&equal_grid(4, 1), &Options::default()).unwrap();
    let res = resolution(&d, 0.4);
    let faces = segment_faces(&d);
    assert!(faces.len() > 20, "only {} bounded faces", faces.len());
    let mut worst: f64 = 0.0;
    for f in faces {
        let mesh = d.face_mesh(f, &res);
        assert!(!mesh.clipped && mesh.defects == 0, "face {f}");
        let exact = polygon_area(&vertex_cycle(&d, f));
        let err = relative(mesh.area(), exact);
        if err > worst {
            println!("face {f}: area {exact:.3e}, relative error {err:.2e}");
        }
        worst = worst.max(err);
        assert!(err < 1e-9, "face {f}: mesh {} vs polygon {exact}", mesh.area());
    }
    println!("equal radii: worst relative face area error {worst:.2e}");
}

#[test]
fn equal_radii_bounded_regions_have_the_exact_polyhedron_volume() {
    let d = Diagram::build(&equal_grid(4, 2), &Options::default()).unwrap();
    let res = resolution(&d, 0.5);
    let mut checked = 0;
    for b in 0..d.balls().len() {
        if !d.ball_info()[b].bounded {
            continue;
        }
        // Pyramids from the centre over each planar face: height = half the centre distance.
        let exact: f64 = d
            .ball_faces(b)
            .iter()
            .map(|&f| {
                let [i, j] = d.faces()[f as usize].balls;
                let h = 0.5 * dist(d.balls()[i as usize].center, d.balls()[j as usize].center);
                polygon_area(&vertex_cycle(&d, f as usize)) * h / 3.0
            })
            .sum();
        let m = d.region_measure(b, &res);
        assert!(!m.clipped);
        assert!(relative(m.volume, exact) < 1e-9, "ball {b}: {} vs {exact}", m.volume);
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} bounded regions");
}

/// Checks that every mesh vertex of face `f` is on its sheet and no other ball is nearer;
/// returns the worst relative sheet error and the worst relative intrusion.
fn check_mesh_on_face(d: &Diagram, f: usize, res: &Resolution) -> (f64, f64) {
    let [a, b] = d.faces()[f].balls.map(|i| d.balls()[i as usize]);
    let mesh = d.face_mesh(f, res);
    let (mut sheet_err, mut intrusion): (f64, f64) = (0.0, 0.0);
    for &p in &mesh.vertices {
        let (da, db) = (ball_dist(&a, p), ball_dist(&b, p));
        let scale = dist(p, a.center).max(dist(p, b.center));
        let e = (da - db).abs() / scale;
        assert!(e <= 1e-9, "face {f}: vertex {p:?} off the sheet by {e:.2e}");
        sheet_err = sheet_err.max(e);
        let nearest_other = d
            .balls()
            .iter()
            .enumerate()
            .filter(|(k, _)| !d.faces()[f].balls.contains(&(*k as u32)))
            .map(|(_, o)| ball_dist(o, p))
            .fold(f64::INFINITY, f64::min);
        let depth = (da - nearest_other) / scale;
        assert!(depth <= 1e-9, "face {f}: vertex {p:?} nearer another ball by {depth:.2e}");
        intrusion = intrusion.max(depth);
    }
    (sheet_err, intrusion)
}

#[test]
fn mesh_vertices_are_on_the_face_equal_radii() {
    let d = Diagram::build(&equal_grid(3, 3), &Options::default()).unwrap();
    let res = resolution(&d, 0.3);
    for f in segment_faces(&d) {
        check_mesh_on_face(&d, f, &res);
    }
}

