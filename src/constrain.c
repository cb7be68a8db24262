/* constrain.c: see constrain.h. Paper Sec. 5.4, "Geometric Constraints". */
#include "constrain.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "connect.h"
#include "geom_cgal.h"
#include "linalg.h"
#include "stability.h"
#include "tg_json.h"
#include "tg_tol.h"
#include "util.h"

const char *tg_constrain_reason_name(tg_constrain_reason r)
{
    switch (r) {
    case TG_CONSTRAIN_DONE:
        return "done";
    case TG_CONSTRAIN_MAX_ROUNDS:
        return "max_rounds";
    case TG_CONSTRAIN_FORMFIND_FAILED:
        return "formfind_failed";
    case TG_CONSTRAIN_STALLED:
        return "stalled";
    }
    return "?";
}

void tg_constrain_result_free(tg_constrain_result *r)
{
    if (!r) return;
    tg_structure_free(&r->shape);
    memset(r, 0, sizeof *r);
}

typedef struct ctx {
    const tg_structure *s;
    const tg_constraint_set *c;
    const double *ref; /* the positions the shape groups keep */
    tg_geom_tree *zone;
    double l0;
    double push;    /* overshoot of every projection, so that it lands inside the tolerance */
    double tol_len; /* the tolerance in model units */
    tg_error *err;
    /* Per strut pair (k < l, index k * ns + l): how much farther than D the projection
     * pushes them, the sum of what form-finding gave back in earlier rounds (see
     * strut_overshoot). NULL until the overshoot rounds begin. */
    double *pair_extra;
    int ns;
} ctx;

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double norm3(const double *a)
{
    return sqrt(dot3(a, a));
}

/* ---- local steps: each returns its worst violation (model units) and adds targets ---- */

typedef struct targets {
    double *acc; /* 3n: sum of targets */
    double *w;   /* n: number of targets */
} targets;

static void add_target(targets *t, int i, const double *x)
{
    if (!t) return;
    for (int k = 0; k < 3; k++)
        t->acc[3 * i + k] += x[k];
    t->w[i] += 1;
}

/* Move member (i0, i1) so that its point at parameter u moves by v: the end points move
 * in proportion to their barycentric weights, scaled so that the point moves exactly v. */
static void add_member_push(targets *t, const double *p, int i0, int i1, double u, const double *v)
{
    double w0 = 1 - u, w1 = u, den = w0 * w0 + w1 * w1, x[3];
    for (int k = 0; k < 3; k++)
        x[k] = p[3 * i0 + k] + v[k] * w0 / den;
    add_target(t, i0, x);
    for (int k = 0; k < 3; k++)
        x[k] = p[3 * i1 + k] + v[k] * w1 / den;
    add_target(t, i1, x);
}

/* Least-squares plane of a group: centroid c and unit normal n (the covariance's
 * eigenvector of the smallest eigenvalue). */
static tg_status group_plane(ctx *cx, const double *p, const int *nodes, int m, double c[3],
                             double n[3])
{
    double axes[9], w[3];
    tg_status st = tg_la_point_axes(p, nodes, m, c, axes, w, cx->err);
    if (st) return st;
    for (int k = 0; k < 3; k++)
        n[k] = axes[k]; /* column 0: smallest eigenvalue */
    return TG_OK;
}

static tg_status local_planar(ctx *cx, const double *p, targets *t, double *worst)
{
    const tg_node_groups *g = &cx->c->planar;
    for (int q = 0; q < g->n_groups; q++) {
        const int *nodes = g->nodes + g->start[q];
        int m = g->start[q + 1] - g->start[q];
        double c[3], n[3];
        tg_status st = group_plane(cx, p, nodes, m, c, n);
        if (st) return st;
        for (int a = 0; a < m; a++) {
            const double *x = p + 3 * nodes[a];
            double d[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]}, h = dot3(d, n), y[3];
            if (fabs(h) > *worst) *worst = fabs(h);
            for (int k = 0; k < 3; k++)
                y[k] = x[k] - h * n[k];
            add_target(t, nodes[a], y);
        }
    }
    return TG_OK;
}

