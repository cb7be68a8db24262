/* structure.h: a tensegrity (P, T, C) as flat arrays, its validation and its design file.
 *
 * In:  a design file (JSON, format "tensegrity-design", version 1) or arrays built by code.
 * Out: tg_structure with nodes[3*n] (x,y,z per node), struts[] and cables[] as 0-based
 *      node pairs, the units string and the "meta" object kept as raw JSON text.
 * Memory: a tg_structure owns its arrays; tg_structure_free releases them. Zero-initialise
 *      a tg_structure before first use ({0}). Functions that fill one free what it held.
 * Paper Sec. 4.1: a pure tensegrity has every node in exactly one strut and at most one
 * member per node pair; tg_structure_validate checks this unless allow_impure is set
 * (the variants of Sec. 6.2 need nodes shared by struts, nodes in no strut and "bars": a
 * strut and a cable on the same pair, which together carry either sign, the paper's
 * virtual members that make an object rigid).
 */
#ifndef TG_STRUCTURE_H
#define TG_STRUCTURE_H

#include "tg_status.h"

/* Members a node of a first-order rigid tensegrity in 3D needs at least: one strut and
 * three cables (three members at a node are coplanar in equilibrium or leave it free).
 * Form-finding refuses a graph with a node under it (low-degree), simplification keeps the
 * cables that would leave one under it, connect admits cables outside the mesh up to it. */
#define TG_MIN_NODE_DEGREE 4

typedef struct tg_pair {
    int a, b;
} tg_pair;

/* 1 when the two members have a node in common (their distance is 0 there: the strut
 * distance rules of connect, constrain and balance skip such pairs) */
static inline int tg_pair_shares_node(tg_pair p, tg_pair q)
{
    return p.a == q.a || p.a == q.b || p.b == q.a || p.b == q.b;
}

typedef struct tg_structure {
    int n_nodes;
    double *nodes; /* 3 * n_nodes */
    int n_struts;
    tg_pair *struts;
    int n_cables;
    tg_pair *cables;
    char units[16]; /* "" when the file has none */
    char *meta;     /* JSON text of the meta object, or NULL */
} tg_structure;

typedef struct tg_validate_options {
    int allow_impure; /* accept nodes in zero or several struts, and bars (a pair that is
                         both a strut and a cable) */
} tg_validate_options;

/* Members are numbered struts first, then cables: member k < n_struts is struts[k],
 * otherwise cables[k - n_struts]. Stability results use this numbering. */
static inline int tg_structure_n_members(const tg_structure *s)
{
    return s->n_struts + s->n_cables;
}
tg_pair tg_structure_member(const tg_structure *s, int k);

/* Allocate arrays for the given counts (contents zeroed); frees what s held. */
tg_status tg_structure_alloc(tg_structure *s, int n_nodes, int n_struts, int n_cables,
                             tg_error *err);
void tg_structure_free(tg_structure *s);
tg_status tg_structure_copy(tg_structure *dst, const tg_structure *src, tg_error *err);

/* Strict checks of Sec. 4.1 plus sanity: finite coordinates, indices in range, no
 * self-loop, no zero-length member (TG_TOL_ZERO_LENGTH of the bbox diagonal), no pair
 * twice, no pair both strut and cable and each node in exactly one strut (both unless
 * impure). */
tg_status tg_structure_validate(const tg_structure *s, const tg_validate_options *opt,
                                tg_error *err);

/* 1 when every node is in exactly one strut. */
int tg_structure_is_pure(const tg_structure *s);

/* Strain rate of cable q under the node velocities d (3n): u.(d_a - d_b), u the unit
 * direction a - b; > 0 when d lengthens it. d may be in normalised coordinates (they only
 * shift and scale). 0 for a zero-length cable. */
double tg_cable_strain(const tg_structure *s, int q, const double *d);

/* The paper's shape metrics (Sec. 5.3) of node positions p against p0 (3n each): delta the
 * mean, Delta the largest per-node Euclidean distance, both over l0 (0 for n = 0). */
void tg_node_displacement(int n, const double *p, const double *p0, double l0, double *delta,
                          double *Delta);

/* Bounding-box diagonal l and node centroid b. */
double tg_structure_diagonal(const tg_structure *s);
void tg_structure_centroid(const tg_structure *s, double b[3]);

/* Parse and validate a design file from memory / from a path. `name` is used in messages. */
tg_status tg_structure_parse(tg_structure *s, const char *text, size_t len, const char *name,
                             const tg_validate_options *opt, tg_error *err);
tg_status tg_structure_read(tg_structure *s, const char *path, const tg_validate_options *opt,
                            tg_error *err);

/* Serialise (round-trip exact doubles, one node per line). *out is malloc'd, caller frees. */
tg_status tg_structure_to_json(const tg_structure *s, char **out, size_t *len, tg_error *err);
/* Write atomically: a temporary file in the same folder, renamed over path. */
tg_status tg_structure_write(const tg_structure *s, const char *path, tg_error *err);

/* Set meta[key] = value_json (any JSON value as text), replacing an existing key. */
tg_status tg_structure_meta_set(tg_structure *s, const char *key, const char *value_json,
                                tg_error *err);
/* The JSON text of meta[key] (malloc'd, caller frees) or NULL when absent. */
char *tg_structure_meta_get(const tg_structure *s, const char *key);

#endif
