"""The paper's figures of a run or a campaign as publication files (matplotlib, no display):
`gouge figures RUN_DIR`, gouge.figures(run), or python3 -m gouge.paper_figures RUN_DIR.

Of a run folder (Fig. 4 needs timeseries.csv, the others `gouge analyze RUN_DIR`):
  fig4_friction        friction (top, bottom, mean) and normal stress against shear strain
  fig5_orientation     polar histograms of the strong forces (F > F_mean, weighted by F) in the
                       shear-normal (x-z, the paper's 5a) and shear-transverse (x-y, 5b) planes,
                       one outline per snapshot coloured by strain, and the principal fabric
                       direction against strain, as angles to the shear direction seen with the
                       top plate moving to the left (the paper's view)
  fig6a_kp1_fc_friction  friction (timeseries.csv) above K+1 (with the backbone and the chain
                       length of its cluster) and F_c/F_max against strain
  fig6b_kp1_vs_fc      K+1 against F_c/F_max, coloured by strain
Figs. 6a and 6b draw RUN_DIR/analysis_series.csv too where the run wrote one ([analysis]
every_steps): the measures at every sample, the snapshots' as markers on top.
  forces_vs_strain     F_max, F_c and F_mean against strain (the run's counterpart of the
                       paper's Fig. S2, which is against normal stress across runs)
  percolation_curve    spanning clusters and largest cluster against F_t/F_max (last snapshot)
  force_distribution   P(F/F_mean) of the last snapshot
Figs. 5, 6a, 6b and forces_vs_strain show the snapshots of Table 2 (the shear stage; the
snapshot at the end of compaction, at strain 0, left out) within the strain window.
Of a campaign's output folder (figs_s1_s2.csv, docs/campaign.md):
  figS1_kp1_vs_stress  K+1 against normal stress, one series per grain size
  figS2_forces_vs_stress  F_c, F_mean, F_max against normal stress, per grain size
Of a run of breakable grains also (gouge.breakage_figures; none for a run without bonds):
  breakage_vs_strain   friction, broken bonds and the fractal dimension D against strain
  size_distribution    N(>=d) of the fragments at a few strains, log-log, with the fitted power law
  fracture_networks    F_c, F_c/F_max, K+1 just before against just after each grain split (with the
                       in-run series, analysis.every_steps, only)
Each is one file, one journal column wide (3.5 in, 89 mm), 8 pt text.
"""
import argparse
import math
import os
import re
import sys
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib import colormaps, rc_context
from matplotlib.cm import ScalarMappable
from matplotlib.colors import ListedColormap, Normalize
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator, NullFormatter

from . import breakage_figures
from ._gouge import Error
from .run import Run

COLUMN_WIDTH_IN = 3.5  # one journal column (AGU, Elsevier: 84-90 mm)
PNG_DPI = 600
HEIGHT_IN = {"fig4_friction": 3.2, "fig5_orientation": 3.4, "fig6a_kp1_fc_friction": 3.2,
             "breakage_vs_strain": 3.6, "fracture_networks": 1.6}  # others: DEFAULT_HEIGHT_IN
DEFAULT_HEIGHT_IN = 2.6
STYLE = {"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7,
         "ytick.labelsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6,
         "lines.markersize": 3, "legend.frameon": False, "svg.fonttype": "none"}
STRAIN = "shear strain"
# The paper's window of Figs. 4-6 (om015): the strain at which a friction drop is studied.
PAPER_WINDOW = (0.66, 0.8)
# Dark to light grey with strain, as the paper's Fig. 5; never white (the background).
STRAIN_CMAP = ListedColormap(colormaps["gray"](np.linspace(0.0, 0.75, 256)), name="strain_greys")
# The figures drawn from `gouge analyze`'s files, and those of them that show the snapshots of
# the strain window.
ANALYSIS_FIGURES = ("fig5_orientation", "fig6a_kp1_fc_friction", "fig6b_kp1_vs_fc", "forces_vs_strain",
                    "percolation_curve", "force_distribution")
# A run that reaches the paper's window, with snapshots that resolve it (the paper: 50 in it).
PAPER_WINDOW_RUN = ("--set run.shear_strain=1 --set output.snapshot_every_strain=0.003 "
                    "--set output.snapshot_from_strain=0.6")


