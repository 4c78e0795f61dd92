//! Shared test helpers: a deterministic RNG, ball generators, an `.xyzr` parser, and an
//! independent brute-force enumerator of Voronoi vertices (its own tangent-sphere solver, not
//! the crate's).
#![allow(dead_code)]

use evd::{Ball, Diagram, Error, Options};
use std::collections::BTreeMap;
use std::fmt::Write as _;

// ---------------------------------------------------------------------------------------------
// Random numbers and generators
// ---------------------------------------------------------------------------------------------

/// splitmix64.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 0xd1b5_4a32_d192_ed03)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.f64()
    }
}

/// `n` balls with centres uniform in `[0, side]^3` and radii uniform in `[rmin, rmax]`.
pub fn random_balls(rng: &mut Rng, n: usize, side: f64, rmin: f64, rmax: f64) -> Vec<Ball> {
    (0..n)
        .map(|_| {
            let c = [
                rng.range(0.0, side),
                rng.range(0.0, side),
                rng.range(0.0, side),
            ];
            Ball::new(c, rng.range(rmin, rmax))
        })
        .collect()
}

/// Molecule-like: radii in [1.2, 1.9], one ball per 18 Å^3 in a cube.
pub fn molecular_balls(rng: &mut Rng, n: usize) -> Vec<Ball> {
    let side = (18.0 * n as f64).cbrt();
    random_balls(rng, n, side, 1.2, 1.9)
}

/// Parses `x y z r` lines (blank lines and `#` comments skipped).
pub fn parse_xyzr(text: &str) -> Result<Vec<Ball>, String> {
    let mut out = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|w| {
                w.parse::<f64>()
                    .map_err(|e| format!("line {}: {e}: {line:?}", ln + 1))
            })
            .collect::<Result<_, _>>()?;
        if v.len() < 4 {
            return Err(format!("line {}: expected x y z r, got {line:?}", ln + 1));
        }
        out.push(Ball::new([v[0], v[1], v[2]], v[3]));
    }
    Ok(out)
}

/// The balls as Rust source, for pasting a failing case into a test.
pub fn format_balls(balls: &[Ball]) -> String {
    let mut s = String::from("vec![\n");
    for b in balls {
        let _ = writeln!(
            s,
            "    Ball::new([{:?}, {:?}, {:?}], {:?}),",
            b.center[0], b.center[1], b.center[2], b.radius
        );
    }
    s.push(']');
    s
}

// ---------------------------------------------------------------------------------------------
// Small vector helpers
// ---------------------------------------------------------------------------------------------

pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

/// Scene scale: the checker's (bounding-box diagonal of the centres plus the largest radius).
pub use evd::check::scene_scale;

// ---------------------------------------------------------------------------------------------
// Tangent spheres of four balls (independent solver)
// ---------------------------------------------------------------------------------------------

/// A sphere tangent to four balls: `|center − c_i| − r_i = radius` for all four.
#[derive(Clone, Copy, Debug)]
pub struct Sphere {
    pub center: [f64; 3],
    pub radius: f64,
    /// The root is close to a double root or to the validity limit `radius + r_i = 0`: whether
    /// it exists is not decidable in f64.
    pub shaky: bool,
}

#[derive(Clone, Debug, Default)]
pub struct Tangency {
    pub spheres: Vec<Sphere>,
    /// The linear system has rank < 3 (e.g. collinear centres): no isolated solutions.
    pub degenerate: bool,
}

fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// Solves the 4x4 system `m x = y` by Gaussian elimination with partial pivoting.
fn solve4(mut m: [[f64; 4]; 4], mut y: [f64; 4]) -> Option<[f64; 4]> {
    for col in 0..4 {
        let piv =
            (col..4).max_by(|&a, &b| m[a][col].abs().partial_cmp(&m[b][col].abs()).unwrap())?;
        if m[piv][col].abs() < 1e-300 {
            return None;
        }
        m.swap(col, piv);
        y.swap(col, piv);
        for row in col + 1..4 {
            let f = m[row][col] / m[col][col];
            for k in col..4 {
                m[row][k] -= f * m[col][k];
            }
            y[row] -= f * y[col];
        }
    }
    let mut x = [0.0; 4];
    for row in (0..4).rev() {
        let mut s = y[row];
        for k in row + 1..4 {
            s -= m[row][k] * x[k];
        }
        x[row] = s / m[row][row];
    }
    Some(x)
}

fn residual(b: &[&Ball; 4], x: [f64; 3], t: f64) -> f64 {
    b.iter()
        .map(|bi| (dist(x, bi.center) - bi.radius - t).abs())
        .fold(0.0, f64::max)
}

