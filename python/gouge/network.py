"""gouge.analyze: the percolation measures of a contact network (docs/analysis.md), by the C++
code of `gouge analyze`, for a gouge.Snapshot or for any network given as numpy arrays."""
from __future__ import annotations

import warnings
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from . import _gouge
from ._gouge import Error, Snapshot

ROLE_GOUGE, ROLE_TOP, ROLE_BOTTOM = 0, 1, 2
WALL_BOTTOM, WALL_TOP = -1, -2  # a contact's second end may be a wall (core/snapshot.h)
WALL_LOWEST = -5                 # -3 / -4 side walls, -5 any other wall: not in the network

# What a spanning cluster's entry keeps when the particles have no positions.
_TOPOLOGY_KEYS = ("label", "size", "contacts", "top_particles", "bottom_particles", "particle_ids",
                  "chain_length", "backbone", "dangling")


def _number(value: Any, unit: str = "") -> str:
    return "None" if value is None else f"{value:.4g}{unit}"


class NetworkAnalysis(dict):
    """The object `gouge analyze --json` prints for a snapshot (docs/analysis-files.md,
    snapshots.jsonl), as a dict, with the particle ids of every spanning cluster added under
    thresholds[k]["spanning"][l]["particle_ids"]. The headline numbers are attributes too,
    named as the dict's keys and the analysis files' columns (F_c_rel: F_c / F_max)."""

    F_c = property(lambda self: self["F_c"], doc="percolation threshold, N (None: never spans)")
    F_max = property(lambda self: self["F_max"], doc="largest force, N")
    F_mean = property(lambda self: self["F_mean"], doc="mean force, N")
    F_c_rel = property(lambda self: self["F_c_rel"], doc="F_c / F_max (per_snapshot.csv's F_c_rel)")
    F_c_over_F_mean = property(lambda self: self["F_c_over_F_mean"], doc="F_c / F_mean")
    K_plus_1 = property(lambda self: self["K_plus_1"], doc="particles in the spanning cluster at F_c")
    chain_length = property(lambda self: self["chain_length"],
                            doc="fewest particles on a bottom-to-top path inside the K+1 cluster")
    backbone = property(lambda self: self["backbone"],
                        doc="particles of the K+1 cluster on at least one self-avoiding bottom-to-top path")
    dangling = property(lambda self: self["dangling"], doc="K_plus_1 - backbone: the cluster's dangling branches")

    @property
    def F_c_over_F_max(self) -> float | None:
        """Deprecated: F_c_rel, the name of the dict's key and of the analysis files' column."""
        warnings.warn("NetworkAnalysis.F_c_over_F_max is deprecated: use F_c_rel (the same number, named as in "
                      "per_snapshot.csv and snapshots.jsonl)", DeprecationWarning, stacklevel=2)
        return self["F_c_rel"]

    def threshold(self, name: str = "1Fc") -> dict[str, Any]:
        """The result at a named threshold ("1Fc", "0.9Fc", "0.3Fmax", "2Fmean", "0.001N")."""
        for t in self["thresholds"]:
            if t["name"] == name:
                return t
        names = ", ".join(t["name"] for t in self["thresholds"])
        raise Error(f"threshold '{name}': not analysed (analysed: {names}; pass thresholds=[...])")

    def spanning_clusters(self, threshold: str = "1Fc") -> list[np.ndarray]:
        """The particle ids of each distinct spanning cluster at the threshold, largest first."""
        return [c["particle_ids"] for c in self.threshold(threshold)["spanning"]]

    def __repr__(self) -> str:
        # The dict itself holds every cluster's particle ids and every curve (tens of kB): the
        # repr gives the headline numbers; dict(a) or a["thresholds"] shows the rest.
        names = [t.get("name", "?") for t in self.get("thresholds", [])]
        shown = ", ".join(names[:4]) + (f", ... ({len(names)})" if len(names) > 4 else "")
        return (f"<gouge.NetworkAnalysis F_c={_number(self.get('F_c'), ' N')} "
                f"F_c_rel={_number(self.get('F_c_rel'))} K_plus_1={self.get('K_plus_1')} "
                f"F_mean={_number(self.get('F_mean'), ' N')} F_max={_number(self.get('F_max'), ' N')} "
                f"contacts={self.get('n_force_contacts', '?')} thresholds=[{shown}]; a dict of {len(self)} keys>")

    def _repr_pretty_(self, printer: Any, cycle: bool) -> None:  # IPython and Jupyter
        printer.text(repr(self))


