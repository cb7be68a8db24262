/* structure.c: see structure.h. The design-file format is documented in README.md. */
#include "structure.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tg_json.h"
#include "tg_tol.h"
#include "util.h"

/* Hard guard against counts whose arrays would overflow or exhaust memory. */
#define TG_MAX_ELEMENTS 50000000

tg_pair tg_structure_member(const tg_structure *s, int k)
{
    return k < s->n_struts ? s->struts[k] : s->cables[k - s->n_struts];
}

void tg_structure_free(tg_structure *s)
{
    if (!s) return;
    free(s->nodes);
    free(s->struts);
    free(s->cables);
    free(s->meta);
    memset(s, 0, sizeof *s);
}

tg_status tg_structure_alloc(tg_structure *s, int n_nodes, int n_struts, int n_cables,
                             tg_error *err)
{
    tg_structure_free(s);
    if (n_nodes < 0 || n_struts < 0 || n_cables < 0 || n_nodes > TG_MAX_ELEMENTS ||
        n_struts > TG_MAX_ELEMENTS || n_cables > TG_MAX_ELEMENTS)
        return tg_error_set(err, TG_ERR_NOMEM, "structure too large (%d nodes, %d members)",
                            n_nodes, n_struts + n_cables);
    s->nodes = calloc((size_t)n_nodes * 3 + 1, sizeof(double));
    s->struts = calloc((size_t)n_struts + 1, sizeof(tg_pair));
    s->cables = calloc((size_t)n_cables + 1, sizeof(tg_pair));
    if (!s->nodes || !s->struts || !s->cables) {
        tg_structure_free(s);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    s->n_nodes = n_nodes;
    s->n_struts = n_struts;
    s->n_cables = n_cables;
    return TG_OK;
}

tg_status tg_structure_copy(tg_structure *dst, const tg_structure *src, tg_error *err)
{
    tg_structure tmp = {0};
    tg_status st = tg_structure_alloc(&tmp, src->n_nodes, src->n_struts, src->n_cables, err);
    if (st) return st;
    memcpy(tmp.nodes, src->nodes, sizeof(double) * 3 * (size_t)src->n_nodes);
    memcpy(tmp.struts, src->struts, sizeof(tg_pair) * (size_t)src->n_struts);
    memcpy(tmp.cables, src->cables, sizeof(tg_pair) * (size_t)src->n_cables);
    memcpy(tmp.units, src->units, sizeof tmp.units);
    if (src->meta) {
        tmp.meta = strdup(src->meta);
        if (!tmp.meta) {
            tg_structure_free(&tmp);
            return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        }
    }
    if (dst != src) tg_structure_free(dst);
    *dst = tmp;
    return TG_OK;
}

double tg_cable_strain(const tg_structure *s, int q, const double *d)
{
    const double *pa = s->nodes + 3 * s->cables[q].a, *pb = s->nodes + 3 * s->cables[q].b;
    const double *da = d + 3 * s->cables[q].a, *db = d + 3 * s->cables[q].b;
    double u[3] = {pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]};
    double len = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    return len > 0
               ? (u[0] * (da[0] - db[0]) + u[1] * (da[1] - db[1]) + u[2] * (da[2] - db[2])) / len
               : 0;
}

void tg_node_displacement(int n, const double *p, const double *p0, double l0, double *delta,
                          double *Delta)
{
    double sum = 0, mx = 0;
    for (int i = 0; i < n; i++) {
        double dx = p[3 * i] - p0[3 * i], dy = p[3 * i + 1] - p0[3 * i + 1],
               dz = p[3 * i + 2] - p0[3 * i + 2];
        double a = sqrt(dx * dx + dy * dy + dz * dz);
        sum += a;
        if (a > mx) mx = a;
    }
    *delta = n > 0 ? sum / n / l0 : 0.0;
    *Delta = mx / l0;
}

