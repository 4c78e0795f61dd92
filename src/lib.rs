//! evd — the Euclidean (additively weighted, Apollonius) Voronoi diagram of 3D balls,
//! computed by tracing edges from vertex to vertex (Kim, Cho & Kim, CAD 37 (2005) 1412–1424).
//!
//! The distance from a point `p` to a ball `(c, r)` is `|p - c| - r`. The diagram's vertices are
//! centres of empty spheres tangent to four balls, its edges are conic arcs equidistant from three
//! balls, and its faces are hyperboloid sheets between two balls.
//!
//! The core (everything but [`ffi`]) is plain Rust and never imports the FFI layer.
//!
//! ```
//! use evd::{Ball, Diagram, Options};
//! let balls = [
//!     Ball::new([0.0, 0.0, 0.0], 1.0),
//!     Ball::new([4.0, 0.0, 0.0], 1.2),
//!     Ball::new([0.0, 4.0, 0.0], 0.8),
//!     Ball::new([0.0, 0.0, 4.0], 1.0),
//!     Ball::new([3.0, 3.0, 3.0], 1.1),
//! ];
//! let d = Diagram::build(&balls, &Options::default()).unwrap();
//! assert!(d.vertices().len() >= 2);
//! ```

mod arc_hull;
mod axis_circle;
mod assemble;
mod ball;
mod cell_span;
pub mod check;
pub mod contacts;
mod dependence;
mod diagram;
mod discovery;
mod error;
mod exact;
mod exact_axis_circle;
mod exact_curvature;
mod exact_parting;
mod exact_sphere;
mod exact_trisector;
mod exact_twin;
mod face_pairs;
mod far;
mod far_exact;
mod flat;
mod flat_scene;
mod free_memory;
pub mod geometry;
mod grid;
mod height_order;
mod hidden;
mod infinity;
mod minkowski;
mod merge;
mod missing_faces;
mod near_duplicates;
mod near_pairs;
#[cfg(feature = "molecule")]
pub mod molecule;
mod options;
mod perturbation;
pub mod predicates;
mod progress;
mod ray_hits;
mod search;
mod spatial_order;
mod sphere_proof;
mod splitmix;
mod tangent;
mod edge_frame;
mod tracer;

pub mod ffi;

pub use ball::{Ball, MAX_MAGNITUDE};
pub use diagram::{BallInfo, Diagram, Edge, EdgeKind, Face, Vertex, NONE};
pub use error::Error;
pub use geometry::{Bound, Resolution};
pub use options::Options;
pub use progress::{Flow, Progress, Stage, EDGES_PER_BALL, REPORT_EVERY};
pub use tangent::{tangent_spheres, TangentSphere};

/// The crate version, as in Cargo.toml.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
