/* stability.h: is a tensegrity stable? Paper Sec. 4.2 and 5.2, with the classical
 * certificates beside it.
 *
 * In:  a validated tg_structure (pure or not).
 * Out: tg_stability, the verdicts and numbers below. Arrays inside it (flex, stress) are
 *      owned by the result; tg_stability_free releases them.
 *
 * 1. First-order (infinitesimal) rigidity, the paper's criterion (Sec. 5.2): variables d
 *    in R^{3n}; Eq. 5 per member, cable e_ij.(d_i - d_j) <= 0, strut >= 0 (e_ij the unit
 *    direction, which scales each row and changes no sign); Eq. 4 (sum d_i = 0,
 *    sum q_i x d_i = 0 about the centroid); the box |d_k| <= 1; maximise g.d and -g.d for
 *    a seeded random unit g. Unstable iff an LP value exceeds TG_TOL_FLEX; the flex d is
 *    returned. Coordinates are q = (p - centroid) / l, l the bounding-box diagonal.
 * 2. Roth-Whiteley: rank R = 3n - 6 (R the rigidity matrix) and a strictly proper
 *    self-stress exists (LP: R^T w = 0, cables w >= t, struts -w >= t, sum |w| = m,
 *    maximise t). If no non-zero sign-correct stress exists at all, Gordan's theorem gives
 *    a motion that strictly shortens every cable and lengthens every strut: "unstable" is
 *    then certified.
 * 3. Connelly's certificates from a proper stress w: the stress matrix Omega (n x n) PSD
 *    with nullity 4 and member directions on no conic at infinity -> super stable;
 *    Omega (x) I_3 positive definite on the non-trivial flexes of the stressed bars ->
 *    prestress stable. When the stress space has several dimensions, a few stresses are
 *    tried (the max-min one, random vertices of the proper-stress polytope, their mean);
 *    none certifying means "not certified", never "unstable".
 * 4. The self-stress as force densities (force / length), struts then cables, scaled so
 *    the largest cable is 1: the stress that maximises the smallest cable tension relative
 *    to the largest (fabrication uses it: no cable near slack).
 */
#ifndef TG_STABILITY_H
#define TG_STABILITY_H

#include <stdint.h>
#include "lp.h"
#include "structure.h"

typedef enum tg_stability_class {
    TG_CLASS_RIGID,            /* first-order rigid (item 1) */
    TG_CLASS_SUPER_STABLE,     /* item 3, Omega PSD, nullity 4, no conic at infinity */
    TG_CLASS_PRESTRESS_STABLE, /* item 3, second-order form positive on flexes */
    TG_CLASS_NOT_CERTIFIED,    /* a proper stress exists, no certificate found */
    TG_CLASS_UNSTABLE          /* first-order flexible and no proper self-stress (certified) */
} tg_stability_class;

const char *tg_stability_class_name(tg_stability_class c);

typedef struct tg_stability_options {
    uint64_t seed;        /* objective g of the first-order LP */
    int first_order_only; /* skip items 2-4 */
    int extra_stresses;   /* random stresses tried for item 3 (0 = default 4) */
    double lp_time_limit; /* seconds per LP solve, 0 = none */
    tg_interrupt_flag *interrupt;
} tg_stability_options;

typedef struct tg_stability {
    int n_nodes, n_members;
    /* 1 */
    int rigid;
    double lp_value;  /* the larger of max g.d and max -g.d */
    double flex_norm; /* max over nodes of |d_i| (normalised units), 0 when rigid */
    double *flex;     /* 3n: the flex, in normalised coordinates; NULL when rigid */
    /* 2 */
    int rigidity_rank, expected_rank, stress_dim;
    int any_proper_stress; /* a non-zero sign-correct self-stress exists */
    int proper_stress;     /* a strictly proper self-stress exists */
    double stress_margin;  /* max-min |w| with sum |w| = m: > 0 iff strictly proper */
    int rigid_rw;
    int disagree; /* items 1 and 2 disagree */
    /* 3 */
    int super_stable, prestress_stable, conic_ok;
    int omega_nullity;
    double omega_min_eig;     /* smallest eigenvalue of Omega / largest |eigenvalue| */
    double prestress_min_eig; /* smallest eigenvalue of the form on flexes (relative) */
    int flex_dim;             /* non-trivial flexes of the stressed bars */
    int stresses_tried;
    int objectives_replaced;    /* item 1: objectives no LP solver answered, replaced */
    int first_order_unanswered; /* item 1: not even the last objective was answered with a
                                   certificate (stability.h, tg_flex_lp_set_certify): rigid
                                   is then 0 (not shown) and lp_value NaN */
    /* 4 */
    double *stress;       /* n_members force densities, largest cable = 1; NULL if none */
    double tension_ratio; /* smallest cable force over the largest in that stress (NaN
                             without one): how far from slack the least loaded cable is */
    tg_stability_class cls;
    /* cost */
    double first_order_seconds; /* item 1 alone (the paper's test) */
    int lp_solves;
    double lp_seconds, la_seconds;
} tg_stability;

