/* test_connect.c: connectivity finding (Sec. 5.1) - the properties the result must have,
 * checked independently of the code that produced them where possible. */
#include "test_util.h"

#include "connect.h"
#include "geom_cgal.h"
#include "mesh.h"
#include "util.h"

static void load(const char *path, tg_mesh *m)
{
    tg_error err = {0};
    tg_mesh_report r;
    if (tg_mesh_read(m, path, TG_MESH_AUTO, &r, &err)) fail_msg("%s: %s", path, err.msg);
}

static void run(const tg_mesh *m, const tg_connect_options *o, tg_connect_result *r)
{
    tg_error err = {0};
    if (tg_connect(m, o, r, &err)) fail_msg("connect failed: %s", err.msg);
}

static tg_connect_options opts(void)
{
    tg_connect_options o;
    tg_connect_options_default(&o);
    o.time_limit = 20;
    /* the default back-end (GLPK); Cbc is exercised by test_examples_all_constraints and
     * test_both_solvers_agree */
    o.solver = TG_ILP_GLPK;
    return o;
}

static double diag_of(const tg_structure *s)
{
    tg_mesh m = {s->n_nodes, s->nodes, 0, NULL};
    return tg_mesh_diagonal(&m);
}

static double strut_length(const tg_structure *s)
{
    double t = 0;
    for (int k = 0; k < s->n_struts; k++) {
        const double *a = s->nodes + 3 * s->struts[k].a, *b = s->nodes + 3 * s->struts[k].b;
        t += sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                  (a[2] - b[2]) * (a[2] - b[2]));
    }
    return t;
}

/* every node in exactly one strut */
static void assert_matching(const tg_structure *s)
{
    assert_int_equal(s->n_struts * 2, s->n_nodes);
    int *cnt = calloc((size_t)s->n_nodes, sizeof(int));
    for (int k = 0; k < s->n_struts; k++)
        cnt[s->struts[k].a]++, cnt[s->struts[k].b]++;
    for (int i = 0; i < s->n_nodes; i++)
        if (cnt[i] != 1) fail_msg("node %d is in %d struts", i, cnt[i]);
    free(cnt);
    tg_error err = {0};
    if (tg_structure_validate(s, NULL, &err)) fail_msg("invalid structure: %s", err.msg);
}

/* no strut lies on the convex hull: its midpoint is strictly inside the hull (a segment
 * between two points on one facet has its midpoint on that facet) */
static void assert_no_hull_strut(const tg_structure *s)
{
    double *pl = NULL;
    int np = 0;
    tg_error err = {0};
    assert_int_equal(tg_geom_convex_hull_planes(s->nodes, s->n_nodes, &pl, &np, &err), TG_OK);
    double tol = 1e-6 * diag_of(s);
    for (int k = 0; k < s->n_struts; k++) {
        double m[3];
        for (int q = 0; q < 3; q++)
            m[q] = 0.5 * (s->nodes[3 * s->struts[k].a + q] + s->nodes[3 * s->struts[k].b + q]);
        double mx = -INFINITY;
        for (int f = 0; f < np; f++)
            mx = fmax(mx, pl[4 * f] * m[0] + pl[4 * f + 1] * m[1] + pl[4 * f + 2] * m[2] +
                              pl[4 * f + 3]);
        if (mx > -tol)
            fail_msg("strut %d (%d-%d) lies on the convex hull", k, s->struts[k].a, s->struts[k].b);
    }
    free(pl);
}

/* distance between two segments by dense sampling (independent of tg_segment_distance) */
static double sampled_distance(const double *p0, const double *p1, const double *q0,
                               const double *q1)
{
    double best = INFINITY;
    for (int i = 0; i <= 60; i++)
        for (int j = 0; j <= 60; j++) {
            double d2 = 0;
            for (int k = 0; k < 3; k++) {
                double a = p0[k] + (p1[k] - p0[k]) * i / 60.0,
                       b = q0[k] + (q1[k] - q0[k]) * j / 60.0;
                d2 += (a - b) * (a - b);
            }
            best = fmin(best, sqrt(d2));
        }
    return best;
}

static void assert_min_distance(const tg_structure *s, double d)
{
    for (int a = 0; a < s->n_struts; a++)
        for (int b = a + 1; b < s->n_struts; b++) {
            const double *n = s->nodes;
            tg_pair x = s->struts[a], y = s->struts[b];
            double dd = tg_segment_distance(n + 3 * x.a, n + 3 * x.b, n + 3 * y.a, n + 3 * y.b);
            if (dd < d * (1 - 1e-9))
                fail_msg("struts %d and %d are %.4g apart (< %.4g)", a, b, dd, d);
        }
}

/* 1000 fresh random planes splitting the nodes: each is crossed by a strut */
static void assert_planes_crossed(const tg_structure *s, uint64_t seed)
{
    tg_rng g;
    tg_rng_seed(&g, seed);
    int n = s->n_nodes, done = 0;
    double *pr = malloc(sizeof(double) * (size_t)n);
    while (done < 1000) {
        double v[3] = {tg_rng_normal(&g), tg_rng_normal(&g), tg_rng_normal(&g)};
        double lo = INFINITY, hi = -INFINITY;
        for (int i = 0; i < n; i++) {
            pr[i] =
                v[0] * s->nodes[3 * i] + v[1] * s->nodes[3 * i + 1] + v[2] * s->nodes[3 * i + 2];
            lo = fmin(lo, pr[i]);
            hi = fmax(hi, pr[i]);
        }
        double t = lo + (hi - lo) * tg_rng_uniform(&g);
        int below = 0, above = 0, crossed = 0;
        for (int i = 0; i < n; i++)
            below |= pr[i]<t, above |= pr[i]> t;
        if (!below || !above) continue;
        done++;
        for (int k = 0; k < s->n_struts && !crossed; k++)
            crossed = (pr[s->struts[k].a] - t) * (pr[s->struts[k].b] - t) < 0;
        if (!crossed)
            fail_msg("plane %d (normal %g %g %g, offset %g) is crossed by no strut", done, v[0],
                     v[1], v[2], t);
    }
    free(pr);
}

/* no member leaves the mesh: 25 samples along each, none outside */
static void assert_inside(const tg_structure *s, const tg_mesh *m)
{
    tg_geom_tree *t = NULL;
    tg_error err = {0};
    assert_int_equal(tg_geom_tree_new(m->v, m->n_verts, m->tri, m->n_tris, &t, &err), TG_OK);
    for (int k = 0; k < tg_structure_n_members(s); k++) {
        tg_pair p = tg_structure_member(s, k);
        for (int q = 1; q < 25; q++) {
            double x[3];
            for (int c = 0; c < 3; c++)
                x[c] = s->nodes[3 * p.a + c] +
                       (s->nodes[3 * p.b + c] - s->nodes[3 * p.a + c]) * q / 25.0;
            int side;
            double dist;
            assert_int_equal(tg_geom_point_side(t, x, &side, &err), TG_OK);
            assert_int_equal(tg_geom_distance(t, x, &dist, &err), TG_OK);
            /* outside by more than rounding (samples of a member lying in a flat face) */
            if (side < 0 && dist > 1e-9 * tg_geom_tree_diagonal(t))
                fail_msg("member %d (%d-%d) leaves the mesh at sample %d", k, p.a, p.b, q);
        }
    }
    tg_geom_tree_free(t);
}

