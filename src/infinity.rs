//! Hull triangles: the directions in which three balls tie for the largest support value.
//!
//! Far along an unbounded Voronoi edge of gates (a, b, c), the empty tangent spheres tend to the
//! half-space beyond a plane tangent to a, b and c with every ball behind it, so each unbounded
//! edge end is one *hull triangle*: a unit direction n with h_a = h_b = h_c = max_k h_k, where
//! h_k(n) = c_k·n + r_k is the support value. A Ray edge has one such end, a Line edge two.
//!
//! The dominance regions {n : h_i(n) maximal} tile the sphere of directions; the hull triangles
//! are the vertices of that spherical diagram and the pairs tying for the maximum are its arcs
//! (each arc lies on the circle h_x = h_y of its pair). We gift-wrap the diagram: a step follows
//! one arc from a known vertex to the first ball that catches up, one O(n) scan per step.
//!
//! The spherical diagram need not be connected: a big ball with small balls poking out of it on
//! opposite sides owns a region with two holes, and the clusters' vertices are not joined by any
//! arc. So after wrapping from a seed we probe every known ball i for holes not yet explained:
//! the cap where a ball k beats i is centred on v = (c_k − c_i)/|c_k − c_i|; if v is on i's side
//! of every arc of i found so far although k is no known neighbour of i, we seed a new wrap at v.
//! A hole that contains a missing component always contains the cap centre of one of its
//! neighbours of i, so this finds the usual cases (all the brute-force tests below); it is a
//! probe, not a proof of completeness for every nesting of holes.

use std::collections::{HashMap, HashSet, VecDeque};

