//! One step of the wrap: follow arcs ([`Walk`]s) from a known vertex to the first ball that
//! catches up with the one holding the maximum, all walks of a step in one pass over the balls.
//!
//! The pass is where the time goes, so [`Catch`] bounds whole groups and blocks of balls
//! against the best catch so far and skips them, and orders the candidates by a
//! trigonometry-free stand-in for the angle.

use glam::DVec3;

use super::ball_set::{BallSet, Block};
use super::circle::Circle;
use super::NO;

/// One arc to follow: along `circle` from angle `start` in direction `dir` (±1), starting where
/// `base` holds the maximum; `skip` are the balls of the arc itself, `hint` a ball known to catch
/// up eventually (the one being left behind), or NO.
#[derive(Clone, Copy)]
pub(super) struct Walk {
    pub(super) circle: Circle,
    pub(super) base: usize,
    pub(super) skip: [usize; 2],
    pub(super) hint: usize,
    pub(super) start: (f64, f64),
    pub(super) dir: f64,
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
pub(super) fn first_catches(set: &BallSet, walks: &[Walk]) -> Vec<Option<(usize, (f64, f64))>> {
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
