/* stability.c: see stability.h. Paper Sec. 5.2 (items 1), Roth & Whiteley 1981 (item 2),
 * Connelly 1982 / Connelly & Whiteley 1996 (item 3). */
#include "stability.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "linalg.h"
#include "lp.h"
#include "tg_tol.h"
#include "util.h"

const char *tg_stability_class_name(tg_stability_class c)
{
    switch (c) {
    case TG_CLASS_RIGID:
        return "rigid";
    case TG_CLASS_SUPER_STABLE:
        return "super-stable";
    case TG_CLASS_PRESTRESS_STABLE:
        return "prestress-stable";
    case TG_CLASS_NOT_CERTIFIED:
        return "not-certified";
    case TG_CLASS_UNSTABLE:
        return "unstable";
    }
    return "unknown";
}

void tg_stability_free(tg_stability *r)
{
    if (!r) return;
    free(r->flex);
    free(r->stress);
    memset(r, 0, sizeof *r);
}

void tg_random_objective(uint64_t *seed, int n3, double *g)
{
    tg_rng r;
    tg_rng_seed(&r, *seed);
    double nrm = 0.0;
    for (int k = 0; k < n3; k++) {
        g[k] = tg_rng_normal(&r);
        nrm += g[k] * g[k];
    }
    nrm = sqrt(nrm);
    for (int k = 0; k < n3; k++)
        g[k] = nrm > 0 ? g[k] / nrm : 1.0;
    *seed = tg_rng_next(&r);
}

/* Normalised coordinates q = (p - b) / l and unit member directions e_k = (q_a - q_b)/|.|. */
typedef struct geom {
    int n, m, n_struts;
    double *q;   /* 3n */
    double *e;   /* 3m */
    double *len; /* m, normalised lengths */
    tg_pair *mem;
    double b[3], l;
} geom;

static void geom_free(geom *g)
{
    free(g->q);
    free(g->e);
    free(g->len);
    free(g->mem);
    memset(g, 0, sizeof *g);
}