/// Newton refinement of `|x − c_i| − r_i − t = 0`, i = 0..3; keeps the better of start and result.
fn refine(b: &[&Ball; 4], mut x: [f64; 3], mut t: f64) -> ([f64; 3], f64) {
    let mut res = residual(b, x, t);
    for _ in 0..4 {
        if res == 0.0 {
            break;
        }
        let mut m = [[0.0; 4]; 4];
        let mut y = [0.0; 4];
        for i in 0..4 {
            let dv = sub(x, b[i].center);
            let dn = norm(dv);
            if dn < 1e-300 {
                return (x, t);
            }
            m[i] = [dv[0] / dn, dv[1] / dn, dv[2] / dn, -1.0];
            y[i] = -(dn - b[i].radius - t);
        }
        let Some(step) = solve4(m, y) else { break };
        let nx = [x[0] + step[0], x[1] + step[1], x[2] + step[2]];
        let nt = t + step[3];
        let nres = residual(b, nx, nt);
        if !(nres < res) {
            break;
        }
        x = nx;
        t = nt;
        res = nres;
    }
    (x, t)
}

/// Points of the line `{y : rows · y = beta}` in (x, s) space (normalized units) that lie on
/// the cone `|x|² = s²`: `(x, s, near_double_root)`. `None` when the rows have rank < 3 (or
/// the whole line lies on the cone).
fn line_cone(rows: &[[f64; 4]; 3], beta: &[f64; 3]) -> Option<Vec<([f64; 3], f64, bool)>> {
    let q = cross4(rows);
    let qn = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(qn > 1e-11) {
        return None;
    }
    // Particular solution: the variable with the largest null-vector component set to 0; the
    // remaining 3x3 system has determinant ±q[k] (the largest minor), solved by Cramer's rule.
    let k = (0..4)
        .max_by(|&a, &b| q[a].abs().partial_cmp(&q[b].abs()).unwrap())
        .unwrap();
    let a0 = drop(k, &rows[0]);
    let a1 = drop(k, &rows[1]);
    let a2 = drop(k, &rows[2]);
    let det = det3(a0, a1, a2);
    let col = |m: [f64; 3], j: usize, v: f64| {
        let mut m = m;
        m[j] = v;
        m
    };
    let mut y = [0.0; 3];
    for j in 0..3 {
        y[j] = det3(
            col(a0, j, beta[0]),
            col(a1, j, beta[1]),
            col(a2, j, beta[2]),
        ) / det;
    }
    let mut p = [0.0; 4];
    let mut jj = 0;
    for c in 0..4 {
        if c != k {
            p[c] = y[jj];
            jj += 1;
        }
    }
    let qh = [q[0] / qn, q[1] / qn, q[2] / qn, q[3] / qn];
    let px = [p[0], p[1], p[2]];
    let qx = [qh[0], qh[1], qh[2]];
    let qa = dot(qx, qx) - qh[3] * qh[3];
    let qb = 2.0 * (dot(px, qx) - p[3] * qh[3]);
    let qc = dot(px, px) - p[3] * p[3];
    let disc = qb * qb - 4.0 * qa * qc;
    let size = qb * qb + (4.0 * qa * qc).abs();
    let mut roots: Vec<(f64, bool)> = Vec::new();
    if disc < 0.0 {
        if disc > -ROOT_SHAKY * size && qa != 0.0 {
            roots.push((-qb / (2.0 * qa), true));
        }
    } else {
        let near_double = disc < ROOT_SHAKY * size;
        let sq = disc.sqrt();
        let qq = -0.5 * (qb + if qb >= 0.0 { sq } else { -sq });
        if qq != 0.0 {
            roots.push((qc / qq, near_double));
        }
        if qa != 0.0 {
            roots.push((qq / qa, near_double));
        }
        if qq == 0.0 && qa == 0.0 {
            // qb = 0 and qc = 0 with a vanishing leading coefficient: infinitely many (or none).
            return if qc == 0.0 { None } else { Some(vec![]) };
        }
    }
    let mut out = Vec::new();
    for (lam, shaky) in roots {
        if !lam.is_finite() || lam.abs() > 1e12 {
            continue;
        }
        let xs = [
            px[0] + lam * qx[0],
            px[1] + lam * qx[1],
            px[2] + lam * qx[2],
        ];
        out.push((xs, p[3] + lam * qh[3], shaky));
    }
    Some(out)
}

/// Relative threshold for near-double roots and near-invalid roots.
const ROOT_SHAKY: f64 = 1e-9;

