//! A quick test that stands for the full one (`far::intruder_among`) when a ball reaches well
//! into a bisector point's sphere: nearly every candidate pair of the missing-faces pass is
//! rejected so, by a face neighbour of one of its balls.
//!
//! The full test takes a square root and a tolerance per ball, and must also find the ball
//! within the grid search's limit. Here the squared centre distance is compared with the sum of
//! the radii less a margin `m` far above both the tolerance (1e-12 of the sizes in play), the
//! limit's margin (1e-9 of them) and the rounding of either test (about 1e-15 of them): a ball
//! that passes here passes there, so the pair would be rejected all the same.

use crate::search::Scene;
use glam::DVec4;

/// The margin relative to the sizes in play: 10× the grid limit's margin, 10⁴× the tolerance.
const MARGIN: f64 = 1e-8;

/// The depth a ball must reach into a bisector point's sphere for the quick test: `MARGIN`
/// times a bound on the sizes the full test's tolerance and margin take (the sphere's radius,
/// the largest radius, and the coordinates of the point and of the first ball's centre).
pub(super) struct Depth {
    /// `MARGIN` times the largest radius and twice the largest coordinate of a visible centre,
    /// which bounds the coordinates of both centres and of the point between them.
    base: f64,
}

impl Depth {
    pub fn of(scene: &Scene) -> Depth {
        let coordinate = |&b: &u32| scene.events[b as usize].truncate().abs().max_element();
        let largest = scene.visible.iter().map(coordinate).fold(0.0, f64::max);
        Depth { base: MARGIN * (scene.max_radius + 2.0 * largest) }
    }

    /// The depth for the sphere `y`.
    #[inline]
    pub fn at(&self, y: DVec4) -> f64 {
        self.base + MARGIN * y.w.abs()
    }
}

/// Whether the ball of event `e` (w = minus the radius) reaches deeper than `depth` into the
/// sphere `y`: its centre nearer y's than the sum of the radii less `depth`. A NaN anywhere
/// says no.
pub(super) fn reaches_deep_into(e: DVec4, y: DVec4, depth: f64) -> bool {
    let reach = y.w - e.w - depth;
    reach > 0.0 && (y.truncate() - e.truncate()).length_squared() < reach * reach
}

/// The face neighbours of the ball whose pairs are being looked at, their events copied side by
/// side: the pairs of one ball come one after another, and testing all its neighbours here
/// costs less than the full test of the few that a pair needs on average.
#[derive(Default)]
pub(super) struct Around {
    ids: Vec<u32>,
    events: Vec<DVec4>,
}

impl Around {
    pub fn fill(&mut self, scene: &Scene, balls: &[u32]) {
        self.ids.clear();
        self.ids.extend_from_slice(balls);
        self.events.clear();
        self.events.extend(balls.iter().map(|&k| scene.events[k as usize]));
    }

    /// The first of the balls that reaches deeper than `depth` into the sphere `y`.
    pub fn deep_intruder(&self, y: DVec4, depth: f64) -> Option<u32> {
        self.events.iter().position(|&e| reaches_deep_into(e, y, depth)).map(|i| self.ids[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ball::Ball;
    use crate::far::intruder_among;
    use crate::minkowski::event;
    use crate::splitmix::SplitMix;
    use glam::DVec3;

    fn scene_of(balls: &[Ball]) -> Scene {
        Scene::of_balls(balls, 0.0, 1e5)
    }

    /// A third ball placed just inside the quick test's depth, at scales from 1e-3 to 1e4 and
    /// far from the origin: whenever the quick test finds it, so does the full one.
    #[test]
    fn a_ball_the_quick_test_finds_the_full_test_finds() {
        let mut rng = SplitMix(7);
        let mut found = 0;
        for trial in 0..4000 {
            let scale = 10f64.powf(rng.range(-3.0, 4.0));
            let offset = DVec3::splat(if trial % 2 == 0 { 0.0 } else { rng.range(-1e4, 1e4) });
            let ball = |rng: &mut SplitMix, c: DVec3| Ball::new((offset + c * scale).to_array(), rng.range(0.0, 2.0) * scale);
            let a = ball(&mut rng, DVec3::ZERO);
            let towards_b = DVec3::new(rng.range(0.5, 6.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let b = ball(&mut rng, towards_b);
            let Some(y) = super::super::bisector_point(event(&a), event(&b)) else { continue };
            let rk = rng.range(0.0, 2.0) * scale;
            let direction = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
            let probe = Scene { max_radius: a.radius.max(b.radius).max(rk), ..scene_of(&[a, b]) };
            let depth = Depth::of(&probe).at(y);
            // Just inside the quick test's bound, by a relative step from 0 to a few ulps.
            let distance = (y.w + rk - depth) * (1.0 - f64::EPSILON * (trial % 5) as f64);
            if !(distance > 0.0) {
                continue;
            }
            let k = Ball::new((y.truncate() + direction * distance).to_array(), rk);
            let scene = scene_of(&[a, b, k]);
            let ea = scene.events[0];
            if reaches_deep_into(scene.events[2], y, depth) {
                found += 1;
                let tolerance = 1e-12 * (y.w.abs() + (y.truncate() - ea.truncate()).length());
                assert_eq!(intruder_among(&scene, &[0, 1], y, -tolerance, [2]), Some(2), "trial {trial}");
            }
        }
        assert!(found > 1000, "the quick test found {found}");
    }
}
