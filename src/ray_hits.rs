//! What a ray from a ball's centre meets first, and a ball's nearest visible neighbour: the
//! first steps of a walk (`discovery.rs`) and of the probes around a ball (`tracer/probes.rs`).
//!
//! Both are grid searches nearest cells first, with a limit that shrinks as better answers are
//! found, and give exactly what a scan of every visible ball gives: the order they minimise is
//! total (ties go to the smaller index) and no ball beyond the limit can come first. A scan
//! per walk made the build quadratic: random balls at protein density have a vertex-less ball
//! (a small one between two big) every thousand or so, each walked from, and at 10⁶ balls the
//! scans were a quarter of the build. A ray that meets nothing keeps the limit infinite; its
//! search is given up after as many cells as there are balls, for the scan (collinear centres:
//! most of a ball's 26 probe rays meet nothing).

use crate::grid::Visitor;
use crate::predicates;
use crate::search::Scene;
use glam::{DVec3, DVec4};
use std::cmp::Ordering;

/// Relative slack on the search limits, so that a ball whose float distance or hit rounds just
/// inside the limit is still visited.
const LIMIT_SLACK: f64 = 1e-9;

/// The first ball to become as close as `b` along the ray from b's centre in direction `dir`
/// (unit), and the event of that face point; `None` if the ray stays in b's region.
pub(crate) fn first_along(scene: &Scene, b: u32, dir: DVec3) -> Option<(u32, DVec4)> {
    let eb = scene.events[b as usize];
    let cb = eb.truncate();
    let mut search = RayHit { scene, b, cb, rb: -eb.w, dir, best: None };
    search_or_scan(scene, cb, &mut search);
    let (b1, s) = search.best?;
    Some((b1, DVec4::new(cb.x + s * dir.x, cb.y + s * dir.y, cb.z + s * dir.z, s + eb.w)))
}

/// The visible ball other than `b` whose centre is nearest b's, ties to the smaller index.
pub(crate) fn nearest_visible(scene: &Scene, b: u32) -> Option<u32> {
    let mut search = Nearest { scene, b, cb: scene.events[b as usize].truncate(), best: None };
    search_or_scan(scene, search.cb, &mut search);
    search.best.map(|(j, _)| j)
}

/// The grid search from `p`, or, once it has gone over as many cells as there are visible
/// balls, a visit of every visible ball: both visitors keep the least ball by a total order, so
/// the balls visited already may be visited again.
fn search_or_scan(scene: &Scene, p: DVec3, visitor: &mut dyn Visitor) {
    if !scene.grid.search_up_to(p, visitor, scene.visible.len()) {
        scene.visible.iter().for_each(|&j| visitor.visit(j));
    }
}

/// Where the ray c_b + s·dir (s ≥ 0) is as close to ball j as to ball b, if it ever is:
/// |c_b + s d − c_j| − r_j = s − r_b, linear in s once squared.
fn hit_of(scene: &Scene, cb: DVec3, rb: f64, dir: DVec3, j: u32) -> Option<f64> {
    let ej = scene.events[j as usize];
    let (delta, rj) = (cb - ej.truncate(), -ej.w);
    let denom = 2.0 * (delta.dot(dir) - (rj - rb));
    let s = ((rj - rb).powi(2) - delta.length_squared()) / denom;
    (s.is_finite() && s >= 0.0 && predicates::is_future(s - rb + rj)).then_some(s)
}

struct RayHit<'a> {
    scene: &'a Scene,
    b: u32,
    cb: DVec3,
    rb: f64,
    dir: DVec3,
    best: Option<(u32, f64)>,
}

impl Visitor for RayHit<'_> {
    /// A ball j that the ray reaches at s has |c_j − c_b| ≤ |c_j − p| + |p − c_b| =
    /// (s − r_b + r_j) + s, so one that comes before the best hit s* has its centre within
    /// 2 s* − r_b + r_max of b's.
    fn limit(&self) -> f64 {
        match self.best {
            None => f64::INFINITY,
            Some((_, s)) => (2.0 * s - self.rb + self.scene.max_radius) * (1.0 + LIMIT_SLACK) + LIMIT_SLACK * (s + self.rb.abs()),
        }
    }

    fn visit(&mut self, j: u32) {
        if j == self.b {
            return;
        }
        let Some(s) = hit_of(self.scene, self.cb, self.rb, self.dir, j) else { return };
        if self.best.map_or(true, |(bj, bs)| predicates::first_along_ray(s, j, bs, bj) == Ordering::Less) {
            self.best = Some((j, s));
        }
    }
}

