/* support.c: see support.h. Paper Sec. 6.2, "Designing a supporting tensegrity structure
 * for an installation". */
#include "support.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "connect.h"
#include "geom_cgal.h"
#include "stability.h"
#include "tg_json.h"
#include "tg_tol.h"
#include "linalg.h"
#include "truss.h"
#include "util.h"

/* ---- scene file ---- */

void tg_support_scene_free(tg_support_scene *sc)
{
    if (!sc) return;
    for (int i = 0; i < sc->n_objects; i++) {
        free(sc->objects[i].attach);
        tg_mesh_free(&sc->objects[i].mesh);
    }
    free(sc->objects);
    memset(sc, 0, sizeof *sc);
}

/* An array of [x, y, z] (finite) into *out (malloc'd, 3 per point). */
static tg_status read_points(const cJSON *a, const char *what, double **out, int *n, tg_error *err)
{
    if (!cJSON_IsArray(a))
        return tg_error_set(err, TG_ERR_INVALID, "%s must be an array of [x, y, z]", what);
    int m = cJSON_GetArraySize(a);
    double *p = malloc(sizeof(double) * 3 * ((size_t)m + 1));
    if (!p) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    int i = 0;
    for (const cJSON *e = a->child; e; e = e->next, i++) {
        tg_status st = tg_json_point(e, what, i, p + 3 * i, err);
        if (st) {
            free(p);
            return st;
        }
    }
    *out = p;
    *n = m;
    return TG_OK;
}

static tg_status read_inline_mesh(const cJSON *m, const char *what, tg_mesh *mesh, tg_error *err)
{
    char w[160];
    snprintf(w, sizeof w, "%s.vertices", what);
    tg_status st = read_points(cJSON_GetObjectItemCaseSensitive(m, "vertices"), w, &mesh->v,
                               &mesh->n_verts, err);
    if (st) return st;
    const cJSON *t = cJSON_GetObjectItemCaseSensitive(m, "triangles");
    if (!cJSON_IsArray(t) || cJSON_GetArraySize(t) < 1)
        return tg_error_set(err, TG_ERR_INVALID,
                            "%s.triangles must be a non-empty array of [i, j, k]", what);
    mesh->n_tris = cJSON_GetArraySize(t);
    if (!(mesh->tri = malloc(sizeof(int) * 3 * (size_t)mesh->n_tris)))
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    int i = 0;
    for (const cJSON *e = t->child; e; e = e->next, i++) {
        if (!cJSON_IsArray(e) || cJSON_GetArraySize(e) != 3)
            return tg_error_set(err, TG_ERR_INVALID, "%s.triangles[%d] must be [i, j, k]", what, i);
        int c = 0;
        for (const cJSON *x = e->child; x; x = x->next, c++) {
            double v = cJSON_IsNumber(x) ? x->valuedouble : -1;
            if (!(v >= 0 && v < mesh->n_verts && v == floor(v)))
                return tg_error_set(err, TG_ERR_INVALID,
                                    "%s.triangles[%d]: vertex index must be an integer in 0..%d",
                                    what, i, mesh->n_verts - 1);
            mesh->tri[3 * i + c] = (int)v;
        }
    }
    return TG_OK;
}

tg_status tg_support_scene_parse(tg_support_scene *sc, const char *text, size_t len,
                                 const char *name, const char *base_dir, tg_error *err)
{
    tg_support_scene_free(sc);
    cJSON *root = NULL;
    tg_status st = tg_json_parse(text, len, name, &root, err);
    if (st) return st;
    const cJSON *fmt = cJSON_GetObjectItemCaseSensitive(root, "format");
    const cJSON *ver = cJSON_GetObjectItemCaseSensitive(root, "version");
    const cJSON *units = cJSON_GetObjectItemCaseSensitive(root, "units");
    const cJSON *objs = cJSON_GetObjectItemCaseSensitive(root, "objects");
    if (!cJSON_IsObject(root) || !cJSON_IsString(fmt) ||
        strcmp(fmt->valuestring, "tensegrity-support") != 0) {
        st = tg_error_set(err, TG_ERR_INVALID,
                          "%s: not a support scene (\"format\" must be \"tensegrity-support\")",
                          name);
        goto out;
    }
    if (!cJSON_IsNumber(ver) || ver->valuedouble != 1) {
        st = tg_error_set(err, TG_ERR_INVALID, "%s: unsupported \"version\" (this reads 1)", name);
        goto out;
    }
    if (units && (!cJSON_IsString(units) || strlen(units->valuestring) >= sizeof sc->units)) {
        st = tg_error_set(err, TG_ERR_INVALID, "%s: \"units\" must be a short string", name);
        goto out;
    }
    if (units) snprintf(sc->units, sizeof sc->units, "%s", units->valuestring);
    if (!cJSON_IsArray(objs) || cJSON_GetArraySize(objs) < 1) {
        st = tg_error_set(err, TG_ERR_INVALID, "%s: \"objects\" must be a non-empty array", name);
        goto out;
    }
    int no = cJSON_GetArraySize(objs);
    if (!(sc->objects = calloc((size_t)no, sizeof *sc->objects))) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto out;
    }
    sc->n_objects = no;
    int i = 0;
    for (const cJSON *o = objs->child; o; o = o->next, i++) {
        tg_support_object *ob = &sc->objects[i];
        char what[96];
        snprintf(what, sizeof what, "%s: objects[%d]", name, i);
        if (!cJSON_IsObject(o)) {
            st = tg_error_set(err, TG_ERR_INVALID, "%s must be an object", what);
            goto out;
        }
        const cJSON *nm = cJSON_GetObjectItemCaseSensitive(o, "name");
        if (nm && !cJSON_IsString(nm)) {
            st = tg_error_set(err, TG_ERR_INVALID, "%s.name must be a string", what);
            goto out;
        }
        if (nm)
            snprintf(ob->name, sizeof ob->name, "%s", nm->valuestring);
        else
            snprintf(ob->name, sizeof ob->name, "object %d", i);
        char w2[128];
        snprintf(w2, sizeof w2, "%s.attachments", what);
        if ((st = read_points(cJSON_GetObjectItemCaseSensitive(o, "attachments"), w2, &ob->attach,
                              &ob->n_attach, err)))
            goto out;
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(o, "mesh");
        snprintf(w2, sizeof w2, "%s.mesh", what);
        if (cJSON_IsString(m)) {
            char path[4096];
            const char *p = m->valuestring;
            if (p[0] != '/' && base_dir && base_dir[0])
                snprintf(path, sizeof path, "%s/%s", base_dir, p);
            else
                snprintf(path, sizeof path, "%s", p);
            if ((st = tg_mesh_read(&ob->mesh, path, TG_MESH_AUTO, NULL, err))) {
                tg_error_prefix(err, "%s", w2);
                goto out;
            }
            ob->has_mesh = 1;
        } else if (cJSON_IsObject(m)) {
            if ((st = read_inline_mesh(m, w2, &ob->mesh, err))) goto out;
            ob->has_mesh = 1;
        } else if (m && !cJSON_IsNull(m)) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "%s must be a file path or {\"vertices\", \"triangles\"}", w2);
            goto out;
        }
        if (ob->has_mesh && ob->mesh.n_tris == 0) {
            st = tg_error_set(err, TG_ERR_INVALID, "%s has no triangles (a volume is needed)", w2);
            goto out;
        }
    }
    st = tg_support_scene_validate(sc, err);
