#!/usr/bin/env python3
"""The live view's load table: two runs of bench_scale.sh of one fleet, without and with Foxglove clients.

  live_table.py WITHOUT_DIR WITH_DIR VEHICLES CLIENTS
Each DIR is bench_scale.sh's n<N>/ folder: figures.json (pogo_bench_scale report), graph.log, and in the run with
clients clients.jsonl (one line per client, tests/interop/foxglove_load.mjs). Exit 1 when a vehicle did not fly the
mission in either run, or a client got nothing.
"""
import json
import re
import sys
from pathlib import Path

LATENCY = re.compile(r"client (\d+) (?:disconnected|dropped[^(]*) \((\d+) frames sent, (\d+) messages dropped, \d+ messages refused; "
                     r"(\d+) messages sent ([0-9.]+) ms p50, ([0-9.]+) ms p99")


def e2e(f):
    return f"{f['end_to_end']['p50_us'] / 1e3:.2f} / {f['end_to_end']['p99_us'] / 1e3:.2f}"


def main():
    if len(sys.argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    without, with_ = Path(sys.argv[1]), Path(sys.argv[2])
    vehicles, clients = int(sys.argv[3]), int(sys.argv[4])
    a = json.loads((without / "figures.json").read_text())
    b = json.loads((with_ / "figures.json").read_text())
    bridge = next((k for k in b["cpu_percent"] if k.startswith("pogo-foxglove")), None)
    rows = [
        ("vehicles that flew the mission", f"{a['flown']} of {vehicles}", f"{b['flown']} of {vehicles}"),
        ("graph CPU (% of one core, together)", f"{a['graph_cpu_percent']:.1f}", f"{b['graph_cpu_percent']:.1f}"),
        ("  of it the live view's bridge", f"{a['cpu_percent'].get(bridge, 0.0):.1f}" if bridge else "0.0",
         f"{b['cpu_percent'].get(bridge, 0.0):.1f}" if bridge else "?"),
    ]
    for name in sorted(set(a["cpu_percent"]) | set(b["cpu_percent"])):
        if name != bridge:
            label = f"  {name}" if name != "pogo" else "pogo mission (the flying tool, not in the sum)"
            rows.append((label, f"{a['cpu_percent'].get(name, 0.0):.1f}", f"{b['cpu_percent'].get(name, 0.0):.1f}"))
    rows += [
        ("slowest vehicle's commands (Hz)", f"{a['min_rate_hz']:.1f}", f"{b['min_rate_hz']:.1f}"),
        ("lost commands", str(a["lost_commands"]), str(b["lost_commands"])),
        ("mocap to command sent p50 / p99 (ms)", e2e(a), e2e(b)),
    ]
    print(f"The live view under load: {vehicles} emulated vehicles, one host, hovering and bouncing; without a viewer and with "
          f"{clients} Foxglove clients subscribed to every channel")
    width = max(len(r[0]) for r in rows)
    print(f"{'':{width}}  {'without':>14}  {'with ' + str(clients):>14}")
    for name, x, y in rows:
        print(f"{name:{width}}  {x:>14}  {y:>14}")
    got = [json.loads(line) for line in (with_ / "clients.jsonl").read_text().splitlines() if line.strip()]
    seen = {int(m[0]): m for m in LATENCY.findall((with_ / "graph.log").read_text())}
    print(f"\nper client: messages and MB received, messages the bridge dropped from its queue (it said so), and the bridge's "
          f"latency from each sample's source stamp to its frame sent")
    print(f"{'client':>6}  {'channels':>8}  {'messages':>9}  {'MB':>7}  {'dropped':>8}  {'sent p50 (ms)':>13}  {'p99 (ms)':>8}")
    for i, c in enumerate(got):
        print(f"{i + 1:>6}  {c['channels']:>8}  {c['messages']:>9}  {c['bytes'] / 1e6:>7.1f}", end="")
        m = list(seen.values())[i] if i < len(seen) else None
        print(f"  {m[2]:>8}  {float(m[4]):>13.2f}  {float(m[5]):>8.2f}" if m else f"  {'?':>8}  {'?':>13}  {'?':>8}")
    ok = a["flown"] == vehicles and b["flown"] == vehicles and len(got) == clients and all(c["messages"] > 0 for c in got)
    if not ok:
        print("FAIL: a vehicle did not fly, or a client got nothing", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
