#!/usr/bin/env python3
"""A Crazyflie client over CRTP-over-UDP written from the behaviour Bitcraze's cflib documents and shows (its
crazyflie/, crtp/udpdriver.py, mem/ and toccache.py), apart from this project's C++ CRTP library, to try the emulated
vehicle as cflib and cfclient meet it. Python's standard library only.

cflib's connect, in order: the link source (port 15 channel 1) and the protocol version (port 13 channel 1); the log
subsystem reset and its TOC (v2: info [3], items [2, id]; from the cache by CRC when there); the memory subsystem
(count [1], then details [2, id] of each, 1-wire memories read); the param TOC, then the extended type of every param
whose type byte has 0x10 (persistent); then every param's value, one read at a time: fully connected. Over UDP cflib
never sends a request again, so a request the vehicle does not answer hangs it for ever: here it fails the step,
naming it, after --timeout.

  cflib_client.py PORT SCENARIO [--cache DIR] [--timeout S]
Scenarios (each prints one JSON line of what it measured, and exits 1 naming what went wrong):
  connect   the connect above; requests sent, TOC items asked for, memories, connect time
  log       a 10 ms and a 100 ms block for 3 s: packets received, timestamps
  params    read, write and its echo, a read-only write (no answer), set by name (EACCES for read-only)
  mem       the EEPROM's configuration block read as cflib's I2CElement does (16 bytes, then 5), checked, a new
            channel written and read back
  arm       disarming and arming on the path cflib takes for the vehicle's protocol version (the platform port below
            12, the supervisor port from 12): disarmed in flight, the motors stop and stay stopped
  watchdog  2.5 s without setpoints after flying: the vehicle is locked; setpoints after do not spin the motors
  scan      cflib's UDP scan: a null packet to 127.0.0.1:19850..19859, the ports that answer
"""
import argparse
import json
import os
import socket
import struct
import sys
import time

PORT_PARAM, PORT_COMMANDER, PORT_MEM, PORT_LOG, PORT_LOCALIZATION, PORT_SUPERVISOR, PORT_PLATFORM, PORT_LINK = 2, 3, 4, 5, 6, 9, 13, 15
# cflib's log type codes and their struct formats (log.py)
LOG_TYPES = {1: ("uint8_t", "<B"), 2: ("uint16_t", "<H"), 3: ("uint32_t", "<L"), 4: ("int8_t", "<b"), 5: ("int16_t", "<h"),
             6: ("int32_t", "<i"), 7: ("float", "<f"), 8: ("FP16", "<h")}
# cflib's param types by the type byte's low nibble (param.py)
PARAM_TYPES = {0x08: ("uint8_t", "<B"), 0x09: ("uint16_t", "<H"), 0x0A: ("uint32_t", "<L"), 0x0B: ("uint64_t", "<Q"),
               0x00: ("int8_t", "<b"), 0x01: ("int16_t", "<h"), 0x02: ("int32_t", "<i"), 0x03: ("int64_t", "<q"),
               0x05: ("FP16", "<h"), 0x06: ("float", "<f"), 0x07: ("double", "<d")}
MEM_TYPE_I2C, MEM_TYPE_1W = 0x00, 0x01
EEPROM_MAGIC = b"0xBC"


class Fail(Exception):
    pass


