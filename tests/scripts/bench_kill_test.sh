#!/usr/bin/env bash
# A `gouge bench` killed with SIGKILL leaves no worker behind: not its gouge measurement, and
# not mpirun with the peer's ranks (lmp on 2 ranks). The peer is a stand-in `lmp` (a script that
# writes its pid and sleeps), and the bench's starting state a 10-step run of the benchmark's
# configuration marked as prepared, so that the bench reaches its workers at once (~5 s).
set -euo pipefail
G=${GOUGE_BINARY:?}
command -v mpirun >/dev/null || { echo "no mpirun: skipped"; exit 77; }
W=$(mktemp -d)
left=()
cleanup() {
  for p in "${left[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$W"
}
trap cleanup EXIT
mkdir -p "$W/bin"
cat > "$W/bin/lmp" <<SCRIPT
#!/bin/sh
echo \$\$ >> "$W/peer_pids"
exec sleep 300
SCRIPT
chmod +x "$W/bin/lmp"
touch "$W/sheared.data"

# The benchmark's configuration (src/bench/gouge_steady_shear.cpp), 10 steps, marked as prepared.
"$G" run -q -o "$W/work/gouge/sheared" --set run.shear_strain=100.0 --set output.snapshot_every_steps=0 \
  --set output.snapshot_after_compaction=false --set output.checkpoint_every_steps=0 --stop-after-steps 10
echo '{"target_shear_strain": 0.2}' > "$W/work/gouge/sheared/bench_prepared.json"

first_pid_running() {  # first_pid_running TEXT: a process whose command line holds TEXT (no procps needed)
  local f cmd
  for f in /proc/[0-9]*/cmdline; do
    cmd=$(tr '\0' ' ' < "$f" 2>/dev/null) || continue
    if [[ "$cmd" == *"$1"* ]]; then
      f=${f#/proc/}; echo "${f%/cmdline}"; return
    fi
  done
}

alive() {  # alive PID: running (a zombie is dead)
  [ -r "/proc/$1/stat" ] && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$1/stat"
}

wait_for() {  # wait_for SECONDS COMMAND...: until the command succeeds
  local until=$((SECONDS + $1)); shift
  until "$@"; do
    [ $SECONDS -lt $until ] || return 1
    sleep 0.2
  done
}

expect_gone() {  # expect_gone WHAT PID...
  local what=$1; shift
  for p in "$@"; do
    if ! wait_for 20 eval "! alive $p"; then
      left+=("$p")
      echo "FAIL: $what (pid $p) still runs after the bench was killed: $(tr '\0' ' ' < /proc/$p/cmdline)"
      exit 1
    fi
  done
  echo "gone: $what ($*)"
}

# 1. Killed while gouge measures (a long timed segment).
PATH="$W/bin:$PATH" "$G" bench --work "$W/work" --threads 1 --peers none --repeats 1 \
  --warmup-steps 5 --steps 1000000 > "$W/bench1.log" 2>&1 &
bench=$!
left+=("$bench")
worker() { first_pid_running "--worker-dir $W/work/gouge/measure/t1_r1"; }
has_worker() { [ -n "$(worker)" ]; }
wait_for 30 has_worker || { cat "$W/bench1.log"; echo "FAIL: no gouge worker"; exit 1; }
w=$(worker)
kill -9 "$bench"
wait "$bench" 2>/dev/null || true
expect_gone "the gouge worker" "$w"

# 2. Killed while the peer runs on 2 ranks under mpirun (after a short gouge measurement).
PATH="$W/bin:$PATH" "$G" bench --work "$W/work" --threads 2 --peers lammps-classic --repeats 1 \
  --warmup-steps 5 --steps 10 --liggghts-state "$W/sheared.data" > "$W/bench2.log" 2>&1 &
bench=$!
left+=("$bench")
two_ranks() { [ -f "$W/peer_pids" ] && [ "$(wc -l < "$W/peer_pids")" -ge 2 ]; }
wait_for 60 two_ranks || { cat "$W/bench2.log"; echo "FAIL: the stand-in lmp did not start on 2 ranks"; exit 1; }
launcher=$(first_pid_running "mpirun --allow-run-as-root --oversubscribe -np 2 $W/bin/lmp")
[ -n "$launcher" ] || { echo "FAIL: no mpirun"; exit 1; }
ranks=$(cat "$W/peer_pids")
left+=($launcher $ranks)
kill -9 "$bench"
wait "$bench" 2>/dev/null || true
expect_gone "mpirun" "$launcher"
# shellcheck disable=SC2086
expect_gone "the lmp ranks" $ranks
echo "ok"
