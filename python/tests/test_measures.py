"""rollkin.measures (the spheres/disks batch) against closed forms written here in numpy (theory
§3.6), the general path, superposed rigid motions, relabelling, 2D = 3D and periodic images."""
import numpy as np
import pytest

import rollkin

SEED = 20261212


def packing(dim, n=40, m=60, dtype=np.float64, seed=SEED):
    """Random particles and a contact list of touching-ish pairs (overlap up to 10 %)."""
    rng = np.random.default_rng(seed)
    radii = rng.uniform(0.5, 1.5, n)
    x = rng.uniform(-20, 20, (n, dim))
    v = rng.normal(size=(n, dim))
    w = rng.normal(size=(n, 3 if dim == 3 else 1))
    pairs = []
    while len(pairs) < m:
        p, q = rng.choice(n, 2, replace=False)
        pairs.append((p, q))
    pairs = np.array(pairs)
    # put q at distance (r_p + r_q)(1 - overlap) along a random direction from p (last placement wins)
    for p, q in pairs:
        d = rng.normal(size=dim)
        x[q] = x[p] + d / np.linalg.norm(d) * (radii[p] + radii[q]) * rng.uniform(0.9, 1.0)
    if dim == 2:
        w = w[:, 0].copy()
    return (x.astype(dtype), v.astype(dtype), w.astype(dtype), radii.astype(dtype), pairs)


def cross(a, b):
    return np.cross(a, b)


def reference(x, v, w, r, pq):
    """The measures of every contact from the sphere closed forms (3D, float64)."""
    p, q = pq[:, 0], pq[:, 1]
    l = x[q] - x[p]
    ell = np.linalg.norm(l, axis=1)[:, None]
    n = l / ell
    delta = r[p][:, None] + r[q][:, None] - ell
    rp = (r[p][:, None] - delta / 2) * n
    rq = -(r[q][:, None] - delta / 2) * n
    dv_p = v[p] + cross(w[p], rp)
    dv_q = v[q] + cross(w[q], rq)
    du_def = dv_q - dv_p
    dth = w[q] - w[p]
    un = np.sum(du_def * n, axis=1)
    slide = du_def - un[:, None] * n
    t1n = cross(dth, n)
    rs = (r[p] * r[q] / (r[p] + r[q]))[:, None]
    type3 = rs * t1n + 0.5 * ((r[p] - r[q]) / (r[p] + r[q]))[:, None] * slide
    return dict(normal=n, deformation=du_def, normal_deformation=un, tangential_deformation=slide,
                relative_rotation=dth, rolling_type1_cross_n=t1n, twist=np.sum(dth * n, axis=1),
                rolling_type3=type3,
                rigid_coordinates=np.hstack([0.5 * (dv_p + dv_q), 0.5 * (w[p] + w[q])]))


def test_rolling_without_slip_closed_form():
    # q (radius 0.5) rolls without slip over p (radius 1) by dx: Type 3 = R* dθ^rel × n, R* = 1/3
    dx = 1e-3
    x = np.array([[0, 0, 0], [0, 0, 1.5]])
    v = np.array([[0, 0, 0], [dx, 0, 0]])
    w = np.array([[0, 0, 0], [0, dx / 0.5, 0]])
    res = rollkin.measures(x, v, w, np.array([1.0, 0.5]), np.array([[0, 1]]))
    np.testing.assert_allclose(res.deformation, 0, atol=1e-18)
    np.testing.assert_allclose(res.rolling_type3, [[dx * 2 / 3, 0, 0]], rtol=1e-15)
    np.testing.assert_allclose(res.rolling_type1_cross_n, [[2 * dx, 0, 0]], rtol=1e-15)
    np.testing.assert_allclose(res.contact_travel, [[dx * 2 / 3, 0, 0, dx * 2 / 3, 0, 0]], rtol=1e-15)
    assert res.twist[0] == 0 and res.status.tolist() == [0]
    np.testing.assert_allclose(res.modes[0, rollkin.MODE_NAMES[3].index("omega_y")], dx, rtol=1e-15)


@pytest.mark.parametrize("dtype,rtol", [(np.float64, 1e-12), (np.float32, 2e-4)])
def test_batch_equals_closed_forms(dtype, rtol):
    x, v, w, r, pq = packing(3, dtype=dtype)
    res = rollkin.measures(x, v, w, r, pq)
    ref = reference(*(a.astype(np.float64) for a in (x, v, w, r)), pq)
    for name, expected in ref.items():
        got = getattr(res, name)
        assert got.dtype == dtype, name
        scale = np.max(np.abs(expected))
        np.testing.assert_allclose(got, expected, rtol=0, atol=rtol * scale, err_msg=name)
    assert res.modes.shape == (len(pq), 12) and res.basis.shape == (len(pq), 6)


