#!/usr/bin/env python3
"""A gouge snapshot file of an n x n x n cubic lattice of gouge grains, for timing the analysis
of snapshots the size MPI runs write (bench/RESULTS-analysis.md, bench_snapshot_analysis):

    /usr/bin/python3 bench/make_lattice_snapshot.py OUT_DIR [n]     # n = 100: a million grains

writes OUT_DIR/snapshots/snapshot_000000001000.h5 (docs/run-folder.md, "Snapshot files"), so that
`gouge analyze OUT_DIR` analyses it as a run folder. Each grain touches its +x, +y and +z
neighbours (periodic in x and y); a plate layer of grains lies below and above, each touching
the grain it faces. Forces are lognormal (seeded: the same file every time), along the branch
vectors. n = 100 is 1 020 000 particles and 3 010 000 contacts, about 450 MB: keep it out of git.
"""
import os
import sys

import h5py
import numpy as np


def lattice_snapshot(path, n, seed=1):
    rng = np.random.default_rng(seed)
    radius_m = 2.5e-4
    spacing_m = 2 * radius_m * 0.999  # overlapping neighbours
    ix, iy, iz = (a.ravel() for a in np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij"))
    grains = n ** 3
    plate = n * n
    position = np.stack([ix * spacing_m, iy * spacing_m, (iz + 1) * spacing_m], axis=1)
    bottom = np.stack([np.arange(plate) // n * spacing_m, np.arange(plate) % n * spacing_m,
                       np.zeros(plate)], axis=1)
    top = bottom.copy()
    top[:, 2] = (n + 1) * spacing_m
    position = np.concatenate([position, bottom, top])
    ids = np.arange(len(position), dtype=np.int64)
    role = np.concatenate([np.zeros(grains, np.uint8), np.full(plate, 2, np.uint8),
                           np.full(plate, 1, np.uint8)])

    def grain(x, y, z):
        return (x % n) * n * n + (y % n) * n + z

    id_i, id_j, branch = [], [], []
    for dx, dy, dz in [(1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        keep = np.ones(grains, bool) if dz == 0 else iz < n - 1
        id_i.append(grain(ix[keep], iy[keep], iz[keep]))
        id_j.append(grain(ix[keep] + dx, iy[keep] + dy, iz[keep] + dz))
        branch.append(np.tile([dx * spacing_m, dy * spacing_m, dz * spacing_m], (keep.sum(), 1)))
    for layer, first_plate, dz in [(0, grains, -1), (n - 1, grains + plate, 1)]:
        keep = iz == layer
        id_i.append(grain(ix[keep], iy[keep], iz[keep]))
        id_j.append(first_plate + ix[keep] * n + iy[keep])
        branch.append(np.tile([0.0, 0.0, dz * spacing_m], (keep.sum(), 1)))
    id_i, id_j = np.concatenate(id_i), np.concatenate(id_j)
    branch = np.concatenate(branch).astype(float)
    force = rng.lognormal(0.0, 0.8, len(id_i))
    # The force on i from j pushes i away from j: against the branch.
    force_normal = -branch / np.linalg.norm(branch, axis=1)[:, None] * force[:, None]

    os.makedirs(os.path.dirname(path), exist_ok=True)
    with h5py.File(path + ".tmp", "w") as f:
        for key, value in [("format", "gouge-snapshot"), ("format_version", 1), ("step", 1000),
                           ("time_s", 1e-3), ("shear_strain", 0.5), ("source", "lattice"),
                           ("shear_axis", 0), ("normal_axis", 2), ("units", "SI")]:
            f.attrs[key] = value
        f["box/lo"] = np.zeros(3)
        f["box/hi"] = np.array([n * spacing_m, n * spacing_m, (n + 2) * spacing_m])
        f["box/periodic"] = np.array([1, 1, 0], np.uint8)
        f["particles/id"] = ids
        f["particles/radius"] = np.full(len(ids), radius_m)
        f["particles/position"] = position
        f["particles/velocity"] = np.zeros((len(ids), 3))
        f["particles/angular_velocity"] = np.zeros((len(ids), 3))
        f["particles/role"] = role
        f["contacts/id_i"] = id_i
        f["contacts/id_j"] = id_j
        f["contacts/contact_point"] = position[id_i] + 0.5 * branch
        f["contacts/force_normal"] = force_normal
        f["contacts/force_tangential"] = np.zeros_like(force_normal)
        f["contacts/branch"] = branch
        f["contacts/overlap"] = np.full(len(id_i), 2 * radius_m - spacing_m)
    os.replace(path + ".tmp", path)  # whole file or none
    return len(ids), len(id_i)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    side = int(sys.argv[2]) if len(sys.argv) == 3 else 100
    out = os.path.join(sys.argv[1], "snapshots", "snapshot_000000001000.h5")
    particles, contacts = lattice_snapshot(out, side)
    print(f"{out}: {particles} particles, {contacts} contacts")
