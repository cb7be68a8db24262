/* fab_write.c: the output files of a fabrication plan and their atomic folder write
 * (fab.h). Lengths are written in millimetres, angles in degrees, forces in newtons,
 * masses in kilograms; fabrication.json keeps full double precision, the CSV files and
 * the report round to 0.01 mm / 0.01 deg / 0.1 N, which is finer than any workshop tool.
 * Indices are the design file's 0-based ones. */
#define _GNU_SOURCE /* renameat2 (Linux): swap the new folder and the previous one in one step */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fab.h"
#include "print.h"
#include "tg_json.h"
#include "util.h"

#define MM(x) ((x)*1000.0)

static tg_status buf_done(tg_buf *b, char **out, tg_error *err, const char *what)
{
    if (b->failed || !b->data) {
        tg_buf_free(b);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory (%s)", what);
    }
    *out = b->data;
    return TG_OK;
}

static cJSON *num_array2(double a, double b)
{
    cJSON *x = cJSON_CreateArray();
    cJSON_AddItemToArray(x, cJSON_CreateNumber(a));
    cJSON_AddItemToArray(x, cJSON_CreateNumber(b));
    return x;
}

static cJSON *vec_mm(const double v[3])
{
    cJSON *x = cJSON_CreateArray();
    for (int i = 0; i < 3; i++)
        cJSON_AddItemToArray(x, cJSON_CreateNumber(MM(v[i])));
    return x;
}

static cJSON *vec_plain(const double v[3])
{
    cJSON *x = cJSON_CreateArray();
    for (int i = 0; i < 3; i++)
        cJSON_AddItemToArray(x, cJSON_CreateNumber(v[i]));
    return x;
}

static cJSON *index_list(const int *ix, int n)
{
    cJSON *x = cJSON_CreateArray();
    for (int i = 0; i < n; i++)
        if (ix[i] >= 0) cJSON_AddItemToArray(x, cJSON_CreateNumber(ix[i]));
    return x;
}

static const char *end_name(int e)
{
    return e ? "B" : "A";
}

/* A tube-diameter remedy as x[key]: {tube_od_mm, other_errors, other}, null when none */
static void od_remedy(cJSON *x, const char *key, double od, int n_other, const char *other)
{
    if (!(od > 0)) {
        cJSON_AddNullToObject(x, key);
        return;
    }
    cJSON *b = cJSON_AddObjectToObject(x, key);
    cJSON_AddNumberToObject(b, "tube_od_mm", MM(od));
    cJSON_AddNumberToObject(b, "other_errors", n_other);
    cJSON_AddStringToObject(b, "other", other);
}

/* The fixes (fab.h) as a JSON object: lengths in mm, the redesign distance in design
 * units, a remedy not found as null. */
static cJSON *fixes_json(const tg_fab_fixes *fx)
{
    cJSON *x = cJSON_CreateObject();
    cJSON_AddNumberToObject(x, "tube_tube", fx->tube_tube);
    cJSON_AddNumberToObject(x, "cable_tube", fx->cable_tube);
    cJSON_AddNumberToObject(x, "hole_clash", fx->hole_clash);
    od_remedy(x, "thicker_tubes", fx->tube_od_up, fx->up_other_errors, fx->up_other);
    cJSON_AddNumberToObject(x, "strut_buckling", fx->buckling);
    if (fx->tube_wall > 0) {
        cJSON *b = cJSON_AddObjectToObject(x, "thicker_wall");
        cJSON_AddNumberToObject(b, "tube_wall_mm", MM(fx->tube_wall));
        cJSON_AddNumberToObject(b, "other_errors", fx->wall_other_errors);
        cJSON_AddStringToObject(b, "other", fx->wall_other);
    } else {
        cJSON_AddNullToObject(x, "thicker_wall");
    }
    if (!fx->tube_tube && !fx->cable_tube) {
        cJSON_AddNumberToObject(x, "plans", fx->plans);
        return x;
    }
    if (fx->scale_factor > 0) {
        cJSON *b = cJSON_AddObjectToObject(x, "larger_build");
        cJSON_AddNumberToObject(b, "factor", fx->scale_factor);
        cJSON_AddNumberToObject(b, "scale_mm_per_unit", MM(fx->scale));
        cJSON_AddNumberToObject(b, "height_mm", MM(fx->height));
        cJSON_AddNumberToObject(b, "other_errors", fx->scale_other_errors);
        cJSON_AddStringToObject(b, "other", fx->scale_other);
    } else {
        cJSON_AddNullToObject(x, "larger_build");
    }
    od_remedy(x, "thinner_tubes", fx->tube_od, fx->od_other_errors, fx->od_other);
    cJSON_AddNumberToObject(x, "redesign_strut_distance", fx->strut_distance);
    cJSON_AddNumberToObject(x, "plans", fx->plans);
    return x;
}

