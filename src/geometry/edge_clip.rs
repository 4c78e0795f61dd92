//! Cutting the unbounded part of an edge at the bound sphere.
//!
//! An unbounded edge (a Ray or a Line) is kept from where it first enters the bound ball to where
//! it last leaves it, in the edge's direction: the hull of its intersection with the ball (a
//! conic meets a sphere in at most four points, so an excursion outside and back in between is
//! kept). Past the distance L = |V − centre| + radius from the conic's vertex V the curve never
//! returns, since on an open conic the distance from V grows monotonically with |θ|. Between,
//! the curve is sampled uniformly in its signed distance from V and the crossings are refined
//! by bisection; a crossing pair closer together than one sample step (a graze) can be missed.

use super::conic::Conic;
use super::Bound;
use glam::DVec3;

/// Samples of the signed distance from the vertex per clip search.
const SAMPLES: usize = 512;
/// Bisection steps refining a crossing (the interval halves each step).
const REFINE: usize = 80;

/// The part of an open conic's parameter interval from `from` towards `to` that lies in the
/// hull of its intersection with the bound ball. `open_from`/`open_to` mark ends at infinity
/// (their values only give the direction). `None` when that part misses the ball.
pub(crate) fn clip(conic: &Conic, from: f64, to: f64, open_from: bool, open_to: bool, bound: &Bound) -> Option<(f64, f64)> {
    let centre = DVec3::from_array(bound.center);
    let radius = bound.radius;
    if !radius.is_finite() || radius < 0.0 || !centre.is_finite() {
        return None;
    }
    let dir = if to >= from { 1.0 } else { -1.0 };
    let reach = (conic.vertex - centre).length() + radius;
    let nu_from = if open_from { -dir * reach } else { conic.distance_at(from) };
    let nu_to = if open_to { dir * reach } else { conic.distance_at(to) };
    if (nu_to - nu_from) * dir < 0.0 {
        return None; // a ray that starts beyond the reach and heads away
    }
    let inside = |nu: f64| (conic.point(conic.param_at_distance(nu)) - centre).length() <= radius;
    let at = |i: usize| nu_from + (nu_to - nu_from) * i as f64 / SAMPLES as f64;
    let first = (0..=SAMPLES).find(|&i| inside(at(i)))?;
    let last = (0..=SAMPLES).rev().find(|&i| inside(at(i)))?;
    let entry = if first == 0 { nu_from } else { crossing(&inside, at(first - 1), at(first)) };
    let exit = if last == SAMPLES { nu_to } else { crossing(&inside, at(last + 1), at(last)) };
    let param = |nu: f64, exact: f64, keep: bool| if keep { exact } else { conic.param_at_distance(nu) };
    Some((param(entry, from, first == 0 && !open_from), param(exit, to, last == SAMPLES && !open_to)))
}

/// The crossing between an outside sample and an inside one, ending on the inside side.
fn crossing(inside: &impl Fn(f64) -> bool, mut outside_nu: f64, mut inside_nu: f64) -> f64 {
    for _ in 0..REFINE {
        let mid = 0.5 * (outside_nu + inside_nu);
        if mid == outside_nu || mid == inside_nu {
            break;
        }
        if inside(mid) {
            inside_nu = mid;
        } else {
            outside_nu = mid;
        }
    }
    inside_nu
}
