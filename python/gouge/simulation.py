"""gouge.simulate / gouge.resume: a shear-cell run (docs/engine.md) into a run folder, with
progress reports at a sane rate, or a progress bar (tqdm) in a notebook."""
from __future__ import annotations

import json
import math
import os
import re
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

from . import _gouge
from ._gouge import Error

PathLike = str | os.PathLike[str]
Config = Mapping[str, Any] | PathLike | None


def _toml_value(value: Any, where: str) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)  # the shortest text that reads back to the same double
    if isinstance(value, (str, os.PathLike)):
        return json.dumps(os.fspath(value), ensure_ascii=False)  # JSON's escapes are TOML's
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v, where) for v in value) + "]"
    raise Error(f"config {where}: {type(value).__name__} is not a configuration value "
                "(expected a number, string, bool or list)")


def config_toml_text(config: Mapping[str, Any]) -> str:
    """A configuration dict ({"loading": {"normal_stress_pa": 30e6}, "seed": 7}) as TOML text."""
    lines, tables = [], []

    def table(prefix: str, d: Mapping[str, Any]) -> tuple[list[str], list[tuple[str, Any]]]:
        body, sub = [], []
        for key, value in d.items():
            name = f"{prefix}.{key}" if prefix else str(key)
            if isinstance(value, Mapping):
                sub.append((name, value))
            else:
                body.append(f"{json.dumps(str(key))} = {_toml_value(value, name)}")
        return body, sub

    body, pending = table("", config)
    lines += body
    while pending:
        name, d = pending.pop(0)
        body, sub = table(name, d)
        tables.append(f"[{name}]")
        tables += body
        pending = sub + pending
    return "\n".join(lines + tables) + "\n"


class ProgressReport(dict):
    """One progress report, a dict:

    stage             "approach", "compaction" or "shear"
    step              the run's step
    shear_strain      the strain reached
    fraction_done     of the stage, 0..1; None where it is not known (approach, compaction: they
                      end when the plates meet the grains and when the stress has settled)
    elapsed_s         seconds since this call began
    steps_per_second  the recent stepping rate (None at the first report)
    seconds_left      of the stage, from its rate so far (None where not known)
    text              the command's progress line: stage, strain, friction, stress, step,
                      rate and time left

    str(report) is its text, so that progress=print prints one readable line a report.
    """

    def __str__(self) -> str:
        return self["text"]


ProgressCallback = Callable[[ProgressReport], Any]
Progress = ProgressCallback | Literal["auto", "bar"] | None


def _clock_text(seconds: float | None) -> str:
    if seconds is None:
        return "--:--"
    s = int(seconds)
    return f"{s // 3600}:{(s // 60) % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


