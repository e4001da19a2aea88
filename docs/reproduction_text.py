"""The sentences of docs/reproduction.md that quote numbers, and how docs/check_reproduction.py
derives each of them from docs/results (TEXT, check_text). Standard library only."""
import math
import os
import re

from reproduction_data import PAPER, PAPER_IMBALANCE, STATES, STUDIES, Failure



def T(res, study, key, state):
    return res.table(study, key)[STATES.index(state)]


def rel(a, b):
    return 100.0 * (a / b - 1.0)


def exponent_2d(res):
    """Exponent k of imbalance ∝ rate^k from the 2D pair (rates 2e-3 and 5e-4, ×4)."""
    return math.log(res.history("seed-2d", "imbalance_median") /
                    res.history("seed-2d_rate5e-4", "imbalance_median")) / math.log(4.0)


def slower_needed(res):
    """How much slower than the 2D rate check the loading must be to reach the paper's imbalance."""
    return (res.history("seed-2d_rate5e-4", "imbalance_median") / PAPER_IMBALANCE) ** (1.0 / exponent_2d(res))


def steps_needed(res):
    st = res.states("seed-2d_rate5e-4", "step")
    return (st[2] - st[0]) * slower_needed(res)


def not_committed(res, studies, suffix):
    """The files of `studies` ending in `suffix` that are in docs/results after all."""
    return [s + suffix for s in studies if os.path.isfile(res.path(s + suffix))]


def vol_end(res, study):
    e = res.table(study, "void_ratio")
    return 100.0 * ((1 + e[2]) / (1 + e[0]) - 1)


def random_level(res, study, state):
    """Expected length of the mean of M randomly directed plane vectors with the measured
    magnitudes: m_rms·√(π/2)/√(2M), m_rms² = mean² + std² (rows b and c)."""
    m, sd = T(res, study, "type3_mean_mag", state), T(res, study, "type3_std_mag", state)
    return math.sqrt(m * m + sd * sd) * math.sqrt(math.pi / 2) / math.sqrt(2 * T(res, study, "contacts", state))


BINS_RUNS = ("seed-2d", "seed-3d", "seed-2d_rate5e-4", "seed-3d_rate1e-3")  # the four runs


def all_bins(res, studies):
    out = []
    for s in studies:
        out += res.bins(s)
    return out


FABRIC = ("contacts", "effective_particles", "coordination", "effective_coordination")
ROLLING_3D = ("type3_mean_mag", "twist_mean_mag", "type1_mean_mag")


def rate_change(res, keys, state, a, b):
    return [abs(rel(T(res, b, k, state), T(res, a, k, state))) for k in keys]


