//! The end-vertex search: which ball touches an edge first, ahead of a point on it.
//!
//! This is the paper's END-VERTEX-L (one scan with a running best) over the grid instead of over
//! all balls. The stopping rule is provable: a ball can end the edge before the current best
//! point only if it reaches one of the tangent spheres on the arc up to that point, and
//! [`EdgeFrame::cover`] gives a few balls that hold all those spheres; so a ball farther than its
//! radius from every covering ball is never needed, and a box of grid cells farther than the
//! largest radius from all of them is never opened. (Reaching the best sphere alone is not enough
//! on a curved edge: a ball can enter and leave the moving tangent sphere before the best point.)
//!
//! The search runs in two phases: a probe around the start sphere usually finds the end; then the
//! cover of the arc up to the best point decides what else must be looked at, skipping the balls
//! the probe already judged. The cover shrinks whenever the best point improves.

use crate::edge_frame::{EdgeFrame, Touch};
use crate::grid::{BoxVisitor, Grid};
use crate::predicates;
use glam::{DVec3, DVec4};
use std::cmp::Ordering;

/// Pieces of the arc's cover: more pieces fit growing spheres better but cost more per box.
const COVER_PIECES: usize = 6;

/// The balls of a build as the tracer sees them: every ball's event (hidden ones too, by input
/// index) and a grid over the visible ones.
pub(crate) struct Scene {
    pub events: Vec<DVec4>,
    pub grid: Grid,
    pub max_radius: f64,
    pub visible: Vec<u32>,
    /// An upper bound on the spread of the visible centres: the scale of tolerances, and what
    /// makes an edge frame's origin far (`EdgeFrame::order_by_height_if_far`).
    pub extent: f64,
}

impl Scene {
    /// The visible balls but `b` whose centres are within r_b + r_k + 2 r_max of b's: those
    /// that can share a face with b through a small ball between them.
    pub fn balls_near(&self, b: u32) -> Vec<u32> {
        struct Near<'a> {
            scene: &'a Scene,
            b: u32,
            limit: f64,
            found: Vec<u32>,
        }
        impl crate::grid::Visitor for Near<'_> {
            fn limit(&self) -> f64 {
                self.limit
            }
            fn visit(&mut self, k: u32) {
                let (eb, ek) = (self.scene.events[self.b as usize], self.scene.events[k as usize]);
                let reach = -eb.w - ek.w + 2.0 * self.scene.max_radius;
                if k != self.b && (eb.truncate() - ek.truncate()).length() <= reach {
                    self.found.push(k);
                }
            }
        }
        let eb = self.events[b as usize];
        let mut near = Near { scene: self, b, limit: -eb.w + 3.0 * self.max_radius, found: Vec::new() };
        self.grid.search(eb.truncate(), &mut near);
        near.found
    }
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
    origin: DVec3,
    exclude: &'a [u32],
    start: Option<(u32, DVec4)>,
    best: Option<Hit>,
    /// Balls (centre, radius) holding every sphere that still matters; empty = everything.
    region: Vec<(DVec3, f64)>,
    unbounded: bool,
    /// The probe ball, once probed: balls inside it were judged already.
    probed: Option<(DVec3, f64)>,
    /// Whether the region follows the best point (phase 2) or stays the probe (phase 1).
    track_best: bool,
    buf: Vec<Touch>,
}

fn box_distance(lo: DVec3, hi: DVec3, p: DVec3) -> f64 {
    (lo - p).max(p - hi).max(DVec3::ZERO).length()
}

