//! [`CheckSummary`]: what [`super::check`] returns for a valid diagram, the counts of its pieces
//! and the worst numeric residuals seen, printable on one line.

use std::fmt;

/// Counts of a diagram that passed [`check`](super::check), with the worst numeric residuals seen.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CheckSummary {
    pub balls: usize,
    pub hidden: usize,
    /// Balls whose region is marked bounded.
    pub bounded: usize,
    pub vertices: usize,
    /// Quadruples of balls that carry two vertices (both tangent spheres empty).
    pub double_quadruples: usize,
    /// Vertices with a negative radius (deeply overlapping balls).
    pub negative_vertices: usize,
    pub edges: usize,
    pub segments: usize,
    pub rays: usize,
    pub lines: usize,
    pub closed: usize,
    pub faces: usize,
    /// Faces with no edge (whole bisector sheets).
    pub edgeless_faces: usize,
    pub components: usize,
    /// The scene scale `L` the tolerances are relative to.
    pub scale: f64,
    /// Largest equidistance residual over all vertices, relative: `|dist_i − t| / (L + |t|)`.
    pub max_equidistance_error: f64,
    /// Smallest emptiness slack among the non-incident balls examined, relative:
    /// `(dist_j − t) / (L + |t|)`; `+inf` when no ball was examined.
    pub min_emptiness_slack: f64,
}

impl fmt::Display for CheckSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "balls {} (hidden {}, bounded {}), vertices {} (double quadruples {}, negative {}), \
             edges {} (segments {}, rays {}, lines {}, closed {}), faces {} (edge-less {}), \
             components {}; scale {:.4}, max equidistance error {:.2e}, min emptiness slack {:.2e}",
            self.balls,
            self.hidden,
            self.bounded,
            self.vertices,
            self.double_quadruples,
            self.negative_vertices,
            self.edges,
            self.segments,
            self.rays,
            self.lines,
            self.closed,
            self.faces,
            self.edgeless_faces,
            self.components,
            self.scale,
            self.max_equidistance_error,
            self.min_emptiness_slack
        )
    }
}
