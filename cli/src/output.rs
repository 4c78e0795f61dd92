//! The `vertices` and `stats` outputs.

use std::cmp::Ordering;
use std::io::{self, Write};

use evd::molecule::Molecule;
use evd::{Diagram, EdgeKind, Vertex};

use crate::json;

/// Total order of printed vertices: ball indices, then which tangent sphere, then centre and
/// radius (so the output is deterministic even if the library's order is not).
fn vertex_order((a, sa): (&Vertex, u8), (b, sb): (&Vertex, u8)) -> Ordering {
    a.balls
        .cmp(&b.balls)
        .then(sa.cmp(&sb))
        .then_with(|| {
            let ka = [a.center[0], a.center[1], a.center[2], a.radius];
            let kb = [b.center[0], b.center[1], b.center[2], b.radius];
            ka.iter()
                .zip(&kb)
                .map(|(x, y)| x.total_cmp(y))
                .find(|o| o.is_ne())
                .unwrap_or(Ordering::Equal)
        })
}

/// One line per vertex: `i j k l x y z r`, with 13 significant digits per number. With
/// `labels` (one per ball), the four balls are written as their labels instead of indices;
/// the order of the lines stays that of the indices.
pub fn write_vertices(
    d: &Diagram,
    labels: Option<&[String]>,
    out: &mut dyn Write,
) -> io::Result<()> {
    let mut vertices: Vec<(&Vertex, u8)> = d.vertices().iter().zip(d.vertex_spheres().iter().copied()).collect();
    vertices.sort_by(|&a, &b| vertex_order(a, b));
    for (v, _) in vertices {
        match labels {
            Some(names) => {
                let [i, j, k, l] = v.balls.map(|b| names[b as usize].as_str());
                write!(out, "{i} {j} {k} {l}")?;
            }
            None => {
                let [i, j, k, l] = v.balls;
                write!(out, "{i} {j} {k} {l}")?;
            }
        }
        let [x, y, z] = v.center;
        writeln!(out, " {x:.12e} {y:.12e} {z:.12e} {:.12e}", v.radius)?;
    }
    Ok(())
}

/// The `stats` object, not yet finished (`stats --measure` adds keys). `seconds` is the time
/// of `Diagram::build` alone. For a structure, `model`, `atoms_in_model`, `fallback_radii`
/// (atoms that got the fallback radius) and `radii` (the sources) follow.
pub fn stats_object(d: &Diagram, seconds: f64, molecule: Option<&Molecule>) -> json::Object {
    let mut by_kind = [0u64; 4];
    for e in 0..d.edges().len() {
        let k = match d.edge_kind(e) {
            EdgeKind::Segment => 0,
            EdgeKind::Ray => 1,
            EdgeKind::Line => 2,
            EdgeKind::Closed => 3,
        };
        by_kind[k] += 1;
    }
    let bounded = d
        .ball_info()
        .iter()
        .filter(|b| b.bounded() && !b.hidden())
        .count();
    let object = json::Object::new()
        .int("balls", d.balls().len() as u64)
        .int("hidden", d.hidden_count() as u64)
        .int("merged", d.ball_info().iter().filter(|b| b.merged()).count() as u64)
        .int("vertices", d.vertices().len() as u64)
        .int("edges", d.edges().len() as u64)
        .int("edges_segment", by_kind[0])
        .int("edges_ray", by_kind[1])
        .int("edges_line", by_kind[2])
        .int("edges_closed", by_kind[3])
        .int("faces", d.faces().len() as u64)
        .int("bounded_regions", bounded as u64)
        .int("components", u64::from(d.components()))
        .int("unproven_vertices", d.unproven_vertices().len() as u64)
        .float("seconds", seconds);
    match molecule {
        None => object,
        Some(m) => object
            .int("model", m.model as u64)
            .int("atoms_in_model", m.report.atoms_in_model as u64)
            .int("fallback_radii", m.report.fallbacks.total() as u64)
            .string("radii", &m.report.radii),
    }
}
