//! A triangle of events that holds the arc of an edge between two of its points, so that the
//! end-vertex search can skip balls on edges whose frame cannot bound the arc itself.
//!
//! An edge is a conic in a 2-plane of events, and the arc between two of its points on one
//! branch is convex and turns by less than half a turn, so it lies in the triangle of its two
//! ends and the crossing of their tangent lines (the control polygon of a quadratic Bézier).
//! A ball of event E reaches into the sphere at a point y of the edge exactly when
//! eta(y - E, y - E) < 0; on the gates' cones this equals
//!
//! ```text
//!     D(y) = 2 eta(y - G, G - E) + eta(G - E, G - E)        (G: the first gate)
//! ```
//!
//! which is affine in y, so its least value over the triangle, and hence over the arc, is at a
//! corner. Written with y - G and G - E, no term is much larger than what it multiplies, even
//! when y is a sphere a million times the size of the scene: that is why frames from far
//! origins use this bound (their own parameters keep too few digits near the balls).

use crate::minkowski::{cross4, eta, lower};
use glam::{DVec3, DVec4};

pub(crate) struct ArcTriangle {
    corners: [DVec4; 3],
    gate: DVec4,
    /// The largest magnitude in play: the scale of the rounding margin.
    scale: f64,
}

/// How much a tested ball is grown, relative to `scale`, to cover the rounding of the corners
/// (a few units in the last place of the largest coordinate, amplified by the crossing).
const MARGIN: f64 = 1e-8;

impl ArcTriangle {
    /// The triangle of the arc of the edge of `gates` from `a` to `b` (points on it, on one
    /// branch). `None` when the tangents are parallel or do not cross cleanly.
    pub fn new(gates: [DVec4; 3], a: DVec4, b: DVec4) -> Option<ArcTriangle> {
        let (ta, tb) = (tangent_at(gates, a)?, tangent_at(gates, b)?);
        // Least squares for a + s ta = b + u tb.
        let d = b - a;
        let (aa, ab, bb) = (ta.dot(ta), ta.dot(tb), tb.dot(tb));
        let (da, db) = (d.dot(ta), d.dot(tb));
        let det = aa * bb - ab * ab;
        if !(det > 1e-12 * aa * bb) {
            return None;
        }
        let s = (da * bb - db * ab) / det;
        let u = (da * ab - db * aa) / det;
        let p = a + s * ta;
        let scale = [a, b, p].iter().map(|y| y.abs().max_element()).fold(0.0, f64::max);
        let residual = (p - (b + u * tb)).length();
        if !(p.is_finite() && residual <= 1e-9 * (scale + d.length())) {
            return None;
        }
        Some(ArcTriangle { corners: [a, p, b], gate: gates[0], scale })
    }

    /// Whether a ball (centre, radius) may reach into a sphere of the arc: `false` only when it
    /// is outside every sphere of the triangle's corners' affine span, with a margin.
    pub fn may_reach(&self, center: DVec3, radius: f64) -> bool {
        let radius = radius + MARGIN * (self.scale + radius + center.abs().max_element());
        let e = DVec4::new(center.x, center.y, center.z, -radius);
        let g = self.gate - e;
        let gg = eta(g, g);
        self.corners.iter().any(|&y| !(2.0 * eta(y - self.gate, g) + gg >= 0.0))
    }
}

/// The direction of the edge at `y`, from the gates' differences (exact up to one rounding)
/// rather than from y - G_i, which cancel when y is far.
fn tangent_at(gates: [DVec4; 3], y: DVec4) -> Option<DVec4> {
    let t = cross4(lower(gates[0] - y), lower(gates[1] - gates[0]), lower(gates[2] - gates[0]));
    (t.length() > 0.0 && t.is_finite()).then(|| t / t.length())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edge_frame::EdgeFrame;
    use crate::minkowski::event;
    use crate::Ball;

    /// Every point of the arc between two points of an edge is in the triangle's reach: a ball
    /// that reaches into a sphere of the arc is never ruled out.
    #[test]
    fn balls_reaching_the_arc_are_kept() {
        let gates = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([3.0, 0.0, 0.0], 1.4),
            Ball::new([0.5, 2.5, 0.0], 0.7),
        ]
        .map(|b| event(&b));
        let fourth = Ball::new([1.0, 1.0, -3.0], 1.0);
        let sol = crate::tangent::solve([gates[0], gates[1], gates[2], event(&fourth)], false).unwrap();
        let frame = EdgeFrame::new(gates, sol.roots[0]).unwrap();
        let (m_a, m_b) = (6.0, 0.7);
        let (a, b) = (frame.point(m_a), frame.point(m_b));
        let triangle = ArcTriangle::new(gates, a, b).unwrap();
        let mut ruled_out = 0;
        for i in 0..=200 {
            let m = m_b + (m_a - m_b) * i as f64 / 200.0;
            let y = frame.point(m);
            // A small ball just inside this sphere's boundary reaches it.
            let dir = DVec3::new(0.3, -0.5, 0.8).normalize();
            let c = y.truncate() + dir * (y.w + 0.2 - 1e-6);
            assert!(triangle.may_reach(c, 0.2), "m = {m}");
        }
        // A ball far from the edge's spheres is ruled out.
        for c in [DVec3::new(40.0, 40.0, 40.0), DVec3::new(-50.0, 0.0, 0.0)] {
            if !triangle.may_reach(c, 0.5) {
                ruled_out += 1;
            }
        }
        assert_eq!(ruled_out, 2);
    }
}
