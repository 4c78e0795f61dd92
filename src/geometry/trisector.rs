//! The trisector of three balls: the points equidistant from three gate balls, as an exact conic.
//!
//! Put the first gate's centre at the origin of a frame (e1, e2, N) with the three centres in
//! the plane z = 0 (N = unit((c1 − c0) × (c2 − c0)); any normal if the centres are collinear). A
//! sphere with centre p = (x, y, z) and radius t touching the gates satisfies
//! |p − c_i|² = (t + r_i)². Subtracting the first equation from the others leaves two linear
//! equations in (x, y, t) alone (paper eqs. 8–9):
//!
//! ```text
//!     a_i · (x, y) + (r_i − r_0) t = (|a_i|² − r_i² + r_0²) / 2,      i = 1, 2,
//! ```
//!
//! so (x, y, t) = y0 + α m (m: the cross product of the two rows, y0: the minimal solution) and
//! the remaining equation becomes z² + A α² + 2B α + C = 0. The curve lies in the plane spanned
//! by N and the spatial part m_xy of m, is symmetric about z = 0, and its points with z = 0 solve
//! the planar Apollonius problem of the three great circles. Equal radii give m_xy = 0: the
//! straight line through the planar solution along N. Collinear centres give m_t = 0: a circle
//! around their axis. Only spheres with t + r_i ≥ 0 (external tangency) are on the edge; t is
//! affine in α, and the valid branch of a hyperbola is the one on which t grows (the other
//! branch has t + r_i < 0 for all gates).
//!
//! The conic is handed on in the normal form of [`Conic`], written from a z = 0 point.

use super::conic::{Conic, ConicKind};
use crate::Ball;
use glam::DVec3;

/// Below this |sin| of the angle at the first centre, three centres count as collinear.
const COLLINEAR: f64 = 1e-13;
/// Below this |κ| a conic counts as a parabola; within it of 1, as a circle.
const SHAPE_TIE: f64 = 1e-12;

/// The frame of the gate-centre plane.
struct Frame {
    origin: DVec3,
    e1: DVec3,
    e2: DVec3,
    normal: DVec3,
    collinear: bool,
}

fn center(b: &Ball) -> DVec3 {
    DVec3::from_array(b.center)
}

fn frame(gates: &[Ball; 3]) -> Option<Frame> {
    let origin = center(&gates[0]);
    let (d1, d2) = (center(&gates[1]) - origin, center(&gates[2]) - origin);
    let longer = if d1.length_squared() >= d2.length_squared() { d1 } else { d2 };
    if longer.length_squared() == 0.0 {
        return None;
    }
    let e1 = longer.normalize();
    let n = d1.cross(d2);
    let collinear = n.length() <= COLLINEAR * d1.length() * d2.length();
    let normal = if collinear { e1.any_orthonormal_vector() } else { n.normalize() };
    Some(Frame { origin, e1, e2: normal.cross(e1), normal, collinear })
}

/// The reduced problem: (x, y, t) = y0 + α m with |m| = 1, m_t ≥ 0, and z² + Aα² + 2Bα + C = 0.
struct Reduced {
    y0: DVec3,
    m: DVec3,
    a: f64,
    b: f64,
    c: f64,
}

fn reduce(gates: &[Ball; 3], f: &Frame) -> Option<Reduced> {
    let r0 = gates[0].radius;
    let row = |g: &Ball| {
        let d = center(g) - f.origin;
        let dr = g.radius - r0;
        let rhs = (d.length_squared() - dr * (g.radius + r0)) / 2.0;
        (DVec3::new(d.dot(f.e1), d.dot(f.e2), dr), rhs)
    };
    let ((r1, k1), (r2, k2)) = (row(&gates[1]), row(&gates[2]));
    let m = r1.cross(r2);
    let mm = m.length_squared();
    if !mm.is_finite() || mm <= 0.0 {
        return None;
    }
    // Minimal solution of r1·y = k1, r2·y = k2: y0 = (k1 r2 − k2 r1) × m / |m|².
    let y0 = (k1 * r2 - k2 * r1).cross(m) / mm;
    let m = m / mm.sqrt();
    let m = if m.z < 0.0 { -m } else { m };
    let (xy, xy0) = (m.truncate(), y0.truncate());
    let (ms, mt) = (xy.length(), m.z);
    let lift = y0.z + r0; // t + r_0 at y0
    Some(Reduced {
        y0,
        m,
        a: (ms - mt) * (ms + mt),
        b: xy0.dot(xy) - lift * mt,
        c: (xy0.length() - lift) * (xy0.length() + lift),
    })
}

/// The point (x, y) of the reduced plane in space (z = 0).
fn in_plane(f: &Frame, x: f64, y: f64) -> DVec3 {
    f.origin + x * f.e1 + y * f.e2
}

