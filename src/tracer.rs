//! The edge tracer: from a vertex, follow each of its four edges to the vertex that ends it.
//!
//! Slot k of a vertex is its edge whose gates are the vertex's balls without the k-th. A stack
//! holds vertices with slots still to trace; the tracer takes the highest untraced slot of the
//! top vertex and searches for the first ball ahead (`search.rs`); the end vertex is looked up
//! by its four balls and sphere label in a hash map (the paper's VIDIC), created if new — and
//! then pushed, for its three other edges.
//!
//! The paper starts from one vertex and assumes one connected edge graph. Here every part is
//! sought: walks (`discovery.rs`) from balls that have no face yet; the ends at infinity of
//! unbounded edges (hull triangles, `infinity/`), traced inward from far spheres (`far.rs`);
//! and the trisectors of neighbour triples without a traced edge, probed where they cross the
//! plane of their centres (closed conics, lines).

use crate::assemble::{assemble, Traced, VERTICES_PER_BALL};
use crate::ball::Ball;
use crate::diagram::{Diagram, Edge, Vertex, NONE};
use crate::discovery::{walk, walk_from_face, Found};
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::face_pairs::FacePairs;
use crate::grid::Grid;
use crate::flat_scene::{flatness, Flatness};
use crate::far::{emptiness_tolerance, in_plane_tangent_spheres, is_empty, vertex_emptiness};
use crate::height_order::FarWalk;
use crate::hidden::find_hidden;
use crate::infinity::{hull_triangles, HullTriangle};
use crate::minkowski::event;
use crate::missing_faces::free_unknown_pairs;
use crate::near_duplicates::NearDuplicates;
use crate::options::Options;
use crate::progress::{Reporter, Stage};
use crate::edge_frame::Touch;
use crate::search::{confirmed_end, EndVertex, Hit, Scene};
use crate::spatial_order::SpatialOrder;
use crate::tangent;
use glam::{DVec3, DVec4};
use index::VertexIndex;
use std::collections::HashMap;
use ties::TieExit;
use twins::TwinnedEdge;
use vertices::{event_of, vertex_of};

mod axis_walk;
mod flat_seeds;
mod from_infinity;
mod hull_ends;
mod index;
mod parting;
mod probes;
mod refuted_ends;
mod tie_points;
pub(crate) use tie_points::share_tie_points;
mod ties;
mod triangles;
mod twin_probes;
mod twins;
mod vertices;

