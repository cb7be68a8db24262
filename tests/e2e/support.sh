# support.sh: `tensegrity support` end to end (paper Sec. 6.2, a support structure for rigid
# objects), its result checked by `tensegrity check --allow-impure`.
. tests/e2e_lib.sh

S=tests/data/planes4.json
check "support" 0 "$TG" support "$S" -o "$W/s.json" -q --seed 3
check "result stable by check (another seed)" 0 "$TG" check "$W/s.json" --allow-impure -q --seed 7
# layout: nodes = 16 attachments + 2 per strut + 4 virtual; struts = real + 40 bars;
# the first 40 cables are the bars' and equal the virtual struts
if jq -e '.meta.support as $m | ($m.struts) as $ns |
        (.nodes | length) == 16 + 2 * $ns + 4 and $m.virtual_nodes == 4 and
        (.struts | length) == $ns + 40 and $m.virtual_bars == 40 and
        .cables[0:40] == .struts[$ns:$ns + 40] and
        $m.real_cables == (.cables | length) - 40 and $m.real_cables < $m.cables_before and
        ($m.objects | length) == 4 and $m.objects[1].first_node == 4 and
        $m.objects[0].virtual_node == 16 + 2 * $ns and
        .meta.simplify.fixed_kept == 40 and $m.stable' "$W/s.json" >/dev/null
then pass "member layout and meta.support"
else fail "member layout" "$(jq -c .meta.support "$W/s.json" | head -c 400)"; fi
# the planes kept their shape: distances between a plane's points as in the scene (1e-4 of
# the 3.3 m diagonal, doubled)
if jq -e --slurpfile sc "$S" '
        def d(a; b): ([range(3)] | map((a[.] - b[.]) * (a[.] - b[.])) | add | sqrt);
        . as $d | [range(4) as $i | range(4) as $a | range(4) as $b | select($a < $b) |
          (d($sc[0].objects[$i].attachments[$a]; $sc[0].objects[$i].attachments[$b]) -
           d($d.nodes[4 * $i + $a]; $d.nodes[4 * $i + $b])) | fabs] | max < 7e-4' \
        "$W/s.json" >/dev/null
then pass "objects moved as rigid bodies"
else fail "objects moved as rigid bodies" "a distance changed"; fi
# every real cable is needed: drop each one, check must say not rigid
nc=$(jq '.cables | length' "$W/s.json")
bad=0
j=40
while [ $j -lt "$nc" ]; do
    jq --argjson j $j 'del(.cables[$j])' "$W/s.json" > "$W/d.json"
    "$TG" check "$W/d.json" --allow-impure --criterion rigid -q >/dev/null 2>&1
    [ $? -eq 1 ] || bad=$((bad + 1))
    j=$((j + 1))
done
if [ $bad -eq 0 ] && [ "$nc" -gt 40 ]; then pass "every real cable indispensable ($((nc - 40)))"
else fail "every real cable indispensable" "$bad of $((nc - 40)) cables could go"; fi
# without the bars the planes fall apart: the virtual members are what holds them
jq '.meta.support.struts as $ns | .struts = .struts[0:$ns] | .cables = .cables[40:]' \
    "$W/s.json" > "$W/nobars.json"
check "without the bars: not rigid" 1 "$TG" check "$W/nobars.json" --allow-impure -q

check "same seed again" 0 "$TG" support "$S" -o "$W/s2.json" -q --seed 3
if cmp -s "$W/s.json" "$W/s2.json"; then pass "same seed, same bytes"
else fail "same seed, same bytes" "the files differ"; fi

check "support --json" 0 "$TG" support "$S" -o "$W/j.json" -q --seed 3 --json
if jq -e '.support.stable and .output != null and .simplify.cables_after > 40 and
        (.support.objects | length) == 4' "$W/out" >/dev/null
then pass "--json report"; else fail "--json report" "$(head -c 300 "$W/out")"; fi
check "summary" 0 "$TG" support "$S" -o "$W/t.json" --seed 3
expect_in "summary names the moves" "$W/out" "objects moved by up to"
expect_in "progress on stderr" "$W/err" "support: struts:"
check "-q is silent" 0 "$TG" support "$S" -o "$W/t.json" --seed 3 -q
if [ ! -s "$W/err" ]; then pass "-q: nothing on stderr"; else fail "-q" "$(head -2 "$W/err")"; fi

# no layout: an impossible strut gap is an answer (exit 1), nothing written, old file kept
cp "$W/s.json" "$W/keep.json"
check "no strut layout" 1 "$TG" support "$S" -o "$W/keep.json" --strut-gap 100 -q
expect_in "says why" "$W/out" "no chord"
if cmp -s "$W/s.json" "$W/keep.json"; then pass "old output untouched"
else fail "old output untouched" "it changed"; fi

