/* test_fab.c: the fabrication plan - hand-computed holes, cut lengths, every hazard
 * triggered and absent, units, labels, groups, the atomic output folder. */
#include "test_util.h"

#include <dirent.h>
#include <sys/stat.h>

#include "fab.h"
#include "print.h"
#include "gen.h"
#include "stability.h"
#include "structure.h"
#include "tg_tol.h"

#define R 0.03 /* default tube radius, m */
#define DEG (M_PI / 180)

/* A structure of n_struts struts with the given node coordinates (2 per strut, strut k
 * is nodes 2k, 2k+1) and cables. */
static void build(tg_structure *s, int n_struts, const double *xyz, int n_cables, const int *cables)
{
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(s, 2 * n_struts, n_struts, n_cables, &err), TG_OK);
    memcpy(s->nodes, xyz, sizeof(double) * 6 * (size_t)n_struts);
    for (int k = 0; k < n_struts; k++)
        s->struts[k] = (tg_pair){2 * k, 2 * k + 1};
    for (int k = 0; k < n_cables; k++)
        s->cables[k] = (tg_pair){cables[2 * k], cables[2 * k + 1]};
    snprintf(s->units, sizeof s->units, "m");
    if (tg_structure_validate(s, NULL, &err)) fail_msg("test structure invalid: %s", err.msg);
}

/* Unit stress: struts -1, cables 1 (all cables equally loaded in force density). */
static double *unit_stress(const tg_structure *s)
{
    double *w = malloc(sizeof *w * (size_t)tg_structure_n_members(s));
    for (int k = 0; k < tg_structure_n_members(s); k++)
        w[k] = k < s->n_struts ? -1 : 1;
    return w;
}

static int count_kind(const tg_fab_plan *p, tg_fab_hazard_kind k)
{
    int n = 0;
    for (int i = 0; i < p->n_hazards; i++)
        n += p->hazards[i].kind == k;
    return n;
}

static const tg_fab_hazard *find_kind(const tg_fab_plan *p, tg_fab_hazard_kind k)
{
    for (int i = 0; i < p->n_hazards; i++)
        if (p->hazards[i].kind == k) return &p->hazards[i];
    return NULL;
}

/* Strut 0 along +z from the origin; four cables from node 0 at theta 90, 45, 30 and 120
 * degrees to the axis and azimuths 0, 90, 210, 300 degrees; their far nodes are ends of
 * struts pointing away, far from everything. The whole is rotated by rot (row-major
 * 3x3) and shifted by t. */
static void star(tg_structure *s, const double rot[9], const double t[3])
{
    const double th[4] = {90, 45, 30, 120}, az[4] = {0, 90, 210, 300};
    double xyz[30];
    double loc[30] = {0, 0, 0, 0, 0, 1};
    for (int k = 0; k < 4; k++) {
        double d[3] = {sin(th[k] * DEG) * cos(az[k] * DEG), sin(th[k] * DEG) * sin(az[k] * DEG),
                       cos(th[k] * DEG)};
        /* far node at 2d; its strut runs 1 m along d x z, perpendicular to the cable */
        double p[3] = {d[1], -d[0], 0}, pn = hypot(d[0], d[1]);
        for (int i = 0; i < 3; i++) {
            loc[6 * (k + 1) + i] = 2 * d[i];
            loc[6 * (k + 1) + 3 + i] = 2 * d[i] + p[i] / pn;
        }
    }
    for (int n = 0; n < 10; n++)
        for (int i = 0; i < 3; i++)
            xyz[3 * n + i] = rot[3 * i] * loc[3 * n] + rot[3 * i + 1] * loc[3 * n + 1] +
                             rot[3 * i + 2] * loc[3 * n + 2] + t[i];
    const int cables[8] = {0, 2, 0, 4, 0, 6, 0, 8};
    build(s, 5, xyz, 4, cables);
}

