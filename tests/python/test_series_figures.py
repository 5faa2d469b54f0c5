"""The in-run series (RUN_DIR/analysis_series.csv, `[analysis] every_steps`) in `import gouge`
and in Figs. 6a and 6b: a 300-grain run with a sample at every timeseries.csv row (200 steps)
and a snapshot every 1000 steps. Every plotted number is compared with the files read here with
csv (the series joined with timeseries.csv by step, by the rule written out here); the figures of
a run without the series keep the snapshots' lines as before."""
import csv
import shutil

import numpy as np
import pytest

import gouge
from gouge import paper_figures
from conftest import TINY_CELL, gouge_command

EVERY_STEPS = 200  # = output.timeseries_every_steps: every row of timeseries.csv


@pytest.fixture(scope="module")
def series_run(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("series") / "run"
    config = {**TINY_CELL, "analysis": {"every_steps": EVERY_STEPS}}
    assert gouge.simulate(config, run_dir, threads=1)["state"] == "finished"
    gouge_command("analyze", "-q", "--threads", "1", run_dir)
    return run_dir


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text != "" else np.nan


def shear_samples(run_dir):
    """analysis_series.csv's rows at the steps of timeseries.csv's shear rows, with that row's
    shear strain (all its digits; the series has 10), strain > 0."""
    shear = {r["step"]: r["shear_strain"] for r in rows(run_dir / "timeseries.csv") if r["stage"] == "shear"}
    return [{**r, "shear_strain": shear[r["step"]]} for r in rows(run_dir / "analysis_series.csv")
            if r["step"] in shear and number(shear[r["step"]]) > 0]


def snapshot_rows(run_dir):
    return [r for r in rows(run_dir / "analysis" / "per_snapshot.csv")
            if r["stage"] in ("shear", "") and number(r["shear_strain"]) > 0]


def column(records, name):
    return np.array([number(r[name]) for r in records])


def lines(ax):
    return {l.get_label(): l for l in ax.get_lines()}


def test_run_analysis_series_is_the_file(series_run):
    run = gouge.Run(series_run)
    assert run.has_analysis_series
    frame = run.analysis_series
    file_rows = rows(series_run / "analysis_series.csv")
    with open(series_run / "analysis_series.csv") as f:
        assert list(frame.columns) == f.readline().rstrip("\n").split(",")
    assert len(frame) == len(file_rows) > 20
    assert frame["step"].dtype == np.int64
    assert list(frame["step"]) == [int(r["step"]) for r in file_rows]
    for name in ("K_plus_1", "chain_length", "backbone", "F_c_rel", "F_max"):
        np.testing.assert_array_equal(frame[name].to_numpy(dtype=float), column(file_rows, name), err_msg=name)
    # On timeseries.csv's step grid: every sample's step is a row there, with its strain (to the
    # series' 10 digits).
    ts = {int(r["step"]): r for r in rows(series_run / "timeseries.csv")}
    for r, strain in zip(file_rows, frame["shear_strain"]):
        assert strain == float(r["shear_strain"])
        assert strain == pytest.approx(float(ts[int(r["step"])]["shear_strain"]), rel=1e-9, abs=1e-300), r["step"]


def test_a_torn_last_row_is_left_out(series_run, tmp_path):
    copy = tmp_path / "run"
    shutil.copytree(series_run, copy)
    with open(copy / "analysis_series.csv", "a") as f:
        f.write("999999,0.1,0.")  # a row a live run is still writing
    assert len(gouge.Run(copy).analysis_series) == len(rows(series_run / "analysis_series.csv"))


def test_a_run_without_the_series_says_how_to_make_one(tiny_run):
    run = gouge.Run(tiny_run)
    assert not run.has_analysis_series
    with pytest.raises(gouge.Error, match=r"analysis_series\.csv: not there .*analysis\.every_steps"):
        run.analysis_series


@pytest.fixture(scope="module")
def series_figures(series_run):
    return paper_figures.make_figures(series_run)


def test_fig6a_draws_every_sample_with_the_snapshots_on_top(series_run, series_figures):
    fig = series_figures["fig6a_kp1_fc_friction"]
    samples, snapshots = shear_samples(series_run), snapshot_rows(series_run)
    assert len(samples) > 3 * len(snapshots)
    kp1_axes = next(a for a in fig.axes if a.get_ylabel() == "K+1 (particles)")
    drawn = lines(kp1_axes)
    for label, name in (("K+1", "K_plus_1"), ("backbone", "backbone"), ("chain length", "chain_length")):
        x, y = drawn[label].get_data()
        np.testing.assert_array_equal(x, column(samples, "shear_strain"), err_msg=label)
        np.testing.assert_array_equal(y, column(samples, name), err_msg=label)
        assert drawn[label].get_marker() in ("None", None, "")  # a line through the samples
        x, y = drawn[f"{label} (snapshots)"].get_data()
        np.testing.assert_array_equal(x, column(snapshots, "shear_strain"), err_msg=label)
        np.testing.assert_array_equal(y, column(snapshots, name), err_msg=label)
        assert drawn[f"{label} (snapshots)"].get_linestyle() == "None"  # markers only, on top
        assert drawn[f"{label} (snapshots)"].get_zorder() > drawn[label].get_zorder()
    fc_axes = next(a for a in fig.axes if a.get_ylabel() == "F$_c$/F$_{max}$")
    drawn = lines(fc_axes)
    np.testing.assert_array_equal(drawn["F$_c$/F$_{max}$"].get_ydata(), column(samples, "F_c_rel"))
    np.testing.assert_array_equal(drawn["F$_c$/F$_{max}$ (snapshots)"].get_ydata(), column(snapshots, "F_c_rel"))
    legend = [t.get_text() for t in kp1_axes.get_legend().get_texts()]
    assert legend == [f"K+1 (every {EVERY_STEPS} steps)", "backbone", "chain length", "snapshots"]


def test_fig6a_friction_is_every_shear_row_over_the_series(series_run, series_figures):
    fig = series_figures["fig6a_kp1_fc_friction"]
    (friction_axes,) = [a for a in fig.axes if a.get_ylabel() == "friction μ"]
    strains = column(shear_samples(series_run), "shear_strain")
    shear = [r for r in rows(series_run / "timeseries.csv")
             if r["stage"] == "shear" and strains.min() <= float(r["shear_strain"]) <= strains.max()]
    x, y = friction_axes.get_lines()[0].get_data()
    np.testing.assert_array_equal(x, [float(r["shear_strain"]) for r in shear])
    np.testing.assert_array_equal(y, [float(r["friction"]) for r in shear])
    # The series' samples are on the same strain axis: each is a friction row's strain.
    assert set(strains) <= set(x)


def test_fig6b_draws_every_percolating_sample(series_run, series_figures):
    ax = series_figures["fig6b_kp1_vs_fc"].axes[0]
    by_label = {c.get_label(): c for c in ax.collections}
    samples = [r for r in shear_samples(series_run) if r["K_plus_1"] != "" and r["F_c_rel"] != ""]
    offsets = by_label["samples"].get_offsets()
    np.testing.assert_array_equal(offsets[:, 0], column(samples, "F_c_rel"))
    np.testing.assert_array_equal(offsets[:, 1], column(samples, "K_plus_1"))
    np.testing.assert_array_equal(by_label["samples"].get_array(), column(samples, "shear_strain"))
    snapshots = snapshot_rows(series_run)
    offsets = by_label["snapshots"].get_offsets()
    np.testing.assert_array_equal(offsets[:, 0], column(snapshots, "F_c_rel"))
    np.testing.assert_array_equal(offsets[:, 1], column(snapshots, "K_plus_1"))
    assert by_label["snapshots"].get_zorder() > by_label["samples"].get_zorder()
    # One strain scale for both.
    assert by_label["samples"].norm.vmin == by_label["snapshots"].norm.vmin
    assert by_label["samples"].norm.vmax == by_label["snapshots"].norm.vmax


def test_the_strain_window_applies_to_the_series(series_run):
    snapshots = snapshot_rows(series_run)
    window = (number(snapshots[1]["shear_strain"]) - 1e-9, number(snapshots[-1]["shear_strain"]) + 1e-9)
    figs = paper_figures.make_figures(series_run, window)
    inside = [r for r in shear_samples(series_run) if window[0] <= number(r["shear_strain"]) <= window[1]]
    kp1_axes = next(a for a in figs["fig6a_kp1_fc_friction"].axes if a.get_ylabel() == "K+1 (particles)")
    np.testing.assert_array_equal(lines(kp1_axes)["K+1"].get_xdata(), column(inside, "shear_strain"))
    by_label = {c.get_label(): c for c in figs["fig6b_kp1_vs_fc"].axes[0].collections}
    assert len(by_label["samples"].get_offsets()) == sum(r["K_plus_1"] != "" for r in inside)


def test_without_the_series_fig6_is_the_snapshots_lines_as_before(series_run, tmp_path):
    # The same run folder with analysis_series.csv moved away: the lines of before the series.
    copy = tmp_path / "run"
    shutil.copytree(series_run, copy)
    (copy / "analysis_series.csv").unlink()
    figs = paper_figures.make_figures(copy)
    snapshots = snapshot_rows(copy)
    fig = figs["fig6a_kp1_fc_friction"]
    kp1_axes = next(a for a in fig.axes if a.get_ylabel() == "K+1 (particles)")
    drawn = lines(kp1_axes)
    assert list(drawn) == ["K+1", "backbone", "chain length"]
    for label, name, marker, style in (("K+1", "K_plus_1", "o", "-"), ("backbone", "backbone", "s", "--"),
                                       ("chain length", "chain_length", "^", ":")):
        assert (drawn[label].get_marker(), drawn[label].get_linestyle()) == (marker, style), label
        np.testing.assert_array_equal(drawn[label].get_xdata(), column(snapshots, "shear_strain"))
        np.testing.assert_array_equal(drawn[label].get_ydata(), column(snapshots, name))
    fc_axes = next(a for a in fig.axes if a.get_ylabel() == "F$_c$/F$_{max}$")
    assert [l.get_label() for l in fc_axes.get_lines()] == ["F$_c$/F$_{max}$"]
    assert [t.get_text() for t in kp1_axes.get_legend().get_texts()] == ["K+1", "backbone", "chain length"]
    (friction_axes,) = [a for a in fig.axes if a.get_ylabel() == "friction μ"]
    strains = column(snapshots, "shear_strain")
    assert friction_axes.get_lines()[0].get_xdata().min() >= strains.min()  # over the snapshots' strains
    (points,) = figs["fig6b_kp1_vs_fc"].axes[0].collections
    np.testing.assert_array_equal(points.get_offsets()[:, 0], column(snapshots, "F_c_rel"))


def test_gouge_figures_on_a_run_with_the_series(series_run):
    p = gouge_command("figures", series_run, "-o", series_run / "figures_png")
    assert "Wrote 7 figures" in p.stdout, p.stdout + p.stderr
    assert (series_run / "figures_png" / "fig6a_kp1_fc_friction.png").stat().st_size > 10000