class FiguresWarning(UserWarning):
    """A figure left out or drawn from less than asked (`gouge figures` prints it as a warning)."""


class Figures(dict):
    """{name: matplotlib Figure}; `missing` names the figures left out and why."""

    def __init__(self):
        super().__init__()
        self.missing = {}


def _figure(name):
    return Figure(figsize=(COLUMN_WIDTH_IN, HEIGHT_IN.get(name, DEFAULT_HEIGHT_IN)), layout="constrained")


def _log_axis(ax, axis="y", subs=(1.0, 2.0, 5.0)):
    """A log axis whose ticks (1, 2, 5, 10, 20, ... by default) are written as numbers (as the report's)."""
    (ax.set_yscale if axis == "y" else ax.set_xscale)("log")
    a = ax.yaxis if axis == "y" else ax.xaxis
    a.set_major_locator(LogLocator(subs=subs))
    a.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    a.set_minor_formatter(NullFormatter())


def _log_if_wide(ax, values, axis="y", subs=(1.0, 2.0, 5.0)):
    """A log axis where the values span at least a factor of 10 (as the report's plots)."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v) & (v > 0)]
    if len(v) and v.max() >= 10 * v.min():
        _log_axis(ax, axis, subs)


def _min_strain(run):
    """`gouge analyze --min-strain` of this analysis (summary_table2.md says it), else 0."""
    md = Path(run.path) / "analysis" / "summary_table2.md"
    m = re.search(r"at shear strain >= ([-+0-9.eE]+)", md.read_text()) if md.is_file() else None
    return float(m.group(1)) if m else 0.0


def table2_snapshots(run):
    """The rows of per_snapshot.csv that are Table 2's snapshots (a boolean array): in the shear
    stage (the `stage` column; empty without timeseries.csv) and at a shear strain at or above
    `gouge analyze --min-strain`; the snapshot at the end of compaction (strain 0: friction about
    0, as no shear stress has built up) is left out whichever timeseries row is nearest to it.
    The one rule of Figs. 5, 6a, 6b and forces_vs_strain."""
    ps = run.per_snapshot
    stage = ps["stage"].fillna("").astype(str) if "stage" in ps else pd.Series([""] * len(ps))
    strain = ps["shear_strain"].to_numpy(dtype=float)
    at_zero = strain <= 0
    below = strain < _min_strain(run)
    return (stage.isin(["shear", ""]).to_numpy()) & ~at_zero & ~below


def _in_window(strains, window):
    s = np.asarray(strains, dtype=float)
    return np.ones(len(s), bool) if window is None else (s >= window[0]) & (s <= window[1])


def _strain_list(strains):
    s = [f"{v:.3g}" for v in strains if np.isfinite(v)]
    if len(s) <= 12:
        return ", ".join(s) or "none"
    return f"{len(s)} from {s[0]} to {s[-1]}"


def _shear_timeseries(run, window=None):
    ts = run.timeseries
    if "stage" in ts:
        ts = ts[ts["stage"] == "shear"]
    return ts[_in_window(ts["shear_strain"], window)]


def _window_band(ax, window):
    """The strain window marked as the paper's Fig. 4 marks its box (a red outline)."""
    if window is not None:
        ax.axvspan(window[0], window[1], facecolor=(0.7, 0.15, 0.12, 0.08), edgecolor=(0.7, 0.15, 0.12, 0.9),
                   lw=0.6, label="strain window")


def fig4_friction(run, window=None):
    ts = _shear_timeseries(run)
    if ts.empty:
        return None
    fig = _figure("fig4_friction")
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=[2, 1])
    x = ts["shear_strain"].to_numpy()
    for column, label, style in (("friction_top", "top plate", dict(color="C0", alpha=0.6)),
                                 ("friction_bottom", "bottom plate", dict(color="C1", alpha=0.6)),
                                 ("friction", "mean", dict(color="k"))):
        if column in ts:
            top.plot(x, ts[column].to_numpy(), label=label, **style)
    _window_band(top, window)
    _window_band(bottom, window)
    top.set_ylabel("friction μ = τ/σ$_n$")
    top.legend(ncols=3, loc="lower right", handles=[l for l in top.get_lines()])
    bottom.plot(x, ts["normal_stress_pa"].to_numpy() * 1e-6, color="k")
    bottom.set_ylabel("σ$_n$ (MPa)")
    bottom.set_xlabel(STRAIN)
    return fig


