/* simplify.h: structure simplification, paper Sec. 5.5: remove every redundant cable of a
 * stable tensegrity while keeping it stable.
 *
 * In:  a validated tg_structure that is stable by the chosen criterion (not modified).
 * Out: tg_simplify_result: the simplified structure (nodes and struts copied bit for bit,
 *      the surviving cables in their input order, meta kept), the counts and the cost.
 *      The result owns its arrays (tg_simplify_result_free).
 *
 * Criterion "rigid" (the paper's): first-order rigidity by the LP of Sec. 5.2.
 *  - Order: the next cable tested is the untested one with the most surviving adjacent
 *    cables (sharing a node), ties to the longer, then to the lower index. A cable found
 *    indispensable is never tested again; one removed is never put back.
 *  - Degree rule: a cable whose removal would leave a node with fewer than 4 members is
 *    indispensable without any LP (formfind.h: such a node has a first-order motion).
 *  - Adaptively delayed check: k cables (picked one after the other by the order above,
 *    the counts updated after each pick) are removed at once and tested; success keeps
 *    them all and sets k = 4k, failure puts them back and sets k = max(1, k/4) and
 *    retries. k starts at 1. With no_batch, k stays 1.
 *  - A batch (k > 1) is tested by the pair of LPs of Sec. 5.2 (a seeded random g and -g).
 *  - One cable (k = 1) by the fast single-cable test: with its row freed (GLP_FR, the
 *    basis stays valid), maximise its elongation e_ij.(d_i - d_j). The structure with the
 *    cable was rigid, so any flex without it must lengthen it: redundant iff the maximum
 *    is <= TG_TOL_FLEX_MARGIN. One LP instead of two. (When the answer is "redundant" the LP's
 *    feasible set is the single point d = 0; GLPK now and then calls that infeasible,
 *    warm and cold; the plain pair of LPs then decides: plain_fallbacks counts it.)
 *  - Removal verdicts (and the final verification) use TG_TOL_FLEX_MARGIN, a decade under
 *    the TG_TOL_FLEX of the input test and of `check` (tg_tol.h): a removal that leaves a
 *    nearly flexible structure is refused, so the result is rigid for any objective, not
 *    only for the ones this run drew.
 *  - Witnesses: the flex a rejected batch found marks a cable indispensable, without an
 *    LP of its own, once it is the only cable still present that the flex lengthens (the
 *    single-cable test's own verdict; indispensable_witness counts them).
 *  - The stress certificate (stability.h, tg_stress_lp) is asked first: a strictly proper
 *    self-stress of what remains, every cable tension within TG_TOL_STRESS_CERT of the
 *    largest, certifies the removal first-order rigid (Roth-Whiteley) in a few dual simplex
 *    pivots. A batch is certified one cable at a time (each prefix of it in turn: a stress
 *    of what is left after the whole batch says nothing about the rank in between); when
 *    one is refused, the prefix certified before it stays removed (as single tests in the
 *    same order would have removed it: prefix_kept) and the rest is the rejected batch.
 *    Without a certificate a batch is rejected (split, as after any rejection) and
 *    a single cable goes to the fast test above, even when the certificate's LP has no
 *    solution at all: the LP's margin is looser (it passes structures whose every proper
 *    stress leaves some cable under TG_TOL_STRESS_CERT of the largest) and its verdict is
 *    the one kept (trusting the certificate's "none" kept 667 cables of a balanced 84-seed
 *    arch where the LP keeps 213). Once a removal passes the LP alone, the certificate is
 *    dropped for the rest of the run (removing members only takes stresses away), and when
 *    the input itself has no stress certified with every cable at TG_TOL_STRESS_CERT_INPUT
 *    of the largest force or more it is never used (tg_tol.h). So every verdict is the
 *    LP's, or a certificate the LP could only confirm: on the bench's arch30, hypercube24
 *    and torus32 after form-finding the same cables are kept as by the LP alone (tested),
 *    1.3-2x faster (stress_tests, stress_certified, stress_refuted count it). The final
 *    verification below checks its removals as all others. no_stress turns it off.
 *  - The dual single-cable test (stability.h, tg_stress_lp_new_redundancy) is asked before
 *    the elongation LP: a self-stress in which the cable pushes and every other member
 *    keeps its sign bounds the elongation LP's maximum by its equilibrium residual, so a
 *    residual <= TG_TOL_FLEX_MARGIN is the fast test's "redundant", certified, in a few
 *    warm pivots of an LP that is not degenerate (on the bench's 84-seed arch the
 *    elongation LP took 70 ms a solve and left a third to Clp). When there is no such
 *    stress, the LP's Farkas certificate is a flex of the structure without the cable that
 *    lengthens it (tg_stress_lp_last_flex, checked to TG_TOL_RAY_FEAS): over the margin,
 *    the fast test's "indispensable", a feasible point of its LP. Anything else goes on to
 *    the elongation LP, whose verdict is kept: the verdicts are the fast test's (the dual
 *    answers only where the fast test must agree). dual_tests, dual_redundant,
 *    dual_indispensable count it; no_dual turns it off. While it is on and the stress
 *    certificate is not, k stays 1: a batch would go to the pair of LPs, which cost more
 *    than the dual's single tests (measured, form-found bench shapes: arch56 4.2 s single
 *    against 6.9 s batched, arch84 84 s against 126 s, about the same cables).
 *  - Every "no flex" answer must be certified by the solver's duals (stability.h,
 *    tg_flex_lp_set_certify); a test without a certified answer keeps its cables.
 *  - One LP object for the whole run: every solve starts from the previous basis. Each
 *    solve has an iteration limit (TG_FLEX_ITERATIONS) and a time limit (lp_time_limit,
 *    default 5 s); one that reaches either goes down the fallbacks of
 *    tg_flex_lp_maximise_retry (cold_fallbacks counts them).
 *  - A test that no solver of tg_flex_lp_maximise_retry answers (all limits reached,
 *    seen on an 84-seed arch) keeps its cables, as a failed test does: undecided counts
 *    it; the exact-arithmetic last resort is skipped in this pass.
 *  The final verification (below) resumes after each repair from the objective that
 *  found the flex (a cable back never raises an LP maximum); an objective without a
 *  certified answer gets a near-flex (TG_TOL_NEAR_FLEX_SLACK) to choose the cable
 *  (near_flexes).
 *  The result is verified at the end by the pair test on a fresh LP (after a repair: one
 *  built for the repairs and kept through them, each of which turns one row on again and
 *  re-solves from the last basis) for
 *  TG_SIMPLIFY_VERIFY_OBJECTIVES random objectives (and, with verify_check_seed, the one
 *  `check` draws for that seed): all must say rigid. The removals are
 *  decided by a threshold on one objective each, and on nearly flexible
 *  shapes (measured: a 56-seed arch, where the removals left a flex of LP value 1.6e-4
 *  that the run's own objectives had scored below 1e-5) one is not enough. (Requiring
 *  Roth-Whiteley as well was tried: its strictly-proper-stress margin fell below
 *  TG_TOL_STRESS_MARGIN after 3 of 340 removals there, so it undid nearly all.) When the
 *  verification fails, the removed cable its flex lengthens most is put back (a flex of
 *  the structure without it that lengthens it is blocked by it) and the verification
 *  runs again, up to TG_SIMPLIFY_REPAIRS times (options.max_repairs; repaired counts
 *  them; a flex that lengthens no removed cable is the input's own, the input's LP value
 *  for that objective, and the objective is passed over instead: input_flexes); if it
 *  still fails, the longest prefix of the removals (in the order they were made) that
 *  passes it is found by bisection and the later removals are undone (restored counts all
 *  undone; bisected); an input that fails it (rigid, but not with the margin) comes back
 *  with every cable.
 *  After repairs, and after a bisection (whose undone cables were never found
 *  indispensable one by one), every kept cable whose verdict a put-back cable may have
 *  undone (the put-back ones, those of the degree rule, undecided ones, and those whose
 *  flex lengthens a put-back cable) is tried again in the same order: the fast test, the
 *  dual test, the pair test of the verification's next objective; the removals then face the whole
 *  verification and the longest prefix of them that passes it stays (retests,
 *  retest_removed; the budget below bounds them too, re-tests counting as tests). Without it a
 * repair, which puts back the cable the flex lengthens most, left cables that were redundant once
 * the others were back (an 84-seed arch: 145 of 291 at check's tolerance; 54 of 247 with it).
 * Criterion "stress": the same order, degree rule and adaptive batches, but the stress
 * certificate alone decides: a removal is kept only when a strictly proper self-stress of
 * what remains is certified with every cable tension at least min_tension_ratio of the
 * largest (in the stress the LP finds: a sufficient test). The result is first-order
 * rigid and prestressable (Roth-Whiteley certified: check's rigid_rw), every cable
 * indispensable in that sense; it keeps more cables than "rigid" where the LP's looser
 * margin passes structures with no such stress (a balanced 84-seed arch: 667 against
 * 213), the same where it does not (the bench's 24-32 seed meshes), and it costs no
 * first-order LP but the final verification (2 s at 84 seeds against 50-170 s). An input
 * without such a stress is refused (TG_ERR_INVALID). Criterion "prestress": the
 * rigid pass first, then every remaining cable (same order) is tried once more by the full
 * tg_stability_check of the structure without it, and removed when the check still certifies it:
 * first-order rigid, or prestress stable, i.e. some proper self-stress found by stability.c (item
 * 3) whose stress form is positive definite on the non-trivial first-order flexes of its stressed
 * members (Connelly and Whiteley 1996). A structure stable but not certified that way keeps the
 * cable. The input must be certified likewise. Costs one full check (eigenproblems of size 3n) per
 * remaining cable.
 * Budget (options.max_tests, options.time_limit): when it runs out the passes stop, the
 * cables not yet tested are kept (result.untested_kept) and the final verification runs as
 * always, so the result is stable, only less simplified (result.stopped).
 * Every random choice (the batch objectives) comes from options.seed.
 * Status: TG_ERR_INVALID when the input is not stable by the criterion; TG_OK otherwise
 * (the result is then always stable); TG_ERR_INTERRUPTED when *interrupt is raised.
 */
