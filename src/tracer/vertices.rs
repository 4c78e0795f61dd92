//! The tracer's vertices: found in the index or made, each after checking that no ball reaches
//! into its sphere (and with the balls within rounding of it, for the exact test of ties), and
//! the ends that rounding alone can have put beside the right one.

use super::ties::NearTies;
use super::{degenerate, sorted4, Tracer, WrongTurn};
use crate::diagram::Vertex;
use crate::error::Error;
use crate::far::vertex_emptiness;
use crate::predicates::{LabelledSphere, LocatedSphere, ProvenBox};
use crate::search::Hit;
use crate::tangent;
use glam::DVec4;
use std::cmp::Ordering;

/// How far apart, relative to the scene's extent plus the sphere's radius, two touches of an
/// edge may be for the end-vertex search to have ordered them by rounding alone
/// ([`Tracer::end_beside`]): far above the rounding of a touch point on a frame with digits
/// (1e-15), far below the spacing of distinct vertices it orders correctly.
const TOUCH_ROUNDING: f64 = 1e-11;

impl Tracer<'_, '_> {
    /// The vertex of these four balls nearest to `y`, where a walk ended: found in the index, or
    /// created at the solver's root (so that a vertex's position does not depend on which edge
    /// reached it). With [`WrongTurn::GiveUp`], `None` when the solver finds no sphere or a ball
    /// reaches into it, beyond rounding or, within rounding, exactly.
    pub(super) fn vertex_at(&mut self, balls: [u32; 4], y: DVec4, wrong_turn: WrongTurn) -> Result<Option<u32>, Error> {
        let balls = sorted4(balls);
        let events = balls.map(|b| self.scene.events[b as usize]);
        let give_up = wrong_turn == WrongTurn::GiveUp;
        let solution = match tangent::solve_or_exactly(events, true) {
            Some(solution) if !solution.roots.is_empty() => solution,
            _ if give_up => return Ok(None),
            None => return Err(degenerate("a vertex's tangent spheres", &balls)),
            Some(_) => return Err(degenerate("a vertex the solver does not find", &balls)),
        };
        let emptiness = vertex_emptiness(self.scene, &balls, solution.root_near(y), self.extent);
        if give_up && (!emptiness.0 || self.reaches_in_exactly(balls, solution.label_of(y), &emptiness.1)) {
            return Ok(None);
        }
        Ok(Some(self.entry_vertex_with(balls, y, solution, emptiness)?.0))
    }

    /// The vertex for a confirmed touch: found in the index, or created — after checking that no
    /// ball reaches into its sphere. The end-vertex search guarantees that in exact arithmetic; at
    /// far vertices of flat hull quadruples its floating-point frame can miss the true first touch,
    /// and a vertex that is not empty would corrupt the graph, so it is refused as degenerate.
    pub(super) fn vertex_from(&mut self, balls: [u32; 4], y: DVec4, solution: tangent::Solution) -> Result<(u32, bool), Error> {
        self.checked_vertex(balls, y, solution).map_err(|unmade| degenerate(unmade.why, &balls))
    }

    /// [`Tracer::vertex_from`], but a vertex that fails [`Tracer::sphere_check`] is no error
    /// yet: nothing is recorded, and why comes back with the balls within rounding of its
    /// sphere (`Err`), for [`Tracer::end_beside`].
    pub(super) fn checked_vertex(&mut self, balls: [u32; 4], y: DVec4, solution: tangent::Solution) -> Result<(u32, bool), Unmade> {
        // Before the lookup: the solver's label says nothing of which parted sphere it is.
        if solution.may_be_double && self.is_double_sphere(balls) {
            let (_, near) = vertex_emptiness(self.scene, &balls, solution.root_near(y), self.extent);
            return Err(Unmade { near, why: DOUBLE_SPHERE });
        }
        let label = solution.label_of(y);
        let id = self.traced.vertices.len() as u32;
        let vacancy = match self.index.lookup(balls, label, &self.traced.vertices, &self.traced.spheres, id) {
            Ok(known) => return Ok((known, false)),
            Err(vacancy) => vacancy,
        };
        let vertex = vertex_of(balls, &solution, label);
        let ties = self.sphere_check(&vertex, label)?;
        let twin = (solution.roots.len() == 2).then(|| solution.roots[1 - label as usize]);
        if !self.emptiness_is_proven(&vertex, label, &ties, twin) {
            self.traced.unproven.push(id);
        }
        self.index.fill(vacancy, id);
        self.push_vertex(vertex, label, &solution);
        self.note_ties(id, ties);
        Ok((id, true))
    }

