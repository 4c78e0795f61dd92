use super::*;
use crate::exact_curvature::gap_curvature_at_double_root;
use crate::perturbation::perturbed_side_at_double_root;
use glam::DVec4;

/// Four balls with one double tangent sphere (those of `perturbation_tests.rs`'s
/// `the_side_at_a_double_root_weighs_the_touching_directions`), in each of the 48 images under
/// the symmetries of the coordinate axes.
fn double_root_sets() -> Vec<[Ball; 4]> {
    let sets: [[[f64; 4]; 4]; 2] = [
        [[3., 3., 2., 2.], [3., 4., 2., 1.5], [3., 5., 2., 2.], [5., 4., 2., 2.]],
        [[1.5, 2.5, -0.5, 0.5], [2.5, 1.5, 2.0, 0.0], [-0.5, 0.5, 1.0, 1.0], [3.5, 3.5, 0.5, 1.5]],
    ];
    let mut out = Vec::new();
    for rows in sets {
        for perm in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
            for signs in 0..8 {
                let s = |k: usize| if signs >> k & 1 == 1 { -1.0 } else { 1.0 };
                out.push(rows.map(|r| Ball::new([s(0) * r[perm[0]], s(1) * r[perm[1]], s(2) * r[perm[2]]], r[3])));
            }
        }
    }
    out
}

fn gates_without(balls: &[Ball; 4], other: usize) -> [&Ball; 3] {
    let gates: Vec<&Ball> = (0..4).filter(|&k| k != other).map(|k| &balls[k]).collect();
    [gates[0], gates[1], gates[2]]
}

/// The curvature and the side at the tied point agree with the predicates that decide them
/// on their own (`exact_curvature.rs`, `perturbation.rs`).
#[test]
fn coefficients_agree_with_the_curvature_and_the_perturbed_side() {
    let (mut up, mut down) = (0, 0);
    for balls in double_root_sets() {
        for other in 0..4 {
            let gates = gates_without(&balls, other);
            let tie = TrisectorTie::new(gates, &balls[other]).expect("a double root");
            let ball = tie.circle_ball(&balls[other]).expect("on the gates' circle");
            assert_eq!(Some(ball.curve()), gap_curvature_at_double_root(gates, &balls[other]), "{balls:?}, {other}");
            assert_eq!(Some(ball.clear_at_tie().reverse()), perturbed_side_at_double_root(gates, &balls[other]), "{balls:?}, {other}");
            if ball.curve() == Ordering::Greater { up += 1 } else { down += 1 }
        }
    }
    assert!(up > 20 && down > 20, "{up} curve up, {down} down");
}

/// The radii grown by ε w_k, weights falling off by 10⁻² in the priority order: concrete
/// numbers for the symbolic perturbation, small enough for its first terms to decide.
fn perturbed(balls: &[Ball; 4], epsilon: f64) -> [Ball; 4] {
    let mut order: Vec<usize> = (0..4).collect();
    order.sort_by(|&a, &b| priority(&balls[a], &balls[b]));
    let mut out = *balls;
    for (rank, &k) in order.iter().enumerate() {
        out[k].radius += epsilon * 1e-2f64.powi(rank as i32);
    }
    out
}

fn events(balls: &[Ball; 4]) -> [DVec4; 4] {
    balls.map(|b| crate::minkowski::event(&b))
}

