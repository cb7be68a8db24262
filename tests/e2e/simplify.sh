# simplify.sh: `tensegrity simplify` end to end (issue 5, simplification), checked by
# `tensegrity check`.
. tests/e2e_lib.sh

nodes_of() { sed -n '/"nodes": \[/,/^  \]/p' "$1"; }

"$TG" gen random --nodes 30 --knn 8 --seed 2 -o "$W/r.json"
"$TG" formfind "$W/r.json" -o "$W/f.json" -q >/dev/null 2>&1
check "formfound input rigid" 0 "$TG" check "$W/f.json" --criterion rigid -q
check "simplify" 0 "$TG" simplify "$W/f.json" -o "$W/s.json" -q --json
# progress: the verdicts so far, then the final verification, said once, with its count
"$TG" simplify "$W/f.json" -o "$W/sv.json" 2>"$W/sv.err" >/dev/null
removed=$(jq '.meta.simplify.cables_before - .meta.simplify.cables_after + .meta.simplify.restored' "$W/sv.json")
if [ "$(grep -c 'simplify: verifying the result' "$W/sv.err")" = 1 ] &&
    grep -q "simplify: verifying the result ($removed cables removed)" "$W/sv.err" &&
    grep -q 'simplify: .* cables tried, .* removed, .* indispensable, 0 left' "$W/sv.err"
then pass "simplify progress: the verdicts, then the verification said once"
else fail "simplify progress" "$(grep -c verifying "$W/sv.err") verifying line(s), removed $removed"; fi
check "simplified is first-order rigid by check" 0 "$TG" check "$W/s.json" --criterion rigid -q --seed 3
if jq -e --slurpfile f "$W/f.json" '.meta.simplify as $m |
        $m.cables_before == ($f[0].cables | length) and $m.cables_after == (.cables | length) and
        $m.cables_after < $m.cables_before and $m.lp_solves > 0 and $m.criterion == "rigid"' \
        "$W/s.json" >/dev/null
then pass "meta.simplify counts"
else fail "meta.simplify counts" "$(jq -c .meta.simplify "$W/s.json")"; fi
nodes_of "$W/f.json" > "$W/n1"; nodes_of "$W/s.json" > "$W/n2"
if [ -s "$W/n1" ] && cmp -s "$W/n1" "$W/n2" &&
    [ "$(jq -c .struts "$W/f.json")" = "$(jq -c .struts "$W/s.json")" ]
then pass "nodes and struts unchanged"
else fail "nodes and struts unchanged" "they differ"; fi
# Every remaining cable is indispensable: drop each one, check must say not rigid.
nc=$(jq '.cables | length' "$W/s.json")
bad=0
j=0
while [ $j -lt "$nc" ]; do
    jq --argjson j $j 'del(.cables[$j])' "$W/s.json" > "$W/d.json"
    "$TG" check "$W/d.json" --criterion rigid -q >/dev/null 2>&1
    [ $? -eq 1 ] || bad=$((bad + 1))
    j=$((j + 1))
done
if [ $bad -eq 0 ] && [ "$nc" -gt 0 ]; then pass "every remaining cable indispensable ($nc)"
else fail "every remaining cable indispensable" "$bad of $nc cables could go"; fi

# The dual single-cable test (without the stress certificate every single cable reaches
# it): used, and the same cables kept as by the elongation LP alone.
check "simplify --no-stress" 0 "$TG" simplify "$W/f.json" -o "$W/sd.json" -q --no-stress
check "simplify --no-stress --no-dual" 0 "$TG" simplify "$W/f.json" -o "$W/sdn.json" -q \
    --no-stress --no-dual
if jq -e '.meta.simplify.dual_redundant > 0 and .meta.simplify.dual_test' "$W/sd.json" >/dev/null &&
    jq -e '.meta.simplify.dual_tests == 0 and (.meta.simplify.dual_test | not)' "$W/sdn.json" \
        >/dev/null &&
    [ "$(jq -c .cables "$W/sd.json")" = "$(jq -c .cables "$W/sdn.json")" ]
