#!/bin/sh
# bench.sh BUILD: speed figures (not tests). Prints medians; each stage's own bench script
# (tests/bench_*.sh) runs after this one.
B=${1:-build}
TG="$B/tensegrity"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {if (NR==0) print "n/a"; else print a[int((NR+1)/2)]}'; }
field() { sed -n "s/.*\"$1\":[[:space:]]*\([-0-9.e]*\).*/\1/p" | head -1; }
echo "== check (first-order LP of Sec. 5.2; kNN k=12 cables, random strut matching)"
printf '%-8s %-8s %-9s %-12s %-12s %-12s\n' nodes members runs fo_median_s lp_total_s la_total_s
for n in 30 240 1000; do
    "$TG" gen random --nodes $n --knn 12 --seed 1 -o "$W/r$n.json"
    m=$(sed -n 's/.*"n_cables":[[:space:]]*\([0-9]*\).*/\1/p' "$W/r$n.json" | head -1)
    runs=5; [ $n -ge 1000 ] && runs=1
    : > "$W/fo"
    i=0
    while [ $i -lt $runs ]; do
        "$TG" check "$W/r$n.json" --first-order-only --criterion rigid --json -q --seed $((i + 1)) \
            | field first_order_seconds >> "$W/fo"
        i=$((i + 1))
    done
    fo=$(median < "$W/fo")
    if [ $n -le 240 ]; then
        "$TG" check "$W/r$n.json" --json -q > "$W/full.json"
        lp=$(field lp_seconds < "$W/full.json"); la=$(field la_seconds < "$W/full.json")
    else
        lp="(skipped)"; la="(skipped)"
    fi
    printf '%-8s %-8s %-9s %-12s %-12s %-12s\n' $n "$((n / 2)) + $(grep -o '\[[0-9]*, [0-9]*\]' "$W/r$n.json" | wc -l | awk -v s=$((n/2)) '{print $1 - s}')" $runs "$fo" "$lp" "$la"
done
for b in tests/bench_*.sh; do
    [ -f "$b" ] && sh "$b" "$B"
done
exit 0
