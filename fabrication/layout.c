/* layout.c: page plans, template pieces, the scale bar and sticker-sheet templates
 * (print.h). Pure arithmetic and JSON reading: no drawing, no I/O. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "print.h"
#include "tg_json.h"

void tg_fab_paper_size(tg_fab_paper paper, double *w_mm, double *h_mm)
{
    if (paper == TG_PAPER_LETTER) {
        *w_mm = 215.9;
        *h_mm = 279.4;
    } else {
        *w_mm = 210;
        *h_mm = 297;
    }
}

double tg_fab_template_width(tg_fab_paper paper)
{
    double w, h;
    tg_fab_paper_size(paper, &w, &h);
    return h - 2 * TG_FAB_PAGE_MARGIN_MM; /* landscape: the long side is the width */
}

int tg_fab_template_pieces(const tg_fab_parts *parts, tg_fab_paper paper)
{
    double circ = M_PI * parts->tube_od * 1000;
    int n = (int)ceil(circ / tg_fab_template_width(paper) - 1e-9);
    return n < 1 ? 1 : n;
}

int tg_fab_cover_fix_lines(const tg_fab_plan *p)
{
    const tg_fab_fixes *f = &p->fixes;
    if (!tg_fab_fixes_any(f)) return 0;
    /* larger build and thinner tubes (found or not), redesign; thicker tubes; thicker wall */
    return (f->tube_tube || f->cable_tube ? 2 + (f->tube_tube > 0) : 0) + (f->hole_clash > 0) +
           (f->buckling > 0);
}

int tg_fab_cover_hazards(const tg_fab_plan *p)
{
    return TG_FAB_COVER_HAZARDS - tg_fab_cover_fix_lines(p);
}

void tg_fab_page_plan_of(const tg_fab_plan *p, tg_fab_paper paper, tg_fab_page_plan *out)
{
    memset(out, 0, sizeof *out);
    int cover = tg_fab_cover_hazards(p);
    int extra = p->n_hazards > cover ? p->n_hazards - cover : 0;
    out->cover = 1 + (extra + TG_FAB_MORE_HAZARDS - 1) / TG_FAB_MORE_HAZARDS;
    out->strut_pages = p->n_struts;
    out->template_pieces = tg_fab_template_pieces(&p->parts, paper);
    out->template_pages = 2 * p->n_struts * out->template_pieces;
    /* cables are listed group by group: each group takes a header row */
    int rows = p->n_cables + p->n_groups;
    out->cable_pages = rows ? (rows + TG_FAB_CABLE_ROWS - 1) / TG_FAB_CABLE_ROWS : 0;
    out->total = out->cover + out->strut_pages + out->template_pages + out->cable_pages;
}

void tg_fab_scale_bar(tg_fab_paper paper, double *x0, double *x1, double *y)
{
    double w, h;
    tg_fab_paper_size(paper, &w, &h);
    (void)h;
    /* landscape: page height is the portrait width; bar 10 mm above the bottom margin */
    *x0 = TG_FAB_PAGE_MARGIN_MM * TG_MM_TO_PT;
    *x1 = (TG_FAB_PAGE_MARGIN_MM + 100) * TG_MM_TO_PT;
    *y = (TG_FAB_PAGE_MARGIN_MM + 4) * TG_MM_TO_PT;
}

void tg_label_slot(const tg_label_template *t, int k, double *x, double *y)
{
    int row = k / t->columns, col = k % t->columns;
    *x = t->margin_left + col * (t->label_w + t->gap_x);
    *y = t->margin_top + row * (t->label_h + t->gap_y);
}

/* Rounding slack when comparing template rectangles: templates are given to 0.001 mm. */
#define LABEL_EPS 1e-6