static tg_status geom_build(geom *g, const tg_structure *s, const double *pos, tg_error *err)
{
    memset(g, 0, sizeof *g);
    g->n = s->n_nodes;
    g->m = tg_structure_n_members(s);
    g->n_struts = s->n_struts;
    g->q = malloc(sizeof(double) * 3 * (size_t)(g->n + 1));
    g->e = malloc(sizeof(double) * 3 * (size_t)(g->m + 1));
    g->len = malloc(sizeof(double) * (size_t)(g->m + 1));
    g->mem = malloc(sizeof(tg_pair) * (size_t)(g->m + 1));
    if (!g->q || !g->e || !g->len || !g->mem) {
        geom_free(g);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    tg_structure tmp = *s;
    if (pos) tmp.nodes = (double *)pos;
    tg_structure_centroid(&tmp, g->b);
    g->l = tg_structure_diagonal(&tmp);
    if (!(g->l > 0) || !isfinite(g->l)) {
        geom_free(g);
        return tg_error_set(err, TG_ERR_INVALID,
                            "the nodes span no volume (bounding box diagonal %g)", g->l);
    }
    for (int i = 0; i < g->n; i++)
        for (int c = 0; c < 3; c++)
            g->q[3 * i + c] = (tmp.nodes[3 * i + c] - g->b[c]) / g->l;
    for (int k = 0; k < g->m; k++) {
        tg_pair p = tg_structure_member(s, k);
        g->mem[k] = p;
        double d[3], nn = 0;
        for (int c = 0; c < 3; c++) {
            d[c] = g->q[3 * p.a + c] - g->q[3 * p.b + c];
            nn += d[c] * d[c];
        }
        nn = sqrt(nn);
        if (!(nn > TG_TOL_ZERO_LENGTH)) {
            geom_free(g);
            return tg_error_set(err, TG_ERR_INVALID, "member %d (nodes %d, %d) has zero length", k,
                                p.a, p.b);
        }
        g->len[k] = nn;
        for (int c = 0; c < 3; c++)
            g->e[3 * k + c] = d[c] / nn;
    }
    return TG_OK;
}

/* ---- item 1: the first-order LP --------------------------------------------------- */

struct tg_flex_lp {
    tg_lp *lp;
    const int *kept; /* the next solve starts from this basis (tg_flex_lp_set_basis) */
    long iterations; /* simplex iterations so far */
    tg_interrupt_flag *interrupt;
    const tg_structure *s;
    geom g;
    int solves;
    double seconds;
    double feas_tol; /* 0 = TG_TOL_LP_FEAS */
    int cold;        /* the basis was reset: the next solve is a cold (dual simplex) one */
    int clp_solves;  /* solves handed to Clp by tg_flex_lp_maximise_retry */
    int exact;       /* the next solve in rational arithmetic (the retry's last resort) */
    int fallback;    /* the next solve is a GLPK fallback of the retry chain */
    int *basis;      /* the basis of the last first-try solve that succeeded */
    int have_basis;
    int no_exact;           /* tg_flex_lp_set_exact_fallback(0) */
    double certify;         /* optima at or under this must be certified (tg_flex_lp_set_certify) */
    int short_chain;        /* tg_flex_lp_set_short_chain */
    int claimed_infeasible; /* the last solve called the LP (always feasible) infeasible */
    double slack;           /* tg_flex_lp_set_slack */
    double bound;           /* the last certificate's bound */
    int uncertified;        /* optima the duals did not certify (answered by the next solver) */
    double *y;              /* m + 6 row duals */
    int *cols;
    double *vals;
    char *active;
};

/* Row k (member): e_k.(d_a - d_b); rows m..m+2 translations; m+3..m+5 rotations. */
static tg_status flex_fill_rows(tg_flex_lp *f, tg_error *err)
{
    geom *g = &f->g;
    tg_status st;
    for (int k = 0; k < g->m; k++) {
        tg_pair p = g->mem[k];
        for (int c = 0; c < 3; c++) {
            f->cols[c] = 3 * p.a + c;
            f->vals[c] = g->e[3 * k + c];
            f->cols[3 + c] = 3 * p.b + c;
            f->vals[3 + c] = -g->e[3 * k + c];
        }
        if ((st = tg_lp_set_row(f->lp, k, 6, f->cols, f->vals, err))) return st;
    }
    /* Eq. 4, rotation part: sum_i q_i x d_i = 0, component c. */
    for (int c = 0; c < 3; c++) {
        int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        int len = 0;
        for (int i = 0; i < g->n; i++) {
            /* (q x d)_c = q_c1 d_c2 - q_c2 d_c1 */
            f->cols[len] = 3 * i + c2;
            f->vals[len++] = g->q[3 * i + c1];
            f->cols[len] = 3 * i + c1;
            f->vals[len++] = -g->q[3 * i + c2];
        }
        if ((st = tg_lp_set_row(f->lp, g->m + 3 + c, len, f->cols, f->vals, err))) return st;
    }
    return TG_OK;
}

/* (Re)build f->lp from f->g and f->active: the box, Eq. 5 per member (a switched-off member
 * free), Eq. 4. Also how the LP recovers after a GLPK internal error killed its problem
 * object (seen: an assertion in GLPK's primal ratio test, spxprim.c "teta_lim >= 0.0", on a
 * 56-seed arch). */
static tg_status flex_build_lp(tg_flex_lp *f, tg_error *err)
{
    tg_lp_free(f->lp);
    f->lp = NULL;
    int n = f->g.n, m = f->g.m;
    tg_status st = tg_lp_new(&f->lp, m + 6, 3 * n, 1, err);
    if (st) return st;
    for (int j = 0; j < 3 * n; j++)
        if ((st = tg_lp_set_col_bounds(f->lp, j, TG_LP_BOTH, -1.0, 1.0, err))) return st;
    for (int k = 0; k < m; k++) {
        int strut = k < f->g.n_struts;
        tg_lp_bound b = !f->active[k] ? TG_LP_FREE : strut ? TG_LP_LOWER : TG_LP_UPPER;
        if ((st = tg_lp_set_row_bounds(f->lp, k, b, -f->slack, f->slack, err))) return st;
    }
    for (int r = 0; r < 6; r++)
        if ((st = tg_lp_set_row_bounds(f->lp, m + r, TG_LP_FIXED, 0.0, 0.0, err))) return st;
    /* Eq. 4, translation part: these rows never change. */
    for (int c = 0; c < 3; c++) {
        for (int i = 0; i < n; i++) {
            f->cols[i] = 3 * i + c;
            f->vals[i] = 1.0;
        }
        if ((st = tg_lp_set_row(f->lp, m + c, n, f->cols, f->vals, err))) return st;
    }
    f->cold = 1;
    return flex_fill_rows(f, err);
}

tg_status tg_flex_lp_new(tg_flex_lp **out, const tg_structure *s, tg_error *err)
{
    *out = NULL;
    tg_flex_lp *f = calloc(1, sizeof *f);
    if (!f) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_status st = geom_build(&f->g, s, NULL, err);
    if (st) {
        free(f);
        return st;
    }
    f->s = s;
    int n = f->g.n, m = f->g.m;
    f->cols = malloc(sizeof(int) * (size_t)(6 * n + 6));
    f->vals = malloc(sizeof(double) * (size_t)(6 * n + 6));
    f->active = malloc((size_t)m + 1);
    f->basis = malloc(sizeof(int) * (size_t)(m + 6 + 3 * n));
    f->y = malloc(sizeof(double) * (size_t)(m + 6));
    f->certify = TG_TOL_FLEX;
    if (!f->cols || !f->vals || !f->active || !f->basis || !f->y) {
        tg_flex_lp_free(f);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    memset(f->active, 1, (size_t)m + 1);
    if ((st = flex_build_lp(f, err))) {
        tg_flex_lp_free(f);
        return st;
    }
    *out = f;
    return TG_OK;
}

void tg_flex_lp_free(tg_flex_lp *f)
{
    if (!f) return;
    tg_lp_free(f->lp);
    geom_free(&f->g);
    free(f->cols);
    free(f->vals);
    free(f->active);
    free(f->basis);
    free(f->y);
    free(f);
}

tg_status tg_flex_lp_set_positions(tg_flex_lp *f, const double *positions, tg_error *err)
{
    geom ng;
    tg_status st = geom_build(&ng, f->s, positions, err);
    if (st) return st;
    geom_free(&f->g);
    f->g = ng;
    return tg_lp_is_dead(f->lp) ? flex_build_lp(f, err) : flex_fill_rows(f, err);
}

tg_status tg_flex_lp_set_member_active(tg_flex_lp *f, int member, int active, tg_error *err)
{
    if (member < 0 || member >= f->g.m)
        return tg_error_set(err, TG_ERR_INTERNAL, "member %d out of range", member);
    f->active[member] = (char)(active != 0);
    if (tg_lp_is_dead(f->lp)) return flex_build_lp(f, err);
    int strut = member < f->g.n_struts;
    /* Freeing the row (instead of deleting it) keeps the simplex basis valid. */
    tg_lp_bound b = !active ? TG_LP_FREE : strut ? TG_LP_LOWER : TG_LP_UPPER;
    return tg_lp_set_row_bounds(f->lp, member, b, -f->slack, f->slack, err);
}

tg_status tg_flex_lp_set_slack(tg_flex_lp *f, double slack, tg_error *err)
{
    f->slack = slack > 0 ? slack : 0.0;
    if (tg_lp_is_dead(f->lp)) return flex_build_lp(f, err);
    for (int k = 0; k < f->g.m; k++) {
        if (!f->active[k]) continue;
        tg_lp_bound b = k < f->g.n_struts ? TG_LP_LOWER : TG_LP_UPPER;
        tg_status st = tg_lp_set_row_bounds(f->lp, k, b, -f->slack, f->slack, err);
        if (st) return st;
    }
    return TG_OK;
}

/* Weak duality, checked in our own arithmetic: for row multipliers y of the right signs
 * (>= 0 on a cable row e.d <= 0, <= 0 on a strut row e.d >= 0, any on Eq. 4, 0 on a free
 * row), every feasible d has y.(A d) <= 0, so g.d = y.(A d) + z.d <= sum_j |z_j| with
 * z = g - A^T y (the box |d_j| <= 1). The solver's duals, with any wrong-signed entry set
 * to 0, give that bound whatever went wrong inside the solver; both signs of y are tried
 * (each is a valid bound). Seen on an 84-seed arch: GLPK and Clp both called optima of 0
 * where a flex of value 0.7 existed. */
static double dual_bound(const tg_flex_lp *f, const double *g, const double *y, int *best_sign)
{
    const geom *gm = &f->g;
    int n = gm->n, m = gm->m;
    double best = INFINITY;
    if (best_sign) *best_sign = 1;
    double *z = f->vals; /* 6n + 6 >= 3n scratch */
    for (int sign = -1; sign <= 1; sign += 2) {
        memcpy(z, g, sizeof(double) * 3 * (size_t)n);
        for (int k = 0; k < m; k++) {
            double yk = sign * y[k];
            if (!f->active[k] || (k < gm->n_struts ? yk > 0 : yk < 0)) continue;
            tg_pair p = gm->mem[k];
            for (int c = 0; c < 3; c++) {
                z[3 * p.a + c] -= yk * gm->e[3 * k + c];
                z[3 * p.b + c] += yk * gm->e[3 * k + c];
            }
        }
        for (int c = 0; c < 3; c++) {
            double yt = sign * y[m + c], yr = sign * y[m + 3 + c];
            int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            for (int i = 0; i < n; i++) {
                z[3 * i + c] -= yt;
                z[3 * i + c2] -= yr * gm->q[3 * i + c1];
                z[3 * i + c1] += yr * gm->q[3 * i + c2];
            }
        }
        double b = 0;
        for (int j = 0; j < 3 * n; j++)
            b += fabs(z[j]);
        if (b < best) {
            best = b;
            if (best_sign) *best_sign = sign;
        }
    }
    return best;
}

double tg_flex_lp_dual_bound(const tg_flex_lp *f, const double *g, const double *y)
{
    return dual_bound(f, g, y, NULL);
}

/* The solver's duals polished in our own arithmetic: on the rows they use (the right
 * signs, nonzero) and Eq. 4, the least-squares multipliers of g (dgelsd); keeps them in
 * f->y when they bound the value better. For solvers without a refinement of their own
 * (Clp), whose duals on the degenerate LPs of 56+ seeds carry errors of 1e-6. */
static tg_status polish_duals(tg_flex_lp *f, const double *g, tg_error *err)
{
    const geom *gm = &f->g;
    int n3 = 3 * gm->n, m = gm->m, sign = 1;
    double before = dual_bound(f, g, f->y, &sign);
    int *use = malloc(sizeof(int) * (size_t)(m + 6));
    if (!use) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    int k = 0;
    for (int r = 0; r < m; r++) {
        double yr = sign * f->y[r];
        if (f->active[r] && yr != 0 && (r < gm->n_struts ? yr < 0 : yr > 0)) use[k++] = r;
    }
    for (int r = m; r < m + 6; r++)
        use[k++] = r;
    int ld = n3 > k ? n3 : k;
    double *a = calloc((size_t)n3 * (size_t)k, sizeof(double));
    double *b = malloc(sizeof(double) * (size_t)ld);
    double *y2 = calloc((size_t)m + 6, sizeof(double));
    tg_status st = TG_OK;
    if (!a || !b || !y2) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int t = 0; t < k; t++) {
        double *col = a + (size_t)t * (size_t)n3;
        int r = use[t];
        if (r < m) {
            tg_pair p = gm->mem[r];
            for (int c = 0; c < 3; c++) {
                col[3 * p.a + c] = gm->e[3 * r + c];
                col[3 * p.b + c] = -gm->e[3 * r + c];
            }
        } else if (r < m + 3) {
            for (int i = 0; i < gm->n; i++)
                col[3 * i + (r - m)] = 1.0;
        } else {
            int c = r - m - 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            for (int i = 0; i < gm->n; i++) {
                col[3 * i + c2] = gm->q[3 * i + c1];
                col[3 * i + c1] = -gm->q[3 * i + c2];
            }
        }
    }
    memcpy(b, g, sizeof(double) * (size_t)n3);
    if ((st = tg_la_lstsq(n3, k, a, b, err))) goto done;
    for (int t = 0; t < k; t++)
        y2[use[t]] = sign * b[t];
    if (dual_bound(f, g, y2, NULL) < before) memcpy(f->y, y2, sizeof(double) * (size_t)(m + 6));
done:
    free(use);
    free(a);
    free(b);
    free(y2);
    return st;
}

/* An optimum at or under f->certify (a "no flex" answer) stands only when its duals bound
 * the LP's value by TG_TOL_FLEX (dual_bound); otherwise it is the solver's error. */
static tg_status certify_optimum(tg_flex_lp *f, const double *g, double value, tg_error *err)
{
    if (!(value <= f->certify)) return TG_OK;
    f->bound = dual_bound(f, g, f->y, NULL);
    if (f->bound > TG_TOL_FLEX) {
        tg_status st = polish_duals(f, g, err);
        if (st) return st;
        f->bound = dual_bound(f, g, f->y, NULL);
    }
    if (f->bound <= TG_TOL_FLEX) return TG_OK;
    f->uncertified++;
    return tg_error_set(err, TG_ERR_SOLVER,
                        "first-order LP: the optimum %.3g is not certified by its duals (bound "
                        "%.3g > %g)",
                        value, f->bound, TG_TOL_FLEX);
}

tg_status tg_flex_lp_maximise(tg_flex_lp *f, const double *g, double time_limit, double *value,
                              double *d, tg_error *err)
{
    tg_status st = tg_lp_set_obj_all(f->lp, g, err);
    if (st) return st;
    tg_lp_params prm = {0};
    prm.time_limit = time_limit;
    prm.interrupt = f->interrupt;
    prm.feas_tol = f->feas_tol;
    /* Box-bounded columns make every basis dual feasible after a bound flip, so the dual
     * simplex suits a cold start; a warm start after an objective change stays primal
     * feasible, so the primal simplex suits it. */
    prm.use_dual = f->solves == 0 || f->cold;
    prm.exact = f->exact;
    /* A deterministic stall detector (stability.h): the time limit stays as a safety net */
    if (!f->exact)
        prm.iteration_limit = (f->fallback ? TG_FLEX_ITERATIONS_FALLBACK : TG_FLEX_ITERATIONS) *
                              (f->g.m + 6 + 3 * f->g.n);
    const int *kept = f->kept;
    f->kept = NULL;
    int limit = prm.iteration_limit;
    if (kept && !f->exact) {
        prm.use_dual = 1;
        prm.iteration_limit = (int)(TG_FLEX_ITERATIONS_KEPT * (f->g.m + 6 + 3 * f->g.n)) + 1;
    }
    f->cold = 0;
    tg_lp_result res;
    st = tg_lp_solve(f->lp, &prm, &res, err);
    f->iterations += res.iterations;
    f->seconds += res.seconds;
    if (!st && kept && !f->exact && res.outcome == TG_LP_HIT_LIMIT) {
        /* the dual simplex stalled: the primal from the same basis */
        tg_lp_set_basis(f->lp, kept);
        prm.use_dual = 0;
        prm.iteration_limit = limit;
        st = tg_lp_solve(f->lp, &prm, &res, err);
        f->iterations += res.iterations;
        f->seconds += res.seconds;
    }
    f->solves++;
    if (st) return st;
    if (res.outcome == TG_LP_HIT_LIMIT)
        return tg_error_set(err, TG_ERR_LIMIT, "first-order LP: time or iteration limit reached");
    f->claimed_infeasible = res.outcome == TG_LP_INFEASIBLE;
    if (res.outcome != TG_LP_OPTIMAL)
        /* d = 0 is always feasible and the box bounds the objective. */
        return tg_error_set(err, TG_ERR_SOLVER,
                            "first-order LP: solver reports %s for a feasible bounded problem",
                            res.outcome == TG_LP_INFEASIBLE ? "infeasibility" : "unboundedness");
    if ((st = tg_lp_get_row_duals_refined(f->lp, f->y, err))) return st;
    if ((st = certify_optimum(f, g, res.objective, err))) return st;
    *value = res.objective;
    if (d) tg_lp_get_primal(f->lp, d);
    if (!f->fallback && !f->exact) {
        tg_lp_get_basis(f->lp, f->basis);
        f->have_basis = 1;
    }
    return TG_OK;
}

int tg_flex_lp_basis_size(const tg_flex_lp *f)
{
    return tg_lp_rows(f->lp) + tg_lp_cols(f->lp);
}

void tg_flex_lp_get_basis(const tg_flex_lp *f, int *stat)
{
    tg_lp_get_basis(f->lp, stat);
}

void tg_flex_lp_set_basis(tg_flex_lp *f, const int *stat)
{
    if (tg_lp_is_dead(f->lp)) return; /* the retry chain rebuilds it */
    tg_lp_set_basis(f->lp, stat);
    f->cold = 0;
    f->kept = stat;
}

long tg_flex_lp_iterations(const tg_flex_lp *f)
{
    return f->iterations;
}

void tg_flex_lp_reset_basis(tg_flex_lp *f)
{
    tg_lp_reset_basis(f->lp);
    f->cold = 1;
}
void tg_flex_lp_set_short_chain(tg_flex_lp *f, int on)
{
    f->short_chain = on != 0;
}
void tg_flex_lp_set_certify(tg_flex_lp *f, double claim)
{
    f->certify = claim;
}
int tg_flex_lp_uncertified(const tg_flex_lp *f)
{
    return f->uncertified;
}
void tg_flex_lp_set_exact_fallback(tg_flex_lp *f, int on)
{
    f->no_exact = !on;
}
void tg_flex_lp_set_feas_tol(tg_flex_lp *f, double tol)
{
    f->feas_tol = tol > 0 ? tol : 0.0;
}

/* The current LP (objective already set by tg_flex_lp_maximise) solved by Clp, cold. GLPK
 * then goes on from the basis of its last successful first try (or cold when there is
 * none): installing Clp's optimal basis in GLPK was tried, and simplification then
 * accepted a removal that a fresh LP refuted. TG_ERR_SOLVER when Clp has no optimum
 * either. */
static tg_status clp_maximise(tg_flex_lp *f, const double *g, double time_limit, double *value,
                              double *d, tg_error *err)
{
    tg_status st = tg_lp_set_obj_all(f->lp, g, err);
    if (st) return st == TG_ERR_NOMEM ? st : TG_ERR_SOLVER;
    int n = 3 * f->g.n;
    double *x = malloc(sizeof(double) * (size_t)(n ? n : 1));
    if (!x) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_lp_result res;
    tg_error e2 = {0};
    st = tg_lp_solve_clp_of(f->lp, time_limit, &res, x, f->y, &e2);
    if (st == TG_ERR_NOMEM) {
        free(x);
        if (err) *err = e2;
        return st;
    }
    f->solves++;
    f->seconds += res.seconds;
    f->clp_solves++;
    if (st || res.outcome != TG_LP_OPTIMAL) {
        st = tg_error_set(err, TG_ERR_SOLVER, "first-order LP: Clp found no optimum either (%s)",
                          st                                ? e2.msg
                          : res.outcome == TG_LP_INFEASIBLE ? "infeasible"
                                                            : "limit");
        goto done;
    }
    if ((st = certify_optimum(f, g, res.objective, err))) goto done;
    *value = res.objective;
    if (d) memcpy(d, x, sizeof(double) * (size_t)n);
    /* GLPK goes on from its own last good basis: it fits a problem that differs from the
     * next one by a few rows, where a cold solve costs 5-10 warm ones (84 seeds) */
    if (f->have_basis && !tg_lp_is_dead(f->lp)) {
        tg_lp_set_basis(f->lp, f->basis);
        f->cold = 0;
    } else {
        tg_flex_lp_reset_basis(f);
    }
done:
    free(x);
    return st;
}

/* A GLPK internal error leaves the problem object dead: build it again. */
static tg_status revive(tg_flex_lp *f, tg_error *err)
{
    return tg_lp_is_dead(f->lp) ? flex_build_lp(f, err) : TG_OK;
}

/* Raised flag: TG_ERR_INTERRUPTED. Polled before each fallback: a solve that ends on its
 * iteration or time limit never reaches GLPK's slice poll, and Clp cannot be interrupted
 * (a 104-seed verification, GLPK's limits and Clp's 5 s in turn, ran 130 s past SIGTERM). */
static tg_status poll(const tg_flex_lp *f, tg_error *err)
{
    return f->interrupt && *f->interrupt
               ? tg_error_set(err, TG_ERR_INTERRUPTED, "interrupted during an LP solve")
               : TG_OK;
}

tg_status tg_flex_lp_maximise_retry(tg_flex_lp *f, const double *g, double time_limit,
                                    double *value, double *d, int *cold, int *loose, tg_error *err)
{
    tg_status st = tg_flex_lp_maximise(f, g, time_limit, value, d, err);
    if (st != TG_ERR_LIMIT && st != TG_ERR_SOLVER) return st;
    tg_status ps = poll(f, err); /* st is needed below: which way the first try failed */
    if (ps) return ps;
    if (st == TG_ERR_SOLVER && f->claimed_infeasible && f->have_basis && !tg_lp_is_dead(f->lp)) {
        /* GLPK's warm primal simplex calls d = 0 infeasible now and then (at TG_TOL_LP_FEAS
         * the rounding of a degenerate basis is enough): once more from the last good
         * basis at TG_TOL_LP_FEAS_RETRY, before any cold solve (measured on the bench's
         * form-found arch56: a third of all solves ended so, and this answered 72 of 150;
         * simplification 9.9 s -> 6.7 s, undecided tests 12 -> 3; arch84 190 s -> 149 s).
         * A "no flex" answer is certified by its duals as any other. */
        double keep = f->feas_tol;
        tg_lp_set_basis(f->lp, f->basis);
        f->feas_tol = TG_TOL_LP_FEAS_RETRY;
        st = tg_flex_lp_maximise(f, g, time_limit, value, d, err);
        f->feas_tol = keep;
        if (st != TG_ERR_LIMIT && st != TG_ERR_SOLVER) {
            if (loose) (*loose)++;
            return st;
        }
    }
    if ((st = poll(f, err))) return st;
    if (cold) (*cold)++;
    /* A second solver first: Clp, cold (a tenth of a second where a cold GLPK solve of the
     * same degenerate LP stalled for minutes). */
    if ((st = revive(f, err))) return st;
    if ((st = clp_maximise(f, g, time_limit, value, d, err)) != TG_ERR_SOLVER) return st;
    if (f->short_chain) return st;
    if ((st = poll(f, err)) || (st = revive(f, err))) return st;
    tg_flex_lp_reset_basis(f);
    f->fallback = 1;
    st = tg_flex_lp_maximise(f, g, TG_FLEX_FALLBACK_SECONDS, value, d, err);
    if (st != TG_ERR_SOLVER && st != TG_ERR_LIMIT) {
        f->fallback = 0;
        return st;
    }
    if (loose) (*loose)++;
    if ((st = poll(f, err)) || (st = revive(f, err))) return st;
    double keep = f->feas_tol;
    tg_flex_lp_reset_basis(f);
    f->feas_tol = TG_TOL_LP_FEAS_RETRY;
    st = tg_flex_lp_maximise(f, g, TG_FLEX_FALLBACK_SECONDS, value, d, err);
    f->feas_tol = keep;
    f->fallback = 0;
    if (st != TG_ERR_SOLVER && st != TG_ERR_LIMIT) return st;
    if (f->no_exact) return st;
    /* Every floating-point try contradicted d = 0 being feasible (seen on the degenerate
     * LPs of 56- and 84-seed arches): GLPK's rational simplex settles it exactly. */
    if ((st = poll(f, err)) || (st = revive(f, err))) return st;
    f->exact = 1;
    st = tg_flex_lp_maximise(f, g, TG_FLEX_FALLBACK_SECONDS, value, d, err);
    f->exact = 0;
    return st;
}

void tg_flex_lp_normalisation(const tg_flex_lp *f, double centroid[3], double *scale)
{
    memcpy(centroid, f->g.b, sizeof(double) * 3);
    *scale = f->g.l;
}

void tg_flex_lp_set_interrupt(tg_flex_lp *f, tg_interrupt_flag *flag)
{
    f->interrupt = flag;
}

int tg_flex_lp_solves(const tg_flex_lp *f)
{
    return f->solves;
}
double tg_flex_lp_seconds(const tg_flex_lp *f)
{
    return f->seconds;
}

static tg_status first_order(const tg_structure *s, const tg_stability_options *opt,
                             tg_stability *r, tg_error *err)
{
    tg_flex_lp *f = NULL;
    tg_status st = tg_flex_lp_new(&f, s, err);
    if (st) return st;
    tg_flex_lp_set_interrupt(f, opt->interrupt);
    int n3 = 3 * s->n_nodes;
    double *g = malloc(sizeof(double) * (size_t)n3);
    double *d = malloc(sizeof(double) * (size_t)n3);
    if (!g || !d) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    uint64_t seed = opt->seed;
    tg_random_objective(&seed, n3, g);
    double best = -INFINITY;
    /* An objective whose LP no solver of the retry chain answers (seen on a simplified
     * 84-seed arch: GLPK warm and cold, Clp, and 60 s of exact arithmetic) is replaced by
     * the next one of the seed's sequence, up to TG_FIRST_ORDER_OBJECTIVES in all; exact
     * arithmetic is kept for the last. */
    int attempt = 0;
    tg_flex_lp_set_exact_fallback(f, 0);
    for (int pass = 0; pass < 2; pass++) {
        double v;
        st = tg_flex_lp_maximise_retry(f, g, opt->lp_time_limit, &v, d, NULL, NULL, err);
        if ((st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) &&
            attempt + 1 < TG_FIRST_ORDER_OBJECTIVES) {
            attempt++;
            r->objectives_replaced++;
            if (attempt + 1 == TG_FIRST_ORDER_OBJECTIVES) tg_flex_lp_set_exact_fallback(f, 1);
            tg_random_objective(&seed, n3, g);
            best = -INFINITY;
            pass = -1;
            continue;
        }
        if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) {
            /* no solver answers, or none with a certificate, even the last objective: the
             * LP cannot show rigidity, which is a verdict, not a failed call */
            r->first_order_unanswered = 1;
            best = NAN;
            st = TG_OK;
            break;
        }
        if (st) goto done;
        if (v > best) {
            best = v;
            if (v > TG_TOL_FLEX) {
                if (!r->flex && !(r->flex = malloc(sizeof(double) * (size_t)n3))) {
                    st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
                    goto done;
                }
                memcpy(r->flex, d, sizeof(double) * (size_t)n3);
            }
        }
        if (opt->interrupt && *opt->interrupt) {
            st = tg_error_set(err, TG_ERR_INTERRUPTED, "interrupted");
            goto done;
        }
        /* A flex settles the verdict: the second LP (for -g) is needed only to prove
         * rigidity (Sec. 5.2: a flex s has g.s > 0 or -g.s > 0). */
        if (best > TG_TOL_FLEX) break;
        for (int k = 0; k < n3; k++)
            g[k] = -g[k];
    }
    r->lp_value = best;
    r->rigid = !r->first_order_unanswered && !(best > TG_TOL_FLEX);
    r->flex_norm = 0.0;
    if (r->flex) {
        for (int i = 0; i < s->n_nodes; i++) {
            double a =
                sqrt(r->flex[3 * i] * r->flex[3 * i] + r->flex[3 * i + 1] * r->flex[3 * i + 1] +
                     r->flex[3 * i + 2] * r->flex[3 * i + 2]);
            if (a > r->flex_norm) r->flex_norm = a;
        }
    }
done:
    r->first_order_seconds = tg_flex_lp_seconds(f);
    r->lp_solves += tg_flex_lp_solves(f);
    r->lp_seconds += tg_flex_lp_seconds(f);
    tg_flex_lp_free(f);
    free(g);
    free(d);
    return st;
}