def paper_angle_deg(angle_from_shear_deg):
    """An angle in the shear-normal plane from +shear (the top plate's motion, +x in gouge's
    cell) towards +normal, as the paper gives it: seen with the top plate moving to the left
    (its Fig. 5a), i.e. mirrored in x: 180 - angle. The strong chains of steady shear lean back
    against the shear at about 130 degrees from +x; the paper quotes them at about 55 (to 35)
    degrees to the shear direction, which is 180 - 130 = 50 here."""
    return (180.0 - np.asarray(angle_from_shear_deg, dtype=float)) % 360.0


def _rose(ax, records, strains, norm, key, title):
    """One polar histogram per snapshot (shares of the strong force per bin), mirrored in x into
    the paper's view; the radial ticks labelled where the outlines reach least far."""
    reach = deg_sorted = None
    for r, s in zip(records, strains):
        o = r["orientation"]
        width = o["bin_width_deg"]
        share = np.asarray(o[key], dtype=float) / o["strong_force_n"]
        deg = paper_angle_deg((np.arange(2 * len(share)) + 0.5) * width)
        order = np.argsort(deg)
        theta, radius = np.deg2rad(deg[order]), np.concatenate([share, share])[order]
        ax.plot(np.append(theta, theta[0] + 2 * np.pi), np.append(radius, radius[0]),
                color=STRAIN_CMAP(norm(s)), lw=0.7)
        reach = radius if reach is None else np.maximum(reach, radius)
        deg_sorted = deg[order]
    top = float(np.max(reach)) if reach is not None and np.max(reach) > 0 else 1.0
    ticks = [v for v in MaxNLocator(nbins=3, steps=[1, 2, 2.5, 5, 10]).tick_values(0, top) if 0 < v <= top]
    ax.set_ylim(0, 1.1 * top)
    ax.set_yticks(ticks)
    # The rings near the centre unlabelled: their labels would crowd each other and the outlines.
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.2g}" if v > 0.45 * top else ""))
    # The labels along the direction (of the 0-180 degrees of a half turn) where the outlines
    # reach least far, a bin and its neighbours (a label is wider than a bin).
    near = np.maximum(np.maximum(reach, np.roll(reach, 1)), np.roll(reach, -1))
    in_half = (deg_sorted > 10) & (deg_sorted < 170)
    ax.set_rlabel_position(float(deg_sorted[in_half][np.argmin(near[in_half])]))
    ax.set_thetagrids(range(0, 360, 45))
    ax.tick_params(labelsize=5.5, pad=-1)
    ax.set_title(title, fontsize=7)


def fig5_orientation(run, keep):
    """`keep`: the per_snapshot rows to show (table2_snapshots within the window)."""
    records = [r for r, k in zip(run.snapshot_analyses, keep) if k and r["orientation"]["strong_force_n"] > 0]
    if not records:
        return None
    fig = _figure("fig5_orientation")
    grid = fig.add_gridspec(2, 2, height_ratios=[1.1, 1])
    side = fig.add_subplot(grid[0, 0], projection="polar")
    plan = fig.add_subplot(grid[0, 1], projection="polar")
    angle = fig.add_subplot(grid[1, :])
    strains = np.array([r["shear_strain"] for r in records], dtype=float)
    lo, hi = np.nanmin(strains), np.nanmax(strains)
    norm = Normalize(lo, hi if hi > lo else lo + 1e-9)
    _rose(side, records, strains, norm, "shear_normal", "a) x-z (side), top plate ←")
    _rose(plan, records, strains, norm, "shear_transverse", "b) x-y (top), top plate ←")
    ps = run.per_snapshot
    x = ps["shear_strain"][keep].to_numpy(dtype=float)
    y = paper_angle_deg(ps["fabric_angle_deg"][keep].to_numpy(dtype=float))
    angle.plot(x, y, "-", color="0.6", lw=0.6)
    angle.scatter(x, y, c=x, cmap=STRAIN_CMAP, norm=norm, s=9, edgecolors="k", linewidths=0.3, zorder=3)
    angle.set_xlabel(STRAIN)
    angle.set_ylabel("fabric angle to\nshear (°)")
    # The colour key of the roses' outlines and of these points.
    fig.colorbar(ScalarMappable(norm=norm, cmap=STRAIN_CMAP), ax=angle, location="right", label=STRAIN,
                 pad=0.02, aspect=12)
    return fig


