# nothing_lost.sh: a failed or killed run leaves the previous output intact (byte for byte),
# no partial file, and no temporary behind when the process could clean up.
# Tests run as root, where chmod does not stop writes: write failures are forced with
# `ulimit -f` (with SIGXFSZ ignored, write() fails with EFBIG part-way through a file; with
# SIGXFSZ at its default the kernel kills the process mid-file, like SIGKILL), with a
# parent path that is a regular file, and with a folder in /proc.
. tests/e2e_lib.sh
P=tests/bad/ok/prism3.json
"$TG" fab "$P" -o "$W/fab" -q --pretension 1500 > /dev/null 2>&1
cp -R "$W/fab" "$W/keep"
"$TG" gen random --nodes 400 --knn 8 --seed 2 -o "$W/d.json" 2> /dev/null
cp "$W/d.json" "$W/d.keep"
same_dir() { diff -r "$W/keep" "$W/fab" > /dev/null 2>&1; }
no_temps() { [ -z "$(ls "$W" | grep '\.tmp\.\|\.old\.')" ]; }
verdict() { # NAME COND-FAILED-MESSAGE...
    n=$1; shift
    if [ -z "$*" ]; then pass "$n"; else fail "$n" "$*"; fi
}

# fab: a write fails part-way (cut-sheets.pdf is larger than the 20 KB limit)
(trap '' XFSZ; ulimit -f 40; exec "$TG" fab "$P" -o "$W/fab" -q) > "$W/o" 2> "$W/e"
rc=$?
why=""
[ $rc = 2 ] || why="exit $rc;"
grep -q "cannot write.*File too large" "$W/e" || why="$why message: $(head -1 "$W/e");"
same_dir || why="$why previous output changed;"
no_temps || why="$why temporaries left: $(ls "$W" | grep '\.tmp\.\|\.old\.');"
verdict "fab write fails mid-way (EFBIG): exit 2, message, old output intact, no temporary" "$why"

# fab: killed by the kernel in the middle of a file (SIGXFSZ, not catchable cleanup)
(ulimit -f 40; exec "$TG" fab "$P" -o "$W/fab" -q) > "$W/o" 2> "$W/e"
rc=$?
why=""
[ $rc -gt 128 ] || why="exit $rc, expected death by a signal;"
same_dir || why="$why previous output changed;"
verdict "fab killed mid-file (SIGXFSZ): the previous output is intact" "$why"
# A killed process cannot remove its temporary folder (it never carries the output's
# name); the next run removes it, since its process is gone.
if ls "$W" | grep -q '^fab\.tmp\.[0-9]*\.'; then pass "a killed fab leaves its temporary"; else
    fail "a killed fab leaves its temporary" "none found: the test no longer kills mid-write"; fi
"$TG" fab "$P" -o "$W/fab" -q --pretension 1500 > /dev/null 2>&1
if no_temps && same_dir; then pass "the next fab removes the dead run's temporary"; else
    fail "the next fab removes the dead run's temporary" "$(ls "$W" | grep '\.tmp\.\|\.old\.')"; fi

# fab: the output's parent is a regular file; a folder in /proc
echo precious > "$W/afile"
check "fab -o under a regular file -> 2" 2 "$TG" fab "$P" -o "$W/afile/out" -q
expect_in "fab -o under a regular file names it" "$W/err" "afile/out"
if [ "$(cat "$W/afile")" = precious ]; then pass "fab -o under a file: file intact"; else fail "fab -o under a file: file intact" "changed"; fi
check "fab -o into /proc -> 2" 2 "$TG" fab "$P" -o /proc/tensegrity-out -q
expect_in "fab -o into /proc message" "$W/err" "/proc/tensegrity-out"

