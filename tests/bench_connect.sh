#!/bin/sh
# bench_connect.sh BUILD [QUICK]: `tensegrity connect` on 30-, 84- and 240-seed meshes (and a
# 1000-seed probe), every likelihood, both ILP back-ends, every constraint on. Prints one
# line per run: graph, pruning and ILP seconds, ILP status and gap, rounds and planes.
# QUICK=1 (second argument) runs min-length and max-length only and skips the probe.
# --seeds all: the seed counts as generated (without it the 1000-seed probe would be
# decimated to the automatic 30, prepare.h).
# Not a test: figures only (make bench).
b=${1:-build}
quick=${2:-0}
here=$(cd "$(dirname "$0")/.." && pwd)
TG="$here/$b/tensegrity"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
gen="python3 $here/tools/gen_examples.py"
cp "$here/examples/arch.obj" "$W/arch32.obj"
$gen torus 12 7 "$W/torus84.off"
$gen torus 24 10 "$W/torus240.off"
$gen sphere 6 "$W/sphere218.off"
$gen torus 50 20 "$W/torus1000.off"
likes="min-length max-length normal random"
[ "$quick" = 1 ] && likes="min-length max-length"
tl=${TL:-30}
field() { sed -n "s/^[[:space:]]*\"$1\":[[:space:]]*\([^,]*\),*$/\1/p" "$W/j" | tr -d '"' | head -1; }
printf '%-14s %-5s %-10s %6s %6s %6s %5s %-10s %9s %6s %6s %6s\n' mesh ilp likelihood seeds edges graph_s prune_s status gap ilp_s rounds planes
run() {
    m=$1; s=$2; l=$3
    t0=$(date +%s.%N)
    "$TG" connect "$W/$m" -o "$W/out.json" -q --json --seeds all --ilp-solver "$s" --likelihood "$l" \
        --ilp-time-limit "$tl" >"$W/j" 2>"$W/e"
    rc=$?
    t1=$(date +%s.%N)
    if [ $rc -ne 0 ]; then
        printf '%-14s %-5s %-10s exit %d: %s\n' "$m" "$s" "$l" $rc "$(tail -1 "$W/e" | cut -c1-90)"
        return
    fi
    printf '%-14s %-5s %-10s %6s %6s %6.2f %6.2f %-10s %9.2g %6.2f %6s %6s (wall %.1f s)\n' "$m" "$s" "$l" \
        "$(field seeds)" "$(field edges_after_pruning)" "$(field seconds_graph)" "$(field seconds_prune)" \
        "$(field ilp_status)" "$(field ilp_gap | sed 's/null/nan/')" "$(field seconds_ilp)" "$(field rounds)" \
        "$(field planes_used)" "$(echo "$t1 - $t0" | bc)"
}
for m in arch32.obj torus84.off torus240.off sphere218.off; do
    for l in $likes; do
        for s in cbc glpk; do run $m $s $l; done
    done
done
if [ "$quick" != 1 ]; then
    for s in cbc glpk; do run torus1000.off $s min-length; done
fi