double tg_structure_diagonal(const tg_structure *s)
{
    if (s->n_nodes == 0) return 0.0;
    double lo[3], hi[3];
    for (int c = 0; c < 3; c++)
        lo[c] = hi[c] = s->nodes[c];
    for (int i = 1; i < s->n_nodes; i++)
        for (int c = 0; c < 3; c++) {
            double v = s->nodes[3 * i + c];
            if (v < lo[c]) lo[c] = v;
            if (v > hi[c]) hi[c] = v;
        }
    return sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

void tg_structure_centroid(const tg_structure *s, double b[3])
{
    b[0] = b[1] = b[2] = 0.0;
    for (int i = 0; i < s->n_nodes; i++)
        for (int c = 0; c < 3; c++)
            b[c] += s->nodes[3 * i + c];
    if (s->n_nodes > 0)
        for (int c = 0; c < 3; c++)
            b[c] /= s->n_nodes;
}

int tg_structure_is_pure(const tg_structure *s)
{
    if (s->n_nodes == 0 || s->n_nodes != 2 * s->n_struts) return 0;
    char *seen = calloc((size_t)s->n_nodes, 1);
    if (!seen) return 0;
    int ok = 1;
    for (int k = 0; k < s->n_struts && ok; k++) {
        tg_pair p = s->struts[k];
        if (p.a < 0 || p.b < 0 || p.a >= s->n_nodes || p.b >= s->n_nodes || seen[p.a] ||
            seen[p.b] || p.a == p.b)
            ok = 0;
        else
            seen[p.a] = seen[p.b] = 1;
    }
    free(seen);
    return ok;
}

typedef struct keyed_pair {
    int lo, hi, member;
} keyed_pair;

static int cmp_keyed(const void *x, const void *y)
{
    const keyed_pair *a = x, *b = y;
    if (a->lo != b->lo) return a->lo < b->lo ? -1 : 1;
    if (a->hi != b->hi) return a->hi < b->hi ? -1 : 1;
    return a->member < b->member ? -1 : a->member > b->member;
}

static const char *member_kind(const tg_structure *s, int k)
{
    return k < s->n_struts ? "strut" : "cable";
}
static int member_local(const tg_structure *s, int k)
{
    return k < s->n_struts ? k : k - s->n_struts;
}

tg_status tg_structure_validate(const tg_structure *s, const tg_validate_options *opt,
                                tg_error *err)
{
    int allow_impure = opt && opt->allow_impure;
    if (s->n_nodes == 0) return tg_error_set(err, TG_ERR_INVALID, "the structure has no nodes");
    for (int i = 0; i < s->n_nodes; i++)
        for (int c = 0; c < 3; c++)
            if (!isfinite(s->nodes[3 * i + c]))
                return tg_error_set(err, TG_ERR_INVALID, "node %d: non-finite coordinate %c", i,
                                    "xyz"[c]);
    double l = tg_structure_diagonal(s);
    /* Finite coordinates can still span more than a double holds (+-1e308): every length
     * and the normalisation by l would then be inf or NaN. Said so here, rather than as a
     * "zero-length member" of length inf. */
    if (!isfinite(l))
        return tg_error_set(err, TG_ERR_INVALID,
                            "the node coordinates span too far: the bounding-box diagonal "
                            "overflows a double (coordinates up to about 1e150 are accepted)");
    int m = tg_structure_n_members(s);
    for (int k = 0; k < m; k++) {
        tg_pair p = tg_structure_member(s, k);
        const char *kind = member_kind(s, k);
        int id = member_local(s, k);
        if (p.a < 0 || p.b < 0 || p.a >= s->n_nodes || p.b >= s->n_nodes)
            return tg_error_set(err, TG_ERR_INVALID,
                                "%s %d: node index out of range in [%d, %d] (nodes are 0..%d)",
                                kind, id, p.a, p.b, s->n_nodes - 1);
        if (p.a == p.b)
            return tg_error_set(err, TG_ERR_INVALID, "%s %d: self-loop on node %d", kind, id, p.a);
        const double *x = s->nodes + 3 * p.a, *y = s->nodes + 3 * p.b;
        double d = sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                        (x[2] - y[2]) * (x[2] - y[2]));
        if (!(d > TG_TOL_ZERO_LENGTH * l) || l == 0.0)
            return tg_error_set(err, TG_ERR_INVALID,
                                "%s %d: zero-length member between nodes %d and %d (length %g)",
                                kind, id, p.a, p.b, d);
    }
    if (m > 0) {
        keyed_pair *kp = malloc(sizeof *kp * (size_t)m);
        if (!kp) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        for (int k = 0; k < m; k++) {
            tg_pair p = tg_structure_member(s, k);
            kp[k].lo = p.a < p.b ? p.a : p.b;
            kp[k].hi = p.a < p.b ? p.b : p.a;
            kp[k].member = k;
        }
        qsort(kp, (size_t)m, sizeof *kp, cmp_keyed);
        for (int k = 1; k < m; k++) {
            if (kp[k].lo == kp[k - 1].lo && kp[k].hi == kp[k - 1].hi) {
                int a = kp[k - 1].member, b = kp[k].member;
                tg_status st;
                if ((a < s->n_struts) != (b < s->n_struts) && allow_impure)
                    continue; /* a bar: strut and cable on one pair carry either sign */
                if ((a < s->n_struts) != (b < s->n_struts))
                    st = tg_error_set(err, TG_ERR_INVALID,
                                      "nodes [%d, %d] are both strut %d and cable %d", kp[k].lo,
                                      kp[k].hi, a, b - s->n_struts);
                else
                    st = tg_error_set(err, TG_ERR_INVALID,
                                      "the pair [%d, %d] appears twice: %s %d and %s %d", kp[k].lo,
                                      kp[k].hi, member_kind(s, a), member_local(s, a),
                                      member_kind(s, b), member_local(s, b));
                free(kp);
                return st;
            }
        }
        free(kp);
    }
    if (!allow_impure) {
        int *owner = malloc(sizeof(int) * (size_t)s->n_nodes);
        if (!owner) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        for (int i = 0; i < s->n_nodes; i++)
            owner[i] = -1;
        tg_status st = TG_OK;
        for (int k = 0; k < s->n_struts && !st; k++) {
            int ends[2] = {s->struts[k].a, s->struts[k].b};
            for (int e = 0; e < 2 && !st; e++) {
                if (owner[ends[e]] >= 0)
                    st = tg_error_set(err, TG_ERR_INVALID,
                                      "node %d is in two struts (%d and %d): a pure tensegrity "
                                      "has each node in exactly one strut (trusses: only "
                                      "`truss` and `check --allow-impure` take them)",
                                      ends[e], owner[ends[e]], k);
                owner[ends[e]] = k;
            }
        }
        for (int i = 0; i < s->n_nodes && !st; i++)
            if (owner[i] < 0)
                st = tg_error_set(err, TG_ERR_INVALID,
                                  "node %d is in no strut: a pure tensegrity has each node in "
                                  "exactly one strut%s (trusses: only `truss` and `check "
                                  "--allow-impure` take them)",
                                  i, s->n_nodes % 2 ? ", so it needs an even node count" : "");
        free(owner);
        if (st) return st;
    }
    return TG_OK;
}

