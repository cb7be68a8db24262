/* test_limits.c: solver limits and numerical trouble surface as a status with a message
 * (lp.h, stability.h), never as an abort of the process. */
#include "test_util.h"

#include "gen.h"
#include "ilp.h"
#include "lp.h"
#include "stability.h"
#include "structure.h"
#include "util.h"

/* maximise sum x subject to n dense random rows a.x <= 1, 0 <= x <= 10: feasible, bounded,
 * and needs many simplex iterations. */
static tg_lp *dense_lp(int n, uint64_t seed)
{
    tg_lp *lp = NULL;
    tg_error err = {0};
    assert_int_equal(tg_lp_new(&lp, n, n, 1, &err), TG_OK);
    tg_rng r;
    tg_rng_seed(&r, seed);
    int nnz = n * n;
    int *ri = malloc(sizeof(int) * (size_t)nnz), *ci = malloc(sizeof(int) * (size_t)nnz);
    double *v = malloc(sizeof(double) * (size_t)nnz);
    for (int i = 0; i < n; i++) {
        assert_int_equal(tg_lp_set_row_bounds(lp, i, TG_LP_UPPER, 0, 1, &err), TG_OK);
        assert_int_equal(tg_lp_set_col_bounds(lp, i, TG_LP_BOTH, 0, 10, &err), TG_OK);
        assert_int_equal(tg_lp_set_obj(lp, i, 1.0, &err), TG_OK);
        for (int j = 0; j < n; j++) {
            ri[i * n + j] = i;
            ci[i * n + j] = j;
            v[i * n + j] = tg_rng_range(&r, 0.01, 1.0);
        }
    }
    assert_int_equal(tg_lp_load_matrix(lp, nnz, ri, ci, v, &err), TG_OK);
    free(ri);
    free(ci);
    free(v);
    return lp;
}

/* max x + y s.t. x + 2y <= 4, 3x + y <= 6, 0 <= x, y <= 10: by hand the optimum is the
 * corner x = 8/5, y = 6/5, value 14/5. `infeasible` adds x + y >= 5. */
static tg_lp *small_lp(int infeasible)
{
    tg_lp *lp = NULL;
    tg_error err = {0};
    assert_int_equal(tg_lp_new(&lp, 2 + infeasible, 2, 1, &err), TG_OK);
    int c[2] = {0, 1};
    double r0[2] = {1, 2}, r1[2] = {3, 1}, r2[2] = {1, 1};
    assert_int_equal(tg_lp_set_row(lp, 0, 2, c, r0, &err), TG_OK);
    assert_int_equal(tg_lp_set_row(lp, 1, 2, c, r1, &err), TG_OK);
    assert_int_equal(tg_lp_set_row_bounds(lp, 0, TG_LP_UPPER, 0, 4, &err), TG_OK);
    assert_int_equal(tg_lp_set_row_bounds(lp, 1, TG_LP_UPPER, 0, 6, &err), TG_OK);
    if (infeasible) {
        assert_int_equal(tg_lp_set_row(lp, 2, 2, c, r2, &err), TG_OK);
        assert_int_equal(tg_lp_set_row_bounds(lp, 2, TG_LP_LOWER, 5, 0, &err), TG_OK);
    }
    for (int j = 0; j < 2; j++) {
        assert_int_equal(tg_lp_set_col_bounds(lp, j, TG_LP_BOTH, 0, 10, &err), TG_OK);
        assert_int_equal(tg_lp_set_obj(lp, j, 1.0, &err), TG_OK);
    }
    return lp;
}

/* GLPK (floating point and exact rational) and Clp (on the exported arrays) agree on the
 * hand-solved optimum, and on infeasibility. */
