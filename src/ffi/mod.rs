//! The C ABI of evd: a thin layer over [`crate::Diagram::build`].
//!
//! Everything here is `#[repr(C)]` data, `extern "C"` functions and constants whose names are
//! exactly what C sees (`evd_*`, `EVD_*`); `include/evd.h` is generated from this module by
//! cbindgen 0.29.4 (see `cbindgen.toml` and `scripts/check-header.sh`). The contract is the
//! doc comment of each item (copied into the header) and the README's C API section.
//!
//! Conventions (as in rustls-ffi):
//! - every function that can fail returns [`evd_status`]; outputs are written only on success
//!   (except `evd_build`, which sets `*out = NULL` whenever `out` itself is not NULL and the
//!   build fails);
//! - every pointer argument is checked for NULL;
//! - every entry point runs inside [`std::panic::catch_unwind`]: a panic becomes
//!   `EVD_ERR_INTERNAL` and its message becomes this thread's [`evd_last_error`];
//! - the message of the last failed call is thread-local, so independent calls from several
//!   threads do not interfere.
//!
//! The core never imports this module; this module only uses the core's public API.

#![allow(non_camel_case_types)]

mod access;
mod build;
mod contacts;
mod edge_geometry;
mod guard;
mod layout;
mod last_error;
mod mesh;
mod status;
mod types;
mod version;

#[cfg(test)]
mod contacts_tests;
#[cfg(test)]
mod edge_geometry_tests;
#[cfg(test)]
mod mesh_tests;
#[cfg(test)]
mod progress_tests;
#[cfg(test)]
mod tests;

pub use access::{
    evd_diagram_ball_face_offsets, evd_diagram_ball_faces, evd_diagram_balls, evd_diagram_counts,
    evd_diagram_edge_kind, evd_diagram_edges, evd_diagram_face_edge_offsets, evd_diagram_face_edges,
    evd_diagram_faces, evd_diagram_unproven_vertices, evd_diagram_vertex_spheres,
    evd_diagram_vertices,
};
pub use build::{evd_build, evd_diagram, evd_diagram_free, evd_options_default};
pub use contacts::{
    evd_atom_measure, evd_contact, evd_contacts, evd_contacts_anomalies, evd_contacts_atoms,
    evd_contacts_build, evd_contacts_free, evd_contacts_pairs, EVD_CONTACTS_SAS_POINTS,
};
pub use edge_geometry::{
    evd_bezier, evd_beziers_free, evd_diagram_edge_arcs, evd_diagram_edge_bezier,
    evd_diagram_edge_conic, evd_diagram_edge_polyline, evd_points_free, EVD_CONIC_CIRCLE,
    EVD_CONIC_ELLIPSE, EVD_CONIC_HYPERBOLA, EVD_CONIC_LINE, EVD_CONIC_PARABOLA,
};
pub use last_error::evd_last_error;
pub use mesh::{
    evd_diagram_face_area, evd_diagram_region_measure, evd_face_mesh, evd_face_mesh_build,
    evd_face_mesh_free, evd_face_mesh_measure, evd_face_mesh_triangles, evd_face_mesh_vertices,
    evd_measure, evd_region_measure, EVD_CLIPPED,
};
pub use status::{evd_status, evd_status_code, evd_status_message};
pub use types::{
    evd_ball, evd_ball_info, evd_counts, evd_edge, evd_face, evd_options, evd_progress,
    evd_progress_fn, evd_vertex, EVD_BALL_BOUNDED, EVD_BALL_HIDDEN, EVD_BALL_MERGED, EVD_EDGE_CLOSED,
    EVD_EDGE_LINE, EVD_EDGE_RAY, EVD_EDGE_SEGMENT, EVD_NONE, EVD_STAGE_ASSEMBLING,
    EVD_STAGE_COMPLETING, EVD_STAGE_DONE, EVD_STAGE_PREPARING, EVD_STAGE_TRACING,
};
pub use version::evd_version;