/* ---- item 2: rank and self-stress --------------------------------------------------- */

/* R^T R restricted to members with use[k] != 0 (all when use is NULL), dense 3n x 3n. */
static double *gram_matrix(const geom *g, const char *use, double *gersh)
{
    size_t N = 3 * (size_t)g->n;
    double *a = calloc(N * N, sizeof(double));
    if (!a) return NULL;
    for (int k = 0; k < g->m; k++) {
        if (use && !use[k]) continue;
        const double *e = g->e + 3 * k;
        int ends[2] = {g->mem[k].a, g->mem[k].b};
        for (int x = 0; x < 2; x++)
            for (int y = 0; y < 2; y++) {
                double sg = x == y ? 1.0 : -1.0;
                for (int c = 0; c < 3; c++)
                    for (int c2 = 0; c2 < 3; c2++)
                        a[(size_t)(3 * ends[y] + c2) * N + (size_t)(3 * ends[x] + c)] +=
                            sg * e[c] * e[c2];
            }
    }
    double gb = 0.0;
    for (size_t j = 0; j < N; j++) {
        double sum = 0;
        for (size_t i = 0; i < N; i++)
            sum += fabs(a[j * N + i]);
        if (sum > gb) gb = sum;
    }
    *gersh = gb;
    return a;
}

