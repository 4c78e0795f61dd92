//! Read access to a built diagram: the borrowed arrays and the counts.
//!
//! Every array accessor takes `const evd_diagram *d` and two out-pointers. On success `*data` points
//! to the first element of an array owned by `d` and `*len` is its length; the array is valid
//! until `evd_diagram_free(d)` and must not be written or freed. An empty array gives
//! `*data == NULL` and `*len == 0`. On failure (`EVD_ERR_NULL_POINTER` when any argument is NULL)
//! nothing is written.

use super::build::evd_diagram;
use super::edge_geometry::{invalid, require};
use super::layout::{c_ball_infos, c_edges, c_faces, c_vertices};
use super::guard::{guard, Failure};
use super::status::evd_status;
use super::types::{edge_kind_code, evd_ball_info, evd_counts, evd_edge, evd_face, evd_vertex};

/// Shared body of the array accessors.
///
/// # Safety
/// Each pointer must be NULL or valid (`d` a live diagram from `evd_build`, `data` and `len`
/// writable).
unsafe fn borrow_array<T>(
    function: &str,
    d: *const evd_diagram,
    data: *mut *const T,
    len: *mut usize,
    pick: impl FnOnce(&evd_diagram) -> &[T],
) -> evd_status {
    guard(|| {
        if d.is_null() {
            return Err(Failure::null(function, "d"));
        }
        if data.is_null() {
            return Err(Failure::null(function, "data"));
        }
        if len.is_null() {
            return Err(Failure::null(function, "len"));
        }
        // SAFETY: non-NULL and, by the contract, a live diagram that nobody mutates.
        let array = pick(unsafe { &*d });
        let ptr = if array.is_empty() {
            std::ptr::null()
        } else {
            array.as_ptr()
        };
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            data.write(ptr);
            len.write(array.len());
        }
        Ok(())
    })
}

/// The vertices of `d` (`evd_counts.vertices` of them), borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_vertices(
    d: *const evd_diagram,
    data: *mut *const evd_vertex,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_vertices", d, data, len, |d| c_vertices(d.core.vertices())) }
}

/// The edges of `d` (`evd_counts.edges` of them), borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_edges(
    d: *const evd_diagram,
    data: *mut *const evd_edge,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_edges", d, data, len, |d| c_edges(d.core.edges())) }
}

/// The sphere labels of `d`'s vertices, one byte per vertex in vertex order: 0 or 1, which of
/// the two tangent spheres of its four balls the vertex is (two vertices share their four balls
/// when both spheres are empty). Borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_vertex_spheres(
    d: *const evd_diagram,
    data: *mut *const u8,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_vertex_spheres", d, data, len, |d| d.core.vertex_spheres()) }
}

/// The vertices of `d` whose emptiness the build did not prove, or where their four balls have
/// two tangent spheres which of the two they are (`evd_diagram_vertex_spheres`), ascending
/// vertex indices (usually none, and then `*len` is 0). Every other vertex's sphere is proven
/// empty: the balls near it placed by exact arithmetic, the rest by floating-point gaps with a
/// proven error bound. Borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_unproven_vertices(
    d: *const evd_diagram,
    data: *mut *const u32,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_unproven_vertices", d, data, len, |d| d.core.unproven_vertices()) }
}

/// Writes the kind of edge `edge` of `d` (one of `EVD_EDGE_*`) into `*out_kind`: what its ends
/// say, and for an edge without vertices whether it is a line or a closed conic.
///
/// Ownership: `d` is borrowed; `out_kind` is caller-owned, written only on success. An edge
/// index out of range gives `EVD_ERR_INVALID_ARGUMENT`.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `out_kind` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_edge_kind(
    d: *const evd_diagram,
    edge: u32,
    out_kind: *mut u32,
) -> evd_status {
    const F: &str = "evd_diagram_edge_kind";
    guard(|| {
        require(F, &[(d.is_null(), "d"), (out_kind.is_null(), "out_kind")])?;
        // SAFETY: non-NULL and, by the contract, a live diagram.
        let core = unsafe { &(*d).core };
        let count = core.edges().len();
        if edge as usize >= count {
            return Err(invalid(F, format!("edge {edge} is out of range ({count} edges)")));
        }
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe { out_kind.write(edge_kind_code(core.edge_kind(edge as usize))) };
        Ok(())
    })
}

/// The faces of `d` (`evd_counts.faces` of them), borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_faces(
    d: *const evd_diagram,
    data: *mut *const evd_face,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_faces", d, data, len, |d| c_faces(d.core.faces())) }
}

/// The flat face-edge list of `d`: edge indices, face after face, each face's ascending. Face
/// `f` owns entries `[offsets[f], offsets[f + 1])`, with the offsets from
/// `evd_diagram_face_edge_offsets`. Borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_face_edges(
    d: *const evd_diagram,
    data: *mut *const u32,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_face_edges", d, data, len, |d| d.core.face_edge_list()) }
}

/// Where each face's range starts in the list of `evd_diagram_face_edges`: `faces + 1` entries
/// (`evd_counts.faces`), ascending from 0; the last is the list's length. Borrowed from `d` until
/// it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_face_edge_offsets(
    d: *const evd_diagram,
    data: *mut *const u32,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_face_edge_offsets", d, data, len, |d| d.core.face_edge_offsets()) }
}

/// Per-ball information of `d`, one entry per input ball in input order (`evd_counts.balls`).
/// Borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_balls(
    d: *const evd_diagram,
    data: *mut *const evd_ball_info,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_balls", d, data, len, |d| c_ball_infos(d.core.ball_info())) }
}

/// The flat ball-face list of `d`: face indices, ball after ball, each ball's ascending. Ball
/// `b` owns entries `[offsets[b], offsets[b + 1])`, with the offsets from
/// `evd_diagram_ball_face_offsets`. Borrowed from `d` until it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_ball_faces(
    d: *const evd_diagram,
    data: *mut *const u32,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_ball_faces", d, data, len, |d| d.core.ball_face_list()) }
}

/// Where each ball's range starts in the list of `evd_diagram_ball_faces`: `balls + 1` entries
/// (`evd_counts.balls`), ascending from 0; the last is the list's length. Borrowed from `d` until
/// it is freed.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `data` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_ball_face_offsets(
    d: *const evd_diagram,
    data: *mut *const u32,
    len: *mut usize,
) -> evd_status {
    unsafe { borrow_array("evd_diagram_ball_face_offsets", d, data, len, |d| d.core.ball_face_offsets()) }
}

/// Writes the sizes of `d` into `*out` (caller-owned; written only on success, no pointer kept).
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_counts(
    d: *const evd_diagram,
    out: *mut evd_counts,
) -> evd_status {
    guard(|| {
        if d.is_null() {
            return Err(Failure::null("evd_diagram_counts", "d"));
        }
        if out.is_null() {
            return Err(Failure::null("evd_diagram_counts", "out"));
        }
        // SAFETY: both non-NULL and, by the contract, valid.
        unsafe { out.write((*d).counts) };
        Ok(())
    })
}
