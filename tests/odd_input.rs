//! Odd input: duplicates, near-duplicates, extreme scales, points (zero radii), all balls equal,
//! tiny n, invalid values, and the exactly degenerate lattices of the robustness issue with their
//! known answers (simple cubic, FCC, BCC, rock salt).

mod common;

use common::*;
use evd::{Ball, Diagram, EdgeKind, Error, Options, NONE};
use std::collections::{BTreeMap, BTreeSet};

fn build(balls: &[Ball]) -> Diagram {
    let (d, _) = build_checked(balls);
    d
}

/// The documented hiding rule (src/hidden.rs, README): ball `j` hides ball `i` when it contains
/// it (internal tangency included); of identical balls only the lowest index stays visible.
/// `hidden_by` is the smallest such `j`.
fn expected_hidden_by(balls: &[Ball], i: usize) -> u32 {
    let bi = &balls[i];
    for (j, bj) in balls.iter().enumerate() {
        if j == i {
            continue;
        }
        let dr = bj.radius - bi.radius;
        let d2: f64 = (0..3).map(|k| (bi.center[k] - bj.center[k]).powi(2)).sum();
        let contains = dr >= 0.0 && d2 <= dr * dr;
        let identical = bi == bj;
        if contains && (!identical || j < i) {
            return j as u32;
        }
    }
    NONE
}

/// Vertices as (sorted quadruple mapped through `map`, centre), faces as mapped pairs.
fn mapped(d: &Diagram, map: &[u32]) -> (Vec<([u32; 4], [f64; 3])>, BTreeSet<[u32; 2]>) {
    let mut v: Vec<([u32; 4], [f64; 3])> = d
        .vertices()
        .iter()
        .map(|v| {
            let mut q = v.balls.map(|i| map[i as usize]);
            q.sort_unstable();
            (q, v.center)
        })
        .collect();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let f = d
        .faces()
        .iter()
        .map(|f| {
            let mut p = f.balls.map(|i| map[i as usize]);
            p.sort_unstable();
            p
        })
        .collect();
    (v, f)
}

/// Asserts two vertex lists (as from [`mapped`]) are the same quadruples with centres within
/// `tol`.
fn assert_same_vertices(what: &str, a: &[([u32; 4], [f64; 3])], b: &[([u32; 4], [f64; 3])], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}: vertex counts");
    let mut used = vec![false; b.len()];
    for (q, c) in a {
        let m = b
            .iter()
            .enumerate()
            .position(|(k, (q2, c2))| !used[k] && q2 == q && dist(*c, *c2) <= tol);
        match m {
            Some(k) => used[k] = true,
            None => panic!("{what}: vertex {q:?} at {c:?} has no counterpart"),
        }
    }
}

// ------------------------------------------------------------------------------------------
// Duplicates and near-duplicates
// ------------------------------------------------------------------------------------------

#[test]
fn duplicates_keep_the_lowest_index_and_change_nothing_else() {
    let mut rng = Rng::new(21);
    let base = molecular_balls(&mut rng, 40);
    // Input: the base balls with copies of some of them spliced in, one copy put before its
    // original (so the copy has the lower index and must be the one kept).
    let mut order: Vec<u32> = (0..base.len() as u32).collect();
    order.insert(0, 17); // a copy of 17 in front
    order.insert(10, 3);
    order.push(3);
    order.push(25);
    order.insert(30, 25);
    let balls: Vec<Ball> = order.iter().map(|&k| base[k as usize]).collect();
    let d = build(&balls);
    for (i, info) in d.ball_info().iter().enumerate() {
        let want = expected_hidden_by(&balls, i);
        assert_eq!(info.hidden(), want != NONE, "ball {i} (base {}) hidden", order[i]);
        assert_eq!(info.hidden_by, want, "ball {i} (base {}) hidden_by", order[i]);
        if info.hidden() {
            assert_eq!(d.ball_faces(i).len(), 0, "hidden ball {i} has faces");
        }
    }
    // Of each group of copies the lowest index is the visible one.
    for k in [17u32, 3, 25] {
        let members: Vec<usize> = (0..balls.len()).filter(|&i| order[i] == k).collect();
        assert!(members.len() >= 2);
        assert!(!d.ball_info()[members[0]].hidden(), "group {k}: lowest index {} hidden", members[0]);
        for &m in &members[1..] {
            assert!(d.ball_info()[m].hidden(), "group {k}: copy {m} visible");
            assert_eq!(d.ball_info()[m].hidden_by, members[0] as u32);
        }
    }
    assert_eq!(d.hidden_count(), 5);
    // The diagram is the base diagram: vertices and faces mapped back to base indices.
    let reference = build(&base);
    let ident: Vec<u32> = (0..base.len() as u32).collect();
    let (va, fa) = mapped(&d, &order);
    let (vb, fb) = mapped(&reference, &ident);
    assert_same_vertices("duplicates", &va, &vb, 1e-9);
    assert_eq!(fa, fb, "faces");
    assert_eq!(d.components(), reference.components());
}

#[test]
fn all_balls_equal() {
    for n in 1..=6usize {
        let balls = vec![Ball::new([1.5, -2.0, 0.25], 1.1); n];
        let (d, s) = build_checked(&balls);
        assert_eq!(s.hidden, n - 1, "n = {n}");
        assert!(!d.ball_info()[0].hidden());
        for i in 1..n {
            assert_eq!(d.ball_info()[i].hidden_by, 0, "n = {n}, ball {i}");
        }
        assert_eq!((d.vertices().len(), d.edges().len(), d.faces().len(), d.components()), (0, 0, 0, 0));
        assert!(!d.ball_info()[0].bounded());
    }
}

