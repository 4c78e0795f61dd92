//! Tests of the grid: cells, box visits, row searches.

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
fn floor_clamped_is_floor_then_clamp() {
    let limit = (1i64 << 40) as f64;
    for v in [0.0, -0.0, 0.5, -0.5, -1.0, 1.0, 2.999, -2.999, -3.0, 1e-300, -1e-300, limit, -limit, limit + 1.0, -limit - 1.0, 1e300, -1e300, f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 4503599627370495.5] {
        assert_eq!(floor_clamped(v), v.floor().clamp(-limit, limit) as i64, "{v}");
    }
    let mut rng = crate::splitmix::SplitMix(9);
    for _ in 0..100_000 {
        let v = (rng.unit() - 0.5) * 10f64.powf(14.0 * rng.unit() - 2.0);
        assert_eq!(floor_clamped(v), v.floor().clamp(-limit, limit) as i64, "{v}");
    }
}

/// The spans of cells that `cells_within` finds are those of the corners' cells
/// (`cell_of`) clamped to the grid, and `clamped_cell` is a point's cell clamped to the
/// grid's cells: at the grid's boundaries, outside it, for NaN and infinite corners.
#[test]
fn cells_within_clamps_the_corners_cells() {
    let mut rng = crate::splitmix::SplitMix(11);
    let pts: Vec<(u32, DVec3)> = (0..500).map(|i| (i, DVec3::new(rng.unit() * 30.0, rng.unit() * 20.0, rng.unit() * 7.0))).collect();
    let grid = Grid::new(&pts, 0.0);
    let (min, cell) = (grid.min, grid.cell);
    let expected = |a: DVec3, b: DVec3| {
        let (ca, cb, d) = (grid.cell_of(a), grid.cell_of(b), grid.dims);
        let lo: [i64; 3] = std::array::from_fn(|k| ca[k].max(0).min(d[k]));
        let hi: [i64; 3] = std::array::from_fn(|k| (cb[k] + 1).max(0).min(d[k]));
        let cells = Cells { lo, hi };
        (!cells.is_empty()).then_some(cells)
    };
    let special = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 0.0, -1.0, -0.5, -1e-300, 1e300, -1e300];
    let mut coordinate = |k: usize| -> f64 {
        let d = grid.dims[k];
        match (rng.unit() * 6.0) as u32 {
            0 => special[(rng.unit() * special.len() as f64) as usize % special.len()],
            // On a cell boundary, the grid's far boundary included, and a hair either side.
            1 | 2 => {
                let c = ((rng.unit() * (d + 3) as f64) as i64 - 1) as f64;
                let v = min[k] + c * cell;
                [v, v + v.abs() * f64::EPSILON, v - v.abs() * f64::EPSILON][(rng.unit() * 3.0) as usize % 3]
            }
            _ => min[k] + (rng.unit() * 1.4 - 0.2) * d as f64 * cell,
        }
    };
    for _ in 0..200_000 {
        let a = DVec3::new(coordinate(0), coordinate(1), coordinate(2));
        let b = DVec3::new(coordinate(0), coordinate(1), coordinate(2));
        assert_eq!(grid.cells_within(Some((a, b))), expected(a, b), "{a} {b}");
        let q = (a - grid.min) / grid.cell;
        let clamped = [0, 1, 2].map(|k| clamped_cell(q[k], grid.dims[k]));
        assert_eq!(clamped, [0, 1, 2].map(|k| grid.cell_of(a)[k].clamp(0, grid.dims[k] - 1)), "{a}");
    }
}

/// A visitor that leaves no slack beyond its limit.
struct Tight(Collect);
impl Visitor for Tight {
    fn limit(&self) -> f64 {
        self.0.limit
    }
    fn visit(&mut self, item: u32) {
        self.0.seen.push(item);
    }
    fn slack(&self) -> f64 {
        0.0
    }
}

/// `n` random points in a cube of side `side`, and one more at ten times that on the diagonal:
/// crowded into a corner of their bounding box, they make a grid whose rows are sorted by x.
fn crowded_points(seed: u64, n: u32, side: f64) -> Vec<(u32, DVec3)> {
    let mut rng = crate::splitmix::SplitMix(seed);
    let mut pts: Vec<(u32, DVec3)> = (0..n).map(|i| (i, DVec3::new(rng.unit(), rng.unit(), rng.unit()) * side)).collect();
    pts.push((n, DVec3::splat(10.0 * side)));
    pts
}