# bad scenes and options: exit 2 with the reason
printf '{"format": "tensegrity-support", "version": 1, "objects": [{"attachments": [[0,0,0],[1,0,0]]}]}' > "$W/two.json"
check "two attachment points" 2 "$TG" support "$W/two.json" -o "$W/x.json"
expect_in "names the object" "$W/err" "object 0 (object 0): 2 attachment point(s)"
printf '{"format": "tensegrity-support", "version": 1, "objects": [{"attachments": [[0,0,0],[1,0,0],[2,0,0]]}]}' > "$W/line.json"
check "collinear attachments" 2 "$TG" support "$W/line.json" -o "$W/x.json"
expect_in "says on one line" "$W/err" "on one line"
printf '{"format": "tensegrity-support", "version": 1, "objects": [' > "$W/trunc.json"
check "truncated scene" 2 "$TG" support "$W/trunc.json" -o "$W/x.json"
check "a design file is no scene" 2 "$TG" support "$W/s.json" -o "$W/x.json"
expect_in "says not a scene" "$W/err" "not a support scene"
check "--struts 0" 2 "$TG" support "$S" -o "$W/x.json" --struts 0
check "--sphere-scale 0.5" 2 "$TG" support "$S" -o "$W/x.json" --sphere-scale 0.5
check "--strut-gap nan" 2 "$TG" support "$S" -o "$W/x.json" --strut-gap nan
check "no -o" 2 "$TG" support "$S"
if [ ! -e "$W/x.json" ]; then pass "nothing written on bad input"
else fail "nothing written on bad input" "x.json exists"; fi

# an attachment point moved 3 % of the way to its plane's centre is inside the mesh: refused;
# moved by 1e-5 of the way (rounding) it counts as on the surface
inside() {
    jq --argjson t "$1" '.objects[0] as $o |
        ([range(3) as $k | ($o.mesh.vertices | map(.[$k]) | add / length)]) as $c |
        .objects[0].attachments[0] |= [range(3) as $k | .[$k] + $t * ($c[$k] - .[$k])]' "$S"
}
inside 0.03 > "$W/in.json"
check "attachment point inside its mesh" 2 "$TG" support "$W/in.json" -o "$W/x.json" -q
expect_in "says inside" "$W/err" "inside its mesh"
inside 0.00001 > "$W/in2.json"
check "attachment point a rounding inside" 0 "$TG" support "$W/in2.json" -o "$W/in2d.json" -q --seed 3
# fab builds the real struts and cables; the objects' attachment points are anchors (no
# holes there, the wire runs to the point), the bars are not built
check "fab of a support structure (hazards: exit 1)" 1 "$TG" fab "$W/s.json" -o "$W/fab" -q
if jq -e --slurpfile d "$W/s.json" '$d[0].meta.support as $m |
        (.struts | length) == $m.struts and (.cables | length) == $m.real_cables and
        ([.cables[].ends[] | select(test("^plane [0-9] #[1-4]$"))] | length) as $a |
        (.holes | length) == 2 * $m.real_cables - $a and $a > 0 and
        ([.cables[] | select((.ends[0] | test("#")) and (.ends[1] | test("#"))) |
          (.in_situ_mm - .node_to_node_mm) | fabs] | all(. < 1e-6)) and
        ([.cables[] | select(.ends | map(test("#")) | any | not) |
          .in_situ_mm < .node_to_node_mm] | all)' "$W/fab/fabrication.json" >/dev/null
then pass "fab: real members only, anchors without holes"
else fail "fab: real members" "$(jq -c '[(.struts|length), (.cables|length), (.holes|length)]' "$W/fab/fabrication.json")"; fi
expect_in "fab: cables.csv names the anchors" "$W/fab/cables.csv" ",plane 1 #"
for f in cut-sheets.pdf labels.pdf; do
    if qpdf --check "$W/fab/$f" >/dev/null 2>&1; then pass "fab: qpdf $f"
    else fail "fab: qpdf $f" "$(qpdf --check "$W/fab/$f" 2>&1 | tail -2)"; fi
done
VAL="$(pwd)/build/npm/node_modules/gltf-validator"
if [ -d "$VAL" ]; then
    node -e '
        const v = require(process.argv[1]), fs = require("fs");
        v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[2]))).then(r =>
            console.log(r.issues.numErrors === 0 ? "PASS fab: gltf_validator" :
                "FAIL fab: gltf_validator: " + JSON.stringify(r.issues.messages.slice(0, 3))))
        .catch(e => console.log("FAIL fab: gltf_validator: " + e));' "$VAL" "$W/fab/preview.glb"
else fail "fab: gltf_validator" "npm gltf-validator not installed in build/npm (make deps)"; fi
