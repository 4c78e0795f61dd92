//! Every pair of visible balls whose centres may be within r_a + r_b + 2 r_max of each other,
//! each pair once, from a cell list of its own.
//!
//! The missing-faces pass asked the shared grid for each ball's near balls: a ring search per
//! ball, visiting each pair twice and reading the balls' events scattered in input order. Here
//! the centres and reaches are copied in cell order, cells are twice the largest reach (4 r_max)
//! across / 2, and each cell is paired with itself and the 62 cells ahead of it in a 5×5×5
//! block, read as 13 runs of contiguous entries. The test is conservative (a relative margin
//! above rounding); the caller applies the exact one.

use crate::search::Scene;
use glam::{DVec3, DVec4};

/// How much the cell edge and the distance test are grown: far above rounding, far below any
/// change in the work.
const MARGIN: f64 = 1e-6;

/// Calls `pair(a, b)` for every two visible balls whose centres are within
/// (r_a + r_b + 2 r_max)(1 + MARGIN) (and perhaps a few more), in no particular index order.
/// The pairs of one ball `a` come one after another.
pub(crate) fn for_each_near_pair(scene: &Scene, mut pair: impl FnMut(u32, u32)) {
    if scene.visible.is_empty() {
        return;
    }
    let cells = Cells::new(scene);
    let [nx, ny, nz] = cells.dims;
    for z in 0..nz {
        for y in 0..ny {
            for x in 0..nx {
                let own = cells.range(x, y, z);
                if own.is_empty() {
                    continue;
                }
                // The cells ahead, found once for all the balls of this one: the rest of its
                // row of the block (x + 1, x + 2), which follows its own entries, and the 12
                // rows ahead, each five cells whose entries are contiguous (x fastest).
                let mut rows = [(0usize, 0usize); 12];
                let mut count = 0;
                for (dy, dz) in forward_rows() {
                    if let Some(r) = cells.row(x, y as i64 + dy, z as i64 + dz) {
                        rows[count] = (r.start, r.end);
                        count += 1;
                    }
                }
                let row_end = cells.row(x, y as i64, z as i64).unwrap().end;
                for i in own {
                    let (a, reach_a) = (cells.ids[i], cells.reaches[i]);
                    // The entries as slices, which the loop reads without bounds checks: this
                    // test runs some 150 times per ball.
                    let mut test = |from: usize, to: usize| {
                        for (reach_b, &b) in cells.reaches[from..to].iter().zip(&cells.ids[from..to]) {
                            if may_be_near(reach_a, *reach_b) {
                                pair(a, b);
                            }
                        }
                    };
                    test(i + 1, row_end);
                    for &(start, end) in &rows[..count] {
                        test(start, end);
                    }
                }
            }
        }
    }
}

/// The 12 rows (dy, dz) of a 5×5×5 block that come after its centre row in (z, y) order: with
/// the centre row's cells after the centre, they are the 62 cells after it in (z, y, x) order,
/// which with their mirror images and the centre cell make the whole block.
fn forward_rows() -> impl Iterator<Item = (i64, i64)> {
    (0..=2i64).flat_map(|dz| (-2..=2i64).map(move |dy| (dy, dz))).filter(|&(dy, dz)| (dz, dy) > (0, 0))
}

/// The visible balls filed by cell, their reaches copied in that order.
struct Cells {
    dims: [usize; 3],
    /// Cell c (x fastest) holds entries start[c]..start[c + 1].
    start: Vec<u32>,
    ids: Vec<u32>,
    /// Per entry, its ball's centre and reach (r + r_max)(1 + MARGIN): two balls may be near
    /// when their centres are within the sum of their reaches.
    reaches: Vec<DVec4>,
}

impl Cells {
    fn new(scene: &Scene) -> Cells {
        let centre = |&b: &u32| scene.events[b as usize].truncate();
        let init = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        let (min, max) = scene.visible.iter().map(centre).fold(init, |(lo, hi), p| (lo.min(p), hi.max(p)));
        let edge = cell_edge(scene, min, max);
        let dims = [0, 1, 2].map(|k| if scene.visible.is_empty() { 1 } else { ((max[k] - min[k]) / edge) as usize + 1 });
        let index = |p: DVec3| {
            let c = [0, 1, 2].map(|k| (((p[k] - min[k]) / edge) as usize).min(dims[k] - 1));
            (c[2] * dims[1] + c[1]) * dims[0] + c[0]
        };
        let flat = crate::flat::Flat::file(dims.iter().product(), || {
            scene.visible.iter().map(|b| (index(centre(b)) as u32, *b))
        });
        let reach = |b: u32| {
            let e = scene.events[b as usize];
            DVec4::new(e.x, e.y, e.z, (-e.w + scene.max_radius) * (1.0 + MARGIN))
        };
        let reaches = flat.items.iter().map(|&b| reach(b)).collect();
        Cells { dims, start: flat.start, ids: flat.items, reaches }
    }

    /// The entries of cell (x, y, z), inside the grid.
    fn range(&self, x: usize, y: usize, z: usize) -> std::ops::Range<usize> {
        let c = (z * self.dims[1] + y) * self.dims[0] + x;
        self.start[c] as usize..self.start[c + 1] as usize
    }

    /// The entries of the cells x - 2 ..= x + 2 of row (y, z) that are in the grid, one run
    /// since x varies fastest; None when the row is outside the grid.
    fn row(&self, x: usize, y: i64, z: i64) -> Option<std::ops::Range<usize>> {
        let [nx, ny, nz] = self.dims;
        if !(0..ny as i64).contains(&y) || !(0..nz as i64).contains(&z) {
            return None;
        }
        let first = self.range(x.saturating_sub(2), y as usize, z as usize);
        let last = self.range((x + 2).min(nx - 1), y as usize, z as usize);
        Some(first.start..last.end)
    }
}

/// Whether two balls' centres are within the sum of their reaches (`Cells::reaches`): within
/// r_a + r_b + 2 r_max, grown by MARGIN, far above the rounding of the sum.
fn may_be_near(a: DVec4, b: DVec4) -> bool {
    let reach = a.w + b.w;
    (a.truncate() - b.truncate()).length_squared() <= reach * reach
}

/// Half the largest reach (4 r_max), grown above the rounding of cell indices, so that balls
/// within reach are at most two cells apart along each axis; grown further if needed so that
/// there are O(n) cells (points flat, or all radii zero).
fn cell_edge(scene: &Scene, min: DVec3, max: DVec3) -> f64 {
    let scale = min.abs().max(max.abs()).max_element();
    let mut edge = 2.0 * scene.max_radius * (1.0 + MARGIN) + MARGIN * scale;
    let n = scene.visible.len() as f64;
    let cells = |h: f64| (0..3).map(|k| ((max[k] - min[k]) / h).floor() + 1.0).product::<f64>();
    if !(edge > 0.0) {
        edge = (max - min).max_element().max(1.0);
    }
    while cells(edge) > 8.0 * n + 64.0 {
        edge *= 1.25;
    }
    edge
}
