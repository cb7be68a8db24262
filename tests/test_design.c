/* test_design.c: the whole pipeline as a library call (design.h): its input preparation
 * and seed fallback, which the CLI only sets up. The stages themselves have their own tests;
 * the pipeline's end-to-end runs are tests/e2e/design.sh. */
#include "test_util.h"
#include "test_struts.h"

#include "design.h"
#include "tg_json.h"
#include "tg_tol.h"

/* tests/data/thin_arch320.off (tools/gen_examples.py thin-arch): at 16 seeds no strut choice
 * stays inside the thin arch (connect's cutting planes cut 6 seeds off); at 4/3 as many
 * (22) one does. */
static void read_thin(tg_mesh *m)
{
    tg_error err = {0};
    assert_int_equal(tg_mesh_read(m, "tests/data/thin_arch320.off", TG_MESH_AUTO, NULL, &err),
                     TG_OK);
    assert_int_equal(m->n_verts, 320);
}

/* Two designs with the same nodes (to the bit), struts and cables. */
static void assert_same_design(const tg_design_result *a, const tg_design_result *b)
{
    assert_int_equal(a->structure.n_nodes, b->structure.n_nodes);
    assert_int_equal(a->structure.n_struts, b->structure.n_struts);
    assert_int_equal(a->structure.n_cables, b->structure.n_cables);
    assert_memory_equal(a->structure.struts, b->structure.struts,
                        sizeof(tg_pair) * (size_t)b->structure.n_struts);
    assert_memory_equal(a->structure.cables, b->structure.cables,
                        sizeof(tg_pair) * (size_t)b->structure.n_cables);
    assert_memory_equal(a->structure.nodes, b->structure.nodes,
                        sizeof(double) * 3 * (size_t)b->structure.n_nodes);
}

/* The summary's seconds: the kept try's stages, the repair and decimation of every try, and
 * the tries a fallback set aside are parts of the total, none counted twice. */
static void assert_seconds_add_up(const tg_design_result *r)
{
    double parts = r->seconds_prepare + r->seconds_connect + r->seconds_formfind +
                   r->seconds_revise + r->seconds_constrain + r->seconds_simplify +
                   r->seconds_balance + r->seconds_check + r->seconds_set_aside;
    assert_true(r->seconds_set_aside >= 0);
    assert_true(parts <= r->seconds_total + 1e-9);
}

static void test_seed_fallback(void **state)
{
    (void)state;
    tg_mesh m = {0};
    read_thin(&m);
    tg_design_options o;
    tg_design_options_default(&o);
    o.balance = 0; /* balancing (test_balance_fallback) is not what this tests */
    o.prepare.seeds = 16;
    tg_design_result r;
    tg_error err = {0};
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(r.seed_tries, 1);
    assert_int_equal(r.seeds_requested, 16);
    assert_int_equal(r.seeds_used, 22);
    assert_int_equal(r.seeds, 22);
    assert_int_equal(r.structure.n_nodes, 22);
    assert_int_equal(r.prepare.decimated_from, 320);
    assert_non_null(strstr(r.seed_fallback_why, "no admissible struts with 16 seeds"));
    assert_int_equal(m.n_verts, 320); /* the caller's mesh is not touched */
    /* the 16-seed try's connect is not in the stages (they are the 22-seed try's) */
    assert_true(r.seconds_set_aside > 0);
    assert_seconds_add_up(&r);
    /* the same design from 22 seeds asked for at once */
    tg_design_result r22;
    o.prepare.seeds = 22;
    assert_int_equal(tg_design(&m, &o, &r22, &err), TG_OK);
    assert_true(r22.stable);
    assert_int_equal(r22.seed_tries, 0);
    assert_int_equal(r22.seed_fallback_why[0], 0);
    assert_same_design(&r22, &r);
    if (!r22.cone_fallback) assert_true(r22.seconds_set_aside == 0);
    assert_seconds_add_up(&r22);
    tg_design_result_free(&r22);
    tg_design_result_free(&r);
    /* without the fallback: connect's verdict stands (an answer, not a failure) */
    o.prepare.seeds = 16;
    o.no_seed_fallback = 1;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_string_equal(r.failed_stage, "connect");
    assert_int_equal(r.seed_tries, 0);
    assert_int_equal(r.seeds_used, 16);
    tg_design_result_free(&r);
    /* node groups name vertices of the decimated mesh: no fallback either */
    o.no_seed_fallback = 0;
    int start[2] = {0, 4}, nodes[4] = {0, 1, 2, 3};
    o.constraints.planar = (tg_node_groups){1, start, nodes};
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_int_equal(r.seed_tries, 0);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
}

