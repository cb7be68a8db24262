/* connect_args.c: the options of connectivity finding, shared by `connect` and `design`
 * (parsing, validation, reading the input, and meta.connect). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../fabrication/fab.h"
#include "../prepare.h"
#include "cli.h"
#include "connect_args.h"

void cli_add_num(cJSON *o, const char *k, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(o, k, v);
    else
        cJSON_AddNullToObject(o, k);
}

static int parse_symmetry(const char *s, tg_symmetry *sy)
{
    memset(sy, 0, sizeof *sy);
    if (!strcmp(s, "none")) return 0;
    if (!strncmp(s, "mirror:", 7) && s[7] >= 'x' && s[7] <= 'z' && !s[8]) {
        sy->kind = TG_SYM_MIRROR;
        sy->axis = s[7] - 'x';
        return 0;
    }
    if (!strncmp(s, "rotate:z:", 9)) {
        char *e;
        long k = strtol(s + 9, &e, 10);
        if (*e || e == s + 9 || k < 2 || k > 64) return -1;
        sy->kind = TG_SYM_ROTATE;
        sy->axis = 2;
        sy->order = (int)k;
        return 0;
    }
    return -1;
}

void cli_decimation_short(const char *in, int got, int asked, int genus)
{
    cli_warn("%s: the decimation stopped at %d vertices, not %d: the surface has genus %d, and "
             "no edge collapses further without changing its topology (each handle keeps "
             "vertices of its own); %d seeds are used%s. Fewer seeds need a mesh with fewer "
             "handles (close its holes), or its vertices as a point cloud (--cloud: cables and "
             "struts may then cross the holes)",
             in, got, asked, genus, got,
             got > TG_PREPARE_AUTO_ABOVE ? ", more than the paper's largest input: the design "
                                           "takes many minutes"
                                         : "");
}

void cli_connect_args_init(cli_connect_args *a)
{
    memset(a, 0, sizeof *a);
    a->like = "min-length";
    a->sym = "none";
    a->solver = "auto";
    a->hops = 4;
    a->max_epn = TG_CONNECT_MAX_EDGES_PER_NODE;
    a->knn = 16;
    a->samples = 20000;
    a->mind = -1;
    a->cone_weight = TG_CONNECT_CONE_WEIGHT;
    a->tlim = 30;
    a->seed = 1;
    a->max_nodes = NO_LIMIT;
}

/* --hops H: the graph of exactly H hops (the density cap off) */
static int hops_arg(int argc, char **argv, int *i, cli_connect_args *a)
{
    int r = cli_int(argc, argv, i, "--hops", &a->hops);
    if (r > 0) a->hops_given = 1;
    return r;
}

/* --seeds N or --seeds all */
static int seeds_arg(int argc, char **argv, int *i, cli_connect_args *a)
{
    if (!strcmp(argv[*i], "--seeds") && *i + 1 < argc && !strcmp(argv[*i + 1], "all")) {
        ++*i;
        a->seeds_all = 1;
        a->seeds = 0;
        return 1;
    }
    int r = cli_int(argc, argv, i, "--seeds", &a->seeds);
    if (r > 0) a->seeds_all = a->seeds == 0; /* 0: no decimation, as before "all" existed */
    return r;
}

int cli_connect_arg(int argc, char **argv, int *i, cli_connect_args *a)
{
    int r;
    if ((r = cli_string(argc, argv, i, "--likelihood", &a->like)) ||
        (r = cli_string(argc, argv, i, "--symmetry", &a->sym)) ||
        (r = cli_string(argc, argv, i, "--odd", &a->odd)) ||
        (r = cli_string(argc, argv, i, "--ilp-solver", &a->solver)) ||
        (r = cli_string(argc, argv, i, "--collision", &a->collision)) ||
        (r = cli_string(argc, argv, i, "--units", &a->units)) || (r = hops_arg(argc, argv, i, a)) ||
        (r = cli_double(argc, argv, i, "--max-edges-per-node", &a->max_epn)) ||
        (r = cli_int(argc, argv, i, "--knn", &a->knn)) || (r = seeds_arg(argc, argv, i, a)) ||
        (r = cli_int(argc, argv, i, "--max-nodes", &a->max_nodes)) ||
        (r = cli_int(argc, argv, i, "--ilp-node-limit", &a->node_limit)) ||
        (r = cli_int(argc, argv, i, "--plane-samples", &a->samples)) ||
        (r = cli_double(argc, argv, i, "--min-strut-distance", &a->mind)) ||
        (r = cli_double(argc, argv, i, "--cone-weight", &a->cone_weight)) ||
        (r = cli_double(argc, argv, i, "--ilp-time-limit", &a->tlim)) ||
        (r = cli_u64(argc, argv, i, "--seed", &a->seed)) ||
        (r = cli_flag(argv, i, "--cloud", &a->cloud)) ||
        (r = cli_flag(argv, i, "--no-repair", &a->no_repair)))
        return r;
    return 0;
}

