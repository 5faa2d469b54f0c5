#!/usr/bin/env python3
"""gouge's side of docs/esys-comparison.md over several realisations (seeds), judged against the
spread between them (docs/esys-comparison.md, "Across realisations").

usage: seeds.py --gouge-bin build/gouge RUN_DIR [RUN_DIR ...] [--out DIR]
  RUN_DIR: gouge run examples/comparisons/esys_om015_like.toml -o RUN_DIR --set seed=S
The ESyS-Particle side is read from this folder's esys_per_snapshot.csv and side_by_side.csv
(compare.py wrote them from the ESyS run's own files). Writes seeds.csv and seeds.md.
Needs numpy and h5py (Debian: python3-numpy, python3-h5py)."""
import argparse
import csv
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare  # noqa: E402  (the same measures and the same gouge-side reading)

# The measures compared (compare.measures' keys), with friction first.
KEYS = [
    "friction (strain 0.2-1)",
    "contacts per snapshot",
    "F_mean (touching contacts), N",
    "F_max, N",
    "F_c, N",
    "F_c/F_mean (touching)",
    "F_max/F_mean (touching)",
    "F_c/F_max",
    "K+1",
    "fabric angle (strong), deg",
    "F_c/F_mean (every row)",
]
# Student's t at 97.5 % for n - 1 degrees of freedom (n realisations).
T975 = {2: 12.706, 3: 4.303, 4: 3.182, 5: 2.776, 6: 2.571, 7: 2.447, 8: 2.365, 9: 2.306, 10: 2.262}


def esys_values(folder):
    snaps = list(csv.DictReader(open(os.path.join(folder, "esys_per_snapshot.csv"))))
    for s in snaps:
        s["interaction_rows"] = int(s["interaction_rows"])
    values = {k: v[0] for k, v in compare.measures(snaps).items()}
    # side_by_side.csv's quantity names hold commas (compare.py writes them unquoted).
    prefix = "friction (strain 0.2-1), mean,"
    for line in open(os.path.join(folder, "side_by_side.csv")):
        if line.startswith(prefix):
            values["friction (strain 0.2-1)"] = float(line[len(prefix):].split(",")[0])
    return values


def gouge_values(run_dir, gouge_bin):
    class Args:
        pass
    a = Args()
    a.gouge, a.gouge_bin = run_dir, gouge_bin
    snaps, strain_mu = compare.gouge_side(a, None)
    values = {k: v[0] for k, v in compare.measures(snaps).items()}
    values["friction (strain 0.2-1)"] = statistics.fmean(
        [mu for g, mu in strain_mu if compare.STRAIN_FROM <= g <= 1.0])
    return values


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--gouge-bin", default="build/gouge")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    esys = esys_values(here)
    runs = [(os.path.basename(os.path.normpath(r)), gouge_values(r, args.gouge_bin)) for r in args.runs]
    n = len(runs)
    if n < 2:
        raise SystemExit("seeds.py: give at least two run folders (the spread needs two)")
    t = T975.get(n, 2.0)
    with open(os.path.join(args.out, "seeds.csv"), "w") as f:
        f.write("quantity,esys_particle," + ",".join(name for name, _ in runs) + ",gouge_mean,gouge_sd\n")
        for k in KEYS:
            vals = [v[k] for _, v in runs]
            f.write(f"{k},{esys[k]:.6g}," + ",".join(f"{x:.6g}" for x in vals) +
                    f",{statistics.fmean(vals):.6g},{statistics.stdev(vals):.6g}\n")
    lines = [f"| quantity | ESyS-Particle | gouge, {n} seeds: mean +- sd (range) | ESyS - mean, in sd | "
             f"verdict |", "|---|---|---|---|---|"]
    for k in KEYS:
        vals = [v[k] for _, v in runs]
        m, sd = statistics.fmean(vals), statistics.stdev(vals)
        # ESyS's one run against the distribution of gouge's realisations: inside the 95 %
        # prediction interval for one more realisation, m +- t sd sqrt(1 + 1/n), it agrees.
        half = t * sd * math.sqrt(1 + 1 / n)
        z = (esys[k] - m) / sd if sd > 0 else float("nan")
        verdict = "agree" if abs(esys[k] - m) <= half else "differ"
        lines.append(f"| {k} | {esys[k]:.4g} | {m:.4g} +- {sd:.2g} ({min(vals):.4g} to {max(vals):.4g}) | "
                     f"{z:+.1f} | {verdict} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "seeds.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
