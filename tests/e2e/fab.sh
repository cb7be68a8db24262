# fab.sh: `tensegrity fab` end to end - outputs, exit codes, refusal, atomic folder.
. tests/e2e_lib.sh

"$TG" gen prism --struts 3 -o "$W/p3.json" 2>/dev/null
"$TG" gen prism --struts 3 --twist 120 -o "$W/bad.json" 2>/dev/null

# A super-stable prism at the default parts: no hazard, exit 0, every file.
check fab_clean 0 "$TG" fab "$W/p3.json" -o "$W/fab" -q
for f in fabrication.json struts.csv cables.csv holes.csv bom.csv report.txt; do
    if [ -s "$W/fab/$f" ]; then pass "fab_file_$f"; else fail "fab_file_$f" "missing"; fi
done
expect_in fab_report_clean "$W/fab/report.txt" "HAZARDS: none"
expect_in fab_holes_header "$W/fab/holes.csv" "from_tube_end_mm,from_node_mm,angle_deg,insertion_deg"
expect_in fab_cables_header "$W/fab/cables.csv" "in_situ_mm,wire_in_situ_mm,rest_mm,cut_mm,tension_n"
expect_in fab_end_label "$W/fab/fabrication.json" "C007 → S01-A"
rows=$(($(wc -l < "$W/fab/holes.csv") - 1))
if [ "$rows" = 18 ]; then pass fab_hole_rows; else fail fab_hole_rows "$rows rows, expected 18"; fi
# Prism of radius 1 m: ring cables are 2 sin(60) m = 1732.05 mm node to node.
expect_in fab_ring_length "$W/fab/cables.csv" "0,C001,B,#e31a1c,S01-A,S02-A,0,1,1732.05,"
# The most loaded cable carries the pretension.
check fab_pretension 0 "$TG" fab "$W/p3.json" -o "$W/fab" -q --pretension 2500
expect_in fab_pretension_value "$W/fab/cables.csv" ",2500.0$"

# Buckling: the prism's struts carry about 2.9 kN at 2500 N pretension; a 12 x 1 mm tube of
# about 2.1 m buckles at a few hundred N (Euler), the default 60 x 2 mm one at about 16 kN
check fab_buckling 1 "$TG" fab "$W/p3.json" -o "$W/buck" -q --pretension 2500 --tube-od 12mm \
    --tube-wall 1mm --hole-d 6.5mm
if jq -e '[.hazards[] | select(.kind == "strut_buckling")] | length == 3' \
        "$W/buck/fabrication.json" >/dev/null &&
   jq -e '[.struts[] | .buckling_load_n > 0 and .buckling_load_n < .compression_n] | all' \
        "$W/buck/fabrication.json" >/dev/null
then pass "fab_buckling_hazards"; else fail "fab_buckling_hazards" "$(jq -c '[.hazards[].kind]' "$W/buck/fabrication.json")"; fi
if jq -e '[.struts[] | .buckling_load_n > 3 * .compression_n] | all' "$W/fab/fabrication.json" >/dev/null
then pass "fab_default_tubes_do_not_buckle"; else fail "fab_default_tubes_do_not_buckle" "they would"; fi
# the fix: a 12 mm tube cannot hold 2.9 kN over 2.2 m whatever its wall; a 30 mm one can,
# and the wall fab names holds when typed back (one 0.1 mm step less does not)
"$TG" fab "$W/p3.json" -o "$W/buck" -q --pretension 2500 --tube-od 12mm --tube-wall 1mm \
    --hole-d 6.5mm > "$W/bk" 2>/dev/null