    /// Whether no ball reaches into the sphere `label` of a vertex not yet made, beyond rounding,
    /// exactly, or (for a ball exactly on it) under the perturbation; with the balls within
    /// rounding of it that touch it exactly or stay just outside (`Err`: why not, and the
    /// balls within rounding).
    pub(super) fn sphere_check(&self, vertex: &Vertex, label: u32) -> Result<NearTies, Unmade> {
        let (empty, near) = vertex_emptiness(self.scene, &vertex.balls, event_of(vertex), self.extent);
        if !empty {
            return Err(Unmade { near, why: NOT_EMPTY });
        }
        if near.is_empty() {
            return Ok(NearTies::default());
        }
        self.near_ties(vertex, label, &near).map_err(|why| Unmade { near, why })
    }

    /// The end of the edge of `gates` when the vertex its search found, of the gates and the
    /// hit ball (`quad`), fails [`Tracer::sphere_check`]: the one ball within rounding of that
    /// sphere whose own vertex with the gates lies within rounding of the touch
    /// ([`TOUCH_ROUNDING`]) and passes it. Two touches that close come in the order that their
    /// spheres' emptiness tells (the later sphere holds the ball that touched first), and two
    /// at one point in the order the perturbation gives. The search cannot order them where
    /// the edge's frame has no digits (three near duplicates as gates: κ ~ 10¹⁵ and two such
    /// touches at one m), or at a point where many balls nearly tie (the centre of a cube of
    /// eight equal balls written to 0.001 Å, where vertices 1e-11 and 1e-6 Å from the touch
    /// were both empty: the search had ordered the second, not the first). Refused when no
    /// ball, or more than one, is such.
    pub(super) fn end_beside(&mut self, gates: [u32; 3], hit: &Hit, quad: [u32; 4], unmade: Unmade) -> Result<(u32, [u32; 4], (u32, bool)), Error> {
        let at = hit.touch.point;
        let mut candidates = Vec::new();
        for &k in unmade.near.iter().filter(|k| !quad.contains(k)) {
            let Some((four, solution, root)) = self.vertex_beside(gates, k, at) else { continue };
            let label = solution.label_of(at);
            if self.sphere_check(&vertex_of(four, &solution, label), label).is_ok() {
                candidates.push((k, four, solution, root));
            }
        }
        let refused = || degenerate(unmade.why, &quad);
        let [(k, four, solution, root)] = <[_; 1]>::try_from(candidates).map_err(|_| refused())?;
        let made = self.checked_vertex(four, root, solution).map_err(|_| refused())?;
        Ok((k, four, made))
    }

    /// The vertex of `gates` and ball `k` nearest `at`, if it lies within rounding of `at`
    /// ([`TOUCH_ROUNDING`]): its balls (sorted), the solver's answer and the root.
    pub(super) fn vertex_beside(&self, gates: [u32; 3], k: u32, at: DVec4) -> Option<([u32; 4], tangent::Solution, DVec4)> {
        let four = sorted4([gates[0], gates[1], gates[2], k]);
        let solution = tangent::solve_or_exactly(four.map(|b| self.scene.events[b as usize]), true)?;
        if solution.roots.is_empty() {
            return None;
        }
        let root = solution.root_near(at);
        ((root - at).length() <= TOUCH_ROUNDING * (self.extent + at.w.abs())).then_some((four, solution, root))
    }

    /// Records a new vertex (its key is in the index already).
    pub(super) fn push_vertex(&mut self, vertex: Vertex, label: u32, solution: &tangent::Solution) {
        let twin = solution.roots.len() == 2 && !self.twin_at_infinity(vertex.balls, solution, label);
        self.record_vertex(vertex, label, twin, false);
    }

