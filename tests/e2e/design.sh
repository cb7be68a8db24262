# design.sh: `tensegrity design` end to end on every shipped example (Sec. 4 pipeline).
. tests/e2e_lib.sh
jget() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
for ex in arch.obj torus.off hypercube.off sphere.off; do
    out="$W/$ex.json"
    check "design $ex" 0 "$TG" design "examples/$ex" -o "$out" -q
    [ -f "$out" ] || { fail "design $ex wrote $out" "missing"; continue; }
    check "design $ex: first-order rigid by check" 0 "$TG" check "$out" --criterion rigid -q
    "$TG" check "$out" --json -q > "$W/c.json"
    expect_in "design $ex: pure" "$W/c.json" '"pure":	true'
    ok=$(jget "$out" "d['meta']['design']['Delta'] <= d['meta']['design']['parameters']['tolerance'] and d['meta']['design']['delta'] <= d['meta']['design']['Delta']")
    [ "$ok" = True ] && pass "design $ex: delta <= Delta <= tolerance" || fail "design $ex: delta/Delta" "$ok"
    ok=$(jget "$out" "len(d['cables']) == d['meta']['design']['cables_final'] < d['meta']['design']['cables_connect'] and len(d['struts'])*2 == len(d['nodes'])")
    [ "$ok" = True ] && pass "design $ex: fewer cables than connect" || fail "design $ex: cable counts" "$ok"
    ok=$(jget "$out" "all(k in d['meta'] for k in ('connect','formfind','simplify','design')) and d['meta']['design']['parameters']['seed'] == 1")
    [ "$ok" = True ] && pass "design $ex: meta records every stage and the seed" || fail "design $ex: meta" "$ok"
done
# same seed, same bytes; another seed still stable
"$TG" design examples/arch.obj -o "$W/r1.json" -q > /dev/null
"$TG" design examples/arch.obj -o "$W/r2.json" -q > /dev/null
if cmp -s "$W/r1.json" "$W/r2.json"; then pass "design: same seed, same bytes"; else fail "design: same seed, same bytes" "differ"; fi
# the fabrication stress's smallest tension (the final check's): said, recorded as check
# computes it, with the hint to balance while it is under fab's 1 % (the paper's pipeline
# alone, --no-balance), and larger balanced (the default)
"$TG" design examples/arch.obj -o "$W/r1.json" --no-balance > "$W/sum" 2>&1
expect_in "design --no-balance: prestress line" "$W/sum" "prestress: the smallest cable tension is 0.0215 % of the largest (under 1 %: slack once built"
expect_in "design --no-balance: the hint to balance" "$W/sum" "--no-balance, or \`tensegrity balance\`) raises it"
# the closest struts, said and recorded: the torus's paper pipeline brings two struts to
# 0.0095 against connect's 0.036 (measured), which the summary says with the remedy
"$TG" design examples/torus.off -o "$W/tc.json" --no-balance > "$W/sum2" 2>&1
expect_in "design: closest struts under connect's distance said" "$W/sum2" "closest struts: 0 and 1, 0.009463 apart axis to axis (0.00271 of the diagonal), under connect's 0.03563"
if jq -e '.meta.design.closest_struts.struts == [0, 1] and
        (.meta.design.closest_struts.distance - 0.009463 | fabs) < 1e-6 and
        .meta.design.closest_struts.distance < .meta.connect.min_strut_distance' "$W/tc.json" >/dev/null
then pass "design: closest struts recorded"; else fail "design: closest struts recorded" "$(jq -c .meta.design.closest_struts "$W/tc.json")"; fi
"$TG" check "$W/r1.json" --json -q > "$W/ck.json"
if jq -e --slurpfile c "$W/ck.json" '.meta.design.tension_ratio == $c[0].tension_ratio and
        .meta.design.tension_ratio > 0 and .meta.design.tension_ratio < 0.01' "$W/r1.json" >/dev/null 2>&1
then pass "design: tension ratio recorded as check computes it"
else fail "design: tension ratio recorded as check computes it" "$(jq -c '.meta.design.tension_ratio' "$W/r1.json") vs $(jq -c '.tension_ratio' "$W/ck.json")"; fi
"$TG" design examples/arch.obj -o "$W/rb.json" > "$W/sum" 2>&1
expect_not_in "design (balanced): no hint to balance" "$W/sum" "raises it"
if jq -e --slurpfile u "$W/r1.json" '.meta.design.tension_ratio > 0.05 and
        .meta.design.tension_ratio > $u[0].meta.design.tension_ratio' "$W/rb.json" >/dev/null 2>&1
