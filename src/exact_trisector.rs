//! The shape of a trisector in the plane of its three balls' centres, decided exactly.
//!
//! A point of the plane x = c_0 + λ d_1 + μ d_2 (d_i = c_i − c_0) is on the trisector with
//! sphere radius t when |x − c_i| = t + r_i for i = 0, 1, 2. The differences of the squared
//! equations fix (λ, μ) through the Gram matrix G of d_1, d_2: G (λ, μ) = h(t), with
//! h_i(t) = (|d_i|² − (r_i − r_0)(r_i + r_0))/2 − t (r_i − r_0). With D = det G and adj G its
//! adjugate, |x − c_0|² = h(t)ᵀ adj G h(t) / D, and the last equation becomes
//!
//! ```text
//!     A t² + B t + C = 0,   A = h_tᵀ adj h_t − D,   B = 2 h_cᵀ adj h_t − 2 D r_0,
//!                           C = h_cᵀ adj h_c − D r_0²       (h = h_c + t h_t)
//! ```
//!
//! every coefficient a polynomial in the input doubles, so exact in big integers. The sign of A
//! is that of the trisector's form: an ellipse (closed) for A > 0, a hyperbola for A < 0. Every
//! branch of the trisector crosses the plane (it is symmetric about it), and a point of it is
//! valid when t + r_i >= 0 for all three balls: an ellipse lies on one nappe of a cone, so its
//! valid in-plane points decide whether it exists at all.

use std::cmp::Ordering;

use crate::ball::Ball;
use crate::exact::Dyadic;
use crate::exact_sphere::{sign_with_root, times};

/// What the exact arithmetic says of three balls' trisector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PlaneCrossing {
    /// The sign of the form: `Greater` for an ellipse, `Less` for a hyperbola, `Equal` for a
    /// parabola.
    pub form: Ordering,
    /// Whether some valid point of the trisector lies in the centres' plane.
    pub crosses: bool,
}

/// The sign of the form of the trisector of three balls given by their events (which hold the
/// balls exactly: centre and minus the radius): `Greater` for an ellipse, `Equal` for a
/// parabola. `None` as for [`plane_crossing`].
///
/// A floating-point filter answers first ([`form_by_floats`]); big integers only where it
/// cannot.
pub(crate) fn form_of_events(ev: [glam::DVec4; 3]) -> Option<Ordering> {
    if let Some(form) = form_by_floats(ev) {
        return Some(form);
    }
    let balls = ev.map(crate::minkowski::ball_of);
    plane_crossing([&balls[0], &balls[1], &balls[2]]).map(|c| c.form)
}

/// How far above their bound on rounding, relative to the sum S of the absolute values of
/// their terms, the form A and the Gram determinant D must be for [`form_by_floats`] to answer.
/// Their rounding (differences of the input doubles, then products of degree four, each term's
/// error relative to its own size) is below 50 ulp of S, about 1e-14 S.
const FORM_FILTER: f64 = 1e-12;

/// The sign of the form A (module notes) evaluated in doubles, when it and the Gram determinant
/// are clearly away from zero; `None` otherwise (collinear or nearly collinear centres, a near
/// parabola, values out of range), for the exact evaluation to decide. Edges seen from far ask
/// this of every frame (`EdgeFrame::order_by_height_if_far`): in big integers, 800 of them
/// cost 1.6 % of the instructions of a build of 20,000 random balls.
fn form_by_floats(ev: [glam::DVec4; 3]) -> Option<Ordering> {
    let c0 = ev[0].truncate();
    let (d1, d2) = (ev[1].truncate() - c0, ev[2].truncate() - c0);
    let (g11, g12, g22) = (d1.dot(d1), d1.dot(d2), d2.dot(d2));
    // h_t,i = −(r_i − r_0), and the events hold −r.
    let (h1, h2) = (ev[1].w - ev[0].w, ev[2].w - ev[0].w);
    let det = g11 * g22 - g12 * g12;
    let a = g22 * h1 * h1 - 2.0 * g12 * h1 * h2 + g11 * h2 * h2 - det;
    // |g12| <= |d1||d2|, and rounding of g12 is relative to that bound, not to g12.
    let cross = (g11 * g22).sqrt() * (h1 * h2).abs();
    let size = g22 * h1 * h1 + 2.0 * cross + g11 * h2 * h2 + 2.0 * g11 * g22;
    let in_range = size.is_finite() && size > 1e-250 && a.is_finite();
    let clear = in_range && det > FORM_FILTER * g11 * g22 && a.abs() > FORM_FILTER * size;
    clear.then(|| a.partial_cmp(&0.0).expect("finite"))
}

