//! The exact emptiness predicate (`predicates::side_of_tangent_sphere`): it agrees with
//! floating point wherever floating point is clear, finds every vertex of built diagrams empty,
//! and decides exact ties that floating point cannot.

mod common;

use common::Rng;
use evd::predicates::side_of_tangent_sphere;
use evd::{tangent_spheres, Ball, Diagram, Options};
use std::cmp::Ordering;

fn random_balls(rng: &mut Rng, n: usize) -> Vec<Ball> {
    (0..n).map(|_| Ball::new([rng.range(0.0, 10.0), rng.range(0.0, 10.0), rng.range(0.0, 10.0)], rng.range(0.5, 1.8))).collect()
}

/// Distance from the sphere (centre, radius) to ball b minus nothing: |p - c| - r_b - t.
fn float_gap(center: [f64; 3], radius: f64, b: &Ball) -> f64 {
    let d: f64 = (0..3).map(|k| (center[k] - b.center[k]).powi(2)).sum::<f64>().sqrt();
    d - b.radius - radius
}

#[test]
fn agrees_with_floating_point_where_it_is_clear() {
    let mut rng = Rng::new(21);
    let (mut compared, mut spheres) = (0, 0);
    for _ in 0..300 {
        let b = random_balls(&mut rng, 5);
        let four = [&b[0], &b[1], &b[2], &b[3]];
        let float = tangent_spheres(four);
        for (label, s) in float.iter().enumerate() {
            spheres += 1;
            let gap = float_gap(s.center, s.radius, &b[4]);
            let exact = side_of_tangent_sphere(four, label as u32, &b[4]).expect("a sphere the solver found");
            if gap.abs() > 1e-9 * (1.0 + s.radius.abs()) {
                compared += 1;
                let expected = if gap < 0.0 { Ordering::Greater } else { Ordering::Less };
                assert_eq!(exact, expected, "label {label} of {:?}, gap {gap}", &b[..4]);
            }
        }
        // No more labelled spheres than the solver found.
        assert!(side_of_tangent_sphere(four, float.len() as u32, &b[4]).is_none());
    }
    assert!(compared > 200 && spheres >= compared, "{compared} of {spheres}");
}

#[test]
fn every_vertex_of_built_diagrams_is_exactly_empty() {
    let mut rng = Rng::new(8);
    let mut judged = 0;
    for _ in 0..4 {
        let balls = random_balls(&mut rng, 40);
        let d = Diagram::build(&balls, &Options::default()).unwrap();
        let hidden: Vec<bool> = d.ball_info().iter().map(|b| b.hidden()).collect();
        for (k, v) in d.vertices().iter().enumerate() {
            let four = v.balls.map(|i| &balls[i as usize]);
            for (j, b) in balls.iter().enumerate() {
                if hidden[j] || v.balls.contains(&(j as u32)) {
                    continue;
                }
                judged += 1;
                assert_eq!(side_of_tangent_sphere(four, d.vertex_sphere(k), b), Some(Ordering::Less), "vertex {v:?}, ball {j}");
            }
        }
    }
    assert!(judged > 10_000, "{judged}");
}

#[test]
fn five_balls_on_one_sphere_touch_exactly() {
    // Six balls of radius 0.5 centred at ±2 on the axes all touch the sphere of radius 1.5
    // about the origin.
    let on_axis = |k: usize, s: f64| {
        let mut c = [0.0; 3];
        c[k] = s;
        Ball::new(c, 0.5)
    };
    let b = [on_axis(0, 2.0), on_axis(0, -2.0), on_axis(1, 2.0), on_axis(1, -2.0), on_axis(2, 2.0), on_axis(2, -2.0)];
    let four = [&b[0], &b[1], &b[2], &b[4]];
    let label = tangent_spheres(four)
        .iter()
        .position(|s| s.center.iter().all(|c| c.abs() < 1e-9) && (s.radius - 1.5).abs() < 1e-9)
        .expect("the sphere about the origin") as u32;
    assert_eq!(side_of_tangent_sphere(four, label, &b[3]), Some(Ordering::Equal));
    assert_eq!(side_of_tangent_sphere(four, label, &b[5]), Some(Ordering::Equal));
    // One unit in the last place in, out, or larger.
    let nudged = |c: f64, r: f64| Ball::new([0.0, c, 0.0], r);
    let inward = f64::from_bits((-2.0f64).to_bits() - 1); // -2 + ulp/2: nearer the origin
    let outward = f64::from_bits((-2.0f64).to_bits() + 1);
    assert_eq!(side_of_tangent_sphere(four, label, &nudged(inward, 0.5)), Some(Ordering::Greater));
    assert_eq!(side_of_tangent_sphere(four, label, &nudged(outward, 0.5)), Some(Ordering::Less));
    let wider = f64::from_bits(0.5f64.to_bits() + 1);
    assert_eq!(side_of_tangent_sphere(four, label, &nudged(-2.0, wider)), Some(Ordering::Greater));
}

#[test]
fn a_ball_inside_a_negative_sphere_is_clear_of_it() {
    // Four balls of radius 2 on alternate corners of the cube [-1, 1]³ overlap deeply: their
    // tangent sphere about the origin has radius √3 - 2 < 0. A ball of radius 0.1 at the origin
    // is at distance -0.1 > √3 - 2 from it, on the past sheet of its cone: clear, not inside.
    let corners = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
    let b = corners.map(|c| Ball::new(c, 2.0));
    let four = [&b[0], &b[1], &b[2], &b[3]];
    let label = tangent_spheres(four)
        .iter()
        .position(|s| s.center.iter().all(|c| c.abs() < 1e-9) && (s.radius - (3f64.sqrt() - 2.0)).abs() < 1e-9)
        .expect("the sphere about the origin") as u32;
    assert_eq!(side_of_tangent_sphere(four, label, &Ball::new([0.0; 3], 0.1)), Some(Ordering::Less));
    // A ball reaching past the sphere's (negative) radius does reach in: distance -0.3 < -0.27.
    assert_eq!(side_of_tangent_sphere(four, label, &Ball::new([0.0; 3], 0.3)), Some(Ordering::Greater));
}