/* Horn 1987: the rotation minimising sum |R a_i - b_i|^2 over the centred point sets is
 * given by the unit quaternion that is the eigenvector of the largest eigenvalue of a 4x4
 * matrix built from their cross-covariance. */
tg_status tg_rigid_align(const double *ref, const double *cur, int m, const int *idx, double R[9],
                         double t[3], double *rms, tg_error *err)
{
    if (m < 1) return tg_error_set(err, TG_ERR_INVALID, "rigid alignment of an empty group");
    double ca[3] = {0}, cb[3] = {0}, S[9] = {0};
    for (int i = 0; i < m; i++) {
        int v = idx ? idx[i] : i;
        for (int k = 0; k < 3; k++) {
            ca[k] += ref[3 * v + k] / m;
            cb[k] += cur[3 * v + k] / m;
        }
    }
    for (int i = 0; i < m; i++) {
        int v = idx ? idx[i] : i;
        for (int r = 0; r < 3; r++)
            for (int q = 0; q < 3; q++)
                S[3 * r + q] += (ref[3 * v + r] - ca[r]) * (cur[3 * v + q] - cb[q]);
    }
    double xx = S[0], xy = S[1], xz = S[2], yx = S[3], yy = S[4], yz = S[5], zx = S[6], zy = S[7],
           zz = S[8];
    double N[16] = {xx + yy + zz, yz - zy, zx - xz, xy - yx,      yz - zy,       xx - yy - zz,
                    xy + yx,      zx + xz, zx - xz, xy + yx,      -xx + yy - zz, yz + zy,
                    xy - yx,      zx + xz, yz + zy, -xx - yy + zz};
    double w[4];
    tg_status st = tg_la_sym_eig(4, N, 1, w, err);
    if (st) return st;
    tg_quat_rotation(N + 12, R); /* column 3: the largest eigenvalue's unit vector */
    for (int r = 0; r < 3; r++)
        t[r] = cb[r] - (R[3 * r] * ca[0] + R[3 * r + 1] * ca[1] + R[3 * r + 2] * ca[2]);
    if (rms) {
        double e2 = 0;
        for (int i = 0; i < m; i++) {
            int v = idx ? idx[i] : i;
            for (int r = 0; r < 3; r++) {
                double y = t[r] + R[3 * r] * ref[3 * v] + R[3 * r + 1] * ref[3 * v + 1] +
                           R[3 * r + 2] * ref[3 * v + 2];
                e2 += (y - cur[3 * v + r]) * (y - cur[3 * v + r]);
            }
        }
        *rms = sqrt(e2 / m);
    }
    return TG_OK;
}

static tg_status local_shape(ctx *cx, const double *p, targets *t, double *worst)
{
    const tg_node_groups *g = &cx->c->shape;
    tg_status st = TG_OK;
    for (int q = 0; q < g->n_groups && !st; q++) {
        const int *nodes = g->nodes + g->start[q];
        int m = g->start[q + 1] - g->start[q];
        double R[9], tr[3];
        if ((st = tg_rigid_align(cx->ref, p, m, nodes, R, tr, NULL, cx->err))) break;
        for (int i = 0; i < m; i++) {
            const double *a = cx->ref + 3 * nodes[i];
            double y[3], d[3];
            for (int r = 0; r < 3; r++) {
                y[r] = tr[r] + R[3 * r] * a[0] + R[3 * r + 1] * a[1] + R[3 * r + 2] * a[2];
                d[r] = y[r] - p[3 * nodes[i] + r];
            }
            if (norm3(d) > *worst) *worst = norm3(d);
            add_target(t, nodes[i], y);
        }
    }
    return st;
}

