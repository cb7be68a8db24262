/* preview.c: the scene of preview.glb (print.h): one unit cylinder (radius 1, +Y from 0
 * to 1) placed by each node's translation, rotation and scale. Tubes at their outer
 * diameter and cut length, cables at their diameter hole to hole, holes as short bolts
 * (hole diameter, 1.5 x OD long) along the drilling direction. Written by the tinygltf
 * shim (gltf_tiny.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fab_geom.h"
#include "gltf_tiny.h"
#include "print.h"

#define SEG 16

/* Design (x, y, z) metres -> glTF (x, z, -y), +Y up. */
static void to_gltf(const double d[3], double g[3])
{
    g[0] = d[0];
    g[1] = d[2];
    g[2] = -d[1];
}

/* Place the unit cylinder from a to b (glTF coordinates) with radius rho. */
static void place(tg_gltf_node *n, const double a[3], const double b[3], double rho)
{
    double d[3];
    v3_sub(d, b, a);
    double len = v3_unit(d);
    memcpy(n->translation, a, sizeof n->translation);
    /* shortest rotation taking +Y to d: q = (y x d, 1 + y.d), normalised */
    double w = 1 + d[1], x = d[2], y = 0, z = -d[0];
    double qn = sqrt(w * w + x * x + y * y + z * z);
    if (qn < 1e-12) { /* d = -Y: half-turn about X */
        n->rotation[0] = 1;
        n->rotation[1] = n->rotation[2] = n->rotation[3] = 0;
    } else {
        n->rotation[0] = x / qn;
        n->rotation[1] = y / qn;
        n->rotation[2] = z / qn;
        n->rotation[3] = w / qn;
    }
    n->scale[0] = n->scale[2] = rho;
    n->scale[1] = len > 0 ? len : 1e-9;
}

enum { MAT_STRUT, MAT_CABLE, MAT_HAZARD, MAT_HOLE };
enum { N_EXTRAS = 10 };