/// The diagram of the `input` balls, with the stages and the work done reported to `progress`.
pub(crate) fn build(input: &[Ball], options: &Options, progress: &mut Reporter) -> Result<Diagram, Error> {
    progress.stage(Stage::Preparing, 0, 0)?;
    let centres = crate::hidden::grid_of_centres(input, options.grid_cell);
    let merged = crate::merge::merged_into(input, options.merge_within, &centres);
    let hidden_by = find_hidden(input, &centres, &merged);
    drop(centres);
    // From here on balls are numbered in space-filling-curve order, until `restore`.
    let order = SpatialOrder::of(input);
    let internal = order.balls(input);
    let balls = &internal[..];
    let visible: Vec<u32> = (0..balls.len() as u32).filter(|&i| hidden_by[order.input(i) as usize].is_none()).collect();
    // Only the few hidden balls are kept to the end, not an Option<u32> (8 bytes) for every ball.
    let is_merged = |b: u32| merged.get(b as usize).is_some_and(Option::is_some);
    let hidden: Vec<(u32, u32, bool)> = (0..input.len() as u32).filter_map(|b| Some((b, hidden_by[b as usize]?, is_merged(b)))).collect();
    drop(hidden_by);
    drop(merged);
    let (grid, extent) = grid_and_extent(balls, &visible, options.grid_cell);
    let events: Vec<DVec4> = balls.iter().map(event).collect();
    let max_radius = visible.iter().map(|&i| balls[i as usize].radius).fold(0.0, f64::max);
    let near = NearDuplicates::find(&events, &visible, extent.max(max_radius));
    let scene = Scene { events, grid, max_radius, visible, extent, near };
    // The hull triangles are all that still needs the balls themselves (the scene has their
    // events), so they are found now and the renumbered copy goes before the tracing.
    let flat = flatness(balls, &scene.visible);
    // Where the flat seeds find every edge and face, the hull is not needed (and its wrap,
    // which scans the balls for each hull triangle, is quadratic on a line or a sheet).
    let hull = match flat {
        Some(f) if f.seeds_everything() => Vec::new(),
        _ => scene.near.without_shadowed(&scene.events, hull_triangles(balls, &scene.visible)),
    };
    drop(internal);
    // The preparation's temporaries are freed; their pages would stay resident to the end.
    crate::free_memory::release();
    progress.set_visible(scene.visible.len());
    // The tracer numbers balls in the internal order; an error names them as the caller does,
    // and a refusal at copies names the merge that would build them.
    let traced = trace(&scene, flat, hull, input.len(), extent, progress)
        .map_err(|e| order.error_in_input_order(crate::merge::with_merge_hint(e, &scene, |b| order.input(b))))?;
    drop(scene);
    let traced = order.restore(traced, input);
    drop(order);
    // The scene and the tracer's index and lists are freed: what is resident from here on is
    // the records, and the output as it is made.
    crate::free_memory::release();
    Ok(assemble(input, &hidden, options.merge_within, traced))
}

/// The tracing and completing stages: every vertex, edge and face, in internal numbering.
fn trace(
    scene: &Scene,
    flat: Option<Flatness>,
    hull: Vec<HullTriangle>,
    n: usize,
    extent: f64,
    progress: &mut Reporter,
) -> Result<Traced, Error> {
    progress.stage(Stage::Tracing, 0, 0)?;
    let mut tracer = Tracer::new(scene, flat, n, extent, progress);
    if let Some(flat) = flat {
        tracer.seed_flat_scene(flat)?;
    }
    tracer.discover_from_lonely_balls(WrongTurn::GiveUp)?;
    tracer.enter(Stage::Completing)?;

    // Unbounded edges with no vertex, and components no walk reached, are found from their
    // ends at infinity; walks then catch what those new components left.
    let mut ends = hull_ends::HullEnds::new(&hull);
    for tri in hull {
        if !ends.leads_nowhere_new(&tri, &tracer.traced, &tracer.has_face) {
            tracer.discover_from_infinity(tri)?;
        }
    }
    // The stack held up to nearly one entry per vertex; its memory goes to the probes' lists.
    tracer.stack = Vec::new();
    let face_pairs = tracer.probe_untraced_triangles()?;
    tracer.discover_missing_faces(face_pairs)?;
    tracer.probe_twins_with_neighbours()?;
    tracer.discover_from_lonely_balls(WrongTurn::Refuse)?;
    // The cross-section of a flat scene, or the neighbourhoods of lines in another, walked for
    // lines the hull triangles did not lead to.
    if flat.is_some_and(|f| f.needs_plane_walk()) {
        tracer.complete_flat_plane()?;
    } else if flat.is_none() {
        tracer.complete_from_lines()?;
    }
    tracer.confirm_edgeless_faces()?;
    tracer.note_tie_points();
    tracer.enter(Stage::Assembling)?;
    // Only what the output needs stays alive while it is assembled: the index and the stack go
    // here, the scene after.
    Ok(tracer.into_traced())
}

/// The grid over the visible centres, and the scale of tolerances (twice the largest distance
/// of a visible centre from the first: an upper bound on their spread). The points array is
/// gone once the grid is built.
fn grid_and_extent(balls: &[Ball], visible: &[u32], cell: f64) -> (Grid, f64) {
    let points: Vec<(u32, DVec3)> = visible.iter().map(|&i| (i, DVec3::from_array(balls[i as usize].center))).collect();
    let extent = 2.0 * points.iter().fold(0.0f64, |m, (_, p)| m.max((*p - points[0].1).length()));
    (Grid::new(&points, cell), extent)
}

