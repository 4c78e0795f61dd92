//! Hull triangles: the directions in which three balls tie for the largest support value.
//!
//! Far along an unbounded Voronoi edge of gates (a, b, c), the empty tangent spheres tend to the
//! half-space beyond a plane tangent to a, b and c with every ball behind it, so each unbounded
//! edge end is one *hull triangle*: a unit direction n with h_a = h_b = h_c = max_k h_k, where
//! h_k(n) = c_k·n + r_k is the support value. A Ray edge has one such end, a Line edge two.
//!
//! The dominance regions {n : h_i(n) maximal} tile the sphere of directions; the hull triangles
//! are the vertices of that spherical diagram and the pairs tying for the maximum are its arcs
//! (each on the circle h_x = h_y of its pair). We gift-wrap the diagram: a step follows one arc
//! from a known vertex to the first ball that catches up, one scan of all balls per step. The
//! balls are kept in Morton order in blocks and groups of blocks with bounding spheres, and a
//! scan skips every block that provably cannot catch up before the best candidate so far (in
//! practice all but those near the two supporting planes), so a step costs far less than n.
//!
//! The spherical diagram need not be connected: a big ball with small balls poking out of it on
//! opposite sides has a region with two holes, and no arc joins the two clusters. So every
//! boundary cycle β of a found region (ball i) is probed: the open cap D_ik where a ball k beats i
//! never meets β (i is maximal on β), so D_ik lies wholly inside the disk S(β) on i's side of β
//! or wholly outside it. A component missing from the inside of S(β) sits in such a cap, and the
//! cap's centre (c_k − c_i)/|c_k − c_i| is then inside S(β); we seed a new wrap there. A cap
//! larger than S(β) (area by Gauss–Bonnet) cannot fit, which rules out almost every k cheaply.
//! Components nested inside components inside S(β) are found the same way, one level at a time;
//! seeds that land in an already known component merely cost one scan.

// `wrap` runs the gift wrap over a `ball_set`, one `scan` per step along the tie `circle`s, and
// probes inside the boundary `cycle`s of the regions found for components not yet found.
mod ball_set;
mod circle;
mod cycle;
mod scan;
#[cfg(test)]
mod tests;
mod wrap;

use glam::DVec3;

use crate::Ball;
use ball_set::BallSet;
use wrap::Wrap;

/// A direction where three balls tie for the largest support value c·n + r.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct HullTriangle {
    /// Indices into the caller's ball slice, ascending.
    pub balls: [u32; 3],
    /// Unit normal of the plane tangent to the three balls with every visible ball behind it.
    pub normal: DVec3,
    /// Whether another ball touches that plane too, within the wrap's tolerance: degenerate
    /// input, where the three are one choice among the tied balls that need not end any edge.
    pub tied: bool,
}

/// All hull triangles of the visible balls (`visible`: indices into `balls` of the balls that take
/// part; others and repeats are ignored). No visible ball may contain another (remove hidden
/// balls first). Sorted by balls, then by normal.
///
/// Every triangle returned is a genuine tie with no visible ball more than 1e-9 of the input's
/// size in front of its plane (checked); a near duplicate of one of its balls can be in front
/// of it by less (`NearDuplicates::without_shadowed` removes those). Degenerate input, four or more balls tangent to one
/// supporting plane, yields several triangles with that plane's normal (triples of those balls
/// the wrap happens to meet; a cube of equal balls gives 4 per face), and there completeness is
/// not guaranteed. The work is capped at 8·n + 64 steps (triangle expansions plus seeds); past
/// the cap the triangles found so far are returned.
pub(crate) fn hull_triangles(balls: &[Ball], visible: &[u32]) -> Vec<HullTriangle> {
    let set = BallSet::new(balls, visible);
    if set.len() < 3 {
        return Vec::new();
    }
    let mut wrap = Wrap::new(&set);
    wrap.run();
    let mut out: Vec<HullTriangle> = wrap
        .tris
        .iter()
        .map(|t| {
            let mut balls = t.balls.map(|k| set.ids[k]);
            balls.sort_unstable(); // local order is spatial, not the caller's
            let level = set.h(t.balls[0], t.normal) - set.tol;
            HullTriangle { balls, normal: t.normal, tied: set.any_other_at_least(t.normal, level, t.balls) }
        })
        .collect();
    out.sort_by(|p, q| {
        let key = |t: &HullTriangle| t.normal.to_array();
        p.balls.cmp(&q.balls).then_with(|| {
            key(p).iter().zip(key(q)).fold(std::cmp::Ordering::Equal, |acc, (a, b)| acc.then(a.total_cmp(&b)))
        })
    });
    out
}

/// No index (an unknown triangle or ball).
const NO: usize = usize::MAX;