static void test_segment_distance(void **state)
{
    (void)state;
    tg_rng g;
    tg_rng_seed(&g, 3);
    for (int it = 0; it < 200; it++) {
        double p[12];
        for (int k = 0; k < 12; k++)
            p[k] = tg_rng_range(&g, -1, 1);
        if (it % 4 == 0) /* parallel */
            for (int k = 0; k < 3; k++)
                p[9 + k] = p[6 + k] + (p[3 + k] - p[k]) * 0.7;
        double d = tg_segment_distance(p, p + 3, p + 6, p + 9);
        double s = sampled_distance(p, p + 3, p + 6, p + 9);
        assert_true(d <= s + 1e-12);
        assert_true(s - d < 0.05); /* sampling step 1/60 of lengths <= 3.5 */
    }
}

static void test_examples_all_constraints(void **state)
{
    (void)state;
    const char *ex[] = {"examples/arch.obj", "examples/torus.off", "examples/hypercube.off",
                        "examples/sphere.off"};
    const int seeds[] = {32, 32, 24, 26};
    for (int k = 0; k < 4; k++) {
        tg_mesh m = {0};
        load(ex[k], &m);
        tg_connect_options o = opts();
        o.solver = TG_ILP_CBC;
        tg_connect_result r;
        run(&m, &o, &r);
        if (!r.feasible) fail_msg("%s: infeasible: %s", ex[k], r.why);
        assert_int_equal(r.n_seeds, seeds[k]);
        assert_int_equal(r.planes_violated_final, 0);
        assert_matching(&r.structure);
        assert_no_hull_strut(&r.structure);
        assert_min_distance(&r.structure, diag_of(&r.structure) / 100);
        assert_planes_crossed(&r.structure, 1000 + k);
        assert_inside(&r.structure, &m);
        /* every kept edge is a member: struts + cables = edges after pruning */
        assert_int_equal(tg_structure_n_members(&r.structure), r.edges_kept);
        assert_int_equal(r.edges_kept + r.edges_pruned, r.edges_graph);
        tg_connect_result_free(&r);
        tg_mesh_free(&m);
    }
}

/* The arch stands on two legs: chords across the opening under it leave the solid. Every
 * such chord among the candidate pairs must be pruned, and there must be some. */
