//! Tests of the edge-geometry entry points, called as C would call them.

use std::ptr;

use super::tests::seven;
use super::*;
use crate::geometry::ConicKind;
use crate::{Ball, Bound, Diagram, EdgeKind, Options, Resolution};
use evd_status::*;

/// Unequal balls in general position, and three balls alone (one Closed edge, a circle).
fn scenes() -> Vec<Vec<evd_ball>> {
    let b = |x, y, z, r| evd_ball { x, y, z, r };
    vec![
        seven(),
        vec![
            b(-3.0, 0.0, 0.0, 2.5),
            b(3.0, 0.0, 0.0, 2.5),
            b(0.0, 0.0, 0.0, 0.3),
        ],
    ]
}

/// The C diagram and the same diagram built by the core.
fn build(balls: &[evd_ball]) -> (*mut evd_diagram, Diagram) {
    let mut d = ptr::null_mut();
    assert_eq!(
        unsafe { evd_build(balls.as_ptr(), balls.len(), ptr::null(), &mut d) },
        EVD_OK
    );
    let core: Vec<Ball> = balls.iter().map(Ball::from).collect();
    (d, Diagram::build(&core, &Options::default()).unwrap())
}

const CENTRE: [f64; 3] = [0.0, 0.0, 0.0];
const RADIUS: f64 = 20.0;

fn bound() -> Bound {
    Bound {
        center: CENTRE,
        radius: RADIUS,
    }
}

#[test]
fn conic_kinds_match_the_core() {
    for balls in scenes() {
        let (d, core) = build(&balls);
        for e in 0..core.edges().len() {
            let mut kind = u32::MAX;
            assert_eq!(
                unsafe { evd_diagram_edge_conic(d, e as u32, &mut kind) },
                EVD_OK
            );
            let want = core.edge_curve(e).unwrap().kind();
            assert_eq!(kind, want as u32, "edge {e}");
        }
        unsafe { evd_diagram_free(d) };
    }
    assert_eq!(ConicKind::Hyperbola as u32, EVD_CONIC_HYPERBOLA);
}

#[test]
fn beziers_arcs_and_polylines_match_the_core() {
    for balls in scenes() {
        let (d, core) = build(&balls);
        let res = Resolution {
            max_edge_length: 0.5,
            bound: bound(),
        };
        for e in 0..core.edges().len() {
            let mut out = [evd_bezier {
                p: [[f64::NAN; 3]; 3],
                w1: f64::NAN,
            }; 2];
            let mut count = usize::MAX;
            let s = unsafe { evd_diagram_edge_bezier(d, e as u32, out.as_mut_ptr(), &mut count) };
            if core.edge_kind(e) == EdgeKind::Segment {
                assert_eq!(s, EVD_OK);
                let want = core.edge_bezier(e).unwrap();
                assert_eq!(count, want.len());
                for (got, want) in out.iter().zip(&want) {
                    assert_eq!((got.p, got.w1), (want.p, want.w1));
                }
            } else {
                assert_eq!(
                    (s, count),
                    (EVD_ERR_INVALID_ARGUMENT, usize::MAX),
                    "edge {e}: outputs written on failure"
                );
            }

            let (mut arcs, mut len) = (ptr::null_mut(), usize::MAX);
            assert_eq!(
                unsafe {
                    evd_diagram_edge_arcs(d, e as u32, CENTRE.as_ptr(), RADIUS, &mut arcs, &mut len)
                },
                EVD_OK
            );
            let want = core.edge_curve(e).unwrap().arcs(&res);
            assert_eq!(len, want.len());
            let got = if len == 0 {
                &[][..]
            } else {
                unsafe { std::slice::from_raw_parts(arcs, len) }
            };
            assert!(got
                .iter()
                .zip(&want)
                .all(|(g, w)| g.p == w.p && g.w1 == w.w1));
            unsafe { evd_beziers_free(arcs, len) };

            let (mut xyz, mut points) = (ptr::null_mut(), usize::MAX);
            let s = unsafe {
                evd_diagram_edge_polyline(
                    d,
                    e as u32,
                    0.5,
                    CENTRE.as_ptr(),
                    RADIUS,
                    &mut xyz,
                    &mut points,
                )
            };
            assert_eq!(s, EVD_OK);
            let want = crate::geometry::edge_polyline(&core, e, &res);
            assert_eq!(points, want.len());
            let got = if points == 0 {
                &[][..]
            } else {
                unsafe { std::slice::from_raw_parts(xyz, 3 * points) }
            };
            assert_eq!(got, want.as_flattened());
            unsafe { evd_points_free(xyz, points) };
        }
        unsafe { evd_diagram_free(d) };
    }
}

