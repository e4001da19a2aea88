#!/usr/bin/python3
"""Checks of plot_figures.py on hand-made data with known answers: the Fig. 5 statistics, the
Fig. 4b orientation bins and the force-imbalance summary."""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # keep the source tree clean when run by ctest
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_figures as pf  # noqa: E402

# Particle 0: three contacts, all rolling the same sense around it (as i: +g, as j: -g).
# Particle 4: two contacts of opposite sense, larger rolling. 1, 2, 3, 5, 6: one contact each.
i = np.array([0, 0, 3, 4, 4])
j = np.array([1, 2, 0, 5, 6])
g = np.array([1.0, 1.0, -1.0, 2.0, -2.0])
st = pf.rolling_coherence(i, j, g)
fails = []


def check(name, got, want):
    if abs(got - want) > 1e-12:
        fails.append("%s = %r, expected %r" % (name, got, want))


check("effective", st["effective"], 2)
check("share_top", st["share_top"], 4.0 / 7.0)  # the top 10 % of 2 is particle 4 alone
check("coherence_top", st["coherence_top"], 0.0)  # particle 4: +2 and -2 cancel
check("coherence_all", st["coherence_all"], 0.5)  # mean of particle 0 (1) and 4 (0)
check("coherent_top", st["coherent_top"], 0.0)
for key in ("null_top", "null_all", "null_coherent_top"):
    if not 0.0 <= st[key] <= 1.0:
        fails.append("%s = %r outside [0, 1]" % (key, st[key]))

# Relabelling p <-> q of every contact (i <-> j, n -> -n, so g -> -g) changes nothing.
sw = pf.rolling_coherence(j, i, -g)
for key in st:
    check("relabelled " + key, sw[key], st[key])

# Fig. 4b bins: 18 bins of 10 deg on 0-180 (2D); a contact at 180 deg joins the last bin.
edges = pf.orientation_edges(2)
check("2D bins", len(edges) - 1, 18)
check("3D top edge", pf.orientation_edges(3)[-1], 90.0)
beta = np.array([0.0, 5.0, 9.999, 10.0, 175.0, 180.0])
rate = np.array([1.0, 3.0, 2.0, 7.0, 4.0, 6.0])
mean, count = pf.orientation_bin_means(beta, rate, edges)
check("bin 0 mean", mean[0], 2.0)
check("bin 0 count", count[0], 3)
check("bin 1 mean", mean[1], 7.0)
check("last bin mean", mean[17], 5.0)
check("last bin count", count[17], 2)
check("empty bins", int(np.sum(np.isnan(mean))), 15)

# Force imbalance summary: rows in any order, ordered by strain (0, -1, -2, ...).
strain = -np.arange(20.0)[::-1]
imb = np.arange(20.0)[::-1]  # imbalance 0 at strain 0, 19 at strain -19
sm = pf.imbalance_summary(strain, imb)
check("imbalance median", sm["median"], 9.5)
check("imbalance first tenth", sm["first_tenth"], 0.5)  # rows at strain 0 and -1
check("imbalance last tenth", sm["last_tenth"], 18.5)

if fails:
    print("\n".join(fails))
    sys.exit(1)
print("plot_figures Fig. 5 statistics, orientation bins, imbalance summary: ok")
