/* lp_glpk.c: tg_lp on GLPK (Debian libglpk-dev). The only file that includes <glpk.h>.
 *
 * GLPK calls abort() on a bad index or a broken problem; every index is checked here
 * before it reaches GLPK, and glp_simplex/glp_intopt run under an error hook that jumps
 * back so that a GLPK internal error becomes TG_ERR_SOLVER instead of a crash (after
 * such an error GLPK's environment is freed, so the problem object is marked dead).
 */
#include "lp.h"

#include <glpk.h>
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

#include "tg_tol.h"
#include "util.h"

struct tg_lp {
    glp_prob *p;
    int rows, cols;
    int dead;        /* a GLPK error happened: the object can only be freed */
    unsigned gen;    /* g_env_gen when the object was made */
    int *ind;        /* 1-based scratch index buffer (cols + 1) */
    double *val;     /* scratch values (cols + 1) */
    int scratch_cap; /* capacity of ind/val */
    double mip_bound, mip_gap;
    int mip_nodes, mip_node_limit;
    const double *incumbent;
    tg_interrupt_flag *interrupt;
    int incumbent_given;
};

static _Thread_local jmp_buf *g_jump; /* set only around a guarded GLPK call */
/* GLPK keeps one environment per thread, and glp_free_env (after an internal error) frees
 * every problem object in it, not only the one that failed: every tg_lp made before is
 * dead from then on (a simplification's flex LP failing took its stress LPs with it,
 * and the next bound change on them aborted in GLPK). Counted here, per thread as GLPK's
 * environment is. */
static _Thread_local unsigned g_env_gen;

static int dead(const tg_lp *lp)
{
    return lp->dead || lp->gen != g_env_gen;
}

static void glpk_error_hook(void *info)
{
    (void)info;
    if (g_jump) longjmp(*g_jump, 1);
}

static int term_hook(void *info, const char *s)
{
    (void)info;
    (void)s;
    return 1; /* swallow GLPK's terminal output: the library never prints */
}

static tg_status check_row(const tg_lp *lp, int row, tg_error *err)
{
    if (dead(lp))
        return tg_error_set(err, TG_ERR_SOLVER,
                            "LP: the solver failed earlier; rebuild the problem");
    if (row < 0 || row >= lp->rows)
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: row %d out of range 0..%d", row,
                            lp->rows - 1);
    return TG_OK;
}

static tg_status check_col(const tg_lp *lp, int col, tg_error *err)
{
    if (dead(lp))
        return tg_error_set(err, TG_ERR_SOLVER,
                            "LP: the solver failed earlier; rebuild the problem");
    if (col < 0 || col >= lp->cols)
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: column %d out of range 0..%d", col,
                            lp->cols - 1);
    return TG_OK;
}

static tg_status ensure_scratch(tg_lp *lp, int n, tg_error *err)
{
    if (n + 1 <= lp->scratch_cap) return TG_OK;
    int cap = n + 1;
    int *ni = realloc(lp->ind, sizeof(int) * (size_t)cap);
    if (!ni) return tg_error_set(err, TG_ERR_NOMEM, "LP: out of memory");
    lp->ind = ni;
    double *nv = realloc(lp->val, sizeof(double) * (size_t)cap);
    if (!nv) return tg_error_set(err, TG_ERR_NOMEM, "LP: out of memory");
    lp->val = nv;
    lp->scratch_cap = cap;
    return TG_OK;
}

tg_status tg_lp_new(tg_lp **out, int n_rows, int n_cols, int maximise, tg_error *err)
{
    *out = NULL;
    if (n_rows < 0 || n_cols < 0 || n_rows > 100000000 || n_cols > 100000000)
        return tg_error_set(err, TG_ERR_INVALID, "LP: bad size %d x %d", n_rows, n_cols);
    tg_lp *lp = calloc(1, sizeof *lp);
    if (!lp) return tg_error_set(err, TG_ERR_NOMEM, "LP: out of memory");
    lp->gen = g_env_gen;
    glp_term_hook(term_hook, NULL);
    glp_term_out(GLP_OFF);
    lp->p = glp_create_prob();
    glp_set_obj_dir(lp->p, maximise ? GLP_MAX : GLP_MIN);
    if (n_rows > 0) glp_add_rows(lp->p, n_rows);
    if (n_cols > 0) glp_add_cols(lp->p, n_cols);
    lp->rows = n_rows;
    lp->cols = n_cols;
    /* GLPK's defaults: rows free, columns fixed at 0; make columns free as documented. */
    for (int j = 1; j <= n_cols; j++)
        glp_set_col_bnds(lp->p, j, GLP_FR, 0.0, 0.0);
    if (ensure_scratch(lp, n_cols, err)) {
        tg_lp_free(lp);
        return TG_ERR_NOMEM;
    }
    *out = lp;
    return TG_OK;
}

