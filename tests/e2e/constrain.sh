# constrain.sh: `tensegrity constrain` end to end (paper Sec. 5.4, geometric constraints),
# its results checked by `tensegrity check` and by recomputing the constraints in jq.
. tests/e2e_lib.sh

"$TG" design examples/hypercube.off -o "$W/h.json" --no-simplify --no-balance -q >/dev/null 2>&1
check "min strut distance" 0 "$TG" constrain "$W/h.json" -o "$W/d.json" --min-strut-distance 0.15 -q
check "result rigid by check (another seed)" 0 "$TG" check "$W/d.json" --criterion rigid -q --seed 4
if jq -e --slurpfile h "$W/h.json" '.meta.constrain as $c | .struts == $h[0].struts and
        .cables == $h[0].cables and $c.satisfied and $c.stable and $c.reason == "done" and
        $c.before.strut_gap > 0.01 and $c.after.strut_gap <= 1e-4 and $c.rounds >= 1' \
        "$W/d.json" >/dev/null
then pass "members unchanged, meta.constrain says met"
else fail "meta.constrain" "$(jq -c .meta.constrain "$W/d.json")"; fi
# simplification moves no node, so the distance survives it
check "simplify after constrain" 0 "$TG" simplify "$W/d.json" -o "$W/ds.json" -q
check "still met after simplify" 0 "$TG" constrain "$W/ds.json" -o "$W/ds2.json" --min-strut-distance 0.15 -q --json
if jq -e '.rounds == 0 and .satisfied' "$W/out" >/dev/null
then pass "0 rounds on a structure that already meets it"
else fail "0 rounds on a structure that already meets it" "$(head -c 300 "$W/out")"; fi

# the hypercube's 18 square faces planar (the quads of examples/hypercube.off)
P="--planar 0,1,2,3 --planar 0,1,4,5 --planar 0,2,6,8 --planar 1,3,7,9 --planar 2,3,10,11
 --planar 4,5,12,13 --planar 4,6,12,14 --planar 5,7,13,15 --planar 6,8,14,16
 --planar 7,9,15,17 --planar 8,10,16,18 --planar 9,11,17,19 --planar 10,11,18,19
 --planar 12,13,20,21 --planar 14,16,20,22 --planar 15,17,21,23 --planar 18,19,22,23
 --planar 20,21,22,23"
# shellcheck disable=SC2086
check "planar faces" 0 "$TG" constrain "$W/h.json" -o "$W/p.json" $P -q
if jq -e '.meta.constrain.after.planarity <= 1e-4 and .meta.constrain.before.planarity > 1e-3 and
        (.meta.constrain.planar | length) == 18' "$W/p.json" >/dev/null
then pass "faces planar"; else fail "faces planar" "$(jq -c .meta.constrain "$W/p.json")"; fi
check "planar result rigid" 0 "$TG" check "$W/p.json" --criterion rigid -q
# one face in the shape of the original mesh (nodes are its vertices, in order)
check "keep a face's original shape" 0 "$TG" constrain "$W/h.json" -o "$W/k.json" \
    --keep-shape 0,1,2,3 --reference examples/hypercube.off -q
if jq -e '.meta.constrain.before.shape > 1e-3 and .meta.constrain.after.shape <= 1e-4 and
        .meta.constrain.shape_reference' "$W/k.json" >/dev/null
then pass "face shape restored"; else fail "face shape restored" "$(jq -c .meta.constrain "$W/k.json")"; fi

# a forbidden box in the middle: every strut crosses it before, none after
box_off "$W/box.off" -0.15 0.15 -0.15 0.15 -0.15 0.15
check "forbidden zone" 0 "$TG" constrain "$W/h.json" -o "$W/z.json" --forbidden "$W/box.off" -q
if jq -e '.meta.constrain.before.zone_members > 0 and .meta.constrain.after.zone_members == 0 and
        .meta.constrain.after.zone_nodes == 0' "$W/z.json" >/dev/null
then pass "zone emptied"; else fail "zone emptied" "$(jq -c .meta.constrain "$W/z.json")"; fi

# impossible: the answer is no, nothing written unless --keep-failed
check "impossible distance" 1 "$TG" constrain "$W/h.json" -o "$W/x.json" --min-strut-distance 10 --max-rounds 2 -q
expect_in "says not achieved" "$W/out" "not achieved"
if [ ! -e "$W/x.json" ]; then pass "nothing written"; else fail "nothing written" "x.json exists"; fi
check "--keep-failed" 1 "$TG" constrain "$W/h.json" -o "$W/x.json" --min-strut-distance 10 --max-rounds 2 -q --keep-failed
if jq -e '.meta.constrain.satisfied == false' "$W/x.json" >/dev/null
then pass "--keep-failed writes satisfied false"; else fail "--keep-failed" "no file or wrong meta"; fi

