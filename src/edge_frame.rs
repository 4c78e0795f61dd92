//! The frame of one edge: the curve of spheres tangent to three gate balls, seen from a point on it.
//!
//! Points on the three gates' light cones form a 2-plane P of events cut by one cone: a conic.
//! From a point V of the conic (a start vertex, or a point found by a walk), with w_i = G_i - V,
//! the directions u of P satisfy eta(u, w_i - w_1) = 0, and V + u is on the conic exactly when
//! eta(u, u) = 2 eta(u, w_1). Choosing T tangent at V (eta(T, w_i) = 0) and N eta-orthogonal to
//! T, scaled so that u = αT + βN, the conic becomes the normal form
//!
//! ```text
//!     α² + κ β² = 2β          (κ > 0 ellipse, κ = 0 parabola, κ < 0 hyperbola)
//! ```
//!
//! through the origin, tangent to the α axis, with its points (but V) given rationally by
//! m = α/β:  α = 2m/(m² + κ), β = 2/(m² + κ). Walking from V in the +α direction, m decreases
//! from +∞; the larger m, the earlier the point. A candidate ball b with event E_b meets the
//! conic where a *linear* function of u vanishes, eta(u, G_1 - E_b) = -eta(w_b, w_b)/2, so its
//! touching points are the roots of one quadratic in m. This is the paper's END-VERTEX search
//! ("the tangent sphere that comes first along the edge") with the angular distance replaced by
//! the rational parameter m.

use crate::arc_hull::ArcHull;
use crate::height_order::{FarWalk, HeightOrder};
use crate::minkowski::{cross4, eta, lower, near_duplicates, NEAR_DUPLICATE};
use crate::predicates;
use glam::{DVec3, DVec4};

#[derive(Clone)]
pub(crate) struct EdgeFrame {
    origin: DVec4,
    tangent: DVec4,
    normal: DVec4,
    gates: [DVec4; 3],
    kappa: f64,
    /// Set for a far origin (see [`EdgeFrame::order_by_height_if_far`]).
    far: Option<HeightOrder>,
    /// False for a frame of twin gates whose normal form has no digits
    /// ([`EdgeFrame::height_only`]): it has only the height order.
    normal_form: bool,
}

/// An origin sphere larger than this many scene extents is far: seen from it, every point near
/// the balls crowds into a tiny interval of m next to an asymptote, and the frame's vectors
/// and κ keep too few digits to tell those points apart or even to say which side of the
/// asymptote they are on.
const FAR_ORIGIN_EXTENTS: f64 = 4.0;

/// How much [`EdgeFrame::support_box`] grows its bounds, relative to the size of their terms: far
/// above the rounding of their evaluation (about 1e-15), far below the size of a grid cell.
const SUPPORT_MARGIN: f64 = 1e-9;

/// How many units of rounding (2⁻⁵³) a coefficient of the touch quadratic can be off, relative
/// to the sizes of its terms ([`EdgeFrame::root_slack`]): each is an η product of four-vectors
/// or a sum of a few, each step rounding once.
const ROOT_ROUNDING: f64 = 16.0 * f64::EPSILON / 2.0;

/// How far below zero, relative to its terms, the discriminant of a ball's touch quadratic may
/// be for its double root to count as a grazing touch ([`EdgeFrame::grazing_root`]): the
/// solver's own allowance for a touching root (`tangent::quadratic_roots`).
const GRAZE: f64 = 1e-9;

/// Rates of a ball's cone along the frame smaller than this, relative to their terms, may be
/// those of an event dependent with the gates' ([`EdgeFrame::rates_vanish`]).
const DEPENDENT_RATES: f64 = 1e-9;

/// Where a ball touches the traced part of an edge: its parameter m (for a far frame, its height
/// key; either way the larger comes first) and the touching event.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Touch {
    pub m: f64,
    pub point: DVec4,
}

impl EdgeFrame {
    /// The frame of the edge of three gate events at `origin`, a point on their cones, facing
    /// the +T direction (call [`EdgeFrame::face_away_from`] or [`EdgeFrame::reverse`] to choose).
    /// `None` when the conic degenerates at `origin` (dependent events, a null tangent).
    pub fn new(gates: [DVec4; 3], origin: DVec4) -> Option<EdgeFrame> {
        let w = gates.map(|g| g - origin);
        let (g10, g20) = gate_span(gates);
        let tangent = cross4(lower(w[0]), lower(g10), lower(g20));
        // Only exact (or non-finite) degeneracy is refused here. Far vertices of nearly flat
        // hull quadruples make these quantities small relative to their inputs without being
        // degenerate; the decisions made from them are signs, and the tracer checks the graph.
        if !(tangent.length() > 0.0) || !tangent.is_finite() {
            return None;
        }
        let a = eta(tangent, tangent);
        if a == 0.0 || !a.is_finite() {
            return EdgeFrame::height_only(gates, origin, tangent);
        }
        let n0 = cross4(lower(g10), lower(g20), tangent);
        let n1 = n0 - (eta(tangent, n0) / a) * tangent;
        let ell = eta(n1, w[0]);
        if ell == 0.0 || !ell.is_finite() {
            return EdgeFrame::height_only(gates, origin, tangent);
        }
        let s = a.signum();
        let tangent = tangent / a.abs().sqrt();
        let normal = n1 * (s / ell);
        let kappa = s * eta(normal, normal);
        let kappa = predicates::certified_conic_form(kappa, || crate::exact_trisector::form_of_events(gates));
        kappa.is_finite().then_some(EdgeFrame { origin, tangent, normal, gates, kappa, far: None, normal_form: true })
    }