static void test_thin_part_pruning(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("examples/arch.obj", &m);
    tg_connect_options o = opts();
    o.hops = 7; /* reach from leg to leg */
    tg_connect_result r;
    run(&m, &o, &r);
    assert_true(r.feasible);
    assert_true(r.edges_pruned > 0);
    tg_geom_tree *t = NULL;
    tg_error err = {0};
    assert_int_equal(tg_geom_tree_new(m.v, m.n_verts, m.tri, m.n_tris, &t, &err), TG_OK);
    /* the two feet: stations 0 and 7 (vertices 0..3 and 28..31): every chord between them
     * crosses the empty opening */
    for (int a = 0; a < 4; a++)
        for (int b = 28; b < 32; b++) {
            double mid[3];
            for (int c = 0; c < 3; c++)
                mid[c] = 0.5 * (m.v[3 * a + c] + m.v[3 * b + c]);
            int side;
            tg_geom_point_side(t, mid, &side, &err);
            assert_int_equal(side, -1);
            for (int k = 0; k < tg_structure_n_members(&r.structure); k++) {
                tg_pair p = tg_structure_member(&r.structure, k);
                assert_false((p.a == a && p.b == b) || (p.a == b && p.b == a));
            }
        }
    assert_inside(&r.structure, &m);
    tg_geom_tree_free(t);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

/* The density cap (tg_connect_options.max_edges_per_node): a cube-sphere of 56 vertices
 * (tools/gen_examples.py sphere 3) has 1194 candidate edges at 4 hops, 21 per node, more
 * than the paper's densest input; at 3 hops 828 (14.8 per node) */
static void test_density_cap(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("tests/data/cube_sphere56.off", &m);
    tg_connect_options o = opts();
    assert_true(o.max_edges_per_node == TG_CONNECT_MAX_EDGES_PER_NODE);
    tg_connect_result r;
    run(&m, &o, &r);
    assert_true(r.feasible);
    assert_int_equal(r.hops_used, 3);
    assert_int_equal(r.hops_density_edges, 1194);
    assert_int_equal(r.edges_kept, 828);
    assert_true(r.edges_kept <= 16 * r.n_seeds);
    assert_non_null(strstr(r.notes, "the graph of 3 hops (828 edges) was used"));
    assert_matching(&r.structure);
    assert_inside(&r.structure, &m);
    tg_connect_result_free(&r);
    /* off: the 4-hop graph. What follows asserts the graph each cap gives, not the ILP's
     * answer on it: a node limit bounds the ILP (the 2-hop graph's took 9 s) */
    o.node_limit = 1;
    o.max_edges_per_node = 0;
    run(&m, &o, &r);
    assert_int_equal(r.hops_used, 4);
    assert_int_equal(r.hops_density_edges, 0);
    assert_int_equal(r.edges_kept, 1194);
    tg_connect_result_free(&r);
    /* a lower cap goes on down, to 2 hops and no further */
    o.max_edges_per_node = 1;
    run(&m, &o, &r);
    assert_int_equal(r.hops_used, 2);
    assert_int_equal(r.hops_density_edges, 1194);
    assert_true(r.edges_kept < 828);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

static void test_symmetry(void **state)
{
    (void)state;
    const char *ex[] = {"examples/hypercube.off", "examples/torus.off", "examples/hypercube.off"};
    tg_symmetry sy[] = {{TG_SYM_MIRROR, 0, 0}, {TG_SYM_ROTATE, 2, 8}, {TG_SYM_ROTATE, 2, 4}};
    for (int k = 0; k < 3; k++) {
        tg_mesh m = {0};
        load(ex[k], &m);
        tg_connect_options o = opts();
        o.symmetry = sy[k];
        tg_connect_result r;
        run(&m, &o, &r);
        if (!r.feasible) fail_msg("%s sym %d: infeasible: %s", ex[k], k, r.why);
        const tg_structure *s = &r.structure;
        assert_matching(s);
        assert_true(r.sym_classes < r.edges_kept);
        /* image of every node */
        double cen[3] = {0, 0, 0};
        for (int i = 0; i < s->n_nodes; i++)
            for (int c = 0; c < 3; c++)
                cen[c] += s->nodes[3 * i + c] / s->n_nodes;
        int *img = malloc(sizeof(int) * (size_t)s->n_nodes);
        for (int i = 0; i < s->n_nodes; i++) {
            double q[3], rr[3];
            for (int c = 0; c < 3; c++)
                rr[c] = s->nodes[3 * i + c] - cen[c];
            if (sy[k].kind == TG_SYM_MIRROR) {
                memcpy(q, rr, sizeof q);
                q[sy[k].axis] = -q[sy[k].axis];
            } else {
                double a = 2 * M_PI / sy[k].order;
                q[0] = cos(a) * rr[0] - sin(a) * rr[1];
                q[1] = sin(a) * rr[0] + cos(a) * rr[1];
                q[2] = rr[2];
            }
            img[i] = -1;
            for (int j = 0; j < s->n_nodes; j++) {
                double d = 0;
                for (int c = 0; c < 3; c++)
                    d += pow(s->nodes[3 * j + c] - cen[c] - q[c], 2);
                if (d < 1e-12) img[i] = j;
            }
            assert_true(img[i] >= 0);
        }
        /* the image of every strut is a strut */
        for (int a = 0; a < s->n_struts; a++) {
            int u = img[s->struts[a].a], v = img[s->struts[a].b], found = 0;
            for (int b = 0; b < s->n_struts && !found; b++)
                found = (s->struts[b].a == u && s->struts[b].b == v) ||
                        (s->struts[b].a == v && s->struts[b].b == u);
            if (!found)
                fail_msg("%s: the image of strut %d-%d is no strut", ex[k], s->struts[a].a,
                         s->struts[a].b);
        }
        free(img);
        tg_connect_result_free(&r);
        tg_mesh_free(&m);
    }
    /* the cube-sphere mirrored in x: its 8 seeds on the plane x = 0 form a convex octagon
     * whose struts must lie in the plane (an edge to a mirror image would share the node);
     * a non-crossing perfect matching of a convex polygon uses a side (a hull edge), so
     * the symmetry makes it infeasible, and the diagnosis must say so */
    {
        tg_mesh m = {0};
        load("examples/sphere.off", &m);
        tg_connect_options o = opts();
        o.symmetry.kind = TG_SYM_MIRROR;
        tg_connect_result r;
        run(&m, &o, &r);
        assert_false(r.feasible);
        if (!strstr(r.why, "symmetry classes makes it infeasible")) fail_msg("why: %s", r.why);
        tg_connect_result_free(&r);
        tg_mesh_free(&m);
    }
    /* an asymmetric input is refused with the seed named */
    tg_mesh m = {0};
    load("examples/arch.obj", &m);
    tg_connect_options o = opts();
    o.symmetry.kind = TG_SYM_ROTATE;
    o.symmetry.axis = 2;
    o.symmetry.order = 3;
    tg_connect_result r;
    tg_error err = {0};
    assert_int_equal(tg_connect(&m, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "not symmetric"));
    tg_mesh_free(&m);
}

/* With the same constraint set (cutting planes off, so both models are identical) the
 * optimal min-length total cannot exceed the max-length total, and the normal likelihood
 * scores at least as high on its own measure as the min-length result. With the planes on
 * (different lazily found rows) the order is checked too, on examples where the margin is
 * wide. */
static double normal_score(const tg_structure *s, const tg_connect_result *r_all)
{
    (void)r_all;
    /* node normals from all members, as the library defines them */
    int n = s->n_nodes, mm = tg_structure_n_members(s);
    double *nr = calloc((size_t)n * 3, sizeof(double));
    for (int k = 0; k < mm; k++) {
        tg_pair p = tg_structure_member(s, k);
        double d[3], l = 0;
        for (int c = 0; c < 3; c++)
            d[c] = s->nodes[3 * p.b + c] - s->nodes[3 * p.a + c], l += d[c] * d[c];
        l = sqrt(l);
        for (int c = 0; c < 3; c++)
            nr[3 * p.a + c] += d[c] / l, nr[3 * p.b + c] -= d[c] / l;
    }
    for (int i = 0; i < n; i++) {
        double l = sqrt(nr[3 * i] * nr[3 * i] + nr[3 * i + 1] * nr[3 * i + 1] +
                        nr[3 * i + 2] * nr[3 * i + 2]);
        for (int c = 0; c < 3 && l > 0; c++)
            nr[3 * i + c] /= l;
    }
    double sc = 0;
    for (int k = 0; k < s->n_struts; k++) {
        tg_pair p = s->struts[k];
        double d[3], l = 0, da = 0, db = 0;
        for (int c = 0; c < 3; c++)
            d[c] = s->nodes[3 * p.b + c] - s->nodes[3 * p.a + c], l += d[c] * d[c];
        l = sqrt(l);
        for (int c = 0; c < 3; c++)
            da += d[c] / l * nr[3 * p.a + c], db += d[c] / l * nr[3 * p.b + c];
        sc += fabs(da) + fabs(db);
    }
    free(nr);
    return sc;
}

static void test_likelihoods(void **state)
{
    (void)state;
    const char *ex[] = {"examples/arch.obj", "examples/hypercube.off", "examples/torus.off"};
    for (int k = 0; k < 3; k++) {
        for (int planes = 0; planes < 2; planes++) {
            tg_mesh m = {0};
            load(ex[k], &m);
            double len[4], nsc[4];
            for (int l = 0; l < 4; l++) {
                tg_connect_options o = opts();
                o.no_planes = !planes;
                o.likelihood = (tg_likelihood)l;
                o.cone_weight = 0; /* the likelihood alone: its orderings below */
                tg_connect_result r;
                run(&m, &o, &r);
                assert_true(r.feasible);
                assert_int_equal(r.ilp_outcome, TG_ILP_OPTIMAL);
                assert_matching(&r.structure);
                len[l] = strut_length(&r.structure);
                nsc[l] = normal_score(&r.structure, &r);
                tg_connect_result_free(&r);
            }
            if (!(len[TG_LIKE_MIN_LENGTH] <= len[TG_LIKE_MAX_LENGTH] + 1e-9))
                fail_msg("%s planes %d: min-length total %g > max-length total %g", ex[k], planes,
                         len[0], len[1]);
            if (!planes) {
                assert_true(len[TG_LIKE_MIN_LENGTH] <= len[TG_LIKE_RANDOM] + 1e-9);
                assert_true(len[TG_LIKE_RANDOM] <= len[TG_LIKE_MAX_LENGTH] + 1e-9);
                assert_true(nsc[TG_LIKE_NORMAL] >= nsc[TG_LIKE_MIN_LENGTH] - 1e-9);
                assert_true(nsc[TG_LIKE_NORMAL] >= nsc[TG_LIKE_MAX_LENGTH] - 1e-9);
            }
            tg_mesh_free(&m);
        }
    }
}

/* tg_cone_margins on hand-computed cones, and its sign against an independent test: with
 * three cables, the strut lies inside their cone iff its coordinates in their basis
 * (Cramer's rule) are all positive. */
static void cone_dirs(double *u, int k, const double (*d)[3])
{
    for (int a = 0; a < k; a++) {
        double l = sqrt(d[a][0] * d[a][0] + d[a][1] * d[a][1] + d[a][2] * d[a][2]);
        for (int t = 0; t < 3; t++)
            u[3 * a + t] = d[a][t] / l;
    }
}

static double det3(const double *a, const double *b, const double *c)
{
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
}

static void test_cone_margins(void **state)
{
    (void)state;
    double u[3 * 8], m[8];
    const double r3 = 1 / sqrt(3.0);
    /* cables along the axes: the cone is the positive octant, facets the coordinate planes */
    const double oct_in[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    cone_dirs(u, 4, oct_in);
    tg_cone_margins(u, 4, m);
    assert_true(fabs(m[3] - r3) < 1e-12); /* (1,1,1): sin of its angle to each facet */
    /* e1 as the strut, cables e2, e3, (1,1,1): e1 = (1,1,1) - e2 - e3 needs two negative
     * tensions; the facets through (1,1,1) and e2 or e3 have inward normals (-1,0,1)/sqrt 2
     * and (-1,1,0)/sqrt 2 */
    assert_true(fabs(m[0] + 1 / sqrt(2.0)) < 1e-12);
    const double oct_out[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 1, 1}};
    cone_dirs(u, 4, oct_out);
    tg_cone_margins(u, 4, m);
    assert_true(fabs(m[3] + r3) < 1e-12); /* outside the x >= 0 facet by its sine */
    /* six half-axes and a seventh direction: without e1 the six others ... */
    const double star[7][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},
                               {0, 0, 1}, {0, 0, -1}, {1, 1, 1}};
    cone_dirs(u, 6, star);
    tg_cone_margins(u, 6, m);
    assert_true(fabs(m[0] + 1) < 1e-12); /* ... span the half-space x <= 0: e1 points away */
    cone_dirs(u, 7, star);
    tg_cone_margins(u, 7, m);
    /* with (1,1,1) the others span space when the strut is e1, e2, e3 or (1,1,1): no
     * facet, margin 1; without -e1 they all have x >= 0, so -e1 points straight out */
    for (int a = 0; a < 7; a++)
        assert_true(m[a] == (a == 1 || a == 3 || a == 5 ? -1 : 1));
    /* cables in one plane: a cone without interior; the strut is outside whatever it is */
    const double flat[4][3] = {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}, {0.1, 0.2, 1}};
    cone_dirs(u, 4, flat);
    tg_cone_margins(u, 4, m);
    assert_true(m[3] <= 0);
    /* random strut and three cables: the sign agrees with the cable basis coordinates */
    tg_rng g;
    tg_rng_seed(&g, 7);
    int inside = 0;
    for (int trial = 0; trial < 2000; trial++) {
        double d[4][3];
        for (int a = 0; a < 4; a++)
            for (int t = 0; t < 3; t++)
                d[a][t] = tg_rng_normal(&g);
        cone_dirs(u, 4, (const double(*)[3])d);
        tg_cone_margins(u, 4, m);
        const double *c0 = u, *c1 = u + 3, *c2 = u + 6, *s = u + 9;
        double D = det3(c0, c1, c2);
        if (fabs(D) < 1e-6) continue;
        double t0 = det3(s, c1, c2) / D, t1 = det3(c0, s, c2) / D, t2 = det3(c0, c1, s) / D;
        int in = t0 > 0 && t1 > 0 && t2 > 0;
        if (fabs(t0) < 1e-9 || fabs(t1) < 1e-9 || fabs(t2) < 1e-9) continue;
        if (in != (m[3] > 0))
            fail_msg("trial %d: margin %g but basis coordinates %g %g %g", trial, m[3], t0, t1, t2);
        inside += in;
    }
    assert_true(inside > 100 && inside < 1900); /* both answers were exercised */
}

