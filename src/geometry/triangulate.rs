//! Triangulation of a planar region given by its boundary polylines: a constrained Delaunay
//! triangulation (spade) of the boundary and an interior grid, keeping the triangles inside
//! by the even-odd rule.
//!
//! Inside-ness is found by a flood fill from the unbounded side that flips at every constraint
//! edge, so the region may be non-convex and have holes; the boundary only has to be a union
//! of closed curves (the caller closes open chains along the rim first).

use std::collections::{HashMap, HashSet, VecDeque};

use spade::handles::{FixedFaceHandle, FixedVertexHandle, InnerTag};
use spade::{ConstrainedDelaunayTriangulation, Point2 as SpadePoint, Triangulation};

use super::face_boundary::Point2;

type Cdt = ConstrainedDelaunayTriangulation<SpadePoint<f64>>;

/// One boundary polyline. Consecutive points are joined; a closed one also joins last to first.
#[derive(Clone, Debug, Default)]
pub struct Polyline {
    pub points: Vec<Point2>,
    pub closed: bool,
    /// The polyline runs along the rim (where the face meets the bound sphere).
    pub rim: bool,
}

/// A triangulated planar region: counterclockwise triangles, and the boundary segments that
/// came from rim polylines, directed as the triangle next to them traverses them.
#[derive(Clone, Debug, Default)]
pub struct PlanarMesh {
    pub points: Vec<Point2>,
    pub triangles: Vec<[u32; 3]>,
    pub rim_edges: Vec<[u32; 2]>,
}

/// Triangulates the region bounded by `boundary` (even-odd rule), with interior lattice
/// points `spacing` apart. Non-finite points are skipped.
pub fn triangulate(boundary: &[Polyline], spacing: f64) -> PlanarMesh {
    let graph = BoundaryGraph::new(boundary);
    let mut points = graph.points.clone();
    points.extend(interior_grid(boundary, spacing));
    let Some(cdt) = constrained_triangulation(&points, &graph.segments) else {
        return PlanarMesh::default();
    };
    let inside = inside_faces(&cdt);
    collect(&cdt, &inside, &graph.rim)
}

/// The boundary's distinct finite points and its segments between them, by index.
struct BoundaryGraph {
    points: Vec<Point2>,
    segments: Vec<[usize; 2]>,
    /// Segments of rim polylines, as ascending index pairs.
    rim: HashSet<(usize, usize)>,
}

impl BoundaryGraph {
    fn new(boundary: &[Polyline]) -> BoundaryGraph {
        let mut graph = BoundaryGraph {
            points: Vec::new(),
            segments: Vec::new(),
            rim: HashSet::new(),
        };
        let mut index_of: HashMap<[u64; 2], usize> = HashMap::new();
        for line in boundary {
            let ids: Vec<usize> = line
                .points
                .iter()
                .filter(|p| p.iter().all(|v| v.is_finite()))
                .map(|p| {
                    // Exact duplicates (the shared ends of chained edges) become one point.
                    *index_of.entry(p.map(f64::to_bits)).or_insert_with(|| {
                        graph.points.push(*p);
                        graph.points.len() - 1
                    })
                })
                .collect();
            let n = ids.len();
            let count = if line.closed { n } else { n.saturating_sub(1) };
            for k in 0..count {
                let (a, b) = (ids[k], ids[(k + 1) % n]);
                if a != b {
                    graph.segments.push([a, b]);
                    if line.rim {
                        graph.rim.insert(undirected(a, b));
                    }
                }
            }
        }
        graph.cancel_pairs();
        graph
    }

    /// Removes segments that the boundary runs along an even number of times: under the
    /// even-odd rule they bound nothing. Two edges of a face can coincide (a face of zero
    /// area between two balls of a tie, bounded by two edges along one line), and kept once,
    /// such a segment would be a lone constraint the fill flips across.
    fn cancel_pairs(&mut self) {
        let mut times: HashMap<(usize, usize), usize> = HashMap::new();
        for &[a, b] in &self.segments {
            *times.entry(undirected(a, b)).or_default() += 1;
        }
        let mut kept = HashSet::new();
        self.segments.retain(|&[a, b]| times[&undirected(a, b)] % 2 == 1 && kept.insert(undirected(a, b)));
        self.rim.retain(|pair| kept.contains(pair));
    }
}

