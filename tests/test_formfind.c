/* test_formfind.c: form-finding (Sec. 5.3) turns over-braced unstable structures into
 * first-order rigid ones within the tolerance, and refuses what cannot work. */
#include "test_util.h"

#include "formfind.h"
#include "gen.h"
#include "stability.h"
#include "structure.h"

/* s plus the cables extra[0..k-1]. */
static void add_cables(tg_structure *s, const tg_pair *extra, int k)
{
    tg_structure t = {0};
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(&t, s->n_nodes, s->n_struts, s->n_cables + k, &err), TG_OK);
    memcpy(t.nodes, s->nodes, sizeof(double) * 3 * (size_t)s->n_nodes);
    memcpy(t.struts, s->struts, sizeof(tg_pair) * (size_t)s->n_struts);
    memcpy(t.cables, s->cables, sizeof(tg_pair) * (size_t)s->n_cables);
    memcpy(t.cables + s->n_cables, extra, sizeof(tg_pair) * (size_t)k);
    assert_int_equal(tg_structure_validate(&t, NULL, &err), TG_OK);
    tg_structure_free(s);
    *s = t;
}

/* First-order rigid by a fresh LP with an objective unrelated to form-finding's. */
static int rigid(const tg_structure *s, uint64_t seed)
{
    tg_stability r;
    tg_stability_options o = {0};
    o.seed = seed;
    o.first_order_only = 1;
    tg_error err = {0};
    assert_int_equal(tg_stability_check(s, &o, &r, &err), TG_OK);
    int v = r.rigid;
    tg_stability_free(&r);
    return v;
}

/* Recompute delta / Delta of shape against p0 (do not trust the result's numbers). */
static void measure(const tg_structure *p0, const tg_structure *p, double *mean, double *max)
{
    double l = tg_structure_diagonal(p0), sum = 0, mx = 0;
    for (int i = 0; i < p0->n_nodes; i++) {
        double a = 0;
        for (int c = 0; c < 3; c++) {
            double d = p->nodes[3 * i + c] - p0->nodes[3 * i + c];
            a += d * d;
        }
        a = sqrt(a);
        sum += a;
        mx = fmax(mx, a);
    }
    *mean = sum / p0->n_nodes / l;
    *max = mx / l;
}

/* Unstable in, first-order rigid out, within the tolerance, connectivity untouched. */
static void expect_formfinds(const tg_structure *s, uint64_t seed, tg_formfind_result *r)
{
    tg_error err = {0};
    assert_false(rigid(s, 99));
    tg_formfind_options o = {0};
    o.seed = seed;
    assert_int_equal(tg_formfind(s, &o, r, &err), TG_OK);
    if (!r->stable)
        fail_msg("not stable: reason %s after %d iterations, Delta %g",
                 tg_formfind_reason_name(r->reason), r->iterations, r->Delta);
    assert_int_equal(r->reason, TG_FF_STABLE);
    assert_true(r->iterations > 0);
    assert_true(rigid(&r->shape, 12345));
    double dm, dM;
    measure(s, &r->shape, &dm, &dM);
    assert_true(fabs(dm - r->delta) < 1e-12 && fabs(dM - r->Delta) < 1e-12);
    assert_true(dM <= 0.2 && r->Delta_raw <= 0.2);
    assert_true(dm > 0);
    assert_int_equal(r->shape.n_struts, s->n_struts);
    assert_int_equal(r->shape.n_cables, s->n_cables);
    assert_memory_equal(r->shape.struts, s->struts, sizeof(tg_pair) * (size_t)s->n_struts);
    assert_memory_equal(r->shape.cables, s->cables, sizeof(tg_pair) * (size_t)s->n_cables);
    /* The LP kept the centroid (Eq. 4); the affine correction maps it onto P0's. */
    double b0[3], b[3];
    tg_structure_centroid(s, b0);
    tg_structure_centroid(&r->shape, b);
    for (int c = 0; c < 3; c++)
        assert_true(fabs(b[c] - b0[c]) < 1e-9 * tg_structure_diagonal(s));
}