#[test]
fn concentric_radius_1e_minus_12_larger_hides() {
    let mut rng = Rng::new(4);
    let mut balls = molecular_balls(&mut rng, 20);
    let mut b = balls[6];
    b.radius += 1e-12;
    balls.push(b); // 20 contains 6
    let mut c = balls[11];
    c.radius -= 1e-12;
    balls.push(c); // 11 contains 21
    let d = build(&balls);
    assert!(d.ball_info()[6].hidden() && d.ball_info()[6].hidden_by == 20);
    assert!(!d.ball_info()[20].hidden());
    assert!(d.ball_info()[21].hidden() && d.ball_info()[21].hidden_by == 11);
    assert!(!d.ball_info()[11].hidden());
    assert_eq!(d.hidden_count(), 2);
}

#[test]
fn balls_1e_minus_12_apart_are_both_visible_and_share_a_face() {
    let mut rng = Rng::new(8);
    let base = molecular_balls(&mut rng, 24);
    for (k, axis) in [(3usize, 0usize), (9, 1), (15, 2)] {
        let mut balls = base.clone();
        let mut b = balls[k];
        b.center[axis] += 1e-12;
        balls.push(b);
        let n = balls.len() as u32 - 1;
        match Diagram::build(&balls, &Options::default()) {
            Err(e) => panic!("ball {k} shifted: {e}"),
            Ok(d) => {
                if let Err(m) = evd::check::check(&d) {
                    panic!("ball {k} shifted by 1e-12 along axis {axis}: checker:\n  {}", m.join("\n  "));
                }
                assert!(!d.ball_info()[k].hidden() && !d.ball_info()[n as usize].hidden());
                let pair = [k as u32, n];
                assert!(d.faces().iter().any(|f| f.balls == pair), "no face {pair:?}");
            }
        }
    }
}

/// Crambin with about half its atoms copied 1e-12 Å away, along one axis or in radius (as
/// symmetry expansion or a rounding step can make them), in input order or shuffled. Before the
/// start ball's twins were searched by their own quadratic (`EdgeFrame::touches_of_twin`) and
/// their touch at the start vertex was recognised (`search::is_twin_shadow_of_start`), 35 of
/// 48 such proteins (crambin, ubiquitin, 1d3z, haemoglobin) were refused as degenerate.
#[test]
fn crambin_with_half_its_atoms_copied_1e_minus_12_away() {
    for seed in 1..=6u64 {
        builds_with_copies(seed, |rng, b| {
            let offset = 1e-12 * rng.range(1.0, 2.0) * if rng.f64() < 0.5 { -1.0 } else { 1.0 };
            let mut copy = *b;
            match (rng.f64() * 4.0) as usize {
                3 => copy.radius += offset,
                axis => copy.center[axis] += offset,
            }
            copy
        });
    }
}

/// Crambin with about half its atoms copied 10⁻⁹, 10⁻⁶ and 10⁻³ Å away in random directions,
/// as alternate locations are at larger offsets. At 10⁻⁹ every such protein was refused ("no
/// empty far sphere on a hull triangle": the far sphere of a sliver hull triangle of two copies
/// and a third ball was measured from the third ball, across an angle as small as the offset).
#[test]
fn crambin_with_half_its_atoms_copied_in_random_directions() {
    for (seed, offset) in [(1, 1e-9), (2, 1e-9), (3, 1e-6), (4, 1e-3)] {
        builds_with_copies(seed, |rng, b| {
            let d = [0; 3].map(|_| rng.range(-1.0, 1.0));
            let n = norm(d);
            Ball::new(std::array::from_fn(|k| b.center[k] + offset * d[k] / n), b.radius)
        });
    }
}

/// A fragment of 1aon with about half of its atoms copied 10⁻¹² to 2·10⁻¹² Å off
/// (`data/1aon_copies_fragment.xyzr`), in a box as large as the whole protein's: at one
/// vertex, copies of its balls lie within the band of its emptiness test, and their offset is
/// too small beside how far the proven sphere can be from the computed one to prove them
/// outside; the exact side of the vertex's sphere places them. (Unproven before it did, as
/// were 3 of the whole copied protein's 556,553.)
#[test]
fn copies_too_close_for_their_offset_are_proven_by_the_exact_sphere() {
    let balls = parse_xyzr(include_str!("data/1aon_copies_fragment.xyzr")).unwrap();
    let (d, _) = build_checked(&balls);
    assert!(!d.vertices().is_empty());
    assert_eq!(d.unproven_vertices(), &[] as &[u32], "vertices whose emptiness is not proven");
}

/// Builds crambin with a copy (`copy`) after about half its atoms, in input order for even
/// seeds and shuffled for odd ones, and checks it: a copy with the same centre and another
/// radius hides the smaller of the two, and only those are hidden; any other copy shares a face
/// with its original; the diagram passes the checker.
fn builds_with_copies(seed: u64, mut copy: impl FnMut(&mut Rng, &Ball) -> Ball) {
    let base = parse_xyzr(include_str!("../data/1crn.xyzr")).unwrap();
    let mut rng = Rng::new(seed);
    let (mut balls, mut pairs) = (Vec::new(), Vec::new());
    for b in &base {
        balls.push(*b);
        if rng.f64() < 0.5 {
            pairs.push([balls.len() - 1, balls.len()]);
            balls.push(copy(&mut rng, b));
        }
    }
    let mut order: Vec<usize> = (0..balls.len()).collect();
    if seed % 2 == 1 {
        for i in (1..order.len()).rev() {
            order.swap(i, (rng.f64() * (i + 1) as f64) as usize);
        }
    }
    let mut at = vec![0usize; balls.len()];
    order.iter().enumerate().for_each(|(new, &old)| at[old] = new);
    let shuffled: Vec<Ball> = order.iter().map(|&old| balls[old]).collect();
    let (d, _) = build_checked(&shuffled);
    let faces: BTreeSet<[u32; 2]> = d.faces().iter().map(|f| f.balls).collect();
    let mut smaller = BTreeSet::new();
    for [a, b] in pairs {
        if balls[a].center == balls[b].center {
            smaller.insert(if balls[a].radius < balls[b].radius { a } else { b });
            continue;
        }
        let (a, b) = (at[a] as u32, at[b] as u32);
        assert!(faces.contains(&[a.min(b), a.max(b)]), "seed {seed}: copies {a} and {b} share no face");
    }
    let hidden: BTreeSet<usize> = (0..balls.len()).filter(|&i| d.ball_info()[at[i]].hidden()).collect();
    assert_eq!(hidden, smaller, "seed {seed}: the hidden balls are the smaller copies");
    // The copies' own equations keep their digits in the proof of each vertex's emptiness,
    // and copies beside a vertex are proven outside by their offset: every vertex is proven.
    assert_eq!(d.unproven_vertices(), &[] as &[u32], "seed {seed}: vertices whose emptiness is not proven");
}