/* tests/data/tri_tube42.off (tools/gen_examples.py tri-tube): a triangular tube along an
 * arch, 14 rings of 3. At its full count the tips of its end triangles see each other only
 * along hull edges (connect's stage 1); it cannot get more seeds, so the fallback goes to
 * fewer: at 30 (3/4) the decimated tube designs. */
static void test_seed_fallback_fewer(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(tg_mesh_read(&m, "tests/data/tri_tube42.off", TG_MESH_AUTO, NULL, &err),
                     TG_OK);
    assert_int_equal(m.n_verts, 42);
    tg_design_options o;
    tg_design_options_default(&o);
    o.balance = 0; /* balancing (test_balance_fallback) is not what this tests */
    tg_design_result r;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(r.seed_tries, 1);
    assert_int_equal(r.seed_fallback_fewer, 1);
    assert_int_equal(r.seeds_requested, 0); /* every vertex */
    assert_int_equal(r.seeds_used, 30);
    assert_int_equal(r.structure.n_nodes, 30);
    assert_int_equal(r.prepare.decimated_from, 42);
    assert_non_null(strstr(r.seed_fallback_why, "no admissible struts with 42 seeds"));
    assert_non_null(strstr(r.seed_fallback_why, "convex-hull edge"));
    assert_true(r.seconds_set_aside > 0);
    assert_seconds_add_up(&r);
    char *meta = tg_design_meta_json(&r, &o);
    assert_non_null(meta);
    cJSON *mj = cJSON_Parse(meta);
    const cJSON *sf = cJSON_GetObjectItem(mj, "seed_fallback");
    assert_string_equal(cJSON_GetStringValue(cJSON_GetObjectItem(sf, "direction")), "fewer");
    assert_int_equal(cJSON_GetNumberValue(cJSON_GetObjectItem(sf, "used")), 30);
    cJSON_Delete(mj);
    free(meta);
    /* the same design from 30 seeds asked for at once */
    tg_design_result r30;
    o.prepare.seeds = 30;
    assert_int_equal(tg_design(&m, &o, &r30, &err), TG_OK);
    assert_true(r30.stable);
    assert_int_equal(r30.seed_tries, 0);
    assert_same_design(&r30, &r);
    tg_design_result_free(&r30);
    tg_design_result_free(&r);
    /* without the fallback the full count's verdict stands */
    o.prepare.seeds = 0;
    o.no_seed_fallback = 1;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_string_equal(r.failed_stage, "connect");
    assert_int_equal(r.connect.infeasible_stage, 1);
    assert_int_equal(r.seed_tries, 0);
    assert_int_equal(r.seeds, 42);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
}

/* The input is repaired first: the cube without its top designs as the closed cube (the
 * repair adds no vertex), and a broken mesh with repair off and a seed target is bad input. */
static void test_prepare_in_design(void **state)
{
    (void)state;
    const char *open_box = "OFF\n8 10 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n"
                           "0 1 1\n3 0 2 1\n3 0 3 2\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n"
                           "3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(
        tg_mesh_parse(&m, open_box, strlen(open_box), TG_MESH_OFF, "open box", NULL, &err), TG_OK);
    tg_design_options o;
    tg_design_options_default(&o);
    o.balance = 0; /* balancing (test_balance_fallback) is not what this tests */
    o.no_simplify = 1;
    tg_design_result r;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_int_equal(r.prepare.repaired, 1);
    assert_int_equal(r.prepare.repair.holes_filled, 1);
    assert_int_equal(r.prepare.decimated_from, 0);
    assert_int_equal(r.seeds, 8);
    tg_design_result_free(&r);
    o.prepare.no_repair = 1;
    o.prepare.seeds = 6;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "needs a closed"));
    tg_mesh_free(&m);
}

