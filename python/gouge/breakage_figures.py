"""The figures of a run of breakable grains (grains.kind = "aggregate"), drawn by `gouge figures`
beside the paper's (gouge.paper_figures) when the run has bonds:
  breakage_vs_strain  friction (timeseries.csv) above the bonds broken (timeseries.csv's
                      broken_bonds_tension and broken_bonds_shear, as a share of all bonds) and
                      the fractal dimension D of the fragment sizes (analysis/fragments.csv, with
                      its standard error, and the least-squares slope D_lsq) against shear strain
  size_distribution   N(>=d), the number of fragments at least d across, on log-log axes at a
                      few strains (analysis/fragments/snapshot_<step>.csv), each with its fitted
                      power law N = n_tail (d / x_min)^-D above x_min
A run without bonds (no bond columns in timeseries.csv, no analysis/fragments.csv) gets neither.
"""
from pathlib import Path

import numpy as np
import pandas as pd

from ._run import read_timeseries

BREAKAGE_FIGURES = ("breakage_vs_strain", "size_distribution")
BOND_COLUMNS = ("intact_bonds", "broken_bonds_tension", "broken_bonds_shear")
SIZE_DISTRIBUTION_SNAPSHOTS = 4  # strains drawn when none are asked for


def _timeseries(folder):
    path = Path(folder) / "timeseries.csv"
    return read_timeseries(path) if path.is_file() else None


def _fragments(folder):
    path = Path(folder) / "analysis" / "fragments.csv"
    return pd.read_csv(path) if path.is_file() else None


def has_bonds(folder):
    """Whether the run folder is one of breakable grains: timeseries.csv counts bonds, or
    `gouge analyze` wrote analysis/fragments.csv."""
    ts = _timeseries(folder)
    return (ts is not None and all(c in ts for c in BOND_COLUMNS)) or _fragments(folder) is not None


def _shear_rows(ts):
    return ts[ts["stage"] == "shear"] if "stage" in ts else ts


def breakage_vs_strain(folder, figure, window_band=None):
    """Friction, broken bonds and D against shear strain (None without bonds). `figure` makes
    the empty Figure (paper_figures' size and style), `window_band(ax)` marks a strain window."""
    ts = _timeseries(folder)
    fr = _fragments(folder)
    bonded_ts = ts is not None and all(c in ts for c in BOND_COLUMNS)
    if not bonded_ts and fr is None:
        return None
    fig = figure("breakage_vs_strain")
    mu, broken, dim = fig.subplots(3, 1, sharex=True, height_ratios=[1, 1, 1.2])
    if ts is not None:
        shear = _shear_rows(ts)
        x = shear["shear_strain"].to_numpy(dtype=float)
        mu.plot(x, shear["friction"].to_numpy(dtype=float), color="k", lw=0.8, label="friction")
        if bonded_ts:
            total = (shear["intact_bonds"] + shear["broken_bonds_tension"] + shear["broken_bonds_shear"]).to_numpy(dtype=float)
            share = np.where(total > 0, 100.0 / np.where(total > 0, total, 1.0), np.nan)
            tension = shear["broken_bonds_tension"].to_numpy(dtype=float)
            shear_broken = shear["broken_bonds_shear"].to_numpy(dtype=float)
            broken.plot(x, (tension + shear_broken) * share, color="k", label="all")
            broken.plot(x, tension * share, color="C3", ls="--", label="tension")
            broken.plot(x, shear_broken * share, color="C0", ls=":", label="shear")
            broken.legend(ncols=3, fontsize=6, loc="lower right")
    mu.set_ylabel("friction μ")
    broken.set_ylabel("broken bonds (%)")
    if fr is not None:
        fit = fr[fr["D"].notna()]
        x = fit["shear_strain"].to_numpy(dtype=float)
        dim.errorbar(x, fit["D"].to_numpy(dtype=float), yerr=fit["D_error"].to_numpy(dtype=float),
                     fmt="o-", color="C2", ms=3, capsize=1.5, label="D (max. likelihood)")
        dim.plot(x, fit["D_lsq"].to_numpy(dtype=float), "s", color="C2", mfc="none", label="D$_{lsq}$")
        dim.legend(fontsize=6, loc="best")
    dim.set_ylabel("D of N(>d) ~ d$^{-D}$")
    dim.set_xlabel("shear strain")
    if window_band is not None:
        for ax in (mu, broken, dim):
            window_band(ax)
    return fig


def _table_of(folder, row):
    """A fragments.csv row's fragment table (None when gouge analyze wrote none for it)."""
    path = Path(folder) / "analysis" / "fragments" / (Path(str(row["file"])).stem + ".csv")
    return pd.read_csv(path) if path.is_file() else None


def size_distribution_rows(folder, strains=None):
    """The fragments.csv rows whose sizes size_distribution draws: the row nearest each of
    `strains`, or SIZE_DISTRIBUTION_SNAPSHOTS evenly spread from the first to the last row with
    a fragment table."""
    fr = _fragments(folder)
    if fr is None or fr.empty:
        return fr.iloc[0:0] if fr is not None else None
    with_table = fr[[(_table_of(folder, r) is not None) for _, r in fr.iterrows()]]
    if with_table.empty:
        return with_table
    if strains is None:
        n = min(SIZE_DISTRIBUTION_SNAPSHOTS, len(with_table))
        picks = sorted(set(np.linspace(0, len(with_table) - 1, n).round().astype(int)))
    else:
        s = with_table["shear_strain"].to_numpy(dtype=float)
        picks = sorted(set(int(np.nanargmin(np.abs(s - g))) for g in strains))
    return with_table.iloc[picks]


def size_distribution(folder, figure, strains=None):
    """N(>=d) against d, log-log, at the rows of size_distribution_rows, with each fit (None
    without fragment tables)."""
    rows = size_distribution_rows(folder, strains)
    if rows is None or rows.empty:
        return None
    fig = figure("size_distribution")
    ax = fig.subplots()
    for k, (_, row) in enumerate(rows.iterrows()):
        table = _table_of(folder, row)
        d = np.sort(table["diameter_m"].to_numpy(dtype=float))[::-1]
        # N(>=d): every fragment at least d across (equal diameters all count).
        ascending = d[::-1]
        n_at_least = (len(d) - np.searchsorted(ascending, d, side="left")).astype(float)
        label = f"γ = {row['shear_strain']:.3g}"
        ax.plot(d * 1e6, n_at_least, ".-", color=f"C{k}", ms=2, lw=0.6, label=label)
        D, x_min, n_tail = row["D"], row["x_min_m"], row["n_tail"]
        if np.isfinite(D) and np.isfinite(x_min) and n_tail > 0:
            dd = np.geomspace(x_min, d.max(), 50)
            ax.plot(dd * 1e6, n_tail * (dd / x_min) ** -D, ls="--", color=f"C{k}", lw=0.8,
                    label=f"fit D = {D:.2f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("fragment diameter d (μm)")
    ax.set_ylabel("N(≥d) (fragments)")
    ax.legend(fontsize=6)
    return fig