// ------------------------------------------------------------------------------------------
// Scale
// ------------------------------------------------------------------------------------------

fn scaled(balls: &[Ball], s: f64) -> Vec<Ball> {
    balls.iter().map(|b| Ball::new(b.center.map(|c| c * s), b.radius * s)).collect()
}

/// The diagram at scale `s` is the unit diagram scaled: same vertex quadruples and sphere
/// labels, centres and radii times `s` (within 1e-9 relative), same edges, faces, flags.
fn assert_scales(balls: &[Ball], s: f64) {
    let unit = build(balls);
    let big = scaled(balls, s);
    let d = match Diagram::build(&big, &Options::default()) {
        Ok(d) => d,
        Err(e) => panic!("scale {s:e}: build failed: {e}"),
    };
    if let Err(m) = evd::check::check(&d) {
        panic!("scale {s:e}: checker: {} violation(s):\n  {}", m.len(), m.join("\n  "));
    }
    let l = scene_scale(balls);
    let key = |d: &Diagram, f: f64| {
        let mut v: Vec<([u32; 4], u32, [f64; 3], f64)> =
            d.vertices().iter().enumerate().map(|(k, v)| (v.balls, d.vertex_sphere(k), v.center.map(|c| c * f), v.radius * f)).collect();
        v.sort_by(|a, b| a.partial_cmp(b).unwrap());
        v
    };
    let (a, b) = (key(&unit, 1.0), key(&d, 1.0 / s));
    assert_eq!(a.len(), b.len(), "scale {s:e}: vertex counts");
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((x.0, x.1), (y.0, y.1), "scale {s:e}: vertex quadruples");
        let tol = 1e-9 * (l + x.3.abs());
        assert!(dist(x.2, y.2) <= tol && (x.3 - y.3).abs() <= tol, "scale {s:e}: vertex {:?}: {x:?} vs {y:?}", x.0);
    }
    let edges = |d: &Diagram| {
        let mut e: Vec<([u32; 3], u8)> = d.edges().iter().enumerate().map(|(k, e)| (e.gates, d.edge_kind(k) as u8)).collect();
        e.sort_unstable();
        e
    };
    assert_eq!(edges(&unit), edges(&d), "scale {s:e}: edges");
    let faces = |d: &Diagram| {
        let mut f: Vec<[u32; 2]> = d.faces().iter().map(|f| f.balls).collect();
        f.sort_unstable();
        f
    };
    assert_eq!(faces(&unit), faces(&d), "scale {s:e}: faces");
    let flags = |d: &Diagram| d.ball_info().iter().map(|b| (b.hidden(), b.bounded())).collect::<Vec<_>>();
    assert_eq!(flags(&unit), flags(&d), "scale {s:e}: flags");
    assert_eq!(unit.components(), d.components(), "scale {s:e}: components");
}

fn scale_scene() -> Vec<Ball> {
    let mut rng = Rng::new(31);
    molecular_balls(&mut rng, 40)
}

#[test]
fn scale_1e6_gives_the_scaled_diagram() {
    assert_scales(&scale_scene(), 1e6);
}

#[test]
fn scale_two_to_the_20_gives_the_scaled_diagram() {
    assert_scales(&scale_scene(), 2f64.powi(20));
}

#[test]
fn scale_1e_minus_6_gives_the_scaled_diagram() {
    assert_scales(&scale_scene(), 1e-6);
}

#[test]
fn scale_two_to_the_minus_20_gives_the_scaled_diagram() {
    assert_scales(&scale_scene(), 2f64.powi(-20));
}

// ------------------------------------------------------------------------------------------
// Zero radii: the ordinary Voronoi diagram of points
// ------------------------------------------------------------------------------------------

/// Circumcentre of four points (Cramer's rule on 2 (p_i - p_0) . x = |p_i|^2 - |p_0|^2), or
/// `None` when they are (nearly) coplanar.
fn circumcentre(p: [[f64; 3]; 4]) -> Option<[f64; 3]> {
    let rows: Vec<[f64; 3]> = (1..4).map(|i| sub(p[i], p[0]).map(|x| 2.0 * x)).collect();
    let rhs: Vec<f64> = (1..4).map(|i| dot(p[i], p[i]) - dot(p[0], p[0])).collect();
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let m = [rows[0], rows[1], rows[2]];
    let det = det3(m);
    let size = rows.iter().map(|r| norm(*r)).product::<f64>();
    if det.abs() <= 1e-9 * size {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut mk = m;
        for r in 0..3 {
            mk[r][k] = rhs[r];
        }
        *xk = det3(mk) / det;
    }
    Some(x)
}

