//! Exact double roots. Four balls whose two tangent spheres coincide exactly have one sphere
//! of multiplicity two; when it is empty, the trisector of any three of them passes through
//! its centre with the fourth ball only touching it there (its gap keeps one sign along the
//! whole branch). The rule (README, "Double roots"): such a sphere is no vertex as it stands;
//! the perturbation of the radii parts it into two vertices or into none, and where none, the
//! edges through it pass through.
//! Before, the search ended an edge there, and tracing from that vertex failed, its edges'
//! directions being undecided. Reduced by delta debugging from a fuzz input on a grid of 0.5
//! (radii 0 to 2), where 9 of the 17 refused inputs of 4,000 were of this kind.

mod common;

use common::{assert_no_ball_inside_a_vertex, build_checked, dist, vertex_quads};
use evd::Ball;

fn ball(x: f64, y: f64, z: f64, r: f64) -> Ball {
    Ball::new([x, y, z], r)
}

/// The vertex quadruples of `d`, built from `n` balls in reversed order, in the numbering of
/// the original order, sorted as [`vertex_quads`] sorts them.
fn quads_of_reversed_input(d: &evd::Diagram, n: usize) -> Vec<[u32; 4]> {
    let mut quads: Vec<[u32; 4]> = vertex_quads(d)
        .into_iter()
        .map(|q| {
            let mut q = q.map(|i| n as u32 - 1 - i);
            q.sort_unstable();
            q
        })
        .collect();
    quads.sort_unstable();
    quads
}

fn seven_balls() -> [Ball; 7] {
    [
        ball(1.5, 2.5, -0.5, 0.5),
        ball(4.0, -1.0, -1.0, 1.0),
        ball(2.5, 1.5, 2.0, 0.0),
        ball(-0.5, 0.5, 1.0, 1.0),
        ball(-1.0, -3.0, 2.5, 1.5),
        ball(3.5, 3.5, 0.5, 1.5),
        ball(0.5, 2.5, 3.5, 1.0),
    ]
}

/// Balls 0, 2, 3 and 5 have the one tangent sphere centred at (1.75, 1.25, 0.875) with radius
/// 1.375: the discriminant of their quadratic is exactly zero (in rational arithmetic on the
/// input). No other ball reaches into it. The vertices are those of a brute force over all
/// quadruples in 60-digit arithmetic (mpmath), which rounds that discriminant below zero and
/// finds no sphere there: the rule gives the same diagram.
#[test]
fn empty_double_tangent_sphere_is_no_vertex() {
    let balls = seven_balls();
    let double = [0usize, 2, 3, 5];
    let center = [1.75, 1.25, 0.875];
    let radius = 1.375;
    for &k in &double {
        let gap = dist(center, balls[k].center) - balls[k].radius - radius;
        assert!(gap.abs() < 1e-12, "ball {k} is not tangent to the double sphere: gap {gap}");
    }
    for k in (0..balls.len()).filter(|k| !double.contains(k)) {
        let gap = dist(center, balls[k].center) - balls[k].radius - radius;
        assert!(gap > 0.1, "ball {k} reaches the double sphere: gap {gap}");
    }
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let expected = vec![
        [0, 1, 3, 5],
        [0, 3, 5, 6],
        [0, 3, 5, 6],
        [1, 2, 3, 4],
        [1, 2, 3, 5],
        [1, 2, 4, 6],
        [1, 2, 5, 6],
        [1, 4, 5, 6],
        [2, 3, 4, 6],
        [2, 3, 5, 6],
    ];
    assert_eq!(vertex_quads(&d), expected);
    for v in d.vertices() {
        let off = dist(v.center, center);
        assert!(off > 0.01, "vertex {:?} at the double sphere ({off} from its centre)", v.balls);
    }
}

/// The same under relabelling and a translation by whole numbers (the discriminant stays
/// exactly zero): the same diagram.
#[test]
fn double_tangent_sphere_rule_does_not_depend_on_order_or_place() {
    let balls: Vec<Ball> =
        seven_balls().iter().rev().map(|b| ball(b.center[0] + 8.0, b.center[1] - 16.0, b.center[2] + 4.0, b.radius)).collect();
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let (original, _) = build_checked(&seven_balls());
    assert_eq!(quads_of_reversed_input(&d, balls.len()), vertex_quads(&original));
}

