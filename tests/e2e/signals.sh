# signals.sh: SIGINT/SIGTERM during a long stage stop it cleanly: exit 130, a message,
# and no output file created or touched.
. tests/e2e_lib.sh
"$TG" gen random --nodes 1000 --knn 12 --seed 3 -o "$W/big.json"
for sig in INT TERM; do
    "$TG" check "$W/big.json" -q > "$W/out" 2> "$W/err" &
    pid=$!
    sleep 1.5
    kill -$sig $pid
    wait $pid
    rc=$?
    if [ $rc -eq 130 ]; then pass "SIG$sig during check -> 130"; else fail "SIG$sig during check -> 130" "exit $rc"; fi
    expect_in "SIG$sig message" "$W/err" "stopped by a signal"
done
# a long design (a tolerance that keeps revision busy): the previous output stays as it was
printf 'old output\n' > "$W/design.json"
"$TG" design examples/sphere.off -o "$W/design.json" --tolerance 0.05 -q > "$W/out" 2> "$W/err" &
pid=$!
sleep 2
kill -INT $pid
wait $pid
rc=$?
if [ $rc -eq 130 ]; then pass "SIGINT during design -> 130"; else fail "SIGINT during design -> 130" "exit $rc"; fi
expect_in "SIGINT design message" "$W/err" "stopped by a signal"
if [ "$(cat "$W/design.json")" = "old output" ]; then pass "SIGINT design: old output untouched"; else fail "SIGINT design: old output untouched" "changed"; fi
left=$(ls "$W" | grep -c 'design.json.tmp') || true
[ "$left" = 0 ] && pass "SIGINT design: no temporary left" || fail "SIGINT design: no temporary left" "$left"
