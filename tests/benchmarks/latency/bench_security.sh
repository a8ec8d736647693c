#!/usr/bin/env bash
# What DDS Security costs the graph's latency: the latency benchmark (bench_latency.sh) twice in one run on the same
# machine, first without security, then with every participant secured (a folder of pogo security init: PKI-DH
# authentication, access control, AES-GCM on discovery, liveliness, every RTPS message and every topic's data); prints
# both runs' p50 and p99 per hop and their ratios.
#
#   tests/benchmarks/latency/in_loopback_netns.sh tests/benchmarks/latency/bench_security.sh build/bin deploy
#       [--frames 3000] [--rate-hz 60] [--out DIR]      (deploy/pogo bench-security runs it so)
set -euo pipefail
bin="$(cd "$1" && pwd)"
deploy="$(cd "$2" && pwd)"
shift 2
frames=3000
out=""
pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --rate-hz) pass+=("$1" "$2"); shift 2 ;;
    *) echo "bench_security: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || out="$(mktemp -d /tmp/pogo-latency-security-XXXXXX)"
mkdir -p "$out"
here="$(dirname "$0")"
"$bin/pogo" security init "$out/security" >"$out/security_init.log"
echo "bench_security: without security ($out/plain)" >&2
env -u POGO_SECURE bash "$here/bench_latency.sh" "$bin" "$deploy" --frames "$frames" --out "$out/plain" "${pass[@]}" >/dev/null
echo "bench_security: with DDS Security ($out/secure)" >&2
POGO_SECURE="$out/security" bash "$here/bench_latency.sh" "$bin" "$deploy" --frames "$frames" --out "$out/secure" "${pass[@]}" >/dev/null
python3 - "$out/plain/report.txt" "$out/secure/report.txt" <<'PY' | tee "$out/report.txt"
import re, sys
def figures(path):
    rows = {}
    for line in open(path):
        m = re.match(r"\s*(.+?)\s+p50\s+(\d+) us\s+p99\s+(\d+) us\s+max\s+(\d+) us", line)
        if m:
            rows[m.group(1).strip()] = (int(m.group(2)), int(m.group(3)))
    return rows
plain, secure = figures(sys.argv[1]), figures(sys.argv[2])
print("DDS Security's cost, one run of each on this machine (p50 / p99 in us; ratio secured / plain)")
print("  %-60s %13s %13s %13s" % ("", "plain", "secured", "ratio"))
for what, (p50, p99) in plain.items():
    if what not in secure:
        continue
    s50, s99 = secure[what]
    print("  %-60s %6d %6d %6d %6d   %4.2f %4.2f" % (what, p50, p99, s50, s99, s50 / max(p50, 1), s99 / max(p99, 1)))
PY
