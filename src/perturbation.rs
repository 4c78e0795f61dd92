//! How exact ties are broken: a symbolic perturbation of the radii.
//!
//! Five or more balls can touch one empty sphere exactly (lattices, symmetric molecules). The
//! diagram is then defined as the limit of the diagram of the balls with every radius r_i grown
//! to r_i + ε w_i, ε → 0, with weights 1 = w_first ≫ w_second ≫ … > 0 in the lexicographic order
//! of the balls' (x, y, z, r) — an order of the values, so that a permutation of the input
//! perturbs the same way. In that limit the tied vertices become distinct vertices at one point,
//! joined by edges of length zero, and every decision below is the sign the perturbed balls give.
//!
//! First order is enough. Let a sphere (p, ρ) touch balls k = 1..4 and a fifth ball x, with
//! u_k the unit vector from p towards c_k. Keeping the four tangencies |c_k - p| - r_k = ρ while
//! the radii move gives [u_k, 1]·(dp, dρ) = -dr_k, and the gap of x,
//! f = |c_x - p| - r_x - ρ, changes by df = -dr_x + Σ λ_k dr_k, where λ are the affine
//! coordinates of u_x in the tetrahedron of the u_k: [u_x, 1] = Σ λ_k [u_k, 1]. So f/ε is
//! -w_x + Σ λ_k w_k, whose sign is that of the term of the first ball in the order with a
//! non-zero coefficient — x's own coefficient is -1, so there always is one.
//!
//! Seen from the tied point, a vertex of the perturbed balls is a tetrahedron of the u's whose
//! lifted plane (u_k, w_k) passes above every other lifted u: the tied vertices form a regular
//! triangulation of the tied balls' directions, so they fit together into a valid diagram.
//!
//! The same coefficients say which way along an edge a tied ball lies. On the edge of the
//! balls but the one in slot s, leaving it, the gap of ball x changes at the rate
//! -λ_s [u_s, 1]·(dp, dρ), and leaving ball s means [u_s, 1]·(dp, dρ) < 0: x is met just ahead
//! when λ_s < 0 and was passed just behind when λ_s > 0.

use crate::ball::Ball;
use crate::exact_sphere::ExactSphere;
use std::cmp::Ordering;

/// The order in which balls' perturbations dominate: lexicographic in (x, y, z, r), the first
/// grown most. Balls that differ in nothing are duplicates, of which the build keeps one.
pub(crate) fn priority(a: &Ball, b: &Ball) -> Ordering {
    let key = |b: &Ball| [b.center[0], b.center[1], b.center[2], b.radius];
    let (ka, kb) = (key(a), key(b));
    (0..4).map(|k| ka[k].total_cmp(&kb[k])).find(|o| o.is_ne()).unwrap_or(Ordering::Equal)
}

/// Where `other` is relative to tangent sphere `label` of `balls` under the perturbation:
/// `Greater` when it reaches in, `Less` when it is clear; never `Equal`. `None` when the four
/// balls have no such sphere or infinitely many, or the sphere touches one of them at a single
/// point (a time gap of zero, where the directions u_k are not defined).
pub(crate) fn perturbed_side(balls: [&Ball; 4], label: u32, other: &Ball) -> Option<Ordering> {
    let sphere = ExactSphere::new(balls, label)?;
    match sphere.side(other)? {
        Ordering::Equal => tie_side(&sphere, balls, other),
        decided => Some(decided),
    }
}

/// [`perturbed_side`] for a ball known to touch the sphere exactly.
fn tie_side(sphere: &ExactSphere, balls: [&Ball; 4], other: &Ball) -> Option<Ordering> {
    let own = sphere.replaced_determinant_sign(None, other)?;
    if own == Ordering::Equal {
        return None;
    }
    let mut order: Vec<Option<usize>> = (0..4).map(Some).chain([None]).collect();
    let ball_of = |k: Option<usize>| k.map_or(other, |k| balls[k]);
    order.sort_by(|&a, &b| priority(ball_of(a), ball_of(b)));
    for slot in order {
        let Some(k) = slot else {
            // Its own growth decides: it reaches in.
            return Some(Ordering::Greater);
        };
        match crate::exact_sphere::times(sphere.replaced_determinant_sign(Some(k), other)?, own) {
            // λ_k > 0: ball k's growth moves the sphere away from `other`.
            Ordering::Greater => return Some(Ordering::Less),
            Ordering::Less => return Some(Ordering::Greater),
            Ordering::Equal => {}
        }
    }
    unreachable!("the order holds `other` itself")
}

