/* mesh.c: see mesh.h. Hand-written strict readers (reasons in mesh.h). */
#include "mesh.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tg_tol.h"
#include "util.h"

/* Hard cap on element counts: far above the paper's inputs (<= a few 1e5 after a scan), far
 * below what would overflow 3 * count * sizeof(double) on any platform. */
#define MESH_MAX_COUNT 50000000

void tg_mesh_free(tg_mesh *m)
{
    if (!m) return;
    free(m->v);
    free(m->tri);
    memset(m, 0, sizeof *m);
}

/* ---- growable arrays --------------------------------------------------------------- */

typedef struct acc {
    double *v;
    int nv, cv;
    int *t; /* triangles, 3 per */
    int nt, ct;
    int faces; /* polygons read */
} acc;

static int grow(void **p, int *cap, int need, size_t elem)
{
    if (need <= *cap) return 0;
    if (need > MESH_MAX_COUNT) return -1;
    int nc = *cap ? *cap : 64;
    while (nc < need)
        nc = nc > MESH_MAX_COUNT / 2 ? MESH_MAX_COUNT : nc * 2;
    void *q = realloc(*p, (size_t)nc * elem);
    if (!q) return -1;
    *p = q;
    *cap = nc;
    return 0;
}

static int acc_vert(acc *a, double x, double y, double z)
{
    if (grow((void **)&a->v, &a->cv, a->nv + 1, 3 * sizeof(double))) return -1;
    a->v[3 * a->nv] = x;
    a->v[3 * a->nv + 1] = y;
    a->v[3 * a->nv + 2] = z;
    a->nv++;
    return 0;
}

static int acc_tri(acc *a, int i, int j, int k)
{
    if (grow((void **)&a->t, &a->ct, a->nt + 1, 3 * sizeof(int))) return -1;
    a->t[3 * a->nt] = i;
    a->t[3 * a->nt + 1] = j;
    a->t[3 * a->nt + 2] = k;
    a->nt++;
    return 0;
}

static void acc_free(acc *a)
{
    free(a->v);
    free(a->t);
    memset(a, 0, sizeof *a);
}

/* ---- text cursor ------------------------------------------------------------------- */

typedef struct cur {
    const char *p, *end;
    int line;
    const char *name;
    tg_error *err;
} cur;

static tg_status bad(cur *c, const char *fmt, const char *what)
{
    char m[512];
    snprintf(m, sizeof m, fmt, what);
    return tg_error_set(c->err, TG_ERR_INVALID, "%s:%d: %s", c->name, c->line, m);
}

static void skip_blank(cur *c)
{
    while (c->p < c->end && (*c->p == ' ' || *c->p == '\t' || *c->p == '\r'))
        c->p++;
}

static int at_eol(cur *c)
{
    skip_blank(c);
    return c->p >= c->end || *c->p == '\n' || *c->p == '#';
}

static void next_line(cur *c)
{
    while (c->p < c->end && *c->p != '\n')
        c->p++;
    if (c->p < c->end) {
        c->p++;
        c->line++;
    }
}

/* Token up to whitespace (or '#' when comments are allowed); *len 0 at end of line. */
static const char *token(cur *c, size_t *len)
{
    skip_blank(c);
    const char *s = c->p;
    while (c->p < c->end && !isspace((unsigned char)*c->p) && *c->p != '#')
        c->p++;
    *len = (size_t)(c->p - s);
    return s;
}

static tg_status parse_double(cur *c, double *out, const char *what)
{
    size_t n;
    const char *s = token(c, &n);
    if (n == 0) return bad(c, "missing number (%s)", what);
    char buf[64];
    if (n >= sizeof buf) return bad(c, "number too long (%s)", what);
    memcpy(buf, s, n);
    buf[n] = 0;
    char *e;
    errno = 0;
    double d = strtod(buf, &e);
    if (e != buf + n) return bad(c, "not a number (%s)", what);
    if (!isfinite(d)) return bad(c, "non-finite value (%s)", what);
    *out = d;
    return TG_OK;
}

/* An integer; the token may end at '/' (OBJ "v/vt/vn"). */
static tg_status parse_long(cur *c, long *out, const char *what, int slash_ok)
{
    size_t n;
    const char *s = token(c, &n);
    if (n == 0) return bad(c, "missing integer (%s)", what);
    size_t k = n;
    if (slash_ok) {
        const char *sl = memchr(s, '/', n);
        if (sl) k = (size_t)(sl - s);
    }
    char buf[32];
    if (k == 0 || k >= sizeof buf) return bad(c, "bad integer (%s)", what);
    memcpy(buf, s, k);
    buf[k] = 0;
    char *e;
    errno = 0;
    long v = strtol(buf, &e, 10);
    if (e != buf + k) return bad(c, "bad integer (%s)", what);
    if (errno == ERANGE || v > MESH_MAX_COUNT || v < -MESH_MAX_COUNT)
        return tg_error_set(c->err, TG_ERR_INVALID, "%s:%d: %s %s beyond the limit of %d", c->name,
                            c->line, what, buf, MESH_MAX_COUNT);
    *out = v;
    return TG_OK;
}

static tg_status nomem(cur *c)
{
    return tg_error_set(c->err, TG_ERR_NOMEM, "%s:%d: out of memory or more than %d elements",
                        c->name, c->line, MESH_MAX_COUNT);
}

/* ---- OBJ ---------------------------------------------------------------------------- */