    /// The frame of gates two or three of which are near duplicates, seen from a sphere where
    /// the normal form degenerates: on the trisector of three copies, a hyperbola whose apex is
    /// as narrow as their spread (1e-12), the tangent is null to within 1e-24 a few apex widths
    /// out, and η(T, T) rounds to 0. Its unbounded branch is ordered by height over the gates'
    /// plane instead, as a far origin's (`height_order.rs`; the branch's type is decided
    /// exactly). `None` for other gates, and for a closed conic, which height does not order.
    fn height_only(gates: [DVec4; 3], origin: DVec4, tangent: DVec4) -> Option<EdgeFrame> {
        let normal = DVec4::ZERO;
        let frame = EdgeFrame { origin, tangent, normal, gates, kappa: -1.0, far: None, normal_form: false };
        if !frame.has_twin_gates() || crate::exact_trisector::form_of_events(gates)? == std::cmp::Ordering::Greater {
            return None;
        }
        let far = HeightOrder::new(gates, origin, tangent)?;
        Some(EdgeFrame { far: Some(far), ..frame })
    }

    /// Turns the frame so that walking forward leaves the cone of `start`, the fourth ball of the
    /// start vertex: ahead, the gates are closer than it. `None` when the start ball's cone is
    /// tangent to the edge here (its two tangent spheres coincide: undecidable direction).
    /// `exact` gives the exact sign of the rate where rounding may have flipped it
    /// ([`predicates::certified_leaves_start`], [`predicates::start_rate_sign`]): a start ball
    /// nearly dependent with the gates, whose cone nearly holds the edge.
    pub fn face_away_from(&mut self, start: DVec4, exact: impl FnOnce() -> Option<std::cmp::Ordering>) -> Option<()> {
        let d = self.gates[0] - start;
        let rate = eta(self.tangent, d);
        let leaves = if predicates::rate_is_clear(rate, self.tangent.length_squared() * d.length_squared()) {
            predicates::tangent_leaves_start(rate)
        } else {
            self.leaves_start_certified(d, exact)?
        };
        if !leaves {
            self.reverse();
        }
        Some(())
    }

    /// [`predicates::certified_leaves_start`] for the start ball's difference `d` from gate 0,
    /// from the tangent before normalising (a positive factor), whose terms bound the rounding:
    /// for a rate that is not clear on its own (no edge of 20,000 random balls or of the
    /// proteins 4hhb and 1aon; 57 of 12,510 edges of a 10³ lattice block jittered at 0.001 Å).
    #[cold]
    #[inline(never)]
    fn leaves_start_certified(&self, d: DVec4, exact: impl FnOnce() -> Option<std::cmp::Ordering>) -> Option<bool> {
        let (w0, (g10, g20)) = (self.gates[0] - self.origin, gate_span(self.gates));
        let tangent = cross4(lower(w0), lower(g10), lower(g20));
        let size_squared = w0.length_squared() * g10.length_squared() * g20.length_squared() * d.length_squared();
        predicates::certified_leaves_start(eta(tangent, d), size_squared, exact)
    }

    /// Turns the frame so that walking forward moves along `direction` (an event-space vector
    /// along the edge's tangent at the origin); `None` when the two are not clearly parallel.
    pub fn face_along(&mut self, direction: DVec4) -> Option<()> {
        let cos = self.tangent.dot(direction) / (self.tangent.length() * direction.length());
        if cos.is_nan() || cos.abs() <= 0.5 {
            return None;
        }
        if cos < 0.0 {
            self.reverse();
        }
        Some(())
    }

    /// The direction the edge moves in, forward, at parameter m (up to a positive factor): m
    /// falls as the edge goes on, and the point's derivative in m is
    /// (2 (κ − m²) T − 4 m N) / (m² + κ)². Not for a far frame, whose m is a height.
    pub fn motion_at(&self, m: f64) -> DVec4 {
        (m * m - self.kappa) * self.tangent + 2.0 * m * self.normal
    }

    /// Faces the other way along the edge.
    pub fn reverse(&mut self) {
        self.tangent = -self.tangent;
        if let Some(order) = &mut self.far {
            order.reverse();
        }
    }