static const double ID[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
static const double ZERO[3] = {0, 0, 0};

static void test_hand_holes(void **state)
{
    (void)state;
    tg_structure s = {0};
    star(&s, ID, ZERO);
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    double *w = unit_stress(&s);
    tg_fab_plan p;
    tg_error err = {0};
    assert_int_equal(tg_fab_plan_build(&s, w, 1, &parts, &p, &err), TG_OK);
    /* Holes of strut 0, end A: cables 0..3 in index order. */
    assert_int_equal(p.strut_first_hole[0], 0);
    assert_int_equal(p.struts[0].n_holes[0], 4);
    const tg_fab_hole *h = p.holes;
    const double from_node[4] = {0, R, R * sqrt(3), -R / sqrt(3)};
    const double ins[4] = {90, 45, 30, 60}, az[4] = {0, 90, 210, 300};
    for (int k = 0; k < 4; k++) {
        assert_int_equal(h[k].strut, 0);
        assert_int_equal(h[k].end, 0);
        assert_int_equal(h[k].cable, k);
        assert_true(fabs(h[k].from_node - from_node[k]) < 1e-12);
        assert_true(fabs(h[k].insertion_deg - ins[k]) < 1e-9);
        assert_true(fabs(h[k].tilt_deg - (90 - ins[k])) < 1e-9);
        /* axis along z: the reference line is the design's +x, angles = azimuths */
        double da = fabs(h[k].angle_deg - az[k]);
        assert_true(da < 1e-9 || fabs(da - 360) < 1e-9);
        /* the hole is on the tube surface: distance r from the axis */
        assert_true(fabs(hypot(h[k].pos[0], h[k].pos[1]) - R) < 1e-12);
        assert_true(fabs(h[k].pos[2] - from_node[k]) < 1e-12);
        assert_true(fabs(h[k].elongated - parts.hole_d / sin(ins[k] * DEG)) < 1e-12);
    }
    /* The 120-degree cable points back past the node: extension = edge distance + half
     * the hole outline + r/sqrt(3), and that hole is a hazard. */
    double ext = parts.edge_distance + parts.hole_d / (2 * sin(60 * DEG)) + R / sqrt(3);
    assert_true(fabs(p.struts[0].ext[0] - ext) < 1e-12);
    assert_true(fabs(h[3].from_tube_end - parts.edge_distance -
                     parts.hole_d / (2 * sin(60 * DEG))) < 1e-12);
    assert_true(fabs(h[0].from_tube_end - ext) < 1e-12);
    assert_true(fabs(p.struts[0].cut - (1 + ext + p.struts[0].ext[1])) < 1e-12);
    assert_int_equal(count_kind(&p, TG_FAB_HOLE_BEYOND_END), 1);
    const tg_fab_hazard *hz = find_kind(&p, TG_FAB_HOLE_BEYOND_END);
    assert_int_equal(hz->struts[0], 0);
    assert_int_equal(hz->cables[0], 3);
    assert_int_equal(hz->severity, TG_FAB_WARNING);
    assert_non_null(strstr(hz->message, "S01-A"));
    assert_non_null(strstr(hz->message, "C004"));
    /* the far ends are perpendicular holes: nothing else to report */
    assert_int_equal(p.n_hazards, 1);
    for (int k = 0; k < 4; k++) {
        const tg_fab_hole *f = &p.holes[p.cables[k].hole[1]];
        assert_int_equal(f->strut, k + 1);
        assert_true(fabs(f->insertion_deg - 90) < 1e-9 && fabs(f->from_node) < 1e-12);
    }
    tg_fab_plan_free(&p);
    free(w);
    tg_structure_free(&s);
}

static void test_rotation_invariance(void **state)
{
    (void)state;
    /* A rotation about an oblique axis: angle differences between the holes of one end
     * equal the azimuth differences of their cables, offsets do not change. */
    double ax[3] = {0.3, -0.5, 0.81}, n = sqrt(0.09 + 0.25 + 0.81 * 0.81), a = 0.7;
    for (int i = 0; i < 3; i++)
        ax[i] /= n;
    double c = cos(a), si = sin(a), C = 1 - c, x = ax[0], y = ax[1], z = ax[2];
    const double rot[9] = {c + x * x * C,      x * y * C - z * si, x * z * C + y * si,
                           y * x * C + z * si, c + y * y * C,      y * z * C - x * si,
                           z * x * C - y * si, z * y * C + x * si, c + z * z * C};
    const double t[3] = {3, -2, 7};
    tg_structure s = {0};
    star(&s, rot, t);
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    tg_fab_plan p;
    tg_error err = {0};
    double *w = unit_stress(&s);
    assert_int_equal(tg_fab_plan_build(&s, w, 1, &parts, &p, &err), TG_OK);
    const double from_node[4] = {0, R, R * sqrt(3), -R / sqrt(3)};
    const double az[4] = {0, 90, 210, 300};
    for (int k = 0; k < 4; k++) {
        assert_true(fabs(p.holes[k].from_node - from_node[k]) < 1e-12);
        double d = fmod(p.holes[k].angle_deg - p.holes[0].angle_deg + 720, 360);
        double want = az[k] - az[0];
        assert_true(fabs(d - want) < 1e-9 || fabs(d - want - 360) < 1e-9);
    }
    tg_fab_plan_free(&p);
    free(w);
    tg_structure_free(&s);
}

/* Two parallel struts 1 m apart, joined by two perpendicular cables: no hazard. */
static void ladder(tg_structure *s)
{
    const double xyz[12] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1};
    const int cables[4] = {0, 2, 1, 3};
    build(s, 2, xyz, 2, cables);
}

static void test_cut_length(void **state)
{
    (void)state;
    tg_structure s = {0};
    ladder(&s);
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    parts.cable_modulus = 1e11;
    parts.cable_area = 1e-5; /* EA = 1e6 N */
    parts.terminal_allowance = 0.04;
    parts.loop_allowance = 0.01;
    parts.pretension = 1000;
    double w[4] = {-1, -1, 1, 0.5};
    tg_fab_plan p;
    tg_error err = {0};
    assert_int_equal(tg_fab_plan_build(&s, w, 1, &parts, &p, &err), TG_OK);
    const tg_fab_cable *c = &p.cables[0];
    /* perpendicular at both ends: holes at the surface, L = 1 - 2r */
    assert_true(fabs(c->length - 1) < 1e-15);
    assert_true(fabs(c->in_situ - 0.94) < 1e-12);
    assert_true(fabs(c->wire - 0.86) < 1e-12);
    assert_true(fabs(c->tension - 1000) < 1e-9);
    assert_true(fabs(c->rest - 0.86 / 1.001) < 1e-12);
    assert_true(fabs(c->cut - (0.86 / 1.001 + 0.02)) < 1e-12);
    /* the other cable follows the self-stress ratio */
    assert_true(fabs(p.cables[1].tension - 500) < 1e-9);
    assert_true(fabs(p.cables[1].cut - (0.86 / 1.0005 + 0.02)) < 1e-12);
    /* the cut length is never the in-situ length */
    assert_true(c->cut < c->in_situ);
    assert_int_equal(p.n_hazards, 0);
    /* default metallic area: fill factor times the full section */
    parts.cable_area = 0;
    assert_true(fabs(tg_fab_cable_area(&parts) -
                     TG_FAB_FILL_FACTOR * M_PI * parts.cable_d * parts.cable_d / 4) < 1e-18);
    tg_fab_plan_free(&p);
    tg_structure_free(&s);
}

static tg_fab_plan plan_of(const tg_structure *s, const double *w, int certified,
                           const tg_fab_parts *parts)
{
    tg_fab_plan p;
    tg_error err = {0};
    if (tg_fab_plan_build(s, w, certified, parts, &p, &err)) fail_msg("plan failed: %s", err.msg);
    return p;
}

/* Strut 0 along +z; cables from node 0 at (theta, azimuth) = (90, 0), (90, gap),
 * (th, 180); each far node ends a strut perpendicular to its cable. */
