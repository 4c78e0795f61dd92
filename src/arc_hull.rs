//! Affine hulls of arcs of an edge — a triangle for an arc between two points, a cone for an
//! arc running to infinity — so that the end-vertex search can skip balls on edges whose frame
//! cannot bound the arc itself (frames from far origins).
//!
//! An edge is a conic in a 2-plane of events. The arc between two points of one branch is
//! convex and turns by less than half a turn, so it lies in the triangle of its two ends and
//! the crossing of their tangent lines (the control polygon of a quadratic Bézier). The arc
//! from a point to infinity turns from the point's tangent T towards the asymptote's null
//! direction A, so it lies in the cone {y + s T + u A : s, u >= 0}. A ball of event E reaches
//! into the sphere at a point y of the edge exactly when eta(y - E, y - E) < 0; on the gates'
//! cones this equals
//!
//! ```text
//!     D(y) = 2 eta(y - G, G - E) + eta(G - E, G - E)        (G: the first gate)
//! ```
//!
//! which is affine in y, so it is non-negative on a hull exactly when it is at the hull's
//! corners and does not decrease along its rays. Written with y - G and G - E, no term is much
//! larger than what it multiplies, even when y is a sphere a million times the scene's size.

use crate::edge_frame::gate_span;
use crate::minkowski::{cross4, eta, lower};
use glam::{DVec3, DVec4};

pub(crate) struct ArcHull {
    /// The corners less the first gate, y - G, the first `corner_count` of them in use.
    offsets: [DVec4; 3],
    corner_count: usize,
    /// Directions of the rays (a cone's), the first `ray_count` of them in use.
    rays: [DVec4; 3],
    ray_count: usize,
    gate: DVec4,
    /// The largest magnitude in play: the scale of the rounding margin.
    scale: f64,
    /// A bound on how far each coordinate of a corner may be from the exact corner, when the
    /// margin of `scale` does not already cover it (see [`ArcHull::of_corners`]).
    corner_error: f64,
}

/// How much a tested ball is grown, relative to `scale`, to cover the rounding of the corners
/// (a few units in the last place of the largest coordinate, amplified by the crossing).
const MARGIN: f64 = 1e-8;

impl ArcHull {
    /// The triangle of the arc of the edge of `gates` from `a` to `b` (points on it, on one
    /// branch). `None` when the tangents are parallel (the arc is straight or degenerate).
    pub fn triangle(gates: [DVec4; 3], a: DVec4, b: DVec4) -> Option<ArcHull> {
        let plane = PlaneBasis::new(gates)?;
        let (ta, tb) = (plane.tangent_at(a)?, plane.tangent_at(b)?);
        let d = plane.coordinates(b - a);
        // a + s ta = b + u tb, in the plane's coordinates.
        let cross = |p: [f64; 2], q: [f64; 2]| p[0] * q[1] - p[1] * q[0];
        let sine = cross(ta, tb);
        if !(sine.abs() > 1e-12) {
            return None;
        }
        let s = cross(d, tb) / sine;
        let p = a + s * (ta[0] * plane.axes[0] + ta[1] * plane.axes[1]);
        let largest = [a, b, p].iter().map(|y| y.abs().max_element()).fold(0.0, f64::max);
        // The crossing moves by about the tangents' rounding times |s| / sine.
        let scale = largest + 1e-5 * (s.abs() + d[0].abs() + d[1].abs()) / sine.abs();
        let hull = ArcHull::new(&[a, p, b], &[], gates[0], scale, 0.0);
        (p.is_finite() && scale.is_finite()).then_some(hull)
    }

    /// The cone of the arc of the edge of `gates` from its point `y` to infinity, walking the
    /// way in which the height along `climb` grows (the branch is monotone in the height over
    /// the gates' plane, whose signed normal `climb` is; see `height_order.rs`). Its rays are
    /// the forward tangent and the asymptote, the null direction of the edge's plane that
    /// climbs; when that cannot be told, both null directions are rays, which only widens the
    /// cone. `None` when the plane has no null direction or the tangent's climb is unclear.
    pub fn cone(gates: [DVec4; 3], y: DVec4, climb: DVec3) -> Option<ArcHull> {
        let plane = PlaneBasis::new(gates)?;
        let [x, z] = plane.tangent_at(y)?;
        let tangent = x * plane.axes[0] + z * plane.axes[1];
        let rise = |v: DVec4| v.truncate().dot(climb) / (v.length() * climb.length());
        let tangent = match rise(tangent) {
            r if r > 1e-9 => tangent,
            r if r < -1e-9 => -tangent,
            _ => return None,
        };
        let nulls = plane.null_directions()?;
        let rays = match nulls.map(|a| rise(a) > 1e-9) {
            [true, false] => &[tangent, nulls[0]][..],
            [false, true] => &[tangent, nulls[1]][..],
            _ => &[tangent, nulls[0], nulls[1]][..],
        };
        let scale = y.abs().max_element();
        scale.is_finite().then(|| ArcHull::new(&[y], rays, gates[0], scale, 0.0))
    }

