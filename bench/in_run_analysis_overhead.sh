#!/usr/bin/env bash
# The cost of the in-run analysis (analysis.every_steps, RUN_DIR/analysis_series.csv) on the
# default cell: one sheared state, resumed for STEPS steps with the series off, every 100 and
# every 10 steps, at 1 and 2 threads, the variants alternated round by round; prints the
# stepping rate (particle steps per second, the timed steps only) and the peak RSS of each run.
# Usage: bench/in_run_analysis_overhead.sh GOUGE WORK [ROUNDS] [STEPS]
set -euo pipefail
G=$(realpath "${1:?gouge binary}")
W=${2:?work folder}
ROUNDS=${3:-3}
STEPS=${4:-3000}
mkdir -p "$W"
cd "$W"
# the time series every 10 steps in every variant, so that every_steps = 10 is allowed and the
# variants differ by the series only; no snapshot or checkpoint inside the timed steps
COMMON=(--set output.timeseries_every_steps=10 --set output.snapshot_every_steps=0
        --set output.checkpoint_every_steps=0)
[ -e prep/checkpoint.h5 ] || "$G" run -q --set run.shear_strain=0.02 "${COMMON[@]}" -o prep >/dev/null
echo "round threads every_steps particle_steps_per_s peak_rss_kb"
for round in $(seq "$ROUNDS"); do
  for threads in 1 2; do
    for k in 0 100 10; do
      rm -rf w && cp -r prep w
      out=$( { /usr/bin/time -f "rss %M" "$G" run -q --resume w --threads "$threads" "${COMMON[@]}" \
                 --set run.shear_strain=10 --set analysis.every_steps=$k --stop-after-steps "$STEPS"; } 2>&1)
      rate=$(echo "$out" | sed -n 's/.*particle_steps_per_s=\([0-9.e+]*\).*/\1/p')
      rss=$(echo "$out" | sed -n 's/^rss \([0-9]*\)/\1/p')
      echo "$round $threads $k $rate $rss"
    done
  done
done
