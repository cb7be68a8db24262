/* connect_args.h: the connectivity-finding options shared by `connect` and `design`. */
#ifndef TG_CLI_CONNECT_ARGS_H
#define TG_CLI_CONNECT_ARGS_H

#include <stdint.h>

#include "../connect.h"
#include "../geom_cgal.h"
#include "../mesh.h"
#include "../tg_json.h"

typedef struct cli_connect_args {
    const char *like, *sym, *odd, *solver, *collision;
    const char *units; /* --units: the length unit of the input's coordinates (NULL: none) */
    int cloud, hops, knn, seeds, samples;
    int no_repair;  /* --no-repair: refuse a mesh that is not closed and manifold */
    int seeds_all;  /* --seeds all: every vertex a seed, however many */
    int seeds_auto; /* set by cli_connect_setup: seeds came from tg_prepare_auto_seeds */
    int max_nodes;  /* --max-nodes, NO_LIMIT when not given */
    double mind, tlim;
    double cone_weight;
    double max_epn; /* --max-edges-per-node (tg_connect_options.max_edges_per_node) */
    int hops_given; /* --hops was given: the density cap is off */
    int node_limit;
    uint64_t seed;
} cli_connect_args;

/* What reading the input did to it: the repair (cli_connect_setup) and the decimation. */
typedef struct cli_connect_input {
    int repaired;                 /* the mesh was repaired (tg_geom_repair) */
    tg_geom_repair_report repair; /* what the repair did */
    int decimated_from;           /* vertices before --seeds decimated it, 0 when it did not */
    int seed_fallback;            /* design's seed fallback ran (--seeds used is a->seeds) */
    int seeds_requested;          /* then the --seeds asked for (0: every vertex) */
    int decimation_short;         /* the decimation stopped short (prepare.h), at this genus */
    int genus;
} cli_connect_input;

void cli_connect_args_init(cli_connect_args *a);
/* The warning for a decimation that stopped short (prepare.h, decimation_short). */
void cli_decimation_short(const char *in, int got, int asked, int genus);
/* 1 matched (and consumed), -1 bad value (printed), 0 not a connect option. */
int cli_connect_arg(int argc, char **argv, int *i, cli_connect_args *a);
/* Validate the options into *o, read the input (and the collision mesh) into m/col,
 * give a mesh without --seeds the automatic seed count (a->seeds, a->seeds_auto; prepare.h),
 * repair a mesh that is not closed and manifold (unless --no-repair), decimate for --seeds
 * when `decimate` (design leaves that to tg_design, whose seed fallback decimates again).
 * 0 on success, else the exit code (the problem printed). On success the caller frees m and
 * col (tg_mesh_free). */
int cli_connect_setup(cli_connect_args *a, const char *in, int quiet, int decimate, tg_mesh *m,
                      tg_mesh *col, tg_mesh_report *rep, cli_connect_input *info,
                      tg_connect_options *o);
/* A library call on the meshes of cli_connect_setup failed: name the input when the input
 * is the problem (the library knows only its points), free m and col, print, and return
 * the exit code. */
int cli_connect_fail(const char *in, tg_error *err, tg_mesh *m, tg_mesh *col);
/* meta.connect: everything that determines the result and its figures (no timings). */
cJSON *cli_connect_meta(const cli_connect_args *a, const char *in, const tg_mesh_report *rep,
                        const cli_connect_input *info, const tg_connect_options *o,
                        const tg_connect_result *r);
void cli_add_num(cJSON *o, const char *k, double v);

#endif
