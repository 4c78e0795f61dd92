//! Stage 8 of the check: vertex-less pieces are whole. An edge-less face has no boundary, so it
//! must be the whole bisector sheet of its balls; a Line or Closed edge has no vertex, so it must
//! be the whole trisector of its gates, of the conic type its kind implies, crossing the gates'
//! centre plane.
//!
//! The sheet is sampled out to `1e4·L` from its axis ([`sheet_samples`]), the trisector to
//! `1e4·L` above and below the centre plane ([`trisector_samples`]); each sample must be free of
//! [`Intruders`].

use super::intruder::Intruders;
use super::report::{fail, Report};
use super::sheet::sheet_samples;
use super::trisector::{trisector_samples, TriFrame};
use super::{Context, CONIC_TOL};
use crate::diagram::EdgeKind;

/// Stage 8 (see the module docs).
pub(super) fn check_vertexless(ctx: &Context, intruders: &Intruders, r: &mut Report) {
    let d = ctx.d;
    let balls = ctx.balls;
    let scale = ctx.scale;
    // An edge-less face has no boundary, so it is the whole bisector sheet of its two balls;
    // a Line or Closed edge has no vertex, so it is the whole trisector of its gates. Sample
    // points of both must have no other ball closer (same tolerance as vertices).
    for (f, face) in d.faces.iter().enumerate() {
        if !d.face_edges(f).is_empty() {
            continue;
        }
        let [a, b] = face.balls;
        for (p, t) in sheet_samples(&balls[a as usize], &balls[b as usize], scale) {
            if let Some((j, slack)) = intruders.worst(p, t, &face.balls) {
                fail!(
                    r,
                    "face {f} {:?}: edge-less, so the whole bisector sheet, but ball {j} is closer at its point {:?} (distance {t:.6e}, by {:.2e})",
                    face.balls,
                    p,
                    -slack
                );
                break;
            }
        }
    }
    for (k, e) in d.edges.iter().enumerate() {
        let kind = d.edge_kind(k);
        if !matches!(kind, EdgeKind::Line | EdgeKind::Closed) {
            continue;
        }
        let g = e.gates.map(|i| &balls[i as usize]);
        let Some(samples) = trisector_samples(g, scale) else {
            continue;
        };
        let form = TriFrame::new(g).map(|f| f.form()).unwrap_or(0.0);
        if (kind == EdgeKind::Closed && form < -CONIC_TOL) || (kind == EdgeKind::Line && form > CONIC_TOL)
        {
            fail!(
                r,
                "edge {k} {:?} {:?}: the trisector of its gates is {} (form {form:.3e})",
                e.gates,
                kind,
                if form > 0.0 {
                    "an ellipse"
                } else {
                    "a hyperbola branch"
                }
            );
        }
        if !samples.iter().any(|s| s.2 == 0.0) {
            fail!(r, "edge {k} {:?} {:?}: the trisector of its gates does not cross their centre plane (no such edge)", e.gates, kind);
            continue;
        }
        for (p, t, _) in samples {
            if let Some((j, slack)) = intruders.worst(p, t, &e.gates) {
                fail!(
                    r,
                    "edge {k} {:?} {:?}: vertex-less, so the whole trisector, but ball {j} is closer at its point {:?} (distance {t:.6e}, by {:.2e})",
                    e.gates,
                    kind,
                    p,
                    -slack
                );
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::ball::Ball;
    use crate::check::fixtures::{assemble, expect_ok, expect_violation, triangle};
    use crate::check::scene_scale;
    use crate::check::sheet::sheet_samples;
    use crate::check::trisector::trisector_samples;
    use crate::check::vec3::{cross, norm, sub};
    use crate::diagram::NONE;

    #[test]
    fn vertexless_pieces_are_sampled() {
        expect_ok(&triangle(vec![]));
        // A ball far above the triangle's plane, on its trisector line (equal radii: the line
        // through the circumcentre along the normal), takes part of the edge.
        let d = triangle(vec![]);
        let n = cross(
            sub(d.balls[1].center, d.balls[0].center),
            sub(d.balls[2].center, d.balls[0].center),
        );
        let nn = norm(n);
        let samples = trisector_samples(
            [&d.balls[0], &d.balls[1], &d.balls[2]],
            scene_scale(&d.balls),
        )
        .unwrap();
        let (p0, t0, _) = samples.iter().find(|s| s.2 == 0.0).copied().unwrap();
        assert!(t0 > 0.0);
        for &(p, t, _) in &samples {
            for b in &d.balls {
                assert!(
                    (norm(sub(p, b.center)) - b.radius - t).abs() < 1e-9,
                    "trisector sample off: {p:?}"
                );
            }
        }
        let far = [
            p0[0] + n[0] / nn * 30.0,
            p0[1] + n[1] / nn * 30.0,
            p0[2] + n[2] / nn * 30.0,
        ];
        let d = triangle(vec![Ball::new(far, 1.0)]);
        expect_violation(&d, "vertex-less, so the whole trisector");

        // Two balls with an edge-less face and a third ball sitting on that sheet.
        let two = |extra: Vec<Ball>| {
            let mut balls = vec![Ball::new([0.0; 3], 1.0), Ball::new([3.0, 0.0, 0.0], 1.5)];
            let m = extra.len();
            balls.extend(extra);
            assemble(
                balls,
                vec![],
                vec![],
                vec![([0, 1], vec![])],
                vec![NONE; 2 + m],
                vec![false; 2 + m],
                0,
            )
        };
        let samples = sheet_samples(
            &Ball::new([0.0; 3], 1.0),
            &Ball::new([3.0, 0.0, 0.0], 1.5),
            5.0,
        );
        for &(p, t) in &samples {
            let da = norm(p) - 1.0;
            let db = norm(sub(p, [3.0, 0.0, 0.0])) - 1.5;
            assert!(
                (da - t).abs() < 1e-9 && (db - t).abs() < 1e-9,
                "sheet sample off: {p:?} {da} {db}"
            );
        }
        expect_violation(
            &two(vec![Ball::new([1.25, 0.0, 0.0], 0.2)]),
            "edge-less, so the whole bisector sheet",
        );
        // A far ball does not disturb the sample near the centre... but the sheet is infinite:
        // one far away on the sheet does.
        expect_violation(
            &two(vec![Ball::new([1.25, 50.0, 0.0], 2.0)]),
            "edge-less, so the whole bisector sheet",
        );
    }
}
