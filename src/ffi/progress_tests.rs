//! Tests of the progress callback of `evd_build`, called as C would.

use std::ffi::CStr;
use std::os::raw::{c_int, c_void};
use std::ptr;

use super::*;
use evd_status::*;

/// What a test callback sees through `user_data`: the reports, and after how many it cancels.
struct Log {
    reports: Vec<evd_progress>,
    cancel_after: usize,
}

unsafe extern "C" fn record(p: *const evd_progress, user_data: *mut c_void) -> c_int {
    // SAFETY: the tests pass a `Log` as user data; `p` is valid during the call.
    let log = unsafe { &mut *user_data.cast::<Log>() };
    log.reports.push(unsafe { *p });
    c_int::from(log.reports.len() >= log.cancel_after)
}

/// `n` balls at about protein density (a small LCG, the same set every run): enough for
/// thousands of edges, so that reports come from within the tracing too.
fn random_balls(n: usize) -> Vec<evd_ball> {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = || {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let side = (n as f64 * 10.0).cbrt();
    (0..n)
        .map(|_| evd_ball { x: side * next(), y: side * next(), z: side * next(), r: 1.2 + 0.7 * next() })
        .collect()
}

/// Builds with the recording callback; returns the status, the diagram (or NULL) and the log.
fn build_logged(balls: &[evd_ball], cancel_after: usize) -> (evd_status, *mut evd_diagram, Log) {
    let mut log = Log { reports: Vec::new(), cancel_after };
    let mut o = evd_options::defaults();
    o.progress = Some(record);
    o.user_data = ptr::addr_of_mut!(log).cast();
    let mut d = ptr::null_mut();
    let s = unsafe { evd_build(balls.as_ptr(), balls.len(), &o, &mut d) };
    (s, d, log)
}

fn counts(d: *const evd_diagram) -> evd_counts {
    let mut c = evd_counts::default();
    assert_eq!(unsafe { evd_diagram_counts(d, &mut c) }, EVD_OK);
    c
}

#[test]
fn reports_are_monotone_and_end_with_the_counts() {
    let balls = random_balls(1500);
    let (s, d, log) = build_logged(&balls, usize::MAX);
    assert_eq!(s, EVD_OK);
    let r = &log.reports;
    assert!(r.windows(2).all(|w| w[0].stage <= w[1].stage && w[0].fraction <= w[1].fraction));
    assert!(r.windows(2).all(|w| w[0].vertices <= w[1].vertices || w[1].stage == EVD_STAGE_DONE));
    assert!(r.iter().all(|p| (0.0..=1.0).contains(&p.fraction) && p.balls == balls.len()));
    let tracing = r.iter().filter(|p| p.stage == EVD_STAGE_TRACING).count();
    assert!(tracing >= 3, "{tracing} reports while tracing");
    let (last, rest) = r.split_last().unwrap();
    assert!(rest.iter().all(|p| p.fraction < 1.0 && p.stage != EVD_STAGE_DONE));
    let c = counts(d);
    assert_eq!((last.stage, last.fraction, last.vertices, last.edges), (EVD_STAGE_DONE, 1.0, c.vertices, c.edges));
    unsafe { evd_diagram_free(d) };
}

#[test]
fn nonzero_cancels_and_a_new_build_is_unaffected() {
    let balls = random_balls(1500);
    for cancel_after in [1, 2, 4] {
        let (s, d, log) = build_logged(&balls, cancel_after);
        assert_eq!(s, EVD_ERR_CANCELLED, "after {cancel_after}");
        assert!(d.is_null());
        assert_eq!(log.reports.len(), cancel_after, "no call after the cancelling one");
        let msg = unsafe { CStr::from_ptr(evd_last_error()) }.to_str().unwrap().to_owned();
        assert!(msg.contains("cancelled"), "{msg}");
    }
    let (s, d, _) = build_logged(&balls, usize::MAX);
    let mut plain = ptr::null_mut();
    assert_eq!(s, EVD_OK);
    assert_eq!(unsafe { evd_build(balls.as_ptr(), balls.len(), ptr::null(), &mut plain) }, EVD_OK);
    assert_eq!(counts(d), counts(plain));
    unsafe { evd_diagram_free(d) };
    unsafe { evd_diagram_free(plain) };
}

#[test]
fn invalid_input_fails_before_any_report() {
    let mut balls = random_balls(10);
    balls[3].r = -1.0;
    let (s, d, log) = build_logged(&balls, usize::MAX);
    assert_eq!((s, d.is_null(), log.reports.len()), (EVD_ERR_NEGATIVE_RADIUS, true, 0));
}

#[test]
fn an_empty_build_reports_its_start_and_end() {
    let (s, d, log) = build_logged(&[], usize::MAX);
    assert_eq!(s, EVD_OK);
    let stages: Vec<u32> = log.reports.iter().map(|p| p.stage).collect();
    assert_eq!(stages.first(), Some(&EVD_STAGE_PREPARING));
    assert_eq!(stages.last(), Some(&EVD_STAGE_DONE));
    unsafe { evd_diagram_free(d) };
}
