//! The end-vertex search: which ball touches an edge first, ahead of a point on it.
//!
//! This is the paper's END-VERTEX-L (one scan with a running best) over the grid instead of over
//! all balls. The stopping rule is provable: a ball can end the edge before the current best
//! point only if it reaches into one of the tangent spheres on the arc up to that point, and a
//! ball reaches one only if every ball holding it does; so a box of grid cells whose bounding
//! ball, grown by the largest radius, reaches none of them ([`EdgeFrame::may_reach`], one
//! quadratic) holds no candidate. (Reaching the best sphere alone is not enough on a curved
//! edge: a ball can enter and leave the moving tangent sphere before the best point.)
//!
//! The search runs in two phases: the cells around the start sphere, where the end usually is;
//! then, if the arc up to the best point may reach beyond them, the cells within the bounds of
//! the arc's spheres (those of the triangles of the arcs up to the best touches,
//! [`EdgeFrame::arc_triangle_box`]; [`EdgeFrame::support_box`] before any), skipping those
//! already gone over. A region a
//! few cells wide is gone over whole, every ball's own touch test being about as cheap as a box
//! test; in a larger one, boxes are opened nearest the start first, and each is judged again
//! when taken from the stack, against the arc up to the best point found so far.
//!
//! A frame from a far origin cannot bound its own arc (its parameters keep too few digits near
//! the balls), so there the arc is bounded by an affine hull (`arc_hull.rs`): the cone of the
//! whole traced part until a first touch, then the triangle of the arc up to the best one.

use crate::arc_hull::ArcHull;
use crate::edge_frame::{EdgeFrame, Touch};
use crate::grid::{BoxVisitor, Grid};
use crate::near_duplicates::NearDuplicates;
use crate::predicates;
use glam::{DVec3, DVec4};
use std::cmp::Ordering;

/// How much a box's bounding ball is grown, relative to the sizes in play, before asking whether
/// it reaches the arc: far above the rounding of that test (about 1e-16 relative), far below
/// anything that would let many more boxes through.
const REACH_MARGIN: f64 = 1e-9;

/// The balls of a build as the tracer sees them: every ball's event (hidden ones too, by input
/// index) and a grid over the visible ones.
pub(crate) struct Scene {
    pub events: Vec<DVec4>,
    pub grid: Grid,
    pub max_radius: f64,
    pub visible: Vec<u32>,
    /// An upper bound on the spread of the visible centres: the scale of tolerances, and what
    /// makes an edge frame's origin far (`EdgeFrame::order_by_height_if_far`).
    pub extent: f64,
    /// The visible balls' near duplicates, for the emptiness checks (`far.rs`).
    pub near: NearDuplicates,
}

impl Scene {
    /// The scene of `balls`, all visible, none near duplicates, for unit tests: grid cell
    /// `cell` (0: automatic) and tolerance scale `extent`.
    #[cfg(test)]
    pub(crate) fn of_balls(balls: &[crate::ball::Ball], cell: f64, extent: f64) -> Scene {
        let points: Vec<(u32, DVec3)> = (0..balls.len()).map(|i| (i as u32, DVec3::from_array(balls[i].center))).collect();
        Scene {
            events: balls.iter().map(crate::minkowski::event).collect(),
            grid: Grid::new(&points, cell),
            max_radius: balls.iter().map(|b| b.radius).fold(0.0, f64::max),
            visible: (0..balls.len() as u32).collect(),
            extent,
            near: Default::default(),
        }
    }

    /// Ball k as given (its event holds centre and minus the radius exactly), for the exact
    /// predicates, which work on balls.
    pub fn ball(&self, k: u32) -> crate::ball::Ball {
        crate::minkowski::ball_of(self.events[k as usize])
    }

    /// Whether the events of these four balls are exactly dependent
    /// ([`predicates::events_are_dependent`]): they have no tangent sphere, or infinitely many.
    pub fn events_are_dependent(&self, quad: [u32; 4]) -> bool {
        let balls = quad.map(|b| self.ball(b));
        predicates::events_are_dependent([&balls[0], &balls[1], &balls[2], &balls[3]]) == Some(true)
    }

