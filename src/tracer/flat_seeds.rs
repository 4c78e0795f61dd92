//! Where a flat scene's diagram (`flat_scene.rs`) is found first: where it crosses the line or
//! plane of the centres. The general passes that follow then meet only what is known already.
//!
//! - Collinear centres: along the line, each visible ball is closer than every other between
//!   its neighbours' bisector points (distances along it are |t − t_i| − r_i, all of slope ±1,
//!   and a ball that another's reaches past would be inside it, hidden), so the pairs of
//!   neighbours along the line have faces. With collinear events there is no edge, every face
//!   is a whole bisector sheet crossing the line, and these are all the faces. Otherwise the
//!   diagram is that of a half-plane turned about the line, walked from those faces
//!   (`axis_walk.rs`), which finds the closed edges and the faces they bound.
//! - A sheet of equal balls in a coordinate plane: the diagram is the planar Voronoi diagram of
//!   the centres times the normal line. Its edges are the Delaunay triangles (spade, with exact
//!   predicates, on the two coordinates that vary, so the plane's metric is kept exactly). Each
//!   triangle's trisector is probed as any other; for cocircular centres the probe records the
//!   triples the perturbation keeps, whichever triangulation spade chose.
//! - Any other plane (tilted, or radii affine in it, where the cross-section is not a Voronoi
//!   diagram of points): after the general passes, the cross-section's own graph is walked
//!   ([`Tracer::complete_flat_plane`]). It is connected (its regions are star-shaped, so
//!   simply connected), so from any edge found, stepping along each face's curve in the plane
//!   to the next third ball reaches every edge.

use super::{sorted3, Tracer};
use crate::error::Error;
use crate::far::in_plane_tangent_spheres;
use crate::flat_scene::Flatness;
use crate::search::Scene;
use glam::{DVec3, DVec4};
use spade::{DelaunayTriangulation, HasPosition, Point2, Triangulation};
use std::collections::HashSet;

impl Tracer<'_, '_> {
    /// Finds the faces and edges of a flat scene that cross its centres' line or plane.
    pub(super) fn seed_flat_scene(&mut self, flat: Flatness) -> Result<(), Error> {
        if let Some(axis) = flat.line_axis {
            self.faces_along_line(axis, flat.events_collinear)?;
        }
        if let Some(axes) = flat.delaunay_axes {
            self.edges_of_delaunay_triangles(axes)?;
        }
        Ok(())
    }

    /// The faces of neighbours along the centres' line, ordered by coordinate `axis` (exact on
    /// a line): recorded edge-less with collinear events; otherwise the half-plane's graph is
    /// walked from them (`axis_walk.rs`).
    fn faces_along_line(&mut self, axis: usize, edgeless: bool) -> Result<(), Error> {
        let scene = self.scene;
        let mut along = scene.visible.clone();
        along.sort_by(|&a, &b| scene.events[a as usize][axis].total_cmp(&scene.events[b as usize][axis]));
        if !edgeless {
            return self.walk_half_plane(&along);
        }
        for pair in along.windows(2) {
            self.tick()?;
            self.record_edgeless_face(pair[0], pair[1]);
        }
        Ok(())
    }

    /// Probes the trisector of every Delaunay triangle of the centres, in coordinates `axes`
    /// (within spade's range, `flat_scene.rs` saw to that).
    fn edges_of_delaunay_triangles(&mut self, axes: [usize; 2]) -> Result<(), Error> {
        let scene = self.scene;
        let sites: Vec<Site> = scene
            .visible
            .iter()
            .map(|&ball| {
                let e = scene.events[ball as usize];
                Site { ball, at: Point2::new(e[axes[0]], e[axes[1]]) }
            })
            .collect();
        let delaunay = DelaunayTriangulation::<Site>::bulk_load(sites)
            .map_err(|e| Error::Degenerate { detail: format!("a sheet that spade refuses ({e:?})"), balls: Vec::new() })?;
        for face in delaunay.inner_faces() {
            let gates = face.vertices().map(|v| v.data().ball);
            self.probe_trisector(sorted3(gates))?;
        }
        Ok(())
    }
}

impl Tracer<'_, '_> {
    /// On a flat scene with coplanar centres that the seeds do not cover: from every edge known,
    /// along each of its three faces' curves in the centres' plane both ways, to the next third
    /// ball, whose trisector is probed; until no new edge turns up. Each step looks at every
    /// ball (these scenes are rare and small; the sheets of equal balls in a coordinate plane,
    /// which are not, have their Delaunay seeds).
    pub(super) fn complete_flat_plane(&mut self) -> Result<(), Error> {
        let Some(normal) = plane_normal(self.scene) else { return Ok(()) };
        self.walk_from_vertexless(true, |_| Some(normal))
    }

