//! Hand-made cases with answers known by construction; every diagram also goes through the
//! invariant checker, and where the answer is not known in closed form, through the brute force.

mod common;

use common::*;
use evd::{Ball, Diagram, EdgeKind, Options, NONE};

fn kinds(d: &Diagram) -> [usize; 4] {
    let mut k = [0; 4];
    for e in 0..d.edges().len() {
        k[d.edge_kind(e) as usize] += 1;
    }
    k
}

/// [segments, rays, lines, closed]
fn assert_kinds(d: &Diagram, want: [usize; 4]) {
    assert_eq!(
        kinds(d),
        want,
        "edge kinds [segment, ray, line, closed]: {:?}",
        d.edges()
    );
}

fn face_pairs(d: &Diagram) -> Vec<[u32; 2]> {
    let mut v: Vec<[u32; 2]> = d.faces().iter().map(|f| f.balls).collect();
    v.sort_unstable();
    v
}

// ------------------------------------------------------------------------------------------
// Tiny n
// ------------------------------------------------------------------------------------------

#[test]
fn zero_balls() {
    let d = Diagram::build(&[], &Options::default()).expect("empty input builds");
    let s = evd::check::assert_valid(&d);
    assert_eq!(
        (
            d.vertices().len(),
            d.edges().len(),
            d.faces().len(),
            d.ball_info().len()
        ),
        (0, 0, 0, 0)
    );
    assert_eq!(d.components(), 0);
    assert_eq!(d.balls().len(), 0);
    assert_eq!(s.vertices + s.edges + s.faces + s.components, 0);
}

#[test]
fn one_ball() {
    for r in [0.0, 1.0, 5.5] {
        let (d, _) = build_checked(&[Ball::new([1.0, -2.0, 3.0], r)]);
        assert_eq!(
            (d.vertices().len(), d.edges().len(), d.faces().len()),
            (0, 0, 0)
        );
        assert_eq!(d.components(), 0);
        let info = d.ball_info()[0];
        assert!(!info.hidden() && info.hidden_by == NONE && !info.bounded());
        assert_eq!(d.ball_faces(0).len(), 0);
    }
}

#[test]
fn two_balls() {
    for (a, b) in [
        (
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([3.0, 0.0, 0.0], 1.0),
        ),
        (
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([3.0, 1.0, -2.0], 1.7),
        ),
        // overlapping
        (
            Ball::new([0.0, 0.0, 0.0], 1.5),
            Ball::new([1.0, 1.0, 0.0], 1.2),
        ),
    ] {
        let (d, _) = build_checked(&[a, b]);
        assert_eq!(d.vertices().len(), 0);
        assert_eq!(d.edges().len(), 0);
        assert_eq!(face_pairs(&d), vec![[0, 1]]);
        assert_eq!(d.face_edges(0).len(), 0);
        assert_eq!(d.components(), 0);
        for i in 0..2 {
            assert_eq!(d.ball_faces(i), &[0]);
            assert!(!d.ball_info()[i].bounded());
        }
    }
}

#[test]
fn three_balls_general_position() {
    for balls in [
        vec![
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([4.0, 0.5, 0.0], 1.0),
            Ball::new([1.0, 3.7, 0.4], 1.0),
        ],
        vec![
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([4.0, 0.5, 0.0], 1.1),
            Ball::new([1.0, 3.7, 0.4], 0.9),
        ],
        vec![
            Ball::new([0.3, 0.1, -0.2], 1.6),
            Ball::new([2.0, 0.5, 0.3], 1.4),
            Ball::new([1.0, 1.9, 0.4], 1.5),
        ],
    ] {
        let (d, _) = build_checked(&balls);
        assert_eq!(d.vertices().len(), 0);
        assert_eq!(face_pairs(&d), vec![[0, 1], [0, 2], [1, 2]]);
        assert_kinds(&d, [0, 0, 1, 0]);
        let e = d.edges()[0];
        assert_eq!(e.gates, [0, 1, 2]);
        assert_eq!((e.start, e.end), (NONE, NONE));
        assert_eq!(d.components(), 1);
        for f in 0..3 {
            assert_eq!(d.face_edges(f), &[0]);
        }
    }
}