out:
    cJSON_Delete(root);
    if (st) tg_support_scene_free(sc);
    return st;
}

tg_status tg_support_scene_read(tg_support_scene *sc, const char *path, tg_error *err)
{
    char *text = NULL;
    size_t len = 0;
    tg_status st = tg_read_file(path, (size_t)1 << 28, &text, &len, err);
    if (st) return st;
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash)
        *slash = 0;
    else
        dir[0] = 0;
    st = tg_support_scene_parse(sc, text, len, path, dir, err);
    free(text);
    return st;
}

static double dist3(const double *a, const double *b)
{
    double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

/* Bounding box of every attachment point and mesh vertex: centre and diagonal. */
static double scene_box(const tg_support_scene *sc, double centre[3])
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < sc->n_objects; i++) {
        const tg_support_object *o = &sc->objects[i];
        for (int pass = 0; pass < 2; pass++) {
            int n = pass ? (o->has_mesh ? o->mesh.n_verts : 0) : o->n_attach;
            const double *v = pass ? o->mesh.v : o->attach;
            for (int j = 0; j < n; j++)
                for (int k = 0; k < 3; k++) {
                    if (v[3 * j + k] < lo[k]) lo[k] = v[3 * j + k];
                    if (v[3 * j + k] > hi[k]) hi[k] = v[3 * j + k];
                }
        }
    }
    double d2 = 0;
    for (int k = 0; k < 3; k++) {
        centre[k] = 0.5 * (lo[k] + hi[k]);
        d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    return sqrt(d2);
}

tg_status tg_support_scene_validate(const tg_support_scene *sc, tg_error *err)
{
    if (sc->n_objects < 1) return tg_error_set(err, TG_ERR_INVALID, "the scene has no objects");
    double c[3];
    double diag = scene_box(sc, c);
    if (!isfinite(diag) || diag <= 0)
        return tg_error_set(err, TG_ERR_INVALID,
                            "the scene's points span no volume (or overflow a double)");
    for (int i = 0; i < sc->n_objects; i++) {
        const tg_support_object *o = &sc->objects[i];
        if (o->n_attach < 3)
            return tg_error_set(err, TG_ERR_INVALID,
                                "object %d (%s): %d attachment point(s); at least 3 not on one "
                                "line are needed, or cables could not stop it turning",
                                i, o->name, o->n_attach);
        /* a: the first point, b: the farthest from a, h: the largest distance from line ab */
        const double *a = o->attach, *b = a;
        for (int j = 1; j < o->n_attach; j++)
            if (dist3(a, o->attach + 3 * j) > dist3(a, b)) b = o->attach + 3 * j;
        double ab = dist3(a, b), h = 0;
        for (int j = 0; j < o->n_attach && ab > 0; j++) {
            const double *x = o->attach + 3 * j;
            double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                   w[3] = {x[0] - a[0], x[1] - a[1], x[2] - a[2]};
            double cr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                            u[0] * w[1] - u[1] * w[0]};
            double hh = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]) / ab;
            if (hh > h) h = hh;
        }
        if (!(h > TG_TOL_SUPPORT_COLLINEAR * ab))
            return tg_error_set(err, TG_ERR_INVALID,
                                "object %d (%s): its attachment points lie on one line (largest "
                                "offset %.3g for an extent of %.3g); cables could not stop it "
                                "turning about it",
                                i, o->name, h, ab);
    }
    /* coincident attachment points (within an object or across) */
    for (int i = 0; i < sc->n_objects; i++)
        for (int j = 0; j < sc->objects[i].n_attach; j++)
            for (int k = i; k < sc->n_objects; k++)
                for (int l = k == i ? j + 1 : 0; l < sc->objects[k].n_attach; l++)
                    if (!(dist3(sc->objects[i].attach + 3 * j, sc->objects[k].attach + 3 * l) >
                          TG_TOL_ZERO_LENGTH * diag))
                        return tg_error_set(err, TG_ERR_INVALID,
                                            "attachment point %d of object %d (%s) and point %d "
                                            "of object %d (%s) coincide",
                                            j, i, sc->objects[i].name, l, k, sc->objects[k].name);
    return TG_OK;
}