/* A unit vector perpendicular to both directions (or to the first, when parallel). */
static void perpendicular(const double *d1, const double *d2, double u[3])
{
    u[0] = d1[1] * d2[2] - d1[2] * d2[1];
    u[1] = d1[2] * d2[0] - d1[0] * d2[2];
    u[2] = d1[0] * d2[1] - d1[1] * d2[0];
    double l = norm3(u);
    if (l < 1e-12 * (norm3(d1) * norm3(d2) + 1e-300)) {
        const double ax[3] = {fabs(d1[0]) < 0.9 ? 1.0 : 0.0, fabs(d1[0]) < 0.9 ? 0.0 : 1.0, 0};
        u[0] = d1[1] * ax[2] - d1[2] * ax[1];
        u[1] = d1[2] * ax[0] - d1[0] * ax[2];
        u[2] = d1[0] * ax[1] - d1[1] * ax[0];
        l = norm3(u);
    }
    for (int k = 0; k < 3; k++)
        u[k] /= l;
}

/* The struts the distance applies to (strut_count limits it to the first ones). */
static int constrained_struts(const ctx *cx)
{
    int n = cx->s->n_struts, c = cx->c->strut_count;
    return c > 0 && c < n ? c : n;
}

/* Struts closer than D: their closest points pushed apart to D (+ the overshoot; when
 * projecting, t != NULL, also + the pair's extra). worst is the largest shortfall (against
 * D + extra when projecting, against D when measuring); *min_dist the smallest distance. */
static void local_struts(ctx *cx, const double *p, targets *t, double *worst, double *min_dist)
{
    const tg_structure *s = cx->s;
    int ns = constrained_struts(cx);
    for (int k = 0; k < ns; k++)
        for (int l = k + 1; l < ns; l++) {
            tg_pair a = s->struts[k], b = s->struts[l];
            if (tg_pair_shares_node(a, b)) continue;
            const double *p0 = p + 3 * a.a, *p1 = p + 3 * a.b, *q0 = p + 3 * b.a, *q1 = p + 3 * b.b;
            double u, v, d = tg_segment_closest(p0, p1, q0, q1, &u, &v);
            if (d < *min_dist) *min_dist = d;
            double D = cx->c->min_strut_distance;
            if (!(D > 0)) continue;
            if (t && cx->pair_extra) D += cx->pair_extra[(size_t)k * (size_t)ns + (size_t)l];
            if (d >= D) continue;
            if (D - d > *worst) *worst = D - d;
            double x[3], e[3];
            for (int r = 0; r < 3; r++)
                x[r] = (p0[r] + u * (p1[r] - p0[r])) - (q0[r] + v * (q1[r] - q0[r]));
            if (d > 1e-12 * cx->l0) {
                for (int r = 0; r < 3; r++)
                    e[r] = x[r] / d;
            } else {
                double d1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]},
                       d2[3] = {q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]};
                perpendicular(d1, d2, e);
            }
            double half = 0.5 * (D + cx->push - d), va[3], vb[3];
            for (int r = 0; r < 3; r++) {
                va[r] = half * e[r];
                vb[r] = -half * e[r];
            }
            add_member_push(t, p, a.a, a.b, u, va);
            add_member_push(t, p, b.a, b.b, v, vb);
        }
}

/* How deep x is inside the zone (0 outside or on it), and the push that takes it out. */
static tg_status zone_depth(ctx *cx, const double *x, double *depth, double push[3])
{
    int side = -1;
    tg_status st = tg_geom_point_side(cx->zone, x, &side, cx->err);
    *depth = 0;
    if (st || side != 1) return st;
    double q[3];
    if ((st = tg_geom_closest_point(cx->zone, x, q, cx->err))) return st;
    double v[3] = {q[0] - x[0], q[1] - x[1], q[2] - x[2]}, l = norm3(v);
    *depth = l;
    for (int k = 0; k < 3; k++)
        push[k] = l > 0 ? v[k] * (1 + cx->push / l) : 0;
    if (l == 0) push[2] = cx->push; /* on the surface to rounding: any small push */
    return TG_OK;
}

