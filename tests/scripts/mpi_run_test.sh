#!/usr/bin/env bash
# One run on 1, 2 and 4 MPI ranks (bricks 2 x 1 and 2 x 2) gives the same bits: timeseries.csv
# byte for byte, and so analysis_series.csv (analysis.every_steps), checkpoint.h5 and every
# snapshot equal to h5diff; a run stopped on 2 ranks
# and resumed on 3 (and one stopped on 1 and resumed on 2) too; too many ranks for the cell
# is a clear error; a cell of breakable grains (bonds) the same on 1, 2 and 4 ranks and
# resumed on another count. Exit 77 (skipped) when gouge was built without MPI.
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
      --set loading.approach_velocity_m_per_s=10 --set analysis.every_steps=100)
MPI=(mpirun --oversubscribe)

same() {  # same <reference run> <run>
  cmp "$1/timeseries.csv" "$2/timeseries.csv"
  # the in-run analysis of the state gathered to rank 0: the same bytes on any rank count
  cmp "$1/analysis_series.csv" "$2/analysis_series.csv"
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
# breakable grains: weak aggregates (bonds break within the first steps) on 1, 2 and 4 ranks give
# the same bits, the same breaks (step, ids, loads: bond_breaks.h5) and the same checkpoint, and
# so does a run stopped on 2 ranks and resumed on 4, and one stopped on 4 and resumed on 1
BONDED=(--set grains.kind=aggregate --set cell.particles=24 --set cell.length_x_diameters=6
        --set cell.width_y_diameters=6 --set cell.initial_solid_fraction=0.5 --set bonds.cohesion_pa=1e4
        --set loading.approach_velocity_m_per_s=10 --set output.timeseries_every_steps=100
        --set output.checkpoint_every_steps=1000)
BSTEPS=${GOUGE_MPI_BONDED_STEPS:-3000}
same_bonded() {  # same_bonded <reference run> <run>
  cmp "$1/timeseries.csv" "$2/timeseries.csv"
  cmp "$1/checkpoint.h5" "$2/checkpoint.h5"
  cmp "$1/bond_breaks.h5" "$2/bond_breaks.h5"
  echo "same bits and breaks: $2"
}
"$G" run -q "${BONDED[@]}" -o b1 --stop-after-steps "$BSTEPS"
breaks=$(awk -F, 'NR == 1 { for (c = 1; c <= NF; ++c) if ($c ~ /^broken_bonds/) k[c] = 1 }
                  END { n = 0; for (c in k) n += $c; print n }' b1/timeseries.csv)
echo "bonded cell: $breaks bonds broke in $BSTEPS steps"
[ "$breaks" -gt 0 ] || { echo "no bond broke: the bonded comparison tests nothing"; exit 1; }
for np in 2 4; do
  "${MPI[@]}" -np $np "$G" run "${BONDED[@]}" -o b$np --stop-after-steps "$BSTEPS" 2> b$np.err
  cat b$np.err
  same_bonded b1 b$np
done
grep -q "4 ranks, the box cut into 2 x 2 bricks" b4.err || { echo "the bonded cell on 4 ranks did not cut y"; exit 1; }
OMP_NUM_THREADS=2 "${MPI[@]}" -np 2 "$G" run -q "${BONDED[@]}" -o b2t2 --stop-after-steps "$BSTEPS"
same_bonded b1 b2t2
"${MPI[@]}" -np 2 "$G" run -q "${BONDED[@]}" -o bs24 --stop-after-steps $((BSTEPS / 2))
"${MPI[@]}" -np 4 "$G" run -q --resume bs24 --stop-after-steps $((BSTEPS - BSTEPS / 2))
same_bonded b1 bs24
"${MPI[@]}" -np 4 "$G" run -q "${BONDED[@]}" -o bs41 --stop-after-steps $((BSTEPS / 3))
"$G" run -q --resume bs41 --stop-after-steps $((BSTEPS - BSTEPS / 3))
same_bonded b1 bs41
# stronger bonds through compaction into shear: snapshots that hold intact bonds (their loads
# gathered from the ranks) are the same on 2 ranks as on 1
SNAP=(--set grains.kind=aggregate --set cell.particles=24 --set cell.length_x_diameters=6
      --set cell.width_y_diameters=6 --set cell.initial_solid_fraction=0.5 --set bonds.cohesion_pa=3e6
      --set loading.normal_stress_pa=1e6 --set loading.approach_velocity_m_per_s=2
      --set loading.servo_max_velocity_m_per_s=0.5 --set loading.servo_time_constant_steps=2000
      --set loading.compaction_tolerance=0.2 --set run.shear_strain=0.0003 --set output.snapshot_every_steps=3000
      --set output.checkpoint_every_steps=200000 --set output.timeseries_every_steps=1000)
"$G" run -q "${SNAP[@]}" -o c1
"${MPI[@]}" -np 2 "$G" run -q "${SNAP[@]}" -o c2
same_bonded c1 c2
n=0
for f in c1/snapshots/*.h5; do cmp "$f" "c2/snapshots/$(basename "$f")"; n=$((n + 1)); done
[ "$n" -ge 2 ] || { echo "only $n bonded snapshots to compare"; exit 1; }
h5ls "$f" | grep -q "^bonds" || { echo "the last bonded snapshot holds no intact bond"; exit 1; }
echo "same bonded snapshots: c2"
echo "all rank counts agree"
