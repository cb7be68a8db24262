/* lp_clp.c: COIN-OR Clp behind lp.h's tg_lp_solve_clp; the only file that includes Clp's
 * C interface. Clp is the second opinion for the LPs GLPK gets wrong: on the degenerate
 * first-order LPs of rigid 56- and 84-seed structures (feasible set the single point
 * d = 0) GLPK's simplex now and then fails (GLP_EFAIL), calls d = 0 infeasible, or stalls
 * for minutes cold; Clp's dual simplex with its bound perturbation solves them in
 * a tenth of a second (measured on the bench's arch56). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <threads.h>

#include <coin/Clp_C_Interface.h>

#include "lp.h"
#include "util.h"

static double finite_or(double v, double inf)
{
    return isinf(v) ? inf : v;
}

/* The result before any solve: no answer yet. */
static void no_result(tg_lp_result *res)
{
    res->outcome = TG_LP_HIT_LIMIT;
    res->objective = NAN;
    res->iterations = 0;
    res->seconds = 0;
}

static tg_status solve_clp(const tg_lp_data *d, double time_limit, tg_lp_result *res, double *x,
                           double *y, tg_error *err)
{
    no_result(res);
    if (d->rows < 0 || d->cols < 0)
        return tg_error_set(err, TG_ERR_INTERNAL, "Clp: bad size %d x %d", d->rows, d->cols);
    int n = d->cols, m = d->rows;
    double *cl = malloc(sizeof(double) * (size_t)(n ? n : 1));
    double *cu = malloc(sizeof(double) * (size_t)(n ? n : 1));
    double *rl = malloc(sizeof(double) * (size_t)(m ? m : 1));
    double *ru = malloc(sizeof(double) * (size_t)(m ? m : 1));
    CoinBigIndex *start = malloc(sizeof(CoinBigIndex) * (size_t)(n + 1));
    Clp_Simplex *model = Clp_newModel();
    if (!cl || !cu || !rl || !ru || !start || !model) {
        free(cl), free(cu), free(rl), free(ru), free(start);
        if (model) Clp_deleteModel(model);
        return tg_error_set(err, TG_ERR_NOMEM, "Clp: out of memory");
    }
    for (int j = 0; j < n; j++) {
        cl[j] = finite_or(d->col_lo[j], -DBL_MAX);
        cu[j] = finite_or(d->col_hi[j], DBL_MAX);
    }
    for (int i = 0; i < m; i++) {
        rl[i] = finite_or(d->row_lo[i], -DBL_MAX);
        ru[i] = finite_or(d->row_hi[i], DBL_MAX);
    }
    for (int j = 0; j <= n; j++)
        start[j] = d->start[j];
    double t0 = tg_now();
    Clp_setLogLevel(model, 0);
    Clp_loadProblem(model, n, m, start, d->index, d->value, cl, cu, d->obj, rl, ru);
    Clp_setOptimizationDirection(model, d->maximise ? -1.0 : 1.0);
    Clp_setMaximumSeconds(model, time_limit > 0 ? time_limit : 60.0);
    Clp_dual(model, 0);
    if (Clp_status(model) == 3 || Clp_status(model) == 4) Clp_primal(model, 0);
    int status = Clp_status(model);
    res->seconds = tg_now() - t0;
    res->iterations = Clp_numberIterations(model);
    tg_status st = TG_OK;
    switch (status) {
    case 0:
        res->outcome = TG_LP_OPTIMAL;
        res->objective = Clp_objectiveValue(model);
        if (x) {
            const double *sol = Clp_getColSolution(model);
            for (int j = 0; j < n; j++)
                x[j] = sol[j];
        }
        if (y) {
            /* already in the objective's own sense when maximising (sense -1): checked
             * against the hand-solved LP of test_limits.c */
            const double *dual = Clp_dualRowSolution(model);
            for (int i = 0; i < m; i++)
                y[i] = dual[i];
        }
        break;
    case 1:
        res->outcome = TG_LP_INFEASIBLE;
        break;
    case 2:
        res->outcome = TG_LP_UNBOUNDED;
        break;
    case 3:
        res->outcome = TG_LP_HIT_LIMIT;
        break;
    default:
        st = tg_error_set(err, TG_ERR_SOLVER, "Clp: the simplex stopped on an error (status %d)",
                          status);
    }
    Clp_deleteModel(model);
    free(cl), free(cu), free(rl), free(ru), free(start);
    return st;
}

/* Form-finding's two lanes (formfind.h) may both fall back to Clp at once; COIN-OR does not
 * promise that two models can be solved on two threads at the same time, so one solve at a
 * time (the fallback is rare: no cost on the usual path). */
static mtx_t g_clp_mu;
static once_flag g_clp_once = ONCE_FLAG_INIT;
static int g_clp_mu_ok;
static void clp_mu_init(void)
{
    g_clp_mu_ok = mtx_init(&g_clp_mu, mtx_plain) == thrd_success;
}

tg_status tg_lp_solve_clp(const tg_lp_data *d, double time_limit, tg_lp_result *res, double *x,
                          double *y, tg_error *err)
{
    call_once(&g_clp_once, clp_mu_init);
    if (!g_clp_mu_ok) {
        no_result(res);
        return tg_error_set(err, TG_ERR_SOLVER, "Clp: no lock for the solve");
    }
    mtx_lock(&g_clp_mu);
    tg_status st = solve_clp(d, time_limit, res, x, y, err);
    mtx_unlock(&g_clp_mu);
    return st;
}

tg_status tg_lp_solve_clp_of(const tg_lp *lp, double time_limit, tg_lp_result *res, double *x,
                             double *y, tg_error *err)
{
    no_result(res);
    tg_lp_data data;
    tg_status st = tg_lp_export(lp, &data, err);
    if (st) return st;
    st = tg_lp_solve_clp(&data, time_limit, res, x, y, err);
    tg_lp_data_free(&data);
    return st;
}
