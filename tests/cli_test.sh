#!/usr/bin/env bash
# The pogo tool as a user meets it: JSON output, files written, errors on misuse.
set -euo pipefail
pogo="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out="$("$pogo" sim --model planar --mode bounce --seed 1 --csv "$tmp/run.csv")"
for key in energy_sum energy_norm energy_j integrator bounces max_compression_m compression_limit_m touchdown_speed_max_mps \
    peak_acceleration_g steady position_error_m; do
  grep -q "\"$key\":" <<<"$out" || fail "sim JSON lacks $key: $out"
done
[ "$(wc -l <<<"$out")" -eq 1 ] || fail "sim must print one line"
head -1 "$tmp/run.csv" | grep -q '^t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,phase,contact,spring_length_m,spring_force_n,f1_n,f2_n$' \
  || fail "bad CSV header: $(head -1 "$tmp/run.csv")"
[ "$(wc -l <"$tmp/run.csv")" -eq 18001 ] || fail "CSV should have 18000 samples"

"$pogo" sim --model 3d --mode hover --t-final 2 | grep -q '"bounces":0' || fail "3-D hover should not bounce"
"$pogo" sim --model planar --contact notebook --param pogo.spring_k_npm=300 | grep -q '"contact":"notebook"' \
  || fail "notebook run"

expect_error() {
  local want="$1"; shift
  set +e
  err="$("$pogo" "$@" 2>&1 >/dev/null)"
  code=$?
  set -e
  [ "$code" -eq "$want" ] || fail "'$*' exited $code, wanted $want"
  [ "$(wc -l <<<"$err")" -eq 1 ] || fail "'$*' should print a one-line error, got: $err"
  grep -q '^pogo: error: ' <<<"$err" || fail "'$*' error should start with 'pogo: error:': $err"
}
expect_error 2 sim --model 4d
expect_error 2 topic echo pogo/status --vehicle 1   # status is keyed by service, not vehicle
expect_error 2 topic hz pogo/state --vehicle 1
expect_error 2 sim --param pogo.no_such_key=1
expect_error 2 sim --param pogo.spring_k_npm=-5
expect_error 2 sim --model 3d --contact notebook
expect_error 2 sim --param pogo.spring_k_npm=2e5     # the step guard: a stick the step cannot resolve
expect_error 2 sim --integrator euler               # forward Euler at 1 ms does not resolve the study's contact
expect_error 2 sweep --model 3d --contact notebook --factor noise --out "$tmp/nope"
expect_error 2 frobnicate
expect_error 2 sweep --factor noise
expect_error 2 info
expect_error 1 info "$tmp/no-such-recording.mcap"
"$pogo" sim --help | grep -q -- '--contact' || fail "sim --help"

"$pogo" sweep --factor damping --runs 1 --out "$tmp/sweep" 2>"$tmp/progress" >/dev/null
grep -q 'runs in' "$tmp/progress" || fail "sweep should report its wall time on stderr"
for f in damping.csv damping.png damping_saving.png damping_stats.csv reference.png summary.md; do
  [ -s "$tmp/sweep/$f" ] || fail "sweep did not write $f"
done
head -1 "$tmp/sweep/damping.csv" | grep -q '^value,mode,run,energy_sum,energy_norm,energy_j,bounces' || fail "sweep CSV header"
[ "$(($(wc -l <"$tmp/sweep/damping.csv") - 1))" -eq 42 ] || fail "21 values x 2 modes x 1 run"
file "$tmp/sweep/damping.png" 2>/dev/null | grep -q PNG || head -c 4 "$tmp/sweep/damping.png" | grep -q PNG || fail "not a PNG"
grep -q '12 %' "$tmp/sweep/summary.md" || fail "summary compares with the paper's 12 %"
grep -q 'integrator `rk4`' "$tmp/sweep/summary.md" || fail "summary names the integrator"

"$pogo" sweep --model 3d --factor robot-height --runs 1 --no-plots --out "$tmp/sweep3d" 2>/dev/null >/dev/null
[ "$(($(wc -l <"$tmp/sweep3d/robot-height.csv") - 1))" -eq 10 ] || fail "5 heights x 2 modes x 1 run"
grep -q "Against the paper's real robot" "$tmp/sweep3d/summary.md" || fail "3-D robot heights compared with the paper"
# The experiment on a lab graph asks before it flies; with no terminal to ask on (and no --yes) it starts nothing.
set +e
"$pogo" experiment heights --launch "$(dirname "$0")/../deploy/lab.yaml" --out "$tmp/lab" </dev/null >/dev/null 2>"$tmp/lab.err"
code=$?
set -e
[ "$code" -eq 1 ] || fail "an unconfirmed lab experiment exited $code"
grep -q "on the lab graph (not the emulator)" "$tmp/lab.err" && grep -q "give --yes to fly a lab graph unattended" "$tmp/lab.err" \
  || fail "the lab experiment did not ask: $(cat "$tmp/lab.err")"
[ ! -e "$tmp/lab/launch.log" ] || fail "the unconfirmed lab experiment started the graph"
echo "cli: 1 passed, 0 failed"
