/* fixes.c: what would clear a plan's contact errors (tube_tube, cable_tube: fab.h) and its
 * hole clashes, each answer checked by building the plan again with it, never estimated
 * alone.
 *
 * Two remedies keep the design and change the build:
 *  - a larger build: every node distance grows with the scale while the contact limits
 *    (2r + clearance, cable_d/2 + r + clearance) do not. The hole extensions past the
 *    nodes do not grow (hardware sizes), so the factor limit/distance is only the first
 *    guess; the search grows it until a plan has no contact error, then bisects down to
 *    the smallest multiple of TG_FAB_FIX_SCALE_STEP that has none;
 *  - thinner tubes at this scale: both limits shrink with the outer diameter; the first
 *    guess is the diameter at which the closest pair would just clear, then the same search
 *    on multiples of TG_FAB_FIX_OD_STEP (down to what the parts allow: a tube wider than
 *    its holes and twice its wall).
 * Hole clashes get a third: thicker tubes (the holes of one end share more circumference),
 * the smallest outer diameter on the same grid, up to TG_FAB_FIX_MAX_OD times the plan's;
 * buckling tubes a fourth: the thinnest wall on that grid that holds, the diameter kept
 * (holes and contacts unchanged), up to a solid tube.
 * The searches assume "free of them" is monotone in the factor (it is, to the extensions'
 * few millimetres); whatever they answer was planned and found free. Other errors of the
 * checked plan (longer tubes buckle sooner, thinner ones hold fewer holes) are counted so
 * that the remedy is not presented as free. The last remedy of contacts, a redesign keeping
 * struts (2r + clearance) / scale apart (design --min-strut-distance, --keep-strut-distance), is a
 * number to ask for, not checked here.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fab.h"

typedef struct search {
    const tg_structure *s;
    const double *stress;
    int certified;
    const char *const *anchors;
    tg_error *err;
    int plans;  /* plans built so far */
    int target; /* the kinds to clear: TG_FAB_TUBE_TUBE (the contacts, with cable_tube),
                   TG_FAB_HOLE_CLASH or TG_FAB_STRUT_BUCKLING */
} search;

static int is_target(const search *x, tg_fab_hazard_kind k)
{
    if (x->target == TG_FAB_TUBE_TUBE) return k == TG_FAB_TUBE_TUBE || k == TG_FAB_CABLE_TUBE;
    return (int)k == x->target;
}

/* The errors of p of the kinds to clear and the largest limit / value among them (INFINITY
 * when one is at 0: no factor helps it; contacts only). */
static int contacts(const search *x, const tg_fab_plan *p, double *need)
{
    int n = 0;
    *need = 1;
    for (int k = 0; k < p->n_hazards; k++) {
        const tg_fab_hazard *h = &p->hazards[k];
        if (!is_target(x, h->kind) || h->severity != TG_FAB_ERROR) continue;
        n++;
        double r = h->value > 0 ? h->limit / h->value : INFINITY;
        if (r > *need) *need = r;
    }
    return n;
}

/* The errors of p of the other kinds: their count, and "kind N, kind N" into txt. */
static int other_errors(const search *x, const tg_fab_plan *p, char *txt, size_t len)
{
    int count[TG_FAB_N_HAZARD_KINDS] = {0}, n = 0;
    for (int k = 0; k < p->n_hazards; k++)
        if (p->hazards[k].severity == TG_FAB_ERROR && !is_target(x, p->hazards[k].kind)) {
            count[p->hazards[k].kind]++;
            n++;
        }
    size_t at = 0;
    txt[0] = 0;
    for (int k = 0; k < TG_FAB_N_HAZARD_KINDS; k++) {
        if (!count[k] || at >= len) continue;
        int w = snprintf(txt + at, len - at, "%s%s %d", at ? ", " : "",
                         tg_fab_hazard_name((tg_fab_hazard_kind)k), count[k]);
        if (w > 0) at += (size_t)w;
    }
    return n;
}

/* Plan with parts q: *n its contact errors, *need as contacts(); *other / txt as
 * other_errors() when the plan is free of contacts. *valid = 0 (and TG_OK) when q is not a
 * valid set of parts. */
