#!/usr/bin/env bash
# Goals and emergency stops from the live view (control.enabled), as Foxglove's Publish panel sends them (the protocol's
# own npm client, tests/interop/foxglove_publish.mjs):
#   1. The shipped bridge offers no publishing: a goal is refused with the reason and nothing reaches the controller.
#   2. With control.enabled, a goal takes the path of `pogo goal`: what is no goal is refused by the bridge with the
#      reason; a goal the controller takes is answered as accepted, one outside its limits as refused with the
#      controller's reason, each as a status to that client; the emergency stop becomes the goal in force, naming the
#      client as its requester.
#   3. In a secured graph the bridge is read-only as its own identity (pogo-foxglove-bridge): with control.enabled it
#      says the graph refuses its goals and offers no publishing; as pogo-foxglove-control its goals reach the
#      controller, which answers them.
# Usage: test_foxglove_control.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/graph_lib.sh"
source "$here/../interop/reference_reader.sh"
pogo_reference_reader "$(dirname "$bin")/tests/interop/reference_reader"
publish="$(dirname "$POGO_FOXGLOVE_CLIENT")/foxglove_publish.mjs"
export PATH="$bin:$PATH" POGO_RUNS_DIR="$work/runs" POGO_DOMAIN=$((30 + ($$ + 91) % 150))
port=$((8765 + 128 * POGO_DOMAIN))
common=(--domain "$POGO_DOMAIN")
# statuses FILE: the statuses a publish run got, one "level<TAB>message" a line.
statuses() { python3 -c 'import json,sys; [print("%d\t%s" % (s["level"], s["message"])) for s in json.load(open(sys.argv[1]))["statuses"]]' "$1"; }

# The answer's time-out as long as a loaded CI host under the loopback guard's strace needs (seconds, at worst).
pogo launch "$deploy/emulator.yaml" --set foxglove-bridge.args+=--set --set foxglove-bridge.args+=control.enabled=true \
  --set foxglove-bridge.args+=--set --set foxglove-bridge.args+=control.answer_timeout_s=15 >"$work/graph.log" 2>&1 &
pids+=($!)
wait_for "live view on port $port" 30 grep -q "foxglove-bridge.*serving the graph's" "$work/graph.log"
grep -q "foxglove-bridge.*control.enabled: goals and emergency stops from the view go to the controller" "$work/graph.log" ||
  fail "the bridge with control.enabled did not say that the view commands the vehicles"
wait_for "the vehicle's states" 30 pogo topic echo pogo/state -n 1 --duration 5 >/dev/null 2>&1

# 1. The shipped file: control off.
start pogo-foxglove-bridge --set server.port=$((port + 1))
wait_for "the read-only bridge" 15 logged pogo-foxglove-bridge "serving the graph's"
node "$publish" "ws://127.0.0.1:$((port + 1))" 2 '{"vehicle_id": 1, "mode": "GOAL_EMERGENCY_STOP"}' >"$work/off.json" ||
  fail "could not publish to the read-only bridge"
python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); sys.exit(0 if c["capabilities"] == [] else 1)' "$work/off.json" ||
  fail "the shipped bridge offers capabilities: $(cat "$work/off.json")"
statuses "$work/off.json" | grep -q "control.enabled is off" || fail "the read-only bridge did not say why: $(cat "$work/off.json")"
grep -q "foxglove client" "$work/graph.log" && fail "a goal from the read-only bridge reached the controller"
echo "control off (the shipped file): no capability offered, the e-stop refused: $(statuses "$work/off.json" | head -1 | cut -f2)"

# 2. control.enabled: the path of pogo goal.
node "$publish" "ws://127.0.0.1:$port" 15 'not a goal' \
  '{"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": {"x": 0, "y": 0, "z": 0.3}}' \
  '{"vehicle_id": 1, "mode": "GOAL_HOVER", "position_m": [0, 0, 9]}' \
  '{"vehicle_id": 1, "mode": "GOAL_EMERGENCY_STOP"}' >"$work/on.json" || fail "could not publish to the bridge"