/// All spheres tangent to the four balls with `radius + r_i ≥ 0` for each (0, 1 or 2).
///
/// Translating to `c_0` and writing `s = t + r_0`, the differences of the four sphere equations
/// are linear: `d_i · x + e_i s = (|d_i|² − e_i²)/2` (i = 1..3, `d_i = c_i − c_0`,
/// `e_i = r_i − r_0`), a 3x4 system whose solutions are a line `p + λ q` in (x, s) space (q
/// spans the null space: the 4D cross product of the rows). Substituting into `|x|² = s²` gives
/// a quadratic in λ (linear when its leading coefficient vanishes). This also covers coplanar
/// centres, where q is the plane normal. Roots are polished by Newton's method on the original
/// equations.
pub fn tangent_spheres(b: [&Ball; 4]) -> Tangency {
    let c0 = b[0].center;
    let r0 = b[0].radius;
    let d: Vec<[f64; 3]> = (1..4).map(|i| sub(b[i].center, c0)).collect();
    let e: Vec<f64> = (1..4).map(|i| b[i].radius - r0).collect();
    let lloc = d.iter().map(|v| norm(*v)).fold(0.0, f64::max);
    if !(lloc > 0.0) {
        return Tangency {
            spheres: vec![],
            degenerate: true,
        };
    }
    let rows: Vec<[f64; 4]> = (0..3)
        .map(|i| [d[i][0] / lloc, d[i][1] / lloc, d[i][2] / lloc, e[i] / lloc])
        .collect();
    let beta: Vec<f64> = rows
        .iter()
        .map(|m| 0.5 * (m[0] * m[0] + m[1] * m[1] + m[2] * m[2] - m[3] * m[3]))
        .collect();
    let rows3 = [rows[0], rows[1], rows[2]];
    let beta3 = [beta[0], beta[1], beta[2]];
    let Some(points) = line_cone(&rows3, &beta3) else {
        return Tangency {
            spheres: vec![],
            degenerate: true,
        };
    };
    let mut spheres = Vec::new();
    for (xs, s, shaky_root) in points {
        // Validity: s ≥ 0 and s + e_i ≥ 0 (the tangency distances are non-negative).
        let minv = (0..3).map(|i| s + rows[i][3]).fold(s, f64::min);
        let shaky_valid = minv.abs() <= ROOT_SHAKY * (1.0 + s.abs());
        if minv < 0.0 && !shaky_valid {
            continue;
        }
        let x = [
            c0[0] + xs[0] * lloc,
            c0[1] + xs[1] * lloc,
            c0[2] + xs[2] * lloc,
        ];
        let t = s * lloc - r0;
        let (x, t) = if minv >= 0.0 {
            refine(&b, x, t)
        } else {
            (x, t)
        };
        spheres.push(Sphere {
            center: x,
            radius: t,
            shaky: shaky_root || shaky_valid,
        });
    }
    Tangency {
        spheres,
        degenerate: false,
    }
}

/// A row without its k-th column.
fn drop(k: usize, row: &[f64; 4]) -> [f64; 3] {
    let mut o = [0.0; 3];
    let mut j = 0;
    for (c, &v) in row.iter().enumerate() {
        if c != k {
            o[j] = v;
            j += 1;
        }
    }
    o
}

/// The 4D cross product: a vector orthogonal to the three rows (`(−1)^k ·` minor k).
fn cross4(rows: &[[f64; 4]; 3]) -> [f64; 4] {
    let minor = |k: usize| det3(drop(k, &rows[0]), drop(k, &rows[1]), drop(k, &rows[2]));
    [minor(0), -minor(1), minor(2), -minor(3)]
}

/// A probe of the trisector of three balls (the points equidistant from them).
#[derive(Clone, Debug, Default)]
pub struct Trisector {
    /// Its points in the plane of the three centres (a connected trisector, being symmetric
    /// about that plane, crosses it): 0, 1 or 2, as spheres tangent to the three balls.
    pub points: Vec<Sphere>,
    /// `Some(true)` for an ellipse (a closed edge), `Some(false)` for a hyperbola branch (a line),
    /// `None` when it is too close to a parabola to tell.
    pub closed: Option<bool>,
    /// Collinear centres (the trisector is a circle about the axis): not probed.
    pub degenerate: bool,
}

