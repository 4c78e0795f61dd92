//! The part of a Voronoi edge within the probe distance of its gates, and quadrature nodes
//! on it.
//!
//! The radius along an edge (the common distance to its three gates) takes each value at most
//! twice: the points at distance t from three balls with non-collinear centres are the (at most
//! two) common points of three spheres, mirror images in the gates' centre plane. So the
//! radius is monotone between the conic's points in that plane, which are θ = 0 and, on a
//! closed conic, θ = π (see `geometry::conic`). On each monotone piece the part with
//! radius ≤ p is one interval, found by a safeguarded secant (Illinois) root search.
//! (Collinear centres give a circle of constant radius, handled by the same code: no root.)

use std::f64::consts::PI;

use super::pair::{add, norm, scale, sub};
use crate::geometry::{Bound, Conic, EdgeCurve};

/// Point and derivative d/dθ of the conic normal form `V + λ(a·A + b·U)`.
pub(crate) struct ConicEval {
    vertex: [f64; 3],
    along: [f64; 3],
    inward: [f64; 3],
    lambda: f64,
    kappa: f64,
    straight: bool,
}

impl ConicEval {
    pub fn new(c: &Conic) -> ConicEval {
        let (along, inward) = c.axes();
        ConicEval {
            vertex: c.vertex(),
            along,
            inward,
            lambda: c.lambda(),
            kappa: c.kappa(),
            straight: c.is_straight(),
        }
    }

    pub fn point(&self, theta: f64) -> [f64; 3] {
        if self.straight {
            return add(self.vertex, scale(self.along, theta));
        }
        let (s, c) = (0.5 * theta).sin_cos();
        let dd = c * c + self.kappa * s * s;
        let (a, b) = (2.0 * s * c / dd, 2.0 * s * s / dd);
        add(self.vertex, add(scale(self.along, self.lambda * a), scale(self.inward, self.lambda * b)))
    }

    pub fn derivative(&self, theta: f64) -> [f64; 3] {
        if self.straight {
            return self.along;
        }
        let (s, c) = (0.5 * theta).sin_cos();
        let dd = c * c + self.kappa * s * s;
        let ddd = s * c * (self.kappa - 1.0);
        let da = ((c * c - s * s) * dd - 2.0 * s * c * ddd) / (dd * dd);
        let db = (2.0 * s * c * dd - 2.0 * s * s * ddd) / (dd * dd);
        add(scale(self.along, self.lambda * da), scale(self.inward, self.lambda * db))
    }
}

/// A quadrature node on an edge: point, dp/dθ times the weight (signed by the direction).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Node {
    pub point: [f64; 3],
    pub weighted_tangent: [f64; 3],
}

/// A point where the edge crosses radius p; `leaving`: the radius grows there in the edge's
/// direction.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Crossing {
    pub point: [f64; 3],
    pub leaving: bool,
}

const GAUSS_X: [f64; 5] = [-0.906_179_845_938_664, -0.538_469_310_105_683_1, 0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664];
const GAUSS_W: [f64; 5] = [0.236_926_885_056_189_1, 0.478_628_670_499_366_5, 0.568_888_888_888_888_9, 0.478_628_670_499_366_5, 0.236_926_885_056_189_1];

