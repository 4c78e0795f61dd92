//! Hull triangles: the directions in which three balls tie for the largest support value.
//!
//! Far along an unbounded Voronoi edge of gates (a, b, c), the empty tangent spheres tend to the
//! half-space beyond a plane tangent to a, b and c with every ball behind it, so each unbounded
//! edge end is one *hull triangle*: a unit direction n with h_a = h_b = h_c = max_k h_k, where
//! h_k(n) = c_k·n + r_k is the support value. A Ray edge has one such end, a Line edge two.
//!
//! The dominance regions {n : h_i(n) maximal} tile the sphere of directions; the hull triangles
//! are the vertices of that spherical diagram and the pairs tying for the maximum are its arcs
//! (each on the circle h_x = h_y of its pair). We gift-wrap the diagram: a step follows one arc
//! from a known vertex to the first ball that catches up, one scan of all balls per step. The
//! balls are kept in Morton order in blocks and groups of blocks with bounding spheres, and a
//! scan skips every block that provably cannot catch up before the best candidate so far (in
//! practice all but those near the two supporting planes), so a step costs far less than n.
//!
//! The spherical diagram need not be connected: a big ball with small balls poking out of it on
//! opposite sides has a region with two holes, and no arc joins the two clusters. So every
//! boundary cycle β of a found region (ball i) is probed: the open cap D_ik where a ball k beats i
//! never meets β (i is maximal on β), so D_ik lies wholly inside the disk S(β) on i's side of β
//! or wholly outside it. A component missing from the inside of S(β) sits in such a cap, and the
//! cap's centre (c_k − c_i)/|c_k − c_i| is then inside S(β); we seed a new wrap there. A cap
//! larger than S(β) (area by Gauss–Bonnet) cannot fit, which rules out almost every k cheaply.
//! Components nested inside components inside S(β) are found the same way, one level at a time;
//! seeds that land in an already known component merely cost one scan.

use std::collections::{HashMap, HashSet, VecDeque};
use std::f64::consts::TAU;

use glam::DVec3;

use crate::spatial_order::morton_code;
use crate::Ball;

/// A direction where three balls tie for the largest support value c·n + r.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct HullTriangle {
    /// Indices into the caller's ball slice, ascending.
    pub balls: [u32; 3],
    /// Unit normal of the plane tangent to the three balls with every visible ball behind it.
    pub normal: DVec3,
}

/// All hull triangles of the visible balls (`visible`: indices into `balls` of the balls that take
/// part; others and repeats are ignored). No visible ball may contain another (remove hidden
/// balls first). Sorted by balls, then by normal.
///
/// Every triangle returned is a genuine tie with no visible ball more than 1e-9 of the input's
/// size in front of its plane (checked). Degenerate input, four or more balls tangent to one
/// supporting plane, yields several triangles with that plane's normal (triples of those balls
/// the wrap happens to meet; a cube of equal balls gives 4 per face), and there completeness is
/// not guaranteed. The work is capped at 8·n + 64 steps (triangle expansions plus seeds); past
/// the cap the triangles found so far are returned.
pub(crate) fn hull_triangles(balls: &[Ball], visible: &[u32]) -> Vec<HullTriangle> {
    let set = BallSet::new(balls, visible);
    if set.len() < 3 {
        return Vec::new();
    }
    let mut wrap = Wrap::new(&set);
    wrap.run();
    let mut out: Vec<HullTriangle> = wrap
        .tris
        .iter()
        .map(|t| {
            let mut balls = t.balls.map(|k| set.ids[k]);
            balls.sort_unstable(); // local order is spatial, not the caller's
            HullTriangle { balls, normal: t.normal }
        })
        .collect();
    out.sort_by(|p, q| {
        let key = |t: &HullTriangle| t.normal.to_array();
        p.balls.cmp(&q.balls).then_with(|| {
            key(p).iter().zip(key(q)).fold(std::cmp::Ordering::Equal, |acc, (a, b)| acc.then(a.total_cmp(&b)))
        })
    });
    out
}

/// Seed directions for the first wrap. Axis directions tie on symmetric inputs (grids, cubes),
/// which would make the argmax at the seed ambiguous, so these are deliberately generic.
const SEEDS: [[f64; 3]; 4] = [
    [0.862_856_209_461_017, 0.425_597_032_608_529, 0.272_674_525_071_821],
    [-0.311_639_470_129_448, 0.813_224_730_991_117, -0.491_504_291_386_113],
    [0.183_415_927_301_877, -0.644_890_117_290_351, 0.742_270_611_853_099],
    [-0.705_013_370_255_113, -0.229_881_504_110_613, -0.671_003_842_761_041],
];

const NO: usize = usize::MAX;


/// The visible balls in Morton order, with centres shifted to the middle of their bounding box:
/// support values are compared by difference, and far-off coordinates would otherwise swamp
/// those differences. Every step scans all balls, so they are stored as coordinate arrays and
/// grouped into blocks of nearby balls whose bounding spheres let a scan skip whole blocks.
struct BallSet {
    ids: Vec<u32>,
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    r: Vec<f64>,
    blocks: Vec<Block>,
    /// Groups of BLOCK consecutive blocks (their `start..end` index `blocks`).
    groups: Vec<Block>,
    /// Absolute tolerance for support values: 1e-9 of the input's size.
    tol: f64,
}

/// Balls (or blocks) `start..end`, the balls all within `rho` of `c`; `top` = max |c_k − c| + r_k
/// bounds their support values by c·n + top in every direction.
struct Block {
    c: DVec3,
    rho: f64,
    top: f64,
    rmin: f64,
    start: usize,
    end: usize,
}

const BLOCK: usize = 32;

