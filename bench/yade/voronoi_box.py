# bench/yade/voronoi_box.py — the Voronoi-box contact throughput scene of bench/bench_contact.cpp, built in Yade
# (Debian 12: apt-get install yade, Yade 2023.02a) from the same OBJ file, for a side-by-side timing.
#
#   /usr/bin/yade -j 1 -n -x bench/yade/voronoi_box.py [OBJ] [WARM] [STEPS]
#
# OBJ defaults to ../data/voronoi-box-512.obj beside this script; WARM (default 3) untimed steps, then STEPS
# (default 10) timed steps. Prints one line "RESULT {json}" with us_per_contact_step, defined as in
# bench_contact: wall time of the timed steps / (steps × mean number of force-carrying contacts), in µs; and
# cpu_us_per_contact_step, the same with the process's CPU time (bench_contact's "CPU" column, per contact), which
# a loaded machine disturbs less.
# Scene (as verification/contact/voronoi_box_scene.hpp): each OBJ object is one convex cell (its vertices' hull),
# density 2600 kg/m³, inside six fixed 0.3 m thick walls on the faces of the cells' box (rounded to 1 mm),
# gravity 9.81 m/s², dt = 1e-4 s, no numerical damping. Contact: Yade's volumetric polyhedra law, normal force
# proportional to the overlap volume with k_n = 1e8 N/m³ (1/k_n = 1/Y_1 + 1/Y_2, so Y = 2e8 per body), friction
# angle 0.5 rad, tangential stiffness k_s = 0.5 k_n (1/k_s = 1/(Y_1 P_1) + 1/(Y_2 P_2), so P = 0.5).
# A force-carrying contact is a real interaction with a non-zero normal force. Counting is done between the
# timed steps, outside the timing. Yade takes about 1–2 s per step on the 512 box, so the warm-up is 3 steps
# rather than bench_contact's 300: over 0.03 s of settling the pile's contact count barely changes (compare
# the "contacts" both print).
import json
import os
import sys
import time

from yade import polyhedra_utils

here = os.path.dirname(os.path.abspath(__file__))
args = [a for a in sys.argv[1:] if not a.endswith("voronoi_box.py")]
obj = args[0] if len(args) > 0 else os.path.join(here, "..", "data", "voronoi-box-512.obj")
warm = int(args[1]) if len(args) > 1 else 3
steps = int(args[2]) if len(args) > 2 else 10


def read_cells(path):
    """Vertex lists of the OBJ's objects (one 'o' per cell; faces index the global vertex list, 1-based)."""
    verts, cells, current = [], [], None
    with open(path) as f:
        for line in f:
            tok = line.split()
            if not tok:
                continue
            if tok[0] == "v":
                verts.append(tuple(float(t) for t in tok[1:4]))
            elif tok[0] == "o":
                current = set()
                cells.append(current)
            elif tok[0] == "f":
                if current is None:
                    current = set()
                    cells.append(current)
                for t in tok[1:]:
                    current.add(int(t.split("/")[0]) - 1)
    return [[verts[i] for i in sorted(c)] for c in cells if c]


cells = read_cells(obj)
mat = PolyhedraMat(density=2600.0, young=2e8, poisson=0.5, frictionAngle=0.5)
O.materials.append(mat)
lo = [min(v[a] for c in cells for v in c) for a in range(3)]
hi = [max(v[a] for c in cells for v in c) for a in range(3)]
lo = [round(x * 1000.0) / 1000.0 for x in lo]
hi = [round(x * 1000.0) / 1000.0 for x in hi]
for c in cells:
    O.bodies.append(polyhedra_utils.polyhedra(mat, v=c, fixed=False))
t = 0.3
centre = [0.5 * (lo[a] + hi[a]) for a in range(3)]
half = [0.5 * (hi[a] - lo[a]) + t for a in range(3)]
for axis in range(3):
    for side in (0, 1):
        c, e = list(centre), list(half)
        e[axis] = 0.5 * t
        c[axis] = lo[axis] - 0.5 * t if side == 0 else hi[axis] + 0.5 * t
        box = [(c[0] + sx * e[0], c[1] + sy * e[1], c[2] + sz * e[2])
               for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        O.bodies.append(polyhedra_utils.polyhedra(mat, v=box, fixed=True))

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Polyhedra_Aabb()]),
    InteractionLoop([Ig2_Polyhedra_Polyhedra_PolyhedraGeom()], [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                    [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, -9.81)),
]
O.dt = 1e-4


def carrying():
    return sum(1 for i in O.interactions if i.isReal and i.phys.normalForce.norm() > 0)


for _ in range(warm):
    O.step()
wall, cpu, contacts = 0.0, 0.0, 0
for _ in range(steps):
    t0, c0 = time.perf_counter(), time.process_time()
    O.step()
    wall += time.perf_counter() - t0
    cpu += time.process_time() - c0
    contacts += carrying()
mean_contacts = contacts / steps
print("RESULT " + json.dumps({
    "obj": os.path.basename(obj), "cells": len(cells), "warm_steps": warm, "steps": steps,
    "contacts": mean_contacts, "s_per_step": wall / steps,
    "us_per_contact_step": 1e6 * wall / (steps * mean_contacts),
    "cpu_us_per_contact_step": 1e6 * cpu / (steps * mean_contacts)}))
sys.exit(0)
