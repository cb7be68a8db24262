/* support.h: a tensegrity support structure for an installation, paper Sec. 6.2: a few
 * struts and cables that hold a set of rigid objects in mid-air, in a prescribed
 * arrangement, by cables between their attachment points and the strut ends only.
 *
 * In:  a tg_support_scene (objects, each with the attachment points where cables can be
 *      secured and, optionally, a triangle mesh of its volume), tg_support_options (not
 *      modified). The caller owns both.
 * Out: tg_support_result (owns its arrays; tg_support_result_free, needed only after
 *      TG_OK: a failed call leaves nothing allocated): the verdict and, when
 *      stable, the design: nodes are every object's attachment points, object by object,
 *      then the two ends of each strut, then the virtual nodes (below); struts are the n_struts
 * real ones first, then one virtual strut per pair of attachment points of an object; cables are
 * the virtual cables on those same pairs first, then the real cables. A virtual strut and cable on
 * one pair are a bar (they carry either sign): the paper's way to make an object rigid. Also: each
 * object's rigid motion, the strut layout, the counts.
 *
 * Method (the paper's, steps numbered as in support.c):
 *  1. n_struts struts (default 5) join random points (options.seed) of a sphere around the
 *     scene: centre the bounding-box centre of the attachment points and mesh vertices,
 *     radius sphere_scale times the farthest of them. A chord is drawn again when it is
 *     shorter than the radius (it would brace little), goes through an object's mesh, or
 *     comes closer than strut_gap to an attachment point or to a strut already placed; at
 *     most TG_SUPPORT_STRUT_ATTEMPTS draws per strut, then the answer is "no layout".
 *  2. every object is made rigid by a bar on every pair of its attachment points ("in this
 *     setup, the normal connectivity constraints are disregarded"); an object whose points
 *     are (nearly) coplanar also gets a virtual node off their plane, barred to each of
 *     them (a flat framework of bars can fold out of its plane to first order);
 *  3. candidate cables: every node to its knn nearest nodes outside its own object (never
 *     its strut's other end), minus those within clearance of a real strut or of a node
 *     they do not end at (truss.h's test), or through an object's mesh (geom_cgal.h);
 *  4. the first-order test (Sec. 5.2) of the whole; flexible: form-finding with the shape
 *     of every object kept (constrain.h: one shape group per object, the scene as the
 *     reference), so that an object only moves as a rigid body ("we enforce the shapes
 *     and sizes of the original models as auxiliary geometric constraints");
 *  5. simplification (Sec. 5.5) with the virtual cables kept (simplify.h, keep).
 * An object with fewer than 3 attachment points, or with all of them on one line
 * (TG_TOL_SUPPORT_COLLINEAR), could turn about that line whatever holds it: refused, as are
 * attachment points that coincide. Status: TG_ERR_INVALID for such a scene or bad options;
 * "no strut layout" and "flexible even so" are answers (result.stable = 0, why says which),
 * status TG_OK; solver and interrupt statuses pass through.
 */
#ifndef TG_SUPPORT_H
#define TG_SUPPORT_H

#include <stdint.h>
#include "constrain.h"
#include "mesh.h"
#include "simplify.h"
#include "structure.h"

#define TG_SUPPORT_STRUTS 5          /* the paper's "five extra struts" */
#define TG_SUPPORT_KNN 16            /* candidates per node (measured: see README) */
#define TG_SUPPORT_SPHERE_SCALE 1.15 /* sphere radius / farthest scene point */
#define TG_SUPPORT_STRUT_GAP 0.02    /* default strut_gap, fraction of the scene diagonal */
#define TG_SUPPORT_STRUT_ATTEMPTS 2000
/* Defaults of tg_support_options_default: the arrangement is prescribed, so form-finding
 * may move a node by at most 10 % of the scene's diagonal, half the paper's 0.2, and when
 * that is not enough another strut is added, up to three times the paper's five. Measured
 * on examples/planes.json, seeds 1-6: at 0.05 three of six found no support with 15
 * struts; at 0.1 all six did, with 5 to 14 struts, the planes moved by 0.05-0.25 m in a
 * 3.9 m scene, 2-20 s; at 0.2 all six, moved by up to 0.5 m. */
