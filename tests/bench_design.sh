#!/bin/sh
# bench_design.sh BUILD: the paper's whole pipeline (`tensegrity design --json -q
# --no-balance`, otherwise defaults, seed 1: balancing is not the paper's and Table 1 has no
# time for it) on procedural meshes sized like the paper's Table 1 rows (tools/gen_examples.py bench),
# one row per model: seeds, struts, cables after connect -> after simplification, delta /
# Delta, revisions, seconds per stage and in total, the paper's time for the comparable row
# and the speed-up (paper / ours). Not a test: figures only (make bench).
# The paper's times (Table 1, 2.3 GHz i7, SCIP): hyper-cube 24 nodes 30 s (the fastest of
# its three rows), arc A 30 nodes 30 s, torus 32 nodes 10 s, arc C 56 nodes 58 s (arc E:
# 68 s), arc D 84 nodes 57 s (arc B: 124 s), twirl 124 nodes 12 min, knot 240 nodes 82 min.
# Where Table 1 has several rows of one size, the fastest is used (the smaller speed-up).
# Environment:
#   BENCH_DESIGN_ALL=1      also run twirl124 and knot240 (each takes more than 15 minutes
#                           here, see README "Benchmarks")
#   BENCH_DESIGN_MODELS     the models to run (default: all but twirl124 and knot240)
#   BENCH_DESIGN_TIMEOUT    seconds allowed per model (default 900); a model that runs out
#                           is reported as such
#   BENCH_DESIGN_STRESS_MODELS  the models of the second table, --simplify-criterion stress
#                           (default "arch56 arch84"; twirl124 and knot240 may be named)
#   BENCH_DESIGN_DEFAULT_MODELS the models of the third table, design's own defaults (the
#                           pipeline, then balancing and its fallback; ratio is the smallest
#                           cable tension over the largest; default "hypercube24 arch30
#                           torus32 arch56")
B=${1:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
case $B in /*) TG="$B/tensegrity" ;; *) TG="$here/$B/tensegrity" ;; esac
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
models=${BENCH_DESIGN_MODELS:-"hypercube24 arch30 torus32 arch56 arch84"}
[ "${BENCH_DESIGN_ALL:-0}" = 1 ] && [ -z "${BENCH_DESIGN_MODELS:-}" ] && models="$models twirl124 knot240"
tmo=${BENCH_DESIGN_TIMEOUT:-900}
python3 "$here/tools/gen_examples.py" bench "$W" $models || exit 1
paper() {
    case $1 in
    hypercube24) echo "30 hyper-cube" ;; arch30) echo "30 arc_A" ;; torus32) echo "10 torus" ;;
    arch56) echo "58 arc_C" ;; arch84) echo "57 arc_D" ;; twirl124) echo "720 twirl" ;;
    knot240) echo "4920 knot" ;; *) echo "- -" ;;
    esac
}
fmt='%-12s %5s %6s %12s %15s %4s %8s %8s %8s %8s %8s %8s %8s %8s %9s | %-11s %7s %8s\n'
# run_model MODEL [extra design options]: one row
run_model() {
    m=$1; shift
    extra="$*"
    pp=$(paper $m); ps=${pp%% *}; pr=${pp#* }
    timeout "$tmo" "$TG" design "$W/$m.off" -o "$W/$m.json" --json -q $extra > "$W/j" 2> "$W/e"
    rc=$?
    if [ $rc -eq 124 ]; then
        printf '%-12s TIMED OUT after %s s (BENCH_DESIGN_TIMEOUT) | %-11s %7s\n' "$m" "$tmo" "$pr" "$ps"
        return
    fi
    row=$(jq -r --arg m "$m" --arg ps "$ps" --arg pr "$pr" '
        def r(x): if x == null then "-" else x * 100 | round / 100 end;
        def d(x): if x == null then "-" else x * 1000 | round / 1000 end;
        [$m, .seeds, .struts, "\(.cables_connect)->\(.cables_final)",
         "\(d(.delta))/\(d(.Delta))", .revisions,
         r(.seconds.connect), r(.seconds.formfind), r(.seconds.revise), r(.seconds.balance),
         r(.seconds.simplify), r(.seconds.check), r(.seconds.set_aside), r(.seconds.total),
         (if .tension_ratio == null then "-" else .tension_ratio * 1e5 | round / 1e5 end), $pr, $ps,
         (if .stable then "\(($ps|tonumber) / .seconds.total * 10 | round / 10)x"
          else "FAILED" end)] | @tsv' "$W/j" 2>/dev/null)
    if [ -n "$row" ]; then
        printf '%s\n' "$row" | awk -F'\t' -v f="$fmt" \
            '{printf f,$1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11,$12,$13,$14,$15,$16,$17,$18}'
    fi
    if [ $rc -ne 0 ] || [ -z "$row" ]; then
        echo "  $m: no stable design (exit $rc): $(grep -v '^\[' "$W/e" | tail -1 | cut -c1-160)"
    fi
}
header() {
    printf "$fmt" model seeds struts "cables c->s" "delta/Delta" rev connect formfind revise balance simplify check aside total ratio "paper row" paper_s speedup
}
echo "design (tensegrity design --json -q --no-balance, the paper's pipeline, seed 1; seconds per stage)"
header
for m in $models; do run_model $m --no-balance; done
# The simplification criterion that keeps a certified stress (simplify.h, criterion
# stress; design balances a shape without one first): the larger rows, where the rigid
# criterion's simplification dominates.
smodels=${BENCH_DESIGN_STRESS_MODELS:-"arch56 arch84"}
echo
echo "design --simplify-criterion stress --no-balance (seed 1)"
python3 "$here/tools/gen_examples.py" bench "$W" $smodels || exit 1
header
for m in $smodels; do run_model $m --simplify-criterion stress --no-balance; done
# design's defaults: the pipeline above, then balancing (and, short of its 5 % target, the
# balance fallback): what a user running `tensegrity design` waits for
dmodels=${BENCH_DESIGN_DEFAULT_MODELS:-"hypercube24 arch30 torus32 arch56"}
echo
echo "design, its defaults (balanced; seed 1)"
python3 "$here/tools/gen_examples.py" bench "$W" $dmodels || exit 1
header
for m in $dmodels; do run_model $m; done
for big in "twirl124 124 seeds, the paper's 12 min twirl" "knot240 240 seeds, the paper's 82 min knot"; do
    case " $models " in
    *" ${big%% *} "*) ;;
    *) echo "${big%% *} (${big#* }): skipped, over 15 min here; BENCH_DESIGN_ALL=1 runs it" ;;
    esac
done
exit 0