/// Probes the trisector of three balls. With `s = t + r_0` and `c_0` at the origin, the
/// trisector is the x-projection of the plane `W = {d_i·x + e_i s = β_i, i = 1, 2}` in (x, s)
/// space cut by the cone `|x|² = s²`: an ellipse when the form `|w_x|² − w_s²` is positive
/// definite on W's directions, else a hyperbola (parabola at the boundary). The direction
/// `(n, 0)` (n the centre plane's normal) lies in W with form value 1; the other, orthogonal
/// direction is the 4D cross product of the two rows and `(n, 0)`, so the sign of its form
/// value decides. The points in the centre plane solve the 3x4 system with `n·x = 0` added.
pub fn trisector(b: [&Ball; 3]) -> Trisector {
    let c0 = b[0].center;
    let r0 = b[0].radius;
    let d = [sub(b[1].center, c0), sub(b[2].center, c0)];
    let e = [b[1].radius - r0, b[2].radius - r0];
    let lloc = norm(d[0]).max(norm(d[1]));
    if !(lloc > 0.0) {
        return Trisector {
            degenerate: true,
            ..Default::default()
        };
    }
    let r = |i: usize| [d[i][0] / lloc, d[i][1] / lloc, d[i][2] / lloc, e[i] / lloc];
    let (r1, r2) = (r(0), r(1));
    let nv = [
        r1[1] * r2[2] - r1[2] * r2[1],
        r1[2] * r2[0] - r1[0] * r2[2],
        r1[0] * r2[1] - r1[1] * r2[0],
    ];
    let nn = norm(nv);
    if !(nn > 1e-9) {
        return Trisector {
            degenerate: true,
            ..Default::default()
        };
    }
    let w1 = [nv[0] / nn, nv[1] / nn, nv[2] / nn, 0.0];
    let w2 = cross4(&[r1, r2, w1]);
    let w2n = w2.iter().map(|v| v * v).sum::<f64>();
    let form = (w2[0] * w2[0] + w2[1] * w2[1] + w2[2] * w2[2] - w2[3] * w2[3]) / w2n;
    let closed = if form > 1e-9 {
        Some(true)
    } else if form < -1e-9 {
        Some(false)
    } else {
        None
    };
    let beta = |m: &[f64; 4]| 0.5 * (m[0] * m[0] + m[1] * m[1] + m[2] * m[2] - m[3] * m[3]);
    let Some(pts) = line_cone(&[r1, r2, w1], &[beta(&r1), beta(&r2), 0.0]) else {
        return Trisector {
            degenerate: true,
            closed,
            ..Default::default()
        };
    };
    let mut points = Vec::new();
    for (xs, s, shaky_root) in pts {
        let minv = s.min(s + r1[3]).min(s + r2[3]);
        let shaky_valid = minv.abs() <= ROOT_SHAKY * (1.0 + s.abs());
        if minv < 0.0 && !shaky_valid {
            continue;
        }
        let x = [
            c0[0] + xs[0] * lloc,
            c0[1] + xs[1] * lloc,
            c0[2] + xs[2] * lloc,
        ];
        points.push(Sphere {
            center: x,
            radius: s * lloc - r0,
            shaky: shaky_root || shaky_valid,
        });
    }
    Trisector {
        points,
        closed,
        degenerate: false,
    }
}

// ---------------------------------------------------------------------------------------------
// Hidden balls and brute-force vertices
// ---------------------------------------------------------------------------------------------

/// Relative tolerance for "this verdict is a tie": skip rather than compare.
pub const TIE_TOL: f64 = 1e-9;
/// Relative tolerance for matching vertex centres and radii.
pub const MATCH_TOL: f64 = 1e-9;

#[derive(Clone, Debug)]
pub struct BfVertex {
    pub balls: [u32; 4],
    pub center: [f64; 3],
    pub radius: f64,
}

#[derive(Clone, Debug)]
pub struct BruteForce {
    pub scale: f64,
    /// Ball inside another (|c_i − c_j| + r_i ≤ r_j); of exact duplicates the lowest index stays.
    pub hidden: Vec<bool>,
    /// Representative of each ball's group of exact duplicates (the lowest index).
    pub rep: Vec<u32>,
    /// Balls whose hidden verdict is within tolerance of internal tangency (not exact).
    pub ambiguous_hidden: Vec<u32>,
    pub vertices: Vec<BfVertex>,
    /// Quadruples whose verdict is a near-tie; excluded from comparisons.
    pub ties: Vec<[u32; 4]>,
    /// Quadruples of visible balls with a rank-deficient system (no isolated tangent spheres).
    pub degenerate_quads: usize,
    /// Expected vertex-less edges: triples in no vertex whose whole trisector is free.
    pub free_edges: Vec<BfEdge>,
    /// Triples not compared: near-ties, collinear centres, or part of a tie quadruple.
    pub skip_triples: std::collections::BTreeSet<[u32; 3]>,
}

/// An expected vertex-less edge (kind Closed or Line).
#[derive(Clone, Debug)]
pub struct BfEdge {
    pub gates: [u32; 3],
    /// `Some(true)`: Closed, `Some(false)`: Line, `None`: near a parabola, kind not compared.
    pub closed: Option<bool>,
}

fn triples_of(q: [u32; 4]) -> [[u32; 3]; 4] {
    [
        [q[1], q[2], q[3]],
        [q[0], q[2], q[3]],
        [q[0], q[1], q[3]],
        [q[0], q[1], q[2]],
    ]
}

