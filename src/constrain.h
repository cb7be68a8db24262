/* constrain.h: geometric constraints, paper Sec. 5.4: make a stable tensegrity adhere to
 * auxiliary geometric conditions while keeping it stable.
 *
 * In:  a validated tg_structure (normally stable), tg_constraint_set and options (not
 *      modified; the caller owns them).
 * Out: tg_constrain_result: the final shape (owned by the result, tg_constrain_result_free),
 *      the verdicts, the residuals before and after, the rounds.
 *
 * Constraints (every length in model units; residuals as fractions of l_0, the input's
 * bounding-box diagonal):
 *  - min_strut_distance D: every two struts at least D apart (segment distance);
 *  - planar groups: the nodes of each group (>= 4) on one plane (their least-squares plane);
 *  - shape groups: the nodes of each group (>= 2) keep the shape they have in the reference
 *    (shape_ref, e.g. the original mesh before form-finding; default the input), up to a
 *    rigid motion (the best rigid alignment of the reference group, Horn's quaternion);
 *  - forbidden: a closed mesh no node and no member may enter (the zones of Sec. 5.1).
 * Algorithm (Sec. 5.4): alternate
 *  1. constraint projection, local-global in the manner of ShapeUp (Bouaziz et al. 2012):
 *     local: each constraint proposes target positions for its nodes (the projection of the
 *     nodes onto the group's plane; the aligned input shape; the two struts' closest points
 *     pushed apart to D, the push shared by the end points by their barycentric weights;
 *     a node inside the zone moved to the closest surface point, a member through it moved
 *     by the push that takes its deepest sample out); global: every node moves to the mean
 *     of its targets and its current position (a proximal step, so a node no constraint
 *     names stays, and the moves are small). Repeated until every residual is under half
 *     the tolerance or max_projection_iterations;
 *  2. the first-order test (Sec. 5.2) of the projected shape: rigid and every residual
 *     within the tolerance: done. Otherwise form-finding (formfind.h, Sec. 5.3) from the
 *     projected shape recovers stability and the next round projects its result;
 *  until done or max_rounds (the paper: fewer than 5 rounds in all its experiments; not
 *  guaranteed to converge). When the rounds stall (TG_CONSTRAIN_STALL_ROUNDS without
 *  TG_CONSTRAIN_PROGRESS) with a strut pair too close, the following rounds push each pair
 *  that form-finding left too close farther than D (constrain.c, strut_overshoot) until
 *  they stall again; result.overshoot_round says from when. A form-finding result that
 *  meets every constraint ends the rounds too. Not done: result.satisfied or result.stable is 0 (an
 * answer, status TG_OK) and the shape is the last stable one found (or the input). A structure that
 * already satisfies every constraint and is rigid comes back bit for bit after 0 rounds. A member's
 * depth in the zone: the deepest of TG_CONSTRAIN_SAMPLES points of every piece of it between
 * surface crossings (tg_geom_segment_deepest), so that a member clipping a corner is seen however
 * short the clipped piece. Status: TG_ERR_INVALID for bad constraints (index out of range, a group
 * too small, a negative or non-finite distance, an open mesh as zone); solver/interrupt statuses
 * pass.
 */
#ifndef TG_CONSTRAIN_H
#define TG_CONSTRAIN_H

#include <stdint.h>
#include "formfind.h"
#include "mesh.h"
#include "structure.h"

/* Default rounds. The paper needed fewer than 5; here a form-found 56-seed arch (478
 * cables) with struts pushed from 5e-5 to 0.015 of the diagonal apart took 24 (each round's
 * form-finding gives back part of the gap: 0.0116, 0.0093 at round 5, 0.0050 at 10, 0.0024
 * at 20), the shipped examples 1 to 10. */
#define TG_CONSTRAIN_ROUNDS 40
/* Stop early when the worst residual after form-finding has not fallen by this fraction
 * in this many rounds (constraints that contradict stability: every face of the hypercube
 * in the mesh's shape, the mesh itself being unstable). */
#define TG_CONSTRAIN_PROGRESS 0.01
#define TG_CONSTRAIN_STALL_ROUNDS 5
/* Sample points per inside piece of a member (forbidden zone). */
#define TG_CONSTRAIN_SAMPLES 15

typedef struct tg_node_groups {
    int n_groups;
    const int *start; /* group g is nodes[start[g] .. start[g+1]-1] */
    const int *nodes;
} tg_node_groups;

typedef struct tg_constraint_set {
    double min_strut_distance; /* 0 = none */
    int strut_count;           /* it applies to struts 0..strut_count-1; 0 = to all */
    tg_node_groups planar;
    tg_node_groups shape;
    const double *shape_ref;  /* 3n positions the shape groups keep; NULL = the input's */
    const tg_mesh *forbidden; /* closed mesh, or NULL */
} tg_constraint_set;

