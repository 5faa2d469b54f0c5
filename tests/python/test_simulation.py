"""gouge.simulate: progress (at a sane rate, with rate and time left, or as a bar), Ctrl-C
leaving a checkpoint, resuming with the same bits, and errors in Python's terms."""
import json
import os
import re
import signal
import threading

import pytest

import gouge
from gouge import simulation
from conftest import TINY_CELL


def test_progress_reports_every_200_steps_in_stage_order(tmp_path):
    reports = []
    summary = gouge.simulate(TINY_CELL, tmp_path / "run", progress=reports.append, progress_every_s=0,
                             threads=1, stop_after_steps=5000)
    assert summary["state"] == "stopped" and summary["steps"] == 5000
    steps = [r["step"] for r in reports]
    assert steps == list(range(200, 5001, 200))[: len(steps)] and len(steps) >= 24
    assert {r["stage"] for r in reports} <= {"approach", "compaction", "shear"}
    assert all(isinstance(r["text"], str) and r["text"] for r in reports)


def interrupted_then_resumed(tmp_path, interrupt):
    run_dir = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        interrupt(run_dir)
    status = json.loads((run_dir / "run_status.json").read_text())
    assert status["state"] == "stopped"
    assert (run_dir / "checkpoint.h5").is_file()
    stopped_at = status["step"]
    summary = gouge.resume(run_dir, threads=1)
    assert summary["state"] == "finished"
    return run_dir, stopped_at


def test_keyboard_interrupt_in_the_callback_checkpoints_and_resumes_bit_identically(tmp_path, tiny_run):
    def interrupt(run_dir):
        def progress(report):
            if report["step"] == 3000:
                raise KeyboardInterrupt
        gouge.simulate(TINY_CELL, run_dir, progress=progress, progress_every_s=0, threads=1)

    run_dir, stopped_at = interrupted_then_resumed(tmp_path, interrupt)
    assert stopped_at == 3000  # the checkpoint holds the state after the reported step
    # the uninterrupted run (tiny_run, same configuration) has the same bytes
    assert (run_dir / "timeseries.csv").read_bytes() == (tiny_run / "timeseries.csv").read_bytes()


