//! The end-vertex search on five balls tangent to one sphere, one of them grown or shrunk by a
//! unit in the last place: the touches tie to within rounding, and the search must still pick
//! the ball that exactly reaches into the others' sphere first.

use super::*;
use crate::ball::Ball;
use crate::minkowski::event;

/// Five balls with integer centres at distance 1 + r from the origin: all tangent to the unit
/// sphere about it. The first three are the gates of an edge ending there: the plane through
/// their touching points, x - y + z = 1, has the other two on one side.
fn cospherical() -> [Ball; 5] {
    [
        Ball::new([0.0, 0.0, 2.0], 1.0),
        Ball::new([0.0, -3.0, 0.0], 2.0),
        Ball::new([2.0, 0.0, 0.0], 1.0),
        Ball::new([3.0, 4.0, 0.0], 4.0),
        Ball::new([0.0, 3.0, -4.0], 4.0),
    ]
}

fn scene_of(balls: &[Ball]) -> Scene {
    Scene::of_balls(balls, 0.0, 20.0)
}

/// An empty sphere on the edge of the gates, near the tied one about the origin: the start of
/// the search. Seen from the tied sphere, the points with large |m| are near it, on either side.
fn start_on_edge(balls: &[Ball]) -> DVec4 {
    let gates = [0, 1, 2].map(|i| event(&balls[i]));
    let others = [3, 4].map(|i| event(&balls[i]));
    let clear = |y: DVec4| others.iter().all(|e| (y.truncate() - e.truncate()).length() + e.w > y.w + 1e-6);
    let frame = EdgeFrame::new(gates, DVec4::new(0.0, 0.0, 0.0, 1.0)).expect("a frame at the tied sphere");
    [20.0, -20.0, 5.0, -5.0].map(|m| frame.point(m)).into_iter().find(|&y| clear(y)).expect("an empty side of the edge")
}

/// The first ball the search finds at the tied sphere about the origin, walking from `start`
/// either way along the edge, with the float order of the two tied touches there.
fn tied_hit(balls: &[Ball], start: DVec4) -> Option<(u32, Ordering)> {
    let scene = scene_of(balls);
    let mut frame = EdgeFrame::new([0, 1, 2].map(|i| scene.events[i]), start)?;
    for _ in 0..2 {
        if let Some(hit) = first_touch(&scene, &frame, start.truncate(), &[0, 1, 2], None, PassOver::none()) {
            if hit.touch.point.truncate().length() < 1e-6 {
                let m = |b: usize| {
                    let mut out = Vec::new();
                    frame.touches(scene.events[b], false, f64::NEG_INFINITY, &mut out);
                    out.iter().map(|t| t.m).find(|_| true).unwrap()
                };
                return Some((hit.ball, predicates::first_along_edge(m(3), 3, m(4), 4)));
            }
        }
        frame.reverse();
    }
    None
}

#[test]
fn a_ball_one_ulp_inside_the_tied_sphere_is_found_first() {
    let exact = cospherical();
    let start = start_on_edge(&exact);
    let (tie, _) = tied_hit(&exact, start).expect("the search reaches the tied sphere");
    // An exact tie goes as the perturbation of the radii says: ball 4 first exactly when it
    // reaches into the sphere of the gates and ball 3 about the origin.
    let gates_and_3 = [&exact[0], &exact[1], &exact[2], &exact[3]];
    let spheres = crate::tangent::tangent_spheres(gates_and_3);
    let label = spheres.iter().position(|s| DVec3::from_array(s.center).length() < 1e-9).expect("the tied sphere") as u32;
    let four_first = predicates::perturbed_side_of_tangent_sphere(gates_and_3, label, &exact[4]) == Some(Ordering::Greater);
    assert_eq!(tie, if four_first { 4 } else { 3 }, "an exact tie goes as the perturbation says");
    let mut float_wrong = 0;
    for (grown, ulps) in [(3usize, 1i64), (4, 1), (3, -1), (4, -1), (3, 2), (4, 2)] {
        let mut balls = cospherical();
        balls[grown].radius = f64::from_bits((balls[grown].radius.to_bits() as i64 + ulps) as u64);
        // Grown, the ball reaches into the sphere of the gates and the other; shrunk, the other
        // ball reaches into its sphere.
        let first = if ulps > 0 { grown as u32 } else { 7 - grown as u32 };
        let (found, float_order) = tied_hit(&balls, start).expect("the search reaches the tied sphere");
        assert_eq!(found, first, "ball {grown} changed by {ulps} ulp");
        let float_first = if float_order == Ordering::Less { 3 } else { 4 };
        float_wrong += usize::from(float_first != first);
    }
    // The case is only a test of the exact path if rounding misleads the parameters somewhere.
    assert!(float_wrong > 0, "the touch parameters alone ordered every case rightly");
}
