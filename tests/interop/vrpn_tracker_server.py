#!/usr/bin/env python3
"""A VRPN tracker server written from the VRPN 07.35 wire protocol (standard library only, apart from the project's
C++ VRPN code), standing in for Motive's VRPN streaming: each rigid body its own tracker (sensor 0 unless --sensor),
each tracker's Pos_Quat report sent on its own, Y-up like Motive's default unless --up z.

Every vehicle i (1-based, tracker named by --trackers) flies a known path (z-up): x = 0.1 i, y = 0.05 sin(t),
z = 0.3 + 0.01 i, yaw = 0.1 i. --silent-after S: after S seconds it stays connected but sends nothing more.
--malformed-every N: every N-th report is sent with a body 8 bytes short. Loopback only; one client at a time.
"""
import argparse
import math
import socket
import struct
import sys
import threading
import time

MAGIC = b"vrpn: ver. 07.35"
SENDER_DESCRIPTION = -1
TYPE_DESCRIPTION = -2
POS_QUAT_TYPE_ID = 3  # our own ids for what we describe: any non-negative numbers will do
seq = 0


def cookie():
    c = MAGIC + b"  0"
    return c + b"\0" * (24 - len(c))


def message(sender, type_id, body, now):
    global seq
    seq += 1
    header = struct.pack(">iiiiii", 24 + len(body), int(now), int((now % 1) * 1e6), sender, type_id, seq)
    pad = (-len(body)) % 8
    return header + body + b"\0" * pad


def description(name):
    raw = name.encode() + b"\0"
    return struct.pack(">i", len(raw)) + raw


def to_wire(v, up):
    """A z-up vector (or quaternion vector part) as the server's world has it."""
    x, y, z = v
    return (x, z, -y) if up == "y" else (x, y, z)


def pose_of(i, t):
    yaw = 0.1 * i
    pos = (0.1 * i, 0.05 * math.sin(t), 0.3 + 0.01 * i)
    quat_v = (0.0, 0.0, math.sin(yaw / 2))
    return pos, quat_v, math.cos(yaw / 2)


def drain(conn, stop):
    conn.settimeout(0.2)
    while not stop.is_set():
        try:
            if not conn.recv(65536):
                stop.set()
        except socket.timeout:
            continue
        except OSError:
            stop.set()


def serve(conn, a, start):
    conn.sendall(cookie())
    got = b""
    while len(got) < 24:
        chunk = conn.recv(24 - len(got))
        if not chunk:
            return
        got += chunk
    if not got.startswith(b"vrpn: ver. 07."):
        print("vrpn server: not a VRPN client", file=sys.stderr)
        return
    stop = threading.Event()
    threading.Thread(target=drain, args=(conn, stop), daemon=True).start()
    trackers = a.trackers.split(",")
    now = time.time()
    out = b"".join(message(i, SENDER_DESCRIPTION, description(n), now) for i, n in enumerate(trackers))
    out += message(POS_QUAT_TYPE_ID, TYPE_DESCRIPTION, description("vrpn_Tracker Pos_Quat"), now)
    conn.sendall(out)
    reports = 0
    period = 1.0 / a.rate
    next_t = time.time()
    while not stop.is_set():
        t = time.time() - start
        if a.silent_after and t > a.silent_after:
            time.sleep(0.05)
            continue
        for i, _ in enumerate(trackers):
            pos, qv, qw = pose_of(i + 1, t)
            reports += 1
            body = struct.pack(">ii", a.sensor, 0) + struct.pack(">3d", *to_wire(pos, a.up)) + struct.pack(">4d", *to_wire(qv, a.up), qw)
            if a.malformed_every and reports % a.malformed_every == 0:
                body = body[:-8]
            try:
                conn.sendall(message(i, POS_QUAT_TYPE_ID, body, time.time()))
            except OSError:
                return
            time.sleep(period / (2 * len(trackers)))  # each tracker's report on its own, as VRPN sends them
        next_t += period
        time.sleep(max(0.0, next_t - time.time()))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--port", type=int, required=True)
    p.add_argument("--trackers", default="cf1")
    p.add_argument("--rate", type=float, default=120.0)
    p.add_argument("--up", choices=["y", "z"], default="y")
    p.add_argument("--sensor", type=int, default=0)
    p.add_argument("--silent-after", type=float, default=0.0)
    p.add_argument("--malformed-every", type=int, default=0)
    a = p.parse_args()
    srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    srv.bind(("127.0.0.1", a.port))
    srv.listen(1)
    start = time.time()
    while True:
        conn, _ = srv.accept()
        print("vrpn server: client connected", flush=True)
        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        try:
            serve(conn, a, start)
        finally:
            conn.close()
        print("vrpn server: client gone", flush=True)


if __name__ == "__main__":
    main()
