/* simplify.c: see simplify.h. Paper Sec. 5.5 (order, delayed check, single-cable test). */
#include "simplify.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stability.h"
#include "tg_json.h"
#include "tg_tol.h"
#include "util.h"

enum { UNTESTED, TENTATIVE, REMOVED, INDISPENSABLE, RETEST };

void tg_simplify_result_free(tg_simplify_result *r)
{
    if (!r) return;
    tg_structure_free(&r->shape);
    memset(r, 0, sizeof *r);
}

typedef struct ctx {
    const tg_structure *s;
    tg_flex_lp *f;
    int n3;
    double *g;
    double time_limit;
    int cold;
    uint64_t seed;
    int loose;            /* solves decided at TG_TOL_LP_FEAS_RETRY */
    double thr;           /* verdict threshold: TG_TOL_FLEX_MARGIN, TG_TOL_FLEX for the input */
    double *d;            /* 3n: the last solve's d, or NULL when not wanted */
    int plain_fallbacks;  /* fast tests decided by the plain test instead */
    int *row;             /* per cable: its member in the LP, -1 when left out; NULL: all */
    tg_structure lpshape; /* what the LP was built from after a compaction */
    tg_stress_lp *sp;     /* the stress certificate (stability.h), NULL once it cannot help */
    tg_stress_lp *dual;   /* the dual single-cable test (stability.h), NULL when off */
} ctx;

/* A stress LP is done with: its cost goes to *solves and *seconds, the object away. */
static void lp_drop(tg_stress_lp **sp, int *solves, double *seconds)
{
    if (!*sp) return;
    *solves += tg_stress_lp_solves(*sp);
    *seconds += tg_stress_lp_seconds(*sp);
    tg_stress_lp_free(*sp);
    *sp = NULL;
}

/* The stress certificate (or the dual test) is done with. */
static void stress_drop(ctx *c, tg_simplify_result *r)
{
    lp_drop(&c->sp, &r->stress_solves, &r->stress_seconds);
}
static void dual_drop(ctx *c, tg_simplify_result *r)
{
    lp_drop(&c->dual, &r->dual_solves, &r->dual_seconds);
}

/* The dual single-cable test of cable j (simplify.h): *redundant when certified; else
 * *kept when its Farkas certificate's flex (stability.h, tg_stress_lp_last_flex; into d,
 * which may be NULL) lengthens the cable by more than thr, *value then its elongation. */
static tg_status dual_single(tg_stress_lp *dual, const tg_structure *s, int j, double thr,
                             double time_limit, int *redundant, int *kept, double *value, double *d,
                             tg_simplify_result *r, tg_error *err)
{
    *kept = 0;
    r->dual_tests++;
    tg_status st =
        tg_stress_lp_test_cable(dual, s->n_struts + j, thr, time_limit, redundant, NULL, err);
    if (st) return st;
    r->dual_redundant += *redundant;
    double v = *redundant ? 0 : tg_stress_lp_last_flex(dual, d);
    if (v > thr) {
        *kept = 1;
        *value = v;
        r->dual_indispensable++;
    }
    return TG_OK;
}

/* One warm solve with the fallbacks of tg_flex_lp_maximise_retry (stability.h). */
static tg_status solve(ctx *c, double *value, tg_error *err)
{
    return tg_flex_lp_maximise_retry(c->f, c->g, c->time_limit, value, c->d, &c->cold, &c->loose,
                                     err);
}

/* Switch cable j's row off (on = 0) or on again (the dual test's LP is never compacted:
 * it keeps the input's numbering). */
static tg_status set_on(ctx *c, int j, int on, tg_error *err)
{
    int k = c->row ? c->row[j] : c->s->n_struts + j;
    if (k < 0) return tg_error_set(err, TG_ERR_INTERNAL, "simplify: cable %d is not in the LP", j);
    tg_status st = tg_flex_lp_set_member_active(c->f, k, on, err);
    if (!st && c->dual) st = tg_stress_lp_set_member_active(c->dual, c->s->n_struts + j, on, err);
    return st;
}

/* g = the elongation of cable `cable`: e.(d_a - d_b), e its unit direction (the same in
 * the LP's normalised coordinates, which only shift and scale). */
static void elongation(const tg_structure *s, int cable, double *g)
{
    memset(g, 0, sizeof(double) * 3 * (size_t)s->n_nodes);
    tg_pair p = s->cables[cable];
    double e[3], nn = 0;
    for (int x = 0; x < 3; x++) {
        e[x] = s->nodes[3 * p.a + x] - s->nodes[3 * p.b + x];
        nn += e[x] * e[x];
    }
    nn = sqrt(nn);
    for (int x = 0; x < 3; x++) {
        g[3 * p.a + x] = e[x] / nn;
        g[3 * p.b + x] = -e[x] / nn;
    }
}

/* Sec. 5.2: rigid iff max g.d and max -g.d are both <= the threshold (c->thr). */
static double threshold(const ctx *c)
{
    return c->thr > 0 ? c->thr : TG_TOL_FLEX_MARGIN;
}

static tg_status pair_test(ctx *c, int *rigid, double *value, tg_error *err)
{
    tg_random_objective(&c->seed, c->n3, c->g);
    double v1, v2 = -INFINITY;
    tg_status st = solve(c, &v1, err);
    if (st) return st;
    if (!(v1 > threshold(c))) {
        for (int k = 0; k < c->n3; k++)
            c->g[k] = -c->g[k];
        if ((st = solve(c, &v2, err))) return st;
    }
    *value = fmax(v1, v2);
    *rigid = !(*value > threshold(c));
    return TG_OK;
}

/* The fast test. When the structure without the cable is rigid, the LP's feasible set is
 * the single point d = 0, and GLPK (warm or cold) occasionally reports it infeasible; the
 * two LPs of the plain test, with random objectives, then decide instead (the same
 * question: any flex of the structure without the cable lengthens it). */
static tg_status single_test(ctx *c, int cable, int *redundant, double *value, tg_error *err)
{
    elongation(c->s, cable, c->g);
    tg_status st = solve(c, value, err);
    if (st == TG_ERR_SOLVER) {
        c->plain_fallbacks++;
        return pair_test(c, redundant, value, err);
    }
    if (!st) *redundant = !(*value > threshold(c));
    return st;
}

tg_status tg_cable_redundant(const tg_structure *s, int cable, tg_redundancy_test how,
                             uint64_t seed, int *redundant, double *value, tg_error *err)
{
    if (cable < 0 || cable >= s->n_cables)
        return tg_error_set(err, TG_ERR_INVALID, "cable %d out of range (0..%d)", cable,
                            s->n_cables - 1);
    ctx c = {0};
    if (how == TG_REDUNDANT_DUAL) { /* its own LP: no first-order LP needed */
        tg_stress_lp *sp = NULL;
        tg_status st = tg_stress_lp_new_redundancy(&sp, s, err);
        if (!st)
            st = tg_stress_lp_test_cable(sp, s->n_struts + cable, threshold(&c), 0, redundant,
                                         value, err);
        tg_stress_lp_free(sp);
        return st;
    }
    c.s = s;
    c.n3 = 3 * s->n_nodes;
    c.seed = seed;
    c.g = malloc(sizeof(double) * (size_t)c.n3);
    if (!c.g) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_status st = tg_flex_lp_new(&c.f, s, err);
    if (!st) tg_flex_lp_set_certify(c.f, threshold(&c));
    if (!st) st = tg_flex_lp_set_member_active(c.f, s->n_struts + cable, 0, err);
    if (!st) {
        if (how == TG_REDUNDANT_FAST) {
            st = single_test(&c, cable, redundant, value, err);
        } else {
            int rigid = 0;
            st = pair_test(&c, &rigid, value, err);
            *redundant = rigid;
        }
    }
    tg_flex_lp_free(c.f);
    free(c.g);
    return st;
}

