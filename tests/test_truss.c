/* test_truss.c: removing tension from a truss (Sec. 6.2): the generated bridge is what its
 * header says, the candidates are the pairs the options define minus the unbuildable
 * ones, and the result is a stable truss whose every cable is needed. */
#include "test_util.h"
#include "test_rigid.h"

#include "connect.h"
#include "gen.h"
#include "geom_cgal.h"
#include "stability.h"
#include "structure.h"
#include "truss.h"

static void bridge(tg_structure *s, int panels)
{
    tg_error err = {0};
    assert_int_equal(tg_gen_bridge(s, panels, panels, 1, 1, &err), TG_OK);
}

static int same_pair(tg_pair p, tg_pair q)
{
    return (p.a == q.a && p.b == q.b) || (p.a == q.b && p.b == q.a);
}

static void test_bridge_generator(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_bridge(&s, 4, 8, 2, 3, &err), TG_OK);
    /* 4P + 2 nodes; per side P bottom, P - 1 top chord struts and 2P diagonals, plus one
     * cross strut per chord node pair: 2(4P - 1) + 2P + 1 = 10P - 1 */
    assert_int_equal(s.n_nodes, 18);
    assert_int_equal(s.n_struts, 39);
    assert_int_equal(s.n_cables, 0);
    /* t_0 of side 0 at (L / 2P, 0, h), b_4 of side 1 (node 9 + 4) at (L, w, 0) */
    assert_true(s.nodes[3 * 5] == 1.0 && s.nodes[3 * 5 + 1] == 0.0 && s.nodes[3 * 5 + 2] == 2.0);
    assert_true(s.nodes[3 * 13] == 8.0 && s.nodes[3 * 13 + 1] == 3.0 && s.nodes[3 * 13 + 2] == 0.0);
    tg_validate_options vo = {1};
    assert_int_equal(tg_structure_validate(&s, &vo, &err), TG_OK);
    assert_false(tg_structure_is_pure(&s));
    /* struts only: a mechanism (no cable resists any stretching) */
    assert_false(tu_rigid3(&s, 11));
    assert_int_equal(tg_gen_bridge(&s, 0, 8, 2, 3, &err), TG_ERR_INVALID);
    assert_int_equal(tg_gen_bridge(&s, 3, NAN, 2, 3, &err), TG_ERR_INVALID);
    tg_structure_free(&s);
}

/* The 6-panel bridge: stable, every cable indispensable, nodes and struts untouched, no
 * cable too close to a strut or node it does not end at. */
