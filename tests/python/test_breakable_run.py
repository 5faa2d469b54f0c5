"""gouge.Run(...).breaks and .fragments(k) (docs/python.md, "Breakable grains"): the break records
against an independent read of bond_breaks.h5 (h5py) on a short engine run of weak aggregates
(the configuration of tests/engine/bonded_run_test.cpp), and the fragment tables of the two-grain
ESyS-Particle fixtures (tests/data/readers/esys_bonds: known fragments) converted into a run,
computed before `gouge analyze` and read from its files after, checked against a union-find of
the snapshot's bonds done here."""
import math
import shutil

import h5py
import numpy as np
import pandas as pd
import pytest

import gouge
from conftest import READER_DATA, gouge_command

WEAK_AGGREGATES = ["grains.kind=aggregate", "cell.particles=12", "cell.length_x_diameters=5",
                   "cell.width_y_diameters=4", "cell.initial_solid_fraction=0.5", "bonds.cohesion_pa=1e4",
                   "output.checkpoint_every_steps=4000", "output.timeseries_every_steps=500",
                   "output.progress=false"]


@pytest.fixture(scope="module")
def engine_run(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("weak") / "run"
    summary = gouge.simulate(None, run_dir, overrides=WEAK_AGGREGATES, threads=1, stop_after_steps=16000,
                             progress=None)
    assert summary["state"] == "stopped"
    return run_dir


@pytest.fixture(scope="module")
def esys_run(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("esys") / "run"
    data = READER_DATA / "esys_bonds"
    gouge_command("convert", "--format", "esys-raw-with-id", "--contacts", f"{data}/force_id.*.dat",
                  "--particles", f"{data}/snap_t=*_0.txt", "--bottom-types", "2", "--top-types", "3",
                  "--normal-axis", "y", "-o", run_dir)
    return run_dir


def same(a, b):
    return all((x == y) or (math.isnan(x) and math.isnan(y)) for x, y in zip(a, b))


def test_breaks_are_the_rows_of_bond_breaks_h5(engine_run):
    breaks = gouge.Run(engine_run).breaks
    with h5py.File(engine_run / "bond_breaks.h5", "r") as f:
        assert len(breaks) == len(f["step"]) > 0
        for name in f:
            column = f[name][()]
            if column.ndim == 2:  # a 3-vector: three columns
                for axis, letter in enumerate("xyz"):
                    assert same(breaks[f"{name[:-2]}_{letter}_m"], column[:, axis]), name
            else:
                assert same(breaks[name], column), name
    assert breaks["step"].is_monotonic_increasing
    assert set(breaks["mode"]) <= {1, 2}
    assert breaks["step"].dtype == np.int64 and breaks["normal_force_n"].dtype == np.float64


def test_a_run_without_breaks_has_an_empty_table_with_the_columns(engine_run, esys_run, tiny_run):
    empty = gouge.Run(tiny_run).breaks
    assert len(empty) == 0
    assert list(empty.columns) == list(gouge.Run(engine_run).breaks.columns)
    assert list(gouge.Run(esys_run).breaks.columns) == list(empty.columns)


def components(snapshot):
    """Fragments by a union-find of the intact bonds between gouge particles, written here."""
    ids = [int(i) for i, role in zip(snapshot.particle_id, snapshot.role) if role == 0]
    parent = {i: i for i in ids}

    def root(i):
        while parent[i] != i:
            i = parent[i]
        return i
    for i, j in zip(snapshot.bond_id_i, snapshot.bond_id_j):
        if int(i) in parent and int(j) in parent:
            parent[root(int(i))] = root(int(j))
    groups = {}
    for i in ids:
        groups.setdefault(root(i), set()).add(i)
    return sorted(groups.values(), key=lambda g: (-len(g), min(g)))


def test_fragments_computed_then_read_from_the_analysis(esys_run, tmp_path):
    folder = tmp_path / "run"
    shutil.copytree(esys_run, folder)
    run = gouge.Run(folder)
    computed = [run.fragments(k) for k in range(len(run.snapshots))]
    assert not (folder / "analysis").exists()
    # The fixture's known answers: grains of 3 and 4 particles; at step 2000 the second split in two.
    assert run.snapshots.steps == [1000, 2000]
    assert computed[0]["particles"].tolist() == [4, 3]
    assert computed[1]["particles"].tolist() == [3, 2, 2]
    assert computed[1]["grain"].tolist() == [0, 1, 1]
    for k, table in enumerate(computed):
        expected = components(run.snapshots[k])
        assert table["particles"].tolist() == [len(g) for g in expected]
        assert sorted(table["first_id"]) == sorted(min(g) for g in expected)
        assert table["volume_m3"].sum() == pytest.approx(len(sum(map(list, expected), [])) * 4 / 3 * math.pi * 0.0005**3)
    assert all(table["previous_rank"].isna().all() for table in computed)  # no lineage without the run
    gouge_command("analyze", "-q", "--threads", "1", folder)
    for k in (0, 1, -1):
        read = run.fragments(k)
        pd.testing.assert_frame_equal(read.drop(columns="previous_rank"), computed[k].drop(columns="previous_rank"))
    # Lineage: at step 1000 rank 1 is grain 1 (4 particles), rank 2 grain 0; at 2000 {1,2,3} came
    # from rank 2, both halves of grain 1 from rank 1.
    assert run.fragments(0)["previous_rank"].isna().all()
    assert run.fragments(1)["previous_rank"].tolist() == [2, 1, 1]
    breaks = run.breaks
    assert len(breaks) == 1
    row = breaks.iloc[0]
    assert (row["step"], min(row["id_i"], row["id_j"]), max(row["id_i"], row["id_j"]), row["grain"]) == (2000, 5, 6, 1)
    assert row["midpoint_x_m"] == pytest.approx(0.001) and math.isnan(row["normal_force_n"])


def test_fragments_errors(tiny_run, esys_run):
    with pytest.raises(gouge.Error, match="no bonds"):
        gouge.Run(tiny_run).fragments(0)
    with pytest.raises(gouge.Error, match=r"2 snapshots: expected 0 \.\. 1"):
        gouge.Run(esys_run).fragments(2)
    with pytest.raises(gouge.Error, match="an int"):
        gouge.Run(esys_run).fragments(2000.0)


def test_read_takes_the_lammps_bond_options():
    data = READER_DATA / "lammps_bonds"
    snapshots = gouge.read("lammps", contacts=f"{data}/pair_*.dump",
                           particles=[data / "data.bpm", f"{data}/atoms_*.dump"], columns="patom1 patom2 fx fy fz",
                           bottom_types=2, top_types=3, broken_bonds=data / "broken.dump",
                           broken_bond_columns=["time", "id1", "id2", "x", "y", "z"])
    assert [s.step for s in snapshots] == [1000, 2000]
    pairs = [{tuple(sorted(p)) for p in zip(s.bond_id_i.tolist(), s.bond_id_j.tolist())} for s in snapshots]
    assert pairs[0] - pairs[1] == {(5, 6)} and len(pairs[1]) == 4
    assert snapshots[1].bond_grain.tolist().count(1) == 2  # grain 1's two halves, one bond each
    with pytest.raises(gouge.Error, match="--broken-bond-columns"):
        gouge.read("lammps", contacts=f"{data}/pair_*.dump", particles=[data / "data.bpm", f"{data}/atoms_*.dump"],
                   columns="patom1 patom2 fx fy fz", bottom_types=2, top_types=3, broken_bonds=data / "broken.dump",
                   broken_bond_columns="time atom1 id2 x y z")
