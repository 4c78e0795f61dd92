use super::*;
use crate::ball::Ball;
use crate::splitmix::SplitMix;
use crate::tangent::tangent_spheres;
use std::cmp::Ordering;

fn events_of(balls: &[Ball; 4]) -> [DVec4; 4] {
    balls.map(|b| DVec4::new(b.center[0], b.center[1], b.center[2], -b.radius))
}

fn spheres_of(balls: &[Ball; 4]) -> Vec<DVec4> {
    tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]])
        .iter()
        .map(|s| DVec4::new(s.center[0], s.center[1], s.center[2], s.radius))
        .collect()
}

/// Four random balls whose solver gives two tangent spheres that `keep` accepts, with them.
fn four_with_two_spheres(rng: &mut SplitMix, keep: impl Fn(&[DVec4]) -> bool) -> ([Ball; 4], Vec<DVec4>) {
    loop {
        let mut ball = || Ball::new([rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)], rng.range(0.5, 1.9));
        let balls = [ball(), ball(), ball(), ball()];
        let spheres = spheres_of(&balls);
        if spheres.len() == 2 && keep(&spheres) {
            return (balls, spheres);
        }
    }
}

fn four() -> [Ball; 4] {
    [
        Ball::new([0.0, 0.0, 0.0], 1.5),
        Ball::new([3.1, 0.2, -0.4], 1.7),
        Ball::new([0.9, 2.8, 0.3], 1.2),
        Ball::new([1.2, 1.1, 2.9], 1.9),
    ]
}

#[test]
fn a_solved_sphere_is_proven_within_a_small_box() {
    let balls = four();
    let spheres = spheres_of(&balls);
    assert!(!spheres.is_empty());
    for y in spheres {
        let moved = sphere_moves_at_most(&events_of(&balls), y, 1e-12).expect("proven");
        assert!(moved < 1e-11, "{moved:e}");
    }
}

#[test]
fn a_point_off_the_sphere_is_proven_only_as_far_as_it_is() {
    // 1e-6 off in x: a box of 1e-8 cannot hold the true centre, and a sound test says so; a box
    // of 1e-5 holds it, and the bound on how far it is must cover the 1e-6.
    let balls = four();
    let y = spheres_of(&balls)[0];
    let off = y + DVec4::new(1e-6, 0.0, 0.0, 0.0);
    assert_eq!(sphere_moves_at_most(&events_of(&balls), off, 1e-8), None);
    let moved = sphere_moves_at_most(&events_of(&balls), off, 1e-5).expect("proven");
    assert!(moved >= 1e-6, "{moved:e}");
}

#[test]
fn a_far_hull_sphere_is_proven_from_residuals_that_keep_their_digits() {
    // Four atoms of 1ubq and their vertex 10⁴ Å out: C is 10⁷ large, and the residuals as
    // differences of two lengths prove nothing on the box the emptiness test allows; from
    // the exact differences of squares, or in the close balls' form, they do.
    let events = [
        [17.884, 26.544, 1.075, -1.55],
        [30.869, 28.621, -0.366, -1.52],
        [21.954, 30.152, 1.535, -1.52],
        [25.562, 32.733, 1.806, -1.55],
    ]
    .map(DVec4::from_array);
    let y = DVec4::new(-1518.1793448863596, 3086.485865252757, -9705.068582779522, 10290.775202196157);
    let w = 2e-5;
    let local = Local::at(&events, y.truncate(), pairs_of(&events)).expect("a Jacobian");
    let plain = Local { close: [false; 3], ..local };
    let (g, error) = plain.residuals(&events);
    assert!(!local.contracts(w, g, error));
    let (g, error) = exact_residuals(&events, y.truncate(), &local).expect("exact arithmetic");
    assert!(local.contracts(w, g, error));
    assert!(sphere_moves_at_most(&events, y, w).is_some());
    assert_eq!(sphere_moves_at_most(&events, y + DVec4::new(1e-4, 0.0, 0.0, 0.0), w), None);
}

#[test]
fn a_sphere_centred_on_a_ball_centre_proves_nothing() {
    let events = events_of(&four());
    assert_eq!(sphere_moves_at_most(&events, DVec4::new(0.0, 0.0, 0.0, -1.5), 1e-9), None);
    assert_eq!(sphere_moves_at_most(&events, DVec4::new(f64::NAN, 0.0, 0.0, 1.0), 1e-9), None);
    let y = spheres_of(&four())[0];
    assert_eq!(sphere_moves_at_most(&events, y, 0.0), None);
}