def test_batch_equals_general_path():
    x, v, w, r, pq = packing(3, m=12)
    res = rollkin.measures(x, v, w, r, pq)
    for k, (p, q) in enumerate(pq):
        c = rollkin.sphere_contact(x[p], x[q], r[p], r[q])
        m = rollkin.motion(v[p], v[q], w[p], w[q])
        scale = max(1.0, np.max(np.abs(res.modes[k])))
        np.testing.assert_allclose(rollkin.decompose(c, m), res.modes[k], atol=1e-13 * scale)
        np.testing.assert_allclose(rollkin.rolling_type2_vector(c, m), res.rolling_type2_vector[k],
                                   atol=1e-13 * scale)
        np.testing.assert_allclose(rollkin.tangent_basis(c).T.ravel(), res.basis[k], atol=1e-15)
    y1 = rollkin.measures(x, v, w, r, pq, rolling="type1", rigid="branch").modes
    c = rollkin.sphere_contact(x[pq[0, 0]], x[pq[0, 1]], r[pq[0, 0]], r[pq[0, 1]])
    m = rollkin.motion(v[pq[0, 0]], v[pq[0, 1]], w[pq[0, 0]], w[pq[0, 1]])
    np.testing.assert_allclose(rollkin.decompose(c, m, rolling="type1", rigid="branch"), y1[0], atol=1e-12)


def test_superposed_rigid_motion():
    """Objective measures unchanged, rigid coordinates shifted by exactly the rigid motion."""
    x, v, w, r, pq = packing(3)
    rng = np.random.default_rng(SEED + 1)
    dw, dO = rng.normal(size=3), rng.normal(size=3)
    v2 = v + dw + np.cross(dO, x)
    w2 = w + dO
    a, b = rollkin.measures(x, v, w, r, pq), rollkin.measures(x, v2, w2, r, pq)
    for name in ("deformation", "normal_deformation", "relative_rotation", "rolling_type1_cross_n",
                 "twist", "rolling_type3", "contact_travel"):
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), atol=1e-12 * 40, err_msg=name)
    np.testing.assert_allclose(b.modes[:, :6], a.modes[:, :6], atol=1e-12 * 40)
    xc = x[pq[:, 0]] + a.normal * (r[pq[:, 0]] - (r[pq[:, 0]] + r[pq[:, 1]]
                                                 - np.linalg.norm(x[pq[:, 1]] - x[pq[:, 0]], axis=1)) / 2)[:, None]
    np.testing.assert_allclose(b.rigid_coordinates[:, :3] - a.rigid_coordinates[:, :3],
                               dw + np.cross(dO, xc), atol=1e-12 * 40)
    np.testing.assert_allclose(b.rigid_coordinates[:, 3:] - a.rigid_coordinates[:, 3:],
                               np.broadcast_to(dO, (len(pq), 3)), atol=1e-13)


def test_relabel_p_q():
    x, v, w, r, pq = packing(3)
    a, b = rollkin.measures(x, v, w, r, pq), rollkin.measures(x, v, w, r, pq[:, ::-1].copy())
    for name, sign in (("normal", -1), ("deformation", -1), ("normal_deformation", 1),
                       ("relative_rotation", -1), ("rolling_type1_cross_n", 1), ("twist", 1),
                       ("rolling_type3", 1), ("rolling_type2_vector", 1)):
        np.testing.assert_allclose(getattr(b, name), sign * getattr(a, name), atol=1e-12, err_msg=name)


def test_disks_equal_spheres_in_plane():
    x, v, w, r, pq = packing(2)
    d2 = rollkin.measures(x, v, w, r, pq)
    z = np.zeros((len(x), 1))
    d3 = rollkin.measures(np.hstack([x, z]), np.hstack([v, z]), np.hstack([z, z, w[:, None]]), r, pq)
    for name in ("deformation", "tangential_deformation", "rolling_type1_cross_n", "rolling_type3",
                 "rolling_type2_vector"):
        np.testing.assert_allclose(getattr(d2, name), getattr(d3, name)[:, :2], atol=1e-12, err_msg=name)
        np.testing.assert_allclose(getattr(d3, name)[:, 2], 0, atol=1e-12)
    np.testing.assert_allclose(d2.relative_rotation, d3.relative_rotation[:, 2], atol=1e-13)
    assert d2.modes.shape == (len(pq), 6) and d2.twist is None
    # LAMMPS-style (N, 3) spins in 2D read ω_z in place
    d2b = rollkin.measures(x, v, np.hstack([z, z, w[:, None]]), r, pq)
    np.testing.assert_array_equal(d2b.modes, d2.modes)


def test_periodic_images_equal_shifted_particle():
    x, v, w, r, pq = packing(3, m=1)
    box = np.array([[30.0, 2.0, 0.5], [0.0, 28.0, 1.0], [0.3, 0.0, 31.0]])  # general, YADE-style
    box_rate = np.array([[0.1, 0.2, 0.0], [0.0, -0.1, 0.05], [0.02, 0.0, 0.0]])
    image = np.array([[1, -1, 2]])
    p, q = pq[0]
    x2, v2 = x.copy(), v.copy()
    x2[q] -= box @ image[0]  # q stored one image away; the image puts it back in contact
    v2[q] -= box_rate @ image[0]
    a = rollkin.measures(x, v, w, r, pq)
    b = rollkin.measures(x2, v2, w, r, pq, images=image, box=box, box_rate=box_rate)
    for name in ("modes", "rolling_type3", "deformation", "rolling_type2_vector"):
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), atol=1e-12, err_msg=name)