def series_samples(run, window=None):
    """The rows of RUN_DIR/analysis_series.csv (`[analysis] every_steps`) that Figs. 6a and 6b
    draw, by Table 2's rule for snapshots: at the steps of timeseries.csv's shear rows (joined by
    step; the shear_strain column is then the row's, with all its digits, so that the samples lie
    on friction's strain axis exactly), at a shear strain above 0 and at or above `gouge analyze
    --min-strain`, within the window. None for a run without the file (the figures are then the
    snapshots' alone)."""
    if not run.has_analysis_series:
        return None
    ts = run.timeseries
    shear = ts[ts["stage"] == "shear"] if "stage" in ts else ts
    series = run.analysis_series.drop(columns=["shear_strain"]).merge(shear[["step", "shear_strain"]], on="step")
    strain = series["shear_strain"].to_numpy(dtype=float)
    return series[(strain > 0) & (strain >= _min_strain(run)) & _in_window(strain, window)]


def fig6a_kp1_fc_friction(run, keep, window=None):
    """With analysis_series.csv: the measures at every sample as lines, the snapshots' as
    markers on them; without it, the snapshots' as lines with markers."""
    ps = run.per_snapshot[keep]
    if ps.empty:
        return None
    x = ps["shear_strain"].to_numpy(dtype=float)
    series = series_samples(run, window)
    if series is not None and series.empty:
        series = None
    xs = series["shear_strain"].to_numpy(dtype=float) if series is not None else None
    fig = _figure("fig6a_kp1_fc_friction")
    mu, ax = fig.subplots(2, 1, sharex=True, height_ratios=[1, 1.6])
    # Friction from timeseries.csv, every shear row over the strains drawn below (as the report).
    span = np.concatenate([x, xs]) if xs is not None else x
    ts = _shear_timeseries(run, window if window is not None else (np.nanmin(span), np.nanmax(span)))
    mu.plot(ts["shear_strain"].to_numpy(), ts["friction"].to_numpy(), color="k", lw=0.8, label="friction")
    mu.set_ylabel("friction μ")
    # Inside the K+1 cluster (docs/analysis.md): its backbone and its shortest bottom-to-top
    # chain, on the same axis (absent from analyses made before they were measured).
    inside = [c for c in ("backbone", "chain_length") if c in ps]
    columns = (("K_plus_1", "o", "-", "K+1"), ("backbone", "s", "--", "backbone"),
               ("chain_length", "^", ":", "chain length"))
    if series is None:
        ax.plot(x, ps["K_plus_1"].to_numpy(), "o-", color="C3", label="K+1")
        for column, marker, line, label in columns[1:]:
            if column in inside:
                ax.plot(x, ps[column].to_numpy(dtype=float), marker + line, color="C3", mfc="none", label=label)
        handles = None
    else:
        handles = []
        for column, marker, line, label in columns:
            if column == "K_plus_1" or column in inside:
                handles.append(ax.plot(xs, series[column].to_numpy(dtype=float), line, color="C3", lw=0.8,
                                       label=label)[0])
        for column, marker, line, label in columns:  # the snapshots on top: they agree
            if column == "K_plus_1" or column in inside:
                mark = ax.plot(x, ps[column].to_numpy(dtype=float), marker, color="C3", ms=3.5,
                               mfc="C3" if column == "K_plus_1" else "white", mec="k", mew=0.4, zorder=3,
                               label=f"{label} (snapshots)")[0]
                if column == "K_plus_1":
                    snapshot_marker = mark
        handles.append(snapshot_marker)
    drawn = [ps[c] for c in ["K_plus_1"] + inside] + ([series[c] for c in ["K_plus_1"] + inside] if series is not None else [])
    _log_if_wide(ax, pd.concat(drawn))
    if handles is not None:
        every = int(np.min(np.diff(series["step"].to_numpy()))) if len(series) > 1 else None
        labels = [h.get_label() + (f" (every {every} steps)" if k == 0 and every else "")
                  for k, h in enumerate(handles[:-1])] + ["snapshots"]
        ax.legend(handles, labels, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=2, fontsize="x-small",
                  frameon=False, borderaxespad=0.1)  # above the panel, clear of every line
    elif inside:
        ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=3, fontsize="x-small", frameon=False,
                  borderaxespad=0.1)  # above the panel, clear of every line
    ax.set_ylabel("K+1 (particles)", color="C3")
    ax.set_xlabel(STRAIN)
    fc = ax.twinx()
    if series is None:
        fc.plot(x, ps["F_c_rel"].to_numpy(), "s-", color="C0", label="F$_c$/F$_{max}$")
    else:
        fc.plot(xs, series["F_c_rel"].to_numpy(dtype=float), "-", color="C0", lw=0.8, label="F$_c$/F$_{max}$")
        fc.plot(x, ps["F_c_rel"].to_numpy(dtype=float), "s", color="C0", ms=3.5, mec="k", mew=0.4, zorder=3,
                label="F$_c$/F$_{max}$ (snapshots)")
    fc.set_ylabel("F$_c$/F$_{max}$", color="C0")
    return fig


