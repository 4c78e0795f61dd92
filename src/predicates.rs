//! Every decision that shapes the topology of the diagram is made here, and only here.
//!
//! The numbers these functions judge are computed in floating point by the solver
//! (`tangent.rs`), the edge frame (`edge_frame.rs`) and the ray walk (`discovery.rs`); each
//! function below turns such numbers into a discrete answer. Keeping the answers in one module
//! means a certified version (error bounds with an exact fallback) can replace this one without
//! touching the tracer. Certified so far: [`contains`] (which balls are hidden), from the input
//! doubles, with a floating-point filter and an exact fallback (`exact.rs`),
//! [`events_are_dependent`] (Shewchuk's orient3d bound, then big integers), and, after the
//! fact, the emptiness of each new vertex's sphere: the floating-point answers outside the
//! tie band are proven by `proven_emptiness_box` (a contraction test, `sphere_proof.rs`) or,
//! where that test fails, by `exactly_located_sphere` (where the exact sphere is, decided
//! exactly), the balls inside it are placed exactly, and the vertices where that fails are listed
//! ([`crate::Diagram::unproven_vertices`]). The exact
//! emptiness test [`side_of_tangent_sphere`] decides near ties of the end-vertex search
//! ([`first_along_edge_near_ties`], within a relative band that is a filter, not a proven
//! bound), and exact ties (five balls on one sphere) are broken by a symbolic perturbation of
//! the radii ([`perturbed_side_of_tangent_sphere`], [`tied_ball_ahead`], `perturbation.rs`),
//! so that a tie gives several vertices at one point that fit together; a ball within rounding
//! of a vertex's sphere, exactly outside, is put ahead of or behind each edge's start by the
//! same exact side ([`close_sphere_at_start`]). Exact too: whether a
//! vertex-less edge exists and is closed
//! ([`vertexless_trisector`], big integers, asked only when one is about to be recorded).
//! Near duplicates are compared with their twins through differences that keep their digits
//! ([`twin_reaches_in`], [`support_exceeds`]: floating point with a bound relative to the
//! twins' offset, and to the rounding of a sphere's centre among them, beyond which the exact
//! side decides); touches of two twins along an edge are ordered exactly, but for two twins of
//! a gate whose touches lie clearly apart ([`clearly_first_along_edge`]). Whether a
//! face can be edge-less is asked of every other ball far out on its sheet
//! ([`beats_pair_at_infinity`], floating point with an error bound that makes no claim near a
//! tie). The other decisions are plain floating-point signs, with ties broken
//! deterministically where noted; an undecidable tie that would corrupt the graph is caught by
//! the tracer's consistency checks and reported as `Error::Degenerate`.

use crate::ball::Ball;
use glam::DVec4;
use std::cmp::Ordering;

/// Whether ball `outer` contains ball `inner`, internal tangency included:
/// |c_inner - c_outer| + r_inner <= r_outer. Certified: the floating-point value of
/// (r_outer - r_inner)² - |c_inner - c_outer|² decides when it is farther from zero than its
/// rounding error can be; otherwise the input doubles are evaluated exactly (`exact.rs`).
pub fn contains(outer: &Ball, inner: &Ball) -> bool {
    let dr = outer.radius - inner.radius;
    // A rounded difference of two doubles has the sign of the exact one.
    if dr < 0.0 {
        return false;
    }
    let d2: f64 = (0..3)
        .map(|k| {
            let d = inner.center[k] - outer.center[k];
            d * d
        })
        .sum();
    let value = dr * dr - d2;
    if value.abs() > CONTAINMENT_ERROR * (dr * dr + d2) + f64::MIN_POSITIVE {
        return value > 0.0;
    }
    match crate::exact::containment_sign((outer.center, outer.radius), (inner.center, inner.radius)) {
        Some(sign) => sign != Ordering::Less,
        // Not finite (no answer: not contained), or a build without exact arithmetic: the
        // floating-point sign.
        None => value.is_finite() && value >= 0.0,
    }
}

/// A bound on the relative rounding error of (r_o - r_i)² - Σ (c_i - c_o)² in floating point,
/// relative to (r_o - r_i)² + Σ (c_i - c_o)²: each difference and square adds at most one unit
/// in the last place (2^-53) and the three-term sum two, about 6 in all; 16 leaves room.
const CONTAINMENT_ERROR: f64 = 16.0 * f64::EPSILON / 2.0;

/// Where ball `other` is relative to the tangent sphere `sphere` of four balls, decided exactly
/// on the input doubles: `Greater` when it reaches into the sphere (a vertex there would not be
/// empty), `Equal` when it touches it from outside (five balls on one empty sphere), `Less`
/// when it is clear of it. The balls are given in the order of [`crate::Vertex::balls`] and
/// `sphere` is [`crate::Diagram::vertex_sphere`]. `None` when the four balls have no such sphere, or
/// infinitely many. The tracer asks it only for near ties ([`first_along_edge_near_ties`]); it
/// costs about 20 µs a call (big integers throughout, no floating-point filter; 21,057 calls on
/// the vertices of four 40-ball diagrams took 0.38 s).
pub fn side_of_tangent_sphere(balls: [&Ball; 4], sphere: u32, other: &Ball) -> Option<Ordering> {
    crate::exact_sphere::side_of_tangent_sphere(balls, sphere, other)
}

/// Whether the floating-point answers of a vertex's emptiness test are proven right for every
/// ball whose computed gap to the sphere `y` of `events` is more than `tolerance` either way
/// (the balls within it are asked of the exact side): if so, the half-width w of a box around
/// y's centre that holds the centre of exactly one tangent sphere of the four balls. A ball's
/// true gap differs from the computed one by at most how far the true sphere is from y,
/// |p* - p| + |t* - t|, which a contraction test proves (`sphere_proof.rs`, on a box of a fifth
/// of the tolerance, then of 1/80 and 1/1280, which a sphere far out, whose Jacobian varies
/// fast across the box, may need), plus the rounding of the computed gap |p - c| - r - t: at
/// most 4 ε (|p - c| + r + |t|), for every ball that can come near the sphere (|p - c| up to
/// twice |t| + `max_radius` + tolerance; one farther away is far outside either way) at most
/// 4 ε (3 |t| + 3 max_radius + 2 tolerance). Proven when the two add up to no more than the
/// tolerance. `None` proves nothing, and is every answer in a build with the `no-exact`
/// feature, whose cost is what the certification costs.
pub(crate) fn proven_emptiness_box(events: &[DVec4; 4], y: DVec4, tolerance: f64, max_radius: f64) -> Option<ProvenBox> {
    if cfg!(feature = "no-exact") {
        return None;
    }
    let gap_rounding = gap_rounding(y, tolerance, max_radius);
    let (w, moved) = crate::sphere_proof::first_proven_box(events, y, &proof_boxes(tolerance), |moved| moved + gap_rounding <= tolerance)?;
    Some(ProvenBox { w, moved })
}

/// The half-widths of the boxes the contraction test tries in turn around a vertex's sphere,
/// for the emptiness band `tolerance`: a fifth of it, then 1/80 and 1/1280, which a sphere far
/// out, whose Jacobian varies fast across the box, may need.
fn proof_boxes(tolerance: f64) -> [f64; 3] {
    [5.0, 80.0, 1280.0].map(|part| tolerance / part)
}

/// The half-widths [`exactly_located_sphere`] tries, in fifths of the tolerance: the solver's
/// sphere of four nearly collinear balls 10⁵ Å out was off by up to 10³ tolerances (near-flat
/// fuzz input), and each try is one exact test.
const LOCATING_BOXES: [f64; 8] = [1.0, 8.0, 64.0, 512.0, 4096.0, 32768.0, 262144.0, 2097152.0];

