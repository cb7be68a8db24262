/* ilp_cbc.c: the COIN-OR Cbc back-end of ilp.h; the only file that includes Cbc's C
 * interface. Cbc is told to be silent (log level 0) and to measure its time limit in
 * wall-clock seconds ("timeMode elapsed"), the unit of --ilp-time-limit. */
#include "ilp.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <coin/Cbc_C_Interface.h>

#include "util.h"

tg_status tg_ilp_solve_cbc(const tg_ilp *p, const tg_ilp_params *par, tg_ilp_result *res, double *x,
                           tg_error *err)
{
    memset(res, 0, sizeof *res);
    res->gap = NAN;
    res->bound = NAN;
    int n = p->n_cols, m = p->n_rows;
    /* CSR -> CSC */
    int *start = calloc((size_t)n + 1, sizeof(int));
    int *index = malloc(sizeof(int) * (size_t)(p->nnz ? p->nnz : 1));
    double *value = malloc(sizeof(double) * (size_t)(p->nnz ? p->nnz : 1));
    double *cl = calloc((size_t)(n ? n : 1), sizeof(double));
    double *cu = malloc(sizeof(double) * (size_t)(n ? n : 1));
    double *rl = malloc(sizeof(double) * (size_t)(m ? m : 1));
    double *ru = malloc(sizeof(double) * (size_t)(m ? m : 1));
    int *fill = calloc((size_t)(n ? n : 1), sizeof(int));
    int *idx = malloc(sizeof(int) * (size_t)(n ? n : 1));
    if (!start || !index || !value || !cl || !cu || !rl || !ru || !fill || !idx) {
        free(start), free(index), free(value), free(cl), free(cu), free(rl), free(ru), free(fill),
            free(idx);
        return tg_error_set(err, TG_ERR_NOMEM, "ILP (Cbc): out of memory");
    }
    for (int k = 0; k < p->nnz; k++)
        start[p->col[k] + 1]++;
    for (int j = 0; j < n; j++)
        start[j + 1] += start[j];
    for (int r = 0; r < m; r++) {
        for (int k = p->row_start[r]; k < p->row_start[r + 1]; k++) {
            int j = p->col[k], at = start[j] + fill[j]++;
            index[at] = r;
            value[at] = p->val[k];
        }
        /* Cbc's "infinity" is COIN_DBL_MAX; +-INFINITY is accepted as the same */
        rl[r] = p->lo[r];
        ru[r] = p->hi[r];
    }
    for (int j = 0; j < n; j++) {
        cu[j] = p->fixed_zero[j] ? 0.0 : 1.0;
        idx[j] = j;
    }
    Cbc_Model *cm = Cbc_newModel();
    if (!cm) {
        free(start), free(index), free(value), free(cl), free(cu), free(rl), free(ru), free(fill),
            free(idx);
        return tg_error_set(err, TG_ERR_NOMEM, "ILP (Cbc): cannot create a model");
    }
    /* minimise -c rather than maximise c: with objective sense -1, Cbc 2.10 turns a MIP
     * start into a wrong cutoff and stops at the start "proven optimal" (measured on the
     * examples: objective -5.65 instead of -5.03) */
    for (int j = 0; j < n; j++)
        cl[j] = -p->obj[j];
    Cbc_loadProblem(cm, n, m, start, index, value, NULL, cu, cl, rl, ru);
    for (int j = 0; j < n; j++)
        Cbc_setInteger(cm, j);
    Cbc_setObjSense(cm, 1.0);
    Cbc_setLogLevel(cm, 0);
    Cbc_setParameter(cm, "timeMode", "elapsed");
    Cbc_setParameter(cm, "threads", "1"); /* determinism, and the machine is shared */
    /* Cbc 2.10.8 crashes (NULL read in CglPreProcess::postProcess, seen under ASan on a
     * 240-seed torus, max-length, when the time limit struck during the search) with its
     * integer preprocessing on: keep it off */
    Cbc_setParameter(cm, "preprocess", "off");
    /* Of Cbc's default cut generators only the clique cuts pay on the strut ILP: its rows
     * are set-packing pairs (constraint 3), which clique cuts merge into much tighter rows,
     * matching equalities (Eq. 2) and covering planes, where probing, Gomory and MIR cuts
     * at every node cost more than they prune. Measured over the bench's arches and CGAL
     * meshes at 56 and 84 seeds (README, "ILP back-ends"). The order matters: "cuts off"
     * first turns every generator off. */
    Cbc_setParameter(cm, "cuts", TG_ILP_CBC_CUTS);
    Cbc_setParameter(cm, "clique", TG_ILP_CBC_CLIQUE);
    if (par && par->time_limit > 0) Cbc_setMaximumSeconds(cm, par->time_limit);
    if (par && par->mip_gap > 0) Cbc_setAllowableFractionGap(cm, par->mip_gap);
    if (par && par->node_limit > 0) Cbc_setMaximumNodes(cm, par->node_limit);
    if (par && par->incumbent) Cbc_setMIPStartI(cm, n, idx, par->incumbent);
    double t0 = tg_now();
    int rc = Cbc_solve(cm);
    res->seconds = tg_now() - t0;
    free(start), free(index), free(value), free(cl), free(cu), free(rl), free(ru), free(fill),
        free(idx);
    if (Cbc_isAbandoned(cm)) {
        Cbc_deleteModel(cm);
        return tg_error_set(err, TG_ERR_SOLVER, "ILP (Cbc): abandoned (numerical difficulties)");
    }
    (void)rc;
    res->nodes = Cbc_getNodeCount(cm);
    const double *best = Cbc_bestSolution(cm);
    res->has_solution = best != NULL;
    if (best) {
        res->objective = -Cbc_getObjValue(cm);
        if (x)
            for (int j = 0; j < n; j++)
                x[j] = best[j] > 0.5 ? 1.0 : 0.0;
    }
    res->bound = -Cbc_getBestPossibleObjValue(cm);
    if (Cbc_isProvenOptimal(cm) && best) {
        res->outcome = TG_ILP_OPTIMAL;
    } else if (Cbc_isProvenInfeasible(cm) && !best) {
        res->outcome = TG_ILP_INFEASIBLE;
    } else {
        res->outcome = best ? TG_ILP_FEASIBLE : TG_ILP_NO_ANSWER;
    }
    if (best && isfinite(res->bound)) {
        double d = fabs(res->objective);
        res->gap = fabs(res->bound - res->objective) / (d > 1.0 ? d : 1.0);
    }
    if (res->outcome == TG_ILP_OPTIMAL && (!par || par->mip_gap <= 0)) {
        res->gap = 0; /* proven: Cbc's bound after a proof may be stale */
        res->bound = res->objective;
    }
    Cbc_deleteModel(cm);
    if (par && par->interrupt && *par->interrupt)
        return tg_error_set(err, TG_ERR_INTERRUPTED, "ILP: interrupted");
    return TG_OK;
}
