//! Edge geometry through the C ABI: the conic type of an edge, its Bézier forms and a polyline.
//!
//! Computed on demand from the diagram (nothing is cached; each call costs one conic and, for
//! unbounded edges, one clip search). The bound of unbounded edges is passed as a centre
//! (`const double[3]`) and a radius, borrowed for the call only.
//!
//! Failures: `EVD_ERR_NULL_POINTER` (any pointer argument NULL), `EVD_ERR_INVALID_ARGUMENT` (edge
//! index past the end, an edge of the wrong kind, a bound radius negative or not finite, a
//! sample spacing that is not positive and finite), `EVD_ERR_NON_FINITE` (a bound centre not
//! finite), `EVD_ERR_DEGENERATE` (the edge's gates have no well-defined conic),
//! `EVD_ERR_TOO_LARGE` (an output cannot be allocated), `EVD_ERR_INTERNAL`. Outputs are written
//! only on success.

use super::build::{evd_diagram, try_map};
use super::guard::{guard, guard_value, Failure};
use super::status::evd_status;
use crate::geometry::{ConicKind, EdgeCurve, RationalBezier};
use crate::{Bound, Resolution};

/// `evd_diagram_edge_conic`: a straight line (three equal radii).
pub const EVD_CONIC_LINE: u32 = 0;
/// `evd_diagram_edge_conic`: a circle (collinear gate centres).
pub const EVD_CONIC_CIRCLE: u32 = 1;
/// `evd_diagram_edge_conic`: an ellipse.
pub const EVD_CONIC_ELLIPSE: u32 = 2;
/// `evd_diagram_edge_conic`: a parabola.
pub const EVD_CONIC_PARABOLA: u32 = 3;
/// `evd_diagram_edge_conic`: one branch of a hyperbola.
pub const EVD_CONIC_HYPERBOLA: u32 = 4;

/// A rational quadratic Bézier curve in standard form: control points `p[0]`, `p[1]`, `p[2]`
/// with weights 1, `w1`, 1; b(u) = ((1−u)² p0 + 2 w1 u(1−u) p1 + u² p2) / ((1−u)² + 2 w1 u(1−u)
/// + u²), u in [0, 1]. Plain data; whoever allocated it owns it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_bezier {
    pub p: [[f64; 3]; 3],
    pub w1: f64,
}

impl From<&RationalBezier> for evd_bezier {
    fn from(b: &RationalBezier) -> evd_bezier {
        evd_bezier { p: b.p, w1: b.w1 }
    }
}

fn conic_code(kind: ConicKind) -> u32 {
    match kind {
        ConicKind::Line => EVD_CONIC_LINE,
        ConicKind::Circle => EVD_CONIC_CIRCLE,
        ConicKind::Ellipse => EVD_CONIC_ELLIPSE,
        ConicKind::Parabola => EVD_CONIC_PARABOLA,
        ConicKind::Hyperbola => EVD_CONIC_HYPERBOLA,
    }
}

fn invalid(function: &str, what: String) -> Failure {
    Failure::new(
        evd_status::EVD_ERR_INVALID_ARGUMENT,
        format!("{function}: {what}"),
    )
}

/// Checks that no pointer is NULL; the names are the C parameter names.
fn require(function: &str, pointers: &[(bool, &str)]) -> Result<(), Failure> {
    match pointers.iter().find(|(is_null, _)| *is_null) {
        Some((_, name)) => Err(Failure::null(function, name)),
        None => Ok(()),
    }
}

/// The curve of edge `edge` of `d`.
fn curve_of(function: &str, d: &evd_diagram, edge: u32) -> Result<EdgeCurve, Failure> {
    let count = d.core.edges().len();
    if edge as usize >= count {
        return Err(invalid(
            function,
            format!("edge {edge} is out of range ({count} edges)"),
        ));
    }
    d.core.edge_curve(edge as usize).ok_or_else(|| {
        Failure::new(
            evd_status::EVD_ERR_DEGENERATE,
            format!("{function}: edge {edge} has no well-defined conic"),
        )
    })
}