impl BoxVisitor for FirstTouch<'_> {
    fn may_hold(&self, lo: DVec3, hi: DVec3) -> bool {
        let reach = self.scene.max_radius;
        self.unbounded || self.region.iter().any(|&(q, r)| box_distance(lo, hi, q) <= r + reach)
    }

    fn priority(&self, lo: DVec3, hi: DVec3) -> f64 {
        box_distance(lo, hi, self.origin)
    }

    fn visit(&mut self, ball: u32) {
        let e = self.scene.events[ball as usize];
        let (c, radius) = (e.truncate(), -e.w);
        let inside = |&(q, r): &(DVec3, f64)| (c - q).length_squared() <= (r + radius) * (r + radius);
        if !(self.unbounded || self.region.iter().any(inside)) || self.exclude.contains(&ball) {
            return;
        }
        if let Some((p, r)) = self.probed {
            if (c - p).length_squared() <= (r + radius) * (r + radius) {
                return;
            }
        }
        self.buf.clear();
        match self.start {
            Some((s, twin)) if s == ball => self.frame.touch_at(twin, e, &mut self.buf),
            _ => self.frame.touches(e, false, &mut self.buf),
        }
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
            self.cover_arc();
        }
    }
}

impl FirstTouch<'_> {
    /// The spatial box that holds every relevant ball centre: the region's balls grown by the
    /// largest radius.
    fn bounds(&self) -> Option<(DVec3, DVec3)> {
        if self.unbounded {
            return None;
        }
        let grow = self.scene.max_radius;
        let init = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        let b = self.region.iter().fold(init, |(lo, hi), &(q, r)| (lo.min(q - (r + grow)), hi.max(q + (r + grow))));
        (b.0.is_finite() && b.1.is_finite()).then_some(b)
    }

    /// Replaces the region by the cover of the arc up to the best point (the whole traced part
    /// when there is none).
    fn cover_arc(&mut self) {
        let until = self.best.map(|b| b.touch.m);
        let mut region = std::mem::take(&mut self.region);
        self.unbounded = !self.frame.cover(until, COVER_PIECES, &mut region);
        self.region = region;
    }
}

/// Searches the grid for the ball that touches the edge first ahead of the frame's origin, whose
/// sphere centre is `origin`. `exclude` holds the gate balls; `start`, when given, is the fourth
/// ball of the start vertex with its other touching point (the start vertex's twin sphere),
/// a candidate too. `None`: no ball touches
/// the traced part, so it runs to infinity (or, on a closed conic, around without a vertex).
pub(crate) fn first_touch(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec3,
    exclude: &[u32],
    start: Option<(u32, DVec4)>,
) -> Option<Hit> {
    let probe = (origin, frame.origin_radius().abs() + scene.max_radius);
    let mut v = FirstTouch {
        scene,
        frame,
        origin,
        exclude,
        start,
        best: None,
        region: vec![probe],
        unbounded: false,
        probed: None,
        track_best: false,
        buf: Vec::with_capacity(2),
    };
    scene.grid.search_boxes(v.bounds(), &mut v);
    v.probed = Some(probe);
    v.track_best = true;
    v.cover_arc();
    let (p, r) = probe;
    let covered = !v.unbounded && v.region.iter().all(|&(q, rq)| (q - p).length() + rq <= r);
    if !covered {
        scene.grid.search_boxes(v.bounds(), &mut v);
    }
    v.best
}

/// The first ball ahead whose four balls with the gates really have an external tangent sphere,
/// with the quadruple (sorted) and the solver's answer. A touch the solver does not confirm (four
/// dependent events, e.g. coplanar equal balls met by rounding far along a straight edge) is
/// excluded and the search repeated, a bounded number of times.
pub(crate) fn confirmed_touch(
    scene: &Scene,
    frame: &EdgeFrame,
    origin: DVec4,
    gates: [u32; 3],
    exclude: &mut Vec<u32>,
    start: Option<(u32, DVec4)>,
) -> Result<Option<(Hit, [u32; 4], crate::tangent::Solution)>, crate::error::Error> {
    for _ in 0..8 {
        let Some(hit) = first_touch(scene, frame, origin.truncate(), exclude, start) else { return Ok(None) };
        let mut quad = [gates[0], gates[1], gates[2], hit.ball];
        quad.sort_unstable();
        let events = quad.map(|b| scene.events[b as usize]);
        match crate::tangent::solve(events, true) {
            Some(solution) if !solution.roots.is_empty() => return Ok(Some((hit, quad, solution))),
            _ => exclude.push(hit.ball),
        }
    }
    Err(crate::error::Error::Degenerate {
        detail: format!("the solver refutes every ball touching the edge of balls {gates:?}"),
    })
}
