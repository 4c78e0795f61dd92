//! The `#[repr(C)]` data exchanged with C, its constants, and the conversions from the core model.
//!
//! All indices are `uint32_t`; `EVD_NONE` marks an absent one. Ball indices are input positions;
//! vertex, edge and face indices refer to the arrays of the same `evd_diagram`.

use std::os::raw::{c_int, c_void};

use crate::{Ball, EdgeKind, Options, Progress, Stage};

/// An absent index (an edge end at infinity, a ball that is not hidden).
pub const EVD_NONE: u32 = 0xFFFF_FFFFu32;
/// Edge kind (`evd_diagram_edge_kind`): from `start` to `end`, both vertices.
pub const EVD_EDGE_SEGMENT: u32 = 0;
/// Edge kind (`evd_diagram_edge_kind`): from `start` to infinity; `end == EVD_NONE`.
pub const EVD_EDGE_RAY: u32 = 1;
/// Edge kind (`evd_diagram_edge_kind`): no vertex, unbounded at both ends;
/// `start == end == EVD_NONE`.
pub const EVD_EDGE_LINE: u32 = 2;
/// Edge kind (`evd_diagram_edge_kind`): no vertex, a closed conic (circle or ellipse);
/// `start == end == EVD_NONE`.
pub const EVD_EDGE_CLOSED: u32 = 3;
/// `evd_ball_info.flags` bit: the ball lies inside another ball, or was merged into one
/// (`EVD_BALL_MERGED`); its region is empty.
pub const EVD_BALL_HIDDEN: u32 = 1u32;
/// `evd_ball_info.flags` bit: the ball's region is bounded.
pub const EVD_BALL_BOUNDED: u32 = 2u32;
/// `evd_ball_info.flags` bit, set with `EVD_BALL_HIDDEN`: the ball was merged into ball
/// `hidden_by` (`evd_options.merge_within`), which need not contain it.
pub const EVD_BALL_MERGED: u32 = 4u32;

/// `evd_progress.stage`: finding the hidden balls and building the spatial grid.
pub const EVD_STAGE_PREPARING: u32 = 0;
/// `evd_progress.stage`: walks to first vertices and tracing edges from vertex to vertex (the
/// bulk of the time).
pub const EVD_STAGE_TRACING: u32 = 1;
/// `evd_progress.stage`: unbounded edges from infinity, vertex-less edges, edge-less faces.
pub const EVD_STAGE_COMPLETING: u32 = 2;
/// `evd_progress.stage`: building faces and regions from the traced edges.
pub const EVD_STAGE_ASSEMBLING: u32 = 3;
/// `evd_progress.stage`: the diagram is complete; reported once, last.
pub const EVD_STAGE_DONE: u32 = 4;

/// One progress report of `evd_build`, passed to `evd_options.progress`. Owned by evd and valid
/// only during that call: copy what you need.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_progress {
    /// One of `EVD_STAGE_*`, never decreasing.
    pub stage: u32,
    /// Number of input balls.
    pub balls: usize,
    /// Vertices found so far; at `EVD_STAGE_DONE`, the diagram's vertex count.
    pub vertices: usize,
    /// Edges traced so far; at `EVD_STAGE_DONE`, the diagram's edge count.
    pub edges: usize,
    /// An estimate of the part of the build done, in [0, 1]: never decreasing, and 1 only at
    /// `EVD_STAGE_DONE`. It assumes about 13 edges per ball (molecular and random inputs) and
    /// is no promise of the remaining time.
    pub fraction: f64,
}

/// A progress callback: called by `evd_build` on the calling thread, at the start of every
/// stage and every few thousand traced edges. `progress` is valid only during the call;
/// `user_data` is `evd_options.user_data`. Return 0 to go on, nonzero to cancel the build (then
/// `evd_build` returns `EVD_ERR_CANCELLED`; the return value at `EVD_STAGE_DONE` is ignored).
/// It must not call `longjmp` or throw a C++ exception out of itself (that would abort).
pub type evd_progress_fn =
    Option<unsafe extern "C" fn(progress: *const evd_progress, user_data: *mut c_void) -> c_int>;

/// One input ball: centre `(x, y, z)` and radius `r >= 0`, all finite.
/// Owned by the caller; evd copies what it needs during `evd_build` and keeps no pointer.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_ball {
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub r: f64,
}