/* Null space of the bars `use`: *dim vectors in z (3n x dim); rank = 3n - dim. */
static tg_status bar_null_space(const geom *g, const char *use, double **z, int *dim, tg_error *err)
{
    *z = NULL;
    *dim = 0;
    size_t N = 3 * (size_t)g->n;
    double gb = 0;
    double *a = gram_matrix(g, use, &gb);
    double *w = malloc(sizeof(double) * N);
    double *zz = malloc(sizeof(double) * N * N);
    tg_status st = TG_OK;
    if (!a || !w || !zz) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory (rigidity matrix of %zu columns)", N);
        goto done;
    }
    double vu = TG_TOL_RANK * TG_TOL_RANK * (gb > 0 ? gb : 1.0);
    int count = 0;
    if ((st = tg_la_sym_eig_below((int)N, a, vu, &count, w, zz, err))) goto done;
    *dim = count;
    *z = zz;
    zz = NULL;
done:
    free(a);
    free(w);
    free(zz);
    return st;
}

/* Column k of the 3n equilibrium rows R^T w = 0 (triplets appended at nz; returns the new
 * count): a force w_k along e_k pulls node a towards b for a cable (w > 0). Shared by the
 * self-stress and tension LPs. */
static int equilibrium_column(const geom *g, int k, int nz, int *ri, int *ci, double *v)
{
    for (int c = 0; c < 3; c++) {
        ri[nz] = 3 * g->mem[k].a + c, ci[nz] = k, v[nz++] = -g->e[3 * k + c];
        ri[nz] = 3 * g->mem[k].b + c, ci[nz] = k, v[nz++] = g->e[3 * k + c];
    }
    return nz;
}

/* One solve of a stress LP (items 2 and 4) with one fallback: when GLPK fails or stops at a
 * limit, COIN-OR Clp solves the same problem cold (GLPK's simplex failed with GLP_EFAIL on
 * the self-stress LP of a simplified 56-seed arch, which then failed the whole check). On
 * TG_OK with res->outcome OPTIMAL, x (the LP's columns) holds the solution. */
static tg_status stress_solve(tg_lp *lp, const tg_lp_params *prm, tg_lp_result *res, double *x,
                              tg_stability *r, tg_error *err)
{
    tg_error e1 = {0};
    tg_status st = tg_lp_solve(lp, prm, res, &e1);
    r->lp_solves++;
    r->lp_seconds += res->seconds;
    if (!st && res->outcome != TG_LP_HIT_LIMIT) {
        if (res->outcome == TG_LP_OPTIMAL) tg_lp_get_primal(lp, x);
        return TG_OK;
    }
    if (st == TG_ERR_NOMEM || st == TG_ERR_INTERRUPTED || st == TG_ERR_INVALID ||
        st == TG_ERR_INTERNAL) {
        if (err) *err = e1;
        return st;
    }
    tg_status s2 = tg_lp_solve_clp_of(lp, prm->time_limit, res, x, NULL, err);
    r->lp_solves++;
    r->lp_seconds += res->seconds;
    if (s2) return s2;
    if (st && res->outcome == TG_LP_HIT_LIMIT) {
        if (err) *err = e1;
        return st;
    }
    return TG_OK;
}

/* Strict-properness LP: maximise t, R^T w = 0, cables w - t >= 0, struts -w - t >= 0,
 * sum |w| = m (signs fixed by bounds), 0 <= t. Forces w live on the unit-direction rows.
 * outcome INFEASIBLE: no non-zero proper stress. `use` restricts members (NULL = all). */
