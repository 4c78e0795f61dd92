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

pub(crate) struct HeightOrder {
    base: DVec3,
    normal: DVec3,
    start_height: f64,
    /// +1 when walking forward climbs, -1 when it descends.
    direction: f64,
}

impl HeightOrder {
    /// The order on the branch through `origin`, walked along `tangent`. `None` for collinear
    /// gate centres (no plane) or a tangent parallel to the plane (the branch's lowest point).
    pub fn new(gates: [DVec4; 3], origin: DVec4, tangent: DVec4) -> Option<HeightOrder> {
        let c = gates.map(|g| g.truncate());
        let normal = (c[1] - c[0]).cross(c[2] - c[0]);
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

    /// A key for the point `y` of the branch if it lies ahead of the origin: larger keys come
    /// first, as with the frame's parameter m.
    pub fn key(&self, y: DVec4) -> Option<f64> {
        let ahead = self.direction * ((y.truncate() - self.base).dot(self.normal) - self.start_height);
        predicates::is_ahead_by_height(ahead).then_some(-ahead)
    }
}
