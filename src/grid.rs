//! The spatial grid (the paper's "bucket"): ball centres hashed into cubic cells, and a search
//! that visits cells outward from a point until no unvisited cell can hold a relevant ball.

use crate::cell_span::{clamped_cell, end_cell, first_cell};
use glam::DVec3;

/// A uniform grid of cubic cells over a set of points, in compressed (CSR) storage.
pub(crate) struct Grid {
    min: DVec3,
    cell: f64,
    dims: [i64; 3],
    starts: Vec<u32>,
    items: Vec<u32>,
    /// In a crowded grid, the x coordinate of each item's point, beside it, the items of each
    /// cell being sorted by it (`Grid::sort_cells_by_x`); empty otherwise.
    xs: Vec<f64>,
    /// Summed-volume table of items per cell: counts of any box of cells in O(1), so a box
    /// search skips empty space at every scale.
    prefix: Vec<u32>,
}

/// What a pruned box search asks of its caller.
pub(crate) trait BoxVisitor {
    /// Whether the axis-aligned box [lo, hi] may still hold a relevant point. Must be
    /// conservative: answering false for a box that holds one loses it.
    fn may_hold(&mut self, lo: DVec3, hi: DVec3) -> bool;
    /// Visiting order: boxes nearer this point are searched first.
    fn near(&self) -> DVec3;
    /// Whether the items beyond `near` in x are more likely to matter than those before it.
    fn heads_up_x(&self) -> bool {
        true
    }
    /// Called once for every item in a cell whose box, or a box of a few cells holding it,
    /// passed `may_hold`.
    fn visit(&mut self, item: u32);
    /// [`BoxVisitor::visit`] for each of a run of items (a cell, or a row of cells): a visitor
    /// may hoist what every item needs out of its loop. In a grid whose rows are sorted by x
    /// ([`Grid::rows_sorted_by_x`]), the items come by their points' x, ascending.
    fn visit_all(&mut self, items: &[u32]) {
        for &i in items {
            self.visit(i);
        }
    }
    /// [`BoxVisitor::visit_all`] in the opposite order (x descending, when sorted).
    fn visit_all_reversed(&mut self, items: &[u32]) {
        for &i in items.iter().rev() {
            self.visit(i);
        }
    }
}

