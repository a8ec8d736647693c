#!/usr/bin/env bash
# The emulated Crazyflie as Bitcraze's cflib and cfclient meet it, tried with cflib_client.py (a client written from
# cflib's documented behaviour, apart from this project's CRTP library) against pogo-emulator over udp://, each
# firmware generation the emulator offers:
#   protocol 7, a stock Crazyflie 2.1's TOCs: cflib's UDP scan finds it; the connect from scratch and from the TOC cache
#     (no item asked for); log blocks at 10 and 100 ms; params read, written, refused; the EEPROM's configuration block
#     read and written; disarming in flight on the platform port locks it; the setpoint watchdog's shut-off locks it
#   protocol 12: the same arming on the supervisor port; a vehicle that requires arming (either protocol) flies only
#     once armed
#   the CrazySim SITL's TOCs (no power manager): the connect and the log blocks without pm.*
#   and the client shown to fail: a vehicle losing a fifth of its requests hangs cflib's connect over UDP
# Usage: test_cflib.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
here="$(cd "$(dirname "$0")" && pwd)"
common=()
source "$here/../graph/graph_lib.sh"
domain=$((20 + $$ % 100))
natnet=$((26000 + ($$ % 1500) * 4))
crtp=$((natnet + 2))
client() { python3 "$here/cflib_client.py" "$crtp" "$@"; }

# emulator NAME [--set K=V ...]: a fresh emulator, its vehicle's CRTP on $crtp (and on 19850, where cflib's scan looks).
emulator() {
  local name="$1"; shift
  [ -n "${pid_emu:-}" ] && { kill -INT "$pid_emu" 2>/dev/null || true; wait "$pid_emu" 2>/dev/null || true; }
  "$bin/pogo-emulator" --config "$deploy/emulator_params.yaml" --domain "$domain" --natnet-port "$natnet" \
    --natnet-data-port $((natnet + 1)) --set crtp_base_port="$crtp" "$@" >"$work/emulator-$name.log" 2>&1 &
  pid_emu=$!
  pids+=("$pid_emu")
  wait_for "emulator $name" 20 grep -q "NatNet server on" "$work/emulator-$name.log"
}
reset() { "$bin/pogo" emulator reset --domain "$domain" --wait 10 >/dev/null || fail "the emulator did not reset its vehicle"; }
# run SCENARIO ARGS: the client's JSON line into $work/SCENARIO.json and on stdout; the test fails with it if the client did.
run() {
  local label="$1"; shift
  if ! client "$@" >"$work/$label.json"; then fail "cflib client, $label: $(cat "$work/$label.json")"; fi
  echo "$label: $(cat "$work/$label.json")"
}
field() { python3 -c "import json,sys; print(json.load(open('$work/$1.json'))$2)"; }

emulator protocol7 --set firmware.client_base_port=19850
run scan scan
[ "$(field scan "['found']")" = "['udp://127.0.0.1:19850']" ] || fail "the scan found $(field scan "['found']")"
run connect-scratch connect --cache "$work/cache"
run connect-cached connect --cache "$work/cache"
[ "$(field connect-scratch "['items_asked']")" -gt 500 ] || fail "the connect from scratch read $(field connect-scratch "['items_asked']") TOC items"
[ "$(field connect-cached "['items_asked']")" -eq 0 ] || fail "the connect from the cache asked for TOC items"
[ "$(field connect-scratch "['memories']")" = "[{'id': 0, 'type': 0, 'size': 8191}, {'id': 1, 'type': 18, 'size': 4096}, {'id': 2, 'type': 21, 'size': 4096}, {'id': 3, 'type': 25, 'size': 1342177280}]" ] \
  || fail "the memories are not a bare Crazyflie 2.1's: $(field connect-scratch "['memories']")"
[ "$(field connect-scratch "['persistent']")" -gt 90 ] || fail "$(field connect-scratch "['persistent']") persistent params"
run log log
run params params
run mem mem
run arm-7 arm
[ "$(field arm-7 "['path']")" = "platform port" ] || fail "protocol 7 armed on the $(field arm-7 "['path']")"
reset
run watchdog watchdog

emulator protocol12 --set firmware.protocol_version=12
run arm-12 arm
[ "$(field arm-12 "['path']")" = "supervisor port" ] || fail "protocol 12 armed on the $(field arm-12 "['path']")"
emulator protocol12-arming --set firmware.protocol_version=12 --set firmware.auto_arm=false
run arm-12-required arm
emulator protocol7-arming --set firmware.auto_arm=false
run arm-7-required arm
[ "$(field arm-7-required "['auto_armed']")" = "False" ] || fail "a vehicle that requires arming says it arms itself"

emulator sitl --set firmware.description_file=firmware/crazyflie_sitl.yaml
run connect-sitl connect
[ "$(field connect-sitl "['log_items']")" -eq 337 ] && [ "$(field connect-sitl "['param_items']")" -eq 205 ] \
  || fail "the SITL's TOCs are not its 337 variables and 205 params"
run log-sitl log

# The checker fails when the vehicle does not answer as cflib needs: a fifth of the requests lost (cflib over UDP never
# sends one again, and hangs; the radio bridge does, fault suite).
emulator lossy --set firmware.receive_loss=0.2
if client connect >"$work/connect-lossy.json"; then fail "the client connected to a vehicle losing a fifth of its requests"; fi
grep -q "would wait here for ever" "$work/connect-lossy.json" || fail "the lossy connect failed otherwise: $(cat "$work/connect-lossy.json")"
echo "connect-lossy (must fail): $(cat "$work/connect-lossy.json")"

echo "cflib: connect from scratch $(field connect-scratch "['fully_connected_s']") s ($(field connect-scratch "['requests']") requests), from the cache $(field connect-cached "['fully_connected_s']") s ($(field connect-cached "['requests']") requests)"
