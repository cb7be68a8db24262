/* formfind.h: form-finding, paper Sec. 5.3: move the nodes of an unstable tensegrity, with
 * its connectivity fixed, until it is first-order rigid (Sec. 5.2), changing its shape as
 * little as possible.
 *
 * In:  a validated tg_structure P_0 (not modified) and tg_formfind_options.
 * Out: tg_formfind_result: the final shape (owned by the result, tg_formfind_result_free
 *      releases it), the verdict and the paper's metrics. The caller owns everything it
 *      passes.
 *
 * Algorithm (Sec. 5.3), with l_0 the bounding-box diagonal of P_0:
 *  1. Test P_i with the first-order LP (tg_flex_lp, normalised coordinates, box |d| <= 1)
 *     for a seeded random unit objective g and for -g. Both values <= TG_TOL_FLEX: P_i is
 *     first-order rigid, stop with success. (Solves use tg_flex_lp_maximise_retry: a
 *     solve GLPK gets wrong is redone cold, then at a looser tolerance.)
 *  2. Otherwise take `samples` objectives (the first is the test's), keep for each the LP
 *     solution of g or -g whose value exceeds TG_TOL_FLEX, and average them: the flex
 *     cone is convex, so the mean D_i is a flex again and lies inside the cone rather than
 *     on its boundary. The objectives are seeded random unit vectors drawn anew every
 *     iteration (the paper's reading). With keep_objectives they are kept instead, one of
 *     them drawn anew every TG_FORMFIND_REDRAW iterations in turn, each with its own simplex
 *     basis from the last iteration, from which the next solve at the moved shape takes a
 *     few pivots (stability.h, tg_flex_lp_set_basis). Any generic objective serves the
 *     test, so the verdict does not depend on this, and the redraws keep the direction from
 *     settling on a few objectives. Measured (README): 3.3x faster over 18 structures of
 *     24-84 nodes and 2.3x on a 240-node random one, delta and Delta within 1 %; but slower
 *     on the bench's arches (84 seeds: 12.8 s against 9.5 s), where each change of basis
 *     costs GLPK a refactorisation of a large LP that the saved pivots do not repay: so it
 *     is an option, not the default.
 *  3. Step: P_{i+1} = P_i + s l_0 D_i / max_j |D_i,j|, i.e. D_i is scaled so that the node
 *     that moves most moves by exactly s l_0 (the step is a length per iteration, a
 *     fraction s of the diagonal, whatever the LP's box did to the raw solution).
 *  4. Tolerance: Delta_i = max_j |p_j - p0_j|_2 / l_0 (per node Euclidean distance, the
 *     largest over nodes: the paper's |P_i - P_0|_inf per node). If Delta_{i+1} > tau, stop
 *     with failure; the result then holds P_i, the last shape within the tolerance.
 *  5. On success after at least one step, the affine correction (Eq. 8): the 3x3 A
 *     minimising sum_j |(p0_j - b_0) - A (p_j - b)|^2 (b, b_0 the centroids; a 3x3 normal
 *     equation, LAPACK), P <- b_0 + A (P - b). Stability is affine invariant, but the
 *     corrected shape is re-tested with a fresh objective and kept only when it is rigid,
 *     has delta no larger and Delta within the tolerance; otherwise the uncorrected shape
 *     stays (affine_applied = 0 and affine_reason says why).
 * Before iterating, the count check: a first-order rigid tensegrity needs a strictly
 * proper self-stress on an infinitesimally rigid framework (Roth & Whiteley 1981), so at
 * least 3n - 5 members, and at least 4 members at every node (with 3 or fewer, that node
 * alone has a motion that no member resists to first order). Failing it is reported at
 * once (reason TG_FF_TOO_FEW_MEMBERS / TG_FF_LOW_DEGREE) without any LP.
 *
 * Two lanes: with fresh objectives (the default) the samples of step 2 are independent LPs on
 * the same shape, so a second first-order LP (its own tg_flex_lp, moved to each step's shape)
 * solves sample j + 1 on a helper thread (worker.h) while the calling thread solves sample j
 * (j even), with the objective j + 1 draws next; the answer is taken when the loop reaches
 * j + 1 with that objective (not after a replacement drew another, nor when the test said
 * rigid first). Which lane solves which sample is fixed, so options.threads = 1 (both lanes
 * on the calling thread) gives the same bytes as the default; against one LP for everything
 * the shapes agree to the LP's rounding (a generic objective has one optimal vertex), not
 * bit for bit. Measured (README, "Form-finding"): 1.4-2x faster on 2 cores.
 * Metrics: delta = mean_j |p_j - p0_j|_2 / l_0, Delta = max_j |p_j - p0_j|_2 / l_0, before
 * and after the affine correction. An already rigid input returns after 0 iterations with
 * its coordinates copied bit for bit (no affine correction is applied to it).
 * Every random choice comes from options.seed. The LP object is built once and moved with
 * tg_flex_lp_set_positions between iterations (the simplex basis is kept: warm starts);
 * reuse_lp = 0 rebuilds it every iteration (for the benchmark).
 * Status: TG_OK whatever the verdict (stable or not is result.stable); TG_ERR_INTERRUPTED
 * when *interrupt is raised; solver failures as their status.
 */
