//! Stage 10 of the check: faces that must exist. The point between two visible balls at equal
//! distance from both lies on their bisector sheet; when every other ball is farther from it by
//! more than the tolerance, it belongs to their face, so the pair must have one.
//!
//! This is what catches pieces missing altogether, which the other stages cannot see.

use super::report::{fail, Report};
use super::vec3::{norm, sub};
use super::{Context, PAIR_ALL_LIMIT, SAMPLE_BRUTE_LIMIT, VERTEX_TOL};

// The pair test takes the candidates' grid for granted past PAIR_ALL_LIMIT visible balls.
const _: () = assert!(SAMPLE_BRUTE_LIMIT < PAIR_ALL_LIMIT);

/// Stage 10 (see the module docs).
pub(super) fn check_required_faces(ctx: &Context, r: &mut Report) {
    let d = ctx.d;
    let balls = ctx.balls;
    let n = balls.len();
    let scale = ctx.scale;
    let hidden = &ctx.hidden;
    let visible = &ctx.visible;
    let rmax = ctx.rmax;
    // The point between two visible balls at equal distance from both, `c_i + u (r_i + t)` with
    // `t = (D − r_i − r_j)/2`, lies on their sheet; when every other ball is farther (by more than
    // the tolerance) it belongs to their face, so the pair must have one. All pairs up to
    // [`PAIR_ALL_LIMIT`] visible balls, else the pairs closer than `4 r_max` (two grid cells for points).
    let have: std::collections::HashSet<[u32; 2]> = d.faces.iter().map(|f| f.balls).collect();
    let vis: Vec<usize> = (0..n).filter(|&i| visible[i]).collect();
    let near = ctx.candidates(ctx.brute_limit.min(SAMPLE_BRUTE_LIMIT));
    let test_pair = |i: usize, j: usize, r: &mut Report| {
        let (bi, bj) = (&balls[i], &balls[j]);
        let axis = sub(bj.center, bi.center);
        let dd = norm(axis);
        if !(dd > 0.0) || !(dd > (bi.radius - bj.radius).abs()) {
            return;
        }
        let t = 0.5 * (dd - bi.radius - bj.radius);
        let a = (t + bi.radius) / dd;
        let p = [
            bi.center[0] + axis[0] * a,
            bi.center[1] + axis[1] * a,
            bi.center[2] + axis[2] * a,
        ];
        let tol = VERTEX_TOL * (scale + t.abs());
        let reach = t + rmax + tol;
        let mut free = true;
        let mut examine = |k: usize| {
            if !free || hidden[k] || k == i || k == j {
                return;
            }
            if norm(sub(p, balls[k].center)) - balls[k].radius - t <= tol {
                free = false;
            }
        };
        if reach > 0.0 {
            near.for_each_near(p, reach, &mut examine);
        }
        let key = [i.min(j) as u32, i.max(j) as u32];
        if free && !have.contains(&key) {
            fail!(
                r,
                "pair {key:?}: the point {p:?} between them is nearer to them (distance {t:.6e}) than to any other ball, but they share no face"
            );
        }
    };
    if vis.len() <= PAIR_ALL_LIMIT {
        for a in 0..vis.len() {
            for b in a + 1..vis.len() {
                test_pair(vis[a], vis[b], r);
            }
        }
    } else {
        // More than PAIR_ALL_LIMIT visible balls are more than SAMPLE_BRUTE_LIMIT balls, and
        // above that `candidates` builds the grid (asserted below).
        let g = near.grid().expect("a grid above SAMPLE_BRUTE_LIMIT balls");
        for &i in &vis {
            let mut near = Vec::new();
            let range = if rmax > 0.0 { 4.0 * rmax } else { 2.0 * g.h };
            g.for_each_near(balls[i].center, range, |j| {
                if j > i && norm(sub(balls[j].center, balls[i].center)) <= range {
                    near.push(j)
                }
            });
            for j in near {
                test_pair(i, j, r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::ball::Ball;
    use crate::flat::Flat;
    use crate::check::fixtures::{assemble, expect_violation, tetra};
    use crate::diagram::NONE;

    #[test]
    fn missing_faces_fire() {
        // Drop face (0,1) of the tetrahedron (and its list entries): its midpoint is free.
        let mut d = tetra();
        let f = d.faces.iter().position(|f| f.balls == [0, 1]).unwrap();
        let mut rows = d.face_edges.rows();
        rows[f].clear();
        d.face_edges = Flat::from_rows(&rows);
        d.faces[f].balls = [2, 3];
        expect_violation(&d, "pair [0, 1]: the point");
        // Collinear equal balls without the face between the middle two.
        let balls: Vec<Ball> = [0.0, 3.0, 7.0]
            .iter()
            .map(|&x| Ball::new([x, 0.0, 0.0], 1.0))
            .collect();
        let d = assemble(
            balls,
            vec![],
            vec![],
            vec![([0, 1], vec![])],
            vec![NONE; 3],
            vec![false; 3],
            0,
        );
        expect_violation(&d, "pair [1, 2]: the point");
    }
}
