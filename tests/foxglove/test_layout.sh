#!/usr/bin/env bash
# The shipped Foxglove layout (deploy/foxglove/pogodrone.json) against the graph it shows: every message path a topic
# and field of the IDL, every filter a process of the emulator's launch file, the 3-D panel on the derived scene
# (tests/foxglove/check_layout.py). The checker must fail on a layout damaged as an edit would damage it.
# Usage: test_layout.sh SOURCE_DIR
set -euo pipefail
src="$1"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
check() { python3 "$here/check_layout.py" "$1" "$src/idl" "$src/deploy/emulator.yaml"; }
check "$src/deploy/foxglove/pogodrone.json"
damage() {  # NAME FROM TO: the layout with FROM replaced by TO must fail, for the reason it was damaged
  sed "s|$2|$3|" "$src/deploy/foxglove/pogodrone.json" >"$work/$1.json"
  cmp -s "$work/$1.json" "$src/deploy/foxglove/pogodrone.json" && { echo "FAIL: the damage $1 changed nothing" >&2; exit 1; }
  if check "$work/$1.json" 2>"$work/$1.err" >/dev/null; then
    echo "FAIL: check_layout.py accepted the layout with $1" >&2
    exit 1
  fi
  echo "as it must, check_layout.py rejects $1: $(head -1 "$work/$1.err")"
}
damage "a misspelled field" 'pogo/state.position_m.z' 'pogo/state.position_m.zz'
damage "an unknown topic" 'pogo/radio/telemetry.vbat_v' 'pogo/radio/telemetri.vbat_v'
damage "an unknown process" 'instance==\\"estimator\\"' 'instance==\\"estimater\\"'
damage "a 3-D panel on a non-scene topic" '"pogo/view/scene": {' '"pogo/state": {'
