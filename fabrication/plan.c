/* plan.c: holes, tube and cable lengths, tensions, labels, length groups and the bill of
 * materials. The physical model and the conventions are stated in fab.h. Pure geometry:
 * no I/O. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fab.h"
#include "fab_geom.h"
#include "tg_tol.h"

void tg_fab_plan_free(tg_fab_plan *p)
{
    if (!p) return;
    free(p->struts);
    free(p->cables);
    free(p->holes);
    free(p->strut_first_hole);
    free(p->groups);
    free(p->hazards);
    memset(p, 0, sizeof *p);
}

int tg_fab_plan_errors(const tg_fab_plan *p)
{
    int n = 0;
    for (int k = 0; k < p->n_hazards; k++)
        n += p->hazards[k].severity == TG_FAB_ERROR;
    return n;
}

static int n_digits(int n)
{
    int d = 1;
    while (n >= 10) {
        n /= 10;
        d++;
    }
    return d;
}

/* Group letters: A..Z, then AA, AB, ... (bijective base 26). */
static void group_letter(int g, char out[8])
{
    char tmp[8];
    int n = 0;
    g += 1;
    while (g > 0 && n < 7) {
        g -= 1;
        tmp[n++] = (char)('A' + g % 26);
        g /= 26;
    }
    for (int i = 0; i < n; i++)
        out[i] = tmp[n - 1 - i];
    out[n] = 0;
}

/* Twelve colours that stay distinct on paper and stickers (a qualitative palette,
 * ColorBrewer "Paired"); group g takes colour g mod 12. */
static const char *PALETTE[12] = {"#1f78b4", "#e31a1c", "#33a02c", "#ff7f00", "#6a3d9a", "#b15928",
                                  "#a6cee3", "#fb9a99", "#b2df8a", "#fdbf6f", "#cab2d6", "#ffff99"};

typedef struct cut_key {
    double cut;
    int index;
} cut_key;

static int by_cut(const void *a, const void *b)
{
    const cut_key *x = a, *y = b;
    if (x->cut != y->cut) return x->cut < y->cut ? -1 : 1;
    return (x->index > y->index) - (x->index < y->index);
}

static tg_status make_groups(tg_fab_plan *p, tg_error *err)
{
    if (p->n_cables == 0) return TG_OK;
    cut_key *order = malloc(sizeof *order * (size_t)p->n_cables);
    p->groups = calloc((size_t)p->n_cables, sizeof *p->groups);
    if (!order || !p->groups) {
        free(order);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory (length groups)");
    }
    for (int k = 0; k < p->n_cables; k++)
        order[k] = (cut_key){p->cables[k].cut, k};
    qsort(order, (size_t)p->n_cables, sizeof *order, by_cut);
    int g = -1;
    double first = 0;
    for (int r = 0; r < p->n_cables; r++) {
        tg_fab_cable *c = &p->cables[order[r].index];
        if (g < 0 || c->cut - first > p->parts.length_bin) {
            g++;
            first = c->cut;
            group_letter(g, p->groups[g].letter);
            snprintf(p->groups[g].colour, sizeof p->groups[g].colour, "%s", PALETTE[g % 12]);
            p->groups[g].min_cut = c->cut;
        }
        c->group = g;
        p->groups[g].count++;
        p->groups[g].max_cut = c->cut;
    }
    p->n_groups = g + 1;
    for (int k = 0; k < p->n_groups; k++)
        p->groups[k].nominal_cut = 0.5 * (p->groups[k].min_cut + p->groups[k].max_cut);
    free(order);
    return TG_OK;
}

/* The reference direction of a tube with unit axis u (fab.h: design +z projected, or +x). */
static void reference_line(const double u[3], double ref[3])
{
    const double z[3] = {0, 0, 1}, x[3] = {1, 0, 0};
    v3_axpy(ref, z, -v3_dot(z, u), u);
    if (v3_norm(ref) < TG_FAB_REF_MIN_SIN) v3_axpy(ref, x, -v3_dot(x, u), u);
    v3_unit(ref);
}

