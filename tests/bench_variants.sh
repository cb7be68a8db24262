#!/bin/sh
# bench_variants.sh BUILD: the truss variant (Sec. 6.2) on generated bridges, the
# geometric constraints (Sec. 5.4) on the hyper-cube design, balancing on the shipped
# examples' designs, support structures (Sec. 6.2) for the shipped planes; prints seconds
# and counts.
B=${1:-build}
TG="$B/tensegrity"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
j() { jq -r "$1" "$W/j" 2>/dev/null; }
echo "== truss (Sec. 6.2): gen bridge, default candidates (12 nearest), seed 1"
for p in 6 20 60; do
    "$TG" gen bridge --panels $p --span $p -o "$W/b$p.json"
    "$TG" truss "$W/b$p.json" -o "$W/t$p.json" -q --json > "$W/j"
    echo "bench truss bridge $p panels: exit $? nodes $((4 * p + 2)) struts $((10 * p - 1)) \
candidates $(j .truss.cables_tested) -> cables $(j .simplify.cables_after) \
seconds $(j .truss.seconds) (simplify $(j .simplify.seconds))"
done
echo "== constrain (Sec. 5.4): hyper-cube design before simplification, seed 1"
"$TG" design examples/hypercube.off -o "$W/h.json" --no-simplify --no-balance -q >/dev/null 2>&1
for d in 0.1 0.2 0.3; do
    t0=$(date +%s.%N)
    "$TG" constrain "$W/h.json" -o "$W/c.json" --min-strut-distance $d -q --json > "$W/j"
    rc=$?
    t1=$(date +%s.%N)
    echo "bench constrain hypercube --min-strut-distance $d: exit $rc rounds $(j .rounds) \
Delta $(j .Delta) wall $(awk "BEGIN{print $t1 - $t0}") s"
done
echo "== balance: the shipped examples' designs (design --no-balance), budget 0.02, seed 1"
for e in arch.obj hypercube.off torus.off sphere.off; do
    "$TG" design "examples/$e" -o "$W/d.json" -q --no-balance >/dev/null 2>&1
    "$TG" balance "$W/d.json" -o "$W/b.json" -q --json > "$W/j"
    echo "bench balance $e: exit $? tension ratio $(j .tension_ratio_before) -> \
$(j .tension_ratio_after) iterations $(j .iterations) Delta $(j .Delta) seconds $(j .seconds)"
done
echo "== support (Sec. 6.2): examples/planes.json (6 planes, 24 attachment points), defaults"
for seed in 1 2 3; do
    "$TG" support examples/planes.json -o "$W/s.json" -q --json --seed $seed > "$W/j"
    echo "bench support planes seed $seed: exit $? struts $(j .support.struts) \
candidates $(j .support.cables_tested) -> cables $(j .support.real_cables) \
largest move $(j '[.support.objects[].moved] | max') seconds $(j .support.seconds) \
(simplify $(j .simplify.seconds))"
done
echo "== simulate (Sec. 6.1): the shipped examples' designs, balanced (design's default) and"
echo "   not (--no-balance), defaults (load and drop), seed 1"
for e in arch.obj hypercube.off torus.off sphere.off; do
    for how in balanced --no-balance; do
        if [ $how = balanced ]; then "$TG" design "examples/$e" -o "$W/d.json" -q >/dev/null 2>&1
        else "$TG" design "examples/$e" -o "$W/d.json" -q --no-balance >/dev/null 2>&1; fi
        "$TG" simulate "$W/d.json" -q --json > "$W/j"
        echo "bench simulate $e ($how): exit $? load $(j .load.verdict) $(j .load.peak_deformation) \
drop $(j .drop.verdict) $(j .drop.peak_deformation) seconds $(j .seconds)"
    done
done
exit 0
