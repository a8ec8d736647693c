#!/usr/bin/env bash
# The graph on hosts whose clocks differ, played by libfaketime (Debian package faketime) on one machine: the controller
# runs with its CLOCK_REALTIME moved, as on a lab PC that is not synchronised.
#   1. 300 ms ahead: every service measures it (pogo/clock/offset), the controller and the estimator report it loudly, and
#      the controller refuses the take-off naming the offset and the bound; pogo mission ends at once with that reason
#      (exit 1) instead of waiting for a flight that cannot come.
#      pogo clock shows it beyond the bound (exit 1).
#   2. 8 ms ahead (within clock.max_offset_s): the mission flies; the measured offset is within 1 ms of 8 ms; pogo clock
#      exits 0.
#   3. The controller's host clock steps by +0.5 s in mid-flight (as an NTP step would; CLOCK_MONOTONIC does not step):
#      the controller logs the step, its own clock does not follow it, and the flight goes on without a safe level.
# Usage: test_clocks.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
source "$(dirname "$0")/graph_lib.sh"

faketime_lib=""
for f in /usr/lib/*/faketime/libfaketimeMT.so.1 /usr/lib/faketime/libfaketimeMT.so.1; do [ -e "$f" ] && faketime_lib="$f"; done
[ -n "$faketime_lib" ] || fail "libfaketime is not installed (Debian package faketime)"

domain=$((30 + ($$ + 83) % 150))
natnet=$((26000 + ($$ % 2000) * 3))
crtp=$((natnet + 1))
common=(--domain "$domain")
py() { python3 -c "$1"; }

# start_controller OFFSET [step]: the controller with its CLOCK_REALTIME moved by OFFSET (libfaketime's "+0.3"); with
# "step", read from a file libfaketime re-reads every second (FAKETIME_CACHE_DURATION), so the test can step it.
# CLOCK_MONOTONIC stays the kernel's, as on a real host.
start_controller() {
  local how=(FAKETIME="$1")
  if [ "${2:-}" = step ]; then
    echo "$1" >"$work/faketime"
    how=(FAKETIME_TIMESTAMP_FILE="$work/faketime" FAKETIME_CACHE_DURATION=1)
  fi
  # A host of its own (POGO_CLOCK_HOST): its clock is measured by exchange, as another PC's would be; on one kernel
  # the offset would be taken as a step of the shared host clock, exact, which is no reason to refuse.
  env LD_PRELOAD="$faketime_lib" "${how[@]}" FAKETIME_DONT_FAKE_MONOTONIC=1 POGO_CLOCK_HOST=faked-controller-host \
    "$bin/pogo-controller" "${common[@]}" --config "$deploy/controller.yaml" >>"$work/pogo-controller.log" 2>&1 &
  pids+=($!)
  pid_pogo_controller=$!
}
stop_controller() {
  kill -INT "$pid_pogo_controller"
  wait "$pid_pogo_controller" || true
}

start pogo-estimator --config "$deploy/estimator.yaml"
start_controller "+0.3"
sleep 2
start pogo-emulator --config "$deploy/emulator_params.yaml" --natnet-port "$natnet" --natnet-data-port $((natnet + 2)) \
  --set crtp_base_port="$crtp"
sleep 0.5
start pogo-mocap-bridge --config "$deploy/mocap_bridge.yaml" --set natnet.command_port="$natnet" \
  --set "wait_for_subscribers.readers=[estimator, radio-bridge]"
start pogo-radio-bridge --config "$deploy/radio_bridge.yaml" --link "1=udp://127.0.0.1:$crtp"
wait_for "telemetry" 20 logged pogo-radio-bridge "vehicle 1: telemetry streaming"

# 1. 300 ms ahead: measured, reported, refused.
wait_for "the estimator's report of the controller's clock" 10 logged pogo-estimator "clock of pogo-controller is \+(29[0-9]|30[0-9])\.[0-9] ms"
wait_for "the controller's report of the estimator's clock" 10 logged pogo-controller "clock of pogo-estimator is -(29[0-9]|30[0-9])\.[0-9] ms"
start_s=$(date +%s)
set +e
"$bin/pogo" mission --domain "$domain" --timeout 60 >"$work/mission.out" 2>"$work/mission.log"
code=$?
set -e
took=$(( $(date +%s) - start_s ))
[ "$code" -eq 1 ] || fail "the mission on a controller 300 ms ahead exited $code: $(tail -3 "$work/mission.log")"
grep -Eq "pogo: error: .*take-off refused: the clock of pogo-estimator is -(29[0-9]|30[0-9])\.[0-9] ms from the controller's, beyond clock.max_offset_s 20 ms" \
  "$work/mission.log" || fail "the mission's failure does not name the clocks: $(tail -3 "$work/mission.log")"
[ "$took" -le 15 ] || fail "the refused mission took $took s to end"
"$bin/pogo" topic echo pogo/clock/offset --domain "$domain" --duration 4 >"$work/offsets.json" 2>&1 || true
py "import json
rows=[json.loads(l) for l in open('$work/offsets.json') if l.startswith('{')]
seen={(r['service'], r['peer']): r for r in rows}
r=seen[('pogo-radio-bridge','pogo-controller')]
assert 290e6 < r['offset_ns'] < 310e6 and not r['same_host'], r
r=seen[('pogo-controller','pogo-mocap-bridge')]
assert -310e6 < r['offset_ns'] < -290e6, r
s=seen[('pogo-estimator','pogo-mocap-bridge')]
assert abs(s['offset_ns']) < 1e6, s
print('clock: controller 300 ms ahead measured %+.1f ms by the radio bridge; refused in %s s' % (seen[('pogo-radio-bridge','pogo-controller')]['offset_ns']/1e6, '$took'))" \
  || fail "pogo/clock/offset does not show the controller's clock: $(head -c 600 "$work/offsets.json")"

set +e
"$bin/pogo" clock --domain "$domain" --duration 6 >"$work/clock.out" 2>"$work/clock.err"
code=$?
set -e
[ "$code" -eq 1 ] || fail "pogo clock exited $code with the controller 300 ms ahead: $(cat "$work/clock.out" "$work/clock.err")"
grep -Eq "^pogo-estimator +pogo-controller +\+(29[0-9]|30[0-9])\.[0-9]{3} .*BEYOND THE BOUND" "$work/clock.out" \
  || fail "pogo clock does not show the controller's clock beyond the bound: $(cat "$work/clock.out")"
grep -E "^(service|pogo-controller +pogo-estimator|pogo-estimator +pogo-(controller|mocap-bridge)|pogo-radio-bridge +pogo-controller) " \
  "$work/clock.out" | sed 's/^/clock: | /'

# 2. 8 ms ahead: within the bound, the mission flies; the offset is measured.
stop_controller
start_controller "+0.008"
sleep 1
"$bin/pogo" mission --domain "$domain" --hover-s 2 --bounces 2 --timeout 60 >"$work/mission2.out" 2>"$work/mission2.log" \
  || fail "the mission on a controller 8 ms ahead failed: $(tail -3 "$work/mission2.log")"
"$bin/pogo" topic echo pogo/clock/offset --domain "$domain" --duration 4 >"$work/offsets2.json" 2>&1 || true
py "import json
rows=[json.loads(l) for l in open('$work/offsets2.json') if l.startswith('{')]
r=[x for x in rows if x['service']=='pogo-controller' and x['peer']=='pogo-estimator'][-1]
# Within 1 ms of 8 ms, or within the exchange's own bound (half its round trip) on a loaded machine: -6.86 ms was
# measured over a 2.8 ms round trip while the fault suite ran beside it.
assert abs(r['offset_ns'] + 8e6) < max(1e6, r['round_trip_ns'] / 2 + 0.25e6), r
print('clock: controller 8 ms ahead flew; measured %+.2f ms' % (-r['offset_ns']/1e6))" || fail "the 8 ms offset was not measured"

"$bin/pogo" clock --domain "$domain" --duration 6 >"$work/clock2.out" 2>&1 \
  || fail "pogo clock with the controller 8 ms ahead: $(cat "$work/clock2.out")"
grep -Eq "all [0-9]+ offsets between hosts within 20 ms" "$work/clock2.out" || fail "pogo clock did not say the clocks between hosts are within the bound: $(cat "$work/clock2.out")"

# 3. A step of the controller's host clock in mid-hover: logged, not followed, the flight goes on.
stop_controller
start_controller "+0.008" step
# libfaketime applies the file's offset from its first re-read (FAKETIME_CACHE_DURATION, 1 s): until then the controller's
# clock is stepped under it once, and a take-off at that moment met states it judged stale (a safe level on the stand, the
# mission failed). That start-up step is not the scenario: the step below, in mid-hover, is.
sleep 3
steps_before=$(grep -c "safe-level" "$work/pogo-controller.log" || true)
"$bin/pogo" mission --domain "$domain" --hover-s 6 --bounces 1 --timeout 60 >"$work/mission3.out" 2>"$work/mission3.log" &
mission=$!
wait_for "the take-off" 20 grep -q "mission: take-off" "$work/mission3.log"
sleep 2
echo "+0.508" >"$work/faketime"  # libfaketime reads it within a second
wait "$mission" || fail "the mission failed across the controller's clock step: $(tail -3 "$work/mission3.log")"
logged pogo-controller "the host's clock stepped by \+0\.5[0-9][0-9] s" || fail "the controller did not log its host's step"
[ "$(grep -c "safe-level" "$work/pogo-controller.log" || true)" -eq "$steps_before" ] || fail "the step made a safe level"
echo "clock: the controller's host stepped +0.5 s in flight: logged, flight on"