static tg_status try_parts(search *x, const tg_fab_parts *q, int *valid, int *n, double *need,
                           int *other, char *txt, size_t len)
{
    *valid = 1;
    tg_error e2 = {0};
    if (tg_fab_parts_validate(q, &e2)) {
        *valid = 0;
        return TG_OK;
    }
    tg_fab_plan p;
    x->plans++;
    tg_status st =
        tg_fab_plan_build_anchored(x->s, x->stress, x->certified, q, x->anchors, &p, x->err);
    if (!st) {
        *n = contacts(x, &p, need);
        if (!*n) *other = other_errors(x, &p, txt, len);
    }
    tg_fab_plan_free(&p);
    return st;
}

#define MM(x) ((x)*1000.0)
/* grid steps tried past a search's answer when the printed (rounded) value fails its check */
#define TG_FAB_FIX_CONFIRM 5

/* v as printed with fmt and read back: what the report tells the user to type */
static double as_printed(double v, const char *fmt)
{
    char t[64];
    snprintf(t, sizeof t, fmt, v);
    return strtod(t, NULL);
}

/* v rounded up to a multiple of 1/per, rounding noise aside (0.2025 stays 0.2025) */
static double up(double v, double per)
{
    return ceil(v * per * (1 - 1e-12)) / per;
}

/* *ok = 1 when the plan with parts q is valid and free of contact errors; its other errors
 * into *other / txt */
static tg_status confirm(search *x, const tg_fab_parts *q, int *ok, int *other, char *txt,
                         size_t len)
{
    int valid = 0, n = 1;
    double need;
    tg_status st = try_parts(x, q, &valid, &n, &need, other, txt, len);
    *ok = !st && valid && !n;
    return st;
}

typedef void (*set_fn)(tg_fab_parts *q, const tg_fab_parts *base, long k);

/* Scale index k: the factor k * TG_FAB_FIX_SCALE_STEP. */
static void set_scale(tg_fab_parts *q, const tg_fab_parts *base, long k)
{
    *q = *base;
    q->scale = base->scale * (double)k * TG_FAB_FIX_SCALE_STEP;
}

/* Diameter index k: the outer diameter base - k * TG_FAB_FIX_OD_STEP (k grows as it thins). */
static void set_od(tg_fab_parts *q, const tg_fab_parts *base, long k)
{
    *q = *base;
    q->tube_od = base->tube_od - (double)k * TG_FAB_FIX_OD_STEP;
}

/* Wall index k: base + k * TG_FAB_FIX_OD_STEP (past half the diameter: invalid parts). */
static void set_wall(tg_fab_parts *q, const tg_fab_parts *base, long k)
{
    *q = *base;
    q->tube_wall = base->tube_wall + (double)k * TG_FAB_FIX_OD_STEP;
}

/* Diameter index k the other way: base + k * TG_FAB_FIX_OD_STEP (the wall as it is). */
static void set_od_up(tg_fab_parts *q, const tg_fab_parts *base, long k)
{
    *q = *base;
    q->tube_od = base->tube_od + (double)k * TG_FAB_FIX_OD_STEP;
}

/* The smallest grid index k > lo_k (set(k): the parts there; lo_k known to have errors of
 * the kinds to clear) whose plan has none, from the guess first_k, up to max_k (or the last
 * valid parts); *found = 0 when there is none. *other / txt: that plan's other errors. */
