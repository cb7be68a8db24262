/* connect.h: connectivity finding (paper Sec. 5.1): from a closed triangle mesh, or a point
 * cloud with an optional collision mesh, to an initial strut/cable structure.
 *
 * In:  the seeds (mesh vertices or cloud points) and options.
 * Out: tg_connect_result: the structure (every seed in exactly one strut, every other kept
 *      graph edge a cable), the figures of each phase, and the verdict: feasible, or why
 *      not (result.why). Infeasible is an answer, not a failure (status TG_OK).
 * Memory: the result owns its structure (tg_connect_result_free).
 *
 * Phases:
 *  1. graph: mesh: vertex pairs joined by a path of <= hops mesh edges; cloud: the knn
 *     nearest neighbours of each point (brute force: O(n^2), fine up to ~1e4 seeds);
 *  2. pruning: mesh: edges whose segment leaves the solid (geom_cgal.h); cloud: edges whose
 *     segment goes through the collision mesh (geom_cgal.h: a seed may lie on it);
 *  3. the strut ILP (Eq. 2, Eq. 3; the likelihood plus the equilibrium cone's penalty,
 *     cone_weight) with the constraints of Sec. 5.1:
 *     (1) cutting planes, generated lazily: solve, sample plane_samples random planes that
 *         split the seeds, add up to planes_per_round violated ones, re-solve, until a
 *         sample finds none (or time runs out);
 *     (2) no strut on a convex-hull edge: an edge whose two ends lie on one hull facet
 *         plane (coplanar facets of a triangulated hull count as one face);
 *     (3) struts at least min_strut_distance apart: edge pairs closer than that (found with
 *         a uniform grid, not all pairs) get v_a + v_b <= 1. The paper's fixed diag/100
 *         makes large inputs infeasible (measured: every 1000-seed instance), so above
 *         TG_CONNECT_SCALE_SEEDS seeds the threshold of a pair is min(d, 1/2 of the
 *         shortest graph edge at its four ends) and result.distance_scaled says so;
 *     (4) symmetry: edges of one orbit under the mirror or rotation share one variable.
 *     A greedy matching by likelihood gives the first incumbent; the solver gets what is
 *     left of time_limit, and a wall-clock guard stops the loop however the solver behaves.
 *     The best solution that satisfies every added row is kept and its gap reported.
 */
#ifndef TG_CONNECT_H
#define TG_CONNECT_H

#include <stdint.h>
#include "ilp.h"
#include "mesh.h"
#include "structure.h"
#include "tg_status.h"

/* Above this many seeds the strut-distance threshold is scaled with the local edge length. */
#define TG_CONNECT_SCALE_SEEDS 400
/* Up to this many conflicting pairs their rows go into the ILP at once; above, a pair's row
 * is added when a solution violates it (measured: eager is 2-10x faster on the 24-32 seed
 * examples; a 240-seed torus has 1.1e5 pairs, and the eager model takes 12 s per solve). */
#define TG_CONNECT_EAGER_CONFLICTS 20000
/* At most this many LP-relaxation separation rounds before the first ILP solve. */
#define TG_CONNECT_LP_ROUNDS 200

/* The default of tg_connect_options.cone_weight (measured: README "Equilibrium cone"). */
#define TG_CONNECT_CONE_WEIGHT 1.0

/* The default of tg_connect_options.max_edges_per_node: the densest of the paper's h-path
 * inputs (Table 1: twirl, 1980 edges for 124 nodes). */
#define TG_CONNECT_MAX_EDGES_PER_NODE 16.0

typedef enum tg_likelihood {
    TG_LIKE_MIN_LENGTH, /* s = -|p_i - p_j| (lighter designs) */
    TG_LIKE_MAX_LENGTH, /* s = +|p_i - p_j| */
    TG_LIKE_NORMAL,     /* s = |d.n_i| + |d.n_j| */
    TG_LIKE_RANDOM      /* s uniform in [0,1), from the seed */
} tg_likelihood;

typedef enum tg_sym_kind { TG_SYM_NONE, TG_SYM_MIRROR, TG_SYM_ROTATE } tg_sym_kind;

typedef struct tg_symmetry {
    tg_sym_kind kind;
    int axis;  /* 0 x, 1 y, 2 z: mirror normal, or rotation axis (only z is offered) */
    int order; /* rotate: K >= 2 */
} tg_symmetry;