/* Item 1 tries at most this many objectives (each a g, -g pair), see stability.c. */
#define TG_FIRST_ORDER_OBJECTIVES 3

/* Run items 1-4 (or 1 only). TG_OK whatever the verdict; a status only when a call fails.
 * `out` is overwritten (free it with tg_stability_free). */
tg_status tg_stability_check(const tg_structure *s, const tg_stability_options *opt,
                             tg_stability *out, tg_error *err);
void tg_stability_free(tg_stability *r);

/* Item 1 alone at positions pos (3n; NULL = s->nodes), objective seed `seed`: *rigid as
 * tg_stability_check's `rigid` with first_order_only. For stages that move nodes and must
 * keep the structure rigid (constrain.h, balance.h). */
tg_status tg_first_order_rigid_at(const tg_structure *s, const double *pos, uint64_t seed,
                                  double lp_time_limit, tg_interrupt_flag *interrupt, int *rigid,
                                  tg_error *err);

/* Item 4 alone, at positions pos (3n; NULL = s->nodes): the largest t such that a
 * self-stress has every cable force in [t, 1] and every strut force <= 0 (forces on the
 * unit directions; the ratio check reports as tension_ratio). w (m entries, may be NULL)
 * gets those forces. *feasible = 0 (and *t = 0) when the LP has no solution (no
 * self-stress with struts compressed and cables in [0, 1] but 0); unlike item 4, a t of 0
 * or just above it is returned as it is. Balancing (balance.h) starts from it.
 * warm: NULL, or where the LP is kept between calls on the same structure at other
 * positions (*warm NULL at first; the caller tg_lp_free()s it, lp.h): each solve then
 * starts from the last optimal basis (the dual simplex) and goes cold, as without it, when
 * that gives no optimum. Measured on balancing a 24-node form-found shape (276 members):
 * 20 ms a solve cold, 1 ms warm. */
tg_status tg_tension_lp(const tg_structure *s, const double *pos, double time_limit,
                        tg_interrupt_flag *interrupt, tg_lp **warm, double *t, double *w,
                        int *feasible, tg_error *err);

/* ---- item 2's stress LP as a reusable object (simplification's fast certificate) ----- */

/* Roth-Whiteley in the form a removal test needs: the members' forces w (struts first),
 * R^T w = 0 at every node (normalised coordinates), cables w >= 1, struts w <= -1,
 * minimise sum |w|. A structure with a strictly proper self-stress has a solution; taking
 * a cable out fixes its w at 0, a change of one column's bounds after which the dual
 * simplex goes on from the last basis in a few pivots (measured: 2-3 on the bench's
 * arches, 0.3 ms a test at 84 seeds, where a warm first-order LP takes 40 ms). Removing a
 * cable keeps the rigidity matrix's rank when the cable carried a non-zero force in some
 * self-stress (its row is then a combination of the others), so a strictly proper stress
 * of what remains, found after the removal of cables that were all in a first-order rigid
 * structure, certifies the result first-order rigid (Roth & Whiteley 1981).
 * Memory: tg_stress_lp_new allocates, tg_stress_lp_free releases; s is read only. */
typedef struct tg_stress_lp tg_stress_lp;