/// The oracle: spheres moved off at random by up to 1e-7, their proven bound b, and a fifth ball
/// placed with its computed gap to the moved sphere at ±1.01 b. The exact side of the true
/// sphere must agree with the computed gap's sign: a bound that understated the distance would
/// fail here.
#[test]
fn balls_beyond_the_bound_are_on_the_side_their_computed_gap_says() {
    let mut rng = SplitMix(2026);
    let (mut checked, mut proven) = (0, 0);
    while checked < 300 {
        let mut ball = |s: f64| Ball::new([rng.range(-s, s), rng.range(-s, s), rng.range(-s, s)], rng.range(1.2, 1.9));
        let balls = [ball(3.0), ball(3.0), ball(3.0), ball(3.0)];
        for (label, y) in spheres_of(&balls).into_iter().enumerate() {
            if !(y.w > -1.0 && y.w < 50.0) {
                continue;
            }
            checked += 1;
            let offset = DVec4::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let moved_y = y + 1e-7 * offset;
            let Some(bound) = sphere_moves_at_most(&events_of(&balls), moved_y, 1e-6) else { continue };
            proven += 1;
            assert!(bound >= 1e-7 * offset.truncate().length().max(offset.w.abs()) * 0.99);
            let direction = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
            for (gap, expected) in [(1.01 * bound, Ordering::Less), (-1.01 * bound, Ordering::Greater)] {
                let radius = 1.5;
                let centre = moved_y.truncate() + direction * (moved_y.w + radius + gap);
                let fifth = Ball::new(centre.to_array(), radius);
                let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
                let side = crate::predicates::side_of_tangent_sphere(own, label as u32, &fifth);
                assert_eq!(side, Some(expected), "label {label} of {balls:?}, gap {gap:e}");
            }
        }
    }
    // Nearly every sphere of random balls is proven; the test is not empty.
    assert!(proven > 280, "{proven} of {checked}");
}

#[test]
fn the_exact_sphere_of_a_label_is_found_in_its_own_box_only() {
    // Two tangent spheres of four balls: each label's exact centre is in the small box around
    // its own floating-point centre, and not in the other's.
    let mut rng = SplitMix(7);
    for _ in 0..20 {
        let (balls, spheres) = four_with_two_spheres(&mut rng, |s| (s[0] - s[1]).truncate().length() >= 1e-3);
        let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
        for (label, y) in spheres.iter().enumerate() {
            let label = label as u32;
            assert!(crate::predicates::labelled_sphere_in_box(own, label, *y, 1e-9).is_some(), "{balls:?}");
            assert!(crate::predicates::labelled_sphere_in_box(own, 1 - label, *y, 1e-9).is_none(), "{balls:?}");
        }
    }
}

#[test]
fn a_vertex_of_two_copies_is_proven() {
    // Two atoms of 1crn 10⁻¹² Å apart among a vertex's four balls: their equation is compared
    // directly, its row of g' is 10⁻¹² long and C 10¹² large in its column, and the bound of
    // g' across the box is kept row by row. (A bound by |C|∞ |Δg'|∞ was 10¹² too large.)
    let events = [
        [3.329, 4.795, -4.543000000001, -1.55],
        [3.329, 4.795, -4.543, -1.55],
        [2.792, 5.376, -5.7969999999979995, -1.7],
        [2.421, 4.941, -3.408000000001, -1.7],
    ]
    .map(DVec4::from_array);
    let y = DVec4::from_array([2.485255839769697, 5.588677203316951, -4.5430000000005, -0.3916271278263821]);
    assert_eq!(pairs_of(&events), [(1, 0), (2, 0), (3, 0)]);
    assert!(sphere_moves_at_most(&events, y, 1e-8).is_some());
    assert_eq!(sphere_moves_at_most(&events, y + DVec4::new(0.0, 1e-6, 0.0, 0.0), 1e-8), None);
}

