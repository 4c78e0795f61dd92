//! The spheres tangent to four balls: the candidate Voronoi vertices.
//!
//! With y = (p, t) and the balls' events E_0..E_3 (see `minkowski.rs`), tangency to all four is
//! eta(y - E_i, y - E_i) = 0 with y - E_i future-pointing. Subtracting the first equation from the
//! others leaves three linear equations eta(z, D_i) = eta(D_i, D_i)/2 in z = y - E_0,
//! D_i = E_i - E_0, whose solutions form a line z = z_0 + s n (n: the generalised cross product of
//! the lowered D_i). Substituting into eta(z, z) = 0 gives a quadratic in s: zero, one or two
//! tangent spheres. This is the paper's reduction (centre linear in the radius, then a quadratic),
//! written so that coplanar centres and equal radii need no special case; only n = 0 (four events
//! on a 2-plane: infinitely many or no spheres) is degenerate.

use crate::ball::Ball;
use crate::minkowski::{ball_of, cross4, eta, event, lower, near_duplicates};
use crate::predicates;
use glam::{DVec3, DVec4};

/// A sphere tangent to four balls: centre and signed radius (negative where the balls overlap).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentSphere {
    pub center: [f64; 3],
    pub radius: f64,
}

/// The spheres externally tangent to four balls — zero, one or two — in the order of their
/// `sphere` label (see [`crate::Diagram::vertex_sphere`]). Empty when the four balls' events are
/// dependent (for instance four equal balls with cocircular centres: infinitely many spheres).
/// Nearly dependent balls, which the floating-point solver cannot resolve, are solved exactly
/// and the spheres rounded; they too give none when a sphere lies more than 10⁹ times the
/// balls' spread away.
pub fn tangent_spheres(balls: [&Ball; 4]) -> Vec<TangentSphere> {
    let events = balls.map(event);
    match solve_or_exactly(events, false) {
        Some(sol) => sol
            .roots
            .iter()
            .map(|y| TangentSphere { center: [y.x, y.y, y.z], radius: y.w })
            .collect(),
        None => Vec::new(),
    }
}

/// The valid (external) tangent spheres of four events, ordered by label, with what is needed to
/// label another point on the same solution line.
pub(crate) struct Solution {
    pub roots: Roots,
    /// Whether the two roots may be one double root ([`DOUBLE_ROOT_FILTER`]), which
    /// [`predicates::is_double_tangent_sphere`] decides: no vertex.
    pub may_be_double: bool,
    origin: DVec4,
    direction: DVec4,
    midpoint: f64,
}

impl Solution {
    /// The label of the valid root nearest to `y`: 0 or 1.
    pub fn label_of(&self, y: DVec4) -> u32 {
        if self.roots.len() < 2 {
            return 0;
        }
        let s = (y - self.origin).dot(self.direction) / self.direction.length_squared();
        predicates::sphere_label(s, self.midpoint)
    }

    /// The valid root of label [`Solution::label_of`]`(y)`: the tangent sphere `y` stands for.
    /// There must be a root.
    pub fn root_near(&self, y: DVec4) -> DVec4 {
        self.roots[(self.label_of(y) as usize).min(self.roots.len() - 1)]
    }
}

/// At most two roots, in label order, kept inline: the solver runs once or twice for every
/// traced edge, and a heap vector per call was a measurable share of the build.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Roots {
    items: [DVec4; 2],
    len: usize,
}

impl Roots {
    fn push(&mut self, y: DVec4) {
        self.items[self.len] = y;
        self.len += 1;
    }
}

impl std::ops::Deref for Roots {
    type Target = [DVec4];
    fn deref(&self) -> &[DVec4] {
        &self.items[..self.len]
    }
}

