//! The output model: vertices, edges, faces and per-ball regions, with their topology.
//!
//! Indices of balls are input positions. Vertex, edge and face indices refer to the arrays of
//! one [`Diagram`]. [`NONE`] marks a missing index (an edge end at infinity, a ball not hidden).

use crate::ball::Ball;
use crate::error::Error;
use crate::flat::Flat;
use crate::options::Options;
use crate::progress::{Flow, Progress, Reporter};

/// Marks an absent index.
pub const NONE: u32 = u32::MAX;

/// A Voronoi vertex: the centre of an empty sphere tangent to four balls.
///
/// `#[repr(C)]`, like [`Edge`] and [`Face`]: the C API hands out these arrays themselves, so
/// their layout is that of `evd_vertex` (checked at compile time in `ffi/layout.rs`).
///
/// Four balls can have two empty tangent spheres, and then both are vertices; which one a
/// vertex is, its sphere label, is [`Diagram::vertex_sphere`]. It is kept apart, a byte a
/// vertex: as a field it was 4 bytes and 4 of padding, 8 of a vertex's 56 (45 bytes per ball).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Vertex {
    /// The four balls, ascending input indices.
    pub balls: [u32; 4],
    /// Centre of the tangent sphere.
    pub center: [f64; 3],
    /// Signed radius of the tangent sphere: the distance from `center` to each of the four balls.
    /// Negative where the four balls overlap deeply.
    pub radius: f64,
}

/// The shape of an edge's point set between its ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum EdgeKind {
    /// From `start` to `end`, both vertices.
    Segment = 0,
    /// From `start` to infinity (`end` is [`NONE`]).
    Ray = 1,
    /// No vertex; unbounded at both ends.
    Line = 2,
    /// No vertex; a closed conic (circle or ellipse).
    Closed = 3,
}

/// A Voronoi edge: points equidistant from three gate balls.
///
/// Its [`EdgeKind`] is [`Diagram::edge_kind`]: its ends tell a segment from a ray from an edge
/// without vertices, and the diagram lists which of those are closed. (A kind field took 4 of
/// an edge's 24 bytes, 52 bytes per ball.)
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Edge {
    /// The three gate balls, ascending input indices.
    pub gates: [u32; 3],
    /// Start vertex, or [`NONE`] for edges without vertices.
    pub start: u32,
    /// End vertex, or [`NONE`] when the edge runs to infinity or has no vertex.
    pub end: u32,
}

/// A Voronoi face: the part of the bisector sheet of two balls that is closer to them than to
/// any other ball. Its edges are [`Diagram::face_edges`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Face {
    /// The two balls, ascending input indices.
    pub balls: [u32; 2],
}

/// What the diagram says about one input ball.
///
/// `#[repr(C)]` with the layout of `evd_ball_info`, like the arrays above: the C API lends
/// this array too, where a converted copy cost 16 bytes per ball at the build's peak. The
/// faces of the ball's region are [`Diagram::ball_faces`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct BallInfo {
    /// [`BallInfo::HIDDEN`] and [`BallInfo::BOUNDED`], as bits.
    pub(crate) flags: u32,
    /// A ball that contains this one, or [`NONE`].
    pub hidden_by: u32,
}

impl BallInfo {
    /// The flag bit of a hidden ball (see [`BallInfo::hidden`]).
    pub const HIDDEN: u32 = 1;
    /// The flag bit of a bounded region (see [`BallInfo::bounded`]).
    pub const BOUNDED: u32 = 2;
    /// The flag bit of a merged ball (see [`BallInfo::merged`]).
    pub const MERGED: u32 = 4;

    /// A ball's record: hidden when `hidden_by` names a ball that contains it, or (`merged`)
    /// that it was merged into.
    pub(crate) fn new(hidden_by: u32, bounded: bool, merged: bool) -> BallInfo {
        let hidden = hidden_by != NONE;
        let flags = (u32::from(hidden) * Self::HIDDEN) | (u32::from(bounded) * Self::BOUNDED) | (u32::from(hidden && merged) * Self::MERGED);
        BallInfo { flags, hidden_by }
    }
    /// The ball lies inside another (internal tangency and duplicates included), or was merged
    /// into another ([`BallInfo::merged`]): its region is empty and it takes part in no vertex,
    /// edge or face.
    pub fn hidden(&self) -> bool {
        self.flags & Self::HIDDEN != 0
    }
    /// The ball is hidden because it was merged into ball `hidden_by`
    /// ([`crate::Options::merge_within`]): their centres and radii each differ by no more than
    /// the tolerance. It need not lie inside that ball.
    pub fn merged(&self) -> bool {
        self.flags & Self::MERGED != 0
    }
    /// The region of this ball is bounded.
    pub fn bounded(&self) -> bool {
        self.flags & Self::BOUNDED != 0
    }
}

