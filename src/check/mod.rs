//! An independent invariant checker for a [`Diagram`].
//!
//! [`check`] verifies a diagram against the definition of the Euclidean (additively weighted)
//! Voronoi diagram of balls and against the combinatorial rules of the output model. It has its
//! own plain-`f64` numerics and calls none of the crate's solvers or predicates, so the tests can
//! use it as an oracle for the tracer.
//!
//! # Tolerances
//!
//! Let `L` be the scene scale: the diagonal of the bounding box of all centres plus the largest
//! radius (`1` when that is `0`). For a vertex of signed radius `t`, `tol(t) = 1e-7 · (L + |t|)`
//! ([`VERTEX_TOL`]).
//!
//! * equidistance: `| |v − c_i| − r_i − t | ≤ tol(t)` for each of the vertex's four balls;
//! * emptiness: `|v − c_j| − r_j ≥ t − tol(t)` for every other non-hidden ball `j`, and where
//!   that slack is within `tol(t)` of zero, the exact predicate
//!   ([`crate::predicates::side_of_tangent_sphere`]) must not put ball `j` inside the true
//!   sphere of the vertex's four balls;
//! * containment ([`CONTAIN_TOL`]): a hidden ball `i` with `hidden_by = j` must satisfy
//!   `|c_i − c_j| + r_i ≤ r_j + 1e-9·L`, unless it was merged into `j`
//!   ([`crate::BallInfo::merged`]): then `j` is kept, first in the merging's order, with centre
//!   and radius within [`crate::Diagram::merge_within`] of `i`'s; a non-hidden ball `i` must have
//!   no non-hidden ball `j` with `|c_i − c_j| + r_i < r_j − 1e-9·L`, and no exact duplicate or
//!   concentric larger ball.
//!
//! * vertex-less pieces: an edge-less face has no boundary, so it must be the whole bisector
//!   sheet of its balls, and a Line or Closed edge the whole trisector of its gates; the sheet
//!   is sampled at radii up to `1e4·L` from its axis and the trisector at heights up to `1e4·L`
//!   above the centres' plane, each sample with the emptiness tolerance;
//! * segments and rays on hyperbola-branch trisectors (which are graphs over the height above
//!   the gates' centre plane): a segment's inside is sampled at 1/4, 1/2, 3/4 of its height
//!   range, and one of a ray's two height directions must be free out to `1e3·L`; a ray or
//!   a Line on an ellipse, or a Closed edge on a hyperbola, is an error (conic type from the
//!   sign of `|w|² − 1`, judged outside ±[`CONIC_TOL`]), as is a ray whose gates' centres are
//!   collinear (shown exactly; the trisector is then a circle).
//!
//! * faces that must exist: when the point between two balls at equal distance from both has
//!   every other ball farther by more than the tolerance, the two must share a face (all pairs
//!   up to [`PAIR_ALL_LIMIT`] visible balls, else pairs closer than `4 r_max` (two grid cells for points));
//! * edges that must exist: when a sampled point of the trisector of three balls (the heights
//!   of the vertex-less pieces) has every other ball farther by more than the tolerance, the
//!   three must be the gates of an edge (every triple up to 16 visible balls, else the triples
//!   that share faces pairwise; skipped above 2,000 visible balls).
//!
//! Everything else (indices, degrees, face cycles, ball face lists, components) is exact.
//!
//! What it cannot see: most pieces missing altogether (e.g. a vertex-less edge together with
//! its faces among more than 16 visible balls, when no face that must exist is among them), and
//! free parts of trisectors between the sampled heights; the tests' brute force covers that
//! for small inputs.
//!
//! Emptiness is checked by brute force over all balls for up to [`BRUTE_FORCE_LIMIT`] balls and
//! through a uniform grid above that: a ball `j` can be closer than `t` to `v` only if
//! `|v − c_j| < t + r_j ≤ t + r_max`, so only the cells meeting that sphere are visited. The
//! sampled points of edges and edge-less faces use the grid above [`SAMPLE_BRUTE_LIMIT`] balls.

// `check_with_limit` runs the stages in order, each in its own file: `indices` (stage 1),
// `vertices` (2), `balls` (3 and 6), `edges` (4), `faces` (5), `vertexless` (8), `branches` (9),
// `required_faces` (10), `required_edges` (11) and `components` (7, last). They share the `Context`, report through
// `report`, and use the plain-`f64` helpers of `vec3`, the `grid`, the samplers `sheet` and
// `trisector`, and the sample test of `intruder`.
mod balls;
mod branches;
mod components;
mod edges;
mod faces;
#[cfg(test)]
mod fixtures;
mod grid;
mod indices;
mod intruder;
mod report;
mod required_edges;
mod required_faces;
mod sheet;
mod summary;
mod trisector;
mod vec3;
mod vertexless;
mod vertices;

use crate::ball::Ball;
use crate::diagram::Diagram;
use grid::Candidates;
use intruder::Intruders;
use report::Report;
use vec3::{norm, sub};