typedef enum tg_odd_fix { TG_ODD_REFUSE, TG_ODD_DROP, TG_ODD_SPLIT } tg_odd_fix;

typedef void (*tg_connect_progress)(void *ctx, const char *stage, const char *message);

typedef struct tg_connect_options {
    int cloud;                /* 1: the input is a point cloud (its triangles are ignored) */
    const tg_mesh *collision; /* cloud only: prune edges that meet it (NULL: no pruning) */
    int hops;                 /* mesh graph, default 4 */
    /* Mesh graph density cap: when the pruned graph has more than this many candidate
     * edges per node (E / n), it is built again with one hop fewer, down to 2; 0 = off
     * (the CLI turns it off when --hops is given). The paper's inputs have 9-16 (Table 1);
     * h = 4 on a fine mesh gives 27 (CGAL's 162-vertex sphere: 4350 edges), and every
     * stage's cost grows with the cables. If the reduced graph admits no struts (any
     * infeasible_stage >= 0), connect runs again at hops. Default
     * TG_CONNECT_MAX_EDGES_PER_NODE. */
    double max_edges_per_node;
    int knn; /* cloud graph, default 16 */
    tg_likelihood likelihood;
    /* The equilibrium cone's weight w (>= 0; 0: Sec. 5.1's likelihood alone). A rigid
     * tensegrity has a proper self-stress nonzero on every member (Roth-Whiteley), so at
     * each node the strut's direction must be a strictly positive combination of its
     * cables' directions: inside their cone. Every kept edge gets its cone margin m (the
     * smaller of its two ends', tg_cone_margins, with the other kept edges of each end as
     * its cables), and an edge with m < 0 has w * m added to its likelihood: struts that
     * form-finding would have to move into their cones are chosen only when the matching,
     * the hull and the cutting planes leave no better choice. Default
     * TG_CONNECT_CONE_WEIGHT. */
    double cone_weight;
    double min_strut_distance; /* absolute; < 0: diag/100 (the paper's), 0: off */
    tg_symmetry symmetry;
    tg_odd_fix odd;
    tg_ilp_solver solver;
    double time_limit;    /* seconds for the whole ILP phase, default 30 */
    int node_limit;       /* branch-and-bound nodes for the whole plane loop, 0 = none: the
                             budget that stops at the same point on every machine */
    int plane_samples;    /* random planes per separation round, default 20000 */
    int planes_per_round; /* violated planes added per round, default 16 */
    int no_hull;          /* testing/diagnosis: drop constraint (2) */
    int no_planes;        /* testing/diagnosis: drop constraint (1) */
    /* Connectivity revision (Sec. 5.3, Eq. 7): n_covers sets of node pairs (in the numbering
     * of the output structure); at least one pair of each set must be a strut. Set k is
     * cover_pairs[cover_start[k] .. cover_start[k+1]-1]; pairs that are no graph edge are
     * ignored (a set with none left makes the ILP infeasible). */
    int n_covers;
    const int *cover_start;
    const tg_pair *cover_pairs;
    /* Cutting planes to start from: n_warm_planes planes of 4 numbers each (unit normal,
     * offset: the plane n.x = offset in the input's coordinates), as an earlier call's
     * tg_connect_result.planes gives them. Constraint (1) holds for every plane that splits
     * the seeds, so each is a valid row whatever call found it: the optimum is unchanged,
     * the plane loop needs fewer rounds (design passes each macro iteration's planes to
     * the next: Sec. 5.3's revisions solve the same seeds again). Planes that split no
     * seeds are skipped. NULL / 0: none. */
    int n_warm_planes;
    const double *warm_planes;
    uint64_t seed;
    tg_interrupt_flag *interrupt;
    tg_connect_progress progress;
    void *progress_ctx;
} tg_connect_options;

/* Defaults as documented above. */
void tg_connect_options_default(tg_connect_options *o);

