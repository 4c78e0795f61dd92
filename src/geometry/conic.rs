//! A planar conic in space, in a normal form that stays well conditioned for every type.
//!
//! A conic other than a straight line is written from one of its vertices V (a point on its
//! symmetry axis) as
//!
//! ```text
//!     p = V + λ (a·A + b·U),      a² + κ b² = 2b,
//! ```
//!
//! where A is the unit tangent at V, U the unit normal pointing into the curve, λ > 0 the radius
//! of curvature at V and κ the shape (κ = 1 circle, κ > 0 ellipse, κ = 0 parabola, κ < 0 the
//! branch of a hyperbola through V). The curve is parametrised by an angle θ:
//!
//! ```text
//!     a = sin θ / D,   b = (1 − cos θ) / D,   D = cos²(θ/2) + κ sin²(θ/2),
//! ```
//!
//! i.e. tan(θ/2) = b/a. On a circle θ is the central angle; on a parabola tan(θ/2) is the slope
//! parameter. Closed conics use θ ∈ (−π, π] (2π-periodic); open ones θ ∈ (−θ_max, θ_max) with
//! tan²(θ_max/2) = −1/κ (θ_max = π for the parabola), the ends at infinity. Nothing here divides
//! by κ, so near-parabolas (huge ellipses or hyperbolas) are evaluated near their vertex without
//! cancellation, unlike a centre-based form. The distance from V is 2λ|sin(θ/2)|/D, increasing in
//! |θ| on open conics, which gives the exact parameter at which an open conic leaves a sphere
//! around V. A straight line is `V + θ·A` with θ the signed distance from V.

use glam::{DVec2, DVec3};

/// The type of an edge's point set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum ConicKind {
    /// A straight line (three equal radii).
    Line = 0,
    /// A circle (collinear gate centres).
    Circle = 1,
    Ellipse = 2,
    Parabola = 3,
    /// One branch of a hyperbola.
    Hyperbola = 4,
}

/// A conic in the normal form above (a straight line when `lambda` is infinite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conic {
    pub(crate) kind: ConicKind,
    /// The vertex V (for a line: its point in the gate-centre plane).
    pub(crate) vertex: DVec3,
    /// Unit tangent A at V: the direction of increasing θ there.
    pub(crate) along: DVec3,
    /// Unit normal U at V, towards the curve's concave side.
    pub(crate) inward: DVec3,
    /// Radius of curvature at V (infinite for a line).
    pub(crate) lambda: f64,
    /// Shape parameter κ (0 for a line, unused).
    pub(crate) kappa: f64,
}

impl Conic {
    pub fn kind(&self) -> ConicKind {
        self.kind
    }

    /// The vertex V the normal form is written from.
    pub fn vertex(&self) -> [f64; 3] {
        self.vertex.to_array()
    }

    /// The unit tangent A and the unit inward normal U at the vertex.
    pub fn axes(&self) -> ([f64; 3], [f64; 3]) {
        (self.along.to_array(), self.inward.to_array())
    }

    /// λ: the radius of curvature at the vertex (infinite for a line).
    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// κ: the shape (1 circle, > 0 ellipse, 0 parabola, < 0 hyperbola; 0 for a line).
    pub fn kappa(&self) -> f64 {
        self.kappa
    }

    /// The point at parameter θ.
    pub fn point_at(&self, theta: f64) -> [f64; 3] {
        self.point(theta).to_array()
    }

    /// A tangent vector at θ pointing towards increasing θ (not normalised).
    pub fn tangent_at(&self, theta: f64) -> [f64; 3] {
        self.tangent(theta).to_array()
    }

    /// The parameter of a point on the conic (of its projection onto the conic's plane).
    pub fn param_of_point(&self, p: [f64; 3]) -> f64 {
        self.param_of(DVec3::from_array(p))
    }

    /// Whether θ lies between θ0 and θ1 within `slack` (modulo 2π on a closed conic, where the
    /// way runs from the smaller to the larger of the two).
    pub(crate) fn param_between(&self, theta: f64, t0: f64, t1: f64, slack: f64) -> bool {
        let (lo, hi) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        if self.is_closed() {
            let shift = (theta - lo + slack).rem_euclid(std::f64::consts::TAU) - slack;
            return shift <= hi - lo + slack;
        }
        theta >= lo - slack && theta <= hi + slack
    }

    pub fn is_straight(&self) -> bool {
        self.kind == ConicKind::Line
    }

