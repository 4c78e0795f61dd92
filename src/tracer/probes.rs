//! The vertex-less parts of the diagram: trisectors of neighbour triples probed where they
//! cross the plane of their centres (closed conics around a small ball, lines), and the
//! records of vertex-less edges, whose existence and closedness are decided exactly.

use super::{sorted3, triangles, Tracer, WrongTurn};
use crate::ray_hits::first_along;
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::face_pairs::FacePairs;
use crate::far::{emptiness_and_near_touches, emptiness_tolerance, in_plane_tangent_spheres, is_empty};
use crate::predicates;
use crate::search::confirmed_touch_either_way;
use glam::{DVec3, DVec4};

impl Tracer<'_, '_> {
    /// Three balls that are pairwise neighbours but share no traced edge may still carry a
    /// vertex-less edge (a closed conic around a small ball, or a line), or an untraced component:
    /// their trisector is probed where it crosses the plane of their centres.
    ///
    /// Returns the face pairs known then, for the missing-faces pass: made from the larger
    /// neighbours that the search for the triangles lists anyway, and the probes' finds.
    pub(super) fn probe_untraced_triangles(&mut self) -> Result<FacePairs, Error> {
        let n = self.has_face.len();
        let (candidates, larger) = triangles::untraced_triangles(n, &self.traced);
        let edges_listed = self.traced.edges.len();
        for gates in candidates {
            self.probe_trisector(gates)?;
        }
        Ok(FacePairs::new(n, larger, edges_listed, &self.traced))
    }