pub fn hidden_balls(balls: &[Ball]) -> (Vec<bool>, Vec<u32>, Vec<u32>) {
    let n = balls.len();
    let l = scene_scale(balls);
    let mut hidden = vec![false; n];
    let mut rep: Vec<u32> = (0..n as u32).collect();
    let mut ambiguous = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if i == j {
                continue;
            }
            let (bi, bj) = (&balls[i], &balls[j]);
            if bi.center == bj.center && bi.radius == bj.radius {
                if j < i {
                    hidden[i] = true;
                    rep[i] = rep[i].min(j as u32);
                }
                continue;
            }
            let out = dist(bi.center, bj.center) + bi.radius - bj.radius;
            if out <= 0.0 {
                hidden[i] = true;
            }
            if out.abs() <= 1e-12 * l && out != 0.0 {
                ambiguous.push(i as u32);
            }
        }
    }
    ambiguous.sort_unstable();
    ambiguous.dedup();
    (hidden, rep, ambiguous)
}

/// Enumerates the Voronoi vertices by brute force: every quadruple of visible balls, every
/// tangent sphere, kept when no other visible ball is closer (ties reported, not decided).
pub fn brute_force(balls: &[Ball]) -> BruteForce {
    let scale = scene_scale(balls);
    let (hidden, rep, ambiguous_hidden) = hidden_balls(balls);
    let vis: Vec<usize> = (0..balls.len()).filter(|&i| !hidden[i]).collect();
    let mut vertices = Vec::new();
    let mut ties = Vec::new();
    let mut degenerate_quads = 0;
    let m = vis.len();
    for a in 0..m {
        for b in a + 1..m {
            for c in b + 1..m {
                for dd in c + 1..m {
                    let quad = [vis[a], vis[b], vis[c], vis[dd]];
                    let tg = tangent_spheres([
                        &balls[quad[0]],
                        &balls[quad[1]],
                        &balls[quad[2]],
                        &balls[quad[3]],
                    ]);
                    if tg.degenerate {
                        degenerate_quads += 1;
                        continue;
                    }
                    let key = [
                        quad[0] as u32,
                        quad[1] as u32,
                        quad[2] as u32,
                        quad[3] as u32,
                    ];
                    let mut tie = false;
                    let mut found = Vec::new();
                    for s in &tg.spheres {
                        let tol = TIE_TOL * (scale + s.radius.abs());
                        let mut margin = f64::INFINITY;
                        for &j in &vis {
                            if quad.contains(&j) {
                                continue;
                            }
                            let mj = dist(s.center, balls[j].center) - balls[j].radius - s.radius;
                            margin = margin.min(mj);
                            if margin < -tol {
                                break;
                            }
                        }
                        if margin < -tol {
                            continue;
                        }
                        if s.shaky || margin <= tol {
                            tie = true;
                        } else {
                            found.push(BfVertex {
                                balls: key,
                                center: s.center,
                                radius: s.radius,
                            });
                        }
                    }
                    if tie {
                        ties.push(key);
                    } else {
                        vertices.extend(found);
                    }
                }
            }
        }
    }
    // Vertex-less edges. A trisector without any vertex is either wholly an edge or wholly
    // covered by other balls (a boundary point of the free part would be a vertex), so one
    // probe point decides it; a triple with a vertex has only segments and rays.
    let mut with_vertex: std::collections::BTreeSet<[u32; 3]> = std::collections::BTreeSet::new();
    let mut skip_triples: std::collections::BTreeSet<[u32; 3]> = std::collections::BTreeSet::new();
    for v in &vertices {
        with_vertex.extend(triples_of(v.balls));
    }
    for q in &ties {
        skip_triples.extend(triples_of(*q));
    }
    let mut free_edges = Vec::new();
    for a in 0..m {
        for b in a + 1..m {
            for c in b + 1..m {
                let key = [vis[a] as u32, vis[b] as u32, vis[c] as u32];
                if with_vertex.contains(&key) || skip_triples.contains(&key) {
                    continue;
                }
                let tri = trisector([&balls[vis[a]], &balls[vis[b]], &balls[vis[c]]]);
                if tri.degenerate {
                    skip_triples.insert(key);
                    continue;
                }
                let mut verdicts = Vec::new();
                let mut tie = false;
                for p in &tri.points {
                    let tol = TIE_TOL * (scale + p.radius.abs());
                    let margin = vis
                        .iter()
                        .filter(|&&j| j != vis[a] && j != vis[b] && j != vis[c])
                        .map(|&j| dist(p.center, balls[j].center) - balls[j].radius - p.radius)
                        .fold(f64::INFINITY, f64::min);
                    if p.shaky || margin.abs() <= tol {
                        tie = true;
                    }
                    verdicts.push(margin > 0.0);
                }
                if tie || verdicts.windows(2).any(|w| w[0] != w[1]) {
                    skip_triples.insert(key);
                    continue;
                }
                if verdicts.first() == Some(&true) {
                    free_edges.push(BfEdge {
                        gates: key,
                        closed: tri.closed,
                    });
                }
            }
        }
    }
    BruteForce {
        scale,
        hidden,
        rep,
        ambiguous_hidden,
        vertices,
        ties,
        degenerate_quads,
        free_edges,
        skip_triples,
    }
}

