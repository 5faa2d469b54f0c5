#!/usr/bin/env python3
"""The tables of docs/validation.md, from the CSV files a campaign writes.

    python3 docs/data/validation_tables.py CAMPAIGN_DIR [CAMPAIGN_DIR ...]

CAMPAIGN_DIR is the -o folder of `gouge campaign` (table1.csv, table2.csv, statements.csv, and
each run's per-snapshot measures in runs/NAME/analysis/per_snapshot.csv or, as committed under
docs/data/campaign/, per_snapshot/NAME.csv). Prints Markdown: Table 1 (friction) and Table 2
(unit-free percolation measures) beside the paper; the statements table (correlations with
friction and counts at friction drops, p-values corrected for autocorrelation); and, for the
paper's statements whose runs are among the folders given, the tests of docs/validation.md's
rule with their verdicts. Standard library only.

Autocorrelation. Consecutive snapshots are not independent. Every p-value printed here uses
an effective sample size n_eff = n (1 - rho) / (1 + rho):
  - a correlation of two series x, y: rho = r1(x) r1(y), each lag-1 autocorrelation r1 taken
    as 0 where it is negative (so n_eff <= n); t = r sqrt((n_eff - 2) / (1 - r^2)) against
    Student's t with n_eff - 2 degrees of freedom;
  - a sign test at friction drops (does the measure rise or fall between two snapshots when
    friction falls): the counts scaled by n_eff / n of the increments' correlation (rho =
    r1(d measure) r1(d friction)), exact binomial (1/2) in the regularised incomplete beta;
  - a difference of two runs' means (Welch): each run's n_eff from r1 of its own series. A run
    without committed per-snapshot data (the check campaigns) takes its n from its snapshot
    count (friction: its averaging window in 0.1-strain steps) and for rho the largest r1 of
    that measure among the per-snapshot series at 0.1-strain spacing that were read.
Several runs are combined (Stouffer) from their signed two-sided p-values, each signed + when
the run is on the paper's side. The verdict: "holds" when every run is on the paper's side and
the combined p < 0.05; "holds in direction, not significant" when every run is on the paper's
side and p >= 0.05; "does not hold" when a run is on the other side or tied.
"""
import csv
import math
import os
import sys

# ---------------------------------------------------------------- statistics (no scipy)


def lag1(x):
    """Lag-1 autocorrelation of a series (nan when it cannot be computed)."""
    n = len(x)
    if n < 3:
        return float("nan")
    m = sum(x) / n
    d = [v - m for v in x]
    den = sum(v * v for v in d)
    return sum(d[i] * d[i + 1] for i in range(n - 1)) / den if den > 0 else float("nan")


def pos(r):
    return r if r > 0 else 0.0


def neff(n, rho):
    rho = min(pos(rho), 0.999)
    return n * (1 - rho) / (1 + rho)


def _betacf(a, b, x):
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1, a - 1
    c, d = 1.0, 1 - qab * x / qap
    d = 1 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 1000):
        m2 = 2 * m
        for aa in (m * (b - m) * x / ((qam + m2) * (a + m2)),
                   -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))):
            d = 1 + aa * d
            d = tiny if abs(d) < tiny else d
            c = 1 + aa / c
            c = tiny if abs(c) < tiny else c
            d = 1 / d
            h *= d * c
        if abs(d * c - 1) < 1e-15:
            break
    return h


def betainc(a, b, x):
    """Regularised incomplete beta function I_x(a, b)."""
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    lbt = (math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
           + a * math.log(x) + b * math.log(1 - x))
    if x < (a + 1) / (a + b + 2):
        return math.exp(lbt) * _betacf(a, b, x) / a
    return 1 - math.exp(lbt) * _betacf(b, a, 1 - x) / b


def t_p(t, df):
    """Two-sided p of Student's t with df (real) degrees of freedom."""
    if not df > 0 or t != t:
        return float("nan")
    return betainc(df / 2, 0.5, df / (df + t * t))


