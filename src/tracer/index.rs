//! The vertex index (the paper's VIDIC): vertex ids by their four balls and sphere label.
//!
//! An open-addressing table of bare vertex ids, whose keys are read from the vertex array
//! itself: 4 bytes per slot instead of the 24 of a `HashMap<([u32; 4], u8), u32>` entry, which
//! held about a tenth of the build's peak memory. Only lookups and inserts are needed; the
//! table's order never shows in the output.
//!
//! In each slot, the bits above those the ids need hold a tag, some low bits of its key's hash
//! (8 at 10⁶ balls, 12 at 10⁵): a probe reads the vertex array (tens of MB, one cache and TLB
//! miss per read) only when the tag matches, instead of at every occupied slot it passes
//! (about three times per lookup at 1e5 balls). Kept in an array of bytes beside the slots,
//! the tags cost a byte a slot and a second cache miss per lookup at 10⁶ balls.
//!
//! The table is made at the size the expected vertex count needs and grows only beyond it; its
//! length need not be a power of two. Doubling from a small table ended, at 6.5 million
//! vertices (1e6 balls), one step past the 3/4 load, at 16.8 million slots: 84 of the build's
//! 1,240 bytes per ball.
//!
//! A key's probe starts at the share of the table its lowest ball has (balls are numbered along
//! a Morton curve, so neighbours have near numbers), plus a hash of the key within that share:
//! the tracer works on one neighbourhood at a time, and the slots its lookups read are then a
//! few cache lines that it has just read, instead of one miss per lookup across the table.

use crate::diagram::Vertex;

const EMPTY: u32 = u32::MAX;
/// Smallest table, in slots.
const MIN_SLOTS: usize = 64;

/// Where a key that is not in the index goes, with its tag.
pub(super) struct Vacancy {
    slot: usize,
    tag: u32,
}

#[derive(Default)]
pub(super) struct VertexIndex {
    /// Vertex ids in the low `id_bits` bits and their keys' tags above, or EMPTY.
    slots: Vec<u32>,
    /// Bits that hold every id below the table's length (ids stay below 3/4 of it).
    id_bits: u32,
    len: usize,
    /// The number of balls whose numbers the keys hold, or 0 when unknown (then a probe starts
    /// where the hash alone says).
    balls: usize,
    /// Slots per ball: the table's length over `balls`.
    slots_per_ball: f64,
}

impl VertexIndex {
    /// An index that holds `vertices` vertices without growing, of keys whose ball numbers are
    /// below `balls` and follow a space-filling order.
    pub fn with_capacity(vertices: usize, balls: usize) -> VertexIndex {
        let mut index = VertexIndex { balls, ..VertexIndex::default() };
        index.resize(slots_for(vertices), &[], &[]);
        index
    }

    /// The id of the vertex with these balls and label, or else records `new_id` for it (the
    /// caller then pushes that vertex, so that `vertices[new_id]` has this key).
    #[cfg(test)]
    pub fn find_or_insert(
        &mut self,
        balls: [u32; 4],
        label: u32,
        vertices: &[Vertex],
        spheres: &[u8],
        new_id: u32,
    ) -> Option<u32> {
        match self.lookup(balls, label, vertices, spheres, new_id) {
            Ok(id) => Some(id),
            Err(vacancy) => {
                self.fill(vacancy, new_id);
                None
            }
        }
    }

    /// The id of the vertex with these balls and label, or else the slot where `new_id` would
    /// go ([`VertexIndex::fill`]), valid until the next insertion: the caller may check the new
    /// vertex first.
    pub fn lookup(
        &mut self,
        balls: [u32; 4],
        label: u32,
        vertices: &[Vertex],
        spheres: &[u8],
        new_id: u32,
    ) -> Result<u32, Vacancy> {
        // Grow before probing, so the slot found is the one the new id goes to. Linear probing
        // stays short up to a load of 3/4.
        if 4 * (self.len + 1) > 3 * self.slots.len() {
            self.resize((2 * self.slots.len()).max(MIN_SLOTS), vertices, spheres);
        }
        // Ids are the vertices' numbers, below the count the table grows with; a larger one
        // would spill into the tag, so the table grows for it (never, as called).
        while new_id >= self.id_mask() {
            self.resize(2 * self.slots.len(), vertices, spheres);
        }
        self.probe(balls, label, vertices, spheres).map_err(|(slot, tag)| Vacancy { slot, tag })
    }

