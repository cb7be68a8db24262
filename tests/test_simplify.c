/* test_simplify.c: simplification (Sec. 5.5) keeps the structure first-order rigid, leaves
 * no redundant cable, touches nothing else, and its speed-ups agree with the plain test. */
#include "test_util.h"

#include "formfind.h"
#include "gen.h"
#include "simplify.h"
#include "stability.h"
#include "structure.h"
#include "tg_tol.h"

/* First-order rigid by a fresh LP: the two objectives of Sec. 5.2 for three seeds (any
 * flex is found by each pair with probability 1). Independent of simplify.c. */
static int rigid(const tg_structure *s)
{
    tg_flex_lp *f = NULL;
    tg_error err = {0};
    assert_int_equal(tg_flex_lp_new(&f, s, &err), TG_OK);
    int n3 = 3 * s->n_nodes, flex = 0;
    double *g = malloc(sizeof(double) * (size_t)n3);
    uint64_t seed = 4242;
    for (int t = 0; t < 3 && !flex; t++) {
        tg_random_objective(&seed, n3, g);
        for (int sign = 0; sign < 2; sign++) {
            double v;
            tg_status st = tg_flex_lp_maximise_retry(f, g, 0, &v, NULL, NULL, NULL, &err);
            if (st) fail_msg("LP failed: %s", err.msg);
            flex |= v > 1e-5;
            for (int k = 0; k < n3; k++)
                g[k] = -g[k];
        }
    }
    free(g);
    tg_flex_lp_free(f);
    return !flex;
}

/* s without cable j. */
static void without(const tg_structure *s, int j, tg_structure *t)
{
    tg_error err = {0};
    assert_int_equal(tg_structure_copy(t, s, &err), TG_OK);
    memmove(t->cables + j, t->cables + j + 1, sizeof(tg_pair) * (size_t)(s->n_cables - j - 1));
    t->n_cables--;
}

/* A stable, over-braced input: a random kNN structure after form-finding. */
static void stable_input(tg_structure *out, int n, uint64_t seed)
{
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, n, 8, seed, &err), TG_OK);
    tg_formfind_result r;
    tg_formfind_options o = {0};
    o.seed = seed;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(tg_structure_copy(out, &r.shape, &err), TG_OK);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

/* Stable, minimal, and only cables removed (nodes and struts bit for bit, order kept). */
static void expect_good(const tg_structure *in, const tg_simplify_result *r)
{
    const tg_structure *t = &r->shape;
    assert_int_equal(t->n_nodes, in->n_nodes);
    assert_memory_equal(t->nodes, in->nodes, sizeof(double) * 3 * (size_t)in->n_nodes);
    assert_int_equal(t->n_struts, in->n_struts);
    assert_memory_equal(t->struts, in->struts, sizeof(tg_pair) * (size_t)in->n_struts);
    assert_int_equal(t->n_cables, r->cables_after);
    assert_int_equal(in->n_cables, r->cables_before);
    assert_true(t->n_cables < in->n_cables);
    int q = 0;
    for (int j = 0; j < in->n_cables && q < t->n_cables; j++)
        if (in->cables[j].a == t->cables[q].a && in->cables[j].b == t->cables[q].b) q++;
    assert_int_equal(q, t->n_cables); /* a subsequence of the input's cables */
    assert_true(rigid(t));
    for (int j = 0; j < t->n_cables; j++) {
        tg_structure u = {0};
        without(t, j, &u);
        if (rigid(&u))
            fail_msg("cable %d (%d, %d) is redundant in the result", j, t->cables[j].a,
                     t->cables[j].b);
        tg_structure_free(&u);
    }
}

/* The stress certificate on a batch (simplify.h): the cube with its four body diagonals as
 * struts (they meet at the centre: a degenerate shape, rigid with every edge and face
 * diagonal as cables). Certified as one, two batches took out 12 cables, leaving 16
 * members against the 3n - 5 = 19 rigidity needs: a strictly proper stress of what is left
 * says nothing about the rank on the way there. The final verification then had to put 6
 * back, and the result kept cables that were redundant once those were back. Certified
 * one cable at a time, every removal holds and the result is minimal. */
