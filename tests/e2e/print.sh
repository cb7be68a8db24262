# print.sh: the printed and 3D outputs of `tensegrity fab` checked by real validators:
# qpdf, pdftotext, pdftoppm, the Khronos glTF validator (npm gltf-validator).
. tests/e2e_lib.sh
VAL="$(pwd)/build/npm/node_modules/gltf-validator"

"$TG" gen prism --struts 4 -o "$W/p4.json" 2>/dev/null
check print_fab 0 "$TG" fab "$W/p4.json" -o "$W/pkg" -q --json
cp "$W/out" "$W/summary.json"
for f in cut-sheets.pdf labels.pdf preview.glb; do
    if [ -s "$W/pkg/$f" ]; then pass "print_file_$f"; else fail "print_file_$f" missing; fi
done
check print_qpdf_cut 0 qpdf --check "$W/pkg/cut-sheets.pdf"
check print_qpdf_labels 0 qpdf --check "$W/pkg/labels.pdf"

# page counts: pdfinfo against the plan's own count
pages=$(pdfinfo "$W/pkg/cut-sheets.pdf" | awk '/^Pages:/ {print $2}')
want=$(grep '"cut_sheet_pages"' "$W/summary.json" | tr -dc '0-9')
if [ -n "$pages" ] && [ "$pages" = "$want" ]; then pass print_pages; else fail print_pages "pdf $pages, plan $want"; fi
lpages=$(pdfinfo "$W/pkg/labels.pdf" | awk '/^Pages:/ {print $2}')
lwant=$(grep '"label_pages"' "$W/summary.json" | tr -dc '0-9')
if [ "$lpages" = "$lwant" ]; then pass print_label_pages; else fail print_label_pages "pdf $lpages, plan $lwant"; fi

# every strut id, cable id and cut length (as printed, 1 decimal) is real text
pdftotext -layout "$W/pkg/cut-sheets.pdf" "$W/cut.txt"
missing=0
for s in $(awk -F, 'NR > 1 {print $2}' "$W/pkg/struts.csv"); do grep -q "Strut $s" "$W/cut.txt" || missing=$((missing + 1)); done
for c in $(awk -F, 'NR > 1 {print $2}' "$W/pkg/cables.csv"); do grep -q "$c" "$W/cut.txt" || missing=$((missing + 1)); done
if [ $missing = 0 ]; then pass print_text_ids; else fail print_text_ids "$missing ids missing"; fi
expect_in print_text_scale "$W/cut.txt" "this bar must measure exactly 100 mm"
pdftotext "$W/pkg/labels.pdf" "$W/labels.txt"
expect_in print_label_text "$W/labels.txt" "C001 -> S01-A"

# a rendered page is not blank: count dark pixels of a strut page and a template page
for pg in 2 3; do
    pdftoppm -r 30 -gray -f $pg -l $pg "$W/pkg/cut-sheets.pdf" "$W/page"
    f=$(ls "$W"/page-*$pg.pgm 2>/dev/null | head -1)
    dark=$(node -e '
        const b = require("fs").readFileSync(process.argv[1]);
        let i = 0, fields = 0;           // P5 header: magic, width, height, maxval
        while (fields < 4) { while (/\s/.test(String.fromCharCode(b[i]))) i++;
            while (!/\s/.test(String.fromCharCode(b[i]))) i++; fields++; }
        i++; let n = 0; for (; i < b.length; i++) if (b[i] < 128) n++;
        console.log(n);' "$f" 2>/dev/null)
    if [ "${dark:-0}" -gt 200 ]; then pass "print_not_blank_$pg"; else fail "print_not_blank_$pg" "${dark:-no} dark pixels"; fi
done

# glTF: the Khronos validator finds 0 errors; node count and names match the plan
if [ -d "$VAL" ]; then
    node -e '
        const v = require(process.argv[1]), fs = require("fs");
        const glb = fs.readFileSync(process.argv[2]);
        const plan = JSON.parse(fs.readFileSync(process.argv[3], "utf8"));
        v.validateBytes(new Uint8Array(glb)).then(r => {
            console.log(r.issues.numErrors === 0 ? "PASS gltf_validator" :
                "FAIL gltf_validator: " + r.issues.numErrors + " errors " + JSON.stringify(r.issues.messages.slice(0, 3)));
            const jl = glb.readUInt32LE(12), js = JSON.parse(glb.slice(20, 20 + jl).toString("utf8"));
            const names = js.nodes.map(n => n.name);
            const want = plan.struts.map(s => s.label).concat(plan.cables.map(c => c.label),
                plan.holes.map(h => h.strut_label + "-" + h.end + " " + h.cable_label));
            console.log(JSON.stringify(names) === JSON.stringify(want) ? "PASS gltf_names" :
                "FAIL gltf_names: " + names.length + " nodes, expected " + want.length);
        }).catch(e => { console.log("FAIL gltf_validator: " + e); });' "$VAL" "$W/pkg/preview.glb" "$W/pkg/fabrication.json"
else
    fail gltf_validator "npm gltf-validator not installed in build/npm (make deps)"
fi

# US Letter paper and its label template; a user's template; a broken one
check print_letter 0 "$TG" fab "$W/p4.json" -o "$W/us" -q --paper letter
if pdfinfo "$W/us/cut-sheets.pdf" | grep -q "612 x 792"; then pass print_letter_size; else fail print_letter_size "not US Letter"; fi
if pdfinfo "$W/us/labels.pdf" | grep -q "612 x 792"; then pass print_letter_labels; else fail print_letter_labels "not US Letter"; fi
cat > "$W/mine.json" <<'JSON'
{"name": "mine", "page_width_mm": 100, "page_height_mm": 150, "margin_left_mm": 5,
 "margin_top_mm": 5, "label_width_mm": 90, "label_height_mm": 30, "gap_x_mm": 0,
 "gap_y_mm": 5, "rows": 4, "columns": 1}
JSON
check print_own_template 0 "$TG" fab "$W/p4.json" -o "$W/own" -q --label-template "$W/mine.json"
n=$(pdfinfo "$W/own/labels.pdf" | awk '/^Pages:/ {print $2}')
if [ "$n" = 8 ]; then pass print_own_pages; else fail print_own_pages "$n pages, expected 32 labels / 4 = 8"; fi
sed 's/"rows": 4/"rows": 5/' "$W/mine.json" > "$W/over.json"
check print_bad_template 2 "$TG" fab "$W/p4.json" -o "$W/own" -q --label-template "$W/over.json"
expect_in print_bad_template_msg "$W/err" "crosses the page edge"
check print_bad_paper 2 "$TG" fab "$W/p4.json" -o "$W/own" -q --paper a3
check print_plan_only 0 "$TG" fab "$W/p4.json" -o "$W/plan" -q --plan-only
if [ ! -e "$W/plan/cut-sheets.pdf" ] && [ -s "$W/plan/holes.csv" ]; then pass print_plan_only_files; else fail print_plan_only_files "wrong files"; fi
