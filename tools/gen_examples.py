#!/usr/bin/env python3
"""gen_examples.py: write the small example meshes of examples/ (procedural, deterministic).

  arch.obj      a square-section arch over a half circle, 8 stations x 4 = 32 vertices
                (like the paper's Fig. 1; its legs stand apart, so chords across the
                opening leave the solid and must be pruned)
  torus.off     8 x 4 = 32 vertices
  hypercube.off the rhombicuboctahedron (24 vertices): a cube whose faces are inset squares
  sphere.off    a cube-sphere: the cube's faces split 2 x 2 and pushed onto the unit sphere,
                26 vertices

Quads are split into two triangles; every face is oriented outward (checked by `tensegrity
connect`, which refuses inconsistent orientation).
Usage: python3 tools/gen_examples.py [OUTDIR]   (default examples/)
       python3 tools/gen_examples.py bench DIR [NAME...]   the bench shapes sized like the
       paper's Table 1 rows (hypercube24 arch30 torus32 arch56 arch84 twirl124 knot240)
"""
import math
import os
import sys


def quad(f, a, b, c, d):
    f.append((a, b, c))
    f.append((a, c, d))


def arch(stations=8, r=1.0, w=0.22, depth=0.3):
    # cross-section: square (radial offset, y) around the centre line of a half circle in
    # the x-z plane; the feet lie on z = 0
    v, f = [], []
    sec = [(-w, -depth), (w, -depth), (w, depth), (-w, depth)]  # (radial, y)
    for s in range(stations):
        t = math.pi * s / (stations - 1)
        cx, cz = math.cos(t), math.sin(t)
        for dr, y in sec:
            v.append(((r + dr) * cx, y, (r + dr) * cz))
    for s in range(stations - 1):
        for k in range(4):
            a = 4 * s + k
            b = 4 * s + (k + 1) % 4
            quad(f, a, b, b + 4, a + 4)
    quad(f, 3, 2, 1, 0)
    e = 4 * (stations - 1)
    quad(f, e, e + 1, e + 2, e + 3)
    return v, f


def torus(n=8, m=4, R=1.0, r=0.35):
    v, f = [], []
    for i in range(n):
        u = 2 * math.pi * i / n
        for j in range(m):
            t = 2 * math.pi * j / m + math.pi / m
            v.append(((R + r * math.cos(t)) * math.cos(u), (R + r * math.cos(t)) * math.sin(u),
                      r * math.sin(t)))
    for i in range(n):
        for j in range(m):
            a = i * m + j
            b = ((i + 1) % n) * m + j
            c = ((i + 1) % n) * m + (j + 1) % m
            d = i * m + (j + 1) % m
            quad(f, a, b, c, d)
    return v, f


def convex_hull_faces(v):
    # brute-force hull of a small convex point set: every triple whose plane has all points
    # on one side; coplanar faces come out as several triangles, deduplicated by plane
    n = len(v)
    faces = []
    eps = 1e-9
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                a, b, c = v[i], v[j], v[k]
                u = [b[q] - a[q] for q in range(3)]
                w = [c[q] - a[q] for q in range(3)]
                nn = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
                if sum(x * x for x in nn) < 1e-12:
                    continue
                side = [sum(nn[q] * (p[q] - a[q]) for q in range(3)) for p in v]
                if all(s <= eps for s in side):
                    faces.append((i, j, k))
                elif all(s >= -eps for s in side):
                    faces.append((i, k, j))
    # keep a triangulation of each coplanar face: the triangles of a planar convex polygon
    # given by its vertices sorted by angle
    planes = {}
    for t in faces:
        a, b, c = (v[x] for x in t)
        u = [b[q] - a[q] for q in range(3)]
        w = [c[q] - a[q] for q in range(3)]
        nn = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        l = math.sqrt(sum(x * x for x in nn))
        nn = tuple(round(x / l, 6) for x in nn)
        d = round(sum(nn[q] * a[q] for q in range(3)), 6)
        planes.setdefault((nn, d), set()).update(t)
    out = []
    for (nn, d), ids in sorted(planes.items()):
        ids = sorted(ids)
        cen = [sum(v[i][q] for i in ids) / len(ids) for q in range(3)]
        # basis in the plane
        ref = [v[ids[0]][q] - cen[q] for q in range(3)]
        l = math.sqrt(sum(x * x for x in ref))
        e1 = [x / l for x in ref]
        e2 = (nn[1] * e1[2] - nn[2] * e1[1], nn[2] * e1[0] - nn[0] * e1[2], nn[0] * e1[1] - nn[1] * e1[0])
        ang = sorted(ids, key=lambda i: math.atan2(sum((v[i][q] - cen[q]) * e2[q] for q in range(3)),
                                                   sum((v[i][q] - cen[q]) * e1[q] for q in range(3))))
        for k in range(1, len(ang) - 1):
            out.append((ang[0], ang[k], ang[k + 1]))
    return out