static void fan(tg_structure *t, double gap, double th)
{
    double thv[3] = {90, 90, th}, az[3] = {0, gap, 180};
    double xyz[24] = {0, 0, 0, 0, 0, 1};
    for (int k = 0; k < 3; k++) {
        double d[3] = {sin(thv[k] * DEG) * cos(az[k] * DEG), sin(thv[k] * DEG) * sin(az[k] * DEG),
                       cos(thv[k] * DEG)};
        double pn = hypot(d[0], d[1]), pp[3] = {d[1] / pn, -d[0] / pn, 0};
        for (int i = 0; i < 3; i++) {
            xyz[6 * (k + 1) + i] = 2 * d[i];
            xyz[6 * (k + 1) + 3 + i] = 2 * d[i] + pp[i];
        }
    }
    const int cables[6] = {0, 2, 0, 4, 0, 6};
    build(t, 4, xyz, 3, cables);
}

/* 1 when a low-insertion hazard names cable c on strut 0 with the value ins. */
static int low_on_strut0(const tg_fab_plan *p, int c, double ins)
{
    for (int i = 0; i < p->n_hazards; i++)
        if (p->hazards[i].kind == TG_FAB_LOW_INSERTION && p->hazards[i].cables[0] == c &&
            p->hazards[i].struts[0] == 0)
            return fabs(p->hazards[i].value - ins) < 1e-9;
    return 0;
}

static void test_hazards(void **state)
{
    (void)state;
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    tg_structure s = {0};
    ladder(&s);
    double w[4] = {-1, -1, 1, 1};
    /* clean */
    tg_fab_plan p = plan_of(&s, w, 1, &parts);
    assert_int_equal(p.n_hazards, 0);
    tg_fab_plan_free(&p);
    /* not certified */
    p = plan_of(&s, w, 0, &parts);
    assert_int_equal(p.n_hazards, 1);
    assert_int_equal(p.hazards[0].kind, TG_FAB_NOT_CERTIFIED);
    tg_fab_plan_free(&p);
    /* slack: a cable with zero force density, and no stress at all */
    double w0[4] = {-1, -1, 1, 0};
    p = plan_of(&s, w0, 1, &parts);
    assert_int_equal(count_kind(&p, TG_FAB_SLACK_CABLE), 1);
    assert_int_equal(find_kind(&p, TG_FAB_SLACK_CABLE)->cables[0], 1);
    assert_non_null(strstr(find_kind(&p, TG_FAB_SLACK_CABLE)->message, "C002"));
    tg_fab_plan_free(&p);
    p = plan_of(&s, NULL, 1, &parts);
    assert_int_equal(count_kind(&p, TG_FAB_SLACK_CABLE), 2);
    tg_fab_plan_free(&p);
    /* low tension: the ladder's cables are equally long, so their tensions are in the ratio
     * of their force densities: 0.5 % of the largest warns, 2 % does not */
    double wl[4] = {-1, -1, 1, 0.005};
    p = plan_of(&s, wl, 1, &parts);
    assert_int_equal(p.n_hazards, 1);
    assert_int_equal(p.hazards[0].kind, TG_FAB_LOW_TENSION);
    assert_int_equal(p.hazards[0].severity, TG_FAB_WARNING);
    assert_int_equal(p.hazards[0].cables[0], 1);
    assert_true(fabs(p.hazards[0].value - 0.005 * parts.pretension) < 1e-9);
    assert_true(fabs(p.hazards[0].limit - TG_TOL_LOW_TENSION * parts.pretension) < 1e-9);
    assert_non_null(strstr(p.hazards[0].message, "C002"));
    assert_string_equal(tg_fab_hazard_name(TG_FAB_LOW_TENSION), "low_tension");
    tg_fab_plan_free(&p);
    double wk[4] = {-1, -1, 1, 0.02};
    p = plan_of(&s, wk, 1, &parts);
    assert_int_equal(p.n_hazards, 0);
    tg_fab_plan_free(&p);
    /* buckling: both 1 m struts carry the 1000 N of the pretension; a 20 x 2 mm tube has
     * I = pi (0.02^4 - 0.016^4) / 64 = 4.637e-9 m^4, so an Euler load of about 8.4 kN at
     * E = 193 GPa: enough for the factor 3, not for 9 */
    {
        tg_fab_parts b = parts;
        b.tube_od = 0.020;
        b.tube_wall = 0.002;
        p = plan_of(&s, w, 1, &b);
        double I = M_PI * (pow(0.020, 4) - pow(0.016, 4)) / 64, L = p.struts[0].cut;
        assert_true(L > 1 && L < 1.05);
        assert_true(fabs(p.struts[0].buckling_load - M_PI * M_PI * 193e9 * I / (L * L)) < 1e-6);
        assert_true(fabs(p.struts[0].force - 1000) < 1e-9);
        assert_int_equal(count_kind(&p, TG_FAB_STRUT_BUCKLING), 0);
        tg_fab_plan_free(&p);
        b.buckling_factor = 9;
        p = plan_of(&s, w, 1, &b);
        assert_int_equal(count_kind(&p, TG_FAB_STRUT_BUCKLING), 2);
        const tg_fab_hazard *h = find_kind(&p, TG_FAB_STRUT_BUCKLING);
        assert_int_equal(h->severity, TG_FAB_ERROR);
        assert_true(fabs(h->value - 1000) < 1e-9);
        assert_true(fabs(h->limit - p.struts[h->struts[0]].buckling_load / 9) < 1e-9);
        assert_non_null(strstr(h->message, "S01"));
        assert_string_equal(tg_fab_hazard_name(TG_FAB_STRUT_BUCKLING), "strut_buckling");
        tg_fab_plan_free(&p);
        b.buckling_factor = 0.5; /* refused: a factor under 1 is no safety */
        tg_error e = {0};
        assert_int_equal(tg_fab_parts_validate(&b, &e), TG_ERR_INVALID);
        assert_non_null(strstr(e.msg, "--buckling-factor"));
        b.buckling_factor = 3;
        b.tube_modulus = 0;
        assert_int_equal(tg_fab_parts_validate(&b, &e), TG_ERR_INVALID);
        assert_non_null(strstr(e.msg, "--tube-modulus"));
    }
    /* too short: terminals longer than the cable */
    tg_fab_parts q = parts;
    q.terminal_allowance = 0.5;
    p = plan_of(&s, w, 1, &q);
    assert_int_equal(count_kind(&p, TG_FAB_CABLE_TOO_SHORT), 2);
    assert_int_equal(p.n_hazards, 2);
    tg_fab_plan_free(&p);
    /* tube-tube: tubes wider than their distance */
    q = parts;
    q.tube_od = 0.998;
    q.hole_d = 0.01;
    p = plan_of(&s, w, 1, &q);
    assert_int_equal(count_kind(&p, TG_FAB_TUBE_TUBE), 1);
    const tg_fab_hazard *h = find_kind(&p, TG_FAB_TUBE_TUBE);
    assert_true(fabs(h->value - 1) < 1e-12);
    assert_true(fabs(h->limit - (0.998 + q.clearance)) < 1e-12);
    tg_fab_plan_free(&p);
    /* just clear of the limit: absent */
    q.tube_od = 1 - q.clearance - 1e-6;
    p = plan_of(&s, w, 1, &q);
    assert_int_equal(count_kind(&p, TG_FAB_TUBE_TUBE), 0);
    tg_fab_plan_free(&p);
    tg_structure_free(&s);

    /* cable-tube: a third strut crossing the ladder's lower cable at mid-span */
    {
        const double xyz[18] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0.5, -1, 0.03, 0.5, 1, 0.03};
        const int cables[8] = {0, 2, 1, 3, 4, 0, 5, 3};
        tg_structure t = {0};
        build(&t, 3, xyz, 4, cables);
        double wt[7] = {-1, -1, -1, 1, 1, 1, 1};
        p = plan_of(&t, wt, 1, &parts);
        assert_true(count_kind(&p, TG_FAB_CABLE_TUBE) >= 1);
        h = find_kind(&p, TG_FAB_CABLE_TUBE);
        assert_int_equal(h->cables[0], 0);
        assert_int_equal(h->struts[0], 2);
        assert_true(fabs(h->value - 0.03) < 1e-12);
        tg_fab_plan_free(&p);
        /* move the third strut up: the cable clears it */
        t.nodes[14] = t.nodes[17] = 0.3;
        p = plan_of(&t, wt, 1, &parts);
        assert_int_equal(count_kind(&p, TG_FAB_CABLE_TUBE), 0);
        tg_fab_plan_free(&p);
        tg_structure_free(&t);
    }
    /* hole clash and low insertion: two perpendicular cables from node 0 `gap` degrees
     * apart in azimuth, and one at `th` degrees to the axis */
    {
        tg_structure t = {0};
        double wt[7] = {-1, -1, -1, -1, 1, 1, 1};
        fan(&t, 2, 10);
        p = plan_of(&t, wt, 1, &parts);
        assert_int_equal(count_kind(&p, TG_FAB_HOLE_CLASH), 1);
        h = find_kind(&p, TG_FAB_HOLE_CLASH);
        assert_int_equal(h->struts[0], 0);
        assert_int_equal(h->cables[0], 0);
        assert_int_equal(h->cables[1], 1);
        /* side by side: ligament = arc between centres - hole diameter */
        assert_true(fabs(h->value - (R * 2 * DEG - parts.hole_d)) < 1e-12);
        assert_true(strstr(h->message, "C001") && strstr(h->message, "C002"));
        assert_int_equal(low_on_strut0(&p, 2, 10), 1);
        tg_fab_plan_free(&p);
        tg_structure_free(&t);
        /* 40 degrees apart, 60 degrees to the axis: neither */
        fan(&t, 40, 60);
        p = plan_of(&t, wt, 1, &parts);
        assert_int_equal(count_kind(&p, TG_FAB_HOLE_CLASH), 0);
        assert_int_equal(low_on_strut0(&p, 2, 60), 0);
        tg_fab_plan_free(&p);
        /* the limit decides: --min-insertion above 60 degrees reports it */
        tg_fab_parts q2 = parts;
        q2.min_insertion_deg = 61;
        p = plan_of(&t, wt, 1, &q2);
        assert_int_equal(low_on_strut0(&p, 2, 60), 1);
        tg_fab_plan_free(&p);
        tg_structure_free(&t);
    }
}