    /// In a scene that is not flat: from every vertex-less unbounded edge, the walk of
    /// [`Tracer::complete_flat_plane`] in the plane of its gates' centres, until no new such edge
    /// turns up. A sheet rounded out of flatness is traced as general input, and its lines are
    /// found from hull triangles, but the hull of a thin sheet need not be triangulated as its
    /// Delaunay triangles are: a strip of seven equal balls lost one of its five lines. Each
    /// probe searches its trisector as any probe does, so a wrong guess costs time, not
    /// correctness. Molecular input has no such edges, and this finds nothing to walk from.
    pub(super) fn complete_from_lines(&mut self) -> Result<(), Error> {
        let scene = self.scene;
        self.walk_from_vertexless(false, |gates| gates_plane_normal(scene, gates))
    }

    /// From every vertex-less edge (closed ones only with `closed_too`), along each of its
    /// three faces' curves in the plane of normal `normal_of(gates)` both ways, to the next
    /// third ball, whose trisector is probed; until no new such edge turns up.
    fn walk_from_vertexless(&mut self, closed_too: bool, normal_of: impl Fn([u32; 3]) -> Option<DVec3>) -> Result<(), Error> {
        let mut expanded = HashSet::new();
        loop {
            let fresh: Vec<[u32; 3]> = (self.traced.vertexless.iter())
                .filter(|(g, closed)| (closed_too || !**closed) && !expanded.contains(*g))
                .map(|(g, _)| *g)
                .collect();
            if fresh.is_empty() {
                return Ok(());
            }
            for gates in fresh {
                expanded.insert(gates);
                let Some(normal) = normal_of(gates) else { continue };
                for (a, b, c) in [(gates[0], gates[1], gates[2]), (gates[0], gates[2], gates[1]), (gates[1], gates[2], gates[0])] {
                    for d in self.next_along_face(a, b, c, normal) {
                        self.probe_trisector(sorted3([a, b, d]))?;
                    }
                }
            }
        }
    }

    /// The first ball other than `c` to become as close as a and b along their face's curve in
    /// the plane (normal `normal`), each way from where the trisector of (a, b, c) crosses it.
    /// The curve, one branch of a planar bisector, is a graph over the in-plane direction
    /// across the axis of a and b, so that coordinate orders its points.
    fn next_along_face(&self, a: u32, b: u32, c: u32, normal: DVec3) -> Vec<u32> {
        let events = &self.scene.events;
        let (ea, eb) = (events[a as usize], events[b as usize]);
        let across = normal.cross(eb.truncate() - ea.truncate());
        let height = |y: DVec4| (y.truncate() - ea.truncate()).dot(across);
        let mut next = Vec::new();
        for y in in_plane_tangent_spheres([ea, eb, events[c as usize]]) {
            let others = self.scene.visible.iter().filter(|&&d| d != a && d != b && d != c);
            let points = others.flat_map(|&d| in_plane_tangent_spheres([ea, eb, events[d as usize]]).into_iter().map(move |z| (height(z), d)));
            let [below, above] = nearest_each_way(height(y), points);
            next.extend(below.into_iter().chain(above).map(|(_, d)| d));
        }
        next
    }
}

/// Of the (height, ball) points, the nearest below `h` and the nearest above it (the first of
/// equals): where a face's curve, ordered by height, meets its next third ball each way.
pub(super) fn nearest_each_way(h: f64, points: impl Iterator<Item = (f64, u32)>) -> [Option<(f64, u32)>; 2] {
    let (mut below, mut above): (Option<(f64, u32)>, Option<(f64, u32)>) = (None, None);
    for (hz, d) in points {
        if hz > h && above.is_none_or(|(best, _)| hz < best) {
            above = Some((hz, d));
        } else if hz < h && below.is_none_or(|(best, _)| hz > best) {
            below = Some((hz, d));
        }
    }
    [below, above]
}

/// The normal of the plane of the visible centres (which are coplanar, not all collinear).
fn plane_normal(scene: &Scene) -> Option<DVec3> {
    let centre = |i: &u32| scene.events[*i as usize].truncate();
    let c0 = centre(scene.visible.first()?);
    let c1 = scene.visible.iter().map(centre).max_by(|p, q| (*p - c0).length_squared().total_cmp(&(*q - c0).length_squared()))?;
    let normal = scene.visible.iter().map(|i| (c1 - c0).cross(centre(i) - c0)).max_by(|p, q| p.length_squared().total_cmp(&q.length_squared()))?;
    (normal.length_squared() > 0.0).then(|| normal.normalize())
}

/// The normal of the plane of the centres of `gates` (`None` when they are collinear).
fn gates_plane_normal(scene: &Scene, gates: [u32; 3]) -> Option<DVec3> {
    let c = gates.map(|g| scene.events[g as usize].truncate());
    let n = (c[1] - c[0]).cross(c[2] - c[0]);
    (n.length_squared() > 0.0).then(|| n.normalize())
}

/// A ball's centre in the sheet's two coordinates.
struct Site {
    ball: u32,
    at: Point2<f64>,
}

impl HasPosition for Site {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.at
    }
}
