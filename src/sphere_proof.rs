//! A proof that a floating-point tangent sphere lies close to a true one, and how close: a
//! contraction test on the tangency equations with error bounds for every rounding in it.
//!
//! A sphere (p, t) (centre, signed radius) is tangent to the balls of events e_i = (c_i, w_i),
//! w_i = -r_i, when |p - c_i| + w_i = t for i = 0..3. Differences of those equations leave
//! three in the centre alone:
//!
//!   g_i(p) = |p - c_a| - |p - c_b| + (w_a - w_b) = 0,  (a, b) = (i, b_i), i = 1..3,
//!
//! with b_i = 0, or an earlier ball of which ball i is a near duplicate: as in the solver
//! (`tangent.rs`), two copies 10⁻¹² apart are compared with each other directly, so that their
//! equation is small but not lost among the others' digits. The pairs join all four balls,
//! so g = 0 makes the four equations agree, and t = |p - c_0| + w_0. Take the box
//! B = {x : |x - p|∞ <= w} around the solver's centre p, a matrix C (here the inverse of
//! g'(p), in doubles) and T(x) = x - C g(x). When
//! |C g(p)|∞ <= η and |I - C g'(x)|∞ <= κ < 1 on all of B, with η + κ w <= w, T maps B into
//! itself and contracts it, so g has exactly one zero in B (the fixed point; C is then
//! nonsingular). This is Krawczyk's test in the form with norms (R. E. Moore, "A test for
//! existence of solutions to nonlinear systems", SIAM J. Numer. Anal. 14 (1977) 611–615).
//!
//! η and κ are computed in doubles, and each rounding in them is bounded from above: η from the
//! residual and its rounding error; κ from I - C g'(p) (its rounding, and that of g'(p) itself)
//! plus how far g' can move across B, row by row ([`Local::kappa_across`]). Every bound is of a
//! handful of operations on non-negative numbers, and a relative slack of 10⁻¹⁰ on η and κ
//! covers their own rounding many times over.
//!
//! Far from its balls (a hull vertex 10⁴ Å out whose balls span 20 Å) g'(p) is nearly singular
//! and C 10⁷ large, and the rounding of g(p) in doubles, 10⁻¹¹ there, grows past any box the
//! emptiness test allows; so does that of a copies' equation, whose row is 10⁻¹² long. Such a
//! sphere is tried again with |p - c_a| - |p - c_b| from the exact difference of the squares
//! ([`exact_residuals`]).

use crate::exact::Dyadic;
use glam::{DMat3, DVec3, DVec4};

/// The unit roundoff of doubles.
const U: f64 = f64::EPSILON / 2.0;

/// The relative slack on η and κ for their own rounding (a few dozen operations of at most
/// 2⁻⁵³ each).
const SLACK: f64 = 1.0 + 1e-10;

/// If the tangency equations of `events` have exactly one solution whose centre lies in the
/// box of half-width `w` around `y`'s, proven: a bound on how far that true sphere is from `y`,
/// |p* - p|₂ + |t* - t|. `None` proves nothing. (The tests' entry: the build asks
/// [`first_proven_box`] with three boxes.)
#[cfg(test)]
pub(crate) fn sphere_moves_at_most(events: &[DVec4; 4], y: DVec4, w: f64) -> Option<f64> {
    first_proven_box(events, y, &[w], |_| true).map(|(_, moved)| moved)
}

/// For each half-width w of `boxes` in turn, whether the tangency equations of `events` have
/// exactly one solution whose centre lies in the box of half-width w around `y`'s, and a bound
/// on how far that true sphere is from `y` (|p* - p|₂ + |t* - t|): the first w for which that
/// is proven and `accept` takes the bound, with the bound. `None` proves nothing. The Jacobian, its inverse and the
/// residuals are made once for all the boxes, the exact residuals only if a box needs them.
pub(crate) fn first_proven_box(events: &[DVec4; 4], y: DVec4, boxes: &[f64], accept: impl Fn(f64) -> bool) -> Option<(f64, f64)> {
    if !y.is_finite() {
        return None;
    }
    let local = Local::at(events, y.truncate(), pairs_of(events))?;
    let (fast, fast_error) = local.residuals(events);
    let mut exact = None;
    let f0_bound = radius_residual_bound(events[0], y, local.length[0]);
    for &w in boxes.iter().filter(|&&w| w > 0.0) {
        let proven = local.contracts(w, fast, fast_error)
            || exact
                .get_or_insert_with(|| exact_residuals(events, y.truncate(), &local))
                .is_some_and(|(g, error)| local.contracts(w, g, error));
        let moved = motion_within(w, f0_bound);
        if proven && accept(moved) {
            return Some((w, moved));
        }
    }
    None
}

