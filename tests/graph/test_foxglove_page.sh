#!/usr/bin/env bash
# The live view in a browser, as Foxglove's web app sees it: the emulated graph (deploy/emulator.yaml, which starts
# pogo-foxglove-bridge; its recorder left out) flies a mission while a page in headless Chromium
# (tests/interop/foxglove_page.html) opens the bridge with the browser's own WebSocket, subscribes to pogo/state and
# decodes each state with Foxglove's readers (@foxglove/ws-protocol, @foxglove/omgidl-parser,
# @foxglove/omgidl-serialization, bundled for the browser by esbuild), and shows them: per vehicle the states decoded,
# the last position, the highest z, the validity. What the page showed (its DOM when it finished) is checked
# (tests/graph/check_foxglove_page.py): the whole watch, the channel as cdr/omgidl, vehicle 1 at the graph's rate,
# finite positions, a flight's height. The checker is shown to fail on a damaged decoded value and on the same page
# pointed at a port no bridge serves. A screenshot of the page is kept, pass or fail
# (build/tests/graph/foxglove_page.png, or POGO_KEEP_SCREENSHOT), and its path printed.
# Usage: test_foxglove_page.sh BIN_DIR DEPLOY_DIR   (POGO_TEST_DOMAIN: the graph's domain, else one from the pid)
set -euo pipefail
bin="$1"
deploy="$2"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/graph_lib.sh"
source "$here/../interop/reference_reader.sh"
reader="$(dirname "$bin")/tests/interop/reference_reader"
pogo_reference_reader "$reader"
command -v chromium >/dev/null 2>&1 || fail "the browser test needs Chromium; on Debian:" \
  "apt-get install --no-install-recommends chromium (deploy/pogo test does it)"
[ -x "$reader/node_modules/.bin/esbuild" ] ||
  fail "no esbuild in $reader (tests/interop/package.json): run install_reference_reader.sh"
screenshot="${POGO_KEEP_SCREENSHOT:-$(dirname "$bin")/tests/graph/foxglove_page.png}"
export PATH="$bin:$PATH" POGO_RUNS_DIR="$work/runs" POGO_DOMAIN="${POGO_TEST_DOMAIN:-$((30 + $$ % 150))}"
port=$((8765 + 128 * POGO_DOMAIN))
url="ws://127.0.0.1:$port"
watch_s=60   # at most: the page is stopped when the mission (about 17 s) has landed

# The page as a browser loads it from disk: its HTML beside one classic script bundling the npm packages (a file://
# page may not load modules).
mkdir -p "$work/page"
cp "$here/../interop/foxglove_page.html" "$work/page/"
NODE_PATH="$reader/node_modules" "$reader/node_modules/.bin/esbuild" "$here/../interop/foxglove_page.mjs" \
  --bundle --format=iife --platform=browser --target=chrome110 --log-level=warning \
  --outfile="$work/page/foxglove_page.js" >"$work/esbuild.log" 2>&1 ||
  fail "esbuild could not bundle the page: $(cat "$work/esbuild.log")"
# browse NAME PORT SECONDS [wait]: the page against ws://127.0.0.1:PORT, watching for SECONDS at most or until
# $work/NAME.stop exists; with wait, connecting only once $work/NAME.connect exists. Its DOM in $work/NAME.dom.html,
# its screenshot in $work/NAME.png, its progress in $work/NAME.log. Chromium niced: the graph's timing comes first.
# It replaces its shell (run it as `browse ... &`), so that a kill of $! reaches the browser's driver.
browse() {
  exec nice -n 10 node "$here/foxglove_page_browser.mjs" \
    "file://$work/page/foxglove_page.html?url=ws://127.0.0.1:$2&seconds=$3&connect=${4:-now}" \
    "$work/$1.dom.html" "$work/$1.png" "$work/$1-profile" $(($3 + 120)) "$work/$1" >"$work/$1.log" 2>&1
}

# The browsers start before the graph: a browser's start under the loopback guard's tracer is the heaviest part of
# this test, and the graph's services would pay for it with their timing. One page waits to be told to connect; the
# other is pointed at a port no bridge serves (found free), for the checker to reject.
free_port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
browse page "$port" "$watch_s" wait &
browser=$!
pids+=($browser)
browse wrong_port "$free_port" 3 &
wrong_browser=$!
pids+=($wrong_browser)
wait "$wrong_browser" ||
  fail "the browser page against port $free_port did not finish: $(tail -5 "$work/wrong_port.log")"
wait_for "page ready to connect" 60 grep -q "^page: ready" "$work/page.log"

# Without the recorder, which reads every topic: under the tracer each of its reads costs the other services their
# timing, and the live view does not need it (graph_integration flies it).
pogo launch "$deploy/emulator.yaml" --skip recorder >"$work/graph.log" 2>&1 &
pids+=($!)
wait_for "live view on $url" 30 grep -q "foxglove-bridge.*serving the graph's" "$work/graph.log"
wait_for "the vehicle's states" 30 pogo topic echo pogo/state -n 1 --duration 5 >/dev/null 2>&1
touch "$work/page.connect"
wait_for "page watching pogo/state" 30 grep -q "^page: watching" "$work/page.log"
pogo mission --bounces 2 --hover-s 2 >"$work/mission.log" 2>&1 || fail "the mission failed while the page watched"
touch "$work/page.stop"
wait "$browser" || fail "the browser page did not finish: $(tail -5 "$work/page.log")"
mkdir -p "$(dirname "$screenshot")"
cp "$work/page.png" "$screenshot"
cp "$work/page.dom.html" "${screenshot%.png}.dom.html"
echo "screenshot of the page: $screenshot (its DOM beside it: ${screenshot%.png}.dom.html)"
grep -q "connected as client .*foxglove.websocket.v1" "$work/graph.log" ||
  fail "the bridge logged no client with the Foxglove subprotocol"
python3 "$here/check_foxglove_page.py" "$work/page.dom.html" --vehicle 1 --png "$work/page.png" ||
  fail "the browser page did not show the flight's states"

# The checker must be able to fail: a decoded value damaged (the last z not a number), and the page that was pointed
# at a port no bridge serves.
sed -E 's|(<td data-field="z">)[^<]*|\1NaN|' "$work/page.dom.html" >"$work/damaged.dom.html"
cmp -s "$work/page.dom.html" "$work/damaged.dom.html" && fail "the damage found no z on the page"
if python3 "$here/check_foxglove_page.py" "$work/damaged.dom.html" --vehicle 1 2>"$work/damaged.err"; then
  fail "check_foxglove_page.py accepted a position that is not a number"
fi
if python3 "$here/check_foxglove_page.py" "$work/wrong_port.dom.html" --vehicle 1 2>"$work/wrong_port.err"; then
  fail "check_foxglove_page.py accepted the page against port $free_port, where no bridge listens"
fi
echo "as it must, check_foxglove_page.py rejects a damaged z ($(head -1 "$work/damaged.err")) and the page against" \
     "port $free_port ($(head -1 "$work/wrong_port.err"))"
