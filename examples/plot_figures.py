#!/usr/bin/python3
"""Figures 3-5 of the seed paper (Kuhn & Bagi, particle rolling) from a DEM output folder.

Usage:  /usr/bin/python3 examples/plot_figures.py OUT_DIR
        /usr/bin/python3 examples/plot_figures.py --fig3 PNG RUN_DIR [RUN_DIR ...]

OUT_DIR is either one run folder (with history.csv, state_<label>.json, contacts_<label>.csv,
particles_<label>.csv, as written by the DEM driver and examples/dem/analysis.hpp), or a folder
with such run folders in 2d/ and/or 3d/ (the driver's --out). Each run folder gets:

  fig3_stress_volume.png          q/p0 and volumetric strain against vertical strain (-strain)
  fig4a_rolling_histogram_peak.png   histogram of |Type 3 rolling| / (D-bar |d eps|) at the peak
  fig4b_rolling_vs_orientation.png   rolling rate against the orientation of the contact normal
  fig5_rolling_arrows_peak.png    (2D only) Type 3 rolling vectors in a sub-region of ~400 disks
  fig5_stats.txt                  (2D only) the paper's Fig. 5 claim in numbers: is rolling
                                  concentrated around a few particles, with one sense around each?
  orientation_bins.csv            the numbers behind Fig. 4b: per state, the mean rate in each of
                                  18 orientation bins and its ratio to the state's overall mean
  history_summary.csv             the numbers drawn from history.csv: force imbalance over the
                                  loading (median, first and last tenth), final volume change,
                                  peak q/p0

and a parent folder with 2d/ and 3d/ also gets a combined fig3_stress_volume.png (as the paper).
With --fig3, only the combined Fig. 3 of the given run folders is written, to PNG (the 2D and
3D runs of the seed study live in separate output folders).

Conventions: strain is negative in compression, plotted as -strain; vol_strain = V/V0 - 1
(dilation > 0). The orientation angle beta of a contact normal n is measured from the
horizontal axis e1 (the seed prints beta = arccos(n.e2), which is measured from the vertical,
docs/theory.md section 12, item 10): in 2D beta = atan2(n2, n1) folded into [0, 180) deg (n and
-n describe the same contact); in 3D beta is the elevation of n above the horizontal plane,
arcsin(|n3|), 0-90 deg.
Needs Debian's python3-matplotlib (the pyenv python3 on PATH has no matplotlib).
"""
import csv
import glob
import json
import math
import os
import sys


def die(msg):
    print("plot_figures.py: error: " + msg, file=sys.stderr)
    sys.exit(1)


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

STATE_ORDER = {"zero": 0, "peak": 1, "steady": 2}
STATE_COLOR = {"zero": "tab:blue", "peak": "tab:red", "steady": "tab:green"}
RATE = r"$|d\mathbf{u}^{\mathrm{roll},3}|\,/\,(\bar{D}\,|d\varepsilon|)$"
DDE = r"$\bar{D}\,|d\varepsilon|$"


def read_csv(path, required=()):
    """A CSV file as a dict of numpy float arrays (non-numeric columns kept as str arrays)."""
    if not os.path.isfile(path):
        die("missing file " + path)
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            die("empty file " + path)
        rows = [r for r in reader if r]
    missing = [c for c in required if c not in header]
    if missing:
        die("%s lacks column(s) %s (has: %s)" % (path, ", ".join(missing), ", ".join(header)))
    cols = {}
    for k, name in enumerate(header):
        vals = [r[k] if k < len(r) else "" for r in rows]
        try:
            cols[name] = np.array([float(v) if v not in ("", "nan") else np.nan for v in vals])
        except ValueError:
            cols[name] = np.array(vals)
    cols["_n"] = len(rows)
    return cols