    /// Records a new vertex, with whether its balls have a second sphere (`twin`) and whether it
    /// is one of the two a double sphere parts into (`parted`, `tracer/parting.rs`).
    #[inline(always)]
    pub(super) fn record_vertex(&mut self, vertex: Vertex, label: u32, twin: bool, parted: bool) {
        let id = self.traced.vertices.len() as u32;
        if id % 64 == 0 {
            self.has_twin.push(0);
            self.has_near.push(0);
            self.has_parted.push(0);
        }
        self.has_twin[id as usize / 64] |= u64::from(twin) << (id % 64);
        self.has_parted[id as usize / 64] |= u64::from(parted) << (id % 64);
        vertex.balls.iter().for_each(|&b| self.has_face[b as usize] = true);
        self.traced.vertices.push(vertex);
        self.traced.spheres.push(label as u8);
        self.traced.slots.push(0);
    }

    /// Whether the other root of a vertex's solution (`label` being the vertex's own) is a root
    /// at infinity that rounding made finite ([`crate::predicates::far_sphere_is_at_infinity`]):
    /// then the vertex has no twin. Four balls of a 0.5 grid with a common tangent plane gave a
    /// second root 10¹⁶ out, and the edge that ran towards it found a sphere ball 0 is 2 Å
    /// inside.
    pub(super) fn twin_at_infinity(&self, balls: [u32; 4], solution: &tangent::Solution, label: u32) -> bool {
        let other = solution.roots[1 - label.min(1) as usize];
        if !(other.length() > crate::predicates::FAR_ROOT_EXTENTS * self.extent) {
            return false;
        }
        let balls = balls.map(|b| self.scene.ball(b));
        crate::predicates::far_sphere_is_at_infinity([&balls[0], &balls[1], &balls[2], &balls[3]])
    }

    /// Whether [`Tracer::sphere_check`] proved the new vertex empty: every ball within the
    /// tolerance of [`vertex_emptiness`] (the same for every check of its sphere) was placed by
    /// the exact side of the vertex's own sphere `label`, or is a near duplicate of one of its
    /// balls proven outside by their offset or, where that offset is too small for the proof,
    /// by that exact side; and the floating-point answers for the others are proven
    /// ([`crate::predicates::proven_emptiness_box`], or where that proves nothing
    /// [`crate::predicates::exactly_located_sphere`]).
    // Always inlined: it was, into its one caller, before parted spheres called it too.
    #[inline(always)]
    pub(super) fn emptiness_is_proven(&self, vertex: &Vertex, label: u32, ties: &NearTies, twin: Option<DVec4>) -> bool {
        if ties.undecided {
            return false;
        }
        let y = event_of(vertex);
        let events = vertex.balls.map(|b| self.scene.events[b as usize]);
        let tolerance = crate::far::emptiness_tolerance(y, self.extent);
        let max_radius = self.scene.max_radius;
        if let Some(proven) = crate::predicates::proven_emptiness_box(&events, y, tolerance, max_radius) {
            // The label of a vertex with a twin, by the cheap proof where it holds.
            let label_proven = twin.map_or(true, |twin| crate::predicates::twin_label_is_proven(&events, y, proven.w, twin, tolerance, label));
            return self.ties_are_proven(vertex, label, ties, !label_proven, proven, None);
        }
        let own = vertex.balls.map(|b| self.scene.ball(b));
        let own = [&own[0], &own[1], &own[2], &own[3]];
        match crate::predicates::exactly_located_sphere(own, label, &events, y, tolerance, max_radius) {
            Some(located) if self.wider_band_is_clear(vertex, y, tolerance, &located) => {
                self.ties_are_proven(vertex, label, ties, false, located.proven, Some(&located.sphere))
            }
            _ => false,
        }
    }

    /// Whether the balls within the tolerance of a new vertex's sphere are proven placed, where
    /// its true sphere is as `proven` says: near duplicates placed by their offset, by that
    /// offset or else by the exact sphere of the vertex's `label`, and, when the exact side was
    /// asked, the sphere it judged by shown to be that true one. `label_open`: the label of a
    /// vertex with two spheres is not proven yet ([`crate::predicates::twin_label_is_proven`]
    /// failed), and that exact sphere must prove it too. `exact` is that sphere when it is
    /// known already.
    fn ties_are_proven(&self, vertex: &Vertex, label: u32, ties: &NearTies, label_open: bool, proven: ProvenBox, exact: Option<&LabelledSphere>) -> bool {
        let y = event_of(vertex);
        let twin_is_outside = |&x: &u32| {
            let Some(&j) = vertex.balls.iter().find(|&&j| self.scene.near.are_twins(j, x)) else { return false };
            crate::predicates::twin_outside_is_proven(self.scene.events[x as usize], self.scene.events[j as usize], y, proven.moved)
        };
        let twins_left: Vec<u32> = ties.by_offset.iter().copied().filter(|x| !twin_is_outside(x)).collect();
        if !ties.exact_sides && !label_open && twins_left.is_empty() {
            return true;
        }
        let made;
        let exact = match exact {
            Some(exact) => exact,
            None => {
                let own = vertex.balls.map(|b| self.scene.ball(b));
                let own = [&own[0], &own[1], &own[2], &own[3]];
                let Some(sphere) = crate::predicates::labelled_sphere_in_box(own, label, y, proven.w) else { return false };
                made = sphere;
                &made
            }
        };
        twins_left.iter().all(|&x| exact.side(&self.scene.ball(x)) == Some(Ordering::Less))
    }