typedef struct lines {
    int iterations, simplify, last_left, verifying, balance;
} lines;

static void count_lines(void *ctx, const char *stage, const char *msg)
{
    lines *l = ctx;
    if (!strcmp(stage, "formfind") && !strncmp(msg, "iteration ", 10)) l->iterations++;
    if (!strcmp(stage, "balance") && !strncmp(msg, "iteration ", 10)) l->balance++;
    if (!strcmp(stage, "simplify") && !strncmp(msg, "verifying the result", 20)) l->verifying++;
    const char *t = strstr(msg, " indispensable, ");
    if (!strcmp(stage, "simplify") && t) {
        l->simplify++;
        l->last_left = atoi(t + strlen(" indispensable, "));
    }
}

/* A long stage's own progress reaches design's display at most once a progress_seconds:
 * with a tiny interval every form-finding test and every simplification verdict is a line,
 * with a long one none is (the stage lines stay). */
static void test_progress(void **state)
{
    (void)state;
    tg_mesh m = {0};
    read_thin(&m);
    tg_design_options o;
    tg_design_options_default(&o);
    o.balance = 0; /* balancing (test_balance_fallback) is not what this tests */
    o.prepare.seeds = 22;
    lines l = {0};
    o.progress = count_lines;
    o.progress_ctx = &l;
    o.progress_seconds = 1e-12;
    tg_design_result r;
    tg_error err = {0};
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(r.revisions, 0);
    assert_true(r.formfind_iterations > 0);
    /* one line per test of P_0 .. P_iterations */
    assert_int_equal(l.iterations, r.formfind_iterations + 1);
    assert_true(l.simplify >= 2);
    assert_int_equal(l.last_left, 0);
    assert_int_equal(l.verifying, 1); /* said whatever the interval */
    int n_cables = r.structure.n_cables;
    tg_design_result_free(&r);
    lines quiet = {0};
    o.progress_ctx = &quiet;
    o.progress_seconds = 1e6;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_int_equal(quiet.iterations, 0);
    assert_int_equal(quiet.simplify, 0);
    assert_int_equal(quiet.verifying, 1);
    assert_int_equal(quiet.balance, 0);
    assert_int_equal(r.structure.n_cables, n_cables); /* progress changes nothing else */
    tg_design_result_free(&r);
    /* balancing's iterations too (minutes at 240 seeds): one line each at a tiny interval */
    lines bal = {0};
    o.balance = 1;
    o.progress_ctx = &bal;
    o.progress_seconds = 1e-12;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_true(bal.balance >= 1);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
}

/* tests/data/thin3x2.off (tools/gen_examples.py thin-slab): a slab 0.01 thick whose seeds
 * face each other across it, so the default distance (diagonal / 100 = 0.0256) makes the
 * strut ILP infeasible and the distance fallback pushes the struts apart. The plain rounds
 * stall there (form-finding gives the gap back: what the tree did before the overshoot
 * existed, found on CGAL's blade.off and fold.off and on 45 of 59 such slabs); the
 * overshoot rounds after the stall meet it with a rigid shape. */
