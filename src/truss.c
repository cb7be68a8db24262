/* truss.c: see truss.h. Paper Sec. 6.2, "Removing tension from a truss structure". */
#include "truss.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "connect.h"
#include "geom_cgal.h"
#include "stability.h"
#include "tg_json.h"
#include "tg_tol.h"
#include "util.h"

void tg_truss_options_default(tg_truss_options *o)
{
    memset(o, 0, sizeof *o);
    o->knn = TG_TRUSS_KNN;
    o->clearance = -1;
    o->seed = 1;
}

void tg_truss_result_free(tg_truss_result *r)
{
    if (!r) return;
    tg_simplify_result_free(&r->simplify);
    memset(r, 0, sizeof *r);
}

#define say(o, stage, ...) tg_say((o)->progress, (o)->progress_ctx, (stage), __VA_ARGS__)

static tg_pair ordered(int a, int b)
{
    return a < b ? (tg_pair){a, b} : (tg_pair){b, a};
}

static int cmp_pair(const void *x, const void *y)
{
    const tg_pair *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    return (p->b > q->b) - (p->b < q->b);
}

/* Sort and drop repeats; returns the new count. */
static int unique_pairs(tg_pair *p, int n)
{
    qsort(p, (size_t)n, sizeof *p, cmp_pair);
    int m = 0;
    for (int k = 0; k < n; k++)
        if (m == 0 || cmp_pair(&p[m - 1], &p[k])) p[m++] = p[k];
    return m;
}

/* Step 1 by nearest neighbours: the k closest nodes of every node. */
static tg_status knn_candidates(const tg_structure *s, int k, tg_pair **out, int *n_out,
                                tg_error *err)
{
    int n = s->n_nodes;
    if (k > n - 1) k = n - 1;
    int *nb = malloc(sizeof(int) * (size_t)n * (size_t)k);
    tg_pair *p = malloc(sizeof(tg_pair) * ((size_t)n * (size_t)k + (size_t)s->n_cables + 1));
    if (!nb || !p) {
        free(nb);
        free(p);
        return tg_error_set(err, TG_ERR_NOMEM, "truss: out of memory (%d x %d candidates)", n, k);
    }
    tg_status st = tg_knn(s->nodes, n, k, nb, err);
    int m = 0;
    for (int i = 0; st == TG_OK && i < n; i++)
        for (int a = 0; a < k; a++)
            p[m++] = ordered(i, nb[(size_t)i * k + a]);
    free(nb);
    if (st) {
        free(p);
        return st;
    }
    *out = p;
    *n_out = m;
    return TG_OK;
}

/* Step 1 by strut paths: breadth-first search of depth `hops` from every node over the
 * strut graph (CSR). Quadratic in the worst case (hops as large as the graph). */
static tg_status hop_candidates(const tg_structure *s, int hops, tg_pair **out, int *n_out,
                                tg_error *err)
{
    int n = s->n_nodes;
    int *start = calloc((size_t)n + 1, sizeof(int)),
        *adj = malloc(sizeof(int) * 2 * (size_t)s->n_struts + 1);
    int *depth = malloc(sizeof(int) * (size_t)n), *queue = malloc(sizeof(int) * (size_t)n);
    size_t cap = (size_t)s->n_cables + 64;
    int m = 0;
    tg_pair *p = malloc(sizeof(tg_pair) * cap);
    tg_status st = TG_OK;
    if (!start || !adj || !depth || !queue || !p) goto nomem;
    for (int k = 0; k < s->n_struts; k++) {
        start[s->struts[k].a + 1]++;
        start[s->struts[k].b + 1]++;
    }
    for (int i = 0; i < n; i++)
        start[i + 1] += start[i];
    {
        int *fill = malloc(sizeof(int) * (size_t)n);
        if (!fill) goto nomem;
        memcpy(fill, start, sizeof(int) * (size_t)n);
        for (int k = 0; k < s->n_struts; k++) {
            adj[fill[s->struts[k].a]++] = s->struts[k].b;
            adj[fill[s->struts[k].b]++] = s->struts[k].a;
        }
        free(fill);
    }
    for (int i = 0; i < n; i++)
        depth[i] = -1;
    for (int i = 0; i < n; i++) {
        int head = 0, tail = 0;
        queue[tail++] = i;
        depth[i] = 0;
        while (head < tail) {
            int u = queue[head++];
            if (u > i) { /* each pair once, from its lower end */
                if ((size_t)m == cap) {
                    cap *= 2;
                    tg_pair *q = realloc(p, sizeof(tg_pair) * cap);
                    if (!q) goto nomem;
                    p = q;
                }
                p[m++] = (tg_pair){i, u};
            }
            if (depth[u] == hops) continue;
            for (int e = start[u]; e < start[u + 1]; e++)
                if (depth[adj[e]] < 0) {
                    depth[adj[e]] = depth[u] + 1;
                    queue[tail++] = adj[e];
                }
        }
        for (int t = 0; t < tail; t++)
            depth[queue[t]] = -1;
    }
    /* room for the input's cables */
    {
        tg_pair *q = realloc(p, sizeof(tg_pair) * ((size_t)m + (size_t)s->n_cables + 1));
        if (!q) goto nomem;
        p = q;
    }
    *out = p;
    *n_out = m;
    p = NULL;
    goto done;
nomem:
    st = tg_error_set(err, TG_ERR_NOMEM, "truss: out of memory (strut-path candidates)");
done:
    free(start);
    free(adj);
    free(depth);
    free(queue);
    free(p);
    return st;
}