#[test]
fn four_balls_regular_tetrahedron() {
    let balls = [
        Ball::new([1.0, 1.0, 1.0], 0.5),
        Ball::new([1.0, -1.0, -1.0], 0.5),
        Ball::new([-1.0, 1.0, -1.0], 0.5),
        Ball::new([-1.0, -1.0, 1.0], 0.5),
    ];
    let (d, _, bf, _) = build_and_compare(&balls);
    assert_eq!(bf.vertices.len(), 1);
    assert_eq!(d.vertices().len(), 1);
    let v = d.vertices()[0];
    assert_eq!(v.balls, [0, 1, 2, 3]);
    assert!(norm(v.center) < 1e-12, "{:?}", v.center);
    assert!((v.radius - (3f64.sqrt() - 0.5)).abs() < 1e-12);
    assert_kinds(&d, [0, 4, 0, 0]);
    assert_eq!(d.faces().len(), 6);
    for f in 0..6 {
        assert_eq!(d.face_edges(f).len(), 2);
    }
    assert_eq!(d.components(), 1);
    assert!(d.ball_info().iter().all(|b| !b.bounded() && !b.hidden()));
}

#[test]
fn four_balls_brute_force() {
    // Random quadruples; every tangent sphere of four balls is empty, so the diagram has 0, 1 or
    // 2 vertices. Includes cases with two vertices (then each gate triple is 1 segment or 2 rays).
    let mut rng = Rng::new(44);
    let mut seen = [0usize; 3];
    let mut tried = 0;
    while tried < 400 && (seen[1] < 5 || seen[2] < 5 || seen[0] < 2) {
        tried += 1;
        let balls = random_balls(&mut rng, 4, 6.0, 0.2, 2.0);
        let bf = brute_force(&balls);
        if !bf.ties.is_empty() || bf.hidden.iter().any(|&h| h) {
            continue;
        }
        let (d, s, _, _) = build_and_compare(&balls);
        let nv = d.vertices().len();
        seen[nv] += 1;
        if nv > 0 {
            // A vertex touches all six pairs.
            assert_eq!(s.faces, 6);
        }
        match nv {
            0 => {
                // Only vertex-less edges: Line or Closed.
                assert_eq!(kinds(&d)[0] + kinds(&d)[1], 0, "{:?}", d.edges());
            }
            1 => assert_kinds(&d, [0, 4, 0, 0]),
            2 => {
                for omit in 0..4u32 {
                    let triple: Vec<u32> = (0..4).filter(|&x| x != omit).collect();
                    let es: Vec<_> = d
                        .edges()
                        .iter()
                        .enumerate()
                        .filter(|(_, e)| e.gates.to_vec() == triple)
                        .map(|(k, e)| (e, d.edge_kind(k)))
                        .collect();
                    let ok = (es.len() == 1 && es[0].1 == EdgeKind::Segment)
                        || (es.len() == 2 && es.iter().all(|e| e.1 == EdgeKind::Ray));
                    assert!(
                        ok,
                        "triple {triple:?}: {es:?}\nballs: {}",
                        format_balls(&balls)
                    );
                }
                assert_ne!(d.vertex_sphere(0), d.vertex_sphere(1));
            }
            _ => unreachable!(),
        }
    }
    println!(
        "four balls: vertex counts 0/1/2 seen {:?} in {tried} tries",
        seen
    );
    assert!(seen[1] >= 5 && seen[2] >= 5, "{seen:?}");
}

#[test]
fn five_balls() {
    // A tetrahedron around a small perturbed central ball: the central region is bounded.
    let balls = [
        Ball::new([1.0, 1.0, 1.0], 0.5),
        Ball::new([1.0, -1.0, -1.0], 0.55),
        Ball::new([-1.0, 1.0, -1.0], 0.45),
        Ball::new([-1.0, -1.0, 1.0], 0.5),
        Ball::new([0.05, 0.02, -0.03], 0.3),
    ];
    let (d, _, _, _) = build_and_compare(&balls);
    assert!(d.ball_info()[4].bounded(), "central ball bounded");
    assert_eq!(d.ball_faces(4).len(), 4);
    assert_eq!(d.vertices().len(), 4);
    for i in 0..4 {
        assert!(!d.ball_info()[i].bounded());
    }
    // Random general position.
    let mut rng = Rng::new(5);
    for _ in 0..20 {
        let balls = random_balls(&mut rng, 5, 5.0, 0.3, 1.8);
        build_and_compare(&balls);
    }
}

// ------------------------------------------------------------------------------------------
// Closed edge: "big brothers"
// ------------------------------------------------------------------------------------------