def rhombicuboctahedron(a=1.0, b=1.0 + math.sqrt(2)):
    v = []
    for axis in range(3):
        for sa in (-1, 1):
            for sb in (-1, 1):
                p = [0, 0, 0]
                p[axis] = b * 0.5
                p[(axis + 1) % 3] = sa * a * 0.5
                p[(axis + 2) % 3] = sb * a * 0.5
                v.append(tuple(p))
                q = list(p)
                q[axis] = -q[axis]
                v.append(tuple(q))
    v = sorted(set(v))
    return v, convex_hull_faces(v)


def cube_sphere(k=2):
    # each cube face: a 3 x 3 grid of points, 4 quads, oriented outward (the shape is
    # star-shaped about the origin, so a triangle faces out when its normal points away)
    ids, v, f = {}, [], []

    def vid(p):
        p = tuple(x * k // k for x in p)
        if p not in ids:
            ids[p] = len(v)
            l = math.sqrt(sum(c * c for c in p))
            v.append(tuple(c / l for c in p))
        return ids[p]

    for axis in range(3):
        for s in (-1, 1):
            for i in range(k):
                for j in range(k):
                    corners = []
                    for (a, b) in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)):
                        p = [0, 0, 0]
                        p[axis] = s * k
                        p[(axis + 1) % 3] = 2 * a - k
                        p[(axis + 2) % 3] = 2 * b - k
                        corners.append(vid(tuple(p)))
                    quad(f, *corners)
    out = []
    for t in f:
        a, b, c = (v[x] for x in t)
        u = [b[q] - a[q] for q in range(3)]
        w = [c[q] - a[q] for q in range(3)]
        nn = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        out.append(t if sum(nn[q] * (a[q] + b[q] + c[q]) for q in range(3)) > 0 else (t[0], t[2], t[1]))
    return v, out


# --- bench shapes sized like the paper's Table 1 rows (tests/bench_design.sh) -----------
# Every shape below is a tube: a polygonal cross-section swept along a centre curve, the
# ends capped (open curve) or joined (closed curve). Faces are oriented outward by the sign
# of the enclosed volume, so a closed, consistently oriented, manifold mesh comes out as
# long as the tube does not meet itself (the curves and radii below keep it clear).


def _sub(a, b):
    return [a[q] - b[q] for q in range(3)]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _unit(a):
    l = math.sqrt(sum(x * x for x in a))
    return [x / l for x in a]


def _orient_outward(v, f):
    vol = 0.0
    for a, b, c in f:
        vol += sum(v[a][q] * _cross(v[b], v[c])[q] for q in range(3))
    return f if vol > 0 else [(a, c, b) for a, b, c in f]


def tube(curve, stations, sides, radius, closed, up=(0.0, 0.0, 1.0), twist=0.0, taper=None):
    """curve(t), t in [0, 1]; sides-gon section of radius(t) (taper: t -> scale); the
    section's first vertex lies along `up` projected normal to the tangent (up must never be
    parallel to the tangent), rotated by twist * t turns."""
    v, f = [], []
    count = stations
    for s in range(count):
        t = s / count if closed else s / (stations - 1)
        h = 1e-5
        tan = _unit(_sub(curve(min(1.0, t + h)), curve(max(0.0, t - h))))
        dot = sum(up[q] * tan[q] for q in range(3))
        n1 = _unit([up[q] - dot * tan[q] for q in range(3)])
        n2 = _cross(tan, n1)
        c = curve(t)
        r = radius * (taper(t) if taper else 1.0)
        for k in range(sides):
            a = 2 * math.pi * (k / sides + twist * t) + math.pi / sides
            v.append(tuple(c[q] + r * (math.cos(a) * n1[q] + math.sin(a) * n2[q]) for q in range(3)))
    rings = stations if closed else stations - 1
    for s in range(rings):
        s2 = (s + 1) % stations
        for k in range(sides):
            k2 = (k + 1) % sides
            quad(f, sides * s + k, sides * s + k2, sides * s2 + k2, sides * s2 + k)
    if not closed:
        # fans; the start cap runs against the side faces' first ring, the end cap along
        e = sides * (stations - 1)
        for k in range(1, sides - 1):
            f.append((0, k + 1, k))
            f.append((e, e + k, e + k + 1))
    return v, _orient_outward(v, f)


