//! Scenes whose ball events (x, y, z, −r) span no more than an affine plane of R⁴: collinear
//! centres (any radii), or coplanar centres whose radii are an affine function of position in
//! their plane (equal radii above all). Such inputs are common where they are built rather than
//! measured: sheets and chains of equal atoms, lattices cut to one layer.
//!
//! What makes them special: every four events are dependent, so no four balls have an isolated
//! tangent sphere — there is no vertex. Along a trisector the power of any other ball's event is
//! constant (it is an affine combination of the gates' powers, which are all zero), so a fourth
//! ball reaches into every tangent sphere of the trisector or into none: an edge is a whole
//! trisector, present exactly when one of its spheres is empty. The tracer then never has to
//! search along an edge (on these inputs such searches see every ball tie at infinity and cover
//! the whole grid, which made them quadratic), and it finds the edges and faces from where they
//! cross the centres' line or plane instead (`tracer/flat_seeds.rs`).

use crate::ball::Ball;
use crate::predicates;

/// How a flat scene is laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Flatness {
    /// The events lie on one line (collinear centres, radii affine along it): there is not even
    /// an edge, since no point is equidistant from three such balls.
    pub events_collinear: bool,
    /// For collinear centres, the coordinate that varies most along their line: ordering the
    /// balls by it orders them along the line, exactly (no rounded projection).
    pub line_axis: Option<usize>,
    /// For equal radii and centres in a plane where one coordinate is constant (z = c for a
    /// sheet in the xy plane), the other two coordinates: in them the diagram's cross-section
    /// is the planar Voronoi diagram of the centres, exactly, and its edges come from their
    /// Delaunay triangulation.
    pub delaunay_axes: Option<[usize; 2]>,
}

impl Flatness {
    /// Whether the seeds (`tracer/flat_seeds.rs`) find every edge and face: with collinear
    /// centres, and on a sheet of equal balls in a coordinate plane.
    pub fn seeds_everything(&self) -> bool {
        self.line_axis.is_some() || self.delaunay_axes.is_some()
    }

    /// Whether the centres lie on one line (there is no plane of centres to probe in).
    pub fn centres_collinear(&self) -> bool {
        self.line_axis.is_some()
    }

    /// Whether the centres span a plane that the seeds do not cover, whose cross-section is
    /// walked instead.
    pub fn needs_plane_walk(&self) -> bool {
        !self.seeds_everything()
    }
}

/// The layout of the scene of `visible` balls if their events span at most a plane, decided
/// exactly; `None` for every other scene. General inputs are told apart at the fourth ball.
///
/// Three events always span a plane, but three balls are a flat scene only when their centres
/// are collinear: the general passes probe a trisector where it crosses the plane of its
/// centres, and collinear ones span none (three near duplicates in a row kept a closed edge
/// 1e-14 across that no probe found).
pub(crate) fn flatness(balls: &[Ball], visible: &[u32]) -> Option<Flatness> {
    if visible.len() < 3 {
        return None;
    }
    let ball = |i: u32| &balls[i as usize];
    let (b0, b1) = (ball(visible[0]), ball(visible[1]));
    let collinear = |b: &Ball| predicates::three_events_are_collinear([b0, b1, b]);
    let third = visible[2..].iter().map(|&i| (ball(i), collinear(ball(i)))).find(|(_, c)| *c != Some(true));
    let b2 = match third {
        None => return Some(Flatness { events_collinear: true, line_axis: Some(line_axis(b0, b1)), delaunay_axes: None }),
        Some((_, None)) => return None,
        Some((b2, Some(_))) => b2,
    };
    let in_plane = |b: &Ball| predicates::events_are_dependent([b0, b1, b2, b]) == Some(true);
    if !visible.iter().all(|&i| in_plane(ball(i))) {
        return None;
    }
    let centres_collinear = visible.iter().all(|&i| predicates::three_centres_are_collinear([b0, b1, ball(i)]));
    if visible.len() == 3 && !centres_collinear {
        return None;
    }
    let line_axis = centres_collinear.then(|| line_axis(b0, b1));
    let equal_radii = visible.iter().all(|&i| ball(i).radius == b0.radius);
    let constant = (0..3).find(|&k| visible.iter().all(|&i| ball(i).center[k] == b0.center[k]));
    let delaunay_axes = match constant {
        Some(k) if equal_radii && !centres_collinear => Some([(k + 1) % 3, (k + 2) % 3]),
        _ => None,
    };
    // spade takes coordinates of magnitude 2⁻¹⁴² to 2²⁰¹ (or zero); a sheet with others is
    // walked as a tilted one.
    let in_range = |axes: [usize; 2]| visible.iter().all(|&i| axes.iter().all(|&k| spade::validate_coordinate(ball(i).center[k]).is_ok()));
    let delaunay_axes = delaunay_axes.filter(|&axes| in_range(axes));
    Some(Flatness { events_collinear: false, line_axis, delaunay_axes })
}

