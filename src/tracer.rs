//! The edge tracer: from a vertex, follow each of its four edges to the vertex that ends it.
//!
//! A stack holds (vertex, slot) pairs: slot k of a vertex is its edge whose gates are the
//! vertex's balls without the k-th. Popping one, the tracer searches for the first ball ahead
//! (`search.rs`); the end vertex is looked up by its four balls and sphere label in a hash map
//! (the paper's VIDIC), created if new — and then its three other edges are pushed. Every other
//! component is reached by a walk (`discovery.rs`) from a ball that has no face yet.

use crate::assemble::{assemble, Traced, TracedVertex};
use crate::ball::Ball;
use crate::diagram::{Diagram, Edge, EdgeKind, NONE};
use crate::discovery::{walk, Found};
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::grid::Grid;
use crate::hidden::find_hidden;
use crate::minkowski::event;
use crate::options::Options;
use crate::search::{confirmed_touch, Scene};
use crate::tangent;
use glam::{DVec3, DVec4};
use std::collections::hash_map::Entry;
use std::collections::HashMap;

pub(crate) fn build(balls: &[Ball], options: &Options) -> Result<Diagram, Error> {
    let hidden_by = find_hidden(balls, options.grid_cell);
    let visible: Vec<u32> = (0..balls.len() as u32).filter(|&i| hidden_by[i as usize].is_none()).collect();
    let points: Vec<(u32, DVec3)> =
        visible.iter().map(|&i| (i, DVec3::from_array(balls[i as usize].center))).collect();
    let scene = Scene {
        events: balls.iter().map(event).collect(),
        grid: Grid::new(&points, options.grid_cell),
        max_radius: visible.iter().map(|&i| balls[i as usize].radius).fold(0.0, f64::max),
        visible,
    };
    let mut tracer = Tracer::new(&scene, balls.len());
    for &b in &scene.visible {
        if !tracer.has_face[b as usize] {
            tracer.discover_from(b)?;
        }
    }
    Ok(assemble(balls, &hidden_by, tracer.traced))
}

struct Tracer<'a> {
    scene: &'a Scene,
    traced: Traced,
    index: HashMap<([u32; 4], u8), u32>,
    stack: Vec<(u32, u8)>,
    has_face: Vec<bool>,
}

impl<'a> Tracer<'a> {
    fn new(scene: &'a Scene, n: usize) -> Self {
        Tracer { scene, traced: Traced::default(), index: HashMap::new(), stack: Vec::new(), has_face: vec![false; n] }
    }

    fn discover_from(&mut self, b: u32) -> Result<(), Error> {
        match walk(self.scene, b)? {
            Found::Vertex(balls, y) => {
                let (id, _) = self.vertex_at(balls, y)?;
                self.stack.extend((0..4).map(|s| (id, s)));
                self.run()
            }
            Found::VertexlessEdge(gates, closed) => {
                let gates = sorted3(gates);
                if self.traced.vertexless.insert(gates, closed).is_none() {
                    gates.iter().for_each(|&g| self.has_face[g as usize] = true);
                }
                Ok(())
            }
            Found::EdgelessFace(pair) => {
                let pair = if pair[0] < pair[1] { pair } else { [pair[1], pair[0]] };
                self.traced.edgeless_faces.insert(pair);
                pair.iter().for_each(|&g| self.has_face[g as usize] = true);
                Ok(())
            }
            Found::Alone => Ok(()),
        }
    }

    /// Traces edges until the stack is empty. Terminates: each (vertex, slot) is traced once and
    /// there are finitely many vertices (at most two per quadruple of balls).
    fn run(&mut self) -> Result<(), Error> {
        while let Some((v, slot)) = self.stack.pop() {
            if self.traced.vertices[v as usize].edges[slot as usize] != NONE {
                continue;
            }
            self.trace(v, slot)?;
        }
        Ok(())
    }