impl BallSet {
    fn new(balls: &[Ball], visible: &[u32]) -> Self {
        let mut ids = visible.to_vec();
        ids.sort_unstable();
        ids.dedup();
        let centre = |i: u32| DVec3::from_array(balls[i as usize].center);
        let lo = ids.iter().fold(DVec3::splat(f64::INFINITY), |a, &i| a.min(centre(i)));
        let hi = ids.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &i| a.max(centre(i)));
        let (mid, diag) = if ids.is_empty() { (DVec3::ZERO, 0.0) } else { (0.5 * (lo + hi), (hi - lo).length()) };
        let cell = (hi - lo).max(DVec3::splat(f64::MIN_POSITIVE)) / f64::from((1u32 << 21) - 1);
        let morton = |i: u32| {
            let q = ((centre(i) - lo) / cell).to_array().map(|v| v.clamp(0.0, f64::from((1u32 << 21) - 1)) as u64);
            morton_code(q)
        };
        ids.sort_by_cached_key(|&i| (morton(i), i));
        let c: Vec<DVec3> = ids.iter().map(|&i| centre(i) - mid).collect();
        let r: Vec<f64> = ids.iter().map(|&i| balls[i as usize].radius).collect();
        // The bounds of balls lo..hi.
        let bound = |lo: usize, hi: usize| {
            let (blo, bhi) = c[lo..hi].iter().fold((c[lo], c[lo]), |(a, b), &p| (a.min(p), b.max(p)));
            let m = 0.5 * (blo + bhi);
            let dist = |k: usize| (c[k] - m).length();
            Block {
                c: m,
                rho: (lo..hi).map(dist).fold(0.0, f64::max),
                top: (lo..hi).map(|k| dist(k) + r[k]).fold(f64::NEG_INFINITY, f64::max),
                rmin: r[lo..hi].iter().copied().fold(f64::INFINITY, f64::min),
                start: lo,
                end: hi,
            }
        };
        let blocks: Vec<Block> = (0..c.len()).step_by(BLOCK).map(|lo| bound(lo, (lo + BLOCK).min(c.len()))).collect();
        let groups = (0..blocks.len())
            .step_by(BLOCK)
            .map(|lo| {
                let hi = (lo + BLOCK).min(blocks.len());
                Block { start: lo, end: hi, ..bound(blocks[lo].start, blocks[hi - 1].end) }
            })
            .collect();
        let size = diag + r.iter().fold(0.0f64, |a, &b| a.max(b));
        BallSet {
            x: c.iter().map(|p| p.x).collect(),
            y: c.iter().map(|p| p.y).collect(),
            z: c.iter().map(|p| p.z).collect(),
            r,
            ids,
            blocks,
            groups,
            tol: 1e-9 * size.max(f64::MIN_POSITIVE),
        }
    }

    fn len(&self) -> usize {
        self.ids.len()
    }

    fn c(&self, k: usize) -> DVec3 {
        DVec3::new(self.x[k], self.y[k], self.z[k])
    }

    fn h(&self, k: usize, n: DVec3) -> f64 {
        self.x[k] * n.x + self.y[k] * n.y + self.z[k] * n.z + self.r[k]
    }

    /// The ball with the largest support value at n (the first in the set's order on ties).
    fn argmax(&self, n: DVec3) -> usize {
        let (mut best, mut top) = (0, self.h(0, n));
        for b in &self.blocks {
            if b.c.dot(n) + b.top < top {
                continue;
            }
            for k in b.start..b.end {
                if self.h(k, n) > top {
                    (best, top) = (k, self.h(k, n));
                }
            }
        }
        best
    }

    /// Whether some ball's support value at n exceeds `level`.
    fn any_above(&self, n: DVec3, level: f64) -> bool {
        self.blocks.iter().any(|b| b.c.dot(n) + b.top > level && (b.start..b.end).any(|k| self.h(k, n) > level))
    }

    /// The (up to two) directions where sorted balls a < b < c tie, as [minus, plus] along
    /// m = (c_b − c_a) × (c_c − c_a): the two solutions lie on either side of the centres' plane.
    fn triple_normals(&self, [a, b, c]: [usize; 3]) -> Option<[DVec3; 2]> {
        let (u1, u2) = (self.c(b) - self.c(a), self.c(c) - self.c(a));
        let (d1, d2) = (self.r[a] - self.r[b], self.r[a] - self.r[c]);
        let m = u1.cross(u2);
        let mm = m.length_squared();
        if mm <= 1e-24 * u1.length_squared() * u2.length_squared() {
            return None; // collinear centres: the three tie on a whole circle or nowhere
        }
        // The point of the line {n·u1 = d1, n·u2 = d2} closest to the origin, by the dual basis.
        let p = (d1 * u2.cross(m) + d2 * m.cross(u1)) / mm;
        let t2 = (1.0 - p.length_squared()) / mm;
        if t2 < -1e-12 / mm {
            return None;
        }
        let t = t2.max(0.0).sqrt();
        Some([(p - t * m).normalize(), (p + t * m).normalize()])
    }
}

/// A circle {n·u = δ} on the sphere of directions, n(θ) = δu + s (cos θ e1 + sin θ e2). Angles
/// are kept as unit (cos, sin) pairs so that the scans need no trigonometric functions.
#[derive(Clone, Copy)]
struct Circle {
    u: DVec3,
    delta: f64,
    s: f64,
    e1: DVec3,
    e2: DVec3,
}

impl Circle {
    /// The great circle through n0 heading towards t (both unit, t ⊥ n0).
    fn great(n0: DVec3, t: DVec3) -> Self {
        Circle { u: n0.cross(t), delta: 0.0, s: 1.0, e1: n0, e2: t }
    }

    /// The circle h_x = h_y, with x's side n·u ≥ δ: u = (c_x − c_y)/|c_x − c_y|,
    /// δ = (r_y − r_x)/|c_x − c_y|.
    fn pair(set: &BallSet, x: usize, y: usize) -> Option<Self> {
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

    fn angle(&self, n: DVec3) -> (f64, f64) {
        let (x, y) = (n.dot(self.e1), n.dot(self.e2));
        let l = x.hypot(y);
        (x / l, y / l)
    }

    fn point(&self, (cos, sin): (f64, f64)) -> DVec3 {
        (self.delta * self.u + self.s * (cos * self.e1 + sin * self.e2)).normalize()
    }

    /// h_k − h_base along the circle is A cos θ + B sin θ − C.
    fn tie(&self, set: &BallSet, base: usize, k: usize) -> (f64, f64, f64) {
        let g = set.c(k) - set.c(base);
        (self.s * g.dot(self.e1), self.s * g.dot(self.e2), set.r[base] - set.r[k] - self.delta * g.dot(self.u))
    }

    /// The direction (±1) in which the circle leaves a vertex at `start` with `z` falling behind.
    fn away_from(&self, set: &BallSet, base: usize, z: usize, start: (f64, f64)) -> f64 {
        let (a, b, _) = self.tie(set, base, z);
        if b * start.0 - a * start.1 > 0.0 { -1.0 } else { 1.0 }
    }
}

/// The angle in [0, 2π) from `start` to `p` travelling in direction `dir`.
fn ahead(start: (f64, f64), dir: f64, p: (f64, f64)) -> f64 {
    (dir * (p.1 * start.0 - p.0 * start.1)).atan2(p.0 * start.0 + p.1 * start.1).rem_euclid(TAU)
}

/// One arc to follow: along `circle` from angle `start` in direction `dir` (±1), starting where
/// `base` holds the maximum; `skip` are the balls of the arc itself, `hint` a ball known to catch
/// up eventually (the one being left behind), or NO.
#[derive(Clone, Copy)]
struct Walk {
    circle: Circle,
    base: usize,
    skip: [usize; 2],
    hint: usize,
    start: (f64, f64),
    dir: f64,
}

/// The running state of one walk during a scan.
struct Catch {
    e1: DVec3,
    e2: DVec3,
    o: DVec3,
    /// s·(radial, tangential) unit vectors of the circle at the start, the tangent pointing along
    /// the direction of travel.
    radial: DVec3,
    tangent: DVec3,
    cb: DVec3,
    rb: f64,
    /// Start direction and the base's support value there.
    n0: DVec3,
    h0: f64,
    key: f64,
    best: usize,
    xy: (f64, f64),
    /// Over advances up to the best so far: the largest sin t, −sin t and 1 − cos t.
    sin: f64,
    neg: f64,
    vers: f64,
    /// The best catch so far as a direction, the base's support value there, and
    /// 1/cos(t/2) − 1 for its advance t (infinite past π).
    nb: DVec3,
    hb: f64,
    bulge: f64,
}

impl Catch {
    fn new(set: &BallSet, w: &Walk) -> Self {
        let n0 = w.circle.point(w.start);
        let (e1, e2) = (w.circle.s * w.circle.e1, w.circle.s * w.circle.e2);
        Catch {
            e1,
            e2,
            o: w.circle.delta * w.circle.u,
            radial: w.start.0 * e1 + w.start.1 * e2,
            tangent: w.dir * (w.start.0 * e2 - w.start.1 * e1),
            cb: set.c(w.base),
            rb: set.r[w.base],
            n0,
            h0: set.h(w.base, n0),
            key: f64::INFINITY,
            best: NO,
            xy: (0.0, 0.0),
            sin: 1.0,
            neg: 1.0,
            vers: 2.0,
            nb: n0,
            hb: 0.0,
            bulge: f64::INFINITY,
        }
    }

