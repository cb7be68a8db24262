/* cmd_check.c: `tensegrity check FILE.json` - the verdicts of stability.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../stability.h"
#include "../tg_json.h"
#include "../tg_tol.h"
#include "cli.h"

void cmd_check_usage(void)
{
    puts("usage: tensegrity check FILE.json [--criterion rigid|prestress|super] [--seed N]\n"
         "                        [--allow-impure] [--first-order-only] [--max-nodes N]\n"
         "                        [--json] [-q]\n"
         "Tests stability: first-order rigidity by the LP of the paper (Sec. 5.2), the\n"
         "Roth-Whiteley cross-check, super and prestress stability from a self-stress.\n"
         "Exit 0 stable by the criterion (default prestress: first-order rigid or\n"
         "prestress stable), 1 not stable, 2 invalid input.\n"
         "--first-order-only runs the paper's LP alone (with --criterion rigid).\n"
         "--max-nodes N refuses (exit 2) a design with more than N nodes.");
}

static const char *yesno(int v)
{
    return v ? "yes" : "no";
}

int cmd_check(int argc, char **argv)
{
    const char *path = NULL, *criterion = "prestress";
    int json = 0, quiet = 0, impure = 0, fo_only = 0, max_nodes = NO_LIMIT;
    uint64_t seed = 1;
    for (int i = 1; i < argc; i++) {
        int r;
        if ((r = cli_string(argc, argv, &i, "--criterion", &criterion)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &seed)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet)) ||
            (r = cli_flag(argv, &i, "--allow-impure", &impure)) ||
            (r = cli_flag(argv, &i, "--first-order-only", &fo_only)) ||
            (r = cli_int(argc, argv, &i, "--max-nodes", &max_nodes))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if (cli_positional("check", argv[i], &path)) return EXIT_BAD;
    }
    if (!path) {
        cli_error("check: no design file given");
        return EXIT_BAD;
    }
    if (max_nodes != NO_LIMIT && max_nodes < 1) {
        cli_error("check: --max-nodes must be a node count of at least 1 (got %d)", max_nodes);
        return EXIT_BAD;
    }
    if (strcmp(criterion, "rigid") && strcmp(criterion, "prestress") &&
        strcmp(criterion, "super")) {
        cli_error("check: --criterion must be rigid, prestress or super (got '%s')", criterion);
        return EXIT_BAD;
    }
    tg_error err = {0};
    tg_structure s = {0};
    tg_validate_options vo = {impure};
    if (tg_structure_read(&s, path, &vo, &err)) return cli_fail(&err);
    if (cli_too_many_nodes(path, s.n_nodes, max_nodes)) {
        tg_structure_free(&s);
        return EXIT_BAD;
    }
    tg_stability r;
    tg_stability_options so = {0};
    so.seed = seed;
    so.interrupt = &cli_interrupted;
    so.first_order_only = fo_only;
    if (fo_only && strcmp(criterion, "rigid") != 0) {
        cli_error("check: --first-order-only decides only --criterion rigid");
        tg_structure_free(&s);
        return EXIT_BAD;
    }
    cli_progress(quiet, "check: %d nodes, %d struts, %d cables", s.n_nodes, s.n_struts, s.n_cables);
    if (tg_stability_check(&s, &so, &r, &err)) {
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    int stable = !strcmp(criterion, "rigid")   ? r.rigid
                 : !strcmp(criterion, "super") ? r.super_stable
                                               : (r.rigid || r.prestress_stable);
    if (r.disagree)
        cli_warn("first-order LP says %s (value %.3g, threshold %g) but Roth-Whiteley says %s "
                 "(rank %d of %d, stress margin %.3g)",
                 r.rigid ? "rigid" : "flexible", r.lp_value, TG_TOL_FLEX,
                 r.rigid_rw ? "rigid" : "not rigid", r.rigidity_rank, r.expected_rank,
                 r.stress_margin);
    if (json) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "file", path);
        cJSON_AddBoolToObject(o, "stable", stable);
        cJSON_AddStringToObject(o, "criterion", criterion);
        cJSON_AddBoolToObject(o, "rigid", r.rigid);
        cJSON_AddBoolToObject(o, "rigid_rw", r.rigid_rw);
        cJSON_AddStringToObject(o, "stability_class", tg_stability_class_name(r.cls));
        cJSON_AddBoolToObject(o, "pure", tg_structure_is_pure(&s));
        cJSON_AddNumberToObject(o, "n_nodes", s.n_nodes);
        cJSON_AddNumberToObject(o, "n_struts", s.n_struts);
        cJSON_AddNumberToObject(o, "n_cables", s.n_cables);
        cJSON_AddNumberToObject(o, "rigidity_rank", r.rigidity_rank);
        cJSON_AddNumberToObject(o, "expected_rank", r.expected_rank);
        cJSON_AddNumberToObject(o, "stress_dim", r.stress_dim);
        cJSON_AddBoolToObject(o, "proper_stress", r.proper_stress);
        cJSON_AddBoolToObject(o, "any_proper_stress", r.any_proper_stress);
        cJSON_AddNumberToObject(o, "stress_margin", r.stress_margin);
        if (isnan(r.tension_ratio))
            cJSON_AddNullToObject(o, "tension_ratio");
        else
            cJSON_AddNumberToObject(o, "tension_ratio", r.tension_ratio);
        cJSON_AddBoolToObject(o, "prestress_stable", r.prestress_stable);
        cJSON_AddBoolToObject(o, "super_stable", r.super_stable);
        cJSON_AddNumberToObject(o, "omega_nullity", r.omega_nullity);
        cJSON_AddNumberToObject(o, "omega_min_eig", r.omega_min_eig);
        cJSON_AddBoolToObject(o, "conic_ok", r.conic_ok);
        cJSON_AddNumberToObject(o, "flex_dim", r.flex_dim);
        cJSON_AddNumberToObject(o, "prestress_min_eig", r.prestress_min_eig);
        cJSON_AddNumberToObject(o, "flex_norm", r.flex_norm);
        cJSON_AddNumberToObject(o, "lp_value", r.lp_value);
        cJSON_AddNumberToObject(o, "lp_threshold", TG_TOL_FLEX);
        cJSON_AddNumberToObject(o, "objectives_replaced", r.objectives_replaced);
        cJSON_AddBoolToObject(o, "first_order_unanswered", r.first_order_unanswered);
        cJSON_AddBoolToObject(o, "disagree", r.disagree);
        cJSON_AddNumberToObject(o, "seed", (double)seed);
        cJSON_AddNumberToObject(o, "lp_solves", r.lp_solves);
        cJSON_AddNumberToObject(o, "first_order_seconds", r.first_order_seconds);
        cJSON_AddNumberToObject(o, "lp_seconds", r.lp_seconds);
        cJSON_AddNumberToObject(o, "la_seconds", r.la_seconds);
        if (r.stress) {
            cJSON *a = cJSON_AddArrayToObject(o, "stress");
            for (int k = 0; k < r.n_members; k++)
                cJSON_AddItemToArray(a, cJSON_CreateNumber(r.stress[k]));
        } else {
            cJSON_AddNullToObject(o, "stress");
        }
        char *t = cJSON_Print(o);
        if (t) puts(t);
        free(t);
        cJSON_Delete(o);
    } else {
        printf("%s: %d nodes, %d struts, %d cables%s\n", path, s.n_nodes, s.n_struts, s.n_cables,
               tg_structure_is_pure(&s) ? " (pure tensegrity)" : " (not pure)");
        if (r.first_order_unanswered)
            printf("  first-order rigid (paper, Sec. 5.2): not shown   (no LP solver answered "
                   "%d objectives with a certificate)\n",
                   r.objectives_replaced + 1);
        else
            printf("  first-order rigid (paper, Sec. 5.2): %s   LP value %.3g (threshold %g)%s\n",
                   yesno(r.rigid), r.lp_value, TG_TOL_FLEX, r.rigid ? "" : ", a flex exists");
        if (r.objectives_replaced)
            printf("  (%d objective(s) no LP solver could answer were replaced by the next of the "
                   "seed's sequence)\n",
                   r.objectives_replaced);
        if (fo_only) goto summary;
        printf(
            "  Roth-Whiteley: rank %d of %d, self-stresses %d, strictly proper stress %s -> %s\n",
            r.rigidity_rank, r.expected_rank, r.stress_dim, yesno(r.proper_stress),
            r.rigid_rw ? "rigid" : "not rigid");
        if (r.any_proper_stress) {
            printf(
                "  super-stable: %s   (stress matrix nullity %d, min eigenvalue %.3g, conic %s)\n",
                yesno(r.super_stable), r.omega_nullity, r.omega_min_eig,
                r.conic_ok ? "none" : "found");
            printf("  prestress-stable: %s   (%d non-trivial flexes, min stiffness %.3g; %d "
                   "stress(es) tried)\n",
                   yesno(r.prestress_stable), r.flex_dim, r.prestress_min_eig, r.stresses_tried);
        } else {
            printf("  no sign-correct self-stress exists: a motion shortens every cable and "
                   "lengthens every strut\n");
        }
        if (!isnan(r.tension_ratio))
            printf("  cable tensions in the fabrication self-stress: the smallest is %.3g %% of "
                   "the largest%s\n",
                   100 * r.tension_ratio,
                   r.tension_ratio < TG_TOL_LOW_TENSION ? " (under 1 %: `fab` warns low_tension)"
                                                        : "");
    summary:
        printf("  stability class: %s%s\n", tg_stability_class_name(r.cls),
               fo_only && !r.rigid ? " (only the first-order test was run)" : "");
        printf("  stable by criterion '%s': %s\n", criterion, yesno(stable));
    }
    tg_stability_free(&r);
    tg_structure_free(&s);
    return stable ? 0 : EXIT_NO;
}
