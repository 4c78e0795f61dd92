//! A uniform grid over the balls' centres, for the stages whose brute force over all balls would
//! be quadratic: emptiness, containment, sampled points and faces that must exist.
//!
//! A ball `j` can be closer than `t` to a point `v` only if `|v − c_j| < t + r_j ≤ t + r_max`, so
//! a query visits only the cells meeting that sphere. [`Candidates`] hides the choice between the
//! grid and brute force from the stages.

use super::vec3::{norm, sub};
use crate::ball::Ball;

/// A uniform grid over a subset of the balls' centres.
pub(super) struct Grid {
    lo: [f64; 3],
    pub(super) h: f64,
    dims: [usize; 3],
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    pub(super) fn new(balls: &[Ball], include: &[bool]) -> Grid {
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
    pub(super) fn for_each_near(&self, p: [f64; 3], rad: f64, mut f: impl FnMut(usize)) {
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

/// The balls a stage examines around a point: through a [`Grid`] over the included balls, or
/// all balls by brute force.
pub(super) struct Candidates {
    grid: Option<Grid>,
    n: usize,
}

impl Candidates {
    /// A grid over the balls with `include` set when `use_grid`, else brute force over all.
    pub(super) fn new(balls: &[Ball], include: &[bool], use_grid: bool) -> Self {
        let grid = if use_grid {
            Some(Grid::new(balls, include))
        } else {
            None
        };
        Candidates {
            grid,
            n: balls.len(),
        }
    }

    /// The grid, if there is one.
    pub(super) fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// With a grid, [`Grid::for_each_near`]; else calls `f` for every ball.
    pub(super) fn for_each_near(&self, p: [f64; 3], rad: f64, f: impl FnMut(usize)) {
        match &self.grid {
            Some(g) => g.for_each_near(p, rad, f),
            None => (0..self.n).for_each(f),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Grid;
    use crate::ball::Ball;
    use crate::check::vec3::{norm, sub};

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
}
