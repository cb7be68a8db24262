/* connect.c: see connect.h (paper Sec. 5.1). */
#include "connect.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geom_cgal.h"
#include "linalg.h"
#include "tg_tol.h"
#include "util.h"

void tg_connect_options_default(tg_connect_options *o)
{
    memset(o, 0, sizeof *o);
    o->hops = 4;
    o->max_edges_per_node = TG_CONNECT_MAX_EDGES_PER_NODE;
    o->knn = 16;
    o->likelihood = TG_LIKE_MIN_LENGTH;
    o->min_strut_distance = -1;
    o->odd = TG_ODD_REFUSE;
    o->solver = TG_ILP_AUTO; /* by measurement: ilp.h, README "ILP back-ends" */
    o->time_limit = 30;
    o->plane_samples = 20000;
    o->planes_per_round = 16;
    o->seed = 1;
    o->cone_weight = TG_CONNECT_CONE_WEIGHT;
}

void tg_connect_result_free(tg_connect_result *r)
{
    tg_structure_free(&r->structure);
    free(r->planes);
    memset(r, 0, sizeof *r);
}

const char *tg_likelihood_name(tg_likelihood l)
{
    switch (l) {
    case TG_LIKE_MIN_LENGTH:
        return "min-length";
    case TG_LIKE_MAX_LENGTH:
        return "max-length";
    case TG_LIKE_NORMAL:
        return "normal";
    default:
        return "random";
    }
}

/* ---- small geometry ------------------------------------------------------------------ */

static double dist3(const double *a, const double *b)
{
    double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

static double clamp01(double x)
{
    return x < 0 ? 0 : x > 1 ? 1 : x;
}

double tg_segment_distance(const double *p0, const double *p1, const double *q0, const double *q1)
{
    double s, t;
    return tg_segment_closest(p0, p1, q0, q1, &s, &t);
}

/* Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9). */
double tg_segment_closest(const double *p0, const double *p1, const double *q0, const double *q1,
                          double *s_out, double *t_out)
{
    double d1[3], d2[3], r[3];
    for (int k = 0; k < 3; k++) {
        d1[k] = p1[k] - p0[k];
        d2[k] = q1[k] - q0[k];
        r[k] = p0[k] - q0[k];
    }
    double a = d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2];
    double e = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
    double f = d2[0] * r[0] + d2[1] * r[1] + d2[2] * r[2];
    double s, t;
    if (a <= 1e-300 && e <= 1e-300) {
        s = t = 0;
    } else if (a <= 1e-300) {
        s = 0;
        t = clamp01(f / e);
    } else {
        double c = d1[0] * r[0] + d1[1] * r[1] + d1[2] * r[2];
        if (e <= 1e-300) {
            t = 0;
            s = clamp01(-c / a);
        } else {
            double b = d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
            double den = a * e - b * b;
            s = den > 1e-14 * a * e ? clamp01((b * f - c * e) / den) : 0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = clamp01(-c / a);
            } else if (t > 1) {
                t = 1;
                s = clamp01((b - c) / a);
            }
        }
    }
    double d2s = 0;
    for (int k = 0; k < 3; k++) {
        double x = p0[k] + d1[k] * s - (q0[k] + d2[k] * t);
        d2s += x * x;
    }
    *s_out = s;
    *t_out = t;
    return sqrt(d2s);
}

/* 1 when the plane at offset off (projections proj of the n points) has points strictly on
 * both sides. */
static int splits(const double *proj, int n, double off)
{
    int below = 0, above = 0;
    for (int i = 0; i < n && !(below && above); i++) {
        below |= proj[i] < off;
        above |= proj[i] > off;
    }
    return below && above;
}

/* A random plane splitting the points into two non-empty sets: a Gaussian (hence uniform)
 * direction and an offset uniform over the points' extent along it. 0 when it does not
 * split (all points on one side). proj receives the n projections. */
static int random_plane(tg_rng *g, const double *p, int n, double nrm[3], double *off, double *proj)
{
    double len = 0;
    do {
        for (int k = 0; k < 3; k++)
            nrm[k] = tg_rng_normal(g);
        len = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    } while (len < 1e-12);
    for (int k = 0; k < 3; k++)
        nrm[k] /= len;
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < n; i++) {
        proj[i] = nrm[0] * p[3 * i] + nrm[1] * p[3 * i + 1] + nrm[2] * p[3 * i + 2];
        lo = proj[i] < lo ? proj[i] : lo;
        hi = proj[i] > hi ? proj[i] : hi;
    }
    *off = tg_rng_range(g, lo, hi);
    return splits(proj, n, *off);
}

static int crosses(const double *proj, double off, int a, int b)
{
    return (proj[a] - off) * (proj[b] - off) < 0;
}

int tg_connect_uncrossed_planes(const tg_structure *s, int samples, uint64_t seed)
{
    tg_rng g;
    tg_rng_seed(&g, seed);
    double *proj = malloc(sizeof(double) * (size_t)(s->n_nodes ? s->n_nodes : 1));
    if (!proj) return -1;
    int bad = 0;
    for (int k = 0; k < samples;) {
        double nrm[3], off;
        if (!random_plane(&g, s->nodes, s->n_nodes, nrm, &off, proj)) continue;
        k++;
        int hit = 0;
        for (int e = 0; e < s->n_struts && !hit; e++)
            hit = crosses(proj, off, s->struts[e].a, s->struts[e].b);
        bad += !hit;
    }
    free(proj);
    return bad;
}

/* ---- context ------------------------------------------------------------------------- */

typedef struct plane {
    double n[3], off;
} plane;

typedef struct ctx {
    int hops; /* the mesh graph's hops (build_graph) */
    const tg_connect_options *o;
    tg_connect_result *res;
    tg_error *err;
    tg_rng rng;
    double t0;
    /* the working vertex set (mesh vertices, possibly with a split vertex) */
    int nv;
    double *v;
    int nt;
    int *tri;
    int dropped; /* vertex dropped by --odd drop, or -1 */
    /* seeds = vertices except `dropped`, renumbered */
    int n;
    double *p;
    double diag, cen[3];
    /* kept edges between seeds */
    int E;
    int *ea, *eb;
    double *len, *s; /* length, likelihood */
    double *cone;
    unsigned char *hull;
    /* mesh graph: the candidate edges pruned for leaving the mesh (seed numbers), for the
     * nodes left with fewer than TG_MIN_NODE_DEGREE kept ones (structure.h) */
    int nout;
    int *oa, *ob;
    /* conflicting edge pairs */
    int nconf;
    int *ca, *cb;
    /* symmetry: image of each seed (or NULL) */
    int *sigma;
    /* planes added so far */
    int nplanes, capplanes;
    plane *planes;
} ctx;