/// Balls 0, 2, 4 and 5 have one double tangent sphere, centred at (0.5, −65/24, −2.5) with
/// radius 1/24, which no other ball reaches; the floating-point solver puts its two roots
/// 1.2·10⁻⁷ Å apart (a filter on the discriminant relative to its terms missed it; the filter
/// is on the roots' distance now). The search ended an edge there, the two rounded roots became
/// two vertices joined by an edge, and an edge from the second ran back into the one that had
/// arrived: refused. The only vertices are the two empty spheres of 1, 2, 4 and 5 (60-digit
/// brute force). Reduced from a Grid05 fuzz input of 59 balls.
#[test]
fn double_sphere_the_solver_splits_into_two_close_roots_is_no_vertex() {
    let balls = [
        ball(0.0, -2.5, -2.5, 0.5),
        ball(-3.0, -0.5, 2.5, 0.5),
        ball(-0.5, -1.0, -3.0, 2.0),
        ball(-3.5, 1.5, 0.0, 0.5),
        ball(1.0, -4.0, -4.0, 2.0),
        ball(-0.5, -3.0, -2.5, 1.0),
    ];
    let center = [0.5, -65.0 / 24.0, -2.5];
    for k in [0usize, 2, 4, 5] {
        let gap = dist(center, balls[k].center) - balls[k].radius - 1.0 / 24.0;
        assert!(gap.abs() < 1e-12, "ball {k} is not tangent to the double sphere: gap {gap}");
    }
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    assert_eq!(vertex_quads(&d), vec![[1, 2, 4, 5], [1, 2, 4, 5]]);
}

/// Five balls of an integer grid touch the sphere centred at (2, 1.75, 5) with radius 0.25
/// exactly, a tie; balls 0, 2, 3 and 4 have it as a double root. On the edge of 0, 3 and 4
/// leaving ball 1 there, ball 2's touching direction lies in the plane of the gates' (and ball
/// 3's on the edge of 0, 2 and 4), where the first-order perturbation does not say whether it
/// is met ahead or was passed; its gap along the edge has a double zero and curves up
/// (`predicates::gap_curvature_at_double_root`; 3e-13 Å at 10⁻⁶ along the curve either way in
/// 50-digit arithmetic), so it ends the edge nowhere, and the search leaves it out. Refused
/// before. The tie is the two
/// vertices of 0, 1, 2, 4 and 0, 1, 3, 4 at that point (the 60-digit brute force finds these
/// and no other empty quadruple there but the double one), and both quadruples have a second
/// empty sphere. Reduced from the grid 0..5 with radii drawn from {0.5, 1, 1.5, 2}.
#[test]
fn tied_ball_that_only_touches_an_edge_leaving_the_tie_is_passed_over() {
    let balls = [
        ball(1.0, 0.0, 4.0, 2.0),
        ball(1.0, 2.0, 3.0, 2.0),
        ball(2.0, 1.0, 4.0, 1.0),
        ball(2.0, 1.0, 5.0, 0.5),
        ball(3.0, 0.0, 4.0, 2.0),
    ];
    let (d, _) = build_checked(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 4], [0, 1, 2, 4], [0, 1, 3, 4], [0, 1, 3, 4]]);
    let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
    let (r, _) = build_checked(&reversed);
    assert_eq!(quads_of_reversed_input(&r, balls.len()), vertex_quads(&d));
}

/// In the first set, ball 5 touches the sphere centred at (3.75, 4, 2) with radius −0.75, as balls 0, 2,
/// 3 and 4 do; balls 0, 3 and 4 have collinear centres, and their trisector is the circle of
/// radius 0.75 about (3, 4, 2) in the plane y = 4, along which ball 5's gap has a double zero
/// there and curves up, while ball 2 crosses it. An edge of 0, 3 and 4 arriving there must end
/// at ball 2: under the perturbation of the radii ball 5 stays clear of the edge near that
/// point (its gap −w₅ + 2.5 w₀ − 4 w₃ + 2.5 w₄ to first order, ball 0 grown most), so its
/// double sphere with the gates parts into none (`predicates::perturbed_side_at_double_root`).
/// The search took the rounded double root of ball 5, 6·10⁻⁹ ahead, for the end, and the
/// build was refused ("a vertex a tied ball reaches into under the perturbation"). The other
/// three sets are of the same kind (the last was refused for an edge direction at the vertex
/// it made so). Each reduced by delta debugging from the grid 0..5 with radii drawn from
/// {0.5, 1, 1.5, 2}; the expected vertices are those of `scripts/perturbed-brute-force.py`
/// (every quadruple, the radii grown by ε·wᵢ with wᵢ = 10⁻⁶ᵏ for the k-th ball in the order of
/// (x, y, z, r) and ε = 10⁻⁽⁶ⁿ⁺³⁰⁾ for n balls, in arithmetic of twice as many digits and more;
/// computed with ε = 10⁻⁴⁰ in 150 digits at first, which gave the same).
/// Balls as rows `x y z r`, and the vertex quadruples expected of them.
type Case<'a> = (&'a [[f64; 4]], &'a [[u32; 4]]);

