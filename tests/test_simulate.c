/* test_simulate.c: the PBD simulation of Sec. 6.1 tells apart what the paper's video does:
 * a super-stable prism behaves rigidly under a load and a drop, the same prism with a
 * twist that makes it flexible collapses; a fully braced tetrahedron does not move at all;
 * same seed, same numbers. */
#include <math.h>
#include <string.h>

#include "test_util.h"

#include "gen.h"
#include "simulate.h"
#include "structure.h"

/* The 3-prism at its stable twist plus offset_deg. */
static void prism(tg_structure *s, double offset_deg)
{
    tg_error err = {0};
    double tw = tg_gen_prism_stable_twist(3) + offset_deg * M_PI / 180;
    assert_int_equal(tg_gen_prism(s, 3, tw, 1, 1, &err), TG_OK);
}

static tg_simulate_result sim(const tg_structure *s, uint64_t seed)
{
    tg_simulate_options o;
    tg_simulate_options_default(&o);
    o.seed = seed;
    tg_simulate_result r;
    tg_error err = {0};
    assert_int_equal(tg_simulate(s, &o, &r, &err), TG_OK);
    return r;
}

static void test_stable_prism_is_rigid(void **state)
{
    (void)state;
    tg_structure s = {0};
    prism(&s, 0);
    tg_simulate_result r = sim(&s, 1);
    assert_true(r.load.run && r.drop.run);
    assert_true(r.load.peak < 0.005);
    assert_true(r.drop.peak < TG_SIM_RIGID);
    assert_int_equal(r.load.verdict, TG_SIM_RIGID_OK);
    assert_int_equal(r.drop.verdict, TG_SIM_RIGID_OK);
    assert_int_equal(r.drop.slack_cables, 0);
    assert_true(r.rigid);
    tg_structure_free(&s);
}

static void test_flexible_prism_collapses(void **state)
{
    (void)state;
    tg_structure s = {0};
    prism(&s, -30); /* the same members 30 degrees off: a finite motion (check: flexible) */
    tg_simulate_result r = sim(&s, 1);
    assert_int_equal(r.load.verdict, TG_SIM_COLLAPSES);
    assert_int_equal(r.drop.verdict, TG_SIM_COLLAPSES);
    assert_true(r.load.final > TG_SIM_COLLAPSE && r.drop.final > TG_SIM_COLLAPSE);
    assert_true(r.drop.slack_cables > 0);
    assert_false(r.rigid);
    tg_structure_free(&s);
}

/* Every pair of a tetrahedron braced by a strut and a cable (a bar): nothing may change
 * length, the Gauss-Seidel sweeps converge at once, the shape never changes. */
static void test_braced_tetrahedron_does_not_move(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(&s, 4, 6, 6, &err), TG_OK);
    const double v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    memcpy(s.nodes, v, sizeof v);
    int k = 0;
    for (int a = 0; a < 4; a++)
        for (int b = a + 1; b < 4; b++, k++)
            s.struts[k] = s.cables[k] = (tg_pair){a, b};
    tg_simulate_result r = sim(&s, 4);
    assert_true(r.load.peak < 1e-12);
    assert_true(r.drop.peak < 1e-6); /* the contact's friction against the bars: 1.5e-8 */
    assert_true(r.rigid);
    tg_structure_free(&s);
}

static void test_reproducible_and_bad_options(void **state)
{
    (void)state;
    tg_structure s = {0};
    prism(&s, -30);
    tg_simulate_result a = sim(&s, 7), b = sim(&s, 7), c = sim(&s, 8);
    assert_true(a.load.peak == b.load.peak && a.drop.final == b.drop.final);
    assert_true(a.load.peak != c.load.peak);
    tg_simulate_options o;
    tg_simulate_options_default(&o);
    tg_simulate_result r;
    tg_error err = {0};
    o.dt = -1;
    assert_int_equal(tg_simulate(&s, &o, &r, &err), TG_ERR_INVALID);
    tg_simulate_options_default(&o);
    o.damping = 1;
    assert_int_equal(tg_simulate(&s, &o, &r, &err), TG_ERR_INVALID);
    tg_simulate_options_default(&o);
    o.load = NAN;
    assert_int_equal(tg_simulate(&s, &o, &r, &err), TG_ERR_INVALID);
    /* one scenario only */
    tg_simulate_options_default(&o);
    o.scenarios = 2;
    assert_int_equal(tg_simulate(&s, &o, &r, &err), TG_OK);
    assert_false(r.load.run);
    assert_true(r.drop.run);
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stable_prism_is_rigid),
        cmocka_unit_test(test_flexible_prism_collapses),
        cmocka_unit_test(test_braced_tetrahedron_does_not_move),
        cmocka_unit_test(test_reproducible_and_bad_options),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