void tg_lp_free(tg_lp *lp)
{
    if (!lp) return;
    if (lp->p && !dead(lp)) glp_delete_prob(lp->p);
    free(lp->ind);
    free(lp->val);
    free(lp);
}

void tg_lp_thread_done(void)
{
    g_env_gen++; /* any object still alive on this thread is dead from now on */
    glp_free_env();
}

int tg_lp_is_dead(const tg_lp *lp)
{
    return dead(lp);
}

int tg_lp_rows(const tg_lp *lp)
{
    return lp->rows;
}
int tg_lp_cols(const tg_lp *lp)
{
    return lp->cols;
}

tg_status tg_lp_add_rows(tg_lp *lp, int count, int *first, tg_error *err)
{
    if (dead(lp) || count < 0)
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: cannot add %d rows", count);
    if (first) *first = lp->rows;
    if (count > 0) glp_add_rows(lp->p, count);
    lp->rows += count;
    return TG_OK;
}

tg_status tg_lp_add_cols(tg_lp *lp, int count, int *first, tg_error *err)
{
    if (dead(lp) || count < 0)
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: cannot add %d columns", count);
    if (first) *first = lp->cols;
    if (count > 0) {
        int j0 = glp_add_cols(lp->p, count);
        for (int j = j0; j < j0 + count; j++)
            glp_set_col_bnds(lp->p, j, GLP_FR, 0.0, 0.0);
    }
    lp->cols += count;
    return ensure_scratch(lp, lp->cols, err);
}

static tg_status bounds(tg_lp_bound type, double lo, double hi, int *gtype, tg_error *err)
{
    switch (type) {
    case TG_LP_FREE:
        *gtype = GLP_FR;
        return TG_OK;
    case TG_LP_LOWER:
        *gtype = GLP_LO;
        break;
    case TG_LP_UPPER:
        *gtype = GLP_UP;
        break;
    case TG_LP_BOTH:
        *gtype = lo == hi ? GLP_FX : GLP_DB;
        break;
    case TG_LP_FIXED:
        *gtype = GLP_FX;
        break;
    default:
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: bad bound type %d", (int)type);
    }
    if ((type != TG_LP_UPPER && !isfinite(lo)) ||
        (type != TG_LP_LOWER && type != TG_LP_FIXED && !isfinite(hi)))
        return tg_error_set(err, TG_ERR_INVALID, "LP: non-finite bound");
    if (type == TG_LP_BOTH && lo > hi)
        return tg_error_set(err, TG_ERR_INVALID, "LP: lower bound %g above upper bound %g", lo, hi);
    return TG_OK;
}

tg_status tg_lp_set_row_bounds(tg_lp *lp, int row, tg_lp_bound type, double lo, double hi,
                               tg_error *err)
{
    int gt;
    tg_status st = check_row(lp, row, err);
    if (!st) st = bounds(type, lo, hi, &gt, err);
    if (st) return st;
    glp_set_row_bnds(lp->p, row + 1, gt, lo, type == TG_LP_FIXED ? lo : hi);
    return TG_OK;
}

tg_status tg_lp_set_col_bounds(tg_lp *lp, int col, tg_lp_bound type, double lo, double hi,
                               tg_error *err)
{
    int gt;
    tg_status st = check_col(lp, col, err);
    if (!st) st = bounds(type, lo, hi, &gt, err);
    if (st) return st;
    glp_set_col_bnds(lp->p, col + 1, gt, lo, type == TG_LP_FIXED ? lo : hi);
    return TG_OK;
}

tg_status tg_lp_set_obj(tg_lp *lp, int col, double coef, tg_error *err)
{
    tg_status st = check_col(lp, col, err);
    if (st) return st;
    if (!isfinite(coef))
        return tg_error_set(err, TG_ERR_INVALID, "LP: non-finite objective coefficient");
    glp_set_obj_coef(lp->p, col + 1, coef);
    return TG_OK;
}

tg_status tg_lp_set_obj_all(tg_lp *lp, const double *c, tg_error *err)
{
    for (int j = 0; j < lp->cols; j++) {
        tg_status st = tg_lp_set_obj(lp, j, c[j], err);
        if (st) return st;
    }
    return TG_OK;
}

