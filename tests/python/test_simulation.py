"""gouge.simulate: progress, Ctrl-C leaving a checkpoint, and resuming with the same bits."""
import json
import os
import signal
import threading

import pytest

import gouge
from conftest import TINY_CELL


def test_progress_reports_every_200_steps_in_stage_order(tmp_path):
    reports = []
    summary = gouge.simulate(TINY_CELL, tmp_path / "run", progress=reports.append, threads=1,
                             stop_after_steps=5000)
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
        gouge.simulate(TINY_CELL, run_dir, progress=progress, threads=1)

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
