#!/bin/sh
# demo.sh BUILD: the main job on shipped examples. Writes into out/demo/ and says where.
set -eu
B=${1:-build}
TG="$B/tensegrity"
OUT=out/demo
mkdir -p "$OUT"
echo "== a classic: the 3-strut twisted prism at its stable twist"
"$TG" gen prism --struts 3 --height 1.2 --radius 0.8 -o "$OUT/prism3.json"
"$TG" check "$OUT/prism3.json" -q || true
echo
echo "== an over-braced random structure (60 nodes): first-order flexible, no certificate"
"$TG" gen random --nodes 60 --knn 10 --seed 7 -o "$OUT/random60.json"
"$TG" check "$OUT/random60.json" -q || true
echo
echo "demo outputs are in $OUT/"