/* Classic prisms and the icosahedron with their own self-stress: certified, no hazard
 * at the default parts; labels unique; every cable end labelled once; groups valid. */
static void check_classic(tg_structure *s, int expect_clean)
{
    tg_stability r;
    tg_stability_options so = {0};
    so.seed = 1;
    tg_error err = {0};
    assert_int_equal(tg_stability_check(s, &so, &r, &err), TG_OK);
    assert_true(r.super_stable);
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    tg_fab_plan p = plan_of(s, r.stress, 1, &parts);
    if (expect_clean && p.n_hazards) fail_msg("unexpected hazard: %s", p.hazards[0].message);
    /* tensions: the largest equals the pretension, all positive */
    double tmax = 0, tmin = INFINITY;
    for (int k = 0; k < p.n_cables; k++) {
        assert_true(p.cables[k].tension > 0);
        tmax = fmax(tmax, p.cables[k].tension);
        tmin = fmin(tmin, p.cables[k].tension);
    }
    assert_true(fabs(tmax - parts.pretension) < 1e-9 * parts.pretension);
    /* check's tension ratio is the one the cut list gets (force density x length: the
     * prisms' ring and side cables differ in both) */
    assert_true(fabs(r.tension_ratio - tmin / tmax) < 1e-9);
    assert_true(r.tension_ratio > TG_TOL_LOW_TENSION);
    /* labels unique */
    for (int i = 0; i < p.n_struts; i++)
        for (int j = i + 1; j < p.n_struts; j++)
            assert_string_not_equal(p.struts[i].label, p.struts[j].label);
    for (int i = 0; i < p.n_cables; i++)
        for (int j = i + 1; j < p.n_cables; j++)
            assert_string_not_equal(p.cables[i].label, p.cables[j].label);
    /* every hole is exactly one cable end, and that end's label names its strut end */
    int *seen = calloc((size_t)p.n_holes, sizeof *seen);
    for (int k = 0; k < p.n_cables; k++)
        for (int e = 0; e < 2; e++) {
            int h = p.cables[k].hole[e];
            seen[h]++;
            assert_int_equal(p.holes[h].cable, k);
            assert_int_equal(p.holes[h].node, p.cables[k].node[e]);
            char want[64];
            snprintf(want, sizeof want, "%s \xe2\x86\x92 %s-%c", p.cables[k].label,
                     p.struts[p.holes[h].strut].label, p.holes[h].end ? 'B' : 'A');
            assert_string_equal(p.cables[k].end_label[e], want);
        }
    for (int h = 0; h < p.n_holes; h++)
        assert_int_equal(seen[h], 1);
    free(seen);
    /* groups: within a group cut lengths agree within the bin, and consecutive groups
     * start more than a bin apart */
    for (int k = 0; k < p.n_cables; k++) {
        const tg_fab_group *g = &p.groups[p.cables[k].group];
        assert_true(p.cables[k].cut >= g->min_cut && p.cables[k].cut <= g->max_cut);
        assert_true(g->max_cut - g->min_cut <= parts.length_bin);
    }
    for (int g = 1; g < p.n_groups; g++)
        assert_true(p.groups[g].min_cut - p.groups[g - 1].min_cut > parts.length_bin);
    tg_fab_plan_free(&p);
    tg_stability_free(&r);
}

