# lib.sh: helpers for end-to-end scripts. Source it; $TG is the CLI, $W a scratch folder.
# check NAME EXPECTED_EXIT CMD...   runs CMD, prints PASS/FAIL NAME on its exit code.
# expect_in NAME FILE FRAGMENT      PASS when FILE contains FRAGMENT.
# expect_not_in NAME FILE FRAGMENT  PASS when it does not.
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
expect_not_in() {
    if grep -q -- "$3" "$2"; then echo "FAIL $1: '$3' in $2"; grep -m 3 -- "$3" "$2"; else
        echo "PASS $1"; fi
}
pass() { echo "PASS $1"; }
# box_off FILE X0 X1 Y0 Y1 Z0 Z1: a closed, outward-oriented box as an OFF mesh
box_off() {
    f=$1; shift
    printf 'OFF\n8 12 0\n%s %s %s\n%s %s %s\n%s %s %s\n%s %s %s\n%s %s %s\n%s %s %s\n%s %s %s\n%s %s %s\n' \
        "$1" "$3" "$5" "$2" "$3" "$5" "$2" "$4" "$5" "$1" "$4" "$5" \
        "$1" "$3" "$6" "$2" "$3" "$6" "$2" "$4" "$6" "$1" "$4" "$6" > "$f"
    printf '3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n' >> "$f"
}
fail() { echo "FAIL $1: $2"; }
