/* checks.c: the hazards of a fabrication plan (fab.h), each with the parts it concerns
 * and the numbers. Pure geometry: no I/O.
 *  - not_certified (error): the caller's stability verdict is "not certified".
 *  - slack_cable (error): force density <= TG_TOL_STRESS_ZERO (largest cable = 1).
 *  - cable_too_short (error): in-situ length minus the two terminal allowances <= 0.
 *  - hole_beyond_end (warning): the hole centre lies beyond the node by more than
 *    TG_FAB_LENGTH_EPS (theta > 90 degrees); the tube is extended to keep the edge distance.
 *  - hole_clash (error): two holes of one tube end closer than min_ligament, outline to
 *    outline. Measured on the unrolled surface (axial x circumferential arc), each hole
 *    an ellipse of semi-axes elongated/2 (axial) and hole_d/2, the ligament the centre
 *    distance minus both ellipse radii along the joining line: exact for holes side by
 *    side or in line, a close estimate in between.
 *  - low_insertion (error): insertion angle below min_insertion_deg.
 *  - cable_tube (error): a cable (hole to hole) passes closer than cable_d/2 + r +
 *    clearance to the axis of a tube (its physical extent) it does not attach to.
 *  - tube_tube (error): two tube axes (physical extents) closer than 2r + clearance.
 *  - low_tension (warning): a stressed cable whose tension is under TG_TOL_LOW_TENSION of
 *    the largest cable tension.
 *  - strut_buckling (error): a tube's compression times buckling_factor exceeds its Euler
 *    load (fab.h).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fab.h"
#include "fab_geom.h"
#include "tg_tol.h"

const char *tg_fab_hazard_name(tg_fab_hazard_kind k)
{
    switch (k) {
    case TG_FAB_NOT_CERTIFIED:
        return "not_certified";
    case TG_FAB_SLACK_CABLE:
        return "slack_cable";
    case TG_FAB_CABLE_TOO_SHORT:
        return "cable_too_short";
    case TG_FAB_HOLE_BEYOND_END:
        return "hole_beyond_end";
    case TG_FAB_HOLE_CLASH:
        return "hole_clash";
    case TG_FAB_LOW_INSERTION:
        return "low_insertion";
    case TG_FAB_CABLE_TUBE:
        return "cable_tube";
    case TG_FAB_TUBE_TUBE:
        return "tube_tube";
    case TG_FAB_LOW_TENSION:
        return "low_tension";
    case TG_FAB_STRUT_BUCKLING:
        return "strut_buckling";
    }
    return "unknown";
}

const char *tg_fab_severity_name(tg_fab_severity s)
{
    return s == TG_FAB_ERROR ? "error" : "warning";
}

/* Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9). */
double tg_fab_segment_distance(const double p0[3], const double p1[3], const double q0[3],
                               const double q1[3])
{
    double d1[3], d2[3], rr[3];
    v3_sub(d1, p1, p0);
    v3_sub(d2, q1, q0);
    v3_sub(rr, p0, q0);
    double a = v3_dot(d1, d1), e = v3_dot(d2, d2), f = v3_dot(d2, rr);
    double s, t;
    if (a <= 0 && e <= 0) return v3_norm(rr);
    if (a <= 0) {
        s = 0;
        t = fmin(fmax(f / e, 0), 1);
    } else {
        double c = v3_dot(d1, rr);
        if (e <= 0) {
            t = 0;
            s = fmin(fmax(-c / a, 0), 1);
        } else {
            double b = v3_dot(d1, d2), den = a * e - b * b;
            s = den > 0 ? fmin(fmax((b * f - c * e) / den, 0), 1) : 0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = fmin(fmax(-c / a, 0), 1);
            } else if (t > 1) {
                t = 1;
                s = fmin(fmax((b - c) / a, 0), 1);
            }
        }
    }
    double cp[3], cq[3], dd[3];
    v3_axpy(cp, p0, s, d1);
    v3_axpy(cq, q0, t, d2);
    v3_sub(dd, cp, cq);
    return v3_norm(dd);
}

typedef struct hz_list {
    tg_fab_plan *p;
    int cap;
} hz_list;

static tg_status push(hz_list *L, tg_fab_hazard_kind kind, tg_fab_severity sev, int s0, int s1,
                      int c0, int c1, int h0, int h1, double value, double limit, tg_error *err,
                      const char *fmt, ...) __attribute__((format(printf, 13, 14)));