#[test]
fn tied_double_root_the_perturbation_keeps_clear_is_passed_over() {
    let cases: [Case; 4] = [
        (
            &[[3., 3., 2., 2.], [3., 3., 3., 2.], [3., 4., 1., 2.], [3., 4., 2., 1.5], [3., 5., 2., 2.], [5., 4., 2., 2.]],
            &[[0, 1, 3, 4], [0, 1, 3, 4], [0, 1, 4, 5], [0, 2, 3, 4], [0, 2, 3, 4], [0, 2, 4, 5]],
        ),
        (
            &[[3., 5., 4., 2.], [4., 3., 3., 2.], [4., 4., 3., 1.5], [4., 4., 4., 1.], [4., 5., 3., 2.], [5., 4., 3., 2.]],
            &[[0, 1, 2, 4], [0, 1, 2, 4], [0, 1, 3, 4], [0, 1, 3, 5], [0, 3, 4, 5], [1, 2, 4, 5], [1, 2, 4, 5], [1, 3, 4, 5]],
        ),
        (
            &[[4., 3., 2., 2.], [4., 4., 1., 2.], [4., 4., 2., 1.5], [4., 4., 3., 2.], [5., 4., 1., 1.5], [5., 4., 2., 1.]],
            &[[0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 3, 5], [0, 1, 4, 5], [0, 3, 4, 5], [1, 3, 4, 5]],
        ),
        (
            &[[4., 2., 3., 2.], [4., 2., 5., 2.], [4., 3., 4., 1.], [4., 3., 5., 1.5], [4., 4., 3., 2.], [5., 3., 2., 0.5], [5., 3., 4., 1.]],
            &[[0, 1, 2, 4], [0, 1, 2, 4], [0, 1, 4, 6], [1, 2, 3, 4], [1, 2, 3, 4], [1, 3, 4, 6], [1, 3, 4, 6]],
        ),
    ];
    for (k, (rows, expected)) in cases.iter().enumerate() {
        let balls: Vec<Ball> = rows.iter().map(|r| ball(r[0], r[1], r[2], r[3])).collect();
        let (d, _) = build_checked(&balls);
        assert_no_ball_inside_a_vertex(&d, &balls);
        assert_eq!(vertex_quads(&d), expected.to_vec(), "set {k}");
        let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
        let (r, _) = build_checked(&reversed);
        assert_eq!(quads_of_reversed_input(&r, balls.len()), vertex_quads(&d), "set {k} reversed");
    }
}

