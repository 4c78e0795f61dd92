//! The spatial grid (the paper's "bucket"): ball centres hashed into cubic cells, and a search
//! that visits cells outward from a point until no unvisited cell can hold a relevant ball.

use glam::DVec3;

/// A uniform grid of cubic cells over a set of points, in compressed (CSR) storage.
pub(crate) struct Grid {
    min: DVec3,
    cell: f64,
    dims: [i64; 3],
    starts: Vec<u32>,
    items: Vec<u32>,
}

/// What a grid search asks of its caller.
pub(crate) trait Visitor {
    /// The current search radius: only points within this distance of the query still matter.
    /// It may shrink while the search goes on, never grow.
    fn limit(&self) -> f64;
    /// Called once for every item in a cell within `limit()`.
    fn visit(&mut self, item: u32);
}

impl Grid {
    /// Hashes `points` (id, position) into cells of edge `cell`, or of an edge chosen for about
    /// two points per cell when `cell <= 0`.
    pub fn new(points: &[(u32, DVec3)], cell: f64) -> Grid {
        let (min, max) = points.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), (_, p)| (lo.min(*p), hi.max(*p)),
        );
        let (min, max) = if points.is_empty() { (DVec3::ZERO, DVec3::ZERO) } else { (min, max) };
        let extent = max - min;
        let cell = if cell > 0.0 { cell } else { auto_cell(extent, points.len()) };
        let dims = [0, 1, 2].map(|k| ((extent[k] / cell).floor() as i64 + 1).max(1));
        let ncells = (dims[0] * dims[1] * dims[2]) as usize;
        let mut grid = Grid { min, cell, dims, starts: vec![0; ncells + 1], items: Vec::new() };
        let index: Vec<usize> = points.iter().map(|(_, p)| grid.flat(grid.cell_of(*p))).collect();
        for &c in &index {
            grid.starts[c + 1] += 1;
        }
        for c in 0..ncells {
            grid.starts[c + 1] += grid.starts[c];
        }
        let mut fill = grid.starts.clone();
        grid.items = vec![0; points.len()];
        for (&c, (id, _)) in index.iter().zip(points) {
            grid.items[fill[c] as usize] = *id;
            fill[c] += 1;
        }
        grid
    }

    /// The cell containing `p`, unclamped (points outside the grid get indices outside it).
    fn cell_of(&self, p: DVec3) -> [i64; 3] {
        let q = (p - self.min) / self.cell;
        let clamp = |v: f64| v.floor().clamp(-(1i64 << 40) as f64, (1i64 << 40) as f64) as i64;
        let c = [clamp(q.x), clamp(q.y), clamp(q.z)];
        // Points on the far boundary belong to the last cell.
        [0, 1, 2].map(|k| if c[k] == self.dims[k] && q[k] <= self.dims[k] as f64 { c[k] - 1 } else { c[k] })
    }

    fn flat(&self, c: [i64; 3]) -> usize {
        let c = [0, 1, 2].map(|k| c[k].clamp(0, self.dims[k] - 1));
        ((c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]) as usize
    }

    fn cell_items(&self, c: [i64; 3]) -> &[u32] {
        let f = self.flat(c);
        &self.items[self.starts[f] as usize..self.starts[f + 1] as usize]
    }

    /// Distance from `p` to the box of cell `c`.
    fn box_distance(&self, p: DVec3, c: [i64; 3]) -> f64 {
        let lo = self.min + DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64) * self.cell;
        let hi = lo + DVec3::splat(self.cell);
        (lo - p).max(p - hi).max(DVec3::ZERO).length()
    }

    /// Visits the items of every cell that comes within `visitor.limit()` of `p`, nearest rings
    /// of cells first. After ring k (cells k steps from p's cell in the max norm), every
    /// unvisited cell is at least k cell edges away, so the search stops as soon as the limit is
    /// below that, or when the rings have covered the whole grid.
    pub fn search(&self, p: DVec3, visitor: &mut dyn Visitor) {
        let c = self.cell_of(p);
        let gap = |k: usize| (-c[k]).max(c[k] - (self.dims[k] - 1)).max(0);
        let first = gap(0).max(gap(1)).max(gap(2));
        let reach = |k: usize| (c[k]).max(self.dims[k] - 1 - c[k]).max(0);
        let last = reach(0).max(reach(1)).max(reach(2));
        let mut k = first;
        while k <= last {
            if (k - 1).max(0) as f64 * self.cell > visitor.limit() {
                return;
            }
            self.visit_ring(p, c, k, visitor);
            k += 1;
        }
    }

    fn visit_ring(&self, p: DVec3, c: [i64; 3], k: i64, visitor: &mut dyn Visitor) {
        let range = |a: usize| (c[a] - k).max(0)..=(c[a] + k).min(self.dims[a] - 1);
        for x in range(0) {
            let x_edge = (x - c[0]).abs() == k;
            for y in range(1) {
                let y_edge = (y - c[1]).abs() == k;
                if x_edge || y_edge {
                    for z in range(2) {
                        self.visit_cell(p, [x, y, z], visitor);
                    }
                } else {
                    for z in [c[2] - k, c[2] + k] {
                        if (0..self.dims[2]).contains(&z) && (k > 0 || z == c[2]) {
                            self.visit_cell(p, [x, y, z], visitor);
                        }
                        if k == 0 {
                            break;
                        }
                    }
                }
            }
        }
    }

    fn visit_cell(&self, p: DVec3, cell: [i64; 3], visitor: &mut dyn Visitor) {
        let items = self.cell_items(cell);
        if items.is_empty() || self.box_distance(p, cell) > visitor.limit() {
            return;
        }
        for &i in items {
            visitor.visit(i);
        }
    }
}

