#!/usr/bin/env bash
# The graph over three hosts (deploy/three_hosts.yaml: mocap, control, radio), each a network namespace joined to one
# bridge, inside a user, network and PID namespace of the test's own: no route to anything outside (every address,
# 10.77.0.0/24, is the test's, and nothing can leave), and when the test ends the kernel ends every process it started
# (a graph left running would load the machine under the next tests), which pkill and pgrep here cannot reach past. Each host starts its part with `pogo launch FILE --host NAME`;
# the participants discover each other through the discovery servers (SERVER on control, BACKUP on mocap) over UDP
# unicast; the clocks are measured by exchange (each host its own POGO_CLOCK_HOST, as separate machines would be).
#   1. The mission flies; the clock offsets across hosts are measured within their round trips.
#   2. The SERVER is killed mid-flight: the flight goes on, and a new process on the radio host still joins (through
#      the BACKUP) and receives states.
#   3. The control host's link is down for 2 s mid-hover: the safety rules act (the radio bridge's stale descent, the
#      controller's safe level and stop) and the graph recovers: a new mission flies once the link is back.
#   4. The recording (on the control host) is readable and replays bit for bit through the controller.
#   5. 10 ms each way and 2 % loss on the control host's link (tests/multihost/wire.py, a user-space netem: this
#      machine's kernel has none): the frame loss and what the mission made of it are printed; once the link is clean
#      again a mission flies.
#   6. The hosts secured with DDS Security (discovering as peers): the mission flies; without an identity nothing is seen.
# Usage: test_multihost.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
if [ -z "${POGO_NETNS_TEST:-}" ]; then
  exec env POGO_NETNS_TEST=1 unshare --user --map-root-user --net --pid --fork --mount-proc bash "$0" "$@"
fi
bin="$(cd "$1" && pwd)"
deploy="$(cd "$2" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
source "$here/netns_hosts.sh"
launches=()
cleanup() {
  for p in "${launches[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for _ in $(seq 50); do pgrep -f "pogo launch" >/dev/null || break; sleep 0.1; done
  pkill -KILL -f "pogo" 2>/dev/null || true  # only this PID namespace's
  stop_hosts
  [ -n "${POGO_KEEP_LOGS:-}" ] && cp -r "$work" "$POGO_KEEP_LOGS"
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.log; do echo "--- $f" >&2; tail -20 "$f" >&2; done; exit 1; }
py() { python3 -c "$1"; }

domain=$((10 + $$ % 100))
declare -A address=([mocap]=10.77.0.1 [control]=10.77.0.2 [radio]=10.77.0.3)
add_host mocap "${address[mocap]}"
add_wired_host control "${address[control]}" "$work/wire-control"  # delay and loss set in part 5
add_host radio "${address[radio]}"
cat >"$work/hosts.yaml" <<YAML
include: $deploy/three_hosts.yaml
hosts:
  mocap: {address: ${address[mocap]}}
  control: {address: ${address[control]}}
  radio: {address: ${address[radio]}}
YAML
# on_host NAME CMD...: CMD on host NAME with that host's state folder, clock identity and DDS profiles.
on_host() {
  local h="$1"; shift
  on "$h" env POGO_STATE_DIR="$work/state-$h" POGO_CLOCK_HOST="$h" POGO_DDS_PROFILES="${profile[$h]:-}" "$@"
}
declare -A profile
# launch_hosts FILE RUN [POGO ARGS...]: every host's part of FILE on $domain, `pogo ARGS launch FILE --host NAME`, its
# log in $work/NAME.log (NAME-RUN.log but for the first run, "flight"), its recording $work/runs/RUN.mcap; the tools'
# profiles in profile[NAME].
launch_hosts() {
  local file="$1" run="$2" h log
  shift 2
  for h in mocap control radio; do
    profile[$h]="$(on_host "$h" "$bin/pogo" launch "$file" --host "$h" --domain "$domain" --write-profile)"
  done
  for h in mocap control radio; do
    log="$work/$h$([ "$run" = flight ] || echo "-$run").log"
    # exec: the pid is the launcher's, which a SIGINT stops with its whole graph.
    (exec nsenter --net=/proc/${host_pid[$h]}/ns/net env POGO_STATE_DIR="$work/state-$h" POGO_CLOCK_HOST="$h" \
       POGO_DDS_PROFILES="${profile[$h]}" POGO_RUNS_DIR="$work/runs" POGO_RUN_NAME="$run" \
       "$bin/pogo" "$@" launch "$file" --host "$h" --domain "$domain" --color never >"$log" 2>&1) &
    launches+=($!)
  done
}
launch_hosts "$work/hosts.yaml" flight
wait_log() {  # wait_log WHAT SECONDS HOST REGEX
  local end=$(( $(date +%s) + $2 ))
  until grep -Eq "$4" "$work/$3.log"; do [ "$(date +%s)" -lt "$end" ] || fail "no $1 within $2 s"; sleep 0.2; done
}
wait_log "pose stream" 40 mocap "pogo/mocap/pose: [0-9]+ subscribers matched; streaming"
wait_log "telemetry" 20 radio "vehicle 1: telemetry streaming"
mission() { on_host control "$bin/pogo" mission --domain "$domain" "$@"; }
state_rate() {  # state_rate SECONDS: the rate of pogo/state seen on the control host, its 1 s windows after the first
  on_host control "$bin/pogo" topic hz pogo/state --domain "$domain" --duration "$1" 2>&1 | grep -Eo "[0-9]+\.[0-9]+ Hz" \
    | tail -n +2 | awk '{ s += $1; n++ } END { if (n) printf "%.1f Hz\n", s / n }'
}
latency_of() { grep -Eo "p50 [0-9]+ us, p99 [0-9]+ us" "$1"; }