tg_status tg_label_template_check(const tg_label_template *t, tg_error *err)
{
    /* every comparison is written so that NaN fails it; infinity fails isfinite (a fuzz
     * finding: an infinite label width gave 0 * inf = NaN slot positions, which passed) */
    const double sz[8] = {t->label_w,     t->label_h,    t->page_w, t->page_h,
                          t->margin_left, t->margin_top, t->gap_x,  t->gap_y};
    int bad = 0;
    for (int q = 0; q < 8; q++)
        bad |= !isfinite(sz[q]) || !(sz[q] >= 0) || (q < 4 && !(sz[q] > 0));
    if (t->rows < 1 || t->columns < 1 || bad)
        return tg_error_set(err, TG_ERR_INVALID,
                            "label template %s: sizes must be positive, gaps and margins not "
                            "negative, rows and columns at least 1",
                            t->name);
    int n = t->rows * t->columns;
    for (int k = 0; k < n; k++) {
        double x, y;
        tg_label_slot(t, k, &x, &y);
        if (!(x >= -LABEL_EPS) || !(y >= -LABEL_EPS) ||
            !(x + t->label_w <= t->page_w + LABEL_EPS) ||
            !(y + t->label_h <= t->page_h + LABEL_EPS))
            return tg_error_set(err, TG_ERR_INVALID,
                                "label template %s: label %d (row %d, column %d) crosses the "
                                "page edge",
                                t->name, k + 1, k / t->columns + 1, k % t->columns + 1);
        /* The slots form a regular grid, so a label can only overlap its left and upper
         * neighbours: checking those keeps this linear (all pairs took minutes for a
         * 1000 x 1000 sheet - a fuzz finding, tests/fuzz/crashes/label_template/). */
        int nb[2] = {k % t->columns ? k - 1 : -1, k - t->columns};
        for (int q = 0; q < 2; q++) {
            int j = nb[q];
            if (j < 0) continue;
            double x2, y2;
            tg_label_slot(t, j, &x2, &y2);
            if (x < x2 + t->label_w - LABEL_EPS && x2 < x + t->label_w - LABEL_EPS &&
                y < y2 + t->label_h - LABEL_EPS && y2 < y + t->label_h - LABEL_EPS)
                return tg_error_set(err, TG_ERR_INVALID,
                                    "label template %s: labels %d and %d overlap", t->name, j + 1,
                                    k + 1);
        }
    }
    return TG_OK;
}

/* A length field given as key_mm or key_in. */
static tg_status get_len(const cJSON *o, const char *key, int required, double *out,
                         const char *name, tg_error *err)
{
    char k[64];
    snprintf(k, sizeof k, "%s_mm", key);
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    double f = 1;
    if (!v) {
        snprintf(k, sizeof k, "%s_in", key);
        v = cJSON_GetObjectItemCaseSensitive(o, k);
        f = 25.4;
    }
    if (!v) {
        if (!required) {
            *out = 0;
            return TG_OK;
        }
        return tg_error_set(err, TG_ERR_INVALID, "label template %s: missing \"%s_mm\" (or _in)",
                            name, key);
    }
    if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble))
        return tg_error_set(err, TG_ERR_INVALID, "label template %s: \"%s\" must be a number", name,
                            k);
    *out = v->valuedouble * f;
    if (!isfinite(*out))
        return tg_error_set(err, TG_ERR_INVALID, "label template %s: \"%s\" is out of range (%g)",
                            name, k, v->valuedouble);
    return TG_OK;
}

tg_status tg_label_template_parse(const char *text, size_t len, const char *name,
                                  tg_label_template *t, tg_error *err)
{
    memset(t, 0, sizeof *t);
    cJSON *o = NULL;
    tg_status st = tg_json_parse(text, len, name, &o, err);
    if (st) return st;
    if (!cJSON_IsObject(o)) {
        cJSON_Delete(o);
        return tg_error_set(err, TG_ERR_INVALID, "label template %s: not a JSON object", name);
    }
    const cJSON *nm = cJSON_GetObjectItemCaseSensitive(o, "name");
    snprintf(t->name, sizeof t->name, "%s", cJSON_IsString(nm) ? nm->valuestring : name);
    if ((st = get_len(o, "page_width", 1, &t->page_w, name, err)) ||
        (st = get_len(o, "page_height", 1, &t->page_h, name, err)) ||
        (st = get_len(o, "margin_left", 1, &t->margin_left, name, err)) ||
        (st = get_len(o, "margin_top", 1, &t->margin_top, name, err)) ||
        (st = get_len(o, "label_width", 1, &t->label_w, name, err)) ||
        (st = get_len(o, "label_height", 1, &t->label_h, name, err)) ||
        (st = get_len(o, "gap_x", 0, &t->gap_x, name, err)) ||
        (st = get_len(o, "gap_y", 0, &t->gap_y, name, err))) {
        cJSON_Delete(o);
        return st;
    }
    const char *ik[2] = {"rows", "columns"};
    int *iv[2] = {&t->rows, &t->columns};
    for (int i = 0; i < 2; i++) {
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, ik[i]);
        if (!cJSON_IsNumber(v) || v->valuedouble != floor(v->valuedouble) || v->valuedouble < 1 ||
            v->valuedouble > 1000) {
            cJSON_Delete(o);
            return tg_error_set(err, TG_ERR_INVALID,
                                "label template %s: \"%s\" must be an integer from 1 to 1000", name,
                                ik[i]);
        }
        *iv[i] = (int)v->valuedouble;
    }
    cJSON_Delete(o);
    return tg_label_template_check(t, err);
}
