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

/* Simplification removes a cable only when the structure without it stays rigid with a
 * decade of margin: LP value <= this. A value between it and TG_TOL_FLEX is not a genuine
 * flex (a flex of a random unit g gives 1e-3..1) but an ill-conditioned, nearly flexible
 * structure (the LP stretches d to TG_TOL_LP_FEAS / sigma_min), whose verdict then
 * depends on the objective: measured on a 56-seed arch, where the removals passed four
 * verification objectives below 1e-5 and the design's check then found 1.07e-5 (and
 * Roth-Whiteley no strictly proper stress). Two decades above the noise (1e-8). */
#define TG_TOL_FLEX_MARGIN 1e-6

/* GLPK primal/dual feasibility tolerance (tol_bnd, tol_dj); its default 1e-7 is relative
 * to O(1) data, which normalised coordinates provide. Tighter than the default so that
 * TG_TOL_FLEX has room. */
#define TG_TOL_LP_FEAS 1e-9

/* Simplification's dual single-cable test (stability.h, tg_stress_lp_last_flex): the
 * Farkas certificate of "no self-stress frees this cable" is a flex d (normalised, box
 * |d| <= 1) that counts as the fast test's "indispensable" only when it stretches no
 * cable and shortens no strut beyond this, which is rounding (1e4 times double precision
 * on O(1) numbers), not TG_TOL_LP_FEAS: a d that needs more is a near-flex of a structure
 * rigid only with enormous multipliers. Measured on a form-found 84-seed arch: of 209
 * certificates, the 16 whose cable the fast test's certified LP calls redundant all
 * stretched some member by 2e-11 to 9e-10 (their elongations 6e-5 to 0.16); 133 of the
 * 193 it confirms are within 1e-12. */
#define TG_TOL_RAY_FEAS 1e-12

/* Connectivity revision (design.c): a cable counts as slackened by a flex d (normalised
 * coordinates) when |u.(d_i - d_j)| exceeds this fraction of max_k |d_k|. An LP vertex
 * leaves tight rows at 0 up to GLPK's TG_TOL_LP_FEAS (1e-9); genuine strains of a flex
 * scaled to O(1) are far larger, so a decade above the noise separates the two. */
#define TG_TOL_REV_STRAIN 1e-8

/* Simplification's final verification, for an objective no solver answers with a
 * certificate (stability.h, tg_flex_lp_set_certify: the structure is rigid, if at all,
 * only with dual multipliers of 1e9-1e11, measured on an 84-seed arch): each member may
 * stretch the wrong way by this much (normalised coordinates, a hundred times GLPK's
 * TG_TOL_LP_FEAS) and the d that allows, a near-flex, picks the removed cable to put back.
 * A well-braced structure moves by about this times its multipliers, far under the
 * verdict threshold. */
#define TG_TOL_NEAR_FLEX_SLACK 1e-7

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

/* Simplification's stress certificate (stability.h, tg_stress_lp): a removal is certified
 * without the first-order LP when a self-stress of the remaining members has every cable
 * tension >= 1/2 and every strut compression >= 1/2 (the LP asks for 1; normalised
 * coordinates, unit member directions) with no member force above 1 / TG_TOL_STRESS_CERT,
 * and its equilibrium residual, recomputed here, is at most TG_TOL_STRESS_CERT_RESIDUAL at
 * every node: a millionth of the smallest force, which moves no sign. The ratio bound
 * keeps what doubles can add up (forces of 1e8 leave rounding of 1e-8); measured on the
 * bench's arches, hypercube and torus: residuals of 1e-10 to 2e-9, ratios down to 1e-6
 * certified, the same cables kept as by the first-order LP. Anything else leaves the
 * verdict to the first-order LP. */