static void test_distance_overshoot(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(tg_mesh_read(&m, "tests/data/thin3x2.off", TG_MESH_AUTO, NULL, &err), TG_OK);
    tg_design_options o;
    tg_design_options_default(&o);
    o.balance = 0; /* balancing (test_balance_fallback) is not what this tests */
    tg_design_result r;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_true(r.distance_fallback);
    assert_true(r.constrained);
    assert_true(r.constrain.satisfied && r.constrain.stable);
    int from = r.constrain.overshoot_round;
    assert_true(from > TG_CONSTRAIN_STALL_ROUNDS && from <= r.constrain.rounds);
    const tg_structure *s = &r.structure;
    double dmin = INFINITY, D = r.fallback_distance;
    for (int k = 0; k < s->n_struts; k++)
        for (int l = k + 1; l < s->n_struts; l++) {
            const double *n = s->nodes;
            dmin = fmin(dmin, tg_segment_distance(n + 3 * s->struts[k].a, n + 3 * s->struts[k].b,
                                                  n + 3 * s->struts[l].a, n + 3 * s->struts[l].b));
        }
    assert_true(D > 0.02 && dmin >= D - TG_TOL_CONSTRAINT * tg_structure_diagonal(s));
    tg_design_result_free(&r);
    /* the plain rounds alone: stalled, no design */
    o.constrain.max_rounds = from - 1;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_string_equal(r.failed_stage, "constrain");
    assert_false(r.constrain.satisfied);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
}

/* The balance fallback (design.h) on the shipped hypercube (24 seeds): the paper's
 * simplification leaves 55 cables whose one self-stress balancing raises to 2.9 % of the
 * largest only (its local steps stall), under the 5 % target; the stress route (the
 * form-found shape balanced, simplified keeping a certified stress at 1e-3, balanced
 * again) reaches more, and is kept: rigid, simplified by criterion stress, its ratio the
 * one check computes. With a target of 2 % the first balancing meets it: no fallback. */
/* The summary's prestress advice: balancing only where it can start (a ratio of 0 means no
 * self-stress with every cable in tension, which balance refuses) and has not run. */
static void test_prestress_advice(void **state)
{
    (void)state;
    tg_design_result r;
    memset(&r, 0, sizeof r);
    r.checked = 1;
    r.tension_ratio = 0.0;
    const char *a = tg_design_prestress_advice(&r);
    assert_non_null(a);
    assert_non_null(strstr(a, "cannot start"));
    assert_null(strstr(a, "raises"));
    r.tension_ratio = 0.5 * TG_TOL_LOW_TENSION;
    a = tg_design_prestress_advice(&r);
    assert_non_null(a);
    assert_non_null(strstr(a, "--no-balance, or `tensegrity balance`) raises it"));
    snprintf(r.balance_skipped, sizeof r.balance_skipped, "the constraints broke");
    a = tg_design_prestress_advice(&r);
    assert_non_null(a);
    assert_non_null(strstr(a, "not kept"));
    assert_null(strstr(a, "raises"));
    r.balance_skipped[0] = 0;
    r.balanced = 1;
    a = tg_design_prestress_advice(&r);
    assert_non_null(a);
    assert_null(strstr(a, "balanc"));
    r.balanced = 0;
    r.tension_ratio = TG_TOL_LOW_TENSION;
    assert_null(tg_design_prestress_advice(&r));
    r.tension_ratio = NAN;
    assert_null(tg_design_prestress_advice(&r));
    r.tension_ratio = 0.0;
    r.checked = 0;
    assert_null(tg_design_prestress_advice(&r));
}