static void test_lp_three_solvers_agree(void **state)
{
    (void)state;
    tg_error err = {0};
    for (int inf = 0; inf < 2; inf++) {
        tg_lp *lp = small_lp(inf);
        tg_lp_result res;
        double x[2] = {-1, -1};
        tg_lp_params prm = {0};
        assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
        assert_int_equal(res.outcome, inf ? TG_LP_INFEASIBLE : TG_LP_OPTIMAL);
        /* the duals by hand: (1, 1) = y0 (1, 2) + y1 (3, 1), so y = (2/5, 1/5), each the
         * objective's gain per unit of its row's bound */
        double y[3] = {0, 0, 0};
        if (!inf) {
            assert_true(fabs(res.objective - 2.8) < 1e-12);
            tg_lp_get_row_duals(lp, y);
            assert_true(fabs(y[0] - 0.4) < 1e-12 && fabs(y[1] - 0.2) < 1e-12);
        }
        tg_lp_reset_basis(lp);
        prm.exact = 1;
        assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
        assert_int_equal(res.outcome, inf ? TG_LP_INFEASIBLE : TG_LP_OPTIMAL);
        if (!inf) {
            tg_lp_get_primal(lp, x);
            assert_true(fabs(x[0] - 1.6) < 1e-15 && fabs(x[1] - 1.2) < 1e-15);
        }
        tg_lp_data d;
        assert_int_equal(tg_lp_export(lp, &d, &err), TG_OK);
        assert_int_equal(d.rows, 2 + inf);
        assert_int_equal(d.cols, 2);
        assert_true(d.maximise);
        assert_int_equal(d.start[2], 4 + 2 * inf);
        assert_true(isinf(d.row_lo[0]) && d.row_hi[0] == 4 && d.col_lo[1] == 0 &&
                    d.col_hi[1] == 10);
        x[0] = x[1] = -1;
        y[0] = y[1] = -1;
        assert_int_equal(tg_lp_solve_clp(&d, 10, &res, x, y, &err), TG_OK);
        assert_int_equal(res.outcome, inf ? TG_LP_INFEASIBLE : TG_LP_OPTIMAL);
        if (!inf) {
            assert_true(fabs(res.objective - 2.8) < 1e-9);
            assert_true(fabs(x[0] - 1.6) < 1e-9 && fabs(x[1] - 1.2) < 1e-9);
            assert_true(fabs(y[0] - 0.4) < 1e-9 && fabs(y[1] - 0.2) < 1e-9);
        }
        tg_lp_data_free(&d);
        tg_lp_free(lp);
    }
}

static void test_lp_iteration_limit(void **state)
{
    (void)state;
    tg_lp *lp = dense_lp(60, 7);
    tg_error err = {0};
    tg_lp_params prm = {0};
    prm.iteration_limit = 1;
    tg_lp_result res;
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_HIT_LIMIT);
    /* the same problem without the cap has an answer: the limit was the only reason */
    tg_lp_reset_basis(lp);
    prm.iteration_limit = 0;
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    assert_true(res.iterations > 1);
    tg_lp_free(lp);
}

static void test_lp_time_limit(void **state)
{
    (void)state;
    /* with and without the interrupt flag (the sliced path of lp_glpk.c) */
    for (int sliced = 0; sliced <= 1; sliced++) {
        tg_lp *lp = dense_lp(400, 11);
        tg_error err = {0};
        tg_interrupt_flag flag = 0;
        tg_lp_params prm = {0};
        prm.time_limit = 1e-9;
        prm.interrupt = sliced ? &flag : NULL;
        tg_lp_result res;
        assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
        assert_int_equal(res.outcome, TG_LP_HIT_LIMIT);
        tg_lp_free(lp);
    }
}

/* The stability check turns a solver limit into TG_ERR_LIMIT with a message. */
static void test_stability_limit_is_a_status(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 300, 10, 5, &err), TG_OK);
    tg_stability_options o = {0};
    o.seed = 1;
    o.lp_time_limit = 1e-9;
    tg_stability r = {0};
    tg_status st = tg_stability_check(&s, &o, &r, &err);
    assert_int_equal(st, TG_ERR_LIMIT);
    assert_int_equal(err.status, TG_ERR_LIMIT);
    assert_non_null(strstr(err.msg, "limit reached"));
    assert_string_equal(tg_status_name(st), "limit reached");
    tg_stability_free(&r);
    tg_structure_free(&s);
}

/* Bad numbers and bad indices never reach GLPK (which would abort the process); badly
 * scaled problems end with an answer or TG_ERR_SOLVER and a message. */
