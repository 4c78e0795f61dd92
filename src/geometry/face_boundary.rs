//! The boundary of one face in the canonical xy-plane of its sheet: its edges, sampled as
//! polylines, projected and chained into closed loops and open chains.
//!
//! Edges meet at vertices, and each vertex of a face is the end of exactly two of the face's
//! edges, so following edges from vertex to vertex closes loops (the outer boundary and the
//! holes of the face). A closed, vertex-less edge is a loop of its own. An edge that runs to
//! infinity (a ray, or a line at both ends) ends where the edge sampler clipped it at the bound
//! sphere; chaining from such an open end reaches another open end, giving an open chain
//! whose two ends lie on the rim of the clipped face.

use std::collections::HashMap;

use super::sheet::BisectorSheet;
use crate::{Diagram, EdgeKind, NONE};

/// A 2D point of the canonical xy-plane.
pub type Point2 = [f64; 2];

/// Where a sampled edge ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum End {
    /// At a Voronoi vertex.
    Vertex(u32),
    /// At the bound sphere (the edge runs to infinity).
    Open,
}

/// One projected edge polyline with its two ends.
#[derive(Clone, Debug)]
struct Piece {
    points: Vec<Point2>,
    from: End,
    to: End,
}

/// The projected boundary of a face.
#[derive(Clone, Debug, Default)]
pub struct FaceBoundary {
    /// Closed loops, without the first point repeated at the end.
    pub loops: Vec<Vec<Point2>>,
    /// Open chains, each from one point on the bound sphere to another.
    pub chains: Vec<Vec<Point2>>,
    /// Vertices where the edges did not pair up (an inconsistent diagram); each such place left
    /// a chain or loop ended early.
    pub defects: usize,
}

/// Samples the edges of face `f` with `sample` (edge index to world polyline, see
/// [`super::edge_polyline`]), projects them with `sheet` and chains them.
pub fn face_boundary(
    d: &Diagram,
    f: usize,
    sheet: &BisectorSheet,
    sample: impl Fn(usize) -> Vec<[f64; 3]>,
) -> FaceBoundary {
    let mut boundary = FaceBoundary::default();
    let mut pieces = Vec::new();
    for &e in d.face_edges(f) {
        let edge = &d.edges()[e as usize];
        let mut points: Vec<Point2> = sample(e as usize).iter().map(|&p| sheet.project(p)).collect();
        if d.edge_kind(e as usize) == EdgeKind::Closed {
            if points.len() > 1 && points.first() == points.last() {
                points.pop();
            }
            if points.len() >= 3 {
                boundary.loops.push(points);
            }
            continue;
        }
        let end_of = |v: u32| if v == NONE { End::Open } else { End::Vertex(v) };
        pieces.push(Piece {
            points,
            from: end_of(edge.start),
            to: end_of(edge.end),
        });
    }
    chain_pieces(pieces, &mut boundary);
    boundary
}

/// Joins pieces at shared vertices: first the chains from open ends, then the loops.
fn chain_pieces(pieces: Vec<Piece>, boundary: &mut FaceBoundary) {
    let mut at_vertex: HashMap<u32, Vec<usize>> = HashMap::new();
    for (k, p) in pieces.iter().enumerate() {
        for end in [p.from, p.to] {
            if let End::Vertex(v) = end {
                at_vertex.entry(v).or_default().push(k);
            }
        }
    }
    let mut used = vec![false; pieces.len()];
    let mut walker = Walker {
        pieces: &pieces,
        at_vertex: &at_vertex,
        used: &mut used,
    };
    for (k, piece) in pieces.iter().enumerate() {
        let start = if piece.from == End::Open {
            Some(false)
        } else if piece.to == End::Open {
            Some(true)
        } else {
            None
        };
        if let (Some(reversed), false) = (start, walker.used[k]) {
            let (points, complete) = walker.walk(k, reversed);
            boundary.defects += usize::from(!complete);
            boundary.chains.push(points);
        }
    }
    for k in 0..pieces.len() {
        if !walker.used[k] {
            let (mut points, complete) = walker.walk(k, false);
            boundary.defects += usize::from(!complete);
            if points.len() > 1 && points.first() == points.last() {
                points.pop();
            }
            if points.len() >= 3 {
                boundary.loops.push(points);
            }
        }
    }
}