static tg_status read_obj(cur *c, acc *a)
{
    long idx[4096];
    while (c->p < c->end) {
        size_t n;
        if (at_eol(c)) {
            next_line(c);
            continue;
        }
        const char *kw = token(c, &n);
        if (n == 1 && kw[0] == 'v') {
            double x[3];
            for (int k = 0; k < 3; k++) {
                tg_status st = parse_double(c, &x[k],
                                            k == 0   ? "vertex x"
                                            : k == 1 ? "vertex y"
                                                     : "vertex z");
                if (st) return st;
            }
            if (acc_vert(a, x[0], x[1], x[2])) return nomem(c);
            /* optional w or per-vertex colour: numbers only */
            while (!at_eol(c)) {
                double d;
                tg_status st = parse_double(c, &d, "vertex extra value");
                if (st) return st;
            }
        } else if (n == 1 && kw[0] == 'f') {
            int k = 0;
            while (!at_eol(c)) {
                if (k == (int)(sizeof idx / sizeof idx[0]))
                    return bad(c, "face with more than %s vertices", "4096");
                tg_status st = parse_long(c, &idx[k], "face vertex index", 1);
                if (st) return st;
                if (idx[k] == 0)
                    return bad(c, "face vertex index 0 (OBJ indices start at 1)%s", "");
                /* negative: relative to the vertices read so far */
                long v = idx[k] > 0 ? idx[k] - 1 : a->nv + idx[k];
                if (v < 0 || v >= a->nv)
                    return tg_error_set(c->err, TG_ERR_INVALID,
                                        "%s:%d: face vertex index %ld out of range (%d vertices "
                                        "so far)",
                                        c->name, c->line, idx[k], a->nv);
                idx[k++] = v;
            }
            if (k < 3) return bad(c, "face with fewer than 3 vertices%s", "");
            a->faces++;
            for (int q = 1; q + 1 < k; q++)
                if (acc_tri(a, (int)idx[0], (int)idx[q], (int)idx[q + 1])) return nomem(c);
        } else if ((n == 2 &&
                    (!memcmp(kw, "vn", 2) || !memcmp(kw, "vt", 2) || !memcmp(kw, "vp", 2))) ||
                   (n == 1 && (kw[0] == 'g' || kw[0] == 'o' || kw[0] == 's' || kw[0] == 'l' ||
                               kw[0] == 'p')) ||
                   (n == 6 && (!memcmp(kw, "usemtl", 6) || !memcmp(kw, "mtllib", 6)))) {
            /* normals, texture coordinates, groups, lines, materials: not needed */
        } else {
            char k[40];
            snprintf(k, sizeof k, "%.*s", (int)(n < 30 ? n : 30), kw);
            return bad(c, "unknown OBJ statement '%s'", k);
        }
        next_line(c);
    }
    return TG_OK;
}

/* ---- OFF ---------------------------------------------------------------------------- */

/* Skip blank and comment lines. */
static void skip_empty(cur *c)
{
    while (c->p < c->end && at_eol(c))
        next_line(c);
}

static tg_status read_off(cur *c, acc *a)
{
    skip_empty(c);
    size_t n;
    const char *kw = token(c, &n);
    /* The header keyword is [ST][C][N][4][n]OFF (Geomview): texture coordinates, colours or
     * normals follow a vertex's x y z on its line, and are skipped with the rest of the line;
     * a colour after a face's indices likewise. 4OFF (homogeneous) and nOFF (any dimension)
     * are not 3-D point lists. */
    if (!(n >= 3 && !memcmp(kw + n - 3, "OFF", 3)))
        return bad(c, "not an OFF file: the first word must be OFF (or COFF, NOFF, STOFF...)%s",
                   "");
    {
        size_t q = 0;
        if (q + 2 <= n - 3 && !memcmp(kw + q, "ST", 2)) q += 2;
        if (q < n - 3 && kw[q] == 'C') q++;
        if (q < n - 3 && kw[q] == 'N') q++;
        if (q < n - 3 && (kw[q] == '4' || kw[q] == 'n'))
            return bad(c, "%s files (4-D or n-D vertices) are not supported: give 3-D OFF",
                       kw[q] == '4' ? "4OFF" : "nOFF");
        if (q != n - 3) {
            char k[40];
            snprintf(k, sizeof k, "%.*s", (int)(n < 30 ? n : 30), kw);
            return bad(c, "not an OFF file: unknown header keyword '%s'", k);
        }
    }
    if (!at_eol(c)) {
        size_t bn;
        const char *b = token(c, &bn);
        if (bn == 6 && !memcmp(b, "BINARY", 6))
            return bad(c, "binary OFF is not supported: convert it to text OFF%s", "");
        c->p = b; /* the counts on the header line */
    }
    if (at_eol(c)) {
        next_line(c);
        skip_empty(c);
    }
    long nv, nf, ne;
    tg_status st;
    if ((st = parse_long(c, &nv, "vertex count", 0)) ||
        (st = parse_long(c, &nf, "face count", 0)) || (st = parse_long(c, &ne, "edge count", 0)))
        return st;
    if (nv < 0 || nf < 0) return bad(c, "negative vertex or face count%s", "");
    /* each vertex needs at least 6 bytes ("0 0 0\n"), each face 8: refuse absurd counts
     * before allocating anything */
    size_t left = (size_t)(c->end - c->p);
    if ((size_t)nv > left / 6 + 1 || (size_t)nf > left / 8 + 1)
        return bad(c, "counts larger than the file can hold (truncated or corrupt header)%s", "");
    next_line(c);
    for (long i = 0; i < nv; i++) {
        skip_empty(c);
        if (c->p >= c->end)
            return tg_error_set(c->err, TG_ERR_INVALID,
                                "%s:%d: truncated: vertex %ld of %ld missing", c->name, c->line, i,
                                nv);
        double x[3];
        for (int k = 0; k < 3; k++)
            if ((st = parse_double(c, &x[k], "vertex coordinate"))) return st;
        if (acc_vert(a, x[0], x[1], x[2])) return nomem(c);
        next_line(c);
    }
    for (long f = 0; f < nf; f++) {
        skip_empty(c);
        if (c->p >= c->end)
            return tg_error_set(c->err, TG_ERR_INVALID, "%s:%d: truncated: face %ld of %ld missing",
                                c->name, c->line, f, nf);
        long k;
        if ((st = parse_long(c, &k, "face vertex count", 0))) return st;
        if (k < 3)
            return tg_error_set(c->err, TG_ERR_INVALID, "%s:%d: face %ld has %ld vertices (< 3)",
                                c->name, c->line, f, k);
        if (k > 4096)
            return tg_error_set(c->err, TG_ERR_INVALID, "%s:%d: face %ld has %ld vertices (> 4096)",
                                c->name, c->line, f, k);
        long first = 0, prev = 0;
        for (long q = 0; q < k; q++) {
            long v;
            if ((st = parse_long(c, &v, "face vertex index", 0))) return st;
            if (v < 0 || v >= nv)
                return tg_error_set(c->err, TG_ERR_INVALID,
                                    "%s:%d: face %ld: vertex index %ld out of range (0..%ld)",
                                    c->name, c->line, f, v, nv - 1);
            if (q == 0)
                first = v;
            else if (q >= 2 && acc_tri(a, (int)first, (int)prev, (int)v))
                return nomem(c);
            prev = v;
        }
        a->faces++;
        next_line(c); /* optional colour after the indices */
    }
    return TG_OK;
}