char *tg_fab_fixes_json(const tg_fab_plan *p)
{
    if (!tg_fab_fixes_any(&p->fixes)) return NULL;
    cJSON *x = fixes_json(&p->fixes);
    char *t = x ? cJSON_PrintUnformatted(x) : NULL;
    cJSON_Delete(x);
    return t;
}

tg_status tg_fab_render_json(const tg_fab_plan *p, const tg_fab_source *src, char **out,
                             tg_error *err)
{
    const tg_fab_parts *q = &p->parts;
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "format", "tensegrity-fabrication");
    cJSON_AddNumberToObject(o, "version", 1);
    cJSON_AddStringToObject(o, "design", src && src->design_path ? src->design_path : "");
    if (src && src->design_name) cJSON_AddStringToObject(o, "name", src->design_name);
    cJSON *u = cJSON_AddObjectToObject(o, "units");
    cJSON_AddStringToObject(u, "length", "mm");
    cJSON_AddStringToObject(u, "angle", "deg");
    cJSON_AddStringToObject(u, "force", "N");
    cJSON_AddStringToObject(u, "mass", "kg");
    cJSON *st = cJSON_AddObjectToObject(o, "stability");
    cJSON_AddStringToObject(st, "class",
                            src && src->stability_class ? src->stability_class : "unknown");
    cJSON_AddBoolToObject(st, "certified", p->certified);
    cJSON_AddBoolToObject(st, "forced", src ? src->forced : 0);
    cJSON *pa = cJSON_AddObjectToObject(o, "parts");
    cJSON_AddNumberToObject(pa, "scale_mm_per_unit", MM(q->scale));
    cJSON_AddNumberToObject(pa, "tube_od_mm", MM(q->tube_od));
    cJSON_AddNumberToObject(pa, "tube_wall_mm", MM(q->tube_wall));
    cJSON_AddNumberToObject(pa, "tube_density_kg_m3", q->tube_density);
    cJSON_AddNumberToObject(pa, "tube_modulus_pa", q->tube_modulus);
    cJSON_AddNumberToObject(pa, "buckling_factor", q->buckling_factor);
    cJSON_AddNumberToObject(pa, "cable_d_mm", MM(q->cable_d));
    cJSON_AddNumberToObject(pa, "cable_modulus_pa", q->cable_modulus);
    cJSON_AddNumberToObject(pa, "cable_area_m2", tg_fab_cable_area(q));
    cJSON_AddNumberToObject(pa, "hole_d_mm", MM(q->hole_d));
    cJSON_AddNumberToObject(pa, "terminal_allowance_mm", MM(q->terminal_allowance));
    cJSON_AddNumberToObject(pa, "loop_allowance_mm", MM(q->loop_allowance));
    cJSON_AddNumberToObject(pa, "edge_distance_mm", MM(q->edge_distance));
    cJSON_AddNumberToObject(pa, "min_ligament_mm", MM(q->min_ligament));
    cJSON_AddNumberToObject(pa, "min_insertion_deg", q->min_insertion_deg);
    cJSON_AddNumberToObject(pa, "clearance_mm", MM(q->clearance));
    cJSON_AddNumberToObject(pa, "pretension_n", q->pretension);
    cJSON_AddNumberToObject(pa, "length_bin_mm", MM(q->length_bin));

    cJSON *hz = cJSON_AddArrayToObject(o, "hazards");
    for (int k = 0; k < p->n_hazards; k++) {
        const tg_fab_hazard *h = &p->hazards[k];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddStringToObject(x, "kind", tg_fab_hazard_name(h->kind));
        cJSON_AddStringToObject(x, "severity", tg_fab_severity_name(h->severity));
        cJSON_AddStringToObject(x, "message", h->message);
        cJSON_AddItemToObject(x, "struts", index_list(h->struts, 2));
        cJSON_AddItemToObject(x, "cables", index_list(h->cables, 2));
        cJSON_AddItemToObject(x, "holes", index_list(h->holes, 2));
        /* value/limit: lengths in mm, angles in degrees, forces in N */
        int angle = h->kind == TG_FAB_LOW_INSERTION,
            force = h->kind == TG_FAB_SLACK_CABLE || h->kind == TG_FAB_LOW_TENSION;
        double f = angle || force ? 1 : 1000;
        cJSON_AddNumberToObject(x, "value", h->value * f);
        cJSON_AddNumberToObject(x, "limit", h->limit * f);
        cJSON_AddItemToArray(hz, x);
    }

    if (tg_fab_fixes_any(&p->fixes)) cJSON_AddItemToObject(o, "fixes", fixes_json(&p->fixes));

    cJSON *ss = cJSON_AddArrayToObject(o, "struts");
    for (int k = 0; k < p->n_struts; k++) {
        const tg_fab_strut *t = &p->struts[k];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddNumberToObject(x, "strut_index", k);
        cJSON_AddStringToObject(x, "label", t->label);
        cJSON_AddItemToObject(x, "nodes", num_array2(t->node[0], t->node[1]));
        cJSON_AddNumberToObject(x, "node_to_node_mm", MM(t->axis_len));
        cJSON_AddItemToObject(x, "extension_mm", num_array2(MM(t->ext[0]), MM(t->ext[1])));
        cJSON_AddNumberToObject(x, "cut_mm", MM(t->cut));
        cJSON_AddNumberToObject(x, "compression_n", t->force);
        cJSON_AddNumberToObject(x, "buckling_load_n", t->buckling_load);
        cJSON_AddItemToObject(x, "reference_direction", vec_plain(t->ref));
        cJSON_AddItemToObject(x, "tube_end_a_mm", vec_mm(t->end_pos[0]));
        cJSON_AddItemToObject(x, "tube_end_b_mm", vec_mm(t->end_pos[1]));
        cJSON *hl = cJSON_AddArrayToObject(x, "holes");
        for (int h = p->strut_first_hole[k]; h < p->strut_first_hole[k + 1]; h++)
            cJSON_AddItemToArray(hl, cJSON_CreateNumber(h));
        cJSON_AddItemToArray(ss, x);
    }

    cJSON *hs = cJSON_AddArrayToObject(o, "holes");
    for (int k = 0; k < p->n_holes; k++) {
        const tg_fab_hole *h = &p->holes[k];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddNumberToObject(x, "hole_index", k);
        cJSON_AddNumberToObject(x, "strut_index", h->strut);
        cJSON_AddStringToObject(x, "strut_label", p->struts[h->strut].label);
        cJSON_AddStringToObject(x, "end", end_name(h->end));
        cJSON_AddNumberToObject(x, "node", h->node);
        cJSON_AddNumberToObject(x, "cable_index", h->cable);
        cJSON_AddStringToObject(x, "cable_label", p->cables[h->cable].label);
        cJSON_AddNumberToObject(x, "from_node_mm", MM(h->from_node));
        cJSON_AddNumberToObject(x, "from_tube_end_mm", MM(h->from_tube_end));
        cJSON_AddNumberToObject(x, "angle_deg", h->angle_deg);
        cJSON_AddNumberToObject(x, "insertion_deg", h->insertion_deg);
        cJSON_AddNumberToObject(x, "cable_axis_deg", h->theta_deg);
        cJSON_AddNumberToObject(x, "drill_tilt_deg", h->tilt_deg);
        cJSON_AddNumberToObject(x, "elongated_mm", MM(h->elongated));
        cJSON_AddItemToObject(x, "position_mm", vec_mm(h->pos));
        cJSON_AddItemToObject(x, "drill_direction", vec_plain(h->dir));
        cJSON_AddItemToArray(hs, x);
    }

    cJSON *cs = cJSON_AddArrayToObject(o, "cables");
    for (int k = 0; k < p->n_cables; k++) {
        const tg_fab_cable *c = &p->cables[k];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddNumberToObject(x, "cable_index", k);
        cJSON_AddStringToObject(x, "label", c->label);
        cJSON_AddItemToObject(x, "nodes", num_array2(c->node[0], c->node[1]));
        cJSON *el = cJSON_AddArrayToObject(x, "end_labels");
        cJSON_AddItemToArray(el, cJSON_CreateString(c->end_label[0]));
        cJSON_AddItemToArray(el, cJSON_CreateString(c->end_label[1]));
        cJSON_AddItemToObject(x, "holes", num_array2(c->hole[0], c->hole[1]));
        cJSON *en = cJSON_AddArrayToObject(x, "ends");
        for (int e = 0; en && e < 2; e++)
            cJSON_AddItemToArray(en, cJSON_CreateString(c->end_name[e]));
        cJSON_AddNumberToObject(x, "node_to_node_mm", MM(c->length));
        cJSON_AddNumberToObject(x, "in_situ_mm", MM(c->in_situ));
        cJSON_AddNumberToObject(x, "wire_in_situ_mm", MM(c->wire));
        cJSON_AddNumberToObject(x, "rest_mm", MM(c->rest));
        cJSON_AddNumberToObject(x, "cut_mm", MM(c->cut));
        cJSON_AddNumberToObject(x, "tension_n", c->tension);
        cJSON_AddNumberToObject(x, "force_density", c->force_density);
        cJSON_AddStringToObject(x, "group", p->groups[c->group].letter);
        cJSON_AddItemToArray(cs, x);
    }

    cJSON *gs = cJSON_AddArrayToObject(o, "groups");
    for (int g = 0; g < p->n_groups; g++) {
        const tg_fab_group *G = &p->groups[g];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddStringToObject(x, "group", G->letter);
        cJSON_AddStringToObject(x, "colour", G->colour);
        cJSON_AddNumberToObject(x, "count", G->count);
        cJSON_AddNumberToObject(x, "min_cut_mm", MM(G->min_cut));
        cJSON_AddNumberToObject(x, "max_cut_mm", MM(G->max_cut));
        cJSON_AddNumberToObject(x, "nominal_cut_mm", MM(G->nominal_cut));
        cJSON *m = cJSON_AddArrayToObject(x, "cables");
        for (int k = 0; k < p->n_cables; k++)
            if (p->cables[k].group == g) cJSON_AddItemToArray(m, cJSON_CreateNumber(k));
        cJSON_AddItemToArray(gs, x);
    }

    const tg_fab_bom *b = &p->bom;
    cJSON *bo = cJSON_AddObjectToObject(o, "bom");
    cJSON_AddNumberToObject(bo, "tubes", b->tubes);
    cJSON_AddNumberToObject(bo, "tube_total_mm", MM(b->tube_m));
    cJSON_AddNumberToObject(bo, "tube_mass_kg", b->tube_kg);
    cJSON_AddNumberToObject(bo, "longest_tube_mm", MM(b->longest_tube_m));
    cJSON_AddNumberToObject(bo, "cables", b->cables);
    cJSON_AddNumberToObject(bo, "cable_total_mm", MM(b->cable_m));
    cJSON_AddNumberToObject(bo, "longest_cable_mm", MM(b->longest_cable_m));
    cJSON_AddNumberToObject(bo, "terminals", b->terminals);
    cJSON_AddNumberToObject(bo, "holes", b->holes);
    cJSON_AddNumberToObject(bo, "bolts", b->bolts);
    cJSON_AddNumberToObject(bo, "length_groups", p->n_groups);
    cJSON_AddNumberToObject(bo, "max_tension_n", b->max_tension_n);
    cJSON_AddNumberToObject(bo, "max_compression_n", b->max_compression_n);

    char *t = cJSON_Print(o);
    cJSON_Delete(o);
    if (!t) return tg_error_set(err, TG_ERR_NOMEM, "out of memory (fabrication.json)");
    size_t n = strlen(t);
    char *w = realloc(t, n + 2);
    if (!w) {
        free(t);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory (fabrication.json)");
    }
    w[n] = '\n';
    w[n + 1] = 0;
    *out = w;
    return TG_OK;
}

