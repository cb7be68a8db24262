/* cmd_fab.c: `tensegrity fab DESIGN.json -o DIR` - the fabrication plan of fab.h:
 * stability verdict, plan and checks, output folder, summary. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../stability.h"
#include "../tg_json.h"
#include "../util.h"
#include "cli.h"
#include "fab.h"
#include "print.h"

void cmd_fab_usage(void)
{
    tg_fab_parts d;
    tg_fab_parts_default(&d);
    printf(
        "usage: tensegrity fab DESIGN.json -o DIR [parts options] [--paper a4|letter]\n"
        "                      [--label-template FILE|NAME] [--plan-only] [--force] [--json] [-q]\n"
        "Computes holes, insertion angles, tube and cable cut lengths, tensions, labels and\n"
        "length groups for a stable design, checks the hazards, and writes DIR/\n"
        "fabrication.json, struts.csv, cables.csv, holes.csv, bom.csv, report.txt and\n"
        "(unless --plan-only) cut-sheets.pdf, labels.pdf, preview.glb, all at once: DIR is\n"
        "replaced only on success, and only if empty or a previous output.\n"
        "Lengths take units (60mm, 2.3m, 0.5in, 6cm, 2ft; a plain number is metres);\n"
        "other values are SI numbers. Defaults: a build like the paper's (Sec. 6.1).\n"
        "  --scale L            length of one design unit (default: the design's \"units\")\n"
        "  --height H           scale so the design's z extent is H (instead of --scale)\n"
        "  --tube-od L          tube outer diameter (%gmm)\n"
        "  --tube-wall L        tube wall thickness, for the mass and buckling (%gmm)\n"
        "  --tube-density X     kg/m^3 (%g, stainless steel)\n"
        "  --tube-modulus X     Young's modulus of the tube, Pa (%g, stainless steel)\n"
        "  --buckling-factor F  required Euler load / strut compression (%g)\n"
        "  --cable-d L          cable diameter (%gmm)\n"
        "  --cable-modulus X    effective modulus of the cable, Pa (%g)\n"
        "  --cable-area X       metallic area, m^2 (default %.2f x pi d^2/4, 7x19 rope)\n"
        "  --hole-d L           hole diameter (%gmm)\n"
        "  --terminal-allowance L  per end, hole point to the start of the wire (%gmm)\n"
        "  --loop-allowance L   per end, wire consumed by a crimped loop (%gmm)\n"
        "  --edge-distance L    material between a hole's edge and the tube end (%gmm)\n"
        "  --min-ligament L     material between two holes of one end (%gmm)\n"
        "  --min-insertion DEG  smallest insertion angle to the tube axis (%g)\n"
        "  --clearance L        margin for cable-tube and tube-tube contact (%gmm)\n"
        "  --pretension N       tension of the most loaded cable, newtons (%g)\n"
        "  --length-bin L       cut lengths within L form one length group (%gmm)\n"
        "  --paper P            a4 (default) or letter, for cut-sheets.pdf\n"
        "  --label-template T   sticker sheet: a JSON file, or a shipped name a4-3x8 (default\n"
        "                       with a4) or letter-3x10 (default with letter)\n"
        "  --plan-only          skip the PDFs and the glTF preview\n"
        "  --force              fabricate a design that is not certified stable\n"
        "  --seed N             seed of the stability check (1)\n"
        "  --max-nodes N        refuse (exit 2) a design with more than N nodes\n"
        "Tube-tube and cable-tube contacts get \"fix:\" lines: the smallest larger build\n"
        "(--scale, --height) and the largest thinner tube (--tube-od) that clear them, each\n"
        "checked by planning again, and the strut distance a redesign should keep.\n"
        "Exit 0 no hazard, 1 hazards (outputs written, hazards listed first), 2 invalid\n"
        "input or a design not certified stable without --force (nothing written).\n",
        d.tube_od * 1e3, d.tube_wall * 1e3, d.tube_density, d.tube_modulus, d.buckling_factor,
        d.cable_d * 1e3, d.cable_modulus, TG_FAB_FILL_FACTOR, d.hole_d * 1e3,
        d.terminal_allowance * 1e3, d.loop_allowance * 1e3, d.edge_distance * 1e3,
        d.min_ligament * 1e3, d.min_insertion_deg, d.clearance * 1e3, d.pretension,
        d.length_bin * 1e3);
}

/* A support structure (support.h, meta.support) as fab sees it: the real struts and cables
 * of s in `view`, the self-stress mapped onto them (*vstress, malloc'd), and one anchor label
 * per node that is no tube end (*anchors, n entries, malloc'd; the strings in *text): each
 * object's attachment points, "<name> #k", ASCII without separators (CSV, PDF fonts). The
 * bars that make the objects rigid stay in s for the stability check only. */
