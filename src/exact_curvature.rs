//! Which way a ball's gap bends along an edge where it only touches it: at a double root.
//!
//! Three gates' trisector, in event space, is the conic C of the events y with
//! η(y - E_a, y - E_a) = 0 in the plane P of the two equations that make the other gates'
//! tangencies equal to a's. A fourth ball x's power π_x(y) = η(y - E_x, y - E_x) equals
//! π_x - π_a on C, an affine function, so it vanishes on C where the line {π_x = π_a} of P
//! meets C; at a double root of the four balls that line is tangent to C at y, and π_x keeps
//! one sign on C near y (the gap, |p - c_x| - r_x - ρ, has the sign of the power for a sphere
//! outside x). That sign is the one of its second derivative along C: with y(t) on C,
//! y' = T and y'' = K, d²π_x/dt² = -2 η(K, E_x - E_a).
//!
//! T is η-orthogonal to the two differences that span P's equations and to y - E_a (the
//! derivative of the cone's equation). Differentiating η(y - E_a, y') = 0 once more gives
//! η(T, T) + η(K, y - E_a) = 0 with K in P's directions, which T and any other direction N of
//! P span; the part of K along T changes nothing (η(T, E_x - E_a) = 0 at a double root), so
//! K = -η(T, T) / η(N, y - E_a) · N, and the gap's curvature has the sign of
//! η(T, T) · η(N, E_x - E_a) · η(N, y - E_a).

use crate::ball::Ball;
use crate::exact::Dyadic;
use crate::exact_sphere::{cross4, eta, event, lower, scaled_double_root, scaled_gap, sub, times, Event};
use std::cmp::Ordering;

/// The sign of the second derivative of `other`'s gap along the trisector of `gates`, at the
/// double tangent sphere of the four: `Greater` when the ball stays clear on both sides (the
/// edge passes it), `Less` when it reaches in on both sides (no edge of the gates near there).
/// `None` when the four balls have no double root, or the sign is zero (the trisector itself
/// degenerate there, or a contact of higher order).
pub(crate) fn gap_curvature_at_double_root(gates: [&Ball; 3], other: &Ball) -> Option<Ordering> {
    let (y, s) = scaled_double_root([gates[0], gates[1], gates[2], other])?;
    let [ea, eb, ec] = [event(gates[0])?, event(gates[1])?, event(gates[2])?];
    let ex = event(other)?;
    // y - E_a = w / s.
    let w = scaled_gap(&y, &s, gates[0])?;
    let (db, dc) = (sub(&eb, &ea), sub(&ec, &ea));
    let tangent = cross4(&[lower(&db), lower(&dc), lower(&w)]);
    let tangent_norm = eta(&tangent, &tangent).sign();
    // Another direction of P: orthogonal, in the Euclidean sense, to a coordinate axis; the
    // first one that is not along the tangent (η(N, y - E_a) ≠ 0; η(T, y - E_a) = 0).
    let (off_plane, to_ball) = (0..4).find_map(|k| {
        let mut axis: Event = std::array::from_fn(|_| Dyadic::zero());
        axis[k] = Dyadic::from_f64(1.0)?;
        let n = cross4(&[lower(&db), lower(&dc), axis]);
        let off = eta(&n, &w).sign();
        (off != Ordering::Equal).then(|| (times(off, s.sign()), eta(&n, &sub(&ex, &ea)).sign()))
    })?;
    match times(times(tangent_norm, to_ball), off_plane) {
        Ordering::Equal => None,
        sign => Some(sign),
    }
}

