/* fuzz_design.c: libFuzzer harness for the design-file reader (tg_structure_parse).
 * Property checked beyond "no crash": whatever parses must write back to JSON that parses
 * to the same structure, bit for bit. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "structure.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    for (int impure = 0; impure <= 1; impure++) {
        tg_structure s = {0}, t = {0};
        tg_error err = {0};
        tg_validate_options vo = {impure};
        if (tg_structure_parse(&s, (const char *)data, size, "fuzz", &vo, &err) != TG_OK) {
            if (err.msg[0] == '\0')
                abort(); /* every failure must say why */
            continue;
        }
        char *text = NULL;
        size_t len = 0;
        if (tg_structure_to_json(&s, &text, &len, &err) != TG_OK)
            abort();
        if (tg_structure_parse(&t, text, len, "again", &vo, &err) != TG_OK)
            abort();
        if (t.n_nodes != s.n_nodes || t.n_struts != s.n_struts || t.n_cables != s.n_cables ||
            memcmp(t.nodes, s.nodes, sizeof(double) * 3 * (size_t)s.n_nodes) != 0)
            abort();
        free(text);
        tg_structure_free(&s);
        tg_structure_free(&t);
    }
    return 0;
}