/* ---- the design ---- */

void tg_support_options_default(tg_support_options *o)
{
    memset(o, 0, sizeof *o);
    o->n_struts = TG_SUPPORT_STRUTS;
    o->max_struts = TG_SUPPORT_MAX_STRUTS;
    o->constrain.formfind.tolerance = TG_SUPPORT_FF_TOLERANCE;
    o->knn = TG_SUPPORT_KNN;
    o->sphere_scale = TG_SUPPORT_SPHERE_SCALE;
    o->strut_gap = -1;
    o->clearance = -1;
    o->seed = 1;
}

void tg_support_result_free(tg_support_result *r)
{
    if (!r) return;
    tg_structure_free(&r->design);
    tg_simplify_result_free(&r->simplify);
    free(r->poses);
    free(r->flat);
    memset(r, 0, sizeof *r);
}

#define say(o, stage, ...) tg_say((o)->progress, (o)->progress_ctx, (stage), __VA_ARGS__)

typedef struct ctx {
    const tg_support_scene *sc;
    const tg_support_options *o;
    tg_support_result *r;
    tg_geom_tree **trees; /* per object, NULL without a mesh */
    int *owner;           /* node -> object, or -1 - strut for a strut end */
    double *apex;         /* per object: its virtual node (3), when flat[i] */
    int *flat;            /* per object: 1 when its attachment points are (nearly) coplanar */
    tg_error *err;
} ctx;

/* An object whose attachment points are (nearly) coplanar: the bars among them form a
 * flat framework, which has a first-order motion out of its plane (each point can move
 * perpendicularly to every bar it has), so they alone do not make the object rigid. A
 * virtual node off the plane, joined to each of them by a bar, does (a cone over a
 * framework rigid in its plane). It sits on the plane's normal through the centroid, half
 * the object's extent away, and no real cable ends at it. Flat: the points' smallest
 * spread (standard deviation) under TG_TOL_SUPPORT_FLAT of their largest. */
static tg_status flat_object(const tg_support_object *ob, int *flat, double apex[3], tg_error *err)
{
    double m[3], C[9], w[3];
    int n = ob->n_attach;
    tg_status st = tg_la_point_axes(ob->attach, NULL, n, m, C, w, err);
    if (st) return st;
    /* ascending eigenvalues; column 0 of C (column-major) the normal */
    *flat = !(sqrt(fmax(w[0], 0)) > TG_TOL_SUPPORT_FLAT * sqrt(fmax(w[2], 0)));
    double ext = 0;
    for (int j = 0; j < n; j++)
        ext = fmax(ext, dist3(m, ob->attach + 3 * j));
    for (int k = 0; k < 3; k++)
        apex[k] = m[k] + 0.5 * ext * C[k];
    return TG_OK;
}

/* 1 when segment pq goes through any object's mesh. */
/* Segment pq through the mesh of `tree`, its first and last eps left out: an attachment
 * point up to TG_TOL_SUPPORT_INSIDE inside its object counts as on the surface, so the
 * cables that start there are not all taken for collisions. */
static tg_status trimmed_hits(const tg_geom_tree *tree, const double *p, const double *q,
                              double eps, int *hit, tg_error *err)
{
    double d = dist3(p, q), a[3], b[3];
    *hit = 0;
    if (!(d > 2 * eps)) return TG_OK;
    for (int k = 0; k < 3; k++) {
        a[k] = p[k] + eps / d * (q[k] - p[k]);
        b[k] = q[k] - eps / d * (q[k] - p[k]);
    }
    return tg_geom_segment_hits(tree, a, b, hit, err);
}

static tg_status hits_object(ctx *c, const double *p, const double *q, int *hit)
{
    *hit = 0;
    double eps = TG_TOL_SUPPORT_INSIDE * c->r->diagonal;
    for (int i = 0; i < c->sc->n_objects && !*hit; i++) {
        if (!c->trees[i]) continue;
        tg_status st = trimmed_hits(c->trees[i], p, q, eps, hit, c->err);
        if (st) return st;
    }
    return TG_OK;
}

static void sphere_point(tg_rng *g, const double c[3], double R, double out[3])
{
    double v[3], n2;
    do {
        for (int k = 0; k < 3; k++)
            v[k] = tg_rng_normal(g);
        n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    } while (n2 < 1e-12);
    for (int k = 0; k < 3; k++)
        out[k] = c[k] + R * v[k] / sqrt(n2);
}

/* Step 1: ends[6k .. 6k+5] the two ends of strut k. *placed = 0 when some strut found no
 * chord (why filled). */
