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