/// `None` for collinear centres (no plane) or non-finite input.
pub(crate) fn plane_crossing(balls: [&Ball; 3]) -> Option<PlaneCrossing> {
    let d = |x: f64| Dyadic::from_f64(x);
    let c: Vec<[Dyadic; 3]> = balls.iter().map(|b| Some([d(b.center[0])?, d(b.center[1])?, d(b.center[2])?])).collect::<Option<_>>()?;
    let r: Vec<Dyadic> = balls.iter().map(|b| d(b.radius)).collect::<Option<_>>()?;
    let diff = |i: usize| [0, 1, 2].map(|k| c[i][k].sub(&c[0][k]));
    let (d1, d2) = (diff(1), diff(2));
    let dot = |a: &[Dyadic; 3], b: &[Dyadic; 3]| (0..3).fold(Dyadic::zero(), |s, k| s.add(&a[k].mul(&b[k])));
    let (g11, g12, g22) = (dot(&d1, &d1), dot(&d1, &d2), dot(&d2, &d2));
    let det = g11.mul(&g22).sub(&g12.mul(&g12));
    if det.sign() != Ordering::Greater {
        return None;
    }
    let dr = [r[1].sub(&r[0]), r[2].sub(&r[0])];
    // h_i(t) = h_c,i + t h_t,i with h_c,i = (|d_i|² − (r_i − r_0)(r_i + r_0))/2, h_t,i = −(r_i − r_0).
    let h_c = [g11.sub(&dr[0].mul(&r[1].add(&r[0]))).half(), g22.sub(&dr[1].mul(&r[2].add(&r[0]))).half()];
    let h_t = [dr[0].neg(), dr[1].neg()];
    // uᵀ adj v = u_1 g22 v_1 − g12 (u_1 v_2 + u_2 v_1) + u_2 g11 v_2
    let adj = |u: &[Dyadic], v: &[Dyadic]| {
        u[0].mul(&g22).mul(&v[0]).sub(&g12.mul(&u[0].mul(&v[1]).add(&u[1].mul(&v[0])))).add(&u[1].mul(&g11).mul(&v[1]))
    };
    let a = adj(&h_t, &h_t).sub(&det);
    let b = adj(&h_c, &h_t).sub(&det.mul(&r[0])).add(&adj(&h_c, &h_t).sub(&det.mul(&r[0])));
    let cc = adj(&h_c, &h_c).sub(&det.mul(&r[0]).mul(&r[0]));
    Some(PlaneCrossing { form: a.sign(), crosses: has_valid_root(&a, &b, &cc, &r) })
}