/// What a comparison found.
#[derive(Clone, Debug, Default)]
pub struct Comparison {
    pub matched: usize,
    pub skipped_quads: usize,
    /// Vertex-less edges (Line/Closed) matched, and triples not compared.
    pub vertexless_edges: usize,
    pub skipped_triples: usize,
    /// Largest centre / radius difference, relative to `L + |t|`.
    pub max_center_err: f64,
    pub max_radius_err: f64,
}

/// The diagram's vertex quadruples mapped through duplicate representatives and sorted.
pub fn canonical_quad(q: [u32; 4], rep: &[u32]) -> [u32; 4] {
    let mut k = [
        rep[q[0] as usize],
        rep[q[1] as usize],
        rep[q[2] as usize],
        rep[q[3] as usize],
    ];
    k.sort_unstable();
    k
}

/// Sorted vertex quadruples of a diagram (a multiset: a quadruple with two vertices appears twice).
pub fn vertex_quads(d: &Diagram) -> Vec<[u32; 4]> {
    let mut v: Vec<[u32; 4]> = d.vertices().iter().map(|v| v.balls).collect();
    v.sort_unstable();
    v
}

/// Asserts that no ball is inside the sphere of any vertex of `d` (built from `balls`), decided
/// exactly on the input doubles: an oracle where the floating-point brute force loses digits.
pub fn assert_no_ball_inside_a_vertex(d: &Diagram, balls: &[Ball]) {
    for (i, v) in d.vertices().iter().enumerate() {
        let four = v.balls.map(|b| &balls[b as usize]);
        for (k, other) in balls.iter().enumerate().filter(|(k, _)| !v.balls.contains(&(*k as u32))) {
            let side = evd::predicates::side_of_tangent_sphere(four, d.vertex_sphere(i), other);
            assert_ne!(side, Some(std::cmp::Ordering::Greater), "vertex {:?}: ball {k} is inside", v.balls);
        }
    }
}

