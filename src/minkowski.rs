//! Balls as events in Minkowski space R^{3,1}.
//!
//! A ball (c, r) becomes the event E = (c, -r). A sphere with centre p and signed radius t is
//! tangent to the ball exactly when the event y = (p, t) lies on the future light cone of E:
//! |p - c| = t + r. So a Voronoi vertex is a point on four future cones, an edge a curve on three,
//! and the inner product eta(a, b) = a.x b.x + a.y b.y + a.z b.z - a.w b.w turns every tangency
//! condition into a quadratic, and every difference of two of them into a linear equation.

use crate::ball::Ball;
use glam::DVec4;

/// The event of a ball: its centre, and minus its radius as time.
pub(crate) fn event(b: &Ball) -> DVec4 {
    DVec4::new(b.center[0], b.center[1], b.center[2], -b.radius)
}

/// The ball of an event (the inverse of [`event`], exact): for the exact predicates, which work
/// on balls.
pub(crate) fn ball_of(e: DVec4) -> Ball {
    Ball::new([e.x, e.y, e.z], -e.w)
}

/// The Minkowski inner product with signature (+, +, +, -).
#[inline]
pub(crate) fn eta(a: DVec4, b: DVec4) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z - a.w * b.w
}

/// `eta(v, .)` as a Euclidean covector: `lower(v).dot(u) == eta(v, u)`.
#[inline]
pub(crate) fn lower(v: DVec4) -> DVec4 {
    DVec4::new(v.x, v.y, v.z, -v.w)
}

/// Whether two events `gap` apart, with `span` the distance to the other events of a
/// construction, are near duplicates (balls within a millionth of the construction's size of
/// each other). Their difference should then be taken from the two events directly, where
/// close doubles subtract exactly: as the difference of two long differences it would keep
/// only the digits those share. The threshold only picks a formulation; no decision uses it.
pub(crate) fn near_duplicates(gap: DVec4, span: DVec4) -> bool {
    gap.length_squared() < NEAR_DUPLICATE * NEAR_DUPLICATE * span.length_squared()
}

/// Near duplicates are within this fraction of the size of what they are part of.
pub(crate) const NEAR_DUPLICATE: f64 = 1e-6;

/// The generalised cross product: the vector n with `n.dot(x) == det[a; b; c; x]` for all x,
/// hence Euclidean-orthogonal to a, b and c, and zero exactly when they are dependent.
pub(crate) fn cross4(a: DVec4, b: DVec4, c: DVec4) -> DVec4 {
    let det3 = |p: [f64; 3], q: [f64; 3], r: [f64; 3]| {
        p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
            + p[2] * (q[0] * r[1] - q[1] * r[0])
    };
    let drop = |v: DVec4, k: usize| -> [f64; 3] {
        let a = v.to_array();
        let mut out = [0.0; 3];
        let mut j = 0;
        for (i, x) in a.iter().enumerate() {
            if i != k {
                out[j] = *x;
                j += 1;
            }
        }
        out
    };
    let minor = |k: usize| det3(drop(a, k), drop(b, k), drop(c, k));
    DVec4::new(-minor(0), minor(1), -minor(2), minor(3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross4_is_orthogonal_and_matches_determinant() {
        let a = DVec4::new(1.0, 2.0, -1.0, 0.5);
        let b = DVec4::new(0.3, -1.0, 2.0, 1.0);
        let c = DVec4::new(-2.0, 0.1, 0.7, 3.0);
        let n = cross4(a, b, c);
        for v in [a, b, c] {
            assert!(n.dot(v).abs() < 1e-12);
        }
        // det[a; b; c; e_w] is the minor of the first three columns.
        let e = DVec4::new(0.0, 0.0, 0.0, 1.0);
        let m = [[1.0, 2.0, -1.0], [0.3, -1.0, 2.0], [-2.0, 0.1, 0.7]];
        let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        assert!((n.dot(e) - det).abs() < 1e-12);
    }

    #[test]
    fn tangency_is_a_null_future_separation() {
        let ball = Ball::new([1.0, 2.0, 3.0], 0.5);
        // A sphere of radius 1.5 centred 2 away from the ball's centre touches it.
        let y = DVec4::new(3.0, 2.0, 3.0, 1.5);
        let d = y - event(&ball);
        assert!(eta(d, d).abs() < 1e-12 && d.w > 0.0);
        assert_eq!(lower(d).dot(d), eta(d, d));
    }
}
