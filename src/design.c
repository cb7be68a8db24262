/* design.c: see design.h. Paper Sec. 4 (pipeline) and 5.3 (connectivity revision). */
#include "design.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tg_json.h"
#include "tg_tol.h"
#include "util.h"

void tg_design_options_default(tg_design_options *o)
{
    memset(o, 0, sizeof *o);
    tg_connect_options_default(&o->connect);
    o->max_revisions = 20;
    o->seed = 1;
    /* A design straight out of simplification is rigid by the LP but barely: on CGAL's
     * sample meshes 73 of 85 kept a cable under 1 % of the largest tension and most of them
     * collapsed under simulate's load (Sec. 6.1); balanced, most stand (README) */
    o->balance = 1;
}

void tg_design_result_free(tg_design_result *r)
{
    if (!r) return;
    tg_structure_free(&r->structure);
    tg_connect_result_free(&r->connect);
    tg_constrain_result_free(&r->constrain);
    memset(r, 0, sizeof *r);
}

typedef struct ctx ctx;

/* A long stage's own progress, passed on to design's one display at most once every
 * TG_DESIGN_PROGRESS_SECONDS (a 240-seed form-finding runs 5 minutes, its simplification
 * hours: without it the display stood still that long; short stages print nothing more). */
typedef struct ticker {
    const ctx *c;
    const char *stage;
    double next; /* tg_now() of the next line */
} ticker;

struct ctx {
    const tg_design_options *o;
    tg_design_result *r;
    tg_error *err;
    ticker tick;
    /* form-finding's P_0 (the seeds) and l_0, once form-finding succeeded: balancing's
     * budget is capped so that no node ends farther than the tolerance from its seed */
    const double *p0;
    double l0;
    double budget_used;  /* the last balancing's budget (meta.balance.budget) */
    int balance_refused; /* the last balancing found no stress to start from (balance.h) */
    /* the geometric constraints the shape meets (NULL: none), their residuals' reference
     * (constrain's input, whose diagonal they are fractions of), and whether balancing
     * keeps them itself (the strut distance only: balance.h's watch rows; it knows nothing
     * of planar, shape and forbidden constraints) */
    const tg_constraint_set *cs;
    const tg_structure *cs_ref;
    int cs_balance_keeps;
};

#define say(c, stage, ...) tg_say((c)->o->progress, (c)->o->progress_ctx, (stage), __VA_ARGS__)

static double tick_interval(const ctx *c)
{
    return c->o->progress_seconds > 0 ? c->o->progress_seconds : TG_DESIGN_PROGRESS_SECONDS;
}

static int tick_due(ticker *t)
{
    double now = tg_now();
    if (now < t->next) return 0;
    t->next = now + tick_interval(t->c);
    return 1;
}

static void tick_start(ctx *c, const char *stage)
{
    c->tick = (ticker){c, stage, tg_now() + tick_interval(c)};
}

static void on_formfind(void *p, const tg_formfind_progress *f)
{
    ticker *t = p;
    if (tick_due(t))
        say(t->c, t->stage,
            "iteration %d: Delta %.4f of the diagonal (tolerance %g), LP value %.3g", f->iteration,
            f->displacement, f->tolerance, f->lp_value);
}

static void on_balance(void *p, const tg_balance_progress *b)
{
    ticker *t = p;
    if (tick_due(t))
        say(t->c, t->stage,
            "iteration %d: smallest cable tension %.3g of the largest (%d steps accepted, "
            "trust radius %.3g of the diagonal)",
            b->iteration, b->ratio, b->accepted, b->radius);
}

/* balancing's iterations on design's display (balance_opts leaves them off) */
static void balance_watch(ctx *c, tg_balance_options *bo)
{
    if (!c->o->progress) return;
    bo->progress = on_balance;
    bo->progress_ctx = &c->tick;
    tick_start(c, "balance");
}

static void on_simplify(void *p, const tg_simplify_progress *s)
{
    ticker *t = p;
    if (s->verifying && s->retest_total > 0) {
        if (tick_due(t)) {
            char after[32];
            tg_simplify_retest_after(s, after, sizeof after);
            say(t->c, t->stage,
                "re-testing after %s: %d of up to %d kept cables tried, %d removed again", after,
                s->retest_done, s->retest_total, s->retest_removed);
        }
    } else if (s->verifying && s->repaired > 0) {
        if (tick_due(t))
            say(t->c, t->stage, "verifying: %d removal(s) undone by repairs so far", s->repaired);
    } else if (s->verifying)
        say(t->c, t->stage, "verifying the result (%d cables removed)", s->removed);
    else if (tick_due(t))
        say(t->c, t->stage, "%d cables tried: %d removed, %d indispensable, %d left; %d LP solves",
            s->tested, s->removed, s->indispensable, s->untested, s->lp_solves);
}

/* A stage whose LP solvers all gave up (limits, numerical failure) ends the run with "no
 * stable design found" at that stage, as issue 5 asks of design (exit 1), rather than as
 * a failed call: the input was valid, the answer is "not found". Other statuses pass. */
static tg_status solver_gave_up(tg_design_result *r, const char *stage, tg_status st, tg_error *err)
{
    if (st != TG_ERR_LIMIT && st != TG_ERR_SOLVER) return st;
    r->failed_stage = stage;
    snprintf(r->why, sizeof r->why, "the LP solvers gave up: %.700s",
             err ? err->msg : tg_status_name(st));
    return TG_OK;
}

/* meta.constrain of r->structure: the constrain stage's figures, with the set it applied. */
static tg_status constrain_meta(tg_design_result *r, const tg_constraint_set *applied,
                                const tg_design_options *opt, tg_error *err)
{
    char *m = tg_constrain_meta_json(&r->constrain, applied, &opt->constrain);
    tg_status st = m ? tg_structure_meta_set(&r->structure, "constrain", m, err) : TG_OK;
    free(m);
    return st;
}

/* *v as tg_stress_lp_certify (stability.h) for s at the given ratio bound. */
static tg_status stress_certified(const tg_structure *s, double ratio, int *v, tg_error *err)
{
    tg_stress_lp *sp = NULL;
    tg_status st = tg_stress_lp_new(&sp, s, err);
    if (st) return st;
    tg_stress_lp_set_min_ratio(sp, ratio);
    st = tg_stress_lp_certify(sp, 0, v, err);
    tg_stress_lp_free(sp);
    return st;
}

/* stage: the display's name for this form-finding ("formfind", or "revise" for the
 * revision's probes) */
static tg_formfind_options ff_options(ctx *c, const char *stage)
{
    tg_formfind_options f = c->o->formfind;
    f.interrupt = c->o->interrupt;
    /* the stages' own progress goes through design's one display */
    f.progress = c->o->progress ? on_formfind : NULL;
    f.progress_ctx = &c->tick;
    tick_start(c, stage);
    return f;
}

/* Form-find s (connectivity fixed) as a revision probe; *stable and, when wanted, the
 * result. */
static tg_status formfind(ctx *c, const tg_structure *s, int *stable, tg_formfind_result *keep)
{
    tg_formfind_options f = ff_options(c, "revise");
    tg_formfind_result fr;
    tg_status st = tg_formfind(s, &f, &fr, c->err);
    if (st) return st;
    *stable = fr.stable;
    if (keep)
        *keep = fr;
    else
        tg_formfind_result_free(&fr);
    return TG_OK;
}

/* s with a dummy strut on every cable k with !removed[k]. A pair then appears as strut
 * and cable: a bar (Sec. 5.3). */
static tg_status with_dummies(const tg_structure *s, const unsigned char *removed,
                              tg_structure *out, tg_error *err)
{
    int extra = 0;
    for (int k = 0; k < s->n_cables; k++)
        extra += !removed[k];
    tg_status st = tg_structure_alloc(out, s->n_nodes, s->n_struts + extra, s->n_cables, err);
    if (st) return st;
    memcpy(out->nodes, s->nodes, sizeof(double) * 3 * (size_t)s->n_nodes);
    memcpy(out->struts, s->struts, sizeof(tg_pair) * (size_t)s->n_struts);
    memcpy(out->cables, s->cables, sizeof(tg_pair) * (size_t)s->n_cables);
    int q = s->n_struts;
    for (int k = 0; k < s->n_cables; k++)
        if (!removed[k]) out->struts[q++] = s->cables[k];
    return TG_OK;
}

/* Form-find s with the dummies of order[0..len-1] removed; a solver failure on these
 * degenerate bar-heavy probes counts as "not stable" (conservative). */
static tg_status probe(ctx *c, const tg_structure *s, const int *order, int len,
                       unsigned char *mask, int *stable)
{
    memset(mask, 0, (size_t)s->n_cables);
    for (int k = 0; k < len; k++)
        mask[order[k]] = 1;
    tg_structure t = {0};
    tg_status st = with_dummies(s, mask, &t, c->err);
    if (!st) st = formfind(c, &t, stable, NULL);
    tg_structure_free(&t);
    c->r->revision_formfinds++;
    if (st == TG_ERR_SOLVER || st == TG_ERR_LIMIT) {
        *stable = 0;
        st = TG_OK;
    }
    return st;
}

/* Bisection: order[0..lo-1] removed is stable, order[0..hi-1] removed fails; returns the
 * shortest failing prefix length. */
