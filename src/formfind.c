/* formfind.c: see formfind.h. Paper Sec. 5.3 (iteration, Eq. 8), Sec. 5.2 (the LP). */
#include "formfind.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "linalg.h"
#include "lp.h"
#include "stability.h"
#include "tg_json.h"
#include "tg_tol.h"
#include "util.h"
#include "worker.h"

const char *tg_formfind_reason_name(tg_formfind_reason r)
{
    switch (r) {
    case TG_FF_STABLE:
        return "stable";
    case TG_FF_TOLERANCE:
        return "tolerance";
    case TG_FF_MAX_ITERATIONS:
        return "max-iterations";
    case TG_FF_TOO_FEW_MEMBERS:
        return "too-few-members";
    case TG_FF_LOW_DEGREE:
        return "low-degree";
    }
    return "unknown";
}

void tg_formfind_result_free(tg_formfind_result *r)
{
    if (!r) return;
    tg_structure_free(&r->shape);
    memset(r, 0, sizeof *r);
}

static void centroid(int n, const double *p, double b[3])
{
    b[0] = b[1] = b[2] = 0;
    for (int i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            b[c] += p[3 * i + c];
    for (int c = 0; c < 3; c++)
        b[c] /= n;
}

/* Eq. 8: A minimising sum |(p0 - b0) - A (p - b)|^2; writes b0 + A (p - b) into q and A
 * (row-major) into a. *ok = 0 when the normal matrix is singular (a flat shape). */
static tg_status affine_fit(int n, const double *p, const double *p0, double *q, double a[9],
                            int *ok, tg_error *err)
{
    double b[3], b0[3], m[9] = {0}, z[9] = {0};
    centroid(n, p, b);
    centroid(n, p0, b0);
    for (int i = 0; i < n; i++) {
        double x[3], y[3];
        for (int c = 0; c < 3; c++) {
            x[c] = p[3 * i + c] - b[c];
            y[c] = p0[3 * i + c] - b0[c];
        }
        /* column-major: m = X^T X, z = X^T Y */
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) {
                m[r + 3 * c] += x[r] * x[c];
                z[r + 3 * c] += x[r] * y[c];
            }
    }
    tg_error e2 = {0};
    tg_status st = tg_la_solve(3, 3, m, z, &e2);
    if (st == TG_ERR_INVALID) {
        *ok = 0;
        return TG_OK;
    }
    if (st) return tg_error_set(err, st, "affine correction: %s", e2.msg);
    /* z = A^T column-major, i.e. A row-major: A[c][r] = z[r + 3c]. */
    memcpy(a, z, sizeof z);
    for (int i = 0; i < n; i++) {
        double x[3];
        for (int c = 0; c < 3; c++)
            x[c] = p[3 * i + c] - b[c];
        for (int c = 0; c < 3; c++)
            q[3 * i + c] = b0[c] + a[3 * c] * x[0] + a[3 * c + 1] * x[1] + a[3 * c + 2] * x[2];
    }
    *ok = 1;
    return TG_OK;
}

/* The kept bases of one objective (step 2 of formfind.h): for g and for -g. */
typedef struct obj_basis {
    int *stat[2];
    int have[2];
} obj_basis;

/* One solve of test_pair, from the objective's own basis when it has one. */
static tg_status solve_from(tg_flex_lp *f, const double *g, double time_limit, double *v, double *d,
                            obj_basis *b, int sign, tg_error *err)
{
    if (b && b->have[sign]) tg_flex_lp_set_basis(f, b->stat[sign]);
    tg_status st = tg_flex_lp_maximise_retry(f, g, time_limit, v, d, NULL, NULL, err);
    if (b && !st) {
        tg_flex_lp_get_basis(f, b->stat[sign]);
        b->have[sign] = 1;
    }
    return st;
}

/* The test of Sec. 5.2 for one objective (with the solver fallbacks of stability.h): maximise g.d,
 * and -g.d when that is not above the threshold. *v gets the larger value; d the solution of the
 * flex (when *v > TOL). b: the objective's kept bases, or NULL. */
