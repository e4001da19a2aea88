"""The general path (curvature tensors) and the objectivity checks on Python functions."""
import numpy as np
import pytest

import rollkin


def ellipsoid_like_contact():
    """A curved contact that is not two spheres: different principal curvatures on each side."""
    n = np.array([0.0, 0.0, 1.0])
    Kp = -np.diag([1.0, 0.25, 0.0])
    Kq = -np.diag([0.5, 2.0, 0.0])
    return rollkin.make_contact([0.1, -0.2, -1.0], [0.3, 0.1, 0.8], [0.0, 0.0, 0.0], n, Kp, Kq), Kp, Kq


def test_type3_closed_form_general():
    # Type 3 (eq. 11): u = -(K^p + K^q)^+ [ (dθ^rel × n) + ½ (K^p − K^q) du^def ] on the tangent plane
    c, Kp, Kq = ellipsoid_like_contact()
    m = rollkin.motion([0.1, 0.2, 0.0], [-0.3, 0.1, 0.05], [0.2, -0.1, 0.3], [0.0, 0.4, -0.2])
    du_def = rollkin.deformation(c, m)
    t1n = np.cross(np.asarray(m.dth_q) - np.asarray(m.dth_p), c.n)
    expected = -np.linalg.pinv(Kp + Kq) @ (t1n + 0.5 * (Kp - Kq) @ du_def)
    np.testing.assert_allclose(rollkin.rolling_type3(c, m), expected, atol=1e-14)
    # deformation from the definitions (eq. 1)
    xc = np.asarray(c.x_c)
    dv_p = np.asarray(m.du_p) + np.cross(m.dth_p, xc - c.x_p)
    dv_q = np.asarray(m.du_q) + np.cross(m.dth_q, xc - c.x_q)
    np.testing.assert_allclose(du_def, dv_q - dv_p, atol=1e-15)


def test_decompose_2d_closed_form():
    # Disks of radii 1 and 0.5 on the x axis; q rolls without slip (theory §8): roll = R* dθ^rel
    c = rollkin.sphere_contact([0.0, 0.0], [1.5, 0.0], 1.0, 0.5)
    m = rollkin.motion([0.0, 0.0], [0.0, 1e-3], 0.0, 2e-3)
    y = rollkin.decompose(c, m)
    names = rollkin.MODE_NAMES[2]
    assert y.shape == (6,)
    t1 = rollkin.tangent_basis(c)[:, 0]
    assert abs(y[names.index("normal")]) < 1e-18 and abs(y[names.index("slide")]) < 1e-18
    # Type 3 = R* (dθ^rel × n) with R* = 1/3 and dθ^rel × n = 2e-3 e_z × e_x = 2e-3 e_y
    np.testing.assert_allclose(y[names.index("roll")], (2e-3 / 3) * t1[1], rtol=1e-14)
    np.testing.assert_allclose(y[names.index("omega")], 1e-3, rtol=1e-15)


def test_objectivity_checker_on_python_measures():
    c, _, _ = ellipsoid_like_contact()
    m = rollkin.motion([0.1, 0.2, 0.0], [-0.3, 0.1, 0.05], [0.2, -0.1, 0.3], [0.0, 0.4, -0.2])
    good = rollkin.objectivity_defect(lambda cc, mm: rollkin.rolling_type3(cc, mm), c, m)
    assert good and good.ok and good.relative_defect < 1e-13 and good.trials == 66
    # the naive relative velocity of the centres is not objective (a superposed spin changes it)
    bad = rollkin.objectivity_defect(lambda cc, mm: np.asarray(mm.du_q) - mm.du_p, c, m)
    assert not bad and bad.relative_defect > 1e-2
    assert "NOT objective" in bad.message() and "seed 20261212" in bad.message()
    # reproducible from the seed; a different seed gives other draws
    again = rollkin.objectivity_defect(lambda cc, mm: np.asarray(mm.du_q) - mm.du_p, c, m)
    assert again.relative_defect == bad.relative_defect
    other = rollkin.objectivity_defect(lambda cc, mm: np.asarray(mm.du_q) - mm.du_p, c, m, seed=7)
    assert other.relative_defect != bad.relative_defect
    # a scalar measure, and the 2D overload
    assert rollkin.objectivity_defect(lambda cc, mm: rollkin.twist(cc, mm), c, m)
    c2 = rollkin.sphere_contact([0.0, 0.0], [1.5, 0.2], 1.0, 0.6)
    m2 = rollkin.motion([0.1, 0.0], [0.0, 0.3], 0.2, -0.1)
    assert rollkin.objectivity_defect(lambda cc, mm: rollkin.decompose(cc, mm)[:3], c2, m2)


def test_reference_point_checker():
    c, _, _ = ellipsoid_like_contact()
    m = rollkin.motion([0.1, 0.2, 0.0], [-0.3, 0.1, 0.05], [0.2, -0.1, 0.3], [0.0, 0.4, -0.2])
    assert rollkin.reference_point_defect(lambda cc, mm: rollkin.rolling_type3(cc, mm), c, m)
    assert not rollkin.reference_point_defect(lambda cc, mm: rollkin.rolling_type2_vector(cc, mm), c, m)


def test_checker_errors_propagate():
    c, _, _ = ellipsoid_like_contact()
    m = rollkin.motion([0.1, 0.2, 0.0], [-0.3, 0.1, 0.05], [0.2, -0.1, 0.3], [0.0, 0.4, -0.2])

    def broken(cc, mm):
        raise RuntimeError("my measure failed")
    with pytest.raises(RuntimeError, match="my measure failed"):
        rollkin.objectivity_defect(broken, c, m)
    with pytest.raises(TypeError, match="must return a number or an array"):
        rollkin.objectivity_defect(lambda cc, mm: "text", c, m)
    with pytest.raises(ValueError, match="trials"):
        rollkin.objectivity_defect(lambda cc, mm: 0.0, c, m, trials=0)


def test_help_is_useful():
    assert "mode coordinates" in rollkin.decompose.__doc__
    assert "C-contiguous" in rollkin.measures.__doc__
    assert rollkin.STATUS_NAMES[0] == "ok" and len(rollkin.STATUS_NAMES) == len(rollkin.STATUS_DESCRIPTIONS)