static void test_random_30(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 30, 8, 1, &err), TG_OK);
    tg_formfind_result r;
    expect_formfinds(&s, 1, &r);
    /* Eq. 8 applied and lowering the mean displacement. */
    assert_true(r.affine_applied);
    assert_true(r.delta < r.delta_raw);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static void test_prism_extra_cables(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    /* Twist 120 deg is far from the stable 150 deg; the second diagonals make 15 members,
     * above the 3n - 5 = 13 that first-order rigidity needs. */
    assert_int_equal(tg_gen_prism(&s, 3, 120.0 * M_PI / 180.0, 1, 1, &err), TG_OK);
    tg_pair extra[3] = {{0, 4}, {1, 5}, {2, 3}};
    add_cables(&s, extra, 3);
    tg_formfind_result r;
    expect_formfinds(&s, 3, &r);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static void test_icosahedron_extra_cables(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    /* gap 0.3 instead of the equilibrium 0.5 has no self-stress at all; 3 diagonals make
     * 33 members (3n - 5 = 31). */
    assert_int_equal(tg_gen_icosahedron(&s, 1.0, 0.3, &err), TG_OK);
    tg_pair extra[3] = {{0, 6}, {0, 7}, {0, 9}};
    add_cables(&s, extra, 3);
    tg_formfind_result r;
    expect_formfinds(&s, 5, &r);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static void test_stable_input_untouched(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_icosahedron(&s, 1.0, 0.3, &err), TG_OK);
    /* The short cables between the ends of parallel struts make it rigid as it stands. */
    tg_pair extra[4] = {{0, 2}, {1, 3}, {4, 6}, {5, 7}};
    add_cables(&s, extra, 4);
    tg_gen_perturb(&s, 1e-3, 4); /* full-mantissa coordinates */
    assert_true(rigid(&s, 7));
    tg_formfind_result r;
    tg_formfind_options o = {0};
    o.seed = 2;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(r.iterations, 0);
    assert_false(r.affine_applied);
    assert_memory_equal(r.shape.nodes, s.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    assert_true(r.delta == 0 && r.Delta == 0);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
    /* A shape form-finding produced is a fixed point (with another seed). */
    assert_int_equal(tg_gen_random(&s, 30, 8, 2, &err), TG_OK);
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_true(r.stable && r.iterations > 0);
    tg_formfind_result q;
    o.seed = 77;
    assert_int_equal(tg_formfind(&r.shape, &o, &q, &err), TG_OK);
    assert_true(q.stable);
    assert_int_equal(q.iterations, 0);
    assert_memory_equal(q.shape.nodes, r.shape.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    tg_formfind_result_free(&q);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static void test_tolerance_too_small(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 30, 8, 1, &err), TG_OK);
    tg_formfind_result r;
    tg_formfind_options o = {0};
    o.seed = 1;
    o.tolerance = 0.01; /* the 30-node case needs about 0.09 */
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_int_equal(r.reason, TG_FF_TOLERANCE);
    /* It went as far as the tolerance allows: one more step (0.002) would exceed it. */
    assert_true(r.Delta_raw <= 0.01 && r.Delta_raw > 0.01 - 2 * 0.002);
    assert_true(r.iterations >= 4);
    assert_true(r.lp_value_last > 1e-5);
    assert_false(rigid(&r.shape, 3));
    tg_formfind_result_free(&r);
    /* max_iterations stops earlier with its own reason */
    o.tolerance = 0.2;
    o.max_iterations = 3;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_int_equal(r.reason, TG_FF_MAX_ITERATIONS);
    assert_int_equal(r.iterations, 3);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
    /* the default bound: steps too small ever to reach rigidity or the tolerance (as a flex
     * that turns back and forth) stop at TG_FORMFIND_ITERATION_CAP, not never */
    assert_int_equal(tg_gen_random(&s, 12, 8, 1, &err), TG_OK);
    o.max_iterations = 0;
    o.step = 1e-9;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_int_equal(r.reason, TG_FF_MAX_ITERATIONS);
    assert_int_equal(r.iterations, TG_FORMFIND_ITERATION_CAP);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static void test_seeds(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 30, 8, 2, &err), TG_OK);
    tg_formfind_result a, b, c;
    tg_formfind_options o = {0};
    o.seed = 11;
    assert_int_equal(tg_formfind(&s, &o, &a, &err), TG_OK);
    assert_int_equal(tg_formfind(&s, &o, &b, &err), TG_OK);
    o.seed = 12;
    assert_int_equal(tg_formfind(&s, &o, &c, &err), TG_OK);
    assert_true(a.stable && b.stable && c.stable);
    assert_int_equal(a.iterations, b.iterations);
    assert_int_equal(a.lp_solves, b.lp_solves);
    size_t sz = sizeof(double) * 3 * (size_t)s.n_nodes;
    assert_memory_equal(a.shape.nodes, b.shape.nodes, sz);
    assert_memory_not_equal(a.shape.nodes, c.shape.nodes, sz);
    assert_true(rigid(&a.shape, 5) && rigid(&c.shape, 5));
    /* Rebuilding the LP each iteration is a speed choice, not a different answer: the
     * verdict is the same (the path may differ by LP vertex choice). */
    o.rebuild_lp = 1;
    tg_formfind_result d;
    assert_int_equal(tg_formfind(&s, &o, &d, &err), TG_OK);
    assert_true(d.stable && rigid(&d.shape, 5));
    tg_formfind_result_free(&a);
    tg_formfind_result_free(&b);
    tg_formfind_result_free(&c);
    tg_formfind_result_free(&d);
    tg_structure_free(&s);
}

static void test_affine_never_increases_delta(void **state)
{
    (void)state;
    tg_error err = {0};
    /* Random strut matchings do not always form-find within 0.2 (7 of seeds 1..10 at 20
     * nodes do); these three do. */
    const uint64_t seeds[3] = {3, 4, 8};
    for (int t = 0; t < 3; t++) {
        uint64_t seed = seeds[t];
        tg_structure s = {0};
        assert_int_equal(tg_gen_random(&s, 20, 8, seed, &err), TG_OK);
        tg_formfind_result a, b;
        tg_formfind_options o = {0};
        o.seed = seed;
        assert_int_equal(tg_formfind(&s, &o, &a, &err), TG_OK);
        o.no_affine = 1;
        assert_int_equal(tg_formfind(&s, &o, &b, &err), TG_OK);
        assert_true(a.stable && b.stable);
        assert_false(b.affine_applied);
        /* same path, so the uncorrected shapes agree bit for bit */
        assert_memory_equal(&a.delta_raw, &b.delta, sizeof(double));
        double da, Da, db, Db;
        measure(&s, &a.shape, &da, &Da);
        measure(&s, &b.shape, &db, &Db);
        assert_true(da <= db);
        if (a.affine_applied) assert_true(rigid(&a.shape, 77));
        tg_formfind_result_free(&a);
        tg_formfind_result_free(&b);
        tg_structure_free(&s);
    }
}

static void test_count_check(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    /* The classic prism: 3 struts + 9 cables = 12 = 3n - 6, unstable at this twist. */
    assert_int_equal(tg_gen_prism(&s, 3, 2.0, 1, 1, &err), TG_OK);
    tg_formfind_result r;
    assert_int_equal(tg_formfind(&s, NULL, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_int_equal(r.reason, TG_FF_TOO_FEW_MEMBERS);
    assert_int_equal(r.lp_solves, 0);
    assert_int_equal(r.iterations, 0);
    assert_int_equal(r.n_members, 12);
    assert_int_equal(r.min_members, 13);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
    /* Enough members in total, but node 0 of a random structure stripped to 3. */
    assert_int_equal(tg_gen_random(&s, 20, 8, 9, &err), TG_OK);
    int deg = 0, w = 0;
    for (int k = 0; k < s.n_struts; k++)
        deg += s.struts[k].a == 0 || s.struts[k].b == 0;
    for (int k = 0; k < s.n_cables; k++) {
        int touches = s.cables[k].a == 0 || s.cables[k].b == 0;
        if (touches && deg >= 3) continue;
        deg += touches;
        s.cables[w++] = s.cables[k];
    }
    s.n_cables = w;
    assert_int_equal(deg, 3);
    assert_int_equal(tg_formfind(&s, NULL, &r, &err), TG_OK);
    assert_int_equal(r.reason, TG_FF_LOW_DEGREE);
    assert_int_equal(r.low_degree_node, 0);
    assert_int_equal(r.low_degree, 3);
    assert_int_equal(r.lp_solves, 0);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static void test_bad_options_and_interrupt(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 20, 8, 1, &err), TG_OK);
    tg_formfind_result r;
    tg_formfind_options o = {0};
    o.step = -1;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "step"));
    o.step = 0;
    o.samples = -2;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "samples"));
    o.samples = 0;
    tg_interrupt_flag flag = 1;
    o.interrupt = &flag;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_ERR_INTERRUPTED);
    assert_null(r.shape.nodes);
    tg_structure_free(&s);
}

