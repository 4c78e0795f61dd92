//! Whether the events (x, y, z, −r) of four balls are affinely dependent, with a floating-point
//! filter in front of the exact test (`exact_sphere.rs`).
//!
//! Four events are dependent when the differences D_k = E_k − E_0 (k = 1, 2, 3) have rank below
//! three, that is when every 3×3 minor of the 3×4 matrix of differences is zero. Each minor is
//! the determinant of three 3-vectors of differences, which is what Shewchuk's orient3d
//! evaluates ("Adaptive precision floating-point arithmetic and fast robust geometric
//! predicates", 1997): its float value is within (7 + 56ε)ε times the permanent (the same sum
//! with every product taken in absolute value) of the exact one, ε = 2⁻⁵³, differences'
//! rounding included. So a minor whose value exceeds that bound is certainly not zero (the
//! events are independent), and a minor whose bound is zero is exactly its float value: the
//! common dependent inputs (equal radii and coplanar centres, or collinear centres) make every
//! minor a sum of products with an exactly zero difference, which subtraction of equal doubles
//! gives and only it gives. Anything else goes to big integers, at about 20 µs.
//!
//! The bound assumes no underflow: products of differences below 1e-150 are sent to the exact
//! test rather than trusted.

use crate::ball::Ball;

/// Shewchuk's orient3d error bound coefficient (his o3derrboundA).
const MINOR_ERROR: f64 = (7.0 + 56.0 * EPS) * EPS;
const EPS: f64 = f64::EPSILON / 2.0;
/// Differences smaller than this (but not zero) are not trusted to the bound: their products
/// could underflow.
const TINY: f64 = 1e-150;

/// Exactly whether the four balls' events are dependent; `None` for non-finite input.
pub(crate) fn events_are_dependent(balls: [&Ball; 4]) -> Option<bool> {
    match filtered(balls) {
        Some(answer) => Some(answer),
        None => crate::exact_sphere::events_are_dependent(balls),
    }
}

/// The answer the float minors certify, if they do.
fn filtered(balls: [&Ball; 4]) -> Option<bool> {
    let event = |b: &Ball| [b.center[0], b.center[1], b.center[2], -b.radius];
    let e0 = event(balls[0]);
    let d: [[f64; 4]; 3] = std::array::from_fn(|k| {
        let e = event(balls[k + 1]);
        std::array::from_fn(|c| e[c] - e0[c])
    });
    if d.iter().flatten().any(|&x| !x.is_finite() || (x != 0.0 && x.abs() < TINY)) {
        return None;
    }
    let mut all_exactly_zero = true;
    for cols in [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]] {
        let rows = d.map(|row| cols.map(|c| row[c]));
        let (value, bound) = minor(rows);
        if value.abs() > bound {
            return Some(false);
        }
        all_exactly_zero &= bound == 0.0 && value == 0.0;
    }
    all_exactly_zero.then_some(true)
}

/// The determinant of three rows, with the bound on its rounding error.
fn minor([a, b, c]: [[f64; 3]; 3]) -> (f64, f64) {
    let (bc, cb) = (b[1] * c[2], b[2] * c[1]);
    let (ca, ac) = (c[1] * a[2], c[2] * a[1]);
    let (ab, ba) = (a[1] * b[2], a[2] * b[1]);
    let value = a[0] * (bc - cb) + b[0] * (ca - ac) + c[0] * (ab - ba);
    let permanent = (bc.abs() + cb.abs()) * a[0].abs() + (ca.abs() + ac.abs()) * b[0].abs() + (ab.abs() + ba.abs()) * c[0].abs();
    (value, MINOR_ERROR * permanent)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::splitmix::SplitMix;

    /// The filter agrees with big integers wherever it answers, on random, coplanar equal,
    /// collinear, nearly dependent and lattice balls; and it answers the common exact cases.
    #[test]
    fn filter_agrees_with_the_exact_test() {
        let mut rng = SplitMix(23);
        let mut answered = [0usize; 2];
        for case in 0..4000 {
            let ball = |rng: &mut SplitMix| {
                let c = [rng.range(-5.0, 5.0), rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)];
                match case % 5 {
                    0 => Ball::new(c, rng.range(0.0, 2.0)),
                    1 => Ball::new([c[0], c[1], 0.5], 1.5),
                    2 => Ball::new([c[0], 2.0 * c[0], -c[0]], rng.range(0.0, 2.0)),
                    3 => Ball::new([c[0].round(), c[1].round(), (c[2] / 3.0).round()], 1.0),
                    _ => Ball::new([c[0], c[1], 1e-13 * c[2]], 1.5),
                }
            };
            let balls: [Ball; 4] = std::array::from_fn(|_| ball(&mut rng));
            let four = [&balls[0], &balls[1], &balls[2], &balls[3]];
            let exact = crate::exact_sphere::events_are_dependent(four);
            if let Some(answer) = filtered(four) {
                assert_eq!(Some(answer), exact, "case {case}: {balls:?}");
                answered[usize::from(answer)] += 1;
            }
            assert_eq!(events_are_dependent(four), exact, "case {case}");
        }
        // Coplanar equal balls (one case in five) are certified dependent by the filter alone;
        // random, lattice and nearly flat ones independent. (Collinear centres with unequal
        // radii give minors whose float value is zero but whose bound is not: big integers.)
        assert!(answered[1] >= 750, "{answered:?}");
        assert!(answered[0] >= 2000, "{answered:?}");
    }
}