then pass "design (balanced): a larger tension ratio, over the target"
else fail "design (balanced): a larger tension ratio, over the target" "$(jq -c '.meta.design.tension_ratio' "$W/rb.json")"; fi
# the final shape against the seeds (the mesh's 32 vertices), computed here from the files:
# form-finding's moves and balancing's, within the tolerance
python3 - "$W/rb.json" examples/arch.obj > "$W/disp" <<'PY'
import json, math, sys
d = json.load(open(sys.argv[1]))
v = [list(map(float, l.split()[1:4])) for l in open(sys.argv[2]) if l.startswith('v ')]
lo = [min(p[k] for p in v) for k in range(3)]; hi = [max(p[k] for p in v) for k in range(3)]
l0 = math.dist(lo, hi)
dist = [math.dist(p, q) for p, q in zip(d['nodes'], v)]
m = d['meta']['design']
ok = (len(v) == len(d['nodes']) and abs(max(dist) / l0 - m['Delta_final']) < 1e-9 and
      abs(sum(dist) / len(dist) / l0 - m['delta_final']) < 1e-9 and
      m['Delta'] < m['Delta_final'] <= m['parameters']['tolerance'])
print(ok, max(dist) / l0, m['Delta_final'], m['Delta'])
PY
if grep -q '^True' "$W/disp"; then pass "design: Delta_final is the final nodes' largest move from the seeds"
else fail "design: Delta_final" "$(cat "$W/disp")"; fi
expect_in "design: the final shape line" "$W/sum" "final shape: delta"
# form-finding's tolerance bounds the final shape too: balancing's budget is capped at the
# room the farthest node has left (the arch form-finds to Delta 0.027; uncapped, balancing
# alone may move a node by 0.035)
check "design --tolerance 0.03" 0 "$TG" design examples/arch.obj -o "$W/tol.json" -q --tolerance 0.03
if jq -e '.meta.design as $d | $d.Delta_final <= 0.03 and $d.Delta_final > $d.Delta and
        .meta.balance.budget < 0.02 and .meta.balance.budget > 0' "$W/tol.json" >/dev/null
then pass "design --tolerance 0.03: balanced within the tolerance (a capped budget)"
else fail "design --tolerance 0.03: within the tolerance" "$(jq -c '[.meta.design.Delta, .meta.design.Delta_final, .meta.balance.budget]' "$W/tol.json")"; fi
check "design: another seed" 0 "$TG" design examples/arch.obj -o "$W/r3.json" -q --seed 7 --likelihood random
check "design: another seed is stable" 0 "$TG" check "$W/r3.json" --criterion rigid -q
# a simplification budget: stable, recorded, fewer removals than without it (not balanced:
# balancing 235 cables is 90 % of the run and not what this tests)
check "design --simplify-max-tests 4" 0 "$TG" design examples/arch.obj -o "$W/b.json" -q --simplify-max-tests 4 \
    --no-balance
check "design --simplify-max-tests: rigid by check" 0 "$TG" check "$W/b.json" --criterion rigid -q
ok=$(python3 -c "import json; b=json.load(open('$W/b.json'))['meta']; r=json.load(open('$W/r1.json'))['meta']; print(b['design']['parameters']['simplify_max_tests'] == 4 and b['simplify']['stopped'] == 'max_tests' and b['simplify']['tests'] == 4 and b['design']['cables_final'] > r['design']['cables_final'])")
[ "$ok" = True ] && pass "design --simplify-max-tests: recorded, stopped early" || fail "design --simplify-max-tests" "$ok"
if jq -e '.meta.design.parameters.simplify_max_repairs == 64 and .meta.simplify.max_repairs == 64' "$W/r1.json" >/dev/null
then pass "design: the verification's repairs recorded (64)"; else fail "design: repairs recorded" "$(jq -c .meta.design.parameters.simplify_max_repairs "$W/r1.json")"; fi
check "design: negative --simplify-max-repairs -> 2" 2 "$TG" design examples/arch.obj -o "$W/x2.json" --simplify-max-repairs -1
check "design: negative --simplify-time-limit -> 2" 2 "$TG" design examples/arch.obj -o "$W/x2.json" --simplify-time-limit -3
# no stable design within an impossible tolerance: exit 1, nothing written; --keep-failed writes
# (the seed fallback off: the summary below is of the full count's try)
check "design: impossible tolerance -> 1" 1 "$TG" design examples/arch.obj -o "$W/none.json" --tolerance 0.004 --step 0.002 --max-revisions 0 --no-seed-fallback
expect_in "design: failure names the stage" "$W/err" "no stable design found: stage"
expect_in "design: no class claimed without a final check" "$W/out" "stability class: none"
# the summary of a failure says what connect and form-finding did (it said seeds 0, struts 0)
expect_in "design: failure summary, connect's counts" "$W/out" "seeds 32, graph edges 252, struts 16"
expect_in "design: failure summary, no simplification" "$W/out" "cables 236 after connect (simplification not reached)"
expect_in "design: failure summary, form-finding's" "$W/out" "form-finding: 2 iterations"
# with the fallback, fewer seeds are tried (the tolerance defeats them too): still 1
check "design: impossible tolerance, seed fallback tried -> 1" 1 "$TG" design examples/arch.obj -o "$W/none.json" --tolerance 0.004 --step 0.002 --max-revisions 0
expect_in "design: the fallback to fewer seeds is said" "$W/err" "seed fallback: trying 24 seeds: no strut choice that form-finds with 32 seeds"
[ -e "$W/none.json" ] && fail "design: impossible tolerance, nothing written" "file exists" || pass "design: impossible tolerance, nothing written"
# connect's density cap in design: said in the summary, recorded, and the design stable
# (balancing and simplification, 90 % of this design's time, are not what it tests)
check "design: density cap" 0 "$TG" design tests/data/cube_sphere56.off -o "$W/cap.json" --no-balance \
    --no-simplify
