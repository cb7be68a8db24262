/* fuzz_off.c: libFuzzer harness for the OFF (with optional header, counts line, polygon faces) reader of mesh.c, format forced; the checks
 * are in mesh_harness.h. */
#include "mesh_harness.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_fuzz_mesh(data, size, TG_MESH_OFF);
    return 0;
}
