//! Near-duplicate balls: twins a millionth of the scene's size apart or closer (copies moved
//! by 1e-12, as symmetry expansion or rounding makes them), and the two decisions they upset.
//!
//! Twins differ in their distance to any point, and in their support value in any direction,
//! by about their offset: far below the tolerances of the emptiness checks (`far.rs`) and of
//! the hull wrap (`infinity/`), which are made for rounding in the coordinates of the whole
//! scene. A sphere tangent to one twin then passes as empty while the other reaches in by
//! 10⁻¹⁴, and the wrap finds a hull triangle twice, once with each twin, though only the twin
//! in front is on the hull; the tracer builds on the vertex or the unbounded edge that is none.
//! Here a twin is compared with the other directly, by a difference in which only their offset
//! appears: close doubles subtract exactly, so the comparison keeps its digits.

use std::collections::HashMap;

use glam::{DVec3, DVec4};

use crate::infinity::HullTriangle;
use crate::minkowski::NEAR_DUPLICATE;
use crate::predicates;

/// The twins of every visible ball that has any (usually none), by internal ball number.
#[derive(Default)]
pub(crate) struct NearDuplicates {
    partners: HashMap<u32, Vec<u32>>,
}

impl NearDuplicates {
    /// The twins among the `visible` events, for a scene of size `scale`: a sweep over the
    /// balls sorted by x, comparing each with the few that follow within reach.
    pub fn find(events: &[DVec4], visible: &[u32], scale: f64) -> NearDuplicates {
        let reach = NEAR_DUPLICATE * scale;
        let mut by_x: Vec<(f64, u32)> = visible.iter().map(|&k| (events[k as usize].x, k)).collect();
        by_x.sort_unstable_by(|p, q| p.0.total_cmp(&q.0));
        let mut partners: HashMap<u32, Vec<u32>> = HashMap::new();
        for (i, &(x, a)) in by_x.iter().enumerate() {
            for &(_, b) in by_x[i + 1..].iter().take_while(|(xb, _)| xb - x <= reach) {
                if (events[b as usize] - events[a as usize]).length_squared() < reach * reach {
                    partners.entry(a).or_default().push(b);
                    partners.entry(b).or_default().push(a);
                }
            }
        }
        NearDuplicates { partners }
    }

    /// Whether a twin of one of the `own` balls (the balls the sphere `y` is tangent to), itself
    /// not one of them, is closer to y's centre than that ball: then it reaches into the sphere.
    /// A twin for which the rounding of y's centre leaves that open goes to `unsure` (once), for
    /// the exact test; without `unsure` it reaches in when its rounded gap says so.
    #[inline]
    pub fn reaches_into(&self, events: &[DVec4], own: &[u32], y: DVec4, unsure: Option<&mut Vec<u32>>) -> bool {
        !self.partners.is_empty() && self.twin_reaches_into(events, own, y, unsure)
    }

    /// Out of line: every emptiness check passes here, and almost no scene has a near duplicate.
    #[inline(never)]
    fn twin_reaches_into(&self, events: &[DVec4], own: &[u32], y: DVec4, mut unsure: Option<&mut Vec<u32>>) -> bool {
        for &j in own {
            for &k in self.twins_of(j).iter().filter(|k| !own.contains(k)) {
                let (e, twin) = (events[k as usize], events[j as usize]);
                match (closer_than_twin(e, twin, y), unsure.as_deref_mut()) {
                    (Some(true), _) => return true,
                    (None, Some(list)) if !list.contains(&k) => list.push(k),
                    (None, None) if leans_in(e, twin, y) => return true,
                    _ => {}
                }
            }
        }
        false
    }

    /// `tris` without the hull triangles that a twin of one of their balls is in front of, and
    /// with the triangle of that twin in their place where the wrap did not find it. The normal
    /// stays: the two tie directions differ by about the twins' offset, and the far point of
    /// the unbounded edge is found from it.
    pub fn without_shadowed(&self, events: &[DVec4], tris: Vec<HullTriangle>) -> Vec<HullTriangle> {
        if self.partners.is_empty() {
            return tris;
        }
        let mut kept: Vec<HullTriangle> = Vec::with_capacity(tris.len());
        let mut pending = tris;
        // A twin's triangle can itself be shadowed by a third copy: a few rounds settle a cluster.
        for _ in 0..4 {
            let mut replacements: Vec<HullTriangle> = Vec::new();
            for t in pending {
                match self.shadowing(events, &t) {
                    None => kept.push(t),
                    Some((j, k)) => replacements.push(with_ball_replaced(t, j, k)),
                }
            }
            replacements.retain(|t| !kept.iter().any(|o| o.balls == t.balls));
            replacements.sort_by(|p, q| p.balls.cmp(&q.balls));
            replacements.dedup_by(|p, q| p.balls == q.balls);
            if replacements.is_empty() {
                break;
            }
            pending = replacements;
        }
        kept
    }

