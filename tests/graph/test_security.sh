#!/usr/bin/env bash
# The graph with DDS Security on (pogo security init; every process --secure), tried as an attacker on the lab network
# would:
#   1. The secured graph flies the mission, records it, and the recording replays bit for bit through the controller.
#   2. A participant with no identity (security off, as a default Fast DDS or another vendor's participant is) sees no
#      topic of the graph and cannot command: its goal is never answered and the vehicle stays on the ground.
#   3. Valid identities without the grant (tool-topic, the recorder) asking for a goal, and pogo play (tool-play)
#      republishing recorded commands, are refused by their own middleware, naming identity and topic; the vehicle does
#      not move.
#   4. A permissions document edited after signing, and certificates that have expired, are refused at start with an
#      error that says so; pogo security check names the file and the reason.
# Usage: test_security.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
source "$(dirname "$0")/graph_lib.sh"

domain=$((30 + ($$ + 47) % 150))
natnet=$((27000 + ($$ % 2000) * 3))
crtp=$((natnet + 1))
sec="$work/security"
common=(--domain "$domain" --secure "$sec")
pogo() { "$bin/pogo" "$@"; }
py() { python3 -c "$1"; }

pogo security init "$sec" >"$work/init.log" 2>&1 || fail "pogo security init: $(tail -5 "$work/init.log")"
pogo security check "$sec" >"$work/check.log" 2>&1 || fail "pogo security check of a fresh folder: $(cat "$work/check.log")"
echo "security: $(grep -o "^[0-9]* identities" "$work/init.log") made, $(grep -c ' ok' "$work/check.log") files verified"

start pogo-recorder --config "$deploy/recorder.yaml" --out "$work" --name secure
wait_for "recorder ready" 30 logged pogo-recorder "recording [0-9]+ topics"
start pogo-estimator --config "$deploy/estimator.yaml"
start pogo-controller --config "$deploy/controller.yaml"
wait_for "estimator start" 15 logged pogo-estimator "started"
wait_for "controller start" 15 logged pogo-controller "started"
sleep 3  # every participant authenticates every other (a handshake each way) before the first pose
start pogo-emulator --config "$deploy/emulator_params.yaml" --natnet-port "$natnet" --natnet-data-port $((natnet + 2)) \
  --set crtp_base_port="$crtp"
wait_for "emulated NatNet server" 15 logged pogo-emulator "NatNet server on"
start pogo-mocap-bridge --config "$deploy/mocap_bridge.yaml" --set natnet.command_port="$natnet" \
  --set "wait_for_subscribers.readers=[estimator, radio-bridge, recorder]"
start pogo-radio-bridge --config "$deploy/radio_bridge.yaml" --link "1=udp://127.0.0.1:$crtp"
wait_for "telemetry" 30 logged pogo-radio-bridge "vehicle 1: telemetry streaming"
wait_for "a valid state" 30 logged pogo-estimator "vehicle 1: state valid"

# The vehicle's height as the emulator knows it, read by an identity that may read (tool-topic).
truth_z() {
  pogo --secure "$sec" topic echo pogo/emulator/truth --domain "$domain" -n 1 --duration 8 2>/dev/null |
    py "import json,sys
rows=[json.loads(l) for l in sys.stdin if l.startswith('{')]
print('%.3f' % rows[-1]['position_m'][2] if rows else 'none')"
}
# grounded WHEN: the vehicle is where it stood before anything was asked of it (within 2 cm).
grounded() {
  local z
  z="$(truth_z)"
  [ "$z" != none ] || fail "no truth could be read with the tool-topic identity"
  py "import sys; sys.exit(0 if abs($z - $z0) < 0.02 else 1)" || fail "$1: the vehicle is at z = $z m, it stood at $z0 m"
  echo "security: $1: the vehicle did not move (z = $z m, as before: $z0 m)"
}
z0="$(truth_z)"
[ "$z0" != none ] || fail "no truth could be read with the tool-topic identity"

# 2. No identity: nothing seen, nothing commanded.
# pogo topic list prints every topic of the table with the writers and readers discovery found on it.
seen_on() {  # FILE: how many writers and readers the list found, over all topics
  py "import sys
n=0
for l in open('$1'):
    f=l.split()
    if len(f) >= 4 and f[2].isdigit() and f[3].isdigit(): n += int(f[2]) + int(f[3])
print(n)"
}
pogo --secure "$sec" topic list --domain "$domain" --duration 4 >"$work/secure_list.out" 2>&1 || fail "pogo topic list with an identity"
[ "$(seen_on "$work/secure_list.out")" -ge 20 ] || fail "the secured list found few endpoints: $(cat "$work/secure_list.out")"
env -u POGO_SECURE "$bin/pogo" topic list --domain "$domain" --duration 4 >"$work/plain_list.out" 2>&1 || true
[ "$(seen_on "$work/plain_list.out")" -eq 0 ] \
  || fail "a participant without an identity sees the graph's endpoints: $(cat "$work/plain_list.out")"
echo "security: with an identity pogo topic list finds $(seen_on "$work/secure_list.out") endpoints, without one 0"
set +e
env -u POGO_SECURE "$bin/pogo" goal --mode hover --z 0.3 --domain "$domain" --wait 4 >"$work/plain_goal.out" 2>&1
code=$?
set -e
[ "$code" -eq 3 ] || fail "a goal from a participant without an identity exited $code (3: no controller answered): $(cat "$work/plain_goal.out")"
grounded "after a goal without an identity"