typedef struct tg_constrain_progress {
    int round;
    const char *step; /* "projection" or "formfind" */
    double residual;  /* worst residual after the step (fraction of l_0) */
    int rigid;        /* projection: the projected shape is first-order rigid */
    int iterations;   /* projection iterations or form-finding steps */
} tg_constrain_progress;

typedef struct tg_constrain_options {
    double tolerance;              /* residual allowed, fraction of l_0; 0 = TG_TOL_CONSTRAINT */
    int max_rounds;                /* 0 = TG_CONSTRAIN_ROUNDS */
    int max_projection_iterations; /* 0 = 2000 */
    tg_formfind_options formfind;  /* the form-finding steps; its seed is replaced by seed */
    uint64_t seed;
    tg_interrupt_flag *interrupt;
    void (*progress)(void *ctx, const tg_constrain_progress *p); /* may be NULL */
    void *progress_ctx;
} tg_constrain_options;

typedef struct tg_constraint_residuals {
    double strut_gap;          /* max(0, D - smallest strut distance) / l_0 */
    double min_strut_distance; /* smallest strut-to-strut distance / l_0 (NaN: < 2 struts) */
    double planarity;          /* largest distance of a node from its group's plane / l_0 */
    double shape;      /* largest distance of a node from its aligned input position / l_0 */
    double zone_depth; /* deepest node or member sample inside the zone / l_0 */
    int zone_members;  /* members whose deepest point in the zone is deeper than the tolerance */
    int zone_nodes;    /* nodes deeper inside it than the tolerance */
    double worst;      /* max of strut_gap, planarity, shape, zone_depth */
} tg_constraint_residuals;

typedef enum tg_constrain_reason {
    TG_CONSTRAIN_DONE,            /* satisfied and stable */
    TG_CONSTRAIN_MAX_ROUNDS,      /* rounds exhausted */
    TG_CONSTRAIN_FORMFIND_FAILED, /* form-finding found no stable shape within its tolerance */
    TG_CONSTRAIN_STALLED /* TG_CONSTRAIN_STALL_ROUNDS rounds without TG_CONSTRAIN_PROGRESS */
} tg_constrain_reason;

const char *tg_constrain_reason_name(tg_constrain_reason r);

typedef struct tg_constrain_result {
    int satisfied; /* every residual within the tolerance */
    int stable;    /* first-order rigid (Sec. 5.2) */
    tg_constrain_reason reason;
    tg_structure shape;
    tg_constraint_residuals before, after;
    int rounds, projection_iterations, formfind_iterations;
    /* The round from which strut pairs left too close were pushed farther than the distance
     * (strut_overshoot in constrain.c: after the plain rounds stalled); 0 = not needed. */
    int overshoot_round;
    double delta, Delta; /* mean and max node displacement from the input / l_0 */
    double seconds;
} tg_constrain_result;

tg_status tg_constrain(const tg_structure *s, const tg_constraint_set *c,
                       const tg_constrain_options *opt, tg_constrain_result *out, tg_error *err);
void tg_constrain_result_free(tg_constrain_result *r);

/* The checks tg_constrain makes of c alone (distance, group sizes, node indices in
 * 0..n_nodes-1, no node twice; TG_ERR_INVALID with the same messages), for a caller that
 * knows the node count before it has the structure (design, before connect). */
tg_status tg_constraint_set_check(const tg_constraint_set *c, int n_nodes, tg_error *err);

/* The residuals of shape p (3n, the structure's numbering) against c (shape groups against
 * c->shape_ref, or s's own positions without one; zone counts at TG_TOL_CONSTRAINT). For
 * tests. */
tg_status tg_constraint_residuals_of(const tg_structure *s, const double *p,
                                     const tg_constraint_set *c, tg_constraint_residuals *out,
                                     tg_error *err);

/* The best rigid motion y = R x + t (R row-major) taking the reference points onto the
 * current ones (least squares, Horn's quaternion): points idx[0..m-1] of ref and cur (3 per
 * point; idx NULL = 0..m-1). rms (may be NULL) gets the root-mean-square residual. */
tg_status tg_rigid_align(const double *ref, const double *cur, int m, const int *idx, double R[9],
                         double t[3], double *rms, tg_error *err);

/* meta.constrain as JSON text (malloc'd). */
char *tg_constrain_meta_json(const tg_constrain_result *r, const tg_constraint_set *c,
                             const tg_constrain_options *opt);

#endif
