//! Random cubes whose hull has nearly flat quadruples with tangent spheres ~1e6 times larger
//! than the scene. Searched in the rational edge frame of such a far vertex, the points near
//! the balls crowd next to an asymptote and were misordered: the builds failed with "an edge
//! that ends at an already traced edge" (a ray traced from the far vertex that a near vertex's
//! edge then reached). Far frames now order touches by height over the gates' plane.

mod common;

use evd::{Ball, Diagram, Options};

fn read(name: &str) -> Vec<Ball> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Ball::new([v[0], v[1], v[2]], v[3])
        })
        .collect()
}

/// Builds `balls` (a build error fails the test) and runs the checker.
fn build_valid(balls: &[Ball]) -> Diagram {
    let d = Diagram::build(balls, &Options::default()).unwrap_or_else(|e| panic!("{e}"));
    evd::check::assert_valid(&d);
    d
}

/// [`build_valid`], and the vertices compared with the brute force.
fn matches_brute_force(balls: &[Ball]) -> Diagram {
    let d = build_valid(balls);
    let brute = common::brute_force(balls);
    if let Err(report) = common::compare_with_brute_force(&d, balls, &brute) {
        panic!("{report}");
    }
    d
}

fn builds_valid(name: &str) {
    let balls = read(name);
    let d = Diagram::build(&balls, &Options::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
    let far = d.vertices().iter().filter(|v| v.radius > 1e5).count();
    assert!(far > 0, "{name}: the case lost its far vertex ({} vertices)", d.vertices().len());
    evd::check::assert_valid(&d);
}

#[test]
fn far_hull_vertex_a() {
    builds_valid("far_hull_a.xyzr");
}

#[test]
fn far_hull_vertex_b() {
    builds_valid("far_hull_b.xyzr");
}

/// Five balls on the side x ≈ 121.5 of a random cube of 10⁵ (coordinates to 1e-6 Å) and one far
/// behind them, which sets the scale of the far spheres. The hull triangle of balls 1, 2 and 4
/// has a vertex with ball 3 of radius 3.384e6, beyond the first far sphere found empty (3.341e6:
/// ball 3 reaches into it by less than the emptiness tolerance), so the search inward from there
/// could not meet ball 3, and the vertex it came to (radius 94) lay inside it: the build was
/// refused. Now the far sphere is taken farther out. The vertices are the brute force's.
#[test]
fn vertex_just_beyond_the_first_far_sphere() {
    let balls = [
        Ball::new([121.070710, 1.042280, 114.659511], 1.3006),
        Ball::new([121.518520, 16.353710, 9.442761], 1.8979),
        Ball::new([121.401612, 107.139436, 5.763557], 1.8985),
        Ball::new([121.500287, 40.467690, 4.769804], 1.8582),
        Ball::new([121.566653, 119.347017, 28.877455], 1.8893),
        Ball::new([-46.0, 60.0, 14.0], 1.5),
    ];
    let d = matches_brute_force(&balls);
    assert!(d.vertices().iter().any(|v| v.radius > 3e6), "the case lost its far vertex");
}

/// Five equal balls of a grid of spacing 3 Å jittered by 0.001 Å and rounded to 0.001: their
/// centres lie exactly on one sphere, of radius 8,994 (the insphere determinant of the doubles
/// is 0), so under the perturbation the tie is two vertices joined by an edge of length zero.
/// On the far frame of that edge, the tied ball passed at its start was given its touch there,
/// which rounding put just ahead, and the edge ended at once at a vertex the ball it left
/// reached into under the perturbation: the build was refused.
#[test]
fn far_tie_passed_ball_ends_no_edge() {
    let balls = [
        Ball::new([0.001, 36.000, 36.001], 1.5),
        Ball::new([0.001, 38.999, 33.001], 1.5),
        Ball::new([-0.0, 42.000, 36.000], 1.5),
        Ball::new([-0.0, 42.000, 39.000], 1.5),
        Ball::new([0.001, 42.000, 41.999], 1.5),
    ];
    let d = matches_brute_force(&balls);
    assert_eq!(d.vertices().len(), 2, "the tie of five balls is two vertices under the perturbation");
}

/// Seven equal balls of the same jittered grid: five of them on one sphere 18,000 Å out, met by
/// an edge a thousandth of an ångström after its start. The heights of the two tied touches
/// there differed by more than the relative band of near ties, so floating point chose between
/// them, wrongly: the build was refused (a vertex a tied ball reaches into under the
/// perturbation). Touches whose points are that close are near ties now.
#[test]
fn far_tie_met_just_after_the_start() {
    let balls = [
        Ball::new([-0.001, -0.0, 32.999], 1.5),
        Ball::new([-0.0, 3.000, 24.000], 1.5),
        Ball::new([-0.001, 3.001, 36.000], 1.5),
        Ball::new([0.0, 12.000, 24.000], 1.5),
        Ball::new([-0.0, 11.999, 33.001], 1.5),
        Ball::new([0.001, 14.999, 30.001], 1.5),
        Ball::new([-0.001, 15.000, 32.999], 1.5),
    ];
    matches_brute_force(&balls);
}

/// Nine equal balls of one face of that jittered grid, within 0.001 Å of a plane. The sphere of
/// four of them 4,497 Å out passes 8e-22 Å outside a fifth (in exact arithmetic), so the two
/// quadruples are two vertices that close together. In floating point the fifth ball's touch of
/// the edge between them was at the start within rounding, taken as behind it, and the edge ran
/// on to a vertex the fifth reached into: the build was refused. A ball that close to a vertex's
/// sphere is now put ahead of or behind each edge's start exactly.
///
/// The brute force is no oracle here: it skips 20 quadruples as near ties, and its
/// floating-point sphere of balls 0, 2, 4, 6 is off by 2e-5 relative. That vertex is checked
/// against its sphere computed with 60 digits (mpmath, on the input doubles): centre x
/// 40534.4984999665, radius 40506.0003885057.
#[test]
fn ball_8e_minus_22_outside_a_far_vertex_ends_its_edge_at_once() {
    let balls = [
        Ball::new([27.000, 14.999, 5.999], 1.5),
        Ball::new([26.999, 15.000, 9.001], 1.5),
        Ball::new([27.000, 15.000, 11.999], 1.5),
        Ball::new([27.000, 15.000, 14.999], 1.5),
        Ball::new([27.001, 18.000, 6.001], 1.5),
        Ball::new([27.000, 18.000, 9.001], 1.5),
        Ball::new([27.001, 18.000, 12.001], 1.5),
        Ball::new([27.000, 18.000, 15.000], 1.5),
        Ball::new([27.000, 21.000, 33.001], 1.5),
    ];
    let d = build_valid(&balls);
    let far = d.vertices().iter().find(|v| v.balls == [0, 2, 4, 6]).expect("the vertex of balls 0, 2, 4, 6");
    assert!((far.center[0] - 40534.4984999665).abs() < 1e-9 * 40534.5, "centre x {}", far.center[0]);
    assert!((far.radius - 40506.0003885057).abs() < 1e-9 * 40506.0, "radius {}", far.radius);
}

/// The whole block the cases above come from: 512 balls of two radii, jittered by up to
/// 0.005 Å and written to 0.001 Å. Its sides are sheets flat to within the jitter, whose far
/// spheres pass within rounding of many other balls; it was refused, and 23 of 24 such blocks
/// were (8³ to 12³, jitter 0.001 to 0.005 Å); since session 15 none is.
#[test]
fn jittered_lattice_block_at_pdb_precision_builds() {
    let balls = read("jittered_block_8.xyzr");
    assert_eq!(balls.len(), 512);
    build_valid(&balls);
}

/// A simple cubic block of `side`³ balls 3 Å apart, each coordinate jittered by up to `jitter`
/// and written to 0.001 Å (as a PDB file holds it); radius 1.5, or 1.8 and 1.2 alternating.
fn jittered_block(rng: &mut common::Rng, side: usize, jitter: f64, two_radii: bool) -> Vec<Ball> {
    let mut balls = Vec::with_capacity(side * side * side);
    for i in 0..side {
        for j in 0..side {
            for k in 0..side {
                let c = [i, j, k].map(|x| (((3 * x) as f64 + rng.range(-jitter, jitter)) * 1000.0).round() / 1000.0);
                let r = match (two_radii, (i + j + k) % 2) {
                    (false, _) => 1.5,
                    (true, 0) => 1.8,
                    (true, _) => 1.2,
                };
                balls.push(Ball::new(c, r));
            }
        }
    }
    balls
}

/// Twelve more such blocks, 8³ and 9³, jitter 0.001 to 0.005 Å, one radius or two, all built
/// and checked. The code at the start of session 15 refused one of them (9³, jitter 0.001 Å,
/// one radius: a traced vertex not empty).
#[test]
fn jittered_lattice_blocks_build() {
    let mut rng = common::Rng::new(15);
    let mut refused = Vec::new();
    for side in [8, 9] {
        for jitter in [0.001, 0.002, 0.005] {
            for two_radii in [false, true] {
                let balls = jittered_block(&mut rng, side, jitter, two_radii);
                match Diagram::build(&balls, &Options::default()) {
                    Ok(d) => {
                        evd::check::assert_valid(&d);
                    }
                    Err(e) => refused.push(format!("{side}³, jitter {jitter}, two radii {two_radii}: {e}")),
                }
            }
        }
    }
    assert!(refused.is_empty(), "{refused:#?}");
}