static void progress(ctx *c, const char *stage, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void progress(ctx *c, const char *stage, const char *fmt, ...)
{
    if (!c->o->progress) return;
    char m[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    c->o->progress(c->o->progress_ctx, stage, m);
}

static void note(tg_connect_result *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void note(tg_connect_result *r, const char *fmt, ...)
{
    size_t l = strlen(r->notes);
    if (l + 2 >= sizeof r->notes) return;
    if (l) r->notes[l++] = ' ';
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->notes + l, sizeof r->notes - l, fmt, ap);
    va_end(ap);
}

static int interrupted(ctx *c)
{
    return c->o->interrupt && *c->o->interrupt;
}

/* The seeds' thickness t[0]: their largest distance from their least-squares plane
 * (through the centroid, normal to the covariance's eigenvector of the smallest eigenvalue),
 * and t[1] their largest extent along the next eigenvector (both small: on one line). */
static tg_status seed_thickness(const double *v, int n, double t[2], tg_error *err)
{
    double c[3], a[9], w[3];
    tg_status st = tg_la_point_axes(v, NULL, n, c, a, w, err);
    if (st) return st;
    for (int e = 0; e < 2; e++) { /* a[3e..3e+2]: eigenvector e (ascending eigenvalues) */
        const double *u = a + 3 * e;
        t[e] = 0;
        for (int i = 0; i < n; i++)
            t[e] = fmax(t[e], fabs((v[3 * i] - c[0]) * u[0] + (v[3 * i + 1] - c[1]) * u[1] +
                                   (v[3 * i + 2] - c[2]) * u[2]));
    }
    return TG_OK;
}

static tg_status nomem(ctx *c)
{
    return tg_error_set(c->err, TG_ERR_NOMEM, "connect: out of memory");
}

static void *xcalloc(size_t n, size_t sz)
{
    return calloc(n ? n : 1, sz);
}

/* ---- sorted pair keys ---------------------------------------------------------------- */

static int cmp_u64(const void *x, const void *y)
{
    uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
    return a < b ? -1 : a > b;
}

static uint64_t key(int a, int b)
{
    return a < b ? (uint64_t)a << 32 | (uint32_t)b : (uint64_t)b << 32 | (uint32_t)a;
}

static size_t sort_unique(uint64_t *k, size_t n)
{
    if (n == 0) return 0; /* k may be NULL */
    qsort(k, n, sizeof *k, cmp_u64);
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (m == 0 || k[i] != k[m - 1]) k[m++] = k[i];
    return m;
}

/* ---- phase 0: odd seed count --------------------------------------------------------- */

/* Vertex adjacency of the triangles as CSR. */
static tg_status adjacency(ctx *c, int **start, int **nb)
{
    uint64_t *k = malloc(sizeof *k * 6 * (size_t)(c->nt ? c->nt : 1));
    if (!k) return nomem(c);
    size_t m = 0;
    for (int t = 0; t < c->nt; t++)
        for (int q = 0; q < 3; q++) {
            int a = c->tri[3 * t + q], b = c->tri[3 * t + (q + 1) % 3];
            k[m++] = (uint64_t)a << 32 | (uint32_t)b;
            k[m++] = (uint64_t)b << 32 | (uint32_t)a;
        }
    m = sort_unique(k, m);
    *start = xcalloc((size_t)c->nv + 1, sizeof(int));
    *nb = xcalloc(m, sizeof(int));
    if (!*start || !*nb) {
        free(k);
        return nomem(c);
    }
    for (size_t i = 0; i < m; i++) {
        (*start)[(k[i] >> 32) + 1]++;
        (*nb)[i] = (int)(k[i] & 0xffffffffu);
    }
    for (int i = 0; i < c->nv; i++)
        (*start)[i + 1] += (*start)[i];
    free(k);
    return TG_OK;
}

/* k nearest neighbours of every point (util.h), k per point. */
static tg_status knn_lists(ctx *c, int k, int **nb)
{
    if (k > c->nv - 1) k = c->nv - 1;
    *nb = xcalloc((size_t)c->nv * (size_t)k, sizeof(int));
    if (!*nb) return nomem(c);
    return tg_knn(c->v, c->nv, k, *nb, c->err);
}

static int effective_knn(ctx *c)
{
    return c->o->knn < c->nv - 1 ? c->o->knn : c->nv - 1;
}

static tg_status fix_odd(ctx *c, const tg_geom_tree *coll)
{
    if (c->nv % 2 == 0) return TG_OK;
    if (c->o->odd == TG_ODD_REFUSE)
        return tg_error_set(c->err, TG_ERR_INVALID,
                            "connect: %d seeds: a pure tensegrity needs an even number (every "
                            "node in exactly one strut); use --odd drop (remove the vertex whose "
                            "removal changes the shape least) or --odd split (add the midpoint "
                            "of the longest edge)",
                            c->nv);
    tg_status st;
    if (c->o->odd == TG_ODD_DROP) {
        /* the vertex closest to the centroid of its neighbours (umbrella Laplacian): the
         * flattest spot, whose removal moves the surface least */
        int *start = NULL, *nb = NULL, k = 0;
        if (c->o->cloud) {
            k = effective_knn(c);
            st = knn_lists(c, k, &nb);
        } else {
            st = adjacency(c, &start, &nb);
        }
        if (st) {
            free(start);
            free(nb);
            return st;
        }
        int best = -1;
        double bs = INFINITY;
        for (int i = 0; i < c->nv; i++) {
            int a = c->o->cloud ? i * k : start[i], b = c->o->cloud ? (i + 1) * k : start[i + 1];
            if (b <= a) continue;
            double m[3] = {0, 0, 0};
            for (int q = a; q < b; q++)
                for (int x = 0; x < 3; x++)
                    m[x] += c->v[3 * nb[q] + x] / (b - a);
            double s = dist3(m, c->v + 3 * i);
            if (s < bs) {
                bs = s;
                best = i;
            }
        }
        free(start);
        free(nb);
        c->dropped = best;
        c->res->odd_action = 1;
        c->res->odd_vertex = best;
        note(c->res,
             "%d seeds is odd: dropped vertex %d (distance %.3g of the diagonal from its "
             "neighbours' centroid, the smallest; --odd drop).",
             c->nv, best, bs / c->diag);
        return TG_OK;
    }
    /* split: the longest mesh edge (mesh), or the longest knn edge that stays clear of the
     * collision mesh (cloud); its midpoint becomes a new seed */
    int ba = -1, bb = -1;
    double bl = -1;
    if (c->o->cloud) {
        int *nb = NULL, k = effective_knn(c);
        if ((st = knn_lists(c, k, &nb))) return st;
        for (int i = 0; i < c->nv; i++)
            for (int q = 0; q < k; q++) {
                int j = nb[(size_t)i * k + q];
                double l = dist3(c->v + 3 * i, c->v + 3 * j);
                if (l <= bl) continue;
                int hit = 0;
                if (coll &&
                    (st = tg_geom_segment_hits(coll, c->v + 3 * i, c->v + 3 * j, &hit, c->err))) {
                    free(nb);
                    return st;
                }
                if (!hit) {
                    bl = l;
                    ba = i < j ? i : j;
                    bb = i < j ? j : i;
                }
            }
        free(nb);
    } else {
        for (int t = 0; t < c->nt; t++)
            for (int q = 0; q < 3; q++) {
                int a = c->tri[3 * t + q], b = c->tri[3 * t + (q + 1) % 3];
                double l = dist3(c->v + 3 * a, c->v + 3 * b);
                if (l > bl || (l == bl && key(a, b) < key(ba, bb))) {
                    bl = l;
                    ba = a < b ? a : b;
                    bb = a < b ? b : a;
                }
            }
    }
    if (ba < 0)
        return tg_error_set(c->err, TG_ERR_INVALID, "connect: --odd split: no edge to split");
    double *nv = realloc(c->v, sizeof(double) * 3 * (size_t)(c->nv + 1));
    if (!nv) return nomem(c);
    c->v = nv;
    int m = c->nv++;
    for (int x = 0; x < 3; x++)
        c->v[3 * m + x] = 0.5 * (c->v[3 * ba + x] + c->v[3 * bb + x]);
    if (!c->o->cloud) {
        /* split the two triangles on edge (ba, bb): (a, b, x) -> (a, m, x), (m, b, x) */
        int *nt = realloc(c->tri, sizeof(int) * 3 * (size_t)(c->nt + 2));
        if (!nt) return nomem(c);
        c->tri = nt;
        int old = c->nt;
        for (int t = 0; t < old; t++)
            for (int q = 0; q < 3; q++) {
                int a = c->tri[3 * t + q], b = c->tri[3 * t + (q + 1) % 3],
                    x = c->tri[3 * t + (q + 2) % 3];
                if (key(a, b) != key(ba, bb)) continue;
                c->tri[3 * t] = a, c->tri[3 * t + 1] = m, c->tri[3 * t + 2] = x;
                int u = c->nt++;
                c->tri[3 * u] = m, c->tri[3 * u + 1] = b, c->tri[3 * u + 2] = x;
                break;
            }
    }
    c->res->odd_action = 2;
    c->res->odd_vertex = m;
    note(c->res,
         "%d seeds is odd: split the longest edge %d-%d (length %.3g of the diagonal) at its "
         "midpoint, new seed %d (--odd split).",
         m, ba, bb, bl / c->diag, m);
    return TG_OK;
}

/* ---- phase 1-2: graph and pruning ---------------------------------------------------- */

static tg_status build_graph_at(ctx *c, const tg_geom_tree *tree, const tg_geom_tree *coll)
{
    double t = tg_now();
    tg_status st;
    uint64_t *k = NULL;
    size_t m = 0, cap = 0;
    if (c->o->cloud) {
        int kk = effective_knn(c), *nb = NULL;
        if ((st = knn_lists(c, kk, &nb))) return st;
        cap = (size_t)c->nv * (size_t)kk;
        k = xcalloc(cap, sizeof *k);
        if (!k) {
            free(nb);
            return nomem(c);
        }
        for (int i = 0; i < c->nv; i++)
            for (int q = 0; q < kk; q++)
                k[m++] = key(i, nb[(size_t)i * kk + q]);
        free(nb);
    } else {
        int *start = NULL, *nb = NULL;
        if ((st = adjacency(c, &start, &nb))) {
            free(start);
            free(nb);
            return st;
        }
        int *depth = malloc(sizeof(int) * (size_t)c->nv),
            *queue = malloc(sizeof(int) * (size_t)c->nv);
        int *stamp = xcalloc((size_t)c->nv, sizeof(int));
        if (!depth || !queue || !stamp) {
            free(start), free(nb), free(depth), free(queue), free(stamp);
            return nomem(c);
        }
        for (int s = 0; s < c->nv; s++) {
            int qh = 0, qt = 0;
            queue[qt++] = s;
            stamp[s] = s + 1;
            depth[s] = 0;
            while (qh < qt) {
                int u = queue[qh++];
                if (u > s) {
                    if (m == cap) {
                        size_t nc = cap ? 2 * cap : 4096;
                        uint64_t *nk = realloc(k, sizeof *k * nc);
                        if (!nk) {
                            free(k), free(start), free(nb), free(depth), free(queue), free(stamp);
                            return nomem(c);
                        }
                        k = nk;
                        cap = nc;
                    }
                    k[m++] = key(s, u);
                }
                if (depth[u] == c->hops) continue;
                for (int q = start[u]; q < start[u + 1]; q++) {
                    int w = nb[q];
                    if (stamp[w] != s + 1) {
                        stamp[w] = s + 1;
                        depth[w] = depth[u] + 1;
                        queue[qt++] = w;
                    }
                }
            }
        }
        free(start), free(nb), free(depth), free(queue), free(stamp);
    }
    m = sort_unique(k, m);
    /* drop the odd-fix vertex's edges, renumber to seeds */
    int *map = malloc(sizeof(int) * (size_t)c->nv);
    if (!map) {
        free(k);
        return nomem(c);
    }
    c->n = 0;
    for (int i = 0; i < c->nv; i++)
        map[i] = i == c->dropped ? -1 : c->n++;
    c->p = malloc(sizeof(double) * 3 * (size_t)c->n);
    c->ea = malloc(sizeof(int) * (m ? m : 1));
    c->eb = malloc(sizeof(int) * (m ? m : 1));
    c->nout = 0;
    c->oa = tree ? malloc(sizeof(int) * (m ? m : 1)) : NULL;
    c->ob = tree ? malloc(sizeof(int) * (m ? m : 1)) : NULL;
    if (!c->p || !c->ea || !c->eb || (tree && (!c->oa || !c->ob))) {
        free(k);
        free(map);
        return nomem(c);
    }
    for (int i = 0; i < c->nv; i++)
        if (map[i] >= 0) memcpy(c->p + 3 * map[i], c->v + 3 * i, 3 * sizeof(double));
    int graph = 0;
    c->E = 0;
    c->res->seconds_graph = tg_now() - t;
    t = tg_now();
    progress(c, "graph", "%zu candidate edges (%s)", m,
             c->o->cloud ? "k nearest neighbours" : "mesh paths");
    for (size_t q = 0; q < m; q++) {
        int a = (int)(k[q] >> 32), b = (int)(k[q] & 0xffffffffu);
        if (map[a] < 0 || map[b] < 0) continue;
        graph++;
        int keep = 1;
        if (tree) {
            if ((st = tg_geom_segment_inside(tree, c->v + 3 * a, c->v + 3 * b, &keep, c->err)))
                break;
        } else if (coll) {
            int hit = 0;
            if ((st = tg_geom_segment_hits(coll, c->v + 3 * a, c->v + 3 * b, &hit, c->err))) break;
            keep = !hit;
        }
        if (keep) {
            c->ea[c->E] = map[a];
            c->eb[c->E] = map[b];
            c->E++;
        } else if (tree) {
            c->oa[c->nout] = map[a];
            c->ob[c->nout] = map[b];
            c->nout++;
        }
        if (interrupted(c)) {
            st = tg_error_set(c->err, TG_ERR_INTERRUPTED, "connect: interrupted while pruning");
            break;
        }
    }
    free(k);
    free(map);
    if (st) return st;
    c->res->edges_graph = graph;
    c->res->edges_pruned = graph - c->E;
    c->res->edges_kept = c->E;
    c->res->seconds_prune = tg_now() - t;
    progress(c, "prune", "%d edges kept, %d pruned (%s) in %.2f s", c->E, graph - c->E,
             tree   ? "leave the mesh"
             : coll ? "meet the collision mesh"
                    : "no pruning",
             c->res->seconds_prune);
    return TG_OK;
}

/* The mesh graph at c->o->hops, then (tg_connect_options.max_edges_per_node) with fewer
 * hops while it is denser than the cap. Rebuilding is cheap: the pruning's segment tests
 * of a 162-vertex sphere at 4 hops took 0.04 s. */
static tg_status build_graph(ctx *c, const tg_geom_tree *tree, const tg_geom_tree *coll)
{
    c->hops = c->o->hops;
    for (;;) {
        tg_status st = build_graph_at(c, tree, coll);
        if (st || c->o->cloud) return st;
        double cap = c->o->max_edges_per_node;
        c->res->hops_used = c->hops;
        if (!(cap > 0) || c->hops <= 2 || !(c->E > cap * c->n)) {
            if (c->hops < c->o->hops)
                note(c->res,
                     "%d candidate edges at %d hops, more than %g per node: the graph of %d "
                     "hops (%d edges) was used (--hops %d keeps them).",
                     c->res->hops_density_edges, c->o->hops, cap, c->hops, c->E, c->o->hops);
            return TG_OK;
        }
        if (!c->res->hops_density_edges) c->res->hops_density_edges = c->E;
        progress(c, "graph",
                 "%.1f candidate edges per node at %d hops, more than %g: %d hops (--hops "
                 "keeps them)",
                 (double)c->E / c->n, c->hops, cap, c->hops - 1);
        free(c->p), free(c->ea), free(c->eb), free(c->oa), free(c->ob);
        c->p = NULL, c->ea = NULL, c->eb = NULL, c->oa = NULL, c->ob = NULL;
        c->E = 0;
        c->nout = 0;
        c->hops--;
    }
}

/* ---- phase 3 setup: likelihood, hull, conflicts, symmetry ---------------------------- */

/* Sec. 5.1's objective, extended: see connect.h (cone_weight). Facets of the cone spanned
 * by k directions are among the planes through pairs of them: a pair plane with every other
 * direction on one side is a facet of the cone of all; with exactly one direction d on the
 * other side, a facet of the cone once d is the strut (and then d's margin is negative).
 * O(k^3) for a node of degree k, all k strut choices at once. */
void tg_cone_margins(const double *u, int k, double *margin)
{
    for (int a = 0; a < k; a++)
        margin[a] = 1;
    for (int a = 0; a < k; a++)
        for (int b = a + 1; b < k; b++) {
            const double *x = u + 3 * a, *y = u + 3 * b;
            double q[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2],
                           x[0] * y[1] - x[1] * y[0]};
            double l = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
            if (!(l > TG_TOL_CONE_PARALLEL)) continue;
            int npos = 0, nneg = 0, lpos = -1, lneg = -1;
            for (int d = 0; d < k && (npos < 2 || nneg < 2); d++) {
                if (d == a || d == b) continue;
                double sd = (q[0] * u[3 * d] + q[1] * u[3 * d + 1] + q[2] * u[3 * d + 2]) / l;
                if (sd > TG_TOL_CONE_SIDE)
                    npos++, lpos = d;
                else if (sd < -TG_TOL_CONE_SIDE)
                    nneg++, lneg = d;
            }
            /* side 0: the others on the + side (inward normal q), side 1: on the - side */
            for (int side = 0; side < 2; side++) {
                int across = side ? npos : nneg, lone = side ? lpos : lneg;
                if (across > 1) continue;
                double sg = side ? -1.0 / l : 1.0 / l;
                for (int d = 0; d < k; d++) {
                    if (d == a || d == b || (across == 1 && d != lone)) continue;
                    double md = sg * (q[0] * u[3 * d] + q[1] * u[3 * d + 1] + q[2] * u[3 * d + 2]);
                    if (md < margin[d]) margin[d] = md;
                }
            }
        }
}

/* Per kept edge: the smaller of its two ends' cone margins (tg_cone_margins), the other kept
 * edges at each end taken as its cables. */
static tg_status cone_margins(ctx *c)
{
    int n = c->n, E = c->E;
    c->cone = malloc(sizeof(double) * (size_t)(E ? E : 1));
    int *start = xcalloc((size_t)n + 1, sizeof(int));
    int *nb = malloc(sizeof(int) * 2 * (size_t)(E ? E : 1));
    int *fill = xcalloc((size_t)n, sizeof(int));
    double *u = NULL, *m = NULL;
    tg_status st = TG_OK;
    if (!c->cone || !start || !nb || !fill) goto oom;
    for (int e = 0; e < E; e++)
        start[c->ea[e] + 1]++, start[c->eb[e] + 1]++;
    int kmax = 0;
    for (int i = 0; i < n; i++) {
        if (start[i + 1] > kmax) kmax = start[i + 1];
        start[i + 1] += start[i];
    }
    for (int e = 0; e < E; e++) {
        nb[start[c->ea[e]] + fill[c->ea[e]]++] = e;
        nb[start[c->eb[e]] + fill[c->eb[e]]++] = e;
        c->cone[e] = 1;
    }
    u = malloc(sizeof(double) * 3 * (size_t)(kmax ? kmax : 1));
    m = malloc(sizeof(double) * (size_t)(kmax ? kmax : 1));
    if (!u || !m) goto oom;
    for (int i = 0; i < n; i++) {
        int k = start[i + 1] - start[i];
        const int *ne = nb + start[i];
        for (int a = 0; a < k; a++) {
            int e = ne[a], j = c->ea[e] == i ? c->eb[e] : c->ea[e];
            for (int t = 0; t < 3; t++)
                u[3 * a + t] = (c->p[3 * j + t] - c->p[3 * i + t]) / c->len[e];
        }
        tg_cone_margins(u, k, m);
        for (int a = 0; a < k; a++)
            if (m[a] < c->cone[ne[a]]) c->cone[ne[a]] = m[a];
    }
    goto done;
oom:
    st = nomem(c);
done:
    free(start), free(nb), free(fill), free(u), free(m);
    return st;
}

static tg_status edge_data(ctx *c)
{
    c->len = xcalloc((size_t)c->E, sizeof(double));
    c->s = xcalloc((size_t)c->E, sizeof(double));
    c->hull = xcalloc((size_t)c->E, 1);
    double *nrm = xcalloc((size_t)c->n * 3, sizeof(double));
    if (!c->len || !c->s || !c->hull || !nrm) {
        free(nrm);
        return nomem(c);
    }
    for (int e = 0; e < c->E; e++)
        c->len[e] = dist3(c->p + 3 * c->ea[e], c->p + 3 * c->eb[e]);
    /* "normal" of a node: the average of the normalised directions of its incident edges,
     * oriented away from the node (paper Sec. 5.1, likelihood 3) */
    for (int e = 0; e < c->E; e++) {
        int a = c->ea[e], b = c->eb[e];
        for (int k = 0; k < 3; k++) {
            double d = (c->p[3 * b + k] - c->p[3 * a + k]) / c->len[e];
            nrm[3 * a + k] += d;
            nrm[3 * b + k] -= d;
        }
    }
    for (int i = 0; i < c->n; i++) {
        double l = sqrt(nrm[3 * i] * nrm[3 * i] + nrm[3 * i + 1] * nrm[3 * i + 1] +
                        nrm[3 * i + 2] * nrm[3 * i + 2]);
        for (int k = 0; k < 3 && l > 0; k++)
            nrm[3 * i + k] /= l;
    }
    for (int e = 0; e < c->E; e++) {
        int a = c->ea[e], b = c->eb[e];
        switch (c->o->likelihood) {
        case TG_LIKE_MIN_LENGTH:
            c->s[e] = -c->len[e] / c->diag;
            break;
        case TG_LIKE_MAX_LENGTH:
            c->s[e] = c->len[e] / c->diag;
            break;
        case TG_LIKE_NORMAL: {
            double da = 0, db = 0;
            for (int k = 0; k < 3; k++) {
                double d = (c->p[3 * b + k] - c->p[3 * a + k]) / c->len[e];
                da += d * nrm[3 * a + k];
                db += d * nrm[3 * b + k];
            }
            c->s[e] = fabs(da) + fabs(db);
            break;
        }
        default:
            c->s[e] = tg_rng_uniform(&c->rng);
            break;
        }
    }
    free(nrm);
    /* the equilibrium cone's penalty (connect.h, cone_weight) */
    tg_status cst = cone_margins(c);
    if (cst) return cst;
    for (int e = 0; e < c->E; e++)
        if (c->cone[e] < 0 && c->o->cone_weight > 0) {
            c->s[e] += c->o->cone_weight * c->cone[e];
            c->res->cone_penalised++;
        }
    /* (2) convex-hull edges */
    if (!c->o->no_hull) {
        double *pl = NULL;
        int np = 0;
        tg_status st = tg_geom_convex_hull_planes(c->p, c->n, &pl, &np, c->err);
        if (st) return tg_error_prefix(c->err, "connect");
        double tol = TG_TOL_HULL_PLANE * c->diag;
        for (int e = 0; e < c->E; e++) {
            const double *a = c->p + 3 * c->ea[e], *b = c->p + 3 * c->eb[e];
            for (int f = 0; f < np && !c->hull[e]; f++) {
                const double *q = pl + 4 * f;
                double da = q[0] * a[0] + q[1] * a[1] + q[2] * a[2] + q[3];
                double db = q[0] * b[0] + q[1] * b[1] + q[2] * b[2] + q[3];
                c->hull[e] = fabs(da) <= tol && fabs(db) <= tol;
            }
            c->res->hull_edges += c->hull[e];
        }
        free(pl);
    }
    /* nodes where no admissible strut lies inside both ends' cones (connect.h) */
    double *best = malloc(sizeof(double) * (size_t)(c->n ? c->n : 1));
    if (!best) return nomem(c);
    for (int i = 0; i < c->n; i++)
        best[i] = -INFINITY;
    for (int e = 0; e < c->E; e++) {
        if (c->hull[e] && !c->o->no_hull) continue;
        if (c->cone[e] > best[c->ea[e]]) best[c->ea[e]] = c->cone[e];
        if (c->cone[e] > best[c->eb[e]]) best[c->eb[e]] = c->cone[e];
    }
    for (int i = 0; i < c->n; i++)
        if (!(best[i] > 0)) {
            if (!c->res->cone_bare_nodes) c->res->cone_bare_node = i;
            c->res->cone_bare_nodes++;
        }
    free(best);
    return TG_OK;
}

typedef struct cellent {
    long long cell;
    int e;
} cellent;

static int cmp_cellent(const void *x, const void *y)
{
    const cellent *a = x, *b = y;
    if (a->cell != b->cell) return a->cell < b->cell ? -1 : 1;
    return a->e - b->e;
}

static tg_status pairs_interrupted(ctx *c)
{
    return tg_error_set(c->err, TG_ERR_INTERRUPTED,
                        "connect: interrupted while finding the strut-distance pairs");
}

/* (3) pairs of edges closer than the threshold, through a uniform grid whose cell is the
 * mean edge length (at least the threshold), so each edge covers a handful of cells. */
static tg_status conflicts(ctx *c)
{
    double d = c->o->min_strut_distance < 0 ? c->diag / 100 : c->o->min_strut_distance;
    c->res->conflict_distance = d;
    if (d <= 0 || c->E < 2) return TG_OK;
    double *h = NULL; /* shortest edge at each node, for the scaled threshold */
    if (c->n > TG_CONNECT_SCALE_SEEDS) {
        h = malloc(sizeof(double) * (size_t)c->n);
        if (!h) return nomem(c);
        for (int i = 0; i < c->n; i++)
            h[i] = INFINITY;
        for (int e = 0; e < c->E; e++) {
            h[c->ea[e]] = fmin(h[c->ea[e]], c->len[e]);
            h[c->eb[e]] = fmin(h[c->eb[e]], c->len[e]);
        }
        c->res->distance_scaled = 1;
        note(c->res,
             "%d seeds (> %d): the strut-distance threshold of a pair is min(%.3g, half the "
             "shortest edge at its ends), not the paper's fixed diag/100, which makes large "
             "inputs infeasible.",
             c->n, TG_CONNECT_SCALE_SEEDS, d);
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double mean = 0;
    for (int i = 0; i < c->n; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], c->p[3 * i + k]);
            hi[k] = fmax(hi[k], c->p[3 * i + k]);
        }
    for (int e = 0; e < c->E; e++)
        mean += c->len[e] / c->E;
    double cell = fmax(d, mean);
    for (int k = 0; k < 3; k++)
        while ((hi[k] - lo[k] + 2 * d) / cell > 256)
            cell *= 2;
    long long dim[3];
    for (int k = 0; k < 3; k++)
        dim[k] = (long long)floor((hi[k] - lo[k] + 2 * d) / cell) + 1;
    size_t ne = 0, cap = (size_t)c->E * 8;
    cellent *ce = malloc(sizeof *ce * cap);
    if (!ce) {
        free(h);
        return nomem(c);
    }
    tg_status st = TG_OK;
    for (int e = 0; e < c->E && !st; e++) {
        const double *a = c->p + 3 * c->ea[e], *b = c->p + 3 * c->eb[e];
        long long c0[3], c1[3];
        for (int k = 0; k < 3; k++) {
            c0[k] = (long long)floor((fmin(a[k], b[k]) - d / 2 - lo[k] + d) / cell);
            c1[k] = (long long)floor((fmax(a[k], b[k]) + d / 2 - lo[k] + d) / cell);
            c0[k] = c0[k] < 0 ? 0 : c0[k];
            c1[k] = c1[k] >= dim[k] ? dim[k] - 1 : c1[k];
        }
        for (long long x = c0[0]; x <= c1[0]; x++)
            for (long long y = c0[1]; y <= c1[1]; y++)
                for (long long z = c0[2]; z <= c1[2]; z++) {
                    if (ne == cap) {
                        cap *= 2;
                        cellent *n2 = realloc(ce, sizeof *ce * cap);
                        if (!n2) {
                            st = nomem(c);
                            goto out;
                        }
                        ce = n2;
                    }
                    ce[ne].cell = (x * dim[1] + y) * dim[2] + z;
                    ce[ne++].e = e;
                }
    }
    qsort(ce, ne, sizeof *ce, cmp_cellent);
    uint64_t *pk = NULL;
    size_t np = 0, pcap = 0;
    for (size_t s = 0; s < ne;) {
        /* a dense input spends minutes here (26002 seeds: 2.5e7 pairs, 7 minutes) */
        if (interrupted(c)) {
            free(pk);
            st = pairs_interrupted(c);
            goto out;
        }
        size_t t = s;
        while (t < ne && ce[t].cell == ce[s].cell)
            t++;
        for (size_t i = s; i < t; i++)
            for (size_t j = i + 1; j < t; j++) {
                int a = ce[i].e, b = ce[j].e;
                if (c->ea[a] == c->ea[b] || c->ea[a] == c->eb[b] || c->eb[a] == c->ea[b] ||
                    c->eb[a] == c->eb[b])
                    continue; /* sharing a node: Eq. 2 already forbids both */
                if (np == pcap) {
                    pcap = pcap ? 2 * pcap : 4096;
                    uint64_t *n2 = realloc(pk, sizeof *pk * pcap);
                    if (!n2) {
                        free(pk);
                        st = nomem(c);
                        goto out;
                    }
                    pk = n2;
                }
                pk[np++] = key(a, b);
            }
        s = t;
    }
    np = sort_unique(pk, np);
    c->ca = malloc(sizeof(int) * (np ? np : 1));
    c->cb = malloc(sizeof(int) * (np ? np : 1));
    if (!c->ca || !c->cb) {
        free(pk);
        st = nomem(c);
        goto out;
    }
    for (size_t q = 0; q < np; q++) {
        if ((q & 0xffff) == 0 && interrupted(c)) {
            free(pk);
            st = pairs_interrupted(c);
            goto out;
        }
        int a = (int)(pk[q] >> 32), b = (int)(pk[q] & 0xffffffffu);
        double thr = d;
        if (h) {
            double m = fmin(fmin(h[c->ea[a]], h[c->eb[a]]), fmin(h[c->ea[b]], h[c->eb[b]]));
            thr = fmin(d, 0.5 * m);
        }
        double dd = tg_segment_distance(c->p + 3 * c->ea[a], c->p + 3 * c->eb[a],
                                        c->p + 3 * c->ea[b], c->p + 3 * c->eb[b]);
        if (dd < thr) {
            c->ca[c->nconf] = a;
            c->cb[c->nconf++] = b;
        }
    }
    free(pk);
    c->res->conflict_pairs = c->nconf;
out:
    free(ce);
    free(h);
    return st;
}