tg_status tg_fab_render_struts_csv(const tg_fab_plan *p, char **out, tg_error *err)
{
    tg_buf b = {0};
    tg_buf_printf(&b, "strut_index,label,node_a,node_b,node_to_node_mm,extension_a_mm,"
                      "extension_b_mm,cut_mm,holes_a,holes_b,compression_n\n");
    for (int k = 0; k < p->n_struts; k++) {
        const tg_fab_strut *t = &p->struts[k];
        tg_buf_printf(&b, "%d,%s,%d,%d,%.2f,%.2f,%.2f,%.2f,%d,%d,%.1f\n", k, t->label, t->node[0],
                      t->node[1], MM(t->axis_len), MM(t->ext[0]), MM(t->ext[1]), MM(t->cut),
                      t->n_holes[0], t->n_holes[1], t->force);
    }
    return buf_done(&b, out, err, "struts.csv");
}

tg_status tg_fab_render_cables_csv(const tg_fab_plan *p, char **out, tg_error *err)
{
    tg_buf b = {0};
    tg_buf_printf(&b, "cable_index,label,group,colour,end_a,end_b,node_a,node_b,"
                      "node_to_node_mm,in_situ_mm,wire_in_situ_mm,rest_mm,cut_mm,tension_n\n");
    for (int k = 0; k < p->n_cables; k++) {
        const tg_fab_cable *c = &p->cables[k];
        const tg_fab_group *g = &p->groups[c->group];
        tg_buf_printf(&b, "%d,%s,%s,%s,%s,%s,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.1f\n", k, c->label,
                      g->letter, g->colour, c->end_name[0], c->end_name[1], c->node[0], c->node[1],
                      MM(c->length), MM(c->in_situ), MM(c->wire), MM(c->rest), MM(c->cut),
                      c->tension);
    }
    return buf_done(&b, out, err, "cables.csv");
}

