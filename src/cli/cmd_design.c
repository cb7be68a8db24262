/* cmd_design.c: `tensegrity design INPUT -o OUT.json` - the whole pipeline of Sec. 4:
 * connect -> form-find (-> connectivity revision) -> constrain (when asked) -> simplify. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../design.h"
#include "../simulate.h"
#include "../tg_json.h"
#include "cli.h"
#include "connect_args.h"

void cmd_design_usage(void)
{
    puts("usage: tensegrity design INPUT -o OUT.json [options] [--seed N] [--json] [-q]\n"
         "The whole pipeline (paper Sec. 4): connectivity finding (Sec. 5.1), form-finding\n"
         "(Sec. 5.3) with connectivity revision when it fails, simplification (Sec. 5.5).\n"
         "Connectivity options (as `tensegrity connect`): --hops H, --max-edges-per-node X,\n"
         "  --knn K, --cloud,\n"
         "  --collision MESH, --seeds N|all, --likelihood L, --cone-weight W,\n"
         "  --min-strut-distance D,\n"
         "  --symmetry S, --odd drop|split, --ilp-solver auto|cbc|glpk, --ilp-time-limit T,\n"
         "  --ilp-node-limit N, --plane-samples N, --max-nodes N (refuse, exit 2, an input giving "
         "more nodes),\n"
         "  --no-repair, --units U (mm, cm, m, in, ft: what the coordinates measure)\n"
         "Seeds: without --seeds a mesh (cloud) of more than 240 vertices (points) is\n"
         "  decimated (thinned) to 30.\n"
         "Seed fallback: with --seeds N, when no strut choice fits inside the mesh or the\n"
         "  graph is too sparse at N seeds, the mesh is decimated again to 4/3 as many,\n"
         "  twice at most (said and recorded); --no-seed-fallback fails instead\n"
         "Cone fallback: the cone penalty's strut choice (--cone-weight) is form-found\n"
         "  without revision; when that fails, the same seeds are designed again with\n"
         "  --cone-weight 0 and the revisions (said and recorded); --no-cone-fallback keeps\n"
         "  the penalty throughout, revisions included\n"
         "Form-finding options (as `tensegrity formfind`): --tolerance 0.2, --step 0.002,\n"
         "  --samples 4, --max-iterations N, --no-affine, --keep-objectives, --threads 2\n"
         "  (1: every LP on one thread; the same design either way)\n"
         "Revision: --max-revisions N (default 20), --revision-order random|flex (which\n"
         "  dummy struts are removed first; default random; flex: those on the cables a\n"
         "  flex of the failed choice slackens)\n"
         "Distance fallback: when the minimal strut distance alone makes the strut ILP\n"
         "  infeasible (grid-like seeds), the struts are chosen without it and pushed apart\n"
         "  to it after form-finding (a geometric constraint); --no-distance-fallback fails\n"
         "  (exit 2) instead\n"
         "Geometric constraints (Sec. 5.4, as `tensegrity constrain`; applied after\n"
         "  form-finding, before simplification): --keep-strut-distance (enforce connect's\n"
         "  minimal strut distance again on the form-found shape), --planar I,J,K,L...,\n"
         "  --keep-shape I,J,... (the input's shape of those vertices), --forbidden MESH,\n"
         "  --constrain-tolerance T (1e-4), --constrain-max-rounds N (40). Node indices are\n"
         "  the input's vertex indices (after the odd-count repair, which is reported).\n"
         "Balancing (after simplification, on by default; --no-balance gives the paper's\n"
         "  pipeline alone): the nodes move a little so that the smallest cable tension\n"
         "  rises (see `tensegrity help balance`; --balance is accepted and changes nothing),\n"
         "  --balance-budget B (0.02 of the diagonal per coordinate; capped so that no\n"
         "  node ends farther than --tolerance from its seed); it brings no two struts\n"
         "  under connect's --min-strut-distance (0.01 of the diagonal) that were not\n"
         "  already, and with --balance-min-insertion A (degrees; fab's minimum is 20) no\n"
         "  cable under A to its strut's axis that was not already. Balance fallback:\n"
         "  when the balanced design's smallest cable tension stays under balancing's\n"
         "  target (5 % of the largest), the form-found shape is balanced, simplified\n"
         "  keeping a certified stress (criterion stress at 0.001) and balanced again;\n"
         "  kept when its smallest tension is larger (said and recorded);\n"
         "  --no-balance-fallback skips it\n"
         "Validation: --simulate runs `tensegrity simulate` (Sec. 6.1: a random load and a\n"
         "  drop, defaults, the design's seed) on the result: meta.simulate and the summary\n"
         "  give the verdicts (information only: the exit code stays that of the design)\n"
         "Simplification: --simplify-criterion rigid|prestress|stress (default rigid; stress\n"
         "  with --simplify-min-tension-ratio R, see `tensegrity help simplify`), --no-batch,\n"
         "  --no-stress (no stress certificate: the LP decides every removal), --no-dual\n"
         "  (no dual single-cable test: the LP decides every single cable),\n"
         "  --no-simplify, --simplify-max-tests N, --simplify-time-limit S (a budget: the\n"
         "  cables not tested by then are kept; see `tensegrity help simplify`),\n"
         "  --simplify-max-repairs N (the final verification's repairs, default 64)\n"
         "--seed N seeds every stage (default 1); --keep-failed writes the last shape when no\n"
         "stable design is found (meta.design.stable = false).\n"
         "Exit 0 stable design written, 1 no stable design found (the stage and why are\n"
         "printed), 2 invalid input, 130 interrupted.");
}

typedef struct pctx {
    int quiet;
} pctx;

static void on_progress(void *ctx, const char *stage, const char *msg)
{
    pctx *p = ctx;
    cli_progress(p->quiet, "design: %-8s %s", stage, msg);
}

int cmd_design(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *crit = "rigid", *rorder = "random";
    int json = 0, quiet = 0, keep_failed = 0, no_affine = 0, no_batch = 0, no_stress = 0,
        no_dual = 0, no_simplify = 0;
    int samples = 4, max_it = 0, max_rev = 20, threads = 2;
    double tol = 0.2, step = 0.002, stime = 0, smin_ratio = 0;
    int srep = CLI_UNSET;
    int smax = 0, keep_dist = 0, crounds = 0, balance = 0, simulate = 0, no_fallback = 0;
    int no_seed_fallback = 0, no_cone_fallback = 0, no_balance_fallback = 0, keep_obj = 0;
    int no_balance = 0;
    double ctol = 0, bbudget = 0, bins = 0;
    const char *forbidden = NULL;
    cli_groups planar = {0}, shape = {0};
    cli_connect_args a;
    cli_connect_args_init(&a);
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_connect_arg(argc, argv, &i, &a)) ||
            (r = cli_double(argc, argv, &i, "--tolerance", &tol)) ||
            (r = cli_double(argc, argv, &i, "--step", &step)) ||
            (r = cli_int(argc, argv, &i, "--samples", &samples)) ||
            (r = cli_int(argc, argv, &i, "--max-iterations", &max_it)) ||
            (r = cli_int(argc, argv, &i, "--max-revisions", &max_rev)) ||
            (r = cli_int(argc, argv, &i, "--threads", &threads)) ||
            (r = cli_string(argc, argv, &i, "--simplify-criterion", &crit)) ||
            (r = cli_int(argc, argv, &i, "--simplify-max-tests", &smax)) ||
            (r = cli_int(argc, argv, &i, "--simplify-max-repairs", &srep)) ||
            (r = cli_double(argc, argv, &i, "--simplify-time-limit", &stime)) ||
            (r = cli_double(argc, argv, &i, "--simplify-min-tension-ratio", &smin_ratio)) ||
            (r = cli_string(argc, argv, &i, "--revision-order", &rorder)) ||
            (r = cli_flag(argv, &i, "--no-affine", &no_affine)) ||
            (r = cli_flag(argv, &i, "--keep-objectives", &keep_obj)) ||
            (r = cli_flag(argv, &i, "--no-batch", &no_batch)) ||
            (r = cli_flag(argv, &i, "--no-stress", &no_stress)) ||
            (r = cli_flag(argv, &i, "--no-dual", &no_dual)) ||
            (r = cli_flag(argv, &i, "--no-simplify", &no_simplify)) ||
            (r = cli_flag(argv, &i, "--keep-failed", &keep_failed)) ||
            (r = cli_flag(argv, &i, "--keep-strut-distance", &keep_dist)) ||
            (r = cli_flag(argv, &i, "--balance", &balance)) ||
            (r = cli_flag(argv, &i, "--no-balance", &no_balance)) ||
            (r = cli_flag(argv, &i, "--simulate", &simulate)) ||
            (r = cli_flag(argv, &i, "--no-distance-fallback", &no_fallback)) ||
            (r = cli_flag(argv, &i, "--no-seed-fallback", &no_seed_fallback)) ||
            (r = cli_flag(argv, &i, "--no-cone-fallback", &no_cone_fallback)) ||
            (r = cli_flag(argv, &i, "--no-balance-fallback", &no_balance_fallback)) ||
            (r = cli_double(argc, argv, &i, "--balance-budget", &bbudget)) ||
            (r = cli_double(argc, argv, &i, "--balance-min-insertion", &bins)) ||
            (r = cli_string(argc, argv, &i, "--forbidden", &forbidden)) ||
            (r = cli_double(argc, argv, &i, "--constrain-tolerance", &ctol)) ||
            (r = cli_int(argc, argv, &i, "--constrain-max-rounds", &crounds)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) goto bad;
            continue;
        }
        const char *list = NULL;
        if ((r = cli_string(argc, argv, &i, "--planar", &list))) {
            if (r < 0 || cli_group_add(&planar, "--planar", list)) goto bad;
            continue;
        }
        if ((r = cli_string(argc, argv, &i, "--keep-shape", &list))) {
            if (r < 0 || cli_group_add(&shape, "--keep-shape", list)) goto bad;
            continue;
        }
        if (cli_positional("design", argv[i], &in)) goto bad;
    }
    if (threads < 1 || threads > 2) {
        cli_error("design: --threads must be 1 or 2 (got %d)", threads);
        goto bad;
    }
    if (ctol < 0 || crounds < 0) {
        cli_error("design: --constrain-tolerance and --constrain-max-rounds must be >= 0");
        goto bad;
    }
    if (bbudget < 0 || bbudget > 1) {
        cli_error("design: --balance-budget must be in [0, 1] (a fraction of the diagonal)");
        goto bad;
    }
    if (!(bins >= 0 && bins < 90)) {
        cli_error("design: --balance-min-insertion must be in [0, 90) degrees");
        goto bad;
    }
    if (no_balance && (balance || bbudget > 0 || bins > 0)) {
        cli_error("design: --no-balance contradicts %s", balance       ? "--balance"
                                                         : bbudget > 0 ? "--balance-budget"
                                                                       : "--balance-min-insertion");
        goto bad;
    }
    if (!in || !out) {
        cli_error("design: %s",
                  !in ? "no input mesh or point cloud given" : "no output given (-o OUT.json)");
        goto bad;
    }
    if (!(tol > 0) || !(step > 0) || step > tol || tol > 10) {
        cli_error("design: need 0 < --step <= --tolerance <= 10 (got step %g, tolerance %g)", step,
                  tol);
        goto bad;
    }
    if (samples < 1 || samples > 1000 || max_it < 0 || max_rev < 0 || max_rev > 1000) {
        cli_error("design: out of range: --samples 1..1000, --max-iterations >= 0, "
                  "--max-revisions 0..1000");
        goto bad;
    }
    if (smax < 0 || stime < 0 || (srep < 0 && srep != CLI_UNSET)) {
        cli_error("design: --simplify-max-tests, --simplify-max-repairs and "
                  "--simplify-time-limit must be >= 0");
        goto bad;
    }
    if (smin_ratio != 0 && strcmp(crit, "stress")) {
        cli_error("design: --simplify-min-tension-ratio is for --simplify-criterion stress");
        return EXIT_BAD;
    }
    if (strcmp(crit, "rigid") && strcmp(crit, "prestress") && strcmp(crit, "stress")) {
        cli_error("design: --simplify-criterion must be rigid, prestress or stress (got '%s')",
                  crit);
        goto bad;
    }
    if (strcmp(rorder, "flex") && strcmp(rorder, "random")) {
        cli_error("design: --revision-order must be flex or random (got '%s')", rorder);
        goto bad;
    }
    tg_design_options o;
    tg_design_options_default(&o);
    o.revision_order = !strcmp(rorder, "flex") ? TG_REVISION_FLEX_FIRST : TG_REVISION_RANDOM;
    tg_mesh m = {0}, col = {0};
    tg_mesh_report rep;
    cli_connect_input info = {0};
    int rc = cli_connect_setup(&a, in, quiet, 0, &m, &col, &rep, &info, &o.connect);
    if (rc) {
        cli_groups_free(&planar);
        cli_groups_free(&shape);
        return rc;
    }
    tg_mesh zone = {0};
    if (forbidden) {
        tg_error zerr = {0};
        if (tg_mesh_read(&zone, forbidden, TG_MESH_AUTO, NULL, &zerr) ||
            (zone.n_tris == 0 && tg_error_set(&zerr, TG_ERR_INVALID,
                                              "%s: the forbidden zone has no faces", forbidden))) {
            rc = cli_fail(&zerr);
            tg_mesh_free(&zone);
            tg_mesh_free(&m);
            tg_mesh_free(&col);
            cli_groups_free(&planar);
            cli_groups_free(&shape);
            return rc;
        }
        o.constraints.forbidden = &zone;
    }
    o.constraints.planar = (tg_node_groups){planar.n, planar.start, planar.nodes};
    o.constraints.shape = (tg_node_groups){shape.n, shape.start, shape.nodes};
    o.keep_strut_distance = keep_dist;
    o.balance = !no_balance;
    o.no_distance_fallback = no_fallback;
    o.balance_options.budget = bbudget;
    o.balance_options.min_insertion_deg = bins;
    o.constrain.tolerance = ctol;
    o.constrain.max_rounds = crounds;
    o.formfind.tolerance = tol;
    o.formfind.step = step;
    o.formfind.samples = samples;
    o.formfind.max_iterations = max_it;
    o.formfind.threads = threads;
    o.formfind.no_affine = no_affine;
    o.formfind.keep_objectives = keep_obj;
    o.formfind.seed = a.seed;
    o.simplify.criterion = !strcmp(crit, "prestress") ? TG_SIMPLIFY_PRESTRESS
                           : !strcmp(crit, "stress")  ? TG_SIMPLIFY_STRESS
                                                      : TG_SIMPLIFY_RIGID;
    o.simplify.min_tension_ratio = smin_ratio;
    o.simplify.no_batch = no_batch;
    o.simplify.no_stress = no_stress;
    o.simplify.no_dual = no_dual;
    o.simplify.max_tests = smax;
    o.simplify.max_repairs = cli_max_repairs(srep);
    o.simplify.time_limit = stime;
    o.simplify.seed = a.seed;
    o.no_simplify = no_simplify;
    o.max_revisions = max_rev > 0 ? max_rev : -1; /* an explicit 0: no revision at all */
    o.seed = a.seed;
    o.prepare.seeds = a.seeds;
    o.prepare.no_repair = a.no_repair;
    o.no_seed_fallback = no_seed_fallback;
    o.no_cone_fallback = no_cone_fallback;
    o.no_balance_fallback = no_balance_fallback;
    o.interrupt = &cli_interrupted;
    pctx pc = {quiet};
    o.progress = on_progress;
    o.progress_ctx = &pc;

    tg_error err = {0};
    tg_design_result r;
    tg_status dst = tg_design(&m, &o, &r, &err);
    if (!dst && r.seed_tries)
        cli_warn("design: %s: %s; used --seeds %d (--no-seed-fallback fails instead)", in,
                 r.seed_fallback_why, r.seeds_used);
    if (!dst && r.seed_tries) a.seeds = r.seeds_used; /* meta.connect: what reproduces it */
    if (!dst && r.cone_fallback && r.stable)
        cli_warn("design: %s: the cone penalty's strut choice gave no stable design (%s); "
                 "designed with --cone-weight 0 (--no-cone-fallback keeps the penalty)",
                 in, r.cone_fallback_why);
    info.seed_fallback = !dst && r.seed_tries;
    info.seeds_requested = r.seeds_requested;
    info.decimated_from = r.prepare.decimated_from;
    info.decimation_short = r.prepare.decimation_short;
    info.genus = r.prepare.genus;
    if (!dst && r.prepare.decimation_short)
        cli_decimation_short(in, r.prepare.decimated_to, r.seeds_used, r.prepare.genus);
    if (dst) {
        tg_mesh_free(&zone);
        cli_groups_free(&planar);
        cli_groups_free(&shape);
        return cli_connect_fail(in, &err, &m, &col);
    }
    if (r.connect.notes[0]) cli_warn("%s", r.connect.notes);
    rc = 0;
    if (!r.stable) {
        cli_error("design: %s: no stable design found: stage %s: %s", in,
                  r.failed_stage ? r.failed_stage : "?", r.why);
        /* an infeasible strut ILP is an input problem, as for `connect` */
        rc = r.failed_stage && !strcmp(r.failed_stage, "connect") ? EXIT_BAD : EXIT_NO;
    }
    char *dm = tg_design_meta_json(&r, &o);
    if (dm && forbidden) {
        /* the library knows the zone as a mesh; the file that held it is the CLI's */
        cJSON *dj = cJSON_Parse(dm);
        cJSON *par = dj ? cJSON_GetObjectItem(dj, "parameters") : NULL;
        if (par) cJSON_AddStringToObject(par, "forbidden_mesh", forbidden);
        char *t = par ? tg_json_print(dj) : NULL;
        if (t) {
            free(dm);
            dm = t;
        }
        cJSON_Delete(dj);
    }
    cJSON *cm = r.connect.structure.nodes
                    ? cli_connect_meta(&a, in, &rep, &info, &o.connect, &r.connect)
                    : NULL;
    char *cmt = cm ? tg_json_print(cm) : NULL;
    int written = 0;
    /* Sec. 6.1's simulation of the result, when asked */
    tg_simulate_result sim = {0};
    char *smj = NULL;
    if (simulate && r.stable && r.structure.nodes) {
        tg_simulate_options so;
        tg_simulate_options_default(&so);
        so.seed = o.seed;
        so.interrupt = &cli_interrupted;
        cli_progress(quiet, "design: simulate: a random load and a drop (Sec. 6.1)");
        if (tg_simulate(&r.structure, &so, &sim, &err) || !(smj = tg_simulate_json(&sim, &so))) {
            rc = cli_fail(&err);
            goto cleanup;
        }
    }
    if (r.structure.nodes && (r.stable || keep_failed)) {
        /* --units: the file says what its coordinates measure (fab scales by it) */
        if (a.units) snprintf(r.structure.units, sizeof r.structure.units, "%s", a.units);
        if (!dm || (cmt && tg_structure_meta_set(&r.structure, "connect", cmt, &err)) ||
            (smj && tg_structure_meta_set(&r.structure, "simulate", smj, &err)) ||
            tg_structure_meta_set(&r.structure, "design", dm, &err) ||
            cli_write_design(&r.structure, out, &err)) {
            if (!dm) tg_error_set(&err, TG_ERR_NOMEM, "design: out of memory");
            rc = cli_fail(&err);
        } else {
            written = 1;
        }
    }
    if (json) {
        cJSON *j = cJSON_Parse(dm ? dm : "{}");
        if (j) {
            cJSON_AddStringToObject(j, "input", in);
            cJSON_AddStringToObject(j, "output", written ? out : "");
            cJSON_AddBoolToObject(j, "written", written);
            if (smj) cJSON_AddItemToObject(j, "simulate", cJSON_Parse(smj));
            char *t = cJSON_Print(j);
            if (t) puts(t);
            free(t);
            cJSON_Delete(j);
        }
    } else if (!quiet || written) {
        printf("design %s: %s\n", in, r.stable ? "stable" : "NO STABLE DESIGN");
        if (r.connect.hops_density_edges)
            printf("  seeds %d, graph edges %d (%d hops: %d edges at %d were over the density "
                   "cap), struts %d\n",
                   r.seeds, r.edges_kept, r.connect.hops_used, r.connect.hops_density_edges,
                   o.connect.hops, r.struts);
        else
            printf("  seeds %d, graph edges %d, struts %d\n", r.seeds, r.edges_kept, r.struts);
        if (r.stable || r.cables_final > 0)
            printf("  cables %d after connect -> %d after simplification\n", r.cables_connect,
                   r.cables_final);
        else
            printf("  cables %d after connect (simplification not reached)\n", r.cables_connect);
        if (r.simplify_stopped)
            printf("  simplification stopped by --simplify-%s: %d cable(s) kept untested\n",
                   r.simplify_stopped == TG_SIMPLIFY_MAX_TESTS ? "max-tests" : "time-limit",
                   r.simplify_untested);
        printf("  form-finding: %d iterations, delta %.4f, Delta %.4f (of the diagonal; "
               "tolerance %g)\n",
               r.formfind_iterations, r.delta, r.Delta, tol);
        printf("  connectivity revisions: %d (%d form-finding probes)\n", r.revisions,
               r.revision_formfinds);
        if (r.connect.structure.nodes)
            printf("  equilibrium cone: %d of %d struts outside their cables' cone at the start "
                   "(cone weight %g)%s\n",
                   r.connect.struts_outside_cone, r.struts, r.connect.cone_weight,
                   r.cone_fallback ? "; the cone penalty's design had failed (cone fallback)" : "");
        if (r.distance_fallback)
            printf("  connect: the minimal strut distance %.4g alone made the strut ILP "
                   "infeasible; struts chosen without it, then pushed apart to it by the "
                   "constrain stage (--no-distance-fallback: fail instead)\n",
                   r.fallback_distance);
        if (r.constrained)
            printf("  geometric constraints: %s after %d round(s); worst residual %.3g -> %.3g, "
                   "Delta %.4f from the form-found shape%s\n",
                   r.constrain.satisfied && r.constrain.stable ? "met" : "NOT met",
                   r.constrain.rounds, r.constrain.before.worst, r.constrain.after.worst,
                   r.constrain.Delta,
                   r.constrain.overshoot_round ? " (struts pushed past the distance once the "
                                                 "plain rounds had stalled)"
                                               : "");
        char rigid_route[160];
        if (!r.fallback_unbalanced)
            snprintf(rigid_route, sizeof rigid_route,
                     "the paper's simplification balanced to %.3g %% only (target %g %%)",
                     100 * r.fallback_rigid_ratio, 100 * r.fallback_target);
        else
            snprintf(rigid_route, sizeof rigid_route,
                     "the paper's simplification could not be balanced (no first-order rigid "
                     "start with every cable in tension)");
        if (r.balance_fallback == 2)
            printf("  balance fallback: %s; the stress route (criterion stress at %g) balanced "
                   "to %.4g %%: kept\n",
                   rigid_route, r.fallback_min_tension_ratio, 100 * r.fallback_ratio);
        else if (r.balance_fallback == 1)
            printf("  balance fallback: %s; the stress route not kept: %s\n", rigid_route,
                   r.balance_fallback_why);
        if (r.prebalanced)
            printf("  balanced before simplification (criterion stress): smallest cable tension "
                   "%.3g -> %.3g of the largest, nodes moved up to %.4f of the diagonal\n",
                   r.pre_ratio_before, r.pre_ratio_after, r.pre_Delta);
        if (r.balanced)
            printf("  balanced: smallest cable tension %.4g %% -> %.4g %% of the largest, nodes "
                   "moved up to %.4f of the diagonal\n",
                   100 * r.ratio_before, 100 * r.ratio_after, r.balance_Delta);
        if (r.balanced && (r.balance_strut_distance > 0 || r.balance_insertion > 0)) {
            printf("  balancing kept");
            if (r.balance_strut_distance > 0)
                printf(" struts >= %.4g apart (%d pairs already closer)", r.balance_strut_distance,
                       r.balance_distance_under);
            if (r.balance_insertion > 0)
                printf("%s cables >= %g deg off their struts' axes (%d already under it)",
                       r.balance_strut_distance > 0 ? "," : "", r.balance_insertion,
                       r.balance_insertion_under);
            printf("\n");
        }
        if (!r.balanced && r.balance_skipped[0])
            printf("  balancing skipped: %s\n", r.balance_skipped);
        if (r.checked && (r.Delta_final != r.Delta || r.delta_final != r.delta))
            printf("  final shape: delta %.4f, Delta %.4f of the diagonal from the seeds "
                   "(form-finding%s%s)\n",
                   r.delta_final, r.Delta_final, r.constrained ? ", constraints" : "",
                   r.balanced || r.prebalanced ? ", balancing" : "");
        if (r.checked && r.closest_a >= 0) {
            double l = tg_structure_diagonal(&r.structure), D = r.connect.conflict_distance;
            printf("  closest struts: %d and %d, %.4g apart axis to axis (%.3g of the diagonal)",
                   r.closest_a, r.closest_b, r.closest_struts, r.closest_struts / l);
            if (r.constrain_distance > 0)
                printf("; the constraint holds %.4g\n", r.constrain_distance);
            else if (D > 0 && r.closest_struts < D)
                printf(", under connect's %.4g, which holds at the seeds only: fab's tube_tube "
                       "checks the real tubes, --keep-strut-distance keeps it (README)\n",
                       D);
            else
                printf("\n");
        }
        printf("  stability class: %s\n",
               r.checked ? tg_stability_class_name(r.cls) : "none (no final check)");
        if (r.checked && isfinite(r.tension_ratio)) {
            const char *adv = tg_design_prestress_advice(&r);
            printf("  prestress: the smallest cable tension is %.3g %% of the largest%s%s%s\n",
                   100 * r.tension_ratio, adv ? " (" : "", adv ? adv : "", adv ? ")" : "");
        }
        if (smj)
            printf("  simulation (Sec. 6.1): random load %s (peak deformation %.3g), drop %s "
                   "(%.3g): %s\n",
                   tg_sim_verdict_name(sim.load.verdict), sim.load.peak,
                   tg_sim_verdict_name(sim.drop.verdict), sim.drop.peak,
                   sim.rigid    ? "behaves rigidly"
                   : r.balanced ? "does not behave rigidly (balanced already: a larger "
                                  "--balance-budget may help)"
                                : "does not behave rigidly (balancing, without --no-balance, "
                                  "may help)");
        printf("  seconds: connect %.2f, formfind %.2f, revise %.2f, constrain %.2f, simplify "
               "%.2f, balance %.2f, check %.2f, ",
               r.seconds_connect, r.seconds_formfind, r.seconds_revise, r.seconds_constrain,
               r.seconds_simplify, r.seconds_balance, r.seconds_check);
        /* the stages above are the kept try's: say where the rest of the total went */
        if (r.seconds_set_aside > 0)
            printf("tries set aside by the %s fallback %.2f, ",
                   r.seed_tries && r.cone_fallback ? "seed and cone"
                   : r.seed_tries                  ? "seed"
                                                   : "cone",
                   r.seconds_set_aside);
        printf("total %.2f\n", r.seconds_total);
        if (written)
            printf("  written: %s%s\n", out, r.stable ? "" : " (meta.design.stable = false)");
    }
cleanup:
    free(smj);
    free(dm);
    free(cmt);
    cJSON_Delete(cm);
    tg_design_result_free(&r);
    tg_mesh_free(&m);
    tg_mesh_free(&col);
    tg_mesh_free(&zone);
    cli_groups_free(&planar);
    cli_groups_free(&shape);
    return rc;
bad:
    cli_groups_free(&planar);
    cli_groups_free(&shape);
    return EXIT_BAD;
}