    /// The visible balls but `b` whose centres are within r_b + r_k + 2 r_max of b's: those
    /// that can share a face with b through a small ball between them.
    pub fn balls_near(&self, b: u32) -> Vec<u32> {
        struct Near<'a> {
            scene: &'a Scene,
            b: u32,
            limit: f64,
            found: Vec<u32>,
        }
        impl crate::grid::Visitor for Near<'_> {
            fn limit(&self) -> f64 {
                self.limit
            }
            fn visit(&mut self, k: u32) {
                let (eb, ek) = (self.scene.events[self.b as usize], self.scene.events[k as usize]);
                let reach = -eb.w - ek.w + 2.0 * self.scene.max_radius;
                if k != self.b && (eb.truncate() - ek.truncate()).length() <= reach {
                    self.found.push(k);
                }
            }
        }
        let eb = self.events[b as usize];
        let mut near = Near { scene: self, b, limit: -eb.w + 3.0 * self.max_radius, found: Vec::new() };
        self.grid.search(eb.truncate(), &mut near);
        near.found
    }
}

/// Touches the search passes over besides those of excluded balls.
#[derive(Clone, Copy)]
pub(crate) struct PassOver<'a> {
    /// Balls that touch the origin's sphere exactly but were passed there (`tracer/ties.rs`):
    /// only their other touch counts. They must be excluded too.
    pub passed: &'a [u32],
    /// Balls within rounding of the origin's sphere but exactly outside it, whose touches are
    /// not at the origin, and whose rates along the edge vanish to within far more than
    /// rounding ([`EdgeFrame::rates_vanish`]; `tracer/ties.rs`). The first coefficient of such
    /// a ball's touch quadratic is its gap at the origin, within rounding of zero, and the
    /// others are its rates: for four equal balls coplanar and concyclic to within their last
    /// bits all three were rounding noise. Their touches come from their exact spheres with the
    /// gates. They must be excluded too.
    pub exact: &'a [u32],
    /// Touches the solver refuted, by ball and parameter (the same computation gives the same
    /// parameter again): a touch at a conic's asymptote, where the ball's other touch may
    /// still end the edge.
    pub touches: &'a [(u32, f64)],
    /// Balls whose events are dependent with the gates' are passed over, asked exactly: set
    /// once one was met on this edge (equal balls with coplanar centres are all dependent, and
    /// finding and excluding them one search at a time took as many searches as balls).
    pub dependent: bool,
    /// For an edge traced from a vertex, the ball it leaves there (the vertex's fourth ball,
    /// whose cone passes through the origin), else [`NO_BALL`]: its near duplicates
    /// (`near_duplicates.rs`) are visited by their quadratic relative to it.
    pub leaving: u32,
}

impl PassOver<'_> {
    /// Nothing passed over, on an edge that leaves no ball.
    pub fn none() -> PassOver<'static> {
        PassOver { passed: &[], exact: &[], touches: &[], dependent: false, leaving: NO_BALL }
    }
}

/// The ball a near duplicate visited on its own is the twin of.
#[derive(Clone, Copy)]
enum TwinOf {
    /// Gate k of the frame.
    Gate(usize),
    /// The start ball of an edge traced from a vertex, with its event.
    Start(DVec4),
}

/// No ball: what pads the excluded balls and stands for a missing start ball.
const NO_BALL: u32 = u32::MAX;

/// The first ball to touch an edge ahead of the frame's origin, and where.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hit {
    pub ball: u32,
    pub touch: Touch,
}

struct FirstTouch<'a> {
    scene: &'a Scene,
    frame: &'a EdgeFrame,
    /// Boxes nearer this point are opened first.
    near: DVec3,
    exclude: &'a [u32],
    /// The first four excluded balls, padded with repeats (or with `NO_BALL`), and the rest:
    /// four comparisons decide nearly every exclusion.
    exclude4: [u32; 4],
    exclude_rest: &'a [u32],
    start: Option<(u32, DVec4)>,
    /// Refuted touches, passed over.
    refuted: &'a [(u32, f64)],
    /// [`PassOver::dependent`].
    skip_dependent: bool,
    /// The start ball, or `NO_BALL`.
    start_ball: u32,
    /// On a far frame, the ball the edge leaves at its start vertex when it has near
    /// duplicates, else `NO_BALL`: their touches at the start are passed over as they come
    /// ([`FirstTouch::is_shadow_of_start`]).
    shadowed: u32,
    best: Option<Hit>,
    /// Touches below this come after the best one (`predicates::last_contender`).
    not_before: f64,
    /// Roots all clearly below this need not be computed: the larger of `not_before` and the
    /// first parameter ahead on an open conic ([`EdgeFrame::first_ahead`]), below which a
    /// computed root is not ahead.
    clearly_after: f64,
    /// [`EdgeFrame::first_ahead`], asked again at every new best touch.
    first_ahead: f64,
    /// For a far frame, a hull of the arc up to the best point: the cone of the whole traced
    /// part until there is one, then the triangle of the arc. `None`: every box is opened.
    far_bound: Option<ArcHull>,
    buf: Vec<Touch>,
    /// Grazing touches met ([`FirstTouch::note_graze`]), by ball.
    grazes: Vec<(u32, Touch)>,
    /// Where the centre of a ball that can still matter lies: everywhere until a first touch,
    /// then within the bounds of the arc up to the best one, narrowed as it shrinks (and by
    /// the second phase's bounds). Balls centred outside are passed over.
    centres_within: (DVec3, DVec3),
    /// On a frame that is not far, the affine hull of the arc up to `hull_until`, made when a
    /// box test first needs it after the best touch changes (most searches test no box).
    near_hull: Option<ArcHull>,
    hull_until: f64,
}

