# revision.sh: connectivity revision (paper Sec. 5.3, issue 5) rescues a strut choice that
# cannot form-find. tests/data/revision_cloud12.xyz is 12 random points in a flat box
# 1 x 1 x 0.3 (Python: random.seed(4012); x, y, 0.3 z from random.random(), "%.6f").
# Found by a sweep: clouds of 12/16/20 points, box height 1 or 0.3, 8 point seeds, --knn
# 6/8, --tolerance 0.02/0.05/0.1, --max-revisions 6 (265 runs; knn 6 never connects). Of
# the 121 knn-8 runs, 41 failed on macro iteration 0 and 13 of those were rescued; this one
# has 12 points and is rescued after one revision at 0.02 and 0.05. With --knn 8 the min-length
# ILP's first choice needs Delta 0.057 of the diagonal to become rigid; the choice after
# one revision is rigid after 2 steps (Delta 0.003). At --tolerance 0.02 the first fails
# and the second passes, with a wide margin on both sides.
. tests/e2e_lib.sh

IN=tests/data/revision_cloud12.xyz
OPTS="--knn 8 --tolerance 0.02 --seed 1"
check "design with revision" 0 "$TG" design $IN -o "$W/r.json" $OPTS -q
if jq -e '.meta.design.stable == true and .meta.design.revisions >= 1 and
        (.meta.design.revision_cover_sizes | length) == .meta.design.revisions' \
        "$W/r.json" >/dev/null 2>&1
then pass "revisions >= 1 recorded"
else fail "revisions >= 1 recorded" "$(jq -c '.meta.design' "$W/r.json" 2>&1 | head -c 300)"; fi
check "revised design rigid by check" 0 "$TG" check "$W/r.json" --criterion rigid -q
# the revised strut ILP starts from the planes of the solve before it (connect.h,
# warm_planes): every one of them is taken, and it needs fewer rounds than connect alone
"$TG" connect $IN -o "$W/c0.json" --knn 8 --seed 1 -q
if jq -e --slurpfile c "$W/c0.json" '.meta.connect.planes_warm > 0 and
        .meta.connect.planes_warm <= .meta.connect.planes_used and
        .meta.connect.rounds < $c[0].meta.connect.rounds' "$W/r.json" >/dev/null 2>&1
then pass "revision: the ILP starts from the earlier planes"
else fail "revision: the ILP starts from the earlier planes" "$(jq -c '.meta.connect | {planes_used, planes_warm, rounds}' "$W/r.json" 2>&1)"; fi
# without revision the same input has no stable design: revision did the rescue
check "no revision: no stable design" 1 "$TG" design $IN -o "$W/n.json" $OPTS -q --max-revisions 0
if [ ! -e "$W/n.json" ]; then pass "no output without a stable design"
else fail "no output without a stable design" "$W/n.json written"; fi
# the rescued strut choice differs from the first one
"$TG" connect $IN -o "$W/c.json" --knn 8 --seed 1 -q
if [ "$(jq -c '.struts | sort' "$W/c.json")" != "$(jq -c '.struts | sort' "$W/r.json")" ]
then pass "strut choice revised"
else fail "strut choice revised" "same struts as connect"; fi
# --revision-order flex: the dummies on the cables a sparse flex of the failed choice
# slackens go first; here that prefix already fails, so T_R is much smaller than the
# random order's (16 against 49 of 50 cables when written) and revision still rescues
check "flex-first order rescues" 0 "$TG" design $IN -o "$W/f.json" $OPTS -q --revision-order flex
rnd=$(jq '.meta.design.revision_cover_sizes[0]' "$W/r.json")
flx=$(jq '.meta.design.revision_cover_sizes[0]' "$W/f.json")
if [ -n "$flx" ] && [ "$flx" != null ] && [ "$flx" -lt "$rnd" ] &&
    jq -e '.meta.design.revisions >= 1 and .meta.design.parameters.revision_order == "flex"' \
        "$W/f.json" >/dev/null
then pass "flex-first T_R smaller ($flx < $rnd)"
else fail "flex-first T_R smaller" "flex $flx, random $rnd"; fi
check "flex-first design rigid by check" 0 "$TG" check "$W/f.json" --criterion rigid -q
check "bad --revision-order" 2 "$TG" design $IN -o "$W/b.json" --knn 8 --revision-order sideways -q
