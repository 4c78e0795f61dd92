//! Confirming the end-vertex search's first touch: by a tangent sphere of the gates and the
//! touching ball at its point. A touch the solver does not confirm (dependent events, a root at
//! infinity, a double root) is refuted and the search asked again, a bounded number of times.

use super::{first_touch_and_grazes, Hit, PassOver, Scene, NO_BALL};
use crate::edge_frame::Touch;
use crate::edge_frame::EdgeFrame;
use crate::predicates;
use glam::DVec4;
use std::cmp::Ordering;

/// The first ball ahead whose four balls with the gates really have an external tangent sphere,
/// with the quadruple (sorted) and the solver's answer. A touch the solver does not confirm (four
/// dependent events, e.g. coplanar equal balls met by rounding far along a straight edge) is
/// excluded and the search repeated, a bounded number of times.
pub(crate) fn confirmed_touch(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec4,
    gates: [u32; 3],
    exclude: &mut Vec<u32>,
    start: Option<(u32, DVec4)>,
) -> Result<Option<(Hit, [u32; 4], crate::tangent::Solution)>, crate::error::Error> {
    let found = confirmed_end(scene, frame, origin, gates, exclude, (start, (&[], &[], &[]), NO_BALL), |_| None)?;
    Ok(found.map(|(hit, quad, end)| match end {
        EndVertex::Solved(solution) => (hit, quad, solution),
        EndVertex::Known(_) => unreachable!("no vertex is known here"),
    }))
}

/// The first ball whose touch [`confirmed_touch`] confirms on the edge of `gates` through
/// `origin`, searched ahead and then, unless the edge is `closed` (it comes round), behind: for
/// a walk or a probe that meets an edge at one of its points. Where neither way finds one and
/// the gates are copies of one ball seen from within their cluster, both ways are searched
/// again in the height order ([`EdgeFrame::seen_as_cluster`]): there the frame's parameters
/// keep no digit, and three copies a few units in the last place apart were taken for a
/// vertex-less line that a ball 25 Å out cuts.
pub(crate) fn confirmed_touch_either_way(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec4,
    gates: [u32; 3],
    closed: bool,
) -> Result<Option<(Hit, [u32; 4], crate::tangent::Solution)>, crate::error::Error> {
    let seen_as_cluster = || frame.seen_as_cluster(scene.extent, crate::height_order::FarWalk::Inward);
    for mut frame in std::iter::once(frame.clone()).chain(std::iter::once_with(seen_as_cluster).flatten()) {
        for _ in 0..if closed { 1 } else { 2 } {
            let mut exclude = gates.to_vec();
            if let Some(found) = confirmed_touch(scene, &frame, origin, gates, &mut exclude, None)? {
                return Ok(Some(found));
            }
            frame.reverse();
        }
    }
    Ok(None)
}

/// How the end of an edge was confirmed: by the solver, or as a known vertex whose quadruple
/// the solver has confirmed before, with one sphere only (so the label is 0 and the solve,
/// a pure function of the same four events, would answer as it did then).
pub(crate) enum EndVertex {
    Solved(crate::tangent::Solution),
    Known(u32),
}

