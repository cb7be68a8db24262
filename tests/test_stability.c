/* test_stability.c: verdicts of stability.c against known answers. */
#include "test_util.h"

#include <dlfcn.h>

#include "gen.h"
#include "linalg.h"
#include "stability.h"
#include "structure.h"
#include "tg_tol.h"
#include "util.h"

#define DEG (M_PI / 180.0)

static void check(const tg_structure *s, tg_stability *r)
{
    tg_error err = {0};
    tg_stability_options o = {0};
    o.seed = 42;
    if (tg_stability_check(s, &o, r, &err) != TG_OK) fail_msg("check failed: %s", err.msg);
}

static void test_prism_stable_twist_is_super_stable(void **state)
{
    (void)state;
    for (int n = 3; n <= 8; n++) {
        tg_structure s = {0};
        tg_error err = {0};
        assert_int_equal(tg_gen_prism(&s, n, tg_gen_prism_stable_twist(n), 1.0, 1.0, &err), TG_OK);
        tg_stability r;
        check(&s, &r);
        /* 4n members <= 3(2n) - 6: never first-order rigid, yet super stable. */
        assert_false(r.rigid);
        assert_false(r.rigid_rw);
        assert_true(r.proper_stress);
        assert_true(r.super_stable);
        assert_true(r.prestress_stable);
        assert_int_equal(r.omega_nullity, 4);
        assert_int_equal(r.cls, TG_CLASS_SUPER_STABLE);
        assert_non_null(r.flex);
        /* the self-stress: every cable in tension, every strut compressed, max cable 1 */
        double cmax = 0;
        for (int k = 0; k < r.n_members; k++) {
            if (k < s.n_struts)
                assert_true(r.stress[k] < 0);
            else {
                assert_true(r.stress[k] > 0);
                cmax = fmax(cmax, r.stress[k]);
            }
        }
        assert_true(fabs(cmax - 1.0) < 1e-12);
        tg_stability_free(&r);
        /* two degrees off: no sign-correct self-stress, certified unstable */
        for (int sg = -1; sg <= 1; sg += 2) {
            assert_int_equal(
                tg_gen_prism(&s, n, tg_gen_prism_stable_twist(n) + sg * 2 * DEG, 1.0, 1.0, &err),
                TG_OK);
            check(&s, &r);
            assert_false(r.any_proper_stress);
            assert_false(r.proper_stress);
            assert_int_equal(r.cls, TG_CLASS_UNSTABLE);
            tg_stability_free(&r);
        }
        tg_structure_free(&s);
    }
}

/* Smallest singular value squared of the rigidity matrix R (m x 3n), via R R^T. */
static double sigma_min_sq(const tg_structure *s)
{
    int m = tg_structure_n_members(s), n = s->n_nodes;
    double *rr = calloc((size_t)m * 3 * (size_t)n, sizeof(double));
    for (int k = 0; k < m; k++) {
        tg_pair p = tg_structure_member(s, k);
        double d[3], l = 0;
        for (int c = 0; c < 3; c++) {
            d[c] = s->nodes[3 * p.a + c] - s->nodes[3 * p.b + c];
            l += d[c] * d[c];
        }
        l = sqrt(l);
        for (int c = 0; c < 3; c++) {
            rr[(size_t)k * 3 * n + 3 * p.a + c] = d[c] / l;
            rr[(size_t)k * 3 * n + 3 * p.b + c] = -d[c] / l;
        }
    }
    double *g = calloc((size_t)m * m, sizeof(double));
    for (int i = 0; i < m; i++)
        for (int j = 0; j < m; j++) {
            double v = 0;
            for (int c = 0; c < 3 * n; c++)
                v += rr[(size_t)i * 3 * n + c] * rr[(size_t)j * 3 * n + c];
            g[(size_t)j * m + i] = v;
        }
    double *w = malloc(sizeof(double) * (size_t)m);
    tg_error err = {0};
    assert_int_equal(tg_la_sym_eig(m, g, 0, w, &err), TG_OK);
    double r = w[0];
    free(rr);
    free(g);
    free(w);
    return r;
}

