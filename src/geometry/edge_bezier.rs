//! Edges as rational quadratic Bézier curves.
//!
//! - [`EdgeCurve::arcs`]: positive-weight arcs, each turning less than [`MAX_ARC_TURN`],
//!   covering the edge (cut at the bound) from its start to its end.
//! - [`EdgeCurve::paper_bezier`]: one curve per Segment as in the paper (section 3.2): p0, p2 the
//!   vertices, p1 where the end tangents meet (tangents from the equal-angle property), w1 from a
//!   passing point, the solution of the planar Apollonius problem of the gates (a point of the
//!   trisector in the gate-centre plane), with its sign reversed when that point is not on the
//!   segment (Lemma 3). When no passing point fixes w1 (collinear centres, where the plane is
//!   undefined, or passing points so close to an end vertex that their barycentric coordinates
//!   fix w1 poorly) the segment's point at its middle parameter is used instead; it is on the
//!   segment. The end tangents are the conic's exact ones (the equal-angle tangents of the paper's
//!   Theorem 1 are the same lines; tests check it), which are better conditioned when the gates
//!   are seen under small angles. When the end tangents are (nearly) parallel, p1 is
//!   undefined or far away: the segment is split at its middle parameter into two curves. End
//!   tangents equal to rounding (a segment too short to turn) give a straight curve, w1 = 1.
//!   The weight may be negative (a segment of an ellipse turning more than π).

use super::bezier::{conic_arcs, signed_weight, tangent_meet, Meet, RationalBezier, MAX_ARC_TURN};
use super::edge_curve::EdgeCurve;
use super::trisector::planar_apollonius_points;
use super::Resolution;
use crate::{Diagram, EdgeKind};
use glam::{DVec2, DVec3};

/// How many times a segment is halved at most while its end tangents are parallel.
const MAX_HALVINGS: u32 = 2;
/// Slack in θ when deciding whether a passing point is on the segment.
const ON_SEGMENT_SLACK: f64 = 1e-12;

impl Diagram {
    /// The paper's Bézier form of Segment edge `e` (one curve, or two when split); `None` for
    /// other kinds, a degenerate edge, or an index out of range.
    pub fn edge_bezier(&self, e: usize) -> Option<Vec<RationalBezier>> {
        self.edge_curve(e)?.paper_bezier()
    }
}

impl EdgeCurve {
    /// Positive-weight arcs covering the edge in order (see the module doc); unbounded parts cut
    /// at `res.bound`, empty when they miss it. End points that are vertices are exact.
    pub fn arcs(&self, res: &Resolution) -> Vec<RationalBezier> {
        let Some((a, b)) = self.clipped(&res.bound) else { return Vec::new() };
        let mut arcs: Vec<RationalBezier> = conic_arcs(self.conic(), a, b).into_iter().map(|arc| arc.in_space(self.conic())).collect();
        let (Some(first), Some(last)) = (arcs.first().map(|x| x.p[0]), arcs.last().map(|x| x.p[2])) else { return arcs };
        let (start, end) = self.vertex_ends();
        let (from, to) = self.range();
        let n = arcs.len();
        arcs[0].p[0] = start.filter(|_| a == from).map_or(first, |p| p.to_array());
        arcs[n - 1].p[2] = end.filter(|_| b == to).map_or(last, |p| p.to_array());
        if self.is_loop() {
            arcs[n - 1].p[2] = arcs[0].p[0];
        }
        arcs
    }

    /// See [`Diagram::edge_bezier`].
    pub fn paper_bezier(&self) -> Option<Vec<RationalBezier>> {
        if self.edge_kind() != EdgeKind::Segment {
            return None;
        }
        let (start, end) = self.vertex_ends();
        let (from, to) = self.range();
        let mut out = Vec::new();
        self.paper_piece((from, start?), (to, end?), MAX_HALVINGS, &mut out)?;
        Some(out)
    }

