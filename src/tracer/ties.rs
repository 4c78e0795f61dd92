//! Vertices whose sphere touches more balls than their own four exactly (five or more balls on
//! one empty sphere), and how an edge leaves one.
//!
//! Under the symbolic perturbation of the radii (`perturbation.rs`) such a sphere stands for
//! several vertices at one point, joined by edges of length zero. The tracer finds them as it
//! finds any vertex: each edge from one of them either ends at another within the tie or leaves
//! it, and the perturbation says which. The floating-point search cannot: every tied ball touches
//! the edge at its start, where rounding puts its touch just ahead or just behind at random.
//!
//! Balls within rounding of a vertex's sphere but exactly outside it ("close") meet the same
//! trouble where their sphere with an edge's gates is within rounding of the start: that is
//! another vertex, just ahead or just behind, and the exact side of the ball the edge leaves
//! says which (`Tracer::close_ball_ahead`).

use super::{degenerate, omit, Tracer};
use crate::ball::Ball;
use crate::diagram::Vertex;
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::far::in_plane_tangent_spheres;
use crate::tangent::Solution;
use crate::predicates;
use glam::DVec4;
use std::cmp::Ordering;

/// The balls within rounding of a new vertex's sphere that touch it exactly (`tied`) and that
/// stay just outside it (`close`), and for the proof of its emptiness: the near duplicates of
/// its balls left outside by their offset, without the exact side (`by_offset`); whether any
/// other ball was left outside undecided (`undecided`: four balls the exact test has no sphere
/// for), so that the emptiness is not proven; and whether the exact side was asked
/// (`exact_sides`), so that the sphere it judged by must be shown to be the vertex's.
#[derive(Default)]
pub(super) struct NearTies {
    tied: Vec<u32>,
    close: Vec<u32>,
    pub(super) by_offset: Vec<u32>,
    pub(super) undecided: bool,
    pub(super) exact_sides: bool,
}

/// How the edge of a tied vertex's balls but one leaves the vertex.
pub(super) enum TieExit {
    /// The edge ends within the tie, at the vertex of the gates and this ball (or, for a close
    /// ball, at that vertex just after the start).
    EndsAt(u32),
    /// The edge ends within the tie, at sphere `label` of the two that the double sphere of the
    /// gates and `ball` parts into (`parting.rs`).
    EndsAtParted { ball: u32, label: u32 },
    /// It leaves the tie. The tied or close balls in `passed` lie just behind it, so only their
    /// other touch can end it; those in `along` end it nowhere: tied along the whole edge
    /// (their events and the gates' are dependent: equal balls on a circle around it), so that
    /// under the perturbation they stay clear of all of it, tied at a double zero of their gap
    /// where it curves up, or close with their only sphere with the gates just behind. Both are
    /// kept out of the search's own touches. The close balls in `searched` touch it elsewhere,
    /// and are left to the search.
    Leaves { passed: Vec<u32>, along: Vec<u32>, searched: Vec<u32> },
}

/// A tied vertex's tied balls as [`Tracer::sort_tied`] sorts them for one edge: met just
/// ahead, passed just behind, tied along it, and those whose double sphere with the gates the
/// perturbation parts, one sphere each way along it.
#[derive(Default)]
struct Sorted {
    ahead: Vec<u32>,
    passed: Vec<u32>,
    along: Vec<u32>,
    parted: Vec<u32>,
}

/// Every quadruple i < j < k < l of 0..n, in lexicographic order: the scans of a tie's balls
/// where tracing starts at it.
pub(super) fn quadruples(n: usize) -> impl Iterator<Item = [usize; 4]> {
    (0..n).flat_map(move |i| (i + 1..n).flat_map(move |j| (j + 1..n).flat_map(move |k| (k + 1..n).map(move |l| [i, j, k, l]))))
}

