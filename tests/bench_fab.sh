#!/bin/sh
# bench_fab.sh BUILD: `tensegrity fab` on 120-strut designs; prints seconds per stage.
# Target (issue 6): plan and checks <= 0.2 s for 120 struts.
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
run "prism --struts 120 (r 10 m)" "$W/prism120.json"
"$TG" gen random --nodes 240 --seed 1 -o "$W/random120.json" 2>/dev/null
run "random --nodes 240 (--force)" "$W/random120.json" --force
