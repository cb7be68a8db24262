/* balance.c: see balance.h. */
#include "balance.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "connect.h"
#include "lp.h"
#include "stability.h"
#include "tg_tol.h"
#include "tg_json.h"
#include "util.h"

void tg_balance_result_free(tg_balance_result *r)
{
    if (!r) return;
    tg_structure_free(&r->shape);
    memset(r, 0, sizeof *r);
}

/* A linearised row: lo <= g . (d of nodes node[0..3]) <= hi (node[k] < 0: unused). */
typedef struct watch_row {
    int node[4];
    double g[12];
    tg_lp_bound type;
    double lo, hi;
} watch_row;

typedef struct ctx {
    const tg_structure *s;
    int n, m, ns;
    double b[3], l;  /* normalisation of the input */
    double *e, *len; /* unit directions and lengths at the current positions (normalised) */
    int *ri, *ci;    /* triplets of the linearised LP */
    double *v;
    /* The linearised LP, kept from one iteration to the next: its rows and columns stay
     * the same and the step moves the shape a little, so the last optimal basis is a warm
     * start (measured: a 24-node form-found shape, 276 members, 119 steps, cold with the
     * presolver 553 simplex iterations and 53 ms a step) */
    tg_lp *lp;
    int warm;      /* lp holds the last step's optimal basis */
    tg_lp *tlp;    /* the exact tension LP's (stability.h, tg_tension_lp), likewise kept */
    size_t cap_nz; /* entries of ri, ci, v */
    /* What fab measures and balancing must not spoil (balance.h): the strut distance kept
     * (normalised; 0: none) and, per (strut end, cable at it), the insertion angle kept
     * (radians, ins_lim; ins[4 k] node, ins[4 k + 1] the strut's other end, ins[4 k + 2]
     * the cable's other end, ins[4 k + 3] the strut). Near a limit, each gets a linearised row of
     * the step LP (watch, after its n3 + nc rows; lp_watch of them exist, the unused ones free). */
    double gap;
    char *pair_watch;                  /* per pair of struts (k < l: index k ns + l): watched */
    int n_ins, ins_from, ins_to, *ins; /* entries; the watched ones: [ins_from, ins_to) */
    double ins_lim;
    int n_watch, cap_watch, lp_watch;
    struct watch_row *watch;
    tg_error *err;
} ctx;

static tg_status nomem(ctx *c)
{
    return tg_error_set(c->err, TG_ERR_NOMEM, "balance: out of memory");
}

static void directions(ctx *c, const double *q)
{
    for (int k = 0; k < c->m; k++) {
        tg_pair p = tg_structure_member(c->s, k);
        double d[3], nn = 0;
        for (int a = 0; a < 3; a++) {
            d[a] = q[3 * p.a + a] - q[3 * p.b + a];
            nn += d[a] * d[a];
        }
        nn = sqrt(nn);
        c->len[k] = nn;
        for (int a = 0; a < 3; a++)
            c->e[3 * k + a] = d[a] / nn;
    }
}

static watch_row *new_watch(ctx *c)
{
    if (c->n_watch == c->cap_watch) {
        int cap = c->cap_watch ? 2 * c->cap_watch : 64;
        watch_row *w = realloc(c->watch, sizeof(watch_row) * (size_t)cap);
        if (!w) return NULL;
        c->watch = w;
        c->cap_watch = cap;
    }
    watch_row *w = c->watch + c->n_watch++;
    memset(w, 0, sizeof *w);
    w->node[0] = w->node[1] = w->node[2] = w->node[3] = -1;
    return w;
}

/* The smallest distance between two struts without a common node at q (normalised;
 * INFINITY when there is no such pair), and the smallest of the watched pairs (all when
 * c->pair_watch is NULL). With reach >= 0, the watched pairs closer than c->gap + reach get
 * a watch row, dist + grad . d >= gap, with the distance's gradient: the closest
 * points x_a = a0 + u (a1 - a0), x_b = b0 + v (b1 - b0) and e = (x_a - x_b) / |x_a - x_b|
 * give (1 - u) e, u e, -(1 - v) e, -v e (the closest-point parameters are optimal, so their
 * own change is of second order). */