    /// A hull of up to three corners and three rays (a ray of zero is none).
    fn new(corners: &[DVec4], rays: &[DVec4], gate: DVec4, scale: f64, corner_error: f64) -> ArcHull {
        let (offsets, rays_in_use) = ([DVec4::ZERO; 3], [DVec4::ZERO; 3]);
        let mut hull =
            ArcHull { offsets, corner_count: 0, rays: rays_in_use, ray_count: 0, gate, scale, corner_error };
        for &y in corners {
            hull.offsets[hull.corner_count] = y - gate;
            hull.corner_count += 1;
        }
        for &r in rays.iter().filter(|&&r| r != DVec4::ZERO) {
            hull.rays[hull.ray_count] = r;
            hull.ray_count += 1;
        }
        hull
    }

    /// The triangle of three corners computed elsewhere (an edge frame's, which knows the
    /// crossing of the tangents), each coordinate within `corner_error` of the exact corner, for
    /// [`ArcHull::may_reach_box`] alone.
    pub fn of_corners(corners: [DVec4; 3], gate: DVec4, corner_error: f64) -> Option<ArcHull> {
        let scale = corners.iter().map(|y| y.abs().max_element()).fold(0.0, f64::max);
        let hull = ArcHull::new(&corners, &[], gate, scale, corner_error);
        (scale.is_finite() && corner_error.is_finite()).then_some(hull)
    }

    /// Whether a ball (centre, radius) may reach into a sphere of the arc: `false` only when,
    /// grown by the margin, D is non-negative at every corner and non-decreasing along every
    /// ray, hence on the whole hull.
    pub fn may_reach(&self, center: DVec3, radius: f64) -> bool {
        let radius = radius + MARGIN * (self.scale + radius + center.abs().max_element());
        let e = DVec4::new(center.x, center.y, center.z, -radius);
        let g = self.gate - e;
        let gg = eta(g, g);
        let below_at = |u: &DVec4| !(2.0 * eta(*u, g) + gg >= 0.0);
        // A ray must rise by more than a rounding allowance (rays are unit vectors).
        let falls_along = |r: &DVec4| !(eta(*r, g) >= MARGIN * (g.length() + 1.0));
        self.corners().iter().any(below_at) || self.rays().iter().any(falls_along)
    }

    /// Whether a ball centred in the box [lo, hi], of radius at most `max_radius`, may reach into
    /// a sphere of the arc: [`ArcHull::may_reach`] for all of them at once, as tight as the box.
    ///
    /// With d = G - c (c the centre) and s = G_w + ρ (ρ the radius, grown by the margin of
    /// `may_reach`), D at a corner y, with u = y - G, is
    ///
    /// ```text
    ///     D = Σ_k (d_k² + 2 u_k d_k) - (s² + 2 u_w s),
    /// ```
    ///
    /// separable: each spatial term is least over its interval where the parabola's vertex
    /// -u_k is clamped to it, and the last term, convex in s, is largest at an end of the radii.
    /// Along a ray, η(r, g) = Σ r_k d_k - r_w s is least at the box's ends. So `false` only
    /// when every ball of the box, at every radius from 0 to the grown `max_radius`, would be
    /// ruled out by `may_reach` evaluated exactly — with `BOX_SLACK` of room for the rounding
    /// of both tests, and for the corners' own error.
    pub fn may_reach_box(&self, lo: DVec3, hi: DVec3, max_radius: f64) -> bool {
        let far_corner = lo.abs().max(hi.abs()).max_element();
        let grown = max_radius + MARGIN * (self.scale + max_radius + far_corner);
        let g = self.gate.truncate();
        // Rounding these ends makes the intervals a few units in the last place narrower or
        // wider: within the slack, which is relative to the sizes below.
        let (d_lo, d_hi) = (g - hi, g - lo);
        let (s_lo, s_hi) = (self.gate.w, self.gate.w + grown);
        // Every |d_k| and |s| is within these.
        let d_size = d_lo.abs().max(d_hi.abs());
        let s_size = s_lo.abs().max(s_hi.abs());
        let g_size = d_size.element_sum() + s_size;
        // The corner's error moves D by at most 2 |δ| (|d| + |s|) summed over the coordinates.
        let error = 2.0 * self.corner_error * g_size;
        let below_at = |u: &DVec4| {
            let (u3, uw) = (u.truncate(), u.w);
            let d = (-u3).max(d_lo).min(d_hi);
            let least = (d * (d + 2.0 * u3)).element_sum() - (s_lo * (s_lo + 2.0 * uw)).max(s_hi * (s_hi + 2.0 * uw));
            // Every term is at most `size` squared.
            let size = u.abs().element_sum() + g_size;
            !(least >= BOX_SLACK * size * size + error)
        };
        // The largest |g| of a ball in the box: `may_reach` asks a ray for more rise with it.
        let g_largest = (d_size.length_squared() + s_size * s_size).sqrt() * (1.0 + BOX_SLACK);
        let falls_along = |r: &DVec4| {
            let mut least = -(r.w * s_lo).max(r.w * s_hi);
            for k in 0..3 {
                least += (r[k] * d_lo[k]).min(r[k] * d_hi[k]);
            }
            let size = r.abs().element_sum() * g_size;
            !(least >= MARGIN * (g_largest + 1.0) + BOX_SLACK * size)
        };
        self.corners().iter().any(below_at) || self.rays().iter().any(falls_along)
    }

