/* test_rigid.h: "first-order rigid" as the tests judge it, independently of the module
 * under test: check's first-order LP (stability.h) for three objective seeds. */
#ifndef TG_TEST_RIGID_H
#define TG_TEST_RIGID_H

#include "test_util.h"
#include "stability.h"

static inline int tu_rigid3(const tg_structure *s, uint64_t first_seed)
{
    for (uint64_t seed = first_seed; seed < first_seed + 3; seed++) {
        tg_stability_options so = {0};
        so.seed = seed;
        so.first_order_only = 1;
        tg_stability r;
        tg_error err = {0};
        assert_int_equal(tg_stability_check(s, &so, &r, &err), TG_OK);
        int ok = r.rigid;
        tg_stability_free(&r);
        if (!ok) return 0;
    }
    return 1;
}

#endif
