//! Starting points at infinity. Far along an unbounded edge of gates (a, b, c), the empty
//! tangent spheres tend to the half-space beyond a plane tangent to the three balls with every
//! other ball behind it: a hull triangle (`infinity/`). A large empty sphere on that side,
//! tangent to the three, is a point of the edge from which it can be traced inward — the way to
//! reach unbounded edges with no vertex and components that no walk from a ball found.

use crate::grid::Visitor;
use crate::predicates;
use crate::minkowski::near_duplicates;
use crate::search::Scene;
use glam::{DVec3, DVec4};

/// How many times the far sphere's radius may double while some ball still reaches into it.
const MAX_DOUBLINGS: u32 = 40;

/// How far inside the grid search's limit, relative to the sizes in play, a hint must lie to be
/// trusted as one the search would visit: far above the rounding of cell bounds, far below the
/// distances that separate balls.
const HINT_MARGIN: f64 = 1e-9;

/// The event of an empty sphere tangent to the three gates on the side of `normal`, of radius
/// `4 extent + 1` or a power of two times that (the least that is empty), or `None` when the
/// gates' centres are collinear (no such sphere family) or no empty one is found.
pub(crate) fn far_point(scene: &Scene, gates: [u32; 3], normal: DVec3, extent: f64) -> Option<DVec4> {
    far_point_from(scene, gates, normal, 4.0 * extent + 1.0)
}

/// [`far_point`], trying radii from `radius` on.
pub(crate) fn far_point_from(scene: &Scene, gates: [u32; 3], normal: DVec3, radius: f64) -> Option<DVec4> {
    let mut ev = gates.map(|g| scene.events[g as usize]);
    // Two copies among the gates make a sliver triangle, whose angle at the third ball is as
    // small as their offset: measured from there the plane of centres has no digit left (no
    // sphere came out at any radius). From a copy, the sides are the tiny exact offset and a
    // long one, at an angle of about a right one.
    if scene.near.are_twins(gates[1], gates[2]) {
        ev.swap(0, 1);
    }
    let mut radius = radius;
    for _ in 0..MAX_DOUBLINGS {
        // Too small a radius has no tangent sphere at all (the gates' circumcircle is wider).
        if let Some(y) = tangent_sphere_of_radius(ev, radius, normal) {
            if is_empty(scene, &gates, y) {
                return Some(y);
            }
        }
        radius *= 2.0;
    }
    None
}

/// Below this squared sine of the angle at the first of three centres, the far sphere is
/// placed from exact arithmetic ([`crate::far_exact`]).
const NEARLY_COLLINEAR: f64 = 1e-4;

/// The sphere of radius `t` tangent to three balls whose centre lies farthest along `normal`:
/// |p - c_i| = t + r_i is, after subtracting the first equation, a line of centres meeting a
/// sphere.
fn tangent_sphere_of_radius(ev: [DVec4; 3], t: f64, normal: DVec3) -> Option<DVec4> {
    let (c0, r0) = (ev[0].truncate(), -ev[0].w);
    let d = [ev[1].truncate() - c0, ev[2].truncate() - c0];
    let r = [-ev[1].w, -ev[2].w];
    // x·d_i = (|d_i|² - (r_i - r_0)(2t + r_i + r_0)) / 2 for x = p - c0.
    let h = [0, 1].map(|i| (d[i].length_squared() - (r[i] - r0) * (2.0 * t + r[i] + r0)) / 2.0);
    let w = d[0].cross(d[1]);
    let (g00, g01, g11) = (d[0].dot(d[0]), d[0].dot(d[1]), d[1].dot(d[1]));
    let det = g00 * g11 - g01 * g01;
    // Nearly collinear centres: the determinant's relative rounding, 1e-16 / (det / g00 g11),
    // would misplace the sphere by more than the emptiness check's tolerance (1e-12).
    if !(det > NEARLY_COLLINEAR * g00 * g11) {
        return crate::far_exact::tangent_sphere_of_radius_exactly(ev, t, normal);
    }
    if !(w.length_squared() > 0.0) {
        return None;
    }
    let lambda = (h[0] * g11 - h[1] * g01) / det;
    let mu = (h[1] * g00 - h[0] * g01) / det;
    let x0 = lambda * d[0] + mu * d[1];
    // |x0 + s w|² = (t + r0)², with x0 ⟂ w.
    let s2 = ((t + r0).powi(2) - x0.length_squared()) / w.length_squared();
    if !(s2 >= 0.0) {
        return None;
    }
    let s = s2.sqrt() * if w.dot(normal) >= 0.0 { 1.0 } else { -1.0 };
    let p = c0 + x0 + s * w;
    p.is_finite().then(|| DVec4::new(p.x, p.y, p.z, t))
}

