"""The paper's figures of a run or a campaign as publication files (matplotlib, no display):
`gouge figures RUN_DIR`, gouge.figures(run), or python3 -m gouge.paper_figures RUN_DIR.

Of a run folder (Fig. 4 needs timeseries.csv, the others `gouge analyze RUN_DIR`):
  fig4_friction        friction (top, bottom, mean) and normal stress against shear strain
  fig5_orientation     polar histograms of the strong forces (F > F_mean, weighted by F) in the
                       shear-normal plane, one outline per snapshot of the strain window, and
                       the principal fabric direction against strain
  fig6a_kp1_fc_friction  K+1, F_c/F_max and friction against strain
  fig6b_kp1_vs_fc      K+1 against F_c/F_max, coloured by strain
  figS2_forces         F_max, F_c and F_mean against strain
  percolation_curve    spanning clusters and largest cluster against F_t/F_max (last snapshot)
  force_distribution   P(F/F_mean) of the last snapshot
Of a campaign's output folder (figs_s1_s2.csv, docs/campaign.md):
  figS1_kp1_vs_stress  K+1 against normal stress, one series per grain size
  figS2_forces_vs_stress  F_c, F_mean, F_max against normal stress, per grain size
Each is one file, one journal column wide (3.5 in, 89 mm), 8 pt text.
"""
import argparse
import math
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib import colormaps, rc_context
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator, NullFormatter

from ._gouge import Error
from .run import Run

COLUMN_WIDTH_IN = 3.5  # one journal column (AGU, Elsevier: 84-90 mm)
PNG_DPI = 600
HEIGHT_IN = {"fig4_friction": 3.2, "fig5_orientation": 2.0}  # others: DEFAULT_HEIGHT_IN
DEFAULT_HEIGHT_IN = 2.6
STYLE = {"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7,
         "ytick.labelsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6,
         "lines.markersize": 3, "legend.frameon": False, "svg.fonttype": "none"}
STRAIN = "shear strain"


def _figure(name):
    return Figure(figsize=(COLUMN_WIDTH_IN, HEIGHT_IN.get(name, DEFAULT_HEIGHT_IN)), layout="constrained")


def _log_axis(ax, axis="y"):
    """A log axis whose ticks 1, 2, 5, 10, 20, ... are written as numbers (as the report's)."""
    (ax.set_yscale if axis == "y" else ax.set_xscale)("log")
    a = ax.yaxis if axis == "y" else ax.xaxis
    a.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    a.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    a.set_minor_formatter(NullFormatter())


