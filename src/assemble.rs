//! From the tracer's records to the output model: faces from the edges' gate pairs, per-ball
//! regions, and connected components.

use crate::ball::Ball;
use crate::diagram::{BallInfo, Diagram, Edge, EdgeKind, Face, Vertex, NONE};
use glam::{DVec3, DVec4};
use std::collections::{BTreeMap, BTreeSet};

/// A vertex as the tracer keeps it: sorted balls, sphere label, event (centre, radius) and the
/// edge in each slot (slot k: the edge whose gates omit the k-th ball).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TracedVertex {
    pub balls: [u32; 4],
    pub sphere: u8,
    pub event: DVec4,
    pub edges: [u32; 4],
    /// The other external tangent sphere of the same four balls, if there is one.
    pub twin: Option<DVec4>,
}

/// Everything the tracer found.
#[derive(Default)]
pub(crate) struct Traced {
    pub vertices: Vec<TracedVertex>,
    pub edges: Vec<Edge>,
    /// Vertex-less edges by their sorted gates, with whether the conic is closed.
    pub vertexless: BTreeMap<[u32; 3], bool>,
    /// Faces on which no edge was found, by sorted ball pair.
    pub edgeless_faces: BTreeSet<[u32; 2]>,
}

pub(crate) fn assemble(balls: &[Ball], hidden_by: &[Option<u32>], traced: Traced) -> Diagram {
    let vertices: Vec<Vertex> = traced
        .vertices
        .iter()
        .map(|v| Vertex { balls: v.balls, sphere: v.sphere, center: [v.event.x, v.event.y, v.event.z], radius: v.event.w })
        .collect();
    let mut edges = traced.edges;
    for (gates, closed) in &traced.vertexless {
        let kind = if *closed { EdgeKind::Closed } else { EdgeKind::Line };
        edges.push(Edge { gates: *gates, start: NONE, end: NONE, kind });
    }
    let mut by_pair: BTreeMap<[u32; 2], Vec<u32>> = BTreeMap::new();
    for (id, e) in edges.iter().enumerate() {
        let [a, b, c] = e.gates;
        for pair in [[a, b], [a, c], [b, c]] {
            by_pair.entry(pair).or_default().push(id as u32);
        }
    }
    for pair in &traced.edgeless_faces {
        by_pair.entry(*pair).or_default();
    }
    let mut faces = Vec::with_capacity(by_pair.len());
    let mut face_edge_list = Vec::new();
    let mut faces_of_ball: Vec<Vec<u32>> = vec![Vec::new(); balls.len()];
    for (pair, list) in &by_pair {
        let id = faces.len() as u32;
        faces.push(Face { balls: *pair, edges_offset: face_edge_list.len() as u32, edges_count: list.len() as u32 });
        face_edge_list.extend_from_slice(list);
        faces_of_ball[pair[0] as usize].push(id);
        faces_of_ball[pair[1] as usize].push(id);
    }
    let mut ball_info = Vec::with_capacity(balls.len());
    let mut ball_face_list = Vec::new();
    for (b, list) in faces_of_ball.iter().enumerate() {
        let bounded = region_is_bounded(b, list, &faces, &face_edge_list, &edges, balls);
        ball_info.push(BallInfo {
            hidden: hidden_by[b].is_some(),
            hidden_by: hidden_by[b].unwrap_or(NONE),
            bounded,
            faces_offset: ball_face_list.len() as u32,
            faces_count: list.len() as u32,
        });
        ball_face_list.extend_from_slice(list);
    }
    let components = count_components(vertices.len(), &edges);
    Diagram { balls: balls.to_vec(), vertices, edges, faces, face_edge_list, ball_info, ball_face_list, components }
}

/// A region is bounded when it has faces, none of its edges runs to infinity and none of its
/// faces lacks edges. A region whose only edges are closed conics (the paper's "big brothers")
/// says nothing by its edges; it is unbounded exactly when its ball is extreme in some direction
/// d among its neighbours (c_b·d + r_b above every neighbour's), tested on a fixed set of
/// directions — exact for the configurations such regions come from, not proven in general.
fn region_is_bounded(b: usize, faces_of_b: &[u32], faces: &[Face], fel: &[u32], edges: &[Edge], balls: &[Ball]) -> bool {
    if faces_of_b.is_empty() {
        return false;
    }
    let mut any_vertex = false;
    for &f in faces_of_b {
        let face = &faces[f as usize];
        let list = &fel[face.edges_offset as usize..(face.edges_offset + face.edges_count) as usize];
        if list.is_empty() {
            return false;
        }
        for &e in list {
            match edges[e as usize].kind {
                EdgeKind::Ray | EdgeKind::Line => return false,
                EdgeKind::Segment => any_vertex = true,
                EdgeKind::Closed => {}
            }
        }
    }
    if any_vertex {
        return true;
    }
    let neighbours: Vec<usize> = faces_of_b
        .iter()
        .map(|&f| faces[f as usize].balls)
        .map(|[x, y]| if x as usize == b { y as usize } else { x as usize })
        .collect();
    !dominates_some_direction(b, &neighbours, balls)
}

fn dominates_some_direction(b: usize, others: &[usize], balls: &[Ball]) -> bool {
    let support = |i: usize, d: DVec3| DVec3::from_array(balls[i].center).dot(d) + balls[i].radius;
    let count = 4096;
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..count).any(|k| {
        let z = 1.0 - 2.0 * (k as f64 + 0.5) / count as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = golden * k as f64;
        let d = DVec3::new(r * phi.cos(), r * phi.sin(), z);
        others.iter().all(|&j| support(b, d) > support(j, d))
    })
}

/// Connected components of the edge graph: vertices joined by their edges, plus one for each
/// vertex-less edge.
fn count_components(n_vertices: usize, edges: &[Edge]) -> u32 {
    let mut parent: Vec<u32> = (0..n_vertices as u32).collect();
    fn root(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    let mut vertexless = 0;
    for e in edges {
        match (e.start, e.end) {
            (NONE, NONE) => vertexless += 1,
            (s, NONE) | (NONE, s) => {
                let _ = root(&mut parent, s);
            }
            (s, t) => {
                let (a, b) = (root(&mut parent, s), root(&mut parent, t));
                parent[a as usize] = b;
            }
        }
    }
    let roots = (0..n_vertices as u32).filter(|&v| root(&mut parent, v) == v).count();
    (roots + vertexless) as u32
}