/// The signs of λ_k in [u_x, 1] = Σ λ_k [u_k, 1] at the double tangent sphere y of the gates
/// and `other` (x), u_k being the unit vector from y's centre towards ball k's: the affine
/// coordinates of x's touching direction among the gates', which the perturbation of the radii
/// weighs (`perturbation.rs`).
///
/// At a double root the four tangencies' gradients, η(y - E_k, ·), are dependent, so
/// v_x = Σ μ_k v_k with v_k = y - E_k; and [u_k, 1] is v_k with its space part negated, over
/// t_k = ρ + r_k (the fourth coordinate of v_k), so λ_k = μ_k t_x / t_k. `None` when the four
/// balls have no double root, the gates' v_k are dependent (their trisector singular there), or
/// a t_k is zero (a sphere touching a ball at a single point, where u_k is not defined).
pub(crate) fn direction_signs_at_double_root(gates: [&Ball; 3], other: &Ball) -> Option<[Ordering; 3]> {
    let (y, s) = scaled_double_root([gates[0], gates[1], gates[2], other])?;
    // s v_k = y·s - s E_k: scaled alike, which changes no μ_k and no ratio t_x / t_k.
    let v = [scaled_gap(&y, &s, gates[0])?, scaled_gap(&y, &s, gates[1])?, scaled_gap(&y, &s, gates[2])?];
    let vx = scaled_gap(&y, &s, other)?;
    // Cramer's rule on a column set where the gates' minor is not zero: μ_k = D_k / D, D_k with
    // v_k replaced by v_x.
    let minors = cross4(&v);
    let column = (0..4).find(|&c| minors[c].sign() != Ordering::Equal)?;
    let d = minors[column].sign();
    let t_x = vx[3].sign();
    let sign_of = |k: usize| -> Option<Ordering> {
        let mut rows = v.clone();
        rows[k] = vx.clone();
        let mu = times(cross4(&rows)[column].sign(), d);
        let t_k = v[k][3].sign();
        (t_k != Ordering::Equal && t_x != Ordering::Equal).then(|| times(mu, times(t_x, t_k)))
    };
    Some([sign_of(0)?, sign_of(1)?, sign_of(2)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ball(x: f64, y: f64, z: f64, r: f64) -> Ball {
        Ball::new([x, y, z], r)
    }

    /// Balls 0, 2, 3 and 5 of `tests/double_root.rs` have a double tangent sphere at
    /// (1.75, 1.25, 0.875), radius 1.375. Along each trisector of three of them, the fourth's gap
    /// 10⁻⁶ from that point either way along the curve, in 50-digit arithmetic (mpmath, Newton
    /// on the three tangencies): +6.7e-11 for gates 2, 3, 5 (ball 0 stays clear), +9.1e-11 for
    /// 0, 3, 5, -2.1e-11 for 0, 2, 5 and -3.5e-11 for 0, 2, 3; the same on both sides.
    #[test]
    fn curvature_signs_agree_with_the_gaps_beside_a_double_root() {
        let b = [
            ball(1.5, 2.5, -0.5, 0.5),
            ball(2.5, 1.5, 2.0, 0.0),
            ball(-0.5, 0.5, 1.0, 1.0),
            ball(3.5, 3.5, 0.5, 1.5),
        ];
        let clear = |gates: [usize; 3], x: usize| gap_curvature_at_double_root(gates.map(|g| &b[g]), &b[x]);
        assert_eq!(clear([1, 2, 3], 0), Some(Ordering::Greater));
        assert_eq!(clear([0, 2, 3], 1), Some(Ordering::Greater));
        assert_eq!(clear([0, 1, 3], 2), Some(Ordering::Less));
        assert_eq!(clear([0, 1, 2], 3), Some(Ordering::Less));
        // The order of the gates changes nothing.
        assert_eq!(clear([3, 1, 2], 0), Some(Ordering::Greater));
        assert_eq!(clear([2, 1, 0], 3), Some(Ordering::Less));
    }

    #[test]
    fn no_double_root_no_answer() {
        let b = [ball(0.0, 0.0, 0.0, 1.0), ball(3.0, 0.0, 0.0, 1.0), ball(0.0, 3.0, 0.0, 1.0), ball(0.0, 0.0, 3.0, 1.2)];
        assert_eq!(gap_curvature_at_double_root([&b[0], &b[1], &b[2]], &b[3]), None);
    }
}
