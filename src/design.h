/* design.h: the whole pipeline of paper Sec. 4: connectivity finding (Sec. 5.1) ->
 * form-finding (Sec. 5.3), with connectivity revision when it fails (Sec. 5.3) ->
 * geometric constraints when any are given (Sec. 5.4, constrain.h) -> simplification
 * (Sec. 5.5; by criterion stress, a shape without a certified stress at the balancing
 * target is balanced first: TG_DESIGN_PREBALANCE_TARGET) -> balancing (balance.h, on by
 * default, balance = 0 turns it off: the smallest cable tension raised by small node moves;
 * after simplification, since removals change the stresses; when it falls short of its
 * target, the balance fallback tries the stress route: tg_design_options.no_balance_fallback).
 * Balancing is not the paper's (its Sec. 6.1 validates prestress after the fact), but a
 * simplified design is barely rigid: most of them collapse under simulate's load unbalanced
 * and stand balanced (README). Each balancing's budget is capped so that no node ends
 * farther than form-finding's tolerance from its seed (balancing never takes
 * result.Delta_final beyond tau).
 * Constraints come before simplification, as in the paper's
 * Fig. 10: a simplified structure is barely rigid and form-finding has few cables left to work
 * with.
 *
 * In:  a mesh or point cloud (tg_mesh, as tg_connect takes it) and tg_design_options (the
 *      options of every stage; valid when set by tg_design_options_default).
 * Out: tg_design_result: the final structure (owned by the result; tg_design_result_free),
 *      the verdict (stable, or the stage that failed and why) and the figures of every
 *      stage. "No stable design" is an answer (TG_OK, stable = 0), not a failure.
 *      On a failure (any other status) the result owns no memory.
 *
 * Connectivity revision, macro iteration m (Sec. 5.3): the strut choice T failed to
 * form-find. Every cable gets a coincident dummy strut (cable + strut on one pair = a
 * bar), which is trivially rigid when the graph is; dummies are removed in a seeded random
 * order, and the shortest prefix T_R of that order whose removal makes form-finding fail
 * becomes the ILP constraint of Eq. 7: sum_{e in T_R} v_e >= 1. The paper removes the
 * dummies one at a time with a form-finding step each; here the failing prefix is found by
 * bisection on its length (each probe form-finds from P_0), about log2 |C| form-findings
 * per macro iteration instead of up to |C|. The same guarantee holds: the probe with T_R
 * removed failed and the one with T_R minus its last member succeeded, so the constraint
 * excludes the failing choice. When even all dummies in place (the bare graph as bars)
 * cannot be made rigid, no strut choice can help and revision stops with that reason.
 *
 * Removal order (revision_order). The paper does not say in which order the dummies go.
 * With a random order the failing prefix T_R is most of the cables (arch at tolerance 0.02:
 * 219-235 of 236), so Eq. 7 hardly constrains the ILP. TG_REVISION_FLEX_FIRST puts first
 * the dummies on the cables that a flex of the failed choice at P_0 slackens: those bars
 * are what blocks that flex, so removing them is the likeliest way to fail early. The flex
 * is the sparsest of a few LP samples, maximising g.d plus a multiple of the total cable
 * strain (which is <= 0 on a flex) so that few cables go slack. When the prefix of those
 * dummies fails, T_R is within it; otherwise bisection continues into the random rest, so
 * the guarantee above is unchanged. Measured (38 random clouds of 12-20 points, --knn 8,
 * tolerance 0.02-0.1, whose first choice fails; 6 revisions at most): the median first
 * |T_R| fell from 61 to 43 (of about 50-100 cables), but the rescues did not rise: 11 of
 * 38 with flex-first, 12 of 38 random (a first variant without the strain term, on 41:
 * median 49 against 62, 13 rescues each); on the test cloud tests/data/revision_cloud12.xyz,
 * 16 against 49 of 50, both rescued after one revision. On the arch and the hyper-cube
 * with tight tolerances the slackened set alone stayed stable and T_R
 * stayed at 205-260, no rescue either way. It costs up to 48 small LP solves per macro
 * iteration. Known failure: on the torus example at --tolerance 0.01 with
 * --revision-order flex, the second macro iteration's bisection reached a probe whose
 * first-order LP GLPK did not finish in minutes (a cold solve, the fallback of
 * tg_flex_lp_maximise_retry, which has no time limit; a per-probe limit alone does not
 * help for that reason); the random order finished that case in 1 s. So it is an option,
 * not the default. The paper's sequential removal (one
 * dummy per step, form-finding from the current shape) was not tried.
 */