/// What a grid search asks of its caller.
pub(crate) trait Visitor {
    /// The current search radius: only points within this distance of the query still matter.
    /// It may shrink while the search goes on, never grow.
    fn limit(&self) -> f64;
    /// Called once for every item in a cell within `limit()`.
    fn visit(&mut self, item: u32);
    /// How far beyond `limit()` from the query an item still matters: [`Grid::search_rows`]
    /// may leave out the items of a cell centred farther than that along x. (Infinite: none is
    /// left out.)
    fn slack(&self) -> f64 {
        f64::INFINITY
    }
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
        let mut grid =
            Grid { min, cell, dims, starts: vec![0; ncells + 1], items: Vec::new(), xs: Vec::new(), prefix: Vec::new() };
        let index: Vec<usize> = points.iter().map(|(_, p)| grid.flat(grid.cell_of(*p))).collect();
        for &c in &index {
            grid.starts[c + 1] += 1;
        }
        for c in 0..ncells {
            grid.starts[c + 1] += grid.starts[c];
        }
        let mut fill = grid.starts.clone();
        let mut keyed = vec![(0.0, 0); points.len()];
        for (&c, &(id, p)) in index.iter().zip(points) {
            keyed[fill[c] as usize] = (p.x, id);
            fill[c] += 1;
        }
        if grid.is_crowded() {
            grid.sort_cells_by_x(&mut keyed);
        }
        grid.items = keyed.iter().map(|&(_, id)| id).collect();
        grid.prefix = grid.summed_counts();
        grid
    }

    /// Whether a point shares its cell with more than `CROWDED` others on average: points that
    /// fill a fraction of their bounding box (a molecule's atoms; cells sized for two points
    /// per cell hold about eight where the atoms are).
    fn is_crowded(&self) -> bool {
        let counts = self.starts.windows(2).map(|w| (w[1] - w[0]) as f64);
        let (sum, squares) = counts.fold((0.0, 0.0), |(s, q), c| (s + c, q + c * c));
        squares > CROWDED * sum
    }

    /// Orders each cell's items (id with x) by x, ties in the order given, and keeps the x
    /// beside the items: a row of cells, a run of the items array, is then sorted by x, so a
    /// search can go over it outward from a point and stop where its bounds in x end
    /// ([`Grid::rows_sorted_by_x`]). Only crowded grids: in cells of two or three points the
    /// order given (along a space-filling curve) served the end-vertex search better (0.4 % fewer
    /// instructions on random balls), and there is little to skip.
    fn sort_cells_by_x(&mut self, keyed: &mut [(f64, u32)]) {
        for c in 0..self.starts.len() - 1 {
            keyed[self.starts[c] as usize..self.starts[c + 1] as usize].sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        self.xs = keyed.iter().map(|&(x, _)| x).collect();
    }

    /// Whether the items of every run of cells along x come by their points' x, ascending.
    #[inline]
    pub fn rows_sorted_by_x(&self) -> bool {
        !self.xs.is_empty()
    }

    fn summed_counts(&self) -> Vec<u32> {
        let [dx, dy, dz] = self.dims.map(|d| d as usize);
        let at = |x: usize, y: usize, z: usize| prefix_index(self.dims, x, y, z);
        let mut p = vec![0u32; (dx + 1) * (dy + 1) * (dz + 1)];
        for z in 1..=dz {
            for y in 1..=dy {
                for x in 1..=dx {
                    let f = ((z - 1) * dy + (y - 1)) * dx + (x - 1);
                    let own = self.starts[f + 1] - self.starts[f];
                    p[at(x, y, z)] = own
                        .wrapping_add(p[at(x - 1, y, z)])
                        .wrapping_add(p[at(x, y - 1, z)])
                        .wrapping_add(p[at(x, y, z - 1)])
                        .wrapping_sub(p[at(x - 1, y - 1, z)])
                        .wrapping_sub(p[at(x - 1, y, z - 1)])
                        .wrapping_sub(p[at(x, y - 1, z - 1)])
                        .wrapping_add(p[at(x - 1, y - 1, z - 1)]);
                }
            }
        }
        p
    }

    /// Items in the box of cells [lo, hi) (indices).
    fn count(&self, lo: [i64; 3], hi: [i64; 3]) -> u32 {
        let at = |x: i64, y: i64, z: i64| self.prefix[prefix_index(self.dims, x as usize, y as usize, z as usize)];
        let (a, b) = (lo, hi);
        at(b[0], b[1], b[2])
            .wrapping_sub(at(a[0], b[1], b[2]))
            .wrapping_sub(at(b[0], a[1], b[2]))
            .wrapping_sub(at(b[0], b[1], a[2]))
            .wrapping_add(at(a[0], a[1], b[2]))
            .wrapping_add(at(a[0], b[1], a[2]))
            .wrapping_add(at(b[0], a[1], a[2]))
            .wrapping_sub(at(a[0], a[1], a[2]))
    }

    fn box_bounds(&self, lo: [i64; 3], hi: [i64; 3]) -> (DVec3, DVec3) {
        let v = |c: [i64; 3]| self.min + DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64) * self.cell;
        (v(lo), v(hi))
    }

    /// The cells of the grid that hold points within the spatial box `within` (every cell when
    /// `None`); `None` when no cell does.
    fn cells_within(&self, within: Option<(DVec3, DVec3)>) -> Option<Cells> {
        let Some((a, b)) = within else { return Some(Cells { lo: [0, 0, 0], hi: self.dims }) };
        // The corners' cells (`cell_of`) clamped to the grid, found in one step.
        let (qa, qb) = ((a - self.min) / self.cell, (b - self.min) / self.cell);
        let d = self.dims;
        let lo = [first_cell(qa.x, d[0]), first_cell(qa.y, d[1]), first_cell(qa.z, d[2])];
        let hi = [end_cell(qb.x, d[0]), end_cell(qb.y, d[1]), end_cell(qb.z, d[2])];
        let cells = Cells { lo, hi };
        (!cells.is_empty()).then_some(cells)
    }

    /// The cells of the grid that hold points within the spatial box `within`; `None` when no
    /// cell does.
    pub fn cells_of(&self, within: (DVec3, DVec3)) -> Option<Cells> {
        self.cells_within(Some(within))
    }

    /// Visits every cell within the spatial box `within` (the whole grid when `None`) but those
    /// in `skip`, that the visitor's `may_hold` does not rule out, splitting boxes of cells in
    /// eight from there down, skipping empty boxes, those nearest the visitor's `near` first.
    /// `may_hold` is asked again when a box is taken from the stack, so a visitor whose region
    /// shrinks during the search prunes what it queued. Returns the cells of `within` (`None`:
    /// none), for a later search to skip.
    pub fn search_boxes<V: BoxVisitor>(&self, within: Option<(DVec3, DVec3)>, skip: Option<Cells>, visitor: &mut V) -> Option<Cells> {
        let cells = self.cells_within(within)?;
        let mut stack = SPARE_STACK.take();
        stack.clear();
        let mut roots = [(0.0f64, [0i64; 3], [0i64; 3]); 6];
        let mut count = 0;
        for part in cells.minus(skip) {
            if self.count(part.lo, part.hi) > 0 {
                let (a, b) = self.box_bounds(part.lo, part.hi);
                roots[count] = (box_distance_squared(a, b, visitor.near()), part.lo, part.hi);
                count += 1;
            }
        }
        push_best_last(&mut roots[..count], &mut stack);
        while let Some((lo, hi)) = stack.pop() {
            let (blo, bhi) = self.box_bounds(lo, hi);
            if !visitor.may_hold(blo, bhi) {
                continue;
            }
            if (0..3).all(|k| hi[k] - lo[k] == 1) {
                visitor.visit_all(self.items_of_cell_in_grid(lo));
            } else if (0..3).all(|k| hi[k] - lo[k] <= 2) {
                self.visit_cells(lo, hi, visitor);
            } else {
                self.push_children(lo, hi, visitor.near(), &mut stack);
            }
        }
        SPARE_STACK.set(stack);
        Some(cells)
    }

    /// Visits every item in the cells of the spatial box `within`, with no box tests, when that
    /// is at most `ROW_SPAN` cells along y and z (`None` otherwise, having visited nothing): row
    /// by row along x, which are runs of the items array, rows nearer the visitor's `near`
    /// first, each from its end nearer it. For a small box whose cells nearly all pass `may_hold`, testing them costs more
    /// than it saves. Returns the cells, for a later search to skip.
    pub fn visit_small_box<V: BoxVisitor>(&self, within: (DVec3, DVec3), visitor: &mut V) -> Option<Option<Cells>> {
        let Some(cells) = self.cells_within(Some(within)) else { return Some(None) };
        let (ny, nz) = ((cells.hi[1] - cells.lo[1]) as usize, (cells.hi[2] - cells.lo[2]) as usize);
        if ny > ROW_SPAN || nz > ROW_SPAN || (cells.hi[0] - cells.lo[0]) as usize > ROW_SPAN {
            return None;
        }
        let near = visitor.near();
        let gap2 = |k: usize, c: i64| {
            let lo = self.min[k] + c as f64 * self.cell;
            (lo - near[k]).max(near[k] - (lo + self.cell)).max(0.0).powi(2)
        };
        let (mut gy, mut gz) = ([0.0f64; ROW_SPAN], [0.0f64; ROW_SPAN]);
        (cells.lo[1]..cells.hi[1]).enumerate().for_each(|(j, y)| gy[j] = gap2(1, y));
        (cells.lo[2]..cells.hi[2]).enumerate().for_each(|(l, z)| gz[l] = gap2(2, z));
        // Each row's squared distance from `near` and its run of the items array, from the flat
        // index of its first cell, which steps by a row along y and by a slab along z.
        let (row, slab) = (self.dims[0] as usize, (self.dims[1] * self.dims[0]) as usize);
        let (first, width) = (self.flat_in_grid(cells.lo), (cells.hi[0] - cells.lo[0]) as usize);
        let mut rows = [(0.0f64, 0u32, 0u32); ROW_SPAN * ROW_SPAN];
        for j in 0..ny {
            for l in 0..nz {
                let f = first + j * row + l * slab;
                rows[j * nz + l] = (gy[j] + gz[l], self.starts[f], self.starts[f + width]);
            }
        }
        let rows = &mut rows[..ny * nz];
        // Insertion sort: a handful of rows, and a stable order for equal distances.
        for i in 1..rows.len() {
            let mut j = i;
            while j > 0 && rows[j - 1].0 > rows[j].0 {
                rows.swap(j - 1, j);
                j -= 1;
            }
        }
        // A long row outward from `near` along x: the items from there up, then those below it
        // down. A short one from its end nearer `near`.
        let reversed = near[0] > self.min[0] + (cells.lo[0] + cells.hi[0]) as f64 / 2.0 * self.cell;
        for &(_, start, end) in rows.iter() {
            let (start, end) = (start as usize, end as usize);
            if end - start > SPLIT_ROWS_OVER && self.rows_sorted_by_x() {
                self.visit_row_outward(start..end, near[0], visitor);
            } else if reversed {
                visitor.visit_all_reversed(&self.items[start..end]);
            } else {
                visitor.visit_all(&self.items[start..end]);
            }
        }
        Some(Some(cells))
    }

    /// Visits the items of a row sorted by x outward from `x`: first those on the side the
    /// visitor heads to, then the others.
    #[inline(always)]
    fn visit_row_outward<V: BoxVisitor>(&self, row: std::ops::Range<usize>, x: f64, visitor: &mut V) {
        let split = row.start + self.xs[row.clone()].partition_point(|&v| v < x);
        let (below, above) = (&self.items[row.start..split], &self.items[split..row.end]);
        if visitor.heads_up_x() {
            visitor.visit_all(above);
            visitor.visit_all_reversed(below);
        } else {
            visitor.visit_all_reversed(below);
            visitor.visit_all(above);
        }
    }

    /// Visits every item in `cells` (those of a spatial box, [`Grid::cells_of`]; `None`: none)
    /// outside `skip`, with no box tests, row by row, when they are at most `REST_SPAN` cells
    /// along every axis; false (having visited nothing) otherwise.
    pub fn visit_small_rest<V: BoxVisitor>(&self, cells: Option<Cells>, skip: Option<Cells>, visitor: &mut V) -> bool {
        let Some(cells) = cells else { return true };
        if (0..3).any(|k| (cells.hi[k] - cells.lo[k]) as usize > REST_SPAN) {
            return false;
        }
        let row_start = |x: i64, y: i64, z: i64| self.starts[((z * self.dims[1] + y) * self.dims[0] + x) as usize] as usize;
        for part in cells.minus(skip) {
            for z in part.lo[2]..part.hi[2] {
                for y in part.lo[1]..part.hi[1] {
                    visitor.visit_all(&self.items[row_start(part.lo[0], y, z)..row_start(part.hi[0], y, z)]);
                }
            }
        }
        true
    }

    /// Visits the cells of a box at most two cells along every axis (which passed `may_hold`),
    /// nearest first: what pushing them as children would do, without the stack, the summed
    /// counts and the cells' own box tests. A cell holds about two items, and a visitor's own
    /// test of an item costs about what a box test does (the end-vertex search's are one
    /// quadratic each), while the cells of a box that passed mostly pass too.
    fn visit_cells<V: BoxVisitor>(&self, lo: [i64; 3], hi: [i64; 3], visitor: &mut V) {
        let near = visitor.near();
        let mut near_side = 0usize;
        for k in 0..3 {
            if hi[k] - lo[k] == 2 && near[k] >= self.min[k] + (lo[k] + 1) as f64 * self.cell {
                near_side |= 1 << k;
            }
        }
        for away in NEAREST_FIRST {
            let octant = away ^ near_side;
            let cell = [lo[0] + (octant & 1) as i64, lo[1] + (octant >> 1 & 1) as i64, lo[2] + (octant >> 2 & 1) as i64];
            if (0..3).any(|k| cell[k] >= hi[k]) {
                continue;
            }
            let items = self.items_of_cell_in_grid(cell);
            if items.is_empty() {
                continue;
            }
            visitor.visit_all(items);
        }
    }

    /// Pushes the non-empty halves of a box (split along every axis longer than one cell),
    /// nearest `near` last so that it is taken first: the half on near's side of every split,
    /// then those across one split, two, three.
    fn push_children(&self, lo: [i64; 3], hi: [i64; 3], near: DVec3, stack: &mut Vec<CellBox>) {
        let mut cuts = [[0i64; 3]; 3];
        let mut split = [false; 3];
        let mut near_side = 0usize;
        for k in 0..3 {
            let mid = lo[k] + (hi[k] - lo[k]) / 2;
            split[k] = hi[k] - lo[k] > 1;
            cuts[k] = if split[k] { [lo[k], mid, hi[k]] } else { [lo[k], hi[k], hi[k]] };
            if split[k] && near[k] >= self.min[k] + mid as f64 * self.cell {
                near_side |= 1 << k;
            }
        }
        let counts = self.octant_counts(cuts);
        for away in NEAREST_FIRST.into_iter().rev() {
            let octant = away ^ near_side;
            if (0..3).any(|k| !split[k] && octant >> k & 1 == 1) || counts[octant] == 0 {
                continue;
            }
            let side = |k: usize| octant >> k & 1;
            let clo = [cuts[0][side(0)], cuts[1][side(1)], cuts[2][side(2)]];
            let chi = [cuts[0][side(0) + 1], cuts[1][side(1) + 1], cuts[2][side(2) + 1]];
            stack.push((clo, chi));
        }
    }

    /// Items in each octant of the box cut at `cuts` (per axis: low, cut, high), indexed by
    /// bit k set for the upper half along axis k: from the 27 corners' summed counts rather
    /// than eight corners for each octant.
    fn octant_counts(&self, cuts: [[i64; 3]; 3]) -> [u32; 8] {
        // The table's index is affine in the corner: its three axes' parts, added.
        let [dx, dy, _] = self.dims.map(|d| d as usize);
        let xs = cuts[0].map(|x| x as usize);
        let ys = cuts[1].map(|y| y as usize * (dx + 1));
        let zs = cuts[2].map(|z| z as usize * ((dy + 1) * (dx + 1)));
        let mut corner = [[[0u32; 3]; 3]; 3];
        for (i, &x) in xs.iter().enumerate() {
            for (j, &y) in ys.iter().enumerate() {
                for (l, &z) in zs.iter().enumerate() {
                    corner[i][j][l] = self.prefix[z + y + x];
                }
            }
        }
        std::array::from_fn(|octant| {
            let [i, j, l] = [0, 1, 2].map(|k| octant >> k & 1);
            let at = |a: usize, b: usize, c: usize| corner[i + a][j + b][l + c];
            at(1, 1, 1)
                .wrapping_sub(at(0, 1, 1))
                .wrapping_sub(at(1, 0, 1))
                .wrapping_sub(at(1, 1, 0))
                .wrapping_add(at(0, 0, 1))
                .wrapping_add(at(0, 1, 0))
                .wrapping_add(at(1, 0, 0))
                .wrapping_sub(at(0, 0, 0))
        })
    }

    /// The cell containing `p`, unclamped (points outside the grid get indices outside it).
    // Written out per axis: `[0, 1, 2].map` left a call per use, and these run for every box
    // and cell the searches look at.
    #[inline]
    fn cell_of(&self, p: DVec3) -> [i64; 3] {
        let q = (p - self.min) / self.cell;
        // Points on the far boundary belong to the last cell.
        let axis = |v: f64, dim: i64| {
            let c = floor_clamped(v);
            if c == dim && v <= dim as f64 { c - 1 } else { c }
        };
        [axis(q.x, self.dims[0]), axis(q.y, self.dims[1]), axis(q.z, self.dims[2])]
    }

    #[inline]
    fn flat(&self, c: [i64; 3]) -> usize {
        let d = self.dims;
        let (x, y, z) = (c[0].clamp(0, d[0] - 1), c[1].clamp(0, d[1] - 1), c[2].clamp(0, d[2] - 1));
        ((z * d[1] + y) * d[0] + x) as usize
    }

    #[inline]
    fn cell_items(&self, c: [i64; 3]) -> &[u32] {
        let f = self.flat(c);
        &self.items[self.starts[f] as usize..self.starts[f + 1] as usize]
    }

    /// The index of a cell known to be in the grid.
    #[inline(always)]
    fn flat_in_grid(&self, c: [i64; 3]) -> usize {
        ((c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]) as usize
    }

    /// [`Grid::cell_items`] of a cell known to be in the grid (the box searches' cells, from
    /// `cells_within`, are), without the clamps.
    #[inline(always)]
    fn items_of_cell_in_grid(&self, c: [i64; 3]) -> &[u32] {
        let d = self.dims;
        debug_assert!((0..3).all(|k| (0..d[k]).contains(&c[k])));
        let f = ((c[2] * d[1] + c[1]) * d[0] + c[0]) as usize;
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
        self.search_up_to(p, visitor, usize::MAX);
    }

    /// [`Grid::search`], given up after the ring in which it has gone over `max_cells` cells
    /// (empty ones included). True if it went to its end. A visitor whose limit stays large (a
    /// ray that meets nothing) would go over every cell of the grid, several per item; the
    /// caller can then scan its items instead.
    pub fn search_up_to(&self, p: DVec3, visitor: &mut dyn Visitor, max_cells: usize) -> bool {
        let c = self.cell_of(p);
        let gap = |k: usize| (-c[k]).max(c[k] - (self.dims[k] - 1)).max(0);
        let first = gap(0).max(gap(1)).max(gap(2));
        let reach = |k: usize| (c[k]).max(self.dims[k] - 1 - c[k]).max(0);
        let last = reach(0).max(reach(1)).max(reach(2));
        let mut cells = 0;
        for k in first..=last {
            if (k - 1).max(0) as f64 * self.cell > visitor.limit() {
                return true;
            }
            if cells >= max_cells {
                return false;
            }
            cells += self.visit_ring(p, c, k, visitor);
        }
        true
    }

    /// Visits the items of every cell that comes within `visitor.limit()` of `p`, as `search`
    /// does, but in no particular order: row by row along x, each row's cells within the limit
    /// being one run of the items array. For a visitor that needs every item within a fixed
    /// limit rather than the nearest first; it stops once the limit falls below zero.
    // Inlined into its few callers, each with its own visitor: the per-item call was a
    // measurable part of the emptiness checks.
    #[inline]
    pub fn search_rows<V: Visitor>(&self, p: DVec3, visitor: &mut V) {
        let limit = visitor.limit();
        if !(limit >= 0.0) {
            return;
        }
        // Squared distances rounded otherwise than `search`'s may drop a cell at the limit:
        // a slightly larger one keeps every cell it visits.
        let reach = limit * (1.0 + 1e-12);
        // The corners' cells (`cell_of`) clamped to the grid, found in one step.
        let (qa, qb) = ((p - DVec3::splat(reach) - self.min) / self.cell, (p + DVec3::splat(reach) - self.min) / self.cell);
        let d = self.dims;
        let (lo, hi) = (
            [clamped_cell(qa.x, d[0]), clamped_cell(qa.y, d[1]), clamped_cell(qa.z, d[2])],
            [clamped_cell(qb.x, d[0]), clamped_cell(qb.y, d[1]), clamped_cell(qb.z, d[2])],
        );
        let gap2 = |k: usize, c: i64| {
            let a = self.min[k] + c as f64 * self.cell;
            let d = (a - p[k]).max(p[k] - (a + self.cell)).max(0.0);
            d * d
        };
        let (x0, x1) = (lo[0], hi[0]);
        let (y0, y1) = (lo[1], hi[1]);
        // The gaps along x and y, which every row asks again, worked out once (the same
        // values: the same computation).
        let (gx, gy) = (Gaps::new(x0, x1, |x| gap2(0, x)), Gaps::new(y0, y1, |y| gap2(1, y)));
        let row_start = |x: i64, y: i64, z: i64| self.starts[((z * self.dims[1] + y) * self.dims[0] + x) as usize] as usize;
        // In a grid whose rows are sorted by x, the items of a row centred farther than the
        // limit and the visitor's slack from p along x, with a margin for rounding, are left
        // out: they are farther than that from p.
        let trim = self.rows_sorted_by_x();
        let half = (reach + visitor.slack()) * (1.0 + 1e-9) + 1e-9 * p.x.abs();
        let x_within = (p.x - half, p.x + half);
        for z in lo[2]..=hi[2] {
            let dz2 = gap2(2, z);
            for y in y0..=y1 {
                let room = reach * reach - dz2 - gy.at(y, |y| gap2(1, y));
                if room < 0.0 {
                    continue;
                }
                // The cells of the row within the limit are a run: the gap along x falls, then rises.
                let (mut a, mut b) = (x0, x1);
                while a <= b && gx.at(a, |x| gap2(0, x)) > room {
                    a += 1;
                }
                while b > a && gx.at(b, |x| gap2(0, x)) > room {
                    b -= 1;
                }
                if a > b {
                    continue;
                }
                let (mut start, mut end) = (row_start(a, y, z), row_start(b + 1, y, z));
                if trim {
                    (start, end) = self.trimmed_to(start..end, x_within);
                }
                for &i in &self.items[start..end] {
                    visitor.visit(i);
                }
                if !(visitor.limit() >= 0.0) {
                    return;
                }
            }
        }
    }

    /// The items of `run` (sorted by x) whose points' x is within `[lo, hi]`, given as a run
    /// with the ends outside left off. (An infinite bound, or NaN, leaves off nothing.) Out of
    /// line: only crowded grids trim their rows.
    #[inline(never)]
    fn trimmed_to(&self, run: std::ops::Range<usize>, (lo, hi): (f64, f64)) -> (usize, usize) {
        let (mut start, mut end) = (run.start, run.end);
        while start < end && self.xs[start] < lo {
            start += 1;
        }
        while end > start && self.xs[end - 1] > hi {
            end -= 1;
        }
        (start, end)
    }

    /// Visits the cells k steps from cell `c` in the max norm, x, then y, then z ascending.
    /// Clipped to the grid, a ring may lie on its faces alone: on a grid one cell thick in y and
    /// z (collinear centres) only the two cells at x = c ± k remain. The loops skip the columns
    /// and rows that hold no ring cell, so that a ring costs the cells it has, not (2k + 1)²
    /// steps (a search that finds nothing goes over every ring). Returns how many cells it has.
    fn visit_ring(&self, p: DVec3, c: [i64; 3], k: i64, visitor: &mut dyn Visitor) -> usize {
        let on_ring = |a: usize, v: i64| (v - c[a]).abs() == k;
        // Whether axis a's range holds a value k away from c, where the ring's faces are.
        let reaches = |a: usize| c[a] - k >= 0 || c[a] + k <= self.dims[a] - 1;
        let mut cells = 0;
        for x in self.ring_axis(0, c, k, reaches(1) || reaches(2)) {
            let x_edge = on_ring(0, x);
            for y in self.ring_axis(1, c, k, x_edge || reaches(2)) {
                let face = x_edge || on_ring(1, y);
                for z in self.ring_axis(2, c, k, face) {
                    self.visit_cell(p, [x, y, z], visitor);
                    cells += 1;
                }
            }
        }
        cells
    }

    /// The values of axis `a` within the grid and k steps of c[a] at most, ascending: all of
    /// them (`every`), or only those exactly k away (c[a] ± k, once when k = 0).
    fn ring_axis(&self, a: usize, c: [i64; 3], k: i64, every: bool) -> impl Iterator<Item = i64> {
        let last = self.dims[a] - 1;
        let (lo, hi, step) = if every { ((c[a] - k).max(0), (c[a] + k).min(last), 1) } else { (c[a] - k, c[a] + k, (2 * k).max(1)) };
        (lo..=hi).step_by(step as usize).filter(move |&v| (0..=last).contains(&v))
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

/// The squared gaps from a point to the slabs of cells first..=last along one axis, for the first
/// `GAPS` of them; the rest are computed when asked.
struct Gaps {
    first: i64,
    known: usize,
    gaps: [f64; GAPS],
}

const GAPS: usize = 16;

impl Gaps {
    #[inline(always)]
    fn new(first: i64, last: i64, gap: impl Fn(i64) -> f64) -> Gaps {
        let known = ((last - first + 1).max(0) as usize).min(GAPS);
        let mut gaps = [0.0; GAPS];
        for (k, g) in gaps.iter_mut().enumerate().take(known) {
            *g = gap(first + k as i64);
        }
        Gaps { first, known, gaps }
    }

    /// The gap of slab `c` (first <= c), from the table or from `gap`.
    #[inline(always)]
    fn at(&self, c: i64, gap: impl Fn(i64) -> f64) -> f64 {
        let k = (c - self.first) as usize;
        if k < self.known { self.gaps[k] } else { gap(c) }
    }
}

/// `v.floor().clamp(-2⁴⁰, 2⁴⁰) as i64` (NaN gives 0), without a call to `floor`, which the
/// baseline x86-64 target has no instruction for.
#[inline]
fn floor_clamped(v: f64) -> i64 {
    const LIMIT: f64 = (1i64 << 40) as f64;
    if v >= -LIMIT && v <= LIMIT {
        // Truncation rounds toward zero: one too high for a negative non-integer.
        // SAFETY: v is within ±2⁴⁰ (not NaN), which i64 holds: the plain conversion with
        // neither the saturation nor the NaN test `as` adds.
        let t: i64 = unsafe { v.to_int_unchecked() };
        t - i64::from((t as f64) > v)
    } else if v > LIMIT {
        1 << 40
    } else if v < -LIMIT {
        -(1 << 40)
    } else {
        0
    }
}

/// Where the summed count of the cells below corner (x, y, z) is kept: the table has one more
/// entry than the grid has cells along every axis.
fn prefix_index(dims: [i64; 3], x: usize, y: usize, z: usize) -> usize {
    let [dx, dy, _] = dims.map(|d| d as usize);
    (z * (dy + 1) + y) * (dx + 1) + x
}

type CellBox = ([i64; 3], [i64; 3]);

/// Rows of more items than this are gone over outward from the visitor's `near` along x, in a
/// grid whose rows are sorted by x (1aon: 1.9 % fewer instructions than from the nearer end).
const SPLIT_ROWS_OVER: usize = 8;

/// A grid is crowded when its points share a cell with more than this many others on average
/// (weighted by points): 7.6 on the protein 1aon, 2.9 on random balls.
const CROWDED: f64 = 4.0;

/// The most cells along y and z of a box that [`Grid::visit_small_box`] goes over.
const ROW_SPAN: usize = 7;

/// The most cells along every axis of the rest that [`Grid::visit_small_rest`] goes over: the
/// second phase's bounds are the triangle bounds of the arc, and most of their cells pass.
const REST_SPAN: usize = 10;

thread_local! {
    /// The box search's stack, kept between searches: the end-vertex search runs two for every
    /// edge, and reusing it spares an allocation each time. (A search that finds it taken, by
    /// a search running inside a visitor, makes its own.)
    static SPARE_STACK: std::cell::Cell<Vec<CellBox>> = const { std::cell::Cell::new(Vec::new()) };
}

/// Octants (bit k: the upper half along axis k) by how many splits separate them from the
/// octant 0, fewest first.
const NEAREST_FIRST: [usize; 8] = [0, 1, 2, 4, 3, 5, 6, 7];

fn box_distance_squared(lo: DVec3, hi: DVec3, p: DVec3) -> f64 {
    (lo - p).max(p - hi).max(DVec3::ZERO).length_squared()
}

/// Pushes boxes (priority, lo, hi) so that the best (smallest) priority is taken first.
fn push_best_last(boxes: &mut [(f64, [i64; 3], [i64; 3])], stack: &mut Vec<CellBox>) {
    boxes.sort_unstable_by(|a, b| b.0.partial_cmp(&a.0).unwrap_or(std::cmp::Ordering::Equal));
    stack.extend(boxes.iter().map(|&(_, a, b)| (a, b)));
}

/// A box of grid cells, [lo, hi) in cell indices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cells {
    lo: [i64; 3],
    hi: [i64; 3],
}