/// Compares the diagram's vertices and hidden flags with the brute force. On mismatch returns
/// a readable report (which includes the balls for n ≤ 60).
pub fn compare_with_brute_force(
    d: &Diagram,
    balls: &[Ball],
    bf: &BruteForce,
) -> Result<Comparison, String> {
    let mut errs: Vec<String> = Vec::new();
    let scale = bf.scale;
    // Hidden flags (exact duplicate groups: the same number of visible members).
    let info = d.ball_info();
    let mut group_vis_crate: BTreeMap<u32, usize> = BTreeMap::new();
    let mut group_vis_bf: BTreeMap<u32, usize> = BTreeMap::new();
    for i in 0..balls.len() {
        if bf.ambiguous_hidden.contains(&(i as u32)) {
            continue;
        }
        *group_vis_crate.entry(bf.rep[i]).or_default() += !info[i].hidden() as usize;
        *group_vis_bf.entry(bf.rep[i]).or_default() += !bf.hidden[i] as usize;
    }
    for (g, c) in &group_vis_crate {
        let b = group_vis_bf[g];
        if *c != b {
            errs.push(format!(
                "ball group {g}: {c} visible member(s) in the diagram, {b} by brute force"
            ));
        }
    }
    let ties: std::collections::BTreeSet<[u32; 4]> = bf.ties.iter().copied().collect();
    let mut got: BTreeMap<[u32; 4], Vec<([f64; 3], f64, u32)>> = BTreeMap::new();
    for (i, v) in d.vertices().iter().enumerate() {
        let k = canonical_quad(v.balls, &bf.rep);
        if ties.contains(&k) {
            continue;
        }
        got.entry(k)
            .or_default()
            .push((v.center, v.radius, d.vertex_sphere(i)));
    }
    let mut want: BTreeMap<[u32; 4], Vec<([f64; 3], f64)>> = BTreeMap::new();
    for v in &bf.vertices {
        want.entry(v.balls).or_default().push((v.center, v.radius));
    }
    let mut cmp = Comparison {
        skipped_quads: ties.len(),
        ..Default::default()
    };
    for (k, w) in &want {
        let g = got.get(k).map(|g| g.as_slice()).unwrap_or(&[]);
        if g.len() != w.len() {
            errs.push(format!(
                "quadruple {k:?}: diagram has {} vertex(es) {:?}, brute force {} {:?}",
                g.len(),
                g,
                w.len(),
                w
            ));
            continue;
        }
        // Pair them (1 or 2): try both orders for 2.
        let err_of = |gc: &([f64; 3], f64, u32), wc: &([f64; 3], f64)| {
            let s = scale + wc.1.abs();
            (dist(gc.0, wc.0) / s, (gc.1 - wc.1).abs() / s)
        };
        let pairing: Vec<(usize, usize)> = if w.len() == 2 {
            let a = err_of(&g[0], &w[0]).0.max(err_of(&g[1], &w[1]).0);
            let b = err_of(&g[0], &w[1]).0.max(err_of(&g[1], &w[0]).0);
            if a <= b {
                vec![(0, 0), (1, 1)]
            } else {
                vec![(0, 1), (1, 0)]
            }
        } else {
            (0..w.len()).map(|i| (i, i)).collect()
        };
        if w.len() == 2 && g[0].2 == g[1].2 {
            errs.push(format!(
                "quadruple {k:?}: both vertices have sphere index {}",
                g[0].2
            ));
        }
        for (gi, wi) in pairing {
            let (ce, re) = err_of(&g[gi], &w[wi]);
            cmp.max_center_err = cmp.max_center_err.max(ce);
            cmp.max_radius_err = cmp.max_radius_err.max(re);
            if ce > MATCH_TOL || re > MATCH_TOL {
                errs.push(format!(
                    "quadruple {k:?}: diagram vertex {:?} r {:.15e} vs brute force {:?} r {:.15e} (rel. errors {ce:.2e}, {re:.2e})",
                    g[gi].0, g[gi].1, w[wi].0, w[wi].1
                ));
            } else {
                cmp.matched += 1;
            }
        }
    }
    for (k, g) in &got {
        if !want.contains_key(k) {
            // Explain: the oracle's tangent spheres for this quadruple and their margins.
            let mut why = String::new();
            if k.iter().all(|&i| (i as usize) < balls.len()) {
                let tg = tangent_spheres([
                    &balls[k[0] as usize],
                    &balls[k[1] as usize],
                    &balls[k[2] as usize],
                    &balls[k[3] as usize],
                ]);
                for s in &tg.spheres {
                    let mut worst = (f64::INFINITY, usize::MAX);
                    for j in 0..balls.len() {
                        if bf.hidden[j] || k.contains(&(j as u32)) {
                            continue;
                        }
                        let m = dist(s.center, balls[j].center) - balls[j].radius - s.radius;
                        if m < worst.0 {
                            worst = (m, j);
                        }
                    }
                    let _ = write!(
                        why,
                        " [oracle sphere {:?} r {:.6e}: nearest other ball {} margin {:.3e}]",
                        s.center, s.radius, worst.1, worst.0
                    );
                }
                if tg.degenerate {
                    why.push_str(" [oracle: degenerate quadruple]");
                }
            }
            errs.push(format!(
                "quadruple {k:?}: diagram has {} vertex(es) {:?}, brute force none.{why}",
                g.len(),
                g
            ));
        }
    }
    // Vertex-less edges.
    let canon3 = |g: [u32; 3]| {
        let mut k = [
            bf.rep[g[0] as usize],
            bf.rep[g[1] as usize],
            bf.rep[g[2] as usize],
        ];
        k.sort_unstable();
        k
    };
    let mut got_e: BTreeMap<[u32; 3], Vec<evd::EdgeKind>> = BTreeMap::new();
    for (i, e) in d.edges().iter().enumerate() {
        let kind = d.edge_kind(i);
        if matches!(kind, evd::EdgeKind::Line | evd::EdgeKind::Closed) {
            let k = canon3(e.gates);
            if !bf.skip_triples.contains(&k) {
                got_e.entry(k).or_default().push(kind);
            }
        }
    }
    let mut want_e: BTreeMap<[u32; 3], Option<bool>> = BTreeMap::new();
    for e in &bf.free_edges {
        want_e.insert(e.gates, e.closed);
    }
    for (k, closed) in &want_e {
        match got_e.get(k).map(|v| v.as_slice()) {
            Some([kind]) => {
                let is_closed = *kind == evd::EdgeKind::Closed;
                if closed.is_some_and(|c| c != is_closed) {
                    errs.push(format!("triple {k:?}: diagram edge kind {kind:?}, brute force {}", if is_closed { "Line" } else { "Closed" }));
                } else {
                    cmp.vertexless_edges += 1;
                }
            }
            other => errs.push(format!(
                "triple {k:?}: its trisector carries no vertex and is free: expected one {} edge, diagram has {:?}",
                match closed {
                    Some(true) => "Closed",
                    Some(false) => "Line",
                    None => "Line/Closed",
                },
                other.unwrap_or(&[])
            )),
        }
    }
    for (k, kinds) in &got_e {
        if !want_e.contains_key(k) {
            let why = if bf.vertices.iter().any(|v| triples_of(v.balls).contains(k)) {
                "the brute force has vertices on this trisector".to_string()
            } else {
                let t = trisector([
                    &balls[k[0] as usize],
                    &balls[k[1] as usize],
                    &balls[k[2] as usize],
                ]);
                let mut w = format!(
                    "the trisector is not free: {} probe point(s)",
                    t.points.len()
                );
                for p in &t.points {
                    let (m, j) = (0..balls.len())
                        .filter(|&j| !bf.hidden[j] && !k.contains(&(j as u32)))
                        .map(|j| {
                            (
                                dist(p.center, balls[j].center) - balls[j].radius - p.radius,
                                j,
                            )
                        })
                        .fold(
                            (f64::INFINITY, usize::MAX),
                            |a, b| if b.0 < a.0 { b } else { a },
                        );
                    let _ = write!(
                        w,
                        " [{:?} t {:.6e}: ball {j} closer by {:.3e}]",
                        p.center, p.radius, -m
                    );
                }
                w
            };
            errs.push(format!(
                "triple {k:?}: diagram has vertex-less edge(s) {kinds:?}, brute force none ({why})"
            ));
        }
    }
    cmp.skipped_triples = bf.skip_triples.len();

    if errs.is_empty() {
        Ok(cmp)
    } else {
        let mut s = format!(
            "{} mismatch(es) against brute force ({} balls, {} diagram vertices, {} brute-force vertices, {} tie quadruples skipped):\n  ",
            errs.len(),
            balls.len(),
            d.vertices().len(),
            bf.vertices.len(),
            bf.ties.len()
        );
        s.push_str(
            &errs
                .iter()
                .take(40)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n  "),
        );
        if balls.len() <= 60 {
            s.push_str("\nballs: ");
            s.push_str(&format_balls(balls));
        }
        Err(s)
    }
}