impl BoxVisitor for FirstTouch<'_> {
    /// Whether the box's bounding ball, grown by the largest radius (so that it holds every ball
    /// centred in the box) and by a margin for rounding, reaches a sphere of the arc up to the
    /// best point, and whether the box itself, with balls of up to the largest radius, reaches
    /// the affine hull of that arc ([`ArcHull::may_reach_box`]; each test holds the arc, so
    /// both must pass). The bounding ball of a cell reaches its half diagonal farther than the
    /// cell, as far as the largest radius: the hull test passes about half as many boxes.
    ///
    /// Once the hull of the arc up to the best point is made, its test alone answers: either
    /// test is safe alone, and the ball test then rules out almost nothing more (on 20,000
    /// random balls, 270 of 625,000 boxes the hull test passed). Until it is made, the ball
    /// test comes first, and spares making a hull for an arc whose boxes it rules out. A far
    /// frame always has its hull (its ball test, [`ArcHull::may_reach`], stays for the balls
    /// themselves), and the box test alone answers there too.
    fn may_hold(&mut self, lo: DVec3, hi: DVec3) -> bool {
        let center = (lo + hi) / 2.0;
        let reach = (hi - lo).length() / 2.0 + self.scene.max_radius;
        let reaches = |frame: &EdgeFrame, until: Option<f64>| {
            let gap = (center - frame.origin().truncate()).length();
            let margin = REACH_MARGIN * (reach + frame.origin_radius().abs() + gap);
            frame.may_reach(center, reach + margin, until)
        };
        let max_radius = self.scene.max_radius;
        if !self.frame.is_far() {
            let until = self.best.map(|b| b.touch.m);
            if let Some(hull) = until.and_then(|m| self.hull_made_for(m)) {
                return hull.may_reach_box(lo, hi, max_radius);
            }
            return reaches(self.frame, until) && until.map_or(true, |m| self.hull_up_to(m).map_or(true, |h| h.may_reach_box(lo, hi, max_radius)));
        }
        self.far_bound.as_ref().map_or(true, |t| t.may_reach_box(lo, hi, max_radius))
    }

    fn near(&self) -> DVec3 {
        self.near
    }

    fn heads_up_x(&self) -> bool {
        self.frame.heading().x >= 0.0
    }

    fn visit(&mut self, ball: u32) {
        if self.is_excluded(ball) {
            return;
        }
        let e = self.scene.events[ball as usize];
        // On a far frame every touch costs a four-ball solve; the ball itself, tighter than the
        // box that held it, may be shown not to reach the arc's hull.
        if self.far_bound.as_ref().is_some_and(|hull| !hull.may_reach(e.truncate(), -e.w)) {
            return;
        }
        if ball == self.start_ball {
            return self.visit_start(ball, e);
        }
        self.buf.clear();
        self.frame.touches(e, false, self.not_before, &mut self.buf);
        if !self.buf.is_empty() {
            self.consider_touches(ball);
        }
    }

    /// What `visit` does for each item, with the frame's cheap tests inlined: most balls end at
    /// the bounds, the exclusion or the touch quadratic, and the rest goes out of line.
    fn visit_all(&mut self, items: &[u32]) {
        if self.frame.is_far() {
            items.iter().for_each(|&i| self.visit(i));
        } else if self.scene.grid.rows_sorted_by_x() {
            self.visit_run::<true, false>(items.iter().copied());
        } else {
            self.visit_run::<false, false>(items.iter().copied());
        }
    }

    fn visit_all_reversed(&mut self, items: &[u32]) {
        if self.frame.is_far() {
            items.iter().rev().for_each(|&i| self.visit(i));
        } else if self.scene.grid.rows_sorted_by_x() {
            self.visit_run::<true, true>(items.iter().rev().copied());
        } else {
            self.visit_run::<false, true>(items.iter().rev().copied());
        }
    }
}

/// Bounds that hold every point (ball centres are finite).
const EVERYWHERE: (DVec3, DVec3) = (DVec3::NEG_INFINITY, DVec3::INFINITY);