def load_run(run_dir):
    """Checks and loads one run folder: history, states (sorted zero, peak, steady), contacts."""
    problems = []
    hist_path = os.path.join(run_dir, "history.csv")
    if not os.path.isfile(hist_path):
        problems.append(hist_path + " (written by the DEM driver)")
    state_files = sorted(glob.glob(os.path.join(run_dir, "state_*.json")))
    if not state_files:
        problems.append(os.path.join(run_dir, "state_<label>.json") +
                        " (written by analyse_state in examples/dem/analysis.hpp)")
    states = []
    for path in state_files:
        try:
            with open(path) as f:
                meta = json.load(f)
        except (OSError, ValueError) as exc:
            die("cannot read %s: %s" % (path, exc))
        for key in ("label", "dim", "strain", "d_eps", "mean_diameter"):
            if key not in meta:
                die("%s lacks '%s'" % (path, key))
        meta["contacts_csv"] = os.path.join(run_dir, "contacts_%s.csv" % meta["label"])
        meta["particles_csv"] = os.path.join(run_dir, "particles_%s.csv" % meta["label"])
        for key in ("contacts_csv", "particles_csv"):
            if not os.path.isfile(meta[key]):
                problems.append(meta[key])
        states.append(meta)
    if states and not any(s["label"] == "peak" for s in states):
        problems.append(os.path.join(run_dir, "state_peak.json") + " (the peak state)")
    if problems:
        die("missing file(s):\n  " + "\n  ".join(problems))
    dims = {int(s["dim"]) for s in states}
    if len(dims) != 1:
        die("%s mixes dimensions %s" % (run_dir, sorted(dims)))
    dim = dims.pop()
    history = read_csv(hist_path, ("strain", "q_over_p0", "vol_strain"))
    if history["_n"] < 2:
        die(hist_path + " has fewer than 2 rows")
    states.sort(key=lambda s: (STATE_ORDER.get(s["label"], 9), -s["strain"]))
    ax = "xyz"[:dim]
    need = ["n_" + a for a in ax] + ["xc_" + a for a in ax] + ["type3_" + a for a in ax]
    need += ["type3_rate", "status"]
    for s in states:
        s["contacts"] = read_csv(s["contacts_csv"], need)
    return {"dir": run_dir, "dim": dim, "history": history, "states": states}


def rate_of(state):
    r = state["contacts"]["type3_rate"]
    return r[np.isfinite(r)]


def orientation_deg(c, dim):
    """Angle of the contact normal from the horizontal (see the module docstring)."""
    if dim == 2:
        beta = np.degrees(np.arctan2(c["n_y"], c["n_x"]))
        return np.mod(beta, 180.0)
    return np.degrees(np.arcsin(np.clip(np.abs(c["n_z"]), 0.0, 1.0)))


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


def orientation_edges(dim, nbins=18):
    """Bin edges of Fig. 4b: 0-180 deg in 2D, 0-90 deg in 3D (see orientation_deg)."""
    return np.linspace(0.0, 90.0 if dim == 3 else 180.0, nbins + 1)


def orientation_bin_means(beta, rate, edges):
    """Mean rate and contact count in each orientation bin (beta in the last bin's upper edge
    joins the last bin). Empty bins give nan."""
    nb = len(edges) - 1
    idx = np.clip(np.digitize(beta, edges) - 1, 0, nb - 1)
    mean = np.array([rate[idx == k].mean() if np.any(idx == k) else np.nan for k in range(nb)])
    count = np.array([int(np.sum(idx == k)) for k in range(nb)])
    return mean, count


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


def rolling_coherence(i, j, g, shuffles=20, seed=20261212):
    """The statistics of rolling_around_particles from arrays: contact k joins particles i[k]
    and j[k] (normal from i to j) with signed tangential rolling g[k] = n x u. Returns a dict:
    effective (particles with >= 2 contacts), share_top (share of the activity of the 10 %
    most active of them), coherence_top / coherence_all (mean coherence over those / over all
    effective), coherent_top (fraction of the top ones with coherence > 0.9), and the random-
    sign null model: null_top, null_top_std, null_all, null_all_std (over `shuffles` seeded
    draws) and null_coherent_top (one further seeded draw)."""
    n = int(max(i.max(), j.max())) + 1
    deg = np.bincount(i, minlength=n) + np.bincount(j, minlength=n)
    act = np.bincount(i, np.abs(g), n) + np.bincount(j, np.abs(g), n)

    def coherence(gs):
        net = np.bincount(i, gs, n) - np.bincount(j, gs, n)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(act > 0, np.abs(net) / act, np.nan)

    eff = deg >= 2
    order = np.argsort(-np.where(eff, act, -1.0))
    top = order[: max(1, int(0.1 * eff.sum()))]
    coh = coherence(g)
    rng = np.random.default_rng(seed)
    null_top, null_all = [], []
    for _ in range(shuffles):
        cn = coherence(np.abs(g) * rng.choice([-1.0, 1.0], size=g.size))
        null_top.append(np.nanmean(cn[top]))
        null_all.append(np.nanmean(cn[eff]))
    one = coherence(np.abs(g) * np.random.default_rng(seed + 1).choice([-1.0, 1.0], size=g.size))
    return {
        "effective": int(eff.sum()),
        "share_top": act[top].sum() / act[eff].sum(),
        "coherence_top": float(np.nanmean(coh[top])),
        "coherence_all": float(np.nanmean(coh[eff])),
        "coherent_top": float(np.mean(coh[top] > 0.9)),
        "null_top": float(np.mean(null_top)), "null_top_std": float(np.std(null_top)),
        "null_all": float(np.mean(null_all)), "null_all_std": float(np.std(null_all)),
        "null_coherent_top": float(np.mean(one[top] > 0.9)),
    }