static tg_status strut_gaps(ctx *c, const double *q, double reach, double *min_gap,
                            double *min_watched)
{
    const tg_structure *s = c->s;
    double mg = INFINITY;
    *min_watched = INFINITY;
    for (int k = 0; k < c->ns; k++)
        for (int l = k + 1; l < c->ns; l++) {
            tg_pair a = s->struts[k], b = s->struts[l];
            if (tg_pair_shares_node(a, b)) continue;
            const double *a0 = q + 3 * a.a, *a1 = q + 3 * a.b, *b0 = q + 3 * b.a, *b1 = q + 3 * b.b;
            double u, v, dist = tg_segment_closest(a0, a1, b0, b1, &u, &v);
            if (dist < mg) mg = dist;
            if (c->pair_watch && !c->pair_watch[(size_t)k * (size_t)c->ns + (size_t)l]) continue;
            if (dist < *min_watched) *min_watched = dist;
            if (!(reach >= 0) || !(dist < c->gap + reach) || !(dist > 0)) continue;
            watch_row *w = new_watch(c);
            if (!w) return nomem(c);
            w->node[0] = a.a, w->node[1] = a.b, w->node[2] = b.a, w->node[3] = b.b;
            for (int r = 0; r < 3; r++) {
                double e = ((a0[r] + u * (a1[r] - a0[r])) - (b0[r] + v * (b1[r] - b0[r]))) / dist;
                w->g[r] = (1 - u) * e, w->g[3 + r] = u * e;
                w->g[6 + r] = -(1 - v) * e, w->g[9 + r] = -v * e;
            }
            /* d = 0 stays feasible when an accepted step ended within TG_TOL_STRUT_GAP
             * under the distance */
            w->type = TG_LP_LOWER;
            w->lo = fmin(0, c->gap - dist);
        }
    *min_gap = mg;
    return TG_OK;
}

/* The insertion angle of entry k at q (fab.h: the acute angle between the cable's line and
 * the strut's axis), with the unit directions u (strut), v (cable) from the node, their
 * lengths and u . v. */
static double insertion(const ctx *c, const double *q, int k, double u[3], double v[3], double *lu,
                        double *lv, double *uv)
{
    const int *e = c->ins + 4 * k;
    const double *pi = q + 3 * e[0], *pj = q + 3 * e[1], *pc = q + 3 * e[2];
    double a = 0, b = 0, dot = 0;
    for (int r = 0; r < 3; r++) {
        u[r] = pj[r] - pi[r];
        v[r] = pc[r] - pi[r];
        a += u[r] * u[r];
        b += v[r] * v[r];
    }
    a = sqrt(a), b = sqrt(b);
    for (int r = 0; r < 3; r++) {
        u[r] /= a;
        v[r] /= b;
        dot += u[r] * v[r];
    }
    *lu = a, *lv = b, *uv = fmax(-1, fmin(1, dot));
    return acos(fabs(*uv));
}

/* The largest shortfall of an insertion angle under the kept one at q among entries
 * [from, to) (radians; <= 0: none short), *min_angle the smallest angle. With reach >= 0
 * (the largest move of a node), the entries a step could take under the kept angle get a
 * watch row: with f = sign(u . v) u . v = cos(angle), f + grad f . d <= cos(kept), where
 * d(u . v)/dp_j = (v - (u . v) u) / |p_j - p_i|, d(u . v)/dp_c = (u - (u . v) v) / |p_c -
 * p_i| and p_i gets minus both. */
static tg_status insertion_angles(ctx *c, const double *q, int from, int to, double reach,
                                  double *worst, double *min_angle)
{
    double wst = -INFINITY, mn = INFINITY, keep = c->ins_lim;
    for (int k = from; k < to; k++) {
        double u[3], v[3], lu, lv, uv, ang = insertion(c, q, k, u, v, &lu, &lv, &uv);
        if (ang < mn) mn = ang;
        if (keep - ang > wst) wst = keep - ang;
        if (!(reach >= 0)) continue;
        /* a direction turns by at most asin(x / l) when its ends move by x apart */
        double xu = 2 * reach / lu, xv = 2 * reach / lv;
        double turn = (xu < 1 ? asin(xu) : M_PI) + (xv < 1 ? asin(xv) : M_PI);
        if (!(ang < keep + turn)) continue;
        watch_row *w = new_watch(c);
        if (!w) return nomem(c);
        const int *e = c->ins + 4 * k;
        double sg = uv >= 0 ? 1 : -1;
        w->node[0] = e[0], w->node[1] = e[1], w->node[2] = e[2];
        for (int r = 0; r < 3; r++) {
            double gj = sg * (v[r] - uv * u[r]) / lu, gc = sg * (u[r] - uv * v[r]) / lv;
            w->g[3 + r] = gj, w->g[6 + r] = gc, w->g[r] = -gj - gc;
        }
        w->type = TG_LP_UPPER;
        w->hi = fmax(0, cos(keep) - sg * uv);
    }
    *worst = wst;
    if (min_angle) *min_angle = mn;
    return TG_OK;
}

/* The linearised LP at q (normalised) with forces w: columns w (m), t, d (3n) with
 * d in [lo, hi]; maximise t. On success *t_lin is its optimum, d the step and w_lin the
 * forces it predicts at q + d. */
