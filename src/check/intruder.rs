//! The test every sampled point of an edge or edge-less face goes through (stages 8 and 9): the
//! deepest ball closer to the point than its distance `t`, beyond the vertex tolerance.
//!
//! Samples are many per piece, so the grid takes over from brute force at
//! [`SAMPLE_BRUTE_LIMIT`] balls already.

use super::grid::Candidates;
use super::vec3::{norm, sub};
use super::{Context, SAMPLE_BRUTE_LIMIT, VERTEX_TOL};

/// Finds the balls that intrude on sampled points.
pub(super) struct Intruders<'a> {
    ctx: &'a Context<'a>,
    near: Candidates,
}

impl<'a> Intruders<'a> {
    pub(super) fn new(ctx: &'a Context<'a>) -> Self {
        Intruders {
            ctx,
            near: ctx.candidates(ctx.brute_limit.min(SAMPLE_BRUTE_LIMIT)),
        }
    }

    /// The visible ball not in `exclude` that is closest to `p` by more than the tolerance
    /// below `t`, with its (negative) slack; `None` when there is none.
    pub(super) fn worst(&self, p: [f64; 3], t: f64, exclude: &[u32]) -> Option<(usize, f64)> {
        let mut w: Option<(usize, f64)> = None;
        self.for_each_slack(p, t, exclude, |j, slack, tol| {
            if slack < -tol && w.map_or(true, |(_, s)| slack < s) {
                w = Some((j, slack));
            }
        });
        w
    }

    /// Whether every visible ball not in `exclude` is farther from `p` than `t` by more than
    /// the tolerance: then `p` is a point of the diagram's piece of the excluded balls.
    pub(super) fn is_free(&self, p: [f64; 3], t: f64, exclude: &[u32]) -> bool {
        let mut free = true;
        self.for_each_slack(p, t, exclude, |_, slack, tol| free &= slack > tol);
        free
    }

    /// Calls `f(j, slack, tol)` for the visible balls j not in `exclude` that can come within
    /// the tolerance `tol` of the sphere of radius `t` at `p`, with slack = |p − c_j| − r_j − t
    /// (the others are farther than the tolerance).
    fn for_each_slack(&self, p: [f64; 3], t: f64, exclude: &[u32], mut f: impl FnMut(usize, f64, f64)) {
        let ctx = self.ctx;
        let (balls, hidden) = (ctx.balls, &ctx.hidden);
        let tol = VERTEX_TOL * (ctx.scale + t.abs());
        let reach = t + ctx.rmax + tol;
        if !(reach > 0.0) {
            return;
        }
        self.near.for_each_near(p, reach, &mut |j: usize| {
            if !hidden[j] && !exclude.contains(&(j as u32)) {
                f(j, norm(sub(p, balls[j].center)) - balls[j].radius - t, tol);
            }
        });
    }
}