/// The bound on a ball's computed gap to a vertex's sphere of [`proven_emptiness_box`], by
/// another route, for a sphere where the contraction test fails (four near copies of one ball,
/// whose Jacobian is nearly singular; far spheres the solver is off on): the exact tangent
/// sphere `sphere` of `balls` (their events `events`) has its centre within w of y's in each
/// coordinate, decided exactly, for the first w of [`LOCATING_BOXES`] for which it does; then
/// it is within `moved` = 2√3 w + |f_0(y)| of y, as in the contraction test. The floating-point
/// answers of the emptiness test are proven for every ball whose computed gap is more than the
/// returned `band` either way: `tolerance` itself when w = tolerance / 5 holds the centre, a
/// wider band otherwise, within which the balls the test did not ask of the exact side must be
/// placed by the exact sphere (`LocatedSphere::sphere`). This proves where the sphere is, not
/// that it is the only one there (the emptiness test needs the former only), and costs an
/// exact sphere: the build asks it only where [`proven_emptiness_box`] proved nothing. `None`
/// proves nothing (and is every answer with the `no-exact` feature).
pub(crate) fn exactly_located_sphere(
    balls: [&Ball; 4],
    sphere: u32,
    events: &[DVec4; 4],
    y: DVec4,
    tolerance: f64,
    max_radius: f64,
) -> Option<LocatedSphere> {
    if cfg!(feature = "no-exact") || !y.is_finite() {
        return None;
    }
    let exact = crate::exact_sphere::ExactSphere::new(balls, sphere)?;
    let w = LOCATING_BOXES.iter().map(|part| tolerance / 5.0 * part).find(|&w| centre_in_box(&exact, y, w))?;
    let length0 = (y.truncate() - events[0].truncate()).length();
    let moved = crate::sphere_proof::motion_within(w, crate::sphere_proof::radius_residual_bound(events[0], y, length0));
    let band = if moved + gap_rounding(y, tolerance, max_radius) <= tolerance {
        tolerance
    } else {
        2.0 * (moved + gap_rounding(y, 0.0, max_radius))
    };
    (moved + gap_rounding(y, band, max_radius) <= band).then_some(LocatedSphere {
        sphere: LabelledSphere(exact),
        proven: ProvenBox { w, moved },
        band,
    })
}

/// What [`exactly_located_sphere`] found: the exact sphere, where it is, and the band of
/// computed gaps within which balls must be decided exactly.
pub(crate) struct LocatedSphere {
    pub sphere: LabelledSphere,
    pub proven: ProvenBox,
    pub band: f64,
}

/// The exact tangent sphere of a vertex's own label, shown to be the one near its
/// floating-point sphere ([`labelled_sphere_in_box`], [`exactly_located_sphere`]).
pub(crate) struct LabelledSphere(crate::exact_sphere::ExactSphere);

impl LabelledSphere {
    /// Where `other` is relative to the sphere, as [`side_of_tangent_sphere`] says.
    pub fn side(&self, other: &Ball) -> Option<Ordering> {
        self.0.side(other)
    }
}

/// Whether `label` is proven to be the exact label of the tangent sphere of `events` within `w`
/// of `y` ([`proven_emptiness_box`]), when the solver found a second one, `twin`: the
/// contraction test proves a sphere within w' of the twin too, the two boxes lie apart along
/// some centre coordinate k, so the exact line has two valid roots there and the sign of
/// their difference along k is the computed one; and the exact generalised cross product n
/// of the solver's rows, whose direction orders the labels (ascending along n, in
/// `exact_sphere.rs` as in `tangent.rs`), has the computed sign in component k: its minor,
/// from rows each rounded once, is off by at most 16 u times the minor's permanent (three
/// roundings of each product's factors, six of its evaluation, and room). Then label 0 is
/// the sphere from which the other lies along +n. Cheaper by far than the exact sphere; `false`
/// proves nothing.
pub(crate) fn twin_label_is_proven(events: &[DVec4; 4], y: DVec4, w: f64, twin: DVec4, tolerance: f64, label: u32) -> bool {
    if cfg!(feature = "no-exact") {
        return false;
    }
    let Some((w_twin, _)) = crate::sphere_proof::first_proven_box(events, twin, &proof_boxes(tolerance), |_| true) else { return false };
    let apart = |k: usize| (twin[k] - y[k]).abs() * (1.0 - 4.0 * f64::EPSILON) - (w + w_twin) * (1.0 + 4.0 * f64::EPSILON);
    let Some(k) = (0..3).max_by(|&i, &j| apart(i).total_cmp(&apart(j))) else { return false };
    if !(apart(k) > 0.0) {
        return false;
    }
    let rows = crate::tangent::solver_rows(events);
    let n = crate::minkowski::cross4(rows[0], rows[1], rows[2]);
    if !(n[k].abs() > 16.0 * f64::EPSILON * minor_permanent(&rows, k)) {
        return false;
    }
    let twin_is_ahead = (twin[k] - y[k] > 0.0) == (n[k] > 0.0);
    label == if twin_is_ahead { 0 } else { 1 }
}

/// The permanent of |rows| with column `k` left out: Σ over the six products of the minor's
/// expansion of their absolute values (rounded up by a relative 8 u, within the slack of its
/// use).
fn minor_permanent(rows: &[DVec4; 3], k: usize) -> f64 {
    let cols: Vec<usize> = (0..4).filter(|&j| j != k).collect();
    let m = |i: usize, j: usize| rows[i][cols[j]].abs();
    let two = |a: usize, b: usize| m(1, a) * m(2, b) + m(1, b) * m(2, a);
    (m(0, 0) * two(1, 2) + m(0, 1) * two(0, 2) + m(0, 2) * two(0, 1)) * (1.0 + 8.0 * f64::EPSILON)
}

/// A bound on the rounding of a ball's computed gap |p - c| - r - t to the sphere y, for every
/// ball that can come near it ([`proven_emptiness_box`]).
fn gap_rounding(y: DVec4, tolerance: f64, max_radius: f64) -> f64 {
    4.0 * f64::EPSILON * (3.0 * y.w.abs() + 3.0 * max_radius + 2.0 * tolerance)
}

/// What [`proven_emptiness_box`] and [`exactly_located_sphere`] prove: a tangent sphere has its
/// centre within `w` of y's in each coordinate (exactly one, from the former; from the latter,
/// the exact sphere of the vertex's own label), and it is within `moved` of y
/// (|p* - p| + |t* - t|).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ProvenBox {
    pub w: f64,
    pub moved: f64,
}

/// Whether near duplicate `k` of a vertex's ball `j` is proven outside the vertex's true
/// sphere, which is within `moved` of `y`: its gap from the exact offset
/// ([`crate::near_duplicates::twin_gap`]) exceeds that gap's rounding and how far the sphere
/// can have moved it ([`crate::near_duplicates::twin_gap_error`]). What the tracer's offset
/// filter decided for the copy is then proven, without the exact sphere.
pub(crate) fn twin_outside_is_proven(k: DVec4, j: DVec4, y: DVec4, moved: f64) -> bool {
    let (gap, _) = crate::near_duplicates::twin_gap(k, j, y);
    crate::near_duplicates::twin_gap_error(k, j, y, moved).is_some_and(|error| gap > error)
}

