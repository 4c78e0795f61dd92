//! Whether a point of a bisector sheet belongs to the face: no other ball is nearer.

use crate::Diagram;

/// Distance from `p` to ball `(c, r)`: `|p − c| − r`.
pub fn ball_distance(center: [f64; 3], radius: f64, p: [f64; 3]) -> f64 {
    let v = [p[0] - center[0], p[1] - center[1], p[2] - center[2]];
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - radius
}

/// How much farther the nearest other ball is from `p` than ball `pair[0]`: positive inside
/// the face of `pair` (for `p` on its sheet), negative where another ball is nearer, `+∞`
/// when there is no other ball. A brute-force scan: it is called for a few points per face.
pub fn face_margin(d: &Diagram, pair: [u32; 2], p: [f64; 3]) -> f64 {
    let own = &d.balls()[pair[0] as usize];
    let own = ball_distance(own.center, own.radius, p);
    d.balls()
        .iter()
        .enumerate()
        .filter(|(k, _)| *k != pair[0] as usize && *k != pair[1] as usize)
        .map(|(_, b)| ball_distance(b.center, b.radius, p) - own)
        .fold(f64::INFINITY, f64::min)
}