/// The bound sphere from its C arguments.
///
/// # Safety
/// `center` must be non-NULL and point to three readable doubles.
unsafe fn bound_of(function: &str, center: *const f64, radius: f64) -> Result<Bound, Failure> {
    // SAFETY: non-NULL (checked by the caller) and, by the contract, three readable doubles.
    let c = unsafe { [center.read(), center.add(1).read(), center.add(2).read()] };
    if !c.iter().all(|x| x.is_finite()) {
        return Err(Failure::new(
            evd_status::EVD_ERR_NON_FINITE,
            format!("{function}: bound_center is not finite"),
        ));
    }
    if !(radius >= 0.0 && radius.is_finite()) {
        return Err(invalid(
            function,
            format!("bound_radius = {radius} (must be finite and >= 0)"),
        ));
    }
    Ok(Bound { center: c, radius })
}

/// Moves `items` into a new C array owned by the caller: its pointer, or NULL when empty.
fn into_owned<T>(items: Vec<T>) -> *mut T {
    if items.is_empty() {
        return std::ptr::null_mut();
    }
    Box::into_raw(items.into_boxed_slice()).cast()
}

/// Releases an array made by [`into_owned`] of `len` elements.
///
/// # Safety
/// `p` must be NULL or come from `into_owned` with exactly `len` elements, not freed yet.
unsafe fn free_owned<T>(p: *mut T, len: usize) {
    if !p.is_null() {
        // SAFETY: by the contract, `p` and `len` describe a boxed slice from `into_owned`.
        drop(unsafe { Box::from_raw(std::ptr::slice_from_raw_parts_mut(p, len)) });
    }
}

/// Writes the conic type of edge `edge` (one of `EVD_CONIC_*`) into `*out_kind`.
///
/// Ownership: `d` is borrowed; `out_kind` is caller-owned, written only on success.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `out_kind` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_edge_conic(
    d: *const evd_diagram,
    edge: u32,
    out_kind: *mut u32,
) -> evd_status {
    const F: &str = "evd_diagram_edge_conic";
    guard(|| {
        require(F, &[(d.is_null(), "d"), (out_kind.is_null(), "out_kind")])?;
        // SAFETY: non-NULL and, by the contract, a live diagram.
        let curve = curve_of(F, unsafe { &*d }, edge)?;
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe { out_kind.write(conic_code(curve.kind())) };
        Ok(())
    })
}

/// The paper's Bézier form of Segment edge `edge`: one curve from its start vertex to its end
/// vertex, or two (joined end to start) when its end tangents are opposite. The middle weight
/// may be negative (an elliptic segment turning more than half way round). Other edge kinds
/// give `EVD_ERR_INVALID_ARGUMENT`.
///
/// Ownership: `d` is borrowed; `out` is a caller-owned array of at least 2 `evd_bezier`s and
/// `count` caller-owned; on success `out[0 .. *count]` are written (`*count` is 1 or 2).
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `out` NULL or valid for writing two
/// `evd_bezier`s; `count` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_edge_bezier(
    d: *const evd_diagram,
    edge: u32,
    out: *mut evd_bezier,
    count: *mut usize,
) -> evd_status {
    const F: &str = "evd_diagram_edge_bezier";
    guard(|| {
        require(
            F,
            &[
                (d.is_null(), "d"),
                (out.is_null(), "out"),
                (count.is_null(), "count"),
            ],
        )?;
        // SAFETY: non-NULL and, by the contract, a live diagram.
        let curve = curve_of(F, unsafe { &*d }, edge)?;
        let curves = curve.paper_bezier().ok_or_else(|| {
            invalid(
                F,
                format!("edge {edge} is a {:?}, not a Segment", curve.edge_kind()),
            )
        })?;
        debug_assert!(curves.len() <= 2);
        for (i, c) in curves.iter().take(2).enumerate() {
            // SAFETY: non-NULL and, by the contract, valid for two elements; i < 2.
            unsafe { out.add(i).write(evd_bezier::from(c)) };
        }
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe { count.write(curves.len().min(2)) };
        Ok(())
    })
}