    /// On an unbounded edge whose origin sphere is far compared with `extent` (the size of the
    /// scene), finds touches with the four-ball solver, which works in the balls' coordinates,
    /// and orders them by height over the gates' plane (`height_order.rs`) instead of by m.
    /// The direction is decided again from `walk` near the balls, where it is well conditioned;
    /// when that fails, the frame's own direction is kept. Such frames bound no arc themselves
    /// ([`EdgeFrame::support_box`] and [`EdgeFrame::may_reach`] give up): the search bounds it by the
    /// arc's affine hull (`arc_hull.rs`).
    ///
    /// Gates that are near duplicates make the origin far in the same sense wherever it is:
    /// seen from a sphere much larger than their spread, three copies' conic turns at its apex
    /// within that spread (a line of three equal twins, 1e-12 apart, is a hyperbola of that
    /// width in the frame's plane), and the parameter m of every point beyond the apex keeps no
    /// digit (touches there were lost, and rays ran through the balls that end them). With two
    /// copies among the gates, touch points were seen 1e-2 off; the height order takes them
    /// from the four-ball solver, which keeps their digits.
    pub fn order_by_height_if_far(&mut self, extent: f64, walk: FarWalk) {
        let origin_far = self.origin.w.abs() > FAR_ORIGIN_EXTENTS * extent;
        self.order_by_height(origin_far || self.has_twin_gates(), walk);
    }

    /// [`EdgeFrame::order_by_height_if_far`] as if the origin were far, for gates that are copies
    /// of one ball ([`EdgeFrame::gates_are_one_cluster`]) seen from within their cluster: at the
    /// copies' own vertex, 1e-11 from them, the frame's parameters carry the rounding of that
    /// vertex's centre, about 1e-5 of its distance to them, and the conic they give can miss a
    /// ball tens of Å out that the trisector meets. The four-ball solver keeps those touches.
    pub fn order_by_height_as_cluster(&mut self, walk: FarWalk) {
        self.order_by_height(true, walk);
    }

    /// A copy of this frame ordered by height as for copies of one ball seen from within their
    /// cluster ([`EdgeFrame::order_by_height_as_cluster`]), when its gates are such copies
    /// ([`EdgeFrame::gates_are_one_cluster`]) and it is not ordered by height already.
    pub fn seen_as_cluster(&self, extent: f64, walk: FarWalk) -> Option<EdgeFrame> {
        if self.is_far() || !self.gates_are_one_cluster(extent) {
            return None;
        }
        let mut seen_far = self.clone();
        seen_far.order_by_height_as_cluster(walk);
        seen_far.is_far().then_some(seen_far)
    }

    /// Whether the three gates lie within a millionth of the scene's size `extent` of each
    /// other: copies of one ball.
    pub fn gates_are_one_cluster(&self, extent: f64) -> bool {
        let g = self.gates;
        [(1, 0), (2, 0), (2, 1)].iter().all(|&(i, j)| (g[i] - g[j]).length() < NEAR_DUPLICATE * extent)
    }

    fn order_by_height(&mut self, seen_far: bool, walk: FarWalk) {
        // Seen from far, κ keeps no digit, not even its sign: whether the edge closes is asked
        // of the gates exactly.
        if seen_far {
            self.kappa = predicates::conic_form_with_exact_sign(self.kappa, || crate::exact_trisector::form_of_events(self.gates));
        }
        let far = seen_far && !self.is_closed();
        let order = if far {
            HeightOrder::walking(self.gates, self.origin, walk)
                .or_else(|| HeightOrder::new(self.gates, self.origin, self.tangent))
        } else {
            None
        };
        // A frame without its normal form keeps the order it was made with.
        self.far = order.or_else(|| self.far.take().filter(|_| !self.normal_form));
    }

    /// Whether two of the gates are near duplicates as seen from the origin's sphere: their
    /// difference is within a millionth of their distance from it.
    fn has_twin_gates(&self) -> bool {
        let (g, span) = (self.gates, self.gates[0] - self.origin);
        near_duplicates(g[1] - g[0], span) || near_duplicates(g[2] - g[0], span) || near_duplicates(g[2] - g[1], span)
    }

    /// Whether touches are ordered by height (a far origin).
    pub fn is_far(&self) -> bool {
        self.far.is_some()
    }

    /// For a far frame, the direction in which walking forward climbs over the gates' plane.
    pub fn far_climb(&self) -> Option<DVec3> {
        self.far.as_ref().map(HeightOrder::climb)
    }

    /// The gates' centres: where the end of an edge from a far origin is looked for first.
    pub fn gate_centroid(&self) -> DVec3 {
        self.gates.iter().map(|g| g.truncate()).sum::<DVec3>() / 3.0
    }

    /// The direction in which the centre of the tangent sphere moves when walking forward
    /// from the origin (not normalized).
    pub fn heading(&self) -> DVec3 {
        self.tangent.truncate()
    }

    /// The gate events.
    pub fn gates(&self) -> [DVec4; 3] {
        self.gates
    }

    /// The conic's shape parameter (see the module notes).
    #[cfg(test)]
    pub fn kappa(&self) -> f64 {
        self.kappa
    }

    pub fn is_closed(&self) -> bool {
        predicates::is_closed_conic(self.kappa)
    }

    /// How fast the tangent radius grows when walking forward from the origin (its sign).
    pub fn radius_rate(&self) -> f64 {
        self.tangent.w
    }