static tg_status push(hz_list *L, tg_fab_hazard_kind kind, tg_fab_severity sev, int s0, int s1,
                      int c0, int c1, int h0, int h1, double value, double limit, tg_error *err,
                      const char *fmt, ...)
{
    tg_fab_plan *p = L->p;
    if (p->n_hazards == L->cap) {
        int nc = L->cap ? 2 * L->cap : 16;
        tg_fab_hazard *nh = realloc(p->hazards, sizeof *nh * (size_t)nc);
        if (!nh) return tg_error_set(err, TG_ERR_NOMEM, "out of memory (hazard list)");
        p->hazards = nh;
        L->cap = nc;
    }
    tg_fab_hazard *h = &p->hazards[p->n_hazards++];
    memset(h, 0, sizeof *h);
    h->kind = kind;
    h->severity = sev;
    h->struts[0] = s0;
    h->struts[1] = s1;
    h->cables[0] = c0;
    h->cables[1] = c1;
    h->holes[0] = h0;
    h->holes[1] = h1;
    h->value = value;
    h->limit = limit;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(h->message, sizeof h->message, fmt, ap);
    va_end(ap);
    return TG_OK;
}

static int cmp_hazard(const void *a, const void *b)
{
    const tg_fab_hazard *x = a, *y = b;
    if (x->severity != y->severity) return x->severity == TG_FAB_ERROR ? -1 : 1;
    if (x->kind != y->kind) return (int)x->kind - (int)y->kind;
    for (int i = 0; i < 2; i++) {
        if (x->struts[i] != y->struts[i]) return x->struts[i] - y->struts[i];
        if (x->cables[i] != y->cables[i]) return x->cables[i] - y->cables[i];
        if (x->holes[i] != y->holes[i]) return x->holes[i] - y->holes[i];
    }
    return 0;
}

/* Ellipse radius along a direction at angle psi from the tube axis. */
static double ellipse_radius(double a_axial, double b_circ, double cpsi, double spsi)
{
    double den = sqrt(b_circ * b_circ * cpsi * cpsi + a_axial * a_axial * spsi * spsi);
    return den > 0 ? a_axial * b_circ / den : 0;
}

static double hole_ligament(const tg_fab_plan *p, const tg_fab_hole *x, const tg_fab_hole *y)
{
    const double r = p->parts.tube_od / 2;
    double dphi = fabs(x->angle_deg - y->angle_deg) / FAB_DEG;
    if (dphi > M_PI) dphi = 2 * M_PI - dphi;
    double darc = r * dphi, dax = fabs(x->from_tube_end - y->from_tube_end);
    double D = hypot(darc, dax);
    if (D <= 0) return -(x->elongated + y->elongated) / 2;
    double c = dax / D, s = darc / D, b = p->parts.hole_d / 2;
    return D - ellipse_radius(x->elongated / 2, b, c, s) -
           ellipse_radius(y->elongated / 2, b, c, s);
}

#define MM(x) ((x)*1000.0)