static void test_bridge_truss(void **state)
{
    (void)state;
    tg_structure s = {0};
    bridge(&s, 6);
    tg_truss_options o;
    tg_truss_options_default(&o);
    tg_truss_result r;
    tg_error err = {0};
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    const tg_structure *t = &r.simplify.shape;
    assert_int_equal(t->n_nodes, s.n_nodes);
    assert_int_equal(t->n_struts, s.n_struts);
    assert_memory_equal(t->nodes, s.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    assert_memory_equal(t->struts, s.struts, sizeof(tg_pair) * (size_t)s.n_struts);
    assert_true(t->n_cables > 0 && t->n_cables < r.cables_tested);
    assert_true(tu_rigid3(t, 11));
    double diag = tg_structure_diagonal(&s);
    assert_true(fabs(r.clearance - 1e-3 * diag) < 1e-15 * diag);
    for (int c = 0; c < t->n_cables; c++) {
        tg_pair e = t->cables[c];
        const double *p = t->nodes + 3 * e.a, *q = t->nodes + 3 * e.b;
        for (int k = 0; k < t->n_struts; k++) {
            tg_pair u = t->struts[k];
            assert_false(same_pair(e, u));
            if (u.a == e.a || u.a == e.b || u.b == e.a || u.b == e.b) continue;
            assert_true(tg_segment_distance(p, q, t->nodes + 3 * u.a, t->nodes + 3 * u.b) >=
                        r.clearance);
        }
        for (int i = 0; i < t->n_nodes; i++)
            if (i != e.a && i != e.b)
                assert_true(tg_segment_distance(p, q, t->nodes + 3 * i, t->nodes + 3 * i) >=
                            r.clearance);
        int red = 1;
        double v;
        assert_int_equal(tg_cable_redundant(t, c, TG_REDUNDANT_PLAIN, 7, &red, &v, &err), TG_OK);
        assert_false(red);
    }
    /* same seed, same cables */
    tg_truss_result r2;
    assert_int_equal(tg_truss(&s, &o, &r2, &err), TG_OK);
    assert_int_equal(r2.simplify.shape.n_cables, t->n_cables);
    assert_memory_equal(r2.simplify.shape.cables, t->cables, sizeof(tg_pair) * (size_t)t->n_cables);
    tg_truss_result_free(&r2);
    tg_truss_result_free(&r);
    tg_structure_free(&s);
}

/* A braced square (4 side struts, diagonal strut 0-2) in the plane z = 0 and a chain
 * 4-5-6-7 of unit struts on a line at z = 10. The other diagonal 1-3 crosses strut 0-2 and
 * every chain pair that is no strut runs through a chain node, so all are pruned.
 * Hand-counted: with 2 nearest neighbours the square proposes nothing new and the chain
 * 4-6 and 5-7; with 3 also 1-3 (sqrt 2) and 4-7 (the square is 10 away). */
static void test_clearance_pruning(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(&s, 8, 8, 0, &err), TG_OK);
    const double x[24] = {0, 0, 0,  1, 0, 0,  1, 1, 0,  0, 1, 0,
                          0, 0, 10, 1, 0, 10, 2, 0, 10, 3, 0, 10};
    memcpy(s.nodes, x, sizeof x);
    const tg_pair st[8] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {4, 5}, {5, 6}, {6, 7}};
    memcpy(s.struts, st, sizeof st);
    tg_truss_options o;
    tg_truss_options_default(&o);
    o.knn = 2;
    tg_truss_result r;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_int_equal(r.candidates, 2);
    assert_int_equal(r.pruned_clearance, 2);
    assert_int_equal(r.cables_tested, 0);
    assert_false(r.stable);
    assert_non_null(strstr(r.why, "flexible"));
    tg_truss_result_free(&r);
    o.knn = 3;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_int_equal(r.candidates, 4);
    assert_int_equal(r.pruned_clearance, 4);
    tg_truss_result_free(&r);
    /* the input's own cable 1-3 is the user's choice: a candidate, never pruned */
    tg_structure c = {0};
    assert_int_equal(tg_structure_alloc(&c, 8, 8, 1, &err), TG_OK);
    memcpy(c.nodes, x, sizeof x);
    memcpy(c.struts, st, sizeof st);
    c.cables[0] = (tg_pair){3, 1};
    assert_int_equal(tg_truss(&c, &o, &r, &err), TG_OK);
    assert_int_equal(r.candidates, 4);
    assert_int_equal(r.input_cables, 1);
    assert_int_equal(r.pruned_clearance, 3);
    assert_int_equal(r.cables_tested, 1);
    tg_truss_result_free(&r);
    /* clearance 0 prunes only what is strictly closer than 0: nothing */
    o.clearance = 0;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_int_equal(r.pruned_clearance, 0);
    assert_int_equal(r.cables_tested, 4);
    tg_truss_result_free(&r);
    tg_structure_free(&c);
    tg_structure_free(&s);
}

