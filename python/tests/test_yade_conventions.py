"""rollkin.yade on a stand-in for YADE's O (no yade needed): id1 is p, q at pos + hSize @ cellDist
moving at velGrad @ prevHSize @ cellDist, non-spheres skipped, wrapped positions and other
homoDeform modes refused. ctest python.yade checks the same against a real YADE run."""
import numpy as np
import pytest

import rollkin
import rollkin.yade


class Sphere:  # rollkin.yade recognises YADE's shape by its class name
    def __init__(self, radius):
        self.radius = radius


class Box:
    pass


class Obj:
    def __init__(self, **kw):
        self.__dict__.update(kw)


class Mat3:
    def __init__(self, a):
        self.a = np.asarray(a, dtype=float)

    def __getitem__(self, rc):
        return self.a[rc]


def body(i, shape, pos, vel=(0, 0, 0), ang=(0, 0, 0)):
    return Obj(id=i, shape=shape, state=Obj(pos=tuple(pos), vel=tuple(vel), angVel=tuple(ang)))


def omega(wrap=False, homo=2):
    h = np.array([[4.0, 0, 0], [0, 4.0, 0], [0.5, 0, 4.0]])   # sheared through hSize[2,0]
    hprev = h - 0.01 * np.eye(3)
    vg = np.array([[-0.1, 0, 0], [0, -0.1, 0], [0.2, 0, -0.1]])
    x2 = np.array([3.7, 1.0, 1.0])  # touches body 1 at (0.2, 1, 1) through the image -1 along x
    if wrap:
        x2 = x2 - h[:, 0] * 2       # moved by two cells without a change of cellDist
    bodies = [body(0, Box(), (0, 0, 0)),
              body(1, Sphere(0.5), (0.2, 1.0, 1.0), vel=(0.1, 0, 0), ang=(0, 0, 1)),
              body(2, Sphere(0.4), x2, vel=(0, 0.2, 0), ang=(1, 0, 0)),
              None]
    inter = [Obj(isReal=True, id1=2, id2=1, cellDist=(1, 0, 0)),   # id1 = 2 is p
             Obj(isReal=True, id1=0, id2=1, cellDist=(0, 0, 0)),   # box-sphere: skipped
             Obj(isReal=False, id1=1, id2=2, cellDist=(0, 0, 0))]
    cell = Obj(hSize=Mat3(h), prevHSize=Mat3(hprev), velGrad=Mat3(vg), homoDeform=homo)
    return Obj(bodies=bodies, interactions=inter, periodic=True, cell=cell), h, hprev, vg


def test_conventions():
    O, h, hprev, vg = omega()
    a = rollkin.yade.YadeArrays(O)
    assert a.skipped == 1 and a.interaction_ids.tolist() == [[2, 1]]
    np.testing.assert_array_equal(a.box_rate, vg @ hprev)
    res, ids = rollkin.yade.measures(O)
    # by hand: p = body 2, q = body 1 at pos + h @ (1, 0, 0), moving at vel + velGrad @ hprev @ (1, 0, 0)
    xp, xq = np.array([3.7, 1, 1]), np.array([0.2, 1, 1]) + h[:, 0]
    vq = np.array([0.1, 0, 0]) + vg @ hprev[:, 0]
    c = rollkin.sphere_contact(xp, xq, 0.4, 0.5)
    m = rollkin.motion(np.array([0, 0.2, 0.0]), vq, np.array([1.0, 0, 0]), np.array([0, 0, 1.0]))
    np.testing.assert_allclose(res.modes[0], rollkin.decompose(c, m), atol=1e-14)
    np.testing.assert_allclose(res.normal[0], (xq - xp) / np.linalg.norm(xq - xp), atol=1e-15)


def test_wrapped_positions_refused():
    O, *_ = omega(wrap=True)
    with pytest.raises(ValueError, match="do not touch through their image.*wrapped without cellDist"):
        rollkin.yade.measures(O)


def test_other_homodeform_refused_while_the_cell_deforms():
    O, *_ = omega(homo=1)
    with pytest.raises(ValueError, match="homoDeform = 1"):
        rollkin.yade.measures(O)


def test_statistics_of_o():
    O, *_ = omega()
    s = rollkin.yade.statistics(O, strain_rate=0.1).as_dict()
    res, _ = rollkin.yade.measures(O)
    assert s["contacts"] == 1 and s["particles"] == 2
    dbar = 0.5 + 0.4  # mean diameter of the two spheres
    np.testing.assert_allclose(s["type3_mean_mag"], np.linalg.norm(res.rolling_type3[0]) / (dbar * 0.1), rtol=1e-14)