static tg_status test_pair(tg_flex_lp *f, double *g, int n3, double time_limit, double *v,
                           double *d, obj_basis *b, tg_error *err)
{
    tg_status st = solve_from(f, g, time_limit, v, d, b, 0, err);
    if (st || *v > TG_TOL_FLEX) return st;
    for (int k = 0; k < n3; k++)
        g[k] = -g[k];
    double v2;
    st = solve_from(f, g, time_limit, &v2, d, b, 1, err);
    for (int k = 0; k < n3; k++)
        g[k] = -g[k];
    if (st) return st;
    if (v2 > *v) *v = v2;
    return TG_OK;
}

/* The second lane (formfind.h, "Two lanes"): its own first-order LP, made, used and freed on
 * the worker's thread (GLPK keeps one environment per thread), solving the next sample's
 * pair of LPs while the calling thread solves this one. */
typedef struct lane {
    tg_structure shape0; /* the input, to build the LP from */
    tg_interrupt_flag *interrupt;
    int threaded;
    tg_flex_lp *f; /* NULL: it could not be made (the calling thread solves alone) */
    int at;        /* the iteration whose positions f holds */
    /* the job */
    const double *nodes; /* the shape of iteration it (not written while the job runs) */
    int it, n3, exact;
    double time_limit;
    double *g;
    /* its result */
    int ok; /* 1: solved on this lane (st, v, d, err); 0: the caller solves it */
    tg_status st;
    double v;
    double *d;
    tg_error err;
    /* the lane's LP counts so far, taken after each job */
    int solves;
    double seconds;
    long iterations;
} lane;

static void lane_init(void *ctx, void *arg)
{
    (void)arg;
    lane *l = ctx;
    tg_error e = {0};
    if (tg_flex_lp_new(&l->f, &l->shape0, &e)) l->f = NULL;
    if (l->f) tg_flex_lp_set_interrupt(l->f, l->interrupt);
    l->at = 0;
}

static void lane_job(void *ctx, void *arg)
{
    (void)arg;
    lane *l = ctx;
    l->ok = 0;
    if (!l->f) return;
    memset(&l->err, 0, sizeof l->err);
    if (l->at != l->it) {
        if (tg_flex_lp_set_positions(l->f, l->nodes, &l->err)) return;
        l->at = l->it;
    }
    tg_flex_lp_set_exact_fallback(l->f, l->exact);
    l->st = test_pair(l->f, l->g, l->n3, l->time_limit, &l->v, l->d, NULL, &l->err);
    l->ok = 1;
    l->solves = tg_flex_lp_solves(l->f);
    l->seconds = tg_flex_lp_seconds(l->f);
    l->iterations = tg_flex_lp_iterations(l->f);
}

static void lane_fini(void *ctx, void *arg)
{
    (void)arg;
    lane *l = ctx;
    tg_flex_lp_free(l->f); /* its counts were taken after its last job */
    l->f = NULL;
    if (l->threaded) tg_lp_thread_done(); /* only on its own thread, never the caller's */
}

static int interrupted(const tg_formfind_options *o)
{
    return o->interrupt && *o->interrupt;
}