static void test_twist_sweep_finds_stable_twist(void **state)
{
    (void)state;
    for (int n = 3; n <= 6; n++) {
        double best = INFINITY, best_a = 0;
        /* A self-stress appears exactly where the member rows become dependent. */
        for (double a = 91.0; a <= 179.0; a += 0.02) {
            tg_structure s = {0};
            tg_error err = {0};
            assert_int_equal(tg_gen_prism(&s, n, a * DEG, 1.0, 1.0, &err), TG_OK);
            double v = sigma_min_sq(&s);
            if (v < best) {
                best = v;
                best_a = a;
            }
            tg_structure_free(&s);
        }
        double expect = 90.0 + 180.0 / n;
        if (fabs(best_a - expect) > 0.1)
            fail_msg("n=%d: sweep minimum at %.3f deg, expected %.3f", n, best_a, expect);
    }
}

/* Octahedron: 12 cables on its edges, 3 struts joining opposite vertices (pure), nodes
 * moved a little so that the struts do not meet. First-order rigid: a convex triangulated
 * polyhedron is infinitesimally rigid (Dehn) and the struts push against every cable. */
static void make_octahedron(tg_structure *s)
{
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(s, 6, 3, 12, &err), TG_OK);
    const double v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    memcpy(s->nodes, v, sizeof v);
    tg_gen_perturb(s, 0.01, 3);
    for (int k = 0; k < 3; k++)
        s->struts[k] = (tg_pair){2 * k, 2 * k + 1};
    int c = 0;
    for (int i = 0; i < 6; i++)
        for (int j = i + 1; j < 6; j++)
            if (i / 2 != j / 2) s->cables[c++] = (tg_pair){i, j};
    assert_int_equal(c, 12);
    assert_int_equal(tg_structure_validate(s, NULL, &err), TG_OK);
}

/* t = a copy of s without cable c (the last cable takes its place). */
static void copy_without_cable(tg_structure *t, const tg_structure *s, int c)
{
    tg_error err = {0};
    assert_int_equal(tg_structure_copy(t, s, &err), TG_OK);
    t->cables[c] = t->cables[t->n_cables - 1];
    t->n_cables--;
}

/* Eq. 5 (to tol) and Eq. 4 hold for the flex d of s (normalised coordinates). */
static void assert_d_flex(const tg_structure *s, const double *d, double tol)
{
    double b[3], l = tg_structure_diagonal(s);
    tg_structure_centroid(s, b);
    double dmax = 0;
    for (int i = 0; i < 3 * s->n_nodes; i++)
        dmax = fmax(dmax, fabs(d[i]));
    assert_true(dmax > 0.01); /* non-zero, not noise */
    for (int k = 0; k < tg_structure_n_members(s); k++) {
        tg_pair p = tg_structure_member(s, k);
        double dot = 0;
        for (int c = 0; c < 3; c++)
            dot += (s->nodes[3 * p.a + c] - s->nodes[3 * p.b + c]) / l *
                   (d[3 * p.a + c] - d[3 * p.b + c]);
        if (k < s->n_struts)
            assert_true(dot >= -tol);
        else
            assert_true(dot <= tol);
    }
    double tr[3] = {0, 0, 0}, rot[3] = {0, 0, 0};
    for (int i = 0; i < s->n_nodes; i++) {
        double q[3];
        for (int c = 0; c < 3; c++) {
            q[c] = (s->nodes[3 * i + c] - b[c]) / l;
            tr[c] += d[3 * i + c];
        }
        rot[0] += q[1] * d[3 * i + 2] - q[2] * d[3 * i + 1];
        rot[1] += q[2] * d[3 * i] - q[0] * d[3 * i + 2];
        rot[2] += q[0] * d[3 * i + 1] - q[1] * d[3 * i];
    }
    for (int c = 0; c < 3; c++) {
        assert_true(fabs(tr[c]) < 1e-7);
        assert_true(fabs(rot[c]) < 1e-7);
    }
}

