//! Four balls with a common tangent plane: their quadratic is exactly linear, its second root
//! is at infinity, and rounding makes that root finite and far out.
//!
//! A first walk that ends far out at a sphere a ball reaches into. Balls 0, 1, 2 and 4 (a 0.5
//! grid) have a common tangent plane, x = −5.5: their quadratic is exactly linear. The walk from
//! ball 0 follows its face with ball 1 out along −x to 1.6·10¹⁵ Å, where the spheres tangent to
//! both tend to that plane and so to balls 2 and 4 at once, and rounding let ball 4 come first
//! (ball 2 is closer there); the edge of 0, 1 and 4 searched inward from
//! there ended at the sphere of 0, 1, 3 and 4, which ball 2 is 0.56 Å inside. The first walks
//! now give such a way in up; here the next one, from ball 1, enters the component. Reduced from a
//! Grid05 fuzz input of 32 balls by delta debugging.

mod common;

use common::{assert_no_ball_inside_a_vertex, build_and_compare, build_checked, vertex_quads};
use evd::Ball;

#[test]
fn first_walk_that_ends_at_a_sphere_a_ball_reaches_into_is_given_up() {
    let balls = [
        Ball::new([-3.5, -1.0, -3.0], 2.0),
        Ball::new([-4.0, -1.5, -3.0], 1.5),
        Ball::new([-4.0, -1.0, -1.5], 1.5),
        Ball::new([2.5, -3.0, 3.0], 0.5),
        Ball::new([-4.0, 1.5, 1.5], 1.5),
    ];
    let (d, ..) = build_and_compare(&balls);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 3], [0, 2, 3, 4]]);
}

/// Balls 1, 3, 4 and 6 (a 0.5 grid) have a common tangent plane, and one finite tangent
/// sphere, which balls 1, 3, 4, 6 and 7 all touch: a tie (centre (−61/12, 5/8, 17/4), radius
/// 43/24). The floating-point solver also gave the root at infinity, finite far out, and the
/// finite sphere came second: label 1, of which the exact predicates, numbering the linear
/// quadratic's one root 0, had no sphere. The tie went unseen at that vertex, and the edge of
/// 3, 4 and 6 leaving it ended at the sphere of 0, 3, 4 and 6, which ball 7 is 1.1 Å inside:
/// refused. Such a root is dropped now, where the solver is. The untied vertices are those of
/// the 60-digit brute force; at the tie it finds four empty quadruples, of which the
/// perturbation takes three (a triangulation of the five balls' touching directions).
/// Reduced from a Grid05 fuzz input of 60 balls by delta debugging.
#[test]
fn root_at_infinity_does_not_take_label_0_from_the_finite_one() {
    let balls = [
        Ball::new([-1.5, 3.5, 4.0], 2.0),
        Ball::new([-3.5, 1.0, 3.5], 0.0),
        Ball::new([-3.0, 1.5, -0.5], 1.5),
        Ball::new([-3.0, 0.0, 2.5], 1.0),
        Ball::new([-4.0, -3.0, 4.0], 2.0),
        Ball::new([0.5, 0.0, -0.5], 0.0),
        Ball::new([-2.5, -1.0, 2.0], 2.0),
        Ball::new([-4.0, 2.5, 3.5], 0.5),
    ];
    let (d, ..) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let expected = vec![
        [0, 1, 3, 6],
        [0, 1, 3, 7],
        [0, 1, 4, 6],
        [0, 1, 4, 7],
        [0, 2, 3, 6],
        [0, 2, 3, 7],
        [0, 2, 5, 6],
        [1, 3, 4, 6],
        [1, 3, 4, 7],
        [2, 3, 6, 7],
        [2, 4, 6, 7],
        [3, 4, 6, 7],
    ];
    assert_eq!(vertex_quads(&d), expected);
    let tied = d.vertices().iter().position(|v| v.balls == [1, 3, 4, 6]).unwrap();
    assert_eq!(d.vertex_sphere(tied), 0);
}
