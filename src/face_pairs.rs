//! The ball pairs known to share a traced face, as the missing-faces pass asks about them: is a
//! pair known, and which balls are a ball's face neighbours.
//!
//! The set holds close to a million pairs at 1e5 balls and is filled from every traced edge
//! (three pairs each), so its hash is a cheap multiply-and-fold over the pair packed in a `u64`
//! instead of the default SipHash (which took about a third of the pass). Nothing iterates the
//! set where order could show in the output: the neighbour lists built from it are only scanned
//! for any ball with a property.

use crate::assemble::Traced;
use crate::flat::Flat;
use std::collections::HashSet;
use std::hash::{BuildHasherDefault, Hasher};

#[derive(Default)]
pub(crate) struct FacePairs {
    /// Pairs (a, b), a < b, as `a << 32 | b`.
    set: HashSet<u64, BuildHasherDefault<PairHasher>>,
    /// The traced edges already noted: the edge list only grows.
    edges_seen: usize,
}

impl FacePairs {
    /// Adds the ball pairs of the faces traced so far: those of the edges not noted yet, and of
    /// every vertex-less edge and edge-less face (few).
    pub fn note(&mut self, traced: &Traced) {
        let new_edges = traced.edges[self.edges_seen..].iter().map(|e| e.gates);
        for [a, b, c] in new_edges.chain(traced.vertexless.keys().copied()) {
            self.set.extend([key(a, b), key(a, c), key(b, c)]);
        }
        self.set.extend(traced.edgeless_faces.iter().map(|&[a, b]| key(a, b)));
        self.edges_seen = traced.edges.len();
    }

    /// Whether a < b share a face noted so far.
    pub fn contains(&self, a: u32, b: u32) -> bool {
        self.set.contains(&key(a, b))
    }

    /// For each of the `n` balls, the balls it shares a noted face with, among those `keep`
    /// accepts (in no particular order).
    pub fn neighbours(&self, n: usize, keep: impl Fn(u32) -> bool) -> Flat {
        Flat::file(n, || {
            self.set
                .iter()
                .map(|&k| ((k >> 32) as u32, k as u32))
                .flat_map(|(a, b)| [(a, b), (b, a)])
                .filter(|&(_, other)| keep(other))
        })
    }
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
    use crate::diagram::{Edge, EdgeKind};

    #[test]
    fn knows_the_pairs_of_edges_vertexless_edges_and_edgeless_faces() {
        let mut traced = Traced::default();
        traced.edges.push(Edge { gates: [1, 4, 9], start: 0, end: 0, kind: EdgeKind::Segment });
        traced.vertexless.insert([2, 3, 5], true);
        traced.edgeless_faces.insert([6, 7]);
        let mut pairs = FacePairs::default();
        pairs.note(&traced);
        for [a, b] in [[1, 4], [1, 9], [4, 9], [2, 3], [2, 5], [3, 5], [6, 7]] {
            assert!(pairs.contains(a, b), "{a} {b}");
        }
        assert!(!pairs.contains(1, 2) && !pairs.contains(5, 6));
        traced.edges.push(Edge { gates: [0, 1, 2], start: 0, end: 0, kind: EdgeKind::Segment });
        pairs.note(&traced);
        assert!(pairs.contains(0, 1) && pairs.contains(1, 2));
        let near = pairs.neighbours(10, |k| k != 9);
        let mut of_one = near.of(1).to_vec();
        of_one.sort();
        assert_eq!(of_one, [0, 2, 4]);
        assert_eq!(near.of(9).len(), 2);
        assert!(near.of(8).is_empty());
    }
}
