# determinism.sh: same input and seed, same bytes. `check --json` twice (timings removed:
# they are measurements, not results), `fab` twice on a perturbed design, every output
# file compared (the perturbed prism is not certified stable: --force), and `design` twice
# on a mesh (random strut likelihoods, form-finding that moves nodes) and on a point cloud:
# the design file keeps no timings, so it must be identical byte for byte.
. tests/e2e_lib.sh
"$TG" gen prism --struts 5 --perturb 0.002 --seed 8 -o "$W/p.json" 2> /dev/null
"$TG" gen random --nodes 40 --knn 7 --seed 4 -o "$W/r.json" 2> /dev/null
for d in p r; do
    for k in 1 2; do
        "$TG" check "$W/$d.json" --json --seed 5 -q 2> /dev/null | grep -v '_seconds"' > "$W/$d.check$k"
    done
    if [ -s "$W/$d.check1" ] && grep -q '"lp_value"' "$W/$d.check1" && cmp -s "$W/$d.check1" "$W/$d.check2"; then
        pass "check --json twice, same seed, same bytes ($d)"
    else
        fail "check --json twice, same seed, same bytes ($d)" "$(diff "$W/$d.check1" "$W/$d.check2" | head -3)"
    fi
done
"$TG" fab "$W/p.json" -o "$W/f1" -q --seed 3 --force > /dev/null 2>&1
"$TG" fab "$W/p.json" -o "$W/f2" -q --seed 3 --force > /dev/null 2>&1
n=$(ls "$W/f1" | wc -l)
differ=""
for f in "$W"/f1/*; do cmp -s "$f" "$W/f2/$(basename "$f")" || differ="$differ $(basename "$f")"; done
[ "$(ls "$W/f2" | wc -l)" = "$n" ] || differ="$differ (file count)"
if [ "$n" -ge 9 ] && [ -z "$differ" ]; then pass "fab twice: all $n output files identical"; else
    fail "fab twice: all output files identical" "$n files; differ:$differ"; fi
for run in "torus.off --seed 5 --likelihood random" "sphere.off --cloud --seed 3"; do
    set -- $run
    ex=$1; shift
    "$TG" design "examples/$ex" -o "$W/design1.json" -q "$@" > /dev/null 2>&1
    rc1=$?
    "$TG" design "examples/$ex" -o "$W/design2.json" -q "$@" > /dev/null 2>&1
    rc2=$?
    if [ $rc1 = 0 ] && [ $rc2 = 0 ] && [ -s "$W/design1.json" ] && cmp -s "$W/design1.json" "$W/design2.json"; then
        pass "design $ex $* twice: identical design files"
    else
        fail "design $ex $* twice: identical design files" "exit $rc1/$rc2; $(cmp "$W/design1.json" "$W/design2.json" 2>&1 | head -1)"
    fi
    rm -f "$W/design1.json" "$W/design2.json"
done
# every command that writes a design file leaves the measured times out of it
"$TG" gen bridge --panels 4 -o "$W/br.json"
"$TG" gen random --nodes 24 --knn 8 --seed 2 -o "$W/r24.json"
"$TG" formfind "$W/r24.json" -o "$W/f1.json" -q > /dev/null 2>&1
"$TG" formfind "$W/r24.json" -o "$W/f2.json" -q > /dev/null 2>&1
for run in "truss $W/br.json" "simplify $W/f1.json"; do
    set -- $run
    "$TG" "$@" -o "$W/o1.json" -q > /dev/null 2>&1
    "$TG" "$@" -o "$W/o2.json" -q > /dev/null 2>&1
    if [ -s "$W/o1.json" ] && cmp -s "$W/o1.json" "$W/o2.json" && ! grep -q '"seconds"' "$W/o1.json"; then
        pass "$1 twice: identical files, no timings"
    else
        fail "$1 twice: identical files, no timings" "$(cmp "$W/o1.json" "$W/o2.json" 2>&1 | head -1)"
    fi
done
if cmp -s "$W/f1.json" "$W/f2.json" && ! grep -q 'seconds"' "$W/f1.json"; then
    pass "formfind twice: identical files, no timings"
else fail "formfind twice: identical files, no timings" "they differ or keep timings"; fi
