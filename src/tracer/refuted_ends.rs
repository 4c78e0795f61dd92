//! Ends of an edge that a ball reaches into: refuted, and the edge searched again.
//!
//! The end-vertex search orders touches by their parameters along the edge's frame. Among
//! copies of a ball 1e-12 apart, that frame keeps few digits, and the touch it puts first can
//! be one whose sphere another ball reaches into beyond rounding, which no vertex is. The edge
//! cannot run past such a touch either (beyond it the touching ball is nearer than the
//! gates), so it ends before it, at another ball's touch, and the search is asked again
//! without it.

use super::{event_of, vertex_of, End, Tracer};
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::far::vertex_emptiness;
use crate::search::EndVertex;

/// How many ends a ball reaches into one edge's search may refute before it gives up
/// ([`Tracer::end_before_refuted_touch`]).
const REFUTED_ENDS: usize = 8;

impl Tracer<'_, '_> {
    /// `found`, unless a ball reaches into its sphere beyond rounding: then that touch is
    /// refuted and `search` asked again (the start ball, whose only touch ahead is the
    /// vertex's twin, is excluded instead when it touched). The first new end that no ball
    /// reaches into is taken, up to [`REFUTED_ENDS`] of them; else `found` stays, and is
    /// refused as before. From a vertex of a ball and three copies of another, the edge of the
    /// copies was ordered to end at that vertex's twin 7e-6 Å away, which a fourth copy reaches
    /// into, before the copies' own vertex 5 Å on, which is the end.
    ///
    /// Only ends whose four balls include a near duplicate are asked: elsewhere the search
    /// keeps its digits, and the emptiness check made here is made again when the vertex is
    /// (9 % of a build, were every new vertex asked).
    pub(super) fn end_before_refuted_touch<S>(&self, found: End, start: u32, frame: &EdgeFrame, exclude: &mut Vec<u32>, search: S) -> Result<End, Error>
    where
        S: Fn(&EdgeFrame, &mut Vec<u32>, &[(u32, f64)]) -> Result<Option<End>, Error>,
    {
        if !self.scene.near.any_twinned(&found.1) || self.solved_end_is_empty(&found) {
            return Ok(found);
        }
        let (mut hit, mut refuted) = (found.0, Vec::new());
        for _ in 0..REFUTED_ENDS {
            if hit.ball == start {
                exclude.push(start);
            } else {
                refuted.push((hit.ball, hit.touch.m));
            }
            match search(frame, exclude, &refuted)? {
                Some(again) if self.solved_end_is_empty(&again) => return Ok(again),
                Some(again) => hit = again.0,
                None => break,
            }
        }
        Ok(found)
    }

    /// Whether no ball reaches into the sphere of a solved end beyond rounding (as
    /// [`Tracer::sphere_check`] first asks); an end at a known vertex is one.
    fn solved_end_is_empty(&self, (hit, quad, end): &End) -> bool {
        let EndVertex::Solved(solution) = end else { return true };
        let vertex = vertex_of(*quad, solution, solution.label_of(hit.touch.point));
        vertex_emptiness(self.scene, quad, event_of(&vertex), self.extent).0
    }
}
