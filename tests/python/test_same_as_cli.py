"""The Python package gives the gouge command's numbers on the same inputs: the same run
(gouge.simulate against gouge run), the same analysis (gouge.analyze against gouge analyze
--json and RUN_DIR/analysis/snapshots.jsonl), the same foreign dumps (gouge.read against gouge
analyze --format)."""
import json

import numpy as np
import pytest

import gouge
from conftest import READER_DATA, TINY_CELL_SET, gouge_command

LIGGGHTS = dict(format="liggghts", contacts=str(READER_DATA / "liggghts" / "contacts_a_*.dump"),
                particles=READER_DATA / "liggghts" / "atoms.dump", columns="id force contactPoint",
                plate_types=2)


def without_file(d):
    return {k: v for k, v in d.items() if k not in ("file", "timeseries")}


def comparable(analysis):
    """A NetworkAnalysis as the JSON the command prints (particle ids are the package's own)."""
    d = json.loads(json.dumps(analysis, default=lambda a: None))
    for t in d["thresholds"]:
        for s in t["spanning"]:
            s.pop("particle_ids", None)
    return without_file(d)


def test_simulate_writes_the_bytes_of_gouge_run(tiny_run, tmp_path):
    cli_run = tmp_path / "cli"
    gouge_command("run", "-q", "--threads", "1", "-o", cli_run, *[a for s in TINY_CELL_SET for a in ("--set", s)])
    for name in ("timeseries.csv", "config.toml"):
        assert (tiny_run / name).read_bytes() == (cli_run / name).read_bytes(), name
    assert [p.name for p in sorted((tiny_run / "snapshots").iterdir())] == \
        [p.name for p in sorted((cli_run / "snapshots").iterdir())]


def test_analysis_of_run_snapshots_equals_snapshots_jsonl(tiny_run):
    run = gouge.Run(tiny_run)
    lines = run.snapshot_analyses
    assert len(lines) == len(run.snapshots) >= 3
    for snapshot, line in zip(run.snapshots, lines):
        assert comparable(gouge.analyze(snapshot)) == without_file(line)


def test_analysis_of_a_snapshot_file_equals_analyze_json(tiny_run):
    path = sorted((tiny_run / "snapshots").glob("*.h5"))[-1]
    cli = json.loads(gouge_command("analyze", "--json", "-t", "0.8Fc", "-t", "0.3Fmax", path).stdout)
    py = gouge.analyze(gouge.read_snapshot(path), thresholds=["0.8Fc", "0.3Fmax"])
    assert comparable(py) == without_file(cli)
    assert [t["name"] for t in py["thresholds"]] == ["1Fc", "0.8Fc", "0.3Fmax"]


def test_arrays_of_a_snapshot_give_its_numbers(tiny_run):
    """The snapshot's contacts handed over as plain arrays (as a user with another code's data
    would): ends by particle id, force vectors, roles."""
    run = gouge.Run(tiny_run)
    s = run.snapshots[-1]
    whole = gouge.analyze(s, force="normal")
    ends = s.contact_ends
    assert np.array_equal(ends, np.column_stack([s.contact_id_i, s.contact_id_j]))
    by_arrays = gouge.analyze(ends=ends, forces=s.force_normal_n, particle_ids=s.particle_id,
                              roles=s.role, positions=s.position_m, force="normal")
    for key in ("F_c", "F_max", "F_mean", "K_plus_1", "spanning_sizes_at_F_c", "n_force_contacts"):
        assert by_arrays[key] == whole[key], key
    magnitudes = np.linalg.norm(s.force_normal_n, axis=1)
    by_magnitude = gouge.analyze(ends=ends, forces=magnitudes, particle_ids=s.particle_id, roles=s.role)
    assert by_magnitude.F_c == pytest.approx(whole.F_c, rel=1e-15)
    assert by_magnitude.K_plus_1 == whole.K_plus_1
    k1 = whole.spanning_clusters()[0]
    assert len(k1) == whole.K_plus_1
    assert set(k1) <= set(s.particle_id[s.role == 0])  # gouge particles only


def test_read_liggghts_equals_analyze_format():
    cli = [json.loads(line) for line in gouge_command(
        "analyze", "--json", "--format", "liggghts", "--contacts", LIGGGHTS["contacts"], "--particles",
        LIGGGHTS["particles"], "--columns", LIGGGHTS["columns"], "--plate-types", "2").stdout.splitlines()]
    snapshots = gouge.read(**LIGGGHTS)
    assert [s.step for s in snapshots] == [line["step"] for line in cli] == [0, 200, 400]
    assert all(s.source == "liggghts" for s in snapshots)
    for s, line in zip(snapshots, cli):
        assert comparable(gouge.analyze(s)) == without_file(line)