/* ---- reading ---------------------------------------------------------------------- */

static tg_status read_pairs(const cJSON *arr, const char *key, const char *name, tg_pair **out,
                            int *count, tg_error *err)
{
    *out = NULL;
    *count = 0;
    if (!arr) return TG_OK;
    if (!cJSON_IsArray(arr))
        return tg_error_set(err, TG_ERR_INVALID, "%s: \"%s\" must be an array of [i, j] pairs",
                            name, key);
    int n = cJSON_GetArraySize(arr);
    if (n > TG_MAX_ELEMENTS)
        return tg_error_set(err, TG_ERR_INVALID, "%s: too many %s (%d)", name, key, n);
    tg_pair *p = malloc(sizeof *p * (size_t)(n + 1));
    if (!p) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    int k = 0;
    const cJSON *e;
    cJSON_ArrayForEach(e, arr)
    {
        if (!cJSON_IsArray(e) || cJSON_GetArraySize(e) != 2) {
            free(p);
            return tg_error_set(err, TG_ERR_INVALID, "%s: %s[%d] must be a pair [i, j]", name, key,
                                k);
        }
        int v[2];
        for (int c = 0; c < 2; c++) {
            const cJSON *x = cJSON_GetArrayItem(e, c);
            double d = cJSON_IsNumber(x) ? x->valuedouble : NAN;
            if (!cJSON_IsNumber(x) || !isfinite(d) || d != floor(d) || d < -2147483648.0 ||
                d > 2147483647.0) {
                free(p);
                return tg_error_set(err, TG_ERR_INVALID,
                                    "%s: %s[%d][%d] must be an integer node index", name, key, k,
                                    c);
            }
            v[c] = (int)d;
        }
        p[k].a = v[0];
        p[k].b = v[1];
        k++;
    }
    *out = p;
    *count = n;
    return TG_OK;
}

