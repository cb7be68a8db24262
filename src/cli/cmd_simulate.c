/* cmd_simulate.c: `tensegrity simulate IN.json` - the physical simulation of paper Sec. 6.1
 * (simulate.h): a random load and a drop, by Position-Based Dynamics. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../simulate.h"
#include "../tg_json.h"
#include "cli.h"

void cmd_simulate_usage(void)
{
    /* the defaults from simulate.h, so that the text cannot drift from them (it said a
     * tolerance of 0.01 and 50 sweeps after both had changed) */
    printf("usage: tensegrity simulate IN.json [--scenario load|drop|both] [--load F]\n"
           "         [--height H] [--duration T] [--dt S] [--iterations K] [--damping D]\n"
           "         [--rigid-tol X] [--seed N] [--allow-impure] [--json] [-q]\n"
           "The physical simulation of paper Sec. 6.1, by Position-Based Dynamics: cables may\n"
           "not grow longer, struts not shorter than in IN.json; everything else may move.\n"
           "load: a random self-equilibrated load (--seed), its largest nodal force F node\n"
           "weights (default %g), for T (default %g, in units of sqrt(diagonal / g)). drop:\n"
           "IN.json turned at random (--seed) falls from H diagonals (default %g) onto the\n"
           "ground and settles. Deformation: the largest node distance from IN.json's shape\n"
           "after the best rigid alignment, in diagonals. Verdict per scenario: rigid (peak at\n"
           "most X, default %g), deforms, or collapses (final above %g). Steps of S (%g), K\n"
           "constraint sweeps each (%d), a fraction D of the velocity lost per step (%g).\n"
           "Exit 0 rigid in every scenario run, 1 otherwise, 2 invalid input.\n",
           TG_SIM_LOAD, TG_SIM_DURATION, TG_SIM_HEIGHT, TG_SIM_RIGID, TG_SIM_COLLAPSE, TG_SIM_DT,
           TG_SIM_ITERATIONS, TG_SIM_DAMPING);
}

int cmd_simulate(int argc, char **argv)
{
    const char *in = NULL, *scen = "both";
    int json = 0, quiet = 0, impure = 0;
    tg_simulate_options o;
    tg_simulate_options_default(&o);
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "--scenario", &scen)) ||
            (r = cli_double(argc, argv, &i, "--load", &o.load)) ||
            (r = cli_double(argc, argv, &i, "--height", &o.height)) ||
            (r = cli_double(argc, argv, &i, "--duration", &o.duration)) ||
            (r = cli_double(argc, argv, &i, "--dt", &o.dt)) ||
            (r = cli_int(argc, argv, &i, "--iterations", &o.iterations)) ||
            (r = cli_double(argc, argv, &i, "--damping", &o.damping)) ||
            (r = cli_double(argc, argv, &i, "--rigid-tol", &o.rigid_tol)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_flag(argv, &i, "--allow-impure", &impure)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("simulate", argv[i], &in)) return EXIT_BAD;
    }
    if (!in) {
        cli_error("simulate: no input file (usage: tensegrity simulate IN.json)");
        return EXIT_BAD;
    }
    if (!strcmp(scen, "load"))
        o.scenarios = 1;
    else if (!strcmp(scen, "drop"))
        o.scenarios = 2;
    else if (!strcmp(scen, "both"))
        o.scenarios = 3;
    else {
        cli_error("simulate: --scenario must be load, drop or both (got '%s')", scen);
        return EXIT_BAD;
    }
    if (!(o.dt > 0) || !(o.duration > 0) || o.iterations < 1 || !(o.load >= 0) ||
        !(o.height >= 0) || !(o.damping >= 0 && o.damping < 1) || !(o.rigid_tol > 0) ||
        !isfinite(o.load) || !isfinite(o.height) || !isfinite(o.dt) || !isfinite(o.duration) ||
        !isfinite(o.rigid_tol)) {
        cli_error("simulate: --dt, --duration, --rigid-tol must be positive, --iterations >= 1, "
                  "--load and --height finite and >= 0, --damping in [0, 1)");
        return EXIT_BAD;
    }
    o.interrupt = &cli_interrupted;
    tg_error err = {0};
    tg_structure s = {0};
    tg_validate_options vo = {impure};
    if (tg_structure_read(&s, in, &vo, &err)) return cli_fail(&err);
    cli_progress(quiet, "simulate: %d nodes, %d struts, %d cables; %s", s.n_nodes, s.n_struts,
                 s.n_cables, scen);
    tg_simulate_result r;
    if (tg_simulate(&s, &o, &r, &err)) {
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    int rc = r.rigid ? 0 : EXIT_NO;
    if (json) {
        char *t = tg_simulate_json(&r, &o);
        cJSON *j = t ? cJSON_Parse(t) : NULL;
        if (j) {
            cJSON_AddStringToObject(j, "input", in);
            char *u = cJSON_Print(j);
            if (u) puts(u);
            free(u);
        }
        cJSON_Delete(j);
        free(t);
    } else {
        printf("%s: %d nodes, %d struts, %d cables\n", in, s.n_nodes, s.n_struts, s.n_cables);
        const tg_sim_scenario *sc[2] = {&r.load, &r.drop};
        const char *what[2] = {"random load", "drop"};
        for (int k = 0; k < 2; k++) {
            if (!sc[k]->run) continue;
            printf("  %-11s %s: peak deformation %.3g of the diagonal (t = %.2f), final %.3g, "
                   "%d cable(s) slack at the end (up to %.2g %% shorter)\n",
                   what[k], tg_sim_verdict_name(sc[k]->verdict), sc[k]->peak, sc[k]->peak_time,
                   sc[k]->final, sc[k]->slack_cables, 100 * sc[k]->longest_slack);
        }
        printf("  behaves rigidly: %s (%.2fs)\n", r.rigid ? "yes" : "no", r.seconds);
    }
    tg_structure_free(&s);
    return rc;
}
