//! Probe points at ties. A trisector of three neighbours that share no traced edge is probed
//! where it crosses the plane of their centres, and searched from there; the search passes over
//! touches at its origin. Where the probe point is within rounding of a vertex of the three and
//! another ball (the cube corners of a jittered lattice block are five-ball ties to within
//! 10⁻¹⁵ Å, or exactly), it ran past that vertex to a sphere that ball reaches into, and the
//! build was refused. The component is entered at that vertex now. Both cases are reduced from
//! jittered simple cubic blocks (3 Å apart, written to 0.001 Å) by delta debugging; their
//! vertices are checked against a brute force over all quadruples in 60-digit arithmetic
//! (mpmath, on the input doubles), and no ball is inside a vertex's sphere, asked exactly.

mod common;

use common::{assert_no_ball_inside_a_vertex, build_checked, vertex_quads};
use evd::Ball;

fn at(x: f64, y: f64, z: f64) -> Ball {
    Ball::new([x, y, z], 1.5)
}

/// Balls 1, 3, 4, 5 and 6 nearly share the sphere centred at (10.4995, 4.5005, 16.5005): the
/// spheres of 1, 3, 4, 5, of 1, 3, 4, 6 and of 3, 4, 5, 6 are distinct vertices that the fifth
/// ball misses by 1e-15 to 3e-12 Å. A probe of the trisector of 1, 5, 6 there was searched to
/// the sphere of 0, 1, 5, 6, which ball 3 reaches 2.3 Å into.
#[test]
fn probe_at_a_near_tie_enters_at_its_vertex() {
    let balls = [
        at(2.999, 24.000, 23.999),
        at(9.000, 3.001, 18.001),
        at(9.000, 2.999, 24.001),
        at(8.999, 6.000, 18.000),
        at(12.000, 3.001, 18.000),
        at(11.999, 6.000, 15.000),
        at(12.000, 6.000, 18.000),
        at(12.001, 12.001, 0.000),
    ];
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let expected = vec![
        [0, 1, 2, 3],
        [0, 1, 3, 7],
        [0, 2, 3, 6],
        [0, 3, 5, 6],
        [0, 3, 5, 7],
        [0, 5, 6, 7],
        [1, 2, 3, 6],
        [1, 2, 4, 6],
        [1, 3, 4, 5],
        [1, 3, 4, 6],
        [1, 3, 5, 7],
        [1, 4, 5, 7],
        [3, 4, 5, 6],
        [4, 5, 6, 7],
    ];
    assert_eq!(vertex_quads(&d), expected);
}

/// Balls 0, 1, 2, 3 and 5 share one sphere exactly (radius 1.0978 Å); the brute force finds
/// all five of its quadruples empty, and three more vertices. Under the perturbation the tie is
/// three vertices at that sphere, a triangulation of the five touching directions. A probe of
/// the trisector of 0, 3, 5 there was searched to the sphere of 0, 3, 4, 5, which ball 2
/// reaches 0.0012 Å into.
#[test]
fn probe_at_an_exact_tie_enters_at_a_vertex_the_perturbation_keeps() {
    let balls = [
        at(9.000, 11.999, 15.001),
        at(8.999, 12.000, 18.000),
        at(11.999, 12.000, 15.000),
        at(12.000, 12.000, 18.000),
        at(12.000, 14.999, 14.999),
        at(11.999, 15.000, 18.000),
    ];
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let tie = [0, 1, 2, 3, 5];
    let (tied, apart): (Vec<[u32; 4]>, Vec<[u32; 4]>) = vertex_quads(&d).into_iter().partition(|q| q.iter().all(|b| tie.contains(b)));
    assert_eq!(apart, vec![[0, 1, 4, 5], [0, 2, 4, 5], [2, 3, 4, 5]]);
    assert_eq!(tied.len(), 3, "{tied:?}");
}