const BIG_L: Ball = Ball::new([-10.5, 0.0, 0.0], 10.0);
const BIG_R: Ball = Ball::new([10.5, 0.0, 0.0], 10.0);
const SMALL: Ball = Ball::new([0.0, 0.0, 0.0], 1.0);

#[test]
fn big_brothers_closed_edge() {
    // The trisector is the circle x = 0, ρ = 1.625, t = 0.625 (sqrt(110.25 + ρ²) − 10 = ρ − 1).
    for order in [[0usize, 1, 2], [2, 0, 1], [1, 2, 0]] {
        let src = [BIG_L, BIG_R, SMALL];
        let balls: Vec<Ball> = order.iter().map(|&i| src[i]).collect();
        let (d, _) = build_checked(&balls);
        assert_eq!(d.vertices().len(), 0);
        assert_kinds(&d, [0, 0, 0, 1]);
        assert_eq!(d.edges()[0].gates, [0, 1, 2]);
        assert_eq!(face_pairs(&d), vec![[0, 1], [0, 2], [1, 2]]);
        assert_eq!(d.components(), 1);
        let small = order.iter().position(|&i| i == 2).unwrap();
        for i in 0..3 {
            assert_eq!(
                d.ball_info()[i].bounded(),
                i == small,
                "ball {i} bounded flag"
            );
        }
    }
}

#[test]
fn big_brothers_among_far_balls() {
    let mut balls = vec![Ball::new([71.0, 13.0, -8.0], 1.1), BIG_L];
    let mut rng = Rng::new(77);
    for _ in 0..6 {
        // Far away: distance 60–100 from the origin, in general position.
        let dir = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        ];
        let n = norm(dir);
        let r = rng.range(60.0, 100.0);
        balls.push(Ball::new(
            [dir[0] / n * r, dir[1] / n * r, dir[2] / n * r],
            rng.range(0.8, 2.0),
        ));
    }
    balls.insert(4, SMALL);
    balls.push(BIG_R);
    let (il, is, ir) = (1u32, 4u32, balls.len() as u32 - 1);
    let (d, _, _, _) = build_and_compare(&balls);
    let mut want = [il, is, ir];
    want.sort_unstable();
    let closed: Vec<_> = d
        .edges()
        .iter()
        .enumerate()
        .filter(|&(k, _)| d.edge_kind(k) == EdgeKind::Closed)
        .collect();
    assert_eq!(closed.len(), 1, "{:?}", d.edges());
    assert_eq!(closed[0].1.gates, want);
    assert!(
        d.vertices().iter().all(|v| !v.balls.contains(&is)),
        "the small ball is in no vertex"
    );
    assert!(d.ball_info()[is as usize].bounded());
    let sf = d.ball_faces(is as usize);
    assert_eq!(sf.len(), 2);
    for &f in sf {
        assert_eq!(d.face_edges(f as usize), &[closed[0].0 as u32]);
    }
}

// ------------------------------------------------------------------------------------------
// Hidden balls
// ------------------------------------------------------------------------------------------

fn contains(outer: &Ball, inner: &Ball) -> bool {
    dist(outer.center, inner.center) + inner.radius <= outer.radius
}