static tg_status place_struts(ctx *c, double *ends, int *placed)
{
    const tg_support_scene *sc = c->sc;
    tg_support_result *r = c->r;
    int ns = r->n_struts;
    tg_rng g;
    tg_rng_seed(&g, c->o->seed);
    *placed = 1;
    for (int k = 0; k < ns; k++) {
        int ok = 0;
        for (int a = 0; a < TG_SUPPORT_STRUT_ATTEMPTS && !ok; a++) {
            double *p = ends + 6 * k, *q = p + 3;
            sphere_point(&g, r->centre, r->radius, p);
            sphere_point(&g, r->centre, r->radius, q);
            r->strut_draws++;
            if (dist3(p, q) < r->radius) continue;
            ok = 1;
            for (int i = 0; i < sc->n_objects && ok; i++)
                for (int j = 0; j < sc->objects[i].n_attach && ok; j++) {
                    const double *x = sc->objects[i].attach + 3 * j;
                    ok = tg_segment_distance(p, q, x, x) >= r->strut_gap;
                }
            for (int j = 0; j < k && ok; j++)
                ok = tg_segment_distance(p, q, ends + 6 * j, ends + 6 * j + 3) >= r->strut_gap;
            if (ok) {
                int hit;
                tg_status st = hits_object(c, p, q, &hit);
                if (st) return st;
                ok = !hit;
            }
        }
        if (!ok) {
            *placed = 0;
            snprintf(r->why, sizeof r->why,
                     "no chord of the sphere (radius %.4g) for strut %d in %d draws: each went "
                     "through an object or came within %.4g of an attachment point or another "
                     "strut (try a larger --sphere-scale, a smaller --strut-gap, fewer "
                     "--struts or another --seed)",
                     r->radius, k, TG_SUPPORT_STRUT_ATTEMPTS, r->strut_gap);
            return TG_OK;
        }
    }
    return TG_OK;
}

static int cmp_pair(const void *x, const void *y)
{
    const tg_pair *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return (p->b > q->b) - (p->b < q->b);
}

/* Step 3 on the structure s (nodes, real struts first, bars): candidate cables appended
 * after the n_virtual virtual cables. */
static tg_status candidates(ctx *c, tg_structure *s, int n_virtual, tg_pair **cables, int *nc)
{
    tg_support_result *r = c->r;
    int n = s->n_nodes, maxobj = 0;
    for (int i = 0; i < c->sc->n_objects; i++)
        if (c->sc->objects[i].n_attach > maxobj) maxobj = c->sc->objects[i].n_attach;
    int knn = c->o->knn > 0 ? c->o->knn : TG_SUPPORT_KNN;
    /* ask for enough neighbours that knn of them are outside the node's own object */
    int k = knn + maxobj + r->n_apex;
    if (k > n - 1) k = n - 1;
    int *nb = malloc(sizeof(int) * (size_t)n * (size_t)k);
    tg_pair *p = malloc(sizeof(tg_pair) * ((size_t)n * (size_t)knn + (size_t)n_virtual + 1));
    if (!nb || !p) {
        free(nb);
        free(p);
        return tg_error_set(c->err, TG_ERR_NOMEM, "support: out of memory");
    }
    tg_status st = tg_knn(s->nodes, n, k, nb, c->err);
    int m = 0;
    int real = r->n_attach + 2 * r->n_struts; /* nodes after these are virtual */
    for (int i = 0; !st && i < real; i++) {
        int taken = 0;
        for (int a = 0; a < k && taken < knn; a++) {
            int j = nb[(size_t)i * k + a], oi = c->owner[i], oj = c->owner[j];
            if (j >= real) continue; /* no cable ends at a virtual node */
            if (oi == oj) continue;  /* same object (a bar already) or the same strut */
            p[m++] = i < j ? (tg_pair){i, j} : (tg_pair){j, i};
            taken++;
        }
    }
    free(nb);
    if (st) {
        free(p);
        return st;
    }
    qsort(p, (size_t)m, sizeof *p, cmp_pair);
    int u = 0;
    for (int q = 0; q < m; q++)
        if (u == 0 || cmp_pair(&p[u - 1], &p[q])) p[u++] = p[q];
    r->candidates = u;
    /* pruning, then the virtual cables in front */
    tg_pair *out = malloc(sizeof(tg_pair) * ((size_t)u + (size_t)n_virtual + 1));
    if (!out) {
        free(p);
        return tg_error_set(c->err, TG_ERR_NOMEM, "support: out of memory");
    }
    memcpy(out, s->struts + r->n_struts, sizeof(tg_pair) * (size_t)n_virtual);
    int w = n_virtual;
    for (int q = 0; q < u; q++) {
        if (tg_cable_too_close(s, r->n_struts, p[q], r->clearance,
                               TG_TOL_ZERO_LENGTH * r->diagonal)) {
            r->pruned_clearance++;
            continue;
        }
        int hit;
        if ((st = hits_object(c, s->nodes + 3 * p[q].a, s->nodes + 3 * p[q].b, &hit))) break;
        if (hit) {
            r->pruned_collision++;
            continue;
        }
        out[w++] = p[q];
    }
    free(p);
    if (st) {
        free(out);
        return st;
    }
    r->cables_tested = w - n_virtual;
    *cables = out;
    *nc = w;
    return TG_OK;
}

static double min_strut_distance(const tg_structure *s, int ns)
{
    double d = INFINITY;
    for (int a = 0; a < ns; a++)
        for (int b = a + 1; b < ns; b++) {
            double x =
                tg_segment_distance(s->nodes + 3 * s->struts[a].a, s->nodes + 3 * s->struts[a].b,
                                    s->nodes + 3 * s->struts[b].a, s->nodes + 3 * s->struts[b].b);
            if (x < d) d = x;
        }
    return d;
}

/* Real struts and cables of s (moved by form-finding) that go through an object, its mesh
 * moved by the rigid motion its attachment points made. */