pub use summary::CheckSummary;

/// Relative tolerance of the vertex checks (equidistance and emptiness), see the module docs.
pub const VERTEX_TOL: f64 = 1e-7;
/// Relative tolerance of the containment (hidden ball) checks, see the module docs.
pub const CONTAIN_TOL: f64 = 1e-9;
/// At most this many messages are returned, followed by one line counting the rest.
pub const MAX_MESSAGES: usize = 50;
/// Up to this many visible balls, every pair is tested for a face that must exist; above,
/// only pairs closer than `4 r_max` (two grid cells for points).
pub const PAIR_ALL_LIMIT: usize = 400;
/// Margin on the conic-type form `|w|² − 1` (dimensionless) below which the type of a
/// trisector (ellipse or hyperbola) is not judged.
pub const CONIC_TOL: f64 = 1e-6;
/// Up to this many balls, vertex emptiness and containment are checked by brute force.
pub const BRUTE_FORCE_LIMIT: usize = 5000;
/// Up to this many balls, the sampled points of edges and edge-less faces are checked by
/// brute force; above, through the grid (there are several samples per edge).
pub const SAMPLE_BRUTE_LIMIT: usize = 64;

/// Checks every invariant of `d` (see the module docs). Returns the counts, or all violations
/// found (at most [`MAX_MESSAGES`] messages plus one line counting the rest).
pub fn check(d: &Diagram) -> Result<CheckSummary, Vec<String>> {
    check_with_limit(d, BRUTE_FORCE_LIMIT)
}

/// Runs [`check`] and panics with every message when the diagram is invalid.
pub fn assert_valid(d: &Diagram) -> CheckSummary {
    match check(d) {
        Ok(s) => s,
        Err(msgs) => panic!(
            "invalid diagram ({} balls, {} vertices, {} edges, {} faces): {} violation(s):\n  {}",
            d.balls.len(),
            d.vertices.len(),
            d.edges.len(),
            d.faces.len(),
            msgs.len(),
            msgs.join("\n  ")
        ),
    }
}

/// What the stages after stage 1 share: the diagram and what is derived from its balls.
struct Context<'a> {
    d: &'a Diagram,
    balls: &'a [Ball],
    /// The scene scale `L` ([`scene_scale`]).
    scale: f64,
    hidden: Vec<bool>,
    visible: Vec<bool>,
    n_visible: usize,
    /// The largest radius of a visible ball (0 when there is none).
    rmax: f64,
    /// Above this many balls, emptiness and containment go through the grid.
    brute_limit: usize,
}

impl<'a> Context<'a> {
    fn new(d: &'a Diagram, brute_limit: usize) -> Self {
        let balls = &d.balls;
        let scale = scene_scale(balls);
        let hidden: Vec<bool> = d.ball_info.iter().map(|b| b.hidden()).collect();
        let visible: Vec<bool> = hidden.iter().map(|h| !h).collect();
        let rmax = balls
            .iter()
            .zip(&visible)
            .filter(|(_, v)| **v)
            .map(|(b, _)| b.radius)
            .fold(0.0, f64::max);
        let n_visible = visible.iter().filter(|&&v| v).count();
        Context {
            d,
            balls,
            scale,
            hidden,
            visible,
            n_visible,
            rmax,
            brute_limit,
        }
    }

    /// The grid over the visible balls above `limit` balls, else brute force.
    fn candidates(&self, limit: usize) -> Candidates {
        Candidates::new(self.balls, &self.visible, self.balls.len() > limit)
    }
}

/// [`check`] with a chosen brute-force limit (0 forces the grid; used by the unit tests).
pub(crate) fn check_with_limit(
    d: &Diagram,
    brute_limit: usize,
) -> Result<CheckSummary, Vec<String>> {
    let mut r = Report {
        msgs: Vec::new(),
        more: 0,
    };
    let n = d.balls.len();
    let nv = d.vertices.len();
    let ne = d.edges.len();
    let nf = d.faces.len();

    // Stage 1: indices in range, ascending, distinct; kinds match ends.
    if !indices::check_indices(d, &mut r) {
        return Err(r.finish());
    }
    let ctx = Context::new(d, brute_limit);
    // Stage 2: geometry of vertices.
    let vertices = vertices::check_vertices(&ctx, &mut r);
    // Stage 3: hidden balls.
    balls::check_hidden(&ctx, &mut r);
    // Stage 4: edges and vertex degrees.
    let edges = edges::check_edges(&ctx, &mut r);
    // Stage 5: faces.
    let faces = faces::check_faces(&ctx, &mut r);
    // Stage 6: per-ball face lists and boundedness.
    let bounded = balls::check_ball_faces(&ctx, &faces.unbounded, &mut r);
    // Stages 8 and 9: sampled points of vertex-less pieces, then of segments and rays on
    // hyperbola branches, judged alike.
    let intruders = Intruders::new(&ctx);
    vertexless::check_vertexless(&ctx, &intruders, &mut r);
    branches::check_branches(&ctx, &intruders, &mut r);
    // Stage 10: faces that must exist; stage 11: edges that must exist.
    required_faces::check_required_faces(&ctx, &mut r);
    required_edges::check_required_edges(&ctx, &intruders, &mut r);
    // Stage 7: components.
    let components = components::check_components(d, &mut r);

    if r.any() {
        return Err(r.finish());
    }
    Ok(CheckSummary {
        balls: n,
        hidden: n - ctx.n_visible,
        bounded,
        vertices: nv,
        double_quadruples: vertices.double_quadruples,
        negative_vertices: vertices.negative,
        edges: ne,
        segments: edges.segments,
        rays: edges.rays,
        lines: edges.lines,
        closed: edges.closed,
        faces: nf,
        edgeless_faces: faces.edgeless,
        components,
        scale: ctx.scale,
        max_equidistance_error: vertices.max_equidistance_error,
        min_emptiness_slack: vertices.min_emptiness_slack,
    })
}