#[test]
fn hidden_balls_take_part_in_nothing() {
    let a = Ball::new([0.0, 0.0, 0.0], 2.0);
    let inside = Ball::new([0.5, 0.0, 0.0], 1.0); // 0.5 + 1 < 2
    let tangent = Ball::new([1.0, 0.0, 0.0], 1.0); // 1 + 1 = 2 exactly: internally tangent
    let nested = Ball::new([0.6, 0.0, 0.0], 0.3); // inside `inside` and `a`
    let e = Ball::new([6.0, 1.0, 0.0], 1.5);
    let balls = vec![
        a,
        inside,
        e,
        Ball::new([1.0, 6.0, 0.5], 1.2),
        tangent,
        Ball::new([2.0, 2.0, 5.0], 1.0),
        e, // exact duplicate of ball 2
        Ball::new([-4.0, -1.0, 2.0], 1.3),
        nested,
        Ball::new([-1.0, 3.0, -4.0], 0.9),
    ];
    let (d, s, _, _) = build_and_compare(&balls);
    assert_eq!(s.hidden, 4);
    let info = d.ball_info();
    for i in [1usize, 4, 8] {
        assert!(info[i].hidden(), "ball {i} hidden");
        let by = info[i].hidden_by as usize;
        assert!(
            by < balls.len() && by != i && contains(&balls[by], &balls[i]),
            "ball {i} hidden_by {by}"
        );
    }
    // Exactly one of the duplicates is hidden, by the other.
    assert!(
        info[2].hidden() != info[6].hidden(),
        "exactly one duplicate hidden"
    );
    let (h, o) = if info[2].hidden() { (2, 6) } else { (6, 2) };
    assert_eq!(info[h].hidden_by, o as u32);
    for i in [0usize, 3, 5, 7, 9] {
        assert!(
            !info[i].hidden() && info[i].hidden_by == NONE,
            "ball {i} visible"
        );
    }
    for hb in [1u32, 4, 8, h as u32] {
        assert!(d.vertices().iter().all(|v| !v.balls.contains(&hb)));
        assert!(d.edges().iter().all(|e| !e.gates.contains(&hb)));
        assert!(d.faces().iter().all(|f| !f.balls.contains(&hb)));
        assert!(d.ball_faces(hb as usize).is_empty());
    }
    // The same diagram as without the hidden balls (indices mapped).
    let keep: Vec<usize> = (0..balls.len()).filter(|&i| !info[i].hidden()).collect();
    let reduced: Vec<Ball> = keep.iter().map(|&i| balls[i]).collect();
    let (r, _) = build_checked(&reduced);
    let map = |x: u32| keep[x as usize] as u32;
    let mut q1 = vertex_quads(&d);
    let mut q2: Vec<[u32; 4]> = r.vertices().iter().map(|v| v.balls.map(map)).collect();
    q1.sort_unstable();
    q2.sort_unstable();
    assert_eq!(q1, q2);
    let mut e1: Vec<([u32; 3], EdgeKind)> = d.edges().iter().enumerate().map(|(k, e)| (e.gates, d.edge_kind(k))).collect();
    let mut e2: Vec<([u32; 3], EdgeKind)> = r
        .edges()
        .iter()
        .enumerate()
        .map(|(k, e)| (e.gates.map(map), r.edge_kind(k)))
        .collect();
    e1.sort_by_key(|x| (x.0, x.1 as u8));
    e2.sort_by_key(|x| (x.0, x.1 as u8));
    assert_eq!(e1, e2);
    let mut f2: Vec<[u32; 2]> = r.faces().iter().map(|f| f.balls.map(map)).collect();
    f2.sort_unstable();
    assert_eq!(face_pairs(&d), f2);
}

#[test]
fn all_but_one_hidden() {
    // Everything inside one big ball: a single visible ball, no faces.
    let balls = vec![
        Ball::new([0.0, 0.0, 0.0], 1.0),
        Ball::new([0.0, 0.0, 0.0], 10.0),
        Ball::new([0.0, 0.0, 0.0], 10.0),
        Ball::new([3.0, 2.0, 1.0], 2.0),
        Ball::new([-9.0, 0.0, 0.0], 1.0), // internally tangent
    ];
    let (d, s) = build_checked(&balls);
    assert_eq!(s.hidden, 4);
    assert_eq!(
        (
            d.vertices().len(),
            d.edges().len(),
            d.faces().len(),
            d.components()
        ),
        (0, 0, 0, 0)
    );
    assert!(d.ball_info()[1].hidden() != d.ball_info()[2].hidden());
    assert!(d.ball_info()[0].hidden() && d.ball_info()[3].hidden() && d.ball_info()[4].hidden());
}

// ------------------------------------------------------------------------------------------
// Collinear and coplanar centres
// ------------------------------------------------------------------------------------------

#[test]
fn collinear_equal_radii_parallel_planes() {
    let xs = [0.0, 3.0, 7.0, 12.0, 12.5];
    let balls: Vec<Ball> = xs.iter().map(|&x| Ball::new([x, 0.0, 0.0], 1.0)).collect();
    let (d, s) = build_checked(&balls);
    assert_eq!((s.vertices, s.edges, s.components), (0, 0, 0));
    assert_eq!(face_pairs(&d), vec![[0, 1], [1, 2], [2, 3], [3, 4]]);
    // Along another axis direction (exactly collinear in f64) and shuffled order.
    let balls: Vec<Ball> = [2.0, -5.0, 9.0, 0.5]
        .iter()
        .map(|&s| Ball::new([1.0 + s, -2.0 + 2.0 * s, 3.0 - 2.0 * s], 0.7))
        .collect();
    let (d, s) = build_checked(&balls);
    assert_eq!((s.vertices, s.edges), (0, 0));
    // Order along the line: 1 (-5), 3 (0.5), 0 (2), 2 (9).
    assert_eq!(face_pairs(&d), vec![[0, 2], [0, 3], [1, 3]]);
}

