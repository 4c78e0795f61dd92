//! Edges seen from far: from a vertex thousands of scene sizes out, or along gates that are near
//! duplicates. There the edge frame's κ (whose sign says whether the edge closes) keeps no
//! digit; it was read as an ellipse for gates whose trisector is a hyperbola, the edge was
//! walked by the frame's parameter instead of by height, and the vertex it ended at was not
//! empty. The form is now decided exactly for such frames. Each case's vertices are those of a
//! brute force over all quadruples in 60-digit arithmetic (mpmath, on the input doubles), and
//! no ball is inside a vertex's sphere, asked exactly. (The floating-point brute force of
//! `common` calls the quadruples of the last two cases degenerate.)

mod common;

use common::{assert_no_ball_inside_a_vertex, build_and_compare, build_checked, vertex_quads};
use evd::Ball;

/// Six balls of a jittered lattice block (3 Å spacing, coordinates to 0.001 Å; reduced from a
/// block of 1,000 by delta debugging). The edge of balls 1, 3, 4 traced from the vertex of
/// 1, 2, 3, 4, whose sphere has radius 3.2e9 Å, had κ = 2⁻¹⁰.
#[test]
fn edge_from_a_vertex_3e9_out_is_walked_as_the_hyperbola_it_is() {
    let balls = [
        Ball::new([-0.001, 18.001, 3.000], 1.2),
        Ball::new([6.002, 27.002, 3.001], 1.8),
        Ball::new([14.999, 27.001, 24.001], 1.8),
        Ball::new([18.001, 27.001, 20.999], 1.8),
        Ball::new([27.002, 27.001, 11.999], 1.8),
        Ball::new([27.001, 26.999, 24.001], 1.8),
    ];
    let (d, ..) = build_and_compare(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let expected = vec![[0, 1, 2, 3], [0, 1, 3, 4], [0, 2, 3, 5], [0, 3, 4, 5], [1, 2, 3, 4], [2, 3, 4, 5]];
    assert_eq!(vertex_quads(&d), expected);
    let far = d.vertices().iter().find(|v| v.balls == [1, 2, 3, 4]).expect("the vertex of balls 1, 2, 3, 4");
    assert!((far.radius - 3240773917.79).abs() < 1e-9 * 3.24e9, "radius {}", far.radius);
}

/// Eight balls of another jittered lattice block (reduced from 729). Every ball touching one
/// edge there was refuted by the solver: the edge, seen from a vertex 2.9e12 Å out, had
/// κ = 2⁻²⁹ and was walked by its parameter as a closed conic.
#[test]
fn edge_from_a_vertex_3e12_out_finds_its_end() {
    let balls = [
        Ball::new([0.000, -0.001, 24.000], 1.8),
        Ball::new([-0.001, 18.001, 24.000], 1.8),
        Ball::new([2.999, 2.999, 21.000], 1.2),
        Ball::new([3.000, 2.999, 24.001], 1.8),
        Ball::new([2.999, 21.000, 8.999], 1.2),
        Ball::new([2.999, 20.999, 15.000], 1.2),
        Ball::new([3.001, 21.000, 21.000], 1.2),
        Ball::new([2.999, 21.000, 24.001], 1.8),
    ];
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let expected = vec![
        [0, 1, 2, 3],
        [0, 1, 2, 4],
        [0, 1, 3, 7],
        [1, 2, 3, 6],
        [1, 2, 4, 5],
        [1, 2, 5, 6],
        [1, 3, 6, 7],
        [1, 4, 5, 7],
        [1, 5, 6, 7],
        [2, 3, 4, 5],
        [2, 3, 5, 6],
        [3, 4, 5, 7],
        [3, 5, 6, 7],
    ];
    assert_eq!(vertex_quads(&d), expected);
}

/// Three near duplicates (balls 1, 2, 3: offsets of 1e-12 and 3e-12 Å) and two other balls
/// (reduced from a NearDuplicates fuzz input). Seen from the vertex of 0, 1, 2, 3, the edge of
/// the three copies had κ = 2⁵³, an ellipse, for a hyperbola; it was walked by its parameter,
/// and the vertex it ended at was not empty.
#[test]
fn edge_along_three_copies_is_walked_as_the_hyperbola_it_is() {
    let balls = [
        Ball::new([1.417094040496263e-1, -3.459012856935515e0, 4.234605924925358e0], 1.0139608327341616e0),
        Ball::new([6.63381987014457e-1, -3.0739540087728834e0, 2.5197343572125828e0], 1.6504691701775354e-1),
        Ball::new([6.63381987014457e-1, -3.0739540087728834e0, 2.519734357213583e0], 1.6504691701775354e-1),
        Ball::new([6.63381987014457e-1, -3.073954008775883e0, 2.5197343572125828e0], 1.6504691701775354e-1),
        Ball::new([2.1739824034053967e0, -3.1679091786160143e0, 4.609071563590545e0], 7.917521976606721e-1),
    ];
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 3], [0, 1, 2, 4], [0, 2, 3, 4], [1, 2, 3, 4]]);
}
