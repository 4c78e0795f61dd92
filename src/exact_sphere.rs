//! Exactly where a fifth ball is relative to a tangent sphere of four balls: the predicate that
//! says whether a Voronoi vertex is empty, evaluated on the input doubles without rounding.
//!
//! With the balls' events E_i (see `minkowski.rs`) and D_i = E_i - E_0, the centre-and-radius
//! event y = E_0 + z of a tangent sphere satisfies the three linear equations
//! eta(D_i, z) = eta(D_i, D_i) / 2 and eta(z, z) = 0. Cramer's rule on the 3x3 minor that
//! leaves out a coordinate k with n_k != 0 (n: the generalised cross product of the lowered
//! D_i) gives z = (Z + σ n) / δ with polynomial Z and δ, and the tangency becomes
//! a σ² + 2 b σ + c = 0 with a = eta(n, n), b = eta(Z, n), c = eta(Z, Z). Every quantity a
//! predicate needs at a root is then P + Q σ with polynomial P and Q, whose sign at
//! σ = (-b ± √Δ) / a (Δ = b² - a c) is the sign of (a P - b Q) ± Q √Δ times that of a: a
//! number α + β √Δ, whose sign needs one comparison of α² with β² Δ. The labels follow the
//! floating-point solver (`tangent.rs`): the valid roots (future for all four balls) in the
//! order of their parameter along +n.

use crate::ball::Ball;
use crate::exact::Dyadic;
use glam::DVec4;
use std::cmp::Ordering;

pub(crate) type Event = [Dyadic; 4];

pub(crate) fn event(b: &Ball) -> Option<Event> {
    let d = Dyadic::from_f64;
    Some([d(b.center[0])?, d(b.center[1])?, d(b.center[2])?, d(-b.radius)?])
}

pub(crate) fn sub(a: &Event, b: &Event) -> Event {
    std::array::from_fn(|k| a[k].sub(&b[k]))
}

/// The Minkowski product x·y - w·w' (signature + + + -).
pub(crate) fn eta(a: &Event, b: &Event) -> Dyadic {
    let space = a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]));
    space.sub(&a[3].mul(&b[3]))
}

pub(crate) fn lower(v: &Event) -> Event {
    [v[0].clone(), v[1].clone(), v[2].clone(), v[3].neg()]
}

fn det3(m: [[&Dyadic; 3]; 3]) -> Dyadic {
    let minor = |a: usize, b: usize| m[1][a].mul(m[2][b]).sub(&m[1][b].mul(m[2][a]));
    m[0][0].mul(&minor(1, 2)).sub(&m[0][1].mul(&minor(0, 2))).add(&m[0][2].mul(&minor(0, 1)))
}