expect_in "design: density cap in the summary" "$W/out" "graph edges 828 (3 hops: 1194 edges at 4 were over the density cap)"
ok=$(jget "$W/cap.json" "d['meta']['connect']['hops'] == 3 and d['meta']['design']['parameters']['max_edges_per_node'] == 16 and d['meta']['design']['stable']")
[ "$ok" = True ] && pass "design: density cap recorded" || fail "design: density cap recorded" "$ok"
[ -e "$W/none.json" ] && fail "design: nothing written on failure" "file exists" || pass "design: nothing written on failure"
check "design --keep-failed" 1 "$TG" design examples/arch.obj -o "$W/kept.json" --tolerance 0.004 --step 0.002 --max-revisions 0 --keep-failed -q
ok=$(jget "$W/kept.json" "d['meta']['design']['stable'] == False")
[ "$ok" = True ] && pass "design --keep-failed marks stable = false" || fail "design --keep-failed" "$ok"
# bad input and usage: exit 2
check "design: missing input -> 2" 2 "$TG" design "$W/nothing.obj" -o "$W/x.json"
check "design: no -o -> 2" 2 "$TG" design examples/arch.obj
check "design: bad tolerance -> 2" 2 "$TG" design examples/arch.obj -o "$W/x.json" --tolerance -1
check "design: bad criterion -> 2" 2 "$TG" design examples/arch.obj -o "$W/x.json" --simplify-criterion foo
[ -e "$W/x.json" ] && fail "design: nothing written on bad input" "file exists" || pass "design: nothing written on bad input"
# --json summary
"$TG" design examples/torus.off -o "$W/t.json" -q --json > "$W/j.json"
ok=$(jget "$W/j.json" "d['stable'] and d['written'] and 'seconds' in d and d['struts'] == 16")
[ "$ok" = True ] && pass "design --json" || fail "design --json" "$ok"

# Grid-like seeds (a 3x2x1 box of unit squares): every admissible strut crosses another
# one exactly, so the minimal strut distance alone makes the strut ILP infeasible. The
# distance fallback chooses the struts without it and pushes them apart afterwards.
check "box: distance fallback" 0 "$TG" design tests/data/box3x2x1.off -o "$W/box.json" -q
if jq -e '.meta.design.fallback_strut_distance > 0 and .meta.design.stable and
        (.meta.design.fallback_strut_distance / 3.7416573867739413) as $d |
        .meta.constrain.after.min_strut_distance >= $d - 1e-4' "$W/box.json" >/dev/null
then pass "box: struts at least the distance apart"
else fail "box: struts apart" "$(jq -c '[.meta.design.fallback_strut_distance, .meta.constrain.after]' "$W/box.json")"; fi
check "box: result rigid by check" 0 "$TG" check "$W/box.json" -q
check "box: --no-distance-fallback" 2 "$TG" design tests/data/box3x2x1.off -o "$W/box2.json" -q --no-distance-fallback
expect_in "box: says the distance" "$W/err" "minimal strut-to-strut distance makes it infeasible"
# The same box squashed to a slab 0.01 thick (tests/data/slab3x2.off): seeds 0.01 apart,
# closer than the distance 0.036. A push-apart that fails (one round here) names the two
# seeds and the distance that would do; nothing written.
check "slab: push-apart within 1 round -> 1" 1 "$TG" design tests/data/slab3x2.off -o "$W/slab.json" -q --constrain-max-rounds 1
expect_in "slab: names the close seeds" "$W/err" "but seeds 0 and 1 (the nodes of those numbers) are only 0.01 apart: try a --min-strut-distance below 0.01"
[ -e "$W/slab.json" ] && fail "slab: nothing written" "$W/slab.json exists" || pass "slab: nothing written"
check "slab: with the rounds it needs" 0 "$TG" design tests/data/slab3x2.off -o "$W/slab.json" -q
# A jittered slab 0.01 thick (tests/data/thin3x2.off): the plain push-apart rounds stall
# (form-finding gives the gap back), the overshoot rounds after them meet the distance.
check "thin slab: designed" 0 "$TG" design tests/data/thin3x2.off -o "$W/thin.json"
expect_in "thin slab: says the overshoot" "$W/out" "struts pushed past the distance once the plain rounds had stalled"
if jq -e '.meta.constrain.overshoot_round > 5 and .meta.constrain.satisfied and
        .meta.constrain.after.min_strut_distance >= 0.01 - 1e-4' "$W/thin.json" >/dev/null