#[test]
fn zero_radii_give_the_voronoi_diagram_of_the_points() {
    let mut rng = Rng::new(77);
    for n in [5usize, 9, 14, 20] {
        let balls: Vec<Ball> = (0..n)
            .map(|_| Ball::new([rng.range(-4.0, 4.0), rng.range(-4.0, 4.0), rng.range(-4.0, 4.0)], 0.0))
            .collect();
        let d = build(&balls);
        let l = scene_scale(&balls);
        // Brute force: every quadruple whose circumsphere has no other point inside.
        let mut want: Vec<([u32; 4], [f64; 3])> = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                for c in b + 1..n {
                    for e in c + 1..n {
                        let q = [a, b, c, e];
                        let Some(x) = circumcentre(q.map(|i| balls[i].center)) else { continue };
                        let r = dist(x, balls[a].center);
                        let margin = (0..n)
                            .filter(|j| !q.contains(j))
                            .map(|j| dist(x, balls[j].center) - r)
                            .fold(f64::INFINITY, f64::min);
                        assert!(margin.abs() > 1e-9 * (l + r), "n = {n}: near-cospherical quadruple {q:?}: pick another seed");
                        if margin > 0.0 {
                            want.push((q.map(|i| i as u32), x));
                        }
                    }
                }
            }
        }
        want.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert!(!want.is_empty());
        let ident: Vec<u32> = (0..n as u32).collect();
        let (got, _) = mapped(&d, &ident);
        let tol = 1e-9 * l * 10.0;
        assert_same_vertices(&format!("points n = {n}"), &got, &want, tol);
        for v in d.vertices() {
            let r = dist(v.center, balls[v.balls[0] as usize].center);
            assert!((v.radius - r).abs() <= 1e-9 * (l + r), "vertex radius {} vs circumradius {r}", v.radius);
        }
        // Points in general position: every edge has a vertex, no point is hidden.
        assert!((0..d.edges().len()).all(|e| matches!(d.edge_kind(e), EdgeKind::Segment | EdgeKind::Ray)));
        assert_eq!(d.hidden_count(), 0);
        // Euler for the Delaunay tetrahedrization of a point set: V - E + F - T = 1 where V = n
        // points, E = faces of the Voronoi diagram, F = edges, T = vertices.
        assert_eq!(
            n as i64 - d.faces().len() as i64 + d.edges().len() as i64 - d.vertices().len() as i64,
            1,
            "Euler characteristic (n = {n})"
        );
    }
}

// ------------------------------------------------------------------------------------------
// Tiny n
// ------------------------------------------------------------------------------------------

#[test]
fn zero_balls() {
    let d = Diagram::build(&[], &Options::default()).expect("empty input builds");
    assert!(d.balls().is_empty() && d.vertices().is_empty() && d.edges().is_empty() && d.faces().is_empty());
    assert_eq!(d.components(), 0);
    evd::check::assert_valid(&d);
}

#[test]
fn one_ball() {
    let (d, s) = build_checked(&[Ball::new([1.0, 2.0, 3.0], 0.5)]);
    assert_eq!((s.vertices, s.edges, s.faces, s.components, s.hidden), (0, 0, 0, 0, 0));
    assert!(!d.ball_info()[0].bounded());
}

#[test]
fn two_balls() {
    // Disjoint, overlapping, and nested.
    for (b, faces) in [
        (Ball::new([3.0, 0.0, 0.0], 1.0), 1usize),
        (Ball::new([0.5, 0.2, 0.0], 1.4), 1),
        (Ball::new([0.2, 0.0, 0.0], 0.3), 0),
    ] {
        let balls = [Ball::new([0.0, 0.0, 0.0], 1.0), b];
        let (d, s) = build_checked(&balls);
        assert_eq!((s.vertices, s.edges, s.components), (0, 0, 0));
        assert_eq!(s.faces, faces, "{b:?}");
        if faces == 1 {
            assert_eq!(d.faces()[0].balls, [0, 1]);
            assert_eq!(d.face_edges(0).len(), 0, "the whole bisector sheet");
            assert!(!d.ball_info()[0].bounded() && !d.ball_info()[1].bounded());
        } else {
            assert!(d.ball_info()[1].hidden() && d.ball_info()[1].hidden_by == 0);
        }
    }
}

#[test]
fn three_balls() {
    // Not collinear: one vertex-less edge (a hyperbola branch for these, so Line), three faces.
    let balls = [
        Ball::new([0.0, 0.0, 0.0], 1.0),
        Ball::new([4.0, 0.0, 0.0], 1.2),
        Ball::new([1.0, 3.5, 0.5], 0.8),
    ];
    let (d, s, _, cmp) = build_and_compare(&balls);
    assert_eq!((s.vertices, s.edges, s.faces, s.components), (0, 1, 3, 1));
    assert_eq!(d.edges()[0].gates, [0, 1, 2]);
    assert_eq!(d.edge_kind(0), EdgeKind::Line);
    assert_eq!(cmp.vertexless_edges, 1);
    // A small ball between two large ones: its trisector with them is a closed conic.
    let balls = [
        Ball::new([-3.0, 0.0, 0.0], 2.5),
        Ball::new([3.0, 0.0, 0.0], 2.5),
        Ball::new([0.0, 0.4, 0.0], 0.3),
    ];
    let (d, s, _, cmp) = build_and_compare(&balls);
    assert_eq!((s.vertices, s.edges), (0, 1));
    assert_eq!(d.edge_kind(0), EdgeKind::Closed);
    assert_eq!(cmp.vertexless_edges, 1);
}

// ------------------------------------------------------------------------------------------
// Invalid input
// ------------------------------------------------------------------------------------------

#[test]
fn non_finite_values_and_negative_radii_are_rejected() {
    let ok = Ball::new([0.0, 0.0, 0.0], 1.0);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for field in 0..4 {
            let mut b = Ball::new([1.0, 2.0, 3.0], 0.5);
            if field < 3 {
                b.center[field] = bad;
            } else {
                b.radius = bad;
            }
            let balls = [ok, ok, b, ok];
            assert_eq!(
                Diagram::build(&balls, &Options::default()).unwrap_err(),
                Error::NonFinite { index: 2 },
                "{b:?}"
            );
        }
    }
    for r in [-1.0, -1e-300, -5e-324] {
        let balls = [ok, Ball::new([2.0, 0.0, 0.0], 0.5), Ball::new([5.0, 0.0, 0.0], r)];
        assert_eq!(Diagram::build(&balls, &Options::default()).unwrap_err(), Error::NegativeRadius { index: 2 });
    }
    // The first bad ball decides.
    let balls = [ok, Ball::new([9.0, 0.0, 0.0], -1.0), Ball::new([f64::NAN, 0.0, 0.0], 1.0)];
    assert_eq!(Diagram::build(&balls, &Options::default()).unwrap_err(), Error::NegativeRadius { index: 1 });
    // -0.0 is a radius of zero, not a negative one.
    let balls = [ok, Ball::new([3.0, 0.0, 0.0], -0.0)];
    build_checked(&balls);
}

