/* test_mesh.c: the strict mesh and point-cloud readers, repairs and checks. */
#include "test_util.h"

#include "geom_cgal.h"
#include "mesh.h"
#include "prepare.h"

static void parse_ok(const char *text, size_t len, tg_mesh_format f, tg_mesh *m, tg_mesh_report *r)
{
    tg_error err = {0};
    tg_status st = tg_mesh_parse(m, text, len, f, "t", r, &err);
    if (st != TG_OK) fail_msg("parse failed: %s", err.msg);
}

static void parse_bad(const char *text, size_t len, tg_mesh_format f, const char *frag)
{
    tg_mesh m = {0};
    tg_error err = {0};
    tg_status st = tg_mesh_parse(&m, text, len, f, "bad.x", NULL, &err);
    if (st == TG_OK || !strstr(err.msg, frag))
        fail_msg("expected failure with '%s', got status %d '%s'", frag, st, err.msg);
    assert_null(m.v);
}

#define S(x) x, strlen(x)

static const char *CUBE_OBJ = "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n"
                              "v 1 1 1\nv 0 1 1\nvn 0 0 1\ng box\n"
                              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3/1 4/1 8/1 7/1\n"
                              "f -8//1 -4//1 -1//1 -5//1\n";

static void test_obj(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r;
    parse_ok(S(CUBE_OBJ), TG_MESH_OBJ, &m, &r);
    assert_int_equal(m.n_verts, 8);
    assert_int_equal(m.n_tris, 12); /* quads fan-triangulated */
    assert_int_equal(r.read_faces, 6);
    tg_mesh_report c;
    assert_int_equal(tg_mesh_check(&m, &c, NULL), TG_OK);
    assert_true(tg_mesh_report_closed(&c));
    assert_int_equal(c.misoriented_edges, 0);
    assert_true(fabs(tg_mesh_diagonal(&m) - sqrt(3.0)) < 1e-12);
    tg_mesh_free(&m);
    parse_bad(S("v 0 0 0\nv 1 0 0\nf 1 2 3\n"), TG_MESH_OBJ,
              "bad.x:3: face vertex index 3 out of range");
    parse_bad(S("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"), TG_MESH_OBJ, "fewer than 3");
    parse_bad(S("v 0 0 nan\n"), TG_MESH_OBJ, "non-finite");
    parse_bad(S("v 0 0 1e999\n"), TG_MESH_OBJ, "non-finite");
    parse_bad(S("v 0 0 x\n"), TG_MESH_OBJ, "bad.x:1: not a number");
    parse_bad(S("v 0 0\n"), TG_MESH_OBJ, "missing number");
    parse_bad(S("v 0 0 0\nfoo 1\n"), TG_MESH_OBJ, "bad.x:2: unknown OBJ statement 'foo'");
    parse_bad(S("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), TG_MESH_OBJ, "index 0");
    parse_bad(S("# nothing\n"), TG_MESH_OBJ, "no vertices");
    parse_bad("", 0, TG_MESH_OBJ, "empty");
    parse_bad("v 0 0 0\0\n", 9, TG_MESH_OBJ, "NUL byte");
}

static void test_off_xyz(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r;
    const char *tet = "OFF\n# tetra\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n"
                      "3 1 2 3\n3 0 3 2 255 0 0\n";
    parse_ok(S(tet), TG_MESH_OFF, &m, &r);
    assert_int_equal(m.n_verts, 4);
    assert_int_equal(m.n_tris, 4);
    tg_mesh_report c;
    tg_mesh_check(&m, &c, NULL);
    assert_true(tg_mesh_report_closed(&c));
    assert_int_equal(c.misoriented_edges, 0);
    tg_mesh_free(&m);
    parse_bad(S("OFF\n4 1 0\n0 0 0\n1 0 0\n"), TG_MESH_OFF, "truncated");
    parse_bad(S("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 9\n"), TG_MESH_OFF,
              "face 0: vertex index 9 out of range");
    parse_bad(S("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n2 0 1\n"), TG_MESH_OFF,
              "face 0 has 2 vertices");
    parse_bad(S("OFF\n40000000 1 0\n0 0 0\n"), TG_MESH_OFF, "larger than the file can hold");
    parse_bad(S("OFF\n-1 0 0\n"), TG_MESH_OFF, "negative");
    parse_bad(S("PLY\n"), TG_MESH_OFF, "not an OFF file");
    /* Geomview's header variants (CGAL's data has COFF files): the colours and normals after
     * a vertex's x y z are skipped, the coordinates are the first three numbers. */
    parse_ok(S("COFF\n3 1 0\n0 0 0 255 0 0 255\n2 0 0 0 255 0 255\n0 3 0 0 0 255 255\n"
               "3 0 1 2\n"),
             TG_MESH_OFF, &m, &r);
    assert_int_equal(m.n_verts, 3);
    assert_int_equal(m.n_tris, 1);
    assert_true(m.v[3] == 2.0 && m.v[4] == 0.0 && m.v[7] == 3.0);
    tg_mesh_free(&m);
    parse_ok(S("STCNOFF 3 1 0\n0 0 0 1 1 1 1 0 0 1 0.5 0.5\n1 0 0 1 1 1 1 0 0 1 0 0\n"
               "0 1 0 1 1 1 1 0 0 1 0 1\n3 0 1 2\n"),
             TG_MESH_OFF, &m, &r);
    assert_int_equal(m.n_verts, 3);
    assert_true(m.v[3] == 1.0 && m.v[5] == 0.0 && m.v[7] == 1.0);
    tg_mesh_free(&m);
    parse_bad(S("4OFF\n1 0 0\n0 0 0 1\n"), TG_MESH_OFF, "4OFF files");
    parse_bad(S("nOFF\n3\n1 0 0\n0 0 0\n"), TG_MESH_OFF, "nOFF files");
    parse_bad(S("OFF BINARY\n"), TG_MESH_OFF, "binary OFF");
    parse_bad(S("XOFF\n3 1 0\n"), TG_MESH_OFF, "unknown header keyword 'XOFF'");
    parse_bad(S("CCOFF\n3 1 0\n"), TG_MESH_OFF, "unknown header keyword");
    parse_ok(S("# cloud\n0 0 0\n1 0 0 0 0 1\n\n0 1 0\n"), TG_MESH_XYZ, &m, &r);
    assert_int_equal(m.n_verts, 3);
    assert_int_equal(m.n_tris, 0);
    tg_mesh_free(&m);
    parse_bad(S("0 0 0\n1 2 3 4\n"), TG_MESH_XYZ, "bad.x:2:");
    parse_bad(S("0 0 0\n1 2 inf\n"), TG_MESH_XYZ, "non-finite");
}

/* Binary writers for the tests (little/big endian). */
static void put32(unsigned char *p, uint32_t u, int big)
{
    for (int k = 0; k < 4; k++)
        p[big ? 3 - k : k] = (unsigned char)(u >> (8 * k));
}

static void putf(unsigned char *p, float f, int big)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    put32(p, u, big);
}

static const float TET[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
static const int TETF[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

static void test_ply(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r;
    const char *asc = "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty float x\n"
                      "property float y\nproperty float z\nproperty uchar red\nelement face 4\n"
                      "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 1\n"
                      "0 1 0 1\n0 0 1 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
    parse_ok(S(asc), TG_MESH_PLY, &m, &r);
    assert_int_equal(m.n_verts, 4);
    assert_int_equal(m.n_tris, 4);
    tg_mesh_free(&m);
    for (int big = 0; big < 2; big++) {
        char head[512];
        int hl = snprintf(head, sizeof head,
                          "ply\nformat %s 1.0\nelement vertex 4\nproperty float x\nproperty float "
                          "y\nproperty float z\nelement face 4\nproperty list uchar int "
                          "vertex_indices\nend_header\n",
                          big ? "binary_big_endian" : "binary_little_endian");
        unsigned char buf[1024];
        memcpy(buf, head, (size_t)hl);
        unsigned char *p = buf + hl;
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++, p += 4)
                putf(p, TET[i][k], big);
        for (int f = 0; f < 4; f++) {
            *p++ = 3;
            for (int k = 0; k < 3; k++, p += 4)
                put32(p, (uint32_t)TETF[f][k], big);
        }
        size_t len = (size_t)(p - buf);
        parse_ok((const char *)buf, len, TG_MESH_PLY, &m, &r);
        assert_int_equal(m.n_verts, 4);
        assert_int_equal(m.n_tris, 4);
        assert_true(m.v[3 * 3 + 2] == 1.0);
        assert_int_equal(m.tri[0], 0);
        assert_int_equal(m.tri[1], 2);
        tg_mesh_free(&m);
        parse_bad((const char *)buf, len - 3, TG_MESH_PLY, "truncated binary PLY");
        /* an index out of range */
        put32(buf + len - 4, 77, big);
        parse_bad((const char *)buf, len, TG_MESH_PLY, "vertex index 77 out of range");
    }
    parse_bad(S("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n"),
              TG_MESH_PLY, "no vertex element with x, y, z");
    parse_bad(S("ply\nformat ascii 1.0\nelement vertex 1\n"), TG_MESH_PLY, "no 'end_header'");
    parse_bad(S("ply\nformat weird 1.0\n"), TG_MESH_PLY, "unknown PLY format");
    parse_bad(S("ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n"), TG_MESH_PLY,
              "element count 99999999999 beyond the limit");
    parse_bad(S("ply\nformat ascii 1.0\nelement vertex 9999999\nproperty float x\nproperty "
                "float y\nproperty float z\nend_header\n0 0 0\n"),
              TG_MESH_PLY, "larger than the file can hold");
}

static void test_stl(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r;
    /* binary: 4 triangles, 12 corners, merged to 4 vertices */
    unsigned char buf[84 + 4 * 50];
    memset(buf, 0, sizeof buf);
    memcpy(buf, "solid but binary", 16); /* binary files may start with "solid" too */
    put32(buf + 80, 4, 0);
    for (int f = 0; f < 4; f++)
        for (int k = 0; k < 3; k++)
            for (int q = 0; q < 3; q++)
                putf(buf + 84 + 50 * f + 12 + 12 * k + 4 * q, TET[TETF[f][k]][q], 0);
    parse_ok((const char *)buf, sizeof buf, TG_MESH_STL, &m, &r);
    assert_int_equal(r.read_verts, 12);
    assert_int_equal(m.n_verts, 4);
    assert_int_equal(r.merged_verts, 8);
    assert_int_equal(m.n_tris, 4);
    tg_mesh_report c;
    tg_mesh_check(&m, &c, NULL);
    assert_true(tg_mesh_report_closed(&c));
    assert_int_equal(c.misoriented_edges, 0);
    tg_mesh_free(&m);
    parse_bad((const char *)buf, sizeof buf - 10, TG_MESH_STL, "truncated binary STL");
    const char *asc =
        "solid t\n facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n"
        "   vertex 1 0 0\n  endloop\n endfacet\n facet normal 0 0 0\n outer loop\n"
        " vertex 0 0 0\n vertex 1 0 0\n vertex 0 0 1\n endloop\n endfacet\n"
        "endsolid t\n";
    parse_ok(S(asc), TG_MESH_STL, &m, &r);
    assert_int_equal(m.n_tris, 2);
    assert_int_equal(m.n_verts, 4);
    tg_mesh_check(&m, &c, NULL);
    assert_true(c.open_edges > 0); /* two triangles: open */
    tg_mesh_free(&m);
    parse_bad(S("solid t\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0\n"),
              TG_MESH_STL, "bad.x:5: missing number");
    parse_bad(S("solid t\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n"), TG_MESH_STL,
              "expected 'vertex'");
    parse_bad(S("solid t\n"), TG_MESH_STL, "no 'endsolid'");
}

/* OFF text t reads with `merged` vertices merged into `verts`, closed, no bow tie. */
static void merged_closed(const char *t, int merged, int verts)
{
    tg_mesh m = {0};
    tg_mesh_report r, c;
    parse_ok(S(t), TG_MESH_OFF, &m, &r);
    assert_int_equal(r.merged_verts, merged);
    assert_int_equal(m.n_verts, verts);
    tg_mesh_check(&m, &c, NULL);
    assert_true(tg_mesh_report_closed(&c));
    assert_int_equal(c.nonmanifold_verts, 0);
    tg_mesh_free(&m);
}

static void test_repairs_and_checks(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r, c;
    /* a duplicate vertex (1e-12 away) and a degenerate face (collinear) */
    const char *t = "OFF\n6 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1e-12 0 0\n0.5 0.5 0\n"
                    "3 0 2 1\n3 4 1 3\n3 1 2 3\n3 0 3 2\n3 1 5 2\n3 0 0 1\n";
    parse_ok(S(t), TG_MESH_OFF, &m, &r);
    assert_int_equal(r.merged_verts, 1);
    assert_int_equal(m.n_verts, 5);
    assert_int_equal(r.dropped_degenerate, 2); /* the collinear one and the repeated index */
    assert_int_equal(r.unreferenced, 1);       /* vertex 5 (0.5 0.5 0) */
    tg_mesh_check(&m, &c, NULL);
    assert_true(tg_mesh_report_closed(&c));
    tg_mesh_free(&m);
    /* open: a tetrahedron without a face */
    parse_ok(S("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n"), TG_MESH_OFF,
             &m, &r);
    tg_mesh_check(&m, &c, NULL);
    assert_int_equal(c.open_edges, 3);
    assert_true(c.example_edge[0] >= 0);
    tg_mesh_free(&m);
    /* non-manifold: three triangles on edge 0-1 */
    parse_ok(S("OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 0\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
             TG_MESH_OFF, &m, &r);
    tg_mesh_check(&m, &c, NULL);
    assert_int_equal(c.nonmanifold_edges, 1);
    assert_int_equal(c.example_edge[0], 0);
    assert_int_equal(c.example_edge[1], 1);
    tg_mesh_free(&m);
    /* misoriented: one face of the tetrahedron flipped */
    parse_ok(S("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"),
             TG_MESH_OFF, &m, &r);
    tg_mesh_check(&m, &c, NULL);
    assert_true(tg_mesh_report_closed(&c));
    assert_int_equal(c.misoriented_edges, 3);
    tg_mesh_free(&m);
    /* two closed tetrahedra whose corners 3 and 4 coincide (1e-12 apart): each closed as
     * given, so nothing merges (merged, they met at a bow-tie vertex, as CGAL's
     * diplodocus.off did, which the repair then split and left open) */
    t = "OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1e-12 0 1\n1 0 2\n0 1 2\n0 0 3\n"
        "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 4 6 5\n3 4 5 7\n3 5 6 7\n3 4 7 6\n";
    merged_closed(t, 0, 8);
    /* the same with the second tetrahedron's face 4 6 5 given by separate corners 8-10 (a
     * crack): each merges with its twin (4, 6, 5: on the crack's open edges), never with
     * corner 3 of the closed first tetrahedron; the result is closed again */
    t = "OFF\n11 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1e-12 0 1\n1 0 2\n0 1 2\n0 0 3\n"
        "0 0 1\n0 1 2\n1 0 2\n"
        "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 8 9 10\n3 4 5 7\n3 5 6 7\n3 4 7 6\n";
    merged_closed(t, 3, 8);
}

/* Fuzz findings (tests/fuzz/crashes/xyz/, crashes/off/): merge cells were indexed by
 * floor(v / cell), which overflows long long (undefined) for a small cloud far from the
 * origin; coordinates whose bounding box overflows a double are refused by name. */
static void test_far_and_huge_coordinates(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r;
    /* three points 1e300 from the origin, 201 apart: nothing to merge */
    parse_ok(S("0 1e300 201\n0 1e300 0\n1 1e300 100\n"), TG_MESH_XYZ, &m, &r);
    assert_int_equal(m.n_verts, 3);
    assert_int_equal(r.merged_verts, 0);
    tg_mesh_free(&m);
    /* and two of them 1e-12 apart (well under 1e-7 of the diagonal) still merge */
    parse_ok(S("5e299 0 0\n5e299 1e-12 0\n5e299 0 10\n"), TG_MESH_XYZ, &m, &r);
    assert_int_equal(m.n_verts, 2);
    assert_int_equal(r.merged_verts, 1);
    tg_mesh_free(&m);
    parse_bad(S("OFF\n3 1 0\n-1e308 0 0\n1e308 0 0\n0 1 0\n3 0 1 2\n"), TG_MESH_OFF,
              "bad.x: coordinates too far apart");
}

static void test_read_files(void **state)
{
    (void)state;
    tg_mesh m = {0};
    tg_mesh_report r;
    tg_error err = {0};
    assert_int_equal(tg_mesh_read(&m, "examples/torus.off", TG_MESH_AUTO, &r, &err), TG_OK);
    assert_int_equal(m.n_verts, 32);
    tg_mesh_free(&m);
    assert_int_equal(tg_mesh_read(&m, "examples/arch.obj", TG_MESH_AUTO, &r, &err), TG_OK);
    assert_int_equal(m.n_verts, 32);
    tg_mesh_free(&m);
    assert_int_equal(tg_mesh_read(&m, "/nonexistent/x.off", TG_MESH_AUTO, &r, &err), TG_ERR_IO);
    assert_int_equal(tg_mesh_read(&m, "examples/x.unknown", TG_MESH_AUTO, &r, &err),
                     TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "unknown mesh format"));
    assert_int_equal(tg_mesh_format_from_path("A.STL"), TG_MESH_STL);
    assert_int_equal(tg_mesh_format_from_path("cloud.pwn"), TG_MESH_XYZ); /* CGAL's */
}

static const char *BOWTIE = "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                            "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 5 6\n3 0 6 4\n"
                            "3 4 6 5\n";
/* the unit cube, outward, two triangles per face; the top face (z = 1) is the 3rd and 4th */
static const char *CUBE_OFF = "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n"
                              "0 1 1\n3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                              "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";

static double signed_volume(const double *v, const int *t, int nt)
{
    double vol = 0;
    for (int k = 0; k < nt; k++) {
        const double *a = v + 3 * t[3 * k], *b = v + 3 * t[3 * k + 1], *c = v + 3 * t[3 * k + 2];
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) /
               6.0;
    }
    return vol;
}

/* repair text with allow_new, expecting TG_OK; the result must be closed, manifold,
 * consistently and outward oriented, with the input's vertices unchanged in place. */
static void repaired(const char *text, int allow_new, tg_mesh *out, tg_geom_repair_report *rr)
{
    tg_mesh m = {0};
    tg_mesh_report r;
    parse_ok(text, strlen(text), TG_MESH_OFF, &m, &r);
    tg_error err = {0};
    memset(out, 0, sizeof *out);
    if (tg_geom_repair(m.v, m.n_verts, m.tri, m.n_tris, allow_new, &out->v, &out->n_verts,
                       &out->tri, &out->n_tris, rr, &err))
        fail_msg("repair failed: %s", err.msg);
    assert_true(out->n_verts >= m.n_verts);
    for (int k = 0; k < 3 * m.n_verts; k++)
        assert_true(out->v[k] == m.v[k]);
    tg_mesh_report c;
    assert_int_equal(tg_mesh_check(out, &c, NULL), TG_OK);
    assert_int_equal(c.open_edges, 0);
    assert_int_equal(c.nonmanifold_edges, 0);
    assert_int_equal(c.misoriented_edges, 0);
    assert_int_equal(c.nonmanifold_verts, 0);
    assert_int_equal(rr->open_edges_after, 0);
    assert_true(signed_volume(out->v, out->tri, out->n_tris) > 0);
    tg_mesh_free(&m);
}

/* Non-manifold vertices (tg_mesh_check) and the repair of meshes that do not bound a solid
 * (tg_geom_repair): holes, misoriented and inward triangles, duplicates, bow ties. */
static void test_nonmanifold_and_repair(void **state)
{
    (void)state;
    tg_mesh m = {0}, out;
    tg_mesh_report r, c;
    tg_geom_repair_report rr;
    /* a bow tie: every edge is in two triangles, but vertex 0 joins two separate fans */
    parse_ok(S(BOWTIE), TG_MESH_OFF, &m, &r);
    assert_int_equal(tg_mesh_check(&m, &c, NULL), TG_OK);
    assert_int_equal(c.open_edges + c.nonmanifold_edges + c.misoriented_edges, 0);
    assert_int_equal(c.nonmanifold_verts, 1);
    /* the vertices are the seeds: a split would make two coincident ones */
    tg_error err = {0};
    double *ov = NULL;
    int *ot = NULL, onv = -1, ont = -1;
    assert_int_equal(
        tg_geom_repair(m.v, m.n_verts, m.tri, m.n_tris, 0, &ov, &onv, &ot, &ont, &rr, &err),
        TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "non-manifold at 1 vertices"));
    assert_null(ov);
    assert_null(ot);
    tg_mesh_free(&m);
    repaired(BOWTIE, 1, &out, &rr);
    assert_int_equal(rr.split_vertices, 1);
    assert_int_equal(out.n_verts, 8);
    assert_true(out.v[21] == 0 && out.v[22] == 0 && out.v[23] == 0); /* a copy of vertex 0 */
    tg_mesh_free(&out);
    /* a clean cube is left as it is */
    parse_ok(S(CUBE_OFF), TG_MESH_OFF, &m, &r);
    assert_int_equal(tg_mesh_check(&m, &c, NULL), TG_OK);
    assert_int_equal(c.nonmanifold_verts, 0);
    tg_mesh_free(&m);
    repaired(CUBE_OFF, 0, &out, &rr);
    assert_int_equal(rr.holes_filled + rr.reoriented_faces + rr.split_vertices + rr.duplicate_faces,
                     0);
    assert_int_equal(out.n_tris, 12);
    tg_mesh_free(&out);
    /* the cube without its top: one hole of 4 edges closed by 2 triangles, no new vertex */
    char buf[512];
    const char *top = strstr(CUBE_OFF, "3 4 5 6\n");
    snprintf(buf, sizeof buf, "OFF\n8 10 0%.*s%s", (int)(top - strstr(CUBE_OFF, "\n0 0 0")),
             strstr(CUBE_OFF, "\n0 0 0"), top + strlen("3 4 5 6\n3 4 6 7\n"));
    repaired(buf, 0, &out, &rr);
    assert_int_equal(rr.holes_filled, 1);
    assert_int_equal(rr.hole_edges, 4);
    assert_int_equal(rr.hole_faces, 2);
    assert_int_equal(rr.holes_unfilled, 0);
    assert_int_equal(out.n_verts, 8);
    assert_int_equal(out.n_tris, 12);
    assert_float_equal(signed_volume(out.v, out.tri, out.n_tris), 1.0, 1e-12);
    tg_mesh_free(&out);
    /* one triangle turned round, then all four (inward): turned back outward */
    repaired("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n", 0,
             &out, &rr);
    assert_int_equal(rr.reoriented_faces, 1);
    tg_mesh_free(&out);
    repaired("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n", 0,
             &out, &rr);
    assert_int_equal(rr.reoriented_faces, 4);
    assert_float_equal(signed_volume(out.v, out.tri, out.n_tris), 1.0 / 6, 1e-12);
    tg_mesh_free(&out);
    /* a triangle given twice (the second time turned round): kept once */
    repaired("OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"
             "3 0 1 2\n",
             0, &out, &rr);
    assert_int_equal(rr.duplicate_faces, 1);
    assert_int_equal(out.n_tris, 4);
    tg_mesh_free(&out);
    /* a flat sheet (two triangles) closes over its boundary into no volume: refused by name
     * (CGAL's orient_to_bound_a_volume asserted on CGAL's plane.off) */
    const char *sheet = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
    parse_ok(S(sheet), TG_MESH_OFF, &m, &r);
    ov = NULL;
    ot = NULL;
    assert_int_equal(
        tg_geom_repair(m.v, m.n_verts, m.tri, m.n_tris, 1, &ov, &onv, &ot, &ont, &rr, &err),
        TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "encloses no volume"));
    assert_null(ov);
    tg_mesh_free(&m);
    /* a closed tetrahedron and a stray triangle beside it (CGAL's
     * tetra_intersected_by_triangle.off): the whole encloses a volume, the triangle's part
     * none; refused by part, not by a CGAL assertion */
    const char *stray = "OFF\n7 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.2 0.2 0.1\n0.1 0.1 0.1\n"
                        "0.1 0.1 0.3\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 4 5 6\n";
    parse_ok(S(stray), TG_MESH_OFF, &m, &r);
    assert_int_equal(
        tg_geom_repair(m.v, m.n_verts, m.tri, m.n_tris, 1, &ov, &onv, &ot, &ont, &rr, &err),
        TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "one of the mesh's 2 connected parts"));
    assert_non_null(strstr(err.msg, "at vertex 4"));
    assert_null(ov);
    tg_mesh_free(&m);
}

