#!/usr/bin/env bash
# Checks that include/evd.h is exactly what the pinned cbindgen generates from src/ffi/.
#
#   scripts/check-header.sh           regenerate into a temp file; exit 1 with a diff if the
#                                     committed include/evd.h differs
#   scripts/check-header.sh --write   regenerate include/evd.h in place
#
# Needs cbindgen 0.29.4 exactly (`cargo install --locked cbindgen --version 0.29.4`); refuses
# to run with any other version, since another version may format the header differently.
# CBINDGEN=/path/to/cbindgen overrides the binary (default: cbindgen on PATH, else
# ~/.cargo/bin/cbindgen).
set -euo pipefail

PINNED="0.29.4"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
header="$root/include/evd.h"

write=0
case "${1:-}" in
  "") ;;
  --write) write=1 ;;
  -h|--help) sed -n '2,11p' "${BASH_SOURCE[0]}"; exit 0 ;;
  *) echo "usage: $0 [--write]" >&2; exit 2 ;;
esac

cbindgen="${CBINDGEN:-}"
if [[ -z "$cbindgen" ]]; then
  if command -v cbindgen >/dev/null 2>&1; then
    cbindgen="$(command -v cbindgen)"
  elif [[ -x "$HOME/.cargo/bin/cbindgen" ]]; then
    cbindgen="$HOME/.cargo/bin/cbindgen"
  else
    echo "check-header: cbindgen not found; install it with" >&2
    echo "  cargo install --locked cbindgen --version $PINNED" >&2
    exit 2
  fi
fi

version="$("$cbindgen" --version 2>/dev/null | awk '{print $2}')"
if [[ "$version" != "$PINNED" ]]; then
  echo "check-header: $cbindgen is version '${version:-unknown}', but evd.h is pinned to cbindgen $PINNED" >&2
  echo "  cargo install --locked cbindgen --version $PINNED" >&2
  exit 2
fi

tmp="$(mktemp "${TMPDIR:-/tmp}/evd.h.XXXXXX")"
trap 'rm -f "$tmp"' EXIT

# Input is the FFI module alone, so the core's public items never reach the header.
(cd "$root" && "$cbindgen" --quiet --config cbindgen.toml --output "$tmp" src/ffi/mod.rs)

if [[ "$write" == 1 ]]; then
  cp "$tmp" "$header"
  echo "check-header: wrote include/evd.h"
  exit 0
fi

if [[ ! -f "$header" ]]; then
  echo "check-header: include/evd.h is missing; run $0 --write" >&2
  exit 1
fi
if ! diff -u --label "include/evd.h (committed)" --label "include/evd.h (generated)" "$header" "$tmp"; then
  echo "check-header: include/evd.h is out of date; run scripts/check-header.sh --write and commit it" >&2
  exit 1
fi
echo "check-header: include/evd.h is up to date (cbindgen $PINNED)"