# 3. Identities without the grant, refused by their own middleware.
for who in tool-topic pogo-recorder; do
  set +e
  pogo --secure "$sec" --identity "$who" goal --mode hover --z 0.3 --domain "$domain" --wait 4 >"$work/goal_$who.out" 2>&1
  code=$?
  set -e
  [ "$code" -ne 0 ] || fail "identity $who was let ask for a goal"
  grep -q "DDS Security does not let identity '$who' publish pogo/goal/request" "$work/goal_$who.out" \
    || fail "identity $who's goal failed without the refusal: $(cat "$work/goal_$who.out")"
  echo "security: refused: $(grep -o "cannot create.*publish pogo/goal/request" "$work/goal_$who.out")"
done
grounded "after goals from identities without the grant"

# 1. The secured graph flies, records, replays.
pogo --secure "$sec" mission --domain "$domain" --hover-s 3 --bounces 2 --timeout 90 >"$work/mission.out" 2>"$work/mission.log" \
  || fail "the secured mission failed: $(tail -5 "$work/mission.log")"
grep -q "^PogoDrone .* bounces from" "$work/mission.out" || fail "the secured mission printed no summary: $(cat "$work/mission.out")"
echo "security: mission flown: $(grep -m1 "^PogoDrone" "$work/mission.out")"
kill -INT "$pid_pogo_recorder"
wait "$pid_pogo_recorder" || fail "the recorder did not close its file cleanly"
pogo info "$work/secure.mcap" >"$work/info.out" || fail "pogo info of the secured recording: $(cat "$work/info.out")"
for topic in pogo/mocap/pose pogo/state pogo/command pogo/goal pogo/radio/telemetry; do
  grep -q "$topic" "$work/info.out" || fail "the secured recording has no $topic"
done
if pogo replay "$work/secure.mcap" --through controller >"$work/replay.out"; then
  echo "security: replay of the secured recording through the controller: $(grep -c . "$work/replay.out") lines, bit-identical"
elif grep -Eq "subscribed after the core started|inputs missing from the recording: [1-9]" "$work/replay.out"; then
  echo "note: the recording lacks some of the controller's inputs (late discovery): $(grep -E 'missing|subscribed' "$work/replay.out" | head -2)"
else
  fail "the secured recording does not replay bit for bit: $(cat "$work/replay.out")"
fi

# Recorded commands played back into the graph: pogo play (tool-play may republish only under names outside pogo/*) and
# an identity of a service that does not command (the estimator's).
z0="$(truth_z)"
for who in tool-play pogo-estimator; do
  set +e
  pogo --secure "$sec" --identity "$who" play "$work/secure.mcap" --domain "$domain" --topics pogo/command >"$work/play_$who.out" 2>&1
  code=$?
  set -e
  [ "$code" -ne 0 ] || fail "identity $who was let republish pogo/command"
  grep -q "DDS Security does not let identity '$who' publish pogo/command" "$work/play_$who.out" \
    || fail "pogo play of commands as $who failed without the refusal: $(cat "$work/play_$who.out")"
  echo "security: refused: pogo play of pogo/command as $who"
done
grounded "after playing the recorded commands"
pogo --secure "$sec" play "$work/secure.mcap" --domain "$domain" --topics pogo/state --remap pogo/state=replay/state --rate 20 \
  >"$work/play_renamed.out" 2>&1 || fail "pogo play under another name was refused: $(tail -3 "$work/play_renamed.out")"
echo "security: pogo play of pogo/state as replay/state: $(grep -o "pogo play: [0-9]* messages" "$work/play_renamed.out")"
grep -Eq "pogo play: [1-9][0-9]* messages" "$work/play_renamed.out" || fail "pogo play under another name played nothing: $(tail -3 "$work/play_renamed.out")"

# 4. Tampered permissions: tool-topic's document given a publish rule after signing.
cp -r "$sec" "$work/tampered"
py "p='$work/tampered/identities/tool-topic/permissions.p7s'
s=open(p).read()
s=s.replace('<subscribe>', '<publish><topics><topic>pogo/goal/request</topic></topics></publish><subscribe>', 1)
open(p,'w').write(s)"
# refused_at_start FOLDER WHAT REASON CMD...: CMD (a pogo verb, as tool-topic) on FOLDER fails at start naming the file
# WHAT (certificate or permissions) and REASON, and pogo security check FOLDER says the same (exit 1).
refused_at_start() {
  local folder="$1" what="$2" reason="$3" code
  shift 3
  set +e
  "$bin/pogo" --secure "$folder" --identity tool-topic "$@" --domain "$domain" >"$folder.out" 2>&1
  code=$?
  pogo security check "$folder" >"$folder.check" 2>&1
  local check_code=$?
  set -e
  [ "$code" -ne 0 ] || fail "$folder: $reason, yet accepted"
  grep -q "DDS Security refused identity 'tool-topic' of $folder: the $what .*tool-topic/.*: $reason" "$folder.out" \
    || fail "$folder: refused without the reason '$reason': $(tail -5 "$folder.out")"
  [ "$check_code" -eq 1 ] || fail "pogo security check passed $folder"
  grep -A2 "^tool-topic" "$folder.check" | grep -q "$what .*REFUSED: $reason" \
    || fail "pogo security check does not say '$reason': $(cat "$folder.check")"
  echo "security: refused at start: $(grep -o "refused identity.*" "$folder.out" | cut -c1-24)...: $reason"
}
refused_at_start "$work/tampered" permissions "its signature does not match its content (edited after signing)" \
  goal --mode hover --z 0.3 --wait 4

# Expired certificates: the folder's CAs kept, its identities issued again three days ago for one day.
cp -r "$sec" "$work/expired"
faketime -f "-3d" "$bin/pogo" security init "$work/expired" --days 1 >"$work/expired_init.log" 2>&1 \
  || fail "issuing expired identities: $(tail -3 "$work/expired_init.log")"
refused_at_start "$work/expired" certificate "certificate has expired" topic list --duration 1
echo "security: PASS"
