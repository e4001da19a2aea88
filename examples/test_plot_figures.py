#!/usr/bin/python3
"""Checks of the Fig. 5 statistics of plot_figures.py on hand-made contacts with known answers."""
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

if fails:
    print("\n".join(fails))
    sys.exit(1)
print("plot_figures Fig. 5 statistics: ok")