    /// Probes the trisectors of `b` with every pair of candidate neighbours: those met by rays
    /// from its centre along the 26 grid directions, `known`, the balls within reach of it
    /// (centres closer than both radii plus twice the largest), and the balls that share a
    /// traced edge with b or `known`. True when one carried an edge.
    ///
    /// The last matter for near duplicates: when `known` is b's twin, every ray but those in
    /// b's thin cone meets the twin, and the balls that cut the face may be far off; the
    /// twin's own neighbours are where the face's edges are.
    pub(super) fn probe_around(&mut self, b: u32, known: u32) -> Result<bool, Error> {
        let mut met = vec![known];
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let d = DVec3::new(dx as f64, dy as f64, dz as f64);
                    if d == DVec3::ZERO {
                        continue;
                    }
                    if let Some((k, _)) = first_along(self.scene, b, d.normalize()) {
                        met.push(k);
                    }
                }
            }
        }
        met.extend(self.scene.balls_near(b));
        met.extend(self.traced_neighbours([b, known]));
        met.retain(|&k| k != b);
        met.sort_unstable();
        met.dedup();
        let before = (self.traced.edges.len(), self.traced.vertexless.len());
        for (i, &x) in met.iter().enumerate() {
            for &y in &met[i + 1..] {
                self.probe_trisector(sorted3([b, x, y]))?;
            }
        }
        Ok((self.traced.edges.len(), self.traced.vertexless.len()) != before)
    }

    /// Refuses the faces recorded as edge-less that no traced edge bounds after all, if a ball
    /// is closer than both of their balls far out on their sheet: such a face has an unbounded
    /// edge, and the walk that called it edge-less lost digits (near duplicates' sheets can be
    /// needles of half a degree). One scan of the edges, and of the balls per such face, as
    /// `probe_around` made for it.
    pub(super) fn confirm_edgeless_faces(&self) -> Result<(), Error> {
        // Balls with collinear events have no edge at all, and their faces are exactly those
        // of neighbours along the line (`flat_seeds.rs`), nothing to confirm.
        let mut uncovered = self.traced.edgeless_faces.clone();
        if uncovered.is_empty() || self.flat.is_some_and(|f| f.events_collinear) {
            return Ok(());
        }
        let with_vertices = self.traced.edges.iter().map(|e| e.gates);
        for g in with_vertices.chain(self.traced.vertexless.keys().copied()) {
            for (x, y) in [(g[0], g[1]), (g[0], g[2]), (g[1], g[2])] {
                uncovered.remove(&[x.min(y), x.max(y)]);
            }
        }
        for [a, b] in uncovered {
            let (ball_a, ball_b) = (self.scene.ball(a), self.scene.ball(b));
            let mut others = self.scene.visible.iter().copied().filter(|&k| k != a && k != b);
            if let Some(k) = others.find(|&k| predicates::beats_pair_at_infinity(&ball_a, &ball_b, &self.scene.ball(k))) {
                return Err(super::degenerate("an edge-less face that a ball cuts far out", &[a, b, k]));
            }
        }
        Ok(())
    }

    /// The balls that share a traced edge (with or without vertices) with one of `balls`. A
    /// scan of every edge, made only for faces about to be called edge-less, which are rare.
    fn traced_neighbours(&self, balls: [u32; 2]) -> Vec<u32> {
        let with_vertices = self.traced.edges.iter().map(|e| e.gates);
        let vertexless = self.traced.vertexless.keys().copied();
        let sharing = with_vertices.chain(vertexless).filter(|g| g.iter().any(|x| balls.contains(x)));
        sharing.flatten().filter(|k| !balls.contains(k)).collect()
    }

    /// Probes the trisector of `gates` (sorted) where it crosses the plane of their centres: an
    /// empty sphere there is on an edge, traced to its vertices or recorded as vertex-less. In a
    /// flat scene it is vertex-less without a search (`flat_scene.rs`).
    pub(super) fn probe_trisector(&mut self, gates: [u32; 3]) -> Result<(), Error> {
        self.probe_trisector_with(gates, WrongTurn::Refuse)
    }

    /// [`Tracer::probe_trisector`]; with [`WrongTurn::GiveUp`], a probe whose search ends at a
    /// sphere a ball reaches into, with no vertex beside it, is given up rather than refused.
    pub(super) fn probe_trisector_with(&mut self, gates: [u32; 3], wrong_turn: WrongTurn) -> Result<(), Error> {
        self.tick()?;
        // Collinear centres span no plane, and the points rounding makes up for one are no probe.
        if self.flat.is_some_and(|f| f.centres_collinear()) {
            return Ok(());
        }
        let ev = gates.map(|g| self.scene.events[g as usize]);
        for y in in_plane_tangent_spheres(ev) {
            if self.traced.vertexless.contains_key(&gates) || !is_empty(self.scene, &gates, y) {
                continue;
            }
            let Some(frame) = EdgeFrame::new(ev, y) else {
                self.record_circle_below_rounding(gates, ev, y);
                continue;
            };
            if self.flat.is_some() {
                self.record_vertexless(gates, frame.is_closed());
                continue;
            }
            if let Some((hit, quad, solution)) = confirmed_touch_either_way(self.scene, &frame, y, gates, frame.is_closed())? {
                let at = solution.root_near(hit.touch.point);
                let emptiness = super::vertex_emptiness(self.scene, &quad, at, self.extent);
                if !emptiness.0 && (self.entered_beside_probe(gates, y)? || wrong_turn == WrongTurn::GiveUp) {
                    return Ok(());
                }
                return self.trace_component_with(quad, hit.touch.point, solution, emptiness);
            }
            self.record_vertexless(gates, frame.is_closed());
        }
        Ok(())
    }

    /// The trisector of gates with collinear centres whose edge frame at the probe point `y`
    /// has no digits left: a circle about their axis so small that all of it lies within the
    /// emptiness tolerance of `y` (copies of one ball moved along one axis and in radius by
    /// 1e-12, whose circle, 1e-16 across, lies around a copy the other two nearly contain).
    /// Every sphere of the circle has y's radius, and its centre is within `spread` of y's,
    /// so a ball farther than that from y's sphere (with a margin for the rounding of y and of
    /// the gap) touches none of them: a fourth copy of the ball 4e-12 away does not, nor does a
    /// ball beyond the tolerance, twice the spread. When every ball is clear so, the circle is a
    /// vertex-less closed edge, if it exists exactly (`Tracer::record_vertexless`). Otherwise it
    /// is left, as before, to the checks that refuse what is not traced.
    fn record_circle_below_rounding(&mut self, gates: [u32; 3], ev: [DVec4; 3], y: DVec4) {
        let balls = gates.map(|g| self.scene.ball(g));
        if !predicates::three_centres_are_collinear([&balls[0], &balls[1], &balls[2]]) {
            return;
        }
        // Every point of the circle is y.w + r_i from gate i's centre, as y is, to rounding.
        let spread = ev.iter().map(|e| (y.w - e.w).abs() + (y.truncate() - e.truncate()).length()).fold(f64::INFINITY, f64::min);
        let tolerance = emptiness_tolerance(y, self.extent);
        if !(2.0 * spread < tolerance) {
            return;
        }
        let (empty, near) = emptiness_and_near_touches(self.scene, &gates, y, tolerance);
        let clear = |k: &u32| {
            let e = self.scene.events[*k as usize];
            let gap = (y.truncate() - e.truncate()).length() + e.w - y.w;
            let rounding = 8.0 * f64::EPSILON * (y.truncate().length() + e.truncate().length() + y.w.abs() + e.w.abs());
            gap > spread + rounding
        };
        if empty && near.iter().all(clear) {
            self.record_vertexless(gates, true);
        }
    }

    /// Where the search from a probe point `y` of the trisector of `gates` ended at a sphere a
    /// ball reaches into: when a ball touches `y` to within rounding and its vertex with the
    /// gates lies within rounding of `y`, the component is entered there instead
    /// (`Tracer::trace_component_at`, which settles ties exactly), and true comes back. The
    /// search passes over touches at its origin: on a jittered lattice block, whose cube
    /// corners are five-ball ties to within 10⁻¹⁵ Å, a probe point at a corner was searched
    /// from, past the corner's vertex, to a sphere a ball reaches 2.3 Å into. (The probe point
    /// is empty to within 1e-12, so the balls within rounding of it are all there are.)
    // Out of line and cold: none of the probes of 20,000 random balls comes here.
    #[cold]
    #[inline(never)]
    fn entered_beside_probe(&mut self, gates: [u32; 3], y: DVec4) -> Result<bool, Error> {
        let (_, near) = super::vertex_emptiness(self.scene, &gates, y, self.extent);
        let Some((quad, solution, at)) = near.into_iter().find_map(|k| self.vertex_beside(gates, k, y)) else { return Ok(false) };
        self.trace_component_at(quad, at, solution)?;
        Ok(true)
    }

    /// Records a vertex-less edge (once per gate triple) and marks its gates as having faces.
    ///
    /// Whether the edge exists and is closed is decided exactly where the centres span a plane
    /// (`exact_trisector.rs`): every branch of a trisector crosses that plane, so one without a
    /// valid point there is no edge, however the floating-point walk came upon it (nearly
    /// internally tangent copies of one ball do that); the form's sign says closed or not.
    /// Equal balls around one line tie along all of it: under the perturbation some of their
    /// triples keep an edge there (`ties.rs`), and all of those are recorded at once.
    pub(super) fn record_vertexless(&mut self, gates: [u32; 3], closed: bool) {
        let Some(closed) = self.closed_if_edge(gates, closed) else { return };
        let along = self.tied_along(gates);
        let mut tie: Vec<u32> = along.into_iter().chain(gates).collect();
        tie.sort_unstable();
        // Copies moved along one axis are dependent too, but theirs is not the geometry of balls
        // around a line: the near-duplicate handling stays in charge of them.
        if tie.len() > 3 && !self.scene.near.any_twins_among(&tie) {
            for triple in self.edges_of_line_tie(&tie) {
                if let Some(closed) = self.closed_if_edge(triple, false) {
                    self.insert_vertexless(triple, closed);
                }
            }
            return;
        }
        self.insert_vertexless(gates, closed);
    }

    /// Whether the trisector of `gates` is closed, from its exact shape (`closed` where that is
    /// not decided: collinear centres); `None` when it has no valid point, so no edge.
    fn closed_if_edge(&self, gates: [u32; 3], closed: bool) -> Option<bool> {
        match self.exact_shape(gates) {
            Some((false, _)) => None,
            Some((true, exactly_closed)) => Some(exactly_closed),
            None => Some(closed),
        }
    }

    /// Records the face of a and b as edge-less and marks both as having faces.
    pub(super) fn record_edgeless_face(&mut self, a: u32, b: u32) {
        self.traced.edgeless_faces.insert([a.min(b), a.max(b)]);
        self.has_face[a as usize] = true;
        self.has_face[b as usize] = true;
    }

    /// Records the vertex-less edge of `gates` (once per gate triple) and marks its gates as
    /// having faces.
    fn insert_vertexless(&mut self, gates: [u32; 3], closed: bool) {
        if self.traced.vertexless.insert(gates, closed).is_none() {
            gates.iter().for_each(|&g| self.has_face[g as usize] = true);
        }
    }

    /// Whether the trisector of `gates` exists as a vertex-less edge, and is closed
    /// ([`predicates::vertexless_trisector`]).
    fn exact_shape(&self, gates: [u32; 3]) -> Option<(bool, bool)> {
        let balls = gates.map(|g| self.scene.ball(g));
        predicates::vertexless_trisector([&balls[0], &balls[1], &balls[2]])
    }
}
