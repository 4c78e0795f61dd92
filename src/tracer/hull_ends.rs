//! Which hull triangles still lead anywhere new when the pass from infinity comes to them.
//!
//! Each hull triangle is the far end of its three balls' edge in the direction of its normal,
//! and the pass from infinity searches inward from a far sphere there: for a vertex-less line,
//! or for a component no walk reached. Two kinds of triangle need no search:
//!
//! - one whose balls already have as many traced rays (edges from a vertex to infinity) as the
//!   hull has triangles of theirs: an edge runs to infinity only towards a plane that no ball
//!   crosses, a hull plane of its gates, so each of those ends is a traced ray, and the
//!   component of each is traced;
//! - a tied one (another ball touches its plane: the sides of a lattice block), whose balls all
//!   have faces: such a triangle is one choice among the tied balls and only a way in
//!   (`Tracer::discover_from_infinity`), and its balls' components were entered already. (A
//!   component entered nowhere else is still found by the probes of untraced triangles and the
//!   walks from missing faces, which come after.)
//!
//! On an exact 10³ block the hull has 8,473 triangles, nearly all tied, and their searches
//! from far spheres, each solving every ball of a side with the gates exactly, took two
//! thirds of the build.

use crate::assemble::Traced;
use crate::diagram::NONE;
use crate::infinity::HullTriangle;
use std::collections::HashMap;

pub(super) struct HullEnds {
    /// Hull triangles per gate triple (sorted balls).
    ends: HashMap<[u32; 3], u32>,
    /// Traced rays per gate triple, for the edges up to `scanned`.
    rays: HashMap<[u32; 3], u32>,
    scanned: usize,
}

impl HullEnds {
    pub fn new(hull: &[HullTriangle]) -> HullEnds {
        let mut ends = HashMap::new();
        hull.iter().for_each(|t| *ends.entry(t.balls).or_default() += 1);
        HullEnds { ends, rays: HashMap::new(), scanned: 0 }
    }

    /// Whether searching from `tri` can find nothing that is not traced already.
    pub fn leads_nowhere_new(&mut self, tri: &HullTriangle, traced: &Traced, has_face: &[bool]) -> bool {
        for edge in &traced.edges[self.scanned..] {
            if edge.end == NONE {
                *self.rays.entry(edge.gates).or_default() += 1;
            }
        }
        self.scanned = traced.edges.len();
        if tri.tied && tri.balls.iter().all(|&b| has_face[b as usize]) {
            return true;
        }
        let rays = self.rays.get(&tri.balls).copied().unwrap_or(0);
        rays >= self.ends.get(&tri.balls).copied().unwrap_or(1)
    }
}