then pass "thin slab: overshoot recorded, struts apart"
else fail "thin slab: meta" "$(jq -c '.meta.constrain | [.overshoot_round, .satisfied, .after]' "$W/thin.json")"; fi
check "thin slab: rigid by check" 0 "$TG" check "$W/thin.json" -q
# The cone penalty (connect.h, cone_weight) on the bench's arch30 (tests/data/arch30.off):
# the likelihood alone takes a strut 0.059 outside its cone and form-finding walks 32
# steps (Delta 0.062); with the penalty every strut starts inside or on its cone and
# form-finding needs 2 (Delta 0.0025). Measured; a penalty of the wrong sign or none fails.
check "cone: arch30 designed" 0 "$TG" design tests/data/arch30.off -o "$W/a30c.json" -q
check "cone: arch30 at cone weight 0 designed" 0 "$TG" design tests/data/arch30.off \
    -o "$W/a30z.json" -q --cone-weight 0
if jq -e '.meta.design.formfind_iterations <= 5 and .meta.design.Delta < 0.01 and
        .meta.connect.cone_weight == 1 and .meta.design.parameters.cone_weight == 1 and
        (.meta.design.cone_fallback | not)' "$W/a30c.json" >/dev/null &&
    jq -e '.meta.design.formfind_iterations >= 20 and .meta.design.Delta > 0.05 and
        .meta.connect.cone_weight == 0' "$W/a30z.json" >/dev/null
then pass "cone: fewer form-finding steps and a smaller Delta with the penalty"
else fail "cone: fewer form-finding steps and a smaller Delta with the penalty" "$(jq -c '.meta.design | [.formfind_iterations, .Delta]' "$W/a30c.json" "$W/a30z.json" | tr '\n' ' ')"; fi
check "cone: arch30 rigid by check" 0 "$TG" check "$W/a30c.json" -q
# The cone fallback (design.h): on this slab 0.02 thick the cone penalty's struts are not
# pushed apart within the constrain stage's 40 rounds; the likelihood's are
# (tests/data/slab3x2_cone.off: `tools/gen_examples.py thin-slab F 3 2 0.02 2`).
check "cone fallback: designed" 0 "$TG" design tests/data/slab3x2_cone.off -o "$W/cone.json"
expect_in "cone fallback: said" "$W/err" "designed with --cone-weight 0"
expect_in "cone fallback: summary line" "$W/out" "(cone fallback)"
expect_in "cone fallback: the first try's seconds in the summary" "$W/out" "tries set aside by the cone fallback"
if jq -e '.meta.design.cone_fallback.cone_weight_tried == 1 and
        (.meta.design.cone_fallback.why | startswith("stage constrain")) and
        .meta.connect.cone_weight == 0 and .meta.design.parameters.cone_fallback and
        .meta.constrain.satisfied' "$W/cone.json" >/dev/null
then pass "cone fallback: recorded"
else fail "cone fallback: recorded" "$(jq -c '[.meta.design.cone_fallback, .meta.connect.cone_weight]' "$W/cone.json")"; fi
check "cone fallback: rigid by check" 0 "$TG" check "$W/cone.json" -q
check "cone fallback: --cone-weight 0 alone designs the same" 0 "$TG" design \
    tests/data/slab3x2_cone.off -o "$W/cone0.json" -q --cone-weight 0