/// Ties at a double sphere that the perturbation parts in two (README, "Double roots"): five
/// or more balls on one sphere, four of them with their touching directions on one circle, as
/// a grid of several radii has them everywhere. Each set was reduced by delta debugging from
/// a grid 0..5 with radii drawn from {0.5, 1, 1.5, 2} that was refused before (for a tied ball
/// in the plane of an edge's gates, for a vertex a tied ball reaches into under the
/// perturbation, or for an edge direction at a vertex); the expected vertices are those of
/// `scripts/perturbed-brute-force.py`. A quadruple listed twice is the two spheres its double
/// sphere parts into, both vertices (labels 0 and 1); in the sixth set (8 balls) all five
/// tied balls are on the circle, so the tie is nothing but parted spheres. The ninth set, two
/// double spheres at one tie of five, was reduced from a grid 0..5 with radii drawn from
/// {0, 0.5, 1} (the diagram of {1, 1.5, 2}, 2 of 100 draws refused): an edge arriving at the
/// tie took the parted sphere that its rounded root's label named, the wrong one, and the
/// build was refused for an edge that ends at an already traced edge.
#[test]
fn double_sphere_the_perturbation_parts_gives_its_vertices() {
    let cases: [Case; 9] = [
        (
            &[[2., 2., 4., 2.], [3., 1., 4., 1.], [3., 2., 3., 2.], [3., 2., 4., 1.5], [3., 2., 5., 2.], [3., 3., 0., 2.], [3., 3., 3., 2.]],
            &[[0, 1, 2, 3], [0, 1, 3, 4], [0, 2, 3, 6], [0, 2, 5, 6], [0, 3, 4, 6], [1, 2, 3, 4], [2, 3, 4, 6]],
        ),
        (
            &[[2., 2., 2., 2.], [2., 2., 3., 2.], [2., 5., 5., 1.5], [3., 0., 5., 1.5], [3., 1., 3., 1.], [4., 0., 2., 2.], [4., 0., 3., 2.]],
            &[[0, 1, 2, 6], [0, 1, 3, 6], [0, 1, 4, 6], [0, 1, 4, 6], [0, 2, 5, 6], [0, 3, 5, 6], [1, 2, 3, 6]],
        ),
        (
            &[[1., 0., 1., 2.], [1., 1., 0., 2.], [2., 1., 1., 1.], [2., 2., 0., 2.], [3., 0., 2., 2.], [3., 1., 1., 1.], [3., 2., 2., 2.]],
            &[
                [0, 1, 2, 3],
                [0, 1, 2, 3],
                [0, 1, 3, 4],
                [0, 1, 3, 6],
                [0, 2, 3, 4],
                [0, 2, 3, 6],
                [0, 2, 4, 6],
                [2, 3, 4, 5],
                [2, 3, 5, 6],
                [2, 4, 5, 6],
                [3, 4, 5, 6],
            ],
        ),
        (
            &[[1., 2., 3., 1.], [1., 3., 4., 2.], [2., 1., 2., 1.5], [2., 1., 4., 2.], [2., 2., 3., 1.], [2., 3., 2., 2.]],
            &[[0, 1, 2, 3], [0, 1, 2, 5], [0, 1, 3, 4], [0, 1, 4, 5], [0, 2, 3, 5], [0, 3, 4, 5], [1, 3, 4, 5], [2, 3, 4, 5], [2, 3, 4, 5]],
        ),
        (
            &[[3., 4., 1., 1.], [4., 4., 0., 2.], [4., 4., 1., 1.5], [4., 4., 2., 2.], [4., 5., 1., 2.]],
            &[[0, 1, 2, 3], [0, 1, 2, 4], [0, 2, 3, 4], [1, 2, 3, 4]],
        ),
        (
            &[[0., 4., 3., 1.], [0., 5., 1., 2.], [0., 5., 3., 1.5], [0., 5., 4., 2.], [1., 3., 2., 2.], [1., 4., 3., 1.], [1., 5., 4., 2.], [2., 0., 0., 1.5]],
            &[
                [0, 1, 2, 3],
                [0, 1, 2, 4],
                [0, 1, 3, 4],
                [0, 2, 3, 4],
                [0, 3, 4, 6],
                [0, 3, 4, 6],
                [0, 4, 5, 6],
                [0, 4, 5, 6],
                [1, 2, 3, 6],
                [1, 2, 4, 6],
                [1, 4, 6, 7],
                [2, 3, 4, 6],
                [3, 4, 6, 7],
            ],
        ),
        (
            &[[3., 4., 3., 2.], [4., 3., 3., 1.], [4., 4., 2., 2.], [4., 4., 3., 1.5], [4., 4., 4., 2.]],
            &[[0, 1, 2, 3], [0, 1, 3, 4], [0, 2, 3, 4], [1, 2, 3, 4]],
        ),
        (
            &[[2., 3., 2., 1.], [2., 5., 4., 2.], [3., 2., 2., 2.], [3., 3., 1., 2.], [3., 3., 2., 1.5], [3., 3., 5., 2.], [3., 4., 2., 2.]],
            &[[0, 1, 2, 3], [0, 1, 2, 6], [0, 1, 3, 6], [0, 2, 3, 4], [0, 2, 4, 6], [0, 3, 4, 6], [1, 2, 5, 6], [2, 3, 4, 6]],
        ),
        (
            &[[3., 2., 2., 0.], [3., 3., 3., 1.], [4., 1., 1., 1.], [4., 2., 2., 0.], [4., 2., 3., 0.5], [4., 3., 3., 1.]],
            &[[0, 1, 2, 4], [0, 1, 2, 4], [0, 1, 2, 5], [0, 1, 2, 5], [0, 2, 3, 5], [0, 2, 3, 5], [1, 2, 4, 5], [2, 3, 4, 5], [2, 3, 4, 5]],
        ),
    ];
    for (k, (rows, expected)) in cases.iter().enumerate() {
        let balls: Vec<Ball> = rows.iter().map(|r| ball(r[0], r[1], r[2], r[3])).collect();
        let (d, _) = build_checked(&balls);
        assert_no_ball_inside_a_vertex(&d, &balls);
        assert_eq!(vertex_quads(&d), expected.to_vec(), "set {k}");
        // The two spheres of a quadruple listed twice are labels 0 and 1: two tangent spheres,
        // or, at one point, the two a double sphere parts into (both of the sixth set's pairs).
        let mut parted = 0;
        for (i, v) in d.vertices().iter().enumerate() {
            for (j, w) in d.vertices().iter().enumerate().skip(i + 1) {
                if v.balls == w.balls {
                    assert_ne!(d.vertex_sphere(i), d.vertex_sphere(j), "set {k}: {:?}", v.balls);
                    parted += usize::from(dist(v.center, w.center) < 1e-12 && (v.radius - w.radius).abs() < 1e-12);
                }
            }
        }
        assert!(![5, 8].contains(&k) || parted == 2, "set {k}: {parted} parted pairs");
        let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
        let (r, _) = build_checked(&reversed);
        assert_eq!(quads_of_reversed_input(&r, balls.len()), vertex_quads(&d), "set {k} reversed");
    }
}

