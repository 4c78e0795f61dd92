//! Rational quadratic Bézier curves, and conic arcs written as them.
//!
//! b(u) = ((1−u)² p0 + 2 w1 u(1−u) p1 + u² p2) / ((1−u)² + 2 w1 u(1−u) + u²), u ∈ [0, 1]: the
//! standard form (end weights 1). An arc of a conic is fixed by its end points, the end tangents
//! (meeting at p1) and one more point s of the conic (paper eq. 13): with (τ0, τ1, τ2) the
//! barycentric coordinates of s in the triangle p0 p1 p2, w1 = τ1 / (2√(τ0 τ2)), up to sign. Every
//! point of the conic has τ1² = 4 w1² τ0 τ2; the arc inside the triangle (w1 > 0) has τ1 of the
//! sign of τ0, the complementary arc (w1 < 0) the other sign, so `sgn(τ0)·τ1/(2√(τ0 τ2))` names
//! the arc s lies on.

use super::conic::Conic;
use glam::DVec2;
use std::f64::consts::FRAC_PI_2;

/// Largest turning of the tangent over one arc of [`conic_arcs`] (radians).
pub const MAX_ARC_TURN: f64 = 0.9 * FRAC_PI_2;
/// End tangents closer to parallel than this |sin| of their angle do not define p1 reliably.
const PARALLEL: f64 = 1e-4;
/// End tangents within this |sin| of equal make a straight piece: the sagitta of such an arc is
/// below 1e-12 of its chord.
const STRAIGHT: f64 = 1e-12;
/// The smallest end barycentric coordinate of a point that may fix a weight.
const MIN_END_SHARE: f64 = 1e-3;
/// Deepest bisection of an arc while it turns too much.
const MAX_SPLITS: u32 = 30;

/// A rational quadratic Bézier curve in standard form: control points `p`, weights 1, `w1`, 1.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RationalBezier {
    pub p: [[f64; 3]; 3],
    pub w1: f64,
}

impl RationalBezier {
    /// The point at u ∈ [0, 1].
    pub fn point(&self, u: f64) -> [f64; 3] {
        let (b0, b1, b2) = ((1.0 - u) * (1.0 - u), 2.0 * self.w1 * u * (1.0 - u), u * u);
        let w = b0 + b1 + b2;
        std::array::from_fn(|k| (b0 * self.p[0][k] + b1 * self.p[1][k] + b2 * self.p[2][k]) / w)
    }
}

/// A planar arc: control points in a conic's plane coordinates and the middle weight.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PlaneArc {
    pub p: [DVec2; 3],
    pub w1: f64,
}

impl PlaneArc {
    pub fn in_space(self, conic: &Conic) -> RationalBezier {
        RationalBezier { p: self.p.map(|q| conic.plane_to_space(q).to_array()), w1: self.w1 }
    }
}

/// How the end tangents t0, t2 of an arc meet.
pub(crate) enum Meet {
    /// At this point.
    At(DVec2),
    /// They point the same way (an arc without turning, up to rounding): a straight piece.
    Straight,
    /// They are (nearly) opposite: p1 is at infinity or far away.
    Opposite,
}

/// The intersection of the tangent lines p0 + a t0 and p2 + b t2. Within `PARALLEL` (|sin| of
/// their angle) of opposite they count as opposite; within `STRAIGHT` of equal, as straight.
pub(crate) fn tangent_meet(p0: DVec2, t0: DVec2, p2: DVec2, t2: DVec2) -> Meet {
    let cross = t0.perp_dot(t2);
    let sin = cross.abs() / (t0.length() * t2.length());
    // A NaN (a zero tangent) counts as parallel.
    let within = |limit: f64| sin.is_nan() || sin <= limit;
    if t0.dot(t2) < 0.0 && within(PARALLEL) {
        return Meet::Opposite;
    }
    if within(STRAIGHT) {
        return Meet::Straight;
    }
    Meet::At(p0 + t0 * ((p2 - p0).perp_dot(t2) / cross))
}

/// The signed weight `sgn(τ0)·τ1/(2√(τ0 τ2))` of the conic through p0, p2 tangent to p0p1, p1p2
/// and through s: positive when s is on the arc inside the triangle. `None` when s does not
/// determine it well: near an end point (|τ0| or |τ2| below `MIN_END_SHARE`, where the relative
/// error of √(τ0 τ2) grows like ε/τ), or a degenerate triangle.
pub(crate) fn signed_weight(p: [DVec2; 3], s: DVec2) -> Option<f64> {
    let area = (p[1] - p[0]).perp_dot(p[2] - p[0]);
    let bary = |i: usize, j: usize| (p[i] - s).perp_dot(p[j] - s) / area;
    let (t0, t1, t2) = (bary(1, 2), bary(2, 0), bary(0, 1));
    let product = t0 * t2;
    if !product.is_finite() || product <= 0.0 || t0.abs().min(t2.abs()) < MIN_END_SHARE {
        return None;
    }
    Some(t0.signum() * t1 / (2.0 * product.sqrt()))
}