then pass "dual test used, same cables as without it"
else fail "dual test used, same cables as without it" \
    "$(jq -c '[.meta.simplify.dual_tests, .meta.simplify.dual_redundant, (.cables|length)]' "$W/sd.json" "$W/sdn.json" | tr '\n' ' ')"; fi
check "simplify --no-batch" 0 "$TG" simplify "$W/f.json" -o "$W/sn.json" -q --no-batch
check "no-batch result rigid" 0 "$TG" check "$W/sn.json" --criterion rigid -q
check "simplify --criterion prestress" 0 "$TG" simplify "$W/f.json" -o "$W/sp.json" -q --criterion prestress
check "prestress result stable by check" 0 "$TG" check "$W/sp.json" --criterion prestress -q

# Same seed, same bytes (but for the measured times).
"$TG" simplify "$W/f.json" -o "$W/s2.json" -q >/dev/null 2>&1
grep -v '"seconds":\|"lp_seconds":' "$W/s.json" > "$W/u1"
grep -v '"seconds":\|"lp_seconds":' "$W/s2.json" > "$W/u2"
if cmp -s "$W/u1" "$W/u2"; then pass "same seed, same bytes"; else fail "same seed, same bytes" "differ"; fi

# A test budget: stops early, keeps the untested cables, still rigid by check.
check "simplify --max-tests 5" 0 "$TG" simplify "$W/f.json" -o "$W/sb.json" -q --max-tests 5
check "budgeted result rigid" 0 "$TG" check "$W/sb.json" --criterion rigid -q --seed 5
if jq -e --slurpfile s "$W/s.json" '.meta.simplify as $m | $m.stopped == "max_tests" and
        $m.tests == 5 and $m.untested_kept > 0 and $m.cables_after > $s[0].meta.simplify.cables_after' \
        "$W/sb.json" >/dev/null
then pass "meta.simplify: stopped by the test budget"
else fail "meta.simplify: stopped by the test budget" "$(jq -c .meta.simplify "$W/sb.json")"; fi
check "negative --max-tests" 2 "$TG" simplify "$W/f.json" -o "$W/x.json" --max-tests -1
check "NaN --time-limit" 2 "$TG" simplify "$W/f.json" -o "$W/x.json" --time-limit nan

# An unstable input is refused (exit 2) and nothing is written.
check "unstable input refused" 2 "$TG" simplify "$W/r.json" -o "$W/x.json" -q
expect_in "refusal names the problem" "$W/err" "not first-order rigid"
if [ -e "$W/x.json" ]; then fail "nothing written when refused" "exists"; else pass "nothing written when refused"; fi
check "bad criterion" 2 "$TG" simplify "$W/f.json" -o "$W/x.json" --criterion super
check "missing output" 2 "$TG" simplify "$W/f.json"

# The final verification's flex repair, on the bench's 56-seed arch after form-finding
# (tests/data/arch56_formfound.json, 478 cables): the removal pass leaves a structure the
# fresh verification LPs refute; putting back the cables their flexes lengthen settles it
# with a handful (bisection on the removal order alone kept about 240 cables). The result
# is rigid by check, the nodes and struts are the input's.
check "simplify arch56" 0 "$TG" simplify tests/data/arch56_formfound.json -o "$W/a56.json"
expect_in "arch56: the re-test after the repairs said" "$W/out" "re-tested after the repairs:"
if jq -e '.meta.simplify.bisected == false' "$W/a56.json" >/dev/null; then pass "arch56: no bisection"
else fail "arch56: no bisection" "$(jq -c .meta.simplify.bisected "$W/a56.json")"; fi
check "arch56 result rigid" 0 "$TG" check "$W/a56.json" --criterion rigid -q
rbf=$(jq '.meta.simplify.restored_by_flex' "$W/a56.json")
ca=$(jq '.meta.simplify.cables_after' "$W/a56.json")
if [ "${rbf:-0}" -gt 0 ] && [ "${ca:-999}" -lt 200 ]; then pass "arch56 flex repair ($rbf put back, $ca cables)"
else fail "arch56 flex repair" "restored_by_flex $rbf, cables_after $ca"; fi
# With no repairs (--max-repairs 0) the verification's failure goes to the bisection at
# once: it keeps the longest prefix of the removals that passes (about 290 cables here),
# then every undone cable is tried again alone (simplify.h), so most of them go again.
check "simplify arch56 --max-repairs 0" 0 "$TG" simplify tests/data/arch56_formfound.json \
    -o "$W/b56.json" --max-repairs 0
