# ctest python.yade: a small periodic YADE run (Debian's yade, Ig2_Sphere_Sphere_ScGeom6D), a cell
# sheared through velGrad[2,0] and compressed; a PyRunner between InteractionLoop and
# NewtonIntegrator checks rollkin.yade's numbers against YADE's own i.geom.normal,
# i.geom.contactPoint, incidentVel and shearInc (the Ig2 with avoidGranularRatcheting=False: with
# YADE's default True, shearInc/dt is not the tangential deformation rate).
# Run: PYTHONPATH=<build>/python yade -j1 -n -x yade_check.py   (exit status 0: passed; one
# thread, so that the run is repeatable)
import os

import numpy as np

import rollkin
import rollkin.yade
from yade import pack

rng = np.random.default_rng(20261212)  # yade's script namespace has its own 'random'
O.periodic = True
O.cell.setBox(6, 6, 6)
sp = pack.SpherePack()
sp.makeCloud((0, 0, 0), (6, 6, 6), rMean=0.35, rRelFuzz=0.3, periodic=True, seed=20261212)
sp.toSimulation()
for b in O.bodies:
    b.state.angVel = Vector3(*rng.uniform(-1, 1, 3))
    b.state.vel = Vector3(*rng.uniform(-0.1, 0.1, 3))
O.cell.velGrad = Matrix3(-0.4, 0, 0, 0, -0.4, 0, 0.3, 0, -0.4)  # compression and a shear velGrad[2,0]

checked = {"steps": 0, "contacts": 0, "crossing": 0, "worst": 0.0}
failures = []


def vec(v):
    return np.array([v[0], v[1], v[2]])


def check():
    res, ids = rollkin.yade.measures(O)
    rows = {(int(a), int(b)): k for k, (a, b) in enumerate(ids)}
    worst = 0.0
    for i in O.interactions:
        if not i.isReal:
            continue
        k = rows[(i.id1, i.id2)]
        b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
        r1, r2 = b1.shape.radius, b2.shape.radius
        n = vec(i.geom.normal)
        xc = vec(i.geom.contactPoint)
        du = vec(i.geom.incidentVel(i, False))        # YADE's relative velocity at the contact point
        dth = vec(b2.state.angVel) - vec(b1.state.angVel)
        slide = du - du.dot(n) * n
        rstar = r1 * r2 / (r1 + r2)
        type3 = rstar * np.cross(dth, n) + 0.5 * (r1 - r2) / (r1 + r2) * slide  # eq. (11) for spheres
        # rollkin's mid-overlap contact point x_p + (r_p - δ/2) n against YADE's contactPoint
        x1 = vec(b1.state.pos)
        delta = i.geom.penetrationDepth
        xc_rollkin = x1 + (r1 - delta / 2) * res.normal[k]
        scale = max(1.0, np.abs(du).max(), np.abs(dth).max())
        errs = {
            "normal": np.abs(res.normal[k] - n).max(),
            "contact point": np.abs(xc_rollkin - xc).max() / r1,
            "deformation": np.abs(res.deformation[k] - du).max() / scale,
            "relative rotation": np.abs(res.relative_rotation[k] - dth).max() / scale,
            "Type 3": np.abs(res.rolling_type3[k] - type3).max() / scale,
            "twist": abs(res.twist[k] - dth.dot(n)) / scale,
            "shearInc": np.abs(res.tangential_deformation[k] - vec(i.geom.shearInc) / O.dt).max() / scale,
        }
        for name, e in errs.items():
            worst = max(worst, e)
            if not e < 1e-9:
                failures.append(f"step {O.iter}, interaction ({i.id1}, {i.id2}) cellDist {tuple(i.cellDist)}: "
                                f"{name} differs by {e:.3g}")
        checked["crossing"] += int(any(c != 0 for c in i.cellDist))
    st = rollkin.yade.statistics(O, strain_rate=0.4).as_dict()
    if st["contacts"] != len(ids) or st["particles"] != len(O.bodies):
        failures.append(f"step {O.iter}: rollkin.yade.statistics counts {st['contacts']} contacts, "
                        f"{st['particles']} particles")
    checked["steps"] += 1
    checked["contacts"] += len(ids)
    checked["worst"] = max(checked["worst"], worst)


O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom6D(avoidGranularRatcheting=False)], [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    PyRunner(command="check()", iterPeriod=50),
    NewtonIntegrator(damping=0.2),
]
O.dt = 0.5 * PWaveTimeStep()
O.run(600, True)
print(f"rollkin.yade: {checked['steps']} checks, {checked['contacts']} contacts "
      f"({checked['crossing']} across the periodic boundary), worst relative difference {checked['worst']:.3g}")
ok = not failures and checked["contacts"] > 100 and checked["crossing"] > 10
for f in failures[:10]:
    print("FAILED:", f)
if not ok:
    print("rollkin.yade check FAILED")
os._exit(0 if ok else 1)