/// Expected closed edges of balls with centres on the x axis: each triple has at most one
/// trisector circle (centre x, radius ρ, tangent sphere radius t), found from two linear
/// equations in (x, t); it is an edge when no other ball is closer to its points.
fn collinear_closed_edges(balls: &[Ball]) -> Vec<[u32; 3]> {
    let n = balls.len();
    let a: Vec<f64> = balls.iter().map(|b| b.center[0]).collect();
    let r: Vec<f64> = balls.iter().map(|b| b.radius).collect();
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let (m11, m12, b1) = (
                    2.0 * (a[j] - a[i]),
                    2.0 * (r[j] - r[i]),
                    a[j] * a[j] - a[i] * a[i] - r[j] * r[j] + r[i] * r[i],
                );
                let (m21, m22, b2) = (
                    2.0 * (a[k] - a[i]),
                    2.0 * (r[k] - r[i]),
                    a[k] * a[k] - a[i] * a[i] - r[k] * r[k] + r[i] * r[i],
                );
                let det = m11 * m22 - m12 * m21;
                if det.abs() < 1e-9 {
                    continue;
                }
                let x = (b1 * m22 - m12 * b2) / det;
                let t = (m11 * b2 - b1 * m21) / det;
                if [i, j, k].iter().any(|&q| t + r[q] < 0.0) {
                    continue;
                }
                let rho2 = (t + r[i]).powi(2) - (x - a[i]).powi(2);
                if rho2 <= 1e-9 {
                    continue;
                }
                let p = [x, rho2.sqrt(), 0.0];
                let empty = (0..n)
                    .filter(|m| ![i, j, k].contains(m))
                    .all(|m| dist(p, balls[m].center) - r[m] > t + 1e-9);
                if empty {
                    out.push([i as u32, j as u32, k as u32]);
                }
            }
        }
    }
    out
}

#[test]
fn collinear_unequal_radii() {
    let scenes = vec![
        // Big brothers plus more balls along the axis.
        vec![
            BIG_L,
            SMALL,
            BIG_R,
            Ball::new([25.0, 0.0, 0.0], 3.0),
            Ball::new([40.0, 0.0, 0.0], 2.5),
        ],
        // Increasing radii, spaced.
        vec![
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([5.0, 0.0, 0.0], 1.5),
            Ball::new([11.0, 0.0, 0.0], 2.0),
            Ball::new([18.0, 0.0, 0.0], 1.2),
        ],
        // Small balls squeezed between large ones.
        vec![
            Ball::new([-6.0, 0.0, 0.0], 5.0),
            Ball::new([0.0, 0.0, 0.0], 0.8),
            Ball::new([6.5, 0.0, 0.0], 5.5),
            Ball::new([13.0, 0.0, 0.0], 0.6),
            Ball::new([19.0, 0.0, 0.0], 5.2),
        ],
    ];
    for balls in scenes {
        let want = collinear_closed_edges(&balls);
        let (d, s) = build_checked(&balls);
        assert_eq!(s.vertices, 0, "collinear centres give no isolated vertex");
        let mut got: Vec<[u32; 3]> = d.edges().iter().map(|e| e.gates).collect();
        got.sort_unstable();
        assert!(
            (0..d.edges().len()).all(|e| d.edge_kind(e) == EdgeKind::Closed),
            "{:?}",
            d.edges()
        );
        assert_eq!(got, want, "closed edges of {}", format_balls(&balls));
        assert_eq!(s.components, want.len());
    }
}