/* --hops: exactly the pairs within H struts (Floyd-Warshall here, BFS in truss.c). */
static void test_hop_candidates(void **state)
{
    (void)state;
    tg_structure s = {0};
    bridge(&s, 3);
    int n = s.n_nodes;
    int *d = malloc(sizeof(int) * (size_t)n * (size_t)n);
    for (int i = 0; i < n * n; i++)
        d[i] = i % (n + 1) ? 1 << 20 : 0;
    for (int k = 0; k < s.n_struts; k++)
        d[s.struts[k].a * n + s.struts[k].b] = d[s.struts[k].b * n + s.struts[k].a] = 1;
    for (int k = 0; k < n; k++)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                if (d[i * n + k] + d[k * n + j] < d[i * n + j])
                    d[i * n + j] = d[i * n + k] + d[k * n + j];
    for (int h = 1; h <= 3; h++) {
        int want = 0;
        for (int i = 0; i < n; i++)
            for (int j = i + 1; j < n; j++)
                want += d[i * n + j] >= 2 && d[i * n + j] <= h;
        tg_truss_options o;
        tg_truss_options_default(&o);
        o.hops = h;
        tg_truss_result r;
        tg_error err = {0};
        assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
        assert_int_equal(r.candidates, want);
        if (h == 1) assert_int_equal(want, 0);
        tg_truss_result_free(&r);
    }
    free(d);
    tg_structure_free(&s);
}

/* Too few candidates: an answer (stable 0), not an error. */
static void test_too_few_candidates(void **state)
{
    (void)state;
    tg_structure s = {0};
    bridge(&s, 6);
    tg_truss_options o;
    tg_truss_options_default(&o);
    o.knn = 6; /* measured: flexible (truss.h) */
    tg_truss_result r;
    tg_error err = {0};
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_false(r.stable);
    assert_true(r.flex_lp_value > 1e-5);
    assert_int_equal(r.simplify.shape.n_nodes, 0);
    tg_truss_result_free(&r);
    o.knn = 8;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    tg_truss_result_free(&r);
    tg_structure_free(&s);
}

/* A closed box in the middle of the bridge: candidates through it are pruned, and no cable
 * of the (stable) result goes through it. */
static void test_collision(void **state)
{
    (void)state;
    tg_structure s = {0};
    bridge(&s, 6);
    double v[24];
    const double lo[3] = {2.7, 0.4, 0.4}, hi[3] = {3.3, 0.6, 0.6};
    tu_box(v, lo, hi);
    const int *tri = tu_box_tri;
    tg_mesh box = {8, (double *)v, 12, (int *)tri};
    tg_truss_options o;
    tg_truss_options_default(&o);
    o.knn = 24;
    o.collision = &box;
    tg_truss_result r;
    tg_error err = {0};
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_OK);
    assert_true(r.pruned_collision > 0);
    assert_true(r.stable);
    tg_geom_tree *t = NULL;
    assert_int_equal(tg_geom_tree_new(v, 8, tri, 12, &t, &err), TG_OK);
    const tg_structure *u = &r.simplify.shape;
    for (int c = 0; c < u->n_cables; c++) {
        int hit = 1;
        assert_int_equal(tg_geom_segment_hits(t, u->nodes + 3 * u->cables[c].a,
                                              u->nodes + 3 * u->cables[c].b, &hit, &err),
                         TG_OK);
        assert_false(hit);
    }
    tg_geom_tree_free(t);
    assert_true(tu_rigid3(u, 11));
    tg_truss_result_free(&r);
    tg_structure_free(&s);
}

static void test_bad_input(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    tg_truss_options o;
    tg_truss_options_default(&o);
    tg_truss_result r;
    assert_int_equal(tg_structure_alloc(&s, 4, 0, 0, &err), TG_OK);
    for (int i = 0; i < 12; i++)
        s.nodes[i] = i * i;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "no struts"));
    tg_structure_free(&s);
    bridge(&s, 2);
    o.knn = -1;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_ERR_INVALID);
    o.knn = 12;
    o.clearance = NAN;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_ERR_INVALID);
    o.clearance = -1;
    s.nodes[4] = NAN;
    assert_int_equal(tg_truss(&s, &o, &r, &err), TG_ERR_INVALID);
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bridge_generator),   cmocka_unit_test(test_bridge_truss),
        cmocka_unit_test(test_clearance_pruning),  cmocka_unit_test(test_hop_candidates),
        cmocka_unit_test(test_too_few_candidates), cmocka_unit_test(test_collision),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
