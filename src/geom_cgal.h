/* geom_cgal.h: the geometric services connectivity finding, the truss variant and the
 * geometric constraints need from CGAL, behind a C interface. geom_cgal.cpp is the only file that
 * includes CGAL; it catches every exception and turns it into TG_ERR_SOLVER (CGAL precondition
 * failures) or TG_ERR_NOMEM.
 *
 * In:  flat arrays (v[3*nv] coordinates, tri[3*nt] 0-based vertex indices), copied.
 * Out: verdicts in int fields; arrays the shim returns are malloc'd and owned by the caller.
 * Kernel: Exact_predicates_inexact_constructions (exact orientation and side tests; the
 * intersection points used to split a segment are rounded, which only moves split points
 * along the segment).
 */
#ifndef TG_GEOM_CGAL_H
#define TG_GEOM_CGAL_H

#ifdef __cplusplus
extern "C" {
#endif

#include "tg_status.h"

/* An AABB tree over a closed triangle mesh plus a point-in-solid oracle
 * (CGAL::Side_of_triangle_mesh). The mesh must be closed for "inside" to mean anything;
 * the caller checks that first (tg_mesh_check). */
typedef struct tg_geom_tree tg_geom_tree;

tg_status tg_geom_tree_new(const double *v, int nv, const int *tri, int nt, tg_geom_tree **out,
                           tg_error *err);
void tg_geom_tree_free(tg_geom_tree *t);

/* *inside = 1 when segment pq never leaves the closed solid: it is split at every point
 * where it meets the surface (t in (0,1)), and the midpoint of every piece must be inside
 * or on the surface (outside by less than TG_TOL_SURFACE of the mesh diagonal counts as on
 * it: the rounding of a point computed in a flat face). A segment along the surface (a mesh edge, a
 * diagonal of a flat face) stays inside; a chord that bridges a gap or a concavity does not. */
tg_status tg_geom_segment_inside(const tg_geom_tree *t, const double p[3], const double q[3],
                                 int *inside, tg_error *err);
/* *hits = 1 when segment pq goes through the obstacle (collision meshes): for a closed
 * mesh, when a piece of it (between the points where it meets the surface) lies inside the
 * solid beyond TG_TOL_SURFACE; for an open one, when it meets the surface farther than
 * TG_TOL_SEGMENT_END of its length from both end points. Touching the surface at an end
 * point (a seed on the obstacle) or lying along a face is no hit. */
tg_status tg_geom_segment_hits(const tg_geom_tree *t, const double p[3], const double q[3],
                               int *hits, tg_error *err);
/* The deepest point of segment pq inside the closed solid: *depth its distance to the
 * surface (0 when no piece is inside) at parameter *u (p + u (q - p)). Each inside piece
 * between surface crossings is sampled at `samples` interior points of its own. */
tg_status tg_geom_segment_deepest(const tg_geom_tree *t, const double p[3], const double q[3],
                                  int samples, double *depth, double *u, tg_error *err);
/* *side = 1 inside, 0 on the surface, -1 outside. */
tg_status tg_geom_point_side(const tg_geom_tree *t, const double p[3], int *side, tg_error *err);

/* Distance from p to the surface, and the mesh's bounding-box diagonal. */
tg_status tg_geom_distance(const tg_geom_tree *t, const double p[3], double *d, tg_error *err);
double tg_geom_tree_diagonal(const tg_geom_tree *t);
/* The point q of the surface closest to p (geometric constraints: moving out of a zone). */
tg_status tg_geom_closest_point(const tg_geom_tree *t, const double p[3], double q[3],
                                tg_error *err);

/* Convex hull (CGAL::convex_hull_3) of n >= 4 non-coplanar points: *planes gets 4 doubles
 * (unit normal a,b,c pointing out, offset d: a x + b y + c z + d = 0) per hull facet.
 * Coplanar facets come as separate triangles with (nearly) equal planes. */
tg_status tg_geom_convex_hull_planes(const double *pts, int n, double **planes, int *n_planes,
                                     tg_error *err);

/* Decimate a closed triangle mesh to about target_verts vertices by edge collapse
 * (CGAL::Surface_mesh_simplification, Lindstrom-Turk cost and placement). The output arrays
 * are malloc'd; the caller frees *ov and *otri. *genus (may be NULL) gets the result's genus
 * summed over its c components, (2 c - (V - E + F)) / 2: what keeps edge collapse from
 * going lower (prepare.h, decimation_short). */
tg_status tg_geom_decimate(const double *v, int nv, const int *tri, int nt, int target_verts,
                           double **ov, int *onv, int **otri, int *ont, int *genus, tg_error *err);

/* Repair a triangle mesh so that it bounds a solid (CGAL Polygon Mesh Processing): a triangle
 * given twice is kept once; the orientation is made consistent (orient_polygon_soup), which
 * splits a non-manifold vertex or edge into copies appended after the input's vertices;
 * every hole is closed by triangulating its boundary (triangulate_hole, no new vertex);
 * a closed result is oriented outward (orient_to_bound_a_volume). The input's vertex indices
 * stay. With allow_new_vertices = 0 a repair that would split vertices is refused
 * (TG_ERR_INVALID: the copies would be coincident seeds). Output arrays malloc'd, owned by
 * the caller; rep counts what was done. */
typedef struct tg_geom_repair_report {
    int duplicate_faces;  /* triangles given twice, dropped */
    int split_vertices;   /* copies made of non-manifold vertices */
    int reoriented_faces; /* input triangles turned round */
    int holes_filled;     /* boundary cycles closed */
    int hole_edges;       /* their boundary edges */
    int hole_faces;       /* triangles added to close them */
    int holes_unfilled;   /* cycles triangulate_hole could not close */
    int open_edges_after; /* boundary edges left */
} tg_geom_repair_report;
tg_status tg_geom_repair(const double *v, int nv, const int *tri, int nt, int allow_new_vertices,
                         double **ov, int *onv, int **otri, int *ont, tg_geom_repair_report *rep,
                         tg_error *err);
#ifdef __cplusplus
}
#endif

#endif
