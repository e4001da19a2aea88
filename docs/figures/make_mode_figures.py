#!/usr/bin/python3
"""Draw the six pure modes of the 2D (disk) decomposition of rollkin.

Run with Debian's interpreter (matplotlib lives there, not in pyenv):

    /usr/bin/python3 docs/figures/make_mode_figures.py

It writes docs/figures/modes_2d.png next to this script.

For two disks p (radius rho_p) and q (radius rho_q) in contact, each panel takes one unit
mode vector y = e_k of the 2D decomposition (Type 3 rolling + Option C rigid coordinates,
docs/theory.md section "The 2D forms"),

    y = [d_n, d_t, u3, dw_c,x, dw_c,y, dOmega],

reconstructs the pair motion m = [du^p, du^q, dth^p, dth^q] with the closed-form inverse, and
draws both disks before (grey) and after (colour) the motion, scaled for visibility. The
reconstruction is re-decomposed with the forward formulas as a self-check: this is a drawing,
the library's own tests cover correctness.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyArrowPatch  # noqa: E402


def perp(a):
    """e3 x a in the plane."""
    return (-a[1], a[0])


def add(a, b, s=1.0):
    return (a[0] + s * b[0], a[1] + s * b[1])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def scale(a, s):
    return (s * a[0], s * a[1])


# ---- geometry: p on the left, q on the right, n = e1 outward from p, t = perp(n) = e2 ------
RHO_P, RHO_Q = 1.0, 0.6
KAPPA_P, KAPPA_Q = 1.0 / RHO_P, 1.0 / RHO_Q  # signed curvatures (convex > 0), K = -kappa t t^T
X_P = (0.0, 0.0)
X_Q = (RHO_P + RHO_Q, 0.0)
X_C = (RHO_P, 0.0)
N = (1.0, 0.0)
T = perp(N)
R_P = add(X_C, X_P, -1.0)  # lever arms r = x^c - x
R_Q = add(X_C, X_Q, -1.0)


def reconstruct(y):
    """Closed-form inverse (Type 3 rolling, Option C rigid coordinates), 2D."""
    d_n, d_t, u3, wx, wy, d_omega = y
    d = add(scale(N, d_n), scale(T, d_t))  # du^def
    # dth^rel from Type 3: dth^rel = (kp + kq) u3 + (kp - kq)/2 d_t
    w = (KAPPA_P + KAPPA_Q) * u3 + 0.5 * (KAPPA_P - KAPPA_Q) * d_t
    dth_p = d_omega - 0.5 * w
    dth_q = d_omega + 0.5 * w
    dw_c = (wx, wy)
    du_p = add(add(dw_c, d, -0.5), perp(R_P), -dth_p)
    du_q = add(add(dw_c, d, 0.5), perp(R_Q), -dth_q)
    return du_p, du_q, dth_p, dth_q


def decompose(m):
    """Forward map y = T m (2D), for the self-check."""
    du_p, du_q, dth_p, dth_q = m
    dv_p = add(du_p, perp(R_P), dth_p)
    dv_q = add(du_q, perp(R_Q), dth_q)
    d = add(dv_q, dv_p, -1.0)
    d_n, d_t = dot(d, N), dot(d, T)
    w = dth_q - dth_p
    u3 = (w + 0.5 * (KAPPA_Q - KAPPA_P) * d_t) / (KAPPA_P + KAPPA_Q)
    dw_c = scale(add(dv_p, dv_q), 0.5)
    return [d_n, d_t, u3, dw_c[0], dw_c[1], 0.5 * (dth_p + dth_q)]


MODES = [
    ("normal deformation $d_n$", "$y_0$: the disks separate\n(negative: they approach)"),
    ("sliding $d_t$", "$y_1$: tangential deformation; with\nunequal radii the disks also counter-rotate\nso that Type 3 rolling stays zero"),
    ("rolling, Type 3 $u_3$", "$y_2$: counter-rotation about the contact;\nthe contact point moves along both\nsurfaces (dark tick)"),
    ("rigid translation $dw_{c,x}$", "$y_3$: common translation along $n$"),
    ("rigid translation $dw_{c,y}$", "$y_4$: common translation along $t$"),
    ("rigid rotation $d\\Omega$", "$y_5$: common rotation about\nthe contact point"),
]

EPS_LEN = 0.22  # display scale for the length-unit modes
EPS_ROT = 0.22  # display scale for the rotation mode (rad)
COL_P, COL_Q = "#1f77b4", "#d95f02"


def moved(point, ref, du, dth):
    """Finite rigid-body display of a small motion: translate the reference point by du,
    rotate the body about it by dth (exact rotation so the outline stays a circle)."""
    c, s = math.cos(dth), math.sin(dth)
    rel = add(point, ref, -1.0)
    rot = (c * rel[0] - s * rel[1], s * rel[0] + c * rel[1])
    return add(add(ref, du), rot)


def draw_disk(ax, centre, radius, spoke_end, colour, ghost):
    ax.add_patch(Circle(centre, radius, fill=not ghost, lw=1.0 if ghost else 1.6,
                        ec="0.6" if ghost else colour, fc=(colour + "33") if not ghost else "none",
                        ls="--" if ghost else "-", zorder=1 if ghost else 2))
    ax.plot([centre[0], spoke_end[0]], [centre[1], spoke_end[1]],
            color="0.6" if ghost else colour, lw=1.0 if ghost else 1.6, zorder=3)
    ax.plot(*centre, marker="+", color="0.5" if ghost else colour, ms=7, zorder=3)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    fig, axes = plt.subplots(2, 3, figsize=(12.5, 9.0))
    for k, (ax, (title, caption)) in enumerate(zip(axes.flat, MODES)):
        y = [0.0] * 6
        y[k] = 1.0
        m = reconstruct(y)
        back = decompose(m)
        assert max(abs(a - b) for a, b in zip(back, y)) < 1e-12, (k, back)
        eps = EPS_ROT if k == 5 else EPS_LEN
        du_p, du_q = scale(m[0], eps), scale(m[1], eps)
        dth_p, dth_q = eps * m[2], eps * m[3]

        # before: ghosts, with the spoke to the material point at the contact
        draw_disk(ax, X_P, RHO_P, X_C, COL_P, ghost=True)
        draw_disk(ax, X_Q, RHO_Q, X_C, COL_Q, ghost=True)
        # after
        cp, cq = add(X_P, du_p), add(X_Q, du_q)
        mp = moved(X_C, X_P, du_p, dth_p)
        mq = moved(X_C, X_Q, du_q, dth_q)
        draw_disk(ax, cp, RHO_P, mp, COL_P, ghost=False)
        draw_disk(ax, cq, RHO_Q, mq, COL_Q, ghost=False)
        # material points that were in contact: dots, with the arrow of their motion
        for start, end, col in ((X_C, mp, COL_P), (X_C, mq, COL_Q)):
            ax.plot(*end, "o", color=col, ms=5, zorder=4)
            if math.dist(start, end) > 0.02:
                ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=11,
                                             color=col, lw=1.2, zorder=4))
        ax.plot(*X_C, "o", color="k", ms=4, zorder=5)
        if k == 2:  # Type 3: new contact point = old one moved by the mean travel (+ rigid part)
            u3 = EPS_LEN * 1.0
            new_c = add(X_C, T, u3)
            ax.plot([new_c[0] - 0.12, new_c[0] + 0.12], [new_c[1], new_c[1]], color="0.25", lw=2,
                    zorder=5)
            ax.annotate("new contact\npoint", new_c, xytext=(1.45, 0.95), fontsize=9,
                        arrowprops=dict(arrowstyle="-", color="0.4", lw=0.8))
        if k == 0:  # the contact frame
            o = (-1.2, -1.15)
            for vec, lab in ((N, "$n$"), (T, "$t$")):
                ax.add_patch(FancyArrowPatch(o, add(o, vec, 0.4), arrowstyle="-|>",
                                             mutation_scale=10, color="k", lw=1.0))
                ax.text(*add(o, vec, 0.5), lab, ha="center", va="center", fontsize=10)
        ax.set_title(title, fontsize=12)
        ax.text(0.5, -0.02, caption, transform=ax.transAxes, ha="center", va="top", fontsize=9.5)
        ax.set_aspect("equal")
        ax.set_xlim(-1.35, 2.55)
        ax.set_ylim(-1.35, 1.3)
        ax.axis("off")
    fig.suptitle("Pure modes of the 2D decomposition (Type 3 rolling, Option C rigid part)\n"
                 f"disk p (blue, radius {RHO_P:g}) and disk q (orange, radius {RHO_Q:g}); "
                 "grey dashed: before, colour: after (scaled for visibility)\n"
                 "spokes and dots: the material points that were at the contact point (black)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0.0, 1, 0.95), h_pad=4.0)
    out = os.path.join(here, "modes_2d.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