static tg_status linear_step(ctx *c, const double *q, const double *w, const double *lo,
                             const double *hi, double time_limit, tg_interrupt_flag *intr,
                             double *d, double *w_lin, double *t_lin, int *ok)
{
    int n = c->n, m = c->m, nc = m - c->ns, n3 = 3 * n;
    *ok = 0;
    directions(c, q);
    tg_status st = TG_OK;
    if (c->lp && tg_lp_is_dead(c->lp)) { /* a GLPK error elsewhere took every problem with it */
        tg_lp_free(c->lp);
        c->lp = NULL;
        c->warm = 0;
    }
    if (!c->lp) {
        if ((st = tg_lp_new(&c->lp, n3 + nc, m + 1 + n3, 1, c->err))) return st;
        c->lp_watch = 0;
    }
    tg_lp *lp = c->lp;
    double *diag = calloc(9 * (size_t)n, sizeof(double)), *x = NULL;
    if (!diag) {
        st = nomem(c);
        goto done;
    }
    int nz = 0, row = n3;
    for (int k = 0; k < m; k++) {
        tg_pair p = tg_structure_member(c->s, k);
        const double *e = c->e + 3 * k;
        /* R(q)^T w: a force along e_k, -e_k on node a's rows, +e_k on node b's */
        for (int a = 0; a < 3; a++) {
            c->ri[nz] = 3 * p.a + a, c->ci[nz] = k, c->v[nz++] = -e[a];
            c->ri[nz] = 3 * p.b + a, c->ci[nz] = k, c->v[nz++] = e[a];
        }
        if (k < c->ns) {
            if ((st = tg_lp_set_col_bounds(lp, k, TG_LP_UPPER, 0, 0, c->err))) goto done;
        } else {
            if ((st = tg_lp_set_col_bounds(lp, k, TG_LP_BOTH, 0, 1, c->err))) goto done;
            c->ri[nz] = row, c->ci[nz] = k, c->v[nz++] = 1;
            c->ri[nz] = row, c->ci[nz] = m, c->v[nz++] = -1;
            if ((st = tg_lp_set_row_bounds(lp, row, TG_LP_LOWER, 0, 0, c->err))) goto done;
            row++;
        }
        /* -K(w) d: P = w_k / L_k (I - e e^T); node i's rows get -P d_i + P d_j */
        double P[9];
        for (int r = 0; r < 3; r++)
            for (int s2 = 0; s2 < 3; s2++)
                P[3 * r + s2] = w[k] / c->len[k] * ((r == s2) - e[r] * e[s2]);
        for (int q2 = 0; q2 < 9; q2++) {
            diag[9 * p.a + q2] -= P[q2];
            diag[9 * p.b + q2] -= P[q2];
            if (P[q2] == 0) continue;
            int r = q2 / 3, s2 = q2 % 3;
            c->ri[nz] = 3 * p.a + r, c->ci[nz] = m + 1 + 3 * p.b + s2, c->v[nz++] = P[q2];
            c->ri[nz] = 3 * p.b + r, c->ci[nz] = m + 1 + 3 * p.a + s2, c->v[nz++] = P[q2];
        }
    }
    for (int i = 0; i < n; i++)
        for (int q2 = 0; q2 < 9; q2++)
            if (diag[9 * i + q2] != 0) {
                c->ri[nz] = 3 * i + q2 / 3, c->ci[nz] = m + 1 + 3 * i + q2 % 3;
                c->v[nz++] = diag[9 * i + q2];
            }
    if (c->gap > 0 || c->ins_to > c->ins_from) {
        /* what a step can spoil: every coordinate moves at most rmax, a node sqrt(3) rmax,
         * a closest point as far, a distance twice that */
        double rmax = 0, mg, wst;
        for (int i = 0; i < n3; i++)
            rmax = fmax(rmax, fmax(-lo[i], hi[i]));
        double reach = sqrt(3.0) * rmax * (1 + 1e-9);
        c->n_watch = 0;
        double mw;
        if (c->gap > 0 && (st = strut_gaps(c, q, 2 * reach, &mg, &mw))) goto done;
        if ((st = insertion_angles(c, q, c->ins_from, c->ins_to, reach, &wst, NULL))) goto done;
        size_t need = (size_t)nz + 12 * (size_t)c->n_watch;
        if (need > c->cap_nz) {
            int *ri = realloc(c->ri, sizeof(int) * need);
            if (ri) c->ri = ri;
            int *ci = realloc(c->ci, sizeof(int) * need);
            if (ci) c->ci = ci;
            double *v = realloc(c->v, sizeof(double) * need);
            if (v) c->v = v;
            if (!ri || !ci || !v) {
                st = nomem(c);
                goto done;
            }
            c->cap_nz = need;
        }
        if (c->n_watch > c->lp_watch) {
            int first = 0;
            if ((st = tg_lp_add_rows(lp, c->n_watch - c->lp_watch, &first, c->err))) goto done;
            c->lp_watch = c->n_watch;
        }
        /* rows no watch uses stay in the LP, free and empty, so that the basis keeps its
         * shape from one step to the next */
        for (int j = 0; j < c->lp_watch; j++) {
            int rw = n3 + nc + j;
            if (j >= c->n_watch) {
                if ((st = tg_lp_set_row_bounds(lp, rw, TG_LP_FREE, 0, 0, c->err))) goto done;
                continue;
            }
            const watch_row *wr = c->watch + j;
            if ((st = tg_lp_set_row_bounds(lp, rw, wr->type, wr->lo, wr->hi, c->err))) goto done;
            for (int a = 0; a < 4; a++)
                for (int r = 0; r < 3 && wr->node[a] >= 0; r++) {
                    if (wr->g[3 * a + r] == 0) continue;
                    c->ri[nz] = rw, c->ci[nz] = m + 1 + 3 * wr->node[a] + r;
                    c->v[nz++] = wr->g[3 * a + r];
                }
        }
    }
    for (int i = 0; i < n3; i++) {
        if ((st = tg_lp_set_row_bounds(lp, i, TG_LP_FIXED, 0, 0, c->err))) goto done;
        if ((st = tg_lp_set_col_bounds(lp, m + 1 + i, lo[i] < hi[i] ? TG_LP_BOTH : TG_LP_FIXED,
                                       lo[i], lo[i] < hi[i] ? hi[i] : lo[i], c->err)))
            goto done;
    }
    if ((st = tg_lp_set_col_bounds(lp, m, TG_LP_BOTH, 0, 1, c->err)) ||
        (st = tg_lp_set_obj(lp, m, 1, c->err)) ||
        (st = tg_lp_load_matrix(lp, nz, c->ri, c->ci, c->v, c->err)))
        goto done;
    tg_lp_params prm = {0};
    prm.time_limit = time_limit;
    /* GLPK's primal simplex was seen cycling on this LP (a 24-node structure, minutes):
     * an iteration limit sends such a solve to Clp */
    prm.iteration_limit = TG_BALANCE_LP_ITERATIONS_PER_ROW * (n3 + nc + c->lp_watch + m + 1 + n3);
    prm.interrupt = intr;
    tg_lp_result res;
    tg_error e1 = {0};
    x = malloc(sizeof(double) * (size_t)(m + 1 + n3));
    if (!x) {
        st = nomem(c);
        goto done;
    }
    tg_status s1 = TG_ERR_SOLVER;
    int answered = 0;
    if (c->warm) {
        /* from the last step's basis (the objective is the same, the bounds moved with the
         * trust region) */
        if ((st = tg_lp_solve_warm(lp, &prm, &res, &answered, c->err))) goto done;
        if (!answered && tg_lp_is_dead(lp)) {
            /* GLPK gave up on the problem object: a new one, cold */
            free(x);
            free(diag);
            tg_lp_free(lp);
            c->lp = NULL;
            c->warm = 0;
            return linear_step(c, q, w, lo, hi, time_limit, intr, d, w_lin, t_lin, ok);
        }
        if (answered) s1 = TG_OK;
    }
    if (!answered) {
        /* cold, as before the warm start: the presolver from the standard basis */
        prm.presolve = 1;
        s1 = tg_lp_solve(lp, &prm, &res, &e1);
    }
    c->warm = !s1 && res.outcome == TG_LP_OPTIMAL;
    if (s1 == TG_ERR_INTERRUPTED || s1 == TG_ERR_NOMEM) {
        *c->err = e1;
        st = s1;
        goto done;
    }
    if (s1 || res.outcome == TG_LP_HIT_LIMIT) {
        s1 = tg_lp_solve_clp_of(lp, time_limit, &res, x, NULL, &e1);
        if (s1 == TG_ERR_NOMEM) {
            *c->err = e1;
            st = s1;
            goto done;
        }
        /* a failed or limited step is no step: the trust radius shrinks */
        if (s1 || res.outcome != TG_LP_OPTIMAL) goto done;
    } else if (res.outcome != TG_LP_OPTIMAL) {
        goto done;
    } else {
        tg_lp_get_primal(lp, x);
    }
    memcpy(d, x + m + 1, sizeof(double) * (size_t)n3);
    memcpy(w_lin, x, sizeof(double) * (size_t)m);
    *t_lin = res.objective;
    *ok = 1;
done:
    free(x);
    free(diag);
    if (st || tg_lp_is_dead(lp)) {
        tg_lp_free(lp);
        c->lp = NULL;
        c->warm = 0;
    }
    return st;
}