    /// The origin: the event the frame is seen from.
    pub fn origin(&self) -> DVec4 {
        self.origin
    }

    /// The signed radius of the sphere at the origin.
    pub fn origin_radius(&self) -> f64 {
        self.origin.w
    }

    /// Where the traced part begins in m, open conics only: a point is ahead there only if
    /// m > sqrt(-κ) (m > 0 on a parabola); -∞ on a closed conic, where every m is ahead.
    pub fn first_ahead(&self) -> f64 {
        if self.is_closed() { f64::NEG_INFINITY } else { (-self.kappa).max(0.0).sqrt() }
    }

    /// The event at parameter m.
    pub fn point(&self, m: f64) -> DVec4 {
        let d = m * m + self.kappa;
        self.origin + (2.0 * m / d) * self.tangent + (2.0 / d) * self.normal
    }

    /// The points ahead where ball event `e` touches the edge externally. Those with a parameter
    /// below `not_before` may be left out: they come after a touch the search already has, and
    /// computing their points is most of the cost of a touch. For the start ball
    /// (`is_start`), whose cone passes through the origin, only the other root is sought.
    // Inlined into the end-vertex search, which calls it for every ball it visits: most calls
    // end at the cheap test below.
    #[inline]
    pub fn touches(&self, e: DVec4, is_start: bool, not_before: f64, out: &mut Vec<Touch>) {
        if let Some(order) = &self.far {
            let passed_at = is_start.then_some(self.origin);
            return far_touches(order, self.gates, e, passed_at, out);
        }
        if is_start {
            let g = self.gates[0] - e;
            let (a, b) = (eta(self.tangent, g), eta(self.normal, g));
            if a != 0.0 {
                self.push_if_valid(-b / a, e, not_before, out);
            }
            return;
        }
        let [qa, qb, qc] = self.touch_quadratic(e);
        if predicates::roots_clearly_below(qa, qb, qc, not_before) {
            return;
        }
        self.push_roots(qa, qb, qc, e, not_before, out);
    }

    /// The coefficients of the quadratic in m whose roots are where ball event `e` meets the
    /// (not far) frame's conic: C m² - 2A m + (Cκ - 2B), with A and B the rates of the ball's
    /// cone along T and N and C minus half the squared separation from the origin.
    #[inline]
    pub fn touch_quadratic(&self, e: DVec4) -> [f64; 3] {
        let g = self.gates[0] - e;
        let a = eta(self.tangent, g);
        let b = eta(self.normal, g);
        let w = e - self.origin;
        let c = -eta(w, w) / 2.0;
        [c, -2.0 * a, c * self.kappa - 2.0 * b]
    }

    /// Whether ball event `e` may be dependent with the gates' events: then its rates along the
    /// frame's tangent and normal, η(T, g_0 − e) and η(N, g_0 − e), vanish (T and N are
    /// orthogonal to every difference of the gates), and its touches are the conic's points at
    /// infinity, where rounding puts them anywhere far out. A filter far above rounding: the
    /// exact test decides.
    pub fn rates_vanish(&self, e: DVec4) -> bool {
        let g = self.gates[0] - e;
        let size = g.length() * (self.tangent.length() + self.normal.length());
        eta(self.tangent, g).abs() <= DEPENDENT_RATES * size && eta(self.normal, g).abs() <= DEPENDENT_RATES * size
    }

    /// The touches of ball event `e` ahead and not below `not_before`, from the exact tangent
    /// spheres of the gates and e, rounded ([`crate::tangent::solve_exactly`]): for a ball whose
    /// touch quadratic rounding has lost ([`crate::search::PassOver::exact`]).
    pub fn exact_touches(&self, e: DVec4, not_before: f64, out: &mut Vec<Touch>) {
        let [g0, g1, g2] = self.gates;
        let Some(solution) = crate::tangent::solve_exactly([g0, g1, g2, e]) else { return };
        for &y in solution.roots.iter() {
            let before = out.len();
            self.touch_at(y, e, out);
            if out.len() > before && out[before].m < not_before {
                out.truncate(before);
            }
        }
    }

    /// The touches ahead of ball event `e`, a near duplicate of ball event `anchor` whose cone
    /// passes through the origin of this (not far) frame: a gate (`anchor_is_gate`), or the
    /// start ball of an edge traced from a vertex. As [`EdgeFrame::touches`] gives them, but
    /// from the quadratic of `e` relative to the anchor.
    ///
    /// With d = e − anchor, η(w, w) for w = e − o is η(d, d) + 2 η(d, anchor − o), the anchor's
    /// own term being 0: it carries the tiny d, which the close doubles subtract exactly, and
    /// keeps its relative digits. The gates' cones hold the whole edge, so the rates of a gate's
    /// twin may be measured from its gate instead of gate 0, and they are tiny too. From gate 0
    /// and the origin, the coefficients of a twin's quadratic are differences of numbers 10¹²
    /// times larger: its roots came out with no digit, and a touch right after the start went
    /// missing (a traced vertex that a third copy reaches into), or the touch of the start
    /// ball's twin where the edge leaves, behind the start, came out just ahead of it (a
    /// traced vertex that the start ball reaches into).
    pub fn touches_of_twin(&self, e: DVec4, anchor: DVec4, anchor_is_gate: bool, not_before: f64, out: &mut Vec<Touch>) {
        debug_assert!(self.far.is_none());
        let d = e - anchor;
        let c = -(eta(d, d) + 2.0 * eta(d, anchor - self.origin)) / 2.0;
        let g = if anchor_is_gate { -d } else { self.gates[0] - e };
        let (a, b) = (eta(self.tangent, g), eta(self.normal, g));
        self.push_roots(c, -2.0 * a, c * self.kappa - 2.0 * b, e, not_before, out);
    }

