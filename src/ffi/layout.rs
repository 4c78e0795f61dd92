//! The core's output arrays seen as the C API's, without copies.
//!
//! `Vertex`, `Edge`, `Face` and `BallInfo` are `#[repr(C)]` with the fields of `evd_vertex`,
//! `evd_edge`, `evd_face` and `evd_ball_info` in the same order and of the same types (a ball's
//! flags with the same bits), and `Ball` with those of `evd_ball` (its centre an array of the
//! three coordinates). So the accessors lend C the core diagram's own arrays, and `evd_build`
//! reads the caller's balls where they are: a diagram held from C costs what the core's does,
//! where copies doubled it. The assertions below fail the build if a layout drifts, and they
//! are what makes the casts sound.

use std::mem::{align_of, offset_of, size_of};

use super::types::{evd_ball, evd_ball_info, evd_edge, evd_face, evd_vertex, EVD_BALL_BOUNDED, EVD_BALL_HIDDEN, EVD_BALL_MERGED};
use crate::{Ball, BallInfo, Edge, Face, Vertex};

/// Same size, alignment and field offsets.
macro_rules! assert_same_layout {
    ($core:ty, $c:ty, $($field:ident),+) => {
        const _: () = {
            assert!(size_of::<$core>() == size_of::<$c>());
            assert!(align_of::<$core>() == align_of::<$c>());
            $(assert!(offset_of!($core, $field) == offset_of!($c, $field));)+
        };
    };
}

assert_same_layout!(Vertex, evd_vertex, balls, center, radius);
assert_same_layout!(Edge, evd_edge, gates, start, end);
assert_same_layout!(Face, evd_face, balls);
assert_same_layout!(BallInfo, evd_ball_info, flags, hidden_by);
const _: () = assert!(BallInfo::HIDDEN == EVD_BALL_HIDDEN && BallInfo::BOUNDED == EVD_BALL_BOUNDED && BallInfo::MERGED == EVD_BALL_MERGED);
const _: () = {
    assert!(size_of::<Ball>() == size_of::<evd_ball>());
    assert!(align_of::<Ball>() == align_of::<evd_ball>());
    assert!(offset_of!(Ball, center) == offset_of!(evd_ball, x));
    assert!(offset_of!(evd_ball, y) == offset_of!(evd_ball, x) + size_of::<f64>());
    assert!(offset_of!(evd_ball, z) == offset_of!(evd_ball, x) + 2 * size_of::<f64>());
    assert!(offset_of!(Ball, radius) == offset_of!(evd_ball, r));
};

/// Never called: it compiles only while the fields have the same types.
#[allow(dead_code)]
fn same_field_types(
    v: Vertex,
    e: Edge,
    f: Face,
    i: BallInfo,
    b: Ball,
) -> (evd_vertex, evd_edge, evd_face, evd_ball_info, evd_ball) {
    let [x, y, z]: [f64; 3] = b.center;
    (
        evd_vertex { balls: v.balls, center: v.center, radius: v.radius },
        evd_edge { gates: e.gates, start: e.start, end: e.end },
        evd_face { balls: f.balls },
        evd_ball_info { flags: i.flags, hidden_by: i.hidden_by },
        evd_ball { x, y, z, r: b.radius },
    )
}

pub(crate) fn c_ball_infos(b: &[BallInfo]) -> &[evd_ball_info] {
    // SAFETY: same layout and field types (above).
    unsafe { std::slice::from_raw_parts(b.as_ptr().cast(), b.len()) }
}

/// The caller's balls seen as the core's, in place.
pub(crate) fn core_balls(b: &[evd_ball]) -> &[Ball] {
    // SAFETY: same layout and field types (above); the borrow keeps the lifetime.
    unsafe { std::slice::from_raw_parts(b.as_ptr().cast(), b.len()) }
}

pub(crate) fn c_vertices(v: &[Vertex]) -> &[evd_vertex] {
    // SAFETY: same layout and field types (above); the borrow keeps the lifetime.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast(), v.len()) }
}

pub(crate) fn c_edges(e: &[Edge]) -> &[evd_edge] {
    // SAFETY: same layout and field types (above).
    unsafe { std::slice::from_raw_parts(e.as_ptr().cast(), e.len()) }
}

pub(crate) fn c_faces(f: &[Face]) -> &[evd_face] {
    // SAFETY: same layout and field types (above).
    unsafe { std::slice::from_raw_parts(f.as_ptr().cast(), f.len()) }
}