static void test_lp_numerical_trouble(void **state)
{
    (void)state;
    tg_lp *lp = NULL;
    tg_error err = {0};
    assert_int_equal(tg_lp_new(&lp, 3, 3, 1, &err), TG_OK);
    int rows[2] = {0, 1}, cols[2] = {0, 1};
    double bad[2] = {1.0, NAN};
    assert_int_equal(tg_lp_load_matrix(lp, 2, rows, cols, bad, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "non-finite"));
    assert_int_equal(tg_lp_set_obj(lp, 0, INFINITY, &err), TG_ERR_INVALID);
    assert_int_not_equal(tg_lp_set_col_bounds(lp, 7, TG_LP_BOTH, 0, 1, &err), TG_OK);
    assert_non_null(strstr(err.msg, "out of range"));
    assert_int_equal(tg_lp_set_col_bounds(lp, 0, TG_LP_BOTH, 2, 1, &err), TG_ERR_INVALID);
    tg_lp_free(lp);

    /* coefficients over 400 orders of magnitude, nearly parallel rows */
    int n = 30;
    assert_int_equal(tg_lp_new(&lp, n, n, 1, &err), TG_OK);
    tg_rng r;
    tg_rng_seed(&r, 3);
    int *ri = malloc(sizeof(int) * (size_t)(n * n)), *ci = malloc(sizeof(int) * (size_t)(n * n));
    double *v = malloc(sizeof(double) * (size_t)(n * n));
    for (int i = 0; i < n; i++) {
        assert_int_equal(tg_lp_set_row_bounds(lp, i, TG_LP_BOTH, -1, 1, &err), TG_OK);
        assert_int_equal(tg_lp_set_col_bounds(lp, i, TG_LP_FREE, 0, 0, &err), TG_OK);
        assert_int_equal(tg_lp_set_obj(lp, i, tg_rng_range(&r, -1, 1), &err), TG_OK);
        for (int j = 0; j < n; j++) {
            ri[i * n + j] = i;
            ci[i * n + j] = j;
            v[i * n + j] = pow(10.0, tg_rng_range(&r, -200, 200)) * (1 + 1e-15 * i);
        }
    }
    assert_int_equal(tg_lp_load_matrix(lp, n * n, ri, ci, v, &err), TG_OK);
    tg_lp_result res;
    err.msg[0] = '\0';
    tg_status st = tg_lp_solve(lp, NULL, &res, &err);
    if (st != TG_OK) {
        assert_true(st == TG_ERR_SOLVER || st == TG_ERR_LIMIT);
        assert_true(err.msg[0] != '\0');
    } else {
        assert_true(res.outcome == TG_LP_OPTIMAL || res.outcome == TG_LP_INFEASIBLE ||
                    res.outcome == TG_LP_UNBOUNDED || res.outcome == TG_LP_HIT_LIMIT);
    }
    free(ri);
    free(ci);
    free(v);
    tg_lp_free(lp);
}

/* The iteration limit holds for the whole solve: the sliced path (interrupt flag set)
 * calls GLPK once per slice of simplex iterations, and GLPK's it_lim counts per call.
 * Sliced solves reach the unsliced optimum, and the slices fall at the same iterations
 * every run, so two sliced solves agree to the last bit (with wall-clock slices they
 * did not: lp.h, TG_LP_SLICE_ITERATIONS). */
static void test_lp_iteration_limit_whole_solve(void **state)
{
    (void)state;
    tg_lp *lp = dense_lp(200, 5);
    tg_error err = {0};
    tg_interrupt_flag flag = 0;
    tg_lp_params prm = {0};
    tg_lp_result res;
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK); /* unsliced */
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    double whole = res.objective;
    prm.interrupt = &flag;
    prm.slice_iterations = 7;
    double x[2][200], obj[2];
    int its[2];
    for (int run = 0; run < 2; run++) {
        tg_lp_reset_basis(lp);
        assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
        assert_int_equal(res.outcome, TG_LP_OPTIMAL);
        tg_lp_get_primal(lp, x[run]);
        obj[run] = res.objective;
        its[run] = res.iterations;
    }
    assert_true(its[0] > 5 * prm.slice_iterations); /* several slices */
    assert_int_equal(its[0], its[1]);
    assert_memory_equal(x[0], x[1], sizeof x[0]);
    assert_true(fabs(obj[0] - whole) <= 1e-9 * fmax(1.0, fabs(whole)));
    int full = its[0];
    tg_lp_reset_basis(lp);
    prm.iteration_limit = full * 3 / 4;
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_HIT_LIMIT);
    assert_int_equal(res.iterations, full * 3 / 4);
    tg_lp_free(lp);
}

