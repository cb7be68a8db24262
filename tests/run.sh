#!/bin/sh
# run.sh BUILD_DIR...: run every unit-test binary and end-to-end script against each build
# folder and print one closing line: "tests: N passed, N failed".
# Each cmocka test counts once; each end-to-end check counts once. A binary that crashes
# counts its unfinished tests (at least one) as failed.
# The runs are independent (each test makes its own temporary folder), so they run
# TEST_JOBS at a time (default: the number of processors): one line per run as it ends
# (its count and seconds), then the output of every failed run, in the listing's order,
# then the closing line.
here=$(cd "$(dirname "$0")/.." && pwd)

# run.sh --one W I: run job I of the listing in W (the worker of the parallel run)
if [ "${1:-}" = --one ]; then
    W=$2
    i=$3
    read -r kind b bdir path < "$W/job.$i"
    name=$(basename "$path")
    log="$W/log.$i"
    t0=$(date +%s)
    if [ "$kind" = unit ]; then
        (cd "$here" && TG_BUILD="$bdir" "$path") > "$log" 2>&1
        rc=$?
        run=$(grep -c '^\[ RUN      \]' "$log")
        ok=$(grep -c '^\[       OK \]' "$log")
        bad=$((run - ok))
        label="$b/$name"
        noise='^\[       OK \]\|^\[ RUN      \]'
    else
        (cd "$here" && TG_BUILD="$bdir" sh "$path") > "$log" 2>&1
        rc=$?
        ok=$(grep -c '^PASS ' "$log")
        bad=$(grep -c '^FAIL ' "$log")
        label="$b/e2e/$name"
        noise='^PASS '
    fi
    [ $rc -ne 0 ] && [ $bad -eq 0 ] && bad=1
    secs=$(($(date +%s) - t0))
    if [ $bad -ne 0 ]; then
        { echo "FAIL $label ($bad failed, exit $rc):"; grep -v "$noise" "$log" | tail -40; } > "$W/fail.$i"
        echo "FAIL $label ($bad failed, exit $rc, $secs s)"
    else
        echo "ok   $label ($ok, $secs s)"
    fi
    echo "$ok $bad" > "$W/count.$i"
    exit 0
fi

W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
n=0
# The listing: each test of the first build, then of the next, ... interleaved by test, so
# that the slow sanitizer runs spread over the whole run instead of queueing at its end.
for b in "$@"; do
    cd "$here/$b" 2>/dev/null || { echo "run.sh: no build folder $b" >&2; exit 2; }
done
for t in "$here/$1"/tests/test_* "$here"/tests/e2e/*.sh; do
    case $t in */tests/test_*) [ -x "$t" ] || continue ;; *) [ -f "$t" ] || continue ;; esac
    for b in "$@"; do
        bdir=$(cd "$here/$b" && pwd)
        case $t in
        */tests/e2e/*) kind=e2e path=$t ;;
        *) kind=unit path="$bdir/tests/$(basename "$t")" ;;
        esac
        [ $kind = e2e ] || [ -x "$path" ] || continue
        n=$((n + 1))
        echo "$kind $b $bdir $path" > "$W/job.$n"
        echo $n >> "$W/list"
    done
done
jobs=${TEST_JOBS:-$(nproc 2>/dev/null || echo 1)}
[ -f "$W/list" ] && xargs -P "$jobs" -I{} sh "$here/tests/run.sh" --one "$W" {} < "$W/list"
pass=0
fail=0
i=1
while [ $i -le $n ]; do
    if [ -f "$W/count.$i" ]; then
        read -r ok bad < "$W/count.$i"
    else
        ok=0 bad=1
        echo "FAIL $(cat "$W/job.$i"): no result"
    fi
    pass=$((pass + ok))
    fail=$((fail + bad))
    [ -f "$W/fail.$i" ] && cat "$W/fail.$i"
    i=$((i + 1))
done
echo "tests: $pass passed, $fail failed"
[ $fail -eq 0 ]
