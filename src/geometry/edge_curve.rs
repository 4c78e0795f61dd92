//! The point set of one Voronoi edge: its trisector conic and the part of it the edge covers.
//!
//! The part is a parameter interval of the conic's θ (see [`Conic`]) traversed from `from` to
//! `to` (either way round):
//! - Segment: from the start vertex to the end vertex. On a closed conic the start vertex's fourth
//!   ball (the one not among the gates) decides the way round: the edge leaves the start in the
//!   direction in which that ball gets farther than the gates (the tracer's rule). On an open
//!   conic the arc between the two vertices is unique. Between two vertices at one point (the
//!   spheres a double sphere parts into, or a tie's vertices) it is the arc of length zero,
//!   unless the edge runs all the way round ([`Diagram::runs_round`]).
//! - Ray: from the start vertex to infinity, leaving by the same rule. At one of the spheres a
//!   double sphere parts into, that ball's rate is zero, and the side of the parted sphere
//!   decides instead (`exact_parting.rs`, exact).
//! - Line: the whole open conic, in the direction of increasing θ: it crosses the gate-centre
//!   plane at the conic's vertex in the direction of N = (c1 − c0) × (c2 − c0), gates in
//!   ascending index order (for three equal radii the line runs along N).
//! - Closed: the whole closed conic once round, from its vertex (a point in the gate-centre
//!   plane), in the direction of increasing θ.
//!
//! Unbounded parts are cut at the bound sphere as described in `edge_clip.rs`.

use super::conic::{Conic, ConicKind};
use super::edge_clip::clip;
use super::trisector::{radius_at, trisector};
use super::Resolution;
use crate::{Ball, Diagram, EdgeKind, Vertex, NONE};
use glam::DVec3;
use std::f64::consts::TAU;

/// Uniform pieces a sampled full turn starts from, before chords are refined.
const PIECES_PER_TURN: f64 = 32.0;
/// Deepest bisection of one piece while refining chords.
const MAX_DEPTH: u32 = 40;
/// The fourth ball's rate along the conic at a vertex, relative to the tangent's length, below
/// which its sign may be rounding's: the rate of a double sphere's ball is exactly zero.
const ZERO_RATE: f64 = 1e-9;

/// An edge's exact point set: a part of the conic of points equidistant from its gates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeCurve {
    conic: Conic,
    gates: [Ball; 3],
    gate_ids: [u32; 3],
    edge_kind: EdgeKind,
    from: f64,
    to: f64,
    /// The ends that lie at infinity (`from`/`to` then only give the direction).
    open_from: bool,
    open_to: bool,
    /// The exact end points, when they are vertices.
    start_point: Option<DVec3>,
    end_point: Option<DVec3>,
}

impl Diagram {
    /// The exact curve of edge `e`: `None` when `e` is out of range or its gates are degenerate
    /// (no well-defined conic).
    pub fn edge_curve(&self, e: usize) -> Option<EdgeCurve> {
        EdgeCurve::of(self, e)
    }
}

/// The points of edge `edge` from its start to its end (see the module doc for the direction of
/// vertex-less edges), consecutive points at most `res.max_edge_length` apart (not refined when
/// that is not a positive finite number), unbounded parts cut at `res.bound` with the points on
/// the sphere included. Segments begin and end exactly at their vertex centres; a Closed edge
/// repeats its first point at the end. Empty when the edge does not exist, is degenerate, or its
/// unbounded part misses the bound ball.
pub fn edge_polyline(d: &Diagram, edge: usize, res: &Resolution) -> Vec<[f64; 3]> {
    d.edge_curve(edge).map(|c| c.polyline(res)).unwrap_or_default()
}

/// The signed radius of the sphere centred at `p` touching the three gates of edge `edge` (the
/// mean of |p − c_i| − r_i over the gates): the distance from a sample of the edge to its
/// gates. `None` when the edge does not exist.
pub fn edge_point_radius(d: &Diagram, edge: usize, p: [f64; 3]) -> Option<f64> {
    let gates = gates_of(d, edge)?;
    Some(radius_at(&gates, DVec3::from_array(p)))
}

fn gates_of(d: &Diagram, e: usize) -> Option<[Ball; 3]> {
    let edge = d.edges().get(e)?;
    Some(edge.gates.map(|g| d.balls()[g as usize]))
}

impl EdgeCurve {
    fn of(d: &Diagram, e: usize) -> Option<EdgeCurve> {
        let edge = *d.edges().get(e)?;
        let gates = gates_of(d, e)?;
        let conic = trisector(&gates)?;
        let vertex = |i: u32| (i != NONE).then(|| d.vertices()[i as usize]);
        let (start, end) = (vertex(edge.start), vertex(edge.end));
        let mut curve = EdgeCurve {
            conic,
            gates,
            gate_ids: edge.gates,
            edge_kind: d.edge_kind(e),
            from: 0.0,
            to: 0.0,
            open_from: false,
            open_to: false,
            start_point: start.map(|v| DVec3::from_array(v.center)),
            end_point: end.map(|v| DVec3::from_array(v.center)),
        };
        match curve.edge_kind {
            EdgeKind::Segment => curve.set_segment(d, (edge.start, &start?), &end?, d.runs_round(e))?,
            EdgeKind::Ray => curve.set_ray(d, edge.start)?,
            EdgeKind::Line => curve.set_whole_open()?,
            EdgeKind::Closed => curve.set_whole_closed()?,
        }
        Some(curve)
    }