impl FirstTouch<'_> {
    /// `visit_all` on a frame that is not far: balls centred outside the current bounds are
    /// passed over first (the bounds are read again after each touch, which may narrow them).
    /// With `SORTED` (a grid whose rows are sorted by x), the items come by x, descending when
    /// `DESCENDING`: once one is centred past the bounds in that direction, so are the rest,
    /// and the run ends there. (A loop for each, so that the other test is not made per item.)
    #[inline(always)]
    fn visit_run<const SORTED: bool, const DESCENDING: bool>(&mut self, items: impl Iterator<Item = u32>) {
        let (frame, events) = (self.frame, &self.scene.events[..]);
        let (mut lo, mut hi) = self.centres_within;
        for ball in items {
            // A ball centred outside the bounds cannot matter, whether excluded, the start
            // ball or any other; most balls end here.
            let e = events[ball as usize];
            let c = e.truncate();
            if !(c.cmpge(lo).all() && c.cmple(hi).all()) || self.is_excluded(ball) {
                // The bounds only shrink, so every later item is past them too.
                if SORTED && ((DESCENDING && c.x < lo.x) || (!DESCENDING && c.x > hi.x)) {
                    break;
                }
                continue;
            }
            if ball == self.start_ball {
                self.visit_start(ball, e);
                (lo, hi) = self.centres_within;
                continue;
            }
            let [qa, qb, qc] = frame.touch_quadratic(e);
            if !predicates::roots_clearly_below(qa, qb, qc, self.clearly_after) {
                self.visit_roots(ball, e, [qa, qb, qc]);
                (lo, hi) = self.centres_within;
            }
        }
    }

    /// The hull that [`FirstTouch::hull_up_to`] gives for `until`, if that is made already.
    fn hull_made_for(&self, until: f64) -> Option<&ArcHull> {
        (until == self.hull_until).then_some(self.near_hull.as_ref()).flatten()
    }

    /// The hull of the arc up to `until`, the parameter of the best touch (`None`: not known).
    /// When the frame makes none, an older one, of an arc that has only shrunk since, holds it.
    fn hull_up_to(&mut self, until: f64) -> Option<&ArcHull> {
        if until != self.hull_until {
            self.hull_until = until;
            if let Some(hull) = self.frame.arc_hull(until) {
                self.near_hull = Some(hull);
            }
        }
        self.near_hull.as_ref()
    }

    /// Narrows the bounds on the centres of balls that can still matter by `bounds` (`None`:
    /// not known), which hold them for the arc up to the best point or a later one: the arc
    /// only shrinks, so both the old bounds and the new hold them.
    fn narrow_centres(&mut self, bounds: Option<(DVec3, DVec3)>) {
        self.centres_within = narrowed(self.centres_within, bounds);
    }
    // Always inlined: it runs for nearly every ball the searches visit.
    #[inline(always)]
    fn is_excluded(&self, ball: u32) -> bool {
        let x = self.exclude4;
        let rest = self.exclude_rest;
        (ball == x[0]) | (ball == x[1]) | (ball == x[2]) | (ball == x[3]) || (!rest.is_empty() && rest.contains(&ball))
    }

    /// The start ball can end the edge only at its twin sphere.
    #[inline(never)]
    fn visit_start(&mut self, ball: u32, e: DVec4) {
        let Some((_, twin)) = self.start else { return };
        self.buf.clear();
        self.frame.touch_at(twin, e, &mut self.buf);
        if !self.buf.is_empty() {
            self.consider_touches(ball);
        }
    }

    /// A ball that touches the origin's sphere exactly and was passed there: its cone goes
    /// through the origin, as the start ball's does, so only its other touch is sought.
    fn visit_passed(&mut self, ball: u32) {
        self.buf.clear();
        self.frame.touches(self.scene.events[ball as usize], true, self.not_before, &mut self.buf);
        if !self.buf.is_empty() {
            self.consider_touches(ball);
        }
    }

    /// A near duplicate of a gate or of the start ball, by its own quadratic
    /// ([`EdgeFrame::touches_of_twin`]).
    fn visit_twin(&mut self, ball: u32, of: TwinOf) {
        let (anchor, is_gate) = match of {
            TwinOf::Gate(k) => (self.frame.gates()[k], true),
            TwinOf::Start(event) => (event, false),
        };
        self.buf.clear();
        self.frame.touches_of_twin(self.scene.events[ball as usize], anchor, is_gate, self.not_before, &mut self.buf);
        if !self.buf.is_empty() {
            self.consider_touches(ball);
        }
    }

    /// A ball close to the origin's sphere ([`PassOver::exact`]), by its exact spheres with the
    /// gates ([`EdgeFrame::exact_touches`]).
    fn visit_exactly(&mut self, ball: u32) {
        self.buf.clear();
        self.frame.exact_touches(self.scene.events[ball as usize], self.not_before, &mut self.buf);
        if !self.buf.is_empty() {
            self.consider_touches(ball);
        }
    }

    /// The touches of a ball whose quadratic the cheap test did not rule out.
    #[inline(never)]
    fn visit_roots(&mut self, ball: u32, e: DVec4, [qa, qb, qc]: [f64; 3]) {
        self.buf.clear();
        self.frame.push_roots(qa, qb, qc, e, self.not_before, &mut self.buf);
        if !self.buf.is_empty() {
            self.consider_touches(ball);
        } else if let Some(m) = self.frame.grazing_root(qa, qb, qc, self.not_before) {
            self.note_graze(ball, e, m);
        }
    }

    /// Keeps a grazing touch ([`EdgeFrame::grazing_root`]) for [`confirmed_end`] to
    /// judge exactly; the search itself goes on as if it were not there.
    #[cold]
    #[inline(never)]
    fn note_graze(&mut self, ball: u32, e: DVec4, m: f64) {
        let point = self.frame.point(m);
        if point.is_finite() && predicates::is_future(point.w - e.w) && !self.refuted.contains(&(ball, m)) {
            self.grazes.push((ball, Touch { m, point }));
        }
    }

    /// Takes the touches of `ball` in the buffer that come before the best so far.
    #[inline(never)]
    fn consider_touches(&mut self, ball: u32) {
        for t in &self.buf {
            if !self.refuted.is_empty() && self.refuted.contains(&(ball, t.m)) {
                continue;
            }
            if self.shadowed != NO_BALL && self.is_shadow_of_start(ball, t) {
                continue;
            }
            let better = match &self.best {
                None => true,
                Some(b) => {
                    let side = || self.side_of_sphere(b, ball);
                    let close = (self.scene.near.are_twins(ball, b.ball) && !self.enters_and_leaves_before(ball, b))
                        || predicates::touch_points_close(t.point, b.touch.point, self.scene.extent);
                    predicates::first_along_edge_near_ties(t.m, ball, b.touch.m, b.ball, close, side) == Ordering::Less
                }
            };
            if better && !(self.skip_dependent && self.is_dependent_on_gates(ball)) {
                self.best = Some(Hit { ball, touch: *t });
                self.not_before = predicates::last_contender(t.m);
                if !self.frame.is_far() {
                    // A touch with a smaller parameter may still come first within the rounding
                    // of this one's.
                    self.not_before -= self.frame.root_slack(t.m, self.scene.events[ball as usize]);
                }
                self.clearly_after = self.not_before.max(self.first_ahead);
                // The arc only shrinks, so an older hull still holds it when no new one is made.
                if self.frame.is_far() {
                    if let Some(hull) = ArcHull::triangle(self.frame.gates(), self.frame.origin(), t.point) {
                        self.far_bound = Some(hull);
                    }
                } else {
                    // Most balls the first phase goes over come after a first touch is known,
                    // and most of those are centred too far from the arc up to it.
                    let bounds = grown(self.frame.arc_triangle_box(t.m), self.scene.max_radius);
                    self.centres_within = narrowed(self.centres_within, bounds);
                }
            }
        }
    }

    /// Whether `ball` and the best one are twins of a gate and both touches of `ball` in the
    /// buffer come clearly before the best: then it enters the sphere of the edge and leaves it
    /// again before the best touch, and is outside the best sphere though it comes first. Twins
    /// are otherwise ordered by that side, their touches being within their offset of each
    /// other; but the gap of a gate's twin along the edge is itself of the size of its offset,
    /// and its touches lie wherever the direction to the gate turns across the offset (their
    /// parameters keep their digits: [`EdgeFrame::touches_of_twin`]).
    fn enters_and_leaves_before(&self, ball: u32, best: &Hit) -> bool {
        let twins_of_a_gate = || {
            let near = &self.scene.near;
            self.gate_balls().is_some_and(|gates| gates.iter().any(|&g| near.are_twins(g, ball) && near.are_twins(g, best.ball)))
        };
        self.buf.len() == 2 && self.buf.iter().all(|t| predicates::clearly_first_along_edge(t.m, best.touch.m)) && twins_of_a_gate()
    }

    /// Whether `touch` of `ball` is a near duplicate's of the ball the edge leaves, at the start
    /// vertex, which that copy stays clearly outside of ([`confirm::is_twin_shadow_of_start`]):
    /// no end, since the copy's touch there is behind the start. Passed over as it comes: kept
    /// as the best and refuted only after the search, it put that search's order out (the
    /// exact order of two copies' touches can put another copy's far touch before it, so that
    /// a touch beaten by it was lost, and the search ended at a sphere a ball reaches into).
    #[cold]
    #[inline(never)]
    fn is_shadow_of_start(&self, ball: u32, touch: &Touch) -> bool {
        let Some(gates) = self.gate_balls() else { return false };
        let hit = Hit { ball, touch: *touch };
        confirm::is_twin_shadow_of_start(self.scene, &hit, self.frame.origin(), gates, self.shadowed)
    }

    /// Whether the ball's event is exactly dependent with the gate balls': it can end no edge of
    /// theirs ([`PassOver::dependent`]). Asked of a touch about to become the best.
    // Out of line and cold: only edges that met such a ball ask.
    #[cold]
    #[inline(never)]
    fn is_dependent_on_gates(&self, ball: u32) -> bool {
        if !self.frame.rates_vanish(self.scene.events[ball as usize]) {
            return false;
        }
        let Some(gates) = self.gate_balls() else { return false };
        self.scene.events_are_dependent([gates[0], gates[1], gates[2], ball])
    }

    /// The gate balls, when the frame's gates are balls (a walk on a face uses a virtual third).
    fn gate_balls(&self) -> Option<[u32; 3]> {
        let gates: [u32; 3] = self.exclude.get(..3)?.try_into().ok()?;
        let events = self.frame.gates();
        (0..3).all(|k| events[k] == self.scene.events[gates[k] as usize]).then_some(gates)
    }

    /// Where `ball` is relative to the tangent sphere of the gates and `hit`'s ball at its touch,
    /// decided exactly, exact ties by the perturbation
    /// ([`predicates::perturbed_side_of_tangent_sphere`]); `None` without gate balls. Twins
    /// neither of which is a gate's are compared by their offset first
    /// ([`crate::near_duplicates::side_of_twins_sphere`]): exactly, their order cost a twinned
    /// protein 16 times the build time of the protein alone.
    fn side_of_sphere(&self, hit: &Hit, ball: u32) -> Option<Ordering> {
        let gates = self.gate_balls()?;
        let mut quad = [gates[0], gates[1], gates[2], hit.ball];
        quad.sort_unstable();
        let solution = crate::tangent::solve_or_exactly(quad.map(|b| self.scene.events[b as usize]), true)?;
        let near = &self.scene.near;
        let apart_from_gates = |b: u32| gates.iter().all(|&g| !near.are_twins(g, b));
        if !solution.roots.is_empty() && near.are_twins(ball, hit.ball) && apart_from_gates(ball) && apart_from_gates(hit.ball) {
            let (e, twin) = (self.scene.events[ball as usize], self.scene.events[hit.ball as usize]);
            if let Some(side) = crate::near_duplicates::side_of_twins_sphere(e, twin, solution.root_near(hit.touch.point)) {
                return Some(side);
            }
        }
        let four = quad.map(|b| self.scene.ball(b));
        let other = self.scene.ball(ball);
        let four = [&four[0], &four[1], &four[2], &four[3]];
        predicates::perturbed_side_of_tangent_sphere(four, solution.label_of(hit.touch.point), &other)
    }
}