    /// Whether the conic is closed (circle or ellipse); θ is then 2π-periodic.
    pub fn is_closed(&self) -> bool {
        !self.is_straight() && self.kappa > 0.0
    }

    /// The supremum of |θ| over the conic: π for closed conics and parabolas, infinite for lines.
    pub fn theta_max(&self) -> f64 {
        if self.is_straight() {
            f64::INFINITY
        } else if self.kappa >= 0.0 {
            std::f64::consts::PI
        } else {
            2.0 * (1.0 / (-self.kappa).sqrt()).atan()
        }
    }

    /// The point at θ in the plane coordinates (along A, along U) relative to V.
    pub(crate) fn plane_point(&self, theta: f64) -> DVec2 {
        if self.is_straight() {
            return DVec2::new(theta, 0.0);
        }
        let (s, c) = (theta / 2.0).sin_cos();
        let d = c * c + self.kappa * s * s;
        DVec2::new(2.0 * s * c, 2.0 * s * s) * (self.lambda / d)
    }

    /// A tangent vector at θ, pointing towards increasing θ, in plane coordinates. Its length is
    /// not meaningful.
    pub(crate) fn plane_tangent(&self, theta: f64) -> DVec2 {
        if self.is_straight() {
            return DVec2::X;
        }
        // The gradient of a² + κb² − 2b is 2(a, κb − 1); the tangent is its left-turned copy.
        let q = self.plane_point(theta) / self.lambda;
        DVec2::new(1.0 - self.kappa * q.y, q.x)
    }

    /// Maps plane coordinates relative to V into space.
    pub(crate) fn plane_to_space(&self, q: DVec2) -> DVec3 {
        self.vertex + q.x * self.along + q.y * self.inward
    }

    /// Plane coordinates of (the projection of) a point of space.
    pub(crate) fn space_to_plane(&self, p: DVec3) -> DVec2 {
        let d = p - self.vertex;
        DVec2::new(d.dot(self.along), d.dot(self.inward))
    }

    pub(crate) fn point(&self, theta: f64) -> DVec3 {
        self.plane_to_space(self.plane_point(theta))
    }

    /// A tangent vector in space at θ (towards increasing θ; length not meaningful).
    pub(crate) fn tangent(&self, theta: f64) -> DVec3 {
        let t = self.plane_tangent(theta);
        t.x * self.along + t.y * self.inward
    }

    /// The parameter of a point on (or projected onto) the conic. Near V, b ≈ a²/2 is second
    /// order and a point there has a and b of rounding's size, so tan(θ/2) = b/a would be
    /// noise (a double sphere's vertex at V came out at θ = −1.37 where it lies at 0). There θ
    /// comes from a alone: a² + κb² = 2b with b = a·tan(θ/2) gives
    /// tan(θ/2) = a / (1 + √(1 − κa²)), the root through V. That holds on the whole of an open
    /// conic and on the half of a closed one nearer V; elsewhere on a closed conic, where the
    /// root is ill conditioned (it meets the other at the widest point), b/a is used, in
    /// (−π, π].
    pub(crate) fn param_of(&self, p: DVec3) -> f64 {
        let q = self.space_to_plane(p);
        if self.is_straight() {
            return q.x;
        }
        let (a, b) = (q.x / self.lambda, q.y / self.lambda);
        let near_vertex = !self.is_closed() || (2.0 * self.kappa * a * a <= 1.0 && self.kappa * b < 1.0);
        if near_vertex {
            return 2.0 * tan_half_from_a(a, self.kappa).atan();
        }
        if q.x == 0.0 {
            return std::f64::consts::PI;
        }
        2.0 * (q.y / q.x).atan()
    }

    /// The parameter at signed distance `nu` from V on an open conic (sign = side of θ).
    pub(crate) fn param_at_distance(&self, nu: f64) -> f64 {
        if self.is_straight() {
            return nu;
        }
        // 2λ s / (1 − (1 − κ) s²) = |ν| with s = |sin(θ/2)|, solved in the cancellation-free form.
        let r = nu.abs();
        let s = r / (self.lambda + (self.lambda * self.lambda + (1.0 - self.kappa) * r * r).sqrt());
        (2.0 * s.min(1.0).asin()).copysign(nu)
    }

    /// Signed distance from V of the point at θ (the inverse of [`Conic::param_at_distance`]).
    pub(crate) fn distance_at(&self, theta: f64) -> f64 {
        if self.is_straight() {
            return theta;
        }
        let (s, c) = (theta / 2.0).sin_cos();
        2.0 * self.lambda * s / (c * c + self.kappa * s * s)
    }
}

