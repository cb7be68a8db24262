# formfind.sh: `tensegrity formfind` end to end (issue 3), checked by `tensegrity check`.
. tests/e2e_lib.sh

# Everything but the two measured times ("seconds", "lp_seconds"), byte for byte.
untimed() { grep -v '"seconds":\|"lp_seconds":' "$1"; }
# The nodes block as written (one node per line, shortest round-trip digits).
nodes_of() { sed -n '/"nodes": \[/,/^  \]/p' "$1"; }

# Over-braced random structures (kNN cables, random strut matching), unstable at first.
for n in 30 84; do
    "$TG" gen random --nodes $n --knn 8 --seed 1 -o "$W/r$n.json"
    check "random $n starts unstable" 1 "$TG" check "$W/r$n.json" --criterion rigid -q
    check "random $n form-finds" 0 "$TG" formfind "$W/r$n.json" -o "$W/f$n.json" -q --json
    check "random $n result first-order rigid by check" 0 "$TG" check "$W/f$n.json" --criterion rigid -q --seed 5
    if jq -e '.meta.formfind | .stable and .iterations > 0 and .delta <= 0.2 and .Delta <= 0.2
              and .Delta_before_affine <= 0.2 and .lp_solves >= .iterations' "$W/f$n.json" >/dev/null
    then pass "random $n delta and Delta within the tolerance"
    else fail "random $n delta and Delta within the tolerance" "$(jq -c .meta.formfind "$W/f$n.json")"; fi
done

# The classic prism with the second diagonals, at a wrong twist.
"$TG" gen prism --struts 3 --twist 120 | jq '.cables += [[0,4],[1,5],[2,3]]' > "$W/p.json"
check "braced prism starts unstable" 1 "$TG" check "$W/p.json" --criterion rigid -q
check "braced prism form-finds" 0 "$TG" formfind "$W/p.json" -o "$W/pf.json" -q
check "braced prism result rigid" 0 "$TG" check "$W/pf.json" --criterion rigid -q

# Already stable input: 0 iterations, the nodes as they were to the last digit.
check "stable input accepted" 0 "$TG" formfind "$W/f30.json" -o "$W/again.json" -q --seed 9
if jq -e '.meta.formfind.iterations == 0' "$W/again.json" >/dev/null &&
    nodes_of "$W/f30.json" > "$W/n1" && nodes_of "$W/again.json" > "$W/n2" &&
    [ -s "$W/n1" ] && cmp -s "$W/n1" "$W/n2"
then pass "stable input: 0 iterations, nodes unchanged"
else fail "stable input: 0 iterations, nodes unchanged" "$(jq -c .meta.formfind "$W/again.json")"; fi

# A tolerance too small: exit 1, says how far it got, writes nothing...
check "tolerance too small fails" 1 "$TG" formfind "$W/r30.json" -o "$W/small.json" --tolerance 0.01 -q
expect_in "failure says how far it got" "$W/err" "after [0-9]* iteration(s) the max node displacement reached 0.00"
if [ -e "$W/small.json" ]; then fail "nothing written on failure" "$W/small.json exists"
else pass "nothing written on failure"; fi
# ... unless --keep-failed, which marks the shape.
check "keep-failed exits 1" 1 "$TG" formfind "$W/r30.json" -o "$W/small.json" --tolerance 0.01 -q --keep-failed
if jq -e '.meta.formfind.stable == false and .meta.formfind.reason == "tolerance"' "$W/small.json" >/dev/null
then pass "keep-failed writes stable = false"
else fail "keep-failed writes stable = false" "no such file or meta"; fi

# Seeds: same seed, same bytes (but for the measured times); another seed, also stable.
"$TG" formfind "$W/r30.json" -o "$W/s1.json" -q --seed 1 >/dev/null 2>&1
"$TG" formfind "$W/r30.json" -o "$W/s2.json" -q --seed 7 >/dev/null 2>&1
untimed "$W/f30.json" > "$W/u1"; untimed "$W/s1.json" > "$W/u2"
if cmp -s "$W/u1" "$W/u2" && [ "$(wc -l < "$W/u1")" -gt 40 ]; then pass "same seed, same bytes"
else fail "same seed, same bytes" "outputs differ"; fi
check "another seed stable" 0 "$TG" check "$W/s2.json" --criterion rigid -q
if cmp -s "$W/s1.json" "$W/s2.json"; then fail "another seed, another path" "identical"
else pass "another seed, another path"; fi

# The affine correction never increases delta (compare with --no-affine).
"$TG" formfind "$W/r30.json" -o "$W/na.json" -q --no-affine >/dev/null 2>&1
if jq -n --slurpfile a "$W/f30.json" --slurpfile b "$W/na.json" -e \
    '$a[0].meta.formfind.delta <= $b[0].meta.formfind.delta and
     ($b[0].meta.formfind.affine_applied | not)' >/dev/null
then pass "affine correction does not increase delta"
else fail "affine correction does not increase delta" "$(jq -c '.meta.formfind.delta' "$W/f30.json" "$W/na.json")"; fi

# Too few members: refused at once by the count check.
"$TG" gen prism --struts 3 --twist 110 -o "$W/prism.json"
check "classic prism refused" 1 "$TG" formfind "$W/prism.json" -o "$W/px.json" --json
expect_in "count check message" "$W/out" "at least 3n-5 = 13"
expect_in "count check ran no LP" "$W/out" '"lp_solves":	0'

# Invalid input and options: exit 2.
check "missing input file" 2 "$TG" formfind "$W/none.json" -o "$W/x.json"
check "negative step" 2 "$TG" formfind "$W/r30.json" -o "$W/x.json" --step -1
check "no output given" 2 "$TG" formfind "$W/r30.json"
check "unknown option" 2 "$TG" formfind "$W/r30.json" -o "$W/x.json" --bogus

# The two lanes (formfind.h): --threads 1 solves the same LPs on one thread: the same bytes
# (meta's two measured times aside); design likewise. --threads outside 1..2: exit 2.
check "random 30 on one thread" 0 "$TG" formfind "$W/r30.json" -o "$W/t1.json" -q --json --threads 1
if [ "$(untimed "$W/t1.json")" = "$(untimed "$W/f30.json")" ]; then pass "--threads 1: the same bytes"
else fail "--threads 1: the same bytes" "$(jq -c '.meta.formfind | [.iterations, .lp_iterations]' "$W/t1.json" "$W/f30.json")"; fi
"$TG" design examples/hypercube.off -o "$W/d2.json" -q --no-balance >/dev/null 2>&1
check "design --threads 1" 0 "$TG" design examples/hypercube.off -o "$W/d1.json" -q --no-balance --threads 1
if jq -e --slurpfile a "$W/d2.json" '.nodes == $a[0].nodes and .cables == $a[0].cables' "$W/d1.json" >/dev/null
then pass "design --threads 1: the same design"; else fail "design --threads 1: the same design" "nodes or cables differ"; fi
check "--threads 3" 2 "$TG" formfind "$W/r30.json" -o "$W/x.json" --threads 3
expect_in "--threads 3 named" "$W/err" "formfind: --threads must be 1 or 2"
check "design --threads 0" 2 "$TG" design examples/hypercube.off -o "$W/x.json" -q --threads 0
