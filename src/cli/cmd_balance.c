/* cmd_balance.c: `tensegrity balance IN.json -o OUT.json` - raise the smallest cable
 * tension by moving the nodes a little (balance.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../balance.h"
#include "cli.h"

void cmd_balance_usage(void)
{
    puts("usage: tensegrity balance IN.json -o OUT.json [--budget B] [--target R]\n"
         "         [--max-iterations N] [--min-strut-distance D] [--min-insertion A]\n"
         "         [--seed N] [--json] [-q]\n"
         "Moves the nodes of a stable structure a little so that the smallest cable tension\n"
         "of its most even self-stress (check's tension_ratio, what fab uses) rises: a cable\n"
         "with a tiny share of the load stays slack when the structure is tensioned by hand.\n"
         "Every coordinate moves at most B times the bounding-box diagonal (default 0.02);\n"
         "stops at ratio R (default 0.05, five times fab's low_tension threshold; 1: as high\n"
         "as it goes) or after N iterations (default 300).\n"
         "Members never change; the result is first-order rigid (tested, seed N).\n"
         "No two struts at least D apart (model units; default 0.01 of the diagonal,\n"
         "connect's) end closer; pairs already closer are not watched, nor any with\n"
         "--min-strut-distance 0.\n"
         "With --min-insertion A (degrees; fab's minimum is 20), no cable at or above A to\n"
         "the axis of a strut at its node ends under it (default 0: not watched).\n"
         "Run it after simplification (`design` does by default; --no-balance skips it).\n"
         "Exit 0 written, 2 invalid input (including an input that is not rigid).");
}

static void on_progress(void *ctx, const tg_balance_progress *p)
{
    if (p->iteration % 10) return;
    cli_progress(*(int *)ctx,
                 "balance: iteration %d, %d steps kept, tension ratio %.4g, trust radius %.3g",
                 p->iteration, p->accepted, p->ratio, p->radius);
}

int cmd_balance(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int json = 0, quiet = 0;
    double dist = NAN, ins = NAN;
    tg_balance_options o = {0};
    o.seed = 1;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_double(argc, argv, &i, "--budget", &o.budget)) ||
            (r = cli_double(argc, argv, &i, "--target", &o.target)) ||
            (r = cli_int(argc, argv, &i, "--max-iterations", &o.max_iterations)) ||
            (r = cli_double(argc, argv, &i, "--min-strut-distance", &dist)) ||
            (r = cli_double(argc, argv, &i, "--min-insertion", &ins)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("balance", argv[i], &in)) return EXIT_BAD;
    }
    if (cli_need_in_out("balance", in, out)) return EXIT_BAD;
    if (o.budget < 0 || o.budget > 1 || o.target < 0 || o.target > 1 || o.max_iterations < 0) {
        cli_error("balance: --budget and --target must be in [0, 1], --max-iterations >= 0");
        return EXIT_BAD;
    }
    if (!isnan(dist)) {
        if (!(dist >= 0) || !isfinite(dist)) {
            cli_error("balance: --min-strut-distance must be >= 0 (model units; 0: not watched)");
            return EXIT_BAD;
        }
        o.min_strut_distance = dist > 0 ? dist : -1;
    }
    if (!isnan(ins)) {
        if (!(ins >= 0 && ins < 90)) {
            cli_error("balance: --min-insertion must be in [0, 90) degrees (0: not watched)");
            return EXIT_BAD;
        }
        o.min_insertion_deg = ins;
    }
    o.interrupt = &cli_interrupted;
    o.progress = on_progress;
    o.progress_ctx = &quiet;
    tg_error err = {0};
    tg_structure s = {0};
    if (tg_structure_read(&s, in, NULL, &err)) return cli_fail(&err);
    cli_progress(quiet, "balance: %d nodes, %d struts, %d cables", s.n_nodes, s.n_struts,
                 s.n_cables);
    tg_balance_result r;
    if (tg_balance(&s, &o, &r, &err)) {
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    int rc = 0;
    char *meta = tg_balance_meta_json(&r, &o);
    if (!meta) {
        cli_error("balance: out of memory");
        rc = EXIT_BAD;
    } else {
        if (tg_structure_meta_set(&r.shape, "balance", meta, &err) ||
            cli_write_design(&r.shape, out, &err))
            rc = cli_fail(&err);
    }
    if (json && meta) {
        cli_print_meta_json(meta, in, rc == 0 ? out : NULL, -1);
    } else if (meta) {
        printf("%s: %d nodes, %d struts, %d cables\n", in, s.n_nodes, s.n_struts, s.n_cables);
        printf("  smallest cable tension / largest: %.4g %% -> %.4g %%\n", 100 * r.ratio_before,
               100 * r.ratio_after);
        printf("  %d iterations (%d steps kept%s), nodes moved: delta %.4g, Delta %.4g of the "
               "diagonal; first-order rigid: %s, %.3fs\n",
               r.iterations, r.accepted,
               r.backtracked ? "; the last ones were not rigid and were undone" : "", r.delta,
               r.Delta, r.rigid ? "yes" : "NO", r.seconds);
        if (r.strut_distance_kept > 0)
            printf("  closest struts: %.4g -> %.4g apart (pairs at least %.4g apart stay so; %d "
                   "closer at the input not watched)\n",
                   r.strut_distance_before, r.strut_distance_after, r.strut_distance_kept,
                   r.strut_distance_unwatched);
        else if (isfinite(r.strut_distance_before))
            printf("  closest struts: %.4g -> %.4g apart (not watched)\n", r.strut_distance_before,
                   r.strut_distance_after);
        if (isfinite(r.insertion_before) && r.insertion_kept > 0)
            printf("  smallest insertion angle: %.2f -> %.2f deg (cables at %g deg or more stay "
                   "so; %d under it at the input not watched)\n",
                   r.insertion_before, r.insertion_after, r.insertion_kept, r.insertion_unwatched);
        else if (isfinite(r.insertion_before))
            printf("  smallest insertion angle: %.2f -> %.2f deg (not watched)\n",
                   r.insertion_before, r.insertion_after);
        if (rc == 0) printf("  written: %s\n", out);
    }
    free(meta);
    tg_balance_result_free(&r);
    tg_structure_free(&s);
    return rc;
}