    /// Whether a ball trailing the base by `gap` at the start, with radial and tangential parts
    /// `p` (in size) and `q` (bounds for Q and −Q), cannot catch up before the best so far:
    /// along the circle h_k − h_base = −gap − P (1 − cos t) + Q sin t.
    ///
    /// Or whether it stays below the base both at the start and at the best catch so far (by
    /// `f0` and `fb` < 0): for t ≤ t_b < π, (cos t, sin t) = a (1, 0) + b (cos t_b, sin t_b) with
    /// a, b ≥ 0 and 1 ≤ a + b ≤ 1/cos(t_b/2), so h_k − h_base ≤ max(f0, fb) + (a + b − 1) C⁺.
    /// This prunes everything well behind both supporting planes, which is nearly everything.
    #[inline(always)]
    fn behind(&self, f0: f64, fb: f64, c: f64) -> bool {
        self.bulge.is_finite() && f0.max(fb) + self.bulge * c.max(0.0) < 0.0
    }

    #[inline(always)]
    fn too_slow(&self, gap: f64, p: f64, q: f64, nq: f64) -> bool {
        gap > q.max(0.0) * self.sin + nq.max(0.0) * self.neg + p * self.vers
    }

    /// Whether no ball of the block can catch up sooner than the best so far, by the bounds of
    /// `behind` and `too_slow` for the block: its least gap, largest radial and tangential parts.
    fn skips(&self, w: &Walk, blk: &Block) -> bool {
        let d = blk.c - self.cb;
        let spread = w.circle.s * blk.rho;
        let gap = self.h0 - (blk.c.dot(self.n0) + blk.top);
        let fb = blk.c.dot(self.nb) + blk.top - self.hb;
        let c = self.rb - blk.rmin + w.circle.delta.abs() * (d.length() + blk.rho);
        let q = d.dot(self.tangent);
        self.behind(-gap, fb, c) || self.too_slow(gap, d.dot(self.radial).abs() + spread, q + spread, spread - q)
    }

    /// Takes ball k if it catches up sooner than the best so far.
    ///
    /// Each ball's tie equation has two roots; only the one where h_k − h_base rises in the
    /// direction of travel can end the arc, so the root at `start` of the ball being left behind
    /// is never taken.
    #[inline(always)]
    fn consider(&mut self, w: &Walk, ck: DVec3, rk: f64, k: usize) {
        let g = ck - self.cb;
        let (p, c) = (g.dot(self.radial), self.rb - rk - g.dot(self.o));
        let q = g.dot(self.tangent);
        if self.behind(p - c, g.dot(self.nb) + rk - self.rb, c) || self.too_slow(c - p, p.abs(), q, -q) {
            return; // most balls of an unpruned block
        }
        let (a, b) = (g.dot(self.e1), g.dot(self.e2));
        let rr = a * a + b * b;
        let disc = rr - c * c;
        // disc < 0: never ties on this circle. rr ≈ 0: centre on the circle's axis, the
        // difference is constant (ties everywhere or nowhere).
        let guard = 1e-24 * w.circle.s * w.circle.s * g.length_squared();
        if disc < 0.0 || rr <= guard || k == w.skip[0] || k == w.skip[1] {
            return;
        }
        let sq = disc.sqrt();
        // Rising root θ* = φ − dir·α with (cos φ, sin φ) = (A, B)/R, cos α = C/R; scaled by R².
        let (x, y) = (a * c + w.dir * b * sq, b * c - w.dir * a * sq);
        let (px, py) = (x * w.start.0 + y * w.start.1, w.dir * (y * w.start.0 - x * w.start.1));
        // A monotone stand-in for the advance in [0, 2π), mapped to [0, 4) ("diamond angle"):
        // only its order matters, and unlike 1 − cos it keeps full precision for small advances.
        let dq = py / (px.abs() + py.abs());
        let mut key = if px < 0.0 { 2.0 - dq } else if dq < 0.0 { 4.0 + dq } else { dq };
        // A rising root a hair behind the start is a ball tying at the start (four balls on one
        // supporting plane): it catches up at once, not after a full turn.
        let py = if key > 4.0 - 1e-12 {
            key -= 4.0;
            0.0
        } else {
            py
        };
        if key < self.key {
            (self.key, self.best, self.xy) = (key, k, (x, y));
            let l = px.hypot(py);
            let upper = py >= 0.0; // advance within [0, π]
            self.sin = if upper && px > 0.0 { py / l } else { 1.0 };
            self.neg = if upper { 0.0 } else { 1.0 };
            self.vers = if upper { 1.0 - px / l } else { 2.0 };
            self.bulge = if upper { 1.0 / (0.5 * (1.0 + px / l)).sqrt() - 1.0 } else { f64::INFINITY };
            self.nb = w.circle.point((x / x.hypot(y), y / x.hypot(y)));
            self.hb = self.cb.dot(self.nb) + self.rb;
        }
    }
}

/// For each walk, the first ball other than `skip` to catch up with `base`, and the angle where
/// it does. All walks share one pass over the blocks.
fn first_catches(set: &BallSet, walks: &[Walk]) -> Vec<Option<(usize, (f64, f64))>> {
    let mut state: Vec<Catch> = walks.iter().map(|w| Catch::new(set, w)).collect();
    for (w, st) in walks.iter().zip(&mut state) {
        if w.hint != NO {
            st.consider(w, set.c(w.hint), set.r[w.hint], w.hint); // a first bound for the pruning
        }
    }
    let mut open = Vec::with_capacity(walks.len());
    for group in &set.groups {
        open.clear();
        open.extend((0..walks.len()).filter(|&i| !state[i].skips(&walks[i], group)));
        for blk in &set.blocks[group.start..group.end] {
            for &i in &open {
                let (w, st) = (&walks[i], &mut state[i]);
                if !st.skips(w, blk) {
                    for k in blk.start..blk.end {
                        st.consider(w, set.c(k), set.r[k], k);
                    }
                }
            }
        }
    }
    state
        .iter()
        .map(|st| {
            (st.best != NO).then(|| {
                let l = st.xy.0.hypot(st.xy.1);
                (st.best, (st.xy.0 / l, st.xy.1 / l))
            })
        })
        .collect()
}

/// A found triangle in local indices. `next[s]` is the triangle at the other end of the arc of
/// pair s (0: balls 0–1, 1: balls 0–2, 2: balls 1–2), or NO; `walked[p]`: the boundary cycle
/// of ball p through this corner has been probed.
#[derive(Clone, Copy)]
struct Tri {
    balls: [usize; 3],
    normal: DVec3,
    next: [usize; 3],
    walked: [bool; 3],
}

const PAIRS: [(usize, usize, usize); 3] = [(0, 1, 2), (0, 2, 1), (1, 2, 0)];

fn slot(balls: [usize; 3], x: usize, y: usize) -> usize {
    PAIRS.iter().position(|&(p, q, _)| (balls[p], balls[q]) == (x.min(y), x.max(y))).expect("pair of the triangle")
}

/// One arc of a boundary cycle, seen from the cycle's owner (the circle's x side is the owner's).
struct Arc {
    circle: Circle,
    start: (f64, f64),
    dir: f64,
    sweep: f64,
}

/// A closed boundary curve of a found region of ball `owner`, and the area of the disk S(β) on
/// the owner's side of it.
struct Cycle {
    owner: usize,
    arcs: Vec<Arc>,
    area: f64,
}

impl Cycle {
    fn arc_point(a: &Arc, t: f64) -> DVec3 {
        let (c, s) = (t.cos(), t.sin());
        a.circle.point((a.start.0 * c - a.dir * a.start.1 * s, a.start.1 * c + a.dir * a.start.0 * s))
    }