/* Step 2's kept objectives (formfind.h): each keeps its simplex basis from step to step, so
 * the LP needs far fewer simplex iterations than with fresh objectives every step (a count,
 * deterministic; measured on this 60-node structure: 6210 against 22487), and the shape is
 * as good: stable, its delta within 10 % of the fresh run's (0.0206 against 0.0200). The
 * fresh run takes the same steps as one that rebuilds the LP every step (no basis kept at
 * all): the same iterations and delta to 1e-9. */
static void test_kept_objectives(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 60, 8, 2, &err), TG_OK);
    tg_formfind_options o = {0};
    o.seed = 2;
    tg_formfind_result kept, fresh, rebuilt;
    assert_int_equal(tg_formfind(&s, &o, &fresh, &err), TG_OK);
    o.keep_objectives = 1;
    assert_int_equal(tg_formfind(&s, &o, &kept, &err), TG_OK);
    o.keep_objectives = 0;
    o.rebuild_lp = 1;
    assert_int_equal(tg_formfind(&s, &o, &rebuilt, &err), TG_OK);
    assert_true(kept.stable && fresh.stable && rebuilt.stable);
    assert_true(rigid(&kept.shape, 7));
    assert_true(kept.lp_iterations > 0 && fresh.lp_iterations > 0);
    assert_true(2 * kept.lp_iterations < fresh.lp_iterations);
    assert_true(fresh.lp_iterations < rebuilt.lp_iterations);
    assert_true(kept.delta <= 1.1 * fresh.delta);
    assert_true(kept.Delta <= 0.2);
    assert_int_equal(fresh.iterations, rebuilt.iterations);
    assert_true(fabs(fresh.delta - rebuilt.delta) < 1e-9);
    tg_formfind_result_free(&kept);
    tg_formfind_result_free(&fresh);
    tg_formfind_result_free(&rebuilt);
    tg_structure_free(&s);
}