class Link:
    """cflib's UDP driver: a connected socket, one CRTP packet per datagram, header (port << 4) | 0x0C | channel."""

    def __init__(self, port, timeout_s):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.connect(("127.0.0.1", port))
        self.timeout_s = timeout_s
        self.sent = 0
        self.backlog = []  # packets received while waiting for another

    def send(self, port, channel, data=b""):
        self.sock.send(bytes([(port << 4) | 0x0C | channel]) + bytes(data))
        self.sent += 1

    def receive(self, timeout_s):
        if self.backlog:
            return self.backlog.pop(0)
        self.sock.settimeout(timeout_s)
        try:
            raw = self.sock.recv(64)
        except socket.timeout:
            return None
        if not raw:
            return None
        return (raw[0] >> 4, raw[0] & 0x03, raw[1:])

    def ask(self, port, channel, data, match, what):
        """Sends once, as cflib over UDP, and waits for the first packet on (port, channel) whose payload starts with
        `match`; the others are kept for later."""
        self.send(port, channel, data)
        end = time.monotonic() + self.timeout_s
        kept = []
        while True:
            left = end - time.monotonic()
            if left <= 0:
                self.backlog = kept + self.backlog
                raise Fail(f"no answer to {what} within {self.timeout_s} s: cflib, which never sends a request again over UDP, "
                           f"would wait here for ever")
            p = self.receive(left)
            if p is None:
                continue
            if p[0] == port and p[1] == channel and p[2][:len(match)] == bytes(match):
                self.backlog = kept + self.backlog
                return p[2]
            kept.append(p)