    /// Whether v lies inside S(β): count crossings of β along the great arc from v to the middle
    /// M of a reference arc, then ask from which side that great arc reaches M (Jordan curve).
    fn contains(&self, v: DVec3) -> bool {
        if let [a] = &self.arcs[..] {
            if a.sweep >= TAU {
                return v.dot(a.circle.u) > a.circle.delta; // a whole circle without vertices
            }
        }
        // Reference arc: the one the great arc meets most transversally, for a clean side test.
        let mut reference: Option<(usize, DVec3, f64, f64)> = None; // arc, w, length, across
        for (i, a) in self.arcs.iter().enumerate() {
            let m = Self::arc_point(a, 0.5 * a.sweep);
            let (cos, sin) = (v.dot(m), v.cross(m).length());
            if sin < 1e-9 {
                continue;
            }
            let w = (m - cos * v) / sin;
            let len = sin.atan2(cos);
            let d = -len.sin() * v + len.cos() * w; // travel direction on arrival at M
            let across = d.dot(a.circle.u) / a.circle.s;
            if reference.map_or(true, |best| across.abs() > best.3.abs()) {
                reference = Some((i, w, len, across));
            }
        }
        let Some((r, w, len, across)) = reference else { return true };
        if across.abs() < 1e-9 {
            return true; // cannot tell; a needless seed is only one more scan
        }
        let mut crossings = 0;
        for (i, a) in self.arcs.iter().enumerate() {
            let (p, q) = (v.dot(a.circle.u), w.dot(a.circle.u));
            let rr = p.hypot(q);
            if rr <= 0.0 || a.circle.delta.abs() > rr {
                continue;
            }
            let (phi, alpha) = (q.atan2(p), (a.circle.delta / rr).clamp(-1.0, 1.0).acos());
            for t in [phi - alpha, phi + alpha] {
                let t = t.rem_euclid(TAU);
                if t >= len || (i == r && len - t < 1e-9) {
                    continue;
                }
                let x = t.cos() * v + t.sin() * w;
                if ahead(a.start, a.dir, a.circle.angle(x)) < a.sweep {
                    crossings += 1;
                }
            }
        }
        // Just before M the great arc is inside iff it is moving out of the owner's side there.
        (crossings % 2 == 0) == (across < 0.0)
    }
}

struct Wrap<'a> {
    set: &'a BallSet,
    tris: Vec<Tri>,
    /// Sorted triple and which of its two solutions (`plus`, see `triple_normals`).
    seen: HashMap<([usize; 3], bool), usize>,
    todo: VecDeque<usize>,
    /// Pairs whose whole circle is an arc (no vertex on it).
    circles: Vec<[usize; 2]>,
    circle_set: HashSet<[usize; 2]>,
    steps: usize,
    cap: usize,
}

impl<'a> Wrap<'a> {
    fn new(set: &'a BallSet) -> Self {
        Wrap {
            set,
            tris: Vec::new(),
            seen: HashMap::new(),
            todo: VecDeque::new(),
            circles: Vec::new(),
            circle_set: HashSet::new(),
            steps: 0,
            cap: 8 * set.len() + 64,
        }
    }

    fn run(&mut self) {
        for n0 in SEEDS {
            if self.seed(DVec3::from_array(n0).normalize()) {
                break;
            }
        }
        self.expand_all();
        let mut circles_done = 0;
        while self.steps < self.cap {
            let mut cycles = Vec::new();
            for t in 0..self.tris.len() {
                for p in 0..3 {
                    if !self.tris[t].walked[p] {
                        cycles.extend(self.walk(t, self.tris[t].balls[p]));
                    }
                }
            }
            for &[x, y] in &self.circles[circles_done..] {
                for (i, j) in [(x, y), (y, x)] {
                    let Some(circle) = Circle::pair(self.set, i, j) else { continue };
                    let arc = Arc { circle, start: (1.0, 0.0), dir: 1.0, sweep: TAU };
                    cycles.push(Cycle { owner: i, arcs: vec![arc], area: TAU * (1.0 - circle.delta) });
                }
            }
            circles_done = self.circles.len();
            if cycles.is_empty() {
                break;
            }
            self.probe(&cycles);
        }
    }