tg_status tg_fab_render_glb(const tg_fab_plan *p, unsigned char **out, size_t *len, tg_error *err)
{
    /* unit cylinder: side (2 rings) + two caps (centre + ring) */
    enum { NV = 4 * SEG + 2, NI = 12 * SEG };
    float pos[3 * NV], nrm[3 * NV];
    uint32_t idx[NI];
    int v = 0, t = 0;
    for (int i = 0; i < SEG; i++) {
        double a = 2 * M_PI * i / SEG;
        float cx = (float)cos(a), cz = (float)sin(a);
        for (int h = 0; h < 2; h++) {
            pos[3 * v] = cx, pos[3 * v + 1] = (float)h, pos[3 * v + 2] = cz;
            nrm[3 * v] = cx, nrm[3 * v + 1] = 0, nrm[3 * v + 2] = cz;
            v++;
        }
    }
    for (int i = 0; i < SEG; i++) { /* side quads, outward (counter-clockwise seen outside) */
        uint32_t b0 = (uint32_t)(2 * i), t0 = b0 + 1, b1 = (uint32_t)(2 * ((i + 1) % SEG)),
                 t1 = b1 + 1;
        idx[t++] = b0, idx[t++] = t0, idx[t++] = b1;
        idx[t++] = b1, idx[t++] = t0, idx[t++] = t1;
    }
    for (int h = 0; h < 2; h++) {
        uint32_t c0 = (uint32_t)v;
        float ny = h ? 1.0f : -1.0f;
        pos[3 * v] = 0, pos[3 * v + 1] = (float)h, pos[3 * v + 2] = 0;
        nrm[3 * v] = 0, nrm[3 * v + 1] = ny, nrm[3 * v + 2] = 0;
        v++;
        for (int i = 0; i < SEG; i++) {
            double a = 2 * M_PI * i / SEG;
            pos[3 * v] = (float)cos(a), pos[3 * v + 1] = (float)h, pos[3 * v + 2] = (float)sin(a);
            nrm[3 * v] = 0, nrm[3 * v + 1] = ny, nrm[3 * v + 2] = 0;
            v++;
        }
        for (int i = 0; i < SEG; i++) {
            uint32_t r0 = c0 + 1 + (uint32_t)i, r1 = c0 + 1 + (uint32_t)((i + 1) % SEG);
            idx[t++] = c0;
            idx[t++] = h ? r1 : r0;
            idx[t++] = h ? r0 : r1;
        }
    }
    const tg_gltf_material mats[4] = {{"strut", {0.72, 0.73, 0.75, 1}, 0.9, 0.35},
                                      {"cable", {0.15, 0.25, 0.6, 1}, 0.6, 0.5},
                                      {"hazard", {0.9, 0.1, 0.1, 1}, 0.0, 0.6},
                                      {"hole", {1.0, 0.55, 0.0, 1}, 0.3, 0.5}};
    tg_gltf_mesh meshes[4];
    const char *mesh_names[4] = {"tube", "cable", "hazard part", "bolt"};
    for (int k = 0; k < 4; k++)
        meshes[k] = (tg_gltf_mesh){mesh_names[k], pos, nrm, NV, idx, NI, k};

    const int nn = p->n_struts + p->n_cables + p->n_holes;
    tg_gltf_node *nodes = calloc((size_t)nn + 1, sizeof *nodes);
    tg_gltf_extra *ex = calloc(((size_t)nn + 1) * N_EXTRAS, sizeof *ex);
    char(*names)[48] = calloc((size_t)nn + 1, sizeof *names);
    char *bad_s = calloc((size_t)p->n_struts + 1, 1), *bad_c = calloc((size_t)p->n_cables + 1, 1);
    if (!nodes || !ex || !names || !bad_s || !bad_c) {
        free(nodes), free(ex), free(names), free(bad_s), free(bad_c);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory (preview.glb)");
    }
    for (int h = 0; h < p->n_hazards; h++) {
        const tg_fab_hazard *z = &p->hazards[h];
        if (z->severity != TG_FAB_ERROR) continue;
        for (int i = 0; i < 2; i++) {
            if (z->struts[i] >= 0) bad_s[z->struts[i]] = 1;
            if (z->cables[i] >= 0) bad_c[z->cables[i]] = 1;
        }
    }
    int q = 0;
    const double r = p->parts.tube_od / 2;
    for (int k = 0; k < p->n_struts; k++, q++) {
        const tg_fab_strut *s = &p->struts[k];
        double a[3], b[3];
        to_gltf(s->end_pos[0], a);
        to_gltf(s->end_pos[1], b);
        place(&nodes[q], a, b, r);
        snprintf(names[q], sizeof names[q], "%s", s->label);
        nodes[q].name = names[q];
        nodes[q].mesh = bad_s[k] ? MAT_HAZARD : MAT_STRUT;
        tg_gltf_extra *e = &ex[(size_t)q * N_EXTRAS];
        e[0] = (tg_gltf_extra){"role", "strut", 0};
        e[1] = (tg_gltf_extra){"strut_index", NULL, k};
        e[2] = (tg_gltf_extra){"label", s->label, 0};
        e[3] = (tg_gltf_extra){"cut_mm", NULL, s->cut * 1000};
        e[4] = (tg_gltf_extra){"node_to_node_mm", NULL, s->axis_len * 1000};
        e[5] = (tg_gltf_extra){"extension_a_mm", NULL, s->ext[0] * 1000};
        e[6] = (tg_gltf_extra){"extension_b_mm", NULL, s->ext[1] * 1000};
        e[7] = (tg_gltf_extra){"compression_n", NULL, s->force};
        e[8] = (tg_gltf_extra){"hazard", bad_s[k] ? "yes" : "no", 0};
        nodes[q].extras = e;
        nodes[q].n_extras = 9;
    }
    for (int k = 0; k < p->n_cables; k++, q++) {
        const tg_fab_cable *c = &p->cables[k];
        double a[3], b[3];
        to_gltf(c->end_pos[0], a);
        to_gltf(c->end_pos[1], b);
        place(&nodes[q], a, b, p->parts.cable_d / 2);
        snprintf(names[q], sizeof names[q], "%s", c->label);
        nodes[q].name = names[q];
        nodes[q].mesh = bad_c[k] ? MAT_HAZARD : MAT_CABLE;
        tg_gltf_extra *e = &ex[(size_t)q * N_EXTRAS];
        e[0] = (tg_gltf_extra){"role", "cable", 0};
        e[1] = (tg_gltf_extra){"cable_index", NULL, k};
        e[2] = (tg_gltf_extra){"label", c->label, 0};
        e[3] = (tg_gltf_extra){"cut_mm", NULL, c->cut * 1000};
        e[4] = (tg_gltf_extra){"in_situ_mm", NULL, c->in_situ * 1000};
        e[5] = (tg_gltf_extra){"wire_in_situ_mm", NULL, c->wire * 1000};
        e[6] = (tg_gltf_extra){"tension_n", NULL, c->tension};
        e[7] = (tg_gltf_extra){"group", p->groups[c->group].letter, 0};
        e[8] = (tg_gltf_extra){"colour", p->groups[c->group].colour, 0};
        e[9] = (tg_gltf_extra){"hazard", bad_c[k] ? "yes" : "no", 0};
        nodes[q].extras = e;
        nodes[q].n_extras = 10;
    }
    for (int h = 0; h < p->n_holes; h++, q++) {
        const tg_fab_hole *o = &p->holes[h];
        double a[3], b[3], tip[3];
        /* the bolt: from 0.75 OD inside the hole point to 0.75 OD outside, along the drill */
        double in[3];
        v3_axpy(in, o->pos, -0.75 * p->parts.tube_od, o->dir);
        v3_axpy(tip, o->pos, 0.75 * p->parts.tube_od, o->dir);
        to_gltf(in, a);
        to_gltf(tip, b);
        place(&nodes[q], a, b, p->parts.hole_d / 2);
        snprintf(names[q], sizeof names[q], "%s-%s %s", p->struts[o->strut].label,
                 o->end ? "B" : "A", p->cables[o->cable].label);
        nodes[q].name = names[q];
        nodes[q].mesh = MAT_HOLE;
        tg_gltf_extra *e = &ex[(size_t)q * N_EXTRAS];
        e[0] = (tg_gltf_extra){"role", "hole", 0};
        e[1] = (tg_gltf_extra){"hole_index", NULL, h};
        e[2] = (tg_gltf_extra){"strut_index", NULL, o->strut};
        e[3] = (tg_gltf_extra){"cable_index", NULL, o->cable};
        e[4] = (tg_gltf_extra){"end", o->end ? "B" : "A", 0};
        e[5] = (tg_gltf_extra){"from_tube_end_mm", NULL, o->from_tube_end * 1000};
        e[6] = (tg_gltf_extra){"angle_deg", NULL, o->angle_deg};
        e[7] = (tg_gltf_extra){"insertion_deg", NULL, o->insertion_deg};
        nodes[q].extras = e;
        nodes[q].n_extras = 8;
    }
    tg_gltf_scene sc = {"tensegrity fab (tinygltf)", mats, 4, meshes, 4, nodes, nn};
    tg_status st = tg_gltf_write_glb(&sc, out, len, err);
    free(nodes), free(ex), free(names), free(bad_s), free(bad_c);
    return st;
}