/* No certified answer for the objective drawn from `seed`: the structure is at best barely
 * rigid. The same objective (and its negative) on the LP with TG_TOL_NEAR_FLEX_SLACK
 * (stability.h, tg_flex_lp_set_slack) gives a near-flex in c->d when one moves beyond the
 * feasibility noise: *rigid = 0 then, so the verification puts back the removed cable it
 * lengthens most. */
static tg_status near_flex(ctx *c, uint64_t seed, int *rigid, double *value, tg_simplify_result *r,
                           tg_error *err)
{
    tg_status st = tg_flex_lp_set_slack(c->f, TG_TOL_NEAR_FLEX_SLACK, err);
    if (st) return st;
    tg_flex_lp_set_certify(c->f, -INFINITY);
    double *keep = c->d, *d = malloc(sizeof(double) * (size_t)c->n3);
    if (!d) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_random_objective(&seed, c->n3, c->g);
    double best = -INFINITY;
    for (int sg = 0; sg < 2; sg++) {
        double v;
        c->d = d;
        st = solve(c, &v, err);
        c->d = keep;
        if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) {
            st = TG_OK;
        } else if (st) {
            break;
        } else if (v > best) {
            best = v;
            memcpy(keep, d, sizeof(double) * (size_t)c->n3);
        }
        for (int k = 0; k < c->n3; k++)
            c->g[k] = -c->g[k];
    }
    free(d);
    if (!st && best > TG_TOL_REV_STRAIN) {
        *rigid = 0;
        *value = best;
        r->near_flexes++;
    }
    return st;
}

/* Sec. 5.2 on the LP f (already built, its interrupt set) with the fallbacks of solve()
 * (tg_stability_check has none); at TG_TOL_FLEX_MARGIN (the final verification) an
 * objective no solver answers is *rigid = -1, or a near-flex's 0 when flex is wanted. */
static tg_status lp_rigid(tg_flex_lp *f, const tg_structure *s, uint64_t *seed, double time_limit,
                          double thr, int *rigid, double *value, double *flex,
                          tg_simplify_result *r, tg_error *err)
{
    ctx c = {0};
    c.s = s;
    c.f = f;
    c.thr = thr;
    c.d = flex;
    c.n3 = 3 * s->n_nodes;
    c.seed = *seed;
    c.time_limit = time_limit;
    c.g = malloc(sizeof(double) * (size_t)c.n3);
    if (!c.g) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_flex_lp_set_certify(f, threshold(&c));
    tg_status st = pair_test(&c, rigid, value, err);
    if (thr == TG_TOL_FLEX_MARGIN && (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER)) {
        st = TG_OK;
        *rigid = -1; /* no answer: verify() draws another objective */
        *value = NAN;
        if (flex) {
            st = near_flex(&c, *seed, rigid, value, r, err);
            /* near_flex let every member stretch: a kept LP is tested again without it */
            if (!st) st = tg_flex_lp_set_slack(f, 0, err);
            tg_flex_lp_set_certify(f, threshold(&c));
        }
    }
    r->cold_fallbacks += c.cold;
    r->loose_solves += c.loose;
    *seed = c.seed;
    free(c.g);
    return st;
}

/* lp_rigid on a fresh LP. */
static tg_status fresh_rigid(const tg_structure *s, tg_interrupt_flag *intr, uint64_t *seed,
                             double time_limit, double thr, int *rigid, double *value, double *flex,
                             tg_simplify_result *r, tg_error *err)
{
    tg_flex_lp *f = NULL;
    tg_status st = tg_flex_lp_new(&f, s, err);
    if (st) return st;
    /* polled by every solve: without it a stalled fallback ignored SIGTERM */
    tg_flex_lp_set_interrupt(f, intr);
    /* in the final verification an LP no solver answers counts as "not verified" (the
     * removals are then undone): measured on a 56-seed arch, where GLPK and Clp both
     * called a prefix's LP infeasible and the exact solve ran out of its 60 s */
    if (thr == TG_TOL_FLEX_MARGIN) {
        tg_flex_lp_set_exact_fallback(f, 0);
        /* and another objective is drawn (verify) sooner than cold GLPK would answer */
        tg_flex_lp_set_short_chain(f, 1);
    }
    st = lp_rigid(f, s, seed, time_limit, thr, rigid, value, flex, r, err);
    r->lp_solves += tg_flex_lp_solves(f);
    r->lp_seconds += tg_flex_lp_seconds(f);
    tg_flex_lp_free(f);
    return st;
}

