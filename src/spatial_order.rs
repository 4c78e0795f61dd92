//! The order in which the tracer numbers the balls: along a Morton (Z-order) curve.
//!
//! The tracer reads a ball's event, its face flag and the grid entries of its neighbours for
//! every edge it follows, and it follows edges from vertex to vertex through space. Numbered in
//! input order, balls near each other in space can be far apart in memory, so at 10⁵–10⁶ balls
//! in random order nearly every such read misses the cache. Numbered along a Z-order curve,
//! neighbours in space are neighbours in memory. (Sorting the input file this way made the build
//! of 3·10⁵ random balls 17 % faster.)
//!
//! The tracer works on the renumbered balls; its records are turned back into input numbering
//! before the output is assembled ([`SpatialOrder::restore`]), with every vertex whose balls
//! come in another order there solved again in input order, so that the output is the one the
//! input order would give.
//! Balls in one cell of the curve are ordered by centre and radius, and only identical balls by
//! input index: they keep their input order, and with it the rule that the first of a group of
//! duplicates stays visible. So the numbering depends on the positions alone, and so do the
//! tracer's tie-breaks by ball number.

use crate::assemble::Traced;
use crate::error::Error;
use crate::ball::Ball;
use crate::minkowski::event;
use crate::tangent;
use glam::DVec4;

/// Bits per axis of the Morton code: 3 × 21 = 63 bits.
const BITS: u32 = 21;

/// A renumbering of the balls: `to_input[i]` is the input index of internal ball `i`.
pub(crate) struct SpatialOrder {
    to_input: Vec<u32>,
}

impl SpatialOrder {
    /// The Z-order of the ball centres over their bounding box.
    pub fn of(balls: &[Ball]) -> SpatialOrder {
        let (lo, hi) = balls.iter().fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(lo, hi), b| {
            (std::array::from_fn(|k| lo[k].min(b.center[k])), std::array::from_fn(|k| hi[k].max(b.center[k])))
        });
        let cells = ((1u64 << BITS) - 1) as f64;
        let scale: [f64; 3] = std::array::from_fn(|k| if hi[k] > lo[k] { cells / (hi[k] - lo[k]) } else { 0.0 });
        let mut keyed: Vec<(u64, u32)> = balls
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let cell = |k: usize| (((b.center[k] - lo[k]) * scale[k]) as u64).min(cells as u64);
                (morton_code([cell(0), cell(1), cell(2)]), i as u32)
            })
            .collect();
        // Balls in one cell of the curve are ordered by their numbers, so that the order
        // depends on the input order only for identical balls.
        let numbers = |i: u32| {
            let b = &balls[i as usize];
            [b.center[0], b.center[1], b.center[2], b.radius]
        };
        keyed.sort_unstable_by(|&(ka, a), &(kb, b)| {
            let by_numbers = || numbers(a).iter().zip(numbers(b)).map(|(x, y)| x.total_cmp(&y)).find(|o| o.is_ne());
            ka.cmp(&kb).then_with(|| by_numbers().unwrap_or(std::cmp::Ordering::Equal)).then(a.cmp(&b))
        });
        SpatialOrder { to_input: keyed.into_iter().map(|(_, i)| i).collect() }
    }

    /// The balls in internal order.
    pub fn balls(&self, balls: &[Ball]) -> Vec<Ball> {
        self.to_input.iter().map(|&i| balls[i as usize]).collect()
    }

    /// Input index of internal ball `i`.
    #[inline]
    pub fn input(&self, i: u32) -> u32 {
        self.to_input[i as usize]
    }

    /// `error` with the balls it names in input numbering, ascending.
    pub fn error_in_input_order(&self, error: Error) -> Error {
        match error {
            Error::Degenerate { detail, balls } => {
                let mut balls: Vec<u32> = balls.iter().map(|&b| self.input(b)).collect();
                balls.sort_unstable();
                Error::Degenerate { detail, balls }
            }
            other => other,
        }
    }

    /// The tracer's records in input numbering: ball indices mapped back and sorted again, and
    /// each vertex whose balls are ordered differently in input numbering solved again in that
    /// order, which is what sets its sphere label and, to the last bit, its centre and radius. The slots (edges by vertex position)
    /// are dropped: they follow the internal order of a vertex's balls, and the output does not
    /// use them.
    pub fn restore(&self, traced: Traced, balls: &[Ball]) -> Traced {
        let Traced { vertices, mut spheres, slots, edges, vertexless, edgeless_faces, unproven, parted, round_trips, tie_points } = traced;
        drop(slots);
        let mut vertices = vertices;
        let mut parted_ids = parted.iter().peekable();
        for (id, (v, sphere)) in vertices.iter_mut().zip(&mut spheres).enumerate() {
            let mapped = v.balls.map(|b| self.input(b));
            v.balls = sorted(mapped);
            if parted_ids.next_if_eq(&&(id as u32)).is_some() {
                // Its sphere is exact and the same in any order; its label follows the
                // direction of its balls' line, which an odd reordering of them turns round.
                *sphere ^= u8::from(is_odd_permutation(mapped));
                continue;
            }
            // Balls in the same relative order both ways: the solver saw these very events.
            if v.balls != mapped {
                resolve_in_input_order(v, sphere, balls);
            }
        }
        let mut edges = edges;
        for e in &mut edges {
            e.gates = sorted(e.gates.map(|b| self.input(b)));
        }
        Traced {
            vertices,
            spheres,
            slots: Vec::new(),
            edges,
            vertexless: vertexless.into_iter().map(|(g, closed)| (sorted(g.map(|b| self.input(b))), closed)).collect(),
            edgeless_faces: edgeless_faces.into_iter().map(|p| sorted(p.map(|b| self.input(b)))).collect(),
            unproven,
            parted,
            round_trips,
            tie_points,
        }
    }
}

