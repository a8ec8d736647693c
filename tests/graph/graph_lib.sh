# Sourced by the graph tests (test_graph.sh, test_two_vehicles.sh): a work directory, the processes
# started and their cleanup, and a failure that prints every log. Needs $bin (the build's bin/) and, by
# the time start is called, $common (arguments every service gets, such as --domain).
work="$(mktemp -d)"
# The controller's goal store in the work directory: a test's goals never resume in another test's graph.
export POGO_STATE_DIR="$work/state"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.log; do echo "--- $f" >&2; tail -15 "$f" >&2; done; exit 1; }
# start NAME ARGS...: runs $bin/NAME with $common and ARGS, its output in $work/NAME.log, its pid in pid_NAME.
start() {
  local name="$1"; shift
  "$bin/$name" "${common[@]}" "$@" >"$work/$name.log" 2>&1 &
  pids+=($!)
  eval "pid_${name//-/_}=$!"
}
