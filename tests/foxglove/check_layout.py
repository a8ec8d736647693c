#!/usr/bin/env python3
"""Checks a Foxglove layout (deploy/foxglove/pogodrone.json) against what the graph offers: every message path of
a plot or a raw-message panel names a topic of idl/topics.txt or a derived channel, and fields of its type (idl/, or
Foxglove's schemas of idl/foxglove/ for the derived channels), each filter a field and a process of the launch file;
the 3-D panel's topics are derived scene channels; the log panel's topic carries foxglove::Log; every panel the
mosaic places is configured and every configured panel placed.

  check_layout.py LAYOUT.json IDL_DIR LAUNCH.yaml
Exit 0 when all hold, 1 naming each that does not.
"""
import json
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "idl" / "codegen"))
import idl_model  # noqa: E402

# The derived channels (common/view/include/pogo/view/scene.hpp) and their Foxglove types.
DERIVED = {"pogo/view/transforms": "foxglove::FrameTransforms", "pogo/view/scene": "foxglove::SceneUpdate",
           "pogo/view/log": "foxglove::Log"}
PATH = re.compile(r'^(?P<topic>[A-Za-z0-9_/]+)(?P<filter>\{(?P<field>\w+)=="(?P<value>[^"]*)"\})?(?P<fields>(\.\w+)*)$')

problems = []


def fail(message):
    problems.append(message)


def placed(node, out):
    if isinstance(node, str):
        out.append(node)
    elif isinstance(node, dict):
        for k in ("first", "second"):
            if k in node:
                placed(node[k], out)
    return out


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    layout = json.loads(Path(sys.argv[1]).read_text())
    idl = Path(sys.argv[2])
    model = idl_model.load(idl)
    foxglove = idl_model.load(idl / "foxglove")
    topics = {line.split()[1]: "pogo::msg::" + line.split()[2] for line in (idl / "topics.txt").read_text().splitlines()
              if line.strip() and not line.startswith("#")}
    processes = set(re.findall(r"^\s*- name:\s*([\w-]+)", Path(sys.argv[3]).read_text(), re.M))

    def struct_of(topic):
        if topic in topics:
            return model, topics[topic]
        if topic in DERIVED:
            return foxglove, DERIVED[topic]
        return None, None

    def check_path(panel, path):
        m = PATH.match(path)
        if not m:
            return fail(f"{panel}: message path {path!r} is not topic[{{field==\"value\"}}].field...")
        mdl, struct = struct_of(m["topic"])
        if struct is None:
            return fail(f"{panel}: {path!r}: no topic {m['topic']!r} in the graph (idl/topics.txt) nor a derived channel")
        s = mdl.structs[struct]
        if m["filter"]:
            if m["field"] not in {f.name for f in s.fields}:
                fail(f"{panel}: {path!r}: the filter's field {m['field']!r} is not one of {struct}")
            elif m["field"] == "instance" and m["value"] not in processes:
                fail(f"{panel}: {path!r}: no process {m['value']!r} in the launch file ({', '.join(sorted(processes))})")
        for name in [n for n in m["fields"].split(".") if n]:
            f = next((f for f in s.fields if f.name == name), None)
            if f is None:
                return fail(f"{panel}: {path!r}: {struct} has no field {name!r}")
            t = f.element
            s = mdl.structs.get(t.name) if t.kind == "named" and t.name in mdl.structs else None
            if s is not None:
                struct = t.name

    config = layout.get("configById", {})
    where = placed(layout.get("layout"), [])
    for tab in [c for k, c in config.items() if k.startswith("Tab!")]:
        for t in tab.get("tabs", []):
            where += placed(t.get("layout"), [])
    for p in where:
        if p not in config:
            fail(f"the layout places {p!r}, which has no configuration")
    for p in config:
        if p not in where:
            fail(f"{p!r} is configured but placed nowhere")
    for panel, c in config.items():
        kind = panel.split("!")[0]
        if kind == "Plot":
            if not c.get("paths"):
                fail(f"{panel}: no paths")
            for p in c.get("paths", []):
                check_path(panel, p["value"])
        elif kind == "RawMessages":
            check_path(panel, c["topicPath"])
        elif kind == "3D":
            for t in c.get("topics", {}):
                if DERIVED.get(t) != "foxglove::SceneUpdate":
                    fail(f"{panel}: topic {t!r} is not a scene channel the 3-D panel draws")
            if c.get("followTf") != "world":
                fail(f"{panel}: followTf {c.get('followTf')!r}, not the world frame the transforms start from")
        elif kind == "RosOut":
            if DERIVED.get(c.get("topicToRender")) != "foxglove::Log":
                fail(f"{panel}: topic {c.get('topicToRender')!r} does not carry foxglove::Log")
        elif kind != "Tab":
            fail(f"{panel}: a panel this checker does not know")
    for p in problems:
        print(f"FAIL: {p}", file=sys.stderr)
    if not problems:
        print(f"layout: {len(config)} panels, every path a topic and field of the graph")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