    /// One curve from (θ0, p0) to (θ1, p2), or two halves when the end tangents are parallel.
    fn paper_piece(&self, (t0, p0): (f64, DVec3), (t1, p2): (f64, DVec3), halvings: u32, out: &mut Vec<RationalBezier>) -> Option<()> {
        let c = self.conic();
        let (q0, q2) = (c.space_to_plane(p0), c.space_to_plane(p2));
        if c.is_straight() {
            out.push(RationalBezier { p: [p0, (p0 + p2) / 2.0, p2].map(|p| p.to_array()), w1: 1.0 });
            return Some(());
        }
        let way = (t1 - t0).signum();
        let d0 = c.plane_tangent(t0) * way;
        let d2 = c.plane_tangent(t1) * way;
        let q1 = match tangent_meet(q0, d0, q2, d2) {
            Meet::At(q1) => q1,
            Meet::Straight => {
                out.push(RationalBezier { p: [p0, (p0 + p2) / 2.0, p2].map(|p| p.to_array()), w1: 1.0 });
                return Some(());
            }
            Meet::Opposite if halvings > 0 => {
                let mid = 0.5 * (t0 + t1);
                let pm = c.point(mid);
                self.paper_piece((t0, p0), (mid, pm), halvings - 1, out)?;
                return self.paper_piece((mid, pm), (t1, p2), halvings - 1, out);
            }
            Meet::Opposite => return None,
        };
        let triangle = [q0, q1, q2];
        let w1 = self.passing_weight(triangle, t0, t1).or_else(|| signed_weight(triangle, c.plane_point(0.5 * (t0 + t1))))?;
        out.push(RationalBezier { p: [p0, c.plane_to_space(q1), p2].map(|p| p.to_array()), w1 });
        Some(())
    }

    /// w1 from the first usable planar Apollonius point, with Lemma 3's sign rule: reversed
    /// when the point is not on the piece from θ0 to θ1.
    fn passing_weight(&self, triangle: [DVec2; 3], t0: f64, t1: f64) -> Option<f64> {
        let c = self.conic();
        planar_apollonius_points(self.gates()).into_iter().find_map(|s| {
            let w = signed_weight(triangle, c.space_to_plane(s))?;
            let on_piece = c.param_between(c.param_of(s), t0, t1, ON_SEGMENT_SLACK);
            Some(if on_piece { w } else { -w })
        })
    }
}

/// The largest turning of one arc of [`EdgeCurve::arcs`] (radians).
pub const EDGE_ARC_MAX_TURN: f64 = MAX_ARC_TURN;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Ball;

    /// The trisector of a small ball between two big ones is an ellipse (see trisector.rs).
    fn ellipse_gates() -> [Ball; 3] {
        [Ball::new([-3.0, 0.0, 0.0], 2.5), Ball::new([3.0, 0.5, 0.0], 2.5), Ball::new([0.0, 0.0, 0.0], 0.3)]
    }

    fn max_off_curve(curve: &EdgeCurve, beziers: &[RationalBezier]) -> f64 {
        let g = curve.gates();
        let mut worst: f64 = 0.0;
        for b in beziers {
            for i in 0..=20 {
                let p = DVec3::from_array(b.point(i as f64 / 20.0));
                let d = g.map(|x| (p - DVec3::from_array(x.center)).length() - x.radius);
                worst = worst.max((d[0] - d[1]).abs()).max((d[0] - d[2]).abs());
                let theta = curve.conic().param_of(p);
                assert!(curve.contains_param(theta, 1e-9), "θ {theta} off {:?}", curve.range());
            }
        }
        worst
    }

    #[test]
    fn opposite_end_tangents_split_the_segment() {
        // From one vertex of the ellipse to the other: the end tangents are antiparallel.
        let curve = EdgeCurve::test_segment(ellipse_gates(), 0.0, std::f64::consts::PI);
        let beziers = curve.paper_bezier().unwrap();
        assert_eq!(beziers.len(), 2);
        assert!(max_off_curve(&curve, &beziers) < 1e-12);
    }

    #[test]
    fn long_elliptic_segments_get_negative_weights() {
        // Sweeps clearly more or clearly less than half way round (the split case is above).
        for (from, to) in [(0.3, 5.5), (-0.2, -4.9), (1.0, 2.0)] {
            let curve = EdgeCurve::test_segment(ellipse_gates(), from, to);
            let beziers = curve.paper_bezier().unwrap();
            assert_eq!(beziers.len(), 1);
            assert_eq!(beziers[0].w1 < 0.0, (to - from).abs() > std::f64::consts::PI);
            assert!(max_off_curve(&curve, &beziers) < 1e-12);
        }
    }
}