/// Build options. Owned by the caller; read only during `evd_build`. Fill it with
/// `evd_options_default` so that fields added later get their defaults.
// Not PartialEq: comparing function pointers (`progress`) has no reliable meaning in Rust.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct evd_options {
    /// Edge length of a spatial-grid cell in the input's length unit; 0 = automatic.
    /// Must be finite and >= 0, else `EVD_ERR_INVALID_OPTIONS`.
    pub grid_cell: f64,
    /// Called with the progress of the build; NULL (the default) for none.
    pub progress: evd_progress_fn,
    /// Passed to `progress` unchanged; evd never reads or frees it. Owned by the caller, who
    /// keeps it valid during `evd_build`. NULL by default.
    pub user_data: *mut c_void,
    /// Balls whose centres lie within this distance of each other and whose radii differ by
    /// no more than it are merged: the first in the lexicographic order of (x, y, z, r) is
    /// kept, each other gets `EVD_BALL_HIDDEN | EVD_BALL_MERGED` with `hidden_by` the ball
    /// kept. For copies a few units in the last place apart (symmetry expansion), whose exact
    /// diagram is below the resolution of doubles. 0 (the default) merges nothing. Must be
    /// finite and >= 0, else `EVD_ERR_INVALID_OPTIONS`. When a build fails with
    /// `EVD_ERR_DEGENERATE` at copies, `evd_last_error` names the value that merges them all.
    pub merge_within: f64,
}

/// A Voronoi vertex: the centre of an empty sphere tangent to four balls.
/// Owned by the `evd_diagram` it was read from. Two vertices can share their four balls (the
/// balls' two tangent spheres); `evd_diagram_vertex_spheres` tells which sphere each is.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_vertex {
    /// The four balls, ascending input indices.
    pub balls: [u32; 4],
    /// Centre of the tangent sphere.
    pub center: [f64; 3],
    /// Signed radius of the tangent sphere (distance from `center` to each of the four balls);
    /// negative where the balls overlap deeply.
    pub radius: f64,
}

/// A Voronoi edge: points equidistant from three gate balls.
/// Owned by the `evd_diagram` it was read from. Its kind follows from its ends: both vertices,
/// `EVD_EDGE_SEGMENT`; `end` alone `EVD_NONE`, `EVD_EDGE_RAY`; both `EVD_NONE`, an edge without
/// vertices, `EVD_EDGE_LINE` or `EVD_EDGE_CLOSED`, which `evd_diagram_edge_kind` tells apart.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_edge {
    /// The three gate balls, ascending input indices.
    pub gates: [u32; 3],
    /// Start vertex index, or `EVD_NONE` (kinds `EVD_EDGE_LINE`, `EVD_EDGE_CLOSED`).
    pub start: u32,
    /// End vertex index, or `EVD_NONE` (kinds `EVD_EDGE_RAY`, `EVD_EDGE_LINE`, `EVD_EDGE_CLOSED`).
    pub end: u32,
}

/// A Voronoi face: the part of the bisector sheet of two balls closer to them than to any other.
/// Owned by the `evd_diagram` it was read from. Its edges are listed by
/// `evd_diagram_face_edges` and `evd_diagram_face_edge_offsets`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_face {
    /// The two balls, ascending input indices.
    pub balls: [u32; 2],
}

/// What the diagram says about one input ball (one entry per input ball, in input order).
/// Owned by the `evd_diagram` it was read from. The faces of the ball's region are listed by
/// `evd_diagram_ball_faces` and `evd_diagram_ball_face_offsets`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_ball_info {
    /// `EVD_BALL_*` bits.
    pub flags: u32,
    /// A ball containing this one, or `EVD_NONE`.
    pub hidden_by: u32,
}

/// Sizes of a diagram. Written by `evd_diagram_counts` into caller-owned memory.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct evd_counts {
    /// Number of input balls (= length of the `evd_diagram_balls` array).
    pub balls: usize,
    /// Number of hidden balls (those with `EVD_BALL_HIDDEN`).
    pub hidden: usize,
    /// Length of the `evd_diagram_vertices` array.
    pub vertices: usize,
    /// Length of the `evd_diagram_edges` array.
    pub edges: usize,
    /// Length of the `evd_diagram_faces` array.
    pub faces: usize,
    /// Connected components of the edge graph (vertices joined by edges; a vertex-less edge is a
    /// component of its own); faces without any edge are not counted.
    pub components: usize,
}

impl From<&evd_ball> for Ball {
    fn from(b: &evd_ball) -> Ball {
        Ball::new([b.x, b.y, b.z], b.r)
    }
}

impl evd_options {
    /// The defaults of the core [`Options`].
    pub fn defaults() -> evd_options {
        let o = Options::default();
        evd_options {
            grid_cell: o.grid_cell,
            progress: None,
            user_data: std::ptr::null_mut(),
            merge_within: o.merge_within,
        }
    }

    /// The core options, or a message saying which field is invalid.
    pub(crate) fn to_core(self) -> Result<Options, String> {
        if !self.grid_cell.is_finite() || self.grid_cell < 0.0 {
            return Err(format!(
                "evd_options.grid_cell = {} (must be finite and >= 0; 0 = automatic)",
                self.grid_cell
            ));
        }
        if !self.merge_within.is_finite() || self.merge_within < 0.0 {
            return Err(format!("evd_options.merge_within = {} (must be finite and >= 0; 0 = merge nothing)", self.merge_within));
        }
        Ok(Options { grid_cell: self.grid_cell, merge_within: self.merge_within })
    }
}

