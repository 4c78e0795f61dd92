//! Near duplicates merged on request ([`crate::Options::merge_within`]): balls whose centres
//! and radii differ by no more than a tolerance the caller names are taken as one ball.
//!
//! The expansion of a crystal structure by its symmetry puts an atom that sits on a symmetry
//! element there two, three, four or six times, a few units in the last place apart. The exact
//! diagram of such a cluster has its vertices and faces below the resolution of doubles, and the
//! build can refuse it; most callers mean one atom. Merging is greedy in the order of the
//! perturbation's priority (lexicographic in x, y, z, r; `perturbation::priority`), ties by input
//! index: a ball is merged into the first kept ball in that order within the tolerance, if any,
//! and is kept otherwise. The order is one of the values, so a permutation of the input merges
//! the same balls.

use crate::ball::Ball;
use crate::error::Error;
use crate::grid::{Grid, Visitor};
use crate::predicates;
use crate::search::Scene;
use glam::DVec3;

/// For every ball, the kept ball it is merged into: one whose centre lies within `within` of
/// its own and whose radius differs from its own by at most `within` (both in floating
/// point), and which comes first in the priority order among those kept. `None` for kept
/// balls; empty when `within` is 0, negative or not finite (nothing merged, and no 8 bytes a
/// ball; the C API refuses the last two). `grid` holds every ball's centre
/// ([`crate::hidden::grid_of_centres`]).
pub(crate) fn merged_into(balls: &[Ball], within: f64, grid: &Grid) -> Vec<Option<u32>> {
    if !within.is_finite() || within <= 0.0 || balls.len() < 2 {
        return Vec::new();
    }
    let mut into = vec![None; balls.len()];
    let mut order: Vec<u32> = (0..balls.len() as u32).collect();
    order.sort_by(|&a, &b| crate::perturbation::priority(&balls[a as usize], &balls[b as usize]).then(a.cmp(&b)));
    let mut rank = vec![0u32; balls.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i as usize] = r as u32;
    }
    for &i in &order {
        let mut keeper = Keeper { balls, rank: &rank, into: &into, ball: i as usize, within, found: None };
        grid.search(DVec3::from_array(balls[i as usize].center), &mut keeper);
        into[i as usize] = keeper.found;
    }
    into
}

/// The search for the kept ball that ball `ball` merges into.
struct Keeper<'a> {
    balls: &'a [Ball],
    rank: &'a [u32],
    into: &'a [Option<u32>],
    ball: usize,
    within: f64,
    found: Option<u32>,
}

impl Visitor for Keeper<'_> {
    fn limit(&self) -> f64 {
        self.within
    }

    fn visit(&mut self, j: u32) {
        let (i, k) = (self.ball, j as usize);
        // Only balls before it in the order, and kept, can take it.
        if self.rank[k] >= self.rank[i] || self.into[k].is_some() {
            return;
        }
        let first = self.found.map_or(true, |f| self.rank[k] < self.rank[f as usize]);
        if first && predicates::merges(&self.balls[i], &self.balls[k], self.within) {
            self.found = Some(j);
        }
    }
}