static tg_status local_zone(ctx *cx, const double *p, targets *t, double *worst, int *nodes_in,
                            int *members_in)
{
    const tg_structure *s = cx->s;
    tg_status st;
    if (nodes_in) *nodes_in = 0;
    for (int i = 0; i < s->n_nodes; i++) {
        double dep, v[3];
        if ((st = zone_depth(cx, p + 3 * i, &dep, v))) return st;
        if (dep <= 0) continue;
        if (nodes_in && dep > cx->tol_len) ++*nodes_in;
        if (dep > *worst) *worst = dep;
        double y[3] = {p[3 * i] + v[0], p[3 * i + 1] + v[1], p[3 * i + 2] + v[2]};
        add_target(t, i, y);
    }
    int m = tg_structure_n_members(s);
    if (members_in) *members_in = 0;
    for (int k = 0; k < m; k++) {
        tg_pair e = tg_structure_member(s, k);
        double dep, u, x[3], v[3];
        if ((st = tg_geom_segment_deepest(cx->zone, p + 3 * e.a, p + 3 * e.b, TG_CONSTRAIN_SAMPLES,
                                          &dep, &u, cx->err)))
            return st;
        if (dep <= 0) continue;
        for (int r = 0; r < 3; r++)
            x[r] = p[3 * e.a + r] + u * (p[3 * e.b + r] - p[3 * e.a + r]);
        double d2;
        if ((st = zone_depth(cx, x, &d2, v))) return st;
        if (d2 <= 0) continue; /* on the surface to rounding */
        if (d2 > *worst) *worst = d2;
        if (members_in && d2 > cx->tol_len) ++*members_in;
        add_member_push(t, p, e.a, e.b, u, v);
    }
    return TG_OK;
}

/* One local pass over every constraint. With t NULL it only measures. */
static tg_status local_all(ctx *cx, const double *p, targets *t, tg_constraint_residuals *r)
{
    memset(r, 0, sizeof *r);
    double gap = 0, plan = 0, shp = 0, zone = 0, mind = INFINITY;
    tg_status st = TG_OK;
    local_struts(cx, p, t, &gap, &mind);
    if (!st) st = local_planar(cx, p, t, &plan);
    if (!st) st = local_shape(cx, p, t, &shp);
    if (!st && cx->zone) st = local_zone(cx, p, t, &zone, &r->zone_nodes, &r->zone_members);
    r->strut_gap = gap / cx->l0;
    r->min_strut_distance = isfinite(mind) ? mind / cx->l0 : NAN;
    r->planarity = plan / cx->l0;
    r->shape = shp / cx->l0;
    r->zone_depth = zone / cx->l0;
    r->worst = fmax(fmax(r->strut_gap, r->planarity), fmax(r->shape, r->zone_depth));
    return st;
}

static tg_status residuals(ctx *cx, const double *p, tg_constraint_residuals *r)
{
    return local_all(cx, p, NULL, r);
}

static int satisfied(const tg_constraint_residuals *r, double tol)
{
    return r->worst <= tol && r->zone_members == 0 && r->zone_nodes == 0;
}

/* Step 1 of constrain.h: local-global iterations on p (in place). */
static tg_status project(ctx *cx, double *p, double tol, int max_it, int *iterations)
{
    int n = cx->s->n_nodes;
    targets t = {calloc(3 * (size_t)n, sizeof(double)), calloc((size_t)n, sizeof(double))};
    tg_status st = TG_OK;
    if (!t.acc || !t.w) st = tg_error_set(cx->err, TG_ERR_NOMEM, "constrain: out of memory");
    int it = 0;
    for (; !st && it < max_it; it++) {
        memset(t.acc, 0, sizeof(double) * 3 * (size_t)n);
        memset(t.w, 0, sizeof(double) * (size_t)n);
        tg_constraint_residuals r;
        if ((st = local_all(cx, p, &t, &r))) break;
        if (r.worst <= 0.5 * tol) break;
        /* global: the proximal mean of a node's targets and its position */
        for (int i = 0; i < n; i++)
            if (t.w[i] > 0)
                for (int k = 0; k < 3; k++)
                    p[3 * i + k] = (p[3 * i + k] + t.acc[3 * i + k]) / (1 + t.w[i]);
    }
    *iterations = it;
    free(t.acc);
    free(t.w);
    return st;
}

