#!/usr/bin/env python3
"""An independent reading of real ESyS-Particle output: the percolation threshold F_c, K+1 and
the row counts of one snapshot, computed from the raw files with numpy and a bisection over
thresholds with a plain union-find, without any of gouge's code. The test compares gouge's
answers for RAW_WITH_ID, RAW_WITH_POS_ID and RAW2 against these.

usage: esys_independent_check.py MASTER_FILE FIELD_FILE_RAW_WITH_ID [--bottom-tag 2 --top-tag 3]
prints one JSON object (F_mean over the contacts, and F_mean_all_rows: every row's |F|, zero rows
included, over the number of rows).
"""
import argparse
import json
import math
import os

import numpy as np


def read_master(path):
    lines = open(path).read().split("\n")
    box_lo = box_hi = periodic = None
    words = [ln.split() for ln in lines]
    step = int(words[3][0])
    dt = float(words[2][0])
    for w in words:
        if w and w[0] == "BoundingBox":
            vals = [float(v) for v in w[1:7]]
            box_lo, box_hi = np.array(vals[:3]), np.array(vals[3:])
        if w and w[0] == "PeriodicBoundaries":
            periodic = np.array([int(v) != 0 for v in w[1:4]])
    workers = [w for w in lines if w.strip()][-1].split()
    return dict(step=step, dt=dt, lo=box_lo, hi=box_hi, periodic=periodic,
                workers=[os.path.join(os.path.dirname(path), n) for n in workers])


def read_workers(files):
    ids, tags, pos, rad = [], [], [], []
    for f in files:
        with open(f) as fh:
            n = int(fh.readline())
            for _ in range(n):
                t = fh.readline().split()
                pos.append([float(t[0]), float(t[1]), float(t[2])])
                rad.append(float(t[3]))
                ids.append(int(t[4]))
                tags.append(int(t[5]))
    return np.array(ids), np.array(tags), np.array(pos), np.array(rad)


def find(parent, a):
    while parent[a] != a:
        parent[a] = parent[parent[a]]
        a = parent[a]
    return a


def spanning_clusters(ft, gi, gj, gf, bi, bside, bf, n_nodes):
    """Clusters of gouge nodes joined by gouge-gouge contacts with F >= ft that touch both
    boundaries through a gouge-boundary contact with F >= ft. Returns their sizes."""
    parent = list(range(n_nodes))
    for a, b, f in zip(gi, gj, gf):
        if f >= ft:
            ra, rb = find(parent, a), find(parent, b)
            if ra != rb:
                parent[ra] = rb
    touches = {}
    for a, side, f in zip(bi, bside, bf):
        if f >= ft:
            r = find(parent, a)
            touches[r] = touches.get(r, 0) | side
    roots = [r for r, m in touches.items() if m == 3]
    if not roots:
        return []
    sizes = {}
    for k in range(n_nodes):
        r = find(parent, k)
        if r in roots:
            sizes[r] = sizes.get(r, 0) + 1
    return sorted(sizes.values(), reverse=True)


def compute(master, field, bottom_tag, top_tag):
    m = read_master(master)
    ids, tags, pos, rad = read_workers(m["workers"])
    index = {int(i): k for k, i in enumerate(ids)}
    length = m["hi"] - m["lo"]
    rows = np.loadtxt(field, ndmin=2)
    counts = dict(rows=len(rows), zero_force=0, duplicates=0, boundary_boundary=0,
                  not_touching_with_force=0, contacts=0)
    seen = set()
    contacts = []  # (k_i, k_j, F)
    touching_rows_crossing_x = 0
    all_rows_force_sum = float(np.linalg.norm(rows[:, 5:8], axis=1).sum())
    for r in rows:
        a, b = index[int(r[0])], index[int(r[1])]
        f = r[5:8]
        if not np.any(f != 0.0):
            counts["zero_force"] += 1
            continue
        key = (min(a, b), max(a, b))
        if key in seen:
            counts["duplicates"] += 1
            continue
        seen.add(key)
        ta, tb = tags[a], tags[b]
        boundary = (bottom_tag, top_tag)
        if ta in boundary and tb in boundary:
            counts["boundary_boundary"] += 1
            continue
        d = pos[b] - pos[a]
        raw_dist = np.linalg.norm(d)
        for ax in range(3):
            if m["periodic"][ax]:
                d[ax] -= length[ax] * round(d[ax] / length[ax])
        dist = np.linalg.norm(d)
        if dist > (rad[a] + rad[b]) * (1 + 1e-3):
            counts["not_touching_with_force"] += 1
            continue
        if raw_dist > rad[a] + rad[b]:
            touching_rows_crossing_x += 1
        contacts.append((a, b, float(np.linalg.norm(f))))
    counts["contacts"] = len(contacts)
    forces = np.array([c[2] for c in contacts])
    # Gouge nodes numbered 0..G-1; boundary contacts carry a side mask (1 bottom, 2 top).
    gouge = [k for k in range(len(ids)) if tags[k] not in (bottom_tag, top_tag)]
    node = {k: n for n, k in enumerate(gouge)}
    gi, gj, gf, bi, bside, bf = [], [], [], [], [], []
    for a, b, f in contacts:
        if a in node and b in node:
            gi.append(node[a]); gj.append(node[b]); gf.append(f)
        else:
            g, o = (a, b) if a in node else (b, a)
            bi.append(node[g]); bside.append(1 if tags[o] == bottom_tag else 2); bf.append(f)
    # F_c is the largest force value ft at which something spans: spanning is monotone in ft,
    # so bisect over the sorted distinct forces.
    candidates = np.unique(forces)
    lo, hi = 0, len(candidates) - 1  # candidates[lo] spans (the smallest force: all contacts)
    if not spanning_clusters(candidates[0], gi, gj, gf, bi, bside, bf, len(gouge)):
        fc, sizes = None, []
    else:
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if spanning_clusters(candidates[mid], gi, gj, gf, bi, bside, bf, len(gouge)):
                lo = mid
            else:
                hi = mid - 1
        fc = float(candidates[lo])
        sizes = spanning_clusters(fc, gi, gj, gf, bi, bside, bf, len(gouge))
    out = dict(step=m["step"], time_s=m["step"] * m["dt"], counts=counts,
               contacts_crossing_periodic_boundary=touching_rows_crossing_x,
               F_mean=float(forces.mean()), F_max=float(forces.max()),
               F_mean_all_rows=all_rows_force_sum / len(rows),
               F_c=fc, spanning_sizes_at_F_c=sizes,
               K_plus_1=sizes[0] if sizes else None,
               n_particles=len(ids))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("master")
    ap.add_argument("field")
    ap.add_argument("--bottom-tag", type=int, default=2)
    ap.add_argument("--top-tag", type=int, default=3)
    args = ap.parse_args()
    print(json.dumps(compute(args.master, args.field, args.bottom_tag, args.top_tag)))


if __name__ == "__main__":
    main()
