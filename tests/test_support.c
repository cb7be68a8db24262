/* test_support.c: support structures (Sec. 6.2): the scene file's checks, the member layout
 * support.h promises, and a design that holds four planes: rigid by check's LP, every real
 * cable needed, the objects moved only as rigid bodies, nothing through an object. */
#include <math.h>
#include <string.h>

#include "test_util.h"
#include "test_rigid.h"

#include "constrain.h"
#include "geom_cgal.h"
#include "stability.h"
#include "support.h"
#include "tg_tol.h"

static tg_status parse(tg_support_scene *sc, const char *objects, tg_error *err)
{
    char text[4096];
    snprintf(text, sizeof text,
             "{\"format\": \"tensegrity-support\", \"version\": 1, \"units\": \"m\", "
             "\"objects\": [%s]}",
             objects);
    return tg_support_scene_parse(sc, text, strlen(text), "scene", "", err);
}

static void expect_status(tg_status want, const char *objects, const char *message)
{
    tg_support_scene sc = {0};
    tg_error err = {0};
    tg_status st = parse(&sc, objects, &err);
    if (st != want) fail_msg("status %d for %s: %s", (int)st, objects, err.msg);
    if (!strstr(err.msg, message)) fail_msg("expected \"%s\" in \"%s\"", message, err.msg);
    assert_int_equal(sc.n_objects, 0); /* nothing half-read is left */
}

static void expect_bad(const char *objects, const char *message)
{
    expect_status(TG_ERR_INVALID, objects, message);
}

#define TRI "[[0,0,0],[1,0,0],[0,1,0]]"
#define TET "[[5,0,0],[6,0,0],[5,1,0],[5,0,1]]"

static void test_scene_checks(void **state)
{
    (void)state;
    tg_support_scene sc = {0};
    tg_error err = {0};
    assert_int_equal(parse(&sc,
                           "{\"name\": \"a\", \"attachments\": " TRI "}, {\"attachments\": " TET
                           ", \"mesh\": {\"vertices\": " TET ", \"triangles\": "
                           "[[0,2,1],[0,1,3],[0,3,2],[1,2,3]]}}",
                           &err),
                     TG_OK);
    assert_int_equal(sc.n_objects, 2);
    assert_string_equal(sc.objects[0].name, "a");
    assert_string_equal(sc.objects[1].name, "object 1");
    assert_int_equal(sc.objects[1].n_attach, 4);
    assert_int_equal(sc.objects[1].has_mesh, 1);
    assert_int_equal(sc.objects[1].mesh.n_tris, 4);
    assert_string_equal(sc.units, "m");
    tg_support_scene_free(&sc);

    expect_bad("", "non-empty array");
    expect_bad("{\"attachments\": [[0,0,0],[1,0,0]]}", "2 attachment point(s)");
    expect_bad("{\"attachments\": [[0,0,0],[1,0,0],[2,0,0],[3,0,0.0001]]}", "on one line");
    expect_bad("{\"attachments\": " TRI "}, {\"attachments\": [[1,0,0],[3,0,0],[3,1,0]]}",
               "point 1 of object 0 (object 0) and point 0 of object 1 (object 1) coincide");
    expect_bad("{\"attachments\": [[0,0,0],[1,0,\"x\"],[0,1,0]]}", "coordinate z");
    expect_bad("{\"attachments\": " TRI ", \"mesh\": {\"vertices\": " TRI
               ", \"triangles\": [[0,1,3]]}}",
               "vertex index must be an integer in 0..2");
    expect_bad("{\"attachments\": " TRI ", \"mesh\": 7}", "a file path or");
    expect_status(TG_ERR_IO, "{\"attachments\": " TRI ", \"mesh\": \"/nonexistent/plane.obj\"}",
                  "objects[0].mesh: /nonexistent/plane.obj: cannot open");
    const char *wrong = "{\"format\": \"tensegrity-design\", \"version\": 1}";
    assert_int_equal(tg_support_scene_parse(&sc, wrong, strlen(wrong), "w", "", &err),
                     TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "not a support scene"));
}