struct Tracer<'a, 'p> {
    scene: &'a Scene,
    /// Set for a scene without vertices (`flat_scene.rs`): no edge is searched along.
    flat: Option<Flatness>,
    /// The largest distance between visible centres (an upper bound): the scale of tolerances.
    extent: f64,
    traced: Traced,
    index: VertexIndex,
    /// Vertices that may have untraced slots. One entry per vertex rather than one per
    /// (vertex, slot), in the same order of work (see `run`): the stack grows to nearly as
    /// many entries as there are vertices (87 % on 1e5 random balls), and 4 bytes an entry
    /// instead of three entries of 8 is a sixth of the memory.
    stack: Vec<u32>,
    has_face: Vec<bool>,
    /// One bit per vertex: whether its four balls have a second external tangent sphere (about
    /// 5 % of vertices on random balls), so that only those are solved again for their twin.
    has_twin: Vec<u64>,
    /// The vertices whose sphere other balls touch exactly, with those balls (`ties.rs`).
    ties: HashMap<u32, Box<[u32]>>,
    /// The vertices whose sphere other balls are within rounding of but exactly outside, with
    /// those balls (`ties.rs`): on a sheet flat to within PDB rounding, the sphere of four balls
    /// 10⁴ Å out passes 10⁻²¹ Å from a fifth.
    close: HashMap<u32, Box<[u32]>>,
    /// One bit per vertex: whether it is in `ties` or `close`, so that an edge from a vertex in
    /// neither hashes nothing (random balls have a few close vertices, and two lookups for every
    /// edge cost 0.7 % of the instructions on 20,000 of them).
    has_near: Vec<u64>,
    /// One bit per vertex: whether it is one of the two spheres a double tangent sphere parts
    /// into under the perturbation (`parting.rs`), whose edges leave it as that tie says.
    has_parted: Vec<u64>,
    /// Told of each unit of work (a traced edge, a walk, a probe); it may cancel the build.
    progress: &'a mut Reporter<'p>,
    /// The balls the last end-vertex search from a vertex excluded: the vector is reused.
    spare_exclude: Vec<u32>,
}

impl<'a, 'p> Tracer<'a, 'p> {
    fn new(scene: &'a Scene, flat: Option<Flatness>, n: usize, extent: f64, progress: &'a mut Reporter<'p>) -> Self {
        let traced = Traced::with_capacity(scene.visible.len());
        let index = VertexIndex::with_capacity(VERTICES_PER_BALL * scene.visible.len(), scene.events.len());
        let (stack, has_face) = (Vec::new(), vec![false; n]);
        let (ties, close, has_near) = (HashMap::new(), HashMap::new(), Vec::new());
        let spare_exclude = Vec::with_capacity(8);
        let (has_twin, has_parted) = (Vec::new(), Vec::new());
        Tracer { scene, flat, extent, traced, index, stack, has_face, has_twin, ties, close, has_near, has_parted, progress, spare_exclude }
    }

    /// Reports the start of `stage` with the counts so far.
    fn enter(&mut self, stage: Stage) -> Result<(), Error> {
        self.progress.stage(stage, self.traced.vertices.len(), self.traced.edges.len())
    }

    /// Counts one unit of work for the progress reports (which may cancel).
    #[inline]
    fn tick(&mut self) -> Result<(), Error> {
        self.progress.tick(self.traced.vertices.len(), self.traced.edges.len())
    }

    /// The records, the rest being dropped here (a partial move would keep it to the end of
    /// `build`).
    fn into_traced(self) -> Traced {
        self.traced
    }