/// The nodes and crossings of the part of `curve` with radius ≤ `probe`; pieces of the conic
/// longer than `max_len` (or turning more than π/8) get their own 5-point Gauss rule.
pub(crate) fn near_part(curve: &EdgeCurve, probe: f64, max_len: f64, nodes: &mut Vec<Node>, crossings: &mut Vec<Crossing>) {
    nodes.clear();
    crossings.clear();
    let g0 = curve.gates()[0];
    let bound = Bound { center: g0.center, radius: g0.radius + probe + 1e-3 * (1.0 + probe) };
    let Some((u0, u1)) = curve.clipped(&bound) else { return };
    if !(u0.is_finite() && u1.is_finite()) {
        return;
    }
    let conic = ConicEval::new(curve.conic());
    let radius = |t: f64| curve.radius_at(conic.point(t)) - probe;
    // Critical parameters strictly inside, in the edge's direction.
    let (lo, hi) = (u0.min(u1), u0.max(u1));
    let mut params = vec![u0];
    let closed = curve.conic().is_closed();
    let (k_lo, k_hi) = ((lo / PI).floor() as i64, (hi / PI).ceil() as i64);
    let mut inner: Vec<f64> = (k_lo..=k_hi)
        .filter(|&k| closed || k == 0)
        .map(|k| k as f64 * PI)
        .filter(|&t| t > lo && t < hi)
        .collect();
    if u1 < u0 {
        inner.reverse();
    }
    params.extend(inner);
    params.push(u1);
    let mut f_prev = radius(params[0]);
    for w in params.windows(2) {
        let (s0, s1) = (w[0], w[1]);
        let f1 = radius(s1);
        let f0 = f_prev;
        f_prev = f1;
        let (v0, v1) = match (f0 <= 0.0, f1 <= 0.0) {
            (false, false) => continue,
            (true, true) => (s0, s1),
            (true, false) => {
                let t = root(&radius, s0, f0, s1, f1);
                crossings.push(Crossing { point: conic.point(t), leaving: true });
                (s0, t)
            }
            (false, true) => {
                let t = root(&radius, s0, f0, s1, f1);
                crossings.push(Crossing { point: conic.point(t), leaving: false });
                (t, s1)
            }
        };
        add_nodes(&conic, v0, v1, max_len, nodes);
    }
}

fn add_nodes(conic: &ConicEval, v0: f64, v1: f64, max_len: f64, nodes: &mut Vec<Node>) {
    let span = v1 - v0;
    if span == 0.0 {
        return;
    }
    let chord = norm(sub(conic.point(v1), conic.point(v0)));
    let speed = norm(conic.derivative(0.5 * (v0 + v1))) * span.abs();
    let length = chord.max(speed);
    let by_turn = (span.abs() / (PI / 8.0)).ceil();
    let by_length = if max_len > 0.0 && max_len.is_finite() { (length / max_len).ceil() } else { 1.0 };
    let pieces = by_turn.max(by_length).clamp(1.0, 4096.0) as usize;
    let h = span / pieces as f64;
    for i in 0..pieces {
        let mid = v0 + (i as f64 + 0.5) * h;
        for (x, w) in GAUSS_X.iter().zip(GAUSS_W) {
            let t = mid + 0.5 * h * x;
            nodes.push(Node { point: conic.point(t), weighted_tangent: scale(conic.derivative(t), 0.5 * h * w) });
        }
    }
}

/// A root of `f` between `a` (value `fa`) and `b` (value `fb`) of opposite signs: the
/// Illinois variant of regula falsi, which keeps the root bracketed.
fn root(f: &impl Fn(f64) -> f64, mut a: f64, mut fa: f64, mut b: f64, mut fb: f64) -> f64 {
    for _ in 0..100 {
        let mut c = (a * fb - b * fa) / (fb - fa);
        if !(c.is_finite() && (c - a) * (c - b) <= 0.0) {
            c = 0.5 * (a + b);
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if (fc < 0.0) != (fb < 0.0) {
            a = b;
            fa = fb;
        } else {
            fa *= 0.5;
        }
        b = c;
        fb = fc;
        if (b - a).abs() <= 1e-14 * (1.0 + b.abs()) || fc.abs() < 1e-14 {
            return b;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Ball, Diagram, Options};

    #[test]
    fn derivative_matches_finite_differences() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([3.0, 0.2, 0.0], 1.4),
            Ball::new([0.5, 2.8, 0.3], 0.7),
            Ball::new([1.0, 1.0, 3.0], 1.1),
            Ball::new([1.0, 0.9, -3.0], 1.2),
        ];
        let d = Diagram::build(&balls, &Options::default()).unwrap();
        for e in 0..d.edges().len() {
            let Some(curve) = d.edge_curve(e) else { continue };
            let c = ConicEval::new(curve.conic());
            for t in [-0.7, 0.0, 0.4, 1.1] {
                let h = 1e-6;
                let fd = scale(sub(c.point(t + h), c.point(t - h)), 0.5 / h);
                let an = c.derivative(t);
                assert!(norm(sub(fd, an)) < 1e-5 * (1.0 + norm(an)), "{fd:?} {an:?}");
                let reference = curve.point(t);
                assert!(norm(sub(reference, c.point(t))) < 1e-9 * (1.0 + norm(reference)));
            }
        }
    }
}