tg_status tg_stress_lp_new(tg_stress_lp **out, const tg_structure *s, tg_error *err);
void tg_stress_lp_free(tg_stress_lp *sp);
/* Member k (struts first) left out (w_k = 0) or back in. */
tg_status tg_stress_lp_set_member_active(tg_stress_lp *sp, int member, int active, tg_error *err);
/* *proper = 1: a strictly proper self-stress of the active members within
 * TG_TOL_STRESS_CERT and TG_TOL_STRESS_CERT_RESIDUAL (tg_tol.h) was found and checked here;
 * -1: the LP has no solution (no strictly proper stress: not first-order rigid, unless
 * the solver is wrong); 0: neither shown (a ratio or residual beyond the bounds, or no
 * answer within time_limit seconds, 0 = none). A try that does not certify goes back to
 * the basis of the last one that did, so the next starts warm. TG_OK in all these cases. */
tg_status tg_stress_lp_certify(tg_stress_lp *sp, double time_limit, int *proper, tg_error *err);
/* The certificate's ratio bound (smallest force over largest; default TG_TOL_STRESS_CERT;
 * values under it are taken as it). */
void tg_stress_lp_set_min_ratio(tg_stress_lp *sp, double ratio);
/* Poll `flag` during solves (NULL: never interrupted; TG_ERR_INTERRUPTED when raised). */
void tg_stress_lp_set_interrupt(tg_stress_lp *sp, tg_interrupt_flag *flag);
int tg_stress_lp_solves(const tg_stress_lp *sp);
double tg_stress_lp_seconds(const tg_stress_lp *sp);

/* The same object as the Farkas dual of the single-cable test (simplify.h): the fast test
 * maximises cable c's elongation over the flexes of the structure without c, and that
 * maximum is 0 exactly when c's row is a combination of the other rows with the signs of
 * their constraints, i.e. when a self-stress has w_c = -1 (c pushed, as a strut would be),
 * every other active cable w >= 0 and every strut w <= 0. tg_stress_lp_new_redundancy
 * builds the LP with those bounds (no member under test yet: every cable w >= 0, which
 * w = 0 solves); tg_stress_lp_test_cable fixes member c's force at -1 (active or not: the
 * question is about the others), solves (dual simplex from the last basis: only bounds
 * change between tests), and puts c's bounds back as its active flag says.
 * *redundant = 1 when a solution's equilibrium residual rho, recomputed here from the
 * member directions with any wrong-signed force taken as 0, has |rho|_1 <= bound: then
 * every flex d (|d_j| <= 1, normalised coordinates) of the structure without c has
 * e_c.(d_a - d_b) <= |rho|_1 (the other rows' terms are <= 0 by their signs), so the fast
 * test's maximum is at most bound: its verdict, certified. *redundant = 0: not shown (no
 * such stress, a larger residual, or no answer): the fast test decides (its tolerance
 * passes cables no exact stress frees: on the bench's 84-seed arch a third of the tests).
 * *residual (may be NULL) gets |rho|_1, or +inf without a solution. On rigid structures
 * the fast test's feasible set is the single point d = 0, a degenerate LP that GLPK solves
 * slowly and now and then not at all (84-seed arch: 70 ms a solve, a third of them passed
 * on to Clp); this LP has a right-hand side that is not 0 and answers in 13 ms there.
 * (Minimising |rho|_1 instead, with residual columns, would answer every test as the fast
 * test does, but was as degenerate: 45 ms a solve there, a third without an answer.) */
tg_status tg_stress_lp_new_redundancy(tg_stress_lp **out, const tg_structure *s, tg_error *err);
tg_status tg_stress_lp_test_cable(tg_stress_lp *sp, int member, double bound, double time_limit,
                                  int *redundant, double *residual, tg_error *err);
/* When the last tg_stress_lp_test_cable found no such stress (the LP infeasible), its
 * Farkas certificate as a flex of the structure without the cable: d (3n, normalised
 * coordinates, |d_j| <= 1, orthogonal to the trivial motions) moves no active cable longer
 * and no strut shorter beyond TG_TOL_RAY_FEAS (tg_tol.h), checked here, and lengthens the cable by
 * the value returned: a feasible point of the fast test's LP, so its maximum is at least that (the
 * fast test's "indispensable" when the value is over its threshold, without its LP). Returns 0 (d
 * untouched) when the last test left no such flex. d may be NULL. */
double tg_stress_lp_last_flex(const tg_stress_lp *sp, double *d);

