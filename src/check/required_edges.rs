//! Stage 11 of the check: edges that must exist. A point of the trisector of three visible balls
//! that every other ball is farther from, by more than the tolerance, lies on an edge of theirs,
//! so the diagram must have an edge with those gates. Trisectors are sampled as the vertex-less
//! pieces are (stage 8: heights up to `1e4·L` above the centres' plane).
//!
//! This is what sees a vertex-less edge missing while its faces are there (a sheet of equal
//! balls once lost a hundred of its 740 lines). A free point makes the three pairs neighbours,
//! so only triples of balls that share faces pairwise are tried: every triple up to
//! [`TRIPLE_ALL_LIMIT`] visible balls, and none above [`EDGE_CHECK_LIMIT`] (a protein of 50,000
//! atoms has some 400,000 such triples without an edge, each sampled at 38 points).

use std::collections::HashSet;

use super::intruder::Intruders;
use super::report::{fail, Report};
use super::trisector::trisector_samples;
use super::Context;

/// Up to this many visible balls, every triple is tried, not only pairwise neighbours.
pub const TRIPLE_ALL_LIMIT: usize = 16;
/// Above this many visible balls, stage 11 is skipped.
pub const EDGE_CHECK_LIMIT: usize = 2000;

/// Stage 11 (see the module docs).
pub(super) fn check_required_edges(ctx: &Context, intruders: &Intruders, r: &mut Report) {
    if ctx.n_visible > EDGE_CHECK_LIMIT {
        return;
    }
    let d = ctx.d;
    let gates: HashSet<[u32; 3]> = d.edges.iter().map(|e| e.gates).collect();
    let vis: Vec<u32> = (0..ctx.balls.len() as u32).filter(|&i| ctx.visible[i as usize]).collect();
    for triple in candidate_triples(ctx, &vis) {
        if gates.contains(&triple) {
            continue;
        }
        let three = triple.map(|b| &ctx.balls[b as usize]);
        let Some(samples) = trisector_samples(three, ctx.scale) else { continue };
        if let Some((p, t, _)) = samples.into_iter().find(|&(p, t, _)| intruders.is_free(p, t, &triple)) {
            fail!(
                r,
                "triple {triple:?}: the point {p:?} of their trisector is nearer to them (distance {t:.6e}) than to any other ball, but they have no edge"
            );
        }
    }
}

/// The triples (ascending) that could have an edge: all of them among few balls, else those
/// whose three pairs share faces.
fn candidate_triples(ctx: &Context, vis: &[u32]) -> Vec<[u32; 3]> {
    let mut out = Vec::new();
    if vis.len() <= TRIPLE_ALL_LIMIT {
        for (i, &a) in vis.iter().enumerate() {
            for (j, &b) in vis.iter().enumerate().skip(i + 1) {
                out.extend(vis[j + 1..].iter().map(|&c| [a, b, c]));
            }
        }
        return out;
    }
    let pairs: HashSet<[u32; 2]> = ctx.d.faces.iter().map(|f| f.balls).collect();
    let mut above: Vec<Vec<u32>> = vec![Vec::new(); ctx.balls.len()];
    for &[a, b] in &pairs {
        above[a as usize].push(b);
    }
    for (a, nb) in above.iter_mut().enumerate() {
        nb.sort_unstable();
        for (i, &b) in nb.iter().enumerate() {
            let joined = |c: &&u32| pairs.contains(&[b, **c]);
            out.extend(nb[i + 1..].iter().filter(joined).map(|&c| [a as u32, b, c]));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::check::fixtures::{expect_ok, expect_violation, triangle};
    use crate::flat::Flat;

    #[test]
    fn missing_edges_fire() {
        // Three balls alone: one Line edge. Without it (the faces keep their lists, now
        // pointing nowhere, so they are emptied too), its point in the centres' plane is free.
        let mut d = triangle(vec![]);
        expect_ok(&d);
        d.edges.clear();
        d.face_edges = Flat::from_rows(&vec![vec![]; d.faces.len()]);
        d.components = 0;
        expect_violation(&d, "triple [0, 1, 2]: the point");
    }
}