    /// Whether no ball has a twin (nearly every scene).
    pub fn is_empty(&self) -> bool {
        self.partners.is_empty()
    }

    /// Whether any of `balls` has a twin at all.
    pub fn any_twinned(&self, balls: &[u32]) -> bool {
        !self.partners.is_empty() && balls.iter().any(|&j| !self.twins_of(j).is_empty())
    }

    /// Whether balls a and b are twins.
    pub fn are_twins(&self, a: u32, b: u32) -> bool {
        !self.partners.is_empty() && self.twins_of(a).contains(&b)
    }

    /// Whether any of `balls` has a twin among them.
    pub fn any_twins_among(&self, balls: &[u32]) -> bool {
        !self.partners.is_empty() && balls.iter().any(|&j| self.twins_of(j).iter().any(|k| balls.contains(k)))
    }

    /// The twins of ball j (none for almost every ball).
    pub fn twins_of(&self, j: u32) -> &[u32] {
        if self.partners.is_empty() {
            return &[];
        }
        self.partners.get(&j).map_or(&[], Vec::as_slice)
    }

    /// A ball j of the triangle and a twin k of it, not in the triangle, in front of j at the
    /// triangle's normal.
    fn shadowing(&self, events: &[DVec4], t: &HullTriangle) -> Option<(u32, u32)> {
        t.balls.iter().find_map(|&j| {
            let in_front = |&&k: &&u32| !t.balls.contains(&k) && ahead_of_twin(events[k as usize], events[j as usize], t.normal);
            self.twins_of(j).iter().find(in_front).map(|&k| (j, k))
        })
    }
}

/// Whether ball event `k` is closer to the centre of `y` than its twin `j`
/// ([`predicates::twin_reaches_in`] of [`twin_gap`]); `None` when the rounding of y's centre
/// leaves it open.
fn closer_than_twin(k: DVec4, j: DVec4, y: DVec4) -> Option<bool> {
    let (gap, offset) = twin_gap(k, j, y);
    predicates::twin_reaches_in(gap, offset, centre_rounding(k, j, y))
}

/// Whether [`twin_gap`], as rounded, has ball event `k` closer to the centre of `y` than its
/// twin `j` ([`predicates::twin_leans_in`]), when the rounding of y's centre leaves it open.
fn leans_in(k: DVec4, j: DVec4, y: DVec4) -> bool {
    let (gap, offset) = twin_gap(k, j, y);
    predicates::twin_leans_in(gap, offset)
}

/// Where ball event `k` is relative to `y`, a sphere tangent to its twin `j` (`Greater`: k is
/// closer to its centre, `Less`: farther), by [`twin_gap`]; `None` within its rounding, where
/// the two tie ([`predicates::twin_side`]).
pub(crate) fn twin_side(k: DVec4, j: DVec4, y: DVec4) -> Option<std::cmp::Ordering> {
    let (gap, offset) = twin_gap(k, j, y);
    predicates::twin_side(gap, offset)
}

/// Where ball event `k` is relative to `y`, a sphere tangent to its twin `j` computed in floating
/// point (`Greater`: k reaches in), when [`twin_gap`] says so clearly despite the rounding of
/// y's centre ([`predicates::twin_side_filter`]); `None` when the exact predicate must say.
pub(crate) fn side_of_twins_sphere(k: DVec4, j: DVec4, y: DVec4) -> Option<std::cmp::Ordering> {
    let (gap, offset) = twin_gap(k, j, y);
    predicates::twin_side_filter(gap, offset, centre_rounding(k, j, y))
}

