#!/bin/sh
# connect.sh: `tensegrity connect` end to end: the shipped examples (regression: seeds,
# struts, a valid design file that `check` reads), every input format, the documented
# messages and exit codes for bad input, no output on failure, byte-identical reruns.
. "$(dirname "$0")/../e2e_lib.sh"

# examples: pure tensegrity (n/2 struts), meta.connect present, check accepts the file
for ex in arch.obj:32 torus.off:32 hypercube.off:24 sphere.off:26; do
    f=${ex%%:*}; n=${ex##*:}
    check "connect $f" 0 "$TG" connect "examples/$f" -o "$W/$f.json" -q --ilp-solver glpk
    expect_in "connect $f seeds" "$W/$f.json" "\"seeds\":[[:space:]]*$n,"
    grep -q '"planes_violated_in_final_sample":[[:space:]]*0,' "$W/$f.json" && pass "connect $f planes met" ||
        fail "connect $f planes met" "violated planes"
    "$TG" check "$W/$f.json" -q >/dev/null 2>&1
    rc=$?
    [ $rc -eq 0 ] || [ $rc -eq 1 ] && pass "check reads $f result" || fail "check reads $f result" "exit $rc"
    ns=$(tr -d ' \n\t' < "$W/$f.json" | sed 's/.*"struts":\[\(\[[^]]*\]\(,\[[^]]*\]\)*\)\].*/\1/' | grep -o '\[' | wc -l)
    [ "$ns" -eq $((n / 2)) ] && pass "connect $f n/2 struts" || fail "connect $f n/2 struts" "$ns struts"
done

# regression: the optimal min-length objective (minus the total strut length over the
# diagonal) of each example, GLPK, seed 1, to 8 digits
for ex in arch.obj:-5.1710254 torus.off:-3.8613975 hypercube.off:-5.3026172 sphere.off:-4.2901290; do
    f=${ex%%:*}; want=${ex##*:}
    got=$(sed -n 's/.*"ilp_objective":[[:space:]]*\([-0-9.e]*\).*/\1/p' "$W/$f.json")
    [ "$(printf '%.7f' "$got")" = "$want" ] && pass "regression $f objective" ||
        fail "regression $f objective" "got $got, expected $want"
done

# the bench's 30-seed arch: with the parity rows and the LP separation the ILP still
# reaches the optimum the plain round loop of the first version found (-4.4291841, 8
# rounds, 7 s then; the likelihood alone, --cone-weight 0); a wrong cut would lose it.
# Separation rounds ran. With the default cone weight the optimum moves to the penalised
# -4.4696829 (one strut 0.059 outside its cone traded for longer ones inside).
python3 tools/gen_examples.py bench "$W" arch30 >/dev/null 2>&1
check "connect bench arch30 cone weight 1" 0 "$TG" connect "$W/arch30.off" -o "$W/a30c.json" -q
got=$(sed -n 's/.*"ilp_objective":[[:space:]]*\([-0-9.e]*\).*/\1/p' "$W/a30c.json")
[ "$(printf '%.7f' "$got")" = "-4.4696829" ] && pass "bench arch30 penalised optimum" ||
    fail "bench arch30 penalised optimum" "got $got, expected -4.4696829"
# the cone counts of meta.connect, recomputed by tests/e2e/cone_margins.py from the output
# (every kept edge is a strut or a cable): the arch (2 struts on their cones' boundary),
# and the bench's knot tube at 24 seeds, where a thin tube leaves nodes whose every strut
# points out of its cables' cone (measured: 3)
python3 tools/gen_examples.py bench "$W" knot240 >/dev/null 2>&1
check "connect knot tube at 24 seeds" 0 "$TG" connect "$W/knot240.off" --seeds 24 -o "$W/k24.json" -q
for f in a30c k24; do
    got=$(python3 tests/e2e/cone_margins.py "$W/$f.json")
    want=$(jq -r '.meta.connect | "\(.struts_outside_cone) \(.cone_bare_nodes)"' "$W/$f.json")
    if [ "${got% *}" = "${want% *}" ] && [ "${got#* }" -le "${want#* }" ]; then
        pass "$f: struts outside their cone as recomputed ($got, meta $want)"
    else fail "$f: struts outside their cone as recomputed" "recomputed $got, meta $want"; fi
done
jq -e '.meta.connect.cone_bare_nodes > 0 and .meta.connect.cone_weight == 1' "$W/k24.json" >/dev/null &&
    pass "knot tube at 24 seeds: nodes without a strut inside their cone" ||
    fail "knot tube at 24 seeds: nodes without a strut inside their cone" "$(jq -c '.meta.connect.cone_bare_nodes' "$W/k24.json")"
check "connect bench arch30" 0 "$TG" connect "$W/arch30.off" -o "$W/a30.json" -q --cone-weight 0
got=$(sed -n 's/.*"ilp_objective":[[:space:]]*\([-0-9.e]*\).*/\1/p' "$W/a30.json")
[ "$(printf '%.7f' "$got")" = "-4.4291841" ] && pass "bench arch30 optimum" ||
    fail "bench arch30 optimum" "got $got, expected -4.4291841"
expect_in "bench arch30 optimal" "$W/a30.json" '"ilp_status":[[:space:]]*"optimal"'
lr=$(sed -n 's/.*"lp_separation_rounds":[[:space:]]*\([0-9]*\).*/\1/p' "$W/a30.json")
[ "${lr:-0}" -gt 0 ] && pass "bench arch30 LP separation" ||
    fail "bench arch30 LP separation" "lp_separation_rounds ${lr:-missing}"

# --ilp-solver auto (the default) names the back-end it chose: GLPK below 400 edges
expect_in "auto by default" "$W/a30.json" '"ilp_solver":[[:space:]]*"auto"'
expect_in "auto chose glpk (232 edges)" "$W/a30.json" '"ilp_backend":[[:space:]]*"glpk"'
# --ilp-node-limit: the loop stops on the node budget (the arch needs 81 nodes), keeps the
# greedy matching, says why, and the result is the same bytes on a rerun
check "node limit" 0 "$TG" connect examples/arch.obj -o "$W/nl1.json" --ilp-node-limit 10
expect_in "node limit hit" "$W/nl1.json" '"node_limit_hit":[[:space:]]*true'
expect_in "node limit recorded" "$W/nl1.json" '"ilp_node_limit":[[:space:]]*10,'
expect_in "node limit named" "$W/err" 'the ILP stopped (--ilp-node-limit)'
"$TG" connect examples/arch.obj -o "$W/nl2.json" -q --ilp-node-limit 10
cmp -s "$W/nl1.json" "$W/nl2.json" && pass "node limit same bytes" || fail "node limit same bytes" "differ"
check "node limit off" 0 "$TG" connect examples/arch.obj -o "$W/nl3.json" -q
expect_in "no node limit hit" "$W/nl3.json" '"node_limit_hit":[[:space:]]*false'
check "negative node limit" 2 "$TG" connect examples/arch.obj -o "$W/nl4.json" --ilp-node-limit -1
expect_in "negative node limit message" "$W/err" '--ilp-node-limit >= 0'
[ ! -e "$W/nl4.json" ] && pass "negative node limit: no output" || fail "negative node limit: no output" "written"

# seeds closer than the minimal strut distance (a slab 0.01 thick, d = 0.036): exit 2, the
# diagnosis names the closest two; --json says so too
check "connect slab: close seeds -> 2" 2 "$TG" connect tests/data/slab3x2.off -o "$W/slab.json" -q --json
expect_in "connect slab: names the seeds" "$W/err" "seeds 0 (0, 0, 0) and 1 are only 0.01 apart, closer than the minimal strut distance 0.03606"
if jq -e '.feasible == false and .infeasible_stage == 2 and .close_seeds.a == 0 and .close_seeds.b == 1 and
        (.close_seeds.distance - 0.01 | fabs) < 1e-12 and .close_seeds.min_strut_distance > .close_seeds.distance' "$W/out" >/dev/null
then pass "connect slab: --json close_seeds"; else fail "connect slab: --json" "$(cat "$W/out")"; fi
[ -e "$W/slab.json" ] && fail "connect slab: nothing written" "exists" || pass "connect slab: nothing written"
check "connect slab: below the seeds' distance the diagnosis is the crossing struts" 2 "$TG" connect tests/data/slab3x2.off -o "$W/slab.json" -q --min-strut-distance 0.005
expect_in "connect slab: no close seeds blamed at 0.005" "$W/err" "minimal strut-to-strut distance makes it infeasible; try"
# --json summary on stdout, progress on stderr (silenced by -q)
check "connect --json" 0 "$TG" connect examples/torus.off -o "$W/t.json" --json --ilp-solver cbc
expect_in "json has ilp_status" "$W/out" '"ilp_status"'
expect_in "json has seconds_ilp" "$W/out" '"seconds_ilp"'
expect_in "progress on stderr" "$W/err" 'connect: prune:'
check "connect -q" 0 "$TG" connect examples/torus.off -o "$W/t.json" -q
[ ! -s "$W/err" ] && pass "-q is silent" || fail "-q is silent" "$(head -2 "$W/err")"

# same seed, same bytes (random likelihood); another seed, another result
"$TG" connect examples/hypercube.off -o "$W/r1.json" -q --likelihood random --seed 5
"$TG" connect examples/hypercube.off -o "$W/r2.json" -q --likelihood random --seed 5
"$TG" connect examples/hypercube.off -o "$W/r3.json" -q --likelihood random --seed 6
cmp -s "$W/r1.json" "$W/r2.json" && pass "same seed same bytes" || fail "same seed same bytes" "differ"
cmp -s "$W/r1.json" "$W/r3.json" && fail "other seed differs" "identical" || pass "other seed differs"

# every format: the torus as OBJ, PLY (ascii), STL (ascii) and XYZ (cloud)
awk 'NR==2{nv=$1;nf=$2} NR>2&&NR<=2+nv{print "v",$1,$2,$3} NR>2+nv{print "f",$2+1,$3+1,$4+1}' examples/torus.off > "$W/t.obj"
check "OBJ input" 0 "$TG" connect "$W/t.obj" -o "$W/o.json" -q
awk 'NR==2{nv=$1;nf=$2; print "ply\nformat ascii 1.0\nelement vertex " nv "\nproperty double x\nproperty double y\nproperty double z\nelement face " nf "\nproperty list uchar int vertex_indices\nend_header"} NR>2' examples/torus.off > "$W/t.ply"
check "PLY input" 0 "$TG" connect "$W/t.ply" -o "$W/p.json" -q
awk 'NR==2{nv=$1} NR>2&&NR<=2+nv{x[NR-3]=$1;y[NR-3]=$2;z[NR-3]=$3} NR>2+nv{printf "facet normal 0 0 0\nouter loop\n"; for(k=2;k<=4;k++) printf "vertex %s %s %s\n",x[$k],y[$k],z[$k]; printf "endloop\nendfacet\n"} BEGIN{print "solid t"} END{print "endsolid t"}' examples/torus.off > "$W/t.stl"
check "STL input (duplicates merged)" 0 "$TG" connect "$W/t.stl" -o "$W/s.json"
expect_in "STL merge reported" "$W/err" "merged 160 duplicate vertices"
grep -v '"input"' "$W/o.json" > "$W/o2"
grep -v '"input"' "$W/p.json" > "$W/p2"
cmp -s "$W/o2" "$W/p2" && pass "OBJ and PLY agree" || fail "OBJ and PLY agree" "differ"
awk 'NR==2{nv=$1} NR>2&&NR<=2+nv{print $1,$2,$3}' examples/torus.off > "$W/t.xyz"
check "XYZ cloud input" 0 "$TG" connect "$W/t.xyz" -o "$W/x.json" -q
expect_in "cloud kind" "$W/x.json" '"input_kind":[[:space:]]*"point cloud"'
check "--seeds decimates" 0 "$TG" connect examples/torus.off --seeds 24 --odd drop -o "$W/d.json"
expect_in "decimation reported" "$W/err" "decimated 32 ->"
# the stop is on the vertex count itself: the genus-0 sphere (an edge-count stop gave N + 2)
"$TG" connect examples/sphere.off --seeds 20 -o "$W/d20.json" -q 2>/dev/null
[ "$(jq '.nodes | length' "$W/d20.json")" = 20 ] && pass "--seeds 20 on the sphere: 20 seeds" ||
    fail "--seeds 20 on the sphere: 20 seeds" "$(jq '.nodes | length' "$W/d20.json")"
# edge collapse stops near the target: an odd result is decimated again, never refused
bad=""
for n in 19 20 21 22 23 24 25 26 27; do
    "$TG" connect examples/torus.off --seeds $n -o "$W/d.json" -q 2>/dev/null || bad="$bad $n"
    [ $(($(jq '.nodes | length' "$W/d.json") % 2)) -eq 0 ] || bad="$bad $n(odd)"
done
if [ -z "$bad" ]; then pass "--seeds N always gives an even count"
else fail "--seeds N always gives an even count" "failed for$bad"; fi

# a decimation that stops short (prepare.h): a plate with 4 x 4 holes (genus 16) keeps 48
# of its 200 vertices at --seeds 10, said with the genus, recorded, and used as seeds
python3 tools/gen_examples.py holed-plate 4 "$W/plate.off"
check "holed plate --seeds 10" 0 "$TG" connect "$W/plate.off" --seeds 10 -o "$W/plate.json" \
    --ilp-time-limit 5 -q
expect_in "decimation stopped short, said" "$W/err" "the decimation stopped at 48 vertices, not 10: the surface has genus 16"
if jq -e '.meta.connect.decimation_stopped_short == {"asked": 10, "genus": 16} and
        (.nodes | length) == 48 and .meta.connect.decimated_from == 200' "$W/plate.json" >/dev/null 2>&1
then pass "decimation stopped short, recorded"
else fail "decimation stopped short, recorded" "$(jq -c '.meta.connect' "$W/plate.json" 2>&1 | head -c 300)"; fi
check "torus --seeds 24: reached" 0 "$TG" connect examples/torus.off --seeds 24 --odd drop -o "$W/t24.json" -q
expect_not_in "a decimation that reaches its count says nothing" "$W/err" "stopped at"
# a mesh above the paper's sizes without --seeds is decimated to 30 seeds (prepare.h): a
# 296-vertex sphere; --seeds all keeps every vertex (refused here by --max-nodes before the ILP)
python3 tools/gen_examples.py sphere 7 "$W/big.off"
check "a 296-vertex mesh without --seeds" 0 "$TG" connect "$W/big.off" -o "$W/big.json"
expect_in "automatic seeds said" "$W/err" "296 vertices, more than 240 (the paper's largest input): decimated to 30 seeds"
[ "$(jq '.nodes | length' "$W/big.json")" = 30 ] &&
    [ "$(jq '.meta.connect.seeds_automatic' "$W/big.json")" = true ] &&
    [ "$(jq '.meta.connect.seeds_option' "$W/big.json")" = 30 ] &&
    pass "automatic seeds: 30 nodes, recorded in meta.connect" ||
    fail "automatic seeds: 30 nodes, recorded in meta.connect" "$(jq -c '[(.nodes | length), .meta.connect.seeds_option]' "$W/big.json")"
"$TG" connect "$W/big.off" --seeds 30 -o "$W/big30.json" -q 2>/dev/null
jq -c 'del(.meta.connect.seeds_automatic)' "$W/big.json" > "$W/b1"
jq -c . "$W/big30.json" > "$W/b2"
cmp -s "$W/b1" "$W/b2" && pass "automatic seeds = --seeds 30" || fail "automatic seeds = --seeds 30" "differ"
check "--seeds all keeps every vertex" 2 "$TG" connect "$W/big.off" --seeds all --max-nodes 100 -o "$W/big2.json"
expect_in "--seeds all: 296 nodes" "$W/err" "the design has 296 nodes, more than --max-nodes 100"
check "--seeds 0 keeps every vertex" 2 "$TG" connect "$W/big.off" --seeds 0 --max-nodes 100 -o "$W/big2.json"
expect_in "--seeds 0: 296 nodes" "$W/err" "the design has 296 nodes, more than --max-nodes 100"
# a point cloud is thinned by farthest-point sampling (prepare.h): --seeds N, and the same
# automatic 30 above 240 points
awk 'NR==2{nv=$1} NR>2&&NR<=2+nv{print $1,$2,$3}' "$W/big.off" > "$W/big.xyz"
check "a 296-point cloud without --seeds" 0 "$TG" connect "$W/big.xyz" -o "$W/bigc.json"
expect_in "cloud: automatic thinning said" "$W/err" "296 points, more than 240 (the paper's largest input): thinned to 30 seeds"
expect_in "cloud: thinning reported" "$W/err" "thinned 296 -> 30 points (--seeds 30, automatic)"
[ "$(jq '.nodes | length' "$W/bigc.json")" = 30 ] && [ "$(jq '.meta.connect.decimated_from' "$W/bigc.json")" = 296 ] &&
    pass "cloud: 30 nodes, meta.connect.decimated_from 296" ||
    fail "cloud: 30 nodes, meta.connect.decimated_from 296" "$(jq -c '[(.nodes | length), .meta.connect.decimated_from]' "$W/bigc.json")"
# every node is one of the cloud's points
jq -r '.nodes[] | map(tostring) | join(" ")' "$W/bigc.json" > "$W/bigc.nodes"
miss=$(awk 'NR==FNR{p[$1" "$2" "$3]=1; next} !(($1" "$2" "$3) in p){m++} END{print m+0}' "$W/big.xyz" "$W/bigc.nodes")
[ "$miss" = 0 ] && pass "cloud: the seeds are points of the cloud" || fail "cloud: the seeds are points of the cloud" "$miss not found"
check "cloud --seeds 21: 20 points (even)" 0 "$TG" connect "$W/big.xyz" --seeds 21 -o "$W/bigc21.json"
expect_in "cloud --seeds 21 reported" "$W/err" "thinned 296 -> 20 points (--seeds 21)"
check "--seeds all on a small mesh" 0 "$TG" connect examples/torus.off --seeds all -o "$W/t_all.json" -q
"$TG" connect examples/torus.off -o "$W/t_def.json" -q 2>/dev/null
cmp -s "$W/t_all.json" "$W/t_def.json" && pass "--seeds all on a small mesh: as without" ||
    fail "--seeds all on a small mesh: as without" "differ"

# bad input: message and exit 2, and no output file created or touched
echo "old" > "$W/keep.json"
printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n' > "$W/open.off"
check "open mesh, --no-repair" 2 "$TG" connect "$W/open.off" -o "$W/keep.json" --no-repair
expect_in "open mesh message" "$W/err" "the mesh is open: 3 open (boundary) edges"
# repaired by default: the hole closed, then the tetrahedron's struts are all hull edges
check "open mesh, repaired" 2 "$TG" connect "$W/open.off" -o "$W/keep.json"
expect_in "open mesh: repair said" "$W/err" "repaired: 1 holes closed (3 boundary edges, 1 triangles added)"
expect_in "open mesh: then the hull edges" "$W/err" "'no strut on a convex-hull edge' makes it infeasible"
# a bow tie (two tetrahedra sharing a vertex): non-manifold at one vertex; repairing would
# split it into two coincident seeds, so without --seeds it is refused
printf 'OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 5 6\n3 0 6 4\n3 4 6 5\n' > "$W/bowtie.off"
check "bow tie: refused" 2 "$TG" connect "$W/bowtie.off" -o "$W/keep.json"
expect_in "bow tie: says non-manifold" "$W/err" "non-manifold at 1 vertices"
check "bow tie, --no-repair: refused by connect" 2 "$TG" connect "$W/bowtie.off" -o "$W/keep.json" --no-repair
expect_in "bow tie, --no-repair: says why" "$W/err" "1 non-manifold vertices"
# two separate closed pieces: no path joins them, so no tensegrity (before any ILP)
box_off "$W/b1.off" 0 1 0 1 0 1
box_off "$W/b2.off" 3 4 0 1 0 1
awk 'FNR==NR{if(FNR>2&&FNR<=10)v1=v1 $0 "\n"; if(FNR>10)f1=f1 $0 "\n"; next}
     FNR>2&&FNR<=10{v2=v2 $0 "\n"} FNR>10{split($0,a," "); f2=f2 "3 " a[2]+8 " " a[3]+8 " " a[4]+8 "\n"}
     END{printf "OFF\n16 24 0\n%s%s%s%s", v1, v2, f1, f2}' "$W/b1.off" "$W/b2.off" > "$W/two.off"
check "two pieces: refused" 2 "$TG" connect "$W/two.off" -o "$W/keep.json"
expect_in "two pieces: says why" "$W/err" "the candidate edges fall into 2 separate pieces"
# Geomview's COFF (per-vertex colours), as in CGAL's sample data: the same structure as OFF
awk 'NR==1{print "COFF"; next} NR>2&&NR<=28{print $0, "200 100 50 255"; next} {print}' \
    examples/sphere.off > "$W/sphere_c.off"
"$TG" connect examples/sphere.off -o "$W/s_off.json" -q 2>/dev/null
check "COFF input" 0 "$TG" connect "$W/sphere_c.off" -o "$W/s_coff.json" -q
if [ "$(jq -c '[.nodes, .members]' "$W/s_off.json")" = "$(jq -c '[.nodes, .members]' "$W/s_coff.json")" ]
then pass "COFF and OFF give the same structure"
else fail "COFF and OFF give the same structure" "differ"; fi
printf 'OFF\n5 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0.8\n3 0 2 1\n3 0 3 2\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n' > "$W/odd.off"
check "odd seeds" 2 "$TG" connect "$W/odd.off" -o "$W/keep.json"
expect_in "odd message" "$W/err" "5 seeds: a pure tensegrity needs an even number"
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > "$W/tet.off"
check "infeasible" 2 "$TG" connect "$W/tet.off" -o "$W/keep.json"
expect_in "infeasible says why" "$W/err" "no strut on a convex-hull edge' makes it infeasible"
expect_in "infeasible names the seeds" "$W/err" "4 seeds (e.g. seed 0 at (0, 0, 0)) have no edge inside the mesh other than hull edges"
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n' > "$W/trunc.off"
check "truncated OFF" 2 "$TG" connect "$W/trunc.off" -o "$W/keep.json"
expect_in "truncated message" "$W/err" "trunc.off:2: counts larger than the file can hold (truncated"
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n' > "$W/trunc2.off"
check "truncated OFF faces" 2 "$TG" connect "$W/trunc2.off" -o "$W/keep.json"
expect_in "truncated faces message" "$W/err" "trunc2.off:7: truncated: face 0 of 1 missing"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > "$W/idx.obj"
check "OBJ bad index" 2 "$TG" connect "$W/idx.obj" -o "$W/keep.json"
expect_in "OBJ bad index message" "$W/err" "idx.obj:4: face vertex index 7 out of range"
: > "$W/empty.stl"
check "empty file" 2 "$TG" connect "$W/empty.stl" -o "$W/keep.json"
expect_in "empty message" "$W/err" "empty file"
check "missing file" 2 "$TG" connect "$W/none.off" -o "$W/keep.json"
check "unknown option" 2 "$TG" connect examples/torus.off -o "$W/keep.json" --bogus
check "bad likelihood" 2 "$TG" connect examples/torus.off -o "$W/keep.json" --likelihood long
check "bad symmetry" 2 "$TG" connect examples/torus.off -o "$W/keep.json" --symmetry rotate:z:1
check "asymmetric input" 2 "$TG" connect examples/arch.obj -o "$W/keep.json" --symmetry rotate:z:3
expect_in "asymmetric message" "$W/err" "not symmetric"
check "no output option" 2 "$TG" connect examples/torus.off
# the density cap: 21 candidate edges per node at 4 hops -> 3 hops, said and recorded; an
# explicit --hops is kept
check "density cap" 0 "$TG" connect tests/data/cube_sphere56.off -o "$W/cap.json"
expect_in "density cap: warned" "$W/err" "1194 candidate edges at 4 hops, more than 16 per node: the graph of 3 hops (828 edges) was used"
ok=$(python3 -c "import json; c=json.load(open('$W/cap.json'))['meta']['connect']; print(c['hops'] == 3 and c['edges_after_pruning'] == 828 and c['hops_density_cap'] == {'hops_requested': 4, 'max_edges_per_node': 16, 'edges_at_requested_hops': 1194})")
[ "$ok" = True ] && pass "density cap: meta" || fail "density cap: meta" "$ok"
check "density cap: --hops 4 kept" 0 "$TG" connect tests/data/cube_sphere56.off -o "$W/cap4.json" --hops 4
ok=$(python3 -c "import json; c=json.load(open('$W/cap4.json'))['meta']['connect']; print(c['hops'] == 4 and c['edges_after_pruning'] == 1194 and 'hops_density_cap' not in c)")
[ "$ok" = True ] && pass "density cap: --hops 4 meta" || fail "density cap: --hops 4 meta" "$ok"
check "density cap: --hops 3 reproduces it" 0 "$TG" connect tests/data/cube_sphere56.off -o "$W/cap3.json" --hops 3
ok=$(python3 -c "import json; a=json.load(open('$W/cap.json')); b=json.load(open('$W/cap3.json')); print(a['struts'] == b['struts'] and a['cables'] == b['cables'])")
[ "$ok" = True ] && pass "density cap: same structure at --hops 3" || fail "density cap: same structure at --hops 3" "$ok"
check "density cap: negative -> 2" 2 "$TG" connect tests/data/cube_sphere56.off -o "$W/capx.json" --max-edges-per-node -1
[ "$(cat "$W/keep.json")" = "old" ] && pass "failures leave the output untouched" ||
    fail "failures leave the output untouched" "changed"
ls "$W" | grep -q '\.tmp' && fail "no temporary left" "$(ls "$W")" || pass "no temporary left"
