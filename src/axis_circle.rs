//! The trisector of three balls with collinear centres: by symmetry about their axis it is one
//! circle (or nothing), perpendicular to the axis and centred on it. Every plane through the
//! axis crosses it in the same two points, so there is no "plane of the centres" to probe it in
//! (`far::in_plane_tangent_spheres`); its point in a half-plane bounded by the axis is found
//! directly instead.

use glam::{DVec3, DVec4};

/// Where the tangent circle of three balls with centres on the line of direction `along` (a
/// unit vector) crosses a half-plane bounded by that line: (α, β, τ), α along the axis from
/// the first ball's centre, β ≥ 0 away from the axis, τ the tangent spheres' signed radius.
/// `None` when there is no circle or rounding cannot place it.
///
/// Relative to the first ball a, with T and R another ball's offsets along the axis and in
/// radius, α T + τ' R = (T² − R²)/2 for each of the other two (τ' = τ + r_a, the distance from
/// a's centre), and β² = τ'² − α². The offsets are differences of the input, so for near
/// duplicates they keep their digits, and (T² − R²)/2 does too.
pub(crate) fn axis_tangent_point(ev: [DVec4; 3], along: DVec3) -> Option<(f64, f64, f64)> {
    let [ea, eb, ed] = ev;
    let offset = |e: DVec4| ((e.truncate() - ea.truncate()).dot(along), ea.w - e.w);
    let ((tb, rb), (td, rd)) = (offset(eb), offset(ed));
    let (hb, hd) = ((tb * tb - rb * rb) / 2.0, (td * td - rd * rd) / 2.0);
    let det = tb * rd - td * rb;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let alpha = (hb * rd - hd * rb) / det;
    let distance = (tb * hd - td * hb) / det;
    let beta_squared = distance * distance - alpha * alpha;
    // The sphere must reach every ball's surface from outside or inside consistently: its
    // distance to each centre, τ' + r_b − r_a for b, is not negative.
    let reachable = distance >= 0.0 && distance + rb >= 0.0 && distance + rd >= 0.0;
    (reachable && beta_squared >= 0.0).then(|| (alpha, beta_squared.sqrt(), distance + ea.w))
}

/// The point of the tangent circle of three balls with collinear centres (decided by the
/// caller) in one plane through their axis, as a sphere event (centre, radius), if there is a
/// circle. The axis runs from the first centre to the farther of the other two, which keeps
/// its direction's digits.
pub(crate) fn axis_tangent_sphere(ev: [DVec4; 3]) -> Option<DVec4> {
    let c = ev.map(|e| e.truncate());
    let far = if (c[1] - c[0]).length_squared() >= (c[2] - c[0]).length_squared() { c[1] } else { c[2] };
    let along = (far - c[0]).normalize_or_zero();
    if along == DVec3::ZERO {
        return None;
    }
    let (alpha, beta, tau) = axis_tangent_point(ev, along)?;
    let p = c[0] + alpha * along + beta * across(along);
    p.is_finite().then(|| p.extend(tau))
}

/// A unit vector perpendicular to the unit vector `along`.
pub(crate) fn across(along: DVec3) -> DVec3 {
    let helper = if along.x.abs() < 0.6 { DVec3::X } else { DVec3::Y };
    along.cross(helper).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small ball between two big ones on the x axis: the circle of spheres tangent to all
    /// three, found from its defining distances.
    #[test]
    fn places_the_circle_of_a_small_ball_between_two_big_ones() {
        let ev = [DVec4::new(0.0, 0.0, 0.0, -2.0), DVec4::new(3.0, 0.0, 0.0, -0.5), DVec4::new(6.0, 0.0, 0.0, -2.0)];
        let y = axis_tangent_sphere(ev).expect("a circle");
        for e in ev {
            let gap = (y.truncate() - e.truncate()).length() - (y.w - e.w);
            assert!(gap.abs() < 1e-12, "gap {gap}");
        }
        assert!((y.x - 3.0).abs() < 1e-12 && y.w > 0.0);
    }

    /// Three balls in a row, each containing the one before it would: events collinear, no
    /// point is equidistant from all three.
    #[test]
    fn collinear_events_have_no_circle() {
        let ev = [DVec4::new(0.0, 0.0, 0.0, -1.0), DVec4::new(1.0, 0.0, 0.0, -1.5), DVec4::new(2.0, 0.0, 0.0, -2.0)];
        assert_eq!(axis_tangent_sphere(ev), None);
    }
}