/// Whether A t² + B t + C = 0 has a root t with t + r_i >= 0 for every radius.
fn has_valid_root(a: &Dyadic, b: &Dyadic, c: &Dyadic, r: &[Dyadic]) -> bool {
    if a.sign() == Ordering::Equal {
        // t = −C / B; t + r_i = (B r_i − C) / B.
        return b.sign() != Ordering::Equal && r.iter().all(|ri| times(b.sign(), b.mul(ri).sub(c).sign()) != Ordering::Less);
    }
    let four_ac = a.mul(c).add(&a.mul(c));
    let disc = b.mul(b).sub(&four_ac.add(&four_ac));
    if disc.sign() == Ordering::Less {
        return false;
    }
    // t + r_i = (−B + 2 A r_i ± √Δ) / (2A).
    [Dyadic::from_f64(1.0), Dyadic::from_f64(-1.0)].iter().flatten().any(|beta| {
        r.iter().all(|ri| {
            let alpha = b.neg().add(&a.mul(ri)).add(&a.mul(ri));
            times(a.sign(), sign_with_root(&alpha, beta, &disc)) != Ordering::Less
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_ball_between_two_big_ones_has_a_closed_trisector() {
        // The paper's "big brothers": a circle around the small ball's axis.
        let balls = [Ball::new([-3.0, 0.0, 0.0], 2.5), Ball::new([3.0, 0.0, 0.0], 2.5), Ball::new([0.0, 0.6, 0.0], 0.3)];
        let p = plane_crossing([&balls[0], &balls[1], &balls[2]]).unwrap();
        assert_eq!(p, PlaneCrossing { form: Ordering::Greater, crosses: true });
    }

    #[test]
    fn equal_balls_have_a_straight_trisector_and_collinear_ones_none() {
        // Equal radii: the line through the circumcentre, a degenerate hyperbola (form < 0).
        let balls = [Ball::new([0.0, 0.0, 0.0], 1.0), Ball::new([4.0, 0.0, 0.0], 1.0), Ball::new([0.0, 3.0, 0.0], 1.0)];
        let p = plane_crossing([&balls[0], &balls[1], &balls[2]]).unwrap();
        assert_eq!(p, PlaneCrossing { form: Ordering::Less, crosses: true });
        let line = [Ball::new([0.0, 0.0, 0.0], 1.0), Ball::new([1.0, 0.0, 0.0], 1.0), Ball::new([2.0, 0.0, 0.0], 1.0)];
        assert!(plane_crossing([&line[0], &line[1], &line[2]]).is_none());
    }

    #[test]
    fn agrees_with_floating_point_where_that_has_a_clear_margin() {
        // Random triples of overlapping and separate balls, unequal radii: the in-plane points
        // of floating point (far::in_plane_tangent_spheres) exist exactly when the exact
        // predicate says so, wherever their validity is clear by 1e-9.
        let mut rng = crate::splitmix::SplitMix(5);
        let mut unit = || rng.unit();
        let (mut compared, mut crossing) = (0, 0);
        for _ in 0..3000 {
            let b: Vec<Ball> = (0..3).map(|_| Ball::new([4.0 * unit(), 4.0 * unit(), 4.0 * unit()], 0.2 + 2.0 * unit())).collect();
            let ev = [&b[0], &b[1], &b[2]].map(crate::minkowski::event);
            let Some(exact) = plane_crossing([&b[0], &b[1], &b[2]]) else { continue };
            let points = crate::far::in_plane_tangent_spheres(ev);
            let margin = points.iter().map(|y| ev.iter().map(|e| y.w - e.w).fold(f64::INFINITY, f64::min)).fold(f64::INFINITY, f64::min);
            if !points.is_empty() && margin < 1e-9 {
                continue;
            }
            compared += 1;
            crossing += usize::from(exact.crosses);
            assert_eq!(exact.crosses, !points.is_empty(), "balls {b:?}");
            // The frame at an in-plane point says ellipse or hyperbola by the sign of κ.
            if let Some(frame) = points.first().and_then(|&y| crate::edge_frame::EdgeFrame::new(ev, y)) {
                assert_eq!(frame.is_closed(), exact.form == Ordering::Greater, "balls {b:?}");
            }
        }
        assert!(compared > 2500 && crossing > 500 && compared - crossing > 100, "{compared} compared, {crossing} crossing");
    }

    #[test]
    fn the_float_filter_agrees_with_the_exact_form_wherever_it_answers() {
        // Random triples, nearly collinear ones, near duplicates and near parabolas, at scales
        // 1e-6 to 1e6.
        let mut rng = crate::splitmix::SplitMix(11);
        let (mut answered, mut left, mut ellipses) = (0, 0, 0);
        for round in 0..6000 {
            let scale = [1e-6, 1.0, 1e6][round % 3];
            let mut b: Vec<Ball> = (0..3).map(|_| Ball::new([rng.range(0.0, 4.0), rng.range(0.0, 4.0), rng.range(0.0, 4.0)], rng.range(0.2, 2.2))).collect();
            match round / 3 % 4 {
                // The third centre nearly on the line of the first two.
                1 => {
                    let t = rng.unit();
                    let c = [0, 1, 2].map(|k| b[0].center[k] + t * (b[1].center[k] - b[0].center[k]) + rng.range(-1e-10, 1e-10));
                    b[2] = Ball::new(c, b[2].radius);
                }
                // Near duplicates of the first ball.
                2 => (1..3).for_each(|i| b[i] = Ball::new(b[0].center.map(|x| x + rng.range(-1e-12, 1e-12)), b[0].radius + rng.range(-1e-12, 1e-12))),
                // Near parabolas: centres in z = 0, each ball nearly tangent to the plane y = 0
                // (a parabola when all are), the last one off by 1e-6 to 1e-16 relative.
                3 => {
                    for ball in b.iter_mut() {
                        *ball = Ball::new([ball.center[0], ball.radius, 0.0], ball.radius);
                    }
                    let offset = 10f64.powf(-rng.range(6.0, 16.0));
                    b[2] = Ball::new([b[2].center[0], b[2].radius * (1.0 + offset), 0.0], b[2].radius);
                }
                _ => {}
            }
            let b: Vec<Ball> = b.iter().map(|x| Ball::new(x.center.map(|v| v * scale), x.radius * scale)).collect();
            let ev = [&b[0], &b[1], &b[2]].map(crate::minkowski::event);
            let exact = plane_crossing([&b[0], &b[1], &b[2]]).map(|c| c.form);
            match form_by_floats(ev) {
                Some(form) => {
                    assert_eq!(Some(form), exact, "balls {b:?}");
                    answered += 1;
                    ellipses += usize::from(form == Ordering::Greater);
                }
                None => left += 1,
            }
        }
        assert!(answered > 3500 && left > 2000 && ellipses > 1000, "{answered} answered, {left} left, {ellipses} ellipses");
    }

    #[test]
    fn nearly_internally_tangent_copies_have_no_valid_point() {
        // A fuzz case (NearDuplicates): three copies of one ball within 3e-12, each nearly inside
        // another. 80-digit arithmetic: the in-plane roots have t + r_i < 0 for some ball.
        let balls = [
            Ball::new([-4.999999976716934, -2e-12, 4.999999999999966], 1.1184306342253754),
            Ball::new([-4.999999976716934, 0.0, 5.000000000001966], 1.1184306342253754),
            Ball::new([-4.999999976716934, 0.0, 4.999999999999966], 1.1184306342273753),
        ];
        let p = plane_crossing([&balls[0], &balls[1], &balls[2]]).unwrap();
        assert_eq!(p.form, Ordering::Greater);
        assert!(!p.crosses);
    }
}
