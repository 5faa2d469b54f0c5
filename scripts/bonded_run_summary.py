#!/usr/bin/env python3
"""What a shear-cell run with breakable grains did, stage by stage.

    /usr/bin/python3 scripts/bonded_run_summary.py RUN [--from-strain 0.2]

Prints the bonds at the start, the bonds broken in the approach, the compaction and the shear
(by mode: tension, shear), the plate's speed when the layer began to carry load, and the friction
(the mean of timeseries.csv's friction column) over shear strain [from-strain, end]. The end of
the approach is the first row of timeseries.csv whose top-plate stress exceeds half the target
(the runner's rule, to within output.timeseries_every_steps); the start of shear is the first
row of stage "shear". Needs numpy and h5py.
"""
import argparse
import csv
import os

import h5py
import numpy as np


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run")
    p.add_argument("--from-strain", type=float, default=0.2)
    a = p.parse_args()
    rows = list(csv.DictReader(open(os.path.join(a.run, "timeseries.csv"))))
    target = None
    keys = {}
    for line in open(os.path.join(a.run, "config.toml")):
        if "=" in line and not line.startswith("#"):
            keys[line.split("=")[0].strip()] = line.split("=")[1].split("#")[0].strip()
    target = float(keys["normal_stress_pa"])
    approach_v = float(keys["approach_velocity_m_per_s"])
    dt = float(keys["timestep_s"])
    step = np.array([int(r["step"]) for r in rows])
    sigma_top = np.array([float(r["normal_stress_top_pa"]) for r in rows])
    thickness = np.array([float(r["thickness_m"]) for r in rows])
    strain = np.array([float(r["shear_strain"]) for r in rows])
    friction = np.array([float(r["friction"]) for r in rows])
    stage = [r["stage"] for r in rows]
    intact0 = int(rows[0]["intact_bonds"]) + int(rows[0]["broken_bonds_tension"]) + int(rows[0]["broken_bonds_shear"])
    above = np.nonzero(sigma_top > 0.5 * target)[0]
    if len(above) == 0:
        print("the top plate never reached half the target: the run is still in its approach")
    approach_end = step[above[0]] if len(above) else step[-1]
    shear_rows = [k for k, s in enumerate(stage) if s == "shear"]
    shear_start = step[shear_rows[0]] if shear_rows else None
    with h5py.File(os.path.join(a.run, "bond_breaks.h5"), "r") as b:
        bstep = b["step"][:]
        mode = b["mode"][:]
    print(f"{a.run}: {intact0} bonds at the start; dt {dt:.4g} s")
    print(f"approach ends at step {approach_end} (the top plate past half of {target:.3g} Pa), "
          f"shear starts at step {shear_start}, last row step {step[-1]}")
    stages = [("approach", 0, approach_end), ("compaction", approach_end, shear_start or step[-1] + 1),
              ("shear", shear_start or step[-1] + 1, step[-1] + 1)]
    for name, lo, hi in stages:
        sel = (bstep > lo) & (bstep <= hi) if name != "approach" else (bstep <= hi)
        n = int(sel.sum())
        print(f"  {name:10s} steps {lo}-{hi}: {n} bonds broken ({100.0 * n / intact0:.2f} % of the bonds): "
              f"{int(np.sum(sel & (mode == 1)))} tension, {int(np.sum(sel & (mode == 2)))} shear")
    print(f"  total: {len(bstep)} broken ({100.0 * len(bstep) / intact0:.2f} %), intact at the end "
          f"{rows[-1]['intact_bonds']}")
    # the top plate's speed at the first break (from the thickness over the 1000 steps before it)
    if len(bstep):
        first = bstep.min()
        k = int(np.searchsorted(step, first))
        k0 = int(np.searchsorted(step, first - 1000))
        if 0 < k < len(step) and k0 < k:
            v = -(thickness[k] - thickness[k0]) / ((step[k] - step[k0]) * dt)
            print(f"  first break at step {first}: the top plate moving down at {v:.3g} m/s (approach velocity "
                  f"{approach_v:.3g} m/s), its stress {sigma_top[k]:.3g} Pa")
    if shear_rows:
        k = shear_rows[0]
        print(f"  thickness at the start of shear {thickness[k] * 1e3:.4g} mm, at the end {thickness[-1] * 1e3:.4g} mm")
        sel = np.array([s == "shear" for s in stage]) & (strain >= a.from_strain)
        if sel.any():
            f = friction[sel]
            print(f"  friction over shear strain {a.from_strain}-{strain[sel].max():.3f}: mean {f.mean():.4f}, "
                  f"std {f.std():.4f} ({int(sel.sum())} rows)")
            for lo in np.arange(0.0, 1.0, 0.1):
                s2 = np.array([s == "shear" for s in stage]) & (strain >= lo) & (strain < lo + 0.1)
                if s2.any():
                    print(f"    strain {lo:.1f}-{lo + 0.1:.1f}: friction {friction[s2].mean():.4f}, "
                          f"intact bonds at its end {rows[np.nonzero(s2)[0][-1]]['intact_bonds']}")


if __name__ == "__main__":
    main()