def rolling_around_particles(run, shuffles=20, seed=20261212):
    """Fig. 5 of the seed in numbers (2D, peak state). Each contact's Type 3 rolling vector u is
    tangential for disks; g = n x u (scalar) is its sense around particle i (n from i to j) and
    -g its sense around j. For a particle p, A_p = sum |g| is its rolling activity and
    C_p = |sum of its signed g| / A_p in [0, 1] the coherence of the sense (1: all clockwise or
    all counter-clockwise). The null model keeps every |g| and draws each contact's sign at
    random (seeded), which gives the coherence expected without any organisation."""
    peak = next(s for s in run["states"] if s["label"] == "peak")
    c = read_csv(peak["contacts_csv"], ("i", "j", "n_x", "n_y", "type3_x", "type3_y"))
    ok = np.isfinite(c["type3_x"]) & np.isfinite(c["type3_y"])
    i, j = c["i"][ok].astype(int), c["j"][ok].astype(int)
    g = c["n_x"][ok] * c["type3_y"][ok] - c["n_y"][ok] * c["type3_x"][ok]
    if g.size == 0:
        die("no valid Type 3 rolling vectors in " + peak["contacts_csv"])
    st = rolling_coherence(i, j, g, shuffles, seed)
    eff_count = st["effective"]
    lines = [
        "Seed Fig. 5 in numbers: %dD peak state (strain %.4f), %d contacts, %d particles with >= 2"
        % (run["dim"], peak["strain"], g.size, eff_count),
        "share of the total rolling activity carried by the 10%% most active particles: %.1f%%"
        " (equal activity would give 10%%)" % (100 * st["share_top"]),
        "coherence of the rolling sense around a particle, mean over the 10%% most active: %.3f"
        " (random signs: %.3f +- %.3f)" % (st["coherence_top"], st["null_top"], st["null_top_std"]),
        "the same over all particles with >= 2 contacts: %.3f (random signs: %.3f +- %.3f)"
        % (st["coherence_all"], st["null_all"], st["null_all_std"]),
        "fraction of the 10%% most active particles with coherence > 0.9: %.1f%% (random signs: %.1f%%)"
        % (100 * st["coherent_top"], 100 * st["null_coherent_top"]),
    ]
    path = os.path.join(run["dir"], "fig5_stats.txt")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return path


def fmt(v):
    """A number for the summary files: 10 significant digits (as the driver's CSVs)."""
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return "%.10g" % v


def write_key_values(path, rows, header=("key", "value", "meaning")):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for row in rows:
            w.writerow(row)


def orientation_table(run):
    """Rows (state, bin_lo, bin_hi, contacts, mean_rate, ratio_to_state_mean) of Fig. 4b."""
    edges = orientation_edges(run["dim"])
    rows = []
    for s in run["states"]:
        c = s["contacts"]
        ok = np.isfinite(c["type3_rate"])
        beta = orientation_deg(c, run["dim"])[ok]
        r = c["type3_rate"][ok]
        if r.size == 0:
            continue
        mean, count = orientation_bin_means(beta, r, edges)
        overall = r.mean()
        for k in range(len(mean)):
            rows.append((s["label"], edges[k], edges[k + 1], count[k], mean[k], mean[k] / overall))
    return rows


def write_orientation_bins(run):
    path = os.path.join(run["dir"], "orientation_bins.csv")
    rows = [(st, fmt(lo), fmt(hi), fmt(n), fmt(m), fmt(q)) for st, lo, hi, n, m, q in orientation_table(run)]
    write_key_values(path, rows, ("state", "beta_lo_deg", "beta_hi_deg", "contacts",
                                  "mean_type3_rate", "ratio_to_state_mean"))
    return path