#[test]
fn bad_arguments_fail_without_writing() {
    let (d, core) = build(&scenes()[0]);
    let past = core.edges().len() as u32;
    let mut kind = 77u32;
    assert_eq!(
        unsafe { evd_diagram_edge_conic(ptr::null(), 0, &mut kind) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        unsafe { evd_diagram_edge_conic(d, 0, ptr::null_mut()) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        unsafe { evd_diagram_edge_conic(d, past, &mut kind) },
        EVD_ERR_INVALID_ARGUMENT
    );
    assert_eq!(kind, 77);

    let mut count = 5usize;
    let mut out = [evd_bezier {
        p: [[0.0; 3]; 3],
        w1: 9.0,
    }; 2];
    assert_eq!(
        unsafe { evd_diagram_edge_bezier(d, 0, ptr::null_mut(), &mut count) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        unsafe { evd_diagram_edge_bezier(d, 0, out.as_mut_ptr(), ptr::null_mut()) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        unsafe { evd_diagram_edge_bezier(d, past, out.as_mut_ptr(), &mut count) },
        EVD_ERR_INVALID_ARGUMENT
    );
    assert_eq!((count, out[0].w1), (5, 9.0));

    let (mut arcs, mut len) = (ptr::NonNull::dangling().as_ptr(), 5usize);
    let call = |c: *const f64, r: f64, arcs: &mut *mut evd_bezier, len: &mut usize| unsafe {
        evd_diagram_edge_arcs(d, 0, c, r, arcs, len)
    };
    assert_eq!(
        call(ptr::null(), 1.0, &mut arcs, &mut len),
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        call(CENTRE.as_ptr(), -1.0, &mut arcs, &mut len),
        EVD_ERR_INVALID_ARGUMENT
    );
    assert_eq!(
        call(CENTRE.as_ptr(), f64::NAN, &mut arcs, &mut len),
        EVD_ERR_INVALID_ARGUMENT
    );
    assert_eq!(
        call([f64::INFINITY, 0.0, 0.0].as_ptr(), 1.0, &mut arcs, &mut len),
        EVD_ERR_NON_FINITE
    );
    assert_eq!(
        unsafe { evd_diagram_edge_arcs(d, 0, CENTRE.as_ptr(), 1.0, ptr::null_mut(), &mut len) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(len, 5);

    let (mut xyz, mut points) = (ptr::NonNull::dangling().as_ptr(), 5usize);
    for spacing in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let s = unsafe {
            evd_diagram_edge_polyline(
                d,
                0,
                spacing,
                CENTRE.as_ptr(),
                RADIUS,
                &mut xyz,
                &mut points,
            )
        };
        assert_eq!(s, EVD_ERR_INVALID_ARGUMENT, "spacing {spacing}");
    }
    assert_eq!(
        unsafe {
            evd_diagram_edge_polyline(d, past, 1.0, CENTRE.as_ptr(), RADIUS, &mut xyz, &mut points)
        },
        EVD_ERR_INVALID_ARGUMENT
    );
    assert_eq!(points, 5);
    unsafe {
        evd_beziers_free(ptr::null_mut(), 0);
        evd_points_free(ptr::null_mut(), 0);
        evd_diagram_free(d);
    }
}
