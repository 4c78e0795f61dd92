//! The far sphere of a hull triangle whose gates' centres are nearly collinear, placed from
//! exact arithmetic.
//!
//! Three equal balls written to 0.001 Å along a lattice row are collinear in decimal and, in
//! binary, off a line by about 1e-6 Å over 12 Å: their circumcircle, through which every
//! sphere tangent to all three passes, is 10⁸ Å across, and the Gram determinant of their
//! offsets, a difference of two products that agree to 16 digits, keeps no digit in floating
//! point. Every far sphere tried came out missing or misplaced, and the hull triangle was
//! refused. The same formulas evaluated exactly on the input doubles, and rounded once at the
//! end, place the sphere as well as its size allows.

use crate::exact::Dyadic;
use crate::exact_sphere::{self, sub, Event};
use glam::{DVec3, DVec4};

/// The sphere of radius `t` tangent to the three balls of `ev` whose centre lies farthest along
/// `normal`, as `far::tangent_sphere_of_radius` gives it, from the exact offsets: with
/// d_i = c_i − c_0, x = p − c_0 = (N_λ d_0 + N_μ d_1)/D (D the Gram determinant, N_λ and N_μ its
/// Cramer numerators) plus s (d_0 × d_1), where |d_0 × d_1|² = D and so
/// s² = ((t + r_0)² D² − |N_λ d_0 + N_μ d_1|²) / D³. `None` when the centres are exactly
/// collinear, no sphere of that radius exists, or a value is not finite.
pub(crate) fn tangent_sphere_of_radius_exactly(ev: [DVec4; 3], radius: f64, normal: DVec3) -> Option<DVec4> {
    let [e0, e1, e2] = ev.map(|e| exact_sphere::event(&crate::minkowski::ball_of(e)));
    let e0 = e0?;
    let t = Dyadic::from_f64(radius)?;
    // Event differences: centre offsets d_i, and r_0 − r_i as the fourth coordinate.
    let d = [sub(&e1?, &e0), sub(&e2?, &e0)];
    let r0 = e0[3].neg();
    // x·d_i = (|d_i|² − (r_i − r_0)(2t + r_i + r_0)) / 2, with r_i − r_0 = −d_i[3] and
    // r_i + r_0 = 2 r_0 − d_i[3].
    let h = [0, 1].map(|i| {
        let sum = t.add(&t).add(&r0).add(&r0).sub(&d[i][3]);
        dot(&d[i], &d[i]).add(&d[i][3].mul(&sum)).half()
    });
    let (g00, g01, g11) = (dot(&d[0], &d[0]), dot(&d[0], &d[1]), dot(&d[1], &d[1]));
    let det = g00.mul(&g11).sub(&g01.mul(&g01));
    if det.sign() != std::cmp::Ordering::Greater {
        return None;
    }
    let lambda = h[0].mul(&g11).sub(&h[1].mul(&g01));
    let mu = h[1].mul(&g00).sub(&h[0].mul(&g01));
    // N_λ d_0 + N_μ d_1, its fourth coordinate unused.
    let along: Event = std::array::from_fn(|k| lambda.mul(&d[0][k]).add(&mu.mul(&d[1][k])));
    let reach = t.add(&r0);
    let rise = reach.mul(&reach).mul(&det).mul(&det).sub(&dot(&along, &along));
    if rise.sign() == std::cmp::Ordering::Less {
        return None;
    }
    let w = cross(&d[0], &d[1]);
    let w = DVec3::new(w[0].approx(), w[1].approx(), w[2].approx());
    let s = rise.ratio(&det.mul(&det).mul(&det)).sqrt() * if w.dot(normal) >= 0.0 { 1.0 } else { -1.0 };
    let x = DVec3::new(along[0].ratio(&det), along[1].ratio(&det), along[2].ratio(&det));
    let p = ev[0].truncate() + x + s * w;
    p.is_finite().then(|| p.extend(radius))
}

/// The Euclidean product of the centre parts of two events.
fn dot(a: &Event, b: &Event) -> Dyadic {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

/// The cross product of the centre parts of two events.
fn cross(a: &Event, b: &Event) -> [Dyadic; 3] {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |p − c_i| − r_i − t for each ball, relative to t.
    fn tangency_errors(ev: [DVec4; 3], y: DVec4) -> [f64; 3] {
        ev.map(|e| (((y.truncate() - e.truncate()).length() - (y.w - e.w)) / y.w).abs())
    }

    #[test]
    fn places_a_sphere_tangent_to_three_balls_on_the_side_asked() {
        let ev = [DVec4::new(0.0, 0.0, 0.0, -1.0), DVec4::new(4.0, 0.0, 0.0, -1.5), DVec4::new(1.0, 3.0, 0.0, -0.5)];
        for side in [1.0, -1.0] {
            let y = tangent_sphere_of_radius_exactly(ev, 50.0, DVec3::new(0.0, 0.0, side)).expect("a sphere");
            assert!(tangency_errors(ev, y).iter().all(|&e| e < 1e-14), "{:?}", tangency_errors(ev, y));
            assert!(y.z * side > 0.0 && y.w == 50.0);
        }
    }

    /// Three equal balls of a row written to 0.001 Å (off their line by 1e-6 Å over 9 Å): the
    /// sphere of radius 10¹² is tangent to all three to 1e-14 of its radius, its centre 2e8 Å
    /// from them in their plane and 10¹² Å above it.
    #[test]
    fn places_the_far_sphere_of_nearly_collinear_balls() {
        let ev = [DVec4::new(2.999, 27.002, 14.999, -1.5), DVec4::new(9.0, 27.002, 20.998, -1.5), DVec4::new(12.001, 27.002, 23.998, -1.5)];
        let y = tangent_sphere_of_radius_exactly(ev, 1e12, DVec3::Y).expect("a sphere");
        assert!(tangency_errors(ev, y).iter().all(|&e| e < 1e-14), "{:?}", tangency_errors(ev, y));
        assert!(y.y > 0.99e12);
    }
}
