#!/usr/bin/env python3
"""Forces between breakable grains in one snapshot, against the grains' crushing force.

A grain (aggregate) touches another grain or a plate through a few particle contacts; the force
it carries there is the vector sum of those contacts' forces. This script sums them per pair of
grains (and per grain and plate) and prints the distribution of the magnitudes, and, for each
crushing force F_c given, the share of grain contacts that carry more than F_c: the contacts at
which a grain would fail statically (F_c from scripts/grain_crushing_study.py for the same grain
size, particle size and cohesion; it scales linearly with the cohesion).

    /usr/bin/python3 scripts/grain_contact_forces.py RUN/snapshots/snapshot_000000123456.h5 \
        [--bond-breaks RUN/bond_breaks.h5] [--crushing-force-n 5.6 11.2]

A particle's grain is read from its intact bonds and, for a particle whose bonds have all
broken, from bond_breaks.h5 (default: beside the snapshots folder). Needs numpy and h5py.
"""
import argparse
import os
import sys

import h5py
import numpy as np


def particle_grains(snapshot, bond_breaks):
    grain = {}
    if os.path.exists(bond_breaks):
        with h5py.File(bond_breaks, "r") as b:
            if "grain" in b:
                for i, j, g in zip(b["id_i"][:], b["id_j"][:], b["grain"][:]):
                    grain[int(i)] = int(g)
                    grain[int(j)] = int(g)
    if "bonds" in snapshot:
        for i, j, g in zip(snapshot["bonds/id_i"][:], snapshot["bonds/id_j"][:], snapshot["bonds/grain"][:]):
            grain[int(i)] = int(g)
            grain[int(j)] = int(g)
    return grain


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("snapshot")
    p.add_argument("--bond-breaks", default=None)
    p.add_argument("--crushing-force-n", type=float, nargs="*", default=[])
    a = p.parse_args()
    breaks = a.bond_breaks or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(a.snapshot))),
                                           "bond_breaks.h5")
    with h5py.File(a.snapshot, "r") as s:
        ids = s["particles/id"][:]
        role = dict(zip(ids.tolist(), s["particles/role"][:].tolist()))
        grain = particle_grains(s, breaks)
        ci, cj = s["contacts/id_i"][:], s["contacts/id_j"][:]
        fn = s["contacts/force_normal"][:] + s["contacts/force_tangential"][:]
    # a grain is its index >= 0; the plates are -1 (bottom) and -2 (top), as the contacts' walls
    def body(pid):
        if pid < 0:
            return None  # a side wall: not a grain contact
        r = role.get(pid, 0)
        if r == 1:
            return -2
        if r == 2:
            return -1
        return grain.get(pid)
    total = {}
    unknown = 0
    for i, j, f in zip(ci.tolist(), cj.tolist(), fn):
        bi, bj = body(i), body(j)
        if bi is None or bj is None:
            unknown += (bi is None and i >= 0) or (bj is None and j >= 0)
            continue
        if bi == bj:
            continue  # a contact within a grain (between particles whose bond broke)
        key = (bi, bj) if bi < bj else (bj, bi)
        sign = 1.0 if bi < bj else -1.0
        total[key] = total.get(key, 0.0) + sign * f
    if not total:
        sys.exit("no contact between grains in " + a.snapshot)
    mag = np.array([np.linalg.norm(v) for v in total.values()])
    plate = np.array([k[0] < 0 for k in total.keys()])
    grains_only = mag[~plate]
    print(f"{a.snapshot}: {len(mag)} grain contacts ({int(plate.sum())} with a plate), "
          f"{unknown} particle contacts of particles without a known grain left out")
    for name, m in (("grain-grain", grains_only), ("all (with plates)", mag)):
        if len(m) == 0:
            continue
        q = np.percentile(m, [50, 90, 99])
        print(f"  {name}: mean {m.mean():.3g} N, median {q[0]:.3g}, 90 % {q[1]:.3g}, 99 % {q[2]:.3g}, "
              f"max {m.max():.3g} N (max / mean {m.max() / m.mean():.2f})")
    for fc in a.crushing_force_n:
        print(f"  F_c = {fc:.3g} N ({fc / mag.mean():.2f} x the mean): {np.mean(mag > fc) * 100:.2f} % of the grain "
              f"contacts above it ({int(np.sum(mag > fc))})")


if __name__ == "__main__":
    main()
