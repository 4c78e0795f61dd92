//! Stage 5 of the check: the faces. Each face's balls are visible, its edges lie between its
//! two balls, are listed once and close up (an even number of edge ends at every vertex and at
//! infinity); each edge lies on exactly the three faces of its gate pairs; a pair with an
//! edge-less face (a whole sheet) has no other face.
//!
//! All exact: indices and counts.

use std::collections::HashMap;

use super::report::{fail, Report};
use super::Context;
use crate::diagram::{EdgeKind, NONE};

/// What stage 5 found out about the faces.
pub(super) struct FaceStats {
    /// Faces with no edge.
    pub(super) edgeless: usize,
    /// Per face: edge-less or with a ray or line among its edges.
    pub(super) unbounded: Vec<bool>,
}

/// Stage 5 (see the module docs).
pub(super) fn check_faces(ctx: &Context, r: &mut Report) -> FaceStats {
    let d = ctx.d;
    let ne = d.edges.len();
    let nf = d.faces.len();
    let hidden = &ctx.hidden;
    // Per edge: how often each of its three gate pairs' faces lists it (indexed by the position
    // of the gate not in the pair).
    let mut occ = vec![[0u32; 3]; ne];
    let mut face_list: Vec<u32> = Vec::new();
    let mut edgeless = 0usize;
    let mut face_unbounded = vec![false; nf];
    let mut pairs: HashMap<[u32; 2], (u32, u32)> = HashMap::with_capacity(nf);
    let mut ends: Vec<u32> = Vec::new();
    let mut listed_total = 0usize;
    for (f, face) in d.faces.iter().enumerate() {
        let [a, b] = face.balls;
        for x in [a, b] {
            if hidden[x as usize] {
                fail!(r, "face {f} {:?}: uses hidden ball {x}", face.balls);
            }
        }
        let fe = d.face_edges(f);
        listed_total += fe.len();
        let entry = pairs.entry(face.balls).or_insert((0, 0));
        entry.0 += 1;
        if fe.is_empty() {
            edgeless += 1;
            entry.1 += 1;
            face_unbounded[f] = true;
        }
        face_list.clear();
        face_list.extend_from_slice(fe);
        face_list.sort_unstable();
        if let Some(w) = face_list.windows(2).find(|w| w[0] == w[1]) {
            fail!(r, "face {f} {:?}: lists edge {} twice", face.balls, w[0]);
        }
        ends.clear();
        let mut open_ends = 0usize;
        for &e in fe {
            let edge = &d.edges[e as usize];
            if !(edge.gates.contains(&a) && edge.gates.contains(&b)) {
                fail!(
                    r,
                    "face {f} {:?}: lists edge {e} whose gates {:?} do not include both its balls",
                    face.balls,
                    edge.gates
                );
                continue;
            }
            let third = edge.gates.iter().position(|&g| g != a && g != b).unwrap();
            occ[e as usize][third] += 1;
            match d.edge_kind(e as usize) {
                EdgeKind::Ray => {
                    open_ends += 1;
                    face_unbounded[f] = true;
                }
                EdgeKind::Line => {
                    open_ends += 2;
                    face_unbounded[f] = true;
                }
                _ => {}
            }
            for x in [edge.start, edge.end] {
                if x != NONE {
                    ends.push(x);
                }
            }
        }
        ends.sort_unstable();
        let mut i = 0;
        while i < ends.len() {
            let mut j = i;
            while j < ends.len() && ends[j] == ends[i] {
                j += 1;
            }
            if (j - i) % 2 == 1 {
                fail!(r, "face {f} {:?}: {} of its edge ends at vertex {} (odd): its boundary does not close", face.balls, j - i, ends[i]);
            }
            i = j;
        }
        if open_ends % 2 == 1 {
            fail!(
                r,
                "face {f} {:?}: odd number ({open_ends}) of edge ends at infinity",
                face.balls
            );
        }
    }
    if listed_total != 3 * ne {
        fail!(
            r,
            "counts: faces list {listed_total} edges in total, expected 3 x {ne}"
        );
    }
    for (k, e) in d.edges.iter().enumerate() {
        let total: u32 = occ[k].iter().sum();
        if total != 3 {
            fail!(
                r,
                "edge {k} {:?} {:?}: appears in {total} faces (expected 3)",
                e.gates,
                d.edge_kind(k)
            );
        }
        for (pos, &c) in occ[k].iter().enumerate() {
            if c != 1 {
                let pair: Vec<u32> = e
                    .gates
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != pos)
                    .map(|(_, &x)| x)
                    .collect();
                fail!(
                    r,
                    "edge {k} {:?}: appears in {c} faces of pair {:?} (expected 1)",
                    e.gates,
                    pair
                );
            }
        }
    }
    for (pair, (count, el)) in &pairs {
        if *el > 0 && *count > 1 {
            fail!(r, "pair {:?}: {count} faces, {el} of them edge-less (an edge-less face is a whole sheet)", pair);
        }
    }
    FaceStats {
        edgeless,
        unbounded: face_unbounded,
    }
}