if [ "$(jq -c '[.nodes, .struts, .cables]' "$W/cone.json")" = "$(jq -c '[.nodes, .struts, .cables]' "$W/cone0.json")" ]
then pass "cone fallback: the same design as --cone-weight 0"
else fail "cone fallback: the same design as --cone-weight 0" "nodes, struts or cables differ"; fi
# The balance fallback (design.h): the hypercube's 55 cables from the paper's simplification
# balance to 2.9 % only (balancing's local steps stall on its one self-stress), under the 5 %
# target; the stress route (form-found shape balanced, simplified keeping a certified stress,
# balanced again) goes further and is kept.
check "balance fallback: designed" 0 "$TG" design examples/hypercube.off -o "$W/bf.json" --balance
expect_in "balance fallback: said" "$W/err" "design: balance  fallback kept"
expect_in "balance fallback: summary line" "$W/out" "the stress route (criterion stress at 0.001) balanced to"
if jq -e '.meta.design.balance_fallback.kept and .meta.design.parameters.balance_fallback and
    .meta.design.balance_fallback.rigid_route_ratio < .meta.design.balance_fallback.target and
    .meta.design.balance_fallback.stress_route_ratio > .meta.design.balance_fallback.rigid_route_ratio and
    .meta.balance.tension_ratio_after == .meta.design.balance_fallback.stress_route_ratio and
    .meta.simplify.criterion == "stress" and .meta.simplify.min_tension_ratio == 0.001 and
    .meta.design.prebalance.ratio_after > .meta.design.prebalance.ratio_before' "$W/bf.json" > /dev/null
then pass "balance fallback: recorded"
else fail "balance fallback: recorded" "$(jq -c '[.meta.design.balance_fallback, .meta.simplify.criterion]' "$W/bf.json")"; fi
check "balance fallback: rigid by check" 0 "$TG" check "$W/bf.json" --criterion rigid -q
"$TG" check "$W/bf.json" --json -q > "$W/bfc.json"
if jq -e --slurpfile d "$W/bf.json" '(.tension_ratio - $d[0].meta.balance.tension_ratio_after | fabs) < 1e-6' "$W/bfc.json" > /dev/null
then pass "balance fallback: check's tension ratio is the one recorded"
else fail "balance fallback: check's tension ratio" "$(jq -c .tension_ratio "$W/bfc.json")"; fi
check "balance fallback: --no-balance-fallback" 0 "$TG" design examples/hypercube.off -o "$W/bfn.json" \
    --balance --no-balance-fallback -q
if jq -e --slurpfile d "$W/bf.json" '(.meta.design.balance_fallback == null) and
    .meta.simplify.criterion == "rigid" and (.meta.design.parameters.balance_fallback | not) and
    .meta.balance.tension_ratio_after == $d[0].meta.design.balance_fallback.rigid_route_ratio' "$W/bfn.json" > /dev/null
then pass "balance fallback: off, the paper's simplification balanced as the fallback found it"
else fail "balance fallback: off" "$(jq -c '[.meta.design.balance_fallback, .meta.balance.tension_ratio_after]' "$W/bfn.json")"; fi
rm -f "$W/cone.json"
check "cone fallback: --no-cone-fallback -> 1" 1 "$TG" design tests/data/slab3x2_cone.off \
    -o "$W/cone.json" -q --no-cone-fallback
[ ! -e "$W/cone.json" ] && pass "cone fallback off: nothing written" ||
    fail "cone fallback off: nothing written" "$W/cone.json exists"
check "design: --cone-weight -1 -> 2" 2 "$TG" design tests/data/slab3x2_cone.off -o "$W/x.json" \
    --cone-weight -1
check "design: --cone-weight nan -> 2" 2 "$TG" design tests/data/slab3x2_cone.off -o "$W/x.json" \
    --cone-weight nan

# --simplify-criterion stress inside the pipeline: recorded, and the result is rigid by
# check's LP and by Roth-Whiteley; the ratio option needs that criterion.
check "design --simplify-criterion stress" 0 "$TG" design examples/arch.obj -o "$W/st.json" -q \
    --simplify-criterion stress
"$TG" check "$W/st.json" --json -q > "$W/stc.json" 2>/dev/null
if jq -e '.rigid and .rigid_rw' "$W/stc.json" >/dev/null &&
    jq -e '.meta.design.parameters.simplify_criterion == "stress" and
        .meta.design.parameters.simplify_min_tension_ratio == 1e-8 and
        .meta.simplify.criterion == "stress"' "$W/st.json" >/dev/null
then pass "design, criterion stress: recorded, rigid and RW-certified"
else fail "design, criterion stress: recorded, rigid and RW-certified" "$(jq -c '{rigid,rigid_rw}' "$W/stc.json")"; fi
check "design: --simplify-min-tension-ratio without criterion stress -> 2" 2 "$TG" design \
    examples/arch.obj -o "$W/x3.json" --simplify-min-tension-ratio 1e-6
# A ratio no balancing of the torus reaches: exit 1 at stage simplify, and no cone fallback
# (it is for failures of the strut choice's shape: the torus was designed twice to this)
check "design, criterion stress 0.05 on the torus -> 1" 1 "$TG" design examples/torus.off \
    -o "$W/x4.json" --simplify-criterion stress --simplify-min-tension-ratio 0.05