/* A mesh named by a path is read relative to the scene file's folder. */
static void test_mesh_path(void **state)
{
    (void)state;
    char *mesh = tu_write_temp("OFF\n4 4 0\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n3 0 2 1\n3 0 1 3\n"
                               "3 0 3 2\n3 1 2 3\n",
                               ".off");
    const char *base = strrchr(mesh, '/') + 1;
    char text[1024];
    snprintf(text, sizeof text,
             "{\"format\": \"tensegrity-support\", \"version\": 1, \"objects\": "
             "[{\"attachments\": " TET ", \"mesh\": \"%s\"}]}",
             base);
    char *scene = tu_write_temp(text, ".json");
    /* same folder as the mesh (tu_write_temp uses one) */
    tg_support_scene sc = {0};
    tg_error err = {0};
    assert_int_equal(tg_support_scene_read(&sc, scene, &err), TG_OK);
    assert_int_equal(sc.objects[0].mesh.n_verts, 4);
    tg_support_scene_free(&sc);
    remove(mesh);
    remove(scene);
    free(mesh);
    free(scene);
}

/* Counts fixed before any LP: a flat object (3 points) gets a virtual node and 3 + 3 bars,
 * a tetrahedron of attachments 6 bars and none. An impossible strut gap is an answer. */
static void test_layout_counts_and_no_layout(void **state)
{
    (void)state;
    tg_support_scene sc = {0};
    tg_error err = {0};
    assert_int_equal(parse(&sc, "{\"attachments\": " TRI "}, {\"attachments\": " TET "}", &err),
                     TG_OK);
    tg_support_options o;
    tg_support_options_default(&o);
    o.strut_gap = 100; /* no chord is 100 from every attachment point */
    tg_support_result r;
    assert_int_equal(tg_support(&sc, &o, &r, &err), TG_OK);
    assert_int_equal(r.stable, 0);
    assert_non_null(strstr(r.why, "no chord"));
    assert_int_equal(r.n_attach, 7);
    assert_int_equal(r.n_apex, 1);
    assert_int_equal(r.flat[0], 1);
    assert_int_equal(r.flat[1], 0);
    assert_int_equal(r.n_virtual, 3 + 3 + 6);
    assert_int_equal(r.design.n_nodes, 0);
    /* no more struts are tried (they would need the same first ones): one attempt, all
     * TG_SUPPORT_STRUT_ATTEMPTS chords drawn for its first strut */
    assert_int_equal(r.no_layout, 1);
    assert_int_equal(r.n_struts, TG_SUPPORT_STRUTS);
    assert_int_equal(r.strut_draws, TG_SUPPORT_STRUT_ATTEMPTS);
    tg_support_result_free(&r);
    o.n_struts = 0;
    o.knn = -1;
    assert_int_equal(tg_support(&sc, &o, &r, &err), TG_ERR_INVALID);
    tg_support_scene_free(&sc);
}

static double dist(const double *a, const double *b)
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

static void run_planes(tg_support_scene *sc, tg_support_result *r, uint64_t seed)
{
    tg_error err = {0};
    assert_int_equal(tg_support_scene_read(sc, "tests/data/planes4.json", &err), TG_OK);
    tg_support_options o;
    tg_support_options_default(&o);
    o.seed = seed;
    assert_int_equal(tg_support(sc, &o, r, &err), TG_OK);
    if (!r->stable) fail_msg("no support: %s", r->why);
}

