// geom_cgal.cpp: see geom_cgal.h. The only file that includes CGAL.
#include "geom_cgal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <new>
#include <vector>

// GCC's -Wmaybe-uninitialized fires inside CGAL's own headers (a boost::optional in
// Side_of_triangle_mesh's ray cast) at -O1 with the sanitizers, once the Polygon Mesh
// Processing headers change the inlining: not our code, so silenced for these headers only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#pragma GCC diagnostic pop

#include "tg_tol.h"

namespace
{
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Segment_3 Segment;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_traits<K, Primitive> Traits;
typedef CGAL::AABB_tree<Traits> Tree;
typedef CGAL::Side_of_triangle_mesh<Mesh, K> Side;

tg_status build_mesh(const double *v, int nv, const int *tri, int nt, Mesh &m, tg_error *err)
{
    std::vector<Mesh::Vertex_index> vi;
    vi.reserve((size_t)nv);
    for (int i = 0; i < nv; i++)
        vi.push_back(m.add_vertex(Point(v[3 * i], v[3 * i + 1], v[3 * i + 2])));
    for (int t = 0; t < nt; t++) {
        int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
        if (a < 0 || b < 0 || c < 0 || a >= nv || b >= nv || c >= nv)
            return tg_error_set(err, TG_ERR_INVALID, "mesh: triangle %d: index out of range", t);
        if (m.add_face(vi[(size_t)a], vi[(size_t)b], vi[(size_t)c]) == Mesh::null_face())
            return tg_error_set(err, TG_ERR_INVALID,
                                "mesh: triangle %d (%d %d %d) cannot be added: the mesh is "
                                "non-manifold or inconsistently oriented there",
                                t, a, b, c);
    }
    return TG_OK;
}

// Edge collapse removes one vertex per collapse: stop when the mesh has target vertices.
struct Vertex_count_stop {
    std::size_t target;
    template <class F, class Profile>
    bool operator()(const F &, const Profile &profile, std::size_t, std::size_t) const
    {
        return profile.surface_mesh().number_of_vertices() <= target;
    }
};

// The mesh as flat arrays (malloc'd, the caller's): vertex i at V[3i..3i+2], triangle k's
// vertices at T[3k..3k+2]. The mesh has no removed elements (collect_garbage first).
tg_status mesh_arrays(const Mesh &m, const char *what, double **ov, int *onv, int **otri, int *ont,
                      tg_error *err)
{
    size_t nvo = m.number_of_vertices(), nto = m.number_of_faces();
    double *V = static_cast<double *>(std::malloc(sizeof(double) * 3 * (nvo ? nvo : 1)));
    int *T = static_cast<int *>(std::malloc(sizeof(int) * 3 * (nto ? nto : 1)));
    if (!V || !T) {
        std::free(V);
        std::free(T);
        return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", what);
    }
    for (Mesh::Vertex_index x : m.vertices()) {
        const Point &p = m.point(x);
        size_t i = (size_t)x;
        V[3 * i] = p.x();
        V[3 * i + 1] = p.y();
        V[3 * i + 2] = p.z();
    }
    size_t k = 0;
    for (Mesh::Face_index f : m.faces()) {
        int j = 0;
        for (Mesh::Vertex_index x : vertices_around_face(m.halfedge(f), m))
            if (j < 3) T[3 * k + j++] = (int)(size_t)x;
        k++;
    }
    *ov = V;
    *otri = T;
    *onv = (int)nvo;
    *ont = (int)k;
    return TG_OK;
}

template <class F> tg_status guarded(const char *what, tg_error *err, F f)
{
    try {
        return f();
    } catch (const std::bad_alloc &) {
        return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", what);
    } catch (const std::exception &e) {
        return tg_error_set(err, TG_ERR_SOLVER, "%s: CGAL failed: %s", what, e.what());
    } catch (...) {
        return tg_error_set(err, TG_ERR_SOLVER, "%s: CGAL failed (unknown exception)", what);
    }
}
} // namespace

struct tg_geom_tree {
    Mesh mesh;
    double diag = 0;     // bounding-box diagonal of the mesh
    bool closed = false; // a closed surface: "inside" means something
    Tree *tree = nullptr;
    Side *side = nullptr;
    ~tg_geom_tree()
    {
        delete side;
        delete tree;
    }
};