def mean(x):
    return sum(x) / len(x)


def sd(x):
    m = mean(x)
    return math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))


def pearson(x, y):
    mx, my = mean(x), mean(y)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    sxx = sum((a - mx) ** 2 for a in x)
    syy = sum((b - my) ** 2 for b in y)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float("nan")


def corr_test(x, y):
    """(r, n_eff, p): Pearson r with the autocorrelation-corrected two-sided p."""
    if len(x) < 3:
        return float("nan"), len(x), float("nan")
    r = pearson(x, y)
    ne = neff(len(x), pos(lag1(x)) * pos(lag1(y)))
    if ne <= 2 or not abs(r) < 1:
        return r, ne, float("nan")
    return r, ne, t_p(r * math.sqrt((ne - 2) / (1 - r * r)), ne - 2)


def sign_p(rises, falls, factor=1.0):
    """Two-sided sign test of rises against falls, the counts scaled by factor (<= 1)."""
    if rises == falls:
        return 1.0
    n, k = (rises + falls) * factor, min(rises, falls) * factor
    return min(1.0, 2 * betainc(n - k, k + 1, 0.5))


def welch(m1, s1, n1, m2, s2, n2):
    """Two-sided p of m2 - m1 (sample stds s, effective sizes n)."""
    a, b = s1 * s1 / n1, s2 * s2 / n2
    if a + b <= 0 or n1 <= 1 or n2 <= 1:
        return float("nan")
    t = (m2 - m1) / math.sqrt(a + b)
    df = (a + b) ** 2 / (a * a / (n1 - 1) + b * b / (n2 - 1))
    return t_p(t, df)


def z_of_p(p):
    """z > 0 with erfc(z / sqrt 2) = p (two-sided)."""
    if not p < 1:
        return 0.0
    lo, hi = 0.0, 40.0
    for _ in range(200):
        mid = (lo + hi) / 2
        if math.erfc(mid / math.sqrt(2)) > p:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def stouffer(signed):
    """Combined two-sided p of [(side, p)], side +1 on the paper's side, -1 against, 0 tied."""
    if not signed or any(p != p for _, p in signed):
        return float("nan")
    z = sum(s * z_of_p(p) for s, p in signed) / math.sqrt(len(signed))
    return math.erfc(abs(z) / math.sqrt(2))


def verdict(signed):
    if not signed:
        return "not tested"
    if any(s <= 0 for s, _ in signed):
        return "does not hold"
    p = stouffer(signed)
    if p != p:
        return "not tested"
    return "holds" if p < 0.05 else "holds in direction, not significant"


# ---------------------------------------------------------------- reading a campaign


