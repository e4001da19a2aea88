# YADE's ScGeom6D bending against -Σ rolling_type1 · dt (the tangential part of dθ^rel summed over
# the steps) on one contact whose relative spin turns in the tangent plane (docs/api.md, YADE).
# Run: PYTHONPATH=<build>/python yade -j1 -n -x yade_bending.py
import math
import os

import numpy as np

import rollkin.yade

O.bodies.append(sphere((0, 0, 0), 1.0, fixed=True))
O.bodies.append(sphere((0, 0, 1.99), 1.0, fixed=True))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()]),
             PyRunner(command='step()', iterPeriod=1), NewtonIntegrator()]
O.dt = 1e-3
w0, nu = 1.0, 3.0
acc = np.zeros(3)
rows = []
def step():
    global acc
    t = O.time
    O.bodies[1].state.angVel = Vector3(w0 * math.cos(nu * t), w0 * math.sin(nu * t), 0)
    i = O.interactions[0, 1]
    if i is None or not i.isReal: return
    res, ids = rollkin.yade.measures(O)
    n = res.normal[0]
    d = res.relative_rotation[0]
    acc = acc + (d - d.dot(n) * n) * O.dt
    b = np.array(i.geom.bending)
    if O.iter % 50 == 0:
        rows.append((np.linalg.norm(acc), np.linalg.norm(b + acc) / np.linalg.norm(acc)))
O.run(1200, True)
for r in rows[::2]:
    print("|sum| %.3f rad: |bending + sum| / |sum| = %.4f" % r)
os._exit(0)