/* A closed latitude-longitude sphere: 2 poles and (lat - 1) rings of lon vertices. */
static void uv_sphere(int lat, int lon, tg_mesh *m)
{
    m->n_verts = 2 + (lat - 1) * lon;
    m->n_tris = 2 * lon * (lat - 1);
    m->v = malloc(sizeof(double) * 3 * (size_t)m->n_verts);
    m->tri = malloc(sizeof(int) * 3 * (size_t)m->n_tris);
    assert_non_null(m->v);
    assert_non_null(m->tri);
    double pi = acos(-1.0);
    m->v[0] = 0, m->v[1] = 0, m->v[2] = 1;
    m->v[3] = 0, m->v[4] = 0, m->v[5] = -1;
    for (int i = 1; i < lat; i++)
        for (int j = 0; j < lon; j++) {
            double th = pi * i / lat, ph = 2 * pi * j / lon;
            double *p = m->v + 3 * (2 + (i - 1) * lon + j);
            p[0] = sin(th) * cos(ph), p[1] = sin(th) * sin(ph), p[2] = cos(th);
        }
    int t = 0;
#define RING(i, j) (2 + ((i)-1) * lon + ((j) % lon))
    for (int j = 0; j < lon; j++) {
        int *a = m->tri + 3 * t++;
        a[0] = 0, a[1] = RING(1, j), a[2] = RING(1, j + 1);
        int *b = m->tri + 3 * t++;
        b[0] = 1, b[1] = RING(lat - 1, j + 1), b[2] = RING(lat - 1, j);
    }
    for (int i = 1; i < lat - 1; i++)
        for (int j = 0; j < lon; j++) {
            int *a = m->tri + 3 * t++;
            a[0] = RING(i, j), a[1] = RING(i + 1, j), a[2] = RING(i + 1, j + 1);
            int *b = m->tri + 3 * t++;
            b[0] = RING(i, j), b[1] = RING(i + 1, j + 1), b[2] = RING(i, j + 1);
        }
#undef RING
    assert_int_equal(t, m->n_tris);
}

