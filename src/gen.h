/* gen.h: classic tensegrities and random test structures.
 *
 * Twisted prism (n struts, 2n nodes b_0..b_{n-1}, t_0..t_{n-1}): b_i = (R cos a_i,
 * R sin a_i, 0), t_i = (R cos(a_i + alpha), R sin(a_i + alpha), H) with a_i = 2 pi i / n;
 * struts b_i-t_i; cables b_i-b_{i+1}, t_i-t_{i+1} (rings) and b_i-t_{i-1} (verticals).
 * In this convention the prism carries a self-stress (and is super stable) exactly at
 * alpha = pi/2 + pi/n.
 * Icosahedron (expanded octahedron): 6 struts in three parallel pairs along the axes,
 * 24 cables. Strut length L, distance between parallel struts `gap`; the equilibrium is
 * gap = L/2 (half the strut length equals the distance between parallel struts).
 * Random: points uniform in the unit cube, a random perfect matching as struts and the
 * k nearest neighbours of every point as cables (an over-braced test structure).
 * Bridge (a truss for the variant of Sec. 6.2): two planar Warren side trusses a width w
 * apart, each with panels+1 bottom chord nodes b_i = (i L / panels, y, 0) and panels top
 * chord nodes t_i = ((i + 1/2) L / panels, y, h); struts along both chords, the diagonals
 * b_i-t_i and t_i-b_{i+1}, and a cross strut between the two sides at every chord node.
 * Nodes are shared by up to six struts (not a pure tensegrity) and there are no cables:
 * without bracing in the deck and roof it is a mechanism, whatever the struts carry.
 * Out: a filled tg_structure (caller frees). All draws come from `seed`.
 */
#ifndef TG_GEN_H
#define TG_GEN_H

#include <stdint.h>
#include "structure.h"

tg_status tg_gen_prism(tg_structure *s, int n_struts, double twist_rad, double height,
                       double radius, tg_error *err);
/* Stable twist of the n-strut prism in the convention above. */
double tg_gen_prism_stable_twist(int n_struts);

tg_status tg_gen_icosahedron(tg_structure *s, double strut_length, double gap, tg_error *err);

tg_status tg_gen_bridge(tg_structure *s, int panels, double span, double height, double width,
                        tg_error *err);

tg_status tg_gen_random(tg_structure *s, int n_nodes, int knn, uint64_t seed, tg_error *err);

/* Move every coordinate by a uniform draw in [-eps, eps] * l (l the bbox diagonal). */
void tg_gen_perturb(tg_structure *s, double eps, uint64_t seed);

#endif