/// The label of a parted sphere means what a label means (`Diagram::vertex_sphere`): with the
/// radii grown by small concrete weights, the four balls' two spheres are solved apart, and
/// the vertex is the one of them that the fifth tied ball stays clear of. Checked for the
/// fifth set of `double_sphere_the_perturbation_parts_gives_its_vertices` in several orders,
/// which turn the balls' line round or not.
#[test]
fn a_parted_sphere_s_label_is_the_perturbed_solver_s() {
    let rows = [[3., 4., 1., 1.], [4., 4., 0., 2.], [4., 4., 1., 1.5], [4., 4., 2., 2.], [4., 5., 1., 2.]];
    let orders = [[0, 1, 2, 3, 4], [4, 3, 2, 1, 0], [1, 0, 2, 3, 4], [0, 2, 1, 3, 4], [2, 0, 4, 1, 3], [3, 4, 0, 2, 1]];
    for order in orders {
        let balls: Vec<Ball> = order.iter().map(|&k| ball(rows[k][0], rows[k][1], rows[k][2], rows[k][3])).collect();
        let (d, _) = build_checked(&balls);
        let position = |k: usize| order.iter().position(|&o| o == k).unwrap() as u32;
        let mut quad = [position(0), position(1), position(2), position(3)];
        quad.sort_unstable();
        let fifth = position(4) as usize;
        let v = d.vertices().iter().position(|v| v.balls == quad).expect("the parted vertex");
        // Grown by ε·10⁻²ᵏ for the k-th ball in the order of (x, y, z, r).
        let mut grown = balls.clone();
        let mut by_priority: Vec<usize> = (0..5).collect();
        by_priority.sort_by(|&a, &b| {
            let key = |b: &Ball| [b.center[0], b.center[1], b.center[2], b.radius];
            key(&balls[a]).partial_cmp(&key(&balls[b])).unwrap()
        });
        for (rank, &k) in by_priority.iter().enumerate() {
            grown[k].radius += 1e-8 * 1e-2f64.powi(rank as i32);
        }
        let four = quad.map(|k| &grown[k as usize]);
        let spheres = evd::tangent_spheres(four);
        assert_eq!(spheres.len(), 2, "order {order:?}");
        let clear: Vec<bool> = spheres.iter().map(|s| dist(s.center, grown[fifth].center) - grown[fifth].radius - s.radius > 0.0).collect();
        assert_eq!(clear.iter().filter(|&&c| c).count(), 1, "order {order:?}");
        let expected = clear.iter().position(|&c| c).unwrap() as u32;
        assert_eq!(d.vertex_sphere(v), expected, "order {order:?}");
    }
}

