//! Determinism: the same input gives byte-identical output; other grid cells give the same
//! topology; a permutation of the input gives the same diagram up to relabelling.
//!
//! Scenes: random molecular-like sets (common::molecular_balls) and data/1crn.xyzr.

mod common;

use common::*;
use evd::{Ball, Diagram, EdgeKind, Options};
use std::collections::{BTreeMap, BTreeSet};

const REPO_1CRN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/1crn.xyzr");

fn crambin() -> Vec<Ball> {
    let text = std::fs::read_to_string(REPO_1CRN).expect("data/1crn.xyzr");
    parse_xyzr(&text).expect("parsable 1crn")
}

/// The scenes: three random molecular sets and crambin.
fn scenes() -> Vec<(String, Vec<Ball>)> {
    let mut v: Vec<(String, Vec<Ball>)> = [(1u64, 60usize), (2, 150), (3, 300)]
        .iter()
        .map(|&(seed, n)| {
            let mut rng = Rng::new(seed);
            (format!("molecular n={n} seed={seed}"), molecular_balls(&mut rng, n))
        })
        .collect();
    v.push(("1crn".to_string(), crambin()));
    v
}

fn build(balls: &[Ball], grid_cell: f64) -> Diagram {
    let d = Diagram::build(balls, &Options { grid_cell, ..Options::default() })
        .unwrap_or_else(|e| panic!("build failed (grid_cell {grid_cell}): {e}"));
    if let Err(m) = evd::check::check(&d) {
        panic!("checker (grid_cell {grid_cell}): {}", m.join("\n  "));
    }
    d
}

/// Every field of the diagram, floats by their bits, in output order.
fn serialize(d: &Diagram) -> Vec<u8> {
    let mut out = Vec::new();
    let u32s = |out: &mut Vec<u8>, xs: &[u32]| {
        for x in xs {
            out.extend_from_slice(&x.to_le_bytes());
        }
    };
    let f64s = |out: &mut Vec<u8>, xs: &[f64]| {
        for x in xs {
            out.extend_from_slice(&x.to_bits().to_le_bytes());
        }
    };
    u32s(&mut out, &[d.balls().len() as u32, d.vertices().len() as u32, d.edges().len() as u32]);
    u32s(&mut out, &[d.faces().len() as u32, d.components()]);
    for b in d.balls() {
        f64s(&mut out, &b.center);
        f64s(&mut out, &[b.radius]);
    }
    for (k, v) in d.vertices().iter().enumerate() {
        u32s(&mut out, &v.balls);
        u32s(&mut out, &[d.vertex_sphere(k)]);
        f64s(&mut out, &v.center);
        f64s(&mut out, &[v.radius]);
    }
    for (k, e) in d.edges().iter().enumerate() {
        u32s(&mut out, &e.gates);
        u32s(&mut out, &[e.start, e.end]);
        out.push(d.edge_kind(k) as u8);
    }
    for f in d.faces() {
        u32s(&mut out, &f.balls);
    }
    u32s(&mut out, d.face_edge_offsets());
    u32s(&mut out, d.face_edge_list());
    for b in d.ball_info() {
        out.push(b.hidden() as u8);
        out.push(b.bounded() as u8);
        u32s(&mut out, &[b.hidden_by]);
    }
    u32s(&mut out, d.ball_face_offsets());
    u32s(&mut out, d.ball_face_list());
    out
}

#[test]
fn same_input_gives_byte_identical_output() {
    for (name, balls) in scenes() {
        let a = serialize(&build(&balls, 0.0));
        let b = serialize(&build(&balls, 0.0));
        assert!(a.len() > 1000, "{name}: suspiciously small output");
        assert!(a == b, "{name}: two builds of the same input differ");
        // Also with an explicit cell size, which must be just as repeatable.
        let a = serialize(&build(&balls, 3.0));
        let b = serialize(&build(&balls, 3.0));
        assert!(a == b, "{name}: two builds with grid_cell 3 differ");
    }
}