def _log_if_wide(ax, values, axis="y"):
    """A log axis where the values span at least a factor of 10 (as the report's plots)."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v) & (v > 0)]
    if len(v) and v.max() >= 10 * v.min():
        _log_axis(ax, axis)


def fig4_friction(run):
    ts = run.timeseries
    if "stage" in ts:
        ts = ts[ts["stage"] == "shear"]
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
    top.set_ylabel("friction μ = τ/σ$_n$")
    top.legend(ncols=3, loc="lower right")
    bottom.plot(x, ts["normal_stress_pa"].to_numpy() * 1e-6, color="k")
    bottom.set_ylabel("σ$_n$ (MPa)")
    bottom.set_xlabel(STRAIN)
    return fig


def _in_window(strains, window):
    s = np.asarray(strains, dtype=float)
    return np.ones(len(s), bool) if window is None else (s >= window[0]) & (s <= window[1])


def fig5_orientation(run, window=None):
    records = [r for r, keep in zip(run.snapshot_analyses, _in_window(
        [r["shear_strain"] if r["shear_strain"] is not None else math.nan for r in run.snapshot_analyses], window))
        if keep and r["orientation"]["strong_force_n"] > 0]
    if not records:
        return None
    fig = _figure("fig5_orientation")
    polar = fig.add_subplot(1, 2, 1, projection="polar")
    angle = fig.add_subplot(1, 2, 2)
    strains = np.array([r["shear_strain"] for r in records], dtype=float)
    lo, hi = np.nanmin(strains), np.nanmax(strains)
    cmap = colormaps["viridis"]
    for r, s in zip(records, strains):
        o = r["orientation"]
        width = o["bin_width_deg"]
        share = np.asarray(o["shear_normal"], dtype=float) / o["strong_force_n"]
        theta = np.deg2rad(np.arange(2 * len(share) + 1) * width + width / 2)
        polar.plot(theta, np.concatenate([share, share, share[:1]]),
                   color=cmap(0.0 if hi <= lo else (s - lo) / (hi - lo)), lw=0.7)
    polar.set_title("share of the strong force per 5°\n(0° +shear, 90° +normal)", fontsize=7)
    polar.set_yticklabels([])  # the rings are shares; their values would cover the outlines
    polar.tick_params(labelsize=6)
    ps = run.per_snapshot
    keep = _in_window(ps["shear_strain"], window)
    angle.plot(ps["shear_strain"][keep].to_numpy(), ps["fabric_angle_deg"][keep].to_numpy(), "o-", color="k")
    angle.set_xlabel(STRAIN)
    angle.set_ylabel("fabric angle (°)")
    return fig


def _against_strain(run, name):
    """per_snapshot.csv, a figure with one axes whose x is the shear strain, and that strain."""
    ps = run.per_snapshot
    fig = _figure(name)
    ax = fig.subplots()
    ax.set_xlabel(STRAIN)
    return ps, fig, ax, ps["shear_strain"].to_numpy()


def fig6a_kp1_fc_friction(run):
    ps, fig, ax, x = _against_strain(run, "fig6a_kp1_fc_friction")
    ax.plot(x, ps["K_plus_1"].to_numpy(), "o-", color="C3", label="K+1")
    _log_if_wide(ax, ps["K_plus_1"])
    ax.set_ylabel("K+1 (particles)", color="C3")
    fc = ax.twinx()
    fc.plot(x, ps["F_c_rel"].to_numpy(), "s-", color="C0", label="F$_c$/F$_{max}$")
    fc.set_ylabel("F$_c$/F$_{max}$", color="C0")
    if ps["friction"].notna().any():
        mu = ax.twinx()
        mu.spines["right"].set_position(("outward", 40))
        mu.plot(x, ps["friction"].to_numpy(), color="k", lw=0.8, label="friction")
        mu.set_ylabel("friction μ")
    return fig


def fig6b_kp1_vs_fc(run):
    ps = run.per_snapshot
    ok = ps["F_c_rel"].notna() & ps["K_plus_1"].notna()
    if not ok.any():
        return None
    fig = _figure("fig6b_kp1_vs_fc")
    ax = fig.subplots()
    points = ax.scatter(ps["F_c_rel"][ok].to_numpy(), ps["K_plus_1"][ok].to_numpy(),
                        c=ps["shear_strain"][ok].to_numpy(), cmap="viridis", s=10)
    _log_if_wide(ax, ps["K_plus_1"][ok])
    ax.set_xlabel("F$_c$/F$_{max}$")
    ax.set_ylabel("K+1 (particles)")
    fig.colorbar(points, ax=ax, label=STRAIN)
    return fig


def figS2_forces(run):
    ps, fig, ax, x = _against_strain(run, "figS2_forces")
    for column, label, marker in (("F_max", "F$_{max}$", "^-"), ("F_c", "F$_c$", "o-"), ("F_mean", "F$_{mean}$", "s-")):
        ax.plot(x, ps[column].to_numpy(), marker, label=label)
    _log_if_wide(ax, pd.concat([ps["F_max"], ps["F_mean"]]))
    ax.set_ylabel("force (N)")
    ax.legend(ncols=3)
    return fig


def _last_with_contacts(run):
    for r in reversed(run.snapshot_analyses):
        if r["n_force_contacts"]:
            return r
    return None


def percolation_curve(run):
    r = _last_with_contacts(run)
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


def force_distribution(run):
    r = _last_with_contacts(run)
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


def make_figures(run, strain_window=None):
    """{name: matplotlib Figure} of a run folder (a Run or a path) or a campaign folder; the
    figures whose data are missing are left out (and named in `missing`)."""
    folder = Path(run.path if isinstance(run, Run) else run)
    with rc_context(STYLE):
        campaign_table = folder / "figs_s1_s2.csv"
        if campaign_table.is_file() and not (folder / "config.toml").is_file():
            table = pd.read_csv(campaign_table)
            if table.empty:
                raise Error(f"{campaign_table}: no run of the campaign is in Figs S1/S2")
            return {"figS1_kp1_vs_stress": figS1_kp1_vs_stress(table),
                    "figS2_forces_vs_stress": figS2_forces_vs_stress(table)}
        run = run if isinstance(run, Run) else Run(folder)
        figures = {}
        if (folder / "timeseries.csv").is_file():
            figures["fig4_friction"] = fig4_friction(run)
        if run.has_analysis:
            figures["fig5_orientation"] = fig5_orientation(run, strain_window)
            figures["fig6a_kp1_fc_friction"] = fig6a_kp1_fc_friction(run)
            figures["fig6b_kp1_vs_fc"] = fig6b_kp1_vs_fc(run)
            figures["figS2_forces"] = figS2_forces(run)
            figures["percolation_curve"] = percolation_curve(run)
            figures["force_distribution"] = force_distribution(run)
        elif not figures:
            raise Error(f"{folder}: neither timeseries.csv nor analysis/: not a run folder (or a campaign's "
                        "output with figs_s1_s2.csv)")
        return {name: fig for name, fig in figures.items() if fig is not None}


def write_figures(run, out_dir=None, format="png", strain_window=None):
    """Writes make_figures' figures to out_dir (default RUN_DIR/figures), one file each, each
    to a temporary name first; returns the paths."""
    if format not in ("png", "svg", "pdf"):
        raise Error(f"format '{format}': expected png, svg or pdf")
    folder = Path(run.path if isinstance(run, Run) else run)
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
        paths = write_figures(a.run_dir, a.output, a.format, a.strain_window)
    except Error as e:
        print(f"gouge figures: error: {e}", file=sys.stderr)
        return 1
    print(f"Wrote {len(paths)} figures to {paths[0].parent if paths else a.output}: "
          + ", ".join(p.name for p in paths))
    return 0


if __name__ == "__main__":
    sys.exit(main())