static tg_status stress_lp(const geom *g, const double *obj, int maximise_t, double time_limit,
                           tg_interrupt_flag *intr, double *w, double *t, int *feasible,
                           tg_stability *r, tg_error *err)
{
    int n = g->n, m = g->m;
    tg_lp *lp = NULL;
    /* rows: 3n equilibrium, m margin rows, 1 normalisation; cols: m forces + t */
    tg_status st = tg_lp_new(&lp, 3 * n + m + 1, m + 1, 1, err);
    if (st) return st;
    size_t nnz_max = (size_t)6 * m + 2 * (size_t)m + (size_t)m + 1;
    int *ri = malloc(sizeof(int) * nnz_max), *ci = malloc(sizeof(int) * nnz_max);
    double *v = malloc(sizeof(double) * nnz_max);
    if (!ri || !ci || !v) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    int nz = 0;
    for (int k = 0; k < m; k++) {
        int strut = k < g->n_struts;
        nz = equilibrium_column(g, k, nz, ri, ci, v);
        ri[nz] = 3 * n + k, ci[nz] = k, v[nz++] = strut ? -1.0 : 1.0;
        ri[nz] = 3 * n + k, ci[nz] = m, v[nz++] = -1.0;
        ri[nz] = 3 * n + m, ci[nz] = k, v[nz++] = strut ? -1.0 : 1.0;
        if ((st = tg_lp_set_col_bounds(lp, k, strut ? TG_LP_UPPER : TG_LP_LOWER, 0.0, 0.0, err)))
            goto done;
        if ((st = tg_lp_set_row_bounds(lp, 3 * n + k, TG_LP_LOWER, 0.0, 0.0, err))) goto done;
        if ((st = tg_lp_set_obj(lp, k, obj ? obj[k] : 0.0, err))) goto done;
    }
    for (int i = 0; i < 3 * n; i++)
        if ((st = tg_lp_set_row_bounds(lp, i, TG_LP_FIXED, 0.0, 0.0, err))) goto done;
    if ((st = tg_lp_set_row_bounds(lp, 3 * n + m, TG_LP_FIXED, (double)m, (double)m, err)))
        goto done;
    if ((st = tg_lp_set_col_bounds(lp, m, maximise_t ? TG_LP_BOTH : TG_LP_FIXED, 0.0,
                                   maximise_t ? 1.0 : 0.0, err)))
        goto done;
    if ((st = tg_lp_set_obj(lp, m, maximise_t ? 1.0 : 0.0, err))) goto done;
    if ((st = tg_lp_load_matrix(lp, nz, ri, ci, v, err))) goto done;
    tg_lp_params prm = {0};
    prm.time_limit = time_limit;
    prm.use_dual = 0;
    prm.presolve = 1;
    prm.interrupt = intr;
    tg_lp_result res;
    double *x = malloc(sizeof(double) * (size_t)(m + 1));
    if (!x) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    st = stress_solve(lp, &prm, &res, x, r, err);
    if (!st && res.outcome == TG_LP_HIT_LIMIT)
        st = tg_error_set(err, TG_ERR_LIMIT, "self-stress LP: time or iteration limit reached");
    *feasible = !st && res.outcome == TG_LP_OPTIMAL;
    if (*feasible) {
        memcpy(w, x, sizeof(double) * (size_t)m);
        *t = x[m];
    } else {
        *t = 0.0;
    }
    free(x);
done:
    free(ri);
    free(ci);
    free(v);
    tg_lp_free(lp);
    return st;
}

/* Fabrication's stress: maximise the smallest cable tension with every cable tension in
 * [t, 1] and struts compressed (<= 0). Tensions are forces, on the unit-direction rows.
 * *feasible: optimal with t > min_t. */
static tg_status tension_lp(const geom *g, double time_limit, tg_interrupt_flag *intr, double min_t,
                            tg_lp **warm, double *w, int *feasible, tg_stability *r, tg_error *err)
{
    int n = g->n, m = g->m;
    int nc = m - g->n_struts;
    tg_lp *lp = warm ? *warm : NULL;
    if (lp && tg_lp_is_dead(lp)) { /* a GLPK error elsewhere took every problem with it */
        tg_lp_free(lp);
        lp = NULL;
    }
    int reuse = lp != NULL;
    tg_status st = TG_OK;
    if (warm) *warm = NULL; /* back in *warm at the end, unless something failed */
    if (!lp && (st = tg_lp_new(&lp, 3 * n + nc, m + 1, 1, err))) return st;
    size_t nnz_max = (size_t)6 * m + 2 * (size_t)nc + 1;
    int *ri = malloc(sizeof(int) * nnz_max), *ci = malloc(sizeof(int) * nnz_max);
    double *v = malloc(sizeof(double) * nnz_max);
    if (!ri || !ci || !v) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    int nz = 0, row = 3 * n;
    for (int k = 0; k < m; k++) {
        int strut = k < g->n_struts;
        nz = equilibrium_column(g, k, nz, ri, ci, v);
        if (strut) {
            if ((st = tg_lp_set_col_bounds(lp, k, TG_LP_UPPER, 0.0, 0.0, err))) goto done;
        } else {
            if ((st = tg_lp_set_col_bounds(lp, k, TG_LP_BOTH, 0.0, 1.0, err))) goto done;
            ri[nz] = row, ci[nz] = k, v[nz++] = 1.0;
            ri[nz] = row, ci[nz] = m, v[nz++] = -1.0;
            if ((st = tg_lp_set_row_bounds(lp, row, TG_LP_LOWER, 0.0, 0.0, err))) goto done;
            row++;
        }
    }
    for (int i = 0; i < 3 * n; i++)
        if ((st = tg_lp_set_row_bounds(lp, i, TG_LP_FIXED, 0.0, 0.0, err))) goto done;
    if ((st = tg_lp_set_col_bounds(lp, m, TG_LP_BOTH, 0.0, 1.0, err)) ||
        (st = tg_lp_set_obj(lp, m, 1.0, err)) || (st = tg_lp_load_matrix(lp, nz, ri, ci, v, err)))
        goto done;
    tg_lp_params prm = {0};
    prm.time_limit = time_limit;
    prm.interrupt = intr;
    tg_lp_result res;
    double *x = malloc(sizeof(double) * (size_t)(m + 1));
    if (!x) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    int answered = 0;
    if (reuse) {
        /* the last call's optimal basis, for the same members at moved positions (the
         * objective is the same); anything but an optimum is asked again cold, as without a
         * warm start */
        st = tg_lp_solve_warm(lp, &prm, &res, &answered, err);
        r->lp_solves++;
        r->lp_seconds += res.seconds;
        if (st) {
            free(x);
            goto done;
        }
        if (answered) tg_lp_get_primal(lp, x);
        if (!answered && tg_lp_is_dead(lp)) {
            /* GLPK gave up on the problem object: a new one, cold (*warm is NULL) */
            free(x);
            free(ri);
            free(ci);
            free(v);
            tg_lp_free(lp);
            return tension_lp(g, time_limit, intr, min_t, warm, w, feasible, r, err);
        }
    }
    if (!answered) {
        prm.presolve = 1; /* from the standard basis */
        st = stress_solve(lp, &prm, &res, x, r, err);
    }
    if (!st && res.outcome == TG_LP_HIT_LIMIT)
        st = tg_error_set(err, TG_ERR_LIMIT, "tension LP: time or iteration limit reached");
    *feasible = !st && res.outcome == TG_LP_OPTIMAL && res.objective > min_t;
    if (*feasible) memcpy(w, x, sizeof(double) * (size_t)m);
    free(x);
done:
    free(ri);
    free(ci);
    free(v);
    if (warm && !st && !tg_lp_is_dead(lp))
        *warm = lp;
    else
        tg_lp_free(lp);
    return st;
}

tg_status tg_first_order_rigid_at(const tg_structure *s, const double *pos, uint64_t seed,
                                  double lp_time_limit, tg_interrupt_flag *interrupt, int *rigid,
                                  tg_error *err)
{
    tg_structure q = *s;
    if (pos) q.nodes = (double *)pos; /* read only */
    tg_stability_options so = {0};
    so.seed = seed;
    so.first_order_only = 1;
    so.lp_time_limit = lp_time_limit;
    so.interrupt = interrupt;
    tg_stability r;
    tg_status st = tg_stability_check(&q, &so, &r, err);
    if (st) return st;
    *rigid = r.rigid;
    tg_stability_free(&r);
    return TG_OK;
}