/// Searches the grid for the ball that touches the edge first ahead of the frame's origin, whose
/// sphere centre is `origin`. `exclude` holds the gate balls; `start`, when given, is the fourth
/// ball of the start vertex with its other touching point (the start vertex's twin sphere),
/// a candidate too; `pass_over` what else is passed over. `None`: no ball touches the traced
/// part, so it runs to infinity (or, on a closed conic, around without a vertex).
pub(crate) fn first_touch(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec3,
    exclude: &[u32],
    start: Option<(u32, DVec4)>,
    pass_over: PassOver,
) -> Option<Hit> {
    first_touch_and_grazes(scene, frame, origin, exclude, start, pass_over, &mut Vec::new())
}

/// [`first_touch`], with the grazing touches it met ([`EdgeFrame::grazing_root`]) in
/// `grazes`, some of which may come before the hit.
pub(crate) fn first_touch_and_grazes(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec3,
    exclude: &[u32],
    start: Option<(u32, DVec4)>,
    pass_over: PassOver,
    grazes: &mut Vec<(u32, Touch)>,
) -> Option<Hit> {
    // Nearly every scene has no near duplicates: then nothing else is looked up.
    let twinned = || {
        let gates = &exclude[..exclude.len().min(3)];
        scene.near.any_twinned(gates) || !scene.near.twins_of(pass_over.leaving).is_empty()
    };
    if frame.is_far() || scene.near.is_empty() || !twinned() {
        return search_first_touch(scene, frame, origin, exclude, start, pass_over, &[], grazes);
    }
    first_touch_beside_twins(scene, frame, origin, exclude, start, pass_over, grazes)
}