tg_status tg_fab_render_holes_csv(const tg_fab_plan *p, char **out, tg_error *err)
{
    tg_buf b = {0};
    tg_buf_printf(&b, "hole_index,strut_index,strut_label,end,node,cable_index,cable_label,"
                      "from_tube_end_mm,from_node_mm,angle_deg,insertion_deg,drill_tilt_deg,"
                      "elongated_mm\n");
    for (int k = 0; k < p->n_holes; k++) {
        const tg_fab_hole *h = &p->holes[k];
        tg_buf_printf(&b, "%d,%d,%s,%s,%d,%d,%s,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n", k, h->strut,
                      p->struts[h->strut].label, end_name(h->end), h->node, h->cable,
                      p->cables[h->cable].label, MM(h->from_tube_end), MM(h->from_node),
                      h->angle_deg, h->insertion_deg, h->tilt_deg, MM(h->elongated));
    }
    return buf_done(&b, out, err, "holes.csv");
}

tg_status tg_fab_render_bom_csv(const tg_fab_plan *p, char **out, tg_error *err)
{
    const tg_fab_parts *q = &p->parts;
    const tg_fab_bom *m = &p->bom;
    tg_buf b = {0};
    tg_buf_printf(&b, "item,quantity,unit,description\n");
    tg_buf_printf(&b, "tube,%d,pieces,\"OD %.1f mm, wall %.1f mm, longest %.1f mm\"\n", m->tubes,
                  MM(q->tube_od), MM(q->tube_wall), MM(m->longest_tube_m));
    tg_buf_printf(&b, "tube length,%.3f,m,total of the cut lengths (no saw kerf)\n", m->tube_m);
    tg_buf_printf(&b, "tube mass,%.2f,kg,\"density %.0f kg/m^3\"\n", m->tube_kg, q->tube_density);
    tg_buf_printf(&b, "cable,%d,pieces,\"d %.1f mm, longest cut %.1f mm, %d length groups\"\n",
                  m->cables, MM(q->cable_d), MM(m->longest_cable_m), p->n_groups);
    tg_buf_printf(&b, "cable length,%.3f,m,total of the cut lengths\n", m->cable_m);
    tg_buf_printf(&b, "cable terminal,%d,pieces,\"two per cable, %.1f mm allowance each\"\n",
                  m->terminals, MM(q->terminal_allowance));
    tg_buf_printf(&b, "hole,%d,holes,\"diameter %.1f mm\"\n", m->holes, MM(q->hole_d));
    tg_buf_printf(&b, "bent bolt,%d,pieces,one per hole\n", m->bolts);
    return buf_done(&b, out, err, "bom.csv");
}

