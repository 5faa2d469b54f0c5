#!/usr/bin/env bash
# One run on 1, 2 and 4 MPI ranks (bricks 2 x 1 and 2 x 2) gives the same bits: timeseries.csv
# byte for byte, checkpoint.h5 and every snapshot equal to h5diff; a run stopped on 2 ranks
# and resumed on 3 (and one stopped on 1 and resumed on 2) too; too many ranks for the cell
# is a clear error. Exit 77 (skipped) when gouge was built without MPI.
set -euo pipefail
G=${GOUGE_BINARY:?}
if ! "$G" --version | grep -q "with MPI"; then echo "gouge built without MPI: skipped"; exit 77; fi
command -v mpirun >/dev/null || { echo "no mpirun: skipped"; exit 77; }
command -v h5diff >/dev/null || { echo "no h5diff (hdf5-tools): skipped"; exit 77; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
export OMPI_MCA_mpi_yield_when_idle=1  # more ranks than cores: waiting ranks give way
# (no shared-memory segment files left behind in a container's small /dev/shm)
export OMPI_MCA_btl_vader_backing_directory=/tmp
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W"
SETS=(--set cell.particles=1200 --set cell.length_x_diameters=16 --set cell.width_y_diameters=8
      --set run.shear_strain=0.003 --set output.snapshot_every_steps=1500
      --set output.checkpoint_every_steps=4000 --set output.timeseries_every_steps=100
      --set loading.approach_velocity_m_per_s=10)
MPI=(mpirun --oversubscribe)

same() {  # same <reference run> <run>
  cmp "$1/timeseries.csv" "$2/timeseries.csv"
  h5diff "$1/checkpoint.h5" "$2/checkpoint.h5"
  local n=0
  for f in "$1"/snapshots/*.h5; do h5diff "$f" "$2/snapshots/$(basename "$f")"; n=$((n + 1)); done
  [ "$n" -ge 2 ] || { echo "only $n snapshots to compare"; exit 1; }
  echo "same bits: $2"
}

"$G" run -q "${SETS[@]}" -o r1
for np in 2 4; do
  "${MPI[@]}" -np $np "$G" run "${SETS[@]}" -o r$np 2> r$np.err
  cat r$np.err
  same r1 r$np
done
grep -q "4 ranks, the box cut into 2 x 2 bricks" r4.err || { echo "4 ranks did not cut y"; exit 1; }
# 4 ranks on fewer cores compute unevenly: the load balance moved the cuts (and the bits above
# are still those of one rank)
faces=$(grep "brick faces along x" r4.err | sed 's/.* at //; s/ mm.*//')
echo "x faces: $faces"
echo "$faces" | awk '{ if (NF != 3) exit 1; even = ($1 + $3) / 2; d = $2 - even; if (d < 0) d = -d; exit !(d > 1e-3) }' \
  || { echo "the load balance did not move the x cut of 4 ranks ($faces)"; exit 1; }
steps=$(tail -1 r1/timeseries.csv | cut -d, -f1)
"${MPI[@]}" -np 2 "$G" run -q "${SETS[@]}" -o s23 --stop-after-steps $((steps / 2))
"${MPI[@]}" -np 3 "$G" run -q --resume s23
same r1 s23
"$G" run -q "${SETS[@]}" -o s12 --stop-after-steps $((steps / 3))
"${MPI[@]}" -np 2 "$G" run -q --resume s12
same r1 s12
# 5 ranks cannot cut a 4 x 4 diameter cell into bricks as wide as two grains plus the skin
if "${MPI[@]}" -np 5 "$G" run -q --set cell.particles=100 --set cell.length_x_diameters=4 \
     --set cell.width_y_diameters=4 -o r5 2> r5.err; then
  echo "5 ranks on a 4 x 4 diameter cell should have been refused"; exit 1
fi
grep -q "too small for 5 ranks" r5.err || { cat r5.err; echo "no clear error for 5 ranks"; exit 1; }
[ ! -e r5 ] || { echo "a refused run left its folder"; exit 1; }
# breakable grains run on one rank in this version: several are refused with a clear message
if "${MPI[@]}" -np 2 "$G" run -q --set grains.kind=aggregate --set cell.particles=20 -o rb 2> rb.err; then
  echo "a bonded cell on 2 ranks should have been refused"; exit 1
fi
grep -q "runs on one MPI rank" rb.err || { cat rb.err; echo "no clear error for a bonded cell on 2 ranks"; exit 1; }
echo "all rank counts agree"
