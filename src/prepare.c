/* prepare.c: repair and decimation of connect's mesh input (prepare.h). */
#include "prepare.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int broken(const tg_mesh_report *r)
{
    return r->open_edges || r->nonmanifold_edges || r->misoriented_edges || r->nonmanifold_verts;
}

static tg_status copy_mesh(const tg_mesh *in, tg_mesh *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    out->v = malloc(sizeof(double) * 3 * (size_t)(in->n_verts ? in->n_verts : 1));
    out->tri = malloc(sizeof(int) * 3 * (size_t)(in->n_tris ? in->n_tris : 1));
    if (!out->v || !out->tri) {
        tg_mesh_free(out);
        return tg_error_set(err, TG_ERR_NOMEM, "mesh: out of memory");
    }
    memcpy(out->v, in->v, sizeof(double) * 3 * (size_t)in->n_verts);
    memcpy(out->tri, in->tri, sizeof(int) * 3 * (size_t)in->n_tris);
    out->n_verts = in->n_verts;
    out->n_tris = in->n_tris;
    return TG_OK;
}

static tg_status decimate(const tg_mesh *m, int target, tg_mesh *out, int *genus, tg_error *err)
{
    memset(out, 0, sizeof *out);
    return tg_geom_decimate(m->v, m->n_verts, m->tri, m->n_tris, target, &out->v, &out->n_verts,
                            &out->tri, &out->n_tris, genus, err);
}

int tg_prepare_auto_seeds(int n_verts)
{
    return n_verts > TG_PREPARE_AUTO_ABOVE ? TG_PREPARE_AUTO_SEEDS : 0;
}

tg_status tg_mesh_prepare(const tg_mesh *in, const tg_prepare_options *o, tg_mesh *out,
                          tg_prepare_report *rep, tg_error *err)
{
    memset(out, 0, sizeof *out);
    memset(rep, 0, sizeof *rep);
    tg_status st = tg_mesh_check(in, &rep->check, err);
    if (st) return st;
    int want = o->seeds > 0 && in->n_verts > o->seeds;
    tg_mesh cur = {0};
    if (broken(&rep->check) && !o->no_repair) {
        st = tg_geom_repair(in->v, in->n_verts, in->tri, in->n_tris, want, &cur.v, &cur.n_verts,
                            &cur.tri, &cur.n_tris, &rep->repair, err);
        if (st) {
            tg_mesh_free(&cur);
            return st;
        }
        rep->repaired = 1;
    } else if ((st = copy_mesh(in, &cur, err))) {
        return st;
    }
    if (!want || o->repair_only) {
        *out = cur;
        return TG_OK;
    }
    tg_mesh_report cr;
    if ((st = tg_mesh_check(&cur, &cr, err))) {
        tg_mesh_free(&cur);
        return st;
    }
    if (broken(&cr)) {
        tg_mesh_free(&cur);
        return tg_error_set(err, TG_ERR_INVALID,
                            "decimation to %d vertices needs a closed, consistently oriented, "
                            "manifold mesh (%d open, %d non-manifold, %d misoriented edges, %d "
                            "non-manifold vertices)%s",
                            o->seeds, cr.open_edges, cr.nonmanifold_edges, cr.misoriented_edges,
                            cr.nonmanifold_verts, o->no_repair ? ", and repair is off" : "");
    }
    tg_mesh d;
    int genus = 0, g2 = 0;
    if ((st = decimate(&cur, o->seeds, &d, &genus, err))) {
        tg_mesh_free(&d);
        tg_mesh_free(&cur);
        return st;
    }
    for (int less = 1; less <= 3 && d.n_verts % 2 && o->even_count && o->seeds - less >= 4;
         less++) {
        tg_mesh e;
        if ((st = decimate(&cur, o->seeds - less, &e, &g2, err))) {
            tg_mesh_free(&e);
            tg_mesh_free(&d);
            tg_mesh_free(&cur);
            return st;
        }
        if (e.n_verts % 2 == 0) {
            tg_mesh_free(&d);
            d = e;
            genus = g2;
        } else {
            tg_mesh_free(&e);
        }
    }
    rep->decimated_from = cur.n_verts;
    rep->decimated_to = d.n_verts;
    if (d.n_verts > TG_PREPARE_SHORT * o->seeds + 3) {
        rep->decimation_short = 1;
        rep->genus = genus;
    }
    tg_mesh_free(&cur);
    *out = d;
    return TG_OK;
}

static double dist2(const double *a, const double *b)
{
    double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return x * x + y * y + z * z;
}

tg_status tg_cloud_subsample(const tg_mesh *in, int seeds, tg_mesh *out, int *from, tg_error *err)
{
    memset(out, 0, sizeof *out);
    *from = 0;
    int n = in->n_verts, k = seeds - seeds % 2;
    if (seeds <= 0 || n <= seeds) {
        out->v = malloc(sizeof(double) * 3 * (size_t)(n ? n : 1));
        if (!out->v) return tg_error_set(err, TG_ERR_NOMEM, "cloud: out of memory");
        memcpy(out->v, in->v, sizeof(double) * 3 * (size_t)n);
        out->n_verts = n;
        return TG_OK;
    }
    if (k < 2) return tg_error_set(err, TG_ERR_INVALID, "cloud: cannot thin to %d points", seeds);
    double *d = malloc(sizeof(double) * (size_t)n);
    unsigned char *taken = calloc((size_t)n, 1);
    out->v = malloc(sizeof(double) * 3 * (size_t)k);
    if (!d || !taken || !out->v) {
        free(d), free(taken), free(out->v);
        out->v = NULL;
        return tg_error_set(err, TG_ERR_NOMEM, "cloud: out of memory");
    }
    double c[3] = {0, 0, 0};
    for (int i = 0; i < n; i++)
        for (int x = 0; x < 3; x++)
            c[x] += in->v[3 * i + x] / n;
    for (int i = 0; i < n; i++)
        d[i] = dist2(in->v + 3 * i, c);
    for (int t = 0; t < k; t++) {
        int best = -1;
        for (int i = 0; i < n; i++)
            if (!taken[i] && (best < 0 || d[i] > d[best])) best = i;
        if (best < 0) break; /* not reached: k < n */
        taken[best] = 1;
        /* the distance of every point to the set taken so far (the first pick's centroid
         * distances are replaced by distances to it) */
        for (int i = 0; i < n; i++) {
            double e = dist2(in->v + 3 * i, in->v + 3 * best);
            d[i] = t == 0 ? e : fmin(d[i], e);
        }
    }
    for (int i = 0, w = 0; i < n; i++)
        if (taken[i]) memcpy(out->v + 3 * w++, in->v + 3 * i, sizeof(double) * 3);
    out->n_verts = k;
    *from = n;
    free(d);
    free(taken);
    return TG_OK;
}
