/* cmd_support.c: `tensegrity support SCENE.json -o OUT.json` - a tensegrity support structure
 * for rigid objects (support.h, paper Sec. 6.2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../support.h"
#include "cli.h"

void cmd_support_usage(void)
{
    puts("usage: tensegrity support SCENE.json -o OUT.json [--struts N] [--max-struts M]\n"
         "         [--knn K] [--sphere-scale F] [--strut-gap D] [--clearance D] [--seed N]\n"
         "         [--ff-tolerance T] [--max-rounds R] [--no-batch] [--lp-time-limit S]\n"
         "         [--max-tests N] [--time-limit S] [--json] [-q]\n"
         "A support structure for an installation (paper Sec. 6.2): SCENE.json lists rigid\n"
         "objects, each with the attachment points where cables can be secured and, optionally,\n"
         "a mesh of its volume (README: \"Support structures\"). N struts (default 5) join random\n"
         "points (--seed) of a sphere around the scene (radius F times the farthest point,\n"
         "default 1.15); a chord through an object or within D (default 1/50 of the scene's\n"
         "diagonal) of an attachment point or another strut is drawn again. Each object is made\n"
         "rigid by virtual bars (a strut and a cable) on every pair of its attachment points\n"
         "(and a virtual node off their plane when they are coplanar). Candidate cables join\n"
         "every node to its K nearest nodes of other objects and struts (default 16), minus\n"
         "those through an object or within --clearance of a strut or node. Flexible with all\n"
         "of them: form-finding (Sec. 5.3) with every object kept rigid and the struts D apart\n"
         "(--ff-tolerance: the largest move, fraction of the diagonal, default 0.1;\n"
         "--max-rounds); failing that, again with one strut more, up to M (default 15). Then\n"
         "the redundant real cables are removed (Sec. 5.5; --no-batch, --lp-time-limit,\n"
         "--max-tests, --time-limit as in `simplify`).\n"
         "OUT.json: nodes = the objects' attachment points in scene order, two per strut, then\n"
         "the virtual nodes; struts = the real ones, then the virtual ones; cables = the\n"
         "virtual ones, then the real ones; meta.support gives the counts and each object's\n"
         "rigid motion.\n"
         "Exit 0 written (`check --allow-impure` agrees), 1 no stable support found (nothing\n"
         "written), 2 invalid input.");
}

static void on_constrain(void *ctx, const tg_constrain_progress *p)
{
    cli_progress(*(int *)ctx, "support: formfind: round %d, %s: residual %.3g, %d iterations",
                 p->round, p->step, p->residual, p->iterations);
}

int cmd_support(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int json = 0, quiet = 0, no_batch = 0;
    tg_support_options o;
    tg_support_options_default(&o);
    double gap = NAN, clearance = NAN;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_int(argc, argv, &i, "--struts", &o.n_struts)) ||
            (r = cli_int(argc, argv, &i, "--max-struts", &o.max_struts)) ||
            (r = cli_int(argc, argv, &i, "--knn", &o.knn)) ||
            (r = cli_double(argc, argv, &i, "--sphere-scale", &o.sphere_scale)) ||
            (r = cli_double(argc, argv, &i, "--strut-gap", &gap)) ||
            (r = cli_double(argc, argv, &i, "--clearance", &clearance)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_double(argc, argv, &i, "--ff-tolerance", &o.constrain.formfind.tolerance)) ||
            (r = cli_int(argc, argv, &i, "--max-rounds", &o.constrain.max_rounds)) ||
            (r = cli_double(argc, argv, &i, "--lp-time-limit", &o.simplify.lp_time_limit)) ||
            (r = cli_int(argc, argv, &i, "--max-tests", &o.simplify.max_tests)) ||
            (r = cli_double(argc, argv, &i, "--time-limit", &o.simplify.time_limit)) ||
            (r = cli_flag(argv, &i, "--no-batch", &no_batch)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("support", argv[i], &in)) return EXIT_BAD;
    }
    if (cli_need_in_out("support", in, out)) return EXIT_BAD;
    if (o.n_struts < 1 || o.knn < 1 || !(o.sphere_scale >= 1) || !isfinite(o.sphere_scale)) {
        cli_error("support: --struts and --knn must be at least 1, --sphere-scale at least 1");
        return EXIT_BAD;
    }
    double *given[2] = {&gap, &clearance};
    double *dest[2] = {&o.strut_gap, &o.clearance};
    for (int k = 0; k < 2; k++)
        if (*given[k] == *given[k]) {
            if (!(*given[k] >= 0) || !isfinite(*given[k])) {
                cli_error("support: --%s must be a distance >= 0 (got %g)",
                          k ? "clearance" : "strut-gap", *given[k]);
                return EXIT_BAD;
            }
            *dest[k] = *given[k];
        }
    double fft = o.constrain.formfind.tolerance;
    if (fft < 0 || !isfinite(fft) || o.constrain.max_rounds < 0 || o.simplify.lp_time_limit < 0 ||
        o.simplify.max_tests < 0 || o.simplify.time_limit < 0) {
        cli_error("support: --ff-tolerance, --max-rounds, --lp-time-limit, --max-tests and "
                  "--time-limit must be >= 0");
        return EXIT_BAD;
    }
    o.simplify.no_batch = no_batch;
    o.simplify.seed = o.seed;
    o.simplify.interrupt = &cli_interrupted;
    o.constrain.interrupt = &cli_interrupted;
    cli_simplify_ctx pc = {"support: simplify: ", quiet, -1};
    o.simplify.progress = cli_on_simplify;
    o.simplify.progress_ctx = &pc;
    o.constrain.progress = on_constrain;
    o.constrain.progress_ctx = &quiet;
    cli_stage_ctx sc_ctx = {"support", quiet};
    o.progress = cli_on_stage;
    o.progress_ctx = &sc_ctx;

    tg_error err = {0};
    tg_support_scene sc = {0};
    if (tg_support_scene_read(&sc, in, &err)) return cli_fail(&err);
    int na = 0;
    for (int i = 0; i < sc.n_objects; i++)
        na += sc.objects[i].n_attach;
    cli_progress(quiet, "support: %d objects, %d attachment points", sc.n_objects, na);
    tg_support_result r;
    int rc = 0;
    if (tg_support(&sc, &o, &r, &err)) {
        rc = cli_fail(&err);
        tg_support_scene_free(&sc);
        return rc;
    }
    char *meta = tg_support_meta_json(&r, &sc, &o);
    char *smeta = r.stable ? tg_simplify_meta_json(&r.simplify, &o.simplify) : NULL;
    if (!meta || (r.stable && !smeta)) {
        cli_error("support: out of memory");
        rc = EXIT_BAD;
    } else if (!r.stable) {
        rc = EXIT_NO;
    } else if (cli_write_variant(&r.design, out, "support", meta, smeta, &err)) {
        rc = cli_fail(&err);
    }
    if (json && meta) {
        cli_print_variant_json(in, rc == 0 ? out : NULL, "support", meta, smeta,
                               r.stable ? NULL : r.why);
    } else if (meta) {
        printf("%s: %d objects, %d attachment points; %d struts on a sphere of radius %.4g\n", in,
               sc.n_objects, na, r.n_struts, r.radius);
        printf("  candidate cables: %d (knn %d), %d too close to a strut or node (clearance "
               "%.4g), %d through an object: %d tested\n",
               r.candidates, o.knn, r.pruned_clearance, r.clearance, r.pruned_collision,
               r.cables_tested);
        if (!r.stable) {
            printf("  no stable support found: %s\n", r.why);
        } else {
            if (r.rigid_as_placed)
                printf("  rigid as placed: no form-finding\n");
            else
                printf("  form-finding with the objects kept rigid: %d rounds, %d steps, "
                       "largest node move %.3g of the diagonal\n",
                       r.constrain_rounds, r.formfind_iterations, r.Delta);
            printf("  real cables %d -> %d; %d virtual bars keep the objects rigid\n",
                   r.cables_before, r.cables_after, r.n_virtual);
            double worst = 0;
            int wi = 0;
            for (int i = 0; i < sc.n_objects; i++)
                if (r.poses[i].moved > worst) {
                    worst = r.poses[i].moved;
                    wi = i;
                }
            printf("  objects moved by up to %.4g%s%s (%s); smallest strut distance %.4g\n", worst,
                   sc.units[0] ? " " : "", sc.units, sc.objects[wi].name, r.min_strut_distance);
            if (r.simplify.stopped)
                printf("  stopped by --%s: %d cable(s) kept untested (the result is verified "
                       "stable)\n",
                       r.simplify.stopped == TG_SIMPLIFY_MAX_TESTS ? "max-tests" : "time-limit",
                       r.simplify.untested_kept);
            printf("  %.3fs in all (struts %.3f, check %.3f, form-finding %.3f, simplify %.3f)\n",
                   r.seconds, r.seconds_layout, r.seconds_check, r.seconds_formfind,
                   r.simplify.seconds);
            if (rc == 0) printf("  written: %s\n", out);
        }
    }
    free(meta);
    free(smeta);
    tg_support_result_free(&r);
    tg_support_scene_free(&sc);
    return rc;
}