// ---------------------------------------------------------------------------------------------
// Build helpers
// ---------------------------------------------------------------------------------------------

/// Builds and runs the invariant checker; panics (printing the balls) on any failure.
pub fn build_checked(balls: &[Ball]) -> (Diagram, evd::check::CheckSummary) {
    build_checked_with(balls, &Options::default())
}

/// [`build_checked`] with `options`.
pub fn build_checked_with(balls: &[Ball], options: &Options) -> (Diagram, evd::check::CheckSummary) {
    let d = match Diagram::build(balls, options) {
        Ok(d) => d,
        Err(e) => panic!(
            "build failed: {e}\nballs: {}",
            if balls.len() <= 60 {
                format_balls(balls)
            } else {
                format!("({} balls)", balls.len())
            }
        ),
    };
    match evd::check::check(&d) {
        Ok(s) => (d, s),
        Err(msgs) => panic!(
            "checker: {} violation(s):\n  {}\nballs: {}",
            msgs.len(),
            msgs.join("\n  "),
            if balls.len() <= 60 {
                format_balls(balls)
            } else {
                format!("({} balls)", balls.len())
            }
        ),
    }
}

/// Builds, checks, and compares with the brute force; panics with a readable report.
/// Both the checker's and the brute force's findings are reported together.
pub fn build_and_compare(
    balls: &[Ball],
) -> (Diagram, evd::check::CheckSummary, BruteForce, Comparison) {
    let d = match Diagram::build(balls, &Options::default()) {
        Ok(d) => d,
        Err(e) => panic!(
            "build failed: {e}\nballs: {}",
            if balls.len() <= 60 {
                format_balls(balls)
            } else {
                format!("({} balls)", balls.len())
            }
        ),
    };
    let checked = evd::check::check(&d);
    let bf = brute_force(balls);
    let compared = compare_with_brute_force(&d, balls, &bf);
    match (checked, compared) {
        (Ok(s), Ok(c)) => (d, s, bf, c),
        (checked, compared) => {
            let mut msg = String::new();
            if let Err(m) = &checked {
                let _ = write!(
                    msg,
                    "checker: {} violation(s):\n  {}\n",
                    m.len(),
                    m.join("\n  ")
                );
            }
            match &compared {
                Err(m) => msg.push_str(m),
                Ok(_) => {
                    let _ = write!(
                        msg,
                        "(brute force comparison passed)\nballs: {}",
                        if balls.len() <= 60 {
                            format_balls(balls)
                        } else {
                            format!("({} balls)", balls.len())
                        }
                    );
                }
            }
            panic!("{msg}")
        }
    }
}

/// `true` for the error kinds a valid build may return on awkward input.
pub fn is_degenerate(e: &Error) -> bool {
    matches!(e, Error::Degenerate { .. })
}
