//! Geometry of the diagram: edges as exact conics (rational quadratic Bézier arcs), faces as
//! meshes of their hyperboloid sheets, and the areas and volumes of faces and regions.
//!
//! Everything here is computed on demand from a built [`crate::Diagram`]; the topology is not
//! changed by it. Unbounded parts are measured inside a [`Bound`] the caller gives.

/// A sphere that clips unbounded edges, faces and regions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    pub center: [f64; 3],
    pub radius: f64,
}

/// How finely curves and faces are sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resolution {
    /// The longest chord of a sampled edge and the spacing of a face's interior samples, in
    /// the input's length unit.
    pub max_edge_length: f64,
    /// Unbounded edges, faces and regions are cut at this sphere.
    pub bound: Bound,
}

mod bezier;
mod conic;
mod edge_bezier;
mod edge_clip;
mod edge_curve;
mod trisector;

pub use bezier::RationalBezier;
pub use conic::{Conic, ConicKind};
pub use edge_bezier::EDGE_ARC_MAX_TURN;
pub use edge_curve::{edge_point_radius, edge_polyline, EdgeCurve};
pub use trisector::{equal_angle_tangent, planar_apollonius, trisector};