/// A complete Euclidean Voronoi diagram of a set of balls.
#[derive(Clone, Debug)]
pub struct Diagram {
    pub(crate) balls: Vec<Ball>,
    pub(crate) vertices: Vec<Vertex>,
    /// Per vertex, its sphere label (0 or 1).
    pub(crate) vertex_spheres: Vec<u8>,
    pub(crate) edges: Vec<Edge>,
    /// The edges without vertices whose conic is closed, ascending.
    pub(crate) closed_edges: Vec<u32>,
    /// The segments that run all the way round their closed conic ([`Diagram::runs_round`]),
    /// ascending.
    pub(crate) round_trips: Vec<u32>,
    pub(crate) faces: Vec<Face>,
    pub(crate) face_edges: Flat,
    pub(crate) ball_info: Vec<BallInfo>,
    pub(crate) ball_faces: Flat,
    pub(crate) components: u32,
    /// The vertices whose emptiness is not proven, ascending ([`Diagram::unproven_vertices`]).
    pub(crate) unproven_vertices: Vec<u32>,
    /// [`crate::Options::merge_within`] of the build.
    pub(crate) merge_within: f64,
}

impl Diagram {
    /// Builds the diagram of `balls`. An empty slice gives an empty diagram.
    pub fn build(balls: &[Ball], options: &Options) -> Result<Diagram, Error> {
        Diagram::build_with_progress(balls, options, &mut |_| Flow::Continue)
    }

    /// [`Diagram::build`], reporting its progress to `observer` on the calling thread: at the
    /// start of every [`crate::Stage`], every [`crate::REPORT_EVERY`] units of work within a stage,
    /// and once at [`crate::Stage::Done`] with the diagram's counts. [`Flow::Cancel`] stops the build
    /// with [`Error::Cancelled`]; nothing of it is kept, and building again starts afresh.
    /// Invalid input fails before the first report.
    pub fn build_with_progress(
        balls: &[Ball],
        options: &Options,
        observer: &mut dyn FnMut(Progress) -> Flow,
    ) -> Result<Diagram, Error> {
        crate::ball::validate(balls)?;
        let mut reporter = Reporter::new(observer, balls.len());
        let d = crate::tracer::build(balls, options, &mut reporter)?;
        reporter.done(d.vertices.len(), d.edges.len());
        Ok(d)
    }