static void test_planes(void **state)
{
    (void)state;
    tg_support_scene sc = {0};
    tg_support_result r;
    run_planes(&sc, &r, 3);
    const tg_structure *d = &r.design;
    int ns = r.n_struts, nv = r.n_virtual, na = r.n_attach;
    assert_int_equal(na, 16);
    assert_int_equal(r.n_apex, 4);     /* the planes' four attachments are coplanar */
    assert_int_equal(nv, 4 * (6 + 4)); /* K4 plus the cone to the virtual node */
    assert_int_equal(d->n_nodes, na + 2 * ns + 4);
    assert_int_equal(d->n_struts, ns + nv);
    assert_true(ns >= TG_SUPPORT_STRUTS && ns <= TG_SUPPORT_MAX_STRUTS);
    assert_int_equal(d->n_cables - nv, r.cables_after);
    assert_true(r.cables_after > 0 && r.cables_after < r.cables_before);

    /* the bars: a virtual cable on every virtual strut's pair, in the same order */
    for (int k = 0; k < nv; k++) {
        tg_pair s = d->struts[ns + k], c = d->cables[k];
        assert_true(s.a == c.a && s.b == c.b);
    }
    /* real struts: node pairs na + 2k, na + 2k + 1; real cables never inside one object,
     * never at a virtual node */
    int real = na + 2 * ns;
    for (int k = 0; k < ns; k++) {
        assert_int_equal(d->struts[k].a, na + 2 * k);
        assert_int_equal(d->struts[k].b, na + 2 * k + 1);
    }
    for (int q = nv; q < d->n_cables; q++) {
        tg_pair c = d->cables[q];
        assert_true(c.a < real && c.b < real);
        if (c.a < na && c.b < na) assert_true(c.a / 4 != c.b / 4); /* 4 points per plane */
        if (c.a >= na && c.b >= na) assert_true((c.a - na) / 2 != (c.b - na) / 2);
    }

    /* stable by check's LP, independently, and every real cable needed */
    assert_true(tu_rigid3(d, 11));
    tg_structure t = {0};
    tg_error err = {0};
    for (int q = nv; q < d->n_cables; q++) {
        assert_int_equal(tg_structure_copy(&t, d, &err), TG_OK);
        t.cables[q] = t.cables[t.n_cables - 1];
        t.n_cables--;
        tg_stability_options so = {0};
        so.seed = 5;
        so.first_order_only = 1;
        tg_stability sr;
        assert_int_equal(tg_stability_check(&t, &so, &sr, &err), TG_OK);
        if (sr.rigid) fail_msg("real cable %d is redundant", q - nv);
        tg_stability_free(&sr);
    }
    tg_structure_free(&t);

    /* objects moved as rigid bodies: every pairwise distance of a plane's points kept to the
     * constraint tolerance; the pose maps the scene's points onto the design's */
    double l = r.diagonal, tol = 2 * TG_TOL_CONSTRAINT * l;
    for (int i = 0; i < sc.n_objects; i++) {
        const tg_support_object *ob = &sc.objects[i];
        for (int a = 0; a < 4; a++)
            for (int b = a + 1; b < 4; b++) {
                double d0 = dist(ob->attach + 3 * a, ob->attach + 3 * b);
                double d1 = dist(d->nodes + 3 * (4 * i + a), d->nodes + 3 * (4 * i + b));
                assert_true(fabs(d1 - d0) <= tol);
            }
        const tg_support_pose *p = &r.poses[i];
        double det = p->R[0] * (p->R[4] * p->R[8] - p->R[5] * p->R[7]) -
                     p->R[1] * (p->R[3] * p->R[8] - p->R[5] * p->R[6]) +
                     p->R[2] * (p->R[3] * p->R[7] - p->R[4] * p->R[6]);
        assert_true(fabs(det - 1) < 1e-9);
        assert_true(p->rms <= tol);
        assert_true(p->moved <= TG_SUPPORT_FF_TOLERANCE * l * 1.5);
        for (int a = 0; a < 4; a++) {
            const double *x = ob->attach + 3 * a;
            double y[3];
            for (int k = 0; k < 3; k++)
                y[k] =
                    p->t[k] + p->R[3 * k] * x[0] + p->R[3 * k + 1] * x[1] + p->R[3 * k + 2] * x[2];
            assert_true(dist(y, d->nodes + 3 * (4 * i + a)) <= tol);
        }
        /* no real member through the plane's mesh where it now is */
        double *mv = malloc(sizeof(double) * 3 * (size_t)ob->mesh.n_verts);
        for (int j = 0; j < ob->mesh.n_verts; j++)
            for (int k = 0; k < 3; k++) {
                const double *x = ob->mesh.v + 3 * j;
                mv[3 * j + k] =
                    p->t[k] + p->R[3 * k] * x[0] + p->R[3 * k + 1] * x[1] + p->R[3 * k + 2] * x[2];
            }
        tg_geom_tree *tree = NULL;
        assert_int_equal(
            tg_geom_tree_new(mv, ob->mesh.n_verts, ob->mesh.tri, ob->mesh.n_tris, &tree, &err),
            TG_OK);
        for (int k = 0; k < d->n_struts + d->n_cables; k++) {
            if (k >= ns && k < d->n_struts + nv) continue;
            tg_pair e = tg_structure_member(d, k);
            int hit = 1;
            assert_int_equal(
                tg_geom_segment_hits(tree, d->nodes + 3 * e.a, d->nodes + 3 * e.b, &hit, &err),
                TG_OK);
            if (hit) fail_msg("member %d goes through plane %d", k, i);
        }
        tg_geom_tree_free(tree);
        free(mv);
    }
    /* struts kept apart: the form-finding carried the strut gap as a constraint */
    assert_true(r.min_strut_distance >= r.strut_gap - tol);

    /* same seed, same design, to the bit */
    tg_support_scene sc2 = {0};
    tg_support_result r2;
    run_planes(&sc2, &r2, 3);
    assert_int_equal(r2.design.n_nodes, d->n_nodes);
    assert_int_equal(r2.design.n_cables, d->n_cables);
    assert_memory_equal(r2.design.nodes, d->nodes, sizeof(double) * 3 * (size_t)d->n_nodes);
    assert_memory_equal(r2.design.cables, d->cables, sizeof(tg_pair) * (size_t)d->n_cables);
    tg_support_result_free(&r2);
    tg_support_scene_free(&sc2);
    tg_support_result_free(&r);
    tg_support_scene_free(&sc);
}