/// How much farther ball event `k` is from the centre p of `y` than its twin `j`, additively
/// weighted: (|p − c_k| − r_k) − (|p − c_j| − r_j), with |p − c_k| − |p − c_j| written as
/// (2 δ·(p − c_j) + δ·δ) / (|p − c_k| + |p − c_j|) for the exact offset δ = c_j − c_k; and the
/// length of the events' offset.
pub(crate) fn twin_gap(k: DVec4, j: DVec4, y: DVec4) -> (f64, f64) {
    let p = y.truncate();
    let (ck, cj) = (k.truncate(), j.truncate());
    let delta = cj - ck;
    let gap = (2.0 * delta.dot(p - cj) + delta.dot(delta)) / ((p - ck).length() + (p - cj).length()) + (k.w - j.w);
    (gap, (j - k).length())
}

/// A bound on how far the true gap of ball event `k` to the true sphere near `y` (tangent to
/// `k`'s twin `j`, and whose centre is within `moved` of y's) can be from [`twin_gap`] at y:
/// the rounding of [`twin_gap`] itself, and the gap's change as the centre moves. The gap is
/// G(x) = |x - c_k| - |x - c_j| + w_k - w_j, exactly the twin's gap to a sphere tangent to j;
/// its gradient u_k - u_j (unit vectors from the centres) has length at most
/// 2 |c_j - c_k| / |x - c_j| (|a/|a| - b/|b|| <= 2 |a - b| / |a|). The rounding: the offset δ
/// and p - c_j within u each (relative), the numerator 2 δ·(p - c_j) + δ·δ within 8u of its
/// terms' magnitudes, the two lengths of the denominator within 9u, the quotient and the two
/// sums after it within u each. `None` when the box may reach c_j.
pub(crate) fn twin_gap_error(k: DVec4, j: DVec4, y: DVec4, moved: f64) -> Option<f64> {
    const U: f64 = f64::EPSILON / 2.0;
    let p = y.truncate();
    let (ck, cj) = (k.truncate(), j.truncate());
    let delta = (cj - ck).length();
    let (to_k, to_j) = ((p - ck).length(), (p - cj).length());
    let near = to_j * (1.0 - 16.0 * U) - moved;
    // Beyond the offset, the box cannot reach c_k either, where G has no gradient.
    if !(near > delta * (1.0 + 4.0 * U)) {
        return None;
    }
    let quotient = (2.0 * delta * to_j + delta * delta) / (to_k + to_j);
    let rounding = 24.0 * U * (quotient + (k.w - j.w).abs());
    Some((rounding + 2.0 * delta * (1.0 + 4.0 * U) * moved / near) * (1.0 + 1e-10))
}

/// How far [`twin_gap`] may be moved by the rounding of y's centre, a few units in the last
/// place of its coordinates: the gap's gradient in the centre is the difference of the unit
/// vectors to the two centres, about `offset` / distance (at most 2). Negligible against the
/// offset unless the centre lies within a few offsets of the twins (a tangent radius near
/// minus theirs, inside a cluster of copies), where a centre rounded to 1e-15 of coordinates
/// near 4 keeps three digits of a distance of 1e-12.
fn centre_rounding(k: DVec4, j: DVec4, y: DVec4) -> f64 {
    let p = y.truncate();
    let distance = (p - k.truncate()).length().min((p - j.truncate()).length());
    let slope = ((j - k).length() / distance).min(2.0);
    slope * CENTRE_ULPS * f64::EPSILON * p.abs().max_element()
}

/// The rounding of a computed sphere centre, in units in the last place of its coordinates:
/// the solver subtracts the balls' events exactly and adds its offset to one of them at the
/// end, and within a cluster the offset's own error is of its size times the conditioning.
const CENTRE_ULPS: f64 = 64.0;

/// Whether ball event `k` has the larger support value c·n + r at the hull normal `n` than its
/// twin `j`: (c_k − c_j)·n + r_k − r_j, from the exact offset.
fn ahead_of_twin(k: DVec4, j: DVec4, n: DVec3) -> bool {
    let offset = k - j;
    predicates::support_exceeds(offset.truncate().dot(n) - offset.w, offset.length())
}

