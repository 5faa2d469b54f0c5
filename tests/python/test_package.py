"""The package as a Python user meets it: its version, gouge.run, run folders refused at once,
short reprs, one name for F_c / F_max, type hints, and a clear message from a Python that lacks
numpy."""
import os
import re
import subprocess
import sys
import typing
import warnings

import pytest

import gouge
from conftest import SOURCE, TINY_CELL


def cmake_project_version():
    text = (SOURCE / "CMakeLists.txt").read_text()
    return re.search(r"project\(\s*gouge\s+VERSION\s+([0-9.]+)", text).group(1)


def test_version_is_the_projects():
    assert gouge.__version__ == cmake_project_version()
    assert re.fullmatch(r"\d+\.\d+\.\d+", gouge.__version__)


def test_gouge_run_is_the_command_run_as_a_function(tmp_path, tiny_run):
    assert callable(gouge.run)
    summary = gouge.run(TINY_CELL, tmp_path / "run", threads=1, stop_after_steps=400, progress=None)
    assert summary["state"] == "stopped" and summary["steps"] == 400
    assert gouge.Run(tmp_path / "run").status["step"] == 400
    # a run folder given alone: the message says how to open it
    with pytest.raises(gouge.Error, match=r"gouge\.Run\("):
        gouge.run(tiny_run)
    with pytest.raises(gouge.Error, match="give the folder"):
        gouge.run(TINY_CELL)
    # the module that was gouge.run is still importable by that name
    from gouge.run import Run, read_snapshot
    assert Run is gouge.Run and read_snapshot is gouge.read_snapshot


def test_a_folder_that_is_not_a_run_is_refused_at_construction(tmp_path, tiny_run):
    (tmp_path / "empty").mkdir()
    with pytest.raises(gouge.Error, match="not a gouge run folder") as e:
        gouge.Run(tmp_path / "empty")
    assert "gouge.simulate" in str(e.value)
    (tmp_path / "file.h5").write_text("x")
    with pytest.raises(gouge.Error, match="a file, not a run folder.*gouge.read_snapshot"):
        gouge.Run(tmp_path / "file.h5")
    with pytest.raises(gouge.Error, match="no such run folder"):
        gouge.Run(tmp_path / "absent")
    # a folder of converted dumps (snapshots/ only) is a run folder
    (tmp_path / "converted" / "snapshots").mkdir(parents=True)
    assert gouge.Run(tmp_path / "converted").snapshots.files == []
    assert gouge.Run(tiny_run).config["cell"]["particles"] == 300


def test_an_analysis_has_a_short_repr(tiny_run):
    a = gouge.analyze(gouge.Run(tiny_run).snapshots[-1])
    text = repr(a)
    assert len(text) < 400, len(text)
    assert len(str(dict(a))) > 5000  # the dict itself is big: the repr is what is short
    assert text.startswith("<gouge.NetworkAnalysis") and f"K_plus_1={a.K_plus_1}" in text and "F_c=" in text
    assert str(a) == text


def test_F_c_over_F_max_is_F_c_rel_and_the_old_name_is_deprecated(tiny_run):
    a = gouge.analyze(gouge.Run(tiny_run).snapshots[-1])
    assert a.F_c_rel == a["F_c_rel"] == pytest.approx(a.F_c / a.F_max)
    assert "F_c_rel" in gouge.Run(tiny_run).per_snapshot.columns  # the same name as the files'
    with pytest.warns(DeprecationWarning, match="F_c_rel"):
        assert a.F_c_over_F_max == a.F_c_rel
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a.F_c_rel  # the new name does not warn


@pytest.mark.parametrize("function", [gouge.simulate, gouge.resume, gouge.run, gouge.analyze, gouge.read,
                                      gouge.read_snapshot, gouge.figures, gouge.Run.__init__,
                                      gouge.NetworkAnalysis.threshold, gouge.NetworkAnalysis.spanning_clusters])
def test_the_public_functions_have_type_hints(function):
    hints = typing.get_type_hints(function)  # also resolves every annotation
    assert "return" in hints
    names = [n for n in function.__code__.co_varnames[: function.__code__.co_argcount + function.__code__.co_kwonlyargcount]
             if n != "self"]
    assert all(n in hints for n in names), (names, hints)


def test_a_python_without_numpy_is_told_what_to_do(tmp_path):
    """A venv without the system's packages stands for a pyenv or conda Python without numpy."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", tmp_path / "bare"], check=True)
    bare = tmp_path / "bare" / "bin" / "python"
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(gouge.__file__)))
    p = subprocess.run([bare, "-c", "import gouge"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode != 0
    last = p.stderr.strip().splitlines()
    message = "\n".join(last[-4:])
    assert "ImportError: gouge: this Python has no numpy" in message, p.stderr
    assert str(bare) in message and "--system-site-packages" in message and "python3-numpy" in message


def test_one_threshold_given_alone_is_a_list_of_one():
    ends, forces = [[0, -1], [0, 1], [1, -2]], [3.0, 2.0, 4.0]
    one = gouge.analyze(ends=ends, forces=forces, thresholds="0.5Fc")
    assert [t["name"] for t in one["thresholds"]] == ["1Fc", "0.5Fc"]
    assert one.threshold("0.5Fc")["spanning_clusters"] == 1
