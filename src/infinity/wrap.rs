//! The gift wrap of the spherical diagram: [`Wrap`] seeds at a few generic directions, expands
//! every found vertex ([`Tri`]) along its arcs until the component closes, then walks the
//! boundary cycles of the found regions and probes inside them for components not yet found,
//! all within a cap on the number of steps.

use std::collections::{HashMap, HashSet, VecDeque};
use std::f64::consts::TAU;

use glam::DVec3;

use super::ball_set::BallSet;
use super::circle::{ahead, Circle};
use super::cycle::{Arc, Cycle};
use super::scan::{first_catches, Walk};
use super::NO;

/// Seed directions for the first wrap. Axis directions tie on symmetric inputs (grids, cubes),
/// which would make the argmax at the seed ambiguous, so these are deliberately generic.
const SEEDS: [[f64; 3]; 4] = [
    [0.862_856_209_461_017, 0.425_597_032_608_529, 0.272_674_525_071_821],
    [-0.311_639_470_129_448, 0.813_224_730_991_117, -0.491_504_291_386_113],
    [0.183_415_927_301_877, -0.644_890_117_290_351, 0.742_270_611_853_099],
    [-0.705_013_370_255_113, -0.229_881_504_110_613, -0.671_003_842_761_041],
];

/// A found triangle in local indices. `next[s]` is the triangle at the other end of the arc of
/// pair s (0: balls 0–1, 1: balls 0–2, 2: balls 1–2), or NO; `walked[p]`: the boundary cycle
/// of ball p through this corner has been probed.
#[derive(Clone, Copy)]
pub(super) struct Tri {
    pub(super) balls: [usize; 3],
    pub(super) normal: DVec3,
    next: [usize; 3],
    pub(super) walked: [bool; 3],
}

const PAIRS: [(usize, usize, usize); 3] = [(0, 1, 2), (0, 2, 1), (1, 2, 0)];

fn slot(balls: [usize; 3], x: usize, y: usize) -> usize {
    PAIRS.iter().position(|&(p, q, _)| (balls[p], balls[q]) == (x.min(y), x.max(y))).expect("pair of the triangle")
}

/// The state of one wrap over a [`BallSet`]: the triangles found, the queue of those to expand,
/// and the step count against the cap.
pub(super) struct Wrap<'a> {
    set: &'a BallSet,
    pub(super) tris: Vec<Tri>,
    /// Sorted triple and which of its two solutions (`plus`, see `triple_normals`).
    seen: HashMap<([usize; 3], bool), usize>,
    todo: VecDeque<usize>,
    /// Pairs whose whole circle is an arc (no vertex on it).
    circles: Vec<[usize; 2]>,
    circle_set: HashSet<[usize; 2]>,
    pub(super) steps: usize,
    cap: usize,
}

impl<'a> Wrap<'a> {
    pub(super) fn new(set: &'a BallSet) -> Self {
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

    pub(super) fn run(&mut self) {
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
    pub(super) fn walk(&mut self, t0: usize, i: usize) -> Option<Cycle> {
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