    /// Walks from every visible ball that has no face yet.
    fn discover_from_lonely_balls(&mut self, wrong_turn: WrongTurn) -> Result<(), Error> {
        for &b in &self.scene.visible {
            if !self.has_face[b as usize] {
                self.discover_from(b, wrong_turn)?;
                self.tick()?;
            }
        }
        Ok(())
    }

    /// Walks from the free bisector points of nearby pairs that share no traced face
    /// (`missing_faces.rs`), e.g. the two balls of a face bounded by one closed edge alone.
    fn discover_missing_faces(&mut self, mut known: FacePairs) -> Result<(), Error> {
        let free = free_unknown_pairs(self.scene, &known);
        for (a, b, y) in free {
            // An earlier walk of this loop may have traced this face already.
            known.note(&self.traced);
            if !known.contains(a, b) {
                let found = walk_from_face(self.scene, a, b, y, self.flat.is_none())?;
                self.take_found(a, found, WrongTurn::Refuse)?;
                self.tick()?;
            }
        }
        Ok(())
    }

    fn discover_from(&mut self, b: u32, wrong_turn: WrongTurn) -> Result<(), Error> {
        let found = walk(self.scene, b, self.flat.is_none())?;
        self.take_found(b, found, wrong_turn)
    }

    /// Records what a walk from ball `b` found, tracing a new component from a vertex.
    fn take_found(&mut self, b: u32, found: Found, wrong_turn: WrongTurn) -> Result<(), Error> {
        match found {
            Found::Vertex(balls, y) => {
                let Some(id) = self.vertex_at(balls, y, wrong_turn)? else { return Ok(()) };
                self.stack.push(id);
                self.run()
            }
            Found::VertexlessEdge(gates, closed) => {
                // A vertex-less edge is the whole trisector, so its points in the centres'
                // plane are empty too; a walk that reached it far out, where its searches keep
                // few digits, may have missed the ball that says otherwise. (Not asked of near
                // duplicates' edges, whose walks and checks are tuned apart: asked, 13 of 4,000
                // fuzz inputs that passed the checker were refused.)
                let ev = gates.map(|g| self.scene.events[g as usize]);
                // (Nor of collinear centres, which span no plane: there rounding makes up points.)
                let on_line = self.flat.is_some_and(|f| f.centres_collinear());
                let checked = !self.scene.near.any_twinned(&gates) && !on_line;
                if checked && !in_plane_tangent_spheres(ev).iter().all(|&y| is_empty(self.scene, &gates, y)) {
                    // In a flat scene that decides it: the trisector is all edge or none, and
                    // the walk of the cross-section finds the edges from the others. A first
                    // walk gives that way in up, as it gives up a sphere a ball reaches into,
                    // and leaves the component to the later passes (a face walk 5e15 out met
                    // a trisector of grid balls by rounding).
                    if self.flat.is_some() || wrong_turn == WrongTurn::GiveUp {
                        return Ok(());
                    }
                    return Err(degenerate("a walk's vertex-less edge that a ball reaches into", &gates));
                }
                self.record_vertexless(sorted3(gates), closed);
                Ok(())
            }
            Found::EdgelessFace(pair) => {
                // The face curves tried may have looped inside a bounded face. Before calling the
                // face edge-less, probe the trisectors of b with pairs of its neighbours found by
                // rays in many directions (a small ball between two others has a closed edge).
                if self.probe_around(b, pair[1])? {
                    return Ok(());
                }
                self.record_edgeless_face(pair[0], pair[1]);
                Ok(())
            }
            Found::Alone => Ok(()),
        }
    }