static tg_status bisect(ctx *c, const tg_structure *s, const int *order, int lo, int hi,
                        unsigned char *mask, int *out)
{
    while (hi - lo > 1) {
        if (c->o->interrupt && *c->o->interrupt)
            return tg_error_set(c->err, TG_ERR_INTERRUPTED, "connectivity revision interrupted");
        int mid = lo + (hi - lo) / 2, stable = 0;
        tg_status st = probe(c, s, order, mid, mask, &stable);
        if (st) return st;
        if (stable)
            lo = mid;
        else
            hi = mid;
    }
    *out = hi;
    return TG_OK;
}

/* Flex-first removal order (design.h): sample flexes of the failed choice s at P_0 and
 * move the dummies of the cables slackened by the one that slackens the fewest to the
 * front of order (the rest keep their random order). A sample maximises (g + lambda h).d
 * over the first-order LP: g a random unit objective (and -g), h the unit vector of
 * sum_cables u.(d_a - d_b), the total cable strain, which is <= 0 on a flex; lambda > 0
 * trades the flex's size for fewer slack cables (a plain LP vertex slackens about half of
 * them). Only samples with g.d > TG_TOL_FLEX count (a genuine flex, not d = 0).
 * *n_first = how many moved (0: no flex found, order unchanged). A solver hiccup on one
 * sample only skips that sample. */
#define REV_FLEX_SAMPLES 6
static tg_status flex_first(ctx *c, const tg_structure *s, uint64_t seed, int *order, int *n_first)
{
    static const double lambdas[] = {0, 0.3, 1, 3};
    *n_first = 0;
    int n3 = 3 * s->n_nodes, nc = s->n_cables;
    double *g = malloc(sizeof(double) * (size_t)n3), *d = malloc(sizeof(double) * (size_t)n3);
    double *h = calloc((size_t)n3, sizeof(double)), *w = malloc(sizeof(double) * (size_t)n3);
    unsigned char *cur = malloc((size_t)nc), *best = malloc((size_t)nc);
    int *tmp = malloc(sizeof(int) * (size_t)nc);
    tg_flex_lp *lp = NULL;
    tg_status st = TG_OK;
    if (!g || !d || !h || !w || !cur || !best || !tmp) {
        st = tg_error_set(c->err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    /* h = gradient of the total cable strain */
    for (int q = 0; q < nc; q++) {
        const double *pa = s->nodes + 3 * s->cables[q].a, *pb = s->nodes + 3 * s->cables[q].b;
        double u[3] = {pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]};
        double len = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        if (!(len > 0)) continue;
        for (int x = 0; x < 3; x++) {
            h[3 * s->cables[q].a + x] += u[x] / len;
            h[3 * s->cables[q].b + x] -= u[x] / len;
        }
    }
    double hn = 0;
    for (int i = 0; i < n3; i++)
        hn += h[i] * h[i];
    hn = sqrt(hn);
    if (hn > 0)
        for (int i = 0; i < n3; i++)
            h[i] /= hn;
    if ((st = tg_flex_lp_new(&lp, s, c->err))) goto done;
    tg_flex_lp_set_interrupt(lp, c->o->interrupt);
    int best_n = nc + 1;
    uint64_t gs = seed ^ 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < REV_FLEX_SAMPLES; k++) {
        tg_random_objective(&gs, n3, g);
        for (int sgn = 0; sgn < 2; sgn++) {
            if (sgn)
                for (int i = 0; i < n3; i++)
                    g[i] = -g[i];
            for (size_t li = 0; li < sizeof lambdas / sizeof *lambdas; li++) {
                for (int i = 0; i < n3; i++)
                    w[i] = g[i] + lambdas[li] * h[i];
                double v = 0;
                st = tg_flex_lp_maximise_retry(lp, w, 0, &v, d, NULL, NULL, c->err);
                if (st == TG_ERR_SOLVER || st == TG_ERR_LIMIT) {
                    st = TG_OK;
                    continue;
                }
                if (st) goto done;
                double gd = 0, dmax = 0;
                for (int i = 0; i < n3; i++) {
                    gd += g[i] * d[i];
                    dmax = fmax(dmax, fabs(d[i]));
                }
                if (!(gd > TG_TOL_FLEX)) continue;
                int cnt = 0;
                for (int q = 0; q < nc; q++) {
                    cur[q] = fabs(tg_cable_strain(s, q, d)) > TG_TOL_REV_STRAIN * dmax;
                    cnt += cur[q];
                }
                if (cnt > 0 && cnt < best_n) {
                    best_n = cnt;
                    memcpy(best, cur, (size_t)nc);
                }
            }
        }
    }
    if (best_n <= nc) {
        int q = 0;
        for (int k = 0; k < nc; k++)
            if (best[order[k]]) tmp[q++] = order[k];
        for (int k = 0; k < nc; k++)
            if (!best[order[k]]) tmp[q++] = order[k];
        memcpy(order, tmp, sizeof(int) * (size_t)nc);
        *n_first = best_n;
    }
done:
    tg_flex_lp_free(lp);
    free(g), free(d), free(h), free(w), free(cur), free(best), free(tmp);
    return st;
}

/* One macro iteration: the cover set T_R (node pairs) for the failing structure s: the
 * shortest failing prefix of a seeded random removal order (design.h). (Shrinking it to a
 * small critical core in the manner of QuickXplain was tried: on the shipped examples no
 * core of <= 8 dummies failed on its own, at 10x the probes, so it was not kept.) */
