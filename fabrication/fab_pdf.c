/* fab_pdf.c: cut-sheets.pdf and labels.pdf with libharu (Debian libhpdf-dev); the only
 * file that includes <hpdf.h>. Layout numbers come from layout.c (print.h).
 * Text is real text in the standard Helvetica fonts (searchable, WinAnsi: ASCII only,
 * so "->" stands for the arrow of the cable-end labels). Drawing is in millimetres from
 * the page's top-left corner, converted here to PDF points from the bottom-left. libharu
 * reports errors through a callback: the first one is kept and the render fails with it. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hpdf.h>

#include "fab_geom.h"
#include "print.h"

typedef struct pdfctx {
    HPDF_Doc pdf;
    HPDF_Page page;
    HPDF_Font font, bold;
    double pw, ph; /* page size, mm */
    int failed;
    unsigned long code, detail;
} pdfctx;

static void on_error(HPDF_STATUS code, HPDF_STATUS detail, void *user)
{
    pdfctx *c = user;
    if (!c->failed) {
        c->failed = 1;
        c->code = (unsigned long)code;
        c->detail = (unsigned long)detail;
    }
}

#define K TG_MM_TO_PT
static HPDF_REAL X(double mm)
{
    return (HPDF_REAL)(mm * K);
}
static HPDF_REAL Y(const pdfctx *c, double mm)
{
    return (HPDF_REAL)((c->ph - mm) * K);
}

static void new_page(pdfctx *c, double w_mm, double h_mm)
{
    c->page = HPDF_AddPage(c->pdf);
    c->pw = w_mm;
    c->ph = h_mm;
    HPDF_Page_SetWidth(c->page, (HPDF_REAL)(w_mm * K));
    HPDF_Page_SetHeight(c->page, (HPDF_REAL)(h_mm * K));
}