/* ---- the first-order LP as a reusable object (form-finding, simplification) ---------- */

typedef struct tg_flex_lp tg_flex_lp;

/* Build the LP of item 1 for s (normalised coordinates, box |d| <= 1). */
tg_status tg_flex_lp_new(tg_flex_lp **out, const tg_structure *s, tg_error *err);
void tg_flex_lp_free(tg_flex_lp *lp);

/* Move the nodes (same connectivity): only coefficients change, the basis is kept.
 * positions has 3n entries in the structure's own units. */
tg_status tg_flex_lp_set_positions(tg_flex_lp *lp, const double *positions, tg_error *err);

/* Switch member k's constraint off (its row becomes free) or on again. */
tg_status tg_flex_lp_set_member_active(tg_flex_lp *lp, int member, int active, tg_error *err);

/* Maximise g.d (g has 3n entries, any scale) subject to the LP; *value = g.d at the
 * optimum, d (3n, may be NULL) the solution in normalised coordinates. A limit reached
 * is TG_ERR_LIMIT. */
tg_status tg_flex_lp_maximise(tg_flex_lp *lp, const double *g, double time_limit, double *value,
                              double *d, tg_error *err);

/* Poll `flag` during solves (NULL: never interrupted). */
void tg_flex_lp_set_interrupt(tg_flex_lp *lp, tg_interrupt_flag *flag);
/* tg_flex_lp_maximise with fallbacks, for stages that must not stop on a solver hiccup:
 * a solve that reaches time_limit or fails (when the structure is rigid the feasible set
 * is the single point d = 0 and GLPK, warm or cold, now and then calls it infeasible,
 * fails with GLP_EFAIL or stalls) is solved again: when the first try called the LP
 * infeasible, by GLPK warm from the last good basis at TG_TOL_LP_FEAS_RETRY (counted in
 * *loose, not in *cold); then by COIN-OR Clp, cold (lp.h, tg_lp_solve_clp); then by GLPK
 * cold (slack basis, dual simplex); then cold at TG_TOL_LP_FEAS_RETRY; last in exact
 * rational arithmetic (glp_exact); each GLPK fallback within TG_FLEX_FALLBACK_SECONDS.
 * *cold counts the solves that needed a cold fallback, *loose those decided at the looser
 * tolerance (both may be NULL). The basis is kept after a successful first try and reset
 * otherwise. */
/* Limit of each GLPK fallback solve (a cold GLPK solve ran for more than 10 minutes on an
 * 84-seed arch). */
#define TG_FLEX_FALLBACK_SECONDS 60.0
/* Simplex iterations allowed per solve, times rows + columns: the first try, then each
 * GLPK fallback. The homogeneous LP is degenerate at d = 0 and GLPK now and then stalls
 * there (10^4 dual or 2 * 10^5 primal iterations in 5 s on a 56-seed arch, where a cold
 * solve that converges takes at most 1.9 x (rows + columns)); an iteration count detects
 * the stall in a tenth of the time and, unlike a clock, gives the same verdicts on every
 * machine. */
#define TG_FLEX_ITERATIONS 5
#define TG_FLEX_ITERATIONS_FALLBACK 20
/* The dual simplex from a basis given by tg_flex_lp_set_basis: this many iterations per
 * rows + columns, then the primal simplex from the same basis with the usual limit. Such a
 * solve takes 2-300 pivots where it converges (56- and 240-node structures), but the dual
 * simplex now and then stalls on the degenerate LP (a form-found 56-seed arch: 4 of 527
 * solves ran into TG_FLEX_ITERATIONS, 2.2 s each, most of that form-finding's time). */
#define TG_FLEX_ITERATIONS_KEPT 0.5
tg_status tg_flex_lp_maximise_retry(tg_flex_lp *lp, const double *g, double time_limit,
                                    double *value, double *d, int *cold, int *loose, tg_error *err);

