#!/usr/bin/env python3
"""Checks what a Foxglove WebSocket client (tests/interop/foxglove_client.mjs) decoded from the live view against
what `pogo topic echo` printed of the same graph.

  check_foxglove.py CLIENT.json ECHO.tsv

CLIENT.json: the client's one line of JSON. ECHO.tsv: a line per topic, the topic, a tab, and what
`pogo topic echo TOPIC -n 1` printed. Checks: the server's info; the graph's topics advertised as cdr/omgidl, every
message decoded, the 60 Hz topics at their rate; each echoed topic decoded with the same fields in the same order;
the latched goal in force decoded to the very values echo printed; the mission's goal requests unadvertised once it
ended; the 3-D panel's derived channels in Foxglove's schemas, the vehicle's frame where its state is and its scene
with its body, stick (at a length between its stop and its free length), goal and trail; the services' log lines once
each as Foxglove's Log. Exit 0 when all hold, 1
naming each that does not.
"""
import json
import math
import pathlib
import re
import sys

problems = []


def fail(message):
    problems.append(message)


def as_echo(v):
    """The client's value in pogo topic echo's conventions: a vector or quaternion ({x, y, z[, w]}) as a list."""
    if isinstance(v, dict):
        if list(v) in (["x", "y", "z"], ["x", "y", "z", "w"]):
            return list(v.values())
        return {k: as_echo(x) for k, x in v.items()}
    if isinstance(v, list):
        return [as_echo(x) for x in v]
    return v


def same(a, b, path):
    """a from the client (64-bit integers as decimal strings), b from pogo topic echo."""
    if isinstance(b, dict):
        if not isinstance(a, dict):
            return fail(f"{path}: the client decoded {a!r}, echo printed an object")
        if list(a) != list(b):
            return fail(f"{path}: fields {list(a)} from the client, {list(b)} from echo")
        for k in b:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(b, list):
        if not isinstance(a, list) or len(a) != len(b):
            return fail(f"{path}: {a!r} from the client, {b!r} from echo")
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(b, bool) or isinstance(b, str):
        if a != b:
            fail(f"{path}: {a!r} from the client, {b!r} from echo")
    elif isinstance(b, int):
        if isinstance(a, str) and re.fullmatch(r"-?\d+", a):
            a = int(a)
        if a != b:
            fail(f"{path}: {a!r} from the client, {b!r} from echo")
    elif isinstance(b, float):
        if not isinstance(a, (int, float)) or not math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12):
            fail(f"{path}: {a!r} from the client, {b!r} from echo")


def fields(v):
    """The field names, nested, in order: the shape of a sample."""
    if isinstance(v, dict):
        return [(k, fields(x)) for k, x in v.items()]
    if isinstance(v, list):
        return ["[]", fields(v[0])] if v else ["[]"]
    return None