/* The pairs of struts at least c->gap apart at q0, to TG_TOL_STRUT_GAP (watched; the others
 * are counted). */
static tg_status watch_pairs(ctx *c, const double *q0, tg_balance_result *out)
{
    const tg_structure *s = c->s;
    size_t ns = (size_t)c->ns;
    c->pair_watch = calloc(ns * ns + 1, 1);
    if (!c->pair_watch) return nomem(c);
    for (int k = 0; k < c->ns; k++)
        for (int l = k + 1; l < c->ns; l++) {
            tg_pair a = s->struts[k], b = s->struts[l];
            if (tg_pair_shares_node(a, b)) continue;
            double dist =
                tg_segment_distance(q0 + 3 * a.a, q0 + 3 * a.b, q0 + 3 * b.a, q0 + 3 * b.b);
            /* within TG_TOL_STRUT_GAP of D counts as at D: an accepted step may end there,
             * and balancing a balanced shape again must hold those pairs still (design's
             * stress route balances twice under a strut distance constraint) */
            if (dist >= c->gap - TG_TOL_STRUT_GAP)
                c->pair_watch[(size_t)k * ns + (size_t)l] = 1;
            else
                out->strut_distance_unwatched++;
        }
    return TG_OK;
}

/* The (strut end, cable) entries (for the angles reported, watched or not) and the insertion
 * angle kept: options.min_insertion_deg (none when 0). A cable to the strut's other end
 * has no hole to speak of. */