/// A bound on |f_0(y)| = ||p - c_0| + w_0 - t|, the computed sphere's own miss of ball 0, from
/// `length0`, |p - c_0| as computed in doubles (the difference, squares, sum and root add at
/// most a few units of roundoff of it, the sum with w_0 and t two more: 10 covers them).
pub(crate) fn radius_residual_bound(e0: DVec4, y: DVec4, length0: f64) -> f64 {
    let (t, w0) = (y.w, e0.w);
    let f0 = length0 + w0 - t;
    (f0.abs() + 10.0 * U * (length0 + w0.abs() + t.abs())) * SLACK
}

/// How far a true tangent sphere whose centre is within `w` of y's in each coordinate can be
/// from y, |p* - p|₂ + |t* - t|, given `f0_bound` from [`radius_residual_bound`]:
/// |t* - t| <= ||p* - c_0| - |p - c_0|| + |f_0(y)| <= |p* - p| + |f_0(y)|, and |p* - p|₂ <= √3 w.
pub(crate) fn motion_within(w: f64, f0_bound: f64) -> f64 {
    2.0 * 3f64.sqrt() * w * SLACK + f0_bound
}

/// The balls (a, b) of each equation g_i: ball i and the nearest earlier ball it is a near
/// duplicate of, or ball 0 (the solver's rule, [`crate::tangent::near_duplicate_partner`]).
fn pairs_of(events: &[DVec4; 4]) -> [(usize, usize); 3] {
    std::array::from_fn(|k| (k + 1, crate::tangent::near_duplicate_partner(events, k + 1).unwrap_or(0)))
}

/// What the test needs at the solver's centre p: the equations' pairs of balls, the vectors
/// from the balls' centres and their lengths, g'(p) in doubles with a bound on each row's
/// entries' error, and its inverse C.
#[derive(Clone, Copy)]
struct Local {
    pairs: [(usize, usize); 3],
    d: [DVec3; 4],
    length: [f64; 4],
    /// Per equation: its two balls are close beside their distance from p (copies), and their
    /// differences are taken in the form that keeps their digits ([`Local::close_row`]).
    close: [bool; 3],
    jacobian: DMat3,
    row_error: [f64; 3],
    inverse: DMat3,
}

/// Two balls are close, for the form of their equation's row and residual, when their centres
/// are this fraction of their distance from p apart. The choice only picks a formulation: the
/// error bounds hold for either.
const CLOSE: f64 = 1e-3;

impl Local {
    fn at(events: &[DVec4; 4], p: DVec3, pairs: [(usize, usize); 3]) -> Option<Local> {
        let d = events.map(|e| p - e.truncate());
        let length = d.map(|v| v.length());
        if !length.iter().all(|&l| l > 0.0 && l.is_finite()) {
            return None;
        }
        // One division a ball: d · (1/|d|) rounds twice, within the 8u each component is allowed.
        let unit: [DVec3; 4] = std::array::from_fn(|i| d[i] * length[i].recip());
        let offset = |(a, b): (usize, usize)| events[b].truncate() - events[a].truncate();
        let close = pairs.map(|pair| offset(pair).length_squared() < (CLOSE * length[pair.0]).powi(2));
        // Rows u_a - u_b, each entry within 24u (two unit vectors' components within 8u each,
        // and their difference), or in the close form.
        let mut rows = [DVec3::ZERO; 3];
        let mut row_error = [24.0 * U; 3];
        for k in 0..3 {
            let (a, b) = pairs[k];
            rows[k] = unit[a] - unit[b];
            if close[k] {
                (rows[k], row_error[k]) = close_row(offset(pairs[k]), d[a], d[b], length[a], length[b]);
            }
        }
        // glam builds matrices from columns.
        let jacobian = DMat3::from_cols(rows[0], rows[1], rows[2]).transpose();
        let det = jacobian.determinant();
        if !(det.is_finite() && det != 0.0) {
            return None;
        }
        let inverse = jacobian.inverse();
        inverse.is_finite().then_some(Local { pairs, d, length, close, jacobian, row_error, inverse })
    }

