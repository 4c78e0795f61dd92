//! Face meshes, face areas and region measures through the C ABI.
//!
//! Computed on demand from the diagram (nothing is cached). Every call takes the resolution as
//! `max_edge_length` and the bound sphere as `bound_center` (`const double[3]`, borrowed for
//! the call only) and `bound_radius`; unbounded faces and regions are measured inside the bound.
//!
//! Failures: `EVD_ERR_NULL_POINTER` (any pointer argument NULL), `EVD_ERR_INVALID_ARGUMENT`
//! (face or ball index past the end, `max_edge_length` not positive and finite, `bound_radius`
//! not positive and finite), `EVD_ERR_NON_FINITE` (a bound centre not finite),
//! `EVD_ERR_INTERNAL`. Outputs are written only on success.

use super::build::evd_diagram;
use super::edge_geometry::{bound_of, invalid, require};
use super::guard::{guard, guard_value, Failure};
use super::status::evd_status;
use crate::geometry::{FaceMesh, RegionMeasure};
use crate::Resolution;

/// Flag bit of `evd_measure.flags` (from `evd_face_mesh_measure`, `evd_diagram_face_area`) and
/// of `evd_region_measure.flags`: the face or region is unbounded, and what was meshed or
/// measured is its part inside the bound.
pub const EVD_CLIPPED: u32 = 1u32;

/// A triangle mesh of one face, opaque to C. Created by `evd_face_mesh_build`, owned by the
/// caller, released with `evd_face_mesh_free`. The arrays read from it are valid until then.
pub struct evd_face_mesh {
    mesh: FaceMesh,
    area: f64,
}

/// A measured quantity (a face's area). Caller-owned; written by the call.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_measure {
    pub value: f64,
    /// `EVD_CLIPPED` or 0.
    pub flags: u32,
}

/// Area and volume of one ball's region. Caller-owned; written by the call.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_region_measure {
    /// The sum of the region's face areas (inside the bound; the bound sphere is not counted).
    pub area: f64,
    /// The region's volume (inside the bound when `flags & EVD_CLIPPED`).
    pub volume: f64,
    /// `EVD_CLIPPED` or 0.
    pub flags: u32,
}

fn clipped_flag(clipped: bool) -> u32 {
    if clipped {
        EVD_CLIPPED
    } else {
        0
    }
}

/// The resolution from its C arguments.
///
/// # Safety
/// `bound_center` must be non-NULL and point to three readable doubles.
unsafe fn resolution_of(
    function: &str,
    max_edge_length: f64,
    bound_center: *const f64,
    bound_radius: f64,
) -> Result<Resolution, Failure> {
    // SAFETY: by the contract of this function.
    let bound = unsafe { bound_of(function, bound_center, bound_radius)? };
    let res = Resolution {
        max_edge_length,
        bound,
    };
    match crate::geometry::resolution_problem(&res) {
        Some(problem) => Err(invalid(function, problem)),
        None => Ok(res),
    }
}

/// The arguments the mesh and measure calls share, checked: `d`, `bound_center` and the output
/// (`out_is_null`) non-NULL, in that order, and a valid resolution. Returns the core diagram
/// and the resolution.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `bound_center` NULL or three readable
/// doubles.
unsafe fn checked_arguments<'a>(
    function: &str,
    d: *const evd_diagram,
    max_edge_length: f64,
    bound_center: *const f64,
    bound_radius: f64,
    out_is_null: bool,
) -> Result<(&'a crate::Diagram, Resolution), Failure> {
    let pointers = [(d.is_null(), "d"), (bound_center.is_null(), "bound_center"), (out_is_null, "out")];
    require(function, &pointers)?;
    // SAFETY: bound_center non-NULL and, by the contract, three readable doubles.
    let res = unsafe { resolution_of(function, max_edge_length, bound_center, bound_radius)? };
    // SAFETY: non-NULL and, by the contract, a live diagram.
    let core = unsafe { &(*d).core };
    Ok((core, res))
}