struct Nearest<'a> {
    scene: &'a Scene,
    b: u32,
    cb: DVec3,
    /// The nearest so far and its squared distance.
    best: Option<(u32, f64)>,
}

impl Visitor for Nearest<'_> {
    fn limit(&self) -> f64 {
        self.best.map_or(f64::INFINITY, |(_, d2)| d2.sqrt() * (1.0 + LIMIT_SLACK))
    }

    fn visit(&mut self, j: u32) {
        if j == self.b {
            return;
        }
        let d2 = (self.scene.events[j as usize].truncate() - self.cb).length_squared();
        let closer = |(bj, bd2): (u32, f64)| d2.partial_cmp(&bd2).unwrap_or(Ordering::Equal).then(j.cmp(&bj)) == Ordering::Less;
        if self.best.map_or(true, closer) {
            self.best = Some((j, d2));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ball::Ball;
    use crate::splitmix::SplitMix;

    fn scene_of(balls: &[Ball], cell: f64) -> Scene {
        Scene::of_balls(balls, cell, 100.0)
    }

    /// The scan over every visible ball that the grid searches replace: the oracle.
    fn first_along_by_scan(scene: &Scene, b: u32, dir: DVec3) -> Option<(u32, f64)> {
        let eb = scene.events[b as usize];
        let hits = scene.visible.iter().filter(|&&j| j != b).filter_map(|&j| Some((j, hit_of(scene, eb.truncate(), -eb.w, dir, j)?)));
        hits.min_by(|x, y| predicates::first_along_ray(x.1, x.0, y.1, y.0))
    }

    fn nearest_by_scan(scene: &Scene, b: u32) -> Option<u32> {
        let cb = scene.events[b as usize].truncate();
        let d2 = |j: u32| (scene.events[j as usize].truncate() - cb).length_squared();
        scene.visible.iter().copied().filter(|&j| j != b).min_by(|&i, &j| d2(i).partial_cmp(&d2(j)).unwrap().then(i.cmp(&j)))
    }

    /// Random balls, some very large (so that the limit's r_max term matters), some on a
    /// coarse lattice (so that distances and hits tie), against the scan, over several cells.
    #[test]
    fn grid_searches_match_the_scan() {
        let mut rng = SplitMix(17);
        for case in 0..60 {
            let n = 2 + case % 40;
            let balls: Vec<Ball> = (0..n)
                .map(|_| {
                    let snap = |x: f64| if case % 3 == 0 { (x / 2.0).round() * 2.0 } else { x };
                    let c = [0, 1, 2].map(|_| snap(rng.range(-10.0, 10.0)));
                    let r = if rng.unit() < 0.1 { rng.range(3.0, 8.0) } else { rng.range(0.0, 1.9) };
                    Ball::new(c, if case % 3 == 0 { 1.0 } else { r })
                })
                .collect();
            for cell in [0.0, 0.7, 5.0] {
                let scene = scene_of(&balls, cell);
                for b in 0..n as u32 {
                    assert_eq!(nearest_visible(&scene, b), nearest_by_scan(&scene, b), "case {case} ball {b}");
                    for _ in 0..8 {
                        let dir = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                        let by_grid = first_along(&scene, b, dir).map(|(j, y)| (j, y.w));
                        let eb = scene.events[b as usize];
                        let by_scan = first_along_by_scan(&scene, b, dir).map(|(j, s)| (j, s + eb.w));
                        assert_eq!(by_grid, by_scan, "case {case} cell {cell} ball {b} dir {dir}");
                    }
                }
            }
        }
    }

    /// A lone ball's ray meets nothing, and it has no neighbour.
    #[test]
    fn a_lone_ball_meets_nothing() {
        let scene = scene_of(&[Ball::new([1.0, 2.0, 3.0], 1.0)], 0.0);
        assert_eq!(first_along(&scene, 0, DVec3::X), None);
        assert_eq!(nearest_visible(&scene, 0), None);
    }
}