statuses "$work/on.json" >"$work/on.tsv"
cat "$work/on.tsv"
python3 - "$work/on.json" <<'PY' || fail "the view's goals were not answered as pogo goal's are: $(cat "$work/on.tsv")"
import json, sys
c = json.load(open(sys.argv[1]))
s = [(x["level"], x["message"]) for x in c["statuses"]]
# The take-off is the controller's to accept or refuse (a loaded host can starve the battery reading it needs): its
# answer must come back, whichever it is. Answers come in the order the controller gives them.
expected = [({2}, ("goal refused by the bridge: a goal is a JSON object",)),
            ({0, 2}, ("goal hover for vehicle 1 accepted by pogo-controller", "goal hover for vehicle 1 refused by pogo-controller: take-off",
                      "goal hover for vehicle 1 not taken yet by pogo-controller")),
            ({2}, ("goal hover for vehicle 1 refused by pogo-controller: goal z 9 m is above limits.goal_max_m",)),
            ({0}, ("goal estop for vehicle 1 accepted by pogo-controller",))]
left = list(s)
for levels, starts in expected:
    match = next((x for x in left if x[0] in levels and x[1].startswith(starts)), None)
    if match is None:
        print("no status for %s" % (starts,), file=sys.stderr)
        sys.exit(1)
    left.remove(match)
ok = c["capabilities"] == ["clientPublish"] and c["supportedEncodings"] == ["json"] and not left
sys.exit(0 if ok else 1)
PY
pogo topic echo pogo/goal -n 1 --duration 5 >"$work/goal.json" || fail "no goal in force after the view's e-stop"
python3 -c 'import json,sys; g=json.load(open(sys.argv[1])); sys.exit(0 if g["mode"] == "GOAL_EMERGENCY_STOP" and g["requester"].startswith("foxglove client ") else 1)' \
  "$work/goal.json" || fail "the goal in force is not the view's e-stop: $(cat "$work/goal.json")"
echo "control on: the goal in force $(python3 -c 'import json,sys; g=json.load(open(sys.argv[1])); print(g["mode"], "from", g["requester"])' "$work/goal.json")"
kill -INT "${pids[0]}"
wait "${pids[0]}" 2>/dev/null || true

# 3. A secured graph: the bridge's own identity is read-only.
sec="$work/security"
pogo security init "$sec" >"$work/init.log" 2>&1 || fail "pogo security init: $(tail -5 "$work/init.log")"
common=(--domain "$POGO_DOMAIN" --secure "$sec")
start pogo-controller --config "$deploy/controller.yaml"
wait_for "the secured controller" 20 logged pogo-controller "started"
"$bin/pogo-foxglove-bridge" "${common[@]}" --identity pogo-foxglove-bridge --set server.port=$((port + 2)) --set control.enabled=true \
  >"$work/readonly.log" 2>&1 &
pids+=($!)
wait_for "the read-only identity's bridge" 20 grep -q "serving the graph's" "$work/readonly.log"
grep -q "control.enabled, but the graph refuses this bridge's goals" "$work/readonly.log" ||
  fail "the read-only identity was let write goals: $(grep -v '^\s*$' "$work/readonly.log" | tail -5)"
node "$publish" "ws://127.0.0.1:$((port + 2))" 2 '{"vehicle_id": 1, "mode": "GOAL_EMERGENCY_STOP"}' >"$work/readonly.json" ||
  fail "could not publish to the read-only identity's bridge"
statuses "$work/readonly.json" | grep -q "control.enabled is off" || fail "the read-only identity's bridge took a goal: $(cat "$work/readonly.json")"
echo "secured, as pogo-foxglove-bridge: $(grep -o "control.enabled, but the graph refuses this bridge's goals.\{0,80\}" "$work/readonly.log" | head -1)"
start pogo-foxglove-bridge --set server.port=$((port + 3)) --set control.enabled=true --set control.answer_timeout_s=15
wait_for "the control identity's bridge" 20 logged pogo-foxglove-bridge "serving the graph's"
sleep 3  # every participant authenticates every other before the goal's writer is matched
node "$publish" "ws://127.0.0.1:$((port + 3))" 15 '{"vehicle_id": 1, "mode": "GOAL_LAND"}' >"$work/control.json" ||
  fail "could not publish to the control identity's bridge"
statuses "$work/control.json" | grep -q "by pogo-controller" || fail "the secured controller did not answer the view: $(cat "$work/control.json")"
echo "secured, as pogo-foxglove-control: $(statuses "$work/control.json" | head -1 | cut -f2)"
