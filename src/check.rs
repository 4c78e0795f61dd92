//! An independent invariant checker for a [`Diagram`].
//!
//! [`check`] verifies a diagram against the definition of the Euclidean (additively weighted)
//! Voronoi diagram of balls and against the combinatorial rules of the output model. It has its
//! own plain-`f64` numerics and calls none of the crate's solvers or predicates, so the tests can
//! use it as an oracle for the tracer.
//!
//! # Tolerances
//!
//! Let `L` be the scene scale: the diagonal of the bounding box of all centres plus the largest
//! radius (`1` when that is `0`). For a vertex of signed radius `t`, `tol(t) = 1e-7 · (L + |t|)`
//! ([`VERTEX_TOL`]).
//!
//! * equidistance: `| |v − c_i| − r_i − t | ≤ tol(t)` for each of the vertex's four balls;
//! * emptiness: `|v − c_j| − r_j ≥ t − tol(t)` for every other non-hidden ball `j`, and where
//!   that slack is within `tol(t)` of zero, the exact predicate
//!   ([`crate::predicates::side_of_tangent_sphere`]) must not put ball `j` inside the true
//!   sphere of the vertex's four balls;
//! * containment ([`CONTAIN_TOL`]): a hidden ball `i` with `hidden_by = j` must satisfy
//!   `|c_i − c_j| + r_i ≤ r_j + 1e-9·L`; a non-hidden ball `i` must have no ball `j` with
//!   `|c_i − c_j| + r_i < r_j − 1e-9·L`, and no exact duplicate or concentric larger ball.
//!
//! * vertex-less pieces: an edge-less face has no boundary, so it must be the whole bisector
//!   sheet of its balls, and a Line or Closed edge the whole trisector of its gates; the sheet
//!   is sampled at radii up to `1e4·L` from its axis and the trisector at heights up to `1e4·L`
//!   above the centres' plane, each sample with the emptiness tolerance;
//! * segments and rays on hyperbola-branch trisectors (which are graphs over the height above
//!   the gates' centre plane): a segment's inside is sampled at 1/4, 1/2, 3/4 of its height
//!   range, and one of a ray's two height directions must be free out to `1e3·L`; a ray or
//!   a Line on an ellipse, or a Closed edge on a hyperbola, is an error (conic type from the
//!   sign of `|w|² − 1`, judged outside ±[`CONIC_TOL`]).
//!
//! * faces that must exist: when the point between two balls at equal distance from both has
//!   every other ball farther by more than the tolerance, the two must share a face (all pairs
//!   up to [`PAIR_ALL_LIMIT`] visible balls, else pairs closer than `4 r_max` (two grid cells for points)).
//!
//! Everything else (indices, degrees, face cycles, ball face lists, components) is exact.
//!
//! What it cannot see: most pieces missing altogether (e.g. a vertex-less edge together with
//! its faces, when no face that must exist is among them); the tests' brute force covers that
//! for small inputs.
//!
//! Emptiness is checked by brute force over all balls for up to [`BRUTE_FORCE_LIMIT`] balls and
//! through a uniform grid above that: a ball `j` can be closer than `t` to `v` only if
//! `|v − c_j| < t + r_j ≤ t + r_max`, so only the cells meeting that sphere are visited. The
//! sampled points of edges and edge-less faces use the grid above [`SAMPLE_BRUTE_LIMIT`] balls.

use crate::ball::Ball;
use crate::diagram::{Diagram, EdgeKind, NONE};
use std::collections::HashMap;
use std::fmt;

/// Relative tolerance of the vertex checks (equidistance and emptiness), see the module docs.
pub const VERTEX_TOL: f64 = 1e-7;
/// Relative tolerance of the containment (hidden ball) checks, see the module docs.
pub const CONTAIN_TOL: f64 = 1e-9;
/// At most this many messages are returned, followed by one line counting the rest.
pub const MAX_MESSAGES: usize = 50;
/// Up to this many visible balls, every pair is tested for a face that must exist; above,
/// only pairs closer than `4 r_max` (two grid cells for points).
pub const PAIR_ALL_LIMIT: usize = 400;
/// Margin on the conic-type form `|w|² − 1` (dimensionless) below which the type of a
/// trisector (ellipse or hyperbola) is not judged.
pub const CONIC_TOL: f64 = 1e-6;
/// Up to this many balls, vertex emptiness and containment are checked by brute force.
pub const BRUTE_FORCE_LIMIT: usize = 5000;
/// Up to this many balls, the sampled points of edges and edge-less faces are checked by
/// brute force; above, through the grid (there are several samples per edge).
pub const SAMPLE_BRUTE_LIMIT: usize = 64;

/// Counts of a diagram that passed [`check`], with the worst numeric residuals seen.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CheckSummary {
    pub balls: usize,
    pub hidden: usize,
    /// Balls whose region is marked bounded.
    pub bounded: usize,
    pub vertices: usize,
    /// Quadruples of balls that carry two vertices (both tangent spheres empty).
    pub double_quadruples: usize,
    /// Vertices with a negative radius (deeply overlapping balls).
    pub negative_vertices: usize,
    pub edges: usize,
    pub segments: usize,
    pub rays: usize,
    pub lines: usize,
    pub closed: usize,
    pub faces: usize,
    /// Faces with no edge (whole bisector sheets).
    pub edgeless_faces: usize,
    pub components: usize,
    /// The scene scale `L` the tolerances are relative to.
    pub scale: f64,
    /// Largest equidistance residual over all vertices, relative: `|dist_i − t| / (L + |t|)`.
    pub max_equidistance_error: f64,
    /// Smallest emptiness slack among the non-incident balls examined, relative:
    /// `(dist_j − t) / (L + |t|)`; `+inf` when no ball was examined.
    pub min_emptiness_slack: f64,
}

impl fmt::Display for CheckSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "balls {} (hidden {}, bounded {}), vertices {} (double quadruples {}, negative {}), \
             edges {} (segments {}, rays {}, lines {}, closed {}), faces {} (edge-less {}), \
             components {}; scale {:.4}, max equidistance error {:.2e}, min emptiness slack {:.2e}",
            self.balls,
            self.hidden,
            self.bounded,
            self.vertices,
            self.double_quadruples,
            self.negative_vertices,
            self.edges,
            self.segments,
            self.rays,
            self.lines,
            self.closed,
            self.faces,
            self.edgeless_faces,
            self.components,
            self.scale,
            self.max_equidistance_error,
            self.min_emptiness_slack
        )
    }
}

/// Checks every invariant of `d` (see the module docs). Returns the counts, or all violations
/// found (at most [`MAX_MESSAGES`] messages plus one line counting the rest).
pub fn check(d: &Diagram) -> Result<CheckSummary, Vec<String>> {
    check_with_limit(d, BRUTE_FORCE_LIMIT)
}

/// Runs [`check`] and panics with every message when the diagram is invalid.
pub fn assert_valid(d: &Diagram) -> CheckSummary {
    match check(d) {
        Ok(s) => s,
        Err(msgs) => panic!(
            "invalid diagram ({} balls, {} vertices, {} edges, {} faces): {} violation(s):\n  {}",
            d.balls.len(),
            d.vertices.len(),
            d.edges.len(),
            d.faces.len(),
            msgs.len(),
            msgs.join("\n  ")
        ),
    }
}

struct Report {
    msgs: Vec<String>,
    more: usize,
}

impl Report {
    fn room(&self) -> bool {
        self.msgs.len() < MAX_MESSAGES
    }
    fn any(&self) -> bool {
        !self.msgs.is_empty() || self.more > 0
    }
    fn finish(self) -> Vec<String> {
        let mut v = self.msgs;
        if self.more > 0 {
            v.push(format!("... and {} more violation(s)", self.more));
        }
        v
    }
}

