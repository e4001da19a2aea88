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
# The work is in the modules beside this script: figures_input.py (a run folder read and
# checked), figures_statistics.py (the numbers, from arrays), figures_plots.py (the PNGs),
# figures_summaries.py (the text and CSV files).
import glob
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from figures_input import die, load_run  # noqa: E402
from figures_plots import fig3, fig4a, fig4b, fig5  # noqa: E402
# test_plot_figures.py checks these as plot_figures.<name>
from figures_statistics import (imbalance_summary, orientation_bin_means,  # noqa: E402,F401
                                orientation_edges, rolling_coherence)
from figures_summaries import (rolling_around_particles, write_history_summary,  # noqa: E402
                               write_orientation_bins)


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