/// The spheres tangent to three balls with centres in the plane of the three centres (the
/// planar Apollonius problem): every branch of their trisector crosses that plane, by mirror
/// symmetry, so these are probe points for whether the trisector carries an edge.
pub(crate) fn in_plane_tangent_spheres(ev: [DVec4; 3]) -> Vec<DVec4> {
    // Near-duplicate balls 1 and 2 far from ball 0: work from ball 1 so that the short
    // difference is taken between the two directly (exactly) and the Gram determinant keeps it.
    let nearer_each_other = near_duplicates(ev[2] - ev[1], ev[1] - ev[0]) && near_duplicates(ev[2] - ev[1], ev[2] - ev[0]);
    let ev = if nearer_each_other { [ev[1], ev[0], ev[2]] } else { ev };
    let (c0, r0) = (ev[0].truncate(), -ev[0].w);
    let d = [ev[1].truncate() - c0, ev[2].truncate() - c0];
    let r = [-ev[1].w, -ev[2].w];
    let (g00, g01, g11) = (d[0].dot(d[0]), d[0].dot(d[1]), d[1].dot(d[1]));
    let det = g00 * g11 - g01 * g01;
    // Collinear centres span no plane (det is 0 but for rounding): their trisector is a circle
    // about their axis, crossed by every plane through it.
    if !(det > COLLINEAR_FILTER * g00 * g11) && centres_are_collinear(ev) {
        return crate::axis_circle::axis_tangent_sphere(ev).into_iter().collect();
    }
    if !(det > 0.0) {
        return Vec::new();
    }
    // x = λ d0 + μ d1 with x·d_i = h_i(τ), h_i affine in τ = t + r0, the distance from c0:
    // x = x_c + τ x_t. Measured from ball 0's event, the constant part is (|d_i|² − (r_i −
    // r0)²)/2, free of cancellation: from t instead, x_c − r0 x_t cancelled to 1e-12 for near
    // duplicates (three copies of a ball cross the plane at their centres) and the
    // discriminant, 1e-24 there, kept no digit.
    let solve = |h: [f64; 2]| {
        let lambda = (h[0] * g11 - h[1] * g01) / det;
        let mu = (h[1] * g00 - h[0] * g01) / det;
        lambda * d[0] + mu * d[1]
    };
    let x_c = solve([0, 1].map(|i| (d[i].length_squared() - (r[i] - r0).powi(2)) / 2.0));
    let x_t = solve([0, 1].map(|i| -(r[i] - r0)));
    // |x_c + τ x_t|² = τ²
    let a = x_t.length_squared() - 1.0;
    // An exact parabola has a = 0 and one in-plane point; rounding leaves a ~ 1e-16 and a second
    // root 1e16 out that no edge has (there the far spheres' tolerance passes anything as
    // empty). Near zero, the exact form of the trisector decides (`exact_trisector.rs`).
    let a = predicates::certified_conic_form(a, || crate::exact_trisector::form_of_events(ev));
    let b = 2.0 * x_c.dot(x_t);
    let c = x_c.length_squared();
    let (roots, count) = crate::tangent::quadratic_roots(a, b, c, false);
    roots[..count]
        .iter()
        .filter(|&&tau| ev.iter().all(|e| crate::predicates::is_future(tau - r0 - e.w)))
        .map(|&tau| {
            let p = c0 + x_c + tau * x_t;
            DVec4::new(p.x, p.y, p.z, tau - r0)
        })
        .filter(|y| y.is_finite())
        .collect()
}

/// How small the squared sine of the angle at the first of three centres must be before their
/// collinearity is decided exactly: far above the rounding of the Gram determinant (a few units
/// of 1e-16 relative), so that exactly collinear centres always get there.
const COLLINEAR_FILTER: f64 = 1e-10;

fn centres_are_collinear(ev: [DVec4; 3]) -> bool {
    let [a, b, c] = ev.map(crate::minkowski::ball_of);
    predicates::three_centres_are_collinear([&a, &b, &c])
}

/// Whether no visible ball but the gates reaches into the sphere (beyond rounding).
pub(crate) fn is_empty(scene: &Scene, gates: &[u32; 3], y: DVec4) -> bool {
    no_ball_reaches_into(scene, gates, y, 1e-12 * (y.w.abs() + 1.0))
}

/// Whether no visible ball outside `own` reaches into the sphere `y` by more than `tolerance`.
/// Only balls within t + r_max of its centre can, which bounds the grid search.
pub(crate) fn no_ball_reaches_into(scene: &Scene, own: &[u32], y: DVec4, tolerance: f64) -> bool {
    let mut probe = Intruder::<false>::new(scene, own, y, tolerance);
    scene.grid.search_rows(y.truncate(), &mut probe);
    !probe.found && !scene.near.reaches_into(&scene.events, own, y, None)
}

