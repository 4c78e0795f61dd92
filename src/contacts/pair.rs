//! One contact face in canonical position, and the radial integrals that turn face integrals
//! into boundary integrals.
//!
//! Put ball `a` at `(0, 0, −d)` and ball `b` at `(0, 0, +d)`. Their bisector sheet is the graph
//! `z(ρ) = α·s(ρ)`, `s = sqrt(1 + ρ²/β²)`, `α = (r_a − r_b)/2`, `β² = d² − α²` (see
//! `geometry::sheet`). On the sheet the distance to both balls grows with ρ, so the part of the
//! face inside the solvent-accessible balls (distance ≤ p) projects to the disk `ρ ≤ R` with
//! `R² = (r_a + p)² − (z_c + d)²`, `z_c = ((r_a + p)² − (r_b + p)²) / (4d)` (the circle where the
//! two SAS spheres meet).
//!
//! Every quantity we need is `∫∫ φ(ρ) dx dy` over a region of the canonical plane, with φ
//! radially symmetric:
//!
//! - area: `φ = sqrt(1 + |∇z|²)`;
//! - `(x − c_a)·n dA` (n towards b): `φ = d + α/s`; `(x − c_b)·n dA` (n towards a):
//!   `φ = d − α/s`, since `z − ρ z' = α/s`.
//!
//! With `Φ(ρ) = ∫₀^ρ σ φ(σ) dσ`, the vector field `Φ(ρ)/ρ² · (x, y)` has divergence φ, so by
//! Green's theorem `∫∫ φ dx dy = ∮ Φ(ρ) dϑ = ∮ Φ(ρ)/ρ² (x dy − y dx)` along the region's
//! boundary, counter-clockwise (ϑ the polar angle). Closed forms, with `w² = β² + ρ²` and
//! `S = sqrt(β⁴ + d²ρ²)`:
//!
//! - area: `Φ = [w S − (α²β²/d) ln(d w + S)]_{ρ=0}^{ρ} / (2β)`;
//! - `Φ_a = d ρ²/2 + α β² (s − 1)`, `Φ_b = d ρ²/2 − α β² (s − 1)`.
//!
//! They are evaluated divided by ρ², in forms without cancellation at small ρ.

use crate::Ball;

/// A contact face's frame and constants.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PairFrame {
    origin: [f64; 3],
    axes: [[f64; 3]; 3],
    d: f64,
    alpha: f64,
    beta: f64,
    /// Radius (in the canonical plane) of the disk of sheet points within the probe distance.
    pub rho_max: f64,
}

impl PairFrame {
    /// `None` when the SAS balls do not meet in a circle outside both balls' containment (no
    /// contact possible) or the pair has no sheet.
    pub fn new(a: &Ball, b: &Ball, probe: f64) -> Option<PairFrame> {
        let (ca, cb) = (a.center, b.center);
        let axis = sub(cb, ca);
        let len = norm(axis);
        if !(len.is_finite() && len > 0.0) {
            return None;
        }
        let d = 0.5 * len;
        let alpha = 0.5 * (a.radius - b.radius);
        let beta_sq = (d - alpha.abs()) * (d + alpha.abs());
        if !(beta_sq > 0.0) {
            return None;
        }
        let (sa, sb) = (a.radius + probe, b.radius + probe);
        let zc = (sa - sb) * (sa + sb) / (4.0 * d);
        let rho_sq = (sa - (zc + d)) * (sa + (zc + d));
        if !(rho_sq > 0.0) {
            return None;
        }
        let z = scale(axis, 1.0 / len);
        let x = perpendicular_unit(z);
        let y = cross(z, x);
        Some(PairFrame {
            origin: scale(add(ca, cb), 0.5),
            axes: [x, y, z],
            d,
            alpha,
            beta: beta_sq.sqrt(),
            rho_max: rho_sq.sqrt(),
        })
    }

    /// Canonical (x, y) of a world point.
    #[inline]
    pub fn project(&self, p: [f64; 3]) -> [f64; 2] {
        let v = sub(p, self.origin);
        [dot(v, self.axes[0]), dot(v, self.axes[1])]
    }

    /// Canonical (x, y) of a world vector.
    #[inline]
    pub fn project_vector(&self, v: [f64; 3]) -> [f64; 2] {
        [dot(v, self.axes[0]), dot(v, self.axes[1])]
    }

    /// The world point of the sheet above canonical (x, y).
    pub fn lift(&self, x: f64, y: f64) -> [f64; 3] {
        let z = self.alpha * self.s(x * x + y * y);
        let [ax, ay, az] = self.axes;
        let mut p = self.origin;
        for k in 0..3 {
            p[k] += x * ax[k] + y * ay[k] + z * az[k];
        }
        p
    }

