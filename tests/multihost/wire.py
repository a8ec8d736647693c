#!/usr/bin/env python3
"""A network link with delay and loss, in user space, for a host of the multi-host test: this machine's kernel has no
netem (CONFIG_NET_SCH_NETEM is not set, so `tc qdisc ... netem` fails with "Specified qdisc kind is unknown").

Usage: wire.py HOST_NET_NS OUTER_NET_NS INNER_NAME OUTER_NAME SETTINGS_FILE
Makes a TAP device INNER_NAME in the host's network namespace and OUTER_NAME in the outer one (the test puts it on
its bridge and gives INNER_NAME the host's address), and carries every Ethernet frame between them, each way delayed by
the SETTINGS_FILE's "DELAY_MS LOSS_PERCENT" (re-read every 0.2 s; "0 0" when absent) and dropped with that probability.
Prints "wire up" once both devices exist. Runs until killed.
"""
import ctypes, fcntl, heapq, os, random, select, struct, sys, time

TUNSETIFF, IFF_TAP, IFF_NO_PI, CLONE_NEWNET = 0x400454CA, 0x0002, 0x1000, 0x40000000
libc = ctypes.CDLL(None, use_errno=True)


def enter(ns_path):
    fd = os.open(ns_path, os.O_RDONLY)
    if libc.setns(fd, CLONE_NEWNET) != 0:
        raise OSError(ctypes.get_errno(), "setns " + ns_path)
    os.close(fd)


def tap(name):
    fd = os.open("/dev/net/tun", os.O_RDWR)
    fcntl.ioctl(fd, TUNSETIFF, struct.pack("16sH", name.encode(), IFF_TAP | IFF_NO_PI))
    os.set_blocking(fd, False)
    return fd


def main():
    host_ns, outer_ns, inner_name, outer_name, settings = sys.argv[1:6]
    enter(host_ns)
    inner = tap(inner_name)
    enter(outer_ns)
    outer = tap(outer_name)
    print("wire up", flush=True)
    peer = {inner: outer, outer: inner}
    delay_s, loss, next_read = 0.0, 0.0, 0.0
    queue, seq = [], 0
    while True:
        now = time.monotonic()
        if now >= next_read:
            try:
                with open(settings) as f:
                    d, l = f.read().split()[:2]
                delay_s, loss = float(d) / 1000.0, float(l) / 100.0
            except (OSError, ValueError):
                delay_s, loss = 0.0, 0.0
            next_read = now + 0.2
        while queue and queue[0][0] <= now:
            _, _, fd, frame = heapq.heappop(queue)
            try:
                os.write(fd, frame)
            except OSError:
                pass  # the device is down (the test cut the link): the frame is lost, as on a cable
        timeout = max(0.0, min(next_read, queue[0][0] if queue else next_read) - time.monotonic())
        ready, _, _ = select.select([inner, outer], [], [], timeout)
        for fd in ready:
            while True:
                try:
                    frame = os.read(fd, 65536)
                except (BlockingIOError, OSError):
                    break
                if loss > 0.0 and random.random() < loss:
                    continue
                seq += 1
                heapq.heappush(queue, (time.monotonic() + delay_s, seq, peer[fd], frame))


if __name__ == "__main__":
    main()
