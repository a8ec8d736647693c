#!/usr/bin/env bash
# The raw Fast DDS pair alone (no graph beside it): pogo_bench_latency's dds-writer and dds-reader, two
# processes on the shipped profile, for SECONDS at RATE_HZ; prints the one-hop figures. What the latency
# benchmark's raw hop is worth on an otherwise idle machine, and how it depends on the rate.
#
#   tests/benchmarks/latency/in_loopback_netns.sh tests/benchmarks/latency/raw_pair.sh build/bin [SECONDS] [RATE_HZ]
set -euo pipefail
bin="$(cd "$1" && pwd)"
seconds="${2:-20}"
rate_hz="${3:-60}"
out="$(mktemp -d /tmp/pogo-raw-pair-XXXXXX)"
domain=$((180 + $$ % 50))
"$bin/pogo_bench_latency" --domain "$domain" dds-reader --out "$out/one_hop.csv" >"$out/reader.log" 2>&1 &
reader=$!
"$bin/pogo_bench_latency" --domain "$domain" dds-writer --rate-hz "$rate_hz" >"$out/writer.log" 2>&1 &
writer=$!
sleep "$seconds"
kill -INT "$writer"
wait "$writer" || true
sleep 0.5  # the last samples reach the reader
kill -INT "$reader"
wait "$reader" || { echo "raw_pair: the reader failed: $(cat "$out/reader.log")" >&2; exit 1; }
echo "raw pair at $rate_hz Hz for $seconds s (logs in $out):"
"$bin/pogo_bench_latency" one-hop --one-hop "$out/one_hop.csv"