# bad input
check "no constraint" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" -q
check "bad list" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" --planar 1,2,x,4 -q
expect_in "names the option" "$W/err" "planar"
check "group of 3" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" --planar 1,2,3 -q
expect_in "says at least 4" "$W/err" "at least 4"
check "node out of range" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" --keep-shape 1,99 -q
expect_in "names the node" "$W/err" "node 99"
check "reference of another size" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" --keep-shape 0,1 --reference examples/arch.obj -q
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$W/open.off"
check "open forbidden mesh" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" --forbidden "$W/open.off" -q
expect_in "says closed" "$W/err" "closed"
check "negative distance" 2 "$TG" constrain "$W/h.json" -o "$W/y.json" --min-strut-distance -1 -q
check "missing input" 2 "$TG" constrain "$W/none.json" -o "$W/y.json" --min-strut-distance 1 -q
if [ ! -e "$W/y.json" ]; then pass "nothing written on bad input"; else fail "nothing written on bad input" "y.json exists"; fi

# inside `design`: after form-finding, before simplification
# shellcheck disable=SC2086
check "design with constraints" 0 "$TG" design examples/hypercube.off -o "$W/dc.json" --keep-strut-distance $P -q
if jq -e '.meta.constrain.satisfied and .meta.constrain.after.planarity <= 1e-4 and
        .meta.design.parameters.keep_strut_distance and .meta.design.parameters.planar_groups == 18 and
        (.meta.constrain.min_strut_distance > 0) and (.cables | length) < .meta.design.cables_connect' \
        "$W/dc.json" >/dev/null
then pass "design: constrained, then simplified"
else fail "design: constrained, then simplified" "$(jq -c '.meta.constrain, .meta.design.parameters' "$W/dc.json")"; fi
check "design result rigid" 0 "$TG" check "$W/dc.json" --criterion rigid -q --seed 9
check "design: still planar after simplification" 0 "$TG" constrain "$W/dc.json" -o "$W/dc2.json" $P -q --json
if jq -e '.rounds == 0' "$W/out" >/dev/null; then pass "design: planarity survived simplification"
else fail "design: planarity survived simplification" "$(head -c 200 "$W/out")"; fi
KS=$(echo "$P" | sed 's/--planar/--keep-shape/g')
# shellcheck disable=SC2086
check "design: every face in the mesh's shape is impossible" 1 "$TG" design examples/hypercube.off -o "$W/dx.json" $KS --constrain-max-rounds 2 -q
expect_in "names the stage" "$W/err" "stage constrain"
check "design: bad group" 2 "$TG" design examples/hypercube.off -o "$W/dx.json" --planar 0,1,2 -q
expect_in "design: says at least 4" "$W/err" "at least 4"
# ... and before any stage ran (with progress on, no stage reported a line)
check "design: out-of-range node refused up front" 2 "$TG" design examples/hypercube.off -o "$W/dx.json" --planar 0,1,2,24
if grep -q "macro iteration" "$W/err"; then fail "design: refused before connect" "$(head -3 "$W/err")"
else pass "design: refused before connect"; fi
expect_in "design: names the node" "$W/err" "names node 24"
check "design --forbidden" 0 "$TG" design examples/hypercube.off -o "$W/dz.json" --forbidden "$W/box.off" -q
if jq -e '.meta.constrain.after.zone_members == 0 and .meta.constrain.before.zone_members > 0 and
        (.meta.design.parameters.forbidden_mesh | endswith("box.off"))' "$W/dz.json" >/dev/null
then pass "design: zone emptied, its file recorded"
else fail "design: zone emptied, its file recorded" "$(jq -c '.meta.constrain.after, .meta.design.parameters' "$W/dz.json")"; fi
# balancing does not know the constraints: a balanced shape that breaks them is not kept
# shellcheck disable=SC2086
check "design with constraints and --balance" 0 "$TG" design examples/hypercube.off -o "$W/db.json" $P --balance
expect_in "says the balanced shape was not kept" "$W/out" "broke the geometric constraints"
# shellcheck disable=SC2086
check "the faces are still planar" 0 "$TG" constrain "$W/db.json" -o "$W/db2.json" $P -q --json
if jq -e '.rounds == 0' "$W/out" >/dev/null; then pass "planarity kept over --balance"
else fail "planarity kept over --balance" "$(head -c 200 "$W/out")"; fi
# constraints that contradict stability (every face in the unstable mesh's shape) stall
KS2=$(echo "$P" | sed 's/--planar/--keep-shape/g')
# shellcheck disable=SC2086
check "contradicting constraints stall" 1 "$TG" constrain "$W/h.json" -o "$W/st.json" $KS2 --reference examples/hypercube.off -q --json
if jq -e '.reason == "stalled" and .rounds < 40 and .satisfied == false' "$W/out" >/dev/null
then pass "stalled before the round limit"; else fail "stalled before the round limit" "$(jq -c '[.reason, .rounds]' "$W/out")"; fi