    fn set_segment(&mut self, d: &Diagram, (id, start): (u32, &Vertex), end: &Vertex, runs_round: bool) -> Option<()> {
        self.from = self.conic.param_of(self.start_point?);
        let end_param = self.conic.param_of(self.end_point?);
        if !self.conic.is_closed() {
            self.to = end_param;
            return Some(());
        }
        if start.center == end.center {
            self.to = self.from + if runs_round { TAU } else { 0.0 };
            return Some(());
        }
        let way = self.leaving_way(d, id)?;
        let mut sweep = (way * (end_param - self.from)).rem_euclid(TAU);
        if sweep == 0.0 {
            sweep = TAU;
        }
        self.to = self.from + way * sweep;
        Some(())
    }

    fn set_ray(&mut self, d: &Diagram, start: u32) -> Option<()> {
        if self.conic.is_closed() {
            return None;
        }
        self.from = self.conic.param_of(self.start_point?);
        self.to = self.leaving_way(d, start)? * self.conic.theta_max();
        self.open_to = true;
        Some(())
    }

    fn set_whole_open(&mut self) -> Option<()> {
        if self.conic.is_closed() {
            return None;
        }
        let tm = self.conic.theta_max();
        (self.from, self.to, self.open_from, self.open_to) = (-tm, tm, true, true);
        Some(())
    }

    fn set_whole_closed(&mut self) -> Option<()> {
        if !self.conic.is_closed() {
            return None;
        }
        (self.from, self.to) = (0.0, TAU);
        Some(())
    }

    /// +1 or −1: the way of θ in which the edge leaves vertex `id`, where the vertex's fourth
    /// ball gets farther than the gates. Moving along τ changes |p − c| − r at the rate τ·n with
    /// n the unit vector from c to p; that rate is the same for the three gates. Where it is
    /// within rounding of zero, the vertex may be one of the two spheres a double sphere parts
    /// into, and then [`EdgeCurve::parted_way`] answers.
    fn leaving_way(&self, d: &Diagram, id: u32) -> Option<f64> {
        let v = d.vertices().get(id as usize)?;
        let fourth = self.fourth_ball(d, v)?;
        let p = DVec3::from_array(v.center);
        let unit_from = |b: &Ball| (p - DVec3::from_array(b.center)).normalize_or_zero();
        let gate_mean = self.gates.iter().map(unit_from).sum::<DVec3>() / 3.0;
        let tau = self.conic.tangent(self.conic.param_of(p));
        let rate = tau.dot(unit_from(&fourth) - gate_mean);
        if rate.abs() <= ZERO_RATE * tau.length() {
            if let Some(way) = self.parted_way(d, id, &fourth, tau) {
                return Some(way);
            }
        }
        (rate != 0.0 && rate.is_finite()).then(|| rate.signum())
    }

    /// The way of θ (along `tau`) in which the edge leaves vertex `id` when its four balls have
    /// a double tangent sphere, which the perturbation parts in two (`tracer/parting.rs`): along
    /// the parting's tangent T, away from the other parted sphere when the gap of the fourth
    /// ball curves up there, towards it (to it, or to a tie's vertex at the point) otherwise.
    /// The side of T the vertex is on follows from its label, exactly. `None` when the balls
    /// have no double sphere.
    fn parted_way(&self, d: &Diagram, id: u32, fourth: &Ball, tau: DVec3) -> Option<f64> {
        let v = d.vertices()[id as usize];
        let quad = v.balls.map(|b| d.balls()[b as usize]);
        let quad = [&quad[0], &quad[1], &quad[2], &quad[3]];
        // `None` unless the four balls have a double tangent sphere.
        let tie = crate::predicates::TrisectorTie::new([&self.gates[0], &self.gates[1], &self.gates[2]], fourth)?;
        let side = tie.side_of_label(d.vertex_sphere(id as usize), quad)?;
        let away = match tie.circle_ball(fourth)?.curve() {
            std::cmp::Ordering::Less => side.reverse(),
            _ => side,
        };
        let along = tie.tangent_f64().truncate().dot(tau);
        let way = if away == std::cmp::Ordering::Greater { along } else { -along };
        (way != 0.0 && way.is_finite()).then(|| way.signum())
    }

    fn fourth_ball(&self, d: &Diagram, v: &Vertex) -> Option<Ball> {
        let id = v.balls.iter().copied().find(|b| !self.gate_ids.contains(b))?;
        Some(d.balls()[id as usize])
    }

    pub fn conic(&self) -> &Conic {
        &self.conic
    }