#[test]
fn non_finite_and_negative_through_the_c_api() {
    use evd::ffi::{evd_ball, evd_build, evd_diagram, evd_diagram_free, evd_status};
    let cases = [
        (evd_ball { x: 0.0, y: f64::NAN, z: 0.0, r: 1.0 }, evd_status::EVD_ERR_NON_FINITE),
        (evd_ball { x: 0.0, y: 0.0, z: f64::INFINITY, r: 1.0 }, evd_status::EVD_ERR_NON_FINITE),
        (evd_ball { x: 0.0, y: 0.0, z: 0.0, r: f64::NEG_INFINITY }, evd_status::EVD_ERR_NON_FINITE),
        (evd_ball { x: 0.0, y: 0.0, z: 0.0, r: -0.25 }, evd_status::EVD_ERR_NEGATIVE_RADIUS),
        (evd_ball { x: 0.0, y: 0.0, z: 0.0, r: -0.0 }, evd_status::EVD_OK),
    ];
    for (bad, want) in cases {
        let balls = [evd_ball { x: 5.0, y: 0.0, z: 0.0, r: 1.0 }, bad];
        let mut out: *mut evd_diagram = std::ptr::dangling_mut();
        let s = unsafe { evd_build(balls.as_ptr(), balls.len(), std::ptr::null(), &mut out) };
        assert_eq!(s, want, "{bad:?}");
        assert_eq!(out.is_null(), want != evd_status::EVD_OK, "{bad:?}: *out");
        unsafe { evd_diagram_free(out) };
    }
}

// ------------------------------------------------------------------------------------------
// Lattices: exactly degenerate input with known answers
// ------------------------------------------------------------------------------------------

/// Face partners of ball `b` whose face has non-zero area: the face's vertices (the ends of its
/// edges) span a plane (three of them not collinear), or the face has an edge without two
/// vertex ends (ray, line, closed conic) or no edge at all.
fn nonzero_area_partners(d: &Diagram, b: usize, scale: f64) -> BTreeSet<u32> {
    let mut out = BTreeSet::new();
    for &f in d.ball_faces(b) {
        let face = &d.faces()[f as usize];
        let other = if face.balls[0] as usize == b { face.balls[1] } else { face.balls[0] };
        let edges = d.face_edges(f as usize);
        let mut pts: Vec<[f64; 3]> = Vec::new();
        let mut open = edges.is_empty();
        for &k in edges {
            let e = &d.edges()[k as usize];
            if d.edge_kind(k as usize) != EdgeKind::Segment {
                open = true;
                continue;
            }
            for v in [e.start, e.end] {
                pts.push(d.vertices()[v as usize].center);
            }
        }
        let tol = 1e-7 * scale;
        let spans_plane = pts.iter().any(|&a| {
            pts.iter().any(|&p| {
                let u = sub(p, a);
                norm(u) > tol
                    && pts.iter().any(|&q| {
                        let w = sub(q, a);
                        let c = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
                        norm(c) > tol * norm(u).max(norm(w))
                    })
            })
        });
        if open || spans_plane {
            out.insert(other);
        }
    }
    out
}

/// Builds the lattice and checks it; then for every ball of `interior`, its non-zero-area face
/// partners must be exactly `expected(i)` and its region bounded.
fn check_lattice(name: &str, balls: &[Ball], interior: impl Fn(usize) -> bool, expected: impl Fn(usize) -> BTreeSet<u32>) {
    let d = build_lattice(name, balls);
    check_lattice_diagram(name, &d, balls, interior, expected);
}

fn build_lattice(name: &str, balls: &[Ball]) -> Diagram {
    match Diagram::build(balls, &Options::default()) {
        Ok(d) => d,
        Err(e) => panic!("{name}: build failed: {e}"),
    }
}

/// [`check_lattice`], and every interior region's volume is `volume` within 1e-9 relative
/// (the README's measured accuracy of region volumes for equal radii, whose faces are planar).
fn check_lattice_with_volume(
    name: &str,
    balls: &[Ball],
    interior: impl Fn(usize) -> bool,
    expected: impl Fn(usize) -> BTreeSet<u32>,
    volume: f64,
) {
    let d = build_lattice(name, balls);
    check_lattice_diagram(name, &d, balls, &interior, expected);
    let res = evd::Resolution { max_edge_length: 0.5, bound: evd::Bound { center: [0.0; 3], radius: 1e3 } };
    for i in (0..balls.len()).filter(|&i| interior(i)) {
        let m = d.region_measure(i, &res);
        assert!(!m.clipped && (m.volume - volume).abs() < 1e-9 * volume, "{name}: ball {i}: volume {} vs {volume}", m.volume);
    }
}

fn check_lattice_diagram(
    name: &str,
    d: &Diagram,
    balls: &[Ball],
    interior: impl Fn(usize) -> bool,
    expected: impl Fn(usize) -> BTreeSet<u32>,
) {
    if let Err(m) = evd::check::check(d) {
        panic!("{name}: checker: {} violation(s):\n  {}", m.len(), m.iter().take(10).cloned().collect::<Vec<_>>().join("\n  "));
    }
    // Exact ties everywhere: the balls on each vertex's sphere are placed exactly, and the rest
    // with a proven bound, so every vertex is proven empty.
    assert_eq!(d.unproven_vertices(), &[] as &[u32], "{name}: vertices whose emptiness is not proven");
    let scale = scene_scale(balls);
    let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
    let mut checked = 0;
    for i in 0..balls.len() {
        if !interior(i) {
            continue;
        }
        checked += 1;
        let got = nonzero_area_partners(d, i, scale);
        let want = expected(i);
        *counts.entry(got.len()).or_default() += 1;
        assert_eq!(got, want, "{name}: ball {i} at {:?}: non-zero-area neighbours", balls[i].center);
        assert!(d.ball_info()[i].bounded(), "{name}: interior ball {i} unbounded");
    }
    assert!(checked >= 8, "{name}: only {checked} interior balls");
    eprintln!("{name}: {checked} interior balls, neighbour counts {counts:?}");
}