/// Checks that `index` is below `count` (`what`: "face" or "ball").
fn in_range(function: &str, what: &str, index: u32, count: usize) -> Result<usize, Failure> {
    if (index as usize) < count {
        Ok(index as usize)
    } else {
        Err(invalid(
            function,
            format!("{what} {index} is out of range ({count} {what}s)"),
        ))
    }
}

/// Builds a triangle mesh of face `face` of `d`: vertices on the face's sheet, triangles whose
/// normals point from the face's `balls[0]` towards `balls[1]`, edges of about
/// `max_edge_length`. An unbounded face is cut at the bound sphere (`bound_center`,
/// `bound_radius`, which should contain every vertex of the diagram with room to spare).
///
/// Ownership: `d` and `bound_center` (3 doubles) are borrowed for the call. On success `*out`
/// receives a new mesh owned by the caller, to be released with `evd_face_mesh_free`.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `bound_center` NULL or three readable
/// doubles; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_face_mesh_build(
    d: *const evd_diagram,
    face: u32,
    max_edge_length: f64,
    bound_center: *const f64,
    bound_radius: f64,
    out: *mut *mut evd_face_mesh,
) -> evd_status {
    const F: &str = "evd_face_mesh_build";
    guard(|| {
        // SAFETY: the contract of this function is the helper's.
        let (core, res) =
            unsafe { checked_arguments(F, d, max_edge_length, bound_center, bound_radius, out.is_null())? };
        let f = in_range(F, "face", face, core.faces().len())?;
        let mesh = core.face_mesh(f, &res);
        let area = mesh.area();
        let boxed = Box::new(evd_face_mesh { mesh, area });
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe { out.write(Box::into_raw(boxed)) };
        Ok(())
    })
}

/// Releases a mesh from `evd_face_mesh_build`, with the arrays read from it. `mesh == NULL`
/// is a no-op. Freeing the same mesh twice is undefined behaviour.
///
/// # Safety
/// `mesh` must be NULL or a mesh from `evd_face_mesh_build` that has not been freed yet.
#[no_mangle]
pub unsafe extern "C" fn evd_face_mesh_free(mesh: *mut evd_face_mesh) {
    guard_value((), || {
        if !mesh.is_null() {
            // SAFETY: by the contract, from Box::into_raw in evd_face_mesh_build, freed once.
            drop(unsafe { Box::from_raw(mesh) });
        }
    })
}

/// Shared body of the mesh accessors: borrows a flat array of the mesh.
///
/// # Safety
/// Each pointer must be NULL or valid (`mesh` a live mesh, `data` and `count` writable).
unsafe fn borrow_flat<T, E>(
    function: &str,
    mesh: *const evd_face_mesh,
    data: *mut *const E,
    count: *mut usize,
    pick: impl FnOnce(&FaceMesh) -> &[T],
) -> evd_status {
    guard(|| {
        let pointers = [
            (mesh.is_null(), "mesh"),
            (data.is_null(), "data"),
            (count.is_null(), "count"),
        ];
        require(function, &pointers)?;
        // SAFETY: non-NULL and, by the contract, a live mesh that nobody mutates.
        let items = pick(unsafe { &(*mesh).mesh });
        let ptr = if items.is_empty() {
            std::ptr::null()
        } else {
            items.as_ptr().cast::<E>()
        };
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            data.write(ptr);
            count.write(items.len());
        }
        Ok(())
    })
}

/// The vertices of `mesh`: on success `*xyz` points to `3 * *count` doubles (x, y, z per
/// vertex) and `*count` is the number of vertices (NULL and 0 for an empty mesh).
///
/// Ownership: the array is owned by `mesh`, valid until `evd_face_mesh_free(mesh)`; do not
/// write or free it.
///
/// # Safety
/// `mesh` must be NULL or a live mesh from `evd_face_mesh_build`; `xyz` and `count` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn evd_face_mesh_vertices(
    mesh: *const evd_face_mesh,
    xyz: *mut *const f64,
    count: *mut usize,
) -> evd_status {
    unsafe { borrow_flat("evd_face_mesh_vertices", mesh, xyz, count, |m| &m.vertices) }
}

