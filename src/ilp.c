/* ilp.c: see ilp.h. The model arrays and the GLPK back-end (through lp.h). */
#include "ilp.h"

#include <stdlib.h>
#include <string.h>

#include "lp.h"
#include "util.h"

tg_status tg_ilp_init(tg_ilp *p, int n_cols, tg_error *err)
{
    memset(p, 0, sizeof *p);
    if (n_cols < 0) return tg_error_set(err, TG_ERR_INVALID, "ILP: negative column count");
    p->n_cols = n_cols;
    p->obj = calloc((size_t)(n_cols ? n_cols : 1), sizeof(double));
    p->fixed_zero = calloc((size_t)(n_cols ? n_cols : 1), 1);
    p->row_start = malloc(sizeof(int));
    if (!p->obj || !p->fixed_zero || !p->row_start) {
        tg_ilp_free(p);
        return tg_error_set(err, TG_ERR_NOMEM, "ILP: out of memory");
    }
    p->row_start[0] = 0;
    return TG_OK;
}

void tg_ilp_free(tg_ilp *p)
{
    free(p->obj);
    free(p->row_start);
    free(p->col);
    free(p->val);
    free(p->lo);
    free(p->hi);
    free(p->fixed_zero);
    memset(p, 0, sizeof *p);
}

tg_status tg_ilp_add_row(tg_ilp *p, int len, const int *cols, const double *vals, double lo,
                         double hi, tg_error *err)
{
    for (int k = 0; k < len; k++)
        if (cols[k] < 0 || cols[k] >= p->n_cols)
            return tg_error_set(err, TG_ERR_INTERNAL, "ILP: row column %d out of range", cols[k]);
    if (p->n_rows + 1 > p->cap_rows) {
        int nc = p->cap_rows ? 2 * p->cap_rows : 256;
        int *rs = realloc(p->row_start, sizeof(int) * (size_t)(nc + 1));
        if (rs) p->row_start = rs;
        double *l = realloc(p->lo, sizeof(double) * (size_t)nc);
        if (l) p->lo = l;
        double *h = realloc(p->hi, sizeof(double) * (size_t)nc);
        if (h) p->hi = h;
        if (!rs || !l || !h) return tg_error_set(err, TG_ERR_NOMEM, "ILP: out of memory");
        p->cap_rows = nc;
    }
    if (p->nnz + len > p->cap_nnz) {
        int nc = p->cap_nnz ? p->cap_nnz : 1024;
        while (nc < p->nnz + len)
            nc *= 2;
        int *c = realloc(p->col, sizeof(int) * (size_t)nc);
        if (c) p->col = c;
        double *v = realloc(p->val, sizeof(double) * (size_t)nc);
        if (v) p->val = v;
        if (!c || !v) return tg_error_set(err, TG_ERR_NOMEM, "ILP: out of memory");
        p->cap_nnz = nc;
    }
    if (len > 0) {
        memcpy(p->col + p->nnz, cols, sizeof(int) * (size_t)len);
        memcpy(p->val + p->nnz, vals, sizeof(double) * (size_t)len);
    }
    p->nnz += len;
    p->lo[p->n_rows] = lo;
    p->hi[p->n_rows] = hi;
    p->n_rows++;
    p->row_start[p->n_rows] = p->nnz;
    return TG_OK;
}

const char *tg_ilp_solver_name(tg_ilp_solver s)
{
    return s == TG_ILP_CBC ? "cbc" : s == TG_ILP_AUTO ? "auto" : "glpk";
}

tg_ilp_solver tg_ilp_backend(const tg_ilp *p, tg_ilp_solver solver)
{
    if (solver != TG_ILP_AUTO) return solver;
    return p->n_cols >= TG_ILP_AUTO_CBC_COLUMNS ? TG_ILP_CBC : TG_ILP_GLPK;
}

const char *tg_ilp_outcome_name(tg_ilp_outcome o)
{
    switch (o) {
    case TG_ILP_OPTIMAL:
        return "optimal";
    case TG_ILP_FEASIBLE:
        return "feasible";
    case TG_ILP_INFEASIBLE:
        return "infeasible";
    default:
        return "no_answer";
    }
}