    /// [`crate::Options::merge_within`] of the build (0: nothing was merged).
    pub fn merge_within(&self) -> f64 {
        self.merge_within
    }
    /// The input balls, in input order.
    pub fn balls(&self) -> &[Ball] {
        &self.balls
    }
    pub fn vertices(&self) -> &[Vertex] {
        &self.vertices
    }
    /// Which tangent sphere of its four balls vertex `v` is: 0 or 1. When four balls have two
    /// empty tangent spheres, both are vertices and this tells them apart (0 = the root with
    /// the smaller parameter along the solver's canonical null direction, see
    /// [`crate::tangent_spheres`]). A double tangent sphere that the perturbation of an exact
    /// tie parts in two (README, "Double roots") gives two vertices at the same point, 0 and
    /// 1 being the parted spheres in that same order along the (perturbed) direction.
    pub fn vertex_sphere(&self, v: usize) -> u32 {
        u32::from(self.vertex_spheres[v])
    }
    /// The vertices for which the build did not prove that their sphere is empty or, where
    /// their four balls have two tangent spheres, which of the two it is (its label,
    /// [`Diagram::vertex_sphere`]); ascending. Empty on the proteins, random sets and lattices
    /// of the tests. For every other vertex, no ball reaches into its sphere, proven: each ball near it was placed by the exact side
    /// ([`crate::predicates::side_of_tangent_sphere`]) of a sphere shown to be the vertex's,
    /// and every other by a floating-point gap whose error is bounded below the gap, by a
    /// contraction (Krawczyk) test on the vertex's tangency equations (`sphere_proof.rs`) or,
    /// where that test fails (four near copies of one ball, spheres far out), by where the
    /// exact sphere is, decided exactly, with the band of exactly placed balls widened where
    /// the floating-point sphere is off by more than it. A vertex is listed where neither
    /// bounds it (its four balls have no exact sphere of its label, or the floating-point one
    /// is more than 4·10⁵ bands off), or where a ball the widened band adds, or a copy of one
    /// of its own balls placed by its offset, is not shown strictly outside the exact sphere:
    /// its emptiness then rests on the floating-point answer. A label is proven by a
    /// contraction test on the other sphere too and the sign of the labels' direction beyond
    /// its rounding, or else by the exact sphere. That the diagram has every vertex is not
    /// what this proves. Measured: no vertex of 12,000 fuzz inputs of every
    /// kind, nor of 1aon with half of its atoms copied 10⁻¹² Å off (with the contraction test
    /// alone: 0.6 % of the vertices of NearDuplicates fuzz inputs, 3 of 556,553 of that
    /// copied 1aon's).
    pub fn unproven_vertices(&self) -> &[u32] {
        &self.unproven_vertices
    }
    /// The sphere labels of all vertices, in vertex order (see [`Diagram::vertex_sphere`]).
    pub fn vertex_spheres(&self) -> &[u8] {
        &self.vertex_spheres
    }
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }
    /// The kind of edge `e`.
    pub fn edge_kind(&self, e: usize) -> EdgeKind {
        kind_of(&self.edges, &self.closed_edges, e)
    }
    /// Whether segment `e` runs all the way round its closed conic: its two vertices are the
    /// two spheres a double sphere parts into (README, "Parted double spheres"), at one point,
    /// and the edge leaves one of them away from the other and comes round to it. The other
    /// segments between two vertices at one point are the arcs of length zero between them.
    pub fn runs_round(&self, e: usize) -> bool {
        self.round_trips.binary_search(&(e as u32)).is_ok()
    }
    /// The edges without vertices whose conic is closed, ascending (the others are lines).
    pub fn closed_edges(&self) -> &[u32] {
        &self.closed_edges
    }
    pub fn faces(&self) -> &[Face] {
        &self.faces
    }
    /// One entry per input ball.
    pub fn ball_info(&self) -> &[BallInfo] {
        &self.ball_info
    }
    /// The edges of all faces, face after face: face `f`'s are
    /// `face_edge_list()[face_edge_offsets()[f]..face_edge_offsets()[f + 1]]`.
    pub fn face_edge_list(&self) -> &[u32] {
        &self.face_edges.items
    }
    /// Where each face's edges start in [`Diagram::face_edge_list`], one more entry than there
    /// are faces: the last is the list's length.
    pub fn face_edge_offsets(&self) -> &[u32] {
        &self.face_edges.start
    }
    /// The faces of all balls' regions, ball after ball: ball `b`'s are
    /// `ball_face_list()[ball_face_offsets()[b]..ball_face_offsets()[b + 1]]`.
    pub fn ball_face_list(&self) -> &[u32] {
        &self.ball_faces.items
    }
    /// Where each ball's faces start in [`Diagram::ball_face_list`], one more entry than there
    /// are balls: the last is the list's length.
    pub fn ball_face_offsets(&self) -> &[u32] {
        &self.ball_faces.start
    }
    /// The edges bounding face `f`, ascending.
    pub fn face_edges(&self, f: usize) -> &[u32] {
        self.face_edges.of(f)
    }
    /// The faces of ball `b`'s region, ascending.
    pub fn ball_faces(&self, b: usize) -> &[u32] {
        self.ball_faces.of(b)
    }
    /// Number of hidden balls.
    pub fn hidden_count(&self) -> usize {
        self.ball_info.iter().filter(|b| b.hidden()).count()
    }
    /// Connected components of the edge graph (vertices joined by edges; a vertex-less edge is a
    /// component of its own). Faces without any edge are not counted.
    pub fn components(&self) -> u32 {
        self.components
    }
}

/// The kind of edge `e` of `edges`, of which those in `closed` (ascending) are closed conics.
/// A ray starts at its vertex, so an edge without a start has no vertex at all.
pub(crate) fn kind_of(edges: &[Edge], closed: &[u32], e: usize) -> EdgeKind {
    let edge = &edges[e];
    match (edge.start, edge.end) {
        (NONE, _) if closed.binary_search(&(e as u32)).is_ok() => EdgeKind::Closed,
        (NONE, _) => EdgeKind::Line,
        (_, NONE) => EdgeKind::Ray,
        _ => EdgeKind::Segment,
    }
}