/// `error`, whose balls are in the tracer's numbering, with a hint added where it is a refusal
/// naming two balls that are near duplicates of each other (twins of the scene,
/// `near_duplicates.rs`): how far apart they are, and the [`crate::Options::merge_within`] that
/// takes every cluster of twins in the scene as one ball, the widest
/// [`predicates::merge_separation`] of two twins. The hint names the balls by `to_input`.
/// Clusters of copies a few units in the last place apart are most of what is refused, and
/// merging builds them.
pub(crate) fn with_merge_hint(error: Error, scene: &Scene, to_input: impl Fn(u32) -> u32) -> Error {
    let Error::Degenerate { detail, balls: named } = error else { return error };
    let separation = |a: u32, b: u32| predicates::merge_separation(&scene.ball(a), &scene.ball(b));
    let closest = named
        .iter()
        .enumerate()
        .flat_map(|(k, &a)| named[k + 1..].iter().map(move |&b| (a, b)))
        .filter(|&(a, b)| scene.near.are_twins(a, b))
        .map(|(a, b)| (a, b, separation(a, b)))
        .min_by(|p, q| p.2.total_cmp(&q.2));
    let Some((a, b, apart)) = closest else { return Error::Degenerate { detail, balls: named } };
    let widest = scene.visible.iter().flat_map(|&a| scene.near.twins_of(a).iter().map(move |&b| separation(a, b))).fold(apart, f64::max);
    let (i, j) = (to_input(a).min(to_input(b)), to_input(a).max(to_input(b)));
    let detail = format!(
        "{detail}; balls {i} and {j} are copies {apart:e} apart, and no two copies in the input are more than \
         {widest:e} apart: a merge_within of {widest:e} takes each cluster of them as one ball"
    );
    Error::Degenerate { detail, balls: named }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hidden::grid_of_centres;

    #[test]
    fn copies_within_the_tolerance_merge_into_the_first_in_priority_order() {
        let balls = [
            Ball::new([1.0, 0.0, 0.0], 1.0),
            Ball::new([1.0 + 1e-12, 0.0, 0.0], 1.0),
            Ball::new([1.0 - 1e-12, 0.0, 0.0], 1.0 + 1e-12),
            Ball::new([1.0, 1e-9, 0.0], 1.0),
            Ball::new([5.0, 0.0, 0.0], 1.0),
        ];
        // Ball 2 comes first in the order (smallest x): the others within 1e-10 merge into it.
        assert_eq!(merged_into(&balls, 1e-10, &grid_of_centres(&balls, 0.0)), vec![Some(2), Some(2), None, None, None]);
        // With a wider tolerance ball 3 merges too; nothing with 0.
        assert_eq!(merged_into(&balls, 1e-8, &grid_of_centres(&balls, 0.0)), vec![Some(2), Some(2), None, Some(2), None]);
        assert!(merged_into(&balls, 0.0, &grid_of_centres(&balls, 0.0)).is_empty());
    }

    #[test]
    fn a_radius_apart_by_more_than_the_tolerance_keeps_a_ball() {
        let balls = [Ball::new([0.0; 3], 1.0), Ball::new([0.0; 3], 1.1), Ball::new([0.0; 3], 1.0 + 1e-12)];
        assert_eq!(merged_into(&balls, 1e-6, &grid_of_centres(&balls, 0.0)), vec![None, None, Some(0)]);
    }

    #[test]
    fn a_refusal_naming_copies_gets_the_merge_within_of_the_widest_copies() {
        let balls = [
            Ball::new([1.0, 2.0, 3.0], 1.5),
            Ball::new([1.0 + 4e-15, 2.0, 3.0], 1.5),
            Ball::new([7.0, 2.0, 3.0], 1.5),
            Ball::new([7.0, 2.0, 3.0 + 1e-14], 1.5),
            Ball::new([4.0, 9.0, 3.0], 1.5),
        ];
        let mut scene = Scene::of_balls(&balls, 0.0, 10.0);
        scene.near = crate::near_duplicates::NearDuplicates::find(&scene.events, &scene.visible, 10.0);
        let refusal = |named: Vec<u32>| Error::Degenerate { detail: "a test".into(), balls: named };
        // Named in reverse, as another numbering would name them.
        let reversed = |b: u32| 4 - b;
        let Error::Degenerate { detail, .. } = with_merge_hint(refusal(vec![0, 1, 4]), &scene, reversed) else { panic!() };
        let near = predicates::merge_separation(&balls[0], &balls[1]);
        let widest = predicates::merge_separation(&balls[2], &balls[3]);
        assert!(near > 0.0 && widest > near);
        assert_eq!(
            detail,
            format!("a test; balls 3 and 4 are copies {near:e} apart, and no two copies in the input are more than {widest:e} apart: a merge_within of {widest:e} takes each cluster of them as one ball")
        );
        // Balls that are no twins get no hint; other errors pass.
        assert_eq!(with_merge_hint(refusal(vec![0, 2, 4]), &scene, reversed), refusal(vec![0, 2, 4]));
        assert_eq!(with_merge_hint(Error::Cancelled, &scene, reversed), Error::Cancelled);
    }

    #[test]
    fn a_permutation_merges_the_same_balls() {
        let balls: Vec<Ball> = (0..40).map(|k| Ball::new([(k / 4) as f64 + (k % 4) as f64 * 1e-13, 0.5, 0.0], 1.0)).collect();
        let merged = merged_into(&balls, 1e-9, &grid_of_centres(&balls, 0.0));
        let reversed: Vec<Ball> = balls.iter().rev().copied().collect();
        let back = merged_into(&reversed, 1e-9, &grid_of_centres(&reversed, 0.0));
        let n = balls.len();
        for i in 0..n {
            let into = back[n - 1 - i].map(|j| n as u32 - 1 - j);
            assert_eq!(into, merged[i], "ball {i}");
        }
        assert_eq!(merged.iter().filter(|m| m.is_none()).count(), 10);
    }
}
