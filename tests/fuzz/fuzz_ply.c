/* fuzz_ply.c: libFuzzer harness for the PLY (ASCII, binary little and big endian; every property type, list faces) reader of mesh.c, format forced; the checks
 * are in mesh_harness.h. */
#include "mesh_harness.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_fuzz_mesh(data, size, TG_MESH_PLY);
    return 0;
}
