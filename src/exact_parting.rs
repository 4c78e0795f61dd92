//! Double tangent spheres, alone or at a tie, which the perturbation of the radii parts in two.
//!
//! Let gates a, b, c and a ball x have a double tangent sphere y₀ (event space, `minkowski.rs`)
//! that other balls may touch too. With v_k = y₀ − E_k, the gates' trisector passes y₀ along T,
//! η-orthogonal to every v_g. A ball z is *on the circle* of the gates when v_z lies in their
//! span (η(T, v_z) = 0: its touching direction is on the circle of theirs, as x's is); then
//! v_z = Σ μ_k v_k. Under the perturbation r_k → r_k + ε w_k, move along the trisector by
//! √ε s T (plus what the gates' tangencies fix at order ε). Expanding |p − c_k| to second
//! order, the gap of a ball on the circle is, at order ε and times t_z = (v_z)₄ > 0,
//!
//!   G_z(s) = B_z + A_z s², B_z = Σ μ_k t_k w_k − t_z w_z, A_z = (1 − Σ μ_k) η(T, T) / 2,
//!
//! (the gates' own G vanish, which fixes the order-ε motion), while a ball off the circle has a
//! gap of order √ε, s η(T, v_z) up to a positive factor: it changes side at s = 0. So along the
//! trisector, near y₀, the ball on the circle touches at s² = −B_z / A_z, the two spheres its
//! double sphere with the gates parts into; it is clear between them when A_z < 0 (its gap
//! curves down: the gates have an edge only there) and outside them when A_z > 0. B_z is a
//! linear form in the weights w, whose sign is that of the term of the first ball in the
//! order of `perturbation::priority`, as every decision of the perturbation.
//!
//! The part of the motion along T is the same for every ball, so where a parted sphere lies,
//! and which of two parted spheres comes first, are comparisons of these s² alone; the labels
//! of a quadruple's parted spheres follow its line's direction n (`exact_sphere.rs`), which at
//! a double root is along T.

use crate::ball::Ball;
use crate::exact::Dyadic;
use crate::exact_sphere::{cross4, dot, eta, line_direction, lower, scaled_double_root, scaled_gap, times, Event};
use crate::perturbation::priority;
use glam::DVec4;
use std::cmp::Ordering;

/// A linear form in the perturbation's weights: a coefficient per ball.
#[derive(Clone)]
pub(crate) struct Growth(Vec<(Ball, Dyadic)>);

impl Growth {
    fn scaled(&self, k: &Dyadic) -> Growth {
        Growth(self.0.iter().map(|(b, c)| (*b, c.mul(k))).collect())
    }

    fn minus(&self, other: &Growth) -> Growth {
        Growth(self.0.iter().cloned().chain(other.0.iter().map(|(b, c)| (*b, c.neg()))).collect())
    }

    /// The sign for infinitesimal weights falling off steeply in the order of [`priority`]:
    /// that of the first ball's summed coefficient that is not zero.
    pub(crate) fn sign(&self) -> Ordering {
        let mut terms = self.0.clone();
        terms.sort_by(|x, y| priority(&x.0, &y.0));
        let mut i = 0;
        while i < terms.len() {
            let mut sum = terms[i].1.clone();
            let mut j = i + 1;
            while j < terms.len() && priority(&terms[i].0, &terms[j].0) == Ordering::Equal {
                sum = sum.add(&terms[j].1);
                j += 1;
            }
            if sum.sign() != Ordering::Equal {
                return sum.sign();
            }
            i = j;
        }
        Ordering::Equal
    }
}

/// The trisector of three gates at a double tangent sphere y₀ they have with another ball,
/// held exactly.
pub(crate) struct TrisectorTie {
    /// y₀ = y / s with s > 0.
    y: Event,
    s: Dyadic,
    gates: [Ball; 3],
    /// s (y₀ − E_g) per gate.
    v: [Event; 3],
    /// T, η-orthogonal to every v_g: the trisector's direction at y₀.
    tangent: Event,
    /// A coordinate whose 3×3 minor of the v_g is not zero, for Cramer's rule, and that minor.
    column: usize,
    det: Dyadic,
    /// The sign of η(T, T) (positive on a trisector that is not singular).
    tangent_norm: Ordering,
}

/// A ball on the circle of a [`TrisectorTie`]'s gates, with its gap's two coefficients, each up
/// to a positive factor common to the tie: `a` of s² and `b`, a linear form in the weights.
pub(crate) struct CircleBall {
    a: Dyadic,
    b: Growth,
}

impl TrisectorTie {
    /// The tie along the trisector of `gates` at their double tangent sphere with `x`; `None`
    /// when the four have no double root, or the trisector is singular there.
    pub(crate) fn new(gates: [&Ball; 3], x: &Ball) -> Option<TrisectorTie> {
        let (mut y, mut s) = scaled_double_root([gates[0], gates[1], gates[2], x])?;
        if s.sign() == Ordering::Less {
            y = std::array::from_fn(|k| y[k].neg());
            s = s.neg();
        }
        let v = [scaled_gap(&y, &s, gates[0])?, scaled_gap(&y, &s, gates[1])?, scaled_gap(&y, &s, gates[2])?];
        let tangent = cross4(&[lower(&v[0]), lower(&v[1]), lower(&v[2])]);
        let tangent_norm = eta(&tangent, &tangent).sign();
        let minors = cross4(&v);
        let column = (0..4).find(|&c| minors[c].sign() != Ordering::Equal)?;
        if tangent_norm == Ordering::Equal {
            return None;
        }
        let det = minors[column].clone();
        Some(TrisectorTie { y, s, gates: [*gates[0], *gates[1], *gates[2]], v, tangent, column, det, tangent_norm })
    }

