"""A gouge run folder (docs/run-folder.md) and its analysis (docs/analysis-files.md).

(This module was gouge.run until 0.1.0; `from gouge.run import Run` still works, while
gouge.run itself is now the function that runs a simulation, as `gouge run` does.)"""
from __future__ import annotations

import io
import json
import os
import tomllib
from collections.abc import Iterable, Sequence
from functools import cached_property
from pathlib import Path
from typing import Any, overload

import pandas as pd

from . import _gouge
from ._gouge import Error, Snapshot

PathLike = str | os.PathLike[str]

# What makes a folder a run folder: any of what `gouge run`, `gouge convert` or `gouge analyze`
# writes there (the report's test, src/report/run_report.cpp, with config.toml and the status).
_RUN_FOLDER_SIGNS = ("config.toml", "run_status.json", "timeseries.csv", "snapshots", "analysis")


def read_snapshot(path: PathLike) -> Snapshot:
    """One gouge snapshot file (.h5) as a gouge.Snapshot."""
    return _gouge.read_snapshot(os.fspath(path))


def read_timeseries(path: PathLike) -> pd.DataFrame:
    """timeseries.csv as a DataFrame: the columns of the file in its order (units in their
    names), read by gouge's own reader (a last line still being written is left out)."""
    path = Path(path)
    table = _gouge.read_timeseries(os.fspath(path))
    with open(path, encoding="utf-8") as f:
        header = [name.strip() for name in f.readline().rstrip("\r\n").split(",")]
    data = {}
    for name in header:
        if name == "stage" and table["stage"] is not None:
            data[name] = table["stage"]
        elif name in table["columns"]:
            data[name] = table["columns"][name]
    frame = pd.DataFrame(data)
    for name in ("step", "contacts"):  # whole numbers in the file
        if name in frame and frame[name].notna().all():
            frame[name] = frame[name].astype("int64")
    return frame


class SnapshotList(Sequence[Snapshot]):
    """The snapshots of a run, in step order, read from their files only when indexed."""

    def __init__(self, files: Iterable[Path]) -> None:
        self.files: list[Path] = list(files)

    def __len__(self) -> int:
        return len(self.files)

    @overload
    def __getitem__(self, index: int) -> Snapshot: ...
    @overload
    def __getitem__(self, index: slice) -> SnapshotList: ...

    def __getitem__(self, index: int | slice) -> Snapshot | SnapshotList:
        if isinstance(index, slice):
            return SnapshotList(self.files[index])
        return read_snapshot(self.files[index])

    @property
    def steps(self) -> list[int]:
        """The step of each snapshot, from its file name (snapshot_<step>.h5)."""
        return [int(f.stem.split("_")[-1]) for f in self.files]

    def __repr__(self) -> str:
        return f"<{len(self)} snapshots>"


def _check_run_folder(path: Path) -> None:
    if path.is_dir():
        if any((path / name).exists() for name in _RUN_FOLDER_SIGNS):
            return
        raise Error(f"{path}: not a gouge run folder (none of config.toml, run_status.json, timeseries.csv, "
                    f"snapshots/, analysis/ is there); gouge.simulate(config, {os.fspath(path)!r}) or "
                    f"`gouge run -o {os.fspath(path)}` makes one, `gouge convert` one from another code's dumps")
    if path.is_file():
        hint = "; a snapshot file is read with gouge.read_snapshot(path)" if path.suffix == ".h5" else ""
        raise Error(f"{path}: a file, not a run folder{hint}")
    raise Error(f"{path}: no such run folder")


