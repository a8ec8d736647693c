#!/usr/bin/env bash
# ctest mcap_interop: recordings written by pogo::mcap::Writer, read by the reference reader of Foxglove and
# Lichtblick (@mcap/core) and decoded with @foxglove/omgidl-serialization from the schemas inside the files,
# compared with the published values. Then damaged copies, which must fail the check.
#   run_interop.sh MAKE_INTEROP_MCAP WORK_DIR
set -euo pipefail
generator="$1"
work="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/reference_reader.sh"
pogo_reference_reader "$work/reference_reader"

files="$work/files"
rm -rf "$files"
"$generator" "$files" >/dev/null
status=0
for f in "$files"/interop_zstd.mcap "$files"/interop_lz4.mcap "$files"/interop_none.mcap; do
  node "$POGO_CHECK_MCAP" "$f" "$files/expected.json" || status=1
  node "$POGO_CHECK_MCAP" "$f" >/dev/null || { echo "FAIL: $f without expected values" >&2; status=1; }
done
# A real recording: the graph test's emulated flight, recorded by pogo-recorder (ctest runs that test first).
flight="$work/../graph/flight.mcap"
if [ -f "$flight" ]; then
  node "$POGO_CHECK_MCAP" "$flight" >/dev/null || { echo "FAIL: the recorded flight $flight" >&2; status=1; }
  echo "the recorded emulator flight ($(stat -c %s "$flight") bytes) reads and decodes with the reference reader"
  # ... with the 3-D panel's views drawn by the recorder in Foxglove's own schemas (what the panel looks for by name).
  views="$("$(dirname "$generator")/pogo" info "$flight" | grep -cE "pogo/view/(transforms .*foxglove::FrameTransforms|scene .*foxglove::SceneUpdate) ")" || true
  [ "$views" = 2 ] || { echo "FAIL: the recorded flight has not both of pogo/view/transforms and pogo/view/scene in Foxglove's schemas" >&2; status=1; }
else
  echo "note: no recorded flight at $flight (run the graph_integration test first)"
fi
[ $status -eq 0 ] || exit 1

# The check must be able to fail: a flipped byte in a chunk, a cut file, a summary and an index that are wrong
# though their CRCs match, a changed expected value.
expect_failure() {
  local what="$1"; shift
  local out
  if out="$(node "$POGO_CHECK_MCAP" "$@" 2>&1)"; then
    echo "FAIL: check_mcap.mjs accepted $what" >&2
    return 1
  fi
  echo "as it must, check_mcap.mjs rejects $what: $(grep -m1 FAIL <<<"$out")"
}
damage() { node "$(dirname "$POGO_CHECK_MCAP")/damage_mcap.mjs" "$@" >/dev/null; }
damage flip-chunk "$files/interop_zstd.mcap" "$files/flipped_zstd.mcap"
damage flip-chunk "$files/interop_none.mcap" "$files/flipped_none.mcap"
damage cut "$files/interop_lz4.mcap" "$files/cut_lz4.mcap"
damage wrong-statistics "$files/interop_zstd.mcap" "$files/wrong_statistics.mcap"
damage wrong-index "$files/interop_lz4.mcap" "$files/wrong_index.mcap"
damage change-expected "$files/expected.json" "$files/changed.json"
expect_failure "a flipped byte in a zstd chunk" "$files/flipped_zstd.mcap" "$files/expected.json" || status=1
expect_failure "a flipped byte in an uncompressed chunk" "$files/flipped_none.mcap" || status=1
expect_failure "a cut file" "$files/cut_lz4.mcap" || status=1
expect_failure "wrong Statistics" "$files/wrong_statistics.mcap" || status=1
expect_failure "a wrong Message Index" "$files/wrong_index.mcap" || status=1
expect_failure "a changed expected value" "$files/interop_zstd.mcap" "$files/changed.json" || status=1
exit $status