/// Solves for the tangent spheres of four events. With `touching`, a slightly negative
/// discriminant is read as a double root: the caller already knows a sphere exists.
pub(crate) fn solve(events: [DVec4; 4], touching: bool) -> Option<Solution> {
    let e0 = events[0];
    let d = [events[1] - e0, events[2] - e0, events[3] - e0];
    let (rows, rhs) = linear_system(&events, d);
    let n = cross4(rows[0], rows[1], rows[2]);
    // |n| is at most the product of the row lengths, with equality for orthogonal rows: their
    // ratio measures how far the rows are from dependent, whatever their lengths. (A bound by
    // the longest row cubed refused near-duplicate balls, whose row is 1e-12 long.)
    let volume_bound: f64 = rows.iter().map(|r| r.length()).product();
    if !(n.length() > 1e-14 * volume_bound) {
        return None;
    }
    let n = n / n.length();
    let z0 = particular_solution(rows, rhs, n)?;
    let a = eta(n, n);
    let b = 2.0 * eta(z0, n);
    let c = eta(z0, z0);
    let (mut params, count) = quadratic_roots(a, b, c, touching);
    if count == 2 && params[1] < params[0] {
        params.swap(0, 1);
    }
    let mut roots = Roots::default();
    let external = |y: DVec4| events.iter().all(|e| predicates::is_future(y.w - e.w));
    for &s in &params[..count] {
        // Judge the root before polishing: Newton's steps on |p - c_i| - r_i = t would carry a
        // root of the past sheet onto the future one.
        let y = e0 + z0 + s * n;
        if external(y) {
            roots.push(polish(y, &events));
        }
    }
    // The events' spread, which both tests on two roots below measure by (a valid root is a
    // root of the quadratic, so two valid roots mean two roots of it).
    let spread = if count == 2 { d.iter().map(|v| v.length()).fold(0.0, f64::max) } else { 0.0 };
    if roots.len == 2 && roots.items.iter().any(|&y| (y - e0).length() > FAR_EXACT_SPREADS * spread) {
        drop_root_at_infinity(&mut roots, &events);
    }
    let midpoint = if a != 0.0 { -b / (2.0 * a) } else { 0.0 };
    let may_be_double = a != 0.0
        && match count {
            2 => params[1] - params[0] <= DOUBLE_ROOT_FILTER * (spread + (z0 + params[0] * n).length()),
            count => count == 1,
        };
    Some(Solution { roots, may_be_double, origin: e0 + z0, direction: n, midpoint })
}

/// How close the solver's two roots must be, relative to the spread of the four events and the
/// roots' distance from them, to be asked whether they are exactly one double root. Rounding
/// moves a double root by about the square root of the rounding of the discriminant, 1e-8
/// relative on a well-conditioned solve (10⁻⁷ on a 0.5 grid where the two came out of the
/// solver 1.2·10⁻⁷ Å apart); this is far above that, and no touch the search confirmed on 10⁵
/// random balls or the five proteins came so close.
const DOUBLE_ROOT_FILTER: f64 = 1e-5;

/// Of two roots, one beyond [`FAR_EXACT_SPREADS`] spreads of the events may be a root at
/// infinity that rounding made finite: four balls with a common tangent plane, whose quadratic
/// is exactly linear ([`predicates::far_sphere_is_at_infinity`]). It is dropped then, so that
/// the finite root has label 0, as the exact predicates number it (`exact_sphere.rs`): as label
/// 1 of a 0.5 grid's tied vertex it had no exact sphere, the tie went unseen, and an edge from
/// the vertex ended at a sphere a tied ball is 1.1 Å inside. Out of line: rare.
#[cold]
#[inline(never)]
fn drop_root_at_infinity(roots: &mut Roots, events: &[DVec4; 4]) {
    let balls = events.map(ball_of);
    if !predicates::far_sphere_is_at_infinity([&balls[0], &balls[1], &balls[2], &balls[3]]) {
        return;
    }
    let near = |y: DVec4| (y - events[0]).length();
    let keep = if near(roots.items[0]) <= near(roots.items[1]) { 0 } else { 1 };
    *roots = Roots { items: [roots.items[keep], DVec4::ZERO], len: 1 };
}