extern "C" tg_status tg_geom_tree_new(const double *v, int nv, const int *tri, int nt,
                                      tg_geom_tree **out, tg_error *err)
{
    *out = nullptr;
    return guarded("AABB tree", err, [&]() -> tg_status {
        if (nt <= 0)
            return tg_error_set(err, TG_ERR_INVALID, "AABB tree: the mesh has no triangles");
        tg_geom_tree *t = new tg_geom_tree();
        tg_status st = build_mesh(v, nv, tri, nt, t->mesh, err);
        if (st) {
            delete t;
            return st;
        }
        t->tree = new Tree(faces(t->mesh).first, faces(t->mesh).second, t->mesh);
        t->tree->accelerate_distance_queries();
        CGAL::Bbox_3 bb = t->tree->bbox();
        t->diag = std::sqrt((bb.xmax() - bb.xmin()) * (bb.xmax() - bb.xmin()) +
                            (bb.ymax() - bb.ymin()) * (bb.ymax() - bb.ymin()) +
                            (bb.zmax() - bb.zmin()) * (bb.zmax() - bb.zmin()));
        t->closed = CGAL::is_closed(t->mesh);
        if (t->closed) t->side = new Side(t->mesh);
        *out = t;
        return TG_OK;
    });
}

extern "C" void tg_geom_tree_free(tg_geom_tree *t)
{
    delete t;
}

extern "C" tg_status tg_geom_point_side(const tg_geom_tree *t, const double p[3], int *side,
                                        tg_error *err)
{
    return guarded("point side", err, [&]() -> tg_status {
        if (!t->side)
            return tg_error_set(err, TG_ERR_INVALID, "point side: the mesh is not closed");
        CGAL::Bounded_side s = (*t->side)(Point(p[0], p[1], p[2]));
        *side = s == CGAL::ON_BOUNDED_SIDE ? 1 : s == CGAL::ON_BOUNDARY ? 0 : -1;
        return TG_OK;
    });
}

extern "C" tg_status tg_geom_distance(const tg_geom_tree *t, const double p[3], double *d,
                                      tg_error *err)
{
    return guarded("distance", err, [&]() -> tg_status {
        *d = std::sqrt(t->tree->squared_distance(Point(p[0], p[1], p[2])));
        return TG_OK;
    });
}

extern "C" tg_status tg_geom_closest_point(const tg_geom_tree *t, const double p[3], double q[3],
                                           tg_error *err)
{
    return guarded("closest point", err, [&]() -> tg_status {
        Point c = t->tree->closest_point(Point(p[0], p[1], p[2]));
        q[0] = c.x();
        q[1] = c.y();
        q[2] = c.z();
        return TG_OK;
    });
}

extern "C" double tg_geom_tree_diagonal(const tg_geom_tree *t)
{
    return t->diag;
}

// The parameters t in [0, 1] (sorted, with 0 and 1) where segment ab meets the surface: the
// pieces between them lie wholly inside or outside the solid.
static std::vector<double> surface_params(const tg_geom_tree *t, const Point &a, const Point &b)
{
    K::Vector_3 d = b - a;
    double dd = d.squared_length();
    std::vector<double> ts{0.0, 1.0};
    typedef Tree::Intersection_and_primitive_id<Segment>::Type Hit;
    std::vector<Hit> found;
    t->tree->all_intersections(Segment(a, b), std::back_inserter(found));
    for (const Hit &h : found) {
        if (const Point *x = boost::get<Point>(&h.first)) {
            ts.push_back(((*x - a) * d) / dd);
        } else if (const Segment *y = boost::get<Segment>(&h.first)) {
            ts.push_back(((y->source() - a) * d) / dd);
            ts.push_back(((y->target() - a) * d) / dd);
        }
    }
    for (double &x : ts)
        x = std::min(1.0, std::max(0.0, x));
    std::sort(ts.begin(), ts.end());
    return ts;
}

extern "C" tg_status tg_geom_segment_hits(const tg_geom_tree *t, const double p[3],
                                          const double q[3], int *hits, tg_error *err)
{
    return guarded("segment test", err, [&]() -> tg_status {
        Point a(p[0], p[1], p[2]), b(q[0], q[1], q[2]);
        *hits = 0;
        if (a == b) return TG_OK;
        if (!t->tree->do_intersect(Segment(a, b))) return TG_OK;
        K::Vector_3 d = b - a;
        std::vector<double> ts = surface_params(t, a, b);
        if (!t->closed) {
            // no solid to be inside of: any contact away from the end points is a hit
            for (double x : ts)
                if (x > TG_TOL_SEGMENT_END && x < 1.0 - TG_TOL_SEGMENT_END) *hits = 1;
            return TG_OK;
        }
        // a closed obstacle: a hit is a piece of the segment inside the solid (beyond
        // rounding); touching the surface, at an end point (a seed on the obstacle) or
        // along a face, is not
        for (size_t k = 0; k + 1 < ts.size() && !*hits; k++) {
            if (ts[k + 1] - ts[k] < TG_TOL_SEGMENT_END) continue;
            Point mid = a + (0.5 * (ts[k] + ts[k + 1])) * d;
            if ((*t->side)(mid) == CGAL::ON_BOUNDED_SIDE &&
                std::sqrt(t->tree->squared_distance(mid)) > TG_TOL_SURFACE * t->diag)
                *hits = 1;
        }
        return TG_OK;
    });
}

