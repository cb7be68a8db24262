/* print.h: the printed and 3D outputs of a fabrication plan (fab.h): cut-sheets.pdf with
 * 1:1 drilling templates, labels.pdf from a sticker-sheet template, preview.glb.
 *
 * In:  a tg_fab_plan, a paper size, a label template (templates/labels/ JSON files).
 * Out: whole files as malloc'd byte buffers (caller frees), written by tg_fab_write_dir.
 * Layout (layout.c) is pure arithmetic, kept apart so that tests can check the page plan,
 * the scale bar and the label grid without reading a PDF. fab_pdf.c is the only file that
 * includes libharu; gltf_tiny.cpp the only one that includes tinygltf (behind
 * gltf_tiny.h).
 *
 * Drilling templates (one per tube end, landscape pages, 1:1): the unrolled outer surface,
 * pi x OD wide, the tube-end line at the bottom, the reference line (0 deg) at the left
 * edge. Printed side out, tube end flush with the line: for end A the angle grows to the
 * right, for end B to the left, which is the plan's angle (clockwise looking from A to B)
 * seen from outside the tube with that end down. A hole is drawn at arc r x angle from
 * the reference line and from_tube_end above the end line. A template wider than the
 * printable width is split over pages, each piece marked with its range.
 */
#ifndef TG_FAB_PRINT_H
#define TG_FAB_PRINT_H

#include <stddef.h>

#include "fab.h"

typedef enum tg_fab_paper { TG_PAPER_A4, TG_PAPER_LETTER } tg_fab_paper;

/* Page size in mm, portrait. */
void tg_fab_paper_size(tg_fab_paper paper, double *w_mm, double *h_mm);

#define TG_MM_TO_PT (72.0 / 25.4)
#define TG_FAB_PAGE_MARGIN_MM 12.0

/* ---- label templates (JSON, see templates/labels/) --------------------------------- */

typedef struct tg_label_template {
    char name[64];
    double page_w, page_h;          /* mm */
    double margin_left, margin_top; /* mm, to the first label's top-left corner */
    double label_w, label_h;        /* mm */
    double gap_x, gap_y;            /* mm between labels */
    int rows, columns;
} tg_label_template;

/* Parse a template: {"name", "page_width_mm", "page_height_mm", "margin_left_mm",
 * "margin_top_mm", "label_width_mm", "label_height_mm", "gap_x_mm", "gap_y_mm", "rows",
 * "columns"}; lengths may also be given in inches with the suffix "_in" instead of
 * "_mm". Checks the layout (tg_label_template_check). `name` is used in messages. */
tg_status tg_label_template_parse(const char *text, size_t len, const char *name,
                                  tg_label_template *t, tg_error *err);

/* Top-left corner (mm from the page's top-left) of label slot k (0 .. rows*columns-1),
 * row by row. */
void tg_label_slot(const tg_label_template *t, int k, double *x, double *y);

/* TG_ERR_INVALID unless every label lies on the page and no two overlap. */
tg_status tg_label_template_check(const tg_label_template *t, tg_error *err);

/* Labels of a plan: one per strut end, then one per cable end. */
static inline int tg_fab_label_count(const tg_fab_plan *p)
{
    return 2 * p->n_struts + 2 * p->n_cables;
}

/* ---- cut sheets -------------------------------------------------------------------- */

typedef struct tg_fab_page_plan {
    int cover;           /* 1, plus hazard continuation pages */
    int strut_pages;     /* one per strut */
    int template_pieces; /* pages per tube-end template */
    int template_pages;  /* 2 * n_struts * template_pieces */
    int cable_pages;
    int total;
} tg_fab_page_plan;

/* Printable width (mm) of a landscape template page, and the number of pieces of one
 * template (ceil(pi OD / width)). */
double tg_fab_template_width(tg_fab_paper paper);
int tg_fab_template_pieces(const tg_fab_parts *parts, tg_fab_paper paper);

/* Cable rows per cable page and hazard lines per cover / continuation page. */
#define TG_FAB_CABLE_ROWS 34
#define TG_FAB_COVER_HAZARDS 14
#define TG_FAB_MORE_HAZARDS 48

/* The cover's fix lines (the checked remedies of tg_fab_find_fixes, one per line: 0-3) and
 * the hazard lines left on it beside them. */
int tg_fab_cover_fix_lines(const tg_fab_plan *p);
int tg_fab_cover_hazards(const tg_fab_plan *p);

void tg_fab_page_plan_of(const tg_fab_plan *p, tg_fab_paper paper, tg_fab_page_plan *out);

/* The 100 mm scale bar of a template page, in PDF points (origin bottom-left of the
 * landscape page): from (x0, y) to (x1, y). x1 - x0 = 100 mm x 72 / 25.4. */
void tg_fab_scale_bar(tg_fab_paper paper, double *x0, double *x1, double *y);

/* The PDF line width that marks the scale bar's stroke (tests find it in the page). */
#define TG_FAB_SCALE_BAR_WIDTH 0.77

tg_status tg_fab_render_cut_sheets(const tg_fab_plan *p, const tg_fab_source *src,
                                   tg_fab_paper paper, unsigned char **out, size_t *len,
                                   tg_error *err);
tg_status tg_fab_render_labels(const tg_fab_plan *p, const tg_label_template *t,
                               unsigned char **out, size_t *len, tg_error *err);

/* ---- preview.glb ------------------------------------------------------------------- */

/* glTF 2.0 binary, metres, +Y up: a design point (x, y, z) becomes (x, z, -y) (a rotation
 * of -90 degrees about x, so handedness is kept). Nodes: one per tube ("S01"), cable
 * ("C001") and hole ("S01-A C001"), in that order, each with extras (role, index,
 * lengths in mm, tension, group); materials "strut", "cable", "hazard" (any part named
 * by an error hazard), "hole". */
tg_status tg_fab_render_glb(const tg_fab_plan *p, unsigned char **out, size_t *len, tg_error *err);

/* ---- what tg_fab_write_dir writes besides the plan files ---------------------------- */

typedef struct tg_fab_print_options {
    int enabled; /* 0: only the plan files of fab.h */
    tg_fab_paper paper;
    tg_label_template labels;
} tg_fab_print_options;

#endif
