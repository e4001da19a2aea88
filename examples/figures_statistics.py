"""The numbers behind the figures of plot_figures.py, from arrays (numpy only, no files):
the orientation bins of Fig. 4b, the rolling coherence around particles of Fig. 5 with its
random-sign null model, and the force-imbalance summary of history.csv. Checked on hand-made
data by test_plot_figures.py."""
import numpy as np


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

def imbalance_summary(strain, imbalance):
    """Force imbalance over the loading rows of history.csv (in order of strain): the median
    over all rows and over the first and last tenth of them."""
    order = np.argsort(-np.asarray(strain), kind="stable")  # strain falls from 0
    imb = np.asarray(imbalance)[order]
    tenth = max(1, imb.size // 10)
    return {"median": float(np.median(imb)), "first_tenth": float(np.median(imb[:tenth])),
            "last_tenth": float(np.median(imb[-tenth:]))}