static void cube_diagonals(tg_structure *s)
{
    static const double nodes[24] = {-1, -1, 1,  -1, 1, 1,  1, 1, 1,  1, -1, 1,
                                     -1, -1, -1, -1, 1, -1, 1, 1, -1, 1, -1, -1};
    static const int struts[8] = {0, 6, 1, 7, 2, 4, 3, 5};
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(s, 8, 4, 24, &err), TG_OK);
    memcpy(s->nodes, nodes, sizeof nodes);
    for (int k = 0; k < 4; k++)
        s->struts[k] = (tg_pair){struts[2 * k], struts[2 * k + 1]};
    int q = 0;
    for (int a = 0; a < 8; a++)
        for (int b = a + 1; b < 8; b++) {
            int strut = 0;
            for (int k = 0; k < 4; k++)
                strut |= (s->struts[k].a == a && s->struts[k].b == b);
            if (!strut) s->cables[q++] = (tg_pair){a, b};
        }
    assert_int_equal(q, 24);
}

static void test_stress_batch_certified(void **state)
{
    (void)state;
    tg_structure s = {0};
    cube_diagonals(&s);
    assert_true(rigid(&s));
    tg_simplify_options o = {0};
    o.seed = 1;
    tg_simplify_result r;
    tg_error err = {0};
    assert_int_equal(tg_simplify(&s, &o, &r, &err), TG_OK);
    assert_true(r.stress_certified > 0);
    assert_int_equal(r.restored, 0);
    assert_true(r.cables_after + 4 >= 3 * 8 - 5);
    expect_good(&s, &r);
    tg_simplify_result r2;
    assert_int_equal(tg_simplify(&s, &o, &r2, &err), TG_OK);
    assert_int_equal(r2.shape.n_cables, r.shape.n_cables);
    assert_memory_equal(r2.shape.cables, r.shape.cables,
                        sizeof(tg_pair) * (size_t)r.shape.n_cables);
    tg_simplify_result_free(&r2);
    tg_simplify_result_free(&r);
    tg_structure_free(&s);
}

static void test_batch_and_plain(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 30, 2);
    tg_error err = {0};
    tg_simplify_result a, b;
    tg_simplify_options o = {0};
    o.seed = 3;
    o.no_stress = 1; /* the LP's batches and witnesses (the certificate's: next test) */
    o.no_dual = 1;   /* with the dual test on, no batch goes to the LPs (simplify.h) */
    assert_int_equal(tg_simplify(&s, &o, &a, &err), TG_OK);
    expect_good(&s, &a);
    assert_true(a.batch_tests > 0);
    /* A minimally rigid result is where GLPK used to call d = 0 infeasible (tg_tol.h):
     * the check must answer for every objective, and answer "rigid". */
    for (uint64_t seed = 1; seed <= 8; seed++) {
        tg_stability c;
        tg_stability_options so = {0};
        so.seed = seed;
        so.first_order_only = 1;
        if (tg_stability_check(&a.shape, &so, &c, &err))
            fail_msg("check seed %d: %s", (int)seed, err.msg);
        assert_true(c.rigid);
        tg_stability_free(&c);
    }
    o.no_batch = 1;
    assert_int_equal(tg_simplify(&s, &o, &b, &err), TG_OK);
    expect_good(&s, &b);
    assert_int_equal(b.batch_tests, 0);
    assert_int_equal(b.indispensable_witness, 0);
    assert_int_equal(b.single_tests + b.indispensable_degree, s.n_cables);
    /* The order alone decides the result: a batch that passes removes what single tests
     * would, one that fails removes nothing, and a witness (a rejected batch's flex) marks
     * indispensable only what the single test would. So both runs keep the same cables,
     * and the batched one used witnesses (expect_good found each of them indispensable). */
    assert_true(a.indispensable_witness > 0);
    assert_true(a.single_tests + a.indispensable_witness < b.single_tests);
    assert_int_equal(a.shape.n_cables, b.shape.n_cables);
    assert_memory_equal(a.shape.cables, b.shape.cables, sizeof(tg_pair) * (size_t)a.shape.n_cables);
    tg_simplify_result_free(&a);
    tg_simplify_result_free(&b);
    tg_structure_free(&s);
}

static void test_same_seed_same_result(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 20, 3);
    tg_error err = {0};
    tg_simplify_result a, b;
    tg_simplify_options o = {0};
    o.seed = 8;
    assert_int_equal(tg_simplify(&s, &o, &a, &err), TG_OK);
    assert_int_equal(tg_simplify(&s, &o, &b, &err), TG_OK);
    assert_int_equal(a.shape.n_cables, b.shape.n_cables);
    assert_memory_equal(a.shape.cables, b.shape.cables, sizeof(tg_pair) * (size_t)a.shape.n_cables);
    assert_int_equal(a.lp_solves, b.lp_solves);
    expect_good(&s, &a);
    tg_simplify_result_free(&a);
    tg_simplify_result_free(&b);
    tg_structure_free(&s);
}

