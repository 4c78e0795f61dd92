//! The checks of the balls' own records: stage 3 (hidden balls are contained in the ball that
//! hides them, and every contained ball is hidden) and stage 6 (each ball's face list names
//! exactly its faces, and a ball marked bounded has only bounded faces).
//!
//! Containment uses [`CONTAIN_TOL`], by brute force up to the check's limit and through the grid
//! above it; the face lists are exact.

use super::report::{fail, Report};
use super::vec3::{norm, sub};
use super::{Context, CONTAIN_TOL};

/// Stage 3 (see the module docs).
pub(super) fn check_hidden(ctx: &Context, r: &mut Report) {
    let d = ctx.d;
    let balls = ctx.balls;
    let n = balls.len();
    let scale = ctx.scale;
    let hidden = &ctx.hidden;
    let rmax = ctx.rmax;
    let ctol = CONTAIN_TOL * scale;
    let contains = |outer: usize, inner: usize| -> f64 {
        // > 0 when inner sticks out of outer
        norm(sub(balls[inner].center, balls[outer].center)) + balls[inner].radius
            - balls[outer].radius
    };
    for i in 0..n {
        let info = &d.ball_info[i];
        if !info.hidden() {
            continue;
        }
        let j = info.hidden_by as usize;
        if j >= n {
            fail!(r, "ball {i}: hidden_by {j} is no ball");
            continue;
        }
        if info.merged() {
            check_merged(ctx, i, j, r);
        } else {
            let out = contains(j, i);
            if !(out <= ctol) {
                fail!(r, "ball {i}: hidden_by {j}, but ball {j} does not contain it (sticks out by {out:.3e})");
            }
        }
        let mut k = i;
        let mut steps = 0;
        while hidden[k] && steps <= n {
            k = d.ball_info[k].hidden_by as usize;
            steps += 1;
        }
        if hidden[k] {
            fail!(
                r,
                "ball {i}: the hidden_by chain never reaches a non-hidden ball"
            );
        }
        if !d.ball_faces(i).is_empty() {
            fail!(r, "ball {i}: hidden but has {} faces", d.ball_faces(i).len());
        }
    }
    {
        let near = ctx.candidates(ctx.brute_limit);
        for i in 0..n {
            if hidden[i] {
                continue;
            }
            let mut examine = |j: usize| {
                if j == i || hidden[j] {
                    return;
                }
                let (bi, bj) = (&balls[i], &balls[j]);
                let same_centre = bi.center == bj.center;
                if contains(j, i) < -ctol || (same_centre && bi.radius <= bj.radius) {
                    fail!(
                        r,
                        "ball {i} {:?} r {} is inside ball {j} {:?} r {} but not hidden",
                        bi.center,
                        bi.radius,
                        bj.center,
                        bj.radius
                    );
                }
            };
            near.for_each_near(
                balls[i].center,
                (rmax - balls[i].radius).max(0.0) + ctol,
                &mut examine,
            );
        }
    }
}

/// A ball merged into ball `j` ([`crate::Options::merge_within`]): `j` is kept (merged into
/// none), their centres are within the tolerance and their radii too (the merging computes
/// that in floating point; here a relative 10⁻¹² more is allowed for another rounding of the
/// same distance), and `j` comes first in the order of the merging.
fn check_merged(ctx: &Context, i: usize, j: usize, r: &mut Report) {
    let (d, balls) = (ctx.d, ctx.balls);
    let within = d.merge_within();
    let (a, b) = (&balls[i], &balls[j]);
    let apart = norm(sub(a.center, b.center));
    if within.is_nan() || within <= 0.0 {
        fail!(r, "ball {i}: merged into {j}, but the build merged nothing (merge_within {within})");
    }
    if d.ball_info[j].merged() {
        fail!(r, "ball {i}: merged into {j}, which is merged itself");
    }
    let slack = within * (1.0 + 1e-12);
    if !(apart <= slack && (a.radius - b.radius).abs() <= slack) {
        fail!(r, "ball {i}: merged into {j}, but they are {apart:.3e} apart, radii {} and {} (merge_within {within})", a.radius, b.radius);
    }
    if crate::perturbation::priority(b, a).then(j.cmp(&i)) != std::cmp::Ordering::Less {
        fail!(r, "ball {i}: merged into {j}, which does not come first in the merging's order");
    }
}

