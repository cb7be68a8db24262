/* mesh.h: triangle meshes and point clouds read from OBJ, OFF, PLY (ASCII, binary little and
 * big endian), STL (ASCII, binary) and XYZ files, and their sanity checks.
 *
 * In:  a file path (the format is chosen by extension, STL and PLY variants by content) or a
 *      memory buffer with an explicit format.
 * Out: tg_mesh with v[3*n_verts] and tri[3*n_tris] (0-based; n_tris = 0 for a point cloud),
 *      and a tg_mesh_report saying what was repaired and what is wrong.
 * Memory: tg_mesh owns its arrays; tg_mesh_free releases them. Zero-initialise before use.
 *
 * Hand-written rather than read through CGAL's IO: the readers must give messages naming the
 * file, line (or byte offset) and element, must refuse counts that would overflow an
 * allocation before allocating, and will be fuzzed (issue 8); CGAL's readers report a bare
 * "false". Every reader is strict: a malformed number, an index out of range, a face with
 * fewer than 3 vertices, NaN/Inf coordinates or truncated data are TG_ERR_INVALID.
 *
 * Repairs (reported, never silent): vertices closer than TG_TOL_MERGE of the bounding-box
 * diagonal are merged (STL stores every triangle's corners separately, so STL input always
 * needs this), but not a vertex that faces use and that lies on no open edge (the surface
 * is closed around it: it only touches the other); faces that become degenerate (a
 * repeated vertex or zero area, TG_TOL_DEGENERATE_AREA) are dropped; polygons are
 * fan-triangulated.
 * Checks (tg_mesh_check): closed (every edge in exactly two triangles) and edge-manifold.
 */
#ifndef TG_MESH_H
#define TG_MESH_H

#include <stddef.h>
#include "tg_status.h"

typedef struct tg_mesh {
    int n_verts;
    double *v; /* 3 * n_verts */
    int n_tris;
    int *tri; /* 3 * n_tris, 0-based */
} tg_mesh;

typedef enum tg_mesh_format {
    TG_MESH_AUTO = 0, /* by file extension */
    TG_MESH_OBJ,
    TG_MESH_OFF,
    TG_MESH_PLY,
    TG_MESH_STL,
    TG_MESH_XYZ
} tg_mesh_format;

typedef struct tg_mesh_report {
    int read_verts;         /* vertices in the file */
    int read_faces;         /* faces (polygons) in the file */
    int merged_verts;       /* duplicates merged away */
    int dropped_degenerate; /* degenerate triangles removed */
    int unreferenced;       /* vertices used by no triangle (meshes only) */
    /* tg_mesh_check: */
    int open_edges;        /* edges in exactly one triangle */
    int nonmanifold_edges; /* edges in three or more triangles */
    int misoriented_edges; /* edges used twice in the same direction */
    int nonmanifold_verts; /* vertices whose triangles form two or more fans (a "bow tie") */
    int example_edge[2];   /* one offending edge (vertex indices), -1 when none */
} tg_mesh_report;

void tg_mesh_free(tg_mesh *m);

/* Parse a buffer (format must not be AUTO). `name` is used in messages. The buffer need not
 * be NUL-terminated. rep may be NULL. */
tg_status tg_mesh_parse(tg_mesh *m, const char *data, size_t len, tg_mesh_format fmt,
                        const char *name, tg_mesh_report *rep, tg_error *err);
/* Read a file; AUTO picks the format from the extension (.obj .off .ply .stl .xyz .txt). */
tg_status tg_mesh_read(tg_mesh *m, const char *path, tg_mesh_format fmt, tg_mesh_report *rep,
                       tg_error *err);
tg_mesh_format tg_mesh_format_from_path(const char *path);
const char *tg_mesh_format_name(tg_mesh_format f);

/* Edge and vertex statistics of a triangle mesh into rep (open, non-manifold, misoriented
 * edges; non-manifold vertices). Returns TG_OK; the answer is in rep (closed = no open and no
 * non-manifold edge; a manifold surface has no non-manifold vertex either). */
tg_status tg_mesh_check(const tg_mesh *m, tg_mesh_report *rep, tg_error *err);
static inline int tg_mesh_report_closed(const tg_mesh_report *r)
{
    return r->open_edges == 0 && r->nonmanifold_edges == 0;
}

/* Bounding-box diagonal of the vertices (0 for fewer than two distinct points). */
double tg_mesh_diagonal(const tg_mesh *m);

/* Write a mesh as OFF text (used by tests and the example generator). *out malloc'd. */
tg_status tg_mesh_to_off(const tg_mesh *m, char **out, size_t *len, tg_error *err);

#endif
