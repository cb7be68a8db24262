/* ilp.h: a 0/1 integer program held as plain arrays, solved by one of two back-ends:
 * GLPK (ilp.c, through the tg_lp wrapper of lp.h) or COIN-OR Cbc (ilp_cbc.c, the only file
 * that includes Cbc's C interface).
 *
 *   maximise c^T x  subject to  lo_r <= sum_k val[k] x[col[k]] <= hi_r,  x in {0,1}^n
 *
 * Rows are appended (tg_ilp_add_row), which is how lazily generated cutting planes grow the
 * model between solves; each solve builds the back-end's model afresh (a few thousand
 * columns: milliseconds) and warm-starts from the caller's incumbent.
 * Memory: tg_ilp owns its arrays (tg_ilp_free); the result's x is the caller's array.
 * "The call failed" (status) vs "the answer" (tg_ilp_result.outcome).
 */
#ifndef TG_ILP_H
#define TG_ILP_H

#include <math.h>
#include "tg_status.h"

/* TG_ILP_AUTO: GLPK below TG_ILP_AUTO_CBC_COLUMNS columns, Cbc from there on. Measured
 * (README, "ILP back-ends"): GLPK is 2-10x faster on strut ILPs of up to ~300 edges (its
 * B&B starts at once where Cbc spends about a second on root cuts), Cbc as fast or faster
 * from ~500 edges on, and proves optima there that GLPK does not reach in 30 s (56- and
 * 84-seed arches: 22 s and 10 s against 30 s with a gap). A rule on size, not on time,
 * so the choice is the same on every machine. Below the size rule a GLPK solve still open
 * after TG_ILP_AUTO_GLPK_NODES nodes goes on in Cbc from GLPK's best point: a strut ILP
 * round of GLPK took at most ~300 nodes on 22 meshes of 24-32 seeds, but CGAL's
 * cylinder.off at 30 seeds ran 7700 nodes into the 30 s limit, which Cbc closes in 4.5 s
 * (a node count, not time, so again the same on every machine). */
typedef enum tg_ilp_solver { TG_ILP_GLPK, TG_ILP_CBC, TG_ILP_AUTO } tg_ilp_solver;
#define TG_ILP_AUTO_CBC_COLUMNS 400
#define TG_ILP_AUTO_GLPK_NODES 1000
/* Cbc's cut generators (ilp_cbc.c): all off but the clique cuts (README, "ILP back-ends") */
#define TG_ILP_CBC_CUTS "off"
#define TG_ILP_CBC_CLIQUE "on"
/* GLPK's clique cuts (1: on): the strut ILP's conflict rows are set-packing pairs, which
 * the clique cuts merge into far tighter rows (as in Cbc). Measured on 36 meshes (the
 * bench's, the examples, CGAL's at 30 seeds): the same optima everywhere, the ILP phase
 * 0.65 -> 0.40 s on the bench's arch30, cylinder 3.6 -> 0.26 s, femur 2.6 -> 0.40 s,
 * eight 0.88 -> 0.57 s, within noise elsewhere (handle 2.8 -> 3.2 s the worst). On the
 * symmetric examples (torus, hypercube, sphere) another of the equally short strut
 * choices is found. */
#define TG_ILP_GLPK_CLIQUE 1

typedef struct tg_ilp {
    int n_cols;
    double *obj; /* n_cols */
    int n_rows, cap_rows;
    int *row_start; /* n_rows + 1 */
    int nnz, cap_nnz;
    int *col;
    double *val;
    double *lo, *hi;           /* per row; -INFINITY / INFINITY for no bound */
    unsigned char *fixed_zero; /* per column: forced to 0 (upper bound 0) */
} tg_ilp;

tg_status tg_ilp_init(tg_ilp *p, int n_cols, tg_error *err);
/* The back-end `solver` stands for on p (AUTO resolved by size). */
tg_ilp_solver tg_ilp_backend(const tg_ilp *p, tg_ilp_solver solver);
void tg_ilp_free(tg_ilp *p);
tg_status tg_ilp_add_row(tg_ilp *p, int len, const int *cols, const double *vals, double lo,
                         double hi, tg_error *err);

typedef enum tg_ilp_outcome {
    TG_ILP_OPTIMAL,    /* proven optimal (within mip_gap) */
    TG_ILP_FEASIBLE,   /* a limit stopped it with a solution: see gap */
    TG_ILP_INFEASIBLE, /* proven: no 0/1 point satisfies the rows */
    TG_ILP_NO_ANSWER   /* a limit stopped it before any solution or proof */
} tg_ilp_outcome;

typedef struct tg_ilp_params {
    double time_limit;       /* seconds given to the solver, 0 = none */
    double mip_gap;          /* relative gap to stop at, 0 = prove optimal */
    const double *incumbent; /* a feasible 0/1 point (n_cols) or NULL */
    int node_limit;          /* branch-and-bound nodes, 0 = none (a limit that, unlike
                                time, stops at the same point on every machine) */
    tg_interrupt_flag *interrupt;
    int auto_glpk_nodes; /* AUTO: GLPK's nodes before Cbc takes over; 0 = TG_ILP_AUTO_GLPK_NODES */
} tg_ilp_params;

typedef struct tg_ilp_result {
    tg_ilp_outcome outcome;
    int has_solution;
    double objective, bound, gap; /* gap = |bound - obj| / max(1, |obj|); NAN when unknown */
    double seconds;
    int nodes;     /* branch-and-bound nodes the solve used */
    int escalated; /* AUTO: GLPK handed the solve on to Cbc (TG_ILP_AUTO_GLPK_NODES) */
} tg_ilp_result;

/* Solve; on TG_OK with has_solution, x (n_cols, caller's) holds the 0/1 solution. */
tg_status tg_ilp_solve(const tg_ilp *p, tg_ilp_solver solver, const tg_ilp_params *par,
                       tg_ilp_result *res, double *x, tg_error *err);
tg_status tg_ilp_solve_glpk(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_result *res,
                            double *x, tg_error *err);
tg_status tg_ilp_solve_cbc(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_result *res, double *x,
                           tg_error *err);

/* The LP relaxation (0 <= x <= 1), always with GLPK: for cutting planes separated from a
 * fractional point before the ILP is solved. outcome is OPTIMAL (x filled), INFEASIBLE or
 * NO_ANSWER (a limit). */
typedef struct tg_ilp_relaxation {
    tg_ilp_outcome outcome;
    double objective;
    double seconds;
} tg_ilp_relaxation;
tg_status tg_ilp_relax(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_relaxation *res, double *x,
                       tg_error *err);

const char *tg_ilp_solver_name(tg_ilp_solver s);
const char *tg_ilp_outcome_name(tg_ilp_outcome o);

#endif
