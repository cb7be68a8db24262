/* tg_json.h: the one wrapper of cJSON (Debian libcjson-dev). Modules that read or write
 * JSON include this header, never <cjson/cJSON.h> directly.
 *
 * tg_json_parse adds what cJSON lacks for users: the line and column of a syntax error.
 * tg_json_fmt_double writes the shortest text that reads back to the same double
 * (tries %.15g, %.16g, then %.17g), so files round-trip bit for bit.
 * Memory: a parsed tree belongs to the caller (cJSON_Delete).
 */
#ifndef TG_JSON_H
#define TG_JSON_H

#include <cjson/cJSON.h>
#include "tg_status.h"

tg_status tg_json_parse(const char *text, size_t len, const char *name, cJSON **out, tg_error *err);

/* buf must hold at least 32 bytes. Non-finite values are written as null. */
void tg_json_fmt_double(char *buf, double v);

/* One point [x, y, z] of finite numbers (element i of the array named `what`, for the
 * messages: "<what>[i] must be [x, y, z]", "<what>[i][c] is not a number (coordinate y)",
 * "<what>[i][c]: non-finite coordinate y (overflows a double)") into p. */
tg_status tg_json_point(const cJSON *e, const char *what, int i, double p[3], tg_error *err);

/* Add v to object o as `name`: a number when finite, null otherwise (NaN: "none", which
 * JSON cannot write as a number). */
void tg_json_add_finite(cJSON *o, const char *name, double v);

/* Print a tree as compact JSON (malloc'd, caller frees) or NULL on allocation failure. */
char *tg_json_print(const cJSON *v);

#endif