/* 1 when every cable of a is also in b. */
static int cables_within(const tg_structure *a, const tg_structure *b)
{
    for (int i = 0; i < a->n_cables; i++) {
        int found = 0;
        for (int j = 0; j < b->n_cables && !found; j++)
            found = a->cables[i].a == b->cables[j].a && a->cables[i].b == b->cables[j].b;
        if (!found) return 0;
    }
    return 1;
}

/* The budget stops the removal pass where the full run would have gone on: what it
 * removed so far is a prefix of the full run's removals (the order does not depend on the
 * budget), the cables it did not test are kept, and the result is still rigid. */
static void test_budget(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 20, 3);
    tg_error err = {0};
    tg_simplify_result full, cut, again, roomy, none;
    tg_simplify_options o = {0};
    o.seed = 8;
    assert_int_equal(tg_simplify(&s, &o, &full, &err), TG_OK);
    assert_int_equal(full.stopped, TG_SIMPLIFY_DONE);
    assert_int_equal(full.untested_kept, 0);
    assert_true(full.tests > 8);
    o.max_tests = 6;
    assert_int_equal(tg_simplify(&s, &o, &cut, &err), TG_OK);
    assert_int_equal(cut.stopped, TG_SIMPLIFY_MAX_TESTS);
    assert_int_equal(cut.tests, 6);
    assert_true(cut.untested_kept > 0);
    assert_true(cut.shape.n_cables > full.shape.n_cables);
    assert_true(cut.shape.n_cables < s.n_cables);
    assert_true(cables_within(&full.shape, &cut.shape));
    assert_true(cables_within(&cut.shape, &s));
    assert_memory_equal(cut.shape.nodes, s.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    assert_true(rigid(&cut.shape));
    /* a test budget stops at the same point every time */
    assert_int_equal(tg_simplify(&s, &o, &again, &err), TG_OK);
    assert_int_equal(again.shape.n_cables, cut.shape.n_cables);
    assert_memory_equal(again.shape.cables, cut.shape.cables,
                        sizeof(tg_pair) * (size_t)cut.shape.n_cables);
    /* a budget exactly as large as the full run's tests never fires */
    o.max_tests = full.tests;
    assert_int_equal(tg_simplify(&s, &o, &roomy, &err), TG_OK);
    assert_int_equal(roomy.stopped, TG_SIMPLIFY_DONE);
    assert_int_equal(roomy.shape.n_cables, full.shape.n_cables);
    assert_memory_equal(roomy.shape.cables, full.shape.cables,
                        sizeof(tg_pair) * (size_t)full.shape.n_cables);
    /* a time limit that has passed before the first test: nothing removed, all verified */
    o.max_tests = 0;
    o.time_limit = 1e-9;
    assert_int_equal(tg_simplify(&s, &o, &none, &err), TG_OK);
    assert_int_equal(none.stopped, TG_SIMPLIFY_TIME_LIMIT);
    assert_int_equal(none.tests, 0);
    assert_int_equal(none.shape.n_cables, s.n_cables);
    assert_int_equal(none.untested_kept + none.indispensable_degree, s.n_cables);
    tg_simplify_result_free(&full);
    tg_simplify_result_free(&cut);
    tg_simplify_result_free(&again);
    tg_simplify_result_free(&roomy);
    tg_simplify_result_free(&none);
    tg_structure_free(&s);
}

/* The fast single-cable test and the plain two-LP test give the same verdict on every
 * cable of a stable structure, and both verdicts occur. */
/* options.keep: the flagged cables survive even when the unflagged run removes them, the
 * result is still rigid and only unflagged cables are gone; the prestress pass too. */
