#!/usr/bin/env bash
# Two PogoDrones in one emulated graph (the configuration of deploy/emulator_two_vehicles.yaml): one
# emulator, one of each service, the per-vehicle topics keyed by vehicle id. Both fly a mission at the
# same time, each at its own spot 0.6 m from the other; each must hover within 5 cm RMS of its own goal
# (which a vehicle commanded from the other's samples could not) and bounce.
# Usage: test_two_vehicles.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
source "$(dirname "$0")/graph_lib.sh"

domain=$((30 + ($$ + 77) % 150))
natnet=$((27000 + ($$ % 2000) * 4))
crtp=$((natnet + 1))  # vehicle 1 on crtp, vehicle 2 on crtp + 1
common=(--domain "$domain")

start pogo-estimator --config "$deploy/estimator.yaml"
start pogo-controller --config "$deploy/controller.yaml" --set "vehicles.ids=[1, 2]"
sleep 2
start pogo-emulator --config "$deploy/two_vehicles/emulator_params.yaml" --natnet-port "$natnet" \
  --natnet-data-port $((natnet + 3)) --set crtp_base_port="$crtp"
sleep 0.5
start pogo-mocap-bridge --config "$deploy/two_vehicles/mocap_bridge.yaml" --set natnet.command_port="$natnet" \
  --set "wait_for_subscribers.readers=[estimator, radio-bridge]"  # no recorder here
start pogo-radio-bridge --config "$deploy/radio_bridge.yaml" --link "1=udp://127.0.0.1:$crtp" --link "2=udp://127.0.0.1:$((crtp + 1))"

"$bin/pogo" mission --stall 10 --domain "$domain" --vehicle 1 --bounces 3 --hover-s 5 --timeout 90 >"$work/mission1.out" 2>"$work/mission1.log" &
m1=$!
"$bin/pogo" mission --stall 10 --domain "$domain" --vehicle 2 --at 0.6,0 --bounces 3 --hover-s 5 --timeout 90 >"$work/mission2.out" 2>"$work/mission2.log" &
m2=$!
wait $m1 || fail "vehicle 1's mission did not complete"
wait $m2 || fail "vehicle 2's mission did not complete"
for v in 1 2; do
  summary="$(tail -1 "$work/mission$v.out")"
  python3 -c "import json; d=json.loads('''$summary'''); assert d['hover_rms_error_m'] < 0.05, d; assert d['bounce_time_s'] < 20.0, d; print('vehicle $v: hover RMS %.1f mm, 3 bounces in %.1f s, saving %.1f %%' % (1000*d['hover_rms_error_m'], d['bounce_time_s'], 100*d['saving_sum']))" \
    || fail "vehicle $v: mission figures out of bounds: $summary"
done
grep -q "flying vehicles \[1, 2\]" "$work/pogo-controller.log" || fail "the controller does not fly vehicles 1 and 2"
"$bin/pogo" topic echo pogo/state --domain "$domain" --vehicle 2 -n 20 --duration 10 >"$work/state2.json" 2>&1 || true
python3 -c "import json
rows=[json.loads(l) for l in open('$work/state2.json') if l.startswith('{')]
assert len(rows) == 20 and {r['vehicle_id'] for r in rows} == {2}, rows[:2]
print('pogo topic echo pogo/state --vehicle 2: 20 samples, all of vehicle 2')" || fail "echo --vehicle 2: $(head -c 300 "$work/state2.json")"
echo "two vehicles flew their missions at the same time"
