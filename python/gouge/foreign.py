"""gouge.read: another code's dumps (docs/readers.md) as gouge.Snapshot objects."""
from __future__ import annotations

import os
import warnings
from collections.abc import Iterable
from typing import Any

from . import _gouge
from ._gouge import Snapshot

PathOrPaths = str | os.PathLike[str] | Iterable[str | os.PathLike[str]]


def _text(key: str, value: Any) -> Any:
    """A keyword's value as the command line would spell it."""
    if isinstance(value, (bool, float)) or key in ("box",):
        return value
    if isinstance(value, range) and value.step == 1 and len(value):
        return f"{value.start}-{value.stop - 1}"
    if isinstance(value, (list, tuple, set, frozenset)):
        items = sorted(value) if isinstance(value, (set, frozenset)) else value
        return (" " if key in ("columns", "plate_force_columns", "bond_columns", "broken_bond_columns")
                else ",").join(str(v) for v in items)
    return str(value)


def _paths(value: PathOrPaths) -> list[str]:
    if isinstance(value, (str, os.PathLike)):
        return [os.fspath(value)]
    return [os.fspath(v) for v in value]


def read(format: str, contacts: PathOrPaths, particles: PathOrPaths, **options: Any) -> list[Snapshot]:
    """Reads another code's run with gouge's readers, exactly as `gouge convert` and
    `gouge analyze --format` do, and returns its snapshots (gouge.Snapshot) in step order.

    format     "liggghts", "lammps", "esys-raw-with-id", "esys-raw-with-pos-id", "esys-raw2",
               "mercury" or "csv"
    contacts   file(s) or shell patterns ("post/contacts_*.dump"); particles likewise
    options    the command's options, "--" dropped and "-" written "_": columns="id force
               contactPoint", plate_types=2, top_ids=range(241, 481), bottom_ids="1-240",
               top_wall, bottom_wall, shear_axis="x", normal_axis="z", periodic="x",
               box=[xlo, xhi, ylo, yhi, zlo, zhi], timestep_s, esys_steps="0:1000",
               position_tolerance_m, allow_step_mismatch, drop_untouching_forces,
               csv_native_walls, pair_style, plate_forces (the snapshots then get the series'
               shear strain), plate_force_columns, plate_positions, plate_force_steps,
               esys_wall_order; breakable grains (LAMMPS): bonds and broken_bonds (file(s) or
               patterns, as contacts), bond_columns, broken_bond_columns="time id1 id2".
    Errors raise gouge.Error with the command's message (it names the option as --plate-types).
    What the reading infers (a step mapping) is told as a warning.
    """
    kwargs = {"format": format, "contacts": _paths(contacts), "particles": _paths(particles)}
    for key, value in options.items():
        if key in ("bonds", "broken_bonds") and value is not None:
            kwargs[key] = _paths(value)
        else:
            kwargs[key] = None if value is None else _text(key, value)
    return _gouge.read_foreign(kwargs, lambda note: warnings.warn(note, stacklevel=3))
