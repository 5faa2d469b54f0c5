#!/usr/bin/env python3
"""The breakable-grain study of docs/breakable.md: one row per run folder (after `gouge analyze`),
as a Markdown table, and the tests of the page's statements.

    /usr/bin/python3 scripts/breakable_study.py LABEL=RUN [LABEL=RUN ...] [--from-strain 0.2]

Per run: the normal stress, the bonds at the start and broken per stage (approach and compaction
together, then shear), the friction over shear strain >= from-strain (the mean of the 0.05-strain
bin means, with its standard error over the bins corrected for their lag-1 autocorrelation as
docs/validation.md's rule does), and from analysis/: the fragments, D and its tail at the last
snapshot, the grains broken and the splitting share at the last snapshot and at the first
snapshot of shear, the fracture events (all, in shear, splitting) and, with the in-run series,
how F_c, F_c/F_max and K+1 moved across the splitting events of the shear stage (rises/falls,
sign test). Needs numpy and h5py (Debian: python3-numpy, python3-h5py)."""
import argparse
import csv
import math
import os
import statistics
import tomllib

import h5py
import numpy as np


def rows_of(path):
    return list(csv.DictReader(open(path))) if os.path.isfile(path) else []


def num(text):
    return float(text) if text not in ("", None) else math.nan


def config_of(run):
    with open(os.path.join(run, "config.toml"), "rb") as f:
        return tomllib.load(f)


def mean_with_error(values):
    """Mean and its standard error with n_eff = n (1 - r1) / (1 + r1) (r1 >= 0)."""
    x = np.asarray(values, dtype=float)
    n = len(x)
    if n < 3:
        return statistics.fmean(x), math.nan
    d = x - x.mean()
    r1 = max(0.0, float((d[:-1] * d[1:]).sum() / (d * d).sum()))
    n_eff = max(2.0, n * (1 - r1) / (1 + r1))
    return float(x.mean()), float(x.std(ddof=1) / math.sqrt(n_eff))


def sign_test(k, n):
    if n == 0:
        return 1.0
    tail = min(k, n - k)
    p = sum(math.comb(n, j) for j in range(tail + 1)) / 2.0 ** n
    return min(1.0, 2 * p)


def study_row(label, run, from_strain):
    ts = rows_of(os.path.join(run, "timeseries.csv"))
    stage = [r["stage"] for r in ts]
    shear = [r for r in ts if r["stage"] == "shear"]
    config = config_of(run)
    out = {"run": label, "sigma_n_mpa": config["loading"]["normal_stress_pa"] / 1e6,
           "grains_kind": config.get("grains", {}).get("kind", "sphere"),
           "cohesion_mpa": config.get("bonds", {}).get("cohesion_pa", math.nan) / 1e6}
    bonds = "intact_bonds" in ts[0]
    if bonds:
        total = int(ts[0]["intact_bonds"]) + int(ts[0]["broken_bonds_tension"]) + int(ts[0]["broken_bonds_shear"])
        first_shear_step = int(shear[0]["step"]) if shear else None
        with h5py.File(os.path.join(run, "bond_breaks.h5"), "r") as b:
            step = b["step"][:]
        before = int((step < first_shear_step).sum()) if first_shear_step is not None else len(step)
        out.update(bonds=total, broken_before_shear=before, broken_in_shear=len(step) - before)
    bins = {}
    for r in shear:
        g = num(r["shear_strain"])
        if g >= from_strain and math.isfinite(num(r["friction"])):
            bins.setdefault(int(g / 0.05), []).append(num(r["friction"]))
    means = [statistics.fmean(v) for _, v in sorted(bins.items())]
    out["friction"], out["friction_se"] = mean_with_error(means) if means else (math.nan, math.nan)
    out["friction_bins"] = len(means)
    frag = rows_of(os.path.join(run, "analysis", "fragments.csv"))
    in_shear = [r for r in frag if num(r["shear_strain"]) > 0]
    if frag:
        last = frag[-1]
        out.update(fragments=int(last["fragments"]), D=num(last["D"]), D_error=num(last["D_error"]),
                   n_tail=last["n_tail"], D_lsq=num(last["D_lsq"]), grains=int(last["grains"]),
                   broken_grains=int(last["broken_grains"]), splitting_share=num(last["splitting_share"]),
                   splitting_share_first_shear=num(in_shear[0]["splitting_share"]) if in_shear else math.nan,
                   strain_first_shear=num(in_shear[0]["shear_strain"]) if in_shear else math.nan)
    events = rows_of(os.path.join(run, "analysis", "fracture_events.csv"))
    if events:
        out.update(events=len(events), events_in_shear=sum(e["stage"] == "shear" for e in events),
                   splitting_events_in_shear=sum(e["stage"] == "shear" and e["splits"] not in ("", "0")
                                                 for e in events))
    # Events closer than the series' interval share their samples: one pair of samples counts once.
    nets, seen = [], set()
    for r in rows_of(os.path.join(run, "analysis", "fracture_networks.csv")):
        if r["stage"] == "shear" and (r["step_before"], r["step_after"]) not in seen:
            seen.add((r["step_before"], r["step_after"]))
            nets.append(r)
    out["sample_pairs"] = len(nets)
    # The baseline: every consecutive pair of the series' samples in shear, split or not.
    series = rows_of(os.path.join(run, "analysis_series.csv"))
    shear_steps = {r["step"] for r in shear}
    series = [r for r in series if r["step"] in shear_steps]
    for metric in ("F_c", "F_c_rel", "K_plus_1"):
        d = [num(b[metric]) - num(a[metric]) for a, b in zip(series, series[1:])]
        d = [x for x in d if math.isfinite(x)]
        out[f"{metric}_baseline"] = (sum(x > 0 for x in d), sum(x < 0 for x in d)) if series else None
    for metric in ("F_c", "F_c_rel", "K_plus_1"):
        pairs = [(num(r[f"{metric}_before"]), num(r[f"{metric}_after"])) for r in nets
                 if f"{metric}_before" in r]
        pairs = [(b, a) for b, a in pairs if math.isfinite(b) and math.isfinite(a)]
        rises = sum(a > b for b, a in pairs)
        falls = sum(a < b for b, a in pairs)
        out[f"{metric}_change"] = (rises, falls, sign_test(rises, rises + falls)) if nets else None
    return out


