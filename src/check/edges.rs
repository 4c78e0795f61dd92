//! Stage 4 of the check: the edges' gates are visible, each edge's end vertices carry its gates,
//! every vertex has degree 4 with each of its four gate triples once, and the vertex and edge
//! counts agree (`4 · vertices = 2 · segments + rays`).
//!
//! All exact: indices and counts.

use super::report::{fail, Report};
use super::Context;
use crate::diagram::{EdgeKind, NONE};

/// How many edges of each kind stage 4 counted.
pub(super) struct EdgeCounts {
    pub(super) segments: usize,
    pub(super) rays: usize,
    pub(super) lines: usize,
    pub(super) closed: usize,
}

/// Stage 4 (see the module docs).
pub(super) fn check_edges(ctx: &Context, r: &mut Report) -> EdgeCounts {
    let d = ctx.d;
    let nv = d.vertices.len();
    let hidden = &ctx.hidden;
    let (mut segments, mut rays, mut lines, mut closed) = (0usize, 0usize, 0usize, 0usize);
    let mut degree = vec![0u32; nv];
    let mut omitted = vec![[NONE; 4]; nv];
    for (k, e) in d.edges.iter().enumerate() {
        match d.edge_kind(k) {
            EdgeKind::Segment => segments += 1,
            EdgeKind::Ray => rays += 1,
            EdgeKind::Line => lines += 1,
            EdgeKind::Closed => closed += 1,
        }
        for &g in &e.gates {
            if hidden[g as usize] {
                fail!(r, "edge {k} {:?}: uses hidden ball {g}", e.gates);
            }
        }
        for (what, x) in [("start", e.start), ("end", e.end)] {
            if x == NONE {
                continue;
            }
            let v = &d.vertices[x as usize];
            let slot = degree[x as usize] as usize;
            degree[x as usize] += 1;
            if !e.gates.iter().all(|g| v.balls.contains(g)) {
                fail!(
                    r,
                    "edge {k}: gates {:?} not among the balls {:?} of its {what} vertex {x}",
                    e.gates,
                    v.balls
                );
                continue;
            }
            let om = *v.balls.iter().find(|b| !e.gates.contains(b)).unwrap();
            if slot < 4 {
                omitted[x as usize][slot] = om;
            }
        }
    }
    for (k, v) in d.vertices.iter().enumerate() {
        if degree[k] != 4 {
            fail!(
                r,
                "vertex {k} {:?} sphere {}: degree {} (expected 4)",
                v.balls,
                d.vertex_sphere(k),
                degree[k]
            );
            continue;
        }
        for &b in &v.balls {
            let c = omitted[k].iter().filter(|&&o| o == b).count();
            if c != 1 {
                let triple: Vec<u32> = v.balls.iter().copied().filter(|&x| x != b).collect();
                fail!(r, "vertex {k} {:?} sphere {}: gate triple {:?} appears {c} times at it (expected once)", v.balls, d.vertex_sphere(k), triple);
            }
        }
    }
    if 4 * nv != 2 * segments + rays {
        fail!(
            r,
            "counts: 4 x {nv} vertices != 2 x {segments} segments + {rays} rays"
        );
    }
    EdgeCounts {
        segments,
        rays,
        lines,
        closed,
    }
}

#[cfg(test)]
mod tests {
    use crate::ball::Ball;
    use crate::check::fixtures::{big_brothers, expect_violation, tetra, tetra_with};
    use crate::diagram::{BallInfo, NONE};

    #[test]
    fn edge_violations_fire() {
        let mut d = tetra();
        d.edges[0].start = NONE;
        d.edges[0].end = 0;
        expect_violation(&d, "without a start");

        // A ray turned into an edge without vertices leaves its vertex at degree 3.
        let mut d = tetra();
        d.edges[0].start = NONE;
        expect_violation(&d, "degree 3");

        let mut d = tetra();
        d.edges[0].start = 7;
        expect_violation(&d, "out of range");

        let mut d = tetra();
        d.edges[0].gates = [1, 3, 2];
        expect_violation(&d, "not strictly ascending");

        // A duplicated edge: degree 5 and one edge too many in faces.
        let mut d = tetra();
        let e = d.edges[0];
        d.edges.push(e);
        expect_violation(&d, "degree 5");

        // Edge 0 relabelled to the triple of edge 1: triple (0,2,3) twice, (1,2,3) missing.
        let mut d = tetra();
        d.edges[0].gates = [0, 2, 3];
        expect_violation(&d, "appears 2 times");
        expect_violation(&d, "appears 0 times");

        // A segment from the vertex to itself counts twice.
        let mut d = tetra();
        d.edges[0].end = 0;
        expect_violation(&d, "degree 5");

        // Gates not among the vertex balls: needs a fifth ball.
        let mut d = tetra_with(vec![Ball::new([30.0, 0.0, 0.0], 0.5)], vec![NONE]);
        d.edges[0].gates = [1, 2, 4];
        expect_violation(&d, "not among the balls");

        let mut d = tetra();
        d.components = 2;
        expect_violation(&d, "components");
    }

    #[test]
    fn closed_edge_violations_fire() {
        let mut d = tetra();
        d.closed_edges = vec![0];
        expect_violation(&d, "has a vertex");
        let mut d = big_brothers();
        d.closed_edges = vec![0, 1];
        expect_violation(&d, "out of range");
        let mut d = big_brothers();
        d.components = 0;
        expect_violation(&d, "components");
        let mut d = big_brothers();
        d.closed_edges.clear();
        d.ball_info[2].flags |= BallInfo::BOUNDED;
        expect_violation(&d, "marked bounded");
    }
}