static int support_view(const tg_structure *s, const double *stress, tg_structure *view,
                        double **vstress, const char ***anchors, char **text, tg_error *err)
{
    char *mj = tg_structure_meta_get(s, "support");
    cJSON *m = mj ? cJSON_Parse(mj) : NULL;
    free(mj);
    const cJSON *jns = cJSON_GetObjectItem(m, "struts"),
                *jnv = cJSON_GetObjectItem(m, "virtual_bars"),
                *objs = cJSON_GetObjectItem(m, "objects");
    int ns = cJSON_IsNumber(jns) ? (int)jns->valuedouble : -1,
        nv = cJSON_IsNumber(jnv) ? (int)jnv->valuedouble : -1;
    int ok = m && ns >= 1 && nv >= 0 && cJSON_IsArray(objs) && s->n_struts == ns + nv &&
             s->n_cables >= nv;
    for (int k = 0; ok && k < nv; k++)
        ok = s->cables[k].a == s->struts[ns + k].a && s->cables[k].b == s->struts[ns + k].b;
    if (!ok) {
        cJSON_Delete(m);
        tg_error_set(err, TG_ERR_INVALID,
                     "meta.support does not match the design's members (the first "
                     "virtual_bars cables must be the virtual struts after the real ones)");
        return -1;
    }
    int n = s->n_nodes, nc = s->n_cables - nv, nobj = cJSON_GetArraySize(objs);
    *anchors = calloc((size_t)n + 1, sizeof **anchors);
    *text = calloc((size_t)n + 1, 48);
    *vstress = stress ? malloc(sizeof(double) * ((size_t)(ns + nc) + 1)) : NULL;
    if (!*anchors || !*text || (stress && !*vstress) || tg_structure_alloc(view, n, ns, nc, err)) {
        cJSON_Delete(m);
        tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        return -1;
    }
    memcpy(view->nodes, s->nodes, sizeof(double) * 3 * (size_t)n);
    memcpy(view->struts, s->struts, sizeof(tg_pair) * (size_t)ns);
    memcpy(view->cables, s->cables + nv, sizeof(tg_pair) * (size_t)nc);
    memcpy(view->units, s->units, sizeof view->units);
    for (int k = 0; stress && k < ns; k++)
        (*vstress)[k] = stress[k];
    for (int q = 0; stress && q < nc; q++)
        (*vstress)[ns + q] = stress[s->n_struts + nv + q];
    for (int i = 0; i < nobj; i++) {
        const cJSON *o = cJSON_GetArrayItem(objs, i);
        const cJSON *nm = cJSON_GetObjectItem(o, "name"),
                    *fn = cJSON_GetObjectItem(o, "first_node"),
                    *cnt = cJSON_GetObjectItem(o, "nodes"),
                    *vn = cJSON_GetObjectItem(o, "virtual_node");
        int first = cJSON_IsNumber(fn) ? (int)fn->valuedouble : -1,
            c = cJSON_IsNumber(cnt) ? (int)cnt->valuedouble : -1;
        if (first < 0 || c < 0 || first + c > n) continue;
        for (int j = 0; j < c; j++) {
            char *t = *text + 48 * (size_t)(first + j);
            snprintf(t, 48, "%.30s #%d", cJSON_IsString(nm) ? nm->valuestring : "object", j + 1);
            for (char *x = t; *x; x++)
                if (*x == ',' || *x == ';' || *x == '"' || (unsigned char)*x < 32 ||
                    (unsigned char)*x > 126)
                    *x = ' ';
            (*anchors)[first + j] = t;
        }
        if (cJSON_IsNumber(vn) && vn->valuedouble >= 0 && vn->valuedouble < n)
            (*anchors)[(int)vn->valuedouble] = "virtual node";
    }
    cJSON_Delete(m);
    return 0;
}