/// The triangle with ball j replaced by its twin k.
pub(crate) fn with_ball_replaced(t: HullTriangle, j: u32, k: u32) -> HullTriangle {
    let mut balls = t.balls.map(|b| if b == j { k } else { b });
    balls.sort_unstable();
    HullTriangle { balls, normal: t.normal, tied: t.tied }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_twin_moved_towards_the_sphere_reaches_in_and_one_moved_away_does_not() {
        // Ball j touches the sphere of radius 1 at the origin from outside (centre at x = 2,
        // radius 1); its twins are moved by 1e-12 towards and away from the sphere.
        let j = DVec4::new(2.0, 0.0, 0.0, -1.0);
        let (towards, away) = (DVec4::new(2.0 - 1e-12, 0.0, 0.0, -1.0), DVec4::new(2.0 + 1e-12, 0.0, 0.0, -1.0));
        let events = [j, towards, away];
        let near = NearDuplicates::find(&events, &[0, 1, 2], 10.0);
        let y = DVec4::new(0.0, 0.0, 0.0, 1.0);
        let mut unsure = Vec::new();
        assert!(near.reaches_into(&events, &[0], y, Some(&mut unsure)));
        assert!(!near.reaches_into(&events, &[1], y, Some(&mut unsure)));
        assert_eq!(closer_than_twin(away, j, y), Some(false));
        // Sideways (perpendicular to the direction of the sphere's centre) the two tie.
        assert_eq!(closer_than_twin(DVec4::new(2.0, 1e-12, 0.0, -1.0), j, y), Some(false));
        assert!(unsure.is_empty());
    }

    #[test]
    fn a_twin_of_a_sphere_centred_among_the_copies_is_left_to_the_exact_test() {
        // A sphere centred 1.4e-12 from both copies of a ball at x = 4 (radius about minus
        // theirs): its centre, rounded to 1e-15, moves their gap by about that much, far more
        // than the gap itself. A sphere of normal size decides the same offset.
        let j = DVec4::new(4.0, 0.0, 0.0, -1.0);
        let k = DVec4::new(4.0, 2e-12, 0.0, -1.0);
        let inside = DVec4::new(4.0 + 1e-12, 1e-12, 0.0, -1.0 + 1.4e-12);
        assert_eq!(closer_than_twin(k, j, inside), None);
        let events = [j, k];
        let near = NearDuplicates::find(&events, &[0, 1], 10.0);
        let mut unsure = Vec::new();
        assert!(!near.reaches_into(&events, &[0], inside, Some(&mut unsure)));
        assert_eq!(unsure, [1]);
        let normal = DVec4::new(4.0, 3.0, 0.0, 2.0);
        assert_eq!(closer_than_twin(k, j, normal), Some(true));
        assert!(centre_rounding(k, j, normal) < 1e-24);
    }

    #[test]
    fn the_shadowed_one_of_two_twin_hull_triangles_goes() {
        // Balls 2 and 3 are one ball moved by 3e-12 in x. At a normal with n_x < 0 ball 2 is
        // in front of 3, so (0, 1, 3) is shadowed; with n_x > 0 it is the other way round.
        let events = [
            DVec4::new(0.0, 5.0, 0.0, -1.0),
            DVec4::new(0.0, -5.0, 0.0, -1.0),
            DVec4::new(2.0, 0.0, 3.0, -1.0),
            DVec4::new(2.0 + 3e-12, 0.0, 3.0, -1.0),
        ];
        let near = NearDuplicates::find(&events, &[0, 1, 2, 3], 10.0);
        let tri = |balls: [u32; 3], normal: DVec3| HullTriangle { balls, normal, tied: false };
        let n = DVec3::new(-0.6, 0.0, 0.8);
        assert_eq!(near.without_shadowed(&events, vec![tri([0, 1, 2], n), tri([0, 1, 3], n)]), vec![tri([0, 1, 2], n)]);
        let m = DVec3::new(0.6, 0.0, 0.8);
        assert_eq!(near.without_shadowed(&events, vec![tri([0, 1, 2], m), tri([0, 1, 3], m)]), vec![tri([0, 1, 3], m)]);
        // Only the shadowed one found: the twin's takes its place.
        assert_eq!(near.without_shadowed(&events, vec![tri([0, 1, 2], m)]), vec![tri([0, 1, 3], m)]);
        // At a normal perpendicular to their offset the twins tie, and both triangles stay.
        let z = DVec3::new(0.0, 0.6, 0.8);
        assert_eq!(near.without_shadowed(&events, vec![tri([0, 1, 2], z), tri([0, 1, 3], z)]).len(), 2);
    }

    #[test]
    fn balls_apart_have_no_near_duplicates() {
        let events = [DVec4::new(0.0, 0.0, 0.0, -1.0), DVec4::new(1e-3, 0.0, 0.0, -1.0)];
        let near = NearDuplicates::find(&events, &[0, 1], 10.0);
        assert!(near.partners.is_empty());
        assert!(!near.reaches_into(&events, &[0], DVec4::new(5.0, 0.0, 0.0, 3.0), None));
    }
}
