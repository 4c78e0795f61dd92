//! Prints fuzz inputs as they decode: kind, options, the balls as Rust source, and what
//! `evd_build` and the checks make of them. For turning a crash artifact into a regression test:
//!
//!     cargo run --release --manifest-path fuzz/Cargo.toml --example decode -- fuzz/artifacts/build_check/crash-*
//!
//! With `--stats DIR...` it runs every file of the directories instead and prints the
//! per-kind counts only, naming on stderr each input with a finding or with vertices the build
//! did not prove. With `--minimize FILE...` it removes balls one at a time as long as the
//! input still gives a finding, and prints the smallest such set (any finding, not necessarily
//! the same message). With `--degenerate DIR...` it counts the inputs that the core build
//! refuses as degenerate, by the reason it gives (the balls left out): where robustness work
//! pays most. Set `EVD_FUZZ_KINDS` as for the run that made the files: it changes how the
//! bytes decode.
use evd_fuzz::{decode_among, kinds_from_env, run, rust_literal, Kind, Outcome, Stats};

fn main() {
    let kinds = kinds_from_env();
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--degenerate") {
        degenerate_reasons(&args[1..], &kinds);
        return;
    }
    if args.first().map(String::as_str) == Some("--stats") {
        let stats = Stats::new();
        let mut findings = 0;
        let mut by_kind = std::collections::BTreeMap::new();
        for dir in &args[1..] {
            for entry in std::fs::read_dir(dir).expect("readable directory") {
                let path = entry.expect("directory entry").path();
                let data = std::fs::read(&path).expect("readable file");
                let input = decode_among(&data, &kinds);
                match run(&input) {
                    Ok(o) => {
                        // Inputs with vertices the build did not prove are named, to look at.
                        if let Outcome::Ok { unproven, .. } = o {
                            if unproven > 0 {
                                eprintln!("{}: {:?}: {unproven} unproven vertices", path.display(), input.kind);
                            }
                        }
                        stats.record(input.kind, &o)
                    }
                    Err(e) => {
                        findings += 1;
                        *by_kind.entry(format!("{:?}", input.kind)).or_insert(0usize) += 1;
                        eprintln!(
                            "{}: {:?}: {}",
                            path.display(),
                            input.kind,
                            e.lines().nth(1).unwrap_or("")
                        );
                    }
                }
            }
        }
        print!("{}", stats.report());
        println!("findings: {findings} {by_kind:?}");
        return;
    }
    if args.first().map(String::as_str) == Some("--minimize") {
        for path in &args[1..] {
            let data = std::fs::read(path).expect("readable file");
            let mut input = decode_among(&data, &kinds);
            if run(&input).is_ok() {
                println!("// {path}: no finding");
                continue;
            }
            loop {
                let mut smaller = None;
                for i in 0..input.balls.len() {
                    let mut t = input.clone();
                    t.balls.remove(i);
                    if run(&t).is_err() {
                        smaller = Some(t);
                        break;
                    }
                }
                match smaller {
                    Some(t) => input = t,
                    None => break,
                }
            }
            println!(
                "// {path}: minimized to {} balls, grid_cell {:?}",
                input.balls.len(),
                input.options.grid_cell
            );
            println!("/* finding:\n{}\n*/", run(&input).unwrap_err());
        }
        return;
    }
    for path in &args {
        let data = std::fs::read(path).expect("readable file");
        let input = decode_among(&data, &kinds);
        println!(
            "// {path}: kind {:?}, grid_cell {:?}, {} balls",
            input.kind,
            input.options.grid_cell,
            input.balls.len()
        );
        println!("let balls = {};", rust_literal(&input.balls));
        match run(&input) {
            Ok(o) => println!("// outcome: {o:?}"),
            Err(e) => println!("/* finding:\n{e}\n*/"),
        }
    }
}

/// Counts the inputs of the directories `dirs` that `Diagram::build` refuses as degenerate, by
/// reason, most frequent first.
fn degenerate_reasons(dirs: &[String], kinds: &[Kind]) {
    let mut tally: std::collections::BTreeMap<String, usize> = std::collections::BTreeMap::new();
    let mut runs = 0;
    for dir in dirs {
        for entry in std::fs::read_dir(dir).expect("readable directory") {
            let data = std::fs::read(entry.expect("directory entry").path()).expect("readable file");
            let input = decode_among(&data, kinds);
            let balls: Vec<evd::Ball> = input.balls.iter().map(|b| evd::Ball::new([b.x, b.y, b.z], b.r)).collect();
            runs += 1;
            let options = evd::Options { grid_cell: input.options.grid_cell, merge_within: input.options.merge_within, ..Default::default() };
            if let Err(evd::Error::Degenerate { detail, .. }) = evd::Diagram::build(&balls, &options) {
                if let Ok(out) = std::env::var("EVD_DUMP_DIR") {
                    let text: String = balls.iter().map(|b| format!("{:e} {:e} {:e} {:e}\n", b.center[0], b.center[1], b.center[2], b.radius)).collect();
                    std::fs::write(format!("{out}/{runs}.xyzr"), text).expect("writable dump");
                }
                // The reason without the balls and the merge hint, which name balls.
                let reason = detail.split(" (balls").next().unwrap_or(&detail);
                let reason = reason.split("; balls").next().unwrap_or(reason).to_string();
                *tally.entry(reason).or_default() += 1;
            }
        }
    }
    let mut rows: Vec<(String, usize)> = tally.into_iter().collect();
    rows.sort_by(|p, q| q.1.cmp(&p.1).then_with(|| p.0.cmp(&q.0)));
    println!("{runs} inputs, {} degenerate", rows.iter().map(|r| r.1).sum::<usize>());
    for (reason, count) in rows {
        println!("{count:8}  {reason}");
    }
}
