#!/usr/bin/python3
"""Draw the figure of docs/objectivity-audit.md from the audit's CSV.

Run with Debian's interpreter (matplotlib lives there), from the repository root:

    g++ -std=c++17 -O2 -I include -I tests -isystem /usr/include/eigen3 \
        tests/audit/objectivity_audit.cpp -o /tmp/objectivity_audit
    /tmp/objectivity_audit --csv docs/figures/objectivity_audit.csv
    /usr/bin/python3 docs/figures/make_objectivity_figure.py

It writes docs/figures/objectivity_audit.png. Panels:
(a) the worst relative defect of each model (as coded) against the time step, log-log: flat for a
    non-objective update, slope 1 or 2 for one objective in the limit, at rounding for an exact
    one (from the CSV), the peers' updates and rollkin's contact law (springs.hpp) alike;
(b) the relative defect after each step on the "spheres, mixed" trajectory at dt = T/100: how it
    grows with the number of steps (from the CSV);
(c) where the updates go wrong, in the tangent plane of the closed-form control of
    docs/objectivity-audit.md (a spring loaded steadily along e2, a second observer turning at
    3x the contact's rate): the second observer's spring turned back into the first observer's
    axes, from the recursions derived on that page (not from the C++ code): never rotated (spin
    about n, dt = T/100), projected (rotation about the tangent e1) and YADE's small-angle rotate
    (spin about n), the last two with dt = T/10 to make their first-order errors visible,
    against the objective answer, a straight line along e2.
"""
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def load(path):
    dt, steps = {}, {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            d = dt if r["kind"] == "dt" else steps
            d.setdefault(r["model"], []).append((float(r["x"]), max(float(r["defect"]), 1e-16)))
    return dt, steps


def short(name):
    return (name.replace("`", "").replace("(linear_history, rolling sds, twisting marshall)", "")
            .replace("(shear force; incremental bending and twist moments)", "(incremental)")
            .replace(" + finite_deformation, relative_rotation_increment", " + exact increments")
            .replace("(contact_law.hpp)", "").replace("(epsd, epsd3 alike)", "")
            .replace("HistoryTransport::", "").replace(" with rollkin's exact transport (tangential spring)",
                                                       " + rollkin's exact transport")
            .strip())


def control_paths(N=100, omega=3.0):
    """Pulled-back springs of the closed-form controls (docs/objectivity-audit.md)."""
    dt = 1.0 / N
    out = {}
    # never rotated, spin about n: xi~_k = sum_{j<k} R(-j Omega dt) e2
    x = y = 0.0
    path = [(0.0, 0.0)]
    for k in range(1, N + 1):
        a = (k - 1) * omega * dt
        x += math.sin(a) / N
        y += math.cos(a) / N
        path.append((x, y))
    out["never rotated / LIGGGHTS epsd2 (spin about n)"] = path
    # projection, rotation about e1: b_k = c b_{k-1} + 1/M (drawn slightly off the axis)
    M = 10
    c = math.cos(omega / M)
    b, path = 0.0, [(0.0, 0.0)]
    for k in range(1, M + 1):
        b = c * b + 1.0 / M
        path.append((-0.02, b))
    out["projected, gran/hooke/history (tilt about e1, dt = T/10)"] = path
    # YADE small-angle rotate, spin about n: f_k = (1 + i phi) e^{-i phi} f_{k-1} + i/N (along e2)
    M = 10
    phi = omega / M
    g = complex(1, phi) * complex(math.cos(-phi), math.sin(-phi))
    z, path = 0j, [(0.0, 0.0)]
    for k in range(1, M + 1):
        z = g * z + 1j / M
        path.append((z.real, z.imag))
    out["YADE ScGeom::rotate (spin about n, dt = T/10)"] = path
    return out


def main():
    dt, steps = load(os.path.join(HERE, "objectivity_audit.csv"))
    fig, ax = plt.subplots(1, 3, figsize=(16, 6.2))
    styles = ["-o", "-s", "-^", "-v", "-D", "-x", "-+", "-*", "-p", "-h", "-<", "->", "-d", "-1"]
    colours = plt.get_cmap("tab20").colors
    for i, (m, pts) in enumerate(dt.items()):
        xs, ys = zip(*pts)
        ax[0].loglog(xs, ys, styles[i % len(styles)], label=short(m), ms=4, color=colours[i % len(colours)])
    ax[0].set_xlabel("time step dt (T = 1)")
    ax[0].set_ylabel("worst relative defect")
    ax[0].set_title("(a) defect against dt (observer 3x faster)")
    ax[0].grid(True, which="both", alpha=0.3)
    fig.legend(*ax[0].get_legend_handles_labels(), fontsize=7, loc="lower center", ncol=4)
    for i, (m, pts) in enumerate(steps.items()):
        xs, ys = zip(*pts)
        ax[1].semilogy(xs, ys, "-", label=short(m), color=colours[list(dt).index(m) % len(colours)])
    ax[1].set_xlabel("step (spheres, mixed; dt = T/100)")
    ax[1].set_ylabel("relative defect")
    ax[1].set_title("(b) growth with the number of steps")
    ax[1].grid(True, which="both", alpha=0.3)
    ax[2].plot([0, 0], [0, 1], "k-", lw=3, alpha=0.3, label="objective: the first observer's spring")
    for name, path in control_paths().items():
        xs, ys = zip(*path)
        ax[2].plot(xs, ys, "-", label=name)
    ax[2].set_aspect("equal")
    ax[2].set_xlabel("e1 (spring length at T = 1)")
    ax[2].set_ylabel("e2")
    ax[2].set_title("(c) the second observer's spring, turned back")
    ax[2].legend(fontsize=7, loc="upper right")
    ax[2].set_xlim(-0.3, 1.0)
    ax[2].grid(True, alpha=0.3)
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    out = os.path.join(HERE, "objectivity_audit.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