/* Form-finding from a projected shape may walk back along a flex that closes a strut gap
 * again, round after round (CGAL's blade.off: pushed 0.0099 of the diagonal apart, given
 * back 0.0077 in 3-4 steps, 28 rounds alike until the stall rule stopped them), while a
 * shape pushed farther comes back rigid and far enough apart (blade: pushed to 3x the
 * distance, it keeps 1.07x). So once the plain rounds have stalled on a strut gap, every
 * pair form-finding leaves closer than D is pushed farther by the next projection, by the
 * sum of what it gave back so far, until the rounds stall again. Only those pairs: a
 * larger D for all would move struts that never needed it. Not from the first round: an
 * overshoot makes each form-finding longer (a bench arch at 56 seeds: 23 steps a round
 * instead of 23 falling to 1) and it stalled sooner where the plain rounds converge. */
static void strut_overshoot(ctx *cx, const double *p)
{
    double D = cx->c->min_strut_distance;
    if (!cx->pair_extra || !(D > 0)) return;
    const tg_structure *s = cx->s;
    int ns = cx->ns;
    for (int k = 0; k < ns; k++)
        for (int l = k + 1; l < ns; l++) {
            tg_pair a = s->struts[k], b = s->struts[l];
            if (tg_pair_shares_node(a, b)) continue;
            double u, v,
                d = tg_segment_closest(p + 3 * a.a, p + 3 * a.b, p + 3 * b.a, p + 3 * b.b, &u, &v);
            if (d < D) cx->pair_extra[(size_t)k * (size_t)ns + (size_t)l] += D - d;
        }
}

static tg_status check_groups(const tg_node_groups *g, int n, int min_size, const char *what,
                              tg_error *err)
{
    if (g->n_groups < 0 || (g->n_groups > 0 && (!g->start || !g->nodes)))
        return tg_error_set(err, TG_ERR_INVALID, "constrain: bad %s group list", what);
    for (int q = 0; q < g->n_groups; q++) {
        int a = g->start[q], b = g->start[q + 1];
        if (b - a < min_size)
            return tg_error_set(err, TG_ERR_INVALID,
                                "constrain: %s group %d has %d nodes; it needs at least %d", what,
                                q + 1, b - a, min_size);
        for (int i = a; i < b; i++) {
            if (g->nodes[i] < 0 || g->nodes[i] >= n)
                return tg_error_set(err, TG_ERR_INVALID,
                                    "constrain: %s group %d names node %d; the structure has "
                                    "nodes 0..%d",
                                    what, q + 1, g->nodes[i], n - 1);
            for (int j = a; j < i; j++)
                if (g->nodes[j] == g->nodes[i])
                    return tg_error_set(err, TG_ERR_INVALID,
                                        "constrain: %s group %d names node %d twice", what, q + 1,
                                        g->nodes[i]);
        }
    }
    return TG_OK;
}

tg_status tg_constraint_set_check(const tg_constraint_set *c, int n_nodes, tg_error *err)
{
    if (!(c->min_strut_distance >= 0) || !isfinite(c->min_strut_distance))
        return tg_error_set(err, TG_ERR_INVALID,
                            "constrain: the minimal strut distance must be a distance >= 0");
    tg_status st = check_groups(&c->planar, n_nodes, 4, "planar", err);
    return st ? st : check_groups(&c->shape, n_nodes, 2, "shape", err);
}

