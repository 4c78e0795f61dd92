//! Neighbour lists: for each visible ball, the other visible balls whose solvent-accessible
//! balls overlap its own (`|c_i − c_j| < r_i + r_j + 2p`), from a uniform cell list.
//!
//! These are the only balls that can be nearer than ball i to a point within distance p of it:
//! if `|x − c_j| − r_j < |x − c_i| − r_i ≤ p` then `|c_i − c_j| < r_i + r_j + 2p`.

use std::collections::HashMap;

use super::pair::dist;
use crate::Ball;

pub(crate) struct Neighbors {
    starts: Vec<u32>,
    items: Vec<u32>,
}

impl Neighbors {
    /// Lists of `balls` where `visible[i]`; invisible balls get empty lists and are in none.
    /// Each list is sorted by increasing distance.
    pub fn new(balls: &[Ball], visible: &[bool], probe: f64) -> Neighbors {
        let r_max = balls
            .iter()
            .zip(visible)
            .filter(|(_, v)| **v)
            .map(|(b, _)| b.radius)
            .fold(0.0, f64::max);
        let cell = (2.0 * (r_max + probe)).max(1e-9);
        let key = |p: [f64; 3]| p.map(|c| (c / cell).floor() as i64);
        let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
        for (i, b) in balls.iter().enumerate() {
            if visible[i] {
                cells.entry(key(b.center)).or_default().push(i as u32);
            }
        }
        let mut starts = Vec::with_capacity(balls.len() + 1);
        let mut items = Vec::new();
        starts.push(0);
        let mut near: Vec<(f64, u32)> = Vec::new();
        for (i, b) in balls.iter().enumerate() {
            if visible[i] {
                near.clear();
                let k = key(b.center);
                for dx in -1..=1 {
                    for dy in -1..=1 {
                        for dz in -1..=1 {
                            let Some(list) = cells.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) else {
                                continue;
                            };
                            for &j in list {
                                if j as usize == i {
                                    continue;
                                }
                                let o = &balls[j as usize];
                                let dij = dist(b.center, o.center);
                                if dij < b.radius + o.radius + 2.0 * probe {
                                    near.push((dij, j));
                                }
                            }
                        }
                    }
                }
                near.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
                items.extend(near.iter().map(|&(_, j)| j));
            }
            starts.push(items.len() as u32);
        }
        Neighbors { starts, items }
    }

    pub fn of(&self, i: usize) -> &[u32] {
        &self.items[self.starts[i] as usize..self.starts[i + 1] as usize]
    }
}