/// How far out, in spreads of its four events, [`solve_exactly`] gives no sphere.
const FAR_EXACT_SPREADS: f64 = 1e9;

/// [`solve`], or where rounding loses its line (nearly dependent events, such as four equal
/// balls whose centres are coplanar and concyclic to within their last bits, as on a lattice
/// written to 0.001 Å), the exact line's spheres rounded ([`solve_exactly`]). `None` only for
/// events that are exactly dependent or not finite.
pub(crate) fn solve_or_exactly(events: [DVec4; 4], touching: bool) -> Option<Solution> {
    solve(events, touching).or_else(|| solve_exactly(events))
}

/// The tangent spheres of four events from their exact line (`exact_sphere.rs`), rounded to
/// doubles, labelled as [`solve`] labels them: in the order of their parameter along the
/// generalised cross product n. Far dearer than [`solve`] (big-integer determinants); `None`
/// when the events are exactly dependent or not finite (or in a build without exact
/// arithmetic).
///
/// `None` too when a sphere lies more than [`FAR_EXACT_SPREADS`] times the events' spread
/// from them, as the floating-point solver loses such quadruples: there the search cannot
/// tell which of the balls within rounding of the sphere comes first (three of five jittered
/// equal balls nearly collinear have a sphere 10¹⁹ Å out that the fourth reaches into by
/// 0.003 Å), and on the far frames of a sheet at 0.001 Å precision such spheres 10¹⁶ to 10¹⁸ Å
/// out, none confirmed, made the search give up. (Both spheres or neither: the labels must
/// stay those of the exact predicates.)
pub(crate) fn solve_exactly(events: [DVec4; 4]) -> Option<Solution> {
    let balls = events.map(ball_of);
    let line = crate::exact_sphere::rounded_tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]])?;
    let spread = events.iter().map(|&e| (e - events[0]).length()).fold(0.0, f64::max);
    if line.roots.iter().any(|&y| !((y - events[0]).length() <= FAR_EXACT_SPREADS * spread)) {
        return None;
    }
    let mut roots = Roots::default();
    line.roots.iter().take(2).for_each(|&y| roots.push(y));
    let along = |y: DVec4| (y - line.origin).dot(line.direction);
    let midpoint = if roots.len == 2 { (along(roots.items[0]) + along(roots.items[1])) / 2.0 } else { 0.0 };
    // Rare and dear already: the exact predicate may as well be asked.
    Some(Solution { roots, may_be_double: true, origin: line.origin, direction: line.direction, midpoint })
}

/// The rows of [`solve`]'s linear system, lowered: their generalised cross product is the
/// direction its labels follow (the same, exactly, as the exact line's in `exact_sphere.rs`:
/// a row taken between two near duplicates differs from E_i - E_0 by another row).
pub(crate) fn solver_rows(events: &[DVec4; 4]) -> [DVec4; 3] {
    let e0 = events[0];
    linear_system(events, [events[1] - e0, events[2] - e0, events[3] - e0]).0
}

/// The three linear equations eta(z, D) = rhs in z = y - E_0, one per event but the first.
/// Row i is normally the difference D_i = E_i - E_0, with rhs eta(D_i, D_i)/2. When E_i is far
/// nearer an earlier event E_j (j >= 1) than E_0 (near-duplicate balls), the row is the
/// difference E_i - E_j instead, taken from the events themselves: close doubles subtract
/// exactly, while (E_i - E_0) - (E_j - E_0) would keep only the digits the two long vectors
/// share. Its rhs, eta(D, D_i + D_j)/2, is the same equation's (the difference of the tangency
/// conditions of i and j).
fn linear_system(events: &[DVec4; 4], d: [DVec4; 3]) -> ([DVec4; 3], [f64; 3]) {
    let mut rows = d.map(lower);
    let mut rhs = d.map(|v| eta(v, v) / 2.0);
    for i in 1..3 {
        if let Some(j) = near_duplicate_partner(events, i + 1) {
            let diff = events[i + 1] - events[j];
            rows[i] = lower(diff);
            rhs[i] = eta(diff, d[i] + d[j - 1]) / 2.0;
        }
    }
    (rows, rhs)
}