/* (4) the image of every seed under the symmetry, or an error naming a seed without one. */
static tg_status symmetry_map(ctx *c)
{
    const tg_symmetry *sy = &c->o->symmetry;
    if (sy->kind == TG_SYM_NONE) return TG_OK;
    c->sigma = malloc(sizeof(int) * (size_t)c->n);
    if (!c->sigma) return nomem(c);
    double tol = TG_TOL_SYMMETRY * c->diag;
    double ang = sy->kind == TG_SYM_ROTATE ? 2 * M_PI / sy->order : 0;
    for (int i = 0; i < c->n; i++) {
        double q[3], r[3];
        for (int k = 0; k < 3; k++)
            r[k] = c->p[3 * i + k] - c->cen[k];
        if (sy->kind == TG_SYM_MIRROR) {
            memcpy(q, r, sizeof q);
            q[sy->axis] = -q[sy->axis];
        } else {
            q[0] = cos(ang) * r[0] - sin(ang) * r[1];
            q[1] = sin(ang) * r[0] + cos(ang) * r[1];
            q[2] = r[2];
        }
        for (int k = 0; k < 3; k++)
            q[k] += c->cen[k];
        int best = -1;
        double bd = INFINITY;
        for (int j = 0; j < c->n; j++) {
            double dd = dist3(q, c->p + 3 * j);
            if (dd < bd) {
                bd = dd;
                best = j;
            }
        }
        if (bd > tol)
            return tg_error_set(c->err, TG_ERR_INVALID,
                                "connect: --symmetry: the input is not symmetric: seed %d (%g, %g, "
                                "%g) has no image (nearest candidate %.3g of the diagonal away, "
                                "tolerance %g)",
                                i, c->p[3 * i], c->p[3 * i + 1], c->p[3 * i + 2], bd / c->diag,
                                TG_TOL_SYMMETRY);
        c->sigma[i] = best;
    }
    return TG_OK;
}

/* ---- the model ----------------------------------------------------------------------- */

typedef struct model {
    int ncls;
    int *cls;              /* class of each edge */
    int *mstart, *members; /* CSR of class members */
    /* constraint (3) per class pair; rows are added lazily (only when a solution violates
     * one: a 240-seed torus has 1e5 pairs but a matching meets a few dozen), cp_in marks
     * the pairs already in the ILP */
    int ncp;
    int *cpa, *cpb;
    unsigned char *cp_in;
    int *cstart, *cadj; /* CSR: conflicting classes of each class */
    tg_ilp ilp;
} model;

static void model_free(model *m)
{
    free(m->cpa), free(m->cpb), free(m->cp_in), free(m->cstart), free(m->cadj);
    free(m->cls);
    free(m->mstart);
    free(m->members);
    tg_ilp_free(&m->ilp);
    memset(m, 0, sizeof *m);
}

