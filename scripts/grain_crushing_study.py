#!/usr/bin/python3
"""Single-grain crushing study: Weibull modulus, size effect and cohesion scaling.

Runs `gouge run examples/comparisons/grain_crushing.toml` (one aggregate grain between two
walls, compression.block = "aggregate_grain") for SEEDS seeds at each grain size (in small
particle diameters across, d_p fixed) and, at the middle size, for extra bond cohesions; then

  F_c    = the largest mean wall force (|F_lo| + |F_hi|) / 2 of the rows before the first big
           drop: the first row whose force is below half the largest before it, with a bond
           broken by then (the split of the grain; see crushing_force);
  sigma  = F_c / d^2 (Jaeger's characteristic strength, as McDowell & Bolton 1998);
  P_s,i  = 1 - (i - 0.5) / N for the i-th smallest of the N strengths of a size (median rank);
  m, sigma_0 from least squares of ln(-ln P_s) = m ln sigma - m ln sigma_0;
  the size exponent b of sigma_0 ~ d^b (least squares in log-log; Weibull predicts b = -3/m);
  the cohesion slope of ln(mean sigma) against ln C (linear scaling: 1).

Prints a Markdown table and writes OUT/study.json. Needs python3 and numpy.

  python3 scripts/grain_crushing_study.py --gouge build-crush/gouge --out /tmp/crush
  python3 scripts/grain_crushing_study.py --strength R/timeseries.csv   (one run's F_c, sigma)
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def read_timeseries(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def crushing_force(ts, drop=0.5):
    """(F_c, row of the first big drop, or None when there is none: F_c is then the run's peak).

    The first big drop is the first row whose mean wall force is below (1 - drop) of the largest
    before it, with a bond broken by then (an elastic rattle is no crush). A grain splits
    through a few % of its bonds (a diametral plane), so the force, not the bond count, marks it.
    """
    force = 0.5 * (np.abs(ts["wall_lo_force_y_n"]) + np.abs(ts["wall_hi_force_y_n"]))
    intact = ts["intact_bonds"]
    peak = np.maximum.accumulate(force)
    big = np.nonzero((force[1:] < (1.0 - drop) * peak[:-1]) & (intact[1:] < intact[0]))[0]
    if len(big) == 0:
        return float(force.max()), None
    k = int(big[0]) + 1
    return float(peak[k - 1]), k


def weibull_fit(strengths):
    """m, sigma_0 by least squares of ln(-ln P_s) on ln sigma, median ranks."""
    s = np.sort(np.asarray(strengths, dtype=float))
    n = len(s)
    ps = 1.0 - (np.arange(1, n + 1) - 0.5) / n
    x, y = np.log(s), np.log(-np.log(ps))
    m, c = np.polyfit(x, y, 1)
    return float(m), float(math.exp(-c / m))


def run_one(args, n_across, seed, cohesion):
    d_p = args.particle_diameter_m
    d = n_across * d_p
    name = f"n{n_across}_s{seed}_c{cohesion:g}"
    out = os.path.join(args.out, name)
    ts_path = os.path.join(out, "timeseries.csv")
    t0 = time.time()
    if not os.path.exists(ts_path):
        # steps: the closure to the crush is a strain, so proportional to d at a fixed speed;
        # stronger bonds need proportionally more
        steps = int(args.steps_per_diameter * n_across * max(1.0, cohesion / args.cohesion))
        sets = {
            "seed": seed,
            "grains.particle_diameter_fraction": repr(1.0 / n_across),
            "compression.grain_diameter_m": repr(d),
            "compression.wall_lo_y_m": repr(-0.5 * d),
            "compression.wall_hi_y_m": repr(0.5 * d),
            "compression.steps": steps,
            "bonds.cohesion_pa": repr(cohesion),
            "output.progress": "false",
        }
        cmd = [args.gouge, "run", args.config, "-o", out]
        for k, v in sets.items():
            cmd += ["--set", f"{k}={v}"]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    ts = read_timeseries(ts_path)
    f_c, k = crushing_force(ts)
    force = 0.5 * (np.abs(ts["wall_lo_force_y_n"]) + np.abs(ts["wall_hi_force_y_n"]))
    # a drop to half the peak with every bond intact: the grain rolled out between the walls
    rolled = k is None and bool(np.any(force[1:] < 0.5 * np.maximum.accumulate(force)[:-1]))
    return {"rolled_out": rolled,
        "n_across": n_across, "seed": seed, "cohesion_pa": cohesion, "d_m": d,
        "bonds": int(ts["intact_bonds"][0]), "crushed": k is not None,
        "bonds_broken_at_drop": int(ts["intact_bonds"][0] - ts["intact_bonds"][k]) if k is not None else None,
        "crush_strain": float(ts["axial_strain"][k]) if k is not None else None,
        "f_c_n": f_c, "sigma_pa": f_c / d ** 2, "seconds": time.time() - t0,
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--gouge", default=os.path.join(ROOT, "build-crush", "gouge"))
    p.add_argument("--config", default=os.path.join(ROOT, "examples", "comparisons", "grain_crushing.toml"))
    p.add_argument("--out", default="grain_crushing_study")
    p.add_argument("--sizes", type=int, nargs="+", default=[8, 10, 12], help="small particles across")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--cohesion", type=float, default=1e8, help="the base bond cohesion (Pa)")
    p.add_argument("--cohesion-factors", type=float, nargs="*", default=[0.5, 2.0])
    p.add_argument("--cohesion-seeds", type=int, default=5, help="seeds at each extra cohesion")
    p.add_argument("--particle-diameter-m", type=float, default=1e-4, help="d_p, the same at every size")
    p.add_argument("--steps-per-diameter", type=float, default=1700.0, help="steps per d_p of grain diameter")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--strength", metavar="TIMESERIES", help="print one run's F_c and sigma, and exit")
    args = p.parse_args()

    if args.strength:
        ts = read_timeseries(args.strength)
        f_c, k = crushing_force(ts)
        # (axial_stress_pa is F / section, the section d^2 by default for a grain)
        stress = ts["axial_stress_pa"]
        peak_stress = float(stress[:k].max()) if k else float(stress.max())
        print(json.dumps({"f_c_n": f_c, "first_drop_row": k, "sigma_pa": peak_stress}))
        return

    os.makedirs(args.out, exist_ok=True)
    mid = args.sizes[len(args.sizes) // 2]
    jobs = [(n, s, args.cohesion) for n in args.sizes for s in range(1, args.seeds + 1)]
    jobs += [(mid, s, f * args.cohesion) for f in args.cohesion_factors for s in range(1, args.cohesion_seeds + 1)]
    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda j: run_one(args, *j), jobs))
    wall = time.time() - t0

    print(f"{len(results)} runs in {wall:.0f} s ({args.jobs} at a time)\n")
    uncrushed = [r for r in results if not r["crushed"]]
    if uncrushed:
        print(f"WARNING: {len(uncrushed)} runs did not crush ({sum(r['rolled_out'] for r in uncrushed)} rolled out, "
              "the rest need more steps): left out of the fits\n")
    results_all, results = results, [r for r in results if r["crushed"]]
    print("| particles across | d (mm) | grains | bonds (mean) | sigma mean (MPa) | CoV | m | sigma_0 (MPa) | s per run |")
    print("|---|---|---|---|---|---|---|---|---|")
    per_size = []
    for n in args.sizes:
        rs = [r for r in results if r["n_across"] == n and r["cohesion_pa"] == args.cohesion]
        sig = np.array([r["sigma_pa"] for r in rs])
        m, s0 = weibull_fit(sig)
        per_size.append({"n_across": n, "d_m": rs[0]["d_m"], "m": m, "sigma_0_pa": s0,
                         "sigma_mean_pa": float(sig.mean()), "cov": float(sig.std(ddof=1) / sig.mean())})
        print(f"| {n} | {rs[0]['d_m'] * 1e3:.2f} | {len(rs)} | {np.mean([r['bonds'] for r in rs]):.0f} | "
              f"{sig.mean() / 1e6:.2f} | {sig.std(ddof=1) / sig.mean():.3f} | {m:.2f} | {s0 / 1e6:.2f} | "
              f"{np.mean([r['seconds'] for r in rs]):.1f} |")
    d = np.array([q["d_m"] for q in per_size])
    s0 = np.array([q["sigma_0_pa"] for q in per_size])
    b = float(np.polyfit(np.log(d), np.log(s0), 1)[0]) if len(d) > 1 else float("nan")
    all_sig = [r["sigma_pa"] for r in results if r["cohesion_pa"] == args.cohesion]
    m_mean = float(np.mean([q["m"] for q in per_size]))
    print(f"\nsize effect: sigma_0 ~ d^{b:.2f}; Weibull with the mean m = {m_mean:.2f} predicts d^{-3 / m_mean:.2f}")

    coh = []
    for c in [args.cohesion] + [f * args.cohesion for f in args.cohesion_factors]:
        rs = [r for r in results if r["n_across"] == mid and r["cohesion_pa"] == c and r["seed"] <= args.cohesion_seeds]
        sig = np.array([r["sigma_pa"] for r in rs])
        coh.append({"cohesion_pa": c, "sigma_mean_pa": float(sig.mean()), "grains": len(rs),
                    "ratio_to_base": None})
    for q in coh:
        q["ratio_to_base"] = q["sigma_mean_pa"] / coh[0]["sigma_mean_pa"]
    slope = float(np.polyfit(np.log([q["cohesion_pa"] for q in coh]), np.log([q["sigma_mean_pa"] for q in coh]), 1)[0]) \
        if len(coh) > 1 else float("nan")
    print(f"\ncohesion ({mid} across, seeds 1-{args.cohesion_seeds}):")
    print("| C (MPa) | sigma mean (MPa) | sigma / sigma(C_0) | sigma / C |")
    print("|---|---|---|---|")
    for q in coh:
        print(f"| {q['cohesion_pa'] / 1e6:g} | {q['sigma_mean_pa'] / 1e6:.2f} | {q['ratio_to_base']:.3f} | "
              f"{q['sigma_mean_pa'] / q['cohesion_pa']:.4f} |")
    print(f"ln sigma against ln C: slope {slope:.3f} (linear scaling: 1)")
    m_all, s0_all = weibull_fit(all_sig)
    with open(os.path.join(args.out, "study.json"), "w") as f:
        json.dump({"runs": results_all, "per_size": per_size, "size_exponent": b, "weibull_predicted_exponent": -3 / m_mean,
                   "cohesion": coh, "cohesion_slope": slope, "wall_seconds": wall,
                   "pooled_m_all_sizes": m_all}, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
