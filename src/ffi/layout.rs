//! The core's output arrays seen as the C API's, without copies.
//!
//! `Vertex`, `Edge` and `Face` are `#[repr(C)]` with the fields of `evd_vertex`, `evd_edge` and
//! `evd_face` in the same order and of the same types, an `EdgeKind` being a `u32` whose values
//! are the `EVD_EDGE_*` codes. So the accessors lend C the core diagram's own arrays: a
//! diagram held from C costs what the core's does, where copies doubled it. The assertions
//! below fail the build if a layout drifts, and they are what makes the casts sound.

use std::mem::{align_of, offset_of, size_of};

use super::types::{evd_edge, evd_face, evd_vertex, EVD_EDGE_CLOSED, EVD_EDGE_LINE, EVD_EDGE_RAY, EVD_EDGE_SEGMENT};
use crate::{Edge, EdgeKind, Face, Vertex};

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

assert_same_layout!(Vertex, evd_vertex, balls, sphere, center, radius);
assert_same_layout!(Edge, evd_edge, gates, start, end, kind);
assert_same_layout!(Face, evd_face, balls, edges_offset, edges_count);
const _: () = {
    assert!(size_of::<EdgeKind>() == size_of::<u32>());
    assert!(EdgeKind::Segment as u32 == EVD_EDGE_SEGMENT);
    assert!(EdgeKind::Ray as u32 == EVD_EDGE_RAY);
    assert!(EdgeKind::Line as u32 == EVD_EDGE_LINE);
    assert!(EdgeKind::Closed as u32 == EVD_EDGE_CLOSED);
};

/// Never called: it compiles only while the fields have the same types (an edge's kind aside,
/// a `u32`-sized enum checked above).
#[allow(dead_code)]
fn same_field_types(v: Vertex, e: Edge, f: Face) -> (evd_vertex, evd_edge, evd_face) {
    (
        evd_vertex { balls: v.balls, sphere: v.sphere, center: v.center, radius: v.radius },
        evd_edge { gates: e.gates, start: e.start, end: e.end, kind: e.kind as u32 },
        evd_face { balls: f.balls, edges_offset: f.edges_offset, edges_count: f.edges_count },
    )
}

pub(crate) fn c_vertices(v: &[Vertex]) -> &[evd_vertex] {
    // SAFETY: same layout and field types (above); the borrow keeps the lifetime.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast(), v.len()) }
}

pub(crate) fn c_edges(e: &[Edge]) -> &[evd_edge] {
    // SAFETY: same layout; every `kind` holds one of the four discriminants, a valid u32.
    unsafe { std::slice::from_raw_parts(e.as_ptr().cast(), e.len()) }
}

pub(crate) fn c_faces(f: &[Face]) -> &[evd_face] {
    // SAFETY: same layout and field types (above).
    unsafe { std::slice::from_raw_parts(f.as_ptr().cast(), f.len()) }
}