/// The exact sphere `sphere` of `balls`, the one the exact side judged the balls near a
/// vertex's sphere by, if it is the one [`proven_emptiness_box`] found within `w` of the centre
/// `y`: its centre is in the box of half-width w, decided exactly (the box's bounds rounded
/// inwards, so that the box tested lies in the proven one). A label the floating-point solver
/// got wrong fails here. The sphere it returns decides the near duplicates whose offset is
/// too small to prove them outside.
pub(crate) fn labelled_sphere_in_box(balls: [&Ball; 4], sphere: u32, y: DVec4, w: f64) -> Option<LabelledSphere> {
    let exact = crate::exact_sphere::ExactSphere::new(balls, sphere)?;
    centre_in_box(&exact, y, w).then_some(LabelledSphere(exact))
}

/// Whether the exact sphere's centre is within `w` of y's in each coordinate (the box's bounds
/// rounded inwards, so that the box tested lies in that one).
fn centre_in_box(exact: &crate::exact_sphere::ExactSphere, y: DVec4, w: f64) -> bool {
    let centre = y.truncate().to_array();
    let (lo, hi) = (centre.map(|c| next_up(c - w)), centre.map(|c| -next_up(-(c + w))));
    exact.centre_within(lo, hi) == Some(true)
}

/// The least double above `x` (`f64::next_up`, which the crate's minimum Rust, 1.80, lacks);
/// `x` itself when it is NaN or +∞.
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits + 1 } else { bits - 1 })
}

/// [`side_of_tangent_sphere`] of one sphere for many balls, made once: `None` when the four
/// balls have no such sphere, or infinitely many. Near-flat sheets put dozens of balls within
/// rounding of one huge vertex sphere.
pub fn sides_of_tangent_sphere(balls: [&Ball; 4], sphere: u32) -> Option<impl Fn(&Ball) -> Option<Ordering>> {
    crate::exact_sphere::sides_of_tangent_sphere(balls, sphere)
}

/// [`side_of_tangent_sphere`] with exact ties broken by the symbolic perturbation of the radii
/// (`perturbation.rs`): `Greater` or `Less`, never `Equal`. This is the emptiness the tracer
/// builds the diagram for: five balls on one empty sphere give distinct vertices at one point.
pub fn perturbed_side_of_tangent_sphere(balls: [&Ball; 4], sphere: u32, other: &Ball) -> Option<Ordering> {
    crate::perturbation::perturbed_side(balls, sphere, other)
}

/// Under the same perturbation, which way a ball that touches a vertex's sphere exactly lies on
/// the edge of the vertex's balls but the one in slot `start`, traced away from that ball:
/// `Greater` just ahead (the edge ends there, at a vertex at the same point), `Less` just
/// behind, `Equal` when first order does not tell (its touching direction is coplanar with the
/// gates'). `None` when the four balls have no such sphere or infinitely many.
pub fn tied_ball_ahead(balls: [&Ball; 4], sphere: u32, start: usize, other: &Ball) -> Option<Ordering> {
    crate::perturbation::tied_ball_ahead(balls, sphere, start, other)
}

/// For a ball tied with a vertex where [`tied_ball_ahead`] is `Equal`: its gap along the edge
/// of `gates` has a double zero there (it and the gates have a double tangent sphere), and this
/// is the sign of the gap's curvature along the edge, decided exactly (`exact_curvature.rs`):
/// `Greater` when the ball stays clear on both sides, so that it ends the edge nowhere (its
/// only touch is that one), `Less` when it reaches in on both sides. `None` when the four
/// balls have no double root or the curvature is zero.
pub fn gap_curvature_at_double_root(gates: [&Ball; 3], other: &Ball) -> Option<Ordering> {
    crate::exact_curvature::gap_curvature_at_double_root(gates, other)
}

/// Under the perturbation, whether a ball whose gap along the edge of `gates` has a double zero
/// (it and the gates have a double tangent sphere) reaches into the perturbed edge's spheres
/// near that point (`Greater`: the double sphere parts into two) or stays clear (`Less`: where
/// its gap curves up, [`gap_curvature_at_double_root`], it ends the edge nowhere near there).
/// `None` when the four balls have no double root, or a touching direction is not defined.
pub fn perturbed_side_at_double_root(gates: [&Ball; 3], other: &Ball) -> Option<Ordering> {
    crate::perturbation::perturbed_side_at_double_root(gates, other)
}

/// The decisions at a double sphere, which the perturbation may part in two, other balls
/// touching it too or not (`exact_parting.rs`, README "Parted double spheres"): along the
/// trisector of three gates through it, which balls are on the gates' circle and how each
/// one's perturbed gap B + A s² goes ([`CircleBall`]: its curvature, where it touches, which of two touches comes
/// first, its side of another's touch), which way an off-circle ball's gap changes, and the
/// label of a parted sphere on either side. Exact on the input doubles.
pub(crate) use crate::exact_parting::{CircleBall, TrisectorTie};

/// Whether the edge of three gates that leaves a vertex of theirs and `start` away from `start`
/// runs towards the vertex's twin (the other tangent sphere of the four balls, `true`: it ends
/// there unless another ball comes first) or away from it (`false`), decided exactly on the
/// input doubles (`exact_twin.rs`). On the frames of near-duplicate gates the floating-point
/// direction is not reliable enough to say. `None` when the exact data do not decide.
pub fn twin_sphere_ahead(gates: [&Ball; 3], start: &Ball) -> Option<bool> {
    crate::exact_twin::twin_is_ahead(gates, start)
}

/// Under the perturbation, whether a ball tied with three gates along their whole edge (its
/// event in the affine plane of theirs: equal balls with cocircular centres) reaches into the
/// edge's spheres (`Greater`: there is no such edge) or stays clear (`Less`). `None` when the
/// ball is not tied so.
pub fn perturbed_side_along(gates: [&Ball; 3], other: &Ball) -> Option<Ordering> {
    crate::perturbation::perturbed_side_along(gates, other)
}

/// How far out, in scene extents, a confirmed tangent sphere must be for
/// [`far_sphere_is_at_infinity`] to be asked: far vertices of nearly flat hull quadruples reach
/// 10⁶ extents; a root at infinity rounds to 10¹⁵ and beyond.
pub const FAR_ROOT_EXTENTS: f64 = 1e9;

/// Whether a tangent sphere of four balls found very far out (beyond [`FAR_ROOT_EXTENTS`]) is a
/// root at infinity that rounding made finite: their quadratic is exactly linear (a common
/// tangent plane), decided on the input doubles. Such a sphere is no vertex.
pub fn far_sphere_is_at_infinity(balls: [&Ball; 4]) -> bool {
    crate::exact_sphere::quadratic_is_linear(balls) == Some(true)
}

/// Whether ball `a` is taken for ball `b` by [`crate::Options::merge_within`] = `within`: their
/// centres lie within `within` of each other and their radii differ by no more than it, in
/// floating point (a tolerance the caller chose, not a tie to decide exactly).
pub fn merges(a: &Ball, b: &Ball, within: f64) -> bool {
    merge_separation(a, b) <= within
}

/// How far apart [`merges`] takes two balls to be: the larger of their centres' distance and
/// their radii's difference, in floating point. They merge exactly when this is `within` or
/// less.
pub fn merge_separation(a: &Ball, b: &Ball) -> f64 {
    let apart = (0..3).map(|k| (a.center[k] - b.center[k]).powi(2)).sum::<f64>().sqrt();
    apart.max((a.radius - b.radius).abs())
}

