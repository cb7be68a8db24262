/* tg_tol.h: every numerical tolerance of the design pipeline, in one place.
 *
 * All geometry is first centred on the node centroid and divided by the diagonal l of the
 * axis-aligned bounding box, so the tolerances below are dimensionless: a structure of
 * 1 mm and one of 1 km get the same verdict. Each constant says where it comes from.
 */
#ifndef TG_TOL_H
#define TG_TOL_H

/* A member shorter than this fraction of l is "zero-length": its direction, hence its row
 * of Eq. 5, is undefined. 1e-9 is far above double rounding of normalised coordinates
 * (~1e-16) and far below any buildable member. */
#define TG_TOL_ZERO_LENGTH 1e-9

/* First-order LP (Sec. 5.2): with the box |d_k| <= 1 and a unit objective g, a genuine
 * flex gives g.d of order 1e-3..1; GLPK's feasibility tolerance (set to
 * TG_TOL_LP_FEAS below) lets a rigid structure show spurious values of order 1e-8. The
 * verdict threshold sits between, four decades above the noise. */
#define TG_TOL_FLEX 1e-5

/* GLPK primal/dual feasibility tolerance (tol_bnd, tol_dj); its default 1e-7 is relative
 * to O(1) data, which normalised coordinates provide. Tighter than the default so that
 * TG_TOL_FLEX has room. */
#define TG_TOL_LP_FEAS 1e-9

/* When the structure is first-order rigid the LP's feasible set is the single point d = 0,
 * and at TG_TOL_LP_FEAS GLPK's simplex (warm, or cold dual) sometimes reports that
 * infeasible, e.g. on minimally rigid structures after simplification (measured: half of
 * the random objectives on an 84-node structure with 4 self-stresses). The retry with
 * GLPK's default tolerance solved every such case measured (cold, primal or dual). Its
 * spurious LP values should be of order 1e-7 (not measured separately), two decades under
 * TG_TOL_FLEX. Used only as the last fallback of tg_flex_lp_maximise_retry (form-finding,
 * simplification and the first-order test of tg_stability_check). */
#define TG_TOL_LP_FEAS_RETRY 1e-7

/* Numerical rank of the rigidity matrix R (m x 3n): a singular value counts as zero when
 * below this fraction of the largest one. Eigenvalues of R^T R are squares of singular
 * values, so the eigenvalue threshold is the square of this one. Generic rank drops of
 * real structures show up as sigma/sigma_max below 1e-10; well-conditioned directions stay
 * above 1e-5 for the sizes we handle (up to a few thousand nodes). */
#define TG_TOL_RANK 1e-7

/* Strictly proper self-stress (Roth-Whiteley): the LP maximises the smallest |omega|
 * subject to sum |omega| = m; a result above this margin counts as strictly proper. */
#define TG_TOL_STRESS_MARGIN 1e-7

/* Stress matrix and prestress form: an eigenvalue counts as zero when its magnitude is
 * below this fraction of the largest magnitude; PSD allows -TOL too. */
#define TG_TOL_EIG 1e-8

/* Members of a self-stress with |omega| below this fraction of max |omega| are treated as
 * unstressed (they do not count as bars in the prestress test). */
#define TG_TOL_STRESS_ZERO 1e-9

#endif
