/* fuzz_length.c: libFuzzer harness for lengths with units (tg_fab_parse_length and
 * tg_fab_format_length, fabrication/parts.c), the strings of every fab length option.
 * Properties beyond "no crash": a failure always says why; an accepted length is finite;
 * formatting it in each unit and parsing the text back gives the same metres to within
 * a few ulps (fab.h promises the exact double or the closest text within an ulp or two). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fab.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 256)
        return 0; /* an option value; longer inputs only slow the search */
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    double m = NAN;
    tg_error err = {0};
    if (tg_fab_parse_length(text, &m, &err) != TG_OK) {
        if (err.msg[0] == '\0')
            abort();
        free(text);
        return 0;
    }
    if (!isfinite(m))
        abort();
    static const char *units[] = {"mm", "cm", "m", "in", "ft"};
    for (size_t u = 0; u < sizeof units / sizeof units[0]; u++) {
        char buf[64];
        tg_error e2 = {0};
        if (tg_fab_format_length(m, units[u], buf, sizeof buf, &e2) != TG_OK) {
            if (e2.msg[0] == '\0')
                abort();
            continue; /* refused with a reason (e.g. not representable in this unit) */
        }
        double back = NAN;
        if (tg_fab_parse_length(buf, &back, &e2) != TG_OK)
            abort();
        if (m != back && fabs(back - m) > 4 * fabs(nextafter(m, INFINITY) - m) + 1e-320)
            abort();
    }
    free(text);
    return 0;
}