static tg_status grid_search(search *x, const tg_fab_parts *base, set_fn set, long lo_k,
                             long first_k, long max_k, long *best_k, int *found, int *other,
                             char *txt, size_t len)
{
    tg_fab_parts q;
    int valid, n, o = 0;
    double need;
    char t[TG_FAB_FIX_TEXT];
    tg_status st;
    *found = 0;
    long hi = first_k > lo_k ? first_k : lo_k + 1, start = lo_k;
    /* grow until free of them: each miss at least doubles the distance from the start (the
     * bisection comes back), a larger build as far as the remaining need says; past the
     * grid's end, or into invalid parts, the end is tried last */
    for (;;) {
        if (hi > max_k) {
            if (lo_k >= max_k) return TG_OK;
            hi = max_k;
        }
        set(&q, base, hi);
        if ((st = try_parts(x, &q, &valid, &n, &need, &o, t, sizeof t))) return st;
        if (!valid) {
            max_k = hi - 1;
            if (max_k <= lo_k) return TG_OK;
            hi = max_k;
            continue;
        }
        if (!n) break;
        if (hi == max_k) return TG_OK;
        long next = hi + (hi - start);
        if (set == set_scale && isfinite(need))
            next = (long)fmax((double)next, ceil((double)hi * need * (1 + 1e-9)));
        lo_k = hi;
        hi = next;
    }
    *other = o;
    snprintf(txt, len, "%s", t);
    /* bisect down to the smallest free index */
    while (hi - lo_k > 1) {
        long mid = lo_k + (hi - lo_k) / 2;
        set(&q, base, mid);
        if ((st = try_parts(x, &q, &valid, &n, &need, &o, t, sizeof t))) return st;
        if (valid && !n) {
            hi = mid;
            *other = o;
            snprintf(txt, len, "%s", t);
        } else {
            lo_k = mid;
        }
    }
    *best_k = hi;
    *found = 1;
    return TG_OK;
}

/* A remedy on the TG_FAB_FIX_OD_STEP grid of one length of the parts (field: its offset in
 * tg_fab_parts): grid_search from the guess first, then the value as printed (0.1 mm)
 * checked, a step further while rounding breaks it. *answer = 0 when there is none. */
static tg_status grid_remedy(search *x, const tg_fab_parts *q, set_fn set, size_t field, long first,
                             long max_k, double *answer, int *other, char *txt, size_t len)
{
    long k;
    int found;
    *answer = 0;
    tg_status st = grid_search(x, q, set, 0, first, max_k, &k, &found, other, txt, len);
    for (int tries = 0; !st && found && tries < TG_FAB_FIX_CONFIRM; tries++, k++) {
        tg_fab_parts a;
        set(&a, q, k);
        double *v = (double *)((char *)&a + field);
        *v = as_printed(MM(*v), "%.1f") / 1000;
        int ok = 0;
        if ((st = confirm(x, &a, &ok, other, txt, len))) break;
        if (ok) {
            *answer = *v;
            break;
        }
    }
    return st;
}

/* The remedies of the contact errors (fab.h) into f. */
static tg_status contact_fixes(search *x, const tg_fab_plan *plan, tg_fab_fixes *f)
{
    const tg_fab_parts *q = &plan->parts;
    const tg_structure *s = x->s;
    double zmin = INFINITY, zmax = -INFINITY;
    for (int i = 0; i < s->n_nodes; i++) {
        zmin = fmin(zmin, s->nodes[3 * i + 2]);
        zmax = fmax(zmax, s->nodes[3 * i + 2]);
    }
    double need;
    contacts(x, plan, &need);
    tg_status st;
    /* a larger build: index 1/step is the plan itself (factor 1) */
    long one = lround(1 / TG_FAB_FIX_SCALE_STEP),
         max_k = lround(TG_FAB_FIX_MAX_SCALE / TG_FAB_FIX_SCALE_STEP);
    long first = isfinite(need) ? (long)ceil((double)one * need * (1 + 1e-9)) : max_k + 1;
    long k;
    int found;
    if ((st = grid_search(x, q, set_scale, one, first, max_k, &k, &found, &f->scale_other_errors,
                          f->scale_other, sizeof f->scale_other)))
        return st;
    /* what is printed (the scale to 0.01 mm, the height to 0.1 mm, both rounded up) is
     * what gets checked: the plan at each, one grid step further when rounding broke it */
    for (int tries = 0; found && tries < TG_FAB_FIX_CONFIRM; tries++, k++) {
        double fac = (double)k * TG_FAB_FIX_SCALE_STEP, ext = zmax - zmin;
        tg_fab_parts a = *q, b = *q;
        a.scale = as_printed(up(MM(q->scale * fac), 100), "%.2f") / 1000;
        double h = ext > 0 ? as_printed(up(ext * a.scale, 1e4), "%.4f") : 0;
        b.scale = ext > 0 ? h / ext : a.scale;
        int ok = 0, ok2 = 0, o2;
        char t2[TG_FAB_FIX_TEXT];
        if ((st = confirm(x, &a, &ok, &f->scale_other_errors, f->scale_other,
                          sizeof f->scale_other)) ||
            (st = confirm(x, &b, &ok2, &o2, t2, sizeof t2)))
            return st;
        if (ok && ok2) {
            f->scale_factor = fac;
            f->scale = a.scale;
            f->height = h;
            break;
        }
    }
    /* thinner tubes: the diameter at which the closest pair would just clear, to start */
    double od = q->tube_od;
    for (int j = 0; j < plan->n_hazards; j++) {
        const tg_fab_hazard *h = &plan->hazards[j];
        if (h->severity != TG_FAB_ERROR) continue;
        if (h->kind == TG_FAB_TUBE_TUBE) od = fmin(od, h->value - q->clearance);
        if (h->kind == TG_FAB_CABLE_TUBE)
            od = fmin(od, 2 * (h->value - q->cable_d / 2 - q->clearance));
    }
    long max_od_k = (long)floor(q->tube_od / TG_FAB_FIX_OD_STEP) - 1;
    first = (long)ceil((q->tube_od - od) / TG_FAB_FIX_OD_STEP * (1 - 1e-9));
    return grid_remedy(x, q, set_od, offsetof(tg_fab_parts, tube_od), first, max_od_k, &f->tube_od,
                       &f->od_other_errors, f->od_other, sizeof f->od_other);
}