/* AUTO on a model for GLPK: GLPK first, within TG_ILP_AUTO_GLPK_NODES nodes; a solve still
 * open then goes on in Cbc, from GLPK's best solution (or the caller's incumbent), with what
 * is left of the caller's time and node limits. */
static tg_status solve_escalating(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_result *res,
                                  double *x, tg_error *err)
{
    tg_ilp_params gp = par ? *par : (tg_ilp_params){0};
    int cap = gp.auto_glpk_nodes > 0 ? gp.auto_glpk_nodes : TG_ILP_AUTO_GLPK_NODES;
    int caller_nodes = gp.node_limit;
    if (caller_nodes <= 0 || caller_nodes > cap) gp.node_limit = cap;
    tg_status st = tg_ilp_solve_glpk(p, &gp, res, x, err);
    if (st || res->outcome == TG_ILP_OPTIMAL || res->outcome == TG_ILP_INFEASIBLE ||
        gp.node_limit == caller_nodes || res->nodes < gp.node_limit)
        return st; /* settled, or the caller's node limit or the time limit stopped it */
    tg_ilp_result g = *res;
    tg_ilp_params cp = gp;
    cp.node_limit = caller_nodes > 0 ? caller_nodes - g.nodes : 0;
    if (cp.time_limit > 0) {
        cp.time_limit -= g.seconds;
        if (cp.time_limit <= 0) return TG_OK;
    }
    if (g.has_solution) cp.incumbent = x; /* GLPK's 0/1 point, as Cbc's MIP start */
    double *cx = malloc(sizeof(double) * (size_t)(p->n_cols ? p->n_cols : 1));
    if (!cx) return tg_error_set(err, TG_ERR_NOMEM, "ILP: out of memory");
    st = tg_ilp_solve_cbc(p, &cp, res, cx, err);
    if (!st && res->has_solution && (!g.has_solution || res->objective >= g.objective)) {
        if (x) memcpy(x, cx, sizeof(double) * (size_t)p->n_cols);
    } else if (!st && g.has_solution) {
        /* Cbc ended without a better point: GLPK's stays, with the better of the bounds */
        double bound = isfinite(res->bound) ? fmin(res->bound, g.bound) : g.bound;
        tg_ilp_outcome out = res->outcome == TG_ILP_OPTIMAL ? TG_ILP_OPTIMAL : g.outcome;
        int nodes = res->nodes;
        double sec = res->seconds;
        *res = g;
        res->outcome = out;
        res->bound = bound;
        res->nodes = nodes;
        res->seconds = sec;
    }
    free(cx);
    if (st) return st;
    res->nodes += g.nodes;
    res->seconds += g.seconds;
    res->escalated = 1;
    if (res->has_solution && isfinite(res->bound))
        res->gap = fabs(res->bound - res->objective) / fmax(1.0, fabs(res->objective));
    if (res->outcome == TG_ILP_OPTIMAL) res->gap = 0;
    return TG_OK;
}

tg_status tg_ilp_solve(const tg_ilp *p, tg_ilp_solver solver, const tg_ilp_params *par,
                       tg_ilp_result *res, double *x, tg_error *err)
{
    if (tg_ilp_backend(p, solver) == TG_ILP_CBC) return tg_ilp_solve_cbc(p, par, res, x, err);
    if (solver == TG_ILP_AUTO) return solve_escalating(p, par, res, x, err);
    return tg_ilp_solve_glpk(p, par, res, x, err);
}

/* Bounds of model row r as a tg_lp_bound. */
static tg_lp_bound row_bound(const tg_ilp *p, int r)
{
    double lo = p->lo[r], hi = p->hi[r];
    return isinf(lo) && isinf(hi) ? TG_LP_FREE
           : isinf(hi)            ? TG_LP_LOWER
           : isinf(lo)            ? TG_LP_UPPER
           : lo == hi             ? TG_LP_FIXED
                                  : TG_LP_BOTH;
}