/// Whether the one tangent sphere of four balls is a double root, decided exactly: their two
/// spheres coincide. Such a sphere is no vertex as it stands (README, "Double roots"): the
/// perturbation of the radii parts it into two (`tracer/parting.rs`) or into none. Along the
/// trisector of any three of the balls the fourth's gap has a double zero there: where it parts
/// into none and the gap curves up, an edge of the three passes through the point, the fourth
/// ball only touching it.
pub fn is_double_tangent_sphere(balls: [&Ball; 4]) -> bool {
    crate::exact_sphere::has_double_root(balls) == Some(true)
}

/// Whether the events of four balls are dependent, decided exactly: their tangent spheres are
/// none or infinitely many (four equal balls with coplanar centres, whose trisectors coincide).
/// A floating-point filter with Shewchuk's orient3d bound answers first (`dependence.rs`).
pub fn events_are_dependent(balls: [&Ball; 4]) -> Option<bool> {
    crate::dependence::events_are_dependent(balls)
}

/// Whether the events of three balls lie on one line, decided exactly: equal balls with
/// collinear centres, whose trisector is empty (the frame of a walk that reached one far out
/// by rounding is no edge).
pub fn three_events_are_collinear(balls: [&Ball; 3]) -> Option<bool> {
    crate::exact_sphere::three_events_are_collinear(balls)
}

/// Whether three centres lie on one line, exactly: their events with the radii set to zero are
/// collinear.
pub fn three_centres_are_collinear(balls: [&Ball; 3]) -> bool {
    let [a, b, c] = balls.map(|x| Ball::new(x.center, 0.0));
    three_events_are_collinear([&a, &b, &c]) == Some(true)
}

/// Whether a tangent sphere of four balls can be the touch the end-vertex search found, from
/// the distance between their events, how far out the touch is, and `near`, the size of the
/// sphere and the scene (their lengths added). A touch at infinity (a conic's asymptote, where
/// four balls have a common tangent plane and their quadratic a root at infinity) is put 10¹⁶
/// out by rounding, while the one finite sphere is near the balls: refuted when the touch is a
/// million times farther out than that size and a thousandth of its distance away from the
/// sphere. Anything else is confirmed as before: elsewhere the search's touch points are less
/// precise than the solver's (near duplicates), and they agree to far better than that.
#[inline]
pub fn sphere_confirms_touch(distance: f64, touch: f64, near: f64) -> bool {
    !(touch > 1e6 * near && distance > 1e-3 * touch)
}

/// Whether ball `j` hides ball `i`: `j` contains `i`, and for identical balls only the one with
/// the smaller index is kept, so that exactly one of a group of duplicates stays visible.
pub fn hides(j: usize, outer: &Ball, i: usize, inner: &Ball) -> bool {
    if !contains(outer, inner) {
        return false;
    }
    if outer == inner {
        return j < i;
    }
    true
}

/// Whether a tangency is external, i.e. the sphere's event lies on the future (not the past)
/// sheet of the ball's light cone. `time_gap` is t + r for sphere radius t and ball radius r.
#[inline]
pub fn is_future(time_gap: f64) -> bool {
    time_gap >= 0.0
}

/// Whether a point with conic parameter `m` lies ahead of the start point on the traced part of
/// an edge. The edge, in its frame, is α² + κβ² = 2β, met from the start point (the origin) in
/// the +α direction; `m = α/β`. On an ellipse (κ > 0) every other point is ahead; on a hyperbola
/// or parabola only the points with m > 0 on the start point's branch (m² + κ > 0).
#[inline]
pub fn is_ahead(m: f64, kappa: f64) -> bool {
    if !m.is_finite() {
        return false;
    }
    if kappa > 0.0 {
        return true;
    }
    m > 0.0 && m * m + kappa > 0.0
}

/// Whether a point of an unbounded edge lies ahead of the start point, from how far it is
/// beyond it in height over the gates' plane, in the walking direction (see `height_order.rs`).
#[inline]
pub fn is_ahead_by_height(ahead: f64) -> bool {
    ahead > 0.0
}

/// Whether q(m) = c m² - 2a m + d is non-negative somewhere on [lo, +∞) (lo may be -∞): the
/// test that lets the end-vertex search skip a box of balls (`EdgeFrame::may_reach`). A `false`
/// skips balls, so anything not a number answers `true`; the callers grow the tested ball by a
/// margin far above the rounding of c, a and d.
pub fn quadratic_reaches_positive(c: f64, a: f64, d: f64, lo: f64) -> bool {
    let at = |m: f64| c * m * m - 2.0 * a * m + d;
    if !(c.is_finite() && a.is_finite() && d.is_finite()) || c > 0.0 {
        return true;
    }
    if c == 0.0 {
        // Linear: rising to +∞, or largest at lo.
        return a < 0.0 || (a == 0.0 && d >= 0.0) || (a > 0.0 && (lo == f64::NEG_INFINITY || at(lo) >= 0.0));
    }
    // Concave: largest at the vertex a/c if that is in range (a/c >= lo), else at lo; there
    // q = d - a²/c. Both conditions are multiplied through by c < 0: no division in the search's
    // most frequent test.
    if a <= c * lo {
        !(a * a < c * d)
    } else {
        !(at(lo) < 0.0)
    }
}

/// How far below zero, relative to the size of its terms, a quadratic must be at a point for
/// [`roots_clearly_below`] to trust it: far above the rounding of its evaluation (1e-16), and
/// far below what most balls behind the best touch show.
const BELOW_MARGIN: f64 = 1e-9;

/// Whether every root of qa m² + qb m + qc, as `tangent::quadratic_roots` computes them, lies below
/// `m0`, known without computing them (no square root, no division): the parabola opens
/// downwards and is falling and clearly negative at m0. A root r of f then has
/// |f'(r)| |m0 - r| or, near a double root, |qa| (m0 - r)² above the margin, so the distance to
/// m0 is a thousand times the root's rounding error or more.
pub fn roots_clearly_below(qa: f64, qb: f64, qc: f64, m0: f64) -> bool {
    if !(m0.is_finite() && qa < 0.0) {
        return false;
    }
    let slope = 2.0 * qa * m0 + qb;
    let value = (qa * m0 + qb) * m0 + qc;
    let size = (qa * m0 * m0).abs() + (qb * m0).abs() + qc.abs();
    slope < 0.0 && value < -BELOW_MARGIN * size
}

/// Order of two points ahead on an edge by their parameters: the larger `m` comes first.
/// Equal parameters (five balls tangent to one sphere) are ordered by ball index, so the choice
/// is deterministic; the tracer's consistency checks catch a choice that breaks the graph.
#[inline]
pub fn first_along_edge(m_a: f64, ball_a: u32, m_b: f64, ball_b: u32) -> Ordering {
    match m_b.partial_cmp(&m_a).unwrap_or(Ordering::Equal) {
        Ordering::Equal => ball_a.cmp(&ball_b),
        o => o,
    }
}

/// Relative gap between two touch parameters within which [`first_along_edge_near_ties`] asks
/// the exact predicate: about 10⁷ units in the last place, far above the rounding of a
/// well-conditioned touch and far below the gap between touches of different vertices in
/// molecular input. It is a filter chosen by those scales, not a proven bound on the error of m.
const NEAR_TIE: f64 = 1e-9;

/// Whether a touch at parameter `m_a` comes before one at `m_b` by more than the band of near
/// ties of [`first_along_edge_near_ties`].
#[inline]
pub fn clearly_first_along_edge(m_a: f64, m_b: f64) -> bool {
    m_a - m_b > NEAR_TIE * m_a.abs().max(m_b.abs())
}

/// A parameter below which no touch can come before, or tie with, a touch at `m_best`: the
/// end-vertex search may skip computing such touches. Lowered by the band of
/// [`first_along_edge_near_ties`], whose exact answer can put a touch with a slightly smaller
/// parameter first.
#[inline]
pub fn last_contender(m_best: f64) -> f64 {
    m_best - NEAR_TIE * m_best.abs()
}

