/* mesh_harness.h: the body shared by the mesh-reader harnesses (fuzz_obj.c, fuzz_off.c,
 * fuzz_ply.c, fuzz_stl.c, fuzz_xyz.c), each of which forces one format on tg_mesh_parse.
 * Properties checked beyond "no crash": a failure carries a message; what parses has
 * consistent counts, finite coordinates, triangle indices in range with three distinct
 * corners, an edge check (tg_mesh_check) whose counts and example edge are in range, and
 * survives an OFF write/read round trip bit for bit (merging and the degenerate-face drop
 * are idempotent, so the second read must repair nothing). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"

static void tg_fuzz_mesh(const uint8_t *data, size_t size, tg_mesh_format fmt)
{
    tg_mesh m = {0}, again = {0};
    tg_mesh_report rep, rep2;
    tg_error err = {0};
    if (tg_mesh_parse(&m, (const char *)data, size, fmt, "fuzz", &rep, &err) != TG_OK) {
        if (err.msg[0] == '\0')
            abort(); /* every failure must say why */
        tg_mesh_free(&m);
        return;
    }
    if (m.n_verts < 1 || m.n_tris < 0 || m.n_verts > rep.read_verts || rep.merged_verts < 0 ||
        rep.dropped_degenerate < 0 || rep.unreferenced < 0 || rep.unreferenced > m.n_verts ||
        m.n_verts + rep.merged_verts != rep.read_verts)
        abort();
    for (int i = 0; i < 3 * m.n_verts; i++)
        if (!isfinite(m.v[i]))
            abort();
    for (int t = 0; t < m.n_tris; t++) {
        const int *q = m.tri + 3 * t;
        for (int k = 0; k < 3; k++)
            if (q[k] < 0 || q[k] >= m.n_verts)
                abort();
        if (q[0] == q[1] || q[1] == q[2] || q[0] == q[2])
            abort();
    }
    if (tg_mesh_check(&m, &rep, &err) != TG_OK)
        abort();
    long edges = 3L * m.n_tris;
    if (rep.open_edges < 0 || rep.nonmanifold_edges < 0 || rep.misoriented_edges < 0 ||
        rep.open_edges + rep.nonmanifold_edges + rep.misoriented_edges > edges)
        abort();
    int bad_edges = rep.open_edges + rep.nonmanifold_edges + rep.misoriented_edges;
    if ((bad_edges > 0) != (rep.example_edge[0] >= 0) || rep.example_edge[0] >= m.n_verts ||
        rep.example_edge[1] >= m.n_verts || rep.example_edge[0] > rep.example_edge[1])
        abort();
    if (!(tg_mesh_diagonal(&m) >= 0))
        abort();
    char *text = NULL;
    size_t len = 0;
    if (tg_mesh_to_off(&m, &text, &len, &err) != TG_OK)
        abort();
    if (tg_mesh_parse(&again, text, len, TG_MESH_OFF, "again", &rep2, &err) != TG_OK)
        abort();
    if (again.n_verts != m.n_verts || again.n_tris != m.n_tris || rep2.merged_verts != 0 ||
        rep2.dropped_degenerate != 0 ||
        memcmp(again.v, m.v, sizeof(double) * 3 * (size_t)m.n_verts) != 0 ||
        (m.n_tris && memcmp(again.tri, m.tri, sizeof(int) * 3 * (size_t)m.n_tris) != 0))
        abort();
    free(text);
    tg_mesh_free(&m);
    tg_mesh_free(&again);
}
