//! The end-vertex search: which ball touches an edge first, ahead of a point on it.
//!
//! This is the paper's END-VERTEX-L (one scan with a running best) over the grid instead of over
//! all balls. The stopping rule is provable: a ball can end the edge before the current best
//! point only if it reaches one of the tangent spheres on the arc up to that point, and
//! [`EdgeFrame::reach`] bounds |p - q| + t over that arc for a centre q; so balls whose centres
//! are farther from q than that bound plus the largest radius are never needed. (Reaching the
//! best sphere alone is not enough on a curved edge: a ball can enter and leave the moving
//! tangent sphere before the best point.)
//!
//! The search runs in two phases so the bound is tight: a probe around the start sphere finds a
//! first best point; then the search is centred between the start and that point, where the arc's
//! spheres are, skipping the balls the probe already judged.

use crate::edge_frame::{EdgeFrame, Touch};
use crate::grid::{Grid, Visitor};
use crate::predicates;
use glam::{DVec3, DVec4};
use std::cmp::Ordering;

/// The balls of a build as the tracer sees them: every ball's event (hidden ones too, by input
/// index) and a grid over the visible ones.
pub(crate) struct Scene {
    pub events: Vec<DVec4>,
    pub grid: Grid,
    pub max_radius: f64,
    pub visible: Vec<u32>,
}

/// The first ball to touch an edge ahead of the frame's origin, and where.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hit {
    pub ball: u32,
    pub touch: Touch,
}

struct FirstTouch<'a> {
    scene: &'a Scene,
    frame: &'a EdgeFrame,
    exclude: &'a [u32],
    start: Option<u32>,
    best: Option<Hit>,
    /// Centre of the current search.
    centre: DVec3,
    limit: f64,
    /// When set, the centre of the finished probe and its radius: balls inside were judged.
    probed: Option<(DVec3, f64)>,
    /// Whether the limit follows the best point (phase 2) or stays the probe radius (phase 1).
    track_best: bool,
    buf: Vec<Touch>,
}

impl Visitor for FirstTouch<'_> {
    fn limit(&self) -> f64 {
        self.limit
    }

    fn visit(&mut self, ball: u32) {
        let e = self.scene.events[ball as usize];
        let c = e.truncate();
        if (c - self.centre).length_squared() > self.limit * self.limit || self.exclude.contains(&ball) {
            return;
        }
        if let Some((p, r)) = self.probed {
            if (c - p).length_squared() <= r * r {
                return;
            }
        }
        self.buf.clear();
        let is_start = self.start == Some(ball);
        self.frame.touches(e, is_start, &mut self.buf);
        let mut improved = false;
        for t in &self.buf {
            let better = match &self.best {
                None => true,
                Some(b) => predicates::first_along_edge(t.m, ball, b.touch.m, b.ball) == Ordering::Less,
            };
            if better {
                self.best = Some(Hit { ball, touch: *t });
                improved = true;
            }
        }
        if improved && self.track_best {
            self.tighten();
        }
    }
}

impl FirstTouch<'_> {
    fn tighten(&mut self) {
        let m = self.best.map(|b| b.touch.m);
        self.limit = self.limit.min(self.frame.reach(m, self.centre) + self.scene.max_radius);
    }
}

/// Searches the grid for the ball that touches the edge first ahead of the frame's origin, whose
/// sphere centre is `origin`. `exclude` holds the gate balls; `start`, when given, is the fourth
/// ball of the start vertex (its other touching point is a candidate too). `None`: no ball touches
/// the traced part, so it runs to infinity (or, on a closed conic, around without a vertex).
pub(crate) fn first_touch(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec3,
    exclude: &[u32],
    start: Option<u32>,
) -> Option<Hit> {
    let probe = frame.origin_radius().abs() + 2.0 * scene.max_radius;
    let mut v = FirstTouch {
        scene,
        frame,
        exclude,
        start,
        best: None,
        centre: origin,
        limit: probe,
        probed: None,
        track_best: false,
        buf: Vec::with_capacity(2),
    };
    scene.grid.search(origin, &mut v);
    v.probed = Some((origin, probe));
    v.track_best = true;
    if let Some(best) = v.best {
        v.centre = (origin + best.touch.point.truncate()) / 2.0;
    }
    v.limit = f64::INFINITY;
    v.tighten();
    // The second phase is needed unless its ball lies inside the probed one.
    if (v.centre - origin).length() + v.limit > probe {
        scene.grid.search(v.centre, &mut v);
    }
    v.best
}
