//! The balls a wrap scans, laid out for speed: [`BallSet`] keeps the visible balls in Morton order
//! as coordinate arrays, grouped into [`Block`]s (and groups of blocks) with bounding spheres so
//! that a scan can skip every block that cannot matter; it also answers the basic support-value
//! questions (largest value in a direction, anything above a level, the tie directions of a
//! triple).

use glam::DVec3;

use crate::spatial_order::morton_code;
use crate::Ball;

/// The visible balls in Morton order, with centres shifted to the middle of their bounding box:
/// support values are compared by difference, and far-off coordinates would otherwise swamp
/// those differences. Every step scans all balls, so they are stored as coordinate arrays and
/// grouped into blocks of nearby balls whose bounding spheres let a scan skip whole blocks.
pub(super) struct BallSet {
    pub(super) ids: Vec<u32>,
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    pub(super) r: Vec<f64>,
    pub(super) blocks: Vec<Block>,
    /// Groups of BLOCK consecutive blocks (their `start..end` index `blocks`).
    pub(super) groups: Vec<Block>,
    /// Absolute tolerance for support values: 1e-9 of the input's size.
    pub(super) tol: f64,
}

/// Balls (or blocks) `start..end`, the balls all within `rho` of `c`; `top` = max |c_k − c| + r_k
/// bounds their support values by c·n + top in every direction.
pub(super) struct Block {
    pub(super) c: DVec3,
    pub(super) rho: f64,
    pub(super) top: f64,
    pub(super) rmin: f64,
    pub(super) start: usize,
    pub(super) end: usize,
}

const BLOCK: usize = 32;

impl BallSet {
    pub(super) fn new(balls: &[Ball], visible: &[u32]) -> Self {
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

    pub(super) fn len(&self) -> usize {
        self.ids.len()
    }

    pub(super) fn c(&self, k: usize) -> DVec3 {
        DVec3::new(self.x[k], self.y[k], self.z[k])
    }

    pub(super) fn h(&self, k: usize, n: DVec3) -> f64 {
        self.x[k] * n.x + self.y[k] * n.y + self.z[k] * n.z + self.r[k]
    }

    /// The ball with the largest support value at n (the first in the set's order on ties).
    pub(super) fn argmax(&self, n: DVec3) -> usize {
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
    pub(super) fn any_above(&self, n: DVec3, level: f64) -> bool {
        self.blocks.iter().any(|b| b.c.dot(n) + b.top > level && (b.start..b.end).any(|k| self.h(k, n) > level))
    }

    /// Whether a ball other than `own`, and not a near duplicate of one of them (within a
    /// thousand tolerances, as `minkowski::near_duplicates` counts them), has a support value at
    /// n of at least `level`.
    pub(super) fn any_other_at_least(&self, n: DVec3, level: f64, own: [usize; 3]) -> bool {
        let twin = |k: usize, o: usize| (self.c(k) - self.c(o)).length() + (self.r[k] - self.r[o]).abs() <= 1e3 * self.tol;
        let at_least = |k: usize| self.h(k, n) >= level && !own.iter().any(|&o| o == k || twin(k, o));
        self.blocks.iter().any(|b| b.c.dot(n) + b.top >= level && (b.start..b.end).any(at_least))
    }

    /// The (up to two) directions where sorted balls a < b < c tie, as [minus, plus] along
    /// m = (c_b − c_a) × (c_c − c_a): the two solutions lie on either side of the centres' plane.
    pub(super) fn triple_normals(&self, [a, b, c]: [usize; 3]) -> Option<[DVec3; 2]> {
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