/// [`first_along_edge`], with near ties decided exactly. Ball `a` touches first when it reaches
/// into the tangent sphere of the gates and ball `b` at b's touch (ahead of an empty start
/// sphere, a ball inside that sphere entered before it): `side_of_b_sphere` answers that from
/// the input doubles, as [`perturbed_side_of_tangent_sphere`] does (`Greater`: a reaches in;
/// exact ties broken by the perturbation). It is called only when the two parameters are within
/// a relative 1e-9 of each other, or `close` holds: the balls are twins (near duplicates, whose
/// touches differ by about their offset, 1e-12, while each is computed with the error of the
/// edge's frame) or their touch points are close ([`touch_points_close`]); and the balls
/// differ. `Equal` falls back on the ball order, `None` on floating point.
pub fn first_along_edge_near_ties(
    m_a: f64,
    ball_a: u32,
    m_b: f64,
    ball_b: u32,
    close: bool,
    side_of_b_sphere: impl FnOnce() -> Option<Ordering>,
) -> Ordering {
    let near = close || (m_a - m_b).abs() <= NEAR_TIE * m_a.abs().max(m_b.abs());
    if ball_a == ball_b || !near {
        return first_along_edge(m_a, ball_a, m_b, ball_b);
    }
    match side_of_b_sphere() {
        Some(Ordering::Greater) => Ordering::Less,
        Some(Ordering::Less) => Ordering::Greater,
        Some(Ordering::Equal) => ball_a.cmp(&ball_b),
        None => first_along_edge(m_a, ball_a, m_b, ball_b),
    }
}

/// Whether the sphere of an edge's gates and a ball close to the edge's start sphere (within
/// the emptiness `tolerance` of it, exactly outside), `distance` from the start sphere, is near
/// enough that the exact side of the ball the edge leaves says whether it lies ahead or behind
/// (`Tracer::leave_tie`): within half the tolerance, where no ball farther than the tolerance
/// from the start sphere can touch the edge first (a gap changes no faster than twice the
/// distance the sphere moves) and the leaving ball's gap changes one way only.
#[inline]
pub fn close_sphere_at_start(distance: f64, tolerance: f64) -> bool {
    distance <= tolerance / 2.0
}

/// Whether two touches of an edge, at spheres `a` and `b`, are within a relative 1e-9 of the
/// scene's `extent` and the spheres' radii of each other: a near tie for
/// [`first_along_edge_near_ties`] whatever their parameters say. On a far frame the parameter
/// is a height over the gates' plane, near zero at the start and carrying the absolute error of
/// a far sphere: two balls tied exactly a thousandth of an ångström after the start of an edge
/// 18,000 Å out had heights that differed by more than the relative band, and the wrong one
/// ended the edge (a vertex the other reached into under the perturbation).
#[inline]
pub fn touch_points_close(a: DVec4, b: DVec4, extent: f64) -> bool {
    (a - b).length() <= NEAR_TIE * (extent + a.w.abs().max(b.w.abs()))
}

/// Whether the frame's tangent direction leaves the start ball's cone, i.e. moving along it makes
/// the start ball farther than the gates. `rate` is eta(T, w_gate - w_start).
#[inline]
pub fn tangent_leaves_start(rate: f64) -> bool {
    rate > 0.0
}

/// How large, relative to the lengths of the two vectors it is made of, a start ball's rate along
/// a frame's normalised tangent is taken as it is ([`rate_is_clear`]).
const CLEAR_RATE: f64 = 1e-6;

/// Whether a start ball's rate η(T, G_0 − S) along a frame's normalised tangent T is far from
/// zero, relative to `size_squared` = |T|² |G_0 − S|², for its sign to stand without
/// [`certified_leaves_start`]. Its rounding is about 1e-16 of that size times the frame's
/// condition (how much smaller the tangent is than the product of the vectors it is the cross
/// product of): the sign is wrong only on a frame whose tangent rounding has lost (condition
/// 10¹⁰), where the search along it is not certified either.
#[inline]
pub fn rate_is_clear(rate: f64, size_squared: f64) -> bool {
    rate * rate > CLEAR_RATE * CLEAR_RATE * size_squared
}

/// How small, relative to the product of the lengths of its four vectors, the start ball's rate
/// along an edge's tangent at its vertex must be for [`certified_leaves_start`] to ask its
/// exact sign: far above its rounding (a few units of 1e-16), far below the rate of any start
/// ball whose cone is not nearly tangent to the edge.
const LEAVING_RATE_NEAR_ZERO: f64 = 1e-10;

/// [`tangent_leaves_start`] for `rate` = η(T', G_0 − S) with T' the unnormalised tangent
/// cross4(G_0 − y, G_1 − G_0, G_2 − G_0) (lowered) at vertex y, and `size_squared` the product
/// of the four vectors' squared lengths (a bound on every term of the determinant the rate is,
/// squared; no square roots on every traced edge): a rate within rounding of zero is decided
/// by `exact`, the exact sign of det[G_0 − y; G_1 − y; G_2 − y; S − y], which the rate equals
/// ([`start_rate_sign`]). `None` when the exact rate is zero (the start ball's cone tangent to
/// the edge: its two tangent spheres coincide, and the direction is undecided), or when there
/// is no exact answer and the floating-point rate is zero.
pub fn certified_leaves_start(rate: f64, size_squared: f64, exact: impl FnOnce() -> Option<Ordering>) -> Option<bool> {
    if !rate.is_finite() {
        return None;
    }
    if rate * rate > LEAVING_RATE_NEAR_ZERO * LEAVING_RATE_NEAR_ZERO * size_squared {
        return Some(tangent_leaves_start(rate));
    }
    match exact() {
        Some(Ordering::Equal) => None,
        Some(sign) => Some(sign == Ordering::Greater),
        None => (rate != 0.0).then(|| tangent_leaves_start(rate)),
    }
}

/// The exact sign of det[E_k − y] over `order` (the gates then the start ball), y being tangent
/// sphere `sphere` of `balls` (sorted, as a vertex holds them): the start ball's rate along the
/// edge's tangent ([`certified_leaves_start`]). `None` when the four balls have no such sphere
/// or infinitely many.
pub fn start_rate_sign(balls: [&Ball; 4], sphere: u32, order: [&Ball; 4]) -> Option<Ordering> {
    crate::exact_sphere::ExactSphere::new(balls, sphere)?.determinant_sign_over(order)
}

/// How close to zero a form number must be for [`certified_conic_form`] to ask the exact form:
/// far above its rounding (a few units of 1e-16 on well-conditioned frames), far below the κ
/// of any conic that is not nearly a parabola.
const NEAR_PARABOLA: f64 = 1e-9;

/// Whether an edge frame's conic is a parabola or nearly one (|κ| below 1e-9): its plane is
/// nearly tangent to the light cone, and η-projections onto its nearly null normal lose their
/// digits.
#[inline]
pub fn is_near_parabola(kappa: f64) -> bool {
    kappa.abs() < NEAR_PARABOLA
}

/// A number whose sign is the form of a trisector's conic (κ of an edge frame, α² + κβ² = 2β;
/// the leading coefficient of its in-plane quadratic), with that sign made exact where
/// rounding could have set it: within 1e-9 of zero, `exact_form` (the sign of the form,
/// exact on the input doubles: `Greater` for an ellipse) decides, an exact parabola getting 0
/// and a wrong sign the smallest number of the right one. Whether an edge closes or runs to
/// infinity hangs on that sign: a near parabola read as an ellipse walked on through
/// infinity, and one read with a second in-plane root found a probe point 10¹⁶ out.
pub fn certified_conic_form(form: f64, exact_form: impl FnOnce() -> Option<Ordering>) -> f64 {
    if !is_near_parabola(form) {
        return form;
    }
    conic_form_with_exact_sign(form, exact_form)
}

