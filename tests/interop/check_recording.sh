#!/usr/bin/env bash
# Checks recordings (e.g. runs/<time>.mcap of deploy/pogo demo) with the reference reader of Foxglove and
# Lichtblick: every CRC, the summary and the indexes, and every message decoded from the schema inside the
# file to a value its schema allows. No expected values: that is the ctest mcap_interop.
#   tests/interop/check_recording.sh FILE.mcap...
# The reader is installed once (npm ci) into $POGO_INTEROP_DIR, by default build/tests/interop/reference_reader
# (the folder the ctest of the default build uses).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [ $# -eq 0 ] || [ "${1:-}" = "-h" ] || [ "${1:-}" = "--help" ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
source "$here/reference_reader.sh"
pogo_reference_reader "${POGO_INTEROP_DIR:-$here/../../build/tests/interop/reference_reader}"
status=0
for f in "$@"; do
  node "$POGO_CHECK_MCAP" "$(realpath "$f")" || status=1
done
exit $status