def _array(value: Any, name: str, dtype: Any, shape_text: str, ndim: tuple[int, ...]) -> np.ndarray:
    a = np.asarray(value)
    if a.ndim not in ndim:
        raise Error(f"{name}: expected an array of shape {shape_text}, got shape {a.shape}")
    if np.issubdtype(dtype, np.integer):
        if a.size and not np.issubdtype(a.dtype, np.integer) and not np.all(np.mod(a, 1) == 0):
            raise Error(f"{name}: expected whole numbers (particle indices or ids)")
    elif a.size and not np.issubdtype(a.dtype, np.number):
        raise Error(f"{name}: expected numbers, got {a.dtype}")
    return np.ascontiguousarray(a, dtype=dtype)


def _threshold_list(thresholds: Sequence[str] | str | None) -> list[str] | None:
    """thresholds=["0.9Fc", "2Fmean"]; one given alone ("0.9Fc") is a list of one, not of letters."""
    if thresholds is None:
        return None
    return [thresholds] if isinstance(thresholds, str) else [str(t) for t in thresholds]


def _roles(n: int, roles: ArrayLike | None, top: ArrayLike | None, bottom: ArrayLike | None) -> np.ndarray:
    if roles is not None:
        r = _array(roles, "roles", np.int64, f"({n},)", (1,))
        if len(r) != n:
            raise Error(f"roles: {len(r)} entries for {n} particles")
        if np.any((r < 0) | (r > 2)):
            raise Error("roles: expected 0 (gouge), 1 (top boundary) or 2 (bottom boundary)")
        return r.astype(np.uint8)
    r = np.zeros(n, dtype=np.uint8)
    for value, role, name in ((top, ROLE_TOP, "top"), (bottom, ROLE_BOTTOM, "bottom")):
        if value is None:
            continue
        v = np.asarray(value)
        if v.dtype == bool:
            if v.shape != (n,):
                raise Error(f"{name}: a boolean mask needs one entry per particle ({n}), got {v.shape}")
            r[v] = role
        else:
            idx = _array(v, name, np.int64, "(k,) of particle indices", (1,))
            if np.any((idx < 0) | (idx >= n)):
                raise Error(f"{name}: particle indices must be in 0..{n - 1}")
            r[idx] = role
    return r