static tg_status insertion_setup(ctx *c, const double *q0, const tg_balance_options *opt,
                                 tg_balance_result *out)
{
    const tg_structure *s = c->s;
    double keep = opt->min_insertion_deg;
    int cap = 0;
    for (int k = 0; k < s->n_cables; k++)
        for (int e = 0; e < 2; e++) {
            int i = e ? s->cables[k].b : s->cables[k].a;
            for (int l = 0; l < s->n_struts; l++)
                cap += s->struts[l].a == i || s->struts[l].b == i;
        }
    c->ins = malloc(sizeof(int) * 4 * (size_t)(cap + 1));
    if (!c->ins) return nomem(c);
    for (int k = 0; k < s->n_cables; k++)
        for (int e = 0; e < 2; e++) {
            int i = e ? s->cables[k].b : s->cables[k].a, o = e ? s->cables[k].a : s->cables[k].b;
            for (int l = 0; l < s->n_struts; l++) {
                tg_pair st = s->struts[l];
                if (st.a != i && st.b != i) continue;
                int j = st.a == i ? st.b : st.a;
                if (j == o) continue;
                int *en = c->ins + 4 * c->n_ins;
                en[0] = i, en[1] = j, en[2] = o, en[3] = l;
                c->n_ins++;
            }
        }
    /* Those already under the limit are not watched: fab calls them errors whatever
     * balancing does, and holding each at its own angle held balancing with them (CGAL's
     * P.off, 20 cables under 20 degrees at the input: 1.3e-4 instead of 4.7 %). They go
     * first, the watched ones after them. */
    double mn = INFINITY;
    c->ins_lim = keep * M_PI / 180;
    int low = 0, *sorted = malloc(sizeof(int) * 4 * (size_t)(c->n_ins + 1));
    char *under = malloc((size_t)c->n_ins + 1);
    if (!sorted || !under) {
        free(sorted);
        free(under);
        return nomem(c);
    }
    for (int k = 0; k < c->n_ins; k++) {
        double u[3], v[3], lu, lv, uv, a = insertion(c, q0, k, u, v, &lu, &lv, &uv);
        mn = fmin(mn, a);
        under[k] = a < c->ins_lim - TG_TOL_INSERTION; /* as watch_pairs' slack */
        low += under[k];
    }
    for (int k = 0, i0 = 0, i1 = low; k < c->n_ins; k++)
        memcpy(sorted + 4 * (under[k] ? i0++ : i1++), c->ins + 4 * k, sizeof(int) * 4);
    free(c->ins);
    free(under);
    c->ins = sorted;
    out->insertion_before = out->insertion_after = c->n_ins ? mn * 180 / M_PI : NAN;
    c->ins_from = low;
    c->ins_to = opt->min_insertion_deg > 0 ? c->n_ins : low;
    out->insertion_kept = opt->min_insertion_deg > 0 ? keep : 0;
    out->insertion_unwatched = low;
    return TG_OK;
}

