/* cmd_truss.c: `tensegrity truss IN.json -o OUT.json` - cables that let a truss's struts
 * carry compression only (truss.h, paper Sec. 6.2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../truss.h"
#include "cli.h"

void cmd_truss_usage(void)
{
    puts("usage: tensegrity truss IN.json -o OUT.json [--knn K | --hops H] [--clearance D]\n"
         "         [--collision MESH] [--seed N] [--no-batch] [--lp-time-limit S]\n"
         "         [--max-tests N] [--time-limit S] [--json] [-q]\n"
         "Removing tension from a truss (paper Sec. 6.2): IN.json's struts are a truss whose\n"
         "struts may share nodes; they are taken to carry compression only. Candidate cables\n"
         "join every node to its K nearest nodes (default 12; --hops H: every pair joined by\n"
         "at most H struts instead), minus the struts themselves and every candidate that\n"
         "comes closer than D (model units; default 1/1000 of the bounding-box diagonal) to a\n"
         "strut or node it does not end at, or that goes through the collision mesh (a\n"
         "passage to keep free). IN.json's own cables are kept as candidates. If the truss\n"
         "with every candidate is first-order rigid (Sec. 5.2), the redundant ones are\n"
         "removed as `simplify` does (Sec. 5.5; --no-batch, --lp-time-limit, --max-tests,\n"
         "--time-limit as there). Nodes and struts are never moved.\n"
         "Exit 0 written (stable: `check --allow-impure` agrees), 1 even every candidate\n"
         "leaves it flexible (nothing written), 2 invalid input.");
}

int cmd_truss(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *collision = NULL;
    int json = 0, quiet = 0, no_batch = 0;
    tg_truss_options o;
    tg_truss_options_default(&o);
    double clearance = NAN;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_int(argc, argv, &i, "--knn", &o.knn)) ||
            (r = cli_int(argc, argv, &i, "--hops", &o.hops)) ||
            (r = cli_double(argc, argv, &i, "--clearance", &clearance)) ||
            (r = cli_string(argc, argv, &i, "--collision", &collision)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_double(argc, argv, &i, "--lp-time-limit", &o.simplify.lp_time_limit)) ||
            (r = cli_int(argc, argv, &i, "--max-tests", &o.simplify.max_tests)) ||
            (r = cli_double(argc, argv, &i, "--time-limit", &o.simplify.time_limit)) ||
            (r = cli_flag(argv, &i, "--no-batch", &no_batch)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("truss", argv[i], &in)) return EXIT_BAD;
    }
    if (cli_need_in_out("truss", in, out)) return EXIT_BAD;
    if (o.knn < 1 || o.hops < 0) {
        cli_error("truss: %s", o.knn < 1 ? "--knn must be at least 1" : "--hops must be >= 0");
        return EXIT_BAD;
    }
    if (clearance == clearance) { /* given */
        if (!(clearance >= 0) || !isfinite(clearance)) {
            cli_error("truss: --clearance must be a distance >= 0 (got %g)", clearance);
            return EXIT_BAD;
        }
        o.clearance = clearance;
    }
    if (o.simplify.lp_time_limit < 0 || o.simplify.max_tests < 0 || o.simplify.time_limit < 0) {
        cli_error("truss: --lp-time-limit, --max-tests and --time-limit must be >= 0");
        return EXIT_BAD;
    }
    o.simplify.no_batch = no_batch;
    o.simplify.seed = o.seed; /* what tg_truss uses; meta.simplify records it */
    o.simplify.interrupt = &cli_interrupted;
    cli_simplify_ctx pc = {"truss: simplify: ", quiet, -1};
    o.simplify.progress = cli_on_simplify;
    o.simplify.progress_ctx = &pc;
    cli_stage_ctx sc_ctx = {"truss", quiet};
    o.progress = cli_on_stage;
    o.progress_ctx = &sc_ctx;

    tg_error err = {0};
    tg_structure s = {0};
    tg_mesh col = {0};
    tg_validate_options vo = {1};
    if (tg_structure_read(&s, in, &vo, &err)) return cli_fail(&err);
    if (collision) {
        if (tg_mesh_read(&col, collision, TG_MESH_AUTO, NULL, &err) ||
            (col.n_tris == 0 &&
             tg_error_set(&err, TG_ERR_INVALID, "%s: collision mesh has no faces", collision))) {
            tg_structure_free(&s);
            tg_mesh_free(&col);
            return cli_fail(&err);
        }
        o.collision = &col;
    }
    cli_progress(quiet, "truss: %d nodes, %d struts, %d cables given", s.n_nodes, s.n_struts,
                 s.n_cables);
    tg_truss_result r;
    int rc = 0;
    if (tg_truss(&s, &o, &r, &err)) {
        rc = cli_fail(&err);
        goto done;
    }
    char *tmeta = tg_truss_meta_json(&r, &o);
    char *smeta = r.stable ? tg_simplify_meta_json(&r.simplify, &o.simplify) : NULL;
    if (!tmeta || (r.stable && !smeta)) {
        cli_error("truss: out of memory");
        rc = EXIT_BAD;
    } else if (!r.stable) {
        rc = EXIT_NO;
    } else if (cli_write_variant(&r.simplify.shape, out, "truss", tmeta, smeta, &err)) {
        rc = cli_fail(&err);
    }
    if (json && tmeta) {
        cli_print_variant_json(in, rc == 0 ? out : NULL, "truss", tmeta, smeta,
                               r.stable ? NULL : r.why);
    } else if (tmeta) {
        printf("%s: %d nodes, %d struts\n", in, s.n_nodes, s.n_struts);
        printf("  candidate cables: %d (%s %d; %d given), %d too close to a strut or node "
               "(clearance %.4g), %d through the collision mesh: %d tested\n",
               r.candidates, o.hops > 0 ? "hops" : "knn", o.hops > 0 ? o.hops : o.knn,
               r.input_cables, r.pruned_clearance, r.clearance, r.pruned_collision,
               r.cables_tested);
        if (!r.stable) {
            printf("  no cable set found: %s\n", r.why);
        } else {
            printf("  cables %d -> %d (%d indispensable by their own LP, %d by a batch's flex, "
                   "%d by the 4-members-per-node rule)\n",
                   r.simplify.cables_before, r.simplify.cables_after, r.simplify.indispensable_lp,
                   r.simplify.indispensable_witness, r.simplify.indispensable_degree);
            if (r.simplify.stopped)
                printf("  stopped by --%s: %d cable(s) kept untested (the result is verified "
                       "stable)\n",
                       r.simplify.stopped == TG_SIMPLIFY_MAX_TESTS ? "max-tests" : "time-limit",
                       r.simplify.untested_kept);
            printf("  %.3fs in all (candidates %.3f, check %.3f, simplify %.3f)\n", r.seconds,
                   r.seconds_candidates, r.seconds_check, r.simplify.seconds);
            if (rc == 0) printf("  written: %s\n", out);
        }
    }
    free(tmeta);
    free(smeta);
    tg_truss_result_free(&r);
done:
    tg_structure_free(&s);
    tg_mesh_free(&col);
    return rc;
}