    /// g(p) in doubles, and a bound on each component's rounding error: each length is within
    /// 8u of itself relative (the differences p - c, three squares, two sums and a root), and
    /// the three sums after it add at most u of their operands each.
    ///
    /// For close balls, |p - c_a| - |p - c_b| is δ·(d_a + d_b) / (ℓ_a + ℓ_b) (δ = c_b - c_a,
    /// d = p - c): within 16u of m = |δ| |d_a + d_b| / (ℓ_a + ℓ_b), as δ and the d are within u
    /// each, the dot product within 3u of its terms, the lengths within 8u; then w_a - w_b and
    /// the sum add u of their operands.
    fn residuals(&self, events: &[DVec4; 4]) -> ([f64; 3], [f64; 3]) {
        let (l, w) = (self.length, events.map(|e| e.w));
        let (mut g, mut error) = ([0.0; 3], [0.0; 3]);
        for (k, &(a, b)) in self.pairs.iter().enumerate() {
            let weights = w[a] - w[b];
            if self.close[k] {
                let delta = events[b].truncate() - events[a].truncate();
                let sum = self.d[a] + self.d[b];
                let apart = delta.dot(sum) / (l[a] + l[b]);
                g[k] = apart + weights;
                let m = delta.length() * sum.length() / (l[a] + l[b]);
                error[k] = 20.0 * U * (m + weights.abs() + g[k].abs()) + f64::MIN_POSITIVE;
            } else {
                g[k] = (l[a] - l[b]) + weights;
                error[k] = 12.0 * U * (l[a] + l[b] + w[a].abs() + w[b].abs());
            }
        }
        (g, error)
    }

    /// Whether the contraction test holds on the box of half-width `w`, with residuals `g` whose
    /// components are within `error` of the exact ones.
    fn contracts(&self, w: f64, g: [f64; 3], error: [f64; 3]) -> bool {
        let c_abs = abs(self.inverse);
        let (g, error) = (DVec3::from_array(g), DVec3::from_array(error));
        // (C g)_k computed, its rounding (three products and two sums: 4u of Σ |C_kj g_j|), and
        // C times the residuals' own error.
        let eta = (0..3)
            .map(|k| self.inverse.row(k).dot(g).abs() + c_abs.row(k).dot(4.0 * U * g.abs() + error))
            .fold(0.0, f64::max)
            * SLACK;
        let kappa = self.kappa_at_centre(&c_abs) + self.kappa_across(w, &c_abs);
        let kappa = kappa * SLACK;
        kappa < 1.0 && eta + kappa * w < w
    }

    /// A bound on |I - C g'(p)|∞ for the exact g'(p): the computed I - C Ĵ, its rounding (at most
    /// 8u of δ_kl + (|C| |Ĵ|)_kl an entry, a sum of three products), and C times the error of Ĵ
    /// itself (`row_error` an entry). Row k of |C| |Ĵ| sums to at most 6 Σ_j |C_kj|, as
    /// |Ĵ_jl| <= 2, which saves the product but where a close row is tiny and C large in its
    /// column.
    fn kappa_at_centre(&self, c_abs: &DMat3) -> f64 {
        let residual = DMat3::IDENTITY - self.inverse * self.jacobian;
        let products = self.close.contains(&true).then(|| *c_abs * abs(self.jacobian));
        let row_error = DVec3::from_array(self.row_error);
        (0..3)
            .map(|k| {
                let computed = residual.row(k).abs().element_sum();
                let magnitude = products.map_or(6.0 * c_abs.row(k).element_sum(), |m| m.row(k).element_sum());
                computed + 8.0 * U * (1.0 + magnitude) + 3.0 * c_abs.row(k).dot(row_error)
            })
            .fold(0.0, f64::max)
    }

    /// A bound on |C (g'(p) - g'(x))|∞ over the box, as max_k Σ_j |C_kj| |row_j(x) - row_j(p)|₁.
    /// Row j of g' is u_a - u_b, whose derivative is M_j = (I - u_a u_aᵀ)/ρ_a - (I - u_b u_bᵀ)/ρ_b
    /// (ρ_a = |x - c_a|), of norm at most |1/ρ_a - 1/ρ_b| + 2 |u_a - u_b| / ρ_b. Far from the
    /// balls both terms are small, as the balls' directions and distances nearly agree (where
    /// a bound by each unit vector's own motion, 2/ρ, was 10³ times larger and failed). Across
    /// the box, with |x - p|₂ <= s = √3 w, ρ_a moves by at most s and u_a by at most
    /// 2 s / (ρ_a - s) (|a/|a| - b/|b|| <= 2 |a - b| / |a|), which gives L_j >= |M_j| on the
    /// box; then |row_j(x) - row_j(p)|₁ <= √3 L_j s = 3 w L_j. Infinite when the box may reach
    /// a ball's centre, where g has no derivative.
    fn kappa_across(&self, w: f64, c_abs: &DMat3) -> f64 {
        let s = 3f64.sqrt() * w;
        // Lower bounds of the true distances over the box (each length within 8u).
        let low = self.length.map(|l| l * (1.0 - 16.0 * U) - s);
        if low.iter().any(|&l| !(l > 0.0)) {
            return f64::INFINITY;
        }
        let turn = |i: usize| 2.0 * s / low[i];
        let l = self.length;
        let lipschitz = |k: usize| {
            let (a, b) = self.pairs[k];
            let apart = (l[a] - l[b]).abs() + 16.0 * U * (l[a] + l[b]) + 2.0 * s;
            let row = self.jacobian.row(k).length() + 3f64.sqrt() * self.row_error[k];
            apart / (low[a] * low[b]) + 2.0 * (row + turn(a) + turn(b)) / low[b]
        };
        // Row by row: a near duplicate's equation has a tiny row that C scales up 10¹², and
        // that row varies as little across the box; |C| |ΔJ| keeps the two together.
        let moved_rows = DVec3::from_array(std::array::from_fn(lipschitz)) * (3.0 * w);
        (0..3).map(|k| c_abs.row(k).dot(moved_rows)).fold(0.0, f64::max)
    }
}