/* What clears the contact errors, by hand: the ladder's struts are 1 design unit apart, so
 * at 40.37 mm per unit their axes are 40.37 mm apart against 60 + 5 mm. A build 1.62 times
 * larger puts them 65.40 mm apart (1.61: 64.996 mm, still a contact); tubes of 35.3 mm
 * leave 40.3 mm against 40.37 (35.4: 40.4, a contact). The ladder's cables (1 unit) stay
 * shorter than their two 40 mm terminals at 1.62 times: 2 cable_too_short errors remain. */
static void test_fixes(void **state)
{
    (void)state;
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    parts.scale = 0.04037;
    tg_structure s = {0};
    ladder(&s);
    double w[4] = {-1, -1, 1, 1};
    tg_error err = {0};
    tg_fab_plan p = plan_of(&s, w, 1, &parts);
    assert_int_equal(count_kind(&p, TG_FAB_TUBE_TUBE), 1);
    assert_int_equal(tg_fab_find_fixes(&s, w, 1, NULL, &p, &err), TG_OK);
    const tg_fab_fixes *f = &p.fixes;
    assert_true(f->searched);
    assert_int_equal(f->tube_tube, 1);
    assert_int_equal(f->cable_tube, 0);
    assert_true(fabs(f->scale_factor - 1.62) < 1e-12);
    assert_true(fabs(f->scale - 0.0654) < 1e-12);  /* 65.3994 mm rounded up to 65.40 */
    assert_true(fabs(f->height - 0.0654) < 1e-12); /* the z extent is 1 unit */
    assert_int_equal(f->scale_other_errors, 2);
    assert_string_equal(f->scale_other, "cable_too_short 2");
    assert_true(fabs(f->tube_od - 0.0353) < 1e-12);
    assert_true(fabs(f->strut_distance - 0.065 / 0.04037) < 1e-12);
    /* the remedies as the user types them, and one grid step short of each */
    double scales[2] = {f->scale, 0.04037 * 1.61}, ods[2] = {f->tube_od, 0.0354};
    for (int k = 0; k < 2; k++) {
        tg_fab_parts q = parts;
        q.scale = scales[k];
        tg_fab_plan t = plan_of(&s, w, 1, &q);
        assert_int_equal(count_kind(&t, TG_FAB_TUBE_TUBE), k);
        tg_fab_plan_free(&t);
        q = parts;
        q.tube_od = ods[k];
        t = plan_of(&s, w, 1, &q);
        assert_int_equal(count_kind(&t, TG_FAB_TUBE_TUBE), k);
        tg_fab_plan_free(&t);
    }
    /* the cover shows the three remedies, and three hazard lines fewer */
    assert_int_equal(tg_fab_cover_fix_lines(&p), 3);
    assert_int_equal(tg_fab_cover_hazards(&p), TG_FAB_COVER_HAZARDS - 3);
    char *rep = NULL, *js = tg_fab_fixes_json(&p);
    assert_int_equal(tg_fab_render_report(&p, NULL, &rep, &err), TG_OK);
    assert_non_null(strstr(rep, "--scale 65.40mm"));
    assert_non_null(strstr(rep, "--height 0.0654m"));
    assert_non_null(strstr(rep, "--tube-od 35.3mm"));
    assert_non_null(strstr(rep, "--min-strut-distance 1.61"));
    assert_non_null(js);
    assert_non_null(strstr(js, "\"factor\":1.62"));
    free(rep);
    free(js);
    tg_fab_plan_free(&p);
    /* hole clash by hand: two perpendicular cables 10 degrees apart leave R 10 deg - 6.5 mm
     * between their holes, 6 mm needed: R >= 12.5 mm / 0.17453 = 71.62 mm, so tubes of
     * 143.3 mm clear it (143.2: 12.4966 mm, a clash) */
    {
        tg_structure t = {0};
        double wt[7] = {-1, -1, -1, -1, 1, 1, 1};
        fan(&t, 10, 60);
        tg_fab_parts q = parts;
        q.scale = 1;
        tg_fab_plan h = plan_of(&t, wt, 1, &q);
        assert_int_equal(count_kind(&h, TG_FAB_HOLE_CLASH), 1);
        assert_int_equal(tg_fab_find_fixes(&t, wt, 1, NULL, &h, &err), TG_OK);
        assert_int_equal(h.fixes.hole_clash, 1);
        /* (the two far struts cross: a tube_tube too, with its own three remedy lines) */
        assert_int_equal(h.fixes.tube_tube, 1);
        assert_true(fabs(h.fixes.tube_od_up - 0.1433) < 1e-12);
        assert_int_equal(tg_fab_cover_fix_lines(&h), 1 + 3);
        double od[2] = {0.1433, 0.1432};
        for (int k = 0; k < 2; k++) {
            q.tube_od = od[k];
            tg_fab_plan u = plan_of(&t, wt, 1, &q);
            assert_int_equal(count_kind(&u, TG_FAB_HOLE_CLASH), k);
            tg_fab_plan_free(&u);
        }
        assert_int_equal(tg_fab_render_report(&h, NULL, &rep, &err), TG_OK);
        assert_non_null(strstr(rep, "--tube-od 143.3mm"));
        free(rep);
        tg_fab_plan_free(&h);
        tg_structure_free(&t);
    }
    /* buckling by hand: the ladder's struts carry 1000 N (the pretension); 20 x 0.5 mm tubes
     * buckle (Euler, factor 3); the wall that holds is the least t on the 0.1 mm grid with
     * pi^2 E I(t) / l^2 >= 3000 N, I(t) = pi/64 (D^4 - (D - 2t)^4), l the cut length */
    {
        tg_fab_parts q = parts;
        q.scale = 1;
        q.tube_od = 0.02;
        q.tube_wall = 0.0005;
        tg_fab_plan b = plan_of(&s, w, 1, &q);
        assert_int_equal(count_kind(&b, TG_FAB_STRUT_BUCKLING), 2);
        assert_int_equal(tg_fab_find_fixes(&s, w, 1, NULL, &b, &err), TG_OK);
        assert_int_equal(b.fixes.buckling, 2);
        double l = b.struts[0].cut, D = q.tube_od, want = 0;
        for (int k = 5; k <= 100 && !want; k++) {
            double t = k * 1e-4, in = D - 2 * t;
            double I = M_PI / 64 * (D * D * D * D - in * in * in * in);
            if (M_PI * M_PI * q.tube_modulus * I / (l * l) >= q.buckling_factor * 1000) want = t;
        }
        assert_true(want > q.tube_wall);
        assert_true(fabs(b.fixes.tube_wall - want) < 1e-12);
        q.tube_wall = want;
        tg_fab_plan u = plan_of(&s, w, 1, &q);
        assert_int_equal(count_kind(&u, TG_FAB_STRUT_BUCKLING), 0);
        tg_fab_plan_free(&u);
        q.tube_wall = want - 1e-4;
        u = plan_of(&s, w, 1, &q);
        assert_int_equal(count_kind(&u, TG_FAB_STRUT_BUCKLING), 2);
        tg_fab_plan_free(&u);
        tg_fab_plan_free(&b);
    }
    /* no contact: nothing to search, nothing written */
    parts.scale = 1;
    p = plan_of(&s, w, 1, &parts);
    assert_int_equal(tg_fab_find_fixes(&s, w, 1, NULL, &p, &err), TG_OK);
    assert_int_equal(p.fixes.tube_tube + p.fixes.cable_tube + p.fixes.hole_clash + p.fixes.buckling,
                     0);
    assert_true(p.fixes.scale_factor == 0 && p.fixes.tube_od == 0 && p.fixes.tube_od_up == 0);
    assert_null(tg_fab_fixes_json(&p));
    tg_fab_plan_free(&p);
    tg_structure_free(&s);
    /* crossing struts (axes at distance 0): neither a larger build nor thinner tubes */
    const double xyz[12] = {0, 0, 0, 1, 0, 0, 0.5, -0.5, 0, 0.5, 0.5, 0};
    const int cables[4] = {0, 2, 1, 3};
    build(&s, 2, xyz, 2, cables);
    p = plan_of(&s, w, 1, &parts);
    assert_int_equal(count_kind(&p, TG_FAB_TUBE_TUBE), 1);
    assert_int_equal(tg_fab_find_fixes(&s, w, 1, NULL, &p, &err), TG_OK);
    assert_true(p.fixes.scale_factor == 0 && p.fixes.tube_od == 0);
    assert_int_equal(tg_fab_render_report(&p, NULL, &rep, &err), TG_OK);
    assert_non_null(strstr(rep, "no build up to 10 times larger clears them"));
    assert_non_null(strstr(rep, "no thinner tube"));
    free(rep);
    tg_fab_plan_free(&p);
    tg_structure_free(&s);
}