static int in_sorted(const tg_pair *sorted, int n, tg_pair e)
{
    return bsearch(&e, sorted, (size_t)n, sizeof e, cmp_pair) != NULL;
}

int tg_cable_too_close(const tg_structure *s, int n_struts, tg_pair e, double r, double min_len)
{
    const double *p = s->nodes + 3 * e.a, *q = s->nodes + 3 * e.b;
    double len = tg_segment_distance(p, p, q, q);
    if (len < r || len <= min_len) return 1;
    for (int k = 0; k < n_struts; k++) {
        tg_pair t = s->struts[k];
        if (tg_pair_shares_node(t, e)) continue;
        if (tg_segment_distance(p, q, s->nodes + 3 * t.a, s->nodes + 3 * t.b) < r) return 1;
    }
    for (int i = 0; i < s->n_nodes; i++) {
        if (i == e.a || i == e.b) continue;
        const double *x = s->nodes + 3 * i;
        if (tg_segment_distance(p, q, x, x) < r) return 1;
    }
    return 0;
}

tg_status tg_truss(const tg_structure *truss, const tg_truss_options *opt, tg_truss_result *res,
                   tg_error *err)
{
    memset(res, 0, sizeof *res);
    double t0 = tg_now();
    if (opt->knn < 0 || opt->hops < 0 || !(opt->clearance == opt->clearance))
        return tg_error_set(err, TG_ERR_INVALID,
                            "truss: --knn and --hops must be >= 0 and --clearance a number");
    if (truss->n_struts < 1 || truss->n_nodes < 2)
        return tg_error_set(err, TG_ERR_INVALID,
                            "truss: the input has no struts (a truss is its struts; %d nodes)",
                            truss->n_nodes);
    tg_validate_options vo = {1};
    tg_status st = tg_structure_validate(truss, &vo, err);
    if (st) return st;

    double diag = tg_structure_diagonal(truss);
    res->clearance = opt->clearance >= 0 ? opt->clearance : TG_TOL_TRUSS_CLEARANCE * diag;
    int knn = opt->knn ? opt->knn : TG_TRUSS_KNN;

    /* 1. candidates */
    tg_pair *cand = NULL, *struts = NULL, *given = NULL;
    int nc = 0;
    tg_geom_tree *coll = NULL;
    tg_structure full = {0};
    st = opt->hops > 0 ? hop_candidates(truss, opt->hops, &cand, &nc, err)
                       : knn_candidates(truss, knn, &cand, &nc, err);
    if (st) return st;
    for (int k = 0; k < truss->n_cables; k++)
        cand[nc++] = ordered(truss->cables[k].a, truss->cables[k].b);
    nc = unique_pairs(cand, nc);
    struts = malloc(sizeof(tg_pair) * (size_t)truss->n_struts);
    given = malloc(sizeof(tg_pair) * ((size_t)truss->n_cables + 1));
    if (!struts || !given) {
        st = tg_error_set(err, TG_ERR_NOMEM, "truss: out of memory");
        goto out;
    }
    for (int k = 0; k < truss->n_struts; k++)
        struts[k] = ordered(truss->struts[k].a, truss->struts[k].b);
    qsort(struts, (size_t)truss->n_struts, sizeof *struts, cmp_pair);
    for (int k = 0; k < truss->n_cables; k++)
        given[k] = ordered(truss->cables[k].a, truss->cables[k].b);
    qsort(given, (size_t)truss->n_cables, sizeof *given, cmp_pair);
    {
        int m = 0;
        for (int k = 0; k < nc; k++)
            if (!in_sorted(struts, truss->n_struts, cand[k])) cand[m++] = cand[k];
        nc = m;
    }
    res->candidates = nc;
    res->input_cables = truss->n_cables;

    /* 2. pruning; the input's own cables are the user's choice and are kept */
    if (opt->collision &&
        (st = tg_geom_tree_new(opt->collision->v, opt->collision->n_verts, opt->collision->tri,
                               opt->collision->n_tris, &coll, err))) {
        tg_error_prefix(err, "collision mesh");
        goto out;
    }
    {
        int m = 0;
        for (int k = 0; k < nc; k++) {
            int keep = in_sorted(given, truss->n_cables, cand[k]);
            if (!keep && tg_cable_too_close(truss, truss->n_struts, cand[k], res->clearance,
                                            TG_TOL_ZERO_LENGTH * diag)) {
                res->pruned_clearance++;
                continue;
            }
            if (!keep && coll) {
                int hit = 0;
                if ((st = tg_geom_segment_hits(coll, truss->nodes + 3 * cand[k].a,
                                               truss->nodes + 3 * cand[k].b, &hit, err)))
                    goto out;
                if (hit) {
                    res->pruned_collision++;
                    continue;
                }
            }
            cand[m++] = cand[k];
        }
        nc = m;
    }
    res->cables_tested = nc;
    res->seconds_candidates = tg_now() - t0;
    say(opt, "candidates",
        "%d candidate cables (%s %d), %d too close to a strut or node (clearance %.3g), %d "
        "through the collision mesh, %d kept",
        res->candidates, opt->hops > 0 ? "hops" : "knn", opt->hops > 0 ? opt->hops : knn,
        res->pruned_clearance, res->clearance, res->pruned_collision, nc);

    /* 3. the truss with every candidate: stable? (Sec. 5.2) */
    if ((st = tg_structure_alloc(&full, truss->n_nodes, truss->n_struts, nc, err))) goto out;
    memcpy(full.nodes, truss->nodes, sizeof(double) * 3 * (size_t)truss->n_nodes);
    memcpy(full.struts, truss->struts, sizeof(tg_pair) * (size_t)truss->n_struts);
    memcpy(full.cables, cand, sizeof(tg_pair) * (size_t)nc);
    memcpy(full.units, truss->units, sizeof full.units);
    if (truss->meta && !(full.meta = strdup(truss->meta))) {
        st = tg_error_set(err, TG_ERR_NOMEM, "truss: out of memory");
        goto out;
    }
    {
        double t1 = tg_now();
        tg_stability_options so = {0};
        so.seed = opt->seed;
        so.first_order_only = 1;
        so.lp_time_limit = opt->simplify.lp_time_limit;
        so.interrupt = opt->simplify.interrupt;
        tg_stability sr;
        if ((st = tg_stability_check(&full, &so, &sr, err))) goto out;
        res->stable = sr.rigid;
        res->flex_lp_value = sr.lp_value;
        if (!sr.rigid)
            snprintf(res->why, sizeof res->why,
                     "with all %d candidate cables the truss is still first-order flexible (LP "
                     "value %.3g): more candidates (a larger --knn or --hops, a smaller "
                     "--clearance) may hold it%s",
                     nc, sr.lp_value,
                     sr.first_order_unanswered ? "; no LP solver certified an answer" : "");
        tg_stability_free(&sr);
        res->seconds_check = tg_now() - t1;
        say(opt, "check", "with every candidate: %s (LP value %.3g)",
            res->stable ? "first-order rigid" : "flexible", res->flex_lp_value);
    }

    /* 4. simplification (Sec. 5.5) */
    if (res->stable) {
        tg_simplify_options so = opt->simplify;
        so.seed = opt->seed;
        so.verify_check_seed = 1;
        so.check_seed = opt->seed;
        if ((st = tg_simplify(&full, &so, &res->simplify, err))) goto out;
    }
out:
    res->seconds = tg_now() - t0;
    tg_geom_tree_free(coll);
    tg_structure_free(&full);
    free(cand);
    free(struts);
    free(given);
    return st;
}

char *tg_truss_meta_json(const tg_truss_result *r, const tg_truss_options *o)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddStringToObject(j, "candidates_by", o->hops > 0 ? "hops" : "knn");
    cJSON_AddNumberToObject(j, "knn", o->hops > 0 ? 0 : (o->knn ? o->knn : TG_TRUSS_KNN));
    cJSON_AddNumberToObject(j, "hops", o->hops);
    cJSON_AddNumberToObject(j, "clearance", r->clearance);
    cJSON_AddBoolToObject(j, "collision", o->collision != NULL);
    cJSON_AddNumberToObject(j, "seed", (double)o->seed);
    cJSON_AddNumberToObject(j, "candidates", r->candidates);
    cJSON_AddNumberToObject(j, "input_cables", r->input_cables);
    cJSON_AddNumberToObject(j, "pruned_clearance", r->pruned_clearance);
    cJSON_AddNumberToObject(j, "pruned_collision", r->pruned_collision);
    cJSON_AddNumberToObject(j, "cables_tested", r->cables_tested);
    cJSON_AddBoolToObject(j, "stable_with_all", r->stable);
    cJSON_AddNumberToObject(j, "flex_lp_value", r->flex_lp_value);
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    char *t = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return t;
}