/* Certified answers. A solver's optimum at or under `claim` (default TG_TOL_FLEX: the
 * verdict "no flex" of a caller whose threshold is claim) is accepted only when the
 * solver's row duals (GLPK's refined by one BTRAN step, lp.h) prove by weak duality, in
 * this file's own arithmetic, that the LP's value is at most TG_TOL_FLEX: for multipliers
 * y of the right signs every feasible d has g.d <= sum_j |(g - A^T y)_j| (the box).
 * Otherwise the answer is the solver's error (TG_ERR_SOLVER, the next solver of the retry
 * chain is asked; tg_flex_lp_uncertified counts them). Measured on a simplified 84-seed
 * arch: GLPK and Clp called the optimum 0 for 4 of 12 random objectives where a flex of
 * value 0.04-0.7 for them was known (the structure had passed eight objectives in
 * simplification's verification); their duals bounded the value by 0.03-0.4 only. A flex
 * found (an optimum above claim) needs no certificate: it is a feasible d. */
void tg_flex_lp_set_certify(tg_flex_lp *lp, double claim);
/* The weak-duality bound itself, for row multipliers y (m + 6 entries: members in the
 * structure's order, then Eq. 4), wrong-signed entries ignored: an upper bound of
 * max g.d for any y (for tests and diagnostics). */
double tg_flex_lp_dual_bound(const tg_flex_lp *lp, const double *g, const double *y);
int tg_flex_lp_uncertified(const tg_flex_lp *lp);

/* With on, tg_flex_lp_maximise_retry stops after Clp (TG_ERR_SOLVER when neither GLPK's
 * first try nor Clp answered with a certificate): for callers to whom "no answer" is a safe
 * answer (simplification keeps the cable). The cold GLPK solves that follow cost up to
 * 2 x 60 s each and, measured on 56- and 84-seed arches, seldom answer where Clp did not. */
void tg_flex_lp_set_short_chain(tg_flex_lp *lp, int on);
/* Let every member stretch the wrong way by `slack` (cables e.d <= slack, struts
 * e.d >= -slack; 0, the default, is the LP of item 1). A structure that is rigid only with
 * enormous dual multipliers (uncertifiable) then shows a near-flex: the d that such tiny
 * stretches allow. Turn certification off (tg_flex_lp_set_certify(lp, -INFINITY)): the
 * weak-duality bound above is for slack 0. */
tg_status tg_flex_lp_set_slack(tg_flex_lp *lp, double slack, tg_error *err);

/* Whether tg_flex_lp_maximise_retry ends with the exact-arithmetic solve (default 1). */
void tg_flex_lp_set_exact_fallback(tg_flex_lp *lp, int on);

/* GLPK feasibility tolerance of the following solves (0 = TG_TOL_LP_FEAS). The retry
 * value TG_TOL_LP_FEAS_RETRY is for problems GLPK wrongly calls infeasible. */
void tg_flex_lp_set_feas_tol(tg_flex_lp *lp, double tol);

/* Forget the simplex basis: the next solve starts cold (the fallback when a warm solve
 * hits its time limit). */
void tg_flex_lp_reset_basis(tg_flex_lp *lp);
/* The simplex basis, as tg_flex_lp_basis_size statuses: of the LP now (get), and one to start
 * the next solve from (set; stat must stay valid until that solve), which that solve takes
 * with the dual simplex (TG_FLEX_ITERATIONS_KEPT). Form-finding keeps
 * one basis per objective: after a step, the basis optimal for the same objective at the
 * previous shape is close to optimal again, and the dual simplex gets there in fewer pivots
 * than the primal (measured on a 240-node random structure: ~150 dual pivots, ~280 primal,
 * ~1000 from the basis of another objective). */
int tg_flex_lp_basis_size(const tg_flex_lp *lp);
void tg_flex_lp_get_basis(const tg_flex_lp *lp, int *stat);
void tg_flex_lp_set_basis(tg_flex_lp *lp, const int *stat);
/* Simplex iterations of every solve so far (deterministic, unlike seconds). */
long tg_flex_lp_iterations(const tg_flex_lp *lp);

/* The normalisation used: q = (p - centroid) / scale. */
void tg_flex_lp_normalisation(const tg_flex_lp *lp, double centroid[3], double *scale);
int tg_flex_lp_solves(const tg_flex_lp *lp);
double tg_flex_lp_seconds(const tg_flex_lp *lp);

/* Unit random objective of length 3n from rng state *seed (advanced). */
void tg_random_objective(uint64_t *seed, int n3, double *g);

#endif
