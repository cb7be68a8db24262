#!/bin/sh
# bench.sh BUILD: run every tests/bench_*.sh against the build folder (make bench).
here=$(cd "$(dirname "$0")/.." && pwd)
for b in "$here"/tests/bench_*.sh; do
    [ -f "$b" ] || continue
    echo "== $(basename "$b")"
    (cd "$here" && sh "$b" "${1:-build}")
done