class Crazyflie:
    def __init__(self, port, timeout_s=1.0, cache=None):
        self.link = Link(port, timeout_s)
        self.cache = cache
        self.protocol = -1
        self.log_toc = {}     # group.name -> (id, type)
        self.param_toc = {}   # group.name -> (id, type byte)
        self.persistent = set()
        self.values = {}
        self.mems = []
        self.items_asked = 0

    # --- connect, as cflib's Crazyflie does it -------------------------------------------------------------------
    def connect(self):
        t0 = time.monotonic()
        source = self.link.ask(PORT_LINK, 1, [0], b"", "the link source request")
        if source[:18] == b"Bitcraze Crazyflie":
            reply = self.link.ask(PORT_PLATFORM, 1, [0], [0], "the protocol version request")
            if len(reply) < 5:
                raise Fail(f"the protocol version reply is {len(reply)} bytes, not 5")
            self.protocol = struct.unpack("<i", reply[1:5])[0]
        if self.protocol < 4:
            raise Fail(f"protocol version {self.protocol}: cflib reads the v2 TOCs only from 4")
        reset = self.link.ask(PORT_LOG, 1, [5], [5], "the log reset")
        if len(reset) < 3 or reset[2] != 0:
            raise Fail(f"the log reset answered {list(reset)}")
        self.log_toc = self.fetch_toc(PORT_LOG, "LogTocElement")
        self.refresh_mems()
        self.param_toc = self.fetch_toc(PORT_PARAM, "ParamTocElement")
        for name, (ident, kind) in self.param_toc.items():  # cflib's extended-type fetch, at every connect
            if kind & 0x10:
                r = self.link.ask(PORT_PARAM, 3, [2] + list(struct.pack("<H", ident)), [2] + list(struct.pack("<H", ident)),
                                  f"the extended type of {name}")
                if len(r) < 4:
                    raise Fail(f"the extended type of {name} is {len(r)} bytes")
                if r[3] == 1:
                    self.persistent.add(name)
        connected_s = time.monotonic() - t0
        for name in self.param_toc:  # request_update_of_all_params: one read in flight
            self.values[name] = self.read_param(name)
        return {"protocol": self.protocol, "log_items": len(self.log_toc), "param_items": len(self.param_toc),
                "persistent": len(self.persistent), "memories": self.mems, "items_asked": self.items_asked,
                "requests": self.link.sent, "connected_s": round(connected_s, 3),
                "fully_connected_s": round(time.monotonic() - t0, 3)}

    def fetch_toc(self, port, cls):
        info = self.link.ask(port, 0, [3], [3], f"the TOC info of port {port}")
        if len(info) < 7:
            raise Fail(f"the TOC info of port {port} is {len(info)} bytes")
        count, crc = struct.unpack("<HI", info[1:7])
        cached = self.load_cache(crc, cls)
        if cached is not None and len(cached) == count:
            return cached
        toc = {}
        for ident in range(count):
            idb = list(struct.pack("<H", ident))
            r = self.link.ask(port, 0, [2] + idb, [2] + idb, f"TOC item {ident} of port {port}")
            self.items_asked += 1
            kind = r[3]
            group, name = r[4:].split(b"\0")[:2]
            toc[f"{group.decode()}.{name.decode()}"] = (ident, kind)
        self.store_cache(crc, cls, toc)
        return toc

    # cflib's toccache.py: <dir>/%08X.json, group -> name -> element (the type kept as its ctype, read-only as access,
    # persistence as extended)
    def load_cache(self, crc, cls):
        if not self.cache:
            return None
        path = os.path.join(self.cache, "%08X.json" % crc)
        if not os.path.exists(path):
            return None
        with open(path) as f:
            data = json.load(f)
        types = LOG_TYPES if cls == "LogTocElement" else PARAM_TYPES
        code_of = {ctype: code for code, (ctype, _) in types.items()}
        out = {}
        for group, names in data.items():
            for name, e in names.items():
                if e.get("__class__") != cls or e.get("ctype") not in code_of:
                    return None
                kind = code_of[e["ctype"]] | (0x40 if e.get("access") else 0) | (0x10 if e.get("extended") else 0)
                out[f"{group}.{name}"] = (e["ident"], kind)
        return out

    def store_cache(self, crc, cls, toc):
        if not self.cache:
            return
        os.makedirs(self.cache, exist_ok=True)
        types = LOG_TYPES if cls == "LogTocElement" else PARAM_TYPES
        data = {}
        for full, (ident, kind) in toc.items():
            group, name = full.split(".", 1)
            ctype, pytype = types.get(kind & 0x0F, ("?", "?"))
            e = {"__class__": cls, "ident": ident, "group": group, "name": name, "ctype": ctype, "pytype": pytype,
                 "access": 1 if cls == "ParamTocElement" and kind & 0x40 else 0}
            if cls == "ParamTocElement":
                e["extended"] = bool(kind & 0x10)
            data.setdefault(group, {})[name] = e
        with open(os.path.join(self.cache, "%08X.json" % crc), "w") as f:
            json.dump(data, f, indent=2)

    # cflib's Memory.refresh: the count, each memory's details in order, then the 1-wire memories read
    def refresh_mems(self):
        n = self.link.ask(PORT_MEM, 0, [1], [1], "the memory count")
        if len(n) < 2:
            raise Fail("the memory count reply has no count")
        self.mems = []
        for ident in range(n[1]):
            d = self.link.ask(PORT_MEM, 0, [2, ident], [2, ident], f"the details of memory {ident}")
            if len(d) < 5:
                break  # cflib: "Got good count, but no info on mem!" and the refresh ends there
            kind = d[2]
            size = struct.unpack("<I", d[3:7])[0]
            self.mems.append({"id": ident, "type": kind, "size": size})
        for m in self.mems:
            if m["type"] == MEM_TYPE_1W:
                self.mem_read(m["id"], 0, 112)

    def mem_read(self, ident, address, length):
        out = b""
        while len(out) < length:
            chunk = min(20, length - len(out))  # cflib's _ReadRequest.MAX_DATA_LENGTH
            at = address + len(out)
            head = [ident] + list(struct.pack("<I", at))
            r = self.link.ask(PORT_MEM, 1, head + [chunk], head, f"a read of memory {ident} at {at}")
            if r[5] != 0:
                raise Fail(f"memory {ident} refused a read at {at} (status {r[5]})")
            out += r[6:]
        return out

    def mem_write(self, ident, address, data):
        for i in range(0, len(data), 25):  # cflib's _WriteRequest.MAX_DATA_LENGTH
            head = [ident] + list(struct.pack("<I", address + i))
            r = self.link.ask(PORT_MEM, 2, head + list(data[i:i + 25]), head, f"a write of memory {ident}")
            if r[5] != 0:
                raise Fail(f"memory {ident} refused a write at {address + i} (status {r[5]})")

    # --- params -----------------------------------------------------------------------------------------------------
    def param_format(self, name):
        return PARAM_TYPES[self.param_toc[name][1] & 0x0F][1]

    def read_param(self, name):
        ident = self.param_toc[name][0]
        idb = list(struct.pack("<H", ident))
        r = self.link.ask(PORT_PARAM, 1, idb, idb, f"a read of {name}")
        fmt = self.param_format(name)
        if len(r) != 3 + struct.calcsize(fmt):  # cflib strips the status byte and unpacks the rest exactly
            raise Fail(f"the read of {name} answered {len(r)} bytes, cflib unpacks exactly {3 + struct.calcsize(fmt)}")
        return struct.unpack(fmt, r[3:])[0]

    def write_param(self, name, value, expect_answer=True):
        ident = self.param_toc[name][0]
        idb = list(struct.pack("<H", ident))
        data = idb + list(struct.pack(self.param_format(name), value))
        if not expect_answer:
            self.link.send(PORT_PARAM, 2, data)
            return None
        r = self.link.ask(PORT_PARAM, 2, data, idb, f"a write of {name}")
        return struct.unpack(self.param_format(name), r[2:2 + struct.calcsize(self.param_format(name))])[0]

    def set_by_name(self, name, value):
        group, n = name.split(".", 1)
        kind = self.param_toc[name][1]
        body = [0] + list(group.encode()) + [0] + list(n.encode()) + [0]
        r = self.link.ask(PORT_PARAM, 3, body + [kind] + list(struct.pack(self.param_format(name), value)), body,
                          f"a set by name of {name}")
        return r[len(body)]

    # --- log ----------------------------------------------------------------------------------------------------------
    def start_block(self, block, names, period_ms):
        items = []
        for n in names:
            ident, kind = self.log_toc[n]
            items += [kind] + list(struct.pack("<H", ident))  # cflib's CMD_CREATE_BLOCK_V2: fetch as stored
        r = self.link.ask(PORT_LOG, 1, [6, block] + items, [6, block], f"creating log block {block}")
        if r[2] != 0:
            raise Fail(f"log block {block} refused: errno {r[2]}")
        r = self.link.ask(PORT_LOG, 1, [3, block, period_ms // 10], [3, block], f"starting log block {block}")
        if r[2] != 0:
            raise Fail(f"log block {block} not started: errno {r[2]}")
        return [LOG_TYPES[self.log_toc[n][1]][1] for n in names]

    def collect(self, seconds, formats, on_send=None):
        """Log data for `seconds`, as {block: [(timestamp_ms, values, received_s), ...]} (received_s: this client's clock,
        seconds from the call); on_send(t) may send setpoints."""
        out = {}
        start = time.monotonic()
        end = start + seconds
        next_send = time.monotonic()
        while time.monotonic() < end:
            if on_send and time.monotonic() >= next_send:
                on_send(end - time.monotonic())
                next_send += 0.01
            p = self.link.receive(0.005)
            if p is None or p[0] != PORT_LOG or p[1] != 2:
                continue
            block = p[2][0]
            ts = p[2][1] | p[2][2] << 8 | p[2][3] << 16
            values, at = [], 4
            for fmt in formats.get(block, []):
                values.append(struct.unpack(fmt, p[2][at:at + struct.calcsize(fmt)])[0])
                at += struct.calcsize(fmt)
            out.setdefault(block, []).append((ts, values, time.monotonic() - start))
        return out

    def rpyt(self, thrust):
        self.link.send(PORT_COMMANDER, 0, struct.pack("<fffH", 0.0, 0.0, 0.0, thrust))

    # cflib's Supervisor: the supervisor port from protocol 12, the platform port (and localization) before it
    def send_arming(self, arm):
        if self.protocol >= 12:
            self.link.send(PORT_SUPERVISOR, 1, [1, 1 if arm else 0])
        else:
            self.link.send(PORT_PLATFORM, 0, [1, 1 if arm else 0])


def scenario_connect(cf, args):
    return cf.connect()


def scenario_log(cf, args):
    cf.connect()
    fast = cf.start_block(1, ["motor.m1", "stabilizer.roll"], 10)
    slow = cf.start_block(2, ["pm.vbat"] if "pm.vbat" in cf.log_toc else ["sys.canfly"], 100)
    data = cf.collect(3.0, {1: fast, 2: slow})
    ts = [t for t, _, _ in data.get(1, [])]
    steps = sorted({b - a for a, b in zip(ts, ts[1:])})
    result = {"fast": len(data.get(1, [])), "slow": len(data.get(2, [])), "fast_steps_ms": steps[:5]}
    if not (295 <= result["fast"] <= 302 and 29 <= result["slow"] <= 31 and steps == [10]):
        raise Fail(f"log blocks not at their periods: {result}")
    return result


def scenario_params(cf, args):
    cf.connect()
    before = cf.read_param("stabilizer.stop")
    echo = cf.write_param("powerDist.idleThrust", 1234)
    after = cf.read_param("powerDist.idleThrust")
    cf.write_param("firmware.revision0", 5, expect_answer=False)
    answered = None
    end = time.monotonic() + 0.3
    while answered is None and time.monotonic() < end:
        p = cf.link.receive(0.05)
        if p is not None and p[0] == PORT_PARAM:
            answered = list(p[2])
    ro = cf.set_by_name("firmware.modified", 0)
    result = {"stop": before, "echo": echo, "read_back": after, "read_only_answer": answered, "set_by_name_read_only": ro,
              "persistent": sorted(cf.persistent)[:3], "values": len(cf.values)}
    if echo != 1234 or after != 1234 or answered is not None or ro != 13:
        raise Fail(f"params: {result}")
    return result


def scenario_mem(cf, args):
    cf.connect()
    eeprom = [m for m in cf.mems if m["type"] == MEM_TYPE_I2C]
    if not eeprom:
        raise Fail(f"no I2C EEPROM among {cf.mems}")
    ident = eeprom[0]["id"]

    def read_block():  # I2CElement.update: 16 bytes, then 5 more for version 1
        head = cf.mem_read(ident, 0, 16)
        if head[:4] != EEPROM_MAGIC:
            raise Fail(f"the EEPROM's first bytes are {head[:4]!r}, not {EEPROM_MAGIC!r}")
        version, channel, speed, pitch, roll = struct.unpack("<BBBff", head[4:15])
        whole = head + (cf.mem_read(ident, 16, 5) if version == 1 else b"")
        if sum(whole[:-1]) & 0xFF != whole[-1]:
            raise Fail("the configuration block's checksum does not match")
        address = (whole[15] << 32) | struct.unpack("<I", whole[16:20])[0] if version == 1 else None
        return {"version": version, "channel": channel, "speed": speed, "address": "%010X" % address if address else None}

    first = read_block()
    block = EEPROM_MAGIC + struct.pack("<BBBff", 1, 42, 2, 0.0, 0.0) + bytes([0xE7]) + struct.pack("<I", 0xE7E7E702)
    cf.mem_write(ident, 0, block + bytes([sum(block) & 0xFF]))  # I2CElement.write_data: one write
    second = read_block()
    if first["channel"] != 80 or first["address"] != "E7E7E7E7E7" or second["channel"] != 42 or second["address"] != "E7E7E7E702":
        raise Fail(f"the configuration block: first {first}, after the write {second}")
    return {"memories": cf.mems, "first": first, "written": second}


def fly(cf, seconds, events):
    """Setpoints every 10 ms at a thrust that spins the motors but leaves the vehicle on its stand (20000, about a
    quarter of its weight), but in the windows events["silent"] gives; the actions events["at"] gives at their
    times; motor.m1 and supervisor.info logged every 10 ms. Samples as [(seconds since the start as received, m1, info)]."""
    fmt = cf.start_block(1, ["motor.m1", "supervisor.info"], 10)
    cf.rpyt(0)  # the thrust lock
    pending = sorted(events.get("at", []), key=lambda e: e[0])
    t0 = time.monotonic()

    def send(_left):
        elapsed = time.monotonic() - t0
        while pending and elapsed >= pending[0][0]:
            pending.pop(0)[1]()
        if not any(a <= elapsed < b for a, b in events.get("silent", [])):
            cf.rpyt(20000)

    data = cf.collect(seconds, {1: fmt}, send).get(1, [])
    if not data:
        raise Fail("no log data")
    return [(received, v[0], v[1]) for _, v, received in data]


def spinning(samples, a, b):
    window = [m for t, m, _ in samples if a <= t < b]
    return sum(1 for m in window if m > 0), len(window)


LOCKED, ARMED, AUTO_ARMED = 1 << 6, 1 << 1, 1 << 2  # supervisor.info: bit i answers query i + 1


def scenario_arm(cf, args):
    """Arms at 0.5 s (a no-op for a vehicle that arms itself), disarms at 1.5 s in flight: the firmware locks it."""
    cf.connect()
    samples = fly(cf, 3.0, {"at": [(0.5, lambda: cf.send_arming(True)), (1.5, lambda: cf.send_arming(False))]})
    auto = bool(samples[0][2] & AUTO_ARMED)
    before = spinning(samples, 0.1, 0.45)
    armed = spinning(samples, 0.7, 1.45)
    after = spinning(samples, 1.7, 3.0)
    result = {"protocol": cf.protocol, "path": "supervisor port" if cf.protocol >= 12 else "platform port", "auto_armed": auto,
              "spinning_before_arming": before, "spinning_armed": armed, "spinning_after_disarming": after,
              "locked": bool(samples[-1][2] & LOCKED)}
    ok_before = before[0] == before[1] if auto else before[0] == 0
    if not ok_before or armed[0] < armed[1] - 1 or after[0] != 0 or not result["locked"]:
        raise Fail(f"arming and disarming: {result}")
    return result


def scenario_watchdog(cf, args):
    """Silent from 1.0 s to 3.5 s: levelled at 1.5 s, locked at 3.0 s; the setpoints after it spin nothing."""
    cf.connect()
    samples = fly(cf, 4.5, {"silent": [(1.0, 3.5)]})
    result = {"spinning_flying": spinning(samples, 0.2, 0.9), "spinning_levelled": spinning(samples, 1.1, 1.4),
              "spinning_locked": spinning(samples, 3.1, 3.4), "spinning_resumed": spinning(samples, 3.7, 4.5),
              "locked": bool(samples[-1][2] & LOCKED)}
    flying, levelled, locked, resumed = (result[k] for k in ("spinning_flying", "spinning_levelled", "spinning_locked", "spinning_resumed"))
    if flying[0] < flying[1] - 1 or levelled[0] < levelled[1] - 1 or locked[0] or resumed[0] or not resumed[1] or not result["locked"]:
        raise Fail(f"the watchdog shut-off: {result}")
    return result


def scenario_scan(args):
    found = []
    for port in range(19850, 19860):  # cflib's udpdriver scan_interface
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.settimeout(0.1)
        try:
            s.connect(("127.0.0.1", port))
            s.send(b"\xff")
            if s.recv(64):
                found.append(f"udp://127.0.0.1:{port}")
        except OSError:
            pass
        finally:
            s.close()
    if not found:
        raise Fail("the scan found nothing on 127.0.0.1:19850..19859")
    return {"found": found}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("port", type=int)
    ap.add_argument("scenario", choices=["connect", "log", "params", "mem", "arm", "watchdog", "scan"])
    ap.add_argument("--cache")
    ap.add_argument("--timeout", type=float, default=1.0)
    args = ap.parse_args()
    try:
        if args.scenario == "scan":
            result = scenario_scan(args)
        else:
            cf = Crazyflie(args.port, args.timeout, args.cache)
            result = globals()["scenario_" + args.scenario](cf, args)
    except Fail as e:
        print(json.dumps({"scenario": args.scenario, "failed": str(e)}))
        sys.exit(1)
    result["scenario"] = args.scenario
    print(json.dumps(result))


if __name__ == "__main__":
    main()
