#!/usr/bin/env bash
# The live view under load (issue 28): the same emulated fleet flown twice by tests/benchmarks/scale/bench_scale.sh,
# without a viewer and with K Foxglove clients subscribed to every channel (tests/interop/foxglove_load.mjs), and the
# two compared: vehicles that flew, the graph's CPU (each process and together), the bridge's, the fleet's command
# rates, lost commands and latency, and what the clients got: messages, bytes, the bridge's latency from each sample's
# source stamp to its frame sent (p50, p99 per client), and the losses a slow client was told of.
#
#   tests/benchmarks/latency/in_loopback_netns.sh tests/benchmarks/live/bench_live.sh BIN DEPLOY READER_DIR
#       [--vehicles 50] [--clients 8] [--hover-s 8] [--bounces 3] [--out DIR]      (deploy/pogo bench-live runs it so)
set -euo pipefail
bin="$(cd "$1" && pwd)"
deploy="$(cd "$2" && pwd)"
reader="$(cd "$3" && pwd)"
shift 3
vehicles=50
clients=8
hover_s=8
bounces=3
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --vehicles) vehicles="$2"; shift 2 ;;
    --clients) clients="$2"; shift 2 ;;
    --hover-s) hover_s="$2"; shift 2 ;;
    --bounces) bounces="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "bench_live: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || out="$(mktemp -d /tmp/pogo-live-XXXXXX)"
mkdir -p "$out"
here="$(cd "$(dirname "$0")" && pwd)"
scale="$here/../scale/bench_scale.sh"
common=(--vehicles "$vehicles" --hover-s "$hover_s" --bounces "$bounces")
echo "bench_live: $vehicles vehicles without a viewer" >&2
bash "$scale" "$bin" "$deploy" "${common[@]}" --out "$out/without" >"$out/without.txt"
echo "bench_live: $vehicles vehicles with $clients Foxglove clients subscribed to everything" >&2
bash "$scale" "$bin" "$deploy" "${common[@]}" --live-clients "$clients" --reader "$reader" --out "$out/with" >"$out/with.txt"
python3 "$here/live_table.py" "$out/without/n$vehicles" "$out/with/n$vehicles" "$vehicles" "$clients"
echo "logs and figures under $out"