    /// Traces edges until the stack is empty. Terminates: each (vertex, slot) is traced once and
    /// there are finitely many vertices (at most two per quadruple of balls).
    ///
    /// The top vertex stays on the stack until its last slot is traced, the highest untraced
    /// slot first: the order in which a stack of (vertex, slot) entries, pushed in ascending
    /// slot order and skipped when traced, would give them, since slots only ever become traced
    /// and what a trace pushes is worked off before the vertex below it is looked at again.
    fn run(&mut self) -> Result<(), Error> {
        while let Some(&v) = self.stack.last() {
            let untraced = !self.traced.slots[v as usize] & 0xf;
            if untraced == 0 {
                self.stack.pop();
                continue;
            }
            let slot = 7 - untraced.leading_zeros() as u8;
            self.trace(v, slot)?;
            self.tick()?;
        }
        Ok(())
    }

    fn trace(&mut self, v: u32, slot: u8) -> Result<(), Error> {
        let rec = self.traced.vertices[v as usize];
        // A parted sphere's twin is the other one, which its ties decide on (`parting.rs`).
        let parted = self.is_parted(v);
        let twin = if parted { None } else { self.twin_of(v, &rec) };
        let (start, event) = (rec.balls[slot as usize], event_of(&rec));
        let gates = omit(rec.balls, slot);
        let ev = |i: u32| self.scene.events[i as usize];
        let mut frame =
            EdgeFrame::new(gates.map(ev), event).ok_or_else(|| degenerate("an edge frame at a vertex", &rec.balls))?;
        let facing = match parted {
            // The ball it leaves has a double zero there: its rate says nothing.
            true => self.parted_heading(v, slot).and_then(|heading| frame.face_along(heading)),
            false => frame.face_away_from(ev(start), || self.exact_start_rate(v, &rec, slot)),
        };
        facing.ok_or_else(|| degenerate("an edge direction at a vertex", &rec.balls))?;
        let walk = FarWalk::Leaving { start: ev(start), twin };
        frame.order_by_height_if_far(self.extent, walk);
        // The excluded balls' vector is kept between edges: one allocation fewer per edge.
        let mut exclude = std::mem::take(&mut self.spare_exclude);
        let start_ball = search_start(gates, start, twin, &mut exclude);
        let tie = match parted {
            true => Some(self.leave_parted(v, slot)?),
            false if self.has_near(v) => self.leave_tie(v, slot)?,
            false => None,
        };
        let found = match tie {
            Some(TieExit::EndsAtParted { ball, label }) => {
                self.spare_exclude = exclude;
                return self.join_parted(v, slot, gates, ball, label);
            }
            Some(TieExit::EndsAt(ball)) => Some(self.end_within_tie(gates, ball, event)?),
            tie => {
                let (passed, exact) = match tie {
                    Some(TieExit::Leaves { passed, along, searched }) => {
                        let exact = self.searched_exactly(&frame, searched);
                        exclude.extend(passed.iter().chain(&along).chain(&exact));
                        (passed, exact)
                    }
                    _ => Default::default(),
                };
                let search = |frame: &EdgeFrame, exclude: &mut Vec<u32>, refuted: &[(u32, f64)]| {
                    let known = |quad| self.known_single(quad);
                    confirmed_end(self.scene, frame, event, gates, exclude, (start_ball, (&passed, &exact, refuted), start), known)
                };
                match search(&frame, &mut exclude, &[])? {
                    None => end_seen_as_cluster(&frame, self.extent, walk, &mut exclude, |f, e| search(f, e, &[]))?.map(|(seen_far, found)| {
                        frame = seen_far;
                        found
                    }),
                    Some(found) => Some(self.end_before_refuted_touch(found, start, &frame, &mut exclude, search)?),
                }
            }
        };
        self.spare_exclude = exclude;
        let found = match twin {
            Some(twin) => {
                let edge = TwinnedEdge { vertex: v, gates, start, event, twin };
                self.agree_with_twin(found, &mut frame, &edge)?
            }
            None => found,
        };
        let Some((hit, quad, end)) = found else {
            if parted {
                if let Some((ball, label)) = self.parted_round_trip(v, slot)? {
                    self.traced.round_trips.push(self.traced.edges.len() as u32);
                    return self.join_parted(v, slot, gates, ball, label);
                }
            }
            self.traced.slots[v as usize] |= 1 << slot;
            self.traced.edges.push(Edge { gates, start: v, end: NONE });
            return Ok(());
        };
        let end = match end {
            EndVertex::Known(w) => (hit.ball, quad, (w, false)),
            EndVertex::Solved(solution) => match self.checked_vertex(quad, hit.touch.point, solution) {
                Ok(made) => (hit.ball, quad, made),
                Err(unmade) => self.end_instead(gates, &hit, &frame, quad, unmade)?,
            },
        };
        self.join(v, slot, gates, end)
    }