/// [`first_touch`] on a frame (not far) whose gates or start ball have near duplicates: those
/// are visited on their own, with the quadratic that keeps their digits, and kept out of the
/// grid search.
#[inline(never)]
fn first_touch_beside_twins(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec3,
    exclude: &[u32],
    start: Option<(u32, DVec4)>,
    pass_over: PassOver,
    grazes: &mut Vec<(u32, Touch)>,
) -> Option<Hit> {
    let twins = twins_to_visit(scene, frame, exclude, start, pass_over.leaving);
    let with_twins: Vec<u32> = exclude.iter().copied().chain(twins.iter().map(|&(x, _)| x)).collect();
    search_first_touch(scene, frame, origin, &with_twins, start, pass_over, &twins, grazes)
}

/// The search of [`first_touch`], with `twins` (ball, whose twin it is; also in `exclude`)
/// visited first.
fn search_first_touch(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec3,
    exclude: &[u32],
    start: Option<(u32, DVec4)>,
    pass_over: PassOver,
    twins: &[(u32, TwinOf)],
    grazes: &mut Vec<(u32, Touch)>,
) -> Option<Hit> {
    // The end of an edge from a far origin is near the balls, most likely near the gates; the
    // end of another tends to lie ahead, about an origin radius along the edge's heading, and
    // the ball that ends it beyond that, by the lead of the first phase's box (leading by half
    // the largest radius rather than none was 0.5 % fewer instructions on random balls and on a
    // protein). The sooner the search meets the first touch, the more balls the bounds of the
    // arc up to it rule out. (The order decides nothing else: the first touch is the least in
    // the order of `consider_touches`, whichever order the balls come in.)
    let near = match frame.is_far() {
        true => frame.gate_centroid(),
        false => origin + frame.heading().normalize_or_zero() * (frame.origin_radius().abs() + LEAD * scene.max_radius),
    };
    let mut v = FirstTouch {
        scene,
        frame,
        near,
        exclude,
        exclude4: std::array::from_fn(|k| exclude.get(k).or(exclude.first()).copied().unwrap_or(NO_BALL)),
        exclude_rest: exclude.get(4..).unwrap_or(&[]),
        start,
        refuted: pass_over.touches,
        skip_dependent: pass_over.dependent,
        start_ball: start.map_or(NO_BALL, |(s, _)| s),
        shadowed: if frame.is_far() && !scene.near.twins_of(pass_over.leaving).is_empty() { pass_over.leaving } else { NO_BALL },
        best: None,
        not_before: f64::NEG_INFINITY,
        clearly_after: frame.first_ahead(),
        first_ahead: frame.first_ahead(),
        far_bound: None,
        buf: SPARE_TOUCHES.take(),
        grazes: Vec::new(),
        centres_within: EVERYWHERE,
        near_hull: None,
        hull_until: f64::NAN,
    };
    // Set apart from the rest: made in place, the hull of a frame that is not far (nearly every
    // one) was copied into the visitor with it.
    if let Some(climb) = frame.far_climb() {
        v.far_bound = ArcHull::cone(frame.gates(), frame.origin(), climb);
    }
    for &ball in pass_over.passed {
        v.visit_passed(ball);
    }
    for &ball in pass_over.exact {
        v.visit_exactly(ball);
    }
    for &(ball, of) in twins {
        v.visit_twin(ball, of);
    }
    if frame.is_far() {
        scene.grid.search_boxes(None, None, &mut v);
    } else {
        search_in_two_phases(scene, origin, &mut v);
    }
    SPARE_TOUCHES.set(v.buf);
    *grazes = v.grazes;
    v.best
}

