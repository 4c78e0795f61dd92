//! Whether the edge that leaves a vertex away from one of its balls runs to the vertex's twin
//! (the other tangent sphere of the same four balls) or away from it, decided exactly.
//!
//! With the gates' events E_0, E_1, E_2, their edge lies in the plane of events y with
//! η(y − E_0, E_i − E_0) fixed for i = 1, 2, on the light cone of E_0; its direction space W is
//! η-orthogonal to E_1 − E_0 and E_2 − E_0. On the edge, the start ball s (event E_s) reaches
//! into the sphere at y exactly when Q_s(y) = η(y − E_s, y − E_s) < 0, and since Q_0(y) = 0
//! there, Q_s is a linear function of y along the edge. It vanishes at the vertex and at its
//! twin, so its zero line in the plane cuts the conic there: the arc between them lies on one
//! side, the rest of the conic on the other. The edge leaves the vertex where s is outside
//! (Q_s > 0). When the conic is closed (W spacelike, an ellipse), both ways from the vertex lead
//! to the twin. Otherwise the conic runs to infinity along the future null directions n of W,
//! where Q_s grows like −2 η(n, E_s − E_0): if s reaches into those spheres, the arc between
//! the twins is the edge, and the twin is ahead. Any future causal vector of W (a positive
//! combination of its null directions) has the same sign against E_s − E_0 as they do when both
//! twins lie on the conic, so no square root is needed.

use std::cmp::Ordering;

use crate::ball::Ball;
use crate::exact::Dyadic;
use crate::exact_sphere::{eta, event, lower, sub, Event};

/// `Some(true)` when the edge of `gates` that leaves a vertex of `gates` and `start` away from
/// `start` runs to the other tangent sphere of the four balls first among the four (no other
/// ball considered), `Some(false)` when it runs away from it. `None` when the exact data do not
/// decide: non-finite input, dependent events, or a twin at infinity.
pub(crate) fn twin_is_ahead(gates: [&Ball; 3], start: &Ball) -> Option<bool> {
    let e: Vec<Event> = gates.iter().map(|b| event(b)).collect::<Option<_>>()?;
    let u1 = sub(&e[1], &e[0]);
    let u2 = sub(&e[2], &e[0]);
    let d = sub(&event(start)?, &e[0]);
    let (w1, w2) = direction_basis(&u1, &u2)?;
    let (g11, g12, g22) = (eta(&w1, &w1), eta(&w1, &w2), eta(&w2, &w2));
    let det = g11.mul(&g22).sub(&g12.mul(&g12));
    let causal = match det.sign() {
        // W spacelike: a closed conic, on which both ways lead to the twin.
        Ordering::Greater => return Some(true),
        Ordering::Less => timelike_in(&w1, &w2, &g11, &g12, &g22),
        Ordering::Equal => null_in(&w1, &w2, &g11, &g12),
    };
    let future = if causal[3].sign() == Ordering::Less { causal.clone().map(|x| x.neg()) } else { causal };
    match eta(&future, &d).sign() {
        Ordering::Greater => Some(true),
        Ordering::Less => Some(false),
        Ordering::Equal => None,
    }
}

/// Two independent vectors of W, the space η-orthogonal to `u1` and `u2`: of the vectors
/// Euclidean-orthogonal to their lowered forms and to one coordinate axis, the first nonzero one
/// and the first not parallel to it. `None` when W has no two (u1, u2 dependent).
fn direction_basis(u1: &Event, u2: &Event) -> Option<(Event, Event)> {
    let (a, b) = (lower(u1), lower(u2));
    // The 2x2 minors of the two rows: each vector's coordinates are among them, up to sign.
    let minor = |i: usize, j: usize| a[i].mul(&b[j]).sub(&a[j].mul(&b[i]));
    // Only p_ij with i < j are read.
    let minors: [[Dyadic; 4]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|j| if i < j { minor(i, j) } else { Dyadic::zero() }));
    let mut candidates = (0..4).map(|k| orthogonal_with_axis(&minors, k));
    let nonzero = |v: &Event| v.iter().any(|x| x.sign() != Ordering::Equal);
    let first = candidates.find(|v| nonzero(v))?;
    let parallel = |v: &Event| {
        (0..4).all(|i| (i + 1..4).all(|j| first[i].mul(&v[j]).sub(&first[j].mul(&v[i])).sign() == Ordering::Equal))
    };
    let second = candidates.find(|v| nonzero(v) && !parallel(v))?;
    Some((first, second))
}

/// The vector v with v·x = det[a; b; e_k; x] (`cross4` of the rows a, b and the axis e_k), from
/// the minors p_ij = a_i b_j − a_j b_i: expanding along the axis row leaves, in coordinate m ≠ k,
/// (−1)^(m+1) (−1)^q p_ij, with q the place of k among the coordinates other than m and i < j
/// the two left; coordinate k is 0.
fn orthogonal_with_axis(p: &[[Dyadic; 4]; 4], k: usize) -> Event {
    std::array::from_fn(|m| {
        if m == k {
            return Dyadic::zero();
        }
        let others: Vec<usize> = (0..4).filter(|&c| c != m).collect();
        let q = others.iter().position(|&c| c == k).unwrap();
        let rest: Vec<usize> = others.into_iter().filter(|&c| c != k).collect();
        let value = p[rest[0]][rest[1]].clone();
        if (m + 1 + q) % 2 == 1 { value.neg() } else { value }
    })
}

