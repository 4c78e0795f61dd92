//! The exact tie-breaking against the perturbation itself, carried out in floating point: balls
//! with integer centres tangent to the unit sphere about the origin, their radii grown one at a time,
//! solved and measured again: the signs of the first-order coefficients, taken in the priority
//! order, are what the predicates must give.

use super::*;
use crate::splitmix::SplitMix;
use crate::tangent::tangent_spheres;

/// Integer points whose distance from the origin is an integer: (1, 2, 2) has 3, (2, 3, 6) 7,
/// (1, 4, 8) and (4, 4, 7) 9, (2, 6, 9) and (6, 6, 7) 11, each with every sign and order.
fn pool() -> Vec<Ball> {
    let mut out = Vec::new();
    for base in [[1, 2, 2], [2, 3, 6], [1, 4, 8], [4, 4, 7], [2, 6, 9], [6, 6, 7]] {
        let norm = ((base[0] * base[0] + base[1] * base[1] + base[2] * base[2]) as f64).sqrt();
        for perm in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
            for signs in 0..8 {
                let c: [f64; 3] = std::array::from_fn(|k| base[perm[k]] as f64 * if signs >> k & 1 == 1 { -1.0 } else { 1.0 });
                let ball = Ball::new(c, norm - 1.0);
                if !out.contains(&ball) {
                    out.push(ball);
                }
            }
        }
    }
    out
}

/// The first-order coefficients of `measure` in each ball's radius, by finite differences of
/// one radius at a time: ε is far above the rounding of a solve (about 1e-15, so the
/// coefficients keep about 1e-8) and far below the size where second order shows (ε², 1e-14).
const EPSILON: f64 = 1e-7;

fn coefficients(balls: &[Ball], measure: &impl Fn(&[Ball]) -> Option<f64>) -> Option<Vec<f64>> {
    let base = measure(balls)?;
    (0..balls.len())
        .map(|j| {
            let mut grown = balls.to_vec();
            grown[j].radius += EPSILON;
            Some((measure(&grown)? - base) / EPSILON)
        })
        .collect()
}

/// The sign the perturbation gives `measure`: that of the coefficient of the first ball in
/// priority order whose coefficient is not zero. `None` when a coefficient is too close to zero
/// to tell from rounding (between 1e-6 and 1e-4).
fn perturbed_sign(balls: &[Ball], measure: impl Fn(&[Ball]) -> Option<f64>) -> Option<Ordering> {
    let coefficients = coefficients(balls, &measure)?;
    let mut order: Vec<usize> = (0..balls.len()).collect();
    order.sort_by(|&a, &b| priority(&balls[a], &balls[b]));
    for j in order {
        let c = coefficients[j];
        if c.abs() > 1e-4 {
            return Some(c.total_cmp(&0.0));
        }
        if c.abs() > 1e-6 {
            return None;
        }
    }
    None
}

/// The tangent sphere of four balls nearest the origin, and its label.
fn sphere_near_origin(four: [&Ball; 4]) -> Option<(u32, [f64; 4])> {
    let spheres = tangent_spheres(four);
    let (label, s) = spheres.iter().enumerate().min_by(|a, b| {
        let d = |s: &crate::tangent::TangentSphere| s.center.iter().map(|x| x * x).sum::<f64>();
        d(a.1).total_cmp(&d(b.1))
    })?;
    let d = s.center.iter().map(|x| x * x).sum::<f64>().sqrt();
    (d < 1e-4).then_some((label as u32, [s.center[0], s.center[1], s.center[2], s.radius]))
}

fn gap(ball: &Ball, sphere: [f64; 4]) -> f64 {
    let d = (0..3).map(|k| (ball.center[k] - sphere[k]).powi(2)).sum::<f64>().sqrt();
    d - ball.radius - sphere[3]
}

/// The gap of the fifth ball to the sphere of the first four nearest the origin.
fn fifth_gap(balls: &[Ball]) -> Option<f64> {
    let (_, sphere) = sphere_near_origin([&balls[0], &balls[1], &balls[2], &balls[3]])?;
    Some(gap(&balls[4], sphere))
}

/// Five distinct balls of the pool, in priority order shuffled.
fn five(rng: &mut SplitMix, pool: &[Ball]) -> Vec<Ball> {
    let mut picked: Vec<Ball> = Vec::new();
    while picked.len() < 5 {
        let b = pool[(rng.next() % pool.len() as u64) as usize];
        if !picked.contains(&b) {
            picked.push(b);
        }
    }
    picked
}

