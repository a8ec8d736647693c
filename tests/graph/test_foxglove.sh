#!/usr/bin/env bash
# The live view as Foxglove and Lichtblick see it: the emulated graph (deploy/emulator.yaml, which starts
# pogo-foxglove-bridge) flies a mission while the Foxglove WebSocket protocol's own npm client, subscribed to every
# channel, decodes each message with Foxglove's readers (tests/interop/foxglove_client.mjs); what it decoded is checked
# against `pogo topic echo` (tests/graph/check_foxglove.py, shown to fail on a changed value). A client offering no
# Foxglove subprotocol is refused; garbage from a client is answered with statuses, a thousand connects and
# disconnects and clients beyond the limit cost the others nothing. The 3-D panel's derived channels (pogo/view/*, Foxglove's own
# schemas) put the vehicle's frame where its state is.
# Usage: test_foxglove.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/graph_lib.sh"
source "$here/../interop/reference_reader.sh"
pogo_reference_reader "$(dirname "$bin")/tests/interop/reference_reader"
export PATH="$bin:$PATH" POGO_RUNS_DIR="$work/runs" POGO_DOMAIN=$((30 + $$ % 150))
port=$((8765 + 128 * POGO_DOMAIN))
url="ws://127.0.0.1:$port"

pogo launch "$deploy/emulator.yaml" >"$work/graph.log" 2>&1 &
pids+=($!)
wait_for "live view on $url" 30 grep -q "foxglove-bridge.*serving the graph's" "$work/graph.log"
wait_for "the vehicle's states" 30 pogo topic echo pogo/state -n 1 --duration 5 >/dev/null 2>&1

# Subscribed to everything across a whole mission (its goal requests come and go with it).
node "$POGO_FOXGLOVE_CLIENT" "$url" 40 >"$work/client.json" 2>"$work/client.err" &
client=$!
sleep 2
# A second client that sends garbage the whole time: its own statuses, nothing lost for the first.
node -e '
  const { WebSocket } = require(process.argv[1]);
  const ws = new WebSocket(process.argv[2], ["foxglove.websocket.v1"]);
  let statuses = 0;
  ws.on("message", (m, binary) => { if (!binary && JSON.parse(m.toString()).op === "status") statuses++; });
  ws.on("open", () => {
    const junk = ["{", "[]", "{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":-1,\"channelId\":1}]}", "{\"op\":\"nope\"}",
                  "[".repeat(100000), Buffer.from([0x05, 1, 2])];
    let i = 0;
    const t = setInterval(() => ws.send(junk[i++ % junk.length]), 5);
    setTimeout(() => { clearInterval(t); ws.close(); console.log(statuses); }, 5000);
  });
  ws.on("error", (e) => { console.error(e.message); process.exit(1); });
' "$(dirname "$POGO_FOXGLOVE_CLIENT")/node_modules/ws" "$url" >"$work/junk.out" 2>&1 || fail "the garbage client could not connect: $(cat "$work/junk.out")"
[ "$(cat "$work/junk.out")" -gt 0 ] || fail "the garbage client got no status back"
pogo mission --bounces 2 --hover-s 2 >"$work/mission.log" 2>&1 &
mission=$!
# While it flies, a thousand connections one after another (half cut without a close), then more at once than the bridge serves: the
# ones beyond clients.max_clients (16, one taken by the first client) are refused with the reason, memory stays put.
bridge_pid="$(pgrep -f "pogo-foxglove-bridge .*server.port=$port" | head -1 || true)"
[ -n "$bridge_pid" ] || fail "no pogo-foxglove-bridge process serving port $port"
rss_kib() { awk '/^VmRSS/ {print $2}' "/proc/$bridge_pid/status"; }
rss_before="$(rss_kib)"
node "$(dirname "$POGO_FOXGLOVE_CLIENT")/foxglove_churn.mjs" "$url" 1000 20 >"$work/churn.json" || fail "the churn client could not connect"
rss_after="$(rss_kib)"
python3 - "$work/churn.json" "$rss_before" "$rss_after" <<'PY' || fail "connections in churn: $(cat "$work/churn.json")"
import json, sys
c = json.load(open(sys.argv[1])); before, after = int(sys.argv[2]), int(sys.argv[3])
ok = c["cycles"] == 1000 and c["held"]["served"] == 15 and c["held"]["refused"] == 5 and \
     any("max_clients" in r for r in c["held"]["reasons"]) and after - before < 32 * 1024