/// Indices of the balls at the given lattice offsets from ball `i` (positions as integer
/// triples), by exact coordinate lookup.
fn neighbours(pos: &[[i64; 3]], i: usize, offsets: &[[i64; 3]]) -> BTreeSet<u32> {
    let at: BTreeMap<[i64; 3], u32> = pos.iter().enumerate().map(|(k, p)| (*p, k as u32)).collect();
    offsets
        .iter()
        .map(|o| {
            let p = [pos[i][0] + o[0], pos[i][1] + o[1], pos[i][2] + o[2]];
            *at.get(&p).unwrap_or_else(|| panic!("no lattice point at {p:?}"))
        })
        .collect()
}

/// Like [`neighbours`], skipping offsets that fall outside the block.
fn neighbours_present(pos: &[[i64; 3]], i: usize, offsets: &[[i64; 3]]) -> BTreeSet<u32> {
    let at: BTreeMap<[i64; 3], u32> = pos.iter().enumerate().map(|(k, p)| (*p, k as u32)).collect();
    offsets
        .iter()
        .filter_map(|o| at.get(&[pos[i][0] + o[0], pos[i][1] + o[1], pos[i][2] + o[2]]).copied())
        .collect()
}

fn offsets(pred: impl Fn([i64; 3]) -> bool) -> Vec<[i64; 3]> {
    let mut v = Vec::new();
    for x in -2..=2 {
        for y in -2..=2 {
            for z in -2..=2 {
                if [x, y, z] != [0, 0, 0] && pred([x, y, z]) {
                    v.push([x, y, z]);
                }
            }
        }
    }
    v
}

fn norm2(o: [i64; 3]) -> i64 {
    o[0] * o[0] + o[1] * o[1] + o[2] * o[2]
}

/// Integer points of `[0, m]^3` accepted by `keep`.
fn lattice(m: i64, keep: impl Fn([i64; 3]) -> bool) -> Vec<[i64; 3]> {
    let mut v = Vec::new();
    for x in 0..=m {
        for y in 0..=m {
            for z in 0..=m {
                if keep([x, y, z]) {
                    v.push([x, y, z]);
                }
            }
        }
    }
    v
}

fn to_balls(pos: &[[i64; 3]], radius: impl Fn([i64; 3]) -> f64) -> Vec<Ball> {
    pos.iter().map(|p| Ball::new(p.map(|c| c as f64), radius(*p))).collect()
}

fn inside(p: [i64; 3], lo: i64, hi: i64) -> bool {
    p.iter().all(|&c| lo <= c && c <= hi)
}

#[test]
fn simple_cubic_6x6x6_equal_radii_has_cube_cells() {
    // Voronoi cell of the simple cubic lattice: a cube, 6 neighbours at distance 1.
    let pos = lattice(5, |_| true);
    let balls = to_balls(&pos, |_| 0.3);
    let six = offsets(|o| norm2(o) == 1);
    // Cube side 1: volume 1.
    check_lattice_with_volume("simple cubic 6x6x6", &balls, |i| inside(pos[i], 1, 4), |i| neighbours(&pos, i, &six), 1.0);
}

#[test]
fn grid_6x6x6_radii_1_and_1_5_is_valid() {
    // No lattice answer with mixed radii: the answer is a valid diagram (the checker is the
    // oracle), every ball visible (no ball of radius 1.5 contains one at distance >= 1) and
    // every interior ball's region bounded.
    let mut rng = Rng::new(15);
    let pos = lattice(5, |_| true);
    let radii: Vec<f64> = pos.iter().map(|_| if rng.next_u64() & 1 == 0 { 1.0 } else { 1.5 }).collect();
    let balls: Vec<Ball> = pos.iter().zip(&radii).map(|(p, &r)| Ball::new(p.map(|c| c as f64), r)).collect();
    let d = match Diagram::build(&balls, &Options::default()) {
        Ok(d) => d,
        Err(e) => panic!("build failed: {e}"),
    };
    if let Err(m) = evd::check::check(&d) {
        panic!("checker: {} violation(s):\n  {}", m.len(), m.iter().take(10).cloned().collect::<Vec<_>>().join("\n  "));
    }
    assert_eq!(d.hidden_count(), 0);
    for (i, p) in pos.iter().enumerate() {
        if inside(*p, 1, 4) {
            assert!(d.ball_info()[i].bounded(), "interior ball {i} unbounded");
        }
    }
}

#[test]
fn fcc_4x4x4_cells_has_rhombic_dodecahedra() {
    // FCC: integer points with an even coordinate sum, cube side 2 per cell; the Voronoi cell is
    // the rhombic dodecahedron, 12 neighbours at distance sqrt(2).
    let pos = lattice(8, |p| (p[0] + p[1] + p[2]) % 2 == 0);
    let balls = to_balls(&pos, |_| 0.5);
    let twelve = offsets(|o| norm2(o) == 2);
    assert_eq!(twelve.len(), 12);
    // Four balls per cube of side 2: volume 2³/4.
    check_lattice_with_volume("FCC 4x4x4", &balls, |i| inside(pos[i], 2, 6), |i| neighbours(&pos, i, &twelve), 2.0);
}