# 1. The mission across hosts; the offsets measured.
state_rate 5 >"$work/rate_clean.txt" &
rate=$!
mission --hover-s 3 --bounces 3 --timeout 60 >"$work/mission1.out" 2>"$work/mission1.log" || fail "the mission across hosts failed"
wait "$rate"
on_host control "$bin/pogo" topic echo pogo/clock/offset --domain "$domain" --duration 3 >"$work/offsets.json" 2>&1 || true
py "import json
rows=[json.loads(l) for l in open('$work/offsets.json') if l.startswith('{')]
cross=[r for r in rows if not r['same_host']]
assert len({(r['service'], r['peer']) for r in cross}) >= 12, rows[:3]
worst=max(cross, key=lambda r: abs(r['offset_ns']))
assert all(abs(r['offset_ns']) <= r['round_trip_ns'] / 2 + 1000 for r in cross), worst
print('hosts: offsets across hosts within their round trips: worst %+.3f ms (round trip %.3f ms), %d pairs' %
      (worst['offset_ns'] / 1e6, worst['round_trip_ns'] / 1e6, len({(r['service'], r['peer']) for r in cross})))" \
  || fail "the clock offsets across hosts are not what the hosts' shared clock says: $(head -c 400 "$work/offsets.json")"
echo "hosts: mission across three hosts: $(latency_of "$work/mission1.out"), pogo/state at $(cat "$work/rate_clean.txt") on the control host"

# 2. The SERVER killed mid-flight; a new process joins through the BACKUP.
mission --hover-s 6 --bounces 2 --timeout 60 >"$work/mission2.out" 2>"$work/mission2.log" &
flight=$!
wait_log "take-off" 20 mission2 "mission: take-off"
sleep 1
on control pkill -KILL -f "fast-discovery-server -x .*three-hosts-control" || fail "no discovery server to kill on the control host"
on_host radio timeout 10 "$bin/pogo" topic echo pogo/state --domain "$domain" --count 3 >"$work/joined.json" 2>&1 \
  || fail "a process started while the SERVER was down did not join: $(tail -3 "$work/joined.json")"
wait "$flight" || fail "the flight did not go on without the SERVER: $(tail -3 "$work/mission2.log")"
echo "hosts: SERVER killed mid-flight: the flight went on, a new process joined through the BACKUP"
end=$(( $(date +%s) + 20 ))
until [ "$(grep -c "discovery-server-0 started" "$work/control.log")" -ge 2 ]; do
  [ "$(date +%s)" -lt "$end" ] || fail "the launcher did not restart the SERVER"
  sleep 0.2
done

# 3. The control host cut off for 2 s mid-hover: the safety rules act, the graph recovers.
mission --hover-s 8 --bounces 1 --timeout 60 >"$work/mission3.out" 2>"$work/mission3.log" &
flight=$!
wait_log "take-off" 20 mission3 "mission: take-off"
sleep 2
link control down
sleep 2
link control up
wait "$flight" && fail "the mission did not notice 2 s without the control host"
wait_log "the radio bridge's stale descent" 10 radio "no fresh command for command_timeout_s .* while flying: descending"
wait_log "the controller's safe level" 10 control "vehicle 1: safe-level"
sleep 3
mission --hover-s 2 --bounces 1 --timeout 60 >"$work/mission4.out" 2>"$work/mission4.log" \
  || fail "the graph did not recover after the link came back: $(tail -3 "$work/mission4.log")"
echo "hosts: control host cut off 2 s: stale descent and safe level, then a new mission flew"