class Run:
    """A run folder: gouge.Run("my_run").

    config            the resolved configuration (config.toml) as a dict
    status            run_status.json as a dict
    timeseries        timeseries.csv as a DataFrame (SI units in the column names)
    snapshots         the snapshots (lazy: each file is read when indexed)
    per_snapshot      analysis/per_snapshot.csv as a DataFrame (after `gouge analyze`)
    table2, correlations, friction_drops   the other analysis tables as DataFrames
    snapshot_analyses analysis/snapshots.jsonl: one dict per snapshot (curves, histograms)
    analysis_series   analysis_series.csv (a run with [analysis] every_steps = k) as a DataFrame
    breaks            bond_breaks.h5 (breakable grains) as a DataFrame, one row a break
    fragments(k)      the fragments of snapshot k (an index into snapshots) as a DataFrame

    A folder that holds nothing a run writes is refused here, not at first use.
    """

    def __init__(self, path: PathLike) -> None:
        self.path = Path(path)
        _check_run_folder(self.path)

    def __repr__(self) -> str:
        return f"gouge.Run({os.fspath(self.path)!r})"

    def _file(self, name: PathLike, made_by: str) -> Path:
        f = self.path / name
        if not f.is_file():
            raise Error(f"{f}: not there ({made_by})")
        return f

    def _analysis_file(self, name: str) -> Path:
        return self._file(Path("analysis") / name, f"run `gouge analyze {self.path}` first")

    @cached_property
    def config(self) -> dict[str, Any]:
        f = self._file("config.toml", "written by gouge run")
        try:
            with open(f, "rb") as fh:
                return tomllib.load(fh)
        except tomllib.TOMLDecodeError as e:
            raise Error(f"{f}: {e}") from None

    @property
    def status(self) -> dict[str, Any]:
        with open(self._file("run_status.json", "written by gouge run"), encoding="utf-8") as fh:
            return json.load(fh)

    @cached_property
    def timeseries(self) -> pd.DataFrame:
        return read_timeseries(self._file("timeseries.csv", "written by gouge run"))

    @property
    def snapshots(self) -> SnapshotList:
        return SnapshotList(sorted((self.path / "snapshots").glob("snapshot_*.h5")))

    @property
    def has_analysis(self) -> bool:
        return (self.path / "analysis" / "per_snapshot.csv").is_file()

    @cached_property
    def per_snapshot(self) -> pd.DataFrame:
        return pd.read_csv(self._analysis_file("per_snapshot.csv"))

    @cached_property
    def table2(self) -> pd.DataFrame:
        return pd.read_csv(self._analysis_file("summary_table2.csv"))

    @cached_property
    def correlations(self) -> pd.DataFrame:
        return pd.read_csv(self._analysis_file("correlations.csv"))

    @cached_property
    def friction_drops(self) -> pd.DataFrame:
        return pd.read_csv(self._analysis_file("friction_drops.csv"))

    @cached_property
    def snapshot_analyses(self) -> list[dict[str, Any]]:
        with open(self._analysis_file("snapshots.jsonl"), encoding="utf-8") as fh:
            return [json.loads(line) for line in fh if line.strip()]

    @property
    def has_analysis_series(self) -> bool:
        return (self.path / "analysis_series.csv").is_file()

    @cached_property
    def analysis_series(self) -> pd.DataFrame:
        """RUN_DIR/analysis_series.csv (docs/run-folder.md): the per-snapshot measures of `gouge
        analyze` taken during the run every `[analysis] every_steps` steps, one row a sample, the
        file's columns in its order (step, time_s, shear_strain, then per_snapshot.csv's measure
        columns; an empty cell, e.g. K_plus_1 of a sample that does not percolate, is NaN). Its
        steps are rows of timeseries.csv: join by step (the stage is there). A last line still
        being written by a live run is left out, as timeseries.csv's is."""
        f = self._file("analysis_series.csv", "written by gouge run with [analysis] every_steps = k > 0, "
                       "e.g. --set analysis.every_steps=200; run.has_analysis_series says whether it is there")
        text = f.read_text(encoding="utf-8")
        if not text.endswith("\n"):
            text = text[: text.rfind("\n") + 1]  # (a torn last row)
        if not text:
            raise Error(f"{f}: empty (not even its header line)")
        frame = pd.read_csv(io.StringIO(text))
        if "step" not in frame:
            raise Error(f"{f}:1: no column 'step' (not an analysis_series.csv?)")
        frame["step"] = frame["step"].astype("int64")
        return frame

    @cached_property
    def breaks(self) -> pd.DataFrame:
        """The run's broken bonds (RUN_DIR/bond_breaks.h5, docs/run-folder.md), one row a break in
        step order: the file's columns, a 3-vector column as three (midpoint_m -> midpoint_x_m,
        midpoint_y_m, midpoint_z_m). A run without breaks (or without breakable grains): an empty
        DataFrame with the same columns."""
        f = self.path / "bond_breaks.h5"
        return pd.DataFrame(_gouge.bond_break_columns(os.fspath(f) if f.is_file() else None))

    def fragments(self, k: int) -> pd.DataFrame:
        """The fragments of snapshot k (an index into .snapshots, as snapshots[k]: 0 the first,
        -1 the last), one row a fragment, largest first: the columns of
        analysis/fragments/snapshot_<step>.csv (docs/analysis-files.md). Read from that file when
        `gouge analyze` wrote it, else computed from the snapshot (and bond_breaks.h5) by the same
        code. A snapshot without bonds, of a run that broke none, has no fragments: gouge.Error."""
        files = self.snapshots.files
        if not files:
            raise Error(f"{self.path}: the run has no snapshots (snapshots/snapshot_*.h5)")
        if not isinstance(k, int) or isinstance(k, bool):
            raise Error(f"fragments({k!r}): expected an index into the run's {len(files)} snapshots (an int)")
        if not -len(files) <= k < len(files):
            raise Error(f"fragments({k}): the run has {len(files)} snapshots: expected 0 .. {len(files) - 1} "
                        f"(or -1 .. -{len(files)} from the end)")
        snapshot = files[k]
        table = self.path / "analysis" / "fragments" / f"{snapshot.stem}.csv"
        if table.is_file():
            return pd.read_csv(table)
        breaks = self.path / "bond_breaks.h5"
        text = _gouge.fragment_table(os.fspath(snapshot), os.fspath(breaks) if breaks.is_file() else None)
        return pd.read_csv(io.StringIO(text))
