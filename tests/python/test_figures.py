"""The paper's figures: files of the right kind and size, drawn from the run's own data (the
plotted lines compared with the CSV and JSON files read here with csv and json), from Python
and from `gouge figures`; their axes, labels, units, colour keys and strain windows read from
the matplotlib Figure objects."""
import csv
import json
import re
import shutil
import struct
import types
import warnings
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import gouge
from gouge import paper_figures
from conftest import gouge_command

WIDTH_PX = round(paper_figures.COLUMN_WIDTH_IN * paper_figures.PNG_DPI)


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text != "" else np.nan


def line_data(ax, label):
    (line,) = [l for l in ax.get_lines() if l.get_label() == label]
    return line.get_xdata(), line.get_ydata()


@pytest.fixture(scope="module")
def figures(tiny_run):
    return paper_figures.make_figures(tiny_run)


def test_png_files_one_column_wide(tiny_run, tmp_path):
    paths = gouge.figures(gouge.Run(tiny_run), out_dir=tmp_path)
    names = {p.stem for p in paths}
    assert names == {"fig4_friction", "fig5_orientation", "fig6a_kp1_fc_friction", "fig6b_kp1_vs_fc",
                     "forces_vs_strain", "percolation_curve", "force_distribution"}
    for p in paths:
        w, h = png_size(p)
        assert w == WIDTH_PX, p.name
        height_in = paper_figures.HEIGHT_IN.get(p.stem, paper_figures.DEFAULT_HEIGHT_IN)
        assert h == round(height_in * paper_figures.PNG_DPI), p.name
    assert not list(tmp_path.glob(".*.tmp"))  # written to a temporary name, then renamed


def test_gouge_figures_writes_svg(tiny_run):
    p = gouge_command("figures", tiny_run, "--format", "svg")
    assert "Wrote 7 figures" in p.stdout
    svg = tiny_run / "figures" / "fig6a_kp1_fc_friction.svg"
    root = ET.parse(svg).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert float(root.get("width").removesuffix("pt")) == pytest.approx(paper_figures.COLUMN_WIDTH_IN * 72)


def test_gouge_figures_on_a_folder_without_data(tmp_path):
    p = gouge_command("figures", tmp_path, check=False)
    assert p.returncode == 1
    assert p.stderr.startswith("gouge figures: error: ") and str(tmp_path) in p.stderr


def test_fig4_is_the_shear_rows_of_timeseries_csv(tiny_run, figures):
    fig = figures["fig4_friction"]
    shear = [r for r in rows(tiny_run / "timeseries.csv") if r["stage"] == "shear"]
    strain = [float(r["shear_strain"]) for r in shear]
    for label, column in (("mean", "friction"), ("top plate", "friction_top"), ("bottom plate", "friction_bottom")):
        x, y = line_data(fig.axes[0], label)
        assert np.array_equal(x, strain) and np.array_equal(y, [float(r[column]) for r in shear]), label
    x, y = fig.axes[1].get_lines()[0].get_data()
    assert np.allclose(y, [float(r["normal_stress_pa"]) * 1e-6 for r in shear], rtol=1e-15)


def table2_rows(run_dir):
    """per_snapshot.csv's rows that Table 2 counts, by the rule written out here: the shear
    stage, the compaction's last snapshot (strain 0) left out."""
    return [r for r in rows(run_dir / "analysis" / "per_snapshot.csv")
            if r["stage"] in ("shear", "") and number(r["shear_strain"]) > 0]


def test_fig6_and_forces_are_per_snapshot_csv(tiny_run, figures):
    figs = figures
    ps = table2_rows(tiny_run)
    strain = [number(r["shear_strain"]) for r in ps]
    kp1_axes = next(a for a in figs["fig6a_kp1_fc_friction"].axes if a.get_ylabel() == "K+1 (particles)")
    x, y = line_data(kp1_axes, "K+1")
    assert np.array_equal(x, strain) and np.array_equal(y, [number(r["K_plus_1"]) for r in ps])
    for label, column in (("backbone", "backbone"), ("chain length", "chain_length")):  # on K+1's axis
        x, y = line_data(kp1_axes, label)
        assert np.array_equal(x, strain) and np.array_equal(y, [number(r[column]) for r in ps]), column
    assert all(number(r["chain_length"]) <= number(r["backbone"]) <= number(r["K_plus_1"]) for r in ps)
    fc_axes = next(a for a in figs["fig6a_kp1_fc_friction"].axes if a.get_ylabel() == "F$_c$/F$_{max}$")
    x, y = line_data(fc_axes, "F$_c$/F$_{max}$")
    assert np.array_equal(y, [number(r["F_c_rel"]) for r in ps])
    for label, column in (("F$_{max}$", "F_max"), ("F$_c$", "F_c"), ("F$_{mean}$", "F_mean")):
        x, y = line_data(figs["forces_vs_strain"].axes[0], label)
        assert np.array_equal(x, strain) and np.array_equal(y, [number(r[column]) for r in ps]), column
    offsets = figs["fig6b_kp1_vs_fc"].axes[0].collections[0].get_offsets()
    assert np.array_equal(offsets[:, 0], [number(r["F_c_rel"]) for r in ps])