static void test_keep(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 20, 3);
    tg_error err = {0};
    tg_simplify_result free_run, kept, pre;
    tg_simplify_options o = {0};
    o.seed = 8;
    assert_int_equal(tg_simplify(&s, &o, &free_run, &err), TG_OK);
    unsigned char *keep = calloc((size_t)s.n_cables, 1);
    int flagged = 0;
    for (int j = 0; j < s.n_cables && flagged < 5; j++) { /* five the free run removed */
        int gone = 1;
        for (int q = 0; q < free_run.shape.n_cables; q++)
            if (free_run.shape.cables[q].a == s.cables[j].a &&
                free_run.shape.cables[q].b == s.cables[j].b)
                gone = 0;
        if (gone) {
            keep[j] = 1;
            flagged++;
        }
    }
    assert_int_equal(flagged, 5);
    o.keep = keep;
    assert_int_equal(tg_simplify(&s, &o, &kept, &err), TG_OK);
    assert_int_equal(kept.fixed_kept, 5);
    for (int j = 0; j < s.n_cables; j++) {
        if (!keep[j]) continue;
        int found = 0;
        for (int q = 0; q < kept.shape.n_cables; q++)
            found |=
                kept.shape.cables[q].a == s.cables[j].a && kept.shape.cables[q].b == s.cables[j].b;
        assert_true(found);
    }
    assert_true(kept.shape.n_cables < s.n_cables);
    assert_true(cables_within(&kept.shape, &s));
    assert_true(rigid(&kept.shape));
    o.criterion = TG_SIMPLIFY_PRESTRESS;
    assert_int_equal(tg_simplify(&s, &o, &pre, &err), TG_OK);
    for (int j = 0; j < s.n_cables; j++) {
        if (!keep[j]) continue;
        int found = 0;
        for (int q = 0; q < pre.shape.n_cables; q++)
            found |=
                pre.shape.cables[q].a == s.cables[j].a && pre.shape.cables[q].b == s.cables[j].b;
        assert_true(found);
    }
    free(keep);
    tg_simplify_result_free(&free_run);
    tg_simplify_result_free(&kept);
    tg_simplify_result_free(&pre);
    tg_structure_free(&s);
}

static void test_fast_equals_plain(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 20, 4);
    tg_error err = {0};
    int red = 0, ind = 0;
    for (int j = 0; j < s.n_cables; j++) {
        int f = -1, p = -1;
        double vf, vp;
        assert_int_equal(tg_cable_redundant(&s, j, TG_REDUNDANT_FAST, 1, &f, &vf, &err), TG_OK);
        assert_int_equal(tg_cable_redundant(&s, j, TG_REDUNDANT_PLAIN, 1 + j, &p, &vp, &err),
                         TG_OK);
        if (f != p)
            fail_msg("cable %d: fast says %d (value %g), plain says %d (value %g)", j, f, vf, p,
                     vp);
        /* the dual test says "redundant" only with a residual that bounds the fast test's
         * value, and on this input (a generic form-found shape) it says so for every
         * redundant cable: the fast test's tolerance adds none here */
        int du = -1;
        double vd;
        assert_int_equal(tg_cable_redundant(&s, j, TG_REDUNDANT_DUAL, 1, &du, &vd, &err), TG_OK);
        if (du != f)
            fail_msg("cable %d: dual says %d (residual %g), fast says %d (value %g)", j, du, vd, f,
                     vf);
        if (du) assert_true(vd <= 1e-6 && vf <= vd + 1e-9);
        /* and both agree with removing it and testing from scratch */
        tg_structure u = {0};
        without(&s, j, &u);
        assert_int_equal(rigid(&u), f);
        tg_structure_free(&u);
        red += f;
        ind += !f;
    }
    assert_true(red > 0 && ind > 0);
    assert_int_equal(tg_cable_redundant(&s, s.n_cables, TG_REDUNDANT_FAST, 1, &red, NULL, &err),
                     TG_ERR_INVALID);
    tg_structure_free(&s);
}

/* The final verification goes on after a repair from the objective that found the flex
 * (simplify.c, verifier): putting a cable back adds a constraint, so no objective's LP
 * maximum may grow. Checked on fresh LPs of a flexible structure (the stable input without
 * its first cables) and the same with each of those cables back. */
static double lp_max(const tg_structure *s, const double *g)
{
    tg_flex_lp *f = NULL;
    tg_error err = {0};
    assert_int_equal(tg_flex_lp_new(&f, s, &err), TG_OK);
    double v = NAN;
    if (tg_flex_lp_maximise_retry(f, g, 0, &v, NULL, NULL, NULL, &err))
        fail_msg("LP failed: %s", err.msg);
    tg_flex_lp_free(f);
    return v;
}