    /// Expands queued triangles until none is left (or the cap is reached).
    fn expand_all(&mut self) {
        while self.steps < self.cap {
            let Some(t) = self.todo.pop_front() else { return };
            self.steps += 1;
            let walks = self.arcs_to_follow(t);
            let found = first_catches(self.set, &walks.iter().map(|w| w.1).collect::<Vec<_>>());
            for ((t, walk, s), hit) in walks.into_iter().zip(found) {
                let Some((k, at)) = hit else { continue };
                let [x, y] = walk.skip;
                if let Some(u) = self.add([x, y, k], walk.circle.point(at)) {
                    self.tris[t].next[s] = u;
                    // The arc joins the same two vertices both ways: no need to walk it back.
                    let back = slot(self.tris[u].balls, x, y);
                    if self.tris[u].next[back] == NO {
                        self.tris[u].next[back] = t;
                    }
                }
            }
        }
    }

    /// The arcs leaving triangle `t` whose other end is not known yet, with their pair slots.
    fn arcs_to_follow(&self, t: usize) -> Vec<(usize, Walk, usize)> {
        let Tri { balls, normal, next, .. } = self.tris[t];
        let mut out = Vec::new();
        for (s, &(p, q, r)) in PAIRS.iter().enumerate() {
            if next[s] != NO {
                continue; // found from the other end: an arc joins the same two vertices both ways
            }
            let (x, y, z) = (balls[p], balls[q], balls[r]);
            let Some(circle) = Circle::pair(self.set, x, y) else { continue };
            let start = circle.angle(normal);
            let dir = circle.away_from(self.set, x, z, start);
            out.push((t, Walk { circle, base: x, skip: [x, y], hint: z, start, dir }, s));
        }
        out
    }

    /// The triangle of the triple's exact tie direction nearest `approx` (the circle walk loses
    /// accuracy near tangencies, the 3×3 solve does not), new or known; None if there is none.
    fn add(&mut self, mut balls: [usize; 3], approx: DVec3) -> Option<usize> {
        balls.sort_unstable();
        let roots = self.set.triple_normals(balls)?;
        let plus = (roots[1] - approx).length() < (roots[0] - approx).length();
        let normal = roots[plus as usize];
        if (normal - approx).length() > 1e-6 {
            return None;
        }
        // Only reachable through degenerate ties (a ball tying at the start of an arc and then
        // missed): a plane some ball pokes through is no hull triangle.
        if self.set.any_above(normal, self.set.h(balls[0], normal) + self.set.tol) {
            return None;
        }
        let next_index = self.tris.len();
        let index = *self.seen.entry((balls, plus)).or_insert(next_index);
        if index == next_index {
            self.tris.push(Tri { balls, normal, next: [NO; 3], walked: [false; 3] });
            self.todo.push_back(index);
        }
        Some(index)
    }

    /// Starts a wrap at direction n0 (unit). Returns true if it reached an arc of the diagram.
    fn seed(&mut self, n0: DVec3) -> bool {
        let set = self.set;
        self.steps += 1;
        let a = set.argmax(n0);
        // Rotate towards the centre of the cap where some other ball beats a: a loses the
        // maximum before getting there, so the first catch is an arc of a's region.
        let Some(b0) = (0..set.len()).find(|&k| k != a && set.c(k) != set.c(a)) else { return false };
        let v = (set.c(b0) - set.c(a)).normalize();
        let t = v - v.dot(n0) * n0;
        let t = if t.length() > 1e-6 { t.normalize() } else { n0.any_orthonormal_vector() };
        let great = Circle::great(n0, t);
        let walk = Walk { circle: great, base: a, skip: [a, a], hint: NO, start: (1.0, 0.0), dir: 1.0 };
        let Some((b, at)) = first_catches(set, &[walk])[0] else { return false };
        let n1 = great.point(at);
        // A tie at n0 itself would have made a a wrong start; then the catch is not on the diagram.
        if set.any_above(n1, set.h(a, n1) + set.tol) {
            return false;
        }
        let Some(circle) = Circle::pair(set, a, b) else { return false };
        let walk = Walk { circle, base: a, skip: [a, b], hint: NO, start: circle.angle(n1), dir: 1.0 };
        match first_catches(set, &[walk])[0] {
            Some((c, at)) => self.add([a, b, c], circle.point(at)).is_some(),
            None => {
                // The whole circle is an arc: no vertex, but it bounds two regions.
                let key = [a.min(b), a.max(b)];
                if self.circle_set.insert(key) {
                    self.circles.push(key);
                }
                true
            }
        }
    }

    /// The boundary cycle of ball i through the corner of triangle t0, marking its corners walked;
    /// None if some arc of it is unknown (wrap capped or a degenerate step).
    fn walk(&mut self, t0: usize, i: usize) -> Option<Cycle> {
        let set = self.set;
        let (mut t, mut arcs, mut turning) = (t0, Vec::new(), 0.0);
        let mut j = *self.tris[t0].balls.iter().find(|&&b| b != i)?;
        loop {
            let tri = self.tris[t];
            let p = tri.balls.iter().position(|&b| b == i)?;
            if tri.walked[p] {
                return None; // came back to a corner other than the start: inconsistent links
            }
            self.tris[t].walked[p] = true;
            let z = *tri.balls.iter().find(|&&b| b != i && b != j)?;
            // Exterior angle of the owner's wedge at this vertex: between the tangential parts of
            // c_i − c_j and c_i − c_z, the inward normals of the two arcs.
            let n = tri.normal;
            let (gj, gz) = (set.c(i) - set.c(j), set.c(i) - set.c(z));
            let (gj, gz) = (gj - gj.dot(n) * n, gz - gz.dot(n) * n);
            turning += gj.cross(gz).length().atan2(gj.dot(gz));
            let u = tri.next[slot(tri.balls, i, j)];
            if u == NO || !self.tris[u].balls.contains(&i) {
                return None;
            }
            let circle = Circle::pair(set, i, j)?;
            let start = circle.angle(n);
            let dir = circle.away_from(set, i, z, start);
            let sweep = ahead(start, dir, circle.angle(self.tris[u].normal));
            // Gauss–Bonnet: the geodesic curvature of {n·u = δ} seen from its cap is δ/s, times
            // the arc length s·sweep.
            turning += circle.delta * sweep;
            arcs.push(Arc { circle, start, dir, sweep });
            let next_j = *self.tris[u].balls.iter().find(|&&b| b != i && b != j)?;
            (t, j) = (u, next_j);
            if t == t0 {
                return Some(Cycle { owner: i, arcs, area: TAU - turning });
            }
        }
    }