tg_status tg_lp_set_direction(tg_lp *lp, int maximise, tg_error *err)
{
    if (dead(lp)) return tg_error_set(err, TG_ERR_SOLVER, "LP: the solver failed earlier");
    glp_set_obj_dir(lp->p, maximise ? GLP_MAX : GLP_MIN);
    return TG_OK;
}

tg_status tg_lp_set_row(tg_lp *lp, int row, int len, const int *cols, const double *vals,
                        tg_error *err)
{
    tg_status st = check_row(lp, row, err);
    if (st) return st;
    if (len < 0 || len > lp->cols)
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: row %d has %d entries for %d columns", row,
                            len, lp->cols);
    for (int k = 0; k < len; k++) {
        if ((st = check_col(lp, cols[k], err))) return st;
        if (!isfinite(vals[k]))
            return tg_error_set(err, TG_ERR_INVALID, "LP: non-finite coefficient in row %d", row);
        /* GLPK aborts on a repeated column: check with the scratch buffer as a marker. */
        for (int q = 0; q < k; q++)
            if (cols[q] == cols[k])
                return tg_error_set(err, TG_ERR_INTERNAL, "LP: column %d twice in row %d", cols[k],
                                    row);
        lp->ind[k + 1] = cols[k] + 1;
        lp->val[k + 1] = vals[k];
    }
    glp_set_mat_row(lp->p, row + 1, len, lp->ind, lp->val);
    return TG_OK;
}

typedef struct trip {
    int r, c;
} trip;

static int cmp_trip(const void *x, const void *y)
{
    const trip *a = x, *b = y;
    if (a->r != b->r) return a->r < b->r ? -1 : 1;
    return a->c < b->c ? -1 : a->c > b->c;
}

tg_status tg_lp_load_matrix(tg_lp *lp, int nnz, const int *rows, const int *cols,
                            const double *vals, tg_error *err)
{
    if (dead(lp)) return tg_error_set(err, TG_ERR_SOLVER, "LP: the solver failed earlier");
    if (nnz < 0) return tg_error_set(err, TG_ERR_INTERNAL, "LP: negative entry count");
    int *ia = malloc(sizeof(int) * (size_t)(nnz + 1));
    int *ja = malloc(sizeof(int) * (size_t)(nnz + 1));
    double *ar = malloc(sizeof(double) * (size_t)(nnz + 1));
    trip *t = malloc(sizeof(trip) * (size_t)(nnz + 1));
    tg_status st = TG_OK;
    if (!ia || !ja || !ar || !t) {
        st = tg_error_set(err, TG_ERR_NOMEM, "LP: out of memory");
        goto done;
    }
    for (int k = 0; k < nnz; k++) {
        if ((st = check_row(lp, rows[k], err)) || (st = check_col(lp, cols[k], err))) goto done;
        if (!isfinite(vals[k])) {
            st = tg_error_set(err, TG_ERR_INVALID, "LP: non-finite coefficient at (%d, %d)",
                              rows[k], cols[k]);
            goto done;
        }
        ia[k + 1] = rows[k] + 1;
        ja[k + 1] = cols[k] + 1;
        ar[k + 1] = vals[k];
        t[k].r = rows[k];
        t[k].c = cols[k];
    }
    qsort(t, (size_t)nnz, sizeof *t, cmp_trip);
    for (int k = 1; k < nnz; k++)
        if (t[k].r == t[k - 1].r && t[k].c == t[k - 1].c) {
            st = tg_error_set(err, TG_ERR_INTERNAL, "LP: entry (%d, %d) given twice", t[k].r,
                              t[k].c);
            goto done;
        }
    glp_load_matrix(lp->p, nnz, ia, ja, ar);
done:
    free(ia);
    free(ja);
    free(ar);
    free(t);
    return st;
}

tg_status tg_lp_solve_warm(tg_lp *lp, const tg_lp_params *params, tg_lp_result *res, int *answered,
                           tg_error *err)
{
    tg_lp_params prm = {0};
    if (params) prm = *params;
    prm.use_dual = 1;
    prm.presolve = 0; /* the presolver would drop the basis */
    tg_error e1 = {0};
    tg_status st = tg_lp_solve(lp, &prm, res, &e1);
    *answered = !st && res->outcome == TG_LP_OPTIMAL;
    if (st == TG_ERR_INTERRUPTED || st == TG_ERR_NOMEM) {
        if (err) *err = e1;
        return st;
    }
    if (!*answered && !dead(lp)) tg_lp_reset_basis(lp);
    return TG_OK;
}

void tg_lp_reset_basis(tg_lp *lp)
{
    if (!dead(lp)) glp_std_basis(lp->p);
}