/// The conic of points equidistant from the three gate balls, in normal form. `None` when the
/// gates are degenerate (coincident centres, dependent equations, no real point).
pub fn trisector(gates: &[Ball; 3]) -> Option<Conic> {
    let f = frame(gates)?;
    let r = reduce(gates, &f)?;
    let spatial = r.m.truncate().length();
    if spatial == 0.0 {
        // Equal radii: (x, y) is fixed and every z is reached with t + r = sqrt(|p_xy|² + z²).
        let vertex = in_plane(&f, r.y0.x, r.y0.y);
        return Some(Conic { kind: ConicKind::Line, vertex, along: f.normal, inward: f.e1, lambda: f64::INFINITY, kappa: 0.0 });
    }
    let (alpha, into) = vertex_root(&r)?;
    let disc_root = (r.b * r.b - r.a * r.c).max(0.0).sqrt();
    let shape = r.a / (spatial * spatial);
    let kind = classify(shape, f.collinear);
    // A parabola (on grid input often exactly one, A = 0) comes out of rounding with κ of
    // either sign; a κ of 10⁻¹⁶ would make it a closed ellipse reaching 10¹⁶ λ away, where the
    // tracer's exact predicates see an open edge. Only where V is the near root on the side
    // of growing spheres (B < 0, `vertex_root`): the far root of a near-parabola lies 10¹⁶ out.
    let kappa = if kind == ConicKind::Parabola && r.b < 0.0 { 0.0 } else { shape };
    let vertex = in_plane(&f, r.y0.x + alpha * r.m.x, r.y0.y + alpha * r.m.y);
    let inward = (into * (r.m.x * f.e1 + r.m.y * f.e2) / spatial).normalize();
    let lambda = disc_root / spatial;
    if !lambda.is_finite() || lambda <= 0.0 || !kappa.is_finite() || !vertex.is_finite() {
        return None;
    }
    if kappa > 0.0 && !closed_is_valid(gates, &r, alpha, into * 2.0 * lambda / (kappa * spatial)) {
        return None;
    }
    Some(Conic { kind, vertex, along: f.normal, inward, lambda, kappa })
}

/// Whether a closed trisector consists of external tangencies: t + r_i ≥ 0 at both vertices
/// (α_v and α_v + `across`), the extremes of t, which is affine in α.
fn closed_is_valid(gates: &[Ball; 3], r: &Reduced, alpha: f64, across: f64) -> bool {
    let rmin = gates.iter().map(|g| g.radius).fold(f64::INFINITY, f64::min);
    let t = |a: f64| r.y0.z + a * r.m.z;
    t(alpha).min(t(alpha + across)) + rmin >= 0.0
}

fn classify(kappa: f64, collinear: bool) -> ConicKind {
    if collinear || (kappa - 1.0).abs() <= SHAPE_TIE {
        ConicKind::Circle
    } else if kappa.abs() <= SHAPE_TIE {
        ConicKind::Parabola
    } else if kappa > 0.0 {
        ConicKind::Ellipse
    } else {
        ConicKind::Hyperbola
    }
}

/// The root α_v of Aα² + 2Bα + C = 0 to write the conic from, and the side (±1 in α) on which
/// the curve lies there. Roots by the stable formula: the near root C/q (into the curve towards
/// −sgn B) and the far root q/A (towards +sgn B). Ellipses use the near root (well conditioned
/// even for near-parabolas); hyperbolas and parabolas the root of the valid branch, on which
/// α, hence t, grows into the curve.
fn vertex_root(r: &Reduced) -> Option<(f64, f64)> {
    let disc = r.b * r.b - r.a * r.c;
    if disc.is_nan() || disc <= 0.0 {
        return None;
    }
    let sgn = if r.b >= 0.0 { 1.0 } else { -1.0 };
    let q = -(r.b + sgn * disc.sqrt());
    let near = (r.c / q, -sgn);
    if r.a > 0.0 || near.1 > 0.0 {
        return Some(near);
    }
    if r.a == 0.0 {
        return None; // a parabola opening towards shrinking spheres: no valid point
    }
    Some((q / r.a, sgn))
}

/// The centres of the circles tangent to the three great circles of the gates in their common
/// plane (the planar Apollonius problem, solved by the same reduction with z = 0), valid ones
/// (t + r_i ≥ 0) only. Empty for collinear centres, where the plane is not defined.
pub(crate) fn planar_apollonius_points(gates: &[Ball; 3]) -> Vec<DVec3> {
    let Some(f) = frame(gates).filter(|f| !f.collinear) else { return Vec::new() };
    let Some(r) = reduce(gates, &f) else { return Vec::new() };
    let rmin = gates.iter().map(|g| g.radius).fold(f64::INFINITY, f64::min);
    let roots = crate::tangent::quadratic_roots(r.a, 2.0 * r.b, r.c, false);
    roots.0[..roots.1]
        .iter()
        .filter(|&&alpha| r.y0.z + alpha * r.m.z + rmin >= 0.0)
        .map(|&alpha| in_plane(&f, r.y0.x + alpha * r.m.x, r.y0.y + alpha * r.m.y))
        .collect()
}

