/* cmd_constrain.c: `tensegrity constrain IN.json -o OUT.json` - geometric constraints on a
 * stable tensegrity (constrain.h, paper Sec. 5.4). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../constrain.h"
#include "../tg_json.h"
#include "cli.h"

void cmd_constrain_usage(void)
{
    puts("usage: tensegrity constrain IN.json -o OUT.json [--min-strut-distance D]\n"
         "         [--planar I,J,K,L[,...]]... [--keep-shape I,J[,...]]... [--reference FILE]\n"
         "         [--forbidden MESH]\n"
         "         [--tolerance T] [--max-rounds N] [--ff-tolerance TAU] [--step S]\n"
         "         [--seed N] [--keep-failed] [--json] [-q]\n"
         "Makes a stable structure adhere to geometric constraints and keeps it stable (paper\n"
         "Sec. 5.4): struts at least D apart (model units); the nodes of each --planar group\n"
         "(>= 4, repeatable) on one plane; each --keep-shape group (>= 2) in the shape it has in\n"
         "IN.json (or in --reference, a mesh or design file with the same nodes in the same\n"
         "order, e.g. the mesh IN.json was designed from), up to a rigid motion; no node or\n"
         "member inside the closed mesh --forbidden.\n"
         "Rounds of constraint projection (local-global) and form-finding (Sec. 5.3) alternate\n"
         "until the projected shape is first-order rigid and every residual is at most T times\n"
         "the bounding-box diagonal (default 1e-4), at most --max-rounds (default 40).\n"
         "--ff-tolerance and --step are form-finding's --tolerance and --step.\n"
         "Exit 0 written; 1 not achieved (the residuals are printed; nothing is written unless\n"
         "--keep-failed, which writes the last stable shape with meta.constrain.satisfied\n"
         "false); 2 invalid input.");
}

/* The reference positions: a design file (.json) or a mesh/point file, n points. */
static int read_reference(const char *path, int n, double **out)
{
    tg_error err = {0};
    size_t len = strlen(path);
    int m = 0;
    double *v = NULL;
    if (len >= 5 && !strcmp(path + len - 5, ".json")) {
        tg_structure r = {0};
        tg_validate_options vo = {1};
        if (tg_structure_read(&r, path, &vo, &err)) return cli_fail(&err);
        m = r.n_nodes;
        v = r.nodes;
        r.nodes = NULL;
        tg_structure_free(&r);
    } else {
        tg_mesh r = {0};
        if (tg_mesh_read(&r, path, TG_MESH_AUTO, NULL, &err)) return cli_fail(&err);
        m = r.n_verts;
        v = r.v;
        r.v = NULL;
        tg_mesh_free(&r);
    }
    if (m != n) {
        cli_error("constrain: --reference %s has %d points, the structure %d nodes (it must list "
                  "the same nodes in the same order)",
                  path, m, n);
        free(v);
        return EXIT_BAD;
    }
    *out = v;
    return 0;
}

static void on_progress(void *ctx, const tg_constrain_progress *p)
{
    cli_progress(*(int *)ctx,
                 "constrain: round %d, %s: worst residual %.3g of the diagonal%s (%d %s)", p->round,
                 p->step, p->residual,
                 !strcmp(p->step, "projection") ? (p->rigid ? ", rigid" : ", flexible")
                                                : (p->rigid ? ", stable" : ", no stable shape"),
                 p->iterations, !strcmp(p->step, "projection") ? "iterations" : "steps");
}

static void print_residuals(const char *label, const tg_constraint_residuals *r, int zone)
{
    printf("  %s: strut gap %.3g, planarity %.3g, shape %.3g", label, r->strut_gap, r->planarity,
           r->shape);
    if (zone)
        printf(", zone depth %.3g (%d nodes, %d members inside)", r->zone_depth, r->zone_nodes,
               r->zone_members);
    printf(" (fractions of the diagonal; smallest strut distance %.4g)\n", r->min_strut_distance);
}