/// [`confirmed_touch`], with the balls passed at the origin (as [`first_touch`] takes them),
/// touches refuted before the search (by ball and parameter, [`PassOver::touches`]) and
/// `known` giving the vertex (and its event) of a quadruple (sorted) that is already traced
/// with a single tangent sphere, whose solve is then skipped.
///
/// A touch is confirmed by a tangent sphere of the four balls at its point. One that has none
/// there is refuted: four dependent events (the ball is excluded), or four balls with a common
/// tangent plane, whose quadratic has a root at infinity — met at the conic's asymptote, where
/// rounding puts the touch a hair ahead, 10¹⁶ out, while the one finite sphere the solver
/// finds is elsewhere (that touch is passed over; the ball's other one may end the edge). A
/// sphere the solver puts beyond 10⁹ extents is asked exactly whether it is that root at
/// infinity.
// Inlined into the tracer's loop: when the tracer grew elsewhere, the compiler stopped doing
// so (0.9 % more instructions on random balls, most of them copying the result out).
#[inline(always)]
pub(crate) fn confirmed_end(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec4,
    gates: [u32; 3],
    exclude: &mut Vec<u32>,
    (start, (passed, exact, refuted_before), leaving): (Option<(u32, DVec4)>, (&[u32], &[u32], &[(u32, f64)]), u32),
    known: impl Fn([u32; 4]) -> Option<(u32, DVec4)>,
) -> Result<Option<(Hit, [u32; 4], EndVertex)>, crate::error::Error> {
    let (mut refuted, mut refuted_touches, mut skip_dependent) = (0, refuted_before.to_vec(), false);
    while refuted < 8 {
        let pass_over = PassOver { passed, exact, touches: &refuted_touches, dependent: skip_dependent, leaving };
        let mut grazes = Vec::new();
        let hit = first_touch_and_grazes(scene, frame, origin.truncate(), exclude, start, pass_over, &mut grazes);
        if !grazes.is_empty() {
            if let Some(found) = grazing_arrival(scene, gates, &grazes, hit.as_ref()) {
                return Ok(Some(found));
            }
        }
        let Some(hit) = hit else { return Ok(None) };
        if !scene.near.is_empty() && is_twin_shadow_of_start(scene, &hit, origin, gates, leaving) {
            refuted_touches.push((hit.ball, hit.touch.m));
            refuted += 1;
            continue;
        }
        let mut quad = [gates[0], gates[1], gates[2], hit.ball];
        quad.sort_unstable();
        let at_infinity = || {
            let balls = quad.map(|b| scene.ball(b));
            predicates::far_sphere_is_at_infinity([&balls[0], &balls[1], &balls[2], &balls[3]])
        };
        let confirms = |root: DVec4| {
            let (touch, near) = (hit.touch.point, root.length() + scene.extent);
            let far = root.length() > predicates::FAR_ROOT_EXTENTS * scene.extent;
            predicates::sphere_confirms_touch((touch - root).length(), touch.length(), near) && !(far && at_infinity())
        };
        if let Some((id, at)) = known(quad) {
            if confirms(at) {
                return Ok(Some((hit, quad, EndVertex::Known(id))));
            }
            refuted_touches.push((hit.ball, hit.touch.m));
            refuted += 1;
            continue;
        }
        let events = quad.map(|b| scene.events[b as usize]);
        match crate::tangent::solve(events, true) {
            // A double root that parts into none is no vertex (`predicates::is_double_tangent_sphere`):
            // the ball only touches the edge there, at one or two rounded roots, each passed over.
            Some(solution) if solution.may_be_double && is_passed_double_root(scene, (gates, hit.ball), &solution) => {
                refuted_touches.push((hit.ball, hit.touch.m));
                refuted += 1;
            }
            Some(solution) if solution.roots.iter().any(|&r| confirms(r)) => {
                return Ok(Some((hit, quad, EndVertex::Solved(solution))));
            }
            // A touch at infinity: the ball's other touch can still end the edge.
            Some(solution) if !solution.roots.is_empty() => {
                refuted_touches.push((hit.ball, hit.touch.m));
                refuted += 1;
            }
            _ => {
                // Rounding lost the four balls' line, or their roots: their exact spheres may
                // still be at the touch (four equal balls coplanar and concyclic to within
                // their last bits).
                if let Some(solution) = confirmed_exactly(events, &confirms) {
                    return Ok(Some((hit, quad, EndVertex::Solved(solution))));
                }
                exclude.push(hit.ball);
                // A ball whose event is exactly dependent with the gates' (equal balls with
                // coplanar centres) can end no edge of theirs; a plane of a lattice holds many,
                // met far out where rounding lets them touch. Each is excluded for good, so they
                // do not count against the budget of other refutations, and once one is met the
                // searches of this edge pass over every other.
                let dependent = scene.events_are_dependent(quad);
                refuted += usize::from(!dependent);
                skip_dependent |= dependent;
            }
        }
    }
    Err(crate::error::Error::Degenerate { detail: "the solver refutes every ball touching an edge".into(), balls: gates.to_vec() })
}