expect_in "design, criterion stress 0.05: stage simplify" "$W/err" "no stable design found: stage simplify"
expect_not_in "design, criterion stress 0.05: no cone fallback" "$W/out" "cone fallback"
# A ratio the form-found shape does not reach: design balances first (recorded; towards
# 100 R, reached before strut distances were watched, 0.72 % since: at least R), and the
# result's most even stress (check's tension_ratio) keeps every cable at R of the largest.
check "design, criterion stress, ratio 1e-4 (balances first)" 0 "$TG" design examples/arch.obj \
    -o "$W/st4.json" -q --simplify-criterion stress --simplify-min-tension-ratio 1e-4
"$TG" check "$W/st4.json" --json -q > "$W/st4c.json" 2>/dev/null
if jq -e '.rigid and .rigid_rw and .tension_ratio >= 1e-4' "$W/st4c.json" >/dev/null &&
    jq -e '.meta.design.prebalance.ratio_after >= 1e-4 and
        .meta.design.prebalance.ratio_after > 10 * .meta.design.prebalance.ratio_before and
        .meta.design.prebalance.Delta > 0' \
        "$W/st4.json" >/dev/null
then pass "design, criterion stress 1e-4: balanced first, every cable at 1e-4 or more"
else fail "design, criterion stress 1e-4: balanced first, every cable at 1e-4 or more" \
    "$(jq -c '{rigid_rw,tension_ratio}' "$W/st4c.json") $(jq -c .meta.design.prebalance "$W/st4.json")"; fi

# A certified stress only below the balancing target (the hypercube's form-found shape:
# 3.3e-5 of the largest, certified at the default ratio 1e-8): balanced first too, since
# few removals keep a barely certified stress
check "design, criterion stress, barely certified (balances first)" 0 "$TG" design \
    examples/hypercube.off -o "$W/sth.json" --simplify-criterion stress
expect_in "design, criterion stress, barely certified: says why" "$W/err" "a certified stress only below the balancing target"
if jq -e '.meta.design.prebalance.ratio_before < 1e-4 and .meta.design.prebalance.ratio_after >= 1e-4' \
    "$W/sth.json" >/dev/null
then pass "design, criterion stress, barely certified: balanced to the target"
else fail "design, criterion stress, barely certified: balanced to the target" "$(jq -c .meta.design.prebalance "$W/sth.json")"; fi

# A mesh far above the paper's sizes without --seeds: decimated to 30 seeds in the CLI, then
# designed (the design path decimates in the library); recorded so that the file reproduces it
python3 tools/gen_examples.py sphere 7 "$W/big.off"
check "design of a 296-vertex mesh without --seeds" 0 "$TG" design "$W/big.off" -o "$W/big.json" -q
expect_in "design: automatic seeds said" "$W/err" "decimated to 30 seeds (--seeds N asks"
if jq -e '(.nodes | length) == 30 and .meta.connect.seeds_automatic and
    .meta.design.parameters.seeds == 30 and .meta.design.decimated_from == 296 and .meta.design.stable' \
    "$W/big.json" >/dev/null; then pass "design: automatic seeds, 30 nodes, recorded"
else fail "design: automatic seeds, 30 nodes, recorded" \
    "$(jq -c '[(.nodes | length), .meta.design.parameters.seeds, .meta.design.decimated_from]' "$W/big.json")"; fi

# the same as a point cloud: thinned to 30 points in the library (tg_design), recorded
awk 'NR==2{nv=$1} NR>2&&NR<=2+nv{print $1,$2,$3}' "$W/big.off" > "$W/big.xyz"
check "design of a 296-point cloud without --seeds" 0 "$TG" design "$W/big.xyz" -o "$W/bigc.json" -q
if jq -e '(.nodes | length) == 30 and .meta.connect.seeds_automatic and
    .meta.design.parameters.seeds == 30 and .meta.design.decimated_from == 296 and .meta.design.stable' \
    "$W/bigc.json" >/dev/null; then pass "design: a cloud thinned to 30 points, recorded"
else fail "design: a cloud thinned to 30 points, recorded" \
    "$(jq -c '[(.nodes | length), .meta.design.parameters.seeds, .meta.design.decimated_from]' "$W/bigc.json")"; fi

# Seed fallback: a thin arch on which no strut choice stays inside the mesh at 16 seeds
# (connect's cutting planes) designs with 4/3 as many seeds, said and recorded; the
# recorded --seeds reproduces it; --no-seed-fallback fails as connect does.
python3 tools/gen_examples.py thin-arch "$W/thin.off"
check "thin arch at --seeds 16: connect alone fails" 2 "$TG" connect "$W/thin.off" --seeds 16 \
    -o "$W/thin_c.json" -q
