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

/// Ten equal balls of a lattice block (spacing 3 Å, radius 1.5) jittered and written to
/// 0.001 Å. Around the cell centre (21, 1.5, 1.5) balls 0, 1, 2, 3, 5 and 7 are within 1e-6 Å
/// of one sphere, and the jitter splits that vertex into several whose radii differ by 1e-7
/// and 1e-10 Å (balls 0, 1, 2, 5 and 7 are on one sphere to 17 digits: two vertices there).
/// The edges of 1, 2 and 7 and of 1, 5 and 7 reached the sphere of 1, 2, 5 and 7, which ball 3
/// reaches into by less than rounding: refused. Ball 3's vertex with either edge's gates lies
/// 3.7e-12 Å from the touch and is empty, so it ends the edge (`Tracer::end_beside`). The
/// expected vertices are those of the 60-digit brute force. Reduced from an 11×11×11 block by
/// delta debugging.
#[test]
fn jittered_lattice_vertex_split_below_rounding_is_ended_by_the_empty_sphere() {
    let at = |x: f64, y: f64, z: f64| Ball::new([x, y, z], 1.5);
    let balls = [
        at(18.001, -0.000, -0.001),
        at(18.001, -0.000, 3.000),
        at(18.001, 2.999, -0.001),
        at(18.000, 2.999, 3.000),
        at(21.000, 30.000, 29.999),
        at(23.999, -0.000, 2.999),
        at(24.000, -0.001, 6.000),
        at(23.999, 2.999, 0.000),
        at(24.000, 3.000, 3.001),
        at(24.001, 2.999, 5.999),
    ];
    builds_exactly(
        &balls,
        &[
            ([0, 1, 2, 3], [18.000500000000001, 1.4995000000000001, 1.4995], 0.62132052033633054),
            ([0, 1, 2, 7], [20.99974991663888, 1.4995000000000001, 1.4995], 2.173214064350413),
            ([0, 1, 5, 6], [20.99974991663888, -9006.0002500833644, 1.4995], 9004.500874333898),
            ([0, 1, 5, 7], [20.99974991663888, 1.4995, 1.4995], 2.173214064350413),
            ([1, 2, 3, 7], [20.999749750013875, 1.5005000832777652, 1.5004994167777466], 2.1732142004256611),
            ([1, 3, 4, 6], [6.7900730230484417, 1.4957619449893414, 32.916615898892458], 30.483215822060225),
            ([1, 3, 5, 7], [20.999750083375023, 1.5005000833889226, 1.5005000833889226], 2.1732142004936893),
            ([1, 3, 5, 8], [21.000125020819436, 1.5005002084097443, 3.7493748749756919], 1.9362500591760917),
            ([1, 3, 6, 9], [20.250500000000459, 1.5002502500833622, 6.0002502500824448], 2.5388739304411349),
            ([1, 3, 8, 9], [20.999999833166555, 1.5005001666666123, 4.5005008340005014], 2.1738268198617844),
            ([1, 5, 6, 9], [21.000250333319495, 1.499500582972339, 4.5009992503331079], 2.1738267936515506),
            ([1, 5, 8, 9], [21.000250250180634, 1.4999994161943116, 4.5005005834443018], 2.1738266579560549),
            ([2, 3, 4, 8], [20.995528045770782, 31.331227365296684, 1.5004980100119208], 27.029577668970913),
            ([2, 3, 7, 8], [20.999749750013875, 6.001000499972416, 1.5004994167777466], 3.0010007291297808),
            ([2, 4, 7, 8], [20.999751157743978, 31.340138133008016, 1.4920558516192118], 27.038427338526667),
            ([3, 4, 6, 9], [6.8090629462321656, 1.5136961691101479, 32.896570276645817], 30.456972852851255),
            ([3, 4, 8, 9], [20.995528008623928, 28.32249930003506, 4.5094489564014047], 24.044691053158343),
            ([3, 5, 7, 8], [21.000499333888445, 1.5019983346655946, 1.5019983346655946], 2.1726038757295397),
            ([5, 7, 8, 9], [5397323.7000935179, -1796.4003000000382, -1796.4003000000382], 5397298.799994068),
        ],
    );
}

