/* balance.h: raise the smallest cable tension of a stable tensegrity by moving its nodes a
 * little, keeping it stable.
 *
 * Why (beyond the paper's pipeline): form-finding (Sec. 5.3) stops at the first shape the
 * LP calls rigid, just inside the rigid region, and simplification (Sec. 5.5) keeps only
 * the cables rigidity needs; the result's most even self-stress then leaves some cables
 * with a tiny fraction of the largest tension (measured: 1e-6 to 2e-4 on the shipped
 * examples). The paper's builders tension cables by hand (Sec. 6.1); such a cable stays
 * slack and the structure soft (fab's low_tension warning).
 *
 * In:  a validated, first-order rigid tg_structure (not modified) and options.
 * Out: tg_balance_result: the moved shape (owned by the result, tg_balance_result_free),
 *      the tension ratio before and after, the verdict. Members are never changed.
 *
 * The ratio is stability.h's item 4 (tg_tension_lp): the largest t such that a self-stress
 * has every cable force in [t, 1] and every strut compressed (check's tension_ratio).
 * Algorithm: sequential linear programming with a trust region, in coordinates normalised
 * by the input's bounding-box diagonal. At positions p with that stress w, the equilibrium
 * R(p + d)^T (w + u) = 0 is linearised to R(p)^T (w + u) - K(w) d = 0, K the geometric
 * stiffness (member k adds w_k / L_k (I - e_k e_k^T) to the blocks of its two nodes), and
 * one LP maximises t over the new forces and d, every cable in [t, 1], every coordinate of
 * d within the trust radius r and the node within `budget` of its input position. The step
 * is kept when the exact ratio at p + d is larger (then r = 1.5 r), else r = r / 2. When r
 * falls under TG_BALANCE_MIN_STEP (or a window brings no gain) the iteration restarts with
 * the other choice of linearisation forces (balance.c), at most TG_BALANCE_RESTARTS times;
 * it stops at max_iterations, at `target`, or when a restart brought nothing. A local
 * method on a non-smooth function: it finds a better shape, not the best one. Both LPs keep
 * their problem objects from one iteration to the next and start from the last optimal
 * basis (balance.c; cold, with the presolver, when that gives no optimum).
 * The result is tested by the first-order LP (Sec. 5.2, options.seed); if it is not rigid,
 * the latest accepted iterate that is rigid is found by bisection (the input is).
 * Struts stay apart: moving nodes to even out tensions knows nothing of tube diameters and
 * brought two struts of the demo's arch from 0.044 to 0.030 of its units, closer than its
 * 60 mm tubes allow. So each pair of struts (without a common node) at least D apart at the
 * input (options.min_strut_distance) that the step could bring closer than D gets a row of
 * the step LP, its distance linearised: dist + grad . d >= D; a step whose exact distances
 * still fall under D (by more than TG_TOL_STRUT_GAP: the rows are exact to second order)
 * is rejected like one that lowers the ratio. "At least D at the input" is to that same
 * slack, so that balancing a balanced shape again holds what the first run held. Insertion
 * angles alike (the demo's arch: two
 * cables from 20.3-21 to 19.2-19.7 degrees to their strut's axis, fab's low_insertion),
 * when asked (options.min_insertion_deg = A): every (strut end, cable) pair at or above A
 * at the input that a step could take under A gets a row |cos| + grad . d <= cos A, and a
 * step ending more than TG_TOL_INSERTION under is rejected. Measured on 53 of CGAL's sample
 * meshes (design's defaults): watching distances at 0.01 of the diagonal, 43 balanced to
 * 1 % or more and 43 behave rigidly under simulate's load (51 and 44 unwatched); watching
 * 20 degrees too, 32 and 34 (11 collapse, 3 unwatched): so distances are watched by default
 * and angles on request.
 * Every choice is deterministic (no random draw but the test's objective).
 * Status: TG_ERR_INVALID for bad options, an input that is not first-order rigid or has
 * no self-stress with every cable in tension; solver and interrupt statuses pass through.
 */
#ifndef TG_BALANCE_H
#define TG_BALANCE_H

#include <stdint.h>
#include "structure.h"

/* Default budget: the largest move of a coordinate, a fraction of the diagonal (the node's
 * Euclidean move up to sqrt(3) times it). */