def fig6b_kp1_vs_fc(run, keep, window=None):
    """With analysis_series.csv: every percolating sample as a small point, the snapshots as
    outlined markers on top, one strain colour scale for both."""
    ps = run.per_snapshot[keep]
    ok = ps["F_c_rel"].notna() & ps["K_plus_1"].notna()
    if not ok.any():
        return None
    series = series_samples(run, window)
    if series is not None:
        series = series[series["F_c_rel"].notna() & series["K_plus_1"].notna()]
    fig = _figure("fig6b_kp1_vs_fc")
    ax = fig.subplots()
    strain = ps["shear_strain"][ok].to_numpy(dtype=float)
    if series is None or series.empty:
        points = ax.scatter(ps["F_c_rel"][ok].to_numpy(), ps["K_plus_1"][ok].to_numpy(), c=strain,
                            cmap=STRAIN_CMAP, s=12, edgecolors="k", linewidths=0.3)
        _log_if_wide(ax, ps["K_plus_1"][ok])
    else:
        both = np.concatenate([strain, series["shear_strain"].to_numpy(dtype=float)])
        norm = Normalize(both.min(), both.max() if both.max() > both.min() else both.min() + 1e-9)
        ax.scatter(series["F_c_rel"].to_numpy(dtype=float), series["K_plus_1"].to_numpy(dtype=float),
                   c=series["shear_strain"].to_numpy(dtype=float), cmap=STRAIN_CMAP, norm=norm, s=3,
                   linewidths=0, label="samples")
        points = ax.scatter(ps["F_c_rel"][ok].to_numpy(), ps["K_plus_1"][ok].to_numpy(), c=strain,
                            cmap=STRAIN_CMAP, norm=norm, s=14, edgecolors="k", linewidths=0.5, zorder=3,
                            label="snapshots")
        _log_if_wide(ax, pd.concat([ps["K_plus_1"][ok], series["K_plus_1"]]))
        ax.legend(loc="best", fontsize="x-small", markerscale=1.5)
    ax.set_xlabel("F$_c$/F$_{max}$")
    ax.set_ylabel("K+1 (particles)")
    fig.colorbar(points, ax=ax, label=STRAIN)
    return fig


