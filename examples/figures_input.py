"""The input of plot_figures.py: one DEM run folder (history.csv, state_<label>.json,
contacts_<label>.csv, particles_<label>.csv, as written by the driver and
examples/dem/analysis.hpp) read and checked, with a clear error for a missing file or column;
and the per-contact quantities the figures share (the finite Type 3 rates, the orientation of
the contact normal: see plot_figures.py's docstring for its convention)."""
import csv
import glob
import json
import os
import sys


def die(msg):
    print("plot_figures.py: error: " + msg, file=sys.stderr)
    sys.exit(1)


try:
    import numpy as np
except ImportError as exc:  # pragma: no cover
    die("needs numpy and matplotlib: run with Debian's /usr/bin/python3 "
        "(apt-get install python3-matplotlib); " + str(exc))

STATE_ORDER = {"zero": 0, "peak": 1, "steady": 2}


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
