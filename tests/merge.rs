//! Near duplicates merged on request (`Options::merge_within`): copies of atoms a few units in
//! the last place apart, as the symmetry expansion of a crystal structure puts an atom on a
//! symmetry element, are taken as one ball. The oracle is the diagram of the kept balls alone.

mod common;

use common::{build_checked_with, vertex_quads};
use evd::{Ball, Diagram, Error, Options};

fn merging(within: f64) -> Options {
    Options { merge_within: within, ..Options::default() }
}

fn checked(balls: &[Ball], options: &Options) -> Diagram {
    build_checked_with(balls, options).0
}

/// Four atoms of ubiquitin, three of them copies of the first one to three units in the last
/// place off (reduced by delta debugging from ubiquitin with a third of its atoms so copied),
/// and five atoms around them. The four copies' vertex lies within 10⁻¹⁵ Å of their centres,
/// where an edge has no frame: unmerged, this version refuses the build.
fn copies_and_neighbours() -> Vec<Ball> {
    let mut balls = vec![
        Ball::new([24.299, 20.134, 6.704], 1.7),
        Ball::new([24.299000000000007, 20.134, 6.704], 1.7),
        Ball::new([24.299, 20.134000000000004, 6.704000000000005], 1.7),
        Ball::new([24.299, 20.134, 6.703999999999994], 1.7),
    ];
    for (k, c) in [[26.1, 20.9, 7.3], [23.2, 22.0, 5.9], [24.7, 18.3, 8.1], [22.9, 19.4, 5.2], [25.3, 21.2, 4.6]].iter().enumerate() {
        balls.push(Ball::new(*c, 1.5 + 0.05 * k as f64));
    }
    balls
}

#[test]
fn copies_a_few_ulps_apart_merge_into_one_ball() {
    let balls = copies_and_neighbours();
    let d = checked(&balls, &merging(1e-9));
    // The first in the order of (x, y, z, r) is kept: ball 3 (the smallest z).
    for i in [0usize, 1, 2] {
        let info = d.ball_info()[i];
        assert!(info.hidden() && info.merged() && info.hidden_by == 3, "ball {i}: {info:?}");
    }
    assert!(d.ball_info().iter().skip(3).all(|b| !b.hidden() && !b.merged()));
    assert_eq!(d.merge_within(), 1e-9);
    // The same vertices as the kept balls alone, in their numbering.
    let kept: Vec<Ball> = balls[3..].to_vec();
    let alone = checked(&kept, &Options::default());
    let shifted: Vec<[u32; 4]> = vertex_quads(&alone).into_iter().map(|q| q.map(|b| b + 3)).collect();
    assert_eq!(vertex_quads(&d), shifted);
    assert!(!shifted.is_empty());
}

#[test]
fn merging_does_not_depend_on_the_input_order() {
    let balls = copies_and_neighbours();
    let d = checked(&balls, &merging(1e-9));
    let n = balls.len() as u32;
    let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
    let r = checked(&reversed, &merging(1e-9));
    let mut back: Vec<[u32; 4]> = vertex_quads(&r)
        .into_iter()
        .map(|q| {
            let mut q = q.map(|b| n - 1 - b);
            q.sort_unstable();
            q
        })
        .collect();
    back.sort_unstable();
    assert_eq!(back, vertex_quads(&d));
    for i in 0..balls.len() {
        let (a, b) = (d.ball_info()[i], r.ball_info()[balls.len() - 1 - i]);
        assert_eq!(a.merged(), b.merged(), "ball {i}");
        if a.merged() {
            assert_eq!(a.hidden_by, n - 1 - b.hidden_by, "ball {i}");
        }
    }
}

#[test]
fn nothing_merges_by_default_or_beyond_the_tolerance() {
    let apart = [Ball::new([0.0; 3], 1.0), Ball::new([1e-6, 0.0, 0.0], 1.0), Ball::new([3.0, 0.0, 0.0], 1.0)];
    let d = checked(&apart, &merging(1e-7));
    assert!(d.ball_info().iter().all(|b| !b.merged()));
    let d = checked(&apart, &merging(1e-6));
    assert_eq!(d.ball_info().iter().map(|b| b.merged()).collect::<Vec<_>>(), vec![false, true, false]);
    assert_eq!(d.ball_info()[1].hidden_by, 0);
    // Negative and non-finite tolerances merge nothing (the C API refuses them).
    for within in [-1.0, f64::NAN, f64::INFINITY] {
        let d = checked(&apart, &merging(within));
        assert!(d.ball_info().iter().all(|b| !b.merged()), "merge_within {within}");
    }
}

/// A refusal that names copies says how far apart they are and which `merge_within` takes
/// every cluster of copies in the input as one ball; built with it, the set of
/// `copies_and_neighbours` has the diagram of the kept balls. (Unmerged, this version refuses
/// it: the test asserts that too, so a version that builds it needs another refused set here.)
#[test]
fn a_refusal_naming_copies_names_the_merge_within_that_builds_them() {
    let balls = copies_and_neighbours();
    let Err(Error::Degenerate { detail, balls: named }) = Diagram::build(&balls, &Options::default()) else {
        panic!("the unmerged copies build, or fail otherwise");
    };
    assert!(named.iter().filter(|&&b| b < 4).count() >= 2, "the refusal names two of the copies: {named:?}");
    let hinted = detail.split("a merge_within of ").nth(1).and_then(|rest| rest.split(' ').next()).expect("a hint in the detail");
    let within: f64 = hinted.parse().expect("a number");
    // The widest pair of the four copies, as the merging measures it.
    let widest = (0..4).flat_map(|i| (i + 1..4).map(move |j| (i, j))).map(|(i, j)| evd::predicates::merge_separation(&balls[i], &balls[j])).fold(0.0, f64::max);
    assert_eq!(within, widest);
    let d = checked(&balls, &merging(within));
    assert_eq!(d.ball_info().iter().filter(|b| b.merged()).count(), 3);
    assert_eq!(vertex_quads(&d), vertex_quads(&checked(&balls, &merging(1e-9))));
}
