//! Plain-`f64` vector helpers on `[f64; 3]`.
//!
//! The checker keeps its own numerics (see the module docs of [`crate::check`]) rather than the
//! crate's `glam` types and solvers, so that it stays independent of the code it checks.

pub(super) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(super) fn norm2(a: [f64; 3]) -> f64 {
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
}
pub(super) fn norm(a: [f64; 3]) -> f64 {
    norm2(a).sqrt()
}

pub(super) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(super) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(super) fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    dot(a, cross(b, c))
}

/// Two unit vectors orthogonal to the unit vector `u` and to each other.
pub(super) fn frame(u: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let a = if u[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = cross(u, a);
    let n1 = norm(e1);
    let e1 = [e1[0] / n1, e1[1] / n1, e1[2] / n1];
    (e1, cross(u, e1))
}

/// Whether three points are collinear, shown exactly: each difference from `a` is exact in
/// floating point (it undoes exactly) and each component of the cross product of the two is
/// zero with both products' rounding errors equal. Sufficient, not necessary: `false` says only
/// that this test cannot show it.
pub(super) fn exactly_collinear(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> bool {
    let (d1, d2) = (sub(b, a), sub(c, a));
    let exact = |d: [f64; 3], p: [f64; 3]| (0..3).all(|k| p[k] - d[k] == a[k] && a[k] + d[k] == p[k]);
    let cancels = |x: f64, y: f64, u: f64, v: f64| {
        let (p, q) = (x * y, u * v);
        p == q && x.mul_add(y, -p) == u.mul_add(v, -q)
    };
    exact(d1, b)
        && exact(d2, c)
        && cancels(d1[1], d2[2], d1[2], d2[1])
        && cancels(d1[2], d2[0], d1[0], d2[2])
        && cancels(d1[0], d2[1], d1[1], d2[0])
}