tg_status tg_formfind(const tg_structure *s, const tg_formfind_options *opt_in,
                      tg_formfind_result *r, tg_error *err)
{
    memset(r, 0, sizeof *r);
    r->low_degree_node = -1;
    for (int c = 0; c < 3; c++)
        r->affine[4 * c] = 1.0;
    r->affine_reason = "not needed (no step taken)";
    tg_formfind_options o = {0};
    if (opt_in) o = *opt_in;
    if (o.tolerance == 0) o.tolerance = 0.2;
    if (o.step == 0) o.step = 0.002;
    if (o.samples == 0) o.samples = 4;
    if (!(o.tolerance > 0) || !isfinite(o.tolerance))
        return tg_error_set(err, TG_ERR_INVALID, "form-finding: tolerance must be > 0 (got %g)",
                            o.tolerance);
    if (!(o.step > 0) || !isfinite(o.step))
        return tg_error_set(err, TG_ERR_INVALID, "form-finding: step must be > 0 (got %g)", o.step);
    if (o.samples < 1 || o.samples > 1000)
        return tg_error_set(err, TG_ERR_INVALID,
                            "form-finding: samples must be in 1..1000 (got %d)", o.samples);
    if (o.max_iterations < 0)
        return tg_error_set(err, TG_ERR_INVALID,
                            "form-finding: max-iterations must be >= 0 (got %d)", o.max_iterations);
    double t0 = tg_now();
    int n = s->n_nodes, m = tg_structure_n_members(s), n3 = 3 * n;
    tg_status st = tg_structure_copy(&r->shape, s, err);
    if (st) return st;
    r->n_members = m;
    r->min_members = 3 * n - 5;
    /* Count check (formfind.h): no LP can help these. */
    if (m < 3 * n - 5) {
        r->reason = TG_FF_TOO_FEW_MEMBERS;
        r->seconds = tg_now() - t0;
        return TG_OK;
    }
    {
        int *deg = calloc((size_t)n + 1, sizeof(int));
        if (!deg) {
            tg_formfind_result_free(r);
            return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        }
        for (int k = 0; k < m; k++) {
            tg_pair p = tg_structure_member(s, k);
            deg[p.a]++;
            deg[p.b]++;
        }
        for (int i = 0; i < n; i++)
            if (deg[i] < TG_MIN_NODE_DEGREE) {
                r->reason = TG_FF_LOW_DEGREE;
                r->low_degree_node = i;
                r->low_degree = deg[i];
                break;
            }
        free(deg);
        if (r->reason == TG_FF_LOW_DEGREE) {
            r->seconds = tg_now() - t0;
            return TG_OK;
        }
    }
    double l0 = tg_structure_diagonal(s);
    const double *p0 = s->nodes;
    double *g = malloc(sizeof(double) * (size_t)n3);
    double *d = malloc(sizeof(double) * (size_t)n3);
    double *sum = malloc(sizeof(double) * (size_t)n3);
    double *cand = malloc(sizeof(double) * (size_t)n3);
    tg_flex_lp *f = NULL;
    lane ln = {0};
    tg_worker wk = {0};
    int use_lane = 0, spec = 0, spec_j = -1; /* a sample handed to the lane, not yet taken */
    uint64_t spec_seed = 0;                  /* the objective state it was drawn from */
    double *objs = NULL;                     /* step 2's objectives, samples x n3 */
    obj_basis *bases = NULL;                 /* their kept bases */
    if (!g || !d || !sum || !cand) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    if ((st = tg_flex_lp_new(&f, &r->shape, err))) goto done;
    tg_flex_lp_set_interrupt(f, o.interrupt);
    uint64_t seed = o.seed;
    int solves0 = 0;
    double secs0 = 0;
    /* step 2's objectives and their kept bases (formfind.h) */
    int keep = o.keep_objectives && !o.rebuild_lp;
    objs = calloc((size_t)o.samples * (size_t)n3, sizeof(double));
    bases = calloc((size_t)o.samples, sizeof(obj_basis));
    if (!objs || !bases) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int j = 0; j < o.samples && keep; j++)
        for (int sgn = 0; sgn < 2; sgn++) {
            bases[j].stat[sgn] = malloc(sizeof(int) * (size_t)tg_flex_lp_basis_size(f));
            if (!bases[j].stat[sgn]) {
                st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
                goto done;
            }
        }
    /* the second lane (formfind.h, "Two lanes"): fresh objectives only (a kept objective's
     * basis lives in the calling thread's LP) */
    use_lane = !keep && !o.rebuild_lp && o.samples >= 2;
    if (use_lane) {
        ln.n3 = n3;
        ln.interrupt = o.interrupt;
        ln.threaded = o.threads != 1;
        ln.g = malloc(sizeof(double) * (size_t)n3);
        ln.d = malloc(sizeof(double) * (size_t)n3);
        if (!ln.g || !ln.d) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        if ((st = tg_structure_copy(&ln.shape0, &r->shape, err))) goto done;
        tg_worker_start(&wk, ln.threaded, lane_init, lane_fini, &ln);
        ln.threaded = tg_worker_threaded(&wk);
    }
    for (int it = 0;; it++) {
        if (interrupted(&o)) {
            st = tg_error_set(err, TG_ERR_INTERRUPTED, "form-finding interrupted at iteration %d",
                              it);
            goto done;
        }
        if (it > 0) {
            if (o.rebuild_lp) {
                r->lp_solves += tg_flex_lp_solves(f);
                r->lp_seconds += tg_flex_lp_seconds(f);
                r->lp_iterations += tg_flex_lp_iterations(f);
                tg_flex_lp_free(f);
                f = NULL;
                solves0 = 0;
                secs0 = 0;
                if ((st = tg_flex_lp_new(&f, &r->shape, err))) goto done;
                tg_flex_lp_set_interrupt(f, o.interrupt);
            } else if ((st = tg_flex_lp_set_positions(f, r->shape.nodes, err))) {
                goto done;
            }
        }
        memset(sum, 0, sizeof(double) * (size_t)n3);
        int nsol = 0, rigid = 0;
        double test_value = 0;
        int attempt = 0;
        char undecided[256] = ""; /* the test objective's solver failure, when it had one */
        tg_flex_lp_set_exact_fallback(f, 0);
        int exact_on = 0; /* f's setting, which a sample handed to the lane gets too */
        /* the objectives drawn anew in this iteration: all at first (and always with
         * without keep_objectives), later one every TG_FORMFIND_REDRAW iterations in turn; a
         * replaced one (below) is drawn anew too */
        int redraw = !keep || it == 0          ? -1
                     : it % TG_FORMFIND_REDRAW ? -2
                                               : (it / TG_FORMFIND_REDRAW) % o.samples;
        int replace = -1;
        for (int j = 0; j < o.samples; j++) {
            double *gj = objs + (size_t)j * n3;
            uint64_t drawn_from = seed;
            if (redraw == -1 || redraw == j || replace == j) {
                tg_random_objective(&seed, n3, gj);
                bases[j].have[0] = bases[j].have[1] = 0;
                replace = -1;
            }
            memcpy(g, gj, sizeof(double) * (size_t)n3);
            double v;
            int taken = 0;
            if (spec) {
                /* the lane's answer is this sample's when it had this objective (no
                 * replacement drew another in between) */
                tg_worker_wait(&wk);
                spec = 0;
                if (spec_j == j && spec_seed == drawn_from && ln.ok) {
                    st = ln.st;
                    v = ln.v;
                    memcpy(d, ln.d, sizeof(double) * (size_t)n3);
                    if (st && err) *err = ln.err;
                    taken = 1;
                }
            }
            if (!taken) {
                if (use_lane && j % 2 == 0 && j + 1 < o.samples) {
                    /* the next sample, with the objective it draws unless this one is
                     * replaced, on the lane while this one is solved here */
                    uint64_t s2 = seed;
                    tg_random_objective(&s2, n3, ln.g);
                    ln.nodes = r->shape.nodes;
                    ln.it = it;
                    ln.exact = exact_on;
                    ln.time_limit = o.lp_time_limit;
                    spec_j = j + 1;
                    spec_seed = seed;
                    spec = 1;
                    tg_worker_post(&wk, lane_job, &ln);
                }
                st = test_pair(f, g, n3, o.lp_time_limit, &v, d, keep ? &bases[j] : NULL, err);
            }
            if ((st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) &&
                attempt + 1 < TG_FIRST_ORDER_OBJECTIVES) {
                /* As check does (stability.c): an objective whose LP no solver of the retry
                 * chain answers (a 54-seed cow: GLPK, Clp, then a minute of exact arithmetic
                 * in the first iteration) is replaced by the next of the sequence; any
                 * random objective serves the test, and a sample only feeds the mean.
                 * Exact arithmetic is kept for the last attempt. */
                attempt++;
                r->objectives_replaced++;
                if (attempt + 1 == TG_FIRST_ORDER_OBJECTIVES) {
                    tg_flex_lp_set_exact_fallback(f, 1);
                    exact_on = 1;
                }
                replace = j; /* drawn anew, and kept from now on */
                j--;
                continue;
            }
            if ((st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) && j == 0 && o.samples > 1) {
                /* No verdict from the test's objectives (a 104-seed blob, 2640 members, at
                 * iteration 59: GLPK, Clp and a minute of exact arithmetic, three times).
                 * A flex found by another sample is a feasible d, so it proves the structure
                 * flexible and gives a step; only when none is found is there no verdict. */
                snprintf(undecided, sizeof undecided, "%.200s", err ? err->msg : "");
                st = TG_OK;
                tg_flex_lp_set_exact_fallback(f, 0);
                exact_on = 0;
                continue;
            }
            if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) {
                if (j == 0) goto done; /* no objective answered: the test has no verdict */
                st = TG_OK;            /* the mean of the samples that did answer */
                if (undecided[0] && !nsol) continue; /* the next sample may find a flex */
                break;
            }
            if (st) goto done;
            if (j == 0 || (undecided[0] && !nsol)) test_value = v;
            if (!(v > TG_TOL_FLEX)) {
                if (j == 0) {
                    rigid = 1;
                    break;
                }
                continue; /* a vanishing solution adds nothing to the mean */
            }
            for (int k = 0; k < n3; k++)
                sum[k] += d[k];
            nsol++;
            if (interrupted(&o)) break;
        }
        if (spec) { /* a sample the loop did not reach (the test said rigid): not used */
            tg_worker_wait(&wk);
            spec = 0;
        }
        if (undecided[0] && !nsol && !interrupted(&o)) {
            st = tg_error_set(err, TG_ERR_LIMIT,
                              "form-finding, iteration %d: no LP solver decided the first-order "
                              "test (%d objectives: GLPK, Clp, exact arithmetic within %g s), "
                              "and no other sample found a flex (%.300s); a smaller LP (fewer "
                              "seeds, a smaller --hops) or another --seed may help",
                              it, TG_FIRST_ORDER_OBJECTIVES, TG_FLEX_FALLBACK_SECONDS, undecided);
            goto done;
        }
        if (it == 0) r->lp_value_first = test_value;
        r->lp_value_last = test_value;
        if (o.progress) {
            tg_formfind_progress pr = {it, 0, o.tolerance, test_value, 0, 0};
            tg_node_displacement(n, r->shape.nodes, p0, l0, &(double){0}, &pr.displacement);
            pr.lp_solves = tg_flex_lp_solves(f) + ln.solves - solves0;
            pr.lp_seconds = tg_flex_lp_seconds(f) + ln.seconds - secs0;
            o.progress(o.progress_ctx, &pr);
        }
        solves0 = tg_flex_lp_solves(f) + ln.solves;
        secs0 = tg_flex_lp_seconds(f) + ln.seconds;
        r->iterations = it;
        if (rigid) {
            r->stable = 1;
            r->reason = TG_FF_STABLE;
            break;
        }
        if (it >= (o.max_iterations ? o.max_iterations : TG_FORMFIND_ITERATION_CAP)) {
            r->reason = TG_FF_MAX_ITERATIONS;
            break;
        }
        /* Step 3 of formfind.h: the mean flex, scaled so its largest node moves s l0. */
        double mx = 0;
        for (int i = 0; i < n; i++) {
            double a = sqrt(sum[3 * i] * sum[3 * i] + sum[3 * i + 1] * sum[3 * i + 1] +
                            sum[3 * i + 2] * sum[3 * i + 2]);
            if (a > mx) mx = a;
        }
        if (!(mx > 0) || !isfinite(mx)) {
            st = tg_error_set(err, TG_ERR_SOLVER,
                              "form-finding: the LP reported a flex of value %g with no motion",
                              test_value);
            goto done;
        }
        double scale = o.step * l0 / mx;
        for (int k = 0; k < n3; k++)
            cand[k] = r->shape.nodes[k] + scale * sum[k];
        double dm, dM;
        tg_node_displacement(n, cand, p0, l0, &dm, &dM);
        if (dM > o.tolerance) {
            r->reason = TG_FF_TOLERANCE;
            break;
        }
        memcpy(r->shape.nodes, cand, sizeof(double) * (size_t)n3);
    }
    tg_node_displacement(n, r->shape.nodes, p0, l0, &r->delta_raw, &r->Delta_raw);
    r->delta = r->delta_raw;
    r->Delta = r->Delta_raw;
    if (r->stable && r->iterations > 0) {
        if (o.no_affine) {
            r->affine_reason = "disabled (--no-affine)";
        } else {
            int ok = 0;
            double a[9];
            if ((st = affine_fit(n, r->shape.nodes, p0, cand, a, &ok, err))) goto done;
            if (!ok) {
                r->affine_reason = "not applied: the shape is flat (singular normal equations)";
            } else {
                double dm, dM;
                tg_node_displacement(n, cand, p0, l0, &dm, &dM);
                /* Re-test: affine invariance holds exactly, the LP's tolerances do not. */
                if ((st = tg_flex_lp_set_positions(f, cand, err))) goto done;
                tg_random_objective(&seed, n3, g);
                double v = 0;
                st = test_pair(f, g, n3, o.lp_time_limit, &v, d, NULL, err);
                if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) {
                    /* the shape before the correction is the certified one: keep it (the
                     * 104-seed blob: "not certified by its duals" here ended a stable run) */
                    st = TG_OK;
                    r->affine_reason = "not applied: no LP solver answered its re-test";
                } else if (st) {
                    goto done;
                } else if (v > TG_TOL_FLEX)
                    r->affine_reason = "not applied: the corrected shape failed the re-test";
                else if (dm > r->delta_raw)
                    r->affine_reason = "not applied: it would increase delta";
                else if (dM > o.tolerance)
                    r->affine_reason = "not applied: it would leave the tolerance";
                else {
                    memcpy(r->shape.nodes, cand, sizeof(double) * (size_t)n3);
                    memcpy(r->affine, a, sizeof a);
                    r->affine_applied = 1;
                    r->affine_reason = "applied";
                    r->delta = dm;
                    r->Delta = dM;
                }
            }
        }
    } else if (!r->stable) {
        r->affine_reason = "not applied: no stable shape";
    }
