#!/usr/bin/env python3
"""Runs COMMAND with IPv6 sockets refused (socket(AF_INET6, ...) fails with EAFNOSUPPORT), as on a kernel without IPv6.

  without_ipv6.py COMMAND [ARG ...]

Why: before every host resolution, even of an IP literal such as 127.0.0.1, Chromium probes whether IPv6 reaches
the internet by connect()ing a UDP socket to 2001:4860:4860::8888 port 443 (net/dns/host_resolver_manager.cc,
kIPv6ProbeAddress; no flag or feature turns it off). A UDP connect sends no packet, but it is a call to an address
off loopback, which the loopback guard rightly fails on. With no IPv6 socket to be had, the probe fails before any
connect() and Chromium takes IPv6 as unreachable. A seccomp filter (installed through prctl, inherited by every
process COMMAND starts and kept across exec), so nothing needs building or installing; it only refuses, so what the
loopback guard sees is still every call that is made.
"""
import ctypes
import os
import platform
import struct
import sys

# Per architecture: the audit arch the kernel reports and the socket() syscall's number.
ARCHES = {"x86_64": (0xC000003E, 41), "aarch64": (0xC00000B7, 198)}
AF_INET6, EAFNOSUPPORT = 10, 97
PR_SET_NO_NEW_PRIVS, PR_SET_SECCOMP, SECCOMP_MODE_FILTER = 38, 22, 2
RET_ALLOW, RET_ERRNO = 0x7FFF0000, 0x00050000
LD_W_ABS, JEQ_K, RET_K = 0x20, 0x15, 0x06


def main():
    if len(sys.argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    machine = platform.machine()
    if machine not in ARCHES:
        sys.stderr.write(f"without_ipv6.py: no seccomp filter for {machine} (known: {', '.join(ARCHES)})\n")
        return 2
    arch, nr_socket = ARCHES[machine]
    # struct seccomp_data: nr at 0, arch at 4, args[0] (its low 32 bits, little-endian) at 16.
    program = [
        (LD_W_ABS, 0, 0, 4),
        (JEQ_K, 0, 5, arch),          # another ABI: allowed (jumps to the last instruction)
        (LD_W_ABS, 0, 0, 0),
        (JEQ_K, 0, 3, nr_socket),
        (LD_W_ABS, 0, 0, 16),
        (JEQ_K, 0, 1, AF_INET6),
        (RET_K, 0, 0, RET_ERRNO | EAFNOSUPPORT),
        (RET_K, 0, 0, RET_ALLOW),
    ]
    filters = ctypes.create_string_buffer(b"".join(struct.pack("=HBBI", *i) for i in program))
    fprog = struct.pack("=HxxxxxxQ", len(program), ctypes.addressof(filters))
    fprog_buf = ctypes.create_string_buffer(fprog)
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_void_p, ctypes.c_ulong, ctypes.c_ulong]
    if libc.prctl(PR_SET_NO_NEW_PRIVS, 1, None, 0, 0) != 0 or \
       libc.prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, ctypes.addressof(fprog_buf), 0, 0) != 0:
        sys.stderr.write(f"without_ipv6.py: the seccomp filter was refused: {os.strerror(ctypes.get_errno())}\n")
        return 1
    try:
        os.execvp(sys.argv[1], sys.argv[1:])
    except OSError as e:
        sys.stderr.write(f"without_ipv6.py: {sys.argv[1]}: {e.strerror}\n")
        return 127


if __name__ == "__main__":
    sys.exit(main())