/// The coordinate in which two distinct centres differ most.
fn line_axis(a: &Ball, b: &Ball) -> usize {
    let d = [0, 1, 2].map(|k| (b.center[k] - a.center[k]).abs());
    (0..3).max_by(|&i, &j| d[i].total_cmp(&d[j])).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn balls(spec: &[[f64; 4]]) -> Vec<Ball> {
        spec.iter().map(|s| Ball::new([s[0], s[1], s[2]], s[3])).collect()
    }

    fn of(spec: &[[f64; 4]]) -> Option<Flatness> {
        let b = balls(spec);
        let visible: Vec<u32> = (0..b.len() as u32).collect();
        flatness(&b, &visible)
    }

    #[test]
    fn tells_lines_planes_and_general_scenes_apart() {
        let line = of(&[[0.0, 0.0, 0.0, 1.0], [3.0, 0.0, 0.0, 1.0], [7.0, 0.0, 0.0, 1.0], [12.0, 0.0, 0.0, 1.0]]);
        assert_eq!(line, Some(Flatness { events_collinear: true, line_axis: Some(0), delaunay_axes: None }));
        // Collinear centres with unequal radii: events span a plane (closed edges possible).
        let axis = of(&[[0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 3.0, 0.5], [0.0, 0.0, 7.0, 2.0], [0.0, 0.0, 9.0, 1.0]]);
        assert_eq!(axis, Some(Flatness { events_collinear: false, line_axis: Some(2), delaunay_axes: None }));
        let sheet = of(&[[0.0, 0.0, 2.0, 1.0], [3.0, 0.0, 2.0, 1.0], [0.0, 4.0, 2.0, 1.0], [5.0, 5.0, 2.0, 1.0]]);
        assert_eq!(sheet, Some(Flatness { events_collinear: false, line_axis: None, delaunay_axes: Some([0, 1]) }));
        // A coordinate below spade's range: walked, not triangulated.
        let tiny = of(&[[0.0, 0.0, 2.0, 1.0], [3.0, 1e-300, 2.0, 1.0], [0.0, 4.0, 2.0, 1.0], [5.0, 5.0, 2.0, 1.0]]);
        assert_eq!(tiny, Some(Flatness { events_collinear: false, line_axis: None, delaunay_axes: None }));
        // Coplanar, radius affine in the plane (r = 1 + x/8, exact in doubles): flat, but not a
        // Voronoi sheet.
        let affine = of(&[[0.0, 0.0, 0.0, 1.0], [2.0, 0.0, 0.0, 1.25], [0.0, 4.0, 0.0, 1.0], [4.0, 5.0, 0.0, 1.5]]);
        assert_eq!(affine, Some(Flatness { events_collinear: false, line_axis: None, delaunay_axes: None }));
        // Coplanar with unequal radii in general: vertices exist off the plane.
        assert_eq!(of(&[[0.0, 0.0, 0.0, 1.0], [3.0, 0.0, 0.0, 1.3], [0.0, 4.0, 0.0, 1.0], [5.0, 5.0, 0.0, 1.2]]), None);
        assert_eq!(of(&[[0.0, 0.0, 0.0, 1.0], [3.0, 0.0, 0.0, 1.0], [0.0, 4.0, 0.0, 1.0], [5.0, 5.0, 1e-300, 1.0]]), None);
    }
}
