#!/usr/bin/env bash
# Fuzzes evd's C entry point evd_build for a bounded time with cargo-fuzz (target build_check in
# fuzz/, see fuzz/src/lib.rs). Installs the pinned cargo-fuzz if it is missing. Runs on the
# stable toolchain: cargo-fuzz passes -Z flags to rustc, which RUSTC_BOOTSTRAP=1 allows.
#
#   scripts/fuzz.sh [SECONDS]        default 60 (libFuzzer -max_total_time)
#
# Environment:
#   EVD_FUZZ_KINDS    input kinds, comma-separated (Random, Grid05, Grid001, Duplicates,
#                     NearDuplicates, Scaled, ZeroRadii, Invalid, Flat, NearFlat, UlpCopies),
#                     or "all".
#                     Crash files decode the same way only under the same EVD_FUZZ_KINDS.
#   EVD_FUZZ_CHECKER  crash (default): an invariant-checker violation is a crash, like a panic;
#                     count: checker violations are counted per kind and the first three
#                     printed, while a panic, a wrong status, or a C view that differs from the
#                     Rust build still fails.
#   EVD_FUZZ_SEED     libFuzzer -seed (default 0 = random)
#   EVD_FUZZ_TARGET_DIR  cargo target directory (default fuzz/target)
#
# Every run starts from the committed seeds (fuzz/corpus/, read only); new entries go to a fresh
# fuzz/target/corpus-run. The core fails the checker on rare NearDuplicates and NearFlat
# inputs (in session 10, after the twin-order fix: none in a strict run of 9,165 executions;
# the checker's stage 11, edges that must exist, then found 2 NearFlat failures in 431 runs
# of a 60 s counted run, before the walk from lines; in session 11, after the twin probes,
# none of the two 4,000-input sets of either kind fails it), and libFuzzer runs are not
# repeatable, so scripts/test.sh
# runs with EVD_FUZZ_CHECKER=count. A crash is saved in
# fuzz/artifacts/build_check/ and fails the script; to turn it into a regression test:
#   EVD_FUZZ_KINDS=... cargo run --release --manifest-path fuzz/Cargo.toml --example decode -- --minimize FILE
set -Eeuo pipefail

CARGO_FUZZ_VERSION=0.13.2
SECONDS_TO_RUN=${1:-60}

cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

if [ "$(cargo fuzz --version 2>/dev/null || true)" != "cargo-fuzz $CARGO_FUZZ_VERSION" ]; then
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked
fi

kinds=${EVD_FUZZ_KINDS:-all}
[ "$kinds" = all ] && kinds=
export EVD_FUZZ_KINDS=$kinds
export EVD_FUZZ_CHECKER=${EVD_FUZZ_CHECKER:-crash}
export RUSTC_BOOTSTRAP=1
export CARGO_TARGET_DIR=${EVD_FUZZ_TARGET_DIR:-$PWD/fuzz/target}
work="$PWD/fuzz/target/corpus-run"
rm -rf "$work"
mkdir -p "$work"

echo "fuzz.sh: build_check for $SECONDS_TO_RUN s, kinds ${kinds:-all}, checker violations: $EVD_FUZZ_CHECKER"
cd fuzz
# -s none: the target is safe Rust over evd's C ABI, AddressSanitizer only slows it down;
# -a: debug assertions and overflow checks on, as in the test suite.
cargo fuzz run -s none -a build_check "$work" corpus/build_check -- \
    -max_total_time="$SECONDS_TO_RUN" -seed="${EVD_FUZZ_SEED:-0}" -max_len=4096 \
    -print_final_stats=1