/// The C code of a stage.
pub(crate) fn stage_code(stage: Stage) -> u32 {
    match stage {
        Stage::Preparing => EVD_STAGE_PREPARING,
        Stage::Tracing => EVD_STAGE_TRACING,
        Stage::Completing => EVD_STAGE_COMPLETING,
        Stage::Assembling => EVD_STAGE_ASSEMBLING,
        Stage::Done => EVD_STAGE_DONE,
    }
}

impl From<&Progress> for evd_progress {
    fn from(p: &Progress) -> evd_progress {
        evd_progress {
            stage: stage_code(p.stage),
            balls: p.balls,
            vertices: p.vertices,
            edges: p.edges,
            fraction: p.fraction,
        }
    }
}

/// The C code of an edge kind.
pub(crate) fn edge_kind_code(kind: EdgeKind) -> u32 {
    match kind {
        EdgeKind::Segment => EVD_EDGE_SEGMENT,
        EdgeKind::Ray => EVD_EDGE_RAY,
        EdgeKind::Line => EVD_EDGE_LINE,
        EdgeKind::Closed => EVD_EDGE_CLOSED,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::{align_of, offset_of, size_of};

    #[test]
    fn layouts_match_the_header() {
        assert_eq!(size_of::<evd_ball>(), 32);
        assert_eq!(size_of::<evd_options>(), 16 + 2 * size_of::<usize>());
        assert_eq!(offset_of!(evd_options, progress), 8);
        assert_eq!(offset_of!(evd_options, user_data), 8 + size_of::<usize>());
        assert_eq!(offset_of!(evd_options, merge_within), 8 + 2 * size_of::<usize>());
        assert_eq!(size_of::<evd_progress>(), 8 + 3 * size_of::<usize>() + 8);
        assert_eq!(offset_of!(evd_progress, fraction), 8 + 3 * size_of::<usize>());
        assert_eq!(offset_of!(evd_vertex, center), 16);
        assert_eq!(size_of::<evd_vertex>(), 48);
        assert_eq!(size_of::<evd_edge>(), 20);
        assert_eq!(align_of::<evd_edge>(), 4);
        assert_eq!(size_of::<evd_face>(), 8);
        assert_eq!(size_of::<evd_ball_info>(), 8);
        assert_eq!(size_of::<evd_counts>(), 6 * size_of::<usize>());
    }

    #[test]
    fn constants_match_the_core() {
        assert_eq!(EVD_NONE, crate::NONE);
        for (k, c) in [
            (EdgeKind::Segment, 0),
            (EdgeKind::Ray, 1),
            (EdgeKind::Line, 2),
            (EdgeKind::Closed, 3),
        ] {
            assert_eq!(edge_kind_code(k), c);
            assert_eq!(k as u32, c);
        }
    }

    #[test]
    fn stages_keep_their_order_in_c() {
        let stages = [Stage::Preparing, Stage::Tracing, Stage::Completing, Stage::Assembling, Stage::Done];
        let codes: Vec<u32> = stages.iter().map(|&s| stage_code(s)).collect();
        assert_eq!(codes, [0, 1, 2, 3, 4]);
        let p = Progress { stage: Stage::Tracing, balls: 7, vertices: 3, edges: 5, fraction: 0.25 };
        let c = evd_progress::from(&p);
        assert_eq!((c.stage, c.balls, c.vertices, c.edges, c.fraction), (1, 7, 3, 5, 0.25));
    }

    #[test]
    fn core_records_read_as_c() {
        use crate::ffi::layout::{c_ball_infos, core_balls};
        use crate::BallInfo;
        let infos = [BallInfo::new(4, true, false), BallInfo::new(crate::NONE, false, false)];
        let c = c_ball_infos(&infos);
        assert_eq!(c[0].flags, EVD_BALL_HIDDEN | EVD_BALL_BOUNDED);
        assert_eq!(c[1], evd_ball_info { flags: 0, hidden_by: EVD_NONE });
        assert!(infos[0].hidden() && infos[0].bounded() && !infos[1].hidden() && !infos[1].bounded());
        let input = [evd_ball { x: 1.0, y: 2.0, z: 3.0, r: 4.0 }];
        assert_eq!(core_balls(&input), [Ball::new([1.0, 2.0, 3.0], 4.0)]);
        assert_eq!(Ball::from(&input[0]), Ball::new([1.0, 2.0, 3.0], 4.0));
    }

    #[test]
    fn options_are_validated() {
        assert_eq!(evd_options::defaults().to_core(), Ok(Options::default()));
        let with = |grid_cell| evd_options { grid_cell, ..evd_options::defaults() };
        assert!(with(2.5).to_core().is_ok());
        assert!(with(-0.0).to_core().is_ok());
        for bad in [
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -f64::MIN_POSITIVE,
        ] {
            assert!(with(bad).to_core().is_err(), "{bad}");
        }
    }
}
