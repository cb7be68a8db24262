/* cmd_simplify.c: `tensegrity simplify IN.json -o OUT.json` - remove redundant cables
 * (simplify.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../simplify.h"
#include "../tg_json.h"
#include "cli.h"

void cmd_simplify_usage(void)
{
    puts("usage: tensegrity simplify IN.json -o OUT.json [--criterion rigid|prestress|stress]\n"
         "         [--no-batch] [--no-stress] [--no-dual] [--seed N] [--lp-time-limit S]\n"
         "         [--max-tests N] [--min-tension-ratio R] [--time-limit S]\n"
         "         [--max-repairs N] [--json] [-q]\n"
         "Removes every redundant cable of a stable structure, keeping it stable (paper\n"
         "Sec. 5.5): cables are tried in order of most surviving adjacent cables (ties: the\n"
         "longer), a cable found indispensable is never tried again. Removals are tested in\n"
         "adaptive batches (k = 1, x4 after a success, /4 after a failure; --no-batch keeps\n"
         "k = 1), a single cable by one LP (can the others still pull its ends apart?).\n"
         "Each test first asks for a strictly proper self-stress of what remains (Roth-\n"
         "Whiteley: one certifies rigidity in a few simplex pivots instead of an LP; without\n"
         "one the LP decides), as long as every removal so far was certified; --no-stress\n"
         "leaves every verdict to the LP. A single cable is first asked of the LP's dual (a\n"
         "self-stress in which it pushes, its residual certifying the LP's answer \"redundant\");\n"
         "--no-dual leaves that to the LP too.\n"
         "--criterion rigid (default) keeps first-order rigidity; prestress then also\n"
         "removes cables while `check` still certifies prestress stability (slower); stress\n"
         "keeps a certified strictly proper self-stress with every cable tension at least R\n"
         "of the largest (--min-tension-ratio, default 1e-8): rigid and prestressable\n"
         "(check's Roth-Whiteley verdict too), no first-order LP, maybe more cables.\n"
         "--lp-time-limit: seconds per warm LP solve before a cold re-solve (default 5).\n"
         "--max-tests N / --time-limit S: stop testing after N removal tests / S seconds\n"
         "(checked between tests; default: no limit) and keep the cables not yet tested;\n"
         "the final verification still runs (not counted in S: ~20 s at 124 seeds), so the\n"
         "result is stable, only less simplified. --max-tests stops at the same point on\n"
         "every machine, --time-limit does not.\n"
         "The final verification (8 random objectives on a fresh LP) puts back, when it finds\n"
         "a flex, the removed cable that flex lengthens most, up to --max-repairs N times\n"
         "(default 64; 0: none), then keeps the longest prefix of the removals that passes\n"
         "it and tries each undone cable again alone.\n"
         "Nodes and struts are copied unchanged. Exit 0 written, 2 invalid input (including\n"
         "an input that is not stable by the criterion).");
}

int cmd_simplify(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *criterion = "rigid";
    int json = 0, quiet = 0, no_batch = 0, no_stress = 0, no_dual = 0, reps = CLI_UNSET;
    tg_simplify_options o = {0};
    o.seed = 1;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_string(argc, argv, &i, "--criterion", &criterion)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_double(argc, argv, &i, "--lp-time-limit", &o.lp_time_limit)) ||
            (r = cli_int(argc, argv, &i, "--max-tests", &o.max_tests)) ||
            (r = cli_int(argc, argv, &i, "--max-repairs", &reps)) ||
            (r = cli_double(argc, argv, &i, "--time-limit", &o.time_limit)) ||
            (r = cli_double(argc, argv, &i, "--min-tension-ratio", &o.min_tension_ratio)) ||
            (r = cli_flag(argv, &i, "--no-batch", &no_batch)) ||
            (r = cli_flag(argv, &i, "--no-stress", &no_stress)) ||
            (r = cli_flag(argv, &i, "--no-dual", &no_dual)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("simplify", argv[i], &in)) return EXIT_BAD;
    }
    if (cli_need_in_out("simplify", in, out)) return EXIT_BAD;
    if (!strcmp(criterion, "rigid"))
        o.criterion = TG_SIMPLIFY_RIGID;
    else if (!strcmp(criterion, "prestress"))
        o.criterion = TG_SIMPLIFY_PRESTRESS;
    else if (!strcmp(criterion, "stress"))
        o.criterion = TG_SIMPLIFY_STRESS;
    else {
        cli_error("simplify: --criterion must be rigid, prestress or stress (got '%s')", criterion);
        return EXIT_BAD;
    }
    if (o.min_tension_ratio != 0 && o.criterion != TG_SIMPLIFY_STRESS) {
        cli_error("simplify: --min-tension-ratio is for --criterion stress");
        return EXIT_BAD;
    }
    if (o.lp_time_limit < 0) {
        cli_error("simplify: --lp-time-limit must be >= 0 (got %g)", o.lp_time_limit);
        return EXIT_BAD;
    }
    if (reps < 0 && reps != CLI_UNSET) {
        cli_error("simplify: --max-repairs must be >= 0 (got %d)", reps);
        return EXIT_BAD;
    }
    o.max_repairs = cli_max_repairs(reps);
    if (o.max_tests < 0 || o.time_limit < 0) {
        cli_error("simplify: --%s must be >= 0 (got %g)",
                  o.max_tests < 0 ? "max-tests" : "time-limit",
                  o.max_tests < 0 ? (double)o.max_tests : o.time_limit);
        return EXIT_BAD;
    }
    o.no_batch = no_batch;
    o.no_stress = no_stress;
    o.no_dual = no_dual;
    o.interrupt = &cli_interrupted;
    cli_simplify_ctx pc = {"simplify: ", quiet, -1};
    o.progress = cli_on_simplify;
    o.progress_ctx = &pc;
    tg_error err = {0};
    tg_structure s = {0};
    if (tg_structure_read(&s, in, NULL, &err)) return cli_fail(&err);
    cli_progress(quiet, "simplify: %d nodes, %d struts, %d cables, criterion %s%s%s", s.n_nodes,
                 s.n_struts, s.n_cables, criterion, no_batch ? ", no batch" : "",
                 s.n_cables >= TG_SIMPLIFY_LARGE && !o.max_tests && !o.time_limit
                     ? "; a large input: --time-limit S or --max-tests N bound the run"
                     : "");
    tg_simplify_result r;
    if (tg_simplify(&s, &o, &r, &err)) {
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    int rc = 0;
    char *meta = tg_simplify_meta_json(&r, &o);
    if (!meta) {
        cli_error("simplify: out of memory");
        rc = EXIT_BAD;
    } else if (tg_structure_meta_set(&r.shape, "simplify", meta, &err) ||
               cli_write_design(&r.shape, out, &err)) {
        rc = cli_fail(&err);
    }
    if (json && meta) {
        cli_print_meta_json(meta, in, rc == 0 ? out : NULL, -1);
    } else if (meta) {
        printf("%s: %d nodes, %d struts\n", in, s.n_nodes, s.n_struts);
        printf("  cables %d -> %d (criterion %s)\n", r.cables_before, r.cables_after, criterion);
        printf("  indispensable: %d by their own LP, %d by a rejected batch's flex, %d by the "
               "4-members-per-node rule\n",
               r.indispensable_lp, r.indispensable_witness, r.indispensable_degree);
        if (o.criterion == TG_SIMPLIFY_PRESTRESS)
            printf("  removed by the prestress pass: %d\n", r.prestress_removed);
        if (r.restored)
            printf("  restored: %d removal(s) undone, refuted by the final verification "
                   "(its own first-order LP; %d put back by the flex found)\n",
                   r.restored, r.repaired);
        if (r.retests)
            printf("  re-tested after the %s: %d kept cable(s) whose verdict a cable put back "
                   "may have undone, %d of them removed\n",
                   r.bisected ? "bisection" : "repairs", r.retests, r.retest_removed);
        if (r.stopped)
            printf("  stopped by --%s: %d cable(s) kept untested (the result is verified stable)\n",
                   r.stopped == TG_SIMPLIFY_MAX_TESTS ? "max-tests" : "time-limit",
                   r.untested_kept);
        if (r.undecided)
            printf("  undecided: %d test(s) no LP solver could answer; their cables were kept\n",
                   r.undecided);
        printf("  %d tests (%d single-cable, %d batches, %d batches rejected), %d LP solves "
               "(%.3fs, %d cold fallbacks, %d fast tests decided by the plain one), %.3fs in all\n",
               r.tests, r.single_tests, r.batch_tests, r.batch_failures, r.lp_solves, r.lp_seconds,
               r.cold_fallbacks, r.plain_fallbacks, r.seconds);
        if (r.stress_tests)
            printf("  stress certificate: %d test(s), %d cable(s) certified removable\n",
                   r.stress_tests, r.stress_certified);
        if (r.input_flexes)
            printf("  verification: %d objective(s) passed over, the input's own flex (no removed "
                   "cable would block it)\n",
                   r.input_flexes);
        if (r.dual_tests)
            printf("  dual single-cable test: %d test(s), %d cable(s) certified redundant, %d "
                   "shown indispensable by a flex, %d LP solves (%.3fs)\n",
                   r.dual_tests, r.dual_redundant, r.dual_indispensable, r.dual_solves,
                   r.dual_seconds);
        if (rc == 0) printf("  written: %s\n", out);
    }
    free(meta);
    tg_simplify_result_free(&r);
    tg_structure_free(&s);
    return rc;
}