def hooked_tube(stations=6, sides=3, radius=0.07, hook=0.3):
    """A thin arch tube whose feet end in apexes pointing inwards and up, `hook` from the last
    ring towards the arch's middle. An apex sees the seeds of its own ring only: a segment to any
    other leaves the tube on the arch's inner side (connect: fewer than 4 candidate edges
    inside the mesh at the two apexes); inside the hull, so its edges are no hull edges."""
    curve = arch_curve()
    v, f = [], []
    for s in range(stations):
        t = s / (stations - 1)
        c = curve(t)
        # the section in the plane normal to the arch: radial (in x-z) and y
        n1 = _unit([c[0], 0.0, c[2]])
        for k in range(sides):
            a = 2 * math.pi * k / sides + math.pi / sides
            v.append(tuple(c[q] + radius * (math.cos(a) * n1[q] + (math.sin(a) if q == 1 else 0.0))
                           for q in range(3)))
    for s in range(stations - 1):
        for k in range(sides):
            k2 = (k + 1) % sides
            quad(f, sides * s + k, sides * s + k2, sides * (s + 1) + k2, sides * (s + 1) + k)
    for ring in (0, stations - 1):
        c = curve(ring / (stations - 1))
        apex = len(v)
        v.append((c[0] - math.copysign(hook, c[0]), 0.0, c[2] + 0.5 * hook))
        for k in range(sides):
            k2 = (k + 1) % sides
            # each ring edge the other way round from the quad beside it: one orientation
            a, b = (sides * ring + k2, sides * ring + k) if ring == 0 else (sides * ring + k, sides * ring + k2)
            f.append((a, b, apex))
    return v, _orient_outward(v, f)


def arch_curve(span=1.0, rise=1.0):
    # a half ellipse in the x-z plane standing on z = 0
    return lambda t: [span * math.cos(math.pi * t), 0.0, rise * math.sin(math.pi * t)]


def trefoil(t, scale=1.0):
    a = 2 * math.pi * t
    return [scale * (math.sin(a) + 2 * math.sin(2 * a)), scale * (math.cos(a) - 2 * math.cos(2 * a)),
            -scale * math.sin(3 * a)]


def helix(turns=1.5, r=1.0, pitch=0.9):
    return lambda t: [r * math.cos(2 * math.pi * turns * t), r * math.sin(2 * math.pi * turns * t),
                      pitch * turns * t]


BENCH = {
    # name: (builder, paper's comparable Table 1 row)
    "hypercube24": lambda: rhombicuboctahedron(),
    "arch30": lambda: tube(arch_curve(), 6, 5, 0.3, False, up=(0.0, 1.0, 0.0)),
    "torus32": lambda: torus(8, 4),
    "arch56": lambda: tube(arch_curve(1.2, 0.9), 14, 4, 0.25, False, up=(0.0, 1.0, 0.0),
                           taper=lambda t: 1.0 + 0.6 * abs(2 * t - 1)),
    "arch84": lambda: tube(arch_curve(1.0, 1.3), 14, 6, 0.28, False, up=(0.0, 1.0, 0.0)),
    "twirl124": lambda: tube(helix(), 31, 4, 0.3, False, twist=0.75),
    "knot240": lambda: tube(trefoil, 60, 4, 0.45, True),
}


def plane_mesh(length=0.5, span=0.45, height=0.05):
    """A toy plane as a flat octahedron: nose, right wing tip, tail, left wing tip around,
    a top and a bottom apex. The first four vertices are its attachment points."""
    v = [(length / 2, 0.0, 0.0), (-length / 10, -span / 2, 0.0), (-length / 2, 0.0, 0.0),
         (-length / 10, span / 2, 0.0), (0.0, 0.0, height), (0.0, 0.0, -height)]
    f = []
    for i in range(4):
        a, b = i, (i + 1) % 4
        f.append((a, b, 4))
        f.append((b, a, 5))
    return v, _orient_outward(v, f)


