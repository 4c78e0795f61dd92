//! Whether three balls with collinear centres have a trisector, decided exactly.
//!
//! Such a trisector is a circle about the axis or nothing (`axis_circle.rs`), and there is no
//! plane of the centres for `exact_trisector.rs` to decide it in. Measured from ball a, with
//! v_i = c_i − c_a and ρ_i = r_i − r_a for the other two balls b and d, a point p of the circle
//! at distance D = t + r_a from c_a satisfies (p − c_a)·v_i = h_i − D ρ_i, h_i = (|v_i|² − ρ_i²)/2.
//! On one axis v_d = λ v_b, λ = P/S with S = |v_b|², P = v_b·v_d, so both equations fix D:
//!
//! ```text
//!     D Q = N,   Q = S ρ_d − P ρ_b,   N = S h_d − P h_b,
//! ```
//!
//! and the circle's radius follows from β² = D² − α², α = (h_b − D ρ_b)/|v_b| its place along
//! the axis: β² Q² S = N² S − A², A = h_b Q − N ρ_b. Every quantity is a polynomial in the
//! input doubles, so its sign is exact in big integers. The circle is a trisector when β² > 0
//! and its spheres reach every ball consistently: D + ρ_i >= 0 for the three (ρ_a = 0). A circle
//! of radius exactly 0 (three balls tangent to one sphere at one point of the axis) counts as
//! none.
//!
//! Near-duplicate copies of a ball moved along one axis or in radius have such circles, some
//! of them smaller than the rounding of the coordinates (1e-16 across, around a copy that its
//! neighbours nearly contain), where a floating-point frame has no digits left to walk them.

use std::cmp::Ordering;

use crate::ball::Ball;
use crate::exact::Dyadic;
use crate::exact_sphere::{event, sub, times, Event};

/// Whether the three balls, with collinear centres, have a trisector (a circle about their
/// axis). `None` when their centres are not collinear exactly
/// ([`crate::predicates::three_centres_are_collinear`]), when the circle is not fixed by them
/// (two concentric balls, or equations that leave D free), or for non-finite input (and in a
/// build without exact arithmetic).
pub(crate) fn axis_circle_exists(balls: [&Ball; 3]) -> Option<bool> {
    if !crate::predicates::three_centres_are_collinear(balls) {
        return None;
    }
    let a = event(balls[0])?;
    // Offsets from ball a: the centres' in the first three places, minus the radii's in the last.
    let (mut b, mut d) = (sub(&event(balls[1])?, &a), sub(&event(balls[2])?, &a));
    if dot(&b, &b).sign() == Ordering::Equal {
        std::mem::swap(&mut b, &mut d);
    }
    if dot(&b, &b).sign() == Ordering::Equal {
        return None;
    }
    let (rho_b, rho_d) = (b[3].neg(), d[3].neg());
    let (s, p) = (dot(&b, &b), dot(&b, &d));
    let h = |v: &Event| dot(v, v).sub(&v[3].mul(&v[3])).half();
    let (hb, hd) = (h(&b), h(&d));
    let q = s.mul(&rho_d).sub(&p.mul(&rho_b));
    let n = s.mul(&hd).sub(&p.mul(&hb));
    match (q.sign(), n.sign()) {
        (Ordering::Equal, Ordering::Equal) => return None,
        (Ordering::Equal, _) => return Some(false),
        _ => {}
    }
    // D + ρ >= 0, i.e. (N + ρ Q)/Q >= 0, for ρ = 0, ρ_b, ρ_d.
    let reaches = |rho: &Dyadic| times(n.add(&rho.mul(&q)).sign(), q.sign()) != Ordering::Less;
    if !(reaches(&Dyadic::zero()) && reaches(&rho_b) && reaches(&rho_d)) {
        return Some(false);
    }
    let a = hb.mul(&q).sub(&n.mul(&rho_b));
    Some(n.mul(&n).mul(&s).sub(&a.mul(&a)).sign() == Ordering::Greater)
}

