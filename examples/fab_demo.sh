#!/bin/sh
# fab_demo.sh BUILD [DESIGN.json]: write the full fabrication package of a design (default:
# the icosahedron tensegrity scaled to 1.5 m struts) and print the folder. Meant to end
# `make demo` (examples/demo.sh) once the design pipeline's demo writes its design.
B=${1:-build}
TG="$B/tensegrity"
out="$B/demo-fab"
design=${2:-}
if [ -z "$design" ]; then
    design="$B/demo-icosahedron.json"
    "$TG" gen icosahedron --strut-length 1.5 --gap 0.75 -o "$design" || exit 2
fi
"$TG" fab "$design" -o "$out" -q
rc=$?
[ $rc -le 1 ] || exit $rc
echo "fabrication package: $out"
ls "$out"
