#!/usr/bin/env python3
"""The compact tables of docs/validation.md, from the CSV files a campaign writes.

    python3 docs/data/validation_tables.py CAMPAIGN_DIR [CAMPAIGN_DIR ...]

CAMPAIGN_DIR is the -o folder of `gouge campaign` (table1.csv, table2.csv, statements.csv).
Prints Markdown: Table 1 (friction) and Table 2 (unit-free percolation measures) beside the
paper, then the statements table. Standard library only.
"""
import csv
import math
import os
import sys


def rows(folder, name):
    path = os.path.join(folder, name + ".csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text, fmt="{:.3g}"):
    try:
        x = float(text)
    except (TypeError, ValueError):
        return "-"
    return "-" if math.isnan(x) else fmt.format(x)


def pm(mean, std, fmt="{:.3f}"):
    m, s = num(mean, fmt), num(std, fmt)
    return "-" if m == "-" else (m if s == "-" else f"{m} ± {s}")


def table(header, body):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(out)


def main(folders):
    t1, t2, st = [], [], []
    for folder in folders:
        t1 += rows(folder, "table1")
        t2 += rows(folder, "table2")
        st += rows(folder, "statements")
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
         "F_c/F_max (gouge)", "(paper)", "K+1 (gouge)", "(paper)"],
        [[r["run"], num(r["snapshots"], "{:.0f}"), num(r["Fc_over_F_mean"], "{:.2f}"),
          num(r["paper_Fc_over_F_mean"], "{:.2f}"), num(r["F_max_over_F_mean"], "{:.1f}"),
          num(r["paper_F_max_over_F_mean"], "{:.1f}"), pm(r["Fc_rel_mean"], r["Fc_rel_std"]),
          pm(r["paper_Fc_rel_mean"], r["paper_Fc_rel_std"]),
          pm(r["Kp1_mean"], r["Kp1_std"], "{:.0f}"),
          pm(r["paper_Kp1_mean"], r["paper_Kp1_std"], "{:.0f}")] for r in t2]))
    print()
    def rp(r, key):
        return f"{num(r[key + '_r'], '{:+.2f}')} ({num(r[key + '_p'], '{:.2g}')})"
    def drops(r, key):
        return f"{r[key + '_rises']}/{r[key + '_falls']} ({num(r[key + '_sign_p'], '{:.2g}')})"
    print(table(
        ["run", "F_c > F_mean", "K+1 cluster lin / plan", "0.9 F_c cluster lin / plan",
         "spanning at 0.9 F_c", "r(F_c, mu) (p)", "r(F_c/F_max, mu) (p)", "r(K+1, mu) (p)",
         "K+1 at drops: up/down (p)", "F_c at drops: up/down (p)", "r(dK+1, dmu) (p)",
         "r(dF_c, dmu) (p)"],
        [[r["run"], f"{r['Fc_above_F_mean']}/{r['percolating']}",
          f"{num(r['kp1_linearity'], '{:.2f}')} / {num(r['kp1_planarity'], '{:.2f}')}",
          f"{num(r['below_fc_linearity'], '{:.2f}')} / {num(r['below_fc_planarity'], '{:.2f}')}",
          num(r["spanning_below_fc_mean"], "{:.2f}"), rp(r, "Fc_friction"),
          rp(r, "Fc_rel_friction"), rp(r, "Kp1_friction"), drops(r, "Kp1"), drops(r, "Fc"),
          f"{num(r['Kp1_increments_r'], '{:+.2f}')} ({num(r['Kp1_increments_p'], '{:.2g}')})",
          f"{num(r['Fc_increments_r'], '{:+.2f}')} ({num(r['Fc_increments_p'], '{:.2g}')})"]
         for r in st if r.get("snapshots")]))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
