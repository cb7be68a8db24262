/* cmd_gen.c: `tensegrity gen prism|icosahedron|bridge|random` - classic and test
 * structures. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../gen.h"
#include "cli.h"

void cmd_gen_usage(void)
{
    puts("usage: tensegrity gen prism --struts N [--twist DEG] [--height H] [--radius R]\n"
         "       tensegrity gen icosahedron [--strut-length L] [--gap G]\n"
         "       tensegrity gen bridge [--panels N] [--span L] [--height H] [--width W]\n"
         "       tensegrity gen random --nodes N [--knn K]\n"
         "  common: -o FILE.json (default: standard output) [--perturb EPS] [--seed N]\n"
         "Prism convention: struts b_i-t_i, top ring rotated by the twist about +z, vertical\n"
         "cables b_i-t_{i-1}; stable exactly at twist = 90 + 180/N degrees (the default).\n"
         "Icosahedron: three pairs of parallel struts; stable at gap = L/2 (the default).\n"
         "Bridge: a truss of struts only (two Warren side trusses joined by cross struts;\n"
         "defaults 6 panels, span 6, height 1, width 1), input for `tensegrity truss`.\n"
         "--perturb moves every coordinate by up to EPS times the bounding-box diagonal.");
}

int cmd_gen(int argc, char **argv)
{
    if (argc < 2) {
        cli_error("gen: which structure? prism, icosahedron, bridge or random");
        return EXIT_BAD;
    }
    const char *kind = argv[1], *out = NULL;
    int n = 0, nodes = 0, knn = 8, have_twist = 0, panels = 6;
    double twist = 0, height = 1, radius = 1, len = 1, gap = 0, eps = 0, span = 6, width = 1;
    uint64_t seed = 1;
    for (int i = 2; i < argc; i++) {
        int r;
        double tw;
        if ((r = cli_int(argc, argv, &i, "--struts", &n)) ||
            (r = cli_int(argc, argv, &i, "--nodes", &nodes)) ||
            (r = cli_int(argc, argv, &i, "--knn", &knn)) ||
            (r = cli_int(argc, argv, &i, "--panels", &panels)) ||
            (r = cli_double(argc, argv, &i, "--span", &span)) ||
            (r = cli_double(argc, argv, &i, "--width", &width)) ||
            (r = cli_double(argc, argv, &i, "--height", &height)) ||
            (r = cli_double(argc, argv, &i, "--radius", &radius)) ||
            (r = cli_double(argc, argv, &i, "--strut-length", &len)) ||
            (r = cli_double(argc, argv, &i, "--gap", &gap)) ||
            (r = cli_double(argc, argv, &i, "--perturb", &eps)) ||
            (r = cli_u64(argc, argv, &i, "--seed", &seed)) ||
            (r = cli_string(argc, argv, &i, "-o", &out))) {
            if (r < 0) return EXIT_BAD;
            continue;
        }
        if ((r = cli_double(argc, argv, &i, "--twist", &tw))) {
            if (r < 0) return EXIT_BAD;
            twist = tw;
            have_twist = 1;
            continue;
        }
        cli_error("gen: unknown argument %s", argv[i]);
        return EXIT_BAD;
    }
    if (eps < 0 || eps > 1) {
        cli_error("gen: --perturb must be in [0, 1] (a fraction of the bounding-box diagonal)");
        return EXIT_BAD;
    }
    tg_structure s = {0};
    tg_error err = {0};
    tg_status st;
    char meta[512];
    if (!strcmp(kind, "prism")) {
        if (n < 3) {
            cli_error("gen prism: --struts N with N >= 3 is required");
            return EXIT_BAD;
        }
        double a = have_twist ? twist * M_PI / 180.0 : tg_gen_prism_stable_twist(n);
        st = tg_gen_prism(&s, n, a, height, radius, &err);
        snprintf(meta, sizeof meta,
                 "{\"generator\":\"prism\",\"struts\":%d,\"twist_deg\":%.17g,\"height\":%.17g,"
                 "\"radius\":%.17g,\"perturb\":%.17g,\"seed\":%llu}",
                 n, a * 180.0 / M_PI, height, radius, eps, (unsigned long long)seed);
    } else if (!strcmp(kind, "icosahedron")) {
        st = tg_gen_icosahedron(&s, len, gap, &err);
        snprintf(meta, sizeof meta,
                 "{\"generator\":\"icosahedron\",\"strut_length\":%.17g,\"gap\":%.17g,"
                 "\"perturb\":%.17g,\"seed\":%llu}",
                 len, gap > 0 ? gap : len / 2, eps, (unsigned long long)seed);
    } else if (!strcmp(kind, "bridge")) {
        st = tg_gen_bridge(&s, panels, span, height, width, &err);
        snprintf(meta, sizeof meta,
                 "{\"generator\":\"bridge\",\"panels\":%d,\"span\":%.17g,\"height\":%.17g,"
                 "\"width\":%.17g,\"perturb\":%.17g,\"seed\":%llu}",
                 panels, span, height, width, eps, (unsigned long long)seed);
    } else if (!strcmp(kind, "random")) {
        st = tg_gen_random(&s, nodes, knn, seed, &err);
        snprintf(
            meta, sizeof meta,
            "{\"generator\":\"random\",\"nodes\":%d,\"knn\":%d,\"perturb\":%.17g,\"seed\":%llu}",
            nodes, knn, eps, (unsigned long long)seed);
    } else {
        cli_error("gen: unknown structure '%s' (prism, icosahedron, bridge, random)", kind);
        return EXIT_BAD;
    }
    if (st) return cli_fail(&err);
    tg_gen_perturb(&s, eps, seed ^ 0x9e3779b97f4a7c15ULL);
    if ((st = tg_structure_meta_set(&s, "gen", meta, &err))) {
        tg_structure_free(&s);
        return cli_fail(&err);
    }
    if (out) {
        st = tg_structure_write(&s, out, &err);
    } else {
        char *text = NULL;
        size_t tl = 0;
        st = tg_structure_to_json(&s, &text, &tl, &err);
        if (!st) fwrite(text, 1, tl, stdout);
        free(text);
    }
    tg_structure_free(&s);
    return st ? cli_fail(&err) : 0;
}