/// Stage 6 (see the module docs), given which faces are unbounded (stage 5). Returns the number
/// of balls marked bounded.
pub(super) fn check_ball_faces(ctx: &Context, face_unbounded: &[bool], r: &mut Report) -> usize {
    let d = ctx.d;
    let n = d.balls.len();
    let nf = d.faces.len();
    let visible = &ctx.visible;
    let n_visible = ctx.n_visible;
    let mut expected = vec![0u32; n];
    for face in &d.faces {
        expected[face.balls[0] as usize] += 1;
        expected[face.balls[1] as usize] += 1;
    }
    let mut bounded = 0usize;
    let mut list: Vec<u32> = Vec::new();
    for i in 0..n {
        let info = &d.ball_info[i];
        if info.bounded() {
            bounded += 1;
        }
        let bf = d.ball_faces(i);
        if bf.len() as u32 != expected[i] {
            fail!(
                r,
                "ball {i}: ball_faces lists {} faces, but {} faces have it",
                bf.len(),
                expected[i]
            );
        }
        list.clear();
        list.extend_from_slice(bf);
        list.sort_unstable();
        if list.windows(2).any(|w| w[0] == w[1]) {
            fail!(r, "ball {i}: ball_faces lists a face twice: {:?}", bf);
        }
        for &f in bf {
            if !d.faces[f as usize].balls.contains(&(i as u32)) {
                fail!(
                    r,
                    "ball {i}: ball_faces lists face {f} {:?}, which is not its",
                    d.faces[f as usize].balls
                );
            }
            if info.bounded() && face_unbounded[f as usize] {
                fail!(r, "ball {i}: marked bounded, but its face {f} {:?} is unbounded (edge-less or with rays/lines)", d.faces[f as usize].balls);
            }
        }
        if visible[i] {
            if n_visible >= 2 && bf.is_empty() {
                fail!(
                    r,
                    "ball {i}: not hidden, {n_visible} balls visible, but it has no face"
                );
            }
            if n_visible == 1 && info.bounded() {
                fail!(
                    r,
                    "ball {i}: the only visible ball, its region is all space, but marked bounded"
                );
            }
        }
    }
    if d.ball_face_list().len() < 2 * nf {
        fail!(
            r,
            "counts: ball_face_list has {} entries, expected at least 2 x {nf}",
            d.ball_face_list().len()
        );
    }
    bounded
}

#[cfg(test)]
mod tests {
    use crate::ball::Ball;
    use crate::flat::Flat;
    use crate::check::fixtures::{assemble, expect_violation, tetra, tetra_with};
    use crate::diagram::{BallInfo, NONE};

    #[test]
    fn ball_violations_fire() {
        // Ball face list missing a face.
        let mut d = tetra();
        let mut rows = d.ball_faces.rows();
        rows[0].pop();
        d.ball_faces = Flat::from_rows(&rows);
        expect_violation(&d, "ball_faces lists 2 faces");

        // Ball face list naming a foreign face.
        let mut d = tetra();
        let off = d.ball_faces.start[3] as usize;
        d.ball_faces.items[off] = 0; // face (0,1)
        expect_violation(&d, "which is not its");

        // Bounded flag on an unbounded region.
        let mut d = tetra();
        d.ball_info[2].flags |= BallInfo::BOUNDED;
        expect_violation(&d, "marked bounded");

        // A hidden ball that is not contained.
        let d = tetra_with(vec![Ball::new([1.1, 1.0, 1.0], 0.6)], vec![0]);
        expect_violation(&d, "does not contain it");

        // A contained ball that is not hidden.
        let d = tetra_with(vec![Ball::new([1.1, 1.0, 1.0], 0.2)], vec![NONE]);
        expect_violation(&d, "is inside ball 0");

        // Two visible duplicates.
        let d = tetra_with(vec![Ball::new([1.0, 1.0, 1.0], 0.5)], vec![NONE]);
        expect_violation(&d, "is inside ball 0");

        // Two duplicates hiding each other.
        let d = tetra_with(vec![Ball::new([1.0, 1.0, 1.0], 0.5)], vec![0]);
        let mut d2 = d.clone();
        d2.ball_info[0].flags |= BallInfo::HIDDEN;
        d2.ball_info[0].hidden_by = 4;
        expect_violation(&d2, "never reaches");
        expect_violation(&d2, "uses hidden ball 0");

        // A hidden ball with hidden_by = NONE or itself.
        let mut d3 = d.clone();
        d3.ball_info[4].hidden_by = NONE;
        expect_violation(&d3, "is not another ball");
        let mut d3 = d.clone();
        d3.ball_info[4].hidden_by = 4;
        expect_violation(&d3, "is not another ball");
        let mut d3 = d.clone();
        d3.ball_info[4].flags &= !BallInfo::HIDDEN;
        expect_violation(&d3, "not hidden but hidden_by");

        // ball_info of the wrong length.
        let mut d = tetra();
        d.ball_info.pop();
        expect_violation(&d, "ball_info has 3 entries");

        // Only visible ball marked bounded.
        let one = assemble(
            vec![Ball::new([1.0, 2.0, 3.0], 1.0)],
            vec![],
            vec![],
            vec![],
            vec![NONE],
            vec![true],
            0,
        );
        expect_violation(&one, "only visible ball");
    }
}
