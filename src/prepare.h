/* prepare.h: a triangle mesh made ready to be connect's input (mesh inputs, not clouds).
 *
 * In:  a mesh as read (tg_mesh_read) and tg_prepare_options (repair or refuse, a seed target).
 * Out: a new mesh in the caller's zero-initialised tg_mesh (the caller frees it with
 *      tg_mesh_free; the input is not touched) and a tg_prepare_report of what was done.
 *  1. repair (tg_geom_repair) when the mesh does not bound a solid (tg_mesh_check: open,
 *     non-manifold or misoriented edges, non-manifold vertices), unless no_repair. The
 *     input's vertices stay (they are the seeds unless decimation follows), so a repair that
 *     must split vertices is allowed only when decimation follows;
 *  2. decimation to `seeds` vertices (tg_geom_decimate) when seeds > 0 and the mesh has
 *     more; it needs a closed, consistently oriented, manifold mesh (TG_ERR_INVALID
 *     otherwise). Edge collapse stops near the target, not on it (measured: a target of 100
 *     on a 488-vertex sphere gave 101): with even_count, an odd count is decimated again to a
 *     target up to 3 lower until it is even (every seed is in exactly one strut).
 * A clean mesh without a seed target comes out as a copy. Failures are statuses with a
 * message; the library prints nothing.
 */
#ifndef TG_PREPARE_H
#define TG_PREPARE_H

#include "geom_cgal.h"
#include "mesh.h"
#include "tg_status.h"

/* The seed count of a mesh or cloud given without one (callers' default,
 * tg_prepare_auto_seeds): an input with more vertices than the paper's largest input (the 240-seed
 * knot of Table 1) is decimated to TG_PREPARE_AUTO_SEEDS. Its vertices are rarely meant as seeds (a
 * scan has thousands), and the pipeline is made for tens: CGAL's 26002-vertex armadillo spent 7
 * minutes finding the strut-distance pairs before the ILP started; 30 seeds (the demo's, the
 * sweep of CGAL's sample meshes) design in seconds to a minute. */
#define TG_PREPARE_AUTO_ABOVE 240
#define TG_PREPARE_AUTO_SEEDS 30

/* The seeds option for a mesh of n_verts vertices given without one: TG_PREPARE_AUTO_SEEDS
 * above TG_PREPARE_AUTO_ABOVE vertices, else 0 (every vertex a seed). */
int tg_prepare_auto_seeds(int n_verts);

typedef struct tg_prepare_options {
    int no_repair;   /* refuse nothing here: leave a broken mesh as it is (decimation refuses) */
    int seeds;       /* decimate to this many vertices; 0: keep every vertex */
    int even_count;  /* retry an odd decimation result (see above) */
    int repair_only; /* stop after the repair: the caller decimates later (tg_design's seed
                        fallback decimates the repaired mesh again on each try); a repair may
                        split vertices when seeds asks for decimation */
} tg_prepare_options;

typedef struct tg_prepare_report {
    tg_mesh_report check;         /* tg_mesh_check of the input */
    int repaired;                 /* the mesh was repaired */
    tg_geom_repair_report repair; /* what the repair did */
    int decimated_from;           /* vertices before decimation, 0 when it did not decimate */
    int decimated_to;             /* and after it */
    /* Decimation stopped short: more than TG_PREPARE_SHORT times the seeds asked for (plus
     * the even-count slack) are left, because no edge can collapse without changing the
     * surface's topology (CGAL's cheese.off, genus 133: 254 vertices at 30 asked; every
     * handle keeps vertices of its own). genus: of the decimated surface, summed over its
     * components (tg_geom_decimate). Both 0 otherwise. */
    int decimation_short;
    int genus;
} tg_prepare_report;

#define TG_PREPARE_SHORT 1.25

tg_status tg_mesh_prepare(const tg_mesh *in, const tg_prepare_options *o, tg_mesh *out,
                          tg_prepare_report *rep, tg_error *err);

/* A point cloud thinned to `seeds` points (connect's cloud input; the faces of `in`, if any,
 * are not used): the farthest-point sample, started at the point farthest from the
 * centroid, each next point the one farthest from those taken (ties to the lower index), so
 * the seeds spread evenly over the cloud; an odd `seeds` takes one less (every seed is in
 * exactly one strut). The points keep their input order. A cloud of at most `seeds` points
 * (or seeds <= 0) comes out as a copy. *out (zero-initialised, no faces) is the caller's to
 * free; *from gets the input's point count when it thinned, else 0. Hand-written: no Debian
 * library offers this sampling on its own (CGAL's point-set processing needs its point
 * types and gives no such order guarantee). */
tg_status tg_cloud_subsample(const tg_mesh *in, int seeds, tg_mesh *out, int *from, tg_error *err);

#endif
