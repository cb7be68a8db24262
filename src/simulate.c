/* simulate.c: see simulate.h. Paper Sec. 6.1, "Physical simulation". Hand-written: PBD is
 * a few loops over the members, and no Debian library offers it for this constraint set. */
#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "constrain.h"
#include "linalg.h"
#include "tg_json.h"
#include "util.h"

void tg_simulate_options_default(tg_simulate_options *o)
{
    memset(o, 0, sizeof *o);
    o->dt = TG_SIM_DT;
    o->duration = TG_SIM_DURATION;
    o->damping = TG_SIM_DAMPING;
    o->iterations = TG_SIM_ITERATIONS;
    o->load = TG_SIM_LOAD;
    o->height = TG_SIM_HEIGHT;
    o->rigid_tol = TG_SIM_RIGID;
    o->seed = 1;
}

const char *tg_sim_verdict_name(tg_sim_verdict v)
{
    return v == TG_SIM_RIGID_OK ? "rigid" : v == TG_SIM_DEFORMS ? "deforms" : "collapses";
}

typedef struct sim {
    const tg_structure *s;
    int n;
    double *rest; /* normalised rest positions */
    double *len;  /* rest length per member */
    double *p, *v, *q, *acc;
    const tg_simulate_options *o;
    tg_error *err;
} sim;

/* Largest node distance from the rest shape after the best rigid alignment. */
static tg_status deformation(sim *m, const double *p, double *out)
{
    double R[9], t[3];
    tg_status st = tg_rigid_align(m->rest, p, m->n, NULL, R, t, NULL, m->err);
    if (st) return st;
    double worst = 0;
    for (int i = 0; i < m->n; i++) {
        const double *x = m->rest + 3 * i;
        double d2 = 0;
        for (int k = 0; k < 3; k++) {
            double y = t[k] + R[3 * k] * x[0] + R[3 * k + 1] * x[1] + R[3 * k + 2] * x[2];
            d2 += (y - p[3 * i + k]) * (y - p[3 * i + k]);
        }
        if (d2 > worst) worst = d2;
    }
    *out = sqrt(worst);
    return TG_OK;
}

/* One Gauss-Seidel sweep: members (Eq. 1 as one-sided distance constraints), then the
 * ground when `ground`. */
static void sweep(sim *m, int ground)
{
    const tg_structure *s = m->s;
    double *q = m->q;
    for (int k = 0; k < s->n_struts + s->n_cables; k++) {
        tg_pair e = tg_structure_member(s, k);
        double *a = q + 3 * e.a, *b = q + 3 * e.b, d[3];
        for (int c = 0; c < 3; c++)
            d[c] = b[c] - a[c];
        double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), L = m->len[k];
        int strut = k < s->n_struts;
        if (!(l > 0) || (strut ? l >= L : l <= L)) continue;
        double f = 0.5 * (l - L) / l; /* equal masses: each end takes half */
        for (int c = 0; c < 3; c++) {
            a[c] += f * d[c];
            b[c] -= f * d[c];
        }
    }
    if (!ground) return;
    for (int i = 0; i < m->n; i++)
        if (q[3 * i + 2] < 0) { /* contact: on the ground, held by static friction */
            q[3 * i + 2] = 0;
            q[3 * i] = m->p[3 * i];
            q[3 * i + 1] = m->p[3 * i + 1];
        }
}

static tg_status run(sim *m, int ground, tg_sim_scenario *out)
{
    const tg_simulate_options *o = m->o;
    int n = m->n, steps = (int)ceil(o->duration / o->dt);
    memset(out, 0, sizeof *out);
    out->run = 1;
    tg_status st = TG_OK;
    double d = 0;
    for (int k = 0; k < steps; k++) {
        if (o->interrupt && *o->interrupt)
            return tg_error_set(m->err, TG_ERR_INTERRUPTED, "simulation interrupted");
        for (int i = 0; i < 3 * n; i++) {
            m->v[i] = (m->v[i] + o->dt * m->acc[i]) * (1 - o->damping);
            m->q[i] = m->p[i] + o->dt * m->v[i];
        }
        for (int it = 0; it < o->iterations; it++)
            sweep(m, ground);
        for (int i = 0; i < 3 * n; i++) {
            m->v[i] = (m->q[i] - m->p[i]) / o->dt;
            m->p[i] = m->q[i];
        }
        if ((st = deformation(m, m->p, &d))) return st;
        if (d > out->peak) {
            out->peak = d;
            out->peak_time = (k + 1) * o->dt;
        }
    }
    out->steps = steps;
    out->final = d;
    const tg_structure *s = m->s;
    for (int c = 0; c < s->n_cables; c++) {
        tg_pair e = s->cables[c];
        double l = 0;
        for (int x = 0; x < 3; x++)
            l += (m->p[3 * e.a + x] - m->p[3 * e.b + x]) * (m->p[3 * e.a + x] - m->p[3 * e.b + x]);
        double L = m->len[s->n_struts + c], sh = (L - sqrt(l)) / L;
        if (sh > TG_SIM_SLACK) out->slack_cables++;
        if (sh > out->longest_slack) out->longest_slack = sh;
    }
    out->verdict = out->final > TG_SIM_COLLAPSE ? TG_SIM_COLLAPSES
                   : out->peak > o->rigid_tol   ? TG_SIM_DEFORMS
                                                : TG_SIM_RIGID_OK;
    return TG_OK;
}