static void text_at(pdfctx *c, double x, double y, double size, int bold, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
static void text_at(pdfctx *c, double x, double y, double size, int bold, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    HPDF_Page_BeginText(c->page);
    HPDF_Page_SetFontAndSize(c->page, bold ? c->bold : c->font, (HPDF_REAL)size);
    HPDF_Page_TextOut(c->page, X(x), Y(c, y), buf);
    HPDF_Page_EndText(c->page);
}

static void rgb_stroke(pdfctx *c, double r, double g, double b)
{
    HPDF_Page_SetRGBStroke(c->page, (HPDF_REAL)r, (HPDF_REAL)g, (HPDF_REAL)b);
}
static void rgb_fill(pdfctx *c, double r, double g, double b)
{
    HPDF_Page_SetRGBFill(c->page, (HPDF_REAL)r, (HPDF_REAL)g, (HPDF_REAL)b);
}

static void hex_colour(const char *hex, double rgb[3])
{
    unsigned v = 0;
    if (hex && hex[0] == '#') sscanf(hex + 1, "%6x", &v);
    rgb[0] = ((v >> 16) & 255) / 255.0;
    rgb[1] = ((v >> 8) & 255) / 255.0;
    rgb[2] = (v & 255) / 255.0;
}

static void line(pdfctx *c, double x0, double y0, double x1, double y1, double width)
{
    HPDF_Page_SetLineWidth(c->page, (HPDF_REAL)width);
    HPDF_Page_MoveTo(c->page, X(x0), Y(c, y0));
    HPDF_Page_LineTo(c->page, X(x1), Y(c, y1));
    HPDF_Page_Stroke(c->page);
}

static void dashed(pdfctx *c, int on)
{
    static const HPDF_UINT16 pat[2] = {4, 2};
    HPDF_Page_SetDash(c->page, on ? pat : NULL, on ? 2 : 0, 0);
}

static void box(pdfctx *c, double x, double y, double w, double h, double width, int fill)
{
    HPDF_Page_SetLineWidth(c->page, (HPDF_REAL)width);
    HPDF_Page_Rectangle(c->page, X(x), Y(c, y + h), X(w), X(h));
    if (fill)
        HPDF_Page_FillStroke(c->page);
    else
        HPDF_Page_Stroke(c->page);
}

static void ellipse(pdfctx *c, double x, double y, double rx, double ry, double width)
{
    HPDF_Page_SetLineWidth(c->page, (HPDF_REAL)width);
    HPDF_Page_Ellipse(c->page, X(x), Y(c, y), X(rx), X(ry));
    HPDF_Page_Stroke(c->page);
}

static const char *end_name(int e)
{
    return e ? "B" : "A";
}

/* ---- views of the whole structure ---------------------------------------------------- */

/* Orthographic view along one design axis (drop = 2: top view x-y; drop = 1: front x-z)
 * into the box (x, y, w, h) mm; strut `hi` (or -1) highlighted. */
static void structure_view(pdfctx *c, const tg_fab_plan *p, int drop, double bx, double by,
                           double bw, double bh, int hi, const char *title)
{
    int a0 = 0, a1 = drop == 2 ? 1 : 2;
    double lo[2] = {INFINITY, INFINITY}, up[2] = {-INFINITY, -INFINITY};
    for (int k = 0; k < p->n_struts; k++)
        for (int e = 0; e < 2; e++) {
            const double *q = p->struts[k].end_pos[e];
            lo[0] = fmin(lo[0], q[a0]);
            up[0] = fmax(up[0], q[a0]);
            lo[1] = fmin(lo[1], q[a1]);
            up[1] = fmax(up[1], q[a1]);
        }
    double span = fmax(fmax(up[0] - lo[0], up[1] - lo[1]), 1e-9);
    double s = fmin(bw, bh - 5) * 0.92 / span;
    double cx = bx + bw / 2, cy = by + 5 + (bh - 5) / 2;
    double mx = (lo[0] + up[0]) / 2, my = (lo[1] + up[1]) / 2;
#define PX(q) (cx + ((q)[a0] - mx) * s)
#define PY(q) (cy - ((q)[a1] - my) * s)
    rgb_stroke(c, 0.6, 0.6, 0.6);
    box(c, bx, by, bw, bh, 0.3, 0);
    rgb_fill(c, 0, 0, 0);
    text_at(c, bx + 1.5, by + 4, 7, 0, "%s", title);
    /* the small "where it goes" views show the struts only: cables would hide the
     * highlighted strut and cost most of the file on large designs */
    rgb_stroke(c, 0.2, 0.4, 0.8);
    for (int k = 0; k < p->n_cables && hi < 0; k++) {
        const double *q0 = p->cables[k].end_pos[0], *q1 = p->cables[k].end_pos[1];
        line(c, PX(q0), PY(q0), PX(q1), PY(q1), 0.3);
    }
    for (int k = 0; k < p->n_struts; k++) {
        const double *q0 = p->struts[k].end_pos[0], *q1 = p->struts[k].end_pos[1];
        if (k == hi) continue;
        rgb_stroke(c, hi >= 0 ? 0.55 : 0.1, hi >= 0 ? 0.55 : 0.1, hi >= 0 ? 0.55 : 0.1);
        line(c, PX(q0), PY(q0), PX(q1), PY(q1), hi >= 0 ? 1.2 : 2.0);
    }
    if (hi >= 0) {
        const double *q0 = p->struts[hi].end_pos[0], *q1 = p->struts[hi].end_pos[1];
        rgb_stroke(c, 0.85, 0.1, 0.1);
        line(c, PX(q0), PY(q0), PX(q1), PY(q1), 3.0);
        rgb_fill(c, 0.85, 0.1, 0.1);
        text_at(c, PX(q0) + 1, PY(q0) - 1, 6, 1, "A");
        text_at(c, PX(q1) + 1, PY(q1) - 1, 6, 1, "B");
    }
#undef PX
#undef PY
    rgb_stroke(c, 0, 0, 0);
    rgb_fill(c, 0, 0, 0);
}

/* ---- pages --------------------------------------------------------------------------- */

/* One cover line of a checked length remedy (fab.h fixes): "what V mm tail (--option
 * Vmm)", the other errors it leaves, or `none` when there is none (value 0). The next y. */
static double cover_remedy(pdfctx *c, double y, const char *what, const char *tail,
                           const char *option, double value, int n_other, const char *none)
{
    char o[40] = "";
    if (n_other) snprintf(o, sizeof o, "; %d other errors remain", n_other);
    if (value > 0)
        text_at(c, 14, y, 7, 1, "fix (checked): %s %.1f mm %s (--%s %.1fmm)%s", what, value * 1000,
                tail, option, value * 1000, o);
    else
        text_at(c, 14, y, 7, 1, "fix: %s", none);
    return y + 4.5;
}

static void cover(pdfctx *c, const tg_fab_plan *p, const tg_fab_source *src, double pw, double ph)
{
    new_page(c, pw, ph);
    const tg_fab_bom *b = &p->bom;
    const tg_fab_parts *q = &p->parts;
    text_at(c, 12, 20, 18, 1, "Tensegrity cut sheets: %s",
            src && src->design_name ? src->design_name : "design");
    text_at(c, 12, 27, 9, 0, "Design file: %s   Stability: %s%s",
            src && src->design_path ? src->design_path : "",
            src && src->stability_class ? src->stability_class : "unknown",
            p->certified ? " (certified)" : " (NOT certified)");
    double vw = (pw - 24 - 6) / 2;
    structure_view(c, p, 2, 12, 32, vw, vw, -1, "Top view (design x right, y up)");
    structure_view(c, p, 1, 18 + vw, 32, vw, vw, -1, "Front view (design x right, z up)");
    double y = 32 + vw + 10;
    text_at(c, 12, y, 12, 1, "Totals");
    y += 6;
    text_at(c, 14, y, 9, 0,
            "Tubes: %d, %.3f m in total, %.2f kg, longest %.1f mm (OD %.1f mm, wall %.1f mm)",
            b->tubes, b->tube_m, b->tube_kg, b->longest_tube_m * 1000, q->tube_od * 1000,
            q->tube_wall * 1000);
    y += 5;
    text_at(c, 14, y, 9, 0,
            "Cables: %d, %.3f m of wire to cut, longest cut %.1f mm, %d length groups (d %.1f mm)",
            b->cables, b->cable_m, b->longest_cable_m * 1000, p->n_groups, q->cable_d * 1000);
    y += 5;
    text_at(c, 14, y, 9, 0, "Holes: %d of %.1f mm (one bent bolt each); cable terminals: %d",
            b->holes, q->hole_d * 1000, b->terminals);
    y += 5;
    text_at(c, 14, y, 9, 0,
            "Pretension %.1f N on the most loaded cable; max strut compression %.1f N",
            q->pretension, b->max_compression_n);
    y += 9;
    int ne = tg_fab_plan_errors(p);
    text_at(c, 12, y, 12, 1, "Hazards: %d (%d errors, %d warnings)%s", p->n_hazards, ne,
            p->n_hazards - ne, p->n_hazards ? " - read before drilling" : "");
    y += 6;
    /* what clears the contacts first (report.txt has the whole text): checked remedies */
    const tg_fab_fixes *f = &p->fixes;
    if (tg_fab_cover_fix_lines(p) && f->hole_clash) {
        char none[96];
        snprintf(none, sizeof none, "no tube up to %g times as thick clears the %d hole clashes",
                 TG_FAB_FIX_MAX_OD, f->hole_clash);
        y = cover_remedy(c, y, "hole clashes clear with tubes of", "OD or thicker", "tube-od",
                         f->tube_od_up, f->up_other_errors, none);
    }
    if (tg_fab_cover_fix_lines(p) && f->buckling) {
        char none[96];
        snprintf(none, sizeof none,
                 "no wall up to a solid tube clears the %d buckling tubes: a larger OD",
                 f->buckling);
        y = cover_remedy(c, y, "buckling clears with a wall of", "or thicker", "tube-wall",
                         f->tube_wall, f->wall_other_errors, none);
    }
    if (tg_fab_cover_fix_lines(p) && (f->tube_tube || f->cable_tube)) {
        char h[48] = "", o[40] = "";
        if (f->height > 0) snprintf(h, sizeof h, ", --height %.4fm", f->height);
        if (f->scale_other_errors)
            snprintf(o, sizeof o, "; %d other errors remain", f->scale_other_errors);
        if (f->scale_factor > 0)
            text_at(c, 14, y, 7, 1, "fix (checked): built %.2f times larger (--scale %.2fmm%s)%s",
                    f->scale_factor, f->scale * 1000, h, o);
        else
            text_at(c, 14, y, 7, 1, "fix: no build up to %g times larger clears the %d contacts",
                    TG_FAB_FIX_MAX_SCALE, f->tube_tube + f->cable_tube);
        y += 4.5;
        o[0] = 0;
        if (f->od_other_errors)
            snprintf(o, sizeof o, "; %d other errors remain", f->od_other_errors);
        if (f->tube_od > 0)
            text_at(c, 14, y, 7, 1,
                    "fix (checked): tubes of %.1f mm OD or thinner (--tube-od %.1fmm)%s",
                    f->tube_od * 1000, f->tube_od * 1000, o);
        else
            text_at(c, 14, y, 7, 1, "fix: no thinner tube the parts allow clears the contacts");
        y += 4.5;
        if (f->tube_tube) {
            text_at(c, 14, y, 7, 1,
                    "fix (not checked): a redesign keeping strut axes %.4g design units apart "
                    "(design --min-strut-distance %.4g --keep-strut-distance)",
                    f->strut_distance, f->strut_distance);
            y += 4.5;
        }
    }
    int k = 0;
    for (; k < p->n_hazards && k < tg_fab_cover_hazards(p); k++, y += 4.5)
        text_at(c, 14, y, 7, 0, "%s %s: %.140s", tg_fab_severity_name(p->hazards[k].severity),
                tg_fab_hazard_name(p->hazards[k].kind), p->hazards[k].message);
    while (k < p->n_hazards) {
        new_page(c, pw, ph);
        text_at(c, 12, 20, 12, 1, "Hazards (continued)");
        y = 28;
        for (int j = 0; k < p->n_hazards && j < TG_FAB_MORE_HAZARDS; k++, j++, y += 4.8)
            text_at(c, 12, y, 7, 0, "%s %s: %.140s", tg_fab_severity_name(p->hazards[k].severity),
                    tg_fab_hazard_name(p->hazards[k].kind), p->hazards[k].message);
    }
}

static const char *other_end(const tg_fab_plan *p, const tg_fab_hole *h, char *buf, size_t n)
{
    const tg_fab_cable *c = &p->cables[h->cable];
    int e = c->hole[0] == (int)(h - p->holes) ? 1 : 0;
    snprintf(buf, n, "%s", c->end_name[e]);
    return buf;
}

/* Unrolled surface near one end: angle across (0..360 deg), distance from the tube end
 * down the panel. Not to scale; the 1:1 template follows. */
static void unrolled_panel(pdfctx *c, const tg_fab_plan *p, int k, int e, double bx, double by,
                           double bw, double bh)
{
    const tg_fab_strut *t = &p->struts[k];
    double dmax = 10;
    for (int h = p->strut_first_hole[k]; h < p->strut_first_hole[k + 1]; h++)
        if (p->holes[h].end == e)
            dmax = fmax(dmax, (p->holes[h].from_tube_end + p->holes[h].elongated) * 1000);
    dmax *= 1.15;
    double top = by + 10, hh = bh - 14;
    text_at(c, bx, by + 4, 8, 1, "%s end %s: unrolled surface", t->label, end_name(e));
    text_at(c, bx, by + 7.5, 6, 0,
            "angle across (deg), distance from the tube end down; not to scale");
    rgb_stroke(c, 0, 0, 0);
    box(c, bx, top, bw, hh, 0.4, 0);
    line(c, bx, top, bx + bw, top, 1.2); /* the tube end */
    text_at(c, bx + bw - 16, top - 1, 6, 0, "tube end %s", end_name(e));
    for (int a = 0; a <= 360; a += 45) {
        double x = bx + bw * a / 360.0;
        line(c, x, top + hh, x, top + hh + 1.2, 0.3);
        text_at(c, x - 2, top + hh + 4, 5.5, 0, "%d", a);
    }
    dashed(c, 1);
    line(c, bx, top, bx, top + hh, 0.6);
    dashed(c, 0);
    for (int h = p->strut_first_hole[k]; h < p->strut_first_hole[k + 1]; h++) {
        const tg_fab_hole *o = &p->holes[h];
        if (o->end != e) continue;
        double x = bx + bw * o->angle_deg / 360.0, y = top + hh * o->from_tube_end * 1000 / dmax;
        rgb_fill(c, 0.85, 0.1, 0.1);
        HPDF_Page_Circle(c->page, X(x), Y(c, y), X(0.9));
        HPDF_Page_Fill(c->page);
        rgb_fill(c, 0, 0, 0);
        text_at(c, x + 1.3, y + 1, 6, 0, "%s", p->cables[o->cable].label);
    }
}

static void strut_page(pdfctx *c, const tg_fab_plan *p, int k, double pw, double ph)
{
    new_page(c, pw, ph);
    const tg_fab_strut *t = &p->struts[k];
    text_at(c, 12, 20, 18, 1, "Strut %s", t->label);
    text_at(c, 12, 29, 12, 1, "Cut length %.1f mm", t->cut * 1000);
    text_at(c, 12, 35, 9, 0, "Node to node %.1f mm; extension %.1f mm at end A, %.1f mm at end B",
            t->axis_len * 1000, t->ext[0] * 1000, t->ext[1] * 1000);
    text_at(c, 12, 40, 9, 0, "Holes: %d at end A, %d at end B; compression %.1f N", t->n_holes[0],
            t->n_holes[1], t->force);
    text_at(c, 12, 45, 8, 0, "Angles from the reference line, clockwise looking from end A to B.");
    text_at(c, 12, 49, 8, 0, "Drilling templates (1:1) for both ends follow this page.");
    structure_view(c, p, 2, pw - 12 - 48, 12, 48, 48, k, "where it goes (top)");
    /* side view */
    double L = t->cut * 1000, x0 = 12, w = pw - 24, s = w / L;
    double hgt = fmax(5.0, p->parts.tube_od * 1000 * s), yc = 72;
    text_at(c, 12, 62, 8, 1, "Side view (length to scale, diameter enlarged)");
    rgb_fill(c, 0.88, 0.88, 0.88);
    rgb_stroke(c, 0, 0, 0);
    box(c, x0, yc - hgt / 2, w, hgt, 0.5, 1);
    rgb_fill(c, 0, 0, 0);
    text_at(c, x0 - 0.5, yc + hgt / 2 + 4, 7, 1, "A");
    text_at(c, x0 + w - 2, yc + hgt / 2 + 4, 7, 1, "B");
    dashed(c, 1);
    line(c, x0 + t->ext[0] * 1000 * s, yc - hgt, x0 + t->ext[0] * 1000 * s, yc + hgt, 0.3);
    line(c, x0 + w - t->ext[1] * 1000 * s, yc - hgt, x0 + w - t->ext[1] * 1000 * s, yc + hgt, 0.3);
    dashed(c, 0);
    rgb_stroke(c, 0.85, 0.1, 0.1);
    for (int h = p->strut_first_hole[k]; h < p->strut_first_hole[k + 1]; h++) {
        const tg_fab_hole *o = &p->holes[h];
        double x = o->end ? x0 + w - o->from_tube_end * 1000 * s : x0 + o->from_tube_end * 1000 * s;
        line(c, x, yc - hgt / 2 - 1, x, yc + hgt / 2 + 1, 0.5);
    }
    rgb_stroke(c, 0, 0, 0);
    text_at(c, x0 + w / 2 - 12, yc + hgt / 2 + 4, 7, 0, "%.1f mm", L);
    /* unrolled surfaces near both ends */
    double pwid = (w - 6) / 2;
    unrolled_panel(c, p, k, 0, x0, 84, pwid, 62);
    unrolled_panel(c, p, k, 1, x0 + pwid + 6, 84, pwid, 62);
    /* hole table */
    double y = 160;
    const char *hdr[9] = {"end",       "cable",      "from end",    "from node", "angle",
                          "insertion", "drill tilt", "hole length", "goes to"};
    const double col[9] = {12, 22, 38, 60, 82, 102, 124, 146, 170};
    for (int i = 0; i < 9; i++)
        text_at(c, col[i], y, 7.5, 1, "%s", hdr[i]);
    line(c, 12, y + 1.5, pw - 12, y + 1.5, 0.4);
    y += 5.5;
    int rows = 0, maxrows = (int)((ph - 20 - y) / 4.6);
    for (int h = p->strut_first_hole[k]; h < p->strut_first_hole[k + 1]; h++, rows++) {
        const tg_fab_hole *o = &p->holes[h];
        if (rows == maxrows) {
            text_at(c, 12, y, 7.5, 0, "... %d more holes: see holes.csv",
                    p->strut_first_hole[k + 1] - h);
            break;
        }
        char ob[40];
        text_at(c, col[0], y, 7.5, 0, "%s", end_name(o->end));
        text_at(c, col[1], y, 7.5, 0, "%s", p->cables[o->cable].label);
        text_at(c, col[2], y, 7.5, 0, "%.1f mm", o->from_tube_end * 1000);
        text_at(c, col[3], y, 7.5, 0, "%.1f mm", o->from_node * 1000);
        text_at(c, col[4], y, 7.5, 0, "%.1f deg", o->angle_deg);
        text_at(c, col[5], y, 7.5, 0, "%.1f deg", o->insertion_deg);
        text_at(c, col[6], y, 7.5, 0, "%.1f deg", o->tilt_deg);
        text_at(c, col[7], y, 7.5, 0, "%.1f mm", o->elongated * 1000);
        text_at(c, col[8], y, 7.5, 0, "%s", other_end(p, o, ob, sizeof ob));
        y += 4.6;
    }
}

/* One piece of the 1:1 wrap-around template of strut k, end e (landscape page). */
static void template_page(pdfctx *c, const tg_fab_plan *p, int k, int e, int piece, int pieces,
                          tg_fab_paper paper, double pw, double ph)
{
    new_page(c, ph, pw); /* landscape */
    const tg_fab_strut *t = &p->struts[k];
    const double r = p->parts.tube_od / 2 * 1000, W = M_PI * p->parts.tube_od * 1000;
    const double usable = tg_fab_template_width(paper);
    const double a0 = piece * usable, a1 = fmin(W, (piece + 1) * usable); /* arc range, mm */
    const double x0 = TG_FAB_PAGE_MARGIN_MM, yend = c->ph - 30, ytop = 26;
    text_at(c, 12, 12, 13, 1, "Drilling template %s end %s (1:1)%s", t->label, end_name(e),
            pieces > 1 ? "" : "");
    if (pieces > 1)
        text_at(c, 150, 12, 10, 1, "piece %d of %d: arc %.1f .. %.1f mm of %.1f mm", piece + 1,
                pieces, a0, a1, W);
    text_at(c, 12, 17.5, 7.5, 0,
            "Wrap printed side out around tube %s, the TUBE END line flush with the cut end %s, "
            "the 0 deg line on the tube's reference line.",
            t->label, end_name(e));
    text_at(c, 12, 21.5, 7.5, 0,
            "Circumference %.1f mm (OD %.1f mm). Angles grow %s with this end down (clockwise "
            "looking from end A to B). Centre-punch the crosses; drill along the cable.",
            W, 2 * r, e ? "to the LEFT" : "to the RIGHT");
    /* template outline */
    double wp = a1 - a0;
    rgb_stroke(c, 0, 0, 0);
    box(c, x0, ytop, wp, yend - ytop, 0.4, 0);
    line(c, x0, yend, x0 + wp, yend, 1.5);
    text_at(c, x0 + 1, yend + 4, 7, 1, "TUBE END %s", end_name(e));
    /* arc position of angle a on this template: end A grows right, end B grows left */
    /* reference line(s): arc 0 (and W, the same line after wrapping) */
    for (int rep = 0; rep < 2; rep++) {
        double arc = rep ? W : 0;
        if (arc < a0 - 1e-9 || arc > a1 + 1e-9) continue;
        double x = x0 + arc - a0;
        dashed(c, 1);
        rgb_stroke(c, 0.1, 0.3, 0.8);
        line(c, x, ytop, x, yend, 1.0);
        dashed(c, 0);
        rgb_stroke(c, 0, 0, 0);
        text_at(c, x + (rep ? -30 : 1), ytop + 4, 6.5, 1, "REFERENCE LINE 0 deg");
    }
    /* angle ticks every 15 deg along the end line */
    for (int a = 0; a <= 360; a += 15) {
        double arc = e ? W * (360 - a) / 360.0 : W * a / 360.0;
        if (arc < a0 - 1e-9 || arc > a1 + 1e-9) continue;
        double x = x0 + arc - a0;
        line(c, x, yend, x, yend - (a % 45 ? 2 : 4), 0.3);
        if (a % 45 == 0 && a < 360) text_at(c, x - 2, yend - 5, 6, 0, "%d", a);
    }
    /* holes */
    const double hd = p->parts.hole_d * 1000;
    for (int h = p->strut_first_hole[k]; h < p->strut_first_hole[k + 1]; h++) {
        const tg_fab_hole *o = &p->holes[h];
        if (o->end != e) continue;
        double arc = r * o->angle_deg * M_PI / 180;
        if (e) arc = W - arc;
        if (arc >= W) arc -= W;
        if (arc < a0 || arc >= a1) continue;
        double x = x0 + arc - a0, d = o->from_tube_end * 1000, y = yend - d;
        if (y < ytop + 6) {
            text_at(c, x - 8, ytop + 9, 6.5, 1, "^ %s at %.1f mm: beyond the template, measure",
                    p->cables[o->cable].label, d);
            continue;
        }
        rgb_stroke(c, 0.85, 0.1, 0.1);
        ellipse(c, x, y, hd / 2, o->elongated * 1000 / 2, 0.4);
        line(c, x - 3, y, x + 3, y, 0.4);
        line(c, x, y - 3, x, y + 3, 0.4);
        rgb_stroke(c, 0, 0, 0);
        text_at(c, x + hd / 2 + 1, y - 1, 7, 1, "%s", p->cables[o->cable].label);
        text_at(c, x + hd / 2 + 1, y + 2.5, 5.5, 0, "%.1f mm, %.1f deg, in %.1f deg", d,
                o->angle_deg, o->insertion_deg);
    }
    /* the 100 mm scale bar: a stroke of a marked width, its ends from layout.c */
    double bx0, bx1, by;
    tg_fab_scale_bar(paper, &bx0, &bx1, &by);
    HPDF_Page_SetLineWidth(c->page, (HPDF_REAL)TG_FAB_SCALE_BAR_WIDTH);
    HPDF_Page_MoveTo(c->page, (HPDF_REAL)bx0, (HPDF_REAL)by);
    HPDF_Page_LineTo(c->page, (HPDF_REAL)bx1, (HPDF_REAL)by);
    HPDF_Page_Stroke(c->page);
    for (int i = 0; i <= 10; i++) {
        double x = bx0 + (bx1 - bx0) * i / 10;
        HPDF_Page_SetLineWidth(c->page, 0.3f);
        HPDF_Page_MoveTo(c->page, (HPDF_REAL)x, (HPDF_REAL)by);
        HPDF_Page_LineTo(c->page, (HPDF_REAL)x, (HPDF_REAL)(by + (i % 5 ? 2 : 4) * K));
        HPDF_Page_Stroke(c->page);
    }
    double ymm = c->ph - by / K;
    text_at(c, 12, ymm + 4.5, 7.5, 1,
            "CHECK BEFORE DRILLING: this bar must measure exactly 100 mm. Print at 100 %% (actual "
            "size, no fit-to-page); if it does not, the template is useless.");
    text_at(c, bx1 / K + 2, ymm - 1, 7, 0, "100 mm");
}

static void cable_pages(pdfctx *c, const tg_fab_plan *p, double pw, double ph)
{
    int row = TG_FAB_CABLE_ROWS;
    double y = 0;
    const double col[9] = {12, 18, 32, 44, 64, 84, 104, 124, 152};
    for (int g = 0; g < p->n_groups; g++) {
        for (int k = -1; k < p->n_cables; k++) {
            if (k >= 0 && p->cables[k].group != g) continue;
            if (row == TG_FAB_CABLE_ROWS) {
                new_page(c, pw, ph);
                text_at(c, 12, 18, 14, 1, "Cables by length group");
                text_at(c, 12, 24, 8, 0,
                        "Cut the CUT length (wire rest length + loops), never the in-situ length.");
                const char *hdr[9] = {"",        "cable", "group", "cut", "rest", "wire in situ",
                                      "in situ", "end 1", "end 2"};
                for (int i = 0; i < 9; i++)
                    text_at(c, col[i], 31, 7.5, 1, "%s", hdr[i]);
                line(c, 12, 32.5, pw - 12, 32.5, 0.4);
                y = 38;
                row = 0;
            }
            if (k < 0) {
                const tg_fab_group *G = &p->groups[g];
                double rgb[3];
                hex_colour(G->colour, rgb);
                rgb_fill(c, rgb[0], rgb[1], rgb[2]);
                box(c, 12, y - 3, 8, 3.6, 0.3, 1);
                rgb_fill(c, 0, 0, 0);
                text_at(c, 22, y, 8, 1, "Group %s (%s): %d cables, cut %.1f .. %.1f mm", G->letter,
                        G->colour, G->count, G->min_cut * 1000, G->max_cut * 1000);
            } else {
                const tg_fab_cable *cb = &p->cables[k];
                box(c, col[0], y - 3, 3, 3, 0.4, 0);
                text_at(c, col[1], y, 7.5, 1, "%s", cb->label);
                text_at(c, col[2], y, 7.5, 0, "%s", p->groups[g].letter);
                text_at(c, col[3], y, 7.5, 1, "%.1f mm", cb->cut * 1000);
                text_at(c, col[4], y, 7.5, 0, "%.1f mm", cb->rest * 1000);
                text_at(c, col[5], y, 7.5, 0, "%.1f mm", cb->wire * 1000);
                text_at(c, col[6], y, 7.5, 0, "%.1f mm", cb->in_situ * 1000);
                text_at(c, col[7], y, 7.5, 0, "%s -> %s", cb->label, cb->end_name[0]);
                text_at(c, col[8], y, 7.5, 0, "%s -> %s", cb->label, cb->end_name[1]);
            }
            y += 6.8;
            row++;
        }
    }
}

static tg_status open_doc(pdfctx *c, const char *title, tg_error *err)
{
    memset(c, 0, sizeof *c);
    c->pdf = HPDF_New(on_error, c);
    if (!c->pdf) return tg_error_set(err, TG_ERR_NOMEM, "libharu: cannot create a PDF document");
    HPDF_SetCompressionMode(c->pdf, HPDF_COMP_ALL);
    c->font = HPDF_GetFont(c->pdf, "Helvetica", "WinAnsiEncoding");
    c->bold = HPDF_GetFont(c->pdf, "Helvetica-Bold", "WinAnsiEncoding");
    HPDF_SetInfoAttr(c->pdf, HPDF_INFO_CREATOR, "tensegrity fab");
    HPDF_SetInfoAttr(c->pdf, HPDF_INFO_TITLE, title);
    return TG_OK;
}

static tg_status close_doc(pdfctx *c, const char *what, unsigned char **out, size_t *len,
                           tg_error *err)
{
    tg_status st = TG_OK;
    if (!c->failed) HPDF_SaveToStream(c->pdf);
    HPDF_UINT32 n = c->failed ? 0 : HPDF_GetStreamSize(c->pdf);
    unsigned char *buf = NULL;
    if (!c->failed) {
        buf = malloc(n ? n : 1);
        if (!buf) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory (%s)", what);
        } else {
            HPDF_UINT32 got = n;
            HPDF_ResetStream(c->pdf);
            HPDF_ReadFromStream(c->pdf, buf, &got);
            if (got != n && !c->failed)
                st = tg_error_set(err, TG_ERR_INTERNAL, "libharu: %s: read %u of %u bytes", what,
                                  (unsigned)got, (unsigned)n);
        }
    }
    if (c->failed && !st)
        st = tg_error_set(err, TG_ERR_INTERNAL, "libharu: %s: error 0x%04lx (detail %lu)", what,
                          c->code, c->detail);
    HPDF_Free(c->pdf);
    if (st) {
        free(buf);
        return st;
    }
    *out = buf;
    *len = n;
    return TG_OK;
}