    /// Records `id` in the slot [`VertexIndex::lookup`] found for it.
    pub fn fill(&mut self, vacancy: Vacancy, id: u32) {
        self.slots[vacancy.slot] = id | vacancy.tag;
        self.len += 1;
    }

    /// The id of the vertex with these balls and label, if there is one.
    pub fn find(&self, balls: [u32; 4], label: u32, vertices: &[Vertex], spheres: &[u8]) -> Option<u32> {
        if self.slots.is_empty() {
            return None;
        }
        self.probe(balls, label, vertices, spheres).ok()
    }

    /// Linear probing for the key: the id found, or the empty slot where the probe ended with
    /// the key's tag (in place above the id bits). The table must not be empty.
    #[inline]
    fn probe(&self, balls: [u32; 4], label: u32, vertices: &[Vertex], spheres: &[u8]) -> Result<u32, (usize, u32)> {
        let h = hash(balls, label);
        let mask = self.id_mask();
        let (mut i, tag) = (self.start(h, balls), tag_of(h, self.id_bits));
        loop {
            match self.slots[i] {
                EMPTY => return Err((i, tag)),
                slot if slot & !mask == tag => {
                    let id = slot & mask;
                    if vertices[id as usize].balls == balls && u32::from(spheres[id as usize]) == label {
                        return Ok(id);
                    }
                }
                _ => {}
            }
            i = next(i, self.slots.len());
        }
    }

    /// Where the probe for a key of hash `h` starts: in the share of the table of the key's
    /// lowest ball, at the fraction of it the hash's high bits give (the hash alone when the
    /// ball count is unknown).
    #[inline]
    fn start(&self, h: usize, balls: [u32; 4]) -> usize {
        if self.balls == 0 {
            return slot_of(h, self.slots.len());
        }
        let lowest = balls.into_iter().min().unwrap_or(0) as f64;
        let within = (h as u64 >> 32) as f64 / 4_294_967_296.0;
        (((lowest + within) * self.slots_per_ball) as usize).min(self.slots.len() - 1)
    }

    /// The low `id_bits` bits, which hold a slot's id.
    #[inline]
    fn id_mask(&self) -> u32 {
        ((1u64 << self.id_bits) - 1) as u32
    }

    /// Moves the entries to a table of `size` slots (the old one is freed first: its ids are
    /// all that is needed, and the keys are in `vertices`).
    fn resize(&mut self, size: usize, vertices: &[Vertex], spheres: &[u8]) {
        let old_mask = self.id_mask();
        let old = std::mem::replace(&mut self.slots, vec![EMPTY; size]);
        self.id_bits = id_bits_for(size);
        self.slots_per_ball = if self.balls > 0 { size as f64 / self.balls as f64 } else { 0.0 };
        for id in old.into_iter().filter(|&slot| slot != EMPTY).map(|slot| slot & old_mask) {
            let key = vertices[id as usize].balls;
            let h = hash(key, u32::from(spheres[id as usize]));
            let mut i = self.start(h, key);
            while self.slots[i] != EMPTY {
                i = next(i, size);
            }
            self.slots[i] = id | tag_of(h, self.id_bits);
        }
    }
}

/// The bits that hold every id below `size`, the table's length: then an id and the largest
/// tag never make EMPTY, as ids stay below 3/4 of the length. (A table of 2³² slots or more
/// leaves no bits to tags, and every occupied slot is compared, as without them.)
fn id_bits_for(size: usize) -> u32 {
    (usize::BITS - size.saturating_sub(1).leading_zeros()).clamp(1, 32)
}

/// A multiplicative (Fx-style) hash of the key, folded so that the low bits used for the slot
/// depend on every word.
fn hash(balls: [u32; 4], label: u32) -> usize {
    const K: u64 = 0x517c_c1b7_2722_0a95;
    let mut h = 0u64;
    for w in balls.into_iter().chain([label]) {
        h = (h.rotate_left(5) ^ w as u64).wrapping_mul(K);
    }
    (h ^ (h >> 29) ^ (h >> 47)) as usize
}

