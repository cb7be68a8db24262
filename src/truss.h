/* truss.h: removing tension from a truss, paper Sec. 6.2: given a truss (welded struts that
 * may share nodes), find a small set of cables that keeps it stable when the struts carry
 * compression only and the cables all the tension.
 *
 * In:  a tg_structure validated with allow_impure (its struts are the truss; cables it
 *      already has are kept as candidates), tg_truss_options (not modified).
 * Out: tg_truss_result: the candidate counts, the verdict with every candidate, and, when
 *      that is stable, the simplified structure (nodes and struts copied bit for bit). The
 *      result owns its arrays (tg_truss_result_free). The caller owns what it passes.
 *
 * Steps (the paper: "initialize a graph by adding cables between the endpoints of the
 * struts (Section 5.1), and then perform a step of structure simplification (Section 5.5)"):
 *  1. candidates: every node to its knn nearest nodes (Sec. 5.1's k-closest), or, with
 *     hops > 0, every node pair joined by a path of at most hops struts; a pair that is a
 *     strut is no cable. The input's own cables join them.
 *  2. pruning, since a cable must be buildable: a candidate closer than `clearance` to a
 *     strut it does not share a node with (it would cross or rub the tube: on a planar
 *     panel the other diagonal of a braced square crosses the strut), or to a node it does
 *     not end at (it would run through a joint), or going through the collision mesh
 *     (geom_cgal.h, tg_geom_segment_hits: the paper's free passage through the bridge).
 *     Brute force over candidates x struts (connect.c's segment distance).
 *  3. the first-order test of Sec. 5.2 (tg_stability_check, first order only, options.seed)
 *     on the truss with every surviving candidate. Flexible: result.stable = 0 and why says
 *     so (more candidates may help, or the struts admit a motion no cable can stop). It is
 *     an answer, not a failure: status TG_OK.
 *  4. simplification (simplify.h, options.simplify, verify_check_seed set to options.seed
 *     so that `check --seed` of the result agrees).
 * Positions never move: a truss is built as given (no form-finding).
 * Status: TG_ERR_INVALID for bad options or a structure without struts; solver and
 * interrupt statuses pass through.
 */
#ifndef TG_TRUSS_H
#define TG_TRUSS_H

#include <stdint.h>
#include "mesh.h"
#include "simplify.h"
#include "structure.h"

/* Default candidates per node (measured on `gen bridge`: with 6 per node a 6-panel bridge is
 * flexible, from 10 on it is stable; the simplified cable count hardly depends on it). */
#define TG_TRUSS_KNN 12

typedef struct tg_truss_options {
    int knn;          /* 0 = TG_TRUSS_KNN; ignored when hops > 0 */
    int hops;         /* > 0: candidates by strut paths instead of nearest neighbours */
    double clearance; /* absolute, model units; < 0 = TG_TOL_TRUSS_CLEARANCE x bbox diagonal */
    const tg_mesh *collision; /* closed or open obstacle; NULL = none */
    uint64_t seed;
    tg_simplify_options simplify; /* its seed is replaced by seed; progress passes through */
    void (*progress)(void *ctx, const char *stage, const char *message); /* may be NULL */
    void *progress_ctx;
} tg_truss_options;

void tg_truss_options_default(tg_truss_options *o);

typedef struct tg_truss_result {
    int candidates;   /* pairs proposed, the input's cables included */
    int input_cables; /* of which the input already had */
    int pruned_clearance, pruned_collision;
    int cables_tested;           /* candidates that survived the pruning */
    double clearance;            /* the clearance used, model units */
    int stable;                  /* 1: stable with every survivor; shape is the result */
    double flex_lp_value;        /* the first-order LP value of that test */
    char why[512];               /* when not stable */
    tg_simplify_result simplify; /* valid when stable */
    double seconds_candidates, seconds_check, seconds;
} tg_truss_result;

tg_status tg_truss(const tg_structure *truss, const tg_truss_options *opt, tg_truss_result *res,
                   tg_error *err);
void tg_truss_result_free(tg_truss_result *r);

/* Step 2's test, shared with support.h: 1 when candidate cable e is shorter than
 * max(r, min_len) or comes within r of one of the first n_struts struts of s or of a node
 * it does not end at (struts and nodes sharing an end with e do not count). */
int tg_cable_too_close(const tg_structure *s, int n_struts, tg_pair e, double r, double min_len);

/* meta.truss as JSON text (malloc'd): the parameters and the counts above. */
char *tg_truss_meta_json(const tg_truss_result *r, const tg_truss_options *opt);

#endif
