# bad.sh: the bad-input corpus tests/bad/ (cases.tsv, see tests/bad/README.md). Every case
# runs in its own scratch folder holding a previous fab output (%o), a regular file (%x) and
# a folder of the user's (%y); it passes when the exit code and the message fragment are
# the expected ones, nothing crashed (no signal, no sanitizer report), and every file of
# the scratch folder keeps its bytes with no file added or removed. tests/bad/ itself must
# not change either (no temporary left beside an input).
. tests/e2e_lib.sh
root=$(pwd)
tg=$(cd "$(dirname "$TG")" && pwd)/$(basename "$TG")
prev="$W/prev"
if ! "$tg" fab tests/bad/ok/prism3.json -o "$prev" -q --plan-only > /dev/null 2>&1; then
    fail "bad corpus setup" "fab of tests/bad/ok/prism3.json failed"
    exit 1
fi
snapshot() { (cd "$1" && find . -print | LC_ALL=C sort && find . -type f -exec cksum {} + | LC_ALL=C sort); }
snapshot "$root/tests/bad" > "$W/corpus.before"
n=0
tab=$(printf '\t')
while IFS="$tab" read -r file want frag cmd; do
    case "$file" in '' | '#'*) continue ;; esac
    n=$((n + 1))
    c="$W/case$n"
    mkdir "$c"
    cp -R "$prev" "$c/out"
    echo precious > "$c/file.txt"
    mkdir "$c/mine" && echo "my notes" > "$c/mine/notes.txt"
    snapshot "$c" > "$W/before"
    f=""
    [ "$file" = - ] || f="$root/tests/bad/$file"
    args=$(printf '%s' "$cmd" | sed "s|%f|$f|g; s|%p|$root/tests/bad/ok/prism3.json|g; s|%o|$c/out|g; s|%x|$c/file.txt|g; s|%y|$c/mine|g")
    (cd "$c" && eval "\"\$tg\" $args") > "$W/out" 2> "$W/err"
    got=$?
    snapshot "$c" > "$W/after"
    why=""
    [ "$got" = "$want" ] || why="$why exit $got (expected $want);"
    grep -qF -- "$frag" "$W/err" || why="$why message lacks '$frag';"
    grep -q "Sanitizer\|runtime error\|Segmentation\|Aborted" "$W/err" && why="$why crashed;"
    cmp -s "$W/before" "$W/after" || why="$why files changed: $(diff "$W/before" "$W/after" | grep '^[<>]' | head -3 | tr '\n' ' ');"
    if [ -z "$why" ]; then
        pass "bad $file: $cmd"
    else
        fail "bad $file: $cmd" "$why"
        head -3 "$W/err"
    fi
    rm -rf "$c"
done < tests/bad/cases.tsv
snapshot "$root/tests/bad" > "$W/corpus.after"
if cmp -s "$W/corpus.before" "$W/corpus.after"; then pass "bad corpus folder unchanged ($n cases)"; else
    fail "bad corpus folder unchanged" "$(diff "$W/corpus.before" "$W/corpus.after" | head -3)"; fi