/* A random self-equilibrated load: normal vectors, minus their mean (net force) and minus
 * alpha x r_i with J alpha = net torque (J = sum |r|^2 I - r r^T about the centroid), scaled
 * to a largest nodal force of `load`. */
static tg_status random_load(sim *m, tg_rng *g)
{
    int n = m->n;
    double *f = m->acc, mean[3] = {0}, tau[3] = {0}, J[9] = {0};
    for (int i = 0; i < 3 * n; i++)
        f[i] = tg_rng_normal(g);
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            mean[k] += f[3 * i + k] / n;
    for (int i = 0; i < n; i++) {
        double *fi = f + 3 * i;
        const double *r = m->p + 3 * i; /* centred positions */
        for (int k = 0; k < 3; k++)
            fi[k] -= mean[k];
        tau[0] += r[1] * fi[2] - r[2] * fi[1];
        tau[1] += r[2] * fi[0] - r[0] * fi[2];
        tau[2] += r[0] * fi[1] - r[1] * fi[0];
        double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                J[3 * a + b] += (a == b ? rr : 0) - r[a] * r[b];
    }
    tg_status st = tg_la_solve(3, 1, J, tau, m->err);
    if (st) return st;
    double big = 0;
    for (int i = 0; i < n; i++) {
        const double *r = m->p + 3 * i;
        double *fi = f + 3 * i;
        fi[0] -= tau[1] * r[2] - tau[2] * r[1];
        fi[1] -= tau[2] * r[0] - tau[0] * r[2];
        fi[2] -= tau[0] * r[1] - tau[1] * r[0];
        big = fmax(big, sqrt(fi[0] * fi[0] + fi[1] * fi[1] + fi[2] * fi[2]));
    }
    for (int i = 0; i < 3 * n && big > 0; i++)
        f[i] *= m->o->load / big;
    return TG_OK;
}