tg_status tg_fab_render_cut_sheets(const tg_fab_plan *p, const tg_fab_source *src,
                                   tg_fab_paper paper, unsigned char **out, size_t *len,
                                   tg_error *err)
{
    pdfctx c;
    tg_status st = open_doc(&c, "Tensegrity cut sheets", err);
    if (st) return st;
    double pw, ph;
    tg_fab_paper_size(paper, &pw, &ph);
    cover(&c, p, src, pw, ph);
    int pieces = tg_fab_template_pieces(&p->parts, paper);
    for (int k = 0; k < p->n_struts && !c.failed; k++) {
        strut_page(&c, p, k, pw, ph);
        for (int e = 0; e < 2; e++)
            for (int piece = 0; piece < pieces; piece++)
                template_page(&c, p, k, e, piece, pieces, paper, pw, ph);
    }
    cable_pages(&c, p, pw, ph);
    return close_doc(&c, "cut-sheets.pdf", out, len, err);
}

static void label_box(pdfctx *c, const tg_label_template *t, int slot)
{
    double x, y;
    tg_label_slot(t, slot % (t->rows * t->columns), &x, &y);
    rgb_stroke(c, 0.75, 0.75, 0.75);
    box(c, x, y, t->label_w, t->label_h, 0.2, 0);
    rgb_stroke(c, 0, 0, 0);
}