use glam::DVec3;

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
/// part; others are ignored; duplicates in `visible` are ignored). The visible balls are expected
/// to contain no other visible ball (hidden balls removed). Sorted by balls, then by normal.
///
/// Degenerate input (four or more balls tangent to one supporting plane, a ball whose cap just
/// touches an arc) yields whatever the wrap meets there; the work is capped at 8·n + 64 steps,
/// after which the triangles found so far are returned.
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
        .map(|t| HullTriangle { balls: t.balls.map(|k| set.ids[k]), normal: t.normal })
        .collect();
    out.sort_by(|p, q| {
        p.balls.cmp(&q.balls).then_with(|| {
            p.normal.to_array().iter().zip(q.normal.to_array()).fold(
                std::cmp::Ordering::Equal,
                |acc, (a, b)| acc.then_with(|| a.total_cmp(&b)),
            )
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

/// The visible balls, ascending by index so that "lowest local index" means "lowest caller index",
/// with centres shifted to the middle of their bounding box: support values are compared by
/// difference, and far-off coordinates would otherwise swamp those differences.
struct BallSet {
    ids: Vec<u32>,
    c: Vec<DVec3>,
    r: Vec<f64>,
    /// Absolute tolerance for comparing support values: 1e-9 of the input's size.
    tol: f64,
}

impl BallSet {
    fn new(balls: &[Ball], visible: &[u32]) -> Self {
        let mut ids = visible.to_vec();
        ids.sort_unstable();
        ids.dedup();
        let raw: Vec<DVec3> = ids.iter().map(|&i| DVec3::from_array(balls[i as usize].center)).collect();
        let lo = raw.iter().fold(DVec3::splat(f64::INFINITY), |a, &p| a.min(p));
        let hi = raw.iter().fold(DVec3::splat(f64::NEG_INFINITY), |a, &p| a.max(p));
        let mid = if raw.is_empty() { DVec3::ZERO } else { 0.5 * (lo + hi) };
        let r: Vec<f64> = ids.iter().map(|&i| balls[i as usize].radius).collect();
        let rmax = r.iter().fold(0.0f64, |a, &b| a.max(b));
        let size = if raw.is_empty() { 0.0 } else { (hi - lo).length() } + rmax;
        BallSet { ids, c: raw.iter().map(|&p| p - mid).collect(), r, tol: 1e-9 * size.max(f64::MIN_POSITIVE) }
    }

    fn len(&self) -> usize {
        self.ids.len()
    }

    fn h(&self, k: usize, n: DVec3) -> f64 {
        self.c[k].dot(n) + self.r[k]
    }

    /// The ball with the largest support value at n, lowest index on ties.
    fn argmax(&self, n: DVec3) -> usize {
        let mut best = 0;
        for k in 1..self.len() {
            if self.h(k, n) > self.h(best, n) {
                best = k;
            }
        }
        best
    }

    /// The (up to two) directions where sorted balls a < b < c tie, as [minus, plus] along
    /// m = (c_b − c_a) × (c_c − c_a): the two solutions lie on either side of the centres' plane.
    fn triple_normals(&self, [a, b, c]: [usize; 3]) -> Option<[DVec3; 2]> {
        let (u1, u2) = (self.c[b] - self.c[a], self.c[c] - self.c[a]);
        let (d1, d2) = (self.r[a] - self.r[b], self.r[a] - self.r[c]);
        let m = u1.cross(u2);
        let mm = m.length_squared();
        if !(mm > 1e-24 * u1.length_squared() * u2.length_squared()) {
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

/// A circle on the sphere of directions, n(θ) = o + s (cos θ e1 + sin θ e2), angles kept as unit
/// (cos, sin) pairs so that no step needs trigonometric functions.
#[derive(Clone, Copy)]
struct Circle {
    o: DVec3,
    s: f64,
    e1: DVec3,
    e2: DVec3,
}

impl Circle {
    /// The great circle through n0 heading towards t (both unit, t ⊥ n0).
    fn great(n0: DVec3, t: DVec3) -> Self {
        Circle { o: DVec3::ZERO, s: 1.0, e1: n0, e2: t }
    }

    /// The circle h_x = h_y: n·û = δ with û = (c_x − c_y)/|c_x − c_y|, δ = (r_y − r_x)/|c_x − c_y|.
    fn pair(set: &BallSet, x: usize, y: usize) -> Option<Self> {
        let d = set.c[x] - set.c[y];
        let len = d.length();
        if !(len > 0.0) {
            return None;
        }
        let u = d / len;
        let delta = (set.r[y] - set.r[x]) / len;
        let s2 = 1.0 - delta * delta;
        if !(s2 > 0.0) {
            return None; // one ball contains the other: the pair never ties
        }
        let e1 = u.any_orthonormal_vector();
        Some(Circle { o: delta * u, s: s2.sqrt(), e1, e2: u.cross(e1) })
    }

    fn angle(&self, n: DVec3) -> (f64, f64) {
        let (x, y) = (n.dot(self.e1), n.dot(self.e2));
        let l = x.hypot(y);
        (x / l, y / l)
    }

    fn point(&self, (cos, sin): (f64, f64)) -> DVec3 {
        (self.o + self.s * (cos * self.e1 + sin * self.e2)).normalize()
    }

    /// h_k − h_base along the circle is A cos θ + B sin θ − C.
    fn tie(&self, set: &BallSet, base: usize, k: usize) -> (f64, f64, f64) {
        let g = set.c[k] - set.c[base];
        (self.s * g.dot(self.e1), self.s * g.dot(self.e2), set.r[base] - set.r[k] - g.dot(self.o))
    }
}

/// A monotone stand-in for the angle of (x, y) in [0, 2π), mapped to [0, 4): only its order
/// matters, and unlike 1 − cos it keeps full precision for small advances.
fn diamond(x: f64, y: f64) -> f64 {
    if y >= 0.0 {
        if x >= 0.0 { y / (x + y) } else { 1.0 - x / (y - x) }
    } else if x < 0.0 {
        2.0 - y / (-x - y)
    } else {
        3.0 + x / (x - y)
    }
}

/// Moving along `circle` from angle `start` in direction `dir` (±1) while `base` holds the maximum,
/// the first ball other than `skip` to catch up with `base`, and the angle where it does.
///
/// Each ball's tie equation has two roots; only the one where h_k − h_base rises in the direction
/// of travel can end the arc, so the root behind us at `start` (the ball we are leaving) is never
/// taken for an advance of zero.
fn first_catch(
    set: &BallSet,
    circle: &Circle,
    base: usize,
    skip: [usize; 2],
    start: (f64, f64),
    dir: f64,
) -> Option<(usize, (f64, f64))> {
    let mut best: Option<(f64, usize, f64, f64)> = None;
    for k in 0..set.len() {
        if k == skip[0] || k == skip[1] {
            continue;
        }
        let (a, b, c) = circle.tie(set, base, k);
        let rr = a * a + b * b;
        let disc = rr - c * c;
        if disc < 0.0 {
            continue; // never ties on this circle
        }
        // A centre on the circle's axis gives a constant difference: it ties everywhere or nowhere.
        if rr <= 1e-24 * circle.s * circle.s * (set.c[k] - set.c[base]).length_squared() {
            continue;
        }
        let sq = disc.sqrt();
        // Rising root θ* = φ − dir·α with (cos φ, sin φ) = (A, B)/R, cos α = C/R; scaled by R².
        let (x, y) = (a * c + dir * b * sq, b * c - dir * a * sq);
        let ahead = diamond(x * start.0 + y * start.1, dir * (y * start.0 - x * start.1));
        if best.map_or(true, |(key, ..)| ahead < key) {
            best = Some((ahead, k, x, y));
        }
    }
    best.map(|(_, k, x, y)| {
        let l = x.hypot(y);
        (k, (x / l, y / l))
    })
}

/// A found triangle in local indices (the `seen` set tells the two solutions of one triple apart).
#[derive(Clone, Copy)]
struct Tri {
    balls: [usize; 3],
    normal: DVec3,
}

struct Wrap<'a> {
    set: &'a BallSet,
    tris: Vec<Tri>,
    seen: HashSet<([usize; 3], bool)>,
    todo: VecDeque<usize>,
    /// Arc neighbours found so far (pairs of a triangle, and vertex-free circles).
    neighbours: HashMap<usize, Vec<usize>>,
    known: Vec<usize>,
    probed: usize,
    steps: usize,
    cap: usize,
}

impl<'a> Wrap<'a> {
    fn new(set: &'a BallSet) -> Self {
        Wrap {
            set,
            tris: Vec::new(),
            seen: HashSet::new(),
            todo: VecDeque::new(),
            neighbours: HashMap::new(),
            known: Vec::new(),
            probed: 0,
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
        while self.probed < self.known.len() && self.steps < self.cap {
            let i = self.known[self.probed];
            self.probed += 1;
            self.probe(i);
        }
    }

    fn expand_all(&mut self) {
        while let Some(t) = self.todo.pop_front() {
            if self.steps >= self.cap {
                return;
            }
            self.steps += 1;
            self.expand(t);
        }
    }

    /// Follows the three arcs leaving triangle `t` to their other ends.
    fn expand(&mut self, t: usize) {
        let Tri { balls: [a, b, c], normal, .. } = self.tris[t];
        for (x, y, z) in [(a, b, c), (a, c, b), (b, c, a)] {
            let Some(circle) = Circle::pair(self.set, x, y) else { continue };
            let start = circle.angle(normal);
            // Leave the vertex on the side where z falls behind: the arc of (x, y) runs there.
            let (az, bz, _) = circle.tie(self.set, x, z);
            let dir = if bz * start.0 - az * start.1 > 0.0 { -1.0 } else { 1.0 };
            if let Some((k, r)) = first_catch(self.set, &circle, x, [x, y], start, dir) {
                self.add([x, y, k], circle.point(r));
            }
        }
    }

    /// Records the triple's exact tie direction nearest `approx` (the circle walk loses accuracy
    /// near tangencies, the 3×3 solve does not). Returns false if the triple has no such direction.
    fn add(&mut self, mut balls: [usize; 3], approx: DVec3) -> bool {
        balls.sort_unstable();
        let Some(roots) = self.set.triple_normals(balls) else { return false };
        let plus = (roots[1] - approx).length() < (roots[0] - approx).length();
        let normal = roots[plus as usize];
        if (normal - approx).length() > 1e-6 {
            return false;
        }
        if self.seen.insert((balls, plus)) {
            self.tris.push(Tri { balls, normal });
            self.todo.push_back(self.tris.len() - 1);
            let [a, b, c] = balls;
            self.link(a, b);
            self.link(a, c);
            self.link(b, c);
        }
        true
    }

    fn link(&mut self, x: usize, y: usize) {
        for (p, q) in [(x, y), (y, x)] {
            let list = self.neighbours.entry(p).or_default();
            if list.is_empty() {
                self.known.push(p);
            }
            if !list.contains(&q) {
                list.push(q);
            }
        }
    }

    /// Starts a wrap at direction n0 (unit). Returns true if it reached an arc of the diagram.
    fn seed(&mut self, n0: DVec3) -> bool {
        let set = self.set;
        self.steps += 1;
        let a = set.argmax(n0);
        // Rotate towards the centre of the cap where some other ball beats a: a loses the
        // maximum before getting there, so the first catch is an arc of a's region.
        let Some(b0) = (0..set.len()).find(|&k| k != a && set.c[k] != set.c[a]) else { return false };
        let v = (set.c[b0] - set.c[a]).normalize();
        let t = v - v.dot(n0) * n0;
        let t = if t.length() > 1e-6 { t.normalize() } else { n0.any_orthonormal_vector() };
        let great = Circle::great(n0, t);
        let Some((b, r)) = first_catch(set, &great, a, [a, a], (1.0, 0.0), 1.0) else { return false };
        let n1 = great.point(r);
        // A tie at n0 itself would have made a a wrong start; then the catch is not on the diagram.
        if (0..set.len()).any(|k| set.h(k, n1) > set.h(a, n1) + set.tol) {
            return false;
        }
        let Some(circle) = Circle::pair(set, a, b) else { return false };
        match first_catch(set, &circle, a, [a, b], circle.angle(n1), 1.0) {
            Some((c, r)) => self.add([a, b, c], circle.point(r)),
            None => {
                self.link(a, b); // the whole circle is an arc: no vertex, but it bounds two regions
                true
            }
        }
    }

    /// Seeds a wrap in every cap of ball i that might hide a component not found yet (see the
    /// module comment). Caps of known neighbours are excluded: they border found arcs.
    fn probe(&mut self, i: usize) {
        let set = self.set;
        let beaten = |nb: &[usize], v: DVec3| nb.iter().any(|&j| set.h(j, v) > set.h(i, v) + set.tol);
        let centre = |k: usize| {
            let g = set.c[k] - set.c[i];
            let len = g.length();
            (len > set.r[i] - set.r[k] && len > 0.0).then(|| g / len)
        };
        // Only balls within reach of i (centres closer than both radii plus twice the largest)
        // are probed: every interior ball's cap centre passes the test below, and seeding one
        // O(n) wrap for each made the probe quadratic (53 s on 58,870 atoms). An island cut by a
        // far ball is a face of two balls that the tracer's walks from ball k find instead.
        let reach = set.r.iter().fold(0.0f64, |m, &r| m.max(r)) * 2.0;
        let candidates: Vec<usize> = {
            let nb = &self.neighbours[&i];
            (0..set.len())
                .filter(|&k| k != i && !nb.contains(&k))
                .filter(|&k| (set.c[k] - set.c[i]).length() <= set.r[i] + set.r[k] + reach)
                .filter(|&k| centre(k).is_some_and(|v| !beaten(nb, v)))
                .collect()
        };
        for k in candidates {
            if self.steps >= self.cap {
                return;
            }
            // Earlier seeds may have found k's arc with i, or arcs that now cover the centre.
            let nb = &self.neighbours[&i];
            let v = centre(k).expect("candidate has a cap");
            if nb.contains(&k) || beaten(nb, v) {
                continue;
            }
            self.seed(v);
            self.expand_all();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct SplitMix(u64);

    impl SplitMix {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.unit()
        }
    }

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
}
