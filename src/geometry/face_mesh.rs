//! Triangle meshes of faces: the face's boundary in the canonical plane of its sheet,
//! triangulated with an interior grid and lifted onto the sheet.
//!
//! Steps: sample the boundary edges ([`super::face_boundary`]), chain them into loops and open
//! chains, close unbounded faces along the rim where the sheet meets the bound sphere
//! ([`super::rim`]), triangulate the enclosed region by the even-odd rule
//! ([`super::triangulate`]), and lift every 2D point to `z(x, y)` ([`super::sheet`]). Every
//! mesh vertex is therefore exactly on the sheet (to rounding), whatever the accuracy of the
//! edge samples, and shared edges are sampled identically by the faces on both sides.

use super::face_boundary::{face_boundary, FaceBoundary, Point2};
use super::membership::face_margin;
use super::rim::Rim;
use super::sheet::BisectorSheet;
use super::triangulate::{triangulate, PlanarMesh, Polyline};
use super::Resolution;
use crate::Diagram;

/// A triangle mesh of one face.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FaceMesh {
    /// World positions, each on the face's sheet.
    pub vertices: Vec<[f64; 3]>,
    /// Vertex indices; the normal `(v1 − v0) × (v2 − v0)` points from the face's `balls[0]`
    /// towards `balls[1]`.
    pub triangles: Vec<[u32; 3]>,
    /// The face is unbounded: the mesh is its part inside the bound sphere.
    pub clipped: bool,
    /// Mesh edges on the bound sphere (the cut of a clipped face), directed as their triangle
    /// traverses them.
    pub rim_edges: Vec<[u32; 2]>,
    /// Vertices of the face where its edges did not pair up (an inconsistent diagram); 0 for
    /// a valid diagram.
    pub defects: usize,
}

impl FaceMesh {
    /// The total area of the triangles.
    pub fn area(&self) -> f64 {
        self.triangles.iter().map(|t| triangle_area(self.corners(t))).sum()
    }

    /// The corner positions of triangle `t`.
    pub fn corners(&self, t: &[u32; 3]) -> [[f64; 3]; 3] {
        t.map(|i| self.vertices[i as usize])
    }
}