#[test]
fn ties_are_broken_as_the_perturbed_balls_decide() {
    let pool = pool();
    let mut rng = SplitMix(23);
    let (mut decided, mut reaches) = (0, 0);
    for _ in 0..3000 {
        let five = five(&mut rng, &pool);
        let Some((label, _)) = sphere_near_origin([&five[0], &five[1], &five[2], &five[3]]) else { continue };
        let Some(side) = perturbed_side([&five[0], &five[1], &five[2], &five[3]], label, &five[4]) else { continue };
        let Some(float) = perturbed_sign(&five, fifth_gap) else { continue };
        decided += 1;
        reaches += usize::from(float == Ordering::Less);
        assert_eq!(side, float.reverse(), "{five:?}");
    }
    assert!(decided > 1000 && reaches > 100 && decided - reaches > 100, "{decided} decided, {reaches} reach in");
}

#[test]
fn a_tied_ball_lies_ahead_where_the_perturbed_edge_meets_it() {
    let pool = pool();
    let mut rng = SplitMix(29);
    let (mut decided, mut ahead) = (0, 0);
    for _ in 0..3000 {
        let five = five(&mut rng, &pool);
        let start = (rng.next() % 4) as usize;
        let Some((label, _)) = sphere_near_origin([&five[0], &five[1], &five[2], &five[3]]) else { continue };
        let four = [&five[0], &five[1], &five[2], &five[3]];
        // Only a fifth ball clear of the start vertex's sphere leaves it a vertex to start from.
        if perturbed_side(four, label, &five[4]) != Some(Ordering::Less) {
            continue;
        }
        let Some(way) = tied_ball_ahead(four, label, start, &five[4]) else { continue };
        // Ahead of the start vertex, leaving the start ball, that ball is clear of the sphere of
        // the gates and the fifth ball.
        let start_gap = |grown: &[Ball]| {
            let mut end: Vec<Ball> = grown[..4].to_vec();
            end[start] = grown[4];
            let (_, after) = sphere_near_origin([&end[0], &end[1], &end[2], &end[3]])?;
            Some(gap(&grown[start], after))
        };
        let Some(float) = perturbed_sign(&five, start_gap) else { continue };
        if way == Ordering::Equal {
            continue;
        }
        decided += 1;
        ahead += usize::from(float == Ordering::Greater);
        assert_eq!(way, float, "{five:?} start {start}");
    }
    assert!(decided > 500 && ahead > 100 && decided - ahead > 100, "{decided} decided, {ahead} ahead");
}