# (what, regex with one group per number, function(res) -> list of values, comparison)
# 'eq': equal at the printed precision; 'le': the printed number is an upper bound;
# 'range': two printed numbers, the min and the max of the values.
TEXT = [
    ("Table 1 intro: loading steps at 2e-3 (×10⁶)", r"Ours at the benchmark rate ε̇ = 2×10⁻³ \((\d\.\d)×10⁶ loading steps\)",
     lambda r: [(r.states("seed-2d", "step")[2] - r.states("seed-2d", "step")[0]) / 1e6], "eq"),
    ("Table 1 intro: loading steps at 5e-4 (×10⁶)", r"ours 4× slower\s+\((\d\.\d)×10⁶ steps\)",
     lambda r: [(r.states("seed-2d_rate5e-4", "step")[2] - r.states("seed-2d_rate5e-4", "step")[0]) / 1e6], "eq"),
    ("Table 1 note: Type 2 rows agree within (%)", r"agree within (\d+(?:\.\d+)?) %",
     lambda r: [max(abs(rel(T(r, s, "type2_" + k, st), T(r, s, "type3_" + k, st)))
                    for s in ("seed-2d", "seed-2d_rate5e-4") for k in ("abs_mean", "mean_mag", "std_mag")
                    for st in STATES)], "le"),
    ("Table 2 intro: Type 1 ≈ N × row b", r"≈ (\d+) × row b",
     lambda r: [T(r, s, "type1_mean_mag", st) / T(r, s, "type3_mean_mag", st)
                for s in ("seed-3d", "seed-3d_rate1e-3") for st in STATES], "eq"),
    ("Fig. 3: peak q/p0, disks and spheres", r"sharp peak of q/p0 \((\d\.\d\d) for disks, (\d\.\d\d) for spheres\)",
     lambda r: [T(r, "seed-2d", "q_over_p0", "peak"), T(r, "seed-3d", "q_over_p0", "peak")], "eq"),
    ("Fig. 3: peak within the first N % of strain", r"within the first (\d\.\d) % of strain",
     lambda r: [100 * abs(T(r, s, "strain", "peak")) for s in ("seed-2d", "seed-3d")], "le"),
    ("Fig. 3: steady plateaus", r"fluctuating plateau \(≈ (\d\.\d) and ≈ (\d\.\d)\)",
     lambda r: [T(r, "seed-2d", "q_over_p0", "steady"), T(r, "seed-3d", "q_over_p0", "steady")], "eq"),
    ("Fig. 3: volumetric strain at the end (%)", r"volumetric strain at the end is \+(\d\.\d) % \(disks\) and \+(\d\.\d) %",
     lambda r: [vol_end(r, "seed-2d"), vol_end(r, "seed-3d")], "eq"),
    ("Fig. 3: history summary agrees with the void ratios", r"volumetric strain at the end is \+(\d\.\d) % \(disks\) and \+(\d\.\d) %",
     lambda r: [100 * r.history("seed-2d", "final_vol_strain"), 100 * r.history("seed-3d", "final_vol_strain")], "eq"),
    ("Fig. 3: the paper's void ratios imply (%)", r"void ratios imply \+(\d\.\d) % and \+(\d+\.\d) %",
     lambda r: [100 * ((1 + PAPER["2d"]["void_ratio"][2]) / (1 + PAPER["2d"]["void_ratio"][0]) - 1),
                100 * ((1 + PAPER["3d"]["void_ratio"][2]) / (1 + PAPER["3d"]["void_ratio"][0]) - 1)], "eq"),
    ("Fig. 4: 2D peak fractions at 2e-3 (> 5, < 0.5)", r"Ours: (\d+\.\d) % and (\d+\.\d) %\s+at ε̇ = 2×10⁻³",
     lambda r: [100 * T(r, "seed-2d", "fast_fraction", "peak"), 100 * T(r, "seed-2d", "slow_fraction", "peak")], "eq"),
    ("Fig. 4: 2D peak fractions at 5e-4", r"\*\*(\d+\.\d) % and (\d+\.\d) %\*\* at the 4× slower rate",
     lambda r: [100 * T(r, "seed-2d_rate5e-4", "fast_fraction", "peak"), 100 * T(r, "seed-2d_rate5e-4", "slow_fraction", "peak")], "eq"),
    ("Fig. 4b: orientation-bin means / overall mean, all states of the four runs",
     r"stays within (\d\.\d\d)–(\d\.\d\d) × the overall\s+mean, at every state of the four runs",
     lambda r: all_bins(r, BINS_RUNS), "range"),
    ("differences: 2D M and N̄ at zero strain (%)", r"2D: M within (\d\.\d) %, N̄ (\d\.\d) %",
     lambda r: [abs(rel(T(r, "seed-2d", "contacts", "zero"), PAPER["2d"]["contacts"][0])),
                abs(rel(T(r, "seed-2d", "effective_particles", "zero"), PAPER["2d"]["effective_particles"][0]))], "le"),
    ("differences: 2D 2M/N̄ vs paper", r"2M/N̄ (\d\.\d\d)\s+vs (\d\.\d\d); 3D",
     lambda r: [T(r, "seed-2d", "effective_coordination", "zero"), PAPER["2d"]["effective_coordination"][0]], "eq"),
    ("differences: 3D M (%)", r"3D: M \+(\d+) %",
     lambda r: [rel(T(r, "seed-3d", "contacts", "zero"), PAPER["3d"]["contacts"][0])], "eq"),
    ("differences: 3D 2M/N̄ vs paper", r"3D: M \+\d+ %, 2M/N̄ (\d\.\d\d) vs (\d\.\d\d)",
     lambda r: [T(r, "seed-3d", "effective_coordination", "zero"), PAPER["3d"]["effective_coordination"][0]], "eq"),
    ("differences: zero-strain void ratios, ours vs paper", r"\(e = (\d\.\d+) vs (\d\.\d+); (\d\.\d+) vs (\d\.\d+)\)",
     lambda r: [T(r, "seed-2d", "void_ratio", "zero"), PAPER["2d"]["void_ratio"][0],
                T(r, "seed-3d", "void_ratio", "zero"), PAPER["3d"]["void_ratio"][0]], "eq"),
    ("differences: 3D zero-strain rows b c e f h i agree to N %", r"at zero strain agree with the\s+paper to 0–(\d+) %",
     lambda r: [abs(rel(T(r, "seed-3d", k, "zero"), PAPER["3d"][k][0])) for k in
                ("type3_mean_mag", "type3_std_mag", "twist_mean_mag", "twist_std_mag", "type1_mean_mag", "type1_std_mag")], "le"),
    ("differences: 3D zero-strain pairs", r"\((\d\.\d+)/(\d\.\d+), (\d\.\d+)/(\d\.\d+), (\d\.\d+)/(\d\.\d+), and the standard",
     lambda r: [T(r, "seed-3d", "type3_mean_mag", "zero"), PAPER["3d"]["type3_mean_mag"][0],
                T(r, "seed-3d", "twist_mean_mag", "zero"), PAPER["3d"]["twist_mean_mag"][0],
                T(r, "seed-3d", "type1_mean_mag", "zero"), PAPER["3d"]["type1_mean_mag"][0]], "eq"),
    ("differences: 2D zero-strain rates higher by (%)", r"2D zero-strain rates are (\d+) % higher \((\d\.\d\d) vs (\d\.\d\d)\)",
     lambda r: [rel(T(r, "seed-2d", "type3_mean_mag", "zero"), PAPER["2d"]["type3_mean_mag"][0]),
                T(r, "seed-2d", "type3_mean_mag", "zero"), PAPER["2d"]["type3_mean_mag"][0]], "eq"),
    ("differences: 2D zero-strain rate at the slower rate", r"did not fall at the slower rate\s+\((\d\.\d\d)\)",
     lambda r: [T(r, "seed-2d_rate5e-4", "type3_mean_mag", "zero")], "eq"),
    ("differences: peak strains", r"\(vertical strain (−\d\.\d+) / (−\d\.\d+) for disks, (−\d\.\d+) / −\d\.\d+ for spheres\)",
     lambda r: [T(r, "seed-2d", "strain", "peak"), T(r, "seed-2d_rate5e-4", "strain", "peak"),
                T(r, "seed-3d", "strain", "peak")], "eq"),
    ("differences: 3D rate-check peak strain", r"\(vertical strain −\d\.\d+ / −\d\.\d+ for disks, −\d\.\d+ / (−\d\.\d+) for spheres\)",
     lambda r: [T(r, "seed-3d_rate1e-3", "strain", "peak")], "eq"),
    ("differences: peak rolling, disks", r"paper's \((\d\.\d\d) vs (\d\.\d\d); (\d\.\d\d) at the slower rate\)",
     lambda r: [T(r, "seed-2d", "type3_mean_mag", "peak"), PAPER["2d"]["type3_mean_mag"][1],
                T(r, "seed-2d_rate5e-4", "type3_mean_mag", "peak")], "eq"),
    ("differences: peak rolling, spheres", r"our spheres slower \((\d\.\d\d) vs (\d\.\d\d),",
     lambda r: [T(r, "seed-3d", "type3_mean_mag", "peak"), PAPER["3d"]["type3_mean_mag"][1]], "eq"),
    ("differences: 3D peak rates / paper's", r"same proportion, (\d\.\d\d)–(\d\.\d\d) of the paper's",
     lambda r: [T(r, "seed-3d", k, "peak") / PAPER["3d"][k][1] for k in ("type3_mean_mag", "twist_mean_mag", "type1_mean_mag")], "range"),
    ("differences: 3D peak std vs mean", r"larger than its means in 3D \((\d\.\d\d) vs (\d\.\d\d)\) and ours are not \((\d\.\d\d) vs (\d\.\d\d)\)",
     lambda r: [PAPER["3d"]["type3_std_mag"][1], PAPER["3d"]["type3_mean_mag"][1],
                T(r, "seed-3d", "type3_std_mag", "peak"), T(r, "seed-3d", "type3_mean_mag", "peak")], "eq"),
    ("differences: rate check, disks", r"disks' peak values[^:]*: mean (\d\.\d\d) → (\d\.\d\d),\s+fraction > 5 D̄dε (\d+\.\d) % → (\d+\.\d) %, fraction < 0\.5 D̄dε (\d+\.\d) % → (\d+\.\d) %",
     lambda r: [T(r, "seed-2d", "type3_mean_mag", "peak"), T(r, "seed-2d_rate5e-4", "type3_mean_mag", "peak"),
                100 * T(r, "seed-2d", "fast_fraction", "peak"), 100 * T(r, "seed-2d_rate5e-4", "fast_fraction", "peak"),
                100 * T(r, "seed-2d", "slow_fraction", "peak"), 100 * T(r, "seed-2d_rate5e-4", "slow_fraction", "peak")], "eq"),
    ("differences: rate check, spheres", r"rolling\s+(\d\.\d\d) → (\d\.\d\d), twist (\d+\.\d\d) → (\d+\.\d\d), Type 1 (\d+\.\d) → (\d+\.\d)",
     lambda r: [T(r, "seed-3d", "type3_mean_mag", "peak"), T(r, "seed-3d_rate1e-3", "type3_mean_mag", "peak"),
                T(r, "seed-3d", "twist_mean_mag", "peak"), T(r, "seed-3d_rate1e-3", "twist_mean_mag", "peak"),
                T(r, "seed-3d", "type1_mean_mag", "peak"), T(r, "seed-3d_rate1e-3", "type1_mean_mag", "peak")], "eq"),
    ("steady state: 3D rates / paper's", r"Type 1 rates are (\d\.\d)–(\d\.\d)× the paper's in 3D",
     lambda r: [T(r, "seed-3d", k, "steady") / PAPER["3d"][k][2] for k in ("type3_mean_mag", "twist_mean_mag", "type1_mean_mag")], "range"),
    ("steady state: 2D rate / paper's", r"in 3D and (\d\.\d)×\s+in 2D at ε̇ = 2×10⁻³",
     lambda r: [T(r, "seed-2d", "type3_mean_mag", "steady") / PAPER["2d"]["type3_mean_mag"][2]], "eq"),
    ("steady state: slower-rate rates", r"to (\d+\.\d) for the disks \(paper (\d+\.\d)\) and\s+to (\d+\.\d), (\d+\.\d) and (\d+\.\d) for the spheres \(paper (\d+\.\d), (\d+\.\d), (\d+\.\d):",
     lambda r: [T(r, "seed-2d_rate5e-4", "type3_mean_mag", "steady"), PAPER["2d"]["type3_mean_mag"][2],
                T(r, "seed-3d_rate1e-3", "type3_mean_mag", "steady"), T(r, "seed-3d_rate1e-3", "twist_mean_mag", "steady"),
                T(r, "seed-3d_rate1e-3", "type1_mean_mag", "steady"), PAPER["3d"]["type3_mean_mag"][2],
                PAPER["3d"]["twist_mean_mag"][2], PAPER["3d"]["type1_mean_mag"][2]], "eq"),
    ("steady state: 3D standard deviations / paper's", r"steady-state standard deviations \(rows c, f, i\) are (\d\.\d)–(\d\.\d)× the paper's",
     lambda r: [T(r, "seed-3d", k, "steady") / PAPER["3d"][k][2] for k in ("type3_std_mag", "twist_std_mag", "type1_std_mag")], "range"),
    ("steady state: slower-rate spheres / paper's", r"\(paper \d+\.\d, \d+\.\d, \d+\.\d: (\d\.\d\d)–(\d\.\d\d)×\)",
     lambda r: [T(r, "seed-3d_rate1e-3", k, "steady") / PAPER["3d"][k][2] for k in ("type3_mean_mag", "twist_mean_mag", "type1_mean_mag")], "range"),
    ("steady state: void ratios", r"less dilated \(e = (\d\.\d+) / (\d\.\d+) vs (\d\.\d+); (\d\.\d+) vs (\d\.\d+)\)",
     lambda r: [T(r, "seed-2d", "void_ratio", "steady"), T(r, "seed-2d_rate5e-4", "void_ratio", "steady"),
                PAPER["2d"]["void_ratio"][2], T(r, "seed-3d", "void_ratio", "steady"), PAPER["3d"]["void_ratio"][2]], "eq"),
    ("steady state: 3D 2M/N vs paper", r"less connected \(2M/N = (\d\.\d\d) vs (\d\.\d\d)\)",
     lambda r: [T(r, "seed-3d", "coordination", "steady"), PAPER["3d"]["coordination"][2]], "eq"),
    ("steady state: 2D void ratio rose", r"for the disks it rose from (\d\.\d+) to (\d\.\d+)",
     lambda r: [T(r, "seed-2d", "void_ratio", "steady"), T(r, "seed-2d_rate5e-4", "void_ratio", "steady")], "eq"),
    ("steady state: 3D void ratio at 2x slower", r"at 2× slower, (\d\.\d+) to (\d\.\d+)\)",
     lambda r: [T(r, "seed-3d", "void_ratio", "steady"), T(r, "seed-3d_rate1e-3", "void_ratio", "steady")], "eq"),
    ("steady state: late slopes", r"d\(q/p0\)/dε = (−?\d\.\d+) and\s+d\(vol\)/dε = (−?\d\.\d+) \(2D, 2×10⁻³\), (−?\d\.\d+) and (−?\d\.\d+) \(2D, 5×10⁻⁴\), (−?\d\.\d+) and (−?\d\.\d+) \(3D\), (−?\d\.\d+) and (−?\d\.\d+) \(3D, 1×10⁻³\)",
     lambda r: [v for s in STUDIES for v in (r.states(s, "q_slope_late")[0], r.states(s, "vol_slope_late")[0])], "eq"),
    ("steady state: 1/(1 + ε)", r"1/\(1 \+ ε\) ≈ (\d\.\d)", lambda r: [1 / (1 + T(r, "seed-2d", "strain", "steady"))], "eq"),
    ("row a: random-direction level at the 2D peak, and row a there", r"≈ (\d\.\d+) for our 2D peak, against (\d\.\d+) measured",
     lambda r: [random_level(r, "seed-2d", "peak"), T(r, "seed-2d", "type3_abs_mean", "peak")], "eq"),
    ("row a: below the random-direction level in every 2D state", r"Row a \(\|mean rolling vector\|\)\*\* is small in every run, as in the paper, and below",
     lambda r: ["%s %s" % (s, st) for s in ("seed-2d", "seed-2d_rate5e-4") for st in STATES
                if T(r, s, "type3_abs_mean", st) >= random_level(r, s, st)], "none"),
    ("Types 2 and 3: relative disagreement range (%)", r"Σ\|T2\+T3\|/Σ\|T3\| is (\d\.\d\d)–(\d\.\d\d) % in every state",
     lambda r: [100 * v for s in STUDIES for v in r.table(s, "t2t3_rel")], "range"),
    ("Types 2 and 3: contacts per state", r"\((\d[\d,]*)–(\d[\d,]*) per state\)",
     lambda r: [v for s in STUDIES for v in r.table(s, "contacts")], "range"),
    ("Types 2 and 3: every status ok", r"had a valid result \(status ok\)",
     lambda r: ["%s: %d not ok" % (s, v) for s in STUDIES for v in r.table(s, "not_ok") if v != 0], "none"),
    ("force imbalance: 2D medians", r"2D (\d\.\d+) at ε̇ = 2×10⁻³ and (\d\.\d+) at 5×10⁻⁴",
     lambda r: [r.history("seed-2d", "imbalance_median"), r.history("seed-2d_rate5e-4", "imbalance_median")], "eq"),
    ("force imbalance: 2D start and end", r"\((\d\.\d+) → (\d\.\d+) and (\d\.\d+) → (\d\.\d+) from start to end\)",
     lambda r: [r.history(s, k) for s in ("seed-2d", "seed-2d_rate5e-4")
                for k in ("imbalance_first_tenth", "imbalance_last_tenth")], "eq"),
    ("force imbalance: 3D median, start and end", r"3D (\d\.\d+) at 2×10⁻³ \((\d\.\d+) → (\d\.\d+)\)",
     lambda r: [r.history("seed-3d", k) for k in ("imbalance_median", "imbalance_first_tenth", "imbalance_last_tenth")], "eq"),
    ("force imbalance: ratio of the 2D medians", r"Slowing the 2D loading ×4 lowered the median ×(\d\.\d)",
     lambda r: [r.history("seed-2d", "imbalance_median") / r.history("seed-2d_rate5e-4", "imbalance_median")], "eq"),
    ("force imbalance: exponent", r"as rate\^k with k = (\d\.\d\d)", lambda r: [exponent_2d(r)], "eq"),
    ("force imbalance: 3D median, start and end at 1e-3", r"and (\d\.\d+) at 1×10⁻³ \((\d\.\d+) → (\d\.\d+)\)",
     lambda r: [r.history("seed-3d_rate1e-3", k) for k in ("imbalance_median", "imbalance_first_tenth", "imbalance_last_tenth")], "eq"),
    ("force imbalance: ratio of the 3D medians", r"slowing the 3D loading ×2 lowered it ×(\d\.\d)",
     lambda r: [r.history("seed-3d", "imbalance_median") / r.history("seed-3d_rate1e-3", "imbalance_median")], "eq"),
    ("force imbalance: 3D exponent", r"k = (\d\.\d\d) in 3D",
     lambda r: [math.log(r.history("seed-3d", "imbalance_median") / r.history("seed-3d_rate1e-3", "imbalance_median")) / math.log(2.0)], "eq"),
    ("force imbalance: slower loading needed", r"another ~(\d+)× slower loading", lambda r: [slower_needed(r)], "eq"),
    ("force imbalance: steps needed (×10⁷)", r"≈ (\d+\.\d)×10⁷ steps for the disks", lambda r: [steps_needed(r) / 1e7], "eq"),
    ("force imbalance: hours needed at the 2D rate check's speed", r"about (\d+) h at the 2D rate check's speed", None, "hours"),
    ("rate effect, disks", r"between 2×10⁻³ and 5×10⁻⁴ the contact counts, effective particles and coordination numbers moved by ≤ (\d\.\d) %, the steady-state void ratio by (\d+) %, the peak rolling by (\d+) % and the steady-state rolling by (\d+) %",
     lambda r: [max(max(rate_change(r, FABRIC, st, "seed-2d", "seed-2d_rate5e-4")) for st in STATES),
                abs(rel(T(r, "seed-2d_rate5e-4", "void_ratio", "steady"), T(r, "seed-2d", "void_ratio", "steady"))),
                abs(rel(T(r, "seed-2d_rate5e-4", "type3_mean_mag", "peak"), T(r, "seed-2d", "type3_mean_mag", "peak"))),
                abs(rel(T(r, "seed-2d_rate5e-4", "type3_mean_mag", "steady"), T(r, "seed-2d", "type3_mean_mag", "steady")))], "le_first"),
    ("rate effect, spheres", r"for the spheres \(2×\), the contact counts, effective particles and coordination numbers by ≤ (\d\.\d) %, the peak rates by (\d+)–(\d+) % and the steady-state rates by (\d+)(?:–(\d+))? %",
     lambda r: [max(max(rate_change(r, FABRIC, st, "seed-3d", "seed-3d_rate1e-3")) for st in STATES)]
     + rate_change(r, ROLLING_3D, "peak", "seed-3d", "seed-3d_rate1e-3")
     + rate_change(r, ROLLING_3D, "steady", "seed-3d", "seed-3d_rate1e-3"), "spheres"),
    ("timing: contacts during the 3D loading", r"contact count falls \((\d[\d,]*) → (\d[\d,]*)\)",
     lambda r: [T(r, "seed-3d", "contacts", "zero"), T(r, "seed-3d", "contacts", "steady")], "eq"),
    ("Speed: driver / LAMMPS in the text", r"the driver takes (\d\.\d\d) × LAMMPS's time in 3D and (\d\.\d\d) × in 2D",
     None, "speed"),
]


