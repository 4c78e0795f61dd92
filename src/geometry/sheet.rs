//! The bisector sheet of two balls in canonical position, as an explicit height z(x, y).
//!
//! # Derivation
//!
//! Put ball `a` at `A = (0, 0, -d)` and ball `b` at `B = (0, 0, +d)` ([`CanonicalFrame`]).
//! A point `p` is on the bisector when `|p - A| - r_a = |p - B| - r_b`, i.e.
//!
//! ```text
//!     |p - A| - |p - B| = δ,        δ = r_a - r_b.
//! ```
//!
//! This is one branch of a hyperbola of revolution with foci A and B: with `ρ² = x² + y²`,
//! squaring twice gives `z²/α² - ρ²/β² = 1` with `α = δ/2` and `β² = d² - α²` (the focal
//! property `α² + β² = d²`). A face exists only when neither ball contains the other, i.e.
//! `|δ| < 2d`, so `β² > 0`. The branch is the one on the side of the smaller ball (the points
//! nearer B when `δ > 0`), which has the sign of δ:
//!
//! ```text
//!     z(x, y) = (δ / 2) · sqrt(1 + (x² + y²) / β²)
//! ```
//!
//! defined over the whole xy-plane. For equal radii (`δ = 0`) it is the plane `z = 0`; this is
//! equation (18) of Kim, Cho & Kim (2005), simplified. `β²` is evaluated as
//! `(d - α)(d + α)` to keep its relative accuracy when `|δ|` is close to `2d`.
//!
//! Orientation: `B` lies above the sheet (`d > z(0, 0) = α`, and the sheet stays below B's
//! side), so the upward normal of the graph points from ball `a` towards ball `b`.

use super::canonical::CanonicalFrame;
use crate::Ball;

/// The bisector sheet of an ordered ball pair `(a, b)`: a canonical frame and the height
/// function over its xy-plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BisectorSheet {
    frame: CanonicalFrame,
    /// `α = (r_a - r_b) / 2`: the height of the sheet on the axis.
    alpha: f64,
    /// `β² = d² - α² > 0`.
    beta_sq: f64,
}

impl BisectorSheet {
    /// The sheet of balls `a` (at `z = -d`) and `b` (at `z = +d`); `None` when one ball
    /// contains the other (no sheet of points at equal, finite distance outside both).
    pub fn for_balls(a: &Ball, b: &Ball) -> Option<BisectorSheet> {
        let frame = CanonicalFrame::for_centres(a.center, b.center)?;
        let d = frame.half_distance();
        let alpha = 0.5 * (a.radius - b.radius);
        let beta_sq = (d - alpha.abs()) * (d + alpha.abs());
        if beta_sq.is_nan() || beta_sq <= 0.0 {
            return None;
        }
        Some(BisectorSheet {
            frame,
            alpha,
            beta_sq,
        })
    }

    pub fn frame(&self) -> &CanonicalFrame {
        &self.frame
    }

    /// The canonical height of the sheet above `(x, y)`.
    pub fn height(&self, x: f64, y: f64) -> f64 {
        self.alpha * (1.0 + (x * x + y * y) / self.beta_sq).sqrt()
    }

    /// `sqrt(1 + |∇z|²)` at canonical radius `rho`: how much longer a step on the sheet is than
    /// its projection, in the steepest (radial) direction. It grows with rho towards `d / β`.
    pub fn stretch(&self, rho: f64) -> f64 {
        let q = rho * rho / self.beta_sq;
        let slope = self.alpha.abs() * (rho / self.beta_sq) / (1.0 + q).sqrt();
        (1.0 + slope * slope).sqrt()
    }

    /// The projection of a world point to the canonical xy-plane.
    pub fn project(&self, p: [f64; 3]) -> [f64; 2] {
        let q = self.frame.to_canonical(p);
        [q[0], q[1]]
    }

    /// The canonical point of the sheet above `(x, y)`.
    pub fn lift_canonical(&self, x: f64, y: f64) -> [f64; 3] {
        [x, y, self.height(x, y)]
    }

    /// The world point of the sheet above canonical `(x, y)`.
    pub fn lift(&self, x: f64, y: f64) -> [f64; 3] {
        self.frame.to_world(self.lift_canonical(x, y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(p: [f64; 3], b: &Ball) -> f64 {
        let v = [p[0] - b.center[0], p[1] - b.center[1], p[2] - b.center[2]];
        (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - b.radius
    }

    #[test]
    fn lifted_points_are_equidistant() {
        let pairs = [
            (Ball::new([0.0, 0.0, 0.0], 1.0), Ball::new([3.0, 0.5, -1.0], 0.4)),
            (Ball::new([1.0, 2.0, 3.0], 0.2), Ball::new([1.5, 2.0, 3.1], 0.6)),
            (Ball::new([0.0, 0.0, 0.0], 1.0), Ball::new([0.0, 4.0, 0.0], 1.0)),
        ];
        for (a, b) in pairs {
            let s = BisectorSheet::for_balls(&a, &b).unwrap();
            for (x, y) in [(0.0, 0.0), (0.3, -0.2), (5.0, 7.0), (-300.0, 20.0)] {
                let p = s.lift(x, y);
                let (da, db) = (dist(p, &a), dist(p, &b));
                let scale = da.abs().max(db.abs()).max(1.0);
                assert!((da - db).abs() <= 1e-12 * scale, "{da} vs {db}");
            }
        }
    }

    #[test]
    fn contained_balls_have_no_sheet() {
        let a = Ball::new([0.0, 0.0, 0.0], 2.0);
        assert!(BisectorSheet::for_balls(&a, &Ball::new([0.5, 0.0, 0.0], 1.0)).is_none());
        assert!(BisectorSheet::for_balls(&a, &Ball::new([1.0, 0.0, 0.0], 1.0)).is_none());
        assert!(BisectorSheet::for_balls(&a, &Ball::new([1.1, 0.0, 0.0], 1.0)).is_some());
    }

    #[test]
    fn stretch_matches_finite_differences() {
        let a = Ball::new([0.0, 0.0, 0.0], 1.5);
        let b = Ball::new([2.0, 0.0, 0.0], 0.1);
        let s = BisectorSheet::for_balls(&a, &b).unwrap();
        for rho in [0.0, 0.5, 3.0, 40.0] {
            let h = 1e-6;
            let slope = (s.height(rho + h, 0.0) - s.height(rho - h, 0.0)) / (2.0 * h);
            let expect = (1.0 + slope * slope).sqrt();
            assert!((s.stretch(rho) - expect).abs() < 1e-6, "{rho}");
        }
    }
}