tg_status tg_simulate(const tg_structure *s, const tg_simulate_options *opt,
                      tg_simulate_result *res, tg_error *err)
{
    memset(res, 0, sizeof *res);
    double t0 = tg_now();
    tg_simulate_options o;
    if (opt)
        o = *opt;
    else
        tg_simulate_options_default(&o);
    if (o.dt == 0) o.dt = TG_SIM_DT;
    if (o.duration == 0) o.duration = TG_SIM_DURATION;
    if (o.iterations == 0) o.iterations = TG_SIM_ITERATIONS;
    if (o.load < 0) o.load = TG_SIM_LOAD;
    if (o.height < 0) o.height = TG_SIM_HEIGHT;
    if (o.rigid_tol == 0) o.rigid_tol = TG_SIM_RIGID;
    if (o.scenarios == 0) o.scenarios = 3;
    if (!(o.dt > 0) || !isfinite(o.dt) || !(o.duration > 0) || !isfinite(o.duration) ||
        o.duration / o.dt > 1e7 || o.iterations < 1 || !(o.damping >= 0 && o.damping < 1) ||
        !isfinite(o.load) || !isfinite(o.height) || !(o.rigid_tol > 0) || o.scenarios < 1 ||
        o.scenarios > 3)
        return tg_error_set(err, TG_ERR_INVALID,
                            "simulate: --dt and --duration must be positive (at most 1e7 steps), "
                            "--iterations >= 1, --damping in [0, 1), --load and --height finite "
                            "and >= 0");
    tg_validate_options vo = {1};
    tg_status st = tg_structure_validate(s, &vo, err);
    if (st) return st;
    if (s->n_nodes < 2)
        return tg_error_set(err, TG_ERR_INVALID, "simulate: needs at least two nodes");
    int n = s->n_nodes, m = s->n_struts + s->n_cables;
    sim S = {s, n, NULL, NULL, NULL, NULL, NULL, NULL, &o, err};
    S.rest = malloc(sizeof(double) * 3 * (size_t)n);
    S.len = malloc(sizeof(double) * ((size_t)m + 1));
    S.p = malloc(sizeof(double) * 3 * (size_t)n);
    S.v = malloc(sizeof(double) * 3 * (size_t)n);
    S.q = malloc(sizeof(double) * 3 * (size_t)n);
    S.acc = malloc(sizeof(double) * 3 * (size_t)n);
    if (!S.rest || !S.len || !S.p || !S.v || !S.q || !S.acc) {
        st = tg_error_set(err, TG_ERR_NOMEM, "simulate: out of memory");
        goto out;
    }
    {
        double c[3], l = tg_structure_diagonal(s);
        tg_structure_centroid(s, c);
        for (int i = 0; i < n; i++)
            for (int k = 0; k < 3; k++)
                S.rest[3 * i + k] = (s->nodes[3 * i + k] - c[k]) / l;
        for (int k = 0; k < m; k++) {
            tg_pair e = tg_structure_member(s, k);
            double d2 = 0;
            for (int x = 0; x < 3; x++)
                d2 += (S.rest[3 * e.a + x] - S.rest[3 * e.b + x]) *
                      (S.rest[3 * e.a + x] - S.rest[3 * e.b + x]);
            S.len[k] = sqrt(d2);
        }
    }
    tg_rng g;
    tg_rng_seed(&g, o.seed);
    if (o.scenarios & 1) { /* load: no gravity, no ground */
        memcpy(S.p, S.rest, sizeof(double) * 3 * (size_t)n);
        memset(S.v, 0, sizeof(double) * 3 * (size_t)n);
        if ((st = random_load(&S, &g))) goto out;
        if ((st = run(&S, 0, &res->load))) goto out;
    }
    if (o.scenarios & 2) { /* drop: a random rotation, the lowest node at height */
        double qv[4], qn = 0, R[9];
        for (int k = 0; k < 4; k++) {
            qv[k] = tg_rng_normal(&g);
            qn += qv[k] * qv[k];
        }
        qn = sqrt(qn);
        for (int k = 0; k < 4; k++)
            qv[k] /= qn; /* uniform on the sphere of unit quaternions: a uniform rotation */
        tg_quat_rotation(qv, R);
        double zmin = INFINITY;
        for (int i = 0; i < n; i++) {
            const double *x = S.rest + 3 * i;
            for (int k = 0; k < 3; k++)
                S.p[3 * i + k] = R[3 * k] * x[0] + R[3 * k + 1] * x[1] + R[3 * k + 2] * x[2];
            zmin = fmin(zmin, S.p[3 * i + 2]);
        }
        for (int i = 0; i < n; i++) {
            S.p[3 * i + 2] += o.height - zmin;
            S.acc[3 * i] = S.acc[3 * i + 1] = 0;
            S.acc[3 * i + 2] = -1; /* gravity */
        }
        memset(S.v, 0, sizeof(double) * 3 * (size_t)n);
        if ((st = run(&S, 1, &res->drop))) goto out;
    }
    res->rigid = (!res->load.run || res->load.verdict == TG_SIM_RIGID_OK) &&
                 (!res->drop.run || res->drop.verdict == TG_SIM_RIGID_OK);
out:
    res->seconds = tg_now() - t0;
    free(S.rest);
    free(S.len);
    free(S.p);
    free(S.v);
    free(S.q);
    free(S.acc);
    return st;
}

static void add_scenario(cJSON *j, const char *name, const tg_sim_scenario *sc)
{
    if (!sc->run) return;
    cJSON *o = cJSON_AddObjectToObject(j, name);
    if (!o) return;
    cJSON_AddStringToObject(o, "verdict", tg_sim_verdict_name(sc->verdict));
    cJSON_AddNumberToObject(o, "peak_deformation", sc->peak);
    cJSON_AddNumberToObject(o, "peak_time", sc->peak_time);
    cJSON_AddNumberToObject(o, "final_deformation", sc->final);
    cJSON_AddNumberToObject(o, "slack_cables", sc->slack_cables);
    cJSON_AddNumberToObject(o, "longest_slack", sc->longest_slack);
    cJSON_AddNumberToObject(o, "steps", sc->steps);
}

char *tg_simulate_json(const tg_simulate_result *r, const tg_simulate_options *o)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddBoolToObject(j, "rigid", r->rigid);
    add_scenario(j, "load", &r->load);
    add_scenario(j, "drop", &r->drop);
    cJSON_AddNumberToObject(j, "dt", o->dt);
    cJSON_AddNumberToObject(j, "duration", o->duration);
    cJSON_AddNumberToObject(j, "iterations", o->iterations);
    cJSON_AddNumberToObject(j, "damping", o->damping);
    cJSON_AddNumberToObject(j, "load_factor", o->load);
    cJSON_AddNumberToObject(j, "height", o->height);
    cJSON_AddNumberToObject(j, "rigid_tol", o->rigid_tol);
    cJSON_AddNumberToObject(j, "seed", (double)o->seed);
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    char *t = cJSON_PrintUnformatted(j);
    cJSON_Delete(j);
    return t;
}