/// The rows with column `k` left out, as a 3x3 matrix of references.
fn without<'a>(rows: &'a [Event; 3], k: usize) -> [[&'a Dyadic; 3]; 3] {
    let cols: Vec<usize> = (0..4).filter(|&j| j != k).collect();
    std::array::from_fn(|i| std::array::from_fn(|j| &rows[i][cols[j]]))
}

/// n with n·x = det[r_0; r_1; r_2; x] (as `minkowski::cross4`).
pub(crate) fn cross4(rows: &[Event; 3]) -> Event {
    let minor = |k: usize| det3(without(rows, k));
    [minor(0).neg(), minor(1), minor(2).neg(), minor(3)]
}

/// A root of a σ² + 2 b σ + c = 0: σ = (-b + sign √Δ) / a, or -c / (2 b) when a = 0.
#[derive(Clone, Copy)]
enum Root {
    Quadratic { plus: bool },
    Linear,
}

/// The line of tangent-sphere events of four balls and the quadratic on it.
struct Line {
    e0: Event,
    n: Event,
    z: Event,
    delta: Dyadic,
    a: Dyadic,
    b: Dyadic,
    c: Dyadic,
    disc: Dyadic,
}

impl Line {
    fn new(balls: [&Ball; 4]) -> Option<Line> {
        let e: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
        let d: [Event; 3] = std::array::from_fn(|i| sub(&e[i + 1], &e[0]));
        let rows: [Event; 3] = std::array::from_fn(|i| lower(&d[i]));
        let rhs: [Dyadic; 3] = std::array::from_fn(|i| eta(&d[i], &d[i]).half());
        let n = cross4(&rows);
        // The minor of the largest component: then Z/δ is a point of the line near the
        // balls, which `rounded_tangent_spheres` needs (any nonzero one is exact).
        let size = |k: usize| n[k].approx().abs();
        let k = (0..4).filter(|&k| n[k].sign() != Ordering::Equal).max_by(|&i, &j| size(i).total_cmp(&size(j)))?;
        let delta = det3(without(&rows, k));
        let cols: Vec<usize> = (0..4).filter(|&j| j != k).collect();
        let mut z: Event = std::array::from_fn(|_| Dyadic::zero());
        for (slot, &col) in cols.iter().enumerate() {
            // Cramer: the minor with this column replaced by the right-hand side.
            let mut m = without(&rows, k);
            for (i, row) in m.iter_mut().enumerate() {
                row[slot] = &rhs[i];
            }
            z[col] = det3(m);
        }
        let (a, b, c) = (eta(&n, &n), eta(&z, &n), eta(&z, &z));
        let disc = b.mul(&b).sub(&a.mul(&c));
        Some(Line { e0: e[0].clone(), n, z, delta, a, b, c, disc })
    }

    /// The sign of P + Q σ at `root`.
    fn sign_at(&self, p: &Dyadic, q: &Dyadic, root: Root) -> Ordering {
        match root {
            Root::Linear => {
                let two_b = self.b.add(&self.b);
                times(self.b.sign(), two_b.mul(p).sub(&self.c.mul(q)).sign())
            }
            Root::Quadratic { plus } => {
                let alpha = self.a.mul(p).sub(&self.b.mul(q));
                let beta = if plus { q.clone() } else { q.neg() };
                times(self.a.sign(), sign_with_root(&alpha, &beta, &self.disc))
            }
        }
    }

    /// The sign of the time gap (y - E).w of the root's event to the event `e`:
    /// δ (E_0 - E).w + Z.w + σ n.w, times the sign of δ.
    fn time_gap(&self, e: &Event, root: Root) -> Ordering {
        let p = self.delta.mul(&self.e0[3].sub(&e[3])).add(&self.z[3]);
        times(self.delta.sign(), self.sign_at(&p, &self.n[3], root))
    }

    /// The valid (external) roots in the solver's label order.
    fn labelled_roots(&self, own: &[Event]) -> Vec<Root> {
        let roots = match (self.a.sign(), self.disc.sign()) {
            (Ordering::Equal, _) if self.b.sign() == Ordering::Equal => vec![],
            (Ordering::Equal, _) => vec![Root::Linear],
            (_, Ordering::Less) => vec![],
            (_, Ordering::Equal) => vec![Root::Quadratic { plus: true }],
            // Ascending parameter σ / δ: the + root is the larger σ exactly when a > 0.
            _ => {
                let plus_first = times(self.a.sign(), self.delta.sign()) == Ordering::Less;
                vec![Root::Quadratic { plus: plus_first }, Root::Quadratic { plus: !plus_first }]
            }
        };
        roots.into_iter().filter(|&r| own.iter().all(|e| self.time_gap(e, r) != Ordering::Less)).collect()
    }
}

/// The tangent spheres of four balls that the exact line gives, rounded to doubles, with the
/// line itself rounded: where the floating-point solver loses the line (`tangent.rs`).
pub(crate) struct RoundedLine {
    /// The valid spheres' events (centre, radius) in label order.
    pub roots: Vec<DVec4>,
    /// E_0 + Z/δ: a point of the line.
    pub origin: DVec4,
    /// n, whose direction orders the labels, normalised.
    pub direction: DVec4,
}

/// [`RoundedLine`] of `balls`; `None` when their events are dependent or not finite. Each
/// root is E_0 + Z/δ + (σ/δ) n with σ from the stable form of the quadratic's roots, every
/// input to the rounding being exact: a sphere placed to within rounding of its exact place,
/// however close to dependent the four events are.
pub(crate) fn rounded_tangent_spheres(balls: [&Ball; 4]) -> Option<RoundedLine> {
    let line = Line::new(balls)?;
    let own: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
    let e0 = DVec4::new(balls[0].center[0], balls[0].center[1], balls[0].center[2], -balls[0].radius);
    let over_delta = |v: &Event| DVec4::from_array(std::array::from_fn(|k| v[k].ratio(&line.delta)));
    let (offset, along) = (over_delta(&line.z), over_delta(&line.n));
    let sigma = |root: Root| line.rounded_sigma(root);
    let roots = line.labelled_roots(&own).into_iter().map(|r| e0 + offset + sigma(r) * along).collect();
    let n = DVec4::from_array(std::array::from_fn(|k| line.n[k].approx()));
    Some(RoundedLine { roots, origin: e0 + offset, direction: n / n.length() })
}

impl Line {
    /// Whether the quadratic is not linear and its discriminant is zero: one double root.
    fn has_double_root(&self) -> bool {
        self.a.sign() != Ordering::Equal && self.disc.sign() == Ordering::Equal
    }

    /// σ at `root`, in doubles from the exact coefficients: (-b ± √Δ) / a, the root that would
    /// cancel taken as c / (a · the other).
    fn rounded_sigma(&self, root: Root) -> f64 {
        let (a, b, c) = (self.a.approx(), self.b.approx(), self.c.approx());
        let plus = match root {
            Root::Linear => return -c / (2.0 * b),
            Root::Quadratic { plus } => plus,
        };
        let q = -(b + b.signum() * self.disc.approx().sqrt());
        if q == 0.0 {
            return 0.0;
        }
        // q / a is the root of the sign that does not cancel: -√Δ for b ≥ 0, +√Δ below.
        if plus == (b < 0.0) {
            q / a
        } else {
            c / q
        }
    }
}

pub(crate) fn times(a: Ordering, b: Ordering) -> Ordering {
    match a {
        Ordering::Greater => b,
        Ordering::Equal => Ordering::Equal,
        Ordering::Less => b.reverse(),
    }
}

/// The sign of α + β √Δ for Δ >= 0.
pub(crate) fn sign_with_root(alpha: &Dyadic, beta: &Dyadic, disc: &Dyadic) -> Ordering {
    let root_sign = if disc.sign() == Ordering::Equal { Ordering::Equal } else { beta.sign() };
    match (alpha.sign(), root_sign) {
        (s, Ordering::Equal) | (Ordering::Equal, s) => s,
        (s, t) if s == t => s,
        (s, _) => {
            // Opposite signs: the larger magnitude wins.
            let diff = alpha.mul(alpha).sub(&beta.mul(beta).mul(disc));
            times(s, diff.sign())
        }
    }
}

/// One tangent sphere of four balls, held exactly: the line of tangent-sphere events, which root
/// of it the sphere is, and the four balls' events.
pub(crate) struct ExactSphere {
    line: Line,
    root: Root,
    own: [Event; 4],
}

impl ExactSphere {
    /// Tangent sphere `label` of `balls` (in the order of [`crate::Vertex::balls`], labels as
    /// [`crate::Diagram::vertex_sphere`]); `None` when the four balls have no such sphere, or
    /// infinitely many.
    pub fn new(balls: [&Ball; 4], label: u32) -> Option<ExactSphere> {
        let line = Line::new(balls)?;
        let own: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
        let root = *line.labelled_roots(&own).get(label as usize)?;
        Some(ExactSphere { line, root, own: own.try_into().ok()? })
    }

    /// Where `other` is relative to the sphere, as [`side_of_tangent_sphere`] says.
    pub fn side(&self, other: &Ball) -> Option<Ordering> {
        let (line, root) = (&self.line, self.root);
        let e = event(other)?;
        let g = sub(&line.e0, &e);
        // eta(w, w) for w = y - E = g + z, with eta(z, z) = 0 at a root: eta(g, g) + 2 eta(g, z).
        let two = |d: Dyadic| d.add(&d);
        let p = line.delta.mul(&eta(&g, &g)).add(&two(eta(&g, &line.z)));
        let separation = times(line.delta.sign(), line.sign_at(&p, &two(eta(&g, &line.n)), root));
        let time = line.time_gap(&e, root);
        Some(match (separation, time) {
            (Ordering::Less, Ordering::Greater) => Ordering::Greater,
            (Ordering::Equal, Ordering::Greater | Ordering::Equal) => Ordering::Equal,
            _ => Ordering::Less,
        })
    }

    /// Whether the sphere's centre lies in the box from `lo` to `hi` (closed), exactly: for each
    /// coordinate k, the signs of y_k - b = (δ (E_0k - b) + Z_k + σ n_k) / δ at both bounds b.
    /// `None` for a bound that is not finite.
    pub fn centre_within(&self, lo: [f64; 3], hi: [f64; 3]) -> Option<bool> {
        let line = &self.line;
        let above = |k: usize, b: f64| -> Option<Ordering> {
            let p = line.delta.mul(&line.e0[k].sub(&Dyadic::from_f64(b)?)).add(&line.z[k]);
            Some(times(line.delta.sign(), line.sign_at(&p, &line.n[k], self.root)))
        };
        for k in 0..3 {
            if above(k, lo[k])? == Ordering::Less || above(k, hi[k])? == Ordering::Greater {
                return Some(false);
            }
        }
        Some(true)
    }

    /// The sign of det[E_k - y] over the sphere's own four events with the one in `slot`
    /// replaced by `other`'s (`None`: none replaced), y being the sphere's event. Dividing by
    /// the positive time gaps turns the rows into (u_k, -1) with u_k the unit vector from the
    /// sphere's centre to ball k's, so ratios of these signs are the signs of the affine
    /// coordinates of u_other in the tetrahedron of the four u_k (Cramer's rule).
    pub fn replaced_determinant_sign(&self, slot: Option<usize>, other: &Ball) -> Option<Ordering> {
        let mut rows = self.own.clone();
        if let Some(k) = slot {
            rows[k] = event(other)?;
        }
        Some(self.determinant_sign(&rows))
    }

    /// The sign of det[E_k - y] over the events of `balls`, in their order.
    pub fn determinant_sign_over(&self, balls: [&Ball; 4]) -> Option<Ordering> {
        let rows: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
        Some(self.determinant_sign(&rows.try_into().ok()?))
    }

    /// det[F_i - y] = det[F_0 - y; F_1 - F_0; F_2 - F_0; F_3 - F_0] = -N.(F_0 - y) with N the
    /// generalised cross product of the last three rows, and δ (F_0 - y) = δ (F_0 - E_0) - Z - σ n.
    fn determinant_sign(&self, rows: &[Event; 4]) -> Ordering {
        let line = &self.line;
        let d: [Event; 3] = std::array::from_fn(|i| sub(&rows[i + 1], &rows[0]));
        let normal = cross4(&d);
        let p = line.delta.mul(&dot(&normal, &sub(&rows[0], &line.e0))).sub(&dot(&normal, &line.z));
        let q = dot(&normal, &line.n).neg();
        times(line.delta.sign(), line.sign_at(&p, &q, self.root)).reverse()
    }
}

/// Whether the quadratic of four balls' tangent spheres is exactly linear (a = η(n, n) = 0: the
/// balls have a common tangent plane, and the second root is at infinity). `None` when the
/// events are dependent or not finite.
pub(crate) fn quadratic_is_linear(balls: [&Ball; 4]) -> Option<bool> {
    Some(Line::new(balls)?.a.sign() == Ordering::Equal)
}

/// Whether four balls have exactly one tangent sphere of multiplicity two: their quadratic is
/// not linear and its discriminant is exactly zero (whether that sphere is external is not
/// asked). `None` when the events are dependent or not finite.
pub(crate) fn has_double_root(balls: [&Ball; 4]) -> Option<bool> {
    Some(Line::new(balls)?.has_double_root())
}

/// The double tangent sphere of four balls as a scaled event: (N, s) with the sphere's event
/// y = N / s, all exact. At Δ = 0 the root is σ = -b / a, so y = E_0 + (Z + σ n) / δ =
/// (aδ E_0 + a Z - b n) / (aδ). `None` unless the quadratic has a double root.
pub(crate) fn scaled_double_root(balls: [&Ball; 4]) -> Option<(Event, Dyadic)> {
    let line = Line::new(balls).filter(Line::has_double_root)?;
    let s = line.a.mul(&line.delta);
    let y = std::array::from_fn(|k| s.mul(&line.e0[k]).add(&line.a.mul(&line.z[k])).sub(&line.b.mul(&line.n[k])));
    Some((y, s))
}

/// The direction n of the line of tangent-sphere events of four balls (in this order), along
/// which their labels ascend: label 1 is the root farther along +n. `None` when their events
/// are dependent or not finite.
pub(crate) fn line_direction(balls: [&Ball; 4]) -> Option<Event> {
    Some(Line::new(balls)?.n)
}

/// s (y₀ − E_b) for the event y₀ = y / s of a sphere held as [`scaled_double_root`] holds it:
/// ball b's vector to it, scaled by s (which changes no ratio or sign a caller takes of it
/// once s > 0, and only flips them otherwise).
pub(crate) fn scaled_gap(y: &Event, s: &Dyadic, b: &Ball) -> Option<Event> {
    let e = event(b)?;
    Some(std::array::from_fn(|k| y[k].sub(&s.mul(&e[k]))))
}

/// Whether four balls' events are dependent (the line of their tangent-sphere events is not
/// defined: infinitely many spheres or none), decided exactly; `None` for non-finite input.
pub(crate) fn events_are_dependent(balls: [&Ball; 4]) -> Option<bool> {
    let e: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
    Some(dependent(&std::array::from_fn(|i| sub(&e[i + 1], &e[0]))))
}

/// Whether three differences of events are linearly dependent: their generalised cross
/// product (every 3x3 minor) is zero.
fn dependent(d: &[Event; 3]) -> bool {
    cross4(d).iter().all(|x| x.sign() == Ordering::Equal)
}

/// Whether three balls' events lie on one line (equal balls with collinear centres, say),
/// decided exactly: then no point is equidistant from all three, or a whole plane's worth.
/// `None` for non-finite input.
pub(crate) fn three_events_are_collinear(balls: [&Ball; 3]) -> Option<bool> {
    let e: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
    let (u, v) = (sub(&e[1], &e[0]), sub(&e[2], &e[0]));
    let minor = |i: usize, j: usize| u[i].mul(&v[j]).sub(&u[j].mul(&v[i]));
    Some((0..4).all(|i| (i + 1..4).all(|j| minor(i, j).sign() == Ordering::Equal)))
}

/// The signs of λ in E_other = Σ λ_k E_k, Σ λ_k = 1, over three balls' events, when other's
/// event lies in their affine plane and it touches every sphere of their edge; `None` when it
/// does not, when the three are collinear, or for non-finite input. With D_k = E_k - E_0 and X = E_other - E_0, X = λ_1 D_1 + λ_2 D_2 is
/// solved by Cramer's rule on two coordinates whose 2x2 minor is not zero.
pub(crate) fn affine_coordinate_signs(balls: [&Ball; 3], other: &Ball) -> Option<[Ordering; 3]> {
    let e: Vec<Event> = balls.iter().map(|b| event(b)).collect::<Option<_>>()?;
    let x = sub(&event(other)?, &e[0]);
    let (d1, d2) = (sub(&e[1], &e[0]), sub(&e[2], &e[0]));
    let minor = |u: &Event, v: &Event, i: usize, j: usize| u[i].mul(&v[j]).sub(&u[j].mul(&v[i]));
    if !dependent(&[d1.clone(), d2.clone(), x.clone()]) {
        return None;
    }
    let (i, j) = (0..4).flat_map(|i| (i + 1..4).map(move |j| (i, j))).find(|&(i, j)| minor(&d1, &d2, i, j).sign() != Ordering::Equal)?;
    let det = minor(&d1, &d2, i, j);
    let l1 = minor(&x, &d2, i, j);
    let l2 = minor(&d1, &x, i, j);
    let l0 = det.sub(&l1).sub(&l2);
    // Dependence alone is not a tie along the edge (equal balls with coplanar centres off the
    // circle are dependent too). For y on the gates' edge, η(y − E_x, y − E_x) equals the
    // constant −Σ_{i<j} λ_i λ_j η(E_i − E_j, E_i − E_j): `other` touches every sphere of the
    // edge exactly when that is zero, here with each λ_i scaled by det.
    let pair = |i: usize, j: usize| {
        let d = sub(&e[i], &e[j]);
        eta(&d, &d)
    };
    let l = [&l0, &l1, &l2];
    let constant = l[0].mul(l[1]).mul(&pair(0, 1)).add(&l[0].mul(l[2]).mul(&pair(0, 2))).add(&l[1].mul(l[2]).mul(&pair(1, 2)));
    if constant.sign() != Ordering::Equal {
        return None;
    }
    let s = det.sign();
    Some([times(l0.sign(), s), times(l1.sign(), s), times(l2.sign(), s)])
}

/// The Euclidean product of two events' coordinates.
pub(crate) fn dot(a: &Event, b: &Event) -> Dyadic {
    (1..4).fold(a[0].mul(&b[0]), |s, k| s.add(&a[k].mul(&b[k])))
}

/// Where `other` is relative to tangent sphere `label` of `balls` (in the order of
/// [`crate::Vertex::balls`]; labels as [`crate::Diagram::vertex_sphere`]): `Greater` when it reaches
/// into the sphere, `Equal` when it touches it from outside, `Less` when it is clear of it.
/// `None` when the four balls have no such sphere or infinitely many.
pub(crate) fn side_of_tangent_sphere(balls: [&Ball; 4], label: u32, other: &Ball) -> Option<Ordering> {
    ExactSphere::new(balls, label)?.side(other)
}

/// [`side_of_tangent_sphere`] for many balls against one sphere: the sphere's exact form, most
/// of the cost, is made once.
pub(crate) fn sides_of_tangent_sphere(balls: [&Ball; 4], label: u32) -> Option<impl Fn(&Ball) -> Option<Ordering>> {
    let sphere = ExactSphere::new(balls, label)?;
    Some(move |other: &Ball| sphere.side(other))
}
