//! Stage 1 of the check: every index in range, ball lists strictly ascending, one sphere
//! label per vertex, edge ends and the closed-edge list consistent, list ranges inside their
//! arrays, `hidden_by` naming another ball.
//!
//! It runs first and alone: past an index out of range nothing else can be looked at, so the
//! later stages may index freely.

use super::report::{fail, idx, Report};
use crate::diagram::{Diagram, NONE};
use crate::flat::Flat;

/// Stage 1 (see the module docs). Returns false when an index is out of range (or `ball_info`
/// has the wrong length): the check must stop there.
pub(super) fn check_indices(d: &Diagram, r: &mut Report) -> bool {
    let n = d.balls.len();
    let nv = d.vertices.len();
    let ne = d.edges.len();
    let nf = d.faces.len();

    let mut fatal = false;
    if d.ball_info.len() != n {
        fail!(
            r,
            "ball_info has {} entries for {} balls",
            d.ball_info.len(),
            n
        );
        return false;
    }
    for (k, v) in d.vertices.iter().enumerate() {
        if v.balls.iter().any(|&b| b as usize >= n) {
            fail!(
                r,
                "vertex {k}: ball index out of range in {:?} (n = {n})",
                v.balls
            );
            fatal = true;
        }
        if !(v.balls[0] < v.balls[1] && v.balls[1] < v.balls[2] && v.balls[2] < v.balls[3]) {
            fail!(r, "vertex {k}: balls {:?} not strictly ascending", v.balls);
        }
        match d.vertex_spheres.get(k) {
            Some(&s) if s > 1 => fail!(r, "vertex {k}: sphere index {s} is neither 0 nor 1"),
            None => {
                fail!(r, "vertex {k}: no sphere label ({} labels)", d.vertex_spheres.len());
                fatal = true;
            }
            _ => {}
        }
        if !(v.center.iter().all(|x| x.is_finite()) && v.radius.is_finite()) {
            fail!(
                r,
                "vertex {k}: centre {:?} or radius {} not finite",
                v.center,
                v.radius
            );
        }
    }
    for (k, e) in d.edges.iter().enumerate() {
        if e.gates.iter().any(|&b| b as usize >= n) {
            fail!(
                r,
                "edge {k}: gate index out of range in {:?} (n = {n})",
                e.gates
            );
            fatal = true;
        }
        if !(e.gates[0] < e.gates[1] && e.gates[1] < e.gates[2]) {
            fail!(r, "edge {k}: gates {:?} not strictly ascending", e.gates);
        }
        for (what, x) in [("start", e.start), ("end", e.end)] {
            if x != NONE && x as usize >= nv {
                fail!(
                    r,
                    "edge {k}: {what} vertex {x} out of range ({nv} vertices)"
                );
                fatal = true;
            }
        }
        // A ray starts at its vertex: an edge with an end but no start has no kind.
        if e.start == NONE && e.end != NONE {
            fail!(r, "edge {k}: end {} without a start", idx(e.end));
        }
    }
    if d.vertex_spheres.len() > nv {
        fail!(r, "{} sphere labels for {nv} vertices", d.vertex_spheres.len());
    }
    check_closed_edges(d, r);
    for (k, f) in d.faces.iter().enumerate() {
        if f.balls.iter().any(|&b| b as usize >= n) {
            fail!(
                r,
                "face {k}: ball index out of range in {:?} (n = {n})",
                f.balls
            );
            fatal = true;
        }
        if f.balls[0] >= f.balls[1] {
            fail!(r, "face {k}: balls {:?} not strictly ascending", f.balls);
        }
    }
    fatal |= !check_lists(&d.face_edges, "face", nf, "edge", ne, r);
    fatal |= !check_lists(&d.ball_faces, "ball", n, "face", nf, r);
    for (i, b) in d.ball_info.iter().enumerate() {
        if b.hidden() {
            if b.hidden_by as usize >= n || b.hidden_by as usize == i {
                fail!(
                    r,
                    "ball {i}: hidden but hidden_by = {} is not another ball",
                    idx(b.hidden_by)
                );
                fatal = true;
            }
        } else if b.hidden_by != NONE {
            fail!(r, "ball {i}: not hidden but hidden_by = {}", b.hidden_by);
        }
    }
    !fatal
}

/// The closed-edge list: strictly ascending, each an edge without vertices.
/// One list per owner (`owners` of them) in `lists`: its starts ascend from 0 to the items'
/// length, one more than there are owners, and every item is below `items`. False when an
/// owner's range or an item is out of bounds.
fn check_lists(lists: &Flat, owner: &str, owners: usize, item: &str, items: usize, r: &mut Report) -> bool {
    let start = &lists.start;
    if start.len() != owners + 1 {
        fail!(r, "{owner} lists: {} starts for {owners} {owner}s", start.len());
        return false;
    }
    if start[0] != 0 || start[owners] as usize != lists.items.len() {
        fail!(r, "{owner} lists: starts run from {} to {}, not 0 to {}", start[0], start[owners], lists.items.len());
        return false;
    }
    if let Some(k) = (0..owners).find(|&k| start[k] > start[k + 1]) {
        fail!(r, "{owner} {k}: its {item} list starts at {} after the next, at {}", start[k], start[k + 1]);
        return false;
    }
    let mut in_range = true;
    for k in 0..owners {
        for &x in lists.of(k).iter().filter(|&&x| x as usize >= items) {
            fail!(r, "{owner} {k}: {item} index {x} out of range ({items} {item}s)");
            in_range = false;
        }
    }
    in_range
}

fn check_closed_edges(d: &Diagram, r: &mut Report) {
    for (i, &e) in d.closed_edges.iter().enumerate() {
        if i > 0 && d.closed_edges[i - 1] >= e {
            fail!(r, "closed edges not strictly ascending at {e}");
        }
        match d.edges.get(e as usize) {
            None => fail!(r, "closed edge {e} out of range ({} edges)", d.edges.len()),
            Some(x) if x.start != NONE || x.end != NONE => {
                fail!(r, "closed edge {e} has a vertex (start {} end {})", idx(x.start), idx(x.end))
            }
            _ => {}
        }
    }
}