/// A timelike vector of a Lorentzian plane spanned by `w1`, `w2` with η-Gram entries g: a basis
/// vector when one is timelike, else [`across`], whose square is g11 (g11 g22 − g12²) < 0
/// (both basis vectors spacelike or null: g11 = 0 makes w1 itself null, hence causal).
fn timelike_in(w1: &Event, w2: &Event, g11: &Dyadic, g12: &Dyadic, g22: &Dyadic) -> Event {
    match (g11.sign(), g22.sign()) {
        (Ordering::Less, _) | (Ordering::Equal, _) => w1.clone(),
        (_, Ordering::Less) => w2.clone(),
        _ => across(w1, w2, g11, g12),
    }
}

/// The null direction of a degenerate plane spanned by `w1`, `w2`: the kernel of its Gram
/// matrix, [`across`] when g11 ≠ 0, else w1 itself (then g12 = 0 too).
fn null_in(w1: &Event, w2: &Event, g11: &Dyadic, g12: &Dyadic) -> Event {
    if g11.sign() == Ordering::Equal {
        return w1.clone();
    }
    across(w1, w2, g11, g12)
}

/// g11 w2 − g12 w1: the vector of the plane η-orthogonal to w1.
fn across(w1: &Event, w2: &Event, g11: &Dyadic, g12: &Dyadic) -> Event {
    std::array::from_fn(|k| g11.mul(&w2[k]).sub(&g12.mul(&w1[k])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagram::{Diagram, EdgeKind, NONE};
    use crate::splitmix::SplitMix;

    /// The minors' shortcut is `cross4` with an axis row, on random rows.
    #[test]
    fn axis_vectors_are_the_generalised_cross_products() {
        let mut rng = SplitMix(7);
        for _ in 0..50 {
            let row = |rng: &mut SplitMix| -> Event { std::array::from_fn(|_| Dyadic::from_f64(rng.range(-3.0, 3.0)).unwrap()) };
            let (a, b) = (row(&mut rng), row(&mut rng));
            let minors: [[Dyadic; 4]; 4] =
                std::array::from_fn(|i| std::array::from_fn(|j| a[i].mul(&b[j]).sub(&a[j].mul(&b[i]))));
            for k in 0..4 {
                let axis: Event = std::array::from_fn(|j| Dyadic::from_f64(if j == k { 1.0 } else { 0.0 }).unwrap());
                let want = crate::exact_sphere::cross4(&[a.clone(), b.clone(), axis]);
                let got = orthogonal_with_axis(&minors, k);
                for m in 0..4 {
                    assert_eq!(got[m].sub(&want[m]).sign(), Ordering::Equal, "k {k}, coordinate {m}");
                }
            }
        }
    }

    /// The edges the tracer found between twins, and its rays from twinned vertices, agree with
    /// the predicate: an edge of a vertex's gates that runs to its twin has the twin ahead, and
    /// one that runs to infinity has it behind (it could not pass the twin).
    #[test]
    fn agrees_with_the_tracer_at_twinned_vertices() {
        let (mut segments, mut rays) = (0, 0);
        // Molecular density, and small sets of very unequal balls, whose hull vertices have twins.
        let dense = (1..=4u64).map(|seed| (seed, 300, 17.5, 1.2, 1.9));
        let sets = dense.chain((1..=60u64).map(|seed| (seed, 12, 10.0, 0.1, 4.0)));
        for (seed, n, side, r_lo, r_hi) in sets {
            let mut rng = SplitMix(seed);
            let balls: Vec<Ball> = (0..n)
                .map(|_| {
                    let c = [rng.range(0.0, side), rng.range(0.0, side), rng.range(0.0, side)];
                    Ball::new(c, rng.range(r_lo, r_hi))
                })
                .collect();
            let d = Diagram::build(&balls, &crate::Options::default()).unwrap();
            let vs = d.vertices();
            for (k, e) in d.edges().iter().enumerate().filter(|(_, e)| e.start != NONE) {
                let v = vs[e.start as usize];
                let start = *v.balls.iter().find(|b| !e.gates.contains(b)).unwrap();
                let ahead = || twin_is_ahead(e.gates.map(|g| &balls[g as usize]), &balls[start as usize]);
                let twinned = |i: usize| vs.iter().enumerate().any(|(j, w)| j != i && w.balls == vs[i].balls);
                match d.edge_kind(k) {
                    EdgeKind::Segment if e.end != NONE && vs[e.end as usize].balls == v.balls => {
                        assert_eq!(ahead(), Some(true), "segment {k} between twins {:?}", v.balls);
                        segments += 1;
                    }
                    EdgeKind::Ray if twinned(e.start as usize) => {
                        assert_eq!(ahead(), Some(false), "ray {k} from a twinned vertex {:?}", v.balls);
                        rays += 1;
                    }
                    _ => {}
                }
            }
        }
        assert!(segments > 0 && rays > 0, "{segments} segments between twins, {rays} rays from twins");
    }
}