/// Bulk-loads `points` (distinct, finite) with `segments` as constraints; segments that cross
/// an earlier one are then added by splitting both at the crossing. Boundary chords cross
/// only where two edges leave a vertex almost tangentially (a tiny region), but leaving one
/// out would open the boundary and let the even-odd fill leak.
fn constrained_triangulation(points: &[Point2], segments: &[[usize; 2]]) -> Option<Cdt> {
    let vertices: Vec<SpadePoint<f64>> = points.iter().map(|p| SpadePoint::new(p[0], p[1])).collect();
    let mut conflicts = Vec::new();
    let mut cdt = Cdt::try_bulk_load_cdt(vertices, segments.to_vec(), |e| conflicts.push(e)).ok()?;
    // Indices are handles only if spade kept every point (it drops exact duplicates only).
    if cdt.num_vertices() != points.len() {
        return None;
    }
    for [a, b] in conflicts {
        let (a, b) = (FixedVertexHandle::from_index(a), FixedVertexHandle::from_index(b));
        cdt.add_constraint_and_split(a, b, |p| p);
    }
    Some(cdt)
}

fn undirected(a: usize, b: usize) -> (usize, usize) {
    (a.min(b), a.max(b))
}

/// Points of a triangular lattice of side `spacing` inside the boundary's bounding box, not
/// closer than half a spacing to any boundary segment (to keep slivers out). A triangular
/// lattice, unlike a square one, has no four cocircular neighbours, so its Delaunay
/// triangulation is unique and needs no flips between equivalent diagonals. Where that leaves
/// no point inside the boundary (a face narrower than about two steps), a finer lattice of at
/// most about [`FEW_POINTS`] is laid: without an inner point a face is meshed flat across its
/// boundary, and the two faces of a small region bounded by one closed edge alone (a small
/// ball between two big ones) enclosed nothing.
fn interior_grid(boundary: &[Polyline], spacing: f64) -> Vec<Point2> {
    let segments = boundary_segments(boundary);
    let Some((lo, hi)) = bounding_box(&segments) else {
        return Vec::new();
    };
    let points = lattice(&segments, (lo, hi), spacing.max(capped_spacing(lo, hi)));
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    let finer = (w.min(h) / 3.0).max((w * h / FEW_POINTS).sqrt());
    // Only a few points can all lie outside without the face being large against the step.
    let empty = points.len() as f64 <= 2.0 * FEW_POINTS && !points.iter().any(|&p| inside_even_odd(p, &segments));
    if empty && finer > 0.0 && finer < spacing {
        return lattice(&segments, (lo, hi), finer);
    }
    points
}

/// About this many points at most in the finer lattice of a face the step leaves empty.
const FEW_POINTS: f64 = 32.0;

/// Whether `p` is inside the boundary by the even-odd rule: a ray in +x crosses it an odd
/// number of times.
fn inside_even_odd(p: Point2, segments: &[[Point2; 2]]) -> bool {
    let crosses = |[a, b]: &[Point2; 2]| {
        (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
    };
    segments.iter().filter(|s| crosses(s)).count() % 2 == 1
}

/// The points of a triangular lattice of side `spacing` centred in the box `lo..hi`, not closer
/// than half a spacing to any of `segments`.
fn lattice(segments: &[[Point2; 2]], (lo, hi): (Point2, Point2), spacing: f64) -> Vec<Point2> {
    let near = SegmentHash::new(segments, spacing);
    let row = spacing * 0.75f64.sqrt();
    let nx = ((hi[0] - lo[0]) / spacing).floor() as usize;
    let ny = ((hi[1] - lo[1]) / row).floor() as usize;
    // Centre the lattice in the box so that both sides keep the same margin.
    let x0 = 0.5 * (lo[0] + hi[0]) - 0.5 * nx as f64 * spacing;
    let y0 = 0.5 * (lo[1] + hi[1]) - 0.5 * ny as f64 * row;
    let mut points = Vec::new();
    for j in 0..=ny {
        let shift = if j % 2 == 1 { 0.5 * spacing } else { 0.0 };
        for i in 0..=nx {
            let p = [x0 + shift + i as f64 * spacing, y0 + j as f64 * row];
            if !near.any_within(p, 0.5 * spacing) {
                points.push(p);
            }
        }
    }
    points
}

/// At most this many lattice points per face: a guard against running out of memory when a
/// bound far larger than the scene meets a fine resolution (a clipped face then spans the whole
/// bound); beyond it the lattice is coarsened to fit.
pub const MAX_LATTICE_POINTS: f64 = 4.0e6;

/// The smallest lattice spacing whose points in the box `lo..hi` stay within the cap.
fn capped_spacing(lo: Point2, hi: Point2) -> f64 {
    let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    (area / (0.75f64.sqrt() * MAX_LATTICE_POINTS)).sqrt()
}

fn boundary_segments(boundary: &[Polyline]) -> Vec<[Point2; 2]> {
    let mut out = Vec::new();
    for line in boundary {
        let n = line.points.len();
        let count = if line.closed { n } else { n.saturating_sub(1) };
        out.extend((0..count).map(|k| [line.points[k], line.points[(k + 1) % n]]));
    }
    out
}

fn bounding_box(segments: &[[Point2; 2]]) -> Option<(Point2, Point2)> {
    let mut points = segments.iter().flatten();
    let first = *points.next()?;
    Some(points.fold((first, first), |(lo, hi), p| {
        ([lo[0].min(p[0]), lo[1].min(p[1])], [hi[0].max(p[0]), hi[1].max(p[1])])
    }))
}

/// Boundary segments bucketed by the grid cells their bounding boxes cover.
struct SegmentHash<'a> {
    segments: &'a [[Point2; 2]],
    cell: f64,
    buckets: HashMap<(i64, i64), Vec<usize>>,
}

