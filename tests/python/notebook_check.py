"""examples/first_hour.ipynb runs from top to bottom in a Jupyter kernel (nbclient, ipykernel:
Debian's python3-nbclient and python3-ipykernel), as CTest's python_notebook_first_hour. It runs
in a temporary folder (the run it makes goes there) with the build's package on PYTHONPATH, and
must show its figures (PNG outputs), its progress bar and no error.
Usage: python3 notebook_check.py NOTEBOOK SOURCE_DIR"""
import os
import shutil
import sys
import tempfile
from pathlib import Path

import nbformat
from nbclient import NotebookClient


def main():
    notebook, source = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
    tmp = Path(tempfile.mkdtemp(prefix="gouge-notebook-"))
    try:
        os.environ.pop("MPLBACKEND", None)  # the kernel's own inline backend, as in Jupyter
        os.environ["GOUGE_SOURCE_DIR"] = str(source)
        os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # (the kernel debugger's note on frozen modules)
        for name in ("JUPYTER_RUNTIME_DIR", "IPYTHONDIR", "MPLCONFIGDIR"):
            os.environ[name] = str(tmp / name.lower())
        nb = nbformat.read(notebook, as_version=4)
        NotebookClient(nb, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(tmp)}}).execute()
        outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
        errors = [o for o in outputs if o.output_type == "error"]
        assert not errors, errors
        images = [o for o in outputs if "image/png" in o.get("data", {})]
        assert len(images) >= 3, f"{len(images)} figures shown"
        streams = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
        widgets = [o for o in outputs if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
        assert "shear: 100%" in streams or widgets, "no progress bar"  # (a widget where ipywidgets is there)
        assert "Traceback" not in streams
        assert (tmp / "first_hour_run" / "figures" / "fig4_friction.png").is_file()
        print(f"{notebook.name}: {len(nb.cells)} cells, {len(images)} figures")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
