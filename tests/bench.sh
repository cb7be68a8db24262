#!/bin/sh
# bench.sh BUILD: run every tests/bench_*.sh against the build folder (make bench).
here=$(cd "$(dirname "$0")" && pwd)
for b in "$here"/bench_*.sh; do
    [ -f "$b" ] && sh "$b" "${1:-build}"
done
