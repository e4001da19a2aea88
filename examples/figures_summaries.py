"""The text and CSV outputs of plot_figures.py beside the figures: fig5_stats.txt (2D: the
seed's Fig. 5 claim in numbers), orientation_bins.csv (the numbers behind Fig. 4b) and
history_summary.csv (the numbers drawn from history.csv), 10 significant digits."""
import csv
import os

import numpy as np

from figures_input import die, orientation_deg, read_csv
from figures_statistics import imbalance_summary, orientation_bin_means, orientation_edges, rolling_coherence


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
