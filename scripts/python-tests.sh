#!/usr/bin/env bash
# Tests of the Python bindings (python/): builds the shared library and the CLI, installs the
# package with the library bundled into a venv, and runs pytest on python/tests.
#
#   bash scripts/python-tests.sh [PYTEST ARGS...]
#
# Environment:
#   CARGO_TARGET_DIR  where cargo builds (default: target/); the library is taken from
#                     $CARGO_TARGET_DIR/release/libevd.so, the CLI from .../release/evd
#   PYTHON            the interpreter that makes the venv (default: python3 on PATH, >= 3.11)
#   EVD_PY_VENV       the venv (default: $CARGO_TARGET_DIR/python-venv; reused across runs)
#
# Pinned test dependencies: python/requirements-test.txt. Needs PyPI the first time.
set -Eeuo pipefail

cd "$(dirname "$0")/.."
ROOT=$PWD
export PATH="$HOME/.cargo/bin:$PATH"
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1

TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
case $TARGET in /*) ;; *) TARGET=$ROOT/$TARGET ;; esac
LIB=$TARGET/release/libevd.so
CLI=$TARGET/release/evd
VENV=${EVD_PY_VENV:-$TARGET/python-venv}
PYTHON=${PYTHON:-python3}

echo "--- cargo build (CLI, then library)"
# The CLI first: it builds evd with feature molecule, whose cdylib in deps/ would otherwise be
# the newer one. The library alone (-p evd) has no pdbtbx in it.
cargo build --release -p evd-cli --bin evd
cargo build --release --lib -p evd
test -f "$LIB" || { echo "python-tests.sh: $LIB was not built" >&2; exit 1; }

echo "--- venv at $VENV"
echo "interpreter: $(command -v "$PYTHON") ($("$PYTHON" --version 2>&1))"
"$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 11))' || {
    echo "python-tests.sh: $PYTHON is older than 3.11" >&2
    exit 1
}
# A venv from another interpreter (or a broken one) is made anew.
want=$("$PYTHON" -c 'import sys; print(sys.version)')
if [ -x "$VENV/bin/python" ] && [ "$("$VENV/bin/python" -c 'import sys; print(sys.version)' 2>/dev/null)" != "$want" ]; then
    rm -rf "$VENV"
fi
if [ ! -x "$VENV/bin/python" ]; then
    if ! "$PYTHON" -m venv "$VENV"; then
        # Debian's own python3 needs python3-venv for ensurepip.
        rm -rf "$VENV"
        echo "venv failed: installing python3-venv"
        if [ "$(id -u)" -eq 0 ]; then SUDO=; else SUDO="sudo -n"; fi
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get update </dev/null
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends python3-venv </dev/null
        "$PYTHON" -m venv "$VENV"
    fi
fi
PY=$VENV/bin/python

echo "--- pip install"
"$PY" -m pip install -q -r python/requirements-test.txt
# The package, with the library just built bundled into it (see python/setup.py).
EVD_LIBRARY=$LIB "$PY" -m pip install -q --no-build-isolation --no-deps --force-reinstall ./python
"$PY" -c 'import evd, numpy, pytest; print("evd", evd.__version__, "from", evd.__file__); print("library", evd.library_path()); print("numpy", numpy.__version__, "pytest", pytest.__version__)'

echo "--- pytest"
# Without EVD_LIBRARY: the tests use the bundled copy (and check that they do).
cd python
env -u EVD_LIBRARY EVD_EXPECT_BUNDLED=1 EVD_CLI="$CLI" "$VENV/bin/pytest" -q -p no:cacheprovider tests "$@"
