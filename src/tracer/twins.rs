//! The edges of a vertex whose four balls have a second empty tangent sphere (its twin),
//! checked against the exact order of the two along the edge.
//!
//! The search decides in floating point which way the edge leaves the vertex and whether the
//! twin lies ahead. On the frames of three near-duplicate gates neither is reliable: two twins
//! 2e-9 apart were joined by two rays where the arc between them is the edge. The exact
//! predicate ([`predicates::twin_sphere_ahead`]) settles what the search can only be
//! inconsistent with in two ways: a ray where the twin lies ahead (the edge cannot pass it),
//! and an end at the twin where it lies behind. Then the search runs once more the other way,
//! and an edge that still disagrees is refused rather than kept. Only those two outcomes are
//! checked: an end at another ball is consistent with either answer.

use super::{degenerate, search_start, End, Tracer};
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::predicates;
use crate::search::confirmed_end;
use glam::DVec4;

/// What the end-vertex search found ([`End`]), or nothing (the edge runs to infinity).
pub(super) type Found = Option<End>;

/// The edge being traced: its gates, the start vertex's fourth ball and event, and its twin.
pub(super) struct TwinnedEdge {
    pub vertex: u32,
    pub gates: [u32; 3],
    pub start: u32,
    pub event: DVec4,
    pub twin: DVec4,
}

impl Tracer<'_, '_> {
    /// `found` as it is when it agrees with the exact order of the vertex and its twin along
    /// the edge, else the search's answer the other way along `frame` if that one agrees.
    pub(super) fn agree_with_twin(
        &self,
        found: Found,
        frame: &mut EdgeFrame,
        edge: &TwinnedEdge,
    ) -> Result<Found, Error> {
        let ends_at_twin = |found: &Found| found.as_ref().is_some_and(|(hit, _, _)| hit.ball == edge.start);
        if found.is_some() && !ends_at_twin(&found) {
            return Ok(found);
        }
        let Some(ahead) = self.twin_ahead(edge.gates, edge.start) else { return Ok(found) };
        let agrees = |found: &Found| if ahead { found.is_some() } else { !ends_at_twin(found) };
        if agrees(&found) {
            return Ok(found);
        }
        const DISAGREES: &str = "an edge whose direction at its vertex disagrees with the exact order of the vertex's twin";
        let refused = || degenerate(DISAGREES, &edge.gates);
        if self.ties.contains_key(&edge.vertex) {
            return Err(refused());
        }
        frame.reverse();
        // Searched again, the twin is a candidate only if it lies ahead.
        let mut exclude = Vec::with_capacity(6);
        let start_ball = search_start(edge.gates, edge.start, ahead.then_some(edge.twin), &mut exclude);
        let known = |quad| self.known_single(quad);
        let again = confirmed_end(self.scene, frame, edge.event, edge.gates, &mut exclude, (start_ball, (&[], &[], &[]), edge.start), known)?;
        if agrees(&again) {
            Ok(again)
        } else {
            Err(refused())
        }
    }

    /// Whether the edge of `gates` leaving a vertex away from `start` runs towards the vertex's
    /// twin, exactly.
    fn twin_ahead(&self, gates: [u32; 3], start: u32) -> Option<bool> {
        let g = gates.map(|b| self.scene.ball(b));
        predicates::twin_sphere_ahead([&g[0], &g[1], &g[2]], &self.scene.ball(start))
    }
}
