//! Hand-built diagrams and assertions shared by the checker's unit tests.
//!
//! The fixtures are small diagrams whose every piece is known (a regular tetrahedron of balls,
//! two big balls around a small one, three balls in a triangle); a test breaks one invariant
//! and expects the message of the stage that guards it, with and without the grid.

use super::{check_with_limit, CheckSummary, BRUTE_FORCE_LIMIT};
use crate::ball::Ball;
use crate::diagram::{BallInfo, Diagram, Edge, Face, Vertex, NONE};
use crate::flat::Flat;

/// Assembles a diagram; ball face lists are derived from the faces, every vertex has sphere
/// label 0 and no edge is closed.
pub(super) fn assemble(
    balls: Vec<Ball>,
    vertices: Vec<Vertex>,
    edges: Vec<Edge>,
    faces: Vec<([u32; 2], Vec<u32>)>,
    hidden_by: Vec<u32>,
    bounded: Vec<bool>,
    components: u32,
) -> Diagram {
    let fs = faces.iter().map(|(pair, _)| Face { balls: *pair }).collect();
    let face_edges: Vec<Vec<u32>> = faces.iter().map(|(_, es)| es.clone()).collect();
    let ball_faces: Vec<Vec<u32>> = (0..balls.len() as u32)
        .map(|i| (0..faces.len() as u32).filter(|&f| faces[f as usize].0.contains(&i)).collect())
        .collect();
    let ball_info = (0..balls.len()).map(|i| BallInfo::new(hidden_by[i], bounded[i], false)).collect();
    Diagram {
        balls,
        vertex_spheres: vec![0; vertices.len()],
        vertices,
        edges,
        closed_edges: Vec::new(),
        round_trips: Vec::new(),
        faces: fs,
        face_edges: Flat::from_rows(&face_edges),
        ball_info,
        ball_faces: Flat::from_rows(&ball_faces),
        components,
        unproven_vertices: Vec::new(),
        merge_within: 0.0,
    }
}

const PAIRS: [[u32; 2]; 6] = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];

/// Four equal balls at the corners of a regular tetrahedron: one vertex, four rays, six faces.
/// Extra balls (far away or hidden) can be appended with `extra` and `hidden_by`.
pub(super) fn tetra_with(extra: Vec<Ball>, extra_hidden_by: Vec<u32>) -> Diagram {
    let mut balls = vec![
        Ball::new([1.0, 1.0, 1.0], 0.5),
        Ball::new([1.0, -1.0, -1.0], 0.5),
        Ball::new([-1.0, 1.0, -1.0], 0.5),
        Ball::new([-1.0, -1.0, 1.0], 0.5),
    ];
    let m = extra.len();
    balls.extend(extra);
    let vertices = vec![Vertex {
        balls: [0, 1, 2, 3],
        center: [0.0; 3],
        radius: 3f64.sqrt() - 0.5,
    }];
    let edges: Vec<Edge> = (0..4u32)
        .map(|k| {
            let g: Vec<u32> = (0..4).filter(|&x| x != k).collect();
            Edge {
                gates: [g[0], g[1], g[2]],
                start: 0,
                end: NONE,
            }
        })
        .collect();
    let faces = PAIRS
        .iter()
        .map(|p| (*p, (0..4u32).filter(|k| !p.contains(k)).collect()))
        .collect();
    let mut hidden_by = vec![NONE; 4];
    hidden_by.extend(extra_hidden_by);
    assert_eq!(hidden_by.len(), 4 + m);
    let bounded = vec![false; 4 + m];
    assemble(balls, vertices, edges, faces, hidden_by, bounded, 1)
}

pub(super) fn tetra() -> Diagram {
    tetra_with(vec![], vec![])
}

pub(super) fn big_brothers() -> Diagram {
    let balls = vec![
        Ball::new([-10.5, 0.0, 0.0], 10.0),
        Ball::new([10.5, 0.0, 0.0], 10.0),
        Ball::new([0.0, 0.0, 0.0], 1.0),
    ];
    let edges = vec![Edge {
        gates: [0, 1, 2],
        start: NONE,
        end: NONE,
    }];
    let faces = vec![([0, 1], vec![0]), ([0, 2], vec![0]), ([1, 2], vec![0])];
    let mut d = assemble(
        balls,
        vec![],
        edges,
        faces,
        vec![NONE; 3],
        vec![false, false, true],
        1,
    );
    d.closed_edges = vec![0];
    d
}

pub(super) fn expect_violation(d: &Diagram, needle: &str) {
    for limit in [BRUTE_FORCE_LIMIT, 0] {
        match check_with_limit(d, limit) {
            Ok(s) => panic!(
                "expected a violation containing {needle:?} (limit {limit}), got Ok: {s}"
            ),
            Err(msgs) => assert!(
                msgs.iter().any(|m| m.contains(needle)),
                "expected a violation containing {needle:?} (limit {limit}), got:\n{}",
                msgs.join("\n")
            ),
        }
    }
}

pub(super) fn expect_ok(d: &Diagram) -> CheckSummary {
    let a =
        check_with_limit(d, BRUTE_FORCE_LIMIT).unwrap_or_else(|m| panic!("{}", m.join("\n")));
    let b = check_with_limit(d, 0).unwrap_or_else(|m| panic!("grid: {}", m.join("\n")));
    assert_eq!(a.vertices, b.vertices);
    a
}

pub(super) fn triangle(extra: Vec<Ball>) -> Diagram {
    let mut balls = vec![
        Ball::new([0.0, 0.0, 0.0], 1.0),
        Ball::new([4.0, 0.5, 0.0], 1.0),
        Ball::new([1.0, 3.7, 0.4], 1.0),
    ];
    let m = extra.len();
    balls.extend(extra);
    let edges = vec![Edge {
        gates: [0, 1, 2],
        start: NONE,
        end: NONE,
    }];
    let faces = vec![([0, 1], vec![0]), ([0, 2], vec![0]), ([1, 2], vec![0])];
    assemble(
        balls,
        vec![],
        edges,
        faces,
        vec![NONE; 3 + m],
        vec![false; 3 + m],
        1,
    )
}