/* The cone penalty (connect.h, cone_weight) on the bench's 30-seed arch
 * (tests/data/arch30.off: `tools/gen_examples.py bench DIR arch30`): the count the result reports
 * is recomputed from the structure (every kept edge is a strut or a cable); a large weight
 * chooses no more struts outside their cones than the likelihood alone, and among those the
 * worst margin is no worse. */
static void strut_cone_stats(const tg_structure *s, int *outside, double *worst)
{
    int n = s->n_nodes, E = s->n_struts + s->n_cables;
    double *u = malloc(sizeof(double) * 3 * (size_t)E), *m = malloc(sizeof(double) * (size_t)E);
    int *id = malloc(sizeof(int) * (size_t)E);
    double *margin = malloc(sizeof(double) * (size_t)s->n_struts);
    for (int k = 0; k < s->n_struts; k++)
        margin[k] = 1;
    for (int i = 0; i < n; i++) {
        int k = 0;
        for (int e = 0; e < E; e++) {
            tg_pair p = e < s->n_struts ? s->struts[e] : s->cables[e - s->n_struts];
            if (p.a != i && p.b != i) continue;
            int j = p.a == i ? p.b : p.a;
            double l = 0;
            for (int t = 0; t < 3; t++) {
                u[3 * k + t] = s->nodes[3 * j + t] - s->nodes[3 * i + t];
                l += u[3 * k + t] * u[3 * k + t];
            }
            for (int t = 0; t < 3; t++)
                u[3 * k + t] /= sqrt(l);
            id[k++] = e;
        }
        tg_cone_margins(u, k, m);
        for (int a = 0; a < k; a++)
            if (id[a] < s->n_struts && m[a] < margin[id[a]]) margin[id[a]] = m[a];
    }
    *outside = 0;
    *worst = 1;
    for (int k = 0; k < s->n_struts; k++) {
        *outside += !(margin[k] > 0);
        *worst = fmin(*worst, margin[k]);
    }
    free(u), free(m), free(id), free(margin);
}

/* Warm planes (tg_connect_options.warm_planes): every plane that splits the seeds is a valid
 * row of constraint (1), so a second solve started from the first one's planes has the same
 * optimum, needs fewer rounds of the plane loop (arch30: 4 rounds cold), and reports the
 * planes taken; planes that split no seed, or that are not finite, are skipped and leave the
 * run as it was without them (same struts, same rounds: the random stream is untouched). */
