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
fail() { echo "FAIL: $*" >&2; [ -n "${POGO_KEEP_LOGS:-}" ] && cp -r "$work" "$POGO_KEEP_LOGS"; for f in "$work"/*.log; do echo "--- $f" >&2; tail -15 "$f" >&2; done; exit 1; }
# start NAME ARGS...: runs $bin/NAME with $common and ARGS, its output in $work/NAME.log, its pid in pid_NAME.
start() {
  local name="$1"; shift
  "$bin/$name" "${common[@]}" "$@" >"$work/$name.log" 2>&1 &
  pids+=($!)
  eval "pid_${name//-/_}=$!"
}
# wait_for WHAT SECONDS CMD...: runs CMD every 0.1 s until it succeeds; fails the test naming WHAT after SECONDS.
wait_for() {
  local what="$1" seconds="$2"; shift 2
  local end=$(( $(date +%s%N) + seconds * 1000000000 ))
  until "$@"; do
    [ "$(date +%s%N)" -lt "$end" ] || fail "no $what within $seconds s"
    sleep 0.1
  done
}
# logged NAME REGEX: the log of the process started as NAME has a line matching REGEX.
logged() { grep -Eq "$2" "$work/$1.log" 2>/dev/null; }
# has_lines FILE N: FILE holds at least N lines (a tool's output has begun).
has_lines() { [ "$(grep -c . "$1" 2>/dev/null)" -ge "$2" ]; }