static void test_cable_back_never_raises_lp_value(void **state)
{
    (void)state;
    tg_structure s = {0}, t = {0}, u = {0};
    stable_input(&s, 20, 4);
    tg_error err = {0};
    const int cut = 12;
    assert_int_equal(tg_structure_copy(&t, &s, &err), TG_OK);
    memmove(t.cables, t.cables + cut, sizeof(tg_pair) * (size_t)(s.n_cables - cut));
    t.n_cables -= cut;
    int n3 = 3 * s.n_nodes, flexible = 0;
    double *g = malloc(sizeof(double) * (size_t)n3);
    uint64_t seed = 99;
    for (int q = 0; q < 4; q++) {
        tg_random_objective(&seed, n3, g);
        double v0 = lp_max(&t, g);
        flexible |= v0 > 1e-5;
        for (int j = 0; j < cut; j++) {
            /* t plus cable j, in a copy of s (room for the cables): j, then t's */
            assert_int_equal(tg_structure_copy(&u, &s, &err), TG_OK);
            u.cables[0] = s.cables[j];
            memcpy(u.cables + 1, t.cables, sizeof(tg_pair) * (size_t)t.n_cables);
            u.n_cables = t.n_cables + 1;
            double v1 = lp_max(&u, g);
            if (!(v1 <= v0 + 1e-9))
                fail_msg("objective %d: cable %d back raised the LP maximum %g -> %g", q, j, v0,
                         v1);
        }
    }
    assert_true(flexible); /* the property was tested where it has content */
    free(g);
    tg_structure_free(&u);
    tg_structure_free(&t);
    tg_structure_free(&s);
}

static void test_prestress_criterion(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 20, 3);
    tg_error err = {0};
    tg_simplify_result a, b;
    tg_simplify_options o = {0};
    o.seed = 5;
    assert_int_equal(tg_simplify(&s, &o, &a, &err), TG_OK);
    o.criterion = TG_SIMPLIFY_PRESTRESS;
    assert_int_equal(tg_simplify(&s, &o, &b, &err), TG_OK);
    /* The prestress pass starts from the rigid result: never more cables. */
    assert_true(b.shape.n_cables <= a.shape.n_cables);
    assert_int_equal(b.shape.n_cables + b.prestress_removed, a.shape.n_cables);
    assert_memory_equal(b.shape.nodes, s.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    tg_stability r;
    tg_stability_options so = {0};
    so.seed = 9;
    if (tg_stability_check(&b.shape, &so, &r, &err)) fail_msg("check: %s", err.msg);
    assert_true(r.rigid || r.prestress_stable);
    tg_stability_free(&r);
    tg_simplify_result_free(&a);
    tg_simplify_result_free(&b);
    tg_structure_free(&s);
    /* The stable prism plus 3 diagonals: super stable but not first-order rigid (15
     * members, a flex remains). "rigid" refuses it;
     * "prestress" removes cables while the check still certifies the structure. */
    assert_int_equal(tg_gen_prism(&s, 3, tg_gen_prism_stable_twist(3), 1, 1, &err), TG_OK);
    tg_structure t = {0};
    assert_int_equal(tg_structure_alloc(&t, 6, 3, 12, &err), TG_OK);
    memcpy(t.nodes, s.nodes, sizeof(double) * 18);
    memcpy(t.struts, s.struts, sizeof(tg_pair) * 3);
    memcpy(t.cables, s.cables, sizeof(tg_pair) * 9);
    t.cables[9] = (tg_pair){0, 4};
    t.cables[10] = (tg_pair){1, 5};
    t.cables[11] = (tg_pair){2, 3};
    assert_false(rigid(&t));
    o.criterion = TG_SIMPLIFY_RIGID;
    assert_int_equal(tg_simplify(&t, &o, &a, &err), TG_ERR_INVALID);
    o.criterion = TG_SIMPLIFY_PRESTRESS;
    assert_int_equal(tg_simplify(&t, &o, &b, &err), TG_OK);
    assert_true(b.prestress_removed > 0);
    assert_int_equal(b.shape.n_cables, 12 - b.prestress_removed);
    assert_int_equal(tg_stability_check(&b.shape, &so, &r, &err), TG_OK);
    assert_true(r.prestress_stable);
    tg_stability_free(&r);
    /* each cable left is needed for the certificate */
    for (int j = 0; j < b.shape.n_cables; j++) {
        tg_structure u = {0};
        without(&b.shape, j, &u);
        assert_int_equal(tg_stability_check(&u, &so, &r, &err), TG_OK);
        assert_false(r.rigid || r.prestress_stable);
        tg_stability_free(&r);
        tg_structure_free(&u);
    }
    tg_simplify_result_free(&b);
    tg_structure_free(&t);
    tg_structure_free(&s);
}

static void test_refuses_unstable_and_interrupts(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 20, 8, 1, &err), TG_OK); /* flexible as generated */
    tg_simplify_result r;
    assert_int_equal(tg_simplify(&s, NULL, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "not first-order rigid"));
    assert_null(r.shape.nodes);
    tg_structure_free(&s);
    stable_input(&s, 20, 3);
    tg_interrupt_flag flag = 1;
    tg_simplify_options o = {0};
    o.interrupt = &flag;
    assert_int_equal(tg_simplify(&s, &o, &r, &err), TG_ERR_INTERRUPTED);
    tg_structure_free(&s);
}