/* GLPK's rational simplex runs in slices too (TG_LP_EXACT_SLICE_ITERATIONS): it stops at a
 * raised interrupt flag after the first slice, where glp_exact alone would have run to the
 * end (a 54-seed cow's exact fallback ran for over ten minutes, deaf to SIGTERM); sliced, it
 * reaches the floating-point optimum. */
static void test_lp_exact_sliced(void **state)
{
    (void)state;
    /* max sum x_i s.t. x_i + 2 x_{i+1} + x_{i+2} <= 3 + (i % 5), 0 <= x <= 2: small
     * integers keep the rational numbers short; every column needs its pivot */
    int n = 240;
    tg_lp *lp = NULL;
    tg_error err = {0};
    assert_int_equal(tg_lp_new(&lp, n - 2, n, 1, &err), TG_OK);
    for (int i = 0; i < n - 2; i++) {
        int c[3] = {i, i + 1, i + 2};
        double v[3] = {1, 2, 1};
        assert_int_equal(tg_lp_set_row(lp, i, 3, c, v, &err), TG_OK);
        assert_int_equal(tg_lp_set_row_bounds(lp, i, TG_LP_UPPER, 0, 3 + i % 5, &err), TG_OK);
    }
    for (int j = 0; j < n; j++) {
        assert_int_equal(tg_lp_set_col_bounds(lp, j, TG_LP_BOTH, 0, 2, &err), TG_OK);
        assert_int_equal(tg_lp_set_obj(lp, j, 1.0 + (j % 3) * 0.25, &err), TG_OK);
    }
    tg_lp_params prm = {0};
    tg_lp_result res;
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    double fp = res.objective;
    tg_interrupt_flag flag = 0;
    prm.interrupt = &flag;
    prm.exact = 1;
    tg_lp_reset_basis(lp);
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    assert_true(fabs(res.objective - fp) <= 1e-9 * fmax(1.0, fabs(fp)));
    assert_true(res.iterations > TG_LP_EXACT_SLICE_ITERATIONS); /* more than one slice */
    flag = 1;
    tg_lp_reset_basis(lp);
    assert_int_equal(tg_lp_solve(lp, &prm, &res, &err), TG_ERR_INTERRUPTED);
    tg_lp_free(lp);
}

/* A basis copied out and installed again: the re-solve starts at the optimum (no
 * iteration), also after the bounds changed type (a status that no longer fits is
 * mapped to one that does, else GLPK would refuse the basis). */