void tg_lp_get_basis(const tg_lp *lp, int *stat)
{
    for (int i = 0; i < lp->rows; i++)
        stat[i] = dead(lp) ? GLP_BS : glp_get_row_stat(lp->p, i + 1);
    for (int j = 0; j < lp->cols; j++)
        stat[lp->rows + j] = dead(lp) ? GLP_NL : glp_get_col_stat(lp->p, j + 1);
}

/* A non-basic status must match the variable's current bounds (GLPK checks it when it
 * factorises): free -> NF, fixed -> NS, one-sided -> that side. */
static int fit_status(int stat, int type)
{
    if (stat == GLP_BS) return GLP_BS;
    switch (type) {
    case GLP_FR:
        return GLP_NF;
    case GLP_LO:
        return GLP_NL;
    case GLP_UP:
        return GLP_NU;
    case GLP_FX:
        return GLP_NS;
    default: /* GLP_DB */
        return stat == GLP_NU ? GLP_NU : GLP_NL;
    }
}

void tg_lp_set_basis(tg_lp *lp, const int *stat)
{
    if (dead(lp)) return;
    for (int i = 0; i < lp->rows; i++)
        glp_set_row_stat(lp->p, i + 1, fit_status(stat[i], glp_get_row_type(lp->p, i + 1)));
    for (int j = 0; j < lp->cols; j++)
        glp_set_col_stat(lp->p, j + 1,
                         fit_status(stat[lp->rows + j], glp_get_col_type(lp->p, j + 1)));
}

void tg_lp_data_free(tg_lp_data *d)
{
    free(d->start), free(d->index), free(d->value);
    free(d->col_lo), free(d->col_hi), free(d->row_lo), free(d->row_hi), free(d->obj);
    memset(d, 0, sizeof *d);
}

static void glpk_bounds(int type, double lb, double ub, double *lo, double *hi)
{
    *lo = type == GLP_LO || type == GLP_DB || type == GLP_FX ? lb : -INFINITY;
    *hi = type == GLP_UP || type == GLP_DB ? ub : type == GLP_FX ? lb : INFINITY;
}

tg_status tg_lp_export(const tg_lp *lp, tg_lp_data *d, tg_error *err)
{
    memset(d, 0, sizeof *d);
    if (dead(lp)) return tg_error_set(err, TG_ERR_SOLVER, "LP: the solver failed earlier");
    int m = lp->rows, n = lp->cols, nnz = glp_get_num_nz(lp->p);
    d->rows = m;
    d->cols = n;
    d->maximise = glp_get_obj_dir(lp->p) == GLP_MAX;
    d->start = malloc(sizeof(int) * (size_t)(n + 1));
    d->index = malloc(sizeof(int) * (size_t)(nnz ? nnz : 1));
    d->value = malloc(sizeof(double) * (size_t)(nnz ? nnz : 1));
    d->col_lo = malloc(sizeof(double) * (size_t)(n ? n : 1));
    d->col_hi = malloc(sizeof(double) * (size_t)(n ? n : 1));
    d->obj = malloc(sizeof(double) * (size_t)(n ? n : 1));
    d->row_lo = malloc(sizeof(double) * (size_t)(m ? m : 1));
    d->row_hi = malloc(sizeof(double) * (size_t)(m ? m : 1));
    int *ind = malloc(sizeof(int) * (size_t)(m + 1));
    double *val = malloc(sizeof(double) * (size_t)(m + 1));
    if (!d->start || !d->index || !d->value || !d->col_lo || !d->col_hi || !d->obj || !d->row_lo ||
        !d->row_hi || !ind || !val) {
        free(ind), free(val);
        tg_lp_data_free(d);
        return tg_error_set(err, TG_ERR_NOMEM, "LP: out of memory");
    }
    int k = 0;
    for (int j = 0; j < n; j++) {
        d->start[j] = k;
        int len = glp_get_mat_col(lp->p, j + 1, ind, val);
        for (int q = 1; q <= len; q++) {
            d->index[k] = ind[q] - 1;
            d->value[k++] = val[q];
        }
        glpk_bounds(glp_get_col_type(lp->p, j + 1), glp_get_col_lb(lp->p, j + 1),
                    glp_get_col_ub(lp->p, j + 1), &d->col_lo[j], &d->col_hi[j]);
        d->obj[j] = glp_get_obj_coef(lp->p, j + 1);
    }
    d->start[n] = k;
    for (int i = 0; i < m; i++)
        glpk_bounds(glp_get_row_type(lp->p, i + 1), glp_get_row_lb(lp->p, i + 1),
                    glp_get_row_ub(lp->p, i + 1), &d->row_lo[i], &d->row_hi[i]);
    free(ind), free(val);
    return TG_OK;
}

