//! Finding a first point of the diagram near a ball, without enumerating quadruples.
//!
//! The paper starts from one known vertex. Here a walk plays that role, for the first component
//! and for every later one: from a ball's centre along a ray to the first ball that becomes as
//! close (a point on a face), then along a curve on that face to the first third ball (a point on
//! an edge), then along the edge to the first fourth ball (a vertex). Each step keeps the moving
//! sphere empty, so every point found belongs to the diagram. A walk can also end on a vertex-less
//! edge (closed, or unbounded at both ends) or on a face without edges.

use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::far::in_plane_tangent_spheres;
use crate::height_order::FarWalk;
use crate::predicates;
use crate::ray_hits::{first_along, nearest_visible};
use crate::search::{confirmed_touch_either_way, first_touch, PassOver, Scene};
use glam::{DVec3, DVec4};

/// What a walk from one ball found.
pub(crate) enum Found {
    /// A vertex: its four balls (in walk order) and its event.
    Vertex([u32; 4], DVec4),
    /// An edge without vertices: its gates and whether its conic is closed.
    VertexlessEdge([u32; 3], bool),
    /// A face on which no third ball ever appeared.
    EdgelessFace([u32; 2]),
    /// The ball has no neighbour at all (it is the only visible ball).
    Alone,
}

/// Walks from ball `b` to the first vertex of the diagram (or vertex-less edge, or edge-less face).
/// `vertices_possible` is false in a flat scene (`flat_scene.rs`), which has none: an edge the
/// walk reaches is then vertex-less without searching along it.
pub(crate) fn walk(scene: &Scene, b: u32, vertices_possible: bool) -> Result<Found, Error> {
    let Some((b1, y1)) = first_on_ray(scene, b) else { return Ok(Found::Alone) };
    walk_from_face(scene, b, b1, y1, vertices_possible)
}

/// Walks from a point `y` of face (b, b1) to the first vertex (or vertex-less edge, or the
/// conclusion that the face has no edge).
pub(crate) fn walk_from_face(scene: &Scene, b: u32, b1: u32, y: DVec4, vertices_possible: bool) -> Result<Found, Error> {
    let Some((b2, y2)) = first_on_face(scene, b, b1, y) else {
        return Ok(Found::EdgelessFace([b, b1]));
    };
    let gates = [b, b1, b2];
    let ev = gates.map(|g| scene.events[g as usize]);
    // A walk point where the edge's frame degenerates, or of three collinear equal balls, was
    // reached by rounding far out where the face runs straight to infinity: there is no such
    // edge, and the face is taken as edge-less.
    let balls = gates.map(|g| scene.ball(g));
    if predicates::three_events_are_collinear([&balls[0], &balls[1], &balls[2]]) == Some(true) {
        return Ok(Found::EdgelessFace([b, b1]));
    }
    let Some(mut frame) = EdgeFrame::new(ev, y2) else { return Ok(Found::EdgelessFace([b, b1])) };
    // Both ways are searched, so which one comes first does not matter.
    frame.order_by_height_if_far(scene.extent, FarWalk::Inward);
    let closed = trisector_is_closed(ev).unwrap_or(frame.is_closed());
    if !vertices_possible {
        return Ok(Found::VertexlessEdge(gates, closed));
    }
    match confirmed_touch_either_way(scene, &frame, y2, gates, closed)? {
        Some((hit, quad, _)) => Ok(Found::Vertex(quad, hit.touch.point)),
        None => Ok(Found::VertexlessEdge(gates, closed)),
    }
}

/// Whether the trisector of three gate events is a closed conic, judged where it crosses the
/// plane of their centres: every branch does (`in_plane_tangent_spheres`), near the balls,
/// where the frame keeps its digits. A walk can reach its edge point very far out (10¹⁶ on a
/// hyperbola in one fuzz case), where κ rounds to either sign. `None` when there is no such
/// point to judge from (collinear centres have no plane).
fn trisector_is_closed(ev: [DVec4; 3]) -> Option<bool> {
    let frames: Vec<EdgeFrame> = in_plane_tangent_spheres(ev).into_iter().filter_map(|y| EdgeFrame::new(ev, y)).collect();
    (!frames.is_empty()).then(|| frames.iter().any(EdgeFrame::is_closed))
}