expect_in "arch56 --max-repairs 0: the re-test after the bisection said" "$W/out" "re-tested after the bisection:"
expect_in "arch56 --max-repairs 0: its progress says so" "$W/err" "re-testing after the bisection: "

check "arch56 after bisection rigid" 0 "$TG" check "$W/b56.json" --criterion rigid -q
if jq -e '.meta.simplify | .max_repairs == 0 and .restored_by_flex == 0 and .retest_removed >= 50 and .bisected
          and .cables_after < 200' "$W/b56.json" >/dev/null
then pass "arch56 bisection, then the undone cables tried again ($(jq .meta.simplify.cables_after "$W/b56.json") cables)"
else fail "arch56 bisection, then the undone cables tried again" "$(jq -c '.meta.simplify | {max_repairs, restored_by_flex, retest_removed, cables_after}' "$W/b56.json")"; fi
check "negative --max-repairs" 2 "$TG" simplify tests/data/arch56_formfound.json -o "$W/x.json" --max-repairs -3
expect_in "--max-repairs message" "$W/err" "--max-repairs must be >= 0"
# the LP was rebuilt without the removed cables once they were half its rows (478 >= 200)
cp=$(jq '.meta.simplify.compactions' "$W/a56.json")
if [ "${cp:-0}" -ge 1 ]; then pass "arch56 LP compacted ($cp)"; else fail "arch56 LP compacted" "compactions $cp"; fi
if [ "$(jq -c '[.nodes, .struts]' "$W/a56.json")" = "$(jq -c '[.nodes, .struts]' tests/data/arch56_formfound.json)" ]
then pass "arch56 nodes and struts unchanged"; else fail "arch56 nodes and struts unchanged" "differ"; fi

# Criterion stress: a certified strictly proper self-stress is kept, so check's
# Roth-Whiteley verdict agrees with its LP on the result (the rigid criterion's arch56
# result above has rigid_rw false: its LP margin passes structures no stress certifies).
check "simplify --criterion stress arch56" 0 "$TG" simplify tests/data/arch56_formfound.json \
    -o "$W/st56.json" -q --criterion stress
"$TG" check "$W/st56.json" --json -q > "$W/st56c.json" 2>/dev/null
if jq -e '.rigid and .rigid_rw and (.disagree | not)' "$W/st56c.json" >/dev/null
then pass "criterion stress: rigid by the LP and by Roth-Whiteley"
else fail "criterion stress: rigid by the LP and by Roth-Whiteley" "$(jq -c '{rigid,rigid_rw}' "$W/st56c.json")"; fi
if jq -e '.meta.simplify.criterion == "stress" and .meta.simplify.stress_certified > 0 and
        .meta.simplify.indispensable_stress > 0 and .meta.simplify.indispensable_lp == 0 and
        .meta.simplify.min_tension_ratio == 1e-8' "$W/st56.json" >/dev/null
then pass "criterion stress: meta.simplify"
else fail "criterion stress: meta.simplify" "$(jq -c .meta.simplify "$W/st56.json")"; fi
check "--min-tension-ratio needs criterion stress" 2 "$TG" simplify "$W/f.json" -o "$W/x.json" \
    --min-tension-ratio 1e-6
expect_in "names the option" "$W/err" "min-tension-ratio"
check "--min-tension-ratio out of range" 2 "$TG" simplify "$W/f.json" -o "$W/x.json" \
    --criterion stress --min-tension-ratio 1.5
check "criterion stress: an input without such a stress" 2 "$TG" simplify "$W/f.json" \
    -o "$W/x.json" --criterion stress --min-tension-ratio 0.5
expect_in "refusal names the problem" "$W/err" "no certified strictly proper self-stress"