/* Run a GLPK solver call under the error hook: a GLPK internal error jumps back here and
 * becomes TG_ERR_SOLVER (GLPK's environment is then freed: the problem is dead). */
typedef int (*glpk_call)(glp_prob *p, const void *parm);
static int call_simplex(glp_prob *p, const void *parm)
{
    return glp_simplex(p, parm);
}
static int call_exact(glp_prob *p, const void *parm)
{
    return glp_exact(p, parm);
}
static int call_intopt(glp_prob *p, const void *parm)
{
    return glp_intopt(p, parm);
}

static tg_status guarded(tg_lp *lp, glpk_call fn, const void *parm, int *ret, tg_error *err)
{
    jmp_buf jb;
    jmp_buf *saved = g_jump;
    if (setjmp(jb)) {
        g_jump = saved;
        glp_error_hook(NULL, NULL);
        lp->dead = 1;
        g_env_gen++;
        glp_free_env();
        return tg_error_set(err, TG_ERR_SOLVER, "GLPK reported an internal error");
    }
    g_jump = &jb;
    glp_error_hook(glpk_error_hook, NULL);
    *ret = fn(lp->p, parm);
    glp_error_hook(NULL, NULL);
    g_jump = saved;
    return TG_OK;
}

static tg_status guarded_simplex(tg_lp *lp, const glp_smcp *parm, int *ret, tg_error *err)
{
    return guarded(lp, call_simplex, parm, ret, err);
}

static tg_status sliced_simplex(tg_lp *lp, glp_smcp *parm, const tg_lp_params *params, double t0,
                                int it0, int *ret, tg_error *err);

/* One simplex solve under params' limits; with an interrupt flag in slices of
 * TG_LP_SLICE_ITERATIONS simplex iterations, polling the flag between them: GLPK resumes
 * from the basis it stopped at (a slice costs one refactorisation). The slices were a
 * quarter of a second of wall-clock time once, so where a long solve was cut depended on
 * the machine's load, and so did its answer in the last digits (check's stress margin of
 * an 84-seed arch differed between two runs; balance's result with it): slices by
 * iteration count cut every run at the same points. */
static tg_status sliced_solve(tg_lp *lp, int (*fn)(glp_prob *, const void *), int per,
                              glp_smcp *parm, const tg_lp_params *params, double t0, int it0,
                              int *ret, tg_error *err)
{
    for (;;) {
        int left = params->iteration_limit > 0
                       ? params->iteration_limit - (glp_get_it_cnt(lp->p) - it0)
                       : INT_MAX;
        if (left <= 0) {
            /* GLPK counts it_lim per call: the limit is on the whole solve, over its slices
             * and restarts */
            *ret = GLP_EITLIM;
            return TG_OK;
        }
        int slice = params->interrupt && left > per;
        parm->it_lim = slice ? per : left;
        if (params->time_limit > 0) {
            double tl = params->time_limit - (tg_now() - t0);
            if (tl <= 0) {
                *ret = GLP_ETMLIM;
                return TG_OK;
            }
            parm->tm_lim = tl > 2e6 ? 2000000000 : (int)(tl * 1000.0) + 1;
        }
        tg_status st = guarded(lp, fn, parm, ret, err);
        if (st) return st;
        if (!slice || *ret != GLP_EITLIM) return TG_OK;
        if (*params->interrupt)
            return tg_error_set(err, TG_ERR_INTERRUPTED, "interrupted during an LP solve");
        /* later slices continue from the current basis, never from a presolved copy */
        parm->presolve = GLP_OFF;
    }
}

static tg_status sliced_simplex(tg_lp *lp, glp_smcp *parm, const tg_lp_params *params, double t0,
                                int it0, int *ret, tg_error *err)
{
    int per = params->slice_iterations > 0 ? params->slice_iterations : TG_LP_SLICE_ITERATIONS;
    return sliced_solve(lp, call_simplex, per, parm, params, t0, it0, ret, err);
}