def imbalance_summary(strain, imbalance):
    """Force imbalance over the loading rows of history.csv (in order of strain): the median
    over all rows and over the first and last tenth of them."""
    order = np.argsort(-np.asarray(strain), kind="stable")  # strain falls from 0
    imb = np.asarray(imbalance)[order]
    tenth = max(1, imb.size // 10)
    return {"median": float(np.median(imb)), "first_tenth": float(np.median(imb[:tenth])),
            "last_tenth": float(np.median(imb[-tenth:]))}


def write_history_summary(run):
    h = run["history"]
    need = ("force_imbalance", "step")
    missing = [k for k in need if k not in h]
    if missing:
        die("%s/history.csv lacks column(s) %s" % (run["dir"], ", ".join(missing)))
    imb = imbalance_summary(h["strain"], h["force_imbalance"])
    last = int(np.argmin(h["strain"]))
    top = int(np.nanargmax(h["q_over_p0"]))
    rows = [
        ("history_rows", fmt(h["_n"]), "rows of history.csv (loading)"),
        ("first_step", fmt(int(h["step"].min())), "step of the first row (start of loading)"),
        ("last_step", fmt(int(h["step"].max())), "step of the last row (end of loading)"),
        ("imbalance_median", fmt(imb["median"]), "median force imbalance over the loading"),
        ("imbalance_first_tenth", fmt(imb["first_tenth"]),
         "median over the first tenth of the rows (by strain)"),
        ("imbalance_last_tenth", fmt(imb["last_tenth"]),
         "median over the last tenth of the rows (by strain)"),
        ("final_strain", fmt(h["strain"][last]), "vertical strain of the last row"),
        ("final_vol_strain", fmt(h["vol_strain"][last]), "V/V0 - 1 at the last row"),
        ("final_q_over_p0", fmt(h["q_over_p0"][last]), "q/p0 at the last row"),
        ("max_q_over_p0", fmt(h["q_over_p0"][top]), "largest q/p0 of the rows"),
        ("strain_at_max_q", fmt(h["strain"][top]), "vertical strain of that row"),
    ]
    path = os.path.join(run["dir"], "history_summary.csv")
    write_key_values(path, rows)
    return path


def plot_run(run):
    d = run["dir"]
    out = []
    title = "%dD %s: deviator stress and volume change" % (
        run["dim"], "biaxial (disks)" if run["dim"] == 2 else "triaxial (spheres)")
    fig3([run], os.path.join(d, "fig3_stress_volume.png"), title)
    out.append("fig3_stress_volume.png")
    fig4a(run, os.path.join(d, "fig4a_rolling_histogram_peak.png"))
    out.append("fig4a_rolling_histogram_peak.png")
    fig4b(run, os.path.join(d, "fig4b_rolling_vs_orientation.png"))
    out.append("fig4b_rolling_vs_orientation.png")
    if run["dim"] == 2:
        fig5(run, os.path.join(d, "fig5_rolling_arrows_peak.png"))
        out.append("fig5_rolling_arrows_peak.png")
        rolling_around_particles(run)
        out.append("fig5_stats.txt")
    write_orientation_bins(run)
    out.append("orientation_bins.csv")
    write_history_summary(run)
    out.append("history_summary.csv")
    for name in out:
        print(os.path.join(d, name))


COMBINED_FIG3_TITLE = "Loading of 2D and 3D assemblies (cf. seed Fig. 3)"


def main(argv):
    if len(argv) >= 2 and argv[1] == "--fig3":
        if len(argv) < 4:
            die("usage: plot_figures.py --fig3 PNG RUN_DIR [RUN_DIR ...]")
        dirs = []
        for d in argv[3:]:  # a run folder, or a driver --out folder with 2d/ and/or 3d/
            subs = [os.path.join(d, s) for s in ("2d", "3d") if os.path.isdir(os.path.join(d, s))]
            dirs += [d] if os.path.isfile(os.path.join(d, "history.csv")) else subs
        if not dirs:
            die("no run folders in " + " ".join(argv[3:]))
        runs = sorted((load_run(d) for d in dirs), key=lambda r: r["dim"])
        fig3(runs, argv[2], COMBINED_FIG3_TITLE)
        print(argv[2])
        return 0
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) == 2 else 2
    top = argv[1]
    if not os.path.isdir(top):
        die("no such folder: " + top)
    if os.path.isfile(os.path.join(top, "history.csv")) or glob.glob(os.path.join(top, "state_*.json")):
        plot_run(load_run(top))
        return 0
    subs = [os.path.join(top, s) for s in ("2d", "3d") if os.path.isdir(os.path.join(top, s))]
    if not subs:
        die("%s has neither history.csv nor 2d/ or 3d/ run folders" % top)
    runs = [load_run(s) for s in subs]
    for run in runs:
        plot_run(run)
    if len(runs) > 1:
        path = os.path.join(top, "fig3_stress_volume.png")
        fig3(runs, path, COMBINED_FIG3_TITLE)
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
