#!/bin/sh
# bench_fab.sh BUILD: `tensegrity fab` on 120-strut designs; prints seconds per stage.
# Targets: plan and checks <= 0.2 s (issue 6); the full package with PDFs and the glTF
# preview <= 1 s (issue 7), both for 120 struts. "write" is rendering plus writing files.
B=${1:-build}
TG="$B/tensegrity"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
field() { grep "\"$1\":" "$W/j" | head -1 | sed 's/.*:[[:space:]]*//; s/,$//'; }
run() {
    name=$1; shift
    t0=$(date +%s.%N)
    "$TG" fab "$@" -o "$W/out" -q --json > "$W/j" 2>/dev/null
    rc=$?
    t1=$(date +%s.%N)
    printf 'bench fab %-28s exit %s  plan+checks %.4f s  stability %.3f s  write %.3f s  wall %.3f s  (%s holes, %s hazards)\n' \
        "$name" "$rc" "$(field plan_seconds)" "$(field stability_seconds)" "$(field write_seconds)" \
        "$(awk "BEGIN{print $t1 - $t0}")" "$(field n_holes)" "$(field n_hazards)"
}
"$TG" gen prism --struts 120 --radius 10 -o "$W/prism120.json" 2>/dev/null
run "prism 120, plan files only" "$W/prism120.json" --plan-only
run "prism 120, full package" "$W/prism120.json"
"$TG" gen random --nodes 240 --seed 1 -o "$W/random120.json" 2>/dev/null
run "random 240 nodes, full (--force)" "$W/random120.json" --force