def g(x, f="{:.3g}"):
    return f.format(x) if isinstance(x, (int, float)) and math.isfinite(x) else "-"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", help="LABEL=RUN_DIR")
    p.add_argument("--from-strain", type=float, default=0.2)
    a = p.parse_args()
    rows = [study_row(*item.split("=", 1), a.from_strain) for item in a.runs]
    print("| run | grains (C, MPa) | sigma_n (MPa) | bonds | broken before shear | broken in shear | friction "
          f"(strain >= {a.from_strain}) | fragments at the end | D (n_tail), D_lsq | grains broken | "
          "splitting share: first shear snapshot / end | events (in shear, splitting in shear) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        bonds = r.get("bonds")
        pct = (lambda n: f"{n} ({100 * n / bonds:.1f} %)") if bonds else (lambda n: "-")
        kind = r["grains_kind"] + (f" ({r['cohesion_mpa']:.3g})" if r["grains_kind"] != "sphere" else "")
        print(f"| {r['run']} | {kind} | {r['sigma_n_mpa']:.0f} | {bonds or '-'} | "
              f"{pct(r['broken_before_shear']) if bonds else '-'} | {pct(r['broken_in_shear']) if bonds else '-'} | "
              f"{g(r['friction'], '{:.3f}')} +- {g(r['friction_se'], '{:.3f}')} ({r['friction_bins']} bins) | "
              f"{r.get('fragments', '-')} | {g(r.get('D', math.nan))} ({r.get('n_tail', '-')}), "
              f"{g(r.get('D_lsq', math.nan))} | "
              f"{r.get('broken_grains', '-')} of {r.get('grains', '-')} | "
              f"{g(r.get('splitting_share_first_shear', math.nan))} (strain {g(r.get('strain_first_shear', math.nan), '{:.2f}')})"
              f" / {g(r.get('splitting_share', math.nan))} | "
              f"{r.get('events', '-')} ({r.get('events_in_shear', '-')}, {r.get('splitting_events_in_shear', '-')}) |")
    print()
    print("| run | distinct sample pairs around splits in shear | F_c after a split: rises / falls (p) | F_c/F_max | K+1 |")
    print("|---|---|---|---|---|")
    for r in rows:
        cells = []
        for metric in ("F_c", "F_c_rel", "K_plus_1"):
            c = r.get(f"{metric}_change")
            base = r.get(f"{metric}_baseline")
            cells.append((f"{c[0]} / {c[1]} (p = {c[2]:.2g})" if c else "-") +
                         (f"; every interval: {base[0]} / {base[1]}" if base else ""))
        print(f"| {r['run']} | {r['sample_pairs'] or '-'} | " + " | ".join(cells) + " |")
    # Friction differences between runs: Welch's t over the bin means' errors.
    print()
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            a_, b_ = rows[i], rows[j]
            se = math.hypot(a_["friction_se"], b_["friction_se"])
            if math.isfinite(se) and se > 0:
                z = (a_["friction"] - b_["friction"]) / se
                print(f"friction {a_['run']} - {b_['run']}: {a_['friction'] - b_['friction']:+.3f} "
                      f"({z:+.1f} standard errors, two-sided p = {math.erfc(abs(z) / math.sqrt(2)):.2g})")


    # Splitting shares between runs: two-proportion z test over the broken grains at the end.
    for i in range(len(rows)):
        for j in range(i + 1, len(rows)):
            a_, b_ = rows[i], rows[j]
            n1, n2 = a_.get("broken_grains", 0), b_.get("broken_grains", 0)
            if not n1 or not n2:
                continue
            k1, k2 = round(a_["splitting_share"] * n1), round(b_["splitting_share"] * n2)
            pooled = (k1 + k2) / (n1 + n2)
            se = math.sqrt(pooled * (1 - pooled) * (1 / n1 + 1 / n2))
            z = (k1 / n1 - k2 / n2) / se if se > 0 else math.nan
            print(f"splitting share {a_['run']} - {b_['run']}: {k1}/{n1} against {k2}/{n2} split "
                  f"(z = {z:+.1f}, two-sided p = {math.erfc(abs(z) / math.sqrt(2)):.2g})")


if __name__ == "__main__":
    main()
