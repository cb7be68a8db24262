/* cmd_connect.c: `tensegrity connect INPUT -o OUT.json` - connectivity finding (Sec. 5.1). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../connect.h"
#include "../geom_cgal.h"
#include "../mesh.h"
#include "../tg_json.h"
#include "cli.h"
#include "connect_args.h"

void cmd_connect_usage(void)
{
    puts("usage: tensegrity connect INPUT -o OUT.json [options] [--json] [-q] [--seed N]\n"
         "Finds an initial strut/cable connectivity (paper Sec. 5.1) from a closed triangle\n"
         "mesh (OBJ, OFF, PLY, STL: the structure stays inside it) or a point cloud (XYZ, or\n"
         "PLY/OBJ vertices, or any mesh with --cloud).\n"
         "  --hops H              mesh graph: vertex pairs within H mesh edges (default 4;\n"
         "                        given, it is kept: the density cap is off)\n"
         "  --max-edges-per-node X  density cap: a pruned graph with more candidate edges\n"
         "                        per node is built with one hop fewer, down to 2 (default\n"
         "                        16, the paper's densest input; 0 = off)\n"
         "  --knn K               cloud graph: K nearest neighbours per point (default 16)\n"
         "  --cloud               treat the input as a point cloud (ignore its faces)\n"
         "  --collision MESH      cloud: prune edges that meet this mesh\n"
         "  --seeds N|all         decimate a denser closed mesh to N vertices first (a cloud:\n"
         "                        the farthest-point sample of N points); without it an\n"
         "                        input of more than 240 is reduced to 30, --seeds all (or\n"
         "                        0) keeps every vertex\n"
         "  --no-repair           refuse a mesh that does not bound a solid (holes, flipped\n"
         "                        or doubled triangles, bow ties) instead of repairing it\n"
         "  --units U             what the input's coordinates measure: mm, cm, m, in, ft\n"
         "                        (written to the design; fab scales by it)\n"
         "  --likelihood L        min-length (default) | max-length | normal | random\n"
         "  --cone-weight W       penalty for a strut outside the cone of its end's cables\n"
         "                        (W times how far; default 1; 0: the likelihood alone)\n"
         "  --min-strut-distance D  in model units (default: 1/100 of the bbox diagonal; 0 off)\n"
         "  --symmetry S          mirror:x | mirror:y | mirror:z | rotate:z:K\n"
         "  --odd drop|split      odd seed count: drop the flattest vertex or split the\n"
         "                        longest edge (default: refuse with exit 2)\n"
         "  --ilp-solver S        auto (default: glpk below 400 edges, cbc from there) | glpk\n"
         "                        | cbc\n"
         "  --ilp-time-limit T    seconds for the whole ILP phase (default 30)\n"
         "  --ilp-node-limit N    branch-and-bound nodes for the whole ILP phase (0: none,\n"
         "                        the default); unlike the time limit it stops at the same\n"
         "                        point on every machine\n"
         "  --plane-samples N     random planes per cutting-plane round (default 20000)\n"
         "  --max-nodes N         refuse (exit 2) an input that would give more than N nodes\n"
         "Exit 0 written, 2 invalid input or no admissible strut matching (the message says\n"
         "which constraint), 130 interrupted.");
}

typedef struct pctx {
    int quiet;
} pctx;

static void on_progress(void *ctx, const char *stage, const char *msg)
{
    pctx *p = ctx;
    cli_progress(p->quiet, "connect: %s: %s", stage, msg);
}

int cmd_connect(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int json = 0, quiet = 0;
    cli_connect_args a;
    cli_connect_args_init(&a);
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_connect_arg(argc, argv, &i, &a)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("connect", argv[i], &in)) return EXIT_BAD;
    }
    if (!in || !out) {
        cli_error("connect: %s",
                  !in ? "no input mesh or point cloud given" : "no output given (-o OUT.json)");
        return EXIT_BAD;
    }
    tg_connect_options o;
    tg_mesh m = {0}, col = {0};
    tg_mesh_report rep;
    cli_connect_input info = {0};
    int rc0 = cli_connect_setup(&a, in, quiet, 1, &m, &col, &rep, &info, &o);
    if (rc0) return rc0;
    pctx pc = {quiet};
    o.progress = on_progress;
    o.progress_ctx = &pc;
    tg_error err = {0};
    tg_connect_result r;
    if (tg_connect(&m, &o, &r, &err)) return cli_connect_fail(in, &err, &m, &col);
    if (r.notes[0]) cli_warn("%s", r.notes);
    if (!r.feasible) {
        cli_error("connect: %s: no admissible strut assignment: %s", in, r.why);
        if (json) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddBoolToObject(j, "feasible", 0);
            cJSON_AddStringToObject(j, "why", r.why);
            cJSON_AddNumberToObject(j, "infeasible_stage", r.infeasible_stage);
            if (r.close_seed_a >= 0) {
                cJSON *cs = cJSON_AddObjectToObject(j, "close_seeds");
                cJSON_AddNumberToObject(cs, "a", r.close_seed_a);
                cJSON_AddNumberToObject(cs, "b", r.close_seed_b);
                cJSON_AddNumberToObject(cs, "distance", r.close_seed_distance);
                cJSON_AddNumberToObject(cs, "min_strut_distance", r.conflict_distance);
            }
            char *t = cJSON_Print(j);
            if (t) puts(t);
            free(t);
            cJSON_Delete(j);
        }
        tg_connect_result_free(&r);
        tg_mesh_free(&m);
        tg_mesh_free(&col);
        return EXIT_BAD;
    }
    /* meta.connect: everything that determines the result, and its figures; measured times
     * go to --json and stderr only, so that the same input and seed give the same bytes */
    cJSON *mc = cli_connect_meta(&a, in, &rep, &info, &o, &r);
    char *mt = tg_json_print(mc);
    int rc = 0;
    /* --units: the file says what its coordinates measure (fab scales by it) */
    if (a.units) snprintf(r.structure.units, sizeof r.structure.units, "%s", a.units);
    if (!mt || tg_structure_meta_set(&r.structure, "connect", mt, &err) ||
        cli_write_design(&r.structure, out, &err)) {
        if (!mt) tg_error_set(&err, TG_ERR_NOMEM, "connect: out of memory");
        rc = cli_fail(&err);
    }
    free(mt);
    if (!rc) {
        cli_progress(quiet, "connect: wrote %s: %d nodes, %d struts, %d cables; ILP %s, gap %.3g",
                     out, r.structure.n_nodes, r.structure.n_struts, r.structure.n_cables,
                     tg_ilp_outcome_name(r.ilp_outcome), r.gap);
        cli_progress(quiet,
                     "connect: equilibrium cone: %d of %d struts outside their cables' cone "
                     "(cone weight %g); %d nodes with every admissible strut outside",
                     r.struts_outside_cone, r.structure.n_struts, r.cone_weight, r.cone_bare_nodes);
        if (json) {
            cJSON_AddBoolToObject(mc, "feasible", 1);
            cJSON_AddStringToObject(mc, "output", out);
            cJSON_AddNumberToObject(mc, "struts", r.structure.n_struts);
            cJSON_AddNumberToObject(mc, "cables", r.structure.n_cables);
            cli_add_num(mc, "ilp_bound", r.bound);
            cJSON_AddNumberToObject(mc, "seconds_graph", r.seconds_graph);
            cJSON_AddNumberToObject(mc, "seconds_prune", r.seconds_prune);
            cJSON_AddNumberToObject(mc, "seconds_ilp", r.seconds_ilp);
            char *t = cJSON_Print(mc);
            if (t) puts(t);
            free(t);
        }
    }
    cJSON_Delete(mc);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
    tg_mesh_free(&col);
    return rc;
}