/* With verify_check_seed, the result passes the check of that seed (the check of record of
 * `design`), for each of a few seeds. */
static void test_verify_check_seed(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_input(&s, 24, 5);
    tg_error err = {0};
    for (uint64_t cs = 1; cs <= 3; cs++) {
        tg_simplify_options o = {0};
        o.seed = 11;
        o.verify_check_seed = 1;
        o.check_seed = cs;
        tg_simplify_result r;
        assert_int_equal(tg_simplify(&s, &o, &r, &err), TG_OK);
        assert_true(r.cables_after < s.n_cables);
        tg_stability_options ko = {0};
        ko.seed = cs;
        ko.first_order_only = 1;
        tg_stability chk;
        assert_int_equal(tg_stability_check(&r.shape, &ko, &chk, &err), TG_OK);
        assert_true(chk.rigid);
        tg_stability_free(&chk);
        tg_simplify_result_free(&r);
    }
    tg_structure_free(&s);
}

/* s simplified under oa and under ob: the first result good (expect_good), both with the
 * same cables. */
static void run_pair(const tg_structure *s, const tg_simplify_options *oa,
                     const tg_simplify_options *ob, tg_simplify_result *a, tg_simplify_result *b)
{
    tg_error err = {0};
    assert_int_equal(tg_simplify(s, oa, a, &err), TG_OK);
    assert_int_equal(tg_simplify(s, ob, b, &err), TG_OK);
    expect_good(s, a);
    assert_int_equal(a->shape.n_cables, b->shape.n_cables);
    assert_memory_equal(a->shape.cables, b->shape.cables,
                        sizeof(tg_pair) * (size_t)a->shape.n_cables);
}

/* The stress certificate (simplify.h) decides most removals without the first-order LP and
 * gives the LP's verdicts: the same cables kept as with no_stress, batched or not, and
 * each run's result good (rigid, every cable indispensable: expect_good). */
static void test_stress_certificate_same_cables(void **state)
{
    (void)state;
    for (uint64_t seed = 2; seed <= 3; seed++) {
        tg_structure s = {0};
        stable_input(&s, 30, seed);
        for (int nb = 0; nb < 2; nb++) {
            tg_simplify_result a, b;
            tg_simplify_options oa = {0};
            oa.seed = 3;
            oa.no_batch = nb;
            oa.no_dual = 1; /* the certificate against the elongation LP alone */
            tg_simplify_options ob = oa;
            ob.no_stress = 1;
            run_pair(&s, &oa, &ob, &a, &b);
            assert_int_equal(b.stress_tests, 0);
            assert_int_equal(b.stress_certified, 0);
            /* used: most removals certified (measured: all), rejections refuted, fewer LP
             * solves (measured: about half) */
            if (!(2 * a.stress_certified > s.n_cables - a.cables_after))
                fail_msg("seed %d: %d of %d removals certified", (int)seed, a.stress_certified,
                         s.n_cables - a.cables_after);
            assert_true(a.stress_refuted > 0);
            /* batched: the certified prefixes of refused batches stay removed (and the same
             * cables are kept as by the LP alone, run_pair) */
            if (!nb && !(a.prefix_kept > 0))
                fail_msg("seed %d: no refused batch kept its certified prefix", (int)seed);
            if (nb) assert_int_equal(a.prefix_kept, 0);
            if (!(a.lp_solves < b.lp_solves))
                fail_msg("seed %d batch %d: %d LP solves with the certificate, %d without",
                         (int)seed, !nb, a.lp_solves, b.lp_solves);
            tg_simplify_result_free(&a);
            tg_simplify_result_free(&b);
        }
        tg_structure_free(&s);
    }
}

/* An input certified only barely (tg_tol.h, TG_TOL_STRESS_CERT_INPUT: a certified stress
 * with a cable between TG_TOL_STRESS_CERT and it of the largest force) is simplified by the
 * LP alone: no certificate asked, the result good and the same as with no_stress. One with
 * room is certified as before. The random 16-node structures of seeds 3 and 1 after
 * form-finding (found by a scan of seeds 1-40: seed 3's smallest ratio is between 3e-8 and
 * 1e-7, checked here, so the test says which kind of input each is). */