static void test_classics(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_prism(&s, 3, tg_gen_prism_stable_twist(3), 1, 1, &err), TG_OK);
    check_classic(&s, 1);
    assert_int_equal(tg_gen_prism(&s, 12, tg_gen_prism_stable_twist(12), 1, 1, &err), TG_OK);
    check_classic(&s, 0);
    assert_int_equal(tg_gen_icosahedron(&s, 1.5, 0.75, &err), TG_OK);
    check_classic(&s, 1);
    tg_structure_free(&s);
}

static void test_labels_width(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_prism(&s, 120, tg_gen_prism_stable_twist(120), 1, 5, &err), TG_OK);
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    double *w = unit_stress(&s);
    tg_fab_plan p = plan_of(&s, w, 1, &parts);
    assert_string_equal(p.struts[0].label, "S001");
    assert_string_equal(p.struts[119].label, "S120");
    assert_string_equal(p.cables[0].label, "C001");
    assert_string_equal(p.cables[359].label, "C360");
    tg_fab_plan_free(&p);
    free(w);
    tg_structure_free(&s);
}

static void test_units(void **state)
{
    (void)state;
    tg_error err = {0};
    double m;
    assert_int_equal(tg_fab_parse_length("60mm", &m, &err), TG_OK);
    assert_true(m == 0.06);
    assert_int_equal(tg_fab_parse_length("2.3m", &m, &err), TG_OK);
    assert_true(m == 2.3);
    assert_int_equal(tg_fab_parse_length("0.5in", &m, &err), TG_OK);
    assert_true(fabs(m - 0.0127) < 1e-18);
    assert_int_equal(tg_fab_parse_length("6 cm", &m, &err), TG_OK);
    assert_true(m == 0.06);
    assert_int_equal(tg_fab_parse_length("2ft", &m, &err), TG_OK);
    assert_true(fabs(m - 0.6096) < 1e-16);
    assert_int_equal(tg_fab_parse_length("1.5", &m, &err), TG_OK);
    assert_true(m == 1.5);
    assert_int_equal(tg_fab_parse_length("60 furlongs", &m, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "furlongs"));
    assert_int_equal(tg_fab_parse_length("mm", &m, &err), TG_ERR_INVALID);
    assert_int_equal(tg_fab_parse_length("", &m, &err), TG_ERR_INVALID);
    /* round trip: format in each unit, parse back to the same double */
    const char *units[5] = {"mm", "cm", "m", "in", "ft"};
    const double vals[6] = {0.06, 2.3, 0.0127, 1.0 / 3.0, 123.456789, 4e-4};
    for (int u = 0; u < 5; u++)
        for (int v = 0; v < 6; v++) {
            char buf[64];
            assert_int_equal(tg_fab_format_length(vals[v], units[u], buf, sizeof buf, &err), TG_OK);
            assert_non_null(strstr(buf, units[u]));
            assert_int_equal(tg_fab_parse_length(buf, &m, &err), TG_OK);
            if (fabs(m - vals[v]) > 4.5e-16 * vals[v])
                fail_msg("%s -> %.17g, expected %.17g", buf, m, vals[v]);
        }
    /* text -> metres -> text is the identity for the lengths people type */
    const char *typed[] = {"60mm", "2.3m", "0.5in", "6.5mm", "12in", "2ft", "1.25cm", "0.004m"};
    for (size_t k = 0; k < sizeof typed / sizeof typed[0]; k++) {
        char buf[64], unit[4];
        assert_int_equal(tg_fab_parse_length(typed[k], &m, &err), TG_OK);
        const char *e = typed[k] + strlen(typed[k]);
        while (e > typed[k] && e[-1] >= 'a' && e[-1] <= 'z')
            e--;
        snprintf(unit, sizeof unit, "%s", e);
        assert_int_equal(tg_fab_format_length(m, unit, buf, sizeof buf, &err), TG_OK);
        assert_string_equal(buf, typed[k]);
    }
    char buf[64];
    assert_int_equal(tg_fab_format_length(0.06, "mm", buf, sizeof buf, &err), TG_OK);
    assert_string_equal(buf, "60mm");
    assert_true(tg_fab_unit_metres("in") == 0.0254);
    assert_true(tg_fab_unit_metres("parsec") == 0);
    /* fuzz findings (tests/fuzz/crashes/length/): 1e308 m overflowed in mm (the formatter
     * wrote "infmm"); a subnormal length read from hex ("0x1e31p-1036") was written in a
     * decimal spelling that strtod refuses. Such lengths are now refused on reading, and
     * the formatter refuses what it cannot convert. */
    assert_int_equal(tg_fab_parse_length("1e308m", &m, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "out of range"));
    assert_int_equal(tg_fab_parse_length("0x1e31p-1036", &m, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "out of range"));
    assert_int_equal(tg_fab_format_length(1e308, "mm", buf, sizeof buf, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "out of range"));
    assert_int_equal(tg_fab_parse_length("1e12m", &m, &err), TG_OK);
    assert_int_equal(tg_fab_parse_length("1e-13m", &m, &err), TG_ERR_INVALID);
    assert_int_equal(tg_fab_parse_length("0.000000001mm", &m, &err), TG_OK);
    assert_int_equal(tg_fab_parse_length("0mm", &m, &err), TG_OK);
    /* at the bounds every unit round-trips */
    const double bounds[] = {TG_FAB_LENGTH_MIN, TG_FAB_LENGTH_MAX, -TG_FAB_LENGTH_MIN};
    const char *us[] = {"mm", "cm", "m", "in", "ft"};
    for (int b = 0; b < 3; b++)
        for (int u = 0; u < 5; u++) {
            double back = 0;
            assert_int_equal(tg_fab_format_length(bounds[b], us[u], buf, sizeof buf, &err), TG_OK);
            assert_int_equal(tg_fab_parse_length(buf, &back, &err), TG_OK);
        }
}

