//! Circles on the sphere of directions: the great circle a seed rotates along, and the circle
//! h_x = h_y on which two balls tie, along which every arc of the spherical diagram runs; with
//! [`ahead`], the angle travelled along one.

use std::f64::consts::TAU;

use glam::DVec3;

use super::ball_set::BallSet;

/// A circle {n·u = δ} on the sphere of directions, n(θ) = δu + s (cos θ e1 + sin θ e2). Angles
/// are kept as unit (cos, sin) pairs so that the scans need no trigonometric functions.
#[derive(Clone, Copy)]
pub(super) struct Circle {
    pub(super) u: DVec3,
    pub(super) delta: f64,
    pub(super) s: f64,
    pub(super) e1: DVec3,
    pub(super) e2: DVec3,
}

impl Circle {
    /// The great circle through n0 heading towards t (both unit, t ⊥ n0).
    pub(super) fn great(n0: DVec3, t: DVec3) -> Self {
        Circle { u: n0.cross(t), delta: 0.0, s: 1.0, e1: n0, e2: t }
    }

    /// The circle h_x = h_y, with x's side n·u ≥ δ: u = (c_x − c_y)/|c_x − c_y|,
    /// δ = (r_y − r_x)/|c_x − c_y|.
    pub(super) fn pair(set: &BallSet, x: usize, y: usize) -> Option<Self> {
        let d = set.c(x) - set.c(y);
        let len = d.length();
        if len <= 0.0 {
            return None;
        }
        let u = d / len;
        let delta = (set.r[y] - set.r[x]) / len;
        let s2 = 1.0 - delta * delta;
        if s2 <= 0.0 {
            return None; // one ball contains the other: the pair never ties
        }
        let e1 = u.any_orthonormal_vector();
        Some(Circle { u, delta, s: s2.sqrt(), e1, e2: u.cross(e1) })
    }

    pub(super) fn angle(&self, n: DVec3) -> (f64, f64) {
        let (x, y) = (n.dot(self.e1), n.dot(self.e2));
        let l = x.hypot(y);
        (x / l, y / l)
    }

    pub(super) fn point(&self, (cos, sin): (f64, f64)) -> DVec3 {
        (self.delta * self.u + self.s * (cos * self.e1 + sin * self.e2)).normalize()
    }

    /// h_k − h_base along the circle is A cos θ + B sin θ − C.
    fn tie(&self, set: &BallSet, base: usize, k: usize) -> (f64, f64, f64) {
        let g = set.c(k) - set.c(base);
        (self.s * g.dot(self.e1), self.s * g.dot(self.e2), set.r[base] - set.r[k] - self.delta * g.dot(self.u))
    }

    /// The direction (±1) in which the circle leaves a vertex at `start` with `z` falling behind.
    pub(super) fn away_from(&self, set: &BallSet, base: usize, z: usize, start: (f64, f64)) -> f64 {
        let (a, b, _) = self.tie(set, base, z);
        if b * start.0 - a * start.1 > 0.0 { -1.0 } else { 1.0 }
    }
}

/// The angle in [0, 2π) from `start` to `p` travelling in direction `dir`.
pub(super) fn ahead(start: (f64, f64), dir: f64, p: (f64, f64)) -> f64 {
    (dir * (p.1 * start.0 - p.0 * start.1)).atan2(p.0 * start.0 + p.1 * start.1).rem_euclid(TAU)
}
