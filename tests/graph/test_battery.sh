#!/usr/bin/env bash
# The battery rules on the emulated battery, through the whole graph: the emulated Crazyflie's 1S cell is nearly
# empty (200 mAh at 12 %), so the flight drains it under load within seconds. The controller lands the vehicle on its
# own goal (battery low), the mission ends naming the reason, the controller's status carries it, the vehicle comes
# down with its motors off, and a new take-off on the drained cell is refused with the voltage and the limit.
# Usage: test_battery.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
source "$(dirname "$0")/graph_lib.sh"

domain=$((30 + ($$ + 41) % 150))
natnet=$((24000 + ($$ % 2000) * 3))
crtp=$((natnet + 1))
common=(--domain "$domain")
py() { python3 -c "$1"; }

start pogo-estimator --config "$deploy/estimator.yaml"
# At rest the drained cell reads ~3.75 V (its 0.96 W of electronics sag it 0.04 V): the take-off limit is set below.
start pogo-controller --config "$deploy/controller.yaml" --set battery.takeoff_min_v=3.7
sleep 2
start pogo-emulator --config "$deploy/emulator_params.yaml" --natnet-port "$natnet" --natnet-data-port $((natnet + 2)) \
  --set crtp_base_port="$crtp" --set battery.capacity_mah=200 --set battery.initial_charge=0.12
sleep 0.5
start pogo-mocap-bridge --config "$deploy/mocap_bridge.yaml" --set natnet.command_port="$natnet" \
  --set "wait_for_subscribers.readers=[estimator, radio-bridge]"  # no recorder here
start pogo-radio-bridge --config "$deploy/radio_bridge.yaml" --link "1=udp://127.0.0.1:$crtp"
wait_for "telemetry" 20 logged pogo-radio-bridge "vehicle 1: telemetry streaming"

# 1. The mission takes off and hovers; the controller lands the vehicle itself when the cell sags to land_below_v.
if "$bin/pogo" mission --domain "$domain" --hover-s 60 --timeout 90 --stall 10 >"$work/mission.out" 2>"$work/mission.log"; then
  fail "the mission completed on a drained battery: $(cat "$work/mission.out")"
fi
grep -q "pogo: error: the controller is landing the vehicle: battery low" "$work/mission.log" \
  || fail "the mission did not name the battery landing: $(tail -3 "$work/mission.log")"
grep -q "mission: the vehicle is left to the goal that took it over" "$work/mission.log" \
  || fail "the mission overrode the controller's landing: $(tail -3 "$work/mission.log")"
logged pogo-controller "vehicle 1: safety-landing: battery low: battery 3\.[0-9]+ V" || fail "the controller logged no battery landing"

# 2. Visible in the status; down with the motors off, not stopped in the air by the critical limit.
"$bin/pogo" topic echo pogo/status --domain "$domain" --duration 3 >"$work/status.json" 2>&1 || true
py "import json
s=[json.loads(l) for l in open('$work/status.json') if l.startswith('{')]
c=[x for x in s if x['service']=='pogo-controller']
assert c and c[-1]['last_error'].startswith('vehicle 1: landing: battery low'), c[-1:]
print('status:', c[-1]['last_error'][:80])" || fail "the controller's status does not carry the battery landing"
wait_for "the landing" 20 logged pogo-controller "vehicle 1: stopped: landed"
"$bin/pogo" topic echo pogo/emulator/truth --domain "$domain" --count 1 >"$work/truth.json" 2>&1 || fail "no truth"
py "import json; d=json.loads(open('$work/truth.json').read().splitlines()[-1]); assert (d['position_m'][2] < 0.05 or d['on_stand']) and max(d['rotor_force_n']) == 0, d" \
  || fail "the vehicle is not down (on its stand or the floor) with its motors off: $(cat "$work/truth.json")"
logged pogo-controller "battery critical" && fail "the critical limit stopped the vehicle before it was down"

# 3. A new take-off on the drained cell is refused, with the voltage and the limit, and the goal tool exits 1.
set +e
"$bin/pogo" goal --mode hover --domain "$domain" --wait 15 >"$work/goal.out" 2>&1
code=$?
set -e
[ "$code" -eq 1 ] || fail "pogo goal on a drained battery exited $code: $(cat "$work/goal.out")"
grep -Eq "take-off refused: battery 3\.[0-9]+ V .* is below battery.takeoff_min_v 3.70 V" "$work/goal.out" \
  || fail "the refusal does not say why: $(cat "$work/goal.out")"
echo "battery: landed by the controller, take-off refused: $(grep -o 'battery 3\.[0-9]* V' "$work/goal.out" | head -1)"
