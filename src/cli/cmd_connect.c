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

void cmd_connect_usage(void)
{
    puts("usage: tensegrity connect INPUT -o OUT.json [options] [--json] [-q] [--seed N]\n"
         "Finds an initial strut/cable connectivity (paper Sec. 5.1) from a closed triangle\n"
         "mesh (OBJ, OFF, PLY, STL: the structure stays inside it) or a point cloud (XYZ, or\n"
         "PLY/OBJ vertices, or any mesh with --cloud).\n"
         "  --hops H              mesh graph: vertex pairs within H mesh edges (default 4)\n"
         "  --knn K               cloud graph: K nearest neighbours per point (default 16)\n"
         "  --cloud               treat the input as a point cloud (ignore its faces)\n"
         "  --collision MESH      cloud: prune edges that meet this mesh\n"
         "  --seeds N             decimate a denser closed mesh to about N vertices first\n"
         "  --likelihood L        min-length (default) | max-length | normal | random\n"
         "  --min-strut-distance D  in model units (default: 1/100 of the bbox diagonal; 0 off)\n"
         "  --symmetry S          mirror:x | mirror:y | mirror:z | rotate:z:K\n"
         "  --odd drop|split      odd seed count: drop the flattest vertex or split the\n"
         "                        longest edge (default: refuse with exit 2)\n"
         "  --ilp-solver S        glpk (default) | cbc\n"
         "  --ilp-time-limit T    seconds for the whole ILP phase (default 30)\n"
         "  --plane-samples N     random planes per cutting-plane round (default 20000)\n"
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

static void add_num(cJSON *o, const char *k, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(o, k, v);
    else
        cJSON_AddNullToObject(o, k);
}

static int parse_symmetry(const char *s, tg_symmetry *sy)
{
    memset(sy, 0, sizeof *sy);
    if (!strcmp(s, "none"))
        return 0;
    if (!strncmp(s, "mirror:", 7) && s[7] >= 'x' && s[7] <= 'z' && !s[8]) {
        sy->kind = TG_SYM_MIRROR;
        sy->axis = s[7] - 'x';
        return 0;
    }
    if (!strncmp(s, "rotate:z:", 9)) {
        char *e;
        long k = strtol(s + 9, &e, 10);
        if (*e || e == s + 9 || k < 2 || k > 64)
            return -1;
        sy->kind = TG_SYM_ROTATE;
        sy->axis = 2;
        sy->order = (int)k;
        return 0;
    }
    return -1;
}

int cmd_connect(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *like = "min-length", *sym = "none", *odd = NULL,
               *solver = "glpk", *collision = NULL;
    int json = 0, quiet = 0, cloud = 0, hops = 4, knn = 16, seeds = 0, samples = 20000;
    double mind = -1, tlim = 30;
    uint64_t seed = 1;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_string(argc, argv, &i, "--likelihood", &like)) ||
            (r = cli_string(argc, argv, &i, "--symmetry", &sym)) ||
            (r = cli_string(argc, argv, &i, "--odd", &odd)) ||
            (r = cli_string(argc, argv, &i, "--ilp-solver", &solver)) ||
            (r = cli_string(argc, argv, &i, "--collision", &collision)) ||
            (r = cli_int(argc, argv, &i, "--hops", &hops)) ||
            (r = cli_int(argc, argv, &i, "--knn", &knn)) ||
            (r = cli_int(argc, argv, &i, "--seeds", &seeds)) ||
            (r = cli_int(argc, argv, &i, "--plane-samples", &samples)) ||
            (r = cli_double(argc, argv, &i, "--min-strut-distance", &mind)) ||
            (r = cli_double(argc, argv, &i, "--ilp-time-limit", &tlim)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &seed)) || (r = cli_flag(argv, &i, "--json", &json)) ||
            (r = cli_flag(argv, &i, "-q", &quiet)) || (r = cli_flag(argv, &i, "--cloud", &cloud))) {
            if (r < 0)
                return EXIT_BAD;
            continue;
        }
        if (argv[i][0] == '-' && argv[i][1]) {
            cli_error("connect: unknown option %s (see tensegrity help connect)", argv[i]);
            return EXIT_BAD;
        }
        if (in) {
            cli_error("connect: one input file expected, got '%s' and '%s'", in, argv[i]);
            return EXIT_BAD;
        }
        in = argv[i];
    }
    if (!in || !out) {
        cli_error("connect: %s", !in ? "no input mesh or point cloud given" : "no output given (-o OUT.json)");
        return EXIT_BAD;
    }
    tg_connect_options o;
    tg_connect_options_default(&o);
    if (!strcmp(like, "min-length"))
        o.likelihood = TG_LIKE_MIN_LENGTH;
    else if (!strcmp(like, "max-length"))
        o.likelihood = TG_LIKE_MAX_LENGTH;
    else if (!strcmp(like, "normal"))
        o.likelihood = TG_LIKE_NORMAL;
    else if (!strcmp(like, "random"))
        o.likelihood = TG_LIKE_RANDOM;
    else {
        cli_error("connect: --likelihood must be min-length, max-length, normal or random (got '%s')", like);
        return EXIT_BAD;
    }
    if (parse_symmetry(sym, &o.symmetry)) {
        cli_error("connect: --symmetry must be mirror:x, mirror:y, mirror:z or rotate:z:K with "
                  "2 <= K <= 64 (got '%s')", sym);
        return EXIT_BAD;
    }
    if (odd && strcmp(odd, "drop") && strcmp(odd, "split")) {
        cli_error("connect: --odd must be drop or split (got '%s')", odd);
        return EXIT_BAD;
    }
    o.odd = !odd ? TG_ODD_REFUSE : !strcmp(odd, "drop") ? TG_ODD_DROP : TG_ODD_SPLIT;
    if (!strcmp(solver, "cbc"))
        o.solver = TG_ILP_CBC;
    else if (!strcmp(solver, "glpk"))
        o.solver = TG_ILP_GLPK;
    else {
        cli_error("connect: --ilp-solver must be cbc or glpk (got '%s')", solver);
        return EXIT_BAD;
    }
    if (hops < 1 || hops > 64 || knn < 1 || knn > 1000 || samples < 1 || samples > 10000000 ||
        seeds < 0 || !(tlim > 0) || tlim > 1e6 || !isfinite(mind)) {
        cli_error("connect: out of range: --hops 1..64, --knn 1..1000, --plane-samples "
                  "1..1e7, --seeds >= 0, --ilp-time-limit in (0, 1e6], finite "
                  "--min-strut-distance");
        return EXIT_BAD;
    }
    o.hops = hops;
    o.knn = knn;
    o.min_strut_distance = mind < 0 ? -1 : mind;
    o.time_limit = tlim;
    o.plane_samples = samples;
    o.seed = seed;
    o.interrupt = &cli_interrupted;
    pctx pc = {quiet};
    o.progress = on_progress;
    o.progress_ctx = &pc;

    tg_error err = {0};
    tg_mesh m = {0}, col = {0};
    tg_mesh_report rep;
    tg_mesh_format fmt = tg_mesh_format_from_path(in);
    if (tg_mesh_read(&m, in, TG_MESH_AUTO, &rep, &err))
        return cli_fail(&err);
    o.cloud = cloud || fmt == TG_MESH_XYZ || m.n_tris == 0;
    cli_progress(quiet, "connect: read %s: %d vertices, %d faces (%s)", in, rep.read_verts,
                 rep.read_faces, o.cloud ? "point cloud" : "mesh");
    if (rep.merged_verts)
        cli_warn("%s: merged %d duplicate vertices (closer than 1e-7 of the diagonal)", in,
                 rep.merged_verts);
    if (rep.dropped_degenerate)
        cli_warn("%s: dropped %d degenerate (zero-area) faces", in, rep.dropped_degenerate);
    if (!o.cloud && rep.unreferenced) {
        cli_error("%s: %d vertices are used by no face; they cannot be seeds of a mesh (give "
                  "--cloud to use the vertices as a point cloud)",
                  in, rep.unreferenced);
        tg_mesh_free(&m);
        return EXIT_BAD;
    }
    if (collision) {
        if (!o.cloud) {
            cli_error("connect: --collision applies to point clouds (a mesh input is its own "
                      "boundary)");
            tg_mesh_free(&m);
            return EXIT_BAD;
        }
        tg_mesh_report cr;
        if (tg_mesh_read(&col, collision, TG_MESH_AUTO, &cr, &err) ||
            (col.n_tris == 0 &&
             tg_error_set(&err, TG_ERR_INVALID, "%s: collision mesh has no faces", collision))) {
            tg_mesh_free(&m);
            return cli_fail(&err);
        }
        o.collision = &col;
    }
    int decimated_from = 0;
    if (seeds > 0 && !o.cloud && m.n_verts > seeds) {
        tg_mesh_report cr;
        tg_mesh_check(&m, &cr, &err);
        if (!tg_mesh_report_closed(&cr) || cr.misoriented_edges) {
            cli_error("%s: --seeds needs a closed, consistently oriented mesh (%d open, %d "
                      "non-manifold, %d misoriented edges)",
                      in, cr.open_edges, cr.nonmanifold_edges, cr.misoriented_edges);
            tg_mesh_free(&m);
            tg_mesh_free(&col);
            return EXIT_BAD;
        }
        tg_mesh d = {0};
        if (tg_geom_decimate(m.v, m.n_verts, m.tri, m.n_tris, seeds, &d.v, &d.n_verts, &d.tri,
                             &d.n_tris, &err)) {
            tg_mesh_free(&m);
            tg_mesh_free(&col);
            return cli_fail(&err);
        }
        decimated_from = m.n_verts;
        cli_progress(quiet, "connect: decimated %d -> %d vertices (--seeds %d)", m.n_verts,
                     d.n_verts, seeds);
        tg_mesh_free(&m);
        m = d;
    }
    tg_connect_result r;
    tg_status st = tg_connect(&m, &o, &r, &err);
    if (st) {
        tg_mesh_free(&m);
        tg_mesh_free(&col);
        return cli_fail(&err);
    }
    if (r.notes[0])
        cli_warn("%s", r.notes);
    if (!r.feasible) {
        cli_error("connect: no admissible strut assignment: %s", r.why);
        if (json) {
            cJSON *j = cJSON_CreateObject();
            cJSON_AddBoolToObject(j, "feasible", 0);
            cJSON_AddStringToObject(j, "why", r.why);
            char *t = cJSON_Print(j);
            if (t)
                puts(t);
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
    cJSON *mc = cJSON_CreateObject();
    cJSON_AddStringToObject(mc, "input", in);
    cJSON_AddStringToObject(mc, "input_kind", o.cloud ? "point cloud" : "mesh");
    cJSON_AddNumberToObject(mc, "input_vertices", rep.read_verts);
    cJSON_AddNumberToObject(mc, "merged_duplicate_vertices", rep.merged_verts);
    cJSON_AddNumberToObject(mc, "dropped_degenerate_faces", rep.dropped_degenerate);
    if (decimated_from)
        cJSON_AddNumberToObject(mc, "decimated_from", decimated_from);
    cJSON_AddNumberToObject(mc, "seeds", r.n_seeds);
    cJSON_AddStringToObject(mc, "odd_fix",
                            r.odd_action == 1 ? "drop" : r.odd_action == 2 ? "split" : "none");
    if (r.odd_action)
        cJSON_AddNumberToObject(mc, "odd_vertex", r.odd_vertex);
    if (o.cloud)
        cJSON_AddNumberToObject(mc, "knn", knn);
    else
        cJSON_AddNumberToObject(mc, "hops", hops);
    cJSON_AddNumberToObject(mc, "edges_before_pruning", r.edges_graph);
    cJSON_AddNumberToObject(mc, "edges_pruned", r.edges_pruned);
    cJSON_AddNumberToObject(mc, "edges_after_pruning", r.edges_kept);
    cJSON_AddNumberToObject(mc, "hull_edges", r.hull_edges);
    cJSON_AddNumberToObject(mc, "conflict_pairs", r.conflict_pairs);
    cJSON_AddNumberToObject(mc, "conflict_rows_added", r.conflict_rows);
    add_num(mc, "min_strut_distance", r.conflict_distance);
    cJSON_AddBoolToObject(mc, "min_strut_distance_scaled", r.distance_scaled);
    cJSON_AddStringToObject(mc, "symmetry", sym);
    cJSON_AddNumberToObject(mc, "variables", r.sym_classes);
    cJSON_AddStringToObject(mc, "likelihood", tg_likelihood_name(o.likelihood));
    cJSON_AddNumberToObject(mc, "planes_used", r.planes_used);
    cJSON_AddNumberToObject(mc, "rounds", r.rounds);
    cJSON_AddNumberToObject(mc, "planes_violated_in_final_sample", r.planes_violated_final);
    cJSON_AddNumberToObject(mc, "plane_samples", samples);
    cJSON_AddStringToObject(mc, "ilp_solver", tg_ilp_solver_name(o.solver));
    cJSON_AddStringToObject(mc, "ilp_status", tg_ilp_outcome_name(r.ilp_outcome));
    add_num(mc, "ilp_objective", r.objective);
    add_num(mc, "ilp_gap", r.gap);
    cJSON_AddNumberToObject(mc, "ilp_time_limit", tlim);
    cJSON_AddBoolToObject(mc, "greedy_incumbent", r.greedy_incumbent);
    cJSON_AddBoolToObject(mc, "repaired_solution", r.repaired);
    cJSON_AddBoolToObject(mc, "wall_guard_hit", r.wall_guard_hit);
    cJSON_AddNumberToObject(mc, "seed", (double)seed);
    cJSON_AddStringToObject(mc, "notes", r.notes);
    char *mt = tg_json_print(mc);
    int rc = 0;
    if (!mt || tg_structure_meta_set(&r.structure, "connect", mt, &err) ||
        tg_structure_write(&r.structure, out, &err)) {
        if (!mt)
            tg_error_set(&err, TG_ERR_NOMEM, "connect: out of memory");
        rc = cli_fail(&err);
    }
    free(mt);
    if (!rc) {
        cli_progress(quiet, "connect: wrote %s: %d nodes, %d struts, %d cables; ILP %s, gap %.3g",
                     out, r.structure.n_nodes, r.structure.n_struts, r.structure.n_cables,
                     tg_ilp_outcome_name(r.ilp_outcome), r.gap);
        if (json) {
            cJSON_AddBoolToObject(mc, "feasible", 1);
            cJSON_AddStringToObject(mc, "output", out);
            cJSON_AddNumberToObject(mc, "struts", r.structure.n_struts);
            cJSON_AddNumberToObject(mc, "cables", r.structure.n_cables);
            add_num(mc, "ilp_bound", r.bound);
            cJSON_AddNumberToObject(mc, "seconds_graph", r.seconds_graph);
            cJSON_AddNumberToObject(mc, "seconds_prune", r.seconds_prune);
            cJSON_AddNumberToObject(mc, "seconds_ilp", r.seconds_ilp);
            char *t = cJSON_Print(mc);
            if (t)
                puts(t);
            free(t);
        }
    }
    cJSON_Delete(mc);
    tg_connect_result_free(&r);
    tg_mesh_free(&m);
    tg_mesh_free(&col);
    return rc;
}