static void test_barely_certified_input(void **state)
{
    (void)state;
    for (uint64_t seed = 1; seed <= 3; seed += 2) {
        tg_structure s = {0};
        tg_error err = {0};
        stable_input(&s, 16, seed);
        tg_stress_lp *sp = NULL;
        int loose = 0, room = 0;
        assert_int_equal(tg_stress_lp_new(&sp, &s, &err), TG_OK);
        assert_int_equal(tg_stress_lp_certify(sp, 0, &loose, &err), TG_OK);
        tg_stress_lp_set_min_ratio(sp, TG_TOL_STRESS_CERT_INPUT);
        assert_int_equal(tg_stress_lp_certify(sp, 0, &room, &err), TG_OK);
        tg_stress_lp_free(sp);
        assert_int_equal(loose, 1);
        assert_int_equal(room, seed == 1);
        tg_simplify_result a, b;
        tg_simplify_options oa = {0};
        oa.seed = 5;
        tg_simplify_options ob = oa;
        ob.no_stress = 1;
        run_pair(&s, &oa, &ob, &a, &b);
        if (seed == 3) {
            assert_int_equal(a.stress_tests, 0);
        } else {
            assert_true(a.stress_certified > 0);
        }
        tg_simplify_result_free(&a);
        tg_simplify_result_free(&b);
        tg_structure_free(&s);
    }
}

/* The dual single-cable test (simplify.h) gives the elongation LP's verdicts: the same
 * cables kept with and without it, batched or not, each result good; it is used (most
 * single-cable removals certified by it, some cables kept by its certificate's flex) and
 * saves elongation LP solves. The certificate
 * is off (no_stress) so that single cables reach it. */
static void test_dual_same_cables(void **state)
{
    (void)state;
    for (uint64_t seed = 2; seed <= 3; seed++) {
        tg_structure s = {0};
        stable_input(&s, 30, seed);
        for (int nb = 0; nb < 2; nb++) {
            tg_simplify_result a, b;
            tg_simplify_options oa = {0};
            oa.seed = 3;
            oa.no_batch = nb;
            oa.no_stress = 1;
            tg_simplify_options ob = oa;
            ob.no_dual = 1;
            run_pair(&s, &oa, &ob, &a, &b);
            assert_int_equal(a.batch_tests, 0); /* single tests only, with the dual on */
            assert_int_equal(b.dual_tests, 0);
            assert_int_equal(b.dual_redundant, 0);
            assert_true(a.dual_tests > 0 && a.dual_tests == a.single_tests);
            /* both of its answers are used: "redundant" certified, and "indispensable" by
             * the Farkas certificate's flex (stability.h), each without an elongation LP */
            assert_int_equal(b.dual_indispensable, 0);
            if (!(a.dual_redundant > 0 && a.dual_indispensable > 0 && a.lp_solves < b.lp_solves))
                fail_msg("seed %d batch %d: %d of %d single tests certified redundant by the "
                         "dual, %d shown indispensable, %d LP solves with it, %d without",
                         (int)seed, !nb, a.dual_redundant, a.dual_tests, a.dual_indispensable,
                         a.lp_solves, b.lp_solves);
            tg_simplify_result_free(&a);
            tg_simplify_result_free(&b);
        }
        tg_structure_free(&s);
    }
}

/* Criterion stress (simplify.h): what remains keeps a certified strictly proper stress,
 * so it is rigid by the LP and by Roth-Whiteley; every kept cable is indispensable in that
 * sense (a fresh certificate without it fails); a stricter ratio keeps at least as many
 * cables and certifies at that ratio; no first-order LP in the removal pass; an input
 * without such a stress and a ratio outside [TG_TOL_STRESS_CERT, 1] are refused. */