/// In a crowded grid the row search leaves out items beyond the limit along x, and still
/// visits every item within it, once.
#[test]
fn trimmed_row_search_visits_every_point_within_the_limit() {
    let pts = crowded_points(31, 3000, 8.0);
    let grid = Grid::new(&pts, 0.0);
    assert!(grid.rows_sorted_by_x());
    let mut left_out = 0;
    for q in [DVec3::splat(4.0), DVec3::new(0.5, 7.0, 3.0), DVec3::new(-2.0, 4.0, 4.0)] {
        for limit in [0.0, 0.7, 2.5, 6.0] {
            let mut tight = Tight(Collect { limit, seen: Vec::new() });
            grid.search_rows(q, &mut tight);
            let mut seen = tight.0.seen;
            let count = seen.len();
            seen.sort_unstable();
            seen.dedup();
            assert_eq!(seen.len(), count, "a point was visited twice");
            let within: Vec<u32> = pts.iter().filter(|(_, p)| (*p - q).length() <= limit).map(|&(i, _)| i).collect();
            assert!(within.iter().all(|i| seen.binary_search(i).is_ok()), "at {q} within {limit}");
            let mut all = Collect { limit, seen: Vec::new() };
            grid.search_rows(q, &mut all);
            left_out += all.seen.len() - seen.len();
        }
    }
    assert!(left_out > 0, "nothing was left out");
}

/// Gathers what `visit_small_box` hands over, checking that each run comes by x.
struct Runs<'a> {
    points: &'a [(u32, DVec3)],
    near: DVec3,
    heads_up: bool,
    seen: Vec<u32>,
}
impl BoxVisitor for Runs<'_> {
    fn may_hold(&mut self, _: DVec3, _: DVec3) -> bool {
        true
    }
    fn near(&self) -> DVec3 {
        self.near
    }
    fn heads_up_x(&self) -> bool {
        self.heads_up
    }
    fn visit(&mut self, item: u32) {
        self.seen.push(item);
    }
    fn visit_all(&mut self, items: &[u32]) {
        assert!(items.windows(2).all(|w| self.points[w[0] as usize].1.x <= self.points[w[1] as usize].1.x));
        self.seen.extend_from_slice(items);
    }
    fn visit_all_reversed(&mut self, items: &[u32]) {
        assert!(items.windows(2).all(|w| self.points[w[0] as usize].1.x <= self.points[w[1] as usize].1.x));
        self.seen.extend(items.iter().rev());
    }
}

/// Points crowded into a corner of their bounding box make a grid whose rows are sorted by
/// x, and a small box's search hands over every point of its cells once, in runs by x.
#[test]
fn crowded_grid_visits_its_rows_by_x() {
    let pts = crowded_points(21, 4000, 6.0);
    let grid = Grid::new(&pts, 0.0);
    assert!(grid.rows_sorted_by_x());
    assert!(!Grid::new(&pts[..4000], 0.0).rows_sorted_by_x(), "evenly spread points are not crowded");
    for (near, heads_up) in [(DVec3::splat(3.0), true), (DVec3::new(1.0, 4.0, 2.5), false), (DVec3::splat(-1.0), true)] {
        let within = (near - DVec3::splat(1.5), near + DVec3::splat(1.5));
        let mut runs = Runs { points: &pts, near, heads_up, seen: Vec::new() };
        let cells = grid.visit_small_box(within, &mut runs).expect("a small box").expect("cells");
        let mut expected: Vec<u32> = Vec::new();
        for z in cells.lo[2]..cells.hi[2] {
            for y in cells.lo[1]..cells.hi[1] {
                for x in cells.lo[0]..cells.hi[0] {
                    expected.extend_from_slice(grid.cell_items([x, y, z]));
                }
            }
        }
        runs.seen.sort_unstable();
        expected.sort_unstable();
        assert_eq!(runs.seen, expected, "near {near}");
    }
}