/* s without the cables whose state is REMOVED (nodes, struts, meta copied). */
static tg_status build_shape(const tg_structure *s, const char *state, tg_structure *out,
                             tg_error *err)
{
    int kept = 0;
    for (int j = 0; j < s->n_cables; j++)
        kept += state[j] != REMOVED;
    tg_structure t = {0};
    tg_status st = tg_structure_alloc(&t, s->n_nodes, s->n_struts, kept, err);
    if (st) return st;
    memcpy(t.nodes, s->nodes, sizeof(double) * 3 * (size_t)s->n_nodes);
    memcpy(t.struts, s->struts, sizeof(tg_pair) * (size_t)s->n_struts);
    for (int j = 0, w = 0; j < s->n_cables; j++)
        if (state[j] != REMOVED) t.cables[w++] = s->cables[j];
    memcpy(t.units, s->units, sizeof t.units);
    if (s->meta && !(t.meta = strdup(s->meta))) {
        tg_structure_free(&t);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    tg_structure_free(out);
    *out = t;
    return TG_OK;
}

/* The paper's order: most surviving adjacent cables, then longer, then lower index.
 * need_degree: skip cables whose removal would leave a node with fewer than
 * TG_MIN_NODE_DEGREE members. */
static int pick(const tg_structure *s, const char *state, int want, const int *ncab, const int *deg,
                const double *len, int need_degree)
{
    int best = -1, bs = 0;
    for (int j = 0; j < s->n_cables; j++) {
        if (state[j] != want) continue;
        int a = s->cables[j].a, b = s->cables[j].b;
        if (need_degree && (deg[a] <= TG_MIN_NODE_DEGREE || deg[b] <= TG_MIN_NODE_DEGREE)) continue;
        int score = ncab[a] + ncab[b] - 2;
        if (best < 0 || score > bs || (score == bs && len[j] > len[best])) {
            best = j;
            bs = score;
        }
    }
    return best;
}

static void drop(const tg_structure *s, int j, int *ncab, int *deg, int dir)
{
    int a = s->cables[j].a, b = s->cables[j].b;
    ncab[a] += dir;
    ncab[b] += dir;
    deg[a] += dir;
    deg[b] += dir;
}

/* The removal pass's progress (simplify.h): the verdicts so far from state, the cables not
 * yet tested, the batch size k of the test just done; verifying: the final verification
 * starts. */
static void report(const tg_simplify_options *o, const char *state, int nc, int fixed_kept,
                   int untested, int batch, int lp_solves, int verifying)
{
    if (!o->progress) return;
    tg_simplify_progress p = {0};
    for (int j = 0; j < nc; j++) {
        p.removed += state[j] == REMOVED;
        p.indispensable += state[j] == INDISPENSABLE;
    }
    p.untested = untested;
    p.indispensable -= fixed_kept; /* never tested: not a verdict */
    p.tested = p.removed + p.indispensable;
    p.batch = batch;
    p.lp_solves = lp_solves;
    p.verifying = verifying;
    o->progress(o->progress_ctx, &p);
}

/* Progress of the verification: its repairs, then the re-test (retest_total > 0). */
static void report_verify(const tg_simplify_options *o, const tg_simplify_result *r, int removed,
                          int done, int total, int removed_here)
{
    if (!o->progress) return;
    tg_simplify_progress p = {0};
    p.removed = removed;
    p.verifying = 1;
    p.repaired = r->repaired;
    p.bisected = r->bisected;
    p.retest_done = done;
    p.retest_total = total;
    p.retest_removed = removed_here;
    p.lp_solves = r->lp_solves;
    o->progress(o->progress_ctx, &p);
}

static int stop(const tg_simplify_options *o)
{
    return o->interrupt && *o->interrupt;
}

/* The removal budget of tg_simplify_options: notes in r which limit fired. */
static int budget_spent(const tg_simplify_options *o, tg_simplify_result *r, double t0)
{
    /* the re-test after repairs counts as tests (0 during the removal pass) */
    if (o->max_tests > 0 && r->tests + r->retests >= o->max_tests)
        r->stopped = TG_SIMPLIFY_MAX_TESTS;
    else if (o->time_limit > 0 && tg_now() - t0 >= o->time_limit)
        r->stopped = TG_SIMPLIFY_TIME_LIMIT;
    return r->stopped != TG_SIMPLIFY_DONE;
}

/* Where the final verification stands: the objectives that passed stay passed while the
 * repairs put cables back (each adds a constraint, so no LP maximum can grow), so after a
 * repair the verification goes on from the objective that found the flex instead of
 * starting over (84 seeds: ten repairs had cost 50 s of fresh LPs). */
typedef struct verifier {
    uint64_t seed;  /* the stream position of the next random objective */
    int check_done; /* the check's objective passed (or no solver answered it) */
    int answers;    /* random objectives that passed */
    int tries;      /* random objectives drawn, answered or not */
    /* keep: one LP for the repairs, built on the input with the removed cables' rows free
     * (f, on: per cable, whether its row is on). A repair turns one row on again and the
     * objective that found the flex is re-solved from that LP's basis, where a fresh LP
     * started cold (84 seeds: 32 repairs, 27 s of the stage's 69). Without keep (until the
     * first repair, and the bisection's prefixes) every objective gets a fresh LP. */
    int keep;
    tg_flex_lp *f;
    char *on;
} verifier;

static void verifier_free(verifier *v, tg_simplify_result *r)
{
    if (v->f) {
        r->lp_solves += tg_flex_lp_solves(v->f);
        r->lp_seconds += tg_flex_lp_seconds(v->f);
        tg_flex_lp_free(v->f);
    }
    free(v->on);
    v->f = NULL;
    v->on = NULL;
}

/* The verifier's kept LP (verifier.keep), built on first use, its rows brought to
 * `state`. */
static tg_status kept_sync(verifier *v, const tg_structure *s, const char *state,
                           tg_interrupt_flag *intr, tg_error *err)
{
    tg_status st = TG_OK;
    int nc = s->n_cables;
    if (!v->f) {
        v->on = malloc((size_t)nc + 1);
        if (!v->on) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        memset(v->on, 1, (size_t)nc + 1);
        if ((st = tg_flex_lp_new(&v->f, s, err))) return st;
        tg_flex_lp_set_interrupt(v->f, intr);
        tg_flex_lp_set_exact_fallback(v->f, 0);
        tg_flex_lp_set_short_chain(v->f, 1);
    }
    for (int j = 0; j < nc && !st; j++) {
        char want = state[j] != REMOVED;
        if (v->on[j] == want) continue;
        st = tg_flex_lp_set_member_active(v->f, s->n_struts + j, want, err);
        v->on[j] = want;
    }
    return st;
}

/* fresh_rigid's test on the verifier's kept LP. */
static tg_status kept_rigid(verifier *v, const tg_structure *s, const char *state,
                            tg_interrupt_flag *intr, uint64_t *seed, double time_limit, int *rigid,
                            double *value, double *flex, tg_simplify_result *r, tg_error *err)
{
    tg_status st = kept_sync(v, s, state, intr, err);
    if (st) return st;
    return lp_rigid(v->f, s, seed, time_limit, TG_TOL_FLEX_MARGIN, rigid, value, flex, r, err);
}

/* The final verification of simplify.h on s without the REMOVED cables: the pair test on
 * a fresh LP for TG_SIMPLIFY_VERIFY_OBJECTIVES objectives, all rigid, going on from *v.
 * When one finds a flex, *have_flex is set, flex (3n, normalised coordinates) holds it and
 * *v points at that objective again. */
static tg_status verify(const tg_structure *s, const char *state, const tg_simplify_options *o,
                        verifier *v, double time_limit, int *good, double *value, double *flex,
                        int *have_flex, tg_simplify_result *r, tg_structure *tmp, tg_error *err)
{
    tg_interrupt_flag *intr = o->interrupt;
    *have_flex = 0;
    *good = 0;
    tg_structure_free(tmp);
    tg_status st = build_shape(s, state, tmp, err);
    if (st) return st;
    int rigid = 1;
    if (o->verify_check_seed && !v->check_done) {
        /* the check's objective: its seed, not the run's stream (an unanswered one is left
         * to the check itself, which then draws the next) */
        uint64_t cs = o->check_seed;
        st = v->keep ? kept_rigid(v, s, state, intr, &cs, time_limit, &rigid, value, flex, r, err)
                     : fresh_rigid(tmp, intr, &cs, time_limit, TG_TOL_FLEX_MARGIN, &rigid, value,
                                   flex, r, err);
        if (st) return st;
        if (rigid == 0) {
            *have_flex = 1;
            return TG_OK;
        }
        v->check_done = 1;
    }
    /* TG_SIMPLIFY_VERIFY_OBJECTIVES answers, all rigid; an objective no solver answers is
     * replaced by another, up to three times as many in all */
    while (v->answers < TG_SIMPLIFY_VERIFY_OBJECTIVES &&
           v->tries < 3 * TG_SIMPLIFY_VERIFY_OBJECTIVES) {
        if (stop(o)) return tg_error_set(err, TG_ERR_INTERRUPTED, "simplification interrupted");
        uint64_t at = v->seed;
        st = v->keep
                 ? kept_rigid(v, s, state, intr, &v->seed, time_limit, &rigid, value, flex, r, err)
                 : fresh_rigid(tmp, intr, &v->seed, time_limit, TG_TOL_FLEX_MARGIN, &rigid, value,
                               flex, r, err);
        if (st) return st;
        if (rigid == 0) {
            v->seed = at;
            *have_flex = 1;
            return TG_OK;
        }
        v->tries++;
        v->answers += rigid > 0;
    }
    *good = v->answers == TG_SIMPLIFY_VERIFY_OBJECTIVES;
    return TG_OK;
}

static tg_status verify_again(const tg_structure *s, const char *state,
                              const tg_simplify_options *o, verifier *v, double time_limit,
                              int *good, tg_simplify_result *r, tg_structure *tmp, tg_error *err);
static tg_status longest_prefix(const tg_structure *s, char *state, const int *list, int n, int lo,
                                int hi, char undo, const tg_simplify_options *o, verifier *v,
                                double time_limit, int *keep, tg_simplify_result *r,
                                tg_structure *tmp, tg_error *err);

/* Pass over the objective verify() stopped at (the check's, or the random one v->seed
 * points at again: one draw of n3 numbers, as lp_rigid's pair test makes), counted as a
 * try without an answer; g is scratch of n3 entries. */
static void verifier_skip(verifier *v, const tg_simplify_options *o, int n3, double *g)
{
    if (o->verify_check_seed && !v->check_done) {
        v->check_done = 1;
    } else {
        tg_random_objective(&v->seed, n3, g);
        v->tries++;
    }
}

/* After the final verification's repairs (simplify.h): a repair puts back the removed
 * cable the flex lengthens most, which can undo what a verdict assumed. A cable found
 * indispensable at some point by the flex d of the structure without it stays so while
 * d moves no cable that is back the wrong way (every other cable then was there when d
 * was found, or was removed since), and one kept by the degree rule while one of its
 * nodes has at most 4 members; every other kept cable (put back, kept by the degree rule,
 * undecided, or whose d lengthens a cable that is back) is tried again, in the paper's
 * order: kept when the fast single-cable test finds a flex without it (one solve on the
 * kept LP) or the pair test of the verification's next objective does, else removed; the
 * removals then face the whole verification, and only the longest prefix of them that
 * passes it stays (bisection).
 * Measured: the cube of test_simplify kept 18 cables, 3 (then 1) of them redundant. */
static tg_status retest(const tg_structure *s, char *state, const int *order, int nrem,
                        double *const *wd, const tg_simplify_options *o, verifier *v,
                        double time_limit, int *ncab, int *deg, const double *len, double t0,
                        int *put_back, tg_simplify_result *r, tg_structure *tmp, tg_error *err)
{
    int nc = s->n_cables, n = s->n_nodes;
    char *back = calloc((size_t)nc + 1, 1);
    double *g = malloc(sizeof(double) * 3 * (size_t)n);
    int *rem = malloc(sizeof(int) * ((size_t)nc + 1)), nr = 0; /* removed here, in order */
    if (!back || !g || !rem) {
        free(back);
        free(g);
        free(rem);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    for (int q = 0; q < nrem; q++)
        back[order[q]] = state[order[q]] == INDISPENSABLE;
    memset(ncab, 0, sizeof(int) * (size_t)n);
    memset(deg, 0, sizeof(int) * (size_t)n);
    for (int k = 0; k < s->n_struts; k++) {
        deg[s->struts[k].a]++;
        deg[s->struts[k].b]++;
    }
    for (int j = 0; j < nc; j++)
        if (state[j] != REMOVED) drop(s, j, ncab, deg, +1);
    for (int j = 0; j < nc; j++) {
        if (state[j] != INDISPENSABLE || (o->keep && o->keep[j])) continue;
        int again = back[j] || !wd[j];
        for (int p = 0; p < nc && !again; p++)
            again = back[p] && tg_cable_strain(s, p, wd[j]) > TG_TOL_LP_FEAS;
        if (again) state[j] = RETEST;
    }
    int total = 0, done = 0, removed = 0;
    for (int j = 0; j < nc; j++) {
        total += state[j] == RETEST;
        removed += state[j] == REMOVED;
    }
    tg_stress_lp *dual = NULL;
    tg_status st = TG_OK;
    if (!o->no_dual) {
        st = tg_stress_lp_new_redundancy(&dual, s, err);
        for (int j = 0; j < nc && !st; j++)
            if (state[j] == REMOVED)
                st = tg_stress_lp_set_member_active(dual, s->n_struts + j, 0, err);
        if (dual) tg_stress_lp_set_interrupt(dual, o->interrupt);
    }
    for (; !st;) {
        /* the degree rule: a cable at a node with 4 members stays (pick skips it) */
        int j = pick(s, state, RETEST, ncab, deg, len, 1);
        if (j < 0) break;
        /* the budget bounds the re-tests too (they count as tests); the cables not tried
         * again are kept, which never costs stability */
        if (budget_spent(o, r, t0)) break;
        state[j] = REMOVED;
        r->retests++;
        report_verify(o, r, removed, done++, total, nr);
        /* the dual test first (simplify.h): certified "redundant" in a few pivots, or, when
         * no self-stress frees the cable, its Farkas certificate as a flex that keeps it
         * (stability.h); then the fast single-cable test on the kept LP (a flex keeps the
         * cable in one solve), then the pair test of the verification's next objective */
        int ok = 0, cold = 0, loose = 0, kept = 0;
        double value = 0;
        if (dual)
            st = dual_single(dual, s, j, TG_TOL_FLEX_MARGIN, time_limit, &ok, &kept, &value, NULL,
                             r, err);
        if (!st && !ok && !kept && !(st = kept_sync(v, s, state, o->interrupt, err))) {
            elongation(s, j, g);
            tg_flex_lp_set_certify(v->f, TG_TOL_FLEX_MARGIN);
            st = tg_flex_lp_maximise_retry(v->f, g, time_limit, &value, NULL, &cold, &loose, err);
            r->cold_fallbacks += cold;
            r->loose_solves += loose;
            if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) st = TG_OK, value = 0;
            kept = value > TG_TOL_FLEX_MARGIN;
        }
        if (!st && !ok && !kept) {
            int rigid = 0;
            st = lp_rigid(v->f, s, &v->seed, time_limit, TG_TOL_FLEX_MARGIN, &rigid, &value, NULL,
                          r, err);
            ok = rigid > 0;
        }
        if (!st && ok) {
            drop(s, j, ncab, deg, -1);
            rem[nr++] = j;
            if (dual) st = tg_stress_lp_set_member_active(dual, s->n_struts + j, 0, err);
        } else {
            state[j] = INDISPENSABLE;
        }
        if (st) break;
    }
    if (dual) {
        r->dual_solves += tg_stress_lp_solves(dual);
        r->dual_seconds += tg_stress_lp_seconds(dual);
        tg_stress_lp_free(dual);
    }
    /* The removals face the whole verification together; when it fails, the longest prefix
     * of them that passes it stays (bisection; none at worst: the state before, verified). */
    int keep_n = nr;
    if (!st && nr > 0) {
        int good = 0;
        st = verify_again(s, state, o, v, time_limit, &good, r, tmp, err);
        /* prefix 0 passes: the state before, verified */
        if (!st && !good)
            st = longest_prefix(s, state, rem, nr, 0, nr, INDISPENSABLE, o, v, time_limit, &keep_n,
                                r, tmp, err);
    }
    for (int q = 0; q < nr; q++) {
        state[rem[q]] = q < keep_n ? REMOVED : INDISPENSABLE;
        if (q < keep_n) {
            r->retest_removed++;
            if (put_back) *put_back -= back[rem[q]];
        }
    }
    for (int j = 0; j < nc; j++)
        if (state[j] == RETEST) state[j] = INDISPENSABLE;
    free(back);
    free(g);
    free(rem);
    return st;
}

/* The verification from its first objective again (the check's, then random ones drawn on
 * from v's stream: new ones each time), on v's kept LP when v->keep. */
static tg_status verify_again(const tg_structure *s, const char *state,
                              const tg_simplify_options *o, verifier *v, double time_limit,
                              int *good, tg_simplify_result *r, tg_structure *tmp, tg_error *err)
{
    int hf = 0;
    double value = 0;
    v->answers = v->tries = v->check_done = 0;
    return verify(s, state, o, v, time_limit, good, &value, NULL, &hf, r, tmp, err);
}

/* The longest prefix of the removals list[0..n) that passes the verification, by
 * bisection between prefix lo (passes) and prefix hi (fails): *keep gets its length, and
 * during the search the cables after a prefix are in state `undo`. */
static tg_status longest_prefix(const tg_structure *s, char *state, const int *list, int n, int lo,
                                int hi, char undo, const tg_simplify_options *o, verifier *v,
                                double time_limit, int *keep, tg_simplify_result *r,
                                tg_structure *tmp, tg_error *err)
{
    tg_status st = TG_OK;
    while (!st && hi - lo > 1) {
        int mid = lo + (hi - lo) / 2, good = 0;
        for (int q = 0; q < n; q++)
            state[list[q]] = q < mid ? REMOVED : undo;
        st = verify_again(s, state, o, v, time_limit, &good, r, tmp, err);
        if (!st && good)
            lo = mid;
        else
            hi = mid;
    }
    *keep = lo;
    return st;
}

/* Flex witnesses: every flex d a failed batch test found. d moves no strut and no cable
 * left in the LP the wrong way (up to the LP's tolerance), so while the cables it lengthens
 * are all still there, at least one of them must stay; once all but one are gone, d is a
 * flex of the structure without that last one that lengthens it, so that cable is
 * indispensable, now and after any later removal (fewer cables, d is still a flex): the
 * single-cable test would say so too (its LP maximum is at least d's elongation). A
 * witness is kept as the cables it lengthens beyond TG_TOL_LP_FEAS (a cable at the
 * tolerance counts as lengthened, which only ever withholds an inference) and their
 * elongations; it is dropped once one of them is found indispensable (that cable stays,
 * so d can never single out another). */
typedef struct witness {
    int n;      /* cables listed (still in the structure) */
    int *cab;   /* the cables d lengthens */
    double *el; /* their elongations */
} witness;

typedef struct witnesses {
    witness *w;
    int n, cap;
} witnesses;

static void witnesses_free(witnesses *p)
{
    for (int i = 0; i < p->n; i++) {
        free(p->w[i].cab);
        free(p->w[i].el);
    }
    free(p->w);
    memset(p, 0, sizeof *p);
}

/* Record flex d (normalised coordinates) that a failed batch test found, once the batch is
 * back (state UNTESTED), unless a cable found indispensable blocks it already. */
static tg_status witness_add(witnesses *p, const tg_structure *s, const char *state,
                             const double *d, tg_error *err)
{
    int n = 0;
    for (int j = 0; j < s->n_cables; j++) {
        if (state[j] == REMOVED || !(tg_cable_strain(s, j, d) > TG_TOL_LP_FEAS)) continue;
        if (state[j] == INDISPENSABLE) return TG_OK;
        n++;
    }
    if (n == 0) return TG_OK; /* the LP's answer was not a flex after all: nothing to learn */
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 64;
        witness *w = realloc(p->w, sizeof(witness) * (size_t)cap);
        if (!w) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        p->w = w;
        p->cap = cap;
    }
    witness *w = &p->w[p->n];
    w->cab = malloc(sizeof(int) * (size_t)n);
    w->el = malloc(sizeof(double) * (size_t)n);
    if (!w->cab || !w->el) {
        free(w->cab);
        free(w->el);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    w->n = 0;
    for (int j = 0; j < s->n_cables; j++) {
        double el;
        if (state[j] == REMOVED || !((el = tg_cable_strain(s, j, d)) > TG_TOL_LP_FEAS)) continue;
        w->cab[w->n] = j;
        w->el[w->n++] = el;
    }
    p->n++;
    return TG_OK;
}

/* Bring the witnesses up to date with state (cables removed or found indispensable since)
 * and mark the untested cables they single out INDISPENSABLE (elongation above thr, as
 * the single-cable test's verdict); returns how many. */
static int witness_infer(witnesses *p, char *state, double thr)
{
    int found = 0;
    for (int changed = 1; changed;) {
        changed = 0;
        for (int i = 0; i < p->n; i++) {
            witness *w = &p->w[i];
            int blocked = 0, k = 0;
            for (int q = 0; q < w->n; q++) {
                if (state[w->cab[q]] == REMOVED) continue;
                blocked |= state[w->cab[q]] == INDISPENSABLE;
                w->cab[k] = w->cab[q];
                w->el[k++] = w->el[q];
            }
            w->n = k;
            if (!blocked && k == 1 && state[w->cab[0]] == UNTESTED && w->el[0] > thr) {
                state[w->cab[0]] = INDISPENSABLE;
                found++;
                blocked = 1;
                changed = 1;
            }
            if (blocked || k == 0) {
                free(w->cab);
                free(w->el);
                p->w[i--] = p->w[--p->n];
            }
        }
    }
    return found;
}

tg_status tg_simplify(const tg_structure *s, const tg_simplify_options *opt_in,
                      tg_simplify_result *r, tg_error *err)
{
    memset(r, 0, sizeof *r);
    tg_simplify_options o = {0};
    if (opt_in) o = *opt_in;
    if (o.lp_time_limit < 0)
        return tg_error_set(err, TG_ERR_INVALID, "simplify: LP time limit must be >= 0");
    int by_stress = o.criterion == TG_SIMPLIFY_STRESS;
    if (o.min_tension_ratio != 0 &&
        !(o.min_tension_ratio >= TG_TOL_STRESS_CERT && o.min_tension_ratio <= 1))
        return tg_error_set(err, TG_ERR_INVALID,
                            "simplify: the minimal tension ratio must be in [%g, 1] (got %g)",
                            TG_TOL_STRESS_CERT, o.min_tension_ratio);
    double t0 = tg_now();
    int n = s->n_nodes, nc = s->n_cables;
    r->cables_before = nc;
    ctx c = {0};
    c.s = s;
    c.n3 = 3 * n;
    c.seed = o.seed;
    c.time_limit = o.lp_time_limit > 0 ? o.lp_time_limit : 5.0;
    char *state = calloc((size_t)nc + 1, 1);
    char *ptested = calloc((size_t)nc + 1, 1);
    int *ncab = calloc((size_t)n + 1, sizeof(int));
    int *deg = calloc((size_t)n + 1, sizeof(int));
    double *len = malloc(sizeof(double) * ((size_t)nc + 1));
    int *batch = malloc(sizeof(int) * ((size_t)nc + 1));
    int *order = malloc(sizeof(int) * ((size_t)nc + 1)); /* cables in the order removed */
    int nrem = 0;
    c.g = malloc(sizeof(double) * (size_t)c.n3);
    tg_stability chk = {0};
    tg_structure tmp = {0};
    witnesses wit = {0};
    double *flexd = malloc(sizeof(double) * (size_t)c.n3);
    /* the flex that made each single-cable verdict "indispensable" (retest) */
    double *sd = malloc(sizeof(double) * (size_t)c.n3);
    double **wd = calloc((size_t)nc + 1, sizeof(double *));
    tg_status st = TG_OK;
    if (!state || !ptested || !ncab || !deg || !len || !batch || !order || !c.g || !flexd || !sd ||
        !wd) {
        st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < tg_structure_n_members(s); k++) {
        tg_pair p = tg_structure_member(s, k);
        deg[p.a]++;
        deg[p.b]++;
        if (k >= s->n_struts) {
            ncab[p.a]++;
            ncab[p.b]++;
        }
    }
    for (int j = 0; j < nc; j++) {
        double d2 = 0;
        for (int x = 0; x < 3; x++) {
            double d = s->nodes[3 * s->cables[j].a + x] - s->nodes[3 * s->cables[j].b + x];
            d2 += d * d;
        }
        len[j] = sqrt(d2);
    }
    int n_fixed = 0;
    for (int j = 0; o.keep && j < nc; j++)
        if (o.keep[j]) {
            state[j] = INDISPENSABLE;
            ptested[j] = 1; /* nor tried by the prestress pass */
            n_fixed++;
        }
    r->fixed_kept = n_fixed;
    /* Is the input stable by the criterion? */
    tg_stability_options so = {0};
    so.interrupt = o.interrupt;
    int input_rigid = 0;
    double value = 0;
    if ((st = fresh_rigid(s, o.interrupt, &c.seed, c.time_limit, TG_TOL_FLEX, &input_rigid, &value,
                          NULL, r, err)))
        goto done;
    if (!input_rigid && o.criterion == TG_SIMPLIFY_PRESTRESS) {
        so.seed = c.seed;
        if ((st = tg_stability_check(s, &so, &chk, err))) goto done;
        r->lp_solves += chk.lp_solves;
        r->lp_seconds += chk.lp_seconds;
    }
    if (!input_rigid && !(o.criterion == TG_SIMPLIFY_PRESTRESS && chk.prestress_stable)) {
        st = tg_error_set(err, TG_ERR_INVALID,
                          "simplify: the input is not %s (first-order LP value %.3g > %g); "
                          "simplification keeps stability but cannot create it (run formfind "
                          "first)",
                          o.criterion != TG_SIMPLIFY_PRESTRESS
                              ? "first-order rigid"
                              : "first-order rigid nor prestress stable",
                          value, TG_TOL_FLEX);
        goto done;
    }
    tg_stability_free(&chk);

    /* ---- the rigid pass (Sec. 5.5) ---- */
    if (input_rigid) {
        if ((st = tg_flex_lp_new(&c.f, s, err))) goto done;
        tg_flex_lp_set_interrupt(c.f, o.interrupt);
        /* an undecided test keeps its cables: the minutes of exact arithmetic buy nothing */
        tg_flex_lp_set_exact_fallback(c.f, 0);
        tg_flex_lp_set_certify(c.f, threshold(&c));
        tg_flex_lp_set_short_chain(c.f, 1);
        if (!o.no_stress || by_stress) {
            int proper = 0;
            if ((st = tg_stress_lp_new(&c.sp, s, err))) goto done;
            /* criterion rigid: the input must be certified with room (tg_tol.h), its
             * removals then at the certificate's own bound */
            tg_stress_lp_set_min_ratio(c.sp,
                                       by_stress ? o.min_tension_ratio : TG_TOL_STRESS_CERT_INPUT);
            if ((st = tg_stress_lp_certify(c.sp, c.time_limit, &proper, err))) goto done;
            if (!by_stress) tg_stress_lp_set_min_ratio(c.sp, TG_TOL_STRESS_CERT);
            if (proper <= 0 && by_stress) {
                st = tg_error_set(
                    err, TG_ERR_INVALID,
                    "simplify: the input has no certified strictly proper self-stress with "
                    "every cable tension at least %g of the largest (criterion stress keeps "
                    "one, so it cannot start: use --criterion rigid, or `tensegrity balance` "
                    "first)",
                    tg_simplify_min_tension_ratio(&o));
                goto done;
            }
            if (proper <= 0) {
                /* the input itself has no stress certified with room (a cable at 2e-8 of
                 * the largest tension, as after form-finding on the bench's 84-seed arch):
                 * the LP decides every removal, as without the certificate */
                stress_drop(&c, r);
            }
        }
        if (!o.no_dual && !by_stress && (st = tg_stress_lp_new_redundancy(&c.dual, s, err)))
            goto done;
        if (c.dual) tg_stress_lp_set_interrupt(c.dual, o.interrupt);
        int k = 1, untested = nc - n_fixed, in_lp = nc, freed = 0;
        c.row = malloc(sizeof(int) * ((size_t)nc + 1));
        if (!c.row) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        for (int j = 0; j < nc; j++)
            c.row[j] = s->n_struts + j;
        for (;;) {
            if (stop(&o)) {
                st = tg_error_set(err, TG_ERR_INTERRUPTED, "simplification interrupted");
                goto done;
            }
            if (untested > 0 && budget_spent(&o, r, t0)) break;
            if (freed > in_lp / 2 && in_lp >= TG_SIMPLIFY_COMPACT_MIN) {
                /* Compaction: once half the LP's cable rows are free (removed), build it
                 * again from the cables left; the warm basis is lost (one cold solve), every
                 * later solve is on a smaller LP */
                if ((st = build_shape(s, state, &c.lpshape, err))) goto done;
                r->lp_solves += tg_flex_lp_solves(c.f);
                r->lp_seconds += tg_flex_lp_seconds(c.f);
                tg_flex_lp_free(c.f);
                c.f = NULL;
                if ((st = tg_flex_lp_new(&c.f, &c.lpshape, err))) goto done;
                tg_flex_lp_set_interrupt(c.f, o.interrupt);
                tg_flex_lp_set_exact_fallback(c.f, 0);
                tg_flex_lp_set_certify(c.f, threshold(&c));
                tg_flex_lp_set_short_chain(c.f, 1);
                in_lp = 0;
                for (int j = 0; j < nc; j++)
                    c.row[j] = state[j] == REMOVED ? -1 : s->n_struts + in_lp++;
                freed = 0;
                r->compactions++;
            }
            /* Degree rule: no LP needed for these. */
            for (int j = 0; j < nc; j++) {
                if (state[j] != UNTESTED) continue;
                if (deg[s->cables[j].a] <= TG_MIN_NODE_DEGREE ||
                    deg[s->cables[j].b] <= TG_MIN_NODE_DEGREE) {
                    state[j] = INDISPENSABLE;
                    r->indispensable_degree++;
                    untested--;
                }
            }
            /* With the dual test on (and no certificate), a batch would be tested by the pair
             * of first-order LPs, which cost more than the dual's single tests (simplify.h) */
            int nb = 0, kk = c.dual && !c.sp ? 1 : k;
            while (nb < kk) {
                int j = pick(s, state, UNTESTED, ncab, deg, len, 1);
                if (j < 0) break;
                state[j] = TENTATIVE;
                drop(s, j, ncab, deg, -1);
                batch[nb++] = j;
            }
            if (nb == 0) break;
            for (int q = 0; q < nb; q++)
                if ((st = set_on(&c, batch[q], 0, err))) goto done;
            int ok = 0, verdict = 0, decided = 0;
            double value = 0;
            if (c.sp) {
                /* The stress certificate first (stability.h, tg_stress_lp): a few pivots where
                 * the first-order LP needs hundreds. A certified stress removes the batch or
                 * cable. Anything else rejects a batch (it is split, as after any rejection:
                 * its cables come back one by one) and leaves a single cable to the LP's
                 * fast test, even when the certificate found no strictly proper stress at
                 * all: the LP's margin is looser and its verdict is the one kept
                 * (measured: on a balanced 84-seed arch, trusting those refutations kept
                 * 667 cables where the LP keeps 213). */
                /* A batch is certified one cable at a time: a strictly proper stress of
                 * what is left after all of it says nothing about the rank in between (a
                 * cable can be the only member left that carries a direction once the
                 * earlier ones are out; the cube of test_simplify lost 6 needed cables so).
                 * Each prefix with a strictly proper stress keeps the next cable stressed,
                 * so removing it keeps the rank (simplify.h), and the last certifies all. */
                verdict = 1;
                int certified = 0;
                for (int q = 0; q < nb && !st && verdict > 0; q++) {
                    st = tg_stress_lp_set_member_active(c.sp, s->n_struts + batch[q], 0, err);
                    if (!st) st = tg_stress_lp_certify(c.sp, c.time_limit, &verdict, err);
                    if (!st && verdict > 0) certified = q + 1;
                }
                if (st) goto done;
                r->stress_tests++;
                if (verdict <= 0 && certified > 0) {
                    /* The prefix certified before the refusal stays removed: each of its
                     * cables was certified after the ones before it, as single tests in
                     * the same order would have been (a retry with k/4 picked and
                     * certified them again). The rest of the batch is what was refused. */
                    for (int q = 0; q < certified; q++) {
                        state[batch[q]] = REMOVED;
                        order[nrem++] = batch[q];
                    }
                    freed += certified;
                    untested -= certified;
                    r->stress_certified += certified;
                    r->prefix_kept += certified;
                    nb -= certified;
                    memmove(batch, batch + certified, sizeof(int) * (size_t)nb);
                }
            }
            if (nb > 1)
                r->batch_tests++;
            else
                r->single_tests++;
            r->stress_refuted += verdict < 0;
            if (verdict > 0) {
                ok = 1;
                r->stress_certified += nb;
            } else if (by_stress) {
                ok = 0; /* the criterion itself: no certified stress without them */
                r->indispensable_stress += nb == 1;
            } else if (c.sp && nb > 1) {
                ok = 0;
            } else {
                if (nb == 1 && c.dual && !c.sp) {
                    /* the dual test first: it only ever says "redundant", certified (not
                     * after the stress certificate refused: measured on the bench's arch30,
                     * the dual then found none of 66 cables redundant) */
                    /* and when there is no such stress, its Farkas certificate, checked, is a
                     * flex without the cable that lengthens it: the fast test's
                     * "indispensable" without its LP (stability.h) */
                    st = dual_single(c.dual, s, batch[0], threshold(&c), c.time_limit, &ok,
                                     &decided, &value, sd, r, err);
                    if (st) goto done;
                }
                c.d = nb > 1 ? flexd : sd;
                if (!ok && !decided)
                    st = nb == 1 ? single_test(&c, batch[0], &ok, &value, err)
                                 : pair_test(&c, &ok, &value, err);
                c.d = NULL;
            }
            if (c.sp && verdict <= 0 && !st) {
                if (ok) { /* never under criterion stress: ok only by a certificate there */
                    /* removed on the LP's word alone (its margin is looser: it passes
                     * structures whose every proper stress leaves some cable under
                     * TG_TOL_STRESS_CERT of the largest): removing more members only takes
                     * stresses away, so the certificate has nothing to say from here on */
                    stress_drop(&c, r);
                } else {
                    for (int q = 0; q < nb && !st; q++)
                        st = tg_stress_lp_set_member_active(c.sp, s->n_struts + batch[q], 1, err);
                    if (st) goto done;
                }
            }
            int undecided = 0;
            if (st == TG_ERR_LIMIT || st == TG_ERR_SOLVER) {
                /* every solver of the retry chain failed on this LP: undecided, and keeping
                 * the cables never costs stability */
                st = TG_OK;
                ok = 0;
                undecided = 1;
                r->undecided++;
            }
            if (st) goto done;
            r->tests++;
            if (ok) {
                for (int q = 0; q < nb; q++) {
                    state[batch[q]] = REMOVED;
                    order[nrem++] = batch[q];
                }
                freed += nb;
                untested -= nb;
                if (!o.no_batch && k < nc) k *= 4;
            } else {
                for (int q = 0; q < nb; q++) {
                    if ((st = set_on(&c, batch[q], 1, err))) goto done;
                    state[batch[q]] = UNTESTED;
                    drop(s, batch[q], ncab, deg, +1);
                }
                if (nb == 1) {
                    state[batch[0]] = INDISPENSABLE;
                    r->indispensable_lp += !by_stress;
                    untested--;
                    if (!by_stress && !undecided && value > threshold(&c)) {
                        wd[batch[0]] = malloc(sizeof(double) * (size_t)c.n3);
                        if (!wd[batch[0]]) {
                            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
                            goto done;
                        }
                        memcpy(wd[batch[0]], sd, sizeof(double) * (size_t)c.n3);
                    }
                } else {
                    r->batch_failures++;
                    /* a flex (not an undecided test): a witness */
                    if (value > threshold(&c) && (st = witness_add(&wit, s, state, flexd, err)))
                        goto done;
                }
                k = k / 4 > 1 ? k / 4 : 1;
            }
            if (wit.n > 0) {
                int inf = witness_infer(&wit, state, threshold(&c));
                r->indispensable_witness += inf;
                untested -= inf;
            }
            report(&o, state, nc, r->fixed_kept, untested, nb,
                   r->lp_solves + tg_flex_lp_solves(c.f), 0);
        }
        r->lp_solves += tg_flex_lp_solves(c.f);
        r->lp_seconds += tg_flex_lp_seconds(c.f);
        tg_flex_lp_free(c.f);
        c.f = NULL;
        dual_drop(&c, r);
        if (c.sp) {
            stress_drop(&c, r);
        }
        free(c.row);
        c.row = NULL;
        tg_structure_free(&c.lpshape);
        for (int j = 0; j < nc; j++)
            r->untested_kept += state[j] == UNTESTED;
        /* Verify (simplify.h): put back the removed cable the flex found lengthens most,
         * again while the verification finds flexes; then, if it still fails, undo the
         * removals after the longest prefix that passes. */
        int good = 0, have_flex = 0;
        double *flex = malloc(sizeof(double) * (size_t)c.n3);
        if (!flex) {
            st = tg_error_set(err, TG_ERR_NOMEM, "out of memory");
            goto done;
        }
        /* the verification's pair tests take a tenth to a third of the stage at 84 seeds
         * (33 s on arch84): say that it runs */
        int left = 0;
        for (int j = 0; j < nc; j++)
            left += state[j] == UNTESTED;
        report(&o, state, nc, r->fixed_kept, left, 1, r->lp_solves, 1);
        /* fresh LPs until the first repair (a verification that passes is the same as
         * before the kept LP), the kept LP from there on */
        verifier v = {c.seed, 0, 0, 0, 0, NULL, NULL};
        st = verify(s, state, &o, &v, c.time_limit, &good, &value, flex, &have_flex, r, &tmp, err);
        int max_rep = tg_simplify_max_repairs(&o);
        for (int rep = 0; !st && !good && have_flex && rep < max_rep;) {
            v.keep = 1;
            int best = -1;
            double bv = TG_TOL_LP_FEAS;
            for (int q = 0; q < nrem; q++) {
                int j = order[q];
                if (state[j] != REMOVED) continue;
                double el = tg_cable_strain(s, j, flex);
                if (el > bv) bv = el, best = j;
            }
            if (best < 0) {
                /* The flex moves no removed cable the wrong way, so it is one of the input's
                 * own (every cable present now is in the input): the input's LP maximum for
                 * this objective is the same, and no put-back could lower it. The removals
                 * are not what fails it, so the objective is passed over and the next one
                 * drawn (bounded by verify's tries). Found on a form-found 240-seed knot,
                 * rigid only to the LP's tolerance: the first objective failed so, and the
                 * bisection that followed undid 1696 of 1712 removals (190 s). */
                r->input_flexes++;
                verifier_skip(&v, &o, c.n3, c.g);
            } else {
                state[best] = INDISPENSABLE;
                r->repaired++;
                rep++;
                report_verify(&o, r, nrem - r->repaired, 0, 0, 0);
            }
            st = verify(s, state, &o, &v, c.time_limit, &good, &value, flex, &have_flex, r, &tmp,
                        err);
        }
        if (!st && good && r->repaired > 0 && !by_stress)
            st = retest(s, state, order, nrem, wd, &o, &v, c.time_limit, ncab, deg, len, t0,
                        &r->repaired, r, &tmp, err);
        c.seed = v.seed;
        verifier_free(&v, r);
        free(flex);
        if (st) goto done;
        if (!good) {
            for (int q = 0; q < nrem; q++)
                state[order[q]] = UNTESTED;
            verifier vf = {c.seed, 0, 0, 0, 0, NULL, NULL};
            int lo = 0;
            st = verify_again(s, state, &o, &vf, c.time_limit, &good, r, &tmp, err);
            /* An input rigid by TG_TOL_FLEX but not with the margin (nearly flexible) gets no
             * removal at all: prefix 0, the input as it came. */
            if (!st && good)
                st = longest_prefix(s, state, order, nrem, 0, nrem, UNTESTED, &o, &vf, c.time_limit,
                                    &lo, r, &tmp, err);
            if (st) {
                verifier_free(&vf, r);
                goto done;
            }
            for (int q = 0; q < nrem; q++)
                state[order[q]] = q < lo ? REMOVED : INDISPENSABLE;
            r->repaired = 0;
            r->bisected = 1;
            /* The removals after the prefix were undone together, not found indispensable:
             * each is tried again alone, as after repairs (retest: the LP's verdicts, then
             * the whole verification and its bisection). Measured: the bench's form-found
             * arch56 with no repairs 286 -> 146 cables (e2e simplify.sh); its 84-seed arch
             * (before TG_TOL_STRESS_CERT_INPUT) 810 -> 530. */
            if (!st && good && lo < nrem && !by_stress) {
                vf.keep = 1;
                st = retest(s, state, order, nrem, wd, &o, &vf, c.time_limit, ncab, deg, len, t0,
                            NULL, r, &tmp, err);
            }
            c.seed = vf.seed;
            verifier_free(&vf, r);
            if (st) goto done;
        }
        for (int q = 0; q < nrem; q++)
            r->restored += state[order[q]] != REMOVED;
    } else {
        for (int j = 0; j < nc; j++)
            state[j] = INDISPENSABLE;
    }

    /* ---- the prestress pass ---- */
    if (o.criterion == TG_SIMPLIFY_PRESTRESS) {
        so.first_order_only = 0;
        for (;;) {
            if (stop(&o)) {
                st = tg_error_set(err, TG_ERR_INTERRUPTED, "simplification interrupted");
                goto done;
            }
            int j = -1, bs = 0;
            for (int q = 0; q < nc; q++) {
                if (state[q] != INDISPENSABLE || ptested[q]) continue;
                int score = ncab[s->cables[q].a] + ncab[s->cables[q].b] - 2;
                if (j < 0 || score > bs || (score == bs && len[q] > len[j])) {
                    j = q;
                    bs = score;
                }
            }
            if (j < 0 || budget_spent(&o, r, t0)) break;
            ptested[j] = 1;
            state[j] = REMOVED;
            if ((st = build_shape(s, state, &tmp, err))) goto done;
            so.seed = c.seed;
            tg_random_objective(&c.seed, 1, c.g); /* advance: a new objective per check */
            st = tg_stability_check(&tmp, &so, &chk, err);
            if (st == TG_ERR_SOLVER) {
                /* A solver failure certifies nothing: keep the cable (always safe). */
                r->check_failures++;
                st = TG_OK;
            } else if (st) {
                goto done;
            }
            r->lp_solves += chk.lp_solves;
            r->lp_seconds += chk.lp_seconds;
            r->tests++;
            if (chk.rigid || chk.prestress_stable) {
                r->prestress_removed++;
                drop(s, j, ncab, deg, -1);
            } else {
                state[j] = INDISPENSABLE;
            }
            tg_stability_free(&chk);
            if (o.progress) {
                tg_simplify_progress p = {0};
                for (int q = 0; q < nc; q++) {
                    p.removed += state[q] == REMOVED;
                    p.indispensable += state[q] == INDISPENSABLE && ptested[q];
                    p.untested += state[q] == INDISPENSABLE && !ptested[q];
                }
                p.indispensable -= r->fixed_kept; /* never tested: not a verdict */
                p.tested = p.removed + p.indispensable;
                p.batch = 1;
                p.lp_solves = r->lp_solves;
                o.progress(o.progress_ctx, &p);
            }
        }
        if (r->stopped)
            for (int q = 0; q < nc; q++)
                r->untested_kept += state[q] == INDISPENSABLE && !ptested[q];
    }
    if ((st = build_shape(s, state, &r->shape, err))) goto done;
    r->cables_after = r->shape.n_cables;
done:
    if (c.f) {
        r->lp_solves += tg_flex_lp_solves(c.f);
        r->lp_seconds += tg_flex_lp_seconds(c.f);
        tg_flex_lp_free(c.f);
    }
    tg_stress_lp_free(c.sp);
    dual_drop(&c, r);
    r->cold_fallbacks += c.cold;
    r->loose_solves += c.loose;
    r->plain_fallbacks = c.plain_fallbacks;
    tg_stability_free(&chk);
    tg_structure_free(&tmp);
    tg_structure_free(&c.lpshape);
    witnesses_free(&wit);
    free(flexd);
    free(sd);
    for (int j = 0; wd && j < nc; j++)
        free(wd[j]);
    free(wd);
    free(c.row);
    free(state);
    free(ptested);
    free(ncab);
    free(deg);
    free(len);
    free(batch);
    free(order);
    free(c.g);
    r->seconds = tg_now() - t0;
    if (st) tg_simplify_result_free(r);
    return st;
}

void tg_simplify_retest_after(const tg_simplify_progress *p, char *buf, size_t len)
{
    if (p->bisected)
        snprintf(buf, len, "the bisection");
    else
        snprintf(buf, len, "%d repair(s)", p->repaired);
}

int tg_simplify_max_repairs(const tg_simplify_options *o)
{
    return o->max_repairs > 0 ? o->max_repairs : o->max_repairs < 0 ? 0 : TG_SIMPLIFY_REPAIRS;
}

double tg_simplify_min_tension_ratio(const tg_simplify_options *o)
{
    return o->min_tension_ratio > 0 ? o->min_tension_ratio : TG_TOL_STRESS_CERT;
}

const char *tg_simplify_criterion_name(tg_simplify_criterion c)
{
    return c == TG_SIMPLIFY_PRESTRESS ? "prestress" : c == TG_SIMPLIFY_STRESS ? "stress" : "rigid";
}

const char *tg_simplify_stop_name(tg_simplify_stop s)
{
    return s == TG_SIMPLIFY_MAX_TESTS    ? "max_tests"
           : s == TG_SIMPLIFY_TIME_LIMIT ? "time_limit"
                                         : "done";
}

char *tg_simplify_meta_json(const tg_simplify_result *r, const tg_simplify_options *o)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return NULL;
    cJSON_AddStringToObject(j, "criterion", tg_simplify_criterion_name(o ? o->criterion : 0));
    if (o && o->criterion == TG_SIMPLIFY_STRESS)
        cJSON_AddNumberToObject(j, "min_tension_ratio", tg_simplify_min_tension_ratio(o));
    cJSON_AddBoolToObject(j, "batch", !(o && o->no_batch));
    cJSON_AddBoolToObject(j, "stress_certificate", !(o && o->no_stress));
    cJSON_AddBoolToObject(j, "dual_test", !(o && o->no_dual));
    cJSON_AddNumberToObject(j, "seed", o ? (double)o->seed : 0.0);
    cJSON_AddNumberToObject(j, "cables_before", r->cables_before);
    cJSON_AddNumberToObject(j, "cables_after", r->cables_after);
    cJSON_AddNumberToObject(j, "indispensable_lp", r->indispensable_lp);
    cJSON_AddNumberToObject(j, "indispensable_degree", r->indispensable_degree);
    cJSON_AddNumberToObject(j, "indispensable_witness", r->indispensable_witness);
    cJSON_AddNumberToObject(j, "prestress_removed", r->prestress_removed);
    cJSON_AddNumberToObject(j, "tests", r->tests);
    cJSON_AddNumberToObject(j, "single_tests", r->single_tests);
    cJSON_AddNumberToObject(j, "batch_tests", r->batch_tests);
    cJSON_AddNumberToObject(j, "batch_failures", r->batch_failures);
    cJSON_AddNumberToObject(j, "stress_tests", r->stress_tests);
    cJSON_AddNumberToObject(j, "stress_certified", r->stress_certified);
    cJSON_AddNumberToObject(j, "stress_refuted", r->stress_refuted);
    cJSON_AddNumberToObject(j, "prefix_kept", r->prefix_kept);
    cJSON_AddNumberToObject(j, "indispensable_stress", r->indispensable_stress);
    cJSON_AddNumberToObject(j, "stress_solves", r->stress_solves);
    cJSON_AddNumberToObject(j, "stress_seconds", r->stress_seconds);
    cJSON_AddNumberToObject(j, "dual_tests", r->dual_tests);
    cJSON_AddNumberToObject(j, "dual_redundant", r->dual_redundant);
    cJSON_AddNumberToObject(j, "dual_indispensable", r->dual_indispensable);
    cJSON_AddNumberToObject(j, "input_flexes", r->input_flexes);
    cJSON_AddNumberToObject(j, "dual_solves", r->dual_solves);
    cJSON_AddNumberToObject(j, "dual_seconds", r->dual_seconds);
    cJSON_AddNumberToObject(j, "lp_solves", r->lp_solves);
    cJSON_AddNumberToObject(j, "cold_fallbacks", r->cold_fallbacks);
    cJSON_AddNumberToObject(j, "loose_solves", r->loose_solves);
    cJSON_AddNumberToObject(j, "plain_fallbacks", r->plain_fallbacks);
    cJSON_AddNumberToObject(j, "check_failures", r->check_failures);
    cJSON_AddNumberToObject(j, "restored", r->restored);
    cJSON_AddNumberToObject(j, "compactions", r->compactions);
    cJSON_AddNumberToObject(j, "near_flexes", r->near_flexes);
    cJSON_AddNumberToObject(j, "restored_by_flex", r->repaired);
    cJSON_AddNumberToObject(j, "retests", r->retests);
    cJSON_AddNumberToObject(j, "retest_removed", r->retest_removed);
    cJSON_AddBoolToObject(j, "bisected", r->bisected);
    cJSON_AddNumberToObject(j, "undecided", r->undecided);
    cJSON_AddNumberToObject(j, "max_tests", o ? o->max_tests : 0);
    cJSON_AddNumberToObject(j, "max_repairs", o ? tg_simplify_max_repairs(o) : TG_SIMPLIFY_REPAIRS);
    cJSON_AddNumberToObject(j, "time_limit", o ? o->time_limit : 0);
    cJSON_AddStringToObject(j, "stopped", tg_simplify_stop_name(r->stopped));
    cJSON_AddNumberToObject(j, "untested_kept", r->untested_kept);
    if (r->fixed_kept) cJSON_AddNumberToObject(j, "fixed_kept", r->fixed_kept);
    cJSON_AddNumberToObject(j, "seconds", r->seconds);
    cJSON_AddNumberToObject(j, "lp_seconds", r->lp_seconds);
    char *t = tg_json_print(j);
    cJSON_Delete(j);
    return t;
}
