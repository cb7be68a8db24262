/* fuzz_xyz.c: libFuzzer harness for the XYZ point clouds (x y z per line) reader of mesh.c, format forced; the checks
 * are in mesh_harness.h. */
#include "mesh_harness.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tg_fuzz_mesh(data, size, TG_MESH_XYZ);
    return 0;
}