static void report(const tg_constrain_options *o, int round, const char *step, double res,
                   int rigid, int iterations)
{
    if (!o->progress) return;
    tg_constrain_progress p = {round, step, res, rigid, iterations};
    o->progress(o->progress_ctx, &p);
}

tg_status tg_constrain(const tg_structure *s, const tg_constraint_set *c,
                       const tg_constrain_options *opt, tg_constrain_result *out, tg_error *err)
{
    memset(out, 0, sizeof *out);
    double t0 = tg_now();
    double tol = opt->tolerance > 0 ? opt->tolerance : TG_TOL_CONSTRAINT;
    int max_rounds = opt->max_rounds > 0 ? opt->max_rounds : TG_CONSTRAIN_ROUNDS;
    int max_it = opt->max_projection_iterations > 0 ? opt->max_projection_iterations : 2000;
    if (!(opt->tolerance >= 0) || !isfinite(opt->tolerance) || opt->max_rounds < 0 ||
        opt->max_projection_iterations < 0)
        return tg_error_set(err, TG_ERR_INVALID,
                            "constrain: tolerance, rounds and iterations must be >= 0");
    tg_status st = tg_constraint_set_check(c, s->n_nodes, err);
    if (st) return st;
    ctx cx = {s, c, NULL, NULL, tg_structure_diagonal(s), 0, 0, err, NULL, 0};
    if (!(cx.l0 > 0)) return tg_error_set(err, TG_ERR_INVALID, "constrain: a structure of no size");
    cx.push = 0.25 * tol * cx.l0;
    cx.tol_len = tol * cx.l0;
    int n3 = 3 * s->n_nodes;
    double *p = malloc(sizeof(double) * (size_t)n3), *ref = malloc(sizeof(double) * (size_t)n3);
    double *stable_p = malloc(sizeof(double) * (size_t)n3);
    tg_formfind_result ff = {0};
    cx.ns = constrained_struts(&cx);
    if (!p || !ref || !stable_p) {
        st = tg_error_set(err, TG_ERR_NOMEM, "constrain: out of memory");
        goto out;
    }
    memcpy(ref, s->nodes, sizeof(double) * (size_t)n3);
    memcpy(p, ref, sizeof(double) * (size_t)n3);
    cx.ref = c->shape_ref ? c->shape_ref : ref;
    if (c->forbidden) {
        tg_mesh_report mr;
        if ((st = tg_mesh_check(c->forbidden, &mr, err))) goto out;
        if (mr.open_edges || mr.nonmanifold_edges) {
            st = tg_error_set(err, TG_ERR_INVALID,
                              "constrain: the forbidden zone must be a closed mesh (%d open, %d "
                              "non-manifold edges): it has no inside otherwise",
                              mr.open_edges, mr.nonmanifold_edges);
            goto out;
        }
        if ((st = tg_geom_tree_new(c->forbidden->v, c->forbidden->n_verts, c->forbidden->tri,
                                   c->forbidden->n_tris, &cx.zone, err))) {
            tg_error_prefix(err, "forbidden zone");
            goto out;
        }
    }
    if ((st = residuals(&cx, p, &out->before))) goto out;
    int rigid = 0, have_stable = 0;
    if ((st = tg_first_order_rigid_at(s, p, opt->seed, 0, opt->interrupt, &rigid, err))) goto out;
    if (rigid) {
        memcpy(stable_p, p, sizeof(double) * (size_t)n3);
        have_stable = 1;
    }
    out->reason = TG_CONSTRAIN_MAX_ROUNDS;
    if (rigid && satisfied(&out->before, tol)) {
        out->reason = TG_CONSTRAIN_DONE;
    } else {
        double best_after = INFINITY;
        int best_round = 0, overshoot = 0;
        for (int round = 1; round <= max_rounds; round++) {
            if (opt->interrupt && *opt->interrupt) {
                st = tg_error_set(err, TG_ERR_INTERRUPTED, "constrain: interrupted");
                goto out;
            }
            out->rounds = round;
            int its = 0;
            if ((st = project(&cx, p, tol, max_it, &its))) goto out;
            out->projection_iterations += its;
            tg_constraint_residuals r;
            if ((st = residuals(&cx, p, &r)) ||
                (st = tg_first_order_rigid_at(s, p, opt->seed, 0, opt->interrupt, &rigid, err)))
                goto out;
            report(opt, round, "projection", r.worst, rigid, its);
            if (rigid && satisfied(&r, tol)) {
                memcpy(stable_p, p, sizeof(double) * (size_t)n3);
                have_stable = 1;
                out->reason = TG_CONSTRAIN_DONE;
                break;
            }
            /* Sec. 5.3 from the projected shape */
            tg_structure q = *s;
            q.nodes = p;
            tg_formfind_options fo = opt->formfind;
            fo.seed = opt->seed + (uint64_t)round;
            fo.interrupt = opt->interrupt;
            fo.progress = NULL;
            tg_formfind_result_free(&ff);
            if ((st = tg_formfind(&q, &fo, &ff, err))) goto out;
            out->formfind_iterations += ff.iterations;
            if (!ff.stable) {
                report(opt, round, "formfind", r.worst, 0, ff.iterations);
                out->reason = TG_CONSTRAIN_FORMFIND_FAILED;
                break;
            }
            memcpy(p, ff.shape.nodes, sizeof(double) * (size_t)n3);
            memcpy(stable_p, p, sizeof(double) * (size_t)n3);
            have_stable = 1;
            if ((st = residuals(&cx, p, &r))) goto out;
            report(opt, round, "formfind", r.worst, 1, ff.iterations);
            if (satisfied(&r, tol)) {
                out->reason = TG_CONSTRAIN_DONE;
                break;
            }
            if (overshoot) strut_overshoot(&cx, p);
            /* stalled: the rounds no longer close the gap form-finding reopens */
            if (r.worst < best_after * (1 - TG_CONSTRAIN_PROGRESS)) {
                best_after = r.worst;
                best_round = round;
            } else if (round - best_round >= TG_CONSTRAIN_STALL_ROUNDS) {
                if (overshoot || !(r.strut_gap > tol)) {
                    out->reason = TG_CONSTRAIN_STALLED;
                    break;
                }
                /* strut_overshoot: a second chance (ns^2 doubles, only now) */
                cx.pair_extra = calloc((size_t)cx.ns * (size_t)cx.ns, sizeof(double));
                if (!cx.pair_extra) {
                    st = tg_error_set(err, TG_ERR_NOMEM, "constrain: out of memory");
                    goto out;
                }
                overshoot = 1;
                out->overshoot_round = round + 1;
                strut_overshoot(&cx, p);
                best_after = r.worst;
                best_round = round;
            }
        }
    }
    if ((st = tg_structure_copy(&out->shape, s, err))) goto out;
    memcpy(out->shape.nodes, have_stable ? stable_p : ref, sizeof(double) * (size_t)n3);
    out->stable = have_stable;
    if ((st = residuals(&cx, out->shape.nodes, &out->after))) goto out;
    out->satisfied = satisfied(&out->after, tol);
    if (out->reason == TG_CONSTRAIN_DONE && !(out->satisfied && out->stable))
        out->reason = TG_CONSTRAIN_MAX_ROUNDS;
    tg_node_displacement(s->n_nodes, out->shape.nodes, ref, cx.l0, &out->delta, &out->Delta);
out:
    out->seconds = tg_now() - t0;
    tg_formfind_result_free(&ff);
    tg_geom_tree_free(cx.zone);
    free(cx.pair_extra);
    free(p);
    free(ref);
    free(stable_p);
    if (st) tg_structure_free(&out->shape);
    return st;
}

