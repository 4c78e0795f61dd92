//! From the tracer's records to the output model: faces from the edges' gate pairs, per-ball
//! regions, and connected components.

use crate::ball::Ball;
use crate::diagram::{kind_of, BallInfo, Diagram, Edge, EdgeKind, Face, Vertex, NONE};
use crate::flat::Flat;
use glam::DVec3;
use std::collections::{BTreeMap, BTreeSet};

/// Everything the tracer found.
#[derive(Default)]
pub(crate) struct Traced {
    /// The vertices, already in their output form (the event is centre and radius).
    pub vertices: Vec<Vertex>,
    /// Per vertex, its sphere label (0 or 1).
    pub spheres: Vec<u8>,
    /// Per vertex, bit k set once the edge in its slot k (the edge whose gates omit the k-th
    /// ball) is traced. Only whether a slot is traced is ever asked, so a byte does what four
    /// edge ids (16 bytes a vertex, a tenth of the tracing's memory) did.
    pub slots: Vec<u8>,
    pub edges: Vec<Edge>,
    /// Vertex-less edges by their sorted gates, with whether the conic is closed.
    pub vertexless: BTreeMap<[u32; 3], bool>,
    /// Faces on which no edge was found, by sorted ball pair.
    pub edgeless_faces: BTreeSet<[u32; 2]>,
    /// The vertices whose emptiness is not proven ([`Diagram::unproven_vertices`]), ascending.
    pub unproven: Vec<u32>,
    /// The vertices that are one of the two spheres a double sphere parts into
    /// (`tracer/parting.rs`), ascending.
    pub parted: Vec<u32>,
    /// The edges from a parted sphere that run all the way round their closed trisector, back
    /// to the double sphere ([`crate::Diagram::runs_round`]), ascending.
    pub round_trips: Vec<u32>,
    /// Edges whose two ends are one exact sphere, as (start, end), to be given one centre once
    /// the vertices have their final numbers (`tracer/tie_points.rs`).
    pub tie_points: Vec<[u32; 2]>,
}

/// Vertices and edges per visible ball reserved up front: molecular inputs have 6.4–6.8
/// vertices and twice as many edges per ball. Growing by doubling instead copies each array
/// and leaves the old copies' pages resident (a sixth of the peak); reserved pages that are
/// never written cost no memory, and the arrays are shrunk to their length at the end.
pub(crate) const VERTICES_PER_BALL: usize = 7;
const EDGES_PER_BALL: usize = 14;

impl Traced {
    pub fn with_capacity(visible: usize) -> Traced {
        Traced {
            vertices: Vec::with_capacity(VERTICES_PER_BALL * visible),
            spheres: Vec::with_capacity(VERTICES_PER_BALL * visible),
            slots: Vec::with_capacity(VERTICES_PER_BALL * visible),
            edges: Vec::with_capacity(EDGES_PER_BALL * visible),
            ..Traced::default()
        }
    }
}

/// The output model from the tracer's records (`hidden`: the hidden balls, ascending, with a
/// ball that contains each, or that each was merged into when the flag is set; `merge_within`:
/// [`crate::Options::merge_within`]). Each step frees what the next does not need, so that the
/// peak stays near the size of the diagram itself.
pub(crate) fn assemble(balls: &[Ball], hidden: &[(u32, u32, bool)], merge_within: f64, traced: Traced) -> Diagram {
    let Traced { mut vertices, mut spheres, slots, mut edges, vertexless, edgeless_faces, unproven, parted, round_trips, tie_points } = traced;
    crate::tracer::share_tie_points(&mut vertices, &tie_points);
    drop(tie_points);
    drop(parted);
    drop(slots);
    edges.reserve_exact(vertexless.len());
    let mut closed_edges = Vec::new();
    for (gates, closed) in &vertexless {
        if *closed {
            closed_edges.push(edges.len() as u32);
        }
        edges.push(Edge { gates: *gates, start: NONE, end: NONE });
    }
    vertices.shrink_to_fit();
    spheres.shrink_to_fit();
    edges.shrink_to_fit();
    let components = count_components(vertices.len(), &edges);
    let (faces, face_edges) = faces_of_pairs(balls.len(), &edges, &edgeless_faces);
    drop(edgeless_faces);
    let (ball_info, ball_faces) = regions(balls, hidden, &faces, &face_edges, &edges, &closed_edges);
    // The components' union-find array and the filing's counts were freed; the copy of the
    // balls, the last allocation, is the build's peak.
    crate::free_memory::release();
    Diagram {
        balls: balls.to_vec(),
        vertices,
        vertex_spheres: spheres,
        edges,
        closed_edges,
        round_trips,
        faces,
        face_edges,
        ball_info,
        ball_faces,
        components,
        unproven_vertices: unproven,
        merge_within,
    }
}

