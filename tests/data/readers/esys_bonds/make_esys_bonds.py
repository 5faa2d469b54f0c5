#!/usr/bin/env python3
"""Hand-built ESyS-Particle checkpoints of two breakable grains, one of which splits.

No real ESyS-Particle checkpoint with bonds is at hand, so these follow the writer line by line:
TSubLattice::saveSnapShotData (Parallel/SubLattice.hpp) writes the particle count and lines, then
the number of bonded interaction groups and, per group, ParallelInteractionStorage_EB::
saveSnapShotData: the type (InteractionType::getType(), "RotBonded" for BrittleBeamPrms), the bond
count, one line "id1 id2 tag" a bond (BondedInteractionCpData::saveCheckPointData); then
"TMIG <meshes>". The master file is laid out as the real one in ../esys_real.

Known answers (tests/readers/foreign_bonds_test.cpp):
  grain 0 = ids 1 2 3 (bonds 1-2, 2-3), grain 1 = ids 4 5 6 7 (bonds 4-5, 5-6, 6-7), across the
  periodic x boundary (4 at x = 9.5 mm, 5 at 0.5 mm); 8 bottom plate (tag 2), 9 top plate (tag 3).
  Step 1000: 2 fragments of gouge (3 and 4 particles). Step 2000: bond 5-6 broke (6 and 7 moved
  0.2 mm up): 3 fragments (3, 2, 2 particles); grain 1 split in halves (splitting).
  Worker 2 lists bond 2-3 too (a bond across two workers): it is one bond.
Run: python3 make_esys_bonds.py (in this folder).
"""
R = 0.0005
MASS = 1.387536755e-06


def particle(x, y, z, pid, tag):
    vals = [x, y, z, R, pid, tag, MASS, x, y, z, x, y, z] + [0.0] * 6 + [0, 0, 0] + [1, 0, 0, 0] + [0, 0, 0]
    return " ".join("%.9g" % v if isinstance(v, float) else str(v) for v in vals)


def positions(step):
    up = 0.0002 if step == 2000 else 0.0
    return {
        1: (0.001, 0.0015, 0.001, 10), 2: (0.002, 0.0015, 0.001, 10), 3: (0.003, 0.0015, 0.001, 10),
        4: (0.0095, 0.003, 0.001, 11), 5: (0.0005, 0.003, 0.001, 11),
        6: (0.0015, 0.003 + up, 0.001, 11), 7: (0.0025, 0.003 + up, 0.001, 11),
        8: (0.002, 0.0005, 0.001, 2), 9: (0.0015, 0.004 + up, 0.001, 3),
    }


def worker(step, ids, groups):
    p = positions(step)
    lines = [str(len(ids))] + [particle(p[i][0], p[i][1], p[i][2], i, p[i][3]) for i in ids]
    lines.append(str(len(groups)))
    text = "\n".join(lines) + "\n"
    for kind, bonds in groups:
        text += kind + "\n" + str(len(bonds))
        for a, b in bonds:
            text += "\n%d %d 0" % (a, b)
        text += "\n"
    return text + "TMIG 0\n"


for step in (1000, 2000):
    grain1 = [(4, 5), (5, 6), (6, 7)] if step == 1000 else [(4, 5), (6, 7)]
    with open("snap_t=%d_1.txt" % step, "w") as out:
        out.write(worker(step, [1, 2, 3, 8], [("RotBonded", [(1, 2), (2, 3)])]))
    with open("snap_t=%d_2.txt" % step, "w") as out:
        out.write(worker(step, [4, 5, 6, 7, 9], [("RotBonded", grain1 + [(2, 3)])]))
    with open("snap_t=%d_0.txt" % step, "w") as out:
        out.write("V 3\n3000\n1e-06\n%d\nESyS-Particle_2.3.5_bzr_rev. 1218\n"
                  "BoundingBox 0 0 0 0.01 0.005 0.002\nPeriodicBoundaries 1 0 0\nDimension 3D\n"
                  "snap_t=%d_1.txt snap_t=%d_2.txt" % (step, step, step))
    up = 0.0002 if step == 2000 else 0.0
    # RAW_WITH_ID rows: id1 id2 contact point, force on id1 from id2 (the plates pushed away).
    with open("force_id.%d.dat" % step, "w") as out:
        out.write("8 2 0.002 0.001 0.001 0 -1 0\n")
        out.write("9 6 0.0015 %.9g 0.001 0 1 0\n" % (0.0035 + up))
