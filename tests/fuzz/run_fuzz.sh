#!/usr/bin/env bash
# Builds the fuzz targets (tests/fuzz/CMakeLists.txt) with clang++-14 into BUILD_DIR and runs
# each for a fixed number of inputs, starting from a corpus of the test data of its format.
# Exit 0: every target ran its inputs without a crash, a sanitizer report or an exception
# other than a refusal; 77: clang++-14 or libFuzzer missing (ctest: skipped); else the first
# target's failure (libFuzzer writes the input that failed as crash-* in the work folder).
# Usage: run_fuzz.sh BUILD_DIR [RUNS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:?usage: run_fuzz.sh BUILD_DIR [RUNS]}"
runs="${2:-3000}"
command -v clang++-14 >/dev/null || { echo "clang++-14 is missing (apt-get install clang-14)"; exit 77; }
ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 \
  || { echo "libFuzzer is missing (apt-get install libclang-rt-14-dev)"; exit 77; }
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build "$build" -j "${GOUGE_FUZZ_JOBS:-2}"

data="$root/tests/data"
corpus_of() {  # the seed inputs of a target: the test data of its format
  case "$1" in
    config) ls "$root"/examples/*.toml ;;
    liggghts) ls "$data"/readers/liggghts/*.dump ;;
    lammps) ls "$data"/readers/lammps/*.dump "$data"/readers/liggghts/tiny.data "$data"/readers/lammps_bonds/*.dump \
              "$data"/readers/lammps_bonds/data.bpm ;;
    esys) ls "$data"/readers/esys/* "$data"/readers/esys_bonds/snap_t=* ;;
    mercury) ls "$data"/readers/mercury/* ;;
    csv) ls "$data"/readers/csv/* ;;
    timeseries) ls "$data"/readers/liggghts/plate_forces_peers_head.txt "$work/timeseries_seed.csv" ;;
    plate_forces) ls "$data"/readers/liggghts/plate_forces_peers_head.txt ;;
  esac
}
work="$build/work"
mkdir -p "$work"
# a timeseries.csv as gouge writes it (docs/run-folder.md), three rows
{
  echo "step,time_s,stage,shear_strain,shear_stress_pa,normal_stress_pa,shear_stress_top_pa,shear_stress_bottom_pa,normal_stress_top_pa,normal_stress_bottom_pa,friction_top,friction_bottom,friction,thickness_m,inertial_number,kinetic_energy_j,contacts,coordination"
  echo "200,9.8e-06,compaction,0,1.2e5,1.4e7,1.1e5,1.3e5,1.45e7,1.35e7,0.0083,0.0096,0.0086,0.0061,0,2.1e-06,9812,4.1"
  echo "400,1.96e-05,shear,0.0012,5.1e6,1.5e7,5.0e6,5.2e6,1.5e7,1.5e7,0.33,0.35,0.34,0.0060,0.001,1.9e-06,9877,4.12"
  echo "600,2.94e-05,shear,0.0024,5.3e6,1.5e7,5.2e6,5.4e6,1.5e7,1.5e7,0.35,0.36,0.353,0.0060,0.001,1.8e-06,9890,4.12"
} > "$work/timeseries_seed.csv"
for target in config liggghts lammps esys mercury csv timeseries plate_forces; do
  corpus="$work/corpus_$target"
  rm -rf "$corpus" && mkdir -p "$corpus"
  # (seeds above 64 kB are cut: libFuzzer's inputs stay small and fast; named with their folder,
  # as two fixture folders may hold files of the same name)
  for f in $(corpus_of "$target"); do head -c 65536 "$f" > "$corpus/$(basename "$(dirname "$f")")_$(basename "$f")"; done
  n="$runs"
  [ "$target" = config ] && n=$(( runs / 3 ))  # (a parse of a whole configuration is slower)
  echo "fuzz_$target: $n inputs from $(ls "$corpus" | wc -l) seeds"
  (cd "$work" && ASAN_OPTIONS=detect_leaks=0 "$build/fuzz_$target" -runs="$n" -max_len=65536 \
      -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 "$corpus" 2>&1 | tail -4)
  # (a failed target exits non-zero: set -e and pipefail stop here with its status)
done
echo "every fuzz target ran $runs inputs without a failure"