# gen (the design writer): a write fails part-way; the parent is a file
(trap '' XFSZ; ulimit -f 40; exec "$TG" gen random --nodes 3000 --knn 8 -o "$W/d.json") > "$W/o" 2> "$W/e"
rc=$?
why=""
[ $rc = 2 ] || why="exit $rc;"
grep -q "cannot write" "$W/e" || why="$why message: $(head -1 "$W/e");"
cmp -s "$W/d.json" "$W/d.keep" || why="$why previous design changed;"
no_temps || why="$why temporaries left;"
verdict "gen -o write fails mid-way: exit 2, message, old design intact, no temporary" "$why"
(ulimit -f 40; exec "$TG" gen random --nodes 3000 --knn 8 -o "$W/d.json") > "$W/o" 2> "$W/e"
rc=$?
why=""
[ $rc -gt 128 ] || why="exit $rc, expected death by a signal;"
cmp -s "$W/d.json" "$W/d.keep" || why="$why previous design changed;"
ls "$W" | grep -q '^d\.json\.tmp\.' || why="$why no temporary left (not killed mid-write?);"
"$TG" gen prism --struts 3 -o "$W/d.json" 2> /dev/null
no_temps || why="$why the next write left the dead run's temporary;"
verdict "gen killed mid-file: old design intact; the next write removes the temporary" "$why"
check "gen -o under a regular file -> 2" 2 "$TG" gen prism --struts 3 -o "$W/afile/x.json"
expect_in "gen -o under a regular file message" "$W/err" "cannot create a temporary file"

# fab: SIGTERM / SIGKILL during the long stability stage of a big design (--force: it is
# a random, over-braced test structure)
"$TG" gen random --nodes 1000 --knn 12 --seed 3 -o "$W/big.json" 2> /dev/null
for sig in TERM KILL; do
    "$TG" fab "$W/big.json" -o "$W/fab" --force -q > "$W/o" 2> "$W/e" &
    pid=$!
    sleep 1.5
    kill -$sig $pid
    wait $pid
    rc=$?
    why=""
    if [ $sig = TERM ]; then
        [ $rc = 130 ] || why="exit $rc, expected 130;"
        grep -q "stopped by a signal" "$W/e" || why="$why no message;"
    else
        [ $rc = 137 ] || why="exit $rc, expected 137;"
    fi
    same_dir || why="$why previous output changed;"
    no_temps || why="$why temporaries left;"
    verdict "fab SIG$sig during the stability check: old output intact, no temporary" "$why"
done

