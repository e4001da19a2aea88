"""Bad input to rollkin.measures and the single-contact functions: a clear TypeError, ValueError
or rollkin.StatusError naming the argument, never a silent NaN, conversion or copy."""
import numpy as np
import pytest

import rollkin


def good(dim=3):
    x = np.array([[0.0, 0, 0], [0, 0, 1.5], [3, 0, 0]])[:, :dim].copy()
    v = np.zeros_like(x)
    w = np.zeros((3, 3)) if dim == 3 else np.zeros(3)
    return dict(positions=x, velocities=v, spins=w, radii=np.array([1.0, 0.5, 1.0]),
                contacts=np.array([[0, 1], [1, 0]]))


def call(**changes):
    args = good()
    args.update(changes)
    return rollkin.measures(**args)


@pytest.mark.parametrize("changes,exc,text", [
    (dict(positions=[[0.0, 0, 0]] * 3), TypeError, "positions: expected a numpy.ndarray"),
    (dict(velocities=np.zeros((3, 3), np.float32)), TypeError, "velocities: dtype float32"),
    (dict(radii=np.array([1, 2, 3])), TypeError, "radii: dtype int64"),
    (dict(contacts=np.array([[0.0, 1.0]])), TypeError, "contacts: dtype float64"),
    (dict(velocities=np.zeros((2, 3))), ValueError, "velocities: shape (2, 3)"),
    (dict(spins=np.zeros((3, 2))), ValueError, "spins: shape (3, 2)"),
    (dict(radii=np.ones((3, 1))), ValueError, "radii: shape (3, 1)"),
    (dict(contacts=np.array([0, 1])), ValueError, "contacts: shape (2,)"),
    (dict(positions=np.zeros((3, 4))), ValueError, "positions: shape (3, 4)"),
    (dict(velocities=np.zeros((3, 6))[:, ::2]), ValueError, "velocities: not C-contiguous"),
    (dict(contacts=np.array([[0, 3]])), ValueError, "contacts[0, 1] = 3: particle id out of range [0, 3)"),
    (dict(contacts=np.array([[-1, 0]])), ValueError, "contacts[0, 0] = -1"),
    (dict(images=np.zeros((2, 3), int)), ValueError, "images given without box"),
    (dict(box_rate=np.eye(3)), ValueError, "box_rate given without images"),
    (dict(images=np.zeros((2, 3)), box=np.eye(3)), TypeError, "images: dtype float64"),
    (dict(images=np.zeros((1, 3), int), box=np.eye(3)), ValueError, "images: shape (1, 3)"),
    (dict(images=np.zeros((2, 3), int), box=np.eye(2)), ValueError, "box: shape (2, 2)"),
    (dict(images=np.zeros((2, 3), int), box=np.full((3, 3), np.nan)), ValueError, "box: contains NaN"),
    (dict(rolling="type2"), ValueError, "rolling: 'type2'"),
    (dict(errors="ignore"), ValueError, "errors: 'ignore'"),
])
def test_refused(changes, exc, text):
    with pytest.raises(exc) as e:
        call(**changes)
    assert text in str(e.value)


def test_nan_raises_or_reports_status():
    x = good()["positions"].copy()
    x[1, 2] = np.nan
    with pytest.raises(rollkin.StatusError) as e:
        call(positions=x)
    assert e.value.status == "non_finite_input"
    assert "2 of 2 contacts failed; the first, contact 0 (particles 0, 1)" in str(e.value)
    assert isinstance(e.value, ValueError)
    res = call(positions=x, errors="status")
    assert res.status_names() == ["non_finite_input"] * 2
    assert np.all(res.modes == 0) and np.all(res.rolling_type3 == 0)


def test_per_contact_status_names_the_bad_contact():
    r = np.array([1.0, 0.5, -1.0])  # particle 2 has a negative radius
    res = call(radii=r, contacts=np.array([[0, 1], [1, 2]]), errors="status")
    assert res.status_names() == ["ok", "invalid_size"]
    assert np.all(np.isfinite(res.modes)) and np.all(res.modes[1] == 0)
    with pytest.raises(rollkin.StatusError, match="contact 1 \\(particles 1, 2\\): invalid_size"):
        call(radii=r, contacts=np.array([[0, 1], [1, 2]]))


def test_2d_spins_with_xy_components_refused():
    args = good(2)
    args["spins"] = np.array([[0.0, 0, 1], [0.5, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match="spins: row 1 has a non-zero x or y component"):
        rollkin.measures(**args)


def test_empty_contact_list():
    res = call(contacts=np.zeros((0, 2), np.int32))
    assert res.modes.shape == (0, 12) and len(res) == 0


def test_single_contact_bad_input():
    n = np.array([0.0, 0, 1])
    K = rollkin.sphere_curvature(1.0, n)
    with pytest.raises(rollkin.StatusError) as e:
        rollkin.make_contact([0, 0, 0], [0, 0, 2], [0, 0, 1], 2 * n, K, K)
    assert e.value.status == "non_unit_normal"
    with pytest.raises(rollkin.StatusError) as e:
        rollkin.make_contact([0, 0, 0], [0, 0, 0], [0, 0, 1], n, K, K)
    assert e.value.status == "coincident_reference_points"
    with pytest.raises(rollkin.StatusError) as e:
        rollkin.motion([np.nan, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0])
    assert e.value.status == "non_finite_input"
    with pytest.raises(rollkin.StatusError) as e:
        rollkin.sphere_contact([0, 0, 0], [0, 0, 2], -1.0, 1.0)
    assert e.value.status == "invalid_size"
    with pytest.raises(TypeError):
        rollkin.make_contact([0, 0], [0, 0, 2], [0, 0, 1], n, K, K)  # mixed dimensions


def test_singular_curvature_sum_strict_and_not():
    n = np.array([0.0, 0, 1])
    flat = np.zeros((3, 3))
    c = rollkin.make_contact([0, 0, -1], [0, 0, 1], [0, 0, 0], n, flat, flat)  # flat on flat
    m = rollkin.motion([0, 0, 0], [1, 0, 0], [0, 0, 0], [0, 1, 0])
    with pytest.raises(rollkin.StatusError) as e:
        rollkin.rolling_type3(c, m)
    assert e.value.status == "singular_curvature_sum"
    value, status = rollkin.rolling_type3(c, m, strict=False)
    assert status == "singular_curvature_sum" and np.all(np.isfinite(value))