def test_the_compaction_snapshot_is_left_out_as_in_table2(tiny_run, figures):
    all_rows = rows(tiny_run / "analysis" / "per_snapshot.csv")
    kept = table2_rows(tiny_run)
    assert number(all_rows[0]["shear_strain"]) == 0 and len(kept) == len(all_rows) - 1
    table2 = rows(tiny_run / "analysis" / "summary_table2.csv")[0]
    assert int(table2["snapshots"]) == len(kept)
    ps = gouge.Run(tiny_run).per_snapshot
    assert list(paper_figures.table2_snapshots(gouge.Run(tiny_run))) == [r["stage"] == "shear" for r in all_rows]
    strains = {"fig5_orientation": figures["fig5_orientation"].axes[2].collections[0].get_offsets()[:, 0],
               "fig6a_kp1_fc_friction": figures["fig6a_kp1_fc_friction"].axes[1].get_lines()[0].get_xdata(),
               "fig6b_kp1_vs_fc": figures["fig6b_kp1_vs_fc"].axes[0].collections[0].get_array(),
               "forces_vs_strain": figures["forces_vs_strain"].axes[0].get_lines()[0].get_xdata()}
    for name, x in strains.items():
        assert np.array_equal(x, [number(r["shear_strain"]) for r in kept]), name
        assert 0 not in list(x), name
    # One outline per kept snapshot in each rose.
    for rose in figures["fig5_orientation"].axes[:2]:
        assert len(rose.get_lines()) == len(kept)
    assert len(ps) == len(all_rows)


def test_fig6a_friction_is_timeseries_csv(tiny_run, figures):
    fig = figures["fig6a_kp1_fc_friction"]
    (friction,) = [a for a in fig.axes if a.get_ylabel() == "friction μ"]
    kept = [number(r["shear_strain"]) for r in table2_rows(tiny_run)]
    shear = [r for r in rows(tiny_run / "timeseries.csv")
             if r["stage"] == "shear" and min(kept) <= float(r["shear_strain"]) <= max(kept)]
    x, y = friction.get_lines()[0].get_data()
    assert len(shear) > 3 * len(kept)  # every row, not one value per snapshot
    assert np.array_equal(x, [float(r["shear_strain"]) for r in shear])
    assert np.array_equal(y, [float(r["friction"]) for r in shear])


def test_fig6a_data_get_the_column_width(figures):
    fig = figures["fig6a_kp1_fc_friction"]
    labels = {a.get_ylabel() for a in fig.axes}
    assert {"friction μ", "K+1 (particles)", "F$_c$/F$_{max}$"} <= labels
    for a in fig.axes:  # three y axes, no more than two on one axes box
        assert a.get_position().width > 0.62, a.get_ylabel()
    assert_text_inside(fig)


def visible_tick_labels(axis):
    lo, hi = sorted(axis.get_view_interval())
    return [t.get_text() for loc, t in zip(axis.get_majorticklocs(), axis.get_majorticklabels())
            if lo - 1e-12 <= loc <= hi + 1e-12 and t.get_text()]