#ifndef TG_SIMPLIFY_H
#define TG_SIMPLIFY_H

#include <stddef.h>
#include <stdint.h>
#include "structure.h"

typedef enum tg_simplify_criterion {
    TG_SIMPLIFY_RIGID,
    TG_SIMPLIFY_PRESTRESS,
    TG_SIMPLIFY_STRESS
} tg_simplify_criterion;

typedef enum tg_simplify_stop {
    TG_SIMPLIFY_DONE,      /* every cable got a verdict */
    TG_SIMPLIFY_MAX_TESTS, /* options.max_tests reached */
    TG_SIMPLIFY_TIME_LIMIT /* options.time_limit reached */
} tg_simplify_stop;

typedef struct tg_simplify_progress {
    int tested; /* cables with a verdict so far */
    int removed, indispensable, untested;
    int batch; /* k of the test just done */
    int lp_solves;
    int verifying; /* 1: the final verification of the result runs (the counts stand) */
    int repaired;  /* while verifying: cables its repairs put back so far */
    /* while verifying, after repairs: the re-test (retest_total > 0), cables tried so far */
    int retest_done, retest_total, retest_removed;
    int bisected; /* the re-test follows the bisection, not repairs (result.bisected) */
} tg_simplify_progress;

typedef struct tg_simplify_options {
    tg_simplify_criterion criterion;
    int no_batch;  /* k = 1 always (the plain paper order, one LP per cable) */
    int no_stress; /* no stress certificate: the first-order LP decides every removal */
    int no_dual;   /* no dual single-cable test: the elongation LP decides every cable */
    /* criterion stress: the smallest cable tension of the certified stress, as a fraction
     * of the largest (0 = TG_TOL_STRESS_CERT; at least that, at most 1) */
    double min_tension_ratio;
    uint64_t seed;
    double lp_time_limit; /* seconds per warm solve before the cold fallback; 0 = 5 s */
    /* verify_check_seed: the final verification also tests the objective that
     * tg_stability_check with seed check_seed draws (design passes its own seed, so the
     * check of record finds no flex the verification did not) */
    int verify_check_seed;
    uint64_t check_seed;
    /* A budget for the removal passes (0 = none): once max_tests removal tests have been
     * made, or time_limit seconds have passed since the call (checked between tests; the
     * final verification comes on top), no further cable is tested; the
     * untested ones are kept (keeping a cable never costs stability) and the result is
     * verified as always. max_tests stops at the same point on every machine; time_limit
     * does not. stopped says whether either fired. */
    int max_tests;
    double time_limit;
    /* the final verification's one-cable repairs before its bisection: 0 =
     * TG_SIMPLIFY_REPAIRS, < 0 = none (the bisection at once) */
    int max_repairs;
    /* keep: NULL, or one flag per input cable; a flagged cable is never tested nor removed
     * (the virtual cables that make an object rigid, support.h). Counted in fixed_kept. */
    const unsigned char *keep;
    tg_interrupt_flag *interrupt;
    void (*progress)(void *ctx, const tg_simplify_progress *p); /* may be NULL */
    void *progress_ctx;
} tg_simplify_options;