static void test_lp_basis_roundtrip(void **state)
{
    (void)state;
    tg_lp *lp = dense_lp(60, 9);
    tg_error err = {0};
    tg_lp_result res;
    assert_int_equal(tg_lp_solve(lp, NULL, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    double opt = res.objective;
    assert_true(res.iterations > 0);
    int *stat = malloc(sizeof(int) * 120);
    tg_lp_get_basis(lp, stat);
    tg_lp_reset_basis(lp);
    tg_lp_set_basis(lp, stat);
    assert_int_equal(tg_lp_solve(lp, NULL, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    assert_int_equal(res.iterations, 0);
    assert_true(fabs(res.objective - opt) <= 1e-9 * fabs(opt));
    /* free every row: a non-basic row at its upper bound must become "non-basic free" */
    for (int i = 0; i < 60; i++)
        assert_int_equal(tg_lp_set_row_bounds(lp, i, TG_LP_FREE, 0, 0, &err), TG_OK);
    tg_lp_set_basis(lp, stat);
    assert_int_equal(tg_lp_solve(lp, NULL, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    assert_true(fabs(res.objective - 600.0) <= 1e-6); /* every x at its bound 10 */
    free(stat);
    tg_lp_free(lp);
}

/* A 0/1 knapsack that needs branching: a node limit stops both back-ends early (with the
 * greedy incumbent: FEASIBLE, never OPTIMAL), and without it they prove the optimum, which
 * a brute force over all 2^16 subsets confirms. */
/* A GLPK internal error frees GLPK's whole environment, every problem object in it: the
 * other LPs alive then must say dead and refuse every call, not touch freed memory (the
 * next bound change on a simplification's stress LP aborted inside GLPK after its flex LP
 * had failed), and a new LP must work. GLPK's own parameter check raises such an error:
 * a feasibility tolerance outside (0, 1) reaches it unfiltered. */
static void test_lp_internal_error_kills_all(void **state)
{
    (void)state;
    tg_error err = {0};
    tg_lp *a = dense_lp(4, 1), *b = dense_lp(4, 2);
    tg_lp_params prm = {0};
    tg_lp_result res;
    assert_int_equal(tg_lp_solve(b, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    prm.feas_tol = 2.0;
    assert_int_equal(tg_lp_solve(a, &prm, &res, &err), TG_ERR_SOLVER);
    assert_true(tg_lp_is_dead(a));
    assert_true(tg_lp_is_dead(b));
    assert_int_equal(tg_lp_set_col_bounds(b, 0, TG_LP_BOTH, 0, 1, &err), TG_ERR_SOLVER);
    assert_int_equal(tg_lp_set_obj(b, 0, 2.0, &err), TG_ERR_SOLVER);
    prm.feas_tol = 0;
    assert_int_equal(tg_lp_solve(b, &prm, &res, &err), TG_ERR_SOLVER);
    tg_lp_free(a);
    tg_lp_free(b);
    tg_lp *c = dense_lp(4, 3);
    assert_false(tg_lp_is_dead(c));
    assert_int_equal(tg_lp_solve(c, &prm, &res, &err), TG_OK);
    assert_int_equal(res.outcome, TG_LP_OPTIMAL);
    tg_lp_free(c);
}

/* A 16-item knapsack (seeded): p, its optimum *best (by enumeration) and a greedy start. */
enum { KN = 16 };
static void knapsack(tg_ilp *p, double *best_out, double *inc, double *cap_out, double *w)
{
    enum { N = KN };
    double v[N];
    tg_rng r;
    tg_rng_seed(&r, 21);
    for (int i = 0; i < N; i++) {
        w[i] = floor(tg_rng_range(&r, 1000, 2000));
        v[i] = w[i] + floor(tg_rng_range(&r, 0, 100));
    }
    double cap = 0;
    for (int i = 0; i < N; i++)
        cap += w[i];
    cap = floor(cap / 2) + 0.5;
    double best = 0;
    for (int mask = 0; mask < 1 << N; mask++) {
        double ww = 0, vv = 0;
        for (int i = 0; i < N; i++)
            if (mask >> i & 1) ww += w[i], vv += v[i];
        if (ww <= cap && vv > best) best = vv;
    }
    tg_error err = {0};
    assert_int_equal(tg_ilp_init(p, N, &err), TG_OK);
    int cols[N];
    for (int i = 0; i < N; i++) {
        cols[i] = i;
        p->obj[i] = v[i];
    }
    assert_int_equal(tg_ilp_add_row(p, N, cols, w, -INFINITY, cap, &err), TG_OK);
    double load = 0;
    for (int i = 0; i < N; i++) {
        inc[i] = 0;
        if (load + w[i] <= cap) inc[i] = 1, load += w[i];
    }
    *best_out = best;
    *cap_out = cap;
}

static void test_ilp_node_limit(void **state)
{
    (void)state;
    enum { N = KN };
    tg_error err = {0};
    tg_ilp p;
    double best, cap, w[N], inc[N], x[N];
    knapsack(&p, &best, inc, &cap, w);
    for (int solver = TG_ILP_GLPK; solver <= TG_ILP_CBC; solver++) {
        tg_ilp_params par = {0};
        par.incumbent = inc;
        tg_ilp_result res;
        assert_int_equal(tg_ilp_solve(&p, (tg_ilp_solver)solver, &par, &res, x, &err), TG_OK);
        assert_int_equal(res.outcome, TG_ILP_OPTIMAL);
        assert_true(fabs(res.objective - best) < 1e-6);
        int full = res.nodes;
        if (full < 4) continue; /* solved near the root: no limit to test on this back-end */
        par.node_limit = 2;
        assert_int_equal(tg_ilp_solve(&p, (tg_ilp_solver)solver, &par, &res, x, &err), TG_OK);
        assert_true(res.outcome == TG_ILP_FEASIBLE || res.outcome == TG_ILP_NO_ANSWER);
        assert_true(res.nodes < full);
    }
    tg_ilp_free(&p);
}

/* AUTO on a model below the size rule: GLPK, and a solve still open after auto_glpk_nodes
 * nodes goes on in Cbc from GLPK's best point, to the same optimum. */
static void test_ilp_escalation(void **state)
{
    (void)state;
    enum { N = KN };
    tg_error err = {0};
    tg_ilp p;
    double best, cap, w[N], inc[N], x[N];
    knapsack(&p, &best, inc, &cap, w);
    assert_int_equal(tg_ilp_backend(&p, TG_ILP_AUTO), TG_ILP_GLPK);
    tg_ilp_params par = {0};
    tg_ilp_result res;
    assert_int_equal(tg_ilp_solve(&p, TG_ILP_AUTO, &par, &res, x, &err), TG_OK);
    assert_int_equal(res.outcome, TG_ILP_OPTIMAL);
    assert_int_equal(res.escalated, 0);
    int glpk_nodes = res.nodes;
    assert_true(glpk_nodes > 4); /* else nothing to hand on */
    par.auto_glpk_nodes = 2;
    for (int k = 0; k < N; k++)
        x[k] = -1;
    assert_int_equal(tg_ilp_solve(&p, TG_ILP_AUTO, &par, &res, x, &err), TG_OK);
    assert_int_equal(res.escalated, 1);
    assert_int_equal(res.outcome, TG_ILP_OPTIMAL);
    assert_true(fabs(res.objective - best) < 1e-6);
    assert_true(res.nodes >= 2);
    double load = 0, val = 0;
    for (int k = 0; k < N; k++) {
        assert_true(x[k] == 0 || x[k] == 1);
        load += w[k] * x[k];
        val += p.obj[k] * x[k];
    }
    assert_true(load <= cap);
    assert_true(fabs(val - best) < 1e-6);
    /* an explicit back-end is not handed on; nor is a solve the caller's node limit stops */
    assert_int_equal(tg_ilp_solve(&p, TG_ILP_GLPK, &par, &res, x, &err), TG_OK);
    assert_int_equal(res.escalated, 0);
    assert_int_equal(res.outcome, TG_ILP_OPTIMAL); /* auto_glpk_nodes is AUTO's alone */
    assert_int_equal(res.nodes, glpk_nodes);
    par.auto_glpk_nodes = 0;
    par.node_limit = 2;
    assert_int_equal(tg_ilp_solve(&p, TG_ILP_AUTO, &par, &res, x, &err), TG_OK);
    assert_int_equal(res.escalated, 0);
    assert_true(res.outcome == TG_ILP_FEASIBLE || res.outcome == TG_ILP_NO_ANSWER);
    tg_ilp_free(&p);
}

/* --ilp-solver auto: the rule of ilp.h, by column count, nothing else */
static void test_ilp_auto_rule(void **state)
{
    (void)state;
    tg_error err = {0};
    tg_ilp p;
    assert_int_equal(tg_ilp_init(&p, TG_ILP_AUTO_CBC_COLUMNS - 1, &err), TG_OK);
    assert_int_equal(tg_ilp_backend(&p, TG_ILP_AUTO), TG_ILP_GLPK);
    assert_int_equal(tg_ilp_backend(&p, TG_ILP_CBC), TG_ILP_CBC);
    tg_ilp_free(&p);
    assert_int_equal(tg_ilp_init(&p, TG_ILP_AUTO_CBC_COLUMNS, &err), TG_OK);
    assert_int_equal(tg_ilp_backend(&p, TG_ILP_AUTO), TG_ILP_CBC);
    assert_int_equal(tg_ilp_backend(&p, TG_ILP_GLPK), TG_ILP_GLPK);
    tg_ilp_free(&p);
    assert_string_equal(tg_ilp_solver_name(TG_ILP_AUTO), "auto");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lp_three_solvers_agree),
        cmocka_unit_test(test_lp_iteration_limit),
        cmocka_unit_test(test_lp_time_limit),
        cmocka_unit_test(test_lp_iteration_limit_whole_solve),
        cmocka_unit_test(test_lp_exact_sliced),
        cmocka_unit_test(test_lp_basis_roundtrip),
        cmocka_unit_test(test_lp_internal_error_kills_all),
        cmocka_unit_test(test_ilp_node_limit),
        cmocka_unit_test(test_ilp_escalation),
        cmocka_unit_test(test_ilp_auto_rule),
        cmocka_unit_test(test_stability_limit_is_a_status),
        cmocka_unit_test(test_lp_numerical_trouble),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