static void test_warm_planes(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("tests/data/arch30.off", &m);
    tg_connect_options o = opts();
    tg_connect_result r1, r2, r3;
    run(&m, &o, &r1);
    assert_true(r1.feasible);
    assert_int_equal(r1.ilp_outcome, TG_ILP_OPTIMAL);
    assert_int_equal(r1.planes_warm, 0);
    assert_true(r1.rounds >= 2);
    assert_non_null(r1.planes);
    /* the planes are unit normals and offsets that split the seeds */
    for (int q = 0; q < r1.planes_used; q++) {
        const double *w = r1.planes + 4 * q;
        assert_float_equal(w[0] * w[0] + w[1] * w[1] + w[2] * w[2], 1.0, 1e-12);
    }
    tg_connect_options o2 = o;
    o2.warm_planes = r1.planes;
    o2.n_warm_planes = r1.planes_used;
    run(&m, &o2, &r2);
    assert_true(r2.feasible);
    assert_int_equal(r2.ilp_outcome, TG_ILP_OPTIMAL);
    assert_int_equal(r2.planes_warm, r1.planes_used);
    assert_true(r2.planes_used >= r1.planes_used);
    assert_float_equal(r2.objective, r1.objective, 1e-9);
    assert_true(r2.rounds < r1.rounds);
    assert_int_equal(r2.planes_violated_final, 0);
    assert_matching(&r2.structure);
    assert_planes_crossed(&r2.structure, 77);
    /* junk: a plane past every seed, one through none (zero normal), a NaN */
    double junk[12] = {0, 0, 1, 1e9, 0, 0, 0, 0, NAN, 0, 0, 0};
    tg_connect_options o3 = o;
    o3.warm_planes = junk;
    o3.n_warm_planes = 3;
    run(&m, &o3, &r3);
    assert_int_equal(r3.planes_warm, 0);
    assert_int_equal(r3.rounds, r1.rounds);
    assert_int_equal(r3.planes_used, r1.planes_used);
    assert_int_equal(r3.structure.n_struts, r1.structure.n_struts);
    for (int k = 0; k < r1.structure.n_struts; k++) {
        assert_int_equal(r3.structure.struts[k].a, r1.structure.struts[k].a);
        assert_int_equal(r3.structure.struts[k].b, r1.structure.struts[k].b);
    }
    tg_connect_result_free(&r1);
    tg_connect_result_free(&r2);
    tg_connect_result_free(&r3);
    tg_mesh_free(&m);
}

static void test_cone_weight(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("tests/data/arch30.off", &m);
    int out[2];
    double worst[2];
    for (int w = 0; w < 2; w++) {
        tg_connect_options o = opts();
        o.cone_weight = w ? 100 : 0;
        tg_connect_result r;
        run(&m, &o, &r);
        assert_true(r.feasible);
        assert_matching(&r.structure);
        strut_cone_stats(&r.structure, &out[w], &worst[w]);
        assert_int_equal(r.struts_outside_cone, out[w]);
        assert_int_equal(r.cone_bare_nodes, 0);
        tg_connect_result_free(&r);
    }
    /* measured: the likelihood alone takes one strut clearly outside (margin -0.059) */
    assert_true(worst[0] < -0.01);
    assert_true(out[1] <= out[0]);
    assert_true(worst[1] > worst[0]);
    assert_true(worst[1] > -1e-4); /* measured: -1.9e-6, struts on their cones' boundary */
    tg_connect_options o = opts();
    o.cone_weight = -1;
    tg_connect_result r;
    tg_error err = {0};
    assert_int_equal(tg_connect(&m, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "cone-weight"));
    tg_mesh_free(&m);
}

static void test_random_seeded(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("examples/hypercube.off", &m);
    char *txt[3];
    uint64_t sd[3] = {7, 7, 8};
    for (int k = 0; k < 3; k++) {
        tg_connect_options o = opts();
        o.likelihood = TG_LIKE_RANDOM;
        o.seed = sd[k];
        tg_connect_result r;
        run(&m, &o, &r);
        assert_true(r.feasible);
        size_t len;
        tg_error err = {0};
        assert_int_equal(tg_structure_to_json(&r.structure, &txt[k], &len, &err), TG_OK);
        tg_connect_result_free(&r);
    }
    assert_string_equal(txt[0], txt[1]);
    assert_true(strcmp(txt[0], txt[2]) != 0);
    for (int k = 0; k < 3; k++)
        free(txt[k]);
    tg_mesh_free(&m);
}

static void test_both_solvers_agree(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("examples/arch.obj", &m);
    double obj[2];
    for (int s = 0; s < 2; s++) {
        tg_connect_options o = opts();
        o.no_planes = 1;
        o.solver = s ? TG_ILP_CBC : TG_ILP_GLPK;
        tg_connect_result r;
        run(&m, &o, &r);
        assert_int_equal(r.ilp_outcome, TG_ILP_OPTIMAL);
        assert_true(r.gap <= 1e-9);
        obj[s] = r.objective;
        tg_connect_result_free(&r);
    }
    assert_true(fabs(obj[0] - obj[1]) < 1e-7);
    tg_mesh_free(&m);
}

static const char *PYRAMID = "OFF\n5 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0.8\n"
                             "3 0 2 1\n3 0 3 2\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";

