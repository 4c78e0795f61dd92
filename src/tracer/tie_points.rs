//! One centre and radius for the vertices at one exact point.
//!
//! The vertices of a tie (README, "Exact ties") are one sphere, and so are the two spheres a
//! double sphere parts into, but each vertex's centre is solved from its own four balls (again
//! in input order, `spatial_order.rs`), and rounding leaves them a few units in the last place
//! apart: on 580 sets of 18 grid balls, 763 of the 2,347 edges between vertices within 10⁻⁹ of
//! each other had ends that differed. The diagram says they lie at one point: whoever groups a
//! tie's vertices by their centre relies on that, and so does the geometry, which takes an edge
//! between two vertices at one point for the arc of length zero unless it runs round
//! ([`crate::Diagram::runs_round`]); between ends an ulp apart on a closed trisector it drew
//! the whole turn. The tracer lists the edges whose ends are one sphere
//! ([`Tracer::note_tie_points`]); once the vertices have their final numbers, every group joined
//! by such edges takes the centre and radius of its first vertex ([`share_tie_points`]).

use super::Tracer;
use crate::diagram::Vertex;
use crate::far::emptiness_tolerance;
use glam::DVec3;
use std::collections::HashMap;

impl Tracer<'_, '_> {
    /// Lists in `traced.tie_points` the edges whose two ends are one exact sphere
    /// ([`Tracer::at_one_point`]).
    pub(super) fn note_tie_points(&mut self) {
        let edges = &self.traced.edges;
        let joined = edges.iter().filter(|e| e.end != crate::NONE && e.start != e.end && self.at_one_point(e.start, e.end));
        self.traced.tie_points = joined.map(|e| [e.start, e.end]).collect();
    }

    /// Whether vertices `a` and `b`, joined by an edge, are one exact sphere: both spheres a
    /// double sphere parts into (the same four balls), or `b`'s fourth ball is exactly on `a`'s
    /// sphere and `a`'s on `b`'s (`ties.rs` recorded which balls touch each vertex's sphere).
    /// The centres must also be within the tie band of each other: a ball on `a`'s sphere that
    /// the edge passed can end it at the other sphere of `b`'s balls, far off.
    fn at_one_point(&self, a: u32, b: u32) -> bool {
        // Nearly every vertex is neither tied nor parted: two bits answer for it.
        if !(self.has_near(a) || self.is_parted(a)) {
            return false;
        }
        let (va, vb) = (&self.traced.vertices[a as usize], &self.traced.vertices[b as usize]);
        let same_balls = va.balls == vb.balls;
        let parted = same_balls && self.is_parted(a) && self.is_parted(b);
        let tied = !same_balls && self.touches(a, fourth_of(va.balls, vb.balls)) && self.touches(b, fourth_of(vb.balls, va.balls));
        if !parted && !tied {
            return false;
        }
        let band = emptiness_tolerance(DVec3::from_array(va.center).extend(va.radius), self.extent);
        (DVec3::from_array(va.center) - DVec3::from_array(vb.center)).length() <= band && (va.radius - vb.radius).abs() <= band
    }

    /// Whether ball `x` touches the sphere of vertex `v` exactly, as its ties record.
    fn touches(&self, v: u32, x: Option<u32>) -> bool {
        let Some(x) = x else { return false };
        self.has_near(v) && self.ties.get(&v).is_some_and(|tied| tied.contains(&x))
    }
}

/// Gives each group of `vertices` joined by the pairs of `tie_points` (transitively) the centre
/// and radius of its first vertex.
pub(crate) fn share_tie_points(vertices: &mut [Vertex], tie_points: &[[u32; 2]]) {
    let mut first_of: HashMap<u32, u32> = HashMap::new();
    for &[a, b] in tie_points {
        let (a, b) = (first_in_group(&first_of, a), first_in_group(&first_of, b));
        if a != b {
            first_of.insert(a.max(b), a.min(b));
        }
    }
    for &v in first_of.keys() {
        let first = vertices[first_in_group(&first_of, v) as usize];
        let vertex = &mut vertices[v as usize];
        (vertex.center, vertex.radius) = (first.center, first.radius);
    }
}

/// The ball of `other` that is not among `own`: the fourth ball of the vertex at the far end of
/// an edge, whose gates are the three balls both share.
fn fourth_of(own: [u32; 4], other: [u32; 4]) -> Option<u32> {
    let mut outside = other.iter().copied().filter(|b| !own.contains(b));
    let x = outside.next()?;
    outside.next().is_none().then_some(x)
}

/// The first vertex of the group of `v` (`v` itself when it has not been joined): each joined
/// vertex points to a smaller one.
fn first_in_group(first_of: &HashMap<u32, u32>, mut v: u32) -> u32 {
    while let Some(&up) = first_of.get(&v) {
        v = up;
    }
    v
}
