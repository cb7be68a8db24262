/* lp.h: a small linear-programming interface; lp_glpk.c implements it with GLPK and is the
 * only file that includes <glpk.h>.
 *
 *   maximise or minimise  c^T x   subject to  lo_r <= A x <= hi_r,  lo_c <= x <= hi_c
 *
 * Indices are 0-based here and checked on every call (GLPK aborts the process on a bad
 * index; this wrapper returns TG_ERR_INVALID instead and turns them 1-based). The problem
 * object keeps its simplex basis, so a re-solve after changing the objective, a bound or
 * a coefficient starts warm. "The call failed" (status) is kept apart from "the answer"
 * (tg_lp_result.outcome: optimal, infeasible, unbounded, limit).
 * Memory: tg_lp_new allocates; tg_lp_free releases. Arrays passed in are copied.
 */
#ifndef TG_LP_H
#define TG_LP_H

#include "tg_status.h"

typedef struct tg_lp tg_lp;

typedef enum tg_lp_bound {
    TG_LP_FREE,  /* -inf < x < +inf */
    TG_LP_LOWER, /* lo <= x */
    TG_LP_UPPER, /* x <= hi */
    TG_LP_BOTH,  /* lo <= x <= hi */
    TG_LP_FIXED  /* x = lo */
} tg_lp_bound;

typedef enum tg_lp_outcome {
    TG_LP_OPTIMAL,
    TG_LP_INFEASIBLE,
    TG_LP_UNBOUNDED,
    TG_LP_HIT_LIMIT /* time or iteration limit: no verdict */
} tg_lp_outcome;

/* Simplex iterations between two polls of tg_lp_params.interrupt (lp_glpk.c): a count,
 * not a time, so that every run cuts a long solve at the same points (and gets the same
 * answer); 0.05-1 s here, from 30 to 1000 nodes. */
#define TG_LP_SLICE_ITERATIONS 5000
/* The same for GLPK's rational simplex (glp_exact), whose pivots cost far more. */
#define TG_LP_EXACT_SLICE_ITERATIONS 50

typedef struct tg_lp_params {
    double time_limit;            /* seconds, 0 = none */
    int iteration_limit;          /* 0 = none */
    int use_dual;                 /* 1: dual simplex (falls back to primal when needed), with the
                                     long-step ratio test, which measured 20-40% faster here */
    int presolve;                 /* 1: GLPK's LP presolver (drops the warm basis) */
    double feas_tol;              /* 0 = TG_TOL_LP_FEAS */
    int exact;                    /* 1: GLPK's rational simplex (glp_exact, GMP arithmetic)
                                     from the current basis: slow, the last resort when the
                                     floating-point solver contradicts what is known (a
                                     feasible LP called infeasible); no time slicing */
    tg_interrupt_flag *interrupt; /* polled every TG_LP_SLICE_ITERATIONS simplex iterations;
                                     raised -> TG_ERR_INTERRUPTED */
    int slice_iterations;         /* 0 = TG_LP_SLICE_ITERATIONS (tests cut smaller slices) */
} tg_lp_params;

typedef struct tg_lp_result {
    tg_lp_outcome outcome;
    double objective;
    int iterations; /* simplex iterations of this solve */
    double seconds;
} tg_lp_result;

tg_status tg_lp_new(tg_lp **out, int n_rows, int n_cols, int maximise, tg_error *err);
void tg_lp_free(tg_lp *lp);
/* Release the solver's per-thread state of the calling thread (GLPK's environment), for a
 * helper thread about to end after freeing every tg_lp it made (worker.h). */
void tg_lp_thread_done(void);

int tg_lp_rows(const tg_lp *lp);
/* 1 after a GLPK internal error: the object can only be freed (and rebuilt by its owner). */
int tg_lp_is_dead(const tg_lp *lp);
int tg_lp_cols(const tg_lp *lp);

/* Append rows / columns (bounds free, coefficients zero); returns the first new index
 * in *first. */
tg_status tg_lp_add_rows(tg_lp *lp, int count, int *first, tg_error *err);
tg_status tg_lp_add_cols(tg_lp *lp, int count, int *first, tg_error *err);

tg_status tg_lp_set_row_bounds(tg_lp *lp, int row, tg_lp_bound type, double lo, double hi,
                               tg_error *err);
tg_status tg_lp_set_col_bounds(tg_lp *lp, int col, tg_lp_bound type, double lo, double hi,
                               tg_error *err);
tg_status tg_lp_set_obj(tg_lp *lp, int col, double coef, tg_error *err);
/* Replace the objective with c[0..cols-1]. */
tg_status tg_lp_set_obj_all(tg_lp *lp, const double *c, tg_error *err);
tg_status tg_lp_set_direction(tg_lp *lp, int maximise, tg_error *err);

/* Replace row `row` by the sparse row (cols[k], vals[k]), k < len. Columns must be
 * distinct. */
tg_status tg_lp_set_row(tg_lp *lp, int row, int len, const int *cols, const double *vals,
                        tg_error *err);
/* Load a whole matrix in triplet form (replaces every coefficient). Duplicates are an
 * error. */
tg_status tg_lp_load_matrix(tg_lp *lp, int nnz, const int *rows, const int *cols,
                            const double *vals, tg_error *err);