/// tan(θ/2) = a / (1 + √(1 − κa²)) for the point with plane coordinate a (relative to λ) on the
/// branch through V; for |a| > 1 divided through by |a|, so that a point 10¹⁶⁰ out on a
/// hyperbola does not overflow κa² into θ = 0.
fn tan_half_from_a(a: f64, kappa: f64) -> f64 {
    if a.abs() <= 1.0 {
        a / (1.0 + (1.0 - kappa * a * a).max(0.0).sqrt())
    } else {
        (1.0 / (1.0 / a.abs() + (1.0 / (a * a) - kappa).max(0.0).sqrt())).copysign(a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn conic(kappa: f64) -> Conic {
        Conic {
            kind: ConicKind::Hyperbola,
            vertex: DVec3::new(1.0, 2.0, 3.0),
            along: DVec3::Z,
            inward: DVec3::X,
            lambda: 0.7,
            kappa,
        }
    }

    #[test]
    fn points_satisfy_the_normal_form_and_invert() {
        for kappa in [2.0, 1.0, 0.3, 0.0, -0.5, -4.0] {
            let c = conic(kappa);
            let tm = c.theta_max();
            for i in 1..20 {
                let theta = -tm + 2.0 * tm * i as f64 / 20.0;
                let q = c.plane_point(theta) / c.lambda;
                assert!((q.x * q.x + kappa * q.y * q.y - 2.0 * q.y).abs() < 1e-9 * (1.0 + q.length_squared()));
                let back = c.param_of(c.point(theta));
                assert!((back - theta).abs() < 1e-9, "κ {kappa}: {theta} -> {back}");
                if !c.is_closed() {
                    let nu = c.distance_at(theta);
                    assert!((c.point(theta) - c.vertex).length() - nu.abs() < 1e-9 * (1.0 + nu.abs()));
                    assert!((c.param_at_distance(nu) - theta).abs() < 1e-9);
                }
            }
        }
    }

    #[test]
    fn a_point_at_the_vertex_with_rounding_in_both_plane_coordinates_is_at_theta_zero() {
        for kappa in [1.5, 0.3, 0.0, -0.5] {
            let c = conic(kappa);
            // Plane coordinates of a few ulps either way, as rounding leaves them at V.
            for (x, y) in [(3e-17, 2e-17), (-1e-16, 4e-17), (2e-17, -3e-17)] {
                let p = c.vertex + x * c.along + y * c.inward;
                assert!(c.param_of(p).abs() < 1e-15, "κ {kappa} ({x}, {y}): {}", c.param_of(p));
            }
        }
    }

    #[test]
    fn a_point_far_out_on_a_hyperbola_keeps_its_parameter() {
        let c = conic(-0.5);
        let tm = c.theta_max();
        for theta in [0.999 * tm, -(1.0 - 1e-9) * tm] {
            let back = c.param_of(c.point(theta));
            assert!((back - theta).abs() < 1e-9, "{theta} -> {back}");
        }
        // 10¹⁶⁰ out along the asymptote: κa² overflows, θ must still be near θ_max.
        let far = c.vertex + 1e160 * (c.along + c.inward * (1.0 / 0.5f64.sqrt()));
        assert!((c.param_of(far) - tm).abs() < 1e-6, "{}", c.param_of(far));
    }

    #[test]
    fn the_far_half_of_a_closed_conic_inverts() {
        let c = conic(0.3);
        for theta in [1.6, 2.5, 3.1, std::f64::consts::PI, -1.7, -3.0] {
            let back = c.param_of(c.point(theta));
            let turn = (back - theta).rem_euclid(std::f64::consts::TAU);
            assert!(turn.min(std::f64::consts::TAU - turn) < 1e-12, "{theta} -> {back}");
        }
    }

    #[test]
    fn tangent_matches_finite_differences() {
        for kappa in [1.5, 0.0, -2.0] {
            let c = conic(kappa);
            for theta in [-1.0, -0.2, 0.0, 0.4, 1.1] {
                let h = 1e-6;
                let fd = (c.point(theta + h) - c.point(theta - h)) / (2.0 * h);
                let t = c.tangent(theta);
                assert!(fd.cross(t).length() < 1e-6 * fd.length() * t.length(), "κ {kappa} θ {theta}");
                assert!(fd.dot(t) > 0.0);
            }
        }
    }
}