/// The earlier event (index 1 or more, below `i`) that event `i` is a near duplicate of, the
/// nearest where several are: its tangency condition is then taken against that one's rather
/// than event 0's ([`linear_system`]; the emptiness proof's equations follow the same rule,
/// `sphere_proof.rs`).
pub(crate) fn near_duplicate_partner(events: &[DVec4; 4], i: usize) -> Option<usize> {
    let span = events[i] - events[0];
    let gap = |j: usize| (events[i] - events[j]).length_squared();
    (1..i).filter(|&j| near_duplicates(events[i] - events[j], span)).min_by(|&a, &b| gap(a).total_cmp(&gap(b)))
}

/// A solution of rows·z = rhs: drop the coordinate where the null vector is largest (the best
/// conditioned 3×3 subsystem) and solve by Cramer's rule.
fn particular_solution(rows: [DVec4; 3], rhs: [f64; 3], n: DVec4) -> Option<DVec4> {
    let na = n.abs().to_array();
    let drop = (0..4).max_by(|&i, &j| na[i].partial_cmp(&na[j]).unwrap()).unwrap();
    // The other three coordinates, in order (an array: this runs for every solve).
    let keep: [usize; 3] = std::array::from_fn(|i| i + usize::from(i >= drop));
    let m: [DVec3; 3] = rows.map(|r| {
        let a = r.to_array();
        DVec3::new(a[keep[0]], a[keep[1]], a[keep[2]])
    });
    let det = m[0].dot(m[1].cross(m[2]));
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let cols = [
        DVec3::new(m[0].x, m[1].x, m[2].x),
        DVec3::new(m[0].y, m[1].y, m[2].y),
        DVec3::new(m[0].z, m[1].z, m[2].z),
    ];
    let b = DVec3::from_array(rhs);
    let solve_col = |k: usize| {
        let mut c = cols;
        c[k] = b;
        c[0].dot(c[1].cross(c[2])) / det
    };
    let mut z = [0.0; 4];
    for (slot, &k) in keep.iter().enumerate() {
        z[k] = solve_col(slot);
    }
    Some(DVec4::from_array(z))
}

/// Real roots of a s² + b s + c = 0 (one root when the equation is linear). Returns the roots
/// and how many there are; no allocation, as this runs for every candidate of every edge.
pub(crate) fn quadratic_roots(a: f64, b: f64, c: f64, touching: bool) -> ([f64; 2], usize) {
    // Only an exact zero makes the equation linear: a tiny `a` just means one huge root, which
    // the stable formula below gets right (q / a) while keeping the other (c / q) accurate.
    if a == 0.0 {
        return if b != 0.0 { ([-c / b, 0.0], 1) } else { ([0.0; 2], 0) };
    }
    let mut disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        if touching && disc > -1e-9 * (b * b + (4.0 * a * c).abs()) {
            disc = 0.0;
        } else {
            return ([0.0; 2], 0);
        }
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    if q == 0.0 {
        return ([0.0; 2], 1);
    }
    ([q / a, c / q], 2)
}

/// Two Newton steps on |p - c_i| - r_i - t = 0, kept only where they reduce the residual: the
/// null-line construction loses digits when the events are nearly dependent.
fn polish(y: DVec4, events: &[DVec4; 4]) -> DVec4 {
    let residual = |y: DVec4| -> f64 {
        events
            .iter()
            .map(|e| ((y.truncate() - e.truncate()).length() + e.w - y.w).abs())
            .fold(0.0, f64::max)
    };
    let mut best = y;
    let mut best_res = residual(y);
    // Below this the residual is rounding noise, and a step chosen to reduce it can move an
    // ill-conditioned (far, nearly flat) sphere along its weak direction.
    let noise = 1e-13 * (y.truncate().length() + y.w.abs() + events.iter().map(|e| e.length()).fold(0.0, f64::max));
    let mut cur = y;
    for _ in 0..2 {
        if best_res <= noise {
            break;
        }
        let Some(next) = newton_step(cur, events) else { break };
        let res = residual(next);
        if !(res < 0.5 * best_res) {
            break;
        }
        best = next;
        best_res = res;
        cur = next;
    }
    best
}