/// The parts of a box outside another are disjoint and, with the cells inside it, hold
/// every cell of the box once.
#[test]
fn cells_minus_a_box_tile_the_rest() {
    let outer = Cells { lo: [0, 0, 0], hi: [6, 5, 7] };
    for skip in [
        Cells { lo: [2, 1, 3], hi: [4, 4, 5] },
        Cells { lo: [-3, 2, 0], hi: [2, 9, 7] },
        Cells { lo: [0, 0, 0], hi: [6, 5, 7] },
        Cells { lo: [7, 0, 0], hi: [9, 5, 7] },
    ] {
        let parts: Vec<Cells> = outer.minus(Some(skip)).collect();
        for x in 0..6 {
            for y in 0..5 {
                for z in 0..7 {
                    let holds = |c: &Cells| (0..3).all(|k| c.lo[k] <= [x, y, z][k] && [x, y, z][k] < c.hi[k]);
                    let times = parts.iter().filter(|c| holds(c)).count() + usize::from(holds(&skip));
                    assert_eq!(times, 1, "cell {x} {y} {z} with skip {skip:?}");
                }
            }
        }
    }
    assert_eq!(outer.minus(None).collect::<Vec<_>>(), vec![outer]);
}

/// The row search visits what the ring search does (every cell within the limit), once.
#[test]
fn row_search_visits_the_cells_of_the_ring_search() {
    let mut rng = crate::splitmix::SplitMix(3);
    let pts: Vec<(u32, DVec3)> =
        (0..3000).map(|i| (i, DVec3::new(rng.unit(), rng.unit(), 0.3 * rng.unit()) * 80.0)).collect();
    let grid = Grid::new(&pts, 0.0);
    for q in [DVec3::new(40.0, 40.0, 12.0), DVec3::new(-30.0, 10.0, 120.0), DVec3::new(79.0, 0.5, 3.0)] {
        for limit in [0.0, 0.5, 4.0, 35.0, 500.0] {
            let (mut rings, mut rows) = (Collect { limit, seen: Vec::new() }, Collect { limit, seen: Vec::new() });
            grid.search(q, &mut rings);
            grid.search_rows(q, &mut rows);
            rings.seen.sort();
            let count = rows.seen.len();
            rows.seen.sort();
            rows.seen.dedup();
            assert_eq!(rows.seen.len(), count, "a point was visited twice");
            assert_eq!(rows.seen, rings.seen, "at {q} within {limit}");
        }
    }
}

/// The rings visit, in order, the cells k steps away in the max norm (x, then y, then z
/// ascending), on grids that are one cell thick in one or two axes too, and a search with
/// too small a budget says it stopped.
#[test]
fn rings_visit_the_cells_at_each_distance_in_order() {
    let mut rng = crate::splitmix::SplitMix(5);
    let shapes = [DVec3::new(50.0, 0.0, 0.0), DVec3::new(30.0, 20.0, 0.0), DVec3::new(0.0, 9.0, 0.0), DVec3::new(12.0, 9.0, 7.0)];
    for shape in shapes {
        let pts: Vec<(u32, DVec3)> = (0..300).map(|i| (i, DVec3::new(rng.unit(), rng.unit(), rng.unit()) * shape)).collect();
        let grid = Grid::new(&pts, 0.0);
        for q in [pts[7].1, shape * 0.5, shape + DVec3::splat(3.0), DVec3::splat(-2.0)] {
            let mut rings = Collect { limit: f64::INFINITY, seen: Vec::new() };
            assert!(grid.search_up_to(q, &mut rings, usize::MAX));
            let c = grid.cell_of(q);
            let mut expected = Vec::new();
            for k in 0..=grid.dims.iter().max().unwrap() + c.iter().map(|v| v.abs()).max().unwrap() {
                for x in 0..grid.dims[0] {
                    for y in 0..grid.dims[1] {
                        for z in 0..grid.dims[2] {
                            if (x - c[0]).abs().max((y - c[1]).abs()).max((z - c[2]).abs()) == k {
                                expected.extend_from_slice(grid.cell_items([x, y, z]));
                            }
                        }
                    }
                }
            }
            assert_eq!(rings.seen, expected, "grid {:?} from {q}", grid.dims);
            let mut cut = Collect { limit: f64::INFINITY, seen: Vec::new() };
            assert!(!grid.search_up_to(q, &mut cut, 2), "grid {:?} from {q}", grid.dims);
        }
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
