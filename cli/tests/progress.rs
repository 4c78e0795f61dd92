//! End-to-end tests of `--progress` / `--no-progress`: the progress goes to stderr only, and
//! stdout is the same with it, without it, and by default.

use std::process::{Command, Output};

fn evd(args: &[&str]) -> Output {
    // stderr is a pipe here, so without --progress no progress is shown (not a terminal).
    let o = Command::new(env!("CARGO_BIN_EXE_evd")).args(args).output().expect("run evd");
    assert_eq!(o.status.code(), Some(0), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    o
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn progress_goes_to_stderr_and_leaves_stdout_unchanged() {
    let plain = evd(&["vertices"]);
    let off = evd(&["vertices", "--no-progress"]);
    let on = evd(&["vertices", "--progress"]);
    assert!(!plain.stdout.is_empty());
    assert_eq!(on.stdout, plain.stdout, "stdout differs with --progress");
    assert_eq!(off.stdout, plain.stdout, "stdout differs with --no-progress");
    assert_eq!((stderr(&plain), stderr(&off)), (String::new(), String::new()), "progress without --progress");
    let err = stderr(&on);
    let lines: Vec<&str> = err.lines().collect();
    assert!(lines.iter().all(|l| l.starts_with("evd: ")), "{lines:?}");
    assert!(lines.first().is_some_and(|l| l.contains("0% preparing")), "{lines:?}");
    // The last line has the sample's counts, the same as the vertex lines printed.
    let vertices = plain.stdout.iter().filter(|&&b| b == b'\n').count();
    let last = lines.last().unwrap();
    assert!(last.contains("100% done") && last.contains(&format!(" {vertices} vertices")), "{last}");
}

#[test]
fn the_last_flag_wins_and_stats_only_differ_in_time() {
    let on = evd(&["stats", "--no-progress", "--progress"]);
    let off = evd(&["stats", "--progress", "--no-progress"]);
    assert!(stderr(&on).contains("done"), "{}", stderr(&on));
    assert_eq!(stderr(&off), "");
    // The build time is the one key that differs between two runs.
    let without_time = |o: &Output| {
        let text = String::from_utf8(o.stdout.clone()).unwrap();
        let start = text.find("\"seconds\":").expect("a seconds key");
        let end = text[start..].find([',', '}']).unwrap() + start;
        format!("{}{}", &text[..start], &text[end..])
    };
    assert_eq!(without_time(&on), without_time(&off));
}
