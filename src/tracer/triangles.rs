//! Neighbour triples without a traced edge: the candidates the tracer probes for vertex-less
//! edges and untraced components.
//!
//! Two balls are neighbours when they share a traced edge or an edge-less face. The triples
//! are enumerated as a < b < c with b, c neighbours of a and c a neighbour of b, so only each
//! ball's larger neighbours are kept, in one flat (CSR) array; the edges are filed by their
//! smallest two balls, also flat. This replaces a heap vector per ball and a hash set of every
//! edge's triple, which were the largest transient structures of a build.

use crate::assemble::Traced;
use crate::diagram::Edge;
use crate::flat::Flat;

/// The triples [a, b, c] (a < b < c) of pairwise neighbours with neither a traced nor a
/// vertex-less edge, ascending: a first, then b, then c; and each ball's larger neighbours,
/// ascending, which the missing-faces pass takes over (`face_pairs.rs`).
pub(super) fn untraced_triangles(n: usize, traced: &Traced) -> (Vec<[u32; 3]>, Flat) {
    let by_low = edges_by_lower_gates(n, &traced.edges);
    let mut mark = vec![u32::MAX; n];
    let up = larger_neighbours(n, traced, &by_low, &mut mark);
    mark.fill(u32::MAX);
    let mut candidates = Vec::new();
    let mut own = Vec::new();
    // mark[c] == a while the triples of a are sought and c is a larger neighbour of a.
    for a in 0..n {
        // The (b, c) of the edges whose smallest gate is a.
        own.clear();
        own.extend(by_low.of(a).iter().map(|&e| traced.edges[e as usize].gates).filter(|g| g[0] as usize == a).map(|g| (g[1], g[2])));
        own.sort_unstable();
        let na = up.of(a);
        na.iter().for_each(|&c| mark[c as usize] = a as u32);
        // The edges' (b, c) not yet passed: b and then c only ascend below, so one walk
        // through them answers every "is there an edge (a, b, c)".
        let mut edges = own.iter().peekable();
        for &b in na {
            // The c > b that are neighbours of both a and b are b's larger neighbours that a
            // marked, ascending: each pair (b, c) of a's larger neighbours once, as before.
            for &c in up.of(b as usize).iter().filter(|&&c| mark[c as usize] == a as u32) {
                while edges.next_if(|&&e| e < (b, c)).is_some() {}
                let triple = [a as u32, b, c];
                if edges.peek() != Some(&&(b, c)) && !traced.vertexless.contains_key(&triple) {
                    candidates.push(triple);
                }
            }
        }
    }
    (candidates, up)
}

/// Each edge's id under its smallest and its middle gate (gates ascend), ascending per ball.
fn edges_by_lower_gates(n: usize, edges: &[Edge]) -> Flat {
    Flat::file(n, || edges.iter().enumerate().flat_map(|(id, e)| [e.gates[0], e.gates[1]].map(|g| (g, id as u32))))
}

/// Each ball's neighbours larger than itself, ascending, without repeats (the vertex-less
/// edges are not counted: the triangles of their gates are not candidates anyway). `seen`
/// (n entries, none equal to a ball's index) is left marked.
fn larger_neighbours(n: usize, traced: &Traced, by_low: &Flat, seen: &mut [u32]) -> Flat {
    let mut start = Vec::with_capacity(n + 1);
    let mut items = Vec::new();
    let mut faces = traced.edgeless_faces.iter().peekable();
    start.push(0);
    let mut scratch = Vec::new();
    for a in 0..n {
        // seen[g] == a once g is in a's list: a neighbour comes from each edge of the face
        // they share that is filed under a, and sorting those repeats before dropping them was
        // a third of this pass.
        let mut push = |g: u32, scratch: &mut Vec<u32>| {
            if std::mem::replace(&mut seen[g as usize], a as u32) != a as u32 {
                scratch.push(g);
            }
        };
        scratch.clear();
        for &e in by_low.of(a) {
            traced.edges[e as usize].gates.iter().filter(|&&g| g as usize > a).for_each(|&g| push(g, &mut scratch));
        }
        while let Some(&&[x, y]) = faces.peek() {
            if x as usize != a {
                break;
            }
            push(y, &mut scratch);
            faces.next();
        }
        scratch.sort_unstable();
        items.extend_from_slice(&scratch);
        start.push(items.len() as u32);
    }
    Flat { start, items }
}
