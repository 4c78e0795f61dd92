//! The ball pairs known to share a traced face, as the missing-faces pass asks about them: is a
//! pair known, and which balls are a ball's face neighbours.
//!
//! Each ball's face neighbours are one sorted row of a flat (CSR) array, made from the larger
//! neighbours the untraced-triangle pass has already listed (`tracer/triangles.rs`), and a pair
//! is looked up by binary search in its row: 4 bytes per pair and direction. A hash set of the
//! pairs (9 bytes a slot: 94 bytes per ball at 1e5 random balls), with the neighbour lists
//! copied out of it (64), was the largest structure of the completing stage. Only the pairs noted after the rows were made go
//! to a hash set; they are few.
//!
//! Every ball in a traced pair is visible: the tracer's searches see no other balls.

use crate::assemble::Traced;
use crate::flat::Flat;
use std::collections::HashSet;
use std::hash::{BuildHasherDefault, Hasher};

pub(crate) struct FacePairs {
    /// Each ball's face neighbours, ascending.
    rows: Flat,
    /// Pairs (a, b), a < b, as `a << 32 | b`, noted after the rows were made and not in them.
    later: HashSet<u64, BuildHasherDefault<PairHasher>>,
    /// The traced edges already noted: the edge list only grows.
    edges_seen: usize,
}

impl FacePairs {
    /// The face pairs of `traced`, from `larger` (each ball's larger face neighbours, ascending,
    /// from the edges before `edges_seen` and the edge-less faces), the edges from `edges_seen`
    /// on, and every vertex-less edge and edge-less face.
    pub fn new(n: usize, larger: Flat, edges_seen: usize, traced: &Traced) -> FacePairs {
        let rows = symmetric_rows(n, larger, &extra_pairs(traced, edges_seen));
        FacePairs { rows, later: HashSet::default(), edges_seen: traced.edges.len() }
    }

    /// Adds the ball pairs of the faces traced so far: those of the edges not noted yet, and of
    /// every vertex-less edge and edge-less face (few).
    pub fn note(&mut self, traced: &Traced) {
        for (a, b) in extra_pairs(traced, self.edges_seen) {
            if !self.contains(a, b) {
                self.later.insert(key(a, b));
            }
        }
        self.edges_seen = traced.edges.len();
    }

    /// Whether a < b share a face noted so far.
    pub fn contains(&self, a: u32, b: u32) -> bool {
        self.rows.of(a as usize).binary_search(&b).is_ok() || self.later.contains(&key(a, b))
    }

    /// Each ball's face neighbours as the rows were made (those noted later are not in them),
    /// ascending.
    pub fn neighbours(&self) -> &Flat {
        &self.rows
    }
}

/// The pairs (a < b) of the edges from `first_edge` on, of the vertex-less edges and of the
/// edge-less faces, with repeats.
fn extra_pairs(traced: &Traced, first_edge: usize) -> Vec<(u32, u32)> {
    let new_edges = traced.edges[first_edge..].iter().map(|e| e.gates);
    let triples = new_edges.chain(traced.vertexless.keys().copied());
    let mut pairs: Vec<(u32, u32)> = triples.flat_map(|[a, b, c]| [(a, b), (a, c), (b, c)]).collect();
    pairs.extend(traced.edgeless_faces.iter().map(|&[a, b]| (a, b)));
    pairs
}

/// Each ball's neighbours in both directions, ascending, from its larger ones and `extra`
/// pairs (a < b). Filed ball by ball, the smaller neighbours of a come first and ascending, then
/// its larger ones: a row is sorted as made, and only rows that got extra pairs are sorted and
/// their repeats dropped.
fn symmetric_rows(n: usize, larger: Flat, extra: &[(u32, u32)]) -> Flat {
    let emit = |put: &mut dyn FnMut(u32, u32)| {
        for a in 0..n as u32 {
            for &b in larger.of(a as usize) {
                put(b, a);
                put(a, b);
            }
        }
        for &(a, b) in extra {
            put(a, b);
            put(b, a);
        }
    };
    let Flat { start, mut items } = Flat::file_from(n, emit);
    drop(larger);
    if extra.is_empty() {
        return Flat { start, items };
    }
    // Sort and deduplicate each row, moving the rows down over the dropped repeats.
    let mut out_start = Vec::with_capacity(n + 1);
    out_start.push(0u32);
    let mut write = 0;
    for a in 0..n {
        let (from, to) = (start[a] as usize, start[a + 1] as usize);
        items[from..to].sort_unstable();
        let mut last = None;
        for i in from..to {
            if last != Some(items[i]) {
                last = Some(items[i]);
                items[write] = items[i];
                write += 1;
            }
        }
        out_start.push(write as u32);
    }
    items.truncate(write);
    items.shrink_to_fit();
    Flat { start: out_start, items }
}

/// The set's key of the pair a < b (the gates of edges and faces come sorted).
fn key(a: u32, b: u32) -> u64 {
    debug_assert!(a < b);
    (a as u64) << 32 | b as u64
}

/// A hasher for `u64` keys: one multiply, then the high half (which depends on every input bit)
/// folded onto the low half, since the table takes its bucket from the low bits and its tag from
/// the top ones.
#[derive(Default)]
pub(crate) struct PairHasher(u64);

impl Hasher for PairHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }

    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0 ^ x).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }

    fn finish(&self) -> u64 {
        self.0 ^ self.0.rotate_left(32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagram::Edge;

    #[test]
    fn knows_the_pairs_of_edges_vertexless_edges_and_edgeless_faces() {
        let mut traced = Traced::default();
        traced.edges.push(Edge { gates: [1, 4, 9], start: 0, end: 0 });
        traced.edges.push(Edge { gates: [1, 4, 8], start: 0, end: 0 });
        traced.vertexless.insert([2, 3, 5], true);
        traced.edgeless_faces.insert([6, 7]);
        // The larger neighbours of the first edge and the edge-less face, as the triangle pass
        // lists them; the second edge is traced after it.
        let larger = Flat::file(10, || [(1, 4), (1, 9), (4, 9), (6, 7)].into_iter());
        let mut pairs = FacePairs::new(10, larger, 1, &traced);
        for [a, b] in [[1, 4], [1, 9], [4, 9], [2, 3], [2, 5], [3, 5], [6, 7], [1, 8], [4, 8]] {
            assert!(pairs.contains(a, b), "{a} {b}");
        }
        assert!(!pairs.contains(1, 2) && !pairs.contains(5, 6) && !pairs.contains(8, 9));
        assert_eq!(pairs.neighbours().of(1), &[4, 8, 9]);
        assert_eq!(pairs.neighbours().of(4), &[1, 8, 9]);
        assert_eq!(pairs.neighbours().of(7), &[6]);
        assert!(pairs.neighbours().of(0).is_empty());
        traced.edges.push(Edge { gates: [0, 1, 2], start: 0, end: 0 });
        pairs.note(&traced);
        assert!(pairs.contains(0, 1) && pairs.contains(1, 2) && pairs.contains(0, 2));
        assert_eq!(pairs.later.len(), 3);
        assert!(pairs.neighbours().of(0).is_empty(), "the rows stay as made");
    }
}