expect_in fab_buckling_no_wall "$W/bk" "fix:   - no wall up to a solid tube of this diameter"
"$TG" fab "$W/p3.json" -o "$W/buck" -q --pretension 2500 --tube-od 30mm --tube-wall 0.3mm > "$W/bk" 2>/dev/null
wall=$(sed -n 's/^fix:   - a wall of \([0-9.]*\) mm or thicker.*/\1/p' "$W/bk")
less=$(awk -v w="$wall" 'BEGIN { printf "%.1f", w - 0.1 }')
n1=$("$TG" fab "$W/p3.json" -o "$W/buck" -q --pretension 2500 --tube-od 30mm --tube-wall "${wall}mm" | grep -c '^error strut_buckling')
n2=$("$TG" fab "$W/p3.json" -o "$W/buck" -q --pretension 2500 --tube-od 30mm --tube-wall "${less}mm" | grep -c '^error strut_buckling')
if [ -n "$wall" ] && [ "$n1" = 0 ] && [ "$n2" = 3 ]; then pass "fab_buckling_wall_fix ${wall} mm"
else fail fab_buckling_wall_fix "wall '$wall': $n1 at it, $n2 at $less"; fi
check fab_bad_buckling_factor 2 "$TG" fab "$W/p3.json" -o "$W/x" -q --buckling-factor 0.9
expect_in fab_bad_buckling_factor_says "$W/err" "buckling-factor"

# --json summary on stdout
"$TG" fab "$W/p3.json" -o "$W/fab" -q --json > "$W/j" 2>/dev/null
expect_in fab_json_hazards "$W/j" '"n_hazards":	0'
expect_in fab_json_exit "$W/j" '"exit":	0'

# Units: 2.3 m tall is a scale of 2.3 per unit of z; 600 mm and 0.6 m agree.
"$TG" fab "$W/p3.json" -o "$W/mm" -q --height 2300mm --tube-od 60mm 2>/dev/null >/dev/null
"$TG" fab "$W/p3.json" -o "$W/m" -q --height 2.3m --tube-od 0.06 2>/dev/null >/dev/null
if cmp -s "$W/mm/cables.csv" "$W/m/cables.csv"; then pass fab_units_agree; else fail fab_units_agree "mm and m differ"; fi
expect_in fab_height_scale "$W/mm/fabrication.json" '"scale_mm_per_unit":	2300'
# The design is in metres: 1000mm and 39.3700787in per unit give the default's numbers.
"$TG" fab "$W/p3.json" -o "$W/in" -q --scale 39.37007874015748in 2>/dev/null >/dev/null
"$TG" fab "$W/p3.json" -o "$W/mm1" -q --scale 1000mm 2>/dev/null >/dev/null
if [ -s "$W/in/cables.csv" ] && cmp -s "$W/in/cables.csv" "$W/fab/cables.csv" &&
    cmp -s "$W/mm1/holes.csv" "$W/fab/holes.csv"; then pass fab_units_scale; else fail fab_units_scale "differ"; fi

# Hazards: huge tubes clash; exit 1, outputs written, hazards listed first.
check fab_hazard_exit 1 "$TG" fab "$W/p3.json" -o "$W/hz" -q --tube-od 900mm --hole-d 10mm
expect_in fab_hazard_json "$W/hz/fabrication.json" '"kind":	"tube_tube"'
if head -5 "$W/hz/report.txt" | grep -q "^HAZARDS: [1-9]"; then pass fab_hazards_first; else fail fab_hazards_first "not at the top"; fi

# Fixes: the prism built 0.15 m tall puts its tubes 48.4 mm apart against 65 mm; fab says
# what clears that, and each printed remedy, typed back, leaves no tube/cable contact.
"$TG" fab "$W/p3.json" -o "$W/small" -q --height 0.15m > "$W/fx" 2>/dev/null
expect_in fab_fix_scale "$W/fx" "fix:   - built 1.35 times larger: --scale 202.50mm (per design unit), i.e. --height 0.2025m"
expect_in fab_fix_report "$W/small/report.txt" "what clears them (each remedy checked by planning again)"
if jq -e '.fixes.tube_tube == 3 and .fixes.larger_build.factor == 1.35 and
        .fixes.thinner_tubes.tube_od_mm == 43.3' "$W/small/fabrication.json" >/dev/null
