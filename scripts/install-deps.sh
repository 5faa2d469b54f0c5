#!/usr/bin/env bash
# Installs every Debian package gouge needs to build, test and compare against its peers.
# Safe to run again; needs root (or sudo) on Debian 12.
set -euo pipefail
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
BUILD_PKGS=(build-essential cmake ninja-build pkg-config
  libhdf5-dev zlib1g-dev hdf5-tools libcli11-dev libtomlplusplus-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev libopenmpi-dev
  pybind11-dev python3-dev)
# python3-numpy, -pandas, -matplotlib: the Python package (docs/python.md) needs them to run.
# python3-venv, -pip, -setuptools, -wheel: `pip install .` into a venv (the python_pip_install test);
# python3-tqdm: the progress bar of gouge.simulate; python3-nbclient, -ipykernel: the notebook test.
TEST_PKGS=(python3 python3-h5py python3-numpy python3-pandas python3-matplotlib python3-pytest
  python3-venv python3-pip python3-setuptools python3-wheel python3-tqdm python3-nbclient python3-ipykernel
  python3-vtk9 chromium liggghts lammps openmpi-bin slurmctld slurmd slurm-client
  clang-14 libclang-rt-14-dev)  # (clang-14, libclang-rt-14-dev: libFuzzer for tests/fuzz)
want=("${BUILD_PKGS[@]}")
[ "${GOUGE_BUILD_ONLY:-0}" = 1 ] || want+=("${TEST_PKGS[@]}")
# Node.js may come from elsewhere (it is preinstalled on some images); only ask Debian when absent.
command -v npm >/dev/null 2>&1 || want+=(nodejs npm)
missing=()
for p in "${want[@]}"; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