    /// Whether the balls within `located.band` of a new vertex's sphere `y` but not within
    /// `tolerance` (the band [`Tracer::sphere_check`] asked of the exact side) are outside the
    /// exact sphere, and none reaches in farther: where the solver's sphere is off by more than
    /// `tolerance` allows, their floating-point gaps are not proven.
    fn wider_band_is_clear(&self, vertex: &Vertex, y: DVec4, tolerance: f64, located: &LocatedSphere) -> bool {
        if located.band <= tolerance {
            return true;
        }
        let (_, near) = crate::far::emptiness_and_near_touches(self.scene, &vertex.balls, y, tolerance);
        let (empty, wider) = crate::far::emptiness_and_near_touches(self.scene, &vertex.balls, y, located.band);
        let is_outside = |&k: &u32| located.sphere.side(&self.scene.ball(k)) == Some(Ordering::Less);
        empty && wider.iter().filter(|k| !near.contains(k)).all(is_outside)
    }

    /// The vertex of these (sorted) balls if it is traced and they have one external tangent
    /// sphere only, with its event: then any point on it has label 0, and solving them again is
    /// not needed.
    pub(super) fn known_single(&self, balls: [u32; 4]) -> Option<(u32, DVec4)> {
        let id = self.index.find(balls, 0, &self.traced.vertices, &self.traced.spheres)?;
        (self.has_twin[id as usize / 64] >> (id % 64) & 1 == 0).then(|| (id, event_of(&self.traced.vertices[id as usize])))
    }

    /// The other external tangent sphere of vertex `id`'s four balls, if there is one. It is
    /// solved again rather than kept (32 bytes a vertex): the solver is a pure function of the
    /// four events, so this is the very root the vertex was created beside. Only vertices
    /// whose creating solve found two roots are solved.
    pub(super) fn twin_of(&self, id: u32, v: &Vertex) -> Option<DVec4> {
        if self.has_twin[id as usize / 64] >> (id % 64) & 1 == 0 {
            return None;
        }
        let events = v.balls.map(|b| self.scene.events[b as usize]);
        let solution = tangent::solve_or_exactly(events, true)?;
        (solution.roots.len() == 2).then(|| solution.roots[1 - self.traced.spheres[id as usize] as usize])
    }
}

/// The vertex of sphere `label` of `balls`, at the solver's root.
pub(super) fn vertex_of(balls: [u32; 4], solution: &tangent::Solution, label: u32) -> Vertex {
    let e = solution.roots[(label as usize).min(solution.roots.len() - 1)];
    Vertex { balls, center: [e.x, e.y, e.z], radius: e.w }
}

/// A vertex's event: its sphere's centre and signed radius, as the solver gave them.
pub(super) fn event_of(v: &Vertex) -> DVec4 {
    DVec4::new(v.center[0], v.center[1], v.center[2], v.radius)
}

/// Why a vertex the tracer came to was not made ([`Tracer::checked_vertex`]), and the balls
/// within rounding of its sphere.
pub(super) struct Unmade {
    pub(super) near: Vec<u32>,
    pub(super) why: &'static str,
}

/// Why a double tangent sphere is not made a vertex as it stands: the perturbation parts it
/// into two spheres or none (`parting.rs`), and an edge that the search ended there ends at
/// one of the two ([`Tracer::parted_arrival`]) or nowhere near.
pub(super) const DOUBLE_SPHERE: &str = "a double tangent sphere taken for one vertex";
pub(super) const NOT_EMPTY: &str = "a traced vertex that is not empty (lost precision far out)";