fn newton_step(y: DVec4, events: &[DVec4; 4]) -> Option<DVec4> {
    let mut m = [[0.0f64; 5]; 4];
    for (row, e) in m.iter_mut().zip(events) {
        let d = y.truncate() - e.truncate();
        let len = d.length();
        if len == 0.0 {
            return None;
        }
        let u = d / len;
        *row = [u.x, u.y, u.z, -1.0, -(len + e.w - y.w)];
    }
    let delta = gauss4(m)?;
    Some(y + DVec4::from_array(delta))
}

/// Gaussian elimination with partial pivoting on a 4×4 system given as an augmented matrix.
fn gauss4(mut m: [[f64; 5]; 4]) -> Option<[f64; 4]> {
    for col in 0..4 {
        let piv = (col..4).max_by(|&i, &j| m[i][col].abs().partial_cmp(&m[j][col].abs()).unwrap())?;
        if m[piv][col] == 0.0 {
            return None;
        }
        m.swap(col, piv);
        for r in col + 1..4 {
            let f = m[r][col] / m[col][col];
            for k in col..5 {
                m[r][k] -= f * m[col][k];
            }
        }
    }
    let mut x = [0.0; 4];
    for r in (0..4).rev() {
        let s: f64 = (r + 1..4).map(|k| m[r][k] * x[k]).sum();
        x[r] = (m[r][4] - s) / m[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn residual(s: &TangentSphere, balls: &[Ball]) -> f64 {
        balls
            .iter()
            .map(|b| {
                let d: f64 = (0..3).map(|k| (s.center[k] - b.center[k]).powi(2)).sum::<f64>();
                (d.sqrt() - b.radius - s.radius).abs()
            })
            .fold(0.0, f64::max)
    }

    fn random_events(rng: &mut crate::splitmix::SplitMix) -> [DVec4; 4] {
        std::array::from_fn(|_| {
            let mut c = || (rng.unit() - 0.5) * 10.0;
            let (x, y, z) = (c(), c(), c());
            DVec4::new(x, y, z, -(0.5 + 1.5 * rng.unit()))
        })
    }

    /// On random balls, where the floating-point solve is well conditioned, the rounded exact
    /// one gives the same spheres (to 1e-9 of the scene) under the same labels, and each
    /// labels the other's roots as its own.
    #[test]
    fn exact_solve_agrees_with_the_floating_point_one() {
        let mut rng = crate::splitmix::SplitMix(5);
        let (mut compared, mut with_two) = (0, 0);
        for _ in 0..2000 {
            let events = random_events(&mut rng);
            let (Some(float), Some(exact)) = (solve(events, false), solve_exactly(events)) else { continue };
            // Near a double root the two may count roots differently; that is not this test.
            if float.roots.len() != exact.roots.len() || (float.roots.len() == 2 && (float.roots[0] - float.roots[1]).length() < 1e-3) {
                continue;
            }
            compared += 1;
            with_two += usize::from(float.roots.len() == 2);
            for (k, (&f, &x)) in float.roots.iter().zip(exact.roots.iter()).enumerate() {
                assert!((f - x).length() <= 1e-9 * (1.0 + f.length()), "{events:?}: {f:?} against {x:?}");
                assert_eq!((float.label_of(x), exact.label_of(f)), (k as u32, k as u32), "{events:?}");
            }
        }
        assert!(compared > 1000 && with_two > 50, "{compared} compared, {with_two} with two roots");
    }

    /// Four equal balls whose centres are coplanar in decimal and concyclic to within rounding
    /// (a lattice written to 0.001 Å): the floating-point solver loses their line, the exact
    /// one places their sphere at the circle's centre (40-digit value from mpmath).
    #[test]
    fn exact_solve_places_the_sphere_of_a_nearly_dependent_quadruple() {
        let events = [[6.001, 18.001, 12.001], [6.001, 20.999, 14.999], [12.0, 18.0, 12.0], [12.0, 21.0, 15.0]]
            .map(|[x, y, z]| DVec4::new(x, y, z, -1.8));
        assert!(solve(events, true).is_none());
        let exact = solve_exactly(events).unwrap();
        assert_eq!(exact.roots.len(), 1);
        let expected = DVec4::new(9.0009999166527758, 19.5, 13.5, 1.8734182310100027);
        assert!((exact.roots[0] - expected).length() < 1e-12, "{:?}", exact.roots[0]);
    }

    #[test]
    fn equal_balls_give_the_circumsphere() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([2.0, 0.0, 0.0], 1.0),
            Ball::new([0.0, 2.0, 0.0], 1.0),
            Ball::new([0.0, 0.0, 2.0], 1.0),
        ];
        let s = tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]]);
        assert_eq!(s.len(), 1);
        assert!((s[0].radius - (3.0f64.sqrt() - 1.0)).abs() < 1e-12);
        assert!(residual(&s[0], &balls) < 1e-12);
    }

    #[test]
    fn coplanar_centres_give_mirror_pair() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([4.0, 0.0, 0.0], 1.0),
            Ball::new([0.0, 4.0, 0.0], 1.0),
            Ball::new([5.0, 5.0, 0.0], 2.0),
        ];
        // Centres (2, 2, ±h) with sqrt(8 + h²) - 1 = sqrt(18 + h²) - 2: h = 3.5, radius 3.5.
        let s = tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]]);
        assert_eq!(s.len(), 2);
        assert!((s[0].center[2].abs() - 3.5).abs() < 1e-9 && (s[0].radius - 3.5).abs() < 1e-9);
        assert!((s[0].center[2] + s[1].center[2]).abs() < 1e-9);
        assert!((s[0].radius - s[1].radius).abs() < 1e-9);
        for t in &s {
            assert!(residual(t, &balls) < 1e-10);
        }
    }

    #[test]
    fn near_duplicate_balls_away_from_the_first_keep_their_digits() {
        // Balls 2 and 3 are 3e-12 and 1e-12 apart (a fuzz input): differenced through ball 0,
        // their row kept about 4 digits and the spheres missed tangency by 2.7e-6.
        let balls = [
            Ball::new([-2.215636731290105, 4.59629846421862, -2.3537124966209744], 1.4288335428266328),
            Ball::new([-0.2155013258711067, -0.3535804049896685, -4.457311240796331], 1.5525489823451388),
            Ball::new([2.525353110121499, 1.4584875501675745, -0.7958196856215771], 1.4849233962573056),
            Ball::new([2.525353110118499, 1.4584875501675745, -0.7958196856205771], 1.4849233962543056),
        ];
        let s = tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]]);
        assert!(!s.is_empty());
        for t in &s {
            assert!(residual(t, &balls) < 1e-12 * t.radius.abs().max(1.0), "residual {:e}", residual(t, &balls));
        }
    }

    #[test]
    fn deep_overlap_gives_negative_radius() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 2.0),
            Ball::new([1.0, 0.0, 0.0], 2.0),
            Ball::new([0.0, 1.0, 0.0], 2.0),
            Ball::new([0.0, 0.0, 1.0], 2.0),
        ];
        let s = tangent_spheres([&balls[0], &balls[1], &balls[2], &balls[3]]);
        assert_eq!(s.len(), 1);
        assert!(s[0].radius < 0.0);
        assert!(residual(&s[0], &balls) < 1e-12);
    }
}
