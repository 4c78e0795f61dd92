//! TEMPORARY stand-in for the edge sampler of branch geom-edges: samples Segment edges as
//! straight lines between their vertex centres (exact for equal radii only) and nothing else.

use super::Resolution;
use crate::{Diagram, EdgeKind};

pub fn straight_polyline(d: &Diagram, edge: usize, res: &Resolution) -> Vec<[f64; 3]> {
    let e = &d.edges()[edge];
    if e.kind != EdgeKind::Segment {
        return Vec::new();
    }
    let (a, b) = (d.vertices()[e.start as usize].center, d.vertices()[e.end as usize].center);
    let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
    let n = (len / res.max_edge_length).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            if k == n {
                b
            } else {
                [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]
            }
        })
        .collect()
}