/// The faces, one per ball pair (a, b) that shares an edge or is an edge-less face, ascending
/// by (a, b), with their edges ascending in one flat list.
///
/// An edge with gates g0 < g1 < g2 bounds faces (g0, g1), (g0, g2) and (g1, g2): it is filed
/// twice under g0 and once under g1, and those 3 slots per edge become the face edge list in
/// place, ball by ball: each ball's entries are sorted by (other ball, edge) in a small scratch
/// buffer and written back. (A map from pair to a vector of edges cost a heap vector per face.)
fn faces_of_pairs(n: usize, edges: &[Edge], edgeless: &BTreeSet<[u32; 2]>) -> (Vec<Face>, Flat) {
    let Flat { start, items: mut list } = file_by_lower_gates(n, edges);
    let mut scratch: Vec<(u32, u32)> = Vec::new();
    // The faces array is allocated once, for as many faces as the filed entries could make
    // (each entry names at most one new partner), and shrunk at the end: only the pages
    // written are resident, and shrinking frees the rest where they are, without a copy.
    // (Growing it by doubling left the old copies' pages resident, a sixth of the peak;
    // counting the faces first was a second pass over the edges in ball order, one cache
    // miss per entry at 10⁶ balls.)
    let mut faces = Vec::with_capacity(list.len() + edgeless.len());
    let mut face_start = Vec::with_capacity(list.len() + edgeless.len() + 1);
    let mut pending = edgeless.iter().peekable();
    let mut write = 0usize;
    // Per other ball b: the ball a whose entries last named it, and b's place among a's
    // partners; and per partner, its other ball, its edge count, then where its next edge goes.
    let mut partner_of = vec![(NONE, 0u32); n];
    let mut partners: Vec<(u32, u32, u32)> = Vec::new();
    for a in 0..n {
        pairs_of(a, &start, &list, edges, &mut pending, &mut scratch);
        // The entries sorted by (other ball, edge) are those of each other ball in ascending
        // order, each one's in the order they came in (edges ascending, the edge-less entry,
        // whose NONE sorts after every edge, last): the partners are sorted, not the entries.
        partners.clear();
        for &(b, _) in scratch.iter() {
            if partner_of[b as usize].0 != a as u32 {
                partner_of[b as usize].0 = a as u32;
                partners.push((b, 0, 0));
            }
        }
        partners.sort_unstable();
        let offset = write;
        for (i, p) in partners.iter().enumerate() {
            partner_of[p.0 as usize].1 = i as u32;
        }
        for &(b, e) in scratch.iter() {
            if e != NONE {
                partners[partner_of[b as usize].1 as usize].1 += 1;
            }
        }
        for p in partners.iter_mut() {
            p.2 = write as u32;
            write += p.1 as usize;
        }
        // Ball a's entries are all read into the scratch, so its slots can be overwritten.
        for &(b, e) in scratch.iter() {
            if e != NONE {
                let p = &mut partners[partner_of[b as usize].1 as usize];
                list[p.2 as usize] = e;
                p.2 += 1;
            }
        }
        let mut at = offset;
        for &(b, count, _) in partners.iter() {
            faces.push(Face { balls: [a as u32, b] });
            face_start.push(at as u32);
            at += count as usize;
        }
    }
    debug_assert_eq!(write, list.len());
    face_start.push(write as u32);
    faces.shrink_to_fit();
    face_start.shrink_to_fit();
    (faces, Flat { start: face_start, items: list })
}

