#!/usr/bin/env python3
"""cone_margins.py CONNECT.json: the equilibrium cone recomputed from a connect output, by
other arithmetic than connect.c's (each strut end on its own: the facets of the cone of the
node's other edges, every pair plane tested against every direction). Prints
"outside BARE": the struts outside their cone at either end (margin <= 0), and the nodes
whose every edge is outside (hull edges not excluded: connect's cone_bare_nodes, which
leaves them out, is at least this)."""
import json
import math
import sys


def unit(a, b):
    d = [b[t] - a[t] for t in range(3)]
    n = math.sqrt(sum(x * x for x in d))
    return [x / n for x in d]


def margin(u, dirs):
    best = 1.0
    for i in range(len(dirs)):
        for j in range(i + 1, len(dirs)):
            x, y = dirs[i], dirs[j]
            q = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
            n = math.sqrt(sum(v * v for v in q))
            if n <= 1e-9:
                continue
            q = [v / n for v in q]
            side = [sum(q[t] * d[t] for t in range(3)) for d in dirs]
            if all(s >= -1e-12 for s in side):
                best = min(best, sum(q[t] * u[t] for t in range(3)))
            if all(s <= 1e-12 for s in side):
                best = min(best, -sum(q[t] * u[t] for t in range(3)))
    return best


d = json.load(open(sys.argv[1]))
P = d["nodes"]
edges = [(e[0], e[1]) if isinstance(e, list) else (e["a"], e["b"])
         for e in d["struts"] + d["cables"]]
ns = len(d["struts"])
nb = [[] for _ in P]
for a, b in edges:
    nb[a].append(b)
    nb[b].append(a)


def edge_margin(a, b):
    return min(margin(unit(P[i], P[s]), [unit(P[i], P[j]) for j in nb[i] if j != s])
               for i, s in ((a, b), (b, a)))


m = [edge_margin(a, b) for a, b in edges]
outside = sum(1 for k in range(ns) if not m[k] > 0)
best = [-2.0] * len(P)
for k, (a, b) in enumerate(edges):
    best[a] = max(best[a], m[k])
    best[b] = max(best[b], m[k])
print(outside, sum(1 for v in best if not v > 0))