    /// The world direction on the sheet above the canonical direction `(u, v)` at `(x, y)`.
    pub fn lift_vector(&self, x: f64, y: f64, u: f64, v: f64) -> [f64; 3] {
        let s = self.s(x * x + y * y);
        let g = self.alpha / (self.beta * self.beta * s);
        let w = g * (x * u + y * v);
        let [ax, ay, az] = self.axes;
        [0, 1, 2].map(|k| u * ax[k] + v * ay[k] + w * az[k])
    }

    #[inline]
    fn s(&self, rho_sq: f64) -> f64 {
        (1.0 + rho_sq / (self.beta * self.beta)).sqrt()
    }

    /// `Φ(ρ)/ρ²` for [area, Φ_a, Φ_b] (see the module doc).
    #[inline]
    pub fn phi_over_rho_sq(&self, rho_sq: f64) -> [f64; 3] {
        let (d, a, b) = (self.d, self.alpha, self.beta);
        let b2 = b * b;
        let w = (b2 + rho_sq).sqrt();
        let s_big = (b2 * b2 + d * d * rho_sq).sqrt();
        // w S − β³ = ρ² (S/(w+β) + β d²/(S+β²)); (dw + S) − (dβ + β²) = ρ² q.
        let first = s_big / (w + b) + b * d * d / (s_big + b2);
        let q = d / (w + b) + d * d / (s_big + b2);
        let base = d * b + b2;
        let x = rho_sq * q / base;
        let ln_ratio = if x < 1e-8 { 1.0 - 0.5 * x } else { x.ln_1p() / x };
        let area = (first - (a * a * b2 / d) * (q / base) * ln_ratio) / (2.0 * b);
        let s = w / b;
        let cone = a / (s + 1.0);
        [area, 0.5 * d + cone, 0.5 * d - cone]
    }
}

fn perpendicular_unit(u: [f64; 3]) -> [f64; 3] {
    let helper = if u[0].abs() <= u[1].abs() && u[0].abs() <= u[2].abs() {
        [1.0, 0.0, 0.0]
    } else if u[1].abs() <= u[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let c = cross(u, helper);
    scale(c, 1.0 / norm(c))
}

#[inline]
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline]
pub(crate) fn scale(a: [f64; 3], k: f64) -> [f64; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}
#[inline]
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
#[inline]
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
#[inline]
pub(crate) fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::BisectorSheet;

    /// Φ by composite Simpson of σ·φ(σ), φ from the geometry module's sheet (area) and from
    /// the cone integrands written directly from the height function.
    fn phi_numeric(a: &Ball, b: &Ball, rho: f64) -> [f64; 3] {
        let sheet = BisectorSheet::for_balls(a, b).unwrap();
        let d = 0.5 * dist(a.center, b.center);
        let f = |s: f64| -> [f64; 3] {
            let h = 1e-6;
            let z = |r: f64| sheet.height(r, 0.0);
            let zp = (z(s + h) - z(s - h)) / (2.0 * h);
            [s * sheet.stretch(s), s * (z(s) + d - s * zp), s * (d - z(s) + s * zp)]
        };
        let n = 2000;
        let h = rho / n as f64;
        let mut acc = [0.0; 3];
        for i in 0..=n {
            let w = if i == 0 || i == n { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 };
            let v = f(i as f64 * h);
            for k in 0..3 {
                acc[k] += w * v[k] * h / 3.0;
            }
        }
        acc
    }

    #[test]
    fn radial_integrals_match_quadrature() {
        let pairs = [
            (Ball::new([0.0, 0.0, 0.0], 1.7), Ball::new([3.1, 0.4, -0.2], 1.5)),
            (Ball::new([0.0, 0.0, 0.0], 1.2), Ball::new([0.0, 2.5, 0.0], 1.9)),
            (Ball::new([1.0, 1.0, 1.0], 1.6), Ball::new([1.0, 1.0, 4.0], 1.6)),
        ];
        for (a, b) in pairs {
            let f = PairFrame::new(&a, &b, 1.4).unwrap();
            for rho in [1e-3, 0.3, 1.0, 2.5] {
                let exact = f.phi_over_rho_sq(rho * rho).map(|v| v * rho * rho);
                let num = phi_numeric(&a, &b, rho);
                for k in 0..3 {
                    let tol = 1e-7 * num[k].abs().max(1e-6);
                    assert!((exact[k] - num[k]).abs() < tol, "{k} rho {rho}: {} vs {}", exact[k], num[k]);
                }
            }
        }
    }

    #[test]
    fn disk_radius_is_at_probe_distance() {
        let a = Ball::new([0.0, 0.0, 0.0], 1.9);
        let b = Ball::new([2.0, 2.0, 0.5], 1.1);
        let f = PairFrame::new(&a, &b, 1.4).unwrap();
        let p = f.lift(f.rho_max, 0.0);
        assert!((dist(p, a.center) - a.radius - 1.4).abs() < 1e-12);
        assert!((dist(p, b.center) - b.radius - 1.4).abs() < 1e-12);
        assert!(PairFrame::new(&a, &Ball::new([7.0, 0.0, 0.0], 1.0), 1.4).is_none());
    }
}