impl Cells {
    fn is_empty(&self) -> bool {
        (0..3).any(|k| self.lo[k] >= self.hi[k])
    }

    /// Whether every cell of `inner` (`None`: no cell) is one of these.
    pub fn holds(&self, inner: Option<Cells>) -> bool {
        inner.map_or(true, |c| (0..3).all(|k| self.lo[k] <= c.lo[k] && c.hi[k] <= self.hi[k]))
    }

    /// Up to six disjoint boxes that together are the cells of `self` outside `skip`: slabs
    /// below and above it along x, then along y within its x range, then along z.
    fn minus(self, skip: Option<Cells>) -> impl Iterator<Item = Cells> {
        let clamp = |c: [i64; 3]| {
            let axis = |k: usize| c[k].clamp(self.lo[k], self.hi[k]);
            [axis(0), axis(1), axis(2)]
        };
        let inner = skip.map(|s| Cells { lo: clamp(s.lo), hi: clamp(s.hi) });
        let mut parts = [self; 6];
        let mut count = 0;
        match inner {
            Some(inner) if !inner.is_empty() => {
                let mut rest = self;
                for k in 0..3 {
                    let (mut below, mut above) = (rest, rest);
                    below.hi[k] = inner.lo[k];
                    above.lo[k] = inner.hi[k];
                    for part in [below, above] {
                        if !part.is_empty() {
                            parts[count] = part;
                            count += 1;
                        }
                    }
                    rest.lo[k] = inner.lo[k];
                    rest.hi[k] = inner.hi[k];
                }
            }
            _ => count = 1,
        }
        parts.into_iter().take(count)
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
#[path = "grid_tests.rs"]
mod tests;
