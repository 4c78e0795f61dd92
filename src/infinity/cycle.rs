//! Boundary cycles of the regions found so far, and the test whether a direction lies inside the
//! disk S(β) a cycle bounds on its owner's side: the probe for missing components (see the
//! module docs of [`super`]) seeds a wrap only inside such disks.

use std::f64::consts::TAU;

use glam::DVec3;

use super::circle::{ahead, Circle};

/// One arc of a boundary cycle, seen from the cycle's owner (the circle's x side is the owner's).
pub(super) struct Arc {
    pub(super) circle: Circle,
    pub(super) start: (f64, f64),
    pub(super) dir: f64,
    pub(super) sweep: f64,
}

/// A closed boundary curve of a found region of ball `owner`, and the area of the disk S(β) on
/// the owner's side of it.
pub(super) struct Cycle {
    pub(super) owner: usize,
    pub(super) arcs: Vec<Arc>,
    pub(super) area: f64,
}

impl Cycle {
    fn arc_point(a: &Arc, t: f64) -> DVec3 {
        let (c, s) = (t.cos(), t.sin());
        a.circle.point((a.start.0 * c - a.dir * a.start.1 * s, a.start.1 * c + a.dir * a.start.0 * s))
    }

    /// Whether v lies inside S(β): count crossings of β along the great arc from v to the middle
    /// M of a reference arc, then ask from which side that great arc reaches M (Jordan curve).
    pub(super) fn contains(&self, v: DVec3) -> bool {
        if let [a] = &self.arcs[..] {
            if a.sweep >= TAU {
                return v.dot(a.circle.u) > a.circle.delta; // a whole circle without vertices
            }
        }
        // Reference arc: the one the great arc meets most transversally, for a clean side test.
        let mut reference: Option<(usize, DVec3, f64, f64)> = None; // arc, w, length, across
        for (i, a) in self.arcs.iter().enumerate() {
            let m = Self::arc_point(a, 0.5 * a.sweep);
            let (cos, sin) = (v.dot(m), v.cross(m).length());
            if sin < 1e-9 {
                continue;
            }
            let w = (m - cos * v) / sin;
            let len = sin.atan2(cos);
            let d = -len.sin() * v + len.cos() * w; // travel direction on arrival at M
            let across = d.dot(a.circle.u) / a.circle.s;
            if reference.map_or(true, |best| across.abs() > best.3.abs()) {
                reference = Some((i, w, len, across));
            }
        }
        let Some((r, w, len, across)) = reference else { return true };
        if across.abs() < 1e-9 {
            return true; // cannot tell; a needless seed is only one more scan
        }
        let mut crossings = 0;
        for (i, a) in self.arcs.iter().enumerate() {
            let (p, q) = (v.dot(a.circle.u), w.dot(a.circle.u));
            let rr = p.hypot(q);
            if rr <= 0.0 || a.circle.delta.abs() > rr {
                continue;
            }
            let (phi, alpha) = (q.atan2(p), (a.circle.delta / rr).clamp(-1.0, 1.0).acos());
            for t in [phi - alpha, phi + alpha] {
                let t = t.rem_euclid(TAU);
                if t >= len || (i == r && len - t < 1e-9) {
                    continue;
                }
                let x = t.cos() * v + t.sin() * w;
                if ahead(a.start, a.dir, a.circle.angle(x)) < a.sweep {
                    crossings += 1;
                }
            }
        }
        // Just before M the great arc is inside iff it is moving out of the owner's side there.
        (crossings % 2 == 0) == (across < 0.0)
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::TAU;

    use glam::DVec3;

    use super::Cycle;
    use crate::infinity::ball_set::BallSet;
    use crate::infinity::hull_triangles;
    use crate::infinity::tests::{c, random_set, uncontained};
    use crate::infinity::wrap::Wrap;
    use crate::splitmix::SplitMix;
    use crate::Ball;

    /// Every found boundary cycle, for the tests of areas and containment.
    fn cycles_of(balls: &[Ball], visible: &[u32]) -> (Vec<Cycle>, usize) {
        let set = BallSet::new(balls, visible);
        let mut wrap = Wrap::new(&set);
        wrap.run();
        let steps = wrap.steps;
        for t in &mut wrap.tris {
            t.walked = [false; 3];
        }
        let mut cycles = Vec::new();
        for t in 0..wrap.tris.len() {
            for p in 0..3 {
                if !wrap.tris[t].walked[p] {
                    cycles.extend(wrap.walk(t, wrap.tris[t].balls[p]));
                }
            }
        }
        (cycles, steps)
    }

    /// With equal radii the regions are the normal cones of a convex polytope, so the diagram is
    /// connected: the disks S(β) are exactly the regions, tile the sphere (areas sum to 4π), and
    /// each direction lies in exactly one of them, that of its argmax. Also no probe seeds.
    #[test]
    fn cycles_tile_the_sphere_for_equal_radii() {
        for seed in 0..20u64 {
            let mut rng = SplitMix(seed + 77);
            let balls = random_set(&mut rng, 6 + seed as usize, 3.0, true);
            let visible: Vec<u32> = (0..balls.len() as u32).collect();
            let (cycles, steps) = cycles_of(&balls, &visible);
            let tris = hull_triangles(&balls, &visible).len();
            assert_eq!(steps, 1 + tris, "seed {seed}: probes seeded needlessly");
            let area: f64 = cycles.iter().map(|c| c.area).sum();
            assert!((area - 2.0 * TAU).abs() < 1e-9, "seed {seed}: area {area}");
            let set = BallSet::new(&balls, &visible);
            for _ in 0..200 {
                let v = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                let inside: Vec<usize> = cycles.iter().filter(|c| c.contains(v)).map(|c| c.owner).collect();
                assert_eq!(inside, vec![set.argmax(v)], "seed {seed}: {v:?}");
            }
        }
    }

    #[test]
    fn cycles_with_unequal_radii_have_positive_area() {
        for seed in 0..20u64 {
            let mut rng = SplitMix(seed + 500);
            let balls = random_set(&mut rng, 15, 3.0, false);
            let visible = uncontained(&balls);
            let (cycles, _) = cycles_of(&balls, &visible);
            let area: f64 = cycles.iter().map(|c| c.area).sum();
            assert!(cycles.iter().all(|c| c.area > 0.0 && c.area < 2.0 * TAU));
            // Nested disks (islands) only add area; a connected diagram tiles exactly.
            assert!(area > 2.0 * TAU - 1e-9, "seed {seed}: area {area}");
        }
    }

    /// Thousands of balls (groups of blocks pruned): the found cycles must tile the sphere, each
    /// sampled direction lying in exactly one disk S(β), that of its argmax ball; a missed
    /// vertex would break a cycle or leave a hole. Also every triangle is a genuine tie.
    #[test]
    fn thousands_of_balls_tile_the_sphere() {
        for (seed, equal) in [(1u64, true), (2, false), (3, false)] {
            let mut rng = SplitMix(seed);
            let n = 6000;
            let side = (18.0 * n as f64).cbrt();
            let balls: Vec<Ball> = (0..n)
                .map(|_| {
                    let p = [rng.range(0.0, side), rng.range(0.0, side), rng.range(0.0, side)];
                    Ball::new(p, if equal { 1.5 } else { rng.range(1.2, 1.9) })
                })
                .collect();
            let visible = uncontained(&balls);
            let got = hull_triangles(&balls, &visible);
            let h = |k: u32, n: DVec3| c(&balls[k as usize]).dot(n) + balls[k as usize].radius;
            for t in &got {
                let top = h(t.balls[0], t.normal);
                assert!(t.balls.iter().all(|&k| (h(k, t.normal) - top).abs() < 1e-9));
                assert!(visible.iter().all(|&k| h(k, t.normal) <= top + 1e-9));
            }
            let (cycles, _) = cycles_of(&balls, &visible);
            let area: f64 = cycles.iter().map(|c| c.area).sum();
            assert!((area - 2.0 * TAU).abs() < 1e-8, "seed {seed}: area {area}");
            let set = BallSet::new(&balls, &visible);
            for _ in 0..2000 {
                let v = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                let inside: Vec<usize> = cycles.iter().filter(|c| c.contains(v)).map(|c| c.owner).collect();
                assert_eq!(inside, vec![set.argmax(v)], "seed {seed}: {v:?}");
            }
        }
    }
}