static int find_edge(const uint64_t *keys, const int *ids, int E, int a, int b)
{
    uint64_t k = key(a, b);
    int lo = 0, hi = E;
    while (lo < hi) {
        int mid = lo + (hi - lo) / 2;
        if (keys[mid] < k)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < E && keys[lo] == k ? ids[lo] : -1;
}

typedef struct kid {
    uint64_t k;
    int id;
} kid;

static int cmp_kid(const void *x, const void *y)
{
    const kid *a = x, *b = y;
    return a->k < b->k ? -1 : a->k > b->k;
}

/* The edges' keys in ascending order with their edge ids (for find_edge); 1 on
 * allocation failure. */
static int sorted_edge_keys(const ctx *c, uint64_t **keys_out, int **ids_out)
{
    int E = c->E;
    kid *kk = malloc(sizeof *kk * (size_t)(E ? E : 1));
    uint64_t *keys = malloc(sizeof *keys * (size_t)(E ? E : 1));
    int *ids = malloc(sizeof(int) * (size_t)(E ? E : 1));
    if (!kk || !keys || !ids) {
        free(kk), free(keys), free(ids);
        return 1;
    }
    for (int e = 0; e < E; e++) {
        kk[e].k = key(c->ea[e], c->eb[e]);
        kk[e].id = e;
    }
    qsort(kk, (size_t)E, sizeof *kk, cmp_kid);
    for (int e = 0; e < E; e++) {
        keys[e] = kk[e].k;
        ids[e] = kk[e].id;
    }
    free(kk);
    *keys_out = keys;
    *ids_out = ids;
    return 0;
}

/* Build classes and the rows of Eq. 2 and constraints (2)-(4) as enabled, plus the planes
 * already found. */
static tg_status model_build(ctx *c, int use_hull, int use_dist, int use_sym, int eager_dist,
                             model *m)
{
    memset(m, 0, sizeof *m);
    int E = c->E;
    m->cls = malloc(sizeof(int) * (size_t)(E ? E : 1));
    unsigned char *broken = xcalloc((size_t)E, 1);
    if (!m->cls || !broken) {
        free(broken);
        return nomem(c);
    }
    for (int e = 0; e < E; e++)
        m->cls[e] = -1;
    m->ncls = 0;
    if (use_sym && c->sigma) {
        uint64_t *keys = NULL;
        int *ids = NULL;
        if (sorted_edge_keys(c, &keys, &ids)) {
            free(broken);
            return nomem(c);
        }
        int limit = c->o->symmetry.kind == TG_SYM_ROTATE ? c->o->symmetry.order : 2;
        for (int e = 0; e < E; e++) {
            if (m->cls[e] >= 0) continue;
            int cl = m->ncls++;
            m->cls[e] = cl;
            int a = c->ea[e], b = c->eb[e];
            for (int it = 0; it < limit; it++) {
                a = c->sigma[a];
                b = c->sigma[b];
                int f = find_edge(keys, ids, E, a, b);
                if (f < 0) {
                    broken[cl] = 1; /* an image was pruned or is no edge: the orbit cannot be
                                       all struts */
                    continue;
                }
                m->cls[f] = cl;
            }
        }
        free(keys), free(ids);
    } else {
        for (int e = 0; e < E; e++)
            m->cls[e] = m->ncls++;
    }
    tg_status st = tg_ilp_init(&m->ilp, m->ncls, c->err);
    m->mstart = xcalloc((size_t)m->ncls + 1, sizeof(int));
    m->members = malloc(sizeof(int) * (size_t)(E ? E : 1));
    int *fill = xcalloc((size_t)m->ncls, sizeof(int));
    if (st || !m->mstart || !m->members || !fill) {
        free(fill), free(broken);
        return st ? st : nomem(c);
    }
    for (int e = 0; e < E; e++)
        m->mstart[m->cls[e] + 1]++;
    for (int k = 0; k < m->ncls; k++)
        m->mstart[k + 1] += m->mstart[k];
    for (int e = 0; e < E; e++)
        m->members[m->mstart[m->cls[e]] + fill[m->cls[e]]++] = e;
    free(fill);
    for (int e = 0; e < E; e++) {
        int k = m->cls[e];
        m->ilp.obj[k] += c->s[e];
        if (broken[k] || (use_hull && c->hull[e])) m->ilp.fixed_zero[k] = 1;
    }
    free(broken);
    /* Eq. 2: triplets (node, class) -> coefficient */
    uint64_t *nk = malloc(sizeof *nk * 2 * (size_t)(E ? E : 1));
    if (!nk) return nomem(c);
    size_t q = 0;
    for (int e = 0; e < E; e++) {
        nk[q++] = (uint64_t)c->ea[e] << 32 | (uint32_t)m->cls[e];
        nk[q++] = (uint64_t)c->eb[e] << 32 | (uint32_t)m->cls[e];
    }
    qsort(nk, q, sizeof *nk, cmp_u64);
    int *cols = malloc(sizeof(int) * (q ? q : 1));
    double *vals = malloc(sizeof(double) * (q ? q : 1));
    if (!cols || !vals) {
        free(nk), free(cols), free(vals);
        return nomem(c);
    }
    size_t s = 0;
    for (int i = 0; i < c->n && !st; i++) {
        int len = 0;
        while (s < q && (int)(nk[s] >> 32) == i) {
            int k = (int)(nk[s] & 0xffffffffu);
            if (len > 0 && cols[len - 1] == k) {
                vals[len - 1] += 1;
            } else {
                cols[len] = k;
                vals[len++] = 1;
            }
            s++;
        }
        /* a class touching a node twice (an orbit through a fixed point) cannot be a strut */
        for (int t = 0; t < len; t++)
            if (vals[t] > 1) m->ilp.fixed_zero[cols[t]] = 1;
        st = tg_ilp_add_row(&m->ilp, len, cols, vals, 1, 1, c->err);
    }
    free(nk);
    /* Eq. 7 (connectivity revision): sum of the classes of each cover set >= 1 */
    if (!st && c->o->n_covers > 0) {
        uint64_t *keys = NULL;
        int *ids = NULL;
        if (sorted_edge_keys(c, &keys, &ids)) {
            free(cols), free(vals);
            return nomem(c);
        }
        for (int k = 0; k < c->o->n_covers && !st; k++) {
            int len = 0;
            for (int t = c->o->cover_start[k]; t < c->o->cover_start[k + 1]; t++) {
                tg_pair pr = c->o->cover_pairs[t];
                if (pr.a < 0 || pr.b < 0 || pr.a >= c->n || pr.b >= c->n) continue;
                int e = find_edge(keys, ids, E, pr.a, pr.b);
                if (e < 0) continue;
                int cl = m->cls[e], dup = 0;
                for (int u = 0; u < len && !dup; u++)
                    dup = cols[u] == cl;
                if (!dup && (size_t)len < q) {
                    cols[len] = cl;
                    vals[len++] = 1;
                }
            }
            st = tg_ilp_add_row(&m->ilp, len, cols, vals, 1, INFINITY, c->err);
        }
        free(keys), free(ids);
    }
    /* (3) conflicts, per class pair */
    if (!st && use_dist && c->nconf) {
        uint64_t *pk = malloc(sizeof *pk * (size_t)c->nconf);
        if (!pk) {
            free(cols), free(vals);
            return nomem(c);
        }
        size_t np = 0;
        for (int k = 0; k < c->nconf; k++) {
            int a = m->cls[c->ca[k]], b = m->cls[c->cb[k]];
            if (a == b)
                m->ilp.fixed_zero[a] = 1;
            else
                pk[np++] = key(a, b);
        }
        np = sort_unique(pk, np);
        m->cpa = malloc(sizeof(int) * (np ? np : 1));
        m->cpb = malloc(sizeof(int) * (np ? np : 1));
        m->cp_in = xcalloc(np, 1);
        m->cstart = xcalloc((size_t)m->ncls + 1, sizeof(int));
        m->cadj = malloc(sizeof(int) * 2 * (np ? np : 1));
        int *fl = xcalloc((size_t)m->ncls, sizeof(int));
        if (!m->cpa || !m->cpb || !m->cp_in || !m->cstart || !m->cadj || !fl) {
            free(pk), free(fl), free(cols), free(vals);
            return nomem(c);
        }
        for (size_t k = 0; k < np; k++) {
            int a = (int)(pk[k] >> 32), b = (int)(pk[k] & 0xffffffffu);
            if (m->ilp.fixed_zero[a] || m->ilp.fixed_zero[b]) continue;
            m->cpa[m->ncp] = a;
            m->cpb[m->ncp++] = b;
            m->cstart[a + 1]++, m->cstart[b + 1]++;
        }
        for (int k = 0; k < m->ncls; k++)
            m->cstart[k + 1] += m->cstart[k];
        for (int k = 0; k < m->ncp; k++) {
            int a = m->cpa[k], b = m->cpb[k];
            m->cadj[m->cstart[a] + fl[a]++] = b;
            m->cadj[m->cstart[b] + fl[b]++] = a;
        }
        free(fl);
        for (int k = 0; k < m->ncp && !st && eager_dist; k++) {
            int cc[2] = {m->cpa[k], m->cpb[k]};
            double vv[2] = {1, 1};
            st = tg_ilp_add_row(&m->ilp, 2, cc, vv, -INFINITY, 1, c->err);
            m->cp_in[k] = 1;
        }
        free(pk);
    }
    free(cols), free(vals);
    return st;
}

/* Right-hand side of a plane's row by the parity rule of model_add_plane: 2 when each side
 * holds an even number of seeds and none lies on the plane, else 1. */
/* proj[i] = n . p_i: each seed's height above the plane's origin (its side: > off) */
static void project(const ctx *c, const plane *pl, double *proj)
{
    for (int i = 0; i < c->n; i++)
        proj[i] = pl->n[0] * c->p[3 * i] + pl->n[1] * c->p[3 * i + 1] + pl->n[2] * c->p[3 * i + 2];
}

static int plane_rhs(const double *proj, int n, double off)
{
    int above = 0, on = 0;
    for (int i = 0; i < n; i++) {
        above += proj[i] > off;
        on += proj[i] == off;
    }
    return on == 0 && above % 2 == 0 ? 2 : 1;
}

/* Append pl to c->planes; -1 when out of memory. */
static int push_plane(ctx *c, const plane *pl)
{
    if (c->nplanes == c->capplanes) {
        int nc = c->capplanes ? 2 * c->capplanes : 64;
        plane *np = realloc(c->planes, sizeof *np * (size_t)nc);
        if (!np) return -1;
        c->planes = np;
        c->capplanes = nc;
    }
    c->planes[c->nplanes++] = *pl;
    return 0;
}

/* Add the row of plane pl: the classes with an edge crossing it, >= 1. *empty = 1 when no
 * admissible class crosses it (the row would be infeasible; it is still added).
 * Parity makes it stronger: every seed is in exactly one strut (Eq. 2), so when an even
 * number of seeds lies on each side (none on the plane) the struts inside a side pair off
 * and the crossing ones number an even count, hence at least 2. The row is then
 * sum_k c_k v_k >= 2, c_k the edges of class k that cross: the same integer points, a much
 * tighter LP relaxation (the half-integral odd cycles of a matching relaxation straddle
 * such planes; measured on arch30/56: fewer branch-and-bound nodes per round). */
static tg_status model_add_plane(ctx *c, model *m, const plane *pl, double *proj, int *empty)
{
    project(c, pl, proj);
    int even = plane_rhs(proj, c->n, pl->off) == 2;
    int *cols = malloc(sizeof(int) * (size_t)(c->E ? c->E : 1));
    double *vals = malloc(sizeof(double) * (size_t)(c->E ? c->E : 1));
    int *at = malloc(sizeof(int) * (size_t)(m->ncls ? m->ncls : 1));
    if (!cols || !vals || !at) {
        free(cols), free(vals), free(at);
        return nomem(c);
    }
    for (int k = 0; k < m->ncls; k++)
        at[k] = -1;
    int len = 0;
    for (int e = 0; e < c->E; e++) {
        int k = m->cls[e];
        if (m->ilp.fixed_zero[k] || !crosses(proj, pl->off, c->ea[e], c->eb[e])) continue;
        if (at[k] < 0) {
            at[k] = len;
            cols[len] = k;
            vals[len++] = 0;
        }
        if (even)
            vals[at[k]] += 1;
        else
            vals[at[k]] = 1;
    }
    *empty = len == 0;
    tg_status st = tg_ilp_add_row(&m->ilp, len, cols, vals, even ? 2 : 1, INFINITY, c->err);
    free(cols), free(vals), free(at);
    return st;
}

/* 1 when x (0/1 per class) satisfies every row and bound of the model. */
static int model_feasible(const model *m, const double *x)
{
    const tg_ilp *p = &m->ilp;
    for (int j = 0; j < p->n_cols; j++)
        if (x[j] > 0.5 && p->fixed_zero[j]) return 0;
    for (int r = 0; r < p->n_rows; r++) {
        double a = 0;
        for (int k = p->row_start[r]; k < p->row_start[r + 1]; k++)
            a += p->val[k] * x[p->col[k]];
        if (a < p->lo[r] - 1e-9 || a > p->hi[r] + 1e-9) return 0;
    }
    for (int k = 0; k < m->ncp; k++)
        if (x[m->cpa[k]] > 0.5 && x[m->cpb[k]] > 0.5) return 0;
    return 1;
}

/* When x violates conflict pairs, add the rows of every pair touching a class x chooses
 * (not only the violated ones: adding just those let the next solution break the
 * neighbouring pairs, measured at 5+ rounds without convergence on a 218-seed sphere).
 * Returns how many rows were added (0: x meets every pair) or -1 on failure. */
static int add_violated_conflicts(ctx *c, model *m, const double *x, int all)
{
    int violated = 0;
    for (int k = 0; k < m->ncp && !violated; k++)
        violated = x[m->cpa[k]] > 0.5 && x[m->cpb[k]] > 0.5;
    if (!violated) return 0;
    int added = 0;
    for (int k = 0; k < m->ncp; k++) {
        if (m->cp_in[k] || (!all && !(x[m->cpa[k]] > 0.5 || x[m->cpb[k]] > 0.5))) continue;
        int cc[2] = {m->cpa[k], m->cpb[k]};
        double vv[2] = {1, 1};
        if (tg_ilp_add_row(&m->ilp, 2, cc, vv, -INFINITY, 1, c->err)) return -1;
        m->cp_in[k] = 1;
        added++;
    }
    return added;
}

static double model_objective(const model *m, const double *x)
{
    double s = 0;
    for (int j = 0; j < m->ilp.n_cols; j++)
        s += x[j] > 0.5 ? m->ilp.obj[j] : 0;
    return s;
}

typedef struct scored {
    double obj;
    int k;
} scored;

static int cmp_scored(const void *x, const void *y)
{
    const scored *a = x, *b = y;
    if (a->obj != b->obj) return a->obj > b->obj ? -1 : 1;
    return a->k - b->k;
}

/* Greedy matching by likelihood: classes in decreasing objective, taken when their nodes are
 * free and no chosen class conflicts. With prio (a solution that breaks some conflict pairs,
 * e.g. the ILP's at a time limit), its classes go first: a repair that keeps most of it.
 * Returns 1 and fills x when every node is covered and x satisfies every row of the model. */
static int greedy(ctx *c, const model *m, double *x, const double *prio)
{
    int nc = m->ncls;
    scored *ord = malloc(sizeof *ord * (size_t)(nc ? nc : 1));
    unsigned char *taken = xcalloc((size_t)c->n, 1);
    if (!ord || !taken) {
        free(ord), free(taken);
        return 0;
    }
    for (int k = 0; k < nc; k++) {
        ord[k].obj = m->ilp.obj[k] + (prio && prio[k] > 0.5 ? 1e6 : 0);
        ord[k].k = k;
    }
    qsort(ord, (size_t)nc, sizeof *ord, cmp_scored);
    for (int k = 0; k < nc; k++)
        x[k] = 0;
    for (int t = 0; t < nc; t++) {
        int k = ord[t].k;
        if (m->ilp.fixed_zero[k]) continue;
        int ok = 1;
        for (int q = m->mstart[k]; q < m->mstart[k + 1] && ok; q++) {
            int e = m->members[q];
            ok = !taken[c->ea[e]] && !taken[c->eb[e]];
        }
        if (!ok) continue;
        for (int q = m->cstart ? m->cstart[k] : 0; m->cstart && q < m->cstart[k + 1] && ok; q++)
            ok = !(x[m->cadj[q]] > 0.5);
        if (!ok) continue;
        x[k] = 1;
        for (int q = m->mstart[k]; q < m->mstart[k + 1]; q++) {
            int e = m->members[q];
            taken[c->ea[e]] = taken[c->eb[e]] = 1;
        }
    }
    free(ord), free(taken);
    return model_feasible(m, x);
}

/* Fix-and-rematch repair of a solution x that breaks conflict pairs: keep its struts in
 * decreasing likelihood while they conflict with no kept one, then solve a small ILP that
 * matches only the freed nodes with classes clear of the kept struts (every conflict row
 * among those candidates, and the cutting-plane rows the kept struts do not already meet).
 * When the freed nodes cannot be matched, the kept struts next to them (one graph edge
 * away) are freed too, up to three times. Returns 1 with out filled when the result meets
 * every row of m. */
static int repair_once(ctx *c, const model *m, double *out, const unsigned char *taken,
                       double budget, int *free_nodes, tg_ilp_outcome *why)
{
    int nc = m->ncls, ok = 0;
    unsigned char *cand = xcalloc((size_t)nc, 1);
    int *cols = malloc(sizeof(int) * (size_t)(nc ? nc : 1));
    double *vals = malloc(sizeof(double) * (size_t)(nc ? nc : 1)),
           *y = xcalloc((size_t)nc, sizeof(double));
    tg_ilp sub;
    memset(&sub, 0, sizeof sub);
    *why = TG_ILP_NO_ANSWER;
    *free_nodes = 0;
    if (!cand || !cols || !vals || !y || tg_ilp_init(&sub, nc, NULL)) goto done;
    for (int k = 0; k < nc; k++) {
        int good = !m->ilp.fixed_zero[k] && out[k] < 0.5;
        for (int q = m->mstart[k]; q < m->mstart[k + 1] && good; q++)
            good = !taken[c->ea[m->members[q]]] && !taken[c->eb[m->members[q]]];
        for (int q = m->cstart ? m->cstart[k] : 0; good && m->cstart && q < m->cstart[k + 1]; q++)
            good = out[m->cadj[q]] < 0.5;
        cand[k] = (unsigned char)good;
        sub.obj[k] = m->ilp.obj[k];
        sub.fixed_zero[k] = !good;
    }
    for (int r = 0; r < m->ilp.n_rows; r++) {
        const tg_ilp *p = &m->ilp;
        int len = 0;
        double have = 0;
        for (int q = p->row_start[r]; q < p->row_start[r + 1]; q++) {
            have += p->val[q] * out[p->col[q]];
            if (cand[p->col[q]]) {
                cols[len] = p->col[q];
                vals[len++] = p->val[q];
            }
        }
        if (r < c->n) { /* Eq. 2 of a node */
            if (taken[r]) continue;
            (*free_nodes)++;
        } else if (!(p->lo[r] == 1 && isinf(p->hi[r])) || have >= 1) {
            continue; /* a conflict row (handled below) or a plane the kept struts meet */
        }
        if (tg_ilp_add_row(&sub, len, cols, vals, 1, r < c->n ? 1 : INFINITY, NULL)) goto done;
    }
    int npairs = 0;
    for (int k = 0; k < m->ncp; k++)
        npairs += cand[m->cpa[k]] && cand[m->cpb[k]];
    if (npairs > 10 * TG_CONNECT_EAGER_CONFLICTS) {
        /* too big to be a quick repair (measured: 40 s for 504 seeds, 5e5 pairs) */
        progress(c, "ilp", "repair: %d conflict pairs among the candidates, too many", npairs);
        goto done;
    }
    for (int k = 0; k < m->ncp; k++)
        if (cand[m->cpa[k]] && cand[m->cpb[k]]) {
            int cc[2] = {m->cpa[k], m->cpb[k]};
            double vv[2] = {1, 1};
            if (tg_ilp_add_row(&sub, 2, cc, vv, -INFINITY, 1, NULL)) goto done;
        }
    if (*free_nodes > 0) {
        tg_ilp_params par = {0};
        par.time_limit = budget;
        par.interrupt = c->o->interrupt;
        tg_ilp_result r;
        if (tg_ilp_solve(&sub, c->o->solver, &par, &r, y, NULL)) goto done;
        *why = r.outcome;
        if (!r.has_solution) goto done;
        for (int k = 0; k < nc; k++)
            if (y[k] > 0.5) out[k] = 1;
    }
    ok = model_feasible(m, out);
done:
    free(cand), free(cols), free(vals), free(y);
    tg_ilp_free(&sub);
    return ok;
}

static int repair_ilp(ctx *c, const model *m, const double *x, double *out, double budget)
{
    int nc = m->ncls, ok = 0;
    double t_end = tg_now() + budget;
    scored *ord = malloc(sizeof *ord * (size_t)(nc ? nc : 1));
    unsigned char *taken = xcalloc((size_t)c->n, 1);
    int *strut_of = malloc(sizeof(int) * (size_t)c->n);
    double *kept = xcalloc((size_t)nc, sizeof(double));
    if (!ord || !taken || !strut_of || !kept) goto done;
    int no = 0;
    for (int k = 0; k < nc; k++)
        if (x[k] > 0.5) {
            ord[no].obj = m->ilp.obj[k];
            ord[no++].k = k;
        }
    qsort(ord, (size_t)no, sizeof *ord, cmp_scored);
    for (int i = 0; i < c->n; i++)
        strut_of[i] = -1;
    for (int t = 0; t < no; t++) {
        int k = ord[t].k, clash = 0;
        for (int q = m->cstart ? m->cstart[k] : 0; m->cstart && q < m->cstart[k + 1] && !clash; q++)
            clash = kept[m->cadj[q]] > 0.5;
        if (clash) continue;
        kept[k] = 1;
        for (int q = m->mstart[k]; q < m->mstart[k + 1]; q++) {
            int e = m->members[q];
            taken[c->ea[e]] = taken[c->eb[e]] = 1;
            strut_of[c->ea[e]] = strut_of[c->eb[e]] = k;
        }
    }
    for (int widen = 0; widen < 4 && !ok; widen++) {
        double left = t_end - tg_now();
        if (left <= 0) break;
        memcpy(out, kept, sizeof(double) * (size_t)nc);
        int nf;
        tg_ilp_outcome why;
        ok = repair_once(c, m, out, taken, left, &nf, &why);
        progress(c, "ilp", "repair %d: %d seeds re-matched: %s", widen + 1, nf,
                 ok ? "a valid solution" : tg_ilp_outcome_name(why));
        if (ok || why != TG_ILP_INFEASIBLE) break;
        /* free, for every free node, the kept strut at its nearest taken neighbour */
        unsigned char *drop = xcalloc((size_t)nc, 1);
        double *near = malloc(sizeof(double) * (size_t)c->n);
        int *nb = malloc(sizeof(int) * (size_t)c->n);
        if (!drop || !near || !nb) {
            free(drop), free(near), free(nb);
            break;
        }
        for (int i = 0; i < c->n; i++)
            near[i] = INFINITY, nb[i] = -1;
        for (int e = 0; e < c->E; e++) {
            int a = c->ea[e], b = c->eb[e];
            if (taken[a] == taken[b]) continue;
            int f = taken[a] ? b : a, t = taken[a] ? a : b;
            if (c->len[e] < near[f]) near[f] = c->len[e], nb[f] = t;
        }
        for (int i = 0; i < c->n; i++)
            if (nb[i] >= 0 && strut_of[nb[i]] >= 0) drop[strut_of[nb[i]]] = 1;
        free(near), free(nb);
        for (int k = 0; k < nc; k++)
            if (drop[k]) {
                kept[k] = 0;
                for (int q = m->mstart[k]; q < m->mstart[k + 1]; q++) {
                    int e = m->members[q];
                    taken[c->ea[e]] = taken[c->eb[e]] = 0;
                    strut_of[c->ea[e]] = strut_of[c->eb[e]] = -1;
                }
            }
        free(drop);
    }
done:
    free(ord), free(taken), free(strut_of), free(kept);
    return ok;
}

/* Struts of solution x as 0/1 per edge. */
static void edges_of(const ctx *c, const model *m, const double *x, unsigned char *strut)
{
    for (int e = 0; e < c->E; e++)
        strut[e] = x[m->cls[e]] > 0.5;
}

/* The pruned edges (indices into c->oa/ob, *n of them, shortest first) that bring every
 * node to TG_MIN_NODE_DEGREE candidate edges where the kept ones leave it short: a
 * node at a thin tip sees few seeds without leaving the mesh (CGAL's ChineseDragon at 30
 * seeds: a node with 3, and form-finding cannot start: it needs 4 members at every node).
 * They become cables, never struts: the ILP does not see them. Counted and said
 * (res->outside_cables, outside_nodes). */
static tg_status outside_cables(ctx *c, int **out, int *n)
{
    *out = NULL;
    *n = 0;
    if (!c->nout) return TG_OK;
    int *deg = xcalloc((size_t)c->n, sizeof(int));
    int *ord = malloc(sizeof(int) * (size_t)c->nout);
    scored *by = malloc(sizeof *by * (size_t)c->nout);
    if (!deg || !ord || !by) {
        free(deg), free(ord), free(by);
        return nomem(c);
    }
    for (int e = 0; e < c->E; e++)
        deg[c->ea[e]]++, deg[c->eb[e]]++;
    int short_nodes = 0, first = -1;
    for (int i = 0; i < c->n; i++)
        if (deg[i] < TG_MIN_NODE_DEGREE) {
            if (first < 0) first = i;
            short_nodes++;
        }
    if (!short_nodes) {
        free(deg), free(ord), free(by);
        return TG_OK;
    }
    /* shortest first, ties by index: the same cables on every machine */
    for (int q = 0; q < c->nout; q++)
        by[q] = (scored){-dist3(c->p + 3 * c->oa[q], c->p + 3 * c->ob[q]), q};
    qsort(by, (size_t)c->nout, sizeof *by, cmp_scored);
    int k = 0;
    for (int t = 0; t < c->nout; t++) {
        int q = by[t].k, a = c->oa[q], b = c->ob[q];
        if (deg[a] >= TG_MIN_NODE_DEGREE && deg[b] >= TG_MIN_NODE_DEGREE) continue;
        deg[a]++, deg[b]++;
        ord[k++] = q;
    }
    int still = 0;
    for (int i = 0; i < c->n; i++)
        still += deg[i] < TG_MIN_NODE_DEGREE;
    c->res->outside_cables = k;
    c->res->outside_nodes = short_nodes;
    note(c->res,
         "%d node(s) (e.g. node %d) had fewer than %d candidate edges inside the mesh: %d "
         "cable(s) that leave the mesh were admitted (the shortest; never struts)%s.",
         short_nodes, first, TG_MIN_NODE_DEGREE, k,
         still ? ", not enough for every node (a larger --hops gives more)" : "");
    free(deg), free(by);
    *out = ord;
    *n = k;
    return TG_OK;
}

/* Sample planes; append up to `want` violated ones to c->planes. Returns the number of
 * violated planes in the sample (or -1 on allocation failure). */
static int separate(ctx *c, const unsigned char *strut, int want, double *proj)
{
    /* the struts' ends, listed once: the sample's inner loop visits the struts only, not
     * every candidate edge (the planes are a tenth of arch30's connect time) */
    int ns = 0;
    for (int e = 0; e < c->E; e++)
        ns += strut[e] != 0;
    int *sa = malloc(sizeof(int) * (size_t)(2 * ns + 1)), *sb = sa + ns;
    if (!sa) return -1;
    for (int e = 0, q = 0; e < c->E; e++)
        if (strut[e]) sa[q] = c->ea[e], sb[q++] = c->eb[e];
    int violated = 0;
    for (int k = 0; k < c->o->plane_samples;) {
        plane pl;
        if (!random_plane(&c->rng, c->p, c->n, pl.n, &pl.off, proj)) continue;
        k++;
        int hit = 0;
        for (int q = 0; q < ns && !hit; q++)
            hit = crosses(proj, pl.off, sa[q], sb[q]);
        if (hit) continue;
        violated++;
        if (want-- <= 0) continue;
        if (push_plane(c, &pl)) {
            free(sa);
            return -1;
        }
    }
    free(sa);
    return violated;
}

/* ---- separation on the LP relaxation ------------------------------------------------- */

static int uf_find(int *up, int a)
{
    while (up[a] != a)
        a = up[a] = up[up[a]];
    return a;
}

typedef struct cand_plane {
    plane pl;
    double viol;
} cand_plane;

static int cmp_cand(const void *x, const void *y)
{
    double a = ((const cand_plane *)x)->viol, b = ((const cand_plane *)y)->viol;
    return a > b ? -1 : a < b;
}

/* Row sum_k c_k v_k >= 1 over the classes with an edge leaving the seed set {i : in[i]}
 * (c_k: how many of its edges leave). For an odd set this is Edmonds' blossom inequality:
 * a perfect matching (Eq. 2) matches an odd set's seeds outside it at least once. */
static tg_status add_blossom(ctx *c, model *m, const unsigned char *in, int *cols, double *vals,
                             int *at)
{
    int len = 0;
    for (int e = 0; e < c->E; e++) {
        int k = m->cls[e];
        if (m->ilp.fixed_zero[k] || in[c->ea[e]] == in[c->eb[e]]) continue;
        if (at[k] < 0) {
            at[k] = len;
            cols[len] = k;
            vals[len++] = 0;
        }
        vals[at[k]] += 1;
    }
    for (int q = 0; q < len; q++)
        at[cols[q]] = -1;
    return tg_ilp_add_row(&m->ilp, len, cols, vals, 1, INFINITY, c->err);
}

/* Before the first ILP solve: solve the LP relaxation and add what its optimum violates,
 * until it violates nothing found (or TG_CONNECT_LP_ROUNDS rounds, or the budget runs out):
 *  - cutting planes (constraint (1)) from a sample of random planes, the most violated
 *    first, with the parity right-hand side of model_add_plane (a plane with an odd side
 *    gives a blossom inequality, valid for every perfect matching);
 *  - blossom inequalities of the odd components of the fractional support (a component S
 *    of the edges with 0 < x < 1 has x(delta(S)) = 0: its nodes are matched among
 *    themselves, impossible for odd |S|);
 *  - conflict rows (constraint (3)) of lazily handled pairs the point violates.
 * Every row is valid for every admissible matching, so the ILP's optimum is unchanged; the
 * branch-and-bound starts from a relaxation close to integral instead of re-solving the
 * whole ILP for each round of planes (measured: arch56 went from 30 s (time limit) to
 * seconds). Returns the LP rounds done in *rounds. */
static tg_status lp_separate(ctx *c, model *m, double *proj, double deadline, int *rounds)
{
    *rounds = 0;
    int nc = m->ncls;
    double *x = xcalloc((size_t)nc, sizeof(double));
    double *xe = xcalloc((size_t)c->E, sizeof(double));
    int *up = xcalloc((size_t)c->n, sizeof(int));
    int *cnt = xcalloc((size_t)c->n, sizeof(int));
    unsigned char *in = xcalloc((size_t)c->n, 1);
    int *cols = xcalloc((size_t)c->E, sizeof(int));
    double *vals = xcalloc((size_t)c->E, sizeof(double));
    int *at = xcalloc((size_t)nc, sizeof(int));
    int *sup = xcalloc((size_t)c->E + 1, sizeof(int));
    int want = 2 * c->o->planes_per_round;
    cand_plane *cp = xcalloc((size_t)(c->o->plane_samples), sizeof(cand_plane));
    tg_status st = TG_OK;
    if (!x || !xe || !up || !cnt || !in || !cols || !vals || !at || !sup || !cp) {
        st = nomem(c);
        goto out;
    }
    for (int k = 0; k < nc; k++)
        at[k] = -1;
    for (int round = 0; round < TG_CONNECT_LP_ROUNDS && !st; round++) {
        double left = deadline - tg_now();
        if (left <= 0 || interrupted(c)) break;
        tg_ilp_params par = {0};
        par.time_limit = left;
        par.interrupt = c->o->interrupt;
        tg_ilp_relaxation r;
        if ((st = tg_ilp_relax(&m->ilp, &par, &r, x, c->err))) break;
        if (r.outcome != TG_ILP_OPTIMAL) break; /* infeasible or a limit: the ILP says */
        ++*rounds;
        int added = 0;
        /* the support (x > 0) in edge order: the plane sample's sums visit it only, in the
         * order (and with the early stop) of a pass over every edge */
        int nsup = 0;
        for (int e = 0; e < c->E; e++) {
            xe[e] = x[m->cls[e]];
            if (xe[e] > 0) sup[nsup++] = e;
        }
        /* conflict rows */
        for (int k = 0; k < m->ncp && !st; k++) {
            if (m->cp_in[k] || !(x[m->cpa[k]] + x[m->cpb[k]] > 1 + TG_TOL_LP_CUT)) continue;
            int cc[2] = {m->cpa[k], m->cpb[k]};
            double vv[2] = {1, 1};
            st = tg_ilp_add_row(&m->ilp, 2, cc, vv, -INFINITY, 1, c->err);
            m->cp_in[k] = 1;
            added++;
        }
        /* blossoms of the fractional support */
        for (int i = 0; i < c->n; i++) {
            up[i] = i;
            cnt[i] = 0;
        }
        for (int e = 0; e < c->E; e++)
            if (xe[e] > TG_TOL_LP_CUT && xe[e] < 1 - TG_TOL_LP_CUT)
                up[uf_find(up, c->ea[e])] = uf_find(up, c->eb[e]);
        for (int i = 0; i < c->n; i++)
            cnt[uf_find(up, i)]++;
        for (int root = 0; root < c->n && !st; root++) {
            if (uf_find(up, root) != root || cnt[root] % 2 == 0 || cnt[root] < 3) continue;
            for (int i = 0; i < c->n; i++)
                in[i] = uf_find(up, i) == root;
            double cross = 0;
            for (int e = 0; e < c->E; e++)
                if (in[c->ea[e]] != in[c->eb[e]]) cross += xe[e];
            if (cross > 1 - TG_TOL_LP_CUT) continue;
            st = add_blossom(c, m, in, cols, vals, at);
            added++;
        }
        /* planes */
        int ncand = 0;
        for (int k = 0; k < c->o->plane_samples && !c->o->no_planes;) {
            plane pl;
            if (!random_plane(&c->rng, c->p, c->n, pl.n, &pl.off, proj)) continue;
            k++;
            double rhs = plane_rhs(proj, c->n, pl.off), sum = 0;
            for (int q = 0; q < nsup && sum < rhs; q++) {
                int e = sup[q];
                if (crosses(proj, pl.off, c->ea[e], c->eb[e])) sum += xe[e];
            }
            if (sum < rhs - TG_TOL_LP_CUT) cp[ncand++] = (cand_plane){pl, rhs - sum};
        }
        qsort(cp, (size_t)ncand, sizeof *cp, cmp_cand);
        for (int q = 0; q < ncand && q < want && !st; q++) {
            if (push_plane(c, &cp[q].pl)) {
                st = nomem(c);
                break;
            }
            int empty = 0;
            st = model_add_plane(c, m, &cp[q].pl, proj, &empty);
            added++;
        }
        if (!st)
            progress(c, "ilp", "LP round %d: bound %.6g, %d rows added (%d planes so far), %.2f s",
                     *rounds, r.objective, added, c->nplanes, r.seconds);
        if (!added) break;
    }
out:
    free(x), free(xe), free(up), free(cnt), free(in), free(cols), free(vals), free(at), free(sup);
    free(cp);
    return st;
}

static tg_status solve_model(ctx *c, model *m, double limit, int nodes, const double *inc,
                             tg_ilp_result *r, double *x)
{
    tg_ilp_params par = {0};
    par.time_limit = limit;
    par.node_limit = nodes;
    par.incumbent = inc;
    par.interrupt = c->o->interrupt;
    return tg_ilp_solve(&m->ilp, c->o->solver, &par, r, x, c->err);
}

/* The cutting planes make the model infeasible: find one plane that does so alone (beside
 * the matching, hull and distance rows), first by counting (fewer admissible crossing edges
 * than the row asks), then by a small ILP per plane within the budget. *k = -1 when no
 * single plane is to blame (a combination is). *count = its admissible crossing edges. */
static tg_status plane_culprit(ctx *c, double *proj, double budget, int *k, int *count)
{
    *k = -1;
    *count = 0;
    double until = tg_now() + budget;
    for (int pass = 0; pass < 2 && *k < 0; pass++)
        for (int q = 0; q < c->nplanes && *k < 0; q++) {
            const plane *pl = &c->planes[q];
            project(c, pl, proj);
            int cross = 0;
            for (int e = 0; e < c->E; e++)
                cross +=
                    !(c->hull[e] && !c->o->no_hull) && crosses(proj, pl->off, c->ea[e], c->eb[e]);
            if (pass == 0) {
                if (cross < plane_rhs(proj, c->n, pl->off)) *k = q, *count = cross;
                continue;
            }
            if (tg_now() > until) return TG_OK;
            model m;
            tg_status st = model_build(c, !c->o->no_hull, 1, 0, 1, &m);
            int empty = 0;
            if (!st) st = model_add_plane(c, &m, pl, proj, &empty);
            double *x = st ? NULL : xcalloc((size_t)m.ncls, sizeof(double));
            tg_ilp_result r;
            if (!st && !x) st = nomem(c);
            if (!st) st = solve_model(c, &m, fmax(0.1, until - tg_now()), 0, NULL, &r, x);
            free(x);
            model_free(&m);
            if (st) return st;
            if (r.outcome == TG_ILP_INFEASIBLE) *k = q, *count = cross;
        }
    return TG_OK;
}

/* A structure whose candidate graph falls apart cannot be rigid (each piece moves on its
 * own), whatever the struts: say so before the ILP. The usual cause is a mesh of several
 * separate parts (mesh paths never join them) or a point cloud with isolated clusters.
 * Returns the number of pieces, *a and *b one seed in each of two of them. */
static int graph_pieces(const ctx *c, int *up, int *a, int *b)
{
    for (int i = 0; i < c->n; i++)
        up[i] = i;
    int pieces = c->n;
    for (int e = 0; e < c->E; e++) {
        int x = uf_find(up, c->ea[e]), y = uf_find(up, c->eb[e]);
        if (x != y) up[x] = y, pieces--;
    }
    *a = 0;
    *b = -1;
    for (int i = 1; i < c->n && *b < 0; i++)
        if (uf_find(up, i) != uf_find(up, 0)) *b = i;
    return pieces;
}

/* The closest two seeds (a < b) and their distance; brute force, as the diagnosis runs only
 * after an infeasible ILP (a few hundred seeds take microseconds, 26000 about a second). */
static double closest_seeds(const ctx *c, int *a, int *b)
{
    double best = INFINITY;
    *a = *b = -1;
    for (int i = 0; i < c->n; i++)
        for (int j = i + 1; j < c->n; j++) {
            const double *p = c->p + 3 * i, *q = c->p + 3 * j;
            double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                        (p[2] - q[2]) * (p[2] - q[2]);
            if (d2 < best) best = d2, *a = i, *b = j;
        }
    return sqrt(best);
}

/* Which constraint makes the ILP infeasible: build the model stage by stage. */
static tg_status diagnose(ctx *c, double *proj)
{
    tg_connect_result *res = c->res;
    /* nodes without any edge, and odd components, make the matching alone impossible */
    int *deg = xcalloc((size_t)c->n, sizeof(int));
    if (!deg) return nomem(c);
    for (int e = 0; e < c->E; e++)
        deg[c->ea[e]]++, deg[c->eb[e]]++;
    for (int i = 0; i < c->n; i++)
        if (deg[i] == 0) {
            res->infeasible_stage = 0;
            snprintf(res->why, sizeof res->why,
                     "Eq. 2 (the matching) alone is infeasible: seed %d (%g, %g, %g) has no edge "
                     "left after pruning; try a larger %s",
                     i, c->p[3 * i], c->p[3 * i + 1], c->p[3 * i + 2],
                     c->o->cloud ? "--knn" : "--hops");
            free(deg);
            return TG_OK;
        }
    free(deg);
    res->infeasible_stage = -1;
    static const char *stage[] = {"Eq. 2 (the matching) alone",
                                  "the matching plus 'no strut on a convex-hull edge'",
                                  "plus the minimal strut-to-strut distance",
                                  "plus the symmetry classes", "plus the cutting planes"};
    double budget = fmax(2.0, fmin(10.0, c->o->time_limit / 3));
    for (int s = 0; s < 5; s++) {
        if (s == 3 && !c->sigma) continue;
        if (s == 4 && c->nplanes == 0) continue;
        model m;
        tg_status st = model_build(c, s >= 1 && !c->o->no_hull, s >= 2, s >= 3, 1, &m);
        int empty = 0;
        for (int k = 0; s == 4 && !st && k < c->nplanes; k++) {
            int e1 = 0;
            st = model_add_plane(c, &m, &c->planes[k], proj, &e1);
            empty |= e1;
        }
        double *x = xcalloc((size_t)m.ncls, sizeof(double));
        tg_ilp_result r;
        if (!st && !x) st = nomem(c);
        if (!st) st = solve_model(c, &m, budget, 0, NULL, &r, x);
        free(x);
        model_free(&m);
        if (st) return st;
        if (r.outcome == TG_ILP_INFEASIBLE) {
            const char *hint = c->o->cloud ? "--knn" : "--hops";
            res->infeasible_stage = s;
            int q = -1, cross = 0;
            if (s == 4 && (st = plane_culprit(c, proj, budget, &q, &cross))) return st;
            if (q >= 0) {
                /* name the smaller side: where the shape is too thin or curved for struts */
                const plane *pl = &c->planes[q];
                project(c, pl, proj);
                int above = 0;
                for (int i = 0; i < c->n; i++)
                    above += proj[i] > pl->off;
                int up = above <= c->n - above, cnt = 0, len = 0;
                double ctr[3] = {0, 0, 0};
                char list[160] = "";
                for (int i = 0; i < c->n; i++) {
                    if ((proj[i] > pl->off) != up) continue;
                    for (int d = 0; d < 3; d++)
                        ctr[d] += c->p[3 * i + d];
                    if (cnt < 8 && len < (int)sizeof list - 16)
                        len += snprintf(list + len, sizeof list - (size_t)len, "%s%d",
                                        cnt ? ", " : "", i);
                    cnt++;
                }
                if (cnt > 8) snprintf(list + len, sizeof list - (size_t)len, ", ...");
                for (int d = 0; d < 3; d++)
                    ctr[d] /= cnt ? cnt : 1;
                snprintf(res->why, sizeof res->why,
                         "%s is feasible, %s makes it infeasible: the %d seeds around (%.4g, "
                         "%.4g, %.4g) (seeds %s) cannot be tied to the rest: a plane separates "
                         "them that every strut-bearing solution must cross %s, and %d admissible "
                         "edge%s cross%s it (struts must stay inside the mesh, so a thin or "
                         "curved part with few seeds is the usual cause); try more seeds "
                         "(--seeds), other seeds, or a larger %s",
                         stage[s - (!c->sigma ? 2 : 1)], stage[s], cnt, ctr[0], ctr[1], ctr[2],
                         list, plane_rhs(proj, c->n, pl->off) == 2 ? "twice" : "once", cross,
                         cross == 1 ? "" : "s", cross == 1 ? "es" : "", hint);
                return TG_OK;
            }
            if (s == 2) {
                /* Two seeds closer than d: every seed ends a strut, so unless the two form
                 * one strut, their struts pass closer than d whatever the assignment (CGAL's
                 * blade.off at 30 seeds: seeds on both faces of its thin edge 0.19 apart,
                 * d = 1.3). Name them: the remedy is a smaller distance or fewer seeds. */
                int a, b;
                double dd = closest_seeds(c, &a, &b);
                if (a >= 0 && dd < res->conflict_distance) {
                    res->close_seed_a = a;
                    res->close_seed_b = b;
                    res->close_seed_distance = dd;
                    snprintf(res->why, sizeof res->why,
                             "%s is feasible, %s makes it infeasible: seeds %d (%.4g, %.4g, %.4g) "
                             "and %d are only %.4g apart, closer than the minimal strut distance "
                             "%.4g (%.3g of the diagonal), and every seed ends a strut, so unless "
                             "those two form one strut their struts pass closer than it (a thin "
                             "part with seeds on both sides); try a --min-strut-distance below "
                             "%.4g, fewer seeds (--seeds), or a larger %s",
                             stage[1], stage[2], a, c->p[3 * a], c->p[3 * a + 1], c->p[3 * a + 2],
                             b, dd, res->conflict_distance, res->conflict_distance / c->diag, dd,
                             hint);
                    return TG_OK;
                }
            }
            if (s == 1) {
                /* a seed all of whose edges are hull edges can end no strut: name it */
                int *ok = xcalloc((size_t)c->n, sizeof(int)), lone = -1, count = 0;
                if (!ok) return nomem(c);
                for (int e = 0; e < c->E; e++)
                    if (!c->hull[e]) ok[c->ea[e]] = ok[c->eb[e]] = 1;
                for (int i = 0; i < c->n; i++)
                    if (!ok[i]) {
                        if (lone < 0) lone = i;
                        count++;
                    }
                free(ok);
                if (lone >= 0) {
                    snprintf(res->why, sizeof res->why,
                             "%s is feasible, %s makes it infeasible: %d seed%s (e.g. seed %d at "
                             "(%.4g, %.4g, %.4g)) ha%s no edge inside the mesh other than hull "
                             "edges (a tip, or a flat face of the hull, whose seeds see only each "
                             "other): no strut can end there; try other seeds (--seeds) or a "
                             "larger %s",
                             stage[0], stage[1], count, count == 1 ? "" : "s", lone, c->p[3 * lone],
                             c->p[3 * lone + 1], c->p[3 * lone + 2], count == 1 ? "s" : "ve", hint);
                    return TG_OK;
                }
            }
            if (s == 0)
                snprintf(res->why, sizeof res->why,
                         "%s is infeasible: the pruned graph (%d edges) has no perfect matching; "
                         "try a larger %s",
                         stage[s], c->E, hint);
            else
                snprintf(res->why, sizeof res->why,
                         "%s is feasible, %s makes it infeasible%s; try %sa larger %s%s",
                         stage[s - (s == 4 && !c->sigma ? 2 : 1)], stage[s],
                         empty ? " (a plane splitting the seeds is crossed by no admissible edge)"
                         : s == 4
                             ? " (no single plane alone: several parts of the shape compete for "
                               "the few struts that can reach them inside the mesh)"
                             : "",
                         s == 4 ? "more seeds (--seeds), other seeds, or " : "", hint,
                         s == 2 ? ", other seeds, or a smaller --min-strut-distance (struts "
                                  "closer than it may touch: `tensegrity fab` reports tube "
                                  "clashes)"
                                : "");
            return TG_OK;
        }
    }
    snprintf(res->why, sizeof res->why,
             "the solver proved the full model infeasible but no stage alone is (within the "
             "diagnosis time budget); try a larger %s",
             c->o->cloud ? "--knn" : "--hops");
    return TG_OK;
}

/* The caller's warm planes (tg_connect_options.warm_planes) as rows, before any
 * separation: those that split the seeds (the others constrain nothing). *infeasible = 1
 * when one has no admissible edge across it. */
static tg_status warm_planes(ctx *c, model *m, double *proj, int *infeasible)
{
    for (int q = 0; q < c->o->n_warm_planes && !*infeasible; q++) {
        const double *w = c->o->warm_planes + 4 * q;
        plane pl = {{w[0], w[1], w[2]}, w[3]};
        if (!(isfinite(pl.n[0]) && isfinite(pl.n[1]) && isfinite(pl.n[2]) && isfinite(pl.off)))
            continue;
        project(c, &pl, proj);
        if (!splits(proj, c->n, pl.off)) continue;
        if (push_plane(c, &pl)) return nomem(c);
        c->res->planes_warm++;
        tg_status st = model_add_plane(c, m, &pl, proj, infeasible);
        if (st) return st;
    }
    if (c->res->planes_warm)
        progress(c, "ilp", "%d cutting planes from the previous solve", c->res->planes_warm);
    return TG_OK;
}

static tg_status strut_ilp(ctx *c)
{
    tg_connect_result *res = c->res;
    double t0 = tg_now(), deadline = t0 + c->o->time_limit;
    model m;
    /* constraint (3) eagerly while the pair count is moderate (fewer solver rounds), lazily
     * above TG_CONNECT_EAGER_CONFLICTS pairs (the rows would dominate the model) */
    tg_status st = model_build(c, !c->o->no_hull, 1, 1, c->nconf <= TG_CONNECT_EAGER_CONFLICTS, &m);
    if (st) {
        model_free(&m);
        return st;
    }
    res->sym_classes = m.ncls;
    res->backend = tg_ilp_backend(&m.ilp, c->o->solver);
    double *x = xcalloc((size_t)m.ncls, sizeof(double));
    double *best = xcalloc((size_t)m.ncls, sizeof(double));
    double *inc = xcalloc((size_t)m.ncls, sizeof(double));
    double *rep = xcalloc((size_t)m.ncls, sizeof(double));
    double *proj = xcalloc((size_t)c->n, sizeof(double));
    unsigned char *strut = xcalloc((size_t)c->E, 1);
    if (!x || !best || !inc || !rep || !proj || !strut) {
        st = nomem(c);
        goto out;
    }
    int have_best = 0;
    res->greedy_incumbent = greedy(c, &m, inc, NULL);
    progress(c, "ilp",
             "%d variables (edges%s), %d rows; hull edges %d, conflict "
             "pairs %d; greedy matching %s",
             m.ncls, c->sigma ? " merged by symmetry" : "", m.ilp.n_rows, res->hull_edges,
             res->conflict_pairs, res->greedy_incumbent ? "complete" : "incomplete");
    if (!res->greedy_incumbent) {
        /* complete the greedy matching by the fix-and-rematch repair (an ILP on the seeds it
         * left, with a tenth of the time): a first incumbent helps both solvers most on
         * the instances where they would otherwise stop with nothing */
        memcpy(rep, inc, sizeof(double) * (size_t)m.ncls);
        res->greedy_incumbent = repair_ilp(c, &m, rep, inc, fmax(0.5, 0.1 * c->o->time_limit));
    }
    const double *start = res->greedy_incumbent ? inc : NULL;
    if (start) {
        memcpy(best, inc, sizeof(double) * (size_t)m.ncls);
        have_best = 1;
        res->objective = model_objective(&m, best);
        res->ilp_outcome = TG_ILP_FEASIBLE;
        res->gap = NAN;
        res->bound = NAN;
    }
    int infeasible = 0, last_viol = -1, conflict_rounds = 0;
    if (!c->o->no_planes && (st = warm_planes(c, &m, proj, &infeasible))) goto out;
    if (!infeasible) {
        /* half of the budget at most for the relaxation rounds: the ILP needs the rest */
        int lp_rounds = 0;
        st = lp_separate(c, &m, proj, t0 + 0.5 * c->o->time_limit, &lp_rounds);
        if (st) goto out;
        res->lp_rounds = lp_rounds;
        if (start && !model_feasible(&m, start)) start = NULL;
    }
    while (!infeasible) {
        if (interrupted(c)) {
            st = tg_error_set(c->err, TG_ERR_INTERRUPTED, "connect: interrupted in the ILP");
            goto out;
        }
        double left = deadline - tg_now();
        if (left <= 0) {
            res->wall_guard_hit = 1;
            break;
        }
        int nodes_left = c->o->node_limit > 0 ? c->o->node_limit - res->nodes : 0;
        if (c->o->node_limit > 0 && nodes_left <= 0) {
            res->node_limit_hit = 1;
            break;
        }
        tg_ilp_result r;
        res->rounds++;
        st = solve_model(c, &m, left, nodes_left, start, &r, x);
        if (st) goto out;
        res->nodes += r.nodes;
        res->escalations += r.escalated;
        if (c->o->node_limit > 0 && res->nodes >= c->o->node_limit && r.outcome != TG_ILP_OPTIMAL &&
            r.outcome != TG_ILP_INFEASIBLE)
            res->node_limit_hit = 1;
        progress(c, "ilp", "round %d: %s, objective %.6g, gap %.3g, %.2f s, %d nodes, %d planes%s",
                 res->rounds, tg_ilp_outcome_name(r.outcome), r.objective, r.gap, r.seconds,
                 r.nodes, c->nplanes, r.escalated ? " (GLPK handed the solve on to Cbc)" : "");
        if (r.outcome == TG_ILP_INFEASIBLE) {
            infeasible = 1;
            break;
        }
        if (!r.has_solution) {
            /* a limit before any solution: keep what we have */
            res->wall_guard_hit = tg_now() >= deadline;
            if (!have_best) res->ilp_outcome = TG_ILP_NO_ANSWER;
            break;
        }
        /* after a lazy round that did not settle, up to 2e5 pairs (1e5+ pairs on dense 200-seed
         * inputs) every remaining pair goes in: one slower solve instead of many */
        int nc = add_violated_conflicts(
            c, &m, x, conflict_rounds >= 1 && m.ncp <= 10 * TG_CONNECT_EAGER_CONFLICTS);
        conflict_rounds += nc > 0;
        if (nc < 0) {
            st = nomem(c);
            goto out;
        }
        if (nc > 0) {
            /* the solution breaks constraint (3): add those rows and solve again; a greedy
             * repair of it may be a better incumbent than what we have */
            /* the repair may run past the deadline by a grace of min(5 s, max(1 s, 10 % of
             * the limit)): a matching a little late beats none */
            double left2 = deadline - tg_now(), tl = c->o->time_limit;
            double rb =
                left2 > 0 ? fmin(left2, fmax(1.0, 0.2 * tl)) : fmin(5.0, fmax(1.0, 0.1 * tl));
            if ((!have_best || !model_feasible(&m, best) || left2 <= 0) &&
                (greedy(c, &m, rep, x) || repair_ilp(c, &m, x, rep, rb))) {
                double ro = model_objective(&m, rep);
                if (!have_best || !model_feasible(&m, best) || ro > res->objective) {
                    memcpy(best, rep, sizeof(double) * (size_t)m.ncls);
                    have_best = 1;
                    res->objective = ro;
                    res->ilp_outcome = TG_ILP_FEASIBLE;
                    res->gap = isfinite(r.bound) ? fabs(r.bound - ro) / fmax(1, fabs(ro)) : NAN;
                    res->bound = r.bound;
                    res->repaired = 1;
                }
            }
            start = have_best && model_feasible(&m, best)              ? best
                    : res->greedy_incumbent && model_feasible(&m, inc) ? inc
                                                                       : NULL;
            continue;
        }
        memcpy(best, x, sizeof(double) * (size_t)m.ncls);
        have_best = 1;
        res->ilp_outcome = r.outcome;
        res->objective = model_objective(&m, x);
        res->bound = r.bound;
        res->gap = r.gap;
        if (c->o->no_planes) break;
        edges_of(c, &m, best, strut);
        int first = c->nplanes;
        int viol = separate(c, strut, c->o->planes_per_round, proj);
        if (viol < 0) {
            st = nomem(c);
            goto out;
        }
        last_viol = viol;
        if (viol == 0) {
            /* converged on this sample; a second, fresh sample must agree (thin slivers of
             * plane space are missed by one sample in a few runs out of a hundred) */
            viol = separate(c, strut, c->o->planes_per_round, proj);
            if (viol < 0) {
                st = nomem(c);
                goto out;
            }
            last_viol = viol;
            if (viol == 0) break;
        }
        int empty = 0;
        for (int k = first; k < c->nplanes && !st; k++) {
            int e1 = 0;
            st = model_add_plane(c, &m, &c->planes[k], proj, &e1);
            empty |= e1;
        }
        if (st) goto out;
        if (empty) {
            infeasible = 1;
            break;
        }
        /* the previous solution violates the new rows; the greedy one may still fit */
        start = res->greedy_incumbent && model_feasible(&m, inc) ? inc : NULL;
    }
    res->planes_used = c->nplanes;
    res->seconds_ilp = tg_now() - t0;
    if (infeasible) {
        res->feasible = 0;
        res->ilp_outcome = TG_ILP_INFEASIBLE;
        st = diagnose(c, proj);
        goto out;
    }
    if (!have_best) {
        res->feasible = 0;
        res->ilp_outcome = TG_ILP_NO_ANSWER; /* also when the last round's solution broke (3) */
        snprintf(res->why, sizeof res->why,
                 "the ILP found no solution within --ilp-time-limit %g s (and the greedy "
                 "matching was incomplete); raise the limit or try --ilp-solver %s%s",
                 c->o->time_limit, res->backend == TG_ILP_CBC ? "glpk" : "cbc",
                 c->n > TG_CONNECT_SCALE_SEEDS && !c->o->cloud
                     ? ", or decimate the mesh to fewer seeds first (--seeds N; the paper's "
                       "inputs have 14 to 240)"
                     : "");
        goto out;
    }
    res->feasible = 1;
    edges_of(c, &m, best, strut);
    if (!c->o->no_planes) {
        /* how well the kept solution meets the cutting planes: the last sample's count,
         * or a fresh sample when the loop stopped before sampling it */
        int viol = last_viol;
        if (viol < 0 || res->wall_guard_hit || !model_feasible(&m, best)) {
            viol = separate(c, strut, 0, proj);
            if (viol < 0) {
                st = nomem(c);
                goto out;
            }
        }
        res->planes_violated_final = viol;
        if (viol)
            note(c->res,
                 "the ILP stopped (%s) before every cutting plane was met: %d of %d "
                 "sampled planes are crossed by no strut.",
                 res->node_limit_hit ? "--ilp-node-limit" : "time limit", viol,
                 c->o->plane_samples);
    }
    /* the structure: struts first, then every other kept edge as a cable, then the cables
     * outside the mesh that nodes with too few edges inside it need (connect.h) */
    int ns = 0;
    for (int e = 0; e < c->E; e++)
        ns += strut[e];
    int *outside = NULL, nadd = 0;
    if ((st = outside_cables(c, &outside, &nadd))) goto out;
    st = tg_structure_alloc(&res->structure, c->n, ns, c->E - ns + nadd, c->err);
    if (st) {
        free(outside);
        goto out;
    }
    memcpy(res->structure.nodes, c->p, sizeof(double) * 3 * (size_t)c->n);
    int is = 0, ic = 0;
    for (int e = 0; e < c->E; e++) {
        tg_pair pr = {c->ea[e], c->eb[e]};
        if (strut[e]) {
            res->structure.struts[is++] = pr;
            res->struts_outside_cone += !(c->cone[e] > 0);
        } else
            res->structure.cables[ic++] = pr;
    }
    for (int q = 0; q < nadd; q++)
        res->structure.cables[ic++] = (tg_pair){c->oa[outside[q]], c->ob[outside[q]]};
    free(outside);
out:
    res->planes_used = c->nplanes;
    if (!st && c->nplanes > 0) {
        res->planes = malloc(sizeof(double) * 4 * (size_t)c->nplanes);
        if (!res->planes) st = nomem(c);
        for (int q = 0; res->planes && q < c->nplanes; q++) {
            memcpy(res->planes + 4 * q, c->planes[q].n, 3 * sizeof(double));
            res->planes[4 * q + 3] = c->planes[q].off;
        }
    }
    for (int k = 0; k < m.ncp; k++)
        res->conflict_rows += m.cp_in[k];
    if (!res->seconds_ilp) res->seconds_ilp = tg_now() - t0;
    free(x), free(best), free(inc), free(rep), free(proj), free(strut);
    model_free(&m);
    return st;
}

/* ---- entry --------------------------------------------------------------------------- */

static tg_status connect_once(const tg_mesh *in, const tg_connect_options *opt,
                              tg_connect_result *res, tg_error *err);

tg_status tg_connect(const tg_mesh *in, const tg_connect_options *opt, tg_connect_result *res,
                     tg_error *err)
{
    tg_status st = connect_once(in, opt, res, err);
    if (st || res->feasible || !res->hops_density_edges) return st;
    /* The density cap's graph admits no struts (a thin part lost its few long edges, or
     * its short edges cannot keep the strut distance): the graph at the hops asked for
     * decides. Not after a run out of time (stage -1): the larger graph needs more. */
    if (res->infeasible_stage < 0) return st;
    int from = res->hops_used;
    tg_connect_options full = *opt;
    full.max_edges_per_node = 0;
    tg_connect_result_free(res);
    st = connect_once(in, &full, res, err);
    if (!st)
        note(res, "the graph at %d hops (the density cap) admitted no struts: %d hops used.", from,
             opt->hops);
    return st;
}

static tg_status connect_once(const tg_mesh *in, const tg_connect_options *opt,
                              tg_connect_result *res, tg_error *err)
{
    memset(res, 0, sizeof *res);
    res->infeasible_stage = -1;
    res->close_seed_a = res->close_seed_b = -1;
    res->cone_bare_node = -1;
    tg_connect_options def;
    if (!opt) {
        tg_connect_options_default(&def);
        opt = &def;
    }
    if (opt->hops < 1 || opt->knn < 1 || opt->time_limit <= 0 || opt->plane_samples < 1 ||
        opt->planes_per_round < 1)
        return tg_error_set(err, TG_ERR_INVALID,
                            "connect: --hops, --knn, --ilp-time-limit must be positive");
    if (!(opt->cone_weight >= 0) || !isfinite(opt->cone_weight))
        return tg_error_set(err, TG_ERR_INVALID,
                            "connect: --cone-weight must be a finite number >= 0 (got %g)",
                            opt->cone_weight);
    res->cone_weight = opt->cone_weight;
    if (opt->symmetry.kind == TG_SYM_ROTATE && opt->symmetry.order < 2)
        return tg_error_set(err, TG_ERR_INVALID, "connect: rotate:z:K needs K >= 2");
    ctx c;
    memset(&c, 0, sizeof c);
    c.o = opt;
    c.res = res;
    c.err = err;
    c.dropped = -1;
    c.t0 = tg_now();
    tg_rng_seed(&c.rng, opt->seed);
    res->input_points = in->n_verts;
    tg_status st = TG_OK;
    tg_geom_tree *tree = NULL, *coll = NULL;
    if (in->n_verts < 4) {
        st = tg_error_set(err, TG_ERR_INVALID, "connect: %d seeds; at least 4 are needed",
                          in->n_verts);
        goto out;
    }
    c.nv = in->n_verts;
    c.v = malloc(sizeof(double) * 3 * (size_t)c.nv);
    if (!c.v) {
        st = nomem(&c);
        goto out;
    }
    memcpy(c.v, in->v, sizeof(double) * 3 * (size_t)c.nv);
    c.diag = tg_mesh_diagonal(in);
    if (!(c.diag > 0)) {
        st = tg_error_set(err, TG_ERR_INVALID, "connect: all seeds coincide");
        goto out;
    }
    {
        /* seeds on one plane (to the hull's own tolerance) make every edge a hull edge, or
         * leave a mesh no inside: no strut anywhere, said plainly rather than by the ILP */
        double thick[2];
        if ((st = seed_thickness(c.v, c.nv, thick, err))) goto out;
        int line = thick[1] <= TG_TOL_HULL_PLANE * c.diag;
        if (thick[0] <= TG_TOL_HULL_PLANE * c.diag) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "connect: the %d seeds lie on one %s (all within %.3g of it, "
                              "%.2g of the diagonal): a tensegrity needs seeds spread in three "
                              "dimensions (a flat mesh has no inside for struts)",
                              c.nv, line ? "line" : "plane", thick[line], thick[line] / c.diag);
            goto out;
        }
    }
    if (!opt->cloud) {
        if (in->n_tris == 0) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "connect: the input has no faces; give --cloud for a point cloud");
            goto out;
        }
        tg_mesh_report rep;
        if ((st = tg_mesh_check(in, &rep, err))) goto out;
        if (rep.open_edges || rep.nonmanifold_edges || rep.misoriented_edges) {
            st = tg_error_set(
                err, TG_ERR_INVALID,
                "connect: the mesh is %s: %d open (boundary) edges, %d non-manifold edges, %d "
                "inconsistently oriented edges (e.g. the edge between vertices %d and %d); the "
                "tensegrity must lie inside a closed, manifold, consistently oriented mesh (or "
                "use --cloud)",
                rep.open_edges          ? "open"
                : rep.nonmanifold_edges ? "non-manifold"
                                        : "misoriented",
                rep.open_edges, rep.nonmanifold_edges, rep.misoriented_edges, rep.example_edge[0],
                rep.example_edge[1]);
            goto out;
        }
        if (rep.nonmanifold_verts) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "connect: the mesh has %d non-manifold vertices (two surface sheets "
                              "meet at a point); the tensegrity must lie inside a closed, "
                              "manifold mesh (or use --cloud)",
                              rep.nonmanifold_verts);
            goto out;
        }
        c.nt = in->n_tris;
        c.tri = malloc(sizeof(int) * 3 * (size_t)c.nt);
        if (!c.tri) {
            st = nomem(&c);
            goto out;
        }
        memcpy(c.tri, in->tri, sizeof(int) * 3 * (size_t)c.nt);
        if ((st = tg_geom_tree_new(in->v, in->n_verts, in->tri, in->n_tris, &tree, err))) goto out;
    } else if (opt->collision) {
        if ((st = tg_geom_tree_new(opt->collision->v, opt->collision->n_verts, opt->collision->tri,
                                   opt->collision->n_tris, &coll, err))) {
            tg_error_prefix(err, "collision mesh");
            goto out;
        }
    }
    if ((st = fix_odd(&c, coll))) goto out;
    if ((st = build_graph(&c, tree, coll))) goto out;
    res->n_seeds = c.n;
    {
        tg_mesh sm = {c.n, c.p, 0, NULL};
        c.diag = tg_mesh_diagonal(&sm);
        for (int k = 0; k < 3; k++) {
            c.cen[k] = 0;
            for (int i = 0; i < c.n; i++)
                c.cen[k] += c.p[3 * i + k] / c.n;
        }
    }
    if ((st = symmetry_map(&c)) || (st = edge_data(&c)) || (st = conflicts(&c))) goto out;
    progress(&c, "constraints", "%d hull edges, %d conflicting pairs closer than %.3g%s",
             res->hull_edges, res->conflict_pairs, res->conflict_distance,
             res->distance_scaled ? " (scaled locally)" : "");
    {
        int *up = xcalloc((size_t)(c.n ? c.n : 1), sizeof(int)), a = 0, b = -1;
        if (!up) {
            st = nomem(&c);
            goto out;
        }
        int pieces = c.n > 1 ? graph_pieces(&c, up, &a, &b) : 1;
        free(up);
        if (pieces > 1) {
            res->feasible = 0;
            res->infeasible_stage = 5;
            res->ilp_outcome = TG_ILP_INFEASIBLE;
            snprintf(res->why, sizeof res->why,
                     "the candidate edges fall into %d separate pieces (e.g. seed %d at (%.4g, "
                     "%.4g, %.4g) and seed %d at (%.4g, %.4g, %.4g) are joined by no path): a "
                     "tensegrity is one connected structure; %s",
                     pieces, a, c.p[3 * a], c.p[3 * a + 1], c.p[3 * a + 2], b, c.p[3 * b],
                     c.p[3 * b + 1], c.p[3 * b + 2],
                     opt->cloud ? "try a larger --knn, or a collision mesh that lets edges "
                                  "through"
                                : "the mesh has separate parts: keep one, or give its vertices "
                                  "as a point cloud (--cloud, with --collision for the "
                                  "boundary) so that cables may join them");
            goto out;
        }
    }
    st = strut_ilp(&c);
out:
    tg_geom_tree_free(tree);
    tg_geom_tree_free(coll);
    free(c.v), free(c.tri), free(c.p), free(c.ea), free(c.eb), free(c.len), free(c.s), free(c.hull);
    free(c.oa), free(c.ob);
    free(c.cone);
    free(c.ca), free(c.cb), free(c.sigma), free(c.planes);
    if (st) tg_structure_free(&res->structure);
    return st;
}