/* Horn's alignment recovers a known rigid motion exactly, and reports the misfit of a
 * stretched copy. */
static void test_rigid_align(void **state)
{
    (void)state;
    double a[12] = {0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3}, b[12], R[9], t[3], rms;
    double c = cos(0.7), s = sin(0.7), T[3] = {1, -2, 0.5};
    for (int i = 0; i < 4; i++) { /* rotation about z by 0.7, then T */
        b[3 * i] = c * a[3 * i] - s * a[3 * i + 1] + T[0];
        b[3 * i + 1] = s * a[3 * i] + c * a[3 * i + 1] + T[1];
        b[3 * i + 2] = a[3 * i + 2] + T[2];
    }
    tg_error err = {0};
    assert_int_equal(tg_rigid_align(a, b, 4, NULL, R, t, &rms, &err), TG_OK);
    double want[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    for (int k = 0; k < 9; k++)
        assert_true(fabs(R[k] - want[k]) < 1e-12);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(t[k] - T[k]) < 1e-12);
    assert_true(rms < 1e-12);
    /* a copy stretched by 10 % along z: points at z = 0 (3 of them) and z = 3.3 */
    b[11] += 0.3;
    assert_int_equal(tg_rigid_align(a, b, 4, NULL, R, t, &rms, &err), TG_OK);
    assert_true(rms > 0.05 && rms < 0.3);
    int idx[3] = {0, 1, 2}; /* without the stretched point the fit is exact again */
    assert_int_equal(tg_rigid_align(a, b, 3, idx, R, t, &rms, &err), TG_OK);
    assert_true(rms < 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_checks),
        cmocka_unit_test(test_mesh_path),
        cmocka_unit_test(test_layout_counts_and_no_layout),
        cmocka_unit_test(test_planes),
        cmocka_unit_test(test_rigid_align),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