/* The fixes of p (fab.h) as lines, each started with lead. */
static void fixes_lines(tg_buf *b, const tg_fab_plan *p, const char *lead)
{
    const tg_fab_fixes *f = &p->fixes;
    if (!tg_fab_fixes_any(f)) return;
    if (f->hole_clash) {
        tg_buf_printf(b,
                      "%s%d hole clash error(s); what clears them (checked by planning again):\n",
                      lead, f->hole_clash);
        if (f->tube_od_up > 0)
            tg_buf_printf(b, "%s  - with tubes of %.1f mm OD or thicker: --tube-od %.1fmm%s%s%s\n",
                          lead, MM(f->tube_od_up), MM(f->tube_od_up),
                          f->up_other_errors ? "; that plan still has " : "",
                          f->up_other_errors ? f->up_other : "",
                          f->up_other_errors ? " error(s)" : "");
        else
            tg_buf_printf(b, "%s  - no tube up to %g times as thick clears them\n", lead,
                          TG_FAB_FIX_MAX_OD);
    }
    if (f->buckling) {
        tg_buf_printf(b, "%s%d buckling tube(s); what clears them (checked by planning again):\n",
                      lead, f->buckling);
        if (f->tube_wall > 0)
            tg_buf_printf(b, "%s  - a wall of %.1f mm or thicker: --tube-wall %.1fmm%s%s%s\n", lead,
                          MM(f->tube_wall), MM(f->tube_wall),
                          f->wall_other_errors ? "; that plan still has " : "",
                          f->wall_other_errors ? f->wall_other : "",
                          f->wall_other_errors ? " error(s)" : "");
        else
            tg_buf_printf(
                b, "%s  - no wall up to a solid tube of this diameter: a larger --tube-od\n", lead);
    }
    if (!f->tube_tube && !f->cable_tube) return;
    tg_buf_printf(b,
                  "%s%d tube/cable contact error(s); what clears them (each remedy checked by "
                  "planning again):\n",
                  lead, f->tube_tube + f->cable_tube);
    if (f->scale_factor > 0) {
        char h[48] = "";
        if (f->height > 0) snprintf(h, sizeof h, ", i.e. --height %.4fm", f->height);
        tg_buf_printf(
            b, "%s  - built %.2f times larger: --scale %.2fmm (per design unit)%s%s%s%s\n", lead,
            f->scale_factor, MM(f->scale), h, f->scale_other_errors ? "; that plan still has " : "",
            f->scale_other_errors ? f->scale_other : "", f->scale_other_errors ? " error(s)" : "");
    } else
        tg_buf_printf(b, "%s  - no build up to %g times larger clears them\n", lead,
                      TG_FAB_FIX_MAX_SCALE);
    if (f->tube_od > 0)
        tg_buf_printf(b, "%s  - with tubes of %.1f mm OD or thinner: --tube-od %.1fmm%s%s%s\n",
                      lead, MM(f->tube_od), MM(f->tube_od),
                      f->od_other_errors ? "; that plan still has " : "",
                      f->od_other_errors ? f->od_other : "", f->od_other_errors ? " error(s)" : "");
    else
        tg_buf_printf(b,
                      "%s  - no thinner tube the parts allow (wider than its holes) clears "
                      "them\n",
                      lead);
    if (f->tube_tube)
        tg_buf_printf(b,
                      "%s  - or a redesign keeping strut axes %.4g design units apart (2r + "
                      "clearance): design --min-strut-distance %.4g --keep-strut-distance "
                      "(not checked here)\n",
                      lead, f->strut_distance, f->strut_distance);
}