tg_status tg_constraint_residuals_of(const tg_structure *s, const double *p,
                                     const tg_constraint_set *c, tg_constraint_residuals *out,
                                     tg_error *err)
{
    double l0 = tg_structure_diagonal(s);
    ctx cx = {
        s,    c, c->shape_ref ? c->shape_ref : s->nodes, NULL, l0, 0, TG_TOL_CONSTRAINT * l0, err,
        NULL, 0};
    tg_status st;
    if ((st = check_groups(&c->planar, s->n_nodes, 4, "planar", err)) ||
        (st = check_groups(&c->shape, s->n_nodes, 2, "shape", err)))
        return st;
    if (c->forbidden &&
        (st = tg_geom_tree_new(c->forbidden->v, c->forbidden->n_verts, c->forbidden->tri,
                               c->forbidden->n_tris, &cx.zone, err)))
        return st;
    st = residuals(&cx, p, out);
    tg_geom_tree_free(cx.zone);
    return st;
}

static void add_residuals(cJSON *j, const char *key, const tg_constraint_residuals *r)
{
    cJSON *o = cJSON_AddObjectToObject(j, key);
    if (!o) return;
    cJSON_AddNumberToObject(o, "strut_gap", r->strut_gap);
    tg_json_add_finite(o, "min_strut_distance", r->min_strut_distance);
    cJSON_AddNumberToObject(o, "planarity", r->planarity);
    cJSON_AddNumberToObject(o, "shape", r->shape);
    cJSON_AddNumberToObject(o, "zone_depth", r->zone_depth);
    cJSON_AddNumberToObject(o, "zone_members", r->zone_members);
    cJSON_AddNumberToObject(o, "zone_nodes", r->zone_nodes);
    cJSON_AddNumberToObject(o, "worst", r->worst);
}

