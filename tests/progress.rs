//! Progress reports and cancellation of `Diagram::build_with_progress`.

mod common;

use common::{molecular_balls, Rng};
use evd::{Ball, Diagram, Error, Flow, Options, Progress, Stage};

fn balls() -> Vec<Ball> {
    molecular_balls(&mut Rng::new(7), 3000)
}

/// Builds while recording every report; cancels at report `cancel_at` (0-based) if given.
fn build_recorded(balls: &[Ball], cancel_at: Option<usize>) -> (Result<Diagram, Error>, Vec<Progress>) {
    let mut seen = Vec::new();
    let mut observer = |p: Progress| {
        seen.push(p);
        if Some(seen.len() - 1) == cancel_at {
            Flow::Cancel
        } else {
            Flow::Continue
        }
    };
    let result = Diagram::build_with_progress(balls, &Options::default(), &mut observer);
    (result, seen)
}

fn same_diagram(a: &Diagram, b: &Diagram) -> bool {
    a.vertices() == b.vertices()
        && a.edges() == b.edges()
        && a.faces() == b.faces()
        && a.ball_info() == b.ball_info()
        && a.face_edge_list() == b.face_edge_list()
        && a.ball_face_list() == b.ball_face_list()
}

#[test]
fn reports_are_monotone_and_end_with_the_diagrams_counts() {
    let balls = balls();
    let (d, seen) = build_recorded(&balls, None);
    let d = d.unwrap();
    for w in seen.windows(2) {
        assert!(w[0].stage <= w[1].stage, "{w:?}");
        assert!(w[0].fraction <= w[1].fraction, "{w:?}");
        if w[1].stage != Stage::Done {
            assert!(w[0].vertices <= w[1].vertices && w[0].edges <= w[1].edges, "{w:?}");
        }
    }
    let (last, rest) = seen.split_last().unwrap();
    assert!(rest.iter().all(|p| (0.0..1.0).contains(&p.fraction) && p.stage != Stage::Done));
    assert!(seen.iter().all(|p| p.balls == balls.len()));
    assert_eq!((last.stage, last.fraction), (Stage::Done, 1.0));
    assert_eq!((last.vertices, last.edges), (d.vertices().len(), d.edges().len()));
    // Every stage is announced, and the tracing is reported from within, not only at its ends.
    for stage in [Stage::Preparing, Stage::Tracing, Stage::Completing, Stage::Assembling] {
        assert!(seen.iter().any(|p| p.stage == stage), "{stage:?} missing");
    }
    let within = seen.iter().filter(|p| p.stage == Stage::Tracing && p.edges > 0).count();
    assert!(within as f64 >= 0.5 * d.edges().len() as f64 / evd::REPORT_EVERY as f64, "{within} reports");
}

#[test]
fn the_estimate_is_near_the_truth_for_molecular_input() {
    // The fraction rests on about 13 edges a ball: on molecular-like input the tracing should
    // end between half and all of its share, not stall early or sit at its cap from the start.
    let (d, seen) = build_recorded(&balls(), None);
    let per_ball = d.unwrap().edges().len() as f64 / 3000.0;
    let end_of_tracing = seen.iter().filter(|p| p.stage == Stage::Tracing).map(|p| p.fraction).fold(0.0, f64::max);
    assert!(end_of_tracing > 0.45 && end_of_tracing < 0.80, "{end_of_tracing} with {per_ball} edges a ball");
}

#[test]
fn cancel_returns_the_error_and_a_new_build_is_the_plain_one() {
    let balls = balls();
    let plain = Diagram::build(&balls, &Options::default()).unwrap();
    let (_, all) = build_recorded(&balls, None);
    // The first report, one within the tracing, and the last report that can still cancel.
    for at in [0, all.len() / 2, all.len() - 2] {
        let (result, seen) = build_recorded(&balls, Some(at));
        assert_eq!(result.unwrap_err(), Error::Cancelled, "cancelled at report {at}");
        assert_eq!(seen.len(), at + 1, "no report after the cancelling one");
        let (again, _) = build_recorded(&balls, None);
        assert!(same_diagram(&again.unwrap(), &plain), "after cancelling at {at}");
    }
}

#[test]
fn cancelling_when_done_is_too_late() {
    let balls = balls();
    let (_, all) = build_recorded(&balls, None);
    let (result, _) = build_recorded(&balls, Some(all.len() - 1));
    assert!(result.is_ok());
}

#[test]
fn invalid_input_fails_before_any_report() {
    let bad = [Ball::new([0.0, 0.0, 0.0], f64::NAN)];
    let (result, seen) = build_recorded(&bad, None);
    assert_eq!(result.unwrap_err(), Error::NonFinite { index: 0 });
    assert!(seen.is_empty());
}
