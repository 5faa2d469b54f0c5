"""The figures of breakable grains (gouge.breakage_figures): drawn for a run with bonds, from its
files' numbers (a hand-made run folder whose timeseries.csv, fragments.csv and fragment tables
hold known values), and left out, with one line said, for a run without bonds."""
import shutil

import numpy as np
import pandas as pd
import pytest

from conftest import gouge_command
from gouge import breakage_figures, paper_figures

FRAGMENT_COLUMNS = ("step,time_s,shear_strain,gouge_particles,intact_bonds,fragments,largest_fragment_particles,"
                    "largest_fragment_mass_fraction,D,D_error,x_min_m,n_tail,ks_distance,D_lsq,lognormal_mu,"
                    "lognormal_sigma,loglik_ratio,vuong_z,vuong_p,grains,broken_grains,splitting_grains,"
                    "abrasion_grains,splitting_share,splitting_area_share,file").split(",")
TABLE_COLUMNS = ("rank,particles,volume_m3,diameter_m,mass_fraction_finer,centre_x_m,centre_y_m,centre_z_m,"
                 "gyration_l1_m2,gyration_l2_m2,gyration_l3_m2,radius_of_gyration_m,grain,first_id").split(",")
STEPS = [1000, 2000, 3000, 4000, 5000, 6000]
STRAINS = [0.0, 0.02, 0.04, 0.06, 0.08, 0.1]


def line_data(ax, label):
    (line,) = [l for l in ax.get_lines() if l.get_label() == label]
    return line.get_xdata(), line.get_ydata()


def make_bonds(folder):
    """Turns a copy of a run folder into one of breakable grains: bond counts in timeseries.csv,
    fragments.csv with one row a snapshot, and a fragment table for each with diameters drawn
    from a power law. Returns (timeseries, fragments, tables) as written."""
    ts = pd.read_csv(folder / "timeseries.csv")
    n = len(ts)
    rng = np.random.default_rng(3)
    broken = np.sort(rng.integers(0, 300, n))
    ts["intact_bonds"] = 1000 - broken
    ts["broken_bonds_tension"] = broken // 3
    ts["broken_bonds_shear"] = broken - broken // 3
    ts.to_csv(folder / "timeseries.csv", index=False)
    (folder / "analysis" / "fragments").mkdir(parents=True, exist_ok=True)
    rows, tables = [], {}
    for k, (step, strain) in enumerate(zip(STEPS, STRAINS)):
        d = np.sort(50e-6 * (1 - rng.random(40 + 10 * k)) ** (-1 / 2.5))[::-1]
        d[3] = d[4]  # a tie: N(>=d) counts both
        name = f"snapshot_{step:012d}"
        table = pd.DataFrame({c: 0 for c in TABLE_COLUMNS}, index=range(len(d)))
        table["rank"] = np.arange(1, len(d) + 1)
        table["diameter_m"] = d
        table.to_csv(folder / "analysis" / "fragments" / f"{name}.csv", index=False)
        tables[step] = d
        row = {c: 0 for c in FRAGMENT_COLUMNS}
        row.update(step=step, shear_strain=strain, D=2.4 + 0.05 * k, D_error=0.1, x_min_m=60e-6,
                   n_tail=int((d >= 60e-6).sum()), D_lsq=2.2 + 0.05 * k, file=f"snapshots/{name}.h5")
        rows.append(row)
    rows[0]["D"] = np.nan  # a snapshot without a fit: no point
    fr = pd.DataFrame(rows, columns=FRAGMENT_COLUMNS)
    fr.to_csv(folder / "analysis" / "fragments.csv", index=False)
    return ts, fr, tables


@pytest.fixture(scope="module")
def bonded_run(tiny_run, tmp_path_factory):
    folder = tmp_path_factory.mktemp("bonded") / "run"
    shutil.copytree(tiny_run, folder)
    return folder, *make_bonds(folder)


def test_breakage_figures_are_drawn_for_a_run_with_bonds(bonded_run):
    folder, ts, fr, tables = bonded_run
    figures = paper_figures.make_figures(folder)
    assert set(breakage_figures.BREAKAGE_FIGURES) <= set(figures)

    mu, broken, dim = figures["breakage_vs_strain"].axes
    shear = ts[ts["stage"] == "shear"]
    x, y = line_data(mu, "friction")
    np.testing.assert_allclose(x, shear["shear_strain"])
    np.testing.assert_allclose(y, shear["friction"])
    total = shear["intact_bonds"] + shear["broken_bonds_tension"] + shear["broken_bonds_shear"]
    x, y = line_data(broken, "all")
    np.testing.assert_allclose(y, 100 * (shear["broken_bonds_tension"] + shear["broken_bonds_shear"]) / total)
    x, y = line_data(broken, "tension")
    np.testing.assert_allclose(y, 100 * shear["broken_bonds_tension"] / total)
    x, y = line_data(dim, "D$_{lsq}$")
    fitted = fr[fr["D"].notna()]
    np.testing.assert_allclose(x, fitted["shear_strain"])
    np.testing.assert_allclose(y, fitted["D_lsq"])