def forces_vs_strain(run, keep):
    ps = run.per_snapshot[keep]
    if ps.empty:
        return None
    fig = _figure("forces_vs_strain")
    ax = fig.subplots()
    x = ps["shear_strain"].to_numpy()
    for column, label, marker in (("F_max", "F$_{max}$", "^-"), ("F_c", "F$_c$", "o-"), ("F_mean", "F$_{mean}$", "s-")):
        ax.plot(x, ps[column].to_numpy(), marker, label=label)
    # 1, 2, 3, 5 per decade, written out: F_max (20-40 N) between labelled ticks 20 and 30.
    _log_if_wide(ax, pd.concat([ps["F_max"], ps["F_mean"]]), subs=(1.0, 2.0, 3.0, 5.0))
    ax.set_xlabel(STRAIN)
    ax.set_ylabel("force (N)")
    ax.legend(ncols=3)
    return fig


def _last_with_contacts(run, keep=None):
    records = run.snapshot_analyses
    for k in reversed(range(len(records))):
        if records[k]["n_force_contacts"] and (keep is None or keep[k]):
            return records[k]
    return None


def percolation_curve(run, keep=None):
    r = _last_with_contacts(run, keep)
    if r is None:
        return None
    c = r["percolation_curve"]
    fig = _figure("percolation_curve")
    ax = fig.subplots()
    ax.step(c["F_t_rel"], c["spanning_clusters"], where="post", color="C3")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("F$_t$/F$_{max}$")
    ax.set_ylabel("spanning clusters", color="C3")
    largest = ax.twinx()
    largest.step(c["F_t_rel"], c["largest_cluster_size"], where="post", color="C0")
    _log_if_wide(largest, c["largest_cluster_size"])
    largest.set_ylabel("largest cluster (particles)", color="C0")
    if r["F_c_rel"] is not None:
        ax.axvline(r["F_c_rel"], color="0.5", lw=0.6, ls="--")
    ax.set_title(f"step {r['step']}, strain {r['shear_strain']:.3g}", fontsize=7)
    return fig


def force_distribution_points(record):
    """(F/F_mean at the bin centres, density) of a snapshot's force histogram, empty bins out."""
    h = record["force_histogram"]
    width = (h["hi"] - h["lo"]) / h["bins"]
    centres = h["lo"] + (np.arange(h["bins"]) + 0.5) * width
    density = np.asarray(h["counts"], dtype=float) / (record["n_force_contacts"] * width)
    keep = density > 0
    return centres[keep], density[keep]


def force_distribution(run, keep=None):
    r = _last_with_contacts(run, keep)
    if r is None:
        return None
    fig = _figure("force_distribution")
    ax = fig.subplots()
    x, y = force_distribution_points(r)
    ax.plot(x, y, "o", color="k")  # markers only: empty bins are not drawn as zero
    _log_axis(ax)
    ax.set_xlabel("F/F$_{mean}$")
    ax.set_ylabel("P(F/F$_{mean}$)")
    ax.set_title(f"step {r['step']}, strain {r['shear_strain']:.3g}", fontsize=7)
    return fig


def _by_diameter(table):
    return [(d, rows.sort_values("sigma_n_mpa")) for d, rows in table.groupby("diameter_um", sort=True)]


def figS1_kp1_vs_stress(table):
    fig = _figure("figS1_kp1_vs_stress")
    ax = fig.subplots()
    for d, rows in _by_diameter(table):
        ax.errorbar(rows["sigma_n_mpa"].to_numpy(), rows["Kp1_mean"].to_numpy(), yerr=rows["Kp1_std"].to_numpy(),
                    fmt="o-", capsize=2, label=f"d = {d:.0f} µm")
    _log_axis(ax)
    ax.set_xlabel("σ$_n$ (MPa)")
    ax.set_ylabel("K+1 (particles)")
    ax.legend()
    return fig


def figS2_forces_vs_stress(table):
    fig = _figure("figS2_forces_vs_stress")
    ax = fig.subplots()
    for k, (d, rows) in enumerate(_by_diameter(table)):
        ls = ("-", "--", ":")[k % 3]
        x = rows["sigma_n_mpa"].to_numpy()
        ax.errorbar(x, rows["Fc_abs_mean_n"].to_numpy(), yerr=rows["Fc_abs_std_n"].to_numpy(), fmt="o" + ls,
                    color="C3", capsize=2, label=f"F$_c$, {d:.0f} µm")
        ax.plot(x, rows["F_mean_n"].to_numpy(), "s" + ls, color="C0", label=f"F$_{{mean}}$, {d:.0f} µm")
        ax.plot(x, rows["F_max_n"].to_numpy(), "^" + ls, color="C2", label=f"F$_{{max}}$, {d:.0f} µm")
    _log_axis(ax)
    ax.set_xlabel("σ$_n$ (MPa)")
    ax.set_ylabel("force (N)")
    ax.legend(ncols=2, fontsize=6)
    return fig


