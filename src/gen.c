/* gen.c: see gen.h. Hand-written: the shapes are a few formulas each. */
#include "gen.h"

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "util.h"

#define TG_PI 3.14159265358979323846

double tg_gen_prism_stable_twist(int n)
{
    return TG_PI / 2 + TG_PI / n;
}

tg_status tg_gen_prism(tg_structure *s, int n, double twist, double height, double radius,
                       tg_error *err)
{
    if (n < 3 || n > 100000)
        return tg_error_set(err, TG_ERR_INVALID, "a prism needs 3 or more struts (got %d)", n);
    if (!(height > 0) || !(radius > 0) || !isfinite(height) || !isfinite(radius) ||
        !isfinite(twist))
        return tg_error_set(err, TG_ERR_INVALID, "prism height and radius must be positive");
    tg_status st = tg_structure_alloc(s, 2 * n, n, 3 * n, err);
    if (st) return st;
    for (int i = 0; i < n; i++) {
        double a = 2 * TG_PI * i / n;
        s->nodes[3 * i] = radius * cos(a);
        s->nodes[3 * i + 1] = radius * sin(a);
        s->nodes[3 * i + 2] = 0.0;
        s->nodes[3 * (n + i)] = radius * cos(a + twist);
        s->nodes[3 * (n + i) + 1] = radius * sin(a + twist);
        s->nodes[3 * (n + i) + 2] = height;
        s->struts[i] = (tg_pair){i, n + i};
        s->cables[i] = (tg_pair){i, (i + 1) % n};
        s->cables[n + i] = (tg_pair){n + i, n + (i + 1) % n};
        s->cables[2 * n + i] = (tg_pair){i, n + (i + n - 1) % n};
    }
    snprintf(s->units, sizeof s->units, "m");
    return TG_OK;
}

/* Node (group g, s1, s2): g cycles the axes, s1 = +-1 picks the strut, s2 = +-1 its end. */
static void ico_node(int g, int s1, int s2, double a, double b, double *x)
{
    double v[3] = {0.0, s1 * a, s2 * b};
    for (int c = 0; c < 3; c++)
        x[(c + g) % 3] = v[c];
}

tg_status tg_gen_icosahedron(tg_structure *s, double L, double gap, tg_error *err)
{
    if (!(L > 0) || !isfinite(L))
        return tg_error_set(err, TG_ERR_INVALID, "strut length must be positive");
    if (gap <= 0) gap = L / 2;
    if (!isfinite(gap)) return tg_error_set(err, TG_ERR_INVALID, "gap must be finite");
    tg_status st = tg_structure_alloc(s, 12, 6, 24, err);
    if (st) return st;
    double reg[36];
    const double phi = (1 + sqrt(5.0)) / 2;
    int idx = 0;
    for (int g = 0; g < 3; g++)
        for (int s1 = -1; s1 <= 1; s1 += 2)
            for (int s2 = -1; s2 <= 1; s2 += 2) {
                ico_node(g, s1, s2, gap / 2, L / 2, s->nodes + 3 * idx);
                ico_node(g, s1, s2, 1.0, phi, reg + 3 * idx);
                idx++;
            }
    /* Struts: same group and s1, opposite ends. Cables: the edges of the regular
     * icosahedron (length 2 at a = 1, b = phi) except the 6 joining the two struts of a
     * group at the same end. */
    int ns = 0, nc = 0;
    for (int i = 0; i < 12; i++)
        for (int j = i + 1; j < 12; j++) {
            int same_group = i / 4 == j / 4;
            int same_strut = same_group && (i % 4) / 2 == (j % 4) / 2;
            if (same_strut) {
                s->struts[ns++] = (tg_pair){i, j};
                continue;
            }
            double d2 = 0;
            for (int c = 0; c < 3; c++)
                d2 += (reg[3 * i + c] - reg[3 * j + c]) * (reg[3 * i + c] - reg[3 * j + c]);
            if (fabs(d2 - 4.0) < 1e-9 && !same_group) s->cables[nc++] = (tg_pair){i, j};
        }
    if (ns != 6 || nc != 24)
        return tg_error_set(err, TG_ERR_INTERNAL, "icosahedron: %d struts, %d cables", ns, nc);
    snprintf(s->units, sizeof s->units, "m");
    return TG_OK;
}