/* From this many cables on, callers point at the budget (measured: an unbudgeted run on a
 * 124-seed twirl with 971 cables took 459 s, on a 240-seed knot with 2460 cables over an
 * hour). */
#define TG_SIMPLIFY_LARGE 1000

/* Objectives of the final verification (each a max/min pair on a fresh LP). */
#define TG_SIMPLIFY_VERIFY_OBJECTIVES 8
/* Cables the final verification may put back one at a time, by the flex it found, before
 * falling back to bisection on the removal order. */
#define TG_SIMPLIFY_REPAIRS 64
/* The LP is rebuilt without the removed cables once they are half of its cable rows, from
 * this many cable rows on (below, a rebuild costs more than the smaller LP saves). */
#define TG_SIMPLIFY_COMPACT_MIN 200

typedef struct tg_simplify_result {
    tg_structure shape;
    int cables_before, cables_after;
    int indispensable_lp, indispensable_degree;
    int indispensable_witness; /* found by a batch test's flex, without an LP of their own */
    int prestress_removed;     /* removed by the prestress pass */
    int tests;                 /* stability tests (batches and single cables) */
    int batch_tests, batch_failures, single_tests;
    int lp_solves, cold_fallbacks;
    int loose_solves;         /* decided at TG_TOL_LP_FEAS_RETRY (tg_tol.h) */
    int plain_fallbacks;      /* fast tests GLPK could not solve, decided by the plain test */
    int check_failures;       /* prestress pass: checks that failed (the cable was kept) */
    int restored;             /* removals undone because the final verification refuted them */
    int repaired;             /* of those, put back one by one after the flex each refuting LP
                                 found (the rest by bisection) */
    int retests;              /* after repairs: kept cables whose verdict a repair may have
                                 undone, tried again by the whole verification */
    int retest_removed;       /* of those, removed (a put-back one is then not in restored) */
    int bisected;             /* the verification's repairs did not settle it: the bisection
                                 kept a prefix of the removals and the re-test followed */
    int undecided;            /* tests no solver of the retry chain could answer: cables kept */
    int compactions;          /* times the LP was rebuilt without the removed cables */
    int near_flexes;          /* verification objectives without a certified answer whose
                                 near-flex (TG_TOL_NEAR_FLEX_SLACK) chose the cable to put back */
    int stress_tests;         /* removal tests the stress certificate was asked first */
    int stress_certified;     /* cables whose removal it certified (no first-order LP) */
    int stress_refuted;       /* tests it rejected (no strictly proper stress left) */
    int prefix_kept;          /* of stress_certified: cables of a refused batch certified before
                                 the refusal, kept removed */
    int indispensable_stress; /* criterion stress: cables kept because no certified stress
                                 remains without them */
    int stress_solves;        /* its LP solves, and their time (stress_seconds) */
    double stress_seconds;
    int dual_tests;         /* single-cable tests the dual test was asked first */
    int dual_redundant;     /* cables it certified redundant (no elongation LP) */
    int dual_indispensable; /* cables its Farkas certificate showed indispensable (no LP) */
    int dual_solves;        /* its LP solves, and their time (dual_seconds) */
    double dual_seconds;
    /* verification objectives passed over: their flex moved no removed cable the wrong
     * way, so the input itself has it (the input's own LP value for them) */
    int input_flexes;
    tg_simplify_stop stopped; /* the budget of tg_simplify_options fired */
    int untested_kept;        /* cables kept untested because it did */
    int fixed_kept;           /* cables options.keep flagged (never tested) */
    double lp_seconds, seconds;
} tg_simplify_result;

