"""The data side of docs/check_reproduction.py: the seed paper's values, the committed results
in docs/results (Results), printed numbers compared at their printed precision (Checker).
Standard library only."""
import csv
import os
import re
from decimal import ROUND_HALF_EVEN, Decimal

# The seed paper's values used by our text (Tables 1 and 2 of Kuhn & Bagi): zero, peak, steady.
PAPER = {
    "2d": {"strain": (0, 0.003, 0.549), "contacts": (20640, 17460, 15960), "effective_particles": (10120, 9860, 9720),
           "coordination": (3.82, 3.23, 2.95), "effective_coordination": (4.08, 3.54, 3.29),
           "void_ratio": (0.1727, 0.1727, 0.2362), "type3_abs_mean": (0.0013, 0.014, 0.059),
           "type3_mean_mag": (0.26, 2.74, 14.8), "type3_std_mag": (0.23, 4.08, 31.2)},
    "3d": {"strain": (0, 0.003, 0.549), "contacts": (11410, 8330, 8210), "effective_particles": (3700, 3550, 3660),
           "coordination": (5.57, 4.06, 4.01), "effective_coordination": (6.17, 4.69, 4.49),
           "void_ratio": (0.509, 0.515, 0.693), "type3_abs_mean": (0.0009, 0.066, 0.051),
           "type3_mean_mag": (0.24, 5.05, 11.2), "type3_std_mag": (0.15, 7.08, 10.1),
           "twist_abs_mean": (0.006, 0.214, 0.147), "twist_mean_mag": (0.56, 12.2, 27.5),
           "twist_std_mag": (0.50, 22.4, 31.7), "type1_abs_mean": (0.003, 0.300, 0.319),
           "type1_mean_mag": (0.98, 20.8, 46.2), "type1_std_mag": (0.67, 31.6, 44.3)},
}
PAPER_IMBALANCE = 4e-4  # "below 4x10^-4 of the mean contact force"

STUDIES = {  # column / file prefix -> dimension
    "seed-2d": "2d", "seed-2d_rate5e-4": "2d", "seed-3d": "3d", "seed-3d_rate1e-3": "3d"}
STATES = ("zero", "peak", "steady")


class Failure(Exception):
    pass


# ---- numbers -------------------------------------------------------------------------------


def parse(text):
    """A printed number: (Decimal value, number of decimals). Accepts −, thousands commas, %."""
    t = text.strip().replace("−", "-").replace(",", "").replace("%", "").replace("+", "").strip()
    if not re.fullmatch(r"-?\d+(\.\d+)?", t):
        raise ValueError("not a number: %r" % text)
    dec = len(t.split(".")[1]) if "." in t else 0
    return Decimal(t), dec


def rounded(value, dec):
    q = Decimal(1).scaleb(-dec)
    return Decimal(repr(float(value))).quantize(q, rounding=ROUND_HALF_EVEN)


def same(printed, value, scale=1.0):
    """Does the printed number equal value·scale at its printed precision?"""
    p, dec = parse(printed)
    return rounded(value * scale, dec) == p


def show(value, printed, scale=1.0):
    """The data value at the printed precision, plus 4 more digits."""
    _, dec = parse(printed)
    return "%s (%.*f)" % (rounded(value * scale, dec), dec + 4, value * scale)


# ---- data ----------------------------------------------------------------------------------
class Results:
    def __init__(self, folder):
        self.folder = folder
        self._cache = {}

    def path(self, name):
        return os.path.join(self.folder, name)

    def _read(self, name):
        if name not in self._cache:
            p = self.path(name)
            if not os.path.isfile(p):
                raise Failure("missing data file %s (regenerate it with docs/reproduce.sh)" % p)
            with open(p, newline="") as f:
                self._cache[name] = list(csv.reader(f))
        return self._cache[name]

    def table(self, study, key):
        """The driver's table.csv row `key` as (zero, peak, steady) floats."""
        for row in self._read(study + "_table.csv")[1:]:
            if row[0] == key:
                return tuple(float(v) for v in row[2:5])
        raise Failure("%s_table.csv has no row %s" % (study, key))

    def states(self, study, column):
        rows = self._read(study + "_states.csv")
        k = rows[0].index(column)
        return tuple(float(r[k]) for r in rows[1:4])

    def history(self, study, key):
        for row in self._read(study + "_history_summary.csv")[1:]:
            if row[0] == key:
                return float(row[1])
        raise Failure("%s_history_summary.csv has no key %s" % (study, key))

    def bins(self, study):
        rows = self._read(study + "_orientation_bins.csv")
        k = rows[0].index("ratio_to_state_mean")
        return [float(r[k]) for r in rows[1:] if r[k] not in ("", "nan")]

    def fig5(self, study):
        """The numbers of fig5_stats.txt written by examples/plot_figures.py."""
        key = study + "_fig5_stats.txt"
        if key not in self._cache:
            p = self.path(key)
            if not os.path.isfile(p):
                raise Failure("missing data file %s" % p)
            text = open(p).read()
            pats = {
                "share_top": r"10% most active particles: ([\d.]+)%",
                "coherence_top": r"mean over the 10% most active: ([\d.]+) \(random signs: ([\d.]+) \+- ([\d.]+)\)",
                "coherence_all": r"contacts: ([\d.]+) \(random signs: ([\d.]+) \+- ([\d.]+)\)",
                "coherent_top": r"coherence > 0.9: ([\d.]+)% \(random signs: ([\d.]+)%\)",
            }
            d = {}
            for name, pat in pats.items():
                m = re.search(pat, text)
                if not m:
                    raise Failure("%s: no line matching %r" % (p, pat))
                d[name] = [float(g) for g in m.groups()]
            self._cache[key] = {
                "share_top": d["share_top"][0], "coherence_top": d["coherence_top"][0],
                "null_top": d["coherence_top"][1], "null_top_std": d["coherence_top"][2],
                "coherence_all": d["coherence_all"][0], "null_all": d["coherence_all"][1],
                "coherent_top": d["coherent_top"][0], "null_coherent_top": d["coherent_top"][1]}
        return self._cache[key]



class Checker:
    def __init__(self, doc, res):
        self.doc, self.res = doc, res
        self.failures, self.checked = [], 0

    def fail(self, where, printed, data):
        self.failures.append("%s: printed %s, data %s" % (where, printed, data))

    def eq(self, where, printed, value, scale=1.0):
        self.checked += 1
        try:
            ok = same(printed, value, scale)
        except ValueError:
            self.fail(where, repr(printed), "(not a number)")
            return
        if not ok:
            self.fail(where, printed, show(value, printed, scale))

    def le(self, where, printed, value, scale=1.0):
        """A printed bound 'at most X': value·scale, rounded as printed, must not exceed X."""
        self.checked += 1
        p, dec = parse(printed)
        if rounded(abs(value) * scale, dec) > p:
            self.fail(where, "≤ " + printed, show(abs(value), printed, scale))

    def guard(self, where, fn):
        try:
            fn()
        except Failure as exc:
            self.failures.append("%s: %s" % (where, exc))