    fn trace(&mut self, v: u32, slot: u8) -> Result<(), Error> {
        let rec = self.traced.vertices[v as usize];
        let start = rec.balls[slot as usize];
        let gates = omit(rec.balls, slot);
        let ev = |i: u32| self.scene.events[i as usize];
        let mut frame =
            EdgeFrame::new(gates.map(ev), rec.event).ok_or_else(|| degenerate("an edge frame at a vertex", &rec.balls))?;
        frame.face_away_from(ev(start)).ok_or_else(|| degenerate("an edge direction at a vertex", &rec.balls))?;
        // The start ball can end this edge only at the other tangent sphere of the same four
        // balls (its twin), taken from the solver: the frame's own second root of the start
        // ball is unreliable at far vertices of flat quadruples, where it lands near the start.
        let mut exclude = vec![gates[0], gates[1], gates[2]];
        let start_ball = match rec.twin {
            Some(twin) => Some((start, twin)),
            None => {
                exclude.push(start);
                None
            }
        };
        let edge_id = self.traced.edges.len() as u32;
        let Some((hit, quad, solution)) = confirmed_touch(self.scene, &frame, rec.event, gates, &mut exclude, start_ball)? else {
            self.traced.vertices[v as usize].edges[slot as usize] = edge_id;
            self.traced.edges.push(Edge { gates, start: v, end: NONE, kind: EdgeKind::Ray });
            return Ok(());
        };
        let (w, created) = self.vertex_from(quad, hit.touch.point, solution);
        let w_slot = quad.iter().position(|&b| b == hit.ball).unwrap() as u8;
        let arrival = self.traced.vertices[w as usize].edges[w_slot as usize];
        if (w == v && w_slot == slot) || arrival != NONE {
            return Err(degenerate("an edge that ends at an already traced edge", &quad));
        }
        self.traced.vertices[w as usize].edges[w_slot as usize] = edge_id;
        self.traced.vertices[v as usize].edges[slot as usize] = edge_id;
        self.traced.edges.push(Edge { gates, start: v, end: w, kind: EdgeKind::Segment });
        if created {
            self.stack.extend((0..4u8).filter(|&s| s != w_slot).map(|s| (w, s)));
        }
        Ok(())
    }

    /// The vertex of these four balls nearest to `y`: found in the index, or created at the
    /// solver's root (so that a vertex's position does not depend on which edge reached it).
    fn vertex_at(&mut self, balls: [u32; 4], y: DVec4) -> Result<(u32, bool), Error> {
        let balls = sorted4(balls);
        let events = balls.map(|b| self.scene.events[b as usize]);
        let solution = tangent::solve(events, true).ok_or_else(|| degenerate("a vertex's tangent spheres", &balls))?;
        if solution.roots.is_empty() {
            return Err(degenerate("a vertex the solver does not find", &balls));
        }
        Ok(self.vertex_from(balls, y, solution))
    }

    fn vertex_from(&mut self, balls: [u32; 4], y: DVec4, solution: tangent::Solution) -> (u32, bool) {
        let label = solution.label_of(y);
        let id = self.traced.vertices.len() as u32;
        match self.index.entry((balls, label)) {
            Entry::Occupied(e) => (*e.get(), false),
            Entry::Vacant(e) => {
                e.insert(id);
                let event = solution.roots[(label as usize).min(solution.roots.len() - 1)];
                let twin = (solution.roots.len() == 2).then(|| solution.roots[1 - label as usize]);
                self.traced.vertices.push(TracedVertex { balls, sphere: label, event, edges: [NONE; 4], twin });
                balls.iter().for_each(|&b| self.has_face[b as usize] = true);
                (id, true)
            }
        }
    }
}

fn omit(balls: [u32; 4], slot: u8) -> [u32; 3] {
    let mut out = [0; 3];
    let mut j = 0;
    for (k, &b) in balls.iter().enumerate() {
        if k != slot as usize {
            out[j] = b;
            j += 1;
        }
    }
    out
}

fn sorted4(mut b: [u32; 4]) -> [u32; 4] {
    b.sort_unstable();
    b
}

fn sorted3(mut b: [u32; 3]) -> [u32; 3] {
    b.sort_unstable();
    b
}

fn degenerate(what: &str, balls: &[u32]) -> Error {
    Error::Degenerate { detail: format!("{what} is degenerate (balls {balls:?})") }
}

