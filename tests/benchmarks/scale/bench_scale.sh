#!/usr/bin/env bash
# The benchmark of scale (issue 14): for each fleet size N, an emulated fleet on a 0.6 m grid (pogo fleet generate),
# its graph under pogo launch without the recorder, and `pogo mission --vehicles all` flying every vehicle (hover,
# bounces, landing) at once. While every vehicle hovers and bounces it samples each process's CPU time, and the radio
# bridge's hop trace gives the latency per hop, end to end and for the last command of each frame; then one table row
# per size, the fleet's rates and losses, and a figure of cost and latency against N.
#
#   tests/benchmarks/latency/in_loopback_netns.sh tests/benchmarks/scale/bench_scale.sh build/bin deploy
#       [--vehicles 1,10,50,100] [--hover-s 8] [--bounces 5] [--emulators 1] [--churn] [--live-clients K --reader DIR] [--out DIR]
#   (deploy/pogo bench-scale runs it so)
#   --emulators K: each fleet split over K emulators, each with its mocap bridge (radio.emulators of the description).
#   --churn: while the fleet flies, 8 tools (pogo topic echo) join and leave together, 3 rounds: nothing may starve.
#   --live-clients K: K Foxglove clients (tests/interop/foxglove_load.mjs, from --reader DIR) subscribed to every channel
#       of the live view from before the mission to its end; each one's counts in n<N>/clients.jsonl, the bridge's
#       latency per client in n<N>/graph.log (deploy/pogo bench-live compares a run with them and one without).
set -euo pipefail
bin="$(cd "$1" && pwd)"
deploy="$(cd "$2" && pwd)"
shift 2
sizes="1,10,50,100"
hover_s=8
bounces=5
churn=0
emulators=1
live_clients=0
reader=""
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --vehicles) sizes="$2"; shift 2 ;;
    --hover-s) hover_s="$2"; shift 2 ;;
    --bounces) bounces="$2"; shift 2 ;;
    --churn) churn=1; shift ;;
    --emulators) emulators="$2"; shift 2 ;;
    --live-clients) live_clients="$2"; shift 2 ;;
    --reader) reader="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "bench_scale: unknown option $1" >&2; exit 2 ;;
  esac
done
[ "$live_clients" = 0 ] || [ -f "$reader/foxglove_load.mjs" ] || { echo "bench_scale: --live-clients needs --reader DIR with foxglove_load.mjs" >&2; exit 2; }
[ -n "$out" ] || out="$(mktemp -d /tmp/pogo-scale-XXXXXX)"
mkdir -p "$out"
: >"$out/results.jsonl"
launch_pid=""
cleanup() { [ -z "$launch_pid" ] || { kill -INT "$launch_pid" 2>/dev/null || true; wait "$launch_pid" 2>/dev/null || true; }; }
trap cleanup EXIT
fail() { echo "bench_scale: FAIL: $*" >&2; exit 1; }
now_ns() { date +%s%N; }

# "NAME UTIME STIME" (clock ticks) of every process of the graph and of the flying tool, at one moment.
cpu_snapshot() {
  local pid
  for pid in $(pgrep -P "$launch_pid") "$@"; do
    [ -r "/proc/$pid/stat" ] || continue
    # comm may hold spaces in general; ours do not. Fields 14 and 15: utime, stime.
    awk '{print $2, $14, $15}' "/proc/$pid/stat" 2>/dev/null | tr -d '()' || true
  done
}

index=0
IFS=',' read -r -a list <<<"$sizes"
for n in "${list[@]}"; do
  dir="$out/n$n"
  mkdir -p "$dir"
  domain=$((40 + index))
  index=$((index + 1))
  cat >"$dir/fleet.yaml" <<FLEET
