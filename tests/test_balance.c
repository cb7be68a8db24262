/* test_balance.c: balancing raises the smallest cable tension of the most even self-stress,
 * moves no coordinate beyond its budget, keeps the structure first-order rigid and its
 * members, and refuses what it cannot start from. */
#include "test_util.h"
#include "test_struts.h"
#include "test_rigid.h"

#include "balance.h"
#include "connect.h"
#include "formfind.h"
#include "gen.h"
#include "simplify.h"
#include "stability.h"
#include "structure.h"
#include "tg_tol.h"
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

/* Of the pairs of struts (without a common node) at least D apart in a, how many are
 * closer than D in b (distances computed here); *under counts those closer in a. */
static int distance_broken(const tg_structure *a, const tg_structure *b, double D, int *under)
{
    int n = 0;
    *under = 0;
    for (int k = 0; k < a->n_struts; k++)
        for (int l = k + 1; l < a->n_struts; l++) {
            tg_pair p = a->struts[k], q = a->struts[l];
            if (p.a == q.a || p.a == q.b || p.b == q.a || p.b == q.b) continue;
            double da = tg_segment_distance(a->nodes + 3 * p.a, a->nodes + 3 * p.b,
                                            a->nodes + 3 * q.a, a->nodes + 3 * q.b);
            double db = tg_segment_distance(b->nodes + 3 * p.a, b->nodes + 3 * p.b,
                                            b->nodes + 3 * q.a, b->nodes + 3 * q.b);
            if (da < D)
                ++*under;
            else if (db < D - TG_TOL_STRUT_GAP * tg_structure_diagonal(a))
                n++;
        }
    return n;
}

/* Balancing keeps struts apart: unwatched, it brings the closest two of this design from
 * 0.011 to 0.0059 of the diagonal (measured); by default no two at least
 * TG_BALANCE_STRUT_DISTANCE of the diagonal apart end closer, and with a distance asked for,
 * none at least that far apart; pairs closer at the input are counted, not held. */
static void test_keeps_struts_apart(void **state)
{
    (void)state;
    tg_structure s = {0};
    simplified(&s, 7);
    double l0 = tg_structure_diagonal(&s), d0 = tu_closest_struts(&s),
           D = TG_BALANCE_STRUT_DISTANCE;
    tg_error err = {0};
    tg_balance_options o = {0};
    o.seed = 1;
    o.min_strut_distance = -1; /* not watched */
    o.min_insertion_deg = 0;   /* nor angles (the default) */
    int under = 0;
    assert_true(d0 >= D * l0);
    tg_balance_result r;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_true(tu_closest_struts(&r.shape) < 0.8 * d0);
    assert_true(distance_broken(&s, &r.shape, D * l0, &under) > 0);
    assert_true(r.strut_distance_kept == 0);
    tg_balance_result_free(&r);
    o.min_strut_distance = 0; /* the default */
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_true(fabs(r.strut_distance_before - d0) <= 1e-12 * l0);
    assert_true(fabs(r.strut_distance_kept - D * l0) <= 1e-12 * l0);
    assert_int_equal(distance_broken(&s, &r.shape, D * l0, &under), 0);
    assert_int_equal(r.strut_distance_unwatched, 0);
    assert_true(fabs(tu_closest_struts(&r.shape) - r.strut_distance_after) <= 1e-12 * l0);
    assert_true(r.ratio_after > 100 * r.ratio_before); /* it still balances */
    assert_true(r.rigid);
    tg_balance_result_free(&r);
    o.min_strut_distance = 0.7 * d0; /* less: the room is used */
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_true(fabs(r.strut_distance_kept - 0.7 * d0) <= 1e-12 * l0);
    assert_int_equal(distance_broken(&s, &r.shape, 0.7 * d0, &under), 0);
    assert_true(tu_closest_struts(&r.shape) < d0);
    /* balancing the balanced shape again holds what the first run held: with the distance
     * asked for just above the closest pair (within TG_TOL_STRUT_GAP, the slack of an
     * accepted step), that pair counts as at the distance and is watched */
    double l1 = tg_structure_diagonal(&r.shape), d1 = tu_closest_struts(&r.shape);
    tg_balance_options o2 = o;
    o2.min_strut_distance = d1 + 0.5 * TG_TOL_STRUT_GAP * l1;
    tg_balance_result r2;
    assert_int_equal(tg_balance(&r.shape, &o2, &r2, &err), TG_OK);
    assert_int_equal(r2.strut_distance_unwatched, 0);
    assert_int_equal(distance_broken(&r.shape, &r2.shape, d1, &under), 0);
    tg_balance_result_free(&r2);
    tg_balance_result_free(&r);
    o.min_strut_distance = 2 * d0; /* more than the closest have: they are left alone */
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_int_equal(distance_broken(&s, &r.shape, 2 * d0, &under), 0);
    assert_true(under > 0);
    assert_int_equal(r.strut_distance_unwatched, under);
    tg_balance_result_free(&r);
    o.min_strut_distance = NAN;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
    tg_structure_free(&s);
}