static void test_parts_invalid(void **state)
{
    (void)state;
    tg_fab_parts p;
    tg_error err = {0};
    tg_fab_parts_default(&p);
    assert_int_equal(tg_fab_parts_validate(&p, &err), TG_OK);
    p.hole_d = 0.07;
    assert_int_equal(tg_fab_parts_validate(&p, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "--hole-d"));
    tg_fab_parts_default(&p);
    p.pretension = 0;
    assert_int_equal(tg_fab_parts_validate(&p, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "--pretension"));
    tg_fab_parts_default(&p);
    p.min_insertion_deg = 95;
    assert_int_equal(tg_fab_parts_validate(&p, &err), TG_ERR_INVALID);
    /* an impure design is refused */
    tg_structure s = {0};
    assert_int_equal(tg_structure_alloc(&s, 3, 2, 0, &err), TG_OK);
    const double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    memcpy(s.nodes, xyz, sizeof xyz);
    s.struts[0] = (tg_pair){0, 1};
    s.struts[1] = (tg_pair){1, 2};
    tg_fab_parts_default(&p);
    tg_fab_plan plan;
    assert_int_equal(tg_fab_plan_build(&s, NULL, 1, &p, &plan, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "pure"));
    tg_fab_plan_free(&plan);
    tg_structure_free(&s);
}

static void test_segment_distance(void **state)
{
    (void)state;
    const double a0[3] = {0, 0, 0}, a1[3] = {1, 0, 0};
    const double b0[3] = {0.5, -1, 2}, b1[3] = {0.5, 1, 2};
    assert_true(fabs(tg_fab_segment_distance(a0, a1, b0, b1) - 2) < 1e-15);
    const double c0[3] = {3, 0, 0}, c1[3] = {4, 0, 0}; /* collinear, gap 2 */
    assert_true(fabs(tg_fab_segment_distance(a0, a1, c0, c1) - 2) < 1e-15);
    const double d0[3] = {2, 1, 0}, d1[3] = {5, 1, 0}; /* parallel, offset */
    assert_true(fabs(tg_fab_segment_distance(a0, a1, d0, d1) - sqrt(2)) < 1e-15);
}

static int count_entries(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (!strncmp(e->d_name, prefix, strlen(prefix))) n++;
    closedir(d);
    return n;
}