/// Positive-weight Bézier arcs covering edge `edge` from its start to its end, each turning
/// less than 81°; unbounded edges (Ray, Line) are cut where they last leave the bound sphere
/// (`bound_center`, `bound_radius`), and give no arcs when they miss it.
///
/// Ownership: `d` and `bound_center` (3 doubles) are borrowed. On success `*out` receives a new
/// array of `*len` arcs owned by the caller, to be released with `evd_beziers_free(*out, *len)`
/// (NULL with `*len == 0` when there are none).
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `bound_center` NULL or three readable
/// doubles; `out` and `len` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_edge_arcs(
    d: *const evd_diagram,
    edge: u32,
    bound_center: *const f64,
    bound_radius: f64,
    out: *mut *mut evd_bezier,
    len: *mut usize,
) -> evd_status {
    const F: &str = "evd_diagram_edge_arcs";
    guard(|| {
        let pointers = [
            (d.is_null(), "d"),
            (bound_center.is_null(), "bound_center"),
            (out.is_null(), "out"),
            (len.is_null(), "len"),
        ];
        require(F, &pointers)?;
        // SAFETY: bound_center non-NULL and, by the contract, three readable doubles.
        let bound = unsafe { bound_of(F, bound_center, bound_radius)? };
        // SAFETY: non-NULL and, by the contract, a live diagram.
        let curve = curve_of(F, unsafe { &*d }, edge)?;
        let res = Resolution {
            max_edge_length: f64::INFINITY,
            bound,
        };
        let arcs = try_map(&curve.arcs(&res), "Bézier arcs", |b| evd_bezier::from(b))?;
        let n = arcs.len();
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            out.write(into_owned(arcs));
            len.write(n);
        }
        Ok(())
    })
}

/// Releases an array of `len` arcs from `evd_diagram_edge_arcs`. `arcs == NULL` is a no-op.
///
/// # Safety
/// `arcs` must be NULL or an array returned by `evd_diagram_edge_arcs` with its `len`, not
/// freed yet.
#[no_mangle]
pub unsafe extern "C" fn evd_beziers_free(arcs: *mut evd_bezier, len: usize) {
    // SAFETY: by the contract.
    guard_value((), || unsafe { free_owned(arcs, len) })
}

/// Points along edge `edge` from its start to its end, consecutive points at most
/// `max_edge_length` apart: Segments begin and end exactly at their vertex centres, a Closed
/// edge repeats its first point at the end, unbounded edges are cut at the bound sphere (the
/// points on the sphere included; no points when they miss it). Line edges run towards
/// increasing conic parameter (across the gate-centre plane along (c1 − c0) × (c2 − c0)).
///
/// Ownership: `d` and `bound_center` (3 doubles) are borrowed. On success `*xyz` receives a new
/// array of `3 * *points` doubles (x, y, z per point) owned by the caller, to be released with
/// `evd_points_free(*xyz, *points)` (NULL with `*points == 0` when there are none).
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `bound_center` NULL or three readable
/// doubles; `xyz` and `points` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_edge_polyline(
    d: *const evd_diagram,
    edge: u32,
    max_edge_length: f64,
    bound_center: *const f64,
    bound_radius: f64,
    xyz: *mut *mut f64,
    points: *mut usize,
) -> evd_status {
    const F: &str = "evd_diagram_edge_polyline";
    guard(|| {
        let pointers = [
            (d.is_null(), "d"),
            (bound_center.is_null(), "bound_center"),
            (xyz.is_null(), "xyz"),
            (points.is_null(), "points"),
        ];
        require(F, &pointers)?;
        if !(max_edge_length > 0.0 && max_edge_length.is_finite()) {
            return Err(invalid(
                F,
                format!("max_edge_length = {max_edge_length} (must be finite and > 0)"),
            ));
        }
        // SAFETY: bound_center non-NULL and, by the contract, three readable doubles.
        let bound = unsafe { bound_of(F, bound_center, bound_radius)? };
        // SAFETY: non-NULL and, by the contract, a live diagram.
        let curve = curve_of(F, unsafe { &*d }, edge)?;
        let line = curve.polyline(&Resolution {
            max_edge_length,
            bound,
        });
        let flat = try_map(line.as_flattened(), "polyline coordinates", |&x| x)?;
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            xyz.write(into_owned(flat));
            points.write(line.len());
        }
        Ok(())
    })
}

/// Releases an array of `points` points (`3 * points` doubles) from `evd_diagram_edge_polyline`.
/// `xyz == NULL` is a no-op.
///
/// # Safety
/// `xyz` must be NULL or an array returned by `evd_diagram_edge_polyline` with its `points`, not
/// freed yet.
#[no_mangle]
pub unsafe extern "C" fn evd_points_free(xyz: *mut f64, points: usize) {
    // SAFETY: by the contract.
    guard_value((), || unsafe { free_owned(xyz, points.saturating_mul(3)) })
}