/* ---- XYZ ---------------------------------------------------------------------------- */

static tg_status read_xyz(cur *c, acc *a)
{
    while (c->p < c->end) {
        if (at_eol(c)) {
            next_line(c);
            continue;
        }
        double x[3];
        tg_status st;
        for (int k = 0; k < 3; k++)
            if ((st = parse_double(c, &x[k], "point coordinate"))) return st;
        int extra = 0;
        while (!at_eol(c)) {
            double d;
            if ((st = parse_double(c, &d, "point normal"))) return st;
            extra++;
        }
        if (extra != 0 && extra != 3)
            return bad(c, "a point line has 3 numbers (x y z) or 6 (x y z nx ny nz)%s", "");
        if (acc_vert(a, x[0], x[1], x[2])) return nomem(c);
        next_line(c);
    }
    return TG_OK;
}

/* ---- STL ---------------------------------------------------------------------------- */

static float rd_f32le(const unsigned char *p)
{
    uint32_t u = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static tg_status read_stl_binary(const unsigned char *d, size_t len, const char *name, acc *a,
                                 tg_error *err)
{
    uint32_t n =
        (uint32_t)d[80] | (uint32_t)d[81] << 8 | (uint32_t)d[82] << 16 | (uint32_t)d[83] << 24;
    if (n > MESH_MAX_COUNT / 3)
        return tg_error_set(err, TG_ERR_INVALID, "%s: binary STL with %u triangles (limit %d)",
                            name, n, MESH_MAX_COUNT / 3);
    if (len < 84 + 50 * (size_t)n)
        return tg_error_set(
            err, TG_ERR_INVALID,
            "%s: truncated binary STL: header says %u triangles, the file holds %zu", name, n,
            (len - 84) / 50);
    for (uint32_t t = 0; t < n; t++) {
        const unsigned char *p = d + 84 + 50 * (size_t)t + 12;
        for (int k = 0; k < 3; k++) {
            double x = rd_f32le(p + 12 * k), y = rd_f32le(p + 12 * k + 4),
                   z = rd_f32le(p + 12 * k + 8);
            if (!isfinite(x) || !isfinite(y) || !isfinite(z))
                return tg_error_set(err, TG_ERR_INVALID, "%s: triangle %u: non-finite coordinate",
                                    name, t);
            if (acc_vert(a, x, y, z))
                return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", name);
        }
        if (acc_tri(a, a->nv - 3, a->nv - 2, a->nv - 1))
            return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", name);
        a->faces++;
    }
    return TG_OK;
}

static int word_is(cur *c, const char *w)
{
    size_t n;
    const char *save = c->p;
    const char *s = token(c, &n);
    if (n == strlen(w) && !memcmp(s, w, n)) return 1;
    c->p = save;
    return 0;
}

static tg_status expect_word(cur *c, const char *w)
{
    skip_empty(c);
    if (!word_is(c, w)) return bad(c, "expected '%s'", w);
    return TG_OK;
}

static tg_status read_stl_ascii(cur *c, acc *a)
{
    tg_status st;
    if ((st = expect_word(c, "solid"))) return st;
    next_line(c);
    for (;;) {
        skip_empty(c);
        if (c->p >= c->end) return bad(c, "truncated ASCII STL: no 'endsolid'%s", "");
        if (word_is(c, "endsolid")) break;
        if ((st = expect_word(c, "facet"))) return st;
        next_line(c); /* normal: recomputed, not trusted */
        if ((st = expect_word(c, "outer")) || (st = expect_word(c, "loop"))) return st;
        for (int k = 0; k < 3; k++) {
            if ((st = expect_word(c, "vertex"))) return st;
            double x[3];
            for (int q = 0; q < 3; q++)
                if ((st = parse_double(c, &x[q], "vertex coordinate"))) return st;
            if (acc_vert(a, x[0], x[1], x[2])) return nomem(c);
        }
        if ((st = expect_word(c, "endloop")) || (st = expect_word(c, "endfacet"))) return st;
        if (acc_tri(a, a->nv - 3, a->nv - 2, a->nv - 1)) return nomem(c);
        a->faces++;
    }
    return TG_OK;
}

/* ---- PLY ---------------------------------------------------------------------------- */

typedef enum { P_CHAR, P_UCHAR, P_SHORT, P_USHORT, P_INT, P_UINT, P_FLOAT, P_DOUBLE, P_BAD } ptype;

static ptype ply_type(const char *s, size_t n)
{
    static const struct {
        const char *name;
        ptype t;
    } T[] = {{"char", P_CHAR},   {"int8", P_CHAR},     {"uchar", P_UCHAR},   {"uint8", P_UCHAR},
             {"short", P_SHORT}, {"int16", P_SHORT},   {"ushort", P_USHORT}, {"uint16", P_USHORT},
             {"int", P_INT},     {"int32", P_INT},     {"uint", P_UINT},     {"uint32", P_UINT},
             {"float", P_FLOAT}, {"float32", P_FLOAT}, {"double", P_DOUBLE}, {"float64", P_DOUBLE}};
    for (size_t k = 0; k < sizeof T / sizeof T[0]; k++)
        if (strlen(T[k].name) == n && !memcmp(T[k].name, s, n)) return T[k].t;
    return P_BAD;
}

static const int ply_size[] = {1, 1, 2, 2, 4, 4, 4, 8};

typedef struct pprop {
    ptype type, count_type; /* count_type P_BAD: scalar */
    int role;               /* 0 other, 1 x, 2 y, 3 z, 4 face indices */
} pprop;

typedef struct pelem {
    long count;
    int kind; /* 0 other, 1 vertex, 2 face */
    int np;
    pprop p[32];
} pelem;

/* Binary scalar at p (big or little endian) as double. */
static double ply_bin(const unsigned char *p, ptype t, int big)
{
    unsigned char b[8];
    int n = ply_size[t];
    for (int k = 0; k < n; k++)
        b[k] = big ? p[n - 1 - k] : p[k];
    switch (t) {
    case P_CHAR:
        return (double)(int8_t)b[0];
    case P_UCHAR:
        return (double)b[0];
    case P_SHORT: {
        int16_t v;
        memcpy(&v, b, 2);
        return v;
    }
    case P_USHORT: {
        uint16_t v;
        memcpy(&v, b, 2);
        return v;
    }
    case P_INT: {
        int32_t v;
        memcpy(&v, b, 4);
        return v;
    }
    case P_UINT: {
        uint32_t v;
        memcpy(&v, b, 4);
        return v;
    }
    case P_FLOAT: {
        float v;
        memcpy(&v, b, 4);
        return v;
    }
    case P_DOUBLE: {
        double v;
        memcpy(&v, b, 8);
        return v;
    }
    default:
        return NAN;
    }
}

static int is_int_type(ptype t)
{
    return t != P_FLOAT && t != P_DOUBLE;
}

static tg_status read_ply(cur *c, acc *a, size_t total_len, const char *base)
{
    tg_status st;
    if (!word_is(c, "ply")) return bad(c, "not a PLY file: the first line must be 'ply'%s", "");
    next_line(c);
    int format = -1; /* 0 ascii, 1 binary LE, 2 binary BE */
    pelem el[16];
    int ne = 0;
    for (;;) {
        if (c->p >= c->end) return bad(c, "truncated PLY header: no 'end_header'%s", "");
        size_t n;
        const char *kw = token(c, &n);
        if (n == 10 && !memcmp(kw, "end_header", 10)) {
            /* the body starts right after this line's '\n' */
            while (c->p < c->end && *c->p != '\n')
                c->p++;
            if (c->p < c->end) {
                c->p++;
                c->line++;
            }
            break;
        }
        if (n == 6 && !memcmp(kw, "format", 6)) {
            if (word_is(c, "ascii"))
                format = 0;
            else if (word_is(c, "binary_little_endian"))
                format = 1;
            else if (word_is(c, "binary_big_endian"))
                format = 2;
            else
                return bad(
                    c, "unknown PLY format (ascii, binary_little_endian, binary_big_endian)%s", "");
        } else if (n == 7 && !memcmp(kw, "element", 7)) {
            if (ne == 16) return bad(c, "more than 16 PLY elements%s", "");
            pelem *e = &el[ne++];
            memset(e, 0, sizeof *e);
            if (word_is(c, "vertex"))
                e->kind = 1;
            else if (word_is(c, "face"))
                e->kind = 2;
            else
                token(c, &n);
            if ((st = parse_long(c, &e->count, "element count", 0))) return st;
            if (e->count < 0) return bad(c, "negative element count%s", "");
        } else if (n == 8 && !memcmp(kw, "property", 8)) {
            if (ne == 0) return bad(c, "property before any element%s", "");
            pelem *e = &el[ne - 1];
            if (e->np == 32) return bad(c, "more than 32 properties in one element%s", "");
            pprop *p = &e->p[e->np++];
            memset(p, 0, sizeof *p);
            p->count_type = P_BAD;
            const char *t = token(c, &n);
            if (n == 4 && !memcmp(t, "list", 4)) {
                t = token(c, &n);
                p->count_type = ply_type(t, n);
                if (p->count_type == P_BAD || !is_int_type(p->count_type))
                    return bad(c, "bad list count type%s", "");
                t = token(c, &n);
            }
            p->type = ply_type(t, n);
            if (p->type == P_BAD) return bad(c, "unknown property type%s", "");
            const char *pn = token(c, &n);
            if (e->kind == 1 && p->count_type == P_BAD && n == 1 && pn[0] >= 'x' && pn[0] <= 'z')
                p->role = 1 + (pn[0] - 'x');
            if (e->kind == 2 && p->count_type != P_BAD &&
                ((n == 14 && !memcmp(pn, "vertex_indices", 14)) ||
                 (n == 12 && !memcmp(pn, "vertex_index", 12)))) {
                if (!is_int_type(p->type))
                    return bad(c, "face indices must have an integer type%s", "");
                p->role = 4;
            }
        } else if ((n == 7 && !memcmp(kw, "comment", 7)) ||
                   (n == 8 && !memcmp(kw, "obj_info", 8)) || n == 0) {
        } else {
            return bad(c, "unknown PLY header line%s", "");
        }
        next_line(c);
    }
    if (format < 0) return bad(c, "PLY header has no 'format' line%s", "");
    long nverts = 0;
    int have_xyz = 0;
    for (int k = 0; k < ne; k++)
        if (el[k].kind == 1) {
            nverts = el[k].count;
            int m = 0;
            for (int q = 0; q < el[k].np; q++)
                m |= el[k].p[q].role >= 1 && el[k].p[q].role <= 3 ? 1 << el[k].p[q].role : 0;
            have_xyz = m == 14;
        }
    if (!have_xyz) return bad(c, "PLY has no vertex element with x, y, z properties%s", "");
    size_t left = (size_t)(c->end - c->p);
    for (int k = 0; k < ne; k++)
        if ((size_t)el[k].count > left + 1)
            return bad(c, "element count larger than the file can hold (truncated or corrupt)%s",
                       "");
    long idx[4096];
    for (int k = 0; k < ne; k++) {
        pelem *e = &el[k];
        for (long r = 0; r < e->count; r++) {
            double xyz[3] = {0, 0, 0};
            int nidx = -1;
            if (format == 0) {
                skip_empty(c);
                if (c->p >= c->end)
                    return tg_error_set(c->err, TG_ERR_INVALID,
                                        "%s:%d: truncated PLY: element %d row %ld missing", c->name,
                                        c->line, k, r);
            }
            for (int q = 0; q < e->np; q++) {
                pprop *p = &e->p[q];
                long cnt = 1;
                if (p->count_type != P_BAD) {
                    double dc;
                    if (format == 0) {
                        if ((st = parse_double(c, &dc, "list count"))) return st;
                    } else {
                        if ((size_t)(c->end - c->p) < (size_t)ply_size[p->count_type]) goto trunc;
                        dc = ply_bin((const unsigned char *)c->p, p->count_type, format == 2);
                        c->p += ply_size[p->count_type];
                    }
                    if (dc < 0 || dc > 4096 || dc != floor(dc))
                        return tg_error_set(c->err, TG_ERR_INVALID,
                                            "%s: PLY element %d row %ld: bad list length %g",
                                            c->name, k, r, dc);
                    cnt = (long)dc;
                    if (p->role == 4) nidx = (int)cnt;
                }
                for (long j = 0; j < cnt; j++) {
                    double v;
                    if (format == 0) {
                        if ((st = parse_double(c, &v, "property value"))) return st;
                    } else {
                        if ((size_t)(c->end - c->p) < (size_t)ply_size[p->type]) goto trunc;
                        v = ply_bin((const unsigned char *)c->p, p->type, format == 2);
                        c->p += ply_size[p->type];
                    }
                    if (p->role >= 1 && p->role <= 3) {
                        if (!isfinite(v))
                            return tg_error_set(c->err, TG_ERR_INVALID,
                                                "%s: PLY vertex %ld: non-finite coordinate",
                                                c->name, r);
                        xyz[p->role - 1] = v;
                    } else if (p->role == 4) {
                        if (v < 0 || v >= (double)nverts || v != floor(v))
                            return tg_error_set(c->err, TG_ERR_INVALID,
                                                "%s: PLY face %ld: vertex index %g out of range "
                                                "(0..%ld)",
                                                c->name, r, v, nverts - 1);
                        idx[j] = (long)v;
                    }
                }
            }
            if (format == 0) {
                if (!at_eol(c))
                    return tg_error_set(c->err, TG_ERR_INVALID,
                                        "%s:%d: PLY element %d row %ld: extra values", c->name,
                                        c->line, k, r);
                next_line(c);
            }
            if (e->kind == 1) {
                if (acc_vert(a, xyz[0], xyz[1], xyz[2])) return nomem(c);
            } else if (e->kind == 2 && nidx >= 0) {
                if (nidx < 3)
                    return tg_error_set(c->err, TG_ERR_INVALID,
                                        "%s: PLY face %ld has %d vertices (< 3)", c->name, r, nidx);
                for (int q = 1; q + 1 < nidx; q++)
                    if (acc_tri(a, (int)idx[0], (int)idx[q], (int)idx[q + 1])) return nomem(c);
                a->faces++;
            }
        }
    }
    (void)total_len;
    (void)base;
    return TG_OK;
trunc:
    return tg_error_set(c->err, TG_ERR_INVALID, "%s: truncated binary PLY at byte %zu", c->name,
                        (size_t)(c->p - base));
}

/* ---- cleaning ----------------------------------------------------------------------- */

typedef struct vkey {
    long long q[3];
    int id;
} vkey;

static int cmp_vkey(const void *x, const void *y)
{
    const vkey *a = x, *b = y;
    for (int k = 0; k < 3; k++)
        if (a->q[k] != b->q[k]) return a->q[k] < b->q[k] ? -1 : 1;
    return a->id - b->id;
}

double tg_mesh_diagonal(const tg_mesh *m)
{
    if (m->n_verts < 1) return 0;
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++)
        lo[k] = hi[k] = m->v[k];
    for (int i = 1; i < m->n_verts; i++)
        for (int k = 0; k < 3; k++) {
            double x = m->v[3 * i + k];
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
    return sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

typedef struct hedge {
    int a, b; /* a < b */
    int dir;  /* +1 when the triangle runs a->b */
} hedge;

static int cmp_hedge(const void *x, const void *y)
{
    const hedge *p = x, *q = y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    if (p->b != q->b) return p->b < q->b ? -1 : 1;
    return p->dir - q->dir;
}

/* The 3 nt edges of triangles tri, sorted (equal edges adjacent); malloc'd, NULL when out
 * of memory. The merge's fixed vertices and tg_mesh_check count edges with it. */
static hedge *sorted_edges(const int *tri, int nt)
{
    size_t ne = 3 * (size_t)nt;
    hedge *h = malloc(sizeof *h * (ne ? ne : 1));
    if (!h) return NULL;
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            int u = tri[3 * t + k], v = tri[3 * t + (k + 1) % 3];
            hedge *e = &h[3 * (size_t)t + k];
            e->a = u < v ? u : v;
            e->b = u < v ? v : u;
            e->dir = u < v ? 1 : -1;
        }
    qsort(h, ne, sizeof *h, cmp_hedge);
    return h;
}

/* fixed[i] = 1 for a vertex the merge must leave alone: one that faces use and that lies on
 * no open edge (an edge of exactly one triangle). Merging repairs cracks and triangle soups
 * (STL: every vertex on open edges); a vertex inside a closed surface that merely touches
 * another (CGAL's diplodocus.off, closed and manifold as given: two coincident vertices,
 * merged, made 2 non-manifold edges that the repair then left open) keeps its identity. */
static tg_status fixed_vertices(const acc *a, char *fixed, const char *name, tg_error *err)
{
    hedge *e = sorted_edges(a->t, a->nt);
    if (!e) return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", name);
    size_t ne = 3 * (size_t)a->nt;
    memset(fixed, 0, (size_t)(a->nv ? a->nv : 1));
    for (int t = 0; t < 3 * a->nt; t++)
        fixed[a->t[t]] = 1;
    for (size_t s = 0; s < ne;) {
        size_t r = s;
        while (r < ne && e[r].a == e[s].a && e[r].b == e[s].b)
            r++;
        if (r - s == 1) fixed[e[s].a] = fixed[e[s].b] = 0;
        s = r;
    }
    free(e);
    return TG_OK;
}

/* Merge vertices closer than TG_TOL_MERGE * diag (but no fixed_vertices): sort by a grid of
 * that cell size, then compare each vertex with those of its own and the neighbouring cells'
 * sorted runs. Cells are compared exactly after quantisation, so two points closer than the
 * tolerance but in adjacent cells are found by the neighbour scan. */
static tg_status clean(acc *a, tg_mesh *m, tg_mesh_report *rep, const char *name, tg_error *err)
{
    tg_mesh tmp = {a->nv, a->v, 0, NULL};
    double diag = tg_mesh_diagonal(&tmp);
    if (!isfinite(diag))
        return tg_error_set(err, TG_ERR_INVALID,
                            "%s: coordinates too far apart (the bounding box overflows a double)",
                            name);
    double cell = diag * TG_TOL_MERGE;
    /* quantise relative to the box corner: then every cell index is at most diag / cell
     * (about 1 / TG_TOL_MERGE), whereas v / cell overflows long long for a small mesh far
     * from the origin (fuzz finding, crashes/xyz/) */
    double lo[3] = {0, 0, 0};
    for (int i = 0; i < a->nv; i++)
        for (int k = 0; k < 3; k++)
            if (i == 0 || a->v[3 * i + k] < lo[k]) lo[k] = a->v[3 * i + k];
    int *map = malloc(sizeof(int) * (size_t)(a->nv ? a->nv : 1));
    vkey *keys = malloc(sizeof(vkey) * (size_t)(a->nv ? a->nv : 1));
    char *fixed = malloc((size_t)(a->nv ? a->nv : 1));
    tg_status fst = map && keys && fixed ? fixed_vertices(a, fixed, name, err) : TG_OK;
    if (!map || !keys || !fixed || fst) {
        free(map);
        free(keys);
        free(fixed);
        return fst ? fst : tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", name);
    }
    for (int i = 0; i < a->nv; i++) {
        keys[i].id = i;
        for (int k = 0; k < 3; k++)
            keys[i].q[k] = cell > 0 ? (long long)floor((a->v[3 * i + k] - lo[k]) / cell) : 0;
        map[i] = -1;
    }
    qsort(keys, (size_t)a->nv, sizeof *keys, cmp_vkey);
    int merged = 0;
    /* keys sorted lexicographically by cell: the candidates of a vertex lie in the 3x3
     * runs (q0+d0, q1+d1, q2-1..q2+1), each found by binary search: O(n log n) even for
     * planar or gridded input. */
    for (int s = 0; s < a->nv; s++) {
        int i = keys[s].id;
        if (map[i] >= 0) continue;
        map[i] = i;
        if (fixed[i]) continue;
        for (int d0 = -1; d0 <= 1; d0++)
            for (int d1 = -1; d1 <= 1; d1++) {
                vkey lo = {{keys[s].q[0] + d0, keys[s].q[1] + d1, keys[s].q[2] - 1}, -1};
                int l = 0, h = a->nv;
                while (l < h) {
                    int mid = l + (h - l) / 2;
                    if (cmp_vkey(&keys[mid], &lo) < 0)
                        l = mid + 1;
                    else
                        h = mid;
                }
                for (int t = l; t < a->nv && keys[t].q[0] == lo.q[0] && keys[t].q[1] == lo.q[1] &&
                                keys[t].q[2] <= keys[s].q[2] + 1;
                     t++) {
                    int j = keys[t].id;
                    if (map[j] >= 0 || fixed[j]) continue;
                    double d2 = 0;
                    for (int k = 0; k < 3; k++) {
                        double d = a->v[3 * i + k] - a->v[3 * j + k];
                        d2 += d * d;
                    }
                    if (d2 <= cell * cell) {
                        map[j] = i;
                        merged++;
                    }
                }
            }
    }
    free(keys);
    free(fixed);
    /* compact: representatives in order of first appearance */
    int *newid = malloc(sizeof(int) * (size_t)(a->nv ? a->nv : 1));
    int *used = calloc((size_t)(a->nv ? a->nv : 1), sizeof(int));
    if (!newid || !used) {
        free(map);
        free(newid);
        free(used);
        return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", name);
    }
    int nv = 0;
    for (int i = 0; i < a->nv; i++)
        newid[i] = map[i] == i ? nv++ : -1;
    m->n_verts = nv;
    m->v = malloc(sizeof(double) * 3 * (size_t)(nv ? nv : 1));
    m->tri = malloc(sizeof(int) * 3 * (size_t)(a->nt ? a->nt : 1));
    if (!m->v || !m->tri) {
        free(map);
        free(newid);
        free(used);
        tg_mesh_free(m);
        return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", name);
    }
    for (int i = 0; i < a->nv; i++)
        if (newid[i] >= 0) memcpy(m->v + 3 * newid[i], a->v + 3 * i, 3 * sizeof(double));
    int dropped = 0;
    double amin = TG_TOL_DEGENERATE_AREA * diag * diag;
    m->n_tris = 0;
    for (int t = 0; t < a->nt; t++) {
        int q[3];
        for (int k = 0; k < 3; k++)
            q[k] = newid[map[a->t[3 * t + k]]];
        if (q[0] == q[1] || q[1] == q[2] || q[0] == q[2]) {
            dropped++;
            continue;
        }
        const double *p0 = m->v + 3 * q[0], *p1 = m->v + 3 * q[1], *p2 = m->v + 3 * q[2];
        double u[3], w[3];
        for (int k = 0; k < 3; k++) {
            u[k] = p1[k] - p0[k];
            w[k] = p2[k] - p0[k];
        }
        double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
               cz = u[0] * w[1] - u[1] * w[0];
        if (0.5 * sqrt(cx * cx + cy * cy + cz * cz) <= amin) {
            dropped++;
            continue;
        }
        for (int k = 0; k < 3; k++) {
            m->tri[3 * m->n_tris + k] = q[k];
            used[q[k]] = 1;
        }
        m->n_tris++;
    }
    int unref = 0;
    if (m->n_tris > 0)
        for (int i = 0; i < nv; i++)
            unref += !used[i];
    free(map);
    free(newid);
    free(used);
    if (rep) {
        rep->merged_verts = merged;
        rep->dropped_degenerate = dropped;
        rep->unreferenced = unref;
    }
    return TG_OK;
}

/* ---- entry points ------------------------------------------------------------------- */

const char *tg_mesh_format_name(tg_mesh_format f)
{
    switch (f) {
    case TG_MESH_OBJ:
        return "OBJ";
    case TG_MESH_OFF:
        return "OFF";
    case TG_MESH_PLY:
        return "PLY";
    case TG_MESH_STL:
        return "STL";
    case TG_MESH_XYZ:
        return "XYZ";
    default:
        return "unknown";
    }
}

tg_mesh_format tg_mesh_format_from_path(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (!dot || strchr(dot, '/')) return TG_MESH_AUTO;
    char e[8];
    size_t n = strlen(dot + 1);
    if (n >= sizeof e) return TG_MESH_AUTO;
    for (size_t k = 0; k <= n; k++)
        e[k] = (char)tolower((unsigned char)dot[1 + k]);
    if (!strcmp(e, "obj")) return TG_MESH_OBJ;
    if (!strcmp(e, "off")) return TG_MESH_OFF;
    if (!strcmp(e, "ply")) return TG_MESH_PLY;
    if (!strcmp(e, "stl")) return TG_MESH_STL;
    /* .pwn: CGAL's points with normals, the same x y z nx ny nz lines */
    if (!strcmp(e, "xyz") || !strcmp(e, "txt") || !strcmp(e, "pts") || !strcmp(e, "pwn"))
        return TG_MESH_XYZ;
    return TG_MESH_AUTO;
}

tg_status tg_mesh_parse(tg_mesh *m, const char *data, size_t len, tg_mesh_format fmt,
                        const char *name, tg_mesh_report *rep, tg_error *err)
{
    tg_mesh_free(m);
    tg_mesh_report r0;
    memset(&r0, 0, sizeof r0);
    r0.example_edge[0] = r0.example_edge[1] = -1;
    if (rep) *rep = r0;
    if (len == 0) return tg_error_set(err, TG_ERR_INVALID, "%s: empty file", name);
    acc a;
    memset(&a, 0, sizeof a);
    cur c = {data, data + len, 1, name, err};
    tg_status st = TG_OK;
    int text = fmt != TG_MESH_STL && fmt != TG_MESH_PLY;
    if (text && memchr(data, 0, len))
        return tg_error_set(err, TG_ERR_INVALID, "%s: binary data (a NUL byte) in a %s text file",
                            name, tg_mesh_format_name(fmt));
    switch (fmt) {
    case TG_MESH_OBJ:
        st = read_obj(&c, &a);
        break;
    case TG_MESH_OFF:
        st = read_off(&c, &a);
        break;
    case TG_MESH_XYZ:
        st = read_xyz(&c, &a);
        break;
    case TG_MESH_PLY:
        st = read_ply(&c, &a, len, data);
        break;
    case TG_MESH_STL: {
        /* binary when the size matches the header's triangle count (binary files may start
         * with "solid" too) */
        const unsigned char *u = (const unsigned char *)data;
        int binary = 0;
        if (len >= 84) {
            uint32_t n = (uint32_t)u[80] | (uint32_t)u[81] << 8 | (uint32_t)u[82] << 16 |
                         (uint32_t)u[83] << 24;
            binary = len == 84 + 50 * (uint64_t)n;
        }
        size_t k = 0;
        while (k < len && isspace(u[k]))
            k++;
        int solid = len - k >= 5 && !memcmp(data + k, "solid", 5);
        if (!binary && len >= 84 && (!solid || memchr(data, 0, len)))
            binary = 1; /* not text: report the truncation in binary terms */
        if (binary)
            st = read_stl_binary(u, len, name, &a, err);
        else if (memchr(data, 0, len))
            st = tg_error_set(err, TG_ERR_INVALID,
                              "%s: neither ASCII STL (binary data) nor binary STL (size %zu does "
                              "not match the triangle count)",
                              name, len);
        else
            st = read_stl_ascii(&c, &a);
        break;
    }
    default:
        st = tg_error_set(err, TG_ERR_INVALID, "%s: unknown mesh format", name);
    }
    if (st) {
        acc_free(&a);
        return st;
    }
    if (a.nv == 0) {
        acc_free(&a);
        return tg_error_set(err, TG_ERR_INVALID, "%s: no vertices", name);
    }
    r0.read_verts = a.nv;
    r0.read_faces = a.faces;
    st = clean(&a, m, &r0, name, err);
    acc_free(&a);
    if (st) return st;
    if (rep) *rep = r0;
    return TG_OK;
}

tg_status tg_mesh_read(tg_mesh *m, const char *path, tg_mesh_format fmt, tg_mesh_report *rep,
                       tg_error *err)
{
    if (fmt == TG_MESH_AUTO) fmt = tg_mesh_format_from_path(path);
    if (fmt == TG_MESH_AUTO)
        return tg_error_set(err, TG_ERR_INVALID,
                            "%s: unknown mesh format (expected .obj, .off, .ply, .stl or .xyz)",
                            path);
    char *data;
    size_t len;
    tg_status st = tg_read_file(path, 0, &data, &len, err);
    if (st) return st;
    st = tg_mesh_parse(m, data, len, fmt, path, rep, err);
    free(data);
    return st;
}

/* ---- checks ------------------------------------------------------------------------- */

static int cmp_int(const void *x, const void *y)
{
    int a = *(const int *)x, b = *(const int *)y;
    return (a > b) - (a < b);
}

static int cmp_int2(const void *x, const void *y)
{
    const int *a = x, *b = y;
    return a[0] != b[0] ? (a[0] < b[0] ? -1 : 1) : (a[1] > b[1]) - (a[1] < b[1]);
}

static int link_find(int *up, int a)
{
    while (up[a] != a)
        a = up[a] = up[up[a]];
    return a;
}

/* Vertices whose link (the opposite edges of their triangles) falls apart into more than one
 * piece: two fans meet only at the vertex, which no halfedge structure (CGAL's Surface_mesh)
 * can hold although every edge may be fine. */
static tg_status count_nonmanifold_verts(const tg_mesh *m, int *count, tg_error *err)
{
    *count = 0;
    size_t n = 3 * (size_t)m->n_tris;
    int *vt = malloc(sizeof(int) * 2 * n);
    if (!vt) return tg_error_set(err, TG_ERR_NOMEM, "mesh check: out of memory");
    for (int t = 0; t < m->n_tris; t++)
        for (int k = 0; k < 3; k++) {
            vt[2 * (3 * (size_t)t + k)] = m->tri[3 * t + k];
            vt[2 * (3 * (size_t)t + k) + 1] = t;
        }
    qsort(vt, n, 2 * sizeof(int), cmp_int2);
    int *ids = NULL, *up = NULL;
    size_t cap = 0;
    tg_status st = TG_OK;
    for (size_t s = 0; s < n;) {
        size_t e = s;
        while (e < n && vt[2 * e] == vt[2 * s])
            e++;
        size_t k = e - s;
        if (2 * k > cap) {
            cap = 2 * k;
            int *ni = realloc(ids, sizeof(int) * cap),
                *nu = ni ? realloc(up, sizeof(int) * cap) : NULL;
            if (ni) ids = ni;
            if (nu) up = nu;
            if (!ni || !nu) {
                st = tg_error_set(err, TG_ERR_NOMEM, "mesh check: out of memory");
                break;
            }
        }
        int v = vt[2 * s], nid = 0;
        for (size_t q = s; q < e; q++) {
            const int *f = m->tri + 3 * (size_t)vt[2 * q + 1];
            for (int j = 0; j < 3; j++)
                if (f[j] != v) ids[nid++] = f[j];
        }
        qsort(ids, (size_t)nid, sizeof(int), cmp_int);
        int u = 0;
        for (int j = 0; j < nid; j++)
            if (j == 0 || ids[j] != ids[u - 1]) ids[u++] = ids[j];
        for (int j = 0; j < u; j++)
            up[j] = j;
        int pieces = u;
        for (size_t q = s; q < e; q++) {
            const int *f = m->tri + 3 * (size_t)vt[2 * q + 1];
            int w[2], c = 0;
            for (int j = 0; j < 3 && c < 2; j++)
                if (f[j] != v) w[c++] = f[j];
            if (c < 2) continue;
            int *a = bsearch(&w[0], ids, (size_t)u, sizeof(int), cmp_int);
            int *b = bsearch(&w[1], ids, (size_t)u, sizeof(int), cmp_int);
            int ra = link_find(up, (int)(a - ids)), rb = link_find(up, (int)(b - ids));
            if (ra != rb) {
                up[ra] = rb;
                pieces--;
            }
        }
        if (pieces > 1) (*count)++;
        s = e;
    }
    free(ids);
    free(up);
    free(vt);
    return st;
}

tg_status tg_mesh_check(const tg_mesh *m, tg_mesh_report *rep, tg_error *err)
{
    rep->open_edges = rep->nonmanifold_edges = rep->misoriented_edges = 0;
    rep->nonmanifold_verts = 0;
    rep->example_edge[0] = rep->example_edge[1] = -1;
    if (m->n_tris == 0) return TG_OK;
    size_t ne = 3 * (size_t)m->n_tris;
    hedge *h = sorted_edges(m->tri, m->n_tris);
    if (!h) return tg_error_set(err, TG_ERR_NOMEM, "mesh check: out of memory");
    for (size_t s = 0; s < ne;) {
        size_t t = s;
        int sum = 0;
        while (t < ne && h[t].a == h[s].a && h[t].b == h[s].b)
            sum += h[t++].dir;
        size_t cnt = t - s;
        int badedge = 1;
        if (cnt == 1)
            rep->open_edges++;
        else if (cnt > 2)
            rep->nonmanifold_edges++;
        else if (sum != 0)
            rep->misoriented_edges++;
        else
            badedge = 0;
        if (badedge && rep->example_edge[0] < 0) {
            rep->example_edge[0] = h[s].a;
            rep->example_edge[1] = h[s].b;
        }
        s = t;
    }
    free(h);
    return count_nonmanifold_verts(m, &rep->nonmanifold_verts, err);
}

tg_status tg_mesh_to_off(const tg_mesh *m, char **out, size_t *len, tg_error *err)
{
    tg_buf b = {0};
    tg_buf_printf(&b, "OFF\n%d %d 0\n", m->n_verts, m->n_tris);
    for (int i = 0; i < m->n_verts; i++)
        tg_buf_printf(&b, "%.17g %.17g %.17g\n", m->v[3 * i], m->v[3 * i + 1], m->v[3 * i + 2]);
    for (int t = 0; t < m->n_tris; t++)
        tg_buf_printf(&b, "3 %d %d %d\n", m->tri[3 * t], m->tri[3 * t + 1], m->tri[3 * t + 2]);
    if (b.failed) {
        tg_buf_free(&b);
        return tg_error_set(err, TG_ERR_NOMEM, "OFF: out of memory");
    }
    *out = b.data;
    *len = b.len;
    return TG_OK;
}