then pass fab_fix_json; else fail fab_fix_json "$(jq -c .fixes "$W/small/fabrication.json")"; fi
pdftotext -f 1 -l 1 "$W/small/cut-sheets.pdf" "$W/cover.txt"
expect_in fab_fix_cover "$W/cover.txt" "fix (checked): built 1.35 times larger (--scale 202.50mm, --height 0.2025m)"
pages=$(qpdf --show-npages "$W/small/cut-sheets.pdf")
"$TG" fab "$W/p3.json" -o "$W/small" -q --height 0.15m --json > "$W/fxj" 2>/dev/null
if [ "$(jq .cut_sheet_pages "$W/fxj")" = "$pages" ]; then pass fab_fix_pages; else fail fab_fix_pages "$pages pages"; fi
for fx in "--scale 202.50mm" "--height 0.2025m" "--height 0.15m --tube-od 43.3mm"; do
    # shellcheck disable=SC2086
    "$TG" fab "$W/p3.json" -o "$W/fixed" -q $fx > "$W/fx2" 2>/dev/null
    if grep -qE '^error (tube_tube|cable_tube)' "$W/fx2"; then fail "fab_fix_clears $fx" "$(head -2 "$W/fx2")"
    else pass "fab_fix_clears $fx"; fi
done
for fx in "--scale 201.00mm" "--height 0.15m --tube-od 43.4mm"; do # one grid step short (1.34x)
    # shellcheck disable=SC2086
    "$TG" fab "$W/p3.json" -o "$W/fixed" -q $fx > "$W/fx2" 2>/dev/null
    if grep -qE '^error tube_tube' "$W/fx2"; then pass "fab_fix_least $fx"; else fail "fab_fix_least $fx" "no contact"; fi
done
"$TG" fab "$W/p3.json" -o "$W/fab" -q --json > "$W/j" 2>/dev/null
if jq -e '.fixes == null' "$W/j" >/dev/null && ! grep -q '"fixes"' "$W/fab/fabrication.json"
then pass fab_no_fixes_when_clean; else fail fab_no_fixes_when_clean "fixes written"; fi

# Not certified: refused (exit 2, nothing written) unless --force (exit 1, hazard).
check fab_refuse 2 "$TG" fab "$W/bad.json" -o "$W/bad" -q
if [ -e "$W/bad" ]; then fail fab_refuse_nothing "output written"; else pass fab_refuse_nothing; fi
check fab_force 1 "$TG" fab "$W/bad.json" -o "$W/bad" -q --force
expect_in fab_force_hazard "$W/bad/fabrication.json" '"kind":	"not_certified"'

# Invalid input: exit 2 and the existing output untouched.
cp "$W/fab/cables.csv" "$W/keep.csv"
check fab_bad_unit 2 "$TG" fab "$W/p3.json" -o "$W/fab" --tube-od 60furlongs
expect_in fab_bad_unit_msg "$W/err" "furlongs"
check fab_bad_part 2 "$TG" fab "$W/p3.json" -o "$W/fab" --hole-d 80mm
check fab_no_out 2 "$TG" fab "$W/p3.json"
check fab_missing 2 "$TG" fab "$W/nope.json" -o "$W/x"
if cmp -s "$W/fab/cables.csv" "$W/keep.csv"; then pass fab_untouched; else fail fab_untouched "changed"; fi
# A folder that is not a previous output is never replaced.
mkdir "$W/mine" && echo precious > "$W/mine/notes.txt"
check fab_foreign_dir 2 "$TG" fab "$W/p3.json" -o "$W/mine" -q
if [ -f "$W/mine/notes.txt" ]; then pass fab_foreign_kept; else fail fab_foreign_kept "deleted"; fi
left=$(ls "$W" | grep -c '\.tmp\.\|\.old\.')
if [ "$left" = 0 ]; then pass fab_no_temporaries; else fail fab_no_temporaries "$left left"; fi

# Same input, same bytes.
"$TG" fab "$W/p3.json" -o "$W/again" -q 2>/dev/null >/dev/null
"$TG" fab "$W/p3.json" -o "$W/fab" -q 2>/dev/null >/dev/null
differ=""
for f in "$W"/fab/*; do cmp -s "$f" "$W/again/$(basename "$f")" || differ="$differ $(basename "$f")"; done
if [ -z "$differ" ]; then pass fab_deterministic; else fail fab_deterministic "differs:$differ"; fi
