#!/usr/bin/env bash
# Fuzzes evd's C entry point evd_build for a bounded time with cargo-fuzz (target build_check in
# fuzz/, see fuzz/src/lib.rs). Installs the pinned cargo-fuzz if it is missing. Runs on the
# stable toolchain: cargo-fuzz passes -Z flags to rustc, which RUSTC_BOOTSTRAP=1 allows.
#
#   scripts/fuzz.sh [SECONDS]        default 60 (libFuzzer -max_total_time)
#
# Environment:
#   EVD_FUZZ_KINDS   input kinds, comma-separated (Random, Grid05, Grid001, Duplicates,
#                    NearDuplicates, Scaled, ZeroRadii, Invalid), or "all". The default is the
#                    kinds the core passes today; the others still find failures within minutes
#                    (see tests/fuzz_regressions.rs, the #[ignore]d cases). Crash files only
#                    decode the same way under the same EVD_FUZZ_KINDS.
#   EVD_FUZZ_SEED    libFuzzer -seed (default 1, so a run is repeatable; 0 = random)
#   EVD_FUZZ_TARGET_DIR   cargo target directory (default fuzz/target)
#
# New corpus entries go to fuzz/target/corpus (not committed); the seeds in fuzz/corpus/ are
# read only. A crash is saved in fuzz/artifacts/build_check/ and fails the script; turn it into
# a regression test with:
#   EVD_FUZZ_KINDS=... cargo run --release --manifest-path fuzz/Cargo.toml --example decode -- --minimize FILE
set -Eeuo pipefail

CARGO_FUZZ_VERSION=0.13.2
SECONDS_TO_RUN=${1:-60}
DEFAULT_KINDS=Random,Grid001,Duplicates,Invalid

cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

if [ "$(cargo fuzz --version 2>/dev/null || true)" != "cargo-fuzz $CARGO_FUZZ_VERSION" ]; then
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked
fi

kinds=${EVD_FUZZ_KINDS:-$DEFAULT_KINDS}
[ "$kinds" = all ] && kinds=
export EVD_FUZZ_KINDS=$kinds
export RUSTC_BOOTSTRAP=1
export CARGO_TARGET_DIR=${EVD_FUZZ_TARGET_DIR:-$PWD/fuzz/target}
work="$PWD/fuzz/target/corpus/build_check"
mkdir -p "$work"

echo "fuzz.sh: build_check for ${SECONDS_TO_RUN} s, kinds ${kinds:-all}, seed ${EVD_FUZZ_SEED:-1}"
cd fuzz
# -s none: the target is safe Rust over evd's C ABI, AddressSanitizer only slows it down;
# -a: debug assertions and overflow checks on, as in the test suite.
cargo fuzz run -s none -a build_check "$work" corpus/build_check -- \
    -max_total_time="$SECONDS_TO_RUN" -seed="${EVD_FUZZ_SEED:-1}" -max_len=4096 \
    -print_final_stats=1 -print_pcs=0