#ifndef TG_DESIGN_H
#define TG_DESIGN_H

#include <stdint.h>
#include "balance.h"
#include "connect.h"
#include "constrain.h"
#include "formfind.h"
#include "prepare.h"
#include "simplify.h"
#include "stability.h"

typedef enum tg_revision_order {
    TG_REVISION_RANDOM,    /* a seeded random order (the paper leaves the order open) */
    TG_REVISION_FLEX_FIRST /* first the cables a sparse flex of the failed choice slackens */
} tg_revision_order;

/* Simplification by criterion stress needs a certified strictly proper stress to start
 * from; a form-found shape just inside the rigid region often has none (the bench's
 * 84-seed arch: smallest tension 6e-9 of the largest). design then balances it first
 * (balance.h, the design's budget) to this smallest-tension ratio, or to 100 times the
 * criterion's own ratio when that is more: the certificate uses the stress of least total
 * force, less even than balance's, and measured on that arch a balanced ratio of 2.6e-4
 * (5 s) gave a certified stress at 1e-8. */
#define TG_DESIGN_PREBALANCE_TARGET 1e-4
/* The balance fallback (tg_design_options): the stress route simplifies keeping a
 * certified stress with every cable tension at least this fraction of the largest, or a
 * tenth, a hundredth... of it down to the _MIN when the balanced form-found shape has
 * none at that ratio. Measured (CGAL's eight, fandisk, hand, mushroom at 30 seeds, the
 * shipped hypercube): balancing the form-found shape reaches 0.2-0.6 %, where 1e-3
 * certifies and 1e-2 does not; simplified at 1e-3 they balance to 3.6-7 %, against
 * 3e-7 % to 2.9 % from the paper's simplification. */
#define TG_DESIGN_FALLBACK_STRESS_RATIO 1e-3
#define TG_DESIGN_FALLBACK_STRESS_RATIO_MIN 1e-6
/* The seed fallback to fewer seeds (tg_design_options) stops above this count. */
#define TG_DESIGN_FALLBACK_MIN_SEEDS 8

/* A long form-finding or simplification reports through progress at most this often. */
#define TG_DESIGN_PROGRESS_SECONDS 5.0