/* ... for the flex of a check's result r. */
static void assert_flex_valid(const tg_structure *s, const tg_stability *r)
{
    assert_non_null(r->flex);
    assert_d_flex(s, r->flex, 1e-7);
}

static void test_overbraced_rigid_and_needed_cable(void **state)
{
    (void)state;
    tg_structure s = {0};
    make_octahedron(&s);
    tg_stability r;
    check(&s, &r);
    assert_true(r.rigid);
    assert_true(r.rigid_rw);
    assert_false(r.disagree);
    assert_int_equal(r.rigidity_rank, 12);
    assert_int_equal(r.cls, TG_CLASS_RIGID);
    assert_null(r.flex);
    tg_stability_free(&r);
    /* Removing a cable at a vertex of degree 4 leaves it unable to resist: find every
     * needed cable, there must be some, and each flex must satisfy Eq. 4 and 5. */
    int needed = 0;
    for (int drop = 0; drop < s.n_cables; drop++) {
        tg_structure t = {0};
        copy_without_cable(&t, &s, drop);
        check(&t, &r);
        assert_int_equal(r.rigid, r.rigid_rw);
        if (!r.rigid) {
            needed++;
            assert_flex_valid(&t, &r);
        }
        tg_stability_free(&r);
        tg_structure_free(&t);
    }
    assert_true(needed > 0);
    tg_structure_free(&s);
}

/* The dual single-cable test's Farkas certificate (stability.h, tg_stress_lp_last_flex):
 * on the overbraced octahedron, every cable whose removal leaves a flex (check's verdict,
 * independent of the redundancy LP) gets one, a flex of the structure without it that
 * lengthens it by the value returned, to rounding; a removable cable gets none. */
static void test_dual_test_flex_certificate(void **state)
{
    (void)state;
    tg_structure s = {0};
    make_octahedron(&s);
    tg_stress_lp *sp = NULL;
    tg_error err = {0};
    assert_int_equal(tg_stress_lp_new_redundancy(&sp, &s, &err), TG_OK);
    double *d = malloc(sizeof(double) * 3 * (size_t)s.n_nodes);
    assert_non_null(d);
    int needed = 0, removable = 0;
    for (int c = 0; c < s.n_cables; c++) {
        tg_structure t = {0};
        copy_without_cable(&t, &s, c);
        tg_stability r;
        check(&t, &r);
        int rigid = r.rigid;
        tg_stability_free(&r);
        int redundant = -1;
        assert_int_equal(tg_stress_lp_test_cable(sp, s.n_struts + c, TG_TOL_FLEX_MARGIN, 0,
                                                 &redundant, NULL, &err),
                         TG_OK);
        double value = tg_stress_lp_last_flex(sp, d);
        if (rigid) {
            removable++;
            assert_int_equal(redundant, 1);
            assert_true(value == 0);
        } else {
            needed++;
            assert_int_equal(redundant, 0);
            assert_true(value > 1e-3);
            assert_d_flex(&t, d, TG_TOL_RAY_FEAS);
            assert_true(fabs(tg_cable_strain(&s, c, d) - value) < 1e-12);
            double dmax = 0;
            for (int i = 0; i < 3 * s.n_nodes; i++)
                dmax = fmax(dmax, fabs(d[i]));
            assert_true(fabs(dmax - 1) < 1e-12);
        }
        tg_structure_free(&t);
    }
    assert_true(needed > 0);
    assert_true(removable > 0);
    free(d);
    tg_stress_lp_free(sp);
    tg_structure_free(&s);
}

