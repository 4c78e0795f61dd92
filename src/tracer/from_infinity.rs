//! The tracer's ways in from infinity: the edge of each hull triangle, followed inward from a
//! far empty sphere on it, to a vertex of a component not yet traced, or else recorded as a
//! vertex-less unbounded edge when nothing touches it.

use super::{degenerate, Tracer};
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::far::{far_point, far_point_from, in_plane_tangent_spheres, is_empty, vertex_emptiness};
use crate::height_order::FarWalk;
use crate::infinity::HullTriangle;
use crate::search::confirmed_touch;
use crate::tangent;
use glam::DVec4;

/// How many times a hull triangle's far sphere may be taken twice as far out when the vertex
/// found inward from it is not empty ([`Tracer::enter_from_far`]).
const FAR_RETRIES: u32 = 8;

impl Tracer<'_, '_> {
    /// Traces the edge of a hull triangle inward from a far empty sphere on it: to a vertex
    /// (new: its component is traced; known: nothing to do, that end is a traced ray) or, when
    /// nothing touches, a vertex-less unbounded edge.
    pub(super) fn discover_from_infinity(&mut self, tri: HullTriangle) -> Result<(), Error> {
        self.tick()?;
        let gates = tri.balls;
        if self.traced.vertexless.contains_key(&gates) {
            return Ok(());
        }
        // A flat scene's edge is a whole trisector, present when it is empty where it crosses
        // the centres' plane: no far sphere is needed.
        if self.flat.is_some() {
            return self.probe_trisector(gates);
        }
        let no_far_sphere = || degenerate("no empty far sphere on a hull triangle", &gates);
        let Some(mut y) = far_point(self.scene, gates, tri.normal, self.extent) else {
            // Three balls with no trisector at all have no edge to enter (a triangle the wrap
            // takes where their events' plane is tangent to the light cone: balls on a 0.5 grid
            // with radii 2, 1 and 1.5, whose sphere family has no real member of radius above -3).
            if self.has_no_trisector(gates) {
                return Ok(());
            }
            // (The twins' triangle has a far sphere, so this goes no deeper.)
            return match self.twins_hull_triangle(tri) {
                Some(twins) => self.discover_from_infinity(twins),
                None => Err(no_far_sphere()),
            };
        };
        for _ in 0..FAR_RETRIES {
            if self.enter_from_far(tri, y, true)? {
                return Ok(());
            }
            y = far_point_from(self.scene, gates, tri.normal, 2.0 * y.w).ok_or_else(no_far_sphere)?;
        }
        self.enter_from_far(tri, y, false).map(|_| ())
    }

    /// The triangle beside `tri` that a cluster of near duplicates makes the hull's, when no far
    /// sphere on `tri` is empty: `tri` with a gate replaced by a twin of it, on whose far sphere
    /// nothing reaches in. The wrap cannot tell which copies of a cluster a hull plane touches
    /// (they differ by 1e-12 in front of it), and `NearDuplicates::without_shadowed`, which
    /// replaces shadowed copies, keeps the old normal, while the tangent planes of the copies
    /// with a far ball turn about the line to it by the angles between their offsets: three
    /// copies offset by 1e-12 along y and along z had one triangle that the third copy reaches
    /// in front of at every radius. Where the triangle holds balls of two clusters, the right
    /// one may differ from it in a copy of each: one gate replaced is tried first, then two. A
    /// way in only (`tied`); `None` when no such twin is found.
    pub(super) fn twins_hull_triangle(&self, tri: HullTriangle) -> Option<HullTriangle> {
        let gates = tri.balls;
        let near = &self.scene.near;
        let replaced = gates.iter().flat_map(|&j| near.twins_of(j).iter().map(move |&k| (j, k)));
        let replaced: Vec<(u32, u32)> = replaced.filter(|&(_, k)| !gates.contains(&k)).collect();
        let with_far_point = |balls: [u32; 3]| {
            let twins = HullTriangle { balls, normal: tri.normal, tied: true };
            far_point(self.scene, balls, tri.normal, self.extent).map(|_| twins)
        };
        let one = replaced.iter().map(|&(j, k)| crate::near_duplicates::with_ball_replaced(tri, j, k).balls);
        let two = replaced.iter().enumerate().flat_map(|(i, &(j, k))| {
            replaced[i + 1..].iter().filter(move |&&(l, m)| l != j && m != k).map(move |&(l, m)| {
                crate::near_duplicates::with_ball_replaced(crate::near_duplicates::with_ball_replaced(tri, j, k), l, m).balls
            })
        });
        one.chain(two).find_map(with_far_point)
    }

    /// Whether the three balls have no trisector, no point equidistant from them, decided
    /// exactly ([`crate::predicates::vertexless_trisector`]: every branch crosses the centres'
    /// plane, and none has a valid point there).
    pub(super) fn has_no_trisector(&self, gates: [u32; 3]) -> bool {
        let balls = gates.map(|g| self.scene.ball(g));
        crate::predicates::vertexless_trisector([&balls[0], &balls[1], &balls[2]]).is_some_and(|(exists, _)| !exists)
    }