/* The remedy of the hole clashes: thicker tubes, more circumference between the holes of
 * one end (the grid grows from the plan's diameter up to TG_FAB_FIX_MAX_OD times it). */
static tg_status hole_fixes(search *x, const tg_fab_plan *plan, tg_fab_fixes *f)
{
    const tg_fab_parts *q = &plan->parts;
    long max_k = lround((TG_FAB_FIX_MAX_OD - 1) * q->tube_od / TG_FAB_FIX_OD_STEP);
    return grid_remedy(x, q, set_od_up, offsetof(tg_fab_parts, tube_od), 1, max_k, &f->tube_od_up,
                       &f->up_other_errors, f->up_other, sizeof f->up_other);
}

/* The remedy of buckling tubes: a thicker wall, the same diameter (so the holes and
 * contacts stay as they are), up to a solid tube. */
static tg_status buckling_fixes(search *x, const tg_fab_plan *plan, tg_fab_fixes *f)
{
    const tg_fab_parts *q = &plan->parts;
    long max_k = (long)floor((q->tube_od / 2 - q->tube_wall) / TG_FAB_FIX_OD_STEP + 1e-9);
    return grid_remedy(x, q, set_wall, offsetof(tg_fab_parts, tube_wall), 1, max_k, &f->tube_wall,
                       &f->wall_other_errors, f->wall_other, sizeof f->wall_other);
}

tg_status tg_fab_find_fixes(const tg_structure *s, const double *stress, int certified,
                            const char *const *anchors, tg_fab_plan *plan, tg_error *err)
{
    tg_fab_fixes *f = &plan->fixes;
    memset(f, 0, sizeof *f);
    f->searched = 1;
    const tg_fab_parts *q = &plan->parts;
    for (int k = 0; k < plan->n_hazards; k++)
        if (plan->hazards[k].severity == TG_FAB_ERROR) {
            f->tube_tube += plan->hazards[k].kind == TG_FAB_TUBE_TUBE;
            f->cable_tube += plan->hazards[k].kind == TG_FAB_CABLE_TUBE;
            f->hole_clash += plan->hazards[k].kind == TG_FAB_HOLE_CLASH;
            f->buckling += plan->hazards[k].kind == TG_FAB_STRUT_BUCKLING;
        }
    f->strut_distance = (q->tube_od + q->clearance) / q->scale;
    search x = {s, stress, certified, anchors, err, 0, TG_FAB_TUBE_TUBE};
    tg_status st = TG_OK;
    if (f->tube_tube || f->cable_tube) st = contact_fixes(&x, plan, f);
    x.target = TG_FAB_HOLE_CLASH;
    if (!st && f->hole_clash) st = hole_fixes(&x, plan, f);
    x.target = TG_FAB_STRUT_BUCKLING;
    if (!st && f->buckling) st = buckling_fixes(&x, plan, f);
    f->plans = x.plans;
    return st;
}