/// Which way along an edge a ball tied with a vertex lies: the edge of the vertex's balls but
/// the one in slot `start`, leaving that ball; `other` touches the vertex's sphere exactly.
/// `Greater`: it is met just ahead (the perturbed edge ends at it within the tie);
/// `Less`: it was passed just behind; `Equal`: its direction lies in the plane of the three
/// gates' directions, where first order does not decide. `None` as for [`perturbed_side`].
pub(crate) fn tied_ball_ahead(balls: [&Ball; 4], label: u32, start: usize, other: &Ball) -> Option<Ordering> {
    let sphere = ExactSphere::new(balls, label)?;
    let own = sphere.replaced_determinant_sign(None, other)?;
    if own == Ordering::Equal {
        return None;
    }
    // λ_start < 0: ahead.
    Some(crate::exact_sphere::times(sphere.replaced_determinant_sign(Some(start), other)?, own).reverse())
}

/// [`perturbed_side`] for a ball tied with three gates along their whole edge: its event an
/// affine combination E_x = Σ λ_k E_k of theirs (Σ λ_k = 1; equal balls with cocircular
/// centres). Then E_x - y = Σ λ_k (E_k - y) at every sphere y of the edge, so the directions
/// obey [u_x, 1] = Σ λ'_k [u_k, 1] with λ'_k positive multiples of λ_k, and the perturbed gap
/// has the sign of -w_x + Σ λ_k w_k everywhere on the edge: `Greater` when the ball reaches into
/// the edge's spheres (the edge does not exist), `Less` when it is clear. `None` when the
/// events are not so dependent, or the gates' own are.
pub(crate) fn perturbed_side_along(gates: [&Ball; 3], other: &Ball) -> Option<Ordering> {
    Some(side_by_first_growth(gates, other, crate::exact_sphere::affine_coordinate_signs(gates, other)?))
}

/// [`perturbed_side`] for a ball whose gap along the edge of `gates` has a double zero: it and
/// the gates have a double tangent sphere, its touching direction there coplanar with theirs.
/// Moving along the edge changes the gap only at second order there, and the gates'
/// tangencies fix the rest of the sphere's first-order motion, so the perturbed gap near that
/// point is, to first order, -w_x + Σ λ_k w_k over the gates alone. `Less`: the ball stays
/// clear of the perturbed edge near the point, where its gap curves up; `Greater`: it reaches
/// in, and the double sphere parts into two, close together. `None` when the four balls have
/// no double root or a direction is not defined there
/// ([`crate::exact_curvature::direction_signs_at_double_root`]).
pub(crate) fn perturbed_side_at_double_root(gates: [&Ball; 3], other: &Ball) -> Option<Ordering> {
    Some(side_by_first_growth(gates, other, crate::exact_curvature::direction_signs_at_double_root(gates, other)?))
}

/// The sign of -w_x + Σ λ_k w_k over three gates, given the signs of the λ_k: that of the term
/// of the first ball in the order of [`priority`] with a non-zero coefficient (`other`'s own
/// is -1). `Greater`: `other` reaches in; `Less`: it is clear.
fn side_by_first_growth(gates: [&Ball; 3], other: &Ball, signs: [Ordering; 3]) -> Ordering {
    let mut order: Vec<Option<usize>> = (0..3).map(Some).chain([None]).collect();
    let ball_of = |k: Option<usize>| k.map_or(other, |k| gates[k]);
    order.sort_by(|&a, &b| priority(ball_of(a), ball_of(b)));
    for slot in order {
        let Some(k) = slot else { return Ordering::Greater };
        match signs[k] {
            Ordering::Greater => return Ordering::Less,
            Ordering::Less => return Ordering::Greater,
            Ordering::Equal => {}
        }
    }
    unreachable!("the order holds `other` itself")
}

#[cfg(test)]
#[path = "perturbation_tests.rs"]
mod tests;
