/* test_balance.c: balancing raises the smallest cable tension of the most even self-stress,
 * moves no coordinate beyond its budget, keeps the structure first-order rigid and its
 * members, and refuses what it cannot start from. */
#include "test_util.h"
#include "test_rigid.h"

#include "balance.h"
#include "formfind.h"
#include "gen.h"
#include "simplify.h"
#include "stability.h"
#include "structure.h"
#include "util.h"

/* A simplified design: random kNN structure, form-found, simplified (barely rigid). */
static void simplified(tg_structure *out, uint64_t seed)
{
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 24, 10, seed, &err), TG_OK);
    tg_formfind_result f;
    tg_formfind_options fo = {0};
    fo.seed = seed;
    assert_int_equal(tg_formfind(&s, &fo, &f, &err), TG_OK);
    assert_true(f.stable);
    tg_simplify_result r;
    tg_simplify_options so = {0};
    so.seed = seed;
    assert_int_equal(tg_simplify(&f.shape, &so, &r, &err), TG_OK);
    assert_int_equal(tg_structure_copy(out, &r.shape, &err), TG_OK);
    tg_simplify_result_free(&r);
    tg_formfind_result_free(&f);
    tg_structure_free(&s);
}

/* The ratio as check reports it, computed by the full check (not by balance.c). */
static double check_ratio(const tg_structure *s)
{
    tg_stability_options so = {0};
    so.seed = 1;
    tg_stability r;
    tg_error err = {0};
    assert_int_equal(tg_stability_check(s, &so, &r, &err), TG_OK);
    double t = r.tension_ratio;
    tg_stability_free(&r);
    return t;
}

/* The tension LP kept from one call to the next (stability.h, tg_tension_lp's warm) answers
 * as a fresh one: the unsimplified form-found shape (many stresses, a degenerate LP) moved
 * a little at a time, as balancing moves it, the same ratio warm and cold at every step. */
static void test_warm_tension_lp(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 24, 10, 5, &err), TG_OK);
    tg_formfind_result f;
    tg_formfind_options fo = {0};
    fo.seed = 5;
    assert_int_equal(tg_formfind(&s, &fo, &f, &err), TG_OK);
    assert_true(f.stable);
    int n3 = 3 * f.shape.n_nodes, m = tg_structure_n_members(&f.shape);
    double *p = malloc(sizeof(double) * (size_t)n3), *w = malloc(sizeof(double) * (size_t)m);
    assert_non_null(p);
    assert_non_null(w);
    memcpy(p, f.shape.nodes, sizeof(double) * (size_t)n3);
    double l0 = tg_structure_diagonal(&f.shape);
    tg_rng rng;
    tg_rng_seed(&rng, 11);
    tg_lp *warm = NULL;
    int positive = 0;
    for (int k = 0; k < 12; k++) {
        double tw = -1, tc = -1;
        int fw = 0, fc = 0;
        assert_int_equal(tg_tension_lp(&f.shape, p, 0, NULL, &warm, &tw, w, &fw, &err), TG_OK);
        assert_non_null(warm); /* kept for the next call */
        assert_int_equal(tg_tension_lp(&f.shape, p, 0, NULL, NULL, &tc, w, &fc, &err), TG_OK);
        assert_int_equal(fw, fc);
        assert_true(fabs(tw - tc) <= 1e-9);
        positive += tc > 0;
        /* the next shape: every coordinate moved by up to 1e-3 of the diagonal */
        for (int i = 0; i < n3; i++)
            p[i] += tg_rng_range(&rng, -1e-3, 1e-3) * l0;
    }
    assert_true(positive > 0); /* the comparison is of real optima, not of zeros */
    tg_lp_free(warm);
    free(p);
    free(w);
    tg_formfind_result_free(&f);
    tg_structure_free(&s);
}

static void test_raises_the_ratio(void **state)
{
    (void)state;
    tg_structure s = {0};
    simplified(&s, 3);
    double before = check_ratio(&s), l0 = tg_structure_diagonal(&s);
    tg_balance_options o = {0};
    o.seed = 1;
    o.budget = 0.02;
    tg_balance_result r;
    tg_error err = {0};
    tg_status st = tg_balance(&s, &o, &r, &err);
    if (st) fail_msg("balance: %s", err.msg);
    assert_true(fabs(r.ratio_before - before) <= 1e-6);
    /* measured: 2.0e-8 -> 4.4e-6 on this one (an extreme case; the shipped examples
     * reach 2.9-14 %, tests/e2e/balance.sh) */
    assert_true(r.ratio_after > 10 * r.ratio_before);
    assert_true(fabs(check_ratio(&r.shape) - r.ratio_after) <= 1e-6);
    assert_true(r.rigid);
    assert_true(tu_rigid3(&r.shape, 31));
    assert_int_equal(r.shape.n_cables, s.n_cables);
    assert_memory_equal(r.shape.cables, s.cables, sizeof(tg_pair) * (size_t)s.n_cables);
    assert_memory_equal(r.shape.struts, s.struts, sizeof(tg_pair) * (size_t)s.n_struts);
    /* the budget is a box per coordinate around the input */
    for (int i = 0; i < 3 * s.n_nodes; i++)
        assert_true(fabs(r.shape.nodes[i] - s.nodes[i]) <= 0.02 * l0 * (1 + 1e-9));
    assert_true(r.Delta <= 0.02 * sqrt(3.0) + 1e-12);
    /* deterministic: the same bytes again */
    tg_balance_result r2;
    assert_int_equal(tg_balance(&s, &o, &r2, &err), TG_OK);
    assert_memory_equal(r2.shape.nodes, r.shape.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    tg_balance_result_free(&r2);
    /* a target stops it early, once reached */
    tg_balance_options ot = o;
    ot.target = 0.5 * (r.ratio_before + r.ratio_after);
    assert_int_equal(tg_balance(&s, &ot, &r2, &err), TG_OK);
    assert_true(r2.ratio_after >= ot.target);
    assert_true(r2.iterations < r.iterations);
    tg_balance_result_free(&r2);
    /* a smaller budget moves less */
    tg_balance_options os = o;
    os.budget = 0.002;
    assert_int_equal(tg_balance(&s, &os, &r2, &err), TG_OK);
    for (int i = 0; i < 3 * s.n_nodes; i++)
        assert_true(fabs(r2.shape.nodes[i] - s.nodes[i]) <= 0.002 * l0 * (1 + 1e-9));
    assert_true(r2.ratio_after >= r2.ratio_before);
    tg_balance_result_free(&r2);
    tg_balance_result_free(&r);
    tg_structure_free(&s);
}

static void test_refuses(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    tg_balance_options o = {0};
    tg_balance_result r;
    /* the stable 3-prism is prestress stable, not first-order rigid: refused */
    assert_int_equal(tg_gen_prism(&s, 3, tg_gen_prism_stable_twist(3), 1, 1, &err), TG_OK);
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
    tg_structure_free(&s);
    simplified(&s, 4);
    o.budget = NAN;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
    o.budget = 0;
    o.target = 2;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
    o.target = 0;
    o.max_iterations = -1;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_raises_the_ratio),
        cmocka_unit_test(test_warm_tension_lp),
        cmocka_unit_test(test_refuses),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