/// A diagram in terms of original ball indices, with vertex identities matched by geometry:
/// everything compared as sets.
#[derive(Debug, PartialEq)]
struct Relabelled {
    /// (sorted original quadruple, index of the vertex in the reference's list).
    vertices: BTreeSet<([u32; 4], usize)>,
    /// (sorted gates, kind, unordered pair of reference vertex ids or NONE).
    edges: BTreeSet<([u32; 3], u8, [usize; 2])>,
    /// (sorted pair, the sorted list of its edges as above).
    faces: BTreeSet<([u32; 2], Vec<([u32; 3], u8, [usize; 2])>)>,
    /// Per original ball: hidden, bounded, sorted face partners.
    balls: Vec<(bool, bool, Vec<u32>)>,
    components: u32,
}

const NO: usize = usize::MAX;

/// Relabels `d` (built from `perm`uted balls: its ball `i` is original ball `perm[i]`) against
/// `reference` (built from the original order): each vertex of `d` is matched to the vertex of
/// `reference` with the same original quadruple and a centre within `tol`.
fn relabel(d: &Diagram, perm: &[usize], reference: &Diagram, tol: f64) -> Result<Relabelled, String> {
    // Of identical balls the build keeps the one with the lowest index, which a permutation
    // changes: each ball stands for the first of its copies in the original order, and the
    // hidden copies take the group's other places.
    let copies = copy_groups(reference.balls());
    let orig = |i: u32| copies[perm[i as usize]][0] as u32;
    let mut by_quad: BTreeMap<[u32; 4], Vec<usize>> = BTreeMap::new();
    for (k, v) in reference.vertices().iter().enumerate() {
        by_quad.entry(v.balls).or_default().push(k);
    }
    let mut vid = vec![NO; d.vertices().len()];
    let mut used = vec![false; reference.vertices().len()];
    let mut vertices = BTreeSet::new();
    for (k, v) in d.vertices().iter().enumerate() {
        let mut q = v.balls.map(orig);
        q.sort_unstable();
        let cands = by_quad.get(&q).map(Vec::as_slice).unwrap_or(&[]);
        let m = cands
            .iter()
            .copied()
            .filter(|&c| !used[c])
            .find(|&c| dist(reference.vertices()[c].center, v.center) <= tol);
        match m {
            Some(c) => {
                used[c] = true;
                vid[k] = c;
                vertices.insert((q, c));
            }
            None => return Err(format!("vertex {k} {q:?} at {:?} has no counterpart", v.center)),
        }
    }
    let edge_key = |(k, e): (usize, &evd::Edge)| {
        let mut g = e.gates.map(orig);
        g.sort_unstable();
        let end = |x: u32| if x == evd::NONE { NO } else { vid[x as usize] };
        let mut ends = [end(e.start), end(e.end)];
        ends.sort_unstable();
        (g, d.edge_kind(k) as u8, ends)
    };
    let edges: BTreeSet<_> = d.edges().iter().enumerate().map(edge_key).collect();
    let faces = (0..d.faces().len())
        .map(|f| {
            let mut p = d.faces()[f].balls.map(orig);
            p.sort_unstable();
            let mut es: Vec<_> = d.face_edges(f).iter().map(|&e| edge_key((e as usize, &d.edges()[e as usize]))).collect();
            es.sort_unstable();
            (p, es)
        })
        .collect();
    let mut balls = vec![(false, false, Vec::new()); d.balls().len()];
    let mut taken = vec![false; d.balls().len()];
    for (i, info) in d.ball_info().iter().enumerate() {
        let mut partners: Vec<u32> = d
            .ball_faces(i)
            .iter()
            .map(|&f| {
                let [a, b] = d.faces()[f as usize].balls;
                orig(if a as usize == i { b } else { a })
            })
            .collect();
        partners.sort_unstable();
        let group = &copies[perm[i]];
        let place = if group.len() == 1 || !info.hidden() {
            Some(group[0])
        } else {
            group[1..].iter().copied().find(|&k| !taken[k])
        };
        let place = place.filter(|&k| !taken[k]).ok_or_else(|| format!("ball {i}: more visible copies than one"))?;
        taken[place] = true;
        balls[place] = (info.hidden(), info.bounded(), partners);
    }
    Ok(Relabelled { vertices, edges, faces, balls, components: d.components() })
}

