"""The paper's figures: files of the right kind and size, drawn from the run's own data (the
plotted lines compared with the CSV and JSON files read here with csv and json), from Python
and from `gouge figures`."""
import csv
import json
import struct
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
                     "figS2_forces", "percolation_curve", "force_distribution"}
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


def test_fig6_and_s2_are_per_snapshot_csv(tiny_run, figures):
    figs = figures
    ps = rows(tiny_run / "analysis" / "per_snapshot.csv")
    strain = [number(r["shear_strain"]) for r in ps]
    x, y = line_data(figs["fig6a_kp1_fc_friction"].axes[0], "K+1")
    assert np.array_equal(x, strain) and np.array_equal(y, [number(r["K_plus_1"]) for r in ps])
    x, y = line_data(figs["fig6a_kp1_fc_friction"].axes[1], "F$_c$/F$_{max}$")
    assert np.array_equal(y, [number(r["F_c_rel"]) for r in ps])
    for label, column in (("F$_{max}$", "F_max"), ("F$_c$", "F_c"), ("F$_{mean}$", "F_mean")):
        x, y = line_data(figs["figS2_forces"].axes[0], label)
        assert np.array_equal(y, [number(r[column]) for r in ps]), column
    offsets = figs["fig6b_kp1_vs_fc"].axes[0].collections[0].get_offsets()
    assert np.array_equal(offsets[:, 0], [number(r["F_c_rel"]) for r in ps])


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