tg_status tg_fab_plan_build(const tg_structure *s, const double *stress, int certified,
                            const tg_fab_parts *parts, tg_fab_plan *out, tg_error *err)
{
    return tg_fab_plan_build_anchored(s, stress, certified, parts, NULL, out, err);
}

/* Pure, or every anchor in no strut and every other node in exactly one. */
static tg_status check_nodes(const tg_structure *s, const char *const *anchors, tg_error *err)
{
    if (!anchors) {
        if (tg_structure_is_pure(s)) return TG_OK;
        return tg_error_set(err, TG_ERR_INVALID,
                            "fabrication needs a pure tensegrity (every node the end of exactly "
                            "one strut): a hole is placed on the tube of the cable's node");
    }
    int *count = calloc((size_t)s->n_nodes + 1, sizeof(int));
    if (!count) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    for (int k = 0; k < s->n_struts; k++) {
        count[s->struts[k].a]++;
        count[s->struts[k].b]++;
    }
    tg_status st = TG_OK;
    for (int i = 0; i < s->n_nodes && !st; i++)
        if (anchors[i] ? count[i] != 0 : count[i] != 1)
            st = tg_error_set(err, TG_ERR_INVALID, "node %d is in %d strut(s): %s", i, count[i],
                              anchors[i] ? "an anchor (an object's attachment point) is in none"
                                         : "a tube node is the end of exactly one strut");
    free(count);
    return st;
}

