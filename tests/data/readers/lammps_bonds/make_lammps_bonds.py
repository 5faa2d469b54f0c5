#!/usr/bin/env python3
"""Hand-built LAMMPS (BPM package) files of two breakable grains, one of which splits.

LAMMPS is packaged without the BPM package in Debian 12, so these follow its documented formats:
write_data of atom style bpm/sphere (Atoms: id type molecule diameter density x y z ix iy iz;
Bonds: id type atom1 atom2, a broken bond has type 0), dump custom atoms, dump local of compute
pair/local + property/local (contacts), dump local of `compute property/local batom1 batom2
btype` (intact bonds), and the rows of `bond_style bpm/rotational store/local BRK 100 time id1 id2
x y z` written by `dump local 100 broken.dump f_BRK[1] ... f_BRK[6]` with `dump_modify
write_header no` (doc/src/bond_bpm_rotational.rst).

The grains are those of ../esys_bonds (z the layer normal here): grain 0 = atoms 1 2 3, grain 1
= atoms 4 5 6 7 across the periodic x boundary; 8 bottom plate (type 2), 9 top plate (type 3).
Bond 5-6 breaks at step 1500. Data file at step 0, atom and contact dumps at steps 1000, 2000.
Known answers (tests/readers/foreign_bonds_test.cpp): 2 fragments at 1000, 3 at 2000.
Run: python3 make_lammps_bonds.py (in this folder).
"""
R = 0.0005
BOX = "ITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.002\n0 0.005\n"


def positions(step):
    up = 0.0002 if step == 2000 else 0.0
    return {1: (0.001, 0.001, 0.0015, 1), 2: (0.002, 0.001, 0.0015, 1), 3: (0.003, 0.001, 0.0015, 1),
            4: (0.0095, 0.001, 0.003, 1), 5: (0.0005, 0.001, 0.003, 1),
            6: (0.0015, 0.001, 0.003 + up, 1), 7: (0.0025, 0.001, 0.003 + up, 1),
            8: (0.002, 0.001, 0.0005, 2), 9: (0.0015, 0.001, 0.004 + up, 3)}


BONDS = [(1, 2), (2, 3), (4, 5), (5, 6), (6, 7)]
p = positions(0)
with open("data.bpm", "w") as out:
    out.write("LAMMPS data file via write_data, version 7 Feb 2024, timestep = 0, units = si\n\n")
    out.write("9 atoms\n3 atom types\n6 bonds\n1 bond types\n\n")
    out.write("0 0.01 xlo xhi\n0 0.002 ylo yhi\n0 0.005 zlo zhi\n\nAtoms # bpm/sphere\n\n")
    for i in sorted(p):
        x, y, z, t = p[i]
        molecule = 1 if i <= 3 else 2 if i <= 7 else 0
        out.write("%d %d %d %g 2650 %g %g %g 0 0 0\n" % (i, t, molecule, 2 * R, x, y, z))
    out.write("\nBonds\n\n")
    for k, (a, b) in enumerate(BONDS):
        out.write("%d 1 %d %d\n" % (k + 1, a, b))
    out.write("6 0 1 3\n")  # a bond broken before the data file was written: type 0, not intact
for step in (1000, 2000):
    p = positions(step)
    with open("atoms_%d.dump" % step, "w") as out:
        out.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n9\n%sITEM: ATOMS id type radius x y z\n" % (step, BOX))
        for i in sorted(p):
            out.write("%d %d %g %g %g %g\n" % (i, p[i][3], R, p[i][0], p[i][1], p[i][2]))
    up = 0.0002 if step == 2000 else 0.0
    with open("pair_%d.dump" % step, "w") as out:  # patom1 patom2 fx fy fz: force on patom1
        out.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ENTRIES\n2\n%sITEM: ENTRIES c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3]\n"
                  % (step, BOX))
        out.write("8 2 0 0 -1\n9 6 0 0 1\n")
with open("bonds_2000.dump", "w") as out:
    out.write("ITEM: TIMESTEP\n2000\nITEM: NUMBER OF ENTRIES\n4\n%sITEM: ENTRIES c_bl[1] c_bl[2] c_bl[3]\n" % BOX)
    for a, b in [(1, 2), (2, 3), (4, 5), (6, 7)]:
        out.write("%d %d 1\n" % (a, b))
with open("broken.dump", "w") as out:  # time id1 id2 x y z, no header (dump_modify write_header no)
    out.write("1500 5 6 0.001 0.001 0.003\n")