/// Whether the tangent sphere of the gates and `ball` that `solution` found is a double root
/// that `ball` only touches under the perturbation of the radii: its gap curves up there and
/// the perturbation keeps it clear (`predicates::perturbed_side_at_double_root`),
/// so that the double sphere parts into none, and the edge passes through the point (where
/// other balls touch the sphere too, a tied ball that crosses the edge there ends it). Where
/// the perturbation parts it into two instead, the edge ends at one of them, whether or not a
/// fifth ball touches: the touch is left to the tracer, which finds which
/// (`tracer/parting.rs`). Out of line: most edges never ask.
#[cold]
#[inline(never)]
fn is_passed_double_root(scene: &Scene, (gates, ball): ([u32; 3], u32), solution: &crate::tangent::Solution) -> bool {
    if solution.roots.is_empty() {
        return false;
    }
    // Both predicates answer `None` unless the four balls have a double root.
    let (gates, ball) = (gates.map(|g| scene.ball(g)), scene.ball(ball));
    let gates = [&gates[0], &gates[1], &gates[2]];
    predicates::gap_curvature_at_double_root(gates, &ball) == Some(Ordering::Greater)
        && predicates::perturbed_side_at_double_root(gates, &ball) == Some(Ordering::Less)
}

/// The first of the grazing touches `grazes` before `hit` (or anywhere, without one) that ends
/// the edge: at a double sphere of the gates and its ball, where the ball's gap curves up and
/// the perturbation has it reach in there, so that the perturbed edge meets it where that
/// sphere parts (`tracer/parting.rs`, which finds which of the parted spheres, and, where
/// other balls touch it too, of whose). The float search cannot see such a touch: the ball's
/// quadratic has a double root there, which rounding lost. Out of line: most searches meet no
/// graze.
#[cold]
#[inline(never)]
fn grazing_arrival(scene: &Scene, gates: [u32; 3], grazes: &[(u32, Touch)], hit: Option<&Hit>) -> Option<(Hit, [u32; 4], EndVertex)> {
    let mut ahead: Vec<&(u32, Touch)> = grazes.iter().filter(|(_, t)| hit.map_or(true, |h| t.m > h.touch.m)).collect();
    ahead.sort_by(|a, b| b.1.m.total_cmp(&a.1.m));
    ahead.into_iter().find_map(|&(ball, touch)| {
        let mut quad = [gates[0], gates[1], gates[2], ball];
        quad.sort_unstable();
        // `None` unless the gates and the ball have a double tangent sphere.
        let (g, x) = (gates.map(|g| scene.ball(g)), scene.ball(ball));
        let tie = predicates::TrisectorTie::new([&g[0], &g[1], &g[2]], &x)?;
        let solution = crate::tangent::solve(quad.map(|b| scene.events[b as usize]), true).filter(|s| !s.roots.is_empty())?;
        let meets = tie.circle_ball(&x)?.meets_arriving_edge();
        meets.then_some((Hit { ball, touch }, quad, EndVertex::Solved(solution)))
    })
}

/// The exact spheres of four events rounded ([`crate::tangent::solve_exactly`]), if one of them
/// `confirms` a touch. Out of line: most edges never ask.
#[cold]
#[inline(never)]
fn confirmed_exactly(events: [DVec4; 4], confirms: &dyn Fn(DVec4) -> bool) -> Option<crate::tangent::Solution> {
    crate::tangent::solve_exactly(events).filter(|s| s.roots.iter().any(|&r| confirms(r)))
}

/// Whether `hit` is a touch of a twin of the start ball (and of no gate) at the start vertex
/// `origin` ([`predicates::is_twin_shadow_of_start`]), which the twin stays clearly outside of:
/// then it is the root of the twin's quadratic next to the start ball's own root there, behind
/// the start of an edge that leaves the start ball. The twins' own quadratic
/// ([`EdgeFrame::touches_of_twin`]) puts it behind; the frames of twin gates, searched by
/// height, can put it just ahead. (A twin of a gate too touches the edge where it crosses the
/// two's bisector, which may well be near the start.)
#[inline(never)]
pub(super) fn is_twin_shadow_of_start(scene: &Scene, hit: &Hit, origin: DVec4, gates: [u32; 3], leaving: u32) -> bool {
    let ball = hit.ball;
    if !scene.near.are_twins(leaving, ball) || gates.iter().any(|&g| scene.near.are_twins(g, ball)) {
        return false;
    }
    let (e, start) = (scene.events[ball as usize], scene.events[leaving as usize]);
    let scale = origin.truncate().length() + origin.w.abs();
    predicates::is_twin_shadow_of_start((hit.touch.point - origin).length(), (e - start).length(), scale)
        && crate::near_duplicates::twin_side(e, start, origin) == Some(Ordering::Less)
}
