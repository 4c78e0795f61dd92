//! Hidden balls: a ball inside another (internal tangency and exact duplicates included) has an
//! empty Voronoi region and takes part in nothing.

use crate::ball::Ball;
use crate::grid::{Grid, Visitor};
use crate::predicates;
use glam::DVec3;

struct Container<'a> {
    balls: &'a [Ball],
    merged: &'a [Option<u32>],
    inner: usize,
    limit: f64,
    found: Option<u32>,
}

impl Visitor for Container<'_> {
    fn limit(&self) -> f64 {
        self.limit
    }
    fn visit(&mut self, j: u32) {
        let (j, i) = (j as usize, self.inner);
        let merged = self.merged.get(j).is_some_and(Option::is_some);
        if j != i && !merged && predicates::hides(j, &self.balls[j], i, &self.balls[i]) {
            self.found = Some(self.found.map_or(j as u32, |f| f.min(j as u32)));
        }
    }
}

/// A grid over the centres of all `balls`, by input index, with cell edge `cell` (0: automatic):
/// the one that the merging ([`crate::merge::merged_into`]) and [`find_hidden`] search.
pub(crate) fn grid_of_centres(balls: &[Ball], cell: f64) -> Grid {
    let points: Vec<(u32, DVec3)> = balls.iter().enumerate().map(|(i, b)| (i as u32, DVec3::from_array(b.center))).collect();
    Grid::new(&points, cell)
}

/// For every ball, the smallest index of a ball that hides it, if any, among the balls not
/// `merged` into another ([`crate::merge::merged_into`]; empty: none), which are not asked
/// either (they are hidden by their merging). A ball `j` can contain
/// ball `i` only if |c_i - c_j| <= r_j - r_i <= r_max - r_i, which bounds the grid search; the
/// bound is widened a little so that the rounding of the grid's distances cannot drop an
/// internally tangent container before the (exact) predicate sees it. `grid` holds every
/// ball's centre ([`grid_of_centres`]). Every container within the fixed limit is asked and
/// the smallest index kept, in whatever order they come: the row search
/// ([`Grid::search_rows`]) goes over the few cells within it for a fifth of what the ring
/// search spent on its rings (76 -> 14 M instructions on 20,000 random balls).
pub(crate) fn find_hidden(balls: &[Ball], grid: &Grid, merged: &[Option<u32>]) -> Vec<Option<u32>> {
    let r_max = balls.iter().map(|b| b.radius).fold(0.0, f64::max);
    (0..balls.len())
        .map(|i| {
            if let Some(&Some(into)) = merged.get(i) {
                return Some(into);
            }
            let reach = r_max - balls[i].radius;
            let limit = reach * (1.0 + 1e-9) + 1e-9 * DVec3::from_array(balls[i].center).abs().max_element();
            let mut c = Container { balls, merged, inner: i, limit, found: None };
            grid.search_rows(DVec3::from_array(balls[i].center), &mut c);
            c.found
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_contained_tangent_and_duplicate_balls() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 3.0),
            Ball::new([1.0, 0.0, 0.0], 1.0),  // inside 0
            Ball::new([2.0, 0.0, 0.0], 1.0),  // internally tangent to 0
            Ball::new([10.0, 0.0, 0.0], 1.0),
            Ball::new([10.0, 0.0, 0.0], 1.0), // duplicate of 3
            Ball::new([2.5, 0.0, 0.0], 1.0),  // pokes out of 0
        ];
        let h = find_hidden(&balls, &grid_of_centres(&balls, 0.0), &[]);
        assert_eq!(h, vec![None, Some(0), Some(0), None, Some(3), None]);
    }
}
