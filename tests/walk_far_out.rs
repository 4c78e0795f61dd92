//! A first walk that ends far out at a sphere a ball reaches into. Balls 0, 1, 2 and 4 (a 0.5
//! grid) have a common tangent plane, x = −5.5: their quadratic is exactly linear. The walk from
//! ball 0 follows its face with ball 1 out along −x to 1.6·10¹⁵ Å, where the spheres tangent to
//! both tend to that plane and so to balls 2 and 4 at once, and rounding let ball 4 come first
//! (ball 2 is closer there); the edge of 0, 1 and 4 searched inward from
//! there ended at the sphere of 0, 1, 3 and 4, which ball 2 is 0.56 Å inside. The first walks
//! now give such a way in up; here the next one, from ball 1, enters the component. Reduced from a
//! Grid05 fuzz input of 32 balls by delta debugging.

mod common;

use common::{build_and_compare, vertex_quads};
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