#define TG_TOL_STRESS_CERT 1e-8
#define TG_TOL_STRESS_CERT_RESIDUAL 1e-6
/* Simplification by the first-order LP (simplify.h) asks the certificate first only when
 * the input's own certified stress has every cable force at least this fraction of the
 * largest. An input certified only between TG_TOL_STRESS_CERT and this is rigid, but
 * barely so for the LP's margin (TG_TOL_FLEX_MARGIN, the same figure): measured on the
 * bench's form-found 84-seed arch (input ratio 2e-8), the certified batches removed 824 of
 * 1105 cables, the LP's final verification refuted them and 64 repairs did not mend it:
 * 530-810 cables kept, 71 s; the LP alone keeps 285 in 38 s. */
#define TG_TOL_STRESS_CERT_INPUT 1e-6

/* Stress matrix and prestress form: an eigenvalue counts as zero when its magnitude is
 * below this fraction of the largest magnitude; PSD allows -TOL too. */
#define TG_TOL_EIG 1e-8

/* Members of a self-stress with |omega| below this fraction of max |omega| are treated as
 * unstressed (they do not count as bars in the prestress test). */
#define TG_TOL_STRESS_ZERO 1e-9

/* Fabrication (checks.c): a cable whose tension in the fabrication self-stress (the most
 * even one, stability.h item 4) is under this fraction of the largest cable's is slack in
 * practice: pretension set by hand with tensioners (the paper, Sec. 6.1) is good to a few
 * percent, and the structure is then soft in the directions the cable braces. Measured
 * (fifth session): every design of the shipped examples has such cables (its most even
 * stress leaves 5-10 % of them under 1 %), a warning, not an error. */
#define TG_TOL_LOW_TENSION 0.01

/* Truss variant (truss.c, Sec. 6.2): a candidate cable that comes closer than this fraction
 * of the bounding-box diagonal to a strut or a node it does not end at is not proposed: it
 * would cross the tube (on a planar braced panel the second diagonal meets the strut one
 * exactly) or run through a joint. --clearance replaces it with an absolute distance, e.g.
 * the tube radius plus the cable radius. */
#define TG_TOL_TRUSS_CLEARANCE 1e-3

/* Support structures (support.c, Sec. 6.2): an object whose attachment points all lie
 * within this fraction of their extent from one line could turn about that line whatever
 * cables hold it (to first order), so the scene is refused. 1e-3 is a 1 mm offset on a 1 m
 * object: far above rounding, under anything one would call a triangle of attachments. */
#define TG_TOL_SUPPORT_COLLINEAR 1e-3
/* ... and an object whose attachment points' smallest spread (standard deviation across
 * their best plane) is under this fraction of their largest counts as flat: its bars get a
 * virtual node off the plane (support.c, flat_object). A tenth keeps the bar framework of
 * a nearly flat object from being nearly flexible (ill-conditioned) as well. */
#define TG_TOL_SUPPORT_FLAT 0.1
/* ... and an attachment point up to this fraction of the scene's diagonal inside its
 * object's mesh counts as on its surface (rounding of hand-typed or exported points): the
 * collision tests leave out that much of each end of a member. Deeper is refused. */
#define TG_TOL_SUPPORT_INSIDE 1e-4

/* Geometric constraints (constrain.c, Sec. 5.4): a constraint counts as met when its
 * residual (strut distance shortfall, distance from the group's plane, from the aligned
 * input shape, depth inside the zone) is at most this fraction of the bounding-box diagonal
 * (0.2 mm on a 2 m structure, under a workshop's drilling and cutting accuracy);
 * --tolerance replaces it. */
#define TG_TOL_CONSTRAINT 1e-4

/* ---- fabrication (fabrication/fab.h): physical lengths in metres, angles in radians -- */

/* A tube's reference line is the design's +z projected on the plane normal to the axis;
 * when that projection is shorter than this (axis within ~5.7 degrees of z) the design's
 * +x is projected instead, so the reference direction is never ill-conditioned. */
#define TG_FAB_REF_MIN_SIN 0.1

/* Physical lengths (metres) below this count as zero: a hole centre within it of the
 * node is not "beyond the node". A nanometre is far below any machining and far above
 * the rounding of metre-scale coordinates (~1e-16 m). */