#[test]
fn coplanar_unequal_radii_mirror_pairs() {
    let mut rng = Rng::new(8);
    let mut pairs_seen = 0;
    for n in [4usize, 5, 6, 8, 10] {
        for _ in 0..3 {
            let balls: Vec<Ball> = (0..n)
                .map(|_| {
                    Ball::new(
                        [rng.range(0.0, 8.0), rng.range(0.0, 8.0), 0.0],
                        rng.range(0.5, 1.8),
                    )
                })
                .collect();
            let (d, _, _, _) = build_and_compare(&balls);
            let l = scene_scale(&balls);
            for (k, v) in d.vertices().iter().enumerate() {
                assert!(
                    v.center[2].abs() > 1e-9 * l,
                    "vertex {k} in the plane: {v:?}"
                );
                let m = d.vertices().iter().position(|w| {
                    w.balls == v.balls
                        && (w.center[0] - v.center[0]).abs() <= 1e-9 * l
                        && (w.center[1] - v.center[1]).abs() <= 1e-9 * l
                        && (w.center[2] + v.center[2]).abs() <= 1e-9 * l
                        && (w.radius - v.radius).abs() <= 1e-9 * l
                });
                let m = m.unwrap_or_else(|| {
                    panic!(
                        "vertex {k} {v:?} has no mirror image\nballs: {}",
                        format_balls(&balls)
                    )
                });
                assert_ne!(
                    d.vertex_sphere(m),
                    d.vertex_sphere(k),
                    "mirror pair has distinct sphere indices"
                );
                pairs_seen += 1;
            }
        }
    }
    assert!(pairs_seen > 20, "{pairs_seen}");
}

#[test]
fn coplanar_equal_radii_extruded_2d_diagram() {
    // Equal radii in a plane: the 2D Voronoi diagram extruded; edges are lines perpendicular to
    // the plane, one per Delaunay triangle, and there are no vertices.
    let mut rng = Rng::new(9);
    for n in [3usize, 5, 8, 12] {
        let balls: Vec<Ball> = (0..n)
            .map(|_| Ball::new([rng.range(0.0, 9.0), rng.range(0.0, 9.0), 0.0], 1.0))
            .collect();
        let (d, s, _, _) = build_and_compare(&balls);
        assert_eq!(s.vertices, 0);
        assert!(
            (0..d.edges().len()).all(|e| d.edge_kind(e) == EdgeKind::Line),
            "{:?}",
            d.edges()
        );
        assert_eq!(s.components, s.edges);
        // Planar Delaunay: E_2d = 3n − 3 − h and T = 2n − 2 − h, so faces = edges + n − 1.
        assert_eq!(
            s.faces,
            s.edges + n - 1,
            "Euler for the planar Delaunay triangulation"
        );
    }
}

#[test]
fn equal_radii_random() {
    let mut rng = Rng::new(10);
    for n in [6usize, 10, 16, 25] {
        for _ in 0..3 {
            let side = 2.5 * (n as f64).cbrt();
            let balls = random_balls(&mut rng, n, side, 1.3, 1.3);
            build_and_compare(&balls);
        }
    }
}

#[test]
fn points_zero_radii() {
    // Ordinary Voronoi diagram of points: all vertex radii positive, brute force agrees.
    let mut rng = Rng::new(11);
    for n in [5usize, 9, 15, 24] {
        let balls = random_balls(&mut rng, n, 10.0, 0.0, 0.0);
        let (d, _, _, _) = build_and_compare(&balls);
        assert!(d.vertices().iter().all(|v| v.radius > 0.0));
        // Delaunay: every visible point has a face; regions of hull points are unbounded.
        assert!((0..n).all(|i| !d.ball_faces(i).is_empty()));
    }
}

// ------------------------------------------------------------------------------------------
// Regressions: minimal inputs found by the random tests (each checked by the brute force,
// including its vertex-less edge probe, and by an independent sweep along the trisector)
// ------------------------------------------------------------------------------------------

#[test]
fn regression_far_line_edge_three_balls() {
    // Balls 0 and 2 nearly internally tangent: their sheet is a narrow cone around ball 0's
    // side, and it meets ball 1's bisectors only far away (t ≈ 2566 with L ≈ 22). The trisector
    // exists, so three balls have one Line edge and three faces.
    let balls = vec![
        Ball::new(
            [12.007800107346855, 10.186274013436678, 2.7099744744017995],
            0.38300190805298795,
        ),
        Ball::new(
            [30.881190686007784, 22.020027142079407, 0.6019052483115032],
            0.2633894294325332,
        ),
        Ball::new(
            [12.145938147643657, 10.495291162466026, 3.189261591574538],
            0.9184497956855326,
        ),
    ];
    let (d, _, _, _) = build_and_compare(&balls);
    assert_kinds(&d, [0, 0, 1, 0]);
    assert_eq!(face_pairs(&d), vec![[0, 1], [0, 2], [1, 2]]);
}

