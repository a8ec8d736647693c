#!/usr/bin/env bash
# The graph latency benchmark. Runs the emulated graph as real processes on
# loopback (the services of deploy/emulator.yaml, started directly so the radio bridge can be given
# --hop-trace), the raw Fast DDS pair (pogo_bench_latency dds-writer / dds-reader, two more processes,
# the same profile and payload) beside it, flies a hover and, once it has settled, measures for FRAMES
# mocap frames; then prints end-to-end and per-hop p50/p99/max, the frame accounting and the raw one hop.
#
#   tests/benchmarks/latency/in_loopback_netns.sh tests/benchmarks/latency/bench_latency.sh build/bin deploy
#       [--frames 10000] [--rate-hz 60] [--out DIR] [--recorder]
#   (deploy/pogo bench-latency runs it so; --guard there runs it under the loopback guard instead)
#   --recorder also runs pogo-recorder (as deploy/emulator.yaml does); POGO_DDS_PROFILES=FILE runs every
#   participant on another profiles file.
set -euo pipefail
bin="$(cd "$1" && pwd)"
deploy="$(cd "$2" && pwd)"
shift 2
frames=10000
rate_hz=60
out=""
recorder=0
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="$2"; shift 2 ;;
    --rate-hz) rate_hz="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --recorder) recorder=1; shift ;;
    *) echo "bench_latency: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || out="$(mktemp -d /tmp/pogo-latency-XXXXXX)"
mkdir -p "$out"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
fail() { echo "bench_latency: FAIL: $*" >&2; for f in "$out"/*.log; do echo "--- $f" >&2; tail -5 "$f" >&2; done; exit 1; }

# A domain and ports of our own, so that a demo or a test on this host does not cross-talk.
domain=$((30 + $$ % 150))
natnet=$((24000 + ($$ % 3000) * 3))
crtp=$((natnet + 1))
dds=(--domain "$domain")
start() {
  local log="$1"; shift
  "$@" >"$out/$log.log" 2>&1 &
  pids+=($!)
}
window_s=$(python3 -c "print($frames / $rate_hz * 1.02 + 1.0)")
echo "bench_latency: $frames frames at $rate_hz Hz (${window_s} s after the hover settles); logs in $out" >&2

# The floor under every hop, on this machine as it is now: waking an idle process through a pipe, at the
# mocap rate and at 1 kHz (an idle CPU is slower to wake, on a VM much slower: the halted vCPU must be
# scheduled by the host).
"$bin/pogo_bench_latency" wake-probe --rate-hz "$rate_hz" --samples "$(python3 -c "print(int(10 * $rate_hz))")" >"$out/wake.txt"
"$bin/pogo_bench_latency" wake-probe --rate-hz 1000 --samples 3000 >>"$out/wake.txt"

if [ "$recorder" = 1 ]; then  # first, as in deploy/emulator.yaml: every topic to $out/latency.mcap
  start recorder "$bin/pogo-recorder" "${dds[@]}" --config "$deploy/recorder.yaml" --out "$out" --name latency
  sleep 1
fi
start emulator "$bin/pogo-emulator" "${dds[@]}" --config "$deploy/emulator_params.yaml" --natnet-port "$natnet" \
  --natnet-data-port $((natnet + 2)) --set crtp_base_port="$crtp" --set mocap.rate_hz="$rate_hz"
sleep 0.5
start mocap-bridge "$bin/pogo-mocap-bridge" "${dds[@]}" --config "$deploy/mocap_bridge.yaml" --set natnet.command_port="$natnet" \
  --set "wait_for_subscribers.readers=[estimator, radio-bridge$([ "$recorder" = 1 ] && echo ', recorder')]"
start estimator "$bin/pogo-estimator" "${dds[@]}" --config "$deploy/estimator.yaml"
start controller "$bin/pogo-controller" "${dds[@]}" --config "$deploy/controller.yaml"
start radio-bridge "$bin/pogo-radio-bridge" "${dds[@]}" --config "$deploy/radio_bridge.yaml" --link "1=udp://127.0.0.1:$crtp" \
  --hop-trace "$out/hop_trace.csv"
start dds-reader "$bin/pogo_bench_latency" --domain "$domain" dds-reader --out "$out/one_hop.csv"
start dds-writer "$bin/pogo_bench_latency" --domain "$domain" dds-writer --rate-hz "$rate_hz"

hover_ok=1
"$bin/pogo_bench_latency" --domain "$domain" hover --z 0.3 --window-s "$window_s" --window-out "$out/window.txt" \
  2>"$out/hover.log" || hover_ok=0
[ -s "$out/window.txt" ] || fail "the hover did not settle"

# SIGINT: the radio bridge writes the rest of its trace, the reader its log.
for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
for p in "${pids[@]}"; do wait "$p" || fail "a process failed on stop (pid $p)"; done
pids=()
# What carries the samples: with a default unicast locator list (UDPv4 127.0.0.1) the participants announce
# no shared-memory locator, so the SHM transport, though registered, carries nothing.
profiles="${POGO_DDS_PROFILES:-$deploy/dds/profiles.xml}"
if grep -q '<defaultUnicastLocatorList>' "$profiles"; then transport="UDPv4 127.0.0.1"; else transport="SHM (and UDPv4: Fast DDS 2.9 sends to both)"; fi
"$bin/pogo_bench_latency" report --trace "$out/hop_trace.csv" --one-hop "$out/one_hop.csv" --window "$out/window.txt" \
  --rate-hz "$rate_hz" --z 0.3 --min-frames "$frames" --transport "$transport" $([ "$recorder" = 1 ] && echo --recorder) \
  | tee "$out/report.txt"
echo "this machine, idle, before the graph started (no DDS):" | tee -a "$out/report.txt"
sed 's/^/  /' "$out/wake.txt" | tee -a "$out/report.txt"
[ "$hover_ok" = 1 ] || { echo "bench_latency: the vehicle was not hovering at the end of the window (see $out/hover.log)" >&2; exit 1; }