def rows(folder, name):
    path = os.path.join(folder, name + ".csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def per_snapshot(folder, run):
    """The run's shear-stage per-snapshot rows, or None where they are not in the folder."""
    for path in (os.path.join(folder, "runs", run, "analysis", "per_snapshot.csv"),
                 os.path.join(folder, "per_snapshot", run + ".csv")):
        if os.path.exists(path):
            with open(path, newline="") as f:
                out = [r for r in csv.DictReader(f) if r.get("stage", "shear") == "shear"]
            return out
    return None


def fnum(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def series(snaps, key):
    return [fnum(r[key]) for r in snaps]


def num(text, fmt="{:.3g}"):
    x = fnum(text)
    return "-" if math.isnan(x) else fmt.format(x)


def pm(mean_, std, fmt="{:.3f}"):
    m, s = num(mean_, fmt), num(std, fmt)
    return "-" if m == "-" else (m if s == "-" else f"{m} ± {s}")


def ratio(a, b, fmt="{:.2f}"):
    x, y = fnum(a), fnum(b)
    return "-" if math.isnan(x) or math.isnan(y) or y == 0 else fmt.format(x / y)


def table(header, body):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(out)


def short(x):
    return f"{x:.0f}" if abs(x) >= 100 else f"{x:.3g}" if abs(x) >= 1 else f"{x:.3f}"


def pstr(p):
    return "-" if p != p else f"{p:.2g}"


# ---------------------------------------------------------------- per-run measures

MEASURES = {"F_c": "F_c", "F_c/F_max": "F_c_rel", "K+1": "K_plus_1"}


def increments(x):
    return [b - a for a, b in zip(x, x[1:])]


def finite(*cols):
    """The columns restricted to the indices where every one is a number."""
    keep = [i for i in range(len(cols[0])) if all(c[i] == c[i] for c in cols)]
    return [[c[i] for i in keep] for c in cols]


def drops(snaps, key):
    """(rises, falls, factor) of the measure over consecutive snapshots with friction falling,
    factor = n_eff / n of the increments' correlation."""
    x, mu = series(snaps, key), series(snaps, "friction")
    dx, dmu = finite(increments(x), increments(mu))
    rises = sum(1 for a, b in zip(dx, dmu) if b < 0 and a > 0)
    falls = sum(1 for a, b in zip(dx, dmu) if b < 0 and a < 0)
    factor = neff(len(dx), pos(lag1(dx)) * pos(lag1(dmu))) / len(dx) if dx else 1.0
    return rises, falls, factor


def run_tests(snaps, key):
    """Level correlation, increment correlation and drop counts of one measure with friction."""
    x, mu = series(snaps, key), series(snaps, "friction")
    level = corr_test(*finite(x, mu))
    incr = corr_test(*finite(increments(x), increments(mu)))
    rises, falls, factor = drops(snaps, key)
    return {"level": level, "incr": incr,
            "drops": (rises, falls, sign_p(rises, falls, factor))}


# ---------------------------------------------------------------- the statements' tests

CSTAR = ["om015c", "om017c", "om016c", "om013c", "om017c_0.00005", "om016Lc"]
STRESS_PAIRS = [("om014", "om014_30"), ("om016L", "om017")]        # 5 -> 30 MPa, 254 / 500 um
SIZE_PAIRS = [("om014", "om016L"), ("om013", "om015"), ("om014_30", "om017")]   # 254 -> 500 um
SLOW_PAIRS = [("om013", "om013v_0.00005"), ("om015", "om015v_0.00005"),
              ("om017", "om017v_0.00005")]
PSD_PAIRS = [("tn021g", "tn032f"), ("tn021g", "tn014f")]           # gaussian -> power law

# (statement, what is compared, kind, measure, paper's side, runs, friction window start)
# kind: diff = mean of the second run minus the first, per pair; drops / incr / level = per run
# against friction; strain = per run against shear strain.
TESTS = [
    ("1", "friction higher at 5 than at 30 MPa, fixed I (paper's Table 1)", "diff", "friction",
     -1, STRESS_PAIRS, 0.2),
    ("1", "friction higher at 5 than at 30 MPa, V = 13.7 m/s", "diff", "friction", -1,
     [("V13.7_5MPa", "V13.7_30MPa")], 1.0),
    ("1", "friction higher at 5 than at 30 MPa, V = 68.5 m/s", "diff", "friction", -1,
     [("V68.5_5MPa", "V68.5_30MPa")], 1.0),
    ("1", "friction higher at 5 than at 30 MPa, V = 137 m/s", "diff", "friction", -1,
     [("V137_5MPa", "V137_30MPa")], 1.0),
    ("1", "friction 10 x slower lower than at the base rate", "diff", "friction", -1,
     SLOW_PAIRS, 0.2),
    ("2", "friction at 100 x the base rate (I = 0.1) higher, strain 1", "diff", "friction", +1,
     [("om017", "om017v_0.05")], 0.2),
    ("2", "friction at I = 0.1 higher than at I = 0.01, strain 4", "diff", "friction", +1,
     [("I0.01", "I0.1")], 1.0),
    ("4", "F_mean higher at 30 than at 5 MPa", "diff", "F_mean", +1, STRESS_PAIRS, None),
    ("4", "F_max higher at 30 than at 5 MPa", "diff", "F_max", +1, STRESS_PAIRS, None),
    ("4", "F_c higher at 30 than at 5 MPa", "diff", "F_c", +1, STRESS_PAIRS, None),
    ("4", "F_mean higher at 500 than at 254 um", "diff", "F_mean", +1, SIZE_PAIRS, None),
    ("4", "F_max higher at 500 than at 254 um", "diff", "F_max", +1, SIZE_PAIRS, None),
    ("4", "F_c higher at 500 than at 254 um", "diff", "F_c", +1, SIZE_PAIRS, None),
    ("4", "F_c/F_max higher at 30 than at 5 MPa, fixed I", "diff", "F_c_rel", +1,
     STRESS_PAIRS, None),
    ("4", "F_c/F_max higher at 30 than at 5 MPa, V = 13.7 m/s", "diff", "F_c_rel", +1,
     [("V13.7_5MPa", "V13.7_30MPa")], None),
    ("4", "F_c/F_max higher at 30 than at 5 MPa, V = 68.5 m/s", "diff", "F_c_rel", +1,
     [("V68.5_5MPa", "V68.5_30MPa")], None),
    ("4", "F_c/F_max higher at 30 than at 5 MPa, V = 137 m/s", "diff", "F_c_rel", +1,
     [("V137_5MPa", "V137_30MPa")], None),
    ("5", "K+1 lower at 30 than at 5 MPa, fixed I", "diff", "K_plus_1", -1, STRESS_PAIRS, None),
    ("5", "K+1 lower at 30 than at 5 MPa, V = 13.7 m/s", "diff", "K_plus_1", -1,
     [("V13.7_5MPa", "V13.7_30MPa")], None),
    ("5", "K+1 lower at 30 than at 5 MPa, V = 68.5 m/s", "diff", "K_plus_1", -1,
     [("V68.5_5MPa", "V68.5_30MPa")], None),
    ("5", "K+1 lower at 30 than at 5 MPa, V = 137 m/s", "diff", "K_plus_1", -1,
     [("V137_5MPa", "V137_30MPa")], None),
    ("5", "K+1 lower at 500 than at 254 um", "diff", "K_plus_1", -1, SIZE_PAIRS, None),
    ("6", "K+1 cluster less linear, power law than gaussian", "diff", "kp1_linearity", -1,
     PSD_PAIRS, None),
    ("6", "K+1 cluster more planar, power law than gaussian", "diff", "kp1_planarity", +1,
     PSD_PAIRS, None),
    ("7", "F_c falls at friction drops", "drops", "F_c", -1, CSTAR, None),
    ("7", "F_c/F_max falls at friction drops", "drops", "F_c_rel", -1, CSTAR, None),
    ("7", "K+1 rises at friction drops", "drops", "K_plus_1", +1, CSTAR, None),
    ("7", "increments of F_c with friction's: r > 0", "incr", "F_c", +1, CSTAR, None),
    ("7", "increments of F_c/F_max with friction's: r > 0", "incr", "F_c_rel", +1, CSTAR, None),
    ("7", "increments of K+1 with friction's: r < 0", "incr", "K_plus_1", -1, CSTAR, None),
    ("7", "level of F_c with friction: r > 0", "level", "F_c", +1, CSTAR, None),
    ("7", "level of F_c/F_max with friction: r > 0", "level", "F_c_rel", +1, CSTAR, None),
    ("7", "level of K+1 with friction: r < 0", "level", "K_plus_1", -1, CSTAR, None),
    ("Fig 5", "strong-force angle falls over strain 0.66-0.80", "strain",
     "fabric_angle_acute_deg", -1, ["om015c"], None),
]

SUMMARY_COLUMNS = {"F_c_rel": ("Fc_rel_mean", "Fc_rel_std"), "K_plus_1": ("Kp1_mean", "Kp1_std")}


class Campaigns:
    def __init__(self, folders):
        self.t1, self.t2, self.st, self.snaps = {}, {}, {}, {}
        self.order = []
        for folder in folders:
            for r in rows(folder, "table1"):
                self.t1[r["run"]] = r
                self.order.append(r["run"])
                self.snaps[r["run"]] = per_snapshot(folder, r["run"])
            for r in rows(folder, "table2"):
                self.t2[r["run"]] = r
            for r in rows(folder, "statements"):
                self.st[r["run"]] = r
        # The largest lag-1 autocorrelation of each measure among the series read at 0.1-strain
        # spacing: the rho of a run without per-snapshot data.
        self.rho_bound = {}
        for run, s in self.snaps.items():
            if not s or len(s) < 5:
                continue
            strain = sorted(increments(series(s, "shear_strain")))
            if abs(strain[len(strain) // 2] - 0.1) > 0.02:
                continue
            for key in ("friction", "F_c_rel", "K_plus_1"):
                r = lag1(series(s, key))
                if r == r:
                    self.rho_bound[key] = max(self.rho_bound.get(key, 0.0), r)

    def has(self, run):
        return run in self.t1 and self.t1[run].get("state", "finished") == "finished"

    def summary(self, run, key, window):
        """(mean, std, n_eff, source) of a measure over a run."""
        s = self.snaps.get(run)
        if key == "friction":
            r = self.t1[run]
            if s:
                x = series(s, "friction")
                return fnum(r["friction_mean"]), fnum(r["friction_std"]), neff(
                    (fnum(r["shear_strain_reached"]) - window) / 0.1, lag1(x)), "snapshots"
            return fnum(r["friction_mean"]), fnum(r["friction_std"]), neff(
                (fnum(r["shear_strain_reached"]) - window) / 0.1,
                self.rho_bound.get("friction", 0.0)), "bound"
        if s:
            x = series(s, key)
            return mean(x), sd(x), neff(len(x), lag1(x)), "snapshots"
        if key in SUMMARY_COLUMNS and run in self.t2:
            m, sdev = SUMMARY_COLUMNS[key]
            r = self.t2[run]
            return fnum(r[m]), fnum(r[sdev]), neff(fnum(r["snapshots"]),
                                                   self.rho_bound.get(key, 0.0)), "bound"
        return None

    def test(self, spec):
        """[(label, value text, side, p)] of one test, or None when a run is missing."""
        _, _, kind, key, side, runs, window = spec
        out = []
        if kind == "diff":
            for a, b in runs:
                if not (self.has(a) and self.has(b)):
                    return None
                sa, sb = self.summary(a, key, window), self.summary(b, key, window)
                if sa is None or sb is None:
                    return None
                d = sb[0] - sa[0]
                p = welch(sa[0], sa[1], sa[2], sb[0], sb[1], sb[2])
                mark = "" if sa[3] == sb[3] == "snapshots" else ", n_eff bound"
                out.append((f"{b} - {a}", f"{short(sa[0])} -> {short(sb[0])}{mark}",
                            (d * side > 0) - (d * side < 0), p))
            return out
        for run in runs:
            s = self.snaps.get(run) if self.has(run) else None
            if not s:
                return None
            if kind == "drops":
                rises, falls, p = run_tests(s, key)["drops"]
                d = rises - falls
                out.append((run, f"{rises}/{falls}", (d * side > 0) - (d * side < 0), p))
            else:
                if kind == "strain":
                    r, _, p = corr_test(series(s, key), series(s, "shear_strain"))
                else:
                    r, _, p = run_tests(s, key)[kind]
                out.append((run, f"{r:+.2f}", (r * side > 0) - (r * side < 0), p))
        return out


def main(folders):
    c = Campaigns(folders)
    t1 = [c.t1[r] for r in c.order]
    t2 = [c.t2[r] for r in c.order if r in c.t2]
    print(table(
        ["run", "paper row", "psd", "d (um)", "sigma_n (MPa)", "I", "grains", "strain",
         "friction (gouge)", "friction (paper)"],
        [[r["run"], r["paper_row"], r["psd"], num(r["diameter_um"], "{:.0f}"),
          num(r["sigma_n_mpa"], "{:.0f}"), num(r["inertial_number"], "{:g}"),
          num(r["grains"], "{:.0f}"), num(r["shear_strain_reached"], "{:.2f}"),
          pm(r["friction_mean"], r["friction_std"], "{:.3f}"),
          pm(r["paper_friction_mean"], r["paper_friction_std"], "{:.3f}")] for r in t1]))
    print()
    print(table(
        ["run", "snapshots", "F_c/F_mean (gouge)", "(paper)", "F_max/F_mean (gouge)", "(paper)",
         "F_c/F_max (gouge)", "(paper)", "K+1 (gouge)", "(paper)", "K+1 gouge/paper"],
        [[r["run"], num(r["snapshots"], "{:.0f}"), num(r["Fc_over_F_mean"], "{:.2f}"),
          num(r["paper_Fc_over_F_mean"], "{:.2f}"), num(r["F_max_over_F_mean"], "{:.1f}"),
          num(r["paper_F_max_over_F_mean"], "{:.1f}"), pm(r["Fc_rel_mean"], r["Fc_rel_std"]),
          pm(r["paper_Fc_rel_mean"], r["paper_Fc_rel_std"]),
          pm(r["Kp1_mean"], r["Kp1_std"], "{:.0f}"),
          pm(r["paper_Kp1_mean"], r["paper_Kp1_std"], "{:.0f}"),
          ratio(r["Kp1_mean"], r["paper_Kp1_mean"], "{:.1f}")] for r in t2]))
    print()
    body = []
    for run in c.order:
        st, s = c.st.get(run), c.snaps.get(run)
        if not st or not st.get("snapshots"):
            continue
        row = [run, f"{st['Fc_above_F_mean']}/{st['percolating']}"]
        if not s:
            continue        # no per-snapshot data: nothing to correct the p-values with
        t = {m: run_tests(s, key) for m, key in MEASURES.items()}
        for m in MEASURES:
            r, ne, p = t[m]["level"]
            row.append(f"{r:+.2f} ({pstr(p)})")
        for m in ("K+1", "F_c", "F_c/F_max"):
            rises, falls, p = t[m]["drops"]
            row.append(f"{rises}/{falls} ({pstr(p)})")
        for m in ("K+1", "F_c"):
            r, ne, p = t[m]["incr"]
            row.append(f"{r:+.2f} ({pstr(p)})")
        body.append(row)
    skipped = [r for r in c.order if c.st.get(r, {}).get("snapshots") and not c.snaps.get(r)]
    print(table(
        ["run", "F_c > F_mean", "r(F_c, mu) (p)", "r(F_c/F_max, mu) (p)", "r(K+1, mu) (p)",
         "K+1 at drops: up/down (p)", "F_c at drops: up/down (p)",
         "F_c/F_max at drops: up/down (p)", "r(dK+1, dmu) (p)", "r(dF_c, dmu) (p)"], body))
    if skipped:
        print()
        print("Not in the statements table (no per-snapshot data): " + ", ".join(skipped))
    body = []
    for spec in TESTS:
        res = c.test(spec)
        if res is None:
            continue
        signed = [(side, p) for _, _, side, p in res]
        body.append([spec[0], spec[1],
                     "; ".join(f"{lab}: {val} ({pstr(p)})" for lab, val, _, p in res),
                     f"{sum(1 for s, _ in signed if s > 0)}/{len(signed)}",
                     pstr(stouffer(signed)), verdict(signed)])
    if body:
        print()
        print(table(["statement", "paper's side", "gouge: value (p)", "runs on the paper's side",
                     "combined p", "verdict"], body))
        if c.rho_bound:
            print()
            print("n_eff bound (runs without per-snapshot data): largest lag-1 autocorrelation "
                  "at 0.1-strain spacing: "
                  + ", ".join(f"{k} {v:.2f}" for k, v in sorted(c.rho_bound.items())))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
