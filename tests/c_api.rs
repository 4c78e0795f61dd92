//! Compiles the C smoke test `tests/c/api_smoke.c` against `include/evd.h` and the crate's static
//! library, runs it, and compiles the header as C++17.
//!
//! `cargo test` builds `libevd.a` as part of the library target (crate-type includes
//! `staticlib`) into `target/<profile>/`, the parent of the `deps/` folder holding this test.

use std::path::PathBuf;
use std::process::Command;

const WARNINGS: &[&str] = &["-Wall", "-Wextra", "-Wpedantic", "-Werror"];
/// What the Rust standard library needs from the system when linked statically (Linux).
const SYSTEM_LIBS: &[&str] = &["-lpthread", "-ldl", "-lm"];

fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The `libevd.a` that cargo built for this test run: `target/<profile>/deps/libevd.a`, beside
/// this test executable. (`cargo test` does not copy it up to `target/<profile>/libevd.a`; a file
/// there comes from an earlier `cargo build` and may be stale, so it is only a fallback.)
fn static_lib() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("target/<profile>/deps/<test>");
    let candidates = [
        deps.join("libevd.a"),
        deps.parent()
            .map_or_else(PathBuf::new, |p| p.join("libevd.a")),
    ];
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .unwrap_or_else(|| {
            panic!("libevd.a not found in {candidates:?}: is `staticlib` still in crate-type?")
        })
}

/// A scratch folder for this test's outputs.
fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The C compiler the `cc` crate would use for this target (honours `CC` and `CFLAGS`).
fn c_compiler() -> cc::Tool {
    let target = current_target();
    cc::Build::new()
        .target(&target)
        .host(&target)
        .opt_level(0)
        .cargo_metadata(false)
        .cargo_warnings(false)
        .try_get_compiler()
        .expect("no C compiler")
}

/// The target triple this test was compiled for, in the form `cc` expects.
fn current_target() -> String {
    let arch = std::env::consts::ARCH;
    match std::env::consts::OS {
        "linux" => format!("{arch}-unknown-linux-gnu"),
        "macos" => format!("{arch}-apple-darwin"),
        other => panic!("tests/c_api.rs does not know how to link on {other}"),
    }
}

fn run(mut cmd: Command, what: &str) -> std::process::Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot run {cmd:?}: {e}"));
    let text = format!(
        "{what}: {cmd:?}\n--- status {}\n--- stdout\n{}\n--- stderr\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "{text}");
    println!("{text}");
    out
}

/// Compiles and links `tests/c/api_smoke.c` once per test process; returns the executable.
fn smoke_binary() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let root = manifest_dir();
            let exe = out_dir("c_api").join("api_smoke");
            let mut cmd = c_compiler().to_command();
            cmd.arg("-std=c11")
                .args(WARNINGS)
                .arg("-I")
                .arg(root.join("include"))
                .arg(root.join("tests/c/api_smoke.c"))
                .arg(static_lib())
                .args(SYSTEM_LIBS)
                .arg("-o")
                .arg(&exe);
            run(cmd, "compile and link tests/c/api_smoke.c");
            exe
        })
        .clone()
}

/// The checks that need no successful `evd_build`: statics, NULL pointers, bad input, bad options.
#[test]
fn c_smoke_error_paths() {
    let mut cmd = Command::new(smoke_binary());
    cmd.arg("--errors");
    let out = run(cmd, "api_smoke --errors");
    assert!(String::from_utf8_lossy(&out.stdout).contains("checks passed"));
}

/// Every check, including real diagrams (needs the tracer).
#[test]
fn c_smoke_full() {
    let out = run(Command::new(smoke_binary()), "api_smoke");
    assert!(String::from_utf8_lossy(&out.stdout).contains("checks passed"));
}

/// The header compiles as C++17 with strict warnings, and a C++ program links against it.
#[test]
fn header_is_valid_cpp17() {
    let gxx = std::env::var("CXX").unwrap_or_else(|_| "g++".into());
    if Command::new(&gxx).arg("--version").output().is_err() {
        eprintln!("skipping: {gxx} not found");
        return;
    }
    let dir = out_dir("c_api_cpp");
    let src = dir.join("header_check.cpp");
    std::fs::write(
        &src,
        r#"#include "evd.h"
#include <cstdio>
#include <cstring>
static_assert(sizeof(evd_ball) == 32, "evd_ball layout");
static_assert(sizeof(evd_vertex) == 48, "evd_vertex layout");
static_assert(sizeof(evd_edge) == 20, "evd_edge layout");
static_assert(sizeof(evd_counts) == 6 * sizeof(size_t), "evd_counts layout");
static_assert(EVD_NONE == 0xFFFFFFFFu, "EVD_NONE");
int main() {
  evd_diagram *d = reinterpret_cast<evd_diagram *>(1);
  evd_status s = evd_build(nullptr, 1, nullptr, &d);
  if (s != EVD_ERR_NULL_POINTER || d != nullptr) return 1;
  evd_options o;
  if (evd_options_default(&o) != EVD_OK || o.grid_cell != 0.0) return 2;
  std::printf("C++ sees evd %s; %s\n", evd_version(), evd_status_message(EVD_ERR_INTERNAL));
  return std::strlen(evd_last_error()) > 0 ? 0 : 3;
}
"#,
    )
    .unwrap();
    let exe = dir.join("header_check");
    let mut cmd = Command::new(&gxx);
    cmd.arg("-std=c++17")
        .args(WARNINGS)
        .arg("-I")
        .arg(manifest_dir().join("include"))
        .arg(&src)
        .arg(static_lib())
        .args(SYSTEM_LIBS)
        .arg("-o")
        .arg(&exe);
    run(cmd, "compile header_check.cpp as C++17");
    run(Command::new(&exe), "run header_check");
}