static void test_odd(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(tg_mesh_parse(&m, PYRAMID, strlen(PYRAMID), TG_MESH_OFF, "p.off", NULL, &err),
                     TG_OK);
    tg_connect_options o = opts();
    o.no_hull = 1;   /* five points: every edge is on the hull */
    o.no_planes = 1; /* two struts can always be split by a plane: this tests the odd fix */
    tg_connect_result r;
    assert_int_equal(tg_connect(&m, &o, &r, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "5 seeds"));
    assert_non_null(strstr(err.msg, "even number"));
    assert_non_null(strstr(err.msg, "--odd"));
    o.odd = TG_ODD_DROP;
    run(&m, &o, &r);
    assert_int_equal(r.n_seeds, 4);
    assert_int_equal(r.odd_action, 1);
    assert_non_null(strstr(r.notes, "dropped vertex"));
    assert_true(r.feasible);
    assert_matching(&r.structure);
    tg_connect_result_free(&r);
    o.odd = TG_ODD_SPLIT;
    run(&m, &o, &r);
    assert_int_equal(r.n_seeds, 6);
    assert_int_equal(r.odd_action, 2);
    assert_non_null(strstr(r.notes, "split the longest edge"));
    assert_true(r.feasible);
    assert_matching(&r.structure);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

static void test_broken_meshes(void **state)
{
    (void)state;
    const char *open = "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n";
    const char *flip =
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
    const char *txt[] = {open, flip};
    const char *frag[] = {"the mesh is open: 3 open", "misoriented"};
    for (int k = 0; k < 2; k++) {
        tg_mesh m = {0};
        tg_error err = {0};
        assert_int_equal(
            tg_mesh_parse(&m, txt[k], strlen(txt[k]), TG_MESH_OFF, "b.off", NULL, &err), TG_OK);
        tg_connect_options o = opts();
        tg_connect_result r;
        assert_int_equal(tg_connect(&m, &o, &r, &err), TG_ERR_INVALID);
        if (!strstr(err.msg, frag[k])) fail_msg("message '%s' lacks '%s'", err.msg, frag[k]);
        tg_mesh_free(&m);
    }
}

/* A bow tie (every edge fine, one vertex joining two fans) is refused by the library, which
 * never repairs (the CLI does, see connect_args.c); two separate closed pieces are a verdict
 * (no tensegrity is one connected structure there), found before any ILP. */
static void test_bow_tie_and_pieces(void **state)
{
    (void)state;
    const char *bow = "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 5 6\n3 0 6 4\n"
                      "3 4 6 5\n";
    tg_mesh m = {0};
    tg_error err = {0};
    assert_int_equal(tg_mesh_parse(&m, bow, strlen(bow), TG_MESH_OFF, "b.off", NULL, &err), TG_OK);
    tg_connect_options o = opts();
    tg_connect_result r;
    assert_int_equal(tg_connect(&m, &o, &r, &err), TG_ERR_INVALID);
    if (!strstr(err.msg, "1 non-manifold vertices")) fail_msg("message '%s'", err.msg);
    tg_mesh_free(&m);
    /* two octahedra 3 apart */
    char txt[1024];
    int len = snprintf(txt, sizeof txt, "OFF\n12 16 0\n");
    for (int b = 0; b < 2; b++)
        for (int k = 0; k < 6; k++)
            len += snprintf(txt + len, sizeof txt - (size_t)len, "%d %d %d\n",
                            (k == 0) - (k == 1) + 3 * b, (k == 2) - (k == 3), (k == 4) - (k == 5));
    static const int F[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (int b = 0; b < 2; b++)
        for (int f = 0; f < 8; f++)
            len += snprintf(txt + len, sizeof txt - (size_t)len, "3 %d %d %d\n", F[f][0] + 6 * b,
                            F[f][1] + 6 * b, F[f][2] + 6 * b);
    assert_int_equal(tg_mesh_parse(&m, txt, (size_t)len, TG_MESH_OFF, "two.off", NULL, &err),
                     TG_OK);
    tg_mesh_report c;
    tg_mesh_check(&m, &c, NULL);
    assert_int_equal(c.open_edges + c.misoriented_edges + c.nonmanifold_verts, 0);
    o = opts();
    o.hops = 8;
    run(&m, &o, &r);
    assert_int_equal(r.feasible, 0);
    assert_int_equal(r.infeasible_stage, 5);
    if (!strstr(r.why, "fall into 2 separate pieces")) fail_msg("why '%s'", r.why);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

static void test_infeasible_explained(void **state)
{
    (void)state;
    tg_error err = {0};
    /* a tetrahedron: every edge is a hull edge, so no strut is admissible */
    const char *tet =
        "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
    tg_mesh m = {0};
    assert_int_equal(tg_mesh_parse(&m, tet, strlen(tet), TG_MESH_OFF, "t.off", NULL, &err), TG_OK);
    tg_connect_options o = opts();
    tg_connect_result r;
    run(&m, &o, &r);
    assert_false(r.feasible);
    assert_null(r.structure.nodes);
    if (!strstr(r.why, "convex-hull edge' makes it infeasible")) fail_msg("why: %s", r.why);
    assert_int_equal(r.infeasible_stage, 1);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
    /* a 3x2x1 box of unit squares: admissible struts cross exactly, so the distance alone
     * is in the way (stage 2, design.h's distance fallback); without it, struts exist */
    assert_int_equal(tg_mesh_read(&m, "tests/data/box3x2x1.off", TG_MESH_AUTO, NULL, &err), TG_OK);
    o = opts();
    run(&m, &o, &r);
    assert_false(r.feasible);
    assert_int_equal(r.infeasible_stage, 2);
    assert_true(r.conflict_distance > 0);
    /* seeds a unit apart, far more than d: crossing struts are the cause, not close seeds */
    assert_int_equal(r.close_seed_a, -1);
    if (strstr(r.why, "are only")) fail_msg("why: %s", r.why);
    tg_connect_result_free(&r);
    {
        /* the same box squashed to a slab 0.01 thick (diagonal 3.6, d = 0.036): the seeds
         * above and below each other are closer than d, so no assignment keeps their struts
         * d apart; the diagnosis names the closest two */
        tg_mesh slab = {0};
        assert_int_equal(tg_mesh_read(&slab, "tests/data/box3x2x1.off", TG_MESH_AUTO, NULL, &err),
                         TG_OK);
        for (int i = 0; i < slab.n_verts; i++)
            slab.v[3 * i + 2] *= 0.01;
        run(&slab, &o, &r);
        assert_false(r.feasible);
        assert_int_equal(r.infeasible_stage, 2);
        assert_true(r.close_seed_a >= 0 && r.close_seed_b > r.close_seed_a);
        const double *pa = slab.v + 3 * r.close_seed_a, *pb = slab.v + 3 * r.close_seed_b;
        double dd = sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                         (pa[2] - pb[2]) * (pa[2] - pb[2]));
        assert_float_equal(r.close_seed_distance, 0.01, 1e-12);
        assert_float_equal(dd, 0.01, 1e-12);
        assert_true(r.close_seed_distance < r.conflict_distance);
        char want[64];
        snprintf(want, sizeof want, "seeds %d (", r.close_seed_a);
        if (!strstr(r.why, want) || !strstr(r.why, "are only 0.01 apart") ||
            !strstr(r.why, "--min-strut-distance below 0.01"))
            fail_msg("why: %s", r.why);
        tg_connect_result_free(&r);
        /* below that distance the seeds are no longer to blame (the slab's struts still
         * cross exactly, like the box's) */
        o.min_strut_distance = 0.005;
        run(&slab, &o, &r);
        assert_false(r.feasible);
        assert_int_equal(r.infeasible_stage, 2);
        assert_int_equal(r.close_seed_a, -1);
        if (strstr(r.why, "are only")) fail_msg("why: %s", r.why);
        tg_connect_result_free(&r);
        tg_mesh_free(&slab);
    }
    o.min_strut_distance = 0;
    run(&m, &o, &r);
    assert_true(r.feasible);
    assert_int_equal(r.infeasible_stage, -1);
    assert_int_equal(r.structure.n_struts, 12);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
    /* a cloud whose 1-nearest-neighbour graph is a star: connected, no perfect matching */
    const char *star4 = "0 0 0\n1 0 0\n0 1.1 0\n0 0 1.2\n";
    assert_int_equal(tg_mesh_parse(&m, star4, strlen(star4), TG_MESH_XYZ, "s.xyz", NULL, &err),
                     TG_OK);
    o = opts();
    o.cloud = 1;
    o.knn = 1;
    o.no_hull = 1;
    run(&m, &o, &r);
    assert_false(r.feasible);
    if (!strstr(r.why, "has no perfect matching") || !strstr(r.why, "--knn"))
        fail_msg("why: %s", r.why);
    assert_int_equal(r.infeasible_stage, 0);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
    /* the star plus a far pair: two pieces, said before any ILP */
    const char *star = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n5 5 5.5\n";
    assert_int_equal(tg_mesh_parse(&m, star, strlen(star), TG_MESH_XYZ, "s.xyz", NULL, &err),
                     TG_OK);
    run(&m, &o, &r);
    assert_false(r.feasible);
    if (!strstr(r.why, "fall into 2 separate pieces") || !strstr(r.why, "--knn"))
        fail_msg("why: %s", r.why);
    assert_int_equal(r.infeasible_stage, 5);
    tg_connect_result_free(&r);
    o.knn = 5;
    o.no_planes = 1; /* 3 struts, one far away: a plane always separates it */
    run(&m, &o, &r);
    assert_true(r.feasible);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

/* A point cloud (the arch's vertices) with a collision box in the opening under the arch:
 * no member may meet the box, and some candidate edges must have been pruned. */
static void test_cloud_collision(void **state)
{
    (void)state;
    tg_mesh m = {0}, box = {0};
    load("examples/arch.obj", &m);
    const char *bx =
        "OFF\n8 12 0\n-0.4 -1 0\n0.4 -1 0\n0.4 1 0\n-0.4 1 0\n-0.4 -1 0.5\n0.4 -1 0.5\n"
        "0.4 1 0.5\n-0.4 1 0.5\n3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
        "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
    tg_error err = {0};
    assert_int_equal(tg_mesh_parse(&box, bx, strlen(bx), TG_MESH_OFF, "box.off", NULL, &err),
                     TG_OK);
    tg_connect_options o = opts();
    o.cloud = 1;
    o.knn = 16;
    o.collision = &box;
    tg_connect_result r;
    run(&m, &o, &r);
    assert_true(r.edges_pruned > 0);
    if (!r.feasible) fail_msg("infeasible: %s", r.why);
    assert_matching(&r.structure);
    assert_planes_crossed(&r.structure, 99);
    tg_geom_tree *t = NULL;
    assert_int_equal(tg_geom_tree_new(box.v, box.n_verts, box.tri, box.n_tris, &t, &err), TG_OK);
    for (int k = 0; k < tg_structure_n_members(&r.structure); k++) {
        tg_pair p = tg_structure_member(&r.structure, k);
        int hit = 1;
        tg_geom_segment_hits(t, r.structure.nodes + 3 * p.a, r.structure.nodes + 3 * p.b, &hit,
                             &err);
        assert_false(hit);
    }
    tg_geom_tree_free(t);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
    tg_mesh_free(&box);
}

/* Seeds on one plane have no strut anywhere (every edge a hull edge): refused up front
 * with that said, not as an infeasible ILP; every third lifted by 3e-3 (7e-4 of the grid's
 * diagonal), the same seeds get past the check (the thin slabs of test_design design). */
static void test_flat_seeds(void **state)
{
    (void)state;
    char text[2048];
    for (int lift = 0; lift < 2; lift++) {
        int at = 0;
        for (int i = 0; i < 16; i++)
            at += snprintf(text + at, sizeof text - (size_t)at, "%d %d %g\n", i % 4, i / 4,
                           lift && i % 3 == 0 ? 3e-3 : 0.0);
        tg_mesh m = {0};
        tg_error err = {0};
        assert_int_equal(tg_mesh_parse(&m, text, strlen(text), TG_MESH_XYZ, "flat.xyz", NULL, &err),
                         TG_OK);
        tg_connect_options o = opts();
        o.cloud = 1;
        tg_connect_result r;
        tg_status st = tg_connect(&m, &o, &r, &err);
        if (!lift) {
            assert_int_equal(st, TG_ERR_INVALID);
            assert_non_null(strstr(err.msg, "the 16 seeds lie on one plane"));
        } else {
            assert_int_equal(st, TG_OK); /* feasible or not, no longer refused as flat */
            tg_connect_result_free(&r);
        }
        tg_mesh_free(&m);
    }
}

/* The collision test is "goes through the obstacle": for the closed unit cube a segment
 * from a seed on a face outwards, or along a face, is no hit, a chord through the cube or a
 * segment crossing it is; for the same cube without its top (open: no solid) a crossing
 * of the surface away from the end points is a hit, a contact at an end point or along a
 * face is not. (The old test, "meets the surface anywhere", pruned every edge of a seed
 * lying on the obstacle.) */
static void test_collision_semantics(void **state)
{
    (void)state;
    const double v[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    const int tri[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                         1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
    struct {
        double p[3], q[3];
        int closed_hit, open_hit;
    } cases[] = {
        {{1, 0.5, 0.5}, {2, 0.5, 0.5}, 0, 0},    /* from a seed on a side, outwards */
        {{1, 0.2, 0.2}, {1, 0.8, 0.7}, 0, 0},    /* along a side face */
        {{0, 0.5, 0.5}, {1, 0.5, 0.5}, 1, 0},    /* seed to seed through the solid */
        {{-1, 0.5, 0.5}, {2, 0.5, 0.5}, 1, 1},   /* crossing it */
        {{-1, 2, 0.5}, {2, 2, 0.5}, 0, 0},       /* passing by */
        {{0.5, 0.5, 0.5}, {0.5, 0.5, 3}, 1, 0},  /* from inside out through the top */
        {{0.5, 0.5, 0.5}, {0.5, 0.5, -1}, 1, 1}, /* from inside out through the bottom */
    };
    tg_error err = {0};
    for (int open = 0; open < 2; open++) {
        tg_geom_tree *t = NULL;
        /* open: drop the two top triangles (the second pair) */
        int tt[36], nt = 0;
        for (int f = 0; f < 12; f++) {
            if (open && (f == 2 || f == 3)) continue;
            memcpy(tt + 3 * nt++, tri + 3 * f, sizeof(int) * 3);
        }
        assert_int_equal(tg_geom_tree_new(v, 8, tt, nt, &t, &err), TG_OK);
        for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
            int hit = -1;
            assert_int_equal(tg_geom_segment_hits(t, cases[c].p, cases[c].q, &hit, &err), TG_OK);
            int want = open ? cases[c].open_hit : cases[c].closed_hit;
            if (hit != want)
                fail_msg("%s cube, case %d: hit %d, expected %d", open ? "open" : "closed", (int)c,
                         hit, want);
        }
        if (open) {
            int side = 0;
            const double m[3] = {0.5, 0.5, 0.5};
            assert_int_equal(tg_geom_point_side(t, m, &side, &err), TG_ERR_INVALID);
        }
        tg_geom_tree_free(t);
    }
}

/* A tiny time limit still returns the greedy incumbent, never nothing, when it is complete. */
static void test_time_limit_keeps_incumbent(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("examples/arch.obj", &m);
    tg_connect_options o = opts();
    o.time_limit = 1e-6;
    tg_connect_result r;
    run(&m, &o, &r);
    assert_true(r.greedy_incumbent);
    assert_true(r.feasible);
    assert_true(r.wall_guard_hit);
    assert_matching(&r.structure);
    assert_no_hull_strut(&r.structure);
    assert_min_distance(&r.structure, diag_of(&r.structure) / 100);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

static void test_decimate(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("examples/torus.off", &m);
    tg_mesh d = {0};
    tg_error err = {0};
    int genus = -1;
    assert_int_equal(tg_geom_decimate(m.v, m.n_verts, m.tri, m.n_tris, 24, &d.v, &d.n_verts, &d.tri,
                                      &d.n_tris, &genus, &err),
                     TG_OK);
    assert_int_equal(genus, 1); /* a torus stays one */
    assert_true(d.n_verts < m.n_verts);
    assert_true(d.n_verts >= 20 && d.n_verts <= 28);
    tg_mesh_report c;
    tg_mesh_check(&d, &c, NULL);
    assert_true(tg_mesh_report_closed(&c));
    tg_mesh_free(&d);
    tg_mesh_free(&m);
}

/* A 240-seed torus (24 x 10): 1e5+ conflicting pairs, so constraint (3) goes in lazily;
 * the result must still meet every pair. */
static void test_lazy_conflicts(void **state)
{
    (void)state;
    int n = 24, k = 10;
    tg_mesh m = {0};
    m.n_verts = n * k;
    m.n_tris = 2 * n * k;
    m.v = malloc(sizeof(double) * 3 * (size_t)m.n_verts);
    m.tri = malloc(sizeof(int) * 3 * (size_t)m.n_tris);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < k; j++) {
            double u = 2 * M_PI * i / n, t = 2 * M_PI * j / k + M_PI / k;
            double *p = m.v + 3 * (i * k + j);
            p[0] = (1 + 0.35 * cos(t)) * cos(u);
            p[1] = (1 + 0.35 * cos(t)) * sin(u);
            p[2] = 0.35 * sin(t);
            int a = i * k + j, b = ((i + 1) % n) * k + j, c = ((i + 1) % n) * k + (j + 1) % k,
                d = i * k + (j + 1) % k;
            int *f = m.tri + 6 * (i * k + j);
            f[0] = a, f[1] = b, f[2] = c, f[3] = a, f[4] = c, f[5] = d;
        }
    tg_connect_options o = opts();
    tg_connect_result r;
    run(&m, &o, &r);
    if (!r.feasible) fail_msg("infeasible: %s", r.why);
    assert_true(r.conflict_pairs > TG_CONNECT_EAGER_CONFLICTS);
    assert_true(r.conflict_rows < r.conflict_pairs);
    assert_matching(&r.structure);
    assert_no_hull_strut(&r.structure);
    assert_min_distance(&r.structure, diag_of(&r.structure) / 100);
    assert_planes_crossed(&r.structure, 240);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

/* tests/data/hooked_tube20.off (tools/gen_examples.py hooked-tube): a thin arch tube whose
 * feet end in apexes pointing inwards. Each apex sees only its own ring's 3 seeds without
 * leaving the tube: 3 candidate edges, one short of what form-finding needs. Connect admits the
 * shortest pruned edge at each as a cable: checked here against the mesh (it leaves it), the
 * structure (every node 4 members, never a strut) and the count said. Planes, hull edges and strut
 * distance off: the tube is too thin for them, and none of them touches cables. */
static void test_outside_cables(void **state)
{
    (void)state;
    tg_mesh m = {0};
    load("tests/data/hooked_tube20.off", &m);
    tg_connect_options o = opts();
    o.no_planes = 1;
    o.no_hull = 1;
    o.min_strut_distance = 0;
    tg_connect_result r;
    run(&m, &o, &r);
    assert_true(r.feasible);
    assert_int_equal(r.outside_nodes, 2);
    assert_int_equal(r.outside_cables, 2);
    assert_non_null(strstr(r.notes, "leave the mesh were admitted"));
    const tg_structure *s = &r.structure;
    assert_int_equal(s->n_cables, r.edges_kept - s->n_struts + r.outside_cables);
    int *deg = calloc((size_t)s->n_nodes, sizeof(int));
    assert_non_null(deg);
    for (int k = 0; k < s->n_struts; k++)
        deg[s->struts[k].a]++, deg[s->struts[k].b]++;
    for (int k = 0; k < s->n_cables; k++)
        deg[s->cables[k].a]++, deg[s->cables[k].b]++;
    for (int i = 0; i < s->n_nodes; i++)
        if (deg[i] < TG_MIN_NODE_DEGREE) fail_msg("node %d has %d members", i, deg[i]);
    /* the admitted ones: the last cables, each at an apex (the mesh's last two vertices),
     * outside the mesh, and no strut joins the same pair */
    tg_geom_tree *tree = NULL;
    tg_error err = {0};
    assert_int_equal(tg_geom_tree_new(m.v, m.n_verts, m.tri, m.n_tris, &tree, &err), TG_OK);
    for (int q = s->n_cables - r.outside_cables; q < s->n_cables; q++) {
        tg_pair c = s->cables[q];
        assert_true(c.a >= 18 || c.b >= 18);
        int inside = 1;
        assert_int_equal(
            tg_geom_segment_inside(tree, s->nodes + 3 * c.a, s->nodes + 3 * c.b, &inside, &err),
            TG_OK);
        assert_false(inside);
        for (int k = 0; k < s->n_struts; k++)
            assert_false((s->struts[k].a == c.a && s->struts[k].b == c.b) ||
                         (s->struts[k].a == c.b && s->struts[k].b == c.a));
    }
    tg_geom_tree_free(tree);
    free(deg);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_segment_distance),
        cmocka_unit_test(test_examples_all_constraints),
        cmocka_unit_test(test_thin_part_pruning),
        cmocka_unit_test(test_density_cap),
        cmocka_unit_test(test_symmetry),
        cmocka_unit_test(test_likelihoods),
        cmocka_unit_test(test_cone_margins),
        cmocka_unit_test(test_cone_weight),
        cmocka_unit_test(test_random_seeded),
        cmocka_unit_test(test_both_solvers_agree),
        cmocka_unit_test(test_odd),
        cmocka_unit_test(test_broken_meshes),
        cmocka_unit_test(test_infeasible_explained),
        cmocka_unit_test(test_bow_tie_and_pieces),
        cmocka_unit_test(test_cloud_collision),
        cmocka_unit_test(test_flat_seeds),
        cmocka_unit_test(test_collision_semantics),
        cmocka_unit_test(test_time_limit_keeps_incumbent),
        cmocka_unit_test(test_decimate),
        cmocka_unit_test(test_lazy_conflicts),
        cmocka_unit_test(test_warm_planes),
        cmocka_unit_test(test_outside_cables),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