    /// The end of an edge whose search found the vertex of `quad`, of the gates and the hit
    /// ball, when that vertex fails its check: a parted sphere the edge arrives at
    /// ([`Tracer::parted_arrival`]), or else the vertex beside it ([`Tracer::end_beside`]).
    /// Out of line: nearly every found vertex passes.
    #[cold]
    #[inline(never)]
    fn end_instead(&mut self, gates: [u32; 3], hit: &Hit, frame: &EdgeFrame, quad: [u32; 4], unmade: vertices::Unmade) -> Result<Joined, Error> {
        match self.parted_arrival(gates, hit, frame, &unmade)? {
            Some(end) => Ok(end),
            None => self.end_beside(gates, hit, quad, unmade),
        }
    }

    /// Records the edge in `slot` of vertex `v`, of `gates`, that ends at the parted sphere
    /// `label` of the gates and `ball` (`parting.rs`), made if it is new. Out of line: only
    /// ties with double spheres ask.
    #[cold]
    #[inline(never)]
    fn join_parted(&mut self, v: u32, slot: u8, gates: [u32; 3], ball: u32, label: u32) -> Result<(), Error> {
        let quad = sorted4([gates[0], gates[1], gates[2], ball]);
        let made = self.parted_vertex(quad, label).map_err(|unmade| degenerate(unmade.why, &quad))?;
        self.join(v, slot, gates, (ball, quad, made))
    }

    /// Records the edge in `slot` of vertex `v`, of `gates`, ending at vertex w of `quad` where
    /// it arrives through `hit_ball` (`created`: w is new, and its edges are to be traced).
    #[inline(always)]
    fn join(&mut self, v: u32, slot: u8, gates: [u32; 3], (hit_ball, quad, (w, created)): Joined) -> Result<(), Error> {
        let w_slot = quad.iter().position(|&b| b == hit_ball).unwrap() as u8;
        let arrival_traced = self.traced.slots[w as usize] >> w_slot & 1 != 0;
        if (w == v && w_slot == slot) || arrival_traced {
            return Err(degenerate("an edge that ends at an already traced edge", &quad));
        }
        self.traced.slots[w as usize] |= 1 << w_slot;
        self.traced.slots[v as usize] |= 1 << slot;
        self.traced.edges.push(Edge { gates, start: v, end: w });
        if created {
            self.stack.push(w);
        }
        Ok(())
    }

    /// The end of an edge that ends within the tie at its start `y`, at tied ball `ball`
    /// ([`TieExit::EndsAt`]): the vertex of the gates and that ball at the same point.
    fn end_within_tie(&self, gates: [u32; 3], ball: u32, y: DVec4) -> Result<End, Error> {
        let quad = sorted4([gates[0], gates[1], gates[2], ball]);
        let solution = tangent::solve_or_exactly(quad.map(|b| self.scene.events[b as usize]), true)
            .filter(|s| !s.roots.is_empty())
            .ok_or_else(|| degenerate("a vertex within a tie", &quad))?;
        let touch = Touch { m: f64::INFINITY, point: y };
        Ok((Hit { ball, touch }, quad, EndVertex::Solved(solution)))
    }

