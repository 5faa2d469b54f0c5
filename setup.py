"""The build of `pip install .` (pyproject.toml): setuptools packs python/gouge, and build_ext
runs the project's CMake to build the compiled module gouge._gouge from the same C++ and the same
CMakeLists.txt as the gouge command (docs/python.md, "pip install").

Environment:
  GOUGE_BUILD_DIR   the CMake build folder (default: build-pip/ in the source tree, kept between
                    installs, so that a second install compiles only what changed). A folder that
                    is already a configured gouge build (it has a CMakeCache.txt: build/ of
                    scripts/build.sh, say) is not configured again: its _gouge target is built
                    and packed as it is.
  GOUGE_BUILD_JOBS  parallel compile jobs (default: CMAKE_BUILD_PARALLEL_LEVEL, else the CPUs)
  GOUGE_CMAKE_ARGS  more -D options for a fresh configure (split on spaces)
"""
import atexit
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    """The VERSION of project(gouge ...) in CMakeLists.txt: the one version of the project."""
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    m = re.search(r"project\s*\(\s*gouge\s+VERSION\s+([0-9][0-9A-Za-z.]*)", text)
    if not m:
        sys.exit("setup.py: no `project(gouge VERSION x.y.z ...)` in CMakeLists.txt")
    return m.group(1)


def cmake_build_dir():
    given = os.environ.get("GOUGE_BUILD_DIR")
    return Path(given).resolve() if given else ROOT / "build-pip"


def cache_value(cache, name):
    m = re.search(rf"^{re.escape(name)}:[A-Z]+=(.*)$", cache, re.M)
    return m.group(1) if m else None


class CMakeBuild(build_ext):
    """Builds gouge._gouge with CMake and copies it where setuptools packs the extension."""

    def run(self):
        for ext in self.extensions:
            self.build_extension(ext)

    def build_extension(self, ext):
        cmake = shutil.which("cmake")
        if cmake is None:
            raise SystemExit("gouge: building the Python module needs CMake (Debian: apt-get install cmake "
                             "ninja-build, or run scripts/install-deps.sh)")
        build_dir = cmake_build_dir()
        cache_file = build_dir / "CMakeCache.txt"
        given = "GOUGE_BUILD_DIR" in os.environ
        if not (given and cache_file.is_file()):
            self.configure(cmake, build_dir)
        cache = cache_file.read_text(encoding="utf-8", errors="replace")
        if cache_value(cache, "GOUGE_BUILD_PYTHON") not in ("ON", "TRUE", "1"):
            raise SystemExit(f"gouge: {build_dir} builds no Python module (GOUGE_BUILD_PYTHON is off: pybind11 "
                             "was not found). Debian: apt-get install pybind11-dev python3-dev; with a package "
                             "index, pip install pybind11")
        jobs = os.environ.get("GOUGE_BUILD_JOBS") or os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        self.announce(f"gouge: cmake --build {build_dir} --target _gouge -j {jobs}", level=2)
        subprocess.run([cmake, "--build", str(build_dir), "--target", "_gouge", "-j", jobs], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = build_dir / "python" / "gouge" / f"_gouge{suffix}"
        if not built.is_file():
            others = sorted(p.name for p in (build_dir / "python" / "gouge").glob("_gouge*"))
            raise SystemExit(f"gouge: {built} was not built; {build_dir} holds {others or 'no module'}: it was "
                             f"configured for another Python than this one ({sys.executable}, {suffix}). "
                             "Leave GOUGE_BUILD_DIR unset, or configure that build with -DGOUGE_PYTHON=" + sys.executable)
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)

    def configure(self, cmake, build_dir):
        args = [cmake, "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                f"-DGOUGE_PYTHON={sys.executable}", "-DGOUGE_BUILD_TESTS=OFF", "-DGOUGE_BUILD_BENCH=OFF"]
        if not (build_dir / "CMakeCache.txt").is_file() and shutil.which("ninja"):
            args += ["-G", "Ninja"]
        try:  # pybind11 from the package index (an isolated build); else Debian's pybind11-dev
            import pybind11
            args.append(f"-Dpybind11_DIR={pybind11.get_cmake_dir()}")
        except ImportError:
            pass
        args += os.environ.get("GOUGE_CMAKE_ARGS", "").split()
        self.announce(" ".join(args), level=2)
        subprocess.run(args, check=True)


# setuptools' own staging (build/lib..., bdist...) goes to a temporary folder: build/ in the source
# tree is the CMake build of scripts/build.sh, and nothing of pip's is left in the tree but build-pip/.
staging = Path(tempfile.mkdtemp(prefix="gouge-setuptools-"))
atexit.register(shutil.rmtree, staging, ignore_errors=True)

setup(
    version=project_version(),
    package_dir={"": "python"},
    packages=["gouge"],
    package_data={"gouge": ["py.typed"]},
    ext_modules=[Extension("gouge._gouge", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(staging / "build")}, "egg_info": {"egg_base": str(staging)}},
)