    /// Seeds a wrap at the centre of every cap of a cycle's owner that fits inside the cycle's
    /// disk S(β) (see the module comment): that is where a component not yet found may hide.
    /// One pass over the balls serves all cycles.
    fn probe(&mut self, cycles: &[Cycle]) {
        let set = self.set;
        // D_ik has area 2π(1 − cos ρ), cos ρ = (r_i − r_k)/|c_k − c_i|; keep those below S(β)'s.
        let limits: Vec<f64> = cycles.iter().map(|c| 1.0 - (c.area / TAU) * (1.0 + 1e-9) - 1e-12).collect();
        let mut seeds = Vec::new();
        for blk in &set.blocks {
            for (cycle, &lim) in cycles.iter().zip(&limits) {
                let i = cycle.owner;
                // The block's largest r_i − r_k against its nearest |c_k − c_i|.
                let (dr, near) = (set.r[i] - blk.rmin, ((blk.c - set.c(i)).length() - blk.rho).max(0.0));
                if lim > 0.0 && dr <= lim * near {
                    continue;
                }
                for k in blk.start..blk.end {
                    let g = set.c(k) - set.c(i);
                    let (dr, g2) = (set.r[i] - set.r[k], g.length_squared());
                    let fits = if lim > 0.0 { dr > 0.0 && dr * dr > lim * lim * g2 } else { dr > lim * g2.sqrt() };
                    // k ≠ i and D_ik not empty (k not inside i).
                    if fits && g2 > 0.0 && g2 > dr * dr.abs() {
                        let v = g / g2.sqrt();
                        if cycle.contains(v) {
                            seeds.push(v);
                        }
                    }
                }
            }
        }
        for v in seeds {
            if self.steps >= self.cap {
                return;
            }
            self.seed(v);
            self.expand_all();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::splitmix::SplitMix;

    fn c(b: &Ball) -> DVec3 {
        DVec3::from_array(b.center)
    }

    /// Indices of balls not contained in another (of two equal balls the first is kept).
    fn uncontained(balls: &[Ball]) -> Vec<u32> {
        (0..balls.len())
            .filter(|&j| {
                !(0..balls.len()).any(|i| {
                    i != j && {
                        let d = (c(&balls[i]) - c(&balls[j])).length() + balls[j].radius;
                        d < balls[i].radius || (d == balls[i].radius && (i < j || balls[i].radius > balls[j].radius))
                    }
                })
            })
            .map(|j| j as u32)
            .collect()
    }

    /// Every triple's tie directions with all other visible balls strictly behind, solving the
    /// 2×2 Gram system in the plane of the centre differences (a different route from the crate's).
    fn brute_force(balls: &[Ball], visible: &[u32]) -> Vec<HullTriangle> {
        let lo = visible.iter().fold(DVec3::splat(f64::INFINITY), |a, &i| a.min(c(&balls[i as usize])));
        let hi = visible.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &i| a.max(c(&balls[i as usize])));
        let rmax = visible.iter().fold(0.0f64, |a, &i| a.max(balls[i as usize].radius));
        let scale = (hi - lo).length() + rmax;
        let h = |k: u32, n: DVec3| c(&balls[k as usize]).dot(n) + balls[k as usize].radius;
        let mut ids = visible.to_vec();
        ids.sort_unstable();
        let mut out = Vec::new();
        for (p, &a) in ids.iter().enumerate() {
            for (q, &b) in ids.iter().enumerate().skip(p + 1) {
                for &cc in &ids[q + 1..] {
                    let (ba, bb, bc) = (&balls[a as usize], &balls[b as usize], &balls[cc as usize]);
                    let (u1, u2) = (c(bb) - c(ba), c(bc) - c(ba));
                    let (d1, d2) = (ba.radius - bb.radius, ba.radius - bc.radius);
                    let (g11, g12, g22) = (u1.dot(u1), u1.dot(u2), u2.dot(u2));
                    let det = g11 * g22 - g12 * g12;
                    if det <= 1e-12 * g11 * g22 {
                        continue;
                    }
                    let (al, be) = ((d1 * g22 - d2 * g12) / det, (d2 * g11 - d1 * g12) / det);
                    let p0 = al * u1 + be * u2;
                    let rest = 1.0 - p0.length_squared();
                    if rest < 0.0 {
                        continue;
                    }
                    let m = u1.cross(u2).normalize();
                    for sgn in [-1.0, 1.0] {
                        let n = p0 + sgn * rest.sqrt() * m;
                        let top = h(a, n);
                        if ids.iter().all(|&k| k == a || k == b || k == cc || h(k, n) < top - 1e-9 * scale) {
                            out.push(HullTriangle { balls: [a, b, cc], normal: n });
                        }
                    }
                }
            }
        }
        out.sort_by(|p, q| {
            p.balls.cmp(&q.balls).then_with(|| p.normal.x.total_cmp(&q.normal.x))
        });
        out
    }

    fn assert_matches(balls: &[Ball], visible: &[u32], label: &str) -> usize {
        let got = hull_triangles(balls, visible);
        let mut want = brute_force(balls, visible);
        // Same order as the crate (balls, then normal) for a pairwise comparison.
        want.sort_by(|p, q| {
            p.balls.cmp(&q.balls).then_with(|| {
                (p.normal.x, p.normal.y, p.normal.z).partial_cmp(&(q.normal.x, q.normal.y, q.normal.z)).unwrap()
            })
        });
        assert_eq!(
            got.iter().map(|t| t.balls).collect::<Vec<_>>(),
            want.iter().map(|t| t.balls).collect::<Vec<_>>(),
            "{label}: triples differ"
        );
        for (g, w) in got.iter().zip(&want) {
            assert!((g.normal - w.normal).length() < 1e-9, "{label}: {g:?} vs {w:?}");
            assert!((g.normal.length() - 1.0).abs() < 1e-12, "{label}: normal not unit");
        }
        got.len()
    }

    fn random_set(rng: &mut SplitMix, n: usize, half: f64, equal: bool) -> Vec<Ball> {
        let r0 = rng.range(0.2, 2.0);
        (0..n)
            .map(|_| {
                let p = [rng.range(-half, half), rng.range(-half, half), rng.range(-half, half)];
                Ball::new(p, if equal { r0 } else { rng.range(0.2, 2.0) })
            })
            .collect()
    }

    #[test]
    fn random_sets_match_brute_force() {
        let mut total = 0;
        for seed in 0..60u64 {
            let mut rng = SplitMix(seed * 7919 + 1);
            let n = 4 + (rng.next() % 22) as usize;
            let half = [2.0, 5.0, 20.0][(seed % 3) as usize];
            let balls = random_set(&mut rng, n, half, seed % 4 == 0);
            let mut visible = uncontained(&balls);
            if seed % 5 == 1 {
                visible.retain(|_| rng.unit() > 0.2); // ignored balls must not count
            }
            total += assert_matches(&balls, &visible, &format!("seed {seed}"));
        }
        assert!(total > 300, "too few triangles overall: {total}");
    }

    /// One big ball with small ones poking out in random directions: the big ball's region has
    /// many holes and the spherical diagram falls apart into components that no arc joins.
    #[test]
    fn big_ball_with_islands_matches_brute_force() {
        for seed in 0..30u64 {
            let mut rng = SplitMix(seed + 1000);
            let mut balls = vec![Ball::new([0.1, -0.2, 0.05], 4.0)];
            for _ in 0..(3 + seed as usize % 20) {
                let d = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                let r = rng.range(0.2, 1.0);
                let p = d * (4.0 - r + rng.range(0.05, 0.6));
                balls.push(Ball::new(p.to_array(), r));
            }
            let visible = uncontained(&balls);
            assert_matches(&balls, &visible, &format!("islands seed {seed}"));
        }
    }

    #[test]
    fn two_opposite_clusters_are_both_found() {
        let mut balls = vec![Ball::new([0.0, 0.0, 0.0], 5.0)];
        for side in [1.0, -1.0] {
            for (y, z, r) in [(0.3, 0.1, 0.5), (-0.2, 0.35, 0.6), (-0.1, -0.4, 0.55)] {
                balls.push(Ball::new([side * 4.9, y, z], r));
            }
        }
        let visible: Vec<u32> = (0..balls.len() as u32).collect();
        let got = hull_triangles(&balls, &visible);
        assert!(got.iter().any(|t| t.normal.x > 0.5) && got.iter().any(|t| t.normal.x < -0.5), "{got:?}");
        assert_matches(&balls, &visible, "two clusters");
    }

    fn tetrahedron() -> Vec<Ball> {
        [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]]
            .iter()
            .map(|&p| Ball::new(p, 0.5))
            .collect()
    }