tg_status tg_fab_render_fixes(const tg_fab_plan *p, const char *lead, char **out, tg_error *err)
{
    tg_buf b = {0};
    fixes_lines(&b, p, lead ? lead : "");
    if (!b.data) tg_buf_printf(&b, "%s", "");
    return buf_done(&b, out, err, "the fixes");
}

tg_status tg_fab_render_report(const tg_fab_plan *p, const tg_fab_source *src, char **out,
                               tg_error *err)
{
    const tg_fab_parts *q = &p->parts;
    const tg_fab_bom *m = &p->bom;
    tg_buf b = {0};
    tg_buf_printf(&b, "Fabrication report: %s\n", src && src->design_path ? src->design_path : "");
    if (src && src->design_name) tg_buf_printf(&b, "Design: %s\n", src->design_name);
    tg_buf_printf(&b, "Stability: %s%s\n\n",
                  src && src->stability_class ? src->stability_class : "unknown",
                  p->certified ? " (certified)" : " (NOT certified)");
    int ne = tg_fab_plan_errors(p);
    if (p->n_hazards == 0) {
        tg_buf_printf(&b, "HAZARDS: none\n\n");
    } else {
        tg_buf_printf(&b, "HAZARDS: %d (%d errors, %d warnings) - read before drilling\n",
                      p->n_hazards, ne, p->n_hazards - ne);
        for (int k = 0; k < p->n_hazards; k++)
            tg_buf_printf(&b, "  %-7s %-16s %s\n", tg_fab_severity_name(p->hazards[k].severity),
                          tg_fab_hazard_name(p->hazards[k].kind), p->hazards[k].message);
        tg_buf_printf(&b, "\n");
        if (tg_fab_fixes_any(&p->fixes)) {
            fixes_lines(&b, p, "");
            tg_buf_printf(&b, "\n");
        }
    }
    tg_buf_printf(&b, "Totals\n");
    tg_buf_printf(&b, "  tubes:     %d, %.3f m in total, %.2f kg, longest %.1f mm\n", m->tubes,
                  m->tube_m, m->tube_kg, MM(m->longest_tube_m));
    tg_buf_printf(&b,
                  "  cables:    %d, %.3f m of wire cut in total, longest cut %.1f mm, %d "
                  "length groups\n",
                  m->cables, m->cable_m, MM(m->longest_cable_m), p->n_groups);
    tg_buf_printf(&b, "  holes:     %d (one bent bolt each), terminals: %d\n", m->holes,
                  m->terminals);
    tg_buf_printf(&b, "  forces:    max cable tension %.1f N, max strut compression %.1f N\n\n",
                  m->max_tension_n, m->max_compression_n);
    tg_buf_printf(&b,
                  "Parts: tube OD %.1f mm wall %.1f mm; cable d %.1f mm, E %.3g Pa, metallic "
                  "area %.3g m^2;\n  hole %.1f mm; terminal %.1f mm and loop %.1f mm per end; "
                  "edge distance %.1f mm;\n  ligament %.1f mm; min insertion %.1f deg; "
                  "clearance %.1f mm; pretension %.1f N;\n  scale %.6g mm per design unit\n\n",
                  MM(q->tube_od), MM(q->tube_wall), MM(q->cable_d), q->cable_modulus,
                  tg_fab_cable_area(q), MM(q->hole_d), MM(q->terminal_allowance),
                  MM(q->loop_allowance), MM(q->edge_distance), MM(q->min_ligament),
                  q->min_insertion_deg, MM(q->clearance), q->pretension, MM(q->scale));
    tg_buf_printf(&b,
                  "Cut the CUT length, never the in-situ length: the wire stretches under "
                  "tension\nand the terminals take %.1f mm at each end.\n\n",
                  MM(q->terminal_allowance));
    tg_buf_printf(&b, "Length groups (cut within %.1f mm of the group's shortest)\n",
                  MM(q->length_bin));
    for (int g = 0; g < p->n_groups; g++)
        tg_buf_printf(&b, "  %-3s %s  %3d cables, cut %.1f .. %.1f mm\n", p->groups[g].letter,
                      p->groups[g].colour, p->groups[g].count, MM(p->groups[g].min_cut),
                      MM(p->groups[g].max_cut));
    tg_buf_printf(&b, "\nTubes (mm)\n  label  cut       node-to-node  ext A   ext B   holes\n");
    for (int k = 0; k < p->n_struts; k++) {
        const tg_fab_strut *t = &p->struts[k];
        tg_buf_printf(&b, "  %-6s %-9.1f %-13.1f %-7.1f %-7.1f %d+%d\n", t->label, MM(t->cut),
                      MM(t->axis_len), MM(t->ext[0]), MM(t->ext[1]), t->n_holes[0], t->n_holes[1]);
    }
    tg_buf_printf(&b, "\nCables (mm, N)\n  label  group  cut       wire in situ  in situ   "
                      "tension  ends\n");
    for (int k = 0; k < p->n_cables; k++) {
        const tg_fab_cable *c = &p->cables[k];
        tg_buf_printf(&b, "  %-6s %-6s %-9.1f %-13.1f %-9.1f %-8.1f %s, %s\n", c->label,
                      p->groups[c->group].letter, MM(c->cut), MM(c->wire), MM(c->in_situ),
                      c->tension, c->end_name[0], c->end_name[1]);
    }
    tg_buf_printf(&b, "\nAngles are measured around each tube from its reference line (see "
                      "README), clockwise\nlooking from end A towards end B; distances from the "
                      "cut tube end. Details: holes.csv.\n");
    return buf_done(&b, out, err, "report.txt");
}