/// A copy of one of four balls 10⁻¹⁰ off in a random direction: where its offset is proven to
/// keep it outside the true sphere, the exact side agrees; and it is proven about half the time
/// (the other half it is inside).
#[test]
fn copies_proven_outside_by_their_offset_are_outside() {
    let mut rng = SplitMix(11);
    let (mut proven, mut checked) = (0, 0);
    while checked < 200 {
        let mut ball = || Ball::new([rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)], rng.range(1.2, 1.9));
        let balls = [ball(), ball(), ball(), ball()];
        for (label, y) in spheres_of(&balls).into_iter().enumerate() {
            if !(y.w > -1.0 && y.w < 50.0) {
                continue;
            }
            let moved_y = y + 1e-9 * DVec4::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let Some(moved) = sphere_moves_at_most(&events_of(&balls), moved_y, 1e-7) else { continue };
            checked += 1;
            let j = (rng.next() % 4) as usize;
            let offset = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * 1e-10;
            let copy = Ball::new((DVec3::from_array(balls[j].center) + offset).to_array(), balls[j].radius);
            let event = |b: &Ball| DVec4::new(b.center[0], b.center[1], b.center[2], -b.radius);
            if crate::predicates::twin_outside_is_proven(event(&copy), event(&balls[j]), moved_y, moved) {
                proven += 1;
                let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
                assert_eq!(crate::predicates::side_of_tangent_sphere(own, label as u32, &copy), Some(Ordering::Less), "{balls:?} {copy:?}");
            }
        }
    }
    assert!(proven > 60 && proven < 140, "{proven} of {checked}");
}

#[test]
fn copies_far_from_their_vertex_need_the_close_form_of_their_row() {
    // Two copies 10⁻¹² Å apart and a vertex 87 Å out (a NearDuplicates fuzz input): the
    // copies' row of g' is 10⁻¹⁴ long, and as a difference of two rounded unit vectors it
    // keeps no digit (the bound of I - C g'(p) was 50); in the close form it keeps them all.
    let events = [
        [4.027067825940051, -1.46273259246412, -2.63568445078839, -1.9059959226014775],
        [4.027067825940051, -1.46273259246412, -2.63568445078739, -1.9059959226014775],
        [4.1276797076159095, 3.8037270568951413, -3.310177559423585, -0.37063048195667725],
        [3.6145496502186454, 1.1577859408166224, 2.8651166990116277, -1.7200159108972637],
    ]
    .map(DVec4::from_array);
    let y = DVec4::from_array([89.05737756346376, 25.35997132242737, -2.63568445078789, 87.25459525626609]);
    let local = Local::at(&events, y.truncate(), pairs_of(&events)).expect("a Jacobian");
    assert_eq!(local.close, [true, false, false]);
    let c_abs = abs(local.inverse);
    assert!(local.kappa_at_centre(&c_abs) < 1e-6);
    assert!(sphere_moves_at_most(&events, y, 1e-9).is_some());
    assert_eq!(sphere_moves_at_most(&events, y + DVec4::new(0.0, 0.0, 1e-6, 0.0), 1e-9), None);
}

/// The balls of a NearDuplicates fuzz input's vertex: four copies of one ball, 1.5 to 3·10⁻¹²
/// apart along the axes, and its sphere as the solver gave it (centred among them, its radius
/// minus theirs), with the emptiness tolerance the tracer used.
fn four_copies() -> ([Ball; 4], DVec4, f64) {
    let r = 1.6114917811075162;
    let balls = [
        [-1.6972746014685178, -0.4218110322521597, 4.129916503661583],
        [-1.6972746014685178, -0.4218110322491597, 4.129916503661583],
        [-1.6972746014655178, -0.4218110322491597, 4.129916503661583],
        [-1.6972746014685178, -0.4218110322491597, 4.1299165036645835],
    ]
    .map(|c| Ball::new(c, r));
    let y = DVec4::from_array([-1.6972746014670177, -0.42181103225065975, 4.129916503663083, -1.611491781104918]);
    (balls, y, 1.373152157158113e-7)
}