/* A length option: 1 on a match, -1 on a bad value (printed), 0 otherwise. */
static int opt_length(int argc, char **argv, int *i, const char *name, double *out, int *seen)
{
    const char *v = NULL;
    int r = cli_string(argc, argv, i, name, &v);
    if (r <= 0) return r;
    tg_error err = {0};
    if (tg_fab_parse_length(v, out, &err)) {
        cli_error("option %s: %s", name, err.msg);
        return -1;
    }
    if (seen) *seen = 1;
    return 1;
}

/* The design's name: meta.name when it is a string, else the file name without folder
 * and extension. Caller frees. */
static char *design_name(const tg_structure *s, const char *path)
{
    char *m = tg_structure_meta_get(s, "name");
    if (m) {
        cJSON *v = cJSON_Parse(m);
        free(m);
        char *r = v && cJSON_IsString(v) ? strdup(v->valuestring) : NULL;
        cJSON_Delete(v);
        if (r) return r;
    }
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    char *r = strdup(b);
    char *dot = r ? strrchr(r, '.') : NULL;
    if (dot && dot != r) *dot = 0;
    return r;
}

/* Shipped templates live in templates/labels/ of the source tree; the CLI looks beside
 * its own executable (build/, build/asan/) and then in the current folder. */
static int find_template(const char *name, char *out, size_t n)
{
    char exe[4096];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    const char *rel[] = {"/../templates/labels/", "/../../templates/labels/",
                         "/../share/tensegrity/templates/labels/"};
    if (k > 0) {
        exe[k] = 0;
        char *slash = strrchr(exe, '/');
        if (slash) *slash = 0;
        for (size_t i = 0; i < sizeof rel / sizeof rel[0]; i++) {
            snprintf(out, n, "%s%s%s.json", exe, rel[i], name);
            if (access(out, R_OK) == 0) return 1;
        }
    }
    snprintf(out, n, "templates/labels/%s.json", name);
    return access(out, R_OK) == 0;
}

static int load_template(const char *arg, tg_label_template *t)
{
    char path[8192];
    if (strchr(arg, '/') || strstr(arg, ".json"))
        snprintf(path, sizeof path, "%s", arg);
    else if (!find_template(arg, path, sizeof path)) {
        cli_error("fab: label template '%s' not found (a JSON file, or a shipped name: a4-3x8, "
                  "letter-3x10)",
                  arg);
        return -1;
    }
    char *text = NULL;
    size_t len = 0;
    tg_error err = {0};
    if (tg_read_file(path, 1 << 20, &text, &len, &err) ||
        tg_label_template_parse(text, len, path, t, &err)) {
        free(text);
        cli_error("fab: %s", err.msg);
        return -1;
    }
    free(text);
    return 0;
}