impl<'a> SegmentHash<'a> {
    fn new(segments: &'a [[Point2; 2]], cell: f64) -> SegmentHash<'a> {
        let mut buckets: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
        for (k, [a, b]) in segments.iter().enumerate() {
            let lo = [a[0].min(b[0]), a[1].min(b[1])];
            let hi = [a[0].max(b[0]), a[1].max(b[1])];
            let ((i0, j0), (i1, j1)) = (cell_of(lo, cell), cell_of(hi, cell));
            for i in i0..=i1 {
                for j in j0..=j1 {
                    buckets.entry((i, j)).or_default().push(k);
                }
            }
        }
        SegmentHash {
            segments,
            cell,
            buckets,
        }
    }

    /// Whether a segment passes within `radius` (at most one cell) of `p`.
    fn any_within(&self, p: Point2, radius: f64) -> bool {
        let (ci, cj) = cell_of(p, self.cell);
        (ci - 1..=ci + 1).any(|i| {
            (cj - 1..=cj + 1).any(|j| {
                self.buckets.get(&(i, j)).is_some_and(|ks| {
                    ks.iter()
                        .any(|&k| point_segment_distance(p, self.segments[k]) < radius)
                })
            })
        })
    }
}

fn cell_of(p: Point2, cell: f64) -> (i64, i64) {
    ((p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64)
}

fn point_segment_distance(p: Point2, [a, b]: [Point2; 2]) -> f64 {
    let (ab, ap) = ([b[0] - a[0], b[1] - a[1]], [p[0] - a[0], p[1] - a[1]]);
    let len2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if len2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (ap[0] - t * ab[0], ap[1] - t * ab[1]);
    (dx * dx + dy * dy).sqrt()
}

/// Even-odd classification of the inner faces: a flood fill from the unbounded side, flipping
/// at constraint edges. Indexed by face index.
fn inside_faces(cdt: &Cdt) -> Vec<bool> {
    let mut state: Vec<Option<bool>> = vec![None; cdt.num_all_faces()];
    let mut queue: VecDeque<FixedFaceHandle<InnerTag>> = VecDeque::new();
    for hull in cdt.convex_hull() {
        for side in [hull, hull.rev()] {
            if let Some(face) = side.face().as_inner() {
                let inside = side.as_undirected().is_constraint_edge();
                if state[face.fix().index()].is_none() {
                    state[face.fix().index()] = Some(inside);
                    queue.push_back(face.fix());
                }
            }
        }
    }
    while let Some(f) = queue.pop_front() {
        let here = state[f.index()].unwrap_or(false);
        for edge in cdt.face(f).adjacent_edges() {
            let Some(next) = edge.rev().face().as_inner() else {
                continue;
            };
            let slot = &mut state[next.fix().index()];
            if slot.is_none() {
                *slot = Some(here ^ edge.as_undirected().is_constraint_edge());
                queue.push_back(next.fix());
            }
        }
    }
    state.into_iter().map(|s| s.unwrap_or(false)).collect()
}

/// The inside triangles with their vertices renumbered densely, and the directed rim edges.
fn collect(cdt: &Cdt, inside: &[bool], rim: &HashSet<(usize, usize)>) -> PlanarMesh {
    let mut mesh = PlanarMesh::default();
    let mut index_of: HashMap<usize, u32> = HashMap::new();
    for face in cdt.inner_faces() {
        if !inside[face.fix().index()] {
            continue;
        }
        let vs = face.vertices();
        let mut tri = [0u32; 3];
        for (slot, v) in tri.iter_mut().zip(vs) {
            *slot = *index_of.entry(v.fix().index()).or_insert_with(|| {
                let p = v.position();
                mesh.points.push([p.x, p.y]);
                (mesh.points.len() - 1) as u32
            });
        }
        mesh.triangles.push(tri);
        for k in 0..3 {
            let (a, b) = (vs[k].fix().index(), vs[(k + 1) % 3].fix().index());
            if rim.contains(&undirected(a, b)) {
                mesh.rim_edges.push([tri[k], tri[(k + 1) % 3]]);
            }
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(mesh: &PlanarMesh) -> f64 {
        mesh.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.points[i as usize]);
                0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
            })
            .sum()
    }

    fn closed(points: &[Point2]) -> Polyline {
        Polyline {
            points: points.to_vec(),
            closed: true,
            rim: false,
        }
    }

    #[test]
    fn a_loop_narrower_than_the_spacing_gets_inner_points() {
        let n = 32;
        let circle: Vec<Point2> = (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                [0.3 * t.cos(), 0.3 * t.sin()]
            })
            .collect();
        let mesh = triangulate(&[closed(&circle)], 2.0);
        assert!(mesh.points.len() > n, "{} points", mesh.points.len());
        assert!(mesh.points.len() <= n + 2 * FEW_POINTS as usize);
        assert!((area(&mesh) - polygon_area(&circle)).abs() < 1e-12);
    }