/// The dot product of the centres' parts of two offsets.
fn dot(u: &Event, v: &Event) -> Dyadic {
    (1..3).fold(u[0].mul(&v[0]), |sum, k| sum.add(&u[k].mul(&v[k])))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ball(x: f64, r: f64) -> Ball {
        Ball::new([x, 0.0, 0.0], r)
    }

    /// A small ball between two big ones: the circle of spheres around the small one.
    #[test]
    fn a_small_ball_between_two_big_ones_has_a_circle() {
        let (a, b, d) = (ball(0.0, 2.0), ball(3.0, 0.5), ball(6.0, 2.0));
        assert_eq!(axis_circle_exists([&a, &b, &d]), Some(true));
        assert_eq!(axis_circle_exists([&b, &d, &a]), Some(true));
    }

    /// Three equal balls in a row: the middle one separates the outer two, and no point is
    /// equidistant from all three.
    #[test]
    fn three_equal_balls_in_a_row_have_none() {
        let (a, b, d) = (ball(0.0, 1.0), ball(1.0, 1.0), ball(2.0, 1.0));
        assert_eq!(axis_circle_exists([&a, &b, &d]), Some(false));
    }

    /// Three balls in a row, each containing the one before it would: their events are
    /// collinear, and no point is equidistant from all three.
    #[test]
    fn balls_growing_along_their_axis_have_none() {
        let (a, b, d) = (ball(0.0, 1.0), ball(1.0, 1.5), ball(2.0, 2.0));
        assert_eq!(axis_circle_exists([&a, &b, &d]), Some(false));
    }

    /// Copies of one ball moved by 1e-12 along x and in radius, as the fuzzer makes them: the
    /// circle the floating-point placement finds (`axis_circle.rs`) exists exactly too, and a
    /// copy moved the other way in radius has none.
    #[test]
    fn near_copies_along_an_axis_agree_with_the_placement() {
        let x = 0.9710716312214647;
        let r = 1.8856036719489002;
        let (a, b, d) = (ball(x, r), ball(0.9710716312224646, 1.8856036719479004), ball(0.9710716312234646, r));
        let ev = [&a, &b, &d].map(crate::minkowski::event);
        let placed = crate::axis_circle::axis_tangent_sphere(ev).is_some();
        assert_eq!(axis_circle_exists([&a, &b, &d]), Some(placed));
        assert!(placed);
    }

    /// Random balls on one axis: wherever the floating-point placement is stable (the same
    /// answer with every radius moved by a relative 1e-9 either way), the exact answer is the
    /// same.
    #[test]
    fn agrees_with_the_placement_where_that_is_stable() {
        let mut rng = crate::splitmix::SplitMix(5);
        let (mut compared, mut circles) = (0, 0);
        for _ in 0..3000 {
            let balls = [0; 3].map(|_| ball(rng.range(-3.0, 3.0), rng.range(0.0, 2.0)));
            let placed = |scale: f64| {
                let ev = balls.map(|b| crate::minkowski::event(&Ball::new(b.center, b.radius * scale)));
                crate::axis_circle::axis_tangent_sphere(ev).is_some()
            };
            let answer = placed(1.0);
            if placed(1.0 + 1e-9) != answer || placed(1.0 - 1e-9) != answer {
                continue;
            }
            compared += 1;
            circles += usize::from(answer);
            assert_eq!(axis_circle_exists([&balls[0], &balls[1], &balls[2]]), Some(answer), "{balls:?}");
        }
        assert!(compared > 2900 && circles > 100, "{compared} compared, {circles} circles");
    }

    /// Centres off one line are not this predicate's.
    #[test]
    fn centres_off_a_line_are_refused() {
        let (a, b) = (ball(0.0, 1.0), ball(1.0, 1.0));
        let d = Ball::new([2.0, 1e-300, 0.0], 1.0);
        assert_eq!(axis_circle_exists([&a, &b, &d]), None);
    }
}