/* ---- the atomic folder ------------------------------------------------------------- */

static const char *const OUTPUTS[] = {"fabrication.json", "struts.csv", "cables.csv",
                                      "holes.csv",        "bom.csv",    "report.txt",
                                      "cut-sheets.pdf",   "labels.pdf", "preview.glb"};
#define N_PLAN_OUTPUTS 6
#define N_OUTPUTS (sizeof OUTPUTS / sizeof OUTPUTS[0])

/* Remove a folder holding only regular files (ours); best effort on cleanup paths. */
static int remove_flat_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    struct dirent *e;
    int rc = 0;
    size_t dl = strlen(dir);
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *path = malloc(dl + strlen(e->d_name) + 2);
        if (!path) {
            rc = -1;
            continue;
        }
        sprintf(path, "%s/%s", dir, e->d_name);
        if (unlink(path) != 0) rc = -1;
        free(path);
    }
    closedir(d);
    if (rmdir(dir) != 0) rc = -1;
    return rc;
}

/* 0: dir absent; 1: replaceable (empty, or a previous output without sub-folders);
 * -1: refuse (message in err). */
static int check_target(const char *dir, tg_error *err)
{
    struct stat sb;
    if (lstat(dir, &sb) != 0) {
        if (errno == ENOENT) return 0;
        tg_error_set(err, TG_ERR_IO, "%s: %s", dir, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(sb.st_mode)) {
        tg_error_set(err, TG_ERR_INVALID, "%s exists and is not a folder; not replacing it", dir);
        return -1;
    }
    DIR *d = opendir(dir);
    if (!d) {
        tg_error_set(err, TG_ERR_IO, "%s: %s", dir, strerror(errno));
        return -1;
    }
    int entries = 0, ours = 0, subdir = 0;
    struct dirent *e;
    size_t dl = strlen(dir);
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        entries++;
        if (!strcmp(e->d_name, "fabrication.json")) ours = 1;
        char *path = malloc(dl + strlen(e->d_name) + 2);
        if (!path) continue;
        sprintf(path, "%s/%s", dir, e->d_name);
        struct stat eb;
        if (lstat(path, &eb) != 0 || !S_ISREG(eb.st_mode)) subdir = 1;
        free(path);
    }
    closedir(d);
    if (entries == 0 || (ours && !subdir)) return 1;
    tg_error_set(err, TG_ERR_INVALID,
                 "%s is a folder that is not a previous fabrication output (%s); not "
                 "replacing it: choose a new -o folder",
                 dir, subdir ? "it holds sub-folders or special files" : "no fabrication.json");
    return -1;
}