extern "C" tg_status tg_geom_segment_deepest(const tg_geom_tree *t, const double p[3],
                                             const double q[3], int samples, double *depth,
                                             double *u, tg_error *err)
{
    return guarded("segment depth", err, [&]() -> tg_status {
        if (!t->side)
            return tg_error_set(err, TG_ERR_INVALID, "segment depth: the mesh is not closed");
        Point a(p[0], p[1], p[2]), b(q[0], q[1], q[2]);
        *depth = 0;
        *u = 0.5;
        if (a == b || !t->tree->do_intersect(Segment(a, b))) return TG_OK;
        K::Vector_3 d = b - a;
        std::vector<double> ts = surface_params(t, a, b);
        // each piece between surface crossings is wholly inside or outside; inside ones
        // are sampled on their own length, so a short piece is not missed
        for (size_t k = 0; k + 1 < ts.size(); k++) {
            double lo = ts[k], hi = ts[k + 1];
            if (hi - lo <= 0) continue;
            if ((*t->side)(a + (0.5 * (lo + hi)) * d) != CGAL::ON_BOUNDED_SIDE) continue;
            for (int j = 1; j <= samples; j++) {
                double x = lo + (hi - lo) * j / (samples + 1);
                double dep = std::sqrt(t->tree->squared_distance(a + x * d));
                if (dep > *depth) {
                    *depth = dep;
                    *u = x;
                }
            }
        }
        return TG_OK;
    });
}

extern "C" tg_status tg_geom_segment_inside(const tg_geom_tree *t, const double p[3],
                                            const double q[3], int *inside, tg_error *err)
{
    return guarded("segment test", err, [&]() -> tg_status {
        if (!t->side)
            return tg_error_set(err, TG_ERR_INVALID, "segment test: the mesh is not closed");
        Point a(p[0], p[1], p[2]), b(q[0], q[1], q[2]);
        *inside = 1;
        if (a == b) return TG_OK;
        K::Vector_3 d = b - a;
        std::vector<double> ts = surface_params(t, a, b);
        for (size_t k = 0; k + 1 < ts.size(); k++) {
            if (ts[k + 1] - ts[k] < TG_TOL_SEGMENT_END) continue;
            double m = 0.5 * (ts[k] + ts[k + 1]);
            Point mid = a + m * d;
            // outside by more than rounding: a piece lying in a flat face is "on" it
            if ((*t->side)(mid) == CGAL::ON_UNBOUNDED_SIDE &&
                std::sqrt(t->tree->squared_distance(mid)) > TG_TOL_SURFACE * t->diag) {
                *inside = 0;
                break;
            }
        }
        return TG_OK;
    });
}

extern "C" tg_status tg_geom_convex_hull_planes(const double *pts, int n, double **planes,
                                                int *n_planes, tg_error *err)
{
    *planes = nullptr;
    *n_planes = 0;
    return guarded("convex hull", err, [&]() -> tg_status {
        if (n < 4) return tg_error_set(err, TG_ERR_INVALID, "convex hull: %d points (need 4)", n);
        std::vector<Point> P;
        P.reserve((size_t)n);
        for (int i = 0; i < n; i++)
            P.emplace_back(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]);
        Mesh h;
        CGAL::convex_hull_3(P.begin(), P.end(), h);
        size_t nf = h.number_of_faces();
        if (nf < 4)
            return tg_error_set(
                err, TG_ERR_INVALID,
                "convex hull: the points are coplanar or collinear (the hull is flat)");
        double *out = static_cast<double *>(std::malloc(sizeof(double) * 4 * nf));
        if (!out) return tg_error_set(err, TG_ERR_NOMEM, "convex hull: out of memory");
        int k = 0;
        for (Mesh::Face_index f : h.faces()) {
            Point c[3];
            int j = 0;
            for (Mesh::Vertex_index vx : vertices_around_face(h.halfedge(f), h))
                if (j < 3) c[j++] = h.point(vx);
            K::Vector_3 nrm = CGAL::cross_product(c[1] - c[0], c[2] - c[0]);
            double len = std::sqrt(nrm.squared_length());
            if (!(len > 0)) continue;
            nrm = nrm / len;
            out[4 * k] = nrm.x();
            out[4 * k + 1] = nrm.y();
            out[4 * k + 2] = nrm.z();
            out[4 * k + 3] = -(nrm * (c[0] - CGAL::ORIGIN));
            k++;
        }
        *planes = out;
        *n_planes = k;
        return TG_OK;
    });
}

