/* test_struts.h: strut distances as the tests measure them, with the segment distance
 * alone (connect.h), never the strut-distance rules of the module under test. */
#ifndef TG_TEST_STRUTS_H
#define TG_TEST_STRUTS_H

#include <math.h>
#include "connect.h"
#include "structure.h"

/* The smallest distance between two struts without a common node (INFINITY: no pair). */
static inline double tu_closest_struts(const tg_structure *s)
{
    double best = INFINITY;
    for (int k = 0; k < s->n_struts; k++)
        for (int l = k + 1; l < s->n_struts; l++) {
            tg_pair a = s->struts[k], b = s->struts[l];
            if (a.a == b.a || a.a == b.b || a.b == b.a || a.b == b.b) continue;
            best = fmin(best, tg_segment_distance(s->nodes + 3 * a.a, s->nodes + 3 * a.b,
                                                  s->nodes + 3 * b.a, s->nodes + 3 * b.b));
        }
    return best;
}

#endif