    #[test]
    fn tetrahedron_has_four_face_normals() {
        let balls = tetrahedron();
        let got = hull_triangles(&balls, &[0, 1, 2, 3]);
        assert_eq!(got.len(), 4);
        for t in &got {
            let missing = (0..4).find(|k| !t.balls.contains(k)).unwrap();
            let want = -c(&balls[missing as usize]).normalize();
            assert!((t.normal - want).length() < 1e-12, "{t:?}");
        }
        assert_matches(&balls, &[0, 1, 2, 3], "tetrahedron");
    }

    #[test]
    fn hidden_and_ignored_balls_do_not_count() {
        let mut balls = tetrahedron();
        balls.push(Ball::new([1.1, 0.9, 1.0], 0.2)); // inside ball 0
        balls.push(Ball::new([30.0, 0.0, 0.0], 3.0)); // would dominate +x, but is not visible
        let got = hull_triangles(&balls, &[0, 1, 2, 3]);
        let plain = hull_triangles(&tetrahedron(), &[3, 2, 1, 0, 1]);
        assert_eq!(got, plain);
        assert_eq!(got.len(), 4);
    }

    #[test]
    fn perturbed_cube_has_twelve() {
        let balls: Vec<Ball> = (0..8)
            .map(|k| {
                let p = [(k & 1) as f64 * 2.0 - 1.0, (k >> 1 & 1) as f64 * 2.0 - 1.0, (k >> 2) as f64 * 2.0 - 1.0];
                Ball::new(p, 0.5 + 0.013 * k as f64 + 0.002 * (k * k) as f64)
            })
            .collect();
        let visible: Vec<u32> = (0..8).collect();
        assert_eq!(assert_matches(&balls, &visible, "cube"), 12);
    }

    #[test]
    fn too_few_or_collinear_gives_nothing() {
        let two = [Ball::new([0.0, 0.0, 0.0], 1.0), Ball::new([3.0, 1.0, 0.0], 0.5)];
        assert!(hull_triangles(&two, &[0, 1]).is_empty());
        assert!(hull_triangles(&two, &[]).is_empty());
        let line: Vec<Ball> = (0..5).map(|k| Ball::new([k as f64 * 2.0, 0.0, 0.0], 0.5 + 0.1 * k as f64)).collect();
        let visible: Vec<u32> = (0..5).collect();
        assert!(hull_triangles(&line, &visible).is_empty());
        assert!(brute_force(&line, &visible).is_empty());
    }

    /// Many balls: every triangle is a genuine tie with all balls behind, and every arc leaving a
    /// triangle ends at another one (the found set is closed under the wrap).
    #[test]
    fn many_balls_are_consistent() {
        let mut rng = SplitMix(42);
        let balls = random_set(&mut rng, 20_000, 30.0, false);
        let visible: Vec<u32> = (0..balls.len() as u32).collect();
        let got = hull_triangles(&balls, &visible);
        assert!(got.len() >= 4);
        let h = |k: usize, n: DVec3| c(&balls[k]).dot(n) + balls[k].radius;
        for t in &got {
            let top = h(t.balls[0] as usize, t.normal);
            for &k in &t.balls {
                assert!((h(k as usize, t.normal) - top).abs() < 1e-9);
            }
            assert!((0..balls.len()).all(|k| h(k, t.normal) <= top + 1e-9));
        }
        // Each arc (pair) of a connected, closed diagram is shared by exactly two vertex ends.
        let mut arcs: HashMap<[u32; 2], usize> = HashMap::new();
        for t in &got {
            let [a, b, c] = t.balls;
            for p in [[a, b], [a, c], [b, c]] {
                *arcs.entry(p).or_default() += 1;
            }
        }
        assert!(arcs.values().all(|&v| v % 2 == 0), "an arc has a loose end");
    }

    /// Every found boundary cycle, for the tests of areas and containment.
    fn cycles_of(balls: &[Ball], visible: &[u32]) -> (Vec<Cycle>, usize) {
        let set = BallSet::new(balls, visible);
        let mut wrap = Wrap::new(&set);
        wrap.run();
        let steps = wrap.steps;
        for t in &mut wrap.tris {
            t.walked = [false; 3];
        }
        let mut cycles = Vec::new();
        for t in 0..wrap.tris.len() {
            for p in 0..3 {
                if !wrap.tris[t].walked[p] {
                    cycles.extend(wrap.walk(t, wrap.tris[t].balls[p]));
                }
            }
        }
        (cycles, steps)
    }

    /// With equal radii the regions are the normal cones of a convex polytope, so the diagram is
    /// connected: the disks S(β) are exactly the regions, tile the sphere (areas sum to 4π), and
    /// each direction lies in exactly one of them, that of its argmax. Also no probe seeds.
    #[test]
    fn cycles_tile_the_sphere_for_equal_radii() {
        for seed in 0..20u64 {
            let mut rng = SplitMix(seed + 77);
            let balls = random_set(&mut rng, 6 + seed as usize, 3.0, true);
            let visible: Vec<u32> = (0..balls.len() as u32).collect();
            let (cycles, steps) = cycles_of(&balls, &visible);
            let tris = hull_triangles(&balls, &visible).len();
            assert_eq!(steps, 1 + tris, "seed {seed}: probes seeded needlessly");
            let area: f64 = cycles.iter().map(|c| c.area).sum();
            assert!((area - 2.0 * TAU).abs() < 1e-9, "seed {seed}: area {area}");
            let set = BallSet::new(&balls, &visible);
            for _ in 0..200 {
                let v = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                let inside: Vec<usize> = cycles.iter().filter(|c| c.contains(v)).map(|c| c.owner).collect();
                assert_eq!(inside, vec![set.argmax(v)], "seed {seed}: {v:?}");
            }
        }
    }

