"""gouge.Run against independent reads of the same files (tomllib, csv, h5py)."""
import csv
import tomllib

import h5py
import numpy as np

import gouge


def test_config_is_the_toml_file(tiny_run):
    run = gouge.Run(tiny_run)
    with open(tiny_run / "config.toml", "rb") as f:
        assert run.config == tomllib.load(f)
    assert run.config["cell"]["particles"] == 300
    assert run.status["state"] == "finished"


def test_timeseries_has_the_csv_columns_and_values(tiny_run):
    ts = gouge.Run(tiny_run).timeseries
    with open(tiny_run / "timeseries.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(ts.columns) == list(rows[0].keys())
    assert "normal_stress_pa" in ts.columns and "friction" in ts.columns  # units in the names
    assert len(ts) == len(rows)
    assert list(ts["stage"]) == [r["stage"] for r in rows]
    assert list(ts["step"]) == [int(r["step"]) for r in rows]
    assert np.array_equal(ts["friction"].to_numpy(), np.array([float(r["friction"]) for r in rows]), equal_nan=True)


def test_snapshot_arrays_are_the_files_datasets_without_copies(tiny_run):
    run = gouge.Run(tiny_run)
    files = sorted((tiny_run / "snapshots").glob("*.h5"))
    assert run.snapshots.files == files
    s = run.snapshots[1]
    with h5py.File(files[1], "r") as f:
        assert s.step == f.attrs["step"]
        for attr, dataset in (("particle_id", "particles/id"), ("radius_m", "particles/radius"),
                              ("position_m", "particles/position"), ("role", "particles/role"),
                              ("contact_id_i", "contacts/id_i"), ("contact_id_j", "contacts/id_j"),
                              ("force_normal_n", "contacts/force_normal"),
                              ("force_tangential_n", "contacts/force_tangential"),
                              ("contact_point_m", "contacts/contact_point"), ("branch_m", "contacts/branch")):
            assert np.array_equal(getattr(s, attr), f[dataset][()]), attr
        assert list(s.box_lo_m) == list(f["box/lo"][()])
        # spherical grains: no bonds group in the file, empty bond arrays
        assert "bonds" not in f
        assert s.n_bonds == 0 and s.bond_force_on_i_n.shape == (0, 3) and s.bond_id_i.shape == (0,)
    # views of the snapshot's memory: the same buffer each time, read-only, kept alive by the array
    a, b = s.position_m, s.position_m
    assert not a.flags.owndata and not a.flags.writeable
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    positions = run.snapshots[1].position_m
    assert np.array_equal(positions, a)  # the snapshot object is gone; its array is not


def test_analysis_tables_are_the_csv_files(tiny_run):
    run = gouge.Run(tiny_run)
    with open(tiny_run / "analysis" / "per_snapshot.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    ps = run.per_snapshot
    assert list(ps.columns) == list(rows[0].keys())
    assert list(ps["step"]) == [int(r["step"]) for r in rows] == run.snapshots.steps
    assert list(ps["K_plus_1"]) == [float(r["K_plus_1"]) for r in rows]
    assert len(run.table2) == 1 and "Kp1_mean" in run.table2.columns
    assert {"metric", "lag"} <= set(run.correlations.columns)
    assert len(run.snapshot_analyses) == len(rows)
