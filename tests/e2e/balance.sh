# balance.sh: `tensegrity balance` and design's balancing (its default) end to end: the
# smallest cable tension rises (as `check` and `fab` see it), the result stays rigid, bad
# input exits 2.
. tests/e2e_lib.sh

# the paper's pipeline alone: the design balancing starts from
"$TG" design examples/arch.obj -o "$W/a.json" -q --no-balance >/dev/null 2>&1
check "balance" 0 "$TG" balance "$W/a.json" -o "$W/b.json" -q
check "balanced design rigid (another seed)" 0 "$TG" check "$W/b.json" --criterion rigid -q --seed 5
"$TG" check "$W/a.json" --json -q > "$W/ca.json" 2>/dev/null
"$TG" check "$W/b.json" --json -q > "$W/cb.json" 2>/dev/null
if jq -e --slurpfile ca "$W/ca.json" --slurpfile cb "$W/cb.json" '.meta.balance as $b |
        ($b.tension_ratio_after - $cb[0].tension_ratio | fabs) < 1e-6 and
        ($b.tension_ratio_before - $ca[0].tension_ratio | fabs) < 1e-6 and
        $b.tension_ratio_after > 0.05 and $b.tension_ratio_before < 0.001 and $b.rigid and
        $b.Delta <= 0.02 * 1.7321' "$W/b.json" >/dev/null
then pass "check sees the raised ratio (meta.balance agrees)"
else fail "check sees the raised ratio" "$(jq -c .meta.balance "$W/b.json") check: $(jq -c .tension_ratio "$W/ca.json") $(jq -c .tension_ratio "$W/cb.json")"; fi
if jq -e --slurpfile a "$W/a.json" '.struts == $a[0].struts and .cables == $a[0].cables' "$W/b.json" >/dev/null
then pass "members unchanged"; else fail "members unchanged" "they differ"; fi
check "same input, same bytes" 0 "$TG" balance "$W/a.json" -o "$W/b2.json" -q
if cmp -s "$W/b.json" "$W/b2.json"; then pass "deterministic"; else fail "deterministic" "outputs differ"; fi
# fab's low_tension warnings: present before, gone after
"$TG" fab "$W/a.json" -o "$W/fa" --height 2m --force -q >/dev/null 2>&1
"$TG" fab "$W/b.json" -o "$W/fb" --height 2m --force -q >/dev/null 2>&1
na=$(grep -c low_tension "$W/fa/report.txt"); nb=$(grep -c low_tension "$W/fb/report.txt")
if [ "$na" -gt 0 ] && [ "$nb" -eq 0 ]; then pass "low_tension warnings $na -> $nb"
else fail "low_tension warnings" "$na -> $nb"; fi
expect_in "the warning points at balance" "$W/fa/report.txt" "tensegrity balance"
check "a small budget" 0 "$TG" balance "$W/a.json" -o "$W/s.json" --budget 0.004 -q --json
if jq -e '.Delta <= 0.004 * 1.7321 and .tension_ratio_after >= .tension_ratio_before' "$W/out" >/dev/null
then pass "budget respected"; else fail "budget respected" "$(head -c 300 "$W/out")"; fi

# struts kept apart: by default no pair at least 0.01 of the diagonal apart ends closer, so
# 60 mm tubes at 2.5 m (fab's tube_tube) meet no contact the unbalanced design does not have.
# Unwatched, balancing may bring struts into contact; whether it does on this design is not a
# property of the code but of the path balancing takes, which is chaotic (measured: moving
# the input's nodes by 4e-14 of the diagonal took the unwatched closest pair from 0.029 to
# 0.042 apart, against 0.033 for the tubes): its count is reported, not asserted (the watch
# itself is checked in tests/test_balance.c).
check "balance, strut distance not watched" 0 "$TG" balance "$W/a.json" -o "$W/u.json" --min-strut-distance 0 -q
"$TG" fab "$W/a.json" -o "$W/ta" --height 2.5m --force -q >/dev/null 2>&1
"$TG" fab "$W/u.json" -o "$W/tu" --height 2.5m --force -q >/dev/null 2>&1
"$TG" fab "$W/b.json" -o "$W/tb" --height 2.5m --force -q >/dev/null 2>&1
ta=$(grep -cE 'error +tube_tube' "$W/ta/report.txt"); tu=$(grep -cE 'error +tube_tube' "$W/tu/report.txt")
tb=$(grep -cE 'error +tube_tube' "$W/tb/report.txt")
if [ "$ta" -eq 0 ] && [ "$tb" -eq 0 ]; then pass "tube_tube errors: $ta unbalanced, $tb kept apart ($tu unwatched)"
else fail "tube_tube errors" "$ta unbalanced, $tb kept apart (want 0, 0; $tu unwatched)"; fi
if jq -e '.meta.balance as $b | $b.strut_distance_kept > 0 and
        $b.strut_distance_kept < $b.strut_distance_before and
        $b.strut_distance_after >= $b.strut_distance_kept * (1 - 1e-6)' "$W/b.json" >/dev/null &&
   jq -e '.meta.balance as $b | $b.strut_distance_kept == 0 and $b.strut_pairs_unwatched == 0 and
        $b.strut_distance_after > 0 and $b.strut_distance_before > 0' "$W/u.json" >/dev/null