typedef struct tg_design_options {
    /* A mesh input is prepared first (prepare.h: repaired unless prepare.no_repair, then
     * decimated to prepare.seeds vertices when it has more; even_count follows connect.odd:
     * set for TG_ODD_REFUSE). A point cloud (connect.cloud) is thinned to prepare.seeds
     * points when it has more (tg_cloud_subsample; prepare.decimated_from in the result)
     * and gets no seed fallback.
     * Seed fallback (unless no_seed_fallback; only when decimation ran and no node groups
     * are given, their indices being the decimated mesh's): at the density asked for, the
     * shape may have parts no strut can reach inside the mesh (connect finds no admissible
     * matching: its infeasible_stage 0, 1 or 4, the matching, the hull edges or a cutting
     * plane), or too few edges for rigidity there (sparse_graph). More seeds put more of them
     * into those parts: the input is decimated again to 4/3 as many, twice at most (measured
     * on CGAL's sample meshes at 30 seeds: elk, anchor, pinion, cow; homer, pinion).
     * A mesh used at its full count (no decimation ran) cannot get more seeds; there the
     * fallback goes the other way when connect finds no admissible struts (stage 0, 1 or 4)
     * or no solution within its ILP limits, or the graph is too sparse (sparse_graph; CGAL's
     * u.off, 86 vertices, a node with 3 members): decimated to 3/4 as many, twice at most, never
     * below TG_DESIGN_FALLBACK_MIN_SEEDS. Fewer seeds make every hop longer, so struts reach
     * across more of the cutting planes, and the ILP is smaller (CGAL's blob and blob-closed,
     * 138/140 vertices: stage 4 at the full count, struts found at 104). When no strut
     * choice form-finds (revisions_failed), decimated or not, the fallback goes to fewer
     * seeds too: every node gets more room and a thin part fewer nodes (CGAL's elephant and
     * bunny00 at 30 seeds fail all 20 revisions, design at 22-24; elephant at 40 fails). */
    tg_prepare_options prepare;
    int no_seed_fallback;
    /* Cone fallback (unless no_cone_fallback; only when connect.cone_weight > 0): the
     * cone penalty's strut choice is tried first, without revision; when it gives no stable
     * design past connect (form-finding or the constraints fail, the graph being rich
     * enough: not sparse_graph; not a failure of simplification, balancing or the check),
     * the same seeds are designed again with the likelihood
     * alone (cone_weight 0, the paper's objective) and the revisions of Sec. 5.3, before any
     * seed fallback. The cone penalty moves struts into their cones, which on most meshes
     * shortens form-finding; on some (thin slabs pushed apart by the distance fallback,
     * CGAL's blade and polygon_mesh; camel, whose revisions find a choice at cone weight 0
     * only) the paper's path is the one that works (README "Equilibrium cone").
     * A first try whose penalty lowered no likelihood (connect's cone_penalised 0) is the
     * paper's design and goes on with its revisions instead of being made twice.
     * result.cone_fallback says so. With no_cone_fallback the cone weight is used
     * throughout, revisions included. */
    int no_cone_fallback;
    tg_connect_options connect;
    tg_formfind_options formfind;
    tg_simplify_options simplify;
    /* Sec. 5.4 (none when the set is empty and keep_strut_distance is 0). Node indices are
     * the design's, i.e. the seeds of connect (a mesh's vertices in order, after the
     * odd-count repair). keep_strut_distance: the minimal strut distance connect used
     * (its resolved threshold) is enforced again on the form-found shape, unless
     * constraints.min_strut_distance is set. Shape groups without a shape_ref keep the
     * seeds' shape (the input before form-finding). constrain.seed is replaced by seed. */
    tg_constraint_set constraints;
    int keep_strut_distance;
    /* Distance fallback (default on; no_distance_fallback = 1 turns it off): when connect
     * finds the ILP infeasible because of the minimal strut distance alone (its
     * infeasible_stage 2, typical of grid-like seeds whose admissible struts cross
     * exactly), the struts are chosen without it and form-finding is followed by the
     * constrain stage with that distance (result.distance_fallback says so). */
    int no_distance_fallback;
    tg_constrain_options constrain;
    int balance; /* run balance.h after simplification (tg_design_options_default: 1) */
    tg_balance_options balance_options; /* its seed is replaced by seed */
    /* Balance fallback (unless no_balance_fallback; only with balance, criterion rigid and no
     * geometric constraint but the strut distance, which balancing keeps itself, balance.h; it
     * knows nothing of the others): the paper's simplification keeps as few cables as rigidity
     * needs, and the one self-stress such a structure often has can leave a cable so near zero that
     * balancing's local steps cannot raise it (the linearised stress is right only within 1e-6 of
     * the diagonal there: CGAL's hand at 30 seeds stays at 3e-7 %). When the balanced design's
     * smallest tension stays under balancing's target (balance_options, default TG_BALANCE_TARGET),
     * or balancing cannot start (the simplified design has no self-stress with every cable in
     * tension, or is not first-order rigid by balancing's check: CGAL's points.xyz, a margin of
     * 1e-9 that the final check does not certify), the stress route runs: the form-found shape is
     * balanced (its many cables leave the stress room), simplified by criterion stress at
     * TG_DESIGN_FALLBACK_STRESS_RATIO (every removal keeps a certified stress), and balanced again;
     * its result is kept when its smallest tension is larger. */
    int no_balance_fallback;
    int max_revisions; /* macro iterations of the revision: 0 = 20, < 0 = none */
    int no_simplify;
    tg_revision_order revision_order; /* which dummies go first (default random) */
    uint64_t seed; /* the revision's removal order (the stages keep their own seeds) */
    tg_interrupt_flag *interrupt;
    /* stage: "connect", "formfind", "revise", "constrain", "simplify", "balance", "check";
     * the library never prints */
    /* stage lines, and a long stage's own progress at most once every
     * TG_DESIGN_PROGRESS_SECONDS (may be NULL) */
    void (*progress)(void *ctx, const char *stage, const char *message);
    void *progress_ctx;
    double progress_seconds; /* 0 = TG_DESIGN_PROGRESS_SECONDS */
} tg_design_options;

