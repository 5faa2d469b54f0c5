#!/usr/bin/env python3
"""gouge analyze on real ESyS-Particle 2.3.5 output (the slab in tests/data/readers/esys_real,
unpacked by CMake into GOUGE_ESYS_REAL_DIR), in all three field-saver formats, against an
independent computation from the raw files (esys_independent_check.py: numpy, a bisection over
thresholds with its own union-find). RAW_WITH_POS_ID is assembled from the RAW_WITH_ID and RAW2
files of the same run (the same rows in the same order), as ESyS would write it.
Exit 77 (skipped) without numpy."""
import csv
import json
import os
import subprocess
import sys
import tempfile

try:
    import numpy  # noqa: F401
except ImportError:
    print("numpy is missing: skipped")
    sys.exit(77)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import esys_independent_check as independent  # noqa: E402

GOUGE = os.environ["GOUGE_BINARY"]
DATA = os.environ["GOUGE_ESYS_REAL_DIR"]
SNAPSHOTS = [(129000, 0), (158600, 29600)]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def pos_id_file(folder, k):
    out = os.path.join(folder, f"force_pos_id.{k}.dat")
    ids = open(os.path.join(DATA, f"force_id.{k}.dat")).read().split("\n")
    raw2 = open(os.path.join(DATA, f"force_raw2.{k}.dat")).read().split("\n")
    with open(out, "w") as f:
        for a, b in zip(ids, raw2):
            if a.strip():
                t, p = a.split(), b.split()
                f.write(" ".join(t[:2] + p[0:3] + p[4:7] + p[8:14]) + "\n")
    return out


def analyze(fmt, contacts, out_dir):
    cmd = [GOUGE, "analyze", "--format", fmt, "--contacts"] + contacts + [
        "--particles", os.path.join(DATA, "snap_t=*_0.txt"), "--bottom-types", "2", "--top-types", "3",
        "--normal-axis", "y", "--json", "-o", out_dir]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
        raise SystemExit(f"gouge analyze --format {fmt} failed")
    lines = {json.loads(l)["step"]: json.loads(l) for l in r.stdout.splitlines() if l.strip()}
    rows = {int(row["step"]): row for row in csv.DictReader(open(os.path.join(out_dir, "input_rows.csv")))}
    return lines, rows, r.stderr


def main():
    expected = {}
    for step, k in SNAPSHOTS:
        expected[step] = independent.compute(os.path.join(DATA, f"snap_t={step}_0.txt"),
                                             os.path.join(DATA, f"force_id.{k}.dat"), 2, 3)
    with tempfile.TemporaryDirectory() as tmp:
        files = {
            "esys-raw-with-id": [os.path.join(DATA, f"force_id.{k}.dat") for _, k in SNAPSHOTS],
            "esys-raw2": [os.path.join(DATA, f"force_raw2.{k}.dat") for _, k in SNAPSHOTS],
            "esys-raw-with-pos-id": [pos_id_file(tmp, k) for _, k in SNAPSHOTS],
        }
        for fmt, contacts in files.items():
            lines, rows, stderr = analyze(fmt, contacts, os.path.join(tmp, fmt))
            check("step = 129000 + 1 n" in stderr, f"{fmt}: the inferred step mapping is printed")
            check("input rows:" in stderr, f"{fmt}: the row counts are printed")
            for step, _ in SNAPSHOTS:
                e, g, r = expected[step], lines.get(step), rows.get(step)
                check(g is not None and r is not None, f"{fmt}: step {step} analysed")
                if g is None or r is None:
                    continue
                c = e["counts"]
                for key, col in (("rows", "rows"), ("contacts", "contacts"), ("zero_force", "zero_force"),
                                 ("boundary_boundary", "boundary_boundary"), ("duplicates", "duplicates"),
                                 ("not_touching_with_force", "not_touching_with_force_dropped")):
                    check(int(r[col]) == c[key], f"{fmt} step {step}: {col} {r[col]} == {c[key]}")
                check(g["n_contacts"] == c["contacts"], f"{fmt} step {step}: n_contacts")
                for key in ("F_c", "F_mean", "F_max"):
                    check(abs(g[key] - e[key]) <= 1e-9 * e[key], f"{fmt} step {step}: {key} {g[key]} vs {e[key]}")
                check(g["K_plus_1"] == e["K_plus_1"], f"{fmt} step {step}: K+1 {g['K_plus_1']} vs {e['K_plus_1']}")
                check(sorted(g["spanning_sizes_at_F_c"], reverse=True) == e["spanning_sizes_at_F_c"],
                      f"{fmt} step {step}: spanning cluster sizes at F_c")
            # The contacts across the periodic boundary are there: the cell is periodic in x.
            check(all(expected[s]["contacts_crossing_periodic_boundary"] > 0 for s, _ in SNAPSHOTS),
                  "the slab has contacts across the periodic boundary")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all three ESyS formats agree with the independent computation")


if __name__ == "__main__":
    main()