#[cfg(test)]
mod tests {
    use crate::ball::Ball;
    use crate::flat::Flat;
    use crate::check::fixtures::{assemble, expect_ok, expect_violation, tetra};
    use crate::diagram::NONE;

    #[test]
    fn face_violations_fire() {
        // Drop edge 0 from the face (1,2): edge 0 in only 2 faces, face (1,2) does not close.
        let mut d = tetra();
        let f = d.faces.iter().position(|f| f.balls == [1, 2]).unwrap();
        let off = d.face_edges.start[f] as usize;
        let list = &mut d.face_edges.items;
        let pos = list[off..off + 2].iter().position(|&e| e == 0).unwrap();
        list[off + pos] = list[off + 1 - pos];
        expect_violation(&d, "appears in 2 faces");
        expect_violation(&d, "of pair [1, 2]");

        // A face lists an edge that is not between its balls.
        let mut d = tetra();
        let f = d.faces.iter().position(|f| f.balls == [0, 1]).unwrap();
        let off = d.face_edges.start[f] as usize;
        d.face_edges.items[off] = 0; // edge 0 has gates (1,2,3)
        expect_violation(&d, "do not include both its balls");

        // An odd number of edge ends at a vertex: shorten a face to one edge.
        let mut d = tetra();
        let mut rows = d.face_edges.rows();
        rows[0].truncate(1);
        d.face_edges = Flat::from_rows(&rows);
        expect_violation(&d, "(odd)");

        // Face balls not ascending.
        let mut d = tetra();
        d.faces[0].balls = [1, 0];
        expect_violation(&d, "not strictly ascending");

        // Face ranges out of bounds, out of order, or one too few.
        let mut d = tetra();
        *d.face_edges.start.last_mut().unwrap() += 100;
        expect_violation(&d, "not 0 to 12");
        let mut d = tetra();
        d.face_edges.start[3] = d.face_edges.start[4] + 1;
        expect_violation(&d, "face 3: its edge list starts at 9 after the next, at 8");
        let mut d = tetra();
        d.face_edges.start.pop();
        expect_violation(&d, "face lists: 6 starts for 6 faces");
        let mut d = tetra();
        d.face_edges.items[0] = 99;
        expect_violation(&d, "edge index 99 out of range");

        // A duplicated edge-less face.
        let mut two = assemble(
            vec![Ball::new([0.0; 3], 1.0), Ball::new([3.0, 0.0, 0.0], 1.5)],
            vec![],
            vec![],
            vec![([0, 1], vec![]), ([0, 1], vec![])],
            vec![NONE; 2],
            vec![false; 2],
            0,
        );
        expect_violation(&two, "edge-less");
        two.faces.pop();
        two.face_edges = Flat::from_rows(&[vec![]]);
        two.ball_faces = Flat::from_rows(&[vec![0], vec![0]]);
        expect_ok(&two);
    }
}