then pass "meta.balance: strut distances before, kept, after"
else fail "meta.balance: strut distances" "$(jq -c '.meta.balance' "$W/b.json" "$W/u.json")"; fi
check "--min-strut-distance -1" 2 "$TG" balance "$W/a.json" -o "$W/x.json" --min-strut-distance -1 -q
# insertion angles, when asked: by default cables end under fab's 20 degrees (low_insertion)
check "balance, --min-insertion 20" 0 "$TG" balance "$W/a.json" -o "$W/i.json" --min-insertion 20 -q
"$TG" fab "$W/i.json" -o "$W/ti" --height 2.5m --force -q >/dev/null 2>&1
la=$(grep -cE 'error +low_insertion' "$W/ta/report.txt"); li=$(grep -cE 'error +low_insertion' "$W/ti/report.txt")
lb=$(grep -cE 'error +low_insertion' "$W/tb/report.txt")
if [ "$la" -eq 0 ] && [ "$lb" -gt 0 ] && [ "$li" -eq 0 ]; then pass "low_insertion errors: $la unbalanced, $lb unwatched, $li watched"
else fail "low_insertion errors" "$la unbalanced, $lb unwatched, $li watched (want 0, > 0, 0)"; fi
if jq -e '.meta.balance as $b | $b.insertion_kept_deg == 20 and $b.insertion_after_deg >= 20 and
        $b.insertion_before_deg >= 20' "$W/i.json" >/dev/null &&
   jq -e '.meta.balance as $b | $b.insertion_kept_deg == 0 and $b.insertion_after_deg < 20' "$W/b.json" >/dev/null
then pass "meta.balance: insertion angles before, kept, after"
else fail "meta.balance: insertion angles" "$(jq -c '.meta.balance' "$W/b.json" "$W/i.json")"; fi
check "--min-insertion 90" 2 "$TG" balance "$W/a.json" -o "$W/x.json" --min-insertion 90 -q
check "--min-insertion -1" 2 "$TG" balance "$W/a.json" -o "$W/x.json" --min-insertion -1 -q
check "design --balance-min-insertion 20" 0 "$TG" design examples/arch.obj -o "$W/di.json" --balance-min-insertion 20 -q
if jq -e --slurpfile i "$W/i.json" '.nodes == $i[0].nodes and .meta.design.parameters.balance_min_insertion == 20' "$W/di.json" >/dev/null
then pass "design --balance-min-insertion = balance --min-insertion"; else fail "design --balance-min-insertion" "nodes or parameters differ"; fi
check "--no-balance --balance-min-insertion refused" 2 "$TG" design examples/arch.obj -o "$W/x.json" --no-balance --balance-min-insertion 20 -q

check "design balances by default" 0 "$TG" design examples/arch.obj -o "$W/d.json" -q
if jq -e '.meta.balance.tension_ratio_after > 0.05 and .meta.design.parameters.balance' "$W/d.json" >/dev/null
then pass "design records meta.balance"; else fail "design records meta.balance" "$(jq -c .meta.balance "$W/d.json")"; fi
check "design's balanced result rigid" 0 "$TG" check "$W/d.json" --criterion rigid -q --seed 2
# the same nodes as balancing the unbalanced design by hand: one pipeline, not two
if jq -e --slurpfile b "$W/b.json" '.nodes == $b[0].nodes and .cables == $b[0].cables' "$W/d.json" >/dev/null
then pass "design = design --no-balance, then balance"; else fail "design = design --no-balance, then balance" "nodes or cables differ"; fi
check "design --balance is the default" 0 "$TG" design examples/arch.obj -o "$W/d2.json" --balance -q
if cmp -s "$W/d.json" "$W/d2.json"; then pass "--balance changes nothing"; else fail "--balance changes nothing" "outputs differ"; fi
if jq -e '(.meta | has("balance") | not) and (.meta.design.parameters.balance == false)' "$W/a.json" >/dev/null
then pass "--no-balance: no meta.balance, parameters.balance false"
else fail "--no-balance: no meta.balance, parameters.balance false" "$(jq -c '.meta.design.parameters.balance, (.meta | keys)' "$W/a.json")"; fi
check "--no-balance --balance refused" 2 "$TG" design examples/arch.obj -o "$W/x.json" --no-balance --balance -q
expect_in "says which options contradict" "$W/err" "--no-balance contradicts --balance"
check "--no-balance --balance-budget refused" 2 "$TG" design examples/arch.obj -o "$W/x.json" --no-balance --balance-budget 0.01 -q

# refused: not first-order rigid, bad options, missing file; nothing written
"$TG" gen prism --struts 3 -o "$W/p.json"
check "prestress-stable prism refused" 2 "$TG" balance "$W/p.json" -o "$W/x.json" -q
expect_in "says not first-order rigid" "$W/err" "not first-order rigid"
check "--budget 2" 2 "$TG" balance "$W/a.json" -o "$W/x.json" --budget 2 -q
check "--target -1" 2 "$TG" balance "$W/a.json" -o "$W/x.json" --target -1 -q
check "--budget nan" 2 "$TG" balance "$W/a.json" -o "$W/x.json" --budget nan -q
check "missing input" 2 "$TG" balance "$W/none.json" -o "$W/x.json" -q
check "design --balance-budget 3" 2 "$TG" design examples/arch.obj -o "$W/x.json" --balance-budget 3 -q
if [ ! -e "$W/x.json" ]; then pass "nothing written"; else fail "nothing written" "x.json exists"; fi