/// `form` with its sign set by `exact_form` (as in [`certified_conic_form`]) whatever its size:
/// for the κ of a frame seen from far (`EdgeFrame::order_by_height_if_far`), whose digits are
/// all lost. On a jittered lattice block, an edge traced from a vertex 3.2e9 out had κ = 2⁻¹⁰
/// for gates whose trisector is exactly a hyperbola: read as an ellipse it was walked by m, and
/// the vertex it ended at was not empty.
pub fn conic_form_with_exact_sign(form: f64, exact_form: impl FnOnce() -> Option<Ordering>) -> f64 {
    match exact_form() {
        Some(Ordering::Equal) => 0.0,
        Some(Ordering::Greater) if form <= 0.0 => f64::MIN_POSITIVE,
        Some(Ordering::Less) if form >= 0.0 => -f64::MIN_POSITIVE,
        _ => form,
    }
}

/// Whether a conic in the edge frame is closed (an ellipse or circle): κ > 0.
#[inline]
pub fn is_closed_conic(kappa: f64) -> bool {
    kappa > 0.0
}

/// Whether a ball is in front of its near duplicate at a hull triangle's normal n, from the
/// difference `delta` = (c_k − c_j)·n + r_k − r_j of their support values taken from the input
/// doubles, and the length `gap` of (c_k − c_j, r_k − r_j). The differences of close doubles are
/// exact; what is left is the rounding of the dot product and the error of the computed normal
/// (about 1e-15), both relative to `gap`: within 1e-12 of it the two tie (the normal is
/// perpendicular to the pair's offset, as on their bisector plane), and neither shadows.
#[inline]
pub fn support_exceeds(delta: f64, gap: f64) -> bool {
    delta > 1e-12 * gap
}

