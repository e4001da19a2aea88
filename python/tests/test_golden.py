"""The worked examples of docs/theory.md §11 through Python (numbers quoted there)."""
import numpy as np

import rollkin


def test_11_1_meshing_gears_2d_batch():
    w = 0.01
    res = rollkin.measures(np.array([[0.0, 0.0], [3.0, 0.0]]), np.zeros((2, 2)), np.array([w, -w / 2]),
                           np.array([1.0, 2.0]), np.array([[0, 1]]))
    t = res.basis[0]                                   # 2D: t1 only
    assert np.allclose(np.abs(t), [0, 1])
    np.testing.assert_allclose(res.deformation[0], 0, atol=1e-18)
    np.testing.assert_allclose(res.relative_rotation[0], -0.015, rtol=1e-15)
    np.testing.assert_allclose(res.rolling_type3[0] @ [0, 1], -0.01, rtol=1e-14)   # along t = e2
    np.testing.assert_allclose(res.rolling_type2_vector[0] @ [0, 1], 0.01, rtol=1e-14)
    np.testing.assert_allclose(res.contact_travel[0], [0, -0.01, 0, -0.01], atol=1e-17)
    np.testing.assert_allclose(res.rigid_coordinates[0], [0, 0.01, 0.0025], atol=1e-17)
    b = rollkin.measures(np.array([[0.0, 0.0], [3.0, 0.0]]), np.zeros((2, 2)), np.array([w, -w / 2]),
                         np.array([1.0, 2.0]), np.array([[0, 1]]), rigid="branch")
    np.testing.assert_allclose(b.modes[0, 3:], 0, atol=1e-18)                     # Option B: axles fixed


def test_11_3_sphere_on_a_plane_general_path():
    dx = 1e-3
    n = np.array([0.0, 0, 1])
    for depth, type2 in ((1.0, -6.667e-4), (10.0, -9.524e-4), (1e6, -1.000e-3)):
        c = rollkin.make_contact([0, 0, -depth], [0, 0, 0.5], [0, 0, 0], n, np.zeros((3, 3)),
                                 rollkin.sphere_curvature(0.5, n))
        m = rollkin.motion([0, 0, 0], [dx, 0, 0], [0, 0, 0], [0, dx / 0.5, 0])
        np.testing.assert_allclose(rollkin.rolling_type3(c, m), [dx, 0, 0], atol=1e-18)
        np.testing.assert_allclose(rollkin.rolling_type2_vector(c, m)[0], type2, rtol=1e-3)


def test_11_4_sphere_in_a_cup():
    dx = 1e-3
    n = np.array([0.0, 0, 1])
    P = np.eye(3) - np.outer(n, n)
    c = rollkin.make_contact([0, 0, 0], [0, 0, -2], [0, 0, -3], n, P / 3, rollkin.sphere_curvature(1.0, n))
    m = rollkin.motion([0, 0, 0], [dx, 0, 0], [0, 0, 0], [0, dx, 0])
    np.testing.assert_allclose(rollkin.rolling_type3(c, m), [1.5e-3, 0, 0], rtol=1e-14, atol=1e-19)
    np.testing.assert_allclose(rollkin.rolling_type2_vector(c, m)[0], -1.5e-3, rtol=1e-14)


def test_11_8_every_mode_coordinate_batch_and_general():
    m = [0.01, -0.02, 0.003, 0.04, 0.01, -0.005, 0.02, 0.01, -0.03, -0.01, 0.05, 0.02]
    y = [-0.008, -0.08, 0.03, 0.04, 0.015, 0.05, -0.02, -0.025, -0.001, 0.005, 0.03, -0.005]
    x = np.array([[0.0, 0, 0], [0, 0, 3]])
    res = rollkin.measures(x, np.array([m[0:3], m[3:6]]), np.array([m[6:9], m[9:12]]),
                           np.array([1.0, 2.0]), np.array([[0, 1]]))
    np.testing.assert_allclose(res.basis[0], [1, 0, 0, 0, 1, 0], atol=0)   # the example's basis (e1, e2)
    np.testing.assert_allclose(res.modes[0], y, atol=1e-17)
    c = rollkin.sphere_contact(x[0], x[1], 1.0, 2.0)
    np.testing.assert_allclose(rollkin.decompose(c, rollkin.motion(m[0:3], m[3:6], m[6:9], m[9:12])), y, atol=1e-17)