    fn polygon_area(p: &[Point2]) -> f64 {
        (0..p.len()).map(|k| p[k][0] * p[(k + 1) % p.len()][1] - p[(k + 1) % p.len()][0] * p[k][1]).sum::<f64>() / 2.0
    }

    #[test]
    fn square_with_hole_has_the_exact_area() {
        let outer = closed(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]);
        let hole = closed(&[[1.0, 1.0], [1.0, 2.5], [2.5, 2.5], [2.5, 1.0]]);
        let mesh = triangulate(&[outer, hole], 0.3);
        assert!((area(&mesh) - (16.0 - 2.25)).abs() < 1e-12, "{}", area(&mesh));
        assert!(mesh.triangles.len() > 100);
    }

    #[test]
    fn a_boundary_run_both_ways_encloses_nothing() {
        // A square, and a slit into it traced out and back: the slit bounds no area.
        let square = closed(&[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]);
        let slit = closed(&[[1.0, 1.0], [3.0, 3.0]]);
        let mesh = triangulate(&[square.clone(), slit.clone()], 0.3);
        assert!((area(&mesh) - 16.0).abs() < 1e-12, "{}", area(&mesh));
        assert!(triangulate(&[slit], 0.3).triangles.is_empty());
    }

    #[test]
    fn non_convex_region_keeps_only_its_inside() {
        // An L shape: its convex hull has 25 % more area.
        let l = closed(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]);
        let mesh = triangulate(&[l], 0.1);
        assert!((area(&mesh) - 3.0).abs() < 1e-12, "{}", area(&mesh));
    }

    #[test]
    fn rim_edges_follow_the_counterclockwise_boundary() {
        let mut square = closed(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        square.rim = true;
        let mesh = triangulate(&[square], 0.25);
        assert_eq!(mesh.rim_edges.len(), 4);
        let mut turning = 0.0;
        for [a, b] in &mesh.rim_edges {
            let (p, q) = (mesh.points[*a as usize], mesh.points[*b as usize]);
            // CCW around the centre: cross of (p - c) and (q - c) is positive.
            turning += (p[0] - 0.5) * (q[1] - 0.5) - (p[1] - 0.5) * (q[0] - 0.5);
        }
        assert!(turning > 0.0);
    }
}
