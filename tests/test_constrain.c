/* test_constrain.c: geometric constraints (Sec. 5.4): the residuals are the hand-computed
 * ones, and constrain returns a stable structure that meets the constraints, or says it
 * could not. */
#include "test_util.h"
#include "test_rigid.h"

#include "connect.h"
#include "constrain.h"
#include "formfind.h"
#include "gen.h"
#include "geom_cgal.h"
#include "stability.h"
#include "structure.h"

/* A stable, over-braced structure: a random kNN one after form-finding (30 nodes). */
static void stable_structure(tg_structure *out)
{
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 30, 10, 5, &err), TG_OK);
    tg_formfind_result r;
    tg_formfind_options o = {0};
    o.seed = 5;
    assert_int_equal(tg_formfind(&s, &o, &r, &err), TG_OK);
    assert_true(r.stable);
    assert_int_equal(tg_structure_copy(out, &r.shape, &err), TG_OK);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
}

static double min_strut_distance(const tg_structure *s)
{
    double m = INFINITY;
    for (int k = 0; k < s->n_struts; k++)
        for (int l = k + 1; l < s->n_struts; l++) {
            const double *n = s->nodes;
            double d = tg_segment_distance(n + 3 * s->struts[k].a, n + 3 * s->struts[k].b,
                                           n + 3 * s->struts[l].a, n + 3 * s->struts[l].b);
            if (d < m) m = d;
        }
    return m;
}

/* Hand-computed residuals: two struts 0.1 apart, a square with one corner lifted by h, a
 * two-node shape group stretched by e. */
static void test_residuals_by_hand(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(&s, 4, 2, 0, &err), TG_OK);
    const double x[12] = {0, 0, 0, 1, 0, 0, 0.5, -1, 0.1, 0.5, 1, 0.1};
    memcpy(s.nodes, x, sizeof x);
    s.struts[0] = (tg_pair){0, 1};
    s.struts[1] = (tg_pair){2, 3};
    double l0 = tg_structure_diagonal(&s);
    tg_constraint_set c = {0};
    c.min_strut_distance = 0.3;
    tg_constraint_residuals r;
    assert_int_equal(tg_constraint_residuals_of(&s, s.nodes, &c, &r, &err), TG_OK);
    assert_true(fabs(r.min_strut_distance - 0.1 / l0) < 1e-12);
    assert_true(fabs(r.strut_gap - 0.2 / l0) < 1e-12);
    assert_true(r.planarity == 0 && r.shape == 0);

    /* planar: (0,0,0) (1,0,0) (0,1,0) (1,1,h); every node h/4 from the best plane (to
     * first order in h; the orthogonal fit differs by O(h^3)) */
    tg_structure q = {0};
    assert_int_equal(tg_structure_alloc(&q, 4, 2, 0, &err), TG_OK);
    const double h = 0.01;
    const double y[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, h};
    memcpy(q.nodes, y, sizeof y);
    q.struts[0] = (tg_pair){0, 3};
    q.struts[1] = (tg_pair){1, 2};
    const int start[2] = {0, 4}, nodes[4] = {0, 1, 2, 3};
    tg_constraint_set cp = {0};
    cp.planar = (tg_node_groups){1, start, nodes};
    assert_int_equal(tg_constraint_residuals_of(&q, q.nodes, &cp, &r, &err), TG_OK);
    double l0q = tg_structure_diagonal(&q);
    assert_true(fabs(r.planarity * l0q - h / 4) < 1e-6);

    /* shape: nodes 0, 1 at distance 1 in the reference, 1 + e now: the best rigid fit
     * leaves each end e/2 off; a rigid motion of the reference leaves nothing */
    const double e = 0.02;
    double ref[12];
    memcpy(ref, x, sizeof x);
    ref[3] = 1 - e;
    const int s2[2] = {0, 2}, n2[2] = {0, 1};
    tg_constraint_set cs = {0};
    cs.shape = (tg_node_groups){1, s2, n2};
    cs.shape_ref = ref;
    assert_int_equal(tg_constraint_residuals_of(&s, s.nodes, &cs, &r, &err), TG_OK);
    assert_true(fabs(r.shape * l0 - e / 2) < 1e-12);
    /* the reference rotated by 90 degrees about z and moved: no residual */
    const int s3[2] = {0, 4}, n3[4] = {0, 1, 2, 3};
    for (int i = 0; i < 4; i++) {
        ref[3 * i] = -x[3 * i + 1] + 5;
        ref[3 * i + 1] = x[3 * i] - 2;
        ref[3 * i + 2] = x[3 * i + 2] + 1;
    }
    cs.shape = (tg_node_groups){1, s3, n3};
    assert_int_equal(tg_constraint_residuals_of(&s, s.nodes, &cs, &r, &err), TG_OK);
    assert_true(r.shape < 1e-12);
    tg_structure_free(&q);
    tg_structure_free(&s);
}