/* The certificate of a "no flex" answer (stability.h, tg_flex_lp_set_certify) is weak
 * duality: a bound of the LP's value for any multipliers y. So no y, whatever its signs
 * and size, may bound a flexible structure's LP below the value the LP reaches (a sign
 * rule turned around would let some do so), y = 0 bounds it by |g|_1, and on the rigid
 * octahedron every answer of the solvers is certified. */
static void test_dual_bound_bounds_lp_value(void **state)
{
    (void)state;
    tg_structure s = {0}, t = {0};
    make_octahedron(&s);
    tg_error err = {0};
    int n3 = 3 * s.n_nodes;
    double g[18], d[18];
    uint64_t seed = 7;
    tg_flex_lp *f = NULL;
    assert_int_equal(tg_flex_lp_new(&f, &s, &err), TG_OK);
    for (int q = 0; q < 6; q++) {
        tg_random_objective(&seed, n3, g);
        double v;
        assert_int_equal(tg_flex_lp_maximise_retry(f, g, 0, &v, d, NULL, NULL, &err), TG_OK);
        assert_true(v <= 1e-9);
    }
    assert_int_equal(tg_flex_lp_uncertified(f), 0);
    tg_flex_lp_free(f);
    /* without a needed cable: flexible, some objective reaches a value > 1e-3 */
    double v = 0;
    for (int drop = 0; drop < s.n_cables && !(v > 1e-3); drop++) {
        tg_structure_free(&t);
        copy_without_cable(&t, &s, drop);
        assert_int_equal(tg_flex_lp_new(&f, &t, &err), TG_OK);
        for (int q = 0; q < 4 && !(v > 1e-3); q++) {
            tg_random_objective(&seed, n3, g);
            for (int sg = 0; sg < 2 && !(v > 1e-3); sg++) {
                for (int k = 0; k < n3; k++)
                    g[k] = -g[k];
                assert_int_equal(tg_flex_lp_maximise_retry(f, g, 0, &v, d, NULL, NULL, &err),
                                 TG_OK);
            }
        }
        if (!(v > 1e-3)) tg_flex_lp_free(f);
    }
    assert_true(v > 1e-3);
    int rows = t.n_struts + t.n_cables + 6;
    double y[64];
    assert_true(rows <= 64);
    double l1 = 0;
    for (int k = 0; k < n3; k++)
        l1 += fabs(g[k]);
    memset(y, 0, sizeof y);
    assert_true(fabs(tg_flex_lp_dual_bound(f, g, y) - l1) < 1e-12);
    uint64_t r = 12345;
    for (int trial = 0; trial < 2000; trial++) {
        for (int k = 0; k < rows; k++) {
            r = r * 6364136223846793005ULL + 1442695040888963407ULL;
            double u = (double)(r >> 11) / 9007199254740992.0; /* [0, 1) */
            r = r * 6364136223846793005ULL + 1442695040888963407ULL;
            double mag = pow(10.0, -3.0 + 4.0 * (double)(r >> 11) / 9007199254740992.0);
            y[k] = (2.0 * u - 1.0) * mag;
        }
        double b = tg_flex_lp_dual_bound(f, g, y);
        if (!(b >= v - 1e-12)) fail_msg("trial %d: bound %g below the LP value %g", trial, b, v);
    }
    tg_flex_lp_free(f);
    tg_structure_free(&t);
    tg_structure_free(&s);
}

/* With slack (tg_flex_lp_set_slack) every member may stretch the wrong way by that much:
 * the rigid octahedron then moves, and by an amount proportional to the slack (the feasible
 * set is the slack times a fixed polytope while the box does not bind); slack 0 again is
 * the LP of item 1. */