tg_status tg_structure_parse(tg_structure *s, const char *text, size_t len, const char *name,
                             const tg_validate_options *opt, tg_error *err)
{
    cJSON *root = NULL;
    tg_structure t = {0};
    tg_status st = tg_json_parse(text, len, name, &root, err);
    if (st) return st;
    if (!cJSON_IsObject(root)) {
        st = tg_error_set(err, TG_ERR_INVALID, "%s: the top level must be a JSON object", name);
        goto done;
    }
    const cJSON *fmt = cJSON_GetObjectItemCaseSensitive(root, "format");
    if (!cJSON_IsString(fmt) || strcmp(fmt->valuestring, "tensegrity-design") != 0) {
        st = tg_error_set(err, TG_ERR_INVALID,
                          "%s: \"format\" must be \"tensegrity-design\" (found %s)", name,
                          cJSON_IsString(fmt) ? fmt->valuestring
                          : fmt               ? "a non-string"
                                              : "none");
        goto done;
    }
    const cJSON *ver = cJSON_GetObjectItemCaseSensitive(root, "version");
    if (!cJSON_IsNumber(ver) || ver->valuedouble != 1.0) {
        st = tg_error_set(err, TG_ERR_INVALID, "%s: unsupported \"version\" (expected 1)", name);
        goto done;
    }
    const cJSON *units = cJSON_GetObjectItemCaseSensitive(root, "units");
    if (units) {
        if (!cJSON_IsString(units) || strlen(units->valuestring) >= sizeof t.units ||
            strlen(units->valuestring) == 0) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "%s: \"units\" must be a short string such as \"m\"", name);
            goto done;
        }
    }
    const cJSON *nodes = cJSON_GetObjectItemCaseSensitive(root, "nodes");
    if (!cJSON_IsArray(nodes)) {
        st = tg_error_set(err, TG_ERR_INVALID, "%s: \"nodes\" must be an array of [x, y, z]", name);
        goto done;
    }
    int n = cJSON_GetArraySize(nodes);
    tg_pair *struts = NULL, *cables = NULL;
    int ns = 0, nc = 0;
    st = read_pairs(cJSON_GetObjectItemCaseSensitive(root, "struts"), "struts", name, &struts, &ns,
                    err);
    if (st) goto done;
    st = read_pairs(cJSON_GetObjectItemCaseSensitive(root, "cables"), "cables", name, &cables, &nc,
                    err);
    if (st) {
        free(struts);
        goto done;
    }
    st = tg_structure_alloc(&t, n, 0, 0, err);
    if (st) {
        free(struts);
        free(cables);
        goto done;
    }
    free(t.struts);
    free(t.cables);
    t.struts = struts;
    t.cables = cables;
    t.n_struts = ns;
    t.n_cables = nc;
    int i = 0;
    const cJSON *e;
    char what[600];
    snprintf(what, sizeof what, "%.512s: nodes", name);
    cJSON_ArrayForEach(e, nodes)
    {
        if ((st = tg_json_point(e, what, i, t.nodes + 3 * i, err))) goto done;
        i++;
    }
    if (units) snprintf(t.units, sizeof t.units, "%s", units->valuestring);
    const cJSON *meta = cJSON_GetObjectItemCaseSensitive(root, "meta");
    if (meta) {
        if (!cJSON_IsObject(meta)) {
            st = tg_error_set(err, TG_ERR_INVALID, "%s: \"meta\" must be an object", name);
            goto done;
        }
        t.meta = tg_json_print(meta);
        if (!t.meta) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
    }
    st = tg_structure_validate(&t, opt, err);
    if (st) {
        tg_error_prefix(err, "%s", name);
        goto done;
    }
    tg_structure_free(s);
    *s = t;
    memset(&t, 0, sizeof t);
done:
    tg_structure_free(&t);
    cJSON_Delete(root);
    return st;
}

tg_status tg_structure_read(tg_structure *s, const char *path, const tg_validate_options *opt,
                            tg_error *err)
{
    char *text = NULL;
    size_t len = 0;
    tg_status st = tg_read_file(path, 0, &text, &len, err);
    if (st) return st;
    st = tg_structure_parse(s, text, len, path, opt, err);
    free(text);
    return st;
}