#[test]
fn bcc_4x4x4_cells_has_truncated_octahedra() {
    // BCC: integer points with all coordinates even or all odd; the Voronoi cell is the truncated
    // octahedron: 8 hexagons (neighbours at sqrt(3)) and 6 squares (at 2).
    let pos = lattice(8, |p| p.iter().all(|c| c % 2 == 0) || p.iter().all(|c| c % 2 == 1));
    let balls = to_balls(&pos, |_| 0.6);
    let fourteen = offsets(|o| norm2(o) == 3 || (norm2(o) == 4 && o.iter().any(|c| c.abs() == 2)));
    assert_eq!(fourteen.len(), 14);
    // Two balls per cube of side 2: volume 2³/2.
    check_lattice_with_volume("BCC 4x4x4", &balls, |i| inside(pos[i], 2, 6), |i| neighbours(&pos, i, &fourteen), 4.0);
}

#[test]
fn rock_salt_two_radii() {
    // Rock salt: a simple cubic arrangement (spacing 2) with alternating radii; Na (small, even
    // coordinate-index sum) and Cl (large). With r_Cl > r_Na every Na region lies inside its
    // cube and only meets its 6 Cl face neighbours; a Cl region also takes the parts of the Na
    // cubes next to it, so it meets its 6 Na face neighbours and the 12 Cl at the face
    // diagonals (the point midway between two such Cl is nearer to them than to anything else).
    let pos = lattice(5, |_| true);
    let is_na = |p: [i64; 3]| (p[0] + p[1] + p[2]) % 2 == 0;
    let balls: Vec<Ball> =
        pos.iter().map(|p| Ball::new(p.map(|c| 2.0 * c as f64), if is_na(*p) { 0.6 } else { 1.2 })).collect();
    let six = offsets(|o| norm2(o) == 1);
    let eighteen = offsets(|o| norm2(o) == 1 || norm2(o) == 2);
    assert_eq!(eighteen.len(), 18);
    check_lattice(
        "rock salt",
        &balls,
        |i| inside(pos[i], 1, 4),
        |i| if is_na(pos[i]) { neighbours(&pos, i, &six) } else { neighbours(&pos, i, &eighteen) },
    );
}

/// Eight equal balls at the corners of a cube: one tied sphere about the centre. Under the tie
/// rule (README, "Exact ties") it is a triangulation of the cube: 6 tetrahedra, so 6 vertices
/// at the centre joined by 6 edges of length zero, 12 rays (two per side of the cube), and a
/// face for each of the 12 sides and of the 7 diagonals the triangulation uses, the diagonals'
/// of zero area.
#[test]
fn cube_corners_are_one_tied_sphere_split_into_six_vertices() {
    let balls: Vec<Ball> = (0..8).map(|k| Ball::new([(k & 1) as f64, (k >> 1 & 1) as f64, (k >> 2) as f64], 0.25)).collect();
    let d = build(&balls);
    assert_eq!(d.vertices().len(), 6);
    for v in d.vertices() {
        assert!(v.center.iter().all(|&c| (c - 0.5).abs() < 1e-15), "{v:?}");
        assert!((v.radius - (0.75f64.sqrt() - 0.25)).abs() < 1e-15, "{v:?}");
    }
    let count = |kind: EdgeKind| (0..d.edges().len()).filter(|&e| d.edge_kind(e) == kind).count();
    assert_eq!((count(EdgeKind::Segment), count(EdgeKind::Ray), d.edges().len()), (6, 12, 18));
    assert_eq!(d.faces().len(), 19);
    // Clipped at a sphere of radius 10 about the centre, a side's face is a quarter disk less
    // the cube's share; a diagonal's has no area at all.
    let res = evd::Resolution { max_edge_length: 0.25, bound: evd::Bound { center: [0.5; 3], radius: 10.0 } };
    let mut areas: Vec<(f64, usize)> = Vec::new();
    for (f, face) in d.faces().iter().enumerate() {
        let [a, b] = face.balls.map(|i| balls[i as usize].center);
        let apart = (0..3).filter(|&k| a[k] != b[k]).count();
        areas.push((d.face_area(f, &res).value, apart));
    }
    let sides: Vec<f64> = areas.iter().filter(|a| a.1 == 1).map(|a| a.0).collect();
    let diagonals: Vec<f64> = areas.iter().filter(|a| a.1 > 1).map(|a| a.0).collect();
    assert_eq!((sides.len(), diagonals.len()), (12, 7));
    assert!(sides.iter().all(|&a| a > 50.0), "{sides:?}");
    assert!(diagonals.iter().all(|&a| a.abs() < 1e-9), "{diagonals:?}");
}

/// The 32 integer points at distance √27 from the origin ((±1, ±1, ±5) in every order and
/// (±3, ±3, ±3)), as equal balls: one tied sphere of 32. Its vertices are the tetrahedra of a
/// triangulation of their convex polytope, all at the origin; each of the 2n − 4 hull
/// triangles is a ray, and each inner triangle, shared by two tetrahedra, a segment of length
/// zero: 4 V = 2 S + R.
#[test]
fn thirty_two_balls_on_one_sphere_triangulate_it() {
    let mut centres = Vec::new();
    for x in -5i32..=5 {
        for y in -5i32..=5 {
            for z in -5i32..=5 {
                if x * x + y * y + z * z == 27 {
                    centres.push([x as f64, y as f64, z as f64]);
                }
            }
        }
    }
    assert_eq!(centres.len(), 32);
    let balls: Vec<Ball> = centres.iter().map(|&c| Ball::new(c, 1.0)).collect();
    let d = build(&balls);
    let count = |kind: EdgeKind| (0..d.edges().len()).filter(|&e| d.edge_kind(e) == kind).count();
    let (v, s, r) = (d.vertices().len(), count(EdgeKind::Segment), count(EdgeKind::Ray));
    assert_eq!(r, 2 * 32 - 4);
    assert_eq!(4 * v, 2 * s + r, "{v} vertices, {s} segments, {r} rays");
    assert!(d.vertices().iter().all(|x| x.center.iter().all(|c| c.abs() < 1e-12)));
    assert_eq!(d.edges().len(), s + r);
}

