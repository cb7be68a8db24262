/* balance.c: see balance.h. */
#include "balance.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lp.h"
#include "stability.h"
#include "tg_json.h"
#include "util.h"

void tg_balance_result_free(tg_balance_result *r)
{
    if (!r) return;
    tg_structure_free(&r->shape);
    memset(r, 0, sizeof *r);
}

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
    int warm;   /* lp holds the last step's optimal basis */
    tg_lp *tlp; /* the exact tension LP's (stability.h, tg_tension_lp), likewise kept */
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
    if (!c->lp && (st = tg_lp_new(&c->lp, n3 + nc, m + 1 + n3, 1, c->err))) return st;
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
    prm.iteration_limit = TG_BALANCE_LP_ITERATIONS_PER_ROW * (n3 + nc + m + 1 + n3);
    prm.interrupt = intr;
    tg_lp_result res;
    tg_error e1 = {0};
    x = malloc(sizeof(double) * (size_t)(m + 1 + n3));
    if (!x) {
        st = nomem(c);
        goto done;
    }
    tg_status s1 = TG_ERR_SOLVER;
    if (c->warm) {
        /* from the last step's basis: the dual simplex (the objective is the same, the
         * bounds moved with the trust region) */
        prm.use_dual = 1;
        s1 = tg_lp_solve(lp, &prm, &res, &e1);
        if (s1 == TG_ERR_INTERRUPTED || s1 == TG_ERR_NOMEM) {
            *c->err = e1;
            st = s1;
            goto done;
        }
        if ((s1 || res.outcome != TG_LP_OPTIMAL) && tg_lp_is_dead(lp)) {
            /* GLPK gave up on the problem object: a new one, cold */
            free(x);
            free(diag);
            tg_lp_free(lp);
            c->lp = NULL;
            c->warm = 0;
            return linear_step(c, q, w, lo, hi, time_limit, intr, d, w_lin, t_lin, ok);
        }
        prm.use_dual = 0;
    }
    if (s1 || res.outcome != TG_LP_OPTIMAL) {
        /* cold, as before the warm start: the presolver from the standard basis */
        tg_lp_reset_basis(lp);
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

tg_status tg_balance(const tg_structure *s, const tg_balance_options *opt, tg_balance_result *out,
                     tg_error *err)
{
    memset(out, 0, sizeof *out);
    double t0 = tg_now();
    double budget = opt->budget > 0 ? opt->budget : TG_BALANCE_BUDGET;
    int max_it = opt->max_iterations > 0 ? opt->max_iterations : TG_BALANCE_ITERATIONS;
    double target = opt->target > 0 ? opt->target : TG_BALANCE_TARGET;
    if (!(opt->budget >= 0) || !isfinite(opt->budget) || !(opt->target >= 0) ||
        !(opt->target <= 1) || opt->max_iterations < 0 || !(opt->lp_time_limit >= 0))
        return tg_error_set(err, TG_ERR_INVALID,
                            "balance: the budget must be >= 0, the target in [0, 1], the "
                            "iterations and time limit >= 0");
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
    double *hist = NULL; /* accepted iterates, model units */
    tg_status st = TG_OK;
    if (!c.e || !c.len || !c.ri || !c.ci || !c.v || !q0 || !q || !d || !lo || !hi || !p || !w ||
        !w2 || !wl) {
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
    free(hist);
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
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    char *t = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return t;
}