    /// The corners less the first gate.
    fn corners(&self) -> &[DVec4] {
        &self.offsets[..self.corner_count]
    }

    fn rays(&self) -> &[DVec4] {
        &self.rays[..self.ray_count]
    }
}

/// Room [`ArcHull::may_reach_box`] leaves, relative to the squared size of the terms, for the
/// rounding of its own evaluation and of `may_reach`'s (each a few units of 1e-16) and for the
/// first gate's cone holding the corners only to within rounding: far above those, far below
/// what decides whether a box is ruled out.
const BOX_SLACK: f64 = 1e-10;

/// A Euclidean orthonormal basis of the edge's 2-plane of directions (those eta-orthogonal to
/// the gates' differences), made from the differences alone: they are exact up to one rounding
/// and as small as the scene, whatever the points of the edge.
struct PlaneBasis {
    first_gate: DVec4,
    axes: [DVec4; 2],
}

impl PlaneBasis {
    /// The plane of the edge of `gates`, from the differences [`gate_span`] takes: with two
    /// copies among the gates and the third ball far, G_1 − G_0 and G_2 − G_0 are long and
    /// nearly equal, and the plane they gave turned by 10⁻³ (an edge of a ball and two copies
    /// 10⁻¹² apart, whose cone then left out the ball that ends it 4·10⁴ Å out).
    fn new(gates: [DVec4; 3]) -> Option<PlaneBasis> {
        let (d1, d2) = gate_span(gates);
        let (l1, l2) = (lower(d1), lower(d2));
        let unit = |k: usize| DVec4::from_array(std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 }));
        let first = (0..4).map(|k| cross4(l1, l2, unit(k))).max_by(|p, q| p.length().total_cmp(&q.length()))?;
        let first = first.try_normalize()?;
        let second = cross4(l1, l2, first).try_normalize()?;
        Some(PlaneBasis { first_gate: gates[0], axes: [first, second] })
    }

    /// The unit tangent of the edge at its point `y`, in plane coordinates: the plane direction
    /// eta-orthogonal to y - G_0, so that it stays on the first gate's cone. Each coordinate is
    /// one inner product, accurate even when y is far and the tangent nearly null (the tangent
    /// from y - G_i alone cancels there).
    fn tangent_at(&self, y: DVec4) -> Option<[f64; 2]> {
        let w = y - self.first_gate;
        let t = [eta(self.axes[1], w), -eta(self.axes[0], w)];
        let n = (t[0] * t[0] + t[1] * t[1]).sqrt();
        (n > 0.0 && n.is_finite()).then(|| [t[0] / n, t[1] / n])
    }

    /// The plane's two null directions (eta(a, a) = 0), as unit vectors with a growing radius
    /// (w > 0): where the edge's spheres tend at its two ends at infinity. `None` when the plane
    /// has none or one (a closed edge, or a parabola).
    fn null_directions(&self) -> Option<[DVec4; 2]> {
        let [p, q] = self.axes;
        let (a, b, c) = (eta(p, p), eta(p, q), eta(q, q));
        // a x² + 2 b x z + c z² = 0 for the direction x p + z q.
        let disc = b * b - a * c;
        if !(disc > 0.0) {
            return None;
        }
        let root = disc.sqrt();
        let pair = if a.abs() >= c.abs() { [(-b + root, a), (-b - root, a)] } else { [(c, -b + root), (c, -b - root)] };
        let direction = |(x, z): (f64, f64)| {
            let d = (x * p + z * q).try_normalize()?;
            (d.w != 0.0).then(|| d * d.w.signum())
        };
        Some([direction(pair[0])?, direction(pair[1])?])
    }

    fn coordinates(&self, v: DVec4) -> [f64; 2] {
        [v.dot(self.axes[0]), v.dot(self.axes[1])]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edge_frame::EdgeFrame;
    use crate::minkowski::event;
    use crate::Ball;

    fn sample_edge() -> ([DVec4; 3], EdgeFrame) {
        let gates = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([3.0, 0.0, 0.0], 1.4),
            Ball::new([0.5, 2.5, 0.0], 0.7),
        ]
        .map(|b| event(&b));
        let fourth = Ball::new([1.0, 1.0, -3.0], 1.0);
        let sol = crate::tangent::solve([gates[0], gates[1], gates[2], event(&fourth)], false).unwrap();
        (gates, EdgeFrame::new(gates, sol.roots[0]).unwrap())
    }

    /// Balls just inside the spheres of the arc at many points, `depth` deep.
    fn all_kept(triangle: &ArcHull, frame: &EdgeFrame, m_a: f64, m_b: f64, depth: f64) -> bool {
        (0..=200).all(|i| {
            let y = frame.point(m_b + (m_a - m_b) * i as f64 / 200.0);
            let dir = DVec3::new(0.3, -0.5, 0.8).normalize();
            triangle.may_reach(y.truncate() + dir * (y.w + 0.2 - depth), 0.2)
        })
    }

    /// Far along a hyperbola branch, where the spheres are thousands of times the balls' size,
    /// the triangle still holds the arc, and still rules out balls away from it.
    #[test]
    fn far_arcs_are_held() {
        let (gates, frame) = sample_edge();
        let asymptote = (-frame.kappa()).max(0.0).sqrt();
        assert!(asymptote > 0.0, "the sample edge is a hyperbola");
        let (m_a, m_b) = (asymptote * (1.0 + 1e-3), asymptote * (1.0 + 1e-5));
        let (a, b) = (frame.point(m_a), frame.point(m_b));
        assert!(b.w > 1e4 && a.w > 10.0, "radii {} {}", a.w, b.w);
        let triangle = ArcHull::triangle(gates, a, b).unwrap();
        assert!(all_kept(&triangle, &frame, m_a, m_b, 1e-4));
        assert!(!triangle.may_reach(DVec3::new(0.0, 0.0, 60.0), 0.5) || !triangle.may_reach(DVec3::new(0.0, 0.0, -60.0), 0.5));
    }

    /// A box test keeps every box that holds a ball the ball test keeps, and rules out some.
    #[test]
    fn box_test_keeps_what_the_ball_test_keeps() {
        let (gates, frame) = sample_edge();
        let (a, b) = (frame.point(6.0), frame.point(0.7));
        let hulls = [ArcHull::triangle(gates, a, b).unwrap(), frame.arc_hull(0.7).unwrap()];
        let mut rng = crate::splitmix::SplitMix(5);
        let mut ruled_out = 0;
        for _ in 0..20_000 {
            let lo = DVec3::new(rng.unit(), rng.unit(), rng.unit()) * 24.0 - DVec3::splat(12.0);
            let hi = lo + DVec3::new(rng.unit(), rng.unit(), rng.unit()) * 3.0;
            let max_radius = 2.0 * rng.unit();
            for hull in &hulls {
                let kept = hull.may_reach_box(lo, hi, max_radius);
                ruled_out += usize::from(!kept);
                for _ in 0..4 {
                    let t = DVec3::new(rng.unit(), rng.unit(), rng.unit());
                    let (c, r) = (lo + (hi - lo) * t, max_radius * rng.unit());
                    assert!(kept || !hull.may_reach(c, r), "box {lo} {hi} lost ball {c} {r}");
                }
            }
        }
        assert!(ruled_out > 1000, "{ruled_out}");
    }

    /// Every point of the arc between two points of an edge is in the triangle's reach: a ball
    /// that reaches into a sphere of the arc is never ruled out.
    #[test]
    fn balls_reaching_the_arc_are_kept() {
        let (gates, frame) = sample_edge();
        let (m_a, m_b) = (6.0, 0.7);
        let (a, b) = (frame.point(m_a), frame.point(m_b));
        let triangle = ArcHull::triangle(gates, a, b).unwrap();
        assert!(all_kept(&triangle, &frame, m_a, m_b, 1e-6));
        let mut ruled_out = 0;
        // A ball far from the edge's spheres is ruled out.
        for c in [DVec3::new(40.0, 40.0, 40.0), DVec3::new(-50.0, 0.0, 0.0)] {
            if !triangle.may_reach(c, 0.5) {
                ruled_out += 1;
            }
        }
        assert_eq!(ruled_out, 2);
    }
}