extern "C" tg_status tg_geom_decimate(const double *v, int nv, const int *tri, int nt,
                                      int target_verts, double **ov, int *onv, int **otri, int *ont,
                                      int *genus, tg_error *err)
{
    if (genus) *genus = 0;
    *ov = nullptr;
    *otri = nullptr;
    *onv = *ont = 0;
    return guarded("decimation", err, [&]() -> tg_status {
        Mesh m;
        tg_status st = build_mesh(v, nv, tri, nt, m, err);
        if (st) return st;
        if (!CGAL::is_closed(m))
            return tg_error_set(err, TG_ERR_INVALID, "decimation: the mesh is not closed");
        // Stop on the vertex count itself: an edge-count target (E = 3V - 6 + 6g) missed
        // by 2 - 2g vertices, 8 on CGAL's anchor.off (genus 5).
        namespace SMS = CGAL::Surface_mesh_simplification;
        Vertex_count_stop stop{(std::size_t)std::max(4, target_verts)};
        SMS::edge_collapse(m, stop);
        m.collect_garbage();
        if (genus) {
            auto comp = m.add_property_map<Mesh::Face_index, std::size_t>("f:tg_comp", 0).first;
            long c = (long)CGAL::Polygon_mesh_processing::connected_components(m, comp);
            long chi = (long)m.number_of_vertices() - (long)m.number_of_edges() +
                       (long)m.number_of_faces();
            *genus = (int)((2 * c - chi) / 2);
        }
        return mesh_arrays(m, "decimation", ov, onv, otri, ont, err);
    });
}

