#!/usr/bin/env bash
# What certification costs: `evd bench` of the default build against one built with the
# `no-exact` feature, where every exact fallback answers "undecided" and each predicate keeps
# its floating-point answer. Two rounds each, alternating, so that a busy spell of the machine
# shows as a disagreement between rounds. Arguments go to `evd bench` (default: --max 1e5).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p evd-cli --target-dir target/bench-certified
cargo build --release -q -p evd-cli --target-dir target/bench-no-exact --features evd/no-exact
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(--max 1e5)
for round in 1 2; do
    echo "== certified, round $round"
    target/bench-certified/release/evd bench "${args[@]}"
    echo "== no-exact, round $round"
    target/bench-no-exact/release/evd bench "${args[@]}"
done
