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
pub(crate) fn form_of_events(ev: [glam::DVec4; 3]) -> Option<Ordering> {
    let balls = ev.map(crate::minkowski::ball_of);
    plane_crossing([&balls[0], &balls[1], &balls[2]]).map(|c| c.form)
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