class _Reports:
    """Turns the engine's reports (every 200 steps: also where Ctrl-C is seen) into
    ProgressReports, and passes on one at each stage's start and then one every `every_s`
    seconds at most."""

    def __init__(self, emit: ProgressCallback, every_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.emit, self.every_s, self.clock = emit, float(every_s), clock
        self.start = clock()
        self.last_emitted: float | None = None
        self.stage: str | None = None
        self.previous: tuple[float, int] | None = None  # (time, step) of the previous report
        self.rate: float | None = None
        self.stage_origin: tuple[float, float] | None = None  # (time, fraction) of the stage's first

    def __call__(self, raw: Mapping[str, Any]) -> None:
        now, step = self.clock(), int(raw["step"])
        if self.previous is not None and now > self.previous[0] and step > self.previous[1]:
            rate = (step - self.previous[1]) / (now - self.previous[0])
            self.rate = rate if self.rate is None else 0.7 * self.rate + 0.3 * rate
        self.previous = (now, step)
        fraction = raw.get("fraction_done")
        fraction = None if fraction is None or fraction < 0 else float(fraction)
        new_stage = raw["stage"] != self.stage
        if new_stage:
            self.stage, self.stage_origin = raw["stage"], None
        left = None
        if fraction is not None:
            if self.stage_origin is None:
                self.stage_origin = (now, fraction)
            elif fraction > self.stage_origin[1] and now > self.stage_origin[0]:
                t0, f0 = self.stage_origin
                left = (now - t0) * (1.0 - fraction) / (fraction - f0)
        if not new_stage and self.last_emitted is not None and now - self.last_emitted < self.every_s:
            return
        self.last_emitted = now
        rate_text = "--" if self.rate is None else f"{self.rate:.0f}"
        self.emit(ProgressReport(
            stage=raw["stage"], step=step, shear_strain=raw["shear_strain"], fraction_done=fraction,
            elapsed_s=now - self.start, steps_per_second=self.rate, seconds_left=left,
            text=f"{raw['text']}  step {step}  {rate_text} steps/s  left {_clock_text(left)}"))


def _in_notebook() -> bool:
    """Whether this Python is a Jupyter kernel (ipykernel)."""
    ipython = sys.modules.get("IPython")
    try:
        shell = ipython.get_ipython() if ipython is not None else None
        return shell is not None and "IPKernelApp" in shell.config
    except Exception:
        return False


def _tqdm_class(required: bool) -> Any:
    try:
        if _in_notebook():
            try:
                import ipywidgets  # noqa: F401  (tqdm's notebook bar is a widget)
                from tqdm.notebook import tqdm
                return tqdm
            except ImportError:
                pass  # the text bar, which a notebook shows as well
        from tqdm.std import tqdm
        return tqdm
    except ImportError:
        if required:
            raise Error("progress='bar' needs tqdm: apt-get install python3-tqdm (Debian) or pip install tqdm") from None
        return None


class _Bar:
    """A tqdm bar: the steps of approach and compaction (whose length is not known), then the
    share of the shear stage done with its time left; the progress line's numbers beside it."""

    def __init__(self, tqdm: Any) -> None:
        self.tqdm, self.bar, self.stage, self.step = tqdm, None, None, None

    def __call__(self, report: ProgressReport) -> None:
        fraction = report["fraction_done"]
        detail = report["text"].split("  step ")[0]
        detail = detail[len(report["stage"]):].strip() if detail.startswith(report["stage"]) else detail
        if self.bar is not None:
            self.bar.set_postfix_str(detail, refresh=False)
        if report["stage"] != self.stage:
            self.stage, self.step = report["stage"], report["step"]
            total = None if fraction is None else 1.0
            bar_format = ("{desc}: {n_fmt} steps [{elapsed}, {rate_fmt}{postfix}]" if fraction is None else
                          "{desc}: {percentage:3.0f}%|{bar}| [{elapsed}<{remaining}{postfix}]")
            if self.bar is None:
                self.bar = self.tqdm(total=total, desc=self.stage, bar_format=bar_format, unit=" steps",
                                     mininterval=0.5, dynamic_ncols=True)
                self.bar.set_postfix_str(detail, refresh=False)
            else:
                self.bar.set_description_str(self.stage, refresh=False)
                self.bar.bar_format = bar_format
                self.bar.reset(total=total)  # (shows the new stage with its own numbers)
        if fraction is None:
            self.bar.update(report["step"] - self.step)
            self.step = report["step"]
        else:
            self.bar.update(fraction - self.bar.n)

    def close(self, finished: bool) -> None:
        if self.bar is None:
            return
        if finished and self.bar.total:
            self.bar.update(self.bar.total - self.bar.n)
        self.bar.close()


def _progress_callback(progress: Progress, every_s: float) -> tuple[ProgressCallback | None, _Bar | None]:
    """(the callable the engine's reports go to, the bar to close at the end)."""
    if progress is None:
        return None, None
    if isinstance(progress, str):
        if progress not in ("auto", "bar"):
            raise Error(f"progress={progress!r}: expected 'bar' (a tqdm progress bar), 'auto' (a bar in a "
                        "notebook, nothing elsewhere), None, or a function taking one dict")
        if progress == "auto" and not _in_notebook():
            return None, None
        tqdm = _tqdm_class(required=progress == "bar")
        if tqdm is None:
            return None, None
        bar = _Bar(tqdm)
        return _Reports(bar, 0.0), bar
    if not callable(progress):
        raise Error("progress: expected a function taking one dict (stage, step, shear_strain, fraction_done, "
                    f"elapsed_s, steps_per_second, seconds_left, text), 'bar', 'auto' or None; got "
                    f"{type(progress).__name__}")
    return _Reports(progress, every_s), None


def _in_python_terms(message: str) -> str:
    """The engine's messages name the command line's ways (gouge run --resume DIR, -o); from
    Python the ways are gouge.resume(DIR) and simulate's `out`."""
    message = re.sub(r"gouge run --resume (.+?)(?=\)|$)", lambda m: f"gouge.resume({m.group(1)!r})", message,
                     flags=re.M)
    message = message.replace("choose another -o", "choose another out folder")
    message = re.sub(r"\(gouge run --allow-implausible ([^)\s]+)\)",
                     lambda m: f"(overrides=[\"checks.allow_implausible={m.group(1)}\"])", message)
    message = message.replace("(gouge run CONFIG -o NEW_FOLDER)", "(gouge.simulate(config, new_folder))")
    return message


def _stopped_note(run_dir: Path) -> str | None:
    try:
        status = json.loads((run_dir / "run_status.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if status.get("state") != "stopped":
        return None
    return (f"gouge: the run stopped with a checkpoint at step {status.get('step')}; "
            f"gouge.resume({os.fspath(run_dir)!r}) continues it with the same bits")


def _run(call: Callable[..., dict[str, Any]], run_dir: Path, progress: Progress, progress_every_s: float,
         progress_line: bool, threads: int | None, stop_after_steps: int | None, *args: Any) -> dict[str, Any]:
    callback, bar = _progress_callback(progress, progress_every_s)
    finished = False
    try:
        summary = call(*args, callback, bool(progress_line), int(threads or 0),
                       -1 if stop_after_steps is None else int(stop_after_steps))
        finished = summary["state"] == "finished"
        return summary
    except Error as e:
        raise Error(_in_python_terms(str(e))) from None
    except BaseException as e:  # Ctrl-C, or the callback's own exception: the run checkpointed
        note = _stopped_note(run_dir)
        if note:
            e.add_note(note)
        raise
    finally:
        if bar is not None:
            bar.close(finished)


def simulate(config: Config, out: PathLike, *, overrides: Sequence[str] | str = (), progress: Progress = "auto",
             progress_every_s: float = 1.0, progress_line: bool = False, threads: int | None = None,
             stop_after_steps: int | None = None) -> dict[str, Any]:
    """Runs a simulation into the folder `out` (which must not exist or be empty), as
    `gouge run CONFIG -o OUT --set ...` does.

    config     a dict of configuration keys ({"cell": {"particles": 300}}: docs/config.md), a
               path to a TOML file, or None for the built-in default
    overrides  "section.key=value" texts, as --set
    progress   "auto" (the default): a progress bar (tqdm) in a Jupyter notebook, nothing
               elsewhere; "bar": a progress bar anywhere; None: nothing; or a function, called
               with a ProgressReport (a dict: stage, step, shear_strain, fraction_done,
               elapsed_s, steps_per_second, seconds_left, text; str() of it is the text) at
               each stage's start and then every `progress_every_s` seconds at most
               (progress=print prints a line a second). An exception it raises stops the run
               with a checkpoint and is raised.
    progress_every_s  the least time between two calls of a progress function (0: every 200 steps)
    progress_line  print the command's progress line on stderr
    threads    OpenMP threads (results are the same bits for any count)
    stop_after_steps  checkpoint and stop after this many steps (state "stopped")
    Ctrl-C (KeyboardInterrupt) stops the run with a checkpoint: gouge.resume(out) continues it
    with the same bits. Returns {"state", "run_dir", "steps", "shear_strain", "wall_seconds",
    "particle_steps_per_second", "particles"}.
    """
    text, path, name = "", "", "<config dict>"
    if isinstance(config, Mapping):
        text = config_toml_text(config)
    elif isinstance(config, (str, os.PathLike)):
        path = os.fspath(config)
    elif config is not None:
        raise Error(f"config: expected a dict, a TOML file path or None, got {type(config).__name__}")
    if isinstance(overrides, str):
        overrides = [overrides]
    return _run(_gouge.simulate, Path(out), progress, progress_every_s, progress_line, threads, stop_after_steps,
                text, path, name, list(overrides), os.fspath(out))


def resume(run_dir: PathLike, *, progress: Progress = "auto", progress_every_s: float = 1.0,
           progress_line: bool = False, threads: int | None = None,
           stop_after_steps: int | None = None) -> dict[str, Any]:
    """Continues a stopped run from its checkpoint (gouge run --resume), with the same bits as
    a run that never stopped; the options are those of simulate()."""
    folder = Path(run_dir)
    if not folder.is_dir():
        raise Error(f"{folder}: no such run folder, nothing to resume")
    if not (folder / "config.toml").is_file():
        raise Error(f"{folder}: no config.toml, so no run to resume (gouge.simulate(config, {os.fspath(folder)!r}) "
                    "starts one)")
    return _run(_gouge.resume, Path(run_dir), progress, progress_every_s, progress_line, threads, stop_after_steps,
                os.fspath(run_dir))
