#!/usr/bin/env python3
"""gouge beside ESyS-Particle on the same cell (docs/esys-comparison.md): analyses the ESyS-Particle
run's own files and gouge's run of examples/comparisons/esys_om015_like.toml with `gouge analyze`, and writes
the side-by-side tables into this folder.

usage: compare.py --esys ESYS_DIR --gouge RUN_DIR [--gouge-bin build/gouge] [--out DIR]
  ESYS_DIR: the ESyS-Particle run (snap_t=*_0.txt checkpoints, force_id.<k>.dat RAW_WITH_ID field
            savers, wall_Force.dat / wall_Position.dat RAW_SERIES every 200 steps); not in the repository.
  RUN_DIR:  gouge run examples/comparisons/esys_om015_like.toml -o RUN_DIR
Needs numpy and h5py (Debian: python3-numpy, python3-h5py)."""
import argparse
import csv
import math
import os
import statistics
import subprocess
import tempfile

import h5py
import numpy as np

VERLET_DISTANCE_M = 4.42e-5  # the ESyS run's neighbour-list distance (0.2 r_min)
STRAIN_FROM = 0.2


def mean_std(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    if not values:
        return float("nan"), float("nan")
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{r.stdout}\n{r.stderr}")
    return r


def esys_side(args, tmp):
    """The ESyS run through gouge's ESyS reader, friction and strain from its wall series."""
    run_dir = os.path.join(tmp, "esys_run")
    run([args.gouge_bin, "analyze", "--format", "esys-raw-with-id",
         "--contacts", os.path.join(args.esys, "force_id.*.dat"),
         "--particles", os.path.join(args.esys, "snap_t=*_0.txt"),
         "--bottom-types", "2", "--top-types", "3", "--normal-axis", "y",
         "--plate-forces", os.path.join(args.esys, "wall_Force.dat"),
         "--plate-positions", os.path.join(args.esys, "wall_Position.dat"),
         "--plate-force-steps", "0:200", "--timestep", "2e-8",
         "--min-strain", str(STRAIN_FROM), "-q", "-o", run_dir])
    strain_mu = []
    for row in csv.DictReader(open(os.path.join(run_dir, "timeseries.csv"))):
        if row["stage"] == "shear" and row["friction"] not in ("", "nan"):
            strain_mu.append((float(row["shear_strain"]), float(row["friction"])))
    snaps = list(csv.DictReader(open(os.path.join(run_dir, "analysis", "per_snapshot.csv"))))
    rows = {int(r["step"]): r for r in csv.DictReader(open(os.path.join(run_dir, "input_rows.csv")))}
    for s in snaps:
        r = rows[int(s["step"])]
        # Every interaction row of the field saver but the boundary-boundary ones (no gouge
        # grain in them), zero-force rows included: the mean a script over the raw file gets.
        s["interaction_rows"] = int(r["rows"]) - int(r["boundary_boundary"])
    return snaps, strain_mu


def neighbour_pairs(h5):
    """Pairs (not plate-plate) whose surfaces are closer than the ESyS neighbour-list distance."""
    pos = h5["particles/position"][...]
    rad = h5["particles/radius"][...]
    role = h5["particles/role"][...]
    lo, hi = h5["box/lo"][...], h5["box/hi"][...]
    periodic = h5["box/periodic"][...].astype(bool)
    length = hi - lo
    count = 0
    for i in range(len(pos) - 1):
        d = pos[i + 1:] - pos[i]
        for a in range(3):
            if periodic[a]:
                d[:, a] -= length[a] * np.round(d[:, a] / length[a])
        gap = np.sqrt((d * d).sum(axis=1)) - rad[i] - rad[i + 1:]
        near = gap < VERLET_DISTANCE_M
        if role[i] != 0:
            near &= role[i + 1:] == 0
        count += int(near.sum())
    return count


def gouge_side(args, tmp):
    run([args.gouge_bin, "analyze", args.gouge, "--min-strain", str(STRAIN_FROM), "-q"])
    snaps = list(csv.DictReader(open(os.path.join(args.gouge, "analysis", "per_snapshot.csv"))))
    for s in snaps:
        with h5py.File(os.path.join(args.gouge, s["file"]), "r") as h5:
            s["interaction_rows"] = neighbour_pairs(h5)
    strain_mu = []
    for row in csv.DictReader(open(os.path.join(args.gouge, "timeseries.csv"))):
        if row["stage"] == "shear" and row["friction"] not in ("", "nan"):
            strain_mu.append((float(row["shear_strain"]), float(row["friction"])))
    return snaps, strain_mu


def measures(snaps):
    use = [s for s in snaps if float(s["shear_strain"]) >= STRAIN_FROM]
    f = lambda key: [float(s[key]) for s in use]
    fmean_rows = [float(s["F_mean"]) * int(s["n_contacts"]) / s["interaction_rows"] for s in use]
    return {
        "snapshots": (len(use), 0.0),
        "F_mean (touching contacts), N": mean_std(f("F_mean")),
        "F_mean (every interaction row), N": mean_std(fmean_rows),
        "F_max, N": mean_std(f("F_max")),
        "F_max over the whole series, N": (max(f("F_max")), 0.0),
        "F_max/F_mean (touching)": mean_std([float(s["F_max"]) / float(s["F_mean"]) for s in use]),
        "F_c, N": mean_std(f("F_c")),
        "F_c/F_mean (touching)": mean_std(f("F_c_over_F_mean")),
        "F_c/F_mean (every row)": mean_std([float(s["F_c"]) / m for s, m in zip(use, fmean_rows)]),
        "F_c/F_max": mean_std(f("F_c_rel")),
        "K+1": mean_std([float(s["K_plus_1"]) for s in use if s["K_plus_1"] not in ("", "nan")]),
        "spanning clusters at F_c": mean_std(f("spanning_clusters_at_F_c")),
        "contacts per snapshot": mean_std([float(s["n_contacts"]) for s in use]),
        "interaction rows per contact": mean_std([s["interaction_rows"] / int(s["n_contacts"]) for s in use]),
        "fabric angle (strong), deg": mean_std(f("fabric_angle_acute_deg")),
    }


def friction_bins(strain_mu, width=0.05):
    bins = {}
    for g, mu in strain_mu:
        bins.setdefault(int(g / width), []).append(mu)
    return {k: statistics.fmean(v) for k, v in bins.items()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--esys", required=True)
    ap.add_argument("--gouge", required=True)
    ap.add_argument("--gouge-bin", default="build/gouge")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        esys_snaps, esys_mu = esys_side(args, tmp)
        gouge_snaps, gouge_mu = gouge_side(args, tmp)
    table = []
    mu_e = mean_std([mu for g, mu in esys_mu if STRAIN_FROM <= g <= 1.0])
    mu_g = mean_std([mu for g, mu in gouge_mu if STRAIN_FROM <= g <= 1.0])
    table.append(("friction (strain 0.2-1), mean", mu_e[0], mu_g[0]))
    table.append(("friction (strain 0.2-1), std", mu_e[1], mu_g[1]))
    me, mg = measures(esys_snaps), measures(gouge_snaps)
    for key in me:
        table.append((key + ", mean", me[key][0], mg[key][0]))
        if key not in ("snapshots", "F_max over the whole series, N"):
            table.append((key + ", std", me[key][1], mg[key][1]))
    with open(os.path.join(args.out, "side_by_side.csv"), "w") as f:
        f.write("quantity,esys_particle,gouge,gouge_over_esys\n")
        for q, e, g in table:
            f.write(f"{q},{e:.6g},{g:.6g},{(g / e if e else float('nan')):.4g}\n")
    with open(os.path.join(args.out, "side_by_side.md"), "w") as f:
        f.write("| quantity | ESyS-Particle | gouge | gouge / ESyS |\n|---|---|---|---|\n")
        for q, e, g in table:
            f.write(f"| {q} | {e:.4g} | {g:.4g} | {(g / e if e else float('nan')):.3f} |\n")
    with open(os.path.join(args.out, "friction_vs_strain.csv"), "w") as f:
        f.write("strain_bin_start,esys_particle_friction,gouge_friction\n")
        be, bg = friction_bins(esys_mu), friction_bins(gouge_mu)
        for k in sorted(set(be) | set(bg)):
            f.write(f"{k * 0.05:.2f},{be.get(k, float('nan')):.4f},{bg.get(k, float('nan')):.4f}\n")
    cols = ["step", "shear_strain", "friction", "n_contacts", "interaction_rows", "F_mean", "F_max", "F_c",
            "F_c_rel", "F_c_over_F_mean", "K_plus_1", "spanning_clusters_at_F_c", "fabric_angle_acute_deg"]
    for name, snaps in (("esys_per_snapshot.csv", esys_snaps), ("gouge_per_snapshot.csv", gouge_snaps)):
        with open(os.path.join(args.out, name), "w") as f:
            f.write(",".join(cols) + "\n")
            for s in snaps:
                f.write(",".join(str(s[c]) for c in cols) + "\n")
    print(open(os.path.join(args.out, "side_by_side.md")).read())


if __name__ == "__main__":
    main()