#define TG_BALANCE_BUDGET 0.02
/* Trust radius below which the iteration stops (fraction of the diagonal). */
#define TG_BALANCE_MIN_STEP 1e-6
/* First trust radius (fraction of the diagonal): form-finding's default step. */
#define TG_BALANCE_FIRST_STEP 0.002
/* Limits of one LP solve (GLPK, then Clp cold): simplex iterations per row + column, and
 * seconds when lp_time_limit is 0. GLPK's primal simplex cycled for minutes on the
 * linearised LP of a 24-node structure; a normal solve takes a few hundred iterations. */
#define TG_BALANCE_LP_ITERATIONS_PER_ROW 20
#define TG_BALANCE_LP_SECONDS 10.0
/* Default target ratio: five times fab's low_tension threshold (TG_TOL_LOW_TENSION), so
 * that hand tensioning leaves no cable slack, while the nodes move only as far as that
 * needs (measured on the arch design: 6 iterations and Delta 0.023 to reach 6.1 %, against
 * 14.5 % at the budget's limit, Delta 0.035, where fab found two more hole clashes). */
#define TG_BALANCE_TARGET 0.05
/* Default iteration limit (each: two LPs of the structure's size). */
#define TG_BALANCE_ITERATIONS 300
/* Restarts in the other linearisation mode (balance.c) after the trust radius collapsed,
 * and the relative gain below which a run, or a window of TG_BALANCE_WINDOW iterations,
 * counts as no progress. */
#define TG_BALANCE_RESTARTS 3
#define TG_BALANCE_GAIN 1e-3
#define TG_BALANCE_WINDOW 50
/* Default strut distance kept (fraction of the diagonal): connect's (the paper's) minimal
 * distance between struts. */
#define TG_BALANCE_STRUT_DISTANCE 0.01

typedef struct tg_balance_progress {
    int iteration, accepted;
    double ratio, radius; /* current ratio, trust radius (fraction of the diagonal) */
} tg_balance_progress;

typedef struct tg_balance_options {
    double budget;      /* max move of a coordinate, fraction of the diagonal; 0 =
                           TG_BALANCE_BUDGET */
    double target;      /* stop once the ratio reaches it; 0 = TG_BALANCE_TARGET, 1 = as high
                           as it goes */
    int max_iterations; /* 0 = TG_BALANCE_ITERATIONS */
    uint64_t seed;      /* the final first-order test's objective */
    /* Struts kept apart (model units): no two struts at least this far apart at the input
     * end closer (0 = TG_BALANCE_STRUT_DISTANCE of the diagonal; pairs already closer are
     * not watched); < 0 = distances are not watched. */
    double min_strut_distance;
    /* Insertion angle kept (degrees, in [0, 90); fab.h: the acute angle between a cable and
     * the axis of a strut at its node): no cable at or above it at the input ends under it
     * (one already under it is not watched); 0 = not watched (the default: watching fab's
     * 20 degrees cost more designs their balance than the holes were worth, above). */
    double min_insertion_deg;
    double lp_time_limit;
    tg_interrupt_flag *interrupt;
    void (*progress)(void *ctx, const tg_balance_progress *p); /* may be NULL */
    void *progress_ctx;
} tg_balance_options;

typedef struct tg_balance_result {
    tg_structure shape;
    double ratio_before, ratio_after;
    int iterations, accepted, restarts;
    int rigid;           /* the returned shape is first-order rigid (the input must be) */
    int backtracked;     /* the last iterate was not rigid: an earlier one was returned */
    double delta, Delta; /* mean / max node displacement from the input, fraction of diag */
    /* smallest distance between two struts without a common node, model units, of the
     * input and the result (NaN when there is no such pair), and the one kept (0: none) */
    double strut_distance_before, strut_distance_after, strut_distance_kept;
    int strut_distance_unwatched; /* pairs closer than the kept distance at the input */
    /* smallest insertion angle (degrees; NaN: no cable at a strut) of the input and the
     * result, the limit kept (0: none), and how many (strut end, cable) pairs were under it
     * at the input (not watched) */
    double insertion_before, insertion_after, insertion_kept;
    int insertion_unwatched;
    double seconds;
} tg_balance_result;

tg_status tg_balance(const tg_structure *s, const tg_balance_options *opt, tg_balance_result *out,
                     tg_error *err);
void tg_balance_result_free(tg_balance_result *r);

/* meta.balance as JSON text (malloc'd). Measured time is "seconds". */
char *tg_balance_meta_json(const tg_balance_result *r, const tg_balance_options *opt);

#endif