def test_sigint_while_running_stops_with_a_checkpoint(tmp_path):
    """A real Ctrl-C (SIGINT to this process) while the C++ steps run without the GIL."""
    def interrupt(run_dir):
        started = threading.Event()

        def progress(report):
            started.set()

        timer = threading.Thread(target=lambda: started.wait(30) and os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        try:
            gouge.simulate(TINY_CELL, run_dir, progress=progress, threads=1)
        finally:
            timer.join()

    interrupted_then_resumed(tmp_path, interrupt)


def test_an_exception_in_the_callback_is_raised_after_the_checkpoint(tmp_path):
    def progress(report):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        gouge.simulate(TINY_CELL, tmp_path / "run", progress=progress, threads=1)
    assert json.loads((tmp_path / "run" / "run_status.json").read_text())["state"] == "stopped"


def test_a_progress_function_is_called_at_a_sane_rate(tmp_path):
    """The engine reports every 200 steps (about 570 times in a default run); a function gets one
    report at each stage's start and then one a second at most (progress_every_s)."""
    reports = []
    summary = gouge.simulate(TINY_CELL, tmp_path / "run", progress=reports.append, threads=1,
                             stop_after_steps=5000)
    stages = [r["stage"] for r in reports]
    changes = 1 + sum(a != b for a, b in zip(stages, stages[1:]))
    assert len(reports) <= summary["wall_seconds"] / 1.0 + changes + 1, (len(reports), summary["wall_seconds"])
    assert len(reports) < 25  # the engine's 25 reports of 5000 steps
    assert stages[0] == "approach" and set(stages) == set(dict.fromkeys(stages))  # each stage's start is reported


def test_reports_are_passed_on_once_a_second_on_a_clock():
    """570 engine reports over 40 s (a default run) become about 40, stage starts included."""
    now = [0.0]
    passed = []
    reports = simulation._Reports(passed.append, 1.0, clock=lambda: now[0])
    for k in range(570):
        now[0] = 40.0 * k / 570
        stage = "approach" if k < 10 else "compaction" if k < 60 else "shear"
        reports({"stage": stage, "step": 200 * (k + 1), "shear_strain": 0.0,
                 "fraction_done": None if stage != "shear" else (k - 60) / 510, "text": stage})
    assert 38 <= len(passed) <= 44
    assert [r["stage"] for r in passed][:1] == ["approach"] and "compaction" in [r["stage"] for r in passed]
    assert passed[-1]["steps_per_second"] == pytest.approx(570 * 200 / 40.0, rel=0.01)


def test_fraction_done_is_none_where_unknown_and_the_text_has_rate_and_time_left(tmp_path):
    reports = []
    gouge.simulate(TINY_CELL, tmp_path / "run", progress=reports.append, progress_every_s=0, threads=1)
    before = [r for r in reports if r["stage"] != "shear"]
    shear = [r for r in reports if r["stage"] == "shear"]
    assert before and shear
    assert all(r["fraction_done"] is None and r["seconds_left"] is None for r in before)
    assert all(isinstance(r["fraction_done"], float) and 0 <= r["fraction_done"] <= 1 for r in shear)
    assert shear[-1]["fraction_done"] > 0.9
    assert all(r["steps_per_second"] > 0 for r in reports[1:])
    assert all(r["seconds_left"] is not None and r["seconds_left"] >= 0 for r in shear[1:])
    assert re.search(r"step \d+  \d+ steps/s  left \d+:\d\d$", shear[-1]["text"]), shear[-1]["text"]
    assert before[0]["text"].endswith("left --:--")
    assert str(shear[-1]) == shear[-1]["text"]  # progress=print prints the line


def test_progress_bar(tmp_path, capsys):
    pytest.importorskip("tqdm")
    gouge.simulate(TINY_CELL, tmp_path / "run", progress="bar", threads=1)
    err = capsys.readouterr().err
    assert "shear: 100%" in err and "compaction:" in err and "friction" in err
    with pytest.raises(gouge.Error, match="progress='bars'.*'bar'"):
        gouge.simulate(TINY_CELL, tmp_path / "other", progress="bars")


def test_a_bar_by_default_in_a_notebook_and_nothing_elsewhere(tmp_path, capsys, monkeypatch):
    pytest.importorskip("tqdm")
    gouge.simulate(TINY_CELL, tmp_path / "run", threads=1, stop_after_steps=2000)
    assert capsys.readouterr().err == ""
    monkeypatch.setattr(simulation, "_in_notebook", lambda: True)
    gouge.resume(tmp_path / "run", threads=1)
    assert "shear: 100%" in capsys.readouterr().err


def test_errors_name_gouge_resume_not_the_command_line(tmp_path, tiny_run):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "notes.txt").write_text("x")
    with pytest.raises(gouge.Error) as e:
        gouge.simulate(TINY_CELL, tmp_path / "run")
    message = str(e.value)
    assert "already exists and is not empty" in message
    assert f"gouge.resume({str(tmp_path / 'run')!r})" in message and "--resume" not in message
    assert "choose another out folder" in message
    with pytest.raises(gouge.Error, match=r"overrides=\[\"checks.allow_implausible=loading.normal_stress_pa\"\]"):
        gouge.simulate({"loading": {"normal_stress_pa": 15.0}}, tmp_path / "low")


def test_an_interrupted_run_says_how_to_resume(tmp_path):
    def progress(report):
        if report["stage"] == "compaction":
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt) as e:
        gouge.simulate(TINY_CELL, tmp_path / "run", progress=progress, threads=1)
    assert any(f"gouge.resume({str(tmp_path / 'run')!r})" in note for note in e.value.__notes__)


def test_resuming_what_is_not_a_run_says_so(tmp_path):
    with pytest.raises(gouge.Error, match="no such run folder, nothing to resume"):
        gouge.resume(tmp_path / "absent")
    (tmp_path / "empty").mkdir()
    with pytest.raises(gouge.Error, match=r"no config.toml, so no run to resume \(gouge.simulate\(config, "):
        gouge.resume(tmp_path / "empty")
