"""gouge.simulate / gouge.resume: a shear-cell run (docs/engine.md) into a run folder."""
import json
import math
import os

from . import _gouge
from ._gouge import Error


def _toml_value(value, where):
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


def config_toml_text(config):
    """A configuration dict ({"loading": {"normal_stress_pa": 30e6}, "seed": 7}) as TOML text."""
    lines, tables = [], []

    def table(prefix, d):
        body, sub = [], []
        for key, value in d.items():
            name = f"{prefix}.{key}" if prefix else str(key)
            if isinstance(value, dict):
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


def _run_options(progress, progress_line, threads, stop_after_steps):
    if progress is not None and not callable(progress):
        raise Error("progress: expected a function taking one dict (stage, step, shear_strain, "
                    "fraction_done, text), or None")
    return (progress, bool(progress_line), int(threads or 0),
            -1 if stop_after_steps is None else int(stop_after_steps))


def simulate(config, out, *, overrides=(), progress=None, progress_line=False, threads=None,
             stop_after_steps=None):
    """Runs a simulation into the folder `out` (which must not exist or be empty), as
    `gouge run CONFIG -o OUT --set ...` does.

    config     a dict of configuration keys ({"cell": {"particles": 300}}: docs/config.md), a
               path to a TOML file, or None for the built-in default
    overrides  "section.key=value" texts, as --set
    progress   called every 200 steps with {"stage", "step", "shear_strain", "fraction_done",
               "text"}; an exception it raises stops the run with a checkpoint and is raised
    progress_line  print the command's progress line on stderr
    threads    OpenMP threads (results are the same bits for any count)
    stop_after_steps  checkpoint and stop after this many steps (state "stopped")
    Ctrl-C (KeyboardInterrupt) stops the run with a checkpoint: gouge.resume(out) continues it
    with the same bits. Returns {"state", "run_dir", "steps", "shear_strain", ...}.
    """
    text, path, name = "", "", "<config dict>"
    if isinstance(config, dict):
        text = config_toml_text(config)
    elif isinstance(config, (str, os.PathLike)):
        path = os.fspath(config)
    elif config is not None:
        raise Error(f"config: expected a dict, a TOML file path or None, got {type(config).__name__}")
    if isinstance(overrides, str):
        overrides = [overrides]
    return _gouge.simulate(text, path, name, list(overrides), os.fspath(out),
                           *_run_options(progress, progress_line, threads, stop_after_steps))


def resume(run_dir, *, progress=None, progress_line=False, threads=None, stop_after_steps=None):
    """Continues a stopped run from its checkpoint (gouge run --resume), with the same bits as
    a run that never stopped; the options are those of simulate()."""
    return _gouge.resume(os.fspath(run_dir), *_run_options(progress, progress_line, threads, stop_after_steps))
