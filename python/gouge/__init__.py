"""gouge from Python: run folders, the force-network analysis, other codes' dumps, simulations
and the paper's figures (docs/python.md).

    import gouge
    gouge.simulate({"run": {"shear_strain": 0.1}}, "short_run")   # or gouge.run(config, out)
    run = gouge.Run("short_run")             # config, time series, snapshots, analysis tables
    a = gouge.analyze(run.snapshots[-1])     # F_c, F_c_rel (F_c/F_max), K+1, spanning clusters
    snaps = gouge.read(format="liggghts", contacts="post/contacts_*.dump",
                       particles="post/data.file", plate_types=2, columns="id force contactPoint")
    gouge.figures(run)                       # -> short_run/figures/*.png

The numbers come from the same C++ code as the gouge command (the compiled module
gouge._gouge); its errors are raised as gouge.Error (a ValueError) with the command's message.
"""
import os as _os
import sys as _sys
from pathlib import Path as _Path
from typing import Any as _Any


def _import_error(what: str, cause: BaseException) -> ImportError:
    here = _Path(__file__).resolve().parent
    built = sorted(p.name for p in here.glob("_gouge*"))
    return ImportError(
        f"gouge: {what} ({cause}).\n"
        f"  This Python: {_sys.executable} ({_sys.version.split()[0]}); gouge's compiled module here: "
        f"{', '.join(built) or 'none'}.\n"
        "  gouge runs on the Python it was built for, with numpy and pandas (on Debian 12: /usr/bin/python3 "
        "with python3-numpy, python3-pandas, python3-matplotlib; scripts/install-deps.sh). Run your script with "
        "that Python, or install gouge into a venv made from it: /usr/bin/python3 -m venv --system-site-packages "
        "V && V/bin/pip install --no-build-isolation . (docs/python.md)")


if _sys.version_info < (3, 11):
    raise ImportError(f"gouge needs Python 3.11 or newer; this is {_sys.version.split()[0]} ({_sys.executable})")
try:
    from . import _gouge
except ImportError as _e:
    raise _import_error("its compiled module gouge._gouge does not load in this Python", _e) from _e
try:
    import numpy as _numpy  # noqa: F401
    import pandas as _pandas  # noqa: F401
except ImportError as _e:
    raise _import_error(f"this Python has no {getattr(_e, 'name', None) or 'numpy/pandas'}", _e) from _e

__version__: str = _gouge.__version__

from collections.abc import Sequence as _Sequence  # noqa: E402

from . import _run  # noqa: E402
from . import simulation as _simulation  # noqa: E402
from ._gouge import Error, Snapshot  # noqa: E402
from ._run import Run, read_snapshot  # noqa: E402
from .foreign import read  # noqa: E402
from .network import NetworkAnalysis, analyze  # noqa: E402
from .simulation import ProgressReport, resume, simulate  # noqa: E402

# gouge.run is the function below (the command's `gouge run`); the module that was gouge.run is
# gouge._run, and stays importable by its old name (from gouge.run import Run).
_sys.modules[__name__ + ".run"] = _run


def run(config: _simulation.Config = None, out: _simulation.PathLike | None = None, *,
        overrides: _Sequence[str] | str = (), progress: _simulation.Progress = "auto", progress_every_s: float = 1.0,
        progress_line: bool = False, threads: int | None = None,
        stop_after_steps: int | None = None) -> dict[str, _Any]:
    """gouge.run(config, out, ...): a simulation into the folder `out`, as `gouge run CONFIG -o
    OUT` does; the same as gouge.simulate, with its options (overrides, progress, threads, ...).
    To open a run folder that is there already: gouge.Run(path)."""
    if out is None:
        if isinstance(config, (str, _os.PathLike)) and _Path(config).is_dir():
            raise Error(f"gouge.run(config, out) runs a simulation into the folder out, as `gouge run`; to open "
                        f"the run folder {_os.fspath(config)}, use gouge.Run({_os.fspath(config)!r})")
        raise Error("gouge.run(config, out): give the folder to write the run into (as gouge run's -o), "
                    "e.g. gouge.run(None, 'my_run') for the built-in default cell")
    return simulate(config, out, overrides=overrides, progress=progress, progress_every_s=progress_every_s,
                    progress_line=progress_line, threads=threads, stop_after_steps=stop_after_steps)


def figures(run: Run | _simulation.PathLike, out_dir: _simulation.PathLike | None = None,
            format: str = "png", strain_window: tuple[float, float] | None = None) -> list[_Path]:
    """The paper's figures of a run (a Run or a folder) as files; returns their paths.
    gouge.paper_figures says what each figure is."""
    from . import paper_figures  # matplotlib only when figures are asked for
    return paper_figures.write_figures(run, out_dir=out_dir, format=format, strain_window=strain_window)


__all__ = ["__version__", "Error", "Snapshot", "Run", "read_snapshot", "analyze", "NetworkAnalysis", "read",
           "simulate", "resume", "run", "ProgressReport", "figures"]