/// Slots that hold `vertices` entries at no more than the 3/4 load the probes stay short at.
fn slots_for(vertices: usize) -> usize {
    (vertices + vertices / 3 + 1).max(MIN_SLOTS)
}

/// The slot where the probe for hash `h` starts, in a table of `len` slots: the high bits of
/// the hash scaled to the length (Lemire's multiply-shift), which needs no power of two.
#[inline]
fn slot_of(h: usize, len: usize) -> usize {
    ((h as u64 as u128 * len as u128) >> 64) as usize
}

/// The slot after `i`, wrapping around.
#[inline]
fn next(i: usize, len: usize) -> usize {
    if i + 1 == len {
        0
    } else {
        i + 1
    }
}

/// The tag of hash `h` in a slot whose ids take `id_bits` bits: its lowest bits, which the slot
/// index (from the high bits) barely depends on, shifted above the id.
#[inline]
fn tag_of(h: usize, id_bits: u32) -> u32 {
    ((h as u64) << id_bits) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(balls: [u32; 4]) -> Vertex {
        Vertex { balls, center: [0.0; 3], radius: 0.0 }
    }

    #[test]
    fn finds_what_it_inserted_and_only_that() {
        finds_what_it_inserted_in(VertexIndex::default());
    }

    /// With the ball count known, probes start by the lowest ball (here up to 714 of 8,000
    /// balls, so that every key crowds into the table's first tenth and the runs grow long).
    #[test]
    fn finds_what_it_inserted_when_starting_by_the_lowest_ball() {
        finds_what_it_inserted_in(VertexIndex::with_capacity(100, 8000));
    }

    fn finds_what_it_inserted_in(mut index: VertexIndex) {
        let (mut vertices, mut spheres) = (Vec::new(), Vec::new());
        for k in 0..5000u32 {
            let key = [k / 7, k / 7 + 1, k % 7 + 1000, 5000 + k / 2];
            let label = k % 2;
            assert_eq!(index.find_or_insert(key, label, &vertices, &spheres, k), None);
            vertices.push(vertex(key));
            spheres.push(label as u8);
        }
        for (k, (v, &s)) in vertices.iter().zip(&spheres).enumerate() {
            assert_eq!(index.find_or_insert(v.balls, u32::from(s), &vertices, &spheres, NEW), Some(k as u32));
        }
        assert_eq!(index.len, vertices.len());
        for (k, (v, &s)) in vertices.iter().zip(&spheres).enumerate() {
            assert_eq!(index.find(v.balls, u32::from(s), &vertices, &spheres), Some(k as u32));
            assert_eq!(index.find(v.balls, u32::from(s) + 2, &vertices, &spheres), None);
        }
    }

    #[test]
    fn ids_and_tags_share_a_slot_without_making_it_empty() {
        assert_eq!(id_bits_for(64), 6);
        assert_eq!(id_bits_for(65), 7);
        assert_eq!(id_bits_for(9_333_334), 24);
        // A table of 64 slots holds ids below 48: with the largest tag, never EMPTY.
        assert_ne!(47 | tag_of(usize::MAX, id_bits_for(64)), EMPTY);
        assert_eq!(tag_of(usize::MAX, 32), 0);
        // An id too large for the table's id bits makes it grow instead.
        let mut index = VertexIndex::with_capacity(10, 0);
        let mut vertices: Vec<Vertex> = (0..200u32).map(|k| vertex([k, k + 1, k + 2, k + 3])).collect();
        let mut spheres = vec![0u8; 200];
        let key = [7, 8, 9, 1000];
        assert_eq!(index.find_or_insert(key, 1, &vertices, &spheres, 200), None);
        vertices.push(vertex(key));
        spheres.push(1);
        assert!(index.slots.len() > 200);
        assert_eq!(index.find(key, 1, &vertices, &spheres), Some(200));
    }

    const NEW: u32 = 999_999;
}
