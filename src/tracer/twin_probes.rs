//! Edges where the bisector of two near duplicates cuts a face of their neighbours.
//!
//! Twins (balls a millionth of the scene apart or closer, `near_duplicates.rs`) share out what
//! would be one region between them by their bisector, nearly a plane. Where that sheet cuts an
//! unbounded face (a, k) between two of its rays, the edge of a, its twin t and k has no vertex,
//! and the face (t, k) may be bounded by it alone: no traced edge leads there, and the bisector
//! point between t and k that the missing-faces pass tries can lie in a third ball's region
//! (fuzz case `near_copies_miss_an_edge`). So the trisector of each twin pair with each ball
//! that shares a traced edge with either twin is probed.

use std::collections::BTreeSet;

use super::{sorted3, Tracer, WrongTurn};
use crate::error::Error;

impl Tracer<'_, '_> {
    /// Probes the trisectors (a, t, k) of twins a and t with each k that shares a traced edge
    /// with a, unless they are a traced edge's gates. Nothing to do without twins.
    pub(super) fn probe_twins_with_neighbours(&mut self) -> Result<(), Error> {
        if self.scene.near.is_empty() {
            return Ok(());
        }
        let edges: BTreeSet<[u32; 3]> = self.traced.edges.iter().map(|e| e.gates).collect();
        let mut triples = BTreeSet::new();
        for &g in edges.iter().chain(self.traced.vertexless.keys()) {
            for (i, &a) in g.iter().enumerate() {
                for &t in self.scene.near.twins_of(a) {
                    let others = g.iter().enumerate().filter(|&(j, &k)| j != i && k != t);
                    others.for_each(|(_, &k)| _ = triples.insert(sorted3([a, t, k])));
                }
            }
        }
        // A guess at an edge that nothing traced leads to: where the probe point of a pair of
        // copies is empty only to within their second-order ties (a third copy between them on
        // one line is 10⁻²⁴ inside it), the search from it ends at a sphere that copy reaches
        // into, and the guess is given up.
        for gates in triples.into_iter().filter(|g| !edges.contains(g)) {
            self.probe_trisector_with(gates, WrongTurn::GiveUp)?;
        }
        Ok(())
    }
}