/* Struts pushed apart: the result is rigid and no two struts are closer than D. */
static void test_min_strut_distance(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_structure(&s);
    double d0 = min_strut_distance(&s), l0 = tg_structure_diagonal(&s);
    tg_constraint_set c = {0};
    c.min_strut_distance = 1.5 * d0;
    tg_constrain_options o = {0};
    o.seed = 3;
    tg_constrain_result r;
    tg_error err = {0};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_OK);
    assert_true(r.satisfied);
    assert_true(r.stable);
    assert_int_equal(r.reason, TG_CONSTRAIN_DONE);
    assert_true(r.rounds >= 1);
    assert_true(r.before.strut_gap > 0.4 * d0 / l0);
    assert_true(min_strut_distance(&r.shape) >= c.min_strut_distance - 1e-4 * l0);
    assert_true(tu_rigid3(&r.shape, 21));
    assert_int_equal(r.shape.n_cables, s.n_cables);
    assert_memory_equal(r.shape.struts, s.struts, sizeof(tg_pair) * (size_t)s.n_struts);
    /* Delta as reported */
    double mx = 0;
    for (int i = 0; i < s.n_nodes; i++) {
        double d = 0;
        for (int k = 0; k < 3; k++)
            d += pow(r.shape.nodes[3 * i + k] - s.nodes[3 * i + k], 2);
        if (sqrt(d) > mx) mx = sqrt(d);
    }
    assert_true(fabs(mx / l0 - r.Delta) < 1e-12);
    /* already met and rigid: 0 rounds, the nodes bit for bit */
    tg_constrain_result r2;
    assert_int_equal(tg_constrain(&r.shape, &c, &o, &r2, &err), TG_OK);
    assert_true(r2.satisfied && r2.stable);
    assert_int_equal(r2.rounds, 0);
    assert_memory_equal(r2.shape.nodes, r.shape.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    tg_constrain_result_free(&r2);
    tg_constrain_result_free(&r);
    tg_structure_free(&s);
}

/* Two planar groups and a shape group at once. */
static void test_planar_and_shape(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_structure(&s);
    const int start[3] = {0, 4, 9}, nodes[9] = {0, 3, 7, 12, 1, 5, 9, 20, 22};
    const int ss[2] = {0, 3}, sn[3] = {2, 11, 17};
    tg_constraint_set c = {0};
    c.planar = (tg_node_groups){2, start, nodes};
    c.shape = (tg_node_groups){1, ss, sn};
    tg_constrain_options o = {0};
    o.seed = 1;
    tg_constrain_result r;
    tg_error err = {0};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_OK);
    assert_true(r.before.planarity > 1e-2);
    assert_true(r.satisfied);
    assert_true(r.stable);
    tg_constraint_set cs = c;
    cs.shape_ref = s.nodes; /* the input's shape */
    tg_constraint_residuals q;
    assert_int_equal(tg_constraint_residuals_of(&r.shape, r.shape.nodes, &cs, &q, &err), TG_OK);
    assert_true(q.planarity <= 1e-4);
    assert_true(q.shape <= 1e-4);
    assert_true(tu_rigid3(&r.shape, 21));
    tg_constrain_result_free(&r);
    tg_structure_free(&s);
}