static void test_write_dir(void **state)
{
    (void)state;
    char base[] = "/tmp/tg_fab_XXXXXX";
    assert_non_null(mkdtemp(base));
    char dir[256], path[600];
    snprintf(dir, sizeof dir, "%s/out", base);
    tg_structure s = {0};
    ladder(&s);
    double w[4] = {-1, -1, 1, 1};
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    tg_fab_plan p = plan_of(&s, w, 1, &parts);
    tg_fab_source src = {"ladder.json", "ladder", "super-stable", 0};
    tg_error err = {0};
    assert_int_equal(tg_fab_write_dir(&p, &src, dir, NULL, &err), TG_OK);
    const char *files[6] = {"fabrication.json", "struts.csv", "cables.csv",
                            "holes.csv",        "bom.csv",    "report.txt"};
    for (int k = 0; k < 6; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[k]);
        assert_int_equal(access(path, R_OK), 0);
    }
    /* replacing a previous output works and leaves no temporary beside it */
    assert_int_equal(tg_fab_write_dir(&p, &src, dir, NULL, &err), TG_OK);
    assert_int_equal(count_entries(base, "out"), 1);
    /* a folder that is not ours is never replaced */
    char other[300];
    snprintf(other, sizeof other, "%s/mine", base);
    mkdir(other, 0755);
    snprintf(path, sizeof path, "%s/thesis.tex", other);
    FILE *f = fopen(path, "w");
    fputs("precious", f);
    fclose(f);
    assert_int_equal(tg_fab_write_dir(&p, &src, other, NULL, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "not replacing"));
    assert_int_equal(access(path, R_OK), 0);
    assert_int_equal(count_entries(base, "mine"), 1);
    /* the JSON holds the promised fields */
    char *text = NULL;
    assert_int_equal(tg_fab_render_json(&p, &src, &text, &err), TG_OK);
    const char *keys[] = {"\"holes\"",         "\"strut_index\"",      "\"cable_index\"",
                          "\"from_node_mm\"",  "\"from_tube_end_mm\"", "\"angle_deg\"",
                          "\"insertion_deg\"", "\"in_situ_mm\"",       "\"wire_in_situ_mm\"",
                          "\"cut_mm\"",        "\"tension_n\"",        "\"group\"",
                          "\"extension_mm\"",  "\"hazards\"",          "\"bom\""};
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++)
        if (!strstr(text, keys[k])) fail_msg("fabrication.json lacks %s", keys[k]);
    free(text);
    /* CSV: header with units, one row per hole */
    assert_int_equal(tg_fab_render_holes_csv(&p, &text, &err), TG_OK);
    int lines = 0;
    for (char *c = text; *c; c++)
        lines += *c == '\n';
    assert_int_equal(lines, 1 + p.n_holes);
    assert_non_null(strstr(text, "from_tube_end_mm"));
    free(text);
    tg_fab_plan_free(&p);
    tg_structure_free(&s);
    tu_system("rm -rf '%s'", base);
}

/* Anchors (a support structure's attachment points, support.h): one vertical 1 m strut,
 * two horizontal 1 m cables from its ends to two anchors. A hole at each tube end only;
 * in situ = 1 - r / sin 90 = 0.97 m (nothing is taken off at the anchor), wire = in situ
 * - 2 x 40 mm of terminals; the end names say where each end goes. */
static void test_anchors(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_structure_alloc(&s, 4, 1, 2, &err), TG_OK);
    const double xyz[12] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1};
    memcpy(s.nodes, xyz, sizeof xyz);
    s.struts[0] = (tg_pair){0, 1};
    s.cables[0] = (tg_pair){0, 2};
    s.cables[1] = (tg_pair){3, 1};
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    const char *anchors[4] = {NULL, NULL, "hook #1", "hook #2"};
    double w[3] = {-1, 1, 1};
    tg_fab_plan p;
    assert_int_equal(tg_fab_plan_build_anchored(&s, w, 1, &parts, anchors, &p, &err), TG_OK);
    assert_int_equal(p.n_holes, 2);
    assert_int_equal(p.bom.holes, 2);
    for (int k = 0; k < 2; k++) {
        const tg_fab_cable *c = &p.cables[k];
        int a =
            k == 0 ? 1 : 0; /* the anchor end: node 2 is cable 0's end 1, node 3 cable 1's end 0 */
        assert_int_equal(c->strut[a], -1);
        assert_int_equal(c->hole[a], -1);
        assert_int_equal(c->strut[1 - a], 0);
        assert_true(c->hole[1 - a] >= 0);
        assert_true(fabs(c->in_situ - 0.97) < 1e-12);
        assert_true(fabs(c->wire - 0.89) < 1e-12);
        assert_true(fabs(c->end_pos[a][0] - 1) < 1e-15);
    }
    assert_string_equal(p.cables[0].end_name[0], "S01-A");
    assert_string_equal(p.cables[0].end_name[1], "hook #1");
    assert_non_null(strstr(p.cables[1].end_label[0], "C002"));
    assert_non_null(strstr(p.cables[1].end_label[0], "hook #2"));
    assert_int_equal(p.n_hazards, 0);
    tg_fab_plan_free(&p);
    /* without the anchors the design is impure: refused; an anchor that is a tube end too */
    assert_int_equal(tg_fab_plan_build(&s, w, 1, &parts, &p, &err), TG_ERR_INVALID);
    tg_fab_plan_free(&p);
    const char *wrong[4] = {"hook #0", NULL, "hook #1", "hook #2"};
    assert_int_equal(tg_fab_plan_build_anchored(&s, w, 1, &parts, wrong, &p, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "node 0 is in 1 strut(s)"));
    tg_fab_plan_free(&p);
    const char *missing[4] = {NULL, NULL, "hook #1", NULL};
    assert_int_equal(tg_fab_plan_build_anchored(&s, w, 1, &parts, missing, &p, &err),
                     TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "node 3 is in 0 strut(s)"));
    tg_fab_plan_free(&p);
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_holes),
        cmocka_unit_test(test_rotation_invariance),
        cmocka_unit_test(test_cut_length),
        cmocka_unit_test(test_hazards),
        cmocka_unit_test(test_fixes),
        cmocka_unit_test(test_anchors),
        cmocka_unit_test(test_classics),
        cmocka_unit_test(test_labels_width),
        cmocka_unit_test(test_units),
        cmocka_unit_test(test_parts_invalid),
        cmocka_unit_test(test_segment_distance),
        cmocka_unit_test(test_write_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