tg_status tg_balance(const tg_structure *s, const tg_balance_options *opt, tg_balance_result *out,
                     tg_error *err)
{
    memset(out, 0, sizeof *out);
    double t0 = tg_now();
    double budget = opt->budget > 0 ? opt->budget : TG_BALANCE_BUDGET;
    int max_it = opt->max_iterations > 0 ? opt->max_iterations : TG_BALANCE_ITERATIONS;
    double target = opt->target > 0 ? opt->target : TG_BALANCE_TARGET;
    if (!(opt->budget >= 0) || !isfinite(opt->budget) || !(opt->target >= 0) ||
        !(opt->target <= 1) || opt->max_iterations < 0 || !(opt->lp_time_limit >= 0) ||
        !isfinite(opt->min_strut_distance) || !(opt->min_insertion_deg >= 0) ||
        !(opt->min_insertion_deg < 90))
        return tg_error_set(err, TG_ERR_INVALID,
                            "balance: the budget must be >= 0, the target in [0, 1], the "
                            "iterations and time limit >= 0, the strut distance finite, the "
                            "insertion angle in [0, 90) degrees");
    tg_balance_options o2 = *opt; /* every LP gets a time limit: GLPK can stall */
    if (!(o2.lp_time_limit > 0)) o2.lp_time_limit = TG_BALANCE_LP_SECONDS;
    opt = &o2;
    ctx c = {0};
    c.s = s;
    c.n = s->n_nodes;
    c.m = tg_structure_n_members(s);
    c.ns = s->n_struts;
    c.err = err;
    c.l = tg_structure_diagonal(s);
    tg_structure_centroid(s, c.b);
    int n3 = 3 * c.n, m = c.m;
    size_t nnz = 6 * (size_t)m + 2 * (size_t)m + 18 * (size_t)m + 9 * (size_t)c.n + 1;
    c.cap_nz = nnz;
    c.e = malloc(sizeof(double) * 3 * (size_t)(m + 1));
    c.len = malloc(sizeof(double) * (size_t)(m + 1));
    c.ri = malloc(sizeof(int) * nnz);
    c.ci = malloc(sizeof(int) * nnz);
    c.v = malloc(sizeof(double) * nnz);
    double *q0 = malloc(sizeof(double) * (size_t)n3), *q = malloc(sizeof(double) * (size_t)n3);
    double *d = malloc(sizeof(double) * (size_t)n3), *lo = malloc(sizeof(double) * (size_t)n3);
    double *hi = malloc(sizeof(double) * (size_t)n3), *p = malloc(sizeof(double) * (size_t)n3);
    double *w = malloc(sizeof(double) * (size_t)(m + 1)),
           *w2 = malloc(sizeof(double) * (size_t)(m + 1));
    double *wl = malloc(sizeof(double) * (size_t)(m + 1));
    double *qd = malloc(sizeof(double) * (size_t)n3);
    double *hist = NULL; /* accepted iterates, model units */
    tg_status st = TG_OK;
    if (!c.e || !c.len || !c.ri || !c.ci || !c.v || !q0 || !q || !d || !lo || !hi || !p || !w ||
        !w2 || !wl || !qd) {
        st = nomem(&c);
        goto done;
    }
    if (!(c.l > 0)) {
        st = tg_error_set(err, TG_ERR_INVALID, "balance: a structure of no size");
        goto done;
    }
    for (int i = 0; i < c.n; i++)
        for (int a = 0; a < 3; a++)
            q0[3 * i + a] = (s->nodes[3 * i + a] - c.b[a]) / c.l;
    memcpy(q, q0, sizeof(double) * (size_t)n3);
    double gap0, gw;
    if ((st = strut_gaps(&c, q0, -1, &gap0, &gw))) goto done;
    out->strut_distance_before = isfinite(gap0) ? gap0 * c.l : NAN;
    if (isfinite(gap0) && !(opt->min_strut_distance < 0)) {
        /* no two struts at least D apart at the input (TG_BALANCE_STRUT_DISTANCE of the
         * diagonal by default) end closer than D; those already closer are not watched, as
         * the insertion angles under their limit (insertion_setup) */
        c.gap =
            opt->min_strut_distance > 0 ? opt->min_strut_distance / c.l : TG_BALANCE_STRUT_DISTANCE;
        if ((st = watch_pairs(&c, q0, out))) goto done;
    }
    out->strut_distance_kept = c.gap * c.l;
    if ((st = insertion_setup(&c, q0, opt, out))) goto done;
    int feasible = 0;
    double t = 0;
    if ((st = tg_tension_lp(s, NULL, opt->lp_time_limit, opt->interrupt, &c.tlp, &t, w, &feasible,
                            err)))
        goto done;
    if (!feasible) {
        st = tg_error_set(err, TG_ERR_INVALID,
                          "balance: the tension LP has no solution (no self-stress with every "
                          "cable in tension): nothing to balance");
        goto done;
    }
    out->ratio_before = t;
    {
        int rigid = 0;
        if ((st = tg_first_order_rigid_at(s, s->nodes, opt->seed, opt->lp_time_limit,
                                          opt->interrupt, &rigid, err)))
            goto done;
        if (!rigid) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "balance: the input is not first-order rigid (check it; balance "
                              "keeps a stable structure stable, it does not make one)");
            goto done;
        }
    }
    hist = malloc(sizeof(double) * (size_t)n3 * (size_t)(max_it + 1));
    if (!hist) {
        st = nomem(&c);
        goto done;
    }
    /* Two ways to pick the forces of the next linearisation: those the step's LP predicted
     * (mode 0) or the exact LP's at the new shape (mode 1). The exact LP is degenerate and
     * its optimal forces jump between vertices; the predicted ones can drift. Each stalls
     * on some inputs (measured: a 24-node design stuck at 3e-6 in one mode reached 1.1e-2
     * in the other, a torus 0.9 % against 6 %), so when the trust radius collapses the
     * iteration restarts in the other mode, up to TG_BALANCE_RESTARTS times, and stops when
     * a whole run gained less than TG_BALANCE_GAIN. */
    double r = TG_BALANCE_FIRST_STEP, t_run = t, t_window = t;
    int it = 0, mode = 0, restarts = 0;
    for (; it < max_it && t < target; it++) {
        if (it > 0 && it % TG_BALANCE_WINDOW == 0) {
            /* a window without real gain counts as a collapse */
            if (t < t_window * (1 + TG_BALANCE_GAIN)) r = 0;
            t_window = t;
        }
        if (r < TG_BALANCE_MIN_STEP) {
            if (restarts == TG_BALANCE_RESTARTS ||
                (restarts > 0 && t < t_run * (1 + TG_BALANCE_GAIN)))
                break;
            restarts++;
            mode = !mode;
            r = TG_BALANCE_FIRST_STEP;
            t_run = t_window = t;
            int f0 = 0;
            for (int i = 0; i < n3; i++)
                p[i] = q[i] * c.l + c.b[i % 3];
            if ((st = tg_tension_lp(s, p, opt->lp_time_limit, opt->interrupt, &c.tlp, &t, w, &f0,
                                    err)))
                goto done;
        }
        for (int i = 0; i < n3; i++) {
            lo[i] = fmax(-r, q0[i] - budget - q[i]);
            hi[i] = fmin(r, q0[i] + budget - q[i]);
        }
        double tl = 0;
        int ok = 0;
        if ((st = linear_step(&c, q, w, lo, hi, opt->lp_time_limit, opt->interrupt, d, wl, &tl,
                              &ok)))
            goto done;
        double t2 = 0;
        int f2 = 0;
        if (ok) {
            /* the LP meets its bounds only to its feasibility tolerance: the budget is a
             * promise (a node never ends farther than it from its input), so clamp */
            for (int i = 0; i < n3; i++)
                d[i] = fmin(fmax(d[i], lo[i]), hi[i]);
            if (c.gap > 0 || c.ins_to > c.ins_from) {
                /* the watch rows are linear: a step that brings two struts closer or a
                 * cable nearer its strut's axis all the same (to second order) is no step */
                double g2 = INFINITY, a2 = 0;
                for (int i = 0; i < n3; i++)
                    qd[i] = q[i] + d[i];
                double g2all;
                if (c.gap > 0 && (st = strut_gaps(&c, qd, -1, &g2all, &g2))) goto done;
                if ((st = insertion_angles(&c, qd, c.ins_from, c.ins_to, -1, &a2, NULL))) goto done;
                if (g2 < c.gap - TG_TOL_STRUT_GAP || a2 > TG_TOL_INSERTION) ok = 0;
            }
        }
        if (ok) {
            for (int i = 0; i < n3; i++)
                p[i] = (q[i] + d[i]) * c.l + c.b[i % 3];
            if ((st = tg_tension_lp(s, p, opt->lp_time_limit, opt->interrupt, &c.tlp, &t2, w2, &f2,
                                    err)))
                goto done;
        }
        if (ok && f2 && t2 > t) {
            for (int i = 0; i < n3; i++)
                q[i] += d[i];
            memcpy(hist + (size_t)out->accepted * n3, p, sizeof(double) * (size_t)n3);
            out->accepted++;
            t = t2;
            memcpy(w, mode ? w2 : wl, sizeof(double) * (size_t)m);
            r *= 1.5;
        } else {
            r *= 0.5;
        }
        if (opt->progress) {
            tg_balance_progress pr = {it + 1, out->accepted, t, r};
            opt->progress(opt->progress_ctx, &pr);
        }
    }
    out->restarts = restarts;
    out->iterations = it;
    /* the latest accepted iterate that is first-order rigid (bisection; the input is) */
    int good = -1, k = out->accepted - 1;
    if (k >= 0) {
        int rigid = 0;
        if ((st = tg_first_order_rigid_at(s, hist + (size_t)k * n3, opt->seed, opt->lp_time_limit,
                                          opt->interrupt, &rigid, err)))
            goto done;
        if (rigid) {
            good = k;
        } else {
            out->backtracked = 1;
            int a = -1, b = k; /* a rigid (-1: the input), b not */
            while (b - a > 1) {
                int mid = (a + b) / 2;
                if ((st = tg_first_order_rigid_at(s, hist + (size_t)mid * n3, opt->seed,
                                                  opt->lp_time_limit, opt->interrupt, &rigid, err)))
                    goto done;
                if (rigid)
                    a = mid;
                else
                    b = mid;
            }
            good = a;
        }
    }
    if ((st = tg_structure_copy(&out->shape, s, err))) goto done;
    if (good >= 0) {
        memcpy(out->shape.nodes, hist + (size_t)good * n3, sizeof(double) * (size_t)n3);
        /* the ratio of record cold, as check computes it */
        if ((st = tg_tension_lp(s, out->shape.nodes, opt->lp_time_limit, opt->interrupt, NULL,
                                &out->ratio_after, NULL, &feasible, err)))
            goto done;
    } else {
        out->ratio_after = out->ratio_before;
    }
    if ((st = tg_first_order_rigid_at(s, out->shape.nodes, opt->seed, opt->lp_time_limit,
                                      opt->interrupt, &out->rigid, err)))
        goto done;
    tg_node_displacement(c.n, out->shape.nodes, s->nodes, c.l, &out->delta, &out->Delta);
    for (int i = 0; i < n3; i++)
        qd[i] = (out->shape.nodes[i] - c.b[i % 3]) / c.l;
    double gap1, gw1;
    if ((st = strut_gaps(&c, qd, -1, &gap1, &gw1))) goto done;
    out->strut_distance_after = isfinite(gap1) ? gap1 * c.l : NAN;
    if (c.n_ins) {
        double wst, mn;
        if ((st = insertion_angles(&c, qd, 0, c.n_ins, -1, &wst, &mn))) goto done;
        out->insertion_after = mn * 180 / M_PI;
    }
