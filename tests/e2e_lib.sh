# lib.sh: helpers for end-to-end scripts. Source it; $TG is the CLI, $W a scratch folder.
# check NAME EXPECTED_EXIT CMD...   runs CMD, prints PASS/FAIL NAME on its exit code.
# expect_in NAME FILE FRAGMENT      PASS when FILE contains FRAGMENT.
TG="${TG_BUILD:-build}/tensegrity"
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
check() {
    name=$1; want=$2; shift 2
    "$@" >"$W/out" 2>"$W/err"
    got=$?
    if [ "$got" = "$want" ]; then echo "PASS $name"; else
        echo "FAIL $name (exit $got, expected $want): $*"; tail -5 "$W/err"; fi
}
expect_in() {
    if grep -q -- "$3" "$2"; then echo "PASS $1"; else
        echo "FAIL $1: '$3' not in $2"; head -5 "$2"; fi
}
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