macro_rules! fail {
    ($r:expr, $($arg:tt)*) => {
        if $r.room() { $r.msgs.push(format!($($arg)*)); } else { $r.more += 1; }
    };
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn norm2(a: [f64; 3]) -> f64 {
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
}
fn norm(a: [f64; 3]) -> f64 {
    norm2(a).sqrt()
}

fn idx(i: u32) -> String {
    if i == NONE {
        "none".to_string()
    } else {
        i.to_string()
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    dot(a, cross(b, c))
}

/// Two unit vectors orthogonal to the unit vector `u` and to each other.
fn frame(u: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = if u[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = cross(u, a);
    let n1 = norm(e1);
    let e1 = [e1[0] / n1, e1[1] / n1, e1[2] / n1];
    (e1, cross(u, e1))
}

/// Sample points `(p, t)` of the bisector sheet of balls `a`, `b` (points with
/// `|p − c_a| − r_a = |p − c_b| − r_b = t`): the sheet is one sheet of a hyperboloid of
/// revolution with foci `c_a`, `c_b` (a plane for equal radii). Empty when one ball contains
/// the other.
fn sheet_samples(a: &Ball, b: &Ball, scale: f64) -> Vec<([f64; 3], f64)> {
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

/// The trisector of three balls (the points equidistant from them), sliced by height `h`
/// above the plane of their centres. With `x = p − c_0` and `s = t + r_0`:
/// `d_i · x = (|d_i|² − e_i²)/2 − s e_i` (i = 1, 2) and `n · x = h` give `x = u(h) + s w`, and
/// `|x|² = s²` a quadratic in s whose leading coefficient `|w|² − 1` does not depend on h: when
/// it is positive no slice far from the plane has a solution (an ellipse, bounded), when it is
/// negative every slice has exactly one root `s > 0` (a hyperbola branch, a graph over h).
struct TriFrame {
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
    fn new(b: [&Ball; 3]) -> Option<TriFrame> {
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
    fn form(&self) -> f64 {
        dot(self.w, self.w) - 1.0
    }

    fn height(&self, p: [f64; 3]) -> f64 {
        dot(sub(p, self.c0), self.n)
    }

    /// The trisector's points `(p, t)` at height `h`.
    fn at(&self, h: f64) -> Vec<([f64; 3], f64)> {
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
fn trisector_samples(b: [&Ball; 3], scale: f64) -> Option<Vec<([f64; 3], f64, f64)>> {
    let f = TriFrame::new(b)?;
    let mut out = Vec::new();
    for &hf in &HEIGHTS {
        for (p, t) in f.at(hf * scale) {
            out.push((p, t, hf));
        }
    }
    Some(out)
}

/// The scene scale: bounding-box diagonal of the centres plus the largest radius, or 1.
pub fn scene_scale(balls: &[Ball]) -> f64 {
    if balls.is_empty() {
        return 1.0;
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut rmax: f64 = 0.0;
    for b in balls {
        for k in 0..3 {
            lo[k] = lo[k].min(b.center[k]);
            hi[k] = hi[k].max(b.center[k]);
        }
        rmax = rmax.max(b.radius);
    }
    let l = norm(sub(hi, lo)) + rmax;
    if l > 0.0 && l.is_finite() {
        l
    } else {
        1.0
    }
}

/// A uniform grid over a subset of the balls' centres.
struct Grid {
    lo: [f64; 3],
    h: f64,
    dims: [usize; 3],
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    fn new(balls: &[Ball], include: &[bool]) -> Grid {
        let members: Vec<usize> = (0..balls.len()).filter(|&i| include[i]).collect();
        let m = members.len().max(1);
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for &i in &members {
            for k in 0..3 {
                lo[k] = lo[k].min(balls[i].center[k]);
                hi[k] = hi[k].max(balls[i].center[k]);
            }
        }
        if members.is_empty() {
            lo = [0.0; 3];
            hi = [0.0; 3];
        }
        let diag = norm(sub(hi, lo)).max(1e-300);
        let ext: Vec<f64> = (0..3).map(|k| (hi[k] - lo[k]).max(diag * 1e-3)).collect();
        // About two members per cell.
        let mut h = (2.0 * ext[0] * ext[1] * ext[2] / m as f64).cbrt();
        if !(h > 0.0 && h.is_finite()) {
            h = diag;
        }
        let mut dims = [1usize; 3];
        loop {
            for k in 0..3 {
                dims[k] = ((ext[k] / h).floor() as usize + 1).clamp(1, 1 << 20);
            }
            let cells = dims[0] as u128 * dims[1] as u128 * dims[2] as u128;
            if cells <= 8 * m as u128 + 8 {
                break;
            }
            h *= 1.5;
        }
        let ncell = dims[0] * dims[1] * dims[2];
        let mut g = Grid {
            lo,
            h,
            dims,
            start: vec![0; ncell + 1],
            items: vec![0; members.len()],
        };
        let cell_of: Vec<usize> = members
            .iter()
            .map(|&i| g.cell_of(balls[i].center))
            .collect();
        for &c in &cell_of {
            g.start[c + 1] += 1;
        }
        for c in 0..ncell {
            g.start[c + 1] += g.start[c];
        }
        let mut fill: Vec<u32> = g.start[..ncell].to_vec();
        for (j, &c) in cell_of.iter().enumerate() {
            g.items[fill[c] as usize] = members[j] as u32;
            fill[c] += 1;
        }
        g
    }

    fn coord(&self, x: f64, k: usize) -> usize {
        let f = ((x - self.lo[k]) / self.h).floor();
        f.clamp(0.0, (self.dims[k] - 1) as f64) as usize
    }

    fn cell_of(&self, p: [f64; 3]) -> usize {
        let (i, j, k) = (
            self.coord(p[0], 0),
            self.coord(p[1], 1),
            self.coord(p[2], 2),
        );
        (k * self.dims[1] + j) * self.dims[0] + i
    }

    /// Calls `f` for every member whose cell meets the ball of radius `rad` around `p` (a
    /// superset of the members within `rad` of `p`).
    fn for_each_near(&self, p: [f64; 3], rad: f64, mut f: impl FnMut(usize)) {
        if !(rad >= 0.0) {
            return;
        }
        let mut lo_i = [0usize; 3];
        let mut hi_i = [0usize; 3];
        for k in 0..3 {
            let top = self.lo[k] + self.h * self.dims[k] as f64;
            if p[k] + rad < self.lo[k] - self.h || p[k] - rad > top + self.h {
                return;
            }
            lo_i[k] = self.coord(p[k] - rad, k);
            hi_i[k] = self.coord(p[k] + rad, k);
        }
        let r2 = rad * rad;
        for k in lo_i[2]..=hi_i[2] {
            for j in lo_i[1]..=hi_i[1] {
                for i in lo_i[0]..=hi_i[0] {
                    // Distance from p to the cell box (the boundary cells extend to infinity).
                    let cell = [i, j, k];
                    let mut d2 = 0.0;
                    for a in 0..3 {
                        let c0 = if cell[a] == 0 {
                            f64::NEG_INFINITY
                        } else {
                            self.lo[a] + self.h * cell[a] as f64
                        };
                        let c1 = if cell[a] + 1 == self.dims[a] {
                            f64::INFINITY
                        } else {
                            self.lo[a] + self.h * (cell[a] + 1) as f64
                        };
                        let gap = if p[a] < c0 {
                            c0 - p[a]
                        } else if p[a] > c1 {
                            p[a] - c1
                        } else {
                            0.0
                        };
                        d2 += gap * gap;
                    }
                    if d2 > r2 {
                        continue;
                    }
                    let c = (k * self.dims[1] + j) * self.dims[0] + i;
                    for &m in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                        f(m as usize);
                    }
                }
            }
        }
    }
}

struct UnionFind {
    parent: Vec<u32>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n as u32).collect(),
        }
    }
    fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            self.parent[x as usize] = self.parent[p as usize];
            x = p;
        }
        x
    }
    fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra as usize] = rb;
        }
    }
}