    /// The touches of ball event `e` from its quadratic ([`EdgeFrame::touch_quadratic`]) that
    /// are ahead and not below `not_before`, as [`EdgeFrame::touches`] gives them.
    #[inline(never)]
    pub fn push_roots(&self, qa: f64, qb: f64, qc: f64, e: DVec4, not_before: f64, out: &mut Vec<Touch>) {
        let (roots, count) = crate::tangent::quadratic_roots(qa, qb, qc, false);
        for &m in &roots[..count] {
            self.push_if_valid(m, e, not_before, out);
        }
    }

    /// Where a touch quadratic with no real root misses one only by rounding (its discriminant
    /// is negative by less than [`GRAZE`] of its terms), the parameter of its double root, if
    /// that is ahead and not below `not_before`: a ball whose gap along the edge touches zero
    /// there without crossing, at a double tangent sphere with the gates that the perturbation
    /// may part (`tracer/parting.rs`). Asked only of a ball [`EdgeFrame::push_roots`] found no
    /// touch of, and cheap until the discriminant is that small.
    #[inline]
    pub fn grazing_root(&self, qa: f64, qb: f64, qc: f64, not_before: f64) -> Option<f64> {
        let disc = qb * qb - 4.0 * qa * qc;
        if !(disc < 0.0 && disc > -GRAZE * (qb * qb + (4.0 * qa * qc).abs())) {
            return None;
        }
        let m = -qb / (2.0 * qa);
        (m >= not_before && predicates::is_ahead(m, self.kappa)).then_some(m)
    }

    /// The touch of ball event `e` at a point `y` known to be on the edge (the twin sphere of
    /// the start vertex), if it lies ahead: its parameter from the point's frame coordinates.
    pub fn touch_at(&self, y: DVec4, e: DVec4, out: &mut Vec<Touch>) {
        if let Some(order) = &self.far {
            push_by_height(order, y, e, out);
            return;
        }
        let u = y - self.origin;
        let alpha = eta(u, self.tangent) * eta(self.tangent, self.tangent);
        // u - αT = βN. The Minkowski projection η(u, N)/η(N, N) divides by about 1e-16 on a
        // near parabola (κ ≈ 0: the plane of the edge is tangent to the light cone and N nearly
        // null) and returned a point elsewhere on the conic; there a Euclidean projection takes
        // its place. Elsewhere the Minkowski one is kept, as before (on the ill-conditioned
        // frames of three near duplicates, κ ~ 1e15, neither is right, and the tracer's checks
        // are tuned to what the Minkowski one gives).
        let beta = if predicates::is_near_parabola(self.kappa) {
            (u - alpha * self.tangent).dot(self.normal) / self.normal.length_squared()
        } else {
            eta(u, self.normal) / eta(self.normal, self.normal)
        };
        let m = alpha / beta;
        if predicates::is_ahead(m, self.kappa) && predicates::is_future(y.w - e.w) {
            out.push(Touch { m, point: y });
        }
    }

    #[inline]
    fn push_if_valid(&self, m: f64, e: DVec4, not_before: f64, out: &mut Vec<Touch>) {
        if m < not_before || !predicates::is_ahead(m, self.kappa) {
            return;
        }
        let point = self.point(m);
        if point.is_finite() && predicates::is_future(point.w - e.w) {
            out.push(Touch { m, point });
        }
    }

    /// A bound on the error of the root `m` of ball event `e`'s touch quadratic
    /// ([`EdgeFrame::touch_quadratic`]) from the rounding of its coefficients, on a frame that
    /// is not far: each is a sum of products whose error is a few ulp of the sizes of its
    /// terms, and a root moves by the change of the quadratic over its slope there. Small for
    /// nearly every ball; large for a ball nearly on the origin's sphere whose rates are small
    /// too, whose three coefficients are differences of terms 10⁶ times their size: on a
    /// jittered lattice block such a ball's root was at least 8.9e-10 off (1.1e-9 relative),
    /// beyond the band of near ties, and the ball whose touch came 4e-9 Å before it was never
    /// computed.
    pub fn root_slack(&self, m: f64, e: DVec4) -> f64 {
        let (g, w) = (self.gates[0] - e, e - self.origin);
        // Σ|x_i y_i| <= max|y_i| Σ|x_i|: looser, and half the work (this runs at every new
        // best touch).
        let g_max = g.abs().max_element();
        let (size_a, size_b) = (g_max * self.tangent.abs().element_sum(), g_max * self.normal.abs().element_sum());
        let size_c = w.length_squared() / 2.0;
        let change = ROOT_ROUNDING * (size_c * (m * m + self.kappa.abs()) + 2.0 * (size_a * m.abs() + size_b));
        let slope = 2.0 * (eta(w, w) / 2.0 * m + eta(self.tangent, g)).abs();
        change / slope
    }