    /// The double sphere y₀, rounded.
    pub(crate) fn point(&self) -> DVec4 {
        DVec4::from_array(std::array::from_fn(|k| self.y[k].ratio(&self.s)))
    }

    /// T, rounded and normalised.
    pub(crate) fn tangent_f64(&self) -> DVec4 {
        let t = DVec4::from_array(std::array::from_fn(|k| self.tangent[k].approx()));
        t / t.length()
    }

    /// The sign of η(T, v_z): how ball z's gap changes moving along +T from y₀ (`Equal`: z is
    /// on the gates' circle, its gap changes at second order only).
    pub(crate) fn rate(&self, z: &Ball) -> Option<Ordering> {
        Some(eta(&self.tangent, &scaled_gap(&self.y, &self.s, z)?).sign())
    }

    /// Ball z's gap coefficients, when it touches y₀ from outside and is on the gates' circle.
    pub(crate) fn circle_ball(&self, z: &Ball) -> Option<CircleBall> {
        let vz = scaled_gap(&self.y, &self.s, z)?;
        if eta(&self.tangent, &vz).sign() != Ordering::Equal || eta(&vz, &vz).sign() != Ordering::Equal || vz[3].sign() != Ordering::Greater {
            return None;
        }
        // μ_k = D_k / D, D_k the minor with v_k replaced by v_z.
        let minor_with = |k: usize| {
            let mut rows = self.v.clone();
            rows[k] = vz.clone();
            cross4(&rows)[self.column].clone()
        };
        let d = [minor_with(0), minor_with(1), minor_with(2)];
        // A D = D − Σ D_k; B s D = Σ D_k (s t_k) w_k − D (s t_z) w_z. Both are multiplied by
        // the sign of D, and A by that of η(T, T), so that their signs are A's and B's.
        let d_sign = self.det.sign();
        let a = self.det.sub(&d[0]).sub(&d[1]).sub(&d[2]);
        let a = signed(&signed(&a, d_sign), self.tangent_norm);
        let mut b: Vec<(Ball, Dyadic)> = (0..3).map(|k| (self.gates[k], d[k].mul(&self.v[k][3]))).collect();
        b.push((*z, self.det.mul(&vz[3]).neg()));
        Some(CircleBall { a, b: Growth(b).scaled(&signed(&Dyadic::from_f64(1.0)?, d_sign)) })
    }

    /// The label, among the spheres of `quad` (sorted, as a vertex holds them), of its parted
    /// sphere on the `side` of y₀ along T (`Greater`: +T); `None` when its line is not defined.
    pub(crate) fn label_on_side(&self, side: Ordering, quad: [&Ball; 4]) -> Option<u32> {
        let n = line_direction(quad)?;
        match times(side, dot(&self.tangent, &n).sign()) {
            Ordering::Greater => Some(1),
            Ordering::Less => Some(0),
            Ordering::Equal => None,
        }
    }

    /// The side of y₀ along T that the parted sphere `label` of `quad` is on: the inverse of
    /// [`TrisectorTie::label_on_side`].
    pub(crate) fn side_of_label(&self, label: u32, quad: [&Ball; 4]) -> Option<Ordering> {
        let along = dot(&self.tangent, &line_direction(quad)?).sign();
        (along != Ordering::Equal).then(|| if label == 1 { along } else { along.reverse() })
    }
}

impl CircleBall {
    /// The sign of the gap's curvature along the trisector: `Less` where it curves down.
    pub(crate) fn curve(&self) -> Ordering {
        self.a.sign()
    }

    /// The sign of the perturbed gap at y₀ itself (s = 0): `Greater` when the ball is clear
    /// (`perturbation::perturbed_side_at_double_root` decides the same on its own).
    #[cfg(test)]
    pub(crate) fn clear_at_tie(&self) -> Ordering {
        self.b.sign()
    }

    /// Whether the ball touches the perturbed trisector near y₀: s² = −B / A > 0.
    pub(crate) fn parts(&self) -> bool {
        times(self.b.sign(), self.a.sign()) == Ordering::Less
    }

    /// Whether an edge of the gates arriving from outside meets this ball near y₀: its gap
    /// curves up (so it is clear of the trisector farther out) and the perturbation has it
    /// reach in at the tie, so that it touches the trisector at ±s, where the edge ends.
    pub(crate) fn meets_arriving_edge(&self) -> bool {
        self.curve() == Ordering::Greater && self.parts()
    }

    /// How this ball's s² compares with `other`'s (both [`CircleBall::parts`]): `Less` when it
    /// touches the trisector nearer y₀.
    pub(crate) fn cmp_touch(&self, other: &CircleBall) -> Ordering {
        // −B_x / A_x + B_y / A_y = (B_y A_x − B_x A_y) / (A_x A_y).
        let numerator = other.b.scaled(&self.a).minus(&self.b.scaled(&other.a));
        times(numerator.sign(), times(self.a.sign(), other.a.sign()))
    }

    /// The sign of this ball's gap at the spheres where `other` touches the trisector (its
    /// s²): `Greater` when it is clear of them.
    pub(crate) fn gap_where_touches(&self, other: &CircleBall) -> Ordering {
        // B_z + A_z (−B_o / A_o) = (B_z A_o − A_z B_o) / A_o.
        let numerator = self.b.scaled(&other.a).minus(&other.b.scaled(&self.a));
        times(numerator.sign(), other.a.sign())
    }
}

/// x times the sign `sign` (zero for `Equal`).
fn signed(x: &Dyadic, sign: Ordering) -> Dyadic {
    match sign {
        Ordering::Greater => x.clone(),
        Ordering::Less => x.neg(),
        Ordering::Equal => Dyadic::zero(),
    }
}

#[cfg(test)]
#[path = "exact_parting_tests.rs"]
mod tests;
