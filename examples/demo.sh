#!/bin/sh
# demo.sh BUILD: the main job on a shipped example, ending with the fabrication package.
# Writes into out/demo/ and says where.
set -eu
B=${1:-build}
TG="$B/tensegrity"
OUT=out/demo
mkdir -p "$OUT"
echo "== a classic: the 6-strut icosahedron tensegrity, 1.5 m struts"
"$TG" gen icosahedron --strut-length 1.5 -o "$OUT/icosahedron.json"
"$TG" check "$OUT/icosahedron.json" -q
echo
echo "== its fabrication package (60 mm steel tubes, 4 mm steel cable)"
rc=0
"$TG" fab "$OUT/icosahedron.json" -o "$OUT/icosahedron-fab" -q || rc=$?
[ $rc -le 1 ] || exit $rc
echo
echo "demo outputs are in $OUT/ (fabrication package: $OUT/icosahedron-fab/, read report.txt first)"