def check_view(topics, echoes, seconds):
    """The derived channels against the vehicle's last state as echo printed it (landed, still: the same place)."""
    expected = {"pogo/view/transforms": "foxglove::FrameTransforms", "pogo/view/scene": "foxglove::SceneUpdate",
                "pogo/view/log": "foxglove::Log"}
    for t, schema in expected.items():
        if topics.get(t, {}).get("schema") != schema:
            return fail(f"{t}: advertised as {topics.get(t, {}).get('schema')!r}, not {schema} (the 3-D panel needs it)")
    n = topics["pogo/view/transforms"]["messages"]
    if seconds and n < 30 * (seconds - 1):
        fail(f"pogo/view/transforms: {n} messages in {seconds:.0f} s, short of the states' 60 Hz")
    if "pogo/state" not in echoes:
        return fail("pogo/state: not echoed, nothing to place the vehicle's frame against")
    state = json.loads(echoes["pogo/state"])
    frames = topics["pogo/view/transforms"]["last"]["transforms"]
    mine = [f for f in frames if f["child_frame_id"] == f"vehicle/{state['vehicle_id']}"]
    if len(mine) != 1 or mine[0]["parent_frame_id"] != "world":
        return fail(f"pogo/view/transforms: no world to vehicle/{state['vehicle_id']} frame in {frames!r}")
    t = mine[0]["translation"]
    off = math.dist([t["x"], t["y"], t["z"]], state["position_m"])
    if off > 0.002:
        fail(f"pogo/view/transforms: vehicle/{state['vehicle_id']} at {t}, {off * 1000:.1f} mm from its state {state['position_m']}")
    entities = {e["id"]: e for e in topics["pogo/view/scene"]["last"]["entities"]}
    body = entities.get(f"vehicle/{state['vehicle_id']}")
    if not body or body["frame_id"] != f"vehicle/{state['vehicle_id']}" or not body["frame_locked"]:
        return fail(f"pogo/view/scene: no body locked to vehicle/{state['vehicle_id']}: {sorted(entities)}")
    stick = [c for c in body["cylinders"] if c["size"]["x"] < 0.01]
    if len(stick) != 1 or not 0.004 <= stick[0]["size"]["z"] <= 0.01788 + 1e-9:
        fail(f"pogo/view/scene: the stick {stick!r} is not one cylinder between its stop and its free length")
    log = topics["pogo/view/log"]
    raw_log = topics.get("pogo/log", {})
    if log["messages"] < 1 or log["messages"] != raw_log.get("messages"):
        fail(f"pogo/view/log: {log['messages']} lines, pogo/log {raw_log.get('messages')}: each line once in the Log panel")
    elif log["last"]["message"] != raw_log["last"]["text"] or log["last"]["name"] != raw_log["last"]["instance"]:
        fail(f"pogo/view/log: the last line {log['last']!r} is not pogo/log's {raw_log['last']!r}")
    for e in (f"goal/{state['vehicle_id']}", f"trail/{state['vehicle_id']}"):
        if e not in entities:
            fail(f"pogo/view/scene: no {e} entity after the mission: {sorted(entities)}")


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    client = json.loads(pathlib.Path(sys.argv[1]).read_text())
    echoes = [line.split("\t", 1) for line in pathlib.Path(sys.argv[2]).read_text().splitlines() if line.strip()]
    info = client.get("serverInfo") or {}
    if info.get("name") != "pogodrone":
        fail(f"serverInfo name {info.get('name')!r}, not pogodrone")
    if info.get("capabilities") != []:
        fail(f"serverInfo capabilities {info.get('capabilities')!r}: the bridge offers none yet")
    if not info.get("sessionId"):
        fail("serverInfo has no sessionId")
    topics = client.get("topics", {})
    for t in ["pogo/mocap/pose", "pogo/mocap/frame", "pogo/state", "pogo/state/frame", "pogo/command", "pogo/command/frame",
              "pogo/goal", "pogo/radio/telemetry", "pogo/radio/status", "pogo/radio/params", "pogo/status",
              "pogo/emulator/truth", "pogo/goal/request", "pogo/reply"]:
        if t not in topics:
            fail(f"{t}: never advertised")
    for t, s in topics.items():
        if s["failures"]:
            fail(f"{t}: {s['failures']} messages did not decode")
        if not t.startswith("pogo/view/") and not s["schema"].startswith("pogo::msg::"):
            fail(f"{t}: schema name {s['schema']!r}, not the IDL's scoped name")
    seconds = float(client.get("seconds", 0)) or None
    for t in ["pogo/mocap/pose", "pogo/state", "pogo/command"]:
        n = topics.get(t, {}).get("messages", 0)
        # 60 Hz for the client's whole run, less the first second (discovery, subscription) and the landed end.
        if seconds and n < 30 * (seconds - 1):
            fail(f"{t}: {n} messages in {seconds:.0f} s, short of its 60 Hz")
    if not echoes:
        fail("nothing echoed to compare with")
    for topic, line in echoes:
        echoed = json.loads(line)
        got = as_echo(topics.get(topic, {}).get("last"))
        if got is None:
            fail(f"{topic}: echo printed a sample, the client decoded none")
            continue
        if fields(got) != fields(echoed):
            fail(f"{topic}: fields {fields(got)} from the client, {fields(echoed)} from echo")
        if topic in ("pogo/goal", "pogo/radio/params"):  # latched, unchanged since: the very values
            same(got, echoed, topic)
    check_view(topics, dict(echoes), seconds)
    req = topics.get("pogo/goal/request", {})
    if req and req.get("unadvertised", 0) < 1:
        fail("pogo/goal/request: still advertised after the mission, its only writer, ended")
    for p in problems:
        print(f"FAIL: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