/* A box around the centroid: afterwards no node and no member is inside it. */
static void test_forbidden_zone(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_structure(&s);
    double b[3];
    tg_structure_centroid(&s, b);
    double h = 0.06 * tg_structure_diagonal(&s);
    double v[24];
    const double lo[3] = {b[0] - h, b[1] - h, b[2] - h}, hi[3] = {b[0] + h, b[1] + h, b[2] + h};
    tu_box(v, lo, hi);
    const int *tri = tu_box_tri;
    tg_mesh box = {8, v, 12, (int *)tri};
    tg_constraint_set c = {0};
    c.forbidden = &box;
    tg_constrain_options o = {0};
    o.seed = 2;
    tg_constrain_result r;
    tg_error err = {0};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_OK);
    assert_true(r.before.zone_members > 0);
    assert_true(r.satisfied);
    assert_true(r.stable);
    assert_int_equal(r.after.zone_members, 0);
    tg_geom_tree *t = NULL;
    assert_int_equal(tg_geom_tree_new(v, 8, tri, 12, &t, &err), TG_OK);
    double l0 = tg_structure_diagonal(&s);
    for (int k = 0; k < tg_structure_n_members(&r.shape); k++) {
        tg_pair e = tg_structure_member(&r.shape, k);
        double dep, u;
        assert_int_equal(tg_geom_segment_deepest(t, r.shape.nodes + 3 * e.a,
                                                 r.shape.nodes + 3 * e.b, 31, &dep, &u, &err),
                         TG_OK);
        assert_true(dep <= 1e-4 * l0);
    }
    tg_geom_tree_free(t);
    assert_true(tu_rigid3(&r.shape, 21));
    tg_constrain_result_free(&r);
    tg_structure_free(&s);
}

/* Impossible: struts a diagonal apart. An answer, not a failure; the shape stays stable. */
static void test_impossible(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_structure(&s);
    tg_constraint_set c = {0};
    c.min_strut_distance = tg_structure_diagonal(&s);
    tg_constrain_options o = {0};
    o.max_rounds = 3;
    tg_constrain_result r;
    tg_error err = {0};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_OK);
    assert_false(r.satisfied);
    assert_true(r.reason != TG_CONSTRAIN_DONE);
    if (r.stable) assert_true(tu_rigid3(&r.shape, 21));
    tg_constrain_result_free(&r);
    tg_structure_free(&s);
}

static void test_bad_constraints(void **state)
{
    (void)state;
    tg_structure s = {0};
    stable_structure(&s);
    tg_constrain_options o = {0};
    tg_constrain_result r;
    tg_error err = {0};
    tg_constraint_set c = {0};
    const int start[2] = {0, 4}, far[4] = {0, 1, 2, 30}, twice[4] = {0, 1, 1, 2};
    c.planar = (tg_node_groups){1, start, far};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "node 30"));
    c.planar = (tg_node_groups){1, start, twice};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_ERR_INVALID);
    const int three[2] = {0, 3};
    c.planar = (tg_node_groups){1, three, far};
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "at least 4"));
    c.planar = (tg_node_groups){0};
    c.min_strut_distance = NAN;
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_ERR_INVALID);
    c.min_strut_distance = 0;
    /* an open mesh (one triangle) has no inside */
    const double v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const int tri[3] = {0, 1, 2};
    tg_mesh open = {3, (double *)v, 1, (int *)tri};
    c.forbidden = &open;
    assert_int_equal(tg_constrain(&s, &c, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "closed"));
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_residuals_by_hand), cmocka_unit_test(test_min_strut_distance),
        cmocka_unit_test(test_planar_and_shape),  cmocka_unit_test(test_forbidden_zone),
        cmocka_unit_test(test_impossible),        cmocka_unit_test(test_bad_constraints),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