void tg_design_options_default(tg_design_options *o);

typedef struct tg_design_result {
    int stable;
    const char *failed_stage; /* NULL on success: "connect", "formfind", "revise", "constrain",
                                 "simplify", "check" */
    char why[768];
    /* The failure lies in the graph, not in the strut choice (form-finding's too-few-members
     * or low-degree verdict, or revision finding even the all-bar graph flexible): more
     * seeds or a larger --hops/--knn, not more revisions, can help (the CLI's seed
     * fallback acts on it). */
    int sparse_graph;
    /* Every strut choice revision found failed form-finding (max_revisions reached, or the
     * revision constraints left the ILP infeasible): fewer seeds may help (seed fallback). */
    int revisions_failed;
    /* connect's density cap (tg_connect_options.max_edges_per_node) had reduced the hops and
     * that graph was too sparse: the design was made again at the hops asked for */
    int density_cap_undone;
    tg_structure structure; /* the final design (on failure: the last shape reached) */
    /* input preparation (mesh inputs): the report of the try kept, the seeds asked for and
     * used (prepare.seeds; they differ after a seed fallback), the fallback's tries and the
     * first try's reason for it */
    tg_prepare_report prepare;
    int seeds_requested, seeds_used, seed_tries;
    int seed_fallback_fewer; /* the fallback went to fewer seeds (the full count failed) */
    char seed_fallback_why[768];
    /* the cone fallback ran (the result is the cone_weight 0 design's); why: the failure
     * with the cone penalty */
    int cone_fallback;
    char cone_fallback_why[768];
    /* connect (of the accepted strut choice) */
    int seeds, edges_kept, struts, cables_connect;
    double ilp_gap;
    /* form-finding of the accepted choice */
    int formfind_iterations;
    double delta, Delta;
    /* the same metrics of the design's final nodes against form-finding's P_0 (the seeds),
     * over its l_0: form-finding's plus the geometric constraints' and balancing's moves */
    double delta_final, Delta_final;
    /* the final design's two closest struts without a common node: their axis distance
     * (model units; INFINITY when there is no such pair) and indices. The paper's pipeline
     * holds connect's strut distance at the seeds only: form-finding moves struts freely
     * (measured: under 0.001 of the diagonal on 30 of 82 CGAL meshes at the defaults) */
    double closest_struts;
    int closest_a, closest_b;
    /* revision */
    int revisions;          /* macro iterations done */
    int revision_formfinds; /* probes over all macro iterations */
    int cover_sizes[64];    /* |T_R| of the first 64 macro iterations */
    /* geometric constraints (when asked for) */
    int distance_fallback;    /* connect ran again without the minimal strut distance */
    double fallback_distance; /* that distance (model units), enforced by constrain */
    /* connect's diagnosis of that first run: two seeds closer than the distance (connect.h
     * close_seed_*), else -1, -1, 0; a failed push-apart then names them in why */
    int fallback_close_a, fallback_close_b;
    double fallback_close_distance;
    int constrained;               /* the stage ran */
    tg_constrain_result constrain; /* its figures (the shape is not kept: see structure) */
    double constrain_distance;     /* the minimal strut distance enforced (model units), 0 none */
    /* balancing (when asked) */
    int balanced;
    char balance_skipped[320]; /* why balancing was skipped or not kept (no tension stress to
                                  start from; the balanced shape broke the constraints) */
    double ratio_before, ratio_after, balance_Delta;
    /* what balancing kept (balance.h): the strut distance (model units, 0 none), the
     * insertion angle (degrees, 0 none) and how many pairs of struts, and of (strut end,
     * cable), were under them before balancing (not watched) */
    double balance_strut_distance, balance_insertion;
    int balance_distance_under, balance_insertion_under;
    /* criterion stress (simplify.h) without a certified stress in the form-found shape, or
     * with one only below the balancing target (TG_DESIGN_PREBALANCE_TARGET, or 100 times
     * the criterion's ratio): balanced first, to that target (its time counts as
     * balance's) */
    int prebalanced;
    double pre_ratio_before, pre_ratio_after, pre_Delta;
    /* the balance fallback (tg_design_options): 0 not run, 1 run and not kept (why says
     * why), 2 kept (the simplification and balancing above are the stress route's, and
     * prebalanced is set) */
    int balance_fallback;
    char balance_fallback_why[400];
    double fallback_rigid_ratio;       /* the paper's simplification, balanced */
    int fallback_unbalanced;           /* ... could not be balanced at all (ratio 0): why it ran */
    double fallback_target;            /* the balancing target it fell short of */
    double fallback_ratio;             /* the stress route's, balanced (0: not reached) */
    double fallback_min_tension_ratio; /* the criterion's ratio it used */
    double seconds_balance_fallback;   /* the route's time (within simplify's and balance's) */
    /* simplification */
    int cables_final;
    tg_simplify_stop simplify_stopped; /* its budget fired (simplify.h) */
    int simplify_untested;             /* cables it kept untested because of that */
    int checked; /* the final check ran: cls is its verdict (else cls means nothing) */
    tg_stability_class cls;
    /* The final check's item 4 (stability.h, tension_ratio): the smallest cable tension over
     * the largest in the fabrication self-stress; NaN without a check or such a stress. The
     * paper's route leaves it tiny (the shipped arch 2e-4: such a structure is slack once
     * built and collapses in simulation), balancing raises it. */
    double tension_ratio;
    double seconds_prepare; /* repair and decimation, every try */
    double seconds_connect, seconds_formfind, seconds_revise, seconds_constrain, seconds_simplify,
        seconds_balance, seconds_check;
    /* Tries the seed and cone fallbacks set aside (their connect, form-finding and
     * revisions; not their repair and decimation, which are in seconds_prepare): the stage
     * seconds above are the kept try's alone, so without this a total of 66 s could show
     * stages summing to 0.3 s (CGAL's elephant: 20 failed revisions at 30 seeds). */
    double seconds_set_aside;
    double seconds_total;
    /* the connectivity result of the accepted (or last) strut choice, owned */
    tg_connect_result connect;
} tg_design_result;

/* `out` is overwritten; on TG_OK free it with tg_design_result_free (on a failed call it
 * holds nothing). */
tg_status tg_design(const tg_mesh *in, const tg_design_options *opt, tg_design_result *out,
                    tg_error *err);
void tg_design_result_free(tg_design_result *r);

/* The summary's word on the prestress (the final check's tension_ratio): NULL when there is
 * nothing to say (no check, no such stress, or a ratio of at least TG_TOL_LOW_TENSION),
 * else a static sentence: under 1 % fab warns low_tension and balancing raises it (unless
 * it ran, or ran and was not kept: balance_skipped); at 0 no self-stress keeps every cable
 * in tension and balancing cannot start (balance.h), so the advice is another seed. */
const char *tg_design_prestress_advice(const tg_design_result *r);

/* meta.design as JSON text (malloc'd): every parameter, the seeds and the figures. */
char *tg_design_meta_json(const tg_design_result *r, const tg_design_options *opt);

#endif