/// Row u_a - u_b of g'(p) for close balls, and a bound on its entries' error: u_a - u_b =
/// δ/ℓ_a - d_b (δ·(d_a + d_b)) / (ℓ_a ℓ_b (ℓ_a + ℓ_b)) (δ = c_b - c_a = d_a - d_b, and
/// 1/ℓ_a - 1/ℓ_b = -(ℓ_a - ℓ_b)/(ℓ_a ℓ_b) with ℓ_a - ℓ_b as in [`Local::residuals`]), whose two
/// terms keep their digits where the difference of two rounded unit vectors 10⁻¹² apart would
/// keep none: the first within 10u of its size |δ|/ℓ_a (δ, the length, the quotient), the
/// second within 40u of its size (the dot product's 6u, three lengths' 8u, and the products'
/// and quotient's rounding), their difference u of both.
fn close_row(delta: DVec3, da: DVec3, db: DVec3, la: f64, lb: f64) -> (DVec3, f64) {
    let first = delta / la;
    let sum = da + db;
    let denominator = la * lb * (la + lb);
    let second = db * (delta.dot(sum) / denominator);
    let second_size = db.length() * delta.length() * sum.length() / denominator;
    let error = 48.0 * U * (delta.length() / la + second_size) + f64::MIN_POSITIVE;
    (first - second, error)
}

fn abs(m: DMat3) -> DMat3 {
    DMat3::from_cols(m.x_axis.abs(), m.y_axis.abs(), m.z_axis.abs())
}

/// g(p) with |p - c_a| - |p - c_b| = (|p - c_a|² - |p - c_b|²) / (|p - c_a| + |p - c_b|), whose
/// numerator, where the cancellation is, is exact (`exact.rs`) and rounded once (within 8u
/// relative of itself, or of the smallest normal double); the denominator's two lengths are
/// within 8u each, and the quotient, w_a - w_b and their sum are rounded once each. `None` in
/// a build without exact arithmetic.
fn exact_residuals(events: &[DVec4; 4], p: DVec3, local: &Local) -> Option<([f64; 3], [f64; 3])> {
    let dyadic = Dyadic::from_f64;
    let p = [dyadic(p.x)?, dyadic(p.y)?, dyadic(p.z)?];
    let squared = |e: &DVec4| -> Option<Dyadic> {
        let c = e.to_array();
        let mut sum = Dyadic::zero();
        for k in 0..3 {
            let d = p[k].sub(&dyadic(c[k])?);
            sum = sum.add(&d.mul(&d));
        }
        Some(sum)
    };
    let squares: Vec<Dyadic> = events.iter().map(squared).collect::<Option<_>>()?;
    let (mut g, mut error) = ([0.0; 3], [0.0; 3]);
    for (k, &(a, b)) in local.pairs.iter().enumerate() {
        let numerator = squares[a].sub(&squares[b]).approx();
        let denominator = local.length[a] + local.length[b];
        let q = numerator / denominator;
        let weights = events[a].w - events[b].w;
        g[k] = q + weights;
        // 8u (numerator) + 9u (denominator) + u (quotient) of q; u of w_a - w_b; u of the sum.
        error[k] = 24.0 * U * (q.abs() + weights.abs() + g[k].abs()) + 2.0 * f64::MIN_POSITIVE / denominator;
    }
    Some((g, error))
}

#[cfg(test)]
#[path = "sphere_proof_tests.rs"]
mod tests;