/// The arc of `conic` from θ0 to θ1 (|θ1 − θ0| < 2π, on the conic). Exact, from the normal form:
/// with v = (sin(θ/2), cos(θ/2)), the homogeneous point (a·D, b·D, D) = F(v, v) is a quadratic
/// form in v with polar form F(v, v') = (s c' + s' c, 2 s s', c c' + κ s s'), so letting v run
/// linearly from v0 to v1 traces the arc with homogeneous control points F(v0, v0), F(v0, v1),
/// F(v1, v1). No tangent intersection is needed, so short and nearly straight arcs stay exact.
/// Standard form: w1 = W1 / √(W0 W2) with W0, W2 = D(θ0), D(θ1) > 0. A straight line gives
/// w1 = 1 with p1 midway.
pub(crate) fn conic_arc(conic: &Conic, theta0: f64, theta1: f64) -> PlaneArc {
    let (q0, q2) = (conic.plane_point(theta0), conic.plane_point(theta1));
    if conic.is_straight() {
        return PlaneArc { p: [q0, (q0 + q2) / 2.0, q2], w1: 1.0 };
    }
    let (s0, c0) = (theta0 / 2.0).sin_cos();
    let (s1, c1) = (theta1 / 2.0).sin_cos();
    let k = conic.kappa;
    let weight = |sa: f64, ca: f64, sb: f64, cb: f64| ca * cb + k * sa * sb;
    let (w0, w1, w2) = (weight(s0, c0, s0, c0), weight(s0, c0, s1, c1), weight(s1, c1, s1, c1));
    let q1 = DVec2::new(s0 * c1 + s1 * c0, 2.0 * s0 * s1) * (conic.lambda / w1);
    PlaneArc { p: [q0, q1, q2], w1: w1 / (w0 * w2).sqrt() }
}

/// Arcs with positive weights covering `conic` from θ0 to θ1 in order, each turning at most
/// [`MAX_ARC_TURN`]. A closed conic is first cut into quarters of θ (each turning less than π,
/// so the angle between end tangents is the turning); an open one turns less than π in all.
pub(crate) fn conic_arcs(conic: &Conic, theta0: f64, theta1: f64) -> Vec<PlaneArc> {
    if conic.is_straight() {
        return vec![conic_arc(conic, theta0, theta1)];
    }
    let quarters = if conic.is_closed() { ((theta1 - theta0).abs() / FRAC_PI_2).ceil().max(1.0) as usize } else { 1 };
    let mut out = Vec::new();
    for i in 0..quarters {
        let a = theta0 + (theta1 - theta0) * i as f64 / quarters as f64;
        let b = if i + 1 == quarters { theta1 } else { theta0 + (theta1 - theta0) * (i + 1) as f64 / quarters as f64 };
        split_while_turning(conic, a, b, MAX_SPLITS, &mut out);
    }
    out
}

fn split_while_turning(conic: &Conic, a: f64, b: f64, depth: u32, out: &mut Vec<PlaneArc>) {
    let (ta, tb) = (conic.plane_tangent(a), conic.plane_tangent(b));
    let turn = ta.perp_dot(tb).atan2(ta.dot(tb)).abs();
    if turn > MAX_ARC_TURN && depth > 0 {
        let mid = 0.5 * (a + b);
        split_while_turning(conic, a, mid, depth - 1, out);
        split_while_turning(conic, mid, b, depth - 1, out);
        return;
    }
    out.push(conic_arc(conic, a, b));
}

#[cfg(test)]
mod tests {
    use super::*;
    use super::super::conic::ConicKind;
    use glam::DVec3;

    #[test]
    fn arcs_reproduce_the_conic() {
        for kappa in [3.0, 1.0, 0.2, 0.0, -0.7] {
            let c = Conic { kind: ConicKind::Ellipse, vertex: DVec3::ZERO, along: DVec3::Y, inward: DVec3::Z, lambda: 1.3, kappa };
            let (a, b) = if c.is_closed() { (0.3, 0.3 + 6.0) } else { (-0.95 * c.theta_max(), 0.9 * c.theta_max()) };
            let arcs = conic_arcs(&c, a, b);
            assert!(!arcs.is_empty());
            for arc in &arcs {
                assert!(arc.w1 > 0.0);
                let bez = arc.in_space(&c);
                for i in 0..=10 {
                    let p = DVec3::from_array(bez.point(i as f64 / 10.0));
                    let q = c.space_to_plane(p) / c.lambda;
                    let f = q.x * q.x + kappa * q.y * q.y - 2.0 * q.y;
                    assert!(f.abs() < 1e-9 * (1.0 + q.length_squared()), "κ {kappa}: {f}");
                }
            }
            assert!((DVec3::from_array(arcs[0].in_space(&c).p[0]) - c.point(a)).length() < 1e-12);
        }
    }
}