int cmd_fab(int argc, char **argv)
{
    const char *path = NULL, *outdir = NULL;
    int json = 0, quiet = 0, force = 0, have_scale = 0, have_height = 0, plan_only = 0;
    int max_nodes = NO_LIMIT;
    const char *paper_name = "a4", *label_arg = NULL;
    double height = 0;
    uint64_t seed = 1;
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &outdir)) ||
            (r = opt_length(argc, argv, &i, "--scale", &parts.scale, &have_scale)) ||
            (r = opt_length(argc, argv, &i, "--height", &height, &have_height)) ||
            (r = opt_length(argc, argv, &i, "--tube-od", &parts.tube_od, NULL)) ||
            (r = opt_length(argc, argv, &i, "--tube-wall", &parts.tube_wall, NULL)) ||
            (r = cli_double(argc, argv, &i, "--tube-density", &parts.tube_density)) ||
            (r = cli_double(argc, argv, &i, "--tube-modulus", &parts.tube_modulus)) ||
            (r = cli_double(argc, argv, &i, "--buckling-factor", &parts.buckling_factor)) ||
            (r = opt_length(argc, argv, &i, "--cable-d", &parts.cable_d, NULL)) ||
            (r = cli_double(argc, argv, &i, "--cable-modulus", &parts.cable_modulus)) ||
            (r = cli_double(argc, argv, &i, "--cable-area", &parts.cable_area)) ||
            (r = opt_length(argc, argv, &i, "--hole-d", &parts.hole_d, NULL)) ||
            (r = opt_length(argc, argv, &i, "--terminal-allowance", &parts.terminal_allowance,
                            NULL)) ||
            (r = opt_length(argc, argv, &i, "--loop-allowance", &parts.loop_allowance, NULL)) ||
            (r = opt_length(argc, argv, &i, "--edge-distance", &parts.edge_distance, NULL)) ||
            (r = opt_length(argc, argv, &i, "--min-ligament", &parts.min_ligament, NULL)) ||
            (r = cli_double(argc, argv, &i, "--min-insertion", &parts.min_insertion_deg)) ||
            (r = opt_length(argc, argv, &i, "--clearance", &parts.clearance, NULL)) ||
            (r = cli_double(argc, argv, &i, "--pretension", &parts.pretension)) ||
            (r = opt_length(argc, argv, &i, "--length-bin", &parts.length_bin, NULL)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &seed)) ||
            (r = cli_int(argc, argv, &i, "--max-nodes", &max_nodes)) ||
            (r = cli_flag(argv, &i, "--force", &force)) ||
            (r = cli_flag(argv, &i, "--plan-only", &plan_only)) ||
            (r = cli_string(argc, argv, &i, "--paper", &paper_name)) ||
            (r = cli_string(argc, argv, &i, "--label-template", &label_arg)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("fab", argv[i], &path)) return EXIT_BAD;
    }
    if (!path) {
        cli_error("fab: no design file given");
        return EXIT_BAD;
    }
    if (!outdir || !*outdir) {
        cli_error("fab: no output folder given (-o DIR)");
        return EXIT_BAD;
    }
    if (max_nodes != NO_LIMIT && max_nodes < 1) {
        cli_error("fab: --max-nodes must be a node count of at least 1 (got %d)", max_nodes);
        return EXIT_BAD;
    }
    if (have_scale && have_height) {
        cli_error("fab: give --scale or --height, not both");
        return EXIT_BAD;
    }
    tg_fab_print_options print = {0};
    print.enabled = !plan_only;
    if (!strcmp(paper_name, "a4") || !strcmp(paper_name, "A4")) {
        print.paper = TG_PAPER_A4;
    } else if (!strcmp(paper_name, "letter") || !strcmp(paper_name, "Letter")) {
        print.paper = TG_PAPER_LETTER;
    } else {
        cli_error("fab: --paper must be a4 or letter (got '%s')", paper_name);
        return EXIT_BAD;
    }
    if (print.enabled && load_template(label_arg                        ? label_arg
                                       : print.paper == TG_PAPER_LETTER ? "letter-3x10"
                                                                        : "a4-3x8",
                                       &print.labels))
        return EXIT_BAD;
    tg_error err = {0};
    tg_structure s = {0};
    tg_validate_options impure = {1};
    if (tg_structure_read(&s, path, &impure, &err)) return cli_fail(&err);
    /* a support structure (its objects' attachment points are anchors, support.h) or a pure
     * tensegrity; anything else is refused with the pure check's message */
    char *smeta = tg_structure_meta_get(&s, "support");
    int is_support = smeta != NULL;
    free(smeta);
    if (!is_support && tg_structure_validate(&s, NULL, &err)) {
        tg_error_prefix(&err, "%s", path); /* as tg_structure_read names the file */
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    tg_structure view = {0};
    double *vstress = NULL;
    const char **anchors = NULL;
    char *anchor_text = NULL;
    if (cli_too_many_nodes(path, s.n_nodes, max_nodes)) {
        tg_structure_free(&s);
        return EXIT_BAD;
    }
    int rc = EXIT_BAD;
    char *name = NULL;
    tg_stability r = {0};
    tg_fab_plan plan = {0};
    if (have_height) {
        double zmin = INFINITY, zmax = -INFINITY;
        for (int i = 0; i < s.n_nodes; i++) {
            zmin = fmin(zmin, s.nodes[3 * i + 2]);
            zmax = fmax(zmax, s.nodes[3 * i + 2]);
        }
        if (!(zmax - zmin > 0) || !(height > 0)) {
            cli_error("fab: --height needs a positive height and a design with a z extent "
                      "(z spans %g design units)",
                      zmax - zmin);
            goto out;
        }
        parts.scale = height / (zmax - zmin);
    } else if (!have_scale) {
        parts.scale = tg_fab_unit_metres(s.units);
        if (parts.scale <= 0) {
            if (!s.units[0])
                cli_error("fab: %s: the design has no length unit (a mesh carries none: "
                          "`design --units mm` records it): give --height H (the built "
                          "height, e.g. --height 1.5m) or --scale L (the length of one design "
                          "unit, e.g. --scale 10mm)",
                          path);
            else
                cli_error("fab: %s: design units '%s' are not a length unit (mm, cm, m, in, "
                          "ft); give --scale or --height",
                          path, s.units);
            goto out;
        }
    }
    if (tg_fab_parts_validate(&parts, &err)) {
        cli_error("fab: %s", err.msg);
        goto out;
    }
    name = design_name(&s, path);
    cli_progress(quiet, "fab: %s: %d nodes, %d struts, %d cables; checking stability", path,
                 s.n_nodes, s.n_struts, s.n_cables);
    tg_stability_options so = {0};
    so.seed = seed;
    so.interrupt = &cli_interrupted;
    double t0 = tg_now();
    if (tg_stability_check(&s, &so, &r, &err)) {
        rc = cli_fail(&err);
        goto out;
    }
    double t_stab = tg_now() - t0;
    int certified = r.cls == TG_CLASS_RIGID || r.cls == TG_CLASS_SUPER_STABLE ||
                    r.cls == TG_CLASS_PRESTRESS_STABLE;
    if (!certified && !force) {
        cli_error("fab: %s is not certified stable (class %s): refusing to fabricate it; "
                  "nothing written (--force to fabricate anyway)",
                  path, tg_stability_class_name(r.cls));
        goto out;
    }
    cli_progress(quiet, "fab: %s (%.2fs); planning holes and lengths",
                 tg_stability_class_name(r.cls), t_stab);
    t0 = tg_now();
    if (is_support) {
        if (support_view(&s, r.stress, &view, &vstress, &anchors, &anchor_text, &err)) {
            rc = cli_fail(&err);
            goto out;
        }
        cli_progress(quiet,
                     "fab: a support structure: %d real struts, %d real cables (the "
                     "objects' bars are not built)",
                     view.n_struts, view.n_cables);
    }
    if (tg_fab_plan_build_anchored(is_support ? &view : &s, is_support ? vstress : r.stress,
                                   certified, &parts, is_support ? anchors : NULL, &plan, &err)) {
        rc = cli_fail(&err);
        goto out;
    }
    /* what would clear the contact errors, each remedy planned again (fab.h) */
    if (tg_fab_find_fixes(is_support ? &view : &s, is_support ? vstress : r.stress, certified,
                          is_support ? anchors : NULL, &plan, &err)) {
        rc = cli_fail(&err);
        goto out;
    }
    double t_plan = tg_now() - t0;
    tg_fab_source src = {path, name, tg_stability_class_name(r.cls), force};
    t0 = tg_now();
    tg_fab_page_plan pages;
    tg_fab_page_plan_of(&plan, print.paper, &pages);
    /* A signal after the last LP: stop before the disk is touched. (One arriving while
     * the folder is written lets it finish: the output is then complete, never partial.) */
    if (cli_interrupted) {
        tg_error_set(&err, TG_ERR_INTERRUPTED, "before writing %s", outdir);
        rc = cli_fail(&err);
        goto out;
    }
    if (tg_fab_write_dir(&plan, &src, outdir, &print, &err)) {
        rc = cli_fail(&err);
        goto out;
    }
    double t_write = tg_now() - t0;
    cli_progress(quiet, "fab: plan %.3fs, write %.3fs; %d hazards; wrote %s", t_plan, t_write,
                 plan.n_hazards, outdir);
    rc = plan.n_hazards ? EXIT_NO : 0;
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "design", path);
        cJSON_AddStringToObject(o, "output", outdir);
        cJSON_AddStringToObject(o, "stability_class", tg_stability_class_name(r.cls));
        cJSON_AddBoolToObject(o, "certified", certified);
        cJSON_AddBoolToObject(o, "forced", force);
        cJSON_AddNumberToObject(o, "n_struts", plan.n_struts);
        cJSON_AddNumberToObject(o, "n_cables", plan.n_cables);
        cJSON_AddNumberToObject(o, "n_holes", plan.n_holes);
        cJSON_AddNumberToObject(o, "n_groups", plan.n_groups);
        cJSON_AddNumberToObject(o, "n_hazards", plan.n_hazards);
        if (print.enabled) {
            cJSON_AddNumberToObject(o, "cut_sheet_pages", pages.total);
            cJSON_AddNumberToObject(o, "template_pieces", pages.template_pieces);
            int per = print.labels.rows * print.labels.columns, nl = tg_fab_label_count(&plan);
            cJSON_AddNumberToObject(o, "labels", nl);
            cJSON_AddNumberToObject(o, "label_pages", (nl + per - 1) / per);
            cJSON_AddNumberToObject(o, "preview_nodes",
                                    plan.n_struts + plan.n_cables + plan.n_holes);
        }
        cJSON *hz = cJSON_AddArrayToObject(o, "hazards");
        for (int k = 0; k < plan.n_hazards; k++) {
            cJSON *x = cJSON_CreateObject();
            cJSON_AddStringToObject(x, "kind", tg_fab_hazard_name(plan.hazards[k].kind));
            cJSON_AddStringToObject(x, "severity", tg_fab_severity_name(plan.hazards[k].severity));
            cJSON_AddStringToObject(x, "message", plan.hazards[k].message);
            cJSON_AddItemToArray(hz, x);
        }
        char *fx = tg_fab_fixes_json(&plan);
        cJSON *fj = fx ? cJSON_Parse(fx) : NULL;
        if (fj)
            cJSON_AddItemToObject(o, "fixes", fj);
        else
            cJSON_AddNullToObject(o, "fixes");
        free(fx);
        cJSON_AddNumberToObject(o, "tube_total_mm", plan.bom.tube_m * 1e3);
        cJSON_AddNumberToObject(o, "tube_mass_kg", plan.bom.tube_kg);
        cJSON_AddNumberToObject(o, "cable_total_mm", plan.bom.cable_m * 1e3);
        cJSON_AddNumberToObject(o, "stability_seconds", t_stab);
        cJSON_AddNumberToObject(o, "plan_seconds", t_plan);
        cJSON_AddNumberToObject(o, "write_seconds", t_write);
        cJSON_AddNumberToObject(o, "exit", rc);
        char *t = cJSON_Print(o);
        if (t) puts(t);
        free(t);
        cJSON_Delete(o);
    } else {
        for (int k = 0; k < plan.n_hazards; k++)
            printf("%s %s: %s\n", tg_fab_severity_name(plan.hazards[k].severity),
                   tg_fab_hazard_name(plan.hazards[k].kind), plan.hazards[k].message);
        char *fx = NULL;
        if (!tg_fab_render_fixes(&plan, "fix: ", &fx, &err)) fputs(fx, stdout);
        free(fx);
        printf("%s: %d tubes (%.3f m, %.2f kg), %d cables (%.3f m cut, %d length groups), %d "
               "holes; %d hazard(s)\nwrote %s (read %s/report.txt first)\n",
               path, plan.n_struts, plan.bom.tube_m, plan.bom.tube_kg, plan.n_cables,
               plan.bom.cable_m, plan.n_groups, plan.n_holes, plan.n_hazards, outdir, outdir);
    }
out:
    tg_fab_plan_free(&plan);
    tg_stability_free(&r);
    tg_structure_free(&s);
    tg_structure_free(&view);
    free(vstress);
    free(anchors);
    free(anchor_text);
    free(name);
    return rc;
}