tg_status tg_simplify(const tg_structure *s, const tg_simplify_options *opt,
                      tg_simplify_result *out, tg_error *err);
void tg_simplify_result_free(tg_simplify_result *r);

/* What a re-test in progress follows, for a display: "the bisection" or "N repair(s)". */
void tg_simplify_retest_after(const tg_simplify_progress *p, char *buf, size_t len);
/* o->max_repairs as a count: TG_SIMPLIFY_REPAIRS for 0, 0 for none. */
int tg_simplify_max_repairs(const tg_simplify_options *o);
/* o->min_tension_ratio with its default (TG_TOL_STRESS_CERT) filled in. */
double tg_simplify_min_tension_ratio(const tg_simplify_options *o);
/* "rigid", "prestress", "stress" (meta.simplify.criterion). */
const char *tg_simplify_criterion_name(tg_simplify_criterion c);
/* "done", "max_tests", "time_limit" (meta.simplify.stopped). */
const char *tg_simplify_stop_name(tg_simplify_stop s);

/* meta.simplify as JSON text (malloc'd). Measured times are "seconds" and "lp_seconds". */
char *tg_simplify_meta_json(const tg_simplify_result *r, const tg_simplify_options *opt);

/* The ways to ask "is cable c redundant in the first-order rigid structure s?", for
 * testing one against another: FAST is the single elongation LP above, PLAIN removes the
 * cable and runs the two LPs of Sec. 5.2 with objective seed `seed`. Both answer as the
 * removal pass does, at TG_TOL_FLEX_MARGIN. *value is the LP value the verdict came from.
 * DUAL is the dual test alone: *redundant = 1 only when certified, *value its residual
 * (the certified bound on FAST's value; +inf without a solution). Each builds its own LP
 * (cold). */
typedef enum tg_redundancy_test {
    TG_REDUNDANT_FAST,
    TG_REDUNDANT_PLAIN,
    TG_REDUNDANT_DUAL
} tg_redundancy_test;
tg_status tg_cable_redundant(const tg_structure *s, int cable, tg_redundancy_test how,
                             uint64_t seed, int *redundant, double *value, tg_error *err);

#endif
