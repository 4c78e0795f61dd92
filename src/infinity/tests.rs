//! Tests of [`hull_triangles`] against a brute force over all triples (solved by a different
//! route), on random, nested, degenerate and large inputs; the helpers are shared with the
//! tests of [`super::cycle`].

use std::collections::HashMap;

use glam::DVec3;

use super::ball_set::BallSet;
use super::wrap::Wrap;
use super::{hull_triangles, HullTriangle};
use crate::splitmix::SplitMix;
use crate::Ball;

pub(super) fn c(b: &Ball) -> DVec3 {
    DVec3::from_array(b.center)
}

/// Indices of balls not contained in another (of two equal balls the first is kept).
pub(super) fn uncontained(balls: &[Ball]) -> Vec<u32> {
    (0..balls.len())
        .filter(|&j| {
            !(0..balls.len()).any(|i| {
                i != j && {
                    let d = (c(&balls[i]) - c(&balls[j])).length() + balls[j].radius;
                    d < balls[i].radius || (d == balls[i].radius && (i < j || balls[i].radius > balls[j].radius))
                }
            })
        })
        .map(|j| j as u32)
        .collect()
}

/// Every triple's tie directions with all other visible balls strictly behind, solving the
/// 2×2 Gram system in the plane of the centre differences (a different route from the crate's).
fn brute_force(balls: &[Ball], visible: &[u32]) -> Vec<HullTriangle> {
    let lo = visible.iter().fold(DVec3::splat(f64::INFINITY), |a, &i| a.min(c(&balls[i as usize])));
    let hi = visible.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &i| a.max(c(&balls[i as usize])));
    let rmax = visible.iter().fold(0.0f64, |a, &i| a.max(balls[i as usize].radius));
    let scale = (hi - lo).length() + rmax;
    let h = |k: u32, n: DVec3| c(&balls[k as usize]).dot(n) + balls[k as usize].radius;
    let mut ids = visible.to_vec();
    ids.sort_unstable();
    let mut out = Vec::new();
    for (p, &a) in ids.iter().enumerate() {
        for (q, &b) in ids.iter().enumerate().skip(p + 1) {
            for &cc in &ids[q + 1..] {
                let (ba, bb, bc) = (&balls[a as usize], &balls[b as usize], &balls[cc as usize]);
                let (u1, u2) = (c(bb) - c(ba), c(bc) - c(ba));
                let (d1, d2) = (ba.radius - bb.radius, ba.radius - bc.radius);
                let (g11, g12, g22) = (u1.dot(u1), u1.dot(u2), u2.dot(u2));
                let det = g11 * g22 - g12 * g12;
                if det <= 1e-12 * g11 * g22 {
                    continue;
                }
                let (al, be) = ((d1 * g22 - d2 * g12) / det, (d2 * g11 - d1 * g12) / det);
                let p0 = al * u1 + be * u2;
                let rest = 1.0 - p0.length_squared();
                if rest < 0.0 {
                    continue;
                }
                let m = u1.cross(u2).normalize();
                for sgn in [-1.0, 1.0] {
                    let n = p0 + sgn * rest.sqrt() * m;
                    let top = h(a, n);
                    if ids.iter().all(|&k| k == a || k == b || k == cc || h(k, n) < top - 1e-9 * scale) {
                        out.push(HullTriangle { balls: [a, b, cc], normal: n, tied: false });
                    }
                }
            }
        }
    }
    out.sort_by(|p, q| {
        p.balls.cmp(&q.balls).then_with(|| p.normal.x.total_cmp(&q.normal.x))
    });
    out
}

fn assert_matches(balls: &[Ball], visible: &[u32], label: &str) -> usize {
    let got = hull_triangles(balls, visible);
    let mut want = brute_force(balls, visible);
    // Same order as the crate (balls, then normal) for a pairwise comparison.
    want.sort_by(|p, q| {
        p.balls.cmp(&q.balls).then_with(|| {
            (p.normal.x, p.normal.y, p.normal.z).partial_cmp(&(q.normal.x, q.normal.y, q.normal.z)).unwrap()
        })
    });
    assert_eq!(
        got.iter().map(|t| t.balls).collect::<Vec<_>>(),
        want.iter().map(|t| t.balls).collect::<Vec<_>>(),
        "{label}: triples differ"
    );
    for (g, w) in got.iter().zip(&want) {
        assert!((g.normal - w.normal).length() < 1e-9, "{label}: {g:?} vs {w:?}");
        assert!((g.normal.length() - 1.0).abs() < 1e-12, "{label}: normal not unit");
    }
    got.len()
}

pub(super) fn random_set(rng: &mut SplitMix, n: usize, half: f64, equal: bool) -> Vec<Ball> {
    let r0 = rng.range(0.2, 2.0);
    (0..n)
        .map(|_| {
            let p = [rng.range(-half, half), rng.range(-half, half), rng.range(-half, half)];
            Ball::new(p, if equal { r0 } else { rng.range(0.2, 2.0) })
        })
        .collect()
}