static void test_prepare(void **state)
{
    (void)state;
    tg_error err = {0};
    tg_mesh m = {0}, out = {0};
    tg_mesh_report r, c;
    tg_prepare_report pr;
    /* the automatic seed count: every vertex up to the paper's largest input, then 30 */
    assert_int_equal(tg_prepare_auto_seeds(TG_PREPARE_AUTO_ABOVE), 0);
    assert_int_equal(tg_prepare_auto_seeds(24), 0);
    assert_int_equal(tg_prepare_auto_seeds(TG_PREPARE_AUTO_ABOVE + 1), TG_PREPARE_AUTO_SEEDS);
    assert_int_equal(tg_prepare_auto_seeds(26002), 30);
    /* a clean cube, no seed target: an identical copy, nothing done */
    parse_ok(S(CUBE_OFF), TG_MESH_OFF, &m, &r);
    tg_prepare_options none = {0};
    assert_int_equal(tg_mesh_prepare(&m, &none, &out, &pr, &err), TG_OK);
    assert_int_equal(pr.repaired + pr.decimated_from, 0);
    assert_int_equal(out.n_verts, m.n_verts);
    assert_int_equal(out.n_tris, m.n_tris);
    assert_memory_equal(out.v, m.v, sizeof(double) * 3 * (size_t)m.n_verts);
    assert_memory_equal(out.tri, m.tri, sizeof(int) * 3 * (size_t)m.n_tris);
    assert_true(out.v != m.v);
    tg_mesh_free(&out);
    tg_mesh_free(&m);
    /* the cube without its top: repaired (one hole, 2 triangles), the input untouched */
    char buf[512];
    const char *top = strstr(CUBE_OFF, "3 4 5 6\n");
    snprintf(buf, sizeof buf, "OFF\n8 10 0%.*s%s", (int)(top - strstr(CUBE_OFF, "\n0 0 0")),
             strstr(CUBE_OFF, "\n0 0 0"), top + strlen("3 4 5 6\n3 4 6 7\n"));
    parse_ok(S(buf), TG_MESH_OFF, &m, &r);
    assert_int_equal(tg_mesh_prepare(&m, &none, &out, &pr, &err), TG_OK);
    assert_int_equal(pr.repaired, 1);
    assert_int_equal(pr.check.open_edges, 4);
    assert_int_equal(pr.repair.holes_filled, 1);
    assert_int_equal(pr.repair.hole_faces, 2);
    assert_int_equal(m.n_tris, 10);
    assert_int_equal(out.n_tris, 12);
    assert_int_equal(tg_mesh_check(&out, &c, NULL), TG_OK);
    assert_true(tg_mesh_report_closed(&c));
    tg_mesh_free(&out);
    /* repair off and a seed target: decimation refuses the open mesh, by name */
    tg_prepare_options off = {1, 6, 1, 0};
    assert_int_equal(tg_mesh_prepare(&m, &off, &out, &pr, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "needs a closed"));
    assert_non_null(strstr(err.msg, "4 open"));
    assert_non_null(strstr(err.msg, "repair is off"));
    assert_null(out.v);
    tg_mesh_free(&m);
    /* a bow tie: the repair splits vertex 0, which only decimation may do (the vertices are
     * the seeds otherwise): refused without a seed target, done with repair_only and one */
    parse_ok(S(BOWTIE), TG_MESH_OFF, &m, &r);
    assert_int_equal(tg_mesh_prepare(&m, &none, &out, &pr, &err), TG_ERR_INVALID);
    tg_prepare_options later = {0, 4, 1, 1};
    assert_int_equal(tg_mesh_prepare(&m, &later, &out, &pr, &err), TG_OK);
    assert_int_equal(pr.repair.split_vertices, 1);
    assert_int_equal(pr.decimated_from, 0);
    assert_int_equal(out.n_verts, m.n_verts + 1);
    tg_mesh_free(&out);
    tg_mesh_free(&m);
    /* decimation of an 86-vertex sphere to an odd target: even_count makes the count even
     * (every seed is in one strut), the mesh stays closed */
    uv_sphere(8, 12, &m);
    assert_int_equal(m.n_verts, 86);
    for (int target = 41; target <= 45; target += 2) {
        tg_prepare_options dec = {0, target, 1, 0};
        assert_int_equal(tg_mesh_prepare(&m, &dec, &out, &pr, &err), TG_OK);
        assert_int_equal(pr.decimated_from, 86);
        assert_int_equal(pr.repaired, 0);
        assert_int_equal(pr.decimation_short + pr.genus, 0); /* reached: nothing said */
        assert_int_equal(pr.decimated_to, out.n_verts);
        assert_int_equal(out.n_verts % 2, 0);
        assert_true(out.n_verts >= target - 6 && out.n_verts <= target + 3);
        assert_int_equal(tg_mesh_check(&out, &c, NULL), TG_OK);
        assert_true(tg_mesh_report_closed(&c) && !c.misoriented_edges && !c.nonmanifold_verts);
        tg_mesh_free(&out);
    }
    /* a target at or above the vertex count: no decimation */
    tg_prepare_options big = {0, 86, 1, 0};
    assert_int_equal(tg_mesh_prepare(&m, &big, &out, &pr, &err), TG_OK);
    assert_int_equal(pr.decimated_from, 0);
    assert_int_equal(out.n_verts, 86);
    tg_mesh_free(&out);
    tg_mesh_free(&m);
    /* a plate with 4 x 4 holes (tools/gen_examples.py holed-plate 4, genus 16 by
     * construction): edge collapse keeps a few vertices per hole, far above 10; the genus
     * of what is left is the plate's */
    tg_mesh_report rr;
    if (tg_mesh_read(&m, "tests/data/holed_plate4.off", TG_MESH_AUTO, &rr, &err))
        fail_msg("%s", err.msg);
    assert_int_equal(m.n_verts, 200);
    tg_prepare_options ten = {0, 10, 1, 0};
    assert_int_equal(tg_mesh_prepare(&m, &ten, &out, &pr, &err), TG_OK);
    assert_int_equal(pr.decimated_from, 200);
    assert_int_equal(pr.decimation_short, 1);
    assert_int_equal(pr.genus, 16);
    assert_true(out.n_verts > TG_PREPARE_SHORT * 10 + 3);
    tg_mesh_free(&out);
    tg_mesh_free(&m);
}