/// For each ball, the indices of the balls identical to it (itself included), ascending.
fn copy_groups(balls: &[Ball]) -> Vec<Vec<usize>> {
    let key = |b: &Ball| [b.center[0], b.center[1], b.center[2], b.radius].map(f64::to_bits);
    let mut by_key: BTreeMap<[u64; 4], Vec<usize>> = BTreeMap::new();
    for (i, b) in balls.iter().enumerate() {
        by_key.entry(key(b)).or_default().push(i);
    }
    balls.iter().map(|b| by_key[&key(b)].clone()).collect()
}

fn identity(n: usize) -> Vec<usize> {
    (0..n).collect()
}

fn assert_same(name: &str, what: &str, a: &Relabelled, b: &Relabelled) {
    assert_eq!(a.vertices.len(), b.vertices.len(), "{name}, {what}: vertex counts");
    assert!(a.vertices == b.vertices, "{name}, {what}: vertex sets differ");
    let only_a: Vec<_> = a.edges.difference(&b.edges).take(5).collect();
    let only_b: Vec<_> = b.edges.difference(&a.edges).take(5).collect();
    assert!(only_a.is_empty() && only_b.is_empty(), "{name}, {what}: edges differ: {only_a:?} vs {only_b:?}");
    assert!(a.faces == b.faces, "{name}, {what}: faces differ");
    for (i, (x, y)) in a.balls.iter().zip(&b.balls).enumerate() {
        assert_eq!(x, y, "{name}, {what}: ball {i} (hidden, bounded, face partners)");
    }
    assert_eq!(a.components, b.components, "{name}, {what}: components");
}

#[test]
fn grid_cell_does_not_change_the_topology() {
    for (name, balls) in scenes() {
        let reference = build(&balls, 0.0);
        let scale = scene_scale(&balls);
        let me = relabel(&reference, &identity(balls.len()), &reference, 0.0).unwrap();
        assert!(me.vertices.len() > 10, "{name}: {} vertices", me.vertices.len());
        for cell in [0.7, 2.0, 4.5, 11.0, scale] {
            let d = build(&balls, cell);
            // Same input order: the centres come from the same solver on the same quadruple.
            let r = relabel(&d, &identity(balls.len()), &reference, 1e-9 * scale)
                .unwrap_or_else(|e| panic!("{name}, grid_cell {cell}: {e}"));
            assert_same(&name, &format!("grid_cell {cell}"), &me, &r);
        }
    }
}

#[test]
fn permuted_input_gives_the_same_diagram_relabelled() {
    for (name, balls) in scenes() {
        let reference = build(&balls, 0.0);
        let me = relabel(&reference, &identity(balls.len()), &reference, 0.0).unwrap();
        let mut rng = Rng::new(0x5eed ^ balls.len() as u64);
        for round in 0..3 {
            // Fisher-Yates; round 0 reverses the order.
            let mut perm = identity(balls.len());
            if round == 0 {
                perm.reverse();
            } else {
                for i in (1..perm.len()).rev() {
                    let j = (rng.next_u64() % (i as u64 + 1)) as usize;
                    perm.swap(i, j);
                }
            }
            let permuted: Vec<Ball> = perm.iter().map(|&p| balls[p]).collect();
            let d = build(&permuted, 0.0);
            let r = relabel(&d, &perm, &reference, 1e-9)
                .unwrap_or_else(|e| panic!("{name}, permutation {round}: {e}"));
            assert_same(&name, &format!("permutation {round}"), &me, &r);
            // The vertex radii agree too (the centres matched within 1e-9 above).
            for v in d.vertices() {
                let mut q = v.balls.map(|i| perm[i as usize] as u32);
                q.sort_unstable();
                assert!(
                    reference
                        .vertices()
                        .iter()
                        .any(|w| w.balls == q && (w.radius - v.radius).abs() <= 1e-9 && dist(w.center, v.center) <= 1e-9),
                    "{name}, permutation {round}: vertex {q:?} radius {} has no counterpart",
                    v.radius
                );
            }
        }
    }
}

#[test]
fn relabel_detects_a_changed_diagram() {
    // The comparison itself must be able to fail: a diagram of a different set is not the same.
    let mut rng = Rng::new(11);
    let balls = molecular_balls(&mut rng, 60);
    let reference = build(&balls, 0.0);
    let mut moved = balls.clone();
    moved[7].center[0] += 0.5;
    let d = build(&moved, 0.0);
    let me = relabel(&reference, &identity(balls.len()), &reference, 0.0).unwrap();
    match relabel(&d, &identity(balls.len()), &reference, 1e-9) {
        Err(_) => {}
        Ok(r) => assert!(r != me, "moving a ball changed nothing"),
    }
    let kinds: BTreeSet<u8> = (0..reference.edges().len()).map(|e| reference.edge_kind(e) as u8).collect();
    assert!(kinds.contains(&(EdgeKind::Segment as u8)));
}