done:
    out->seconds = tg_now() - t0;
    if (st) tg_structure_free(&out->shape);
    tg_lp_free(c.lp);
    tg_lp_free(c.tlp);
    free(c.e);
    free(c.len);
    free(c.ri);
    free(c.ci);
    free(c.v);
    free(q0);
    free(q);
    free(d);
    free(lo);
    free(hi);
    free(p);
    free(w);
    free(w2);
    free(wl);
    free(qd);
    free(hist);
    free(c.watch);
    free(c.pair_watch);
    free(c.ins);
    return st;
}

char *tg_balance_meta_json(const tg_balance_result *r, const tg_balance_options *o)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddNumberToObject(j, "budget", o->budget > 0 ? o->budget : TG_BALANCE_BUDGET);
    cJSON_AddNumberToObject(j, "target", o->target > 0 ? o->target : TG_BALANCE_TARGET);
    cJSON_AddNumberToObject(j, "max_iterations",
                            o->max_iterations > 0 ? o->max_iterations : TG_BALANCE_ITERATIONS);
    cJSON_AddNumberToObject(j, "seed", (double)o->seed);
    cJSON_AddNumberToObject(j, "tension_ratio_before", r->ratio_before);
    cJSON_AddNumberToObject(j, "tension_ratio_after", r->ratio_after);
    cJSON_AddNumberToObject(j, "iterations", r->iterations);
    cJSON_AddNumberToObject(j, "accepted", r->accepted);
    cJSON_AddNumberToObject(j, "restarts", r->restarts);
    cJSON_AddBoolToObject(j, "rigid", r->rigid);
    cJSON_AddBoolToObject(j, "backtracked", r->backtracked);
    cJSON_AddNumberToObject(j, "delta", r->delta);
    cJSON_AddNumberToObject(j, "Delta", r->Delta);
    cJSON_AddNumberToObject(j, "min_strut_distance", o->min_strut_distance);
    cJSON_AddNumberToObject(j, "strut_distance_kept", r->strut_distance_kept);
    tg_json_add_finite(j, "strut_distance_before", r->strut_distance_before);
    tg_json_add_finite(j, "strut_distance_after", r->strut_distance_after);
    cJSON_AddNumberToObject(j, "strut_pairs_unwatched", r->strut_distance_unwatched);
    cJSON_AddNumberToObject(j, "insertion_kept_deg", r->insertion_kept);
    tg_json_add_finite(j, "insertion_before_deg", r->insertion_before);
    tg_json_add_finite(j, "insertion_after_deg", r->insertion_after);
    cJSON_AddNumberToObject(j, "insertion_pairs_unwatched", r->insertion_unwatched);
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    char *t = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return t;
}