tg_status tg_fab_render_labels(const tg_fab_plan *p, const tg_label_template *t,
                               unsigned char **out, size_t *len, tg_error *err)
{
    tg_status st = tg_label_template_check(t, err);
    if (st) return st;
    pdfctx c;
    if ((st = open_doc(&c, "Tensegrity labels", err))) return st;
    const int per = t->rows * t->columns, n = tg_fab_label_count(p);
    /* Type sizes follow the label height (a 25.4 mm label gets 11 pt). */
    const double big = fmin(14, t->label_h * 0.43), small = fmin(8, t->label_h * 0.27);
    for (int i = 0; i < n && !c.failed; i++) {
        if (i % per == 0) new_page(&c, t->page_w, t->page_h);
        double x, y;
        tg_label_slot(t, i % per, &x, &y);
        label_box(&c, t, i);
        double pad = fmin(3, t->label_w * 0.05), l1 = y + pad + big * 0.36;
        if (i < 2 * p->n_struts) {
            const tg_fab_strut *s = &p->struts[i / 2];
            int e = i % 2;
            text_at(&c, x + pad, l1, big, 1, "%s-%s", s->label, end_name(e));
            text_at(&c, x + pad, l1 + small * 0.45, small, 0, "tube cut %.1f mm", s->cut * 1000);
            char list[160] = "";
            size_t used = 0;
            for (int h = p->strut_first_hole[i / 2]; h < p->strut_first_hole[i / 2 + 1]; h++)
                if (p->holes[h].end == e && used + 8 < sizeof list)
                    used += (size_t)snprintf(list + used, sizeof list - used, "%s%s",
                                             used ? " " : "", p->cables[p->holes[h].cable].label);
            text_at(&c, x + pad, l1 + small * 0.9, small, 0, "holes: %s", list);
        } else {
            int j = i - 2 * p->n_struts, k = j / 2, e = j % 2;
            const tg_fab_cable *cb = &p->cables[k];
            const tg_fab_group *G = &p->groups[cb->group];
            double rgb[3];
            hex_colour(G->colour, rgb);
            double sw = t->label_h * 0.5;
            rgb_fill(&c, rgb[0], rgb[1], rgb[2]);
            box(&c, x + t->label_w - pad - sw, y + pad, sw, sw, 0.3, 1);
            rgb_fill(&c, 0, 0, 0);
            text_at(&c, x + t->label_w - pad - sw + 1, y + pad + sw + small * 0.4, small, 1, "%s",
                    G->letter);
            text_at(&c, x + pad, l1, big * 0.85, 1, "%s -> %s", cb->label, cb->end_name[e]);
            text_at(&c, x + pad, l1 + small * 0.45, small, 0, "cut %.1f mm, group %s",
                    cb->cut * 1000, G->letter);
            text_at(&c, x + pad, l1 + small * 0.9, small, 0, "other end %s", cb->end_name[1 - e]);
        }
    }
    return close_doc(&c, "labels.pdf", out, len, err);
}
