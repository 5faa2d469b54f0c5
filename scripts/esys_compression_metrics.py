#!/usr/bin/python3
"""The measures of a uniaxial compression from a timeseries, as ESyS-Particle's rot_compress
reference defines them (docs/bonds-validation.md):

  UCS        the peak axial stress (the first row where it is largest)
  E          the least-squares slope of stress against strain over the rows before the peak
             whose stress is 10 % to 50 % of the UCS
  broken     the fraction of the initial bonds broken at the peak and at a given step

Reads gouge's wall_compression timeseries.csv (columns axial_strain, axial_stress_pa,
intact_bonds) or the reference's esys_timeseries.csv (axial_stress instead of axial_stress_pa).
With --reference SUMMARY.json, prints each measure beside the reference's with the relative
difference, and exits with status 1 if one differs by more than --tolerance.

  python3 scripts/esys_compression_metrics.py R/timeseries.csv \
      --reference tests/data/esys_rot_compress/summary.json
"""
import argparse
import json
import sys

import numpy as np


def read_columns(path):
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0].strip().split(",")
    data = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    cols = {name: data[:, k] for k, name in enumerate(header)}
    stress = cols.get("axial_stress_pa", cols.get("axial_stress"))
    if stress is None or "axial_strain" not in cols or "intact_bonds" not in cols or "step" not in cols:
        sys.exit(f"{path}: needs the columns step, axial_strain, axial_stress(_pa), intact_bonds")
    return cols["step"], cols["axial_strain"], stress, cols["intact_bonds"]


def measures(step, strain, stress, bonds, at_step):
    peak = int(np.argmax(stress))
    ucs = float(stress[peak])
    pre = np.arange(peak)
    window = pre[(stress[pre] >= 0.1 * ucs) & (stress[pre] <= 0.5 * ucs)]
    if len(window) < 2:
        sys.exit("fewer than two rows before the peak with stress 10-50 % of it: no modulus")
    slope, _ = np.polyfit(strain[window], stress[window], 1)
    bonds0 = float(bonds[0])
    out = {
        "ucs": ucs,
        "step_at_peak": int(step[peak]),
        "strain_at_peak": float(strain[peak]),
        "youngs_modulus_fit_10_50_percent": float(slope),
        "bonds_initial": int(bonds0),
        "bonds_at_peak": int(bonds[peak]),
        "broken_fraction_at_peak": 1.0 - float(bonds[peak]) / bonds0,
    }
    rows = np.nonzero(step == at_step)[0]
    if len(rows):
        out[f"bonds_at_step_{at_step}"] = int(bonds[rows[0]])
        out[f"broken_fraction_at_step_{at_step}"] = 1.0 - float(bonds[rows[0]]) / bonds0
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("timeseries")
    ap.add_argument("--reference", help="summary.json of the reference run")
    ap.add_argument("--at-step", type=int, default=400000, help="the step of the late broken fraction")
    ap.add_argument("--tolerance", type=float, default=0.05, help="relative, for --reference")
    a = ap.parse_args()
    m = measures(*read_columns(a.timeseries), a.at_step)
    if not a.reference:
        print(json.dumps(m, indent=1))
        return 0
    with open(a.reference) as f:
        ref = json.load(f)
    keys = ["ucs", "youngs_modulus_fit_10_50_percent", "broken_fraction_at_peak",
            f"broken_fraction_at_step_{a.at_step}", "strain_at_peak", "step_at_peak"]
    targets = keys[:4]
    worst = 0.0
    print(f"{'measure':40s} {'reference':>12s} {'this run':>12s} {'rel. diff':>10s}")
    for k in keys:
        if k not in m or k not in ref:
            print(f"{k:40s} {'-':>12s} {'-':>12s}   (not in both)")
            if k in targets:
                worst = float("inf")
            continue
        d = (m[k] - ref[k]) / ref[k]
        if k in targets:
            worst = max(worst, abs(d))
        print(f"{k:40s} {ref[k]:12.6g} {m[k]:12.6g} {100 * d:+9.2f} %")
    ok = worst <= a.tolerance
    print(f"largest relative difference of the targets: {100 * worst:.2f} % "
          f"({'within' if ok else 'beyond'} {100 * a.tolerance:g} %)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