tg_status tg_gen_bridge(tg_structure *s, int panels, double span, double height, double width,
                        tg_error *err)
{
    if (panels < 1 || panels > 10000)
        return tg_error_set(err, TG_ERR_INVALID, "bridge: --panels must be in 1..10000 (got %d)",
                            panels);
    if (!(span > 0) || !(height > 0) || !(width > 0) || !isfinite(span) || !isfinite(height) ||
        !isfinite(width))
        return tg_error_set(err, TG_ERR_INVALID,
                            "bridge: span, height and width must be positive and finite");
    int side = 2 * panels + 1; /* nodes per side: b_0..b_P, then t_0..t_{P-1} */
    int per_side = panels + (panels - 1) + 2 * panels;
    tg_status st = tg_structure_alloc(s, 2 * side, 2 * per_side + side, 0, err);
    if (st) return st;
    int k = 0;
    for (int y = 0; y < 2; y++) {
        int o = y * side;
        for (int i = 0; i <= panels; i++) {
            double *x = s->nodes + 3 * (o + i);
            x[0] = span * i / panels;
            x[1] = width * y;
            x[2] = 0;
        }
        for (int i = 0; i < panels; i++) {
            double *x = s->nodes + 3 * (o + panels + 1 + i);
            x[0] = span * (i + 0.5) / panels;
            x[1] = width * y;
            x[2] = height;
        }
        for (int i = 0; i < panels; i++) {
            int b = o + i, t = o + panels + 1 + i;
            s->struts[k++] = (tg_pair){b, b + 1};
            s->struts[k++] = (tg_pair){b, t};
            s->struts[k++] = (tg_pair){b + 1, t};
            if (i + 1 < panels) s->struts[k++] = (tg_pair){t, t + 1};
        }
    }
    for (int i = 0; i < side; i++)
        s->struts[k++] = (tg_pair){i, side + i};
    if (k != s->n_struts)
        return tg_error_set(err, TG_ERR_INTERNAL, "bridge: %d struts, expected %d", k, s->n_struts);
    snprintf(s->units, sizeof s->units, "m");
    return TG_OK;
}

typedef struct nb {
    double d;
    int j;
} nb;

static int cmp_nb(const void *x, const void *y)
{
    const nb *a = x, *b = y;
    if (a->d != b->d) return a->d < b->d ? -1 : 1;
    return a->j - b->j;
}

tg_status tg_gen_random(tg_structure *s, int n, int knn, uint64_t seed, tg_error *err)
{
    if (n < 4 || n % 2 || n > 200000)
        return tg_error_set(err, TG_ERR_INVALID,
                            "a random structure needs an even node count of at least 4 (got %d)",
                            n);
    if (knn < 1 || knn >= n)
        return tg_error_set(err, TG_ERR_INVALID, "--knn must be in 1..%d", n - 1);
    tg_rng r;
    tg_rng_seed(&r, seed);
    int *perm = malloc(sizeof(int) * (size_t)n);
    nb *cand = malloc(sizeof(nb) * (size_t)n);
    char *adj = NULL;
    tg_pair *cab = malloc(sizeof(tg_pair) * (size_t)n * (size_t)knn);
    double *pts = malloc(sizeof(double) * 3 * (size_t)n);
    int *mate = malloc(sizeof(int) * (size_t)n);
    tg_status st = TG_OK;
    if (!perm || !cand || !cab || !pts || !mate) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int i = 0; i < 3 * n; i++)
        pts[i] = tg_rng_uniform(&r);
    for (int i = 0; i < n; i++)
        perm[i] = i;
    for (int i = n - 1; i > 0; i--) {
        int j = (int)tg_rng_below(&r, (uint64_t)i + 1);
        int t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    for (int k = 0; k < n / 2; k++) {
        mate[perm[2 * k]] = perm[2 * k + 1];
        mate[perm[2 * k + 1]] = perm[2 * k];
    }
    /* kNN by brute force: O(n^2 log n), fine for generated tests of <= a few thousand. */
    int nc = 0;
    for (int i = 0; i < n; i++) {
        int c = 0;
        for (int j = 0; j < n; j++) {
            if (j == i) continue;
            double d = 0;
            for (int q = 0; q < 3; q++)
                d += (pts[3 * i + q] - pts[3 * j + q]) * (pts[3 * i + q] - pts[3 * j + q]);
            cand[c++] = (nb){d, j};
        }
        qsort(cand, (size_t)c, sizeof *cand, cmp_nb);
        for (int q = 0; q < knn; q++) {
            int j = cand[q].j;
            if (j == mate[i]) continue;
            int a = i < j ? i : j, b = i < j ? j : i;
            int dup = 0;
            for (int t = 0; t < nc && !dup; t++)
                dup = cab[t].a == a && cab[t].b == b;
            if (!dup) cab[nc++] = (tg_pair){a, b};
        }
    }
    if ((st = tg_structure_alloc(s, n, n / 2, nc, err))) goto done;
    memcpy(s->nodes, pts, sizeof(double) * 3 * (size_t)n);
    for (int k = 0; k < n / 2; k++) {
        int a = perm[2 * k], b = perm[2 * k + 1];
        s->struts[k] = (tg_pair){a < b ? a : b, a < b ? b : a};
    }
    memcpy(s->cables, cab, sizeof(tg_pair) * (size_t)nc);
    snprintf(s->units, sizeof s->units, "m");
done:
    free(perm);
    free(cand);
    free(adj);
    free(cab);
    free(pts);
    free(mate);
    return st;
}

void tg_gen_perturb(tg_structure *s, double eps, uint64_t seed)
{
    if (!(eps > 0)) return;
    double l = tg_structure_diagonal(s);
    tg_rng r;
    tg_rng_seed(&r, seed);
    for (int i = 0; i < 3 * s->n_nodes; i++)
        s->nodes[i] += tg_rng_range(&r, -eps, eps) * l;
}