#define TG_SUPPORT_FF_TOLERANCE 0.1
#define TG_SUPPORT_MAX_STRUTS 15

typedef struct tg_support_object {
    char name[64];
    int n_attach;
    double *attach; /* 3 * n_attach */
    int has_mesh;
    tg_mesh mesh; /* collision volume when has_mesh */
} tg_support_object;

typedef struct tg_support_scene {
    int n_objects;
    tg_support_object *objects;
    char units[16];
} tg_support_scene;

/* Scene file (JSON): {"format": "tensegrity-support", "version": 1, "units": "m",
 * "objects": [{"name": "...", "attachments": [[x,y,z], ...], "mesh": M}, ...]} where M is
 * optional: a mesh file path (relative to the scene file's folder) or
 * {"vertices": [[x,y,z], ...], "triangles": [[i,j,k], ...]}. Zero-initialise sc. */
tg_status tg_support_scene_parse(tg_support_scene *sc, const char *text, size_t len,
                                 const char *name, const char *base_dir, tg_error *err);
tg_status tg_support_scene_read(tg_support_scene *sc, const char *path, tg_error *err);
void tg_support_scene_free(tg_support_scene *sc);
/* The checks named above (also run by tg_support). */
tg_status tg_support_scene_validate(const tg_support_scene *sc, tg_error *err);

typedef struct tg_support_options {
    int n_struts;        /* 0 = TG_SUPPORT_STRUTS */
    int max_struts;      /* > n_struts: on failure, again with one strut more, up to this */
    int knn;             /* 0 = TG_SUPPORT_KNN */
    double sphere_scale; /* 0 = TG_SUPPORT_SPHERE_SCALE; > 0 */
    double strut_gap;    /* model units; < 0 = TG_SUPPORT_STRUT_GAP x scene diagonal */
    double clearance;    /* model units; < 0 = TG_TOL_TRUSS_CLEARANCE x scene diagonal */
    uint64_t seed;
    tg_constrain_options constrain; /* step 4 (its formfind.tolerance bounds the moves) */
    tg_simplify_options simplify;   /* step 5; keep and seed are set by tg_support */
    void (*progress)(void *ctx, const char *stage, const char *message); /* may be NULL */
    void *progress_ctx;
} tg_support_options;

void tg_support_options_default(tg_support_options *o);

typedef struct tg_support_pose {
    double R[9], t[3]; /* final attachment point = R x + t (x as in the scene), row-major */
    double rms;        /* residual of that rigid fit, model units (0 for a rigid move) */
    double moved;      /* largest displacement of an attachment point, model units */
} tg_support_pose;

typedef struct tg_support_result {
    int stable;    /* 1: design holds the objects (first-order rigid) */
    char why[512]; /* when not */
    tg_structure design;
    int n_attach, n_struts, n_virtual; /* nodes of objects; real struts; bars */
    int n_apex;                        /* virtual nodes (one per flat object) */
    int *flat;                         /* per object: 1 when it has one */
    int strut_draws;                   /* chords drawn in step 1 (the last attempt) */
    int no_layout;                     /* step 1 found no chord for some strut */
    double centre[3], radius, strut_gap, clearance, diagonal;
    int candidates, pruned_clearance, pruned_collision, cables_tested;
    int rigid_as_placed;  /* step 4 needed no form-finding */
    int constrain_rounds; /* step 4 */
    int formfind_iterations;
    double Delta;                    /* largest node displacement / diagonal */
    int dropped_through;             /* cables form-finding moved into an object, dropped */
    double min_strut_distance;       /* between real struts in the design, model units */
    tg_support_pose *poses;          /* n_objects, when stable */
    int cables_before, cables_after; /* real cables */
    tg_simplify_result simplify;
    double seconds_layout, seconds_check, seconds_formfind, seconds;
} tg_support_result;

tg_status tg_support(const tg_support_scene *sc, const tg_support_options *opt,
                     tg_support_result *res, tg_error *err);
void tg_support_result_free(tg_support_result *r);

/* meta.support as JSON text (malloc'd): parameters, counts, the objects' node ranges and
 * poses, the member ranges of the virtual bars. */
char *tg_support_meta_json(const tg_support_result *r, const tg_support_scene *sc,
                           const tg_support_options *opt);

#endif
