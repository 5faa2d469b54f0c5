#!/usr/bin/env bash
# A full disk is a stop, not a failure (issue 27): a 1200-grain run into a 3 MB tmpfs ends with
# exit status 1 (not a signal: no HDF5 file is left open for its exit handler), a message that
# says the disk is full, run_status.json "stopped" with the reason, and after the tmpfs is made
# bigger, `gouge run --resume` finishes with the same timeseries.csv bits as an undisturbed run.
# Then a disk full for one write only (GOUGE_FAIL_WRITE_AFTER_BYTES, core/output_file.h): the run
# never exits 0 with rows missing; it stops, and the resume gives the same bits again.
# The tmpfs part needs root (mount); without it only the injection part runs. ~40 s.
set -euo pipefail
G=${GOUGE_BINARY:?}
W=$(mktemp -d)
T="$W/tmpfs"
cleanup() {
  umount "$T" 2>/dev/null || true
  rm -rf "$W"
}
trap cleanup EXIT
ARGS=(--set cell.particles=1200 --set run.shear_strain=0.2 --set output.checkpoint_every_steps=10000)

state_of() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state"])' "$1/run_status.json"; }
fail() { echo "FAIL: $*"; exit 1; }

"$G" run -q -o "$W/reference" "${ARGS[@]}" >/dev/null

expect_stopped() {  # expect_stopped RC STDERR_FILE RUN_DIR
  local rc=$1 err=$2 dir=$3
  [ "$rc" -ne 0 ] || fail "the run exited 0 although a write failed: $(cat "$err")"
  [ "$rc" -lt 128 ] || fail "the run died of signal $((rc - 128)): $(cat "$err")"
  [ "$rc" -eq 1 ] || fail "exit status $rc, expected 1: $(cat "$err")"
  grep -q "no space left on device" "$err" || fail "the message does not say the disk is full: $(cat "$err")"
  [ -f "$dir/checkpoint.h5" ] || fail "no checkpoint kept in $dir"
  [ "$(state_of "$dir")" = stopped ] || fail "run_status.json says $(cat "$dir/run_status.json"), expected stopped"
  grep -q "no space left on device" "$dir/run_status.json" || fail "run_status.json does not say why: $(cat "$dir/run_status.json")"
}

# 1. A real full disk: a 3 MB tmpfs (the checkpoint is 1 MB, written beside the last one: full at one of them).
mkdir -p "$T"
if mount -t tmpfs -o size=3m tmpfs "$T" 2>/dev/null; then
  rc=0
  "$G" run -q -o "$T/run" "${ARGS[@]}" >/dev/null 2>"$W/full.err" || rc=$?
  expect_stopped "$rc" "$W/full.err" "$T/run"
  echo "tmpfs full: exit $rc: $(cat "$W/full.err")"
  mount -o remount,size=64m "$T"
  "$G" run -q --resume "$T/run" >/dev/null
  [ "$(state_of "$T/run")" = finished ] || fail "the resume did not finish: $(cat "$T/run/run_status.json")"
  cmp "$W/reference/timeseries.csv" "$T/run/timeseries.csv" || fail "the resumed time series differs from the undisturbed one"
  echo "tmpfs made bigger: the resume finished with the same timeseries.csv bits"
else
  echo "cannot mount a tmpfs here (not root?): the real full disk is not tried, only the injected one"
fi

# 2. A disk full for one write, then free again: a row of timeseries.csv half-way through the run
# (the rows after it were silently lost when the writer did not check its stream).
half=$(( $(stat -c %s "$W/reference/timeseries.csv") / 2 ))
rc=0
GOUGE_FAIL_WRITE_FILE=timeseries.csv GOUGE_FAIL_WRITE_AFTER_BYTES=$half \
  "$G" run -q -o "$W/blip" "${ARGS[@]}" >/dev/null 2>"$W/blip.err" || rc=$?
expect_stopped "$rc" "$W/blip.err" "$W/blip"
echo "one failed write: exit $rc: $(cat "$W/blip.err")"
"$G" run -q --resume "$W/blip" >/dev/null
cmp "$W/reference/timeseries.csv" "$W/blip/timeseries.csv" || fail "the resumed time series differs from the undisturbed one"
echo "resumed: the same timeseries.csv bits"
echo "PASS"