int cli_connect_fail(const char *in, tg_error *err, tg_mesh *m, tg_mesh *col)
{
    if (err->status == TG_ERR_INVALID) tg_error_prefix(err, "%s", in);
    tg_mesh_free(m);
    tg_mesh_free(col);
    return cli_fail(err);
}

int cli_connect_setup(cli_connect_args *a, const char *in, int quiet, int decimate, tg_mesh *m,
                      tg_mesh *col, tg_mesh_report *rep, cli_connect_input *info,
                      tg_connect_options *o)
{
    tg_connect_options_default(o);
    if (!strcmp(a->like, "min-length"))
        o->likelihood = TG_LIKE_MIN_LENGTH;
    else if (!strcmp(a->like, "max-length"))
        o->likelihood = TG_LIKE_MAX_LENGTH;
    else if (!strcmp(a->like, "normal"))
        o->likelihood = TG_LIKE_NORMAL;
    else if (!strcmp(a->like, "random"))
        o->likelihood = TG_LIKE_RANDOM;
    else {
        cli_error(
            "connect: --likelihood must be min-length, max-length, normal or random (got '%s')",
            a->like);
        return EXIT_BAD;
    }
    if (parse_symmetry(a->sym, &o->symmetry)) {
        cli_error("connect: --symmetry must be mirror:x, mirror:y, mirror:z or rotate:z:K with "
                  "2 <= K <= 64 (got '%s')",
                  a->sym);
        return EXIT_BAD;
    }
    if (a->odd && strcmp(a->odd, "drop") && strcmp(a->odd, "split")) {
        cli_error("connect: --odd must be drop or split (got '%s')", a->odd);
        return EXIT_BAD;
    }
    o->odd = !a->odd ? TG_ODD_REFUSE : !strcmp(a->odd, "drop") ? TG_ODD_DROP : TG_ODD_SPLIT;
    if (!strcmp(a->solver, "cbc"))
        o->solver = TG_ILP_CBC;
    else if (!strcmp(a->solver, "glpk"))
        o->solver = TG_ILP_GLPK;
    else if (!strcmp(a->solver, "auto"))
        o->solver = TG_ILP_AUTO;
    else {
        cli_error("connect: --ilp-solver must be auto, cbc or glpk (got '%s')", a->solver);
        return EXIT_BAD;
    }
    if (a->hops < 1 || a->hops > 64 || a->knn < 1 || a->knn > 1000 || a->samples < 1 ||
        a->samples > 10000000 || a->seeds < 0 || !(a->tlim > 0) || a->tlim > 1e6 ||
        a->node_limit < 0 || !isfinite(a->mind) || !(a->max_epn >= 0) || a->max_epn > 1e6 ||
        !(a->cone_weight >= 0) || a->cone_weight > 1e6) {
        cli_error(
            "connect: out of range: --hops 1..64, --knn 1..1000, --plane-samples "
            "1..1e7, --seeds >= 0, --ilp-time-limit in (0, 1e6], --ilp-node-limit >= 0, finite "
            "--min-strut-distance, --max-edges-per-node in [0, 1e6], --cone-weight in [0, 1e6]");
        return EXIT_BAD;
    }
    if (a->units && !(tg_fab_unit_metres(a->units) > 0)) {
        cli_error("connect: --units must be a length unit: mm, cm, m, in or ft (got '%s')",
                  a->units);
        return EXIT_BAD;
    }
    if (a->max_nodes != NO_LIMIT && a->max_nodes < 1) {
        cli_error("connect: --max-nodes must be a node count of at least 1 (got %d)", a->max_nodes);
        return EXIT_BAD;
    }
    o->hops = a->hops;
    o->max_edges_per_node = a->hops_given ? 0 : a->max_epn;
    o->knn = a->knn;
    o->min_strut_distance = a->mind < 0 ? -1 : a->mind;
    o->cone_weight = a->cone_weight;
    o->time_limit = a->tlim;
    o->node_limit = a->node_limit;
    o->plane_samples = a->samples;
    o->seed = a->seed;
    o->interrupt = &cli_interrupted;

    tg_error err = {0};
    tg_mesh_format fmt = tg_mesh_format_from_path(in);
    if (tg_mesh_read(m, in, TG_MESH_AUTO, rep, &err)) return cli_fail(&err);
    if (!a->cloud && fmt != TG_MESH_XYZ && rep->read_faces > 0 && m->n_tris == 0) {
        /* without this the input would silently become a point cloud */
        cli_error("%s: all %d faces are degenerate (zero area or a repeated vertex); give "
                  "--cloud to use the vertices as a point cloud",
                  in, rep->read_faces);
        tg_mesh_free(m);
        return EXIT_BAD;
    }
    o->cloud = a->cloud || fmt == TG_MESH_XYZ || m->n_tris == 0;
    cli_progress(quiet, "connect: read %s: %d vertices, %d faces (%s)", in, rep->read_verts,
                 rep->read_faces, o->cloud ? "point cloud" : "mesh");
    if (rep->merged_verts)
        cli_warn("%s: merged %d duplicate vertices (closer than 1e-7 of the diagonal)", in,
                 rep->merged_verts);
    if (rep->dropped_degenerate)
        cli_warn("%s: dropped %d degenerate (zero-area) faces", in, rep->dropped_degenerate);
    if (!o->cloud && rep->unreferenced) {
        cli_error("%s: %d vertices are used by no face; they cannot be seeds of a mesh (give "
                  "--cloud to use the vertices as a point cloud)",
                  in, rep->unreferenced);
        tg_mesh_free(m);
        return EXIT_BAD;
    }
    if (a->collision) {
        if (!o->cloud) {
            cli_error("connect: --collision applies to point clouds (a mesh input is its own "
                      "boundary)");
            tg_mesh_free(m);
            return EXIT_BAD;
        }
        tg_mesh_report cr;
        if (tg_mesh_read(col, a->collision, TG_MESH_AUTO, &cr, &err) ||
            (col->n_tris == 0 &&
             tg_error_set(&err, TG_ERR_INVALID, "%s: collision mesh has no faces", a->collision))) {
            tg_mesh_free(m);
            return cli_fail(&err);
        }
        o->collision = col;
    }
    memset(info, 0, sizeof *info);
    if (!a->seeds && !a->seeds_all && (a->seeds = tg_prepare_auto_seeds(m->n_verts)) > 0) {
        a->seeds_auto = 1;
        cli_warn("%s: %d %s, more than %d (the paper's largest input): %s to %d seeds (--seeds N "
                 "asks for another count, --seeds all keeps every %s)",
                 in, m->n_verts, o->cloud ? "points" : "vertices", TG_PREPARE_AUTO_ABOVE,
                 o->cloud ? "thinned" : "decimated", a->seeds, o->cloud ? "point" : "vertex");
    }
    if (o->cloud && decimate && a->seeds > 0 && m->n_verts > a->seeds) {
        /* a cloud is thinned by farthest-point sampling (prepare.h) */
        tg_mesh d = {0};
        int from = 0;
        if (tg_cloud_subsample(m, a->seeds, &d, &from, &err))
            return cli_connect_fail(in, &err, m, col);
        cli_progress(quiet, "connect: thinned %d -> %d points (--seeds %d%s)", from, d.n_verts,
                     a->seeds, a->seeds_auto ? ", automatic" : "");
        info->decimated_from = from;
        tg_mesh_free(m);
        *m = d;
    }
    if (!o->cloud) {
        /* repair a mesh that does not bound a solid, decimate for --seeds (prepare.h) */
        tg_prepare_options po = {a->no_repair, a->seeds, o->odd == TG_ODD_REFUSE, !decimate};
        tg_prepare_report pr;
        tg_mesh d = {0};
        if (tg_mesh_prepare(m, &po, &d, &pr, &err)) {
            if (err.status == TG_ERR_INVALID && a->no_repair)
                snprintf(err.msg + strlen(err.msg), sizeof err.msg - strlen(err.msg),
                         " (without --no-repair it is repaired first)");
            return cli_connect_fail(in, &err, m, col);
        }
        const tg_mesh_report *cr = &pr.check;
        const tg_geom_repair_report *rr = &pr.repair;
        if (pr.repaired)
            cli_warn("%s: the mesh does not bound a solid (%d open, %d non-manifold, %d "
                     "misoriented edges, %d non-manifold vertices); repaired: %d holes closed (%d "
                     "boundary edges, %d triangles added), %d triangles turned round, %d vertices "
                     "split, %d duplicate triangles dropped%s (--no-repair refuses instead)",
                     in, cr->open_edges, cr->nonmanifold_edges, cr->misoriented_edges,
                     cr->nonmanifold_verts, rr->holes_filled, rr->hole_edges, rr->hole_faces,
                     rr->reoriented_faces, rr->split_vertices, rr->duplicate_faces,
                     rr->holes_unfilled ? "; some holes could not be closed" : "");
        if (pr.decimated_from)
            cli_progress(quiet, "connect: decimated %d -> %d vertices (--seeds %d%s)",
                         pr.decimated_from, d.n_verts, a->seeds,
                         a->seeds_auto ? ", automatic" : "");
        if (pr.decimation_short) cli_decimation_short(in, d.n_verts, a->seeds, pr.genus);
        info->decimation_short = pr.decimation_short;
        info->genus = pr.genus;
        info->repaired = pr.repaired;
        info->repair = pr.repair;
        info->decimated_from = pr.decimated_from;
        tg_mesh_free(m);
        *m = d;
    }
    /* every seed becomes a node; --odd drop removes one, --odd split adds one. Checked
     * before the ILP, so a too-large input is refused at once. */
    int nv = !decimate && a->seeds > 0 && a->seeds < m->n_verts ? a->seeds : m->n_verts;
    int nodes = nv + (nv % 2 ? (o->odd == TG_ODD_SPLIT) - (o->odd == TG_ODD_DROP) : 0);
    if (cli_too_many_nodes(in, nodes, a->max_nodes)) {
        tg_mesh_free(m);
        tg_mesh_free(col);
        return EXIT_BAD;
    }
    return 0;
}