/// [`no_ball_reaches_into`], and the visible balls outside `own` that stay within `tolerance` of
/// the sphere either way: those that may touch it exactly, for the exact test of ties. The list
/// is complete only when the answer is true (the search stops at the first intruder).
pub(crate) fn emptiness_and_near_touches(scene: &Scene, own: &[u32], y: DVec4, tolerance: f64) -> (bool, Vec<u32>) {
    let mut probe = Intruder::<true>::new(scene, own, y, tolerance);
    scene.grid.search_rows(y.truncate(), &mut probe);
    // A twin the rounding of y's centre leaves open is near, for the exact test.
    let empty = !probe.found && !scene.near.reaches_into(&scene.events, own, y, Some(&mut probe.near_touches));
    (empty, probe.near_touches)
}

/// Whether no visible ball but the vertex's own reaches into its sphere `y` by more than
/// rounding ([`emptiness_tolerance`] in a scene of size `extent`), and the balls within that
/// tolerance of it, which may touch it exactly.
pub(crate) fn vertex_emptiness(scene: &Scene, own: &[u32], y: DVec4, extent: f64) -> (bool, Vec<u32>) {
    emptiness_and_near_touches(scene, own, y, emptiness_tolerance(y, extent))
}

/// How close to a new vertex's sphere `y` a ball counts as touching it, for the exact test of
/// ties.
pub(crate) fn emptiness_tolerance(y: DVec4, extent: f64) -> f64 {
    1e-8 * (extent + y.w.abs())
}

/// One of the visible balls `hints` that reaches into the sphere `y` as
/// [`no_ball_reaches_into`] counts, and that its grid search would surely meet (well within its
/// limit): when there is one, that answer is false; cheaper when a hint is likely to reach in.
pub(crate) fn intruder_among(
    scene: &Scene,
    own: &[u32],
    y: DVec4,
    tolerance: f64,
    hints: impl IntoIterator<Item = u32>,
) -> Option<u32> {
    let probe = Intruder::<false>::new(scene, own, y, tolerance);
    hints.into_iter().find(|&k| probe.within_limit_and_reaches_in(k))
}

/// The search for a ball that reaches into a sphere; with `NEAR`, also keeping the balls
/// within the tolerance of it.
struct Intruder<'a, const NEAR: bool> {
    scene: &'a Scene,
    own: &'a [u32],
    y: DVec4,
    tolerance: f64,
    limit: f64,
    found: bool,
    /// With `NEAR`, the balls within the tolerance of the sphere, outside it or in.
    near_touches: Vec<u32>,
}

impl<'a, const NEAR: bool> Intruder<'a, NEAR> {
    fn new(scene: &'a Scene, own: &'a [u32], y: DVec4, tolerance: f64) -> Intruder<'a, NEAR> {
        Intruder { scene, own, y, tolerance, limit: y.w + scene.max_radius, found: false, near_touches: Vec::new() }
    }

    /// The distance from the sphere's centre to ball k's, and how far outside the sphere the
    /// ball stays (negative: it reaches in).
    fn distance_and_gap(&self, k: u32) -> (f64, f64) {
        let e = self.scene.events[k as usize];
        let distance = (self.y.truncate() - e.truncate()).length();
        (distance, distance + e.w - self.y.w)
    }

    /// Whether ball k reaches in and its centre is within the limit, so that the grid search
    /// surely visits it: a cell holding a point within the limit is within it too, and the
    /// margin covers the rounding of the cells' bounds (about 1e-16 of the coordinates).
    fn within_limit_and_reaches_in(&self, k: u32) -> bool {
        let (distance, gap) = self.distance_and_gap(k);
        if !(gap < -self.tolerance) {
            return false;
        }
        let margin = HINT_MARGIN * (self.limit + self.y.truncate().abs().max_element());
        distance <= self.limit - margin && !self.own.contains(&k)
    }
}

impl<const NEAR: bool> Visitor for Intruder<'_, NEAR> {
    fn limit(&self) -> f64 {
        if self.found { -1.0 } else { self.limit }
    }
    /// A ball farther than the limit by more than the tolerance stays outside the sphere by
    /// more than it: neither an intruder nor a near touch.
    fn slack(&self) -> f64 {
        self.tolerance.abs()
    }
    #[inline]
    fn visit(&mut self, k: u32) {
        if self.found {
            return;
        }
        // The ball's own gap is looked at first: it rules out nearly every ball, its own ones
        // (which touch the sphere) included, so the list of those is seldom searched.
        let gap = self.distance_and_gap(k).1;
        if gap < -self.tolerance {
            self.found = !self.own.contains(&k);
        } else if NEAR && gap <= self.tolerance && !self.own.contains(&k) {
            self.near_touches.push(k);
        }
    }
}