static void test_slack_scales_the_near_flex(void **state)
{
    (void)state;
    tg_structure s = {0};
    make_octahedron(&s);
    tg_error err = {0};
    double g[18];
    uint64_t seed = 3;
    tg_random_objective(&seed, 18, g);
    tg_flex_lp *f = NULL;
    assert_int_equal(tg_flex_lp_new(&f, &s, &err), TG_OK);
    tg_flex_lp_set_certify(f, -INFINITY);
    double v[3];
    const double slack[3] = {1e-7, 2e-7, 0};
    for (int t = 0; t < 3; t++) {
        assert_int_equal(tg_flex_lp_set_slack(f, slack[t], &err), TG_OK);
        assert_int_equal(tg_flex_lp_maximise_retry(f, g, 0, &v[t], NULL, NULL, NULL, &err), TG_OK);
    }
    assert_true(v[0] > 1e-9);
    assert_true(fabs(v[1] / v[0] - 2.0) < 1e-6);
    assert_true(fabs(v[2]) < 1e-9);
    tg_flex_lp_free(f);
    tg_structure_free(&s);
}

static void affine_map(tg_structure *s, const double a[9], const double t[3])
{
    for (int i = 0; i < s->n_nodes; i++) {
        double *p = s->nodes + 3 * i, q[3];
        for (int r = 0; r < 3; r++)
            q[r] = a[3 * r] * p[0] + a[3 * r + 1] * p[1] + a[3 * r + 2] * p[2] + t[r];
        memcpy(p, q, sizeof q);
    }
}

static void test_affine_invariance(void **state)
{
    (void)state;
    tg_structure base[3] = {{0}, {0}, {0}};
    tg_error err = {0};
    make_octahedron(&base[0]);
    assert_int_equal(tg_gen_prism(&base[1], 4, tg_gen_prism_stable_twist(4), 1, 1, &err), TG_OK);
    assert_int_equal(tg_gen_prism(&base[2], 4, tg_gen_prism_stable_twist(4) + 0.1, 1, 1, &err),
                     TG_OK);
    tg_rng rng;
    tg_rng_seed(&rng, 11);
    const double c = cos(0.7), sn = sin(0.7);
    for (int b = 0; b < 3; b++) {
        tg_stability r0;
        check(&base[b], &r0);
        for (int map = 0; map < 5; map++) {
            double a[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t[3] = {0, 0, 0};
            switch (map) {
            case 0: /* rotation about an oblique axis and a translation */
                a[0] = c, a[1] = -sn, a[3] = sn, a[4] = c;
                t[0] = 5, t[1] = -3, t[2] = 100;
                break;
            case 1:
                for (int k = 0; k < 9; k += 4)
                    a[k] = 1e-3;
                break;
            case 2:
                for (int k = 0; k < 9; k += 4)
                    a[k] = 1e3;
                t[2] = 1e4;
                break;
            default: /* random non-singular affine map, well conditioned */
                for (int k = 0; k < 9; k++)
                    a[k] = (k % 4 == 0 ? 1.0 : 0.0) + tg_rng_range(&rng, -0.4, 0.4);
                for (int k = 0; k < 3; k++)
                    t[k] = tg_rng_range(&rng, -10, 10);
            }
            tg_structure s = {0};
            assert_int_equal(tg_structure_copy(&s, &base[b], &err), TG_OK);
            affine_map(&s, a, t);
            tg_stability r;
            check(&s, &r);
            if (r.rigid != r0.rigid || r.super_stable != r0.super_stable ||
                r.any_proper_stress != r0.any_proper_stress || r.rigidity_rank != r0.rigidity_rank)
                fail_msg("structure %d, map %d: verdict changed (rigid %d->%d, super %d->%d)", b,
                         map, r0.rigid, r.rigid, r0.super_stable, r.super_stable);
            tg_stability_free(&r);
            tg_structure_free(&s);
        }
        tg_stability_free(&r0);
        tg_structure_free(&base[b]);
    }
}

static void test_icosahedron_condition(void **state)
{
    (void)state;
    const double gaps[3] = {0.5, 0.45, 0.55};
    for (int k = 0; k < 3; k++) {
        tg_structure s = {0};
        tg_error err = {0};
        assert_int_equal(tg_gen_icosahedron(&s, 2.0, 2.0 * gaps[k], &err), TG_OK);
        assert_true(tg_structure_is_pure(&s));
        tg_stability r;
        check(&s, &r);
        assert_false(r.rigid);
        if (k == 0) {
            assert_true(r.super_stable);
            assert_int_equal(r.cls, TG_CLASS_SUPER_STABLE);
        } else {
            assert_false(r.any_proper_stress);
            assert_int_equal(r.cls, TG_CLASS_UNSTABLE);
        }
        tg_stability_free(&r);
        tg_structure_free(&s);
    }
}

static void test_seed_reproducible(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_random(&s, 30, 8, 5, &err), TG_OK);
    tg_stability a, b;
    check(&s, &a);
    check(&s, &b);
    assert_int_equal(a.rigid, b.rigid);
    assert_true(a.lp_value == b.lp_value);
    if (a.flex) assert_memory_equal(a.flex, b.flex, sizeof(double) * 3 * 30);
    tg_stability_free(&a);
    tg_stability_free(&b);
    tg_structure_free(&s);
}