def _window_note(window, records):
    strains = [r["shear_strain"] if r["shear_strain"] is not None else math.nan for r in records]
    return (f"no snapshot of the shear stage in the strain window {window[0]:g}:{window[1]:g} (the run's "
            f"snapshots are at shear strain {_strain_list(strains)}): "
            + ", ".join(ANALYSIS_FIGURES) + " left out")


def make_figures(run, strain_window=None):
    """{name: matplotlib Figure} of a run folder (a Run or a path) or a campaign folder, as a
    Figures dict whose `missing` names the figures left out and why. `strain_window` (FROM, TO)
    restricts every figure to the snapshots at shear strains in it (Fig. 4 marks it); a window
    with no snapshot leaves those figures out with a FiguresWarning that names the strains there
    are, as does a run folder without `gouge analyze`."""
    folder = Path(run.path if isinstance(run, Run) else run)
    figures = Figures()
    with rc_context(STYLE):
        campaign_table = folder / "figs_s1_s2.csv"
        if campaign_table.is_file() and not (folder / "config.toml").is_file():
            table = pd.read_csv(campaign_table)
            if table.empty:
                raise Error(f"{campaign_table}: no run of the campaign is in Figs S1/S2")
            figures["figS1_kp1_vs_stress"] = figS1_kp1_vs_stress(table)
            figures["figS2_forces_vs_stress"] = figS2_forces_vs_stress(table)
            for fig in figures.values():
                fig.draw_without_rendering()
            return figures
        run = run if isinstance(run, Run) else Run(folder)
        drawn = {}
        if (folder / "timeseries.csv").is_file():
            drawn["fig4_friction"] = fig4_friction(run, strain_window)
        if run.has_analysis:
            keep = table2_snapshots(run) & _in_window(run.per_snapshot["shear_strain"], strain_window)
            if not keep.any():
                why = (_window_note(strain_window, run.snapshot_analyses) if strain_window is not None else
                       "no snapshot of the shear stage in analysis/per_snapshot.csv: " + ", ".join(ANALYSIS_FIGURES)
                       + " left out")
                figures.missing.update({name: why for name in ANALYSIS_FIGURES})
                warnings.warn(why, FiguresWarning, stacklevel=2)
            else:
                drawn["fig5_orientation"] = fig5_orientation(run, keep)
                drawn["fig6a_kp1_fc_friction"] = fig6a_kp1_fc_friction(run, keep, strain_window)
                drawn["fig6b_kp1_vs_fc"] = fig6b_kp1_vs_fc(run, keep, strain_window)
                drawn["forces_vs_strain"] = forces_vs_strain(run, keep)
                drawn["percolation_curve"] = percolation_curve(run, keep)
                drawn["force_distribution"] = force_distribution(run, keep)
        elif not drawn:
            raise Error(f"{folder}: neither timeseries.csv nor analysis/: not a run folder (or a campaign's "
                        "output with figs_s1_s2.csv)")
        else:
            why = f"{folder}/analysis is missing: run `gouge analyze {folder}` first"
            figures.missing.update({name: why for name in ANALYSIS_FIGURES})
            warnings.warn(f"{', '.join(ANALYSIS_FIGURES)} need `gouge analyze {folder}` first: left out",
                          FiguresWarning, stacklevel=2)
        if breakage_figures.has_bonds(folder):  # breakable grains only
            drawn["breakage_vs_strain"] = breakage_figures.breakage_vs_strain(
                folder, _figure, lambda ax: _window_band(ax, strain_window))
            drawn["size_distribution"] = breakage_figures.size_distribution(folder, _figure)
            if breakage_figures.has_fracture_networks(folder):
                drawn["fracture_networks"] = breakage_figures.fracture_networks(folder, _figure)
        for name, fig in drawn.items():
            if fig is None:
                figures.missing[name] = "no data to draw"
            else:
                # Constrained layout settles over two passes when axes keep their aspect (the
                # roses): laid out once here, a file's single draw is the settled layout.
                fig.draw_without_rendering()
                figures[name] = fig
        return figures


