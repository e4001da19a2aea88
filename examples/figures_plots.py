"""The figures of plot_figures.py (matplotlib, Agg): Fig. 3 (q/p0 and volume change against
strain, one run or 2D and 3D together), Fig. 4a (histogram of the Type 3 rolling rate at the
peak), Fig. 4b (rate against the orientation of the contact normal) and Fig. 5 (2D: Type 3
rolling vectors in a sub-region of ~400 disks), each written to a PNG."""
import math

from figures_input import die, orientation_deg, rate_of, read_csv
from figures_statistics import orientation_bin_means, orientation_edges

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    import numpy as np
except ImportError as exc:  # pragma: no cover
    die("needs numpy and matplotlib: run with Debian's /usr/bin/python3 "
        "(apt-get install python3-matplotlib); " + str(exc))

STATE_COLOR = {"zero": "tab:blue", "peak": "tab:red", "steady": "tab:green"}
RATE = r"$|d\mathbf{u}^{\mathrm{roll},3}|\,/\,(\bar{D}\,|d\varepsilon|)$"
DDE = r"$\bar{D}\,|d\varepsilon|$"


def mark_states(ax, run, key):
    """Dots at the measured states (q from the state metadata, volume interpolated)."""
    h = run["history"]
    xs = -h["strain"]
    order = np.argsort(xs)
    for s in run["states"]:
        x = -s["strain"]
        if key == "q":
            y = s.get("q_over_p0", np.nan)
        else:
            y = np.interp(x, xs[order], h["vol_strain"][order])
        ax.plot([x], [y], "o", color=STATE_COLOR.get(s["label"], "k"), ms=6, zorder=5,
                label=s["label"] if key == "q" else None)