fleet: scale-$n
vehicles: {count: $n, first_id: 1, rigid_body_name: "cf{id}"}
layout: {columns: 10, spacing_m: 0.6, origin_m: [0.0, 0.0, 0.1], stand_offset_m: [0.0, -0.3]}
arena: {margin_m: 0.5, max_height_m: 2.5}
radio: {link: emulated, address_base: E7E7E7E701, channel: 80, rate: 2M, first_device: 0, vehicles_per_radio: 1, emulators: $emulators}
mocap: {server_address: 127.0.0.1}
FLEET
  "$bin/pogo" fleet generate "$dir/fleet.yaml" --out "$dir/launch.yaml" >/dev/null
  echo "bench_scale: $n vehicles (domain $domain; logs in $dir)" >&2
  "$bin/pogo" launch "$dir/launch.yaml" --skip recorder --domain "$domain" --color never \
    --set "radio-bridge.args+=--hop-trace=$dir/hop_trace.csv" >"$dir/graph.log" 2>&1 &
  launch_pid=$!
  sleep 3
  clients=()
  if [ "$live_clients" -gt 0 ]; then
    for _ in $(seq 1 100); do grep -q "foxglove-bridge.*serving the graph's" "$dir/graph.log" && break; sleep 0.2; done
    : >"$dir/clients.jsonl"
    for k in $(seq 1 "$live_clients"); do
      node "$reader/foxglove_load.mjs" "ws://127.0.0.1:$((8765 + 128 * domain))" >>"$dir/clients.jsonl" 2>"$dir/client_$k.err" &
      clients+=($!)
    done
  fi
  # Each line of the mission's log stamped when it came (the window is found from them).
  "$bin/pogo" mission --vehicles all --fleet "$dir/fleet.yaml" --domain "$domain" --hover-s "$hover_s" --bounces "$bounces" \
    --timeout 300 >"$dir/mission.out" \
    2> >(while IFS= read -r line; do echo "$(now_ns) $line"; done >"$dir/mission.err") &
  mission_pid=$!
  : >"$dir/cpu.log"
  while kill -0 "$mission_pid" 2>/dev/null; do
    t=$(now_ns)
    cpu_snapshot "$mission_pid" | sed "s/^/$t /" >>"$dir/cpu.log"
    sleep 0.5
  done &
  sampler=$!
  if [ "$churn" = 1 ]; then
    # Once every vehicle hovers: 3 rounds of 8 tools joining and leaving together.
    for _ in $(seq 1 120); do [ "$(grep -c ': bounce ' "$dir/mission.err" 2>/dev/null || true)" -ge 1 ] && break; sleep 0.5; done
    for round in 1 2 3; do
      for k in $(seq 1 8); do "$bin/pogo" topic echo pogo/state --domain "$domain" --duration 1.5 >/dev/null 2>&1 & done
      wait $(jobs -p | grep -v -e "^$launch_pid\$" -e "^$mission_pid\$" -e "^$sampler\$") 2>/dev/null || true
      echo "bench_scale: churn round $round done" >&2
    done
  fi
  set +e
  wait "$mission_pid"
  mission_code=$?
  set -e
  wait "$sampler" 2>/dev/null || true
  if [ ${#clients[@]} -gt 0 ]; then
    kill -INT "${clients[@]}" 2>/dev/null || true
    wait "${clients[@]}" 2>/dev/null || true
    sleep 1  # the bridge logs each client's figures as it sees it leave
  fi
  kill -INT "$launch_pid" 2>/dev/null || true
  wait "$launch_pid" 2>/dev/null || true
  launch_pid=""
  flown=$(grep -o 'fleet: [0-9]* of' "$dir/mission.out" | awk '{print $2}')
  [ -n "$flown" ] || fail "$n vehicles: the mission printed no fleet line (exit $mission_code): $(tail -3 "$dir/mission.err")"
  # The window: every vehicle asked for its take-off and 6 s more (settled in hover), to the first landing.
  from=$(grep ': take-off to ' "$dir/mission.err" | awk '{print $1}' | sort -n | tail -1)
  to=$(grep -E ': land$' "$dir/mission.err" | awk '{print $1}' | sort -n | head -1)
  [ -n "$from" ] && [ -n "$to" ] || fail "$n vehicles: no take-off or landing in the mission's log"
  from=$((from + 6000000000))
  [ "$to" -gt $((from + 3000000000)) ] || fail "$n vehicles: less than 3 s between the settled hover and the first landing"
  # The CPU samples that bracket the window, and the window made exactly theirs.
  a=$(awk -v f="$from" '$1 >= f {print $1; exit}' "$dir/cpu.log")
  b=$(awk -v t="$to" '$1 <= t {x=$1} END {print x}' "$dir/cpu.log")
  awk -v t="$a" '$1 == t {print $2, $3, $4}' "$dir/cpu.log" >"$dir/cpu_start.txt"
  awk -v t="$b" '$1 == t {print $2, $3, $4}' "$dir/cpu.log" >"$dir/cpu_end.txt"
  "$bin/pogo_bench_scale" report --vehicles "$n" --trace "$dir/hop_trace.csv" --cpu-start "$dir/cpu_start.txt" \
    --cpu-end "$dir/cpu_end.txt" --from-ns "$a" --to-ns "$b" --tool pogo --flown "$flown" | tee -a "$out/results.jsonl" >"$dir/figures.json"
  echo "bench_scale: $n vehicles: $flown flew the mission (exit $mission_code)" >&2
done
echo "PogoDrone graph against the fleet size: emulated, one host ($(nproc) cores), recorder off, hover at 0.3 m on a 0.6 m grid," \
     "then $bounces bounces; over the window in which every vehicle hovers or bounces$([ "$churn" = 1 ] && echo ', 8 tools joining and leaving x 3')"
"$bin/pogo_bench_scale" table --results "$out/results.jsonl" --figure "$out/scale.png"
echo "figure: $out/scale.png; per-size logs and figures under $out"
