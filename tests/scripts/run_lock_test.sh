#!/usr/bin/env bash
# One process per run folder (issue 27, RUN_DIR/.lock): while a run runs, a second `gouge run -o`
# or `gouge run --resume` on its folder is refused with the holder's PID in the message, and
# `gouge campaign --list` shows the run as live, not resumable; after the run is killed with
# SIGKILL (the kernel releases its lock), a resume takes the folder over and goes on. ~15 s.
set -euo pipefail
G=${GOUGE_BINARY:?}
W=$(mktemp -d)
pid=
cleanup() {
  [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null || true
  rm -rf "$W"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
ARGS=(--set cell.particles=1200 --set run.shear_strain=5 --set output.checkpoint_every_steps=2000)

# A campaign of one run, so that --list can be asked about the run folder.
mkdir -p "$W/c/runs"
cat > "$W/campaign.toml" <<EOF
[campaign]
output = "$W/c"
[[run]]
name = "r"
config = "r.toml"
EOF
: > "$W/r.toml"
D="$W/c/runs/r"

"$G" run -q -o "$D" "${ARGS[@]}" >/dev/null 2>"$W/first.err" &
pid=$!
for _ in $(seq 600); do  # until its first checkpoint (and so its lock) is there
  [ -f "$D/checkpoint.h5" ] && break
  kill -0 "$pid" 2>/dev/null || fail "the first run ended early: $(cat "$W/first.err")"
  sleep 0.1
done
[ -f "$D/checkpoint.h5" ] || fail "no checkpoint after 60 s"

rc=0
"$G" run -q --resume "$D" >/dev/null 2>"$W/resume.err" || rc=$?
[ "$rc" -eq 1 ] || fail "a --resume beside the live run: exit $rc, expected 1: $(cat "$W/resume.err")"
grep -q "in use by another gouge run (PID $pid on host " "$W/resume.err" ||
  fail "the refusal does not name the holder's PID $pid: $(cat "$W/resume.err")"
echo "second --resume: $(cat "$W/resume.err")"

rc=0
"$G" run -q -o "$D" "${ARGS[@]}" >/dev/null 2>"$W/new.err" || rc=$?
[ "$rc" -eq 1 ] || fail "a second -o on the live run's folder: exit $rc, expected 1: $(cat "$W/new.err")"
grep -q "PID $pid on host " "$W/new.err" || fail "the refusal does not name PID $pid: $(cat "$W/new.err")"
echo "second -o: $(cat "$W/new.err")"

"$G" campaign "$W/campaign.toml" --list > "$W/list.txt" 2>&1 || fail "campaign --list: $(cat "$W/list.txt")"
grep -q "^r  *live .*PID $pid" "$W/list.txt" || fail "campaign --list does not show the run as live: $(cat "$W/list.txt")"
echo "campaign --list: $(grep '^r ' "$W/list.txt")"

kill -0 "$pid" 2>/dev/null || fail "the first run did not survive the refused ones: $(cat "$W/first.err")"
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
pid=

"$G" campaign "$W/campaign.toml" --list > "$W/list.txt" 2>&1
grep -q "^r  *resumable" "$W/list.txt" || fail "after SIGKILL, --list does not show the run as resumable: $(cat "$W/list.txt")"
"$G" run -q --resume "$D" --stop-after-steps 200 >/dev/null 2>"$W/after.err" ||
  fail "the resume after SIGKILL was refused: $(cat "$W/after.err")"
echo "after SIGKILL: --resume took the folder over"
echo "PASS"