/// Exact lattices are all ties: eight balls on one sphere at every cube centre of a simple cubic
/// block, and four around every edge. The perturbation that breaks them orders balls by their
/// values, so a permutation of the input gives the same vertices, edges and faces, relabelled.
#[test]
fn permuted_lattices_give_the_same_diagram() {
    let mut rng = Rng::new(77);
    let cubic: Vec<Ball> = (0..64).map(|k| Ball::new([(k % 4) as f64, (k / 4 % 4) as f64, (k / 16) as f64], 0.3)).collect();
    let fcc: Vec<Ball> = (0..125)
        .filter(|k| (k % 5 + k / 5 % 5 + k / 25) % 2 == 0)
        .map(|k| Ball::new([(k % 5) as f64, (k / 5 % 5) as f64, (k / 25) as f64], 0.5))
        .collect();
    for (name, balls) in [("simple cubic 4x4x4", cubic), ("FCC", fcc)] {
        let reference = Diagram::build(&balls, &Options::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let me = relabel(&reference, &identity(balls.len()), &reference, 0.0).unwrap();
        for round in 0..3 {
            let mut perm = identity(balls.len());
            for i in (1..perm.len()).rev() {
                perm.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
            }
            let permuted: Vec<Ball> = perm.iter().map(|&p| balls[p]).collect();
            let d = Diagram::build(&permuted, &Options::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
            let again = relabel(&d, &perm, &reference, 1e-9).unwrap_or_else(|e| panic!("{name} {round}: {e}"));
            assert_same(&format!("{name}, permutation {round}"), "lattice", &me, &again);
        }
        assert!(reference.vertices().len() > 4 * reference.faces().len() / 10, "{name}: few vertices");
    }
}

/// Balls snapped to a coarse grid meet ties (five balls on one sphere, four around one edge),
/// which the perturbation of the radii breaks by the balls' values, and some builds fail as
/// degenerate. The tracer numbers balls by position, not input order, so a permutation changes
/// neither the outcome nor, when it builds, the diagram.
#[test]
fn permuted_input_gives_the_same_outcome_where_ties_are_broken() {
    let (mut built, mut failed) = (0, 0);
    for seed in 0..24u64 {
        let mut rng = Rng::new(1000 + seed);
        let snap = |x: f64| (x * 2.0).round() / 2.0;
        let balls: Vec<Ball> = molecular_balls(&mut rng, 40)
            .iter()
            .map(|b| Ball::new(b.center.map(snap), if b.radius < 1.55 { 1.25 } else { 1.75 }))
            .collect();
        let reference = Diagram::build(&balls, &Options::default());
        let me = reference.as_ref().map(|d| relabel(d, &identity(balls.len()), d, 0.0).unwrap());
        for round in 0..3 {
            let mut perm = identity(balls.len());
            for i in (1..perm.len()).rev() {
                perm.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
            }
            let permuted: Vec<Ball> = perm.iter().map(|&p| balls[p]).collect();
            let name = format!("seed {seed}, permutation {round}");
            match (&reference, Diagram::build(&permuted, &Options::default())) {
                (Ok(r), Ok(d)) => {
                    let again = relabel(&d, &perm, r, 1e-9).unwrap_or_else(|e| panic!("{name}: {e}"));
                    assert_same(&name, "snapped", me.as_ref().unwrap(), &again);
                }
                (Err(a), Err(b)) => assert_eq!(std::mem::discriminant(a), std::mem::discriminant(&b), "{name}"),
                (a, b) => panic!("{name}: the input order builds {}, the permuted one {}", a.is_ok(), b.is_ok()),
            }
        }
        if reference.is_ok() {
            built += 1;
        } else {
            failed += 1;
        }
    }
    eprintln!("snapped sets: {built} built, {failed} degenerate");
    assert!(built >= 6, "only {built} of 24 snapped sets built: the test would check little");
}