extern "C" tg_status tg_geom_repair(const double *v, int nv, const int *tri, int nt,
                                    int allow_new_vertices, double **ov, int *onv, int **otri,
                                    int *ont, tg_geom_repair_report *rep, tg_error *err)
{
    *ov = nullptr;
    *otri = nullptr;
    *onv = *ont = 0;
    std::memset(rep, 0, sizeof *rep);
    return guarded("mesh repair", err, [&]() -> tg_status {
        namespace PMP = CGAL::Polygon_mesh_processing;
        std::vector<Point> pts;
        pts.reserve((size_t)nv);
        for (int i = 0; i < nv; i++)
            pts.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
        // A triangle given twice (either way round) makes its edges non-manifold: keep one.
        std::vector<std::vector<std::size_t>> polys;
        std::map<std::array<int, 3>, std::array<int, 3>> given; // sorted -> as given
        for (int t = 0; t < nt; t++) {
            std::array<int, 3> f = {tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]};
            for (int k = 0; k < 3; k++)
                if (f[k] < 0 || f[k] >= nv)
                    return tg_error_set(err, TG_ERR_INVALID,
                                        "mesh repair: triangle %d: index out of range", t);
            std::array<int, 3> key = f;
            std::sort(key.begin(), key.end());
            if (!given.emplace(key, f).second) {
                rep->duplicate_faces++;
                continue;
            }
            polys.push_back({(std::size_t)f[0], (std::size_t)f[1], (std::size_t)f[2]});
        }
        // Consistent orientation; a non-manifold vertex or edge is split into copies (the
        // points are appended, so the original indices stay).
        PMP::orient_polygon_soup(pts, polys);
        rep->split_vertices = (int)pts.size() - nv;
        if (rep->split_vertices > 0 && !allow_new_vertices)
            return tg_error_set(err, TG_ERR_INVALID,
                                "mesh repair: the mesh is non-manifold at %d vertices (an edge "
                                "in more than two triangles, or two sheets meeting at a point); "
                                "repairing would split them into coincident seeds: give --seeds "
                                "N to decimate a repaired copy, or fix the mesh",
                                rep->split_vertices);
        Mesh m;
        PMP::polygon_soup_to_polygon_mesh(pts, polys, m);
        // Close every hole by triangulating its boundary (no new vertices).
        std::vector<Mesh::Halfedge_index> borders;
        PMP::extract_boundary_cycles(m, std::back_inserter(borders));
        for (Mesh::Halfedge_index h : borders) {
            int len = 0;
            for (Mesh::Halfedge_index g : CGAL::halfedges_around_face(h, m)) {
                (void)g;
                len++;
            }
            std::vector<Mesh::Face_index> patch;
            PMP::triangulate_hole(m, h, std::back_inserter(patch));
            if (patch.empty()) {
                rep->holes_unfilled++;
            } else {
                rep->holes_filled++;
                rep->hole_edges += len;
                rep->hole_faces += (int)patch.size();
            }
        }
        if (CGAL::is_closed(m)) {
            // A sheet (CGAL's plane.off) closes into a surface around no volume, and so does
            // a stray triangle beside a solid (tetra_intersected_by_triangle.off): either
            // makes orient_to_bound_a_volume fail a CGAL assertion. Each connected part must
            // enclose a volume of its own: say which one does not.
            CGAL::Bbox_3 bb;
            for (Mesh::Vertex_index x : m.vertices())
                bb += m.point(x).bbox();
            double d = std::sqrt((bb.xmax() - bb.xmin()) * (bb.xmax() - bb.xmin()) +
                                 (bb.ymax() - bb.ymin()) * (bb.ymax() - bb.ymin()) +
                                 (bb.zmax() - bb.zmin()) * (bb.zmax() - bb.zmin()));
            auto comp = m.add_property_map<Mesh::Face_index, std::size_t>("f:tg_comp", 0).first;
            std::size_t ncomp = PMP::connected_components(m, comp);
            std::vector<double> vol(ncomp, 0.0);
            std::vector<int> faces(ncomp, 0), vertex(ncomp, -1);
            for (Mesh::Face_index f : m.faces()) {
                Mesh::Halfedge_index h = m.halfedge(f);
                const Point &a = m.point(m.target(h)), &b = m.point(m.target(m.next(h))),
                            &c = m.point(m.source(h));
                std::size_t k = comp[f];
                vol[k] += CGAL::scalar_product(
                    a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN));
                faces[k]++;
                int vi = (int)(std::size_t)m.target(h);
                if (vi < nv && (vertex[k] < 0 || vi < vertex[k])) vertex[k] = vi;
            }
            for (std::size_t k = 0; k < ncomp; k++) {
                if (std::fabs(vol[k]) / 6 > TG_TOL_REPAIR_VOLUME * d * d * d) continue;
                if (ncomp == 1)
                    return tg_error_set(err, TG_ERR_INVALID,
                                        "mesh repair: closing the mesh's holes encloses no "
                                        "volume (a flat or nearly flat sheet): a tensegrity "
                                        "must lie inside a solid; give its vertices as a point "
                                        "cloud (--cloud)");
                return tg_error_set(err, TG_ERR_INVALID,
                                    "mesh repair: one of the mesh's %zu connected parts (%d "
                                    "triangles once its holes are closed, at vertex %d) encloses "
                                    "no volume: a flat sheet or a stray triangle; remove it from "
                                    "the mesh, or give the vertices as a point cloud (--cloud)",
                                    ncomp, faces[k], vertex[k]);
            }
            m.remove_property_map(comp);
            PMP::orient_to_bound_a_volume(m);
        }
        m.collect_garbage();
        rep->open_edges_after = 0;
        for (Mesh::Halfedge_index h : m.halfedges())
            if (m.is_border(h)) rep->open_edges_after++;
        double *V = nullptr;
        int *T = nullptr, nvo = 0, nto = 0;
        tg_status st = mesh_arrays(m, "mesh repair", &V, &nvo, &T, &nto, err);
        if (st) return st;
        // the input's triangles turned round (the filled holes' are new)
        for (int k = 0; k < nto; k++) {
            std::array<int, 3> key = {T[3 * k], T[3 * k + 1], T[3 * k + 2]};
            std::sort(key.begin(), key.end());
            auto it = given.find(key);
            if (it == given.end()) continue;
            const std::array<int, 3> &g = it->second;
            int r = 0;
            while (r < 3 && g[r] != T[3 * k])
                r++;
            if (r == 3 || g[(r + 1) % 3] != T[3 * k + 1]) rep->reoriented_faces++;
        }
        *ov = V;
        *otri = T;
        *onv = nvo;
        *ont = nto;
        return TG_OK;
    });
}
