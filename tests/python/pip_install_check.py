"""`pip install .` as a user does it (docs/python.md), run by CTest as python_pip_install:

1. a clean venv with --system-site-packages (numpy, pandas from Debian), `pip install
   --no-build-isolation --no-index .` into it;
2. the system Python's user site (PYTHONUSERBASE in a temporary folder, so that nothing of the
   machine's is touched), `pip install --user --break-system-packages --no-build-isolation .`;

then, from a folder outside the source tree and with no PYTHONPATH, `import gouge` must come
from where pip put it, `gouge.__version__` must be the project's version in CMakeLists.txt, and
a tiny simulation must run.

The C++ is built by the backend (setup.py) through the project's CMake. GOUGE_BUILD_DIR names the
CMake build it reuses (CTest passes this build's own folder: nothing to compile, so the test takes
tens of seconds); GOUGE_PIP_TEST_FRESH=1 configures and builds a fresh one in the temporary
folder instead (-j GOUGE_BUILD_JOBS, default 2; minutes).
Usage: python3 pip_install_check.py SOURCE_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CHECK = r"""
import os, sys
from pathlib import Path
import gouge
where = Path(gouge.__file__).resolve()
assert Path(sys.argv[1]).resolve() in where.parents, f"gouge imported from {where}, not from {sys.argv[1]}"
assert gouge.__version__ == sys.argv[2], (gouge.__version__, sys.argv[2])
summary = gouge.simulate({"cell": {"particles": 300, "length_x_diameters": 8, "width_y_diameters": 5},
                          "loading": {"approach_velocity_m_per_s": 10.0}}, "run", threads=1,
                         stop_after_steps=600, progress=None)
assert summary["state"] == "stopped" and summary["steps"] == 600, summary
assert gouge.Run("run").status["step"] == 600
print("ok", gouge.__version__, where.parent)
"""


def run(cmd, **kw):
    print("+", " ".join(map(str, cmd)), flush=True)
    t = time.monotonic()
    subprocess.run(list(map(str, cmd)), check=True, **kw)
    print(f"  ({time.monotonic() - t:.1f} s)", flush=True)


def main():
    source = Path(sys.argv[1]).resolve()
    version = re.search(r"project\(\s*gouge\s+VERSION\s+([0-9.]+)", (source / "CMakeLists.txt").read_text()).group(1)
    python = os.environ.get("GOUGE_PYTHON", "/usr/bin/python3")
    tmp = Path(tempfile.mkdtemp(prefix="gouge-pip-test-"))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONUSERBASE", "PIP_USER")}
    env.setdefault("GOUGE_BUILD_JOBS", "2")
    if os.environ.get("GOUGE_PIP_TEST_FRESH") == "1" or not env.get("GOUGE_BUILD_DIR"):
        env["GOUGE_BUILD_DIR"] = str(tmp / "cmake-build")
    pip_quiet = ["--disable-pip-version-check", "--no-input", "--no-index", "--no-build-isolation"]
    try:
        t0 = time.monotonic()
        venv = tmp / "venv"
        run([python, "-m", "venv", "--system-site-packages", venv], env=env)
        run([venv / "bin" / "pip", "install", *pip_quiet, source], env=env, cwd=tmp)
        site = subprocess.run([venv / "bin" / "python", "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                              env=env, capture_output=True, text=True, check=True).stdout.strip()
        work = tmp / "work-venv"
        work.mkdir()
        run([venv / "bin" / "python", "-X", "faulthandler", "-c", CHECK, site, version], env=env, cwd=work)

        user_env = dict(env, PYTHONUSERBASE=str(tmp / "user"))
        run([python, "-m", "pip", "install", "--user", "--break-system-packages", *pip_quiet, source],
            env=user_env, cwd=tmp)
        user_site = subprocess.run([python, "-c", "import site; print(site.getusersitepackages())"],
                                   env=user_env, capture_output=True, text=True, check=True).stdout.strip()
        work = tmp / "work-user"
        work.mkdir()
        run([python, "-X", "faulthandler", "-c", CHECK, user_site, version], env=user_env, cwd=work)
        print(f"pip install test: {time.monotonic() - t0:.0f} s in all")
    except BaseException:
        print(f"(left {tmp} as it was, to look at)")
        raise
    else:
        shutil.rmtree(tmp, ignore_errors=True)
    # pip builds in the source tree: nothing of it may stay there (build-pip/ only when
    # GOUGE_BUILD_DIR is unset, which this test never leaves it)
    left = [p.name for p in source.iterdir() if p.name.endswith(".egg-info")] + \
           [p.name for p in (source / "python").iterdir() if p.name.endswith(".egg-info")]
    assert not left, f"pip left {left} in the source tree"


if __name__ == "__main__":
    main()
