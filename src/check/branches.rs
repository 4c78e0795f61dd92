//! Stage 9 of the check: segments and rays on hyperbola-branch trisectors. Such a trisector is a
//! graph over the height above the gates' centre plane, so the inside of a segment is the
//! heights between its ends' (sampled at 1/4, 1/2, 3/4), and a ray must be free of
//! [`Intruders`] in one of the two height directions out to `1e3·L`. A ray on an ellipse, or on
//! the circle of gates with exactly collinear centres, is an error; segments on ellipses are not
//! sampled (two arcs join the same two points).

use super::intruder::Intruders;
use super::report::{fail, Report};
use super::trisector::TriFrame;
use super::vec3::exactly_collinear;
use super::{Context, CONIC_TOL};
use crate::diagram::EdgeKind;

/// Stage 9 (see the module docs).
pub(super) fn check_branches(ctx: &Context, intruders: &Intruders, r: &mut Report) {
    let d = ctx.d;
    let balls = ctx.balls;
    let scale = ctx.scale;
    // A hyperbola-branch trisector is a graph over the height above the gates' centre plane, so
    // the inside of a segment is exactly the heights between its vertices' heights: sample
    // them. A ray leaves its vertex towards one of the two height directions, which must be free
    // all the way (sampled). Rays cannot lie on ellipses. (Arcs of ellipses are not sampled: two
    // arcs join the same two points.)
    for (k, e) in d.edges.iter().enumerate() {
        let kind = d.edge_kind(k);
        if !matches!(kind, EdgeKind::Segment | EdgeKind::Ray) {
            continue;
        }
        let g = e.gates.map(|i| &balls[i as usize]);
        let Some(f) = TriFrame::new(g) else {
            // Collinear centres: the trisector is a circle about their axis (or nothing).
            if kind == EdgeKind::Ray && exactly_collinear(g[0].center, g[1].center, g[2].center) {
                fail!(r, "edge {k} {:?} Ray: its gates' centres are collinear, so the trisector is a circle", e.gates);
            }
            continue;
        };
        let form = f.form();
        if kind == EdgeKind::Ray && form > CONIC_TOL {
            fail!(
                r,
                "edge {k} {:?} Ray: the trisector of its gates is an ellipse (form {form:.3e})",
                e.gates
            );
            continue;
        }
        if form > -CONIC_TOL {
            continue;
        }
        let ha = f.height(d.vertices[e.start as usize].center);
        if kind == EdgeKind::Segment {
            let hb = f.height(d.vertices[e.end as usize].center);
            'samples: for frac in [0.25, 0.5, 0.75] {
                for (p, t) in f.at(ha + frac * (hb - ha)) {
                    if let Some((j, slack)) = intruders.worst(p, t, &e.gates) {
                        fail!(
                            r,
                            "edge {k} {:?} Segment {}-{}: ball {j} is closer inside it, at {:?} (distance {t:.6e}, by {:.2e})",
                            e.gates,
                            e.start,
                            e.end,
                            p,
                            -slack
                        );
                        break 'samples;
                    }
                }
            }
        } else {
            let mut blocked = Vec::new();
            for sign in [1.0, -1.0] {
                let mut hit = None;
                'dir: for hf in [0.05, 0.3, 1.0, 3.0, 10.0, 100.0, 1e3] {
                    for (p, t) in f.at(ha + sign * hf * scale) {
                        if let Some((j, _)) = intruders.worst(p, t, &e.gates) {
                            hit = Some((j, p));
                            break 'dir;
                        }
                    }
                }
                blocked.push(hit);
            }
            if blocked.iter().all(|b| b.is_some()) {
                fail!(
                    r,
                    "edge {k} {:?} Ray from {}: neither way from the vertex is free to infinity (ball {} at {:?}, ball {} at {:?})",
                    e.gates,
                    e.start,
                    blocked[0].unwrap().0,
                    blocked[0].unwrap().1,
                    blocked[1].unwrap().0,
                    blocked[1].unwrap().1
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::ball::Ball;
    use crate::check::fixtures::{big_brothers, expect_ok, expect_violation, triangle};
    use crate::check::scene_scale;
    use crate::check::trisector::TriFrame;
    use crate::check::vec3::{norm, sub};
    use crate::diagram::{BallInfo, Diagram, Edge, EdgeKind, NONE};

    /// Adds a visible ball that takes part in nothing (the diagram is then wrong near it).
    fn with_intruder(d: &Diagram, b: Ball) -> Diagram {
        let mut bad = d.clone();
        bad.balls.push(b);
        bad.ball_info.push(BallInfo::new(NONE, false, false));
        bad.ball_faces.start.push(bad.ball_faces.items.len() as u32);
        bad
    }

    /// Four balls with collinear centres but one, whose double sphere the perturbation parts in
    /// two: the circle about the three collinear centres runs from one parted sphere round to
    /// the other. Cut open into a ray (as the tracer once made it, two rays), it is an error.
    #[test]
    fn a_ray_on_a_circle_is_an_error() {
        let balls = [
            Ball::new([0.0, 3.0, 4.0], 1.0),
            Ball::new([1.0, 3.0, 3.0], 2.0),
            Ball::new([1.0, 3.0, 4.0], 1.5),
            Ball::new([1.0, 3.0, 5.0], 2.0),
        ];
        let d = Diagram::build(&balls, &crate::Options::default()).expect("build");
        expect_ok(&d);
        let round = d.edges.iter().position(|e| e.gates == [1, 2, 3]).expect("the circle's edge");
        assert_eq!(d.edge_kind(round), EdgeKind::Segment);
        let mut cut = d.clone();
        cut.edges[round].end = NONE;
        expect_violation(&cut, "the trisector is a circle");
    }

    #[test]
    fn segments_and_rays_are_sampled() {
        // A diagram from the tracer for a sparse set, then a ball dropped onto one of its edges.
        let mut z = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            (z >> 11) as f64 / (1u64 << 53) as f64
        };
        let balls: Vec<Ball> = (0..14)
            .map(|_| {
                Ball::new(
                    [next() * 10.0, next() * 10.0, next() * 10.0],
                    0.1 + 0.4 * next(),
                )
            })
            .collect();
        let d = Diagram::build(&balls, &crate::Options::default()).expect("build");
        expect_ok(&d);
        let scale = scene_scale(&d.balls);
        let frame = |e: &Edge| TriFrame::new(e.gates.map(|i| &d.balls[i as usize]));
        // A segment on a hyperbola branch with a positive distance inside.
        let mid = d
            .edges
            .iter()
            .enumerate()
            .filter(|&(k, _)| d.edge_kind(k) == EdgeKind::Segment)
            .map(|(_, e)| e)
            .filter_map(|e| {
                let f = frame(e)?;
                if f.form() > -1e-3 {
                    return None;
                }
                let ha = f.height(d.vertices[e.start as usize].center);
                let hb = f.height(d.vertices[e.end as usize].center);
                let mid = *f.at(0.5 * (ha + hb)).first()?;
                (mid.1 > 0.05).then_some(mid)
            })
            .next()
            .expect("a hyperbolic segment");
        expect_violation(
            &with_intruder(&d, Ball::new(mid.0, 0.0)),
            "is closer inside it",
        );
        // A ray on a hyperbola branch: block its free way far out.
        let (e, f) = d
            .edges
            .iter()
            .enumerate()
            .filter(|&(k, _)| d.edge_kind(k) == EdgeKind::Ray)
            .map(|(_, e)| e)
            .find_map(|e| frame(e).filter(|f| f.form() < -1e-3).map(|f| (*e, f)))
            .expect("a hyperbolic ray");
        let ha = f.height(d.vertices[e.start as usize].center);
        let mut placed = false;
        for sign in [1.0, -1.0] {
            let pts: Vec<_> = [0.05, 0.3, 1.0, 3.0, 10.0]
                .iter()
                .flat_map(|hf| f.at(ha + sign * hf * scale))
                .collect();
            let all_free = pts.iter().all(|(p, t)| {
                d.balls.iter().enumerate().all(|(j, b)| {
                    e.gates.contains(&(j as u32)) || norm(sub(*p, b.center)) - b.radius >= *t - 1e-9
                })
            });
            if all_free && !placed {
                let far = f.at(ha + sign * 10.0 * scale)[0];
                expect_violation(
                    &with_intruder(&d, Ball::new(far.0, 0.0)),
                    "neither way from the vertex is free",
                );
                placed = true;
            }
        }
        assert!(placed, "found the free way of the ray");
        // Kinds against conic types: a Line edge on an ellipse, a Closed edge on a hyperbola.
        let mut bb = big_brothers();
        bb.balls[2].center = [0.0, 0.3, 0.0]; // off the axis: an ellipse, not collinear
        assert!(
            TriFrame::new([&bb.balls[0], &bb.balls[1], &bb.balls[2]])
                .unwrap()
                .form()
                > 0.0
        );
        bb.closed_edges.clear();
        expect_violation(&bb, "is an ellipse");
        let mut tri = triangle(vec![]);
        tri.closed_edges = vec![0];
        expect_violation(&tri, "is a hyperbola branch");
    }
}
