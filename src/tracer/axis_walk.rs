//! Balls with collinear centres and unequal radii: the diagram is turned about the centres'
//! axis, so it is that of a half-plane bounded by the axis. There a point is (α, β): α along
//! the axis, β ≥ 0 away from it. A face (a, b) is a curve in the half-plane, one half of a
//! bisector branch, which starts on the axis (where a and b are neighbours along it) and climbs
//! monotonically in β; an edge (a, b, c) is a point of it, turned into a closed circle.
//!
//! The half-plane's graph is walked from the axis: up each face from its point on the axis, and
//! from every edge found, both ways along each of its three faces, to the first third ball —
//! the one whose point on the face comes next in β. Every face starts on the axis or at an edge,
//! so this reaches them all. Each step looks at every ball: such scenes (linear molecules) are
//! small. An edge found is recorded after its sphere is checked empty; in a flat scene that
//! holds on the whole circle or nowhere.

use super::flat_seeds::nearest_each_way;
use super::Tracer;
use crate::axis_circle::{across, axis_tangent_point};
use crate::error::Error;
use crate::far::is_empty;
use glam::DVec3;

/// The axis frame: a point on it, its direction, and a direction across it.
struct Axis {
    origin: DVec3,
    along: DVec3,
    across: DVec3,
}

impl Tracer<'_, '_> {
    /// The closed edges of a scene with collinear centres, and the faces of neighbours along the
    /// axis that none bounds, recorded edge-less. `along` lists the visible balls in axis order.
    pub(super) fn walk_half_plane(&mut self, along: &[u32]) -> Result<(), Error> {
        let Some(axis) = self.axis(along) else { return Ok(()) };
        let mut pending: Vec<([u32; 3], f64)> = Vec::new();
        for pair in along.windows(2) {
            self.tick()?;
            if let Some(found) = self.next_on_face(&axis, pair[0], pair[1], None, 0.0, true) {
                pending.push(found);
            }
        }
        let mut expanded = std::collections::HashSet::new();
        while let Some((gates, height)) = pending.pop() {
            if !expanded.insert(gates) || !self.record_if_empty(&axis, gates) {
                continue;
            }
            let [a, b, c] = gates;
            for (x, y, z) in [(a, b, c), (a, c, b), (b, c, a)] {
                for up in [true, false] {
                    self.tick()?;
                    pending.extend(self.next_on_face(&axis, x, y, Some(z), height, up));
                }
            }
        }
        let covered: std::collections::HashSet<[u32; 2]> =
            self.traced.vertexless.keys().flat_map(|g| [[g[0], g[1]], [g[0], g[2]], [g[1], g[2]]]).collect();
        for pair in along.windows(2) {
            let (a, b) = (pair[0].min(pair[1]), pair[0].max(pair[1]));
            if !covered.contains(&[a, b]) {
                self.record_edgeless_face(a, b);
            }
        }
        Ok(())
    }

    /// The frame of the axis through the first and last centres along it.
    fn axis(&self, along: &[u32]) -> Option<Axis> {
        let centre = |i: u32| self.scene.events[i as usize].truncate();
        let (first, last) = (centre(*along.first()?), centre(*along.last()?));
        let along_unit = (last - first).normalize_or_zero();
        if along_unit == DVec3::ZERO {
            return None;
        }
        Some(Axis { origin: first, along: along_unit, across: across(along_unit) })
    }

    /// From height `height` on face (a, b), the first ball other than a, b and `skip` whose
    /// point on the face comes next going up (or down), with that edge's sorted gates.
    fn next_on_face(&self, axis: &Axis, a: u32, b: u32, skip: Option<u32>, height: f64, up: bool) -> Option<([u32; 3], f64)> {
        let others = self.scene.visible.iter().filter(|&&d| d != a && d != b && Some(d) != skip);
        let points = others.filter_map(|&d| Some((self.half_plane_point(axis, [a, b, d])?.1, d)));
        let [below, above] = nearest_each_way(height, points);
        let (beta, d) = if up { above } else { below }?;
        let mut gates = [a, b, d];
        gates.sort_unstable();
        Some((gates, beta))
    }

    /// Where the tangent circle of three balls crosses the half-plane: (α, β, τ), α from the
    /// axis origin, τ the signed radius ([`axis_tangent_point`]).
    fn half_plane_point(&self, axis: &Axis, balls: [u32; 3]) -> Option<(f64, f64, f64)> {
        let ev = balls.map(|i| self.scene.events[i as usize]);
        let (alpha, beta, radius) = axis_tangent_point(ev, axis.along)?;
        let start = (ev[0].truncate() - axis.origin).dot(axis.along);
        Some((start + alpha, beta, radius))
    }

    /// Records the closed edge of `gates` if its sphere in the half-plane is empty.
    fn record_if_empty(&mut self, axis: &Axis, gates: [u32; 3]) -> bool {
        let Some((alpha, beta, radius)) = self.half_plane_point(axis, gates) else { return false };
        let centre = axis.origin + alpha * axis.along + beta * axis.across;
        if !is_empty(self.scene, &gates, centre.extend(radius)) {
            return false;
        }
        self.record_vertexless(gates, true);
        true
    }
}