/// The unit tangent of the trisector at a point p on it, up to sign: the direction making equal
/// angles with the unit vectors u_i from p to the three centres (the paper's Theorem 1), i.e.
/// orthogonal to u_1 − u_0 and u_2 − u_0. `None` where it is undefined (p at a centre, or the
/// u_i dependent).
pub(crate) fn equal_angle_tangent_at(gates: &[Ball; 3], p: DVec3) -> Option<DVec3> {
    let u = gates.map(|g| (center(&g) - p).normalize_or_zero());
    let t = (u[1] - u[0]).cross(u[2] - u[0]);
    (t.length() > 0.0 && t.is_finite()).then(|| t.normalize())
}

/// The signed radius of the sphere centred at p touching the gates: the mean of |p − c_i| − r_i.
pub(crate) fn radius_at(gates: &[Ball; 3], p: DVec3) -> f64 {
    gates.iter().map(|g| (p - center(g)).length() - g.radius).sum::<f64>() / 3.0
}

/// The planar Apollonius solutions of three balls (see [`planar_apollonius_points`]): the points
/// of their trisector in the plane of their centres.
pub fn planar_apollonius(gates: &[Ball; 3]) -> Vec<[f64; 3]> {
    planar_apollonius_points(gates).into_iter().map(|p| p.to_array()).collect()
}

/// The unit tangent, up to sign, of the trisector of `gates` at its point `p`: the direction
/// making equal angles with the unit vectors from `p` to the three centres (paper, Theorem 1).
pub fn equal_angle_tangent(gates: &[Ball; 3], p: [f64; 3]) -> Option<[f64; 3]> {
    equal_angle_tangent_at(gates, DVec3::from_array(p)).map(|t| t.to_array())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spread(gates: &[Ball; 3], p: DVec3) -> f64 {
        let d = gates.map(|g| (p - center(&g)).length() - g.radius);
        d.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b)) - d.iter().fold(f64::INFINITY, |a, &b| a.min(b))
    }

    fn check_on_trisector(gates: [Ball; 3], expect: ConicKind) {
        let c = trisector(&gates).unwrap();
        assert_eq!(c.kind(), expect);
        let tm = c.theta_max().min(50.0);
        for i in 1..40 {
            let theta = -tm + 2.0 * tm * i as f64 / 40.0;
            let p = c.point(theta);
            assert!(spread(&gates, p) < 1e-9 * (1.0 + p.length()), "{expect:?} θ {theta}: {}", spread(&gates, p));
            let rmin = gates.iter().map(|g| g.radius).fold(f64::INFINITY, f64::min);
            assert!(radius_at(&gates, p) + rmin >= -1e-9, "{expect:?}: invalid branch");
        }
    }

    #[test]
    fn every_conic_type_lies_on_the_trisector() {
        let b = |x: f64, y: f64, z: f64, r: f64| Ball::new([x, y, z], r);
        check_on_trisector([b(0.0, 0.0, 0.0, 1.0), b(3.0, 0.0, 0.0, 1.0), b(0.5, 2.5, 0.0, 1.0)], ConicKind::Line);
        check_on_trisector([b(0.0, 0.0, 0.0, 1.0), b(3.0, 0.0, 0.0, 1.4), b(0.5, 2.5, 0.0, 0.7)], ConicKind::Hyperbola);
        check_on_trisector([b(-2.0, 0.0, 0.0, 1.0), b(0.0, 0.0, 0.0, 0.5), b(2.0, 0.0, 0.0, 1.0)], ConicKind::Circle);
        assert!(trisector(&[b(0.0, 0.0, 0.0, 1.0), b(2.0, 0.0, 0.0, 2.0), b(5.0, 0.0, 0.0, 1.5)]).is_none());
        check_on_trisector([b(0.0, 0.0, 0.0, 0.1), b(1.0, 0.0, 0.0, 0.9), b(0.0, 1.0, 0.0, 0.9)], ConicKind::Ellipse);
    }

    #[test]
    fn an_exact_parabola_stays_open_whatever_the_rounding_of_its_shape() {
        // A = 0 exactly for these grid balls; in doubles it comes out as 1.6e-16.
        let b = |x: f64, y: f64, z: f64, r: f64| Ball::new([x, y, z], r);
        let gates = [b(1.0, 3.0, 1.0, 2.0), b(2.0, 4.0, 1.0, 1.0), b(2.0, 5.0, 1.0, 1.0)];
        let c = trisector(&gates).unwrap();
        assert_eq!(c.kind(), ConicKind::Parabola);
        assert!(!c.is_closed());
        assert_eq!(c.theta_max(), std::f64::consts::PI);
        check_on_trisector(gates, ConicKind::Parabola);
    }

    #[test]
    fn planar_solutions_are_equidistant_and_on_the_conic() {
        let gates = [Ball::new([0.0, 0.0, 0.0], 0.1), Ball::new([1.0, 0.0, 0.0], 0.9), Ball::new([0.0, 1.0, 0.0], 0.9)];
        let points = planar_apollonius_points(&gates);
        assert_eq!(points.len(), 2);
        let c = trisector(&gates).unwrap();
        for p in points {
            assert!(spread(&gates, p) < 1e-12);
            assert!((c.point(c.param_of(p)) - p).length() < 1e-12);
        }
    }
}