int cmd_constrain(int argc, char **argv)
{
    const char *in = NULL, *out = NULL, *forbidden = NULL, *reference = NULL;
    int json = 0, quiet = 0, keep_failed = 0, rc = EXIT_BAD;
    cli_groups planar = {0}, shape = {0};
    tg_constraint_set c = {0};
    tg_constrain_options o = {0};
    o.seed = 1;
    for (int i = 1; i < argc; i++) {
        int r;
        const char *list = NULL;
        if ((r = cli_string(argc, argv, &i, "-o", &out)) ||
            (r = cli_double(argc, argv, &i, "--min-strut-distance", &c.min_strut_distance)) ||
            (r = cli_string(argc, argv, &i, "--forbidden", &forbidden)) ||
            (r = cli_string(argc, argv, &i, "--reference", &reference)) ||
            (r = cli_double(argc, argv, &i, "--tolerance", &o.tolerance)) ||
            (r = cli_int(argc, argv, &i, "--max-rounds", &o.max_rounds)) ||
            (r = cli_double(argc, argv, &i, "--ff-tolerance", &o.formfind.tolerance)) ||
            (r = cli_double(argc, argv, &i, "--step", &o.formfind.step)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &o.seed)) ||
            (r = cli_flag(argv, &i, "--keep-failed", &keep_failed)) ||
            (r = cli_flag(argv, &i, "--json", &json)) || (r = cli_flag(argv, &i, "-q", &quiet))) {
            if (r < 0) goto done;
            continue;
        }
        if ((r = cli_string(argc, argv, &i, "--planar", &list))) {
            if (r < 0 || cli_group_add(&planar, "--planar", list)) goto done;
            continue;
        }
        if ((r = cli_string(argc, argv, &i, "--keep-shape", &list))) {
            if (r < 0 || cli_group_add(&shape, "--keep-shape", list)) goto done;
            continue;
        }
        if (cli_positional("constrain", argv[i], &in)) goto done;
    }
    if (cli_need_in_out("constrain", in, out)) goto done;
    if (o.tolerance < 0 || o.max_rounds < 0 || c.min_strut_distance < 0 ||
        o.formfind.tolerance < 0 || o.formfind.step < 0) {
        cli_error("constrain: --tolerance, --max-rounds, --min-strut-distance, --ff-tolerance "
                  "and --step must be >= 0");
        goto done;
    }
    if (!c.min_strut_distance && !planar.n && !shape.n && !forbidden) {
        cli_error("constrain: no constraint given (--min-strut-distance, --planar, --keep-shape, "
                  "--forbidden)");
        goto done;
    }
    c.planar = (tg_node_groups){planar.n, planar.start, planar.nodes};
    c.shape = (tg_node_groups){shape.n, shape.start, shape.nodes};
    o.interrupt = &cli_interrupted;
    o.progress = on_progress;
    o.progress_ctx = &quiet;

    tg_error err = {0};
    tg_structure s = {0};
    tg_mesh zone = {0};
    double *ref = NULL;
    if (tg_structure_read(&s, in, NULL, &err)) {
        rc = cli_fail(&err);
        goto done;
    }
    if (reference) {
        if (!shape.n) cli_warn("constrain: --reference is used by --keep-shape groups only");
        if (read_reference(reference, s.n_nodes, &ref)) {
            tg_structure_free(&s);
            goto done;
        }
        c.shape_ref = ref;
    }
    if (forbidden) {
        if (tg_mesh_read(&zone, forbidden, TG_MESH_AUTO, NULL, &err) ||
            (zone.n_tris == 0 && tg_error_set(&err, TG_ERR_INVALID,
                                              "%s: the forbidden zone has no faces", forbidden))) {
            rc = cli_fail(&err);
            tg_structure_free(&s);
            tg_mesh_free(&zone);
            free(ref);
            goto done;
        }
        c.forbidden = &zone;
    }
    cli_progress(quiet, "constrain: %d nodes, %d struts, %d cables; %d planar, %d shape group(s)%s",
                 s.n_nodes, s.n_struts, s.n_cables, planar.n, shape.n,
                 forbidden ? ", a forbidden zone" : "");
    tg_constrain_result r;
    if (tg_constrain(&s, &c, &o, &r, &err)) {
        rc = cli_fail(&err);
        tg_structure_free(&s);
        tg_mesh_free(&zone);
        free(ref);
        goto done;
    }
    int ok = r.satisfied && r.stable;
    rc = ok ? 0 : EXIT_NO;
    char *meta = tg_constrain_meta_json(&r, &c, &o);
    int written = 0;
    if (!meta) {
        cli_error("constrain: out of memory");
        rc = EXIT_BAD;
    } else if (ok || keep_failed) {
        if (tg_structure_meta_set(&r.shape, "constrain", meta, &err) ||
            cli_write_design(&r.shape, out, &err))
            rc = cli_fail(&err);
        else
            written = 1;
    }
    if (json && meta) {
        cli_print_meta_json(meta, in, written ? out : NULL, r.seconds);
    } else if (meta) {
        printf("%s: %d nodes, %d struts, %d cables\n", in, s.n_nodes, s.n_struts, s.n_cables);
        print_residuals("before", &r.before, forbidden != NULL);
        print_residuals("after ", &r.after, forbidden != NULL);
        printf("  %s: %s, %s after %d round(s) (%d projection iterations, %d form-finding "
               "steps), %.3fs\n",
               ok ? "done" : "not achieved",
               r.satisfied ? "constraints met" : "constraints not met",
               r.stable ? "first-order rigid" : "not rigid", r.rounds, r.projection_iterations,
               r.formfind_iterations, r.seconds);
        if (r.overshoot_round)
            printf("  from round %d, struts form-finding left too close were pushed farther "
                   "apart than the distance (the plain rounds had stalled)\n",
                   r.overshoot_round);
        if (!ok && r.reason == TG_CONSTRAIN_STALLED)
            printf("  stalled: %d rounds without progress%s (form-finding gives back what the "
                   "projection gains: the constraints may contradict stability)\n",
                   TG_CONSTRAIN_STALL_ROUNDS, r.overshoot_round ? ", twice" : "");
        if (!ok && r.reason == TG_CONSTRAIN_FORMFIND_FAILED)
            printf("  form-finding found no stable shape near the projected one (raise "
                   "--ff-tolerance, or loosen the constraints)\n");
        printf("  displacement from the input: delta %.4g, Delta %.4g of the diagonal\n", r.delta,
               r.Delta);
        if (written) printf("  written: %s%s\n", out, ok ? "" : " (--keep-failed)");
    }
    free(meta);
    tg_constrain_result_free(&r);
    tg_structure_free(&s);
    tg_mesh_free(&zone);
    free(ref);
done:
    cli_groups_free(&planar);
    cli_groups_free(&shape);
    return rc;
}
