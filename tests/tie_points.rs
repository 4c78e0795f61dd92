//! The vertices of one exact tie are one point (README, "Exact ties": several vertices with the
//! same centre and radius). Each is solved from its own four balls, and rounding left them up
//! to a few units in the last place apart; now they share the centre and radius of the first.
//! The sets are grids of 18 balls whose diagrams the perturbed brute force
//! (`scripts/perturbed-brute-force.py`) confirms, and a grid of 216.

mod common;

use common::build_checked;
use evd::{Ball, Diagram, NONE};

fn balls_of(rows: &[[f64; 4]]) -> Vec<Ball> {
    rows.iter().map(|r| Ball::new([r[0], r[1], r[2]], r[3])).collect()
}

/// Every edge between two vertices within 10⁻⁹ of each other joins two vertices with the same
/// centre and radius, bit for bit; the number of such edges.
fn assert_zero_length_edges_join_one_point(d: &Diagram, what: &str) -> usize {
    let mut joined = 0;
    for (e, edge) in d.edges().iter().enumerate() {
        if edge.start == NONE || edge.end == NONE || edge.start == edge.end {
            continue;
        }
        let (a, b) = (d.vertices()[edge.start as usize], d.vertices()[edge.end as usize]);
        let apart = common::dist(a.center, b.center);
        if apart <= 1e-9 && (a.radius - b.radius).abs() <= 1e-9 {
            assert_eq!((a.center, a.radius), (b.center, b.radius), "{what}: edge {e} joins {:?} and {:?}", a.balls, b.balls);
            joined += 1;
        }
    }
    joined
}

#[test]
fn the_vertices_of_a_tie_share_one_centre_and_radius() {
    let sets: [(&str, &[[f64; 4]]); 3] = [
        // Vertices 1, 6, 12, 14 and 1, 6, 8, 14 came out with radii 2 ulps apart.
        (
            "radii {0.5, 1, 1.5, 2}",
            &[
                [0., 1., 1., 0.5], [0., 1., 2., 2.], [0., 1., 3., 1.], [0., 2., 1., 1.], [0., 2., 2., 1.], [0., 2., 3., 0.5],
                [0., 3., 1., 2.], [0., 3., 2., 0.5], [0., 3., 3., 2.], [1., 1., 1., 1.], [1., 1., 2., 0.5], [1., 1., 3., 1.5],
                [1., 2., 1., 2.], [1., 2., 2., 1.5], [1., 2., 3., 2.], [1., 3., 1., 2.], [1., 3., 2., 1.], [1., 3., 3., 1.5],
            ],
        ),
        // Vertices 1, 7, 9, 17 and 1, 3, 9, 17 came out with centres an ulp apart in z.
        (
            "radii {0.5, 1, 1.5, 2}, second",
            &[
                [3., 0., 2., 1.5], [3., 0., 3., 2.], [3., 1., 2., 1.5], [3., 1., 3., 2.], [3., 2., 2., 1.5], [3., 2., 3., 1.5],
                [4., 0., 2., 1.], [4., 0., 3., 1.5], [4., 1., 2., 2.], [4., 1., 3., 1.5], [4., 2., 2., 1.], [4., 2., 3., 1.],
                [5., 0., 2., 0.5], [5., 0., 3., 0.5], [5., 1., 2., 2.], [5., 1., 3., 0.5], [5., 2., 2., 2.], [5., 2., 3., 1.5],
            ],
        ),
        // 14 edges joined vertices apart in the last place.
        (
            "radii {0, 0.5, 1}",
            &[
                [3., 1., 0., 0.], [3., 1., 1., 0.5], [3., 1., 2., 0.5], [3., 2., 0., 0.5], [3., 2., 1., 0.5], [3., 2., 2., 0.5],
                [4., 1., 0., 0.5], [4., 1., 1., 0.5], [4., 1., 2., 0.5], [4., 2., 0., 0.5], [4., 2., 1., 0.5], [4., 2., 2., 0.5],
                [5., 1., 0., 0.5], [5., 1., 1., 0.], [5., 1., 2., 1.], [5., 2., 0., 0.5], [5., 2., 1., 0.5], [5., 2., 2., 0.],
            ],
        ),
    ];
    for (what, rows) in sets {
        let (d, _) = build_checked(&balls_of(rows));
        let joined = assert_zero_length_edges_join_one_point(&d, what);
        assert!(joined > 0, "{what}: no tie");
    }
}

#[test]
fn a_grid_of_216_balls_with_four_radii_has_its_ties_at_one_point() {
    // The integer grid 0..5 of issue 5, radii drawn from {0.5, 1, 1.5, 2}.
    let mut rng = common::Rng::new(26);
    let mut balls = Vec::new();
    for x in 0..6 {
        for y in 0..6 {
            for z in 0..6 {
                let r = [0.5, 1.0, 1.5, 2.0][(rng.next_u64() % 4) as usize];
                balls.push(Ball::new([x as f64, y as f64, z as f64], r));
            }
        }
    }
    let (d, _) = build_checked(&balls);
    let joined = assert_zero_length_edges_join_one_point(&d, "grid 0..5");
    assert!(joined > 0, "no tie in the grid");
}
