//! Sample points of a bisector sheet, the surface equidistant from two balls.
//!
//! An edge-less face has no boundary, so it must be the whole sheet of its two balls; the
//! vertex-less stage ([`super::vertexless`]) checks these samples for closer balls.

use super::vec3::{frame, norm, sub};
use crate::ball::Ball;

/// Sample points `(p, t)` of the bisector sheet of balls `a`, `b` (points with
/// `|p − c_a| − r_a = |p − c_b| − r_b = t`): the sheet is one sheet of a hyperboloid of
/// revolution with foci `c_a`, `c_b` (a plane for equal radii). Empty when one ball contains
/// the other.
pub(super) fn sheet_samples(a: &Ball, b: &Ball, scale: f64) -> Vec<([f64; 3], f64)> {
    let axis = sub(b.center, a.center);
    let dd = norm(axis);
    let delta = a.radius - b.radius; // |p − c_a| − |p − c_b|
    if !(dd > 0.0) || !(delta.abs() < dd) {
        return Vec::new();
    }
    let u = [axis[0] / dd, axis[1] / dd, axis[2] / dd];
    let (e1, e2) = frame(u);
    // Centred at the midpoint: z²/α² − ρ²/β² = 1 with α = |δ|/2, β² = (D² − δ²)/4; the branch
    // nearer c_b when δ > 0.
    let beta2 = 0.25 * (dd * dd - delta * delta);
    let mut out = Vec::new();
    for &rf in &[0.0, 0.05, 0.2, 0.5, 1.0, 2.0, 5.0, 20.0, 100.0, 1e3, 1e4] {
        let rho = rf * scale;
        let z = 0.5 * delta * (1.0 + rho * rho / beta2).sqrt();
        let angles = if rho == 0.0 { 1 } else { 6 };
        for k in 0..angles {
            let phi = k as f64 * std::f64::consts::PI / 3.0 + 0.1;
            let (c, s) = (phi.cos() * rho, phi.sin() * rho);
            let p = [
                a.center[0] + u[0] * (0.5 * dd + z) + e1[0] * c + e2[0] * s,
                a.center[1] + u[1] * (0.5 * dd + z) + e1[1] * c + e2[1] * s,
                a.center[2] + u[2] * (0.5 * dd + z) + e1[2] * c + e2[2] * s,
            ];
            let t = 0.5 * (norm(sub(p, a.center)) - a.radius + norm(sub(p, b.center)) - b.radius);
            out.push((p, t));
        }
    }
    out
}
