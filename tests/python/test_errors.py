"""Bad input raises gouge.Error (a ValueError) with the message the gouge command prints after
"gouge <command>: error: "."""
import numpy as np
import pytest

import gouge
from conftest import READER_DATA, gouge_command


def cli_error(*args):
    """The message of a failing gouge command, without its "gouge <command>: error: " prefix and,
    for a usage error (exit status 2), without the pointer to --help that only the command adds."""
    p = gouge_command(*args, check=False)
    assert p.returncode in (1, 2), p.stderr
    line = p.stderr.strip().splitlines()[-1]
    message = line.split(": error: ", 1)[1]
    if p.returncode == 2:
        message = message.split("; see 'gouge ", 1)[0]
    return message


def test_a_bad_threshold_says_what_the_command_says(tiny_run):
    path = sorted((tiny_run / "snapshots").glob("*.h5"))[0]
    with pytest.raises(gouge.Error) as e:
        gouge.analyze(gouge.read_snapshot(path), thresholds=["0.9Fx"])
    # (the command names the option the value came in: "--threshold: ...")
    assert cli_error("analyze", "-t", "0.9Fx", path) == "--threshold: " + str(e.value)
    assert "0.9Fx" in str(e.value)


def test_a_file_that_is_not_a_snapshot(tmp_path):
    bad = tmp_path / "snapshot_000000000001.h5"
    bad.write_text("not HDF5\n")
    with pytest.raises(gouge.Error) as e:
        gouge.read_snapshot(bad)
    assert str(e.value) == cli_error("analyze", bad)
    assert str(bad) in str(e.value)
    assert isinstance(e.value, ValueError)


def test_foreign_dumps_without_boundaries():
    kw = dict(contacts=str(READER_DATA / "liggghts" / "contacts_a_0.dump"),
              particles=str(READER_DATA / "liggghts" / "atoms.dump"), columns="id force contactPoint")
    with pytest.raises(gouge.Error) as e:
        gouge.read(format="liggghts", **kw)
    assert str(e.value) == cli_error("analyze", "--format", "liggghts", "--contacts", kw["contacts"],
                                     "--particles", kw["particles"], "--columns", kw["columns"])
    with pytest.raises(gouge.Error, match="unknown option 'plate_type'"):
        gouge.read(format="liggghts", plate_type=2, **kw)
    with pytest.raises(gouge.Error, match="liggghtz"):
        gouge.read(format="liggghtz", plate_types=2, **kw)


def test_a_configuration_error_names_the_key(tmp_path):
    config = tmp_path / "bad.toml"
    config.write_text("[loading]\nnormal_stress = 30e6\n")
    with pytest.raises(gouge.Error) as e:
        gouge.simulate(config, tmp_path / "run")
    assert str(e.value) == cli_error("run", config, "-o", tmp_path / "run_cli")
    assert "loading.normal_stress" in str(e.value) and "normal_stress_pa" in str(e.value)
    with pytest.raises(gouge.Error, match="loading.normal_stress_pa"):
        gouge.simulate({"loading": {"normal_stress_pa": "high"}}, tmp_path / "run")
    assert not (tmp_path / "run").exists()  # nothing is left of a run that could not start


def test_bad_arrays_name_the_argument():
    with pytest.raises(gouge.Error, match="ends: expected an array of shape \\(C, 2\\)"):
        gouge.analyze(ends=[0, 1, 2], forces=[1.0])
    with pytest.raises(gouge.Error, match="forces: expected shape \\(2,\\) or \\(2, 3\\)"):
        gouge.analyze(ends=[[0, -1], [0, -2]], forces=[1.0])
    with pytest.raises(gouge.Error, match="forces: magnitudes must be >= 0"):
        gouge.analyze(ends=[[0, -1], [0, -2]], forces=[1.0, np.nan])
    with pytest.raises(gouge.Error, match="particle id 7, which is not in the particle list"):
        gouge.analyze(ends=[[7, -1]], forces=[1.0], particle_ids=[1, 2])
    with pytest.raises(gouge.Error, match="roles"):
        gouge.analyze(ends=[[0, -1]], forces=[1.0], roles=[5])


def test_missing_folders_and_files(tmp_path):
    with pytest.raises(gouge.Error, match="no such run folder"):
        gouge.Run(tmp_path / "absent")
    (tmp_path / "started").mkdir()
    (tmp_path / "started" / "config.toml").write_text("seed = 1\n")  # a run that has just begun
    run = gouge.Run(tmp_path / "started")
    with pytest.raises(gouge.Error, match="gouge analyze"):
        run.per_snapshot
    with pytest.raises(gouge.Error, match="timeseries.csv"):
        run.timeseries