/// Solves the vertex's four balls (input indices, ascending) again and takes the root nearest
/// its traced sphere: the label and the numbers a build in input order would have given. When
/// the solver in this order finds fewer roots than it found in the tracer's (a rounding-level
/// difference on nearly dependent balls), the traced values stay; when it finds two equal ones
/// (a double root, whose twins the tracer's order told apart and this one cannot), the traced
/// label stays.
fn resolve_in_input_order(v: &mut crate::diagram::Vertex, sphere: &mut u8, balls: &[Ball]) {
    let traced = DVec4::new(v.center[0], v.center[1], v.center[2], v.radius);
    let Some(solution) = tangent::solve_or_exactly(v.balls.map(|b| event(&balls[b as usize])), true) else { return };
    let nearest = solution
        .roots
        .iter()
        .enumerate()
        .min_by(|a, b| (*a.1 - traced).length_squared().total_cmp(&(*b.1 - traced).length_squared()));
    let Some((label, root)) = nearest else { return };
    if solution.roots.len() == 1 && *sphere == 1 {
        return; // the twin of a sphere this order does not separate: keep the tracer's
    }
    let double_root = solution.roots.len() == 2 && solution.roots[0] == solution.roots[1];
    if !double_root {
        *sphere = label as u8;
    }
    v.center = [root.x, root.y, root.z];
    v.radius = root.w;
}

/// Whether sorting `a` (distinct values) takes an odd number of swaps.
fn is_odd_permutation(a: [u32; 4]) -> bool {
    let inversions = (0..4).flat_map(|i| (i + 1..4).map(move |j| (i, j))).filter(|&(i, j)| a[i] > a[j]).count();
    inversions % 2 == 1
}

fn sorted<const N: usize>(mut a: [u32; N]) -> [u32; N] {
    a.sort_unstable();
    a
}

/// The Morton (Z-order) code of a cell with coordinates below 2^21: their bits interleaved.
pub(crate) fn morton_code(cell: [u64; 3]) -> u64 {
    spread(cell[0]) | spread(cell[1]) << 1 | spread(cell[2]) << 2
}

/// The bits of `v` (below 2^21) spread to every third bit.
fn spread(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | x << 32) & 0x1f_0000_0000_ffff;
    x = (x | x << 16) & 0x1f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_degenerate_error_names_its_balls_as_the_input_does() {
        // Input order is the reverse of position along x, so internal ball i is input 3 - i.
        let balls: Vec<Ball> = (0..4).map(|i| Ball::new([3.0 - i as f64, 0.0, 0.0], 0.5)).collect();
        let order = SpatialOrder::of(&balls);
        let internal = Error::Degenerate { detail: "a test".into(), balls: vec![0, 1, 3] };
        let Error::Degenerate { balls: named, .. } = order.error_in_input_order(internal) else { panic!() };
        assert_eq!(named, vec![0, 2, 3]);
        assert_eq!(order.error_in_input_order(Error::Cancelled), Error::Cancelled);
    }

    #[test]
    fn spread_puts_each_bit_three_apart() {
        for bit in 0..BITS {
            assert_eq!(spread(1 << bit), 1 << (3 * bit));
        }
        assert_eq!(spread(0x1f_ffff).count_ones(), BITS);
    }

    #[test]
    fn balls_in_one_cell_of_the_curve_are_ordered_by_position_not_input() {
        // 1e-9 apart in a box of side 10: one cell of 10 / 2^21 holds both.
        let a = Ball::new([5.0, 5.0, 5.0], 1.0);
        let b = Ball::new([5.0 + 1e-9, 5.0, 5.0], 1.0);
        let far = Ball::new([10.0, 10.0, 10.0], 1.0);
        let forward = SpatialOrder::of(&[a, b, far]).balls(&[a, b, far]);
        let backward = SpatialOrder::of(&[b, a, far]).balls(&[b, a, far]);
        assert_eq!(forward, backward);
    }

    #[test]
    fn nearby_balls_get_nearby_numbers_and_duplicates_keep_input_order() {
        // Two clusters far apart, interleaved in input order, and a duplicated ball.
        let mut balls = Vec::new();
        for i in 0..20 {
            let x = if i % 2 == 0 { 0.0 } else { 100.0 };
            balls.push(Ball::new([x + (i / 2) as f64 * 0.1, 0.0, 0.0], 1.0));
        }
        balls.push(balls[4]);
        let order = SpatialOrder::of(&balls);
        let internal = order.balls(&balls);
        let first_cluster = internal.iter().take_while(|b| b.center[0] < 50.0).count();
        assert_eq!(first_cluster, 11, "the near cluster (with the duplicate) comes first, unbroken");
        let at = |input: u32| order.to_input.iter().position(|&i| i == input).unwrap();
        assert_eq!(at(20), at(4) + 1, "a duplicate follows its original");
        let mut seen = order.to_input.clone();
        seen.sort_unstable();
        assert!(seen.iter().enumerate().all(|(k, &i)| k as u32 == i), "a permutation");
    }
}