def planes_scene(count=6, ring=1.2, rise=0.5):
    """A dogfight like the paper's Fig. 16: `count` planes on a rising ring, each heading
    along the ring and banked, as a support scene (format tensegrity-support)."""
    import json
    v0, f = plane_mesh()
    objs = []
    for k in range(count):
        a = 2 * math.pi * k / count
        bank = 0.35 * (1 if k % 2 else -1)
        pitch = 0.15 * math.sin(3 * a)
        # local frame: x heading (tangent), y outward-ish banked, z up-ish
        hx = (-math.sin(a), math.cos(a), 0.0)
        ox = (math.cos(a), math.sin(a), 0.0)
        up = (0.0, 0.0, 1.0)
        hx = tuple(hx[i] * math.cos(pitch) + up[i] * math.sin(pitch) for i in range(3))
        up = _unit(_cross(ox, hx))
        cy, sy = math.cos(bank), math.sin(bank)
        yv = tuple(ox[i] * cy + up[i] * sy for i in range(3))
        zv = tuple(-ox[i] * sy + up[i] * cy for i in range(3))
        c = (ring * math.cos(a), ring * math.sin(a), rise * math.sin(2 * a) + 0.4 * k / count)
        w = [tuple(round(c[i] + p[0] * hx[i] + p[1] * yv[i] + p[2] * zv[i], 6) for i in range(3))
             for p in v0]
        objs.append({"name": "plane %d" % (k + 1), "attachments": [list(w[i]) for i in range(4)],
                     "mesh": {"vertices": [list(p) for p in w], "triangles": [list(t) for t in f]}})
    return json.dumps({"format": "tensegrity-support", "version": 1, "units": "m",
                       "objects": objs}, indent=1) + "\n"


def jittered_slab(a=3, b=2, thick=0.01, jitter=0.15, seed=1):
    """A closed slab `thick` thick over an a x b grid of unit spacing, its top and bottom
    vertices jittered by up to `jitter` in x and y (Python's seeded random): a thin part
    whose seeds face each other across the thickness (tests/data/thin3x2.off)."""
    import random
    rnd = random.Random(seed)
    v, idx = [], {}
    for i in range(a):
        for j in range(b):
            for k in range(2):
                idx[i, j, k] = len(v)
                v.append((i + rnd.uniform(-jitter, jitter), j + rnd.uniform(-jitter, jitter),
                          k * thick))
    f = []
    for i in range(a - 1):
        for j in range(b - 1):
            quad(f, idx[i, j, 1], idx[i + 1, j, 1], idx[i + 1, j + 1, 1], idx[i, j + 1, 1])
            quad(f, idx[i, j, 0], idx[i, j + 1, 0], idx[i + 1, j + 1, 0], idx[i + 1, j, 0])
    for i in range(a - 1):
        quad(f, idx[i, 0, 0], idx[i + 1, 0, 0], idx[i + 1, 0, 1], idx[i, 0, 1])
        quad(f, idx[i, b - 1, 0], idx[i, b - 1, 1], idx[i + 1, b - 1, 1], idx[i + 1, b - 1, 0])
    for j in range(b - 1):
        quad(f, idx[0, j, 0], idx[0, j, 1], idx[0, j + 1, 1], idx[0, j + 1, 0])
        quad(f, idx[a - 1, j, 0], idx[a - 1, j + 1, 0], idx[a - 1, j + 1, 1], idx[a - 1, j, 1])
    return v, _orient_outward(v, f)


def holed_plate(k=4, thick=0.4):
    """A closed plate of genus k^2: a (2k+1) x (2k+1) grid of unit cells, the cells with both
    indices odd cut through (k^2 square holes), top at z = thick, bottom at z = 0, walls round
    the outside and every hole. Each hole corner is shared by three solid cells, so the
    surface is manifold. Edge collapse cannot take it below a few vertices per hole
    (tests/e2e/connect.sh: the decimation that stops short)."""
    n = 2 * k + 1
    v, idx = [], {}
    for i in range(n + 1):
        for j in range(n + 1):
            for z in range(2):
                idx[i, j, z] = len(v)
                v.append((float(i), float(j), z * thick))

    def solid(i, j):
        return 0 <= i < n and 0 <= j < n and not (i % 2 and j % 2)

    f = []
    for i in range(n):
        for j in range(n):
            if not solid(i, j):
                continue
            quad(f, idx[i, j, 1], idx[i + 1, j, 1], idx[i + 1, j + 1, 1], idx[i, j + 1, 1])
            quad(f, idx[i, j, 0], idx[i, j + 1, 0], idx[i + 1, j + 1, 0], idx[i + 1, j, 0])
            # a wall on each side that faces a hole or the outside
            for di, dj, a, b in ((1, 0, (i + 1, j), (i + 1, j + 1)), (-1, 0, (i, j + 1), (i, j)),
                                 (0, 1, (i + 1, j + 1), (i, j + 1)), (0, -1, (i, j), (i + 1, j))):
                if not solid(i + di, j + dj):
                    quad(f, idx[a + (0,)], idx[b + (0,)], idx[b + (1,)], idx[a + (1,)])
    used = sorted({x for t in f for x in t})
    ren = {o: q for q, o in enumerate(used)}
    return [v[o] for o in used], [tuple(ren[x] for x in t) for t in f]