/// The scene scale: bounding-box diagonal of the centres plus the largest radius, or 1.
pub fn scene_scale(balls: &[Ball]) -> f64 {
    if balls.is_empty() {
        return 1.0;
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut rmax: f64 = 0.0;
    for b in balls {
        for k in 0..3 {
            lo[k] = lo[k].min(b.center[k]);
            hi[k] = hi[k].max(b.center[k]);
        }
        rmax = rmax.max(b.radius);
    }
    let l = norm(sub(hi, lo)) + rmax;
    if l > 0.0 && l.is_finite() {
        l
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::{assemble, big_brothers, expect_ok, tetra, tetra_with};
    use super::*;
    use crate::diagram::{BallInfo, NONE};

    #[test]
    fn valid_diagrams_pass() {
        let empty = assemble(vec![], vec![], vec![], vec![], vec![], vec![], 0);
        let s = expect_ok(&empty);
        assert_eq!(
            (s.balls, s.vertices, s.edges, s.faces, s.components),
            (0, 0, 0, 0, 0)
        );

        let one = assemble(
            vec![Ball::new([1.0, 2.0, 3.0], 1.0)],
            vec![],
            vec![],
            vec![],
            vec![NONE],
            vec![false],
            0,
        );
        expect_ok(&one);

        let two = assemble(
            vec![Ball::new([0.0; 3], 1.0), Ball::new([3.0, 0.0, 0.0], 1.5)],
            vec![],
            vec![],
            vec![([0, 1], vec![])],
            vec![NONE; 2],
            vec![false; 2],
            0,
        );
        let s = expect_ok(&two);
        assert_eq!((s.faces, s.edgeless_faces), (1, 1));

        let s = expect_ok(&tetra());
        assert_eq!((s.vertices, s.rays, s.faces, s.components), (1, 4, 6, 1));
        assert!(s.max_equidistance_error < 1e-15);

        let s = expect_ok(&big_brothers());
        assert_eq!((s.closed, s.faces, s.bounded), (1, 3, 1));

        // A hidden ball inside ball 0 and a duplicate of ball 1.
        let d = tetra_with(
            vec![
                Ball::new([1.1, 1.0, 1.0], 0.2),
                Ball::new([1.0, -1.0, -1.0], 0.5),
            ],
            vec![0, 1],
        );
        let s = expect_ok(&d);
        assert_eq!(s.hidden, 2);
    }

    #[test]
    fn each_merge_is_checked() {
        let mut balls: Vec<Ball> = (0..4).map(|k| Ball::new([k as f64 * 2.0, (k * k % 3) as f64, (k % 2) as f64 * 3.0], 1.0)).collect();
        balls.push(Ball::new([1e-7, 0.0, 0.0], 1.0));
        let d = crate::Diagram::build(&balls, &crate::Options { merge_within: 1e-6, ..Default::default() }).expect("a diagram");
        expect_ok(&d);
        assert!(d.ball_info[4].merged() && d.ball_info[4].hidden_by == 0);
        // Beyond the tolerance, merged into a ball that is merged itself, or into one that does
        // not come first in the order: each is reported.
        let says = |d: &Diagram, what: &str| check(d).err().is_some_and(|m| m.iter().any(|l| l.contains(what)));
        let mut narrow = d.clone();
        narrow.merge_within = 1e-8;
        assert!(says(&narrow, "apart, radii"));
        let mut chained = d.clone();
        chained.ball_info[0] = BallInfo::new(4, false, true);
        assert!(says(&chained, "which is merged itself"));
        let mut reversed = chained.clone();
        reversed.ball_info[4] = BallInfo::new(NONE, false, false);
        assert!(says(&reversed, "does not come first"));
        assert!(!says(&d, "merged"));
    }

    #[test]
    #[should_panic(expected = "invalid diagram")]
    fn assert_valid_panics() {
        let mut d = tetra();
        d.components = 5;
        assert_valid(&d);
    }
}