/// Follows unused pieces from one to the next through their shared vertices.
struct Walker<'a> {
    pieces: &'a [Piece],
    at_vertex: &'a HashMap<u32, Vec<usize>>,
    used: &'a mut [bool],
}

impl Walker<'_> {
    /// Walks from piece `first` (traversed backwards when `reversed`) until an open end, the
    /// starting vertex again, or a vertex with no unused piece left. Returns the points and
    /// whether the walk ended properly (open end, or back at its start).
    fn walk(&mut self, first: usize, reversed: bool) -> (Vec<Point2>, bool) {
        let origin = self.oriented_ends(first, reversed).0;
        let mut points = Vec::new();
        let (mut k, mut rev) = (first, reversed);
        loop {
            self.used[k] = true;
            append(&mut points, &self.pieces[k].points, rev);
            let end = self.oriented_ends(k, rev).1;
            let End::Vertex(v) = end else {
                return (points, true);
            };
            if end == origin {
                return (points, true);
            }
            match self.next_piece(v) {
                Some((next, next_rev)) => (k, rev) = (next, next_rev),
                None => return (points, false),
            }
        }
    }

    fn oriented_ends(&self, k: usize, reversed: bool) -> (End, End) {
        let p = &self.pieces[k];
        if reversed {
            (p.to, p.from)
        } else {
            (p.from, p.to)
        }
    }

    /// An unused piece at vertex `v`, oriented to leave `v`.
    fn next_piece(&self, v: u32) -> Option<(usize, bool)> {
        let candidates = self.at_vertex.get(&v)?;
        let k = *candidates.iter().find(|&&k| !self.used[k])?;
        Some((k, self.pieces[k].from != End::Vertex(v)))
    }
}

/// Appends `piece` (backwards when `reversed`) to `points`, without repeating the shared joint.
fn append(points: &mut Vec<Point2>, piece: &[Point2], reversed: bool) {
    let ordered: Box<dyn Iterator<Item = &Point2>> = if reversed {
        Box::new(piece.iter().rev())
    } else {
        Box::new(piece.iter())
    };
    for &p in ordered {
        if points.last() != Some(&p) {
            points.push(p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piece(points: &[Point2], from: End, to: End) -> Piece {
        Piece {
            points: points.to_vec(),
            from,
            to,
        }
    }

    #[test]
    fn segments_close_a_loop_in_any_orientation() {
        let v = End::Vertex;
        let pieces = vec![
            piece(&[[0.0, 0.0], [1.0, 0.0]], v(0), v(1)),
            piece(&[[0.0, 1.0], [1.0, 0.0]], v(2), v(1)),
            piece(&[[0.0, 1.0], [0.0, 0.0]], v(2), v(0)),
        ];
        let mut b = FaceBoundary::default();
        chain_pieces(pieces, &mut b);
        assert_eq!(b.defects, 0);
        assert!(b.chains.is_empty());
        assert_eq!(b.loops, vec![vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]]);
    }

    #[test]
    fn rays_make_an_open_chain() {
        let v = End::Vertex;
        let pieces = vec![
            piece(&[[0.0, 0.0], [5.0, 0.0]], v(0), End::Open),
            piece(&[[1.0, 1.0], [0.0, 0.0]], v(1), v(0)),
            piece(&[[1.0, 1.0], [1.0, 5.0]], v(1), End::Open),
        ];
        let mut b = FaceBoundary::default();
        chain_pieces(pieces, &mut b);
        assert_eq!(b.defects, 0);
        assert_eq!(b.chains, vec![vec![[5.0, 0.0], [0.0, 0.0], [1.0, 1.0], [1.0, 5.0]]]);
    }

    #[test]
    fn an_unpaired_vertex_is_a_defect() {
        let v = End::Vertex;
        let pieces = vec![
            piece(&[[0.0, 0.0], [1.0, 0.0]], v(0), v(1)),
            piece(&[[1.0, 0.0], [0.0, 1.0]], v(1), v(2)),
        ];
        let mut b = FaceBoundary::default();
        chain_pieces(pieces, &mut b);
        assert_eq!(b.defects, 1);
    }
}