tg_status tg_fab_plan_build_anchored(const tg_structure *s, const double *stress, int certified,
                                     const tg_fab_parts *parts, const char *const *anchors,
                                     tg_fab_plan *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    tg_status st = tg_fab_parts_validate(parts, err);
    if (st) return st;
    if (s->n_struts < 1)
        return tg_error_set(err, TG_ERR_INVALID, "the design has no strut: nothing to fabricate");
    if ((st = check_nodes(s, anchors, err))) return st;
    out->parts = *parts;
    out->certified = certified;
    const int n = s->n_nodes, ns = s->n_struts, nc = s->n_cables;
    const double r = parts->tube_od / 2, sc = parts->scale;
    out->n_struts = ns;
    out->n_cables = nc;
    out->n_holes = 2 * nc;
    double *P = malloc(sizeof *P * 3 * (size_t)n);
    int *node_strut = malloc(sizeof *node_strut * (size_t)n);
    int *node_end = malloc(sizeof *node_end * (size_t)n);
    int *inc_off = calloc((size_t)n + 1, sizeof *inc_off);
    int *inc = malloc(sizeof *inc * (2 * (size_t)nc + 1));
    out->struts = calloc((size_t)ns, sizeof *out->struts);
    out->cables = calloc((size_t)nc + 1, sizeof *out->cables);
    out->holes = calloc(2 * (size_t)nc + 1, sizeof *out->holes);
    out->strut_first_hole = calloc((size_t)ns + 1, sizeof *out->strut_first_hole);
    if (!P || !node_strut || !node_end || !inc_off || !inc || !out->struts || !out->cables ||
        !out->holes || !out->strut_first_hole) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory (fabrication plan of %d members)",
                          ns + nc);
        goto done;
    }
    for (int i = 0; i < 3 * n; i++)
        P[i] = s->nodes[i] * sc;
    for (int i = 0; i < n; i++)
        node_strut[i] = node_end[i] = -1; /* anchors stay so */
    for (int k = 0; k < nc; k++)
        out->cables[k].hole[0] = out->cables[k].hole[1] = -1;
    for (int k = 0; k < ns; k++) {
        node_strut[s->struts[k].a] = k;
        node_end[s->struts[k].a] = 0;
        node_strut[s->struts[k].b] = k;
        node_end[s->struts[k].b] = 1;
    }
    /* Cables incident to each node, in cable-index order (CSR). */
    for (int k = 0; k < nc; k++) {
        inc_off[s->cables[k].a + 1]++;
        inc_off[s->cables[k].b + 1]++;
    }
    for (int i = 0; i < n; i++)
        inc_off[i + 1] += inc_off[i];
    {
        int *fill = calloc((size_t)n, sizeof *fill);
        if (!fill) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        for (int k = 0; k < nc; k++) {
            inc[inc_off[s->cables[k].a] + fill[s->cables[k].a]++] = k;
            inc[inc_off[s->cables[k].b] + fill[s->cables[k].b]++] = k;
        }
        free(fill);
    }

    /* Tension scale: T = omega * length, the most loaded cable at the pretension. */
    double tmax = 0;
    for (int k = 0; k < nc && stress; k++) {
        double len = v3_dist(&P[3 * s->cables[k].a], &P[3 * s->cables[k].b]);
        double t = stress[ns + k] * len;
        if (t > tmax) tmax = t;
    }
    out->tension_scale = tmax > 0 ? parts->pretension / tmax : 0;

    const int wid_s = n_digits(ns) > 2 ? n_digits(ns) : 2;
    const int wid_c = n_digits(nc) > 3 ? n_digits(nc) : 3;
    int h = 0;
    for (int k = 0; k < ns; k++) {
        tg_fab_strut *t = &out->struts[k];
        if (snprintf(t->label, sizeof t->label, "S%0*d", wid_s, k + 1) >= (int)sizeof t->label) {
            st = tg_error_set(err, TG_ERR_INTERNAL, "strut label overflow");
            goto done;
        }
        t->node[0] = s->struts[k].a;
        t->node[1] = s->struts[k].b;
        const double *pa = &P[3 * t->node[0]], *pb = &P[3 * t->node[1]];
        double u[3], w[3];
        v3_sub(u, pb, pa);
        t->axis_len = v3_unit(u);
        reference_line(u, t->ref);
        v3_cross(w, u, t->ref);
        t->force = stress ? -stress[k] * t->axis_len * out->tension_scale : 0;
        out->strut_first_hole[k] = h;
        for (int e = 0; e < 2; e++) {
            const int node = t->node[e];
            const double *pn = &P[3 * node];
            double ax[3]; /* axis into the tube from this end */
            for (int i = 0; i < 3; i++)
                ax[i] = e == 0 ? u[i] : -u[i];
            double need_ext = 0;
            int first_of_end = h;
            for (int q = inc_off[node]; q < inc_off[node + 1]; q++) {
                const int c = inc[q];
                const int far = s->cables[c].a == node ? s->cables[c].b : s->cables[c].a;
                tg_fab_hole *hl = &out->holes[h];
                hl->strut = k;
                hl->end = e;
                hl->node = node;
                hl->cable = c;
                hl->far_node = far;
                double d[3], perp[3];
                v3_sub(d, &P[3 * far], pn);
                v3_unit(d);
                memcpy(hl->dir, d, sizeof hl->dir);
                double cth = v3_dot(d, ax);
                if (cth > 1) cth = 1;
                if (cth < -1) cth = -1;
                v3_axpy(perp, d, -cth, ax);
                double sth = v3_unit(perp);
                if (sth < TG_FAB_MIN_SIN) {
                    /* Cable along the axis: no azimuth; report it on the reference line. */
                    sth = TG_FAB_MIN_SIN;
                    memcpy(perp, t->ref, sizeof perp);
                }
                hl->theta_deg = acos(cth) * FAB_DEG;
                hl->insertion_deg = hl->theta_deg <= 90 ? hl->theta_deg : 180 - hl->theta_deg;
                hl->tilt_deg = 90 - hl->insertion_deg;
                hl->from_node = r * cth / sth;
                v3_axpy(hl->pos, pn, r / sth, d);
                double az = atan2(v3_dot(perp, w), v3_dot(perp, t->ref)) * FAB_DEG;
                if (az < 0) az += 360;
                if (az >= 360) az -= 360;
                hl->angle_deg = az;
                hl->elongated = parts->hole_d / sth;
                double ext = parts->edge_distance + hl->elongated / 2 - hl->from_node;
                if (ext > need_ext) need_ext = ext;
                out->cables[c].hole[s->cables[c].a == node ? 0 : 1] = h;
                h++;
            }
            t->ext[e] = need_ext;
            t->n_holes[e] = h - first_of_end;
            for (int q = first_of_end; q < h; q++)
                out->holes[q].from_tube_end = need_ext + out->holes[q].from_node;
        }
        t->cut = t->axis_len + t->ext[0] + t->ext[1];
        t->buckling_load = tg_fab_euler_load(parts, t->cut);
        v3_axpy(t->end_pos[0], pa, -t->ext[0], u);
        v3_axpy(t->end_pos[1], pb, t->ext[1], u);
    }
    out->strut_first_hole[ns] = h;
    out->n_holes = h; /* one per cable end at a tube: 2 nc without anchors */

    const double EA = parts->cable_modulus * tg_fab_cable_area(parts);
    for (int k = 0; k < nc; k++) {
        tg_fab_cable *c = &out->cables[k];
        if (snprintf(c->label, sizeof c->label, "C%0*d", wid_c, k + 1) >= (int)sizeof c->label) {
            st = tg_error_set(err, TG_ERR_INTERNAL, "cable label overflow");
            goto done;
        }
        c->node[0] = s->cables[k].a;
        c->node[1] = s->cables[k].b;
        c->length = v3_dist(&P[3 * c->node[0]], &P[3 * c->node[1]]);
        double off = 0;
        for (int e = 0; e < 2; e++) {
            c->strut[e] = node_strut[c->node[e]];
            c->end[e] = node_end[c->node[e]];
            if (c->strut[e] < 0) { /* an anchor: the wire runs to the point itself */
                memcpy(c->end_pos[e], &P[3 * c->node[e]], sizeof c->end_pos[e]);
                snprintf(c->end_name[e], sizeof c->end_name[e], "%s", anchors[c->node[e]]);
            } else {
                const tg_fab_hole *hl = &out->holes[c->hole[e]];
                /* Distance from the node to its hole along the cable: r / sin(theta). */
                off += v3_dist(hl->pos, &P[3 * c->node[e]]);
                memcpy(c->end_pos[e], hl->pos, sizeof c->end_pos[e]);
                snprintf(c->end_name[e], sizeof c->end_name[e], "%s-%c",
                         out->struts[c->strut[e]].label, c->end[e] ? 'B' : 'A');
            }
            char lab[sizeof c->end_label[e]];
            snprintf(lab, sizeof lab, "%s \xe2\x86\x92 %s", out->cables[k].label, c->end_name[e]);
            memcpy(c->end_label[e], lab, sizeof lab);
        }
        /* Signed: holes that would pass each other give a negative length (a hazard). */
        c->in_situ = c->length - off;
        c->wire = c->in_situ - 2 * parts->terminal_allowance;
        c->force_density = stress ? stress[ns + k] : 0;
        c->tension = c->force_density * c->length * out->tension_scale;
        c->rest = c->wire / (1 + c->tension / EA);
        c->cut = c->rest + 2 * parts->loop_allowance;
    }
    if ((st = make_groups(out, err))) goto done;

    tg_fab_bom *b = &out->bom;
    b->tubes = ns;
    b->cables = nc;
    b->holes = out->n_holes;
    b->bolts = out->n_holes;
    b->terminals = 2 * nc;
    const double ro = r, ri = r - parts->tube_wall;
    for (int k = 0; k < ns; k++) {
        b->tube_m += out->struts[k].cut;
        if (out->struts[k].cut > b->longest_tube_m) b->longest_tube_m = out->struts[k].cut;
        if (out->struts[k].force > b->max_compression_n)
            b->max_compression_n = out->struts[k].force;
    }
    b->tube_kg = b->tube_m * M_PI * (ro * ro - ri * ri) * parts->tube_density;
    for (int k = 0; k < nc; k++) {
        b->cable_m += out->cables[k].cut;
        if (out->cables[k].cut > b->longest_cable_m) b->longest_cable_m = out->cables[k].cut;
        if (out->cables[k].tension > b->max_tension_n) b->max_tension_n = out->cables[k].tension;
    }
    st = tg_fab_run_checks(out, err);
done:
    free(P);
    free(node_strut);
    free(node_end);
    free(inc_off);
    free(inc);
    return st;
}
