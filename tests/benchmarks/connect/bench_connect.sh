#!/usr/bin/env bash
# How long the radio bridge takes to connect to its vehicles' log and param subsystems (telemetry_client.hpp): for each
# fleet size N, an emulated fleet (pogo fleet generate) serving a firmware's TOCs, its emulator and radio bridge alone
# under pogo launch; first with an empty TOC cache (every TOC item read), then again with the cache the first run
# wrote. Per size and run: each vehicle's connect (from its start to streaming, as the bridge logs it), median and
# slowest, the time until every vehicle streamed, and the requests a vehicle's connect takes.
#
#   tests/benchmarks/latency/in_loopback_netns.sh tests/benchmarks/connect/bench_connect.sh build/bin deploy
#       [--vehicles 1,15,50] [--firmware crazyflie21] [--loss 0.0] [--out DIR]      (deploy/pogo bench-connect)
# Over UDP to the emulator every request is answered at once; on a Crazyradio each is one radio exchange (a few per
# millisecond, shared by the vehicles on a dongle), which this machine cannot measure: the request counts say what the
# radio would carry.
set -euo pipefail
bin="$(cd "$1" && pwd)"
deploy="$(cd "$2" && pwd)"
shift 2
sizes="1,15,50"
firmware="crazyflie21"
loss="0.0"
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --vehicles) sizes="$2"; shift 2 ;;
    --firmware) firmware="$2"; shift 2 ;;
    --loss) loss="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "bench_connect: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -f "$deploy/firmware/$firmware.yaml" ] || { echo "bench_connect: no firmware description $deploy/firmware/$firmware.yaml" >&2; exit 2; }
[ -n "$out" ] || out="$(mktemp -d /tmp/pogo-connect-XXXXXX)"
mkdir -p "$out"
: >"$out/results.jsonl"
launch_pid=""
cleanup() { [ -z "$launch_pid" ] || { kill -INT "$launch_pid" 2>/dev/null || true; wait "$launch_pid" 2>/dev/null || true; }; }
trap cleanup EXIT
fail() { echo "bench_connect: FAIL: $*" >&2; exit 1; }

index=0
IFS=',' read -r -a list <<<"$sizes"
for n in "${list[@]}"; do
  dir="$out/n$n"
  mkdir -p "$dir"
  cat >"$dir/fleet.yaml" <<FLEET
fleet: connect-$n
vehicles: {count: $n, first_id: 1, rigid_body_name: "cf{id}"}
layout: {columns: 10, spacing_m: 0.6, origin_m: [0.0, 0.0, 0.1], stand_offset_m: [0.0, -0.3]}
arena: {margin_m: 0.5, max_height_m: 2.5}
radio: {link: emulated, address_base: E7E7E7E701, channel: 80, rate: 2M, first_device: 0, vehicles_per_radio: 1, emulators: 1}
mocap: {server_address: 127.0.0.1}
FLEET
  "$bin/pogo" fleet generate "$dir/fleet.yaml" --out "$dir/launch.yaml" >/dev/null
  rm -rf "$dir/toc"  # the first run from scratch; it fills the cache for the second
  for run in scratch cache; do
    domain=$((60 + index))
    index=$((index + 1))
    log="$dir/$run.log"
    "$bin/pogo" launch "$dir/launch.yaml" --only emulator,radio-bridge --domain "$domain" --color never \
      --set "emulator.args+=--set" --set "emulator.args+=firmware.description_file=firmware/$firmware.yaml" \
      --set "emulator.args+=--set" --set "emulator.args+=firmware.receive_loss=$loss" \
      --set "radio-bridge.args+=--set" --set "radio-bridge.args+=telemetry.toc_cache_dir=$dir/toc" >"$log" 2>&1 &
    launch_pid=$!
    end=$((SECONDS + 120 + n * 2))
    until [ "$(grep -c 'telemetry streaming after a connect of' "$log" || true)" -ge "$n" ]; do
      [ "$SECONDS" -lt "$end" ] || fail "$n vehicles, $run: $(grep -c 'telemetry streaming' "$log" || true) of $n streamed in time (see $log)"
      kill -0 "$launch_pid" 2>/dev/null || fail "$n vehicles, $run: the graph stopped (see $log)"
      sleep 0.2
    done
    kill -INT "$launch_pid" 2>/dev/null || true
    wait "$launch_pid" 2>/dev/null || true
    launch_pid=""
    python3 - "$log" "$n" "$run" "$firmware" "$loss" <<'PY' | tee -a "$out/results.jsonl"
import json, re, sys
from datetime import datetime
log, n, run, firmware, loss = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], float(sys.argv[5])
def at(line):
    m = re.search(r"(\d\d):(\d\d):(\d\d\.\d+) info", line)
    return int(m[1]) * 3600 + int(m[2]) * 60 + float(m[3])
started, connects, requests, last = None, [], [], None
for line in open(log):
    if "[radio-bridge]" not in line:
        continue
    if " info started (config" in line:
        started = at(line)
    m = re.search(r"telemetry streaming after a connect of ([0-9.]+) s and ([0-9]+) requests", line)
    if m:
        connects.append(float(m[1]))
        requests.append(int(m[2]))
        last = at(line)
connects.sort()
requests.sort()
print(json.dumps({"vehicles": n, "run": run, "firmware": firmware, "receive_loss": loss, "connect_median_s": connects[len(connects) // 2],
                  "connect_max_s": connects[-1], "all_streaming_s": round(last - started, 3), "requests_median": requests[len(requests) // 2]}))
PY
  done
done
python3 - "$out/results.jsonl" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("\nRadio bridge connect times (emulated vehicles over udp:// on loopback, firmware %s, receive loss %g):" % (rows[0]["firmware"], rows[0]["receive_loss"]))
print("| vehicles | TOC cache | requests a vehicle | a vehicle's connect, median | slowest | until all stream (from the bridge's start) |")
print("|---:|---|---:|---:|---:|---:|")
for r in rows:
    print("| %d | %s | %d | %.2f s | %.2f s | %.2f s |" % (r["vehicles"], "empty" if r["run"] == "scratch" else "filled", r["requests_median"],
                                                   r["connect_median_s"], r["connect_max_s"], r["all_streaming_s"]))
PY