tg_status tg_fab_write_dir(const tg_fab_plan *p, const tg_fab_source *src, const char *dir,
                           const tg_fab_print_options *print, tg_error *err)
{
    if (!dir || !*dir) return tg_error_set(err, TG_ERR_INVALID, "no output folder given");
    size_t dl = strlen(dir);
    while (dl > 1 && dir[dl - 1] == '/')
        dl--;
    char *target = malloc(dl + 1), *tmp = malloc(dl + 40), *old = malloc(dl + 40);
    char *path = malloc(dl + 64);
    char *texts[N_OUTPUTS] = {0};
    size_t lens[N_OUTPUTS] = {0};
    const size_t n_out = print && print->enabled ? N_OUTPUTS : N_PLAN_OUTPUTS;
    tg_status st = TG_OK;
    if (!target || !tmp || !old || !path) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto out;
    }
    memcpy(target, dir, dl);
    target[dl] = 0;
    int exists = check_target(target, err);
    if (exists < 0) {
        st = err ? err->status : TG_ERR_INVALID;
        goto out;
    }
    /* Render everything before touching the disk. */
    if ((st = tg_fab_render_json(p, src, &texts[0], err)) ||
        (st = tg_fab_render_struts_csv(p, &texts[1], err)) ||
        (st = tg_fab_render_cables_csv(p, &texts[2], err)) ||
        (st = tg_fab_render_holes_csv(p, &texts[3], err)) ||
        (st = tg_fab_render_bom_csv(p, &texts[4], err)) ||
        (st = tg_fab_render_report(p, src, &texts[5], err)))
        goto out;
    for (size_t k = 0; k < N_PLAN_OUTPUTS; k++)
        lens[k] = strlen(texts[k]);
    if (n_out > N_PLAN_OUTPUTS &&
        ((st = tg_fab_render_cut_sheets(p, src, print->paper, (unsigned char **)&texts[6], &lens[6],
                                        err)) ||
         (st = tg_fab_render_labels(p, &print->labels, (unsigned char **)&texts[7], &lens[7],
                                    err)) ||
         (st = tg_fab_render_glb(p, (unsigned char **)&texts[8], &lens[8], err))))
        goto out;
    tg_remove_stale_temps(target); /* what a killed run left (util.h) */
    tg_temp_template(tmp, target, "tmp");
    if (!mkdtemp(tmp)) {
        st = tg_error_set(err, TG_ERR_IO, "%s: cannot create a temporary folder beside it: %s",
                          target, strerror(errno));
        goto out;
    }
    /* mkdtemp makes 0700; the package is an ordinary folder. */
    mode_t um = umask(0);
    umask(um);
    chmod(tmp, 0777 & ~um);
    for (size_t k = 0; k < n_out; k++) {
        sprintf(path, "%s/%s", tmp, OUTPUTS[k]);
        if ((st = tg_write_file_atomic(path, texts[k], lens[k], err))) {
            remove_flat_dir(tmp);
            goto out;
        }
    }
#ifdef RENAME_EXCHANGE
    /* Swap atomically where the file system can: there is then no instant at which dir is
     * missing, even if the process is killed (SIGKILL) between two renames. */
    if (exists && renameat2(AT_FDCWD, tmp, AT_FDCWD, target, RENAME_EXCHANGE) == 0) {
        remove_flat_dir(tmp); /* now the previous output */
        goto out;
    }
#endif
    if (exists) {
        tg_temp_template(old, target, "old");
        if (!mkdtemp(old) || rmdir(old) != 0 || rename(target, old) != 0) {
            st = tg_error_set(err, TG_ERR_IO, "%s: cannot move the previous output aside: %s",
                              target, strerror(errno));
            remove_flat_dir(tmp);
            goto out;
        }
    }
    if (rename(tmp, target) != 0) {
        st = tg_error_set(err, TG_ERR_IO, "%s: cannot rename the new output into place: %s", target,
                          strerror(errno));
        if (exists) rename(old, target);
        remove_flat_dir(tmp);
        goto out;
    }
    if (exists) remove_flat_dir(old);
out:
    for (size_t k = 0; k < N_OUTPUTS; k++)
        free(texts[k]);
    free(target);
    free(tmp);
    free(old);
    free(path);
    return st;
}
