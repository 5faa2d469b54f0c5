"""Shared pieces of the Python package's tests: the gouge binary, the reader fixtures, and one
tiny run (300 grains to shear strain 0.05, a few seconds) made by gouge.simulate and analysed
by the gouge command."""
import os
import subprocess
from pathlib import Path

import pytest

import gouge

GOUGE = os.environ.get("GOUGE_BINARY", "gouge")
SOURCE = Path(os.environ.get("GOUGE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
READER_DATA = SOURCE / "tests" / "data" / "readers"

# The cell of the report's end-to-end test, with a snapshot every 1000 steps of shear.
TINY_CELL = {"cell": {"particles": 300, "length_x_diameters": 8, "width_y_diameters": 5},
             "run": {"shear_strain": 0.05}, "output": {"snapshot_every_steps": 1000},
             "loading": {"approach_velocity_m_per_s": 10.0}}
TINY_CELL_SET = ["cell.particles=300", "cell.length_x_diameters=8", "cell.width_y_diameters=5",
                 "run.shear_strain=0.05", "output.snapshot_every_steps=1000",
                 "loading.approach_velocity_m_per_s=10.0"]


def gouge_command(*args, check=True):
    """Runs the gouge command; returns the CompletedProcess (text)."""
    return subprocess.run([GOUGE, *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("tiny") / "run"
    summary = gouge.simulate(TINY_CELL, run_dir, threads=1)
    assert summary["state"] == "finished"
    gouge_command("analyze", "-q", "--threads", "1", run_dir)
    return run_dir