/// Four corners of a square face and a fifth ball: the face's corners are cocircular, so the
/// coefficient of a ball opposite the fifth one in that face can vanish and a later ball decide.
#[test]
fn cocircular_balls_pass_the_decision_down_the_order() {
    let corner = |x: f64, y: f64, z: f64| Ball::new([x, y, z], 1.0);
    let cube = [
        corner(-1.0, -1.0, -1.0),
        corner(1.0, -1.0, -1.0),
        corner(-1.0, 1.0, -1.0),
        corner(1.0, 1.0, -1.0),
        corner(-1.0, -1.0, 1.0),
        corner(1.0, -1.0, 1.0),
        corner(-1.0, 1.0, 1.0),
        corner(1.0, 1.0, 1.0),
    ];
    let mut checked = 0;
    for q in 0..(1u32 << 8) {
        if q.count_ones() != 4 {
            continue;
        }
        let four: Vec<usize> = (0..8).filter(|&k| q >> k & 1 == 1).collect();
        let quad = [&cube[four[0]], &cube[four[1]], &cube[four[2]], &cube[four[3]]];
        if crate::exact_sphere::events_are_dependent(quad) == Some(true) {
            continue;
        }
        for x in (0..8).filter(|&k| q >> k & 1 == 0) {
            let side = perturbed_side(quad, 0, &cube[x]).expect("a sphere about the centre");
            let mut all: Vec<Ball> = four.iter().map(|&k| cube[k]).collect();
            all.push(cube[x]);
            let float = perturbed_sign(&all, fifth_gap).expect("the perturbed balls decide");
            assert_eq!(side, float.reverse(), "{four:?} {x}");
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

/// The affine coordinates λ of a ball's touching direction among three gates' at a double
/// tangent sphere (p, ρ) of the four, solved in floating point: [u_x, 1] = Σ λ_k [u_k, 1], four
/// equations in three unknowns that hold exactly at a double root (least squares; the residual
/// is asserted small).
fn float_direction_coordinates(gates: [&Ball; 3], other: &Ball, sphere: [f64; 4]) -> [f64; 3] {
    let lifted = |b: &Ball| -> [f64; 4] {
        let d: [f64; 3] = std::array::from_fn(|k| b.center[k] - sphere[k]);
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        [d[0] / n, d[1] / n, d[2] / n, 1.0]
    };
    let (a, x) = (gates.map(lifted), lifted(other));
    let dot = |u: &[f64; 4], v: &[f64; 4]| (0..4).map(|k| u[k] * v[k]).sum::<f64>();
    let m = glam::DMat3::from_cols_array_2d(&std::array::from_fn(|i| std::array::from_fn(|j| dot(&a[i], &a[j]))));
    let l = m.inverse() * glam::DVec3::from_array(std::array::from_fn(|i| dot(&a[i], &x)));
    let residual = (0..4).map(|k| (x[k] - l.x * a[0][k] - l.y * a[1][k] - l.z * a[2][k]).abs()).fold(0.0, f64::max);
    assert!(residual < 1e-9, "not a double root: residual {residual}");
    l.to_array()
}

/// Four balls with one double tangent sphere, in every image under the 48 symmetries of the
/// coordinate axes: balls 0, 3 and 4 of the first set of `tied_double_root_the_perturbation_
/// keeps_clear_is_passed_over` (tests/double_root.rs), three balls on a line with a circle for
/// trisector, and ball 5, whose gap along it has a double zero at (3.75, 4, 2), radius −0.75;
/// and balls 0, 2, 3 and 5 of its `seven_balls`, at (1.75, 1.25, 0.875), radius 1.375. The
/// signs of the exact λ are those solved in floating point, and the perturbed side is the sign
/// of −w_x + Σ λ_k w_k in the priority order, with every choice of the ball that is not a gate.
#[test]
fn the_side_at_a_double_root_weighs_the_touching_directions() {
    let sets: [([[f64; 4]; 4], [f64; 4]); 2] = [
        ([[3., 3., 2., 2.], [3., 4., 2., 1.5], [3., 5., 2., 2.], [5., 4., 2., 2.]], [3.75, 4.0, 2.0, -0.75]),
        ([[1.5, 2.5, -0.5, 0.5], [2.5, 1.5, 2.0, 0.0], [-0.5, 0.5, 1.0, 1.0], [3.5, 3.5, 0.5, 1.5]], [1.75, 1.25, 0.875, 1.375]),
    ];
    let (mut decided, mut reaches) = (0, 0);
    for (rows, sphere) in sets {
        for perm in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
            for signs in 0..8 {
                let image = |c: [f64; 4]| -> [f64; 4] {
                    let s = |k: usize| if signs >> k & 1 == 1 { -1.0 } else { 1.0 };
                    [s(0) * c[perm[0]], s(1) * c[perm[1]], s(2) * c[perm[2]], c[3]]
                };
                let balls = rows.map(|r| {
                    let c = image(r);
                    Ball::new([c[0], c[1], c[2]], r[3])
                });
                let at = image(sphere);
                for other in 0..4 {
                    let gates: Vec<&Ball> = (0..4).filter(|&k| k != other).map(|k| &balls[k]).collect();
                    let gates = [gates[0], gates[1], gates[2]];
                    let exact = crate::exact_curvature::direction_signs_at_double_root(gates, &balls[other]).expect("a double root");
                    let float = float_direction_coordinates(gates, &balls[other], at);
                    for k in 0..3 {
                        let expected = if float[k].abs() < 1e-9 { Ordering::Equal } else { float[k].total_cmp(&0.0) };
                        assert_eq!(exact[k], expected, "{balls:?}, ball {other} not a gate: λ {float:?}");
                    }
                    let side = perturbed_side_at_double_root(gates, &balls[other]).expect("a double root");
                    let mut order: Vec<Option<usize>> = (0..3).map(Some).chain([None]).collect();
                    let ball_of = |k: Option<usize>| k.map_or(&balls[other], |k| gates[k]);
                    order.sort_by(|&a, &b| priority(ball_of(a), ball_of(b)));
                    let first = order.iter().find(|k| k.map_or(true, |k| float[k].abs() >= 1e-9)).copied().flatten();
                    let growth = first.map_or(-1.0, |k| float[k]);
                    assert_eq!(side, if growth > 0.0 { Ordering::Less } else { Ordering::Greater }, "{balls:?}, ball {other}");
                    decided += 1;
                    reaches += usize::from(side == Ordering::Greater);
                }
            }
        }
    }
    assert!(reaches > 20 && decided - reaches > 20, "{decided} decided, {reaches} reach in");
}
