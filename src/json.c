/* json.c: see tg_json.h. */
#include "tg_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

tg_status tg_json_parse(const char *text, size_t len, const char *name, cJSON **out, tg_error *err)
{
    *out = NULL;
    if (len == 0) return tg_error_set(err, TG_ERR_INVALID, "%s: empty file, expected JSON", name);
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    if (!root) {
        size_t off = end ? (size_t)(end - text) : 0;
        if (off > len) off = len;
        int line = 1, col = 1;
        for (size_t i = 0; i < off; i++) {
            if (text[i] == '\n') {
                line++;
                col = 1;
            } else {
                col++;
            }
        }
        return tg_error_set(err, TG_ERR_INVALID, "%s:%d:%d: not valid JSON", name, line, col);
    }
    /* Trailing garbage after the value is an error too. */
    if (end) {
        size_t off = (size_t)(end - text);
        while (off < len && (text[off] == ' ' || text[off] == '\n' || text[off] == '\r' ||
                             text[off] == '\t' || text[off] == '\0'))
            off++;
        if (off < len) {
            cJSON_Delete(root);
            return tg_error_set(err, TG_ERR_INVALID, "%s: trailing data after the JSON value",
                                name);
        }
    }
    *out = root;
    return TG_OK;
}

void tg_json_fmt_double(char *buf, double v)
{
    if (!isfinite(v)) {
        strcpy(buf, "null");
        return;
    }
    if (v == 0.0) {
        strcpy(buf, signbit(v) ? "-0.0" : "0");
        return;
    }
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, 32, "%.*g", prec, v);
        if (strtod(buf, NULL) == v) return;
    }
}

void tg_json_add_finite(cJSON *o, const char *name, double v)
{
    if (isfinite(v))
        cJSON_AddNumberToObject(o, name, v);
    else
        cJSON_AddNullToObject(o, name);
}

char *tg_json_print(const cJSON *v)
{
    return cJSON_PrintUnformatted(v);
}

tg_status tg_json_point(const cJSON *e, const char *what, int i, double p[3], tg_error *err)
{
    if (!cJSON_IsArray(e) || cJSON_GetArraySize(e) != 3)
        return tg_error_set(err, TG_ERR_INVALID, "%s[%d] must be [x, y, z]", what, i);
    for (int c = 0; c < 3; c++) {
        const cJSON *x = cJSON_GetArrayItem(e, c);
        if (!cJSON_IsNumber(x))
            return tg_error_set(err, TG_ERR_INVALID, "%s[%d][%d] is not a number (coordinate %c)",
                                what, i, c, "xyz"[c]);
        if (!isfinite(x->valuedouble))
            return tg_error_set(err, TG_ERR_INVALID,
                                "%s[%d][%d]: non-finite coordinate %c (overflows a double)", what,
                                i, c, "xyz"[c]);
        p[c] = x->valuedouble;
    }
    return TG_OK;
}