/// Whether ball `k` is closer than `a` and `b` far out on their bisector sheet, in some direction
/// of its asymptotic cone: then the sheet is not one face, and an edge-less face of a and b is
/// impossible.
///
/// Far out at p = ρu, the distance to ball i is ρ − h_i(u) + O(1/ρ), with support value
/// h_i(u) = c_i·u + r_i. The sheet's far points tend to the circle of directions where h_a = h_b:
/// u·Δ = δ, Δ = c_b − c_a, δ = r_a − r_b, at angle θ from Δ with cos θ = δ/|Δ|. The largest
/// h_k − h_a on that circle is cos θ (w·Δ̂) + sin θ |w × Δ̂| + r_k − r_a, with w = c_k − c_a;
/// when positive, k is strictly closer there for ρ large enough. Each difference of input
/// doubles has a relative rounding of one unit; the sum is trusted beyond 64 units of its terms'
/// sizes, with sin θ's error (it comes from 1 − cos²θ) weighing 1/sin θ. Near a tie: no claim.
pub fn beats_pair_at_infinity(a: &Ball, b: &Ball, k: &Ball) -> bool {
    let sub = |p: [f64; 3], q: [f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
    let dot = |p: [f64; 3], q: [f64; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
    let cross = |p: [f64; 3], q: [f64; 3]| [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
    let (axis, w) = (sub(b.center, a.center), sub(k.center, a.center));
    let length = dot(axis, axis).sqrt();
    let delta = a.radius - b.radius;
    if !(length > delta.abs()) {
        return false; // one contains the other: no sheet
    }
    let (cos, sin) = (delta / length, ((length - delta) * (length + delta)).sqrt() / length);
    let (along, across) = (dot(w, axis) / length, dot(cross(w, axis), cross(w, axis)).sqrt() / length);
    let dr = k.radius - a.radius;
    let lead = cos * along + sin * across + dr;
    let size = dot(w, w).sqrt() * (1.0 + 1.0 / sin) + dr.abs();
    lead > 64.0 * f64::EPSILON * size
}

/// Whether three balls' trisector has a vertex-less edge's worth of points, and whether it is
/// closed, decided exactly on the input doubles (`exact_trisector.rs`): `Some((exists,
/// closed))` where the centres span a plane, which every branch of a trisector crosses. It
/// exists when a point of it there is valid (t + r_i >= 0 for the three balls), and it is
/// closed when it is an ellipse (an ellipse lies on one nappe, so those points decide it
/// whole). Collinear centres have a circle about their axis or nothing, closed either way, and
/// whether it exists is decided exactly too (`exact_axis_circle.rs`). `None` where neither
/// decides (concentric balls, non-finite input).
pub fn vertexless_trisector(balls: [&Ball; 3]) -> Option<(bool, bool)> {
    match crate::exact_trisector::plane_crossing(balls) {
        Some(crossing) => Some((crossing.crosses, crossing.form == Ordering::Greater)),
        None => crate::exact_axis_circle::axis_circle_exists(balls).map(|exists| (exists, true)),
    }
}

/// Whether a near duplicate reaches into a sphere tangent to its twin, from `gap`, how much
/// farther it is from the sphere's centre than the twin (additively weighted), computed from
/// their exact offset (`near_duplicates.rs`), and `offset`, the length of that offset (centre
/// and radius). The rounding of `gap` is a few units in the last place of `offset`; within
/// 1e-12 of it the two tie (five balls on one sphere), which is no intrusion. The sphere's
/// centre, a floating-point root, moves `gap` by up to `centre_rounding`; where that is the
/// larger and `gap` is within it, the answer is open (`None`) and left to the exact test.
#[inline]
pub fn twin_reaches_in(gap: f64, offset: f64, centre_rounding: f64) -> Option<bool> {
    let tie = TWIN_TIE * offset;
    if centre_rounding > tie && gap.abs() <= centre_rounding {
        return None;
    }
    Some(gap < -tie.max(centre_rounding))
}

/// [`twin_reaches_in`] as if the sphere's centre were exact: what a test that has no exact
/// fallback takes where the rounding of the centre leaves it open.
#[inline]
pub fn twin_leans_in(gap: f64, offset: f64) -> bool {
    gap < -TWIN_TIE * offset
}

/// The side of a sphere tangent to a near duplicate's twin that the near duplicate is on, from
/// `gap` and `offset` as in [`twin_reaches_in`] (`Greater`: it reaches in, `Less`: it stays
/// out); `None` within the rounding of `gap`, where the two tie.
#[inline]
pub fn twin_side(gap: f64, offset: f64) -> Option<Ordering> {
    side_beyond(gap, TWIN_TIE * offset)
}

/// Within this fraction of their offset, two twins tie at a sphere (see [`twin_reaches_in`]).
const TWIN_TIE: f64 = 1e-12;

/// [`twin_side`] for a sphere whose centre is a floating-point root, when it is clear: the
/// filter before the exact predicate. The gap depends on the sphere's centre through the
/// difference of the directions to the twins, about `offset` / distance, so an error of the
/// centre of a relative 10⁻⁹ (10⁶ times the solver's rounding on a well-posed quadruple) moves
/// it by less than `TWIN_FILTER · offset`; the rounding of the centre's coordinates themselves
/// by up to `centre_rounding` more.
#[inline]
pub fn twin_side_filter(gap: f64, offset: f64, centre_rounding: f64) -> Option<Ordering> {
    side_beyond(gap, TWIN_FILTER * offset + centre_rounding)
}

const TWIN_FILTER: f64 = 1e-9;

/// `Greater` below `-margin`, `Less` above `margin`, `None` between.
#[inline]
fn side_beyond(gap: f64, margin: f64) -> Option<Ordering> {
    if gap < -margin {
        Some(Ordering::Greater)
    } else if gap > margin {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// Whether a touch of the start ball's near duplicate at `distance` (centre and radius) from
/// the start vertex, whose offset from the start ball has length `offset`, is the shadow of
/// the start vertex: the root of the twin's quadratic next to the start ball's own root there,
/// about the offset away (behind the start when the start vertex is empty), which a frame
/// without digits puts anywhere within rounding of the start. A thousand offsets, plus 10⁻⁹ of
/// `scale` (the size of the start vertex's coordinates and radius, of which the rounding of a
/// point far out is a part: 2·10⁻⁸ Å at a vertex 4·10⁴ Å out, 10⁴ offsets), is far above that
/// and far below the distance to the start ball's other tangent sphere, unless the two nearly
/// coincide (a tie, which the tie handling decides).
#[inline]
pub fn is_twin_shadow_of_start(distance: f64, offset: f64, scale: f64) -> bool {
    distance <= 1e3 * offset + 1e-9 * scale
}

/// Which of the two tangent spheres of four balls a point is, from its parameter `s` along the
/// solver's null direction and the midpoint of the two roots: 0 below the midpoint, 1 above.
#[inline]
pub fn sphere_label(s: f64, midpoint: f64) -> u32 {
    u32::from(s > midpoint)
}

/// Order of two hits along a ray from a ball's centre: the smaller distance first, ties by index.
#[inline]
pub fn first_along_ray(s_a: f64, ball_a: u32, s_b: f64, ball_b: u32) -> Ordering {
    match s_a.partial_cmp(&s_b).unwrap_or(Ordering::Equal) {
        Ordering::Equal => ball_a.cmp(&ball_b),
        o => o,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn next_up_is_the_least_double_above() {
        assert_eq!(next_up(1.0), 1.0 + f64::EPSILON);
        assert_eq!(next_up(-1.0), -(1.0 - f64::EPSILON / 2.0));
        assert_eq!(next_up(0.0), f64::from_bits(1));
        assert_eq!(next_up(-0.0), f64::from_bits(1));
        assert_eq!(next_up(-f64::from_bits(1)).to_bits(), (-0.0f64).to_bits());
        assert_eq!(next_up(f64::MAX), f64::INFINITY);
        assert_eq!(next_up(f64::NEG_INFINITY), -f64::MAX);
        assert_eq!(next_up(f64::INFINITY), f64::INFINITY);
        assert!(next_up(f64::NAN).is_nan());
    }

    /// The largest h_k − h_a over many directions of the sheet's asymptotic circle: an
    /// independent evaluation by sampling.
    fn sampled_support_gap(a: &Ball, b: &Ball, k: &Ball) -> f64 {
        let c = |x: &Ball| glam::DVec3::from_array(x.center);
        let axis = (c(b) - c(a)).normalize();
        let cos = (a.radius - b.radius) / (c(b) - c(a)).length();
        let sin = (1.0 - cos * cos).sqrt();
        let (e1, e2) = axis.any_orthonormal_pair();
        (0..20_000)
            .map(|i| {
                let phi = i as f64 * std::f64::consts::TAU / 20_000.0;
                let u = cos * axis + sin * (phi.cos() * e1 + phi.sin() * e2);
                (c(k) - c(a)).dot(u) + k.radius - a.radius
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    #[test]
    fn a_ball_beats_a_pair_at_infinity_where_it_sticks_out_past_their_sheet() {
        let (a, b) = (Ball::new([-1.0, 0.0, 0.0], 1.0), Ball::new([1.0, 0.0, 0.0], 1.0));
        // The sheet is the plane x = 0; far out on it the support values of a and b are 1.
        assert!(beats_pair_at_infinity(&a, &b, &Ball::new([0.0, 5.0, 0.0], 1.0)));
        assert!(beats_pair_at_infinity(&a, &b, &Ball::new([0.0, 0.0, 0.0], 1.001)));
        assert!(!beats_pair_at_infinity(&a, &b, &Ball::new([0.0, 0.0, 0.0], 0.5)));
        // An exact tie (the same support value in every direction of the plane) is no claim.
        assert!(!beats_pair_at_infinity(&a, &b, &Ball::new([0.0, 0.0, 0.0], 1.0)));
        // Off the plane but larger: in the plane's directions its support value is its radius.
        assert!(beats_pair_at_infinity(&a, &b, &Ball::new([-3.0, 0.0, 0.0], 1.5)));
        assert!(!beats_pair_at_infinity(&a, &b, &Ball::new([-3.0, 0.0, 0.0], 0.8)));
    }

    #[test]
    fn beating_a_pair_at_infinity_agrees_with_sampled_directions() {
        let mut rng = crate::splitmix::SplitMix(11);
        let ball = |rng: &mut crate::splitmix::SplitMix, r: f64| {
            Ball::new([rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)], rng.range(0.0, r))
        };
        let (mut claimed, mut refused) = (0, 0);
        for _ in 0..2_000 {
            // A third ball smaller than the pair often loses to them everywhere at infinity.
            let (a, b, k) = (ball(&mut rng, 3.0), ball(&mut rng, 3.0), ball(&mut rng, 1.0));
            let dd = glam::DVec3::from_array(b.center).distance(glam::DVec3::from_array(a.center));
            if !(dd > (a.radius - b.radius).abs() + 0.1) {
                continue;
            }
            let gap = sampled_support_gap(&a, &b, &k);
            // Sampling misses the maximum by at most |w| (1 − cos(π / 20000)): keep clear cases.
            if gap.abs() < 1e-6 {
                continue;
            }
            assert_eq!(beats_pair_at_infinity(&a, &b, &k), gap > 0.0, "{a:?} {b:?} {k:?}: gap {gap}");
            if gap > 0.0 { claimed += 1 } else { refused += 1 }
        }
        assert!(claimed > 100 && refused > 100, "{claimed} {refused}");
    }

    /// Three near duplicates, 1e-12 apart (a fuzz finding): ball 0's sheet with ball 2 is a
    /// needle of half-angle 0.44° around −x, where ball 1, 2e-12 further along −x and 1e-12
    /// larger than ball 0, is closer.
    #[test]
    fn a_near_duplicate_beats_its_twins_needle_sheet_at_infinity() {
        let a = Ball::new([0.703296784452039, -2.474232301842659, -2.306926614700988], 0.29975991420937326);
        let k = Ball::new([0.7032967844500391, -2.474232301842659, -2.306926614700988], 0.29975991421037324);
        let b = Ball::new([0.7032967844530391, -2.474232301842659, -2.306926614700988], 0.29975991421037324);
        assert!(beats_pair_at_infinity(&a, &b, &k));
        // Ball 1 and ball 2 share a plane sheet (equal radii) that ball 0 never beats.
        assert!(!beats_pair_at_infinity(&k, &b, &a));
    }

    /// The exact sign of (r_o - r_i)² - |c_i - c_o|² for doubles in [1, 4), which are integer
    /// multiples of 2^-52: an independent oracle in 128-bit integers.
    fn containment_oracle(outer: &Ball, inner: &Ball) -> Ordering {
        let int = |x: f64| {
            assert!((1.0..4.0).contains(&x));
            let scaled = x * (1u64 << 52) as f64;
            assert_eq!(scaled.fract(), 0.0);
            scaled as i128
        };
        let dr = int(outer.radius) - int(inner.radius);
        let d2: i128 = (0..3).map(|k| (int(inner.center[k]) - int(outer.center[k])).pow(2)).sum();
        (dr * dr).cmp(&d2)
    }

    /// Near internal tangency the plain floating-point test answers wrongly now and then; the
    /// certified one agrees with exact integer arithmetic every time.
    #[test]
    fn containment_is_exact_near_tangency() {
        let mut rng = crate::splitmix::SplitMix(5);
        let (mut cases, mut plain_wrong, mut tangent) = (0, 0, 0);
        for _ in 0..200_000 {
            let co: [f64; 3] = std::array::from_fn(|_| 1.2 + 0.4 * rng.unit());
            let ci: [f64; 3] = std::array::from_fn(|k| co[k] + 0.4 * (rng.unit() - 0.5));
            let ri = 1.0 + rng.unit();
            let d = (0..3).map(|k| (ci[k] - co[k]).powi(2)).sum::<f64>().sqrt();
            let ulps = (rng.next() % 7) as i64 - 3;
            let ro = f64::from_bits(((ri + d).to_bits() as i64 + ulps) as u64);
            if ro >= 4.0 {
                continue;
            }
            let (outer, inner) = (Ball::new(co, ro), Ball::new(ci, ri));
            let truth = containment_oracle(&outer, &inner);
            let plain = {
                let dr = ro - ri;
                dr >= 0.0 && (0..3).map(|k| (ci[k] - co[k]) * (ci[k] - co[k])).sum::<f64>() <= dr * dr
            };
            cases += 1;
            plain_wrong += usize::from(plain != (truth != Ordering::Less));
            tangent += usize::from(truth == Ordering::Equal);
            assert_eq!(contains(&outer, &inner), truth != Ordering::Less, "{outer:?} {inner:?}");
        }
        // Exact internal tangency: offsets (3t, 4t, 0) and radius gap 5t, all exact doubles.
        let grid = |x: f64| (x * (1u64 << 52) as f64).floor() / (1u64 << 52) as f64;
        for _ in 0..20_000 {
            let t = grid(0.01 + 0.04 * rng.unit());
            let co: [f64; 3] = std::array::from_fn(|_| grid(1.2 + 0.4 * rng.unit()));
            let ci = [co[0] + 3.0 * t, co[1] + 4.0 * t, co[2]];
            let ri = grid(1.0 + 0.5 * rng.unit());
            let (outer, inner) = (Ball::new(co, ri + 5.0 * t), Ball::new(ci, ri));
            assert_eq!(containment_oracle(&outer, &inner), Ordering::Equal);
            cases += 1;
            tangent += 1;
            let dr = outer.radius - ri;
            let plain = (0..3).map(|k| (ci[k] - co[k]) * (ci[k] - co[k])).sum::<f64>() <= dr * dr;
            plain_wrong += usize::from(!plain);
            assert!(contains(&outer, &inner), "{outer:?} {inner:?}");
        }
        assert!(plain_wrong > 100, "{cases} cases, plain test wrong in {plain_wrong}");
        eprintln!("{cases} cases ({tangent} exactly tangent): plain floating point wrong in {plain_wrong}");
    }

    #[test]
    fn near_ties_are_decided_by_the_exact_side_and_clear_gaps_by_the_parameters() {
        let never = || -> Option<Ordering> { panic!("the exact predicate was asked about a clear gap") };
        assert_eq!(first_along_edge_near_ties(3.0, 7, 1.0, 2, false, never), Ordering::Less);
        assert_eq!(first_along_edge_near_ties(1.0, 7, 3.0, 2, false, never), Ordering::Greater);
        // The same ball twice (its two touches) is ordered by the parameters alone.
        assert_eq!(first_along_edge_near_ties(1.0, 7, 1.0 + 1e-15, 7, false, never), Ordering::Greater);
        // Within the band the exact answer wins over the parameters, whichever way they lean.
        let m = 2.0;
        let close = m * (1.0 + 1e-12);
        assert_eq!(first_along_edge_near_ties(m, 4, close, 9, false, || Some(Ordering::Greater)), Ordering::Less);
        assert_eq!(first_along_edge_near_ties(close, 4, m, 9, false, || Some(Ordering::Less)), Ordering::Greater);
        assert_eq!(first_along_edge_near_ties(close, 9, m, 4, false, || Some(Ordering::Equal)), Ordering::Greater);
        assert_eq!(first_along_edge_near_ties(close, 4, m, 9, false, || None), Ordering::Less);
        // Just outside the band the parameters decide.
        assert_eq!(first_along_edge_near_ties(m * (1.0 + 3e-9), 4, m, 9, false, never), Ordering::Less);
    }

    /// The largest value of q on [lo, ∞) by sampling densely around the vertex and lo: the
    /// test agrees with it wherever that largest value is clearly away from zero.
    #[test]
    fn quadratic_reach_agrees_with_the_largest_value_on_the_range() {
        let mut rng = crate::splitmix::SplitMix(17);
        let mut decided = [0usize; 2];
        for _ in 0..100_000 {
            let pick = |rng: &mut crate::splitmix::SplitMix| 10f64.powf(4.0 * rng.unit() - 2.0) * (rng.unit() - 0.5).signum();
            let (c, a, d) = (-pick(&mut rng).abs(), pick(&mut rng), pick(&mut rng));
            let lo = if rng.next() % 5 == 0 { f64::NEG_INFINITY } else { pick(&mut rng) };
            let q = |m: f64| c * m * m - 2.0 * a * m + d;
            let vertex = a / c;
            let largest = if vertex >= lo { q(vertex) } else { q(lo) };
            let size = (a * a / c).abs() + d.abs() + if lo.is_finite() { (c * lo * lo).abs() + (a * lo).abs() } else { 0.0 };
            if largest.abs() < 1e-9 * size {
                continue;
            }
            assert_eq!(quadratic_reaches_positive(c, a, d, lo), largest > 0.0, "c {c} a {a} d {d} lo {lo}");
            decided[usize::from(largest > 0.0)] += 1;
        }
        assert!(decided.iter().all(|&k| k > 10_000), "{decided:?}");
        // Rising or flat parts reach +∞ or stay at d.
        assert!(quadratic_reaches_positive(1.0, 0.0, -5.0, 3.0));
        assert!(quadratic_reaches_positive(0.0, -1.0, -5.0, 3.0));
        assert!(!quadratic_reaches_positive(0.0, 1.0, -5.0, 3.0));
        assert!(quadratic_reaches_positive(0.0, 0.0, 0.0, 3.0));
    }

    #[test]
    fn containment_includes_internal_tangency_and_duplicates() {
        let big = Ball::new([0.0, 0.0, 0.0], 2.0);
        let touching = Ball::new([1.0, 0.0, 0.0], 1.0);
        let poking = Ball::new([1.5, 0.0, 0.0], 1.0);
        assert!(contains(&big, &touching));
        assert!(!contains(&big, &poking));
        assert!(!contains(&touching, &big));
        assert!(hides(0, &big, 1, &big) && !hides(1, &big, 0, &big));
    }

    #[test]
    fn ahead_on_each_conic_type() {
        assert!(is_ahead(-5.0, 1.0));
        assert!(!is_ahead(-5.0, -1.0));
        assert!(is_ahead(2.0, -1.0));
        assert!(!is_ahead(0.5, -1.0));
        assert!(is_ahead(0.1, 0.0));
        assert_eq!(first_along_edge(3.0, 7, 1.0, 2), Ordering::Less);
        assert_eq!(first_along_edge(1.0, 7, 1.0, 2), Ordering::Greater);
    }
}
