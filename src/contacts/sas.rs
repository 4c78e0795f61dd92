//! Shrake–Rupley SAS areas and a Monte Carlo estimate of region volumes inside SAS balls.

use std::f64::consts::PI;

use super::neighbors::Neighbors;
use super::pair::{add, dist, dot, scale, sub};
use super::visible;
use crate::splitmix::SplitMix;
use crate::Diagram;

/// `n` nearly uniform unit vectors: the golden-angle spiral, z = 1 − (2k + 1)/n.
pub fn golden_spiral(n: usize) -> Vec<[f64; 3]> {
    let golden = PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|k| {
            let z = 1.0 - (2 * k + 1) as f64 / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let (s, c) = (golden * k as f64).sin_cos();
            [r * c, r * s, z]
        })
        .collect()
}

/// The SAS area of every ball of `d` (Shrake–Rupley with `points` points per sphere): the
/// fraction of its sphere of radius r + `probe` outside every other visible ball's SAS ball,
/// times the sphere's area. Hidden balls get 0.
pub fn sas_areas(d: &Diagram, probe: f64, points: usize) -> Vec<f64> {
    let balls = d.balls();
    let vis = visible(d);
    let neighbors = Neighbors::new(balls, &vis, probe);
    let dirs = golden_spiral(points.max(1));
    let mut out = vec![0.0; balls.len()];
    let mut near: Vec<([f64; 3], f64)> = Vec::new();
    for (i, b) in balls.iter().enumerate() {
        if !vis[i] {
            continue;
        }
        let big = b.radius + probe;
        near.clear();
        near.extend(neighbors.of(i).iter().map(|&j| {
            let o = &balls[j as usize];
            (o.center, (o.radius + probe) * (o.radius + probe))
        }));
        let mut last = 0usize;
        let mut exposed = 0usize;
        for u in &dirs {
            let x = add(b.center, scale(*u, big));
            let covers = |k: usize| {
                let (c, r2) = near[k];
                let v = sub(x, c);
                dot(v, v) < r2
            };
            if !near.is_empty() && covers(last) {
                continue;
            }
            match (0..near.len()).find(|&k| covers(k)) {
                Some(k) => last = k,
                None => exposed += 1,
            }
        }
        out[i] = 4.0 * PI * big * big * exposed as f64 / dirs.len() as f64;
    }
    out
}

/// A Monte Carlo estimate of the volume of ball `i`'s region inside its SAS ball (radius
/// r + `probe`), from `samples` uniform points of that ball (seeded): the estimate and its
/// standard error. A point x is in the region when no other visible ball is nearer than ball i
/// by |x − c| − r.
pub fn monte_carlo_volume(d: &Diagram, i: usize, probe: f64, samples: usize, seed: u64) -> (f64, f64) {
    let balls = d.balls();
    if d.ball_info()[i].hidden() {
        return (0.0, 0.0);
    }
    let b = &balls[i];
    let big = b.radius + probe;
    let others: Vec<usize> = (0..balls.len())
        .filter(|&j| j != i && !d.ball_info()[j].hidden())
        .filter(|&j| dist(balls[j].center, b.center) < big + balls[j].radius + probe)
        .collect();
    let mut rng = SplitMix(seed);
    let (mut hit, mut n) = (0usize, 0usize);
    while n < samples {
        let v = [rng.unit() * 2.0 - 1.0, rng.unit() * 2.0 - 1.0, rng.unit() * 2.0 - 1.0];
        if dot(v, v) > 1.0 {
            continue;
        }
        n += 1;
        let x = add(b.center, scale(v, big));
        let own = dist(x, b.center) - b.radius;
        if others.iter().all(|&j| dist(x, balls[j].center) - balls[j].radius >= own) {
            hit += 1;
        }
    }
    let ball = 4.0 / 3.0 * PI * big * big * big;
    let f = hit as f64 / n as f64;
    (ball * f, ball * (f * (1.0 - f) / n as f64).sqrt())
}
