#!/usr/bin/env bash
# Build-time and peak-memory benchmark: random balls at protein density (n = 1e3 .. 1e6) and,
# if present, ../shared/data/balls/1aon.xyzr. Arguments go to `evd bench` (--max N, --seed S).
set -euo pipefail
cd "$(dirname "$0")/.."
exec cargo run --release --bin evd -- bench "$@"
