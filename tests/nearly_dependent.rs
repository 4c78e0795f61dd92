//! Quadruples whose events are dependent to within rounding but not exactly: four equal balls
//! whose centres are coplanar and concyclic to within their last bits (a lattice written to
//! 0.001 Å), or two pairs of near duplicates. The floating-point solver loses their line of
//! tangent spheres, and the end-vertex search their touch quadratics; the exact line, rounded,
//! places their spheres (`tangent::solve_exactly`), and the exact sign of a start ball's rate
//! decides which way an edge leaves them (`predicates::certified_leaves_start`).
//!
//! The expected vertices are every quadruple's valid tangent spheres that no other ball reaches
//! into, computed with 40-digit arithmetic (mpmath) from the doubles of these files. The
//! floating-point brute force is no oracle here: its own solver loses the same quadruples.

use evd::{Ball, Diagram, Options};

/// Builds `balls` (an error fails the test), runs the checker, and compares the vertices with
/// `expected` (sorted quadruple, centre, radius): the same quadruples, each number within 1e-9
/// relative to the scene's size.
fn builds_exactly(balls: &[Ball], expected: &[([u32; 4], [f64; 3], f64)]) {
    let d = Diagram::build(balls, &Options::default()).unwrap_or_else(|e| panic!("{e}"));
    evd::check::assert_valid(&d);
    let mut got: Vec<_> = d.vertices().iter().map(|v| (v.balls, v.center, v.radius)).collect();
    got.sort_by(|a, b| a.0.cmp(&b.0).then(a.2.total_cmp(&b.2)));
    let quads = |v: &[([u32; 4], [f64; 3], f64)]| v.iter().map(|x| x.0).collect::<Vec<_>>();
    assert_eq!(quads(&got), quads(expected), "vertex quadruples");
    for (g, e) in got.iter().zip(expected) {
        let scale = 1.0 + e.2.abs() + e.1.iter().map(|x| x.abs()).fold(0.0, f64::max);
        for k in 0..3 {
            assert!((g.1[k] - e.1[k]).abs() <= 1e-9 * scale, "{:?}: centre {:?}, expected {:?}", g.0, g.1, e.1);
        }
        assert!((g.2 - e.2).abs() <= 1e-9 * scale, "{:?}: radius {}, expected {}", g.0, g.2, e.2);
    }
}

/// Balls 0, 2, 3 and 5 (radius 1.8) of a lattice block jittered at 0.001 Å are coplanar in
/// decimal and so to within rounding in binary, and concyclic to about as little: their one
/// sphere (radius 1.873) sits at the circle's centre. The solver found none and the search no
/// touch (all three coefficients of ball 2's quadratic were 10⁻¹⁵, rounding noise), so the edge
/// of 0, 3 and 5 ran past it to the sphere of 0, 3, 4 and 5, which ball 2 reaches into by
/// 1.3e-15 Å: the build was refused. Reduced from a 1,728-ball block by delta debugging.
#[test]
fn coplanar_concyclic_equal_balls_at_pdb_precision_keep_their_vertex() {
    let balls = [
        Ball::new([6.001, 18.001, 12.001], 1.8),
        Ball::new([6.000, 20.999, 12.000], 1.2),
        Ball::new([6.001, 20.999, 14.999], 1.8),
        Ball::new([12.000, 18.000, 12.000], 1.8),
        Ball::new([12.000, 18.000, 18.000], 1.8),
        Ball::new([12.000, 21.000, 15.000], 1.8),
    ];
    builds_exactly(
        &balls,
        &[
            ([0, 1, 2, 5], [9.0009999166527756, 20.202837777669193, 12.797162222330808], 2.0055174921887554),
            ([0, 1, 3, 5], [9.000999916652776, 20.202837777669193, 12.797162222330807], 2.0055174921887555),
            ([0, 2, 3, 4], [9.0009999166527754, 17.999999999999998, 15.0], 2.4419336981990489),
            ([0, 2, 3, 5], [9.0009999166527758, 19.5, 13.5], 1.8734182310100027),
            ([2, 3, 4, 5], [9.0009999166527762, 18.0, 15.0], 2.4419336981990483),
        ],
    );
}

/// Balls 0, 1 and 2 are nearly collinear, and their sphere with ball 4 lies 10¹⁹ Å out; ball 3
/// reaches into it by 0.003 Å, far below that sphere's rounding. Accepting the exact sphere
/// there made it a vertex, refused as one a ball reaches into: the exact solve gives no sphere
/// that far out, as the floating-point one gives none.
#[test]
fn nearly_collinear_equal_balls_get_no_vertex_ten_to_the_nineteen_out() {
    let balls = [
        Ball::new([-0.001, 0.001, 15.000], 1.5),
        Ball::new([-0.000, 0.000, 17.998], 1.5),
        Ball::new([0.001, 0.001, 21.000], 1.5),
        Ball::new([0.001, 3.000, 17.998], 1.5),
        Ball::new([-0.001, 3.000, 20.998], 1.5),
    ];
    builds_exactly(
        &balls,
        &[
            ([0, 1, 3, 4], [-2997.5001666666675, 2.4991668888888892, 17.499666555555556], 2996.0012499310255),
            ([1, 2, 3, 4], [0.50083300011051941, 1.4998332223332965, 19.498333888666741], 0.67975575840419468),
        ],
    );
}

/// Two pairs of near duplicates (1e-12 apart in y, and in x and the radius): the edges of the
/// one vertex leave balls whose rates along them are within rounding of zero, and the
/// floating-point rate came out as 0, refused as an undecided direction. The exact sign
/// decides. Reduced from a fuzz input (near duplicates) by delta debugging.
#[test]
fn near_duplicate_pairs_leave_their_vertex_by_the_exact_rate() {
    let balls = [
        Ball::new([-2.4484444099904534, -0.9204017642550593, -2.3812421715405794], 1.2586699061959354),
        Ball::new([-2.4484444099904534, -0.9204017642570592, -2.3812421715405794], 1.2586699061959354),
        Ball::new([-2.1285682004691804, -1.1372787169060317, 0.2332655855456096], 1.6270529666300293),
        Ball::new([-2.1285682004701805, -1.1372787169060317, 0.2332655855456096], 1.6270529666290294),
    ];
    builds_exactly(&balls, &[([0, 1, 2, 3], [-521.45158673879695, -0.92040176425605924, -10.709836066861234], 517.81129380144199)]);
}