/// With concrete small weights, the double sphere parts into two exactly when `parts` says,
/// and the solver's sphere of label 1 is on the side `label_on_side` gives it.
#[test]
fn parted_spheres_lie_where_the_labels_say() {
    let (mut parted, mut none) = (0, 0);
    for balls in double_root_sets() {
        let mut sorted = balls;
        sorted.sort_by(priority);
        for other in 0..4 {
            let gates = gates_without(&sorted, other);
            let tie = TrisectorTie::new(gates, &sorted[other]).unwrap();
            let parts = tie.circle_ball(&sorted[other]).unwrap().parts();
            let grown = perturbed(&sorted, 1e-8);
            let solution = crate::tangent::solve(events(&grown), true).unwrap();
            if !parts {
                assert!(solution.roots.len() < 2 || (solution.roots[0] - solution.roots[1]).length() < 1e-7, "{sorted:?}");
                none += 1;
                continue;
            }
            assert_eq!(solution.roots.len(), 2, "{sorted:?}: {} roots", solution.roots.len());
            parted += 1;
            let quad = [&sorted[0], &sorted[1], &sorted[2], &sorted[3]];
            let plus = tie.label_on_side(Ordering::Greater, quad).unwrap();
            let t = DVec4::from_array(std::array::from_fn(|k| tie.tangent[k].approx()));
            let y0 = DVec4::from_array(std::array::from_fn(|k| tie.y[k].ratio(&tie.s)));
            let along = (solution.roots[plus as usize] - y0).dot(t);
            let back = (solution.roots[1 - plus as usize] - y0).dot(t);
            assert!(along > 0.0 && back < 0.0, "{sorted:?}: {along} {back}");
            assert_eq!(tie.side_of_label(plus, quad), Some(Ordering::Greater));
        }
    }
    assert!(parted > 20 && none > 20, "{parted} parted, {none} not");
}

/// Five balls tied on the sphere at (0.5, 4, 3), radius −0.5, all their touching directions on
/// one great circle (the sixth set of `tests/double_root.rs`'s
/// `double_sphere_the_perturbation_parts_gives_its_vertices`, balls 0, 3, 4, 5 and 6): every
/// four have a double sphere there. Whichever three of four are taken as gates, the four part
/// or not alike, and the fifth ball is on the same side of their parted spheres; and the
/// quadruples whose parted spheres it is clear of are those the perturbed brute force finds
/// twice, 0 3 4 6 and 0 4 5 6.
#[test]
fn the_choice_of_gates_changes_no_answer() {
    let b = |x: f64, y: f64, z: f64, r: f64| Ball::new([x, y, z], r);
    let tied = [(0, b(0., 4., 3., 1.)), (3, b(0., 5., 4., 2.)), (4, b(1., 3., 2., 2.)), (5, b(1., 4., 3., 1.)), (6, b(1., 5., 4., 2.))];
    let mut vertices = Vec::new();
    for fifth in 0..5 {
        let quad: Vec<usize> = (0..5).filter(|&k| k != fifth).collect();
        // 0, 3, 5 and 6 are two pairs of equal balls at the corners of a parallelogram: their
        // events are dependent, and they have no sphere of their own.
        let four = [&tied[quad[0]].1, &tied[quad[1]].1, &tied[quad[2]].1, &tied[quad[3]].1];
        if crate::exact_sphere::events_are_dependent(four) == Some(true) {
            assert_eq!(tied[fifth].0, 4);
            continue;
        }
        let answers: Vec<(bool, Ordering)> = (0..4)
            .map(|o| {
                let gates: Vec<&Ball> = (0..4).filter(|&k| k != o).map(|k| &tied[quad[k]].1).collect();
                let tie = TrisectorTie::new([gates[0], gates[1], gates[2]], &tied[quad[o]].1).expect("a double sphere");
                let own = tie.circle_ball(&tied[quad[o]].1).expect("on the circle");
                let other = tie.circle_ball(&tied[fifth].1).expect("on the circle");
                (own.parts(), other.gap_where_touches(&own))
            })
            .collect();
        assert!(answers.iter().all(|a| *a == answers[0]), "without ball {}: {answers:?}", tied[fifth].0);
        if answers[0] == (true, Ordering::Greater) {
            vertices.push(quad.iter().map(|&k| tied[k].0).collect::<Vec<_>>());
        }
    }
    vertices.sort();
    assert_eq!(vertices, vec![vec![0, 3, 4, 6], vec![0, 4, 5, 6]]);
}