    #[test]
    fn cycles_with_unequal_radii_have_positive_area() {
        for seed in 0..20u64 {
            let mut rng = SplitMix(seed + 500);
            let balls = random_set(&mut rng, 15, 3.0, false);
            let visible = uncontained(&balls);
            let (cycles, _) = cycles_of(&balls, &visible);
            let area: f64 = cycles.iter().map(|c| c.area).sum();
            assert!(cycles.iter().all(|c| c.area > 0.0 && c.area < 2.0 * TAU));
            // Nested disks (islands) only add area; a connected diagram tiles exactly.
            assert!(area > 2.0 * TAU - 1e-9, "seed {seed}: area {area}");
        }
    }

    /// Islands inside islands: a medium ball poking out of a big one (a circle arc without
    /// vertices around it, or a few vertices), small balls poking out of the medium one, and
    /// another cluster elsewhere on the big ball.
    #[test]
    fn nested_islands_match_brute_force() {
        for seed in 0..40u64 {
            let mut rng = SplitMix(seed + 9000);
            let mut balls = vec![Ball::new([0.0, 0.0, 0.0], 5.0)];
            let axis = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
            let mid = axis * 3.5;
            balls.push(Ball::new(mid.to_array(), 2.0));
            for _ in 0..(seed as usize % 6) {
                let d = (axis + 0.5 * DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))).normalize();
                let r = rng.range(0.1, 0.4);
                balls.push(Ball::new((mid + d * (2.0 - r + rng.range(0.02, 0.2))).to_array(), r));
            }
            for _ in 0..(seed as usize % 4) {
                let d = (-axis + 0.4 * DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))).normalize();
                let r = rng.range(0.2, 0.8);
                balls.push(Ball::new((d * (5.0 - r + rng.range(0.05, 0.3))).to_array(), r));
            }
            let visible = uncontained(&balls);
            assert_matches(&balls, &visible, &format!("nested seed {seed}"));
        }
    }

    /// Sets of a few blocks, so that the block pruning of the scans is exercised against the
    /// brute force too.
    #[test]
    fn mid_size_sets_match_brute_force() {
        for seed in 0..8u64 {
            let mut rng = SplitMix(seed + 4242);
            let n = 90 + 10 * seed as usize;
            let balls = random_set(&mut rng, n, [6.0, 15.0][seed as usize % 2], seed % 3 == 0);
            let visible = uncontained(&balls);
            assert_matches(&balls, &visible, &format!("mid seed {seed}"));
        }
    }

    /// Thousands of balls (groups of blocks pruned): the found cycles must tile the sphere, each
    /// sampled direction lying in exactly one disk S(β), that of its argmax ball; a missed
    /// vertex would break a cycle or leave a hole. Also every triangle is a genuine tie.
    #[test]
    fn thousands_of_balls_tile_the_sphere() {
        for (seed, equal) in [(1u64, true), (2, false), (3, false)] {
            let mut rng = SplitMix(seed);
            let n = 6000;
            let side = (18.0 * n as f64).cbrt();
            let balls: Vec<Ball> = (0..n)
                .map(|_| {
                    let p = [rng.range(0.0, side), rng.range(0.0, side), rng.range(0.0, side)];
                    Ball::new(p, if equal { 1.5 } else { rng.range(1.2, 1.9) })
                })
                .collect();
            let visible = uncontained(&balls);
            let got = hull_triangles(&balls, &visible);
            let h = |k: u32, n: DVec3| c(&balls[k as usize]).dot(n) + balls[k as usize].radius;
            for t in &got {
                let top = h(t.balls[0], t.normal);
                assert!(t.balls.iter().all(|&k| (h(k, t.normal) - top).abs() < 1e-9));
                assert!(visible.iter().all(|&k| h(k, t.normal) <= top + 1e-9));
            }
            let (cycles, _) = cycles_of(&balls, &visible);
            let area: f64 = cycles.iter().map(|c| c.area).sum();
            assert!((area - 2.0 * TAU).abs() < 1e-8, "seed {seed}: area {area}");
            let set = BallSet::new(&balls, &visible);
            for _ in 0..2000 {
                let v = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                let inside: Vec<usize> = cycles.iter().filter(|c| c.contains(v)).map(|c| c.owner).collect();
                assert_eq!(inside, vec![set.argmax(v)], "seed {seed}: {v:?}");
            }
        }
    }

    /// Degenerate inputs (four or more balls on one supporting plane: a cube, a grid with equal
    /// radii) end, and whatever they yield is a genuine tie with every ball behind.
    #[test]
    fn degenerate_inputs_stay_valid() {
        let cube: Vec<Ball> = (0..8)
            .map(|k| Ball::new([(k & 1) as f64, (k >> 1 & 1) as f64, (k >> 2) as f64], 0.25))
            .collect();
        let grid: Vec<Ball> = (0..125)
            .map(|k| Ball::new([(k % 5) as f64, (k / 5 % 5) as f64, (k / 25) as f64], 0.3))
            .collect();
        for (label, balls) in [("cube", cube), ("grid", grid)] {
            let visible: Vec<u32> = (0..balls.len() as u32).collect();
            let got = hull_triangles(&balls, &visible);
            let h = |k: u32, n: DVec3| c(&balls[k as usize]).dot(n) + balls[k as usize].radius;
            assert!(!got.is_empty(), "{label}");
            for t in &got {
                let top = h(t.balls[0], t.normal);
                assert!(t.balls.iter().all(|&k| (h(k, t.normal) - top).abs() < 1e-8), "{label}: {t:?}");
                assert!(visible.iter().all(|&k| h(k, t.normal) <= top + 1e-8), "{label}: {t:?}");
            }
            eprintln!("{label}: {} triangles", got.len());
        }
    }

    #[test]
    #[ignore]
    fn timing() {
        for n in [20_000usize, 200_000, 1_000_000] {
            // Protein density as in the benchmark: one ball per 18 Å³, radii in [1.2, 1.9].
            let mut rng = SplitMix(n as u64);
            let side = (18.0 * n as f64).cbrt();
            let balls: Vec<Ball> = (0..n)
                .map(|_| Ball::new([rng.range(0.0, side), rng.range(0.0, side), rng.range(0.0, side)], rng.range(1.2, 1.9)))
                .collect();
            let visible: Vec<u32> = (0..n as u32).collect();
            let t0 = std::time::Instant::now();
            let set = BallSet::new(&balls, &visible);
            let t1 = t0.elapsed();
            let mut wrap = Wrap::new(&set);
            wrap.run();
            eprintln!("n={n}: {} triangles, {} steps, set {t1:?}, total {:?}", wrap.tris.len(), wrap.steps, t0.elapsed());
        }
    }
}