static tg_status members_through_objects(ctx *c, const tg_structure *s, unsigned char *hit_member,
                                         int *count)
{
    const tg_support_scene *sc = c->sc;
    tg_support_result *r = c->r;
    *count = 0;
    tg_status st = TG_OK;
    int v = 0;
    for (int i = 0; i < sc->n_objects && !st; v += sc->objects[i].n_attach, i++) {
        const tg_support_object *ob = &sc->objects[i];
        if (!ob->has_mesh) continue;
        double R[9], t[3];
        if ((st = tg_rigid_align(ob->attach, s->nodes + 3 * v, ob->n_attach, NULL, R, t, NULL,
                                 c->err)))
            break;
        double *mv = malloc(sizeof(double) * 3 * (size_t)ob->mesh.n_verts);
        tg_geom_tree *tree = NULL;
        if (!mv) return tg_error_set(c->err, TG_ERR_NOMEM, "support: out of memory");
        for (int j = 0; j < ob->mesh.n_verts; j++)
            for (int a = 0; a < 3; a++) {
                const double *x = ob->mesh.v + 3 * j;
                mv[3 * j + a] = t[a] + R[3 * a] * x[0] + R[3 * a + 1] * x[1] + R[3 * a + 2] * x[2];
            }
        st = tg_geom_tree_new(mv, ob->mesh.n_verts, ob->mesh.tri, ob->mesh.n_tris, &tree, c->err);
        for (int k = 0; !st && k < s->n_struts + s->n_cables; k++) {
            if (k >= r->n_struts && k < s->n_struts + r->n_virtual) continue; /* bars */
            tg_pair e = tg_structure_member(s, k);
            int hit = 0;
            st = trimmed_hits(tree, s->nodes + 3 * e.a, s->nodes + 3 * e.b,
                              TG_TOL_SUPPORT_INSIDE * r->diagonal, &hit, c->err);
            if (hit && !hit_member[k]) {
                hit_member[k] = 1;
                (*count)++;
            }
        }
        tg_geom_tree_free(tree);
        free(mv);
    }
    return st;
}

/* Steps 1 to 4 with ns struts: *ok = 1 when full (allocated here) is stable, its nodes
 * form-found; otherwise r->why says why. */