tg_status tg_lp_solve(tg_lp *lp, const tg_lp_params *params, tg_lp_result *res, tg_error *err)
{
    memset(res, 0, sizeof *res);
    if (dead(lp)) return tg_error_set(err, TG_ERR_SOLVER, "LP: the solver failed earlier");
    tg_lp_params def = {0};
    if (!params) params = &def;
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.meth = params->use_dual ? GLP_DUALP : GLP_PRIMAL;
    if (params->use_dual) parm.r_test = GLP_RT_FLIP;
    parm.presolve = params->presolve ? GLP_ON : GLP_OFF;
    double tol = params->feas_tol > 0 ? params->feas_tol : TG_TOL_LP_FEAS;
    parm.tol_bnd = tol;
    parm.tol_dj = tol;
    int it0 = glp_get_it_cnt(lp->p);
    double t0 = tg_now();
    int ret = 0;
    tg_status st;
    if (params->exact) {
        /* glp_exact needs a valid basis to start from; the slack basis always is one */
        if (glp_warm_up(lp->p) != 0) glp_std_basis(lp->p);
        /* Rational pivots can be slow (the GMP numbers of a 54-seed cow's degenerate LP
         * grew for over ten minutes, deaf to SIGTERM): the same slices and limits as the
         * floating-point simplex, with shorter slices */
        if ((st = sliced_solve(lp, call_exact, TG_LP_EXACT_SLICE_ITERATIONS, &parm, params, t0, it0,
                               &ret, err)))
            return st;
    } else if ((st = sliced_simplex(lp, &parm, params, t0, it0, &ret, err))) {
        return st;
    }
    if (!params->exact &&
        (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND || ret == GLP_EFAIL)) {
        /* The warm basis is unusable (a row was changed under it, or the factorisation
         * broke down: GLP_EFAIL, seen on degenerate form-finding LPs of 56+ seeds):
         * restart from a crash basis, then from the slack basis. The restarts are sliced
         * like the first try (a single quarter-second slice made them report a time
         * limit that was never set: simplification of a 56-seed arch stopped on it). */
        glp_adv_basis(lp->p, 0);
        if ((st = sliced_simplex(lp, &parm, params, t0, it0, &ret, err))) return st;
        if (ret == GLP_ESING || ret == GLP_ECOND || ret == GLP_EBADB || ret == GLP_EFAIL) {
            glp_std_basis(lp->p);
            if ((st = sliced_simplex(lp, &parm, params, t0, it0, &ret, err))) return st;
        }
    }
    res->seconds = tg_now() - t0;
    res->iterations = glp_get_it_cnt(lp->p) - it0;
    switch (ret) {
    case 0:
        break;
    case GLP_EITLIM:
    case GLP_ETMLIM:
        res->outcome = TG_LP_HIT_LIMIT;
        return TG_OK;
    case GLP_ENOPFS:
        res->outcome = TG_LP_INFEASIBLE;
        return TG_OK;
    case GLP_ENODFS:
        res->outcome = TG_LP_UNBOUNDED;
        return TG_OK;
    case GLP_EBOUND:
        return tg_error_set(err, TG_ERR_INTERNAL, "LP: a double-bounded variable has bad bounds");
    default:
        return tg_error_set(err, TG_ERR_SOLVER, "LP: GLPK simplex failed (code %d: %s)", ret,
                            ret == GLP_EFAIL ? "the problem has no rows or columns or is singular"
                                             : "numerical difficulty");
    }
    switch (glp_get_status(lp->p)) {
    case GLP_OPT:
        res->outcome = TG_LP_OPTIMAL;
        break;
    case GLP_NOFEAS:
    case GLP_INFEAS:
        res->outcome = TG_LP_INFEASIBLE;
        break;
    case GLP_UNBND:
        res->outcome = TG_LP_UNBOUNDED;
        break;
    default:
        res->outcome = TG_LP_HIT_LIMIT;
        break;
    }
    res->objective = glp_get_obj_val(lp->p);
    return TG_OK;
}

void tg_lp_get_primal(const tg_lp *lp, double *x)
{
    for (int j = 0; j < lp->cols; j++)
        x[j] = dead(lp) ? 0.0 : glp_get_col_prim(lp->p, j + 1);
}

double tg_lp_get_col(const tg_lp *lp, int col)
{
    if (dead(lp) || col < 0 || col >= lp->cols) return NAN;
    return glp_get_col_prim(lp->p, col + 1);
}

double tg_lp_get_row_activity(const tg_lp *lp, int row)
{
    if (dead(lp) || row < 0 || row >= lp->rows) return NAN;
    return glp_get_row_prim(lp->p, row + 1);
}