/* Farthest-point thinning of a cloud (prepare.h): on a line of points 0, 1, ..., 10 the
 * sample is the two ends, then the middle, then the quarter points (hand-computed: each
 * next point is the one farthest from those taken, ties to the lower index). */
static void test_cloud_subsample(void **state)
{
    (void)state;
    double v[33];
    for (int i = 0; i <= 10; i++)
        v[3 * i] = i, v[3 * i + 1] = 0, v[3 * i + 2] = 0;
    tg_mesh in = {11, v, 0, NULL}, out = {0};
    tg_error err = {0};
    int from = -1;
    /* 5 asks for an odd count: 4 are taken: the end farthest from the centroid 5 (0, the
     * lower of 0 and 10), then 10, then 5 (distance 5 from both), then 2 (distance 2 from
     * 0 and 3 from 5, as 3, 7 and 8 are: the lowest index) */
    assert_int_equal(tg_cloud_subsample(&in, 5, &out, &from, &err), TG_OK);
    assert_int_equal(from, 11);
    assert_int_equal(out.n_verts, 4);
    double want[4] = {0, 2, 5, 10}; /* input order kept */
    for (int k = 0; k < 4; k++) {
        assert_true(out.v[3 * k] == want[k]);
        assert_true(out.v[3 * k + 1] == 0 && out.v[3 * k + 2] == 0);
    }
    tg_mesh_free(&out);
    /* no thinning asked or needed: a copy */
    assert_int_equal(tg_cloud_subsample(&in, 0, &out, &from, &err), TG_OK);
    assert_int_equal(from, 0);
    assert_int_equal(out.n_verts, 11);
    assert_memory_equal(out.v, v, sizeof v);
    tg_mesh_free(&out);
    assert_int_equal(tg_cloud_subsample(&in, 11, &out, &from, &err), TG_OK);
    assert_int_equal(out.n_verts, 11);
    tg_mesh_free(&out);
    assert_int_equal(tg_cloud_subsample(&in, 1, &out, &from, &err), TG_ERR_INVALID);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_obj),
        cmocka_unit_test(test_off_xyz),
        cmocka_unit_test(test_ply),
        cmocka_unit_test(test_stl),
        cmocka_unit_test(test_repairs_and_checks),
        cmocka_unit_test(test_read_files),
        cmocka_unit_test(test_far_and_huge_coordinates),
        cmocka_unit_test(test_nonmanifold_and_repair),
        cmocka_unit_test(test_prepare),
        cmocka_unit_test(test_cloud_subsample),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
