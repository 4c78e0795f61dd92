//! Flat scenes: balls whose events (x, y, z, −r) span at most a plane — collinear centres, and
//! coplanar centres with equal radii (or radii affine in the plane). They have no vertex; every
//! edge is a whole trisector. Each diagram is checked and, where small enough, compared with the
//! brute force over all triples and quadruples; larger sheets are held to the planar Euler
//! relation, which the diagram's own counts cannot fake.

mod common;

use common::*;
use evd::{Ball, Diagram, EdgeKind, Options};

fn build(balls: &[Ball]) -> Diagram {
    Diagram::build(balls, &Options::default()).unwrap_or_else(|e| panic!("build failed: {e}"))
}

/// Places 2D points in the plane where coordinate `fixed` is `level`.
fn in_plane(points: &[[f64; 2]], fixed: usize, level: f64, radius: f64) -> Vec<Ball> {
    points
        .iter()
        .map(|p| {
            let mut c = [0.0; 3];
            c[fixed] = level;
            c[(fixed + 1) % 3] = p[0];
            c[(fixed + 2) % 3] = p[1];
            Ball::new(c, radius)
        })
        .collect()
}

/// A triangular lattice of `nx` × `ny` points at spacing `a`, columns offset by half a step,
/// coordinates rounded to 0.001 as in a PDB file.
fn hexagonal_sheet(nx: usize, ny: usize, a: f64) -> Vec<[f64; 2]> {
    let round = |x: f64| (x * 1000.0).round() / 1000.0;
    let mut points = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            let offset = if i % 2 == 1 { a / 2.0 } else { 0.0 };
            points.push([round(i as f64 * a * 3f64.sqrt() / 2.0), round(j as f64 * a + offset)]);
        }
    }
    points
}

/// The counts every diagram of a sheet of equal balls has: no vertex, only lines, one
/// component per line, and faces = edges + n − 1 (the planar Delaunay triangulation's Euler
/// relation, E = T + n − 1, for n points not all collinear).
fn assert_extruded_voronoi(d: &Diagram, n: usize) {
    assert_eq!(d.vertices().len(), 0);
    assert!((0..d.edges().len()).all(|e| d.edge_kind(e) == EdgeKind::Line));
    assert_eq!(d.components() as usize, d.edges().len());
    assert_eq!(d.faces().len(), d.edges().len() + n - 1, "Euler for the planar Delaunay triangulation");
}

#[test]
fn random_sheets_in_each_coordinate_plane_match_the_brute_force() {
    let mut rng = Rng::new(31);
    for fixed in 0..3 {
        for n in [4usize, 7, 12, 20, 30] {
            let points: Vec<[f64; 2]> = (0..n).map(|_| [rng.range(-6.0, 6.0), rng.range(-6.0, 6.0)]).collect();
            let balls = in_plane(&points, fixed, 2.5, 1.2);
            let (d, _, _, c) = build_and_compare(&balls);
            assert_extruded_voronoi(&d, n);
            assert_eq!(c.vertexless_edges, d.edges().len());
        }
    }
}

#[test]
fn hexagonal_sheet_matches_the_brute_force() {
    let balls = in_plane(&hexagonal_sheet(6, 7, 2.46), 2, 0.0, 1.7);
    let (d, _, _, _) = build_and_compare(&balls);
    assert_extruded_voronoi(&d, balls.len());
}

/// 400 balls: before sheets had their own path, 100 of the 740 lines were missed here (640
/// edges and 1,129 faces, against Euler's 1,039), and the checker did not see it.
#[test]
fn large_hexagonal_sheet_has_every_line() {
    let balls = in_plane(&hexagonal_sheet(20, 20, 2.46), 2, 0.0, 1.7);
    let (d, _) = build_checked(&balls);
    assert_extruded_voronoi(&d, balls.len());
    // Interior points of a triangular lattice have six neighbours, so at least the balls away
    // from the rim have six faces.
    let six = (0..balls.len()).filter(|&b| d.ball_faces(b).len() == 6).count();
    assert!(six >= 18 * 18, "{six} balls with six faces");
}

#[test]
fn square_grid_sheet_of_cocircular_balls_matches_the_brute_force() {
    // Every unit square's four corners are cocircular: the perturbation picks the lines.
    let points: Vec<[f64; 2]> = (0..25).map(|i| [(i % 5) as f64, (i / 5) as f64]).collect();
    let balls = in_plane(&points, 1, -4.0, 0.3);
    let (d, _, _, _) = build_and_compare(&balls);
    assert_extruded_voronoi(&d, balls.len());
}

#[test]
fn sheet_in_a_tilted_plane_matches_the_brute_force() {
    // x + y = 8 holds exactly for these doubles, so the scene is flat, but no coordinate is
    // constant: the general passes find its lines.
    let mut rng = Rng::new(32);
    for n in [5usize, 9, 14] {
        let balls: Vec<Ball> = (0..n)
            .map(|_| {
                let x = (rng.range(0.0, 8.0) * 64.0).round() / 64.0;
                Ball::new([x, 8.0 - x, (rng.range(-5.0, 5.0) * 64.0).round() / 64.0], 1.0)
            })
            .collect();
        let (d, _, _, _) = build_and_compare(&balls);
        assert_eq!(d.vertices().len(), 0);
    }
}