/* The stress certificate (tg_stress_lp): on the prism, the LP finds a strictly proper
 * self-stress exactly at the stable twist (the known 90 - 180/n degrees) and none 10
 * degrees off (no self-stress at all there); on the over-braced octahedron, with any one
 * cable out, it certifies exactly when check calls the rest rigid and refutes otherwise,
 * and each cable back restores the certificate (warm, from the last basis). */
static void test_stress_certificate(void **state)
{
    (void)state;
    tg_error err = {0};
    for (int n = 3; n <= 6; n++) {
        for (int off = 0; off < 2; off++) {
            tg_structure s = {0};
            double tw = tg_gen_prism_stable_twist(n) + (off ? 10 * DEG : 0);
            assert_int_equal(tg_gen_prism(&s, n, tw, 1.0, 1.0, &err), TG_OK);
            tg_stress_lp *sp = NULL;
            assert_int_equal(tg_stress_lp_new(&sp, &s, &err), TG_OK);
            int v = 0;
            assert_int_equal(tg_stress_lp_certify(sp, 0, &v, &err), TG_OK);
            if (v != (off ? -1 : 1))
                fail_msg("prism %d, twist %+d deg: verdict %d", n, off * 10, v);
            tg_stress_lp_free(sp);
            tg_structure_free(&s);
        }
    }
    tg_structure s = {0};
    make_octahedron(&s);
    tg_stress_lp *sp = NULL;
    assert_int_equal(tg_stress_lp_new(&sp, &s, &err), TG_OK);
    int v = 0, certified = 0, refuted = 0;
    assert_int_equal(tg_stress_lp_certify(sp, 0, &v, &err), TG_OK);
    assert_int_equal(v, 1);
    for (int drop = 0; drop < s.n_cables; drop++) {
        tg_structure t = {0};
        copy_without_cable(&t, &s, drop);
        tg_stability r;
        check(&t, &r);
        assert_int_equal(tg_stress_lp_set_member_active(sp, s.n_struts + drop, 0, &err), TG_OK);
        assert_int_equal(tg_stress_lp_certify(sp, 0, &v, &err), TG_OK);
        if (v != (r.rigid ? 1 : -1))
            fail_msg("octahedron without cable %d: check says %s, certificate %d", drop,
                     r.rigid ? "rigid" : "flexible", v);
        certified += v > 0;
        refuted += v < 0;
        assert_int_equal(tg_stress_lp_set_member_active(sp, s.n_struts + drop, 1, &err), TG_OK);
        assert_int_equal(tg_stress_lp_certify(sp, 0, &v, &err), TG_OK);
        assert_int_equal(v, 1);
        tg_stability_free(&r);
        tg_structure_free(&t);
    }
    assert_true(certified > 0 && refuted > 0); /* both answers were exercised */
    assert_true(tg_stress_lp_solves(sp) == 1 + 2 * s.n_cables);
    assert_int_equal(tg_stress_lp_set_member_active(sp, s.n_struts + s.n_cables, 0, &err),
                     TG_ERR_INTERNAL);
    tg_stress_lp_free(sp);
    tg_structure_free(&s);
}