/// [`check`] with a chosen brute-force limit (0 forces the grid; used by the unit tests).
pub(crate) fn check_with_limit(
    d: &Diagram,
    brute_limit: usize,
) -> Result<CheckSummary, Vec<String>> {
    let mut r = Report {
        msgs: Vec::new(),
        more: 0,
    };
    let balls = &d.balls;
    let n = balls.len();
    let nv = d.vertices.len();
    let ne = d.edges.len();
    let nf = d.faces.len();

    // ---------- Stage 1: indices in range, ascending, distinct; kinds match ends ----------
    let mut fatal = false;
    if d.ball_info.len() != n {
        fail!(
            r,
            "ball_info has {} entries for {} balls",
            d.ball_info.len(),
            n
        );
        return Err(r.finish());
    }
    for (k, v) in d.vertices.iter().enumerate() {
        if v.balls.iter().any(|&b| b as usize >= n) {
            fail!(
                r,
                "vertex {k}: ball index out of range in {:?} (n = {n})",
                v.balls
            );
            fatal = true;
        }
        if !(v.balls[0] < v.balls[1] && v.balls[1] < v.balls[2] && v.balls[2] < v.balls[3]) {
            fail!(r, "vertex {k}: balls {:?} not strictly ascending", v.balls);
        }
        if v.sphere > 1 {
            fail!(
                r,
                "vertex {k}: sphere index {} is neither 0 nor 1",
                v.sphere
            );
        }
        if !(v.center.iter().all(|x| x.is_finite()) && v.radius.is_finite()) {
            fail!(
                r,
                "vertex {k}: centre {:?} or radius {} not finite",
                v.center,
                v.radius
            );
        }
    }
    for (k, e) in d.edges.iter().enumerate() {
        if e.gates.iter().any(|&b| b as usize >= n) {
            fail!(
                r,
                "edge {k}: gate index out of range in {:?} (n = {n})",
                e.gates
            );
            fatal = true;
        }
        if !(e.gates[0] < e.gates[1] && e.gates[1] < e.gates[2]) {
            fail!(r, "edge {k}: gates {:?} not strictly ascending", e.gates);
        }
        for (what, x) in [("start", e.start), ("end", e.end)] {
            if x != NONE && x as usize >= nv {
                fail!(
                    r,
                    "edge {k}: {what} vertex {x} out of range ({nv} vertices)"
                );
                fatal = true;
            }
        }
        let ok = match e.kind {
            EdgeKind::Segment => e.start != NONE && e.end != NONE,
            EdgeKind::Ray => e.start != NONE && e.end == NONE,
            EdgeKind::Line | EdgeKind::Closed => e.start == NONE && e.end == NONE,
        };
        if !ok {
            fail!(
                r,
                "edge {k}: kind {:?} inconsistent with start {} end {}",
                e.kind,
                idx(e.start),
                idx(e.end)
            );
        }
    }
    for (k, f) in d.faces.iter().enumerate() {
        if f.balls.iter().any(|&b| b as usize >= n) {
            fail!(
                r,
                "face {k}: ball index out of range in {:?} (n = {n})",
                f.balls
            );
            fatal = true;
        }
        if f.balls[0] >= f.balls[1] {
            fail!(r, "face {k}: balls {:?} not strictly ascending", f.balls);
        }
        let end = f.edges_offset as u64 + f.edges_count as u64;
        if end > d.face_edge_list.len() as u64 {
            fail!(
                r,
                "face {k}: edge range {}+{} beyond face_edge_list ({})",
                f.edges_offset,
                f.edges_count,
                d.face_edge_list.len()
            );
            fatal = true;
        } else {
            for &e in &d.face_edge_list[f.edges_offset as usize..end as usize] {
                if e as usize >= ne {
                    fail!(r, "face {k}: edge index {e} out of range ({ne} edges)");
                    fatal = true;
                }
            }
        }
    }
    for (i, b) in d.ball_info.iter().enumerate() {
        let end = b.faces_offset as u64 + b.faces_count as u64;
        if end > d.ball_face_list.len() as u64 {
            fail!(
                r,
                "ball {i}: face range {}+{} beyond ball_face_list ({})",
                b.faces_offset,
                b.faces_count,
                d.ball_face_list.len()
            );
            fatal = true;
        } else {
            for &f in &d.ball_face_list[b.faces_offset as usize..end as usize] {
                if f as usize >= nf {
                    fail!(r, "ball {i}: face index {f} out of range ({nf} faces)");
                    fatal = true;
                }
            }
        }
        if b.hidden {
            if b.hidden_by as usize >= n || b.hidden_by as usize == i {
                fail!(
                    r,
                    "ball {i}: hidden but hidden_by = {} is not another ball",
                    idx(b.hidden_by)
                );
                fatal = true;
            }
        } else if b.hidden_by != NONE {
            fail!(r, "ball {i}: not hidden but hidden_by = {}", b.hidden_by);
        }
    }
    if fatal {
        return Err(r.finish());
    }

    // ---------- Stage 2: geometry of vertices ----------
    let scale = scene_scale(balls);
    let hidden: Vec<bool> = d.ball_info.iter().map(|b| b.hidden).collect();
    let visible: Vec<bool> = hidden.iter().map(|h| !h).collect();
    let rmax = balls
        .iter()
        .zip(&visible)
        .filter(|(_, v)| **v)
        .map(|(b, _)| b.radius)
        .fold(0.0, f64::max);
    let mut max_eq: f64 = 0.0;
    let mut min_slack = f64::INFINITY;
    let mut negative = 0usize;
    for (k, v) in d.vertices.iter().enumerate() {
        let t = v.radius;
        if t < 0.0 {
            negative += 1;
        }
        let tol = VERTEX_TOL * (scale + t.abs());
        for &b in &v.balls {
            if hidden[b as usize] {
                fail!(r, "vertex {k} {:?}: uses hidden ball {b}", v.balls);
            }
            let ball = &balls[b as usize];
            let dist = norm(sub(v.center, ball.center)) - ball.radius;
            let err = (dist - t).abs();
            max_eq = max_eq.max(err / (scale + t.abs()));
            if !(err <= tol) {
                fail!(
                    r,
                    "vertex {k} {:?} sphere {}: not equidistant: ball {b} at distance {dist:.12e}, vertex radius {t:.12e} (error {err:.2e} > tol {tol:.2e})",
                    v.balls,
                    v.sphere
                );
            }
        }
    }
    let double_quadruples;
    {
        let mut seen: HashMap<([u32; 4], u8), usize> = HashMap::with_capacity(nv);
        let mut per_quad: HashMap<[u32; 4], u32> = HashMap::with_capacity(nv);
        for (k, v) in d.vertices.iter().enumerate() {
            if let Some(&other) = seen.get(&(v.balls, v.sphere)) {
                fail!(
                    r,
                    "duplicate vertex: {k} and {other} both have balls {:?} sphere {}",
                    v.balls,
                    v.sphere
                );
            } else {
                seen.insert((v.balls, v.sphere), k);
            }
            *per_quad.entry(v.balls).or_insert(0) += 1;
        }
        double_quadruples = per_quad.values().filter(|&&c| c >= 2).count();
    }
    // Emptiness.
    {
        let grid = if n > brute_limit {
            Some(Grid::new(balls, &visible))
        } else {
            None
        };
        for (k, v) in d.vertices.iter().enumerate() {
            let t = v.radius;
            let tol = VERTEX_TOL * (scale + t.abs());
            let reach = t + rmax + tol; // only balls with centre closer than this can violate
            if !(reach > 0.0) {
                continue;
            }
            let reach2 = reach * reach;
            let mut examine = |j: usize| {
                if hidden[j] || v.balls.contains(&(j as u32)) {
                    return;
                }
                let b = &balls[j];
                let d2 = norm2(sub(v.center, b.center));
                if d2 >= reach2 {
                    return;
                }
                let slack = d2.sqrt() - b.radius - t;
                min_slack = min_slack.min(slack / (scale + t.abs()));
                if slack < -tol {
                    fail!(
                        r,
                        "vertex {k} {:?} sphere {}: ball {j} is closer: distance {:.12e} < vertex radius {t:.12e} (by {:.2e}, tol {tol:.2e})",
                        v.balls,
                        v.sphere,
                        slack + t,
                        -slack
                    );
                } else if slack < tol {
                    // Within the tolerance either way: the exact predicate decides whether the
                    // true sphere of these four balls has ball j inside.
                    let four = v.balls.map(|i| &balls[i as usize]);
                    if crate::predicates::side_of_tangent_sphere(four, v.sphere, b) == Some(std::cmp::Ordering::Greater) {
                        fail!(
                            r,
                            "vertex {k} {:?} sphere {}: ball {j} reaches into the exact sphere (float slack {slack:.2e}, tol {tol:.2e})",
                            v.balls,
                            v.sphere
                        );
                    }
                }
            };
            match &grid {
                Some(g) => g.for_each_near(v.center, reach, &mut examine),
                None => (0..n).for_each(&mut examine),
            }
        }
    }

    // ---------- Stage 3: hidden balls ----------
    let ctol = CONTAIN_TOL * scale;
    let contains = |outer: usize, inner: usize| -> f64 {
        // > 0 when inner sticks out of outer
        norm(sub(balls[inner].center, balls[outer].center)) + balls[inner].radius
            - balls[outer].radius
    };
    for i in 0..n {
        let info = &d.ball_info[i];
        if !info.hidden {
            continue;
        }
        let j = info.hidden_by as usize;
        let out = contains(j, i);
        if !(out <= ctol) {
            fail!(r, "ball {i}: hidden_by {j}, but ball {j} does not contain it (sticks out by {out:.3e})");
        }
        let mut k = i;
        let mut steps = 0;
        while hidden[k] && steps <= n {
            k = d.ball_info[k].hidden_by as usize;
            steps += 1;
        }
        if hidden[k] {
            fail!(
                r,
                "ball {i}: the hidden_by chain never reaches a non-hidden ball"
            );
        }
        if info.faces_count != 0 {
            fail!(r, "ball {i}: hidden but has {} faces", info.faces_count);
        }
    }
    {
        let grid = if n > brute_limit {
            Some(Grid::new(balls, &visible))
        } else {
            None
        };
        for i in 0..n {
            if hidden[i] {
                continue;
            }
            let mut examine = |j: usize| {
                if j == i || hidden[j] {
                    return;
                }
                let (bi, bj) = (&balls[i], &balls[j]);
                let same_centre = bi.center == bj.center;
                if contains(j, i) < -ctol || (same_centre && bi.radius <= bj.radius) {
                    fail!(
                        r,
                        "ball {i} {:?} r {} is inside ball {j} {:?} r {} but not hidden",
                        bi.center,
                        bi.radius,
                        bj.center,
                        bj.radius
                    );
                }
            };
            match &grid {
                Some(g) => g.for_each_near(
                    balls[i].center,
                    (rmax - balls[i].radius).max(0.0) + ctol,
                    &mut examine,
                ),
                None => (0..n).for_each(&mut examine),
            }
        }
    }

    // ---------- Stage 4: edges and vertex degrees ----------
    let (mut segments, mut rays, mut lines, mut closed) = (0usize, 0usize, 0usize, 0usize);
    let mut degree = vec![0u32; nv];
    let mut omitted = vec![[NONE; 4]; nv];
    for (k, e) in d.edges.iter().enumerate() {
        match e.kind {
            EdgeKind::Segment => segments += 1,
            EdgeKind::Ray => rays += 1,
            EdgeKind::Line => lines += 1,
            EdgeKind::Closed => closed += 1,
        }
        for &g in &e.gates {
            if hidden[g as usize] {
                fail!(r, "edge {k} {:?}: uses hidden ball {g}", e.gates);
            }
        }
        for (what, x) in [("start", e.start), ("end", e.end)] {
            if x == NONE {
                continue;
            }
            let v = &d.vertices[x as usize];
            let slot = degree[x as usize] as usize;
            degree[x as usize] += 1;
            if !e.gates.iter().all(|g| v.balls.contains(g)) {
                fail!(
                    r,
                    "edge {k}: gates {:?} not among the balls {:?} of its {what} vertex {x}",
                    e.gates,
                    v.balls
                );
                continue;
            }
            let om = *v.balls.iter().find(|b| !e.gates.contains(b)).unwrap();
            if slot < 4 {
                omitted[x as usize][slot] = om;
            }
        }
    }
    for (k, v) in d.vertices.iter().enumerate() {
        if degree[k] != 4 {
            fail!(
                r,
                "vertex {k} {:?} sphere {}: degree {} (expected 4)",
                v.balls,
                v.sphere,
                degree[k]
            );
            continue;
        }
        for &b in &v.balls {
            let c = omitted[k].iter().filter(|&&o| o == b).count();
            if c != 1 {
                let triple: Vec<u32> = v.balls.iter().copied().filter(|&x| x != b).collect();
                fail!(r, "vertex {k} {:?} sphere {}: gate triple {:?} appears {c} times at it (expected once)", v.balls, v.sphere, triple);
            }
        }
    }
    if 4 * nv != 2 * segments + rays {
        fail!(
            r,
            "counts: 4 x {nv} vertices != 2 x {segments} segments + {rays} rays"
        );
    }

    // ---------- Stage 5: faces ----------
    // Per edge: how often each of its three gate pairs' faces lists it (indexed by the position
    // of the gate not in the pair).
    let mut occ = vec![[0u32; 3]; ne];
    let mut face_list: Vec<u32> = Vec::new();
    let mut edgeless = 0usize;
    let mut face_unbounded = vec![false; nf];
    let mut pairs: HashMap<[u32; 2], (u32, u32)> = HashMap::with_capacity(nf);
    let mut ends: Vec<u32> = Vec::new();
    let mut listed_total = 0usize;
    for (f, face) in d.faces.iter().enumerate() {
        let [a, b] = face.balls;
        for x in [a, b] {
            if hidden[x as usize] {
                fail!(r, "face {f} {:?}: uses hidden ball {x}", face.balls);
            }
        }
        let fe = d.face_edges(f);
        listed_total += fe.len();
        let entry = pairs.entry(face.balls).or_insert((0, 0));
        entry.0 += 1;
        if fe.is_empty() {
            edgeless += 1;
            entry.1 += 1;
            face_unbounded[f] = true;
        }
        face_list.clear();
        face_list.extend_from_slice(fe);
        face_list.sort_unstable();
        if let Some(w) = face_list.windows(2).find(|w| w[0] == w[1]) {
            fail!(r, "face {f} {:?}: lists edge {} twice", face.balls, w[0]);
        }
        ends.clear();
        let mut open_ends = 0usize;
        for &e in fe {
            let edge = &d.edges[e as usize];
            if !(edge.gates.contains(&a) && edge.gates.contains(&b)) {
                fail!(
                    r,
                    "face {f} {:?}: lists edge {e} whose gates {:?} do not include both its balls",
                    face.balls,
                    edge.gates
                );
                continue;
            }
            let third = edge.gates.iter().position(|&g| g != a && g != b).unwrap();
            occ[e as usize][third] += 1;
            match edge.kind {
                EdgeKind::Ray => {
                    open_ends += 1;
                    face_unbounded[f] = true;
                }
                EdgeKind::Line => {
                    open_ends += 2;
                    face_unbounded[f] = true;
                }
                _ => {}
            }
            for x in [edge.start, edge.end] {
                if x != NONE {
                    ends.push(x);
                }
            }
        }
        ends.sort_unstable();
        let mut i = 0;
        while i < ends.len() {
            let mut j = i;
            while j < ends.len() && ends[j] == ends[i] {
                j += 1;
            }
            if (j - i) % 2 == 1 {
                fail!(r, "face {f} {:?}: {} of its edge ends at vertex {} (odd): its boundary does not close", face.balls, j - i, ends[i]);
            }
            i = j;
        }
        if open_ends % 2 == 1 {
            fail!(
                r,
                "face {f} {:?}: odd number ({open_ends}) of edge ends at infinity",
                face.balls
            );
        }
    }
    if listed_total != 3 * ne {
        fail!(
            r,
            "counts: faces list {listed_total} edges in total, expected 3 x {ne}"
        );
    }
    for (k, e) in d.edges.iter().enumerate() {
        let total: u32 = occ[k].iter().sum();
        if total != 3 {
            fail!(
                r,
                "edge {k} {:?} {:?}: appears in {total} faces (expected 3)",
                e.gates,
                e.kind
            );
        }
        for (pos, &c) in occ[k].iter().enumerate() {
            if c != 1 {
                let pair: Vec<u32> = e
                    .gates
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != pos)
                    .map(|(_, &x)| x)
                    .collect();
                fail!(
                    r,
                    "edge {k} {:?}: appears in {c} faces of pair {:?} (expected 1)",
                    e.gates,
                    pair
                );
            }
        }
    }
    for (pair, (count, el)) in &pairs {
        if *el > 0 && *count > 1 {
            fail!(r, "pair {:?}: {count} faces, {el} of them edge-less (an edge-less face is a whole sheet)", pair);
        }
    }

    // ---------- Stage 6: per-ball face lists and boundedness ----------
    let mut expected = vec![0u32; n];
    for face in &d.faces {
        expected[face.balls[0] as usize] += 1;
        expected[face.balls[1] as usize] += 1;
    }
    let n_visible = visible.iter().filter(|&&v| v).count();
    let mut bounded = 0usize;
    let mut list: Vec<u32> = Vec::new();
    for i in 0..n {
        let info = &d.ball_info[i];
        if info.bounded {
            bounded += 1;
        }
        let bf = d.ball_faces(i);
        if bf.len() as u32 != expected[i] {
            fail!(
                r,
                "ball {i}: ball_faces lists {} faces, but {} faces have it",
                bf.len(),
                expected[i]
            );
        }
        list.clear();
        list.extend_from_slice(bf);
        list.sort_unstable();
        if list.windows(2).any(|w| w[0] == w[1]) {
            fail!(r, "ball {i}: ball_faces lists a face twice: {:?}", bf);
        }
        for &f in bf {
            if !d.faces[f as usize].balls.contains(&(i as u32)) {
                fail!(
                    r,
                    "ball {i}: ball_faces lists face {f} {:?}, which is not its",
                    d.faces[f as usize].balls
                );
            }
            if info.bounded && face_unbounded[f as usize] {
                fail!(r, "ball {i}: marked bounded, but its face {f} {:?} is unbounded (edge-less or with rays/lines)", d.faces[f as usize].balls);
            }
        }
        if visible[i] {
            if n_visible >= 2 && bf.is_empty() {
                fail!(
                    r,
                    "ball {i}: not hidden, {n_visible} balls visible, but it has no face"
                );
            }
            if n_visible == 1 && info.bounded {
                fail!(
                    r,
                    "ball {i}: the only visible ball, its region is all space, but marked bounded"
                );
            }
        }
    }
    if d.ball_face_list.len() < 2 * nf {
        fail!(
            r,
            "counts: ball_face_list has {} entries, expected at least 2 x {nf}",
            d.ball_face_list.len()
        );
    }

    // ---------- Stage 8: vertex-less pieces are whole sheets / whole trisectors ----------
    // Sampled points of edge-less faces and vertex-less edges, and of segments and rays (both
    // below), are judged alike: the deepest ball closer than t beyond the tolerance.
    let grid = if n > brute_limit.min(SAMPLE_BRUTE_LIMIT) {
        Some(Grid::new(balls, &visible))
    } else {
        None
    };
    let worst_intruder = |p: [f64; 3], t: f64, exclude: &[u32]| -> Option<(usize, f64)> {
        let tol = VERTEX_TOL * (scale + t.abs());
        let reach = t + rmax + tol;
        if !(reach > 0.0) {
            return None;
        }
        let mut w: Option<(usize, f64)> = None;
        let mut examine = |j: usize| {
            if hidden[j] || exclude.contains(&(j as u32)) {
                return;
            }
            let slack = norm(sub(p, balls[j].center)) - balls[j].radius - t;
            if slack < -tol && w.map_or(true, |(_, s)| slack < s) {
                w = Some((j, slack));
            }
        };
        match &grid {
            Some(g) => g.for_each_near(p, reach, &mut examine),
            None => (0..n).for_each(&mut examine),
        }
        w
    };
    // An edge-less face has no boundary, so it is the whole bisector sheet of its two balls;
    // a Line or Closed edge has no vertex, so it is the whole trisector of its gates. Sample
    // points of both must have no other ball closer (same tolerance as vertices).
    {
        let worst = &worst_intruder;
        for (f, face) in d.faces.iter().enumerate() {
            if face.edges_count != 0 {
                continue;
            }
            let [a, b] = face.balls;
            for (p, t) in sheet_samples(&balls[a as usize], &balls[b as usize], scale) {
                if let Some((j, slack)) = worst(p, t, &face.balls) {
                    fail!(
                        r,
                        "face {f} {:?}: edge-less, so the whole bisector sheet, but ball {j} is closer at its point {:?} (distance {t:.6e}, by {:.2e})",
                        face.balls,
                        p,
                        -slack
                    );
                    break;
                }
            }
        }
        for (k, e) in d.edges.iter().enumerate() {
            if !matches!(e.kind, EdgeKind::Line | EdgeKind::Closed) {
                continue;
            }
            let g = e.gates.map(|i| &balls[i as usize]);
            let Some(samples) = trisector_samples(g, scale) else {
                continue;
            };
            let form = TriFrame::new(g).map(|f| f.form()).unwrap_or(0.0);
            if (e.kind == EdgeKind::Closed && form < -CONIC_TOL)
                || (e.kind == EdgeKind::Line && form > CONIC_TOL)
            {
                fail!(
                    r,
                    "edge {k} {:?} {:?}: the trisector of its gates is {} (form {form:.3e})",
                    e.gates,
                    e.kind,
                    if form > 0.0 {
                        "an ellipse"
                    } else {
                        "a hyperbola branch"
                    }
                );
            }
            if !samples.iter().any(|s| s.2 == 0.0) {
                fail!(r, "edge {k} {:?} {:?}: the trisector of its gates does not cross their centre plane (no such edge)", e.gates, e.kind);
                continue;
            }
            for (p, t, _) in samples {
                if let Some((j, slack)) = worst(p, t, &e.gates) {
                    fail!(
                        r,
                        "edge {k} {:?} {:?}: vertex-less, so the whole trisector, but ball {j} is closer at its point {:?} (distance {t:.6e}, by {:.2e})",
                        e.gates,
                        e.kind,
                        p,
                        -slack
                    );
                    break;
                }
            }
        }
    }

    // ---------- Stage 9: segments and rays on hyperbola branches ----------
    // A hyperbola-branch trisector is a graph over the height above the gates' centre plane, so
    // the inside of a segment is exactly the heights between its vertices' heights: sample
    // them. A ray leaves its vertex towards one of the two height directions, which must be free
    // all the way (sampled). Rays cannot lie on ellipses. (Arcs of ellipses are not sampled: two
    // arcs join the same two points.)
    {
        let free = &worst_intruder;
        for (k, e) in d.edges.iter().enumerate() {
            if !matches!(e.kind, EdgeKind::Segment | EdgeKind::Ray) || e.start == NONE {
                continue;
            }
            let g = e.gates.map(|i| &balls[i as usize]);
            let Some(f) = TriFrame::new(g) else { continue };
            let form = f.form();
            if e.kind == EdgeKind::Ray && form > CONIC_TOL {
                fail!(
                    r,
                    "edge {k} {:?} Ray: the trisector of its gates is an ellipse (form {form:.3e})",
                    e.gates
                );
                continue;
            }
            if form > -CONIC_TOL {
                continue;
            }
            let ha = f.height(d.vertices[e.start as usize].center);
            if e.kind == EdgeKind::Segment {
                if e.end == NONE {
                    continue;
                }
                let hb = f.height(d.vertices[e.end as usize].center);
                'samples: for frac in [0.25, 0.5, 0.75] {
                    for (p, t) in f.at(ha + frac * (hb - ha)) {
                        if let Some((j, slack)) = free(p, t, &e.gates) {
                            fail!(
                                r,
                                "edge {k} {:?} Segment {}-{}: ball {j} is closer inside it, at {:?} (distance {t:.6e}, by {:.2e})",
                                e.gates,
                                e.start,
                                e.end,
                                p,
                                -slack
                            );
                            break 'samples;
                        }
                    }
                }
            } else {
                let mut blocked = Vec::new();
                for sign in [1.0, -1.0] {
                    let mut hit = None;
                    'dir: for hf in [0.05, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3] {
                        for (p, t) in f.at(ha + sign * hf * scale) {
                            if let Some((j, _)) = free(p, t, &e.gates) {
                                hit = Some((j, p));
                                break 'dir;
                            }
                        }
                    }
                    blocked.push(hit);
                }
                if blocked.iter().all(|b| b.is_some()) {
                    fail!(
                        r,
                        "edge {k} {:?} Ray from {}: neither way from the vertex is free to infinity (ball {} at {:?}, ball {} at {:?})",
                        e.gates,
                        e.start,
                        blocked[0].unwrap().0,
                        blocked[0].unwrap().1,
                        blocked[1].unwrap().0,
                        blocked[1].unwrap().1
                    );
                }
            }
        }
    }

    // ---------- Stage 10: faces that must exist ----------
    // The point between two visible balls at equal distance from both, `c_i + u (r_i + t)` with
    // `t = (D − r_i − r_j)/2`, lies on their sheet; when every other ball is farther (by more than
    // the tolerance) it belongs to their face, so the pair must have one. All pairs up to
    // [`PAIR_ALL_LIMIT`] visible balls, else the pairs closer than `4 r_max` (two grid cells for points).
    {
        let have: std::collections::HashSet<[u32; 2]> = d.faces.iter().map(|f| f.balls).collect();
        let vis: Vec<usize> = (0..n).filter(|&i| visible[i]).collect();
        let use_grid = n > brute_limit.min(SAMPLE_BRUTE_LIMIT);
        let grid = if use_grid {
            Some(Grid::new(balls, &visible))
        } else {
            None
        };
        let test_pair = |i: usize, j: usize, r: &mut Report| {
            let (bi, bj) = (&balls[i], &balls[j]);
            let axis = sub(bj.center, bi.center);
            let dd = norm(axis);
            if !(dd > 0.0) || !(dd > (bi.radius - bj.radius).abs()) {
                return;
            }
            let t = 0.5 * (dd - bi.radius - bj.radius);
            let a = (t + bi.radius) / dd;
            let p = [
                bi.center[0] + axis[0] * a,
                bi.center[1] + axis[1] * a,
                bi.center[2] + axis[2] * a,
            ];
            let tol = VERTEX_TOL * (scale + t.abs());
            let reach = t + rmax + tol;
            let mut free = true;
            let mut examine = |k: usize| {
                if !free || hidden[k] || k == i || k == j {
                    return;
                }
                if norm(sub(p, balls[k].center)) - balls[k].radius - t <= tol {
                    free = false;
                }
            };
            if reach > 0.0 {
                match &grid {
                    Some(g) => g.for_each_near(p, reach, &mut examine),
                    None => (0..n).for_each(&mut examine),
                }
            }
            let key = [i.min(j) as u32, i.max(j) as u32];
            if free && !have.contains(&key) {
                fail!(
                    r,
                    "pair {key:?}: the point {p:?} between them is nearer to them (distance {t:.6e}) than to any other ball, but they share no face"
                );
            }
        };
        if vis.len() <= PAIR_ALL_LIMIT {
            for a in 0..vis.len() {
                for b in a + 1..vis.len() {
                    test_pair(vis[a], vis[b], &mut r);
                }
            }
        } else {
            let g = grid.as_ref().unwrap();
            for &i in &vis {
                let mut near = Vec::new();
                let range = if rmax > 0.0 { 4.0 * rmax } else { 2.0 * g.h };
                g.for_each_near(balls[i].center, range, |j| {
                    if j > i && norm(sub(balls[j].center, balls[i].center)) <= range {
                        near.push(j)
                    }
                });
                for j in near {
                    test_pair(i, j, &mut r);
                }
            }
        }
    }

    // ---------- Stage 7: components ----------
    let mut uf = UnionFind::new(nv);
    let mut vertexless = 0usize;
    for e in &d.edges {
        if e.start == NONE && e.end == NONE {
            vertexless += 1;
        } else if e.start != NONE && e.end != NONE {
            uf.union(e.start, e.end);
        }
    }
    let mut roots = 0usize;
    for v in 0..nv as u32 {
        if uf.find(v) == v {
            roots += 1;
        }
    }
    let components = roots + vertexless;
    if components != d.components as usize {
        fail!(
            r,
            "components: diagram says {}, the edge graph has {components}",
            d.components
        );
    }

    if r.any() {
        return Err(r.finish());
    }
    Ok(CheckSummary {
        balls: n,
        hidden: n - n_visible,
        bounded,
        vertices: nv,
        double_quadruples,
        negative_vertices: negative,
        edges: ne,
        segments,
        rays,
        lines,
        closed,
        faces: nf,
        edgeless_faces: edgeless,
        components,
        scale,
        max_equidistance_error: max_eq,
        min_emptiness_slack: min_slack,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagram::{BallInfo, Edge, Face, Vertex};

    /// Assembles a diagram; ball face lists are derived from the faces.
    fn assemble(
        balls: Vec<Ball>,
        vertices: Vec<Vertex>,
        edges: Vec<Edge>,
        faces: Vec<([u32; 2], Vec<u32>)>,
        hidden_by: Vec<u32>,
        bounded: Vec<bool>,
        components: u32,
    ) -> Diagram {
        let mut face_edge_list = Vec::new();
        let mut fs = Vec::new();
        for (pair, es) in &faces {
            fs.push(Face {
                balls: *pair,
                edges_offset: face_edge_list.len() as u32,
                edges_count: es.len() as u32,
            });
            face_edge_list.extend_from_slice(es);
        }
        let mut ball_face_list = Vec::new();
        let mut ball_info = Vec::new();
        for i in 0..balls.len() {
            let off = ball_face_list.len() as u32;
            for (f, (pair, _)) in faces.iter().enumerate() {
                if pair.contains(&(i as u32)) {
                    ball_face_list.push(f as u32);
                }
            }
            ball_info.push(BallInfo {
                hidden: hidden_by[i] != NONE,
                hidden_by: hidden_by[i],
                bounded: bounded[i],
                faces_offset: off,
                faces_count: ball_face_list.len() as u32 - off,
            });
        }
        Diagram {
            balls,
            vertices,
            edges,
            faces: fs,
            face_edge_list,
            ball_info,
            ball_face_list,
            components,
        }
    }

    const PAIRS: [[u32; 2]; 6] = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];

    /// Four equal balls at the corners of a regular tetrahedron: one vertex, four rays, six faces.
    /// Extra balls (far away or hidden) can be appended with `extra` and `hidden_by`.
    fn tetra_with(extra: Vec<Ball>, extra_hidden_by: Vec<u32>) -> Diagram {
        let mut balls = vec![
            Ball::new([1.0, 1.0, 1.0], 0.5),
            Ball::new([1.0, -1.0, -1.0], 0.5),
            Ball::new([-1.0, 1.0, -1.0], 0.5),
            Ball::new([-1.0, -1.0, 1.0], 0.5),
        ];
        let m = extra.len();
        balls.extend(extra);
        let vertices = vec![Vertex {
            balls: [0, 1, 2, 3],
            sphere: 0,
            center: [0.0; 3],
            radius: 3f64.sqrt() - 0.5,
        }];
        let edges: Vec<Edge> = (0..4u32)
            .map(|k| {
                let g: Vec<u32> = (0..4).filter(|&x| x != k).collect();
                Edge {
                    gates: [g[0], g[1], g[2]],
                    start: 0,
                    end: NONE,
                    kind: EdgeKind::Ray,
                }
            })
            .collect();
        let faces = PAIRS
            .iter()
            .map(|p| (*p, (0..4u32).filter(|k| !p.contains(k)).collect()))
            .collect();
        let mut hidden_by = vec![NONE; 4];
        hidden_by.extend(extra_hidden_by);
        assert_eq!(hidden_by.len(), 4 + m);
        let bounded = vec![false; 4 + m];
        assemble(balls, vertices, edges, faces, hidden_by, bounded, 1)
    }

    fn tetra() -> Diagram {
        tetra_with(vec![], vec![])
    }

    fn big_brothers() -> Diagram {
        let balls = vec![
            Ball::new([-10.5, 0.0, 0.0], 10.0),
            Ball::new([10.5, 0.0, 0.0], 10.0),
            Ball::new([0.0, 0.0, 0.0], 1.0),
        ];
        let edges = vec![Edge {
            gates: [0, 1, 2],
            start: NONE,
            end: NONE,
            kind: EdgeKind::Closed,
        }];
        let faces = vec![([0, 1], vec![0]), ([0, 2], vec![0]), ([1, 2], vec![0])];
        assemble(
            balls,
            vec![],
            edges,
            faces,
            vec![NONE; 3],
            vec![false, false, true],
            1,
        )
    }

    fn expect_violation(d: &Diagram, needle: &str) {
        for limit in [BRUTE_FORCE_LIMIT, 0] {
            match check_with_limit(d, limit) {
                Ok(s) => panic!(
                    "expected a violation containing {needle:?} (limit {limit}), got Ok: {s}"
                ),
                Err(msgs) => assert!(
                    msgs.iter().any(|m| m.contains(needle)),
                    "expected a violation containing {needle:?} (limit {limit}), got:\n{}",
                    msgs.join("\n")
                ),
            }
        }
    }

    fn expect_ok(d: &Diagram) -> CheckSummary {
        let a =
            check_with_limit(d, BRUTE_FORCE_LIMIT).unwrap_or_else(|m| panic!("{}", m.join("\n")));
        let b = check_with_limit(d, 0).unwrap_or_else(|m| panic!("grid: {}", m.join("\n")));
        assert_eq!(a.vertices, b.vertices);
        a
    }

    #[test]
    fn valid_diagrams_pass() {
        let empty = assemble(vec![], vec![], vec![], vec![], vec![], vec![], 0);
        let s = expect_ok(&empty);
        assert_eq!(
            (s.balls, s.vertices, s.edges, s.faces, s.components),
            (0, 0, 0, 0, 0)
        );

        let one = assemble(
            vec![Ball::new([1.0, 2.0, 3.0], 1.0)],
            vec![],
            vec![],
            vec![],
            vec![NONE],
            vec![false],
            0,
        );
        expect_ok(&one);

        let two = assemble(
            vec![Ball::new([0.0; 3], 1.0), Ball::new([3.0, 0.0, 0.0], 1.5)],
            vec![],
            vec![],
            vec![([0, 1], vec![])],
            vec![NONE; 2],
            vec![false; 2],
            0,
        );
        let s = expect_ok(&two);
        assert_eq!((s.faces, s.edgeless_faces), (1, 1));

        let s = expect_ok(&tetra());
        assert_eq!((s.vertices, s.rays, s.faces, s.components), (1, 4, 6, 1));
        assert!(s.max_equidistance_error < 1e-15);

        let s = expect_ok(&big_brothers());
        assert_eq!((s.closed, s.faces, s.bounded), (1, 3, 1));

        // A hidden ball inside ball 0 and a duplicate of ball 1.
        let d = tetra_with(
            vec![
                Ball::new([1.1, 1.0, 1.0], 0.2),
                Ball::new([1.0, -1.0, -1.0], 0.5),
            ],
            vec![0, 1],
        );
        let s = expect_ok(&d);
        assert_eq!(s.hidden, 2);
    }

    #[test]
    fn vertex_violations_fire() {
        let mut d = tetra();
        d.vertices[0].center[0] = 0.01;
        expect_violation(&d, "not equidistant");

        let mut d = tetra();
        d.vertices[0].radius += 1e-3;
        expect_violation(&d, "not equidistant");

        // A fifth ball close to the vertex.
        let mut d = tetra_with(vec![Ball::new([0.1, 0.0, 0.0], 0.3)], vec![NONE]);
        d.ball_info[4].bounded = false;
        expect_violation(&d, "ball 4 is closer");

        // A fifth ball inside the vertex's sphere by far less than the tolerance: only the
        // exact predicate sees it, and only when it is really inside.
        let root3 = 3f64.sqrt();
        for (centre, inside) in [(root3 * (1.0 - 1e-12), true), (root3 * (1.0 + 1e-12), false)] {
            let mut d = tetra_with(vec![Ball::new([centre, 0.0, 0.0], 0.5)], vec![NONE]);
            d.ball_info[4].bounded = false;
            let needle = "reaches into the exact sphere";
            if inside {
                expect_violation(&d, needle);
            } else if let Err(msgs) = check(&d) {
                assert!(!msgs.iter().any(|m| m.contains(needle)), "{}", msgs.join("\n"));
            }
        }

        let mut d = tetra();
        d.vertices[0].balls = [1, 0, 2, 3];
        expect_violation(&d, "not strictly ascending");

        let mut d = tetra();
        d.vertices[0].balls = [0, 1, 2, 9];
        expect_violation(&d, "out of range");

        let mut d = tetra();
        d.vertices[0].sphere = 2;
        expect_violation(&d, "sphere index");

        let mut d = tetra();
        let v = d.vertices[0];
        d.vertices.push(v);
        expect_violation(&d, "duplicate vertex");

        let mut d = tetra();
        d.vertices[0].radius = f64::NAN;
        expect_violation(&d, "not finite");
    }

    #[test]
    fn emptiness_far_vertex_through_grid() {
        // Many balls on a lattice; a vertex far outside with a huge radius whose sphere
        // swallows one of them must be caught by the grid too.
        let mut balls = Vec::new();
        for i in 0..20 {
            for j in 0..20 {
                for k in 0..20 {
                    balls.push(Ball::new(
                        [
                            i as f64 * 2.0,
                            j as f64 * 2.0 + 0.01 * i as f64,
                            k as f64 * 2.0,
                        ],
                        0.7 + 0.01 * ((i * 7 + j * 3 + k) % 11) as f64,
                    ));
                }
            }
        }
        let n = balls.len();
        let rmax = balls.iter().map(|b| b.radius).fold(0.0, f64::max);
        let mut rng = 0x1234_5678_9abc_def0u64;
        let mut next = move || {
            rng = rng.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = rng;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let visible = vec![true; n];
        let grid = Grid::new(&balls, &visible);
        for q in 0..300 {
            let far = if q % 3 == 0 { 200.0 } else { 10.0 };
            let p = [
                next() * far * 2.0 - far + 19.0,
                next() * far * 2.0 - far + 19.0,
                next() * 60.0 - 10.0,
            ];
            let t = next() * 30.0 - 2.0;
            let reach = t + rmax;
            let mut brute: Vec<usize> = (0..n)
                .filter(|&j| norm(sub(p, balls[j].center)) - balls[j].radius < t)
                .collect();
            let mut via_grid = Vec::new();
            grid.for_each_near(p, reach.max(0.0), |j| {
                if norm(sub(p, balls[j].center)) - balls[j].radius < t {
                    via_grid.push(j)
                }
            });
            if !(reach > 0.0) {
                via_grid.clear();
            }
            brute.sort_unstable();
            via_grid.sort_unstable();
            assert_eq!(brute, via_grid, "query {q}: p {p:?} t {t}");
        }
    }

    #[test]
    fn edge_violations_fire() {
        let mut d = tetra();
        d.edges[0].end = 0;
        expect_violation(&d, "inconsistent with start");

        let mut d = tetra();
        d.edges[0].kind = EdgeKind::Line;
        expect_violation(&d, "inconsistent with start");

        let mut d = tetra();
        d.edges[0].start = 7;
        expect_violation(&d, "out of range");

        let mut d = tetra();
        d.edges[0].gates = [1, 3, 2];
        expect_violation(&d, "not strictly ascending");

        // A duplicated edge: degree 5 and one edge too many in faces.
        let mut d = tetra();
        let e = d.edges[0];
        d.edges.push(e);
        expect_violation(&d, "degree 5");

        // Edge 0 relabelled to the triple of edge 1: triple (0,2,3) twice, (1,2,3) missing.
        let mut d = tetra();
        d.edges[0].gates = [0, 2, 3];
        expect_violation(&d, "appears 2 times");
        expect_violation(&d, "appears 0 times");

        // A segment from the vertex to itself counts twice.
        let mut d = tetra();
        d.edges[0].kind = EdgeKind::Segment;
        d.edges[0].end = 0;
        expect_violation(&d, "degree 5");

        // Gates not among the vertex balls: needs a fifth ball.
        let mut d = tetra_with(vec![Ball::new([30.0, 0.0, 0.0], 0.5)], vec![NONE]);
        d.edges[0].gates = [1, 2, 4];
        expect_violation(&d, "not among the balls");

        let mut d = tetra();
        d.components = 2;
        expect_violation(&d, "components");
    }

    #[test]
    fn face_violations_fire() {
        // Drop edge 0 from the face (1,2): edge 0 in only 2 faces, face (1,2) does not close.
        let mut d = tetra();
        let f = d.faces.iter().position(|f| f.balls == [1, 2]).unwrap();
        let off = d.faces[f].edges_offset as usize;
        let pos = d.face_edge_list[off..off + 2]
            .iter()
            .position(|&e| e == 0)
            .unwrap();
        d.face_edge_list[off + pos] = d.face_edge_list[off + 1 - pos];
        expect_violation(&d, "appears in 2 faces");
        expect_violation(&d, "of pair [1, 2]");

        // A face lists an edge that is not between its balls.
        let mut d = tetra();
        let f = d.faces.iter().position(|f| f.balls == [0, 1]).unwrap();
        let off = d.faces[f].edges_offset as usize;
        d.face_edge_list[off] = 0; // edge 0 has gates (1,2,3)
        expect_violation(&d, "do not include both its balls");

        // An odd number of edge ends at a vertex: shorten a face to one edge.
        let mut d = tetra();
        d.faces[0].edges_count = 1;
        expect_violation(&d, "(odd)");

        // Face balls not ascending.
        let mut d = tetra();
        d.faces[0].balls = [1, 0];
        expect_violation(&d, "not strictly ascending");

        // Face range out of bounds.
        let mut d = tetra();
        d.faces[5].edges_count = 100;
        expect_violation(&d, "beyond face_edge_list");

        // A duplicated edge-less face.
        let mut two = assemble(
            vec![Ball::new([0.0; 3], 1.0), Ball::new([3.0, 0.0, 0.0], 1.5)],
            vec![],
            vec![],
            vec![([0, 1], vec![]), ([0, 1], vec![])],
            vec![NONE; 2],
            vec![false; 2],
            0,
        );
        expect_violation(&two, "edge-less");
        two.faces.pop();
        two.ball_info[0].faces_count = 1;
        two.ball_info[1].faces_offset = 1;
        two.ball_info[1].faces_count = 1;
        two.ball_face_list = vec![0, 0];
        expect_ok(&two);
    }

    #[test]
    fn ball_violations_fire() {
        // Ball face list missing a face.
        let mut d = tetra();
        d.ball_info[0].faces_count -= 1;
        expect_violation(&d, "ball_faces lists 2 faces");

        // Ball face list naming a foreign face.
        let mut d = tetra();
        let off = d.ball_info[3].faces_offset as usize;
        d.ball_face_list[off] = 0; // face (0,1)
        expect_violation(&d, "which is not its");

        // Bounded flag on an unbounded region.
        let mut d = tetra();
        d.ball_info[2].bounded = true;
        expect_violation(&d, "marked bounded");

        // A hidden ball that is not contained.
        let d = tetra_with(vec![Ball::new([1.1, 1.0, 1.0], 0.6)], vec![0]);
        expect_violation(&d, "does not contain it");

        // A contained ball that is not hidden.
        let d = tetra_with(vec![Ball::new([1.1, 1.0, 1.0], 0.2)], vec![NONE]);
        expect_violation(&d, "is inside ball 0");

        // Two visible duplicates.
        let d = tetra_with(vec![Ball::new([1.0, 1.0, 1.0], 0.5)], vec![NONE]);
        expect_violation(&d, "is inside ball 0");

        // Two duplicates hiding each other.
        let d = tetra_with(vec![Ball::new([1.0, 1.0, 1.0], 0.5)], vec![0]);
        let mut d2 = d.clone();
        d2.ball_info[0].hidden = true;
        d2.ball_info[0].hidden_by = 4;
        expect_violation(&d2, "never reaches");
        expect_violation(&d2, "uses hidden ball 0");

        // A hidden ball with hidden_by = NONE or itself.
        let mut d3 = d.clone();
        d3.ball_info[4].hidden_by = NONE;
        expect_violation(&d3, "is not another ball");
        let mut d3 = d.clone();
        d3.ball_info[4].hidden_by = 4;
        expect_violation(&d3, "is not another ball");
        let mut d3 = d.clone();
        d3.ball_info[4].hidden = false;
        expect_violation(&d3, "not hidden but hidden_by");

        // ball_info of the wrong length.
        let mut d = tetra();
        d.ball_info.pop();
        expect_violation(&d, "ball_info has 3 entries");

        // Only visible ball marked bounded.
        let one = assemble(
            vec![Ball::new([1.0, 2.0, 3.0], 1.0)],
            vec![],
            vec![],
            vec![],
            vec![NONE],
            vec![true],
            0,
        );
        expect_violation(&one, "only visible ball");
    }

    #[test]
    fn closed_edge_violations_fire() {
        let mut d = big_brothers();
        d.edges[0].kind = EdgeKind::Ray;
        expect_violation(&d, "inconsistent with start");
        let mut d = big_brothers();
        d.components = 0;
        expect_violation(&d, "components");
        let mut d = big_brothers();
        d.edges[0].kind = EdgeKind::Line;
        d.ball_info[2].bounded = true;
        expect_violation(&d, "marked bounded");
    }

    fn triangle(extra: Vec<Ball>) -> Diagram {
        let mut balls = vec![
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([4.0, 0.5, 0.0], 1.0),
            Ball::new([1.0, 3.7, 0.4], 1.0),
        ];
        let m = extra.len();
        balls.extend(extra);
        let edges = vec![Edge {
            gates: [0, 1, 2],
            start: NONE,
            end: NONE,
            kind: EdgeKind::Line,
        }];
        let faces = vec![([0, 1], vec![0]), ([0, 2], vec![0]), ([1, 2], vec![0])];
        assemble(
            balls,
            vec![],
            edges,
            faces,
            vec![NONE; 3 + m],
            vec![false; 3 + m],
            1,
        )
    }

    #[test]
    fn vertexless_pieces_are_sampled() {
        expect_ok(&triangle(vec![]));
        // A ball far above the triangle's plane, on its trisector line (equal radii: the line
        // through the circumcentre along the normal), takes part of the edge.
        let d = triangle(vec![]);
        let n = cross(
            sub(d.balls[1].center, d.balls[0].center),
            sub(d.balls[2].center, d.balls[0].center),
        );
        let nn = norm(n);
        let samples = trisector_samples(
            [&d.balls[0], &d.balls[1], &d.balls[2]],
            scene_scale(&d.balls),
        )
        .unwrap();
        let (p0, t0, _) = samples.iter().find(|s| s.2 == 0.0).copied().unwrap();
        assert!(t0 > 0.0);
        for &(p, t, _) in &samples {
            for b in &d.balls {
                assert!(
                    (norm(sub(p, b.center)) - b.radius - t).abs() < 1e-9,
                    "trisector sample off: {p:?}"
                );
            }
        }
        let far = [
            p0[0] + n[0] / nn * 30.0,
            p0[1] + n[1] / nn * 30.0,
            p0[2] + n[2] / nn * 30.0,
        ];
        let d = triangle(vec![Ball::new(far, 1.0)]);
        expect_violation(&d, "vertex-less, so the whole trisector");

        // Two balls with an edge-less face and a third ball sitting on that sheet.
        let two = |extra: Vec<Ball>| {
            let mut balls = vec![Ball::new([0.0; 3], 1.0), Ball::new([3.0, 0.0, 0.0], 1.5)];
            let m = extra.len();
            balls.extend(extra);
            assemble(
                balls,
                vec![],
                vec![],
                vec![([0, 1], vec![])],
                vec![NONE; 2 + m],
                vec![false; 2 + m],
                0,
            )
        };
        let samples = sheet_samples(
            &Ball::new([0.0; 3], 1.0),
            &Ball::new([3.0, 0.0, 0.0], 1.5),
            5.0,
        );
        for &(p, t) in &samples {
            let da = norm(p) - 1.0;
            let db = norm(sub(p, [3.0, 0.0, 0.0])) - 1.5;
            assert!(
                (da - t).abs() < 1e-9 && (db - t).abs() < 1e-9,
                "sheet sample off: {p:?} {da} {db}"
            );
        }
        expect_violation(
            &two(vec![Ball::new([1.25, 0.0, 0.0], 0.2)]),
            "edge-less, so the whole bisector sheet",
        );
        // A far ball does not disturb the sample near the centre... but the sheet is infinite:
        // one far away on the sheet does.
        expect_violation(
            &two(vec![Ball::new([1.25, 50.0, 0.0], 2.0)]),
            "edge-less, so the whole bisector sheet",
        );
    }

    /// Adds a visible ball that takes part in nothing (the diagram is then wrong near it).
    fn with_intruder(d: &Diagram, b: Ball) -> Diagram {
        let mut bad = d.clone();
        bad.balls.push(b);
        bad.ball_info.push(BallInfo {
            hidden: false,
            hidden_by: NONE,
            bounded: false,
            faces_offset: bad.ball_face_list.len() as u32,
            faces_count: 0,
        });
        bad
    }

    #[test]
    fn segments_and_rays_are_sampled() {
        // A diagram from the tracer for a sparse set, then a ball dropped onto one of its edges.
        let mut z = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            (z >> 11) as f64 / (1u64 << 53) as f64
        };
        let balls: Vec<Ball> = (0..14)
            .map(|_| {
                Ball::new(
                    [next() * 10.0, next() * 10.0, next() * 10.0],
                    0.1 + 0.4 * next(),
                )
            })
            .collect();
        let d = Diagram::build(&balls, &crate::Options::default()).expect("build");
        expect_ok(&d);
        let scale = scene_scale(&d.balls);
        let frame = |e: &Edge| TriFrame::new(e.gates.map(|i| &d.balls[i as usize]));
        // A segment on a hyperbola branch with a positive distance inside.
        let mid = d
            .edges
            .iter()
            .filter(|e| e.kind == EdgeKind::Segment)
            .filter_map(|e| {
                let f = frame(e)?;
                if f.form() > -1e-3 {
                    return None;
                }
                let ha = f.height(d.vertices[e.start as usize].center);
                let hb = f.height(d.vertices[e.end as usize].center);
                let mid = *f.at(0.5 * (ha + hb)).first()?;
                (mid.1 > 0.05).then_some(mid)
            })
            .next()
            .expect("a hyperbolic segment");
        expect_violation(
            &with_intruder(&d, Ball::new(mid.0, 0.0)),
            "is closer inside it",
        );
        // A ray on a hyperbola branch: block its free way far out.
        let (e, f) = d
            .edges
            .iter()
            .filter(|e| e.kind == EdgeKind::Ray)
            .find_map(|e| frame(e).filter(|f| f.form() < -1e-3).map(|f| (*e, f)))
            .expect("a hyperbolic ray");
        let ha = f.height(d.vertices[e.start as usize].center);
        let mut placed = false;
        for sign in [1.0, -1.0] {
            let pts: Vec<_> = [0.05, 0.3, 1.0, 3.0, 10.0]
                .iter()
                .flat_map(|hf| f.at(ha + sign * hf * scale))
                .collect();
            let all_free = pts.iter().all(|(p, t)| {
                d.balls.iter().enumerate().all(|(j, b)| {
                    e.gates.contains(&(j as u32)) || norm(sub(*p, b.center)) - b.radius >= *t - 1e-9
                })
            });
            if all_free && !placed {
                let far = f.at(ha + sign * 10.0 * scale)[0];
                expect_violation(
                    &with_intruder(&d, Ball::new(far.0, 0.0)),
                    "neither way from the vertex is free",
                );
                placed = true;
            }
        }
        assert!(placed, "found the free way of the ray");
        // Kinds against conic types: a Line edge on an ellipse, a Closed edge on a hyperbola.
        let mut bb = big_brothers();
        bb.balls[2].center = [0.0, 0.3, 0.0]; // off the axis: an ellipse, not collinear
        assert!(
            TriFrame::new([&bb.balls[0], &bb.balls[1], &bb.balls[2]])
                .unwrap()
                .form()
                > 0.0
        );
        bb.edges[0].kind = EdgeKind::Line;
        expect_violation(&bb, "is an ellipse");
        let mut tri = triangle(vec![]);
        tri.edges[0].kind = EdgeKind::Closed;
        expect_violation(&tri, "is a hyperbola branch");
    }

    #[test]
    fn missing_faces_fire() {
        // Drop face (0,1) of the tetrahedron (and its list entries): its midpoint is free.
        let mut d = tetra();
        let f = d.faces.iter().position(|f| f.balls == [0, 1]).unwrap();
        d.faces[f].edges_count = 0;
        d.faces[f].balls = [2, 3];
        expect_violation(&d, "pair [0, 1]: the point");
        // Collinear equal balls without the face between the middle two.
        let balls: Vec<Ball> = [0.0, 3.0, 7.0]
            .iter()
            .map(|&x| Ball::new([x, 0.0, 0.0], 1.0))
            .collect();
        let d = assemble(
            balls,
            vec![],
            vec![],
            vec![([0, 1], vec![])],
            vec![NONE; 3],
            vec![false; 3],
            0,
        );
        expect_violation(&d, "pair [1, 2]: the point");
    }

    #[test]
    fn messages_are_capped() {
        let mut d = tetra();
        for v in 0..200 {
            let mut x = d.vertices[0];
            x.center = [v as f64, 0.0, 0.0];
            x.sphere = 0;
            d.vertices.push(x);
        }
        let msgs = check(&d).unwrap_err();
        assert!(msgs.len() <= MAX_MESSAGES + 1, "{} messages", msgs.len());
        assert!(msgs.last().unwrap().contains("more violation"));
    }

    #[test]
    #[should_panic(expected = "invalid diagram")]
    fn assert_valid_panics() {
        let mut d = tetra();
        d.components = 5;
        assert_valid(&d);
    }
}
