//! Progress reports of a build, and how an observer cancels it.
//!
//! [`crate::Diagram::build_with_progress`] calls its observer now and then on the calling
//! thread: at the start of every [`Stage`], and within the long stages every
//! [`REPORT_EVERY`] units of work (a traced edge, a walk from a ball, a probed trisector), so
//! that the cost of observing is one counter comparison per unit of work.

use crate::error::Error;

/// The parts of a build, in the order they run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Stage {
    /// Finding the hidden balls and building the spatial grid.
    Preparing,
    /// Walks from balls to their first vertices, and the tracing of edges from vertex to vertex:
    /// the bulk of the time.
    Tracing,
    /// What the first tracing cannot reach: the unbounded edges from infinity, vertex-less
    /// edges, faces without a traced edge.
    Completing,
    /// Building faces and regions from the traced edges.
    Assembling,
    /// The diagram is complete; reported once, last.
    Done,
}

/// One progress report.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    pub stage: Stage,
    /// Input balls.
    pub balls: usize,
    /// Vertices found so far. At [`Stage::Done`], the diagram's vertex count.
    pub vertices: usize,
    /// Edges traced so far. At [`Stage::Done`], the diagram's edge count (vertex-less edges,
    /// which are only counted when assembled, included).
    pub edges: usize,
    /// An estimate of the part of the build done, in [0, 1]: never smaller than in an earlier
    /// report of the same build, and 1 only at [`Stage::Done`]. It assumes about
    /// [`EDGES_PER_BALL`] edges per visible ball, as in molecular and random inputs; for other
    /// inputs it can stall below the next stage's share or jump at a stage change.
    pub fraction: f64,
}

/// The observer's answer to a report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flow {
    Continue,
    /// Stop the build: it returns [`Error::Cancelled`] (the answer to the [`Stage::Done`]
    /// report is ignored: the diagram is complete by then).
    Cancel,
}

/// Units of work between two reports within a stage. A traced edge costs microseconds, so a
/// report comes every few milliseconds: often enough for a progress bar, rarely enough that the
/// call costs nothing measurable.
pub const REPORT_EVERY: u32 = 4096;

/// Edges per visible ball that the fraction assumes (molecular inputs: about 13).
pub const EDGES_PER_BALL: f64 = 13.0;

/// Where each stage starts on the fraction scale: the shares of the time measured on random
/// inputs at protein density (3e4 and 1e5 balls): preparing under 1 %, tracing about 80 %,
/// completing 15-20 %, assembling 1-2 %.
fn stage_start(stage: Stage) -> f64 {
    match stage {
        Stage::Preparing => 0.0,
        Stage::Tracing => 0.02,
        Stage::Completing => 0.80,
        Stage::Assembling => 0.98,
        Stage::Done => 1.0,
    }
}

/// Turns the tracer's counts into throttled, monotone reports for an observer, and its answers
/// into [`Error::Cancelled`].
pub(crate) struct Reporter<'a> {
    observer: &'a mut dyn FnMut(Progress) -> Flow,
    balls: usize,
    expected_edges: f64,
    stage: Stage,
    /// Units of work since the last report.
    work: u32,
    fraction: f64,
}

impl<'a> Reporter<'a> {
    pub fn new(observer: &'a mut dyn FnMut(Progress) -> Flow, balls: usize) -> Self {
        let expected_edges = EDGES_PER_BALL * balls.max(1) as f64;
        Reporter { observer, balls, expected_edges, stage: Stage::Preparing, work: 0, fraction: 0.0 }
    }

    /// Sets the number of visible balls (known once the hidden ones are found), on which the
    /// estimate of the edge count rests.
    pub fn set_visible(&mut self, visible: usize) {
        self.expected_edges = EDGES_PER_BALL * visible.max(1) as f64;
    }

    /// Enters `stage` and reports it, whatever the throttle says.
    pub fn stage(&mut self, stage: Stage, vertices: usize, edges: usize) -> Result<(), Error> {
        self.stage = stage;
        self.report(vertices, edges)
    }