/// A double sphere that no fifth ball touches, which the perturbation of the radii parts in two
/// (README, "Double roots"): both spheres are vertices, at one point, labels 0 and 1. Before,
/// such a sphere was no vertex, whichever way the perturbation went. The first four sets were
/// reduced by delta debugging from sets of 18 grid balls (3×3×2 points, radii from
/// {0.5, 1, 1.5, 2}, {1, 2} or {0.5, 1.5}) where the library differed from
/// `scripts/perturbed-brute-force.py` by that pair alone. In the fifth, three centres lie on
/// a line: the edge of those three runs round their circle from one parted sphere to the other
/// (it was cut into two rays). The sixth adds two balls to it, one of which cuts that circle,
/// beside a tie of five balls elsewhere: an edge came round the circle to the double sphere and
/// took the parted sphere that its rounded root's label named for its end, the wrong one, and
/// the build was refused. The expected vertices are the brute force's.
#[test]
fn untouched_double_sphere_the_perturbation_parts_gives_two_vertices() {
    let cases: [Case; 6] = [
        (&[[0., 4., 3., 0.5], [0., 4., 5., 1.5], [1., 3., 3., 1.5], [1., 3., 4., 1.5]], &[[0, 1, 2, 3], [0, 1, 2, 3]]),
        (&[[4., 3., 2., 1.], [4., 4., 1., 2.], [4., 4., 2., 1.5], [4., 4., 3., 2.]], &[[0, 1, 2, 3], [0, 1, 2, 3]]),
        (&[[3., 3., 1., 1.], [3., 3., 3., 2.], [4., 4., 1., 2.], [4., 4., 2., 2.]], &[[0, 1, 2, 3], [0, 1, 2, 3]]),
        (&[[3., 2., 1., 1.5], [3., 3., 1., 1.5], [4., 1., 2., 1.5], [4., 3., 2., 0.5]], &[[0, 1, 2, 3], [0, 1, 2, 3]]),
        (&[[0., 3., 4., 1.], [1., 3., 3., 2.], [1., 3., 4., 1.5], [1., 3., 5., 2.]], &[[0, 1, 2, 3], [0, 1, 2, 3]]),
        (
            &[[0., 1., 4., 2.], [0., 3., 4., 1.], [1., 2., 3., 2.], [1., 3., 3., 2.], [1., 3., 4., 1.5], [1., 3., 5., 2.]],
            &[[0, 1, 3, 5], [0, 1, 3, 5], [0, 2, 3, 5], [1, 3, 4, 5], [1, 3, 4, 5], [2, 3, 4, 5], [2, 3, 4, 5]],
        ),
    ];
    for (k, (rows, expected)) in cases.iter().enumerate() {
        let balls: Vec<Ball> = rows.iter().map(|r| ball(r[0], r[1], r[2], r[3])).collect();
        let (d, _) = build_checked(&balls);
        assert_no_ball_inside_a_vertex(&d, &balls);
        assert_eq!(vertex_quads(&d), expected.to_vec(), "set {k}");
        let double = if k == 5 { [1, 3, 4, 5] } else { [0, 1, 2, 3] };
        let parted: Vec<usize> = (0..d.vertices().len()).filter(|&i| d.vertices()[i].balls == double).collect();
        let [a, b] = parted[..] else { panic!("set {k}: {} vertices of {double:?}", parted.len()) };
        let (va, vb) = (&d.vertices()[a], &d.vertices()[b]);
        assert!(dist(va.center, vb.center) < 1e-12 && (va.radius - vb.radius).abs() < 1e-12, "set {k}: not at one point");
        assert_ne!(d.vertex_sphere(a), d.vertex_sphere(b), "set {k}");
        // The two are joined by the edges of the three balls whose own gaps curve down there.
        let joining = d.edges().iter().filter(|e| (e.start, e.end) == (a as u32, b as u32) || (e.start, e.end) == (b as u32, a as u32)).count();
        assert!(joining >= 1, "set {k}: no edge joins the parted spheres");
        let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
        let (r, _) = build_checked(&reversed);
        assert_eq!(quads_of_reversed_input(&r, balls.len()), vertex_quads(&d), "set {k} reversed");
    }
}