# Signals at many instants of a short fab (stability, plan, rendering, writing, the swap):
# whatever the instant, the folder is either the previous output or the complete new one,
# byte for byte (a signal during rendering or writing lets the run finish: exit 0 or 1 with
# the new output); after SIGINT/SIGTERM no temporary remains (SIGKILL may leave one, never
# under the output's name, and the next run removes it).
"$TG" gen prism --struts 12 -o "$W/p12.json" 2> /dev/null
"$TG" fab "$W/p12.json" -o "$W/new" -q > /dev/null 2>&1
"$TG" fab "$W/p12.json" -o "$W/old" -q --pretension 1500 > /dev/null 2>&1
start=$(date +%s.%N)
"$TG" fab "$W/p12.json" -o "$W/timing" -q > /dev/null 2>&1
dur=$(echo "$(date +%s.%N) $start" | awk '{print $1 - $2}')
bad=""
for sig in INT TERM KILL; do
    for frac in 0.1 0.4 0.7 0.9 0.97; do
        rm -rf "$W/race"
        cp -R "$W/old" "$W/race"
        "$TG" fab "$W/p12.json" -o "$W/race" -q > /dev/null 2> "$W/e" &
        pid=$!
        sleep "$(echo "$dur $frac" | awk '{printf "%.3f", $1 * $2}')"
        kill -$sig $pid 2> /dev/null
        wait $pid
        rc=$?
        if diff -r "$W/race" "$W/old" > /dev/null 2>&1; then state=old
        elif diff -r "$W/race" "$W/new" > /dev/null 2>&1; then state=new
        else state=partial; fi
        case "$state/$rc" in
            partial/*) bad="$bad SIG$sig@$frac: folder is neither old nor new (exit $rc);" ;;
            # 143: SIGTERM before main installed its handler (slow sanitizer start-up)
            new/0 | new/1 | old/130 | old/143 | old/137 | new/137) ;;
            *) bad="$bad SIG$sig@$frac: $state output with exit $rc;" ;;
        esac
        if [ $sig != KILL ] && ls "$W" | grep -q '^race\.\(tmp\|old\)\.'; then
            bad="$bad SIG$sig@$frac: temporary left;"
        fi
    done
done
# What the SIGKILLed runs left is removed by the next run.
"$TG" fab "$W/p12.json" -o "$W/race" -q > /dev/null 2>&1
ls "$W" | grep -q '^race\.\(tmp\|old\)\.' && bad="$bad temporaries of killed runs not removed by the next run;"
verdict "fab signalled at 15 instants: old or complete new output, never partial, no temporary after INT/TERM" "$bad"

# design: the previous design file survives a failing run (no stable design: exit 1), a
# write that fails part-way (EFBIG), a kill by the kernel mid-file (SIGXFSZ), SIGTERM and
# SIGKILL during a long form-finding; no temporary remains whenever the process could
# clean up, and the next write removes a dead run's temporary.
"$TG" design examples/torus.off -o "$W/design.json" -q > /dev/null 2>&1
cp "$W/design.json" "$W/design.keep"
design_verdict() { # NAME RC WANT-RC CHECK-TEMPS
    why=""
    [ "$2" = "$3" ] || why="exit $2, expected $3;"
    cmp -s "$W/design.json" "$W/design.keep" || why="$why previous design changed;"
    if [ "$4" = 1 ] && ls "$W" | grep -q '^design\.json\.tmp\.'; then why="$why temporary left;"; fi
    verdict "$1" "$why"
}
"$TG" design examples/torus.off -o "$W/design.json" --tolerance 0.004 --step 0.002 --max-revisions 0 -q > /dev/null 2> "$W/e"
design_verdict "design without a stable result (exit 1): old design intact, no temporary" $? 1 1
(trap '' XFSZ; ulimit -f 4; exec "$TG" design examples/torus.off -o "$W/design.json" -q --seed 4) > /dev/null 2> "$W/e"
rc=$?
grep -q "cannot write" "$W/e" || rc="$rc (message: $(head -1 "$W/e"))"
design_verdict "design write fails mid-way (EFBIG): exit 2, message, old design intact, no temporary" "$rc" 2 1
(ulimit -f 4; exec "$TG" design examples/torus.off -o "$W/design.json" -q --seed 4) > /dev/null 2> "$W/e"
rc=$?
[ $rc -gt 128 ] && rc=killed
design_verdict "design killed mid-file (SIGXFSZ): old design intact" "$rc" killed 0
if ls "$W" | grep -q '^design\.json\.tmp\.'; then pass "a design killed mid-file leaves its temporary"; else
    fail "a design killed mid-file leaves its temporary" "none found: the test no longer kills mid-write"; fi
"$TG" design examples/torus.off -o "$W/design.json" -q --seed 6 > /dev/null 2>&1
if ls "$W" | grep -q '^design\.json\.tmp\.'; then fail "the next design write removes the dead run's temporary" "$(ls "$W" | grep tmp)"; else
    pass "the next design write removes the dead run's temporary"; fi
cp "$W/design.json" "$W/design.keep"
for sig in TERM KILL; do
    "$TG" design examples/sphere.off -o "$W/design.json" --tolerance 0.05 -q > /dev/null 2> "$W/e" &
    pid=$!
    sleep 1
    kill -$sig $pid
    wait $pid
    rc=$?
    want=130
    [ $sig = KILL ] && want=137
    design_verdict "design SIG$sig during form-finding: exit $want, old design intact, no temporary" $rc $want 1
done
