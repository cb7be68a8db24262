#!/bin/sh
# bench_formfind.sh BUILD: form-finding and simplification speed (make bench).
# Generated over-braced structures (random points in a cube, kNN cables with k = 8, a
# random strut matching), form-found with the defaults (tolerance 0.2, step 0.002,
# 4 samples), then simplified. Prints, per size: iterations, LP solves, seconds, the time
# per iteration against the LP time of that iteration (target: <= LP + 10 %), the same
# with a fresh LP per iteration (--rebuild-lp, sizes <= 84) and the simplification counts.
# The LP time sums both lanes of formfind.h (the second on its own thread), so where they
# overlap it exceeds the wall-clock time and the overhead is negative: how much the second
# lane saved. --rebuild-lp and --keep-objectives run on one lane.
# BENCH_SIZES overrides the sizes (default "30 84 240"). Simplification runs on sizes <= 84
# only (240 nodes takes ~5 min with --no-batch, longer batched) unless BENCH_SIMPLIFY_ALL=1.
B=${1:-build}
TG="$B/tensegrity"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
sizes=${BENCH_SIZES:-"30 84 240"}
echo "formfind (random kNN k=8, seed 1; defaults)"
printf "%6s %6s %6s %8s %9s %9s %10s %10s %9s %12s %9s %10s\n" nodes cables stable iters lp_solves seconds "s/iter" "lp s/iter" overhead rebuild_s keep_s "pivots d/k"
for n in $sizes; do
    "$TG" gen random --nodes $n --knn 8 --seed 1 -o "$W/r$n.json"
    "$TG" formfind "$W/r$n.json" -o "$W/f$n.json" -q --json > "$W/j$n.json" 2>/dev/null
    # --keep-objectives: the LP objectives kept with their bases (formfind.h step 2)
    "$TG" formfind "$W/r$n.json" -o "$W/x.json" -q --json --keep-objectives > "$W/q$n.json" 2>/dev/null
    fr=$(jq '.seconds * 1000 | round / 1000' "$W/q$n.json")
    pv="$(jq .lp_iterations "$W/j$n.json")/$(jq .lp_iterations "$W/q$n.json")" # default / kept
    rb="-"
    if [ "$n" -le 84 ]; then
        "$TG" formfind "$W/r$n.json" -o "$W/x.json" -q --json --rebuild-lp > "$W/k$n.json" 2>/dev/null
        rb=$(jq '.seconds * 1000 | round / 1000' "$W/k$n.json")
    fi
    jq -r --arg n $n --arg c "$(jq '.cables | length' "$W/r$n.json")" --arg rb "$rb" --arg fr "$fr" --arg pv "$pv" '
        [$n, $c, .stable, .iterations, .lp_solves, (.seconds*1000|round/1000),
         (if .iterations > 0 then (.seconds/(.iterations+1)*1000|round/1000) else 0 end),
         (if .iterations > 0 then (.lp_seconds/(.iterations+1)*1000|round/1000) else 0 end),
         (if .lp_seconds > 0 then ((.seconds/.lp_seconds - 1)*1000|round/10|tostring + "%") else "-" end),
         $rb, $fr, $pv] | @tsv' "$W/j$n.json" |
        awk -F'\t' '{printf "%6s %6s %6s %8s %9s %9s %10s %10s %9s %12s %9s %10s\n",$1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11,$12}'
done
echo
echo "simplify --criterion rigid (the form-found structures above)"
printf "%6s %18s %8s %6s %6s %9s %9s %9s %6s %9s %6s\n" nodes variant before after tests lp_solves seconds "ms/LP" cold certified dual
for n in $sizes; do
    [ -s "$W/f$n.json" ] || continue
    [ "$n" -le 84 ] || [ "${BENCH_SIMPLIFY_ALL:-0}" = 1 ] || { echo "$n: skipped (BENCH_SIMPLIFY_ALL=1)"; continue; }
    for b in "" --no-batch --no-stress "--no-batch --no-stress" --no-dual "--no-batch --no-dual"; do
        "$TG" simplify "$W/f$n.json" -o "$W/s.json" -q --json $b > "$W/sj.json" 2>/dev/null || continue
        jq -r --arg n $n --arg b "${b:-adaptive}" '[$n, ($b|gsub("--";"")|gsub(" ";",")), .cables_before, .cables_after,
            .tests, .lp_solves, (.seconds*1000|round/1000), (.lp_seconds/.lp_solves*1e4|round/10),
            .cold_fallbacks, .stress_certified, .dual_redundant] | @tsv' "$W/sj.json" |
            awk -F'\t' '{printf "%6s %18s %8s %6s %6s %9s %9s %9s %6s %9s %6s\n",$1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11}'
    done
done