static tg_status attempt(ctx *c, int ns, double *ends, int *gstart, int *gnodes, tg_structure *full,
                         tg_constrain_result *cr, int *ok)
{
    const tg_support_scene *sc = c->sc;
    const tg_support_options *o = c->o;
    tg_support_result *r = c->r;
    tg_error *err = c->err;
    int na = r->n_attach, nv = r->n_virtual, n = na + 2 * ns + r->n_apex;
    *ok = 0;
    r->n_struts = ns;
    r->strut_draws = 0;
    r->candidates = r->pruned_clearance = r->pruned_collision = r->cables_tested = 0;
    r->rigid_as_placed = r->constrain_rounds = r->formfind_iterations = 0;
    r->Delta = 0;
    r->dropped_through = 0;
    r->no_layout = 0;
    r->why[0] = 0;
    tg_structure_free(full);
    tg_constrain_result_free(cr);
    /* 1. the struts */
    int placed;
    double t0 = tg_now();
    tg_status st = place_struts(c, ends, &placed);
    if (st) return st;
    r->seconds_layout += tg_now() - t0;
    say(o, "struts",
        "%d struts on a sphere of radius %.4g about (%.4g, %.4g, %.4g): %s after %d draws", ns,
        r->radius, r->centre[0], r->centre[1], r->centre[2], placed ? "placed" : "not placed",
        r->strut_draws);
    if (!placed) {
        r->no_layout = 1; /* more struts would need the same ones first */
        return TG_OK;
    }

    /* 2. nodes, real struts, bars */
    if ((st = tg_structure_alloc(full, n, ns + nv, 0, err))) return st;
    snprintf(full->units, sizeof full->units, "%s", sc->units);
    {
        int v = 0, b = ns, g = 0, x = na + 2 * ns;
        gstart[0] = 0;
        for (int i = 0; i < sc->n_objects; i++) {
            const tg_support_object *ob = &sc->objects[i];
            for (int j = 0; j < ob->n_attach; j++) {
                memcpy(full->nodes + 3 * (v + j), ob->attach + 3 * j, sizeof(double) * 3);
                c->owner[v + j] = i;
                gnodes[g++] = v + j;
                for (int l = 0; l < j; l++)
                    full->struts[b++] = (tg_pair){v + l, v + j};
            }
            if (c->flat[i]) { /* the virtual node, after the strut ends */
                memcpy(full->nodes + 3 * x, c->apex + 3 * i, sizeof(double) * 3);
                c->owner[x] = i;
                gnodes[g++] = x;
                for (int j = 0; j < ob->n_attach; j++)
                    full->struts[b++] = (tg_pair){v + j, x};
                x++;
            }
            v += ob->n_attach;
            gstart[i + 1] = g;
        }
        for (int k = 0; k < ns; k++) {
            memcpy(full->nodes + 3 * (na + 2 * k), ends + 6 * k, sizeof(double) * 6);
            c->owner[na + 2 * k] = c->owner[na + 2 * k + 1] = -1 - k;
            full->struts[k] = (tg_pair){na + 2 * k, na + 2 * k + 1};
        }
    }

    /* 3. candidate cables */
    int nc = 0;
    tg_pair *cables = NULL;
    if ((st = candidates(c, full, nv, &cables, &nc))) return st;
    free(full->cables);
    full->cables = cables;
    full->n_cables = nc;
    say(o, "candidates",
        "%d candidate cables (knn %d), %d too close to a strut or node (clearance %.3g), %d "
        "through an object, %d kept; %d bars make the %d objects rigid",
        r->candidates, o->knn, r->pruned_clearance, r->clearance, r->pruned_collision,
        r->cables_tested, nv, sc->n_objects);
    {
        tg_validate_options vo = {1};
        if ((st = tg_structure_validate(full, &vo, err))) return st;
    }

    /* 4. stable as placed? Else form-finding with the objects' shapes kept (Sec. 5.3, 5.4) */
    {
        double t1 = tg_now();
        int rigid = 0;
        if ((st = tg_first_order_rigid_at(full, NULL, o->seed, o->simplify.lp_time_limit,
                                          o->simplify.interrupt, &rigid, err)))
            return st;
        r->seconds_check += tg_now() - t1;
        r->rigid_as_placed = rigid;
        say(o, "check", "with every candidate, as placed: %s",
            rigid ? "first-order rigid" : "flexible");
        if (!rigid) {
            tg_constraint_set cs = {0};
            cs.shape.n_groups = sc->n_objects;
            cs.shape.start = gstart;
            cs.shape.nodes = gnodes;
            cs.shape_ref = full->nodes;
            cs.min_strut_distance = r->strut_gap; /* form-finding must not bring them together */
            cs.strut_count = ns;
            tg_constrain_options co = o->constrain;
            co.seed = o->seed;
            if (!co.interrupt) co.interrupt = o->simplify.interrupt;
            double t2 = tg_now();
            if ((st = tg_constrain(full, &cs, &co, cr, err))) return st;
            r->seconds_formfind += tg_now() - t2;
            r->constrain_rounds = cr->rounds;
            r->formfind_iterations = cr->formfind_iterations;
            r->Delta = cr->Delta;
            say(o, "formfind",
                "%d rounds, %d form-finding steps: %s (largest move %.3g of the diagonal)",
                cr->rounds, cr->formfind_iterations,
                cr->satisfied && cr->stable ? "stable, objects rigid"
                                            : tg_constrain_reason_name(cr->reason),
                cr->Delta);
            if (!(cr->satisfied && cr->stable)) {
                snprintf(r->why, sizeof r->why,
                         "with all %d candidate cables the scene is flexible, and form-finding "
                         "with the objects kept rigid found no stable shape (%s after %d rounds; "
                         "shape residual %.3g of the diagonal): more candidates (a larger "
                         "--knn), more --struts or another --seed may hold it",
                         r->cables_tested, tg_constrain_reason_name(cr->reason), cr->rounds,
                         cr->after.shape);
                return TG_OK;
            }
            memcpy(full->nodes, cr->shape.nodes, sizeof(double) * 3 * (size_t)n);
            /* A cable that form-finding moved into an object is dropped when the rest stays
             * rigid (simplification would only remove more); a strut cannot be. */
            int through = 0, struts_through = 0;
            unsigned char *hit = calloc((size_t)(full->n_struts + full->n_cables) + 1, 1);
            if (!hit) return tg_error_set(err, TG_ERR_NOMEM, "support: out of memory");
            if ((st = members_through_objects(c, full, hit, &through))) {
                free(hit);
                return st;
            }
            for (int k = 0; k < ns; k++)
                struts_through += hit[k];
            if (through && !struts_through) {
                int w = 0;
                for (int q = 0; q < full->n_cables; q++)
                    if (!hit[full->n_struts + q]) full->cables[w++] = full->cables[q];
                full->n_cables = w;
                r->dropped_through = through;
                int rigid2 = 0;
                if ((st = tg_first_order_rigid_at(full, NULL, o->seed, o->simplify.lp_time_limit,
                                                  o->simplify.interrupt, &rigid2, err))) {
                    free(hit);
                    return st;
                }
                say(o, "collision", "%d cable(s) moved into an object by form-finding dropped: %s",
                    through, rigid2 ? "still rigid" : "flexible without them");
                if (!rigid2)
                    snprintf(r->why, sizeof r->why,
                             "form-finding moved %d cable(s) into an object, and without them "
                             "the scene is flexible",
                             through);
                through = !rigid2;
            } else if (struts_through) {
                snprintf(r->why, sizeof r->why, "form-finding moved %d strut(s) into an object",
                         struts_through);
            }
            free(hit);
            if (through) return TG_OK;
        }
    }
    *ok = 1;
    return TG_OK;
}

