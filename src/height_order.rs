//! Order along an unbounded edge by height over the plane of its gate centres, for edge frames
//! whose origin is far out.
//!
//! The three gates' trisector is symmetric about the plane of their centres, and each unbounded
//! branch (hyperbola, parabola or line) crosses it once: with the gates' centres in z = 0, the
//! centres of the tangent spheres satisfy (x, y) = A + B t and z² = q(t), and on the valid branch
//! t is an increasing function of z² on each side, so the height z is monotone along the branch.
//! Unlike the rational parameter of [`crate::edge_frame::EdgeFrame`], the height of a point is
//! computed from its own coordinates, as accurately far out as near the balls.

use crate::predicates;
use glam::{DVec3, DVec4};

/// Which way a far frame walks.
#[derive(Clone, Copy, Debug)]
pub(crate) enum FarWalk {
    /// Away from the start vertex's fourth ball (its event): ahead, the gates are closer.
    /// `twin` is the other tangent sphere of the start vertex's four balls, if there is one:
    /// the second point where that ball's cone meets the edge.
    Leaving { start: DVec4, twin: Option<DVec4> },
    /// Towards the balls, from a far point of an unbounded edge.
    Inward,
}

#[derive(Clone)]
pub(crate) struct HeightOrder {
    base: DVec3,
    normal: DVec3,
    start_height: f64,
    /// +1 when walking forward climbs, -1 when it descends.
    direction: f64,
}

/// How much farther the start ball is from the sphere `apex` (tangent to the gates) than the
/// gates, where the start ball is a near duplicate of one of them: the start vertex lies on the
/// two copies' bisector, both are within rounding of the apex's sphere, and only their offset
/// tells which is farther ([`crate::near_duplicates::twin_side`]): its sign, ±1. `None` when
/// the start ball is no gate's copy, or when even that does not tell.
fn gap_beside_gate_copy(gates: [DVec4; 3], start: DVec4, apex: DVec4) -> Option<f64> {
    let span = apex - start;
    let gate = gates.into_iter().find(|&g| g != start && crate::minkowski::near_duplicates(start - g, span))?;
    let farther = crate::near_duplicates::twin_side(start, gate, apex)? == std::cmp::Ordering::Less;
    Some(if farther { 1.0 } else { -1.0 })
}

/// The normal of the plane through three centres, unnormalised: (c₁ − c₀) × (c₂ − c₁), which
/// equals (c₂ − c₁) × (c₀ − c₂) and (c₀ − c₂) × (c₁ − c₀), taken with the shortest side as a
/// factor. Two of the centres can be copies 10⁻¹⁶ apart, whose difference subtracts exactly
/// while the two long sides each carry a rounding as large as the short one: their cross
/// product (c₁ − c₀) × (c₂ − c₀) was rounding, and ordered an edge by heights over a plane
/// turned at random.
fn plane_normal(c: [DVec3; 3]) -> DVec3 {
    let sides = [c[1] - c[0], c[2] - c[1], c[0] - c[2]];
    let shortest = (0..3).min_by(|&i, &j| sides[i].length_squared().total_cmp(&sides[j].length_squared())).unwrap_or(0);
    sides[shortest].cross(sides[(shortest + 1) % 3])
}

impl HeightOrder {
    /// The order on the branch through `origin`, walked along `tangent`. `None` for collinear
    /// gate centres (no plane) or a tangent parallel to the plane (the branch's lowest point).
    pub fn new(gates: [DVec4; 3], origin: DVec4, tangent: DVec4) -> Option<HeightOrder> {
        let c = gates.map(|g| g.truncate());
        let normal = plane_normal(c);
        if !(normal.length() > 0.0) {
            return None;
        }
        let normal = normal.normalize();
        let base = (c[0] + c[1] + c[2]) / 3.0;
        let climb = tangent.truncate().dot(normal);
        if climb == 0.0 || !climb.is_finite() {
            return None;
        }
        let start_height = (origin.truncate() - base).dot(normal);
        Some(HeightOrder { base, normal, start_height, direction: climb.signum() })
    }

    /// The order on the branch through a far `origin`, walking as `walk` says. The direction is
    /// read at the branch's crossing of the gates' plane (the planar Apollonius sphere), which
    /// lies near the balls: walking towards it is inward, and it is ahead when leaving a start
    /// ball exactly if that ball is farther from it than the gates — the start ball's cone meets
    /// the branch at the origin and at the twin only, so that sign holds from the origin up to
    /// the twin, and flips beyond it. `None` when the crossing or the sign cannot be told.
    pub fn walking(gates: [DVec4; 3], origin: DVec4, walk: FarWalk) -> Option<HeightOrder> {
        let crossings = crate::far::in_plane_tangent_spheres(gates);
        let [apex] = crossings[..] else { return None };
        let mut order = HeightOrder::new(gates, origin, apex - origin)?;
        if let FarWalk::Leaving { start, twin } = walk {
            let d = apex.truncate() - start.truncate();
            let mut gap = d.length() + start.w - apex.w;
            let tolerance = 1e-9 * (d.length() + apex.w.abs());
            if gap.abs() <= tolerance || !gap.is_finite() {
                gap = gap_beside_gate_copy(gates, start, apex)?;
            }
            let twin_before_apex = match twin {
                Some(y) => {
                    let (to_twin, to_apex) = (order.key(y), order.key(apex));
                    matches!((to_twin, to_apex), (Some(a), Some(b)) if a > b)
                }
                None => false,
            };
            if predicates::is_future(gap) == twin_before_apex {
                order.direction = -order.direction;
            }
        }
        Some(order)
    }

    /// The gates' plane normal, pointing the way the height grows when walking forward.
    pub fn climb(&self) -> DVec3 {
        self.normal * self.direction
    }

    /// Walks the other way.
    pub fn reverse(&mut self) {
        self.direction = -self.direction;
    }

    /// A key for the point `y` of the branch if it lies ahead of the origin: larger keys come
    /// first, as with the frame's parameter m.
    pub fn key(&self, y: DVec4) -> Option<f64> {
        let ahead = self.direction * ((y.truncate() - self.base).dot(self.normal) - self.start_height);
        predicates::is_ahead_by_height(ahead).then_some(-ahead)
    }
}