#define TG_FAB_LENGTH_EPS 1e-9

/* sin(theta) of a cable almost along its tube's axis is clamped to this so the hole
 * offset r/tan(theta) stays finite; such a hole is reported as an insertion hazard. */
#define TG_FAB_MIN_SIN 1e-6
/* Mesh input (mesh.c): vertices closer than this fraction of the bounding-box diagonal are
 * one vertex. STL files store each triangle's corners separately in float32 (relative
 * precision 6e-8), so the threshold must sit above float rounding of normalised
 * coordinates and far below any meaningful feature: 1e-7 is both. */
#define TG_TOL_MERGE 1e-7

/* A triangle whose area is below this fraction of l^2 is degenerate (dropped and reported):
 * the square of TG_TOL_MERGE, i.e. a triangle with a side shorter than the merge distance
 * relative to a unit-size side. */
#define TG_TOL_DEGENERATE_AREA 1e-14

/* Connectivity (connect.c): a node lies on a convex-hull facet plane when its distance to
 * the plane is below this fraction of l. Hull facets are exact (CGAL), so this only
 * absorbs the rounding of coplanar input points (float32 meshes: ~1e-7). */
#define TG_TOL_HULL_PLANE 1e-6

/* Equilibrium cone (connect.c, tg_cone_margins): two unit directions at a node span a
 * candidate facet plane only when the sine of their angle exceeds TG_TOL_CONE_PARALLEL
 * (nearly parallel ones give no reliable normal), and a direction lies on a facet plane's
 * side when its signed sine exceeds TG_TOL_CONE_SIDE (within it, it counts as on the plane:
 * a strut on its cone's boundary is outside, as a zero-tension cable is no cable). */
#define TG_TOL_CONE_PARALLEL 1e-9
#define TG_TOL_CONE_SIDE 1e-12

/* Segment-inside-mesh test (geom_cgal.cpp): intersections with the surface closer than
 * this fraction of the segment length to an end point count as the end point itself. */
#define TG_TOL_SEGMENT_END 1e-6

/* A point computed on a flat face (the midpoint of a segment lying in it) lands off the face
 * by rounding, ~1e-16 of l; "outside by less than this fraction of l" counts as on the
 * surface. Far below any real gap a segment could bridge. */
#define TG_TOL_SURFACE 1e-9

/* Symmetry detection (connect.c): a node's image under a mirror or rotation must lie within
 * this fraction of l of another node. Inputs generated symmetric in double precision match
 * to ~1e-15; 1e-6 also accepts float32 files. */
#define TG_TOL_SYMMETRY 1e-6

/* A cut (cutting plane, blossom, conflict row) is added from the LP relaxation's optimum
 * only when it is violated by more than this (the rows have 0/1/2 coefficients and
 * right-hand sides 1 or 2: an absolute margin above GLPK's feasibility tolerance), and an
 * edge counts as fractional when 1e-6 < x < 1 - 1e-6. */
#define TG_TOL_LP_CUT 1e-6

/* Mesh repair (geom_cgal.cpp): a closed repaired mesh must enclose more than this fraction
 * of l^3 (l its bounding-box diagonal). A flat sheet closed over its boundary encloses
 * ~1e-17 (rounding); the thinnest solid worth a tensegrity, a 1000:1 plate, ~1e-4. */
#define TG_TOL_REPAIR_VOLUME 1e-9

/* Balancing (balance.c) keeps struts at least the kept distance D apart through linearised
 * rows, exact to second order in the step: an accepted step may end this fraction of the
 * diagonal under D (rounding and the last trust radii's curvature), never more. 1e-9 of a
 * 10 m structure is 10 nm. */
#define TG_TOL_STRUT_GAP 1e-9
/* The same for the insertion angles balancing keeps (radians: 1e-9 is 6e-8 degrees). */
#define TG_TOL_INSERTION 1e-9

#endif