    /// The exact sign of the rate of vertex `v`'s ball in `slot` along the tangent of the edge of
    /// its other balls there ([`crate::predicates::start_rate_sign`]), for
    /// [`EdgeFrame::face_away_from`].
    fn exact_start_rate(&self, v: u32, rec: &Vertex, slot: u8) -> Option<std::cmp::Ordering> {
        let gates = omit(rec.balls, slot);
        let own = rec.balls.map(|b| self.scene.ball(b));
        let order = [gates[0], gates[1], gates[2], rec.balls[slot as usize]].map(|b| self.scene.ball(b));
        let sphere = u32::from(self.traced.spheres[v as usize]);
        crate::predicates::start_rate_sign([&own[0], &own[1], &own[2], &own[3]], sphere, [&order[0], &order[1], &order[2], &order[3]])
    }

}

/// What a walk from a ball does when it ends at a sphere a ball reaches into: a turn taken
/// wrongly below the resolution of the frame far out, where a walk can go (a face running to
/// infinity, with a ball tangent to its far spheres in the limit: four balls with a common
/// tangent plane). The first walks give such a way in up, as the hull triangles and the probes
/// of twins do: every later pass can still enter the component. The last walks, and the other
/// probes where no vertex lies beside the sphere, refuse the input.
#[derive(Clone, Copy, PartialEq, Eq)]
enum WrongTurn {
    GiveUp,
    Refuse,
}

/// The balls an end-vertex search from a vertex leaves out, and the start ball as a candidate:
/// the start ball can end the edge only at `twin`, the other tangent sphere of the same four
/// balls, taken from the solver (the frame's own second root of the start ball is unreliable
/// at far vertices of flat quadruples, where it lands near the start); without one, it is left
/// out. The excluded balls are put in `exclude`, emptied first.
fn search_start(gates: [u32; 3], start: u32, twin: Option<DVec4>, exclude: &mut Vec<u32>) -> Option<(u32, DVec4)> {
    exclude.clear();
    exclude.extend_from_slice(&gates);
    if twin.is_none() {
        exclude.push(start);
    }
    twin.map(|twin| (start, twin))
}

/// An edge's end as [`confirmed_end`] finds it: the first touch, its quadruple and vertex.
type End = (Hit, [u32; 4], EndVertex);

/// An edge's end vertex as the tracer joins it: the ball the edge arrives through, the
/// vertex's quadruple, and the vertex with whether it is new.
type Joined = (u32, [u32; 4], (u32, bool));

/// Where the search on `frame` found no end and its gates are copies of one ball seen from
/// within their cluster, the end that `search` finds on the frame in the height order
/// ([`EdgeFrame::order_by_height_as_cluster`]), with that frame: from the copies' own vertex,
/// an edge of three of them went to infinity past the vertex of the three and a ball 25 Å out,
/// whose edge then came back to a traced slot (four copies and a ball).
fn end_seen_as_cluster<S>(frame: &EdgeFrame, extent: f64, walk: FarWalk, exclude: &mut Vec<u32>, search: S) -> Result<Option<(EdgeFrame, End)>, Error>
where
    S: Fn(&EdgeFrame, &mut Vec<u32>) -> Result<Option<End>, Error>,
{
    let Some(seen_far) = frame.seen_as_cluster(extent, walk) else { return Ok(None) };
    Ok(search(&seen_far, exclude)?.map(|found| (seen_far, found)))
}

fn omit(balls: [u32; 4], slot: u8) -> [u32; 3] {
    let mut out = [0; 3];
    let mut j = 0;
    for (k, &b) in balls.iter().enumerate() {
        if k != slot as usize {
            out[j] = b;
            j += 1;
        }
    }
    out
}

fn sorted4(mut b: [u32; 4]) -> [u32; 4] {
    b.sort_unstable();
    b
}

fn sorted3(mut b: [u32; 3]) -> [u32; 3] {
    b.sort_unstable();
    b
}

fn degenerate(what: &str, balls: &[u32]) -> Error {
    Error::Degenerate { detail: format!("{what} is degenerate"), balls: balls.to_vec() }
}