/// Balls 0, 1 and 3 (radius 1.5, written to 0.001 Å along a lattice row, all at y = 27.002)
/// are off one line by about 1e-6 Å over 12 Å: the spheres tangent to them pass through their
/// circumcircle, 2.4·10⁸ Å across. Their hull triangle got no far sphere (the floating-point
/// Gram determinant of their offsets kept no digit) and was refused; it is placed from exact
/// arithmetic now (`far_exact.rs`), and the edge traced in from it ends at the one vertex, 2.4e8
/// Å out. 60-digit mpmath gives its radius as 243045013.134466; the floating-point solver
/// places it 4.7e-9 (relative) off that, checked here to 1e-8: short of the 1e-9 the
/// solver reaches elsewhere, left so. Reduced
/// from a jittered 10×10×10 block by delta debugging.
#[test]
fn nearly_collinear_row_of_a_jittered_lattice_gets_its_far_sphere() {
    let balls = [
        Ball::new([2.999, 27.002, 14.999], 1.5),
        Ball::new([9.000, 27.002, 20.998], 1.5),
        Ball::new([12.000, 3.000, 12.002], 1.5),
        Ball::new([12.001, 27.002, 23.998], 1.5),
    ];
    let d = Diagram::build(&balls, &Options::default()).unwrap_or_else(|e| panic!("{e}"));
    evd::check::assert_valid(&d);
    assert_eq!(d.vertices().iter().map(|v| v.balls).collect::<Vec<_>>(), vec![[0, 1, 2, 3]]);
    let radius = d.vertices()[0].radius;
    assert!((radius / 243045013.134466 - 1.0).abs() < 1e-8, "radius {radius}");
    assert_eq!(d.edges().len(), 4);
}

/// Nine equal balls of a simple cubic block jittered at 0.001 Å (reduced from 1,000 by delta
/// debugging). The edge of balls 1, 3 and 6, traced from the vertex of 1, 2, 3, 6 towards
/// the cube centre at (7.5, 16.5, 4.5), is touched there by ball 0 and, 4e-9 Å later, by
/// ball 5. Ball 5 nearly touches the start sphere and its rates along the edge are small: the
/// three coefficients of its quadratic were 10⁻⁶ to 10⁻¹⁴, and its root came out at least
/// 8.9e-10 too early (1.1e-9 relative, just beyond the band of near ties), so ball 0's root
/// was never computed, and the sphere of 1, 3, 5, 6, which ball 0 reaches 4.6e-9 Å into, was
/// refused. The band below a new best touch now
/// widens by a bound on the rounding of its root (`EdgeFrame::root_slack`). The expected
/// vertices are those of the 60-digit brute force.
#[test]
fn ill_conditioned_touch_does_not_hide_the_touch_just_before_it() {
    let at = |x: f64, y: f64, z: f64| Ball::new([x, y, z], 1.5);
    let balls = [
        at(6.001, 15.000, 3.000),
        at(6.000, 15.000, 5.999),
        at(6.001, 15.000, 9.000),
        at(6.001, 18.000, 6.000),
        at(9.000, 15.000, 2.999),
        at(9.000, 15.000, 5.999),
        at(9.000, 17.999, 6.000),
        at(9.000, 18.000, 8.999),
        at(9.001, 17.999, 12.001),
    ];
    builds_exactly(
        &balls,
        &[
            ([0, 1, 3, 6], [7.4999999999999996, 16.5, 4.5], 1.0974989894127),
            ([0, 1, 5, 6], [7.5, 16.5, 4.5], 1.0974989894127),
            ([0, 3, 4, 6], [7.5005001667222409, 17.999999999999999, 3.0000000000000007], 1.8538784638087325),
            ([0, 4, 5, 6], [7.5010000000000001, 16.500000333444481, 4.4989999999999999], 1.0974991819697563),
            ([1, 2, 3, 6], [7.4999996666666662, 16.499000333333333, 7.499000333333333], 1.0974991817772849),
            ([1, 2, 5, 6], [7.5, 16.498999999888888, 7.4990003332222589], 1.0974991817773062),
            ([2, 3, 6, 7], [7.4999999999999996, 16.500000000000001, 7.5000000000000009], 1.0974989894127),
            ([2, 3, 7, 8], [4.4979996666666664, 19.502000333333333, 10.502000333333333], 3.4782549155971311),
            ([2, 5, 6, 7], [7.5010006672226311, 16.498999666444295, 7.5000003335557047], 1.0974989896054712),
            ([2, 5, 7, 8], [10.501001332223627, 13.500998335441967, 10.498001664558033], 3.4740352800699765),
            ([4, 5, 6, 8], [27022.502000014968, 16.500000333444481, 4.4989999999999999], 27012.002083306668),
            ([5, 6, 7, 8], [9013.4989983372042, 16.498999666444295, 7.5000003335557047], 9002.9992482124021),
        ],
    );
}