#ifndef TG_FORMFIND_H
#define TG_FORMFIND_H

#include <stdint.h>
#include "structure.h"

typedef enum tg_formfind_reason {
    TG_FF_STABLE,          /* success */
    TG_FF_TOLERANCE,       /* the next step would leave the tolerance */
    TG_FF_MAX_ITERATIONS,  /* max_iterations reached, still flexible */
    TG_FF_TOO_FEW_MEMBERS, /* count check: m <= 3n - 6 */
    TG_FF_LOW_DEGREE       /* count check: a node with fewer than 4 members */
} tg_formfind_reason;

const char *tg_formfind_reason_name(tg_formfind_reason r);

typedef struct tg_formfind_progress {
    int iteration;       /* iterations done (steps taken) */
    double displacement; /* Delta_i: max node displacement / l_0 */
    double tolerance;    /* tau */
    double lp_value;     /* the test's LP value at P_i (0 when rigid) */
    double lp_seconds;   /* LP time of this iteration */
    int lp_solves;       /* LP solves of this iteration */
} tg_formfind_progress;

/* The default bound on iterations. Each step moves the largest node by step x l0, so a
 * steady motion leaves the tolerance after tolerance / step = 100 steps by default, and the
 * runs measured take 10-190; a flex that turns back and forth never does (CGAL's homer.off
 * at 40 seeds ran 7525 iterations in two minutes without leaving it): 1000 ends that as
 * "max-iterations". */
#define TG_FORMFIND_ITERATION_CAP 1000
/* Every this many iterations one of the samples' objectives is drawn anew (step 2). */
#define TG_FORMFIND_REDRAW 2

typedef struct tg_formfind_options {
    double tolerance;   /* tau, fraction of l_0 (0 = 0.2, the paper's) */
    double step;        /* s, fraction of l_0 (0 = 0.002, the paper's) */
    int samples;        /* LP solutions averaged per step (0 = 4, the paper's) */
    int max_iterations; /* 0 = TG_FORMFIND_ITERATION_CAP */
    uint64_t seed;
    int no_affine;        /* skip Eq. 8 */
    int rebuild_lp;       /* 1: a fresh LP per iteration instead of moving one (benchmark) */
    int keep_objectives;  /* 1: objectives kept with their bases (step 2) */
    int threads;          /* two lanes (above): 1 = both on the calling thread, otherwise (0, the
                             default, or 2) the second on a helper thread; the same results */
    double lp_time_limit; /* seconds per LP solve, 0 = none */
    tg_interrupt_flag *interrupt;
    /* Called after each test of P_i (may be NULL); the library never prints. */
    void (*progress)(void *ctx, const tg_formfind_progress *p);
    void *progress_ctx;
} tg_formfind_options;

typedef struct tg_formfind_result {
    int stable; /* first-order rigid shape found within the tolerance */
    tg_formfind_reason reason;
    tg_structure shape; /* final shape (on failure: the last one within tolerance) */
    int iterations;     /* steps taken */
    int lp_solves;
    long lp_iterations;      /* simplex iterations of those solves */
    int objectives_replaced; /* test objectives no LP solver answered, replaced by the next */
    double lp_seconds, seconds;
    double lp_value_first, lp_value_last; /* test LP value at P_0 and at the last shape */
    double delta_raw, Delta_raw;          /* before the affine correction */
    double delta, Delta;                  /* of the returned shape */
    int affine_applied;
    const char *affine_reason;  /* static text: why it was (not) applied */
    double affine[9];           /* A, row-major; identity when not applied */
    int n_members, min_members; /* count check: m and 3n - 5 */
    int low_degree_node;        /* TG_FF_LOW_DEGREE: the node, else -1 */
    int low_degree;             /* its member count */
} tg_formfind_result;

/* Run form-finding on s. `out` is overwritten; free it with tg_formfind_result_free. */
tg_status tg_formfind(const tg_structure *s, const tg_formfind_options *opt,
                      tg_formfind_result *out, tg_error *err);
void tg_formfind_result_free(tg_formfind_result *r);

/* meta.formfind of the result as JSON text (malloc'd; caller frees). The measured times
 * are the keys "seconds" and "lp_seconds"; everything else depends only on the input and
 * the options. */
char *tg_formfind_meta_json(const tg_formfind_result *r, const tg_formfind_options *opt);

#endif