typedef struct tg_connect_result {
    int feasible;  /* 1: struts found; 0: no admissible matching (see why) */
    char why[768]; /* the diagnosis when infeasible or when no solution was found */
    /* When infeasible: the first constraint group that made it so (0 the matching, 1 the
     * hull edges, 2 the minimal strut distance, 3 the symmetry classes, 4 the cutting
     * planes; 5 no constraint at all: the candidate graph falls apart, found before the
     * ILP; -1 undiagnosed). design.h's distance fallback acts on 2. */
    int infeasible_stage;
    char notes[1024]; /* repairs and deviations said out loud (odd fix, scaled distance) */
    int input_points; /* before the odd fix */
    int n_seeds;
    int odd_action; /* 0 none, 1 dropped odd_vertex, 2 split an edge (new seed odd_vertex) */
    int odd_vertex;
    int edges_graph, edges_pruned, edges_kept;
    /* Cables outside the mesh admitted for nodes with fewer than TG_MIN_NODE_DEGREE
     * (structure.h) candidate edges inside it (the shortest pruned ones, never struts), and
     * how many nodes were short; 0, 0 when none was. */
    int outside_cables, outside_nodes;
    int hops_used; /* mesh graph: the hops of the graph used (< hops after the density cap) */
    int hops_density_edges; /* the density cap acted: the pruned edges at hops, else 0 */
    int hull_edges, conflict_pairs, sym_classes;
    int conflict_rows;        /* conflict pairs that became ILP rows (added lazily) */
    double conflict_distance; /* the threshold d in model units */
    /* infeasible at stage 2 because two seeds lie closer than d (a thin part with seeds on
     * both sides): the closest two seeds and their distance (model units); else -1, -1, 0 */
    int close_seed_a, close_seed_b;
    double close_seed_distance;
    int distance_scaled;
    /* The equilibrium cone (cone_weight): chosen struts outside their cone at either end in
     * the input positions (form-finding must move them in), and nodes where every
     * admissible strut is (a thin part: form-finding fails there unless it moves the node
     * far; the first such node, else -1). */
    int struts_outside_cone, cone_bare_nodes, cone_bare_node;
    double cone_weight; /* the weight used (the option's) */
    int cone_penalised; /* kept edges whose likelihood the penalty lowered (margin < 0) */
    int planes_used, rounds, planes_violated_final; /* violated in the last sample */
    int planes_warm;                                /* of planes_used, taken from warm_planes */
    /* planes_used x 4 (unit normal, offset): every plane the ILP had as a row, for a later
     * call's warm_planes; owned by the result (tg_connect_result_free) */
    double *planes;
    int lp_rounds;        /* separation rounds on the LP relaxation before the first ILP solve */
    int greedy_incumbent; /* 1 when the greedy matching was complete and given */
    int repaired;         /* 1 when the kept solution is a greedy repair of an ILP solution */
    tg_ilp_outcome ilp_outcome;
    double objective, bound, gap;
    double seconds_graph, seconds_prune, seconds_ilp;
    int wall_guard_hit;    /* the loop stopped on its own deadline */
    int nodes;             /* branch-and-bound nodes used by the plane loop's solves */
    tg_ilp_solver backend; /* the back-end that solved the strut ILP (AUTO resolved) */
    int node_limit_hit;    /* the loop stopped on node_limit */
    int escalations;       /* solves GLPK handed on to Cbc (ilp.h, TG_ILP_AUTO_GLPK_NODES) */
    tg_structure structure;
} tg_connect_result;

void tg_connect_result_free(tg_connect_result *r);

/* Run the whole of Sec. 5.1 on `in` (mesh: closed and edge-manifold, checked here; cloud:
 * vertices only). */
tg_status tg_connect(const tg_mesh *in, const tg_connect_options *opt, tg_connect_result *res,
                     tg_error *err);

/* Checks used by the tests and by the loop itself. */
/* Of `samples` random planes that split the nodes into two non-empty sets, how many are
 * crossed by no strut. */
int tg_connect_uncrossed_planes(const tg_structure *s, int samples, uint64_t seed);
/* The cone margins of a node with k edges, u[3a..3a+2] the unit direction of edge a away
 * from the node: margin[a] = the smallest n.u_a over the facets of the cone spanned by the
 * other k - 1 directions (n the facet's inward unit normal): > 0 when u_a lies inside that
 * cone (the sine of its angle to the nearest facet), <= 0 outside or on its boundary, 1 when
 * the others positively span space (a cone without facets). */
void tg_cone_margins(const double *u, int k, double *margin);
/* Distance between segments [p0,p1] and [q0,q1]. */
double tg_segment_distance(const double *p0, const double *p1, const double *q0, const double *q1);
/* The same, with the closest points' parameters: p0 + s (p1 - p0) and q0 + t (q1 - q0). */
double tg_segment_closest(const double *p0, const double *p1, const double *q0, const double *q1,
                          double *s, double *t);

const char *tg_likelihood_name(tg_likelihood l);

#endif
