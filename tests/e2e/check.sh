# check.sh: `tensegrity gen` and `tensegrity check` end to end.
. tests/e2e_lib.sh
check "gen prism" 0 "$TG" gen prism --struts 4 -o "$W/p4.json"
check "check stable prism (prestress criterion)" 0 "$TG" check "$W/p4.json" -q
check "check stable prism (rigid criterion) says no" 1 "$TG" check "$W/p4.json" --criterion rigid -q
check "check stable prism (super criterion)" 0 "$TG" check "$W/p4.json" --criterion super -q
"$TG" check "$W/p4.json" --json -q > "$W/j.json"
for key in '"rigid":' '"rigid_rw":' '"stability_class":	"super-stable"' '"pure":	true' '"n_nodes":	8' \
    '"n_struts":	4' '"n_cables":	12' '"rigidity_rank":' '"expected_rank":	18' '"proper_stress":	true' \
    '"prestress_stable":	true' '"super_stable":	true' '"flex_norm":' '"lp_value":' '"stress":'; do
    expect_in "check --json has $key" "$W/j.json" "$key"
done
check "gen twisted-off prism" 0 "$TG" gen prism --struts 4 --twist 130 -o "$W/bad.json"
check "check off-twist prism is unstable" 1 "$TG" check "$W/bad.json"
expect_in "off-twist prism class" "$W/out" "stability class: unstable"
check "gen icosahedron" 0 "$TG" gen icosahedron --strut-length 2 -o "$W/ico.json"
check "check icosahedron" 0 "$TG" check "$W/ico.json" -q
# same seed, same bytes
"$TG" gen random --nodes 20 --knn 6 --seed 9 -o "$W/r1.json"
"$TG" gen random --nodes 20 --knn 6 --seed 9 -o "$W/r2.json"
if cmp -s "$W/r1.json" "$W/r2.json"; then pass "gen random reproducible"; else fail "gen random reproducible" "differs"; fi
"$TG" gen prism --struts 3 --perturb 0.01 --seed 4 -o "$W/q1.json"
"$TG" gen prism --struts 3 --perturb 0.01 --seed 5 -o "$W/q2.json"
if cmp -s "$W/q1.json" "$W/q2.json"; then fail "perturb depends on seed" "same"; else pass "perturb depends on seed"; fi
# invalid input: exit 2 and a message naming the problem
printf '{"format": "tensegrity-design", "version": 1, "nodes": [[0,0,0],[1,0,0]], "struts": [[0,5]]}' > "$W/oob.json"
check "index out of range -> 2" 2 "$TG" check "$W/oob.json"
expect_in "index out of range message" "$W/err" "strut 0: node index out of range"
printf 'not json' > "$W/nj.json"
check "not JSON -> 2" 2 "$TG" check "$W/nj.json"
expect_in "not JSON message" "$W/err" "not valid JSON"
check "missing file -> 2" 2 "$TG" check "$W/none.json"
expect_in "missing file message" "$W/err" "cannot open"
check "unknown option -> 2" 2 "$TG" check "$W/p4.json" --bogus
check "bad criterion -> 2" 2 "$TG" check "$W/p4.json" --criterion foo
check "gen bad struts -> 2" 2 "$TG" gen prism --struts 2
check "unknown command -> 2" 2 "$TG" frobnicate
# impure structures need --allow-impure
printf '{"format": "tensegrity-design", "version": 1, "nodes": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "struts": [[0,1],[1,2],[2,3]], "cables": [[0,3],[0,2],[1,3]]}' > "$W/imp.json"
check "impure refused" 2 "$TG" check "$W/imp.json"
expect_in "impure message" "$W/err" "two struts"
check "impure allowed" 1 "$TG" check "$W/imp.json" --allow-impure -q
