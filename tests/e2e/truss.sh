# truss.sh: `tensegrity truss` end to end (paper Sec. 6.2, removing tension from a truss),
# its result checked by `tensegrity check --allow-impure`.
. tests/e2e_lib.sh

"$TG" gen bridge --panels 6 -o "$W/b.json"
check "the bridge alone is a mechanism" 1 "$TG" check "$W/b.json" --allow-impure -q
check "truss" 0 "$TG" truss "$W/b.json" -o "$W/t.json" -q
check "result stable by check (another seed)" 0 "$TG" check "$W/t.json" --allow-impure -q --seed 3
if jq -e --slurpfile b "$W/b.json" '.meta.truss as $t | .meta.simplify as $s |
        .nodes == $b[0].nodes and .struts == $b[0].struts and
        $t.cables_tested == $t.candidates - $t.pruned_clearance - $t.pruned_collision and
        $s.cables_before == $t.cables_tested and $s.cables_after == (.cables | length) and
        $s.cables_after < $s.cables_before and $t.knn == 12 and $t.stable_with_all' \
        "$W/t.json" >/dev/null
then pass "nodes and struts unchanged, meta.truss and meta.simplify agree"
else fail "meta" "$(jq -c .meta "$W/t.json")"; fi
# every cable is needed: drop each one, check must say not rigid
nc=$(jq '.cables | length' "$W/t.json")
bad=0
j=0
while [ $j -lt "$nc" ]; do
    jq --argjson j $j 'del(.cables[$j])' "$W/t.json" > "$W/d.json"
    "$TG" check "$W/d.json" --allow-impure --criterion rigid -q >/dev/null 2>&1
    [ $? -eq 1 ] || bad=$((bad + 1))
    j=$((j + 1))
done
if [ $bad -eq 0 ] && [ "$nc" -gt 0 ]; then pass "every cable indispensable ($nc)"
else fail "every cable indispensable" "$bad of $nc cables could go"; fi

check "same seed again" 0 "$TG" truss "$W/b.json" -o "$W/t2.json" -q
if [ "$(jq -c .cables "$W/t.json")" = "$(jq -c .cables "$W/t2.json")" ]
then pass "same seed, same cables"; else fail "same seed, same cables" "they differ"; fi

check "truss --hops 3 --json" 0 "$TG" truss "$W/b.json" -o "$W/h.json" --hops 3 -q --json
if jq -e '.truss.candidates_by == "hops" and .truss.hops == 3 and .output != null and
        .simplify.cables_after > 0' "$W/out" >/dev/null
then pass "--json report"; else fail "--json report" "$(head -c 300 "$W/out")"; fi
check "--hops result stable" 0 "$TG" check "$W/h.json" --allow-impure -q

# a box in the middle of the bridge: cables through it are pruned, the rest still hold it
box_off "$W/box.off" 2.7 3.3 0.4 0.6 0.4 0.6
check "truss --collision" 0 "$TG" truss "$W/b.json" -o "$W/c.json" --knn 24 --collision "$W/box.off" -q
if jq -e '.meta.truss.pruned_collision > 0 and .meta.truss.collision' "$W/c.json" >/dev/null
then pass "collision pruning recorded"; else fail "collision pruning recorded" "$(jq -c .meta.truss "$W/c.json")"; fi
check "collision result stable" 0 "$TG" check "$W/c.json" --allow-impure -q

# too few candidates: the answer is no, nothing is written, an old output stays
echo keep > "$W/old.json"
check "too few candidates" 1 "$TG" truss "$W/b.json" -o "$W/old.json" --knn 6 -q
expect_in "says why" "$W/out" "still first-order flexible"
if [ "$(cat "$W/old.json")" = keep ]; then pass "old output untouched"
else fail "old output untouched" "it changed"; fi

# bad input: exit 2 with a message naming the problem, nothing written
check "no output given" 2 "$TG" truss "$W/b.json" -q
check "--knn 0" 2 "$TG" truss "$W/b.json" -o "$W/x.json" --knn 0 -q
check "--clearance nan" 2 "$TG" truss "$W/b.json" -o "$W/x.json" --clearance nan -q
expect_in "names --clearance" "$W/err" "clearance"
check "--clearance -1" 2 "$TG" truss "$W/b.json" -o "$W/x.json" --clearance -1 -q
check "missing collision mesh" 2 "$TG" truss "$W/b.json" -o "$W/x.json" --collision "$W/none.off" -q
printf '{"format":"tensegrity-design","version":1,"nodes":[[0,0,0],[1,0,0]],"struts":[],"cables":[]}' > "$W/ns.json"
check "no struts" 2 "$TG" truss "$W/ns.json" -o "$W/x.json" -q
expect_in "says no struts" "$W/err" "no struts"
printf '{"format":"tensegrity-design","version":1,"nodes":[[0,0,0],[1,0,' > "$W/trunc.json"
check "truncated file" 2 "$TG" truss "$W/trunc.json" -o "$W/x.json" -q
if [ ! -e "$W/x.json" ]; then pass "nothing written on bad input"
else fail "nothing written on bad input" "x.json exists"; fi
# other commands refuse a truss and say which ones take it
check "fab refuses a truss" 2 "$TG" fab "$W/t.json" -o "$W/fab"
expect_in "names the commands that take trusses" "$W/err" "truss"
expect_in "names the file" "$W/err" "$W/t.json: node"