/* The two lanes (formfind.h): the second lane on its helper thread (the default) or on the
 * calling thread (threads = 1) solves the same LPs from the same bases, so the shapes agree
 * to the last bit and so do the pivot counts (the lanes against no second lane at all:
 * test_kept_objectives, the fresh run against the rebuilt one). */
static void test_two_lanes(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 30, 8, 2, &err), TG_OK);
    tg_formfind_options o = {0};
    o.seed = 3;
    tg_formfind_result two, one;
    assert_int_equal(tg_formfind(&s, &o, &two, &err), TG_OK);
    o.threads = 1;
    assert_int_equal(tg_formfind(&s, &o, &one, &err), TG_OK);
    assert_true(two.stable && one.stable && two.iterations > 2);
    assert_int_equal(two.iterations, one.iterations);
    assert_int_equal(two.lp_solves, one.lp_solves);
    assert_true(two.lp_iterations == one.lp_iterations);
    assert_memory_equal(two.shape.nodes, one.shape.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    assert_true(rigid(&two.shape, 11));
    tg_formfind_result_free(&two);
    tg_formfind_result_free(&one);
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_30),
        cmocka_unit_test(test_kept_objectives),
        cmocka_unit_test(test_two_lanes),
        cmocka_unit_test(test_prism_extra_cables),
        cmocka_unit_test(test_icosahedron_extra_cables),
        cmocka_unit_test(test_stable_input_untouched),
        cmocka_unit_test(test_tolerance_too_small),
        cmocka_unit_test(test_seeds),
        cmocka_unit_test(test_affine_never_increases_delta),
        cmocka_unit_test(test_count_check),
        cmocka_unit_test(test_bad_options_and_interrupt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