#[test]
fn regression_vertexless_edges_four_balls() {
    // Four balls without any vertex; the brute force expects the listed vertex-less edges.
    let cases: Vec<(Vec<Ball>, Vec<([u32; 3], EdgeKind)>)> = vec![
        (
            vec![
                Ball::new([0.0, 0.0, 0.0], 0.0),
                Ball::new([0.0, 0.0, -4.800196471830531], 0.0),
                Ball::new(
                    [-4.009926485248309, 0.9429194693425167, 4.9976190723057545],
                    0.7042765066814547,
                ),
                Ball::new(
                    [-4.701072024218268, 0.0, 4.436559251356312],
                    1.9652461285907115,
                ),
            ],
            vec![([0, 1, 3], EdgeKind::Line), ([0, 2, 3], EdgeKind::Line)],
        ),
        (
            vec![
                Ball::new(
                    [3.422921374481185, 5.50509718724794, 7.4075780397288336],
                    0.9360334043584799,
                ),
                Ball::new(
                    [0.8470480220290381, 5.33332183246479, 5.937018464964957],
                    1.1964116097345432,
                ),
                Ball::new(
                    [2.9739146297403702, 5.81673484581862, 6.628440313743771],
                    1.8751067866977833,
                ),
                Ball::new(
                    [2.9943957214031234, 2.962648397124179, 6.613384727841454],
                    0.8109226609917791,
                ),
            ],
            vec![],
        ),
        (
            vec![
                Ball::new(
                    [3.6144092802861008, 1.3456892869372976, 2.951349344386755],
                    1.9994770946732512,
                ),
                Ball::new(
                    [2.7738371721197836, 5.806177780677076, 8.064079224056314],
                    1.4267565810709701,
                ),
                Ball::new(
                    [1.6899675623324668, 3.3305609291041303, 1.561317873996875],
                    1.9108385131948007,
                ),
                Ball::new(
                    [2.8698140242694232, 1.4053718394412398, 2.4425714473721456],
                    1.113808473034625,
                ),
            ],
            vec![],
        ),
    ];
    let mut failures = Vec::new();
    for (k, (balls, want)) in cases.iter().enumerate() {
        let bf = brute_force(balls);
        assert!(
            bf.vertices.is_empty() && bf.ties.is_empty(),
            "case {k}: {bf:?}"
        );
        for (g, kind) in want {
            let e = bf
                .free_edges
                .iter()
                .find(|e| e.gates == *g)
                .unwrap_or_else(|| panic!("case {k}: oracle lacks {g:?}"));
            assert_eq!(
                e.closed,
                Some(*kind == EdgeKind::Closed),
                "case {k}: oracle kind of {g:?}"
            );
        }
        if let Err(e) = std::panic::catch_unwind(|| build_and_compare(balls)) {
            let msg = e.downcast_ref::<String>().cloned().unwrap_or_default();
            failures.push(format!("case {k}: {msg}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn regression_far_vertex_accuracy() {
    // Two vertices of four balls, one far away (t ≈ 11782, L ≈ 13.8, ill-conditioned). The
    // reference solution (60-digit Newton) is
    // (727.3900231333169647, -1769.2139130100782475, 11635.079942010798569), t = 11782.123702901636564;
    // the brute force is within 1.5e-9 of it.
    let balls = vec![
        Ball::new(
            [6.521628463333987, 6.75480883263985, 7.934555787779219],
            1.9429116319465092,
        ),
        Ball::new(
            [5.463894525982943, 0.30349515994343745, 7.667966455059733],
            1.3001816185046189,
        ),
        Ball::new(
            [3.3063445759885126, 3.9998038667071523, 8.021187449670224],
            1.639674784189744,
        ),
        Ball::new(
            [0.9332242117536015, 5.746634076435961, 8.087270453944852],
            1.9835186425481548,
        ),
    ];
    let (d, _, _, _) = build_and_compare(&balls);
    let far = d
        .vertices()
        .iter()
        .find(|v| v.radius > 1e4)
        .expect("the far vertex");
    let exact = [
        727.3900231333169647,
        -1769.2139130100782475,
        11635.079942010798569,
    ];
    let l = scene_scale(&balls);
    assert!(
        dist(far.center, exact) <= 1e-9 * (l + far.radius),
        "{:?} is {:.3e} from the reference",
        far.center,
        dist(far.center, exact)
    );
}
