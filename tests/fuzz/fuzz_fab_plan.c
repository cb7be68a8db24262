/* fuzz_fab_plan.c: libFuzzer harness for what fab does with a design it has read: the
 * plan (holes, angles, lengths, groups), the hazard checks and the text outputs
 * (fabrication/plan.c, checks.c, fab_write.c renderers), on any design the reader accepts
 * - degenerate geometry included. A made-up self-stress (struts -1, cables 1) stands in
 * for the stability check, which is not under test here.
 * Properties beyond "no crash" (ASan/UBSan): a failure says why; every rendered text is
 * non-empty; the plan's counts match the design's. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fab.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_structure s = {0};
    tg_error err = {0};
    if (tg_structure_parse(&s, (const char *)data, size, "fuzz", NULL, &err) != TG_OK)
        return 0;
    if (s.n_nodes > 64) { /* the checks are quadratic; keep executions fast */
        tg_structure_free(&s);
        return 0;
    }
    int m = tg_structure_n_members(&s);
    double *w = malloc(sizeof(double) * (size_t)(m + 1));
    for (int k = 0; k < m; k++)
        w[k] = k < s.n_struts ? -1.0 : 1.0;
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    if (s.n_nodes > 0 && (data[0] & 1))
        parts.scale = 0.001; /* millimetre designs: small tubes, crowded holes */
    tg_fab_plan plan = {0};
    err.msg[0] = '\0';
    if (tg_fab_plan_build(&s, w, data[0] & 2, &parts, &plan, &err) == TG_OK) {
        if (plan.n_struts != s.n_struts || plan.n_cables != s.n_cables ||
            plan.n_holes != 2 * s.n_cables)
            abort();
        tg_fab_source src = {"fuzz.json", "fuzz", "super-stable", 0};
        char *t[6] = {0};
        if (tg_fab_render_json(&plan, &src, &t[0], &err) ||
            tg_fab_render_struts_csv(&plan, &t[1], &err) ||
            tg_fab_render_cables_csv(&plan, &t[2], &err) ||
            tg_fab_render_holes_csv(&plan, &t[3], &err) ||
            tg_fab_render_bom_csv(&plan, &t[4], &err) ||
            tg_fab_render_report(&plan, &src, &t[5], &err))
            abort();
        for (int k = 0; k < 6; k++) {
            if (!t[k] || !t[k][0])
                abort();
            free(t[k]);
        }
    } else if (err.msg[0] == '\0') {
        abort();
    }
    tg_fab_plan_free(&plan);
    free(w);
    tg_structure_free(&s);
    return 0;
}