expect_in "thin arch: connect names the seeds no strut reaches" "$W/err" "cannot be tied to the rest"
check "thin arch: design falls back to more seeds" 0 "$TG" design "$W/thin.off" --seeds 16 \
    -o "$W/thin.json" -q
expect_in "thin arch: the fallback is said" "$W/err" "used --seeds 22"
if jq -e '.meta.connect.seed_fallback == {"requested": 16, "used": 22} and
    .meta.connect.seeds_option == 22 and .meta.connect.seeds == 22 and .meta.design.stable and
    .meta.design.seed_fallback.requested == 16 and .meta.design.seed_fallback.used == 22 and
    (.meta.design.seed_fallback.why | test("no admissible struts with 16 seeds")) and
    .meta.design.decimated_from == 320 and .meta.design.parameters.seeds == 16' \
    "$W/thin.json" >/dev/null
then pass "thin arch: meta.connect.seed_fallback recorded"
else fail "thin arch: meta.connect.seed_fallback recorded" "$(jq -c .meta.connect "$W/thin.json" | cut -c1-300)"; fi
check "thin arch: the result is rigid by check" 0 "$TG" check "$W/thin.json" -q
"$TG" design "$W/thin.off" --seeds 22 -o "$W/thin22.json" -q >/dev/null 2>&1
if [ "$(jq -c '[.nodes, .members]' "$W/thin.json")" = "$(jq -c '[.nodes, .members]' "$W/thin22.json")" ]
then pass "thin arch: --seeds 22 reproduces the fallback's design"
else fail "thin arch: --seeds 22 reproduces the fallback's design" "nodes or members differ"; fi
check "thin arch: --no-seed-fallback -> 2" 2 "$TG" design "$W/thin.off" --seeds 16 \
    -o "$W/thin_n.json" -q --no-seed-fallback
[ -e "$W/thin_n.json" ] && fail "thin arch: nothing written on failure" "file exists" ||
    pass "thin arch: nothing written on failure"
# Seed fallback to fewer seeds: a triangular tube used at its full count (42 vertices, no
# --seeds) has end tips that see only hull edges; more seeds do not exist, 3/4 as many design.
check "triangular tube: design at the full count falls back to fewer seeds" 0 "$TG" design \
    tests/data/tri_tube42.off -o "$W/tri.json" -q
expect_in "triangular tube: the fallback is said" "$W/err" "no admissible struts with 42 seeds"
expect_in "triangular tube: the seeds used are said" "$W/err" "used --seeds 30"
if jq -e '.meta.connect.seed_fallback == {"requested": 0, "used": 30} and
    .meta.connect.seeds_option == 30 and (.nodes | length) == 30 and
    .meta.design.seed_fallback.direction == "fewer" and .meta.design.decimated_from == 42' \
    "$W/tri.json" >/dev/null
then pass "triangular tube: the fallback to fewer seeds recorded"
else fail "triangular tube: the fallback to fewer seeds recorded" "$(jq -c .meta.design.seed_fallback "$W/tri.json" | cut -c1-300)"; fi
check "triangular tube: the result is rigid by check" 0 "$TG" check "$W/tri.json" -q
check "triangular tube: --no-seed-fallback -> 2" 2 "$TG" design tests/data/tri_tube42.off \
    -o "$W/tri_n.json" -q --no-seed-fallback
expect_in "triangular tube: the full count's verdict names the hull edges" "$W/err" "convex-hull edge"
[ -e "$W/tri_n.json" ] && fail "triangular tube: nothing written on failure" "file exists" ||
    pass "triangular tube: nothing written on failure"
# Seed fallback to fewer seeds when no strut choice form-finds (revisions exhausted): the
# bench's knot tube at 60 seeds with no revisions allowed (the ILP bounded by nodes, not
# time, so the strut choice is the same on every machine; the cone fallback off, so that
# the seed fallback is what is tested: at 60 seeds the cone weight 0 choice form-finds)
# fails form-finding; 3/4 as many seeds (44) design. CGAL's elephant and bunny00 at 30
# seeds exhaust all 20 revisions and design at 22.
python3 tools/gen_examples.py bench "$W" knot240 >/dev/null 2>&1
check "knot at 60 seeds, no revisions: falls back to fewer seeds" 0 "$TG" design "$W/knot240.off" \
    --seeds 60 --max-revisions 0 --ilp-node-limit 200 --no-cone-fallback -o "$W/knot.json" -q \
    --no-balance
expect_in "knot: the fallback is said" "$W/err" "no strut choice that form-finds with 60 seeds"
expect_in "knot: the seeds used are said" "$W/err" "used --seeds 44"
if jq -e '.meta.design.seed_fallback.direction == "fewer" and .meta.design.seed_fallback.used == 44 and
    (.nodes | length) == 44' "$W/knot.json" >/dev/null