def test_size_distribution_is_each_tables_count_at_least_d_with_its_fit(bonded_run):
    folder, _, fr, tables = bonded_run
    fig = paper_figures.make_figures(folder)["size_distribution"]
    (ax,) = fig.axes
    rows = breakage_figures.size_distribution_rows(folder)
    assert list(rows["step"]) == [1000, 3000, 4000, 6000]  # 4 spread from first to last
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    for _, row in rows.iterrows():
        d = tables[row["step"]]
        x, y = line_data(ax, f"γ = {row['shear_strain']:.3g}")
        np.testing.assert_allclose(x, d * 1e6)
        # N(>=d) by brute force, the tie included
        np.testing.assert_array_equal(y, [(d >= v).sum() for v in d])
        if np.isfinite(row["D"]):
            fx, fy = line_data(ax, f"fit D = {row['D']:.2f}")
            np.testing.assert_allclose(fy, row["n_tail"] * (fx / (row["x_min_m"] * 1e6)) ** -row["D"])
            assert fx[0] == pytest.approx(row["x_min_m"] * 1e6)
    # chosen strains: the nearest snapshot to each
    assert list(breakage_figures.size_distribution_rows(folder, [0.043, 0.1])["step"]) == [3000, 6000]


def test_gouge_figures_writes_them_for_bonds_and_says_so_without(bonded_run, tiny_run, tmp_path):
    folder = bonded_run[0]
    p = gouge_command("figures", folder, "-o", tmp_path / "bonded")
    assert (tmp_path / "bonded" / "breakage_vs_strain.png").is_file()
    assert (tmp_path / "bonded" / "size_distribution.png").is_file()
    assert "No bonds" not in p.stdout
    p = gouge_command("figures", tiny_run, "-o", tmp_path / "spheres")
    assert not (tmp_path / "spheres" / "breakage_vs_strain.png").exists()
    assert not (tmp_path / "spheres" / "size_distribution.png").exists()
    said = [line for line in p.stdout.splitlines() if "No bonds" in line]
    assert len(said) == 1 and "breakage_vs_strain" in said[0], p.stdout
    assert not breakage_figures.has_bonds(tiny_run)
    assert "breakage_vs_strain" not in paper_figures.make_figures(tiny_run)


def test_fracture_networks_figure_is_each_events_before_and_after(bonded_run, tmp_path):
    folder = tmp_path / "events"
    shutil.copytree(bonded_run[0], folder)
    assert not breakage_figures.has_fracture_networks(folder)
    assert "fracture_networks" not in paper_figures.make_figures(folder)  # no series: no figure
    events = pd.DataFrame({
        "event": [0, 3, 7], "first_step": [1200, 2500, 4100], "last_step": [1210, 2600, 4150],
        "splits": [1, 2, 1], "breaks": [4, 9, 2], "step_before": [1000, 2000, 4000],
        "step_after": [2000, 3000, 5000],
        "F_c_before": [2.0, 3.0, 2.5], "F_c_after": [1.5, 3.5, 2.0],
        "F_c_rel_before": [0.3, 0.25, np.nan], "F_c_rel_after": [0.2, 0.3, 0.4],
        "K_plus_1_before": [100, 120, 90], "K_plus_1_after": [150, 110, 200]})
    events.to_csv(folder / "analysis" / "fracture_networks.csv", index=False)
    pd.DataFrame({"metric": ["F_c", "F_c_rel", "K_plus_1"], "splitting_events": [3, 2, 3],
                  "rises": [1, 1, 2], "falls": [2, 1, 1], "sign_test_p": [1.0, 1.0, 1.0],
                  "mean_before": [2.5, 0.275, 103.3], "mean_after": [2.33, 0.25, 153.3]}).to_csv(
        folder / "analysis" / "fracture_network_change.csv", index=False)
    fig = paper_figures.make_figures(folder)["fracture_networks"]
    fc, rel, kp1 = fig.axes
    points = [l for l in fc.get_lines() if l.get_marker() == "o"][0]
    np.testing.assert_allclose(points.get_xdata(), events["F_c_before"])
    np.testing.assert_allclose(points.get_ydata(), events["F_c_after"])
    points = [l for l in rel.get_lines() if l.get_marker() == "o"][0]
    np.testing.assert_allclose(points.get_xdata(), [0.3, 0.25])  # the event without a value left out
    np.testing.assert_allclose(points.get_ydata(), [0.2, 0.3])
    assert kp1.get_title().startswith("2 up, 1 down")