#[test]
fn a_vertex_of_four_copies_is_located_by_its_exact_sphere() {
    // The contraction test proves nothing here (g' is made of three rows 10⁻¹² long); the
    // exact sphere's centre is within a fifth of the tolerance, and no farther from the solver's
    // than the bound says: fifth balls just beyond it either way are on the side their
    // computed gap gives, decided exactly.
    let (balls, y, tolerance) = four_copies();
    let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
    let events = events_of(&balls);
    let max_radius = 1.9;
    assert!(crate::predicates::proven_emptiness_box(&events, y, tolerance, max_radius).is_none());
    let located = crate::predicates::exactly_located_sphere(own, 0, &events, y, tolerance, max_radius).expect("located");
    assert_eq!(located.band, tolerance);
    let located = located.proven;
    assert!(located.w == tolerance / 5.0 && located.moved < tolerance);
    let mut rng = SplitMix(5);
    for _ in 0..50 {
        let direction = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
        for (gap, expected) in [(1.01 * located.moved, Ordering::Less), (-1.01 * located.moved, Ordering::Greater)] {
            let radius = 2.5;
            let centre = y.truncate() + direction * (y.w + radius + gap);
            let fifth = Ball::new(centre.to_array(), radius);
            assert_eq!(crate::predicates::side_of_tangent_sphere(own, 0, &fifth), Some(expected), "gap {gap:e}");
        }
    }
    // Not the other label.
    assert!(crate::predicates::exactly_located_sphere(own, 1, &events, y, tolerance, max_radius).is_none());
    // A centre half the tolerance off is located too, in a wider band.
    let off = y + DVec4::new(0.5 * tolerance, 0.0, 0.0, 0.0);
    let wider = crate::predicates::exactly_located_sphere(own, 0, &events, off, tolerance, max_radius).expect("located");
    assert_eq!(wider.proven.w, 8.0 * tolerance / 5.0);
    assert!(wider.band > 2.0 * wider.proven.moved && wider.proven.moved > 0.5 * tolerance);
}

#[test]
fn a_label_is_proven_anywhere_in_the_proven_box() {
    // A hull vertex 2·10⁵ Å out of four equal, nearly collinear balls (a NearFlat fuzz input):
    // the contraction test proves one sphere within w = tolerance / 5, and the exact sphere of
    // label 0 is there, but not within w/2 (the box the label test used to take, which failed).
    let balls = [[-11.54, 7.066, 2.107], [-8.101, 9.884, 0.0], [-14.979, 4.247, 4.213], [-17.558, 2.134, 5.793]]
        .map(|c| Ball::new(c, 1.7));
    let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
    let y = DVec4::from_array([-130629.10068558312, 80859.78196188025, -105058.61500480337, 186105.43083069936]);
    let tolerance = 1.8613951592685591e-3;
    let proven = crate::predicates::proven_emptiness_box(&events_of(&balls), y, tolerance, 1.7).expect("a box");
    assert_eq!(proven.w, tolerance / 5.0);
    assert!(crate::predicates::labelled_sphere_in_box(own, 0, y, proven.w).is_some());
    assert!(crate::predicates::labelled_sphere_in_box(own, 0, y, proven.w / 2.0).is_none());
    assert!(crate::predicates::labelled_sphere_in_box(own, 1, y, proven.w).is_none());
}

#[test]
fn the_label_of_a_sphere_with_a_twin_is_proven_in_floating_point_as_exactly() {
    // Four balls with two tangent spheres: where the floating-point proof (both spheres
    // proven, apart along a coordinate, the sign of the direction's component beyond its
    // rounding) holds, it proves the label the exact sphere has and never the other one.
    let mut rng = SplitMix(19);
    let (pairs, mut proven) = (200, 0);
    for _ in 0..pairs {
        let (balls, spheres) = four_with_two_spheres(&mut rng, |s| s.iter().all(|y| y.w.abs() < 50.0));
        let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
        let events = events_of(&balls);
        let tolerance = 1e-8 * 10.0;
        for (label, y) in spheres.iter().enumerate() {
            let (label, twin) = (label as u32, spheres[1 - label]);
            let w = tolerance / 5.0;
            if sphere_moves_at_most(&events, *y, w).is_none() {
                continue;
            }
            if crate::predicates::twin_label_is_proven(&events, *y, w, twin, tolerance, label) {
                proven += 1;
                assert!(crate::predicates::labelled_sphere_in_box(own, label, *y, w).is_some(), "{balls:?}");
            }
            assert!(!crate::predicates::twin_label_is_proven(&events, *y, w, twin, tolerance, 1 - label), "{balls:?}");
        }
    }
    assert!(proven > 300, "{proven} of {} labels", 2 * pairs);
}