static tg_status revise_once(ctx *c, const tg_structure *s, uint64_t seed, tg_pair **cover,
                             int *cover_len, int *hopeless)
{
    *cover = NULL;
    *cover_len = 0;
    *hopeless = 0;
    int nc = s->n_cables;
    int *order = malloc(sizeof(int) * (size_t)(nc > 0 ? nc : 1));
    unsigned char *mask = malloc((size_t)(nc > 0 ? nc : 1));
    tg_status st = TG_OK;
    if (!order || !mask) {
        st = tg_error_set(c->err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < nc; k++)
        order[k] = k;
    tg_rng rng;
    tg_rng_seed(&rng, seed);
    for (int k = nc - 1; k > 0; k--) {
        int j = (int)tg_rng_below(&rng, (uint64_t)k + 1);
        int t = order[k];
        order[k] = order[j];
        order[j] = t;
    }
    int stable = 0;
    /* all dummies in place: the graph as bars */
    if ((st = probe(c, s, order, 0, mask, &stable))) goto done;
    if (!stable) {
        *hopeless = 1;
        goto done;
    }
    int len = 0; /* shortest failing prefix (nc removed: the failed choice itself) */
    int lo = 0, hi = nc, nf = 0;
    if (c->o->revision_order == TG_REVISION_FLEX_FIRST) {
        if ((st = flex_first(c, s, seed, order, &nf))) goto done;
        if (nf > 0 && nf < nc) {
            if ((st = probe(c, s, order, nf, mask, &stable))) goto done;
            if (stable)
                lo = nf;
            else
                hi = nf;
            say(c, "revise",
                "flex-first: a flex slackens %d of %d cables; without their "
                "dummies form-finding %s",
                nf, nc, stable ? "succeeds" : "fails");
        }
    }
    if ((st = bisect(c, s, order, lo, hi, mask, &len))) goto done;
    int n = len;
    *cover = malloc(sizeof(tg_pair) * (size_t)(n > 0 ? n : 1));
    if (!*cover) {
        st = tg_error_set(c->err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < n; k++)
        (*cover)[k] = s->cables[order[k]];
    *cover_len = n;
done:
    free(order);
    free(mask);
    return st;
}

/* The graph is too sparse for rigidity (form-finding's count verdicts, or revision's bare
 * graph flexible) and connect's density cap took hops away (tg_connect_options
 * .max_edges_per_node): the graph at the hops asked for is tried first, from the start
 * (its revision constraints dropped: they were found on the other graph). Returns 1 when
 * it will be; once per design. */
static int full_hops(ctx *c, tg_connect_options *co0, const tg_connect_result *cr, int *ncov,
                     int *npairs, tg_design_result *r)
{
    if (!cr->hops_density_edges || !(co0->max_edges_per_node > 0)) return 0;
    say(c, "connect",
        "the graph of %d hops (the density cap) is too sparse for a rigid structure: "
        "the %d-hop graph (%d edges) instead",
        cr->hops_used, co0->hops, cr->hops_density_edges);
    co0->max_edges_per_node = 0;
    *ncov = 0;
    *npairs = 0;
    r->revisions = 0;
    r->density_cap_undone = 1;
    return 1;
}

/* The geometric constraints' tolerance (a fraction of the diagonal, constrain.h) */
static double constraint_tol(const tg_design_options *o)
{
    return o->constrain.tolerance > 0 ? o->constrain.tolerance : TG_TOL_CONSTRAINT;
}

/* Balancing's options in this run for the shape s: the caller's, with the run's seed and
 * interrupt and no display of its own (balance_watch adds design's), and the budget capped
 * (s NULL: not capped). Form-finding's tolerance bounds every node's move from its seed
 * (Sec. 5.3); balancing moves nodes further (each coordinate by up to the budget, a
 * fraction of s's diagonal), so the budget is capped at what the node that has moved most
 * still has left: sqrt(3) budget l_s <= tau l_0 - max_i |s_i - p0_i| (measured without the
 * cap: 5 of 82 CGAL meshes ended at 0.21-0.24 of the diagonal from the seeds). *room = 0
 * when nothing is left (balancing would be a no-op). */
static tg_balance_options balance_opts(const ctx *c, const tg_structure *s, int *room)
{
    tg_balance_options bo = c->o->balance_options;
    bo.seed = c->o->seed;
    bo.interrupt = c->o->interrupt;
    bo.progress = NULL;
    if (!(bo.budget > 0)) bo.budget = TG_BALANCE_BUDGET;
    /* balancing keeps struts as far apart as the constraints enforce, or connect's distance
     * when one was given (the default of both: 0.01 of the diagonal) */
    if (bo.min_strut_distance == 0 && c->cs && c->r->constrain_distance > 0) {
        /* a constrained shape meets D to the constraint tolerance (a fraction of the
         * reference's diagonal): pairs that close are watched too (else they would count
         * as already closer and be free to close in), and the balanced shape, which keeps
         * them to TG_TOL_STRUT_GAP, still meets D to the tolerance (balance_stage) */
        double tol = constraint_tol(c->o);
        bo.min_strut_distance = c->r->constrain_distance -
                                (tol - 10 * TG_TOL_STRUT_GAP) * tg_structure_diagonal(c->cs_ref);
    } else if (bo.min_strut_distance == 0 && c->o->connect.min_strut_distance > 0)
        bo.min_strut_distance = c->o->connect.min_strut_distance;
    if (room) *room = 1;
    if (s && c->p0) {
        double tau = c->o->formfind.tolerance > 0 ? c->o->formfind.tolerance : 0.2;
        double delta, Delta, ls = tg_structure_diagonal(s);
        tg_node_displacement(s->n_nodes, s->nodes, c->p0, c->l0, &delta, &Delta);
        double cap = (tau - Delta) * c->l0 / (sqrt(3.0) * ls);
        if (cap < bo.budget) bo.budget = cap;
        if (room && !(bo.budget > TG_BALANCE_MIN_STEP)) *room = 0;
    }
    return bo;
}

/* The worst residual of the geometric constraints in force (c->cs) at nodes p, as the
 * constrain stage measures them (0 when there are none). */
static tg_status constraint_worst(const ctx *c, const double *p, double *worst)
{
    *worst = 0;
    if (!c->cs) return TG_OK;
    tg_constraint_residuals kr;
    tg_status st = tg_constraint_residuals_of(c->cs_ref, p, c->cs, &kr, c->err);
    if (!st) *worst = kr.worst;
    return st;
}

/* *broke = 1 when the balanced shape b breaks the geometric constraints in force (*worst:
 * the worst residual). A failed call frees b. */
static tg_status balanced_breaks(const ctx *c, tg_balance_result *b, int *broke, double *worst)
{
    tg_status st = constraint_worst(c, b->shape.nodes, worst);
    if (st) tg_balance_result_free(b);
    *broke = !st && *worst > constraint_tol(c->o);
    return st;
}

/* Criterion stress (simplify.h) starts from a certified strictly proper stress: *start = s
 * when s has one at *ratio and at the balancing target (TG_DESIGN_PREBALANCE_TARGET, or 100
 * times *ratio), else s balanced to that target (in *pb, *have_pb = 1; not under constraints
 * balancing does not keep: its moves would break them). After balancing, *ratio may be
 * lowered by tenths down to min_ratio until a stress is certified. No start: *start = NULL,
 * why says why. Balancing's time counts as the balance stage's. */
static tg_status stress_start(ctx *c, const tg_structure *s, double *ratio, double min_ratio,
                              tg_balance_result *pb, int *have_pb, const tg_structure **start,
                              char *why, size_t why_len)
{
    tg_error *err = c->err;
    int constrained = c->cs && !c->cs_balance_keeps;
    *start = NULL;
    *have_pb = 0;
    double target = fmin(1.0, fmax(TG_DESIGN_PREBALANCE_TARGET, 100 * *ratio));
    int v = 0;
    tg_status st = stress_certified(s, *ratio, &v, err);
    if (st) return st;
    /* A stress certified at the criterion's ratio but not at the balancing target is
     * balanced too: starting from a barely certified stress, few removals keep one (the
     * bench's arch84 at 3 hops: 1105 -> 1003 cables unbalanced, 1105 -> 589 balanced). */
    int barely = 0;
    if (v == 1 && !constrained) {
        if ((st = stress_certified(s, target, &v, err))) return st;
        barely = v != 1;
    }
    if (v == 1 && !barely) {
        *start = s;
        return TG_OK;
    }
    if (constrained) {
        snprintf(why, why_len,
                 "criterion stress: the constrained shape has no certified strictly proper "
                 "stress (smallest cable tension at least %g of the largest), and balancing "
                 "it would break the geometric constraints; use --simplify-criterion rigid",
                 *ratio);
        return TG_OK;
    }
    double t0 = tg_now();
    int room = 1;
    tg_balance_options bo = balance_opts(c, s, &room);
    bo.target = target;
    if (!room) {
        if (barely) { /* certified at the ratio, only not at the target: start from it */
            *start = s;
            return TG_OK;
        }
        snprintf(why, why_len,
                 "criterion stress: the form-found shape has no certified stress at %g and "
                 "form-finding used the whole tolerance, which leaves balancing no room",
                 *ratio);
        return TG_OK;
    }
    say(c, "balance",
        "criterion stress: %s in the form-found shape; balancing to a smallest cable "
        "tension of %.3g of the largest first",
        barely ? "a certified stress only below the balancing target" : "no certified stress",
        bo.target);
    balance_watch(c, &bo);
    st = tg_balance(s, &bo, pb, err);
    c->r->seconds_balance += tg_now() - t0;
    if (st == TG_ERR_INVALID) {
        snprintf(why, why_len,
                 "criterion stress: no certified strictly proper stress to start from, and "
                 "balancing could not start: %.500s",
                 err->msg);
        return TG_OK;
    }
    if (st) return st;
    double worst, tol = constraint_tol(c->o);
    int broke;
    if ((st = balanced_breaks(c, pb, &broke, &worst))) return st;
    if (broke) {
        snprintf(why, why_len,
                 "criterion stress: no certified strictly proper stress in the constrained "
                 "shape, and the balanced one broke the geometric constraints (worst "
                 "residual %.3g of the diagonal, tolerance %.3g)",
                 worst, tol);
        tg_balance_result_free(pb);
        return TG_OK;
    }
    *have_pb = 1;
    for (;;) {
        if ((st = stress_certified(&pb->shape, *ratio, &v, err))) break;
        if (v == 1 || !(*ratio / 10 >= min_ratio)) break;
        *ratio /= 10;
    }
    if (st || v != 1) {
        if (!st)
            snprintf(why, why_len,
                     "criterion stress: no certified strictly proper stress (smallest cable "
                     "tension at least %g of the largest) even after balancing (most even "
                     "stress: %.3g of the largest)",
                     *ratio, pb->ratio_after);
        tg_balance_result_free(pb);
        *have_pb = 0;
        return st;
    }
    say(c, "balance", "smallest cable tension %.3g -> %.3g of the largest, Delta %.3g",
        pb->ratio_before, pb->ratio_after, pb->Delta);
    *start = &pb->shape;
    return TG_OK;
}

/* The smallest-tension ratio balancing aims at (balance.h). */
static double balance_target(const tg_design_options *o)
{
    return o->balance_options.target > 0 ? o->balance_options.target : TG_BALANCE_TARGET;
}

/* Simplification of s with options *so (interrupt, progress and the check's seed set here);
 * its time adds to the stage's. */
static tg_status simplify_stage(ctx *c, const tg_structure *s, tg_simplify_options *so,
                                tg_simplify_result *sr)
{
    tg_design_result *r = c->r;
    double t0 = tg_now();
    so->interrupt = c->o->interrupt;
    so->progress = c->o->progress ? on_simplify : NULL;
    so->progress_ctx = &c->tick;
    tick_start(c, "simplify");
    /* simplification verifies with the objective of the check of record too */
    so->verify_check_seed = 1;
    so->check_seed = c->o->seed;
    say(c, "simplify", "removing redundant cables (%d cables)%s", s->n_cables,
        s->n_cables >= TG_SIMPLIFY_LARGE && !so->max_tests && !so->time_limit
            ? "; a large input: --simplify-time-limit S or --simplify-max-tests N bound "
              "this stage"
            : "");
    tg_status st = tg_simplify(s, so, sr, c->err);
    r->seconds_simplify += tg_now() - t0;
    if (st) return st;
    say(c, "simplify", "%d -> %d cables (%d LP solves)", sr->cables_before, sr->cables_after,
        sr->lp_solves);
    r->simplify_stopped = sr->stopped;
    r->simplify_untested = sr->untested_kept;
    if (sr->stopped)
        say(c, "simplify", "budget (%s) reached: %d cables kept untested",
            tg_simplify_stop_name(sr->stopped), sr->untested_kept);
    return TG_OK;
}

/* Balancing of s (balance.h). *kept = 1: br holds the balanced shape; 0: skipped (no tension
 * stress to start from) or not kept (it broke the geometric constraints in force), skipped
 * says why. Its time adds to the stage's. */
static tg_status balance_stage(ctx *c, const tg_structure *s, tg_balance_result *br, int *kept,
                               char *skipped, size_t skipped_len)
{
    tg_error *err = c->err;
    *kept = 0;
    c->balance_refused = 0;
    int room = 1;
    tg_balance_options bo = balance_opts(c, s, &room);
    if (!room) {
        snprintf(skipped, skipped_len,
                 "no room: the nodes are already the tolerance from their seeds");
        return TG_OK;
    }
    c->budget_used = bo.budget;
    say(c, "balance", "raising the smallest cable tension (budget %.3g of the diagonal)",
        bo.budget);
    double t0 = tg_now();
    balance_watch(c, &bo);
    tg_status st = tg_balance(s, &bo, br, err);
    c->r->seconds_balance += tg_now() - t0;
    c->balance_refused = st == TG_ERR_INVALID;
    if (st == TG_ERR_INVALID) {
        /* no tension stress above TG_TOL_STRESS_MARGIN to start from (or not first-order
         * rigid by balancing's own check): the design stands as it is, unbalanced, and the
         * summary says so; the balance fallback may still find one */
        snprintf(skipped, skipped_len, "%.250s", err->msg);
        return TG_OK;
    }
    if (st) return st;
    /* balancing keeps the strut distance only: a balanced shape that breaks any constraint
     * is not kept */
    double worst, tol = constraint_tol(c->o);
    int broke;
    if ((st = balanced_breaks(c, br, &broke, &worst))) return st;
    if (broke) {
        snprintf(skipped, skipped_len,
                 "the balanced shape broke the geometric constraints (worst residual %.3g "
                 "of the diagonal, tolerance %.3g; it would have raised the smallest "
                 "cable tension from %.3g %% to %.3g %%)",
                 worst, tol, 100 * br->ratio_before, 100 * br->ratio_after);
        tg_balance_result_free(br);
        return TG_OK;
    }
    *kept = 1;
    return TG_OK;
}

/* The balance fallback (design.h): the stress route from the form-found shape `pre`, after
 * the paper's route (*sr simplified, *br balanced) fell short of balancing's target. When
 * the route's result is kept, *sr, *br and *so_used are replaced by its own (the paper's are
 * freed); r records the route either way. On a failed call *sr and *br are the caller's to
 * free. */
static tg_status balance_fallback(ctx *c, const tg_structure *pre, tg_simplify_result *sr,
                                  tg_balance_result *br, tg_simplify_options *so_used)
{
    const tg_design_options *opt = c->o;
    tg_design_result *r = c->r;
    tg_error *err = c->err;
    tg_simplify_result sr2 = {0};
    tg_balance_result br2 = {0};
    int have_sr2 = 0, have_br2 = 0;
    r->balance_fallback = 1;
    /* the stress route's simplification reports here too: put back when not kept */
    tg_simplify_stop stop0 = r->simplify_stopped;
    int untested0 = r->simplify_untested;
    double budget0 = c->budget_used; /* the paper's route's balancing, meta.balance.budget */
    r->fallback_rigid_ratio = br->ratio_after;
    r->fallback_unbalanced = c->balance_refused;
    r->fallback_target = balance_target(opt);
    if (!c->balance_refused)
        say(c, "balance",
            "fallback: the smallest cable tension stays at %.3g %% of the largest (target "
            "%g %%); the stress route: balance the form-found shape, simplify keeping a "
            "stress, balance again",
            100 * br->ratio_after, 100 * balance_target(opt));
    else
        say(c, "balance",
            "fallback: the simplified design could not be balanced; the stress route: "
            "balance the form-found shape, simplify keeping a stress, balance again");
    double ratio = TG_DESIGN_FALLBACK_STRESS_RATIO, t0 = tg_now();
    const tg_structure *start = NULL;
    tg_balance_result pb2 = {0};
    int have_pb2 = 0;
    tg_status st =
        stress_start(c, pre, &ratio, TG_DESIGN_FALLBACK_STRESS_RATIO_MIN, &pb2, &have_pb2, &start,
                     r->balance_fallback_why, sizeof r->balance_fallback_why);
    int balanced_first = have_pb2; /* else the form-found shape was certified as it is */
    double pre_before = pb2.ratio_before, pre_after = pb2.ratio_after, pre_delta = pb2.Delta;
    if (!st && start) {
        tg_simplify_options so2 = opt->simplify;
        so2.criterion = TG_SIMPLIFY_STRESS;
        so2.min_tension_ratio = ratio;
        st = simplify_stage(c, start, &so2, &sr2);
        if (!st) {
            have_sr2 = 1;
            st = balance_stage(c, &sr2.shape, &br2, &have_br2, r->balance_fallback_why,
                               sizeof r->balance_fallback_why);
        }
        if (!st) *so_used = so2;
    }
    if (have_pb2) tg_balance_result_free(&pb2);
    if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) {
        snprintf(r->balance_fallback_why, sizeof r->balance_fallback_why,
                 "the LP solvers gave up: %.300s", err->msg);
        st = TG_OK;
    }
    if (!st && have_br2 && !(br2.ratio_after > br->ratio_after))
        snprintf(r->balance_fallback_why, sizeof r->balance_fallback_why,
                 "the stress route reached %.3g %% only", 100 * br2.ratio_after);
    r->fallback_ratio = have_br2 ? br2.ratio_after : 0;
    r->fallback_min_tension_ratio = ratio;
    if (!st && have_br2 && br2.ratio_after > br->ratio_after) {
        r->balance_fallback = 2; /* kept */
        r->balance_fallback_why[0] = 0;
        tg_simplify_result_free(sr);
        tg_balance_result_free(br);
        *sr = sr2;
        *br = br2;
        have_sr2 = have_br2 = 0;
        r->prebalanced = balanced_first;
        r->pre_ratio_before = pre_before;
        r->pre_ratio_after = pre_after;
        r->pre_Delta = pre_delta;
        r->cables_final = sr->shape.n_cables;
    } else {
        *so_used = opt->simplify;
        r->simplify_stopped = stop0;
        r->simplify_untested = untested0;
        c->budget_used = budget0;
    }
    if (have_sr2) tg_simplify_result_free(&sr2);
    if (have_br2) tg_balance_result_free(&br2);
    r->seconds_balance_fallback = tg_now() - t0;
    if (st) return st;
    if (r->balance_fallback == 2)
        say(c, "balance", "fallback kept: %.3g %% -> %.3g %% of the largest (%d cables)",
            100 * r->fallback_rigid_ratio, 100 * br->ratio_after, sr->shape.n_cables);
    else
        say(c, "balance", "fallback not kept: %s", r->balance_fallback_why);
    return TG_OK;
}

/* r->closest_struts, closest_a, closest_b of s (design.h) */
static void closest_struts(const tg_structure *s, tg_design_result *r)
{
    r->closest_struts = INFINITY;
    r->closest_a = r->closest_b = -1;
    for (int k = 0; k < s->n_struts; k++)
        for (int l = k + 1; l < s->n_struts; l++) {
            tg_pair a = s->struts[k], b = s->struts[l];
            if (tg_pair_shares_node(a, b)) continue;
            double d = tg_segment_distance(s->nodes + 3 * a.a, s->nodes + 3 * a.b,
                                           s->nodes + 3 * b.a, s->nodes + 3 * b.b);
            if (d < r->closest_struts) {
                r->closest_struts = d;
                r->closest_a = k;
                r->closest_b = l;
            }
        }
}

/* The pipeline on a prepared input. */
/* cone_try: the cone fallback's first try (design_cone): no revision once the penalty has
 * changed the strut ILP's objective; while it has not, the try is the paper's design and
 * goes on with its revisions */
/* pool: the cutting planes of the last strut ILP on these seeds (in: a warm start for the
 * first one, out: the last one's), tg_connect_options.warm_planes */
typedef struct plane_pool {
    double *p;
    int n;
} plane_pool;

/* pool takes over cr's planes (its own copy: cr is freed before the next solve) */
static tg_status pool_keep(plane_pool *pool, const tg_connect_result *cr, tg_error *err)
{
    if (!cr->planes || cr->planes_used <= 0) return TG_OK;
    double *p = malloc(sizeof(double) * 4 * (size_t)cr->planes_used);
    if (!p) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    memcpy(p, cr->planes, sizeof(double) * 4 * (size_t)cr->planes_used);
    free(pool->p);
    pool->p = p;
    pool->n = cr->planes_used;
    return TG_OK;
}

static tg_status design_once(const tg_mesh *in, const tg_design_options *opt, tg_design_result *r,
                             tg_error *err, int cone_try, plane_pool *pool)
{
    memset(r, 0, sizeof *r);
    r->fallback_close_a = r->fallback_close_b = -1;
    r->closest_a = r->closest_b = -1;
    r->closest_struts = INFINITY;
    r->tension_ratio = NAN;
    ctx c = {opt, r, err, {0}, NULL, 0, 0, 0, NULL, NULL, 0};
    double t_start = tg_now();
    int max_rev = opt->max_revisions < 0 ? 0 : opt->max_revisions > 0 ? opt->max_revisions : 20;
    int *cstart = malloc(sizeof(int) * (size_t)(max_rev + 2));
    tg_pair *cpairs = NULL;
    int ncov = 0, npairs = 0;
    tg_connect_result cr = {0};
    tg_formfind_result fr = {0};
    int have_fr = 0;
    tg_status st = TG_OK;
    if (!cstart) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    cstart[0] = 0;
    /* bad constraint groups are bad input: say so now, not after connect and form-finding
     * (an odd count's repair may add a node; the exact count is checked again by the
     * constrain stage) */
    if ((st = tg_constraint_set_check(&opt->constraints, in->n_verts + in->n_verts % 2, err))) {
        free(cstart);
        return st;
    }
    uint64_t rev_seed = opt->seed;
    tg_connect_options co0 = opt->connect; /* the distance fallback changes it */
    for (int macro = 0;; macro++) {
        tg_connect_options co = co0;
        co.interrupt = opt->interrupt;
        co.n_covers = ncov;
        co.cover_start = cstart;
        co.cover_pairs = cpairs;
        co.warm_planes = pool->p;
        co.n_warm_planes = pool->n;
        double t0 = tg_now();
        tg_connect_result_free(&cr);
        say(&c, "connect", "macro iteration %d: strut ILP with %d revision constraint(s)", macro,
            ncov);
        if ((st = tg_connect(in, &co, &cr, err)) || (st = pool_keep(pool, &cr, err))) goto done;
        r->seconds_connect += tg_now() - t0;
        if (!cr.feasible && macro == 0 && !r->distance_fallback && !opt->no_distance_fallback &&
            cr.infeasible_stage == 2 && cr.conflict_distance > 0) {
            /* The minimal strut distance alone makes the ILP infeasible (grid-like seeds:
             * admissible struts cross exactly). Choose the struts without it, and push
             * them apart to it as a geometric constraint (Sec. 5.4) after form-finding,
             * where the shape is free to move (measured: a 3x2x1 box of unit squares). */
            r->distance_fallback = 1;
            r->fallback_distance = cr.conflict_distance;
            r->fallback_close_a = cr.close_seed_a;
            r->fallback_close_b = cr.close_seed_b;
            r->fallback_close_distance = cr.close_seed_distance;
            co0.min_strut_distance = 0;
            say(&c, "connect",
                "the minimal strut distance %.4g makes the strut ILP infeasible: struts "
                "chosen without it, then pushed %.4g apart by a geometric constraint",
                cr.conflict_distance, cr.conflict_distance);
            macro--;
            continue;
        }
        if (!cr.feasible) {
            r->seeds = cr.n_seeds; /* the summary's seed count, also of a failure */
            r->edges_kept = cr.edges_kept;
            r->failed_stage = macro == 0 ? "connect" : "revise";
            r->revisions_failed = macro > 0;
            snprintf(r->why, sizeof r->why, "%s%.700s",
                     macro == 0 ? "no admissible strut assignment: "
                                : "after revision constraints none remains: ",
                     cr.why);
            goto done;
        }
        say(&c, "connect", "%d seeds, %d edges, %d struts, %d cables, ILP gap %.3g", cr.n_seeds,
            cr.edges_kept, cr.structure.n_struts, cr.structure.n_cables, cr.gap);
        /* the summary's counts, also of a failure further on (they were 0 after a
         * low-degree verdict of form-finding) */
        r->seeds = cr.n_seeds;
        r->edges_kept = cr.edges_kept;
        r->struts = cr.structure.n_struts;
        r->cables_connect = cr.structure.n_cables;
        r->ilp_gap = cr.gap;
        t0 = tg_now();
        if (have_fr) tg_formfind_result_free(&fr);
        tg_formfind_options fo = ff_options(&c, "formfind");
        if ((st = tg_formfind(&cr.structure, &fo, &fr, err))) {
            st = solver_gave_up(r, "formfind", st, err);
            goto done;
        }
        have_fr = 1;
        r->seconds_formfind += tg_now() - t0;
        r->formfind_iterations = fr.iterations;
        r->delta = fr.delta;
        r->Delta = fr.Delta;
        say(&c, "formfind", "%s after %d iterations (Delta %.4f of the diagonal, %s)",
            fr.stable ? "stable" : "failed", fr.iterations, fr.Delta,
            tg_formfind_reason_name(fr.reason));
        if (fr.stable) {
            c.p0 = cr.structure.nodes;
            c.l0 = tg_structure_diagonal(&cr.structure);
            break;
        }
        if (fr.reason == TG_FF_TOO_FEW_MEMBERS || fr.reason == TG_FF_LOW_DEGREE) {
            if (full_hops(&c, &co0, &cr, &ncov, &npairs, r)) {
                macro = -1;
                continue;
            }
            r->failed_stage = "formfind";
            snprintf(r->why, sizeof r->why,
                     "form-finding cannot succeed: %s (%d members, at least %d needed; node %d "
                     "has %d); use a larger --hops or --knn, or more seeds (where a mesh is "
                     "thin, few edges stay inside it)",
                     tg_formfind_reason_name(fr.reason), fr.n_members, fr.min_members,
                     fr.low_degree_node, fr.low_degree);
            r->sparse_graph = 1;
            goto done;
        }
        if (macro >= (cone_try && cr.cone_penalised ? 0 : max_rev)) {
            r->failed_stage = "revise";
            r->revisions_failed = 1;
            char bare[200] = "";
            if (cr.cone_bare_nodes > 0)
                snprintf(
                    bare, sizeof bare,
                    "; at %d node(s) (e.g. node %d) every admissible strut points out of "
                    "the cone of the node's cables (a thin part: another --seeds count may help)",
                    cr.cone_bare_nodes, cr.cone_bare_node);
            snprintf(r->why, sizeof r->why,
                     "form-finding failed (%s) and %d connectivity revisions did not find a "
                     "strut choice that form-finds within the tolerance; raise --max-revisions "
                     "or --tolerance%s",
                     tg_formfind_reason_name(fr.reason), macro, bare);
            goto done;
        }
        t0 = tg_now();
        tg_pair *cover = NULL;
        int clen = 0, hopeless = 0;
        st = revise_once(&c, &cr.structure, rev_seed, &cover, &clen, &hopeless);
        rev_seed = rev_seed * 6364136223846793005ULL + 1442695040888963407ULL;
        r->seconds_revise += tg_now() - t0;
        if (st) goto done;
        if (hopeless) {
            if (full_hops(&c, &co0, &cr, &ncov, &npairs, r)) {
                macro = -1;
                continue;
            }
            r->failed_stage = "revise";
            snprintf(r->why, sizeof r->why,
                     "form-finding failed (%s), and even the bare graph with every edge a bar "
                     "cannot be made first-order rigid within the tolerance: no strut choice "
                     "can; use a larger --hops or --knn, or more seeds",
                     tg_formfind_reason_name(fr.reason));
            r->sparse_graph = 1;
            goto done;
        }
        tg_pair *np = realloc(cpairs, sizeof(tg_pair) * (size_t)(npairs + clen + 1));
        if (!np) {
            free(cover);
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        cpairs = np;
        memcpy(cpairs + npairs, cover, sizeof(tg_pair) * (size_t)clen);
        free(cover);
        npairs += clen;
        cstart[++ncov] = npairs;
        if (r->revisions < 64) r->cover_sizes[r->revisions] = clen;
        r->revisions++;
        say(&c, "revise",
            "macro iteration %d: %d of %d dummy struts removed before "
            "form-finding failed; Eq. 7 constraint over them added (%d probes so far)",
            macro + 1, clen, cr.structure.n_cables, r->revision_formfinds);
    }
    /* geometric constraints (Sec. 5.4) */
    tg_structure *pre = &fr.shape;
    const tg_constraint_set *cs0 = &opt->constraints;
    tg_constraint_set cs_used = {0}; /* as the constrain stage applied them */
    if (cs0->min_strut_distance > 0 || cs0->planar.n_groups || cs0->shape.n_groups ||
        cs0->forbidden || opt->keep_strut_distance || r->distance_fallback) {
        double t0 = tg_now();
        tg_constraint_set cs = *cs0;
        if (!(cs.min_strut_distance > 0) && opt->keep_strut_distance)
            cs.min_strut_distance = cr.conflict_distance;
        if (r->distance_fallback && !(cs.min_strut_distance >= r->fallback_distance))
            cs.min_strut_distance = r->fallback_distance;
        if (!cs.shape_ref) cs.shape_ref = cr.structure.nodes;
        r->constrain_distance = cs.min_strut_distance;
        cs_used = cs;
        tg_constrain_options ko = opt->constrain;
        ko.seed = opt->seed;
        ko.formfind = opt->formfind;
        ko.interrupt = opt->interrupt;
        ko.progress = NULL;
        say(&c, "constrain",
            "geometric constraints: strut distance %.4g, %d planar, %d shape "
            "group(s)%s",
            cs.min_strut_distance, cs.planar.n_groups, cs.shape.n_groups,
            cs.forbidden ? ", a forbidden zone" : "");
        if ((st = tg_constrain(&fr.shape, &cs, &ko, &r->constrain, err))) {
            st = solver_gave_up(r, "constrain", st, err);
            goto done;
        }
        r->constrained = 1;
        c.cs = &cs_used;
        c.cs_ref = &fr.shape;
        c.cs_balance_keeps = !cs.planar.n_groups && !cs.shape.n_groups && !cs.forbidden;
        r->seconds_constrain = tg_now() - t0;
        say(&c, "constrain",
            "%s after %d round(s): worst residual %.3g of the diagonal, Delta %.3g",
            r->constrain.satisfied && r->constrain.stable ? "met" : "not met", r->constrain.rounds,
            r->constrain.after.worst, r->constrain.Delta);
        if (!(r->constrain.satisfied && r->constrain.stable)) {
            r->failed_stage = "constrain";
            int len = snprintf(r->why, sizeof r->why,
                               "the geometric constraints were not met with a stable shape "
                               "after %d round(s) (%s; worst residual %.3g of the diagonal)",
                               r->constrain.rounds, tg_constrain_reason_name(r->constrain.reason),
                               r->constrain.after.worst);
            if (r->distance_fallback && r->fallback_close_a >= 0 && len > 0 &&
                (size_t)len < sizeof r->why)
                /* the pushed distance cannot be met near two seeds closer than it */
                snprintf(r->why + len, sizeof r->why - (size_t)len,
                         "; the strut distance %.4g was pushed for after connect found it "
                         "infeasible, but seeds %d and %d (the nodes of those numbers) are "
                         "only %.4g apart: try a --min-strut-distance below %.4g, or fewer "
                         "seeds (--seeds)",
                         r->fallback_distance, r->fallback_close_a, r->fallback_close_b,
                         r->fallback_close_distance, r->fallback_close_distance);
            /* the last shape: the constrained attempt if it is stable, else form-finding's */
            st = tg_structure_copy(&r->structure,
                                   r->constrain.stable ? &r->constrain.shape : &fr.shape, err);
            if (!st) {
                free(r->structure.meta);
                r->structure.meta = NULL;
                st = constrain_meta(r, &cs, opt, err);
            }
            goto done;
        }
        pre = &r->constrain.shape;
    }
    /* criterion stress: a certified stress to start from, by balancing when needed */
    tg_balance_result pb = {0};
    int have_pb = 0;
    if (!opt->no_simplify && opt->simplify.criterion == TG_SIMPLIFY_STRESS) {
        double ratio = tg_simplify_min_tension_ratio(&opt->simplify);
        const tg_structure *start = NULL;
        st = stress_start(&c, pre, &ratio, ratio, &pb, &have_pb, &start, r->why, sizeof r->why);
        if (st || !start) {
            if (!st) r->failed_stage = "simplify";
            st = solver_gave_up(r, "balance", st, err);
            goto done;
        }
        if (have_pb) {
            r->prebalanced = 1;
            r->pre_ratio_before = pb.ratio_before;
            r->pre_ratio_after = pb.ratio_after;
            r->pre_Delta = pb.Delta;
        }
        pre = (tg_structure *)start;
    }
    /* simplification */
    tg_structure *final = pre;
    tg_simplify_result sr = {0};
    tg_simplify_options so_used = opt->simplify;
    int have_sr = 0;
    if (!opt->no_simplify) {
        st = simplify_stage(&c, pre, &so_used, &sr);
        if (have_pb) tg_balance_result_free(&pb); /* the result holds its own copy */
        have_pb = 0;
        if (st) {
            st = solver_gave_up(r, "simplify", st, err);
            goto done;
        }
        have_sr = 1;
        final = &sr.shape;
    }
    r->cables_final = final->n_cables;
    /* balancing: small moves that raise the smallest cable tension */
    tg_balance_result br = {0};
    int have_br = 0;
    if (opt->balance) {
        st = balance_stage(&c, final, &br, &have_br, r->balance_skipped, sizeof r->balance_skipped);
        if (st) {
            if (have_sr) tg_simplify_result_free(&sr);
            st = solver_gave_up(r, "balance", st, err);
            goto done;
        }
        if (!have_br) say(&c, "balance", "skipped: %s", r->balance_skipped);
    }
    /* the balance fallback: when balancing fell short of its target, or could not start
     * because the paper's simplification left no stress with every cable in tension (br is
     * then empty: ratio 0; measured on CGAL's points.xyz: a stress margin of 1e-9, which
     * the final check does not certify) */
    if ((have_br || (opt->balance && c.balance_refused)) && have_sr &&
        (!c.cs || c.cs_balance_keeps) && opt->simplify.criterion == TG_SIMPLIFY_RIGID &&
        !opt->no_balance_fallback && br.ratio_after < balance_target(opt)) {
        if ((st = balance_fallback(&c, pre, &sr, &br, &so_used))) {
            tg_simplify_result_free(&sr);
            tg_balance_result_free(&br);
            goto done;
        }
        if (r->balance_fallback == 2 && !have_br) {
            have_br = 1;
            r->balance_skipped[0] = 0;
        }
    }
    if (have_br) {
        final = &br.shape;
        r->balanced = 1;
        r->ratio_before = br.ratio_before;
        r->ratio_after = br.ratio_after;
        r->balance_Delta = br.Delta;
        r->balance_strut_distance = br.strut_distance_kept;
        r->balance_insertion = br.insertion_kept;
        r->balance_insertion_under = br.insertion_unwatched;
        r->balance_distance_under = br.strut_distance_unwatched;
        say(&c, "balance", "smallest cable tension %.3g %% -> %.3g %% of the largest, Delta %.3g",
            100 * br.ratio_before, 100 * br.ratio_after, br.Delta);
    } else if (have_sr) {
        final = &sr.shape;
    }
    tg_node_displacement(final->n_nodes, final->nodes, c.p0, c.l0, &r->delta_final,
                         &r->Delta_final);
    closest_struts(final, r);
    /* the verdict of record */
    {
        double t0 = tg_now();
        tg_stability chk;
        tg_stability_options ko = {0};
        ko.seed = opt->seed;
        ko.interrupt = opt->interrupt;
        st = tg_stability_check(final, &ko, &chk, err);
        if (st) {
            if (have_sr) tg_simplify_result_free(&sr);
            if (have_br) tg_balance_result_free(&br);
            st = solver_gave_up(r, "check", st, err);
            goto done;
        }
        r->cls = chk.cls;
        r->checked = 1;
        r->tension_ratio = chk.tension_ratio;
        r->stable = chk.rigid || chk.prestress_stable;
        if (!r->stable) {
            r->failed_stage = "check";
            snprintf(r->why, sizeof r->why, "the final design failed the stability check (%s)",
                     tg_stability_class_name(chk.cls));
        }
        tg_stability_free(&chk);
        r->seconds_check = tg_now() - t0;
        say(&c, "check", "%s", tg_stability_class_name(r->cls));
    }
    st = tg_structure_copy(&r->structure, final, err);
    if (!st) {
        /* meta is rebuilt by stage: formfind and simplify here, connect and design by the
         * caller, which knows the input */
        free(r->structure.meta);
        r->structure.meta = NULL;
    }
    if (have_sr) {
        char *m = tg_simplify_meta_json(&sr, &so_used);
        if (!st && m) st = tg_structure_meta_set(&r->structure, "simplify", m, err);
        free(m);
        tg_simplify_result_free(&sr);
    }
    if (have_br) {
        tg_balance_options bo = balance_opts(&c, NULL, NULL);
        bo.budget = c.budget_used;
        char *m = tg_balance_meta_json(&br, &bo);
        if (!st && m) st = tg_structure_meta_set(&r->structure, "balance", m, err);
        free(m);
        tg_balance_result_free(&br);
    }
    if (!st) {
        char *m = tg_formfind_meta_json(&fr, &opt->formfind);
        if (m) st = tg_structure_meta_set(&r->structure, "formfind", m, err);
        free(m);
    }
    if (!st && r->constrained) st = constrain_meta(r, &cs_used, opt, err);
done:
    if (r->failed_stage && !r->structure.nodes && st == TG_OK) {
        /* keep the last shape reached so the caller can show or keep it */
        const tg_structure *last = have_fr ? &fr.shape : cr.structure.nodes ? &cr.structure : NULL;
        if (last) st = tg_structure_copy(&r->structure, last, err);
    }
    r->seconds_total = tg_now() - t_start;
    if (have_fr) tg_formfind_result_free(&fr);
    r->connect = cr; /* ownership moves to the result */
    free(cstart);
    free(cpairs);
    if (st) tg_design_result_free(r); /* a failed call leaves nothing to free */
    return st;
}

/* design_once with the cone penalty and no revision, then the cone fallback (design.h) */
static tg_status design_cone(const tg_mesh *in, const tg_design_options *opt, tg_design_result *r,
                             tg_error *err)
{
    plane_pool pool = {NULL, 0};
    tg_status st;
    if (opt->no_cone_fallback || !(opt->connect.cone_weight > 0)) {
        st = design_once(in, opt, r, err, 0, &pool);
        free(pool.p);
        return st;
    }
    double t_first = tg_now();
    st = design_once(in, opt, r, err, 1, &pool);
    /* a penalty that changed no likelihood left the paper's design, revisions included */
    /* only a failure of the strut choice's shape: a simplification, balancing or check that
     * fails (criterion stress without a certified stress, solvers giving up) is no sign
     * that another strut choice would do (the torus at criterion stress 0.05 was designed
     * twice to the same failure) */
    if (st || r->stable || r->sparse_graph || !r->failed_stage ||
        !(!strcmp(r->failed_stage, "formfind") || !strcmp(r->failed_stage, "revise") ||
          !strcmp(r->failed_stage, "constrain")) ||
        !r->connect.cone_penalised) {
        free(pool.p);
        return st;
    }
    char why[sizeof r->cone_fallback_why];
    snprintf(why, sizeof why, "stage %s: %.700s", r->failed_stage, r->why);
    tg_say(opt->progress, opt->progress_ctx, "connect",
           "cone fallback: the cone penalty's strut choice failed (%s); the same seeds again "
           "with the likelihood alone (cone weight 0)",
           why);
    tg_design_options o = *opt;
    o.connect.cone_weight = 0;
    tg_design_result_free(r);
    double set_aside = tg_now() - t_first;
    /* the same seeds: the first try's planes are rows of this ILP too */
    st = design_once(in, &o, r, err, 0, &pool);
    free(pool.p);
    if (st) return st;
    r->seconds_set_aside = set_aside;
    r->cone_fallback = 1;
    memcpy(r->cone_fallback_why, why, sizeof why);
    return TG_OK;
}

/* The failure is one that more seeds (fewer = 0) or fewer seeds (fewer = 1) may mend
 * (tg_design_options, seed fallback). */
static int seeds_may_help(const tg_design_result *r, int fewer)
{
    if (r->stable || !r->failed_stage) return 0;
    /* fewer seeds too: a decimated mesh has other vertex degrees and edges (CGAL's u.off,
     * 86 vertices: a node with 3 members at the full count designed at 64, before connect
     * admitted cables outside the mesh for such nodes; a graph short of edges now comes
     * from the hops or the cloud's neighbours) */
    if (r->sparse_graph) return 1;
    /* no strut choice form-finds: fewer seeds give every node more room and the thin parts
     * fewer nodes (CGAL's elephant and bunny00 at 30 seeds: 20 revisions fail, at 24 they
     * design in 2.8 and 5.5 s; elephant at 40 fails too) */
    if (r->revisions_failed) return fewer;
    if (strcmp(r->failed_stage, "connect")) return 0;
    int s = r->connect.infeasible_stage;
    if (s == 0 || s == 1 || s == 4) return 1;
    /* no answer within the ILP's limits: a smaller ILP may give one, a larger one not */
    return fewer && s == -1 && r->connect.ilp_outcome == TG_ILP_NO_ANSWER;
}

tg_status tg_design(const tg_mesh *in, const tg_design_options *opt, tg_design_result *r,
                    tg_error *err)
{
    memset(r, 0, sizeof *r);
    tg_design_options def;
    if (!opt) {
        tg_design_options_default(&def);
        opt = &def;
    }
    double t0 = tg_now();
    if (opt->connect.cloud) {
        /* a cloud is thinned to prepare.seeds by farthest-point sampling (prepare.h) */
        tg_mesh m = {0};
        int from = 0;
        tg_status st = tg_cloud_subsample(in, opt->prepare.seeds, &m, &from, err);
        if (!st) st = design_cone(&m, opt, r, err);
        tg_mesh_free(&m);
        if (st) return st;
        r->prepare.decimated_from = from;
        r->seeds_requested = r->seeds_used = opt->prepare.seeds;
        r->seconds_total = tg_now() - t0;
        return TG_OK;
    }
    tg_prepare_options po = opt->prepare;
    po.even_count = opt->connect.odd == TG_ODD_REFUSE;
    int groups = opt->constraints.planar.n_groups > 0 || opt->constraints.shape.n_groups > 0;
    char why[sizeof r->seed_fallback_why] = "";
    double prep = 0, set_aside = 0;
    /* the direction, fixed by the first try: fewer when it used every vertex or its
     * revisions failed */
    int fewer = 0;
    for (int tries = 0;; tries++) {
        double tp = tg_now();
        tg_mesh m = {0};
        tg_prepare_report rep;
        tg_status st = tg_mesh_prepare(in, &po, &m, &rep, err);
        prep += tg_now() - tp;
        if (st) return st;
        if (rep.decimated_from)
            tg_say(opt->progress, opt->progress_ctx, "connect",
                   "decimated %d -> %d vertices (seeds %d)%s", rep.decimated_from, m.n_verts,
                   po.seeds,
                   rep.decimation_short
                       ? ": the decimation stops there, the surface's handles keep their vertices"
                       : "");
        int count = m.n_verts;
        if (tries == 0) fewer = !rep.decimated_from;
        double t_try = tg_now();
        st = design_cone(&m, opt, r, err);
        tg_mesh_free(&m);
        if (st) return st;
        double this_try = tg_now() - t_try;
        r->seconds_set_aside += set_aside;
        if (tries == 0 && r->revisions_failed) fewer = 1;
        r->prepare = rep;
        r->seeds_requested = opt->prepare.seeds;
        r->seeds_used = po.seeds;
        r->seed_tries = tries;
        r->seed_fallback_fewer = tries && fewer;
        r->seconds_prepare = prep;
        r->seconds_total = tg_now() - t0;
        snprintf(r->seed_fallback_why, sizeof r->seed_fallback_why, "%s", why);
        int next = fewer ? count * 3 / 4 : (po.seeds * 4 + 2) / 3;
        next += fewer ? -(next % 2) : next % 2;
        /* a decimation that stopped short reaches no other count (it would design the
         * same seeds again: CGAL's cheese.off, 254 vertices for 30, 40 or 53 asked) */
        if (!seeds_may_help(r, fewer) || opt->no_seed_fallback || groups || tries >= 2 ||
            rep.decimation_short ||
            (fewer ? next < TG_DESIGN_FALLBACK_MIN_SEEDS
                   : !rep.decimated_from || next >= rep.decimated_from))
            return TG_OK;
        char cur[sizeof why];
        snprintf(cur, sizeof cur, "%s with %d seeds (%.600s)",
                 r->sparse_graph                     ? "too few edges for a rigid structure"
                 : r->revisions_failed               ? "no strut choice that form-finds"
                 : r->connect.infeasible_stage == -1 ? "no ILP solution within its limits"
                                                     : "no admissible struts",
                 count, r->sparse_graph || r->revisions_failed ? r->why : r->connect.why);
        if (!why[0]) memcpy(why, cur, sizeof why);
        tg_say(opt->progress, opt->progress_ctx, "connect", "seed fallback: trying %d seeds: %s",
               next, cur);
        set_aside += this_try;
        tg_design_result_free(r);
        po.seeds = next;
    }
}

static const char *like_name(tg_likelihood l)
{
    return tg_likelihood_name(l);
}

const char *tg_design_prestress_advice(const tg_design_result *r)
{
    if (!r->checked || !isfinite(r->tension_ratio) || r->tension_ratio >= TG_TOL_LOW_TENSION)
        return NULL;
    if (!(r->tension_ratio > 0))
        return "no self-stress keeps every cable in tension: some stay slack once built, `fab` "
               "warns low_tension, and balancing cannot start from it; another --seed may give "
               "a design that can be balanced";
    if (r->balanced) return "under 1 %: `fab` warns low_tension";
    if (r->balance_skipped[0])
        return "under 1 %: slack once built, `fab` warns low_tension; balancing was not kept "
               "(above)";
    return "under 1 %: slack once built, `fab` warns low_tension; balancing (design without "
           "--no-balance, or `tensegrity balance`) raises it";
}

char *tg_design_meta_json(const tg_design_result *r, const tg_design_options *o)
{
    cJSON *m = cJSON_CreateObject();
    if (!m) return NULL;
    cJSON *p = cJSON_AddObjectToObject(m, "parameters");
    const tg_connect_options *co = &o->connect;
    cJSON_AddStringToObject(p, "input_kind", co->cloud ? "point cloud" : "mesh");
    cJSON_AddNumberToObject(p, "hops", co->hops);
    cJSON_AddNumberToObject(p, "max_edges_per_node", co->max_edges_per_node);
    cJSON_AddNumberToObject(p, "knn", co->knn);
    cJSON_AddStringToObject(p, "likelihood", like_name(co->likelihood));
    cJSON_AddNumberToObject(p, "cone_weight", co->cone_weight);
    cJSON_AddNumberToObject(p, "min_strut_distance", co->min_strut_distance);
    cJSON_AddStringToObject(p, "ilp_solver", tg_ilp_solver_name(co->solver));
    cJSON_AddNumberToObject(p, "ilp_time_limit", co->time_limit);
    cJSON_AddNumberToObject(p, "ilp_node_limit", co->node_limit);
    cJSON_AddNumberToObject(p, "connect_seed", (double)co->seed);
    cJSON_AddNumberToObject(p, "tolerance",
                            o->formfind.tolerance > 0 ? o->formfind.tolerance : 0.2);
    cJSON_AddNumberToObject(p, "step", o->formfind.step > 0 ? o->formfind.step : 0.002);
    cJSON_AddNumberToObject(p, "samples", o->formfind.samples > 0 ? o->formfind.samples : 4);
    cJSON_AddNumberToObject(p, "formfind_seed", (double)o->formfind.seed);
    cJSON_AddBoolToObject(p, "affine", !o->formfind.no_affine);
    cJSON_AddBoolToObject(p, "keep_objectives", o->formfind.keep_objectives);
    cJSON_AddStringToObject(p, "simplify_criterion",
                            o->no_simplify ? "none"
                                           : tg_simplify_criterion_name(o->simplify.criterion));
    if (o->simplify.criterion == TG_SIMPLIFY_STRESS)
        cJSON_AddNumberToObject(p, "simplify_min_tension_ratio",
                                tg_simplify_min_tension_ratio(&o->simplify));
    cJSON_AddNumberToObject(p, "simplify_seed", (double)o->simplify.seed);
    cJSON_AddBoolToObject(p, "simplify_batch", !o->simplify.no_batch);
    cJSON_AddBoolToObject(p, "simplify_stress", !o->simplify.no_stress);
    cJSON_AddBoolToObject(p, "simplify_dual", !o->simplify.no_dual);
    cJSON_AddNumberToObject(p, "simplify_max_tests", o->simplify.max_tests);
    cJSON_AddNumberToObject(p, "simplify_max_repairs", tg_simplify_max_repairs(&o->simplify));
    cJSON_AddNumberToObject(p, "simplify_time_limit", o->simplify.time_limit);
    cJSON_AddStringToObject(p, "revision_order",
                            o->revision_order == TG_REVISION_RANDOM ? "random" : "flex");
    cJSON_AddNumberToObject(p, "max_revisions", o->max_revisions > 0 ? o->max_revisions : 20);
    /* Sec. 5.4: the groups themselves are in meta.constrain */
    cJSON_AddBoolToObject(p, "balance", o->balance);
    cJSON_AddNumberToObject(p, "balance_budget",
                            o->balance_options.budget > 0 ? o->balance_options.budget
                                                          : TG_BALANCE_BUDGET);
    cJSON_AddNumberToObject(p, "balance_min_insertion", o->balance_options.min_insertion_deg);
    cJSON_AddBoolToObject(p, "keep_strut_distance", o->keep_strut_distance);
    cJSON_AddBoolToObject(p, "distance_fallback", !o->no_distance_fallback);
    cJSON_AddNumberToObject(p, "constraint_min_strut_distance", o->constraints.min_strut_distance);
    cJSON_AddNumberToObject(p, "planar_groups", o->constraints.planar.n_groups);
    cJSON_AddNumberToObject(p, "shape_groups", o->constraints.shape.n_groups);
    cJSON_AddBoolToObject(p, "forbidden_zone", o->constraints.forbidden != NULL);
    cJSON_AddNumberToObject(p, "constrain_tolerance",
                            o->constrain.tolerance > 0 ? o->constrain.tolerance
                                                       : TG_TOL_CONSTRAINT);
    cJSON_AddNumberToObject(p, "constrain_max_rounds",
                            o->constrain.max_rounds > 0 ? o->constrain.max_rounds
                                                        : TG_CONSTRAIN_ROUNDS);
    cJSON_AddNumberToObject(p, "seed", (double)o->seed);
    cJSON_AddNumberToObject(p, "seeds", o->prepare.seeds);
    if (!o->connect.cloud) {
        cJSON_AddBoolToObject(p, "repair", !o->prepare.no_repair);
        cJSON_AddBoolToObject(p, "seed_fallback", !o->no_seed_fallback);
    }
    cJSON_AddBoolToObject(p, "cone_fallback", !o->no_cone_fallback);
    cJSON_AddBoolToObject(p, "balance_fallback", !o->no_balance_fallback);
    cJSON_AddBoolToObject(m, "stable", r->stable);
    if (r->prepare.repaired) cJSON_AddBoolToObject(m, "repaired", 1);
    if (r->prepare.decimated_from)
        cJSON_AddNumberToObject(m, "decimated_from", r->prepare.decimated_from);
    if (r->seed_tries) {
        /* prepare.seeds = used reproduces the design without the fallback */
        cJSON *sf = cJSON_AddObjectToObject(m, "seed_fallback");
        cJSON_AddNumberToObject(sf, "requested", r->seeds_requested); /* 0: every vertex */
        cJSON_AddNumberToObject(sf, "used", r->seeds_used);
        cJSON_AddStringToObject(sf, "direction", r->seed_fallback_fewer ? "fewer" : "more");
        cJSON_AddStringToObject(sf, "why", r->seed_fallback_why);
    }
    if (r->cone_fallback) {
        /* connect.cone_weight = 0 reproduces the design without the fallback */
        cJSON *cf = cJSON_AddObjectToObject(m, "cone_fallback");
        cJSON_AddNumberToObject(cf, "cone_weight_tried", o->connect.cone_weight);
        cJSON_AddStringToObject(cf, "why", r->cone_fallback_why);
    }
    if (r->failed_stage) {
        cJSON_AddStringToObject(m, "failed_stage", r->failed_stage);
        cJSON_AddStringToObject(m, "why", r->why);
    }
    if (r->checked)
        cJSON_AddStringToObject(m, "stability_class", tg_stability_class_name(r->cls));
    else
        cJSON_AddNullToObject(m, "stability_class");
    tg_json_add_finite(m, "tension_ratio", r->tension_ratio);
    cJSON_AddNumberToObject(m, "seeds", r->seeds);
    cJSON_AddNumberToObject(m, "edges", r->edges_kept);
    cJSON_AddNumberToObject(m, "struts", r->struts);
    cJSON_AddNumberToObject(m, "cables_connect", r->cables_connect);
    cJSON_AddNumberToObject(m, "cables_final", r->cables_final);
    cJSON_AddNumberToObject(m, "ilp_gap", isfinite(r->ilp_gap) ? r->ilp_gap : -1);
    cJSON_AddNumberToObject(m, "formfind_iterations", r->formfind_iterations);
    cJSON_AddNumberToObject(m, "delta", r->delta);
    cJSON_AddNumberToObject(m, "Delta", r->Delta);
    cJSON_AddNumberToObject(m, "delta_final", r->delta_final);
    cJSON_AddNumberToObject(m, "Delta_final", r->Delta_final);
    if (r->closest_a >= 0) {
        cJSON *cs = cJSON_AddObjectToObject(m, "closest_struts");
        cJSON_AddNumberToObject(cs, "distance", r->closest_struts);
        cJSON_AddNumberToObject(cs, "of_diagonal",
                                r->closest_struts / tg_structure_diagonal(&r->structure));
        cJSON *ix = cJSON_AddArrayToObject(cs, "struts");
        cJSON_AddItemToArray(ix, cJSON_CreateNumber(r->closest_a));
        cJSON_AddItemToArray(ix, cJSON_CreateNumber(r->closest_b));
    }
    if (r->prebalanced) {
        cJSON *pb = cJSON_AddObjectToObject(m, "prebalance");
        cJSON_AddNumberToObject(pb, "ratio_before", r->pre_ratio_before);
        cJSON_AddNumberToObject(pb, "ratio_after", r->pre_ratio_after);
        cJSON_AddNumberToObject(pb, "Delta", r->pre_Delta);
    }
    if (r->balance_fallback) {
        cJSON *bf = cJSON_AddObjectToObject(m, "balance_fallback");
        cJSON_AddBoolToObject(bf, "kept", r->balance_fallback == 2);
        cJSON_AddNumberToObject(bf, "rigid_route_ratio", r->fallback_rigid_ratio);
        cJSON_AddBoolToObject(bf, "rigid_route_unbalanced", r->fallback_unbalanced);
        cJSON_AddNumberToObject(bf, "target", r->fallback_target);
        cJSON_AddNumberToObject(bf, "stress_route_ratio", r->fallback_ratio);
        cJSON_AddNumberToObject(bf, "min_tension_ratio", r->fallback_min_tension_ratio);
        cJSON_AddNumberToObject(bf, "seconds", r->seconds_balance_fallback);
        if (r->balance_fallback_why[0]) cJSON_AddStringToObject(bf, "why", r->balance_fallback_why);
    }
    cJSON_AddNumberToObject(m, "revisions", r->revisions);
    if (r->distance_fallback) /* connect ran without the distance; constrain enforced it */
        cJSON_AddNumberToObject(m, "fallback_strut_distance", r->fallback_distance);
    cJSON_AddNumberToObject(m, "revision_formfinds", r->revision_formfinds);
    if (r->density_cap_undone) cJSON_AddBoolToObject(m, "density_cap_undone", 1);
    cJSON *cs = cJSON_AddArrayToObject(m, "revision_cover_sizes");
    for (int k = 0; k < r->revisions && k < 64; k++)
        cJSON_AddItemToArray(cs, cJSON_CreateNumber(r->cover_sizes[k]));
    cJSON *sec = cJSON_AddObjectToObject(m, "seconds");
    cJSON_AddNumberToObject(sec, "prepare", r->seconds_prepare);
    cJSON_AddNumberToObject(sec, "connect", r->seconds_connect);
    cJSON_AddNumberToObject(sec, "formfind", r->seconds_formfind);
    cJSON_AddNumberToObject(sec, "revise", r->seconds_revise);
    cJSON_AddNumberToObject(sec, "constrain", r->seconds_constrain);
    cJSON_AddNumberToObject(sec, "balance", r->seconds_balance);
    cJSON_AddNumberToObject(sec, "simplify", r->seconds_simplify);
    cJSON_AddNumberToObject(sec, "check", r->seconds_check);
    cJSON_AddNumberToObject(sec, "set_aside", r->seconds_set_aside);
    cJSON_AddNumberToObject(sec, "total", r->seconds_total);
    char *t = tg_json_print(m);
    cJSON_Delete(m);
    return t;
}