/// Where a close ball's sphere with an edge's gates lies, near the edge's start
/// ([`Tracer::close_ball_ahead`]).
enum CloseSide {
    Ahead,
    Behind,
    /// Behind, and the gates and the ball have no other sphere.
    OnlyBehind,
}

impl NearTies {
    /// The ties of a vertex whose exact sphere placed every ball of `tied` on it, and left no
    /// other ball within rounding of it.
    pub(super) fn exactly_tied(tied: Vec<u32>) -> NearTies {
        NearTies { tied, exact_sides: true, ..NearTies::default() }
    }
}

impl Tracer<'_, '_> {
    /// Which of `near` (balls within the emptiness check's tolerance of the sphere `sphere` of
    /// vertex `v`, not yet recorded) touch it exactly, and which stay just outside; or why the
    /// vertex must not be made: one of them is exactly inside (the search took a wrong turn
    /// below its resolution), or a tied one is inside under the perturbation (the search broke
    /// the tie another way). Either would make the graph inconsistent; `Tracer::end_beside` may
    /// find the right vertex.
    pub(super) fn near_ties(&self, v: &Vertex, sphere: u32, near: &[u32]) -> Result<NearTies, &'static str> {
        let (by_offset, near): (Vec<u32>, Vec<u32>) = near.iter().partition(|&&x| self.twin_clearly_outside(v, x));
        if near.is_empty() {
            return Ok(NearTies { by_offset, ..NearTies::default() });
        }
        let own = v.balls.map(|b| self.scene.ball(b));
        let own = [&own[0], &own[1], &own[2], &own[3]];
        let Some(side) = predicates::sides_of_tangent_sphere(own, sphere) else {
            // A double sphere that other balls touch is no vertex of its own: the perturbation
            // parts it in two or into none (`parting.rs`).
            if predicates::is_double_tangent_sphere(own) {
                return Err("a double sphere other balls touch, taken for one vertex");
            }
            return Ok(NearTies { by_offset, undecided: true, ..NearTies::default() });
        };
        let mut ties = NearTies { by_offset, exact_sides: true, ..NearTies::default() };
        for &x in &near {
            let ball = self.scene.ball(x);
            match side(&ball) {
                Some(Ordering::Equal) => {}
                Some(Ordering::Greater) => return Err("a vertex a ball reaches into by less than rounding"),
                Some(Ordering::Less) => {
                    ties.close.push(x);
                    continue;
                }
                None => {
                    ties.undecided = true;
                    continue;
                }
            }
            if predicates::perturbed_side_of_tangent_sphere(own, sphere, &ball) != Some(Ordering::Less) {
                return Err("a vertex a tied ball reaches into under the perturbation");
            }
            ties.tied.push(x);
        }
        Ok(ties)
    }

    /// Records the ties [`Tracer::near_ties`] found for new vertex `id`.
    pub(super) fn note_ties(&mut self, id: u32, NearTies { tied, close, .. }: NearTies) {
        if !tied.is_empty() || !close.is_empty() {
            self.has_near[id as usize / 64] |= 1 << (id % 64);
        }
        if !tied.is_empty() {
            self.ties.insert(id, tied.into_boxed_slice());
        }
        if !close.is_empty() {
            self.close.insert(id, close.into_boxed_slice());
        }
    }

    /// Whether ball x, near vertex v's sphere, is a near duplicate of one of v's balls that stays
    /// clearly outside it by their offset ([`crate::near_duplicates::side_of_twins_sphere`]),
    /// so that it ties with nothing: every copy is within the tolerance of its twin's spheres,
    /// and the exact sphere made for each of them cost a twinned protein most of its build.
    /// Only for a copy of exactly one of v's balls, when no other of them is a copy of that one.
    fn twin_clearly_outside(&self, v: &Vertex, x: u32) -> bool {
        let near = &self.scene.near;
        let mut twins = v.balls.iter().filter(|&&j| near.are_twins(j, x));
        let (Some(&j), None) = (twins.next(), twins.next()) else { return false };
        if v.balls.iter().any(|&k| k != j && near.are_twins(k, j)) {
            return false;
        }
        let (e, twin) = (self.scene.events[x as usize], self.scene.events[j as usize]);
        let sphere = DVec4::new(v.center[0], v.center[1], v.center[2], v.radius);
        crate::near_duplicates::side_of_twins_sphere(e, twin, sphere) == Some(Ordering::Less)
    }

    /// Whether one of `near` (balls within rounding of the sphere `label` of `quad`) is exactly
    /// inside it.
    pub(super) fn reaches_in_exactly(&self, quad: [u32; 4], label: u32, near: &[u32]) -> bool {
        // Making the exact sphere costs about 20 µs, asked of every vertex a hull triangle
        // leads to: most have no ball near.
        if near.is_empty() {
            return false;
        }
        let own = quad.map(|b| self.scene.ball(b));
        let own = [&own[0], &own[1], &own[2], &own[3]];
        let Some(side) = predicates::sides_of_tangent_sphere(own, label) else { return false };
        near.iter().any(|&x| side(&self.scene.ball(x)) == Some(Ordering::Greater))
    }

    /// The vertex a walk, a probe or a far sphere came upon, where tracing a component starts:
    /// when other balls touch its sphere exactly, a vertex of the tie under the perturbation
    /// (the search that found this one broke the tie by floating point, and any vertex of the
    /// component will do to start from). `emptiness` is that of its sphere (`vertex_emptiness`
    /// at the root nearest `y`), which the caller has already asked.
    pub(super) fn entry_vertex_with(
        &mut self,
        balls: [u32; 4],
        y: DVec4,
        solution: Solution,
        (empty, near): (bool, Vec<u32>),
    ) -> Result<(u32, bool), Error> {
        let at = solution.root_near(y);
        // A walk can end at a double sphere, which parts into two or none (`parting.rs`).
        let double = solution.may_be_double && self.is_double_sphere(balls);
        if !empty || (near.is_empty() && !double) {
            return self.vertex_from(balls, y, solution);
        }
        let own = balls.map(|b| self.scene.ball(b));
        let own = [&own[0], &own[1], &own[2], &own[3]];
        // A double sphere has one exact sphere, label 0.
        let label = if double { 0 } else { solution.label_of(y) };
        let side = predicates::sides_of_tangent_sphere(own, label);
        let tied = |x: &u32| side.as_ref().is_some_and(|side| side(&self.scene.ball(*x)) == Some(Ordering::Equal));
        let mut tie: Vec<u32> = near.iter().copied().filter(tied).chain(balls).collect();
        tie.sort_unstable();
        match self.vertex_of_tie(&tie, at) {
            Some((quad, solution)) => self.vertex_from(quad, at, solution),
            None => self.parted_vertex_of_tie(&tie).ok_or_else(|| degenerate("a tie with no vertex under the perturbation", &balls)),
        }
    }

    /// The first quadruple of `tie` (balls all touching one sphere at `at` exactly) whose sphere
    /// there no other ball of the tie reaches into under the perturbation. A scan of all
    /// quadruples, made only where tracing starts.
    fn vertex_of_tie(&self, tie: &[u32], at: DVec4) -> Option<([u32; 4], Solution)> {
        let balls: Vec<Ball> = tie.iter().map(|&b| self.scene.ball(b)).collect();
        quadruples(tie.len()).find_map(|pick| self.tie_vertex(tie, &balls, pick, at))
    }

    /// Whether the quadruple `pick` of the tie is a vertex there under the perturbation.
    fn tie_vertex(&self, tie: &[u32], balls: &[Ball], pick: [usize; 4], at: DVec4) -> Option<([u32; 4], Solution)> {
        let four = pick.map(|i| &balls[i]);
        if predicates::events_are_dependent(four) != Some(false) {
            return None;
        }
        let quad = pick.map(|i| tie[i]);
        let solution = crate::tangent::solve_or_exactly(quad.map(|b| self.scene.events[b as usize]), true)?;
        if solution.roots.is_empty() || (solution.may_be_double && self.is_double_sphere(quad)) {
            return None;
        }
        let label = solution.label_of(at);
        let others = (0..balls.len()).filter(|i| !pick.contains(i));
        let clear = |i: usize| {
            predicates::side_of_tangent_sphere(four, label, &balls[i]) == Some(Ordering::Equal)
                && predicates::perturbed_side_of_tangent_sphere(four, label, &balls[i]) == Some(Ordering::Less)
        };
        others.into_iter().all(clear).then_some((quad, solution))
    }

    /// The balls tied with `gates` along their whole edge (their events in the affine plane of
    /// the gates': equal balls around one line), ascending. They touch the sphere where the
    /// trisector crosses the centres' plane; those within the emptiness tolerance are asked.
    pub(super) fn tied_along(&self, gates: [u32; 3]) -> Vec<u32> {
        let ev = gates.map(|g| self.scene.events[g as usize]);
        let balls = gates.map(|g| self.scene.ball(g));
        let gates_balls = [&balls[0], &balls[1], &balls[2]];
        let mut along: Vec<u32> = Vec::new();
        for y in in_plane_tangent_spheres(ev) {
            let (_, near) = super::vertex_emptiness(self.scene, &gates, y, self.extent);
            along.extend(near.into_iter().filter(|&x| predicates::perturbed_side_along(gates_balls, &self.scene.ball(x)).is_some()));
        }
        along.sort_unstable();
        along.dedup();
        along
    }

    /// The triples of `tie` (balls all tied along one edge) that keep an edge there under the
    /// perturbation: every other ball of the tie clear of it. For equal balls around a line,
    /// the triangles of a triangulation of the polygon of their centres.
    pub(super) fn edges_of_line_tie(&self, tie: &[u32]) -> Vec<[u32; 3]> {
        let balls: Vec<Ball> = tie.iter().map(|&b| self.scene.ball(b)).collect();
        let n = tie.len();
        let mut out = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let three = [&balls[i], &balls[j], &balls[k]];
                    let others = (0..n).filter(|&l| l != i && l != j && l != k);
                    let clear = |l: usize| predicates::perturbed_side_along(three, &balls[l]) == Some(Ordering::Less);
                    if others.into_iter().all(clear) {
                        out.push([tie[i], tie[j], tie[k]]);
                    }
                }
            }
        }
        out
    }

    /// Whether vertex `v` is tied or other balls are close to its sphere. Nearly every vertex
    /// is neither: asked before [`Tracer::leave_tie`], its edges then hash nothing and move no
    /// large result about.
    #[inline]
    pub(super) fn has_near(&self, v: u32) -> bool {
        self.has_near[v as usize / 64] >> (v % 64) & 1 != 0
    }

    /// How the edge in `slot` of vertex `v` leaves it, when v is tied or other balls are close
    /// to its sphere ([`Tracer::has_near`], which the caller asks first); `None` when neither.
    pub(super) fn leave_tie(&self, v: u32, slot: u8) -> Result<Option<TieExit>, Error> {
        let (tied, close) = (self.ties.get(&v), self.close.get(&v));
        let Sorted { mut ahead, mut passed, mut along, parted } = match tied {
            Some(tied) => self.sort_tied(v, slot, tied)?,
            None => Sorted::default(),
        };
        let rec = self.traced.vertices[v as usize];
        let (gates, at) = (omit(rec.balls, slot), super::event_of(&rec));
        let leaving = rec.balls[slot as usize];
        // A tied ball met just ahead comes at order ε of the perturbation, a parted sphere at
        // order √ε, and a close ball at a distance that does not vanish with it.
        if ahead.is_empty() && !parted.is_empty() {
            return self.first_parting(gates, leaving, &parted, &rec.balls).map(Some);
        }
        let mut searched = Vec::new();
        let close = close.map_or(&[][..], |c| &c[..]);
        // Where the vertex's twin sphere is that close too, the leaving ball's gap changes sign
        // twice within it (copies 1e-12 apart, all their vertices within 1e-12 of each other):
        // which side of the twin a close ball's sphere is on, the search says.
        let twin_close = !close.is_empty() && self.twin_of(v, &rec).is_some_and(|twin| self.is_close_to(twin, at));
        for &x in close {
            if twin_close {
                searched.push(x);
                continue;
            }
            match self.close_ball_ahead(gates, leaving, x, at) {
                Some(CloseSide::Ahead) => ahead.push(x),
                Some(CloseSide::Behind) => passed.push(x),
                Some(CloseSide::OnlyBehind) => along.push(x),
                None => searched.push(x),
            }
        }
        if ahead.is_empty() {
            let leaves = !passed.is_empty() || !along.is_empty() || !searched.is_empty() || tied.is_some();
            return Ok(leaves.then_some(TieExit::Leaves { passed, along, searched }));
        }
        let mut first = ahead[0];
        for &x in &ahead[1..] {
            if self.enters_first(gates, first, x, at)? {
                first = x;
            }
        }
        Ok(Some(TieExit::EndsAt(first)))
    }

    /// The close balls of `searched` ([`TieExit::Leaves`]) whose touch quadratics on `frame` are
    /// rounding noise, their rates vanishing too: the search takes their touches from their
    /// exact spheres ([`crate::search::PassOver::exact`]). Not on a far frame, which has no
    /// quadratics (it finds touches with the solver), nor for near duplicates, which keep the
    /// search's own treatment of twins (treated so, 2 of 4,000 fuzz inputs made of near
    /// duplicates that had built were refused).
    pub(super) fn searched_exactly(&self, frame: &EdgeFrame, mut searched: Vec<u32>) -> Vec<u32> {
        let noise = |x: u32| !self.scene.near.any_twinned(&[x]) && frame.rates_vanish(self.scene.events[x as usize]);
        searched.retain(|&x| !frame.is_far() && noise(x));
        searched
    }

    /// Whether ball `x`, close to a vertex's sphere `at` but exactly outside it, touches the
    /// edge of `gates` that leaves ball `leaving` there just ahead or just behind; `None` when
    /// its sphere with the gates is not that close to `at`, and the search is left to find its
    /// touches.
    ///
    /// The sphere of the gates and x near `at` lies ahead exactly when the ball the edge leaves
    /// stays clear of it, as every sphere of the edge just after the start does, and behind
    /// when that ball reaches into it; asked only of a sphere that near
    /// ([`predicates::close_sphere_at_start`]). In floating point the touch is at the start
    /// within rounding, and the search took the wrong side.
    fn close_ball_ahead(&self, gates: [u32; 3], leaving: u32, x: u32, at: DVec4) -> Option<CloseSide> {
        let mut quad = [gates[0], gates[1], gates[2], x];
        quad.sort_unstable();
        let solution = crate::tangent::solve_or_exactly(quad.map(|b| self.scene.events[b as usize]), true)?;
        if solution.roots.is_empty() {
            return None;
        }
        if !self.is_close_to(solution.root_near(at), at) {
            return None;
        }
        // With both of its spheres with the gates that close, which one the edge meets first
        // and which it passed, the search says.
        if solution.roots.len() == 2 && solution.roots.iter().all(|&root| self.is_close_to(root, at)) {
            return None;
        }
        let balls = quad.map(|b| self.scene.ball(b));
        let leaving = self.scene.ball(leaving);
        let four = [&balls[0], &balls[1], &balls[2], &balls[3]];
        match predicates::perturbed_side_of_tangent_sphere(four, solution.label_of(at), &leaving)? {
            Ordering::Less => Some(CloseSide::Ahead),
            // The search would look for its other touch, and make one up from rounding.
            Ordering::Greater if solution.roots.len() == 1 => Some(CloseSide::OnlyBehind),
            Ordering::Greater => Some(CloseSide::Behind),
            Ordering::Equal => None,
        }
    }

    /// Whether `sphere` is close enough to the start `at` of an edge for the exact side of the
    /// ball the edge leaves to say whether it lies ahead ([`predicates::close_sphere_at_start`]).
    fn is_close_to(&self, sphere: DVec4, at: DVec4) -> bool {
        predicates::close_sphere_at_start((sphere - at).length(), super::emptiness_tolerance(at, self.extent))
    }

    /// The balls tied with vertex `v`, sorted for the edge in `slot` ([`Sorted`]).
    fn sort_tied(&self, v: u32, slot: u8, tied: &[u32]) -> Result<Sorted, Error> {
        let rec = self.traced.vertices[v as usize];
        let sphere = u32::from(self.traced.spheres[v as usize]);
        let own = rec.balls.map(|b| self.scene.ball(b));
        let own = [&own[0], &own[1], &own[2], &own[3]];
        let gates = omit(rec.balls, slot).map(|b| self.scene.ball(b));
        let mut sorted = Sorted::default();
        let Sorted { ahead, passed, along, parted } = &mut sorted;
        for &x in tied.iter() {
            let ball = self.scene.ball(x);
            if predicates::events_are_dependent([&gates[0], &gates[1], &gates[2], &ball]) == Some(true) {
                along.push(x);
                continue;
            }
            match predicates::tied_ball_ahead(own, sphere, slot as usize, &ball) {
                Some(Ordering::Greater) => ahead.push(x),
                Some(Ordering::Less) => passed.push(x),
                // Its direction in the plane of the gates': it only touches the edge here. When
                // it stays clear on both sides it ends the edge nowhere, and the search leaves
                // it out, as a ball tied along the whole edge. When it reaches in on both sides
                // but the perturbation keeps it clear here, the perturbation parts its double
                // sphere with the gates in two, one each way, where the edge may end.
                Some(Ordering::Equal) => {
                    let three = [&gates[0], &gates[1], &gates[2]];
                    match predicates::gap_curvature_at_double_root(three, &ball) {
                        Some(Ordering::Greater) => along.push(x),
                        Some(Ordering::Less) if predicates::perturbed_side_at_double_root(three, &ball) == Some(Ordering::Less) => parted.push(x),
                        _ => return Err(degenerate("a tied ball in the plane of an edge's gates", &rec.balls)),
                    }
                }
                _ => return Err(degenerate("a tied ball in the plane of an edge's gates", &rec.balls)),
            }
        }
        Ok(sorted)
    }

    /// Whether tied ball `x` is met before tied ball `best` along the edge of `gates`: whether it
    /// reaches into the sphere of the gates and `best` at the tied point `at` under the
    /// perturbation.
    pub(super) fn enters_first(&self, gates: [u32; 3], best: u32, x: u32, at: DVec4) -> Result<bool, Error> {
        let mut quad = [gates[0], gates[1], gates[2], best];
        quad.sort_unstable();
        let events = quad.map(|b| self.scene.events[b as usize]);
        let refused = || degenerate("the sphere of a tied vertex", &quad);
        let solution = crate::tangent::solve_or_exactly(events, true).ok_or_else(refused)?;
        if solution.roots.is_empty() {
            return Err(refused());
        }
        let label = solution.label_of(at);
        let balls = quad.map(|b| self.scene.ball(b));
        let side = predicates::perturbed_side_of_tangent_sphere([&balls[0], &balls[1], &balls[2], &balls[3]], label, &self.scene.ball(x));
        Ok(side.ok_or_else(refused)? == Ordering::Greater)
    }
}
