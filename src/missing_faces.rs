//! A last look for faces that no traced edge bounds: pairs of nearby balls whose bisector point
//! on the segment between their centres is free, yet that share no face.
//!
//! A vertex-less closed edge can bound a face whose two balls have no other face in common, and
//! neither those balls (they have faces) nor their pair (not yet known as neighbours) is probed
//! by the earlier phases. The point of the centre segment equidistant from the two balls, when
//! no other ball is as close, lies on their face; a walk from it finds an edge of that face.

use crate::face_pairs::FacePairs;
use crate::far::no_ball_reaches_into_hinted;
use crate::grid::Visitor;
use crate::search::Scene;
use glam::DVec4;

/// The pairs (a, b) of balls within `2 r_max` of touching, not in `known`, whose bisector point
/// on the centre segment is free (no third ball reaches into its sphere), with that point; by
/// a, then b in the grid's order.
///
/// Almost every candidate pair is rejected, nearly always by a face neighbour of a: the segment
/// from a's centre to the point leaves a's region (star-shaped from its centre) through a face
/// (a, k), and by the triangle inequality k is at least as close to the point as a. So the face
/// neighbours of a and b are tried before the grid search.
pub(crate) fn free_unknown_pairs(scene: &Scene, known: &FacePairs) -> Vec<(u32, u32, DVec4)> {
    let n = scene.events.len();
    let mut visible = vec![false; n];
    scene.visible.iter().for_each(|&k| visible[k as usize] = true);
    let neighbours = known.neighbours(n, |k| visible[k as usize]);
    // neighbour_of[k] == a while a's pairs are sought and k is a's face neighbour.
    let mut neighbour_of = vec![u32::MAX; n];
    let mut candidates = Vec::new();
    let mut out = Vec::new();
    for &a in &scene.visible {
        neighbours.of(a as usize).iter().for_each(|&k| neighbour_of[k as usize] = a);
        unknown_pairs_near(scene, a, &neighbour_of, &mut candidates);
        for &b in &candidates {
            let (ea, eb) = (scene.events[a as usize], scene.events[b as usize]);
            if let Some(y) = bisector_point(ea, eb) {
                let tolerance = 1e-12 * (y.w.abs() + (y.truncate() - ea.truncate()).length());
                let hints = neighbours.of(a as usize).iter().chain(neighbours.of(b as usize)).copied();

                if no_ball_reaches_into_hinted(scene, &[a, b], y, -tolerance, hints) {
                    out.push((a, b, y));
                }
            }
        }
    }
    out
}

/// Fills `out` with the visible balls b > a whose centres are within r_a + r_b + 2 r_max of
/// a's (those that can share a face with a through a small ball between them) and that are not
/// a's face neighbours, in the grid's order.
fn unknown_pairs_near(scene: &Scene, a: u32, neighbour_of: &[u32], out: &mut Vec<u32>) {
    struct Near<'a> {
        scene: &'a Scene,
        a: u32,
        neighbour_of: &'a [u32],
        limit: f64,
        out: &'a mut Vec<u32>,
    }
    impl Visitor for Near<'_> {
        fn limit(&self) -> f64 {
            self.limit
        }
        fn visit(&mut self, k: u32) {
            if k <= self.a || self.neighbour_of[k as usize] == self.a {
                return;
            }
            let (ea, ek) = (self.scene.events[self.a as usize], self.scene.events[k as usize]);
            let reach = -ea.w - ek.w + 2.0 * self.scene.max_radius;
            if (ea.truncate() - ek.truncate()).length() <= reach {
                self.out.push(k);
            }
        }
    }
    out.clear();
    let ea = scene.events[a as usize];
    let limit = -ea.w + 3.0 * scene.max_radius;
    scene.grid.search(ea.truncate(), &mut Near { scene, a, neighbour_of, limit, out });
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
