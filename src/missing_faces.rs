//! A last look for faces that no traced edge bounds: pairs of nearby balls whose bisector point
//! on the segment between their centres is free, yet that share no face.
//!
//! A vertex-less closed edge can bound a face whose two balls have no other face in common, and
//! neither those balls (they have faces) nor their pair (not yet known as neighbours) is probed
//! by the earlier phases. The point of the centre segment equidistant from the two balls, when
//! no other ball is as close, lies on their face; a walk from it finds an edge of that face.

use crate::far::no_ball_reaches_into;
use crate::search::Scene;
use glam::DVec4;
use std::collections::HashSet;

/// The pairs (a, b) of balls within `2 r_max` of touching, not in `known`, whose bisector point
/// on the centre segment is free (no third ball reaches into its sphere), with that point.
pub(crate) fn free_unknown_pairs(scene: &Scene, known: &HashSet<[u32; 2]>) -> Vec<(u32, u32, DVec4)> {
    let mut out = Vec::new();
    for &a in &scene.visible {
        for b in scene.balls_near(a) {
            if b < a || known.contains(&[a, b]) {
                continue;
            }
            if let Some(y) = bisector_point(scene.events[a as usize], scene.events[b as usize]) {
                let tolerance = 1e-12 * (y.w.abs() + (y.truncate() - scene.events[a as usize].truncate()).length());
                if no_ball_reaches_into(scene, &[a, b], y, -tolerance) {
                    out.push((a, b, y));
                }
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