static void test_balance_fallback(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(tg_mesh_read(&m, "examples/hypercube.off", TG_MESH_AUTO, NULL, &err), TG_OK);
    tg_design_options o;
    tg_design_options_default(&o);
    assert_int_equal(o.balance, 1); /* design balances by default (design.h) */
    tg_design_result r;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(r.cls, TG_CLASS_RIGID);
    assert_int_equal(r.balance_fallback, 2);
    assert_true(r.fallback_rigid_ratio < TG_BALANCE_TARGET);
    assert_true(r.ratio_after > r.fallback_rigid_ratio);
    assert_true(r.ratio_after == r.fallback_ratio);
    assert_true(r.prebalanced && r.pre_ratio_after > r.pre_ratio_before);
    assert_true(r.fallback_min_tension_ratio == TG_DESIGN_FALLBACK_STRESS_RATIO);
    char *meta = tg_structure_meta_get(&r.structure, "simplify");
    assert_non_null(meta);
    assert_non_null(strstr(meta, "\"stress\""));
    free(meta);
    tg_stability chk;
    tg_stability_options ko = {0};
    ko.seed = o.seed;
    assert_int_equal(tg_stability_check(&r.structure, &ko, &chk, &err), TG_OK);
    assert_true(chk.rigid);
    assert_true(fabs(chk.tension_ratio - r.ratio_after) < 1e-6);
    double kept = r.ratio_after;
    tg_stability_free(&chk);
    tg_design_result_free(&r);
    /* without the fallback: the paper's simplification, balanced, under the target */
    o.no_balance_fallback = 1;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_int_equal(r.balance_fallback, 0);
    assert_true(r.ratio_after < TG_BALANCE_TARGET && r.ratio_after < kept);
    double rigid_route = r.ratio_after;
    tg_design_result_free(&r);
    /* a target the first balancing meets: no fallback, the same design */
    o.no_balance_fallback = 0;
    o.balance_options.target = 0.5 * rigid_route;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_int_equal(r.balance_fallback, 0);
    assert_true(r.ratio_after >= o.balance_options.target);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
}

/* Under a strut distance constraint alone (--keep-strut-distance) the balance fallback runs
 * too, since balancing keeps that distance itself: the hypercube's paper route balances to
 * 2.5 %, the stress route to 6.4 % (measured), and the result still meets the distance to
 * the constraint tolerance. A planar constraint, which balancing does not know, still
 * keeps the fallback out. */
static void test_balance_fallback_strut_distance(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(tg_mesh_read(&m, "examples/hypercube.off", TG_MESH_AUTO, NULL, &err), TG_OK);
    tg_design_options o;
    tg_design_options_default(&o);
    o.keep_strut_distance = 1;
    tg_design_result r;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_true(r.constrained && r.constrain_distance > 0);
    assert_int_equal(r.balance_fallback, 2);
    assert_true(r.fallback_rigid_ratio < TG_BALANCE_TARGET);
    assert_true(r.ratio_after > TG_BALANCE_TARGET);
    double D = r.constrain_distance, l = tg_structure_diagonal(&r.structure);
    assert_true(tu_closest_struts(&r.structure) >= D - 1.1 * TG_TOL_CONSTRAINT * l);
    /* the result's closest pair, as the test measures it, and the pair it names */
    assert_true(r.closest_struts == tu_closest_struts(&r.structure));
    tg_pair a = r.structure.struts[r.closest_a], b = r.structure.struts[r.closest_b];
    assert_true(r.closest_a < r.closest_b && !tg_pair_shares_node(a, b));
    assert_true(tg_segment_distance(r.structure.nodes + 3 * a.a, r.structure.nodes + 3 * a.b,
                                    r.structure.nodes + 3 * b.a,
                                    r.structure.nodes + 3 * b.b) == r.closest_struts);
    char *dm = tg_design_meta_json(&r, &o);
    assert_non_null(dm);
    assert_non_null(strstr(dm, "\"closest_struts\""));
    free(dm);
    assert_true(r.balance_strut_distance >= D - TG_TOL_CONSTRAINT * l);
    assert_int_equal(r.balance_distance_under, 0);
    tg_design_result_free(&r);
    /* and with one face planar (its 4 vertices at x = -1.207): no fallback */
    int g[4] = {0, 1, 3, 2}, start[2] = {0, 4};
    o.constraints.planar.n_groups = 1;
    o.constraints.planar.start = start;
    o.constraints.planar.nodes = g;
    assert_int_equal(tg_design(&m, &o, &r, &err), TG_OK);
    assert_true(r.constrained);
    assert_int_equal(r.balance_fallback, 0);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_seed_fallback),
        cmocka_unit_test(test_seed_fallback_fewer),
        cmocka_unit_test(test_prepare_in_design),
        cmocka_unit_test(test_progress),
        cmocka_unit_test(test_distance_overshoot),
        cmocka_unit_test(test_balance_fallback),
        cmocka_unit_test(test_balance_fallback_strut_distance),
        cmocka_unit_test(test_prestress_advice),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