# 4. The recording: readable, and replayed bit for bit through the controller.
on control pkill -INT -f "pogo-recorder" || fail "no recorder on the control host"
for _ in $(seq 50); do on control pgrep -f pogo-recorder >/dev/null || break; sleep 0.2; done
"$bin/pogo" info "$work/runs/flight.mcap" >"$work/info.out" || fail "the recording is not readable: $(tail -3 "$work/info.out")"
grep -q "pogo/clock/offset" "$work/info.out" || fail "the recording has no clock offsets"
"$bin/pogo" replay "$work/runs/flight.mcap" --through controller >"$work/replay.out" 2>&1 \
  || fail "the recording across hosts did not replay bit for bit: $(tail -5 "$work/replay.out")"
echo "hosts: recording readable ($(grep -c . "$work/info.out") lines of pogo info); replay through the controller bit-identical, $(grep -Eo "outputs compared: [0-9]+" "$work/replay.out")"

# 5. Delay and loss on the control host's link, both ways (wire.py: this kernel has no tc netem). What the mission
#    makes of it is reported, not required: a status heartbeat lost on a reliable topic is repaired at the writer's next
#    heartbeat (up to 3 s), and the flying tools take 2.5 s without a service's status as a dead graph. Required: the
#    frames are measured, and the graph flies again once the link is clean.
echo "10 2" >"$work/wire-control"
sleep 1
state_rate 5 >"$work/rate_netem.txt" &
rate=$!
if mission --hover-s 3 --bounces 3 --timeout 60 >"$work/mission5.out" 2>"$work/mission5.log"; then
  lossy_flight="the mission flew: $(latency_of "$work/mission5.out")"
else
  lossy_flight="the mission ended: $(tail -1 "$work/mission5.log")"
fi
wait "$rate"
[ -s "$work/rate_netem.txt" ] || fail "no pogo/state measured over the lossy link"
echo "0 0" >"$work/wire-control"
sleep 4
mission --hover-s 2 --bounces 1 --timeout 60 >"$work/mission6.out" 2>"$work/mission6.log" \
  || fail "the graph did not fly again once the link was clean: $(tail -3 "$work/mission6.log")"
py "clean=float('$(cat "$work/rate_clean.txt")'.split()[0]); lossy=float('$(cat "$work/rate_netem.txt")'.split()[0])
print('hosts: link delayed 10 ms each way, 2 %% loss on the control host: pogo/state %.1f -> %.1f Hz (%.1f %% of the frames lost); clean latency %s; %s' %
      (clean, lossy, 100 * max(0.0, 1 - lossy / clean), '$(latency_of "$work/mission1.out")', '''$lossy_flight'''))"
echo "hosts: the link clean again: the mission flew ($(latency_of "$work/mission6.out"))"

# 6. The same hosts secured with DDS Security, discovering as peers (discovery: {peers: true}: Fast DDS 2.9's discovery
#    servers cannot be secured): every host relaunched with --secure; the mission flies across them; a participant on
#    the radio host without an identity finds none of the graph's endpoints, one with an identity finds them.
for p in "${launches[@]}"; do kill -INT "$p" 2>/dev/null || true; done
for p in "${launches[@]}"; do wait "$p" 2>/dev/null || true; done
launches=()
"$bin/pogo" security init "$work/security" >"$work/security_init.log" || fail "pogo security init: $(tail -3 "$work/security_init.log")"
cat >"$work/secure_hosts.yaml" <<YAML
include: $work/hosts.yaml
discovery: {peers: true}
YAML
domain=$((domain + 1))
launch_hosts "$work/secure_hosts.yaml" secure --secure "$work/security"
wait_log "secured pose stream" 60 mocap-secure "pogo/mocap/pose: [0-9]+ subscribers matched; streaming"
wait_log "secured telemetry" 30 radio-secure "vehicle 1: telemetry streaming"
on_host control "$bin/pogo" --secure "$work/security" mission --domain "$domain" --hover-s 2 --bounces 2 --timeout 60 \
  >"$work/mission_secure.out" 2>"$work/mission_secure.log" || fail "the secured mission across hosts failed: $(tail -3 "$work/mission_secure.log")"
endpoints() {  # endpoints [POGO ARGS...]: how many writers and readers pogo topic list finds from the radio host
  on_host radio "$bin/pogo" "$@" topic list --domain "$domain" --duration 4 2>/dev/null |
    awk '$3 ~ /^[0-9]+$/ && $4 ~ /^[0-9]+$/ { n += $3 + $4 } END { print n + 0 }'
}
with_identity=$(endpoints --secure "$work/security")
without=$(endpoints)
[ "$with_identity" -ge 20 ] || fail "with an identity the radio host finds only $with_identity endpoints of the secured graph"
[ "$without" -eq 0 ] || fail "without an identity the radio host finds $without endpoints of the secured graph"
echo "hosts: secured (DDS Security, peers discovery): the mission flew ($(latency_of "$work/mission_secure.out")); from the radio host $with_identity endpoints with an identity, $without without"
