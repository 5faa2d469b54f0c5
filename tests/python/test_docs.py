"""docs/python.md's worked example runs as written: on the tiny run as my_run and on the
LIGGGHTS fixtures as post/."""
import os
import re

import gouge
from conftest import READER_DATA, SOURCE


def test_worked_example_runs(tiny_run, tmp_path, capsys):
    text = (SOURCE / "docs" / "python.md").read_text()
    (code,) = re.findall(r"## Worked example.*?```python\n(.*?)```", text, re.S)
    (tmp_path / "my_run").symlink_to(tiny_run)
    (tmp_path / "post").symlink_to(READER_DATA / "liggghts")
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        namespace = {}
        exec(compile(code, "docs/python.md", "exec"), namespace)
    finally:
        os.chdir(cwd)
    assert (tmp_path / "friction_and_fc.png").stat().st_size > 0
    assert len(namespace["snapshots"]) == 3
    assert isinstance(namespace["a"], gouge.NetworkAnalysis)
    assert len(namespace["k1"]) == namespace["a"].K_plus_1
    printed = capsys.readouterr().out.splitlines()
    assert printed[-3].split()[0] == "0" and printed[-1].split()[0] == "400"  # the dumps' steps