def fig3(runs, path, title):
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 6.4))
    for run in runs:
        h = run["history"]
        lab = "%dD (%s)" % (run["dim"], "disks" if run["dim"] == 2 else "spheres")
        style = "-" if run["dim"] == 2 else "--"
        a1.plot(-h["strain"], h["q_over_p0"], style, color="k", lw=1.2, label=lab)
        a2.plot(-h["strain"], h["vol_strain"], style, color="k", lw=1.2, label=lab)
        if len(runs) == 1:
            mark_states(a1, run, "q")
            mark_states(a2, run, "v")
    a1.set_ylabel("deviator stress  q / p0")
    a2.set_ylabel("volumetric strain  V/V0 - 1  (dilation > 0)")
    a2.set_xlabel("vertical strain  -eps_22  (compression)")
    a1.grid(alpha=0.3)
    a2.grid(alpha=0.3)
    a1.legend(loc="best", fontsize=8)
    a1.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig4a(run, path):
    peak = next(s for s in run["states"] if s["label"] == "peak")
    r = rate_of(peak)
    if r.size == 0:
        die("no valid Type 3 rolling rates in " + peak["contacts_csv"])
    top = 20.0
    bins = np.arange(0.0, top + 0.5, 0.5)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    w = np.full(r.size, 100.0 / r.size)
    ax.hist(np.minimum(r, top - 1e-9), bins=bins, weights=w, color=STATE_COLOR["peak"],
            alpha=0.75, label="peak (strain %.4f)" % peak["strain"])
    for s in run["states"]:
        if s["label"] != "steady":  # zero strain: ~all contacts in the first bin (see the table)
            continue
        rs = rate_of(s)
        if rs.size:
            ax.hist(np.minimum(rs, top - 1e-9), bins=bins, weights=np.full(rs.size, 100.0 / rs.size),
                    histtype="step", lw=1.2, color=STATE_COLOR.get(s["label"], "k"),
                    label="%s (strain %.4f)" % (s["label"], s["strain"]))
    fast = 100.0 * np.mean(r > 5.0)
    slow = 100.0 * np.mean(r < 0.5)
    ax.axvline(5.0, color="k", lw=0.8, ls=":")
    ax.axvline(0.5, color="k", lw=0.8, ls=":")
    paper = "(paper, 2D peak: ≈17% and <33%)\n" if run["dim"] == 2 else ""
    ax.text(0.97, 0.70, "peak: %d contacts\n%.1f%% faster than 5 %s\n%.1f%% slower than 0.5 %s\n"
            "%slast bin: ≥ %g" % (r.size, fast, DDE, slow, DDE, paper, top),
            transform=ax.transAxes, ha="right", va="top", fontsize=8,
            bbox=dict(fc="white", ec="0.7"))
    ax.set_xlabel("Type 3 rolling rate  " + RATE)
    ax.set_ylabel("contacts (%)")
    ax.set_title("Rolling rates at the peak state (%dD)" % run["dim"])
    ax.legend(loc="upper right", fontsize=8)
    ax.set_xlim(0, top)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig4b(run, path):
    dim = run["dim"]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    edges = orientation_edges(dim)
    top = float(edges[-1])
    centres = 0.5 * (edges[1:] + edges[:-1])
    floor = 1e-3
    for s in run["states"]:
        c = s["contacts"]
        ok = np.isfinite(c["type3_rate"])
        beta = orientation_deg(c, dim)[ok]
        r = c["type3_rate"][ok]
        if r.size == 0:
            continue
        col = STATE_COLOR.get(s["label"], "k")
        if s["label"] == "peak":
            ax.scatter(beta, np.maximum(r, floor), s=5, color=col, alpha=0.35, lw=0,
                       label="peak, each contact")
        mean = orientation_bin_means(beta, r, edges)[0]
        ax.plot(centres, mean, "-o", ms=3, color=col, lw=1.5, label="%s, mean per bin" % s["label"])
    ax.set_yscale("log")
    ax.set_xlim(0, top)
    ax.set_xticks(np.arange(0, top + 1, 30 if dim == 2 else 15))
    ax.set_xlabel("contact orientation β (deg) " +
                  ("= atan2(n·e2, n·e1), from the horizontal" if dim == 2
                   else "= elevation of n above the horizontal plane"))
    ax.set_ylabel(RATE + "   (log; < %g drawn at %g)" % (floor, floor))
    ax.set_title("Rolling rate against contact orientation (%dD)" % dim)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="lower right", markerscale=3)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def fig5(run, path, target=400):
    peak = next(s for s in run["states"] if s["label"] == "peak")
    p = read_csv(peak["particles_csv"], ("x_x", "x_y", "radius"))
    c = peak["contacts"]
    x, y, rad = p["x_x"], p["x_y"], p["radius"]
    n = x.size
    if n == 0:
        die("no particles in " + peak["particles_csv"])
    x0, x1, y0, y1 = x.min(), x.max(), y.min(), y.max()
    side = math.sqrt(min(1.0, target / n) * (x1 - x0) * (y1 - y0))
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    lo_x, hi_x, lo_y, hi_y = cx - side / 2, cx + side / 2, cy - side / 2, cy + side / 2
    inside = (x > lo_x) & (x < hi_x) & (y > lo_y) & (y < hi_y)
    near = (x + rad > lo_x) & (x - rad < hi_x) & (y + rad > lo_y) & (y - rad < hi_y)
    dbar = float(peak["mean_diameter"])
    ok = np.isfinite(c["type3_x"])
    sel = ok & (c["xc_x"] > lo_x) & (c["xc_x"] < hi_x) & (c["xc_y"] > lo_y) & (c["xc_y"] < hi_y)
    scale_den = dbar * abs(float(peak["d_eps"]))
    u, v = c["type3_x"][sel] / scale_den, c["type3_y"][sel] / scale_den  # in units of D̄ |dε|
    mag = np.hypot(u, v)
    ref = float(np.percentile(mag, 95)) if mag.size else 1.0
    ref = ref if ref > 0 else 1.0
    k = 0.8 * dbar / ref  # the 95th percentile arrow is 0.8 D̄ long
    fig, ax = plt.subplots(figsize=(7.2, 7.2))
    circles = [Circle((xi, yi), ri) for xi, yi, ri in zip(x[near], y[near], rad[near])]
    ax.add_collection(PatchCollection(circles, facecolor="0.93", edgecolor="0.45", lw=0.5))
    arrows = ax.quiver(c["xc_x"][sel], c["xc_y"][sel], u, v, angles="xy", scale_units="xy",
                       scale=1.0 / k, color="tab:red", width=0.0025, headwidth=4, zorder=3)
    key_len = float("%.2g" % (ref / 2))
    ax.quiverkey(arrows, X=0.03, Y=1.015, U=key_len, coordinates="axes", labelpos="E",
                 label="%g %s  (Type 3 rolling vector at the contact point)" % (key_len, DDE),
                 fontproperties={"size": 8})
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(lo_y, hi_y)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title("Type 3 rolling at the peak state (strain %.4f): %d disks, %d contacts"
                 % (peak["strain"], int(inside.sum()), int(sel.sum())), fontsize=10, pad=18)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