int tg_lp_get_farkas_ray(tg_lp *lp, double *y)
{
    if (dead(lp) || lp->rows == 0) return 0;
    int m = lp->rows, k = glp_get_unbnd_ray(lp->p), p = 0;
    /* the dual simplex names the basic variable it could not bring into its bounds (a
     * nonbasic one would be the primal simplex's unbounded ray, not wanted here) */
    if (k >= 1 && k <= m && glp_get_row_stat(lp->p, k) == GLP_BS)
        p = glp_get_row_bind(lp->p, k);
    else if (k > m && k <= m + lp->cols && glp_get_col_stat(lp->p, k - m) == GLP_BS)
        p = glp_get_col_bind(lp->p, k - m);
    if (p < 1 || p > m) return 0;
    if (!glp_bf_exists(lp->p) && glp_factorize(lp->p) != 0) return 0;
    double *rho = calloc((size_t)m + 1, sizeof(double));
    if (!rho) return 0;
    rho[p] = 1.0; /* e_p^T B^-1: the tableau row's weights on the rows */
    glp_btran(lp->p, rho);
    int ok = 1;
    for (int i = 0; i < m && ok; i++)
        ok = isfinite(rho[i + 1]);
    if (ok) memcpy(y, rho + 1, sizeof(double) * (size_t)m);
    free(rho);
    return ok;
}

void tg_lp_get_row_duals(const tg_lp *lp, double *y)
{
    for (int i = 0; i < lp->rows; i++)
        y[i] = dead(lp) ? 0.0 : glp_get_row_dual(lp->p, i + 1);
}

