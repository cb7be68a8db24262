#!/bin/sh
# run.sh BUILD_DIR...: run every unit-test binary and end-to-end script against each build
# folder and print one closing line: "tests: N passed, N failed".
# Each cmocka test counts once; each end-to-end check counts once. A binary that crashes
# counts its unfinished tests (at least one) as failed.
here=$(cd "$(dirname "$0")/.." && pwd)
pass=0
fail=0
log=$(mktemp)
for b in "$@"; do
    bdir=$(cd "$here/$b" 2>/dev/null && pwd) || { echo "run.sh: no build folder $b" >&2; exit 2; }
    for t in "$bdir"/tests/test_*; do
        [ -x "$t" ] || continue
        name=$(basename "$t")
        (cd "$here" && TG_BUILD="$bdir" "$t") > "$log" 2>&1
        rc=$?
        run=$(grep -c '^\[ RUN      \]' "$log")
        ok=$(grep -c '^\[       OK \]' "$log")
        bad=$((run - ok))
        [ $rc -ne 0 ] && [ $bad -eq 0 ] && bad=1
        pass=$((pass + ok))
        fail=$((fail + bad))
        if [ $bad -ne 0 ]; then
            echo "FAIL $b/$name ($bad failed, exit $rc):"
            grep -v '^\[       OK \]\|^\[ RUN      \]' "$log" | tail -40
        else
            echo "ok   $b/$name ($ok)"
        fi
    done
    for e in "$here"/tests/e2e/*.sh; do
        [ -f "$e" ] || continue
        name=$(basename "$e")
        (cd "$here" && TG_BUILD="$bdir" sh "$e") > "$log" 2>&1
        rc=$?
        ok=$(grep -c '^PASS ' "$log")
        bad=$(grep -c '^FAIL ' "$log")
        [ $rc -ne 0 ] && [ $bad -eq 0 ] && bad=1
        pass=$((pass + ok))
        fail=$((fail + bad))
        if [ $bad -ne 0 ]; then
            echo "FAIL $b/e2e/$name ($bad failed, exit $rc):"
            grep -v '^PASS ' "$log" | tail -40
        else
            echo "ok   $b/e2e/$name ($ok)"
        fi
    done
done
rm -f "$log"
echo "tests: $pass passed, $fail failed"
[ $fail -eq 0 ]
