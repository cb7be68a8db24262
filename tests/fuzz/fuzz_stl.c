/* fuzz_stl.c: libFuzzer harness for the STL (ASCII and binary, chosen by content as tg_mesh_read does) reader of mesh.c, format forced; the checks
 * are in mesh_harness.h. */
#include "mesh_harness.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_fuzz_mesh(data, size, TG_MESH_STL);
    return 0;
}
