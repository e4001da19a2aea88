"""rollkin.statistics and rollkin.table (the driver's statistics, as rollkin-analyze computes
them) against the same statistics computed here in numpy from rollkin.measures."""
import numpy as np
import pytest

import rollkin
from test_measures import packing


def vector_stats(v):
    v = v.reshape(len(v), -1)
    mag = np.linalg.norm(v, axis=1)
    return np.linalg.norm(v.mean(axis=0)), mag.mean(), mag.std()


@pytest.mark.parametrize("dim", [3, 2])
def test_statistics_equal_numpy(dim):
    x, v, w, r, pq = packing(dim)
    rate = 0.05
    s = rollkin.statistics(x, v, w, r, pq, strain_rate=rate, label="peak").as_dict()
    res = rollkin.measures(x, v, w, r, pq)
    ell = np.linalg.norm(x[pq[:, 1]] - x[pq[:, 0]], axis=1)
    rsum = r[pq[:, 0]] + r[pq[:, 1]]
    touching = ell - rsum <= 1e-3 * rsum          # measure.hpp: separated contacts are left out
    assert 0 < touching.sum() < len(pq)           # the packing has both kinds
    dbar = 2 * r.mean()
    t3 = res.rolling_type3[touching] / (dbar * rate)
    np.testing.assert_allclose([s["type3_abs_mean"], s["type3_mean_mag"], s["type3_std_mag"]],
                               vector_stats(t3), rtol=1e-12)
    if dim == 3:  # the table's rows d-i are 3D only
        t1 = res.rolling_type1_cross_n[touching] / rate
        np.testing.assert_allclose([s["type1_abs_mean"], s["type1_mean_mag"], s["type1_std_mag"]],
                                   vector_stats(t1), rtol=1e-12)
        np.testing.assert_allclose([s["twist_abs_mean"], s["twist_mean_mag"], s["twist_std_mag"]],
                                   vector_stats(res.twist[touching] / rate), rtol=1e-12)
    else:
        assert "twist_abs_mean" not in s and "type1_abs_mean" not in s
    mag3 = np.linalg.norm(t3, axis=1)
    assert s["fast_fraction"] == pytest.approx(np.mean(mag3 > 5)) and s["slow_fraction"] == pytest.approx(np.mean(mag3 < 0.5))
    assert s["not_ok"] == np.sum(~touching)
    counts = np.bincount(pq.ravel(), minlength=len(x))
    assert s["particles"] == len(x) and s["contacts"] == len(pq)
    assert s["effective_particles"] == np.sum(counts >= 2)
    assert s["coordination"] == pytest.approx(2 * len(pq) / len(x))
    assert s["d_eps"] == rate and "strain" not in s and "void_ratio" not in s


def test_table_text_and_files(tmp_path):
    x, v, w, r, pq = packing(3)
    a = rollkin.statistics(x, v, w, r, pq, strain_rate=0.05, label="zero")
    b = rollkin.statistics(x, 2 * v, 2 * w, r, pq, strain_rate=0.05, label="peak")
    text = rollkin.table([a, b], out=tmp_path, title="trial")
    assert text.startswith("trial: rates normalised")
    assert "Strain rate (the dε of the rows below)" in text and "Vertical strain" not in text
    csv = (tmp_path / "table.csv").read_text().splitlines()
    assert csv[0] == "key,quantity,zero,peak"
    row = {line.split(",")[0]: line.split(",") for line in csv[1:]}
    # 17 digits: the CSV reads back exactly, and twice the rates give twice the rolling
    assert float(row["type3_mean_mag"][2]) == a.as_dict()["type3_mean_mag"]
    assert float(row["type3_mean_mag"][3]) == pytest.approx(2 * float(row["type3_mean_mag"][2]), rel=1e-14)
    assert (tmp_path / "table.md").exists()
    assert "Strain increment" in rollkin.table([a], increments=True)


def test_statistics_bad_input():
    x, v, w, r, pq = packing(3)
    with pytest.raises(TypeError, match="velocities: dtype float32"):
        rollkin.statistics(x, v.astype(np.float32), w, r, pq)
    with pytest.raises(ValueError, match="strain_rate"):
        rollkin.statistics(x, v, w, r, pq, strain_rate=0.0)
    with pytest.raises(ValueError, match="out of range"):
        rollkin.statistics(x, v, w, r, np.array([[0, len(x)]]))
    with pytest.raises(ValueError, match="no summaries"):
        rollkin.table([])


def test_table_refuses_mixed_dimensions_and_writes_nothing(tmp_path):
    a = rollkin.statistics(*packing(3)[:4], packing(3)[4])
    b = rollkin.statistics(*packing(2)[:4], packing(2)[4])
    with pytest.raises(ValueError, match="mix 2D and 3D"):
        rollkin.table([a, b], out=tmp_path / "t")
    assert not (tmp_path / "t").exists()