fn triangle_area([a, b, c]: [[f64; 3]; 3]) -> f64 {
    let (u, v) = (sub(b, a), sub(c, a));
    let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Why a resolution cannot be used, if it cannot.
pub fn resolution_problem(res: &Resolution) -> Option<String> {
    let h = res.max_edge_length;
    if !(h.is_finite() && h > 0.0) {
        return Some(format!("max_edge_length = {h} (must be finite and > 0)"));
    }
    let b = &res.bound;
    let radius_ok = b.radius.is_finite() && b.radius > 0.0;
    if !radius_ok || !b.center.iter().all(|c| c.is_finite()) {
        return Some(format!("bound {b:?} (centre must be finite, radius finite and > 0)"));
    }
    None
}

impl Diagram {
    /// A triangle mesh of face `f` with triangle edges of about `res.max_edge_length`.
    /// Unbounded faces are cut at `res.bound` (and flagged [`FaceMesh::clipped`]); bounded
    /// faces are meshed whole. The bound should contain every vertex and closed edge of the
    /// diagram with room to spare (see [`super::rim`]).
    ///
    /// # Panics
    /// If `f` is out of range or `res` is invalid ([`resolution_problem`]).
    pub fn face_mesh(&self, f: usize, res: &Resolution) -> FaceMesh {
        face_mesh_with(self, f, res, |e| edge_samples(self, e, res))
    }
}

/// The edge's polyline, with at least one interior point: a short edge sampled by its two
/// ends alone would make a face bounded by two short edges (a lens between two close
/// vertices) collapse to a segment.
fn edge_samples(d: &Diagram, e: usize, res: &Resolution) -> Vec<[f64; 3]> {
    let points = super::edge_polyline(d, e, res);
    if let [a, b] = points[..] {
        let chord = norm(sub(a, b));
        if chord > 0.0 && chord.is_finite() {
            let finer = Resolution {
                max_edge_length: 0.5 * chord,
                ..*res
            };
            return super::edge_polyline(d, e, &finer);
        }
    }
    points
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// [`Diagram::face_mesh`] with the edge sampler given (edge index to world polyline).
pub(crate) fn face_mesh_with(
    d: &Diagram,
    f: usize,
    res: &Resolution,
    sample: impl Fn(usize) -> Vec<[f64; 3]>,
) -> FaceMesh {
    if let Some(problem) = resolution_problem(res) {
        panic!("face_mesh: invalid resolution: {problem}");
    }
    let pair = d.faces()[f].balls;
    let [a, b] = pair.map(|i| d.balls()[i as usize]);
    let Some(sheet) = BisectorSheet::for_balls(&a, &b) else {
        return FaceMesh::default();
    };
    let boundary = face_boundary(d, f, &sheet, sample);
    let margin = |q: Point2| face_margin(d, pair, sheet.lift(q[0], q[1]));
    let edgeless = d.face_edges(f).is_empty();
    let (polylines, clipped) = closed_boundary(d, pair, edgeless, &sheet, &boundary, res, margin);
    let spacing = res.max_edge_length / sheet.stretch(farthest(&polylines));
    let planar = triangulate(&polylines, spacing);
    lift(&sheet, planar, clipped, boundary.defects)
}

/// The face's boundary as closed curves: loops, plus for an unbounded face its open chains
/// closed along the rim (or the whole rim: `edgeless` faces are the whole sheet). Also says
/// whether the face was clipped.
fn closed_boundary(
    d: &Diagram,
    pair: [u32; 2],
    edgeless: bool,
    sheet: &BisectorSheet,
    boundary: &FaceBoundary,
    res: &Resolution,
    margin: impl Fn(Point2) -> f64,
) -> (Vec<Polyline>, bool) {
    let mut polylines: Vec<Polyline> = boundary
        .loops
        .iter()
        .filter(|l| !encloses_nothing(l))
        .map(|l| Polyline {
            points: l.clone(),
            closed: true,
            rim: false,
        })
        .collect();
    let seeds: Vec<Point2> = boundary.loops.iter().chain(&boundary.chains).flatten().copied().collect();
    let rim = Rim::new(sheet, &res.bound, &seeds);
    let h = res.max_edge_length;
    if !boundary.chains.is_empty() {
        polylines.extend(boundary.chains.iter().map(|c| Polyline {
            points: c.clone(),
            closed: false,
            rim: false,
        }));
        if let Some(rim) = rim {
            match rim.closing_arcs(&boundary.chains, h, &margin) {
                Some(arcs) => polylines.extend(arcs),
                None => return (Vec::new(), true),
            }
        }
        return (polylines, true);
    }
    let both_bounded = pair.iter().all(|&i| d.ball_info()[i as usize].bounded());
    let unbounded = match &rim {
        Some(_) if edgeless => true,
        Some(rim) => !both_bounded && rim.mostly_inside(&margin),
        None => false,
    };
    if let (true, Some(rim)) = (unbounded, rim) {
        polylines.push(rim.whole(h));
    }
    (polylines, unbounded)
}

/// Whether a boundary loop encloses no area up to rounding: its signed area is below 1e-12 of
/// its bounding box's squared diagonal. Ties of the input make such faces (two balls of five
/// on one sphere, or of four around a line, meet in a face of zero area bounded by edges that
/// run along one another); their samples coincide only up to rounding, and the sliver between
/// them would confuse the even-odd fill.
fn encloses_nothing(points: &[Point2]) -> bool {
    let n = points.len();
    let cross = |k: usize| {
        let (p, q) = (points[k], points[(k + 1) % n]);
        p[0] * q[1] - p[1] * q[0]
    };
    let twice_area: f64 = (0..n).map(cross).sum();
    let widen = |(lo, hi): ([f64; 2], [f64; 2]), p: &Point2| {
        ([lo[0].min(p[0]), lo[1].min(p[1])], [hi[0].max(p[0]), hi[1].max(p[1])])
    };
    let (lo, hi) = points.iter().fold(([f64::MAX; 2], [f64::MIN; 2]), widen);
    let diagonal2 = (hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2);
    n < 3 || (twice_area / 2.0).abs() <= 1e-12 * diagonal2
}

/// The largest distance of a boundary point from the canonical axis.
fn farthest(polylines: &[Polyline]) -> f64 {
    polylines
        .iter()
        .flat_map(|l| &l.points)
        .map(|p| (p[0] * p[0] + p[1] * p[1]).sqrt())
        .fold(0.0, f64::max)
}

fn lift(sheet: &BisectorSheet, planar: PlanarMesh, clipped: bool, defects: usize) -> FaceMesh {
    FaceMesh {
        vertices: planar.points.iter().map(|p| sheet.lift(p[0], p[1])).collect(),
        triangles: planar.triangles,
        clipped,
        rim_edges: planar.rim_edges,
        defects,
    }
}