/// A cell edge for about two points per cell, capped so the grid has O(n) cells even when the
/// points are flat or collinear.
fn auto_cell(extent: DVec3, n: usize) -> f64 {
    let n = n.max(1) as f64;
    let longest = extent.max_element();
    if longest <= 0.0 {
        return 1.0;
    }
    let volume = extent.x.max(longest * 1e-9) * extent.y.max(longest * 1e-9) * extent.z.max(longest * 1e-9);
    let mut cell = (2.0 * volume / n).cbrt().max(longest * 1e-6);
    let cells = |h: f64| (0..3).map(|k| (extent[k] / h).floor() + 1.0).product::<f64>();
    while cells(cell) > 4.0 * n + 64.0 {
        cell *= 1.25;
    }
    cell
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Collect {
        limit: f64,
        seen: Vec<u32>,
    }
    impl Visitor for Collect {
        fn limit(&self) -> f64 {
            self.limit
        }
        fn visit(&mut self, item: u32) {
            self.seen.push(item);
        }
    }

    #[test]
    fn search_finds_every_point_within_the_limit() {
        let mut state = 12345u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 10_000) as f64 / 100.0
        };
        let pts: Vec<(u32, DVec3)> = (0..2000).map(|i| (i, DVec3::new(next(), next(), next()))).collect();
        let grid = Grid::new(&pts, 0.0);
        for q in [DVec3::new(50.0, 50.0, 50.0), DVec3::new(-30.0, 10.0, 120.0), DVec3::ZERO] {
            for limit in [0.5, 7.0, 35.0, 500.0] {
                let mut c = Collect { limit, seen: Vec::new() };
                grid.search(q, &mut c);
                let mut seen = c.seen.clone();
                seen.sort();
                seen.dedup();
                assert_eq!(seen.len(), c.seen.len(), "a point was visited twice");
                for (i, p) in &pts {
                    if (*p - q).length() <= limit {
                        assert!(seen.binary_search(i).is_ok(), "missed {i} at limit {limit}");
                    }
                }
            }
        }
    }
}