/// The triangles of `mesh`: on success `*indices` points to `3 * *count` vertex indices (three
/// per triangle, counterclockwise seen from the face's `balls[1]` side) and `*count` is the
/// number of triangles (NULL and 0 for an empty mesh).
///
/// Ownership: the array is owned by `mesh`, valid until `evd_face_mesh_free(mesh)`; do not
/// write or free it.
///
/// # Safety
/// `mesh` must be NULL or a live mesh from `evd_face_mesh_build`; `indices` and `count` NULL
/// or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_face_mesh_triangles(
    mesh: *const evd_face_mesh,
    indices: *mut *const u32,
    count: *mut usize,
) -> evd_status {
    unsafe { borrow_flat("evd_face_mesh_triangles", mesh, indices, count, |m| &m.triangles) }
}

/// Writes the area of `mesh` and its flags (`EVD_CLIPPED` when the face is unbounded and was
/// cut at the bound) into `*out` (caller-owned; written only on success, no pointer kept).
///
/// # Safety
/// `mesh` must be NULL or a live mesh from `evd_face_mesh_build`; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_face_mesh_measure(
    mesh: *const evd_face_mesh,
    out: *mut evd_measure,
) -> evd_status {
    const F: &str = "evd_face_mesh_measure";
    guard(|| {
        require(F, &[(mesh.is_null(), "mesh"), (out.is_null(), "out")])?;
        // SAFETY: both non-NULL and, by the contract, valid.
        unsafe {
            let m = &*mesh;
            out.write(evd_measure {
                value: m.area,
                flags: clipped_flag(m.mesh.clipped),
            });
        }
        Ok(())
    })
}

/// The area of face `face` of `d` (inside the bound when the face is unbounded; then
/// `flags` has `EVD_CLIPPED`), from a mesh of edges about `max_edge_length` long.
///
/// Ownership: `d` and `bound_center` (3 doubles) are borrowed; `out` is caller-owned, written
/// only on success.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `bound_center` NULL or three readable
/// doubles; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_face_area(
    d: *const evd_diagram,
    face: u32,
    max_edge_length: f64,
    bound_center: *const f64,
    bound_radius: f64,
    out: *mut evd_measure,
) -> evd_status {
    const F: &str = "evd_diagram_face_area";
    guard(|| {
        // SAFETY: the contract of this function is the helper's.
        let (core, res) =
            unsafe { checked_arguments(F, d, max_edge_length, bound_center, bound_radius, out.is_null())? };
        let f = in_range(F, "face", face, core.faces().len())?;
        let m = core.face_area(f, &res);
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            out.write(evd_measure {
                value: m.value,
                flags: clipped_flag(m.clipped),
            })
        };
        Ok(())
    })
}

/// The area (sum of its faces' areas) and volume of ball `ball`'s region in `d`, from face
/// meshes of edges about `max_edge_length` long. An unbounded region is measured inside the
/// bound (its volume includes the part of the bound ball in the region) and flagged
/// `EVD_CLIPPED`; a hidden ball's region is empty (0, 0).
///
/// Ownership: `d` and `bound_center` (3 doubles) are borrowed; `out` is caller-owned, written
/// only on success.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `bound_center` NULL or three readable
/// doubles; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_region_measure(
    d: *const evd_diagram,
    ball: u32,
    max_edge_length: f64,
    bound_center: *const f64,
    bound_radius: f64,
    out: *mut evd_region_measure,
) -> evd_status {
    const F: &str = "evd_diagram_region_measure";
    guard(|| {
        // SAFETY: the contract of this function is the helper's.
        let (core, res) =
            unsafe { checked_arguments(F, d, max_edge_length, bound_center, bound_radius, out.is_null())? };
        let b = in_range(F, "ball", ball, core.balls().len())?;
        let m: RegionMeasure = core.region_measure(b, &res);
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            out.write(evd_region_measure {
                area: m.area,
                volume: m.volume,
                flags: clipped_flag(m.clipped),
            })
        };
        Ok(())
    })
}