tg_status tg_tension_lp(const tg_structure *s, const double *pos, double time_limit,
                        tg_interrupt_flag *interrupt, tg_lp **warm, double *t, double *w,
                        int *feasible, tg_error *err)
{
    geom g;
    *t = 0;
    *feasible = 0;
    tg_status st = geom_build(&g, s, pos, err);
    if (st) return st;
    double *x = malloc(sizeof(double) * (size_t)(g.m + 1));
    tg_stability count = {0};
    if (!x) {
        geom_free(&g);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    st = tension_lp(&g, time_limit, interrupt, -1.0, warm, x, feasible, &count, err);
    if (!st && *feasible) {
        double lo = INFINITY;
        for (int k = g.n_struts; k < g.m; k++)
            lo = fmin(lo, x[k]);
        *t = g.m > g.n_struts ? lo : 0;
        if (w) memcpy(w, x, sizeof(double) * (size_t)g.m);
    }
    free(x);
    geom_free(&g);
    return st;
}

/* ---- item 2's stress LP as a reusable object (stability.h) ------------------------ */

struct tg_stress_lp {
    geom g;
    tg_lp *lp;
    int *basis; /* the basis of the last certified solve */
    int have_basis;
    double *w;    /* m: the last solution */
    double *res;  /* 3n: its equilibrium residual */
    char *active; /* m */
    double ratio; /* tg_stress_lp_set_min_ratio */
    int solves;
    double seconds;
    int redundancy; /* built by tg_stress_lp_new_redundancy: the signs without margins */
    int tested;     /* the member whose force is fixed at -1, or -1 */
    tg_interrupt_flag *interrupt;
    /* the redundancy LP's last "no such stress", as a flex (tg_stress_lp_last_flex) */
    double *flex;      /* 3n */
    double flex_value; /* the tested cable's elongation in it, 0 when there is none */
    double *tb;        /* 3n x 6: an orthonormal basis of the trivial motions, on first use */
    int trank;
};

static void trivial_basis(const geom *g, double *t /* 3n x 6 */);

/* Member k's strain under displacement d: the first-order LP's row, e_k.(d_a - d_b). */
static double geom_strain(const geom *g, int k, const double *d)
{
    const double *e = g->e + 3 * k, *da = d + 3 * g->mem[k].a, *db = d + 3 * g->mem[k].b;
    return e[0] * (da[0] - db[0]) + e[1] * (da[1] - db[1]) + e[2] * (da[2] - db[2]);
}

/* v minus its projection on the k orthonormal columns of t (N x k): the part of v
 * orthogonal to them (here: to the trivial motions). */
static void project_out(const double *t, int k, size_t N, double *v)
{
    for (int c = 0; c < k; c++) {
        const double *tt = t + (size_t)c * N;
        double dot = 0;
        for (size_t i = 0; i < N; i++)
            dot += tt[i] * v[i];
        for (size_t i = 0; i < N; i++)
            v[i] -= dot * tt[i];
    }
}

void tg_stress_lp_free(tg_stress_lp *sp)
{
    if (!sp) return;
    tg_lp_free(sp->lp);
    geom_free(&sp->g);
    free(sp->basis);
    free(sp->w);
    free(sp->res);
    free(sp->active);
    free(sp->flex);
    free(sp->tb);
    free(sp);
}

/* Member k's bounds when active: cables w >= 1, struts w <= -1 (the redundancy LP: w >= 0,
 * w <= 0, and -1 for the member under test). */
static tg_status stress_bounds(tg_stress_lp *sp, int k, tg_error *err)
{
    if (k == sp->tested) return tg_lp_set_col_bounds(sp->lp, k, TG_LP_FIXED, -1.0, -1.0, err);
    if (!sp->active[k]) return tg_lp_set_col_bounds(sp->lp, k, TG_LP_FIXED, 0.0, 0.0, err);
    double margin = sp->redundancy ? 0.0 : 1.0;
    return k < sp->g.n_struts ? tg_lp_set_col_bounds(sp->lp, k, TG_LP_UPPER, 0.0, -margin, err)
                              : tg_lp_set_col_bounds(sp->lp, k, TG_LP_LOWER, margin, 0.0, err);
}

static tg_status stress_lp_build(tg_stress_lp **out, const tg_structure *s, int redundancy,
                                 tg_error *err)
{
    *out = NULL;
    tg_stress_lp *sp = calloc(1, sizeof *sp);
    if (!sp) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_status st = geom_build(&sp->g, s, NULL, err);
    if (st) {
        free(sp);
        return st;
    }
    int n = sp->g.n, m = sp->g.m;
    size_t nnz = (size_t)6 * m;
    int *ri = malloc(sizeof(int) * (nnz + 1)), *ci = malloc(sizeof(int) * (nnz + 1));
    double *v = malloc(sizeof(double) * (nnz + 1));
    sp->basis = malloc(sizeof(int) * (size_t)(3 * n + m + 1));
    sp->w = malloc(sizeof(double) * (size_t)(m + 1));
    sp->res = malloc(sizeof(double) * (size_t)(3 * n + 1));
    sp->active = malloc((size_t)m + 1);
    if (!ri || !ci || !v || !sp->basis || !sp->w || !sp->res || !sp->active) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    memset(sp->active, 1, (size_t)m + 1);
    sp->ratio = TG_TOL_STRESS_CERT;
    sp->redundancy = redundancy;
    sp->tested = -1;
    if ((st = tg_lp_new(&sp->lp, 3 * n, m, 0, err))) goto done;
    int nz = 0;
    for (int k = 0; k < m && !st; k++) {
        nz = equilibrium_column(&sp->g, k, nz, ri, ci, v);
        if (!(st = stress_bounds(sp, k, err)))
            st = tg_lp_set_obj(sp->lp, k, k < sp->g.n_struts ? -1.0 : 1.0, err);
    }
    for (int i = 0; i < 3 * n && !st; i++)
        st = tg_lp_set_row_bounds(sp->lp, i, TG_LP_FIXED, 0.0, 0.0, err);
    if (!st) st = tg_lp_load_matrix(sp->lp, nz, ri, ci, v, err);
done:
    free(ri);
    free(ci);
    free(v);
    if (st) {
        tg_stress_lp_free(sp);
        return st;
    }
    *out = sp;
    return TG_OK;
}

tg_status tg_stress_lp_new(tg_stress_lp **out, const tg_structure *s, tg_error *err)
{
    return stress_lp_build(out, s, 0, err);
}

tg_status tg_stress_lp_new_redundancy(tg_stress_lp **out, const tg_structure *s, tg_error *err)
{
    return stress_lp_build(out, s, 1, err);
}

tg_status tg_stress_lp_set_member_active(tg_stress_lp *sp, int member, int active, tg_error *err)
{
    if (member < 0 || member >= sp->g.m)
        return tg_error_set(err, TG_ERR_INTERNAL, "stress LP: member %d out of range", member);
    sp->active[member] = (char)(active != 0);
    return tg_lp_is_dead(sp->lp) ? TG_OK : stress_bounds(sp, member, err);
}

/* sp->res = the equilibrium residual of the forces sp->w, from the member directions (the
 * LP's rows hold the same numbers). */
static void stress_residual(tg_stress_lp *sp)
{
    memset(sp->res, 0, sizeof(double) * 3 * (size_t)sp->g.n);
    for (int k = 0; k < sp->g.m; k++) {
        const double *e = sp->g.e + 3 * k;
        for (int c = 0; c < 3; c++) {
            sp->res[3 * sp->g.mem[k].a + c] -= sp->w[k] * e[c];
            sp->res[3 * sp->g.mem[k].b + c] += sp->w[k] * e[c];
        }
    }
}

/* After the redundancy LP for cable c was found infeasible: its Farkas certificate (lp.h)
 * is a displacement y of the nodes with every active cable's strain <= 0, every strut's
 * >= 0 and c's > 0, i.e. a flex of the structure without c that lengthens c, the fast
 * test's "indispensable" (its LP maximum is at least this d's value). The solver's word is
 * not taken for it: y is made orthogonal to the trivial motions (the fast test's Eq. 4),
 * scaled into its box |d| <= 1, and every sign is checked here, to TG_TOL_RAY_FEAS. */
static void stress_flex(tg_stress_lp *sp, int c)
{
    geom *g = &sp->g;
    size_t N = 3 * (size_t)g->n;
    sp->flex_value = 0;
    if (!sp->flex) sp->flex = malloc(sizeof(double) * N);
    if (!sp->tb && (sp->tb = malloc(sizeof(double) * N * 6))) {
        trivial_basis(g, sp->tb);
        tg_error e = {0};
        if (tg_la_orthonormal_basis((int)N, 6, sp->tb, 1e-9, &sp->trank, &e)) sp->trank = -1;
    }
    if (!sp->flex || !sp->tb || sp->trank < 0 || !tg_lp_get_farkas_ray(sp->lp, sp->flex)) return;
    double *d = sp->flex;
    project_out(sp->tb, sp->trank, N, d);
    double dmax = 0;
    for (size_t i = 0; i < N; i++)
        dmax = fmax(dmax, fabs(d[i]));
    if (!(dmax > 0) || !isfinite(dmax)) return;
    double sc = geom_strain(g, c, d) / dmax, sign = sc < 0 ? -1.0 : 1.0; /* lengthens c */
    if (!(fabs(sc) > 0)) return;
    for (int k = 0; k < g->m; k++) {
        if (!sp->active[k] || k == c) continue;
        double sk = sign * geom_strain(g, k, d) / dmax;
        if (k < g->n_struts ? sk < -TG_TOL_RAY_FEAS : sk > TG_TOL_RAY_FEAS) return;
    }
    double scale = sign / dmax;
    for (size_t i = 0; i < N; i++)
        d[i] *= scale;
    sp->flex_value = fabs(sc);
}

double tg_stress_lp_last_flex(const tg_stress_lp *sp, double *d)
{
    if (sp->flex_value > 0 && d) memcpy(d, sp->flex, sizeof(double) * 3 * (size_t)sp->g.n);
    return sp->flex_value;
}

/* The errors a stress LP passes on; any other failure of the solver is "no answer". */
static int stress_fatal(tg_status st)
{
    return st == TG_ERR_NOMEM || st == TG_ERR_INTERRUPTED || st == TG_ERR_INTERNAL ||
           st == TG_ERR_INVALID;
}

tg_status tg_stress_lp_test_cable(tg_stress_lp *sp, int member, double bound, double time_limit,
                                  int *redundant, double *residual, tg_error *err)
{
    *redundant = 0;
    if (residual) *residual = INFINITY;
    if (!sp->redundancy || member < sp->g.n_struts || member >= sp->g.m)
        return tg_error_set(err, TG_ERR_INTERNAL,
                            "redundancy LP: member %d is not a cable of a redundancy LP", member);
    if (tg_lp_is_dead(sp->lp)) return TG_OK;
    int n = sp->g.n, m = sp->g.m;
    sp->flex_value = 0;
    sp->tested = member;
    tg_status st = stress_bounds(sp, member, err);
    if (st) {
        sp->tested = -1;
        return st;
    }
    tg_lp_params prm = {0};
    prm.time_limit = time_limit;
    prm.use_dual = 1; /* only bounds changed since the last solve: the basis stays dual feasible */
    prm.interrupt = sp->interrupt;
    prm.iteration_limit = TG_FLEX_ITERATIONS * (3 * n + m);
    /* GLPK's looser tolerance: the residual is recomputed below, whatever GLPK allowed
     * (measured on the bench's form-found arch56: 304 of 464 tests certified at 1e-7,
     * 263 at TG_TOL_LP_FEAS, 287 at 1e-6) */
    prm.feas_tol = TG_TOL_LP_FEAS_RETRY;
    tg_lp_result res;
    tg_error e1 = {0};
    st = tg_lp_solve(sp->lp, &prm, &res, &e1);
    sp->solves++;
    sp->seconds += res.seconds;
    if (!st && res.outcome == TG_LP_OPTIMAL) {
        tg_lp_get_primal(sp->lp, sp->w);
        /* A force of the wrong sign (solver tolerance) is taken as 0: the bound below then
         * holds for the forces as used, whatever the solver did. */
        for (int k = 0; k < m; k++) {
            if ((!sp->active[k] && k != member) ||
                (k < sp->g.n_struts ? !(sp->w[k] <= 0) : !(sp->w[k] >= 0)))
                sp->w[k] = 0.0;
        }
        sp->w[member] = -1.0;
        stress_residual(sp);
        double l1 = 0;
        for (int i = 0; i < 3 * n; i++)
            l1 += fabs(sp->res[i]);
        *redundant = l1 <= bound;
        if (residual) *residual = l1;
        tg_lp_get_basis(sp->lp, sp->basis);
        sp->have_basis = 1;
    } else {
        if (!st && res.outcome == TG_LP_INFEASIBLE) stress_flex(sp, member);
        if (sp->have_basis && !tg_lp_is_dead(sp->lp)) tg_lp_set_basis(sp->lp, sp->basis);
    }
    sp->tested = -1;
    if (stress_fatal(st)) {
        if (err) *err = e1;
        return st;
    }
    return tg_lp_is_dead(sp->lp) ? TG_OK : stress_bounds(sp, member, err);
}

tg_status tg_stress_lp_certify(tg_stress_lp *sp, double time_limit, int *proper, tg_error *err)
{
    *proper = 0;
    if (sp->redundancy)
        return tg_error_set(err, TG_ERR_INTERNAL, "stress LP: a redundancy LP certifies nothing");
    if (tg_lp_is_dead(sp->lp)) return TG_OK; /* a GLPK internal error earlier: no answers */
    int n = sp->g.n, m = sp->g.m;
    tg_lp_params prm = {0};
    prm.time_limit = time_limit;
    prm.use_dual = 1; /* a bound change keeps the basis dual feasible */
    prm.interrupt = sp->interrupt;
    prm.iteration_limit = TG_FLEX_ITERATIONS * (3 * n + m);
    /* GLPK's own tolerance: at TG_TOL_LP_FEAS its dual simplex called the stress LP of a
     * balanced 84-seed arch (smallest tension 2.6e-4 of the largest) infeasible; the
     * certificate is checked below in this file's arithmetic, whatever the tolerance */
    prm.feas_tol = TG_TOL_LP_FEAS_RETRY;
    tg_lp_result res;
    tg_error e1 = {0};
    tg_status st = tg_lp_solve(sp->lp, &prm, &res, &e1);
    sp->solves++;
    sp->seconds += res.seconds;
    if (stress_fatal(st)) {
        if (err) *err = e1;
        return st;
    }
    int ok = 0;
    if (!st && res.outcome == TG_LP_OPTIMAL) {
        tg_lp_get_primal(sp->lp, sp->w);
        /* The certificate, checked in this file's own arithmetic: signs and the bound on
         * the largest force from the solution itself, and the equilibrium recomputed from
         * the member directions (the LP's rows hold the same numbers). */
        double wmax = 0;
        ok = 1;
        for (int k = 0; k < m; k++) {
            double w = sp->w[k];
            if (!sp->active[k])
                w = sp->w[k] = 0.0;
            else if (k < sp->g.n_struts ? !(w <= -0.5) : !(w >= 0.5))
                ok = 0;
            if (fabs(w) > wmax) wmax = fabs(w);
        }
        if (!(wmax * sp->ratio <= 1.0)) ok = 0;
        if (ok) stress_residual(sp);
        for (int i = 0; ok && i < 3 * n; i++)
            if (!(fabs(sp->res[i]) <= TG_TOL_STRESS_CERT_RESIDUAL)) ok = 0;
    }
    if (ok) {
        tg_lp_get_basis(sp->lp, sp->basis);
        sp->have_basis = 1;
    } else if (sp->have_basis && !tg_lp_is_dead(sp->lp)) {
        tg_lp_set_basis(sp->lp, sp->basis);
    }
    *proper = ok ? 1 : !st && res.outcome == TG_LP_INFEASIBLE ? -1 : 0;
    return TG_OK;
}

void tg_stress_lp_set_interrupt(tg_stress_lp *sp, tg_interrupt_flag *flag)
{
    sp->interrupt = flag;
}

void tg_stress_lp_set_min_ratio(tg_stress_lp *sp, double ratio)
{
    sp->ratio = ratio > TG_TOL_STRESS_CERT ? ratio : TG_TOL_STRESS_CERT;
}

int tg_stress_lp_solves(const tg_stress_lp *sp)
{
    return sp->solves;
}
double tg_stress_lp_seconds(const tg_stress_lp *sp)
{
    return sp->seconds;
}

/* ---- item 3: certificates of one stress ------------------------------------------ */

/* Force density of member k from force w_k on the unit-direction row: w / length. */
static void trivial_basis(const geom *g, double *t /* 3n x 6 */)
{
    size_t N = 3 * (size_t)g->n;
    memset(t, 0, sizeof(double) * N * 6);
    for (int i = 0; i < g->n; i++) {
        const double *q = g->q + 3 * i;
        for (int c = 0; c < 3; c++)
            t[(size_t)c * N + 3 * (size_t)i + c] = 1.0;
        /* rotation about axis a: a x q */
        for (int a = 0; a < 3; a++) {
            double ax[3] = {0, 0, 0};
            ax[a] = 1.0;
            double rq[3] = {ax[1] * q[2] - ax[2] * q[1], ax[2] * q[0] - ax[0] * q[2],
                            ax[0] * q[1] - ax[1] * q[0]};
            for (int c = 0; c < 3; c++)
                t[(size_t)(3 + a) * N + 3 * (size_t)i + c] = rq[c];
        }
    }
}

typedef struct cert {
    int super_stable, prestress_stable, conic_ok, nullity, flex_dim;
    double omega_min, pre_min;
} cert;

static tg_status certify(const geom *g, const double *w, cert *c, tg_stability *r, tg_error *err)
{
    memset(c, 0, sizeof *c);
    int n = g->n, m = g->m;
    size_t N = 3 * (size_t)n;
    tg_status st = TG_OK;
    double t0 = tg_now();
    double wmax = 0;
    for (int k = 0; k < m; k++)
        if (fabs(w[k]) > wmax) wmax = fabs(w[k]);
    char *use = calloc((size_t)m + 1, 1);
    double *omega = calloc((size_t)n * (size_t)n, sizeof(double));
    double *ev = malloc(sizeof(double) * (size_t)(n + 1));
    double *z = NULL, *tb = NULL, *wy = NULL, *h = NULL;
    if (!use || !omega || !ev) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    /* Stress matrix from force densities w_k / len_k (normalised units). */
    double *fd = malloc(sizeof(double) * (size_t)(m + 1));
    if (!fd) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < m; k++) {
        use[k] = fabs(w[k]) > TG_TOL_STRESS_ZERO * wmax;
        fd[k] = use[k] ? w[k] / g->len[k] : 0.0;
        int a = g->mem[k].a, b = g->mem[k].b;
        omega[(size_t)a * n + a] += fd[k];
        omega[(size_t)b * n + b] += fd[k];
        omega[(size_t)a * n + b] -= fd[k];
        omega[(size_t)b * n + a] -= fd[k];
    }
    if ((st = tg_la_sym_eig(n, omega, 0, ev, err))) {
        free(fd);
        goto done;
    }
    double emax = fmax(fabs(ev[0]), fabs(ev[n - 1]));
    int nul = 0;
    for (int i = 0; i < n; i++)
        if (fabs(ev[i]) <= TG_TOL_EIG * emax) nul++;
    c->nullity = nul;
    c->omega_min = emax > 0 ? ev[0] / emax : 0.0;
    int psd = ev[0] >= -TG_TOL_EIG * emax;
    /* Conic at infinity: no symmetric Q != 0 with e^T Q e = 0 for every stressed member. */
    {
        int ns = 0;
        for (int k = 0; k < m; k++)
            ns += use[k];
        double *cm = malloc(sizeof(double) * (size_t)(ns > 0 ? ns : 1) * 6);
        if (!cm) {
            free(fd);
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        int row = 0;
        for (int k = 0; k < m; k++) {
            if (!use[k]) continue;
            const double *e = g->e + 3 * k;
            double v6[6] = {e[0] * e[0],     e[1] * e[1],     e[2] * e[2],
                            2 * e[0] * e[1], 2 * e[0] * e[2], 2 * e[1] * e[2]};
            for (int j = 0; j < 6; j++)
                cm[(size_t)j * ns + row] = v6[j];
            row++;
        }
        int rk = 0;
        st = ns >= 6 ? tg_la_orthonormal_basis(ns, 6, cm, 1e-9, &rk, err) : TG_OK;
        free(cm);
        if (st) {
            free(fd);
            goto done;
        }
        c->conic_ok = rk == 6;
    }
    c->super_stable = psd && nul == 4 && c->conic_ok && n >= 5;
    /* Prestress: the form sum_k fd_k |y_a - y_b|^2 on flexes of the stressed bars that are
     * orthogonal to the trivial motions. */
    int dim = 0;
    if ((st = bar_null_space(g, use, &z, &dim, err))) {
        free(fd);
        goto done;
    }
    tb = malloc(sizeof(double) * N * 6);
    if (!tb) {
        free(fd);
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    trivial_basis(g, tb);
    int trank = 0;
    if ((st = tg_la_orthonormal_basis((int)N, 6, tb, 1e-9, &trank, err))) {
        free(fd);
        goto done;
    }
    for (int j = 0; j < dim; j++)
        project_out(tb, trank, N, z + (size_t)j * N);
    int k2 = 0;
    if (dim > 0 && (st = tg_la_orthonormal_basis((int)N, dim, z, 1e-6, &k2, err))) {
        free(fd);
        goto done;
    }
    c->flex_dim = k2;
    if (k2 == 0) {
        c->prestress_stable = 1;
        c->pre_min = 1.0;
    } else {
        /* wy[k][j] = y_j(a) - y_j(b) projected... form H_ij = sum_k fd_k (dy_i . dy_j). */
        h = calloc((size_t)k2 * (size_t)k2, sizeof(double));
        wy = malloc(sizeof(double) * 3 * (size_t)k2);
        if (!h || !wy) {
            free(fd);
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        for (int k = 0; k < m; k++) {
            if (!use[k]) continue;
            int a = g->mem[k].a, b = g->mem[k].b;
            for (int j = 0; j < k2; j++)
                for (int cc = 0; cc < 3; cc++)
                    wy[3 * j + cc] = z[(size_t)j * N + 3 * (size_t)a + cc] -
                                     z[(size_t)j * N + 3 * (size_t)b + cc];
            for (int i = 0; i < k2; i++)
                for (int j = i; j < k2; j++) {
                    double dot = wy[3 * i] * wy[3 * j] + wy[3 * i + 1] * wy[3 * j + 1] +
                                 wy[3 * i + 2] * wy[3 * j + 2];
                    h[(size_t)j * k2 + i] += fd[k] * dot;
                }
        }
        double *hv = malloc(sizeof(double) * (size_t)k2);
        if (!hv) {
            free(fd);
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        st = tg_la_sym_eig(k2, h, 0, hv, err);
        if (!st) {
            /* Relative to the largest stiffness the stress gives any unit motion. */
            double scale = emax > 0 ? emax : 1.0;
            c->pre_min = hv[0] / scale;
            c->prestress_stable = hv[0] > TG_TOL_EIG * scale;
        }
        free(hv);
    }
    free(fd);
done:
    r->la_seconds += tg_now() - t0;
    free(use);
    free(omega);
    free(ev);
    free(z);
    free(tb);
    free(wy);
    free(h);
    return st;
}

static int cert_better(const cert *a, const cert *b)
{
    int ra = a->super_stable ? 2 : a->prestress_stable ? 1 : 0;
    int rb = b->super_stable ? 2 : b->prestress_stable ? 1 : 0;
    if (ra != rb) return ra > rb;
    return a->pre_min > b->pre_min;
}

tg_status tg_stability_check(const tg_structure *s, const tg_stability_options *opt,
                             tg_stability *r, tg_error *err)
{
    tg_stability_options def = {0};
    if (!opt) opt = &def;
    memset(r, 0, sizeof *r);
    r->tension_ratio = NAN;
    r->n_nodes = s->n_nodes;
    r->n_members = tg_structure_n_members(s);
    r->expected_rank = s->n_nodes >= 3 ? 3 * s->n_nodes - 6 : (s->n_nodes == 2 ? 1 : 0);
    geom g = {0};
    double *w = NULL, *best_w = NULL, *obj = NULL, *z = NULL;
    tg_status st = first_order(s, opt, r, err);
    if (st) goto fail;
    if (opt->first_order_only) {
        r->cls = r->rigid ? TG_CLASS_RIGID : TG_CLASS_NOT_CERTIFIED;
        return TG_OK;
    }
    if ((st = geom_build(&g, s, NULL, err))) goto fail;
    int m = g.m;
    w = malloc(sizeof(double) * (size_t)(m + 1));
    best_w = malloc(sizeof(double) * (size_t)(m + 1));
    obj = malloc(sizeof(double) * (size_t)(m + 1));
    if (!w || !best_w || !obj) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto fail;
    }
    /* Rank of R (all members). */
    double t0 = tg_now();
    int dim = 0;
    if ((st = bar_null_space(&g, NULL, &z, &dim, err))) goto fail;
    free(z);
    z = NULL;
    r->la_seconds += tg_now() - t0;
    r->rigidity_rank = 3 * g.n - dim;
    r->stress_dim = m - r->rigidity_rank;
    int feasible = 0;
    double t = 0;
    if ((st = stress_lp(&g, NULL, 1, opt->lp_time_limit, opt->interrupt, w, &t, &feasible, r, err)))
        goto fail;
    r->any_proper_stress = feasible;
    r->stress_margin = feasible ? t : 0.0;
    r->proper_stress = feasible && t > TG_TOL_STRESS_MARGIN;
    r->rigid_rw = r->rigidity_rank == r->expected_rank && r->proper_stress;
    r->disagree = !r->first_order_unanswered && r->rigid != r->rigid_rw;
    if (opt->interrupt && *opt->interrupt) {
        st = tg_error_set(err, TG_ERR_INTERRUPTED, "interrupted");
        goto fail;
    }
    if (feasible) {
        cert best, c;
        if ((st = certify(&g, w, &best, r, err))) goto fail;
        memcpy(best_w, w, sizeof(double) * (size_t)m);
        r->stresses_tried = 1;
        /* Several independent stresses: try vertices for random objectives, and the mean
         * of each with the max-min stress (an interior point of the proper cone). */
        int extra = opt->extra_stresses > 0 ? opt->extra_stresses : 4;
        if (r->stress_dim > 1 && !best.super_stable) {
            uint64_t seed = opt->seed ^ 0x5eed5eedULL;
            double *mean = malloc(sizeof(double) * (size_t)(m + 1));
            if (!mean) {
                st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
                goto fail;
            }
            memcpy(mean, w, sizeof(double) * (size_t)m);
            for (int e = 0; e < extra && !best.super_stable; e++) {
                tg_random_objective(&seed, m, obj);
                int f2 = 0;
                double t2 = 0;
                st = stress_lp(&g, obj, 0, opt->lp_time_limit, opt->interrupt, w, &t2, &f2, r, err);
                if (st) {
                    free(mean);
                    goto fail;
                }
                if (!f2) continue;
                for (int k = 0; k < m; k++)
                    mean[k] += w[k];
                for (int pass = 0; pass < 2; pass++) {
                    const double *cand = pass == 0 ? w : mean;
                    if ((st = certify(&g, cand, &c, r, err))) {
                        free(mean);
                        goto fail;
                    }
                    r->stresses_tried++;
                    if (cert_better(&c, &best)) {
                        best = c;
                        memcpy(best_w, cand, sizeof(double) * (size_t)m);
                    }
                }
            }
            free(mean);
        }
        r->super_stable = best.super_stable;
        r->prestress_stable = best.prestress_stable || best.super_stable;
        r->conic_ok = best.conic_ok;
        r->omega_nullity = best.nullity;
        r->omega_min_eig = best.omega_min;
        r->prestress_min_eig = best.pre_min;
        r->flex_dim = best.flex_dim;
        /* Item 4: fabrication's stress when cables can all be kept taut. */
        int f3 = 0;
        if ((st = tension_lp(&g, opt->lp_time_limit, opt->interrupt, TG_TOL_STRESS_MARGIN, NULL, w,
                             &f3, r, err)))
            goto fail;
        const double *src = f3 ? w : best_w;
        r->stress = malloc(sizeof(double) * (size_t)(m + 1));
        if (!r->stress) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto fail;
        }
        double cmax = 0, force_lo = INFINITY, force_hi = 0; /* cable forces */
        for (int k = 0; k < m; k++) {
            r->stress[k] = src[k] / g.len[k];
            if (k < g.n_struts) continue;
            if (r->stress[k] > cmax) cmax = r->stress[k];
            force_lo = fmin(force_lo, src[k]);
            force_hi = fmax(force_hi, src[k]);
        }
        r->tension_ratio = force_hi > 0 ? fmax(0.0, force_lo) / force_hi : NAN;
        if (cmax <= 0)
            for (int k = 0; k < m; k++)
                cmax = fmax(cmax, fabs(r->stress[k]));
        for (int k = 0; k < m; k++)
            r->stress[k] = cmax > 0 ? r->stress[k] / cmax : 0.0;
    }
    if (r->rigid)
        r->cls = TG_CLASS_RIGID;
    else if (r->super_stable)
        r->cls = TG_CLASS_SUPER_STABLE;
    else if (r->prestress_stable)
        r->cls = TG_CLASS_PRESTRESS_STABLE;
    else if (!r->any_proper_stress)
        r->cls = TG_CLASS_UNSTABLE;
    else
        r->cls = TG_CLASS_NOT_CERTIFIED;
    geom_free(&g);
    free(w);
    free(best_w);
    free(obj);
    return TG_OK;
fail:
    geom_free(&g);
    free(w);
    free(best_w);
    free(obj);
    free(z);
    tg_stability_free(r);
    return st;
}
