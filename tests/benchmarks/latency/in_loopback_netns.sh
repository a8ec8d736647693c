#!/usr/bin/env bash
# Runs COMMAND in a network namespace of its own whose only interface is loopback, with no tracer.
#
#   tests/benchmarks/latency/in_loopback_netns.sh COMMAND [ARG ...]
#
# Why: the loopback guard (strace -f) stops every process at every system call, which puts 30-65 us on
# each and makes sub-millisecond latency unmeasurable. In this namespace nothing can leave the host at
# all (there is no other interface to send through), so the graph runs at full speed and stays on
# loopback by construction; the same binaries and profiles are checked under the guard by the graph's
# integration tests. Needs unprivileged user namespaces (Debian 12's default) and iproute2.
set -euo pipefail
[ $# -ge 1 ] || { sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
exec unshare --user --map-root-user --net -- bash -c '
  set -euo pipefail
  ip link set lo up
  others=$(ip -o link show | awk -F": " "\$2 != \"lo\" {print \$2}")
  if [ -n "$others" ]; then echo "in_loopback_netns: interfaces besides lo: $others" >&2; exit 3; fi
  echo "in_loopback_netns: a network namespace with lo only ($(ip -o -4 addr show lo | awk "{print \$4}"))" >&2
  exec "$@"' in_loopback_netns "$@"