tg_status tg_fab_run_checks(tg_fab_plan *p, tg_error *err)
{
    hz_list L = {p, p->n_hazards};
    const tg_fab_parts *q = &p->parts;
    const double r = q->tube_od / 2;
    tg_status st;
    if (!p->certified &&
        (st = push(&L, TG_FAB_NOT_CERTIFIED, TG_FAB_ERROR, -1, -1, -1, -1, -1, -1, 0, 0, err,
                   "the design is not certified stable (fabricated anyway: --force)")))
        return st;
    const double tmax = p->bom.max_tension_n; /* the plan's bill of materials has it */
    for (int k = 0; k < p->n_cables; k++) {
        const tg_fab_cable *c = &p->cables[k];
        if (c->force_density > TG_TOL_STRESS_ZERO && c->tension < TG_TOL_LOW_TENSION * tmax &&
            (st = push(&L, TG_FAB_LOW_TENSION, TG_FAB_WARNING, c->strut[0], c->strut[1], k, -1, -1,
                       -1, c->tension, TG_TOL_LOW_TENSION * tmax, err,
                       "%s (%s to %s) carries %.2g %% of the largest cable tension (%.3g N "
                       "of %.4g N) in the most even self-stress: expect it slack after hand "
                       "tensioning, and the structure soft where it braces (`tensegrity balance` "
                       "raises it by moving the nodes a little)",
                       c->label, c->end_name[0], c->end_name[1], 100 * c->tension / tmax,
                       c->tension, tmax)))
            return st;
        if (c->force_density <= TG_TOL_STRESS_ZERO &&
            (st = push(&L, TG_FAB_SLACK_CABLE, TG_FAB_ERROR, c->strut[0], c->strut[1], k, -1, -1,
                       -1, c->tension, 0, err,
                       "%s (%s to %s) carries no tension in the self-stress (force "
                       "density %.3g): the design is wrong for fabrication",
                       c->label, c->end_name[0], c->end_name[1], c->force_density)))
            return st;
        if (c->wire <= 0 &&
            (st = push(&L, TG_FAB_CABLE_TOO_SHORT, TG_FAB_ERROR, c->strut[0], c->strut[1], k, -1,
                       c->hole[0], c->hole[1], c->wire, 0, err,
                       "%s: in-situ length %.1f mm leaves %.1f mm of wire after two %.1f mm "
                       "terminals",
                       c->label, MM(c->in_situ), MM(c->wire), MM(q->terminal_allowance))))
            return st;
    }
    for (int k = 0; k < p->n_struts; k++) {
        const tg_fab_strut *t = &p->struts[k];
        if (t->force * q->buckling_factor > t->buckling_load &&
            (st = push(&L, TG_FAB_STRUT_BUCKLING, TG_FAB_ERROR, k, -1, -1, -1, -1, -1, t->force,
                       t->buckling_load / q->buckling_factor, err,
                       "%s: compression %.4g N, but the %.1f mm long tube (%.1f x %.1f mm, E %.3g "
                       "GPa) buckles at %.4g N, under the safety factor %.3g (a larger diameter, a "
                       "thicker wall or a lower --pretension)",
                       t->label, t->force, MM(t->cut), MM(q->tube_od), MM(q->tube_wall),
                       q->tube_modulus / 1e9, t->buckling_load, q->buckling_factor)))
            return st;
        int h0 = p->strut_first_hole[k], h1 = p->strut_first_hole[k + 1];
        for (int a = h0; a < h1; a++) {
            const tg_fab_hole *x = &p->holes[a];
            const char *cl = p->cables[x->cable].label, end = x->end ? 'B' : 'A';
            if (x->from_node < -TG_FAB_LENGTH_EPS &&
                (st = push(&L, TG_FAB_HOLE_BEYOND_END, TG_FAB_WARNING, k, -1, x->cable, -1, a, -1,
                           x->from_node, 0, err,
                           "%s-%c: the hole of %s lies %.1f mm beyond the node (cable at %.1f deg "
                           "to the axis); the tube is extended by %.1f mm at this end",
                           t->label, end, cl, MM(-x->from_node), x->theta_deg, MM(t->ext[x->end]))))
                return st;
            if (x->insertion_deg < q->min_insertion_deg &&
                (st = push(&L, TG_FAB_LOW_INSERTION, TG_FAB_ERROR, k, -1, x->cable, -1, a, -1,
                           x->insertion_deg, q->min_insertion_deg, err,
                           "%s-%c: %s enters at %.1f deg to the axis, below the minimum %.1f deg "
                           "(hole %.1f mm long)",
                           t->label, end, cl, x->insertion_deg, q->min_insertion_deg,
                           MM(x->elongated))))
                return st;
            for (int b = a + 1; b < h1; b++) {
                const tg_fab_hole *y = &p->holes[b];
                if (y->end != x->end) continue;
                double lig = hole_ligament(p, x, y);
                if (lig < q->min_ligament &&
                    (st = push(&L, TG_FAB_HOLE_CLASH, TG_FAB_ERROR, k, -1, x->cable, y->cable, a, b,
                               lig, q->min_ligament, err,
                               "%s-%c: holes of %s and %s leave %.1f mm between their edges, below "
                               "the minimum ligament %.1f mm",
                               t->label, end, cl, p->cables[y->cable].label, MM(lig),
                               MM(q->min_ligament))))
                    return st;
            }
        }
    }
    const double ct = q->cable_d / 2 + r + q->clearance;
    for (int k = 0; k < p->n_cables; k++) {
        const tg_fab_cable *c = &p->cables[k];
        const double *a0 = c->end_pos[0], *a1 = c->end_pos[1];
        for (int j = 0; j < p->n_struts; j++) {
            if (j == c->strut[0] || j == c->strut[1]) continue;
            const tg_fab_strut *t = &p->struts[j];
            double d = tg_fab_segment_distance(a0, a1, t->end_pos[0], t->end_pos[1]);
            if (d < ct &&
                (st = push(&L, TG_FAB_CABLE_TUBE, TG_FAB_ERROR, j, -1, k, -1, -1, -1, d, ct, err,
                           "%s passes %.1f mm from the axis of %s, closer than cable radius + "
                           "tube radius + clearance = %.1f mm",
                           c->label, MM(d), t->label, MM(ct))))
                return st;
        }
    }
    const double tt = 2 * r + q->clearance;
    for (int i = 0; i < p->n_struts; i++)
        for (int j = i + 1; j < p->n_struts; j++) {
            const tg_fab_strut *a = &p->struts[i], *b = &p->struts[j];
            double d =
                tg_fab_segment_distance(a->end_pos[0], a->end_pos[1], b->end_pos[0], b->end_pos[1]);
            if (d < tt &&
                (st = push(&L, TG_FAB_TUBE_TUBE, TG_FAB_ERROR, i, j, -1, -1, -1, -1, d, tt, err,
                           "tubes %s and %s come within %.1f mm axis to axis, closer than 2r + "
                           "clearance = %.1f mm",
                           a->label, b->label, MM(d), MM(tt))))
                return st;
        }
    if (p->n_hazards > 1) qsort(p->hazards, (size_t)p->n_hazards, sizeof *p->hazards, cmp_hazard);
    return TG_OK;
}