    /// One unit of work done; every [`REPORT_EVERY`]-th reports.
    #[inline]
    pub fn tick(&mut self, vertices: usize, edges: usize) -> Result<(), Error> {
        self.work += 1;
        if self.work < REPORT_EVERY {
            return Ok(());
        }
        self.report(vertices, edges)
    }

    /// The last report, with the diagram's counts; the observer cannot cancel any more.
    pub fn done(&mut self, vertices: usize, edges: usize) {
        self.stage = Stage::Done;
        self.fraction = 1.0;
        let p = Progress { stage: Stage::Done, balls: self.balls, vertices, edges, fraction: 1.0 };
        let _ = (self.observer)(p);
    }

    fn report(&mut self, vertices: usize, edges: usize) -> Result<(), Error> {
        self.work = 0;
        self.fraction = self.fraction.max(self.estimate(edges));
        let p = Progress { stage: self.stage, balls: self.balls, vertices, edges, fraction: self.fraction };
        match (self.observer)(p) {
            Flow::Continue => Ok(()),
            Flow::Cancel => Err(Error::Cancelled),
        }
    }

    /// The stage's start, plus, while tracing, the share of the expected edges traced — kept
    /// below the next stage's start (and so below 1) however many edges there are.
    fn estimate(&self, edges: usize) -> f64 {
        let start = stage_start(self.stage);
        if self.stage != Stage::Tracing {
            return start;
        }
        let span = stage_start(Stage::Completing) - start;
        let traced = (edges as f64 / self.expected_edges).min(0.999);
        start + span * traced
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_throttled_and_stages_are_not() {
        let mut seen = Vec::new();
        let mut observer = |p: Progress| {
            seen.push(p);
            Flow::Continue
        };
        let mut r = Reporter::new(&mut observer, 10);
        r.stage(Stage::Tracing, 0, 0).unwrap();
        for e in 0..2 * REPORT_EVERY as usize {
            r.tick(e / 4, e).unwrap();
        }
        r.stage(Stage::Completing, 1, 2).unwrap();
        r.done(3, 4);
        let stages: Vec<Stage> = seen.iter().map(|p| p.stage).collect();
        assert_eq!(stages, [Stage::Tracing, Stage::Tracing, Stage::Tracing, Stage::Completing, Stage::Done]);
        assert_eq!((seen[1].edges, seen[2].edges), (REPORT_EVERY as usize - 1, 2 * REPORT_EVERY as usize - 1));
    }

    #[test]
    fn fraction_is_monotone_below_one_until_done() {
        let mut fractions = Vec::new();
        let mut observer = |p: Progress| {
            fractions.push(p.fraction);
            Flow::Continue
        };
        // 10 balls expect 130 edges; far more are traced, and a later stage reports fewer.
        let mut r = Reporter::new(&mut observer, 10);
        r.stage(Stage::Tracing, 0, 0).unwrap();
        r.stage(Stage::Tracing, 0, 65).unwrap();
        r.stage(Stage::Tracing, 0, 100_000).unwrap();
        r.stage(Stage::Completing, 0, 1).unwrap();
        r.stage(Stage::Assembling, 0, 0).unwrap();
        r.done(0, 0);
        assert!(fractions.windows(2).all(|w| w[0] <= w[1]), "{fractions:?}");
        assert!(fractions[..5].iter().all(|&f| (0.0..1.0).contains(&f)), "{fractions:?}");
        assert!((fractions[1] - (0.02 + 0.78 * 0.5)).abs() < 1e-12, "{fractions:?}");
        assert!(fractions[2] < 0.80 && fractions[2] > 0.79, "{fractions:?}");
        assert_eq!(fractions[5], 1.0);
    }

    #[test]
    fn cancel_becomes_the_error_except_when_done() {
        let mut calls = 0;
        let mut observer = |_: Progress| {
            calls += 1;
            Flow::Cancel
        };
        let mut r = Reporter::new(&mut observer, 1);
        assert_eq!(r.stage(Stage::Preparing, 0, 0), Err(Error::Cancelled));
        r.done(0, 0);
        assert_eq!(calls, 2);
    }
}
