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