#[test]
fn random_sets_match_brute_force() {
    let mut total = 0;
    for seed in 0..60u64 {
        let mut rng = SplitMix(seed * 7919 + 1);
        let n = 4 + (rng.next() % 22) as usize;
        let half = [2.0, 5.0, 20.0][(seed % 3) as usize];
        let balls = random_set(&mut rng, n, half, seed % 4 == 0);
        let mut visible = uncontained(&balls);
        if seed % 5 == 1 {
            visible.retain(|_| rng.unit() > 0.2); // ignored balls must not count
        }
        total += assert_matches(&balls, &visible, &format!("seed {seed}"));
    }
    assert!(total > 300, "too few triangles overall: {total}");
}

/// One big ball with small ones poking out in random directions: the big ball's region has
/// many holes and the spherical diagram falls apart into components that no arc joins.
#[test]
fn big_ball_with_islands_matches_brute_force() {
    for seed in 0..30u64 {
        let mut rng = SplitMix(seed + 1000);
        let mut balls = vec![Ball::new([0.1, -0.2, 0.05], 4.0)];
        for _ in 0..(3 + seed as usize % 20) {
            let d = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
            let r = rng.range(0.2, 1.0);
            let p = d * (4.0 - r + rng.range(0.05, 0.6));
            balls.push(Ball::new(p.to_array(), r));
        }
        let visible = uncontained(&balls);
        assert_matches(&balls, &visible, &format!("islands seed {seed}"));
    }
}

#[test]
fn two_opposite_clusters_are_both_found() {
    let mut balls = vec![Ball::new([0.0, 0.0, 0.0], 5.0)];
    for side in [1.0, -1.0] {
        for (y, z, r) in [(0.3, 0.1, 0.5), (-0.2, 0.35, 0.6), (-0.1, -0.4, 0.55)] {
            balls.push(Ball::new([side * 4.9, y, z], r));
        }
    }
    let visible: Vec<u32> = (0..balls.len() as u32).collect();
    let got = hull_triangles(&balls, &visible);
    assert!(got.iter().any(|t| t.normal.x > 0.5) && got.iter().any(|t| t.normal.x < -0.5), "{got:?}");
    assert_matches(&balls, &visible, "two clusters");
}

fn tetrahedron() -> Vec<Ball> {
    [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]]
        .iter()
        .map(|&p| Ball::new(p, 0.5))
        .collect()
}

#[test]
fn tetrahedron_has_four_face_normals() {
    let balls = tetrahedron();
    let got = hull_triangles(&balls, &[0, 1, 2, 3]);
    assert_eq!(got.len(), 4);
    for t in &got {
        let missing = (0..4).find(|k| !t.balls.contains(k)).unwrap();
        let want = -c(&balls[missing as usize]).normalize();
        assert!((t.normal - want).length() < 1e-12, "{t:?}");
    }
    assert_matches(&balls, &[0, 1, 2, 3], "tetrahedron");
}

#[test]
fn hidden_and_ignored_balls_do_not_count() {
    let mut balls = tetrahedron();
    balls.push(Ball::new([1.1, 0.9, 1.0], 0.2)); // inside ball 0
    balls.push(Ball::new([30.0, 0.0, 0.0], 3.0)); // would dominate +x, but is not visible
    let got = hull_triangles(&balls, &[0, 1, 2, 3]);
    let plain = hull_triangles(&tetrahedron(), &[3, 2, 1, 0, 1]);
    assert_eq!(got, plain);
    assert_eq!(got.len(), 4);
}

#[test]
fn perturbed_cube_has_twelve() {
    let balls: Vec<Ball> = (0..8)
        .map(|k| {
            let p = [(k & 1) as f64 * 2.0 - 1.0, (k >> 1 & 1) as f64 * 2.0 - 1.0, (k >> 2) as f64 * 2.0 - 1.0];
            Ball::new(p, 0.5 + 0.013 * k as f64 + 0.002 * (k * k) as f64)
        })
        .collect();
    let visible: Vec<u32> = (0..8).collect();
    assert_eq!(assert_matches(&balls, &visible, "cube"), 12);
}

#[test]
fn too_few_or_collinear_gives_nothing() {
    let two = [Ball::new([0.0, 0.0, 0.0], 1.0), Ball::new([3.0, 1.0, 0.0], 0.5)];
    assert!(hull_triangles(&two, &[0, 1]).is_empty());
    assert!(hull_triangles(&two, &[]).is_empty());
    let line: Vec<Ball> = (0..5).map(|k| Ball::new([k as f64 * 2.0, 0.0, 0.0], 0.5 + 0.1 * k as f64)).collect();
    let visible: Vec<u32> = (0..5).collect();
    assert!(hull_triangles(&line, &visible).is_empty());
    assert!(brute_force(&line, &visible).is_empty());
}