/// The first ball to become as close as `b` along the ray from b's centre towards its nearest
/// visible neighbour's centre (the ray reaches that neighbour's region at the latest at its
/// centre, so it always hits). Returns the ball and the event of the face point.
fn first_on_ray(scene: &Scene, b: u32) -> Option<(u32, DVec4)> {
    let eb = scene.events[b as usize];
    let cb = eb.truncate();
    let nearest = nearest_visible(scene, b)?;
    let dir = (scene.events[nearest as usize].truncate() - cb).normalize();
    // Tilted first, so that the face point lies off the axis of the two balls and the face walk
    // can use a plane parallel to that axis; the straight ray always hits.
    let helper = if dir.x.abs() < 0.6 { DVec3::X } else { DVec3::Y };
    let tilted = (dir + 0.25 * dir.cross(helper).normalize()).normalize();
    first_along(scene, b, tilted).or_else(|| first_along(scene, b, dir))
}

/// From a point `y` of face (a, b), walks along curves on the face until a third ball touches.
/// A curve is fixed by a virtual third event on y's cone (any event E with y - E future-null
/// keeps y on the curve); several directions are tried, both ways along each. `None` when no
/// ball touches, or when no curve has a frame (two near duplicates nearly internally tangent,
/// where every curve's tangent is null): the face is then taken as edge-less, which the tracer
/// confirms at the end (`Tracer::confirm_edgeless_faces`) and the probes of its balls'
/// trisectors test first.
fn first_on_face(scene: &Scene, a: u32, b: u32, y: DVec4) -> Option<(u32, DVec4)> {
    let (ea, eb) = (scene.events[a as usize], scene.events[b as usize]);
    let axis = (eb.truncate() - ea.truncate()).normalize_or_zero();
    let helper = if axis.x.abs() < 0.6 { DVec3::X } else { DVec3::Y };
    let q1 = axis.cross(helper).normalize();
    let q2 = axis.cross(q1);
    // A plane through y parallel to the axis cuts the bisector sheet in an unbounded curve, so
    // walking it both ways must leave a bounded face: the event (c_a + λ n, -r_a) adds exactly
    // the condition n·p = n·c_a + λ/2 to the two tangencies.
    let off = y.truncate() - ea.truncate();
    let off_perp = off - axis * axis.dot(off);
    if off_perp.length() > 1e-9 * (off.length() + 1.0) {
        let n = off_perp.normalize();
        let c = ea.truncate() + 2.0 * off_perp.length() * n;
        let mirror = DVec4::new(c.x, c.y, c.z, ea.w);
        if let Some(mut frame) = EdgeFrame::new([ea, eb, mirror], y) {
            for _ in 0..2 {
                if let Some(hit) = first_touch(scene, &frame, y.truncate(), &[a, b], None, PassOver::none()) {
                    return Some((hit.ball, hit.touch.point));
                }
                frame.reverse();
            }
        }
    }
    let lever = (y.w.abs() + (-ea.w).abs() + 1.0) * 2.0;
    for q in [q1, q2, -q1, -q2, (q1 + axis).normalize(), (q2 - axis).normalize()] {
        let virtual_event = y - lever * DVec4::new(q.x, q.y, q.z, 1.0);
        let Some(mut frame) = EdgeFrame::new([ea, eb, virtual_event], y) else { continue };
        for _ in 0..2 {
            if let Some(hit) = first_touch(scene, &frame, y.truncate(), &[a, b], None, PassOver::none()) {
                return Some((hit.ball, hit.touch.point));
            }
            frame.reverse();
        }
    }
    None
}