/* Copy the model's rows into lp. */
static tg_status load_rows(const tg_ilp *p, tg_lp *lp, tg_error *err)
{
    tg_status st = TG_OK;
    for (int r = 0; r < p->n_rows && !st; r++) {
        int a = p->row_start[r], len = p->row_start[r + 1] - a;
        st = tg_lp_set_row(lp, r, len, p->col + a, p->val + a, err);
        if (!st) st = tg_lp_set_row_bounds(lp, r, row_bound(p, r), p->lo[r], p->hi[r], err);
    }
    return st;
}

/* The model as a GLPK problem (binary columns when `binary`). */
static tg_status build_glpk(const tg_ilp *p, int binary, tg_lp **out, tg_error *err)
{
    tg_lp *lp = NULL;
    tg_status st = tg_lp_new(&lp, p->n_rows, p->n_cols, 1, err);
    if (st) return st;
    for (int j = 0; j < p->n_cols && !st; j++) {
        if (binary) st = tg_lp_set_binary(lp, j, err);
        if (!st)
            st = tg_lp_set_col_bounds(lp, j, p->fixed_zero[j] ? TG_LP_FIXED : TG_LP_BOTH, 0,
                                      p->fixed_zero[j] ? 0 : 1, err);
        if (!st) st = tg_lp_set_obj(lp, j, p->obj[j], err);
    }
    if (!st) st = load_rows(p, lp, err);
    if (st) {
        tg_lp_free(lp);
        return st;
    }
    *out = lp;
    return TG_OK;
}

tg_status tg_ilp_relax(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_relaxation *res, double *x,
                       tg_error *err)
{
    memset(res, 0, sizeof *res);
    tg_lp *lp = NULL;
    tg_status st = build_glpk(p, 0, &lp, err);
    if (st) return st;
    tg_lp_params lpp = {0};
    lpp.use_dual = 1;
    if (par) {
        lpp.time_limit = par->time_limit;
        lpp.interrupt = par->interrupt;
    }
    tg_lp_result r;
    st = tg_lp_solve(lp, &lpp, &r, err);
    if (!st) {
        res->seconds = r.seconds;
        res->outcome = r.outcome == TG_LP_OPTIMAL      ? TG_ILP_OPTIMAL
                       : r.outcome == TG_LP_INFEASIBLE ? TG_ILP_INFEASIBLE
                                                       : TG_ILP_NO_ANSWER;
        res->objective = r.objective;
        if (res->outcome == TG_ILP_OPTIMAL && x) tg_lp_get_primal(lp, x);
    }
    tg_lp_free(lp);
    return st;
}

tg_status tg_ilp_solve_glpk(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_result *res,
                            double *x, tg_error *err)
{
    memset(res, 0, sizeof *res);
    res->gap = NAN;
    res->bound = NAN;
    tg_lp *lp = NULL;
    tg_status st = build_glpk(p, 1, &lp, err);
    if (st) return st;
    tg_mip_params mp = {0};
    if (par) {
        mp.time_limit = par->time_limit;
        mp.mip_gap = par->mip_gap;
        mp.incumbent = par->incumbent;
        mp.node_limit = par->node_limit;
        mp.interrupt = par->interrupt;
    }
    mp.clique_cuts = TG_ILP_GLPK_CLIQUE;
    tg_mip_result mr;
    st = tg_lp_solve_mip(lp, &mp, &mr, err);
    if (st) {
        tg_lp_free(lp);
        return st;
    }
    res->has_solution = mr.has_solution;
    res->objective = mr.objective;
    res->bound = mr.bound;
    res->gap = mr.has_solution ? mr.gap : NAN;
    res->seconds = mr.seconds;
    res->nodes = mr.nodes;
    if (mr.outcome == TG_LP_OPTIMAL)
        res->outcome = TG_ILP_OPTIMAL;
    else if (mr.outcome == TG_LP_INFEASIBLE)
        res->outcome = TG_ILP_INFEASIBLE;
    else
        res->outcome = mr.has_solution ? TG_ILP_FEASIBLE : TG_ILP_NO_ANSWER;
    if (res->outcome == TG_ILP_OPTIMAL) res->gap = 0;
    if (mr.has_solution && x) tg_lp_get_mip(lp, x);
    tg_lp_free(lp);
    return TG_OK;
}