def assert_text_inside(fig):
    """Every drawn text (labels, titles, visible tick labels) lies inside the figure."""
    renderer = fig._get_renderer()
    texts = [t for a in fig.axes for t in (a.xaxis.label, a.yaxis.label, a.title) if t.get_text()]
    for a in fig.axes:
        for axis in (a.xaxis, a.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            texts += [t for loc, t in zip(axis.get_majorticklocs(), axis.get_majorticklabels())
                      if lo <= loc <= hi and t.get_text()]
    for t in texts:
        b = t.get_window_extent(renderer)
        assert b.x0 >= -0.5 and b.y0 >= -0.5 and b.x1 <= fig.bbox.width + 0.5 and b.y1 <= fig.bbox.height + 0.5, \
            (t.get_text(), b.bounds, fig.bbox.bounds)


def test_fig5_has_both_views_a_strain_key_radial_ticks_and_the_papers_angle(tiny_run, figures):
    fig = figures["fig5_orientation"]
    side, plan, angle, key = fig.axes
    assert side.name == "polar" and plan.name == "polar"
    assert "x-z" in side.get_title() and "x-y" in plan.get_title()
    kept = table2_rows(tiny_run)
    strains = [number(r["shear_strain"]) for r in kept]
    # The colour key: a colorbar of shear strain over the snapshots' strains.
    assert key.get_ylabel() == "shear strain"
    assert key.get_ylim() == pytest.approx((min(strains), max(strains)))
    # Radial ticks with numbers (shares of the strong force), not blank rings.
    for rose in (side, plan):
        numbers = [float(t) for t in visible_tick_labels(rose.yaxis)]
        assert numbers and all(0 < v < 1 for v in numbers), rose.get_title()
        top = max(max(l.get_ydata()) for l in rose.get_lines())
        assert max(numbers) <= top * 1.1
    # The fabric angle as the paper gives it: to the shear direction, top plate moving left.
    assert "to" in angle.get_ylabel() and "shear" in angle.get_ylabel() and "(°)" in angle.get_ylabel()
    y = angle.collections[0].get_offsets()[:, 1]
    assert np.allclose(y, [180 - number(r["fabric_angle_deg"]) for r in kept])
    assert paper_figures.paper_angle_deg(130.0) == pytest.approx(50.0)  # the paper's "~55" of gouge's ~130
    # The x-z rose is mirrored in x as the angle: its largest share lies where 180 - the
    # histogram's largest bin is.
    with open(tiny_run / "analysis" / "snapshots.jsonl") as f:
        first = next(json.loads(line) for line in f if json.loads(line)["step"] == int(kept[0]["step"]))
    hist = first["orientation"]["shear_normal"]
    peak = (np.argmax(hist) + 0.5) * first["orientation"]["bin_width_deg"]
    theta, r = side.get_lines()[0].get_data()
    assert np.rad2deg(theta[np.argmax(r)]) % 180 == pytest.approx(180 - peak, abs=1e-9)
    assert_text_inside(fig)


def test_every_figure_labels_its_axes_with_units(figures):
    for name, fig in figures.items():
        for a in fig.axes:
            if a.name == "polar":
                continue
            assert a.get_ylabel(), (name, "y")
        assert_text_inside(fig)
    assert figures["forces_vs_strain"].axes[0].get_ylabel() == "force (N)"
    assert figures["fig4_friction"].axes[1].get_ylabel() == "σ$_n$ (MPa)"
    assert figures["fig6b_kp1_vs_fc"].axes[1].get_ylabel() == "shear strain"  # its colour key


def test_forces_vs_strain_log_axis_labels_read_f_max():
    # F_max 25-34 N over F_mean 3-4 N: a log axis; a tick label both below and above F_max's
    # range end (20 and 30 N written out), not 20 N and then nothing up to 50.
    per = {"shear_strain": [0.1, 0.2, 0.3], "F_max": [25.0, 34.0, 29.0], "F_c": [7.0, 8.0, 7.5],
           "F_mean": [3.0, 3.5, 4.0]}
    import pandas as pd
    from matplotlib import rc_context
    with rc_context(paper_figures.STYLE):
        fig = paper_figures.forces_vs_strain(types.SimpleNamespace(per_snapshot=pd.DataFrame(per)), np.ones(3, bool))
        fig.draw_without_rendering()
    ax = fig.axes[0]
    assert ax.get_yscale() == "log"
    labels = [float(t) for t in visible_tick_labels(ax.yaxis)]
    assert 20 in labels and 30 in labels and 3 in labels, labels
    assert "Fig. S2" not in "".join(t.get_text() for t in fig.texts)


def test_strain_window_applies_to_every_figure(tiny_run):
    kept = table2_rows(tiny_run)
    window = (number(kept[2]["shear_strain"]) - 1e-9, number(kept[4]["shear_strain"]) + 1e-9)
    inside = [r for r in kept if window[0] <= number(r["shear_strain"]) <= window[1]]
    assert len(inside) == 3
    figs = paper_figures.make_figures(tiny_run, window)
    expected = [number(r["shear_strain"]) for r in inside]
    assert np.array_equal(figs["fig5_orientation"].axes[2].collections[0].get_offsets()[:, 0], expected)
    assert len(figs["fig5_orientation"].axes[0].get_lines()) == 3
    assert np.array_equal(figs["fig6a_kp1_fc_friction"].axes[1].get_lines()[0].get_xdata(), expected)
    friction_x = figs["fig6a_kp1_fc_friction"].axes[0].get_lines()[0].get_xdata()
    assert window[0] <= friction_x.min() and friction_x.max() <= window[1]
    assert np.array_equal(figs["fig6b_kp1_vs_fc"].axes[0].collections[0].get_array(), expected)
    assert np.array_equal(figs["forces_vs_strain"].axes[0].get_lines()[0].get_xdata(), expected)
    for name in ("percolation_curve", "force_distribution"):  # the last snapshot of the window
        assert figs[name].axes[0].get_title().startswith(f"step {inside[-1]['step']},"), name
    # Fig. 4 keeps the whole run and marks the window, as the paper's red box.
    (band,) = [p for p in figs["fig4_friction"].axes[0].patches if p.get_label() == "strain window"]
    xs = band.get_xy()[:, 0]
    assert (xs.min(), xs.max()) == pytest.approx(window)


def test_a_window_without_snapshots_is_said(tiny_run):
    with pytest.warns(paper_figures.FiguresWarning, match=r"strain window 0\.66:0\.8") as caught:
        figs = paper_figures.make_figures(tiny_run, (0.66, 0.8))
    message = str(caught[0].message)
    for r in rows(tiny_run / "analysis" / "per_snapshot.csv")[1:3]:
        assert f"{number(r['shear_strain']):.3g}" in message  # the strains there are
    assert set(figs) == {"fig4_friction"}
    assert set(figs.missing) == set(paper_figures.ANALYSIS_FIGURES)
    p = gouge_command("figures", tiny_run, "--strain-window", "0.66:0.8", "-o", tiny_run / "windowed")
    assert re.search(r"gouge figures: warning: no snapshot .* strain window 0\.66:0\.8", p.stderr), p.stderr
    assert "fig5_orientation" in p.stderr and "Wrote 1 figure to" in p.stdout


def test_gouge_figures_before_gouge_analyze_fails_naming_the_figures(tiny_run, tmp_path):
    run = tmp_path / "not_analysed"
    run.mkdir()
    for name in ("config.toml", "timeseries.csv", "run_status.json"):
        shutil.copy(tiny_run / name, run / name)
    p = gouge_command("figures", run, check=False)
    assert p.returncode == 1, p.stdout
    assert p.stderr.startswith("gouge figures: error: ")
    assert f"gouge analyze {run}" in p.stderr
    for name in paper_figures.ANALYSIS_FIGURES:
        assert name in p.stderr
    assert not (run / "figures").exists()
    # From Python the figures that can be drawn are, with a warning naming the others.
    with pytest.warns(paper_figures.FiguresWarning, match="gouge analyze"):
        figs = paper_figures.make_figures(run)
    assert set(figs) == {"fig4_friction"}


def test_gouge_figures_says_how_to_reach_the_papers_window(tiny_run):
    p = gouge_command("figures", tiny_run, "-o", tiny_run / "noted")
    assert "before the paper's window 0.66-0.8" in p.stdout
    assert "--set run.shear_strain=1" in p.stdout and "--strain-window 0.66:0.8" in p.stdout


def test_force_distribution_is_the_last_snapshots_histogram(tiny_run, figures):
    with open(tiny_run / "analysis" / "snapshots.jsonl") as f:
        last = [json.loads(line) for line in f][-1]
    h = last["force_histogram"]
    width = (h["hi"] - h["lo"]) / h["bins"]
    expected = [(h["lo"] + (k + 0.5) * width, n / (last["n_force_contacts"] * width))
                for k, n in enumerate(h["counts"]) if n > 0]
    x, y = figures["force_distribution"].axes[0].get_lines()[0].get_data()
    assert np.allclose(np.column_stack([x, y]), expected, rtol=1e-12)
    # a density: it integrates to the fraction of forces inside the histogram's range
    assert np.sum(y) * width == pytest.approx(1 - h["overflow"] / last["n_force_contacts"])


def test_campaign_figures_from_figs_s1_s2_csv(tmp_path):
    (tmp_path / "figs_s1_s2.csv").write_text(
        "diameter_um,sigma_n_mpa,run,paper_row,Kp1_mean,Kp1_std,Fc_abs_mean_n,Fc_abs_std_n,F_mean_n,F_max_n,"
        "paper_Kp1_mean,paper_Kp1_std,paper_Fc_abs_mean,paper_Fc_abs_std,paper_F_mean,paper_F_max\n"
        "254,30,c,c,40,4,3.0,0.3,1.5,9,,,,,,\n"
        "254,5,a,a,120,10,0.5,0.05,0.25,2,,,,,,\n"
        "500,15,b,b,20,2,8.0,0.8,4.0,30,,,,,,\n")
    figs = paper_figures.make_figures(tmp_path)
    assert set(figs) == {"figS1_kp1_vs_stress", "figS2_forces_vs_stress"}
    series = {c.get_label(): c.lines[0].get_data() for c in figs["figS1_kp1_vs_stress"].axes[0].containers}
    assert {k: (list(x), list(y)) for k, (x, y) in series.items()} == {
        "d = 254 µm": ([5, 30], [120, 40]), "d = 500 µm": ([15], [20])}  # per size, by stress
    paths = gouge.figures(tmp_path, format="pdf")
    assert all(p.read_bytes()[:5] == b"%PDF-" for p in paths) and len(paths) == 2
