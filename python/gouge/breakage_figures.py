"""The figures of a run of breakable grains (grains.kind = "aggregate"), drawn by `gouge figures`
beside the paper's (gouge.paper_figures) when the run has bonds:
  breakage_vs_strain  friction (timeseries.csv) above the bonds broken (timeseries.csv's
                      broken_bonds_tension and broken_bonds_shear, as a share of all bonds) and
                      the fractal dimension D of the fragment sizes (analysis/fragments.csv, with
                      its standard error, and the least-squares slope D_lsq) against shear strain
  size_distribution   N(>=d), the number of fragments at least d across, on log-log axes at a
                      few strains (analysis/fragments/snapshot_<step>.csv), each with its fitted
                      power law N = n_tail (d / x_min)^-D above x_min
  fracture_networks   the force network just before against just after each fracture event that
                      split a fragment (analysis/fracture_networks.csv: F_c, F_c/F_max, K+1 of the
                      in-run series around each event), one point per event on the line y = x,
                      with the rises and falls and the sign test of fracture_network_change.csv;
                      only when the run had the in-run series (analysis.every_steps)
A run without bonds (no bond columns in timeseries.csv, no analysis/fragments.csv) gets none.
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


FRACTURE_NETWORK_PANELS = (("F_c", "F$_c$ (N)"), ("F_c_rel", "F$_c$/F$_{max}$"), ("K_plus_1", "K+1 (particles)"))


def _analysis_table(folder, name):
    path = Path(folder) / "analysis" / name
    return pd.read_csv(path) if path.is_file() else None


def has_fracture_networks(folder):
    """Whether `gouge analyze` wrote analysis/fracture_networks.csv (a breakable run with the
    in-run series)."""
    return (Path(folder) / "analysis" / "fracture_networks.csv").is_file()


def fracture_networks(folder, figure):
    """After against before for F_c, F_c/F_max and K+1 at every splitting event (None without
    analysis/fracture_networks.csv or without an event in it)."""
    events = _analysis_table(folder, "fracture_networks.csv")
    if events is None or events.empty:
        return None
    change = _analysis_table(folder, "fracture_network_change.csv")
    fig = figure("fracture_networks")
    axes = fig.subplots(1, len(FRACTURE_NETWORK_PANELS))
    for ax, (metric, label) in zip(axes, FRACTURE_NETWORK_PANELS):
        if f"{metric}_before" not in events:
            ax.set_axis_off()
            continue
        before = events[f"{metric}_before"].to_numpy(dtype=float)
        after = events[f"{metric}_after"].to_numpy(dtype=float)
        known = np.isfinite(before) & np.isfinite(after)
        ax.plot(before[known], after[known], "o", ms=2.5, color="C3", alpha=0.7)
        if known.any():
            lo = min(before[known].min(), after[known].min())
            hi = max(before[known].max(), after[known].max())
            ax.plot([lo, hi], [lo, hi], color="0.5", lw=0.6)  # no change
        ax.set_xlabel(f"{label} before")
        ax.set_ylabel(f"{label} after")
        if change is not None and metric in set(change["metric"]):
            row = change[change["metric"] == metric].iloc[0]
            ax.set_title(f"{int(row['rises'])} up, {int(row['falls'])} down, p = {row['sign_test_p']:.2g}", fontsize=6)
    return fig