/* Solve. A NULL params means defaults. On TG_OK, res says what the answer is. */
tg_status tg_lp_solve(tg_lp *lp, const tg_lp_params *params, tg_lp_result *res, tg_error *err);
/* The warm half of a re-solve of a problem kept from one call to the next (balance.c,
 * stability.c): the dual simplex from the basis lp holds (params as given but use_dual and
 * no presolve). *answered = 1 on an optimum (res and the primal filled); otherwise the basis
 * is reset to the standard one, for the caller's cold solve, and *answered = 0 (then, when
 * tg_lp_is_dead(lp), GLPK gave up on the object: the caller builds it again). Only an
 * interrupt and running out of memory are failed calls; any other failure of the warm solve
 * just leaves the answer to the cold one. */
tg_status tg_lp_solve_warm(tg_lp *lp, const tg_lp_params *params, tg_lp_result *res, int *answered,
                           tg_error *err);
/* Forget the basis: the next solve starts from the standard (slack) basis. */
void tg_lp_reset_basis(tg_lp *lp);
/* Copy the basis out (stat has rows + cols entries, opaque values) and install it again
 * later, on the same problem or one with the same shape (bounds may have changed: a
 * status that no longer fits a bound is mapped to one that does). */
void tg_lp_get_basis(const tg_lp *lp, int *stat);
void tg_lp_set_basis(tg_lp *lp, const int *stat);

/* Primal values of the last solve (x has tg_lp_cols entries) and row activities. */
void tg_lp_get_primal(const tg_lp *lp, double *x);
double tg_lp_get_col(const tg_lp *lp, int col);
double tg_lp_get_row_activity(const tg_lp *lp, int row);
/* Row duals of the last solve (y has tg_lp_rows entries). */
void tg_lp_get_row_duals(const tg_lp *lp, double *y);
/* The same after one step of iterative refinement on the final basis: the reduced costs of
 * the basic variables, recomputed from the original matrix, are solved away with GLPK's
 * factorisation (BTRAN). On a degenerate, ill-conditioned basis the plain duals carry
 * errors of 1e-7 and more that this removes. Falls back to the plain duals when there is
 * no factorisation to use. */
tg_status tg_lp_get_row_duals_refined(tg_lp *lp, double *y, tg_error *err);
/* After a dual simplex solve that ended "infeasible": the row multipliers of the row of the
 * simplex tableau where the solver found it (GLPK's glp_get_unbnd_ray, then BTRAN), a
 * Farkas certificate when the solver was right: combined with those weights, the rows
 * leave the infeasible basic variable no way back within its bounds. y has tg_lp_rows
 * entries (any scale and sign: the caller checks what it certifies in its own
 * arithmetic). Returns 0 (y untouched) when the solver names no such row. */
int tg_lp_get_farkas_ray(tg_lp *lp, double *y);

/* ---- a second LP solver for the problems GLPK gets wrong ------------------------------ */

/* The problem as plain arrays: column-major matrix (start has cols + 1 entries), bounds
 * with +-INFINITY for none, the objective and its sense. tg_lp_data_free releases it. */
typedef struct tg_lp_data {
    int rows, cols, maximise;
    int *start, *index;
    double *value;
    double *col_lo, *col_hi, *row_lo, *row_hi, *obj;
} tg_lp_data;

tg_status tg_lp_export(const tg_lp *lp, tg_lp_data *out, tg_error *err);
void tg_lp_data_free(tg_lp_data *d);

/* lp_clp.c (the only file that includes Clp's C interface): solve d with COIN-OR Clp's
 * dual simplex (primal when that stops early), cold, at most time_limit seconds (0: 60 s;
 * Clp cannot be interrupted). On OPTIMAL, x (cols) gets the solution and y (rows, may be
 * NULL) the row duals, signed as tg_lp_get_row_duals: the objective's rate of change per
 * unit of the row's bound. */
tg_status tg_lp_solve_clp(const tg_lp_data *d, double time_limit, tg_lp_result *res, double *x,
                          double *y, tg_error *err);
/* The same for the problem held by lp (exported, then solved by Clp; lp is unchanged). */
tg_status tg_lp_solve_clp_of(const tg_lp *lp, double time_limit, tg_lp_result *res, double *x,
                             double *y, tg_error *err);

/* ---- mixed-integer extension (used by the strut ILP) -------------------------------- */

tg_status tg_lp_set_binary(tg_lp *lp, int col, tg_error *err);

typedef struct tg_mip_params {
    double time_limit;       /* seconds, 0 = none */
    double mip_gap;          /* relative gap at which to stop, 0 = prove optimal */
    const double *incumbent; /* a feasible 0/1 start (tg_lp_cols entries) or NULL */
    int node_limit;          /* branch-and-bound nodes, 0 = none: unlike the time limit, the
                                same answer on every machine */
    int clique_cuts;         /* GLPK's clique cuts (glp_iocp.clq_cuts) */
    tg_interrupt_flag *interrupt;
} tg_mip_params;

typedef struct tg_mip_result {
    tg_lp_outcome outcome; /* OPTIMAL, INFEASIBLE, HIT_LIMIT (with or without a solution) */
    int has_solution;
    double objective;
    double bound; /* best bound on the optimum (for the gap) */
    double gap;   /* relative gap |bound - objective| / max(1, |objective|) */
    double seconds;
    int nodes; /* branch-and-bound nodes created */
} tg_mip_result;

tg_status tg_lp_solve_mip(tg_lp *lp, const tg_mip_params *params, tg_mip_result *res,
                          tg_error *err);
/* Values of the best integer solution found. */
void tg_lp_get_mip(const tg_lp *lp, double *x);

#endif