    /// The bounds of the union of the tangent spheres of the edge from the origin up to the point
    /// with parameter `until` (the whole traced part when `None`; `None` back for an unbounded
    /// part): a ball that reaches none of them is centred less than its radius beyond them.
    ///
    /// Along axis k, the sphere at m reaches up to p_k + t and down to p_k - t, each a linear
    /// function L of the event y(m) = V + αT + βN; so L(y(m)) - L(V) = (2m L(T) + 2 L(N))/(m² + κ),
    /// largest on [until, +∞) at an end (0 at +∞) or where its derivative vanishes:
    /// L(T) m² + 2 L(N) m - κ L(T) = 0. Exact but for rounding, which a relative margin covers.
    pub fn support_box(&self, until: Option<f64>) -> Option<(DVec3, DVec3)> {
        if self.far.is_some() {
            return None;
        }
        let lo = match until {
            Some(m) => m,
            None if self.is_closed() => f64::NEG_INFINITY,
            None => return None,
        };
        let (o, t, n) = (self.origin.to_array(), self.tangent.to_array(), self.normal.to_array());
        let mut bounds = [[0.0f64; 3]; 2];
        for k in 0..3 {
            for (side, sign) in [(0usize, -1.0f64), (1, 1.0)] {
                // L(v) = sign v_k + v_w: how far the sphere of event v reaches on this side.
                let rise = Rise {
                    a: sign * t[k] + t[3],
                    b: sign * n[k] + n[3],
                    size_a: t[k].abs() + t[3].abs(),
                    size_b: n[k].abs() + n[3].abs(),
                };
                let (value, size) = rise.largest(self.kappa, lo)?;
                let base = sign * o[k] + o[3];
                let margin = SUPPORT_MARGIN * (o[k].abs() + o[3].abs() + size) + 1e-12 * (1.0 + o[k].abs());
                bounds[side][k] = sign * (base + value + margin);
            }
        }
        Some((DVec3::from_array(bounds[0]), DVec3::from_array(bounds[1])))
    }