/// The near duplicates of the frame's gate balls and of the ball the edge leaves that the search
/// would visit (neither excluded nor the start ball), each with the ball it is the twin of: a
/// gate's first.
fn twins_to_visit(
    scene: &Scene,
    frame: &EdgeFrame,
    exclude: &[u32],
    start: Option<(u32, DVec4)>,
    leaving: u32,
) -> Vec<(u32, TwinOf)> {
    let gates = &exclude[..exclude.len().min(3)];
    let start_ball = start.map(|(s, _)| s);
    let mut out = Vec::new();
    let visit = |x: u32, of: TwinOf, out: &mut Vec<(u32, TwinOf)>| {
        if !exclude.contains(&x) && Some(x) != start_ball && !out.iter().any(|&(y, _)| y == x) {
            out.push((x, of));
        }
    };
    for (k, &g) in gates.iter().enumerate() {
        // A face walk's third gate is a virtual event, not this ball.
        if frame.gates()[k] != scene.events[g as usize] {
            continue;
        }
        scene.near.twins_of(g).iter().for_each(|&x| visit(x, TwinOf::Gate(k), &mut out));
    }
    for &x in scene.near.twins_of(leaving) {
        visit(x, TwinOf::Start(scene.events[leaving as usize]), &mut out);
    }
    out
}

