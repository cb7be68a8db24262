/* simulate.h: the physical simulation of paper Sec. 6.1, by Position-Based Dynamics (Mueller
 * et al. 2007): "node positions are reprojected so to adhere to hard positional
 * constraints (e.g. non intersection with the ground) ... we impose that the length of all
 * cables/struts are bounded above/below by their rest (i.e. initial) length (Eq. 1). Every
 * other deformation is allowed" (struts may lengthen: their resistance to extension is not
 * relied on). Two scenarios, as the paper's: a random load on the nodes, and a drop onto
 * the ground at a random angle.
 *
 * In:  a validated tg_structure (its positions are the rest shape; not modified), options.
 * Out: tg_simulate_result: per scenario the deformation (peak and final), the slack cables
 *      at the end, and the verdict. Plain numbers: nothing to free.
 *
 * Units: coordinates are normalised (bounding-box diagonal l = 1), gravity is 1 and time is
 * in units of sqrt(l / g) (for a 2 m structure, 0.45 s); every node has mass 1.
 * One step of length dt (Mueller et al., Alg. 1): v += dt a; v *= 1 - damping; q = p + dt v;
 * then `iterations` Gauss-Seidel sweeps over the members (a cable longer than its rest
 * length and a strut shorter than its own are brought to it, both ends moving equally) and
 * the ground (z >= 0, with static friction: a node that touches it keeps its position
 * along it during the step); v = (q - p) / dt; p = q.
 *  - load: a random load (seed), self-equilibrated (no net force, no net torque, so that it
 *    deforms the structure rather than carrying it away), scaled so that the largest nodal
 *    force is `load` times a node's weight, applied for `duration`.
 *  - drop: the structure, turned by a random rotation (seed), falls from `height` l (its
 *    lowest node) under gravity onto the ground and settles for the rest of `duration`.
 * Deformation at a time: the largest distance of a node from the rest shape after the best
 * rigid alignment (Horn, constrain.h), in units of l. The verdict: rigid when the peak
 * deformation is at most `rigid_tol` (default TG_SIM_RIGID, calibrated below), collapsed
 * when the final one exceeds TG_SIM_COLLAPSE.
 * Deterministic: same input, options and seed, same numbers.
 * Status: TG_ERR_INVALID for bad options (non-positive dt, iterations, duration; negative
 * load or height), TG_ERR_INTERRUPTED; the verdict is a field, not a status.
 */
#ifndef TG_SIMULATE_H
#define TG_SIMULATE_H

#include <stdint.h>
#include "structure.h"

#define TG_SIM_DT 0.005       /* time step, units of sqrt(l / g) */
#define TG_SIM_ITERATIONS 200 /* constraint sweeps per step */
#define TG_SIM_DURATION 4.0   /* a drop from 0.5 l lands at t = 1 */
#define TG_SIM_DAMPING 0.01   /* fraction of the velocity lost per step */
#define TG_SIM_LOAD 1.0       /* largest nodal force, in node weights */
#define TG_SIM_HEIGHT 0.5     /* drop height of the lowest node, units of l */
#define TG_SIM_COLLAPSE 0.1   /* final deformation of one that collapsed */
#define TG_SIM_SLACK 1e-3     /* a cable shorter than (1 - this) x rest length is slack */
/* Peak deformation of a structure that "behaves rigidly". Every structure deforms a little
 * under PBD (finite sweeps act as a finite stiffness: the deformation falls slowly as the
 * sweeps grow, about as K^-1/3 on the 3-prism), so the bound is calibrated on the classic
 * super-stable structures at these settings: the prisms of 3 to 10 struts and the
 * icosahedron peak at 0.001-0.019 (the 10-prism's drop), flexible prisms at 0.15-0.4. */
#define TG_SIM_RIGID 0.02

typedef struct tg_simulate_options {
    double dt, duration, damping; /* 0 = the defaults above */
    int iterations;
    double load;      /* < 0 = TG_SIM_LOAD */
    double height;    /* < 0 = TG_SIM_HEIGHT */
    double rigid_tol; /* 0 = TG_SIM_RIGID */
    int scenarios;    /* bit 1 load, bit 2 drop; 0 = both */
    uint64_t seed;
    tg_interrupt_flag *interrupt;
} tg_simulate_options;

void tg_simulate_options_default(tg_simulate_options *o);

typedef enum tg_sim_verdict { TG_SIM_RIGID_OK, TG_SIM_DEFORMS, TG_SIM_COLLAPSES } tg_sim_verdict;
const char *tg_sim_verdict_name(tg_sim_verdict v); /* "rigid", "deforms", "collapses" */

typedef struct tg_sim_scenario {
    int run;              /* this scenario was simulated */
    double peak, final;   /* deformation, units of l */
    double peak_time;     /* when the peak happened */
    int slack_cables;     /* at the end */
    double longest_slack; /* largest relative shortening of a cable at the end */
    tg_sim_verdict verdict;
    int steps;
} tg_sim_scenario;

typedef struct tg_simulate_result {
    tg_sim_scenario load, drop;
    int rigid; /* every scenario run gave rigid */
    double seconds;
} tg_simulate_result;

tg_status tg_simulate(const tg_structure *s, const tg_simulate_options *opt,
                      tg_simulate_result *res, tg_error *err);

/* meta-style JSON text of the result and the options (malloc'd). */
char *tg_simulate_json(const tg_simulate_result *r, const tg_simulate_options *opt);

#endif