tg_status tg_support(const tg_support_scene *sc, const tg_support_options *opt,
                     tg_support_result *res, tg_error *err)
{
    memset(res, 0, sizeof *res);
    double t0 = tg_now();
    tg_support_options o;
    if (opt)
        o = *opt;
    else
        tg_support_options_default(&o);
    if (o.n_struts == 0) o.n_struts = TG_SUPPORT_STRUTS;
    if (o.knn == 0) o.knn = TG_SUPPORT_KNN;
    if (o.sphere_scale == 0) o.sphere_scale = TG_SUPPORT_SPHERE_SCALE;
    if (o.n_struts < 1 || o.n_struts > 10000 || o.max_struts > 10000 || o.knn < 1 ||
        !(o.sphere_scale >= 1) || !isfinite(o.sphere_scale) || !(o.strut_gap == o.strut_gap) ||
        !(o.clearance == o.clearance) || isinf(o.strut_gap) || isinf(o.clearance))
        return tg_error_set(err, TG_ERR_INVALID,
                            "support: --struts and --knn must be >= 1, --sphere-scale >= 1, "
                            "--strut-gap and --clearance finite");
    tg_status st = tg_support_scene_validate(sc, err);
    if (st) return st;

    res->diagonal = scene_box(sc, res->centre);
    double far = 0;
    for (int i = 0; i < sc->n_objects; i++) {
        const tg_support_object *ob = &sc->objects[i];
        for (int j = 0; j < ob->n_attach; j++)
            if (dist3(res->centre, ob->attach + 3 * j) > far)
                far = dist3(res->centre, ob->attach + 3 * j);
        for (int j = 0; ob->has_mesh && j < ob->mesh.n_verts; j++)
            if (dist3(res->centre, ob->mesh.v + 3 * j) > far)
                far = dist3(res->centre, ob->mesh.v + 3 * j);
    }
    res->radius = o.sphere_scale * far;
    res->strut_gap = o.strut_gap >= 0 ? o.strut_gap : TG_SUPPORT_STRUT_GAP * res->diagonal;
    res->clearance = o.clearance >= 0 ? o.clearance : TG_TOL_TRUSS_CLEARANCE * res->diagonal;

    ctx c = {sc, &o, res, NULL, NULL, NULL, NULL, err};
    int na = 0, nv = 0;
    c.flat = calloc((size_t)sc->n_objects, sizeof(int));
    c.apex = malloc(sizeof(double) * 3 * (size_t)sc->n_objects);
    if (!c.flat || !c.apex) {
        free(c.flat);
        free(c.apex);
        return tg_error_set(err, TG_ERR_NOMEM, "support: out of memory");
    }
    for (int i = 0; i < sc->n_objects; i++) {
        int m = sc->objects[i].n_attach;
        if ((st = flat_object(&sc->objects[i], &c.flat[i], c.apex + 3 * i, err))) {
            free(c.flat);
            free(c.apex);
            return st;
        }
        na += m;
        nv += m * (m - 1) / 2 + (c.flat[i] ? m : 0);
        res->n_apex += c.flat[i];
    }
    res->n_attach = na;
    res->n_virtual = nv;
    res->flat = c.flat; /* the result owns it from here */
    int maxs = o.max_struts > o.n_struts ? o.max_struts : o.n_struts;

    tg_structure full = {0};
    unsigned char *keep = NULL;
    double *ends = malloc(sizeof(double) * 6 * (size_t)maxs);
    c.trees = calloc((size_t)sc->n_objects, sizeof *c.trees);
    c.owner = malloc(sizeof(int) * ((size_t)na + 2 * (size_t)maxs + (size_t)res->n_apex));
    int *gstart = malloc(sizeof(int) * ((size_t)sc->n_objects + 1)),
        *gnodes = malloc(sizeof(int) * ((size_t)na + (size_t)res->n_apex + 1));
    tg_constrain_result cr = {0};
    if (!ends || !c.trees || !c.owner || !gstart || !gnodes) {
        st = tg_error_set(err, TG_ERR_NOMEM, "support: out of memory");
        goto out;
    }
    for (int i = 0; i < sc->n_objects; i++) {
        const tg_mesh *m = &sc->objects[i].mesh;
        if (sc->objects[i].has_mesh &&
            (st = tg_geom_tree_new(m->v, m->n_verts, m->tri, m->n_tris, &c.trees[i], err))) {
            tg_error_prefix(err, "object %d (%s): mesh", i, sc->objects[i].name);
            goto out;
        }
        /* an attachment point deep inside its own object: no cable could leave it */
        for (int j = 0; c.trees[i] && j < sc->objects[i].n_attach; j++) {
            const double *x = sc->objects[i].attach + 3 * j;
            int side = 0;
            double depth = 0;
            if ((st = tg_geom_point_side(c.trees[i], x, &side, err)) ||
                (side > 0 && (st = tg_geom_distance(c.trees[i], x, &depth, err))))
                goto out;
            if (side > 0 && depth > TG_TOL_SUPPORT_INSIDE * res->diagonal) {
                st = tg_error_set(err, TG_ERR_INVALID,
                                  "object %d (%s): attachment point %d (%g, %g, %g) lies %.3g "
                                  "inside its mesh: a cable could not leave it (put it on the "
                                  "surface)",
                                  i, sc->objects[i].name, j, x[0], x[1], x[2], depth);
                goto out;
            }
        }
    }

    /* Steps 1-4, with one strut more after each failure up to max_struts: the strut draws
     * come one after the other from the seed, so the struts of a failed attempt are kept
     * and one is added */
    int ok = 0;
    for (int ns = o.n_struts; ns <= maxs && !ok; ns++) {
        if ((st = attempt(&c, ns, ends, gstart, gnodes, &full, &cr, &ok))) goto out;
        if (!ok && res->no_layout) break;
        if (!ok && ns < maxs) say(&o, "retry", "%d struts: %s; trying %d", ns, res->why, ns + 1);
    }
    if (!ok) goto out;
    int nc = full.n_cables;

    /* 5. simplification, the bars kept */
    if (!(keep = calloc((size_t)nc + 1, 1))) {
        st = tg_error_set(err, TG_ERR_NOMEM, "support: out of memory");
        goto out;
    }
    memset(keep, 1, (size_t)nv);
    {
        tg_simplify_options so = o.simplify;
        so.seed = o.seed;
        so.verify_check_seed = 1;
        so.check_seed = o.seed;
        so.keep = keep;
        if ((st = tg_simplify(&full, &so, &res->simplify, err))) goto out;
    }
    res->cables_before = nc - nv;
    res->cables_after = res->simplify.shape.n_cables - nv;
    if ((st = tg_structure_copy(&res->design, &res->simplify.shape, err))) goto out;
    res->stable = 1;
    res->min_strut_distance = min_strut_distance(&res->design, o.n_struts);
    if (!(res->poses = calloc((size_t)sc->n_objects, sizeof *res->poses))) {
        st = tg_error_set(err, TG_ERR_NOMEM, "support: out of memory");
        goto out;
    }
    {
        int v = 0;
        for (int i = 0; i < sc->n_objects; i++) {
            const tg_support_object *ob = &sc->objects[i];
            tg_support_pose *ps = &res->poses[i];
            if ((st = tg_rigid_align(ob->attach, res->design.nodes + 3 * v, ob->n_attach, NULL,
                                     ps->R, ps->t, &ps->rms, err)))
                goto out;
            for (int j = 0; j < ob->n_attach; j++) {
                double d = dist3(ob->attach + 3 * j, res->design.nodes + 3 * (v + j));
                if (d > ps->moved) ps->moved = d;
            }
            v += ob->n_attach;
        }
    }
out:
    res->seconds = tg_now() - t0;
    if (st) { /* a failed call leaves nothing to free */
        tg_structure_free(&res->design);
        tg_simplify_result_free(&res->simplify);
        free(res->poses);
        free(res->flat);
        res->poses = NULL;
        res->flat = NULL;
        res->stable = 0;
    }
    for (int i = 0; c.trees && i < sc->n_objects; i++)
        tg_geom_tree_free(c.trees[i]);
    free(c.trees);
    free(c.owner);
    free(c.apex);
    free(ends);
    free(keep);
    free(gstart);
    free(gnodes);
    tg_constrain_result_free(&cr);
    tg_structure_free(&full);
    return st;
}