static void test_stress_criterion(void **state)
{
    (void)state;
    tg_error err = {0};
    tg_structure s = {0};
    stable_input(&s, 30, 2);
    tg_simplify_options o = {0};
    o.seed = 3;
    tg_simplify_result rig, a, b;
    assert_int_equal(tg_simplify(&s, &o, &rig, &err), TG_OK);
    o.criterion = TG_SIMPLIFY_STRESS;
    assert_int_equal(tg_simplify(&s, &o, &a, &err), TG_OK);
    o.min_tension_ratio = 1e-6;
    assert_int_equal(tg_simplify(&s, &o, &b, &err), TG_OK);
    assert_true(a.cables_after < s.n_cables);
    assert_true(a.cables_after >= rig.cables_after);
    assert_true(b.cables_after >= a.cables_after);
    /* A stricter ratio is a stricter test, cable by cable: what the certificate can spare
     * at 1e-6 it can spare at the default. (A whole greedy run need not keep more cables:
     * its order then differs; on the shape form-finding gives with kept objectives, 71 at
     * the default against 70 at 1e-6. On this input it does.) */
    {
        tg_stress_lp *lo = NULL, *hi = NULL;
        assert_int_equal(tg_stress_lp_new(&lo, &s, &err), TG_OK);
        assert_int_equal(tg_stress_lp_new(&hi, &s, &err), TG_OK);
        tg_stress_lp_set_min_ratio(lo, tg_simplify_min_tension_ratio(&(tg_simplify_options){0}));
        tg_stress_lp_set_min_ratio(hi, 1e-6);
        int spare_hi = 0, spare_lo = 0;
        for (int j = 0; j < s.n_cables; j++) {
            int vl = 0, vh = 0;
            assert_int_equal(tg_stress_lp_set_member_active(lo, s.n_struts + j, 0, &err), TG_OK);
            assert_int_equal(tg_stress_lp_set_member_active(hi, s.n_struts + j, 0, &err), TG_OK);
            assert_int_equal(tg_stress_lp_certify(lo, 0, &vl, &err), TG_OK);
            assert_int_equal(tg_stress_lp_certify(hi, 0, &vh, &err), TG_OK);
            if (vh == 1 && vl != 1) fail_msg("cable %d: spared at 1e-6, not at the default", j);
            spare_hi += vh == 1;
            spare_lo += vl == 1;
            assert_int_equal(tg_stress_lp_set_member_active(lo, s.n_struts + j, 1, &err), TG_OK);
            assert_int_equal(tg_stress_lp_set_member_active(hi, s.n_struts + j, 1, &err), TG_OK);
        }
        assert_true(spare_hi > 0);
        tg_stress_lp_free(lo);
        tg_stress_lp_free(hi);
    }
    /* the first-order LP ran only for the input test and the final verification */
    assert_true(a.lp_solves <= 2 * (TG_SIMPLIFY_VERIFY_OBJECTIVES + 2));
    assert_true(rigid(&a.shape));
    tg_stability c;
    tg_stability_options so = {0};
    so.seed = 1;
    assert_int_equal(tg_stability_check(&a.shape, &so, &c, &err), TG_OK);
    assert_true(c.rigid_rw);
    tg_stability_free(&c);
    const tg_simplify_result *res[2] = {&a, &b};
    double ratio[2] = {0, 1e-6};
    for (int t = 0; t < 2; t++) {
        const tg_structure *u = &res[t]->shape;
        tg_stress_lp *sp = NULL;
        assert_int_equal(tg_stress_lp_new(&sp, u, &err), TG_OK);
        tg_stress_lp_set_min_ratio(sp, ratio[t]);
        int v = 0;
        assert_int_equal(tg_stress_lp_certify(sp, 0, &v, &err), TG_OK);
        assert_int_equal(v, 1);
        for (int j = 0; j < u->n_cables; j++) {
            assert_int_equal(tg_stress_lp_set_member_active(sp, u->n_struts + j, 0, &err), TG_OK);
            assert_int_equal(tg_stress_lp_certify(sp, 0, &v, &err), TG_OK);
            if (v == 1) fail_msg("ratio %g: cable %d is not needed for the stress", ratio[t], j);
            assert_int_equal(tg_stress_lp_set_member_active(sp, u->n_struts + j, 1, &err), TG_OK);
        }
        tg_stress_lp_free(sp);
    }
    tg_simplify_result bad;
    o.min_tension_ratio = 0.5; /* no form-found structure is that even */
    assert_int_equal(tg_simplify(&s, &o, &bad, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "no certified strictly proper self-stress"));
    o.min_tension_ratio = 2;
    assert_int_equal(tg_simplify(&s, &o, &bad, &err), TG_ERR_INVALID);
    o.min_tension_ratio = 1e-12;
    assert_int_equal(tg_simplify(&s, &o, &bad, &err), TG_ERR_INVALID);
    tg_simplify_result_free(&rig);
    tg_simplify_result_free(&a);
    tg_simplify_result_free(&b);
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_batch_and_plain),
        cmocka_unit_test(test_stress_batch_certified),
        cmocka_unit_test(test_stress_certificate_same_cables),
        cmocka_unit_test(test_dual_same_cables),
        cmocka_unit_test(test_barely_certified_input),
        cmocka_unit_test(test_stress_criterion),
        cmocka_unit_test(test_same_seed_same_result),
        cmocka_unit_test(test_budget),
        cmocka_unit_test(test_keep),
        cmocka_unit_test(test_fast_equals_plain),
        cmocka_unit_test(test_verify_check_seed),
        cmocka_unit_test(test_cable_back_never_raises_lp_value),
        cmocka_unit_test(test_prestress_criterion),
        cmocka_unit_test(test_refuses_unstable_and_interrupts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
