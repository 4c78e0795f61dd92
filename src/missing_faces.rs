//! A last look for faces that no traced edge bounds: pairs of nearby balls whose bisector point
//! on the segment between their centres is free, yet that share no face.
//!
//! A vertex-less closed edge can bound a face whose two balls have no other face in common, and
//! neither those balls (they have faces) nor their pair (not yet known as neighbours) is probed
//! by the earlier phases. The point of the centre segment equidistant from the two balls, when
//! no other ball is as close, lies on their face; a walk from it finds an edge of that face.

use crate::face_pairs::FacePairs;
use crate::far::{intruder_among, no_ball_reaches_into};
use crate::flat::Flat;
use crate::near_pairs::for_each_near_pair;
use crate::search::Scene;
use deep::{reaches_deep_into, Around, Depth};
use glam::DVec4;

mod deep;

/// The pairs (a, b) of balls within `2 r_max` of touching, not in `known`, whose bisector point
/// on the centre segment is free (no third ball reaches into its sphere), with that point; by
/// a, then b in the grid's order (the order of the walks from them, which shows in the output).
///
/// Almost every candidate pair is rejected, nearly always by a face neighbour of a: the segment
/// from a's centre to the point leaves a's region (star-shaped from its centre) through a face
/// (a, k), and by the triangle inequality k is at least as close to the point as a. So the face
/// neighbours of a and b are tried before the grid search. The candidates come from a cell
/// list (`near_pairs.rs`), a few more than needed; the few free ones are then kept and ordered
/// by the grid's own search around a, which decides which pairs count.
pub(crate) fn free_unknown_pairs(scene: &Scene, known: &FacePairs) -> Vec<(u32, u32, DVec4)> {
    let n = scene.events.len();
    let neighbours = known.neighbours();
    debug_assert!(neighbours.items.iter().all(|&k| scene.visible.binary_search(&k).is_ok()));
    // neighbour_of[k] == a while the pairs of a are looked at and k is a face neighbour of a.
    let mut neighbour_of = vec![u32::MAX; n];
    let mut stamped = u32::MAX;
    let mut around = Around::default();
    let depth = Depth::of(scene);
    // The last ball that rejected a pair: the next pairs are near it, and it often rejects them.
    let mut last = None;
    let mut free = Vec::new();
    for_each_near_pair(scene, |a, b| {
        if a != stamped {
            neighbours.of(a as usize).iter().for_each(|&k| neighbour_of[k as usize] = a);
            around.fill(scene, neighbours.of(a as usize));
            stamped = a;
        }
        if neighbour_of[b as usize] == a {
            return;
        }
        let (a, b) = (a.min(b), a.max(b));
        if let Some(y) = free_bisector_point(scene, a, b, neighbours, (&around, &depth), &mut last) {
            free.push((a, b, y));
        }
    });
    in_grid_order(scene, free, neighbours, &mut neighbour_of)
}

/// The bisector point of a < b, if no third ball reaches into its sphere. The balls most likely
/// to are tried first, by the quick test (`deep.rs`): `last` (the one that rejected the
/// previous pair, updated here), then the face neighbours in `around` (those of a or b, neither
/// of which is among them); then, by the full test, the face neighbours of a and b. A ball that
/// one of these tests finds would stop the grid search too, so the answer is the grid search's.
fn free_bisector_point(
    scene: &Scene,
    a: u32,
    b: u32,
    neighbours: &Flat,
    (around, depth): (&Around, &Depth),
    last: &mut Option<u32>,
) -> Option<DVec4> {
    let ea = scene.events[a as usize];
    let y = bisector_point(ea, scene.events[b as usize])?;
    let depth = depth.at(y);
    let last_again = last.filter(|&k| k != a && k != b && reaches_deep_into(scene.events[k as usize], y, depth));
    if let Some(k) = last_again.or_else(|| around.deep_intruder(y, depth)) {
        *last = Some(k);
        return None;
    }
    let tolerance = 1e-12 * (y.w.abs() + (y.truncate() - ea.truncate()).length());
    let hints = last.iter().chain(neighbours.of(a as usize)).chain(neighbours.of(b as usize)).copied();
    if let Some(k) = intruder_among(scene, &[a, b], y, -tolerance, hints) {
        *last = Some(k);
        return None;
    }
    no_ball_reaches_into(scene, &[a, b], y, -tolerance).then_some(y)
}

/// The free pairs that the grid search around a finds (b > a, within reach, not a face
/// neighbour), by a, then b in that search's order.
fn in_grid_order(
    scene: &Scene,
    mut free: Vec<(u32, u32, DVec4)>,
    neighbours: &Flat,
    neighbour_of: &mut [u32],
) -> Vec<(u32, u32, DVec4)> {
    free.sort_unstable_by_key(|&(a, b, _)| (a, b));
    let mut out = Vec::with_capacity(free.len());
    for group in free.chunk_by(|p, q| p.0 == q.0) {
        let a = group[0].0;
        neighbours.of(a as usize).iter().for_each(|&k| neighbour_of[k as usize] = a);
        // The balls within r_a + r_b + 2 r_max of a, in the grid's order; few groups get here.
        let unknown = scene.balls_near(a).into_iter().filter(|&k| k > a && neighbour_of[k as usize] != a);
        for b in unknown {
            if let Ok(i) = group.binary_search_by_key(&b, |p| p.1) {
                out.push(group[i]);
            }
        }
    }
    out
}

/// The event on the segment from a's centre to b's where the two distances are equal.
fn bisector_point(ea: DVec4, eb: DVec4) -> Option<DVec4> {
    let (ca, cb) = (ea.truncate(), eb.truncate());
    let d = (cb - ca).length();
    let (ra, rb) = (-ea.w, -eb.w);
    if !(d > (ra - rb).abs()) {
        return None; // one contains the other: hidden, never both visible; kept for safety
    }
    let s = (d + ra - rb) / 2.0;
    let p = ca + (cb - ca) * (s / d);
    Some(DVec4::new(p.x, p.y, p.z, s - ra))
}
