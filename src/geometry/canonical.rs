//! The canonical position of a ball pair: a rigid motion that puts the midpoint of the two
//! centres at the origin and the centres on the z axis, the first ball at `(0, 0, -d)` and the
//! second at `(0, 0, +d)`.
//!
//! In this position the bisector sheet of the pair is a surface of revolution about the z axis
//! and a graph over the whole xy-plane (see [`super::sheet`]), so a face can be triangulated
//! in 2D and lifted (Kim, Cho & Kim 2005, section 3.3).

use glam::DVec3;

/// A proper rigid motion (rotation with determinant +1, then translation) into the canonical
/// position of a ball pair, with its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanonicalFrame {
    /// The midpoint of the two centres: the canonical origin.
    origin: DVec3,
    /// World directions of the canonical x, y and z axes; `z_axis` points from the first
    /// centre to the second and `x_axis × y_axis = z_axis`.
    x_axis: DVec3,
    y_axis: DVec3,
    z_axis: DVec3,
    /// Half the distance between the centres.
    half_distance: f64,
}

impl CanonicalFrame {
    /// The frame of the pair with centres `first` and `second`; `None` when they coincide
    /// (no axis, and then no face either: one ball contains the other).
    pub fn for_centres(first: [f64; 3], second: [f64; 3]) -> Option<CanonicalFrame> {
        let (a, b) = (DVec3::from_array(first), DVec3::from_array(second));
        let axis = b - a;
        let length = axis.length();
        // Also refuses NaN: only a positive finite length passes.
        if !(length.is_finite() && length > 0.0) {
            return None;
        }
        let z_axis = axis / length;
        let x_axis = perpendicular_unit(z_axis);
        let y_axis = z_axis.cross(x_axis);
        Some(CanonicalFrame {
            origin: 0.5 * (a + b),
            x_axis,
            y_axis,
            z_axis,
            half_distance: 0.5 * length,
        })
    }

    /// Half the distance between the two centres (`d`: the centres are at `z = ∓d`).
    pub fn half_distance(&self) -> f64 {
        self.half_distance
    }

    /// World point to canonical coordinates.
    pub fn to_canonical(&self, p: [f64; 3]) -> [f64; 3] {
        let v = DVec3::from_array(p) - self.origin;
        [v.dot(self.x_axis), v.dot(self.y_axis), v.dot(self.z_axis)]
    }

    /// Canonical coordinates back to a world point (the inverse of [`Self::to_canonical`]).
    pub fn to_world(&self, q: [f64; 3]) -> [f64; 3] {
        (self.origin + q[0] * self.x_axis + q[1] * self.y_axis + q[2] * self.z_axis).to_array()
    }
}

/// A unit vector perpendicular to the unit vector `u`, built from the world axis least
/// aligned with `u` so that the cross product is well conditioned.
fn perpendicular_unit(u: DVec3) -> DVec3 {
    let helper = if u.x.abs() <= u.y.abs() && u.x.abs() <= u.z.abs() {
        DVec3::X
    } else if u.y.abs() <= u.z.abs() {
        DVec3::Y
    } else {
        DVec3::Z
    };
    u.cross(helper).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        (DVec3::from_array(a) - DVec3::from_array(b)).length() < 1e-12
    }

    #[test]
    fn centres_go_to_the_z_axis() {
        let (a, b) = ([1.0, -2.0, 0.5], [3.0, 1.0, -1.5]);
        let f = CanonicalFrame::for_centres(a, b).unwrap();
        let d = f.half_distance();
        assert!(close(f.to_canonical(a), [0.0, 0.0, -d]));
        assert!(close(f.to_canonical(b), [0.0, 0.0, d]));
    }

    #[test]
    fn round_trip_and_orientation() {
        for (a, b) in [
            ([0.0, 0.0, 0.0], [0.0, 0.0, 2.0]),
            ([0.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
            ([0.3, 0.1, 0.2], [0.3, 5.0, 0.2]),
        ] {
            let f = CanonicalFrame::for_centres(a, b).unwrap();
            let p = [0.7, -1.9, 2.4];
            assert!(close(f.to_world(f.to_canonical(p)), p));
            // Proper rotation: the frame is right-handed, so orientation is preserved.
            assert!((f.x_axis.cross(f.y_axis) - f.z_axis).length() < 1e-15);
        }
        assert!(CanonicalFrame::for_centres([1.0; 3], [1.0; 3]).is_none());
    }
}
