//! The trisector of three balls (the curve equidistant from them) as a function of the height
//! above their centres' plane: its conic type, its points at a given height, and samples.
//!
//! Vertex-less edges are checked against the whole trisector ([`super::vertexless`]), segments
//! and rays on hyperbola branches against the heights they span ([`super::branches`]).

use super::vec3::{cross, det3, dot, norm, sub};
use crate::ball::Ball;

/// The trisector of three balls (the points equidistant from them), sliced by height `h`
/// above the plane of their centres. With `x = p − c_0` and `s = t + r_0`:
/// `d_i · x = (|d_i|² − e_i²)/2 − s e_i` (i = 1, 2) and `n · x = h` give `x = u(h) + s w`, and
/// `|x|² = s²` a quadratic in s whose leading coefficient `|w|² − 1` does not depend on h: when
/// it is positive no slice far from the plane has a solution (an ellipse, bounded), when it is
/// negative every slice has exactly one root `s > 0` (a hyperbola branch, a graph over h).
pub(super) struct TriFrame {
    c0: [f64; 3],
    r0: f64,
    d1: [f64; 3],
    d2: [f64; 3],
    e1: f64,
    e2: f64,
    n: [f64; 3],
    det: f64,
    w: [f64; 3],
}

impl TriFrame {
    /// `None` for (nearly) collinear centres.
    pub(super) fn new(b: [&Ball; 3]) -> Option<TriFrame> {
        let c0 = b[0].center;
        let r0 = b[0].radius;
        let d1 = sub(b[1].center, c0);
        let d2 = sub(b[2].center, c0);
        let (e1, e2) = (b[1].radius - r0, b[2].radius - r0);
        let n = cross(d1, d2);
        let nn = norm(n);
        if !(nn > 1e-9 * norm(d1) * norm(d2)) {
            return None;
        }
        let n = [n[0] / nn, n[1] / nn, n[2] / nn];
        let det = det3(d1, d2, n);
        let mut f = TriFrame {
            c0,
            r0,
            d1,
            d2,
            e1,
            e2,
            n,
            det,
            w: [0.0; 3],
        };
        f.w = f.solve([-e1, -e2, 0.0]);
        Some(f)
    }

    /// Cramer with rows d1, d2, n.
    fn solve(&self, y: [f64; 3]) -> [f64; 3] {
        let mut x = [0.0; 3];
        for j in 0..3 {
            let mut m = [self.d1, self.d2, self.n];
            for i in 0..3 {
                m[i][j] = y[i];
            }
            x[j] = det3(m[0], m[1], m[2]) / self.det;
        }
        x
    }

    /// Leading coefficient `|w|² − 1`: > 0 ellipse, < 0 hyperbola branch (0: parabola).
    pub(super) fn form(&self) -> f64 {
        dot(self.w, self.w) - 1.0
    }

    pub(super) fn height(&self, p: [f64; 3]) -> f64 {
        dot(sub(p, self.c0), self.n)
    }

    /// The trisector's points `(p, t)` at height `h`.
    pub(super) fn at(&self, h: f64) -> Vec<([f64; 3], f64)> {
        let (d1, d2, e1, e2, w) = (self.d1, self.d2, self.e1, self.e2, self.w);
        let u = self.solve([
            0.5 * (dot(d1, d1) - e1 * e1),
            0.5 * (dot(d2, d2) - e2 * e2),
            h,
        ]);
        let qa = dot(w, w) - 1.0;
        let qb = 2.0 * dot(u, w);
        let qc = dot(u, u);
        let disc = qb * qb - 4.0 * qa * qc;
        let mut out = Vec::new();
        if disc < 0.0 {
            return out;
        }
        let sq = disc.sqrt();
        let qq = -0.5 * (qb + if qb >= 0.0 { sq } else { -sq });
        let mut roots = Vec::new();
        if qq != 0.0 {
            roots.push(qc / qq);
        }
        if qa != 0.0 {
            roots.push(qq / qa);
        }
        for sr in roots {
            if !sr.is_finite() || sr < 0.0 || sr + e1 < 0.0 || sr + e2 < 0.0 {
                continue;
            }
            let c0 = self.c0;
            let p = [
                c0[0] + u[0] + sr * w[0],
                c0[1] + u[1] + sr * w[1],
                c0[2] + u[2] + sr * w[2],
            ];
            out.push((p, sr - self.r0));
        }
        out
    }
}

/// Heights (in units of the scene scale) at which trisectors are sampled.
const HEIGHTS: [f64; 19] = [
    0.0, 0.02, -0.02, 0.1, -0.1, 0.3, -0.3, 1.0, -1.0, 3.0, -3.0, 10.0, -10.0, 100.0, -100.0, 1e3,
    -1e3, 1e4, -1e4,
];

/// Sample points `(p, t, h / L)` of the trisector of three balls at [`HEIGHTS`] above the plane
/// of the centres; `None` for (nearly) collinear centres.
pub(super) fn trisector_samples(b: [&Ball; 3], scale: f64) -> Option<Vec<([f64; 3], f64, f64)>> {
    let f = TriFrame::new(b)?;
    let mut out = Vec::new();
    for &hf in &HEIGHTS {
        for (p, t) in f.at(hf * scale) {
            out.push((p, t, hf));
        }
    }
    Some(out)
}
