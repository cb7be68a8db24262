#!/bin/sh
# demo.sh BUILD: the main job on a shipped example - an arch mesh (like the paper's
# Fig. 1, 32 seeds) through the whole design pipeline, then its fabrication package.
# Writes into out/demo/ and says where.
set -eu
B=${1:-build}
TG="$B/tensegrity"
OUT=out/demo
mkdir -p "$OUT"
echo "== design: examples/arch.obj -> connect, form-find, simplify (paper Sec. 4), balance"
"$TG" design examples/arch.obj -o "$OUT/arch.json"
echo
echo "== check the result"
"$TG" check "$OUT/arch.json" -q
echo
echo "== physical simulation (paper Sec. 6.1): a random load and a drop"
"$TG" simulate "$OUT/arch.json" -q || true
echo "   ... and of the paper's pipeline alone, unbalanced (design --no-balance):"
"$TG" design examples/arch.obj -o "$OUT/arch-unbalanced.json" -q --no-balance > /dev/null
"$TG" simulate "$OUT/arch-unbalanced.json" -q || true
echo
echo "== fabrication package: 2.5 m tall, 60 mm steel tubes, 4 mm steel cable"
rc=0
"$TG" fab "$OUT/arch.json" -o "$OUT/arch-fab" --height 2.5m -q > "$OUT/fab.log" 2>&1 || rc=$?
if [ $rc -gt 1 ]; then cat "$OUT/fab.log"; exit $rc; fi
tail -2 "$OUT/fab.log"
grep '^fix' "$OUT/fab.log" || true # what clears the errors, each remedy checked by fab
[ $rc -eq 1 ] && echo "hazards were found ($(grep -c '^error\|^warning' "$OUT/fab.log") listed in $OUT/arch-fab/report.txt): read it before drilling"
echo
echo "demo outputs are in $OUT/: the design $OUT/arch.json (unbalanced: $OUT/arch-unbalanced.json)"
echo "and the fabrication package of the design"
echo "$OUT/arch-fab/ (report.txt first, then cut-sheets.pdf, labels.pdf, preview.glb)"