/// The search on a frame that is not far: the cells around the origin's sphere, then what the
/// arc up to the best touch may still reach beyond them.
fn search_in_two_phases(scene: &Scene, origin: DVec3, v: &mut FirstTouch) {
    let frame = v.frame;
    let half = DVec3::splat(frame.origin_radius().abs() + scene.max_radius);
    // The box leads a little the way the sphere's centre moves: the bounds of the arc up to the
    // best touch, which the cells gone over must hold to end the search there, reach past the
    // origin's sphere that way (half the largest radius, each axis by its share of the heading).
    let ahead = frame.heading().normalize_or_zero();
    let lead = LEAD * scene.max_radius;
    let (behind, before) = ((-ahead).max(DVec3::ZERO) * lead, ahead.max(DVec3::ZERO) * lead);
    // The cells the first search went over hold nothing it did not judge or rule out, for
    // an arc that has only shrunk since.
    let within = (origin - half - behind, origin + half + before);
    let searched = match scene.grid.visit_small_box(within, v) {
        Some(cells) => cells,
        None => scene.grid.search_boxes(Some(within), None, v),
    };
    // Once there is a best touch, the bounds it narrowed the centres to (the triangles of the
    // arcs up to each best) hold every ball that can still end the arc: the support box of the
    // arc, a little tighter, cost more to make (six quadratics) than it spared in cells.
    let arc = match v.best {
        Some(_) => finite(v.centres_within).or_else(|| arc_bounds(frame, v.best.map(|b| b.touch.m), scene.max_radius)),
        None => arc_bounds(frame, None, scene.max_radius),
    };
    // The arc only shrinks from here, so these bounds hold every ball that can still end it.
    v.narrow_centres(arc);
    let Some(arc) = arc else {
        scene.grid.search_boxes(None, searched, v);
        return;
    };
    // When the cells gone over hold every ball that can still end the arc, nothing is left.
    let cells = scene.grid.cells_of(arc);
    if searched.is_some_and(|gone_over| gone_over.holds(cells)) {
        return;
    }
    // A second region of a few cells is gone over whole too (most of its cells would pass
    // the box test); a larger one box by box.
    if !scene.grid.visit_small_rest(cells, searched, v) {
        scene.grid.search_boxes(Some(arc), searched, v);
    }
}

/// How far the first phase's box leads the origin's sphere along the heading, in largest radii
/// (tuned on random balls: a quarter to a whole radius all gain, half the most).
const LEAD: f64 = 0.5;

thread_local! {
    /// The touches of one ball, kept between searches (one for every edge) to spare an
    /// allocation each.
    static SPARE_TOUCHES: std::cell::Cell<Vec<Touch>> = const { std::cell::Cell::new(Vec::new()) };
}

/// A box holding every ball centre that can reach the arc up to `until` (`None`: unbounded):
/// the bounds of the arc's spheres, grown by the largest radius.
fn arc_bounds(frame: &EdgeFrame, until: Option<f64>, max_radius: f64) -> Option<(DVec3, DVec3)> {
    grown(frame.support_box(until), max_radius)
}

/// The bounds, if finite (bounds of centres start out unbounded).
fn finite((lo, hi): (DVec3, DVec3)) -> Option<(DVec3, DVec3)> {
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

/// `within` narrowed to `bounds`, when known.
fn narrowed(within: (DVec3, DVec3), bounds: Option<(DVec3, DVec3)>) -> (DVec3, DVec3) {
    match bounds {
        Some((lo, hi)) => (within.0.max(lo), within.1.min(hi)),
        None => within,
    }
}

/// Bounds of the arc's spheres grown by the largest radius, if finite: bounds on the centres of
/// the balls that reach into them.
fn grown(bounds: Option<(DVec3, DVec3)>, max_radius: f64) -> Option<(DVec3, DVec3)> {
    let (lo, hi) = bounds?;
    let (lo, hi) = (lo - DVec3::splat(max_radius), hi + DVec3::splat(max_radius));
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

#[path = "search_confirm.rs"]
mod confirm;
pub(crate) use confirm::{confirmed_end, confirmed_touch, confirmed_touch_either_way, EndVertex};

#[cfg(test)]
#[path = "search_near_ties.rs"]
mod near_ties;
