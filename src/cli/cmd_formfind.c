/* cmd_formfind.c: `tensegrity formfind IN.json -o OUT.json` - form-finding (formfind.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../formfind.h"
#include "../tg_json.h"
#include "cli.h"

void cmd_formfind_usage(void)
{
    puts("usage: tensegrity formfind IN.json -o OUT.json [--tolerance 0.2] [--step 0.002]\n"
         "         [--samples 4] [--max-iterations N] [--seed N] [--no-affine] [--keep-failed]\n"
         "         [--json] [-q] [--rebuild-lp] [--keep-objectives] [--threads 2]\n"
         "Moves the nodes (connectivity fixed) until the structure is first-order rigid\n"
         "(paper Sec. 5.3): each step follows the mean of --samples LP flexes, scaled so the\n"
         "node that moves most moves --step times the bounding-box diagonal l; it fails when\n"
         "a node would end farther than --tolerance * l from its start (per-node Euclidean\n"
         "distance, the largest over nodes). Then the affine correction of Eq. 8 (unless\n"
         "--no-affine), re-tested. --max-iterations 0 (default) means 1000 (a flex that\n"
         "turns back and forth never leaves the tolerance). --rebuild-lp (for the benchmark) "
         "builds a fresh LP every iteration\n"
         "instead of moving one and keeping its simplex basis. --keep-objectives keeps the\n"
         "LP objectives from step to step (each with its simplex basis), one drawn anew\n"
         "every 2 steps in turn (faster on sparse structures, slower on dense ones).\n"
         "--threads 1 solves every LP on one thread; 2 (the default) solves the next\n"
         "sample's LPs on a second thread meanwhile: the same result either way.\n"
         "Exit 0 stable shape written; 1 no stable shape within the tolerance (nothing is\n"
         "written unless --keep-failed, which writes the last shape with\n"
         "meta.formfind.stable = false); 2 invalid input.");
}

typedef struct progress_ctx {
    int quiet;
} progress_ctx;

static void on_progress(void *ctx, const tg_formfind_progress *p)
{
    const progress_ctx *c = ctx;
    cli_progress(c->quiet,
                 "formfind: iteration %d, max displacement %.4f of tolerance %.4f (x l), LP value "
                 "%.3g, %d LP solves in %.3fs",
                 p->iteration, p->displacement, p->tolerance, p->lp_value, p->lp_solves,
                 p->lp_seconds);
}

int cmd_formfind(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int json = 0, quiet = 0, no_affine = 0, keep_failed = 0;
    tg_formfind_options o = {0};
    o.tolerance = 0.2;
    o.step = 0.002;
    o.samples = 4;
    o.seed = 1;
    o.threads = 2;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_double(argc, argv, &i, "--tolerance", &o.tolerance)) ||
            (r = cli_double(argc, argv, &i, "--step", &o.step)) ||
            (r = cli_int(argc, argv, &i, "--samples", &o.samples)) ||
            (r = cli_int(argc, argv, &i, "--max-iterations", &o.max_iterations)) ||
            (r = cli_int(argc, argv, &i, "--threads", &o.threads)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_flag(argv, &i, "--no-affine", &no_affine)) ||
            (r = cli_flag(argv, &i, "--keep-failed", &keep_failed)) ||
            (r = cli_flag(argv, &i, "--rebuild-lp", &o.rebuild_lp)) ||
            (r = cli_flag(argv, &i, "--keep-objectives", &o.keep_objectives)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("formfind", argv[i], &in)) return EXIT_BAD;
    }
    if (cli_need_in_out("formfind", in, out)) return EXIT_BAD;
    if (!(o.tolerance > 0) || !(o.step > 0) || o.step > o.tolerance) {
        cli_error("formfind: need 0 < --step <= --tolerance (got step %g, tolerance %g)", o.step,
                  o.tolerance);
        return EXIT_BAD;
    }
    if (o.samples < 1 || o.samples > 1000) {
        cli_error("formfind: --samples must be in 1..1000 (got %d)", o.samples);
        return EXIT_BAD;
    }
    if (o.threads < 1 || o.threads > 2) {
        cli_error("formfind: --threads must be 1 or 2 (got %d)", o.threads);
        return EXIT_BAD;
    }
    if (o.max_iterations < 0) {
        cli_error("formfind: --max-iterations must be >= 0 (got %d)", o.max_iterations);
        return EXIT_BAD;
    }
    o.no_affine = no_affine;
    o.interrupt = &cli_interrupted;
    progress_ctx pc = {quiet};
    o.progress = on_progress;
    o.progress_ctx = &pc;

    tg_error err = {0};
    tg_structure s = {0};
    if (tg_structure_read(&s, in, NULL, &err)) return cli_fail(&err);
    cli_progress(quiet,
                 "formfind: %d nodes, %d struts, %d cables, tolerance %g, step %g, %d samples",
                 s.n_nodes, s.n_struts, s.n_cables, o.tolerance, o.step, o.samples);
    tg_formfind_result r;
    if (tg_formfind(&s, &o, &r, &err)) {
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    int rc = r.stable ? 0 : EXIT_NO;
    char *meta = tg_formfind_meta_json(&r, &o);
    int wrote = 0;
    if (!meta) {
        cli_error("formfind: out of memory");
        rc = EXIT_BAD;
    } else if (r.stable || keep_failed) {
        if (tg_structure_meta_set(&r.shape, "formfind", meta, &err) ||
            cli_write_design(&r.shape, out, &err)) {
            rc = cli_fail(&err);
        } else {
            wrote = 1;
        }
    }
    char why[512] = "";
    switch (r.reason) {
    case TG_FF_STABLE:
        snprintf(why, sizeof why, "first-order rigid after %d iteration(s)", r.iterations);
        break;
    case TG_FF_TOLERANCE:
        snprintf(why, sizeof why,
                 "no stable shape within tolerance %g: after %d iteration(s) the max node "
                 "displacement reached %.4f l (the next step would exceed it); still flexible "
                 "(LP value %.3g, %.3g at the start)",
                 o.tolerance, r.iterations, r.Delta_raw, r.lp_value_last, r.lp_value_first);
        break;
    case TG_FF_MAX_ITERATIONS:
        snprintf(why, sizeof why,
                 "no stable shape after --max-iterations %d: max node displacement %.4f l of "
                 "tolerance %g; still flexible (LP value %.3g, %.3g at the start)",
                 o.max_iterations, r.Delta_raw, o.tolerance, r.lp_value_last, r.lp_value_first);
        break;
    case TG_FF_TOO_FEW_MEMBERS:
        snprintf(why, sizeof why,
                 "cannot become first-order rigid: %d members, at least 3n-5 = %d are needed "
                 "(a rigid tensegrity needs a proper self-stress on a rigid framework); no "
                 "iteration was run",
                 r.n_members, r.min_members);
        break;
    case TG_FF_LOW_DEGREE:
        snprintf(why, sizeof why,
                 "cannot become first-order rigid: node %d has %d member(s), at least 4 are "
                 "needed at every node; no iteration was run",
                 r.low_degree_node, r.low_degree);
        break;
    }
    if (json) {
        cJSON *j = cJSON_Parse(meta ? meta : "{}");
        if (j) {
            cJSON_AddStringToObject(j, "input", in);
            if (wrote)
                cJSON_AddStringToObject(j, "output", out);
            else
                cJSON_AddNullToObject(j, "output");
            cJSON_AddStringToObject(j, "message", why);
            char *t = cJSON_Print(j);
            if (t) puts(t);
            free(t);
            cJSON_Delete(j);
        }
    } else {
        printf("%s: %d nodes, %d struts, %d cables\n", in, s.n_nodes, s.n_struts, s.n_cables);
        printf("  %s\n", why);
        if (r.reason == TG_FF_STABLE || r.reason == TG_FF_TOLERANCE ||
            r.reason == TG_FF_MAX_ITERATIONS) {
            printf("  displacement / l: mean delta %.5f, max Delta %.5f before affine correction\n",
                   r.delta_raw, r.Delta_raw);
            printf("  affine correction (Eq. 8): %s; delta %.5f, Delta %.5f\n", r.affine_reason,
                   r.delta, r.Delta);
            printf("  %d iteration(s), %d LP solves (%.3fs), %.3fs in all\n", r.iterations,
                   r.lp_solves, r.lp_seconds, r.seconds);
        }
        if (wrote)
            printf("  written: %s%s\n", out, r.stable ? "" : " (meta.formfind.stable = false)");
        else
            printf("  nothing written%s\n",
                   r.stable ? "" : " (--keep-failed writes the last shape)");
    }
    if (!r.stable && !json) cli_error("formfind: %s", why);
    free(meta);
    tg_formfind_result_free(&r);
    tg_structure_free(&s);
    return rc;
}
