#!/bin/sh
# valgrind.sh BUILD_DIR: memcheck on every unit-test binary and on one end-to-end CLI run
# (gen, check and fab of a prism, with the PDFs and the preview). Fails (exit 1) on any
# memcheck error - invalid read or write, use of uninitialised memory - or on memory
# "definitely lost"; other leak kinds (libraries' one-off allocations) are reported only.
# Slow, so not part of make test: make valgrind.
here=$(cd "$(dirname "$0")/.." && pwd)
b=$(cd "$here/${1:-build}" && pwd) || exit 2
cd "$here" || exit 2
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
VG="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite"
# OpenBLAS threads only add noise under valgrind.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
bad=0
run() { # NAME CMD...
    name=$1; shift
    TG_BUILD="$b" $VG "$@" > "$W/log" 2>&1
    rc=$?
    if [ $rc = 99 ] || grep -q '^==[0-9]*== .*\(Invalid\|uninitialised\|definitely lost\)' "$W/log"; then
        echo "FAIL valgrind $name (exit $rc):"
        grep '^==' "$W/log" | head -40
        bad=$((bad + 1))
    else
        echo "ok   valgrind $name (exit $rc)"
    fi
}
for t in "$b"/tests/test_*; do
    [ -x "$t" ] || continue
    run "$(basename "$t")" "$t"
done
"$b/tensegrity" gen prism --struts 4 -o "$W/p4.json" 2> /dev/null
run "gen prism" "$b/tensegrity" gen prism --struts 4 -o "$W/p4b.json"
run "check prism" "$b/tensegrity" check "$W/p4.json" --json -q
run "fab prism" "$b/tensegrity" fab "$W/p4.json" -o "$W/fab" -q
run "fab bad template" "$b/tensegrity" fab "$W/p4.json" -o "$W/fab2" --label-template tests/bad/template/crosses_edge.json
run "check bad design" "$b/tensegrity" check tests/bad/design/duplicate_pair.json
[ -f "$W/fab/preview.glb" ] || { echo "FAIL valgrind fab prism: no output"; bad=$((bad + 1)); }
if [ $bad -eq 0 ]; then echo "valgrind: no errors, nothing definitely lost"; else echo "valgrind: $bad failed"; fi
[ $bad -eq 0 ]