    /// A box holding the tangent spheres of the traced part from the origin up to the point
    /// with parameter `until`, cheaper and a little looser than [`EdgeFrame::support_box`]:
    /// `None` on a far frame, or when the arc turns by half a turn or more (`until <= 0`).
    ///
    /// In the frame's coordinates the arc is that of the convex conic α² + κβ² = 2β from the
    /// origin (m = +∞) to (α, β) at m = `until`; for m > 0 it turns by less than half a turn
    /// (m = 0 is the point opposite the origin on an ellipse; a hyperbola's branch or a
    /// parabola turns by less in all), so it lies in the triangle of its ends and the crossing
    /// of their tangents, the control polygon of a quadratic Bézier. The tangent at the origin
    /// is β = 0, the one at the end α_m α + (κβ_m - 1) β = β_m: they cross at α = 1/m, the
    /// event O + T/m. Along each axis, p_k ± t is affine in the event, so over the triangle
    /// its extremes are at the corners O, O + T/m and y(m). The corners are computed with a
    /// few roundings each, which the margin covers as in `support_box`, enlarged for y(m) by
    /// the cancellation in m² + κ near an asymptote.
    pub fn arc_triangle_box(&self, until: f64) -> Option<(DVec3, DVec3)> {
        let ([o, crossing, end], margin) = self.arc_triangle(until)?;
        let low = |y: DVec4| y.truncate() - DVec3::splat(y.w);
        let high = |y: DVec4| y.truncate() + DVec3::splat(y.w);
        let lo = low(o).min(low(crossing)).min(low(end)) - margin;
        let hi = high(o).max(high(crossing)).max(high(end)) + margin;
        (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
    }

    /// The affine hull of the traced part from the origin up to the point with parameter
    /// `until` (`arc_hull.rs`), for box tests tighter than [`EdgeFrame::may_reach`]'s bounding
    /// balls: the triangle of [`EdgeFrame::arc_triangle_box`], whose margin bounds the error of
    /// each coordinate of its corners (it bounds that of p_k ± t, whose sizes hold those of
    /// p_k and of t). `None` where that box is.
    pub fn arc_hull(&self, until: f64) -> Option<ArcHull> {
        let (corners, margin) = self.arc_triangle(until)?;
        ArcHull::of_corners(corners, self.gates[0], margin.max_element())
    }

    /// The corners of the triangle of [`EdgeFrame::arc_triangle_box`] and the margin, per axis,
    /// that covers their rounding.
    #[inline(always)]
    fn arc_triangle(&self, until: f64) -> Option<([DVec4; 3], DVec3)> {
        if self.far.is_some() || !(until > 0.0) || !predicates::is_ahead(until, self.kappa) {
            return None;
        }
        let m = until;
        let d = m * m + self.kappa;
        let cancellation = 1.0 + (m * m + self.kappa.abs()) / d.abs();
        let (o, t, n) = (self.origin, self.tangent, self.normal);
        let (crossing, end) = (o + t / m, self.point(m));
        // Per axis, the sizes of the terms of p_k ± t at each corner.
        let size = |v: DVec4| v.truncate().abs() + DVec3::splat(v.w.abs());
        let (st, sn) = (size(t), size(n));
        let terms = (st * (2.0 * m / d).abs() + sn * (2.0 / d).abs()) * cancellation + st / m;
        let margin = SUPPORT_MARGIN * (size(o) + terms) + 1e-12 * (DVec3::ONE + o.truncate().abs());
        Some(([o, crossing, end], margin))
    }

    /// Whether a ball (centre, radius) may reach into one of the tangent spheres of the traced
    /// part from the origin up to the point with parameter `until` (the whole traced part when
    /// `None`). Only a ball that does can end the edge before `until`, and a ball inside this one
    /// reaches a sphere only if this one does, so a box of grid cells whose bounding ball (grown
    /// by the largest radius) answers `false` holds no candidate. Always `true` on a far frame.
    ///
    /// The ball's event E penetrates the sphere at parameter m exactly when
    /// eta(y(m) - E, y(m) - E) = -2 q(m) / (m² + κ) is negative, q being the quadratic whose
    /// roots are the touches (see [`EdgeFrame::touches`]); m² + κ > 0 on the traced part, so the
    /// question is whether q is positive somewhere on [until, +∞).
    #[inline]
    pub fn may_reach(&self, center: DVec3, radius: f64, until: Option<f64>) -> bool {
        if self.far.is_some() {
            return true;
        }

        let e = DVec4::new(center.x, center.y, center.z, -radius);
        let g = self.gates[0] - e;
        let (a, b) = (eta(self.tangent, g), eta(self.normal, g));
        let w = e - self.origin;
        let c = -eta(w, w) / 2.0;
        let lo = match until {
            Some(m) => m,
            None if self.is_closed() => f64::NEG_INFINITY,
            None => self.first_ahead(),
        };
        predicates::quadratic_reaches_positive(c, a, c * self.kappa - 2.0 * b, lo)
    }
}

/// Two differences of the gates whose wedge with w_0 = G_0 − V is the tangent at V: G_1 − G_0,
/// and G_2 − G_0 or G_2 − G_1. They are taken from the gates themselves: near-duplicate balls
/// subtract exactly, while w_1 − w_0 would keep only the digits the two long vectors share
/// (the cross product is multilinear, so this is the same tangent). When the second and third
/// gates are near duplicates and the first is not, the second difference is theirs
/// (g10 ∧ g20 = g10 ∧ g21): G_2 − G_0 and G_1 − G_0 are then long and nearly equal, and their
/// plane would keep only the digits they share.
#[inline]
pub(crate) fn gate_span(gates: [DVec4; 3]) -> (DVec4, DVec4) {
    let (g10, g20, g21) = (gates[1] - gates[0], gates[2] - gates[0], gates[2] - gates[1]);
    (g10, if near_duplicates(g21, g10) { g21 } else { g20 })
}

/// f(m) = (2am + 2b)/(m² + κ): how far the spheres of an edge reach beyond the origin's along
/// one axis ([`EdgeFrame::support_box`]); `size_a` and `size_b` bound the terms a and b were
/// computed from, for the rounding margin.
struct Rise {
    a: f64,
    b: f64,
    size_a: f64,
    size_b: f64,
}

impl Rise {
    /// The largest value of f on [lo, +∞) (0 at +∞), and a bound on the rounding of f there in
    /// units of the relative precision: that of the numerator, enlarged by the cancellation in
    /// m² + κ near an asymptote. `None` if not finite.
    fn largest(&self, kappa: f64, lo: f64) -> Option<(f64, f64)> {
        let at = |m: f64| {
            let d = m * m + kappa;
            let cancellation = 1.0 + (m * m + kappa.abs()) / d.abs();
            let size = (2.0 * self.size_a * m.abs() + 2.0 * self.size_b) / d.abs() * cancellation;
            ((2.0 * self.a * m + 2.0 * self.b) / d, size)
        };
        let (mut value, mut size) = (0.0f64, 0.0f64);
        let mut consider = |(v, s): (f64, f64)| {
            value = value.max(v);
            size = size.max(s);
        };
        if lo.is_finite() {
            consider(at(lo));
        }
        let (roots, count) = crate::tangent::quadratic_roots(self.a, 2.0 * self.b, -kappa * self.a, false);
        for &m in &roots[..count] {
            if m >= lo && m * m + kappa > 0.0 {
                consider(at(m));
            }
        }
        (value.is_finite() && size.is_finite()).then_some((value, size))
    }
}

/// The touches of ball event `e` on a far frame's edge, from the four-ball solver. For a ball
/// whose cone passes through the frame's origin (`passed_at`: a tied ball passed there), the
/// root there is left out, as on other frames: by height it lies within rounding of the start,
/// just ahead as often as not, and the edge ended at once at a vertex the ball it left reached
/// into under the perturbation (five equal balls of a jittered grid at 0.001 Å precision, on
/// one sphere 8,994 Å out: `far_tie_passed_ball_ends_no_edge`).
#[inline(never)]
fn far_touches(order: &HeightOrder, [g0, g1, g2]: [DVec4; 3], e: DVec4, passed_at: Option<DVec4>, out: &mut Vec<Touch>) {
    let Some(solution) = crate::tangent::solve_or_exactly([g0, g1, g2, e], false) else { return };
    let roots: &[DVec4] = &solution.roots;
    let gap = |k: usize, origin: DVec4| (roots[k] - origin).length();
    let at_origin = passed_at.and_then(|o| (0..roots.len()).min_by(|&i, &j| gap(i, o).total_cmp(&gap(j, o))));
    for (k, &y) in roots.iter().enumerate() {
        if Some(k) != at_origin {
            push_by_height(order, y, e, out);
        }
    }
}

/// A touch at `y`, with its height key in place of m, if it lies ahead and is external.
fn push_by_height(order: &HeightOrder, y: DVec4, e: DVec4, out: &mut Vec<Touch>) {
    if let Some(key) = order.key(y) {
        if y.is_finite() && predicates::is_future(y.w - e.w) {
            out.push(Touch { m: key, point: y });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::minkowski::event;
    use crate::Ball;

    fn on_cones(y: DVec4, gates: &[DVec4]) -> f64 {
        gates.iter().map(|g| {
            let d = y - *g;
            (d.truncate().length() - d.w).abs()
        }).fold(0.0, f64::max)
    }

    /// The exact sign that decides a start ball's rate within rounding of zero
    /// ([`predicates::start_rate_sign`], a determinant over the vertex's balls) is the sign of
    /// the rate itself, η(T', G_0 − S), wherever that is clear: on random balls, every slot of
    /// every tangent sphere.
    #[test]
    fn exact_start_rate_has_the_sign_of_the_rate() {
        let mut rng = crate::splitmix::SplitMix(17);
        let mut compared = 0;
        for _ in 0..300 {
            let balls: [Ball; 4] = std::array::from_fn(|_| {
                let mut c = || (rng.unit() - 0.5) * 8.0;
                Ball::new([c(), c(), c()], 0.5 + rng.unit())
            });
            let events = balls.each_ref().map(event);
            let Some(solution) = crate::tangent::solve(events, false) else { continue };
            for (label, &y) in solution.roots.iter().enumerate() {
                for slot in 0..4 {
                    let order: Vec<usize> = (0..4).filter(|&k| k != slot).chain([slot]).collect();
                    let [g0, g1, g2, s] = [0, 1, 2, 3].map(|i| events[order[i]]);
                    let tangent = cross4(lower(g0 - y), lower(g1 - g0), lower(g2 - g0));
                    let rate = eta(tangent, g0 - s);
                    let size = (g0 - y).length() * (g1 - g0).length() * (g2 - g0).length() * (g0 - s).length();
                    if rate.abs() < 1e-6 * size {
                        continue;
                    }
                    let own = [&balls[0], &balls[1], &balls[2], &balls[3]];
                    let ordered = [0, 1, 2, 3].map(|i| &balls[order[i]]);
                    let exact = predicates::start_rate_sign(own, label as u32, ordered);
                    assert_eq!(exact, Some(rate.partial_cmp(&0.0).unwrap()), "{balls:?} sphere {label} slot {slot}");
                    compared += 1;
                }
            }
        }
        assert!(compared > 500, "{compared}");
    }

    #[test]
    fn frame_points_stay_on_the_gate_cones() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([3.0, 0.0, 0.0], 1.4),
            Ball::new([0.5, 2.5, 0.0], 0.7),
        ];
        let gates = balls.map(|b| event(&b));
        // A point on the edge: the tangent sphere through the mirror plane, found by the solver
        // with a fourth ball below the plane.
        let fourth = Ball::new([1.0, 1.0, -3.0], 1.0);
        let sol = crate::tangent::solve([gates[0], gates[1], gates[2], event(&fourth)], false).unwrap();
        let v = sol.roots[0];
        let frame = EdgeFrame::new(gates, v).unwrap();
        for m in [-7.0, -1.0, -0.2, 0.3, 1.0, 2.5, 40.0] {
            let y = frame.point(m);
            if y.is_finite() && predicates::is_ahead(m, frame.kappa) {
                assert!(on_cones(y, &gates) < 1e-9, "m = {m}: {}", on_cones(y, &gates));
            }
        }
        let mut out = Vec::new();
        frame.touches(event(&fourth), true, f64::NEG_INFINITY, &mut out);
        for t in out {
            assert!(on_cones(t.point, &[gates[0], gates[1], gates[2], event(&fourth)]) < 1e-9);
        }
    }
}