def paper_window_note(run):
    """A line saying how to make a run that reaches the paper's window of Figs. 4-6 (shear
    strain 0.66-0.8) when this run ends before it, else None."""
    folder = Path(run.path if isinstance(run, Run) else run)
    try:
        ts = (run if isinstance(run, Run) else Run(folder)).timeseries
    except Error:
        return None
    end = float(np.nanmax(ts["shear_strain"])) if len(ts) else math.nan
    if not end < PAPER_WINDOW[0]:
        return None
    return (f"the run ends at shear strain {end:.3g}, before the paper's window {PAPER_WINDOW[0]:g}-{PAPER_WINDOW[1]:g} "
            f"of Figs. 4-6; a run that reaches it with snapshots that resolve it: gouge run -o RUN_DIR "
            f"{PAPER_WINDOW_RUN}, then gouge analyze RUN_DIR and gouge figures RUN_DIR --strain-window "
            f"{PAPER_WINDOW[0]:g}:{PAPER_WINDOW[1]:g}")


def write_figures(run, out_dir=None, format="png", strain_window=None, require_analysis=False):
    """Writes make_figures' figures to out_dir (default RUN_DIR/figures), one file each, each
    to a temporary name first; returns the paths. With require_analysis (`gouge figures`), a run
    folder without `gouge analyze` is an error naming the figures that need it."""
    if format not in ("png", "svg", "pdf"):
        raise Error(f"format '{format}': expected png, svg or pdf")
    folder = Path(run.path if isinstance(run, Run) else run)
    if require_analysis and (folder / "config.toml").is_file() and not (folder / "analysis" / "per_snapshot.csv").is_file():
        raise Error(f"{folder}/analysis/per_snapshot.csv is missing: {', '.join(ANALYSIS_FIGURES)} need the analysis; "
                    f"run `gouge analyze {folder}`, then `gouge figures {folder}` again")
    out = Path(out_dir) if out_dir is not None else folder / "figures"
    figures = make_figures(run, strain_window)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    with rc_context(STYLE):
        for name, fig in figures.items():
            path = out / f"{name}.{format}"
            tmp = out / f".{name}.{format}.tmp"
            fig.savefig(tmp, format=format, dpi=PNG_DPI, metadata={"Software": None} if format == "png" else None)
            os.replace(tmp, path)
            written.append(path)
    return written


def _window(text):
    try:
        lo, hi = (float(v) for v in text.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': expected FROM:TO, e.g. 0.66:0.8") from None
    return lo, hi


class _OneLineErrors(argparse.ArgumentParser):
    """A usage error as gouge prints one: one line, where --help is, exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}; see '{self.prog} --help'\n")


def main(argv=None):
    parser = _OneLineErrors(prog="gouge figures", description=__doc__.split("\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    parser.add_argument("-o", "--output")
    parser.add_argument("--strain-window", type=_window)
    a = parser.parse_args(argv)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", FiguresWarning)
            paths = write_figures(a.run_dir, a.output, a.format, a.strain_window, require_analysis=True)
    except Error as e:
        print(f"gouge figures: error: {e}", file=sys.stderr)
        return 1
    for w in caught:
        if issubclass(w.category, FiguresWarning):
            print(f"gouge figures: warning: {w.message}", file=sys.stderr)
        else:
            warnings.showwarning(w.message, w.category, w.filename, w.lineno)
    print(f"Wrote {len(paths)} figure{'' if len(paths) == 1 else 's'} to {paths[0].parent if paths else a.output}: "
          + ", ".join(p.name for p in paths))
    if not (Path(a.run_dir) / "figs_s1_s2.csv").is_file():
        if not breakage_figures.has_bonds(a.run_dir):
            print(f"No bonds in this run: {', '.join(breakage_figures.BREAKAGE_FIGURES)} left out (breakable grains only).")
        note = paper_window_note(a.run_dir)
        if note:
            print(f"Note: {note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