/// Many balls: every triangle is a genuine tie with all balls behind, and every arc leaving a
/// triangle ends at another one (the found set is closed under the wrap).
#[test]
fn many_balls_are_consistent() {
    let mut rng = SplitMix(42);
    let balls = random_set(&mut rng, 20_000, 30.0, false);
    let visible: Vec<u32> = (0..balls.len() as u32).collect();
    let got = hull_triangles(&balls, &visible);
    assert!(got.len() >= 4);
    let h = |k: usize, n: DVec3| c(&balls[k]).dot(n) + balls[k].radius;
    for t in &got {
        let top = h(t.balls[0] as usize, t.normal);
        for &k in &t.balls {
            assert!((h(k as usize, t.normal) - top).abs() < 1e-9);
        }
        assert!((0..balls.len()).all(|k| h(k, t.normal) <= top + 1e-9));
    }
    // Each arc (pair) of a connected, closed diagram is shared by exactly two vertex ends.
    let mut arcs: HashMap<[u32; 2], usize> = HashMap::new();
    for t in &got {
        let [a, b, c] = t.balls;
        for p in [[a, b], [a, c], [b, c]] {
            *arcs.entry(p).or_default() += 1;
        }
    }
    assert!(arcs.values().all(|&v| v % 2 == 0), "an arc has a loose end");
}

/// Islands inside islands: a medium ball poking out of a big one (a circle arc without
/// vertices around it, or a few vertices), small balls poking out of the medium one, and
/// another cluster elsewhere on the big ball.
#[test]
fn nested_islands_match_brute_force() {
    for seed in 0..40u64 {
        let mut rng = SplitMix(seed + 9000);
        let mut balls = vec![Ball::new([0.0, 0.0, 0.0], 5.0)];
        let axis = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
        let mid = axis * 3.5;
        balls.push(Ball::new(mid.to_array(), 2.0));
        for _ in 0..(seed as usize % 6) {
            let d = (axis + 0.5 * DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))).normalize();
            let r = rng.range(0.1, 0.4);
            balls.push(Ball::new((mid + d * (2.0 - r + rng.range(0.02, 0.2))).to_array(), r));
        }
        for _ in 0..(seed as usize % 4) {
            let d = (-axis + 0.4 * DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))).normalize();
            let r = rng.range(0.2, 0.8);
            balls.push(Ball::new((d * (5.0 - r + rng.range(0.05, 0.3))).to_array(), r));
        }
        let visible = uncontained(&balls);
        assert_matches(&balls, &visible, &format!("nested seed {seed}"));
    }
}

/// Sets of a few blocks, so that the block pruning of the scans is exercised against the
/// brute force too.
#[test]
fn mid_size_sets_match_brute_force() {
    for seed in 0..8u64 {
        let mut rng = SplitMix(seed + 4242);
        let n = 90 + 10 * seed as usize;
        let balls = random_set(&mut rng, n, [6.0, 15.0][seed as usize % 2], seed % 3 == 0);
        let visible = uncontained(&balls);
        assert_matches(&balls, &visible, &format!("mid seed {seed}"));
    }
}

/// Degenerate inputs (four or more balls on one supporting plane: a cube, a grid with equal
/// radii) end, and whatever they yield is a genuine tie with every ball behind.
#[test]
fn degenerate_inputs_stay_valid() {
    let cube: Vec<Ball> = (0..8)
        .map(|k| Ball::new([(k & 1) as f64, (k >> 1 & 1) as f64, (k >> 2) as f64], 0.25))
        .collect();
    let grid: Vec<Ball> = (0..125)
        .map(|k| Ball::new([(k % 5) as f64, (k / 5 % 5) as f64, (k / 25) as f64], 0.3))
        .collect();
    for (label, balls) in [("cube", cube), ("grid", grid)] {
        let visible: Vec<u32> = (0..balls.len() as u32).collect();
        let got = hull_triangles(&balls, &visible);
        let h = |k: u32, n: DVec3| c(&balls[k as usize]).dot(n) + balls[k as usize].radius;
        assert!(!got.is_empty(), "{label}");
        for t in &got {
            let top = h(t.balls[0], t.normal);
            assert!(t.balls.iter().all(|&k| (h(k, t.normal) - top).abs() < 1e-8), "{label}: {t:?}");
            assert!(visible.iter().all(|&k| h(k, t.normal) <= top + 1e-8), "{label}: {t:?}");
        }
        eprintln!("{label}: {} triangles", got.len());
    }
}

#[test]
#[ignore]
fn timing() {
    for n in [20_000usize, 200_000, 1_000_000] {
        // Protein density as in the benchmark: one ball per 18 Å³, radii in [1.2, 1.9].
        let mut rng = SplitMix(n as u64);
        let side = (18.0 * n as f64).cbrt();
        let balls: Vec<Ball> = (0..n)
            .map(|_| Ball::new([rng.range(0.0, side), rng.range(0.0, side), rng.range(0.0, side)], rng.range(1.2, 1.9)))
            .collect();
        let visible: Vec<u32> = (0..n as u32).collect();
        let t0 = std::time::Instant::now();
        let set = BallSet::new(&balls, &visible);
        let t1 = t0.elapsed();
        let mut wrap = Wrap::new(&set);
        wrap.run();
        eprintln!("n={n}: {} triangles, {} steps, set {t1:?}, total {:?}", wrap.tris.len(), wrap.steps, t0.elapsed());
    }
}
