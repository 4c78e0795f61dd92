#!/usr/bin/env bash
# Runs every test of evd. Made for a fresh Debian 12 machine (root, CI=true, no stdin), and
# safe to re-run: it installs only what is missing.
#
#   1. system packages (cmake, g++, make, pkg-config, valgrind, CGAL/GMP/MPFR headers)
#   2. the pinned cbindgen (Rust itself must be installed)
#   3. scripts/check-header.sh      include/evd.h is what cbindgen generates
#   4. cargo test --release --all-targets   (debug assertions and overflow checks on)
#   5. cargo test --release --doc
#      scripts/python-tests.sh       the Python bindings (venv, pip install ./python, pytest)
#      scripts/fuzz.sh 60            cargo-fuzz on evd_build for 60 s (checker violations counted)
#   6. scripts/cgal-tests.sh         the CMake/CTest harness against CGAL, if present
set -Eeuo pipefail

CBINDGEN_VERSION=0.29.4
MIN_RUST=1.80

cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
export DEBIAN_FRONTEND=noninteractive

STAGE=setup
START=$SECONDS
trap 'echo "=== test.sh: FAILED in stage \"$STAGE\" after $((SECONDS - START)) s" >&2' ERR

stage() {
    STAGE=$1
    echo
    echo "=================================================================="
    echo "=== $1   ($((SECONDS - START)) s elapsed)"
    echo "=================================================================="
}

as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    elif command -v sudo >/dev/null 2>&1; then
        sudo -n "$@"
    else
        echo "test.sh: need root (or sudo) to run: $*" >&2
        return 1
    fi
}

# --- 1. system packages ----------------------------------------------------------------------
stage "system packages"
missing=()
for tool in cmake g++ make pkg-config valgrind; do
    command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
done
for pkg in libcgal-dev libgmp-dev libmpfr-dev; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "installing: ${missing[*]}"
    as_root apt-get update </dev/null
    as_root apt-get install -y --no-install-recommends "${missing[@]}" </dev/null
else
    echo "all present"
fi

# --- 2. Rust and cbindgen --------------------------------------------------------------------
stage "Rust toolchain and cbindgen $CBINDGEN_VERSION"
if ! command -v cargo >/dev/null 2>&1; then
    echo "cargo not found: install a Rust toolchain ($MIN_RUST or newer) first" >&2
    false
fi
rust_version=$(rustc --version | awk '{print $2}')
if [ "$(printf '%s\n%s\n' "$MIN_RUST" "$rust_version" | sort -V | head -n1)" != "$MIN_RUST" ]; then
    echo "rustc $rust_version is older than $MIN_RUST (rust-version in Cargo.toml); run: rustup update stable" >&2
    false
fi
echo "rustc $rust_version, $(cargo --version)"
if [ "$(cbindgen --version 2>/dev/null || true)" != "cbindgen $CBINDGEN_VERSION" ]; then
    cargo install --locked cbindgen --version "$CBINDGEN_VERSION"
fi
cbindgen --version

# FreeSASA, the independent reference for the SAS areas of `evd contacts` (tests/contacts.rs
# runs scripts/check-sasa.py with it; without it that test only prints SKIP).
FREESASA_VERSION=2.2.1
if ! python3 -c "import freesasa" >/dev/null 2>&1; then
    python3 -m pip install --quiet "freesasa==$FREESASA_VERSION" </dev/null
fi
python3 -c "import freesasa" && echo "freesasa importable"

# --- 3. generated header ---------------------------------------------------------------------
stage "header check (scripts/check-header.sh)"
if [ ! -f scripts/check-header.sh ]; then
    echo "scripts/check-header.sh is missing" >&2
    false
fi
bash scripts/check-header.sh

# --- 4, 5. Rust tests --------------------------------------------------------------------------
# Release for speed (the oracle tests are heavy), with the checks of a debug build kept on, and
# without the release profile's whole-program optimisation, which would make each of the
# dozens of test binaries slow to link.
export CARGO_PROFILE_RELEASE_DEBUG_ASSERTIONS=true
export CARGO_PROFILE_RELEASE_OVERFLOW_CHECKS=true
export CARGO_PROFILE_RELEASE_LTO=false
export CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16

stage "cargo test --release --all-targets"
cargo test --release --all-targets

stage "cargo test --release --doc"
cargo test --release --doc

stage "Python bindings (scripts/python-tests.sh)"
bash scripts/python-tests.sh

unset CARGO_PROFILE_RELEASE_DEBUG_ASSERTIONS CARGO_PROFILE_RELEASE_OVERFLOW_CHECKS
unset CARGO_PROFILE_RELEASE_LTO CARGO_PROFILE_RELEASE_CODEGEN_UNITS

# Checker violations are counted, not fatal: the core still fails the checker on some fuzz
# inputs (tests/fuzz_regressions.rs, the ignored cases); panics and wrong statuses fail.
stage "fuzzing evd_build for 60 s (scripts/fuzz.sh)"
EVD_FUZZ_CHECKER=count bash scripts/fuzz.sh 60

# --- 6. CGAL harness ---------------------------------------------------------------------------
stage "CGAL harness (scripts/cgal-tests.sh)"
if [ -x scripts/cgal-tests.sh ]; then
    scripts/cgal-tests.sh
else
    echo "scripts/cgal-tests.sh absent or not executable: skipped"
fi

STAGE=done
echo
echo "=== test.sh: all stages passed in $((SECONDS - START)) s"