/* ---- writing ---------------------------------------------------------------------- */

static void write_pairs(tg_buf *b, const char *key, const tg_pair *p, int n)
{
    tg_buf_printf(b, "  \"%s\": [", key);
    for (int k = 0; k < n; k++)
        tg_buf_printf(b, "%s[%d, %d]", k == 0 ? "" : (k % 10 == 0 ? ",\n    " : ", "), p[k].a,
                      p[k].b);
    tg_buf_printf(b, "]");
}

tg_status tg_structure_to_json(const tg_structure *s, char **out, size_t *len, tg_error *err)
{
    tg_buf b = {0};
    tg_buf_printf(&b, "{\n  \"format\": \"tensegrity-design\",\n  \"version\": 1,\n");
    if (s->units[0]) {
        cJSON *u = cJSON_CreateString(s->units);
        char *ut = u ? tg_json_print(u) : NULL;
        tg_buf_printf(&b, "  \"units\": %s,\n", ut ? ut : "\"m\"");
        free(ut);
        cJSON_Delete(u);
    }
    tg_buf_printf(&b, "  \"nodes\": [");
    for (int i = 0; i < s->n_nodes; i++) {
        char x[32], y[32], z[32];
        tg_json_fmt_double(x, s->nodes[3 * i]);
        tg_json_fmt_double(y, s->nodes[3 * i + 1]);
        tg_json_fmt_double(z, s->nodes[3 * i + 2]);
        tg_buf_printf(&b, "%s\n    [%s, %s, %s]", i ? "," : "", x, y, z);
    }
    tg_buf_printf(&b, "\n  ],\n");
    write_pairs(&b, "struts", s->struts, s->n_struts);
    tg_buf_printf(&b, ",\n");
    write_pairs(&b, "cables", s->cables, s->n_cables);
    if (s->meta) {
        cJSON *m = cJSON_Parse(s->meta);
        char *mt = m ? cJSON_Print(m) : NULL;
        if (mt) {
            /* Indent the pretty-printed meta by two spaces to sit inside the object. */
            tg_buf_printf(&b, ",\n  \"meta\": ");
            for (const char *c = mt; *c; c++) {
                if (*c == '\n')
                    tg_buf_append(&b, "\n  ", 3);
                else
                    tg_buf_append(&b, c, 1);
            }
        }
        free(mt);
        cJSON_Delete(m);
    }
    tg_buf_printf(&b, "\n}\n");
    if (b.failed) {
        tg_buf_free(&b);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory while writing JSON");
    }
    *out = b.data;
    *len = b.len;
    return TG_OK;
}

tg_status tg_structure_write(const tg_structure *s, const char *path, tg_error *err)
{
    char *text = NULL;
    size_t len = 0;
    tg_status st = tg_structure_to_json(s, &text, &len, err);
    if (st) return st;
    st = tg_write_file_atomic(path, text, len, err);
    free(text);
    return st;
}

tg_status tg_structure_meta_set(tg_structure *s, const char *key, const char *value_json,
                                tg_error *err)
{
    cJSON *meta = s->meta ? cJSON_Parse(s->meta) : cJSON_CreateObject();
    cJSON *val = cJSON_Parse(value_json);
    if (!meta || !val) {
        cJSON_Delete(meta);
        cJSON_Delete(val);
        return tg_error_set(err, TG_ERR_INTERNAL, "meta.%s: not valid JSON", key);
    }
    if (cJSON_GetObjectItemCaseSensitive(meta, key))
        cJSON_ReplaceItemInObjectCaseSensitive(meta, key, val);
    else
        cJSON_AddItemToObject(meta, key, val);
    char *text = tg_json_print(meta);
    cJSON_Delete(meta);
    if (!text) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    free(s->meta);
    s->meta = text;
    return TG_OK;
}

char *tg_structure_meta_get(const tg_structure *s, const char *key)
{
    if (!s->meta) return NULL;
    cJSON *meta = cJSON_Parse(s->meta);
    const cJSON *v = meta ? cJSON_GetObjectItemCaseSensitive(meta, key) : NULL;
    char *text = v ? tg_json_print(v) : NULL;
    cJSON_Delete(meta);
    return text;
}