tg_status tg_lp_get_row_duals_refined(tg_lp *lp, double *y, tg_error *err)
{
    tg_lp_get_row_duals(lp, y);
    if (dead(lp) || lp->rows == 0) return TG_OK;
    /* GLPK's multipliers pi solve B^T pi = c_B for the basis columns of (I | -A); the row
     * dual of row i is -pi_i, so residual rho = c_B - B^T pi is: for a basic row i its dual
     * (0 when exact), for a basic column j its reduced cost c_j - A_j^T y. B^T delta = rho
     * corrects pi by delta, the duals by -delta. */
    if (!glp_bf_exists(lp->p) && glp_factorize(lp->p) != 0) return TG_OK;
    int m = lp->rows;
    double *rho = malloc(sizeof(double) * (size_t)(m + 1));
    int *ind = malloc(sizeof(int) * (size_t)(m + 1));
    double *val = malloc(sizeof(double) * (size_t)(m + 1));
    if (!rho || !ind || !val) {
        free(rho), free(ind), free(val);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    for (int k = 1; k <= m; k++) {
        int v = glp_get_bhead(lp->p, k);
        if (v <= m) {
            rho[k] = y[v - 1];
        } else {
            int j = v - m;
            double r = glp_get_obj_coef(lp->p, j);
            int len = glp_get_mat_col(lp->p, j, ind, val);
            for (int t = 1; t <= len; t++)
                r -= val[t] * y[ind[t] - 1];
            rho[k] = r;
        }
    }
    glp_btran(lp->p, rho);
    for (int i = 0; i < m; i++)
        if (isfinite(rho[i + 1])) y[i] -= rho[i + 1];
    free(rho), free(ind), free(val);
    return TG_OK;
}

/* ---- MIP ----------------------------------------------------------------------------- */

tg_status tg_lp_set_binary(tg_lp *lp, int col, tg_error *err)
{
    tg_status st = check_col(lp, col, err);
    if (st) return st;
    glp_set_col_kind(lp->p, col + 1, GLP_BV);
    return TG_OK;
}

static void mip_callback(glp_tree *tree, void *info)
{
    tg_lp *lp = info;
    switch (glp_ios_reason(tree)) {
    case GLP_IHEUR:
        if (lp->incumbent && !lp->incumbent_given) {
            /* GLPK wants x[1..n]; the scratch buffer has room for cols + 1 values. */
            for (int j = 0; j < lp->cols; j++)
                lp->val[j + 1] = lp->incumbent[j];
            glp_ios_heur_sol(tree, lp->val);
            lp->incumbent_given = 1;
        }
        break;
    case GLP_IBINGO:
        lp->mip_gap = glp_ios_mip_gap(tree);
        break;
    default:
        break;
    }
    int best = glp_ios_best_node(tree);
    if (best) lp->mip_bound = glp_ios_node_bound(tree, best);
    glp_ios_tree_size(tree, NULL, NULL, &lp->mip_nodes);
    if (lp->mip_node_limit > 0 && lp->mip_nodes > lp->mip_node_limit) glp_ios_terminate(tree);
    if (lp->interrupt && *lp->interrupt) glp_ios_terminate(tree);
}

static tg_status guarded_intopt(tg_lp *lp, const glp_iocp *parm, int *ret, tg_error *err)
{
    return guarded(lp, call_intopt, parm, ret, err);
}

tg_status tg_lp_solve_mip(tg_lp *lp, const tg_mip_params *params, tg_mip_result *res, tg_error *err)
{
    memset(res, 0, sizeof *res);
    if (dead(lp)) return tg_error_set(err, TG_ERR_SOLVER, "ILP: the solver failed earlier");
    tg_mip_params def = {0};
    if (!params) params = &def;
    double t0 = tg_now();
    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    /* The MIP presolver hands the callback a transformed problem (other rows and columns),
     * so an incumbent in the original numbering would be installed as garbage: with an
     * incumbent, solve the original problem (GLPK builds the root LP itself). */
    parm.presolve = params->incumbent ? GLP_OFF : GLP_ON;
    if (params->time_limit > 0)
        parm.tm_lim = params->time_limit > 2e6 ? 2000000000 : (int)(params->time_limit * 1000.0);
    if (params->mip_gap > 0) parm.mip_gap = params->mip_gap;
    parm.clq_cuts = params->clique_cuts ? GLP_ON : GLP_OFF;
    parm.cb_func = mip_callback;
    parm.cb_info = lp;
    lp->incumbent = params->incumbent;
    lp->incumbent_given = 0;
    lp->interrupt = params->interrupt;
    lp->mip_bound = NAN;
    lp->mip_gap = NAN;
    lp->mip_nodes = 0;
    lp->mip_node_limit = params->node_limit;
    int ret = 0;
    tg_status st = TG_OK;
    if (parm.presolve == GLP_OFF) {
        /* without the presolver glp_intopt needs an optimal basis of the relaxation */
        glp_smcp sp;
        glp_init_smcp(&sp);
        sp.msg_lev = GLP_MSG_OFF;
        sp.tm_lim = parm.tm_lim;
        st = guarded_simplex(lp, &sp, &ret, err);
        if (!st && ret == 0 && glp_get_status(lp->p) == GLP_NOFEAS) {
            res->seconds = tg_now() - t0;
            res->outcome = TG_LP_INFEASIBLE;
            res->gap = INFINITY;
            res->bound = NAN;
            return TG_OK;
        }
        if (!st && (ret != 0 || glp_get_status(lp->p) != GLP_OPT))
            parm.presolve = GLP_ON;  /* let intopt deal with it (the incumbent is then skipped) */
        if (parm.tm_lim < INT_MAX) { /* the root LP counts against the time limit */
            int used = (int)((tg_now() - t0) * 1000.0);
            parm.tm_lim = parm.tm_lim > used + 1 ? parm.tm_lim - used : 1;
        }
    }
    if (parm.presolve == GLP_ON) lp->incumbent = NULL;
    if (!st) st = guarded_intopt(lp, &parm, &ret, err);
    lp->incumbent = NULL;
    lp->interrupt = NULL;
    if (st) return st;
    res->seconds = tg_now() - t0;
    res->nodes = lp->mip_nodes;
    int mst = glp_mip_status(lp->p);
    res->has_solution = (mst == GLP_OPT || mst == GLP_FEAS);
    if (res->has_solution) res->objective = glp_mip_obj_val(lp->p);
    res->bound = lp->mip_bound;
    switch (ret) {
    case 0:
        if (mst == GLP_OPT) {
            res->outcome = TG_LP_OPTIMAL;
            res->bound = res->objective;
        } else if (mst == GLP_NOFEAS) {
            res->outcome = TG_LP_INFEASIBLE;
        } else {
            res->outcome = TG_LP_HIT_LIMIT;
        }
        break;
    case GLP_ENOPFS:
        res->outcome = TG_LP_INFEASIBLE;
        break;
    case GLP_ETMLIM:
    case GLP_ESTOP:
    case GLP_EMIPGAP:
        res->outcome = res->has_solution && ret == GLP_EMIPGAP ? TG_LP_OPTIMAL : TG_LP_HIT_LIMIT;
        break;
    case GLP_ENODFS:
        res->outcome = TG_LP_UNBOUNDED;
        break;
    default:
        return tg_error_set(err, TG_ERR_SOLVER, "ILP: GLPK branch-and-cut failed (code %d)", ret);
    }
    if (params->interrupt && *params->interrupt)
        return tg_error_set(err, TG_ERR_INTERRUPTED, "ILP: interrupted");
    if (res->has_solution && isfinite(res->bound)) {
        double d = fabs(res->objective);
        res->gap = fabs(res->bound - res->objective) / (d > 1.0 ? d : 1.0);
    } else {
        res->gap = res->has_solution ? NAN : INFINITY;
    }
    return TG_OK;
}

void tg_lp_get_mip(const tg_lp *lp, double *x)
{
    for (int j = 0; j < lp->cols; j++)
        x[j] = dead(lp) ? 0.0 : glp_mip_col_val(lp->p, j + 1);
}
