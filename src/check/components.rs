//! Stage 7 of the check: the number of connected components. Each set of vertices joined by
//! segments is one component (union–find), and every vertex-less edge (Line or Closed) is one of
//! its own; the sum must be the diagram's `components`.
//!
//! It runs last, after stage 10; the order only matters for which messages survive the cap.

use super::report::{fail, Report};
use crate::diagram::{Diagram, NONE};

struct UnionFind {
    parent: Vec<u32>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n as u32).collect(),
        }
    }
    fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            self.parent[x as usize] = self.parent[p as usize];
            x = p;
        }
        x
    }
    fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra as usize] = rb;
        }
    }
}

/// Stage 7 (see the module docs). Returns the number of components counted.
pub(super) fn check_components(d: &Diagram, r: &mut Report) -> usize {
    let nv = d.vertices.len();
    let mut uf = UnionFind::new(nv);
    let mut vertexless = 0usize;
    for e in &d.edges {
        if e.start == NONE && e.end == NONE {
            vertexless += 1;
        } else if e.start != NONE && e.end != NONE {
            uf.union(e.start, e.end);
        }
    }
    let mut roots = 0usize;
    for v in 0..nv as u32 {
        if uf.find(v) == v {
            roots += 1;
        }
    }
    let components = roots + vertexless;
    if components != d.components as usize {
        fail!(
            r,
            "components: diagram says {}, the edge graph has {components}",
            d.components
        );
    }
    components
}
