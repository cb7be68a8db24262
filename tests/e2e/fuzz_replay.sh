# fuzz_replay.sh: every fuzz harness (tests/fuzz/fuzz_NAME.c), built without libFuzzer as
# $TG_BUILD/tests/replay_NAME, replays its seed corpus and every crash ever found
# (tests/fuzz/crashes/NAME/), so a fixed finding stays fixed. A new harness is picked up
# with no change here: add tests/fuzz/fuzz_NAME.c and tests/fuzz/corpus/NAME/.
. tests/e2e_lib.sh
for src in tests/fuzz/fuzz_*.c; do
    n=$(basename "$src" .c)
    n=${n#fuzz_}
    bin="${TG_BUILD:-build}/tests/replay_$n"
    if [ ! -x "$bin" ]; then fail "replay $n" "no $bin (make build-all)"; continue; fi
    if [ -z "$(ls tests/fuzz/corpus/"$n" 2>/dev/null)" ]; then
        fail "replay $n" "empty or missing seed corpus tests/fuzz/corpus/$n/"; continue
    fi
    "$bin" "$n" "tests/fuzz/corpus/$n" "tests/fuzz/crashes/$n" > "$W/out" 2> "$W/err"
    rc=$?
    if [ $rc -eq 0 ] && grep -q "^PASS replay $n" "$W/out"; then
        cat "$W/out"
    else
        fail "replay $n" "exit $rc"; tail -20 "$W/err"
    fi
done
