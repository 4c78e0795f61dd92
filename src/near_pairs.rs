//! Every pair of visible balls whose centres may be within r_a + r_b + 2 r_max of each other,
//! each pair once, from a cell list of its own.
//!
//! The missing-faces pass asked the shared grid for each ball's near balls: a ring search per
//! ball, visiting each pair twice and reading the balls' events scattered in input order. Here
//! the centres and reaches are copied in cell order, cells are twice the largest reach (4 r_max)
//! across / 2, and each cell is paired with itself and the 62 cells ahead of it in a 5×5×5
//! block. The test is conservative (a relative margin above rounding); the caller applies the
//! exact one.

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
                let own = cells.range(x as i64, y as i64, z as i64).unwrap();
                if own.is_empty() {
                    continue;
                }
                // The non-empty cells ahead, found once for all the balls of this one (in the
                // same order, so the pairs come in the same order).
                let mut ahead = [(0usize, 0usize); 62];
                let mut count = 0;
                for (dx, dy, dz) in forward_offsets() {
                    if let Some(r) = cells.range(x as i64 + dx, y as i64 + dy, z as i64 + dz) {
                        if !r.is_empty() {
                            ahead[count] = (r.start, r.end);
                            count += 1;
                        }
                    }
                }
                for i in own.clone() {
                    let (a, reach_a) = (cells.ids[i], cells.reaches[i]);
                    // The entries of one cell as slices, which the loop reads without bounds
                    // checks: this test runs some 150 times per ball.
                    let mut test = |from: usize, to: usize| {
                        for (reach_b, &b) in cells.reaches[from..to].iter().zip(&cells.ids[from..to]) {
                            if may_be_near(reach_a, *reach_b) {
                                pair(a, b);
                            }
                        }
                    };
                    test(i + 1, own.end);
                    for &(start, end) in &ahead[..count] {
                        test(start, end);
                    }
                }
            }
        }
    }
}

/// The 62 cell offsets of a 5×5×5 block that come after (0, 0, 0) in (z, y, x) order: with
/// their mirror images and the cell itself, the whole block.
fn forward_offsets() -> impl Iterator<Item = (i64, i64, i64)> {
    (-2..=2i64)
        .flat_map(|dz| (-2..=2i64).flat_map(move |dy| (-2..=2i64).map(move |dx| (dx, dy, dz))))
        .filter(|&(dx, dy, dz)| (dz, dy, dx) > (0, 0, 0))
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

    /// The entries of cell (x, y, z), or None outside the grid.
    fn range(&self, x: i64, y: i64, z: i64) -> Option<std::ops::Range<usize>> {
        let [nx, ny, nz] = self.dims.map(|d| d as i64);
        if !(0..nx).contains(&x) || !(0..ny).contains(&y) || !(0..nz).contains(&z) {
            return None;
        }
        let c = ((z * ny + y) * nx + x) as usize;
        Some(self.start[c] as usize..self.start[c + 1] as usize)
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