done:
    tg_worker_stop(&wk); /* waits for a sample still on the lane (it reads r->shape) */
    if (f) {
        r->lp_solves += tg_flex_lp_solves(f);
        r->lp_seconds += tg_flex_lp_seconds(f);
        r->lp_iterations += tg_flex_lp_iterations(f);
    }
    r->lp_solves += ln.solves;
    r->lp_seconds += ln.seconds;
    r->lp_iterations += ln.iterations;
    free(ln.g);
    free(ln.d);
    tg_structure_free(&ln.shape0);
    for (int j = 0; bases && j < o.samples; j++)
        free(bases[j].stat[0]), free(bases[j].stat[1]);
    free(bases);
    free(objs);
    tg_flex_lp_free(f);
    free(g);
    free(d);
    free(sum);
    free(cand);
    r->seconds = tg_now() - t0;
    if (st) tg_formfind_result_free(r);
    return st;
}

char *tg_formfind_meta_json(const tg_formfind_result *r, const tg_formfind_options *opt_in)
{
    tg_formfind_options o = {0};
    if (opt_in) o = *opt_in;
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddBoolToObject(j, "stable", r->stable);
    cJSON_AddStringToObject(j, "reason", tg_formfind_reason_name(r->reason));
    cJSON_AddNumberToObject(j, "iterations", r->iterations);
    cJSON_AddNumberToObject(j, "lp_solves", r->lp_solves);
    cJSON_AddNumberToObject(j, "lp_iterations", (double)r->lp_iterations);
    cJSON_AddNumberToObject(j, "objectives_replaced", r->objectives_replaced);
    cJSON_AddNumberToObject(j, "tolerance", o.tolerance > 0 ? o.tolerance : 0.2);
    cJSON_AddNumberToObject(j, "step", o.step > 0 ? o.step : 0.002);
    cJSON_AddNumberToObject(j, "samples", o.samples > 0 ? o.samples : 4);
    cJSON_AddBoolToObject(j, "keep_objectives", o.keep_objectives);
    cJSON_AddNumberToObject(j, "max_iterations", o.max_iterations);
    cJSON_AddNumberToObject(j, "seed", (double)o.seed);
    cJSON_AddStringToObject(j, "displacement_norm", "max over nodes of |p - p0|_2 / l0");
    cJSON_AddNumberToObject(j, "delta_before_affine", r->delta_raw);
    cJSON_AddNumberToObject(j, "Delta_before_affine", r->Delta_raw);
    cJSON_AddNumberToObject(j, "delta", r->delta);
    cJSON_AddNumberToObject(j, "Delta", r->Delta);
    cJSON_AddBoolToObject(j, "affine_applied", r->affine_applied);
    cJSON_AddStringToObject(j, "affine_reason", r->affine_reason ? r->affine_reason : "");
    cJSON *a = cJSON_AddArrayToObject(j, "affine");
    for (int k = 0; a && k < 9; k++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber(r->affine[k]));
    cJSON_AddNumberToObject(j, "lp_value_first", r->lp_value_first);
    cJSON_AddNumberToObject(j, "lp_value_last", r->lp_value_last);
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    cJSON_AddNumberToObject(j, "lp_seconds", r->lp_seconds);
    char *t = tg_json_print(j);
    cJSON_Delete(j);
    return t;
}