static cJSON *numbers(const double *v, int n)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; a && i < n; i++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber(v[i]));
    return a;
}

char *tg_support_meta_json(const tg_support_result *r, const tg_support_scene *sc,
                           const tg_support_options *o)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddNumberToObject(j, "struts", r->n_struts);
    cJSON_AddNumberToObject(j, "knn", o->knn ? o->knn : TG_SUPPORT_KNN);
    cJSON_AddNumberToObject(j, "sphere_scale",
                            o->sphere_scale ? o->sphere_scale : TG_SUPPORT_SPHERE_SCALE);
    cJSON_AddItemToObject(j, "sphere_centre", numbers(r->centre, 3));
    cJSON_AddNumberToObject(j, "sphere_radius", r->radius);
    cJSON_AddNumberToObject(j, "strut_gap", r->strut_gap);
    cJSON_AddNumberToObject(j, "clearance", r->clearance);
    cJSON_AddNumberToObject(j, "seed", (double)o->seed);
    cJSON_AddNumberToObject(j, "strut_draws", r->strut_draws);
    cJSON_AddNumberToObject(j, "candidates", r->candidates);
    cJSON_AddNumberToObject(j, "pruned_clearance", r->pruned_clearance);
    cJSON_AddNumberToObject(j, "pruned_collision", r->pruned_collision);
    cJSON_AddNumberToObject(j, "cables_tested", r->cables_tested);
    cJSON_AddBoolToObject(j, "rigid_as_placed", r->rigid_as_placed);
    cJSON_AddNumberToObject(j, "formfind_rounds", r->constrain_rounds);
    cJSON_AddNumberToObject(j, "formfind_iterations", r->formfind_iterations);
    cJSON_AddNumberToObject(j, "Delta", r->Delta);
    cJSON_AddNumberToObject(j, "dropped_through_objects", r->dropped_through);
    cJSON_AddBoolToObject(j, "stable", r->stable);
    /* which members are what: struts [0, struts) real, then the bars' virtual struts;
     * cables [0, virtual) the bars' virtual cables, then the real ones */
    cJSON_AddNumberToObject(j, "virtual_bars", r->n_virtual);
    cJSON_AddNumberToObject(j, "virtual_nodes", r->n_apex);
    cJSON_AddNumberToObject(j, "real_cables", r->cables_after);
    cJSON_AddNumberToObject(j, "cables_before", r->cables_before);
    if (r->stable) cJSON_AddNumberToObject(j, "min_strut_distance", r->min_strut_distance);
    cJSON *objs = cJSON_AddArrayToObject(j, "objects");
    int v = 0, x = 0;
    for (int i = 0; objs && i < sc->n_objects; i++) {
        cJSON *ob = cJSON_CreateObject();
        if (!ob) break;
        cJSON_AddStringToObject(ob, "name", sc->objects[i].name);
        cJSON_AddNumberToObject(ob, "first_node", v);
        cJSON_AddNumberToObject(ob, "nodes", sc->objects[i].n_attach);
        if (r->flat && r->flat[i])
            cJSON_AddNumberToObject(ob, "virtual_node", r->n_attach + 2 * r->n_struts + x++);
        else
            cJSON_AddNullToObject(ob, "virtual_node");
        if (r->stable && r->poses) {
            cJSON_AddItemToObject(ob, "rotation", numbers(r->poses[i].R, 9));
            cJSON_AddItemToObject(ob, "translation", numbers(r->poses[i].t, 3));
            cJSON_AddNumberToObject(ob, "fit_rms", r->poses[i].rms);
            cJSON_AddNumberToObject(ob, "moved", r->poses[i].moved);
        }
        v += sc->objects[i].n_attach;
        cJSON_AddItemToArray(objs, ob);
    }
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    char *t = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return t;
}
