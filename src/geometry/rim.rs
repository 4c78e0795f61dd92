//! The rim of a clipped face: the curve where its sheet meets the bound sphere, in the sheet's
//! canonical xy-plane, and the closing of open boundary chains along it.
//!
//! # Approximation
//!
//! The part of the sheet inside the bound sphere projects to the region `D` of the xy-plane
//! where `g(x, y) = |(x, y, z(x, y)) − C|² − R² < 0` (C, R: the bound in canonical
//! coordinates). `D` is taken to be star-shaped around an origin `o` inside it (the mean of the
//! face's boundary samples when that lies in `D`): the rim point in direction θ is found by
//! bisection of `g` along the ray from `o`, to full double precision, so every rim sample is on
//! the sheet and on the sphere. Between samples the rim is replaced by chords; samples are
//! spaced so that their 3D chords are at most `max_edge_length` (at least 64 per rim). This
//! holds whenever the bound contains the face's vertices and closed edges with room to spare,
//! as for any bound of a few times the scene's size; a bound that cuts through the scene can
//! break star-shapedness, and then parts of the rim are misplaced.
//!
//! Open chains end on the rim. Consecutive chain ends (by angle around `o`) delimit rim arcs
//! that are alternately inside and outside the face; which parity is inside is decided by the
//! membership margins of all arc midpoints together, so one ambiguous arc cannot flip it.

use std::f64::consts::TAU;

use super::face_boundary::Point2;
use super::sheet::BisectorSheet;
use super::triangulate::Polyline;
use super::Bound;

/// The rim of one sheet in one bound, seen from an origin inside it.
pub struct Rim<'a> {
    sheet: &'a BisectorSheet,
    centre: [f64; 3],
    radius: f64,
    origin: Point2,
}

/// A point of a polyline that ends on the rim, with its angle around the rim's origin.
#[derive(Clone, Copy, Debug)]
struct RimEnd {
    angle: f64,
    point: Point2,
}