/* tg_la_set_threads reaches OpenBLAS (tools/deps.sh installs it as the BLAS, behind
 * libblas.so.3): afterwards OpenBLAS itself reports one thread, and a decomposition still
 * gives the right answer. */
/* An interrupt raised while the retry chain falls back (tg_flex_lp_maximise_retry): a first
 * try that ends on its time limit never reaches GLPK's slice poll, and Clp cannot be
 * interrupted, so the chain itself polls before each fallback. Here the time limit is spent
 * before the first try starts (GLP_ETMLIM at once): with the flag down the chain goes on to
 * Clp and gives its answer or a limit; with it raised, TG_ERR_INTERRUPTED and no fallback
 * (without the poll the chain answered as with the flag down). */
static void test_retry_chain_polls_interrupt(void **state)
{
    (void)state;
    tg_error err = {0};
    tg_structure s = {0};
    assert_int_equal(tg_gen_random(&s, 60, 8, 5, &err), TG_OK);
    double g[180];
    uint64_t seed = 3;
    tg_random_objective(&seed, 180, g);
    for (int raised = 0; raised < 2; raised++) {
        tg_interrupt_flag flag = raised;
        tg_flex_lp *f = NULL;
        assert_int_equal(tg_flex_lp_new(&f, &s, &err), TG_OK);
        tg_flex_lp_set_interrupt(f, &flag);
        tg_flex_lp_set_short_chain(f, 1);
        double v = 0;
        int cold = 0;
        tg_status st = tg_flex_lp_maximise_retry(f, g, 1e-300, &v, NULL, &cold, NULL, &err);
        if (raised) {
            assert_int_equal(st, TG_ERR_INTERRUPTED);
            assert_int_equal(cold, 0); /* no fallback was tried */
        } else {
            assert_int_not_equal(st, TG_ERR_INTERRUPTED);
            assert_int_equal(cold, 1);
        }
        tg_flex_lp_free(f);
    }
    tg_structure_free(&s);
}

static void test_blas_threads(void **state)
{
    (void)state;
    void *self = dlopen(NULL, RTLD_NOW);
    assert_non_null(self);
    void *sym = dlsym(self, "openblas_get_num_threads");
    assert_non_null(sym); /* OpenBLAS is the BLAS this build runs on */
    int (*get)(void);
    memcpy(&get, &sym, sizeof get);
    assert_int_equal(tg_la_set_threads(1), 1);
    assert_int_equal(get(), 1);
    double a[4] = {2, 1, 1, 2}, w[2];
    tg_error err = {0};
    assert_int_equal(tg_la_sym_eig(2, a, 0, w, &err), TG_OK);
    assert_true(fabs(w[0] - 1) < 1e-14 && fabs(w[1] - 3) < 1e-14);
    dlclose(self);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_prism_stable_twist_is_super_stable),
        cmocka_unit_test(test_twist_sweep_finds_stable_twist),
        cmocka_unit_test(test_overbraced_rigid_and_needed_cable),
        cmocka_unit_test(test_dual_bound_bounds_lp_value),
        cmocka_unit_test(test_dual_test_flex_certificate),
        cmocka_unit_test(test_slack_scales_the_near_flex),
        cmocka_unit_test(test_affine_invariance),
        cmocka_unit_test(test_icosahedron_condition),
        cmocka_unit_test(test_seed_reproducible),
        cmocka_unit_test(test_stress_certificate),
        cmocka_unit_test(test_blas_threads),
        cmocka_unit_test(test_retry_chain_polls_interrupt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