then pass "knot: the fallback to fewer seeds recorded"
else fail "knot: the fallback to fewer seeds recorded" "$(jq -c .meta.design.seed_fallback "$W/knot.json" | cut -c1-300)"; fi
check "knot: the result is rigid by check" 0 "$TG" check "$W/knot.json" -q
check "knot: --no-seed-fallback -> 1" 1 "$TG" design "$W/knot240.off" --seeds 60 --max-revisions 0 \
    --ilp-node-limit 200 --no-cone-fallback -o "$W/knot_n.json" -q --no-seed-fallback
expect_in "knot: without the fallback, revision's verdict" "$W/err" "stage revise: form-finding failed"
# at 24 seeds the tube leaves 3 nodes whose every strut points out of its cables' cone
# (e2e connect.sh recomputes the count): the failure names them
check "knot at 24 seeds, no revisions -> 1" 1 "$TG" design "$W/knot240.off" --seeds 24 \
    --max-revisions 0 --ilp-node-limit 200 -o "$W/knot_24.json" -q --no-seed-fallback
expect_in "knot at 24 seeds: the nodes outside every cone named" "$W/err" \
    "at 3 node(s) (e.g. node 0) every admissible strut points out of the cone"
# decimation needs a closed mesh: with --no-repair an open one is bad input, named, exit 2
printf 'OFF\n8 10 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n3 0 2 1\n3 0 3 2\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n' > "$W/openbox.off"
check "open box, --no-repair --seeds 6 -> 2" 2 "$TG" design "$W/openbox.off" --no-repair \
    --seeds 6 -o "$W/ob.json" -q
expect_in "open box: the decimation's refusal names the open edges" "$W/err" "4 open"
[ -e "$W/ob.json" ] && fail "open box: nothing written" "file exists" || pass "open box: nothing written"

# A mesh with a hole (the sphere less one triangle) is repaired before design, said and
# recorded in meta.connect.repair; --no-repair refuses it.
awk 'NR==2{split($0,h," "); print h[1], h[2]-1, 0; next} NR>2+26 && !done {done=1; next} {print}' \
    examples/sphere.off > "$W/holed.off"
check "holed sphere: design repairs it" 0 "$TG" design "$W/holed.off" -o "$W/holed.json" -q
expect_in "holed sphere: the repair is said" "$W/err" "repaired: 1 holes closed (3 boundary edges, 1 triangles added)"
if jq -e '.meta.connect.repair.holes_filled == 1 and .meta.connect.repair.hole_triangles_added == 1 and
    .meta.connect.repair.open_edges_left == 0 and (.nodes | length) == 26' "$W/holed.json" >/dev/null
then pass "holed sphere: meta.connect.repair, every vertex a seed"
else fail "holed sphere: meta.connect.repair, every vertex a seed" "$(jq -c .meta.connect.repair "$W/holed.json")"; fi
check "holed sphere: --no-repair -> 2" 2 "$TG" design "$W/holed.off" -o "$W/holed2.json" -q --no-repair
expect_in "holed sphere: --no-repair says open" "$W/err" "the mesh is open: 3 open (boundary) edges"

# --units: what the mesh's coordinates measure, written to the design (fab scales by it);
# a design without units makes fab ask for --height or --scale
check "design --units m" 0 "$TG" design examples/arch.obj -o "$W/um.json" -q --units m
[ "$(jq -r .units "$W/um.json")" = m ] && pass "--units recorded in the design" ||
    fail "--units recorded in the design" "$(jq -c .units "$W/um.json")"
"$TG" fab "$W/um.json" -o "$W/umfab" -q --plan-only >/dev/null 2>&1
jq -e '.parts.scale_mm_per_unit == 1000' "$W/umfab/fabrication.json" >/dev/null &&
    pass "fab of a design in metres: 1000 mm per unit, no --height needed" ||
    fail "fab of a design in metres: 1000 mm per unit, no --height needed" "$(jq -c .parts.scale_mm_per_unit "$W/umfab/fabrication.json" 2>&1)"
check "design --units parsec -> 2" 2 "$TG" design examples/arch.obj -o "$W/up.json" -q --units parsec
expect_in "--units names the units" "$W/err" "must be a length unit: mm, cm, m, in or ft (got 'parsec')"
"$TG" design examples/arch.obj -o "$W/un.json" -q >/dev/null 2>&1
check "fab of a design without units -> 2" 2 "$TG" fab "$W/un.json" -o "$W/unfab" -q
expect_in "fab says how to give the size" "$W/err" "the design has no length unit"