def check_text(ck):
    doc = re.sub(r"\s+", " ", ck.doc)  # sentences may wrap: patterns use single spaces
    for what, pattern, fn, kind in TEXT:
        m = re.search(pattern, doc)
        if not m:
            ck.failures.append("text, %s: sentence not found (pattern %r); update the text or this check"
                               % (what, pattern))
            continue
        printed = list(m.groups())

        def run(what=what, printed=printed, fn=fn, kind=kind):
            if kind == "speed":  # the sentence rounds the Speed table's ratios
                tab = re.search(r"\| ratio driver / LAMMPS \| \*\*([\d.]+)\*\* \| \*\*([\d.]+)\*\* \|", doc)
                if not tab:
                    raise Failure("Speed table's ratio row not found")
                ck.eq("text, %s, 3D" % what, printed[0], float(tab.group(1)))
                ck.eq("text, %s, 2D" % what, printed[1], float(tab.group(2)))
                return
            if kind == "hours":  # steps x particles x the 2D rate check's ns/particle-step (run table)
                row = re.search(r"\| seed-2d, ε̇ = 5×10⁻⁴ \| [\d,]+ \| [\d,]+ \| [^|]+ \| ([\d.]+) CPU \|", doc)
                if not row:
                    raise Failure("run table row of the 2D rate check not found")
                n = ck.res.table("seed-2d_rate5e-4", "particles")[0]
                ck.eq("text, " + what, printed[0], steps_needed(ck.res) * n * float(row.group(1)) * 1e-9 / 3600)
                return
            vals = fn(ck.res)
            if kind == "none":  # vals lists the exceptions to the sentence
                ck.checked += 1
                if vals:
                    ck.fail("text, " + what, "no exception", "exceptions: %s" % vals)
            elif kind == "eq":
                for k, (p, v) in enumerate(zip(printed, vals)):
                    ck.eq("text, %s [%d]" % (what, k + 1), p, v)
                if len(vals) != len(printed):  # one printed value for several data values
                    for v in vals[len(printed):]:
                        ck.eq("text, %s" % what, printed[-1], v)
            elif kind == "le":
                for p, v in zip(printed * len(vals) if len(printed) == 1 else printed, vals):
                    ck.le("text, " + what, p, v)
            elif kind == "le_first":
                ck.le("text, %s [1]" % what, printed[0], vals[0])
                for k, (p, v) in enumerate(zip(printed[1:], vals[1:])):
                    ck.eq("text, %s [%d]" % (what, k + 2), p, v)
            elif kind == "range":
                ck.eq("text, %s, low" % what, printed[0], min(vals))
                ck.eq("text, %s, high" % what, printed[1], max(vals))
            elif kind == "spheres":
                ck.le("text, %s, contacts" % what, printed[0], vals[0])
                ck.eq("text, %s, peak low" % what, printed[1], min(vals[1:4]))
                ck.eq("text, %s, peak high" % what, printed[2], max(vals[1:4]))
                ck.eq("text, %s, steady low" % what, printed[3], min(vals[4:]))
                ck.eq("text, %s, steady high" % what, printed[4] or printed[3], max(vals[4:]))
        ck.guard("text, " + what, run)