    /// [`Tracer::discover_from_infinity`] from the far sphere `y`. With `may_retry`, a vertex
    /// the inward search comes to that is not empty is left alone (false): the far sphere is
    /// empty only to within its tolerance, 1e-12 of its radius, and a ball whose vertex with the
    /// gates lies a little farther out reaches into it by less than that. The search, which
    /// starts at the far sphere, cannot meet that ball's touch behind it, and the vertex it
    /// finds lies inside that ball (a random cube of 10⁵ balls at 1e-6 Å precision: a vertex
    /// of radius 3.384e6 beyond a far sphere of 3.352e6). A sphere farther out is beyond it.
    pub(super) fn enter_from_far(&mut self, tri: HullTriangle, y: DVec4, may_retry: bool) -> Result<bool, Error> {
        let gates = tri.balls;
        let ev = gates.map(|g| self.scene.events[g as usize]);
        let mut frame = EdgeFrame::new(ev, y).ok_or_else(|| degenerate("an edge frame far out", &gates))?;
        if frame.radius_rate() > 0.0 {
            frame.reverse();
        }
        frame.order_by_height_if_far(self.extent, FarWalk::Inward);
        let mut exclude = gates.to_vec();
        // A triangle of a ball with a twin may be the twin's, where the two tie at the normal
        // (equal copies moved along it): a way in only, as a tied one.
        let way_in_only = tri.tied || self.scene.near.any_twinned(&gates);
        match confirmed_touch(self.scene, &frame, y, gates, &mut exclude, None)? {
            Some((hit, quad, solution)) if way_in_only => self.try_component_at(quad, hit.touch.point, solution)?,
            Some((hit, quad, solution)) => {
                let emptiness = vertex_emptiness(self.scene, &quad, solution.root_near(hit.touch.point), self.extent);
                if may_retry && !emptiness.0 {
                    return Ok(false);
                }
                self.trace_component_with(quad, hit.touch.point, solution, emptiness)?
            }
            // The triangle of a tied plane is the wrap's choice among the tied balls; an edge of
            // those three need not exist at all, so finding nothing says nothing. One with a
            // twin may be the twin's too, but its vertex-less line is recorded only where its
            // in-plane sphere is empty, which the twins' exact offsets decide: skipping it lost
            // the line of a ball, a small one and a copy pair's ball whenever the wrap chose
            // that copy (the pair's face went missing, session 18).
            None if tri.tied => {}
            None => self.vertexless_beyond(gates, frame, y)?,
        }
        Ok(true)
    }

    /// The branch of a hull triangle's edge that nothing touches inward from the far sphere `y`
    /// (its frame facing inward): vertex-less if nothing touches it outward either. The far
    /// sphere is only a few scene sizes out, and the vertices of four balls with a common
    /// tangent plane can lie farther (fuzz case `grid05_vertexless_line_beside_two_far_vertices`,
    /// t = 105 and 190 against 36): then the edge is traced from the first of them. A vertex-less
    /// edge is empty everywhere, the points where it crosses the centres' plane included; a far
    /// sphere that passed only because the intrusion of a ball fades like 1/t at large radii
    /// (exactly flat, equal balls) fails there, and is no edge.
    pub(super) fn vertexless_beyond(&mut self, gates: [u32; 3], mut frame: EdgeFrame, y: DVec4) -> Result<(), Error> {
        frame.reverse();
        let mut exclude = gates.to_vec();
        if let Some((hit, quad, solution)) = confirmed_touch(self.scene, &frame, y, gates, &mut exclude, None)? {
            return self.trace_component_at(quad, hit.touch.point, solution);
        }
        let ev = gates.map(|g| self.scene.events[g as usize]);
        if in_plane_tangent_spheres(ev).iter().all(|&p| is_empty(self.scene, &gates, p)) {
            self.record_vertexless(gates, false);
        }
        Ok(())
    }

    /// [`Tracer::trace_component_at`] for a vertex found from a tied hull triangle: where every
    /// tied ball is nearly tangent to the far spheres, the inward search can stop at a sphere
    /// that is not empty, and then this way in is given up (the component is entered
    /// elsewhere: from its balls' walks, or from another triangle).
    pub(super) fn try_component_at(&mut self, quad: [u32; 4], y: DVec4, solution: tangent::Solution) -> Result<(), Error> {
        let at = solution.root_near(y);
        if !vertex_emptiness(self.scene, &quad, at, self.extent).0 {
            return Ok(());
        }
        self.trace_component_at(quad, y, solution)
    }

    /// Traces the component of a vertex found by a probe or from infinity, if it is new (a known
    /// vertex means its component, this edge included, is traced already).
    ///
    /// A sphere that a ball within rounding of it is exactly inside is no vertex: the search
    /// that came upon it took a wrong turn below its resolution. That way in is given up, the
    /// component entered elsewhere. (On nearly flat sheets — a rotated graphene-like sheet at
    /// PDB precision — the spheres found from hull triangles are 10⁵ times the sheet's size.)
    pub(super) fn trace_component_at(&mut self, quad: [u32; 4], y: DVec4, solution: tangent::Solution) -> Result<(), Error> {
        let emptiness = vertex_emptiness(self.scene, &quad, solution.root_near(y), self.extent);
        self.trace_component_with(quad, y, solution, emptiness)
    }

    /// [`Tracer::trace_component_at`] given the emptiness of the sphere (`vertex_emptiness` at
    /// the root nearest `y`).
    pub(super) fn trace_component_with(
        &mut self,
        quad: [u32; 4],
        y: DVec4,
        solution: tangent::Solution,
        emptiness: (bool, Vec<u32>),
    ) -> Result<(), Error> {
        if emptiness.0 && self.reaches_in_exactly(quad, solution.label_of(y), &emptiness.1) {
            return Ok(());
        }
        let (id, created) = self.entry_vertex_with(quad, y, solution, emptiness)?;
        if created {
            self.stack.push(id);
            self.run()?;
        }
        Ok(())
    }
}