impl<'a> Rim<'a> {
    /// The rim of `sheet` in `bound`, seen from the mean of `seeds` (or from the sheet point
    /// below the bound's centre); `None` when neither lies inside the bound, i.e. the sheet
    /// does not reach into it as far as the rim construction can tell.
    pub fn new(sheet: &'a BisectorSheet, bound: &Bound, seeds: &[Point2]) -> Option<Rim<'a>> {
        let centre = sheet.frame().to_canonical(bound.center);
        let mut rim = Rim {
            sheet,
            centre,
            radius: bound.radius,
            origin: [centre[0], centre[1]],
        };
        if !seeds.is_empty() {
            let n = seeds.len() as f64;
            let mean = seeds.iter().fold([0.0, 0.0], |m, p| [m[0] + p[0] / n, m[1] + p[1] / n]);
            if rim.excess(mean) < 0.0 {
                rim.origin = mean;
                return Some(rim);
            }
        }
        (rim.excess(rim.origin) < 0.0).then_some(rim)
    }

    /// `g`: negative inside the bound sphere, zero on the rim.
    fn excess(&self, p: Point2) -> f64 {
        let q = self.sheet.lift_canonical(p[0], p[1]);
        let d = [q[0] - self.centre[0], q[1] - self.centre[1], q[2] - self.centre[2]];
        (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - self.radius * self.radius
    }

    fn angle_of(&self, p: Point2) -> f64 {
        (p[1] - self.origin[1]).atan2(p[0] - self.origin[0]).rem_euclid(TAU)
    }

    fn along(&self, angle: f64, t: f64) -> Point2 {
        [self.origin[0] + t * angle.cos(), self.origin[1] + t * angle.sin()]
    }

    /// The rim point in direction `angle` from the origin: bisection of `g` along the ray.
    pub fn point_at(&self, angle: f64) -> Point2 {
        let (mut lo, mut hi) = (0.0, self.radius.max(f64::MIN_POSITIVE));
        let mut guard = 0;
        while self.excess(self.along(angle, hi)) < 0.0 && guard < 1100 {
            (lo, hi, guard) = (hi, 2.0 * hi, guard + 1);
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.excess(self.along(angle, mid)) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        self.along(angle, lo)
    }

    /// Rim samples at equal angles, as many as make their 3D chords at most `spacing`.
    fn samples(&self, spacing: f64) -> Vec<(f64, Point2)> {
        let coarse = self.uniform(64);
        let length: f64 = (0..coarse.len())
            .map(|k| self.chord_3d(coarse[k].1, coarse[(k + 1) % coarse.len()].1))
            .sum();
        // 1.25: the longest chord of equal angles exceeds the mean one when D is elongated.
        let n = (1.25 * length / spacing).ceil();
        if n.is_finite() && n as usize > coarse.len() {
            self.uniform(n as usize)
        } else {
            coarse
        }
    }

    fn uniform(&self, n: usize) -> Vec<(f64, Point2)> {
        (0..n)
            .map(|k| {
                let angle = TAU * k as f64 / n as f64;
                (angle, self.point_at(angle))
            })
            .collect()
    }

    fn chord_3d(&self, p: Point2, q: Point2) -> f64 {
        let (a, b) = (self.sheet.lift(p[0], p[1]), self.sheet.lift(q[0], q[1]));
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    /// The whole rim as one closed polyline.
    pub fn whole(&self, spacing: f64) -> Polyline {
        Polyline {
            points: self.samples(spacing).into_iter().map(|(_, p)| p).collect(),
            closed: true,
            rim: true,
        }
    }

    /// Whether most of the rim is inside the face (`margin > 0`): for a face whose boundary
    /// has no open chain, this tells an unbounded face (with holes) from a bounded one.
    pub fn mostly_inside(&self, margin: impl Fn(Point2) -> f64) -> bool {
        let inside = self.uniform(16).iter().filter(|(_, p)| margin(*p) > 0.0).count();
        inside > 8
    }

    /// The rim arcs that, with the open `chains`, close the face's boundary inside the bound.
    /// `None` when no arc between the chains' ends lies in the face: a face of zero area (its
    /// chains run along one another, as between two balls of a tie), which has nothing inside.
    pub fn closing_arcs(
        &self,
        chains: &[Vec<Point2>],
        spacing: f64,
        margin: impl Fn(Point2) -> f64,
    ) -> Option<Vec<Polyline>> {
        let mut ends: Vec<RimEnd> = chains
            .iter()
            .flat_map(|c| [c.first(), c.last()])
            .flatten()
            .map(|&point| RimEnd {
                angle: self.angle_of(point),
                point,
            })
            .collect();
        ends.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        let samples = self.samples(spacing);
        let arcs: Vec<Polyline> = (0..ends.len())
            .map(|j| self.arc(ends[j], ends[(j + 1) % ends.len()], &samples))
            .collect();
        let margins: Vec<f64> = (0..ends.len())
            .map(|j| margin(self.point_at(mid_angle(ends[j].angle, ends[(j + 1) % ends.len()].angle))))
            .collect();
        if !margins.iter().any(|&m| m > 0.0) {
            return None;
        }
        let keep = select_alternating(&margins);
        Some(arcs.into_iter().zip(keep).filter_map(|(a, k)| k.then_some(a)).collect())
    }

    /// The rim from `from` counterclockwise to `to`, through the samples between them.
    fn arc(&self, from: RimEnd, to: RimEnd, samples: &[(f64, Point2)]) -> Polyline {
        let span = (to.angle - from.angle).rem_euclid(TAU);
        let span = if span == 0.0 { TAU } else { span };
        // Samples closer than a third of their own spacing to an end would make slivers.
        let gap = TAU / samples.len() as f64 / 3.0;
        let mut points = vec![from.point];
        let mut inner: Vec<(f64, Point2)> = samples
            .iter()
            .map(|&(a, p)| ((a - from.angle).rem_euclid(TAU), p))
            .filter(|&(offset, _)| offset > gap && offset < span - gap)
            .collect();
        inner.sort_by(|a, b| a.0.total_cmp(&b.0));
        points.extend(inner.into_iter().map(|(_, p)| p));
        points.push(to.point);
        Polyline {
            points,
            closed: false,
            rim: true,
        }
    }
}

/// The angle halfway from `a` counterclockwise to `b`.
fn mid_angle(a: f64, b: f64) -> f64 {
    let span = (b - a).rem_euclid(TAU);
    let span = if span == 0.0 { TAU } else { span };
    a + 0.5 * span
}

/// Which arcs to keep. With an even number of arcs they alternate, and the parity with the
/// larger total margin wins; otherwise (an inconsistent boundary) each arc goes by its own sign.
fn select_alternating(margins: &[f64]) -> Vec<bool> {
    if margins.len() % 2 != 0 {
        return margins.iter().map(|&m| m > 0.0).collect();
    }
    let clamp = |m: f64| if m.is_finite() { m } else { m.signum() * f64::MAX / 4.0 };
    let even_score: f64 = margins
        .iter()
        .enumerate()
        .map(|(j, &m)| if j % 2 == 0 { clamp(m) } else { -clamp(m) })
        .sum();
    (0..margins.len()).map(|j| (j % 2 == 0) == (even_score > 0.0)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Ball;

    fn plane_sheet() -> BisectorSheet {
        BisectorSheet::for_balls(&Ball::new([0.0, 0.0, -1.0], 0.5), &Ball::new([0.0, 0.0, 1.0], 0.5))
            .unwrap()
    }

    #[test]
    fn rim_of_a_plane_is_the_great_circle() {
        let sheet = plane_sheet();
        let bound = Bound {
            center: [0.0, 0.0, 0.0],
            radius: 10.0,
        };
        let rim = Rim::new(&sheet, &bound, &[[3.0, 1.0]]).unwrap();
        for a in [0.0, 1.0, 4.0] {
            let p = rim.point_at(a);
            assert!(((p[0] * p[0] + p[1] * p[1]).sqrt() - 10.0).abs() < 1e-12);
        }
        let whole = rim.whole(0.1);
        assert!(whole.points.len() >= (TAU * 10.0 / 0.1) as usize);
    }

    #[test]
    fn alternation_follows_the_total_margin() {
        assert_eq!(select_alternating(&[1.0, -2.0, 0.5, 0.1]), [true, false, true, false]);
        assert_eq!(select_alternating(&[-1.0, 2.0]), [false, true]);
        assert_eq!(select_alternating(&[1.0, -1.0, 1.0]), [true, false, true]);
    }

    #[test]
    fn a_sheet_outside_the_bound_has_no_rim() {
        let sheet = plane_sheet();
        let bound = Bound {
            center: [0.0, 0.0, 5.0],
            radius: 1.0,
        };
        assert!(Rim::new(&sheet, &bound, &[]).is_none());
    }
}
