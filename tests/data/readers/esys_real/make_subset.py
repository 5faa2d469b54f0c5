#!/usr/bin/env python3
"""Cuts a thin slab out of a real ESyS-Particle 2.3.5 run, so that its files fit in the
repository: the particles with z < Z_MAX (z is the axis between the side walls of that cell;
the layer normal is y, the periodic shear direction x), and the interaction rows whose two
particles are both in the slab. Every kept line is copied byte for byte from the original files
(only the particle-count line of each worker file is rewritten), so the files keep what real
ESyS output looks like: periodic images in RAW2, positions slightly outside the box, 6
significant digits in the field savers, 9 in the checkpoints, unsorted ids, zero-force rows.
That run saved RAW_WITH_ID and RAW2 (the same interactions in the same order); the tests
assemble a RAW_WITH_POS_ID file from the two. The walls' Force and Position series
(wall_Force.dat, wall_Position.dat, one line every 200 steps from step 0) and the run's own
friction_vs_strain.csv (computed from them by the script that ran ESyS) are kept up to the last
snapshot's step.

usage: make_subset.py SOURCE_DIR OUT_DIR Z_MAX_M STEP:K [STEP:K ...]
  e.g. make_subset.py om015_like slab 0.001 129000:0 158600:29600
  then: tar cJf om015_like_slab.tar.xz -C slab .
  (STEP the checkpoint's step, K the number in the field-saver file names)
"""
import os
import sys


def main():
    src, out, zmax = sys.argv[1], sys.argv[2], float(sys.argv[3])
    os.makedirs(out, exist_ok=True)
    for pair in sys.argv[4:]:
        step, k = pair.split(":")
        master = f"snap_t={step}_0.txt"
        text = open(os.path.join(src, master)).read()
        open(os.path.join(out, master), "w").write(text)
        workers = [l for l in text.split("\n") if l.strip()][-1].split()
        keep = set()
        for w in workers:
            lines = open(os.path.join(src, w)).read().split("\n")
            n = int(lines[0])
            body = [l for l in lines[1:1 + n] if float(l.split()[2]) < zmax]
            for l in body:
                keep.add(int(l.split()[4]))
            rest = lines[1 + n:]
            open(os.path.join(out, w), "w").write("\n".join([str(len(body))] + body + rest))
        ids = open(os.path.join(src, f"force_id.{k}.dat")).read().split("\n")
        raw2 = open(os.path.join(src, f"force_raw2.{k}.dat")).read().split("\n")
        kid, kraw2 = [], []
        for a, b in zip(ids, raw2):
            if not a.strip():
                continue
            t = a.split()
            if int(t[0]) in keep and int(t[1]) in keep:
                kid.append(a)
                kraw2.append(b)
        for name, rows in ((f"force_id.{k}.dat", kid), (f"force_raw2.{k}.dat", kraw2)):
            open(os.path.join(out, name), "w").write("\n".join(rows) + "\n")
    copy_walls(src, out, max(int(p.split(":")[0]) for p in sys.argv[4:]))


def copy_walls(src, out, last_step):
    rows = open(os.path.join(src, "friction_vs_strain.csv")).read().split("\n")
    keep = [rows[0]] + [r for r in rows[1:] if r.strip() and int(r.split(",")[0]) <= last_step]
    open(os.path.join(out, "friction_vs_strain.csv"), "w").write("\n".join(keep) + "\n")
    for name in ("wall_Force.dat", "wall_Position.dat"):
        lines = open(os.path.join(src, name)).read().split("\n")
        open(os.path.join(out, name), "w").write("\n".join(lines[:len(keep) - 1]) + "\n")


if __name__ == "__main__":
    main()