/* Of the (strut end, cable) pairs at or above lim degrees in a, how many are under it in b
 * (angles computed here, fab's way: the acute angle between the cable and the axis); *under
 * counts those under it in a, *least is the smallest angle in a at or above it. */
static int insertion_broken(const tg_structure *a, const tg_structure *b, double lim, int *under,
                            double *least)
{
    int n = 0;
    *under = 0;
    *least = INFINITY;
    for (int k = 0; k < a->n_cables; k++)
        for (int e = 0; e < 2; e++) {
            int i = e ? a->cables[k].b : a->cables[k].a, o = e ? a->cables[k].a : a->cables[k].b;
            for (int l = 0; l < a->n_struts; l++) {
                tg_pair st = a->struts[l];
                if (st.a != i && st.b != i) continue;
                int j = st.a == i ? st.b : st.a;
                if (j == o) continue;
                double ang[2];
                for (int t = 0; t < 2; t++) {
                    const double *p = t ? b->nodes : a->nodes;
                    double u[3], v[3];
                    for (int r = 0; r < 3; r++) {
                        u[r] = p[3 * j + r] - p[3 * i + r];
                        v[r] = p[3 * o + r] - p[3 * i + r];
                    }
                    double c = fabs(u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) /
                               sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) *
                                    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
                    ang[t] = acos(fmin(1, c)) * 180 / M_PI;
                }
                if (ang[0] < lim)
                    ++*under;
                else if (ang[1] < lim - 1e-6)
                    n++;
                if (ang[0] >= lim) *least = fmin(*least, ang[0]);
            }
        }
    return n;
}

/* Balancing keeps cables off their struts' axes when asked: unwatched (the default), it
 * takes one cable of this design from above 20 degrees (fab's minimum insertion angle) to
 * under it (measured); with 20 asked for none that was at or above it ends under it, and
 * those already under are counted and left alone; likewise at 30. */
static void test_keeps_insertion_angles(void **state)
{
    (void)state;
    tg_structure s = {0};
    simplified(&s, 8);
    tg_error err = {0};
    tg_balance_options o = {0};
    o.seed = 1;
    o.min_strut_distance = -1;
    tg_balance_result r;
    int under = 0;
    double least;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_true(insertion_broken(&s, &r.shape, 20, &under, &least) > 0);
    assert_true(r.insertion_kept == 0);
    tg_balance_result_free(&r);
    o.min_insertion_deg = 20;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_int_equal(insertion_broken(&s, &r.shape, 20, &under, &least), 0);
    assert_true(under > 0);
    assert_int_equal(r.insertion_unwatched, under);
    assert_true(r.insertion_kept == 20);
    assert_true(r.ratio_after > 100 * r.ratio_before); /* it still balances */
    assert_true(r.rigid);
    tg_balance_result_free(&r);
    o.min_insertion_deg = 30;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_OK);
    assert_int_equal(insertion_broken(&s, &r.shape, 30, &under, &least), 0);
    assert_int_equal(r.insertion_unwatched, under);
    /* balancing the balanced shape again holds what the first run held: with the angle
     * asked for just above the smallest one kept (within TG_TOL_INSERTION, the slack of
     * an accepted step), that cable counts as at the angle and is watched */
    insertion_broken(&r.shape, &r.shape, 30, &under, &least);
    double slack = TG_TOL_INSERTION * 180 / M_PI, a2 = least + 0.5 * slack;
    tg_balance_options o2 = o;
    o2.min_insertion_deg = a2;
    tg_balance_result r2;
    assert_int_equal(tg_balance(&r.shape, &o2, &r2, &err), TG_OK);
    assert_int_equal(insertion_broken(&r.shape, &r2.shape, a2 - slack, &under, &least), 0);
    assert_int_equal(r2.insertion_unwatched, under);
    tg_balance_result_free(&r2);
    tg_balance_result_free(&r);
    o.min_insertion_deg = 90;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
    o.min_insertion_deg = -1;
    assert_int_equal(tg_balance(&s, &o, &r, &err), TG_ERR_INVALID);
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
        cmocka_unit_test(test_keeps_struts_apart),
        cmocka_unit_test(test_keeps_insertion_angles),
        cmocka_unit_test(test_refuses),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