    /// The conic type of the edge's point set.
    pub fn kind(&self) -> ConicKind {
        self.conic.kind()
    }

    pub fn edge_kind(&self) -> EdgeKind {
        self.edge_kind
    }

    pub fn gates(&self) -> &[Ball; 3] {
        &self.gates
    }

    /// The edge's parameter interval (from, to) on its conic; ends at infinity are given as the
    /// limit ±θ_max (or ±∞ for a straight line).
    pub fn range(&self) -> (f64, f64) {
        (self.from, self.to)
    }

    /// The part of the edge kept inside `bound` (all of it for Segments and Closed edges).
    pub fn clipped(&self, bound: &super::Bound) -> Option<(f64, f64)> {
        if !self.open_from && !self.open_to {
            return Some((self.from, self.to));
        }
        clip(&self.conic, self.from, self.to, self.open_from, self.open_to, bound)
    }

    /// Whether parameter θ lies on the edge (ignoring any bound), within `slack` in θ.
    pub fn contains_param(&self, theta: f64, slack: f64) -> bool {
        self.conic.param_between(theta, self.from, self.to, slack)
    }

    /// The unit tangent of the conic at (the projection of) `p`, pointing along the edge.
    pub fn tangent_at(&self, p: [f64; 3]) -> [f64; 3] {
        let t = self.conic.tangent(self.conic.param_of(DVec3::from_array(p)));
        let way = if self.to >= self.from { 1.0 } else { -1.0 };
        (way * t.normalize()).to_array()
    }

    /// The point of the edge's conic at parameter θ.
    pub fn point(&self, theta: f64) -> [f64; 3] {
        self.conic.point(theta).to_array()
    }

    /// The signed radius of the sphere touching the gates centred at `p`.
    pub fn radius_at(&self, p: [f64; 3]) -> f64 {
        radius_at(&self.gates, DVec3::from_array(p))
    }

    /// See [`edge_polyline`].
    pub fn polyline(&self, res: &Resolution) -> Vec<[f64; 3]> {
        let Some((a, b)) = self.clipped(&res.bound) else { return Vec::new() };
        let max_len = res.max_edge_length;
        let pieces = ((b - a).abs() / TAU * PIECES_PER_TURN).ceil().max(1.0) as usize;
        let mut out = vec![self.conic.point(a)];
        for i in 0..pieces {
            let t0 = a + (b - a) * i as f64 / pieces as f64;
            let t1 = if i + 1 == pieces { b } else { a + (b - a) * (i + 1) as f64 / pieces as f64 };
            self.refine(t0, t1, self.conic.point(t1), max_len, MAX_DEPTH, &mut out);
        }
        self.pin_ends(a, b, &mut out);
        out.into_iter().map(|p| p.to_array()).collect()
    }

    /// Appends points after the one at `t0` up to `p1` (the point at `t1`), bisecting in θ until
    /// every chord is at most `max_len`.
    fn refine(&self, t0: f64, t1: f64, p1: DVec3, max_len: f64, depth: u32, out: &mut Vec<DVec3>) {
        let p0 = *out.last().unwrap();
        let unlimited = max_len.is_nan() || max_len <= 0.0;
        if depth == 0 || unlimited || (p1 - p0).length() <= max_len {
            out.push(p1);
            return;
        }
        let mid = 0.5 * (t0 + t1);
        self.refine(t0, mid, self.conic.point(mid), max_len, depth - 1, out);
        self.refine(mid, t1, p1, max_len, depth - 1, out);
    }

    /// Replaces the ends by the exact vertex centres (when they are kept) and closes loops.
    fn pin_ends(&self, a: f64, b: f64, out: &mut [DVec3]) {
        let n = out.len();
        if let Some(p) = self.start_point.filter(|_| a == self.from) {
            out[0] = p;
        }
        if let Some(p) = self.end_point.filter(|_| b == self.to) {
            out[n - 1] = p;
        }
        if self.edge_kind == EdgeKind::Closed {
            out[n - 1] = out[0];
        }
    }

    /// A Segment of `gates`' trisector from θ `from` to `to`, for tests of the Bézier forms.
    #[cfg(test)]
    pub(crate) fn test_segment(gates: [Ball; 3], from: f64, to: f64) -> EdgeCurve {
        let conic = trisector(&gates).unwrap();
        EdgeCurve {
            conic,
            gates,
            gate_ids: [0, 1, 2],
            edge_kind: EdgeKind::Segment,
            from,
            to,
            open_from: false,
            open_to: false,
            start_point: Some(conic.point(from)),
            end_point: Some(conic.point(to)),
        }
    }

    /// The exact end points that are vertices: (start, end).
    pub(crate) fn vertex_ends(&self) -> (Option<DVec3>, Option<DVec3>) {
        (self.start_point, self.end_point)
    }

    /// Whether the edge's part on its conic is a whole closed conic.
    pub fn is_loop(&self) -> bool {
        self.edge_kind == EdgeKind::Closed
    }
}

