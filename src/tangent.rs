//! (in progress) tangent spheres of four balls.
use crate::ball::Ball;
/// A sphere tangent to four balls: centre and signed radius.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentSphere { pub center: [f64; 3], pub radius: f64 }
/// The spheres externally tangent to four balls (0, 1 or 2), ordered by the solver's canonical
/// parameter; empty for degenerate set-ups with infinitely many.
pub fn tangent_spheres(_balls: [&Ball; 4]) -> Vec<TangentSphere> { Vec::new() }