cJSON *cli_connect_meta(const cli_connect_args *a, const char *in, const tg_mesh_report *rep,
                        const cli_connect_input *info, const tg_connect_options *o,
                        const tg_connect_result *r)
{
    cJSON *mc = cJSON_CreateObject();
    cJSON_AddStringToObject(mc, "input", in);
    cJSON_AddStringToObject(mc, "input_kind", o->cloud ? "point cloud" : "mesh");
    cJSON_AddNumberToObject(mc, "input_vertices", rep->read_verts);
    cJSON_AddNumberToObject(mc, "merged_duplicate_vertices", rep->merged_verts);
    cJSON_AddNumberToObject(mc, "dropped_degenerate_faces", rep->dropped_degenerate);
    if (info->repaired) {
        const tg_geom_repair_report *rr = &info->repair;
        cJSON *rp = cJSON_AddObjectToObject(mc, "repair");
        cJSON_AddNumberToObject(rp, "holes_filled", rr->holes_filled);
        cJSON_AddNumberToObject(rp, "hole_boundary_edges", rr->hole_edges);
        cJSON_AddNumberToObject(rp, "hole_triangles_added", rr->hole_faces);
        cJSON_AddNumberToObject(rp, "holes_unfilled", rr->holes_unfilled);
        cJSON_AddNumberToObject(rp, "triangles_turned", rr->reoriented_faces);
        cJSON_AddNumberToObject(rp, "vertices_split", rr->split_vertices);
        cJSON_AddNumberToObject(rp, "duplicate_triangles_dropped", rr->duplicate_faces);
        cJSON_AddNumberToObject(rp, "open_edges_left", rr->open_edges_after);
    }
    if (info->decimated_from) cJSON_AddNumberToObject(mc, "decimated_from", info->decimated_from);
    if (info->decimation_short) {
        cJSON *ds = cJSON_AddObjectToObject(mc, "decimation_stopped_short");
        cJSON_AddNumberToObject(ds, "asked", a->seeds);
        cJSON_AddNumberToObject(ds, "genus", info->genus);
    }
    if (a->seeds > 0) cJSON_AddNumberToObject(mc, "seeds_option", a->seeds);
    if (a->seeds_auto) cJSON_AddBoolToObject(mc, "seeds_automatic", 1);
    if (info->seed_fallback) {
        /* design's seed fallback: --seeds a->seeds reproduces the design */
        cJSON *sf = cJSON_AddObjectToObject(mc, "seed_fallback");
        cJSON_AddNumberToObject(sf, "requested", info->seeds_requested);
        cJSON_AddNumberToObject(sf, "used", a->seeds);
    }
    cJSON_AddNumberToObject(mc, "seeds", r->n_seeds);
    cJSON_AddStringToObject(mc, "odd_fix",
                            r->odd_action == 1   ? "drop"
                            : r->odd_action == 2 ? "split"
                                                 : "none");
    if (r->odd_action) cJSON_AddNumberToObject(mc, "odd_vertex", r->odd_vertex);
    if (o->cloud)
        cJSON_AddNumberToObject(mc, "knn", a->knn);
    else {
        /* the graph's hops: --hops hops_used reproduces it (with the cap off) */
        cJSON_AddNumberToObject(mc, "hops", r->hops_used ? r->hops_used : a->hops);
        if (r->hops_density_edges) {
            cJSON *hd = cJSON_AddObjectToObject(mc, "hops_density_cap");
            cJSON_AddNumberToObject(hd, "hops_requested", a->hops);
            cJSON_AddNumberToObject(hd, "max_edges_per_node", o->max_edges_per_node);
            cJSON_AddNumberToObject(hd, "edges_at_requested_hops", r->hops_density_edges);
        }
    }
    cJSON_AddNumberToObject(mc, "edges_before_pruning", r->edges_graph);
    cJSON_AddNumberToObject(mc, "edges_pruned", r->edges_pruned);
    cJSON_AddNumberToObject(mc, "edges_after_pruning", r->edges_kept);
    cJSON_AddNumberToObject(mc, "outside_cables", r->outside_cables);
    cJSON_AddNumberToObject(mc, "outside_nodes", r->outside_nodes);
    cJSON_AddNumberToObject(mc, "hull_edges", r->hull_edges);
    cJSON_AddNumberToObject(mc, "conflict_pairs", r->conflict_pairs);
    cJSON_AddNumberToObject(mc, "conflict_rows_added", r->conflict_rows);
    cli_add_num(mc, "min_strut_distance", r->conflict_distance);
    cJSON_AddBoolToObject(mc, "min_strut_distance_scaled", r->distance_scaled);
    cJSON_AddStringToObject(mc, "symmetry", a->sym);
    cJSON_AddNumberToObject(mc, "variables", r->sym_classes);
    cJSON_AddStringToObject(mc, "likelihood", tg_likelihood_name(o->likelihood));
    cJSON_AddNumberToObject(mc, "cone_weight", r->cone_weight); /* 0 after a cone fallback */
    cJSON_AddNumberToObject(mc, "cone_penalised_edges", r->cone_penalised);
    cJSON_AddNumberToObject(mc, "struts_outside_cone", r->struts_outside_cone);
    cJSON_AddNumberToObject(mc, "cone_bare_nodes", r->cone_bare_nodes);
    cJSON_AddNumberToObject(mc, "planes_used", r->planes_used);
    cJSON_AddNumberToObject(mc, "planes_warm", r->planes_warm);
    cJSON_AddNumberToObject(mc, "rounds", r->rounds);
    cJSON_AddNumberToObject(mc, "lp_separation_rounds", r->lp_rounds);
    cJSON_AddNumberToObject(mc, "planes_violated_in_final_sample", r->planes_violated_final);
    cJSON_AddNumberToObject(mc, "plane_samples", a->samples);
    cJSON_AddStringToObject(mc, "ilp_solver", tg_ilp_solver_name(o->solver));
    cJSON_AddStringToObject(mc, "ilp_backend", tg_ilp_solver_name(r->backend));
    cJSON_AddStringToObject(mc, "ilp_status", tg_ilp_outcome_name(r->ilp_outcome));
    cli_add_num(mc, "ilp_objective", r->objective);
    cli_add_num(mc, "ilp_gap", r->gap);
    cJSON_AddNumberToObject(mc, "ilp_time_limit", a->tlim);
    cJSON_AddNumberToObject(mc, "ilp_node_limit", o->node_limit);
    cJSON_AddNumberToObject(mc, "ilp_nodes", r->nodes);
    cJSON_AddBoolToObject(mc, "node_limit_hit", r->node_limit_hit);
    cJSON_AddNumberToObject(mc, "ilp_escalations", r->escalations);
    cJSON_AddBoolToObject(mc, "greedy_incumbent", r->greedy_incumbent);
    cJSON_AddBoolToObject(mc, "repaired_solution", r->repaired);
    cJSON_AddBoolToObject(mc, "wall_guard_hit", r->wall_guard_hit);
    cJSON_AddNumberToObject(mc, "seed", (double)a->seed);
    cJSON_AddStringToObject(mc, "notes", r->notes);
    return mc;
}
