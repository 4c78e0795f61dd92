//! Stage 2 of the check: the geometry of the vertices. Each vertex is equidistant from its four
//! balls, no two vertices share balls and sphere, and no other visible ball is closer than the
//! vertex radius (emptiness; within the tolerance, the exact predicate decides).
//!
//! Emptiness is by brute force up to the check's limit and through the grid above it.

use std::collections::HashMap;

use super::report::{fail, Report};
use super::vec3::{norm, norm2, sub};
use super::{Context, VERTEX_TOL};

/// What stage 2 measures for the [`super::CheckSummary`].
pub(super) struct VertexStats {
    pub(super) max_equidistance_error: f64,
    pub(super) min_emptiness_slack: f64,
    pub(super) negative: usize,
    pub(super) double_quadruples: usize,
}

/// Stage 2 (see the module docs).
pub(super) fn check_vertices(ctx: &Context, r: &mut Report) -> VertexStats {
    let d = ctx.d;
    let balls = ctx.balls;
    let nv = d.vertices.len();
    let scale = ctx.scale;
    let hidden = &ctx.hidden;
    let rmax = ctx.rmax;
    let mut max_eq: f64 = 0.0;
    let mut min_slack = f64::INFINITY;
    let mut negative = 0usize;
    for (k, v) in d.vertices.iter().enumerate() {
        let t = v.radius;
        if t < 0.0 {
            negative += 1;
        }
        let tol = VERTEX_TOL * (scale + t.abs());
        for &b in &v.balls {
            if hidden[b as usize] {
                fail!(r, "vertex {k} {:?}: uses hidden ball {b}", v.balls);
            }
            let ball = &balls[b as usize];
            let dist = norm(sub(v.center, ball.center)) - ball.radius;
            let err = (dist - t).abs();
            max_eq = max_eq.max(err / (scale + t.abs()));
            if !(err <= tol) {
                fail!(
                    r,
                    "vertex {k} {:?} sphere {}: not equidistant: ball {b} at distance {dist:.12e}, vertex radius {t:.12e} (error {err:.2e} > tol {tol:.2e})",
                    v.balls,
                    d.vertex_sphere(k)
                );
            }
        }
    }
    let double_quadruples;
    {
        let mut seen: HashMap<([u32; 4], u32), usize> = HashMap::with_capacity(nv);
        let mut per_quad: HashMap<[u32; 4], u32> = HashMap::with_capacity(nv);
        for (k, v) in d.vertices.iter().enumerate() {
            if let Some(&other) = seen.get(&(v.balls, d.vertex_sphere(k))) {
                fail!(
                    r,
                    "duplicate vertex: {k} and {other} both have balls {:?} sphere {}",
                    v.balls,
                    d.vertex_sphere(k)
                );
            } else {
                seen.insert((v.balls, d.vertex_sphere(k)), k);
            }
            *per_quad.entry(v.balls).or_insert(0) += 1;
        }
        double_quadruples = per_quad.values().filter(|&&c| c >= 2).count();
    }
    // Emptiness.
    {
        let near = ctx.candidates(ctx.brute_limit);
        for (k, v) in d.vertices.iter().enumerate() {
            let t = v.radius;
            let tol = VERTEX_TOL * (scale + t.abs());
            let reach = t + rmax + tol; // only balls with centre closer than this can violate
            if !(reach > 0.0) {
                continue;
            }
            let reach2 = reach * reach;
            let mut examine = |j: usize| {
                if hidden[j] || v.balls.contains(&(j as u32)) {
                    return;
                }
                let b = &balls[j];
                let d2 = norm2(sub(v.center, b.center));
                if d2 >= reach2 {
                    return;
                }
                let slack = d2.sqrt() - b.radius - t;
                min_slack = min_slack.min(slack / (scale + t.abs()));
                if slack < -tol {
                    fail!(
                        r,
                        "vertex {k} {:?} sphere {}: ball {j} is closer: distance {:.12e} < vertex radius {t:.12e} (by {:.2e}, tol {tol:.2e})",
                        v.balls,
                        d.vertex_sphere(k),
                        slack + t,
                        -slack
                    );
                } else if slack < tol {
                    // Within the tolerance either way: the exact predicate decides whether the
                    // true sphere of these four balls has ball j inside.
                    let four = v.balls.map(|i| &balls[i as usize]);
                    if crate::predicates::side_of_tangent_sphere(four, d.vertex_sphere(k), b) == Some(std::cmp::Ordering::Greater) {
                        fail!(
                            r,
                            "vertex {k} {:?} sphere {}: ball {j} reaches into the exact sphere (float slack {slack:.2e}, tol {tol:.2e})",
                            v.balls,
                            d.vertex_sphere(k)
                        );
                    }
                }
            };
            near.for_each_near(v.center, reach, &mut examine);
        }
    }
    VertexStats {
        max_equidistance_error: max_eq,
        min_emptiness_slack: min_slack,
        negative,
        double_quadruples,
    }
}

#[cfg(test)]
mod tests {
    use crate::check::check;
    use crate::check::fixtures::{expect_violation, tetra, tetra_with};
    use crate::ball::Ball;
    use crate::diagram::{BallInfo, NONE};

    #[test]
    fn vertex_violations_fire() {
        let mut d = tetra();
        d.vertices[0].center[0] = 0.01;
        expect_violation(&d, "not equidistant");

        let mut d = tetra();
        d.vertices[0].radius += 1e-3;
        expect_violation(&d, "not equidistant");

        // A fifth ball close to the vertex.
        let mut d = tetra_with(vec![Ball::new([0.1, 0.0, 0.0], 0.3)], vec![NONE]);
        d.ball_info[4].flags &= !BallInfo::BOUNDED;
        expect_violation(&d, "ball 4 is closer");

        // A fifth ball inside the vertex's sphere by far less than the tolerance: only the
        // exact predicate sees it, and only when it is really inside.
        let root3 = 3f64.sqrt();
        for (centre, inside) in [(root3 * (1.0 - 1e-12), true), (root3 * (1.0 + 1e-12), false)] {
            let mut d = tetra_with(vec![Ball::new([centre, 0.0, 0.0], 0.5)], vec![NONE]);
            d.ball_info[4].flags &= !BallInfo::BOUNDED;
            let needle = "reaches into the exact sphere";
            if inside {
                expect_violation(&d, needle);
            } else if let Err(msgs) = check(&d) {
                assert!(!msgs.iter().any(|m| m.contains(needle)), "{}", msgs.join("\n"));
            }
        }

        let mut d = tetra();
        d.vertices[0].balls = [1, 0, 2, 3];
        expect_violation(&d, "not strictly ascending");

        let mut d = tetra();
        d.vertices[0].balls = [0, 1, 2, 9];
        expect_violation(&d, "out of range");

        let mut d = tetra();
        d.vertex_spheres[0] = 2;
        expect_violation(&d, "sphere index");

        let mut d = tetra();
        let v = d.vertices[0];
        d.vertices.push(v);
        expect_violation(&d, "no sphere label");
        d.vertex_spheres.push(0);
        expect_violation(&d, "duplicate vertex");

        let mut d = tetra();
        d.vertices[0].radius = f64::NAN;
        expect_violation(&d, "not finite");
    }
}