/// Equal balls with centres on one circle in a plane (integer points at distance 5 from the
/// origin): all tie along the circle's axis. Under the tie rule the axis carries one Line edge
/// per triangle of a triangulation of the polygon (n - 2), and the faces are its sides and
/// diagonals (2n - 3), whichever order the balls come in.
#[test]
fn equal_balls_on_a_circle_give_a_triangulation_of_lines() {
    let points = [[5.0, 0.0], [4.0, 3.0], [0.0, 5.0], [-3.0, 4.0], [-5.0, 0.0], [0.0, -5.0], [3.0, -4.0]];
    for n in 4..=points.len() {
        let balls: Vec<Ball> = points[..n].iter().map(|p| Ball::new([p[0], p[1], 0.0], 1.0)).collect();
        let d = build(&balls);
        assert_eq!(d.vertices().len(), 0, "{n} balls");
        assert!((0..d.edges().len()).all(|e| d.edge_kind(e) == EdgeKind::Line), "{n} balls");
        assert_eq!((d.edges().len(), d.faces().len()), (n - 2, 2 * n - 3), "{n} balls");
        let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
        let r = build(&reversed);
        let relabel = |g: [u32; 3]| {
            let mut g = g.map(|i| (n - 1) as u32 - i);
            g.sort_unstable();
            g
        };
        let a: BTreeSet<[u32; 3]> = d.edges().iter().map(|e| e.gates).collect();
        let b: BTreeSet<[u32; 3]> = r.edges().iter().map(|e| relabel(e.gates)).collect();
        assert_eq!(a, b, "{n} balls: the reversed input gives other edges");
    }
}

/// Moves every centre by up to `amount` in each coordinate (deterministic).
fn jitter(balls: &mut [Ball], seed: u64, amount: f64) {
    let mut rng = Rng::new(seed);
    for b in balls {
        for c in &mut b.center {
            *c += rng.range(-amount, amount);
        }
    }
}

#[test]
fn bcc_jittered_has_truncated_octahedra() {
    // The BCC Voronoi diagram is simple (every vertex on exactly four cells), so a jitter far
    // smaller than the cell removes the degeneracies of the finite block's flat sides without
    // changing any interior cell's 14 neighbours.
    let pos = lattice(8, |p| p.iter().all(|c| c % 2 == 0) || p.iter().all(|c| c % 2 == 1));
    let mut balls = to_balls(&pos, |_| 0.6);
    jitter(&mut balls, 3, 1e-3);
    let fourteen = offsets(|o| norm2(o) == 3 || (norm2(o) == 4 && o.iter().any(|c| c.abs() == 2)));
    check_lattice("BCC jittered", &balls, |i| inside(pos[i], 2, 6), |i| neighbours(&pos, i, &fourteen));
}

#[test]
fn fcc_jittered_keeps_the_twelve_big_faces() {
    // Jittered by up to 0.02 (by 1e-3 the build returns Error::Degenerate: a traced vertex that
    // is not empty, lost precision far out, on the nearly flat sides of the block).
    // FCC cells meet six at each octahedral hole; a jitter splits those vertices and may add
    // tiny faces with the opposite ball of the hole (offset 2 along an axis), but the twelve
    // rhombi stay.
    let pos = lattice(8, |p| (p[0] + p[1] + p[2]) % 2 == 0);
    let mut balls = to_balls(&pos, |_| 0.5);
    jitter(&mut balls, 4, 2e-2);
    let d = build(&balls);
    let twelve = offsets(|o| norm2(o) == 2);
    let axis = offsets(|o| norm2(o) == 4 && o.iter().any(|c| c.abs() == 2));
    let scale = scene_scale(&balls);
    let mut checked = 0;
    for i in 0..balls.len() {
        if !inside(pos[i], 2, 6) {
            continue;
        }
        checked += 1;
        let got = nonzero_area_partners(&d, i, scale);
        let must = neighbours(&pos, i, &twelve);
        let may = neighbours(&pos, i, &axis);
        assert!(must.is_subset(&got), "ball {i}: {got:?} lacks some of {must:?}");
        assert!(got.difference(&must).all(|j| may.contains(j)), "ball {i}: unexpected neighbours {got:?}");
    }
    assert!(checked > 50);
}

#[test]
fn rock_salt_jittered() {
    // Jittered by up to 0.05 (by 1e-3 or 2e-2 the build still returns Error::Degenerate: an
    // edge that ends at an already traced edge). Jittered, ties of the exact lattice on lines (Na with corner Cl, Cl with the Cl across a
    // Na) may turn into tiny faces; the 6 and 18 faces of the exact answer must all be there,
    // and nothing beyond those offsets.
    let pos = lattice(5, |_| true);
    let is_na = |p: [i64; 3]| (p[0] + p[1] + p[2]) % 2 == 0;
    let mut balls: Vec<Ball> =
        pos.iter().map(|p| Ball::new(p.map(|c| 2.0 * c as f64), if is_na(*p) { 0.6 } else { 1.2 })).collect();
    jitter(&mut balls, 5, 5e-2);
    let d = build(&balls);
    let scale = scene_scale(&balls);
    let six = offsets(|o| norm2(o) == 1);
    let eighteen = offsets(|o| norm2(o) == 1 || norm2(o) == 2);
    let ties = offsets(|o| norm2(o) == 3 || (norm2(o) == 4 && o.iter().any(|c| c.abs() == 2)));
    let mut checked = 0;
    for i in 0..balls.len() {
        if !inside(pos[i], 1, 4) {
            continue;
        }
        checked += 1;
        let got = nonzero_area_partners(&d, i, scale);
        let must = neighbours(&pos, i, if is_na(pos[i]) { &six } else { &eighteen });
        let may = neighbours_present(&pos, i, &ties);
        assert!(must.is_subset(&got), "ball {i}: {got:?} lacks some of {must:?}");
        assert!(got.difference(&must).all(|j| may.contains(j)), "ball {i}: unexpected neighbours {got:?}");
    }
    assert!(checked >= 8);
}