print("churn: 1000 connections served one after another; of 20 at once %d served, %d refused (%s); bridge RSS %d -> %d KiB" % (
    c["held"]["served"], c["held"]["refused"], "; ".join(c["held"]["reasons"]), before, after))
sys.exit(0 if ok else 1)
PY
wait "$mission" || fail "the mission failed during the live view"
wait "$client" || { cat "$work/client.err" >&2; fail "the Foxglove client failed"; }

: >"$work/echo.tsv"
for topic in pogo/state pogo/goal pogo/radio/params; do  # pogo/state: where the 3-D panel's frame must be
  # A latched sample comes once discovery is done: seconds on a loaded host under the guard.
  printf '%s\t%s\n' "$topic" "$(pogo topic echo "$topic" -n 1 --duration 15)" >>"$work/echo.tsv"
done
python3 "$here/check_foxglove.py" "$work/client.json" "$work/echo.tsv" || fail "the live view does not match pogo topic echo"
grep -Eq "client 1 disconnected \([0-9]+ frames sent, 0 messages dropped" "$work/graph.log" ||
  fail "the first client lost messages while others misbehaved: $(grep "client 1 " "$work/graph.log")"

# The checker must be able to fail: the goal in force with another mode, then with another request id.
sed 's/"mode":"GOAL_[A-Z_]*"/"mode":"GOAL_BOUNCE"/' "$work/echo.tsv" >"$work/damaged.tsv"
sed 's/"request_id":[0-9]*/"request_id":12345/' "$work/echo.tsv" >"$work/damaged_id.tsv"
cmp -s "$work/echo.tsv" "$work/damaged.tsv" && fail "the damage found no goal mode to change"
if python3 "$here/check_foxglove.py" "$work/client.json" "$work/damaged.tsv" 2>"$work/damaged.err" ||
   python3 "$here/check_foxglove.py" "$work/client.json" "$work/damaged_id.tsv" 2>/dev/null; then
  fail "check_foxglove.py accepted a changed goal"
fi
echo "as it must, check_foxglove.py rejects a changed value: $(head -1 "$work/damaged.err")"
# ... and a vehicle's frame 1 cm from where its state puts it.
python3 - "$work/echo.tsv" "$work/damaged_state.tsv" <<'PY'
import json, sys
out = []
for line in open(sys.argv[1]).read().splitlines():
    topic, sample = line.split("\t", 1)
    if topic == "pogo/state":
        s = json.loads(sample)
        s["position_m"][2] += 0.01
        sample = json.dumps(s)
    out.append(topic + "\t" + sample)
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
if python3 "$here/check_foxglove.py" "$work/client.json" "$work/damaged_state.tsv" 2>"$work/damaged_state.err"; then
  fail "check_foxglove.py accepted a vehicle's frame 1 cm from its state"
fi
grep -q "pogo/view/transforms" "$work/damaged_state.err" || fail "the moved state failed for another reason: $(cat "$work/damaged_state.err")"

# A client that offers no Foxglove subprotocol is refused at the handshake.
if node "$POGO_FOXGLOVE_CLIENT" "$url" 2 --subprotocol chat.v1 >/dev/null 2>"$work/refused.err"; then
  fail "a client offering only chat.v1 was served"
fi
grep -q "offers no Foxglove subprotocol" "$work/graph.log" || fail "the bridge did not log the refused subprotocol"

python3 - "$work/client.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
t = c["topics"]
print("live view: %d channels, %d messages decoded with Foxglove's readers in %d s (pogo/state %d)" % (
    len(t), sum(s["messages"] for s in t.values()), c["seconds"], t["pogo/state"]["messages"]))
PY
