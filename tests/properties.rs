//! Property tests: random small ball sets build (or are rejected as degenerate), pass the
//! checker, match the brute force, and keep their topology under translation and scaling.

mod common;

use common::*;
use evd::{Ball, Diagram, Error, Options};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::collections::BTreeSet;
use std::sync::atomic::{AtomicUsize, Ordering};

static DEGENERATE: AtomicUsize = AtomicUsize::new(0);

fn balls_strategy() -> impl Strategy<Value = Vec<Ball>> {
    prop::collection::vec(
        (-5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64, 0.0..2.0f64),
        4..=14,
    )
    .prop_map(|v| {
        v.into_iter()
            .map(|(x, y, z, r)| Ball::new([x, y, z], r))
            .collect()
    })
}

/// 64 cases from a fixed seed, so CI is deterministic; `PROPTEST_CASES` and
/// `PROPTEST_RNG_SEED` override (e.g. `PROPTEST_CASES=1000 PROPTEST_RNG_SEED=7`).
fn config() -> Config {
    let base = Config::default();
    let cases = if std::env::var_os("PROPTEST_CASES").is_some() {
        base.cases
    } else {
        64
    };
    let rng_seed = if std::env::var_os("PROPTEST_RNG_SEED").is_some() {
        base.rng_seed
    } else {
        RngSeed::Fixed(20_260_512)
    };
    Config {
        cases,
        rng_seed,
        failure_persistence: None,
        ..base
    }
}

/// Builds; `Ok(None)` for `Error::Degenerate`, `Err` (a readable message) for anything else.
fn try_build(balls: &[Ball]) -> Result<Option<Diagram>, String> {
    match Diagram::build(balls, &Options::default()) {
        Ok(d) => Ok(Some(d)),
        Err(e @ Error::Degenerate { .. }) => {
            let n = DEGENERATE.fetch_add(1, Ordering::Relaxed) + 1;
            let bf = brute_force(balls);
            eprintln!(
                "note: Degenerate ({e}) #{n}; brute force sees {} tie quadruple(s), {} degenerate quadruple(s)\nballs: {}",
                bf.ties.len(),
                bf.degenerate_quads,
                format_balls(balls)
            );
            Ok(None)
        }
        Err(e) => Err(format!("build failed: {e}\nballs: {}", format_balls(balls))),
    }
}

/// Topology with gate/ball indices: vertex quadruples, edges (gates, kind), face pairs; all
/// sorted multisets, minus anything touching a quadruple in `ties`.
fn topology(
    d: &Diagram,
    ties: &BTreeSet<[u32; 4]>,
) -> (Vec<[u32; 4]>, Vec<([u32; 3], u8)>, Vec<[u32; 2]>) {
    let q: Vec<[u32; 4]> = vertex_quads(d)
        .into_iter()
        .filter(|q| !ties.contains(q))
        .collect();
    let mut e: Vec<([u32; 3], u8)> = d.edges().iter().enumerate().map(|(i, e)| (e.gates, d.edge_kind(i) as u8)).collect();
    e.sort_unstable();
    let mut f: Vec<[u32; 2]> = d.faces().iter().map(|f| f.balls).collect();
    f.sort_unstable();
    (q, e, f)
}

fn transformed(balls: &[Ball], shift: [f64; 3], s: f64) -> Vec<Ball> {
    balls
        .iter()
        .map(|b| {
            Ball::new(
                [
                    b.center[0] * s + shift[0],
                    b.center[1] * s + shift[1],
                    b.center[2] * s + shift[2],
                ],
                b.radius * s,
            )
        })
        .collect()
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn builds_valid_and_matches_brute_force(balls in balls_strategy()) {
        let built = try_build(&balls);
        prop_assert!(built.is_ok(), "{}", built.as_ref().err().unwrap());
        if let Some(d) = built.unwrap() {
            if let Err(m) = evd::check::check(&d) {
                prop_assert!(false, "checker: {}\nballs: {}", m.join("\n"), format_balls(&balls));
            }
            let bf = brute_force(&balls);
            if let Err(m) = compare_with_brute_force(&d, &balls, &bf) {
                prop_assert!(false, "{}", m);
            }
        }
    }

    #[test]
    fn translation_and_scaling_preserve_topology(
        balls in balls_strategy(),
        shift in (-100.0..100.0f64, -100.0..100.0f64, -100.0..100.0f64),
        s in 0.1..10.0f64,
    ) {
        let shift = [shift.0, shift.1, shift.2];
        let moved = transformed(&balls, shift, 1.0);
        let scaled = transformed(&balls, [0.0; 3], s);
        let both = transformed(&balls, shift, s);
        let base = try_build(&balls);
        prop_assert!(base.is_ok(), "{}", base.as_ref().err().unwrap());
        let Some(d0) = base.unwrap() else { return Ok(()) };
        let mut ties: BTreeSet<[u32; 4]> = brute_force(&balls).ties.into_iter().collect();
        let others = [("translated", moved), ("scaled", scaled), ("translated and scaled", both)];
        for (_, o) in &others {
            ties.extend(brute_force(o).ties);
        }
        let t0 = topology(&d0, &ties);
        for (what, o) in &others {
            let built = try_build(o);
            prop_assert!(built.is_ok(), "{what}: {}", built.as_ref().err().unwrap());
            let Some(d) = built.unwrap() else { continue };
            if let Err(m) = evd::check::check(&d) {
                prop_assert!(false, "{what}: checker: {}\nballs: {}", m.join("\n"), format_balls(o));
            }
            let t = topology(&d, &ties);
            prop_assert_eq!(&t0.0, &t.0, "{} changed the vertex quadruples; shift {:?} scale {}\nballs: {}", what, shift, s, format_balls(&balls));
            if ties.is_empty() {
                prop_assert_eq!(&t0.1, &t.1, "{} changed the edges; shift {:?} scale {}\nballs: {}", what, shift, s, format_balls(&balls));
                prop_assert_eq!(&t0.2, &t.2, "{} changed the faces; shift {:?} scale {}\nballs: {}", what, shift, s, format_balls(&balls));
            }
        }
    }
}