static void add_groups(cJSON *j, const char *key, const tg_node_groups *g)
{
    cJSON *a = cJSON_AddArrayToObject(j, key);
    for (int q = 0; a && q < g->n_groups; q++) {
        cJSON *grp = cJSON_CreateIntArray(g->nodes + g->start[q], g->start[q + 1] - g->start[q]);
        if (grp) cJSON_AddItemToArray(a, grp);
    }
}

char *tg_constrain_meta_json(const tg_constrain_result *r, const tg_constraint_set *c,
                             const tg_constrain_options *o)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddNumberToObject(j, "min_strut_distance", c->min_strut_distance);
    add_groups(j, "planar", &c->planar);
    add_groups(j, "shape", &c->shape);
    cJSON_AddBoolToObject(j, "forbidden_zone", c->forbidden != NULL);
    cJSON_AddBoolToObject(j, "shape_reference", c->shape_ref != NULL);
    cJSON_AddNumberToObject(j, "tolerance", o->tolerance > 0 ? o->tolerance : TG_TOL_CONSTRAINT);
    cJSON_AddNumberToObject(j, "max_rounds",
                            o->max_rounds > 0 ? o->max_rounds : TG_CONSTRAIN_ROUNDS);
    cJSON_AddNumberToObject(j, "seed", (double)o->seed);
    cJSON_AddBoolToObject(j, "satisfied", r->satisfied);
    cJSON_AddBoolToObject(j, "stable", r->stable);
    cJSON_AddStringToObject(j, "reason", tg_constrain_reason_name(r->reason));
    cJSON_AddNumberToObject(j, "rounds", r->rounds);
    cJSON_AddNumberToObject(j, "projection_iterations", r->projection_iterations);
    cJSON_AddNumberToObject(j, "formfind_iterations", r->formfind_iterations);
    cJSON_AddNumberToObject(j, "overshoot_round", r->overshoot_round);
    cJSON_AddNumberToObject(j, "delta", r->delta);
    cJSON_AddNumberToObject(j, "Delta", r->Delta);
    add_residuals(j, "before", &r->before);
    add_residuals(j, "after", &r->after);
    char *t = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return t;
}
