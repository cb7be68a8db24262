/* fuzz_label_template.c: libFuzzer harness for the sticker-sheet template reader
 * (tg_label_template_parse, fabrication/layout.c).
 * Properties beyond "no crash": a failure always says why; an accepted template passes
 * tg_label_template_check again and every label slot lies on the page. */
#include <stdint.h>
#include <stdlib.h>

#include "print.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_label_template t;
    tg_error err = {0};
    if (tg_label_template_parse((const char *)data, size, "fuzz", &t, &err) != TG_OK) {
        if (err.msg[0] == '\0')
            abort(); /* every failure must say why */
        return 0;
    }
    if (t.rows < 1 || t.columns < 1 || tg_label_template_check(&t, &err) != TG_OK)
        abort();
    /* the last slot is the furthest from the top-left corner */
    double x, y;
    tg_label_slot(&t, t.rows * t.columns - 1, &x, &y);
    if (!(x + t.label_w <= t.page_w + 1e-3) || !(y + t.label_h <= t.page_h + 1e-3))
        abort();
    return 0;
}