#[test]
fn sheet_with_radii_affine_in_the_plane_matches_the_brute_force() {
    // r = 1 + x/16 exactly: the events span a plane, so there is no vertex.
    let mut rng = Rng::new(33);
    for n in [5usize, 9, 14] {
        let balls: Vec<Ball> = (0..n)
            .map(|_| {
                let (x, y) = ((rng.range(0.0, 8.0) * 16.0).round() / 16.0, rng.range(0.0, 8.0));
                Ball::new([x, y, 0.0], 1.0 + x / 16.0)
            })
            .collect();
        let (d, _, _, _) = build_and_compare(&balls);
        assert_eq!(d.vertices().len(), 0);
    }
}

#[test]
fn collinear_balls_have_the_faces_of_neighbours_along_the_line() {
    let mut rng = Rng::new(34);
    for n in [4usize, 8, 15] {
        // Along (1, 2, −2), exactly: centres p + s d with s a multiple of 1/8.
        let balls: Vec<Ball> = (0..n)
            .map(|_| {
                let s = (rng.range(-20.0, 20.0) * 8.0).round() / 8.0;
                Ball::new([1.0 + s, -2.0 + 2.0 * s, 3.0 - 2.0 * s], 0.7)
            })
            .collect();
        let (d, s) = build_checked(&balls);
        assert_eq!((s.vertices, s.edges), (0, 0));
        let visible: Vec<usize> = (0..n).filter(|&i| !d.ball_info()[i].hidden()).collect();
        let mut along = visible.clone();
        along.sort_by(|&a, &b| balls[a].center[0].total_cmp(&balls[b].center[0]));
        let mut want: Vec<[u32; 2]> = along.windows(2).map(|w| [w[0].min(w[1]) as u32, w[0].max(w[1]) as u32]).collect();
        want.sort_unstable();
        let mut got: Vec<[u32; 2]> = d.faces().iter().map(|f| f.balls).collect();
        got.sort_unstable();
        assert_eq!(got, want);
    }
}

#[test]
fn collinear_balls_with_unequal_radii_match_the_brute_force() {
    let mut rng = Rng::new(35);
    for n in [4usize, 6, 9, 12] {
        for _ in 0..3 {
            let balls: Vec<Ball> =
                (0..n).map(|_| Ball::new([0.0, rng.range(-10.0, 10.0), 0.0], rng.range(0.3, 2.5))).collect();
            build_and_compare(&balls);
        }
    }
}

#[test]
fn collinear_big_and_small_balls_along_a_tilted_line_match_the_brute_force() {
    // Small balls between big ones: each has a closed edge with its two big neighbours, and
    // the big ones share a face beyond it. The line (1, −2, 2) holds them exactly.
    let mut rng = Rng::new(36);
    for n in [3usize, 5, 8, 11] {
        for _ in 0..4 {
            let balls: Vec<Ball> = (0..n)
                .map(|i| {
                    let s = 4.0 * i as f64 + (rng.range(-0.5, 0.5) * 64.0).round() / 64.0;
                    let r = if i % 2 == 0 { rng.range(2.0, 2.6) } else { rng.range(0.1, 0.6) };
                    Ball::new([1.0 + s, 2.0 - 2.0 * s, 0.5 + 2.0 * s], r)
                })
                .collect();
            let (d, _, _, _) = build_and_compare(&balls);
            assert_eq!(d.vertices().len(), 0);
            if n >= 5 {
                assert!(!d.closed_edges().is_empty(), "{:?}", d.edges());
            }
        }
    }
}

/// Not flat: a sheet turned out of every coordinate plane, at PDB precision (0.001 Å), is
/// coplanar only to within rounding. Its quadruples' spheres are up to 10⁵ times its size, and
/// hull triangles led to spheres a ball is inside by less than rounding, which were refused.
#[test]
fn rotated_sheet_at_pdb_precision_builds() {
    let (tilt, turn) = (23f64.to_radians(), 41f64.to_radians());
    let round = |x: f64| (x * 1000.0).round() / 1000.0;
    for n in [10, 20] {
        let balls: Vec<Ball> = hexagonal_sheet(n, n, 2.46)
            .iter()
            .map(|&[x, y]| {
                let (y, z) = (y * tilt.cos(), y * tilt.sin());
                let c = [x * turn.cos() - y * turn.sin(), x * turn.sin() + y * turn.cos(), z];
                Ball::new(c.map(round), 1.7)
            })
            .collect();
        let (d, s) = build_checked(&balls);
        assert!(s.vertices > 3 * balls.len(), "{} vertices", s.vertices);
        assert_eq!(d.components(), 1);
    }
}

#[test]
fn long_line_and_large_sheet_build_in_linear_time_with_their_counts() {
    // Not timed (benchmarks time): these sizes took minutes when each edge or hull triangle
    // scanned every ball, and would time the test run out if that came back.
    let line: Vec<Ball> = (0..20_000).map(|i| Ball::new([0.0, 0.0, 1.5 * i as f64], 0.6)).collect();
    let d = build(&line);
    assert_eq!((d.vertices().len(), d.edges().len(), d.faces().len()), (0, 0, 19_999));
    let sheet = in_plane(&hexagonal_sheet(100, 100, 2.46), 2, 1.0, 1.7);
    let d = build(&sheet);
    assert_extruded_voronoi(&d, sheet.len());
}