def analyze(snapshot: Snapshot | None = None, *, ends: ArrayLike | None = None, forces: ArrayLike | None = None,
            roles: ArrayLike | None = None, top: ArrayLike | None = None, bottom: ArrayLike | None = None,
            n_particles: int | None = None, particle_ids: ArrayLike | None = None,
            positions: ArrayLike | None = None, radii: ArrayLike | None = None, branches: ArrayLike | None = None,
            box: tuple[ArrayLike, ArrayLike] | None = None, periodic: Sequence[bool] = (False, False, False),
            shear_axis: int = 0, normal_axis: int = 2, thresholds: Sequence[str] | str | None = None,
            force: Literal["total", "normal"] = "total") -> NetworkAnalysis:
    """The force-network measures of one snapshot, as `gouge analyze` computes them.

    Either a gouge.Snapshot (from gouge.Run, gouge.read, gouge.read_snapshot), or a network:
      ends       (C, 2) the two particles of each contact: indices 0..N-1 (or ids, with
                 particle_ids); a second end of -1 / -2 is the bottom / top wall
      forces     (C, 3) force vectors (on the first particle from the second) or (C,) magnitudes
      roles      (N,) 0 gouge, 1 top boundary, 2 bottom boundary; or instead
      top, bottom  the boundary particles as index arrays or boolean masks
      positions  (N, 3) m, radii (N,) m, branches (C, 3) m, box ((lo), (hi)), periodic (3 bools):
                 only for the cluster shapes and the orientations (left out without positions
                 or force vectors)
    thresholds: e.g. ["0.9Fc", "0.5Fc", "0.3Fmax", "2Fmean", "1e-3N"] (1Fc always first;
    default that of gouge analyze); force: "total" |f_n + f_t| or "normal" |f_n|.
    Returns a NetworkAnalysis (a dict: F_c, F_c_rel, K_plus_1, thresholds, ...).
    """
    if snapshot is not None:
        if not isinstance(snapshot, Snapshot):
            raise Error(f"analyze: expected a gouge.Snapshot, got {type(snapshot).__name__} "
                        "(or give the network as ends=..., forces=...)")
        return NetworkAnalysis(_gouge.analyze_snapshot(snapshot, _threshold_list(thresholds), force))
    if ends is None or forces is None:
        raise Error("analyze: give a gouge.Snapshot, or the network as ends=(C, 2) and forces=(C,) or (C, 3)")
    ends = _array(ends, "ends", np.int64, "(C, 2)", (2,))
    if ends.shape[1] != 2:
        raise Error(f"ends: expected an array of shape (C, 2), got shape {ends.shape}")
    c = len(ends)
    f = _array(forces, "forces", np.float64, f"({c},) or ({c}, 3)", (1, 2))
    if len(f) != c or (f.ndim == 2 and f.shape[1] != 3):
        raise Error(f"forces: expected shape ({c},) or ({c}, 3) for {c} contacts, got {f.shape}")
    vectors = f.ndim == 2
    if not vectors:
        if np.any(~(f >= 0)):
            raise Error("forces: magnitudes must be >= 0 (and not NaN)")
        f = np.column_stack([f, np.zeros(c), np.zeros(c)])  # F = |f| either way
    if n_particles is None:
        for known in (roles, particle_ids, positions, radii):
            if known is not None:
                n_particles = len(known)
                break
        else:
            n_particles = int(ends.max()) + 1 if c and particle_ids is None else 0
    n = int(n_particles)
    ids = np.arange(n, dtype=np.int64) if particle_ids is None else _array(particle_ids, "particle_ids", np.int64, f"({n},)", (1,))
    if particle_ids is None and c and (ends[:, 0].min() < 0 or ends.max() >= n or ends[:, 1].min() < WALL_LOWEST):
        raise Error(f"ends: particle indices must be in 0..{n - 1} (a second end may be a wall: -1 bottom, "
                    "-2 top, -3 to -5 others)")
    has_positions = positions is not None
    pos = np.zeros((n, 3)) if positions is None else _array(positions, "positions", np.float64, f"({n}, 3)", (2,))
    rad = np.zeros(n) if radii is None else _array(radii, "radii", np.float64, f"({n},)", (1,))
    br = np.zeros((c, 3)) if branches is None else _array(branches, "branches", np.float64, f"({c}, 3)", (2,))
    if box is None:
        lo = pos.min(axis=0) - (rad.max() if n else 0) if n else np.zeros(3)
        hi = pos.max(axis=0) + (rad.max() if n else 0) if n else np.ones(3)
        hi = np.where(hi > lo, hi, lo + 1.0)
    else:
        lo, hi = (np.asarray(b, dtype=np.float64) for b in box)
    result = _gouge.analyze_snapshot(
        _gouge.make_snapshot(ids, _roles(n, roles, top, bottom), rad, pos, ends[:, 0].copy(), ends[:, 1].copy(),
                             f, np.zeros((c, 3)), br, np.zeros((c, 3)), lo, hi, [bool(p) for p in periodic],
                             int(shear_axis), int(normal_axis), 0, 0.0, 0.0, "numpy"),
        _threshold_list(thresholds), force)
    if not (has_positions or branches is not None):
        for t in result["thresholds"]:
            t["spanning"] = [{k: s[k] for k in _TOPOLOGY_KEYS if k in s} for s in t["spanning"]]
    if not vectors:
        result["orientation"] = None
    return NetworkAnalysis(result)