/// Ball a's (other ball, edge) entries for its faces with larger balls, edges ascending (as
/// filed) and each gate once per edge; an edge-less face (a, b) gives (b, NONE), after them
/// all, which is not written out.
fn pairs_of<'a>(
    a: usize,
    start: &[u32],
    list: &[u32],
    edges: &[Edge],
    edgeless: &mut std::iter::Peekable<impl Iterator<Item = &'a [u32; 2]>>,
    scratch: &mut Vec<(u32, u32)>,
) {
    let entries = &list[start[a] as usize..start[a + 1] as usize];
    // Room for every entry's partner (each edge's entries give one partner apiece).
    scratch.clear();
    scratch.resize(entries.len(), (NONE, NONE));
    let (mut len, mut previous) = (0, NONE);
    for &e in entries {
        // The two entries of an edge under its smallest gate are adjacent.
        if e != previous {
            // Gates ascend, and a is the smallest or the middle one: the partners are the two
            // larger gates, or the largest alone. Chosen without a branch on the gates, whose
            // loads (one cache miss each at 10⁶ balls) then overlap instead of waiting on a
            // mispredicted branch each.
            let g = edges[e as usize].gates;
            scratch[len] = (g[1], e);
            len += usize::from(g[0] as usize == a);
            scratch[len] = (g[2], e);
            len += 1;
            previous = e;
        }
    }
    scratch.truncate(len);
    while let Some(&&[x, y]) = edgeless.peek() {
        if x as usize != a {
            break;
        }
        scratch.push((y, NONE));
        edgeless.next();
    }
}

/// Edge ids filed per ball: twice under the smallest gate, once under the middle one,
/// ascending per ball.
fn file_by_lower_gates(n: usize, edges: &[Edge]) -> Flat {
    debug_assert!(edges.iter().all(|e| e.gates[0] < e.gates[1] && e.gates[1] < e.gates[2]));
    Flat::file(n, || {
        edges.iter().enumerate().flat_map(|(id, e)| [e.gates[0], e.gates[0], e.gates[1]].map(|g| (g, id as u32)))
    })
}

/// Per ball: what the diagram says of it, and its faces ascending in one flat list (`hidden`:
/// the hidden balls, ascending, with a ball that contains each or that each was merged into).
fn regions(
    balls: &[Ball],
    hidden: &[(u32, u32, bool)],
    faces: &[Face],
    face_edges: &Flat,
    edges: &[Edge],
    closed_edges: &[u32],
) -> (Vec<BallInfo>, Flat) {
    let n = balls.len();
    let ball_faces =
        Flat::file(n, || faces.iter().enumerate().flat_map(|(id, f)| f.balls.map(|b| (b, id as u32))));
    let ends = region_ends(n, faces, face_edges, edges, closed_edges);
    let mut hidden = hidden.iter().peekable();
    let ball_info = (0..n)
        .map(|b| {
            let (hidden_by, merged) = hidden.next_if(|&&(h, _, _)| h as usize == b).map_or((NONE, false), |&(_, by, merged)| (by, merged));
            let bounded = region_is_bounded(b, ball_faces.of(b), ends[b], faces, balls);
            BallInfo::new(hidden_by, bounded, merged)
        })
        .collect();
    (ball_info, ball_faces)
}

/// What a region's edges say of its extent, per ball: some edge runs to infinity or some face
/// has no edge (`OPEN`), some edge ends at a vertex (`CLOSED_BY_VERTEX`). The edges of a ball's
/// faces are the edges it is a gate of, so one pass over the edges in their order finds both,
/// without looking the edges up face by face.
fn region_ends(n: usize, faces: &[Face], face_edges: &Flat, edges: &[Edge], closed: &[u32]) -> Vec<u8> {
    let mut ends = vec![0u8; n];
    for (k, e) in edges.iter().enumerate() {
        let mark = match kind_of(edges, closed, k) {
            EdgeKind::Ray | EdgeKind::Line => OPEN,
            EdgeKind::Segment => CLOSED_BY_VERTEX,
            EdgeKind::Closed => 0,
        };
        e.gates.iter().for_each(|&g| ends[g as usize] |= mark);
    }
    for (f, face) in faces.iter().enumerate() {
        if face_edges.of(f).is_empty() {
            face.balls.iter().for_each(|&b| ends[b as usize] |= OPEN);
        }
    }
    ends
}

const OPEN: u8 = 1;
const CLOSED_BY_VERTEX: u8 = 2;

/// A region is bounded when it has faces, none of its edges runs to infinity and none of its
/// faces lacks edges (`ends`, from [`region_ends`]). A region whose only edges are closed conics
/// (the paper's "big brothers") says nothing by its edges; it is unbounded exactly when its
/// ball is extreme in some direction d among its neighbours (c_b·d + r_b above every
/// neighbour's), tested on a fixed set of directions — exact for the configurations such
/// regions come from, not proven in general.
fn region_is_bounded(b: usize, faces_of_b: &[u32], ends: u8, faces: &[Face], balls: &[Ball]) -> bool {
    if faces_of_b.is_empty() || ends & OPEN != 0 {
        return false;
    }
    if ends & CLOSED_BY_VERTEX != 0 {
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
