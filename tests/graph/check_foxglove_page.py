#!/usr/bin/env python3
"""Checks what the live view's browser page (tests/interop/foxglove_page.mjs) showed, from its DOM as Chromium held it
when the page finished (tests/graph/foxglove_page_browser.mjs).

  check_foxglove_page.py DOM.html --vehicle ID [--min-seconds S] [--png SCREENSHOT.png]

Checks: the page watched to its end, for S seconds or more (default 10; data-state "done", no error listed, no decode
failure); the server is the graph's (pogodrone) and pogo/state came as cdr with its omgidl schema
pogo::msg::VehicleState; one vehicle, ID, whose states were decoded at the graph's rate (60 Hz: at least 20 a second
of the seconds the page says it watched, their stamps at 30 Hz or more); its last position finite and near its stand
(|x|, |y| <= 2 m, 0 <= z <= 2.5 m), no non-finite position seen, its highest z a flight's (0.25 to 1.5 m: the mission
hovers at 0.3 m, the stand holds it at 0.1 m); the last state STATE_VALID. With --png: the screenshot is a PNG of at
least 600 x 400 pixels. Exit 0 when all hold, 1 naming each that does not.
"""
import argparse
import html.parser
import math
import pathlib
import struct
import sys


class Page(html.parser.HTMLParser):
    """The text of each element with an id, the body's data-state, and per vehicle row its cells by data-field."""

    def __init__(self):
        super().__init__()
        self.state = None
        self.text = {}
        self.rows = []
        self.list_items = {}
        self._open = []  # (tag, id or None, field or None)
        self._list = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.state = a.get("data-state")
        if tag == "tr" and "data-vehicle" in a:
            self.rows.append({"vehicle_attr": a["data-vehicle"]})
        if tag == "ul" and "id" in a:
            self._list = a["id"]
            self.list_items[self._list] = []
        if tag == "li" and self._list:
            self.list_items[self._list].append("")
        self._open.append((tag, a.get("id"), a.get("data-field")))
        if a.get("id"):
            self.text.setdefault(a["id"], "")
        if a.get("data-field") and self.rows:
            self.rows[-1].setdefault(a["data-field"], "")

    def handle_endtag(self, tag):
        while self._open:
            t, _, _ = self._open.pop()
            if t == tag:
                break
        if tag == "ul":
            self._list = None

    def handle_data(self, data):
        for _, id_, field in self._open:
            if id_:
                self.text[id_] += data
            if field and self.rows:
                self.rows[-1][field] += data
        if self._list and self.list_items[self._list] and any(t == "li" for t, _, _ in self._open):
            self.list_items[self._list][-1] += data


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def png_size(path):
    data = pathlib.Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", data[16:24])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dom")
    ap.add_argument("--vehicle", type=int, required=True)
    ap.add_argument("--min-seconds", type=float, default=10)
    ap.add_argument("--png")
    args = ap.parse_args()

    page = Page()
    page.feed(pathlib.Path(args.dom).read_text())
    problems = []
    fail = problems.append
    t = {k: v.strip() for k, v in page.text.items()}

    if page.state != "done":
        fail(f"the page did not watch to its end: it is {page.state!r} ({t.get('connection', '')})")
    seconds = number(t.get("watched", ""))
    if not seconds >= args.min_seconds:
        fail(f"the page watched for {t.get('watched')!r} s, less than {args.min_seconds:g} s")
        seconds = args.min_seconds
    for e in page.list_items.get("errors", []):
        fail(f"the page lists an error: {e.strip()}")
    if t.get("failures") != "0":
        fail(f"{t.get('failures')!r} states did not decode")
    expect = {"server": "pogodrone", "topic": "pogo/state", "encoding": "cdr", "schema-encoding": "omgidl",
              "schema-name": "pogo::msg::VehicleState"}
    for k, v in expect.items():
        if t.get(k) != v:
            fail(f"the page shows {k} {t.get(k)!r}, not {v!r}")

    rows = page.rows
    if len(rows) != 1:
        fail(f"{len(rows)} vehicles shown, not one: {[r.get('vehicle') for r in rows]}")
    row = next((r for r in rows if r.get("vehicle", "").strip() == str(args.vehicle)), None)
    if row is None:
        fail(f"no states of vehicle {args.vehicle} shown")
        summary = None
    else:
        c = {k: v.strip() for k, v in row.items()}
        count = int(c["count"]) if c.get("count", "").isdigit() else 0
        x, y, z, max_z, rate = (number(c.get(k, "")) for k in ("x", "y", "z", "max_z", "rate_hz"))
        if count < 20 * seconds:
            fail(f"vehicle {args.vehicle}: {count} states decoded in {seconds:g} s, fewer than 20 a second")
        if not rate >= 30:
            fail(f"vehicle {args.vehicle}: its states at {c.get('rate_hz')!r} Hz by their stamps, not the graph's 60")
        if not all(math.isfinite(v) for v in (x, y, z)):
            fail(f"vehicle {args.vehicle}: last position ({c.get('x')}, {c.get('y')}, {c.get('z')}) is not finite")
        elif abs(x) > 2 or abs(y) > 2 or not 0 <= z <= 2.5:
            fail(f"vehicle {args.vehicle}: last position ({x}, {y}, {z}) is nowhere near its stand")
        if c.get("nonfinite") != "0":
            fail(f"vehicle {args.vehicle}: {c.get('nonfinite')!r} states with a non-finite position")
        if not 0.25 <= max_z <= 1.5:
            fail(f"vehicle {args.vehicle}: highest z {c.get('max_z')!r} m is not a flight's (0.25 to 1.5 m)")
        if c.get("validity") != "STATE_VALID":
            fail(f"vehicle {args.vehicle}: last state {c.get('validity')!r}, not STATE_VALID")
        summary = (f"browser page: {count} states of vehicle {args.vehicle} decoded in {seconds:g} s "
                   f"({c.get('rate_hz')} Hz by their stamps), last at ({c.get('x')}, {c.get('y')}, {c.get('z')}) m "
                   f"{c.get('validity')}, highest z {c.get('max_z')} m")

    if args.png:
        size = png_size(args.png)
        if size is None:
            fail(f"{args.png} is not a PNG")
        elif size[0] < 600 or size[1] < 400:
            fail(f"{args.png} is {size[0]} x {size[1]} pixels, smaller than the page")

    for p in problems:
        print(f"FAIL: {p}", file=sys.stderr)
    if not problems and summary:
        print(summary)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