def fmt(x):
    s = "%.15g" % x
    return "0" if s == "-0" else s


def write_off(path, v, f):
    with open(path, "w") as o:
        o.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        for p in v:
            o.write(" ".join(fmt(c) for c in p) + "\n")
        for t in f:
            o.write("3 %d %d %d\n" % t)


def write_obj(path, v, f):
    with open(path, "w") as o:
        o.write("# generated by tools/gen_examples.py\n")
        for p in v:
            o.write("v " + " ".join(fmt(c) for c in p) + "\n")
        for t in f:
            o.write("f %d %d %d\n" % tuple(x + 1 for x in t))


def main():
    # bench shapes: gen_examples.py torus N M FILE | sphere K FILE (6 K^2 + 2 vertices)
    if len(sys.argv) > 1 and sys.argv[1] == "torus":
        write_off(sys.argv[4], *torus(int(sys.argv[2]), int(sys.argv[3])))
        return
    if len(sys.argv) > 1 and sys.argv[1] == "sphere":
        write_off(sys.argv[3], *cube_sphere(int(sys.argv[2])))
        return
    if len(sys.argv) > 1 and sys.argv[1] == "thin-arch":
        # gen_examples.py thin-arch FILE: a thin, finely meshed arch (320 vertices); at 16-20
        # seeds no strut choice stays inside it, at 22 and more one does (design's seed
        # fallback, tests/e2e/design.sh)
        write_off(sys.argv[2], *tube(arch_curve(), 40, 8, 0.12, False, up=(0.0, 1.0, 0.0)))
        return
    if len(sys.argv) > 1 and sys.argv[1] == "tri-tube":
        # tests/data/tri_tube42.off: at its full count connect finds no struts (stage 1), at
        # fewer seeds it does (design's seed fallback to fewer seeds)
        write_off(sys.argv[2], *tube(arch_curve(), 14, 3, 0.2, False, up=(0.0, 1.0, 0.0)))
        return
    if len(sys.argv) > 1 and sys.argv[1] == "hooked-tube":
        # tests/data/hooked_tube20.off: two apexes with 3 candidate edges inside the mesh
        # (connect admits a cable outside it for each: tg_connect_result.outside_cables)
        write_off(sys.argv[2], *hooked_tube())
        return
    if len(sys.argv) > 1 and sys.argv[1] == "thin-slab":
        # gen_examples.py thin-slab FILE [A B THICK SEED]
        # tests/data/thin3x2.off (the defaults): the distance fallback's plain push-apart
        # rounds stall on it, the overshoot rounds (constrain.c, strut_overshoot) meet the
        # distance; tests/data/slab3x2_cone.off (3 2 0.02 2): the cone penalty's struts
        # cannot be pushed apart, the likelihood's can (design.h, cone fallback)
        if len(sys.argv) > 3:
            a, b, thick, seed = sys.argv[3:7]
            write_off(sys.argv[2], *jittered_slab(int(a), int(b), float(thick), 0.15, int(seed)))
        else:
            write_off(sys.argv[2], *jittered_slab())
        return
    if len(sys.argv) > 1 and sys.argv[1] == "holed-plate":
        # gen_examples.py holed-plate K FILE: a plate with K x K holes (genus K^2)
        write_off(sys.argv[3], *holed_plate(int(sys.argv[2])))
        return
    if len(sys.argv) > 1 and sys.argv[1] == "bench":
        # gen_examples.py bench DIR [NAME...]: the bench shapes as DIR/NAME.off
        os.makedirs(sys.argv[2], exist_ok=True)
        for name in sys.argv[3:] or sorted(BENCH):
            write_off(os.path.join(sys.argv[2], name + ".off"), *BENCH[name]())
        return
    if len(sys.argv) > 1 and sys.argv[1] == "planes":
        # gen_examples.py planes N FILE: a support scene of N toy planes
        with open(sys.argv[3], "w") as o:
            o.write(planes_scene(int(sys.argv[2])))
        return
    out = sys.argv[1] if len(sys.argv) > 1 else "examples"
    os.makedirs(out, exist_ok=True)
    write_obj(os.path.join(out, "arch.obj"), *arch())
    write_off(os.path.join(out, "torus.off"), *torus())
    write_off(os.path.join(out, "hypercube.off"), *rhombicuboctahedron())
    write_off(os.path.join(out, "sphere.off"), *cube_sphere())
    with open(os.path.join(out, "planes.json"), "w") as o:
        o.write(planes_scene())


if __name__ == "__main__":
    main()
